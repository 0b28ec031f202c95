//! Drive power of engine pumps and accessories: the oil, coolant and fuel pump correlations of
//! 002 (eqs 24-27, table 5 for the 1.6 l diesel), the common-rail pump of 004 (eq 19), a speed
//! polynomial for accessories, and the step from shaft power to the power taken from the
//! crankshaft through a drive. Every function takes and returns SI; the conversions into the
//! units the correlations were fitted in happen inside and are stated on each function.
//!
//! # The units of 002 table 5 (ASSUMED)
//!
//! 002 does not give the units of its fitted constants k. Its nomenclature (n in 1/s, P in Pa,
//! mu in Pa.s, N in W) cannot be what table 5 was fitted in: read that way, the 1.6 l oil pump
//! makes 5.5 Pa below its relief valve at 2000 rpm in hot oil and takes 31 kW, and its coolant
//! pump takes 0.27 W. Each equation is therefore evaluated in the set of common units (speed
//! in rpm, rev/s or rad/s; viscosity in Pa.s or mPa.s; pressure in Pa, kPa, bar or MPa) in
//! which table 5 gives the most engine-like numbers:
//!
//! - oil pump, eqs 24-25: `n` in rev/s, `mu` in mPa.s, pressure in kPa, power in W. The
//!   pressure the pump builds below its relief setting (see [`oil_pump_unregulated_pressure`])
//!   is then 1.14 bar at 1000 rpm and 4.57 bar at 2000 rpm in 10 mPa.s oil: the hot idle to
//!   relief curve of a car engine's oil circuit (mu in Pa.s with pressure in bar gives a
//!   similar curve, 5.5 bar at 2000 rpm, but 31 kW). The power at 2000 rpm is 2.59 kW, high for
//!   the oil pump of a 1.6 l engine: about six times the 425 W that 003 eq 11 allows a 1.6 l
//!   engine at 2000 rpm for oil pump, water pump and alternator together (15.95 kPa), so table
//!   5's oil-pump power is uncertain.
//! - coolant pump, eq 27: `n` in rpm, `mu` in mPa.s, power in W: 57.5 W at 2000 rpm and
//!   460 W at 4000 rpm in 1 mPa.s coolant.
//! - fuel pump, eq 26: rail pressure in Pa, fuel mass flow in kg/s, `mu` in mPa.s, power in W:
//!   251 W at 1600 bar, 10 kg/h and 2.5 mPa.s with `k2 = 1`. Table 5 has no `k2` for the fuel
//!   pump (docs/engine-data.md section 2.8); the cited source of 002 (its reference 50, Tormos et al. 2018)
//!   was not available, so `k2` is an input without a default. With `k2 = 1`, `k1` is a
//!   specific volume (`N = (k1 m_f) P / mu`, `k1 m_f` a volume flow) and table 5's
//!   1.41e-3 m3/kg is 1.17 times that of an 830 kg/m3 diesel fuel: the pump delivering a
//!   little more than is injected. That consistency supports `k2 = 1` but does not prove it.
//!
//! As printed, eqs 24-27 divide by the viscosity, so the oil pump correlation takes less power
//! in cold, thick oil (at the relief valve `N ~ 1/mu`; below it `N ~ mu^(k3 - 1)`). That is the
//! correlation 002 fitted, coded as printed.
//!
//! # The relief valve (eqs 24-25)
//!
//! Eq 25, `N = (k1 n)^3 / mu (k2 mu / k1)^k3`, is eq 24, `N = k1 n dP / mu`, with the maximum
//! pressure replaced by `p(n) = (k1 n)^2 (k2 mu / k1)^k3`: multiply out `k1 n p(n) / mu`. So the
//! pump pressure rises as `n^2 mu^k3` until it reaches the relief setting, where the valve opens
//! and caps it, and the power follows continuously from eq 25 to eq 24. 002 gives eq 25 "if the
//! pressure provided by the pump is not the maximum pressure" without writing the pressure;
//! reading `p(n)` out of it is ours.
//!
//! # The displacement oil pump
//!
//! [`displacement_pump`] is the physical alternative to eqs 24-25: Wilson's slip model of a
//! positive-displacement pump (W. E. Wilson 1950, in the form and with the coefficient names of
//! Merritt, *Hydraulic Control Systems*, ch. 4: `C_s` laminar slip, `C_d` viscous drag, `C_f`
//! Coulomb friction) delivering into one laminar circuit conductance with a linear relief
//! valve, solved in closed form. Its gallery pressure and power rise with viscosity, as a real
//! gear, gerotor or vane pump's do in cold oil.
//!
//! # The common-rail pump (004 eq 19)
//!
//! `P_inj = 85.76e-3 omega p_rail` with `omega` the crankshaft speed in rad/s, `p_rail` in MPa
//! and `P_inj` in W. The constant is the mean of the seven values of `Q / (eta_P omega)` in 004
//! table 1 (83.2e-3 to 89.9e-3 between 1000 and 2500 rpm; their mean is 85.757e-3) with the
//! flow `Q` in cm3/s, and cm3/s times MPa is W.
//! In SI it is 8.576e-8 m3/rad: 0.5388 cm3 per crankshaft revolution divided by the pump
//! efficiency, a displacement of the size of a passenger-car high-pressure pump. (Read with
//! `p_rail` in bar the pump would displace 5.4 cm3 per revolution, in Pa over half a cubic
//! metre.)

