//! ReferenceSignals as an FMI model: at every communication point each
//! channel outputs its signal's value and derivatives (signals crate). The
//! outputs after fmi2DoStep(t, h) are those at t + h; during and right
//! after initialization, those at the start time.

use crate::variables::*;
use fmi2_slave::{Experiment, Model, ModelError, ModelInfo, Restored, SnapshotError, StateReader, StateWriter, Values};
use signals::{Signal, Waveform};
use std::path::{Path, PathBuf};

pub static INFO: ModelInfo = ModelInfo {
    default_stop_time: 20.0,
    ..ModelInfo::new(
        "ReferenceSignals",
        "Four reference signals (constant, step, smooth step, ramp, sine, chirp or table), each with its first and \
         second derivative, for masters without a signal generator",
        &VARIABLES,
        UNITS,
    )
};

#[derive(Debug, Default)]
pub struct Reference {
    channels: [Waveform; CHANNELS],
    resources: Option<PathBuf>,
}

fn table_text(resources: Option<&Path>, file: &str) -> Result<String, String> {
    let path = Path::new(file);
    let path = match (path.is_absolute(), resources) {
        (true, _) | (false, None) => path.to_path_buf(),
        (false, Some(dir)) => dir.join(path),
    };
    std::fs::read_to_string(&path).map_err(|e| format!("cannot read the table {}: {e}", path.display()))
}

impl Reference {
    /// The channels from the parameters; the first bad one is named.
    fn build(&self, v: &Values) -> Result<[Waveform; CHANNELS], ModelError> {
        let mut out: [Waveform; CHANNELS] = Default::default();
        for (k, slot) in out.iter_mut().enumerate() {
            let real = |name: &str| {
                let offset = [OFFSET, AMPLITUDE, T0, TAU, FREQUENCY, PHASE, F1, DURATION]
                    .into_iter()
                    .find(|&o| base_name(o) == name)
                    .expect("a channel parameter");
                v.real(vr(k, offset))
            };
            let kind = v.integer(vr(k, KIND));
            let table = || table_text(self.resources.as_deref(), v.string(vr(k, TABLE)));
            *slot = Waveform::from_channel(kind, real, table)
                .map_err(|e| ModelError::Error(format!("channel {} (kind{} = {kind}): {e}", k + 1, k + 1)))?;
        }
        Ok(out)
    }

    fn write(&self, v: &mut Values, t: f64) {
        for (k, w) in self.channels.iter().enumerate() {
            v.set_real(vr(k, Y), w.value(t));
            v.set_real(vr(k, Y_DER), w.derivative(t));
            v.set_real(vr(k, Y_DER2), w.second_derivative(t));
        }
    }
}

impl Model for Reference {
    fn info(_: Option<&Path>) -> Result<&'static ModelInfo, String> {
        Ok(&INFO)
    }
    fn new(_: &'static ModelInfo, resources: Option<&Path>) -> Self {
        Reference { channels: Default::default(), resources: resources.map(Path::to_path_buf) }
    }
    fn validate(&self, v: &Values) -> Result<(), ModelError> {
        self.build(v).map(|_| ())
    }
    fn update_initial(&mut self, v: &mut Values, time: f64) {
        if let Ok(c) = self.build(v) {
            self.channels = c;
            self.write(v, time);
        }
    }
    fn initialize(&mut self, v: &mut Values, e: &Experiment) -> Result<(), ModelError> {
        self.channels = self.build(v)?;
        self.write(v, e.start_time);
        Ok(())
    }
    fn do_step(&mut self, v: &mut Values, t: f64, h: f64) -> Result<(), ModelError> {
        self.write(v, t + h);
        Ok(())
    }
    fn save(&self, _: &mut StateWriter<'_>) {}
    fn restore(&mut self, _: &mut StateReader<'_>, v: &Values, restored: Restored) -> Result<(), SnapshotError> {
        if !restored.initialized {
            return Ok(()); // initialization builds the channels
        }
        self.channels = self.build(v).map_err(|e| {
            SnapshotError::Rejected(match e {
                ModelError::Error(m) | ModelError::Discard(m) | ModelError::Warning(m) => m,
            })
        })?;
        Ok(())
    }
}
