//! Patir-Cheng flow factors and shear stress factors of the average Reynolds equation for rough
//! surfaces, and the Gaussian average gap, for isotropic roughness (`gamma = 1`, as 002 §3.2).
//!
//! # Average Reynolds equation (Patir & Cheng 1978; 002 eq 8; 001 ch 5.2.3)
//!
//! For a rough surface 1 sliding at `U1` over a rough surface 2 at `U2`, with nominal gap `h`
//! (separation of the mean planes) and composite rms roughness `sigma`:
//!
//! `d/dx(phi_x h^3/(12 mu) dp/dx) = (U1+U2)/2 dh_T/dx + (U1-U2)/2 sigma dPhi_s/dx + dh_T/dt`,
//!
//! which is 002 eq 8 multiplied by `12 mu` for one moving surface. The shear flow factor of two
//! rough surfaces is `Phi_s = (Vr_1 - Vr_2) Phi_s(H)` with the variance ratios
//! `Vr_i = sigma_i^2 / sigma^2` (Patir & Cheng 1979, "same gamma on both surfaces"): it vanishes
//! for equally rough surfaces. 002 writes `sigma dPhi_s/dx` with no ratio; we keep the ratio of
//! the source.
//!
//! # Fits (Patir & Cheng 1978 table 1 and 1979 tables 1-3, `gamma = 1`, `H = h/sigma`)
//!
//! - pressure flow factor `phi_x = 1 - 0.90 exp(-0.56 H)`;
//! - shear flow factor `Phi_s = 1.899 H^0.98 exp(-0.92 H + 0.05 H^2)` for `H <= 5`,
//!   `Phi_s = 1.126 exp(-0.25 H)` above (the two branches meet at `H = 5`);
//! - shear stress factor `phi_f`, in closed form from the Gaussian height distribution with
//!   `z = H/3`: `phi_f = (35/32) z [(1 - z^2)^3 ln(300 (1 + z)) + (1/60)(-55 + z(132 + z(345 +
//!   z(-160 + z(-405 + z(60 + 147 z))))))]` for `z <= 1` and `phi_f = (35/32) z [(1 - z^2)^3
//!   ln((z + 1)/(z - 1)) + (z/15)(66 + z^2 (30 z^2 - 80))]` above; for `z > 10` the second form
//!   loses digits to cancellation and its series `1 + 1/(9 z^2) + 1/(33 z^4) + 35/(3003 z^6)`
//!   (derived from it, error below 1e-10) is used;
//! - `phi_fs = 11.1 H^2.31 exp(-2.38 H + 0.11 H^2)` for `H < 7`, 0 above (weighted by
//!   `Vr_1 - Vr_2` like `Phi_s`);
//! - `phi_fp = 1 - 1.40 exp(-0.66 H)`.
//!
//! The fits hold for `H > 0.5` (Patir-Cheng's range); below, every factor is held at its value
//! at `H = 0.5`. The coefficients were checked against an independent transcription of the
//! tables (foam-extend's `flowFactorsPatirCheng`).
//!
//! # Mean shear stress (Patir & Cheng 1979)
//!
//! On the stationary surface, in the direction of the sliding velocity `U`:
//! `tau = mu U/h (phi_f + phi_fs) - phi_fp (h/2) dp/dx`. This is 002 eq 6 and 001 ch 3.1.1
//! (`mu U/h - (h/2) dp/dx`) with the roughness corrections of the source.
//!
//! # Average gap
//!
//! For Gaussian summit heights the expected local film thickness is
//! `h_T = int_{-inf}^{h} (h - d) f(d) dd = sigma F_1(-H) = h + sigma F_1(H)` with the Gaussian
//! integral `F_1` of [`crate::asperity`], and `dh_T/dh = 1 - F_0(H)`.

use crate::asperity::{gaussian_integral_0, gaussian_integral_1};

/// Lowest film ratio `H = h/sigma` at which the Patir-Cheng fits are used; below, they are held.
pub const FIT_LOWER_LIMIT: f64 = 0.5;

fn fit_ratio(film_ratio: f64) -> f64 {
    if film_ratio.is_nan() {
        f64::NAN
    } else {
        film_ratio.max(FIT_LOWER_LIMIT)
    }
}

