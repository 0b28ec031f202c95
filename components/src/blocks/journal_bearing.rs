//! Journal bearing block (`type: journal_bearing`): main, big-end, camshaft and pin bearings.
//!
//! One spec geometry and one set of ports for every fidelity (DESIGN: "changing fidelity never
//! requires rewiring"); `fidelity:` is the only line a user changes.
//!
//! - `revolute`: a constant friction coefficient, `T = -mu |F| R sign(omega_rel)` with
//!   `omega_rel = journal_speed - housing_speed` (the "revolute joint with friction" of 001
//!   table 2).
//! - `qss`: the quasi-steady short bearing of 004 eqs 7-9: the journal sits at the Ocvirk
//!   equilibrium of the instantaneous load (eccentricity from the Sommerfeld number, 004 eq 8),
//!   friction from the Couette shear plus the load couple (004 eq 7). The load's own rotation is
//!   not tracked (as in 004).
//! - `map`: the mobility method (Booker 1965; 001 ch 5.1.2): the journal centre is a state,
//!   integrated from the load through the short-bearing mobility (exact half film, or Booker's
//!   closed-form approximation) or a finite-length mobility tabulated from the `hd` solver, with Greenwood-Tripp asperity contact carrying part of the
//!   load (001 ch 5.1.2). Friction power = shear + squeeze + contact (001 ch 5.1.3, 002 eqs
//!   11-13).
//! - `hd`: the 2D Reynolds equation on the unwrapped film (000 eq 4; `physics::reynolds`), with
//!   Swift-Stieber cavitation (the default) or mass-conserving JFO (Elrod-Adams complementarity)
//!   and a feed (circumferential groove, hole fixed in the shell, or an ambient or pressurised
//!   line on the maximum film): the journal centre is a state whose velocity is found each step
//!   from load equilibrium (the film force at that velocity equals the load less what the
//!   asperities carry); friction from the shear field with the pressure-gradient term (000 eq
//!   13), fractional-film shear in the cavitated zone. Each solve is warm-started from the last.
//!   The JFO film is transient: its fill fraction is carried from step to step. With the
//!   simulator's Heun scheme a step evaluates at its start (the accepted state, recorded in the
//!   traces) and at the predicted end; both take the fill of the last accepted step start as
//!   history (the predictor the current step start's, `dt` the step), and `end_step` promotes
//!   the step start's film to the accepted history. The first evaluation of a run starts from
//!   a flooded film (fill 1 one step earlier): the quasi-steady JFO film can have no velocity
//!   that balances the load (docs/validation.md).
//!
//! Film temperature (`thermal:`, every film fidelity): `model: none` (the default) runs the film
//! at the `oil_temperature` input; `model: heat_balance` at an effective film temperature above
//! it from the bearing's cycle-mean heat balance (001 ch 5.1.4; `physics::film_thermal`): the
//! friction heat is carried off by the side flow (plus `feed_flow`) and conducted away through
//! `conductance`. The rise is a slow quantity kept by the block, updated once per cycle
//! (implicitly, with `relaxation`), so it converges with the cycle iteration; the convergence
//! test sees it through the bearing's friction.
//!
//! Frames: `load` is the force the journal exerts on the shell, in a frame that does not rotate
//! (the crankshaft's engine frame for mains, the cylinder frame for big ends); the journal
//! centre `eccentricity_x/y` (e/c) is in the same frame. `housing_angle` orients the shell in
//! it (for oil holes). `drag_torque = friction_power / crank_speed` is what the crankshaft
//! supplies for the loss.

use std::f64::consts::PI;
use std::sync::Arc;

use schemars::{JsonSchema, Schema, SchemaGenerator};
use serde::{Deserialize, Serialize};

use crate::block::BlockType;
use crate::block::{
    require_non_negative, require_positive, Block, BlockError, BlockSpec, BlockWarning, BuildContext, BuildError, Cost,
    FrictionGroup, Inputs, Interface, Outputs, Quantity, StepContext,
};
use crate::blocks::bearing_thermal::{FilmThermal, FilmThermalSpec};
use crate::physics::asperity::{composite_roughness, GreenwoodTripp};
use crate::physics::film_thermal::groove_feed_flow;
use crate::physics::mobility::{
    asperity_contact_force, bearing_friction, mixed_lubrication_velocity, AsperityFriction, BookerApproximateMobility,
    FilmExtent, MobilityModel, ShortBearingMobility,
};
use crate::physics::mobility_table::HdMobilityTable;
use crate::physics::oil::Oil;
use crate::physics::piston_friction::sign;
use crate::physics::reynolds::{
    BearingGeometry as HdGeometry, BearingProblem, Cavitation, CentreVelocitySolution, FillHistory, FilmField,
    GridSettings, ReynoldsSolver, Speeds as HdSpeeds, Supply, SupplyHole,
};
use crate::physics::short_bearing::{quasi_steady, side_flow as short_bearing_side_flow, wedge_speed, BearingGeometry};
use crate::units::{Angle, Length, Pressure, Ratio};

/// How the bearing is modelled. The geometry and ports are the same for every fidelity.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema, Default)]
#[serde(rename_all = "snake_case")]
pub enum Fidelity {
    /// Constant friction coefficient: `T = mu |F| R` opposing the relative rotation.
    #[default]
    Revolute,
    /// Quasi-steady short bearing (004 eqs 7-9).
    Qss,
    /// Mobility method with the journal centre as a state (001 ch 5.1).
    Map,
    /// 2D Reynolds equation on the unwrapped film (000 eqs 4-13): the journal centre is a state
    /// whose velocity is found from load equilibrium each step.
    Hd,
}

/// Cavitation model of the `hd` fidelity.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema, Default)]
#[serde(rename_all = "snake_case")]
pub enum CavitationModel {
    /// Mass-conserving Jakobsson-Floberg-Olsson (Elrod-Adams complementarity): a transient film
    /// whose fill fraction is carried from step to step (the fill of the last accepted step
    /// enters `d(theta h)/dt`, `physics::reynolds` "Transient fill"), so the history picks the
    /// film branch. A mass-conserving film lives on its feed: give the bearing its supply
    /// (`supply_groove_width` or `supply_hole_diameter` with `supply_pressure`); without one
    /// only Raimondi and Boyd's ambient line on the maximum film feeds it, and a bearing whose
    /// line of centres whirls at half speed starves.
    Jfo,
    /// Swift-Stieber (Reynolds) condition, p >= 0, the default: not mass conserving, no fill
    /// history; needs no feed (the film fills wherever the wedge makes pressure), so `fidelity:
    /// hd` is a one-line swap on any bearing, and it sees the same film as `qss`/`map` (which
    /// know no groove).
    #[default]
    SwiftStieber,
}

fn default_hd_grid() -> [u32; 2] {
    // Coarser than the steady calculator's 90 x 16: a dynamic solve runs every step.
    [48, 8]
}

impl Fidelity {
    /// Whether this fidelity reads oil properties (so fetches the `oil` block).
    pub fn needs_oil(self) -> bool {
        !matches!(self, Fidelity::Revolute)
    }
}

/// Which mobility the `map` fidelity integrates.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema, Default)]
#[serde(rename_all = "snake_case")]
pub enum Mobility {
    /// The exact short-bearing mobility with a half (Guembel) film.
    #[default]
    ShortBearing,
    /// Booker's closed-form approximation of it (within 7.5 % for eps <= 0.9).
    Booker,
    /// Finite-length mobility tabulated from the `hd` Reynolds solver for this bearing's L/D on
    /// its `hd_grid` (Swift-Stieber, ambient supply), built once per L/D and grid and cached
    /// (`physics::mobility_table`): `map` then sees the same film as `hd`.
    HdTable,
}

/// Typical friction coefficient of a hydrodynamic engine bearing. From the Raimondi-Boyd
/// design table for L/D = 1 (data/raimondi_boyd_ld1.csv, Shigley): `(R/c) f` = 1.70 at
/// eccentricity ratio 0.8 and 1.05 at 0.9, the range loaded engine bearings run in; with the
/// usual clearance ratio `c/R = 1e-3` that is `f` = 0.0017..0.00105, so 0.0015.
fn default_friction_coefficient() -> Ratio {
    Ratio(0.0015)
}

fn default_oil() -> String {
    "oil".to_string()
}

fn default_roughness() -> Length {
    // 001 app. A: 0.15 um on journal and shell surfaces.
    Length(0.15e-6)
}

fn default_eta_beta_sigma() -> Ratio {
    // 002 table 3, bearings row.
    Ratio(0.061)
}

fn default_sigma_over_beta() -> Ratio {
    // 002 table 3, bearings row.
    Ratio(0.0012)
}

fn default_effective_modulus() -> Pressure {
    // Steel journal (200 GPa, 0.285) on an Al-Sn lining (71 GPa, 0.33), 002 table 3:
    // E' = 2 / ((1 - 0.285^2)/200e9 + (1 - 0.33^2)/71e9).
    Pressure(2.0 / ((1.0 - 0.285f64 * 0.285) / 200e9 + (1.0 - 0.33f64 * 0.33) / 71e9))
}

fn default_boundary_friction() -> Ratio {
    // Boundary friction of a steel journal on a bearing alloy, typical 0.08-0.12.
    Ratio(0.1)
}

