//! HydraulicMuscleArmProxy: an FMU with the plant's inputs and outputs
//! (HydraulicMuscleArm) whose doStep is answered by a test bench over UDP.
//! A master swaps the plant FMU for this one and keeps the controller FMU.
//!
//! Why a proxy FMU rather than an adapter inside our master: it works in
//! every master the plant FMU works in (fmpy, libcosim, Ecos, containers),
//! so the hardware-in-the-loop setup is the simulation setup with one FMU
//! exchanged.
//!
//! Each doStep sends u_v and waits for the bench's reply (lockstep; see
//! `protocol`). A reply that does not come within `timeout` is counted as
//! lost: the outputs hold their last values, `lost_packets` grows, a warning
//! is logged, and after `max_lost` losses in a row the step fails with
//! fmi2Error. The socket timeout bounds every wait: the proxy never hangs.

pub mod protocol;

use fmi2_slave::{Experiment, Model, ModelError, ModelInfo, SnapshotError, StateReader, StateWriter, Values, Variable, Vr};
use protocol::{OUTPUTS, Reply, Request};
use std::net::{Ipv4Addr, SocketAddrV4, UdpSocket};
use std::time::{Duration, Instant};

pub const U_V: Vr = 0;
/// theta, theta_enc, omega, p_m, q_v, x_v, V_m, F_m, V_in: the plant's
/// outputs, in the order of the protocol.
pub const FIRST_OUTPUT: Vr = 1;
pub const LOST_PACKETS: Vr = 10;
pub const BENCH_IP: [Vr; 4] = [11, 12, 13, 14];
pub const BENCH_PORT: Vr = 15;
pub const TIMEOUT: Vr = 16;
pub const MAX_LOST: Vr = 17;

const fn out(vr: Vr, name: &'static str, unit: &'static str, text: &'static str) -> Variable {
    Variable::real(vr, name).output().unit(unit).describe(text)
}

const fn octet(vr: Vr, name: &'static str, v: f64) -> Variable {
    Variable::integer(vr, name).parameter(v).range(0.0, 255.0).describe("Octet of the bench's IPv4 address (a.b.c.d)")
}

pub static VARIABLES: [Variable; 18] = [
    Variable::real(U_V, "u_v").input(0.0).unit("V").describe("Valve command, sent to the bench"),
    out(1, "theta", "rad", "Arm angle (from the bench)").display("deg"),
    out(2, "theta_enc", "rad", "Encoder angle (from the bench)").display("deg"),
    out(3, "omega", "rad/s", "Angular velocity (from the bench)").display("deg/s"),
    out(4, "p_m", "Pa", "Muscle gauge pressure (from the bench)").display("bar"),
    out(5, "q_v", "m3/s", "Valve flow (from the bench)").display("L/min"),
    out(6, "x_v", "V", "Spool position (from the bench)"),
    out(7, "V_m", "m3", "Muscle volume (from the bench)").display("ml"),
    out(8, "F_m", "N", "Muscle tension (from the bench)"),
    out(9, "V_in", "m3", "Delivered oil volume (from the bench)").display("ml"),
    Variable::integer(LOST_PACKETS, "lost_packets").output().describe("Replies that did not come in time since initialization"),
    octet(11, "bench_ip_a", 127.0),
    octet(12, "bench_ip_b", 0.0),
    octet(13, "bench_ip_c", 0.0),
    octet(14, "bench_ip_d", 1.0),
    Variable::integer(BENCH_PORT, "bench_port").parameter(50400.0).range(1.0, 65535.0).describe("UDP port of the bench"),
    Variable::real(TIMEOUT, "timeout")
        .parameter(0.1)
        .range(1e-4, 10.0)
        .unit("s")
        .display("ms")
        .describe("How long a step waits for the bench's reply"),
    Variable::integer(MAX_LOST, "max_lost")
        .parameter(10.0)
        .range(1.0, 1e6)
        .describe("Lost replies in a row after which the step fails with fmi2Error"),
];

