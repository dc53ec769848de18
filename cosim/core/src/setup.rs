//! Runs of a declared system: its FMUs loaded once from `dist/`, the
//! chosen parameter sets read from their .ssv files, and each run wired
//! from the declaration (components in order, connections, signals driving
//! inputs), with an experiment, a variant and overrides on top.

use crate::Error;
use crate::system::{Order, System, Trace, Value};
use fmi2_host::Fmu;
use fmi2_schema::model_description::{ModelDescription, ScalarVariable};
use fmi2_schema::ssv::{ParameterSet, ParameterValue};
use signals::{Shape, Signal};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use system_spec::{ExperimentSpec, SystemSpec, VariantSpec};

/// A parameter set chosen for a component: its name and values.
pub type ChosenSet = Option<(String, Vec<(String, ParameterValue)>)>;

/// A loaded system.
pub struct Setup {
    pub spec: SystemSpec,
    pub dist: PathBuf,
    /// The FMU of each component, in the declaration's order.
    pub fmus: Vec<Fmu>,
    /// The parameter set chosen for each component (name, values), if any.
    pub sets: Vec<ChosenSet>,
    pub step_size: f64,
}

fn value_of(v: &system_spec::Value) -> Value {
    match v {
        system_spec::Value::Number(x) => Value::si(*x),
        system_spec::Value::Boolean(b) => Value::Boolean(*b),
        system_spec::Value::Text(t) => Value::Text(t.clone()),
    }
}

/// The master's value of a parameter read from an .ssv.
pub fn value_of_ssv(v: &ParameterValue) -> Value {
    match v {
        ParameterValue::Real(x) => Value::si(*x),
        ParameterValue::Integer(i) => Value::si(f64::from(*i)),
        ParameterValue::Boolean(b) => Value::Boolean(*b),
        ParameterValue::String(s) => Value::Text(s.clone()),
    }
}

/// Reads `dist/<fmu>.<set>.ssv`.
pub fn read_parameter_set(dist: &Path, fmu: &str, set: &str) -> Result<Vec<(String, ParameterValue)>, Error> {
    let path = dist.join(format!("{fmu}.{set}.ssv"));
    let text = std::fs::read_to_string(&path).map_err(|e| Error::io(&path, e))?;
    ParameterSet::parse(&text, &path.display().to_string()).and_then(|s| s.values()).map_err(Error::Invalid)
}

impl Setup {
    /// Loads every component's FMU from `dist` and, for each component
    /// that offers parameter sets, the set named in `sets` (component, set)
    /// or its default.
    pub fn load(spec: SystemSpec, dist: &Path, sets: &[(&str, &str)]) -> Result<Setup, Error> {
        for (c, _) in sets {
            if spec.component(c).is_none() {
                return Err(Error::Invalid(format!("{} has no component `{c}`", spec.name)));
            }
        }
        let mut fmus = Vec::new();
        let mut chosen = Vec::new();
        for c in &spec.components {
            fmus.push(Fmu::load(&dist.join(format!("{}.fmu", c.fmu)))?);
            let wanted = sets.iter().find(|(n, _)| *n == c.name).map(|(_, s)| *s);
            chosen.push(match spec.parameter_set(&c.name, wanted)? {
                Some(set) => Some((set.to_owned(), read_parameter_set(dist, &c.fmu, set)?)),
                None => None,
            });
        }
        let step_size = spec.step_size;
        Ok(Setup { spec, dist: dist.to_owned(), fmus, sets: chosen, step_size })
    }

    /// (file name, sha256) of every FMU of the system, in the
    /// declaration's order: the identity a sweep's journal records. A file
    /// that cannot be read gives its error as the digest, which never
    /// matches a recorded one.
    pub fn fmu_digests(&self) -> Vec<(String, String)> {
        self.fmus
            .iter()
            .map(|f| {
                let name = f.path.file_name().map_or_else(|| f.path.display().to_string(), |n| n.to_string_lossy().into_owned());
                (name, crate::sweep::sha256_of(&f.path).unwrap_or_else(|e| format!("unreadable ({e})")))
            })
            .collect()
    }

    /// The FMU of a component.
    pub fn fmu(&self, component: &str) -> Result<&Fmu, Error> {
        let i = self
            .spec
            .components
            .iter()
            .position(|c| c.name == component)
            .ok_or_else(|| system_spec::Error::NoComponent { component: component.to_owned() })?;
        Ok(&self.fmus[i])
    }

