//! The cylinder liner as the piston's rings and skirt see it: the composite surface of a part
//! running on it and the lubrication regime of a film ratio (002 §3.2), the liner temperature
//! along the stroke (uniform or a piecewise-linear profile) and the oil film the rings leave on
//! it (001 ch 3.1.1).

/// Composite surface of two rough surfaces `(sigma, beta, eta)` (rms summit height m, summit
/// radius m, summit density 1/m2), 002 §3.2: `sigma = sqrt(s1^2 + s2^2)`, `eta = (eta1 +
/// eta2)/2`, `beta = (1/beta1 + 1/beta2)^-1`.
pub fn composite_surface(a: (f64, f64, f64), b: (f64, f64, f64)) -> (f64, f64, f64) {
    let sigma = a.0.hypot(b.0);
    let beta = 1.0 / (1.0 / a.1 + 1.0 / b.1);
    let eta = 0.5 * (a.2 + b.2);
    (sigma, beta, eta)
}

/// Lubrication regime by the film ratio `lambda = h/sigma` (002 §3.2: mixed for
/// `1 <= lambda < 3`): 0 hydrodynamic (`lambda >= 3`), 1 mixed, 2 boundary (`lambda < 1`).
pub fn film_regime(film_ratio: f64) -> f64 {
    if film_ratio >= 3.0 {
        0.0
    } else if film_ratio >= 1.0 {
        1.0
    } else {
        2.0
    }
}

/// The liner temperature along the stroke.
#[derive(Clone, Debug, PartialEq)]
pub enum LinerTemperature {
    /// Uniform: the temperature given at each call.
    Uniform,
    /// A piecewise-linear profile of `(distance below the top ring's TDC position m,
    /// temperature K)` points, positions strictly increasing, held beyond the ends.
    Profile(Vec<(f64, f64)>),
}

impl LinerTemperature {
    /// The temperature at liner position `position` (m below the top ring's TDC position);
    /// `uniform` is the uniform temperature.
    pub fn at(&self, position: f64, uniform: f64) -> f64 {
        match self {
            LinerTemperature::Uniform => uniform,
            LinerTemperature::Profile(points) => interpolate(points, position),
        }
    }
}

/// Piecewise-linear interpolation on sorted points, held beyond the ends.
pub fn interpolate(points: &[(f64, f64)], x: f64) -> f64 {
    let first = points[0];
    let last = points[points.len() - 1];
    if x <= first.0 {
        return first.1;
    }
    if x >= last.0 {
        return last.1;
    }
    let k = points.partition_point(|p| p.0 <= x);
    let (a, b) = (points[k - 1], points[k]);
    a.1 + (b.1 - a.1) * (x - a.0) / (b.0 - a.0)
}

/// The oil film on the liner, on cells of equal size from the top ring's TDC position down: each
/// ring's trailing edge leaves its film on the cells it sweeps, and the next ring that passes is
/// fed by it (001 ch 3.1.1).
#[derive(Clone, Debug, PartialEq)]
pub struct LinerFilm {
    /// Cell size, m.
    pub cell: f64,
    /// Film thickness per cell, m (at least two cells).
    pub film: Vec<f64>,
}

impl LinerFilm {
    /// Film at liner position `y` (m below the top ring's TDC position), interpolated between
    /// cell centres.
    pub fn at(&self, y: f64) -> f64 {
        let r = (y / self.cell - 0.5).clamp(0.0, (self.film.len() - 1) as f64);
        let i = (r as usize).min(self.film.len() - 2);
        let t = r - i as f64;
        self.film[i] + t * (self.film[i + 1] - self.film[i])
    }

    /// Set the cells whose centres lie in `[a, b]` (and the cell holding `b`) to `value`.
    pub fn set(&mut self, a: f64, b: f64, value: f64) {
        let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
        let n = self.film.len();
        let last = (n - 1) as f64;
        let first_cell = ((lo / self.cell - 0.5).ceil()).clamp(0.0, last) as usize;
        let last_cell = ((hi / self.cell - 0.5).floor()).clamp(0.0, last) as usize;
        for c in first_cell..=last_cell.max(first_cell) {
            let centre = (c as f64 + 0.5) * self.cell;
            if centre >= lo - 1e-12 && centre <= hi + 1e-12 {
                self.film[c] = value;
            }
        }
        let holder = ((b / self.cell).floor()).clamp(0.0, last) as usize;
        self.film[holder] = value;
    }

    /// Set every cell from liner position `y` down to `value`.
    pub fn fill_below(&mut self, y: f64, value: f64) {
        let start = ((y / self.cell).ceil().max(0.0) as usize).min(self.film.len());
        for f in &mut self.film[start..] {
            *f = value;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn composite_of_two_surfaces() {
        let (sigma, beta, eta) = composite_surface((3e-6, 1e-3, 1e9), (4e-6, 1e-3, 3e9));
        assert!((sigma - 5e-6).abs() < 1e-18);
        assert!((beta - 0.5e-3).abs() < 1e-15);
        assert_eq!(eta, 2e9);
    }

    #[test]
    fn regimes_by_film_ratio() {
        assert_eq!(film_regime(3.0), 0.0);
        assert_eq!(film_regime(2.999), 1.0);
        assert_eq!(film_regime(1.0), 1.0);
        assert_eq!(film_regime(0.5), 2.0);
    }

    #[test]
    fn temperature_profile_is_linear_between_points_and_held_beyond() {
        let t = LinerTemperature::Profile(vec![(0.0, 400.0), (0.1, 380.0), (0.2, 360.0)]);
        assert_eq!(t.at(-1.0, 0.0), 400.0);
        assert_eq!(t.at(0.05, 0.0), 390.0);
        assert_eq!(t.at(0.15, 0.0), 370.0);
        assert_eq!(t.at(1.0, 0.0), 360.0);
        assert_eq!(LinerTemperature::Uniform.at(0.05, 350.0), 350.0);
        assert_eq!(interpolate(&[(0.0, 1.0)], 5.0), 1.0);
    }

    #[test]
    fn liner_film_cells() {
        let mut liner = LinerFilm { cell: 0.25, film: vec![2.0; 10] };
        assert_eq!(liner.at(1.125), 2.0);
        liner.set(0.5, 1.0, 1.0);
        // Cells centred at 0.625 and 0.875, and the one holding 1.0.
        assert_eq!(&liner.film[1..6], &[2.0, 1.0, 1.0, 1.0, 2.0]);
        assert_eq!(liner.at(0.5), 1.5);
        liner.fill_below(1.5, 5.0);
        assert_eq!(&liner.film[5..], &[2.0, 5.0, 5.0, 5.0, 5.0]);
    }
}
