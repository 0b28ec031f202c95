//! Piston secondary motion in its skirt clearance (001 ch 5.3.1, 002 ch 3.3): the lateral
//! displacement and tilt of the piston, the films of its two skirt pads
//! ([`crate::skirt_film`]), their Greenwood-Tripp asperity contact, and the skirt's
//! friction.
//!
//! # Degrees of freedom and geometry
//!
//! The piston is rigid. Its states are the lateral eccentricities `e_t`, `e_b` of the piston
//! axis from the bore axis at the top and at the bottom edge of the skirt, positive along `+x`
//! of the cylinder frame (the side the piston is pressed against when the liner pushes it with
//! a negative `side_thrust`: with the crank turning counterclockwise seen from the front, the
//! major thrust side in the expansion stroke). At depth `zeta` below the top edge of the skirt
//! the axis is displaced by `e(zeta) = e_t N_t + e_b N_b`, `N_t = 1 - zeta/L`, `N_b = zeta/L`,
//! and the tilt is `(e_t - e_b)/L` (positive when the top leans to `+x`). The pin axis lies
//! `top_above_pin` below the top edge (`zeta_pin`) and `pin_offset` from the piston axis towards
//! `+x` (the same `pin_offset` as the con-rod's).
//!
//! Each pad (`side = +1` on `+x`, `-1` on `-x`) spans `theta in [-theta_p, theta_p]` about its
//! thrust axis. Its gap is `h = c + s(zeta) + (delta/4)(1 - cos 2 theta) - side e(zeta) cos theta`
//! with `c` the nominal radial clearance, `s` the axial (barrel) profile and `delta` the
//! diametral ovality (the skirt narrower across the pin by `delta`; 001 fig 8.11), so that
//! `dh/dt = -side (de/dt) cos theta`.
//!
//! # Equations of motion (001 ch 5.3.1)
//!
//! The force and moment balance of the piston is written as the two generalised forces
//! `Q_a = sum F . d(position)/d e_a` (virtual work; `a` in `t, b`), which is the lateral force
//! balance and the moment balance about the pin together: `Q_film + Q_contact + Q_friction +
//! Q_applied - M e'' = 0`. The applied loads are the pin's lateral force on the piston
//! (`-side_thrust` of the con-rod, acting at the pin) and the axial forces that act on the
//! piston axis, `pin_offset` from the pin: the gas force, the rings' friction and the
//! piston's axial inertia `-m_p a` (its centre of gravity on the axis). The skirt's friction
//! acts at the skirt surface and contributes its moment. `M` is the mass matrix of the lateral
//! motion: the piston mass at its centre of gravity (`cg_above_pin`), the pin mass at the pin
//! and the piston's moment of inertia about its centre of gravity, `M_ab = m_p N_a N_b (zeta_cg)
//! + m_pin N_a N_b (zeta_pin) + I dpsi/de_a dpsi/de_b` with `psi = -(e_t - e_b)/L`. With all
//! three at zero this is 001's quasi-static balance (`M_p d^2 phi/dt^2 ~ 0`).
//!
//! # Time stepping
//!
//! The squeeze films make the motion stiff (and asperity contact stiffer), so the states are
//! advanced by backward Euler: [`Skirt::implicit_step`] finds `e_{n+1}` with the balance
//! satisfied at `e_{n+1}`, `e' = (e_{n+1} - e_n)/dt`, `e'' = (e' - e'_n)/dt` by Newton's method
//! on the 2x2 system. Its Jacobian is `D/dt + K_c - M/dt^2`: the squeeze damping
//! `D = dQ_film/de'` from the films' fixed-active-set responses (exact for a fixed cavitation
//! zone), the contact stiffness from the Greenwood-Tripp slope, the inertia; the change of the
//! wedge forces with position at fixed rate is left out of the Jacobian (it is smaller by the
//! factor `U dt / L`, so the iteration still converges fast), not out of the residual.
//!
//! # Friction
//!
//! The axial force on the piston is the film shear of both pads
//! ([`PadFilm::shear_stress`](crate::skirt_film::PadFilm::shear_stress)) plus
//! `C_f p_c` of the asperity contact opposing the sliding (002 eq 5, regularised sign at the
//! dead centres).

