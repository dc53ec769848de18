//! The portable, versioned byte format of FMU states.
//!
//! An FMU state (fmi2GetFMUstate) is kept in memory in exactly the form that
//! fmi2SerializeFMUstate hands out, so there is one format and one decoder:
//!
//! ```text
//! magic "FMI2SNAP" | format version u16 | GUID length u16 | GUID bytes
//! | payload length u32 | payload | CRC-32 of everything before it (u32)
//! ```
//! All numbers are little-endian, floats as IEEE-754 bit patterns, so a state
//! saved on one machine restores bit for bit on another. The payload is
//! written by the layer (machine state, time, variable values) followed by
//! the model's own state. Hand-written instead of a serde format crate: the
//! content is a few dozen numbers, and the header must be checked before any
//! of the payload is trusted.

use std::fmt;

pub const MAGIC: &[u8; 8] = b"FMI2SNAP";
pub const FORMAT_VERSION: u16 = 1;

#[derive(Debug, Clone, PartialEq)]
pub enum SnapshotError {
    TooShort {
        len: usize,
    },
    BadMagic,
    UnsupportedVersion(u16),
    WrongGuid {
        found: String,
        expected: String,
    },
    LengthMismatch {
        declared: usize,
        actual: usize,
    },
    Checksum {
        stored: u32,
        computed: u32,
    },
    Truncated,
    TrailingBytes(usize),
    Invalid(&'static str),
    /// A well-formed state whose content the FMU refuses, with the first
    /// bad field and its value.
    Rejected(String),
}

impl fmt::Display for SnapshotError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SnapshotError::TooShort { len } => write!(f, "buffer of {len} bytes is too short for an FMU state"),
            SnapshotError::BadMagic => write!(f, "buffer does not start with the FMU-state magic \"FMI2SNAP\""),
            SnapshotError::UnsupportedVersion(v) => {
                write!(f, "FMU-state format version {v} is not supported (this FMU writes {FORMAT_VERSION})")
            }
            SnapshotError::WrongGuid { found, expected } => {
                write!(f, "FMU state belongs to GUID {found}, this FMU is {expected}")
            }
            SnapshotError::LengthMismatch { declared, actual } => {
                write!(f, "FMU state declares {declared} bytes of payload but holds {actual}")
            }
            SnapshotError::Checksum { stored, computed } => {
                write!(f, "FMU state is corrupted: checksum {stored:#010x} != {computed:#010x}")
            }
            SnapshotError::Truncated => write!(f, "FMU state payload ends early"),
            SnapshotError::TrailingBytes(n) => write!(f, "FMU state payload has {n} unexpected trailing bytes"),
            SnapshotError::Invalid(what) => write!(f, "FMU state holds an invalid {what}"),
            SnapshotError::Rejected(why) => write!(f, "FMU state refused: {why}"),
        }
    }
}

/// Appends little-endian values to a byte buffer, or, as an auditor
/// ([`StateWriter::audit`]), writes nothing and only notes the first Real
/// that is not finite: the layer runs a model's `save` that way after every
/// step, so that a state no restore would accept is never kept with fmi2OK.
pub struct StateWriter<'a> {
    buf: Option<&'a mut Vec<u8>>,
    reals: usize,
    first_non_finite: Option<(usize, f64)>,
}

