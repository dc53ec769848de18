//! The proxy as an FMI model. Its interface comes with the FMU: when an
//! instance is created, it reads the modelDescription.xml next to the
//! FMU's `resources` folder (once per FMU and process). Each doStep sends
//! the inputs to the bench and waits for its measurement (lockstep; see
//! the `bench-protocol` crate).
//!
//! The link's policy:
//! - every initialization opens a new session (a nonzero id of its own) with
//!   the request seq 1, h = 0; each step is the next seq;
//! - a reply is used only if its session and seq are those of the current
//!   request and it comes from the bench's address; any other reply
//!   (duplicated, reordered, late, of another session) is discarded and
//!   counted in `stale_replies`;
//! - within a step's `timeout` the request is sent `retries` more times (the
//!   same seq) at evenly spaced instants, so that one lost datagram does not
//!   lose the step;
//! - a step without a valid reply within `timeout` is lost: the outputs hold
//!   their last values, `lost_packets` grows and the step returns
//!   fmi2Warning; after `max_lost` lost steps in a row, fmi2Discard;
//! - a bench that does not know the session (it restarted) says so, and the
//!   step fails with fmi2Error;
//! - initialization has no values to hold: its opening request is tried
//!   like `max_lost` steps in a row before it fails with fmi2Error.
//!
//! A step's deadline bounds every wait: the proxy never hangs.

use crate::interface::Layout;
use bench_protocol::{Answer, Request};
use fmi2_schema::ModelDescription;
use fmi2_slave::{Experiment, Model, ModelError, ModelInfo, Restored, SnapshotError, StateReader, StateWriter, Values};
use std::io::ErrorKind;
use std::net::{Ipv4Addr, SocketAddr, SocketAddrV4, UdpSocket};
use std::path::Path;
use std::sync::Mutex;
use std::sync::atomic::{AtomicU32, Ordering};
use std::time::{Duration, Instant};

/// The shortest and the longest sleep while a reply is awaited: a reply is
/// noticed within 0.1 ms of its arrival (a reply on a local network takes a
/// few hundred microseconds).
const MIN_NAP: Duration = Duration::from_micros(10);
const MAX_NAP: Duration = Duration::from_micros(100);

fn read_interface(resources: Option<&Path>) -> Result<&'static ModelInfo, String> {
    let resources = resources.ok_or(
        "the bench proxy reads its interface from the modelDescription.xml of its FMU: give fmi2Instantiate the \
         FMU's resource location",
    )?;
    let file = resources.parent().unwrap_or(resources).join("modelDescription.xml");
    let key = file.canonicalize().unwrap_or_else(|_| file.clone());
    // Read once per modelDescription and process, however many instances
    // are created; freed when the library is unloaded.
    fmi2_slave::boundary::kept::cached(&key.to_string_lossy(), || {
        let text = std::fs::read_to_string(&file).map_err(|e| format!("cannot read the proxy's interface {}: {e}", file.display()))?;
        let md = ModelDescription::parse(&text)?;
        let info = fmi2_slave::description::model_info(&md).map_err(|e| format!("{}: {e}", file.display()))?;
        Layout::of(info)?;
        Ok(info)
    })
}

/// A new session id: nonzero, and different for every call (std's randomly
/// keyed hasher over the time, the process and a counter).
fn new_session() -> u32 {
    use std::hash::{BuildHasher, Hasher};
    static COUNTER: AtomicU32 = AtomicU32::new(0);
    let mut h = std::collections::hash_map::RandomState::new().build_hasher();
    h.write_u128(std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.as_nanos()));
    h.write_u32(std::process::id());
    h.write_u32(COUNTER.fetch_add(1, Ordering::Relaxed));
    let x = h.finish();
    match (x ^ (x >> 32)) as u32 {
        0 => 1,
        s => s,
    }
}

/// The session a process last used with a bench, and the last seq it sent.
/// The link is not part of an FMU state: a bench cannot go back in time.
/// A restored state goes on with the link as it is (the seq only grows), so
/// that a bench never mistakes a step after fmi2SetFMUstate for a
/// retransmission of one it answered before.
#[derive(Clone, Copy, Debug)]
struct Link {
    bench: SocketAddrV4,
    session: u32,
    seq: u32,
}

