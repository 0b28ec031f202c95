//! Clamped lookup tables for maps from supplier data and calibration: a 1D table with linear
//! interpolation ([`Table1d`], an accessory's power against its speed) and a 2D table on a
//! rectilinear grid with bilinear interpolation ([`Table2d`], a rail pressure map over speed and
//! load).
//!
//! Unlike the periodic table of [`crate::table`], these tables do not extrapolate:
//! outside the range of an axis the argument is clamped to the nearest end of that axis, and
//! the [`Lookup`] says so, so that a block can warn that its map was left. The axes must be
//! strictly increasing; a table error says which part of the table ([`TablePart`]) is at fault
//! so that a block can name its parameter.

use std::fmt;

/// The result of a lookup: the interpolated value and whether an argument was clamped.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lookup {
    /// Interpolated value (NaN for a NaN argument).
    pub value: f64,
    /// Whether an argument lay outside its axis and was clamped to the nearest end.
    pub clamped: bool,
}

/// Which part of a table an error is about.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TablePart {
    /// The first axis (x; rows of a 2D table).
    X,
    /// The second axis (y; columns of a 2D table).
    Y,
    /// The tabulated values.
    Values,
}

/// Why a table cannot be built.
#[derive(Clone, Debug, PartialEq)]
pub struct TableError {
    /// The part at fault.
    pub part: TablePart,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for TableError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for TableError {}

fn error(part: TablePart, message: String) -> TableError {
    TableError { part, message }
}

/// Check an axis: at least two finite, strictly increasing values.
fn check_axis(axis: &[f64], part: TablePart) -> Result<(), TableError> {
    if axis.len() < 2 {
        return Err(error(part, format!("at least two breakpoints are needed, got {}", axis.len())));
    }
    for (i, v) in axis.iter().enumerate() {
        if !v.is_finite() {
            return Err(error(part, format!("breakpoint {} is not finite: {v}", i + 1)));
        }
    }
    for i in 1..axis.len() {
        if axis[i] <= axis[i - 1] {
            return Err(error(
                part,
                format!(
                    "breakpoints must increase strictly: breakpoint {} ({}) does not exceed breakpoint {} ({})",
                    i + 1,
                    axis[i],
                    i,
                    axis[i - 1]
                ),
            ));
        }
    }
    Ok(())
}

/// Clamp `x` into the axis and find its interval: `(i, t, clamped)` with the value between
/// breakpoints `i` and `i + 1` at fraction `t` in `[0, 1]`.
fn locate(axis: &[f64], x: f64) -> (usize, f64, bool) {
    let n = axis.len();
    let (lo, hi) = (axis[0], axis[n - 1]);
    let clamped = x < lo || x > hi;
    let u = x.clamp(lo, hi);
    // First breakpoint strictly beyond u, kept within 1..n-1 so that [i-1, i] is an interval.
    let i = axis.partition_point(|&v| v <= u).clamp(1, n - 1);
    let (a, b) = (axis[i - 1], axis[i]);
    (i - 1, (u - a) / (b - a), clamped)
}

/// A piecewise linear function of one variable given by samples, clamped outside its range.
#[derive(Clone, Debug, PartialEq)]
pub struct Table1d {
    xs: Vec<f64>,
    ys: Vec<f64>,
}

impl Table1d {
    /// Validate and build: at least two samples, as many `ys` as `xs`, finite values, `xs`
    /// strictly increasing.
    pub fn new(xs: Vec<f64>, ys: Vec<f64>) -> Result<Self, TableError> {
        check_axis(&xs, TablePart::X)?;
        if ys.len() != xs.len() {
            return Err(error(TablePart::Values, format!("{} breakpoints but {} values", xs.len(), ys.len())));
        }
        if let Some((i, y)) = ys.iter().enumerate().find(|(_, y)| !y.is_finite()) {
            return Err(error(TablePart::Values, format!("value {} is not finite: {y}", i + 1)));
        }
        Ok(Table1d { xs, ys })
    }

    /// The breakpoints.
    pub fn xs(&self) -> &[f64] {
        &self.xs
    }

    /// The values.
    pub fn ys(&self) -> &[f64] {
        &self.ys
    }

    /// The range `(first, last)` of the breakpoints.
    pub fn range(&self) -> (f64, f64) {
        (self.xs[0], self.xs[self.xs.len() - 1])
    }

