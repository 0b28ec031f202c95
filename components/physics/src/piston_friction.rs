//! Piston ring and piston skirt friction in closed form: the duty-parameter models of 004
//! (Taraza et al. 2008, eqs 1-6) and the empirical ring-pack force of 000 eq 1.
//!
//! # Duty-parameter ring model (004 eqs 1-4)
//!
//! The extracted text of 004 is garbled; the forms below were reconstructed from the text, the
//! nomenclature of 004 and a dimensional check, and agree with the flat-slider lubrication
//! result they come from (Yang & Keith 1996, ref 12 of 004; Taraza et al. SAE 2000-01-0921,
//! ref 15):
//!
//! - 004 eq 2, the duty parameter `D = eta |V_P| / (F_N / L)`, with `F_N / L` the radial load per
//!   unit length of contact measured *across* the sliding direction, N/m. For a ring `L` is its
//!   circumference `pi d_C`, so `F_N / L = W'` is the load per unit circumference. `D` is then
//!   dimensionless (Pa.s * m/s / (N/m)), as it must be; the hydrodynamic slider gives
//!   `f ~ sqrt(eta U / W')` independent of the face width, which is what eq 1 with `m = 0.5`
//!   says.
//! - 004 eq 1, hydrodynamic branch `f = C D^m` for `D >= D_cr`, with `C = 1.9..2.25` and
//!   `m = 0.45..0.525` for usual ring profiles.
//! - 004 eq 3, boundary/mixed branch, linear in `D` between the dry friction `f0` at `D = 0` and
//!   `f_cr` at `D_cr`: `f = f0 (1 - D/D_cr) + f_cr D/D_cr` for `D < D_cr`, with `f0 = 0.2`
//!   (cast iron on cast iron), `D_cr = 1e-4` and `f_cr = 0.0225`.
//!   We take `f_cr = C D_cr^m`, so the curve is continuous by construction; with 004's upper
//!   values `C = 2.25`, `m = 0.5` this is exactly the published `f_cr = 0.0225`
//!   (`2.25 * (1e-4)^0.5`), which is why those are the defaults of [`DutyParameterCurve::RING_004`].
//! - 004 eq 4, the ring friction force `F_f,i = f(D_i) * pi d_C [p_i + p_Ci (d_i/d_C)] h_i`:
//!   the radial force on ring `i` is its elastic pressure `p_i` over its face `pi d_C h_i` plus
//!   the gas pressure behind it `p_Ci` acting on its inner face `pi d_i h_i`, so
//!   `W'_i = (F_N/L)_i = h_i (p_i + p_Ci d_i/d_C)`, and `D_i = eta |V_P| / W'_i`. The third (oil
//!   control) ring has no gas term in 004 (`p_C3 = 0`). The printed eq 4 shows only the
//!   hydrodynamic form `C D^m`; the text says the friction coefficient follows eq 3 in the
//!   boundary and mixed domain, so [`ring_friction`] uses the full piecewise curve.
//!
//! # Skirt (004 eqs 5-6)
//!
//! The skirt is taken as always hydrodynamic with the same curve, `m = 0.5` and `C = 5`:
//! `f_s = 5 sqrt(eta |V_P| / (F_N / L_s))` (eq 5) and so `F_fs = f_s F_N = 5 sqrt(F_N eta |V_P| L_s)`
//! (eq 6), where `F_N` is the side thrust and `L_s` the skirt length. Note that 004 uses the skirt
//! *length* as the characteristic length here (not the circumferential extent); we follow 004.
//! [`skirt_hydrodynamic_friction`] keeps `C` and `m` as parameters:
//! `F = C (eta |V| L_s)^m F_N^(1-m)`, which is eq 6 for `m = 0.5`.
//!
//! # Empirical ring pack (000 eq 1)
//!
//! `F = -sign(v) C1 sqrt|v| (1 - C2 (T - T_ref)/T_ref) (1 + C3 (p - p_ref)/p_ref) (D/D_M)^2`,
//! the total ring-pack force from Chochulowski (1985, ref 8 of 000), fitted on a diesel engine.
//! 000 gives the form but not the constants (they are in the thesis), so every coefficient is a
//! user input here. Temperatures are absolute (K) and `p` is the instantaneous cylinder
//! pressure on the same (absolute) basis as `p_ref`: coefficients fitted on another basis
//! (degC, gauge) must be converted. The two correction factors are clamped at zero so a
//! temperature or pressure far outside the fit cannot reverse the force.

