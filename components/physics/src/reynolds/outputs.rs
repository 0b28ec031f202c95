//! What a solved film gives: forces, attitude, peak pressure, friction torques and power,
//! flows and the Raimondi-Boyd dimensionless variables. Conventions are in the module
//! documentation of [`super`].

use std::f64::consts::PI;

use super::grid::{wrap_angle, Layout};
use super::kernel::Work;
use super::{BearingGeometry, BearingProblem, Convergence, FilmField, JournalState};

/// Film forces smaller than this fraction of the integral of `|p|` are round-off.
const LOAD_ROUND_OFF: f64 = 1e-10;

/// Peak film pressure and where it is (refined by a parabola through the neighbours).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PeakPressure {
    /// Peak pressure (gauge), Pa.
    pub pressure: f64,
    /// Housing angle, rad.
    pub housing_angle: f64,
    /// Angle from the maximum-film line, rad, in [0, 2 pi).
    pub angle_from_max_film: f64,
    /// Axial position from the mid-plane, m (the `z >= 0` one of a mirrored pair).
    pub axial_position: f64,
}

/// Raimondi and Boyd's dimensionless variables of a solution.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RaimondiBoydVariables {
    /// Sommerfeld number `S = (R/c)^2 mu N / P`.
    pub sommerfeld: f64,
    /// Attitude angle `phi`, deg.
    pub attitude_deg: f64,
    /// Friction variable `(R/c) f` (journal, full-film shear).
    pub friction_variable: f64,
    /// Flow variable `Q / (R c N L)`.
    pub flow_variable: f64,
    /// Side-flow ratio `Q_s / Q`.
    pub side_flow_ratio: f64,
    /// Ratio of the mean to the peak pressure, `P / p_max`.
    pub pressure_ratio: f64,
}

/// A solved film.
#[derive(Clone, Debug, PartialEq)]
pub struct FilmSolution {
    /// The journal state solved for.
    pub state: JournalState,
    /// Bearing geometry.
    pub geometry: BearingGeometry,
    /// Ambient-pressure viscosity, Pa s.
    pub viscosity: f64,
    /// Film force on the journal in the housing frame, `[F_x, F_y]`, N.
    pub force: [f64; 2],
    /// Film force along and across the line of centres, `[F_r, F_t]`, N.
    pub force_line_of_centres: [f64; 2],
    /// Load the film carries, `|F|`, N.
    pub load_capacity: f64,
    /// Attitude angle `phi = atan2(F_t, -F_r)`, deg (`None` without load).
    pub attitude_deg: Option<f64>,
    /// Peak pressure.
    pub peak: PeakPressure,
    /// Minimum film thickness `c (1 - eps)`, m.
    pub min_film_thickness: f64,
    /// Housing angle of the minimum film (the line of centres), rad.
    pub min_film_angle: f64,
    /// Torque of the film on the journal, counter-clockwise, Couette shear over the whole film
    /// (full-film convention), N m.
    pub journal_torque: f64,
    /// Torque of the film on the housing, counter-clockwise, full-film convention, N m.
    pub housing_torque: f64,
    /// Torque on the journal with the Couette shear weighted by the fill fraction, N m.
    pub journal_torque_fractional: f64,
    /// Torque on the housing with the fractional-film shear, N m.
    pub housing_torque_fractional: f64,
    /// Friction torque resisting the journal's rotation relative to the housing (full film),
    /// `-journal_torque * sign(omega_j - omega_h)`, N m.
    pub friction_torque: f64,
    /// The same with the fractional-film shear, N m.
    pub friction_torque_fractional: f64,
    /// Friction coefficient `f = friction_torque / (R W)` (`None` without load).
    pub friction_coefficient: Option<f64>,
    /// Friction coefficient with the fractional-film shear.
    pub friction_coefficient_fractional: Option<f64>,
    /// Viscous dissipation in the film (Couette over the full film plus Poiseuille), W.
    pub power_loss: f64,
    /// Viscous dissipation with the fractional-film Couette term, W.
    pub power_loss_fractional: f64,
    /// Circumferential flow entering the film at the maximum-film line, in the direction of
    /// the mean velocity (downstream of a supply line there), m3/s.
    pub inlet_flow: f64,
    /// Flow out of the two bearing edges, m3/s.
    pub side_flow: f64,
    /// Flow out of the supply nodes into the film, m3/s.
    pub supply_flow: f64,
    /// Sommerfeld number (`None` without load).
    pub sommerfeld: Option<f64>,
    /// Speed in the Sommerfeld number, `N = |U_m| / (pi R)`, rev/s.
    pub effective_speed: f64,
    /// Mean surface velocity in the frame of the line of centres, `U_m`, m/s (of a transient
    /// solve: relative to the housing, `U_h = R (omega_j - omega_h) / 2`, the frame it is
    /// written in).
    pub mean_surface_velocity: f64,
    /// Iterations and residual.
    pub convergence: Convergence,
    /// Pressure and fill fields (pass to the next solve as a warm start).
    pub field: FilmField,
}