impl<'a> StateWriter<'a> {
    pub fn new(buf: &'a mut Vec<u8>) -> Self {
        StateWriter { buf: Some(buf), reals: 0, first_non_finite: None }
    }
    /// A writer that keeps nothing (and so never allocates).
    pub fn audit() -> StateWriter<'static> {
        StateWriter { buf: None, reals: 0, first_non_finite: None }
    }
    /// The first Real written that is NaN or infinite: its position among
    /// the Reals written (from 0) and its value.
    pub fn first_non_finite(&self) -> Option<(usize, f64)> {
        self.first_non_finite
    }
    fn put(&mut self, b: &[u8]) {
        if let Some(buf) = self.buf.as_deref_mut() {
            buf.extend_from_slice(b);
        }
    }
    pub fn u8(&mut self, v: u8) {
        self.put(&[v]);
    }
    pub fn bool(&mut self, v: bool) {
        self.put(&[v as u8]);
    }
    pub fn u16(&mut self, v: u16) {
        self.put(&v.to_le_bytes());
    }
    pub fn u32(&mut self, v: u32) {
        self.put(&v.to_le_bytes());
    }
    pub fn u64(&mut self, v: u64) {
        self.put(&v.to_le_bytes());
    }
    pub fn i32(&mut self, v: i32) {
        self.put(&v.to_le_bytes());
    }
    pub fn f64(&mut self, v: f64) {
        if !v.is_finite() && self.first_non_finite.is_none() {
            self.first_non_finite = Some((self.reals, v));
        }
        self.reals += 1;
        self.put(&v.to_bits().to_le_bytes());
    }
    pub fn bytes(&mut self, b: &[u8]) {
        self.put(b);
    }
}

/// Reads what [`StateWriter`] wrote; every read is bounds-checked.
pub struct StateReader<'a> {
    data: &'a [u8],
}

impl<'a> StateReader<'a> {
    pub fn new(data: &'a [u8]) -> Self {
        StateReader { data }
    }
    fn take<const N: usize>(&mut self) -> Result<[u8; N], SnapshotError> {
        if self.data.len() < N {
            return Err(SnapshotError::Truncated);
        }
        let (head, rest) = self.data.split_at(N);
        self.data = rest;
        Ok(head.try_into().expect("split_at gave N bytes"))
    }
    pub fn u8(&mut self) -> Result<u8, SnapshotError> {
        Ok(self.take::<1>()?[0])
    }
    pub fn bool(&mut self) -> Result<bool, SnapshotError> {
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            _ => Err(SnapshotError::Invalid("boolean")),
        }
    }
    pub fn u16(&mut self) -> Result<u16, SnapshotError> {
        Ok(u16::from_le_bytes(self.take()?))
    }
    pub fn u32(&mut self) -> Result<u32, SnapshotError> {
        Ok(u32::from_le_bytes(self.take()?))
    }
    pub fn u64(&mut self) -> Result<u64, SnapshotError> {
        Ok(u64::from_le_bytes(self.take()?))
    }
    pub fn i32(&mut self) -> Result<i32, SnapshotError> {
        Ok(i32::from_le_bytes(self.take()?))
    }
    pub fn f64(&mut self) -> Result<f64, SnapshotError> {
        Ok(f64::from_bits(u64::from_le_bytes(self.take()?)))
    }
    pub fn bytes(&mut self, n: usize) -> Result<&'a [u8], SnapshotError> {
        if self.data.len() < n {
            return Err(SnapshotError::Truncated);
        }
        let (head, rest) = self.data.split_at(n);
        self.data = rest;
        Ok(head)
    }
    pub fn finish(self) -> Result<(), SnapshotError> {
        match self.data.len() {
            0 => Ok(()),
            n => Err(SnapshotError::TrailingBytes(n)),
        }
    }
}

/// Wraps `payload` in the header and checksum, replacing the content of `out`
/// (its allocation is reused).
pub fn seal(guid: &str, payload: &[u8], out: &mut Vec<u8>) {
    out.clear();
    let mut w = StateWriter::new(out);
    w.bytes(MAGIC);
    w.u16(FORMAT_VERSION);
    w.u16(guid.len() as u16);
    w.bytes(guid.as_bytes());
    w.u32(payload.len() as u32);
    w.bytes(payload);
    let crc = crc32fast::hash(out);
    out.extend_from_slice(&crc.to_le_bytes());
}