/// A journal bearing: geometry shared by all fidelities, and the fidelity's own parameters.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct JournalBearingSpec {
    /// Model fidelity: `revolute` (constant friction coefficient), `qss` (quasi-steady short
    /// bearing), `map` (mobility method, journal centre as a state).
    #[serde(default)]
    pub fidelity: Fidelity,
    /// Journal diameter D.
    pub diameter: Length,
    /// Bearing (axial) width L.
    pub width: Length,
    /// Radial clearance c (shell radius minus journal radius); c/R must be below 0.01.
    pub clearance: Length,
    /// Friction coefficient mu of the `revolute` fidelity (>= 0). Default 0.0015: Raimondi-Boyd
    /// L/D = 1 at eccentricity 0.8-0.9 with c/R = 1e-3.
    #[serde(default = "default_friction_coefficient")]
    pub friction_coefficient: Ratio,
    /// Name of the `oil` block lubricating the bearing (film fidelities).
    #[serde(default = "default_oil")]
    pub oil: String,
    /// Rms roughness of the journal surface (Greenwood-Tripp contact). Default 0.15 um (001 app. A).
    #[serde(default = "default_roughness")]
    pub journal_roughness: Length,
    /// Rms roughness of the shell surface. Default 0.15 um (001 app. A).
    #[serde(default = "default_roughness")]
    pub shell_roughness: Length,
    /// Greenwood-Tripp roughness parameter eta beta sigma. Default 0.061 (002 table 3, bearings).
    #[serde(default = "default_eta_beta_sigma")]
    pub eta_beta_sigma: Ratio,
    /// Greenwood-Tripp roughness ratio sigma / beta. Default 0.0012 (002 table 3, bearings).
    #[serde(default = "default_sigma_over_beta")]
    pub sigma_over_beta: Ratio,
    /// Effective contact modulus E' = 2 / sum((1 - nu^2)/E). Default steel on Al-Sn (002 table 3).
    #[serde(default = "default_effective_modulus")]
    pub effective_modulus: Pressure,
    /// Friction coefficient of asperity contact. Default 0.1.
    #[serde(default = "default_boundary_friction")]
    pub boundary_friction_coefficient: Ratio,
    /// Mobility of the `map` fidelity: `short_bearing` (exact, half film), `booker` (its
    /// closed-form approximation) or `hd_table` (finite length, from the hd solver).
    #[serde(default)]
    pub mobility: Mobility,
    /// Cavitation of the `hd` fidelity: `swift_stieber` (default) or `jfo` (mass-conserving,
    /// transient fill; needs the bearing's feed: `supply_groove_width` or `supply_hole_diameter`
    /// with `supply_pressure`).
    #[serde(default)]
    pub cavitation: CavitationModel,
    /// Grid of the `hd` fidelity: [circumferential nodes, axial intervals]. Default [48, 8].
    #[serde(default = "default_hd_grid")]
    pub hd_grid: [u32; 2],
    /// Oil supply pressure (gauge) of the `hd` fidelity. Default 0.
    #[serde(default)]
    pub supply_pressure: Pressure,
    /// `hd` supply: a hole of this diameter fixed in the shell at `supply_hole_angle` (else the
    /// supply is a line on the maximum film, Raimondi & Boyd's inlet).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub supply_hole_diameter: Option<Length>,
    /// Shell angle of the supply hole, counterclockwise from the shell x axis. Default 90 deg.
    #[serde(default = "default_hole_angle")]
    pub supply_hole_angle: Angle,
    /// `hd` supply: a full circumferential groove of this width at mid-width.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub supply_groove_width: Option<Length>,
    /// Film temperature of the film fidelities: `{model: none}` (default) or
    /// `{model: heat_balance, mixing_factor, conductance, feed_flow, relaxation}`.
    #[serde(default, skip_serializing_if = "FilmThermalSpec::is_default")]
    pub thermal: FilmThermalSpec,
}

fn default_hole_angle() -> Angle {
    Angle(std::f64::consts::FRAC_PI_2)
}

impl JournalBearingSpec {
    /// A bearing of the given geometry (m) with every other parameter at its default.
    pub fn new(diameter: f64, width: f64, clearance: f64) -> Self {
        JournalBearingSpec {
            fidelity: Fidelity::default(),
            diameter: Length(diameter),
            width: Length(width),
            clearance: Length(clearance),
            friction_coefficient: default_friction_coefficient(),
            oil: default_oil(),
            journal_roughness: default_roughness(),
            shell_roughness: default_roughness(),
            eta_beta_sigma: default_eta_beta_sigma(),
            sigma_over_beta: default_sigma_over_beta(),
            effective_modulus: default_effective_modulus(),
            boundary_friction_coefficient: default_boundary_friction(),
            mobility: Mobility::default(),
            cavitation: CavitationModel::default(),
            hd_grid: default_hd_grid(),
            supply_pressure: Pressure(0.0),
            supply_hole_diameter: None,
            supply_hole_angle: default_hole_angle(),
            supply_groove_width: None,
            thermal: FilmThermalSpec::default(),
        }
    }
}

crate::ports! {
    inputs {
        load: input(Quantity::ForceVector, "force the journal exerts on the bearing shell, in a non-rotating frame (engine or cylinder frame)"),
        journal_speed: optional(Quantity::AngularVelocity, 0.0, "absolute angular velocity of the journal (open: 0, a journal that does not turn, like a piston pin)"),
        housing_speed: optional(Quantity::AngularVelocity, 0.0, "absolute angular velocity of the shell (the rod's for a big end); default 0"),
        housing_angle: optional(Quantity::Angle, 0.0, "orientation of the shell in the load frame (shell x axis from load x axis, counterclockwise); default 0"),
        oil_temperature: optional(Quantity::Temperature, f64::NAN, "oil temperature; open = the operating point's oil temperature"),
        crank_speed: optional(Quantity::AngularVelocity, f64::NAN, "crankshaft speed that drag_torque is referred to; open = the operating point's speed"),
    }
    outputs {
        friction_torque: output(Quantity::Torque, "friction torque on the journal, counterclockwise positive; opposes journal_speed - housing_speed"),
        friction_power: friction_power("total friction power: shear + squeeze + contact (revolute: mu |F| R |omega_rel|)"),
        drag_torque: output(Quantity::Torque, "friction_power / crank_speed: the torque the crankshaft supplies for this loss"),
        load_magnitude: diagnostic(Quantity::Force, "magnitude of the load"),
        load_angle: diagnostic(Quantity::Angle, "direction of the load in the shell frame, counterclockwise from the shell x axis, in [0, 2 pi)"),
        eccentricity: diagnostic(Quantity::Dimensionless, "eccentricity ratio e/c (NaN for revolute)"),
        eccentricity_x: diagnostic(Quantity::Dimensionless, "journal centre x / c in the load frame (for orbit plots; NaN for revolute)"),
        eccentricity_y: diagnostic(Quantity::Dimensionless, "journal centre y / c in the load frame"),
        attitude_angle: diagnostic(Quantity::Angle, "angle from the load line to the line of centres, counterclockwise, in (-pi, pi]"),
        min_film_thickness: diagnostic(Quantity::Length, "minimum film c (1 - eps) (NaN for revolute)"),
        peak_pressure: diagnostic(Quantity::Pressure, "peak film pressure (NaN for revolute)"),
        shear_power: diagnostic(Quantity::Power, "shear (Couette + load couple) friction power"),
        squeeze_power: diagnostic(Quantity::Power, "squeeze film power W . de/dt"),
        contact_power: diagnostic(Quantity::Power, "asperity contact friction power"),
        contact_force: diagnostic(Quantity::Force, "load carried by asperity contact"),
        regime: diagnostic(Quantity::Dimensionless, "0 hydrodynamic (h_min > 3 sigma), 1 mixed, 2 boundary (h_min < sigma); NaN for revolute"),
        solver_iterations: diagnostic(Quantity::Dimensionless, "film solves of the last hd centre-velocity solve (0 for the closed-form fidelities)"),
        side_flow: diagnostic(Quantity::VolumeFlow, "oil leaving at the bearing edges (qss, map: short-bearing Couette flow; hd; NaN for revolute)"),
        film_temperature: diagnostic(Quantity::Temperature, "temperature the film viscosity is taken at: the oil temperature, plus the heat-balance rise if on"),
    }
}

/// Catalogue entry.
pub const TYPE: BlockType = BlockType {
    tag: "journal_bearing",
    summary: "Journal bearing (main, big end, camshaft, pin): friction, film and orbit from the load",
    sources: "revolute: constant friction coefficient (001 table 2); qss: quasi-steady short bearing (004 eqs 7-9); \
              map: mobility method with shear, squeeze and Greenwood-Tripp contact (001 ch 5.1, 002 eqs 11-13); \
              hd: 2D Reynolds with JFO or Swift-Stieber cavitation, centre velocity from load equilibrium (000 eqs 4-13)",
    fidelities: &["revolute", "qss", "map", "hd"],
    default_group: Some(FrictionGroup::Crankshaft),
    ports: PORTS,
    example: "type: journal_bearing\ndiameter: 108 mm\nwidth: 37 mm\nclearance: 45 um\n",
    schema,
    roles: crate::block::Roles {
        report: crate::block::ReportFeeds {
            journal_bearing: Some(crate::block::BearingTraces {
                eccentricity_x: OUT.eccentricity_x,
                eccentricity_y: OUT.eccentricity_y,
                eccentricity: OUT.eccentricity,
                min_film_thickness: OUT.min_film_thickness,
                peak_pressure: OUT.peak_pressure,
            }),
            films: &[],
            solver_iterations: Some(OUT.solver_iterations),
        },
        ..crate::block::Roles::PLAIN
    },
};

fn schema(g: &mut SchemaGenerator) -> Schema {
    <JournalBearingSpec as JsonSchema>::json_schema(g)
}

/// Largest eccentricity ratio a `map` journal is allowed to reach; beyond it asperity contact
/// carries the load (a warning says so).
const MAX_ECCENTRICITY: f64 = 0.999;

