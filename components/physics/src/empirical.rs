//! Empirical whole-engine friction correlations: the Patton-Nitschke-Heywood model as modified by
//! Sandoval (003, app. A-2), Chen-Flynn and Schwarzmeier-Reulein (001 ch 4.1). Each gives friction
//! mean effective pressures (FMEP) from engine geometry and operating conditions; the functions
//! here take and return SI values and convert internally to the units the correlations were
//! written in.
//!
//! # Patton-Nitschke-Heywood, modified (003)
//!
//! The correlation is written in kPa, mm, rev/min and m/s (003 app. A.1: B, S, D_b, L_b, D_v,
//! L_v in mm; N in rev/min; S_p mean piston speed in m/s; fmep and p in kPa). [`pnh_fmep`] gives
//! every term of the app. A-2 expression (the sum of eqs 7.b, 8.b, 9.b, 10.b, 11, 12, 13):
//!
//! ```text
//! crankshaft (7.b)      1.22e5 D_b/(B^2 S n_c)                        main bearing seals
//!                     + 3.03e-4 s_mu N D_b^3 L_b n_b/(B^2 S n_c)       main bearings, hydrodynamic
//!                     + 1.35e-10 D_b^2 N^2 n_b/n_c                     turbulent dissipation
//! reciprocating (8.b)   2.94e2 s_mu S_p/B                              piston (skirt), hydrodynamic
//!                     + 4.06e4 (F_t/F_to) C_r (1 + 500/N)/B^2          rings, mixed
//!                     + 3.03e-4 s_mu N D_r^3 L_r n_r/(B^2 S n_c)       con-rod bearings
//! gas loading (9.b)     6.89 (p_i/p_a) [0.088 s_mu r_c
//!                                       + 0.182 (F_t/F_to) r_c^(1.33 - 2 K S_p)]   K = 2.38e-2 s/m
//! valvetrain (10.b)     244 s_mu N n_cb/(B^2 S n_c) + 4.12             camshaft bearings and seals
//!                     + C_ff (1 + 500/N) n_v/(S n_c)   (flat followers)   or
//!                       C_rf N n_v/(S n_c)             (roller followers)
//!                     + C_oh s_mu L_v^1.5 N^0.5 n_v/(B S n_c)          oscillating hydrodynamic
//!                     + C_om (1 + 500/N) L_v n_v/(S n_c)               oscillating mixed
//! auxiliaries (11)      6.23 + 5.22e-3 N - 1.79e-7 N^2                 oil, water pump, alternator
//! pumping (12, 13)      (p_a - p_i) + 3.0e-3 (p_i/p_a)^2 S_p^2/(n_iv^2 r_i^4)
//!                     + 0.178 (p_i/p_a S_p)^2 + 3.0e-3 (p_i/p_a)^2 S_p^2/(n_ev^2 r_e^4)
//! ```
//!
//! with `s_mu = sqrt(mu/mu_0)` the viscosity scaling of the hydrodynamic terms (003 eqs 3-4,
//! [`viscosity_scaling`]), `n_b` main bearings, `D_r`, `L_r`, `n_r` the con-rod bearings'
//! diameter, length and number, `n_cb` camshaft bearings, `n_v` the engine's valves, `n_iv`,
//! `n_ev` intake and exhaust valves per cylinder, `r_i`, `r_e` intake and exhaust valve diameter
//! over bore, `L_v` maximum valve lift, `r_c` compression ratio, and the valvetrain constants
//! `C_ff`, `C_rf`, `C_oh`, `C_om` of 003 table 4.2 ([`ValvetrainMechanism::constants`]).
//!
//! The extracted text of 003 garbles several symbols of the app. A-2 expression; the forms used
//! here are those of the component equations 7.b-13 of 003 ch 3.3, which agree with the
//! original (Sandoval & Heywood, SAE 2003-01-0725):
//! - ring term: A-2 prints `F_c/F_to C_r`; eq 8.b has the ring tension ratio `F_t/F_to` times
//!   the roughness constant `C_r` (app. A.1 defines both). Eq 9.b prints `F_i/F_io`: the same
//!   `F_t/F_to`.
//! - con-rod bearing term: A-2 prints `L_p`; eq 8.b and its text ("the same as the term for the
//!   main bearings") give `D_b^3 L_b n_b`, here of the con-rod bearings.
//! - follower terms: A-2 prints `C_ff` twice; eq 10.b has `C_ff` (flat follower, mixed) and
//!   `C_rf` (roller follower); only the one of the engine's follower type applies (003 ch 3.3.4:
//!   "cam follower friction for flat or roller followers").
//! - A-2 prints `C_ab` for the oscillating hydrodynamic constant `C_oh` and `L_s` for the lift
//!   `L_v` of the oscillating mixed term (eqs 10.a, 10.b).
//! - the constant 4.12 kPa, printed at the end of the gas-loading line in A-2, is the camshaft
//!   seal friction added to the camshaft bearing term (003 ch 3.3.4), so it is valvetrain.
//! - pumping: A-2 prints `r_t` in both valve terms; eqs 12 and 13 have `r_i` (intake) and `r_e`
//!   (exhaust). `n_v` in them is the valves of that kind per cylinder: the valve pressure drop
//!   goes with the square of the gas velocity through one valve, `S_p B^2/(n_v D_v^2)`. The
//!   valve constant is Sandoval's 3.0e-3 kPa s^2/m^2 (003 ch 3.3.6), not Patton's 4.12e-3.
//! - table 4.2: the extracted header (`'ollower Roller`) stands for the four columns flat
//!   follower `C_ff`, roller follower `C_rf`, oscillating hydrodynamic `C_oh`, oscillating mixed
//!   `C_om`. The OHV row prints `400 0.5 0.5 32.1`: its roller constant 0.5 is a column slip.
//!   In every other row `C_rf / C_ff` is 3.78e-5 within 1 % (600/0.0227, 400/0.0151,
//!   200/0.0076, 133/0.0050), and the OHV flat constant equals the SOHC rocker arm's (400), so
//!   the OHV roller constant is taken as that row's 0.0151.
//!
//! Pumping (the last line) is reported as a pumping mean effective pressure, apart from
//! friction ([`PnhTerms::pumping`]).
//!
//! # Chen-Flynn (001 ch 4.1.1)
//!
//! `FMEP = FMEP_const + C_1 PCP + C_2 c_p + C_3 c_p^2` with the peak cylinder pressure `PCP` and
//! the mean piston speed `c_p` ([`ChenFlynn`]). 001 gives the form and no constants: they are
//! fitted to the engine.
//!
//! # Schwarzmeier-Reulein (001 ch 4.1.2)
//!
//! A difference to a measured reference point `x` ([`SchwarzmeierReulein`]):
//!
//! ```text
//! fmep = fmep_x + C1 (c_m/T_cyl^1.68 - c_mx/T_cylx^1.68) + C2 (mep/T_cyl^1.68 - mep_x/T_cylx^1.68)
//!      + C3 ((d n)^2/T_oil^1.49 - (d n_x)^2/T_oilx^1.49)
//!      + C4 [(1 + k c_m) mep^1.35 - (1 + k c_mx) mep_x^1.35]
//!      + C5 (n^2 - n_x^2) + C6 (mep/T_oil^1.49 - mep_x/T_oilx^1.49)
//! ```
//!
//! 001 prints `k` as 0.012 in the operating-point bracket and 0.0012 in the reference bracket.
//! A difference to a reference point must use one function for both, or `fmep` would not equal
//! `fmep_x` at the reference point; `k` is one coefficient here ([`SchwarzmeierReulein::
//! injection_speed_coefficient`], 0.012 s/m by default in the block). 001 gives no values of
//! `C1`..`C6`; they are the engine's. Units are SI: `c_m` in m/s, `mep` in Pa, temperatures in K
//! (001: valid for oil and coolant from 293 to 400 K), `d` in m, `n` in rev/s; the constants
//! carry whatever units make each term a pressure in Pa.

