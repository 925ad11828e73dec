//! Zero crossings, turning points, half-periods and the amplitude envelope of a sampled run.
//!
//! Events are located between samples by local interpolation, not by picking the nearest
//! sample: a cubic through four neighbouring samples, or the cubic Hermite interpolant of
//! position and velocity when the velocity is known. Either way the located times carry an
//! O(dt^4) error on smooth data, so a period measured from a run at dt = 0.01 is limited
//! by the integrator, not by the analysis.
//!
//! Input conventions, shared by every function here:
//! - `tau` must increase strictly; a sample where it does not, or where any value is NaN
//!   or infinite, splits the data into independent segments (no event spans the gap).
//! - Slices of different lengths are read up to the shortest one.
//! - A sample that is exactly zero is an event at that sample when the signs on its two
//!   sides differ, or when it sits at the start or end of a segment (so a release from
//!   rest, v = 0 at tau = 0, is a turning point).

/// Times where `x` changes sign, interpolated by a cubic through the four samples around
/// each sign change (a quadratic or a line where fewer valid neighbours exist).
pub fn zero_crossings(tau: &[f64], x: &[f64]) -> Vec<f64> {
    sign_events(tau, x)
        .into_iter()
        .map(|event| match event {
            SignEvent::At(i) => tau[i],
            SignEvent::Between(i) => local_polynomial_root(tau, x, i),
        })
        .collect()
}

/// Times where `x` changes sign, interpolated by the cubic Hermite polynomial of `x` and its
/// derivative `v` over the bracketing step (falls back to [`zero_crossings`]'s rule where a
/// velocity is not finite).
pub fn zero_crossings_with_velocity(tau: &[f64], x: &[f64], v: &[f64]) -> Vec<f64> {
    sign_events(tau, x)
        .into_iter()
        .map(|event| match event {
            SignEvent::At(i) => tau[i],
            SignEvent::Between(i) => match Hermite::on_step(tau, x, v, i) {
                Some(h) => h.root(),
                None => local_polynomial_root(tau, x, i),
            },
        })
        .collect()
}

/// Turning points (tau, x) where the velocity `v` changes sign.
///
/// The time is the root of a cubic through four neighbouring velocity samples; the
/// position there comes from the cubic Hermite interpolant of (x, v) on that step, so both
/// are O(dt^4) on smooth data (the position error is at most dt^4 max|x''''| / 384).
pub fn turning_points(tau: &[f64], x: &[f64], v: &[f64]) -> Vec<(f64, f64)> {
    let n = tau.len().min(x.len()).min(v.len());
    let (tau, x, v) = (&tau[..n], &x[..n], &v[..n]);
    sign_events(tau, v)
        .into_iter()
        .filter_map(|event| match event {
            SignEvent::At(i) => x[i].is_finite().then_some((tau[i], x[i])),
            SignEvent::Between(i) => {
                let t = local_polynomial_root(tau, v, i);
                let h = Hermite::on_step(tau, x, v, i)?;
                Some((t, h.value_at(t)))
            }
        })
        .collect()
}

/// The amplitude envelope: (tau, |x|) at each turning point.
pub fn envelope(tau: &[f64], x: &[f64], v: &[f64]) -> Vec<(f64, f64)> {
    turning_points(tau, x, v)
        .into_iter()
        .map(|(t, xt)| (t, xt.abs()))
        .collect()
}

/// Half-period series from consecutive zero crossings: (mid time, `c[i+1] - c[i]`).
///
/// Pairs that are not finite and increasing are skipped.
pub fn half_periods(crossings: &[f64]) -> Vec<(f64, f64)> {
    spaced_differences(crossings, 1)
}

/// Full-period series from every other zero crossing: (mid time, `c[i+2] - c[i]`).
///
/// Pairs that are not finite and increasing are skipped.
pub fn periods(crossings: &[f64]) -> Vec<(f64, f64)> {
    spaced_differences(crossings, 2)
}

fn spaced_differences(c: &[f64], gap: usize) -> Vec<(f64, f64)> {
    c.iter()
        .zip(c.iter().skip(gap))
        .filter(|(a, b)| a.is_finite() && b.is_finite() && b > a)
        .map(|(&a, &b)| (0.5 * (a + b), b - a))
        .collect()
}

/// Where a sign change was found: strictly between samples i and i+1, or at sample i.
#[derive(Debug, Clone, Copy, PartialEq)]
enum SignEvent {
    Between(usize),
    At(usize),
}

