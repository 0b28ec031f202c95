//! Lumped thermal model of an engine's oil and structure for warm-up (the `oil_thermal` block).
//!
//! Two nodes (003 ch 4.8 and Shayler's warm-up tests attribute the fall of friction after a cold
//! start to the oil viscosity following the oil and metal temperatures; 001 ch 5.1.4 lists the
//! thermal inertia of oil and bearing as a term of the balance):
//!
//! - oil (sump, gallery and the oil in circulation): heat capacity `C_o = m_oil c_p,oil`;
//! - structure (block, head, crankshaft, and the coolant in the engine's own circuit while the
//!   thermostat is closed): `C_s`.
//!
//! Balances (W), with the friction power `P_f` of the blocks of which a fraction `phi` is taken
//! up by the oil (it is dissipated in the films and carried off by the oil) and the rest by the
//! metal surfaces:
//!
//! `C_o dT_o/dt = phi P_f - G_os (T_o - T_s) - G_oa (T_o - T_a)`
//!
//! `C_s dT_s/dt = (1 - phi) P_f + Q_in + G_os (T_o - T_s) - G_sc max(T_s - T_th, 0) - G_sa (T_s - T_a)`
//!
//! `G_os` is the oil-to-structure conductance (the oil wetting the crankcase, the galleries,
//! the cooler when it is fed by engine coolant), `G_oa` and `G_sa` the conductances of sump and
//! engine surfaces to the ambient at `T_a`, `G_sc` the conductance to the radiator circuit, which
//! opens at the thermostat temperature `T_th` (a closed thermostat keeps the coolant in the
//! structure node, an open one holds the coolant at `T_th`, a conductance standing for the
//! thermostat's proportional band), `Q_in` other heat into the structure (a fired engine's wall
//! heat; zero motored). One node is the limit `G_os -> inf`.
//!
//! The system is linear between thermostat switchings; [`exact_uncoupled_oil`] is the closed
//! form of the oil node alone (`G_os = 0`) that the tests check integrators against.

/// Parameters of the two-node model, SI.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EngineThermal {
    /// Heat capacity of the oil node, J/K.
    pub oil_heat_capacity: f64,
    /// Heat capacity of the structure node, J/K.
    pub structure_heat_capacity: f64,
    /// Fraction of the friction power into the oil node, [0, 1].
    pub oil_fraction: f64,
    /// Oil-structure conductance, W/K.
    pub oil_structure_conductance: f64,
    /// Oil (sump) to ambient conductance, W/K.
    pub oil_ambient_conductance: f64,
    /// Structure to ambient conductance, W/K.
    pub structure_ambient_conductance: f64,
    /// Structure to coolant (radiator) conductance with the thermostat open, W/K.
    pub coolant_conductance: f64,
    /// Heat into the structure other than friction (a fired engine's wall heat), W.
    pub structure_heat_input: f64,
    /// Thermostat opening temperature, K.
    pub thermostat_temperature: f64,
    /// Ambient temperature, K.
    pub ambient_temperature: f64,
}

/// Heat flows of one state of the model, W (positive into the node named first).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HeatFlows {
    /// Friction heat into the oil.
    pub friction_to_oil: f64,
    /// Friction heat into the structure.
    pub friction_to_structure: f64,
    /// Oil to structure.
    pub oil_to_structure: f64,
    /// Oil to ambient.
    pub oil_to_ambient: f64,
    /// Structure to ambient.
    pub structure_to_ambient: f64,
    /// Structure to coolant (radiator).
    pub structure_to_coolant: f64,
}

impl EngineThermal {
    /// Heat flows at oil temperature `t_oil`, structure temperature `t_structure` (K) and
    /// friction power `power` (W).
    pub fn heat_flows(&self, t_oil: f64, t_structure: f64, power: f64) -> HeatFlows {
        let p = power.max(0.0);
        HeatFlows {
            friction_to_oil: self.oil_fraction * p,
            friction_to_structure: (1.0 - self.oil_fraction) * p,
            oil_to_structure: self.oil_structure_conductance * (t_oil - t_structure),
            oil_to_ambient: self.oil_ambient_conductance * (t_oil - self.ambient_temperature),
            structure_to_ambient: self.structure_ambient_conductance * (t_structure - self.ambient_temperature),
            structure_to_coolant: self.coolant_conductance * (t_structure - self.thermostat_temperature).max(0.0),
        }
    }

