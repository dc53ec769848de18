//! A sweep's evaluator for any declared system: at each point, every chosen
//! variant runs every chosen experiment with the point's parameters set,
//! and the error of each declared tracking pair (a true-state output
//! against its reference, `[[tracking]]` in the declaration) is measured:
//! its RMS and its largest magnitude over the whole run. A system whose
//! paper asks for other figures (the Meller suite's Bode points) brings its
//! own [`Evaluator`].

use crate::Error;
use crate::metrics;
use crate::setup::Setup;
use crate::sweep::Evaluator;

pub struct Tracking<'a> {
    pub setup: &'a Setup,
    /// Keys of the declaration's variants (empty: the system as declared).
    pub variants: Vec<String>,
    /// Names of the declaration's experiments.
    pub experiments: Vec<String>,
}

impl<'a> Tracking<'a> {
    /// Checks the names against the declaration, which must declare what
    /// to track. Empty lists mean every variant and every experiment.
    pub fn new(setup: &'a Setup, variants: &[String], experiments: &[String]) -> Result<Tracking<'a>, Error> {
        let spec = &setup.spec;
        if spec.tracking.is_empty() {
            return Err(Error::Invalid(format!("{} declares nothing to track ([[tracking]]): nothing to measure", spec.name)));
        }
        for v in variants {
            spec.variant(v).map_err(|e| Error::Invalid(format!("--variants {v}: {e}")))?;
        }
        for e in experiments {
            spec.experiment(e).map_err(|x| Error::Invalid(format!("--experiments {e}: {x}")))?;
        }
        let variants = if variants.is_empty() { spec.variants.iter().map(|v| v.key.clone()).collect() } else { variants.to_vec() };
        let experiments =
            if experiments.is_empty() { spec.experiments.iter().map(|e| e.name.clone()).collect() } else { experiments.to_vec() };
        Ok(Tracking { setup, variants, experiments })
    }

    /// The runs of a point, in the table's order: (variant or None, experiment).
    fn runs(&self) -> Vec<(Option<&str>, &str)> {
        let variants: Vec<Option<&str>> =
            if self.variants.is_empty() { vec![None] } else { self.variants.iter().map(|v| Some(v.as_str())).collect() };
        variants.into_iter().flat_map(|v| self.experiments.iter().map(move |e| (v, e.as_str()))).collect()
    }

    fn unit_of(&self, path: &str) -> String {
        self.setup.variable(path).ok().and_then(|(_, v)| v.unit().map(str::to_owned)).unwrap_or_default()
    }
}

impl Evaluator for Tracking<'_> {
    fn fmus(&self) -> Vec<(String, String)> {
        self.setup.fmu_digests()
    }

    fn outputs(&self) -> Vec<(String, String)> {
        let mut out = Vec::new();
        for (v, e) in self.runs() {
            let run = v.map_or(e.to_owned(), |v| format!("{v}.{e}"));
            for t in &self.setup.spec.tracking {
                let unit = self.unit_of(&t.output);
                out.push((format!("{run}.{}_rms", t.name), unit.clone()));
                out.push((format!("{run}.{}_max", t.name), unit));
            }
        }
        out
    }

    fn evaluate(&self, parameters: &[(String, f64)]) -> Result<Vec<f64>, Error> {
        let mut out = Vec::new();
        for (v, e) in self.runs() {
            let mut run = self.setup.run(e)?;
            if let Some(v) = v {
                run = run.variant(v)?;
            }
            for (path, x) in parameters {
                run = run.set(path, *x);
            }
            for t in &self.setup.spec.tracking {
                run = run.log(&t.output, &format!("{}:out", t.name)).log(&t.reference, &format!("{}:ref", t.name));
            }
            let what = v.map_or(e.to_owned(), |v| format!("{v} {e}"));
            let trace = run.execute().map_err(|x| x.within(what))?;
            for t in &self.setup.spec.tracking {
                let y = trace.column(&format!("{}:out", t.name));
                let r = trace.column(&format!("{}:ref", t.name));
                let err: Vec<f64> = y.iter().zip(r).map(|(y, r)| y - r).collect();
                out.push(metrics::rms_from(&trace.time, &err, 0.0));
                out.push(metrics::max_abs_from(&trace.time, &err, 0.0));
            }
        }
        Ok(out)
    }

    fn describe(&self) -> String {
        let sets: Vec<String> =
            self.setup.spec.components.iter().filter_map(|c| self.setup.set(&c.name).map(|(n, _)| format!("{}={n}", c.name))).collect();
        format!(
            "{}, sets [{}], variants [{}], experiments [{}], tracking [{}]",
            self.setup.spec.name,
            sets.join(","),
            self.variants.join(","),
            self.experiments.join(","),
            self.setup.spec.tracking.iter().map(|t| format!("{} = {} - {}", t.name, t.output, t.reference)).collect::<Vec<_>>().join(", ")
        )
    }

    fn parameter_unit(&self, path: &str) -> Result<String, Error> {
        let (_, v) = self.setup.parameter(path)?;
        Ok(v.unit().unwrap_or("").to_owned())
    }

    fn to_si(&self, path: &str, value: f64, unit: &str) -> Result<f64, Error> {
        let (md, v) = self.setup.parameter(path)?;
        md.to_si(v, value, unit).map_err(Error::Invalid)
    }
}