use std::f64::consts::PI;

/// Reference viscosity of the PNH calibration: the 10W-30 oil of Patton's engines, 10.6 cSt at
/// 90 degC (003 ch 3.2), m2/s.
pub const PNH_REFERENCE_VISCOSITY: f64 = 10.6e-6;

/// The constant K of the gas-loading exponent of 003 eq 9.a, s/m (003 app. A-2: 2.38e-2). Eq
/// 9.b doubles it to `2 K` for smoother liners.
pub const PNH_GAS_LOADING_K: f64 = 2.38e-2;

/// Viscosity scaling of the PNH hydrodynamic terms, `sqrt(nu / nu_0)` (003 eqs 3-4): `nu` the
/// high-shear kinematic viscosity of the engine's oil at its temperature (003 eqs 5-6), `nu_0`
/// the calibration reference ([`PNH_REFERENCE_VISCOSITY`]). Both in m2/s.
pub fn viscosity_scaling(viscosity: f64, reference_viscosity: f64) -> f64 {
    (viscosity / reference_viscosity).sqrt()
}

/// Mean piston speed `2 S n` (m/s) for stroke `S` (m) at crank speed `omega` (rad/s).
pub fn mean_piston_speed(stroke: f64, crank_speed: f64) -> f64 {
    stroke * crank_speed / PI
}

/// Displaced volume of the engine `pi/4 B^2 S n_c` (m3).
pub fn displacement(bore: f64, stroke: f64, cylinders: f64) -> f64 {
    PI / 4.0 * bore * bore * stroke * cylinders
}

/// Friction power (W) of a part with mean effective pressure `fmep` (Pa): `P = fmep V_d n / n_R`
/// with `n = omega / 2 pi` in rev/s and `n_R = strokes / 2` revolutions per cycle (DESIGN:
/// "FMEP of a part").
pub fn fmep_to_power(fmep: f64, displacement: f64, crank_speed: f64, strokes: u32) -> f64 {
    let revolutions_per_cycle = f64::from(strokes) / 2.0;
    fmep * displacement * (crank_speed / (2.0 * PI)) / revolutions_per_cycle
}

/// Valvetrain constants of 003 table 4.2, in the correlation's units (kPa, mm, rev/min).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ValvetrainConstants {
    /// C_ff, flat follower (mixed lubrication), kPa mm.
    pub flat_follower: f64,
    /// C_rf, roller follower (rolling contact), kPa mm min.
    pub roller_follower: f64,
    /// C_oh, oscillating hydrodynamic.
    pub oscillating_hydrodynamic: f64,
    /// C_om, oscillating mixed, kPa.
    pub oscillating_mixed: f64,
}

/// Valvetrain configurations of 003 table 4.2.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ValvetrainMechanism {
    /// Single overhead cam, finger followers.
    SohcFingerFollower,
    /// Single overhead cam, rocker arms.
    SohcRockerArm,
    /// Single overhead cam, direct-acting (bucket) followers.
    SohcDirectActing,
    /// Double overhead cam, finger followers (Sandoval's addition, fitted to his 3.0 l engine).
    DohcFingerFollower,
    /// Double overhead cam, direct-acting followers.
    DohcDirectActing,
    /// Cam in block, pushrods and rockers.
    Ohv,
}