    /// Linear interpolation at `x`; outside the range the value at the nearest end, flagged as
    /// clamped. NaN for a NaN `x`.
    pub fn eval(&self, x: f64) -> Lookup {
        if x.is_nan() {
            return Lookup { value: f64::NAN, clamped: false };
        }
        let (i, t, clamped) = locate(&self.xs, x);
        Lookup { value: self.ys[i] + t * (self.ys[i + 1] - self.ys[i]), clamped }
    }
}

/// A function of two variables tabulated on a rectilinear grid, interpolated bilinearly and
/// clamped outside the grid (each argument separately).
#[derive(Clone, Debug, PartialEq)]
pub struct Table2d {
    xs: Vec<f64>,
    ys: Vec<f64>,
    /// Row-major: the value at `(xs[i], ys[j])` is `values[i * ys.len() + j]`.
    values: Vec<f64>,
}

impl Table2d {
    /// Validate and build from one row per `x` breakpoint, each row holding one value per `y`
    /// breakpoint. Both axes need at least two strictly increasing finite breakpoints; every
    /// value must be finite.
    pub fn new(xs: Vec<f64>, ys: Vec<f64>, rows: &[Vec<f64>]) -> Result<Self, TableError> {
        check_axis(&xs, TablePart::X)?;
        check_axis(&ys, TablePart::Y)?;
        if rows.len() != xs.len() {
            return Err(error(TablePart::Values, format!("{} rows for {} x breakpoints", rows.len(), xs.len())));
        }
        let mut values = Vec::with_capacity(xs.len() * ys.len());
        for (i, row) in rows.iter().enumerate() {
            if row.len() != ys.len() {
                return Err(error(
                    TablePart::Values,
                    format!("row {} has {} values for {} y breakpoints", i + 1, row.len(), ys.len()),
                ));
            }
            if let Some((j, v)) = row.iter().enumerate().find(|(_, v)| !v.is_finite()) {
                return Err(error(TablePart::Values, format!("value {} of row {} is not finite: {v}", j + 1, i + 1)));
            }
            values.extend_from_slice(row);
        }
        Ok(Table2d { xs, ys, values })
    }

    /// The x breakpoints (rows).
    pub fn xs(&self) -> &[f64] {
        &self.xs
    }

    /// The y breakpoints (columns).
    pub fn ys(&self) -> &[f64] {
        &self.ys
    }

    /// The tabulated value at row `i`, column `j`.
    pub fn value(&self, i: usize, j: usize) -> f64 {
        self.values[i * self.ys.len() + j]
    }

    /// Bilinear interpolation at `(x, y)`; an argument outside its axis is clamped to the
    /// nearest end and the lookup flagged. NaN when either argument is NaN.
    pub fn eval(&self, x: f64, y: f64) -> Lookup {
        if x.is_nan() || y.is_nan() {
            return Lookup { value: f64::NAN, clamped: false };
        }
        let (i, tx, cx) = locate(&self.xs, x);
        let (j, ty, cy) = locate(&self.ys, y);
        let v00 = self.value(i, j);
        let v01 = self.value(i, j + 1);
        let v10 = self.value(i + 1, j);
        let v11 = self.value(i + 1, j + 1);
        let low = v00 + ty * (v01 - v00);
        let high = v10 + ty * (v11 - v10);
        Lookup { value: low + tx * (high - low), clamped: cx || cy }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-12 * (1.0 + b.abs())
    }

    #[test]
    fn one_dimensional_interpolates_and_clamps() {
        let t = Table1d::new(vec![1000.0, 2000.0, 4000.0], vec![100.0, 300.0, 500.0]).unwrap();
        assert_eq!(t.eval(1000.0), Lookup { value: 100.0, clamped: false });
        assert_eq!(t.eval(4000.0), Lookup { value: 500.0, clamped: false });
        // 1500: halfway between 100 and 300; 3000: halfway between 300 and 500.
        assert!(close(t.eval(1500.0).value, 200.0));
        assert!(close(t.eval(3000.0).value, 400.0));
        assert!(!t.eval(3000.0).clamped);
        assert_eq!(t.eval(500.0), Lookup { value: 100.0, clamped: true });
        assert_eq!(t.eval(9000.0), Lookup { value: 500.0, clamped: true });
        assert!(t.eval(f64::NAN).value.is_nan());
        assert_eq!(t.range(), (1000.0, 4000.0));
    }

