//! Lubricated non-conformal line contacts (cam and follower, roller and race): Hertz line
//! contact, Moes central film thickness, Roelands pressure-viscosity, Eyring-limited viscous
//! shear, Greenwood-Tripp asperity load, the boundary + viscous friction of 002 eqs 16-22, the
//! sliding and entrainment velocities of a contact, and the penalty contact force and
//! stick-slip friction of 000 eqs 2-3.
//!
//! # Conventions
//!
//! `E'` is the reduced modulus of Hamrock and Dowson, `2/E' = (1 - nu1^2)/E1 + (1 - nu2^2)/E2`
//! ([`reduced_modulus`]; twice Johnson's `E*`). `R` is the reduced radius of curvature in the
//! rolling direction, `1/R = 1/R1 + 1/R2` ([`reduced_radius`]; a flat body has infinite radius,
//! a concave one a negative radius). `w'` is the load per unit contact length.
//!
//! # Hertz (002 eqs 14-15)
//!
//! 002 eq 14 prints `p(x) = 0.399 sqrt(w E / (l r)) sqrt(1 - (x / b)^2)` with
//! `b = 1.598 sqrt(w r / (l E))`. Since `0.399 = 1/sqrt(2 pi)` and `1.598 = sqrt(8/pi)`, `E` there
//! is the `E'` above and the forms are the classical ones for two cylinders (Hamrock,
//! *Fundamentals of Fluid Film Lubrication*, rectangular conjunctions; Johnson, *Contact
//! Mechanics*, with `E* = E'/2`):
//! half width `b = sqrt(8 w' R / (pi E'))`, maximum pressure `p_H = sqrt(w' E' / (2 pi R)) =
//! 2 w' / (pi b)`, mean pressure `pi p_H / 4` ([`hertz_line`]). 002 eq 15 is the approach of a
//! *point* contact (`2^(1/3) (w^2 / (E^2 r))^(1/3)`); the approach of a line contact depends on
//! the bodies' depths and is not used here.
//!
//! # Moes film thickness (002 eq 23)
//!
//! The extracted eq 23 lost the signs of two exponents; the form used is the one of Moes (1992,
//! ref 49 of 002) as given by Venner and Lubrecht (*Multilevel Methods in Lubrication*, 2000):
//!
//! `H = [ (H_RI^(7/3) + H_EI^(7/3))^(3s/7) + (H_RP^(-7/2) + H_EP^(-7/2))^(-2s/7) ]^(1/s)`,
//! `s = (7 + 8 exp(-2 H_EI / H_RI)) / 5`,
//! `H_RI = 3 M^-1`, `H_EI = 2.621 M^-1/5`, `H_RP = 1.287 L^2/3`, `H_EP = 1.311 M^-1/8 L^3/4`,
//!
//! with `M = W U^-1/2`, `L = G U^1/4`, `H = (h_c / R) U^-1/2`, `W = w'/(E' R)`, `G = alpha E'`
//! and `U = eta0 u_sum / (E' R)` built on the *sum* velocity `u_sum = u1 + u2` (twice the
//! entrainment velocity). With that velocity the formula agrees with the Dowson-Toyoda central
//! film thickness `H_c = 3.06 U_m^0.69 G^0.56 W^-0.10` (`U_m` on the mean velocity) within 3 %
//! over the cam regime (checked in the tests); with the mean velocity it would be 40 % thinner.
//! The rigid-isoviscous asymptote `3 M^-1` of the fit lies 23 % above Martin's solution
//! `h = 4.9 eta0 u_m R / w'` (Reynolds exit condition); in cam contacts that regime occurs only
//! at vanishing load.
//!
//! # Roelands (002 eqs 20-21)
//!
//! `mu(p) = mu0 exp[ ln(mu0/mu_inf) ((1 + p/p_r)^Z - 1) ]`, `Z = alpha p_r / ln(mu0/mu_inf)`,
//! `p_r = 1.96e8 Pa`, `mu_inf = 6.315e-5 Pa.s` (so `ln(mu0/mu_inf) = ln mu0 + 9.67`, Roelands
//! 1966). `Z` is chosen so that `d ln mu / dp = alpha` at `p = 0` (Barus at low pressure).
//!
//! # Friction (002 eqs 16-22, 004 eqs 11-15)
//!
//! `F = F_b + F_v` (eq 16). Boundary part `F_b = tau0 A_a + m P_a` (eq 17; 004 eq 12): the
//! asperities carry the load `P_a` on the area `A_a` (Greenwood-Tripp, below). Viscous part
//! `F_v = tau (A - A_a)` (eq 18) over the rest of the Hertz area `A = 2 b l`, with the shear
//! stress of the film at the fluid pressure `p_f = (F_N - P_a)/(A - A_a)`:
//! 002 takes the Newtonian `tau = mu_R(p_f) u_s / h` (eq 19) below the Eyring stress `tau0` and
//! the limiting shear `tau = tau0 + kappa p_f` (eq 22) above it. Read literally the switch makes
//! the stress jump by `kappa p_f` (about 40 MPa at 0.5 GPa) at `tau = tau0`; the form used is the
//! continuous one of the Ree-Eyring law (Johnson and Tevaarwerk, Proc. R. Soc. A 356, 1977)
//! capped by that limiting stress ([`viscous_shear_stress`]):
//! `tau = min(tau0 asinh(tau_N / tau0), tau0 + kappa p_f)`, `tau_N = mu_R(p_f) u_s / h`,
//! which is eq 19 for `tau_N << tau0` and eq 22 at high shear. 004 eq 15 is the same limiting
//! branch with `A_a = 0.01 A`.
//!
//! # Asperities (Greenwood-Tripp, as 002 eqs 9-10)
//!
//! `p_a = (16 sqrt 2 / 15) pi (sigma beta eta)^2 sqrt(sigma/beta) E F_5/2(h/sigma)` with
//! `1/E = (1 - nu1^2)/E1 + (1 - nu2^2)/E2 = 2/E'` (002 eq 9), and the contact-area fraction
//! `A_a / A = pi^2 (sigma beta eta)^2 F_2(h/sigma)` (Greenwood and Tripp 1970), where
//! `F_n(x) = (2 pi)^-1/2 int_x^inf (s - x)^n exp(-s^2/2) ds`. The film `h` is the Moes central
//! film. Both are applied to the Hertz area and capped at the load and the area.
//!
//! # Penalty contact and stick-slip (000 eqs 2-3)
//!
//! `F_c = max(k p^e + b(p) dp/dt, 0)` with the damping ramped in by the ADAMS `STEP` from 0 at
//! zero penetration to `b_max` at the penetration depth `d` ([`penalty_contact_force`]; 000
//! writes `- b v` with `v` the velocity of separation), and the friction coefficient
//! `mu = STEP(v, -v_s, -1, v_s, 1) STEP(|v|, v_s, mu_s, v_tr, mu_d)` of 000 eq 3
//! ([`stick_slip_friction_coefficient`]). `STEP(x, x0, h0, x1, h1)` is the cubic
//! `h0 + (h1 - h0) a^2 (3 - 2a)`, `a = (x - x0)/(x1 - x0)`, clamped outside `[x0, x1]`
//! ([`adams_step`]).

