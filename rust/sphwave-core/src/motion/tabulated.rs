//! A piston following a table of (time, displacement, velocity) samples: the paddle motion
//! of any law the caller integrates itself (the exact solitary wave's, irregular seas'),
//! docs/formulation.md, "Wave makers".
//!
//! On [t_i, t_{i+1}], h = t_{i+1} - t_i, s = (t - t_i) / h, the displacement is the cubic
//! Hermite interpolant of (X_i, U_i) and (X_{i+1}, U_{i+1}) and the velocity its exact
//! derivative:
//!
//! ```text
//! X(t) = (2s^3 - 3s^2 + 1) X_i + (s^3 - 2s^2 + s) h U_i + (3s^2 - 2s^3) X_{i+1} + (s^3 - s^2) h U_{i+1}
//! U(t) = [6 (s - s^2) (X_{i+1} - X_i) / h] + (3s^2 - 4s + 1) U_i + (3s^2 - 2s) U_{i+1}
//! ```
//!
//! so X and U are continuous, equal (X_i, U_i) at the nodes, and the error of a smooth motion
//! sampled at spacing h is O(h^4) in X and O(h^3) in U. Before the first sample the paddle
//! rests at X_0 (U = 0), after the last at X_N (U = 0): a table that starts and ends at rest
//! (U_0 = U_N = 0) is continuous in X and U for all t. A pure function of t and the table.

use super::Motion;
use crate::error::{Result, SphError};
use crate::Vec2;

/// A horizontal piston motion interpolated from samples (t_i, X_i, U_i).
#[derive(Debug, Clone, PartialEq)]
pub struct TabulatedPiston {
    time: Vec<f64>,
    displacement: Vec<f64>,
    velocity: Vec<f64>,
}

fn check_finite(name: &str, values: &[f64], unit: &str) -> Result<()> {
    match values.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(i) => Err(SphError::invalid(
            name,
            format!(
                "{name}[{i}] must be a finite number ({unit}), got {}",
                values[i]
            ),
        )),
    }
}

impl TabulatedPiston {
    /// Builds the motion from at least 2 samples: times t_i (s, finite, strictly
    /// increasing), displacements X_i (m, finite) and velocities U_i (m/s, finite), three
    /// lists of the same length.
    pub fn new(time: Vec<f64>, displacement: Vec<f64>, velocity: Vec<f64>) -> Result<Self> {
        let n = time.len();
        if n < 2 {
            return Err(SphError::invalid(
                "time",
                format!("the table needs at least 2 samples, got {n}"),
            ));
        }
        if displacement.len() != n || velocity.len() != n {
            return Err(SphError::invalid(
                "displacement",
                format!(
                    "time, displacement and velocity must be lists of the same length, got \
                     {n}, {} and {}",
                    displacement.len(),
                    velocity.len()
                ),
            ));
        }
        check_finite("time", &time, "s")?;
        check_finite("displacement", &displacement, "m")?;
        check_finite("velocity", &velocity, "m/s")?;
        if let Some(i) = time.windows(2).position(|w| w[1] <= w[0]) {
            return Err(SphError::invalid(
                "time",
                format!(
                    "times must be strictly increasing, got time[{}] = {} after time[{i}] = {}",
                    i + 1,
                    time[i + 1],
                    time[i]
                ),
            ));
        }
        Ok(TabulatedPiston {
            time,
            displacement,
            velocity,
        })
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.time.len()
    }

    /// Always false: a table has at least 2 samples.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// (X (m), U (m/s)) at time t (s).
    pub fn at(&self, t: f64) -> (f64, f64) {
        let n = self.time.len();
        if t.is_nan() || t < self.time[0] {
            return (self.displacement[0], 0.0);
        }
        if t >= self.time[n - 1] {
            let u = if t == self.time[n - 1] {
                self.velocity[n - 1]
            } else {
                0.0
            };
            return (self.displacement[n - 1], u);
        }
        // the interval [t_i, t_{i+1}) holding t: t_i <= t < t_{i+1}, 0 <= i <= n - 2
        let i = self.time.partition_point(|&ti| ti <= t) - 1;
        let h = self.time[i + 1] - self.time[i];
        let s = (t - self.time[i]) / h;
        let (x0, x1) = (self.displacement[i], self.displacement[i + 1]);
        let (u0, u1) = (self.velocity[i], self.velocity[i + 1]);
        let s2 = s * s;
        let s3 = s2 * s;
        let x = (2.0 * s3 - 3.0 * s2 + 1.0) * x0
            + (s3 - 2.0 * s2 + s) * h * u0
            + (3.0 * s2 - 2.0 * s3) * x1
            + (s3 - s2) * h * u1;
        let u = 6.0 * (s - s2) * (x1 - x0) / h
            + (3.0 * s2 - 4.0 * s + 1.0) * u0
            + (3.0 * s2 - 2.0 * s) * u1;
        (x, u)
    }
}