use crate::asperity::GreenwoodTripp;
use crate::piston_friction::regularised_sign;
use crate::ring_film::FaceProfile;
use crate::skirt_film::{PadFilm, PadGrid, PadRoughness};

/// Geometry of the skirt in the bore.
#[derive(Clone, Debug)]
pub struct SkirtGeometry {
    /// Bore radius, m.
    pub radius: f64,
    /// Axial length of the skirt `L`, m.
    pub length: f64,
    /// Nominal radial clearance `c` at the thrust axis and the profile's lowest point, m.
    pub clearance: f64,
    /// Axial profile `s(zeta)` over `[0, L]`, heights above its lowest point.
    pub profile: FaceProfile,
    /// Diametral ovality `delta`, m.
    pub ovality: f64,
    /// Distance of the pin axis below the top edge of the skirt, `zeta_pin`, m.
    pub top_above_pin: f64,
    /// Lateral offset of the pin from the piston axis towards `+x`, m.
    pub pin_offset: f64,
    /// Half arcs of the `+x` and `-x` pads, rad.
    pub half_arcs: [f64; 2],
}

/// Inertia of the piston's lateral motion.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PistonBody {
    /// Piston mass without the pin, kg.
    pub piston_mass: f64,
    /// Pin mass, kg.
    pub pin_mass: f64,
    /// Moment of inertia of the piston about its centre of gravity and the pin's direction,
    /// kg.m2.
    pub inertia: f64,
    /// Height of the piston's centre of gravity above the pin axis, m.
    pub cg_above_pin: f64,
}

/// Surfaces and friction of the skirt-liner contact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SkirtSurfaces {
    /// Greenwood-Tripp contact of skirt and liner.
    pub contact: GreenwoodTripp,
    /// Shear flow weight of the average Reynolds equation (liner moving).
    pub shear_weight: f64,
    /// Boundary friction coefficient `C_f`.
    pub boundary_friction: f64,
    /// Velocity scale of the regularised sign of the asperity friction, m/s.
    pub regularisation_velocity: f64,
}

/// Loads on the piston at one instant (inputs of the balance).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SkirtLoads {
    /// x-force of the liner on the piston that the mechanism requires (the con-rod's
    /// `side_thrust`); the pin pushes the piston with its negative, N.
    pub side_thrust: f64,
    /// Gas force on the crown, positive pushing the piston towards the crank, N.
    pub gas_force: f64,
    /// Axial acceleration of the piston (+y), m/s2.
    pub axial_acceleration: f64,
    /// Axial friction force of the rings on the piston (+y), N.
    pub ring_friction: f64,
}

/// The skirt's films, contact and friction at one state.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SkirtEvaluation {
    /// Generalised forces of the film pressure, N.
    pub film: [f64; 2],
    /// Generalised forces of the asperity contact, N.
    pub contact: [f64; 2],
    /// `dQ_contact / de`, N/m.
    pub contact_stiffness: [[f64; 2]; 2],
    /// Generalised forces of the axial friction (its moment), N.
    pub friction_moment: [f64; 2],
    /// Film shear force on the piston along +y, N.
    pub hydrodynamic_friction: f64,
    /// Asperity friction force on the piston along +y, N.
    pub asperity_friction: f64,
    /// Total asperity contact (normal) force of both pads, N.
    pub contact_load: f64,
    /// Least nominal gap over both pads, m.
    pub min_film: f64,
    /// Squeeze damping `dQ_film/de'`, N.s/m (when asked for).
    pub damping: [[f64; 2]; 2],
}

/// Result of one implicit step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SkirtStep {
    /// Eccentricities at the end of the step, m.
    pub eccentricity: [f64; 2],
    /// Their rates, m/s.
    pub rate: [f64; 2],
    /// Newton iterations.
    pub iterations: usize,
    /// Whether the balance converged to the tolerance.
    pub converged: bool,
}

