//! Fidelity `duty_parameter` (the default): the always-hydrodynamic skirt of 004 eqs 5-6 with the
//! Petroff (full-clearance) shear as its floor ([`crate::physics::piston_friction`]).

use crate::block::{BlockError, Inputs, Outputs};
use crate::physics::piston_friction::{petroff_shear_force, sign, skirt_hydrodynamic_friction};

use super::{Io, SkirtModel};

/// Fidelity `duty_parameter`, built.
pub(super) struct DutyParameter {
    pub(super) skirt_length: f64,
    pub(super) clearance: f64,
    /// Wetted area of both skirt sides, m2.
    pub(super) wetted_area: f64,
    pub(super) coefficient: f64,
    pub(super) exponent: f64,
}

impl SkirtModel for DutyParameter {
    fn compute(
        &mut self,
        io: &Io,
        viscosity: f64,
        _x: &[f64],
        inputs: Inputs<'_>,
        outputs: &mut Outputs<'_>,
    ) -> Result<f64, BlockError> {
        let velocity = inputs.get(io.in_velocity);
        let side_thrust = inputs.get(io.in_side_thrust);
        let hydrodynamic = skirt_hydrodynamic_friction(
            self.coefficient,
            self.exponent,
            viscosity,
            velocity,
            side_thrust,
            self.skirt_length,
        );
        let full_clearance = petroff_shear_force(viscosity, velocity, self.wetted_area, self.clearance);
        for o in [
            io.out_hydrodynamic,
            io.out_asperity,
            io.out_min_film,
            io.out_top,
            io.out_bottom,
            io.out_tilt,
            io.out_contact,
        ] {
            outputs.set(o, f64::NAN);
        }
        outputs.set(io.out_regime, 0.0);
        Ok(-sign(velocity) * hydrodynamic.max(full_clearance))
    }
}
