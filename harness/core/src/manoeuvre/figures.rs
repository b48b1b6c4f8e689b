//! The standard manoeuvres' figures, after ITTC recommended procedure 7.5-04-02-01
//! (manoeuvring trial code), computed from a run's recorded series.
//!
//! One rule for everyone: `auv-cosim run` prints these figures, Python's `Result.metrics` holds
//! them and a sweep reports them as outputs, all through [`turning_circle`] and [`zigzag`].
//!
//! Every figure is measured from the **execute**: the first recorded instant at which the
//! command (rudder or plane) differs from its first value, in the steady straight run before it,
//! with the approach speed `U0` and the heading `ψ0` there. "Along" is the distance in the
//! direction of `ψ0`, "across" the distance perpendicular to it, positive towards the side of
//! the turn, so every turning-circle distance is positive whichever way the vehicle turns
//! (AuvPlant's positive rudder turns it to port). Angles are in rad, headings unwrapped first.
//!
//! **Turning circle** (the command held after the execute):
//! - `advance`, `transfer`: along and across at 90° of heading change; `tactical_diameter`:
//!   across at 180°; `time_to_90`, `time_to_180`: from the execute (each linearly interpolated
//!   between the two samples around the crossing);
//! - over the last whole turn of the run (360° of heading change, which must start at least
//!   180° after the execute, so the run needs 540°): `steady_turning_diameter` of the circle
//!   fitted to the track (least squares, Kåsa), `steady_speed` (track length over time),
//!   `speed_loss` = 1 − steady_speed/U0, `steady_yaw_rate` = 2π over the turn's duration, and
//!   `drift_angle`: the mean angle between the heading and the track, positive with the bow
//!   pointing into the turn.
//!
//! **Zigzag δ/ψ** (horizontal, the rudder against the heading; or vertical, the stern plane
//! against the pitch): the command's changes are its executes (the first is the execute, then
//! the first reversal, the second, ...). With `d` the way the angle first turns:
//! - `initial_turning_time`: from the execute until `d·(ψ − ψ0)` first reaches the check angle;
//! - `first_overshoot`: the largest `d·(ψ − ψ0)` between the first and the second reversal,
//!   minus the check angle; `second_overshoot`: the largest `−d·(ψ − ψ0)` between the second
//!   and the third reversal, minus the check angle;
//! - `period`: from the execute to the third execute (the second reversal), when the command
//!   is back on its first side: one full cycle.
//!
//! A figure the run does not reach (too short, or never turning far enough) is `None`.

use auv_numerics::angle::wrap;
use std::f64::consts::{PI, TAU};

/// The manoeuvres, each with its figures' names and units (the names a sweep output uses).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    TurningCircle,
    Zigzag,
}

impl Kind {
    pub const ALL: [(&'static str, Kind); 2] = [
        ("turning_circle", Kind::TurningCircle),
        ("zigzag", Kind::Zigzag),
    ];

    pub fn name(self) -> &'static str {
        match self {
            Kind::TurningCircle => "turning_circle",
            Kind::Zigzag => "zigzag",
        }
    }

    /// The figures, in the order of [`Figures::values`]: name and SI unit.
    pub fn figures(self) -> &'static [(&'static str, &'static str)] {
        match self {
            Kind::TurningCircle => &[
                ("advance", "m"),
                ("transfer", "m"),
                ("tactical_diameter", "m"),
                ("time_to_90", "s"),
                ("time_to_180", "s"),
                ("steady_turning_diameter", "m"),
                ("steady_speed", "m/s"),
                ("speed_loss", "1"),
                ("steady_yaw_rate", "rad/s"),
                ("drift_angle", "rad"),
            ],
            Kind::Zigzag => &[
                ("initial_turning_time", "s"),
                ("first_overshoot", "rad"),
                ("second_overshoot", "rad"),
                ("period", "s"),
            ],
        }
    }
}