#[typetag::serde(name = "journal_bearing")]
impl BlockSpec for JournalBearingSpec {
    fn build(&self, ctx: &BuildContext<'_>) -> Result<Box<dyn Block>, BuildError> {
        let diameter = require_positive("diameter", self.diameter.si())?;
        let width = require_positive("width", self.width.si())?;
        let clearance = require_positive("clearance", self.clearance.si())?;
        let radius = diameter / 2.0;
        if clearance / radius >= 0.01 {
            return Err(BuildError::param(
                "clearance",
                format!(
                    "radial clearance {:.3e} m is {:.4} of the journal radius {:.4} m: too large for a journal bearing",
                    clearance,
                    clearance / radius,
                    radius
                ),
            )
            .valid("a radial clearance below 0.01 of the journal radius (engine bearings run about 0.001)"));
        }
        let groove = match (self.supply_groove_width, self.supply_pressure.si()) {
            (Some(w), p) if p > 0.0 && w.si() > 0.0 && w.si() < width => Some((p, 0.5 * (width - w.si()))),
            _ => None,
        };
        let thermal = self.thermal.build(self.fidelity, groove)?;
        let film = || -> Result<Film, BuildError> {
            let geometry = BearingGeometry::new(radius, width, clearance)
                .map_err(|e| BuildError::param("clearance", e.to_string()))?;
            let sigma = composite_roughness(
                require_positive("journal_roughness", self.journal_roughness.si())?,
                require_positive("shell_roughness", self.shell_roughness.si())?,
            );
            let contact = GreenwoodTripp::from_roughness_parameters(
                sigma,
                require_positive("eta_beta_sigma", self.eta_beta_sigma.si())?,
                require_positive("sigma_over_beta", self.sigma_over_beta.si())?,
                require_positive("effective_modulus", self.effective_modulus.si())?,
            )
            .map_err(|e| BuildError::param("eta_beta_sigma", e.to_string()))?;
            Ok(Film {
                geometry,
                oil: ctx.oil("oil", &self.oil)?,
                contact,
                boundary_friction: require_non_negative(
                    "boundary_friction_coefficient",
                    self.boundary_friction_coefficient.si(),
                )?,
                samples: peak_samples(),
            })
        };
        let mut interface = Interface::from_table_named(&PORTS, |_| 0).single_section();
        let model = match self.fidelity {
            Fidelity::Revolute => Model::Revolute {
                friction_coefficient: require_non_negative("friction_coefficient", self.friction_coefficient.si())?,
            },
            Fidelity::Qss => Model::Qss(film()?),
            Fidelity::Map => {
                interface = interface.state("eccentricity_x", Quantity::Dimensionless);
                interface = interface.state("eccentricity_y", Quantity::Dimensionless);
                let mobility: Box<dyn MobilityModel> = match self.mobility {
                    Mobility::ShortBearing => Box::new(ShortBearingMobility { film: FilmExtent::HalfFilm }),
                    Mobility::Booker => Box::new(BookerApproximateMobility),
                    Mobility::HdTable => {
                        let [n_theta, n_z] = self.hd_grid;
                        if n_theta < 8 || n_z < 2 || n_z % 2 != 0 {
                            return Err(BuildError::param(
                                "hd_grid",
                                format!("{:?} is not a valid grid", self.hd_grid),
                            )
                            .valid("[circumferential nodes >= 8, even axial intervals >= 2], e.g. [48, 8]"));
                        }
                        let grid = GridSettings { n_theta: n_theta as usize, n_z: n_z as usize, use_symmetry: true };
                        let table = HdMobilityTable::cached(width / diameter, grid)
                            .map_err(|e| BuildError::param("mobility", e.to_string()))?;
                        Box::new(table)
                    }
                };
                Model::Map { film: film()?, mobility, viscosity_at: None }
            }
            Fidelity::Hd => {
                interface = interface.state("eccentricity_x", Quantity::Dimensionless);
                interface = interface.state("eccentricity_y", Quantity::Dimensionless);
                let [n_theta, n_z] = self.hd_grid;
                if n_theta < 8 || n_z < 2 || n_z % 2 != 0 {
                    return Err(BuildError::param("hd_grid", format!("{:?} is not a valid grid", self.hd_grid))
                        .valid("[circumferential nodes >= 8, even axial intervals >= 2], e.g. [48, 8]"));
                }
                let film = film()?;
                let geometry = HdGeometry { radius, length: width, radial_clearance: clearance };
                let viscosity = film.oil.viscosity(ctx.operating_point.oil_temperature);
                let mut problem = BearingProblem::plain(geometry, viscosity);
                problem.cavitation = match self.cavitation {
                    CavitationModel::Jfo => Cavitation::MassConserving,
                    CavitationModel::SwiftStieber => Cavitation::SwiftStieber,
                };
                let pressure = self.supply_pressure.si();
                problem.supply = match (self.supply_hole_diameter, self.supply_groove_width) {
                    (None, None) => Supply::MaxFilmLine { pressure },
                    (Some(d), None) => Supply::Hole(SupplyHole {
                        angle: self.supply_hole_angle.si(),
                        axial_position: 0.0,
                        diameter: require_positive("supply_hole_diameter", d.si())?,
                        pressure,
                    }),
                    (None, Some(w)) => {
                        let w = require_positive("supply_groove_width", w.si())?;
                        if w >= width {
                            return Err(BuildError::param(
                                "supply_groove_width",
                                "the groove is as wide as the bearing",
                            )
                            .valid("a width below the bearing width"));
                        }
                        Supply::CircumferentialGroove { width: w, pressure }
                    }
                    (Some(_), Some(_)) => {
                        return Err(BuildError::param(
                            "supply_groove_width",
                            "give a supply hole or a supply groove, not both",
                        ))
                    }
                };
                problem.grid = GridSettings { n_theta: n_theta as usize, n_z: n_z as usize, use_symmetry: true };
                let solver = ReynoldsSolver::new(problem).map_err(|e| BuildError::param("hd_grid", e.to_string()))?;
                Model::Hd(Box::new(HdModel {
                    film,
                    solver,
                    viscosity,
                    warm: None,
                    accepted_fill: None,
                    trial_fills: Vec::new(),
                }))
            }
        };
        let o = |n: &str| interface.output_named(n);
        let outputs = OutputIndex {
            friction_torque: o("friction_torque"),
            friction_power: o("friction_power"),
            drag_torque: o("drag_torque"),
            load_magnitude: o("load_magnitude"),
            load_angle: o("load_angle"),
            eccentricity: o("eccentricity"),
            eccentricity_x: o("eccentricity_x"),
            eccentricity_y: o("eccentricity_y"),
            attitude_angle: o("attitude_angle"),
            min_film_thickness: o("min_film_thickness"),
            peak_pressure: o("peak_pressure"),
            shear_power: o("shear_power"),
            squeeze_power: o("squeeze_power"),
            contact_power: o("contact_power"),
            contact_force: o("contact_force"),
            regime: o("regime"),
            solver_iterations: o("solver_iterations"),
            side_flow: o("side_flow"),
            film_temperature: o("film_temperature"),
        };
        Ok(Box::new(JournalBearing {
            name: ctx.block_name.to_string(),
            radius,
            model,
            in_load: interface.input_named("load"),
            in_journal_speed: interface.input_named("journal_speed"),
            in_housing_speed: interface.input_named("housing_speed"),
            in_housing_angle: interface.input_named("housing_angle"),
            in_oil_temperature: interface.input_named("oil_temperature"),
            in_crank_speed: interface.input_named("crank_speed"),
            out: outputs,
            interface,
            warnings: Vec::new(),
            clamped: false,
            last_rate: None,
            thermal,
        }))
    }

    fn oil_ref(&self) -> Option<&str> {
        self.fidelity.needs_oil().then_some(self.oil.as_str())
    }
}

/// Friction torque of a revolute joint with a constant friction coefficient: `T = -mu |F| R
/// sign(omega_rel)` (N.m, on the journal), zero at zero relative speed.
pub fn revolute_friction_torque(
    friction_coefficient: f64,
    load_magnitude: f64,
    radius: f64,
    relative_speed: f64,
) -> f64 {
    -sign(relative_speed) * friction_coefficient * load_magnitude * radius
}

/// What the film fidelities share: geometry, oil, asperity contact.
struct Film {
    geometry: BearingGeometry,
    oil: Arc<Oil>,
    contact: GreenwoodTripp,
    boundary_friction: f64,
    /// `(cos, sin)` of the angles the peak pressure is sampled at (3 deg apart; the peak is
    /// refined by a parabola through the largest sample and its neighbours).
    samples: [(f64, f64); PEAK_SAMPLES],
}

fn peak_samples() -> [(f64, f64); PEAK_SAMPLES] {
    std::array::from_fn(|k| {
        let (s, c) = (k as f64 * 2.0 * PI / PEAK_SAMPLES as f64).sin_cos();
        (c, s)
    })
}

impl Film {
    /// Lubrication regime from the film parameter `h_min / sigma`.
    fn regime(&self, min_film: f64) -> f64 {
        let lambda = min_film / self.contact.sigma;
        if lambda > 3.0 {
            0.0
        } else if lambda > 1.0 {
            1.0
        } else {
            2.0
        }
    }

    /// Peak pressure of the short-bearing film (module doc of `physics::mobility`): at mid-width
    /// `p = 1.5 eta L^2 max(0, -V . m(theta)) / h(theta)^3`, with `V` the squeeze velocity
    /// `de/dt - omega_bar z x e` and `m` the unit vector at `theta` from the line of centres;
    /// the largest of 120 samples, refined by the parabola through it and its neighbours.
    ///
    /// The samples are visited outwards from the minimum film (`theta = pi`, where `h` is
    /// smallest), and the search stops once `1.5 eta L^2 |V| / h^3`, a bound on every sample
    /// further out (`h` grows away from the minimum film and `-V . m <= |V|`), falls below the
    /// largest sample so far: the same sample is found as by visiting all 120 (ties go to the
    /// lower index, as in index order), usually after a few tens.
    fn short_bearing_peak_pressure(&self, viscosity: f64, eps: [f64; 2], velocity: [f64; 2], omega_bar: f64) -> f64 {
        let film = SqueezePressure::new(&self.geometry, viscosity, eps, velocity, omega_bar);
        let n = self.samples.len();
        let (mut k, mut pk) = (0, 0.0);
        let visit = |i: usize, k: &mut usize, pk: &mut f64| {
            let value = film.at(self.samples[i]);
            if value > *pk || (value == *pk && value > 0.0 && i < *k) {
                (*k, *pk) = (i, value);
            }
        };
        let middle = n / 2;
        for offset in 0..=middle {
            let (below, above) = (middle - offset, (middle + offset) % n);
            // The thinner film of the pair (their cosines agree up to rounding).
            let cos = self.samples[below].0.min(self.samples[above].0);
            if film.bound(cos) < pk {
                break;
            }
            visit(below, &mut k, &mut pk);
            if above != below {
                visit(above, &mut k, &mut pk);
            }
        }
        self.refined_peak(&film, k, pk)
    }

    /// The parabola's vertex through sample `k` (value `pk`, the largest) and its neighbours.
    fn refined_peak(&self, film: &SqueezePressure, k: usize, pk: f64) -> f64 {
        if pk <= 0.0 {
            return 0.0;
        }
        let n = self.samples.len();
        let (pm, pp) = (film.at(self.samples[(k + n - 1) % n]), film.at(self.samples[(k + 1) % n]));
        let curvature = pm - 2.0 * pk + pp;
        if curvature < 0.0 {
            // Vertex of the parabola through the three samples.
            pk - (pp - pm) * (pp - pm) / (8.0 * curvature)
        } else {
            pk
        }
    }

    /// [`Film::short_bearing_peak_pressure`] by visiting every sample in index order (the
    /// reference the pruned search is tested against).
    #[cfg(test)]
    fn short_bearing_peak_pressure_all_samples(
        &self,
        viscosity: f64,
        eps: [f64; 2],
        velocity: [f64; 2],
        omega_bar: f64,
    ) -> f64 {
        let film = SqueezePressure::new(&self.geometry, viscosity, eps, velocity, omega_bar);
        let (mut k, mut pk) = (0, 0.0);
        for (i, &cs) in self.samples.iter().enumerate() {
            let v = film.at(cs);
            if v > pk {
                (k, pk) = (i, v);
            }
        }
        self.refined_peak(&film, k, pk)
    }
}

