//! Engine oil properties: Vogel viscosity-temperature law, density, shear thinning, the oil
//! grade table of 003 app. A.2 and the fit of a Vogel law to two measured viscosities.
//!
//! Vogel law in the form of 003 eq 5 and 002 eq 1: `nu0(T) = k exp(theta1 / (theta2 + T))` with
//! `T` in degC (theta1, theta2 in degC as well), giving the low-shear kinematic viscosity. The
//! high-shear viscosity that bearings, rings and skirts see is `nu = nu0 * (mu_inf/mu_0)` (003
//! eq 6). Dynamic viscosity is `mu = rho * nu`. (002 eq 1 writes the law for the dynamic
//! viscosity; 003 eq 5, followed here, for the kinematic one, which is what data sheets give.)
//!
//! Oil data sheets give two kinematic viscosities (40 and 100 degC, ASTM D445) and a density at
//! 15 degC. Two points do not fix the three Vogel constants; [`Vogel::from_40_100`] takes the
//! third point from the ASTM D341 Walther line through the two measurements (the standard
//! chart for extrapolating petroleum-oil viscosity in temperature) at 0 degC, and passes the
//! Vogel law exactly through the three points ([`Vogel::through_points`]). 0 degC was chosen
//! because it keeps the fitted Vogel law within about 2-6 % of the Walther line from 0 to
//! 150 degC for engine oils from SAE 10 to SAE 50 (the test below checks it); a third point
//! at 20 degC or 150 degC gives larger departures at the ends of that range.
//!
//! # Density, specific heat and pressure-viscosity
//!
//! Density against temperature and pressure: 002 eq 2 is GT-SUITE's eight-constant fit
//! `rho(P, T) = a0 + [P + a1 T + a2]^(a3+1)/(a3+1) + P[a4 T^a5 + a6] + a7 sqrt(T)`, whose
//! constants 002 does not print (nor does any data sheet of the library's oils), so the form used
//! is the documented alternative: linear in temperature from the 15 degC data-sheet density,
//! `rho(T, 0) = rho_15 (1 - alpha (T - T_15))`, times the Dowson-Higginson compressibility
//! `rho(p)/rho(0) = 1 + 0.6e-9 p / (1 + 1.7e-9 p)` (p gauge in Pa; Dowson & Higginson,
//! Elastohydrodynamic Lubrication, 1966), which saturates at +35 % and is the standard EHL law.
//! Density enters where heat is carried by oil flow (`rho c_p Q dT`, [`Oil::heat_capacity_flow`]).
//!
//! Specific heat: Cragoe's correlation for petroleum oils (US Bureau of Standards Misc. Publ. 97,
//! 1929), `c_p = (1.6848 + 0.003391 T[degC]) / sqrt(s) kJ/(kg K)` with `s` the specific gravity
//! at 15 degC ([`cragoe_specific_heat`]): 1.9-2.2 kJ/(kg K) for engine oils from 20 to 120 degC.
//!
//! Roelands pressure-viscosity (002 eqs 20-21, 000 eq 5; Roelands 1966), the one law every block
//! uses (the EHL contacts of `physics::contact` and the 2D film of `physics::reynolds` call it):
//! `mu(p) = mu0 exp[ln(mu0/mu_inf) ((1 + p/p_r)^Z - 1)]`, `p_r = 1.96e8 Pa`,
//! `mu_inf = 6.315e-5 Pa.s` (000 eq 5 writes its logarithm, `-9.67`), with the index matched to
//! the Barus coefficient at low pressure, `Z = alpha p_r / ln(mu0/mu_inf)` (002 eq 21).

/// Vogel constants of 003 eq 5, stored in SI: `k` in m2/s, `theta1` and `theta2` in K
/// (numerically equal to the degC values of the tables).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Vogel {
    /// Pre-factor, m2/s.
    pub k: f64,
    /// theta1, K.
    pub theta1: f64,
    /// theta2, K (added to the temperature in degC).
    pub theta2: f64,
}

impl Vogel {
    /// Low-shear kinematic viscosity (m2/s) at absolute temperature `t` (K). 003 eq 5.
    pub fn kinematic_viscosity(&self, t: f64) -> f64 {
        self.k * (self.theta1 / (self.theta2 + (t - 273.15))).exp()
    }
}

/// Oil density against temperature: linear, `rho = rho_ref (1 - alpha (T - T_ref))`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinearDensity {
    /// Density at the reference temperature, kg/m3.
    pub rho_ref: f64,
    /// Reference temperature, K.
    pub t_ref: f64,
    /// Volumetric expansion coefficient, 1/K.
    pub alpha: f64,
}

impl LinearDensity {
    /// Density (kg/m3) at `t` (K) and ambient pressure.
    pub fn density(&self, t: f64) -> f64 {
        self.rho_ref * (1.0 - self.alpha * (t - self.t_ref))
    }

    /// Density (kg/m3) at `t` (K) and gauge pressure `p` (Pa): the linear temperature law times
    /// the Dowson-Higginson compressibility ([`dowson_higginson_density_ratio`]).
    pub fn density_at_pressure(&self, t: f64, p: f64) -> f64 {
        self.density(t) * dowson_higginson_density_ratio(p)
    }
}

