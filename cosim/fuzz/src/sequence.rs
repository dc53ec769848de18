//! The sequence fuzzer: random FMI 2.0 call sequences on one instance,
//! each call's status checked against the standard's state table (through
//! the state the sequence has put the instance in), every argument the
//! standard calls wrong refused, every Real read with fmi2OK finite, and
//! FMU states that round-trip (get, serialize, deserialize, set) to the
//! same values and the same next step.

use crate::subject::{Subject, accessor};
use crate::table::{Machine, Table, after};
use crate::values;
use crate::watch::Watch;
use fastrand::Rng;
use fmi2_host::ffi::raw::{Array, Callbacks, RawInstance, SimpleCall, StateHandle, StatusCall, Target};
use fmi2_schema::model_description::Type;

/// A state the instance handed out; `live` until freed.
struct Saved {
    handle: StateHandle,
    live: bool,
    machine: Machine,
    time: f64,
}

/// Serialized bytes and what restoring them leads to.
struct Bytes {
    data: Vec<u8>,
    machine: Machine,
    time: f64,
}

/// Variables picked for a Get or Set: value references, the index of each
/// in the subject's variables (None: no such variable), and whether the
/// array is passed as NULL.
struct Picked {
    vrs: Vec<u32>,
    vars: Vec<Option<usize>>,
    null: bool,
}

/// Every Real, Integer, Boolean and String of an instance, in that order.
type AllValues = (Vec<f64>, Vec<i32>, Vec<i32>, Vec<Option<String>>);

struct Case<'a> {
    s: &'a Subject,
    table: &'a Table,
    w: &'a mut Watch,
    rng: &'a mut Rng,
    inst: RawInstance<'a>,
    machine: Machine,
    /// The instance's time as the sequence knows it (NaN: unknown, after
    /// a reset without a new setup).
    time: f64,
    saved: Vec<Saved>,
    bytes: Vec<Bytes>,
}

const STATUS: [&str; 5] = ["fmi2OK", "fmi2Warning", "fmi2Discard", "fmi2Error", "fmi2Fatal"];

fn status_name(s: u32) -> &'static str {
    usize::try_from(s).ok().and_then(|s| STATUS.get(s)).copied().unwrap_or("?")
}

/// What the FMU logged with a status other than OK, for a finding.
fn complaints(log: &[fmi2_host::LogMessage]) -> String {
    log.iter().filter(|m| m.status != 0).map(|m| m.message.as_str()).collect::<Vec<_>>().join(" | ")
}

fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

/// One case: instantiate (sometimes with a wrong argument), up to
/// `max_calls` random actions, free.
pub fn run(s: &Subject, table: &Table, w: &mut Watch, rng: &mut Rng, max_calls: usize) {
    let mut args = s.valid_args();
    let wrong_guid =
        std::ffi::CString::new(s.guid.to_str().unwrap_or("").replace(|c: char| c.is_ascii_hexdigit(), "0")).unwrap_or_default();
    // Some(what): the arguments are wrong and the FMU must refuse them.
    let mut either = false;
    let expect_refusal = match rng.u8(..40) {
        0 => {
            args.guid = Some(&wrong_guid);
            Some("a wrong GUID")
        }
        1 => {
            args.guid = None;
            Some("a NULL GUID")
        }
        2 => {
            args.name = None;
            Some("a NULL instance name")
        }
        3 => {
            args.name = Some(c"   ");
            Some("a blank instance name")
        }
        4 => {
            args.fmu_type = 0;
            Some("fmi2ModelExchange")
        }
        5 => {
            args.callbacks = Callbacks::Null;
            Some("NULL callbacks")
        }
        6 => {
            // The standard asks for a logger; an FMU may refuse or go on silently.
            args.callbacks = Callbacks::NoLogger;
            either = true;
            None
        }
        7 => {
            args.logging = true;
            None
        }
        _ => None,
    };
    let (inst, log) = w.timed(
        "fmi2Instantiate",
        || format!("{args:?}"),
        || RawInstance::instantiate(&s.api, &args),
        |(i, _)| if i.is_some() { 0 } else { 3 },
    );
    let mut inst = match (inst, expect_refusal) {
        (Some(i), Some(what)) => {
            w.find("instantiate", format!("fmi2Instantiate accepted {what}"));
            i.free();
            return;
        }
        (None, Some(_)) => return,
        (None, None) if either => return,
        (None, None) => {
            w.find("instantiate", format!("fmi2Instantiate refused valid arguments: {}", complaints(&log)));
            return;
        }
        (Some(i), None) => i,
    };
    if let Err(e) = s.pin(&mut inst) {
        w.find("pin", e.to_string());
        return;
    }
    let mut case = Case { s, table, w, rng, inst, machine: Machine::Instantiated, time: 0.0, saved: Vec::new(), bytes: Vec::new() };
    let n = case.rng.usize(1..=max_calls);
    for _ in 0..n {
        if !case.act() {
            return;
        }
        let _ = case.inst.take_log();
    }
    let Case { inst, w, .. } = case;
    w.timed("fmi2FreeInstance", String::new, || inst.free(), |_| 0);
}

