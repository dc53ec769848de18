//! A test-bench emulator: any plant FMU in its own process, answering its
//! `<Plant>Proxy` FMU over UDP (the `bench-protocol` datagrams, version 3).
//! It stands in for the real plant on a hardware-in-the-loop bench. The
//! values are the plant's Real inputs and outputs in the order of its
//! modelDescription, which is the order of the proxy's.
//!
//! The bench serves one session at a time (it is one plant). Per session it
//! keeps the last seq it answered and that reply:
//! - the same seq again (a duplicate or a retransmission): the kept reply is
//!   sent again, the plant does not step;
//! - an older seq (reordered, late): ignored;
//! - a newer seq: a new step. If the bench's clock is behind the request's
//!   t (requests were lost on the way), the plant integrates from its own
//!   time to t + h in one doStep with the request's inputs (catch-up), so
//!   that the master's clock stays the clock of the run.
//!
//! A request seq 1, h = 0 of a session the bench has not seen opens it: the
//! plant starts again from its start state (a new instance with the same
//! parameters), or with `resume` keeps its state and goes on. The bench's
//! clock is tied to the master's by the opener's t. A late datagram of a
//! session the bench served before never opens it again. A step request of
//! a session the bench does not know (the bench restarted) is answered with
//! "no session", or with `resume` adopted: the plant goes on from its own
//! state.

use crate::Error;
use bench_protocol::{Reply, Request};
use fmi2_host::{Fmu, Instance};
use fmi2_schema::model_description::Type;
use std::fmt;
use std::net::{SocketAddr, UdpSocket};
use std::time::Duration;

#[derive(Clone, Debug)]
pub struct BenchOptions {
    /// Drop every n-th reply datagram (0: none), to exercise the proxy's handling.
    pub drop_every: u64,
    /// Exit after this long without a request.
    pub idle_exit: Duration,
    /// Keep the plant's state and clock when a session opens, and adopt a
    /// session the bench does not know instead of refusing it.
    pub resume: bool,
    /// Print a line per session on standard error.
    pub log_sessions: bool,
}

impl Default for BenchOptions {
    fn default() -> Self {
        BenchOptions { drop_every: 0, idle_exit: Duration::from_secs(10), resume: false, log_sessions: false }
    }
}

/// What a bench did, counted over its run.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Served {
    /// Valid requests received (retransmissions and duplicates included).
    pub requests: u64,
    /// Requests answered by stepping or measuring the plant.
    pub steps: u64,
    /// Requests answered with the kept reply (duplicates, retransmissions).
    pub resent: u64,
    /// Requests older than the last one answered, or of a closed session: ignored.
    pub stale: u64,
    /// Sessions opened.
    pub sessions: u64,
    /// Sessions adopted (`resume`).
    pub adopted: u64,
    /// Step requests of an unknown session answered with "no session".
    pub refused: u64,
    /// Steps that caught up with the master's clock.
    pub caught_up: u64,
    /// The time those steps caught up, in seconds.
    pub caught_up_time: f64,
    /// Reply datagrams dropped on purpose (`drop_every`).
    pub dropped: u64,
    /// Datagrams that are no request for this plant.
    pub ignored: u64,
}

impl fmt::Display for Served {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} requests: {} steps, {} resent, {} stale ignored; {} sessions opened, {} adopted, {} refused; \
             {} catch-ups over {:.6} s; {} replies dropped; {} datagrams ignored",
            self.requests,
            self.steps,
            self.resent,
            self.stale,
            self.sessions,
            self.adopted,
            self.refused,
            self.caught_up,
            self.caught_up_time,
            self.dropped,
            self.ignored
        )
    }
}

/// The value references of the plant's Real inputs and outputs, in order.
pub fn interface(fmu: &Fmu) -> (Vec<u32>, Vec<u32>) {
    let of =
        |c: &str| fmu.md.variables().iter().filter(|v| v.causality == c && v.kind() == Type::Real).map(|v| v.value_reference).collect();
    (of("input"), of("output"))
}

/// A plant instance in its start state: the parameters set, initialized at t = 0.
fn start(fmu: &Fmu, vrs: &[u32], vals: &[f64]) -> Result<Instance, Error> {
    let mut plant = Instance::create(fmu, "bench")?;
    if !vrs.is_empty() {
        plant.set_real(vrs, vals)?;
    }
    plant.setup_experiment(0.0, None)?;
    plant.enter_initialization_mode()?;
    plant.exit_initialization_mode()?;
    Ok(plant)
}

/// The session being served.
struct Session {
    id: u32,
    /// The last seq answered; its reply is kept in `Bench::kept`.
    last_seq: u32,
    /// The master's time minus the bench's.
    offset: f64,
}

/// Sessions served before, so that their late datagrams never open them again.
const PAST: usize = 64;

