//! The deserialization fuzzer: serialized states of an instance in every
//! machine state, mutated (bit flips, bytes, numbers written over the
//! payload, the machine state byte, truncation, extension), mostly
//! resealed (length field and CRC recomputed, so the payload's checks are
//! what is tested), restored, and stepped from. A restored state must
//! never lead to fmi2Fatal, a hang, or a non-finite value with fmi2OK.

use crate::error::Error;
use crate::subject::Subject;
use crate::values;
use crate::watch::Watch;
use fastrand::Rng;
use fmi2_host::ffi::raw::{Array, SimpleCall, StateHandle, Target};
use fmi2_schema::model_description::Type;

/// Header of the layer's state format: magic (8), version (2), GUID
/// length (2), GUID, payload length (4); the CRC-32 is the last 4 bytes.
fn payload_start(data: &[u8]) -> Option<usize> {
    let glen = u16::from_le_bytes(data.get(10..12)?.try_into().ok()?) as usize;
    let start = 12 + glen + 4;
    (start + 4 <= data.len()).then_some(start)
}

/// Serialized states of one instance: instantiated, in initialization,
/// after steps with random inputs, terminated.
pub fn bases(s: &Subject, rng: &mut Rng) -> Result<Vec<Vec<u8>>, Error> {
    let mut inst = s.instance()?;
    let mut out = Vec::new();
    let live = Target::Live;
    let mut take = |inst: &mut fmi2_host::ffi::raw::RawInstance<'_>| -> Result<(), Error> {
        let mut h = StateHandle(0);
        if inst.get_state(live, Some(&mut h)) != 0 {
            return Err(Error::Invalid(format!("{}: fmi2GetFMUstate failed: {:?}", s.name, inst.take_log())));
        }
        let (_, size) = inst.state_size(live, h, true);
        let mut buf = vec![0u8; size];
        let st = inst.serialize(live, h, Some(&mut buf));
        inst.free_state(live, Some(&mut h));
        if st != 0 {
            return Err(Error::Invalid(format!("{}: fmi2SerializeFMUstate failed: {:?}", s.name, inst.take_log())));
        }
        out.push(buf);
        Ok(())
    };
    take(&mut inst)?;
    inst.setup_experiment(live, None, 0.0, None);
    inst.simple(live, SimpleCall::EnterInitializationMode);
    take(&mut inst)?;
    if inst.simple(live, SimpleCall::ExitInitializationMode) != 0 {
        return Err(Error::Invalid(format!("{}: fmi2ExitInitializationMode failed: {:?}", s.name, inst.take_log())));
    }
    let inputs: Vec<_> = s.of_kind(Type::Real).filter(|v| v.causality == "input").cloned().collect();
    let mut t = 0.0;
    for k in 0..20 {
        let vals: Vec<f64> = inputs.iter().map(|v| values::inside(rng, v)).collect();
        let vrs: Vec<u32> = inputs.iter().map(|v| v.vr).collect();
        inst.set_real(live, Array::Of(&vrs), Array::Of(&vals));
        if inst.do_step(live, t, s.step) > 1 {
            break;
        }
        t += s.step;
        if k % 10 == 9 {
            take(&mut inst)?;
        }
    }
    inst.simple(live, SimpleCall::Terminate);
    take(&mut inst)?;
    Ok(out)
}

