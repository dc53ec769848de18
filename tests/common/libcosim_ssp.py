"""Running a shipped .ssp in libcosim (libcosimpy): its loader applies the
first ParameterBinding of each component; `initial` sets values on top,
`probes` are recorded at every 1 ms step."""
import pathlib

import numpy as np


def run(ssp, t_end, initial, probes, step=1e-3):
    """initial: {(component, variable): int or float}; probes: [(component,
    variable)] of Reals. Returns (t, [array per probe]), t from 0. The
    system's copy with Integer selectors runs: libcosim skips Enumeration
    variables, and its loader would find no `mode` to bind."""
    from packages import INTEGER_DIST
    ssp = INTEGER_DIST / pathlib.Path(ssp).name
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    ex = CosimExecution.from_ssp_file(ssp_path=str(ssp), step_size=int(round(step * 1e9)))
    names = {c for c, _ in [*initial, *probes]}
    idx = {n: ex.slave_index_from_instance_name(n) for n in names}
    vr = {n: {(v.name.decode() if isinstance(v.name, bytes) else v.name): v.reference for v in ex.slave_variables(i)}
          for n, i in idx.items()}
    for (c, name), value in initial.items():
        if isinstance(value, int):
            ex.integer_initial_value(idx[c], vr[c][name], value)
        else:
            ex.real_initial_value(idx[c], vr[c][name], float(value))
    n = int(round(t_end / step))
    obs = CosimObserver.create_time_series(buffer_size=n + 10)
    ex.add_observer(obs)
    for c, v in probes:
        obs.start_time_series(idx[c], vr[c][v], CosimVariableType.REAL)
    assert ex.simulate_until(target_time=int(round(t_end * 1e9)))
    cols = []
    for c, v in probes:
        t, _, x = obs.time_series_real_samples(idx[c], vr[c][v], from_step=0, sample_count=n + 1)
        cols.append(np.array(x))
    return np.array(t) * 1e-9, cols
