//! Exact slider-crank kinematics with piston-pin offset, and the kinetostatics of the
//! mechanism with a two-mass equivalent con-rod (gas, friction and inertia loads on the small
//! end, big end and crank pin, side thrust and crank torque).
//!
//! Frame and signs are those of the tribograph contract: the cylinder frame has `y` along the
//! cylinder axis from the crank centre towards the head and `x` lateral (to the right seen from
//! the front, the crank turning counterclockwise). The crank pin of a throw at angle `th` (from
//! its TDC) is at `r (-sin th, cos th)`; the piston-pin axis moves on the line `x = e` (the pin
//! offset: lateral offset of the piston-pin line from the crank centre, positive towards +x).
//!
//! Geometry (closed forms, no numerical differentiation; any text on the slider crank, e.g.
//! Heywood, *Internal Combustion Engine Fundamentals*, eq 2.5 for the centred case):
//!
//! - `s = e + r sin th` (lateral distance from the crank pin to the pin line),
//!   `c = sqrt(l^2 - s^2) = l cos beta`, `sin beta = s / l`;
//! - pin height `y = r cos th + c`;
//! - TDC height `sqrt((l + r)^2 - e^2)` at `sin th = -e / (l + r)`, BDC height
//!   `sqrt((l - r)^2 - e^2)` at `sin th = e / (l - r)`, `cos th < 0`;
//! - with `w = dth/dt`, `alpha = d2th/dt2`: `ds/dt = r w cos th`,
//!   `d2s/dt2 = r (alpha cos th - w^2 sin th)`, `dc/dt = -s s' / c`,
//!   `d2c/dt2 = -(s'^2 + s s'') / c - s^2 s'^2 / c^3`,
//!   `dbeta/dt = s' / c`, `d2beta/dt2 = s'' / c + s s'^2 / c^3`.
//!
//! For `e = 0` the position below TDC reduces to the textbook
//! `x = r (1 - cos th) + l (1 - sqrt(1 - lambda^2 sin^2 th))`, `lambda = r / l`.

/// The geometry of a slider crank.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SliderCrank {
    /// Crank radius (half the stroke for zero offset), m.
    pub crank_radius: f64,
    /// Con-rod length between the bearing centres, m.
    pub rod_length: f64,
    /// Lateral offset of the piston-pin line from the crank centre, along +x, m.
    pub pin_offset: f64,
}

/// The state of the mechanism at one crank angle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SliderCrankMotion {
    /// Throw angle from the crank's TDC position, rad.
    pub throw_angle: f64,
    /// Crank angular velocity, rad/s.
    pub crank_speed: f64,
    /// Crank angular acceleration, rad/s2.
    pub crank_acceleration: f64,
    /// Height of the piston-pin centre above the crank centre (`y`), m.
    pub pin_height: f64,
    /// Distance of the pin below its TDC position (>= 0), m.
    pub piston_position: f64,
    /// `dy/dt` of the pin (positive towards the head), m/s.
    pub piston_velocity: f64,
    /// `d2y/dt2` of the pin, m/s2.
    pub piston_acceleration: f64,
    /// Rod obliquity `beta`, rad: `sin beta = (e + r sin th) / l`, positive when the small end
    /// lies on the +x side of the big end. The rod's rotation about +z (the crank's sense) is
    /// `-beta`.
    pub rod_angle: f64,
    /// `dbeta/dt`, rad/s.
    pub rod_angle_rate: f64,
    /// `d2beta/dt2`, rad/s2.
    pub rod_angle_acceleration: f64,
    /// Crank-pin centre `r (-sin th, cos th)`, m.
    pub crank_pin: [f64; 2],
    /// Crank-pin velocity, m/s.
    pub crank_pin_velocity: [f64; 2],
    /// Crank-pin acceleration, m/s2.
    pub crank_pin_acceleration: [f64; 2],
}

