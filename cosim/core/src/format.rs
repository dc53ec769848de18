//! How numbers and columns are written, the same for every system's CSV
//! files and tables.
//!
//! - A column header is `name [unit]`: the variable's name, a space, its
//!   unit in brackets (`theta [rad]`, `u_v [V]`, `time [s]`; `[1]` for a
//!   dimensionless number). Units are SI unless the name says otherwise
//!   (`overshoot [%]`, `phase [deg]`).
//! - A measured or simulated number is written with the digits it has:
//!   [`sig`] for time series (10 significant digits, more than any of the
//!   models resolves), [`fixed`] with as many decimals as the measurement's
//!   resolution for metrics. Time stamps are multiples of the step, written
//!   with the step's decimals ([`decimals_of`]).

/// A column header: `name [unit]` (`[1]` when `unit` is empty).
pub fn column(name: &str, unit: &str) -> String {
    format!("{name} [{}]", if unit.is_empty() { "1" } else { unit })
}

/// The name and unit of a header written by [`column()`].
pub fn parse_column(header: &str) -> (&str, &str) {
    match header.rsplit_once(" [") {
        Some((name, unit)) if unit.ends_with(']') => (name, &unit[..unit.len() - 1]),
        _ => (header, ""),
    }
}

/// The fewest decimals (at most 12) that write multiples of `step` exactly.
pub fn decimals_of(step: f64) -> usize {
    (0..=12)
        .find(|&d| {
            let scaled = step * 10f64.powi(d as i32);
            (scaled - scaled.round()).abs() < 1e-9 * scaled.abs().max(1.0)
        })
        .unwrap_or(12)
}

/// `x` with `decimals` decimals (`-0` written as `0`).
pub fn fixed(x: f64, decimals: usize) -> String {
    let mut s = Vec::new();
    push_fixed(&mut s, x, decimals);
    ascii(s)
}

/// [`fixed`] appended to `out` (UTF-8), without a new allocation.
pub fn push_fixed(out: &mut Vec<u8>, x: f64, decimals: usize) {
    match rounded(x, decimals) {
        Some(r) => push_scaled(out, x < 0.0 && r != 0, r, decimals),
        None => {
            let s = format!("{x:.decimals$}");
            let s = if s.trim_start_matches('-').chars().all(|c| c == '0' || c == '.') { s.trim_start_matches('-') } else { &s };
            out.extend_from_slice(s.as_bytes());
        }
    }
}

/// `x` with `digits` significant digits, in plain notation between 1e-4
/// and 1e9 and in scientific notation outside, trailing zeros dropped.
pub fn sig(x: f64, digits: usize) -> String {
    let mut s = Vec::new();
    push_sig(&mut s, x, digits);
    ascii(s)
}

/// [`sig`] appended to `out` (UTF-8); in plain notation without a new
/// allocation.
pub fn push_sig(out: &mut Vec<u8>, x: f64, digits: usize) {
    if !x.is_finite() {
        out.extend_from_slice(format!("{x}").as_bytes());
        return;
    }
    if x == 0.0 {
        out.push(b'0');
        return;
    }
    let digits = digits.max(1);
    let exponent = decimal_exponent(x.abs());
    if !(-4..9).contains(&exponent) {
        let s = format!("{:.*e}", digits - 1, x);
        let (mantissa, exp) = s.split_once('e').unwrap_or((&s, "0"));
        let mantissa = if mantissa.contains('.') { mantissa.trim_end_matches('0').trim_end_matches('.') } else { mantissa };
        out.extend_from_slice(mantissa.as_bytes());
        out.push(b'e');
        out.extend_from_slice(exp.as_bytes());
        return;
    }
    let decimals = (digits as i32 - 1 - exponent).max(0) as usize;
    let start = out.len();
    match rounded(x, decimals) {
        Some(r) if r != 0 => push_scaled(out, x < 0.0, r, decimals),
        _ => out.extend_from_slice(format!("{x:.decimals$}").as_bytes()),
    }
    if out[start..].contains(&b'.') {
        while out.last() == Some(&b'0') {
            out.pop();
        }
        if out.last() == Some(&b'.') {
            out.pop();
        }
    }
}

/// `a.log10().floor()` for a finite a > 0, by comparison with the powers
/// of ten where that decides it, and by `log10` itself within 1e-12 of a
/// power (where its rounding decides), so the result is always the same.
fn decimal_exponent(a: f64) -> i32 {
    const POW10: [f64; 14] = [1e-4, 1e-3, 1e-2, 1e-1, 1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9];
    let by_log = || a.log10().floor() as i32;
    if !(a > POW10[0] * (1.0 + 1e-12) && a < POW10[13] * (1.0 - 1e-12)) {
        return by_log();
    }
    let k = POW10.iter().rposition(|&p| p <= a).unwrap_or(0);
    if a < POW10[k] * (1.0 + 1e-12) || a > POW10[k + 1] * (1.0 - 1e-12) {
        return by_log();
    }
    k as i32 - 4
}