/// The skirt of one piston with its film workspaces.
#[derive(Clone, Debug)]
pub struct Skirt {
    /// Geometry.
    pub geometry: SkirtGeometry,
    /// Lateral inertia.
    pub body: PistonBody,
    /// Surfaces.
    pub surfaces: SkirtSurfaces,
    films: [PadFilm; 2],
    /// Axial profile heights at the half steps `k` (`zeta = k dzeta/2`).
    profile_heights: Vec<f64>,
    /// `cos theta` and ovality term at the circumferential nodes, per pad.
    cosines: [Vec<f64>; 2],
    ovality_terms: [Vec<f64>; 2],
    field: Vec<f64>,
}

const SIDES: [f64; 2] = [1.0, -1.0];

impl Skirt {
    /// A skirt with `axial_intervals` x `circumferential_intervals` grid intervals on each half
    /// pad.
    pub fn new(
        geometry: SkirtGeometry,
        body: PistonBody,
        surfaces: SkirtSurfaces,
        axial_intervals: usize,
        circumferential_intervals: usize,
    ) -> Skirt {
        let films = [0, 1].map(|p| {
            PadFilm::new(PadGrid {
                length: geometry.length,
                half_width: geometry.radius * geometry.half_arcs[p],
                axial_intervals,
                circumferential_intervals,
            })
        });
        let dz = geometry.length / axial_intervals as f64;
        let profile_heights =
            (0..=2 * axial_intervals).map(|k| geometry.profile.height(0.5 * dz * k as f64, geometry.length)).collect();
        let cosines = [0, 1].map(|p| {
            (0..=circumferential_intervals)
                .map(|j| (geometry.half_arcs[p] * j as f64 / circumferential_intervals as f64).cos())
                .collect::<Vec<f64>>()
        });
        let ovality_terms = [0, 1].map(|p| {
            (0..=circumferential_intervals)
                .map(|j| {
                    let theta = geometry.half_arcs[p] * j as f64 / circumferential_intervals as f64;
                    0.25 * geometry.ovality * (1.0 - (2.0 * theta).cos())
                })
                .collect::<Vec<f64>>()
        });
        Skirt { geometry, body, surfaces, films, profile_heights, cosines, ovality_terms, field: Vec::new() }
    }

    /// Grid nodes of both half pads.
    pub fn nodes(&self) -> usize {
        self.films.iter().map(|f| f.grid().nodes()).sum()
    }

    fn shape(&self, zeta: f64) -> [f64; 2] {
        let x = zeta / self.geometry.length;
        [1.0 - x, x]
    }

    /// Generalised forces of the applied loads, N.
    pub fn applied(&self, loads: &SkirtLoads) -> [f64; 2] {
        let g = &self.geometry;
        let pin = self.shape(g.top_above_pin);
        // Axial forces on the piston axis, at x = -pin_offset from the pin; virtual axial
        // displacement x_rel psi with dpsi/de = (-1/L, 1/L).
        let axial = -loads.gas_force + loads.ring_friction - self.body.piston_mass * loads.axial_acceleration;
        let moment_arm = -g.pin_offset;
        [
            -loads.side_thrust * pin[0] - axial * moment_arm / g.length,
            -loads.side_thrust * pin[1] + axial * moment_arm / g.length,
        ]
    }

    /// Mass matrix of the lateral motion, kg.
    pub fn mass_matrix(&self) -> [[f64; 2]; 2] {
        let g = &self.geometry;
        let cg = self.shape(g.top_above_pin - self.body.cg_above_pin);
        let pin = self.shape(g.top_above_pin);
        let rot = self.body.inertia / (g.length * g.length);
        let mut m = [[0.0; 2]; 2];
        for a in 0..2 {
            for b in 0..2 {
                let sign = if a == b { 1.0 } else { -1.0 };
                m[a][b] = self.body.piston_mass * cg[a] * cg[b] + self.body.pin_mass * pin[a] * pin[b] + sign * rot;
            }
        }
        m
    }