impl FilmSolution {
    /// Whether every scalar output is finite.
    pub fn is_finite(&self) -> bool {
        let optional =
            [self.attitude_deg, self.friction_coefficient, self.friction_coefficient_fractional, self.sommerfeld];
        [
            self.force[0],
            self.force[1],
            self.load_capacity,
            self.peak.pressure,
            self.journal_torque,
            self.housing_torque,
            self.journal_torque_fractional,
            self.housing_torque_fractional,
            self.power_loss,
            self.power_loss_fractional,
            self.inlet_flow,
            self.side_flow,
            self.supply_flow,
        ]
        .iter()
        .all(|v| v.is_finite())
            && optional.iter().flatten().all(|v| v.is_finite())
    }

    /// Raimondi and Boyd's variables, when defined (load, speed, inlet flow and peak pressure
    /// positive).
    pub fn raimondi_boyd(&self) -> Option<RaimondiBoydVariables> {
        let g = &self.geometry;
        let (s, phi, f) = (self.sommerfeld?, self.attitude_deg?, self.friction_coefficient?);
        let n = self.effective_speed;
        if !(n > 0.0 && self.inlet_flow != 0.0 && self.peak.pressure > 0.0) {
            return None;
        }
        let mean_pressure = self.load_capacity / (g.length * 2.0 * g.radius);
        Some(RaimondiBoydVariables {
            sommerfeld: s,
            attitude_deg: phi,
            friction_variable: g.radius / g.radial_clearance * f,
            flow_variable: self.inlet_flow / (g.radius * g.radial_clearance * n * g.length),
            side_flow_ratio: self.side_flow / self.inlet_flow,
            pressure_ratio: mean_pressure / self.peak.pressure,
        })
    }
}