/// Dowson-Higginson compressibility `rho(p)/rho(0) = 1 + 0.6e-9 p / (1 + 1.7e-9 p)` at gauge
/// pressure `p` (Pa; sub-ambient pressures read 1). Dowson & Higginson 1966.
pub fn dowson_higginson_density_ratio(p: f64) -> f64 {
    let p = p.max(0.0);
    1.0 + 0.6e-9 * p / (1.0 + 1.7e-9 * p)
}

/// Cragoe's specific heat of a petroleum oil, J/(kg K), at `t` (K) for a density `rho_15`
/// (kg/m3) at 15 degC: `c_p = (1.6848 + 0.003391 T[degC]) / sqrt(rho_15 / 999.1) kJ/(kg K)`
/// (Cragoe 1929; the specific gravity is against water at 15 degC, 999.1 kg/m3).
pub fn cragoe_specific_heat(t: f64, rho_15: f64) -> f64 {
    // Cragoe's form: (0.388 + 0.00045 t_F) / sqrt(s) BTU/(lb F), 1 BTU/(lb F) = 4186.8 J/(kg K).
    let t_f = 32.0 + 1.8 * (t - ZERO_CELSIUS);
    (0.388 + 0.00045 * t_f) * 4186.8 / (rho_15 / WATER_DENSITY_15).sqrt()
}

/// Density of water at 15 degC, kg/m3 (the reference of the specific gravity in Cragoe's law).
const WATER_DENSITY_15: f64 = 999.1;

/// Reference pressure `p_r` of the Roelands law, Pa (002 eq 20, 000 eq 5).
pub const ROELANDS_REFERENCE_PRESSURE: f64 = 1.96e8;

/// Viscosity `mu_inf` the Roelands law tends to, Pa.s (002 eq 21; 000 eq 5 writes
/// `ln(mu_inf) = -9.67`).
pub const ROELANDS_LIMIT_VISCOSITY: f64 = 6.315e-5;

/// `ln(mu0 / mu_inf)` of the Roelands law for an ambient-pressure viscosity `mu0` (Pa.s).
pub fn roelands_log_ratio(viscosity: f64) -> f64 {
    (viscosity / ROELANDS_LIMIT_VISCOSITY).ln()
}

/// Roelands pressure-viscosity index `Z = alpha p_r / ln(mu0/mu_inf)` (002 eq 21) for a
/// viscosity `mu0` (Pa.s) and a Barus coefficient `alpha` (1/Pa), so that
/// `d ln mu / dp = alpha` at `p = 0`. Zero (no pressure effect) for `mu0 <= mu_inf`.
pub fn roelands_index(viscosity: f64, pressure_viscosity: f64) -> f64 {
    let log_ratio = roelands_log_ratio(viscosity);
    if log_ratio > 0.0 {
        pressure_viscosity * ROELANDS_REFERENCE_PRESSURE / log_ratio
    } else {
        0.0
    }
}

/// `ln(mu(p) / mu0) = ln(mu0/mu_inf) ((1 + p/p_r)^z - 1)` of the Roelands law (002 eq 20,
/// 000 eq 5) at gauge pressure `p` (Pa) with index `z` and reference pressure `p_r` (Pa).
/// Zero for `p <= 0` (sub-ambient pressures of a full-film solution) or `mu0 <= mu_inf`.
pub fn roelands_ln_viscosity_ratio(viscosity: f64, z: f64, pressure: f64, reference_pressure: f64) -> f64 {
    let log_ratio = roelands_log_ratio(viscosity);
    if pressure <= 0.0 || log_ratio <= 0.0 {
        return 0.0;
    }
    log_ratio * ((1.0 + pressure / reference_pressure).powf(z) - 1.0)
}

/// Roelands viscosity (Pa.s) at gauge pressure `p` (Pa) of an oil of viscosity `mu0` at
/// ambient pressure and Roelands index `z` (002 eq 20). Sub-ambient pressures read `mu0`.
pub fn roelands_viscosity(viscosity: f64, z: f64, pressure: f64) -> f64 {
    viscosity * roelands_ln_viscosity_ratio(viscosity, z, pressure, ROELANDS_REFERENCE_PRESSURE).exp()
}

/// A lubricant as the blocks see it.
#[derive(Clone, Debug, PartialEq)]
pub struct Oil {
    /// Name (`SAE 15W-40`).
    pub name: String,
    /// Low-shear Vogel law.
    pub vogel: Vogel,
    /// Density law.
    pub density: LinearDensity,
    /// High-shear to low-shear viscosity ratio mu_inf/mu_0 (1 for a monograde).
    pub high_shear_ratio: f64,
    /// Pressure-viscosity coefficient alpha, 1/Pa (Barus/Roelands).
    pub pressure_viscosity: f64,
}

/// Cross's shear-thinning law between the low-shear viscosity `mu_0` and the high-shear
/// viscosity `mu_inf = mu_0 (mu_inf/mu_0)` of a multigrade oil (003 app. A.2 gives the ratio):
/// `mu(rate) = mu_inf + (mu_0 - mu_inf) / (1 + (rate / critical_rate)^m)` (Cross 1965).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CrossLaw {
    /// Shear rate at which the viscosity is half way between the plateaus, 1/s.
    pub critical_shear_rate: f64,
    /// Exponent `m` (1 for Cross's original form).
    pub exponent: f64,
}