/// The text of bytes these writers wrote (ASCII only).
fn ascii(bytes: Vec<u8>) -> String {
    String::from_utf8(bytes).unwrap_or_default()
}

/// |x| · 10^decimals rounded to an integer, when one f64 product decides
/// the rounding for certain; `None` where the exact decimal expansion is
/// needed (too many digits, or within a few ulp of a tie), which
/// `format!` then writes.
///
/// Why by hand: `format!("{x:.N}")` converts exactly (Grisu with a Dragon
/// fallback) and allocates, and it was the largest cost of writing a trace
/// (docs/master-overhead.md); the crates that write floats fast (ryu,
/// dtoa) write the shortest round-trip digits, not N decimals, so they
/// would change every CSV.
fn rounded(x: f64, decimals: usize) -> Option<u64> {
    const POW10: [f64; 16] = [1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15];
    // Powers of ten up to 1e15 are exact in f64, so the product carries
    // one rounding error, at most half an ulp of m.
    let scale = *POW10.get(decimals)?;
    let m = x.abs() * scale;
    if m.is_nan() || m >= 4.0e15 {
        return None;
    }
    // Truncation is the floor of m ≥ 0, without a call of libm's floor;
    // the fraction is exact below 2^52.
    let floor = (m as u64) as f64;
    let frac = m - floor;
    // An ulp of m is at most m·2^-52; four of them keep the exact product
    // on the same side of the tie as the rounded one.
    if (frac - 0.5).abs() <= 4.0 * m * f64::EPSILON {
        return None;
    }
    Some(floor as u64 + u64::from(frac > 0.5))
}

/// `r / 10^decimals` with exactly `decimals` decimals. The digits are
/// written by hand, two at a time: through `write!` the integer
/// formatting machinery cost more than the conversion itself.
fn push_scaled(out: &mut Vec<u8>, negative: bool, r: u64, decimals: usize) {
    const PAIRS: &[u8; 200] = b"0001020304050607080910111213141516171819202122232425262728293031323334353637383940414243444546474849\
5051525354555657585960616263646566676869707172737475767778798081828384858687888990919293949596979899";
    // r < 4e15 has at most 16 digits; with a point and a leading zero, 18.
    let mut buf = [b'0'; 24];
    let mut at = buf.len();
    let mut rest = r;
    let mut left = decimals;
    // The decimals, zero-padded to their count, then the integer part.
    while left >= 2 {
        let pair = (rest % 100) as usize * 2;
        rest /= 100;
        at -= 2;
        buf[at..at + 2].copy_from_slice(&PAIRS[pair..pair + 2]);
        left -= 2;
    }
    if left == 1 {
        at -= 1;
        buf[at] = b'0' + (rest % 10) as u8;
        rest /= 10;
    }
    if decimals > 0 {
        at -= 1;
        buf[at] = b'.';
    }
    loop {
        at -= 1;
        buf[at] = b'0' + (rest % 10) as u8;
        rest /= 10;
        if rest == 0 {
            break;
        }
    }
    if negative {
        out.push(b'-');
    }
    out.extend_from_slice(&buf[at..]);
}

