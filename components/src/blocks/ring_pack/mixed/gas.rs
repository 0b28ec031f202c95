//! The gas pressures behind and between the rings of fidelity `mixed`: the fixed fractions of
//! the cylinder pressure, or orifice flow through the ring gaps into the land volumes
//! ([`crate::physics::ring_gas`], land pressures as states); built from the spec here.

use std::f64::consts::PI;

use crate::block::{require_positive, require_range, BuildContext, BuildError};
use crate::physics::ring_gas::{
    fixed_fraction_pressures, land_ring_pressures, RingPackGas, RingPressures, GAS_CONSTANT_AIR,
};

use super::super::build::BuiltRing;
use super::super::spec::{GasModel, RingPackSpec, DEFAULT_GAP_AREA, DEFAULT_LAND_SECTION};
use super::MixedModel;

/// The gas pressures of fidelity `mixed`.
#[derive(Clone, Debug)]
pub(super) enum MixedGas {
    FixedFraction(Vec<f64>),
    Orifice(RingPackGas),
}

impl MixedModel {
    /// Gauge pressures around every ring for the cylinder pressure `p_cylinder` (absolute) and
    /// the land pressures `lands` (absolute, orifice model).
    pub(super) fn pressures(&self, p_cylinder: f64, lands: &[f64], crankcase: f64, out: &mut Vec<RingPressures>) {
        out.clear();
        let gauge = (p_cylinder - crankcase).max(0.0);
        match &self.gas {
            MixedGas::FixedFraction(f) => fixed_fraction_pressures(f, gauge, out),
            MixedGas::Orifice(_) => land_ring_pressures(self.rings.len(), gauge, lands, crankcase, out),
        }
    }
}

impl RingPackSpec {
    /// The gas model, validated.
    pub(super) fn build_gas(
        &self,
        ctx: &BuildContext<'_>,
        bore: f64,
        rings: &[BuiltRing],
    ) -> Result<MixedGas, BuildError> {
        Ok(match self.gas_model {
            GasModel::FixedFraction => MixedGas::FixedFraction(rings.iter().map(|r| r.gas_fraction).collect()),
            GasModel::Orifice => {
                let o = self.orifice.clone().unwrap_or_default();
                let cd = require_range("orifice.discharge_coefficient", o.discharge_coefficient.si(), 1e-3, 1.0)?;
                let kappa = require_range("orifice.heat_capacity_ratio", o.heat_capacity_ratio.si(), 1.0 + 1e-6, 2.0)?;
                let count = rings.len();
                let areas: Vec<f64> = match &o.gap_areas {
                    None => vec![DEFAULT_GAP_AREA; count],
                    Some(a) if a.len() == count => {
                        a.iter().map(|x| require_positive("orifice.gap_areas", x.si())).collect::<Result<_, _>>()?
                    }
                    Some(a) => {
                        return Err(BuildError::param(
                            "orifice.gap_areas",
                            format!("lists {} areas for {count} rings", a.len()),
                        )
                        .valid(format!("{count} gap areas, top first")));
                    }
                };
                let volumes: Vec<f64> = match &o.land_volumes {
                    None => vec![PI * bore * DEFAULT_LAND_SECTION; count.saturating_sub(1)],
                    Some(v) if v.len() + 1 == count => {
                        v.iter().map(|x| require_positive("orifice.land_volumes", x.si())).collect::<Result<_, _>>()?
                    }
                    Some(v) => {
                        return Err(BuildError::param(
                            "orifice.land_volumes",
                            format!("lists {} volumes for the {} lands between {count} rings", v.len(), count - 1),
                        )
                        .valid(format!("{} land volumes, top first", count.saturating_sub(1))));
                    }
                };
                let temperature = match o.gas_temperature {
                    Some(t) => require_positive("orifice.gas_temperature", t.si())?,
                    None => ctx.operating_point.oil_temperature,
                };
                MixedGas::Orifice(RingPackGas {
                    gap_areas: areas.iter().map(|a| cd * a).collect(),
                    land_volumes: volumes,
                    temperature,
                    kappa,
                    gas_constant: GAS_CONSTANT_AIR,
                })
            }
        })
    }
}
