//! Gas flow through a piston ring pack: orifice flow through the ring end gaps into the
//! inter-ring (land) volumes, with the land pressures as states.
//!
//! # Model (Namazian & Heywood, SAE 820088; Tian's ring-pack gas models)
//!
//! The land between ring `j` and ring `j+1` is a volume `V_j` of gas at a fixed temperature
//! `T` (isothermal), so `p_j V_j = m_j R T` and `dp_j/dt = (R T / V_j) (mdot_j - mdot_{j+1})`
//! with `mdot_j` the flow through the gap of ring `j`, from the gas above it (the cylinder for
//! the top ring) to the gas below it (the crankcase for the last ring). The gap is an orifice of
//! area `A` with discharge coefficient `C_d`, under the compressible (isentropic nozzle) flow law
//!
//! `mdot = C_d A p_u / sqrt(R T) Psi(p_d/p_u)`, `Psi = sqrt(2 k/(k - 1) (r^(2/k) - r^((k+1)/k)))`
//!
//! for `r = p_d/p_u` above the critical ratio `(2/(k+1))^(k/(k-1))`, and the choked value
//! `Psi* = sqrt(k) (2/(k+1))^((k+1)/(2(k-1)))` below it. The flow reverses when the pressures do.
//! `Psi` has an infinite slope at `r = 1`; within `1 - r < 1e-3` it is replaced by the straight
//! line to 0 through its value at `r = 1 - 1e-3` (a numerical regularisation, 0.05 % of the choked
//! flow), so the implicit update has a bounded Jacobian.
//!
//! The land pressures are advanced by backward Euler (Newton on the tridiagonal system),
//! which is stable for any step however small the volumes.

/// Specific gas constant of air, J/(kg K).
pub const GAS_CONSTANT_AIR: f64 = 287.05;

/// `1 - r` below which the orifice function is linearised.
const LINEAR_ZONE: f64 = 1e-3;

/// The flow function `Psi(r)` of the isentropic orifice for pressure ratio `r = p_d/p_u` in
/// `[0, 1]`, ratio of specific heats `kappa` (> 1).
pub fn orifice_flow_function(ratio: f64, kappa: f64) -> f64 {
    let r = ratio.clamp(0.0, 1.0);
    let critical = (2.0 / (kappa + 1.0)).powf(kappa / (kappa - 1.0));
    let subsonic =
        |r: f64| (2.0 * kappa / (kappa - 1.0) * (r.powf(2.0 / kappa) - r.powf((kappa + 1.0) / kappa))).max(0.0).sqrt();
    if r <= critical {
        kappa.sqrt() * (2.0 / (kappa + 1.0)).powf((kappa + 1.0) / (2.0 * (kappa - 1.0)))
    } else if 1.0 - r > LINEAR_ZONE {
        subsonic(r)
    } else {
        subsonic(1.0 - LINEAR_ZONE) * (1.0 - r) / LINEAR_ZONE
    }
}

/// Mass flow (kg/s) through an orifice of effective area `cd_area` (`C_d A`, m2) from the gas at
/// `p_a` to the gas at `p_b` (Pa, absolute): positive from a to b, negative when `p_b > p_a`.
/// `temperature` K of the upstream gas, `kappa` ratio of specific heats, `gas_constant` J/(kg K).
pub fn orifice_mass_flow(cd_area: f64, p_a: f64, p_b: f64, temperature: f64, kappa: f64, gas_constant: f64) -> f64 {
    let (up, down, sign) = if p_a >= p_b { (p_a, p_b, 1.0) } else { (p_b, p_a, -1.0) };
    if up <= 0.0 {
        return 0.0;
    }
    sign * cd_area * up / (gas_constant * temperature).sqrt() * orifice_flow_function(down / up, kappa)
}

/// The gas of a ring pack: ring gaps and land volumes.
#[derive(Clone, Debug, PartialEq)]
pub struct RingPackGas {
    /// `C_d A` of each ring's gap, top first, m2.
    pub gap_areas: Vec<f64>,
    /// Volume of each land (between ring `j` and `j+1`), m3; one fewer than rings.
    pub land_volumes: Vec<f64>,
    /// Gas temperature, K.
    pub temperature: f64,
    /// Ratio of specific heats.
    pub kappa: f64,
    /// Specific gas constant, J/(kg K).
    pub gas_constant: f64,
}

impl RingPackGas {
    /// Pressures above and below ring `r` for land pressures `lands`.
    fn around(&self, lands: &[f64], ring: usize, p_cylinder: f64, p_crankcase: f64) -> (f64, f64) {
        let above = if ring == 0 { p_cylinder } else { lands[ring - 1] };
        let below = if ring == lands.len() { p_crankcase } else { lands[ring] };
        (above, below)
    }

    /// Mass flow through the gap of ring `r` (kg/s, downwards positive).
    pub fn ring_flow(&self, lands: &[f64], ring: usize, p_cylinder: f64, p_crankcase: f64) -> f64 {
        let (above, below) = self.around(lands, ring, p_cylinder, p_crankcase);
        orifice_mass_flow(self.gap_areas[ring], above, below, self.temperature, self.kappa, self.gas_constant)
    }

