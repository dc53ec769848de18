//! A coupled co-simulation of several FMU instances.
//!
//! Order of execution: the instances step in the order in which they were
//! added. At each communication point t, an instance's inputs take the
//! latest values of their sources: outputs of instances earlier in the order
//! have already stepped to t (their outputs are those at t, Gauss-Seidel),
//! outputs of instances later in the order are still those of t as well
//! (not yet stepped). For a controller added before the plant, the plant
//! then applies u_k computed from its own measurement at t_k over
//! [t_k, t_k + h): the usual sampled-data loop without extra delay.

use crate::Error;
use fmi2_host::{FmiError, Fmu, Instance, LogMessage};
use fmi2_schema::model_description::{ModelDescription, ScalarVariable, Type};
use signals::Signal;
use std::sync::Arc;
use system_spec::names::suggestion;

/// Which of a signal's values drives an input.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Order {
    Value,
    Derivative,
    SecondDerivative,
}

impl Order {
    /// This value of `signal` at `t`.
    pub fn of(self, signal: &dyn Signal, t: f64) -> f64 {
        match self {
            Order::Value => signal.value(t),
            Order::Derivative => signal.derivative(t),
            Order::SecondDerivative => signal.second_derivative(t),
        }
    }
}

/// Where an input takes its value from.
#[derive(Clone)]
pub(crate) enum Source {
    Output { node: usize, slot: usize },
    Signal { signal: Arc<dyn Signal>, order: Order },
}

pub(crate) struct Node {
    name: String,
    pub(crate) instance: Instance,
    pub(crate) input_vrs: Vec<u32>,
    pub(crate) input_sources: Vec<Source>,
    pub(crate) input_values: Vec<f64>,
    /// Outputs read after each step (connections and probes).
    pub(crate) output_vrs: Vec<u32>,
    pub(crate) output_values: Vec<f64>,
    reals: Vec<(u32, f64)>,
    integers: Vec<(u32, i32)>,
    booleans: Vec<(u32, bool)>,
    strings: Vec<(u32, String)>,
}

/// A logged quantity.
struct Probe {
    label: String,
    unit: String,
    source: Source,
}

/// The logged time series of a run.
#[derive(Clone, Debug, Default)]
pub struct Trace {
    pub labels: Vec<String>,
    /// The unit of each column (SI, as the FMU declares it; "" for none).
    pub units: Vec<String>,
    /// The interval between records, for writing the time stamps.
    pub interval: f64,
    pub time: Vec<f64>,
    pub columns: Vec<Vec<f64>>,
    /// What the FMUs logged, with the instance name.
    pub messages: Vec<(String, LogMessage)>,
}

impl Trace {
    /// The logged column `label`; panics if there is none (a programming
    /// error of the experiment that logged the trace).
    pub fn column(&self, label: &str) -> &[f64] {
        let i = self.labels.iter().position(|l| l == label).unwrap_or_else(|| panic!("no column {label}"));
        &self.columns[i]
    }

    /// The logged column `label`, if there is one.
    pub fn get(&self, label: &str) -> Option<&[f64]> {
        self.labels.iter().position(|l| l == label).map(|i| self.columns[i].as_slice())
    }

    /// CSV with a header `time [s],label [unit],...`; values with 10
    /// significant digits, time stamps with the decimals of the interval
    /// (see [`crate::format`]).
    pub fn to_csv(&self) -> String {
        use crate::format::{column, decimals_of, push_fixed, push_sig};
        let mut s = column("time", "s");
        for (k, l) in self.labels.iter().enumerate() {
            s.push(',');
            s.push_str(&column(l, self.units.get(k).map_or("", String::as_str)));
        }
        s.push('\n');
        let mut b = s.into_bytes();
        // About 13 bytes a value: one allocation for the whole table.
        b.reserve(self.time.len() * (self.columns.len() + 1) * 13);
        let decimals = if self.interval > 0.0 { decimals_of(self.interval) } else { 9 };
        for (k, t) in self.time.iter().enumerate() {
            push_fixed(&mut b, *t, decimals);
            for c in &self.columns {
                b.push(b',');
                push_sig(&mut b, c[k], 10);
            }
            b.push(b'\n');
        }
        // Headers are UTF-8 and the writers write ASCII.
        String::from_utf8(b).unwrap_or_default()
    }

