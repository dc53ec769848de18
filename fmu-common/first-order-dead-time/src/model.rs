//! FirstOrderDeadTime as an FMI model: the block of `fopdt` made at
//! initialization (its input history allocated then), one exact step per
//! doStep, the history in the FMU state.

use crate::fopdt::{Fopdt, Gains};
use crate::variables::*;
use fmi2_slave::{Experiment, Model, ModelError, ModelInfo, Restored, SnapshotError, StateReader, StateWriter, Values};
use std::collections::VecDeque;
use std::path::Path;

pub static INFO: ModelInfo = ModelInfo {
    ..ModelInfo::new(
        "FirstOrderDeadTime",
        "First-order lag with dead time around an operating point, y = y0 + k exp(-T0 s)/(T s + 1) (u - u0), \
         exact for inputs held over communication steps",
        &VARIABLES,
        UNITS,
    )
};

fn gains(v: &Values) -> Gains {
    Gains { k: v.real(K), t: v.real(T), t0: v.real(T0), u0: v.real(U0), y0: v.real(Y0) }
}

fn capacity(v: &Values) -> usize {
    // Range-checked by the layer: 1 ..= 1e6.
    v.integer(HISTORY_SIZE).max(1) as usize
}

#[derive(Clone, Debug, Default, PartialEq)]
pub struct Block {
    /// Made when initialization ends (or a state is restored).
    fopdt: Option<Fopdt>,
}