impl ValvetrainMechanism {
    /// The constants of 003 table 4.2 for this configuration. The OHV roller-follower constant is
    /// 0.0151 where the extraction prints 0.5 (see the module documentation).
    pub fn constants(self) -> ValvetrainConstants {
        let c = |flat_follower, roller_follower, oscillating_hydrodynamic, oscillating_mixed| ValvetrainConstants {
            flat_follower,
            roller_follower,
            oscillating_hydrodynamic,
            oscillating_mixed,
        };
        match self {
            ValvetrainMechanism::SohcFingerFollower => c(600.0, 0.0227, 0.2, 42.8),
            ValvetrainMechanism::SohcRockerArm => c(400.0, 0.0151, 0.5, 21.4),
            ValvetrainMechanism::SohcDirectActing => c(200.0, 0.0076, 0.5, 10.7),
            ValvetrainMechanism::DohcFingerFollower => c(600.0, 0.0227, 0.2, 25.8),
            ValvetrainMechanism::DohcDirectActing => c(133.0, 0.0050, 0.5, 10.7),
            ValvetrainMechanism::Ohv => c(400.0, 0.0151, 0.5, 32.1),
        }
    }
}

/// Cam follower type: which follower term of 003 eq 10.b applies.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FollowerType {
    /// Sliding (flat) followers: `C_ff (1 + 500/N) n_v/(S n_c)`.
    Flat,
    /// Roller followers: `C_rf N n_v/(S n_c)`.
    Roller,
}

/// Engine geometry for the PNH model, SI (m; counts as numbers).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PnhEngine {
    /// Bore B, m.
    pub bore: f64,
    /// Stroke S, m.
    pub stroke: f64,
    /// Cylinders n_c.
    pub cylinders: f64,
    /// Main bearings n_b.
    pub main_bearings: f64,
    /// Main bearing diameter D_b, m.
    pub main_bearing_diameter: f64,
    /// Main bearing length L_b, m.
    pub main_bearing_length: f64,
    /// Con-rod (big-end) bearings.
    pub rod_bearings: f64,
    /// Con-rod bearing diameter, m.
    pub rod_bearing_diameter: f64,
    /// Con-rod bearing length, m.
    pub rod_bearing_length: f64,
    /// Camshaft bearings of the engine.
    pub camshaft_bearings: f64,
    /// Intake valves per cylinder.
    pub intake_valves_per_cylinder: f64,
    /// Exhaust valves per cylinder.
    pub exhaust_valves_per_cylinder: f64,
    /// Intake valve diameter, m.
    pub intake_valve_diameter: f64,
    /// Exhaust valve diameter, m.
    pub exhaust_valve_diameter: f64,
    /// Maximum valve lift L_v, m.
    pub max_valve_lift: f64,
    /// Compression ratio r_c.
    pub compression_ratio: f64,
    /// Valvetrain constants (003 table 4.2).
    pub valvetrain: ValvetrainConstants,
    /// Follower type.
    pub follower: FollowerType,
    /// Piston ring tension ratio F_t/F_to (1: the rings of Patton's engines).
    pub ring_tension_ratio: f64,
    /// Piston (liner) roughness constant C_r (1: the liners of Patton's engines).
    pub roughness_constant: f64,
}

/// The operating point of the PNH model, SI.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PnhOperatingPoint {
    /// Crank speed, rad/s (> 0).
    pub crank_speed: f64,
    /// Intake manifold pressure p_i, Pa (absolute).
    pub intake_pressure: f64,
    /// Atmospheric pressure p_a, Pa.
    pub ambient_pressure: f64,
    /// Viscosity scaling sqrt(mu/mu_0) ([`viscosity_scaling`]).
    pub viscosity_scaling: f64,
}

/// Every term of the modified PNH model (003 app. A-2), Pa.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct PnhTerms {
    /// Main bearing seals (boundary), eq 7.b term 1.
    pub crankshaft_seals: f64,
    /// Main bearings, hydrodynamic, eq 7.b term 2.
    pub main_bearings: f64,
    /// Turbulent dissipation in the main bearings, eq 7.b term 3.
    pub turbulent_dissipation: f64,
    /// Piston (skirt), hydrodynamic, eq 8.b term 1.
    pub piston: f64,
    /// Piston rings without gas loading, mixed, eq 8.b term 2.
    pub rings: f64,
    /// Con-rod bearings, hydrodynamic, eq 8.b term 3.
    pub rod_bearings: f64,
    /// Gas-pressure loading, viscous part, eq 9.b term 1.
    pub gas_loading_viscous: f64,
    /// Gas-pressure loading of the rings, eq 9.b term 2.
    pub gas_loading_rings: f64,
    /// Camshaft bearings, hydrodynamic, eq 10.b term 1.
    pub camshaft_bearings: f64,
    /// Camshaft bearing seals, the constant 4.12 kPa (003 ch 3.3.4).
    pub camshaft_seals: f64,
    /// Cam followers, flat (mixed) or roller (rolling), eq 10.b term 2 or 3.
    pub followers: f64,
    /// Oscillating hydrodynamic (lifters in bores, valves in guides), eq 10.b term 4.
    pub oscillating_hydrodynamic: f64,
    /// Oscillating mixed, eq 10.b term 5.
    pub oscillating_mixed: f64,
    /// Auxiliaries (oil pump, water pump, non-charging alternator), eq 11.
    pub auxiliaries: f64,
    /// Intake manifold vacuum p_a - p_i, eq 12 term 1.
    pub intake_manifold: f64,
    /// Intake valve pressure drop, eq 12 term 2.
    pub intake_valves: f64,
    /// Exhaust system pressure drop, eq 13 term 1.
    pub exhaust_system: f64,
    /// Exhaust valve pressure drop, eq 13 term 2.
    pub exhaust_valves: f64,
}

