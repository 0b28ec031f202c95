//! Piston skirt block (`type: piston_skirt`): the axial friction force of the skirt's oil film
//! on the piston.
//!
//! Fidelities (one spec, one set of ports):
//!
//! - `duty_parameter` (default): the skirt is always hydrodynamic, 004 eqs 5-6,
//!   `F = C (eta |V| L_s)^m F_N^(1-m)` = `5 sqrt(F_N eta |V| L_s)` for 004's `C = 5`, `m = 0.5`,
//!   with `F_N` the side thrust and `L_s` the skirt length. 004's form goes to zero with the side
//!   thrust, while a skirt running with no thrust still shears the oil in its clearance. Its film
//!   cannot be thicker than the clearance, so its shear force cannot fall below the Petroff
//!   (Couette) value `eta |V| A / c` with `A` the wetted area of both skirt sides
//!   (`2 * skirt_arc * bore/2 * skirt_length`) and `c` the nominal radial clearance. The block
//!   takes the larger of the two: 004 eq 6 when the thrust presses the film thinner, the
//!   full-clearance shear otherwise. With `side_thrust` open (0) only the Petroff floor acts.
//! - `mixed` (001 ch 5.3, 002 ch 3.3, 000 ch 5): the 2D average Reynolds equation over the
//!   thrust and anti-thrust pads ([`crate::physics::skirt_film`]: Patir-Cheng flow factors,
//!   `p >= 0` complementarity cavitation, the barrel `profile` and the `ovality` of 001 fig
//!   8.11), Greenwood-Tripp contact from the composite roughness of skirt and liner (002 table 3
//!   defaults), film shear with the Patir-Cheng shear stress factors plus `C_f` times the
//!   asperity pressure, and the piston's secondary motion
//!   ([`crate::physics::piston_dynamics`]): the eccentricities at the top and bottom of the skirt
//!   are states, advanced in `end_step` by backward Euler on the piston's lateral force and
//!   moment balance (pin force = `-side_thrust`, gas force and ring friction on the piston axis
//!   at `pin_offset` from the pin, the piston's axial inertia, the skirt's film, contact and
//!   friction, and optionally the lateral inertia of piston and pin). The inputs at the end of
//!   the step, which `end_step` does not see, are extrapolated linearly from the last two steps
//!   (as the mixed ring pack does). The pads are flooded; the liner temperature is uniform (the
//!   `oil_temperature` input). The lateral (squeeze) dissipation is not in `friction_power`,
//!   which stays `-friction_force * piston_velocity` so that the crank's power balance holds.
//!
//! The layout: `spec` the YAML type, `build` spec to runtime (the shared validation, the ports
//! and states), one runtime type per fidelity (`duty_parameter`, `mixed`) behind the private
//! `SkirtModel` trait, and the block itself here.
//!
//! Diagnostics: `hydrodynamic_friction`, `asperity_friction` (forces on the piston, +y),
//! `min_film`, `eccentricity_top`, `eccentricity_bottom` (lateral displacement of the piston
//! axis at the skirt's top and bottom edge, +x), `tilt` (`(e_top - e_bottom)/L`, rad),
//! `contact_force` (asperity normal force of both pads) and `regime` (0 hydrodynamic for
//! `h_min/sigma >= 3`, 1 mixed, 2 boundary below 1; 002 §3.2). With `duty_parameter` the regime
//! reads 0 (always hydrodynamic) and the others NaN.

use std::sync::Arc;

use schemars::{JsonSchema, Schema, SchemaGenerator};

use crate::block::BlockType;
use crate::block::{
    Block, BlockError, BlockWarning, Cost, FrictionGroup, Inputs, Interface, Outputs, Quantity, StepContext,
};
use crate::blocks::common::oil_viscosity;
use crate::physics::oil::Oil;

mod build;
mod duty_parameter;
mod mixed;
mod spec;
#[cfg(test)]
mod tests;

