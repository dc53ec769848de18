//! The bench protocol: fixed-size little-endian UDP datagrams, one request
//! and one reply per communication step (lockstep).
//!
//! ```text
//! request  (proxy -> bench, 32 bytes): "MKB1" | seq u32 | t f64 | h f64 | u_v f64
//! reply    (bench -> proxy, 88 bytes): "MKR1" | seq u32 | t + h f64 |
//!          theta, theta_enc, omega, p_m, q_v, x_v, V_m, F_m, V_in (f64 each, SI)
//! ```
//! h = 0 asks for the current measurement without stepping (used when
//! initialization ends). A bench that does not measure a quantity sends its
//! best estimate (for example theta = theta_enc).

pub const REQUEST_MAGIC: &[u8; 4] = b"MKB1";
pub const REPLY_MAGIC: &[u8; 4] = b"MKR1";
pub const REQUEST_LEN: usize = 32;
pub const OUTPUTS: usize = 9;
pub const REPLY_LEN: usize = 16 + 8 * OUTPUTS;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Request {
    pub seq: u32,
    pub t: f64,
    pub h: f64,
    pub u_v: f64,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reply {
    pub seq: u32,
    pub t: f64,
    pub outputs: [f64; OUTPUTS],
}

fn f64_at(b: &[u8], i: usize) -> f64 {
    f64::from_le_bytes(b[i..i + 8].try_into().expect("8 bytes"))
}

impl Request {
    pub fn encode(&self) -> [u8; REQUEST_LEN] {
        let mut b = [0u8; REQUEST_LEN];
        b[..4].copy_from_slice(REQUEST_MAGIC);
        b[4..8].copy_from_slice(&self.seq.to_le_bytes());
        b[8..16].copy_from_slice(&self.t.to_le_bytes());
        b[16..24].copy_from_slice(&self.h.to_le_bytes());
        b[24..32].copy_from_slice(&self.u_v.to_le_bytes());
        b
    }
    pub fn decode(b: &[u8]) -> Option<Request> {
        if b.len() != REQUEST_LEN || &b[..4] != REQUEST_MAGIC {
            return None;
        }
        Some(Request {
            seq: u32::from_le_bytes(b[4..8].try_into().ok()?),
            t: f64_at(b, 8),
            h: f64_at(b, 16),
            u_v: f64_at(b, 24),
        })
    }
}

impl Reply {
    pub fn encode(&self) -> [u8; REPLY_LEN] {
        let mut b = [0u8; REPLY_LEN];
        b[..4].copy_from_slice(REPLY_MAGIC);
        b[4..8].copy_from_slice(&self.seq.to_le_bytes());
        b[8..16].copy_from_slice(&self.t.to_le_bytes());
        for (k, v) in self.outputs.iter().enumerate() {
            b[16 + 8 * k..24 + 8 * k].copy_from_slice(&v.to_le_bytes());
        }
        b
    }
    /// `None` for a datagram of the wrong size or magic, or with a
    /// non-finite value.
    pub fn decode(b: &[u8]) -> Option<Reply> {
        if b.len() != REPLY_LEN || &b[..4] != REPLY_MAGIC {
            return None;
        }
        let mut outputs = [0.0; OUTPUTS];
        for (k, o) in outputs.iter_mut().enumerate() {
            *o = f64_at(b, 16 + 8 * k);
        }
        let r = Reply { seq: u32::from_le_bytes(b[4..8].try_into().ok()?), t: f64_at(b, 8), outputs };
        (r.t.is_finite() && outputs.iter().all(|v| v.is_finite())).then_some(r)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trips_and_rejects_garbage() {
        let q = Request { seq: 7, t: 1.5, h: 1e-3, u_v: -0.25 };
        assert_eq!(Request::decode(&q.encode()), Some(q));
        let r = Reply { seq: 7, t: 1.501, outputs: [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0] };
        assert_eq!(Reply::decode(&r.encode()), Some(r));
        assert_eq!(Reply::decode(&r.encode()[..REPLY_LEN - 1]), None);
        let mut bad = r.encode();
        bad[0] = b'X';
        assert_eq!(Reply::decode(&bad), None);
        let nan = Reply { outputs: [f64::NAN; OUTPUTS], ..r };
        assert_eq!(Reply::decode(&nan.encode()), None);
    }
}