impl PnhTerms {
    /// Crankshaft friction cfmep (eq 7.b).
    pub fn crankshaft(&self) -> f64 {
        self.crankshaft_seals + self.main_bearings + self.turbulent_dissipation
    }
    /// Reciprocating friction without gas loading rfmep (eq 8.b).
    pub fn reciprocating_without_gas(&self) -> f64 {
        self.piston + self.rings + self.rod_bearings
    }
    /// Added ring friction from gas-pressure loading (eq 9.b).
    pub fn gas_loading(&self) -> f64 {
        self.gas_loading_viscous + self.gas_loading_rings
    }
    /// All reciprocating friction, with gas loading (eqs 8.b + 9.b): the power-cylinder group.
    pub fn reciprocating(&self) -> f64 {
        self.reciprocating_without_gas() + self.gas_loading()
    }
    /// Valvetrain friction vfmep (eq 10.b, with the 4.12 kPa seal constant).
    pub fn valvetrain(&self) -> f64 {
        self.camshaft_bearings
            + self.camshaft_seals
            + self.followers
            + self.oscillating_hydrodynamic
            + self.oscillating_mixed
    }
    /// Pumping mean effective pressure pmep (eqs 12 + 13).
    pub fn pumping(&self) -> f64 {
        self.intake_manifold + self.intake_valves + self.exhaust_system + self.exhaust_valves
    }
    /// Total friction (rubbing and auxiliaries; no pumping).
    pub fn friction(&self) -> f64 {
        self.crankshaft() + self.reciprocating() + self.valvetrain() + self.auxiliaries
    }
}

/// kPa to Pa.
const KPA: f64 = 1e3;
/// m to mm.
const MM: f64 = 1e3;

/// Every term of the modified Patton-Nitschke-Heywood model (003 app. A-2; see the module
/// documentation for the form and the extraction fixes), Pa. `op.crank_speed` must be positive
/// (the boundary terms go with `1 + 500/N`).
pub fn pnh_fmep(engine: &PnhEngine, op: &PnhOperatingPoint) -> PnhTerms {
    let b = engine.bore * MM;
    let s = engine.stroke * MM;
    let nc = engine.cylinders;
    let n = op.crank_speed * 60.0 / (2.0 * PI);
    let sp = mean_piston_speed(engine.stroke, op.crank_speed);
    let mu = op.viscosity_scaling;
    // B^2 S n_c, mm3: the denominator of the bearing terms.
    let bore_squared_stroke_cylinders = b * b * s * nc;
    let boundary = 1.0 + 500.0 / n;

    let db = engine.main_bearing_diameter * MM;
    let lb = engine.main_bearing_length * MM;
    let nb = engine.main_bearings;
    let dr = engine.rod_bearing_diameter * MM;
    let lr = engine.rod_bearing_length * MM;

    let pressure_ratio = op.intake_pressure / op.ambient_pressure;
    let rc = engine.compression_ratio;
    let tension = engine.ring_tension_ratio;

    let vt = engine.valvetrain;
    let valves = (engine.intake_valves_per_cylinder + engine.exhaust_valves_per_cylinder) * nc;
    let lift = engine.max_valve_lift * MM;
    let followers = match engine.follower {
        FollowerType::Flat => vt.flat_follower * boundary * valves / (s * nc),
        FollowerType::Roller => vt.roller_follower * n * valves / (s * nc),
    };

    let ri = engine.intake_valve_diameter / engine.bore;
    let re = engine.exhaust_valve_diameter / engine.bore;
    let niv = engine.intake_valves_per_cylinder;
    let nev = engine.exhaust_valves_per_cylinder;
    let valve_drop = |per_cylinder_valves: f64, diameter_ratio: f64| {
        3.0e-3 * pressure_ratio * pressure_ratio * sp * sp
            / (per_cylinder_valves * per_cylinder_valves * diameter_ratio.powi(4))
    };

    PnhTerms {
        crankshaft_seals: 1.22e5 * db / bore_squared_stroke_cylinders * KPA,
        main_bearings: 3.03e-4 * mu * n * db.powi(3) * lb * nb / bore_squared_stroke_cylinders * KPA,
        turbulent_dissipation: 1.35e-10 * db * db * n * n * nb / nc * KPA,
        piston: 2.94e2 * mu * sp / b * KPA,
        rings: 4.06e4 * tension * engine.roughness_constant * boundary / (b * b) * KPA,
        rod_bearings: 3.03e-4 * mu * n * dr.powi(3) * lr * engine.rod_bearings / bore_squared_stroke_cylinders * KPA,
        gas_loading_viscous: 6.89 * pressure_ratio * 0.088 * mu * rc * KPA,
        gas_loading_rings: 6.89 * pressure_ratio * 0.182 * tension * rc.powf(1.33 - 2.0 * PNH_GAS_LOADING_K * sp) * KPA,
        camshaft_bearings: 244.0 * mu * n * engine.camshaft_bearings / bore_squared_stroke_cylinders * KPA,
        camshaft_seals: 4.12 * KPA,
        followers: followers * KPA,
        oscillating_hydrodynamic: vt.oscillating_hydrodynamic * mu * lift.powf(1.5) * n.sqrt() * valves / (b * s * nc)
            * KPA,
        oscillating_mixed: vt.oscillating_mixed * boundary * lift * valves / (s * nc) * KPA,
        auxiliaries: (6.23 + 5.22e-3 * n - 1.79e-7 * n * n) * KPA,
        intake_manifold: op.ambient_pressure - op.intake_pressure,
        intake_valves: valve_drop(niv, ri) * KPA,
        exhaust_system: 0.178 * (pressure_ratio * sp).powi(2) * KPA,
        exhaust_valves: valve_drop(nev, re) * KPA,
    }
}