impl Default for CrossLaw {
    /// Typical of polymer-thickened engine oils: the transition around 1e6 1/s (the high-shear
    /// viscosity of the SAE J300 HTHS test is measured at 1e6 1/s), `m = 1`.
    fn default() -> Self {
        CrossLaw { critical_shear_rate: 1e6, exponent: 1.0 }
    }
}

impl Oil {
    /// Dynamic viscosity (Pa.s) at `t` (K) and shear rate `rate` (1/s) by Cross's law between
    /// the low- and high-shear plateaus.
    pub fn viscosity_at_shear_rate(&self, t: f64, rate: f64, law: CrossLaw) -> f64 {
        let mu_0 = self.low_shear_viscosity(t);
        let mu_inf = self.viscosity(t);
        mu_inf + (mu_0 - mu_inf) / (1.0 + (rate.abs() / law.critical_shear_rate).powf(law.exponent))
    }

    /// Density (kg/m3) at `t` (K).
    pub fn density(&self, t: f64) -> f64 {
        self.density.density(t)
    }

    /// Density (kg/m3) at `t` (K) and gauge pressure `p` (Pa) (module doc: linear in `T`,
    /// Dowson-Higginson in `p`).
    pub fn density_at_pressure(&self, t: f64, p: f64) -> f64 {
        self.density.density_at_pressure(t, p)
    }

    /// Specific heat (J/(kg K)) at `t` (K): Cragoe's law with the oil's 15 degC density.
    pub fn specific_heat(&self, t: f64) -> f64 {
        cragoe_specific_heat(t, self.density.density(DENSITY_REFERENCE_TEMPERATURE))
    }

    /// Heat capacity flow `rho c_p Q` (W/K) of a volume flow `q` (m3/s) at `t` (K) and
    /// ambient pressure: the heat the flow carries per kelvin of temperature rise.
    pub fn heat_capacity_flow(&self, t: f64, q: f64) -> f64 {
        self.density(t) * self.specific_heat(t) * q
    }

    /// High-shear viscosity (Pa.s) at `t` (K) and gauge pressure `p` (Pa) by the Roelands law
    /// with the oil's Barus coefficient (module doc).
    pub fn viscosity_at_pressure(&self, t: f64, p: f64) -> f64 {
        let mu0 = self.viscosity(t);
        roelands_viscosity(mu0, roelands_index(mu0, self.pressure_viscosity), p)
    }

    /// Low-shear dynamic viscosity (Pa.s) at `t` (K).
    pub fn low_shear_viscosity(&self, t: f64) -> f64 {
        self.vogel.kinematic_viscosity(t) * self.density(t)
    }

    /// High-shear dynamic viscosity (Pa.s) at `t` (K): what films in bearings, rings and
    /// skirts see (003 eq 6).
    pub fn viscosity(&self, t: f64) -> f64 {
        self.low_shear_viscosity(t) * self.high_shear_ratio
    }
}

/// 0 degC in kelvin: the offset between the Vogel law's degC and SI temperatures.
const ZERO_CELSIUS: f64 = 273.15;

/// Reference temperature of oil densities on data sheets (15 degC), K.
pub const DENSITY_REFERENCE_TEMPERATURE: f64 = 288.15;

/// Density assumed at 15 degC for the grades of 003 app. A.2, which gives none: 870 kg/m3, the
/// middle of the 850-890 kg/m3 of engine-oil data sheets (002 table 2: 861 kg/m3 for a 5W30).
pub const ASSUMED_GRADE_DENSITY: f64 = 870.0;

/// Typical volumetric expansion coefficient of engine oils, 1/K (density falls about 6 % from
/// 15 to 110 degC).
pub const TYPICAL_EXPANSION_COEFFICIENT: f64 = 6.5e-4;

/// Typical pressure-viscosity coefficient of mineral engine oils, 1/Pa (22 1/GPa).
pub const TYPICAL_PRESSURE_VISCOSITY: f64 = 2.2e-8;

/// Temperature of the third point of the two-viscosity fit, taken from the Walther line, K.
pub const FIT_THIRD_POINT_TEMPERATURE: f64 = ZERO_CELSIUS;

