//! The grid of the unwrapped film (rows along `z`, columns along `theta`), its supply and edge
//! nodes, and the assembly of the finite-volume coefficients for one journal state.

use std::f64::consts::{PI, TAU};

use super::{BearingProblem, JournalState, ReynoldsError, Supply};

/// Finite-volume coefficients of one node as the sweeps use them (one cache line), divided by
/// the diagonal `a_p = gw + ge + gs + gn` so a Gauss-Seidel update is a dot product. A fixed
/// (Dirichlet) node is an identity row: no conductances, `source` its pressure.
///
/// Free node equation (mass balance, `fill` the fill fraction), before the division:
/// `a_p p = gw p_W + ge p_E + gs p_S + gn p_N + c_up fill_up - c_theta fill`, and
/// `source = c_up - c_theta` is the full-film right-hand side.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Node {
    pub gw: f64,
    pub ge: f64,
    pub gs: f64,
    pub gn: f64,
    pub source: f64,
    /// `1 / c_theta`, the inverse of the coefficient of the node's own fill (Couette outflow of
    /// a full cell plus its squeeze term); 0 when that is not positive (the node cannot
    /// cavitate).
    pub inv_c_theta: f64,
    /// Couette inflow of a full upstream neighbour: coefficient of the upstream fill.
    pub c_up: f64,
    /// The diagonal the other coefficients are divided by (1 for a fixed node).
    pub a_p: f64,
}

impl Node {
    fn normalised(gw: f64, ge: f64, gs: f64, gn: f64, c_theta: f64, c_up: f64) -> Node {
        let a_p = gw + ge + gs + gn;
        let inv = 1.0 / a_p;
        Node {
            gw: gw * inv,
            ge: ge * inv,
            gs: gs * inv,
            gn: gn * inv,
            source: (c_up - c_theta) * inv,
            inv_c_theta: if c_theta > 0.0 { a_p / c_theta } else { 0.0 },
            c_up: c_up * inv,
            a_p,
        }
    }
}

/// Per-column film geometry for one journal state.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Column {
    /// Angle from the maximum-film line, rad.
    pub alpha: f64,
    /// Housing angle, cos and sin.
    pub cos_theta: f64,
    pub sin_theta: f64,
    pub cos_alpha: f64,
    pub sin_alpha: f64,
    /// Film thickness at the node and at its east face (`alpha + d_alpha/2`), m.
    pub h: f64,
    pub h_east: f64,
    pub inv_h: f64,
}

/// The grid: independent of the journal state.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Layout {
    pub n_theta: usize,
    pub n_rows: usize,
    pub d_alpha: f64,
    /// Spacing between rows, m.
    pub dz: f64,
    /// Axial position of each row from the mid-plane, m.
    pub row_z: Vec<f64>,
    /// Axial width of each row's control volume, m.
    pub row_width: Vec<f64>,
    /// Rows that are iterated (the others are fixed edges or a groove edge).
    pub free_rows: std::ops::Range<usize>,
    /// Row 0 is a free mirror row (half control volume, no south neighbour).
    pub mirror_row: bool,
    /// The rows cover one half (mirror or one land): integrals are doubled.
    pub mirrored: bool,
    /// 2 when mirrored, else 1.
    pub multiplier: f64,
    /// The grid turns with the line of centres (column 0 on the maximum-film line).
    pub aligned: bool,
    /// Fixed pressure of each node, if any.
    pub fixed: Vec<Option<f64>>,
    /// Nodes whose net outflow is the supply flow (hole, supply line, groove edge).
    pub supply: Vec<bool>,
    /// Column 0 is a supply line (maximum-film line supply).
    pub supply_line: bool,
    /// Edges for the side flow: (fixed edge row, adjacent row).
    pub edges: Vec<(usize, usize)>,
    /// `(cos, sin)` of `i d_alpha` and of `(i + 1/2) d_alpha` for every column.
    pub column_trig: Vec<[(f64, f64); 2]>,
}

