//! The identifications of [M18 §4] on the packaged plant FMU (dist/):
//! noise-free virtual data give the FMU's own α0 and c_v to 0.1 %, data
//! with seeded noise give them within the stated 95 % intervals; a
//! general fit of the closed loop recovers a known β_e; bad tables are
//! refused with what is wrong.
#![forbid(unsafe_code)]

use cosim::fit::{FitParameter, FitProblem, Options, fit_system};
use cosim::recorded::Recorded;
use meller2018::identify as id;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};
use std::path::{Path, PathBuf};

fn setup() -> cosim::Setup {
    let dist = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../dist");
    assert!(dist.join("HydraulicMuscleArm.fmu").exists(), "run build-scripts/build-fmus.sh first");
    meller2018::setup(&dist, "M-CAL").unwrap()
}

fn noise(seed: u64, sd: f64, n: usize) -> Vec<f64> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let d = Normal::new(0.0, sd).unwrap();
    (0..n).map(|_| d.sample(&mut rng)).collect()
}

#[test]
fn alpha0_from_the_virtual_experiment_is_the_fmu_s_own() {
    let s = setup();
    let plant = id::plant_parameters(&s).unwrap();
    let data = id::alpha0_virtual(&s).unwrap();
    // The sweep covers Fig. 6's range: from the lower stop to +20°.
    assert!(data.theta[0].to_degrees() < -39.0 && data.theta.last().unwrap().to_degrees() > 19.5);
    let fit = id::fit_alpha0(&plant.geometry, &data).unwrap();
    assert!((fit.alpha0 / plant.geometry.alpha0 - 1.0).abs() < 1e-3, "{} vs {}", fit.alpha0, plant.geometry.alpha0);
    // A flowmeter's 0.5 ml of noise: the interval covers the truth and is
    // as wide as that noise makes it.
    let e = noise(11, 0.5e-6, data.volume.len());
    let noisy = id::VolumeData { volume: data.volume.iter().zip(&e).map(|(v, n)| v + n).collect(), ..data.clone() };
    let f = id::fit_alpha0(&plant.geometry, &noisy).unwrap();
    assert!((f.alpha0 - plant.geometry.alpha0).abs() < f.ci95, "{} +- {} vs {}", f.alpha0, f.ci95, plant.geometry.alpha0);
    assert!(f.ci95 > 0.0 && f.ci95 < 0.2f64.to_radians(), "{}", f.ci95.to_degrees());
    assert!((f.rms / 0.5e-6 - 1.0).abs() < 0.15, "the residual RMS is the noise: {}", f.rms);
}

#[test]
fn c_v_from_the_no_load_test_is_the_fmu_s_own() {
    let s = setup();
    let plant = id::plant_parameters(&s).unwrap();
    let tests = id::no_load_virtual(&s, &id::no_load_pressures()).unwrap();
    let points: Vec<_> = tests.iter().map(|t| id::flow_gain(t, id::NO_LOAD_FROM).unwrap()).collect();
    // The flow saturates at the plant's q_sat at every pressure.
    for g in &points {
        assert!((g.q_sat / plant.valve.q_sat - 1.0).abs() < 1e-9);
    }
    let fit = id::fit_cv(points).unwrap();
    assert!((fit.c_v / plant.valve.c_v - 1.0).abs() < 1e-3, "{} vs {}", fit.c_v, plant.valve.c_v);
    // A flowmeter's noise of 0.02 L/min on every sample.
    let noisy: Vec<id::NoLoadTest> = tests
        .iter()
        .enumerate()
        .map(|(k, t)| {
            let e = noise(100 + k as u64, 0.02 / 6e4, t.flow.len());
            id::NoLoadTest { flow: t.flow.iter().zip(&e).map(|(q, n)| q + n).collect(), ..t.clone() }
        })
        .collect();
    let points: Vec<_> = noisy.iter().map(|t| id::flow_gain(t, id::NO_LOAD_FROM).unwrap()).collect();
    let f = id::fit_cv(points).unwrap();
    assert!((f.c_v - plant.valve.c_v).abs() < f.ci95, "{} +- {} vs {}", f.c_v, f.ci95, plant.valve.c_v);
    assert!(f.ci95 > 0.0 && f.ci95 / plant.valve.c_v < 0.05, "{}", f.ci95 / plant.valve.c_v);
}

