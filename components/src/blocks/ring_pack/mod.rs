//! Piston ring pack block (`type: ring_pack`): the axial friction force of all rings of one
//! piston on the liner.
//!
//! Fidelities (one spec, one set of ports):
//! - `duty_parameter` (default): every ring by 004 eqs 1-4 ([`crate::physics::piston_friction`]):
//!   its radial load per unit circumference `W' = h (p_e + p_C d_i/d_C)` from its elastic
//!   pressure and the gas pressure behind it, the duty parameter `D = eta |V| / W'`, the
//!   piecewise friction coefficient (boundary/mixed below `D_cr`, `C D^m` above) and
//!   `F = f pi d_C W'`. The gas pressure behind ring r is a fixed fraction of the cylinder's
//!   pressure above the crankcase (the fixed-fraction gas model).
//! - `empirical`: the total ring-pack force of 000 eq 1 (Chochulowski), with user coefficients.
//! - `mixed`: mixed lubrication per ring (001 ch 5.2, 002 eqs 3-10), from
//!   [`crate::physics::ring_film`]: the 1D average Reynolds equation across the ring face with
//!   Patir-Cheng flow factors and a Reynolds cavitation condition, Greenwood-Tripp asperity
//!   contact from the composite roughness of ring and liner (002 table 3 defaults), hydrodynamic
//!   shear with the Patir-Cheng shear stress factors plus `C_f` times the asperity force
//!   (002 eq 5), and the radial force balance (001 ch 5.2.1) as the equation of each ring's
//!   minimum film thickness. Each ring's minimum film `h` and its rate `dh/dt` are continuous
//!   states, advanced implicitly in `end_step` by backward Euler on the force balance (the
//!   derivatives given to the simulator are zero, so its integrator leaves them alone). The
//!   inputs at the end of the step, which `end_step` does not see, are extrapolated linearly
//!   from the last two steps. Optional ring twist per ring (`twist:`, 002 eq 4, 001 ch 5.2.2):
//!   the section's angle and rate as states (`twist[r]`, `twist_rate[r]`, after the land
//!   pressures), advanced in `end_step` by backward Euler on the moment balance of
//!   [`crate::physics::ring_film::RingTwist`], each trial twist re-solving the film's implicit
//!   step on the twisted face; off by default (no states, the rigid face, `ring_twist` 0).
//!   Oil supply: fully flooded, or starved: the oil film left on the liner by each ring is kept
//!   on a grid of liner positions (owned by the block, updated in `end_step`) and feeds the
//!   next ring that passes (001 ch 3.1.1); below the pack the liner carries `supply_film`
//!   (splash), which is also the initial film. Liner temperature: uniform (the
//!   `oil_temperature` input), linear from the top ring's TDC position to its BDC position, or a
//!   table; the viscosity is the oil's at the local liner temperature. Gas: the fixed fractions,
//!   or orifice flow through the ring gaps into the land volumes ([`crate::physics::ring_gas`],
//!   land pressures as states, advanced implicitly in `end_step` too).
//!
//! The layout: `spec` the YAML types, `build` spec to runtime (shared ring validation, the
//! ports and states), one runtime type per fidelity (`duty_parameter`, `empirical`,
//! `mixed`) behind the private `RingModel` trait, and the block itself here.
//!
//! The force on the piston opposes the piston velocity. The boundary friction does not vanish
//! with the sliding speed, so the direction uses a regularised sign `v / sqrt(v^2 + v_r^2)`:
//! the force reverses continuously through the dead centres and never reads NaN.
//!
//! Diagnostics per ring: `ring_friction_force`, `ring_hydrodynamic_friction`,
//! `ring_asperity_friction` (forces on the piston, +y), `ring_min_film`, `ring_regime` (0
//! hydrodynamic for `h/sigma >= 3`, 1 mixed for `1 <= h/sigma < 3`, 2 boundary below; 002 §3.2),
//! `ring_film_left` (oil film left on the liner behind the ring). With `duty_parameter`,
//! `ring_regime` is 0 above `D_cr`, 1 below and 2 at rest (`D = 0`), and the other new
//! diagnostics read NaN; with `empirical` every per-ring diagnostic reads NaN.

use schemars::{JsonSchema, Schema, SchemaGenerator};

use crate::block::BlockType;
use crate::block::{
    Block, BlockError, BlockWarning, Cost, FrictionGroup, Inputs, Interface, Outputs, Quantity, StepContext,
};

mod build;
mod duty_parameter;
mod empirical;
mod mixed;
mod spec;
#[cfg(test)]
pub(crate) mod tests;