    /// Films, contact and friction at eccentricities `e`, rates `rate`, sliding speed `speed`
    /// (the piston velocity) and viscosity; with `damping`, also `dQ_film/de'`.
    pub fn evaluate(
        &mut self,
        e: [f64; 2],
        rate: [f64; 2],
        speed: f64,
        viscosity: f64,
        damping: bool,
    ) -> Result<SkirtEvaluation, String> {
        let mut out = SkirtEvaluation { min_film: f64::INFINITY, ..SkirtEvaluation::default() };
        let c = self.geometry.clearance;
        let length = self.geometry.length;
        let radius = self.geometry.radius;
        let pin_offset = self.geometry.pin_offset;
        let sigma = self.surfaces.contact.sigma;
        let roughness = PadRoughness { sigma, shear_weight: self.surfaces.shear_weight };
        let direction = regularised_sign(speed, self.surfaces.regularisation_velocity);
        for (p, side) in SIDES.into_iter().enumerate() {
            let grid = *self.films[p].grid();
            let nz = grid.axial_intervals;
            let dz_half = 0.5 * grid.dzeta() / length;
            let cosines = &self.cosines[p];
            let ovality = &self.ovality_terms[p];
            let heights = &self.profile_heights;
            let gap = |k: usize, j: usize| {
                let x = dz_half * k as f64;
                let ecc = e[0] * (1.0 - x) + e[1] * x;
                c + heights[k] + ovality[j] - side * ecc * cosines[j]
            };
            let film = &mut self.films[p];
            film.set_film(gap, viscosity, Some(roughness));
            let zfrac = |i: usize| i as f64 / nz as f64;
            film.solve(speed, |i, j| {
                let x = zfrac(i);
                -side * (rate[0] * (1.0 - x) + rate[1] * x) * cosines[j]
            })
            .map_err(|e| e.message)?;
            for a in 0..2 {
                let shape = |i: usize| if a == 0 { 1.0 - zfrac(i) } else { zfrac(i) };
                out.film[a] += 2.0 * film.integrate_pressure(|i, j| -side * cosines[j] * shape(i));
            }
            let contact = &self.surfaces.contact;
            for i in 0..=nz {
                let n = [1.0 - zfrac(i), zfrac(i)];
                for j in 0..=grid.circumferential_intervals {
                    let w = 2.0 * grid.weight(i, j);
                    let h = film.gap(i, j);
                    out.min_film = out.min_film.min(h);
                    let cos = cosines[j];
                    let tau = film.shear_stress(i, j, speed);
                    let mut f_y = -tau * w;
                    out.hydrodynamic_friction += f_y;
                    if h < 6.0 * sigma {
                        let pc = contact.contact_pressure(h);
                        let slope = contact.contact_pressure_slope(h);
                        out.contact_load += pc * w;
                        let asperity = -direction * self.surfaces.boundary_friction * pc * w;
                        out.asperity_friction += asperity;
                        f_y += asperity;
                        for a in 0..2 {
                            out.contact[a] += -side * pc * cos * w * n[a];
                            for b in 0..2 {
                                out.contact_stiffness[a][b] += slope * cos * cos * n[a] * n[b] * w;
                            }
                        }
                    }
                    let x_rel = side * radius * cos - pin_offset;
                    out.friction_moment[0] -= f_y * x_rel / length;
                    out.friction_moment[1] += f_y * x_rel / length;
                }
            }
            if damping {
                for b in 0..2 {
                    let mut field = std::mem::take(&mut self.field);
                    let film = &mut self.films[p];
                    film.fixed_set_response(
                        |i, j| {
                            let x = zfrac(i);
                            -side * (if b == 0 { 1.0 - x } else { x }) * cosines[j]
                        },
                        &mut field,
                    );
                    for i in 1..nz {
                        let n = [1.0 - zfrac(i), zfrac(i)];
                        for j in 0..grid.circumferential_intervals {
                            let v = field[grid.node(i, j)];
                            if v != 0.0 {
                                let w = 2.0 * grid.weight(i, j);
                                for a in 0..2 {
                                    out.damping[a][b] += -side * cosines[j] * n[a] * v * w;
                                }
                            }
                        }
                    }
                    self.field = field;
                }
            }
        }
        Ok(out)
    }