impl Vogel {
    /// The Vogel law through three points `(T [K], nu [m2/s])` at distinct temperatures,
    /// exactly. With `y = ln nu` and `T` in degC, `y_i - y_j = theta1 (T_j - T_i) / ((theta2 +
    /// T_i)(theta2 + T_j))`, so the ratio `R = (y1 - y2) / (y2 - y3)` of the points sorted by
    /// temperature is linear in theta2:
    /// `theta2 = ((T2 - T1) T3 - R (T3 - T2) T1) / (R (T3 - T2) - (T2 - T1))`,
    /// then `theta1 = (y1 - y2)(theta2 + T1)(theta2 + T2) / (T2 - T1)` and
    /// `ln k = y1 - theta1 / (theta2 + T1)`. Errors when the points admit no Vogel law with
    /// viscosity falling with temperature and no pole at or above the coldest point.
    pub fn through_points(points: [(f64, f64); 3]) -> Result<Vogel, String> {
        let mut pts = points;
        for &(t, nu) in &pts {
            if !(t.is_finite() && t > 0.0) {
                return Err(format!("temperature {t} K is not a finite absolute temperature"));
            }
            if !(nu.is_finite() && nu > 0.0) {
                return Err(format!("viscosity {nu} m2/s is not finite and positive"));
            }
        }
        pts.sort_by(|a, b| a.0.total_cmp(&b.0));
        let t: Vec<f64> = pts.iter().map(|p| p.0 - ZERO_CELSIUS).collect();
        let y: Vec<f64> = pts.iter().map(|p| p.1.ln()).collect();
        if t[1] - t[0] <= 0.0 || t[2] - t[1] <= 0.0 {
            return Err("the three temperatures must be distinct".to_string());
        }
        if !(y[0] > y[1] && y[1] > y[2]) {
            return Err("viscosity must fall with temperature through the three points".to_string());
        }
        let ratio = (y[0] - y[1]) / (y[1] - y[2]);
        let denominator = ratio * (t[2] - t[1]) - (t[1] - t[0]);
        let theta2 = ((t[1] - t[0]) * t[2] - ratio * (t[2] - t[1]) * t[0]) / denominator;
        if !theta2.is_finite() || theta2 + t[0] <= 0.0 {
            return Err(format!(
                "the points admit no Vogel law without a pole above the coldest point (theta2 = {theta2} K): \
                 ln(viscosity) must be convex in temperature"
            ));
        }
        let theta1 = (y[0] - y[1]) * (theta2 + t[0]) * (theta2 + t[1]) / (t[1] - t[0]);
        let k = (y[0] - theta1 / (theta2 + t[0])).exp();
        if !(theta1 > 0.0 && k > 0.0 && k.is_finite()) {
            return Err(format!("degenerate Vogel fit: k = {k}, theta1 = {theta1}"));
        }
        Ok(Vogel { k, theta1, theta2 })
    }

    /// The Vogel law of an oil given by its kinematic viscosities at 40 and 100 degC (m2/s):
    /// exact through both, and through the ASTM D341 Walther line of the two at 0 degC
    /// ([`FIT_THIRD_POINT_TEMPERATURE`]). See the module documentation for why.
    pub fn from_40_100(nu_40: f64, nu_100: f64) -> Result<Vogel, String> {
        let (t40, t100) = (ZERO_CELSIUS + 40.0, ZERO_CELSIUS + 100.0);
        let walther = Walther::through((t40, nu_40), (t100, nu_100))?;
        let t3 = FIT_THIRD_POINT_TEMPERATURE;
        Vogel::through_points([(t3, walther.kinematic_viscosity(t3)), (t40, nu_40), (t100, nu_100)])
    }
}

/// The ASTM D341 (Walther) viscosity-temperature line,
/// `log10(log10(nu + 0.7)) = a - b log10(T)` with `nu` in cSt and `T` in K. The `0.7` form
/// is the standard's for viscosities of 2 cSt and above.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Walther {
    /// Intercept `a`.
    pub a: f64,
    /// Slope `b`.
    pub b: f64,
}

impl Walther {
    /// The Walther line through two points `(T [K], nu [m2/s])`, each at least 2 cSt, the
    /// colder one more viscous.
    pub fn through(p1: (f64, f64), p2: (f64, f64)) -> Result<Walther, String> {
        let (cold, hot) = if p1.0 <= p2.0 { (p1, p2) } else { (p2, p1) };
        for &(t, nu) in &[cold, hot] {
            if !(t.is_finite() && t > 0.0) {
                return Err(format!("temperature {t} K is not a finite absolute temperature"));
            }
            if !(nu.is_finite() && nu >= 2e-6) {
                return Err(format!(
                    "viscosity {} cSt is outside the Walther (ASTM D341) form, valid from 2 cSt",
                    nu * 1e6
                ));
            }
        }
        if hot.0 - cold.0 <= 0.0 {
            return Err("the two temperatures must differ".to_string());
        }
        if cold.1 <= hot.1 {
            return Err(format!(
                "viscosity must fall with temperature: {} cSt at {} degC, {} cSt at {} degC",
                cold.1 * 1e6,
                cold.0 - ZERO_CELSIUS,
                hot.1 * 1e6,
                hot.0 - ZERO_CELSIUS
            ));
        }
        let z = |nu: f64| (nu * 1e6 + 0.7).log10().log10();
        let b = (z(cold.1) - z(hot.1)) / (hot.0.log10() - cold.0.log10());
        let a = z(cold.1) + b * cold.0.log10();
        Ok(Walther { a, b })
    }

    /// Kinematic viscosity (m2/s) at `t` (K).
    pub fn kinematic_viscosity(&self, t: f64) -> f64 {
        let z = self.a - self.b * t.log10();
        (10f64.powf(10f64.powf(z)) - 0.7) * 1e-6
    }
}

/// One oil of the grade table of 003 app. A.2: Vogel constants of 003 eq 5 as printed (k in
/// cSt, theta1 and theta2 in degC) and the high-shear to low-shear ratio of 003 eq 6. (The
/// table also lists columns `c1`, `c2` that no equation of 003 uses; they are not kept.)
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OilGrade {
    /// Canonical name (`SAE 15W-40 B`).
    pub name: &'static str,
    /// Vogel k, cSt.
    pub k_cst: f64,
    /// Vogel theta1, degC.
    pub theta1: f64,
    /// Vogel theta2, degC.
    pub theta2: f64,
    /// mu_inf / mu_0.
    pub high_shear_ratio: f64,
}