use std::f64::consts::PI;

/// Coefficients of the oil pump correlation, 002 eqs 24-25, in the units of the module
/// documentation (n in rev/s, mu in mPa.s, pressure in kPa, power in W).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OilPumpCoefficients {
    /// k1,oil.
    pub k1: f64,
    /// k2,oil.
    pub k2: f64,
    /// k3,oil (exponent).
    pub k3: f64,
}

/// 002 table 5, oil pump of the 1.6 l diesel.
pub const OIL_PUMP_1600: OilPumpCoefficients = OilPumpCoefficients { k1: 1.700583, k2: 8.07e-3, k3: 0.64 };

/// Coefficients of the coolant pump correlation, 002 eq 27 (n in rpm, mu in mPa.s, power in
/// W).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CoolantPumpCoefficients {
    /// k1,cool.
    pub k1: f64,
    /// k2,cool.
    pub k2: f64,
}

/// 002 table 5, coolant pump of the 1.6 l diesel.
pub const COOLANT_PUMP_1600: CoolantPumpCoefficients = CoolantPumpCoefficients { k1: 3.97e-5, k2: 0.05657 };

/// 002 table 5, k1 of the fuel pump of the 1.6 l diesel (eq 26: rail pressure in Pa, fuel mass
/// flow in kg/s, viscosity in mPa.s, power in W). Table 5 gives no k2.
pub const FUEL_PUMP_1600_K1: f64 = 1.41e-3;

/// 004 eq 19's constant in SI: pump delivery per crankshaft radian divided by the pump
/// efficiency, `85.76e-3 cm3/s per rad/s = 8.576e-8 m3/rad`.
pub const COMMON_RAIL_DELIVERY_PER_RADIAN_004: f64 = 85.76e-3 * 1e-6;

/// 004 eq 19's constant per crankshaft revolution: `2 pi 8.576e-8 m3 = 0.5388 cm3`.
pub const COMMON_RAIL_DELIVERY_PER_REVOLUTION_004: f64 = 2.0 * PI * COMMON_RAIL_DELIVERY_PER_RADIAN_004;

/// Revolutions per second of a shaft turning at `speed` rad/s (magnitude).
fn rev_per_s(speed: f64) -> f64 {
    speed.abs() / (2.0 * PI)
}

/// Pa.s to mPa.s.
const MPAS_PER_PAS: f64 = 1e3;
/// Pa per kPa.
const PA_PER_KPA: f64 = 1e3;