/// The short-bearing squeeze-film pressure at the mid-plane of [`Film::short_bearing_peak_pressure`]
/// as a function of the angle from the line of centres: `1.5 eta L^2 max(0, -V . m) / h^3`.
struct SqueezePressure {
    /// `V` along and across the line of centres, m/s.
    along: f64,
    across: f64,
    magnitude: f64,
    clearance: f64,
    coefficient: f64,
    /// `1.5 eta L^2 |V|` (padded by 1e-9 against rounding).
    speed_bound: f64,
}

impl SqueezePressure {
    fn new(g: &BearingGeometry, viscosity: f64, eps: [f64; 2], velocity: [f64; 2], omega_bar: f64) -> SqueezePressure {
        let c = g.clearance;
        let v = [velocity[0] + omega_bar * eps[1] * c, velocity[1] - omega_bar * eps[0] * c];
        let magnitude = (eps[0] * eps[0] + eps[1] * eps[1]).sqrt();
        let e_hat = if magnitude > 0.0 { [eps[0] / magnitude, eps[1] / magnitude] } else { [1.0, 0.0] };
        let t_hat = [-e_hat[1], e_hat[0]];
        let (along, across) = (v[0] * e_hat[0] + v[1] * e_hat[1], v[0] * t_hat[0] + v[1] * t_hat[1]);
        let coefficient = 1.5 * viscosity * g.length * g.length;
        SqueezePressure {
            along,
            across,
            magnitude,
            clearance: c,
            coefficient,
            speed_bound: coefficient * (along * along + across * across).sqrt() * (1.0 + 1e-9),
        }
    }

    /// The pressure at the angle whose (cos, sin) from the line of centres is given, Pa.
    fn at(&self, (cos, sin): (f64, f64)) -> f64 {
        let g_theta = self.along * cos + self.across * sin;
        if g_theta < 0.0 {
            let h = self.clearance * (1.0 + self.magnitude * cos);
            self.coefficient * (-g_theta) / (h * h * h)
        } else {
            0.0
        }
    }

    /// An upper bound of the pressure at every angle whose film is at least that at `cos`
    /// (`-V . m <= |V|`).
    fn bound(&self, cos: f64) -> f64 {
        let h = self.clearance * (1.0 + self.magnitude * cos) * (1.0 - 1e-12);
        self.speed_bound / (h * h * h)
    }
}

/// Number of angles the short-bearing peak pressure is sampled at.
const PEAK_SAMPLES: usize = 120;

/// The fidelity's runtime model.
enum Model {
    Revolute {
        friction_coefficient: f64,
    },
    Qss(Film),
    Map {
        film: Film,
        mobility: Box<dyn MobilityModel>,
        /// The last `(film temperature, viscosity)`: the temperature rarely changes between
        /// evaluations, and the viscosity law costs an exponential.
        viscosity_at: Option<(f64, f64)>,
    },
    Hd(Box<HdModel>),
}

/// The `hd` fidelity: the 2D film solver, its viscosity and its warm start.
struct HdModel {
    film: Film,
    solver: ReynoldsSolver,
    viscosity: f64,
    /// The last solution, warm start of the next solve.
    warm: Option<CentreVelocitySolution>,
    /// Transient JFO film: the film of the last accepted step (time, film), the history of
    /// the next step's solves.
    accepted_fill: Option<(f64, FilmField)>,
    /// Transient JFO film: the films evaluated since the last accepted step, by time (the
    /// step start, then the Heun predictor at the step end); `end_step` promotes the one at
    /// the step's start time.
    trial_fills: Vec<(f64, FilmField)>,
}

/// The fill history of a solve at `time`: the latest film before it, among the films of the
/// current step (`trials`: the Heun predictor at the step end takes the step start's) and the
/// last accepted one. `None` (a quasi-steady solve) at the first evaluation of a run.
fn fill_history<'a>(
    trials: &'a [(f64, FilmField)],
    accepted: &'a Option<(f64, FilmField)>,
    time: f64,
) -> Option<FillHistory<'a>> {
    trials
        .iter()
        .chain(accepted.iter())
        .filter(|(t, _)| *t < time)
        .max_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(t, field)| FillHistory { field, dt: time - t })
}

impl HdModel {
    /// Keep the film evaluated at `time` (replacing one at the same time).
    fn record_fill(&mut self, time: f64, field: &FilmField) {
        if self.solver.problem().cavitation != Cavitation::MassConserving {
            return;
        }
        match self.trial_fills.iter_mut().find(|(t, _)| t.to_bits() == time.to_bits()) {
            Some(slot) => slot.1.clone_from(field),
            None => self.trial_fills.push((time, field.clone())),
        }
    }

    /// The step that started at `time` is accepted: its start film is the history from now on.
    fn accept_fill(&mut self, time: f64) {
        if let Some(i) = self.trial_fills.iter().position(|(t, _)| t.to_bits() == time.to_bits()) {
            self.accepted_fill = Some(self.trial_fills.swap_remove(i));
        }
        self.trial_fills.clear();
    }
}

/// Output indices, looked up once.
struct OutputIndex {
    friction_torque: usize,
    friction_power: usize,
    drag_torque: usize,
    load_magnitude: usize,
    load_angle: usize,
    eccentricity: usize,
    eccentricity_x: usize,
    eccentricity_y: usize,
    attitude_angle: usize,
    min_film_thickness: usize,
    peak_pressure: usize,
    shear_power: usize,
    squeeze_power: usize,
    contact_power: usize,
    contact_force: usize,
    regime: usize,
    solver_iterations: usize,
    side_flow: usize,
    film_temperature: usize,
}

/// The built bearing.
struct JournalBearing {
    name: String,
    interface: Interface,
    radius: f64,
    model: Model,
    in_load: usize,
    in_journal_speed: usize,
    in_housing_speed: usize,
    in_housing_angle: usize,
    in_oil_temperature: usize,
    in_crank_speed: usize,
    out: OutputIndex,
    warnings: Vec<BlockWarning>,
    clamped: bool,
    /// The state and state rate of the last evaluation: `derivatives` follows `compute` at the
    /// same state, so it reuses the rate instead of solving again.
    last_rate: Option<([f64; 2], [f64; 2])>,
    /// The film heat balance, if on.
    thermal: Option<FilmThermal>,
}

/// Everything a fidelity computes in one evaluation.
#[derive(Clone, Copy)]
struct Evaluation {
    friction_torque: f64,
    friction_power: f64,
    eps: [f64; 2],
    min_film: f64,
    peak_pressure: f64,
    shear: f64,
    squeeze: f64,
    contact: f64,
    contact_force: f64,
    regime: f64,
    /// Journal-centre velocity / c (the state derivative of `map`).
    eps_rate: [f64; 2],
    /// Film solves (hd).
    iterations: f64,
    /// Side flow, m3/s.
    side_flow: f64,
}

fn err(e: impl std::fmt::Display) -> BlockError {
    BlockError::new(e.to_string())
}

/// The state `x` as an eccentricity vector, held inside the clearance.
fn clamp_eps(x: &[f64]) -> [f64; 2] {
    let m = x[0].hypot(x[1]);
    if m > MAX_ECCENTRICITY {
        [x[0] * MAX_ECCENTRICITY / m, x[1] * MAX_ECCENTRICITY / m]
    } else {
        [x[0], x[1]]
    }
}

