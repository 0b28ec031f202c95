//! Fidelity `duty_parameter` (the default): every ring by 004 eqs 1-4
//! ([`crate::physics::piston_friction`]): its radial load per unit circumference from its
//! elastic pressure and the gas behind it (a fixed fraction of the cylinder's pressure above the
//! crankcase), the duty parameter, the piecewise friction coefficient and `F = f pi d_C W'`.

use std::sync::Arc;

use crate::block::{BlockError, Inputs, Outputs, StepContext};
use crate::blocks::common::oil_viscosity;
use crate::physics::oil::Oil;
use crate::physics::piston_friction::{
    duty_parameter, regularised_sign, ring_friction, ring_load_per_length, DutyParameterCurve,
};

use super::build::BuiltRing;
use super::{Pack, RingModel};

/// Fidelity `duty_parameter`, built.
pub(super) struct DutyParameter {
    pub(super) curve: DutyParameterCurve,
    pub(super) oil: Arc<Oil>,
    pub(super) rings: Vec<BuiltRing>,
}

impl RingModel for DutyParameter {
    fn compute(
        &mut self,
        pack: &Pack,
        ctx: &StepContext,
        _x: &[f64],
        inputs: Inputs<'_>,
        outputs: &mut Outputs<'_>,
    ) -> Result<f64, BlockError> {
        let io = &pack.io;
        let velocity = inputs.get(io.in_velocity);
        let gas_pressure = inputs.get(io.in_gas_pressure);
        let temperature = inputs.get_or(io.in_oil_temperature, ctx.operating_point.oil_temperature);
        let curve = &self.curve;
        let viscosity = oil_viscosity(&self.oil, temperature)?;
        let direction = regularised_sign(velocity, pack.regularisation_velocity);
        let pressure_above_crankcase = (gas_pressure - pack.crankcase_pressure).max(0.0);
        let mut total = 0.0;
        for (r, ring) in self.rings.iter().enumerate() {
            let back_pressure = ring.gas_fraction * pressure_above_crankcase;
            let friction = ring_friction(
                curve,
                viscosity,
                velocity,
                pack.bore,
                ring.elastic_pressure,
                back_pressure,
                ring.inner_diameter_ratio,
                ring.axial_width,
            );
            let force = -direction * friction.force;
            outputs.set(io.out_ring_force[r], force);
            if r == 0 {
                outputs.set(io.out_friction_coefficient, friction.coefficient);
            }
            let load =
                ring_load_per_length(ring.elastic_pressure, back_pressure, ring.inner_diameter_ratio, ring.axial_width);
            let duty = duty_parameter(viscosity, velocity, load);
            outputs.set(io.out_regime[r], curve.regime(duty));
            for o in [&io.out_hydrodynamic, &io.out_asperity, &io.out_min_film, &io.out_film_left, &io.out_twist] {
                outputs.set(o[r], f64::NAN);
            }
            total += force;
        }
        Ok(total)
    }
}