static LINKS: Mutex<[Option<Link>; 16]> = Mutex::new([None; 16]);

fn note_link(bench: SocketAddrV4, session: u32, seq: u32) {
    let mut links = LINKS.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(l) = links.iter_mut().flatten().find(|l| l.bench == bench) {
        (l.session, l.seq) = (session, seq);
        return;
    }
    let slot = match links.iter().position(Option::is_none) {
        Some(k) => k,
        None => {
            links.rotate_left(1); // the oldest bench gives way
            links.len() - 1
        }
    };
    links[slot] = Some(Link { bench, session, seq });
}

fn last_link(bench: SocketAddrV4) -> Option<(u32, u32)> {
    let links = LINKS.lock().unwrap_or_else(|e| e.into_inner());
    links.iter().flatten().find(|l| l.bench == bench).map(|l| (l.session, l.seq))
}

/// How one request ended.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Outcome {
    /// A valid reply came in time; it is in `outputs`.
    Reply,
    /// No valid reply within the timeout.
    Lost,
    /// The bench does not know the session.
    NoSession,
}

#[derive(Debug)]
pub struct Proxy {
    layout: Layout,
    socket: Option<UdpSocket>,
    bench: Option<SocketAddrV4>,
    timeout: Duration,
    retries: u32,
    max_lost: u32,
    session: u32,
    seq: u32,
    lost: u32,
    lost_in_a_row: u32,
    stale: u32,
    outputs: Vec<f64>,
    /// Where a reply is decoded before it is known to be the current one.
    scratch: Vec<f64>,
    /// Reused for every request, so that a step does not allocate.
    request: Request,
    datagram: Vec<u8>,
    received: Vec<u8>,
}

impl Proxy {
    fn bench_name(&self) -> String {
        self.bench.map_or("?".into(), |b| b.to_string())
    }

    fn connect(&mut self, v: &Values) -> Result<(), ModelError> {
        let l = &self.layout;
        let ip = Ipv4Addr::new(
            v.integer(l.bench_ip[0]) as u8,
            v.integer(l.bench_ip[1]) as u8,
            v.integer(l.bench_ip[2]) as u8,
            v.integer(l.bench_ip[3]) as u8,
        );
        let bench = SocketAddrV4::new(ip, v.integer(l.bench_port) as u16);
        let timeout = v.real(l.timeout);
        // The declared ranges are checked when set; a restored state is
        // checked here again.
        self.timeout = Duration::try_from_secs_f64(timeout)
            .ok()
            .filter(|d| !d.is_zero() && *d <= Duration::from_secs(10))
            .ok_or_else(|| ModelError::parameter("timeout", timeout, "must lie in [1e-4, 10] s"))?;
        let retries = v.integer(l.retries);
        self.retries = u32::try_from(retries)
            .ok()
            .filter(|r| *r <= 10)
            .ok_or_else(|| ModelError::parameter("retries", f64::from(retries), "must lie in [0, 10]"))?;
        self.max_lost = v.integer(l.max_lost).max(1) as u32;
        if self.socket.is_none() || self.bench != Some(bench) {
            let local = if ip.is_loopback() { Ipv4Addr::LOCALHOST } else { Ipv4Addr::UNSPECIFIED };
            let socket = UdpSocket::bind(SocketAddrV4::new(local, 0))
                .and_then(|s| s.set_nonblocking(true).map(|()| s))
                .map_err(|e| ModelError::Error(format!("cannot open a UDP socket for the bench at {bench}: {e}")))?;
            self.socket = Some(socket);
        }
        self.bench = Some(bench);
        Ok(())
    }

    /// Opens a new session: its first request (seq 1, h = 0) asks for the
    /// bench's current state.
    fn open(&mut self, v: &Values, t: f64) -> Result<Outcome, ModelError> {
        self.session = new_session();
        self.seq = 0;
        self.exchange(v, t, 0.0)
    }