impl Model for Block {
    fn info(_: Option<&Path>) -> Result<&'static ModelInfo, String> {
        Ok(&INFO)
    }

    fn new(_: &'static ModelInfo, _: Option<&Path>) -> Self {
        Block::default()
    }

    fn validate(&self, _v: &Values) -> Result<(), ModelError> {
        // Every value inside the declared ranges makes a valid block.
        Ok(())
    }

    fn update_initial(&mut self, v: &mut Values, _time: f64) {
        v.set_real(Y, v.real(Y0));
    }

    fn initialize(&mut self, v: &mut Values, _experiment: &Experiment) -> Result<(), ModelError> {
        let f = Fopdt::at_rest(gains(v), capacity(v));
        v.set_real(Y, f.y());
        self.fopdt = Some(f);
        Ok(())
    }

    fn do_step(&mut self, v: &mut Values, t: f64, h: f64) -> Result<(), ModelError> {
        let Some(f) = &mut self.fopdt else {
            return Err(ModelError::Error("block stepped before initialization".into()));
        };
        f.step(t, h, v.real(U)).map_err(|e| {
            ModelError::Discard(format!(
                "the input changed more than history_size = {} times within the dead time T0 = {} s; raise \
                 history_size or change the input less often",
                e.capacity,
                v.real(T0)
            ))
        })?;
        v.set_real(Y, f.y());
        Ok(())
    }

    fn save(&self, w: &mut StateWriter<'_>) {
        match &self.fopdt {
            None => w.bool(false),
            Some(f) => {
                w.bool(true);
                w.f64(f.x);
                w.f64(f.active);
                w.f64(f.latest);
                w.u32(f.pending.len() as u32);
                for &(t, u) in &f.pending {
                    w.f64(t);
                    w.f64(u);
                }
            }
        }
    }

    /// The pending input changes are inputs the layer range-checked and the
    /// instance's own finite times: only the block's state is audited, in
    /// the same time whatever the dead time holds.
    fn audit(&self, w: &mut StateWriter<'_>) {
        if let Some(f) = &self.fopdt {
            w.f64(f.x);
            w.f64(f.active);
            w.f64(f.latest);
        }
    }

    fn restore(&mut self, r: &mut StateReader<'_>, v: &Values, restored: Restored) -> Result<(), SnapshotError> {
        if !r.bool()? {
            self.fopdt = None;
            return if restored.initialized {
                Err(SnapshotError::Rejected("a state after initialization holds no block".into()))
            } else {
                Ok(())
            };
        }
        let (x, active, latest) = (r.f64()?, r.f64()?, r.f64()?);
        let n = r.u32()? as usize;
        let cap = capacity(v);
        if n > cap {
            return Err(SnapshotError::Rejected(format!("{n} pending input changes exceed history_size = {cap}")));
        }
        let mut pending = VecDeque::with_capacity(cap);
        for _ in 0..n {
            pending.push_back((r.f64()?, r.f64()?));
        }
        if !restored.initialized {
            self.fopdt = None; // initialization makes the block again
            return Ok(());
        }
        for (name, value) in [("x", x), ("active input", active), ("latest input", latest)] {
            if !value.is_finite() {
                return Err(SnapshotError::Rejected(format!("{name} = {value} is not a finite number")));
            }
        }
        let slack = 1e-9 * restored.time.abs().max(1.0);
        let mut previous = f64::NEG_INFINITY;
        for (i, &(t, u)) in pending.iter().enumerate() {
            if !(t.is_finite() && u.is_finite() && t >= previous && t <= restored.time + slack) {
                return Err(SnapshotError::Rejected(format!(
                    "pending input change {i} (t = {t}, u = {u}) is not finite, out of order or after the instance time {}",
                    restored.time
                )));
            }
            previous = t;
        }
        self.fopdt = Some(Fopdt { g: gains(v), x, active, latest, pending, capacity: cap });
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const EXP: Experiment = Experiment { start_time: 0.0, stop_time: None, tolerance: None };

    #[test]
    fn declaration_follows_the_rules() {
        fmi2_slave::variables::check_declaration(&VARIABLES, UNITS).unwrap();
    }

    #[test]
    fn a_restored_state_continues_the_run_and_a_bad_one_is_refused() {
        let mut v = Values::at_start(&VARIABLES);
        let mut b = Block::default();
        b.initialize(&mut v, &EXP).unwrap();
        let mut t = 0.0;
        for k in 0..50 {
            v.set_real(U, (k % 7) as f64);
            b.do_step(&mut v, t, 1e-2).unwrap();
            t += 1e-2;
        }
        let mut buf = Vec::new();
        b.save(&mut StateWriter::new(&mut buf));
        let restored = Restored { time: t, initialized: true };
        let mut c = Block::default();
        c.restore(&mut StateReader::new(&buf), &v, restored).unwrap();
        assert_eq!(c, b);
        let (mut vb, mut vc) = (v.clone(), v.clone());
        for k in 0..100 {
            vb.set_real(U, k as f64);
            vc.set_real(U, k as f64);
            b.do_step(&mut vb, t + k as f64 * 1e-2, 1e-2).unwrap();
            c.do_step(&mut vc, t + k as f64 * 1e-2, 1e-2).unwrap();
            assert_eq!(vb.real(Y).to_bits(), vc.real(Y).to_bits());
        }
        // A pending change in the future of the state is refused by index.
        let e = Block::default().restore(&mut StateReader::new(&buf), &v, Restored { time: 0.0, initialized: true }).unwrap_err();
        assert!(e.to_string().contains("pending input change 0"), "{e}");
        // More pending changes than the history holds.
        let mut small = v.clone();
        small.set_integer(HISTORY_SIZE, 2);
        let e = Block::default().restore(&mut StateReader::new(&buf), &small, restored).unwrap_err();
        assert!(e.to_string().contains("exceed history_size = 2"), "{e}");
    }

    #[test]
    fn a_full_history_is_a_discard_that_names_history_size() {
        let mut v = Values::at_start(&VARIABLES);
        v.set_integer(HISTORY_SIZE, 4);
        let mut b = Block::default();
        b.initialize(&mut v, &EXP).unwrap();
        let mut t = 0.0;
        let mut last = Ok(());
        for k in 0..10 {
            v.set_real(U, k as f64);
            last = b.do_step(&mut v, t, 1e-3);
            if last.is_err() {
                break;
            }
            t += 1e-3;
        }
        let Err(ModelError::Discard(m)) = last else { panic!("{last:?}") };
        assert!(m.contains("history_size = 4"), "{m}");
    }
}