pub use crate::blocks::common::{ProfileSpec, SurfaceSpec, TaperEdge};
pub use spec::{
    default_gas_pressure_fractions, EmpiricalCoefficients, Fidelity, GasModel, LinerTemperatureSpec, OilSupply,
    OrificeSpec, Ring, RingPackNumerics, RingPackSpec, ThermalExpansionSpec, TwinLands, TwistSpec,
    DEFAULT_CROWN_HEIGHT, DEFAULT_GAP_AREA, DEFAULT_LAND_SECTION,
};

crate::ports! {
    inputs {
        piston_velocity: input(Quantity::Velocity, "piston velocity, positive towards the head"),
        gas_pressure: input(Quantity::Pressure, "cylinder pressure, absolute"),
        oil_temperature: optional(Quantity::Temperature, f64::NAN, "liner oil temperature; open = the operating point's oil temperature"),
        piston_position: optional(Quantity::Length, 0.0, "piston pin distance below TDC (fidelity mixed: where the rings are on the liner, for a starved supply \
             and a liner temperature profile)"),
    }
    outputs {
        friction_force: output(Quantity::Force, "axial friction force of the liner on the piston through the rings, +y; opposes the velocity"),
        friction_power: friction_power("-friction_force * piston_velocity"),
        ring_friction_force: diagnostic(Quantity::Force, "axial friction force of ring r on the piston (NaN with fidelity empirical, which gives the pack total)").array(),
        friction_coefficient: diagnostic(Quantity::Dimensionless, "friction coefficient of the top ring (NaN with fidelity empirical)"),
        ring_hydrodynamic_friction: diagnostic(Quantity::Force, "hydrodynamic (film shear) part of ring r's friction force on the piston, +y (mixed; NaN otherwise)").array(),
        ring_asperity_friction: diagnostic(Quantity::Force, "asperity-contact part of ring r's friction force on the piston, +y (mixed; NaN otherwise)").array(),
        ring_min_film: diagnostic(Quantity::Length, "minimum film thickness of ring r (mixed; NaN otherwise)").array(),
        ring_regime: diagnostic(Quantity::Dimensionless, "lubrication regime of ring r: 0 hydrodynamic (h/sigma >= 3), 1 mixed, 2 boundary (h/sigma < 1); \
             duty_parameter: 0 above D_cr, 1 below, 2 at rest; empirical: NaN").array(),
        ring_film_left: diagnostic(Quantity::Length, "oil film ring r leaves on the liner behind it (mixed; NaN otherwise)").array(),
        ring_twist: diagnostic(Quantity::Angle, "twist angle of ring r's section, positive opening the face's lower edge (mixed with `twist`; 0 for a \
             rigid mixed ring; NaN otherwise)").array(),
    }
}

/// Catalogue entry.
pub const TYPE: BlockType = BlockType {
    tag: "ring_pack",
    summary: "Piston ring pack friction: duty-parameter Stribeck curve per ring, empirical pack force, or mixed \
              lubrication (average Reynolds, Greenwood-Tripp, radial force balance)",
    sources: "duty_parameter: 004 eqs 1-4; empirical: 000 eq 1; mixed: 001 ch 5.2, 002 eqs 3-10 (Patir-Cheng 1978/79, \
              Greenwood-Tripp)",
    fidelities: &["duty_parameter", "empirical", "mixed"],
    default_group: Some(FrictionGroup::PowerCylinder),
    ports: PORTS,
    example: "type: ring_pack\nbore: 131 mm\nrings:\n  \
              - {name: top, axial_width: 3.4 mm, tangential_force: 30 N}\n  \
              - {name: second, axial_width: 2.5 mm, tangential_force: 20 N}\n  \
              - {name: oil_control, axial_width: 3 mm, tangential_force: 84 N}\n",
    schema,
    roles: crate::block::Roles {
        report: crate::block::ReportFeeds { films: &[OUT.ring_min_film], ..crate::block::ReportFeeds::NONE },
        ..crate::block::Roles::PLAIN
    },
};

fn schema(g: &mut SchemaGenerator) -> Schema {
    <RingPackSpec as JsonSchema>::json_schema(g)
}

/// The ports of a built ring pack, resolved (the per-ring outputs one index per ring, top first).
#[derive(Clone, Debug)]
struct Io {
    in_velocity: usize,
    in_gas_pressure: usize,
    in_oil_temperature: usize,
    in_piston_position: usize,
    out_friction_force: usize,
    out_friction_power: usize,
    out_ring_force: Vec<usize>,
    out_friction_coefficient: usize,
    out_hydrodynamic: Vec<usize>,
    out_asperity: Vec<usize>,
    out_min_film: Vec<usize>,
    out_regime: Vec<usize>,
    out_film_left: Vec<usize>,
    out_twist: Vec<usize>,
}