fn temp(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("meller-id-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn bad_tables_are_refused_with_what_is_wrong() {
    let e = |name: &str, text: &str| id::alpha0_from_csv(&temp(name, text)).unwrap_err().to_string();
    assert!(e("a.csv", "theta [deg],vol [ml]\n-40,0\n-30,10\n").ends_with("a.csv: no column `volume` (it has `theta`: vol)"));
    assert!(
        e("b.csv", "theta [deg],volume [ml]\n-40,0\n-45,10\n")
            .ends_with("b.csv: line 3: `theta` must increase from row to row (-45 after -40)")
    );
    assert!(
        e("c.csv", "theta [deg],volume [ml]\n-40,0\n-30,nan\n").ends_with("c.csv: line 3, column `volume`: nan is not a finite number")
    );
    assert!(
        e("d.csv", "theta [deg],volume [gal]\n-40,0\n-30,1\n")
            .ends_with("d.csv: column `volume` must be in one of ml, mL, cm3, L, m3 (it is `[gal]`)")
    );
    let c = |name: &str, text: &str| id::no_load_from_csv(&temp(name, text)).unwrap_err().to_string();
    assert!(c("e.csv", "time [s],u_v [V],q_v [L/min]\n0,0,0\n1,1,1\n").ends_with("e.csv: no column `p_s` (it has `time`: u_v, q_v)"));
    assert!(
        c("f.csv", "time [s],u_v [V],q_v [L/min],p_s [bar]\n0,0,0,3\n1,1,1,3\n")
            .ends_with("tests at 1 supply pressure(s); c_v needs at least 2")
    );
}

/// A recorded step of the closed loop with β_e = 4 MPa: the fit starts
/// from 12 MPa and finds it again, within its interval, which is narrow.
#[test]
fn the_general_fit_recovers_a_known_parameter_of_the_closed_loop() {
    let s = setup();
    let truth = 4e6;
    let trace = s
        .run("step")
        .unwrap()
        .variant("pi")
        .unwrap()
        .stop_time(7.0)
        .set("plant.beta_e", truth)
        .log("plant.theta", "plant.theta")
        .execute()
        .unwrap();
    let every = trace.every(10);
    let recorded = Recorded::parse(&every.to_csv(), "step.csv", Some(("time", "s"))).unwrap();
    let problem = FitProblem {
        parameters: vec![FitParameter { path: "plant.beta_e".into(), lower: 1e6, upper: 1e8, start: 12e6 }],
        drive: vec![],
        outputs: vec!["plant.theta".into()],
        step: 1e-3,
    };
    let build = || Ok(s.run("step")?.variant("pi")?.build()?.0);
    let fit = fit_system(&build, &recorded, &problem, &Options { relative_step: 1e-3, ..Options::default() }).unwrap();
    let x = fit.solution.x[0];
    assert!((x / truth - 1.0).abs() < 1e-3, "{x} {:?} {} {}", fit.solution.stop, fit.solution.iterations, fit.solution.evaluations);
    assert!(fit.rms[0] < 1e-6, "{}", fit.rms[0]);
    // A parameter that does not exist is named before any fit.
    let bad = FitProblem { parameters: vec![FitParameter { path: "plant.nope".into(), lower: 0.0, upper: 1.0, start: 0.5 }], ..problem };
    let e = fit_system(&build, &recorded, &bad, &Options::default()).unwrap_err();
    assert!(e.to_string().contains("plant.nope"), "{e}");
}