/// Serves requests on `socket` until idle for `idle_exit`; what it did.
pub fn serve(fmu: &Fmu, parameters: &[(u32, f64)], socket: &UdpSocket, options: &BenchOptions) -> Result<Served, Error> {
    let (vrs, vals): (Vec<u32>, Vec<f64>) = parameters.iter().cloned().unzip();
    let mut plant = start(fmu, &vrs, &vals)?;
    // Whether the plant is as it started (no step since).
    let mut fresh = true;
    let (inputs, outputs) = interface(fmu);
    socket.set_read_timeout(Some(options.idle_exit)).map_err(|e| Error::Invalid(e.to_string()))?;
    let mut s = Served::default();
    let mut t = 0.0; // the bench's clock
    let mut session: Option<Session> = None;
    let mut past = [0u32; PAST];
    let mut past_next = 0;
    let mut buf = vec![0u8; 65536];
    let mut values_in = vec![0.0; inputs.len()];
    let mut values_out = vec![0.0; outputs.len()];
    let mut kept = Vec::with_capacity(bench_protocol::reply_len(outputs.len()));
    let mut refusal = Vec::with_capacity(bench_protocol::NO_SESSION_LEN);
    let mut replies = 0u64;
    let send = |datagram: &[u8], to: SocketAddr, replies: &mut u64, s: &mut Served| {
        *replies += 1;
        if options.drop_every > 0 && *replies % options.drop_every == 0 {
            s.dropped += 1; // the reply is lost on the way
            return;
        }
        if let Err(e) = socket.send_to(datagram, to) {
            eprintln!("bench: the reply to {to} could not be sent: {e}");
        }
    };
    loop {
        let (n, from) = match socket.recv_from(&mut buf) {
            Ok(x) => x,
            Err(e) if matches!(e.kind(), std::io::ErrorKind::WouldBlock | std::io::ErrorKind::TimedOut) => return Ok(s),
            Err(e) if e.kind() == std::io::ErrorKind::ConnectionRefused => continue, // an earlier reply's ICMP
            Err(e) => return Err(Error::Invalid(format!("bench socket: {e}"))),
        };
        let Some(q) = Request::decode_into(&buf[..n], &mut values_in) else {
            if let Some(count) = Request::count(&buf[..n]).filter(|&c| c != inputs.len()) {
                eprintln!("bench: a request from {from} with {count} inputs; {} has {}", fmu.model_identifier(), inputs.len());
            }
            s.ignored += 1;
            continue;
        };
        s.requests += 1;
        match &session {
            Some(cur) if cur.id == q.session => {
                if q.seq == cur.last_seq {
                    s.resent += 1;
                    send(&kept, from, &mut replies, &mut s);
                    continue;
                }
                if q.seq < cur.last_seq {
                    s.stale += 1;
                    continue;
                }
            }
            _ if past.contains(&q.session) => {
                s.stale += 1; // a late datagram of a session served before
                continue;
            }
            _ => {
                let resumed = !q.opens();
                if resumed && !options.resume {
                    s.refused += 1;
                    bench_protocol::encode_no_session(q.session, q.seq, &mut refusal);
                    send(&refusal, from, &mut replies, &mut s);
                    continue;
                }
                if let Some(old) = session.take() {
                    past[past_next] = old.id;
                    past_next = (past_next + 1) % PAST;
                }
                if !options.resume && !fresh {
                    plant = start(fmu, &vrs, &vals)?;
                    (fresh, t) = (true, 0.0);
                }
                if resumed {
                    s.adopted += 1;
                } else {
                    s.sessions += 1;
                }
                if options.log_sessions {
                    let how = match (resumed, options.resume) {
                        (true, _) => "adopted (the plant goes on from its own state)",
                        (false, true) => "opened (the plant goes on from its own state)",
                        (false, false) => "opened (the plant from its start state)",
                    };
                    eprintln!("bench: session {:08x} of {from} {how} at t = {} (seq {})", q.session, q.t, q.seq);
                }
                session = Some(Session { id: q.session, last_seq: q.seq.wrapping_sub(1), offset: q.t - t });
            }
        }
        let Some(cur) = session.as_mut() else { continue };
        if q.h > 0.0 {
            // How far the bench's clock is behind the master's (requests lost).
            let behind = q.t - cur.offset - t;
            let tolerance = 1e-6 * q.h;
            let step = if behind > tolerance {
                s.caught_up += 1;
                s.caught_up_time += behind;
                behind + q.h
            } else {
                if behind < -tolerance {
                    // The master went back (it restored an earlier state):
                    // the plant cannot; the clocks are tied again here.
                    cur.offset = q.t - t;
                }
                q.h
            };
            plant.set_real(&inputs, &values_in)?;
            plant.do_step(t, step)?;
            t += step;
            fresh = false;
        }
        plant.get_real(&outputs, &mut values_out)?;
        s.steps += 1;
        cur.last_seq = q.seq;
        Reply::encode_parts(q.session, q.seq, t + cur.offset, &values_out, &mut kept);
        send(&kept, from, &mut replies, &mut s);
    }
}