use std::f64::consts::PI;

// The Roelands law is the oil's (002 eqs 20-21): one implementation, shared with the 2D film.
pub use crate::oil::{roelands_index, roelands_viscosity, ROELANDS_LIMIT_VISCOSITY, ROELANDS_REFERENCE_PRESSURE};

/// Reduced modulus `E' = 2 / ((1 - nu1^2)/E1 + (1 - nu2^2)/E2)`, Pa.
pub fn reduced_modulus(e1: f64, nu1: f64, e2: f64, nu2: f64) -> f64 {
    2.0 / ((1.0 - nu1 * nu1) / e1 + (1.0 - nu2 * nu2) / e2)
}

/// Reduced radius `R = 1 / (1/R1 + 1/R2)` (m); pass `f64::INFINITY` for a flat body and a
/// negative radius for a concave one. Infinite when both are flat.
pub fn reduced_radius(r1: f64, r2: f64) -> f64 {
    1.0 / (1.0 / r1 + 1.0 / r2)
}

/// A Hertz line contact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HertzLine {
    /// Half width `b` of the contact band, m.
    pub half_width: f64,
    /// Maximum (centre) pressure `p_H`, Pa.
    pub max_pressure: f64,
    /// Mean pressure `pi p_H / 4`, Pa.
    pub mean_pressure: f64,
}

/// Hertz line contact of load per length `w'` (N/m), reduced radius `R` and reduced modulus
/// `E'`: `b = sqrt(8 w' R / (pi E'))`, `p_H = sqrt(w' E' / (2 pi R))` (002 eq 14). Zero for a
/// load `<= 0`.
pub fn hertz_line(load_per_length: f64, reduced_radius: f64, reduced_modulus: f64) -> HertzLine {
    if load_per_length <= 0.0 {
        return HertzLine { half_width: 0.0, max_pressure: 0.0, mean_pressure: 0.0 };
    }
    let half_width = (8.0 * load_per_length * reduced_radius / (PI * reduced_modulus)).sqrt();
    let max_pressure = (load_per_length * reduced_modulus / (2.0 * PI * reduced_radius)).sqrt();
    HertzLine { half_width, max_pressure, mean_pressure: 0.25 * PI * max_pressure }
}

/// Dimensionless groups of a lubricated line contact (Moes): `M = W U^-1/2`, `L = G U^1/4`,
/// and the `U` (on the sum velocity), `W`, `G` they are built from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MoesGroups {
    /// Speed parameter `U = eta0 u_sum / (E' R)`.
    pub speed: f64,
    /// Load parameter `W = w' / (E' R)`.
    pub load: f64,
    /// Material parameter `G = alpha E'`.
    pub material: f64,
    /// Moes load parameter `M = W U^-1/2`.
    pub m: f64,
    /// Moes lubricant parameter `L = G U^1/4`.
    pub l: f64,
}

/// Moes groups for load per length `w'` (N/m), reduced radius `R` (m), reduced modulus `E'`
/// (Pa), viscosity `eta0` (Pa.s), pressure-viscosity coefficient `alpha` (1/Pa) and the sum of
/// the surface velocities relative to the contact `u_sum = u1 + u2` (m/s, >= 0).
pub fn moes_groups(
    load_per_length: f64,
    reduced_radius: f64,
    reduced_modulus: f64,
    viscosity: f64,
    pressure_viscosity: f64,
    sum_velocity: f64,
) -> MoesGroups {
    let speed = viscosity * sum_velocity / (reduced_modulus * reduced_radius);
    let load = load_per_length / (reduced_modulus * reduced_radius);
    let material = pressure_viscosity * reduced_modulus;
    MoesGroups { speed, load, material, m: load / speed.sqrt(), l: material * speed.powf(0.25) }
}

/// The four asymptotes of the Moes line-contact formula, as dimensionless central films `H`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MoesAsymptotes {
    /// Rigid-isoviscous `H_RI = 3 M^-1`.
    pub rigid_isoviscous: f64,
    /// Elastic-isoviscous `H_EI = 2.621 M^-1/5`.
    pub elastic_isoviscous: f64,
    /// Rigid-piezoviscous `H_RP = 1.287 L^2/3`.
    pub rigid_piezoviscous: f64,
    /// Elastic-piezoviscous `H_EP = 1.311 M^-1/8 L^3/4`.
    pub elastic_piezoviscous: f64,
}

/// The asymptotes at `(M, L)`.
pub fn moes_asymptotes(m: f64, l: f64) -> MoesAsymptotes {
    MoesAsymptotes {
        rigid_isoviscous: 3.0 / m,
        elastic_isoviscous: 2.621 * m.powf(-0.2),
        rigid_piezoviscous: 1.287 * l.powf(2.0 / 3.0),
        elastic_piezoviscous: 1.311 * m.powf(-0.125) * l.powf(0.75),
    }
}

/// Dimensionless central film `H = (h_c/R) U^-1/2` of the Moes formula (002 eq 23, form in the
/// module documentation) at `M > 0`, `L >= 0`.
pub fn moes_dimensionless_film(m: f64, l: f64) -> f64 {
    moes_ln_dimensionless_film(m.ln(), l.ln()).exp()
}

/// `ln(a + b)` from `ln a` and `ln b` (either may be `-inf`).
fn ln_add(ln_a: f64, ln_b: f64) -> f64 {
    let (hi, lo) = if ln_a >= ln_b { (ln_a, ln_b) } else { (ln_b, ln_a) };
    if lo == f64::NEG_INFINITY {
        return hi;
    }
    hi + (lo - hi).exp().ln_1p()
}