impl SliderCrank {
    /// Validate and build: `r > 0`, `l > 0`, finite offset and `l > r + |e|` (otherwise the
    /// rod cannot reach the pin line at every angle).
    pub fn new(crank_radius: f64, rod_length: f64, pin_offset: f64) -> Result<Self, String> {
        if !(crank_radius.is_finite() && crank_radius > 0.0) {
            return Err(format!("crank radius must be positive, got {crank_radius}"));
        }
        if !(rod_length.is_finite() && rod_length > 0.0) {
            return Err(format!("rod length must be positive, got {rod_length}"));
        }
        if !pin_offset.is_finite() {
            return Err(format!("pin offset must be finite, got {pin_offset}"));
        }
        if rod_length <= crank_radius + pin_offset.abs() {
            return Err(format!(
                "rod length {rod_length} m must exceed crank radius + |pin offset| = {} m",
                crank_radius + pin_offset.abs()
            ));
        }
        Ok(SliderCrank { crank_radius, rod_length, pin_offset })
    }

    /// The mechanism whose piston travel (TDC to BDC) is `stroke`, for a given rod length and
    /// offset: `r = stroke / 2` for zero offset, else the root of `stroke(r) = stroke`
    /// (monotonic in `r`, found by bisection to machine precision).
    pub fn with_stroke(stroke: f64, rod_length: f64, pin_offset: f64) -> Result<Self, String> {
        if !(stroke.is_finite() && stroke > 0.0) {
            return Err(format!("stroke must be positive, got {stroke}"));
        }
        if pin_offset == 0.0 {
            return Self::new(stroke / 2.0, rod_length, 0.0);
        }
        if !rod_length.is_finite() || !pin_offset.is_finite() {
            return Err(format!("rod length {rod_length} m and pin offset {pin_offset} m must be finite"));
        }
        let e = pin_offset.abs();
        let r_max = rod_length - e;
        if r_max <= 0.0 {
            return Err(format!("rod length {rod_length} m must exceed |pin offset| {e} m"));
        }
        let travel = |r: f64| ((rod_length + r).powi(2) - e * e).sqrt() - ((rod_length - r).powi(2) - e * e).sqrt();
        if stroke >= travel(r_max) {
            return Err(format!(
                "stroke {stroke} m is not reachable with rod length {rod_length} m and pin offset {pin_offset} m"
            ));
        }
        let (mut lo, mut hi) = (0.0_f64, r_max);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            if travel(mid) < stroke {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        Self::new(0.5 * (lo + hi), rod_length, pin_offset)
    }

    /// Crank-to-rod ratio `lambda = r / l`.
    pub fn lambda(&self) -> f64 {
        self.crank_radius / self.rod_length
    }

    /// Pin height at TDC, `sqrt((l + r)^2 - e^2)`.
    pub fn tdc_height(&self) -> f64 {
        let (r, l, e) = (self.crank_radius, self.rod_length, self.pin_offset);
        ((l + r) * (l + r) - e * e).sqrt()
    }

    /// Pin height at BDC, `sqrt((l - r)^2 - e^2)`.
    pub fn bdc_height(&self) -> f64 {
        let (r, l, e) = (self.crank_radius, self.rod_length, self.pin_offset);
        ((l - r) * (l - r) - e * e).sqrt()
    }

    /// Piston travel from TDC to BDC (`2 r` for zero offset, more with offset).
    pub fn stroke(&self) -> f64 {
        self.tdc_height() - self.bdc_height()
    }

    /// Throw angle of the piston's TDC: `-asin(e / (l + r))` (0 for zero offset).
    pub fn tdc_throw_angle(&self) -> f64 {
        -(self.pin_offset / (self.rod_length + self.crank_radius)).asin()
    }

    /// Throw angle of the piston's BDC: `pi - asin(e / (l - r))`.
    pub fn bdc_throw_angle(&self) -> f64 {
        std::f64::consts::PI - (self.pin_offset / (self.rod_length - self.crank_radius)).asin()
    }

    /// Distance of the pin below its TDC position at throw angle `th` (>= 0).
    pub fn piston_position(&self, th: f64) -> f64 {
        let (r, l, e) = (self.crank_radius, self.rod_length, self.pin_offset);
        let s = e + r * th.sin();
        let y = r * th.cos() + (l * l - s * s).sqrt();
        (self.tdc_height() - y).max(0.0)
    }

    /// Positions, velocities and accelerations at throw angle `th` (rad), crank speed `w`
    /// (rad/s) and crank angular acceleration `alpha` (rad/s2; 0 for steady running).
    pub fn motion(&self, th: f64, w: f64, alpha: f64) -> SliderCrankMotion {
        let (r, l, e) = (self.crank_radius, self.rod_length, self.pin_offset);
        let (sin, cos) = th.sin_cos();
        let s = e + r * sin;
        let c = (l * l - s * s).sqrt();
        let s1 = r * w * cos;
        let s2 = r * (alpha * cos - w * w * sin);
        let c1 = -s * s1 / c;
        let c2 = -(s1 * s1 + s * s2) / c - s * s * s1 * s1 / (c * c * c);
        let y = r * cos + c;
        let y1 = -r * w * sin + c1;
        let y2 = -r * (w * w * cos + alpha * sin) + c2;
        let beta = (s / l).asin();
        let beta1 = s1 / c;
        let beta2 = s2 / c + s * s1 * s1 / (c * c * c);
        SliderCrankMotion {
            throw_angle: th,
            crank_speed: w,
            crank_acceleration: alpha,
            pin_height: y,
            piston_position: (self.tdc_height() - y).max(0.0),
            piston_velocity: y1,
            piston_acceleration: y2,
            rod_angle: beta,
            rod_angle_rate: beta1,
            rod_angle_acceleration: beta2,
            crank_pin: [-r * sin, r * cos],
            crank_pin_velocity: [-r * w * cos, -r * w * sin],
            crank_pin_acceleration: [-r * alpha * cos + r * w * w * sin, -r * alpha * sin - r * w * w * cos],
        }
    }
}

/// The two-mass equivalent of a con-rod: `reciprocating = m a / l` at the small end and
/// `rotating = m (1 - a / l)` at the big end, with `a` the distance of the rod's centre of
/// gravity from the big-end centre. This keeps the mass and the centre of gravity but not the
/// moment of inertia about the cg (the usual engineering simplification; the rod's angular
/// inertia torque is left out).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TwoMassRod {
    /// Mass moving with the piston pin, kg.
    pub reciprocating: f64,
    /// Mass moving with the crank pin, kg.
    pub rotating: f64,
}