/// The friction-coefficient curve of the duty-parameter model (004 eqs 1 and 3).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DutyParameterCurve {
    /// `C` of 004 eq 1 (hydrodynamic branch `f = C D^m`).
    pub coefficient: f64,
    /// `m` of 004 eq 1.
    pub exponent: f64,
    /// Dry friction coefficient `f0` at `D = 0` (004 eq 3).
    pub dry_friction: f64,
    /// Critical duty parameter `D_cr` separating mixed from hydrodynamic lubrication (004 eq 3).
    pub critical_duty: f64,
}

impl DutyParameterCurve {
    /// The ring values of 004: `C = 2.25`, `m = 0.5`, `f0 = 0.2`, `D_cr = 1e-4` (hence
    /// `f_cr = 0.0225`, as published).
    pub const RING_004: DutyParameterCurve =
        DutyParameterCurve { coefficient: 2.25, exponent: 0.5, dry_friction: 0.2, critical_duty: 1e-4 };

    /// Friction coefficient at the critical duty parameter, `f_cr = C D_cr^m`: the value the
    /// mixed branch of 004 eq 3 joins, so the curve is continuous.
    pub fn critical_friction(&self) -> f64 {
        self.coefficient * self.critical_duty.powf(self.exponent)
    }

    /// Friction coefficient at duty parameter `duty` (>= 0): 004 eq 3 below `D_cr`, 004 eq 1
    /// above.
    pub fn friction_coefficient(&self, duty: f64) -> f64 {
        let duty = duty.max(0.0);
        if duty < self.critical_duty {
            let x = duty / self.critical_duty;
            self.dry_friction * (1.0 - x) + self.critical_friction() * x
        } else {
            self.coefficient * duty.powf(self.exponent)
        }
    }

    /// Lubrication regime at duty parameter `duty`: 0 hydrodynamic (`D >= D_cr`, 004 eq 1), 1
    /// boundary/mixed (`0 < D < D_cr`, 004 eq 3), 2 at rest (`D = 0`, dry friction).
    pub fn regime(&self, duty: f64) -> f64 {
        if duty == 0.0 {
            2.0
        } else if duty < self.critical_duty {
            1.0
        } else {
            0.0
        }
    }
}

/// Duty parameter `D = eta |V| / (F_N/L)` (004 eq 2): `viscosity` in Pa.s, `speed` in m/s (its
/// sign is ignored), `load_per_length` in N/m. Infinite for a zero load.
pub fn duty_parameter(viscosity: f64, speed: f64, load_per_length: f64) -> f64 {
    let num = viscosity * speed.abs();
    if load_per_length > 0.0 {
        num / load_per_length
    } else {
        f64::INFINITY
    }
}

/// Radial load per unit circumference of a ring, `W' = h (p_e + p_C d_i/d_C)` (N/m, 004 eq 4):
/// elastic pressure `elastic_pressure` (Pa) on the face, gas pressure `back_pressure` (Pa) behind
/// the ring on its inner face, `inner_diameter_ratio` = `d_i/d_C`, `axial_width` = `h` (m).
pub fn ring_load_per_length(
    elastic_pressure: f64,
    back_pressure: f64,
    inner_diameter_ratio: f64,
    axial_width: f64,
) -> f64 {
    axial_width * (elastic_pressure + back_pressure * inner_diameter_ratio)
}

/// The friction of one ring by the duty-parameter model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RingFriction {
    /// Magnitude of the friction force, N (>= 0).
    pub force: f64,
    /// Friction coefficient `f(D)`.
    pub coefficient: f64,
    /// Duty parameter `D`.
    pub duty_parameter: f64,
    /// Total radial load `F_N = pi d_C W'`, N.
    pub radial_load: f64,
}