impl JournalBearing {
    fn evaluate(&mut self, ctx: &StepContext, x: &[f64], inputs: &Inputs<'_>) -> Result<Evaluation, BlockError> {
        // The first step runs at the quasi-steady start that `end_step` then sets as the state
        // (a far-off fixed start is where a JFO centre-velocity solve fails).
        let start = if ctx.cycle == 0 && ctx.step == 0 { self.quasi_steady_start(ctx, inputs) } else { None };
        let x = start.as_ref().map_or(x, |s| &s[..]);
        let load = inputs.vector(self.in_load);
        let omega_j = inputs.get(self.in_journal_speed);
        let omega_h = inputs.get(self.in_housing_speed);
        let relative_speed = omega_j - omega_h;
        let temperature = inputs.get_or(self.in_oil_temperature, ctx.operating_point.oil_temperature)
            + self.thermal.as_ref().map_or(0.0, FilmThermal::rise);
        let housing_angle = inputs.get(self.in_housing_angle);
        match &mut self.model {
            Model::Revolute { friction_coefficient } => {
                let t = revolute_friction_torque(
                    *friction_coefficient,
                    load[0].hypot(load[1]),
                    self.radius,
                    relative_speed,
                );
                let p = (t * relative_speed).abs();
                Ok(Evaluation {
                    friction_torque: t,
                    friction_power: p,
                    eps: [f64::NAN; 2],
                    min_film: f64::NAN,
                    peak_pressure: f64::NAN,
                    shear: p,
                    squeeze: 0.0,
                    contact: 0.0,
                    contact_force: f64::NAN,
                    regime: f64::NAN,
                    eps_rate: [0.0; 2],
                    iterations: 0.0,
                    side_flow: f64::NAN,
                })
            }
            Model::Qss(film) => {
                let viscosity = film.oil.viscosity(temperature);
                let q = quasi_steady(&film.geometry, viscosity, load, omega_j, omega_h, 0.0).map_err(err)?;
                let c = film.geometry.clearance;
                let eps = [q.eccentricity[0] / c, q.eccentricity[1] / c];
                let fc = asperity_contact_force(&film.geometry, eps, &film.contact).map_err(err)?;
                let contact_force = fc[0].hypot(fc[1]);
                let contact_torque = -sign(relative_speed) * film.boundary_friction * contact_force * self.radius;
                let contact = (contact_torque * relative_speed).abs();
                let shear = q.dissipated_power.max(0.0);
                Ok(Evaluation {
                    friction_torque: q.torque_on_journal + contact_torque,
                    friction_power: shear + contact,
                    eps,
                    min_film: q.minimum_film,
                    peak_pressure: q.peak_pressure,
                    shear,
                    squeeze: 0.0,
                    contact,
                    contact_force,
                    regime: film.regime(q.minimum_film),
                    eps_rate: [0.0; 2],
                    iterations: 0.0,
                    side_flow: q.side_flow,
                })
            }
            Model::Map { film, mobility, viscosity_at } => {
                let viscosity = match *viscosity_at {
                    Some((t, mu)) if t.to_bits() == temperature.to_bits() => mu,
                    _ => {
                        let mu = film.oil.viscosity(temperature);
                        *viscosity_at = Some((temperature, mu));
                        mu
                    }
                };
                let eps = clamp_eps(x);
                let (velocity, fc) = mixed_lubrication_velocity(
                    mobility.as_ref(),
                    eps,
                    load,
                    omega_j,
                    omega_h,
                    &film.geometry,
                    viscosity,
                    &film.contact,
                )
                .map_err(err)?;
                let contact_force = (fc[0] * fc[0] + fc[1] * fc[1]).sqrt();
                let film_load = [load[0] - fc[0], load[1] - fc[1]];
                let f = bearing_friction(
                    &film.geometry,
                    viscosity,
                    eps,
                    velocity,
                    film_load,
                    omega_j,
                    omega_h,
                    AsperityFriction { normal_force: contact_force, coefficient: film.boundary_friction },
                )
                .map_err(err)?;
                let c = film.geometry.clearance;
                let magnitude = (eps[0] * eps[0] + eps[1] * eps[1]).sqrt();
                let min_film = c * (1.0 - magnitude);
                let omega_bar = 0.5 * (omega_j + omega_h);
                Ok(Evaluation {
                    friction_torque: f.torque_on_journal,
                    friction_power: f.total().max(0.0),
                    eps,
                    min_film,
                    peak_pressure: film.short_bearing_peak_pressure(viscosity, eps, velocity, omega_bar),
                    shear: f.shear(),
                    squeeze: f.squeeze,
                    contact: f.contact,
                    contact_force,
                    regime: film.regime(min_film),
                    eps_rate: [velocity[0] / c, velocity[1] / c],
                    iterations: 0.0,
                    side_flow: short_bearing_side_flow(&film.geometry, magnitude, wedge_speed(omega_j, omega_h, 0.0))
                        .map_err(err)?,
                })
            }
            Model::Hd(hd) => {
                let eps = clamp_eps(x);
                let viscosity = hd.film.oil.viscosity(temperature);
                if (viscosity / hd.viscosity - 1.0).abs() > 1e-12 {
                    let mut problem = *hd.solver.problem();
                    problem.lubricant.viscosity = viscosity;
                    hd.solver = ReynoldsSolver::new(problem).map_err(err)?;
                    hd.viscosity = viscosity;
                    hd.warm = None;
                }
                let c = hd.film.geometry.clearance;
                let magnitude = eps[0].hypot(eps[1]).max(1e-9);
                let big_psi = eps[1].atan2(eps[0]);
                let (sin_h, cos_h) = housing_angle.sin_cos();
                // Asperity contact carries part of the load; the film the rest.
                let fc = asperity_contact_force(&hd.film.geometry, eps, &hd.film.contact).map_err(err)?;
                let film_load = [load[0] - fc[0], load[1] - fc[1]];
                let load_h =
                    [film_load[0] * cos_h + film_load[1] * sin_h, -film_load[0] * sin_h + film_load[1] * cos_h];
                let hd = &mut **hd;
                let flooded;
                let mut history = fill_history(&hd.trial_fills, &hd.accepted_fill, ctx.time);
                if history.is_none() && hd.solver.problem().cavitation == Cavitation::MassConserving {
                    // The first evaluation of a run: the bearing was flooded a step earlier.
                    flooded = hd.solver.flooded_field();
                    history = Some(FillHistory { field: &flooded, dt: ctx.step_time });
                }
                let cv = hd
                    .solver
                    .solve_centre_velocity_transient(
                        magnitude,
                        big_psi - housing_angle,
                        HdSpeeds { journal: omega_j, housing: omega_h },
                        load_h,
                        hd.warm.as_ref(),
                        history,
                    )
                    .map_err(|e| {
                        let fed = !matches!(hd.solver.problem().supply, Supply::MaxFilmLine { .. });
                        if hd.solver.problem().cavitation == Cavitation::MassConserving && !fed {
                            BlockError::new(format!(
                                "{e}; the mass-conserving (jfo) film has no oil feed but Raimondi and Boyd's supply \
                                 line on the maximum film, which starves it when the line of centres \
                                 whirls: give the bearing its feed (supply_groove_width or supply_hole_diameter \
                                 with supply_pressure)"
                            ))
                        } else {
                            err(e)
                        }
                    })?;
                hd.record_fill(ctx.time, &cv.solution.field);
                let eps_dot = cv.eccentricity_rate / c;
                let big_psi_dot = cv.line_of_centres_rate + omega_h;
                let rate = [
                    eps_dot * big_psi.cos() - magnitude * big_psi_dot * big_psi.sin(),
                    eps_dot * big_psi.sin() + magnitude * big_psi_dot * big_psi.cos(),
                ];
                let contact_force = fc[0].hypot(fc[1]);
                let contact_torque = -sign(relative_speed) * hd.film.boundary_friction * contact_force * self.radius;
                let contact = (contact_torque * relative_speed).abs();
                let squeeze = film_load[0] * rate[0] * c + film_load[1] * rate[1] * c;
                let sol = &cv.solution;
                let total_film = sol.power_loss_fractional.max(0.0);
                let min_film = c * (1.0 - magnitude);
                let e = Evaluation {
                    friction_torque: sol.journal_torque_fractional + contact_torque,
                    friction_power: total_film + contact,
                    eps,
                    min_film,
                    peak_pressure: sol.peak.pressure,
                    shear: total_film - squeeze,
                    squeeze,
                    contact,
                    contact_force,
                    regime: hd.film.regime(min_film),
                    eps_rate: rate,
                    iterations: cv.film_solves as f64,
                    side_flow: sol.side_flow,
                };
                hd.warm = Some(cv);
                Ok(e)
            }
        }
    }
}

/// The film of a film fidelity.
fn film_of(model: &Model) -> Option<&Film> {
    match model {
        Model::Qss(film) | Model::Map { film, .. } => Some(film),
        Model::Hd(hd) => Some(&hd.film),
        Model::Revolute { .. } => None,
    }
}

impl JournalBearing {
    /// Pass the accepted step to the film heat balance (`blocks::bearing_thermal`).
    fn update_film_temperature(&mut self, ctx: &StepContext, supply: f64) -> Result<(), BlockError> {
        let (Some(t), Some(film)) = (self.thermal.as_mut(), film_of(&self.model)) else { return Ok(()) };
        t.end_step(ctx, supply, &film.oil)
            .map_err(|m| BlockError::new(format!("film heat balance of `{}`: {m}", self.name)))
    }
}

impl JournalBearing {
    /// The initial journal centre of `map` and `hd`: after the first step, the state is set to
    /// the quasi-steady short-bearing position (004 eqs 7-9) of that step's load, where the
    /// short-bearing mobility's squeeze velocity vanishes, instead of the fixed start of
    /// `initial_states`; the orbit then settles in fewer cycles. `None` (the state is kept) for
    /// the other fidelities, a zero load or a position the film cannot reach.
    fn quasi_steady_start(&self, ctx: &StepContext, inputs: &Inputs<'_>) -> Option<[f64; 2]> {
        let film = match &self.model {
            Model::Map { film, .. } => film,
            Model::Hd(hd) => &hd.film,
            _ => return None,
        };
        let load = inputs.vector(self.in_load);
        let temperature = inputs.get_or(self.in_oil_temperature, ctx.operating_point.oil_temperature);
        let viscosity = film.oil.viscosity(temperature);
        let (omega_j, omega_h) = (inputs.get(self.in_journal_speed), inputs.get(self.in_housing_speed));
        let q = quasi_steady(&film.geometry, viscosity, load, omega_j, omega_h, 0.0).ok()?;
        let c = film.geometry.clearance;
        let eps = [q.eccentricity[0] / c, q.eccentricity[1] / c];
        let m = eps[0].hypot(eps[1]);
        (m.is_finite() && m > 0.0 && m < QUASI_STEADY_START_LIMIT).then_some(eps)
    }
}

/// The largest eccentricity ratio a quasi-steady start is taken at (near contact the orbit
/// starts from `initial_states` instead).
const QUASI_STEADY_START_LIMIT: f64 = 0.95;

impl Block for JournalBearing {
    fn interface(&self) -> &Interface {
        &self.interface
    }

    fn phase_shiftable(&self) -> bool {
        true
    }

    fn default_group(&self) -> Option<FrictionGroup> {
        Some(FrictionGroup::Crankshaft)
    }

    /// The journal starts off centre, towards -y (where engine loads mostly push it); after the
    /// first step it moves to the quasi-steady position of that step's load (`end_step`), and
    /// the first cycles settle the orbit.
    fn initial_states(&self, x: &mut [f64]) {
        if x.len() == 2 {
            x[0] = 0.0;
            x[1] = -0.3;
        }
    }

    fn cost(&self) -> Cost {
        match self.model {
            Model::Map { .. } => Cost::Micros(3.0),
            Model::Hd(_) => Cost::Micros(500.0),
            _ => Cost::Cheap,
        }
    }

    fn compute(
        &mut self,
        _section: usize,
        ctx: &StepContext,
        x: &[f64],
        inputs: Inputs<'_>,
        outputs: &mut Outputs<'_>,
    ) -> Result<(), BlockError> {
        let [fx, fy] = inputs.vector(self.in_load);
        let housing_angle = inputs.get(self.in_housing_angle);
        let crank_speed = inputs.get_or(self.in_crank_speed, ctx.operating_point.speed);
        let load_magnitude = fx.hypot(fy);
        let load_angle = (fy.atan2(fx) - housing_angle).rem_euclid(2.0 * PI);
        let e = self.evaluate(ctx, x, &inputs)?;
        if x.len() == 2 {
            self.last_rate = Some(([x[0], x[1]], e.eps_rate));
        }
        let drag_torque = if e.friction_power == 0.0 {
            0.0
        } else if crank_speed != 0.0 && crank_speed.is_finite() {
            e.friction_power / crank_speed
        } else {
            return Err(BlockError::new(format!(
                "friction power {} W cannot be referred to a crank speed of {crank_speed} rad/s",
                e.friction_power
            )));
        };
        let magnitude = e.eps[0].hypot(e.eps[1]);
        let attitude = if magnitude > 0.0 && load_magnitude > 0.0 {
            let a = e.eps[1].atan2(e.eps[0]) - fy.atan2(fx);
            (a + PI).rem_euclid(2.0 * PI) - PI
        } else {
            f64::NAN
        };
        let o = &self.out;
        outputs.set(o.friction_torque, e.friction_torque);
        outputs.set(o.friction_power, e.friction_power);
        outputs.set(o.drag_torque, drag_torque);
        outputs.set(o.load_magnitude, load_magnitude);
        outputs.set(o.load_angle, load_angle);
        outputs.set(o.eccentricity, magnitude);
        outputs.set(o.eccentricity_x, e.eps[0]);
        outputs.set(o.eccentricity_y, e.eps[1]);
        outputs.set(o.attitude_angle, attitude);
        outputs.set(o.min_film_thickness, e.min_film);
        outputs.set(o.peak_pressure, e.peak_pressure);
        outputs.set(o.shear_power, e.shear);
        outputs.set(o.squeeze_power, e.squeeze);
        outputs.set(o.contact_power, e.contact);
        outputs.set(o.contact_force, e.contact_force);
        outputs.set(o.regime, e.regime);
        outputs.set(o.solver_iterations, e.iterations);
        outputs.set(o.side_flow, e.side_flow);
        let supply = inputs.get_or(self.in_oil_temperature, ctx.operating_point.oil_temperature);
        let rise = match &mut self.thermal {
            Some(t) => {
                // The first evaluation of a step is at its start (the integrator's predictor
                // follows): that is the one the cycle means take.
                if t.is_new_step(ctx) {
                    let feed = match (t.groove(), film_of(&self.model)) {
                        (Some((pressure, land)), Some(film)) => groove_feed_flow(
                            pressure,
                            self.radius,
                            film.geometry.clearance,
                            magnitude,
                            land,
                            film.oil.viscosity(supply + t.rise()),
                        ),
                        _ => 0.0,
                    };
                    t.record(e.friction_power, e.side_flow + feed);
                }
                t.rise()
            }
            None => 0.0,
        };
        outputs.set(o.film_temperature, supply + rise);
        Ok(())
    }