/// The Chen-Flynn correlation (001 ch 4.1.1), SI coefficients.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChenFlynn {
    /// FMEP_const, Pa.
    pub constant: f64,
    /// C_1, on the peak cylinder pressure (dimensionless).
    pub peak_pressure_factor: f64,
    /// C_2, on the mean piston speed, Pa s/m.
    pub piston_speed_factor: f64,
    /// C_3, on the mean piston speed squared, Pa s2/m2.
    pub piston_speed_squared_factor: f64,
}

impl ChenFlynn {
    /// `FMEP = FMEP_const + C_1 PCP + C_2 c_p + C_3 c_p^2` (Pa) for peak cylinder pressure `PCP`
    /// (Pa) and mean piston speed `c_p` (m/s).
    pub fn fmep(&self, peak_pressure: f64, mean_piston_speed: f64) -> f64 {
        self.constant
            + self.peak_pressure_factor * peak_pressure
            + self.piston_speed_factor * mean_piston_speed
            + self.piston_speed_squared_factor * mean_piston_speed * mean_piston_speed
    }
}

/// The state the Schwarzmeier-Reulein model reads, at the operating point or the reference point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SchwarzmeierReuleinState {
    /// Engine speed n, rev/s.
    pub speed: f64,
    /// Mean piston speed c_m, m/s.
    pub mean_piston_speed: f64,
    /// Mean effective pressure (load), Pa.
    pub mean_effective_pressure: f64,
    /// Oil temperature T_oil, K.
    pub oil_temperature: f64,
    /// Cylinder liner (piston-liner oil) temperature T_cyl, K.
    pub liner_temperature: f64,
}

/// The Schwarzmeier-Reulein model (001 ch 4.1.2), SI.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SchwarzmeierReulein {
    /// fmep_x measured at the reference point, Pa.
    pub reference_fmep: f64,
    /// The reference point x.
    pub reference: SchwarzmeierReuleinState,
    /// Bearing diameter d, m.
    pub bearing_diameter: f64,
    /// C1..C6 (SI: each term in Pa).
    pub coefficients: [f64; 6],
    /// k of the injection-pump term (1 + k c_m), s/m.
    pub injection_speed_coefficient: f64,
}

impl SchwarzmeierReulein {
    /// The six difference terms `C_i (f_i(state) - f_i(reference))` of 001 ch 4.1.2, Pa, in the
    /// order C1 (piston speed), C2 (load, liner), C3 (bearings), C4 (injection pump), C5
    /// (ancillaries), C6 (load, oil).
    pub fn terms(&self, state: &SchwarzmeierReuleinState) -> [f64; 6] {
        let d = self.bearing_diameter;
        let k = self.injection_speed_coefficient;
        let f = |x: &SchwarzmeierReuleinState| {
            let liner = x.liner_temperature.powf(1.68);
            let oil = x.oil_temperature.powf(1.49);
            let mep = x.mean_effective_pressure;
            [
                x.mean_piston_speed / liner,
                mep / liner,
                (d * x.speed).powi(2) / oil,
                (1.0 + k * x.mean_piston_speed) * mep.powf(1.35),
                x.speed * x.speed,
                mep / oil,
            ]
        };
        let now = f(state);
        let reference = f(&self.reference);
        std::array::from_fn(|i| self.coefficients[i] * (now[i] - reference[i]))
    }

