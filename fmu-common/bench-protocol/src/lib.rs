//! The bench protocol, version 3: little-endian UDP datagrams, one request
//! and one reply per communication step (lockstep). The values are those of
//! the plant's Real inputs and outputs, in the order of its
//! modelDescription.
//!
//! ```text
//! request    (proxy -> bench): "MKB3" | session u32 | seq u32 | t f64 | h f64 | n u32 | n inputs (f64, SI)
//! reply      (bench -> proxy): "MKR3" | session u32 | seq u32 | t + h f64 | m u32 | m outputs (f64, SI)
//! no session (bench -> proxy): "MKN3" | session u32 | seq u32
//! ```
//!
//! A proxy opens a session (a nonzero id of its own, new for every run)
//! with the request seq = 1, h = 0, which asks for the current measurement
//! without stepping; every later request of the session has the next seq.
//! A retransmitted request repeats its seq. A reply answers the request of
//! the same session and seq, and only that one. "No session" tells a proxy
//! that the bench does not know its session (it restarted). A bench that
//! does not measure a quantity sends its best estimate.
#![forbid(unsafe_code)]

pub const REQUEST_MAGIC: &[u8; 4] = b"MKB3";
pub const REPLY_MAGIC: &[u8; 4] = b"MKR3";
pub const NO_SESSION_MAGIC: &[u8; 4] = b"MKN3";
/// magic | session | seq | t
const HEADER: usize = 4 + 4 + 4 + 8;
/// The length of a "no session" datagram.
pub const NO_SESSION_LEN: usize = 4 + 4 + 4;
/// The largest count of values a datagram may carry (well inside 64 KiB).
pub const MAX_VALUES: usize = 4096;

/// The length of a request with `n` inputs.
pub const fn request_len(n: usize) -> usize {
    HEADER + 8 + 4 + 8 * n
}

/// The length of a reply with `m` outputs.
pub const fn reply_len(m: usize) -> usize {
    HEADER + 4 + 8 * m
}

#[derive(Clone, Debug, PartialEq)]
pub struct Request {
    pub session: u32,
    pub seq: u32,
    pub t: f64,
    pub h: f64,
    pub inputs: Vec<f64>,
}

/// A request without its inputs (what [`Request::decode_into`] returns).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RequestHeader {
    pub session: u32,
    pub seq: u32,
    pub t: f64,
    pub h: f64,
}