/// Friction of one ring, 004 eq 4 with the piecewise curve of eqs 1 and 3:
/// `F = f(D) pi d_C W'`, `W' = h (p_e + p_C d_i/d_C)`, `D = eta |V| / W'`.
///
/// `viscosity` Pa.s, `speed` m/s (sign ignored), `bore` = `d_C` m, `elastic_pressure` and
/// `back_pressure` Pa, `inner_diameter_ratio` = `d_i/d_C`, `axial_width` = `h` m. A ring with no
/// radial load has no friction.
pub fn ring_friction(
    curve: &DutyParameterCurve,
    viscosity: f64,
    speed: f64,
    bore: f64,
    elastic_pressure: f64,
    back_pressure: f64,
    inner_diameter_ratio: f64,
    axial_width: f64,
) -> RingFriction {
    let load_per_length = ring_load_per_length(elastic_pressure, back_pressure, inner_diameter_ratio, axial_width);
    if load_per_length <= 0.0 {
        return RingFriction { force: 0.0, coefficient: 0.0, duty_parameter: f64::INFINITY, radial_load: 0.0 };
    }
    let duty = duty_parameter(viscosity, speed, load_per_length);
    let coefficient = curve.friction_coefficient(duty);
    let radial_load = std::f64::consts::PI * bore * load_per_length;
    RingFriction { force: coefficient * radial_load, coefficient, duty_parameter: duty, radial_load }
}

/// Hydrodynamic skirt friction magnitude (N), 004 eqs 5-6 generalised to `C`, `m`:
/// `F = C (eta |V| L_s)^m F_N^(1-m)`; for `C = 5`, `m = 0.5` this is 004 eq 6,
/// `F = 5 sqrt(F_N eta |V| L_s)`. `normal_force` is the side thrust (its sign is ignored),
/// `skirt_length` = `L_s`.
pub fn skirt_hydrodynamic_friction(
    coefficient: f64,
    exponent: f64,
    viscosity: f64,
    speed: f64,
    normal_force: f64,
    skirt_length: f64,
) -> f64 {
    let shear = viscosity * speed.abs() * skirt_length;
    let load = normal_force.abs();
    if shear <= 0.0 || load <= 0.0 {
        return 0.0;
    }
    coefficient * shear.powf(exponent) * load.powf(1.0 - exponent)
}

/// Viscous (Petroff, Couette) shear force of a film of uniform thickness: `F = eta |V| A / h`
/// (N), for `area` A in m2 and `film_thickness` h in m.
pub fn petroff_shear_force(viscosity: f64, speed: f64, area: f64, film_thickness: f64) -> f64 {
    viscosity * speed.abs() * area / film_thickness
}

/// Elastic (contact) pressure of a ring from its tangential force: `p_e = 2 F_t / (d h)` (Pa).
///
/// Equilibrium of half a ring closed in its bore: the uniform contact pressure on the half
/// circumference projects to `p_e h d`, balanced by the tangential force `F_t` at both cut
/// ends, so `p_e h d = 2 F_t`. (001 ch 5.2.6 gives the ring tension law, not this conversion;
/// it is the standard ring relation, e.g. in ring makers' handbooks.)
pub fn elastic_pressure_from_tangential_force(tangential_force: f64, bore: f64, axial_width: f64) -> f64 {
    2.0 * tangential_force / (bore * axial_width)
}

/// The empirical ring-pack force of 000 eq 1 (Chochulowski 1985). Absolute temperatures and
/// pressures; `c1` in N/(m/s)^0.5.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EmpiricalRingPack {
    /// `C1`, N/(m/s)^0.5: force at 1 m/s in the reference state.
    pub c1: f64,
    /// `C2`: relative temperature sensitivity.
    pub c2: f64,
    /// `C3`: relative pressure sensitivity.
    pub c3: f64,
    /// `T_bez`, K.
    pub reference_temperature: f64,
    /// `p_bez`, Pa.
    pub reference_pressure: f64,
    /// `D_M`, m.
    pub reference_bore: f64,
}

impl EmpiricalRingPack {
    /// Force on the piston along the cylinder axis (N), 000 eq 1: opposes `velocity` (m/s), zero
    /// at zero velocity. `temperature` K, `pressure` Pa (cylinder), `bore` m.
    pub fn friction_force(&self, velocity: f64, temperature: f64, pressure: f64, bore: f64) -> f64 {
        let t_ref = self.reference_temperature;
        let p_ref = self.reference_pressure;
        let temperature_factor = (1.0 - self.c2 * (temperature - t_ref) / t_ref).max(0.0);
        let pressure_factor = (1.0 + self.c3 * (pressure - p_ref) / p_ref).max(0.0);
        let scale = (bore / self.reference_bore).powi(2);
        -sign(velocity) * self.c1 * velocity.abs().sqrt() * temperature_factor * pressure_factor * scale
    }
}