impl Layout {
    pub fn new(problem: &BearingProblem) -> Result<Layout, ReynoldsError> {
        let g = &problem.geometry;
        let grid = &problem.grid;
        let n = grid.n_theta;
        let half = grid.n_z / 2;
        let edge = problem.edge_pressure;
        let symmetric = match problem.supply {
            Supply::Hole(hole) => hole.axial_position == 0.0,
            _ => true,
        };
        let mut row_fixed: Vec<Option<f64>>;
        let row_z: Vec<f64>;
        let dz;
        let (mirror_row, mirrored);
        let edges;
        match problem.supply {
            Supply::CircumferentialGroove { width, pressure } => {
                if grid.n_z < 4 {
                    return Err(ReynoldsError::InvalidInput(format!(
                        "a grooved bearing needs n_z >= 4 (two intervals per land), got {}",
                        grid.n_z
                    )));
                }
                dz = (g.length - width) / grid.n_z as f64;
                row_z = (0..=half).map(|j| 0.5 * width + j as f64 * dz).collect();
                row_fixed = vec![None; half + 1];
                row_fixed[0] = Some(pressure);
                row_fixed[half] = Some(edge);
                mirror_row = false;
                mirrored = true;
                edges = vec![(half, half - 1)];
            }
            _ if grid.use_symmetry && symmetric => {
                dz = g.length / grid.n_z as f64;
                row_z = (0..=half).map(|j| j as f64 * dz).collect();
                row_fixed = vec![None; half + 1];
                row_fixed[half] = Some(edge);
                mirror_row = true;
                mirrored = true;
                edges = vec![(half, half - 1)];
            }
            _ => {
                dz = g.length / grid.n_z as f64;
                row_z = (0..=grid.n_z).map(|j| -0.5 * g.length + j as f64 * dz).collect();
                row_fixed = vec![None; grid.n_z + 1];
                row_fixed[0] = Some(edge);
                row_fixed[grid.n_z] = Some(edge);
                mirror_row = false;
                mirrored = false;
                edges = vec![(0, 1), (grid.n_z, grid.n_z - 1)];
            }
        }
        let n_rows = row_z.len();
        let row_width: Vec<f64> = (0..n_rows).map(|j| if j == 0 || j == n_rows - 1 { 0.5 * dz } else { dz }).collect();
        let first_free = if row_fixed[0].is_some() { 1 } else { 0 };
        let free_rows = first_free..n_rows - 1;
        let aligned = !matches!(problem.supply, Supply::Hole(_));
        let d_alpha = TAU / n as f64;

        let mut fixed: Vec<Option<f64>> = Vec::with_capacity(n * n_rows);
        let mut supply = vec![false; n * n_rows];
        for (j, rf) in row_fixed.iter().enumerate() {
            for i in 0..n {
                fixed.push(*rf);
                if rf.is_some() && j == 0 && matches!(problem.supply, Supply::CircumferentialGroove { .. }) {
                    supply[i] = true;
                }
            }
        }
        let mut supply_line = false;
        match problem.supply {
            Supply::MaxFilmLine { pressure } => {
                supply_line = true;
                for j in 0..n_rows {
                    if row_fixed[j].is_none() {
                        fixed[j * n] = Some(pressure);
                    }
                    // The edge nodes of the line count in its balance: their half cells carry
                    // the Couette flow entering the edge strips.
                    supply[j * n] = true;
                }
            }
            Supply::Hole(hole) => {
                let radius2 = (0.5 * hole.diameter).powi(2);
                let mut inside = 0;
                let mut nearest = (f64::INFINITY, 0usize);
                for j in free_rows.clone() {
                    for i in 0..n {
                        let dtheta = wrap_angle(i as f64 * d_alpha - hole.angle);
                        let dx = g.radius * dtheta;
                        let dzh = row_z[j] - hole.axial_position;
                        let d2 = dx * dx + dzh * dzh;
                        let k = j * n + i;
                        if d2 <= radius2 {
                            fixed[k] = Some(hole.pressure);
                            supply[k] = true;
                            inside += 1;
                        }
                        if d2 < nearest.0 {
                            nearest = (d2, k);
                        }
                    }
                }
                if inside == 0 {
                    fixed[nearest.1] = Some(hole.pressure);
                    supply[nearest.1] = true;
                }
            }
            _ => {}
        }
        Ok(Layout {
            n_theta: n,
            n_rows,
            d_alpha,
            dz,
            row_z,
            row_width,
            free_rows,
            mirror_row,
            mirrored,
            multiplier: if mirrored { 2.0 } else { 1.0 },
            aligned,
            fixed,
            supply,
            supply_line,
            edges,
            column_trig: (0..n)
                .map(|i| {
                    let (a, b) = (i as f64 * d_alpha, (i as f64 + 0.5) * d_alpha);
                    [(a.cos(), a.sin()), (b.cos(), b.sin())]
                })
                .collect(),
        })
    }