/// The pressure an oil pump builds while its relief valve is closed, Pa:
/// `p = (k1 n)^2 (k2 mu / k1)^k3` with `n` in rev/s, `mu` in mPa.s and `p` in kPa (the
/// pressure implied by 002 eq 25, see the module documentation). `pump_speed` in rad/s (its
/// magnitude is used), `viscosity` the oil's dynamic viscosity in Pa.s (> 0).
pub fn oil_pump_unregulated_pressure(k: &OilPumpCoefficients, pump_speed: f64, viscosity: f64) -> f64 {
    let n = rev_per_s(pump_speed);
    let mu = viscosity * MPAS_PER_PAS;
    (k.k1 * n).powi(2) * (k.k2 * mu / k.k1).powf(k.k3) * PA_PER_KPA
}

/// Oil pump drive power at pump pressure `pressure` (Pa), 002 eq 24: `N = k1 n dP / mu` with
/// `n` in rev/s, `mu` in mPa.s, `dP` in kPa, `N` in W. `pump_speed` in rad/s (magnitude used),
/// `viscosity` in Pa.s (> 0).
pub fn oil_pump_power_at_pressure(k: &OilPumpCoefficients, pump_speed: f64, viscosity: f64, pressure: f64) -> f64 {
    let n = rev_per_s(pump_speed);
    let mu = viscosity * MPAS_PER_PAS;
    k.k1 * n * (pressure / PA_PER_KPA) / mu
}

/// The operating point of an oil pump with a relief valve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OilPumpPoint {
    /// Pump delivery pressure, Pa: the unregulated pressure, capped at the relief setting.
    pub pressure: f64,
    /// Drive power at the pump shaft, W.
    pub power: f64,
    /// Whether the relief valve is open (the unregulated pressure exceeds the setting).
    pub relief_open: bool,
}

/// Oil pump with a relief valve, 002 eqs 24-25: the pressure rises as
/// [`oil_pump_unregulated_pressure`] until it reaches `relief_pressure` (Pa), where the valve
/// opens and holds it; the power is eq 24 at that pressure, which is eq 25 below the relief
/// setting and eq 24 with `dP_max` above it.
pub fn oil_pump(k: &OilPumpCoefficients, pump_speed: f64, viscosity: f64, relief_pressure: f64) -> OilPumpPoint {
    let unregulated = oil_pump_unregulated_pressure(k, pump_speed, viscosity);
    let relief_open = unregulated > relief_pressure;
    let pressure = if relief_open { relief_pressure } else { unregulated };
    OilPumpPoint { pressure, power: oil_pump_power_at_pressure(k, pump_speed, viscosity, pressure), relief_open }
}

/// A positive-displacement pump (gear, gerotor, vane) in Wilson's slip model (W. E. Wilson,
/// "Performance criteria for positive displacement pumps and fluid motors", ASME paper
/// 48-SA-14, 1948, and "Positive-displacement pumps and fluid motors", 1950; in the form of
/// H. E. Merritt, *Hydraulic Control Systems*, 1967, ch. 4, with Merritt's coefficient names:
/// dimensionless slip, viscous and Coulomb coefficients, the same three a commercial flow
/// solver's positive-displacement pump element takes from Wilson; the SAE 2012-01-2041 gear-pump
/// measurements follow this "classic pump efficiency model" in volumetric and overall
/// efficiency, with the mechanical efficiency falling below it at low Stribeck numbers, where
/// the gears run in mixed lubrication). With
/// `D = V_d / (2 pi)` the displacement per radian and `omega = 2 pi n` the pump speed:
///
/// - delivered flow `Q = D omega - C_s D dp / mu` (theoretical flow `Q_th = V_d n` less the
///   laminar slip, the internal leakage across the clearances, proportional to pressure rise
///   over viscosity);
/// - shaft torque `T = D dp + C_d D mu omega + C_f D dp` (ideal, viscous drag, Coulomb
///   friction; Merritt's breakaway torque `T_c` is left out);
/// - shaft power `T omega`.
///
/// Merritt writes `D` per radian; with `V_d` per revolution the same model is `Q_s = C_s V_d
/// dp / (2 pi mu)` and `T = V_d dp / (2 pi) + C_d mu V_d n + C_f V_d dp / (2 pi)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DisplacementPump {
    /// Displacement per revolution `V_d`, m3 (> 0).
    pub displacement: f64,
    /// Laminar slip coefficient `C_s` (>= 0, dimensionless).
    pub slip_coefficient: f64,
    /// Viscous drag coefficient `C_d` (>= 0, dimensionless).
    pub viscous_drag_coefficient: f64,
    /// Coulomb friction coefficient `C_f` (>= 0, dimensionless): friction torque per ideal torque.
    pub friction_coefficient: f64,
}