    fn derivatives(
        &mut self,
        ctx: &StepContext,
        x: &[f64],
        inputs: Inputs<'_>,
        dx: &mut [f64],
    ) -> Result<(), BlockError> {
        if let Model::Map { .. } | Model::Hd(_) = self.model {
            let rate = match self.last_rate {
                Some((at, rate)) if at[0].to_bits() == x[0].to_bits() && at[1].to_bits() == x[1].to_bits() => rate,
                _ => self.evaluate(ctx, x, &inputs)?.eps_rate,
            };
            dx[0] = rate[0];
            dx[1] = rate[1];
        }
        Ok(())
    }

    fn end_step(&mut self, ctx: &StepContext, x: &mut [f64], inputs: Inputs<'_>) -> Result<(), BlockError> {
        if self.thermal.is_some() {
            let supply = inputs.get_or(self.in_oil_temperature, ctx.operating_point.oil_temperature);
            self.update_film_temperature(ctx, supply)?;
        }
        if ctx.cycle == 0 && ctx.step == 0 {
            if let Some(start) = self.quasi_steady_start(ctx, &inputs) {
                x[0] = start[0];
                x[1] = start[1];
            }
        }
        if let Model::Hd(hd) = &mut self.model {
            hd.accept_fill(ctx.time);
        }
        if let Model::Map { .. } | Model::Hd(_) = self.model {
            let m = x[0].hypot(x[1]);
            if !m.is_finite() {
                return Err(BlockError::new(format!("journal centre of `{}` is not finite", self.name)));
            }
            if m > MAX_ECCENTRICITY {
                x[0] *= MAX_ECCENTRICITY / m;
                x[1] *= MAX_ECCENTRICITY / m;
                if !self.clamped {
                    self.clamped = true;
                    self.warnings.push(BlockWarning {
                        message: format!(
                            "the journal reached the clearance (e/c = {MAX_ECCENTRICITY}) at {:.1} deg: asperity contact \
                             carries the load",
                            ctx.crank_angle.to_degrees()
                        ),
                    });
                }
            }
        }
        Ok(())
    }