/// `ln H` of the Moes formula (002 eq 23) from `ln M` and `ln L` (`ln L = -inf` at `L = 0`):
/// the same formula as [`moes_dimensionless_film`] with every power of `M` and `L` taken as
/// `exp(a ln M + b ln L)` and the sums of powers as `ln(e^x + e^y)`, so that one step costs
/// 2 logarithms and 8 exponentials instead of 15 powers.
pub fn moes_ln_dimensionless_film(ln_m: f64, ln_l: f64) -> f64 {
    // ln of the asymptotes (moes_asymptotes).
    let ln_rigid_isoviscous = 3f64.ln() - ln_m;
    let ln_elastic_isoviscous = 2.621f64.ln() - 0.2 * ln_m;
    let s = (7.0 + 8.0 * (-2.0 * (ln_elastic_isoviscous - ln_rigid_isoviscous).exp()).exp()) / 5.0;
    let ln_isoviscous = 3.0 / 7.0 * ln_add(7.0 / 3.0 * ln_rigid_isoviscous, 7.0 / 3.0 * ln_elastic_isoviscous);
    // At L = 0 both piezoviscous asymptotes vanish: 0^(-7/2) = inf, inf^(-2/7) = 0.
    let ln_piezoviscous = if ln_l == f64::NEG_INFINITY {
        f64::NEG_INFINITY
    } else {
        let ln_rigid_piezoviscous = 1.287f64.ln() + 2.0 / 3.0 * ln_l;
        let ln_elastic_piezoviscous = 1.311f64.ln() - 0.125 * ln_m + 0.75 * ln_l;
        -2.0 / 7.0 * ln_add(-3.5 * ln_rigid_piezoviscous, -3.5 * ln_elastic_piezoviscous)
    };
    ln_add(s * ln_isoviscous, s * ln_piezoviscous) / s
}

/// Moes central film (m) from `ln G = ln(alpha E')` (the material group, a constant of the
/// contact and the oil) and the load, geometry and speed of the step; the inputs are the ones
/// of [`moes_central_film_thickness`] and already checked positive.
fn moes_film_from_ln_material(
    ln_material: f64,
    load_per_length: f64,
    reduced_radius: f64,
    reduced_modulus: f64,
    viscosity: f64,
    sum_velocity: f64,
) -> f64 {
    let modulus_radius = reduced_modulus * reduced_radius;
    // ln U, ln W; ln M = ln W - ln U / 2, ln L = ln G + ln U / 4 (moes_groups).
    let ln_speed = (viscosity * sum_velocity / modulus_radius).ln();
    let ln_load = (load_per_length / modulus_radius).ln();
    let ln_film = moes_ln_dimensionless_film(ln_load - 0.5 * ln_speed, ln_material + 0.25 * ln_speed);
    // h_c = H R U^1/2.
    (ln_film + 0.5 * ln_speed).exp() * reduced_radius
}

/// Central film thickness `h_c` (m) of a lubricated line contact by Moes (002 eq 23). Zero
/// without entrainment (`u_sum = 0`), infinite without load.
pub fn moes_central_film_thickness(
    load_per_length: f64,
    reduced_radius: f64,
    reduced_modulus: f64,
    viscosity: f64,
    pressure_viscosity: f64,
    sum_velocity: f64,
) -> f64 {
    if sum_velocity <= 0.0 || viscosity <= 0.0 {
        return 0.0;
    }
    if load_per_length <= 0.0 {
        return f64::INFINITY;
    }
    let ln_material = (pressure_viscosity * reduced_modulus).ln();
    moes_film_from_ln_material(ln_material, load_per_length, reduced_radius, reduced_modulus, viscosity, sum_velocity)
}

/// Roelands viscosity from the Barus coefficient `alpha` instead of `Z`.
pub fn roelands_viscosity_from_alpha(viscosity: f64, pressure_viscosity: f64, pressure: f64) -> f64 {
    roelands_viscosity(viscosity, roelands_index(viscosity, pressure_viscosity), pressure)
}

/// Limiting shear stress `tau0 + kappa p` (002 eq 22), Pa.
pub fn limiting_shear_stress(eyring_stress: f64, slope: f64, pressure: f64) -> f64 {
    eyring_stress + slope * pressure.max(0.0)
}

/// Eyring-limited shear stress of a film (Pa, signed like `sliding_velocity`):
/// `min(tau0 asinh(tau_N/tau0), tau_L)` with the Newtonian stress `tau_N = mu u_s / h`
/// (002 eq 19) and the limiting stress `tau_L` (002 eq 22). A film of zero thickness shears at
/// `tau_L`.
pub fn viscous_shear_stress(
    viscosity: f64,
    sliding_velocity: f64,
    film_thickness: f64,
    eyring_stress: f64,
    limiting_stress: f64,
) -> f64 {
    if sliding_velocity == 0.0 {
        return 0.0;
    }
    let magnitude = if film_thickness > 0.0 {
        let newtonian = viscosity * sliding_velocity.abs() / film_thickness;
        let eyring = if eyring_stress > 0.0 { eyring_stress * (newtonian / eyring_stress).asinh() } else { newtonian };
        eyring.min(limiting_stress)
    } else {
        limiting_stress
    };
    magnitude.copysign(sliding_velocity)
}

/// Boundary friction force `tau0 A_a + m P_a` (N) of asperities carrying the load `P_a` (N)
/// on the area `A_a` (m2) (002 eq 17, 004 eq 12).
pub fn boundary_friction_force(
    eyring_stress: f64,
    asperity_area: f64,
    boundary_coefficient: f64,
    asperity_load: f64,
) -> f64 {
    eyring_stress * asperity_area + boundary_coefficient * asperity_load
}

/// The Greenwood-Tripp integral `F_n(x) = (2 pi)^-1/2 int_x^inf (s - x)^n exp(-s^2/2) ds` for
/// `n >= 0`, by Simpson's rule on `s - x = u^2` (which removes the endpoint singularity of
/// non-integer `n`) over `u` in `[0, sqrt(12 + max(0, -x))]` (the integrand is below
/// `exp(-72)` beyond).
pub fn greenwood_tripp_integral(n: f64, x: f64) -> f64 {
    const INTERVALS: usize = 400;
    let u_max = (12.0 + (-x).max(0.0)).sqrt();
    let h = u_max / INTERVALS as f64;
    // u^(2n + 1): a whole power (n = 2, 5/2: u^5, u^6) by multiplication, not by powf.
    let exponent = 2.0 * n + 1.0;
    let whole = exponent.fract() == 0.0 && exponent.abs() <= 64.0;
    let power = |u: f64| if whole { u.powi(exponent as i32) } else { u.powf(exponent) };
    let mut sum = 0.0;
    for i in 0..=INTERVALS {
        let u = i as f64 * h;
        let t = u * u;
        let weight = if i == 0 || i == INTERVALS {
            1.0
        } else if i % 2 == 1 {
            4.0
        } else {
            2.0
        };
        let value = if u == 0.0 { 0.0 } else { 2.0 * power(u) * (-0.5 * (t + x) * (t + x)).exp() };
        sum += weight * value;
    }
    sum * h / 3.0 / (2.0 * PI).sqrt()
}