    /// The next request, retransmitted `retries` times within `timeout`,
    /// and its reply.
    fn exchange(&mut self, v: &Values, t: f64, h: f64) -> Result<Outcome, ModelError> {
        let Some(bench) = self.bench else {
            return Err(ModelError::Error("the proxy is not connected (initialization has not ended)".into()));
        };
        self.seq = self
            .seq
            .checked_add(1)
            .ok_or_else(|| ModelError::Error(format!("session {:08x} has used every sequence number: initialize again", self.session)))?;
        note_link(bench, self.session, self.seq);
        self.request.session = self.session;
        self.request.seq = self.seq;
        self.request.t = t;
        self.request.h = h;
        for (x, &vr) in self.request.inputs.iter_mut().zip(&self.layout.inputs) {
            *x = v.real(vr);
        }
        self.request.encode_into(&mut self.datagram);
        self.transact()
    }

    /// Sends the current request `retries` + 1 times, evenly spaced within
    /// `timeout`, until its reply comes. The socket does not block: it is
    /// polled with short sleeps, so that the instants of the sends and the
    /// end of the wait are those asked for (a socket's receive timeout is
    /// counted in the kernel's ticks, several milliseconds late).
    fn transact(&mut self) -> Result<Outcome, ModelError> {
        let (Some(socket), Some(bench)) = (&self.socket, self.bench) else {
            return Err(ModelError::Error("the proxy is not connected (initialization has not ended)".into()));
        };
        let start = Instant::now();
        let sends = self.retries + 1;
        for k in 1..=sends {
            if let Err(e) = socket.send_to(&self.datagram, bench) {
                return Err(ModelError::Error(format!("sending to the bench at {bench} failed: {e}")));
            }
            // The next send (or the end of the step's wait) is due then.
            let until = start + self.timeout * k / sends;
            let mut nap = MIN_NAP;
            loop {
                let now = Instant::now();
                if now >= until {
                    break;
                }
                match socket.recv_from(&mut self.received) {
                    Ok((n, from)) => match Answer::decode_into(&self.received[..n], &mut self.scratch) {
                        Some(a) if from == SocketAddr::V4(bench) && a.session() == self.session && a.seq() == self.seq => {
                            if let Answer::NoSession { .. } = a {
                                return Ok(Outcome::NoSession);
                            }
                            self.outputs.copy_from_slice(&self.scratch);
                            return Ok(Outcome::Reply);
                        }
                        // Stale, duplicated, reordered, or from another address.
                        Some(_) => self.stale = self.stale.saturating_add(1),
                        None => {} // not a reply of this protocol
                    },
                    // Nothing yet (or the error of an earlier datagram that
                    // nobody received): wait a little, longer the longer it takes.
                    Err(e) if matches!(e.kind(), ErrorKind::WouldBlock | ErrorKind::TimedOut | ErrorKind::ConnectionRefused) => {
                        std::thread::sleep(nap.min(until - now));
                        nap = (nap * 2).min(MAX_NAP);
                    }
                    Err(e) => return Err(ModelError::Error(format!("receiving from the bench at {bench} failed: {e}"))),
                }
            }
        }
        Ok(Outcome::Lost)
    }

    fn write_counters(&self, v: &mut Values) {
        v.set_integer(self.layout.lost_packets, self.lost.min(i32::MAX as u32) as i32);
        v.set_integer(self.layout.stale_replies, self.stale.min(i32::MAX as u32) as i32);
    }

    fn write(&self, v: &mut Values) {
        for (&vr, &x) in self.layout.outputs.iter().zip(&self.outputs) {
            v.set_real(vr, x);
        }
        self.write_counters(v);
    }

    fn lost_session(&self, t: f64) -> ModelError {
        ModelError::Error(format!(
            "the bench at {} does not know this proxy's session {:08x} (at t = {t}): it lost the session (restarted?) or \
             another proxy opened one on it; the run cannot go on (initialize again, or give the bench --resume to adopt \
             the session)",
            self.bench_name(),
            self.session
        ))
    }
}