    /// `dp_j/dt` of every land, Pa/s.
    pub fn rates(&self, lands: &[f64], p_cylinder: f64, p_crankcase: f64, out: &mut [f64]) {
        for j in 0..lands.len() {
            let inflow = self.ring_flow(lands, j, p_cylinder, p_crankcase);
            let outflow = self.ring_flow(lands, j + 1, p_cylinder, p_crankcase);
            out[j] = self.gas_constant * self.temperature / self.land_volumes[j] * (inflow - outflow);
        }
    }

    /// Backward-Euler step of the land pressures over `dt` (s) with the cylinder and crankcase
    /// pressures at the step end: Newton on `p - p_old - dt rates(p) = 0` with a tridiagonal
    /// finite-difference Jacobian. Returns the Newton iterations used.
    pub fn implicit_update(
        &self,
        lands: &mut [f64],
        p_cylinder: f64,
        p_crankcase: f64,
        dt: f64,
        max_iterations: usize,
    ) -> Result<usize, String> {
        let n = lands.len();
        if n == 0 {
            return Ok(0);
        }
        let old: Vec<f64> = lands.to_vec();
        let mut rates = vec![0.0; n];
        let mut trial = vec![0.0; n];
        let mut lower = vec![0.0; n];
        let mut diag = vec![0.0; n];
        let mut upper = vec![0.0; n];
        let mut residual = vec![0.0; n];
        let mut perturbed = vec![0.0; n];
        let mut c = vec![0.0; n];
        let mut r = vec![0.0; n];
        let scale = p_cylinder.abs().max(p_crankcase.abs()).max(1.0);
        for iteration in 1..=max_iterations {
            self.rates(lands, p_cylinder, p_crankcase, &mut rates);
            for j in 0..n {
                residual[j] = lands[j] - old[j] - dt * rates[j];
            }
            // Jacobian column by column (tridiagonal), by forward differences.
            for m in 0..n {
                trial.copy_from_slice(lands);
                let d = 1e-7 * lands[m].abs().max(scale * 1e-3);
                trial[m] += d;
                self.rates(&trial, p_cylinder, p_crankcase, &mut perturbed);
                for j in m.saturating_sub(1)..(m + 2).min(n) {
                    let column = (trial[j] - old[j] - dt * perturbed[j] - residual[j]) / d;
                    if j + 1 == m {
                        upper[j] = column;
                    } else if j == m {
                        diag[j] = column;
                    } else {
                        lower[j] = column;
                    }
                }
            }
            // Thomas: J dp = -residual.
            for j in 0..n {
                let l = if j > 0 { lower[j] } else { 0.0 };
                let denominator = diag[j] - if j > 0 { l * c[j - 1] } else { 0.0 };
                c[j] = if j + 1 < n { upper[j] / denominator } else { 0.0 };
                r[j] = (-residual[j] - if j > 0 { l * r[j - 1] } else { 0.0 }) / denominator;
            }
            let mut change: f64 = 0.0;
            for j in (0..n).rev() {
                let dp = r[j] - if j + 1 < n { c[j] * r[j + 1] } else { 0.0 };
                r[j] = dp;
                // Damp steps that would make a pressure negative.
                let next = lands[j] + dp;
                lands[j] = if next > 0.0 { next } else { 0.5 * lands[j] };
                change = change.max(dp.abs());
            }
            if !lands.iter().all(|p| p.is_finite()) {
                return Err(format!("land pressures diverged: {lands:?}"));
            }
            if change <= 1e-10 * scale {
                return Ok(iteration);
            }
        }
        Ok(max_iterations)
    }
}

/// Gauge pressures around one ring, Pa: on its face above and below it, and in its groove
/// behind it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RingPressures {
    /// Above the ring (the cylinder for the top ring, else the land above).
    pub above: f64,
    /// Below the ring (the land below, the crankcase for the last ring).
    pub below: f64,
    /// Behind the ring, in its groove.
    pub behind: f64,
}

/// The pressures around every ring of the fixed-fraction gas model for a cylinder pressure
/// `gauge` above the crankcase (>= 0): behind ring r the fraction `fractions[r]` of it, above
/// ring r the cylinder's for the top ring and the one behind it for the others, below ring r the
/// one behind ring r+1 (the crankcase's below the last).
pub fn fixed_fraction_pressures(fractions: &[f64], gauge: f64, out: &mut Vec<RingPressures>) {
    let count = fractions.len();
    for r in 0..count {
        let behind = fractions[r] * gauge;
        let above = if r == 0 { gauge } else { behind };
        let below = if r + 1 < count { fractions[r + 1] * gauge } else { 0.0 };
        out.push(RingPressures { above, below, behind });
    }
}