/// The oil circuit on a pump's delivery: one laminar conductance for the consumers (laminar
/// orifices and bearing clearances: `Q_c = G dp / mu`) and a relief valve, closed below its
/// cracking pressure and passing `Q_r = k_r (dp - p_crack)` above it. The bearings' own feed
/// flows are not modelled separately.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OilCircuit {
    /// Circuit conductance `G`, m3 (> 0): consumer flow times viscosity per pressure.
    pub conductance: f64,
    /// Relief valve cracking pressure `p_crack`, Pa (> 0).
    pub relief_cracking_pressure: f64,
    /// Relief valve rate `k_r`, m3/(s.Pa) (> 0): relief flow per pressure above cracking.
    pub relief_rate: f64,
}

/// The operating point of a displacement pump on its oil circuit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DisplacementPumpPoint {
    /// Gallery (delivery) pressure rise `dp`, Pa.
    pub pressure: f64,
    /// Theoretical flow `Q_th = V_d n`, m3/s.
    pub theoretical_flow: f64,
    /// Slip flow `Q_s = C_s V_d dp / (2 pi mu)`, m3/s.
    pub slip_flow: f64,
    /// Delivered flow `Q = Q_th - Q_s`, m3/s (>= 0).
    pub delivered_flow: f64,
    /// Flow through the consumers `Q_c = G dp / mu`, m3/s.
    pub consumer_flow: f64,
    /// Flow through the relief valve, m3/s (0 while it is closed).
    pub relief_flow: f64,
    /// Shaft torque, N.m.
    pub torque: f64,
    /// Shaft power `T 2 pi n`, W.
    pub power: f64,
    /// Whether the relief valve is open (`dp > p_crack`).
    pub relief_open: bool,
}

/// A displacement pump on its oil circuit at pump speed `pump_speed` (rad/s, magnitude used) in
/// oil of dynamic viscosity `viscosity` (Pa.s, > 0), solved in closed form. The flow balance
/// `Q_th - C_s D dp / mu = G dp / mu` gives `dp = Q_th mu / (G + C_s D)`; when that exceeds
/// `p_crack` the relief opens and `Q_th - C_s D dp / mu = G dp / mu + k_r (dp - p_crack)`
/// gives `dp = (Q_th + k_r p_crack) / ((G + C_s D) / mu + k_r)` (the balance is piecewise
/// linear in `dp` and continuous at `p_crack`). Both pressures rise with viscosity: cold oil
/// raises the gallery pressure until the relief valve opens, and the pump takes more power.
pub fn displacement_pump(
    pump: &DisplacementPump,
    circuit: &OilCircuit,
    pump_speed: f64,
    viscosity: f64,
) -> DisplacementPumpPoint {
    let omega = pump_speed.abs();
    let d = pump.displacement / (2.0 * PI);
    let theoretical_flow = d * omega;
    // Conductance of consumers plus slip, m3: flow = this * dp / mu.
    let leak = circuit.conductance + pump.slip_coefficient * d;
    let closed = theoretical_flow * viscosity / leak;
    let relief_open = closed > circuit.relief_cracking_pressure;
    let pressure = if relief_open {
        (theoretical_flow + circuit.relief_rate * circuit.relief_cracking_pressure)
            / (leak / viscosity + circuit.relief_rate)
    } else {
        closed
    };
    let slip_flow = pump.slip_coefficient * d * pressure / viscosity;
    let consumer_flow = circuit.conductance * pressure / viscosity;
    let relief_flow =
        if relief_open { circuit.relief_rate * (pressure - circuit.relief_cracking_pressure) } else { 0.0 };
    let torque =
        d * pressure + pump.viscous_drag_coefficient * d * viscosity * omega + pump.friction_coefficient * d * pressure;
    DisplacementPumpPoint {
        pressure,
        theoretical_flow,
        slip_flow,
        delivered_flow: (theoretical_flow - slip_flow).max(0.0),
        consumer_flow,
        relief_flow,
        torque,
        power: torque * omega,
        relief_open,
    }
}