    /// The variable `instance.variable` of the system with its component's
    /// model description, or an error that names what is wrong: not a path,
    /// no such component, no such variable (with a suggestion).
    pub fn variable(&self, path: &str) -> Result<(&ModelDescription, &ScalarVariable), Error> {
        let (inst, var) = path.split_once('.').ok_or_else(|| Error::Invalid(format!("`{path}` must be instance.variable (plant.b_v)")))?;
        let md = &self
            .fmu(inst)
            .map_err(|_| {
                let names: Vec<&str> = self.spec.components.iter().map(|c| c.name.as_str()).collect();
                Error::Invalid(format!("`{path}`: the system has no component `{inst}` ({})", names.join(", ")))
            })?
            .md;
        let v = md
            .variable(var)
            .ok_or_else(|| Error::Invalid(format!("`{path}`: {inst} has no variable `{var}`{}", crate::system::did_you_mean(md, var))))?;
        Ok((md, v))
    }

    /// [`Setup::variable`], refused unless it is a parameter: what a sweep
    /// or a fit may set.
    pub fn parameter(&self, path: &str) -> Result<(&ModelDescription, &ScalarVariable), Error> {
        let (md, v) = self.variable(path)?;
        if v.causality != "parameter" {
            return Err(Error::Invalid(format!("`{path}` is a {} {}, not a parameter", v.variability, v.causality)));
        }
        Ok((md, v))
    }

    /// The item of enumeration `path` that variant `key` selects, by name
    /// (the variant may give it by name or by code); `None` if the variant
    /// leaves it alone.
    pub fn variant_item(&self, key: &str, path: &str) -> Result<Option<String>, Error> {
        let (md, v) = self.variable(path)?;
        let Some((_, value)) = self.spec.variant(key)?.parameters.iter().find(|(p, _)| p == path) else {
            return Ok(None);
        };
        let item = match value {
            system_spec::Value::Text(t) => md.items(v).and_then(|items| items.iter().find(|i| i.name == *t)),
            system_spec::Value::Number(x) => md.item_of(v, *x as i32).filter(|_| x.fract() == 0.0),
            system_spec::Value::Boolean(_) => None,
        };
        item.map(|i| Some(i.name.clone()))
            .ok_or_else(|| Error::Invalid(format!("variant `{key}`: {path} = {value:?} is not one of its items")))
    }

    /// (name, description) of every parameter set the system's components
    /// offer, as their .ssv files describe them.
    pub fn set_descriptions(&self) -> Result<Vec<(String, String)>, Error> {
        let mut out: Vec<(String, String)> = Vec::new();
        for c in &self.spec.components {
            for set in &c.parameter_sets {
                if out.iter().any(|(n, _)| n == set) {
                    continue;
                }
                let path = self.dist.join(format!("{}.{set}.ssv", c.fmu));
                let text = std::fs::read_to_string(&path).map_err(|e| Error::io(&path, e))?;
                let parsed = ParameterSet::parse(&text, &path.display().to_string()).map_err(Error::Invalid)?;
                out.push((set.clone(), parsed.description.unwrap_or_default()));
            }
        }
        Ok(out)
    }

    /// The parameter set chosen for a component: (name, values).
    pub fn set(&self, component: &str) -> Option<&(String, Vec<(String, ParameterValue)>)> {
        let i = self.spec.components.iter().position(|c| c.name == component)?;
        self.sets[i].as_ref()
    }

    /// One component alone, with its chosen parameter set applied, for an
    /// open-loop experiment on one FMU (an identification step, a static
    /// characteristic): the caller drives its inputs and logs its outputs.
    pub fn alone(&self, component: &str) -> Result<System, Error> {
        let fmu = self.fmu(component)?;
        let mut sys = System::new();
        sys.add(component, fmu)?;
        for (name, v) in self.set(component).iter().flat_map(|(_, values)| values) {
            sys.set(&format!("{component}.{name}"), &value_of_ssv(v))?;
        }
        Ok(sys)
    }

    /// A run of `experiment` to be configured further (see [`Run`]).
    pub fn run(&self, experiment: &str) -> Result<Run<'_>, Error> {
        let e = self.spec.experiment(experiment)?;
        Ok(Run {
            setup: self,
            stop_time: e.stop_time,
            experiment: e,
            variant: None,
            overrides: Vec::new(),
            shapes: Vec::new(),
            custom: Vec::new(),
            logs: Vec::new(),
            log_every: 1,
        })
    }
}

/// One run of an experiment.
pub struct Run<'a> {
    setup: &'a Setup,
    experiment: &'a ExperimentSpec,
    variant: Option<&'a VariantSpec>,
    overrides: Vec<(String, Value)>,
    shapes: Vec<(String, Shape)>,
    custom: Vec<(String, Arc<dyn Signal>)>,
    logs: Vec<(String, String)>,
    stop_time: f64,
    log_every: usize,
}

