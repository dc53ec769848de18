"""Sensor noise on the three plants (`sensor_noise`, `noise_seed`, and a
standard deviation and resolution per sensor), through the packaged FMUs in
fmpy, open loop: the noise never feeds back, so a run with it and a run
without it share the true state, and their measured outputs differ by the
noise alone.

- off by default: the measured outputs are what they were;
- on: the true-state outputs do not change by a bit; the measured ones
  differ by noise of the declared standard deviation, rounded to the
  declared resolution;
- deterministic: the same seed gives the same numbers for any step split
  (the noise is keyed on the communication point's time) and after an FMU
  state is restored; another seed gives other numbers."""
import math

import numpy as np
import pytest

from packages import packaged, set_by_name

PLANTS = {
    # plant: (inputs held, the measured output with its sensor's parameters, a true-state output)
    "HydraulicMuscleArm": ({"u_v": 0.2}, "p_m", "sd_p_m", "res_p_m", "theta"),
    "PneumaticMusclePair": ({"u": 4.95}, "phi_m", "sd_phi_m", "res_phi_m", "phi"),
    "PneumaticRobotArm": ({"u1": 0.3, "u3": -0.2}, "tau1", "sd_tau", "res_tau", "q1"),
}


def run(pkg, steps, parameters, inputs, outputs, snapshot_at=None):
    fmu = pkg.slave("noise")
    fmu.setupExperiment(startTime=0.0)
    set_by_name(fmu, pkg, parameters)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    vrs = [pkg.vr[o] for o in outputs]
    t, rows, state = 0.0, [], None
    for h in steps:
        fmu.setReal([pkg.vr[k] for k in inputs], list(inputs.values()))
        fmu.doStep(t, h)
        t += h
        rows.append((round(t, 9), *fmu.getReal(vrs)))
        if snapshot_at is not None and state is None and t >= snapshot_at - 1e-12:
            state = fmu.getFMUstate()
    replay = []
    if state is not None:
        fmu.setFMUstate(state)
        t = rows[next(i for i, r in enumerate(rows) if r[0] >= snapshot_at - 1e-12)][0]
        for h in steps[len([r for r in rows if r[0] <= t + 1e-12]):]:
            fmu.setReal([pkg.vr[k] for k in inputs], list(inputs.values()))
            fmu.doStep(t, h)
            t += h
            replay.append((round(t, 9), *fmu.getReal(vrs)))
        fmu.freeFMUstate(state)
    fmu.terminate()
    fmu.freeInstance()
    return np.array(rows), np.array(replay)


@pytest.mark.parametrize("model", sorted(PLANTS))
def test_noise_of_the_declared_size_on_the_measured_output_only(model, tmp_path_factory):
    pkg = packaged(model, tmp_path_factory)
    inputs, measured, sd_name, res_name, truth = PLANTS[model]
    assert pkg.variables["sensor_noise"].start in ("false", "0", False)
    steps = [1e-3] * 3000
    quiet, _ = run(pkg, steps, {sd_name: 1.0}, inputs, [measured, truth])
    sd = float(pkg.variables[sd_name].start)
    noisy, _ = run(pkg, steps, {"sensor_noise": True, res_name: 0.0}, inputs, [measured, truth])
    assert np.array_equal(noisy[:, 2], quiet[:, 2]), "the true state does not feel the sensor"
    e = noisy[:, 1] - quiet[:, 1]
    assert abs(np.mean(e)) < 4 * sd / math.sqrt(len(e)) and abs(np.std(e) / sd - 1) < 0.05, (np.mean(e), np.std(e), sd)
    # With the resolution: every reading on its grid, the error within half
    # a step of the unrounded reading.
    res = float(pkg.variables[res_name].start)
    rounded, _ = run(pkg, steps, {"sensor_noise": True}, inputs, [measured, truth])
    assert np.allclose(rounded[:, 1] / res, np.round(rounded[:, 1] / res), atol=1e-6)
    assert np.max(np.abs(rounded[:, 1] - noisy[:, 1])) <= res / 2 * (1 + 1e-9)


@pytest.mark.parametrize("model", sorted(PLANTS))
def test_the_noise_depends_on_seed_and_time_only(model, tmp_path_factory):
    pkg = packaged(model, tmp_path_factory)
    inputs, measured, sd_name, res_name, truth = PLANTS[model]
    on = {"sensor_noise": True, res_name: 0.0}
    one, replay = run(pkg, [1e-3] * 1000, on, inputs, [measured, truth], snapshot_at=0.5)
    again, _ = run(pkg, [1e-3] * 1000, on, inputs, [measured, truth])
    assert np.array_equal(one, again)
    assert np.array_equal(replay, one[500:]), "after a restore the same readings"
    other, _ = run(pkg, [1e-3] * 1000, dict(on, noise_seed=2), inputs, [measured, truth])
    assert np.mean(other[:, 1] != one[:, 1]) > 0.99
    # Steps of 0.5 ms: at the common points the noise is the same; only the
    # integration's own differences (far below the noise) remain.
    halves, _ = run(pkg, [5e-4] * 2000, on, inputs, [measured, truth])
    quiet_1, _ = run(pkg, [1e-3] * 1000, {res_name: 0.0}, inputs, [measured, truth])
    quiet_h, _ = run(pkg, [5e-4] * 2000, {res_name: 0.0}, inputs, [measured, truth])
    noise_1 = one[:, 1] - quiet_1[:, 1]
    noise_h = halves[1::2, 1] - quiet_h[1::2, 1]
    sd = float(pkg.variables[sd_name].start)
    assert np.max(np.abs(noise_1 - noise_h)) < 1e-6 * sd, np.max(np.abs(noise_1 - noise_h))