/// Pressure flow factor `phi_x = 1 - 0.90 exp(-0.56 H)` (Patir & Cheng 1978, `gamma = 1`).
pub fn pressure_flow_factor(film_ratio: f64) -> f64 {
    1.0 - 0.90 * (-0.56 * fit_ratio(film_ratio)).exp()
}

/// Shear flow factor `Phi_s(H)` of one rough surface (Patir & Cheng 1979, `gamma = 1`), before
/// the variance-ratio weighting of [`shear_flow_weight`].
pub fn shear_flow_factor(film_ratio: f64) -> f64 {
    let h = fit_ratio(film_ratio);
    if h <= 5.0 {
        1.899 * h.powf(0.98) * (-0.92 * h + 0.05 * h * h).exp()
    } else {
        1.126 * (-0.25 * h).exp()
    }
}

/// The shear stress factors `(phi_f, phi_fs, phi_fp)` of Patir & Cheng 1979 (`gamma = 1`);
/// `phi_fs` before the variance-ratio weighting.
pub fn shear_stress_factors(film_ratio: f64) -> (f64, f64, f64) {
    let h = fit_ratio(film_ratio);
    let phi_fs = if h < 7.0 { 11.1 * h.powf(2.31) * (-2.38 * h + 0.11 * h * h).exp() } else { 0.0 };
    let phi_fp = 1.0 - 1.40 * (-0.66 * h).exp();
    (shear_stress_factor(h), phi_fs, phi_fp)
}

/// `phi_f(H)`, the Couette shear stress factor (closed form, see the module doc).
pub fn shear_stress_factor(film_ratio: f64) -> f64 {
    let h = fit_ratio(film_ratio);
    let z = h / 3.0;
    if z <= 1.0 {
        let poly = -55.0 + z * (132.0 + z * (345.0 + z * (-160.0 + z * (-405.0 + z * (60.0 + 147.0 * z)))));
        let q = 1.0 - z * z;
        35.0 / 32.0 * z * (q * q * q * (300.0 * (1.0 + z)).ln() + poly / 60.0)
    } else if z <= 10.0 {
        let q = 1.0 - z * z;
        let z2 = z * z;
        35.0 / 32.0 * z * (q * q * q * ((z + 1.0) / (z - 1.0)).ln() + z / 15.0 * (66.0 + z2 * (30.0 * z2 - 80.0)))
    } else {
        let w2 = 1.0 / (z * z);
        1.0 + w2 * (1.0 / 9.0 + w2 * (1.0 / 33.0 + w2 * 35.0 / 3003.0))
    }
}

/// The weight `Vr_moving - Vr_stationary = (sigma_m^2 - sigma_s^2) / (sigma_m^2 + sigma_s^2)` of
/// the shear flow and shear stress factors of two surfaces with the same roughness orientation
/// (Patir & Cheng 1979): +1 when only the moving surface is rough, 0 for equal roughness.
pub fn shear_flow_weight(sigma_moving: f64, sigma_stationary: f64) -> f64 {
    let (a, b) = (sigma_moving * sigma_moving, sigma_stationary * sigma_stationary);
    if a + b > 0.0 {
        (a - b) / (a + b)
    } else {
        0.0
    }
}

/// Excess of the average gap over the nominal gap in units of `sigma`: `(h_T - h)/sigma =
/// F_1(H)`, so `h_T = h + sigma F_1(h/sigma)` (Gaussian heights, any `H`, also negative).
pub fn average_gap_excess(film_ratio: f64) -> f64 {
    gaussian_integral_1(film_ratio)
}

/// Average gap `h_T = h + sigma F_1(h/sigma)` (m) for nominal gap `h` and roughness `sigma`.
pub fn average_gap(h: f64, sigma: f64) -> f64 {
    h + sigma * average_gap_excess(h / sigma)
}