/// Coolant pump drive power, W, 002 eq 27: `N = k1 (k2 n)^3 / mu` with `n` in rpm and `mu` in
/// mPa.s (see the module documentation). `pump_speed` in rad/s (magnitude used), `viscosity`
/// the coolant's dynamic viscosity in Pa.s (> 0).
pub fn coolant_pump_power(k: &CoolantPumpCoefficients, pump_speed: f64, viscosity: f64) -> f64 {
    let n_rpm = rev_per_s(pump_speed) * 60.0;
    let mu = viscosity * MPAS_PER_PAS;
    k.k1 * (k.k2 * n_rpm).powi(3) / mu
}

/// Fuel pump drive power, W, 002 eq 26: `N = k1 P_rail m_f^k2 / mu_fuel` with `P_rail` in Pa,
/// `m_f` in kg/s and `mu_fuel` in mPa.s (see the module documentation). `rail_pressure` in Pa,
/// `fuel_mass_flow` in kg/s (>= 0), `viscosity` the fuel's dynamic viscosity in Pa.s (> 0).
pub fn fuel_pump_power(k1: f64, k2: f64, rail_pressure: f64, fuel_mass_flow: f64, viscosity: f64) -> f64 {
    if fuel_mass_flow == 0.0 {
        // 0^k2 is 0 for k2 > 0; no flow, no pumping power, whatever the exponent.
        return 0.0;
    }
    k1 * rail_pressure * fuel_mass_flow.powf(k2) / (viscosity * MPAS_PER_PAS)
}

/// Fuel mass flow injected, kg/s: `fuel_per_cycle` (kg, per cylinder and cycle) times the
/// cylinders and the cycles per second of a `strokes`-stroke engine at `crank_speed` rad/s
/// (magnitude), `omega / (pi strokes)`.
pub fn injected_fuel_mass_flow(fuel_per_cycle: f64, cylinders: u32, crank_speed: f64, strokes: u32) -> f64 {
    fuel_per_cycle * cylinders as f64 * crank_speed.abs() / (PI * strokes as f64)
}

/// High-pressure common-rail pump drive power, W, 004 eq 19 generalised:
/// `P = V (n_p) p_rail` with `V` the delivery per pump revolution divided by the pump
/// efficiency (m3; [`COMMON_RAIL_DELIVERY_PER_REVOLUTION_004`] for the pump of 004, driven at
/// crankshaft speed), `n_p` the pump speed in rev/s and `p_rail` in Pa. With 004's constant
/// and the pump at crankshaft speed this is `85.76e-3 omega p_rail[MPa]` exactly.
pub fn common_rail_pump_power(delivery_per_revolution: f64, pump_speed: f64, rail_pressure: f64) -> f64 {
    delivery_per_revolution * rev_per_s(pump_speed) * rail_pressure
}

/// `sum_k a_k x^k` by Horner's rule (`coefficients[k] = a_k`; 0 for no coefficients).
pub fn polynomial(coefficients: &[f64], x: f64) -> f64 {
    coefficients.iter().rev().fold(0.0, |acc, &a| acc * x + a)
}