    /// Keeps every `n`-th record (and the first).
    pub fn every(&self, n: usize) -> Trace {
        let n = n.max(1);
        let keep = |v: &Vec<f64>| v.iter().step_by(n).copied().collect::<Vec<_>>();
        Trace {
            labels: self.labels.clone(),
            units: self.units.clone(),
            interval: self.interval * n as f64,
            time: keep(&self.time),
            columns: self.columns.iter().map(keep).collect(),
            messages: self.messages.clone(),
        }
    }
}

pub struct System {
    pub(crate) nodes: Vec<Node>,
    /// The model description of each node, for names, types and units.
    fmus_md: Vec<ModelDescription>,
    probes: Vec<Probe>,
}

/// A parameter value for [`System::set`].
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// A number, in SI or in `unit` (a display unit of the variable).
    Number {
        value: f64,
        unit: String,
    },
    Boolean(bool),
    Text(String),
}

impl Value {
    pub fn si(value: f64) -> Value {
        Value::Number { value, unit: String::new() }
    }
}

/// A number with an optional unit, as a command line gives it:
/// "−10deg" → (−10, "deg"); "7.6e5" → (7.6e5, "").
pub fn number_with_unit(s: &str) -> Result<(f64, String), Error> {
    let (v, unit) = fmi2_schema::units::split_quantity(s).map_err(Error::Invalid)?;
    if !v.is_finite() {
        return Err(Error::Invalid(format!("`{}` is not a finite number", s.trim())));
    }
    Ok((v, unit.to_owned()))
}

/// A value as the command line and the system files give it: a number with
/// an optional unit (`3 bar`), `true` or `false`, or else a name (an
/// enumeration item such as `pi_ff`, or a String parameter's text).
pub fn parse_value(s: &str) -> Value {
    match number_with_unit(s) {
        Ok((value, unit)) => Value::Number { value, unit },
        Err(_) if s.trim() == "true" || s.trim() == "false" => Value::Boolean(s.trim() == "true"),
        Err(_) => Value::Text(s.trim().to_owned()),
    }
}

/// "; did you mean `x`?" for a variable name `name` that `md` lacks, with
/// its closest variable, or "".
pub fn did_you_mean(md: &ModelDescription, name: &str) -> String {
    suggestion(name, md.variables().iter().map(|v| v.name.as_str()))
}

/// Why `value` in the display unit `unit` lies outside the variable's
/// range, said in that unit (the FMU would refuse it in SI at
/// initialization); `None` when it is inside, or given in SI, where the
/// FMU's own message already speaks the user's unit.
fn outside_in_unit(md: &ModelDescription, v: &ScalarVariable, value: f64, unit: &str, si: f64) -> Option<String> {
    let base = v.unit().unwrap_or("");
    if unit.is_empty() || unit == base {
        return None;
    }
    let real = v.real.as_ref()?;
    let shown = |x: f64| md.in_unit(v, x, unit).map_or(format!("{x}"), |d| crate::format::sig(d, 10));
    let (name, user) = (&v.name, crate::format::sig(value, 10));
    if let Some(min) = real.min.filter(|&m| si < m) {
        return Some(format!("`{name}` = {user} {unit} is below its minimum {} {unit} ({si} {base} < {min} {base})", shown(min)));
    }
    if let Some(max) = real.max.filter(|&m| si > m) {
        return Some(format!("`{name}` = {user} {unit} is above its maximum {} {unit} ({si} {base} > {max} {base})", shown(max)));
    }
    None
}

fn split(path: &str) -> Result<(&str, &str), Error> {
    path.split_once('.').ok_or_else(|| Error::Invalid(format!("`{path}` must be instance.variable")))
}

impl System {
    pub fn new() -> System {
        System { nodes: Vec::new(), fmus_md: Vec::new(), probes: Vec::new() }
    }

    /// Instantiates `fmu` as `name`; instances step in the order added.
    pub fn add(&mut self, name: &str, fmu: &Fmu) -> Result<(), Error> {
        if self.nodes.iter().any(|n| n.name == name) {
            return Err(Error::Invalid(format!("instance name `{name}` is used twice")));
        }
        let instance = Instance::new(Arc::clone(fmu.api()), name, &fmu.md.guid, &fmu.resource_uri(), false)?;
        self.nodes.push(Node {
            name: name.to_owned(),
            instance,
            input_vrs: Vec::new(),
            input_sources: Vec::new(),
            input_values: Vec::new(),
            output_vrs: Vec::new(),
            output_values: Vec::new(),
            reals: Vec::new(),
            integers: Vec::new(),
            booleans: Vec::new(),
            strings: Vec::new(),
        });
        self.fmus_md.push(fmu.md.clone());
        Ok(())
    }

