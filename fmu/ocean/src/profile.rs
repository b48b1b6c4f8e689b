//! The mean current as a function of depth: a table of up to [`MAX_POINTS`] points (depth,
//! speed, direction), linear between points and held constant beyond the first and the last.
//!
//! Speed and direction are interpolated each on its own, as written: a direction that turns
//! through north is written past 2π (350° then 370°, in rad) rather than wrapped, so that the
//! table says which way it turns.

/// The most points a profile holds (the FMU's `depth[1..16]` columns).
pub const MAX_POINTS: usize = 16;

/// A checked profile: depths strictly increasing.
#[derive(Clone, Debug, PartialEq)]
pub struct Profile {
    depth: Vec<f64>,
    speed: Vec<f64>,
    direction: Vec<f64>,
}

impl Profile {
    /// The profile through the points `(depth[i], speed[i], direction[i])`; an error, naming
    /// the two entries, when the depths are not strictly increasing (the FMU's 1-based names).
    pub fn new(depth: &[f64], speed: &[f64], direction: &[f64]) -> Result<Self, String> {
        let n = depth.len();
        if n == 0 || n > MAX_POINTS || speed.len() != n || direction.len() != n {
            return Err(format!(
                "a profile has 1 to {MAX_POINTS} points of depth, speed and direction \
                 ({n} depths, {} speeds, {} directions)",
                speed.len(),
                direction.len()
            ));
        }
        if let Some(i) = (1..n).find(|&i| depth[i] <= depth[i - 1]) {
            return Err(format!(
                "parameter depth[{}] = {} is not below depth[{}] = {}: the profile's depths must \
                 increase strictly, shallowest first",
                i + 1,
                depth[i],
                i,
                depth[i - 1]
            ));
        }
        Ok(Profile {
            depth: depth.to_vec(),
            speed: speed.to_vec(),
            direction: direction.to_vec(),
        })
    }

    /// The shallowest depth of the table.
    pub fn top(&self) -> f64 {
        self.depth[0]
    }

    /// Speed and direction at depth `z`.
    pub fn at(&self, z: f64) -> (f64, f64) {
        let d = &self.depth;
        let last = d.len() - 1;
        // The segment [d[i], d[i+1]] holding z; above the first point or below the last, the
        // end value (held).
        let i = d.partition_point(|&di| di <= z);
        if i == 0 {
            return (self.speed[0], self.direction[0]);
        }
        if i > last {
            return (self.speed[last], self.direction[last]);
        }
        let w = (z - d[i - 1]) / (d[i] - d[i - 1]);
        let lerp = |v: &[f64]| v[i - 1] + w * (v[i] - v[i - 1]);
        (lerp(&self.speed), lerp(&self.direction))
    }
}