/// Scans `y` for sign changes, following the conventions of the module doc.
fn sign_events(tau: &[f64], y: &[f64]) -> Vec<SignEvent> {
    let n = tau.len().min(y.len());
    let mut events = Vec::new();
    // Last sample of the current segment, and its last nonzero sample (index, sign).
    let mut prev: Option<usize> = None;
    let mut last_sign: Option<(usize, f64)> = None;
    let mut zero_run: Option<usize> = None;
    for i in 0..n {
        let valid = tau[i].is_finite() && y[i].is_finite();
        let continues = valid && prev.is_some_and(|p| tau[i] > tau[p]);
        if !continues {
            // Segment ends: a pending zero run touches its end and counts.
            events.extend(zero_run.take().map(SignEvent::At));
            last_sign = None;
            prev = None;
            if !valid {
                continue;
            }
        }
        prev = Some(i);
        if y[i] == 0.0 {
            zero_run.get_or_insert(i);
            continue;
        }
        let s = y[i].signum();
        if let Some(z) = zero_run.take() {
            if last_sign.is_none_or(|(_, ls)| ls != s) {
                events.push(SignEvent::At(z));
            }
        } else if let Some((j, ls)) = last_sign {
            if j + 1 == i && ls != s {
                events.push(SignEvent::Between(j));
            }
        }
        last_sign = Some((i, s));
    }
    events.extend(zero_run.map(SignEvent::At));
    events
}

/// Root in (tau[i], tau[i+1]) of the interpolating polynomial through the valid samples
/// i-1..=i+2 (fewer at segment edges). Samples i and i+1 are valid and of opposite sign.
fn local_polynomial_root(tau: &[f64], y: &[f64], i: usize) -> f64 {
    let n = tau.len().min(y.len());
    let usable = |j: usize| j < n && tau[j].is_finite() && y[j].is_finite();
    let first = if i >= 1 && usable(i - 1) && tau[i - 1] < tau[i] {
        i - 1
    } else {
        i
    };
    let last = if usable(i + 2) && tau[i + 2] > tau[i + 1] {
        i + 2
    } else {
        i + 1
    };
    let (ts, ys) = (&tau[first..=last], &y[first..=last]);
    let f = |t: f64| lagrange(ts, ys, t);
    bracketed_root(f, tau[i], tau[i + 1], y[i], y[i + 1])
}

/// Value at t of the polynomial through the points (ts[k], ys[k]) (at most a few points).
fn lagrange(ts: &[f64], ys: &[f64], t: f64) -> f64 {
    let mut sum = 0.0;
    for (k, (&tk, &yk)) in ts.iter().zip(ys).enumerate() {
        let mut basis = 1.0;
        for (j, &tj) in ts.iter().enumerate() {
            if j != k {
                basis *= (t - tj) / (tk - tj);
            }
        }
        sum += yk * basis;
    }
    sum
}

/// The cubic Hermite interpolant of position and velocity over one step [t0, t0 + h].
#[derive(Debug, Clone, Copy)]
struct Hermite {
    t0: f64,
    t1: f64,
    h: f64,
    x0: f64,
    x1: f64,
    m0: f64,
    m1: f64,
}

impl Hermite {
    /// The interpolant on [tau[i], tau[i+1]], if all its inputs are finite.
    fn on_step(tau: &[f64], x: &[f64], v: &[f64], i: usize) -> Option<Hermite> {
        let get = |s: &[f64], j: usize| s.get(j).copied().filter(|y| y.is_finite());
        let (t0, t1) = (get(tau, i)?, get(tau, i + 1)?);
        let h = t1 - t0;
        (h > 0.0).then_some(())?;
        Some(Hermite {
            t0,
            t1,
            h,
            x0: get(x, i)?,
            x1: get(x, i + 1)?,
            m0: h * get(v, i)?,
            m1: h * get(v, i + 1)?,
        })
    }

    fn value(&self, s: f64) -> f64 {
        let (s2, s3) = (s * s, s * s * s);
        (2.0 * s3 - 3.0 * s2 + 1.0) * self.x0
            + (s3 - 2.0 * s2 + s) * self.m0
            + (-2.0 * s3 + 3.0 * s2) * self.x1
            + (s3 - s2) * self.m1
    }

    fn value_at(&self, t: f64) -> f64 {
        self.value((t - self.t0) / self.h)
    }