/// Greenwood-Tripp asperity contact of two rough surfaces, with the integrals `F_2` and
/// `F_5/2` tabulated for film ratios `h/sigma` in `[0, 8]` (ln F interpolated with cubic
/// Lagrange polynomials on a step of 0.02; beyond 8 the asperities carry nothing).
#[derive(Clone, Debug, PartialEq)]
pub struct GreenwoodTripp {
    /// `sigma beta eta` (roughness x asperity radius x asperity density).
    pub sigma_beta_eta: f64,
    /// `sigma / beta`.
    pub sigma_over_beta: f64,
    ln_f2: &'static [f64],
    ln_f52: &'static [f64],
}

/// Step of the Greenwood-Tripp tables in `h/sigma`.
const GT_STEP: f64 = 0.02;
/// Largest film ratio of the tables.
const GT_MAX_RATIO: f64 = 8.0;

impl GreenwoodTripp {
    /// Asperity parameters of 002 table 3 for the camshaft: `sigma beta eta = 0.025`,
    /// `sigma/beta = 0.0009`.
    pub const CAMSHAFT_002: (f64, f64) = (0.025, 0.0009);

    /// Tabulate for the given `sigma beta eta` and `sigma / beta`.
    /// The tables of `ln F_2` and `ln F_5/2` depend on nothing else, so they are computed once
    /// per process (by quadrature) and shared.
    pub fn new(sigma_beta_eta: f64, sigma_over_beta: f64) -> Self {
        static TABLES: std::sync::OnceLock<(Vec<f64>, Vec<f64>)> = std::sync::OnceLock::new();
        let (f2, f52) = TABLES.get_or_init(|| {
            let n = (GT_MAX_RATIO / GT_STEP).round() as usize + 1;
            let table = |order: f64| (0..n).map(|i| greenwood_tripp_integral(order, i as f64 * GT_STEP).ln()).collect();
            (table(2.0), table(2.5))
        });
        GreenwoodTripp { sigma_beta_eta, sigma_over_beta, ln_f2: f2, ln_f52: f52 }
    }

    fn interpolate(table: &[f64], ratio: f64) -> f64 {
        if ratio >= GT_MAX_RATIO {
            return 0.0;
        }
        let x = ratio.max(0.0) / GT_STEP;
        let last = table.len() - 1;
        // Four nodes j0..j0+3 around x.
        let j0 = (x.floor() as usize).saturating_sub(1).min(last - 3);
        let t = x - j0 as f64;
        let (y0, y1, y2, y3) = (table[j0], table[j0 + 1], table[j0 + 2], table[j0 + 3]);
        let ln = -y0 * (t - 1.0) * (t - 2.0) * (t - 3.0) / 6.0 + y1 * t * (t - 2.0) * (t - 3.0) / 2.0
            - y2 * t * (t - 1.0) * (t - 3.0) / 2.0
            + y3 * t * (t - 1.0) * (t - 2.0) / 6.0;
        ln.exp()
    }

    /// `F_2(h/sigma)`.
    pub fn f2(&self, film_ratio: f64) -> f64 {
        Self::interpolate(self.ln_f2, film_ratio)
    }

    /// `F_5/2(h/sigma)`.
    pub fn f52(&self, film_ratio: f64) -> f64 {
        Self::interpolate(self.ln_f52, film_ratio)
    }

    /// Nominal asperity pressure (Pa) at film ratio `h/sigma` between surfaces of reduced
    /// modulus `E'` (002 eq 9 with its `E = E'/2`).
    pub fn asperity_pressure(&self, film_ratio: f64, reduced_modulus: f64) -> f64 {
        16.0 * 2f64.sqrt() / 15.0
            * PI
            * self.sigma_beta_eta.powi(2)
            * self.sigma_over_beta.sqrt()
            * 0.5
            * reduced_modulus
            * self.f52(film_ratio)
    }

    /// Fraction `A_a / A` of the nominal area in asperity contact at film ratio `h/sigma`.
    pub fn asperity_area_fraction(&self, film_ratio: f64) -> f64 {
        PI * PI * self.sigma_beta_eta.powi(2) * self.f2(film_ratio)
    }
}

/// Sliding and entrainment velocities of a contact from the velocities `u1`, `u2` (m/s) of
/// the two surfaces relative to the (moving) contact point, both along the same tangent.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactVelocities {
    /// Sliding velocity `u1 - u2`.
    pub sliding: f64,
    /// Entrainment (mean rolling) velocity `(u1 + u2) / 2`; the Moes sum velocity is twice its
    /// magnitude.
    pub entrainment: f64,
}

impl ContactVelocities {
    /// From the two surface velocities relative to the contact point.
    pub fn from_surfaces(u1: f64, u2: f64) -> Self {
        ContactVelocities { sliding: u1 - u2, entrainment: 0.5 * (u1 + u2) }
    }

    /// Slide-to-roll ratio `|u_s| / |u_e|` (infinite at zero entrainment with sliding).
    pub fn slide_to_roll(&self) -> f64 {
        self.sliding.abs() / self.entrainment.abs()
    }
}

/// The friction parameters of a lubricated line contact (002 eqs 16-22).
#[derive(Clone, Debug, PartialEq)]
pub struct LubricatedLineContact {
    /// Axial length `l` of the contact, m.
    pub width: f64,
    /// Reduced modulus `E'`, Pa.
    pub reduced_modulus: f64,
    /// Composite RMS roughness `sigma`, m.
    pub roughness: f64,
    /// Asperity model.
    pub asperities: GreenwoodTripp,
    /// Eyring stress `tau0`, Pa (002: 2.5 MPa).
    pub eyring_stress: f64,
    /// Pressure coefficient `m` of the boundary shear strength (002, 004: 0.17).
    pub boundary_coefficient: f64,
    /// Slope `kappa` of the limiting shear stress with pressure (002 eq 22: 0.08).
    pub limiting_shear_slope: f64,
}

/// The oil's constants of a [`LubricatedLineContact`] at one temperature: computed once per
/// viscosity (at build or when the oil temperature changes), not per step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactLubricant {
    /// Viscosity `mu0` at ambient pressure, Pa.s.
    pub viscosity: f64,
    /// Barus pressure-viscosity coefficient `alpha`, 1/Pa.
    pub pressure_viscosity: f64,
    /// `ln G = ln(alpha E')` of the Moes formula (`-inf` for `alpha = 0`).
    ln_material: f64,
    /// Roelands index `Z` (002 eq 21).
    roelands_index: f64,
}

/// The state of a lubricated line contact under a load.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LineContactState {
    /// Hertz contact.
    pub hertz: HertzLine,
    /// Moes central film thickness, m.
    pub film_thickness: f64,
    /// Film ratio `h / sigma`.
    pub film_ratio: f64,
    /// Load carried by asperities `P_a`, N.
    pub asperity_load: f64,
    /// Area in asperity contact `A_a`, m2.
    pub asperity_area: f64,
    /// Boundary friction `F_b`, N (>= 0).
    pub boundary_force: f64,
    /// Viscous friction `F_v`, N (>= 0).
    pub viscous_force: f64,
    /// Total friction force magnitude `F_b + F_v`, N; it opposes the sliding.
    pub friction_force: f64,
}

