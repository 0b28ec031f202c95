//! Fidelity `empirical`: the total ring-pack force of 000 eq 1 (Chochulowski) with the user's
//! coefficients ([`crate::physics::piston_friction::EmpiricalRingPack`]); every per-ring
//! diagnostic reads NaN.

use crate::block::{require_positive, BlockError, BuildError, Inputs, Outputs, StepContext};
use crate::physics::piston_friction::EmpiricalRingPack;

use super::spec::RingPackSpec;
use super::{Pack, RingModel};

/// Fidelity `empirical`, built.
pub(super) struct Empirical(EmpiricalRingPack);

impl RingPackSpec {
    /// The coefficients of 000 eq 1, validated.
    pub(super) fn build_empirical(&self) -> Result<Empirical, BuildError> {
        let Some(e) = &self.empirical else {
            return Err(BuildError::param(
                "empirical",
                "fidelity `empirical` needs the coefficients of 000 eq 1 (000 gives the form, not the values)",
            )
            .valid(
                "empirical: {c1, c2, c3, reference_temperature, reference_pressure, reference_bore}, fitted to \
                 a measurement or to the duty_parameter fidelity",
            ));
        };
        if !e.c1.is_finite() || e.c1 < 0.0 {
            return Err(BuildError::param("empirical.c1", format!("must not be negative, got {}", e.c1))
                .valid("a value >= 0, N/(m/s)^0.5"));
        }
        let finite = |param: &str, v: f64| {
            if v.is_finite() {
                Ok(v)
            } else {
                Err(BuildError::param(param, "must be finite").valid("a number"))
            }
        };
        Ok(Empirical(EmpiricalRingPack {
            c1: e.c1,
            c2: finite("empirical.c2", e.c2.si())?,
            c3: finite("empirical.c3", e.c3.si())?,
            reference_temperature: require_positive("empirical.reference_temperature", e.reference_temperature.si())?,
            reference_pressure: require_positive("empirical.reference_pressure", e.reference_pressure.si())?,
            reference_bore: require_positive("empirical.reference_bore", e.reference_bore.si())?,
        }))
    }
}

impl RingModel for Empirical {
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
        for r in 0..io.out_ring_force.len() {
            for o in [
                &io.out_ring_force,
                &io.out_hydrodynamic,
                &io.out_asperity,
                &io.out_min_film,
                &io.out_regime,
                &io.out_film_left,
                &io.out_twist,
            ] {
                outputs.set(o[r], f64::NAN);
            }
        }
        outputs.set(io.out_friction_coefficient, f64::NAN);
        Ok(self.0.friction_force(velocity, temperature, gas_pressure, pack.bore))
    }
}
