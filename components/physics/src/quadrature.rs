//! Gauss-Legendre quadrature: nodes and weights on `[-1, 1]` and a composite rule on an interval.
//!
//! The nodes are the roots of the Legendre polynomial `P_n`, found by Newton's method from the
//! Chebyshev-like first guess `cos(pi (i - 1/4) / (n + 1/2))` with `P_n` and `P_n'` from the
//! three-term recurrence `(k + 1) P_{k+1} = (2k + 1) x P_k - k P_{k-1}`; the weights are
//! `w_i = 2 / ((1 - x_i^2) P_n'(x_i)^2)` (Abramowitz & Stegun 25.4.29). An `n`-point rule is
//! exact for polynomials of degree `2n - 1`.

/// An `n`-point Gauss-Legendre rule on `[-1, 1]`.
#[derive(Clone, Debug, PartialEq)]
pub struct GaussLegendre {
    nodes: Vec<f64>,
    weights: Vec<f64>,
}

impl GaussLegendre {
    /// The `n`-point rule (`n >= 1`; `n = 0` is taken as 1). Nodes ascend.
    pub fn new(n: usize) -> GaussLegendre {
        let n = n.max(1);
        let mut nodes = vec![0.0; n];
        let mut weights = vec![0.0; n];
        let nf = n as f64;
        for i in 0..n.div_ceil(2) {
            let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (nf + 0.5)).cos();
            let mut derivative = 0.0;
            for _ in 0..100 {
                let (p, dp) = legendre_and_derivative(n, x);
                derivative = dp;
                let step = p / dp;
                x -= step;
                if step.abs() < 1e-16 {
                    let (_, dp) = legendre_and_derivative(n, x);
                    derivative = dp;
                    break;
                }
            }
            let w = 2.0 / ((1.0 - x * x) * derivative * derivative);
            nodes[i] = -x;
            nodes[n - 1 - i] = x;
            weights[i] = w;
            weights[n - 1 - i] = w;
        }
        if n % 2 == 1 {
            nodes[n / 2] = 0.0;
        }
        GaussLegendre { nodes, weights }
    }

    /// The nodes on `[-1, 1]`, ascending.
    pub fn nodes(&self) -> &[f64] {
        &self.nodes
    }

    /// The weights, in node order (they sum to 2).
    pub fn weights(&self) -> &[f64] {
        &self.weights
    }

    /// Integral of `f` over `[a, b]` split into `panels` equal panels (at least one), each
    /// integrated with this rule.
    pub fn integrate(&self, a: f64, b: f64, panels: usize, mut f: impl FnMut(f64) -> f64) -> f64 {
        let panels = panels.max(1);
        let width = (b - a) / panels as f64;
        let half = 0.5 * width;
        let mut total = 0.0;
        for p in 0..panels {
            let centre = a + (p as f64 + 0.5) * width;
            let mut panel = 0.0;
            for (x, w) in self.nodes.iter().zip(&self.weights) {
                panel += w * f(centre + half * x);
            }
            total += panel * half;
        }
        total
    }
}

/// `P_n(x)` and `P_n'(x)` by the three-term recurrence.
fn legendre_and_derivative(n: usize, x: f64) -> (f64, f64) {
    let mut p_prev = 1.0;
    let mut p = x;
    for k in 1..n {
        let kf = k as f64;
        let next = ((2.0 * kf + 1.0) * x * p - kf * p_prev) / (kf + 1.0);
        p_prev = p;
        p = next;
    }
    if n == 0 {
        return (1.0, 0.0);
    }
    let nf = n as f64;
    let dp = nf * (x * p - p_prev) / (x * x - 1.0);
    (p, dp)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rules_integrate_polynomials_exactly() {
        for n in 1..=20 {
            let rule = GaussLegendre::new(n);
            let sum: f64 = rule.weights().iter().sum();
            assert!((sum - 2.0).abs() < 1e-14, "n = {n}: weights sum to {sum}");
            for degree in 0..2 * n {
                let integral = rule.integrate(0.0, 1.0, 1, |x| x.powi(degree as i32));
                let exact = 1.0 / (degree as f64 + 1.0);
                assert!((integral - exact).abs() < 1e-13, "n = {n}, degree {degree}: {integral} vs {exact}");
            }
        }
    }

    #[test]
    fn composite_rule_integrates_smooth_functions() {
        let rule = GaussLegendre::new(8);
        let integral = rule.integrate(0.0, std::f64::consts::PI, 4, f64::sin);
        assert!((integral - 2.0).abs() < 1e-14);
    }
}