impl LubricatedLineContact {
    /// The contact under normal load `load` (N) with reduced radius `R` (m), oil viscosity
    /// `mu0` (Pa.s) and pressure-viscosity coefficient `alpha` (1/Pa), sliding velocity `u_s`
    /// and entrainment velocity `u_e` (m/s, either sign). 002 eqs 16-23 with the forms of the
    /// module documentation. A load `<= 0` gives an unloaded contact (NaN film).
    pub fn state(
        &self,
        load: f64,
        reduced_radius: f64,
        viscosity: f64,
        pressure_viscosity: f64,
        velocities: ContactVelocities,
    ) -> LineContactState {
        self.state_with(&self.lubricant(viscosity, pressure_viscosity), load, reduced_radius, velocities)
    }

    /// The oil's constants for [`LubricatedLineContact::state_with`] at viscosity `mu0` (Pa.s)
    /// and pressure-viscosity coefficient `alpha` (1/Pa).
    pub fn lubricant(&self, viscosity: f64, pressure_viscosity: f64) -> ContactLubricant {
        ContactLubricant {
            viscosity,
            pressure_viscosity,
            ln_material: (pressure_viscosity * self.reduced_modulus).ln(),
            roelands_index: roelands_index(viscosity, pressure_viscosity),
        }
    }

    /// [`LubricatedLineContact::state`] with the oil's constants computed beforehand.
    pub fn state_with(
        &self,
        lubricant: &ContactLubricant,
        load: f64,
        reduced_radius: f64,
        velocities: ContactVelocities,
    ) -> LineContactState {
        let viscosity = lubricant.viscosity;
        if load <= 0.0 {
            return LineContactState {
                hertz: hertz_line(0.0, reduced_radius, self.reduced_modulus),
                film_thickness: f64::NAN,
                film_ratio: f64::NAN,
                asperity_load: 0.0,
                asperity_area: 0.0,
                boundary_force: 0.0,
                viscous_force: 0.0,
                friction_force: 0.0,
            };
        }
        let load_per_length = load / self.width;
        let hertz = hertz_line(load_per_length, reduced_radius, self.reduced_modulus);
        let area = 2.0 * hertz.half_width * self.width;
        let sum_velocity = 2.0 * velocities.entrainment.abs();
        // moes_central_film_thickness with ln G of the lubricant.
        let film_thickness = if sum_velocity <= 0.0 || viscosity <= 0.0 {
            0.0
        } else {
            moes_film_from_ln_material(
                lubricant.ln_material,
                load_per_length,
                reduced_radius,
                self.reduced_modulus,
                viscosity,
                sum_velocity,
            )
        };
        let film_ratio = film_thickness / self.roughness;
        let asperity_load = (self.asperities.asperity_pressure(film_ratio, self.reduced_modulus) * area).min(load);
        let asperity_area = (self.asperities.asperity_area_fraction(film_ratio) * area).min(area);
        let boundary_force =
            boundary_friction_force(self.eyring_stress, asperity_area, self.boundary_coefficient, asperity_load);
        let fluid_area = area - asperity_area;
        let viscous_force = if fluid_area > 0.0 && load > asperity_load {
            let fluid_pressure = (load - asperity_load) / fluid_area;
            let mu = roelands_viscosity(viscosity, lubricant.roelands_index, fluid_pressure);
            let limit = limiting_shear_stress(self.eyring_stress, self.limiting_shear_slope, fluid_pressure);
            viscous_shear_stress(mu, velocities.sliding, film_thickness, self.eyring_stress, limit).abs() * fluid_area
        } else {
            0.0
        };
        LineContactState {
            hertz,
            film_thickness,
            film_ratio,
            asperity_load,
            asperity_area,
            boundary_force,
            viscous_force,
            friction_force: boundary_force + viscous_force,
        }
    }
}

/// The ADAMS `STEP(x, x0, h0, x1, h1)`: `h0` up to `x0`, `h1` from `x1`, and the cubic
/// `h0 + (h1 - h0) a^2 (3 - 2a)`, `a = (x - x0)/(x1 - x0)`, between (000 eqs 2-3).
pub fn adams_step(x: f64, x0: f64, h0: f64, x1: f64, h1: f64) -> f64 {
    if x <= x0 {
        h0
    } else if x >= x1 {
        h1
    } else {
        let a = (x - x0) / (x1 - x0);
        h0 + (h1 - h0) * a * a * (3.0 - 2.0 * a)
    }
}

/// Penalty contact force (N) of 000 eq 2: `max(k p^e + STEP(p, 0, 0, d, b_max) dp/dt, 0)` for a
/// penetration `p` (m, contact for `p > 0`) growing at `dp/dt` (m/s), stiffness `k` (N/m^e),
/// exponent `e`, maximum damping `b_max` (N.s/m) reached at the penetration depth `d` (m).
pub fn penalty_contact_force(
    stiffness: f64,
    exponent: f64,
    max_damping: f64,
    penetration_depth: f64,
    penetration: f64,
    penetration_rate: f64,
) -> f64 {
    if penetration <= 0.0 {
        return 0.0;
    }
    let damping = adams_step(penetration, 0.0, 0.0, penetration_depth, max_damping);
    (stiffness * penetration.powf(exponent) + damping * penetration_rate).max(0.0)
}

/// Penetration (m) at which the penalty contact of [`penalty_contact_force`] carries `force` (N)
/// at rest: `p = (F / k)^(1/e)`; 0 for no load.
pub fn penalty_static_penetration(stiffness: f64, exponent: f64, force: f64) -> f64 {
    if force > 0.0 {
        (force / stiffness).powf(1.0 / exponent)
    } else {
        0.0
    }
}

/// Tangent stiffness (N/m) of the penalty contact of [`penalty_contact_force`] at rest under
/// `force` (N): `dF/dp = e k p^(e-1)` at the static penetration, `e k (F / k)^((e-1)/e)` (`k`
/// itself for the linear contact, `e = 1`).
pub fn penalty_tangent_stiffness(stiffness: f64, exponent: f64, force: f64) -> f64 {
    exponent * stiffness * (force / stiffness).powf((exponent - 1.0) / exponent)
}