    /// Residual of the balance at the end of a step: `Q_film + Q_contact + Q_friction +
    /// Q_applied - M e''`.
    fn residual(&self, ev: &SkirtEvaluation, applied: &[f64; 2], mass: &[[f64; 2]; 2], acc: &[f64; 2]) -> [f64; 2] {
        let mut g = [0.0; 2];
        for a in 0..2 {
            g[a] = ev.film[a] + ev.contact[a] + ev.friction_moment[a] + applied[a]
                - (mass[a][0] * acc[0] + mass[a][1] * acc[1]);
        }
        g
    }

    /// Advance the eccentricities `e_n` (rates `rate_n`) over `dt` by backward Euler under the
    /// loads and speed at the end of the step (see the module doc). `tolerance` is the
    /// eccentricity change at which Newton stops, m.
    pub fn implicit_step(
        &mut self,
        e_n: [f64; 2],
        rate_n: [f64; 2],
        dt: f64,
        speed: f64,
        viscosity: f64,
        loads: &SkirtLoads,
        tolerance: f64,
        max_iterations: usize,
    ) -> Result<SkirtStep, String> {
        let applied = self.applied(loads);
        let mass = self.mass_matrix();
        let c = self.geometry.clearance;
        // Start from the last rate, held within the clearance band.
        let mut q = [0, 1].map(|a| (e_n[a] + rate_n[a] * dt).clamp(-2.0 * c, 2.0 * c));
        let mut converged = false;
        let mut iterations = 0;
        let mut last_norm = f64::INFINITY;
        let mut step_limit = 0.25 * c;
        for _ in 0..max_iterations {
            iterations += 1;
            let rate = [0, 1].map(|a| (q[a] - e_n[a]) / dt);
            let acc = [0, 1].map(|a| (rate[a] - rate_n[a]) / dt);
            let ev = self.evaluate(q, rate, speed, viscosity, true)?;
            let g = self.residual(&ev, &applied, &mass, &acc);
            let mut j = [[0.0; 2]; 2];
            for a in 0..2 {
                for b in 0..2 {
                    j[a][b] = ev.damping[a][b] / dt + ev.contact_stiffness[a][b] - mass[a][b] / (dt * dt);
                }
            }
            // A film cavitated everywhere and out of contact has no stiffness: keep a small
            // one so the step stays defined.
            let scale = j[0][0].abs().max(j[1][1].abs()).max(1.0);
            let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
            if det.abs() < 1e-12 * scale * scale {
                j[0][0] -= 1e-6 * scale;
                j[1][1] -= 1e-6 * scale;
            }
            let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
            let mut delta = [-(j[1][1] * g[0] - j[0][1] * g[1]) / det, -(-j[1][0] * g[0] + j[0][0] * g[1]) / det];
            if !(delta[0].is_finite() && delta[1].is_finite()) {
                return Err(format!("skirt balance: non-finite Newton step at e = {q:?}, residual {g:?}"));
            }
            let norm = g[0].hypot(g[1]);
            if norm > last_norm {
                step_limit *= 0.5;
            }
            last_norm = norm;
            let size = delta[0].abs().max(delta[1].abs());
            if size > step_limit {
                delta = delta.map(|d| d * step_limit / size);
            }
            q[0] += delta[0];
            q[1] += delta[1];
            if size <= tolerance {
                converged = true;
                break;
            }
        }
        let rate = [0, 1].map(|a| (q[a] - e_n[a]) / dt);
        Ok(SkirtStep { eccentricity: q, rate, iterations, converged })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs().max(1e-300)
    }

    fn skirt(body: PistonBody, profile: FaceProfile) -> Skirt {
        let contact = GreenwoodTripp::from_roughness_parameters(0.8e-6, 0.06, 0.004, 1.3e11).unwrap();
        Skirt::new(
            SkirtGeometry {
                radius: 0.0655,
                length: 0.055,
                clearance: 20e-6,
                profile,
                ovality: 0.0,
                top_above_pin: 0.021,
                pin_offset: 0.0,
                half_arcs: [std::f64::consts::FRAC_PI_4; 2],
            },
            body,
            SkirtSurfaces { contact, shear_weight: 0.6, boundary_friction: 0.1, regularisation_velocity: 0.01 },
            16,
            6,
        )
    }