pub use spec::{Fidelity, PistonSkirtSpec, SKIRT_SURFACE_002};

crate::ports! {
    inputs {
        piston_velocity: input(Quantity::Velocity, "piston velocity, positive towards the head"),
        side_thrust: optional(Quantity::Force, 0.0, "x-force of the liner on the piston that the mechanism needs (con-rod side_thrust); duty_parameter \
             ignores the sign; open = 0"),
        oil_temperature: optional(Quantity::Temperature, f64::NAN, "liner oil temperature; open = the operating point's oil temperature"),
        gas_force: optional(Quantity::Force, 0.0, "mixed: gas force on the crown, positive towards the crank (con-rod gas_force); its moment about an \
             offset pin tilts the piston; open = 0"),
        piston_acceleration: optional(Quantity::Acceleration, 0.0, "mixed: piston acceleration along +y (con-rod piston_acceleration), for the axial inertia; open = 0"),
        ring_friction: optional(Quantity::Force, 0.0, "mixed: axial friction of the rings on the piston, +y (ring_pack friction_force); open = 0"),
    }
    outputs {
        friction_force: output(Quantity::Force, "axial friction force of the liner on the piston through the skirt, +y; opposes the velocity"),
        friction_power: friction_power("-friction_force * piston_velocity"),
        hydrodynamic_friction: diagnostic(Quantity::Force, "film shear part of the friction force on the piston, +y (mixed; NaN otherwise)"),
        asperity_friction: diagnostic(Quantity::Force, "asperity-contact part of the friction force on the piston, +y (mixed; NaN otherwise)"),
        min_film: diagnostic(Quantity::Length, "least nominal gap of both pads (mixed; NaN otherwise)"),
        eccentricity_top: diagnostic(Quantity::Length, "lateral displacement of the piston axis at the skirt's top edge, +x (mixed; NaN otherwise)"),
        eccentricity_bottom: diagnostic(Quantity::Length, "lateral displacement of the piston axis at the skirt's bottom edge, +x (mixed; NaN otherwise)"),
        tilt: diagnostic(Quantity::Angle, "piston tilt (e_top - e_bottom)/skirt_length, positive with the top towards +x (mixed; NaN otherwise)"),
        contact_force: diagnostic(Quantity::Force, "asperity normal force of both pads (mixed; NaN otherwise)"),
        regime: diagnostic(Quantity::Dimensionless, "0 hydrodynamic (h_min/sigma >= 3), 1 mixed, 2 boundary (h_min/sigma < 1); duty_parameter: 0"),
    }
}

/// Catalogue entry.
pub const TYPE: BlockType = BlockType {
    tag: "piston_skirt",
    summary: "Piston skirt friction: hydrodynamic duty-parameter form with a full-clearance shear floor, or mixed \
              lubrication with 2D Reynolds pads and piston secondary motion",
    sources: "duty_parameter: 004 eqs 5-6; Petroff shear floor; mixed: 001 ch 5.3, 002 ch 3.3 and eqs 5-10, 000 ch 5 \
              (Patir-Cheng, Greenwood-Tripp)",
    fidelities: &["duty_parameter", "mixed"],
    default_group: Some(FrictionGroup::PowerCylinder),
    ports: PORTS,
    example: "type: piston_skirt\nbore: 131 mm\nskirt_length: 55 mm\nclearance: 40 um\n",
    schema,
    roles: crate::block::Roles {
        report: crate::block::ReportFeeds { films: &[OUT.min_film], ..crate::block::ReportFeeds::NONE },
        ..crate::block::Roles::PLAIN
    },
};

fn schema(g: &mut SchemaGenerator) -> Schema {
    <PistonSkirtSpec as JsonSchema>::json_schema(g)
}
/// The ports of a built skirt, resolved.
#[derive(Clone, Copy, Debug)]
struct Io {
    in_velocity: usize,
    in_side_thrust: usize,
    in_oil_temperature: usize,
    in_gas_force: usize,
    in_acceleration: usize,
    in_ring_friction: usize,
    out_friction_force: usize,
    out_friction_power: usize,
    out_hydrodynamic: usize,
    out_asperity: usize,
    out_min_film: usize,
    out_top: usize,
    out_bottom: usize,
    out_tilt: usize,
    out_contact: usize,
    out_regime: usize,
}