    /// The sign change of x0, x1 inside the step (they are of opposite sign).
    fn root(&self) -> f64 {
        let s = bracketed_root(|s| self.value(s), 0.0, 1.0, self.x0, self.x1);
        // t0 + h rounds past t1 when |t0| dwarfs t1: keep the root inside its step.
        (self.t0 + self.h * s).clamp(self.t0, self.t1)
    }
}

/// Root of f in [lo, hi] given f(lo) = flo and f(hi) = fhi of opposite signs:
/// the Illinois variant of regula falsi, with a bisection whenever it stalls.
fn bracketed_root<F: Fn(f64) -> f64>(
    f: F,
    mut lo: f64,
    mut hi: f64,
    mut flo: f64,
    mut fhi: f64,
) -> f64 {
    let mut side = 0i8;
    for _ in 0..200 {
        let width = hi - lo;
        if width <= 4.0 * f64::EPSILON * lo.abs().max(hi.abs()) {
            break;
        }
        let mut t = hi - fhi * width / (fhi - flo);
        if !(t > lo && t < hi) {
            t = 0.5 * lo + 0.5 * hi; // (lo + hi) / 2 can overflow
        }
        let ft = f(t);
        if ft == 0.0 || !ft.is_finite() {
            return t;
        }
        if (ft > 0.0) == (fhi > 0.0) {
            hi = t;
            fhi = ft;
            if side == 1 {
                flo *= 0.5;
            }
            side = 1;
        } else {
            lo = t;
            flo = ft;
            if side == -1 {
                fhi *= 0.5;
            }
            side = -1;
        }
    }
    if flo.abs() < fhi.abs() {
        lo
    } else {
        hi
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// Samples of A cos(w t + phase) and its derivative on t = t0 + k dt.
    fn sinusoid(amp: f64, w: f64, phase: f64, dt: f64, n: usize) -> [Vec<f64>; 3] {
        let tau: Vec<f64> = (0..n).map(|k| k as f64 * dt).collect();
        let x = tau.iter().map(|t| amp * (w * t + phase).cos()).collect();
        let v = tau
            .iter()
            .map(|t| -amp * w * (w * t + phase).sin())
            .collect();
        [tau, x, v]
    }

    /// Largest error of the interior crossings of cos(w t) + 0.3 over 0 <= t <= 80 (the
    /// offset keeps the fourth derivative nonzero at the roots; for a pure cosine it
    /// vanishes there and the error is O(dt^5)).
    fn crossing_error(dt: f64, with_velocity: bool) -> f64 {
        let (w, offset) = (1.3, 0.3);
        let n = (80.0 / dt).round() as usize + 1;
        let tau: Vec<f64> = (0..n).map(|k| k as f64 * dt).collect();
        let x: Vec<f64> = tau.iter().map(|t| (w * t).cos() + offset).collect();
        let v: Vec<f64> = tau.iter().map(|t| -w * (w * t).sin()).collect();
        let base = (-offset).acos();
        let mut exact: Vec<f64> = (0..20)
            .flat_map(|k| [base + 2.0 * PI * k as f64, 2.0 * PI * (k + 1) as f64 - base])
            .map(|phase| phase / w)
            .collect();
        exact.retain(|&t| t < 80.0);
        let c = if with_velocity {
            zero_crossings_with_velocity(&tau, &x, &v)
        } else {
            zero_crossings(&tau, &x)
        };
        assert_eq!(c.len(), exact.len());
        c.iter()
            .zip(&exact)
            .filter(|(_, &e)| e > 1.0 && e < 79.0)
            .map(|(t, e)| (t - e).abs())
            .fold(0.0, f64::max)
    }

    #[test]
    fn crossings_are_fourth_order() {
        // Measured: dt = 0.1 -> 1.6e-6 (cubic) and 1.8e-7 (Hermite); each halving / 16.
        for (with_velocity, bound) in [(false, 2e-6), (true, 2e-7)] {
            let coarse = crossing_error(0.1, with_velocity);
            let fine = crossing_error(0.05, with_velocity);
            let order = (coarse / fine).log2();
            assert!(
                order > 3.8 && order < 4.2,
                "order {order} (velocity: {with_velocity})"
            );
            assert!(coarse < bound, "error {coarse} at dt = 0.1");
        }
    }

    #[test]
    fn turning_points_and_envelope_of_a_cosine() {
        let (amp, w) = (0.7, 2.0_f64.sqrt());
        let [tau, x, v] = sinusoid(amp, w, 0.0, 0.01, 3000);
        let tp = turning_points(&tau, &x, &v);
        // Release from rest: tau = 0 is the first turning point, at exactly +amp.
        assert_eq!(tp[0], (0.0, amp));
        assert_eq!(tp.len(), (30.0 * w / PI).floor() as usize + 1);
        for (k, &(t, xt)) in tp.iter().enumerate() {
            assert!((t - k as f64 * PI / w).abs() < 1e-9, "turning time {k}");
            let want = if k % 2 == 0 { amp } else { -amp };
            // Hermite error bound dt^4 max|x''''| / 384 = 7.3e-11 here.
            assert!((xt - want).abs() < 7.3e-11, "turning value {k}: {xt}");
        }
        let env = envelope(&tau, &x, &v);
        assert!(env.iter().all(|&(_, a)| (a - amp).abs() < 7.3e-11));
    }

    #[test]
    fn half_periods_and_periods() {
        let w = 2.0_f64.sqrt();
        let [tau, x, v] = sinusoid(1.0, w, 0.3, 0.005, 20000);
        let c = zero_crossings_with_velocity(&tau, &x, &v);
        let hp = half_periods(&c);
        assert_eq!(hp.len(), c.len() - 1);
        assert!(hp.iter().all(|&(_, h)| (h - PI / w).abs() < 1e-11));
        assert!((hp[0].0 - 0.5 * (c[0] + c[1])).abs() < 1e-15);
        let p = periods(&c);
        assert_eq!(p.len(), c.len() - 2);
        assert!(p.iter().all(|&(_, t)| (t - 2.0 * PI / w).abs() < 1e-11));
        assert_eq!(
            half_periods(&[1.0, f64::NAN, 3.0, 2.0, 4.0]),
            vec![(3.0, 2.0)]
        );
    }

    #[test]
    fn exact_zero_samples() {
        // sin(t) at t = k pi/2 hits zero exactly only at t = 0; use a triangle instead.
        let tau = [0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        let x = [0.0, 1.0, 0.0, -1.0, 0.0, 0.0, 1.0];
        // Start of data counts; a zero between + and - counts; the run 4..=5 between - and +
        // counts once, at its first sample.
        assert_eq!(zero_crossings(&tau, &x), vec![0.0, 2.0, 4.0]);
        // A touch without a sign change (+, 0, +) is not a crossing.
        assert!(zero_crossings(&tau[..3], &[1.0, 0.0, 1.0]).is_empty());
        // End of data counts.
        assert_eq!(zero_crossings(&tau[..2], &[1.0, 0.0]), vec![1.0]);
    }

    #[test]
    fn degenerate_inputs_do_not_panic() {
        assert!(zero_crossings(&[], &[]).is_empty());
        assert!(zero_crossings(&[0.0], &[1.0]).is_empty());
        assert!(turning_points(&[0.0, 1.0], &[1.0], &[0.5, -0.5]).is_empty());
        assert!(envelope(&[], &[], &[]).is_empty());
        assert!(half_periods(&[]).is_empty() && periods(&[1.0, 2.0]).is_empty());
        // Two samples: a straight line is all there is.
        assert_eq!(zero_crossings(&[0.0, 1.0], &[-1.0, 3.0]), vec![0.25]);
        // NaN splits the data: no crossing is reported across it, and the one after it is
        // the root of the quadratic through (2, -1), (3, -1), (4, 1): 3 + (sqrt 5 - 1) / 2.
        let tau = [0.0, 1.0, 2.0, 3.0, 4.0];
        let c = zero_crossings(&tau, &[1.0, f64::NAN, -1.0, -1.0, 1.0]);
        assert_eq!(c.len(), 1);
        assert!((c[0] - (2.5 + 1.25_f64.sqrt())).abs() < 1e-15);
        assert!(zero_crossings(&tau, &[f64::NAN; 5]).is_empty());
        // Time going backwards splits the data too.
        assert!(zero_crossings(&[0.0, 1.0, 0.5], &[1.0, 1.0, -1.0]).is_empty());
        let c = zero_crossings_with_velocity(&tau, &[1.0, -1.0, 1.0, 1.0, 1.0], &[f64::NAN; 5]);
        assert_eq!(c.len(), 2);
    }
}