impl RequestHeader {
    /// Whether this request opens a session (seq 1, h = 0).
    pub fn opens(&self) -> bool {
        self.seq == 1 && self.h == 0.0
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Reply {
    pub session: u32,
    pub seq: u32,
    pub t: f64,
    pub outputs: Vec<f64>,
}

/// What a bench may send back: a reply (its outputs written by
/// [`Answer::decode_into`]) or "no such session".
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Answer {
    Reply { session: u32, seq: u32, t: f64 },
    NoSession { session: u32, seq: u32 },
}

impl Answer {
    pub fn session(&self) -> u32 {
        match *self {
            Answer::Reply { session, .. } | Answer::NoSession { session, .. } => session,
        }
    }
    pub fn seq(&self) -> u32 {
        match *self {
            Answer::Reply { seq, .. } | Answer::NoSession { seq, .. } => seq,
        }
    }

    /// Decodes a reply with exactly `outputs.len()` values into `outputs`,
    /// or a "no session" datagram, without allocating. `None` (and
    /// `outputs` unchanged) for anything else: another magic, length or
    /// count, session 0, a non-finite value.
    pub fn decode_into(b: &[u8], outputs: &mut [f64]) -> Option<Answer> {
        if b.len() == NO_SESSION_LEN && &b[..4] == NO_SESSION_MAGIC {
            let session = u32_at(b, 4)?;
            return (session != 0).then_some(Answer::NoSession { session, seq: u32_at(b, 8)? });
        }
        let m = outputs.len();
        if b.len() != reply_len(m) || &b[..4] != REPLY_MAGIC || u32_at(b, HEADER)? as usize != m {
            return None;
        }
        let (session, seq, t) = (u32_at(b, 4)?, u32_at(b, 8)?, f64_at(b, 12)?);
        if session == 0 || !t.is_finite() {
            return None;
        }
        for k in 0..m {
            if !f64_at(b, HEADER + 4 + 8 * k)?.is_finite() {
                return None;
            }
        }
        for (k, o) in outputs.iter_mut().enumerate() {
            *o = f64_at(b, HEADER + 4 + 8 * k)?;
        }
        Some(Answer::Reply { session, seq, t })
    }
}

fn f64_at(b: &[u8], i: usize) -> Option<f64> {
    Some(f64::from_le_bytes(b.get(i..i + 8)?.try_into().ok()?))
}

fn u32_at(b: &[u8], i: usize) -> Option<u32> {
    Some(u32::from_le_bytes(b.get(i..i + 4)?.try_into().ok()?))
}

fn push_values(b: &mut Vec<u8>, v: &[f64]) {
    b.extend_from_slice(&(v.len() as u32).to_le_bytes());
    for x in v {
        b.extend_from_slice(&x.to_le_bytes());
    }
}

impl Request {
    /// Writes the datagram into `out` (cleared first; its allocation is reused).
    pub fn encode_into(&self, out: &mut Vec<u8>) {
        out.clear();
        out.extend_from_slice(REQUEST_MAGIC);
        out.extend_from_slice(&self.session.to_le_bytes());
        out.extend_from_slice(&self.seq.to_le_bytes());
        out.extend_from_slice(&self.t.to_le_bytes());
        out.extend_from_slice(&self.h.to_le_bytes());
        push_values(out, &self.inputs);
    }

    /// The count of inputs a well-formed request carries (its length
    /// agrees with the count), whatever its values; `None` for anything
    /// that is no request. For a bench's message about a wrong count.
    pub fn count(b: &[u8]) -> Option<usize> {
        if b.len() < request_len(0) || &b[..4] != REQUEST_MAGIC {
            return None;
        }
        let n = u32_at(b, HEADER + 8)? as usize;
        (n <= MAX_VALUES && b.len() == request_len(n)).then_some(n)
    }

    /// Decodes a request with exactly `inputs.len()` values into `inputs`
    /// without allocating. `None` (and `inputs` unchanged) for another
    /// magic, length or count, session 0, a non-finite t, h or input, or
    /// h < 0.
    pub fn decode_into(b: &[u8], inputs: &mut [f64]) -> Option<RequestHeader> {
        let n = inputs.len();
        if Request::count(b)? != n {
            return None;
        }
        let header = RequestHeader { session: u32_at(b, 4)?, seq: u32_at(b, 8)?, t: f64_at(b, 12)?, h: f64_at(b, 20)? };
        if header.session == 0 || !header.t.is_finite() || !header.h.is_finite() || header.h < 0.0 {
            return None;
        }
        let at = HEADER + 8 + 4;
        for k in 0..n {
            if !f64_at(b, at + 8 * k)?.is_finite() {
                return None;
            }
        }
        for (k, x) in inputs.iter_mut().enumerate() {
            *x = f64_at(b, at + 8 * k)?;
        }
        Some(header)
    }

    /// Decodes a request of any count (allocates; for tools and tests).
    pub fn decode(b: &[u8]) -> Option<Request> {
        let mut inputs = vec![0.0; Request::count(b)?];
        let h = Request::decode_into(b, &mut inputs)?;
        Some(Request { session: h.session, seq: h.seq, t: h.t, h: h.h, inputs })
    }
}

impl Reply {
    pub fn encode_into(&self, out: &mut Vec<u8>) {
        Reply::encode_parts(self.session, self.seq, self.t, &self.outputs, out);
    }

    /// Writes a reply from its parts into `out` (cleared first; its
    /// allocation is reused).
    pub fn encode_parts(session: u32, seq: u32, t: f64, outputs: &[f64], out: &mut Vec<u8>) {
        out.clear();
        out.extend_from_slice(REPLY_MAGIC);
        out.extend_from_slice(&session.to_le_bytes());
        out.extend_from_slice(&seq.to_le_bytes());
        out.extend_from_slice(&t.to_le_bytes());
        push_values(out, outputs);
    }

    /// Decodes a reply of any count (allocates; for tools and tests).
    /// `None` as for [`Answer::decode_into`], and for "no session".
    pub fn decode(b: &[u8]) -> Option<Reply> {
        let m = u32_at(b, HEADER)? as usize;
        if m > MAX_VALUES {
            return None;
        }
        let mut outputs = vec![0.0; m];
        match Answer::decode_into(b, &mut outputs)? {
            Answer::Reply { session, seq, t } => Some(Reply { session, seq, t, outputs }),
            Answer::NoSession { .. } => None,
        }
    }
}

/// Writes "no such session" for a request of `session`, `seq` into `out`.
pub fn encode_no_session(session: u32, seq: u32, out: &mut Vec<u8>) {
    out.clear();
    out.extend_from_slice(NO_SESSION_MAGIC);
    out.extend_from_slice(&session.to_le_bytes());
    out.extend_from_slice(&seq.to_le_bytes());
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn requests_round_trip_and_garbage_is_rejected() {
        let q = Request { session: 0xdead_beef, seq: 7, t: 1.5, h: 1e-3, inputs: vec![-0.25, 4.0] };
        let mut b = Vec::new();
        q.encode_into(&mut b);
        assert_eq!(b.len(), request_len(2));
        assert_eq!(Request::decode(&b), Some(q.clone()));
        let mut inputs = [0.0; 2];
        let h = Request::decode_into(&b, &mut inputs).unwrap();
        assert_eq!((h.session, h.seq, h.t, h.h, inputs), (0xdead_beef, 7, 1.5, 1e-3, [-0.25, 4.0]));
        assert!(!h.opens());
        // Another count than the bench's is no request for it.
        assert_eq!(Request::count(&b), Some(2));
        let mut three = [9.0; 3];
        assert_eq!(Request::decode_into(&b, &mut three), None);
        assert_eq!(three, [9.0; 3]);
        assert_eq!(Request::decode(&b[..b.len() - 1]), None);
        let mut old = b.clone();
        old[3] = b'2'; // protocol version 2
        assert_eq!(Request::decode(&old), None);
        let mut count = b.clone();
        count[28] = 200;
        assert_eq!(Request::decode(&count), None);
        for bad in [
            Request { session: 0, ..q.clone() },
            Request { h: -1e-3, ..q.clone() },
            Request { h: f64::INFINITY, ..q.clone() },
            Request { t: f64::NAN, ..q.clone() },
            Request { inputs: vec![0.0, f64::NAN], ..q.clone() },
        ] {
            bad.encode_into(&mut b);
            assert_eq!(Request::decode(&b), None, "{bad:?}");
            assert_eq!(Request::decode_into(&b, &mut inputs), None, "{bad:?}");
        }
        Request { seq: 1, h: 0.0, ..q }.encode_into(&mut b);
        assert!(Request::decode_into(&b, &mut inputs).unwrap().opens());
        assert_eq!(Request::decode(&[]), None);
        assert_eq!(Request::decode(b"MKB3"), None);
    }

    #[test]
    fn replies_round_trip_and_garbage_is_rejected() {
        let r = Reply { session: 42, seq: 7, t: 1.501, outputs: vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0] };
        let mut b = Vec::new();
        r.encode_into(&mut b);
        assert_eq!(b.len(), reply_len(9));
        assert_eq!(Reply::decode(&b), Some(r.clone()));
        let mut out = [0.0; 9];
        assert_eq!(Answer::decode_into(&b, &mut out), Some(Answer::Reply { session: 42, seq: 7, t: 1.501 }));
        assert_eq!(out.to_vec(), r.outputs);
        assert_eq!(Reply::decode(&b[..b.len() - 1]), None);
        let mut bad = b.clone();
        bad[0] = b'X';
        assert_eq!(Reply::decode(&bad), None);
        let mut old = b.clone();
        old[3] = b'2';
        assert_eq!(Reply::decode(&old), None);
        let mut count = b.clone();
        count[20] = 200; // claims 200 values, holds 9
        assert_eq!(Reply::decode(&count), None);
        // Another count than the proxy's leaves its outputs as they were.
        let mut eight = [5.0; 8];
        assert_eq!(Answer::decode_into(&b, &mut eight), None);
        assert_eq!(eight, [5.0; 8]);
        for bad in
            [Reply { outputs: vec![f64::NAN; 3], ..r.clone() }, Reply { t: f64::INFINITY, ..r.clone() }, Reply { session: 0, ..r.clone() }]
        {
            bad.encode_into(&mut b);
            assert_eq!(Reply::decode(&b), None, "{bad:?}");
        }
        // A request is no reply.
        Request { session: 42, seq: 7, t: 0.0, h: 0.0, inputs: vec![0.0; 8] }.encode_into(&mut b);
        assert_eq!(Answer::decode_into(&b, &mut out), None);
    }

    #[test]
    fn no_session_round_trips_and_garbage_is_rejected() {
        let mut b = Vec::new();
        encode_no_session(42, 9, &mut b);
        assert_eq!(b.len(), NO_SESSION_LEN);
        let mut out = [1.0; 2];
        assert_eq!(Answer::decode_into(&b, &mut out), Some(Answer::NoSession { session: 42, seq: 9 }));
        assert_eq!(out, [1.0; 2]);
        assert_eq!(Answer::decode_into(&b[..11], &mut out), None);
        let mut longer = b.clone();
        longer.push(0);
        assert_eq!(Answer::decode_into(&longer, &mut out), None);
        encode_no_session(0, 9, &mut b);
        assert_eq!(Answer::decode_into(&b, &mut out), None);
        assert_eq!(Reply::decode(&b), None);
    }
}