impl Motion for TabulatedPiston {
    fn displacement(&self, t: f64) -> Vec2 {
        Vec2::new(self.at(t).0, 0.0)
    }
    fn velocity(&self, t: f64) -> Vec2 {
        Vec2::new(self.at(t).1, 0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::GoringPiston;

    /// The Goring law sampled every `h` seconds over [0, 2 T].
    fn sampled(p: &GoringPiston, h: f64) -> TabulatedPiston {
        let n = (2.0 * p.duration() / h).ceil() as usize;
        let time: Vec<f64> = (0..=n).map(|i| i as f64 * h).collect();
        let x = time.iter().map(|&t| p.position(t)).collect();
        let u = time.iter().map(|&t| p.speed(t)).collect();
        TabulatedPiston::new(time, x, u).unwrap()
    }

    /// Largest errors (X, U) between the nodes, relative to the stroke and the peak speed.
    fn errors(p: &GoringPiston, table: &TabulatedPiston) -> (f64, f64) {
        let (mut ex, mut eu) = (0.0f64, 0.0f64);
        let umax = p.speed(0.5 * p.duration());
        for w in table.time.windows(2) {
            for f in [0.25, 0.5, 0.8] {
                let t = w[0] + f * (w[1] - w[0]);
                let (x, u) = table.at(t);
                ex = ex.max((x - p.position(t)).abs() / p.stroke());
                eu = eu.max((u - p.speed(t)).abs() / umax);
            }
        }
        (ex, eu)
    }

    #[test]
    fn exact_at_the_nodes() {
        let p = GoringPiston::new(0.15, 0.3, 9.81).unwrap();
        let table = sampled(&p, 0.01);
        for i in 0..table.len() {
            let (x, u) = table.at(table.time[i]);
            assert_eq!(x, table.displacement[i], "node {i}");
            assert_eq!(u, table.velocity[i], "node {i}");
        }
    }

    /// Halving the spacing divides the error by 2^4 in X and 2^3 in U (fourth and third
    /// order), and the table follows the law closely at a 10 ms spacing.
    #[test]
    fn reproduces_a_smooth_motion_to_its_order() {
        let p = GoringPiston::new(0.15, 0.3, 9.81).unwrap();
        let coarse = errors(&p, &sampled(&p, 0.04));
        let fine = errors(&p, &sampled(&p, 0.02));
        let (ox, ou) = ((coarse.0 / fine.0).log2(), (coarse.1 / fine.1).log2());
        assert!(
            (3.7..4.4).contains(&ox),
            "order in X {ox}: {coarse:?} {fine:?}"
        );
        assert!(
            (2.7..3.4).contains(&ou),
            "order in U {ou}: {coarse:?} {fine:?}"
        );
        let (ex, eu) = errors(&p, &sampled(&p, 0.01));
        assert!(ex < 1e-6 && eu < 1e-4, "{ex} {eu}");
    }

    #[test]
    fn rests_before_and_after_the_table() {
        let table = TabulatedPiston::new(
            vec![1.0, 2.0, 3.0],
            vec![0.5, 0.7, 0.9],
            vec![0.1, 0.2, 0.3],
        )
        .unwrap();
        assert_eq!(table.at(0.0), (0.5, 0.0));
        assert_eq!(table.at(f64::NEG_INFINITY), (0.5, 0.0));
        assert_eq!(table.at(f64::NAN), (0.5, 0.0));
        assert_eq!(table.at(3.0), (0.9, 0.3));
        assert_eq!(table.at(3.5), (0.9, 0.0));
        assert_eq!(table.at(f64::INFINITY), (0.9, 0.0));
        // velocity is the derivative of the displacement between the nodes
        let e = 1e-6;
        for t in [1.1, 1.5, 2.3, 2.9] {
            let numeric = (table.at(t + e).0 - table.at(t - e).0) / (2.0 * e);
            assert!((numeric - table.at(t).1).abs() < 1e-8, "t {t}");
        }
    }

    #[test]
    fn rejects_bad_tables() {
        let bad = |t: Vec<f64>, x: Vec<f64>, u: Vec<f64>| match TabulatedPiston::new(t, x, u) {
            Err(SphError::InvalidInput { name, message }) => format!("{name}: {message}"),
            other => panic!("accepted: {other:?}"),
        };
        assert!(
            bad(vec![0.0], vec![0.0], vec![0.0]).starts_with("time: the table needs at least 2")
        );
        assert!(bad(vec![0.0, 1.0], vec![0.0], vec![0.0, 0.0]).starts_with("displacement: time,"));
        assert!(bad(vec![0.0, 1.0], vec![0.0, 1.0], vec![0.0]).contains("got 2, 2 and 1"));
        assert!(bad(vec![0.0, f64::NAN], vec![0.0; 2], vec![0.0; 2]).starts_with("time: time[1]"));
        assert!(bad(vec![0.0, 1.0], vec![0.0, f64::INFINITY], vec![0.0; 2])
            .starts_with("displacement: displacement[1] must be a finite"));
        assert!(bad(vec![0.0, 1.0], vec![0.0; 2], vec![f64::NAN, 0.0]).starts_with("velocity:"));
        let msg = bad(vec![0.0, 1.0, 1.0], vec![0.0; 3], vec![0.0; 3]);
        assert!(
            msg.contains("strictly increasing, got time[2] = 1 after time[1] = 1"),
            "{msg}"
        );
        assert!(bad(vec![0.0, -1.0], vec![0.0; 2], vec![0.0; 2]).contains("strictly increasing"));
    }
}