    /// The applied generalised forces are the lateral force and the moment about the pin:
    /// `Q_t + Q_b = F_x`, and `Q` of an axial force at the offset axis is its moment over L.
    #[test]
    fn applied_loads_are_force_and_moment() {
        let mut s = skirt(PistonBody::default(), FaceProfile::Flat);
        s.geometry.pin_offset = 1e-3;
        let q = s.applied(&SkirtLoads { side_thrust: -2000.0, ..SkirtLoads::default() });
        assert!(rel(q[0] + q[1], 2000.0) < 1e-12);
        // The pin force acts at zeta_pin: moment about the skirt top sum Q_b L = F zeta_pin.
        assert!(rel(q[1] * 0.055, 2000.0 * 0.021) < 1e-12);
        let q = s.applied(&SkirtLoads { gas_force: 1e5, ..SkirtLoads::default() });
        assert!((q[0] + q[1]).abs() < 1e-9);
        // Gas pushes down at x = -offset from the pin: moment about z = (-e)(-F) = +e F, which
        // rotates the top towards -x: Q_t < 0.
        assert!(q[0] < 0.0 && rel(q[1] * 0.055, 1e5 * 1e-3) < 1e-12);
    }

    /// The squeeze damping of a centred, parallel skirt matches a finite difference of the film
    /// force in the rate, and a piston pushed sideways with no sliding moves towards the wall
    /// until contact and the film carry the load.
    #[test]
    fn squeeze_damping_and_settling_under_a_side_load() {
        let mut s = skirt(PistonBody::default(), FaceProfile::Flat);
        let mu = 0.01;
        let rate = [1e-4, 1e-4];
        let ev = s.evaluate([0.0; 2], rate, 0.0, mu, true).unwrap();
        let ev2 = s.evaluate([0.0; 2], [2e-4, 1e-4], 0.0, mu, false).unwrap();
        let fd = (ev2.film[0] - ev.film[0]) / 1e-4;
        assert!(rel(ev.damping[0][0], fd) < 1e-9, "{} vs {fd}", ev.damping[0][0]);
        assert!(ev.damping[0][0] < 0.0);
        let loads = SkirtLoads { side_thrust: -3000.0, ..SkirtLoads::default() };
        // Short steps: the squeeze film carries the load while the piston approaches.
        let (mut e, mut r) = ([0.0; 2], [0.0; 2]);
        for _ in 0..20 {
            let step = s.implicit_step(e, r, 1e-4, 0.0, mu, &loads, 1e-11, 60).unwrap();
            assert!(step.converged && step.eccentricity[0] > e[0], "{step:?}");
            e = step.eccentricity;
            r = step.rate;
        }
        let ev = s.evaluate(e, r, 0.0, mu, false).unwrap();
        assert!(rel(-(ev.film[0] + ev.film[1]), 3000.0) < 1e-3 && ev.contact_load == 0.0, "{ev:?}");
        // Long steps (backward Euler is L-stable): the squeeze dies out and the asperities
        // carry the load at rest.
        for _ in 0..100 {
            let step = s.implicit_step(e, r, 0.2, 0.0, mu, &loads, 1e-11, 60).unwrap();
            assert!(step.converged, "{step:?}");
            e = step.eccentricity;
            r = step.rate;
        }
        let ev = s.evaluate(e, r, 0.0, mu, false).unwrap();
        let lateral = ev.film[0] + ev.film[1] + ev.contact[0] + ev.contact[1];
        assert!(rel(-lateral, 3000.0) < 1e-3, "{lateral}");
        // Settled into contact: the gap is a few sigma.
        assert!(ev.contact_load > 0.0 && ev.min_film < 4.0 * 0.8e-6, "{ev:?}");
    }
}
