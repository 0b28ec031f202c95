//! Explicit integration of small ordinary differential equations: the classical fourth-order
//! Runge-Kutta step (Kutta 1901; e.g. Hairer, Norsett and Wanner, *Solving Ordinary
//! Differential Equations I*, table 1.2 of section II.1), for stiff block-local states that a
//! block sub-steps itself (a penalty contact).

/// One RK4 step of `dx/dt = f(t, x)` from `x` at `t` over `h`:
/// `x + h/6 (k1 + 2 k2 + 2 k3 + k4)` with `k1 = f(t, x)`, `k2 = f(t + h/2, x + h/2 k1)`,
/// `k3 = f(t + h/2, x + h/2 k2)`, `k4 = f(t + h, x + h k3)`. The first error of `f` is returned.
pub fn rk4_step<const N: usize, E>(
    mut f: impl FnMut(f64, [f64; N]) -> Result<[f64; N], E>,
    t: f64,
    x: [f64; N],
    h: f64,
) -> Result<[f64; N], E> {
    let k1 = f(t, x)?;
    let k2 = f(t + 0.5 * h, std::array::from_fn(|j| x[j] + 0.5 * h * k1[j]))?;
    let k3 = f(t + 0.5 * h, std::array::from_fn(|j| x[j] + 0.5 * h * k2[j]))?;
    let k4 = f(t + h, std::array::from_fn(|j| x[j] + h * k3[j]))?;
    let mut next = x;
    for j in 0..N {
        next[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
    }
    Ok(next)
}

#[cfg(test)]
mod tests {
    use super::rk4_step;

    #[test]
    fn fourth_order_on_the_harmonic_oscillator() {
        // x'' = -x from (1, 0): exact (cos t, -sin t). Halving h cuts the error 16-fold.
        let error = |n: usize| {
            let h = 1.0 / n as f64;
            let mut x = [1.0, 0.0];
            for k in 0..n {
                x = rk4_step(|_, x: [f64; 2]| Ok::<_, ()>([x[1], -x[0]]), k as f64 * h, x, h).unwrap();
            }
            ((x[0] - 1f64.cos()).powi(2) + (x[1] + 1f64.sin()).powi(2)).sqrt()
        };
        let (coarse, fine) = (error(10), error(20));
        assert!(coarse < 1e-6, "{coarse}");
        assert!((coarse / fine - 16.0).abs() < 1.0, "{}", coarse / fine);
    }

    #[test]
    fn exact_for_a_cubic_in_time_and_passes_errors_on() {
        // x' = 3 t^2: RK4 is Simpson's rule, exact for cubics.
        let x = rk4_step(|t, _: [f64; 1]| Ok::<_, ()>([3.0 * t * t]), 1.0, [1.0], 0.5).unwrap();
        assert!((x[0] - (1.0 + 1.5f64.powi(3) - 1.0)).abs() < 1e-15);
        assert_eq!(rk4_step(|_, _: [f64; 1]| Err("stop"), 0.0, [0.0], 1.0), Err("stop"));
    }
}
