//! Sensor noise and resolution, added to a plant's measured outputs after
//! the plant writes them, when the plant's Boolean parameter `sensor_noise`
//! is true. Each measured output reads a source output (itself, or the true
//! state it measures), adds Gaussian noise of its standard-deviation
//! parameter and rounds to its resolution. The true-state outputs are never
//! touched.
//!
//! The noise at a communication point depends only on the seed parameter,
//! the sensor and the point's time (to the nanosecond): the same run gives
//! the same numbers in every master, whatever its step split, and after an
//! FMU-state restore. That is why it is a keyed hash and not a random
//! stream (written here rather than taken from `rand`): a stream's next
//! number depends on how many were drawn before.

use fmi2_slave::{Values, Variable, Vr};

/// How a measurement is rounded.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Resolution {
    /// Not rounded.
    None,
    /// To a multiple of this Real parameter (0: not rounded).
    Step(Vr),
    /// To a multiple of 2π over this Integer parameter of counts per
    /// revolution (an incremental encoder).
    Counts(Vr),
}

/// One measured output.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sensor {
    /// The output written with the measurement.
    pub output: Vr,
    /// The output it measures (the true state, or the output itself).
    pub source: Vr,
    /// The Real parameter of the noise's standard deviation.
    pub sd: Vr,
    pub resolution: Resolution,
}

/// A plant's sensors and the two parameters that switch and seed them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sensors {
    /// Boolean parameter `sensor_noise`.
    pub on: Vr,
    /// Integer parameter `noise_seed`.
    pub seed: Vr,
    pub list: &'static [Sensor],
}

impl Sensors {
    /// Overwrites the measured outputs at communication point `t` (no-op
    /// while `sensor_noise` is false).
    pub fn measure(&self, v: &mut Values, t: f64) {
        if !v.boolean(self.on) {
            return;
        }
        let seed = v.integer(self.seed) as u64;
        let key = (t * 1e9).round() as i64 as u64;
        for (channel, s) in self.list.iter().enumerate() {
            let mut x = v.real(s.source) + v.real(s.sd) * standard_normal(seed, channel as u64, key);
            let step = match s.resolution {
                Resolution::None => 0.0,
                Resolution::Step(vr) => v.real(vr),
                Resolution::Counts(vr) => 2.0 * std::f64::consts::PI / f64::from(v.integer(vr)),
            };
            if step > 0.0 {
                x = (x / step).round() * step;
            }
            v.set_real(s.output, x);
        }
    }
}

/// The Boolean parameter `sensor_noise` at `vr` (off by default); `text`
/// says which outputs it affects.
pub const fn switch(vr: Vr, text: &'static str) -> Variable {
    Variable::boolean(vr, "sensor_noise").parameter(0.0).describe(text)
}

/// The Integer parameter `noise_seed` at `vr`, alike on every plant.
pub const fn seed(vr: Vr) -> Variable {
    Variable::integer(vr, "noise_seed")
        .parameter(1.0)
        .range(0.0, 2147483647.0)
        .describe("Selects the sensor noise: the noise at a communication point depends only on this number, the sensor and the time")
}

/// SplitMix64's finaliser: a bijective mix of 64 bits.
fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// A uniform number in (0, 1] from 53 bits of `k`.
fn uniform(k: u64) -> f64 {
    ((k >> 11) + 1) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// A standard normal number that depends only on (seed, channel, key)
/// (Box–Muller on two keyed uniforms).
pub fn standard_normal(seed: u64, channel: u64, key: u64) -> f64 {
    let k = mix(mix(seed) ^ mix(channel.wrapping_add(0x5851_F42D_4C95_7F2D)) ^ key);
    let (u1, u2) = (uniform(k), uniform(mix(k)));
    (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
}

#[cfg(test)]
mod tests {
    use super::standard_normal;

    #[test]
    fn the_draws_are_standard_normal_and_depend_on_every_key() {
        let n = 200_000;
        let x: Vec<f64> = (0..n).map(|k| standard_normal(7, 0, k)).collect();
        let mean = x.iter().sum::<f64>() / n as f64;
        let var = x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n as f64;
        let within_one = x.iter().filter(|v| v.abs() < 1.0).count() as f64 / n as f64;
        assert!(mean.abs() < 0.01 && (var - 1.0).abs() < 0.01, "{mean} {var}");
        assert!((within_one - 0.682_689).abs() < 0.005, "{within_one}");
        // Neighbouring keys, channels and seeds are uncorrelated.
        let corr = |f: &dyn Fn(u64) -> f64| (0..n).map(|k| standard_normal(7, 0, k) * f(k)).sum::<f64>() / n as f64;
        assert!(corr(&|k| standard_normal(7, 0, k + 1)).abs() < 0.01);
        assert!(corr(&|k| standard_normal(7, 1, k)).abs() < 0.01);
        assert!(corr(&|k| standard_normal(8, 0, k)).abs() < 0.01);
        assert_eq!(standard_normal(7, 3, 99), standard_normal(7, 3, 99));
    }
}
