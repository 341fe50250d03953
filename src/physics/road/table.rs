//! A measured road profile from a two-column table: distance (m), elevation (m).
//!
//! Format: one point a line, the two numbers separated by commas and/or whitespace; `#` starts
//! a comment (whole line or the rest of a line); blank lines are skipped; no header line (comment
//! it out). Distances strictly increasing, at least two points, every value finite.
//! Interpolation linear or natural cubic spline (C², zero curvature at the ends). Beyond the
//! ends the end elevations are held with zero slope (a vehicle starting before or running past
//! the measured stretch sees flat ground at the end heights).

use super::RoadProfile;
use crate::physics::scalar::Scalar;
use std::fmt;
use std::path::{Path, PathBuf};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interpolation {
    Linear,
    /// Natural cubic spline.
    CubicSpline,
}

/// Why a table was refused.
#[derive(Debug, Clone, PartialEq)]
pub enum TableError {
    /// The file could not be read.
    Io { path: PathBuf, message: String },
    /// A bad line (1-based number).
    Line { line: usize, message: String },
    /// Fewer than two points.
    TooFewPoints(usize),
}

impl fmt::Display for TableError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TableError::Io { path, message } => write!(f, "cannot read road profile {}: {message}", path.display()),
            TableError::Line { line, message } => write!(f, "road profile line {line}: {message}"),
            TableError::TooFewPoints(n) => write!(f, "road profile needs at least 2 points, found {n}"),
        }
    }
}

impl std::error::Error for TableError {}

/// The interpolated table.
#[derive(Debug, Clone, PartialEq)]
pub struct TableProfile {
    x: Vec<f64>,
    y: Vec<f64>,
    /// Second derivatives at the nodes (spline); empty for linear.
    m: Vec<f64>,
}

impl TableProfile {
    /// Read and parse the file at `path`.
    pub fn from_file(path: &Path, interp: Interpolation) -> Result<Self, TableError> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| TableError::Io { path: path.to_path_buf(), message: e.to_string() })?;
        Self::parse(&text, interp)
    }

    /// Parse the table's text.
    pub fn parse(text: &str, interp: Interpolation) -> Result<Self, TableError> {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let (mut x, mut y) = (Vec::new(), Vec::new());
        let mut last_line = 0;
        for (i, raw) in text.lines().enumerate() {
            let line = i + 1;
            let data = raw.split('#').next().unwrap_or("").trim();
            if data.is_empty() {
                continue;
            }
            let fields: Vec<&str> =
                data.split(|c: char| c == ',' || c.is_whitespace()).filter(|s| !s.is_empty()).collect();
            if fields.len() != 2 {
                return Err(TableError::Line {
                    line,
                    message: format!("expected 2 columns (distance m, elevation m), found {}: {data:?}", fields.len()),
                });
            }
            let mut v = [0.0; 2];
            for (k, (field, name)) in fields.iter().zip(["distance", "elevation"]).enumerate() {
                let n: f64 = field
                    .parse()
                    .map_err(|_| TableError::Line { line, message: format!("{name} {field:?} is not a number") })?;
                if !n.is_finite() {
                    return Err(TableError::Line { line, message: format!("{name} {field:?} is not finite") });
                }
                v[k] = n;
            }
            if let Some(&prev) = x.last() {
                if v[0] == prev {
                    return Err(TableError::Line {
                        line,
                        message: format!("duplicate distance {} m (also on line {last_line})", v[0]),
                    });
                }
                if v[0] < prev {
                    return Err(TableError::Line {
                        line,
                        message: format!(
                            "distance {} m is less than {prev} m on line {last_line}: distances must increase",
                            v[0]
                        ),
                    });
                }
            }
            x.push(v[0]);
            y.push(v[1]);
            last_line = line;
        }
        if x.len() < 2 {
            return Err(TableError::TooFewPoints(x.len()));
        }
        let m = match interp {
            Interpolation::Linear => Vec::new(),
            Interpolation::CubicSpline => natural_spline(&x, &y),
        };
        Ok(TableProfile { x, y, m })
    }

    /// The table's distance range (m).
    pub fn range(&self) -> (f64, f64) {
        (self.x[0], self.x[self.x.len() - 1])
    }

    /// Elevation (m) and slope at distance `x` (m); ends held. Generic over the [`Scalar`]:
    /// with `x` a dual number carrying the rate ds/dt = v, the slope carries its time rate y″ v
    /// (0 on a linear table and beyond the ends; at a node, where a linear table's slope jumps,
    /// the interval to the right).
    pub fn eval<S: Scalar>(&self, x: S) -> (S, S) {
        let n = self.x.len();
        let zero = S::from(0.0);
        if !(x > self.x[0]) {
            return (S::from(self.y[0]), zero);
        }
        if x >= self.x[n - 1] {
            return (S::from(self.y[n - 1]), zero);
        }
        // Interval i: x_i ≤ x < x_{i+1}.
        let xr = x.re();
        let i = self.x.partition_point(|&xi| xi <= xr) - 1;
        let (x0, x1, y0, y1) = (self.x[i], self.x[i + 1], self.y[i], self.y[i + 1]);
        let h = x1 - x0;
        if self.m.is_empty() {
            let s = (y1 - y0) / h;
            return ((x - x0) * s + y0, S::from(s));
        }
        let (m0, m1) = (self.m[i], self.m[i + 1]);
        let (t, u) = (x - x0, S::from(x1) - x);
        let (c0, c1) = (y0 / h - m0 * h / 6.0, y1 / h - m1 * h / 6.0);
        let y = (u * m0 * u * u + t * m1 * t * t) / (6.0 * h) + u * c0 + t * c1;
        let dy = (t * m1 * t - u * m0 * u) / (2.0 * h) - c0 + c1;
        (y, dy)
    }
}