impl Io {
    fn new(interface: &Interface) -> Io {
        Io {
            in_velocity: interface.input(IN.piston_velocity),
            in_side_thrust: interface.input(IN.side_thrust),
            in_oil_temperature: interface.input(IN.oil_temperature),
            in_gas_force: interface.input(IN.gas_force),
            in_acceleration: interface.input(IN.piston_acceleration),
            in_ring_friction: interface.input(IN.ring_friction),
            out_friction_force: interface.output(OUT.friction_force),
            out_friction_power: interface.output(OUT.friction_power),
            out_hydrodynamic: interface.output(OUT.hydrodynamic_friction),
            out_asperity: interface.output(OUT.asperity_friction),
            out_min_film: interface.output(OUT.min_film),
            out_top: interface.output(OUT.eccentricity_top),
            out_bottom: interface.output(OUT.eccentricity_bottom),
            out_tilt: interface.output(OUT.tilt),
            out_contact: interface.output(OUT.contact_force),
            out_regime: interface.output(OUT.regime),
        }
    }

    /// The inputs a step of the secondary motion reads: velocity, side thrust, gas force,
    /// acceleration, ring friction, temperature.
    fn step_inputs(&self, ctx: &StepContext, inputs: &Inputs<'_>) -> [f64; 6] {
        [
            inputs.get(self.in_velocity),
            inputs.get(self.in_side_thrust),
            inputs.get(self.in_gas_force),
            inputs.get(self.in_acceleration),
            inputs.get(self.in_ring_friction),
            inputs.get_or(self.in_oil_temperature, ctx.operating_point.oil_temperature),
        ]
    }
}

/// One fidelity's runtime model behind the skirt's ports.
trait SkirtModel: Send + Sync {
    /// Add the model's states to the interface (none by default).
    fn declare_states(&self, interface: Interface) -> Interface {
        interface
    }

    /// Cost of one evaluation.
    fn cost(&self) -> Cost {
        Cost::Cheap
    }

    /// Every output but the friction force and power at the oil's `viscosity`; returns the
    /// friction force.
    fn compute(
        &mut self,
        io: &Io,
        viscosity: f64,
        x: &[f64],
        inputs: Inputs<'_>,
        outputs: &mut Outputs<'_>,
    ) -> Result<f64, BlockError>;

    /// Advance the model's states at the end of an accepted step.
    fn end_step(
        &mut self,
        _io: &Io,
        _oil: &Oil,
        _ctx: &StepContext,
        _x: &mut [f64],
        _inputs: Inputs<'_>,
        _warnings: &mut Vec<BlockWarning>,
    ) -> Result<(), BlockError> {
        Ok(())
    }
}

/// The built skirt.
struct PistonSkirt {
    interface: Interface,
    io: Io,
    oil: Arc<Oil>,
    model: Box<dyn SkirtModel>,
    warnings: Vec<BlockWarning>,
}

impl Block for PistonSkirt {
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
        x.fill(0.0);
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
        self.model.end_step(&self.io, &self.oil, ctx, x, inputs, &mut self.warnings)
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
        let velocity = inputs.get(self.io.in_velocity);
        let temperature = inputs.get_or(self.io.in_oil_temperature, ctx.operating_point.oil_temperature);
        let viscosity = oil_viscosity(&self.oil, temperature)?;
        let friction_force = self.model.compute(&self.io, viscosity, x, inputs, outputs)?;
        outputs.set(self.io.out_friction_force, friction_force);
        outputs.set(self.io.out_friction_power, (-friction_force * velocity).max(0.0));
        Ok(())
    }
}