/// Evaluate the outputs of the field in `work`.
pub(crate) fn evaluate(
    problem: &BearingProblem,
    layout: &Layout,
    work: &Work,
    state: &JournalState,
    convergence: Convergence,
) -> FilmSolution {
    let g = problem.geometry;
    let n = layout.n_theta;
    let radius = g.radius;
    let rda = radius * layout.d_alpha;
    let mult = layout.multiplier;
    let (p, fill, mu, cols, faces) = (&work.p, &work.fill, &work.mu, &work.cols, &work.faces);
    let u = work.mean_velocity;
    let sliding = radius * (state.speeds.journal - state.speeds.housing);

    let mut force = [0.0f64; 2];
    let (mut couette, mut couette_fractional, mut pressure_term) = (0.0f64, 0.0f64, 0.0f64);
    let (mut dissipation_couette, mut dissipation_couette_fractional, mut dissipation_poiseuille) =
        (0.0f64, 0.0f64, 0.0f64);
    let mut face_flow = vec![0.0f64; n];
    let mut pressure_magnitude = 0.0f64;
    for j in 0..layout.n_rows {
        let width = layout.row_width[j];
        for i in 0..n {
            let k = j * n + i;
            let ke = j * n + if i == n - 1 { 0 } else { i + 1 };
            let col = &cols[i];
            let area = rda * width;
            force[0] -= p[k] * area * col.cos_theta;
            force[1] -= p[k] * area * col.sin_theta;
            pressure_magnitude += p[k].abs() * area;
            let shear = mu[k] * sliding * col.inv_h * area;
            couette += shear;
            couette_fractional += fill[k] * shear;
            dissipation_couette += shear * sliding;
            dissipation_couette_fractional += fill[k] * shear * sliding;
            let dp_east = p[ke] - p[k];
            pressure_term += 0.5 * col.h_east * dp_east * width;
            let g_east = faces[k][0];
            dissipation_poiseuille += g_east * dp_east * dp_east;
            if j + 1 < layout.n_rows {
                let g_north = faces[k][1];
                let dp_north = p[k + n] - p[k];
                dissipation_poiseuille += g_north * dp_north * dp_north;
            }
            let fill_up = if u >= 0.0 { fill[k] } else { fill[ke] };
            face_flow[i] += u * width * col.h_east * fill_up - g_east * dp_east;
        }
    }
    for v in force.iter_mut() {
        *v *= mult;
    }
    for q in face_flow.iter_mut() {
        *q *= mult;
    }
    let (couette, couette_fractional, pressure_term) =
        (couette * mult, couette_fractional * mult, pressure_term * mult);
    let journal_torque = -radius * (couette + pressure_term);
    let housing_torque = radius * (couette - pressure_term);
    let journal_torque_fractional = -radius * (couette_fractional + pressure_term);
    let housing_torque_fractional = radius * (couette_fractional - pressure_term);
    let direction = if sliding < 0.0 { -1.0 } else { 1.0 };
    let friction_torque = -journal_torque * direction;
    let friction_torque_fractional = -journal_torque_fractional * direction;
    let power_loss = mult * (dissipation_couette + dissipation_poiseuille);
    let power_loss_fractional = mult * (dissipation_couette_fractional + dissipation_poiseuille);

    let psi = state.line_of_centres_angle;
    let (sin_psi, cos_psi) = psi.sin_cos();
    let f_r = force[0] * cos_psi + force[1] * sin_psi;
    let f_t = -force[0] * sin_psi + force[1] * cos_psi;
    let load = force[0].hypot(force[1]);
    // A force below round-off of the pressure integral (a uniform pressure, a centred journal)
    // is no load: attitude, friction coefficient and Sommerfeld number are then undefined.
    let loaded = load > LOAD_ROUND_OFF * pressure_magnitude * mult && load.is_finite();
    let attitude_deg = loaded.then(|| f_t.atan2(-f_r).to_degrees());
    let friction_coefficient = loaded.then(|| friction_torque / (radius * load));
    let friction_coefficient_fractional = loaded.then(|| friction_torque_fractional / (radius * load));

    // Inlet flow: face flows interpolated to the maximum-film line (or the face downstream of a
    // supply line there), in the direction of the mean velocity.
    let sign = if u < 0.0 { -1.0 } else { 1.0 };
    let inlet_flow = if layout.supply_line {
        if u >= 0.0 {
            face_flow[0]
        } else {
            -face_flow[n - 1]
        }
    } else {
        let position = (wrap_angle(-cols[0].alpha).rem_euclid(std::f64::consts::TAU)) / layout.d_alpha;
        let t = position - 0.5;
        let f0 = t.floor();
        let frac = t - f0;
        let i0 = (f0 as i64).rem_euclid(n as i64) as usize;
        let i1 = (i0 + 1) % n;
        sign * ((1.0 - frac) * face_flow[i0] + frac * face_flow[i1])
    };

    // Side flow: -h^3/(12 mu) dp/dz at the edge, with the second-order one-sided difference
    // (3 p_edge - 4 p_1 + p_2) / (2 dz) over the two rows inside it.
    let mut side_flow = 0.0;
    for &(edge_row, inner_row) in &layout.edges {
        let second_row = 2 * inner_row as i64 - edge_row as i64;
        let second_order = second_row >= 0 && (second_row as usize) < layout.n_rows;
        for i in 0..n {
            let k_in = inner_row * n + i;
            let k_edge = edge_row * n + i;
            let drop = if second_order {
                let k2 = second_row as usize * n + i;
                2.0 * p[k_in] - 0.5 * p[k2] - 1.5 * p[k_edge]
            } else {
                p[k_in] - p[k_edge]
            };
            let conductance = cols[i].h.powi(3) * rda / (12.0 * mu[k_edge] * layout.dz);
            side_flow += conductance * drop;
        }
    }
    side_flow *= mult;

    let supply_flow = if matches!(problem.supply, super::Supply::CircumferentialGroove { .. }) {
        // Flow into the land at the groove edge: second-order one-sided gradient, as at the
        // bearing edges.
        (0..n)
            .map(|i| {
                let conductance = cols[i].h.powi(3) * rda / (12.0 * mu[i] * layout.dz);
                conductance * (1.5 * p[i] - 2.0 * p[n + i] + 0.5 * p[2 * n + i])
            })
            .sum::<f64>()
    } else {
        // Net outflow of the supply nodes' control volumes.
        let mut total = 0.0;
        for k in (0..layout.len()).filter(|&k| layout.supply[k]) {
            let (j, i) = (k / n, k % n);
            let width = layout.row_width[j];
            let iw = if i == 0 { n - 1 } else { i - 1 };
            let (kw, ke) = (j * n + iw, j * n + if i == n - 1 { 0 } else { i + 1 });
            let east =
                u * width * cols[i].h_east * (if u >= 0.0 { fill[k] } else { fill[ke] }) - faces[k][0] * (p[ke] - p[k]);
            let west = u * width * cols[iw].h_east * (if u >= 0.0 { fill[kw] } else { fill[k] })
                - faces[kw][0] * (p[k] - p[kw]);
            let mut out = match work.history_dt {
                // Transient: the squeeze at a fixed housing angle and the change of content.
                Some(dt) => {
                    east - west
                        + rda * width * (work.squeeze[i] * fill[k] + cols[i].h * (fill[k] - work.fill_old[k]) / dt)
                }
                None => east - west + state.eccentricity_rate * rda * width * cols[i].cos_alpha * fill[k],
            };
            if j + 1 < layout.n_rows {
                out += faces[k][1] * (p[k] - p[k + n]);
            }
            if j > 0 {
                out += faces[k - n][1] * (p[k] - p[k - n]);
            }
            total += out;
        }
        total
    } * mult;

    let peak = peak_pressure(layout, work);
    let effective_speed = u.abs() / (PI * radius);
    let sommerfeld = loaded.then(|| {
        let mean_pressure = load / (g.length * 2.0 * radius);
        (radius / g.radial_clearance).powi(2) * problem.lubricant.viscosity * effective_speed / mean_pressure
    });
    FilmSolution {
        state: *state,
        geometry: g,
        viscosity: problem.lubricant.viscosity,
        force,
        force_line_of_centres: [f_r, f_t],
        load_capacity: load,
        attitude_deg,
        peak,
        min_film_thickness: g.radial_clearance * (1.0 - state.eccentricity_ratio),
        min_film_angle: wrap_angle(psi),
        journal_torque,
        housing_torque,
        journal_torque_fractional,
        housing_torque_fractional,
        friction_torque,
        friction_torque_fractional,
        friction_coefficient,
        friction_coefficient_fractional,
        power_loss,
        power_loss_fractional,
        inlet_flow,
        side_flow,
        supply_flow,
        sommerfeld,
        effective_speed,
        mean_surface_velocity: u,
        convergence,
        field: work.field(layout),
    }
}