    pub fn len(&self) -> usize {
        self.n_theta * self.n_rows
    }

    /// Housing angle of column 0 for a line of centres angle: the maximum-film line when the
    /// grid turns with the line of centres, else 0.
    pub fn first_column_angle(&self, line_of_centres_angle: f64) -> f64 {
        if self.aligned {
            wrap_angle(line_of_centres_angle + PI)
        } else {
            0.0
        }
    }
}

/// Wrap an angle into [-pi, pi).
pub(crate) fn wrap_angle(a: f64) -> f64 {
    let w = (a + PI).rem_euclid(TAU) - PI;
    if w.is_finite() {
        w
    } else {
        0.0
    }
}

/// Film geometry of each column for a state.
pub(crate) fn columns(problem: &BearingProblem, layout: &Layout, state: &JournalState, out: &mut Vec<Column>) -> f64 {
    let c = problem.geometry.radial_clearance;
    let eps = state.eccentricity_ratio;
    let theta0 = layout.first_column_angle(state.line_of_centres_angle);
    let theta_max = state.line_of_centres_angle + PI;
    out.clear();
    // Angle addition on the stored column angles: two trigonometric calls per state.
    let (sin_t0, cos_t0) = theta0.sin_cos();
    let (sin_a0, cos_a0) = (theta0 - theta_max).sin_cos();
    for i in 0..layout.n_theta {
        let [(cos_i, sin_i), (cos_f, sin_f)] = layout.column_trig[i];
        let cos_alpha = cos_a0 * cos_i - sin_a0 * sin_i;
        let cos_alpha_east = cos_a0 * cos_f - sin_a0 * sin_f;
        let sin_alpha = sin_a0 * cos_i + cos_a0 * sin_i;
        let h = c * (1.0 + eps * cos_alpha);
        out.push(Column {
            alpha: theta0 - theta_max + i as f64 * layout.d_alpha,
            cos_theta: cos_t0 * cos_i - sin_t0 * sin_i,
            sin_theta: sin_t0 * cos_i + cos_t0 * sin_i,
            cos_alpha,
            sin_alpha,
            h,
            h_east: c * (1.0 + eps * cos_alpha_east),
            inv_h: 1.0 / h,
        });
    }
    theta0
}

/// Viscosity-free face conductances `[east, north]` of every node, `h^3 dz/(12 dx)`: the flux
/// through the face per unit pressure difference, times the face viscosity (0 for the north
/// face of the last row).
pub(crate) fn conductances(radius: f64, layout: &Layout, cols: &[Column], out: &mut Vec<[f64; 2]>) {
    let rda = radius * layout.d_alpha;
    out.clear();
    for j in 0..layout.n_rows {
        let width = layout.row_width[j];
        let has_north = j + 1 < layout.n_rows;
        for col in cols {
            let north = if has_north { col.h.powi(3) * rda / (12.0 * layout.dz) } else { 0.0 };
            out.push([col.h_east.powi(3) * width / (12.0 * rda), north]);
        }
    }
}