/// Checks header, GUID, length and checksum; returns the payload.
pub fn open<'a>(guid: &str, data: &'a [u8]) -> Result<&'a [u8], SnapshotError> {
    let min = MAGIC.len() + 2 + 2 + 4 + 4;
    if data.len() < min {
        return Err(SnapshotError::TooShort { len: data.len() });
    }
    let (body, crc) = data.split_at(data.len() - 4);
    let stored = u32::from_le_bytes(crc.try_into().expect("4 bytes"));
    if &body[..MAGIC.len()] != MAGIC {
        return Err(SnapshotError::BadMagic);
    }
    let mut r = StateReader::new(&body[MAGIC.len()..]);
    let version = r.u16()?;
    if version != FORMAT_VERSION {
        return Err(SnapshotError::UnsupportedVersion(version));
    }
    let computed = crc32fast::hash(body);
    if stored != computed {
        return Err(SnapshotError::Checksum { stored, computed });
    }
    let glen = r.u16()? as usize;
    let found = r.bytes(glen)?;
    if found != guid.as_bytes() {
        return Err(SnapshotError::WrongGuid { found: String::from_utf8_lossy(found).into_owned(), expected: guid.to_owned() });
    }
    let declared = r.u32()? as usize;
    let payload = r.bytes(r.data.len())?;
    if payload.len() != declared {
        return Err(SnapshotError::LengthMismatch { declared, actual: payload.len() });
    }
    Ok(payload)
}

/// The integrator's part of an ODE model's state, written and checked the
/// same way by every plant: the state vector, the step size the integrator
/// proposes next, and the tolerance the master set in fmi2SetupExperiment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Integration<const N: usize> {
    pub y: [f64; N],
    pub h: f64,
    pub master_tolerance: Option<f64>,
}

impl<const N: usize> Integration<N> {
    pub fn save(&self, w: &mut StateWriter<'_>) {
        for x in self.y {
            w.f64(x);
        }
        w.f64(self.h);
        w.bool(self.master_tolerance.is_some());
        w.f64(self.master_tolerance.unwrap_or(0.0));
    }

    /// Reads what [`Integration::save`] wrote. With `check` (a state taken
    /// after initialization, whose numbers the model will integrate) every
    /// state must be finite, the step proposal and the tolerance positive;
    /// `names` name the states in the message.
    pub fn read(r: &mut StateReader<'_>, names: &[&str; N], check: bool) -> Result<Self, SnapshotError> {
        let mut y = [0.0; N];
        for x in y.iter_mut() {
            *x = r.f64()?;
        }
        let h = r.f64()?;
        let has = r.bool()?;
        let tol = r.f64()?;
        if check {
            if let Some((x, name)) = y.iter().zip(names).find(|(x, _)| !x.is_finite()) {
                return Err(SnapshotError::Rejected(format!("state {name} = {x} is not a finite number")));
            }
            if !(h.is_finite() && h > 0.0) {
                return Err(SnapshotError::Rejected(format!("the integrator's step proposal {h} is not a positive number")));
            }
            if has && !(tol.is_finite() && tol > 0.0) {
                return Err(SnapshotError::Rejected(format!("the master's tolerance {tol} is not a positive number")));
            }
        }
        Ok(Integration { y, h, master_tolerance: has.then_some(tol) })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sealed() -> Vec<u8> {
        let mut payload = Vec::new();
        let mut w = StateWriter::new(&mut payload);
        w.f64(1.5);
        w.u32(7);
        let mut out = Vec::new();
        seal("{guid}", &payload, &mut out);
        out
    }

    #[test]
    fn round_trip() {
        let s = sealed();
        let mut r = StateReader::new(open("{guid}", &s).unwrap());
        assert_eq!(r.f64().unwrap(), 1.5);
        assert_eq!(r.u32().unwrap(), 7);
        r.finish().unwrap();
    }

    #[test]
    fn every_single_bit_flip_is_detected() {
        let s = sealed();
        for i in 0..s.len() * 8 {
            let mut t = s.clone();
            t[i / 8] ^= 1 << (i % 8);
            assert!(open("{guid}", &t).is_err(), "flip of bit {i} not detected");
        }
    }

    #[test]
    fn wrong_guid_truncation_and_version() {
        let s = sealed();
        assert!(matches!(open("{other}", &s), Err(SnapshotError::WrongGuid { .. })));
        for n in 0..s.len() {
            assert!(open("{guid}", &s[..n]).is_err());
        }
        let mut v = s.clone();
        v[8] = 9;
        assert_eq!(open("{guid}", &v), Err(SnapshotError::UnsupportedVersion(9)));
    }
}