    fn node(&self, name: &str) -> Result<usize, Error> {
        self.nodes.iter().position(|n| n.name == name).ok_or_else(|| Error::NoInstance {
            instance: name.to_owned(),
            suggestion: suggestion(name, self.nodes.iter().map(|n| n.name.as_str())),
        })
    }

    fn variable(&self, path: &str) -> Result<(usize, &ScalarVariable), Error> {
        let (inst, var) = split(path)?;
        let n = self.node(inst)?;
        let md = &self.fmus_md[n];
        let v = md.variable(var).ok_or_else(|| Error::NoVariable {
            instance: inst.to_owned(),
            name: var.to_owned(),
            suggestion: did_you_mean(md, var),
        })?;
        Ok((n, v))
    }

    /// The model description of instance `name`.
    pub fn model_description(&self, name: &str) -> Result<&ModelDescription, Error> {
        Ok(&self.fmus_md[self.node(name)?])
    }

    /// Sets a parameter (or an input's start) before initialization: `value`
    /// in `unit` (SI if empty, or one of the variable's display units such
    /// as deg or bar).
    pub fn parameter(&mut self, path: &str, value: f64, unit: &str) -> Result<(), Error> {
        self.set(path, &Value::Number { value, unit: unit.to_owned() })
    }

    /// Sets a value of any type before initialization; a later set of the
    /// same variable wins.
    pub fn set(&mut self, path: &str, value: &Value) -> Result<(), Error> {
        let (n, v) = self.variable(path)?;
        if !matches!(v.causality.as_str(), "parameter" | "input") {
            return Err(Error::Invalid(format!("`{path}` is {} {}, not a parameter or input that can be set", v.variability, v.causality)));
        }
        let (vr, kind) = (v.value_reference, v.kind());
        let node = n;
        match (kind, value) {
            (Type::Real, Value::Number { value, unit }) => {
                let si = self.fmus_md[n].to_si(v, *value, unit).map_err(Error::Invalid)?;
                if let Some(why) = outside_in_unit(&self.fmus_md[n], v, *value, unit, si) {
                    return Err(Error::Invalid(why));
                }
                self.nodes[node].reals.push((vr, si));
            }
            (Type::Enumeration, Value::Text(t)) => {
                let md = &self.fmus_md[n];
                let code = md.item_value(v, t).ok_or_else(|| {
                    let items = md.items(v).unwrap_or_default();
                    let names: Vec<String> = items.iter().map(|i| format!("{} ({})", i.name, i.value)).collect();
                    let hint = suggestion(t, items.iter().map(|i| i.name.as_str()));
                    Error::Invalid(format!("`{path}` has no item `{t}`{hint} (its items: {})", names.join(", ")))
                })?;
                self.nodes[node].integers.push((vr, code))
            }
            (Type::Integer | Type::Enumeration, Value::Number { value, unit })
                if value.fract() == 0.0 && unit.is_empty() && value.abs() <= i32::MAX as f64 =>
            {
                self.nodes[node].integers.push((vr, *value as i32))
            }
            (Type::Boolean, Value::Boolean(b)) => self.nodes[node].booleans.push((vr, *b)),
            (Type::Boolean, Value::Number { value, unit }) if unit.is_empty() && (*value == 0.0 || *value == 1.0) => {
                self.nodes[node].booleans.push((vr, *value == 1.0))
            }
            (Type::String, Value::Text(t)) => self.nodes[node].strings.push((vr, t.clone())),
            (Type::Real | Type::Integer, Value::Text(t)) => {
                return Err(Error::Invalid(format!("`{path}`: `{t}` is not a number with an optional unit")));
            }
            _ => return Err(Error::Invalid(format!("`{path}` is of type {kind:?}; cannot set it to {value:?}"))),
        }
        Ok(())
    }

    fn output_slot(&mut self, node: usize, vr: u32) -> usize {
        let n = &mut self.nodes[node];
        match n.output_vrs.iter().position(|&x| x == vr) {
            Some(i) => i,
            None => {
                n.output_vrs.push(vr);
                n.output_values.push(0.0);
                n.output_vrs.len() - 1
            }
        }
    }