/// Vertex offset and value increment of the parabola through `(-1, a), (0, b), (1, c)`.
fn parabola_vertex(a: f64, b: f64, c: f64) -> (f64, f64) {
    let curvature = a - 2.0 * b + c;
    if curvature < 0.0 {
        let offset = (0.5 * (a - c) / curvature).clamp(-0.5, 0.5);
        (offset, -0.25 * (a - c) * offset)
    } else {
        (0.0, 0.0)
    }
}

fn peak_pressure(layout: &Layout, work: &Work) -> PeakPressure {
    let n = layout.n_theta;
    let p = &work.p;
    let mut best = 0;
    for k in 1..p.len() {
        if p[k] > p[best] {
            best = k;
        }
    }
    let (j, i) = (best / n, best % n);
    let mut value = p[best];
    let (mut d_theta, mut z) = (0.0, layout.row_z[j]);
    if layout.fixed[best].is_none() {
        let kw = j * n + if i == 0 { n - 1 } else { i - 1 };
        let ke = j * n + if i == n - 1 { 0 } else { i + 1 };
        let (offset, increment) = parabola_vertex(p[kw], p[best], p[ke]);
        d_theta = offset * layout.d_alpha;
        value += increment;
        if !(j == 0 && layout.mirror_row) && j > 0 && j + 1 < layout.n_rows {
            let (offset, increment) = parabola_vertex(p[best - n], p[best], p[best + n]);
            z += offset * layout.dz;
            value += increment;
        }
    }
    let housing_angle = wrap_angle(work.first_column_angle + i as f64 * layout.d_alpha + d_theta);
    let angle_from_max_film = (work.cols[i].alpha + d_theta).rem_euclid(std::f64::consts::TAU);
    PeakPressure { pressure: value, housing_angle, angle_from_max_film, axial_position: z.abs() }
}