/// The pressures around each of `count` rings of the orifice gas model for a cylinder pressure
/// `gauge` above the crankcase (>= 0) and the absolute land pressures `lands` (`count - 1`, top
/// first): each ring sits on the lower flank of its groove, so the groove behind it is open to
/// the gas above (001 ch 5.2: rings seated on the groove bottom).
pub fn land_ring_pressures(count: usize, gauge: f64, lands: &[f64], crankcase: f64, out: &mut Vec<RingPressures>) {
    for r in 0..count {
        let above = if r == 0 { gauge } else { (lands[r - 1] - crankcase).max(0.0) };
        let below = if r + 1 < count { (lands[r] - crankcase).max(0.0) } else { 0.0 };
        out.push(RingPressures { above, below, behind: above });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    #[test]
    fn orifice_law_values() {
        // Air, k = 1.4: choked Psi* = sqrt(1.4) (2/2.4)^3 = 0.684731; critical ratio 0.528282.
        let k = 1.4;
        assert!(rel(orifice_flow_function(0.1, k), 0.684731) < 1e-6);
        assert!(rel(orifice_flow_function(0.528, k), orifice_flow_function(0.5283, k)) < 1e-3);
        // r = 0.9: sqrt(7 (0.9^(2/1.4) - 0.9^(2.4/1.4))) = 0.422581.
        assert!(rel(orifice_flow_function(0.9, k), 0.422581) < 1e-5, "{}", orifice_flow_function(0.9, k));
        assert_eq!(orifice_flow_function(1.0, k), 0.0);
        // Continuous at the linear zone.
        let a = orifice_flow_function(1.0 - LINEAR_ZONE - 1e-12, k);
        let b = orifice_flow_function(1.0 - LINEAR_ZONE + 1e-12, k);
        assert!(rel(a, b) < 1e-6);
        // Mass flow: C_d A p_u Psi / sqrt(R T), reversing with the pressures.
        let m = orifice_mass_flow(1e-7, 50e5, 1e5, 400.0, k, GAS_CONSTANT_AIR);
        assert!(rel(m, 1e-7 * 50e5 * 0.684731 / (GAS_CONSTANT_AIR * 400.0f64).sqrt()) < 1e-6);
        assert_eq!(orifice_mass_flow(1e-7, 1e5, 50e5, 400.0, k, GAS_CONSTANT_AIR), -m);
    }

    #[test]
    fn implicit_update_reaches_the_steady_chain_and_conserves_mass() {
        let gas = RingPackGas {
            gap_areas: vec![0.1e-6, 0.1e-6, 0.2e-6],
            land_volumes: vec![0.5e-6, 1e-6],
            temperature: 400.0,
            kappa: 1.4,
            gas_constant: GAS_CONSTANT_AIR,
        };
        let (pc, pk) = (60e5, 1e5);
        let mut lands = vec![pk, pk];
        // One step: the gas entering minus leaving equals the gain in the lands (BE is exact).
        let before = lands.clone();
        gas.implicit_update(&mut lands, pc, pk, 1e-4, 50).unwrap();
        let rt = GAS_CONSTANT_AIR * 400.0;
        let gained: f64 = (0..2).map(|j| (lands[j] - before[j]) * gas.land_volumes[j] / rt).sum();
        let net = 1e-4 * (gas.ring_flow(&lands, 0, pc, pk) - gas.ring_flow(&lands, 2, pc, pk));
        assert!(rel(gained, net) < 1e-6, "{gained} vs {net}");
        // Long steps: the steady state, where every ring passes the same flow.
        for _ in 0..200 {
            gas.implicit_update(&mut lands, pc, pk, 1.0, 50).unwrap();
        }
        let flows: Vec<f64> = (0..3).map(|r| gas.ring_flow(&lands, r, pc, pk)).collect();
        assert!(rel(flows[0], flows[1]) < 1e-6 && rel(flows[1], flows[2]) < 1e-6, "{flows:?}");
        assert!(lands[0] < pc && lands[0] > lands[1] && lands[1] > pk, "{lands:?}");
        // Cylinder back at crankcase pressure: the lands drain to it without undershoot.
        let peak = lands[0];
        for _ in 0..2000 {
            gas.implicit_update(&mut lands, pk, pk, 1e-3, 50).unwrap();
            assert!(lands.iter().all(|p| *p >= pk * (1.0 - 1e-9) && *p <= peak), "{lands:?}");
        }
        assert!(lands.iter().all(|p| rel(*p, pk) < 1e-3), "{lands:?}");
    }

    #[test]
    fn pressures_around_the_rings() {
        let mut out = Vec::new();
        fixed_fraction_pressures(&[1.0, 0.25, 0.0], 40e5, &mut out);
        assert_eq!(out[0], RingPressures { above: 40e5, below: 10e5, behind: 40e5 });
        assert_eq!(out[1], RingPressures { above: 10e5, below: 0.0, behind: 10e5 });
        assert_eq!(out[2], RingPressures { above: 0.0, below: 0.0, behind: 0.0 });
        out.clear();
        land_ring_pressures(3, 40e5, &[11e5, 2e5], 1e5, &mut out);
        assert_eq!(out[0], RingPressures { above: 40e5, below: 10e5, behind: 40e5 });
        assert_eq!(out[1], RingPressures { above: 10e5, below: 1e5, behind: 10e5 });
        assert_eq!(out[2], RingPressures { above: 1e5, below: 0.0, behind: 1e5 });
    }
}