impl OilGrade {
    /// The grade's low-shear Vogel law in SI.
    pub fn vogel(&self) -> Vogel {
        Vogel { k: self.k_cst * 1e-6, theta1: self.theta1, theta2: self.theta2 }
    }

    /// The grade as an [`Oil`]: its Vogel law and shear ratio, with the assumed density
    /// ([`ASSUMED_GRADE_DENSITY`] at 15 degC, [`TYPICAL_EXPANSION_COEFFICIENT`]) and the
    /// typical pressure-viscosity coefficient, none of which 003 gives.
    pub fn oil(&self) -> Oil {
        Oil {
            name: self.name.to_string(),
            vogel: self.vogel(),
            density: LinearDensity {
                rho_ref: ASSUMED_GRADE_DENSITY,
                t_ref: DENSITY_REFERENCE_TEMPERATURE,
                alpha: TYPICAL_EXPANSION_COEFFICIENT,
            },
            high_shear_ratio: self.high_shear_ratio,
            pressure_viscosity: TYPICAL_PRESSURE_VISCOSITY,
        }
    }
}

/// The grade table of 003 app. A.2, in its order. The table has two oils each of 10W-50 and
/// 15W-40 (`A`, `B`).
const GRADES: [OilGrade; 12] = [
    OilGrade { name: "SAE 0W-40", k_cst: 0.01341, theta1: 1986.4, theta2: 189.7, high_shear_ratio: 0.67 },
    OilGrade { name: "SAE 5W-20", k_cst: 0.04576, theta1: 1224.0, theta2: 134.1, high_shear_ratio: 0.94 },
    OilGrade { name: "SAE 5W-40", k_cst: 0.15, theta1: 1018.74, theta2: 125.91, high_shear_ratio: 0.8 },
    OilGrade { name: "SAE 10W-30", k_cst: 0.1403, theta1: 869.72, theta2: 104.4, high_shear_ratio: 0.76 },
    OilGrade { name: "SAE 10W-50 A", k_cst: 0.0352, theta1: 1658.88, theta2: 163.54, high_shear_ratio: 0.49 },
    OilGrade { name: "SAE 10W-50 B", k_cst: 0.0507, theta1: 1362.4, theta2: 129.8, high_shear_ratio: 0.52 },
    OilGrade { name: "SAE 15W-40 A", k_cst: 0.1223, theta1: 933.46, theta2: 103.89, high_shear_ratio: 0.9 },
    OilGrade { name: "SAE 15W-40 B", k_cst: 0.03435, theta1: 1424.3, theta2: 137.2, high_shear_ratio: 0.79 },
    OilGrade { name: "SAE 20W-50", k_cst: 0.0639, theta1: 1255.46, theta2: 117.7, high_shear_ratio: 0.84 },
    OilGrade { name: "SAE 10", k_cst: 0.0258, theta1: 1345.42, theta2: 144.58, high_shear_ratio: 1.0 },
    OilGrade { name: "SAE 30", k_cst: 0.0246, theta1: 1432.29, theta2: 132.94, high_shear_ratio: 1.0 },
    OilGrade { name: "SAE 50", k_cst: 0.0384, theta1: 1349.94, theta2: 115.16, high_shear_ratio: 1.0 },
];

/// Plain names that stand for one oil of a pair: `SAE 15W-40` is `SAE 15W-40 B`, whose 13.9 cSt
/// at 100 degC lies in the SAE J300 band of a 40 grade (12.5 to 16.3 cSt) and is close to the
/// 14.5 cSt of the Mobil Delvac MX 15W-40 the MD13 of 001 ran; `A` gives 11.9 cSt, a 30-grade
/// viscosity. The two 10W-50 oils have the same 100 degC viscosity, so `SAE 10W-50` stays
/// ambiguous and must be written with `A` or `B`.
const ALIASES: [(&str, &str); 1] = [("SAE15W40", "SAE 15W-40 B")];

/// Every grade of 003 app. A.2.
pub fn grades() -> &'static [OilGrade] {
    &GRADES
}

/// `SAE 15W-40`, `sae15w40`, `15w-40 b` -> `SAE15W40`, `SAE15W40B`: upper case, letters and
/// digits only, with the `SAE` prefix.
fn normalize_grade_name(name: &str) -> String {
    let key: String = name.chars().filter(|c| c.is_ascii_alphanumeric()).map(|c| c.to_ascii_uppercase()).collect();
    if key.starts_with("SAE") {
        key
    } else {
        format!("SAE{key}")
    }
}

/// The grade named `name`, matched without regard to case, blanks and dashes, with or without
/// the `SAE` prefix (`SAE 10W-30`, `10w30`), including the plain names of [`ALIASES`].
pub fn find_grade(name: &str) -> Option<&'static OilGrade> {
    let key = normalize_grade_name(name);
    let key =
        ALIASES.iter().find(|(alias, _)| *alias == key).map(|(_, target)| normalize_grade_name(target)).unwrap_or(key);
    GRADES.iter().find(|g| normalize_grade_name(g.name) == key)
}

/// The grade named `name` as an [`Oil`] (see [`OilGrade::oil`] for the assumed density).
pub fn grade(name: &str) -> Option<Oil> {
    find_grade(name).map(OilGrade::oil)
}

#[cfg(test)]
mod tests {
    use super::*;

