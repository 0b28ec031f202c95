//! Spec to runtime: the validation both fidelities share (bore, skirt length and arc, clearance,
//! the duty-parameter coefficients, the oil), so a fidelity swap never meets a bad spec; then the
//! fidelity's model, the ports and the model's states.

use std::f64::consts::PI;

use crate::block::{require_positive, require_range, Block, BlockSpec, BuildContext, BuildError, Interface};

use super::duty_parameter::DutyParameter;
use super::mixed::MixedSkirt;
use super::spec::{Fidelity, PistonSkirtSpec};
use super::{Io, PistonSkirt, SkirtModel, PORTS};

#[typetag::serde(name = "piston_skirt")]
impl BlockSpec for PistonSkirtSpec {
    fn build(&self, ctx: &BuildContext<'_>) -> Result<Box<dyn Block>, BuildError> {
        let bore = require_positive("bore", self.bore.si())?;
        let skirt_length = require_positive("skirt_length", self.skirt_length.si())?;
        let clearance = require_positive("clearance", self.clearance.si())?;
        if clearance >= 0.01 * bore / 2.0 {
            return Err(BuildError::param(
                "clearance",
                format!("radial clearance {clearance:.3e} m is {:.4} of the bore radius", clearance / (bore / 2.0)),
            )
            .valid("a radial clearance below 0.01 of the bore radius (skirts run some 10-50 um)"));
        }
        let arc = self.skirt_arc.si();
        if !(arc > 0.0 && arc <= PI) {
            return Err(BuildError::param("skirt_arc", format!("{} deg per side", arc.to_degrees()))
                .valid("an arc in (0, 180] deg per skirt side"));
        }
        let coefficient = require_positive("skirt_coefficient", self.skirt_coefficient.si())?;
        let exponent = require_range("skirt_exponent", self.skirt_exponent.si(), 0.0, 1.0)?;
        let oil = ctx.oil("oil", &self.oil)?;
        let model: Box<dyn SkirtModel> = match self.fidelity {
            Fidelity::DutyParameter => Box::new(DutyParameter {
                skirt_length,
                clearance,
                wetted_area: 2.0 * arc * bore / 2.0 * skirt_length,
                coefficient,
                exponent,
            }),
            Fidelity::Mixed => Box::new(MixedSkirt::new(self.build_mixed(bore, skirt_length, clearance, arc)?)),
        };
        let interface = model.declare_states(Interface::new(&PORTS).single_section());
        let io = Io::new(&interface);
        Ok(Box::new(PistonSkirt { interface, io, oil, model, warnings: Vec::new() }))
    }

    fn oil_ref(&self) -> Option<&str> {
        Some(&self.oil)
    }
}
