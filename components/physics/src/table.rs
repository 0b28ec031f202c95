//! Tabulated data: a periodic linear interpolation table (pressure traces, lift tables over
//! a cycle) and a reader for two-column numeric CSV text.
//!
//! [`PeriodicTable`] holds samples `(x_i, y_i)` of a function with period `P`, with strictly
//! increasing `x` inside one period (`x_last - x_first <= P`). It evaluates at any `x` by
//! wrapping `x` into `[x_first, x_first + P)` and interpolating linearly; between the last
//! sample and the first sample of the next period it interpolates across the wrap, so the
//! table is continuous unless the data repeat the first abscissa one period later
//! (`x_last = x_first + P`) with a different ordinate, in which case the step at the wrap is
//! the data's own.

/// A periodic, piecewise linear function given by samples within one period.
#[derive(Clone, Debug, PartialEq)]
pub struct PeriodicTable {
    xs: Vec<f64>,
    ys: Vec<f64>,
    period: f64,
}

impl PeriodicTable {
    /// Validate and build a table. Needs at least two samples, the same number of `xs` and
    /// `ys`, finite values, `xs` strictly increasing, a finite positive `period` and
    /// `xs[last] - xs[0] <= period`.
    pub fn new(xs: Vec<f64>, ys: Vec<f64>, period: f64) -> Result<Self, String> {
        if !(period.is_finite() && period > 0.0) {
            return Err(format!("the period must be finite and positive, got {period}"));
        }
        if xs.len() != ys.len() {
            return Err(format!("{} abscissae but {} ordinates", xs.len(), ys.len()));
        }
        if xs.len() < 2 {
            return Err(format!("at least two samples are needed, got {}", xs.len()));
        }
        for (i, (x, y)) in xs.iter().zip(&ys).enumerate() {
            if !x.is_finite() || !y.is_finite() {
                return Err(format!("sample {} is not finite: ({x}, {y})", i + 1));
            }
        }
        for i in 1..xs.len() {
            if xs[i] <= xs[i - 1] {
                return Err(format!(
                    "abscissae must increase strictly: sample {} ({}) does not exceed sample {} ({})",
                    i + 1,
                    xs[i],
                    i,
                    xs[i - 1]
                ));
            }
        }
        let span = xs[xs.len() - 1] - xs[0];
        if span > period {
            return Err(format!("the samples span {span}, more than one period ({period}): give one period of data"));
        }
        Ok(PeriodicTable { xs, ys, period })
    }

    /// The abscissae.
    pub fn xs(&self) -> &[f64] {
        &self.xs
    }

    /// The ordinates.
    pub fn ys(&self) -> &[f64] {
        &self.ys
    }

    /// The period.
    pub fn period(&self) -> f64 {
        self.period
    }

    /// The largest spacing between consecutive samples, counting the wrap from the last
    /// sample to the first one of the next period.
    pub fn largest_gap(&self) -> (f64, bool) {
        let interior = self.xs.windows(2).map(|w| w[1] - w[0]).fold(0.0, f64::max);
        let wrap = self.xs[0] + self.period - self.xs[self.xs.len() - 1];
        if wrap > interior {
            (wrap, true)
        } else {
            (interior, false)
        }
    }

    /// Wrap `x` into `[xs[0], xs[0] + period)`.
    pub fn wrap(&self, x: f64) -> f64 {
        let x0 = self.xs[0];
        let u = x0 + (x - x0).rem_euclid(self.period);
        // rem_euclid may round up to the period itself.
        if u >= x0 + self.period {
            x0
        } else {
            u
        }
    }