    const C: f64 = ZERO_CELSIUS;

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    /// Viscosities (cSt) at 40 and 100 degC computed by hand from the printed constants of
    /// 003 app. A.2 (four significant digits), which list no viscosities themselves.
    const GRADE_VISCOSITIES: [(&str, f64, f64); 12] = [
        ("SAE 0W-40", 76.40, 12.74),
        ("SAE 5W-20", 51.73, 8.535),
        ("SAE 5W-40", 69.63, 13.63),
        ("SAE 10W-30", 57.92, 9.885),
        ("SAE 10W-50 A", 121.9, 19.07),
        ("SAE 10W-50 B", 154.7, 19.04),
        ("SAE 15W-40 A", 80.32, 11.91),
        ("SAE 15W-40 B", 106.3, 13.92),
        ("SAE 20W-50", 183.2, 20.42),
        ("SAE 10", 37.78, 6.319),
        ("SAE 30", 97.22, 11.52),
        ("SAE 50", 230.6, 20.38),
    ];

    #[test]
    fn grade_viscosities_at_40_and_100_degc() {
        assert_eq!(grades().len(), GRADE_VISCOSITIES.len());
        for (name, nu40, nu100) in GRADE_VISCOSITIES {
            let g = find_grade(name).unwrap();
            assert_eq!(g.name, name);
            let v = g.vogel();
            let at40 = v.kinematic_viscosity(C + 40.0) * 1e6;
            let at100 = v.kinematic_viscosity(C + 100.0) * 1e6;
            assert!(rel(at40, nu40) < 5e-4, "{name} at 40 degC: {at40}");
            assert!(rel(at100, nu100) < 5e-4, "{name} at 100 degC: {at100}");
        }
    }

    #[test]
    fn multigrades_fall_in_their_sae_j300_band_at_100_degc() {
        // SAE J300 kinematic viscosity at 100 degC, cSt: 20 [6.9, 9.3), 30 [9.3, 12.5),
        // 40 [12.5, 16.3), 50 [16.3, 21.9).
        let band = |hot: u32| match hot {
            20 => (6.9, 9.3),
            30 => (9.3, 12.5),
            40 => (12.5, 16.3),
            50 => (16.3, 21.9),
            _ => unreachable!(),
        };
        for (name, hot) in [
            ("SAE 0W-40", 40),
            ("SAE 5W-20", 20),
            ("SAE 5W-40", 40),
            ("SAE 10W-30", 30),
            ("SAE 10W-50 A", 50),
            ("SAE 10W-50 B", 50),
            ("SAE 15W-40 B", 40),
            ("SAE 20W-50", 50),
            ("SAE 30", 30),
            ("SAE 50", 50),
        ] {
            let nu = find_grade(name).unwrap().vogel().kinematic_viscosity(C + 100.0) * 1e6;
            let (lo, hi) = band(hot);
            assert!((lo..hi).contains(&nu), "{name}: {nu} cSt");
        }
        // The A oil of the 15W-40 pair has a 30-grade viscosity: why `SAE 15W-40` means B.
        let a = find_grade("SAE 15W-40 A").unwrap().vogel().kinematic_viscosity(C + 100.0) * 1e6;
        assert!((9.3..12.5).contains(&a));
    }

    #[test]
    fn grades_against_the_typical_viscosities_of_003_table_1() {
        // 003 table 3.1 (typical data of other oils of the same grades): 5W-20 49.2 / 8.6,
        // 10W-30 74.8 / 10.8, 20W-50 174.4 / 19.1 cSt at 40 / 100 degC. The Vogel oils of
        // app. A.2 are within 7 % of them, except the 10W-30 at 40 degC, 23 % thinner than
        // the (heavier) typical 10W-30 of table 1.
        for (name, nu40, nu100, tol40) in
            [("5W-20", 49.2, 8.6, 0.06), ("10W-30", 74.8, 10.8, 0.24), ("20W-50", 174.4, 19.1, 0.06)]
        {
            let v = find_grade(name).unwrap().vogel();
            assert!(rel(v.kinematic_viscosity(C + 40.0) * 1e6, nu40) < tol40, "{name} at 40");
            assert!(rel(v.kinematic_viscosity(C + 100.0) * 1e6, nu100) < 0.09, "{name} at 100");
        }
    }

    #[test]
    fn grade_names_match_loosely() {
        for name in ["SAE 10W-30", "sae 10w30", "10W-30", "10w30", "SAE-10W-30", " sae10w 30 "] {
            assert_eq!(find_grade(name).unwrap().name, "SAE 10W-30", "{name}");
        }
        assert_eq!(find_grade("SAE 15W-40").unwrap().name, "SAE 15W-40 B");
        assert_eq!(find_grade("15w40a").unwrap().name, "SAE 15W-40 A");
        assert_eq!(find_grade("SAE 30").unwrap().name, "SAE 30");
        assert!(find_grade("SAE 10W-50").is_none(), "ambiguous without A or B");
        assert!(find_grade("SAE 5W-30").is_none());
        assert!(find_grade("").is_none());
        let oil = grade("SAE 15W-40").unwrap();
        assert_eq!(oil.name, "SAE 15W-40 B");
        assert_eq!(oil.high_shear_ratio, 0.79);
        assert_eq!(oil.pressure_viscosity, TYPICAL_PRESSURE_VISCOSITY);
    }