impl TwoMassRod {
    /// Split a rod of mass `rod_mass`, length `rod_length` with its cg at `cg_from_big_end`.
    pub fn new(rod_mass: f64, rod_length: f64, cg_from_big_end: f64) -> Self {
        let reciprocating = rod_mass * cg_from_big_end / rod_length;
        TwoMassRod { reciprocating, rotating: rod_mass - reciprocating }
    }
}

/// Loads in the slider crank at one crank angle, cylinder frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MechanismLoads {
    /// Net axial force along +y on the reciprocating group that the rod must carry:
    /// `F = F_axial - (m_piston + m_rod,recip) a_piston`, N.
    pub transmitted_axial_force: f64,
    /// Rod force along its axis, N, positive in compression: `-F / cos beta`.
    pub rod_compression: f64,
    /// x-force of the liner on the piston, N: `F tan beta`.
    pub side_thrust: f64,
    /// Force the piston pin exerts on the rod's small-end shell, N.
    pub small_end_load: [f64; 2],
    /// Force the crank-pin journal exerts on the rod's big-end shell (includes the inertia of
    /// the rod's rotating part), N.
    pub big_end_load: [f64; 2],
    /// Force the rod exerts on the crank pin (`-big_end_load`), N.
    pub throw_force: [f64; 2],
    /// z-torque of the throw force about the crank axis (positive in the rotation sense), N.m.
    pub crank_torque: f64,
}