impl RoadProfile for TableProfile {
    fn eval(&self, x: f64) -> (f64, f64) {
        TableProfile::eval(self, x)
    }
}

/// Second derivatives M_i of the natural cubic spline (M_0 = M_{n−1} = 0) by the Thomas
/// algorithm on h_{i−1} M_{i−1} + 2 (h_{i−1} + h_i) M_i + h_i M_{i+1} = 6 (Δ_i − Δ_{i−1}).
fn natural_spline(x: &[f64], y: &[f64]) -> Vec<f64> {
    let n = x.len();
    let mut m = vec![0.0; n];
    if n < 3 {
        return m;
    }
    let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
    let d: Vec<f64> = (0..n - 1).map(|i| (y[i + 1] - y[i]) / h[i]).collect();
    // Forward sweep over the interior unknowns 1..n−1.
    let mut c = vec![0.0; n];
    let mut r = vec![0.0; n];
    for i in 1..n - 1 {
        let diag = 2.0 * (h[i - 1] + h[i]) - h[i - 1] * c[i - 1];
        c[i] = h[i] / diag;
        r[i] = (6.0 * (d[i] - d[i - 1]) - h[i - 1] * r[i - 1]) / diag;
    }
    for i in (1..n - 1).rev() {
        m[i] = r[i] - c[i] * m[i + 1];
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    fn err(text: &str) -> String {
        TableProfile::parse(text, Interpolation::Linear).unwrap_err().to_string()
    }

    #[test]
    fn parses_comments_commas_and_whitespace() {
        let t = "# distance m, elevation m\n\n0, 0.0\n1.0\t0.1  # a note\n 2 ,0.3\n3 0.0\n";
        let p = TableProfile::parse(t, Interpolation::Linear).unwrap();
        assert_eq!(p.range(), (0.0, 3.0));
        let (y, s) = p.eval(1.5f64);
        assert!((y - 0.2).abs() < 1e-15 && (s - 0.2).abs() < 1e-15);
        // Held ends.
        assert_eq!(p.eval(-5.0), (0.0, 0.0));
        assert_eq!(p.eval(10.0), (0.0, 0.0));
        assert_eq!(p.eval(2.0).0, 0.3);
    }

    #[test]
    fn bad_tables_give_clear_errors() {
        assert_eq!(err("0 0\n1 x\n"), "road profile line 2: elevation \"x\" is not a number");
        assert_eq!(err("0 0\n# c\n1 0\n1 0.5\n"), "road profile line 4: duplicate distance 1 m (also on line 3)");
        assert!(err("0 0\n2 0\n1 0\n").starts_with("road profile line 3: distance 1 m is less than 2 m on line 2"));
        assert_eq!(err("0 0\n1 inf\n"), "road profile line 2: elevation \"inf\" is not finite");
        assert_eq!(err("0 NaN\n"), "road profile line 1: elevation \"NaN\" is not finite");
        assert!(err("0 0 0\n").starts_with("road profile line 1: expected 2 columns"));
        assert_eq!(err("# nothing\n5 0\n"), "road profile needs at least 2 points, found 1");
        assert_eq!(err(""), "road profile needs at least 2 points, found 0");
        assert!(err("distance elevation\n0 0\n").contains("distance \"distance\" is not a number"));
        let e = TableProfile::from_file(Path::new("/nonexistent/profile.csv"), Interpolation::Linear).unwrap_err();
        assert!(matches!(e, TableError::Io { .. }));
        assert!(e.to_string().starts_with("cannot read road profile /nonexistent/profile.csv: "), "{e}");
    }

    /// Natural spline through (0,0), (1,1), (2,0): M1 = −3 from 4 M1 = 6 (−1 − 1); at x = 0.5,
    /// S = M1 t³/6 + (y1 − M1/6) t = −0.0625 + 0.75 = 0.6875, S'(0) = y1 − M1/6 = 1.5.
    #[test]
    fn natural_spline_hand_computed() {
        let p = TableProfile::parse("0 0\n1 1\n2 0\n", Interpolation::CubicSpline).unwrap();
        assert!((p.eval(0.5f64).0 - 0.6875).abs() < 1e-15);
        assert!((p.eval(1.5f64).0 - 0.6875).abs() < 1e-15);
        assert!((p.eval(1e-12f64).1 - 1.5).abs() < 1e-9);
        assert!((p.eval(1.0f64).0 - 1.0).abs() < 1e-15);
        assert!(p.eval(1.0f64).1.abs() < 1e-15);
    }

    /// A fine table of a smooth function: spline error O(h⁴), slope continuous at the nodes.
    #[test]
    fn spline_of_a_sine() {
        let text: String = (0..=200).map(|i| format!("{} {}\n", i as f64 * 0.05, (i as f64 * 0.05).sin())).collect();
        let p = TableProfile::parse(&text, Interpolation::CubicSpline).unwrap();
        for x in [2.0123, 5.5, 7.77] {
            let (y, s) = p.eval(x);
            assert!((y - f64::sin(x)).abs() < 1e-6, "{x}");
            assert!((s - f64::cos(x)).abs() < 1e-4, "{x}");
        }
        let node = 3.0f64;
        let (l, r) = (p.eval(node - 1e-9).1, p.eval(node + 1e-9).1);
        assert!((l - r).abs() < 1e-7);
    }

    /// On a dual number the real part is the `f64` evaluation bit for bit; the slope's rate is
    /// y″ v: 0 on a linear table, the spline's y″ = (M_i (x_{i+1} − x) + M_{i+1} (x − x_i))/h_i
    /// times v (for the table of the hand-computed spline above, M = (0, −3, 0)).
    #[test]
    fn dual_evaluation_gives_the_same_values_and_the_slope_rate() {
        use crate::physics::scalar::jet;
        let linear = TableProfile::parse("0 0\n1 1\n2 0\n", Interpolation::Linear).unwrap();
        let spline = TableProfile::parse("0 0\n1 1\n2 0\n", Interpolation::CubicSpline).unwrap();
        let v = 2.0;
        for i in 0..100 {
            let x = -0.5 + 0.031 * i as f64;
            for p in [&linear, &spline] {
                let (y, dy) = p.eval(x);
                let (yd, dyd) = p.eval(jet(x, v));
                assert_eq!((y.to_bits(), dy.to_bits()), (yd.re.to_bits(), dyd.re.to_bits()), "x = {x}");
                assert!((yd.eps - dy * v).abs() <= 1e-12 * v, "x = {x}: {} vs {}", yd.eps, dy * v);
            }
            assert_eq!(linear.eval(jet(x, v)).1.eps, 0.0);
            let m = if x <= 0.0 || x >= 2.0 {
                0.0
            } else if x < 1.0 {
                -3.0 * x
            } else {
                -3.0 * (2.0 - x)
            };
            assert!((spline.eval(jet(x, v)).1.eps - m * v).abs() < 1e-12, "x = {x}");
        }
    }
}