impl<'a> Run<'a> {
    /// Applies a declared variant (for example a controller mode).
    pub fn variant(mut self, key: &str) -> Result<Run<'a>, Error> {
        self.variant = Some(self.setup.spec.variant(key)?);
        Ok(self)
    }

    /// Sets `instance.variable` (SI) on top of the set, the experiment and
    /// the variant.
    pub fn set(mut self, path: &str, value: f64) -> Run<'a> {
        self.overrides.push((path.to_owned(), Value::si(value)));
        self
    }

    /// Sets a value of any type on top of everything else.
    pub fn set_value(mut self, path: &str, value: Value) -> Run<'a> {
        self.overrides.push((path.to_owned(), value));
        self
    }

    /// Replaces the experiment's shape of a signal.
    pub fn shape(mut self, signal: &str, shape: Shape) -> Run<'a> {
        self.shapes.push((signal.to_owned(), shape));
        self
    }

    /// Drives a declared signal's inputs by any signal instead of its
    /// shape (one a declaration cannot express, such as a pulse).
    pub fn signal(mut self, name: &str, signal: Arc<dyn Signal>) -> Run<'a> {
        self.custom.push((name.to_owned(), signal));
        self
    }

    /// The shape a signal has in this run.
    pub fn shape_of(&self, signal: &str) -> Option<&Shape> {
        self.shapes
            .iter()
            .rev()
            .find(|(n, _)| n == signal)
            .or_else(|| self.experiment.signals.iter().find(|(n, _)| n == signal))
            .map(|(_, s)| s)
    }

    /// Logs `instance.variable`, or a declared signal by its name, under `label`.
    pub fn log(mut self, what: &str, label: &str) -> Run<'a> {
        self.logs.push((what.to_owned(), label.to_owned()));
        self
    }

    pub fn stop_time(mut self, t: f64) -> Run<'a> {
        self.stop_time = t;
        self
    }

    /// Logs only every n-th communication point (and the first).
    pub fn log_every(mut self, n: usize) -> Run<'a> {
        self.log_every = n.max(1);
        self
    }

    /// The system, wired and parameterised, ready to run.
    pub fn build(&self) -> Result<(System, f64), Error> {
        let s = self.setup;
        let mut sys = System::new();
        for (c, fmu) in s.spec.components.iter().zip(&s.fmus) {
            sys.add(&c.name, fmu)?;
        }
        for (c, set) in s.spec.components.iter().zip(&s.sets) {
            for (name, v) in set.iter().flat_map(|(_, values)| values) {
                sys.set(&format!("{}.{name}", c.name), &value_of_ssv(v))?;
            }
        }
        for (path, v) in &self.experiment.parameters {
            sys.set(path, &value_of(v))?;
        }
        for (path, v) in self.variant.iter().flat_map(|v| &v.parameters) {
            sys.set(path, &value_of(v))?;
        }
        for (path, v) in &self.overrides {
            sys.set(path, v)?;
        }
        if let Some((n, _)) = self.custom.iter().find(|(n, _)| !s.spec.signals.iter().any(|g| g.name == *n)) {
            return Err(Error::Invalid(format!("{} declares no signal `{n}`", s.spec.name)));
        }
        let mut built: Vec<(String, Arc<dyn Signal>)> = Vec::new();
        let dist = s.dist.clone();
        let resolve = move |file: &str| std::fs::read_to_string(dist.join(file)).map_err(|e| format!("{file}: {e}"));
        for sig in &s.spec.signals {
            let w: Arc<dyn Signal> = match self.custom.iter().rev().find(|(n, _)| *n == sig.name) {
                Some((_, w)) => Arc::clone(w),
                None => Arc::new(
                    self.shape_of(&sig.name)
                        .ok_or_else(|| Error::Invalid(format!("no shape for signal `{}`", sig.name)))?
                        .build(&resolve)
                        .map_err(Error::Invalid)?,
                ),
            };
            sys.drive(&sig.value, Arc::clone(&w), Order::Value)?;
            if let Some(d) = &sig.derivative {
                sys.drive(d, Arc::clone(&w), Order::Derivative)?;
            }
            if let Some(d) = &sig.second_derivative {
                sys.drive(d, Arc::clone(&w), Order::SecondDerivative)?;
            }
            built.push((sig.name.clone(), w));
        }
        for c in &s.spec.connections {
            sys.connect(&c.from, &c.to)?;
        }
        for (what, label) in &self.logs {
            match built.iter().find(|(n, _)| n == what) {
                Some((_, w)) => {
                    // A signal is in the unit of the input its value drives.
                    let driven = s.spec.signals.iter().find(|g| &g.name == what).map(|g| g.value.as_str()).unwrap_or("");
                    let unit = sys.unit_of(driven).unwrap_or_default();
                    sys.log_signal(Arc::clone(w), label, &unit)
                }
                None => sys.log(what, label)?,
            }
        }
        Ok((sys, self.stop_time))
    }

    /// Runs from 0 to the stop time at the system's step size.
    pub fn execute(&self) -> Result<Trace, Error> {
        let (sys, stop) = self.build()?;
        sys.run_logging_every(0.0, stop, self.setup.step_size, self.log_every)
    }
}