    #[test]
    fn one_dimensional_rejects_bad_tables() {
        let e = Table1d::new(vec![1.0, 3.0, 2.0], vec![0.0; 3]).unwrap_err();
        assert_eq!(e.part, TablePart::X);
        assert!(e.message.contains("increase strictly") && e.message.contains("breakpoint 3"), "{e}");
        assert_eq!(Table1d::new(vec![1.0, 1.0], vec![0.0; 2]).unwrap_err().part, TablePart::X);
        assert_eq!(Table1d::new(vec![1.0], vec![0.0]).unwrap_err().part, TablePart::X);
        assert_eq!(Table1d::new(vec![1.0, f64::NAN], vec![0.0; 2]).unwrap_err().part, TablePart::X);
        assert_eq!(Table1d::new(vec![1.0, 2.0], vec![0.0]).unwrap_err().part, TablePart::Values);
        assert_eq!(Table1d::new(vec![1.0, 2.0], vec![0.0, f64::INFINITY]).unwrap_err().part, TablePart::Values);
    }

    /// f(x, y) = 2 + 3x - y + 0.5xy is bilinear, so bilinear interpolation reproduces it
    /// exactly inside every cell.
    fn bilinear(x: f64, y: f64) -> f64 {
        2.0 + 3.0 * x - y + 0.5 * x * y
    }

    #[test]
    fn two_dimensional_reproduces_a_bilinear_function() {
        let xs = vec![0.0, 1.0, 3.0];
        let ys = vec![-1.0, 0.5, 2.0, 4.0];
        let rows: Vec<Vec<f64>> = xs.iter().map(|&x| ys.iter().map(|&y| bilinear(x, y)).collect()).collect();
        let t = Table2d::new(xs, ys, &rows).unwrap();
        for &(x, y) in &[(0.0, -1.0), (0.3, 0.0), (1.0, 0.5), (2.2, 3.1), (3.0, 4.0), (1.7, -0.2)] {
            let l = t.eval(x, y);
            assert!(close(l.value, bilinear(x, y)), "({x}, {y}): {} vs {}", l.value, bilinear(x, y));
            assert!(!l.clamped);
        }
        // A hand-computed cell: x in [1, 3] at t = 0.5, y in [0.5, 2] at t = 0.5:
        // corners f(1, 0.5) = 4.75, f(1, 2) = 4, f(3, 0.5) = 11.25, f(3, 2) = 12;
        // (4.75 + 4 + 11.25 + 12) / 4 = 8 = f(2, 1.25).
        assert!(close(t.eval(2.0, 1.25).value, 8.0));
    }

    #[test]
    fn two_dimensional_clamps_each_argument() {
        let t = Table2d::new(vec![0.0, 1.0], vec![0.0, 1.0], &[vec![0.0, 10.0], vec![100.0, 110.0]]).unwrap();
        // y beyond its axis: evaluated at y = 1.
        assert_eq!(t.eval(0.5, 7.0), Lookup { value: 60.0, clamped: true });
        // x below, y inside.
        assert_eq!(t.eval(-3.0, 0.5), Lookup { value: 5.0, clamped: true });
        // Both outside: the corner.
        assert_eq!(t.eval(2.0, -1.0), Lookup { value: 100.0, clamped: true });
        assert_eq!(t.eval(1.0, 1.0), Lookup { value: 110.0, clamped: false });
        assert!(t.eval(f64::NAN, 0.0).value.is_nan());
    }

    #[test]
    fn two_dimensional_rejects_bad_tables() {
        let ok_rows = vec![vec![0.0, 1.0], vec![2.0, 3.0]];
        assert_eq!(Table2d::new(vec![1.0, 0.0], vec![0.0, 1.0], &ok_rows).unwrap_err().part, TablePart::X);
        assert_eq!(Table2d::new(vec![0.0, 1.0], vec![0.0, 0.0], &ok_rows).unwrap_err().part, TablePart::Y);
        let e = Table2d::new(vec![0.0, 1.0, 2.0], vec![0.0, 1.0], &ok_rows).unwrap_err();
        assert_eq!(e.part, TablePart::Values);
        assert!(e.message.contains("2 rows for 3"), "{e}");
        let e = Table2d::new(vec![0.0, 1.0], vec![0.0, 1.0], &[vec![0.0, 1.0], vec![2.0]]).unwrap_err();
        assert!(e.message.contains("row 2 has 1"), "{e}");
        let e = Table2d::new(vec![0.0, 1.0], vec![0.0, 1.0], &[vec![0.0, 1.0], vec![2.0, f64::NAN]]).unwrap_err();
        assert_eq!(e.part, TablePart::Values);
    }
}