pub const INFO: ModelInfo = ModelInfo {
    model_identifier: "HydraulicMuscleArmProxy",
    description: "The HydraulicMuscleArm interface answered by a test bench over UDP (hardware in the loop)",
    author: "McKibben muscle FMUs",
    variables: &VARIABLES,
    default_start_time: 0.0,
    default_stop_time: 10.0,
    default_step_size: 1e-3,
    can_interpolate_inputs: false,
    outputs_depend_on_inputs: false,
};

#[derive(Debug, Default)]
pub struct Proxy {
    socket: Option<UdpSocket>,
    bench: Option<SocketAddrV4>,
    timeout: Duration,
    max_lost: u32,
    seq: u32,
    lost: u32,
    lost_in_a_row: u32,
    outputs: [f64; OUTPUTS],
}

impl Proxy {
    fn connect(&mut self, v: &Values) -> Result<(), ModelError> {
        let ip = Ipv4Addr::new(
            v.integer(BENCH_IP[0]) as u8,
            v.integer(BENCH_IP[1]) as u8,
            v.integer(BENCH_IP[2]) as u8,
            v.integer(BENCH_IP[3]) as u8,
        );
        let bench = SocketAddrV4::new(ip, v.integer(BENCH_PORT) as u16);
        let local = if ip.is_loopback() { Ipv4Addr::LOCALHOST } else { Ipv4Addr::UNSPECIFIED };
        let socket = UdpSocket::bind(SocketAddrV4::new(local, 0))
            .map_err(|e| ModelError::Error(format!("cannot open a UDP socket: {e}")))?;
        self.timeout = Duration::from_secs_f64(v.real(TIMEOUT));
        socket.set_read_timeout(Some(self.timeout)).map_err(|e| ModelError::Error(format!("UDP socket: {e}")))?;
        self.max_lost = v.integer(MAX_LOST) as u32;
        self.bench = Some(bench);
        self.socket = Some(socket);
        Ok(())
    }

    /// One request and its reply; `None` if no valid reply came in time.
    fn exchange(&mut self, t: f64, h: f64, u_v: f64) -> Result<Option<Reply>, ModelError> {
        let (Some(socket), Some(bench)) = (&self.socket, self.bench) else {
            return Err(ModelError::Error("the proxy is not connected (initialization has not ended)".into()));
        };
        self.seq = self.seq.wrapping_add(1);
        let request = Request { seq: self.seq, t, h, u_v };
        if let Err(e) = socket.send_to(&request.encode(), bench) {
            return Err(ModelError::Error(format!("sending to the bench at {bench} failed: {e}")));
        }
        let deadline = Instant::now() + self.timeout;
        let mut buf = [0u8; protocol::REPLY_LEN + 1];
        loop {
            let left = deadline.saturating_duration_since(Instant::now());
            if left.is_zero() {
                return Ok(None);
            }
            let _ = socket.set_read_timeout(Some(left));
            match socket.recv_from(&mut buf) {
                Ok((n, from)) if from == std::net::SocketAddr::V4(bench) => match Reply::decode(&buf[..n]) {
                    Some(r) if r.seq == self.seq => return Ok(Some(r)),
                    _ => continue, // a stale or garbled datagram: keep waiting
                },
                Ok(_) => continue, // from someone else
                Err(e) if matches!(e.kind(), std::io::ErrorKind::WouldBlock | std::io::ErrorKind::TimedOut) => {
                    return Ok(None);
                }
                Err(e) if e.kind() == std::io::ErrorKind::ConnectionRefused => return Ok(None),
                Err(e) => return Err(ModelError::Error(format!("receiving from the bench failed: {e}"))),
            }
        }
    }