    /// `fmep = fmep_x + sum of the terms`, Pa.
    pub fn fmep(&self, state: &SchwarzmeierReuleinState) -> f64 {
        self.reference_fmep + self.terms(state).iter().sum::<f64>()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    fn close(name: &str, got: f64, expected: f64) {
        assert!(rel(got, expected) < 1e-9, "{name}: {got} vs {expected}");
    }

    /// The 5.4 l V8 SOHC two-valve engine of 003 (table 4.1: V8, two valves per cylinder, SOHC
    /// direct acting, bore/stroke 0.85, compression ratio 9.0). 003 gives no other dimensions;
    /// the rest are those of the Ford 5.4 l 2V (bore 90.2 mm, stroke 105.8 mm: B/S = 0.853; main
    /// journals 67.5 mm, crankpins 53.0 mm) with assumed bearing lengths (main 20 mm, rod 17 mm),
    /// 10 camshaft bearings (two cams of five), 44.5 / 34.0 mm valves, 10 mm lift, flat (bucket)
    /// followers, F_t/F_to = C_r = 1.
    fn engine_54() -> PnhEngine {
        PnhEngine {
            bore: 0.0902,
            stroke: 0.1058,
            cylinders: 8.0,
            main_bearings: 5.0,
            main_bearing_diameter: 0.0675,
            main_bearing_length: 0.020,
            rod_bearings: 8.0,
            rod_bearing_diameter: 0.053,
            rod_bearing_length: 0.017,
            camshaft_bearings: 10.0,
            intake_valves_per_cylinder: 1.0,
            exhaust_valves_per_cylinder: 1.0,
            intake_valve_diameter: 0.0445,
            exhaust_valve_diameter: 0.034,
            max_valve_lift: 0.010,
            compression_ratio: 9.0,
            valvetrain: ValvetrainMechanism::SohcDirectActing.constants(),
            follower: FollowerType::Flat,
            ring_tension_ratio: 1.0,
            roughness_constant: 1.0,
        }
    }

    /// High-shear kinematic viscosity of the SAE 10W-30 of 003 app. A.2 (k 0.1403 cSt, theta1
    /// 869.72 degC, theta2 104.4 degC, mu_inf/mu_0 0.76) at `t_c` degC, m2/s (003 eqs 5-6).
    fn sae_10w30(t_c: f64) -> f64 {
        0.1403e-6 * (869.72 / (104.4 + t_c)).exp() * 0.76
    }

    fn rpm(n: f64) -> f64 {
        n * 2.0 * PI / 60.0
    }

    #[test]
    fn viscosity_scaling_is_one_at_the_reference_oil_and_follows_003_eq_4() {
        assert_eq!(viscosity_scaling(PNH_REFERENCE_VISCOSITY, PNH_REFERENCE_VISCOSITY), 1.0);
        assert_eq!(viscosity_scaling(4.0 * 10.6e-6, 10.6e-6), 2.0);
        // 10W-30 at 90 degC: 0.1403 exp(869.72/194.4) 0.76 = 0.1403 * 87.69530 * 0.76
        // = 9.35077 cSt; sqrt(9.35077/10.6) = 0.939228.
        close("nu", sae_10w30(90.0), 9.350774510165135e-6);
        close("scaling", viscosity_scaling(sae_10w30(90.0), PNH_REFERENCE_VISCOSITY), 0.9392276287965682);
    }

    #[test]
    fn every_pnh_term_of_the_54_l_v8_against_hand_values() {
        // 2500 rpm (003 fig 3-3), p_i = 90 kPa, p_a = 100 kPa, 10W-30 at 90 degC: s_mu = 0.939228.
        // N = 2500, S_p = 2 * 0.1058 * 2500/60 = 8.816667 m/s, B^2 S n_c = 90.2^2 * 105.8 * 8
        // = 6886344.256 mm3, 1 + 500/N = 1.2, n_v = 16, S n_c = 846.4 mm.
        let s_mu = viscosity_scaling(sae_10w30(90.0), PNH_REFERENCE_VISCOSITY);
        let op = PnhOperatingPoint {
            crank_speed: rpm(2500.0),
            intake_pressure: 90e3,
            ambient_pressure: 100e3,
            viscosity_scaling: s_mu,
        };
        let t = pnh_fmep(&engine_54(), &op);
        close("S_p", mean_piston_speed(0.1058, rpm(2500.0)), 8.816666666666666);
        // Crankshaft (7.b):
        // seals 1.22e5 * 67.5 / 6886344.256 = 1.195845 kPa
        close("seals", t.crankshaft_seals, 1195.8449496370922);
        // main 3.03e-4 * 0.939228 * 2500 * 67.5^3 * 20 * 5 / 6886344.256 = 3.177431 kPa
        close("main", t.main_bearings, 3177.4306859261774);
        // turbulent 1.35e-10 * 67.5^2 * 2500^2 * 5 / 8 = 2.402710 kPa
        close("turbulent", t.turbulent_dissipation, 2402.7099609375);
        // Reciprocating (8.b):
        // piston 294 * 0.939228 * 8.816667 / 90.2 = 26.990820 kPa
        close("piston", t.piston, 26990.819696270332);
        // rings 4.06e4 * 1 * 1 * 1.2 / 90.2^2 = 5.988171 kPa
        close("rings", t.rings, 5988.171149601034);
        // rod 3.03e-4 * 0.939228 * 2500 * 53^3 * 17 * 8 / 6886344.256 = 2.091854 kPa
        close("rod", t.rod_bearings, 2091.8535868424573);
        // Gas loading (9.b), p_i/p_a = 0.9:
        // 6.89 * 0.9 * 0.088 * 0.939228 * 9 = 4.612727 kPa
        close("gas viscous", t.gas_loading_viscous, 4612.727216724676);
        // 6.89 * 0.9 * 0.182 * 1 * 9^(1.33 - 2 * 0.0238 * 8.816667) = 6.89 * 0.9 * 0.182 * 9^0.910327
        // = 6.89 * 0.9 * 0.182 * 7.390476 = 8.340758 kPa
        close("gas rings", t.gas_loading_rings, 8340.758027825867);
        // Valvetrain (10.b), SOHC direct acting: C_ff 200, C_oh 0.5, C_om 10.7:
        // camshaft bearings 244 * 0.939228 * 2500 * 10 / 6886344.256 = 0.831978 kPa; seals 4.12 kPa
        close("cam bearings", t.camshaft_bearings, 831.9782344118501);
        close("cam seals", t.camshaft_seals, 4120.0);
        // flat followers 200 * 1.2 * 16 / 846.4 = 4.536862 kPa
        close("followers", t.followers, 4536.862003780718);
        // oscillating hydrodynamic 0.5 * 0.939228 * 10^1.5 * 2500^0.5 * 16 / (90.2 * 105.8 * 8)
        // = 0.5 * 0.939228 * 31.622777 * 50 * 16 / 76345.28 = 0.155614 kPa
        close("osc hydro", t.oscillating_hydrodynamic, 155.61399726905484);
        // oscillating mixed 10.7 * 1.2 * 10 * 16 / 846.4 = 2.427221 kPa
        close("osc mixed", t.oscillating_mixed, 2427.221172022684);
        // Auxiliaries (11): 6.23 + 5.22e-3 * 2500 - 1.79e-7 * 2500^2 = 6.23 + 13.05 - 1.11875
        // = 18.16125 kPa
        close("auxiliaries", t.auxiliaries, 18161.25);
        // Pumping (12, 13), r_i = 44.5/90.2 = 0.493348, r_e = 34/90.2 = 0.376940:
        // manifold 100 - 90 = 10 kPa
        close("manifold", t.intake_manifold, 10000.0);
        // intake valves 3.0e-3 * 0.81 * 8.816667^2 / (1 * 0.493348^4) = 3.188609 kPa
        close("intake valves", t.intake_valves, 3188.608673759889);
        // exhaust system 0.178 * (0.9 * 8.816667)^2 = 11.207632 kPa
        close("exhaust system", t.exhaust_system, 11207.632049999997);
        // exhaust valves 3.0e-3 * 0.81 * 8.816667^2 / (1 * 0.376940^4) = 9.356762 kPa
        close("exhaust valves", t.exhaust_valves, 9356.762346059174);
        // Groups: crankshaft 6.775986, reciprocating 35.070844 + gas 12.953485, valvetrain
        // 12.071675, auxiliaries 18.16125, friction 85.033241, pumping 33.753003 kPa.
        close("crankshaft", t.crankshaft(), 6775.985596500769);
        close("reciprocating without gas", t.reciprocating_without_gas(), 35070.84443271382);
        close("gas loading", t.gas_loading(), 12953.485244550542);
        close("valvetrain", t.valvetrain(), 12071.675407484308);
        close("friction", t.friction(), 85033.24068124945);
        close("pumping", t.pumping(), 33753.00306981906);
    }

    #[test]
    fn roller_followers_and_the_table_constants() {
        // Roller followers of a SOHC direct-acting train: 0.0076 * 2500 * 16 / 846.4 = 0.359168 kPa.
        let mut e = engine_54();
        e.follower = FollowerType::Roller;
        let op = PnhOperatingPoint {
            crank_speed: rpm(2500.0),
            intake_pressure: 1e5,
            ambient_pressure: 1e5,
            viscosity_scaling: 1.0,
        };
        close("roller", pnh_fmep(&e, &op).followers, 0.0076 * 2500.0 * 16.0 / 846.4 * 1e3);
        close("roller", pnh_fmep(&e, &op).followers, 359.16824196597354);
        // Table 4.2 rows; the roller/flat ratio is the same in every row (the OHV fix).
        let table = [
            (ValvetrainMechanism::SohcFingerFollower, [600.0, 0.0227, 0.2, 42.8]),
            (ValvetrainMechanism::SohcRockerArm, [400.0, 0.0151, 0.5, 21.4]),
            (ValvetrainMechanism::SohcDirectActing, [200.0, 0.0076, 0.5, 10.7]),
            (ValvetrainMechanism::DohcFingerFollower, [600.0, 0.0227, 0.2, 25.8]),
            (ValvetrainMechanism::DohcDirectActing, [133.0, 0.0050, 0.5, 10.7]),
            (ValvetrainMechanism::Ohv, [400.0, 0.0151, 0.5, 32.1]),
        ];
        for (m, [ff, rf, oh, om]) in table {
            let c = m.constants();
            assert_eq!(
                [c.flat_follower, c.roller_follower, c.oscillating_hydrodynamic, c.oscillating_mixed],
                [ff, rf, oh, om]
            );
            assert!(rel(c.roller_follower / c.flat_follower, 3.78e-5) < 0.01, "{m:?}");
        }
        // Sandoval's DOHC finger follower: C_om about 0.6 of the SOHC finger follower's (003 ch 4.4).
        assert!(rel(25.8, 0.6 * 42.8) < 0.01);
    }

    #[test]
    fn cold_engine_friction_is_about_twice_the_hot_at_2000_rpm() {
        // 003 ch 4.8 and summary: the total mechanical friction of the model at 20 degC is about
        // 2.1 times that at 90 degC, 2000 rpm (fig 4-16, 5.4 l engine). Total mechanical as in 003
        // ch 4.6: crankshaft, reciprocating without gas loading, valvetrain, auxiliaries. With the
        // 10W-30 of app. A.2: nu(20) = 115.92 cSt, nu(90) = 9.351 cSt, s_mu 3.307 and 0.939.
        let mechanical = |t_c: f64| {
            let op = PnhOperatingPoint {
                crank_speed: rpm(2000.0),
                intake_pressure: 1e5,
                ambient_pressure: 1e5,
                viscosity_scaling: viscosity_scaling(sae_10w30(t_c), PNH_REFERENCE_VISCOSITY),
            };
            let t = pnh_fmep(&engine_54(), &op);
            t.crankshaft() + t.reciprocating_without_gas() + t.valvetrain() + t.auxiliaries
        };
        let ratio = mechanical(20.0) / mechanical(90.0);
        assert!((ratio - 2.1).abs() < 0.1, "cold/hot ratio {ratio}");
    }

    #[test]
    fn boundary_terms_follow_1_plus_500_over_n_and_hydrodynamic_terms_scale() {
        let e = engine_54();
        let at = |n: f64, s_mu: f64| {
            pnh_fmep(
                &e,
                &PnhOperatingPoint {
                    crank_speed: rpm(n),
                    intake_pressure: 1e5,
                    ambient_pressure: 1e5,
                    viscosity_scaling: s_mu,
                },
            )
        };
        // Seals and the camshaft seal constant do not depend on speed or viscosity.
        assert_eq!(at(1000.0, 1.0).crankshaft_seals, at(5000.0, 2.0).crankshaft_seals);
        // 1 + 500/N: 1.5 at 1000 rpm, 1.1 at 5000 rpm.
        close("rings", at(1000.0, 1.0).rings / at(5000.0, 1.0).rings, 1.5 / 1.1);
        // Hydrodynamic terms scale with s_mu, the others not.
        let (a, b) = (at(3000.0, 1.0), at(3000.0, 2.0));
        for (name, x, y) in [
            ("main", a.main_bearings, b.main_bearings),
            ("piston", a.piston, b.piston),
            ("rod", a.rod_bearings, b.rod_bearings),
            ("gas viscous", a.gas_loading_viscous, b.gas_loading_viscous),
            ("cam", a.camshaft_bearings, b.camshaft_bearings),
            ("osc hydro", a.oscillating_hydrodynamic, b.oscillating_hydrodynamic),
        ] {
            close(name, y / x, 2.0);
        }
        assert_eq!(a.rings, b.rings);
        assert_eq!(a.turbulent_dissipation, b.turbulent_dissipation);
        assert_eq!(a.pumping(), b.pumping());
        // Wide open throttle: no manifold vacuum.
        assert_eq!(a.intake_manifold, 0.0);
    }

    #[test]
    fn fmep_to_power_and_displacement() {
        // 5.4 l: pi/4 * 0.0902^2 * 0.1058 * 8 = 5.40840e-3 m3.
        let vd = displacement(0.0902, 0.1058, 8.0);
        close("V_d", vd, PI / 4.0 * 0.0902 * 0.0902 * 0.1058 * 8.0);
        assert!((vd - 5.4084e-3).abs() < 1e-6);
        // 100 kPa at 3000 rpm, four strokes: 1e5 * V_d * 50 / 2.
        close("P", fmep_to_power(1e5, vd, rpm(3000.0), 4), 1e5 * vd * 50.0 / 2.0);
        // Two strokes: one revolution per cycle, twice the power.
        close("P2", fmep_to_power(1e5, vd, rpm(3000.0), 2), 1e5 * vd * 50.0);
    }

    #[test]
    fn chen_flynn_against_hand_values() {
        // Volvo MD13 of 001 table 3 (stroke 158 mm) at 1300 rpm: c_p = 2 * 0.158 * 1300/60
        // = 6.846667 m/s; peak pressure 180 bar (assumed). Coefficients (illustrative; 001 gives
        // none): 0.4 bar, 0.005, 100 Pa s/m, 20 Pa s2/m2.
        // FMEP = 40000 + 0.005 * 1.8e7 + 100 * 6.846667 + 20 * 6.846667^2
        //      = 40000 + 90000 + 684.6667 + 937.5369 = 131622.2036 Pa.
        let cf = ChenFlynn {
            constant: 40e3,
            peak_pressure_factor: 0.005,
            piston_speed_factor: 100.0,
            piston_speed_squared_factor: 20.0,
        };
        let cp = mean_piston_speed(0.158, rpm(1300.0));
        close("c_p", cp, 6.846666666666667);
        close("fmep", cf.fmep(180e5, cp), 131622.20355555555);
    }

    /// Reference point and constants of the Schwarzmeier-Reulein test (illustrative: 001 gives no
    /// constants): MD13 (001: stroke 158 mm, main bearings 108 mm), reference 1200 rpm, 10 bar,
    /// oil 363.15 K, liner 393.15 K, fmep_x 1.5 bar.
    fn sr() -> SchwarzmeierReulein {
        SchwarzmeierReulein {
            reference_fmep: 1.5e5,
            reference: SchwarzmeierReuleinState {
                speed: 20.0,
                mean_piston_speed: 2.0 * 0.158 * 20.0,
                mean_effective_pressure: 10e5,
                oil_temperature: 363.15,
                liner_temperature: 393.15,
            },
            bearing_diameter: 0.108,
            coefficients: [2.0e8, 3.0e2, 4.0e7, 1.0e-4, 5.0, 1.5e2],
            injection_speed_coefficient: 0.012,
        }
    }

    #[test]
    fn schwarzmeier_reulein_against_hand_values() {
        // Operating point 1800 rpm (n = 30 rev/s, c_m = 9.48 m/s), 15 bar, oil 373.15 K, liner
        // 403.15 K; reference c_mx = 6.32 m/s.
        let m = sr();
        let state = SchwarzmeierReuleinState {
            speed: 30.0,
            mean_piston_speed: 2.0 * 0.158 * 30.0,
            mean_effective_pressure: 15e5,
            oil_temperature: 373.15,
            liner_temperature: 403.15,
        };
        let t = m.terms(&state);
        // 403.15^1.68 = 23833.290, 393.15^1.68 = 22848.511; 373.15^1.49 = 6793.6995,
        // 363.15^1.49 = 6524.2142.
        // C1: 2e8 (9.48/23833.290 - 6.32/22848.511) = 2e8 (3.977630e-4 - 2.766045e-4) = 24231.70
        close("C1", t[0], 24231.701851599704);
        // C2: 300 (1.5e6/23833.290 - 1e6/22848.511) = 300 (62.93718 - 43.76653) = 5751.20
        close("C2", t[1], 5751.19505971512);
        // C3: 4e7 ((0.108 * 30)^2/6793.6995 - (0.108 * 20)^2/6524.2142)
        //   = 4e7 (10.4976/6793.6995 - 4.6656/6524.2142) = 4e7 (1.545196e-3 - 7.151206e-4) = 33203.03
        close("C3", t[2], 33203.03166424856);
        // C4: 1e-4 ((1 + 0.012 * 9.48) 1.5e6^1.35 - (1 + 0.012 * 6.32) 1e6^1.35)
        //   = 1e-4 (1.11376 * 2.1763222e8 - 1.07584 * 1.2589254e8) = 1e-4 (2.4239007e8 - 1.3544023e8)
        //   = 10694.98
        close("C4", t[3], 10694.983405263954);
        // C5: 5 (30^2 - 20^2) = 2500
        close("C5", t[4], 2500.0);
        // C6: 150 (1.5e6/6793.6995 - 1e6/6524.2142) = 150 (220.79281 - 153.27516) = 10127.65
        close("C6", t[5], 10127.64682918024);
        // fmep = 150000 + 24231.70 + 5751.20 + 33203.03 + 10694.98 + 2500 + 10127.65 = 236508.56 Pa
        close("fmep", m.fmep(&state), 1.5e5 + t.iter().sum::<f64>());
        close("fmep", m.fmep(&state), 236508.55881000758);
        // At its reference point the model returns the reference fmep.
        assert_eq!(m.fmep(&m.reference), 1.5e5);
    }
}