/// Power taken from the crankshaft to deliver `shaft_power` (W) at a driven shaft through a
/// drive (belt, gears, chain) of efficiency `drive_efficiency` in (0, 1]: `P / eta`.
pub fn drive_input_power(shaft_power: f64, drive_efficiency: f64) -> f64 {
    shaft_power / drive_efficiency
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    fn rpm(n: f64) -> f64 {
        n * 2.0 * PI / 60.0
    }

    #[test]
    fn oil_pump_below_relief_is_eq_25_with_table_5() {
        // 2000 rpm = 33.333 rev/s; 10 mPa.s = 0.01 Pa.s.
        // k2 mu / k1 = 8.07e-3 * 10 / 1.700583 = 0.0474543; ^0.64 = 0.1421728.
        // (k1 n)^2 = (1.700583 * 33.333)^2 = 56.6861^2 = 3213.32.
        // p = 3213.32 * 0.1421728 = 456.846 kPa.
        let k = OIL_PUMP_1600;
        let p = oil_pump_unregulated_pressure(&k, rpm(2000.0), 0.01);
        assert!(rel(p, 456.846e3) < 1e-5, "{p}");
        // Eq 25 as printed: (k1 n)^3 / mu (k2 mu / k1)^k3 = 56.6861^3 / 10 * 0.1421728
        // = 182150.6 / 10 * 0.1421728 = 2589.68 W.
        let n = 2000.0 / 60.0;
        let eq25 = (k.k1 * n).powi(3) / 10.0 * (k.k2 * 10.0 / k.k1).powf(k.k3);
        assert!(rel(eq25, 2589.68) < 1e-5, "{eq25}");
        let point = oil_pump(&k, rpm(2000.0), 0.01, 5e5);
        assert!(!point.relief_open);
        assert!(rel(point.pressure, p) < 1e-14);
        assert!(rel(point.power, eq25) < 1e-12, "{} vs {eq25}", point.power);
        // 1000 rpm: a quarter of the pressure (n^2): 114.211 kPa; power an eighth (n^3): 323.71 W.
        let point = oil_pump(&k, rpm(1000.0), 0.01, 5e5);
        assert!(rel(point.pressure, 114.2114e3) < 1e-5 && rel(point.power, 323.710) < 1e-5, "{point:?}");
    }

    #[test]
    fn oil_pump_at_relief_is_eq_24_with_table_5() {
        // 3000 rpm = 50 rev/s, 10 mPa.s: unregulated (1.700583 * 50)^2 * 0.1421728 = 1027.90 kPa,
        // above a 4.5 bar relief setting, so dP = 450 kPa and eq 24 gives
        // N = 1.700583 * 50 * 450 / 10 = 3826.31 W.
        let k = OIL_PUMP_1600;
        assert!(rel(oil_pump_unregulated_pressure(&k, rpm(3000.0), 0.01), 1027.903e3) < 1e-5);
        let point = oil_pump(&k, rpm(3000.0), 0.01, 4.5e5);
        assert!(point.relief_open);
        assert_eq!(point.pressure, 4.5e5);
        assert!(rel(point.power, 3826.31175) < 1e-9, "{}", point.power);
    }

    #[test]
    fn oil_pump_relief_caps_the_pressure_and_the_power_follows_continuously() {
        // The relief opens where (k1 n)^2 0.1421728 = 450 kPa: n = sqrt(450 / (2.891983 *
        // 0.1421728)) = 33.0826 rev/s = 1984.96 rpm.
        let k = OIL_PUMP_1600;
        let relief = 4.5e5;
        let opening = 33.08264 * 2.0 * PI;
        let below = oil_pump(&k, opening * (1.0 - 1e-7), 0.01, relief);
        let above = oil_pump(&k, opening * (1.0 + 1e-7), 0.01, relief);
        assert!(!below.relief_open && above.relief_open);
        assert!(rel(below.pressure, relief) < 1e-5 && rel(below.power, above.power) < 1e-5);
        // Pressure rises with speed, then stays at the setting; power grows as n^3 below, as
        // n above.
        let mut last = oil_pump(&k, 0.0, 0.01, relief);
        assert_eq!((last.pressure, last.power), (0.0, 0.0));
        for i in 1..=60 {
            let p = oil_pump(&k, rpm(100.0 * i as f64), 0.01, relief);
            assert!(p.pressure >= last.pressure && p.pressure <= relief && p.power > last.power);
            last = p;
        }
        let a = oil_pump(&k, rpm(3000.0), 0.01, relief);
        let b = oil_pump(&k, rpm(6000.0), 0.01, relief);
        assert!(rel(b.power, 2.0 * a.power) < 1e-12);
        let a = oil_pump(&k, rpm(500.0), 0.01, relief);
        let b = oil_pump(&k, rpm(1000.0), 0.01, relief);
        assert!(rel(b.power, 8.0 * a.power) < 1e-12);
        // Speed sign does not matter.
        assert_eq!(oil_pump(&k, -rpm(1500.0), 0.01, relief), oil_pump(&k, rpm(1500.0), 0.01, relief));
    }

    #[test]
    fn displacement_pump_balances_its_flows_in_closed_form() {
        // 12 cm3/rev, G = 1e-11 m3, C_s = 1e-6, C_d = 1e4, C_f = 0.05, 4 bar, 20 l/min/bar.
        let pump = DisplacementPump {
            displacement: 12e-6,
            slip_coefficient: 1e-6,
            viscous_drag_coefficient: 1e4,
            friction_coefficient: 0.05,
        };
        let circuit = OilCircuit { conductance: 1e-11, relief_cracking_pressure: 4e5, relief_rate: 20e-3 / 60.0 / 1e5 };
        // 1000 rpm, 10 mPa.s: dp = 2e-4 x 0.01 / (1e-11 + 1.909859e-12) = 1.679281e5 Pa, closed.
        let p = displacement_pump(&pump, &circuit, rpm(1000.0), 0.01);
        assert!(!p.relief_open && rel(p.pressure, 1.679281e5) < 1e-6, "{p:?}");
        assert!(rel(p.theoretical_flow, 2e-4) < 1e-15);
        assert!(rel(p.delivered_flow, p.consumer_flow) < 5e-16 && p.relief_flow == 0.0, "{p:?}");
        // 4000 rpm: relief open; every flow accounted for.
        let p = displacement_pump(&pump, &circuit, rpm(4000.0), 0.01);
        assert!(p.relief_open && p.pressure > 4e5, "{p:?}");
        let balance = (p.theoretical_flow - p.slip_flow - p.consumer_flow - p.relief_flow).abs() / p.theoretical_flow;
        assert!(balance < 1.5e-15, "{balance:e}");
        assert_eq!(p.power, p.torque * rpm(4000.0));
        // Speed sign does not matter; at rest nothing flows and no power is taken.
        assert_eq!(displacement_pump(&pump, &circuit, -rpm(4000.0), 0.01), p);
        let rest = displacement_pump(&pump, &circuit, 0.0, 0.01);
        assert_eq!((rest.pressure, rest.power, rest.delivered_flow), (0.0, 0.0, 0.0));
        // Thicker oil: more pressure and more power.
        let thick = displacement_pump(&pump, &circuit, rpm(4000.0), 0.1);
        assert!(thick.pressure > p.pressure && thick.power > p.power);
    }

    #[test]
    fn coolant_pump_is_eq_27_with_table_5() {
        // 2000 rpm, 1 mPa.s: k2 n = 0.05657 * 2000 = 113.14; ^3 = 1448266.6;
        // N = 3.97e-5 * 1448266.6 / 1 = 57.4962 W. Twice the speed: 8 times. Twice the
        // viscosity: half.
        let k = COOLANT_PUMP_1600;
        let n = coolant_pump_power(&k, rpm(2000.0), 1e-3);
        assert!(rel(n, 57.4962) < 1e-6, "{n}");
        assert!(rel(coolant_pump_power(&k, rpm(4000.0), 1e-3), 8.0 * n) < 1e-12);
        assert!(rel(coolant_pump_power(&k, rpm(2000.0), 2e-3), n / 2.0) < 1e-12);
    }

    #[test]
    fn fuel_pump_is_eq_26_with_table_5() {
        // 1600 bar = 1.6e8 Pa, 10 kg/h = 2.7778e-3 kg/s, 2.5 mPa.s, k2 = 1 (ASSUMED):
        // N = 1.41e-3 * 1.6e8 * 2.7778e-3 / 2.5 = 250.667 W.
        let n = fuel_pump_power(FUEL_PUMP_1600_K1, 1.0, 1.6e8, 10.0 / 3600.0, 2.5e-3);
        assert!(rel(n, 250.6667) < 1e-6, "{n}");
        // Another exponent: k2 = 0.9: m_f^0.9 = 2.7778e-3^0.9 = exp(0.9 ln 2.7778e-3)
        // = exp(0.9 * -5.886104) = exp(-5.297494) = 5.004120e-3; N = 1.41e-3 * 1.6e8 * 5.004120e-3
        // / 2.5 = 451.572 W.
        let n = fuel_pump_power(FUEL_PUMP_1600_K1, 0.9, 1.6e8, 10.0 / 3600.0, 2.5e-3);
        assert!(rel(n, 451.572) < 1e-5, "{n}");
        assert_eq!(fuel_pump_power(FUEL_PUMP_1600_K1, 0.9, 1.6e8, 0.0, 2.5e-3), 0.0);
    }

    #[test]
    fn injected_fuel_flow_of_a_four_stroke() {
        // 4 cylinders, 30 mg per cycle, 2000 rpm: 1000 cycles/min = 16.667 cycles/s;
        // 4 * 30e-6 * 16.667 = 2.0e-3 kg/s.
        let m = injected_fuel_mass_flow(30e-6, 4, rpm(2000.0), 4);
        assert!(rel(m, 2.0e-3) < 1e-12, "{m}");
    }

    #[test]
    fn common_rail_pump_is_004_eq_19() {
        // 2000 rpm = 209.4395 rad/s, 1000 bar = 100 MPa: 85.76e-3 * 209.4395 * 100 = 1796.153 W.
        let p = common_rail_pump_power(COMMON_RAIL_DELIVERY_PER_REVOLUTION_004, rpm(2000.0), 1e8);
        assert!(rel(p, 1796.153) < 1e-6, "{p}");
        assert!(rel(COMMON_RAIL_DELIVERY_PER_REVOLUTION_004, 0.5388460e-6) < 1e-6);
        // 004 table 1 at 1500 rpm: Q / (eta n) = 8.713e-3 (cm3/s per rpm), Q / (eta omega) =
        // 83.2e-3: the same constant, 8.713e-3 * 60 / (2 pi) = 83.2e-3. Eq 19 uses the mean of
        // the seven columns (1000-2500 rpm): 600.3e-3 / 7 = 85.757e-3, within 5 % of each.
        let table_1 = [86.7e-3, 83.7e-3, 83.2e-3, 83.8e-3, 84.5e-3, 88.5e-3, 89.9e-3];
        assert!(rel(table_1.iter().sum::<f64>() / 7.0, 85.76e-3) < 1e-4);
        for q_per_omega in table_1 {
            assert!(rel(q_per_omega, 85.76e-3) < 0.05);
        }
        assert!(rel(8.713e-3 * 60.0 / (2.0 * PI), 83.2e-3) < 1e-3);
    }

    #[test]
    fn polynomial_and_drive() {
        // 50 + 0.02 x + 1e-5 x^2 at x = 3000: 50 + 60 + 90 = 200.
        assert!(rel(polynomial(&[50.0, 0.02, 1e-5], 3000.0), 200.0) < 1e-14);
        assert_eq!(polynomial(&[], 3.0), 0.0);
        assert_eq!(polynomial(&[7.0], 3.0), 7.0);
        assert_eq!(drive_input_power(190.0, 0.95), 200.0);
    }
}