    fn write(&self, v: &mut Values) {
        for (k, x) in self.outputs.iter().enumerate() {
            v.set_real(FIRST_OUTPUT + k as u32, *x);
        }
        v.set_integer(LOST_PACKETS, self.lost as i32);
    }
}

impl Model for Proxy {
    const INFO: ModelInfo = INFO;
    fn new() -> Self {
        Proxy::default()
    }
    fn validate(&self, _: &Values) -> Result<(), ModelError> {
        Ok(())
    }
    /// During initialization mode the outputs are the bench's current
    /// state, so that a master can start a controller bumplessly (best
    /// effort here; exiting initialization fails if the bench is silent).
    fn update_initial(&mut self, v: &mut Values, time: f64) {
        if self.connect(v).is_ok() {
            if let Ok(Some(r)) = self.exchange(time, 0.0, v.real(U_V)) {
                self.outputs = r.outputs;
                self.write(v);
            }
        }
    }
    fn initialize(&mut self, v: &mut Values, e: &Experiment) -> Result<(), ModelError> {
        self.connect(v)?;
        // The bench's state when initialization ends, for a bumpless start.
        match self.exchange(e.start_time, 0.0, v.real(U_V))? {
            Some(r) => self.outputs = r.outputs,
            None => {
                return Err(ModelError::Error(format!(
                    "the bench at {} did not answer within {} s",
                    self.bench.map_or("?".into(), |b| b.to_string()),
                    self.timeout.as_secs_f64()
                )));
            }
        }
        self.write(v);
        Ok(())
    }
    fn do_step(&mut self, v: &mut Values, t: f64, h: f64) -> Result<(), ModelError> {
        match self.exchange(t, h, v.real(U_V))? {
            Some(r) => {
                self.outputs = r.outputs;
                self.lost_in_a_row = 0;
            }
            None => {
                self.lost += 1;
                self.lost_in_a_row += 1;
                if self.lost_in_a_row >= self.max_lost {
                    return Err(ModelError::Error(format!(
                        "the bench did not answer {} times in a row (timeout {} s each); giving up",
                        self.lost_in_a_row,
                        self.timeout.as_secs_f64()
                    )));
                }
                v.set_integer(LOST_PACKETS, self.lost as i32);
                return Err(ModelError::Warning(format!(
                    "no reply from the bench for the step at t = {t}: holding the last values ({} lost so far)",
                    self.lost
                )));
            }
        }
        self.write(v);
        Ok(())
    }
    fn save(&self, w: &mut StateWriter<'_>) {
        w.u32(self.seq);
        w.u32(self.lost);
        w.u32(self.lost_in_a_row);
        for x in self.outputs {
            w.f64(x);
        }
    }
    fn restore(&mut self, r: &mut StateReader<'_>, v: &Values) -> Result<(), SnapshotError> {
        self.seq = r.u32()?;
        self.lost = r.u32()?;
        self.lost_in_a_row = r.u32()?;
        for x in &mut self.outputs {
            *x = r.f64()?;
        }
        // The bench is reached again with the restored parameters.
        if self.connect(v).is_err() {
            return Err(SnapshotError::Invalid("bench connection"));
        }
        Ok(())
    }
}

pub const DOCUMENTATION: &str = "<h2>Hardware in the loop</h2>
<p>This FMU has the inputs and outputs of HydraulicMuscleArm. Each fmi2DoStep(t, h) sends u_v to the bench at
bench_ip_a.b.c.d:bench_port and returns the bench's measurement at t + h (lockstep UDP, protocol in the source
<code>fmu-bench-proxy/src/protocol.rs</code>). A reply that does not come within <code>timeout</code> is lost: the
outputs hold their last values, <code>lost_packets</code> counts it, the step returns fmi2Warning with a log
message, and after <code>max_lost</code> losses in a row fmi2Error. When initialization ends, the proxy asks the
bench for its current state (h = 0) so that a controller can start bumplessly.</p>";

fmi2_slave::export_fmu!(crate::Proxy);