/// One manoeuvre's figures, in the order of [`Kind::figures`].
#[derive(Debug, Clone, PartialEq)]
pub struct Figures {
    pub kind: Kind,
    pub values: Vec<Option<f64>>,
}

impl Figures {
    /// The figure called `name`, if this kind has one (`Some(None)`: not reached).
    pub fn get(&self, name: &str) -> Option<Option<f64>> {
        let i = self.kind.figures().iter().position(|(n, _)| *n == name)?;
        Some(self.values[i])
    }
}

/// A point of the horizontal track at an instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fix {
    pub t: f64,
    pub x: f64,
    pub y: f64,
}

/// A turning circle's figures and the geometry they were read from (for drawing).
#[derive(Debug, Clone, PartialEq)]
pub struct TurningCircle {
    /// Where and when the execute was, the heading and speed there.
    pub execute: Fix,
    pub heading: f64,
    pub approach_speed: f64,
    /// +1 a turn to starboard (heading increasing), −1 to port.
    pub turn: f64,
    /// The track at 90° and 180° of heading change.
    pub at_90: Option<Fix>,
    pub at_180: Option<Fix>,
    pub advance: Option<f64>,
    pub transfer: Option<f64>,
    pub tactical_diameter: Option<f64>,
    /// The circle fitted to the last whole turn: centre and diameter.
    pub steady_centre: Option<(f64, f64)>,
    pub steady_turning_diameter: Option<f64>,
    pub steady_speed: Option<f64>,
    pub steady_yaw_rate: Option<f64>,
    pub drift_angle: Option<f64>,
}

impl TurningCircle {
    /// Along and across from the execute (across positive towards the turn).
    pub fn along_across(&self, x: f64, y: f64) -> (f64, f64) {
        let (dx, dy) = (x - self.execute.x, y - self.execute.y);
        let (s, c) = self.heading.sin_cos();
        (dx * c + dy * s, self.turn * (dy * c - dx * s))
    }

    pub fn figures(&self) -> Figures {
        let since = |f: Option<Fix>| f.map(|f| f.t - self.execute.t);
        Figures {
            kind: Kind::TurningCircle,
            values: vec![
                self.advance,
                self.transfer,
                self.tactical_diameter,
                since(self.at_90),
                since(self.at_180),
                self.steady_turning_diameter,
                self.steady_speed,
                self.steady_speed.map(|u| 1.0 - u / self.approach_speed),
                self.steady_yaw_rate,
                self.drift_angle,
            ],
        }
    }
}

/// A zigzag's figures and the instants they were read at (for drawing).
#[derive(Debug, Clone, PartialEq)]
pub struct Zigzag {
    /// The angle at the execute and the check angle.
    pub reference: f64,
    pub check_angle: f64,
    /// +1 when the angle first turns upwards (to starboard, nose up), −1 downwards.
    pub first_direction: f64,
    /// The times of the command's changes: the execute, then each reversal.
    pub executes: Vec<f64>,
    /// When the angle change first reached the check angle.
    pub first_check: Option<f64>,
    /// The first and second overshoot peaks: time and angle change `ψ − ψ0` there.
    pub peaks: [Option<(f64, f64)>; 2],
}

impl Zigzag {
    pub fn figures(&self) -> Figures {
        let overshoot = |k: usize| self.peaks[k].map(|(_, change)| change.abs() - self.check_angle);
        let execute = self.executes[0];
        Figures {
            kind: Kind::Zigzag,
            values: vec![
                self.first_check.map(|t| t - execute),
                overshoot(0),
                overshoot(1),
                self.executes.get(2).map(|t| t - execute),
            ],
        }
    }
}

/// The series unwrapped: steps of more than π between samples taken the short way.
pub fn unwrapped(angle: &[f64]) -> Vec<f64> {
    let mut out = Vec::with_capacity(angle.len());
    let mut offset = 0.0;
    for (k, &a) in angle.iter().enumerate() {
        if k > 0 {
            let step = a - angle[k - 1];
            offset -= TAU * ((step + PI) / TAU).floor();
        }
        out.push(a + offset);
    }
    out
}