    #[test]
    fn viscosity_falls_with_temperature() {
        for g in grades() {
            let oil = g.oil();
            let mut last = f64::INFINITY;
            for t_c in (-20..=160).step_by(5) {
                let mu = oil.viscosity(C + t_c as f64);
                assert!(mu.is_finite() && mu > 0.0 && mu < last, "{} at {t_c} degC", g.name);
                last = mu;
            }
            // High shear = low shear times the ratio (003 eq 6).
            let t = C + 90.0;
            assert!(rel(oil.viscosity(t), oil.low_shear_viscosity(t) * g.high_shear_ratio) < 1e-15);
        }
    }

    #[test]
    fn density_law_is_linear_from_15_degc() {
        let oil = grade("SAE 10W-30").unwrap();
        assert_eq!(oil.density(DENSITY_REFERENCE_TEMPERATURE), ASSUMED_GRADE_DENSITY);
        let rho100 = oil.density(C + 100.0);
        assert!(rel(rho100, 870.0 * (1.0 - 6.5e-4 * 85.0)) < 1e-15);
        assert!((rho100 - 821.9325).abs() < 1e-9);
        // Dynamic = kinematic x density.
        let t = C + 100.0;
        assert!(rel(oil.low_shear_viscosity(t), oil.vogel.kinematic_viscosity(t) * rho100) < 1e-15);
    }

    #[test]
    fn density_against_pressure_is_dowson_higginson() {
        let oil = grade("SAE 15W-40").unwrap();
        let t = C + 90.0;
        assert_eq!(oil.density_at_pressure(t, 0.0), oil.density(t));
        assert_eq!(oil.density_at_pressure(t, -1e5), oil.density(t));
        // 1 GPa: 1 + 0.6 / 2.7 = 1.2222.
        assert!(rel(oil.density_at_pressure(t, 1e9) / oil.density(t), 1.0 + 0.6 / 2.7) < 1e-14);
        // Low pressure: compressibility 0.6e-9 1/Pa (bulk modulus 1.67 GPa).
        let slope = (oil.density_at_pressure(t, 1e5) / oil.density(t) - 1.0) / 1e5;
        assert!(rel(slope, 0.6e-9) < 1e-3, "{slope}");
        // Saturates at 1 + 0.6/1.7.
        assert!(dowson_higginson_density_ratio(1e15) < 1.0 + 0.6 / 1.7);
        assert!(rel(dowson_higginson_density_ratio(1e15), 1.0 + 0.6 / 1.7) < 1e-5);
    }

    #[test]
    fn cragoe_specific_heat_of_engine_oils() {
        // Cragoe 1929 in BTU/(lb F): (0.388 + 0.00045 t_F) / sqrt(s); 1 BTU/(lb F) = 4186.8 J/(kg K).
        for (t_c, rho) in [(20.0, 870.0), (90.0, 861.0), (120.0, 890.0)] {
            let t_f = 32.0 + 1.8 * t_c;
            let imperial = (0.388 + 0.00045 * t_f) / (rho / 999.1f64).sqrt() * 4186.8;
            assert!(rel(cragoe_specific_heat(C + t_c, rho), imperial) < 1e-14, "{t_c}");
        }
        let oil = grade("SAE 15W-40").unwrap();
        let cp = oil.specific_heat(C + 90.0);
        assert!((2000.0..2200.0).contains(&cp), "{cp}");
        // rho c_p Q of 1 l/min at 90 degC: about 29 W/K.
        let w = oil.heat_capacity_flow(C + 90.0, 1e-3 / 60.0);
        assert!(rel(w, oil.density(C + 90.0) * cp * 1e-3 / 60.0) < 1e-15 && (25.0..35.0).contains(&w), "{w}");
    }

    #[test]
    fn roelands_law_is_barus_at_low_pressure() {
        let (mu0, alpha): (f64, f64) = (0.01, 2.2e-8);
        let z = roelands_index(mu0, alpha);
        assert!(rel(z, alpha * 1.96e8 / (mu0 / 6.315e-5).ln()) < 1e-15);
        // 000 eq 5 writes ln(mu_inf) = -9.67: the same constant to 1e-6.
        assert!(rel(ROELANDS_LIMIT_VISCOSITY.ln(), -9.67) < 1e-6);
        let dp = 1e3;
        let slope = (roelands_viscosity(mu0, z, dp) / mu0).ln() / dp;
        assert!(rel(slope, alpha) < 1e-4, "{slope}");
        assert_eq!(roelands_viscosity(mu0, z, -1e6), mu0);
        assert_eq!(roelands_index(5e-5, alpha), 0.0);
        let p: f64 = 5e8;
        let closed = mu0 * ((mu0 / 6.315e-5).ln() * ((1.0 + p / 1.96e8).powf(z) - 1.0)).exp();
        assert!(rel(roelands_viscosity(mu0, z, p), closed) < 1e-14);
        let oil = grade("SAE 15W-40").unwrap();
        let mu = oil.viscosity(C + 90.0);
        assert!(
            rel(oil.viscosity_at_pressure(C + 90.0, p), roelands_viscosity(mu, roelands_index(mu, 2.2e-8), p)) < 1e-15
        );
    }