    fn take_warnings(&mut self) -> Vec<BlockWarning> {
        std::mem::take(&mut self.warnings)
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::physics::oil::Oil;
    use std::sync::Arc;

    pub(crate) use crate::test_support::operating_point;

    /// A step context past the first step (the first runs at the quasi-steady start).
    pub(crate) fn step(speed: f64) -> StepContext {
        StepContext {
            time: 0.0,
            crank_angle: 0.0,
            cycle_angle: 4.0 * PI,
            step_angle: 0.5f64.to_radians(),
            step_time: 0.5f64.to_radians() / speed,
            cycle: 0,
            step: 1,
            operating_point: operating_point(speed),
        }
    }

    fn build(yaml: &str) -> Result<Box<dyn Block>, BuildError> {
        let spec: Box<dyn BlockSpec> = serde_yaml::from_str(yaml).expect("spec parses");
        let oils = |_: &str| -> Option<Arc<Oil>> { None };
        let read = |_: &str| -> Result<String, String> { Err("no data".into()) };
        let ctx = BuildContext {
            block_name: "main1",
            operating_point: operating_point(125.0),
            strokes: 4,
            oils: &oils,
            read_data: &read,
        };
        spec.build(&ctx)
    }

    /// Run every section once with `inputs` (in input order, vectors as two numbers).
    pub(crate) fn run(block: &mut dyn Block, ctx: &StepContext, inputs: &[f64]) -> Vec<f64> {
        let iface = block.interface().clone();
        let mut offsets = Vec::new();
        let mut o = 0;
        for p in &iface.inputs {
            offsets.push(o);
            o += p.quantity.width();
        }
        assert_eq!(o, inputs.len());
        let mut out_offsets = Vec::new();
        let mut n = 0;
        for p in &iface.outputs {
            out_offsets.push(n);
            n += p.quantity.width();
        }
        let mut values = vec![f64::NAN; n];
        for s in 0..iface.sections.len() {
            let mut outputs = Outputs::new(&mut values, &out_offsets);
            block.compute(s, ctx, &[], Inputs::new(inputs, &offsets), &mut outputs).unwrap();
        }
        values
    }

    #[test]
    fn example_builds_and_matches_closed_form() {
        let mut b = build(TYPE.example).unwrap();
        assert_eq!(b.default_group(), Some(FrictionGroup::Crankshaft));
        // load (3000, 4000) N, journal 125 rad/s, housing open.
        let ctx = step(125.0);
        let out = run(b.as_mut(), &ctx, &[3000.0, 4000.0, 125.0, 0.0, 0.0, f64::NAN, f64::NAN]);
        let torque = -0.0015 * 5000.0 * 0.054;
        assert!((out[0] - torque).abs() < 1e-12, "{}", out[0]);
        assert!((out[1] - 0.0015 * 5000.0 * 0.054 * 125.0).abs() < 1e-9);
        assert!((out[2] - 0.0015 * 5000.0 * 0.054).abs() < 1e-12);
        assert_eq!(out[3], 5000.0);
        assert!((out[4] - (4000f64).atan2(3000.0)).abs() < 1e-15);
    }

    #[test]
    fn big_end_relative_speed_housing_angle_and_drag() {
        let mut b = build(
            "type: journal_bearing\nfidelity: revolute\ndiameter: 99 mm\nwidth: 47 mm\nclearance: 50 um\nfriction_coefficient: 0.002\n",
        )
        .unwrap();
        let ctx = step(200.0);
        // Housing faster than the journal: the torque on the journal is positive.
        let out = run(b.as_mut(), &ctx, &[0.0, -1000.0, 100.0, 130.0, PI / 2.0, f64::NAN, 150.0]);
        let t = 0.002 * 1000.0 * 0.0495;
        assert!((out[0] - t).abs() < 1e-12);
        assert!((out[1] - t * 30.0).abs() < 1e-9);
        assert!((out[2] - t * 30.0 / 150.0).abs() < 1e-12);
        // Load along -y in the load frame, shell rotated by +90 deg: load at 180 deg in the shell.
        assert!((out[4] - PI).abs() < 1e-12, "{}", out[4]);
    }

    #[test]
    fn no_relative_rotation_no_loss() {
        let mut b = build(TYPE.example).unwrap();
        let out = run(b.as_mut(), &step(100.0), &[10.0, 0.0, 50.0, 50.0, 0.0, f64::NAN, 0.0]);
        assert_eq!(out[0], 0.0);
        assert_eq!(out[1], 0.0);
        assert_eq!(out[2], 0.0);
    }

    fn build_err(yaml: &str) -> BuildError {
        match build(yaml) {
            Ok(_) => panic!("spec should not build:\n{yaml}"),
            Err(e) => e,
        }
    }

    #[test]
    fn rejects_bad_geometry() {
        let e = build_err("type: journal_bearing\ndiameter: 108 mm\nwidth: 37 mm\nclearance: 0.6 mm\n");
        assert_eq!(e.param.as_deref(), Some("clearance"));
        assert!(e.message.contains("0.0111"), "{}", e.message);
        let e = build_err("type: journal_bearing\ndiameter: -1 mm\nwidth: 37 mm\nclearance: 40 um\n");
        assert_eq!(e.param.as_deref(), Some("diameter"));
        let e = build_err("type: journal_bearing\ndiameter: 100 mm\nwidth: 0 mm\nclearance: 40 um\n");
        assert_eq!(e.param.as_deref(), Some("width"));
        let e = build_err(
            "type: journal_bearing\ndiameter: 100 mm\nwidth: 30 mm\nclearance: 40 um\nfriction_coefficient: -0.1\n",
        );
        assert_eq!(e.param.as_deref(), Some("friction_coefficient"));
        assert!(serde_yaml::from_str::<Box<dyn BlockSpec>>(
            "type: journal_bearing\ndiameter: 100 mm\nwidth: 30 mm\nclearance: 40 um\nfidelity: magic\n"
        )
        .is_err());
    }

    #[test]
    fn revolute_does_not_need_oil() {
        let spec: Box<dyn BlockSpec> = serde_yaml::from_str(TYPE.example).unwrap();
        assert_eq!(spec.oil_ref(), None);
    }

    #[test]
    fn schema_and_yaml_round_trip() {
        let schema = (TYPE.schema)(&mut schemars::SchemaGenerator::default());
        let text = serde_json::to_string(&schema).unwrap();
        assert!(text.contains("\"clearance\""), "{text}");
        assert!(text.contains("\"friction_coefficient\""), "{text}");
        assert!(text.contains("\"fidelity\""), "{text}");
        let spec: Box<dyn BlockSpec> = serde_yaml::from_str(TYPE.example).unwrap();
        let printed = serde_yaml::to_string(&spec).unwrap();
        assert!(printed.starts_with(&format!("type: {}", TYPE.tag)), "{printed}");
        let again: Box<dyn BlockSpec> = serde_yaml::from_str(&printed).unwrap();
        assert_eq!(serde_yaml::to_string(&again).unwrap(), printed);
    }

    fn build_with_oil(yaml: &str) -> Box<dyn Block> {
        crate::test_support::build_block(yaml, "SAE 15W-40", 125.0)
    }

    fn run_with_state(block: &mut dyn Block, ctx: &StepContext, x: &[f64], inputs: &[f64]) -> Vec<f64> {
        let iface = block.interface().clone();
        let offsets: Vec<usize> = (0..iface.inputs.len())
            .scan(0, |o, i| {
                let here = *o;
                *o += iface.inputs[i].quantity.width();
                Some(here)
            })
            .collect();
        let out_offsets: Vec<usize> = (0..iface.outputs.len())
            .scan(0, |o, i| {
                let here = *o;
                *o += iface.outputs[i].quantity.width();
                Some(here)
            })
            .collect();
        let n: usize = iface.outputs.iter().map(|p| p.quantity.width()).sum();
        let mut values = vec![f64::NAN; n];
        let mut outputs = Outputs::new(&mut values, &out_offsets);
        block.compute(0, ctx, x, Inputs::new(inputs, &offsets), &mut outputs).unwrap();
        values
    }

    const GEOMETRY: &str = "diameter: 108 mm\nwidth: 37 mm\nclearance: 45 um\n";

    /// Under a steady load the `map` journal settles where the `qss` short bearing puts it (the
    /// short-bearing mobility is exact, so its fixed point is the Ocvirk equilibrium), with the
    /// same friction: the fidelities agree on the same loads.
    #[test]
    fn map_settles_at_the_qss_equilibrium_under_a_steady_load() {
        let mut qss = build_with_oil(&format!("type: journal_bearing\nfidelity: qss\n{GEOMETRY}"));
        let mut map = build_with_oil(&format!("type: journal_bearing\nfidelity: map\n{GEOMETRY}"));
        let ctx = step(125.0);
        let inputs = [0.0, -20_000.0, 125.0, 0.0, 0.0, f64::NAN, f64::NAN];
        let q = run_with_state(qss.as_mut(), &ctx, &[], &inputs);
        let iface = map.interface().clone();
        let offsets: Vec<usize> = vec![0, 2, 3, 4, 5, 6];
        let mut x = [0.0, 0.0];
        let h = 1e-4;
        for _ in 0..20_000 {
            let _ = run_with_state(map.as_mut(), &ctx, &x, &inputs);
            let mut dx = [0.0; 2];
            map.derivatives(&ctx, &x, Inputs::new(&inputs, &offsets), &mut dx).unwrap();
            x[0] += h * dx[0];
            x[1] += h * dx[1];
        }
        let m = run_with_state(map.as_mut(), &ctx, &x, &inputs);
        let idx = |name: &str| -> usize {
            let o = iface.output_named(name);
            iface.outputs[..o].iter().map(|p| p.quantity.width()).sum()
        };
        let (eq, em) = (q[idx("eccentricity")], m[idx("eccentricity")]);
        assert!(eq > 0.3 && eq < 0.95, "{eq}");
        assert!((eq - em).abs() < 1e-4, "qss {eq} vs map {em}");
        assert!((q[idx("attitude_angle")] - m[idx("attitude_angle")]).abs() < 1e-3);
        let (pq, pm) = (q[idx("friction_power")], m[idx("friction_power")]);
        assert!(((pq - pm) / pq).abs() < 1e-3, "qss {pq} W vs map {pm} W");
        // Petroff-like magnitude: shear dominates, no squeeze at rest, no contact at this load.
        assert!(m[idx("squeeze_power")].abs() < 1e-3 * pm);
        assert_eq!(m[idx("regime")], 0.0);
        let pmax = m[idx("peak_pressure")];
        assert!(((pmax - q[idx("peak_pressure")]) / pmax).abs() < 0.01, "{pmax} vs {}", q[idx("peak_pressure")]);
    }

    /// `map` with the `hd_table` mobility settles where `hd` does under a steady load (the
    /// same film problem: Swift-Stieber, ambient supply line, same grid), where the
    /// short-bearing mobility of L/D = 0.34 is off by several percent.
    #[test]
    fn map_hd_table_settles_at_the_hd_equilibrium() {
        let oil = crate::physics::oil::grade("SAE 15W-40").unwrap();
        let geometry = HdGeometry { radius: 0.054, length: 0.037, radial_clearance: 45e-6 };
        let mut problem = BearingProblem::plain(geometry, oil.viscosity(363.15));
        problem.grid = GridSettings { n_theta: 48, n_z: 8, use_symmetry: true };
        let mut solver = ReynoldsSolver::new(problem).unwrap();
        for load in [8_000.0, 20_000.0, 60_000.0] {
            let eq = solver.solve_for_load([0.0, -load], HdSpeeds { journal: 125.0, housing: 0.0 }, None).unwrap();
            let eps_hd = eq.solution.state.eccentricity_ratio;
            let eps_of = |mobility: &str| {
                let yaml = format!("type: journal_bearing\nfidelity: map\nmobility: {mobility}\n{GEOMETRY}");
                let mut map = build_with_oil(&yaml);
                let ctx = step(125.0);
                let inputs = [0.0, -load, 125.0, 0.0, 0.0, f64::NAN, f64::NAN];
                let offsets: Vec<usize> = vec![0, 2, 3, 4, 5, 6];
                let mut x = [0.0, -0.5];
                for _ in 0..40_000 {
                    let mut dx = [0.0; 2];
                    map.derivatives(&ctx, &x, Inputs::new(&inputs, &offsets), &mut dx).unwrap();
                    x[0] += 5e-5 * dx[0];
                    x[1] += 5e-5 * dx[1];
                }
                x[0].hypot(x[1])
            };
            let (table, short) = (eps_of("hd_table"), eps_of("short_bearing"));
            assert!((table - eps_hd).abs() < 5e-3, "load {load}: hd_table {table} vs hd {eps_hd}");
            assert!((short - eps_hd).abs() > 2.0 * (table - eps_hd).abs(), "load {load}: short {short}, hd {eps_hd}");
        }
    }

    /// The first step of a run evaluates `map` and `hd` at the quasi-steady position of its
    /// load and sets the state there; later steps use the state they are given.
    #[test]
    fn first_step_starts_at_the_quasi_steady_position() {
        let mut qss = build_with_oil(&format!("type: journal_bearing\nfidelity: qss\n{GEOMETRY}"));
        let inputs = [0.0, -20_000.0, 125.0, 0.0, 0.0, f64::NAN, f64::NAN];
        let offsets: Vec<usize> = vec![0, 2, 3, 4, 5, 6];
        let q = run_with_state(qss.as_mut(), &step(125.0), &[], &inputs);
        let first = StepContext { step: 0, ..step(125.0) };
        for fidelity in ["map", "hd"] {
            let mut b =
                build_with_oil(&format!("type: journal_bearing\nfidelity: {fidelity}\nhd_grid: [24, 4]\n{GEOMETRY}"));
            let iface = b.interface().clone();
            let idx = |name: &str| -> usize {
                let o = iface.output_named(name);
                iface.outputs[..o].iter().map(|p| p.quantity.width()).sum()
            };
            let mut x = [0.0, -0.3];
            let out = run_with_state(b.as_mut(), &first, &x, &inputs);
            b.end_step(&first, &mut x, Inputs::new(&inputs, &offsets)).unwrap();
            assert!((out[idx("eccentricity")] - q[idx("eccentricity")]).abs() < 1e-12, "{fidelity}");
            assert!((x[0].hypot(x[1]) - q[idx("eccentricity")]).abs() < 1e-12, "{fidelity}");
            let later = run_with_state(b.as_mut(), &step(125.0), &[0.0, -0.3], &inputs);
            assert!((later[idx("eccentricity")] - 0.3).abs() < 1e-12, "{fidelity}");
        }
    }

    /// The pruned peak-pressure search finds the same sample, so the same number to the bit,
    /// as visiting all 120 samples, over eccentricities from 0 to 0.999 and squeeze velocities
    /// in every direction (and none).
    #[test]
    fn pruned_peak_pressure_search_equals_the_full_scan() {
        let film = Film {
            geometry: BearingGeometry::new(0.054, 0.037, 45e-6).unwrap(),
            oil: Arc::new(crate::physics::oil::grade("SAE 15W-40").unwrap()),
            contact: GreenwoodTripp::from_roughness_parameters(0.2e-6, 0.061, 0.0012, 1.5e11).unwrap(),
            boundary_friction: 0.1,
            samples: peak_samples(),
        };
        let mut positive = 0;
        for i in 0..4000 {
            let t = i as f64;
            let m = [0.0, 1e-6, 0.3, 0.7, 0.9, 0.99, 0.999][i % 7] * (1.0 - 1e-3 * (t * 0.37).sin().abs());
            let psi = t * 0.731;
            let eps = [m * psi.cos(), m * psi.sin()];
            let speed = [0.0, 1e-3, 0.05, 2.0][(i / 7) % 4];
            let velocity = [speed * (t * 1.93).cos() * 45e-6, speed * (t * 1.93).sin() * 45e-6];
            let omega_bar = [0.0, 60.0, -125.0][(i / 28) % 3];
            let fast = film.short_bearing_peak_pressure(0.01, eps, velocity, omega_bar);
            let all = film.short_bearing_peak_pressure_all_samples(0.01, eps, velocity, omega_bar);
            assert_eq!(fast.to_bits(), all.to_bits(), "case {i}: eps {eps:?}, v {velocity:?}: {fast} vs {all}");
            positive += usize::from(all > 0.0);
        }
        assert!(positive > 2500, "{positive}");
    }

    /// A load the film cannot carry: the journal goes to the clearance and asperity contact
    /// carries the rest, with a warning, and no NaN.
    #[test]
    fn overload_goes_to_contact_without_nan() {
        let mut map = build_with_oil(&format!("type: journal_bearing\nfidelity: map\n{GEOMETRY}"));
        let ctx = step(2.0);
        let inputs = [0.0, -2.0e6, 2.0, 0.0, 0.0, f64::NAN, f64::NAN];
        let offsets: Vec<usize> = vec![0, 2, 3, 4, 5, 6];
        let mut x = [0.0, 0.0];
        for _ in 0..5_000 {
            let mut dx = [0.0; 2];
            map.derivatives(&ctx, &x, Inputs::new(&inputs, &offsets), &mut dx).unwrap();
            x[0] += 1e-4 * dx[0];
            x[1] += 1e-4 * dx[1];
            map.end_step(&ctx, &mut x, Inputs::new(&inputs, &offsets)).unwrap();
        }
        let out = run_with_state(map.as_mut(), &ctx, &x, &inputs);
        // Every output but the side flow (which `map` does not compute) is a number.
        assert!(out[..out.len() - 1].iter().all(|v| !v.is_nan()), "{out:?}");
        assert!(!map.take_warnings().is_empty() || x[0].hypot(x[1]) < MAX_ECCENTRICITY);
    }

    /// Under a steady load the `hd` journal settles at the steady Reynolds equilibrium of the
    /// same film problem (the squeeze velocity vanishes there).
    #[test]
    fn hd_settles_at_the_steady_reynolds_equilibrium() {
        let yaml = format!("type: journal_bearing\nfidelity: hd\nhd_grid: [24, 4]\n{GEOMETRY}");
        let mut hd = build_with_oil(&yaml);
        let ctx = step(125.0);
        let inputs = [0.0, -20_000.0, 125.0, 0.0, 0.0, f64::NAN, f64::NAN];
        let offsets: Vec<usize> = vec![0, 2, 3, 4, 5, 6];
        let mut x = [0.0, -0.3];
        let h = 2e-4;
        for _ in 0..400 {
            let _ = run_with_state(hd.as_mut(), &ctx, &x, &inputs);
            let mut dx = [0.0; 2];
            hd.derivatives(&ctx, &x, Inputs::new(&inputs, &offsets), &mut dx).unwrap();
            x[0] += h * dx[0];
            x[1] += h * dx[1];
        }
        let oil = crate::physics::oil::grade("SAE 15W-40").unwrap();
        let geometry = HdGeometry { radius: 0.054, length: 0.037, radial_clearance: 45e-6 };
        let mut problem = BearingProblem::plain(geometry, oil.viscosity(363.15));
        problem.grid = GridSettings { n_theta: 24, n_z: 4, use_symmetry: true };
        let mut solver = ReynoldsSolver::new(problem).unwrap();
        let eq = solver.solve_for_load([0.0, -20_000.0], HdSpeeds { journal: 125.0, housing: 0.0 }, None).unwrap();
        let eps = x[0].hypot(x[1]);
        assert!(
            (eps - eq.solution.state.eccentricity_ratio).abs() < 2e-3,
            "{eps} vs {}",
            eq.solution.state.eccentricity_ratio
        );
    }

    /// The fill history of a JFO solve: a step's start takes the last accepted film, the Heun
    /// predictor at the step end the step start's film, and nothing at or after the time solved.
    #[test]
    fn jfo_history_is_the_last_accepted_or_the_step_start_film() {
        let geometry = HdGeometry { radius: 0.054, length: 0.037, radial_clearance: 45e-6 };
        let mut problem = BearingProblem::plain(geometry, 0.01);
        problem.cavitation = Cavitation::MassConserving;
        let solver = ReynoldsSolver::new(problem).unwrap();
        let (accepted_field, start_field) = (solver.flooded_field(), solver.flooded_field());
        let h = 1e-4;
        let accepted = Some((2.0 * h, accepted_field));
        let trials = vec![(3.0 * h, start_field)];
        let at_start = fill_history(&trials, &accepted, 3.0 * h).unwrap();
        assert!(std::ptr::eq(at_start.field, &accepted.as_ref().unwrap().1));
        assert!((at_start.dt - h).abs() < 1e-15);
        let at_end = fill_history(&trials, &accepted, 4.0 * h).unwrap();
        assert!(std::ptr::eq(at_end.field, &trials[0].1));
        assert!((at_end.dt - h).abs() < 1e-15);
        assert!(fill_history(&trials, &accepted, 2.0 * h).is_none());
        assert!(fill_history(&[], &None, 0.0).is_none());
    }

    /// A JFO `hd` bearing stepped the way the simulator steps it (start evaluation, Heun
    /// predictor at the step end, `end_step` accepting the step) under a steady load settles at
    /// the steady mass-conserving Reynolds equilibrium: the fill history is a fixed point there.
    #[test]
    fn jfo_hd_under_heun_steps_settles_at_the_steady_equilibrium() {
        let yaml = format!("type: journal_bearing\nfidelity: hd\ncavitation: jfo\nhd_grid: [24, 4]\n{GEOMETRY}");
        let mut hd = build_with_oil(&yaml);
        let inputs = [0.0, -20_000.0, 125.0, 0.0, 0.0, f64::NAN, f64::NAN];
        let offsets: Vec<usize> = vec![0, 2, 3, 4, 5, 6];
        let mut x = [0.0, -0.3];
        let h = 2e-4;
        for n in 0..300 {
            let ctx = StepContext { time: n as f64 * h, step: n + 1, ..step(125.0) };
            let _ = run_with_state(hd.as_mut(), &ctx, &x, &inputs);
            let mut dx1 = [0.0; 2];
            hd.derivatives(&ctx, &x, Inputs::new(&inputs, &offsets), &mut dx1).unwrap();
            let x_pred = [x[0] + h * dx1[0], x[1] + h * dx1[1]];
            let ctx2 = StepContext { time: ctx.time + h, ..ctx };
            let _ = run_with_state(hd.as_mut(), &ctx2, &x_pred, &inputs);
            let mut dx2 = [0.0; 2];
            hd.derivatives(&ctx2, &x_pred, Inputs::new(&inputs, &offsets), &mut dx2).unwrap();
            x[0] += 0.5 * h * (dx1[0] + dx2[0]);
            x[1] += 0.5 * h * (dx1[1] + dx2[1]);
            hd.end_step(&ctx, &mut x, Inputs::new(&inputs, &offsets)).unwrap();
        }
        let oil = crate::physics::oil::grade("SAE 15W-40").unwrap();
        let geometry = HdGeometry { radius: 0.054, length: 0.037, radial_clearance: 45e-6 };
        let mut problem = BearingProblem::plain(geometry, oil.viscosity(363.15));
        problem.cavitation = Cavitation::MassConserving;
        problem.grid = GridSettings { n_theta: 24, n_z: 4, use_symmetry: true };
        let mut solver = ReynoldsSolver::new(problem).unwrap();
        let eq = solver.solve_for_load([0.0, -20_000.0], HdSpeeds { journal: 125.0, housing: 0.0 }, None).unwrap();
        let eps = x[0].hypot(x[1]);
        assert!(
            (eps - eq.solution.state.eccentricity_ratio).abs() < 2e-3,
            "{eps} vs {}",
            eq.solution.state.eccentricity_ratio
        );
    }

    /// Run a qss bearing under a steady load for `cycles` cycles of 720 steps (compute, then
    /// end_step, as the simulator does) and return the last step's outputs.
    fn run_cycles(block: &mut dyn Block, inputs: &[f64], cycles: usize) -> Vec<f64> {
        let n = 720;
        let mut last = Vec::new();
        for cycle in 0..cycles {
            for k in 0..n {
                let ctx = StepContext {
                    crank_angle: k as f64 * 4.0 * PI / n as f64,
                    step_angle: 4.0 * PI / n as f64,
                    cycle,
                    step: k,
                    ..step(125.0)
                };
                last = run_with_state(block, &ctx, &[], inputs);
                let offsets: Vec<usize> = vec![0, 2, 3, 4, 5, 6];
                block.end_step(&ctx, &mut [], Inputs::new(inputs, &offsets)).unwrap();
            }
        }
        last
    }

    /// The film heat balance (001 ch 5.1.4): once converged, the film sits at
    /// `T_in + P / (rho c_p Q / k + G)` with the power and side flow it makes at that temperature,
    /// and it runs hotter (so with less friction) than the isothermal film; more conductance, less
    /// heating; `none` is the isothermal film exactly.
    #[test]
    fn heat_balance_film_temperature_closes_the_balance() {
        let oil = crate::physics::oil::grade("SAE 15W-40").unwrap();
        let t_in = 293.15;
        let inputs = [0.0, -20e3, 125.0, 0.0, 0.0, t_in, f64::NAN];
        let mut plain = build_with_oil(&format!("type: journal_bearing\nfidelity: qss\n{GEOMETRY}"));
        let iso = run_cycles(plain.as_mut(), &inputs, 1);
        assert_eq!(iso[18], t_in);
        let mut none =
            build_with_oil(&format!("type: journal_bearing\nfidelity: qss\n{GEOMETRY}thermal: {{model: none}}\n"));
        assert_eq!(run_cycles(none.as_mut(), &inputs, 2), iso);
        let mut hot = build_with_oil(&format!(
            "type: journal_bearing\nfidelity: qss\n{GEOMETRY}thermal: {{model: heat_balance}}\n"
        ));
        let first = run_cycles(hot.as_mut(), &inputs, 1);
        // The first cycle runs at the supply temperature.
        assert_eq!(first[1], iso[1]);
        let out = run_cycles(hot.as_mut(), &inputs, 12);
        let (power, flow, t_eff) = (out[1], out[17], out[18]);
        let rise = crate::physics::film_thermal::effective_temperature_rise(
            power,
            oil.heat_capacity_flow(t_eff, flow),
            0.5,
            0.0,
        );
        assert!((t_eff - t_in - rise).abs() < 1e-6 * rise, "T_eff {t_eff}, balance rise {rise}");
        assert!(rise > 1.0 && power < iso[1], "rise {rise} K, {power} W vs isothermal {} W", iso[1]);
        // With conduction to the structure the film heats less.
        let mut cooled = build_with_oil(&format!(
            "type: journal_bearing\nfidelity: qss\n{GEOMETRY}thermal: {{model: heat_balance, conductance: 5 W/K}}\n"
        ));
        let c = run_cycles(cooled.as_mut(), &inputs, 12);
        assert!(c[18] < t_eff && c[18] > t_in && c[1] > power);
        // A pressurised full groove feeds oil through the film: more flow, a cooler film.
        let mut fed = build_with_oil(&format!(
            "type: journal_bearing\nfidelity: qss\n{GEOMETRY}supply_pressure: 3 bar\nsupply_groove_width: 5 mm\n\
             thermal: {{model: heat_balance}}\n"
        ));
        let f = run_cycles(fed.as_mut(), &inputs, 12);
        assert!(f[18] < t_eff && f[18] > t_in, "fed {} K, side flow only {t_eff} K", f[18]);
    }

    #[test]
    fn heat_balance_needs_a_film_and_valid_parameters() {
        let e = build_err(&format!("type: journal_bearing\n{GEOMETRY}thermal: {{model: heat_balance}}\n"));
        assert_eq!(e.param.as_deref(), Some("thermal.model"));
        for (field, value) in
            [("mixing_factor", "0"), ("mixing_factor", "1.5"), ("relaxation", "0"), ("conductance", "-1")]
        {
            let e = build_err(&format!(
                "type: journal_bearing\nfidelity: qss\n{GEOMETRY}thermal: {{model: heat_balance, {field}: {value}}}\n"
            ));
            assert_eq!(e.param.as_deref(), Some(format!("thermal.{field}").as_str()), "{field} {value}");
        }
        // Off by default, and left out of the resolved spec.
        let spec: JournalBearingSpec = serde_yaml::from_str(&format!("fidelity: qss\n{GEOMETRY}")).unwrap();
        assert_eq!(spec.thermal.model, crate::blocks::bearing_thermal::ThermalModel::None);
        assert!(!serde_yaml::to_string(&spec).unwrap().contains("thermal"));
    }
}