    fn real_input(&self, path: &str) -> Result<(usize, u32), Error> {
        let (n, v) = self.variable(path)?;
        if v.causality != "input" || v.kind() != Type::Real {
            return Err(Error::Invalid(format!("`{path}` is not a Real input")));
        }
        Ok((n, v.value_reference))
    }

    fn add_input(&mut self, node: usize, vr: u32, source: Source) {
        let n = &mut self.nodes[node];
        n.input_vrs.push(vr);
        n.input_sources.push(source);
        n.input_values.push(0.0);
    }

    fn check_unconnected(&self, node: usize, vr: u32, to: &str) -> Result<(), Error> {
        if self.nodes[node].input_vrs.contains(&vr) {
            return Err(Error::Invalid(format!("`{to}` is connected or driven twice")));
        }
        Ok(())
    }

    /// Connects an output to an input, both as instance.variable.
    pub fn connect(&mut self, from: &str, to: &str) -> Result<(), Error> {
        let (src, v) = self.variable(from)?;
        if v.causality != "output" || v.kind() != Type::Real {
            return Err(Error::Invalid(format!("`{from}` is not a Real output")));
        }
        let vr = v.value_reference;
        let (dst, dvr) = self.real_input(to)?;
        if src == dst {
            return Err(Error::Invalid(format!(
                "`{from}` -> `{to}`: an FMU's output to its own input is an algebraic loop this master does not solve"
            )));
        }
        self.check_unconnected(dst, dvr, to)?;
        let slot = self.output_slot(src, vr);
        self.add_input(dst, dvr, Source::Output { node: src, slot });
        Ok(())
    }

    /// Drives an input with a signal's value or one of its derivatives.
    pub fn drive(&mut self, to: &str, signal: Arc<dyn Signal>, order: Order) -> Result<(), Error> {
        let (dst, vr) = self.real_input(to)?;
        self.check_unconnected(dst, vr, to)?;
        self.add_input(dst, vr, Source::Signal { signal, order });
        Ok(())
    }

    /// Logs an output (instance.variable) under `label`.
    pub fn log(&mut self, path: &str, label: &str) -> Result<(), Error> {
        let (n, v) = self.variable(path)?;
        if v.kind() != Type::Real {
            return Err(Error::Invalid(format!("`{path}` is not a Real variable")));
        }
        let vr = v.value_reference;
        let unit = v.unit().unwrap_or("").to_owned();
        let slot = self.output_slot(n, vr);
        self.probes.push(Probe { label: label.to_owned(), unit, source: Source::Output { node: n, slot } });
        Ok(())
    }

    /// Every Real input and output of every instance as
    /// `instance.variable`, in the order the instances step and each one
    /// declares them: what `cosim run` logs when it is told nothing (an
    /// input shows the value it held over the step that ends at the row's
    /// time).
    pub fn real_inputs_and_outputs(&self) -> Vec<String> {
        let mut out = Vec::new();
        for (node, md) in self.nodes.iter().zip(&self.fmus_md) {
            for v in md.variables().iter().filter(|v| matches!(v.causality.as_str(), "input" | "output") && v.kind() == Type::Real) {
                out.push(format!("{}.{}", node.name, v.name));
            }
        }
        out
    }

    /// Logs a signal under `label`, in `unit`.
    pub fn log_signal(&mut self, signal: Arc<dyn Signal>, label: &str, unit: &str) {
        self.probes.push(Probe { label: label.to_owned(), unit: unit.to_owned(), source: Source::Signal { signal, order: Order::Value } });
    }

    /// The unit of a variable (instance.variable), "" if it has none.
    pub fn unit_of(&self, path: &str) -> Result<String, Error> {
        Ok(self.variable(path)?.1.unit().unwrap_or("").to_owned())
    }

    fn value(nodes: &[Node], source: &Source, t: f64) -> f64 {
        match source {
            Source::Output { node, slot } => nodes[*node].output_values[*slot],
            Source::Signal { signal, order } => order.of(signal.as_ref(), t),
        }
    }

    fn set_inputs(&mut self, i: usize, t: f64) -> Result<(), FmiError> {
        for k in 0..self.nodes[i].input_sources.len() {
            let v = Self::value(&self.nodes, &self.nodes[i].input_sources[k], t);
            self.nodes[i].input_values[k] = v;
        }
        let n = &mut self.nodes[i];
        if n.input_vrs.is_empty() {
            return Ok(());
        }
        n.instance.set_real(&n.input_vrs, &n.input_values)
    }