/// `x` in `unit` with an SI prefix that keeps the mantissa in [1, 1000),
/// `digits` significant digits: `engineering(2.13e5, "Pa/rad", 3)` is
/// `213 kPa/rad`.
pub fn engineering(x: f64, unit: &str, digits: usize) -> String {
    const PREFIXES: [(i32, &str); 9] = [(-12, "p"), (-9, "n"), (-6, "µ"), (-3, "m"), (0, ""), (3, "k"), (6, "M"), (9, "G"), (12, "T")];
    if x == 0.0 || !x.is_finite() {
        return format!("{} {unit}", sig(x, digits));
    }
    let e = (x.abs().log10().floor() as i32).div_euclid(3) * 3;
    let (e, p) = PREFIXES.iter().copied().find(|(k, _)| *k == e.clamp(-12, 12)).unwrap_or((0, ""));
    let m = x / 10f64.powi(e);
    let decimals = digits.saturating_sub(1 + m.abs().log10().floor().max(0.0) as usize);
    format!("{} {p}{unit}", fixed(m, decimals))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_keep_the_digits_they_have() {
        assert_eq!(sig(0.8500000000000005, 10), "0.85");
        assert_eq!(sig(-0.17453292519943295, 10), "-0.1745329252");
        assert_eq!(sig(760000.0, 10), "760000");
        assert_eq!(sig(3.2e-43, 10), "3.2e-43");
        assert_eq!(sig(1.5e12, 4), "1.5e12");
        assert_eq!(sig(0.0, 10), "0");
        assert_eq!(fixed(0.85, 3), "0.850");
        assert_eq!(fixed(-0.0001, 3), "0.000");
    }

    /// The writers as they were, through `format!` alone: the oracle of
    /// the fast path (kept here on purpose, docs/master-overhead.md).
    fn sig_by_format(x: f64, digits: usize) -> String {
        if !x.is_finite() {
            return format!("{x}");
        }
        if x == 0.0 {
            return "0".into();
        }
        let digits = digits.max(1);
        let exponent = x.abs().log10().floor() as i32;
        if !(-4..9).contains(&exponent) {
            let s = format!("{:.*e}", digits - 1, x);
            let (mantissa, exp) = s.split_once('e').unwrap_or((&s, "0"));
            let mantissa = if mantissa.contains('.') { mantissa.trim_end_matches('0').trim_end_matches('.') } else { mantissa };
            return format!("{mantissa}e{exp}");
        }
        let decimals = (digits as i32 - 1 - exponent).max(0) as usize;
        let s = format!("{x:.decimals$}");
        if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_owned() } else { s }
    }

    fn fixed_by_format(x: f64, decimals: usize) -> String {
        let s = format!("{x:.decimals$}");
        if s.trim_start_matches('-').chars().all(|c| c == '0' || c == '.') { s.trim_start_matches('-').to_owned() } else { s }
    }

    /// Seeded draws over every magnitude a trace holds, numbers next to a
    /// rounding tie, multiples of a step, and the special values: the fast
    /// writers give the bytes `format!` gives.
    #[test]
    fn the_fast_writers_are_byte_identical_to_format() {
        use rand::{RngExt as _, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(20261219);
        let mut xs = vec![0.0, -0.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY, f64::MIN_POSITIVE, 5e-324, 1e-4, 1e9, 0.5, 2.5, -0.5];
        for _ in 0..60_000 {
            let magnitude = 10f64.powf(rng.random_range(-7.0..12.0));
            let sign = if rng.random_bool(0.5) { -1.0 } else { 1.0 };
            xs.push(sign * magnitude * rng.random_range(1.0..10.0));
        }
        for _ in 0..15_000 {
            // A decimal tie (…5 just past the written digits) in f64.
            let d = rng.random_range(0..14);
            let k = rng.random_range(0..1_000_000_000u64) as f64;
            let x = (k + 0.5) / 10f64.powi(d);
            xs.extend([x, x.next_up(), x.next_down(), -x]);
        }
        for e in -6..12 {
            // Next to the powers of ten, where log10 decides the exponent.
            let p = 10f64.powi(e);
            let mut up = p;
            let mut down = p;
            for _ in 0..50 {
                xs.extend([up, down, -up]);
                up = up.next_up();
                down = down.next_down();
            }
            xs.extend([p * (1.0 + 1e-12), p * (1.0 - 1e-12), p * (1.0 + 2e-12), p * (1.0 - 2e-12)]);
        }
        for k in 0..10_000 {
            xs.push(k as f64 * 1e-3);
            xs.push(k as f64 * 0.1);
        }
        // The fast path writes nearly all of them (else this test would
        // check only `format!` against itself).
        let plain: Vec<(f64, i32)> =
            xs[12..60_012].iter().map(|&x| (x, x.abs().log10().floor() as i32)).filter(|(_, e)| (-4..9).contains(e)).collect();
        let slow = plain.iter().filter(|(x, e)| rounded(*x, (9 - e) as usize).is_none()).count();
        assert!(plain.len() > 30_000 && slow * 1000 < plain.len(), "{slow} of {} draws took the slow path", plain.len());
        for &x in &xs {
            assert_eq!(sig(x, 10), sig_by_format(x, 10), "sig({x:e}, 10)");
            assert_eq!(sig(x, 4), sig_by_format(x, 4), "sig({x:e}, 4)");
            for decimals in [0, 1, 3, 6, 9, 15, 17] {
                assert_eq!(fixed(x, decimals), fixed_by_format(x, decimals), "fixed({x:e}, {decimals})");
            }
        }
    }

    #[test]
    fn time_stamps_are_written_with_the_step_s_decimals() {
        assert_eq!(decimals_of(1e-3), 3);
        assert_eq!(decimals_of(0.01), 2);
        assert_eq!(decimals_of(0.5), 1);
        assert_eq!(decimals_of(1.0), 0);
        assert_eq!(fixed(3.0 * 0.1, decimals_of(0.1)), "0.3");
    }

    #[test]
    fn engineering_notation_picks_the_prefix() {
        assert_eq!(engineering(2.13e5, "Pa/rad", 3), "213 kPa/rad");
        assert_eq!(engineering(4.297, "V/rad", 4), "4.297 V/rad");
        assert_eq!(engineering(0.0123, "V", 3), "12.3 mV");
        assert_eq!(engineering(3.5e6, "Pa", 3), "3.50 MPa");
    }

    #[test]
    fn headers_carry_units() {
        assert_eq!(column("theta", "rad"), "theta [rad]");
        assert_eq!(column("eps", ""), "eps [1]");
        assert_eq!(parse_column("u_v [V]"), ("u_v", "V"));
        assert_eq!(parse_column("plain"), ("plain", ""));
    }
}