    /// The interpolated value at `x` (any real `x`; NaN for a non-finite `x`).
    pub fn eval(&self, x: f64) -> f64 {
        if !x.is_finite() {
            return f64::NAN;
        }
        let u = self.wrap(x);
        let n = self.xs.len();
        // Index of the first sample strictly beyond u; u >= xs[0], so i >= 1.
        let i = self.xs.partition_point(|&v| v <= u);
        let (x_a, y_a, x_b, y_b) = if i < n {
            (self.xs[i - 1], self.ys[i - 1], self.xs[i], self.ys[i])
        } else {
            (self.xs[n - 1], self.ys[n - 1], self.xs[0] + self.period, self.ys[0])
        };
        y_a + (y_b - y_a) * (u - x_a) / (x_b - x_a)
    }
}

/// Parse two numeric columns from CSV text. Columns are separated by a comma, a semicolon, a
/// tab or blanks; `#` starts a comment to the end of the line; blank lines are skipped; the
/// first non-blank line may be a header (it is skipped when its first field is not a
/// number). Errors name the 1-based line.
pub fn parse_xy_csv(text: &str) -> Result<(Vec<f64>, Vec<f64>), String> {
    let mut xs = Vec::new();
    let mut ys = Vec::new();
    let mut seen_content = false;
    for (index, raw) in text.lines().enumerate() {
        let line_no = index + 1;
        let line = match raw.find('#') {
            Some(pos) => &raw[..pos],
            None => raw,
        };
        let line = line.trim().trim_start_matches('\u{feff}');
        if line.is_empty() {
            continue;
        }
        let fields: Vec<&str> = line.split([',', ';', '\t', ' ']).map(str::trim).filter(|f| !f.is_empty()).collect();
        let first_is_number = fields.first().is_some_and(|f| f.parse::<f64>().is_ok());
        if !seen_content && !first_is_number {
            // Header line.
            seen_content = true;
            continue;
        }
        seen_content = true;
        if fields.len() != 2 {
            return Err(format!(
                "line {line_no}: expected two numeric columns, found {} field(s): `{line}`",
                fields.len()
            ));
        }
        let mut values = [0.0; 2];
        for (slot, field) in values.iter_mut().zip(&fields) {
            let v: f64 = field.parse().map_err(|_| format!("line {line_no}: `{field}` is not a number"))?;
            if !v.is_finite() {
                return Err(format!("line {line_no}: `{field}` is not a finite number"));
            }
            *slot = v;
        }
        xs.push(values[0]);
        ys.push(values[1]);
    }
    if xs.is_empty() {
        return Err("no data rows: expected lines of two numeric columns".to_string());
    }
    Ok((xs, ys))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol
    }

    #[test]
    fn interpolates_linearly_and_hits_samples() {
        let t = PeriodicTable::new(vec![0.0, 1.0, 3.0], vec![10.0, 20.0, 0.0], 4.0).unwrap();
        assert_eq!(t.eval(0.0), 10.0);
        assert_eq!(t.eval(1.0), 20.0);
        assert_eq!(t.eval(3.0), 0.0);
        assert!(close(t.eval(0.5), 15.0, 1e-12));
        assert!(close(t.eval(2.0), 10.0, 1e-12));
        // Across the wrap: from (3, 0) to (4, 10).
        assert!(close(t.eval(3.5), 5.0, 1e-12));
    }

    #[test]
    fn wraps_any_abscissa_into_the_period() {
        let t = PeriodicTable::new(vec![-1.0, 0.0, 1.0], vec![1.0, 3.0, 2.0], 3.0).unwrap();
        for k in -3..=3 {
            let shift = 3.0 * k as f64;
            assert!(close(t.eval(0.25 + shift), t.eval(0.25), 1e-12), "k = {k}");
            assert!(close(t.eval(-0.75 + shift), t.eval(-0.75), 1e-12), "k = {k}");
        }
        // The wrap segment from (1, 2) to (2, 1) == (-1, 1) of the next period.
        assert!(close(t.eval(1.5), 1.5, 1e-12));
        assert!(close(t.eval(-1.5), 1.5, 1e-12));
        assert!(t.eval(f64::NAN).is_nan());
        assert!(t.eval(f64::INFINITY).is_nan());
    }

    #[test]
    fn accepts_a_repeated_endpoint_one_period_later() {
        // A trace from -360 to 360 deg: the last sample is the image of the first.
        let t = PeriodicTable::new(vec![-360.0, 0.0, 360.0], vec![1.0, 5.0, 1.0], 720.0).unwrap();
        assert!(close(t.eval(180.0), 3.0, 1e-12));
        assert!(close(t.eval(540.0), 3.0, 1e-12)); // = -180
        assert!(close(t.eval(360.0), 1.0, 1e-12));
        assert_eq!(t.largest_gap(), (360.0, false));
    }

    #[test]
    fn rejects_invalid_tables() {
        assert!(PeriodicTable::new(vec![0.0, 1.0], vec![1.0], 2.0).unwrap_err().contains("ordinates"));
        assert!(PeriodicTable::new(vec![0.0], vec![1.0], 2.0).unwrap_err().contains("two samples"));
        assert!(PeriodicTable::new(vec![0.0, 0.0], vec![1.0, 2.0], 2.0).unwrap_err().contains("strictly"));
        assert!(PeriodicTable::new(vec![1.0, 0.5], vec![1.0, 2.0], 2.0).unwrap_err().contains("strictly"));
        assert!(PeriodicTable::new(vec![0.0, 3.0], vec![1.0, 2.0], 2.0).unwrap_err().contains("period"));
        assert!(PeriodicTable::new(vec![0.0, f64::NAN], vec![1.0, 2.0], 2.0).unwrap_err().contains("finite"));
        assert!(PeriodicTable::new(vec![0.0, 1.0], vec![1.0, f64::INFINITY], 2.0).is_err());
        assert!(PeriodicTable::new(vec![0.0, 1.0], vec![1.0, 2.0], 0.0).is_err());
        assert!(PeriodicTable::new(vec![0.0, 1.0], vec![1.0, 2.0], f64::NAN).is_err());
    }

    #[test]
    fn largest_gap_counts_the_wrap() {
        let t = PeriodicTable::new(vec![0.0, 1.0, 2.0], vec![0.0; 3], 10.0).unwrap();
        assert_eq!(t.largest_gap(), (8.0, true));
    }

    #[test]
    fn parses_csv_with_header_comments_and_separators() {
        let text = "\
# motored trace, MD13
crank angle [deg], pressure [bar]
-360, 1.0   # gas exchange TDC

0;45.5
10\t30.25
20 12
";
        let (xs, ys) = parse_xy_csv(text).unwrap();
        assert_eq!(xs, vec![-360.0, 0.0, 10.0, 20.0]);
        assert_eq!(ys, vec![1.0, 45.5, 30.25, 12.0]);
        // No header.
        let (xs, ys) = parse_xy_csv("1,2\n3,4e1\n").unwrap();
        assert_eq!((xs, ys), (vec![1.0, 3.0], vec![2.0, 40.0]));
    }

    #[test]
    fn csv_errors_name_the_line() {
        let err = parse_xy_csv("x,y\n1,2\n3,abc\n").unwrap_err();
        assert!(err.starts_with("line 3:") && err.contains("abc"), "{err}");
        let err = parse_xy_csv("1,2\n3,4,5\n").unwrap_err();
        assert!(err.starts_with("line 2:") && err.contains("3 field"), "{err}");
        // A second non-numeric line is not a header.
        let err = parse_xy_csv("x,y\nangle,pressure\n").unwrap_err();
        assert!(err.starts_with("line 2:"), "{err}");
        let err = parse_xy_csv("# only comments\n\n").unwrap_err();
        assert!(err.contains("no data"), "{err}");
        let err = parse_xy_csv("1,2\n3\n").unwrap_err();
        assert!(err.starts_with("line 2:"), "{err}");
        let err = parse_xy_csv("1,inf\n").unwrap_err();
        assert!(err.contains("finite"), "{err}");
    }
}