fn mutate(rng: &mut Rng, data: &mut Vec<u8>) {
    let start = payload_start(data).unwrap_or(0);
    for _ in 0..rng.usize(1..=4) {
        let len = data.len();
        if len <= start + 4 {
            break;
        }
        let at = rng.usize(start..len - 4);
        match rng.u8(..9) {
            0 => data[rng.usize(..len)] ^= 1 << rng.u8(..8),
            1 => data[at] ^= 1 << rng.u8(..8),
            2 => data[at] = rng.u8(..),
            3 | 4 => {
                let x = if rng.bool() { values::special(rng) } else { values::wild(rng) };
                let end = (at + 8).min(len - 4);
                data[at..end].copy_from_slice(&x.to_le_bytes()[..end - at]);
            }
            5 => data[start] = rng.u8(..12), // the machine state
            6 => data.truncate(rng.usize(start..len)),
            7 => {
                let extra: Vec<u8> = (0..rng.usize(1..16)).map(|_| rng.u8(..)).collect();
                let at = len - 4;
                data.splice(at..at, extra);
            }
            _ => {
                let x = [0u32, 1, u32::MAX, 0x8000_0000, rng.u32(..)][rng.usize(..5)];
                let end = (at + 4).min(len - 4);
                data[at..end].copy_from_slice(&x.to_le_bytes()[..end - at]);
            }
        }
    }
    // Reseal: mostly the length field and the CRC are made to agree again.
    if rng.u8(..10) < 9 && start >= 4 && data.len() >= start + 4 {
        let payload = (data.len() - start - 4) as u32;
        data[start - 4..start].copy_from_slice(&payload.to_le_bytes());
        let n = data.len() - 4;
        let crc = crc32fast::hash(&data[..n]);
        data[n..].copy_from_slice(&crc.to_le_bytes());
    }
}

/// One case: a mutated state restored into a fresh instance, then up to 20
/// steps from it.
pub fn run(s: &Subject, w: &mut Watch, rng: &mut Rng, bases: &[Vec<u8>]) {
    let Ok(mut inst) = s.instance() else {
        w.find("instantiate", format!("{}: fmi2Instantiate failed", s.name));
        return;
    };
    let live = Target::Live;
    let mut data = bases[rng.usize(..bases.len())].clone();
    mutate(rng, &mut data);
    let mut h = StateHandle(0);
    let st =
        w.call("fmi2DeSerializeFMUstate", || format!("{} bytes", data.len()), || inst.deserialize(live, Array::Of(&data), Some(&mut h)));
    if st > 1 {
        w.count("states: refused by fmi2DeSerializeFMUstate");
        return;
    }
    let st = w.call("fmi2SetFMUstate", String::new, || inst.set_state(live, h));
    if st > 1 {
        w.count("states: refused by fmi2SetFMUstate");
        inst.free_state(live, Some(&mut h));
        return;
    }
    w.count("states: restored");
    let reals: Vec<u32> = s.of_kind(Type::Real).map(|v| v.vr).collect();
    let mut out = vec![0.0; reals.len()];
    check_reals(s, w, &mut inst, &reals, &mut out, "after the restore");
    let (st, mut t) = w.timed("fmi2GetRealStatus", String::new, || inst.last_successful_time(live), |(s, _)| *s);
    if st != 0 {
        inst.free_state(live, Some(&mut h));
        return;
    }
    w.count("states: restored in stepComplete");
    for _ in 0..20 {
        let st = w.call("fmi2DoStep", || format!("t {t}, h {}", s.step), || inst.do_step(live, t, s.step));
        if st > 1 {
            w.count("states: a later step refused");
            break;
        }
        t += s.step;
        check_reals(s, w, &mut inst, &reals, &mut out, "after a step");
    }
    inst.free_state(live, Some(&mut h));
}

/// Reads every Real; with fmi2OK each must be finite.
pub fn check_reals(s: &Subject, w: &mut Watch, inst: &mut fmi2_host::ffi::raw::RawInstance<'_>, vrs: &[u32], out: &mut [f64], when: &str) {
    let st = w.call("fmi2GetReal", String::new, || inst.get_real(Target::Live, Array::Of(vrs), Some(out)));
    if st == 0 {
        for (x, vr) in out.iter().zip(vrs) {
            if !x.is_finite() {
                let name = s.vars.iter().find(|v| v.vr == *vr && v.kind == Type::Real).map_or("?", |v| v.name.as_str());
                w.find("NaN with OK", format!("fmi2GetReal returned `{name}` = {x} with fmi2OK {when}"));
            }
        }
    }
}
