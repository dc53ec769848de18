//! The master's step path allocates nothing: a run of three times the
//! steps makes exactly as many allocations, for each system's default .ssp
//! (connections, one logged output) and for inputs driven by signals.
//! Counted on this thread with the FMU layer's counting allocator; the
//! FMUs' own allocations (their libraries use the system allocator) are
//! not counted here but by their own tests. Needs dist/
//! (build-scripts/build-fmus.sh).
#![forbid(unsafe_code)]

use cosim::ssp::Ssp;
use cosim::{Fmu, Order, System};
use fmi2_slave::boundary::testing::{CountingAllocator, allocations};
use signals::Sine;
use std::path::{Path, PathBuf};
use std::sync::Arc;

#[global_allocator]
static A: CountingAllocator = CountingAllocator;

fn dist(file: &str) -> PathBuf {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../dist").join(file);
    assert!(path.exists(), "{} is missing: run build-scripts/build-fmus.sh first", path.display());
    path
}

/// Allocations of one run of `sys` over `stop` seconds (wiring excluded).
fn allocations_of_run(sys: System, stop: f64) -> usize {
    let before = allocations();
    let trace = sys.run(0.0, stop, 1e-3).expect("the run");
    let made = allocations() - before;
    assert_eq!(trace.time.len(), (stop / 1e-3).round() as usize + 1);
    made
}

/// Runs of 500 and 1500 steps of a freshly wired system allocate the same.
fn assert_no_allocation_per_step(what: &str, wired: &dyn Fn() -> System) {
    let (short, long) = (allocations_of_run(wired(), 0.5), allocations_of_run(wired(), 1.5));
    assert_eq!(short, long, "{what}: {short} allocations in 500 steps, {long} in 1500");
}

#[test]
fn a_longer_closed_loop_run_allocates_no_more() {
    for (file, log) in
        [("MuscleArmClosedLoop.ssp", "plant.theta"), ("PneumaticMusclePair.ssp", "plant.phi"), ("PneumaticRobotArm.ssp", "plant.q1")]
    {
        let ssp = Ssp::load(&dist(file)).unwrap();
        assert_no_allocation_per_step(file, &|| {
            let mut sys = ssp.system().unwrap();
            sys.log(log, log).unwrap();
            sys
        });
    }
}

#[test]
fn signals_driving_inputs_allocate_nothing_per_step() {
    let fmu = Fmu::load(&dist("FirstOrderDeadTime.fmu")).unwrap();
    assert_no_allocation_per_step("a sine driving FirstOrderDeadTime", &|| {
        let mut sys = System::new();
        sys.add("fopdt", &fmu).unwrap();
        let sine = Arc::new(Sine { offset: 1.0, amplitude: 0.5, frequency: 2.0, phase: 0.0 });
        sys.drive("fopdt.u", sine.clone(), Order::Value).unwrap();
        sys.log("fopdt.y", "y").unwrap();
        sys.log_signal(sine, "u", "");
        sys
    });
}

#[test]
fn a_real_time_run_allocates_nothing_per_step() {
    // An allocation in the paced loop would also be jitter.
    let ssp = Ssp::load(&dist("MuscleArmClosedLoop.ssp")).unwrap();
    let count = |stop: f64| {
        let mut sys = ssp.system().unwrap();
        sys.log("plant.theta", "theta").unwrap();
        let before = allocations();
        let (trace, stats) = sys.run_realtime(0.0, stop, 1e-3).expect("the run");
        let made = allocations() - before;
        assert_eq!(stats.lateness.len() + 1, trace.time.len());
        made
    };
    let (short, long) = (count(0.2), count(0.6));
    assert_eq!(short, long, "{short} allocations in 200 paced steps, {long} in 600");
}