/// Signed friction coefficient of the stick-slip law of 000 eq 3 at slip velocity `v`:
/// `STEP(v, -v_s, -1, v_s, 1) STEP(|v|, v_s, mu_s, v_tr, mu_d)`, with the stiction transition
/// velocity `v_s`, static coefficient `mu_s`, friction transition velocity `v_tr > v_s` and
/// dynamic coefficient `mu_d`.
pub fn stick_slip_friction_coefficient(
    slip_velocity: f64,
    stiction_velocity: f64,
    static_coefficient: f64,
    transition_velocity: f64,
    dynamic_coefficient: f64,
) -> f64 {
    adams_step(slip_velocity, -stiction_velocity, -1.0, stiction_velocity, 1.0)
        * adams_step(
            slip_velocity.abs(),
            stiction_velocity,
            static_coefficient,
            transition_velocity,
            dynamic_coefficient,
        )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    /// Steel on steel with 002 table 3 (camshaft): E = 200 GPa, nu = 0.285.
    fn steel() -> f64 {
        reduced_modulus(200e9, 0.285, 200e9, 0.285)
    }

    #[test]
    fn reduced_modulus_and_radius() {
        assert!(rel(steel(), 200e9 / (1.0 - 0.285f64.powi(2))) < 1e-15);
        assert!(rel(reduced_radius(0.01, 0.02), 0.02 / 3.0) < 1e-15);
        assert_eq!(reduced_radius(0.015, f64::INFINITY), 0.015);
        // Convex on concave: 1/R = 1/10 - 1/30.
        assert!(rel(reduced_radius(0.01, -0.03), 0.015) < 1e-12);
    }

    #[test]
    fn hertz_line_matches_002_coefficients_and_shigley() {
        // 002 eq 14: p_H = 0.399 sqrt(w E / (l r)), b = 1.598 sqrt(w r / (l E)).
        let (w, l, r, e) = (2000.0, 0.012, 0.008, steel());
        let h = hertz_line(w / l, r, e);
        assert!(rel(h.max_pressure, 0.399 * (w * e / (l * r)).sqrt()) < 2e-3, "{h:?}");
        assert!(rel(h.half_width, 1.598 * (w * r / (l * e)).sqrt()) < 2e-3, "{h:?}");
        // Load balance: w' = (pi/2) b p_H.
        assert!(rel(0.5 * PI * h.half_width * h.max_pressure, w / l) < 1e-14);
        // Shigley (Mechanical Engineering Design, cylinders in contact): two steel cylinders
        // d1 = d2 = 40 mm, E = 207 GPa, nu = 0.3, F = 1000 N over l = 10 mm:
        // b = sqrt(2F/(pi l) ((1-nu^2)/E1 + (1-nu^2)/E2) / (1/d1 + 1/d2)) = 0.1058 mm,
        // p_max = 2F/(pi b l) = 601.6 MPa.
        let e = reduced_modulus(207e9, 0.3, 207e9, 0.3);
        let h = hertz_line(1000.0 / 0.01, reduced_radius(0.02, 0.02), e);
        let c = 2.0 * (1.0 - 0.09) / 207e9;
        let b_shigley = (2.0 * 1000.0 / (PI * 0.01) * c / (2.0 / 0.04)).sqrt();
        assert!(rel(h.half_width, b_shigley) < 1e-12);
        assert!((h.half_width * 1e3 - 0.1058).abs() < 5e-4, "{}", h.half_width);
        assert!((h.max_pressure / 1e6 - 601.6).abs() < 0.5, "{}", h.max_pressure);
        assert!(rel(h.mean_pressure, 0.25 * PI * h.max_pressure) < 1e-15);
        assert_eq!(hertz_line(0.0, 0.01, e).max_pressure, 0.0);
    }

    #[test]
    fn moes_reaches_its_asymptotes() {
        // Rigid-isoviscous: small M, small L.
        for m in [1e-3, 1e-2] {
            let h = moes_dimensionless_film(m, 1e-3);
            assert!(rel(h, 3.0 / m) < 1e-3, "M = {m}: {h}");
        }
        // Elastic-isoviscous: large M, L = 0.
        let h = moes_dimensionless_film(1e4, 0.0);
        assert!(rel(h, 2.621 * 1e4f64.powf(-0.2)) < 1e-3, "{h}");
        // Elastic-piezoviscous: large M and L.
        for (m, l) in [(1e4, 30.0), (1e5, 50.0)] {
            let h = moes_dimensionless_film(m, l);
            let ep = moes_asymptotes(m, l).elastic_piezoviscous;
            assert!(rel(h, ep) < 0.01, "M = {m}, L = {l}: {h} vs {ep}");
        }
        // Thicker with a more piezoviscous oil, thinner with more load.
        for m in [0.1, 1.0, 10.0, 100.0, 1000.0] {
            let mut last = 0.0;
            for l in [0.0, 1.0, 3.0, 10.0, 20.0] {
                let h = moes_dimensionless_film(m, l);
                assert!(h > last, "M = {m}, L = {l}");
                last = h;
            }
        }
        for l in [0.0, 5.0, 15.0] {
            let mut last = f64::INFINITY;
            for m in [0.1, 1.0, 10.0, 100.0, 1000.0] {
                let h = moes_dimensionless_film(m, l);
                assert!(h < last, "M = {m}, L = {l}");
                last = h;
            }
        }
    }

    /// The Moes formula written with powers, as in the module documentation.
    fn moes_film_by_powers(m: f64, l: f64) -> f64 {
        let a = moes_asymptotes(m, l);
        let s = (7.0 + 8.0 * (-2.0 * a.elastic_isoviscous / a.rigid_isoviscous).exp()) / 5.0;
        let isoviscous = (a.rigid_isoviscous.powf(7.0 / 3.0) + a.elastic_isoviscous.powf(7.0 / 3.0)).powf(3.0 / 7.0);
        let piezoviscous = (a.rigid_piezoviscous.powf(-3.5) + a.elastic_piezoviscous.powf(-3.5)).powf(-2.0 / 7.0);
        (isoviscous.powf(s) + piezoviscous.powf(s)).powf(1.0 / s)
    }

    #[test]
    fn moes_in_logarithms_equals_the_formula_in_powers() {
        let mut worst: f64 = 0.0;
        for i in 0..=40 {
            let m = 10f64.powf(-3.0 + 0.2 * i as f64);
            for l in [0.0, 1e-3, 0.1, 1.0, 3.0, 7.5, 10.0, 20.0, 50.0] {
                let by_logs = moes_dimensionless_film(m, l);
                let by_powers = moes_film_by_powers(m, l);
                worst = worst.max(rel(by_logs, by_powers));
            }
        }
        assert!(worst < 1e-12, "worst relative difference {worst:e}");
        // The film thickness through the groups, and the contact with its lubricant hoisted.
        let e = steel();
        for (w, r, eta, alpha, u) in [(1e5, 0.01, 0.01, 2.2e-8, 4.0), (3e5, 0.005, 0.004, 1.8e-8, 0.3)] {
            let g = moes_groups(w, r, e, eta, alpha, u);
            let by_powers = moes_film_by_powers(g.m, g.l) * r * g.speed.sqrt();
            assert!(rel(moes_central_film_thickness(w, r, e, eta, alpha, u), by_powers) < 1e-12);
        }
    }

    #[test]
    fn moes_agrees_with_dowson_toyoda_in_the_cam_regime() {
        let e = steel();
        for (r, eta, alpha, w, u_mean) in [
            (0.01, 0.01, 2.2e-8, 1e5, 2.0),
            (0.02, 0.04, 2.0e-8, 5e5, 1.0),
            (0.005, 0.008, 2.2e-8, 3e4, 5.0),
            (0.01, 0.01, 2.2e-8, 3e5, 0.5),
        ] {
            let h = moes_central_film_thickness(w, r, e, eta, alpha, 2.0 * u_mean);
            // Dowson-Toyoda: h_c/R = 3.06 U^0.69 G^0.56 W^-0.10, U on the mean velocity.
            let u = eta * u_mean / (e * r);
            let dt = 3.06 * u.powf(0.69) * (alpha * e).powf(0.56) * (w / (e * r)).powf(-0.1) * r;
            assert!(rel(h, dt) < 0.05, "R {r} eta {eta} w {w} u {u_mean}: Moes {h}, DT {dt}");
        }
        assert_eq!(moes_central_film_thickness(1e5, 0.01, e, 0.01, 2e-8, 0.0), 0.0);
        assert!(moes_central_film_thickness(0.0, 0.01, e, 0.01, 2e-8, 1.0).is_infinite());
        // Groups as defined.
        let g = moes_groups(1e5, 0.01, e, 0.01, 2.2e-8, 4.0);
        assert!(rel(g.m, g.load / g.speed.sqrt()) < 1e-15 && rel(g.l, g.material * g.speed.powf(0.25)) < 1e-15);
    }

    #[test]
    fn roelands_law() {
        let (mu0, alpha): (f64, f64) = (0.01, 2.2e-8);
        let z = roelands_index(mu0, alpha);
        assert!(rel(z, alpha * 1.96e8 / (mu0.ln() + 9.67)) < 1e-4, "{z}");
        assert_eq!(roelands_viscosity(mu0, z, 0.0), mu0);
        assert_eq!(roelands_viscosity(mu0, z, -1e5), mu0);
        // Barus slope at low pressure: d ln mu / dp = alpha.
        let dp = 1e3;
        let slope = (roelands_viscosity(mu0, z, dp) / mu0).ln() / dp;
        assert!(rel(slope, alpha) < 1e-4, "{slope}");
        // Closed form at 0.5 GPa, and below Barus at high pressure.
        let p: f64 = 5e8;
        let expected = mu0 * ((mu0 / 6.315e-5).ln() * ((1.0 + p / 1.96e8).powf(z) - 1.0)).exp();
        assert!(rel(roelands_viscosity_from_alpha(mu0, alpha, p), expected) < 1e-14);
        assert!(expected < mu0 * (alpha * p).exp());
        assert!(expected > 1e3 * mu0);
    }

    #[test]
    fn eyring_shear_limits() {
        let (tau0, limit) = (2.5e6, 42.5e6);
        // Newtonian for small stress (002 eq 19).
        let tau = viscous_shear_stress(0.01, 1.0, 1e-6, tau0, limit);
        assert!(rel(tau, 1e4) < 1e-5, "{tau}");
        // Eyring: tau0 asinh(tau_N / tau0), sign of the sliding.
        let tau = viscous_shear_stress(1.0, -2.0, 1e-6, tau0, limit);
        assert!(rel(tau, -tau0 * (2e6 / tau0).asinh()) < 1e-12);
        // Capped by the limiting stress (002 eq 22).
        assert_eq!(viscous_shear_stress(1e6, 5.0, 1e-7, tau0, limit), limit);
        assert_eq!(viscous_shear_stress(1e3, 5.0, 0.0, tau0, limit), limit);
        assert_eq!(viscous_shear_stress(1e3, 0.0, 1e-7, tau0, limit), 0.0);
        assert_eq!(limiting_shear_stress(tau0, 0.08, 5e8), 42.5e6);
        assert!((boundary_friction_force(2.5e6, 1e-7, 0.17, 10.0) - 1.95).abs() < 1e-15);
    }

    #[test]
    fn greenwood_tripp_integrals() {
        // F_0 = erfc(x / sqrt 2) / 2 and F_1 = phi(x) - x F_0, values from erfc.
        for (x, f0) in [
            (0.0, 0.5),
            (0.5, 0.308_537_538_725_986_9),
            (1.0, 0.158_655_253_931_457),
            (2.0, 0.022_750_131_948_179_2),
            (3.0, 0.001_349_898_031_630_095),
        ] {
            assert!(rel(greenwood_tripp_integral(0.0, x), f0) < 1e-7, "F0({x})");
            let phi = (-0.5 * x * x).exp() / (2.0 * PI).sqrt();
            assert!(rel(greenwood_tripp_integral(1.0, x), phi - x * f0) < 1e-7, "F1({x})");
        }
        // F_2(0) = 1/2, F_5/2(0) = 2^(3/4) Gamma(7/4) / sqrt(2 pi) = 0.61663.
        assert!(rel(greenwood_tripp_integral(2.0, 0.0), 0.5) < 1e-7);
        assert!(rel(greenwood_tripp_integral(2.5, 0.0), 0.616_634_218_996_844) < 1e-6);
        // The widely used fit F_5/2 = 4.4086e-5 (4 - x)^6.804 (Hu et al. 1994) within 12 %.
        let gt = GreenwoodTripp::new(0.025, 0.0009);
        for x in [0.5, 1.0, 1.5, 2.0] {
            let fit = 4.4086e-5 * (4.0f64 - x).powf(6.804);
            assert!(rel(gt.f52(x), fit) < 0.12, "{x}: {} vs {fit}", gt.f52(x));
        }
        // The table reproduces the integral between its nodes.
        for x in [0.0, 0.013, 0.77, 2.345, 5.5] {
            assert!(rel(gt.f52(x), greenwood_tripp_integral(2.5, x)) < 1e-6, "{x}");
            assert!(rel(gt.f2(x), greenwood_tripp_integral(2.0, x)) < 1e-6, "{x}");
        }
        assert_eq!(gt.f52(9.0), 0.0);
        // 002 eq 9 at zero film, E' = 217.7 GPa: 5.97 MPa.
        let p = gt.asperity_pressure(0.0, steel());
        let k = 16.0 * 2f64.sqrt() / 15.0 * PI * 0.025f64.powi(2) * 0.03;
        assert!(rel(p, k * 0.5 * steel() * 0.616_634_218_996_844) < 1e-6, "{p}");
        assert!(rel(gt.asperity_area_fraction(0.0), PI * PI * 0.025f64.powi(2) * 0.5) < 1e-6);
    }

    #[test]
    fn contact_velocities() {
        let v = ContactVelocities::from_surfaces(3.0, 1.0);
        assert_eq!((v.sliding, v.entrainment), (2.0, 2.0));
        assert_eq!(v.slide_to_roll(), 1.0);
        let v = ContactVelocities::from_surfaces(1.0, 1.0);
        assert_eq!(v.sliding, 0.0);
    }

    fn cam_contact() -> LubricatedLineContact {
        LubricatedLineContact {
            width: 0.012,
            reduced_modulus: steel(),
            roughness: 0.15e-6,
            asperities: GreenwoodTripp::new(0.025, 0.0009),
            eyring_stress: 2.5e6,
            boundary_coefficient: 0.17,
            limiting_shear_slope: 0.08,
        }
    }

    #[test]
    fn lubricated_contact_assembles_002_eqs_16_to_22() {
        let c = cam_contact();
        let v = ContactVelocities::from_surfaces(-5.0, 0.0);
        let s = c.state(1000.0, 0.01, 0.01, 2.2e-8, v);
        let hertz = hertz_line(1000.0 / 0.012, 0.01, steel());
        assert_eq!(s.hertz, hertz);
        let area = 2.0 * hertz.half_width * 0.012;
        let h = moes_central_film_thickness(1000.0 / 0.012, 0.01, steel(), 0.01, 2.2e-8, 5.0);
        assert!(rel(s.film_thickness, h) < 1e-15 && rel(s.film_ratio, h / 0.15e-6) < 1e-15);
        let pa = c.asperities.asperity_pressure(h / 0.15e-6, steel()) * area;
        let aa = c.asperities.asperity_area_fraction(h / 0.15e-6) * area;
        assert!(rel(s.asperity_load, pa) < 1e-12 && rel(s.asperity_area, aa) < 1e-12);
        assert!(rel(s.boundary_force, 2.5e6 * aa + 0.17 * pa) < 1e-12);
        let pf = (1000.0 - pa) / (area - aa);
        let mu = roelands_viscosity_from_alpha(0.01, 2.2e-8, pf);
        let tau = (2.5e6 * (mu * 5.0 / h / 2.5e6).asinh()).min(2.5e6 + 0.08 * pf);
        assert!(rel(s.viscous_force, tau * (area - aa)) < 1e-12);
        assert_eq!(s.friction_force, s.boundary_force + s.viscous_force);
        // Friction coefficient of a lubricated flat-tappet contact: a few hundredths.
        let f = s.friction_force / 1000.0;
        assert!((0.01..0.12).contains(&f), "{f}");
        // Pure rolling: only the boundary part remains; no load: nothing.
        let rolling = c.state(1000.0, 0.01, 0.01, 2.2e-8, ContactVelocities::from_surfaces(5.0, 5.0));
        assert_eq!(rolling.viscous_force, 0.0);
        let none = c.state(0.0, 0.01, 0.01, 2.2e-8, v);
        assert_eq!(none.friction_force, 0.0);
        assert!(none.film_thickness.is_nan());
        // Zero entrainment: no film, limiting shear.
        let dry = c.state(1000.0, 0.01, 0.01, 2.2e-8, ContactVelocities::from_surfaces(2.5, -2.5));
        assert_eq!(dry.film_thickness, 0.0);
        assert!(dry.friction_force > s.friction_force);
    }

    #[test]
    fn adams_step_penalty_and_stick_slip() {
        assert_eq!(adams_step(-1.0, 0.0, 2.0, 1.0, 4.0), 2.0);
        assert_eq!(adams_step(2.0, 0.0, 2.0, 1.0, 4.0), 4.0);
        assert_eq!(adams_step(0.5, 0.0, 2.0, 1.0, 4.0), 3.0);
        assert!(rel(adams_step(0.25, 0.0, 0.0, 1.0, 1.0), 0.0625 * 2.5) < 1e-15);
        // Penalty: no force without penetration, Hertz-like power law, damping ramped in.
        assert_eq!(penalty_contact_force(1e8, 1.5, 1e3, 1e-5, -1e-6, -1.0), 0.0);
        assert!(rel(penalty_contact_force(1e8, 1.5, 1e3, 1e-5, 4e-6, 0.0), 1e8 * 8e-9) < 1e-12);
        let with_damping = penalty_contact_force(2e7, 1.0, 1e3, 1e-5, 2e-5, 0.1);
        assert!(rel(with_damping, 2e7 * 2e-5 + 100.0) < 1e-12);
        let half = penalty_contact_force(2e7, 1.0, 1e3, 1e-5, 5e-6, 0.1);
        assert!(rel(half, 100.0 + 50.0) < 1e-12);
        // Separating fast: the force never pulls.
        assert_eq!(penalty_contact_force(2e7, 1.0, 1e4, 1e-5, 2e-5, -100.0), 0.0);
        // Stick-slip coefficient: odd in v, mu_d beyond v_tr, mu_s at v_s, 0 at rest.
        let mu = |v| stick_slip_friction_coefficient(v, 0.01, 0.15, 0.1, 0.08);
        assert_eq!(mu(0.0), 0.0);
        assert_eq!(mu(0.5), 0.08);
        assert_eq!(mu(-0.5), -0.08);
        assert_eq!(mu(0.01), 0.15);
        assert!(mu(0.005) > 0.0 && mu(0.005) < 0.15);
        assert_eq!(mu(-0.03), -mu(0.03));
    }

    #[test]
    fn penalty_static_penetration_and_tangent_stiffness_invert_the_force() {
        for (k, e) in [(2e7, 1.0), (3e9, 1.5), (1e12, 2.2)] {
            let p = penalty_static_penetration(k, e, 800.0);
            assert!(rel(penalty_contact_force(k, e, 0.0, 1e-5, p, 0.0), 800.0) < 1e-12, "{k} {e}");
            // The tangent stiffness is the slope of the force at that penetration.
            let h = 1e-6 * p;
            let slope = (penalty_contact_force(k, e, 0.0, 1e-5, p + h, 0.0)
                - penalty_contact_force(k, e, 0.0, 1e-5, p - h, 0.0))
                / (2.0 * h);
            assert!(rel(penalty_tangent_stiffness(k, e, 800.0), slope) < 1e-6, "{k} {e}");
        }
        assert_eq!(penalty_tangent_stiffness(2e7, 1.0, 800.0), 2e7);
        assert_eq!(penalty_static_penetration(2e7, 1.0, 0.0), 0.0);
        assert_eq!(penalty_static_penetration(2e7, 1.0, -5.0), 0.0);
    }
}