impl Model for Proxy {
    fn info(resources: Option<&Path>) -> Result<&'static ModelInfo, String> {
        read_interface(resources)
    }

    fn new(info: &'static ModelInfo, _: Option<&Path>) -> Self {
        // `info` passed `Layout::of` when it was read.
        let layout = Layout::of(info).unwrap_or_else(|_| Layout {
            inputs: vec![],
            outputs: vec![],
            lost_packets: 0,
            bench_ip: [0; 4],
            bench_port: 0,
            timeout: 0,
            max_lost: 0,
            retries: 0,
            stale_replies: 0,
        });
        let (n, m) = (layout.inputs.len(), layout.outputs.len());
        Proxy {
            socket: None,
            bench: None,
            timeout: Duration::from_millis(100),
            retries: 2,
            max_lost: 10,
            session: 0,
            seq: 0,
            lost: 0,
            lost_in_a_row: 0,
            stale: 0,
            outputs: vec![0.0; m],
            scratch: vec![0.0; m],
            request: Request { session: 0, seq: 0, t: 0.0, h: 0.0, inputs: vec![0.0; n] },
            datagram: Vec::with_capacity(bench_protocol::request_len(n)),
            // One byte more than a reply: a longer datagram shows as one.
            received: vec![0; bench_protocol::reply_len(m) + 1],
            layout,
        }
    }

    fn validate(&self, _: &Values) -> Result<(), ModelError> {
        Ok(())
    }

    /// During initialization mode the outputs are the bench's current
    /// state, so that a master can start a controller bumplessly (best
    /// effort here; exiting initialization fails if the bench is silent).
    fn update_initial(&mut self, v: &mut Values, time: f64) {
        if self.connect(v).is_ok() && self.open(v, time) == Ok(Outcome::Reply) {
            self.write(v);
        }
    }

    fn initialize(&mut self, v: &mut Values, e: &Experiment) -> Result<(), ModelError> {
        self.connect(v)?;
        // A new session; the bench's state when initialization ends, for a
        // bumpless start. There is nothing to hold yet: the opening request
        // is tried like max_lost steps in a row before initialization fails.
        let mut outcome = self.open(v, e.start_time)?;
        for _ in 1..self.max_lost {
            if outcome != Outcome::Lost {
                break;
            }
            outcome = self.transact()?;
        }
        match outcome {
            Outcome::Reply => {
                self.write(v);
                Ok(())
            }
            Outcome::Lost => Err(ModelError::Error(format!(
                "the bench at {} did not answer within {} s, {} times in a row (max_lost = {}, {} retransmissions each), \
                 when initialization ended",
                self.bench_name(),
                self.timeout.as_secs_f64(),
                self.max_lost,
                self.max_lost,
                self.retries
            ))),
            Outcome::NoSession => Err(self.lost_session(e.start_time)),
        }
    }

    fn do_step(&mut self, v: &mut Values, t: f64, h: f64) -> Result<(), ModelError> {
        let outcome = if self.session == 0 {
            // A restored state without a session: open one first.
            match self.open(v, t)? {
                Outcome::Reply => self.exchange(v, t, h)?,
                other => other,
            }
        } else {
            self.exchange(v, t, h)?
        };
        match outcome {
            Outcome::Reply => {
                self.lost_in_a_row = 0;
                self.write(v);
                Ok(())
            }
            Outcome::NoSession => {
                self.write_counters(v);
                Err(self.lost_session(t))
            }
            Outcome::Lost => {
                self.lost = self.lost.saturating_add(1);
                self.lost_in_a_row = self.lost_in_a_row.saturating_add(1);
                self.write_counters(v);
                if self.lost_in_a_row >= self.max_lost {
                    return Err(ModelError::Discard(format!(
                        "the bench at {} did not answer {} times in a row (max_lost = {}; timeout {} s each, {} \
                         retransmissions): giving up on the step at t = {t}",
                        self.bench_name(),
                        self.lost_in_a_row,
                        self.max_lost,
                        self.timeout.as_secs_f64(),
                        self.retries
                    )));
                }
                Err(ModelError::Warning(format!(
                    "no reply from the bench at {} for the step at t = {t} within {} s ({} retransmissions): holding the \
                     last values ({} lost so far, {} in a row of max_lost = {})",
                    self.bench_name(),
                    self.timeout.as_secs_f64(),
                    self.retries,
                    self.lost,
                    self.lost_in_a_row,
                    self.max_lost
                )))
            }
        }
    }

    fn save(&self, w: &mut StateWriter<'_>) {
        w.u32(self.session);
        w.u32(self.seq);
        w.u32(self.lost);
        w.u32(self.lost_in_a_row);
        w.u32(self.stale);
        for &x in &self.outputs {
            w.f64(x);
        }
    }

    fn restore(&mut self, r: &mut StateReader<'_>, v: &Values, restored: Restored) -> Result<(), SnapshotError> {
        self.session = r.u32()?;
        self.seq = r.u32()?;
        self.lost = r.u32()?;
        self.lost_in_a_row = r.u32()?;
        self.stale = r.u32()?;
        for x in self.outputs.iter_mut() {
            *x = r.f64()?;
        }
        if !restored.initialized {
            return Ok(()); // initialization connects and measures again
        }
        if self.lost_in_a_row > self.lost {
            return Err(SnapshotError::Rejected(format!("{} losses in a row, but {} in all", self.lost_in_a_row, self.lost)));
        }
        for (k, x) in self.outputs.iter().enumerate() {
            if !x.is_finite() {
                return Err(SnapshotError::Rejected(format!("output {k} = {x} is not a finite number")));
            }
        }
        // The bench is reached again with the restored parameters, on the
        // link as it is now (see `Link`).
        if let Err(ModelError::Error(m) | ModelError::Discard(m) | ModelError::Warning(m)) = self.connect(v) {
            return Err(SnapshotError::Rejected(m));
        }
        if let Some((session, seq)) = self.bench.and_then(last_link) {
            (self.session, self.seq) = (session, seq);
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use bench_protocol::{Reply, RequestHeader};
    use fmi2_slave::Variable;

    static TOY_VARIABLES: [Variable; 3] =
        [Variable::real(0, "u").input(0.0), Variable::real(1, "y").output(), Variable::real(2, "z").output()];
    static TOY: ModelInfo = ModelInfo {
        model_identifier: "Toy",
        description: "a plant with one input and two outputs",
        author: "",
        copyright: "",
        license: "",
        variables: &TOY_VARIABLES,
        units: &[],
        default_start_time: 0.0,
        default_stop_time: 1.0,
        default_step_size: 1e-3,
        can_interpolate_inputs: false,
        outputs_depend_on_inputs: false,
    };

    /// A proxy of the toy plant pointed at `port`, and its values.
    fn proxy(port: u16, timeout: f64, retries: i32, max_lost: i32) -> (Proxy, Values, Layout) {
        let info = crate::proxy_info(&TOY).expect("the toy's proxy");
        let l = Layout::of(info).expect("its layout");
        let mut v = Values::at_start(info.variables);
        v.set_integer(l.bench_port, i32::from(port));
        v.set_integer(l.retries, retries);
        v.set_integer(l.max_lost, max_lost);
        v.set_real(l.timeout, timeout);
        (Proxy::new(info, None), v, l)
    }

    const START: Experiment = Experiment { start_time: 0.0, stop_time: None, tolerance: None };

    /// A scripted bench on loopback: `answer(k, request)` gives the datagrams
    /// sent back for the k-th request received (0, 1, ...), as (from the
    /// bench's socket or from another one, datagram). It stops after 300 ms
    /// without a request.
    fn bench<F>(answer: F) -> (u16, std::thread::JoinHandle<Vec<RequestHeader>>)
    where
        F: FnMut(usize, RequestHeader) -> Vec<(bool, Vec<u8>)> + Send + 'static,
    {
        let socket = UdpSocket::bind("127.0.0.1:0").expect("a socket");
        let port = socket.local_addr().expect("its address").port();
        let handle = std::thread::spawn(move || {
            let mut answer = answer;
            let other = UdpSocket::bind("127.0.0.1:0").expect("another socket");
            socket.set_read_timeout(Some(Duration::from_millis(300))).expect("a timeout");
            let (mut buf, mut inputs, mut seen) = ([0u8; 1024], [0.0; 1], Vec::new());
            while let Ok((n, from)) = socket.recv_from(&mut buf) {
                let q = Request::decode_into(&buf[..n], &mut inputs).expect("a request of the toy");
                for (ours, d) in answer(seen.len(), q) {
                    (if ours { &socket } else { &other }).send_to(&d, from).expect("sent");
                }
                seen.push(q);
            }
            seen
        });
        (port, handle)
    }

    fn reply(session: u32, seq: u32, y: f64) -> Vec<u8> {
        let mut d = Vec::new();
        Reply { session, seq, t: 0.0, outputs: vec![y, -y] }.encode_into(&mut d);
        d
    }

    #[test]
    fn only_the_reply_to_the_current_request_is_used() {
        // Before each right reply: one of the step before, one of another
        // session, one from another address, and garbage.
        let (port, b) = bench(|_, q| {
            vec![
                (true, reply(q.session, q.seq.wrapping_sub(1), -1.0)),
                (true, reply(q.session ^ 1, q.seq, -2.0)),
                (false, reply(q.session, q.seq, -3.0)),
                (true, b"MKR3 garbage".to_vec()),
                (true, reply(q.session, q.seq, f64::from(q.seq))),
            ]
        });
        let (mut p, mut v, l) = proxy(port, 0.5, 2, 3);
        p.initialize(&mut v, &START).expect("initialized");
        assert_eq!(v.real(1), 1.0);
        for k in 0..3 {
            assert_eq!(p.do_step(&mut v, f64::from(k) * 1e-3, 1e-3), Ok(()));
            assert_eq!((v.real(1), v.real(2)), (f64::from(k + 2), -f64::from(k + 2)));
        }
        assert_eq!((v.integer(l.lost_packets), v.integer(l.stale_replies)), (0, 12));
        let seen = b.join().expect("the bench");
        // One send per step (no reply was missing), seq 1 opening with h = 0.
        assert_eq!(seen.iter().map(|q| (q.seq, q.h)).collect::<Vec<_>>(), vec![(1, 0.0), (2, 1e-3), (3, 1e-3), (4, 1e-3)]);
        assert!(seen.iter().all(|q| q.session == seen[0].session && q.session != 0));
    }

    #[test]
    fn a_lost_datagram_is_sent_again_within_the_step() {
        // The bench hears only every second copy of a request.
        let (port, b) = bench(|k, q| if k % 2 == 0 { vec![] } else { vec![(true, reply(q.session, q.seq, f64::from(q.seq)))] });
        // A timeout far above a loaded machine's scheduling stalls, so that
        // only the scripted losses count.
        let (mut p, mut v, l) = proxy(port, 0.24, 2, 3);
        p.initialize(&mut v, &START).expect("initialized");
        for k in 0..3 {
            let start = Instant::now();
            assert_eq!(p.do_step(&mut v, f64::from(k) * 1e-3, 1e-3), Ok(()));
            // The second send came a third of the timeout after the first (the
            // proxy waits for its instant; no upper bound: that is the scheduler's).
            let took = start.elapsed();
            assert!(took >= Duration::from_millis(79), "{took:?}");
            assert_eq!(v.real(1), f64::from(k + 2));
        }
        assert_eq!((v.integer(l.lost_packets), v.integer(l.stale_replies)), (0, 0));
        let seen = b.join().expect("the bench");
        assert_eq!(seen.iter().map(|q| q.seq).collect::<Vec<_>>(), vec![1, 1, 2, 2, 3, 3, 4, 4]);
    }

    #[test]
    fn lost_steps_hold_warn_and_discard_after_max_lost() {
        // The bench answers the opener and then nothing.
        let (port, b) = bench(|k, q| if k == 0 { vec![(true, reply(q.session, q.seq, 7.0))] } else { vec![] });
        let (mut p, mut v, l) = proxy(port, 0.02, 1, 3);
        p.initialize(&mut v, &START).expect("initialized");
        let start = Instant::now();
        for k in 0..2 {
            match p.do_step(&mut v, f64::from(k) * 1e-3, 1e-3) {
                Err(ModelError::Warning(m)) => assert!(m.contains("holding the last values"), "{m}"),
                other => panic!("{other:?}"),
            }
            assert_eq!((v.real(1), v.integer(l.lost_packets)), (7.0, k + 1));
        }
        match p.do_step(&mut v, 2e-3, 1e-3) {
            Err(ModelError::Discard(m)) => {
                assert!(m.contains("3 times in a row") && m.contains("max_lost = 3") && m.contains("timeout 0.02 s"), "{m}");
                assert!(m.contains(&format!("127.0.0.1:{port}")), "{m}");
            }
            other => panic!("{other:?}"),
        }
        // Three steps of 20 ms: it never hangs (the bound leaves room for a
        // loaded machine's stalls).
        assert!(start.elapsed() < Duration::from_secs(2), "{:?}", start.elapsed());
        assert_eq!(v.integer(l.lost_packets), 3);
        // Two sends per step (one retransmission), then silence.
        assert_eq!(b.join().expect("the bench").len(), 1 + 3 * 2);
    }

    #[test]
    fn a_bench_that_does_not_know_the_session_fails_the_step() {
        let (port, b) = bench(|k, q| {
            let mut d = Vec::new();
            if k == 0 {
                d = reply(q.session, q.seq, 1.0);
            } else {
                bench_protocol::encode_no_session(q.session, q.seq, &mut d);
            }
            vec![(true, d)]
        });
        let (mut p, mut v, _) = proxy(port, 0.5, 2, 3);
        p.initialize(&mut v, &START).expect("initialized");
        match p.do_step(&mut v, 0.0, 1e-3) {
            Err(ModelError::Error(m)) => assert!(m.contains("restarted?") && m.contains(&format!("127.0.0.1:{port}")), "{m}"),
            other => panic!("{other:?}"),
        }
        assert_eq!(b.join().expect("the bench").len(), 2);
    }

    #[test]
    fn initialization_tries_the_opener_like_max_lost_steps() {
        // The bench hears the opener only the fifth time (retries 1: two sends a try).
        let (port, b) = bench(|k, q| if k < 4 { vec![] } else { vec![(true, reply(q.session, q.seq, 3.0))] });
        let (mut p, mut v, _) = proxy(port, 0.02, 1, 3);
        assert_eq!(p.initialize(&mut v, &START), Ok(()));
        assert_eq!(v.real(1), 3.0);
        assert!(b.join().expect("the bench").iter().all(|q| q.seq == 1 && q.h == 0.0));
        // A silent bench: initialization fails after max_lost tries.
        let (port, b) = bench(|_, _| vec![]);
        let (mut p, mut v, _) = proxy(port, 0.02, 1, 3);
        match p.initialize(&mut v, &START) {
            Err(ModelError::Error(m)) => assert!(m.contains("did not answer within 0.02 s, 3 times in a row"), "{m}"),
            other => panic!("{other:?}"),
        }
        assert_eq!(b.join().expect("the bench").len(), 6);
    }

    #[test]
    fn sessions_are_nonzero_and_new_each_time() {
        let ids: Vec<u32> = (0..1000).map(|_| new_session()).collect();
        assert!(ids.iter().all(|&s| s != 0));
        let mut unique = ids.clone();
        unique.sort_unstable();
        unique.dedup();
        assert_eq!(unique.len(), ids.len());
    }

    #[test]
    fn the_link_table_keeps_the_last_session_and_seq_of_each_bench() {
        let a = SocketAddrV4::new(Ipv4Addr::new(10, 1, 2, 3), 4000);
        note_link(a, 7, 1);
        note_link(a, 7, 9);
        assert_eq!(last_link(a), Some((7, 9)));
        // More benches than slots: the oldest give way, the newest stay.
        for p in 0..40 {
            note_link(SocketAddrV4::new(Ipv4Addr::new(10, 9, 9, 9), 5000 + p), 1, u32::from(p));
        }
        assert_eq!(last_link(SocketAddrV4::new(Ipv4Addr::new(10, 9, 9, 9), 5039)), Some((1, 39)));
        assert_eq!(last_link(SocketAddrV4::new(Ipv4Addr::new(10, 9, 9, 9), 5000)), None);
    }
}