/// `sign(x)` with `sign(0) = 0` (unlike `f64::signum`, which gives 1 at +0).
pub fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// A smooth sign, `x / sqrt(x^2 + w^2)`: 0 at 0, within 0.5 % of +-1 for `|x| > 10 w`. With
/// `w = 0` it is [`sign`]. Used for friction that does not vanish with the sliding speed (the
/// boundary branch at the dead centres), so the force reverses continuously and never reads NaN.
pub fn regularised_sign(x: f64, width: f64) -> f64 {
    if width > 0.0 {
        x / x.hypot(width)
    } else {
        sign(x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const C: DutyParameterCurve = DutyParameterCurve::RING_004;

    #[test]
    fn regime_by_duty_parameter() {
        assert_eq!(C.regime(0.0), 2.0);
        assert_eq!(C.regime(0.5e-4), 1.0);
        assert_eq!(C.regime(1e-4), 0.0);
    }

    #[test]
    fn critical_friction_is_the_published_value() {
        // 004: D_cr = 1e-4, f_cr = 0.0225, reproduced by C = 2.25, m = 0.5.
        assert!((C.critical_friction() - 0.0225).abs() < 1e-15);
    }

    #[test]
    fn curve_is_continuous_at_the_critical_duty_parameter() {
        for curve in [C, DutyParameterCurve { coefficient: 1.9, exponent: 0.45, ..C }] {
            let d = curve.critical_duty;
            let below = curve.friction_coefficient(d * (1.0 - 1e-9));
            let above = curve.friction_coefficient(d * (1.0 + 1e-9));
            assert!((below - above).abs() < 1e-9, "{below} vs {above}");
            assert!((curve.friction_coefficient(d) - curve.critical_friction()).abs() < 1e-15);
        }
    }

    #[test]
    fn curve_limits() {
        // D = 0: dry friction; large D: pure power law.
        assert_eq!(C.friction_coefficient(0.0), 0.2);
        assert_eq!(C.friction_coefficient(-1.0), 0.2);
        assert!((C.friction_coefficient(1e-2) - 2.25 * 0.1).abs() < 1e-14);
    }

    #[test]
    fn curve_hand_values() {
        // Mixed: D = 0.5e-4 -> 0.2 * 0.5 + 0.0225 * 0.5 = 0.11125.
        assert!((C.friction_coefficient(0.5e-4) - 0.11125).abs() < 1e-14);
        // Hydrodynamic: D = 4e-4 -> 2.25 * 0.02 = 0.045.
        assert!((C.friction_coefficient(4e-4) - 0.045).abs() < 1e-14);
    }

    #[test]
    fn ring_force_hydrodynamic_hand_value() {
        // h = 3 mm, p_e = 0.15 MPa, no gas: W' = 450 N/m; eta = 0.01 Pa.s, V = 10 m/s:
        // D = 0.1/450 = 2.2222e-4, f = 2.25 sqrt(D) = 0.0335410, F_N = pi 0.1 450 = 141.372 N,
        // F = 4.741750 N.
        let r = ring_friction(&C, 0.01, -10.0, 0.1, 0.15e6, 0.0, 1.0, 3e-3);
        assert!((r.duty_parameter / (0.1 / 450.0) - 1.0).abs() < 1e-12);
        assert!((r.coefficient - 0.0335410196625).abs() < 1e-10, "{}", r.coefficient);
        assert!((r.radial_load - 141.3716694115).abs() < 1e-9);
        assert!((r.force - 4.741750).abs() < 1e-6, "{}", r.force);
    }

    #[test]
    fn ring_force_mixed_with_gas_hand_value() {
        // h = 2 mm, p_e = 0.2 MPa, p_C = 5 MPa, d_i/d_C = 0.9: W' = 0.002 * 4.7e6 = 9400 N/m.
        // eta = 0.01, V = 5: D = 5.31915e-6 (mixed), x = D/D_cr = 0.0531915,
        // f = 0.2 (1 - x) + 0.0225 x = 0.190559, F = f pi 0.1 9400 = 562.74 N.
        let r = ring_friction(&C, 0.01, 5.0, 0.1, 0.2e6, 5e6, 0.9, 2e-3);
        let x = 0.05 / 9400.0 / 1e-4;
        let f = 0.2 * (1.0 - x) + 0.0225 * x;
        assert!((r.coefficient - f).abs() < 1e-14);
        assert!((r.coefficient - 0.190559).abs() < 1e-6);
        assert!((r.force - f * std::f64::consts::PI * 0.1 * 9400.0).abs() < 1e-9);
        assert!((r.force - 562.74).abs() < 0.01, "{}", r.force);
    }

    #[test]
    fn ring_at_rest_sees_dry_friction_and_unloaded_ring_none() {
        let r = ring_friction(&C, 0.01, 0.0, 0.1, 0.2e6, 0.0, 1.0, 2e-3);
        assert_eq!(r.coefficient, 0.2);
        assert!((r.force - 0.2 * std::f64::consts::PI * 0.1 * 400.0).abs() < 1e-12);
        let r = ring_friction(&C, 0.01, 3.0, 0.1, 0.0, 0.0, 1.0, 2e-3);
        assert_eq!(r.force, 0.0);
        assert!(!r.force.is_nan());
    }

    #[test]
    fn skirt_matches_004_eq_6() {
        // 5 sqrt(2000 * 0.01 * 10 * 0.05) = 5 sqrt(10) = 15.8114 N.
        let f = skirt_hydrodynamic_friction(5.0, 0.5, 0.01, -10.0, 2000.0, 0.05);
        assert!((f - 5.0 * 10f64.sqrt()).abs() < 1e-12);
        // Eq 5 times F_N is eq 6.
        let fs = 5.0 * (0.01f64 * 10.0 / (2000.0 / 0.05)).sqrt();
        assert!((fs * 2000.0 - f).abs() < 1e-9);
        assert_eq!(skirt_hydrodynamic_friction(5.0, 0.5, 0.01, 10.0, 0.0, 0.05), 0.0);
        assert_eq!(skirt_hydrodynamic_friction(5.0, 0.5, 0.01, 0.0, 100.0, 0.05), 0.0);
    }

    #[test]
    fn petroff_and_tangential_force() {
        // 0.01 * 10 * 0.01 / 50e-6 = 20 N.
        assert!((petroff_shear_force(0.01, -10.0, 0.01, 50e-6) - 20.0).abs() < 1e-12);
        // F_t = 20 N, d = 0.1 m, h = 2 mm: p_e = 40 / 2e-4 = 0.2 MPa.
        assert!((elastic_pressure_from_tangential_force(20.0, 0.1, 2e-3) - 0.2e6).abs() < 1e-6);
    }

    #[test]
    fn empirical_ring_pack() {
        let e = EmpiricalRingPack {
            c1: 40.0,
            c2: 0.5,
            c3: 0.1,
            reference_temperature: 363.15,
            reference_pressure: 1e6,
            reference_bore: 0.1,
        };
        // Reference state: F = -C1 sqrt(v).
        assert!((e.friction_force(4.0, 363.15, 1e6, 0.1) + 80.0).abs() < 1e-12);
        assert!((e.friction_force(-4.0, 363.15, 1e6, 0.1) - 80.0).abs() < 1e-12);
        assert_eq!(e.friction_force(0.0, 363.15, 1e6, 0.1), 0.0);
        // T 10 % above reference, p = 3 p_ref, bore 1.2 D_M:
        // 40 * 2 * (1 - 0.05) * (1 + 0.2) * 1.44 = 131.328.
        let f = e.friction_force(4.0, 363.15 * 1.1, 3e6, 0.12);
        assert!((f + 131.328).abs() < 1e-9, "{f}");
        // Factors are clamped at zero far outside the fit.
        assert_eq!(e.friction_force(4.0, 363.15 * 4.0, 1e6, 0.1), 0.0);
    }

    #[test]
    fn signs() {
        assert_eq!(sign(0.0), 0.0);
        assert_eq!(sign(-0.0), 0.0);
        assert_eq!(sign(-2.0), -1.0);
        assert_eq!(regularised_sign(0.0, 0.01), 0.0);
        assert_eq!(regularised_sign(0.0, 0.0), 0.0);
        assert!((regularised_sign(0.1, 0.01) - 0.1 / (0.0101f64).sqrt()).abs() < 1e-15);
        assert!(regularised_sign(0.1, 0.01) > 0.995);
        assert_eq!(regularised_sign(-3.0, 0.0), -1.0);
    }
}