    #[test]
    fn three_point_vogel_is_exact_and_recovers_a_vogel_law() {
        let truth = find_grade("SAE 15W-40 B").unwrap().vogel();
        let pts = [C + 0.0, C + 60.0, C + 130.0].map(|t| (t, truth.kinematic_viscosity(t)));
        let fit = Vogel::through_points(pts).unwrap();
        assert!(
            rel(fit.k, truth.k) < 1e-9 && rel(fit.theta1, truth.theta1) < 1e-9 && rel(fit.theta2, truth.theta2) < 1e-9
        );
        // Order of the points does not matter.
        let fit2 = Vogel::through_points([pts[2], pts[0], pts[1]]).unwrap();
        assert!(rel(fit2.theta1, fit.theta1) < 1e-12);
        // Not decreasing, or concave in ln(nu): no Vogel law.
        assert!(Vogel::through_points([(C, 1e-4), (C + 40.0, 2e-4), (C + 100.0, 1e-5)]).is_err());
        assert!(Vogel::through_points([(C, 1e-4), (C + 40.0, 1e-4), (C + 100.0, 1e-5)]).is_err());
        assert!(Vogel::through_points([(C + 40.0, 1e-4), (C + 40.0, 5e-5), (C + 100.0, 1e-5)]).is_err());
        // ln(nu) linear in T (Arrhenius-like, theta2 -> infinity) or concave.
        let linear = [0.0, 50.0, 100.0].map(|t: f64| (C + t, 1e-4 * (-t / 30.0).exp()));
        assert!(Vogel::through_points(linear).is_err());
        assert!(Vogel::through_points([(C, 1e-4), (C + 50.0, 2e-5), (C + 100.0, 1.0e-6)]).is_err());
    }

    #[test]
    fn walther_line_through_two_points() {
        let w = Walther::through((C + 40.0, 62e-6), (C + 100.0, 10.4e-6)).unwrap();
        assert!(rel(w.kinematic_viscosity(C + 40.0), 62e-6) < 1e-12);
        assert!(rel(w.kinematic_viscosity(C + 100.0), 10.4e-6) < 1e-12);
        assert!(Walther::through((C + 40.0, 10e-6), (C + 100.0, 20e-6)).is_err());
        assert!(Walther::through((C + 40.0, 1.5e-6), (C + 100.0, 1e-6)).is_err());
        assert!(Walther::through((C + 40.0, 60e-6), (C + 40.0, 10e-6)).is_err());
    }

    #[test]
    fn two_viscosity_fit_of_the_002_5w30() {
        // 002 table 2: 62 cSt at 40 degC, 10.4 cSt at 100 degC.
        let (nu40, nu100) = (62e-6, 10.4e-6);
        let v = Vogel::from_40_100(nu40, nu100).unwrap();
        assert!(rel(v.kinematic_viscosity(C + 40.0), nu40) < 1e-12);
        assert!(rel(v.kinematic_viscosity(C + 100.0), nu100) < 1e-12);
        let w = Walther::through((C + 40.0, nu40), (C + 100.0, nu100)).unwrap();
        assert!(rel(v.kinematic_viscosity(C), w.kinematic_viscosity(C)) < 1e-12);
        for t_c in (0..=150).step_by(5) {
            let t = C + t_c as f64;
            assert!(rel(v.kinematic_viscosity(t), w.kinematic_viscosity(t)) < 0.03, "{t_c} degC");
        }
        // Constants of the fit (k 0.0902 cSt, theta1 1042 degC, theta2 119.6 degC).
        assert!(rel(v.k * 1e6, 0.0902) < 2e-3 && rel(v.theta1, 1042.4) < 1e-3 && rel(v.theta2, 119.6) < 1e-3, "{v:?}");
    }

    #[test]
    fn two_viscosity_fit_stays_near_walther_for_every_grade() {
        for g in grades() {
            let truth = g.vogel();
            let (nu40, nu100) = (truth.kinematic_viscosity(C + 40.0), truth.kinematic_viscosity(C + 100.0));
            let v = Vogel::from_40_100(nu40, nu100).unwrap();
            let w = Walther::through((C + 40.0, nu40), (C + 100.0, nu100)).unwrap();
            assert!(rel(v.kinematic_viscosity(C + 40.0), nu40) < 1e-12);
            assert!(rel(v.kinematic_viscosity(C + 100.0), nu100) < 1e-12);
            for t_c in (0..=150).step_by(5) {
                let t = C + t_c as f64;
                assert!(rel(v.kinematic_viscosity(t), w.kinematic_viscosity(t)) < 0.06, "{} at {t_c} degC", g.name);
            }
        }
        assert!(Vogel::from_40_100(10e-6, 62e-6).is_err());
        assert!(Vogel::from_40_100(f64::NAN, 10e-6).is_err());
    }

    #[test]
    fn cross_law_spans_the_two_plateaus() {
        let oil = grade("SAE 15W-40").expect("grade");
        let t = 363.15;
        let (mu_0, mu_inf) = (oil.low_shear_viscosity(t), oil.viscosity(t));
        assert!(mu_inf < mu_0);
        let law = CrossLaw::default();
        assert!((oil.viscosity_at_shear_rate(t, 1.0, law) - mu_0).abs() < 1e-5 * mu_0);
        assert!((oil.viscosity_at_shear_rate(t, 1e12, law) - mu_inf).abs() < 1e-5 * mu_inf);
        let mid = oil.viscosity_at_shear_rate(t, law.critical_shear_rate, law);
        assert!((mid - 0.5 * (mu_0 + mu_inf)).abs() < 1e-12 * mu_0);
    }
}
