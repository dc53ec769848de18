//! A test-bench emulator: a plant FMU in its own process, answering the
//! HydraulicMuscleArmProxy over UDP (protocol of the proxy crate). It stands
//! in for the real arm on a hardware-in-the-loop bench.

use crate::ffi::Instance;
use crate::fmu::Fmu;
use hydraulic_muscle_arm_proxy::protocol::{OUTPUTS, REQUEST_LEN, Reply, Request};
use std::net::UdpSocket;
use std::time::Duration;

/// The plant outputs the protocol carries, in its order.
pub const OUTPUT_NAMES: [&str; OUTPUTS] = ["theta", "theta_enc", "omega", "p_m", "q_v", "x_v", "V_m", "F_m", "V_in"];

pub struct BenchOptions {
    /// Drop every n-th reply (0: none), to exercise the proxy's handling.
    pub drop_every: u64,
    /// Exit after this long without a request.
    pub idle_exit: Duration,
}

/// Serves requests on `socket` until idle for `idle_exit`. Returns the
/// number of requests served.
pub fn serve(fmu: &Fmu, parameters: &[(u32, f64)], socket: &UdpSocket, options: &BenchOptions) -> Result<u64, String> {
    let mut plant = Instance::create(fmu, "bench")?;
    let vr = |n: &str| fmu.md.variable(n).map(|v| v.value_reference).ok_or(format!("the bench FMU has no `{n}`"));
    let outputs: Vec<u32> = OUTPUT_NAMES.iter().map(|n| vr(n)).collect::<Result<_, _>>()?;
    let u_v = vr("u_v")?;
    let (vrs, vals): (Vec<u32>, Vec<f64>) = parameters.iter().cloned().unzip();
    if !vrs.is_empty() {
        plant.set_real(&vrs, &vals).map_err(|e| e.to_string())?;
    }
    plant.setup_experiment(0.0, None).map_err(|e| e.to_string())?;
    plant.enter_initialization_mode().map_err(|e| e.to_string())?;
    plant.exit_initialization_mode().map_err(|e| e.to_string())?;
    socket.set_read_timeout(Some(options.idle_exit)).map_err(|e| e.to_string())?;
    let (mut t, mut served) = (0.0, 0u64);
    let mut buf = [0u8; REQUEST_LEN + 1];
    let mut values = [0.0; OUTPUTS];
    loop {
        let (n, from) = match socket.recv_from(&mut buf) {
            Ok(x) => x,
            Err(e) if matches!(e.kind(), std::io::ErrorKind::WouldBlock | std::io::ErrorKind::TimedOut) => return Ok(served),
            Err(e) => return Err(format!("bench socket: {e}")),
        };
        let Some(req) = Request::decode(&buf[..n]) else { continue };
        if req.h > 0.0 {
            plant.set_real(&[u_v], &[req.u_v]).map_err(|e| e.to_string())?;
            plant.do_step(t, req.h).map_err(|e| e.to_string())?;
            t += req.h;
        }
        plant.get_real(&outputs, &mut values).map_err(|e| e.to_string())?;
        served += 1;
        if options.drop_every > 0 && served % options.drop_every == 0 {
            continue; // the reply is lost on the way
        }
        let reply = Reply { seq: req.seq, t, outputs: values };
        socket.send_to(&reply.encode(), from).map_err(|e| format!("bench reply: {e}"))?;
    }
}