    /// `(dT_o/dt, dT_s/dt)`, K/s, from the balances of the module doc.
    pub fn rates(&self, t_oil: f64, t_structure: f64, power: f64) -> (f64, f64) {
        let q = self.heat_flows(t_oil, t_structure, power);
        let oil = (q.friction_to_oil - q.oil_to_structure - q.oil_to_ambient) / self.oil_heat_capacity;
        let structure = (q.friction_to_structure + self.structure_heat_input + q.oil_to_structure
            - q.structure_to_coolant
            - q.structure_to_ambient)
            / self.structure_heat_capacity;
        (oil, structure)
    }
}

/// The oil node alone (`G_os = 0`) under a constant friction power `power` (W), from `t0` (K):
/// `T_o(t) = T_inf + (t0 - T_inf) exp(-t G_oa / C_o)`, `T_inf = T_a + phi P / G_oa`.
pub fn exact_uncoupled_oil(model: &EngineThermal, t0: f64, power: f64, time: f64) -> f64 {
    let g = model.oil_ambient_conductance;
    let t_inf = model.ambient_temperature + model.oil_fraction * power / g;
    t_inf + (t0 - t_inf) * (-time * g / model.oil_heat_capacity).exp()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn model() -> EngineThermal {
        EngineThermal {
            oil_heat_capacity: 8.0e3,
            structure_heat_capacity: 9.0e4,
            oil_fraction: 0.7,
            oil_structure_conductance: 60.0,
            oil_ambient_conductance: 5.0,
            structure_ambient_conductance: 10.0,
            coolant_conductance: 500.0,
            structure_heat_input: 0.0,
            thermostat_temperature: 363.15,
            ambient_temperature: 293.15,
        }
    }

    #[test]
    fn energy_is_conserved_between_the_nodes() {
        let m = model();
        let (t_o, t_s, p) = (330.0, 320.0, 2000.0);
        let (a, b) = m.rates(t_o, t_s, p);
        let q = m.heat_flows(t_o, t_s, p);
        // Stored = friction in - losses out.
        let stored = m.oil_heat_capacity * a + m.structure_heat_capacity * b;
        assert!(
            (stored
                - (p + m.structure_heat_input - q.oil_to_ambient - q.structure_to_ambient - q.structure_to_coolant))
                .abs()
                < 1e-9
        );
        // Closed thermostat below its temperature.
        assert_eq!(q.structure_to_coolant, 0.0);
        assert!(m.heat_flows(t_o, 370.0, p).structure_to_coolant > 0.0);
    }

    #[test]
    fn heun_on_the_uncoupled_oil_node_against_the_exponential() {
        let m = EngineThermal { oil_structure_conductance: 0.0, ..model() };
        let (p, t0) = (1500.0, 293.15);
        let horizon = 1200.0;
        let mut errors = Vec::new();
        for n in [40usize, 80] {
            let h = horizon / n as f64;
            let mut t = t0;
            for _ in 0..n {
                let k1 = m.rates(t, 300.0, p).0;
                let k2 = m.rates(t + h * k1, 300.0, p).0;
                t += 0.5 * h * (k1 + k2);
            }
            errors.push((t - exact_uncoupled_oil(&m, t0, p, horizon)).abs());
        }
        // Second order: halving the step quarters the error.
        let order = (errors[0] / errors[1]).log2();
        assert!((order - 2.0).abs() < 0.1, "{errors:?} order {order}");
        assert!(errors[1] < 0.01, "{errors:?}");
        // The exponential's own limits.
        assert_eq!(exact_uncoupled_oil(&m, t0, p, 0.0), t0);
        let t_inf = 293.15 + 0.7 * p / 5.0;
        assert!((exact_uncoupled_oil(&m, t0, p, 1e9) - t_inf).abs() < 1e-9);
    }

    #[test]
    fn coupled_steady_state_below_the_thermostat_is_the_conductance_network() {
        // No radiator flow: both nodes settle where friction = losses to ambient.
        let m = EngineThermal { coolant_conductance: 0.0, ..model() };
        let p = 800.0;
        // Solve the 2x2 linear steady state by hand.
        let (go, gs, gos, ta, phi) = (5.0, 10.0, 60.0, 293.15, 0.7);
        // (gos + go) x - gos y = phi p + go ta ; -gos x + (gos + gs) y = (1 - phi) p + gs ta
        let (a11, a12, a21, a22) = (gos + go, -gos, -gos, gos + gs);
        let (b1, b2) = (phi * p + go * ta, (1.0 - phi) * p + gs * ta);
        let det = a11 * a22 - a12 * a21;
        let (x, y) = ((b1 * a22 - a12 * b2) / det, (a11 * b2 - a21 * b1) / det);
        let (ro, rs) = m.rates(x, y, p);
        assert!(ro.abs() < 1e-12 && rs.abs() < 1e-12, "{ro} {rs}");
    }
}
