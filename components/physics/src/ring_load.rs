//! The radial load of a piston ring on the liner per unit circumference (001 ch 5.2.6): its
//! tangential force, raised by the ring's radial compression (the film it rides on and its
//! thermal growth against the bore) through its tension stiffness `K_T`, plus the gas pressure
//! behind it on the ring's back height. The radial force balance of the mixed ring pack equates
//! it with the film and contact load.

use crate::ring_film::elastic_load_per_length;

/// Thermal expansion of a ring against the liner: the ring grows by `(alpha_ring -
/// alpha_liner) (bore/2) (T - T_ref)` against the bore, which compresses it (`dR_tex - dR_bd` of
/// 001 ch 5.2.6) and raises its tension by `K_T` times that.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThermalExpansion {
    /// `(alpha_ring - alpha_liner) bore/2`, m/K.
    pub growth_per_kelvin: f64,
    /// Temperature at which the tension is given, K.
    pub reference_temperature: f64,
}

impl ThermalExpansion {
    /// From the linear expansion coefficients of ring and liner (1/K), the bore (m) and the
    /// reference temperature (K).
    pub fn new(ring: f64, liner: f64, bore: f64, reference_temperature: f64) -> Self {
        ThermalExpansion { growth_per_kelvin: (ring - liner) * 0.5 * bore, reference_temperature }
    }

    /// The radial growth of the ring against the bore at temperature `t` (K), m.
    pub fn growth(&self, t: f64) -> f64 {
        self.growth_per_kelvin * (t - self.reference_temperature)
    }
}

/// Radial load per unit circumference (N/m) of a ring with tangential force `tension` (N, at
/// the reference state) and tension stiffness `stiffness` (`K_T`, N/m), compressed by its
/// thermal growth `growth` (m, [`ThermalExpansion::growth`]) and the film `film` (m) in a bore
/// `bore` (m), with `back_pressure` (Pa, gauge) behind it acting on `back_height` (m: the height
/// times `d_i/d`): `2 max(F_t + K_T (growth + h), 0) / d + p_back h_back`.
pub fn radial_load_per_length(
    tension: f64,
    stiffness: f64,
    growth: f64,
    film: f64,
    bore: f64,
    back_pressure: f64,
    back_height: f64,
) -> f64 {
    let tension = (tension + stiffness * (growth + film)).max(0.0);
    elastic_load_per_length(tension, bore) + back_pressure * back_height
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thermal_growth_is_relative_to_the_reference() {
        let t = ThermalExpansion::new(1.15e-5, 1.05e-5, 0.1, 300.0);
        assert_eq!(t.growth(300.0), 0.0);
        assert!((t.growth(400.0) - 1e-6 * 0.05 * 100.0).abs() < 1e-15);
    }

    #[test]
    fn load_is_elastic_plus_back_pressure_and_never_pulls() {
        // 20 N in a 100 mm bore: 400 N/m; 1 MPa behind 2 mm: 2000 N/m.
        assert!((radial_load_per_length(20.0, 0.0, 0.0, 1e-6, 0.1, 1e6, 2e-3) - 2400.0).abs() < 1e-9);
        // Stiffness: 1e5 N/m over 10 um adds 1 N of tension, 20 N/m of load.
        assert!((radial_load_per_length(20.0, 1e5, 0.0, 10e-6, 0.1, 0.0, 2e-3) - 420.0).abs() < 1e-9);
        // A growth that would pull the ring off the liner leaves no elastic load.
        assert_eq!(radial_load_per_length(20.0, 1e5, -1.0, 0.0, 0.1, 0.0, 2e-3), 0.0);
    }
}