/// `dh_T/dh = 1 - F_0(H)`: the fraction of the nominal area not in asperity contact.
pub fn average_gap_slope(film_ratio: f64) -> f64 {
    1.0 - gaussian_integral_0(film_ratio)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol * b.abs().max(1e-300)
    }

    #[test]
    fn pressure_flow_factor_fit_values() {
        // 1 - 0.9 exp(-0.56 H): H = 1, 2, 3, 6 (hand values).
        for (h, v) in [(1.0, 0.485912), (2.0, 0.706348), (3.0, 0.832263), (6.0, 0.968738)] {
            assert!(close(pressure_flow_factor(h), v, 1e-6), "phi_x({h}) = {}", pressure_flow_factor(h));
        }
        // Held below H = 0.5, tends to 1.
        assert_eq!(pressure_flow_factor(0.1), pressure_flow_factor(0.5));
        assert!((pressure_flow_factor(60.0) - 1.0).abs() < 1e-14);
    }

    #[test]
    fn shear_flow_factor_fit_values() {
        // 1.899 H^0.98 exp(-0.92 H + 0.05 H^2) and 1.126 exp(-0.25 H).
        for (h, v) in [(1.0, 0.795589), (2.0, 0.726593), (3.0, 0.553202), (8.0, 0.152388)] {
            assert!(close(shear_flow_factor(h), v, 1e-5), "Phi_s({h}) = {}", shear_flow_factor(h));
        }
        // The branches meet at H = 5 (Patir-Cheng chose A2 for that).
        let below = 1.899 * 5f64.powf(0.98) * (-4.6f64 + 1.25).exp();
        let above = 1.126 * (-1.25f64).exp();
        assert!(close(below, above, 2e-3), "{below} {above}");
        assert!(close(shear_flow_factor(5.0), below, 1e-12));
    }

    #[test]
    fn shear_stress_factor_fit_values() {
        // phi_f closed form: H = 3 (z = 1) gives (35/32)(64/60) = 7/6 exactly; hand values at
        // H = 1, 2, 6.
        assert!(close(shear_stress_factor(3.0), 7.0 / 6.0, 1e-14));
        for (h, v) in [(1.0, 1.6365890015), (2.0, 1.7459750923), (6.0, 1.0298783672), (30.0, 1.0011141521)] {
            assert!(close(shear_stress_factor(h), v, 1e-9), "phi_f({h}) = {}", shear_stress_factor(h));
        }
        // Continuous across the series switch at H = 30.
        assert!(close(shear_stress_factor(30.0 - 1e-9), shear_stress_factor(30.0 + 1e-9), 1e-9));
        assert!((shear_stress_factor(1e4) - 1.0).abs() < 2e-8);
        // phi_fs and phi_fp at H = 1, 2: 11.1 H^2.31 exp(-2.38 H + 0.11 H^2), 1 - 1.4 exp(-0.66 H).
        let (_, fs1, fp1) = shear_stress_factors(1.0);
        let (_, fs2, fp2) = shear_stress_factors(2.0);
        assert!(close(fs1, 11.1 * (-2.27f64).exp(), 1e-12) && close(fs1, 1.146765, 1e-5), "{fs1}");
        assert!(close(fs2, 0.732066, 1e-5), "{fs2}");
        assert!(close(fp1, 0.276408, 1e-5) && close(fp2, 0.626011, 1e-5), "{fp1} {fp2}");
        assert_eq!(shear_stress_factors(7.5).1, 0.0);
    }

    #[test]
    fn average_gap_limits() {
        // Thick film: h_T = h; touching mean planes: h_T = sigma phi(0) = sigma/sqrt(2 pi).
        assert!(close(average_gap(10e-6, 0.5e-6), 10e-6, 1e-15));
        assert!(close(average_gap(0.0, 1e-6), 1e-6 / (2.0 * std::f64::consts::PI).sqrt(), 1e-12));
        // Deep interference: h_T -> 0 from above.
        let deep = average_gap(-5e-6, 1e-6);
        assert!(deep > 0.0 && deep < 1e-11, "{deep}");
        // Slope by differences.
        let (h, s, d) = (0.7e-6, 1e-6, 1e-12);
        let slope = (average_gap(h + d, s) - average_gap(h - d, s)) / (2.0 * d);
        assert!(close(slope, average_gap_slope(0.7), 1e-6));
        assert!(close(shear_flow_weight(2.0, 1.0), 0.6, 1e-15));
        assert_eq!(shear_flow_weight(1.0, 1.0), 0.0);
    }
}