impl Case<'_> {
    /// The status check shared by every call on the instance.
    fn checked(&mut self, name: &'static str, target: Target, status: u32) {
        if target != Target::Live {
            if status <= 1 {
                self.w.find("foreign instance", format!("{name} returned {} for a {target:?} instance", status_name(status)));
            }
            return;
        }
        let allowed = self.machine != Machine::Fatal && self.table.allows(name, self.machine);
        if !allowed && status <= 2 {
            self.w.find(
                "state table",
                format!("{name} returned {} in state {}, where the standard does not allow it", status_name(status), self.machine.name()),
            );
        }
        self.machine = after(name, self.machine, status);
    }

    /// Mostly the instance; sometimes NULL or a pointer that is none.
    fn target(&mut self) -> Target {
        match self.rng.u8(..60) {
            0 => Target::Null,
            1 => Target::Foreign,
            _ => Target::Live,
        }
    }

    fn call(&mut self, name: &'static str, args: impl FnOnce() -> String, t: Target, f: impl FnOnce(&mut RawInstance<'_>) -> u32) -> u32 {
        let inst = &mut self.inst;
        let st = self.w.call(name, args, || f(inst));
        self.checked(name, t, st);
        st
    }

    /// One random action; false ends the case.
    fn act(&mut self) -> bool {
        if self.rng.u8(..100) < 40 {
            self.drive();
            return true;
        }
        match self.rng.u8(..27) {
            0 => self.setup(),
            1 => self.simple(SimpleCall::EnterInitializationMode),
            2 => self.simple(SimpleCall::ExitInitializationMode),
            3 => self.simple(SimpleCall::Terminate),
            4 => self.simple(SimpleCall::Reset),
            5 => self.simple(SimpleCall::CancelStep),
            6 => self.do_step(false),
            7 => self.do_step(true),
            8 => self.get(Type::Real),
            9 => self.get(Type::Integer),
            10 => self.get(Type::Boolean),
            11 => self.get(Type::String),
            12 => self.set_real(),
            13 => self.set_integer(Type::Integer),
            14 => self.set_integer(Type::Boolean),
            15 => self.set_string(),
            16 => self.get_state(),
            17 => self.set_state(),
            18 => self.free_state(),
            19 => self.serialize(),
            20 => self.deserialize(),
            21 => self.derivatives(),
            22 => self.status(),
            23 => self.debug_logging(),
            24 | 25 => self.round_trip(),
            _ => {
                // Now and then the instance is freed in whatever state it is.
                if self.rng.u8(..10) == 0 {
                    return false;
                }
                self.get(Type::Real);
            }
        }
        true
    }

    /// Moves the instance on the way a master would.
    fn drive(&mut self) {
        match self.machine {
            Machine::Instantiated if self.rng.bool() => self.setup(),
            Machine::Instantiated => self.simple(SimpleCall::EnterInitializationMode),
            Machine::InitializationMode if self.rng.u8(..4) == 0 => self.set_real(),
            Machine::InitializationMode => self.simple(SimpleCall::ExitInitializationMode),
            Machine::StepComplete if self.rng.u8(..5) == 0 => self.set_real(),
            Machine::StepComplete => self.do_step(false),
            Machine::StepFailed | Machine::Terminated | Machine::Error if self.rng.u8(..3) == 0 => self.simple(SimpleCall::Reset),
            _ => self.get(Type::Real),
        }
    }

    fn setup(&mut self) {
        let t = self.target();
        let tolerance = match self.rng.u8(..4) {
            0 => Some(values::special(self.rng)),
            1 => Some(1e-6),
            _ => None,
        };
        let start = match self.rng.u8(..10) {
            0 => values::special(self.rng),
            1 => values::wild(self.rng),
            _ => 0.0,
        };
        let stop = match self.rng.u8(..6) {
            0 => Some(start + self.rng.f64() * 100.0),
            1 => Some(values::special(self.rng)),
            _ => None,
        };
        let st = self.call(
            "fmi2SetupExperiment",
            || format!("tol {tolerance:?}, start {start}, stop {stop:?}"),
            t,
            |i| i.setup_experiment(t, tolerance, start, stop),
        );
        if t == Target::Live && st <= 1 {
            if !start.is_finite() || stop.is_some_and(|s| !s.is_finite() || s < start) {
                self.w.find("argument", format!("fmi2SetupExperiment accepted start {start}, stop {stop:?}"));
            }
            self.time = start;
        }
    }

    fn simple(&mut self, call: SimpleCall) {
        let name = match call {
            SimpleCall::EnterInitializationMode => "fmi2EnterInitializationMode",
            SimpleCall::ExitInitializationMode => "fmi2ExitInitializationMode",
            SimpleCall::Terminate => "fmi2Terminate",
            SimpleCall::Reset => "fmi2Reset",
            SimpleCall::CancelStep => "fmi2CancelStep",
        };
        let t = self.target();
        let st = self.call(name, String::new, t, |i| i.simple(t, call));
        if call == SimpleCall::Reset && t == Target::Live && st <= 1 {
            // Reset returns the parameters to their start values, the
            // pinned ones too, and leaves the start time to a new setup.
            self.time = f64::NAN;
            if let Err(e) = self.s.pin(&mut self.inst) {
                self.w.find("pin", e.to_string());
            }
        }
    }

    /// The instance's time from fmi2GetRealStatus(fmi2LastSuccessfulTime)
    /// when the sequence does not know it.
    fn learn_time(&mut self) {
        if self.time.is_nan() && self.machine == Machine::StepComplete {
            let inst = &mut self.inst;
            let (st, t) = self.w.timed("fmi2GetRealStatus", String::new, || inst.last_successful_time(Target::Live), |(s, _)| *s);
            self.checked("fmi2GetRealStatus", Target::Live, st);
            if st == 0 {
                self.time = t;
            }
        }
    }

    fn do_step(&mut self, wrong_time: bool) {
        self.learn_time();
        let t = self.target();
        let h = values::step(self.rng, self.s.step);
        let known = self.time;
        let at = if wrong_time {
            let off = known.abs().max(1.0) * 10f64.powf(self.rng.f64() * 6.0 - 3.0);
            if self.rng.u8(..5) == 0 {
                f64::NAN
            } else if self.rng.bool() {
                known + off
            } else {
                known - off
            }
        } else {
            known
        };
        let st = self.call("fmi2DoStep", || format!("t {at}, h {h}"), t, |i| i.do_step(t, at, h));
        if t != Target::Live || st > 1 {
            return;
        }
        if !(h > 0.0 && h.is_finite()) {
            self.w.find("argument", format!("fmi2DoStep accepted h = {h}"));
        }
        if wrong_time && !known.is_nan() {
            self.w.find("argument", format!("fmi2DoStep accepted t = {at} at time {known}"));
        }
        self.time = at + h;
        self.after_step();
    }

    /// The oracle after every step that succeeded: whatever the instance
    /// keeps must be a state it would accept back (the finding of a
    /// controller that took an input of -1.8e308, stepped with fmi2OK and
    /// then refused its own serialized state), and every Real it reports
    /// with fmi2OK must be finite. Uses no random numbers, so a case's
    /// sequence stays what its seed makes it.
    fn after_step(&mut self) {
        let reals: Vec<u32> = self.s.of_kind(Type::Real).map(|v| v.vr).collect();
        let mut out = vec![0.0; reals.len()];
        crate::states::check_reals(self.s, self.w, &mut self.inst, &reals, &mut out, "after a step that succeeded");
        let mut h = StateHandle(0);
        if self.call("fmi2GetFMUstate", String::new, Target::Live, |i| i.get_state(Target::Live, Some(&mut h))) != 0 {
            let log = complaints(&self.inst.take_log());
            self.w.find("state after a step", format!("fmi2GetFMUstate failed after a step that succeeded: {log}"));
            return;
        }
        let inst = &mut self.inst;
        let (st, size) = self.w.timed("fmi2SerializedFMUstateSize", String::new, || inst.state_size(Target::Live, h, true), |(s, _)| *s);
        self.checked("fmi2SerializedFMUstateSize", Target::Live, st);
        let mut buf = vec![0u8; size];
        let mut h2 = StateHandle(0);
        let ok = st == 0
            && self.call("fmi2SerializeFMUstate", String::new, Target::Live, |i| i.serialize(Target::Live, h, Some(&mut buf))) == 0
            && self.call("fmi2DeSerializeFMUstate", String::new, Target::Live, |i| {
                i.deserialize(Target::Live, Array::Of(&buf), Some(&mut h2))
            }) == 0;
        if !ok {
            let log = complaints(&self.inst.take_log());
            self.w.find("state after a step", format!("the state after a step that succeeded does not serialize and deserialize: {log}"));
        }
        for mut handle in [h, h2] {
            if handle.0 != 0 {
                self.call("fmi2FreeFMUstate", String::new, Target::Live, |i| i.free_state(Target::Live, Some(&mut handle)));
            }
        }
    }

    /// Value references of `kind` (sometimes of another type, unknown, or
    /// a NULL array); for a Set the settable ones mostly, never the pinned.
    fn pick(&mut self, kind: Type, for_set: bool) -> Picked {
        let s = self.s;
        let of_kind: Vec<usize> =
            (0..s.vars.len()).filter(|&k| accessor(s.vars[k].kind) == kind && !(for_set && s.is_pinned(s.vars[k].vr))).collect();
        let settable: Vec<usize> =
            of_kind.iter().copied().filter(|&k| matches!(s.vars[k].causality.as_str(), "parameter" | "input")).collect();
        let unknown = s.vars.iter().map(|v| v.vr).max().map_or(0, |m| m + 1);
        let mut p = Picked { vrs: Vec::new(), vars: Vec::new(), null: self.rng.u8(..30) == 0 };
        for _ in 0..self.rng.usize(1..=4) {
            let k = match self.rng.u8(..40) {
                0 => None,
                1 => Some(self.rng.usize(..s.vars.len())),
                _ if for_set && !settable.is_empty() && self.rng.u8(..5) != 0 => Some(settable[self.rng.usize(..settable.len())]),
                _ if !of_kind.is_empty() => Some(of_kind[self.rng.usize(..of_kind.len())]),
                _ => continue,
            };
            if k.is_some_and(|k| for_set && s.is_pinned(s.vars[k].vr)) {
                continue;
            }
            p.vrs.push(k.map_or(unknown + self.rng.u32(..3), |k| s.vars[k].vr));
            p.vars.push(k);
        }
        p
    }

    /// What an accepted Get or Set must have had: known variables of the
    /// right type and arrays where the count asks for them.
    fn check_picked(&mut self, name: &'static str, p: &Picked, kind: Type) {
        if p.null && !p.vrs.is_empty() {
            self.w.find("argument", format!("{name} accepted a NULL array of {} value references", p.vrs.len()));
        }
        for (vr, k) in p.vrs.iter().zip(&p.vars) {
            match k {
                None => self.w.find("argument", format!("{name} accepted the unknown value reference {vr}")),
                Some(k) if accessor(self.s.vars[*k].kind) != kind => {
                    let v = &self.s.vars[*k];
                    self.w.find("argument", format!("{name} accepted `{}` of type {:?}", v.name, v.kind));
                }
                _ => {}
            }
        }
    }

    fn vr_array<'p>(p: &'p Picked) -> Array<'p, u32> {
        if p.null { Array::Null(p.vrs.len()) } else { Array::Of(&p.vrs) }
    }

    fn get(&mut self, kind: Type) {
        let p = self.pick(kind, false);
        let t = self.target();
        let n = p.vrs.len();
        let to_null = self.rng.u8(..30) == 0;
        let vr = Self::vr_array(&p);
        let shown = || format!("{:?}", p.vrs);
        let (st, reals, strings) = match kind {
            Type::Real => {
                let mut out = vec![0.0; n];
                let st = self.call("fmi2GetReal", shown, t, |i| i.get_real(t, vr, (!to_null).then_some(&mut out[..])));
                (st, out, Vec::new())
            }
            Type::Integer | Type::Enumeration => {
                let mut out = vec![0; n];
                (
                    self.call("fmi2GetInteger", shown, t, |i| i.get_integer(t, vr, (!to_null).then_some(&mut out[..]))),
                    Vec::new(),
                    Vec::new(),
                )
            }
            Type::Boolean => {
                let mut out = vec![0; n];
                (
                    self.call("fmi2GetBoolean", shown, t, |i| i.get_boolean(t, vr, (!to_null).then_some(&mut out[..]))),
                    Vec::new(),
                    Vec::new(),
                )
            }
            Type::String => {
                let inst = &mut self.inst;
                let (st, texts) = self.w.timed("fmi2GetString", shown, || inst.get_string(t, vr, !to_null), |(s, _)| *s);
                self.checked("fmi2GetString", t, st);
                (st, Vec::new(), texts)
            }
        };
        let name = match kind {
            Type::Real => "fmi2GetReal",
            Type::Integer | Type::Enumeration => "fmi2GetInteger",
            Type::Boolean => "fmi2GetBoolean",
            Type::String => "fmi2GetString",
        };
        if t != Target::Live || st > 1 {
            return;
        }
        self.check_picked(name, &p, kind);
        if to_null && n > 0 {
            self.w.find("argument", format!("{name} accepted a NULL value array for {n} values"));
            return;
        }
        if st == 0 {
            for (x, k) in reals.iter().zip(&p.vars) {
                if !x.is_finite() {
                    let which = k.map_or("?".to_string(), |k| self.s.vars[k].name.clone());
                    self.w
                        .find("NaN with OK", format!("fmi2GetReal returned `{which}` = {x} with fmi2OK in state {}", self.machine.name()));
                }
            }
        }
        if strings.iter().any(Option::is_none) {
            self.w.find("argument", "fmi2GetString returned a NULL string".into());
        }
    }

    /// What an accepted Set of `vars` must satisfy in the state it was made in.
    fn check_settable(&mut self, name: &'static str, p: &Picked, before: Machine) {
        let initialized = !matches!(before, Machine::Instantiated | Machine::InitializationMode);
        for k in p.vars.iter().flatten() {
            let v = &self.s.vars[*k];
            if !v.settable(initialized) {
                self.w.find(
                    "state table",
                    format!("{name} set the {} {} `{}` in state {}", v.variability, v.causality, v.name, before.name()),
                );
            }
        }
    }

    fn set_real(&mut self) {
        let p = self.pick(Type::Real, true);
        let vals: Vec<f64> = p.vars.iter().map(|k| k.map_or(1.0, |k| values::any(self.rng, &self.s.vars[k]))).collect();
        let t = self.target();
        let null_values = self.rng.u8(..30) == 0;
        let before = self.machine;
        let vr = Self::vr_array(&p);
        let values = if null_values { Array::Null(vals.len()) } else { Array::Of(&vals) };
        let st = self.call("fmi2SetReal", || format!("{:?} = {vals:?}", p.vrs), t, |i| i.set_real(t, vr, values));
        if t != Target::Live || st > 1 {
            return;
        }
        self.check_picked("fmi2SetReal", &p, Type::Real);
        self.check_settable("fmi2SetReal", &p, before);
        if null_values && !vals.is_empty() {
            self.w.find("argument", "fmi2SetReal accepted a NULL value array".into());
        }
        for (x, k) in vals.iter().zip(&p.vars) {
            if let Some(v) = k.map(|k| &self.s.vars[k]) {
                if !values::in_range(v, *x) {
                    self.w.find("argument", format!("fmi2SetReal accepted `{}` = {x} (range {:?}..{:?})", v.name, v.min, v.max));
                }
            }
        }
    }

    /// fmi2SetInteger, or fmi2SetBoolean for `Type::Boolean`.
    fn set_integer(&mut self, kind: Type) {
        let p = self.pick(kind, true);
        let vals: Vec<i32> = p
            .vars
            .iter()
            .map(|k| match (kind, k) {
                (Type::Boolean, _) => [0, 1, 1, 0, 2, -1][self.rng.usize(..6)],
                (_, Some(k)) => values::integer(self.rng, &self.s.vars[*k]),
                (_, None) => 0,
            })
            .collect();
        let t = self.target();
        let before = self.machine;
        let vr = Self::vr_array(&p);
        let shown = || format!("{:?} = {vals:?}", p.vrs);
        let (name, st) = if kind == Type::Boolean {
            ("fmi2SetBoolean", self.call("fmi2SetBoolean", shown, t, |i| i.set_boolean(t, vr, Array::Of(&vals))))
        } else {
            ("fmi2SetInteger", self.call("fmi2SetInteger", shown, t, |i| i.set_integer(t, vr, Array::Of(&vals))))
        };
        if t != Target::Live || st > 1 {
            return;
        }
        self.check_picked(name, &p, kind);
        self.check_settable(name, &p, before);
        if kind == Type::Integer {
            for (x, k) in vals.iter().zip(&p.vars) {
                if let Some(v) = k.map(|k| &self.s.vars[k]) {
                    if !values::in_range(v, f64::from(*x)) {
                        self.w.find("argument", format!("fmi2SetInteger accepted `{}` = {x} (range {:?}..{:?})", v.name, v.min, v.max));
                    }
                }
            }
        }
    }

    fn set_string(&mut self) {
        let p = self.pick(Type::String, true);
        let texts: Vec<Option<String>> = p.vars.iter().map(|_| (self.rng.u8(..10) != 0).then(|| values::string(self.rng))).collect();
        let refs: Vec<Option<&str>> = texts.iter().map(|s| s.as_deref()).collect();
        let t = self.target();
        let before = self.machine;
        let vr = Self::vr_array(&p);
        let st = self.call("fmi2SetString", || format!("{:?}", p.vrs), t, |i| i.set_string(t, vr, Some(&refs)));
        if t != Target::Live || st > 1 {
            return;
        }
        self.check_picked("fmi2SetString", &p, Type::String);
        self.check_settable("fmi2SetString", &p, before);
        if texts.iter().any(Option::is_none) {
            self.w.find("argument", "fmi2SetString accepted a NULL string".into());
        }
    }

    /// A handle: a live one, a freed one, a pointer that is none, or NULL.
    fn handle(&mut self) -> (StateHandle, Option<usize>) {
        let live: Vec<usize> = (0..self.saved.len()).filter(|&k| self.saved[k].live).collect();
        let stale: Vec<usize> = (0..self.saved.len()).filter(|&k| !self.saved[k].live).collect();
        match self.rng.u8(..10) {
            0 if !stale.is_empty() => (self.saved[stale[self.rng.usize(..stale.len())]].handle, None),
            1 => (StateHandle(self.foreign_handle()), None),
            2 => (StateHandle(0), None),
            _ if !live.is_empty() => {
                let k = live[self.rng.usize(..live.len())];
                (self.saved[k].handle, Some(k))
            }
            _ => (StateHandle(0), None),
        }
    }

    fn foreign_handle(&self) -> usize {
        std::ptr::from_ref(&self.time) as usize
    }

    /// A new handle from the FMU: any stale entry with its address is gone
    /// (the allocator reused it).
    fn remember(&mut self, handle: StateHandle, machine: Machine, time: f64) {
        self.saved.retain(|s| s.handle != handle);
        self.saved.push(Saved { handle, live: true, machine, time });
    }

    fn get_state(&mut self) {
        let t = self.target();
        let (mut h, existing) = match self.rng.u8(..10) {
            0..=5 => (StateHandle(0), None),
            _ => self.handle(),
        };
        let given = h;
        let null_pointer = self.rng.u8(..20) == 0;
        let (machine, time) = (self.machine, self.time);
        let st = self.call("fmi2GetFMUstate", || format!("{given:?}"), t, |i| i.get_state(t, (!null_pointer).then_some(&mut h)));
        if t != Target::Live || st > 1 {
            return;
        }
        if null_pointer {
            self.w.find("argument", "fmi2GetFMUstate accepted a NULL FMUstate pointer".into());
        } else if given.0 != 0 && existing.is_none() {
            self.w.find("argument", format!("fmi2GetFMUstate overwrote {given:?}, which is no live state of the instance"));
        } else if h.0 == 0 {
            self.w.find("argument", "fmi2GetFMUstate returned fmi2OK and a NULL state".into());
        } else {
            self.remember(h, machine, time);
        }
    }

    fn set_state(&mut self) {
        let t = self.target();
        let (h, k) = self.handle();
        let st = self.call("fmi2SetFMUstate", || format!("{h:?}"), t, |i| i.set_state(t, h));
        if t != Target::Live || st > 1 {
            return;
        }
        match k {
            Some(k) => {
                self.machine = self.saved[k].machine;
                self.time = self.saved[k].time;
            }
            None => self.w.find("argument", format!("fmi2SetFMUstate accepted {h:?}, which is no live state of the instance")),
        }
    }

    fn free_state(&mut self) {
        let t = self.target();
        let (mut h, k) = self.handle();
        let given = h;
        let null_pointer = self.rng.u8(..20) == 0;
        let st = self.call("fmi2FreeFMUstate", || format!("{given:?}"), t, |i| i.free_state(t, (!null_pointer).then_some(&mut h)));
        if t != Target::Live || st > 1 || null_pointer {
            return;
        }
        match k {
            Some(k) => {
                self.saved[k].live = false;
                if h.0 != 0 {
                    self.w.find("argument", "fmi2FreeFMUstate left the freed state's pointer set".into());
                }
            }
            None if given.0 != 0 => {
                self.w.find("argument", format!("fmi2FreeFMUstate accepted {given:?}, which is no live state of the instance"))
            }
            None => {}
        }
    }

    fn serialize(&mut self) {
        let t = self.target();
        let (h, k) = self.handle();
        let no_size = self.rng.u8(..20) == 0;
        let inst = &mut self.inst;
        let (st, size) = self.w.timed("fmi2SerializedFMUstateSize", || format!("{h:?}"), || inst.state_size(t, h, !no_size), |(s, _)| *s);
        self.checked("fmi2SerializedFMUstateSize", t, st);
        if t != Target::Live || st > 1 {
            return;
        }
        if no_size {
            self.w.find("argument", "fmi2SerializedFMUstateSize accepted a NULL size pointer".into());
        }
        let Some(k) = k else {
            self.w.find("argument", format!("fmi2SerializedFMUstateSize accepted {h:?}, which is no live state of the instance"));
            return;
        };
        if size == 0 {
            self.w.find("argument", "fmi2SerializedFMUstateSize returned 0 bytes".into());
            return;
        }
        let (len, short) = match self.rng.u8(..10) {
            0 => (self.rng.usize(..size), true),
            1 => (size + self.rng.usize(1..100), false),
            _ => (size, false),
        };
        let null = self.rng.u8(..20) == 0;
        let mut buf = vec![0u8; len];
        let st = self.call(
            "fmi2SerializeFMUstate",
            || format!("{h:?}, {len} of {size} bytes"),
            t,
            |i| i.serialize(t, h, (!null).then_some(&mut buf[..])),
        );
        if st > 1 {
            return;
        }
        if null || short {
            self.w.find(
                "argument",
                format!(
                    "fmi2SerializeFMUstate accepted {} for a state of {size} bytes",
                    if null { "a NULL buffer".into() } else { format!("a buffer of {len} bytes") }
                ),
            );
            return;
        }
        buf.truncate(size);
        let (machine, time) = (self.saved[k].machine, self.saved[k].time);
        self.bytes.push(Bytes { data: buf, machine, time });
    }

    fn deserialize(&mut self) {
        let t = self.target();
        let (data, restores, what): (Vec<u8>, Option<(Machine, f64)>, &str) = match self.rng.u8(..10) {
            0..=5 if !self.bytes.is_empty() => {
                let b = &self.bytes[self.rng.usize(..self.bytes.len())];
                (b.data.clone(), Some((b.machine, b.time)), "its own serialized state")
            }
            6 if !self.bytes.is_empty() => {
                let b = &self.bytes[self.rng.usize(..self.bytes.len())];
                (b.data[..self.rng.usize(..b.data.len())].to_vec(), None, "a truncated state")
            }
            _ => ((0..self.rng.usize(..200)).map(|_| self.rng.u8(..)).collect(), None, "random bytes"),
        };
        let null_bytes = self.rng.u8(..30) == 0;
        let null_out = self.rng.u8(..30) == 0;
        let mut h = StateHandle(0);
        let allowed = self.machine != Machine::Fatal && self.table.allows("fmi2DeSerializeFMUstate", self.machine);
        let bytes = if null_bytes { Array::Null(data.len()) } else { Array::Of(&data) };
        let st = self.call(
            "fmi2DeSerializeFMUstate",
            || format!("{what}, {} bytes", data.len()),
            t,
            |i| i.deserialize(t, bytes, (!null_out).then_some(&mut h)),
        );
        if t != Target::Live {
            return;
        }
        if st > 1 {
            if restores.is_some() && allowed && !null_bytes && !null_out {
                let log = complaints(&self.inst.take_log());
                self.w.find("state round trip", format!("fmi2DeSerializeFMUstate refused the FMU's own serialized state: {log}"));
            }
            return;
        }
        if null_bytes && !data.is_empty() || null_out {
            self.w.find("argument", "fmi2DeSerializeFMUstate accepted a NULL pointer".into());
            return;
        }
        match restores {
            Some((machine, time)) if h.0 != 0 => self.remember(h, machine, time),
            Some(_) => self.w.find("argument", "fmi2DeSerializeFMUstate returned fmi2OK and a NULL state".into()),
            None => self.w.find("argument", format!("fmi2DeSerializeFMUstate accepted {what} ({} bytes)", data.len())),
        }
    }

    fn derivatives(&mut self) {
        let t = self.target();
        match self.rng.u8(..3) {
            0 => {
                let n = self.rng.usize(..3);
                let st = self.call("fmi2GetDirectionalDerivative", || format!("{n} NULL"), t, |i| i.directional_derivative(t, n));
                if t == Target::Live && st <= 1 && !self.s.directional {
                    self.w.find(
                        "capability",
                        "fmi2GetDirectionalDerivative returned fmi2OK, but providesDirectionalDerivative = false".into(),
                    );
                }
            }
            1 => {
                let p = self.pick(Type::Real, true);
                let orders: Vec<i32> = p.vrs.iter().map(|_| [1, 1, 2, 0, -1, 3][self.rng.usize(..6)]).collect();
                let vals: Vec<f64> =
                    p.vrs.iter().map(|_| if self.rng.u8(..5) == 0 { values::special(self.rng) } else { values::wild(self.rng) }).collect();
                let vr = Self::vr_array(&p);
                let st = self.call(
                    "fmi2SetRealInputDerivatives",
                    || format!("{:?} {orders:?} {vals:?}", p.vrs),
                    t,
                    |i| i.set_input_derivatives(t, vr, Array::Of(&orders), Array::Of(&vals)),
                );
                if t != Target::Live || st > 1 {
                    return;
                }
                if !self.s.interpolates && !p.vrs.is_empty() {
                    self.w.find("capability", "fmi2SetRealInputDerivatives returned fmi2OK, but canInterpolateInputs = false".into());
                }
                self.check_picked("fmi2SetRealInputDerivatives", &p, Type::Real);
                for ((o, x), k) in orders.iter().zip(&vals).zip(&p.vars) {
                    let input = k.is_some_and(|k| self.s.vars[k].causality == "input");
                    if *o < 1 || !x.is_finite() || !input {
                        self.w.find("argument", format!("fmi2SetRealInputDerivatives accepted order {o}, value {x} (input: {input})"));
                    }
                }
            }
            _ => {
                let p = self.pick(Type::Real, false);
                let orders: Vec<i32> = p.vrs.iter().map(|_| [1, 1, 2, 0, -1, 3][self.rng.usize(..6)]).collect();
                let mut out = vec![0.0; p.vrs.len()];
                let vr = Self::vr_array(&p);
                let st = self.call(
                    "fmi2GetRealOutputDerivatives",
                    || format!("{:?} {orders:?}", p.vrs),
                    t,
                    |i| i.get_output_derivatives(t, vr, Array::Of(&orders), Some(&mut out)),
                );
                if t != Target::Live || st > 1 {
                    return;
                }
                self.check_picked("fmi2GetRealOutputDerivatives", &p, Type::Real);
                let max = self.s.max_output_derivative_order;
                for ((o, x), k) in orders.iter().zip(&out).zip(&p.vars) {
                    let output = k.is_some_and(|k| self.s.vars[k].causality == "output");
                    if *o < 1 || *o > max || !output || (st == 0 && !x.is_finite()) {
                        self.w.find(
                            "argument",
                            format!("fmi2GetRealOutputDerivatives returned {x} for order {o} (max {max}, output: {output})"),
                        );
                    }
                }
            }
        }
    }

    fn status(&mut self) {
        let t = self.target();
        let (which, name) = [
            (StatusCall::Status, "fmi2GetStatus"),
            (StatusCall::Real, "fmi2GetRealStatus"),
            (StatusCall::Integer, "fmi2GetIntegerStatus"),
            (StatusCall::Boolean, "fmi2GetBooleanStatus"),
            (StatusCall::String, "fmi2GetStringStatus"),
        ][self.rng.usize(..5)];
        let kind = [0u32, 1, 2, 3, 7, u32::MAX][self.rng.usize(..6)];
        let out = self.rng.u8(..20) != 0;
        let st = self.call(name, || format!("kind {kind}"), t, |i| i.status(t, which, kind, out));
        if t == Target::Live && st <= 1 && (!out || !(0..=3).contains(&kind)) {
            self.w.find("argument", format!("{name} accepted kind {kind} with {} output pointer", if out { "an" } else { "a NULL" }));
        }
    }

    fn debug_logging(&mut self) {
        let t = self.target();
        let on = self.rng.bool();
        let cats: Vec<&std::ffi::CStr> = match self.rng.u8(..5) {
            0 => vec![c"no-such-category"],
            1 | 2 if !self.s.categories.is_empty() => (0..self.rng.usize(1..=self.s.categories.len()))
                .map(|_| self.s.categories[self.rng.usize(..self.s.categories.len())].as_c_str())
                .collect(),
            _ => Vec::new(),
        };
        let null = self.rng.u8(..20) == 0 && !cats.is_empty();
        let arr = if null { Array::Null(cats.len()) } else { Array::Of(&cats) };
        let st = self.call("fmi2SetDebugLogging", || format!("{on} {cats:?} (NULL: {null})"), t, |i| i.set_debug_logging(t, on, arr));
        if t == Target::Live && st <= 1 && (null || cats.iter().any(|c| c.to_bytes() == b"no-such-category")) {
            self.w.find("argument", format!("fmi2SetDebugLogging accepted {cats:?} (NULL array: {null})"));
        }
    }

    /// Every variable's value, each read checked; None if a read failed.
    fn read_all(&mut self) -> Option<AllValues> {
        let vrs = |k: Type| self.s.of_kind(k).map(|v| v.vr).collect::<Vec<_>>();
        let (r, i, b, s) = (vrs(Type::Real), vrs(Type::Integer), vrs(Type::Boolean), vrs(Type::String));
        let mut reals = vec![0.0; r.len()];
        let mut ints = vec![0; i.len()];
        let mut bools = vec![0; b.len()];
        let st = self.call("fmi2GetReal", String::new, Target::Live, |x| x.get_real(Target::Live, Array::Of(&r), Some(&mut reals)));
        if st > 1 {
            return None;
        }
        let st = self.call("fmi2GetInteger", String::new, Target::Live, |x| x.get_integer(Target::Live, Array::Of(&i), Some(&mut ints)));
        if st > 1 {
            return None;
        }
        let st = self.call("fmi2GetBoolean", String::new, Target::Live, |x| x.get_boolean(Target::Live, Array::Of(&b), Some(&mut bools)));
        if st > 1 {
            return None;
        }
        let inst = &mut self.inst;
        let (st, texts) = self.w.timed("fmi2GetString", String::new, || inst.get_string(Target::Live, Array::Of(&s), true), |(s, _)| *s);
        self.checked("fmi2GetString", Target::Live, st);
        (st <= 1).then_some((reals, ints, bools, texts))
    }

    /// Get, serialize, deserialize, set: the same values; and from a
    /// restored state the same next step as from the original.
    fn round_trip(&mut self) {
        if !self.machine.readable() {
            return;
        }
        let (machine, time) = (self.machine, self.time);
        let mut h = StateHandle(0);
        if self.call("fmi2GetFMUstate", String::new, Target::Live, |i| i.get_state(Target::Live, Some(&mut h))) != 0 {
            return;
        }
        self.remember(h, machine, time);
        let Some(before) = self.read_all() else { return };
        let inst = &mut self.inst;
        let (st, size) = self.w.timed("fmi2SerializedFMUstateSize", String::new, || inst.state_size(Target::Live, h, true), |(s, _)| *s);
        self.checked("fmi2SerializedFMUstateSize", Target::Live, st);
        if st != 0 {
            return;
        }
        let mut buf = vec![0u8; size];
        if self.call("fmi2SerializeFMUstate", String::new, Target::Live, |i| i.serialize(Target::Live, h, Some(&mut buf))) != 0 {
            return;
        }
        let mut h2 = StateHandle(0);
        let st = self
            .call("fmi2DeSerializeFMUstate", String::new, Target::Live, |i| i.deserialize(Target::Live, Array::Of(&buf), Some(&mut h2)));
        if st != 0 {
            let log = complaints(&self.inst.take_log());
            self.w.find("state round trip", format!("fmi2DeSerializeFMUstate refused the state just serialized: {log}"));
            return;
        }
        self.remember(h2, machine, time);
        self.bytes.push(Bytes { data: buf, machine, time });
        if self.call("fmi2SetFMUstate", String::new, Target::Live, |i| i.set_state(Target::Live, h2)) != 0 {
            let log = complaints(&self.inst.take_log());
            self.w.find("state round trip", format!("fmi2SetFMUstate refused a deserialized state: {log}"));
            return;
        }
        self.machine = machine;
        let Some(restored) = self.read_all() else { return };
        // A proxy's outputs in initialization mode are what its bench answers
        // when they are computed: a read after anything was set (a restored
        // state too) asks the bench again, within a 20 ms timeout, and on a
        // loaded machine one such read may get the reply and the next time
        // out, whatever the state (seen once in CI). They are not its state.
        let network_read = !self.s.deterministic && machine == Machine::InitializationMode;
        let same = same_bits(&before.0, &restored.0) && before.1 == restored.1 && before.2 == restored.2 && before.3 == restored.3;
        if !network_read && !same {
            self.w.find("state round trip", format!("the values after the round trip differ in state {}", machine.name()));
        }
        if !self.s.deterministic || machine != Machine::StepComplete {
            return;
        }
        self.learn_time();
        let (t, h_step) = (self.time, self.s.step);
        let reals: Vec<u32> = self.s.of_kind(Type::Real).map(|v| v.vr).collect();
        let mut next = [vec![0.0; reals.len()], vec![0.0; reals.len()]];
        let mut st = [0; 2];
        for (k, handle) in [h, h2].into_iter().enumerate() {
            if self.call("fmi2SetFMUstate", String::new, Target::Live, |i| i.set_state(Target::Live, handle)) != 0 {
                return;
            }
            self.machine = machine;
            self.time = time;
            st[k] = self.call("fmi2DoStep", String::new, Target::Live, |i| i.do_step(Target::Live, t, h_step));
            if st[k] <= 1 {
                self.time = t + h_step;
                let out = &mut next[k];
                self.call("fmi2GetReal", String::new, Target::Live, |i| i.get_real(Target::Live, Array::Of(&reals), Some(out)));
            }
        }
        if st[0] != st[1] || !same_bits(&next[0], &next[1]) {
            self.w.find(
                "state round trip",
                format!("a step from the deserialized state differs from one from the original (statuses {st:?})"),
            );
        }
    }
}