/// Face conductances `[east, north]` with the viscosity (the mean of the two nodes').
pub(crate) fn face_conductances(layout: &Layout, hc: &[[f64; 2]], mu: &[f64], constant: bool, out: &mut Vec<[f64; 2]>) {
    let n = layout.n_theta;
    out.clear();
    if constant {
        let inv_mu = 1.0 / mu[0];
        out.extend(hc.iter().map(|c| [c[0] * inv_mu, c[1] * inv_mu]));
        return;
    }
    for j in 0..layout.n_rows {
        for i in 0..n {
            let k = j * n + i;
            let ke = j * n + if i + 1 == n { 0 } else { i + 1 };
            let c = hc[k];
            let north = if c[1] > 0.0 { 2.0 * c[1] / (mu[k] + mu[k + n]) } else { 0.0 };
            out.push([2.0 * c[0] / (mu[k] + mu[ke]), north]);
        }
    }
}

/// The four conductances `(west, east, south, north)` of node `(i, j)`.
#[inline]
pub(crate) fn node_conductances(layout: &Layout, faces: &[[f64; 2]], i: usize, j: usize) -> (f64, f64, f64, f64) {
    let n = layout.n_theta;
    let k = j * n + i;
    let kw = j * n + if i == 0 { n - 1 } else { i - 1 };
    let south = if j > 0 { faces[k - n][1] } else { 0.0 };
    (faces[kw][0], faces[k][0], south, faces[k][1])
}

/// How the film content changes in time at a node, besides the Couette transport.
#[derive(Clone, Copy)]
pub(crate) enum TimeTerms<'a> {
    /// Quasi-steady, in the frame of the line of centres: the squeeze `e_dot cos(alpha)`.
    QuasiSteady {
        /// `de/dt`, m/s.
        eccentricity_rate: f64,
    },
    /// A transient mass-conserving step in the housing frame (module documentation of
    /// [`super`], "Transient fill"): the squeeze `dh/dt` of each column at a fixed housing angle
    /// and the history term `h dA / dt` on the node's own fill, with `h dA fill_old / dt` on
    /// the right-hand side.
    Transient {
        /// `dh/dt` per column, m/s.
        squeeze: &'a [f64],
        /// The fill of the previous step, per node, on this grid.
        fill_old: &'a [f64],
        /// Time step, s.
        dt: f64,
    },
}

/// Assemble the iteration coefficients from the face conductances, the mean surface velocity
/// (relative to the line of centres, or to the housing for a transient step) and the time terms.
pub(crate) fn assemble_nodes(
    radius: f64,
    layout: &Layout,
    cols: &[Column],
    faces: &[[f64; 2]],
    mean_velocity: f64,
    time: TimeTerms<'_>,
    out: &mut Vec<Node>,
) {
    let n = layout.n_theta;
    let rda = radius * layout.d_alpha;
    out.clear();
    for j in 0..layout.n_rows {
        let width = layout.row_width[j];
        for i in 0..n {
            let k = j * n + i;
            if let Some(value) = layout.fixed[k] {
                out.push(Node { source: value, a_p: 1.0, ..Node::default() });
                continue;
            }
            let col = &cols[i];
            let (gw, ge, gs, gn) = node_conductances(layout, faces, i, j);
            let h_west = cols[if i == 0 { n - 1 } else { i - 1 }].h_east;
            let couette_east = mean_velocity * width * col.h_east;
            let couette_west = mean_velocity * width * h_west;
            // The coefficient of the node's own fill beyond the Couette outflow, and the known
            // part of the film content (history) on the right-hand side.
            let (own, history) = match time {
                TimeTerms::QuasiSteady { eccentricity_rate } => (eccentricity_rate * rda * width * col.cos_alpha, None),
                TimeTerms::Transient { squeeze, fill_old, dt } => {
                    let area = rda * width;
                    let storage = col.h * area / dt;
                    (squeeze[i] * area + storage, Some(storage * fill_old[k]))
                }
            };
            let (c_theta, c_up) = if mean_velocity >= 0.0 {
                (couette_east + own, couette_west)
            } else {
                (-couette_west + own, -couette_east)
            };
            let mut node = Node::normalised(gw, ge, gs, gn, c_theta, c_up);
            if let Some(history) = history {
                node.source += history / node.a_p;
            }
            out.push(node);
        }
    }
}

