//! The parameter fuzzer: random values and combinations of the parameters
//! (mostly inside their ranges, so the combinations are what is tried),
//! initialization, then up to `steps` steps with inputs inside their
//! ranges. Every refusal must come with a log message; every accepted
//! value must lie in its range; no call may hang, panic or report fmi2OK
//! with a non-finite value.

use crate::states::check_reals;
use crate::subject::Subject;
use crate::values;
use crate::watch::Watch;
use fastrand::Rng;
use fmi2_host::ffi::raw::{Array, RawInstance, SimpleCall, Target};
use fmi2_schema::model_description::Type;

/// A refusal without an explanation in the log is a finding.
fn explained(w: &mut Watch, inst: &RawInstance<'_>, name: &str, st: u32) {
    let log = inst.take_log();
    if st > 1 && !log.iter().any(|m| m.status == st) {
        w.find("silent refusal", format!("{name} returned {st} without logging a message of that status"));
    }
}

/// Stops stepping at `deadline` (the run's time budget).
pub fn run(s: &Subject, w: &mut Watch, rng: &mut Rng, steps: usize, deadline: Option<std::time::Instant>) {
    let Ok(mut inst) = s.instance() else {
        w.find("instantiate", format!("{}: fmi2Instantiate failed", s.name));
        return;
    };
    let live = Target::Live;
    // A few parameters, about a third of them, or all.
    let share = [0.0, 0.0, 0.34, 0.34, 1.0][rng.usize(..5)];
    let few: Vec<u32> = (0..rng.usize(1..=3)).filter_map(|_| s.vars.get(rng.usize(..s.vars.len())).map(|v| v.vr)).collect();
    // Most cases keep every value inside its range, so that combinations,
    // not single values, are what initialization and stepping meet.
    let clean = rng.u8(..4) != 0;
    let params: Vec<_> = s
        .vars
        .iter()
        .filter(|v| v.causality == "parameter" && !s.is_pinned(v.vr) && if share == 0.0 { few.contains(&v.vr) } else { rng.f64() < share })
        .cloned()
        .collect();
    for v in &params {
        let (st, accepted_wrong) = match v.kind {
            Type::Real => {
                let x = if clean || rng.u8(..10) < 8 { values::inside(rng, v) } else { values::any(rng, v) };
                let st = w.call("fmi2SetReal", || format!("{} = {x}", v.name), || inst.set_real(live, Array::Of(&[v.vr]), Array::Of(&[x])));
                (st, (!values::in_range(v, x)).then(|| format!("`{}` = {x}", v.name)))
            }
            Type::Integer | Type::Enumeration => {
                let x = if clean { values::integer_inside(rng, v) } else { values::integer(rng, v) };
                let st = w.call(
                    "fmi2SetInteger",
                    || format!("{} = {x}", v.name),
                    || inst.set_integer(live, Array::Of(&[v.vr]), Array::Of(&[x])),
                );
                (st, (!values::in_range(v, f64::from(x))).then(|| format!("`{}` = {x}", v.name)))
            }
            Type::Boolean => {
                let x = i32::from(rng.bool());
                (
                    w.call(
                        "fmi2SetBoolean",
                        || format!("{} = {x}", v.name),
                        || inst.set_boolean(live, Array::Of(&[v.vr]), Array::Of(&[x])),
                    ),
                    None,
                )
            }
            Type::String => {
                let x = values::string(rng);
                (
                    w.call(
                        "fmi2SetString",
                        || format!("{} = {x:?}", v.name),
                        || inst.set_string(live, Array::Of(&[v.vr]), Some(&[Some(x.as_str())])),
                    ),
                    None,
                )
            }
        };
        explained(w, &inst, "fmi2SetXXX", st);
        if st > 1 {
            // The instance is in the error state now; start over.
            w.count("parameters: a value refused by fmi2SetXXX");
            return;
        }
        if let Some(what) = accepted_wrong {
            w.find("argument", format!("accepted the parameter {what} outside its range"));
        }
    }
    let st = w.call("fmi2SetupExperiment", String::new, || inst.setup_experiment(live, None, 0.0, None));
    explained(w, &inst, "fmi2SetupExperiment", st);
    let st = w.call("fmi2EnterInitializationMode", String::new, || inst.simple(live, SimpleCall::EnterInitializationMode));
    explained(w, &inst, "fmi2EnterInitializationMode", st);
    let reals: Vec<u32> = s.of_kind(Type::Real).map(|v| v.vr).collect();
    let mut out = vec![0.0; reals.len()];
    check_reals(s, w, &mut inst, &reals, &mut out, "in initialization mode");
    let st = w.call("fmi2ExitInitializationMode", String::new, || inst.simple(live, SimpleCall::ExitInitializationMode));
    explained(w, &inst, "fmi2ExitInitializationMode", st);
    if st > 1 {
        w.count("parameters: a combination refused at initialization");
        return;
    }
    check_reals(s, w, &mut inst, &reals, &mut out, "after initialization");
    let inputs: Vec<_> = s.of_kind(Type::Real).filter(|v| v.causality == "input").cloned().collect();
    let input_vrs: Vec<u32> = inputs.iter().map(|v| v.vr).collect();
    let h = s.step * 10f64.powf(rng.f64() * 2.0 - 1.0);
    let mut t = 0.0;
    for k in 0..steps {
        if deadline.is_some_and(|d| std::time::Instant::now() > d) {
            w.count("parameters: stopped by the time budget");
            return;
        }
        if k % 50 == 0 && !inputs.is_empty() {
            let vals: Vec<f64> = inputs.iter().map(|v| values::inside(rng, v)).collect();
            let st = w.call("fmi2SetReal", || format!("inputs {vals:?}"), || inst.set_real(live, Array::Of(&input_vrs), Array::Of(&vals)));
            explained(w, &inst, "fmi2SetReal", st);
            if st > 1 {
                w.find("argument", format!("fmi2SetReal refused inputs inside their ranges: {vals:?}"));
                return;
            }
        }
        let st = w.call("fmi2DoStep", || format!("t {t}, h {h}"), || inst.do_step(live, t, h));
        explained(w, &inst, "fmi2DoStep", st);
        if st > 1 {
            w.count(if st == 2 { "parameters: a step discarded" } else { "parameters: a step refused with fmi2Error" });
            return;
        }
        t += h;
        check_reals(s, w, &mut inst, &reals, &mut out, "after a step");
    }
    w.count("parameters: all steps done");
}
