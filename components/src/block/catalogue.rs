//! The catalogue entry of a block type ([`BlockType`]) and its [`Roles`]: the one typed seam
//! between the study and report layers and the blocks. A study never names a block type or a
//! port: it asks the catalogue which types drive the dynamometer and through which output, what
//! the strip test does with each type, and which outputs feed which report section. The roles
//! hold typed ports ([`InputPort`], [`OutputPort`]) of the type's own table, so renaming a port
//! is a compile error, never an empty report section.

use schemars::{Schema, SchemaGenerator};

use super::{BlockSpec, FrictionGroup, InputPort, OutputPort, PortTable};

/// One block type: what `tribograph list` prints, what the schema and the registry test read,
/// and its roles.
#[derive(Clone, Copy)]
pub struct BlockType {
    /// The `type:` tag.
    pub tag: &'static str,
    /// One-line summary.
    pub summary: &'static str,
    /// The model's form and its source equations (`004 eqs 1-4; 000 eq 1`).
    pub sources: &'static str,
    /// Fidelities selectable with the `fidelity:` field, first is the default (empty when the
    /// type has one form).
    pub fidelities: &'static [&'static str],
    /// Friction group the block reports into by default.
    pub default_group: Option<FrictionGroup>,
    /// Static port table.
    pub ports: PortTable,
    /// A minimal valid spec in YAML (`type:` first), used by `list` and the registry test.
    pub example: &'static str,
    /// JSON schema of the spec.
    pub schema: fn(&mut SchemaGenerator) -> Schema,
    /// What the type is to the studies and reports.
    pub roles: Roles,
}

/// What a block type is to the study and report layers.
#[derive(Clone, Copy, Debug)]
pub struct Roles {
    /// The output whose value is the torque the dynamometer supplies to the engine (the
    /// crankshaft's drive torque); its cycle mean times the speed is the motoring power.
    pub dynamometer_torque: Option<OutputPort>,
    /// What the strip test does with a block of this type.
    pub teardown: Teardown,
    /// The report sections the block's outputs feed.
    pub report: ReportFeeds,
    /// Whether the type defines the model's oil (the one an `--oil NAME` swap replaces).
    pub defines_oil: bool,
}

impl Roles {
    /// A block with no role beyond its friction group: torn down by its group, in no report
    /// section of its own.
    pub const PLAIN: Roles =
        Roles { dynamometer_torque: None, teardown: Teardown::ByGroup, report: ReportFeeds::NONE, defines_oil: false };
}

/// What the strip test (001 ch 6.5.2, 7.1) does with a block of a type.
#[derive(Clone, Copy, Debug)]
pub enum Teardown {
    /// By the friction group the block reports into: auxiliaries go with the accessories and
    /// pumps, the valvetrain with the cylinder head, the power cylinder with the pistons and
    /// rods; a block of no group stays to the end (the oil, the crankshaft's bearings by group).
    ByGroup,
    /// Never removed: a whole-engine estimate reported beside the breakdown.
    Kept,
    /// Removed with the valvetrain and head whatever its group (a camshaft).
    WithHead,
    /// A cylinder: opened when the head goes (`open_parameter` set to `open_value`: no
    /// compression), removed with the pistons and rods.
    Cylinder {
        /// The spec parameter that selects the cylinder's pressure model.
        open_parameter: &'static str,
        /// Its value for an open cylinder.
        open_value: &'static str,
    },
    /// A con-rod: removed with the pistons, its pin then carries a master weight of the rod's
    /// rotating mass.
    ConRod {
        /// The output that loads the crank pin (wired to the crankshaft's `Crankshaft::throw_force`).
        throw_force: OutputPort,
        /// The master weight that replaces this rod on its pin, from the rod's spec (`None` if the
        /// spec is not this type's).
        master_weight: fn(&dyn BlockSpec) -> Option<Box<dyn BlockSpec>>,
    },
    /// A master weight (bobweight) on a crank pin: what a con-rod's `master_weight` builds.
    MasterWeight {
        /// Its crank-pin angle input, fed by the crankshaft's `throw_angle` member.
        throw_angle: InputPort,
        /// Its crank-speed input, fed by the crankshaft's `speed`.
        crank_speed: InputPort,
        /// Its pin-force output, into the crankshaft's `throw_force` member.
        throw_force: OutputPort,
    },
    /// The crankshaft the pins belong to: kept to the end.
    Crankshaft {
        /// The array input of the pin forces, one member per throw.
        throw_force: InputPort,
        /// The array output of the pin angles, one member per throw.
        throw_angle: OutputPort,
        /// The crank speed output.
        speed: OutputPort,
    },
}

/// The report sections a type's outputs feed.
#[derive(Clone, Copy, Debug)]
pub struct ReportFeeds {
    /// A journal bearing: its orbit, film thickness and peak pressure in the bearing section.
    pub journal_bearing: Option<BearingTraces>,
    /// Film thickness outputs drawn in the ring-and-skirt film section (array ports: every member).
    pub films: &'static [OutputPort],
    /// Inner solver iterations per step, in the solver-health table.
    pub solver_iterations: Option<OutputPort>,
}

impl ReportFeeds {
    /// In no report section.
    pub const NONE: ReportFeeds = ReportFeeds { journal_bearing: None, films: &[], solver_iterations: None };
}

/// The outputs of a journal bearing that the bearing section of a report draws.
#[derive(Clone, Copy, Debug)]
pub struct BearingTraces {
    /// Eccentricity ratio along x (load frame).
    pub eccentricity_x: OutputPort,
    /// Eccentricity ratio along y.
    pub eccentricity_y: OutputPort,
    /// Eccentricity ratio.
    pub eccentricity: OutputPort,
    /// Minimum film thickness.
    pub min_film_thickness: OutputPort,
    /// Peak film pressure.
    pub peak_pressure: OutputPort,
}