/// Refresh the conductances of free nodes after a viscosity update. Every other coefficient
/// (Couette, squeeze, and a transient step's history term) is kept: they are stored over the
/// diagonal `a_p`, so they are rescaled by the ratio of the old diagonal to the new one.
pub(crate) fn refresh_conductances(layout: &Layout, faces: &[[f64; 2]], nodes: &mut [Node]) {
    let n = layout.n_theta;
    for j in layout.free_rows.clone() {
        for i in 0..n {
            let k = j * n + i;
            if layout.fixed[k].is_some() {
                continue;
            }
            let node = &mut nodes[k];
            let (gw, ge, gs, gn) = node_conductances(layout, faces, i, j);
            let a_p = gw + ge + gs + gn;
            let (inv, scale) = (1.0 / a_p, node.a_p / a_p);
            *node = Node {
                gw: gw * inv,
                ge: ge * inv,
                gs: gs * inv,
                gn: gn * inv,
                source: node.source * scale,
                inv_c_theta: node.inv_c_theta / scale,
                c_up: node.c_up * scale,
                a_p,
            };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reynolds::{BearingGeometry, Speeds};

    /// After a viscosity change, refreshing the conductances gives the nodes a full assembly
    /// with the new face conductances gives, for the quasi-steady and the transient (history
    /// term) coefficients alike.
    #[test]
    fn refreshed_conductances_equal_a_reassembly() {
        let geometry = BearingGeometry { radius: 0.025, length: 0.025, radial_clearance: 25e-6 };
        let problem = BearingProblem::plain(geometry, 0.01);
        let layout = Layout::new(&problem).unwrap();
        let state = JournalState::steady(0.6, 0.3, Speeds { journal: 300.0, housing: 0.0 });
        let mut cols = Vec::new();
        columns(&problem, &layout, &state, &mut cols);
        let mut hc = Vec::new();
        conductances(geometry.radius, &layout, &cols, &mut hc);
        let mu_before = vec![0.01; layout.len()];
        let mu_after: Vec<f64> = (0..layout.len()).map(|k| 0.01 * (1.0 + 0.3 * (k as f64 * 0.7).sin().abs())).collect();
        let (mut faces_before, mut faces_after) = (Vec::new(), Vec::new());
        face_conductances(&layout, &hc, &mu_before, false, &mut faces_before);
        face_conductances(&layout, &hc, &mu_after, false, &mut faces_after);
        let squeeze: Vec<f64> = cols.iter().map(|c| 0.02 * c.cos_alpha).collect();
        let fill_old: Vec<f64> = (0..layout.len()).map(|k| 0.5 + 0.5 * (k as f64).cos()).collect();
        let u = geometry.radius * 150.0;
        type Assembly<'a> = Box<dyn Fn(&[[f64; 2]], &mut Vec<Node>) + 'a>;
        let cases: [Assembly; 2] = [
            Box::new(|faces, out| {
                let time = TimeTerms::QuasiSteady { eccentricity_rate: 0.01 };
                assemble_nodes(geometry.radius, &layout, &cols, faces, u, time, out)
            }),
            Box::new(|faces, out| {
                let time = TimeTerms::Transient { squeeze: &squeeze, fill_old: &fill_old, dt: 1e-4 };
                assemble_nodes(geometry.radius, &layout, &cols, faces, u, time, out)
            }),
        ];
        for assemble in &cases {
            let (mut refreshed, mut reassembled) = (Vec::new(), Vec::new());
            assemble(&faces_before, &mut refreshed);
            refresh_conductances(&layout, &faces_after, &mut refreshed);
            assemble(&faces_after, &mut reassembled);
            for (a, b) in refreshed.iter().zip(&reassembled) {
                for (x, y) in [
                    (a.gw, b.gw),
                    (a.ge, b.ge),
                    (a.gs, b.gs),
                    (a.gn, b.gn),
                    (a.source, b.source),
                    (a.inv_c_theta, b.inv_c_theta),
                    (a.c_up, b.c_up),
                    (a.a_p, b.a_p),
                ] {
                    assert!((x - y).abs() <= 1e-12 * x.abs().max(y.abs()).max(1e-300), "{a:?} vs {b:?}");
                }
            }
        }
    }
}