/// The first sample at which `command` differs from its first value.
pub fn execute_index(command: &[f64]) -> Option<usize> {
    let first = *command.first()?;
    command.iter().position(|&c| c != first)
}

/// The first instant after sample `from` at which `level_of(k)` reaches `level`, as the
/// fraction between the two samples around it: `(k − 1, f)` with f in (0, 1].
fn crossing(
    from: usize,
    n: usize,
    level: f64,
    level_of: impl Fn(usize) -> f64,
) -> Option<(usize, f64)> {
    let k = (from + 1..n).find(|&k| level_of(k) >= level)?;
    let (a, b) = (level_of(k - 1), level_of(k));
    let f = if b > a { (level - a) / (b - a) } else { 1.0 };
    Some((k - 1, f.clamp(0.0, 1.0)))
}

fn lerp(v: &[f64], (k, f): (usize, f64)) -> f64 {
    v[k] + f * (v[k + 1] - v[k])
}

/// The circle through the points in the least-squares sense of Kåsa (x² + y² + Dx + Ey + F = 0
/// fitted linearly, about the points' mean for conditioning): centre and radius.
fn fit_circle(x: &[f64], y: &[f64]) -> Option<(f64, f64, f64)> {
    let n = x.len() as f64;
    let (mx, my) = (x.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
    // Normal equations of [u v 1]·[D E F]ᵀ = −(u² + v²), u = x − mx, v = y − my.
    let mut a = [[0.0; 3]; 3];
    let mut b = [0.0; 3];
    for (&xi, &yi) in x.iter().zip(y) {
        let (u, v) = (xi - mx, yi - my);
        let row = [u, v, 1.0];
        let rhs = -(u * u + v * v);
        for i in 0..3 {
            for j in 0..3 {
                a[i][j] += row[i] * row[j];
            }
            b[i] += row[i] * rhs;
        }
    }
    let det = |m: &[[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let d = det(&a);
    if d.abs() < f64::MIN_POSITIVE || !d.is_finite() {
        return None;
    }
    // Cramer's rule.
    let solve = |col: usize| {
        let mut m = a;
        for (r, row) in m.iter_mut().enumerate() {
            row[col] = b[r];
        }
        det(&m) / d
    };
    let (dd, ee, ff) = (solve(0), solve(1), solve(2));
    let r2 = (dd * dd + ee * ee) / 4.0 - ff;
    (r2 > 0.0).then(|| (mx - dd / 2.0, my - ee / 2.0, r2.sqrt()))
}

/// Path length of the track between samples `a` and `b`.
fn path_length(x: &[f64], y: &[f64], a: usize, b: usize) -> f64 {
    (a..b)
        .map(|k| (x[k + 1] - x[k]).hypot(y[k + 1] - y[k]))
        .sum()
}

/// The turning circle in the series `t, x, y` (north, east), `heading` and `command` (the
/// rudder, or its command), all of one length; `None` when the command never changes or
/// nothing follows the execute.
pub fn turning_circle(
    t: &[f64],
    x: &[f64],
    y: &[f64],
    heading: &[f64],
    command: &[f64],
) -> Option<TurningCircle> {
    let n = t.len();
    let e = execute_index(command)?;
    if e + 1 >= n {
        return None;
    }
    let psi = unwrapped(heading);
    // Approach speed: over the last second before the execute (or what there is of it).
    let s = (0..e).rev().find(|&k| t[e] - t[k] >= 1.0).unwrap_or(0);
    let approach_speed = path_length(x, y, s, e) / (t[e] - t[s]);
    let change = |k: usize| psi[k] - psi[e];
    let quarter = (e + 1..n).find(|&k| change(k).abs() >= PI / 2.0);
    let last = change(n - 1);
    let turn = match quarter {
        Some(k) => change(k).signum(),
        None if last != 0.0 => last.signum(),
        None => return None,
    };
    let mut tc = TurningCircle {
        execute: Fix {
            t: t[e],
            x: x[e],
            y: y[e],
        },
        heading: psi[e],
        approach_speed,
        turn,
        at_90: None,
        at_180: None,
        advance: None,
        transfer: None,
        tactical_diameter: None,
        steady_centre: None,
        steady_turning_diameter: None,
        steady_speed: None,
        steady_yaw_rate: None,
        drift_angle: None,
    };
    let turned = |k: usize| turn * change(k);
    let fix_at = |level: f64| {
        crossing(e, n, level, turned).map(|c| Fix {
            t: lerp(t, c),
            x: lerp(x, c),
            y: lerp(y, c),
        })
    };
    tc.at_90 = fix_at(PI / 2.0);
    tc.at_180 = fix_at(PI);
    if let Some(f) = tc.at_90 {
        let (along, across) = tc.along_across(f.x, f.y);
        tc.advance = Some(along);
        tc.transfer = Some(across);
    }
    if let Some(f) = tc.at_180 {
        tc.tactical_diameter = Some(tc.along_across(f.x, f.y).1);
    }
    // The last whole turn, starting at least 180° after the execute.
    let total = turned(n - 1);
    if total >= 3.0 * PI {
        let a = (e..n)
            .find(|&k| turned(k) >= total - TAU)
            .expect("the last sample qualifies");
        let b = n - 1;
        let duration = t[b] - t[a];
        if let Some((cx, cy, r)) = fit_circle(&x[a..=b], &y[a..=b]) {
            tc.steady_centre = Some((cx, cy));
            tc.steady_turning_diameter = Some(2.0 * r);
        }
        tc.steady_speed = Some(path_length(x, y, a, b) / duration);
        tc.steady_yaw_rate = Some((turned(b) - turned(a)) / duration);
        // The chord between two samples points along the track at their midpoint.
        let drift: f64 = (a..b)
            .map(|k| {
                let course = (y[k + 1] - y[k]).atan2(x[k + 1] - x[k]);
                turn * wrap(0.5 * (psi[k] + psi[k + 1]) - course)
            })
            .sum();
        tc.drift_angle = Some(drift / (b - a) as f64);
    }
    Some(tc)
}

/// The zigzag in the series `t`, `angle` (heading or pitch) and `command` (rudder or plane, or
/// their commands), with the check angle `check_angle` \[rad, > 0\]; `None` when the command
/// never changes.
pub fn zigzag(t: &[f64], angle: &[f64], command: &[f64], check_angle: f64) -> Option<Zigzag> {
    let n = t.len();
    let e = execute_index(command)?;
    let changes: Vec<usize> = (e..n)
        .filter(|&k| k == e || command[k] != command[k - 1])
        .collect();
    let psi = unwrapped(angle);
    let change = |k: usize| psi[k] - psi[e];
    let first_direction = match changes.get(1) {
        Some(&k) if change(k) != 0.0 => change(k).signum(),
        _ => match change(n - 1) {
            c if c != 0.0 => c.signum(),
            _ => 1.0,
        },
    };
    let d = first_direction;
    let first_check = crossing(e, n, check_angle, |k| d * change(k)).map(|c| lerp(t, c));
    // The extreme of side·(ψ − ψ0) between two executes: time and ψ − ψ0 there.
    let peak = |from: Option<&usize>, to: Option<&usize>, side: f64| {
        let (&a, &b) = (from?, to?);
        let k = (a..=b).max_by(|&i, &j| (side * change(i)).total_cmp(&(side * change(j))))?;
        Some((t[k], change(k)))
    };
    Some(Zigzag {
        reference: psi[e],
        check_angle,
        first_direction,
        executes: changes.iter().map(|&k| t[k]).collect(),
        first_check,
        peaks: [
            peak(changes.get(1), changes.get(2), d),
            peak(changes.get(2), changes.get(3), -d),
        ],
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol
    }

    /// A vehicle on a circle of radius `r` from t = 1 s (straight at speed `u` before, heading
    /// `psi0`), turning `turn` (±1) at `omega` with drift `beta` (bow into the turn), sampled
    /// every `h`.
    fn circle(psi0: f64, turn: f64, beta: f64, h: f64, stop: f64) -> [Vec<f64>; 5] {
        let (u, r) = (1.5, 12.0);
        let omega = u / r;
        let mut out: [Vec<f64>; 5] = Default::default();
        let n = (stop / h).round() as usize;
        for k in 0..=n {
            let t = k as f64 * h;
            let (along, across, psi, cmd) = if t < 1.0 {
                (u * (t - 1.0), 0.0, psi0, 0.0)
            } else {
                // The track turns by a; the heading leads it by the drift, set in at once after
                // the execute.
                let a = omega * (t - 1.0);
                let drift = if a > 0.0 { beta } else { 0.0 };
                (
                    r * a.sin(),
                    r * (1.0 - a.cos()),
                    psi0 + turn * (a + drift),
                    0.3,
                )
            };
            let (s, c) = psi0.sin_cos();
            // Across is towards the turn: to starboard for turn = +1.
            let across = turn * across;
            out[0].push(t);
            out[1].push(along * c - across * s);
            out[2].push(along * s + across * c);
            out[3].push(psi);
            out[4].push(cmd);
        }
        out
    }

    #[test]
    fn a_circle_has_its_textbook_figures_either_way_round() {
        let (r, beta) = (12.0, 0.05);
        for (psi0, turn) in [(0.3, 1.0), (2.0, -1.0), (-3.0, 1.0)] {
            let [t, x, y, psi, cmd] = circle(psi0, turn, beta, 0.01, 200.0);
            let tc = turning_circle(&t, &x, &y, &psi, &cmd).unwrap();
            assert_eq!(tc.turn, turn);
            assert!(close(tc.execute.t, 1.0, 1e-9));
            assert!(close(tc.approach_speed, 1.5, 1e-9), "{}", tc.approach_speed);
            // At 90° of heading change the track has turned 90° − β.
            let a90 = PI / 2.0 - beta;
            assert!(close(tc.advance.unwrap(), r * a90.sin(), 1e-4), "{tc:?}");
            assert!(
                close(tc.transfer.unwrap(), r * (1.0 - a90.cos()), 1e-4),
                "{tc:?}"
            );
            let a180 = PI - beta;
            assert!(close(
                tc.tactical_diameter.unwrap(),
                r * (1.0 - a180.cos()),
                1e-4
            ));
            let f = tc.figures();
            assert!(close(
                f.get("time_to_90").unwrap().unwrap(),
                a90 / 0.125,
                1e-6
            ));
            assert!(close(tc.steady_turning_diameter.unwrap(), 2.0 * r, 1e-9));
            assert!(close(tc.steady_speed.unwrap(), 1.5, 1e-5));
            assert!(close(f.get("speed_loss").unwrap().unwrap(), 0.0, 1e-5));
            assert!(close(tc.steady_yaw_rate.unwrap(), 0.125, 1e-9));
            assert!(
                close(tc.drift_angle.unwrap(), beta, 1e-9),
                "{:?}",
                tc.drift_angle
            );
        }
    }

    #[test]
    fn a_short_run_reaches_only_some_figures() {
        // 1 s straight + 20 s of turning at 0.125 rad/s: 2.5 rad, past 90° but not 180°.
        let [t, x, y, psi, cmd] = circle(0.0, 1.0, 0.0, 0.01, 21.0);
        let tc = turning_circle(&t, &x, &y, &psi, &cmd).unwrap();
        assert!(tc.advance.is_some() && tc.tactical_diameter.is_none());
        assert!(tc.steady_turning_diameter.is_none() && tc.drift_angle.is_none());
        assert!(turning_circle(&t, &x, &y, &psi, &vec![0.0; t.len()]).is_none());
    }

    #[test]
    fn unwrapping_takes_the_short_way() {
        let u = unwrapped(&[3.0, -3.0, -2.9, 3.1, 0.0]);
        let want = [3.0, TAU - 3.0, TAU - 2.9, 3.1, 0.0];
        for (a, b) in u.iter().zip(want) {
            assert!(close(*a, b, 1e-12), "{u:?}");
        }
    }

    /// The heading of a first-order yaw response `ψ̇ = −r_max·sign(δ)` with a rudder that
    /// reverses when |ψ − ψ0| passes `check` (no lag), sampled every `h`: overshoot 0,
    /// initial turning time check/r, period 4·check/r.
    #[test]
    fn a_zigzag_without_lag_has_no_overshoot_and_its_period() {
        let (rate, check, h) = (0.1, 0.2, 0.001);
        let (mut t, mut psi, mut cmd) = (vec![], vec![], vec![]);
        let (mut p, mut side, mut c) = (1.0, 1.0, 0.0f64);
        for k in 0..40_000 {
            let tk = k as f64 * h;
            if tk >= 2.0 && c == 0.0 {
                c = -0.35;
            }
            if c != 0.0 && side * (p - 1.0) >= check {
                side = -side;
                c = -c;
            }
            t.push(tk);
            psi.push(p);
            cmd.push(c);
            p += if c == 0.0 {
                0.0
            } else {
                -c.signum() * rate * h
            };
        }
        let z = zigzag(&t, &psi, &cmd, check).unwrap();
        assert_eq!(z.first_direction, 1.0);
        let f = z.figures();
        let get = |n: &str| f.get(n).unwrap().unwrap();
        assert!(
            close(get("initial_turning_time"), check / rate, 2.0 * h),
            "{z:?}"
        );
        assert!(close(get("first_overshoot"), 0.0, 2.0 * rate * h), "{z:?}");
        assert!(close(get("second_overshoot"), 0.0, 2.0 * rate * h), "{z:?}");
        // Execute to the second reversal: up to +check, then down to −check.
        assert!(close(get("period"), 3.0 * check / rate, 3.0 * h), "{z:?}");
        assert!(zigzag(&t[..1000], &psi[..1000], &cmd[..1000], check).is_none());
    }

    /// A heading that runs on past each check by a known amount: the overshoots are that
    /// amount, whichever way the first turn goes.
    #[test]
    fn overshoots_are_the_peaks_past_the_check_angle() {
        let check = 0.1;
        for d in [1.0, -1.0] {
            // Execute at 1 s; reversals at 2, 4, 6 s; peaks d·0.13 at 2.5 s, −d·0.17 at 4.5 s.
            let t: Vec<f64> = (0..800).map(|k| k as f64 * 0.01).collect();
            let psi: Vec<f64> = t
                .iter()
                .map(|&t| {
                    0.5 + d * match t {
                        t if t < 1.0 => 0.0,
                        t if t < 2.5 => 0.13 * (t - 1.0) / 1.5,
                        t if t < 4.5 => 0.13 - 0.3 * (t - 2.5) / 2.0,
                        t => -0.17 + 0.1 * (t - 4.5),
                    }
                })
                .collect();
            let cmd: Vec<f64> = t
                .iter()
                .map(|&t| match t {
                    t if t < 1.0 => 0.0,
                    t if t < 2.0 => -0.2 * d,
                    t if t < 4.0 => 0.2 * d,
                    t if t < 6.0 => -0.2 * d,
                    _ => 0.2 * d,
                })
                .collect();
            let z = zigzag(&t, &psi, &cmd, check).unwrap();
            let f = z.figures();
            let get = |n: &str| f.get(n).unwrap().unwrap();
            assert_eq!(z.first_direction, d);
            assert!(close(get("first_overshoot"), 0.03, 1e-12), "{z:?}");
            assert!(close(get("second_overshoot"), 0.07, 1e-12), "{z:?}");
            assert!(close(get("period"), 3.0, 1e-12));
            assert!(close(get("initial_turning_time"), 1.5 * 0.1 / 0.13, 1e-9));
        }
    }
}