/// The kinetostatics of the slider crank with a two-mass rod, at the state `motion`.
///
/// `axial_force` is the force along +y on the piston from everything but the rod and the liner
/// normal force (gas: `-(p - p_crankcase) A`; ring and skirt friction), `piston_mass` the
/// reciprocating piston group (piston, pin, rings). Free bodies:
///
/// - piston + small-end lump `m_r = m_piston + m_rod,recip`, moving on `x = e`:
///   `F = axial_force - m_r a_p` is what the rod must transmit; the massless link between the
///   lumps is a two-force member, so its compression `T` satisfies `T cos beta = -F`, and the
///   liner closes the x balance with `N = F tan beta`;
/// - small-end shell: `small_end_load = (F tan beta, axial_force - m_piston a_p)` (the pin's
///   force on the rod, the reaction of what the rod does to the piston);
/// - big-end lump: `big_end_load = m_rot a_crank_pin + T (sin beta, cos beta)`;
/// - crank pin: `throw_force = -big_end_load`, `crank_torque = (r_pin x throw_force)_z`.
///
/// In steady running (`alpha = 0`) the crank-pin acceleration is normal to its velocity, so
/// `crank_torque * w = F * piston_velocity` exactly (virtual power).
pub fn mechanism_loads(
    motion: &SliderCrankMotion,
    piston_mass: f64,
    rod: TwoMassRod,
    axial_force: f64,
) -> MechanismLoads {
    let beta = motion.rod_angle;
    let (sin_b, cos_b) = beta.sin_cos();
    let a_p = motion.piston_acceleration;
    let transmitted = axial_force - (piston_mass + rod.reciprocating) * a_p;
    let compression = -transmitted / cos_b;
    let side_thrust = transmitted * sin_b / cos_b;
    let small_end_load = [side_thrust, axial_force - piston_mass * a_p];
    let a_c = motion.crank_pin_acceleration;
    let big_end_load = [rod.rotating * a_c[0] + compression * sin_b, rod.rotating * a_c[1] + compression * cos_b];
    let throw_force = [-big_end_load[0], -big_end_load[1]];
    let pin = motion.crank_pin;
    let crank_torque = pin[0] * throw_force[1] - pin[1] * throw_force[0];
    MechanismLoads {
        transmitted_axial_force: transmitted,
        rod_compression: compression,
        side_thrust,
        small_end_load,
        big_end_load,
        throw_force,
        crank_torque,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs().max(1e-300)
    }

    /// The MD13 of 001 app. A: crank throw 79 mm, rod 267.5 mm.
    fn md13(offset: f64) -> SliderCrank {
        SliderCrank::new(0.079, 0.2675, offset).unwrap()
    }

    #[test]
    fn zero_offset_position_matches_the_textbook_form() {
        let sc = md13(0.0);
        let (r, l) = (0.079, 0.2675);
        let lambda = r / l;
        for i in 0..=720 {
            let th = i as f64 * PI / 180.0;
            let x = r * (1.0 - th.cos()) + l * (1.0 - (1.0 - lambda * lambda * th.sin().powi(2)).sqrt());
            let m = sc.motion(th, 100.0, 0.0);
            assert!((m.piston_position - x).abs() < 1e-15, "th = {i} deg");
            assert!((sc.piston_position(th) - x).abs() < 1e-15);
        }
        assert!((sc.stroke() - 2.0 * r).abs() < 1e-15);
        assert_eq!(sc.tdc_throw_angle(), 0.0);
        assert!((sc.bdc_throw_angle() - PI).abs() < 1e-15);
        assert!(sc.piston_position(0.0).abs() < 1e-15);
        assert!((sc.piston_position(PI) - 2.0 * r).abs() < 1e-15);
    }

    #[test]
    fn zero_offset_velocity_and_acceleration_match_closed_forms() {
        let sc = md13(0.0);
        let (r, l) = (0.079, 0.2675);
        let lambda = r / l;
        let w = 125.0;
        for i in 0..360 {
            let th = i as f64 * PI / 180.0 + 0.01;
            let m = sc.motion(th, w, 0.0);
            let q = (1.0 - lambda * lambda * th.sin().powi(2)).sqrt();
            // dx/dt with x below TDC = -dy/dt.
            let v = r * w * (th.sin() + lambda * th.sin() * th.cos() / q);
            let a = r
                * w
                * w
                * (th.cos()
                    + lambda * (2.0 * th).cos() / q
                    + lambda.powi(3) * th.sin().powi(2) * th.cos().powi(2) / q.powi(3));
            assert!((m.piston_velocity + v).abs() < 1e-12 * r * w, "v at {i}");
            assert!((m.piston_acceleration + a).abs() < 1e-11 * r * w * w, "a at {i}");
            // Rod angle: sin beta = lambda sin th.
            assert!((m.rod_angle.sin() - lambda * th.sin()).abs() < 1e-15);
            let beta_dot = lambda * w * th.cos() / q;
            assert!((m.rod_angle_rate - beta_dot).abs() < 1e-12 * w);
        }
    }

    #[test]
    fn derivatives_match_finite_differences_with_offset_and_acceleration() {
        let sc = md13(0.012);
        let (w0, alpha) = (150.0, 800.0);
        let h = 1e-6;
        // th(t) = th0 + w0 t + alpha t^2 / 2 around t = 0.
        let at = |th0: f64, t: f64| sc.motion(th0 + w0 * t + 0.5 * alpha * t * t, w0 + alpha * t, alpha);
        for i in 0..72 {
            let th0 = i as f64 * 5.0 * PI / 180.0 + 0.003;
            let (m_minus, m, m_plus) = (at(th0, -h), at(th0, 0.0), at(th0, h));
            let dy = (m_plus.pin_height - m_minus.pin_height) / (2.0 * h);
            let dv = (m_plus.piston_velocity - m_minus.piston_velocity) / (2.0 * h);
            let db = (m_plus.rod_angle - m_minus.rod_angle) / (2.0 * h);
            let dbd = (m_plus.rod_angle_rate - m_minus.rod_angle_rate) / (2.0 * h);
            assert!((dy - m.piston_velocity).abs() < 1e-6 * 0.079 * w0, "v at {i}: {dy} vs {}", m.piston_velocity);
            assert!((dv - m.piston_acceleration).abs() < 1e-5 * 0.079 * w0 * w0, "a at {i}");
            assert!((db - m.rod_angle_rate).abs() < 1e-7 * w0, "beta' at {i}");
            assert!((dbd - m.rod_angle_acceleration).abs() < 1e-5 * w0 * w0, "beta'' at {i}");
            // Crank pin velocity and acceleration.
            for k in 0..2 {
                let dp = (m_plus.crank_pin[k] - m_minus.crank_pin[k]) / (2.0 * h);
                let dpv = (m_plus.crank_pin_velocity[k] - m_minus.crank_pin_velocity[k]) / (2.0 * h);
                assert!((dp - m.crank_pin_velocity[k]).abs() < 1e-6 * 0.079 * w0);
                assert!((dpv - m.crank_pin_acceleration[k]).abs() < 1e-5 * 0.079 * w0 * w0);
            }
        }
    }

    #[test]
    fn offset_shifts_tdc_and_lengthens_the_stroke() {
        let e = 0.015;
        let sc = md13(e);
        let (r, l) = (0.079, 0.2675);
        let th_tdc = sc.tdc_throw_angle();
        assert!((th_tdc + (e / (l + r)).asin()).abs() < 1e-15);
        assert!(th_tdc < 0.0, "a +x offset puts TDC before the crank's vertical");
        // Position vanishes at the shifted TDC and velocity is zero there.
        assert!(sc.piston_position(th_tdc) < 1e-15);
        assert!(sc.motion(th_tdc, 100.0, 0.0).piston_velocity.abs() < 1e-12);
        // At the crank's vertical the piston is already below TDC.
        assert!(sc.piston_position(0.0) > 1e-7);
        // Global minimum/maximum of the position over a fine sweep.
        let n = 200_000;
        let (mut lo, mut hi) = (f64::MAX, f64::MIN);
        for i in 0..n {
            let p = sc.piston_position(2.0 * PI * i as f64 / n as f64);
            lo = lo.min(p);
            hi = hi.max(p);
        }
        assert!((0.0..1e-9).contains(&lo));
        let stroke = ((l + r).powi(2) - e * e).sqrt() - ((l - r).powi(2) - e * e).sqrt();
        assert!(rel(sc.stroke(), stroke) < 1e-14);
        assert!(sc.stroke() > 2.0 * r);
        assert!((hi - stroke).abs() < 1e-9);
        let th_bdc = sc.bdc_throw_angle();
        assert!((sc.piston_position(th_bdc) - stroke).abs() < 1e-14);
        assert!(sc.motion(th_bdc, 100.0, 0.0).piston_velocity.abs() < 1e-12);
    }

    #[test]
    fn with_stroke_recovers_the_crank_radius() {
        let sc = SliderCrank::with_stroke(0.158, 0.2675, 0.0).unwrap();
        assert_eq!(sc.crank_radius, 0.079);
        let offset = md13(0.01);
        let back = SliderCrank::with_stroke(offset.stroke(), 0.2675, 0.01).unwrap();
        assert!(rel(back.crank_radius, 0.079) < 1e-12);
        assert!(SliderCrank::with_stroke(0.6, 0.2675, 0.01).is_err());
    }

    #[test]
    fn rejects_impossible_geometry() {
        assert!(SliderCrank::new(0.079, 0.07, 0.0).unwrap_err().contains("exceed"));
        assert!(SliderCrank::new(0.079, 0.09, 0.02).is_err());
        assert!(SliderCrank::new(-0.079, 0.2675, 0.0).is_err());
        assert!(SliderCrank::new(0.079, f64::NAN, 0.0).is_err());
        assert!(SliderCrank::new(0.079, 0.2675, f64::INFINITY).is_err());
    }

    #[test]
    fn two_mass_rod_of_the_md13() {
        // 001 app. A: rod 5730 g of which 4060 g rotating.
        let a = 0.2675 * 1.670 / 5.730;
        let rod = TwoMassRod::new(5.730, 0.2675, a);
        assert!((rod.rotating - 4.060).abs() < 1e-12);
        assert!((rod.reciprocating - 1.670).abs() < 1e-12);
    }

    #[test]
    fn virtual_power_and_force_balances_hold_at_every_angle() {
        for &e in &[0.0, 0.012, -0.008] {
            let sc = md13(e);
            let rod = TwoMassRod::new(5.73, 0.2675, 0.078);
            let m_p = 3.557;
            let w = 2000.0 * PI / 30.0;
            for i in 0..720 {
                let th = i as f64 * PI / 360.0 + 1e-3;
                let m = sc.motion(th, w, 0.0);
                // Gas force of 100 bar on a 131 mm bore plus some friction.
                let axial = -1e7 * PI / 4.0 * 0.131f64.powi(2) * (1.0 + th.cos()) + 150.0 * th.sin();
                let loads = mechanism_loads(&m, m_p, rod, axial);
                let power_in = loads.crank_torque * w;
                let power_out = loads.transmitted_axial_force * m.piston_velocity;
                let scale = loads.transmitted_axial_force.abs() * m.piston_velocity.abs() + 1.0;
                assert!((power_in - power_out).abs() <= 1e-9 * scale, "e {e} th {i}: {power_in} vs {power_out}");
                // Piston free body: rod reaction -small_end_load, liner side thrust, axial force.
                assert!(
                    (loads.side_thrust - loads.small_end_load[0]).abs() <= 1e-12 * loads.side_thrust.abs().max(1.0)
                );
                let y_residual = axial - loads.small_end_load[1] - m_p * m.piston_acceleration;
                assert!(y_residual.abs() <= 1e-9 * axial.abs().max(1.0));
                // The rod is a two-force member: small-end lump + link + big-end lump balance.
                let recip_inertia = rod.reciprocating * m.piston_acceleration;
                let rot_inertia =
                    [rod.rotating * m.crank_pin_acceleration[0], rod.rotating * m.crank_pin_acceleration[1]];
                let fx = loads.small_end_load[0] + loads.big_end_load[0] - rot_inertia[0];
                let fy = loads.small_end_load[1] + loads.big_end_load[1] - rot_inertia[1] - recip_inertia;
                assert!(fx.abs() < 1e-8 * axial.abs().max(1.0) && fy.abs() < 1e-8 * axial.abs().max(1.0));
            }
        }
    }

    #[test]
    fn big_end_load_at_tdc_is_pure_inertia() {
        let sc = md13(0.0);
        let rod = TwoMassRod::new(5.73, 0.2675, 0.078);
        let m_p = 3.557;
        let w = 1800.0 * PI / 30.0;
        let m = sc.motion(0.0, w, 0.0);
        let loads = mechanism_loads(&m, m_p, rod, 0.0);
        let r = 0.079;
        let lambda = r / 0.2675;
        let expected = (m_p + rod.reciprocating) * r * w * w * (1.0 + lambda) + rod.rotating * r * w * w;
        assert!(loads.big_end_load[0].abs() < 1e-9);
        assert!(rel(-loads.big_end_load[1], expected) < 1e-12, "{:?} vs {expected}", loads.big_end_load);
        assert!(loads.crank_torque.abs() < 1e-9);
        assert!(loads.rod_compression < 0.0, "the rod is in tension at TDC of a motored exchange stroke");
    }
}