    fn read_outputs(&mut self, i: usize) -> Result<(), FmiError> {
        let n = &mut self.nodes[i];
        if n.output_vrs.is_empty() {
            return Ok(());
        }
        n.instance.get_real(&n.output_vrs, &mut n.output_values)
    }

    fn record(&self, trace: &mut Trace, t: f64) {
        trace.time.push(t);
        for (c, p) in trace.columns.iter_mut().zip(&self.probes) {
            c.push(Self::value(&self.nodes, &p.source, t));
        }
    }

    pub(crate) fn initialize(&mut self, t0: f64, t_end: f64) -> Result<(), FmiError> {
        for n in &mut self.nodes {
            let (vrs, vals): (Vec<u32>, Vec<f64>) = n.reals.iter().cloned().unzip();
            if !vrs.is_empty() {
                n.instance.set_real(&vrs, &vals)?;
            }
            let (vrs, vals): (Vec<u32>, Vec<i32>) = n.integers.iter().cloned().unzip();
            if !vrs.is_empty() {
                n.instance.set_integer(&vrs, &vals)?;
            }
            let (vrs, vals): (Vec<u32>, Vec<bool>) = n.booleans.iter().cloned().unzip();
            if !vrs.is_empty() {
                n.instance.set_boolean(&vrs, &vals)?;
            }
            let (vrs, vals): (Vec<u32>, Vec<String>) = n.strings.iter().cloned().unzip();
            if !vrs.is_empty() {
                n.instance.set_string(&vrs, &vals)?;
            }
            n.instance.setup_experiment(t0, Some(t_end))?;
            n.instance.enter_initialization_mode()?;
        }
        // Outputs in initialization mode, so that inputs start consistent
        // (a controller's bumpless start needs the plant's initial state).
        for i in 0..self.nodes.len() {
            self.read_outputs(i)?;
        }
        for i in 0..self.nodes.len() {
            self.set_inputs(i, t0)?;
        }
        for i in 0..self.nodes.len() {
            self.nodes[i].instance.exit_initialization_mode()?;
            self.read_outputs(i)?;
        }
        Ok(())
    }

    /// Runs from t0 to t_end with communication step h; logs at every step.
    pub fn run(self, t0: f64, t_end: f64, h: f64) -> Result<Trace, Error> {
        self.run_logging_every(t0, t_end, h, 1)
    }

    /// As `run`, logging only every `every`-th communication point (and the
    /// first), for long runs.
    pub fn run_logging_every(mut self, t0: f64, t_end: f64, h: f64, every: usize) -> Result<Trace, Error> {
        let steps = ((t_end - t0) / h).round() as usize;
        let every = every.max(1);
        let mut trace = Trace {
            labels: self.probes.iter().map(|p| p.label.clone()).collect(),
            units: self.probes.iter().map(|p| p.unit.clone()).collect(),
            interval: h * every as f64,
            // Room for every record: no allocation on the step path.
            time: Vec::with_capacity(steps / every + 1),
            columns: (0..self.probes.len()).map(|_| Vec::with_capacity(steps / every + 1)).collect(),
            ..Trace::default()
        };
        let result = (|| -> Result<(), FmiError> {
            self.initialize(t0, t_end)?;
            self.record(&mut trace, t0);
            // A countdown, not (k + 1) % every: a division per step was a
            // measurable part of the master's cost (docs/master-overhead.md).
            let mut until_record = every;
            for k in 0..steps {
                self.step_all(t0 + k as f64 * h, h, None)?;
                until_record -= 1;
                if until_record == 0 {
                    until_record = every;
                    self.record(&mut trace, t0 + (k + 1) as f64 * h);
                }
            }
            for n in &mut self.nodes {
                n.instance.terminate()?;
            }
            Ok(())
        })();
        self.finish(trace, result)
    }

    fn finish(&self, mut trace: Trace, result: Result<(), FmiError>) -> Result<Trace, Error> {
        for n in &self.nodes {
            trace.messages.extend(n.instance.take_messages().into_iter().map(|m| (n.name.clone(), m)));
        }
        result?;
        Ok(trace)
    }