impl Io {
    fn new(interface: &Interface) -> Io {
        let members = |port| interface.output_members(port).collect();
        Io {
            in_velocity: interface.input(IN.piston_velocity),
            in_gas_pressure: interface.input(IN.gas_pressure),
            in_oil_temperature: interface.input(IN.oil_temperature),
            in_piston_position: interface.input(IN.piston_position),
            out_friction_force: interface.output(OUT.friction_force),
            out_friction_power: interface.output(OUT.friction_power),
            out_ring_force: members(OUT.ring_friction_force),
            out_friction_coefficient: interface.output(OUT.friction_coefficient),
            out_hydrodynamic: members(OUT.ring_hydrodynamic_friction),
            out_asperity: members(OUT.ring_asperity_friction),
            out_min_film: members(OUT.ring_min_film),
            out_regime: members(OUT.ring_regime),
            out_film_left: members(OUT.ring_film_left),
            out_twist: members(OUT.ring_twist),
        }
    }
}

/// What every fidelity of a built pack shares: the bore, the gas and sign parameters, the ports.
#[derive(Clone, Debug)]
struct Pack {
    bore: f64,
    crankcase_pressure: f64,
    regularisation_velocity: f64,
    io: Io,
}

/// One fidelity's runtime model behind the ring pack's ports.
trait RingModel: Send + Sync {
    /// Add the model's states to the interface (none by default).
    fn declare_states(&mut self, interface: Interface) -> Interface {
        interface
    }

    /// Cost of one evaluation.
    fn cost(&self) -> Cost {
        Cost::Cheap
    }

    /// Initial values of the model's states.
    fn initial_states(&self, _pack: &Pack, _x: &mut [f64]) {}

    /// Every output but the pack's friction force and power; returns the friction force.
    fn compute(
        &mut self,
        pack: &Pack,
        ctx: &StepContext,
        x: &[f64],
        inputs: Inputs<'_>,
        outputs: &mut Outputs<'_>,
    ) -> Result<f64, BlockError>;

    /// Advance the model's states at the end of an accepted step.
    fn end_step(
        &mut self,
        _pack: &Pack,
        _ctx: &StepContext,
        _x: &mut [f64],
        _inputs: Inputs<'_>,
        _warnings: &mut Vec<BlockWarning>,
    ) -> Result<(), BlockError> {
        Ok(())
    }
}

/// The built ring pack.
struct RingPack {
    interface: Interface,
    pack: Pack,
    model: Box<dyn RingModel>,
    warnings: Vec<BlockWarning>,
}

impl Block for RingPack {
    fn interface(&self) -> &Interface {
        &self.interface
    }

    fn phase_shiftable(&self) -> bool {
        true
    }

    fn default_group(&self) -> Option<FrictionGroup> {
        Some(FrictionGroup::PowerCylinder)
    }

    fn cost(&self) -> Cost {
        self.model.cost()
    }

    fn initial_states(&self, x: &mut [f64]) {
        self.model.initial_states(&self.pack, x);
    }

    fn derivatives(
        &mut self,
        _ctx: &StepContext,
        _x: &[f64],
        _inputs: Inputs<'_>,
        dx: &mut [f64],
    ) -> Result<(), BlockError> {
        // Every state is advanced implicitly in `end_step`.
        dx.fill(0.0);
        Ok(())
    }

    fn end_step(&mut self, ctx: &StepContext, x: &mut [f64], inputs: Inputs<'_>) -> Result<(), BlockError> {
        self.model.end_step(&self.pack, ctx, x, inputs, &mut self.warnings)
    }

    fn take_warnings(&mut self) -> Vec<BlockWarning> {
        std::mem::take(&mut self.warnings)
    }

    fn compute(
        &mut self,
        _section: usize,
        ctx: &StepContext,
        x: &[f64],
        inputs: Inputs<'_>,
        outputs: &mut Outputs<'_>,
    ) -> Result<(), BlockError> {
        let velocity = inputs.get(self.pack.io.in_velocity);
        let friction_force = self.model.compute(&self.pack, ctx, x, inputs, outputs)?;
        outputs.set(self.pack.io.out_friction_force, friction_force);
        outputs.set(self.pack.io.out_friction_power, (-friction_force * velocity).max(0.0));
        Ok(())
    }
}