    /// One communication step of every instance in order; with `cost`, the
    /// wall time of each instance's doStep is appended to it.
    fn step_all(&mut self, t: f64, h: f64, mut cost: Option<&mut [Vec<f64>]>) -> Result<(), FmiError> {
        for i in 0..self.nodes.len() {
            self.set_inputs(i, t)?;
            let start = cost.is_some().then(std::time::Instant::now);
            self.nodes[i].instance.do_step(t, h)?;
            if let (Some(c), Some(s)) = (cost.as_deref_mut(), start) {
                c[i].push(s.elapsed().as_secs_f64());
            }
            self.read_outputs(i)?;
        }
        Ok(())
    }

    /// Runs paced by the wall clock: communication point k starts at
    /// wall-clock start + k·h (sleep, then spin for the last 200 µs).
    /// Records the lateness of each step's start, the cost of each
    /// instance's doStep, and overruns (steps that start later than one
    /// period after their deadline).
    pub fn run_realtime(mut self, t0: f64, t_end: f64, h: f64) -> Result<(Trace, RealtimeStats), Error> {
        let steps = ((t_end - t0) / h).round() as usize;
        let mut trace = Trace {
            labels: self.probes.iter().map(|p| p.label.clone()).collect(),
            units: self.probes.iter().map(|p| p.unit.clone()).collect(),
            interval: h,
            time: Vec::with_capacity(steps + 1),
            columns: (0..self.probes.len()).map(|_| Vec::with_capacity(steps + 1)).collect(),
            ..Trace::default()
        };
        let mut stats = RealtimeStats {
            names: self.nodes.iter().map(|n| n.name.clone()).collect(),
            lateness: Vec::with_capacity(steps),
            cost: (0..self.nodes.len()).map(|_| Vec::with_capacity(steps)).collect(),
            overruns: 0,
        };
        let result = (|| -> Result<(), FmiError> {
            self.initialize(t0, t_end)?;
            self.record(&mut trace, t0);
            let start = std::time::Instant::now();
            for k in 0..steps {
                let deadline = start + std::time::Duration::from_secs_f64(k as f64 * h);
                let now = std::time::Instant::now();
                if deadline > now {
                    let wait = deadline - now;
                    if wait > std::time::Duration::from_micros(200) {
                        std::thread::sleep(wait - std::time::Duration::from_micros(200));
                    }
                    while std::time::Instant::now() < deadline {
                        std::hint::spin_loop();
                    }
                }
                let late = std::time::Instant::now().saturating_duration_since(deadline).as_secs_f64();
                stats.lateness.push(late);
                if late > h {
                    stats.overruns += 1;
                }
                self.step_all(t0 + k as f64 * h, h, Some(&mut stats.cost))?;
                self.record(&mut trace, t0 + (k + 1) as f64 * h);
            }
            for n in &mut self.nodes {
                n.instance.terminate()?;
            }
            Ok(())
        })();
        Ok((self.finish(trace, result)?, stats))
    }
}

/// Timing of a real-time run, in seconds.
#[derive(Clone, Debug, Default)]
pub struct RealtimeStats {
    pub names: Vec<String>,
    /// How late each step started after its deadline.
    pub lateness: Vec<f64>,
    /// Per instance, the wall time of each doStep.
    pub cost: Vec<Vec<f64>>,
    /// Steps that started more than one period late.
    pub overruns: usize,
}

/// The q-quantile (0..1) of samples.
pub fn quantile(samples: &[f64], q: f64) -> f64 {
    if samples.is_empty() {
        return f64::NAN;
    }
    let mut s = samples.to_vec();
    s.sort_by(f64::total_cmp);
    s[((s.len() - 1) as f64 * q).round() as usize]
}

impl RealtimeStats {
    pub fn report(&self) -> String {
        let us = |x: f64| x * 1e6;
        let mut out = format!(
            "real time: {} steps, start lateness (jitter) median {:.1} us, p99 {:.1} us, p99.9 {:.1} us, max {:.1} us; overruns {}\n",
            self.lateness.len(),
            us(quantile(&self.lateness, 0.5)),
            us(quantile(&self.lateness, 0.99)),
            us(quantile(&self.lateness, 0.999)),
            us(quantile(&self.lateness, 1.0)),
            self.overruns
        );
        for (name, c) in self.names.iter().zip(&self.cost) {
            out.push_str(&format!(
                "doStep of {name}: median {:.2} us, p99.9 {:.2} us, max {:.2} us\n",
                us(quantile(c, 0.5)),
                us(quantile(c, 0.999)),
                us(quantile(c, 1.0))
            ));
        }
        out
    }
}

impl Default for System {
    fn default() -> Self {
        Self::new()
    }
}
