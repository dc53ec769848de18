"""Misuse of every packaged FMU through the raw C API (ctypes): every
illegal call sequence, bad value references, NaN and out-of-range values,
NULL arguments, wrong GUID, corrupted FMU states. Each gives fmi2Error (or
NULL from fmi2Instantiate) with a logged message, and the instance stays
usable wherever the standard says so. The variables each test uses are
taken from the FMU's model description."""
import ctypes as C
import json
import math
import pathlib
import struct
import zlib

import pytest

from fmi2_ctypes import (DISCARD, ERROR, MODEL_EXCHANGE, OK, VR, Boolean, Callbacks, Integer, Real,
                         String, array)

# FMI 2.0 §4.2.4, co-simulation: the states in which each function may be
# called, transcribed from the standard's table independently of the Rust
# layer's table (the fuzzer reads the same file).
INST, INIT, DONE, FAILED, CANCELED, TERM, ERR = ("instantiated", "initializationMode", "stepComplete",
                                                 "stepFailed", "stepCanceled", "terminated", "error")
TABLE = json.loads((pathlib.Path(__file__).parent / "fmi2_state_table.json").read_text())
ALLOWED = {name: set(states) for name, states in TABLE["allowed"].items()}


def names_of(pkg):
    """An output, an Integer or Enumeration parameter (both use fmi2Get/SetInteger), an input (or None), a fixed Real
    parameter, and whether the FMU interpolates inputs, from its model
    description."""
    vs = pkg.md.modelVariables
    first = lambda pred: next((v.name for v in vs if pred(v)), None)
    return dict(
        output=first(lambda v: v.causality == "output" and v.type == "Real"),
        integer=first(lambda v: v.causality == "parameter" and v.type in ("Integer", "Enumeration")),
        input=first(lambda v: v.causality == "input" and v.type == "Real"),
        fixed=first(lambda v: v.causality == "parameter" and v.variability == "fixed" and v.type == "Real"),
        interpolates=pkg.md.coSimulation.canInterpolateInputs,
    )


def drive(inst, state, vr):
    """Bring a fresh instance into `state`."""
    if state == INST:
        return
    assert inst.setup() == OK
    assert inst.lib.fmi2EnterInitializationMode(inst.c) == OK
    if state == INIT:
        return
    assert inst.lib.fmi2ExitInitializationMode(inst.c) == OK
    if state == DONE:
        return
    if state == TERM:
        assert inst.lib.fmi2Terminate(inst.c) == OK
        return
    if state == ERR:
        assert inst.get_real([9999])[0] == ERROR
        return
    raise AssertionError(state)


def call(inst, name, vr, snapshot, snapshot_bytes, names):
    """Calls `name` with arguments that are valid apart from the state."""
    lib, c = inst.lib, inst.c
    out_r, out_i, out_s = Real(), Integer(), C.c_int()
    if name == "fmi2SetDebugLogging":
        return lib.fmi2SetDebugLogging(c, 1, 0, None)
    if name == "fmi2SetupExperiment":
        return lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0)
    if name in ("fmi2EnterInitializationMode", "fmi2ExitInitializationMode", "fmi2Terminate",
                "fmi2Reset", "fmi2CancelStep"):
        return getattr(lib, name)(c)
    if name == "fmi2GetReal":
        return inst.get_real([vr[names["output"]]])[0]
    if name == "fmi2GetInteger":
        return inst.get_integer([vr[names["integer"]]])[0]
    if name in ("fmi2GetBoolean", "fmi2GetString", "fmi2SetBoolean", "fmi2SetString", "fmi2SetInteger"):
        return getattr(lib, name)(c, None, 0, None)
    if name == "fmi2SetReal":
        if names["input"] is None:  # an FMU without inputs: an empty set
            return inst.lib.fmi2SetReal(c, None, 0, None)
        return inst.set_real([vr[names["input"]]], [-0.1])
    if name == "fmi2GetFMUstate":
        s = C.c_void_p()
        st = lib.fmi2GetFMUstate(c, C.byref(s))
        if s:
            lib.fmi2FreeFMUstate(c, C.byref(s))
        return st
    if name == "fmi2SetFMUstate":
        return lib.fmi2SetFMUstate(c, snapshot)
    if name == "fmi2FreeFMUstate":
        return lib.fmi2FreeFMUstate(c, C.byref(C.c_void_p()))
    if name == "fmi2SerializedFMUstateSize":
        return lib.fmi2SerializedFMUstateSize(c, snapshot, C.byref(C.c_size_t()))
    if name == "fmi2SerializeFMUstate":
        buf = C.create_string_buffer(len(snapshot_bytes))
        return lib.fmi2SerializeFMUstate(c, snapshot, buf, len(snapshot_bytes))
    if name == "fmi2DeSerializeFMUstate":
        s = C.c_void_p()
        st = lib.fmi2DeSerializeFMUstate(c, snapshot_bytes, len(snapshot_bytes), C.byref(s))
        if s:
            lib.fmi2FreeFMUstate(c, C.byref(s))
        return st
    if name == "fmi2GetDirectionalDerivative":
        return lib.fmi2GetDirectionalDerivative(c, None, 0, None, 0, None, None)
    if name == "fmi2SetRealInputDerivatives":
        if names["input"] is None:
            return lib.fmi2SetRealInputDerivatives(c, None, 0, None, None)
        return lib.fmi2SetRealInputDerivatives(c, array(VR, [vr[names["input"]]]), 1, array(Integer, [1]),
                                               array(Real, [0.1]))
    if name == "fmi2GetRealOutputDerivatives":
        return lib.fmi2GetRealOutputDerivatives(c, None, 0, None, None)
    if name == "fmi2DoStep":
        return inst.step(0.0, 1e-3)
    if name == "fmi2GetStatus":
        return lib.fmi2GetStatus(c, 0, C.byref(out_s))
    if name == "fmi2GetRealStatus":
        return lib.fmi2GetRealStatus(c, 2, C.byref(out_r))
    if name == "fmi2GetIntegerStatus":
        return lib.fmi2GetIntegerStatus(c, 0, C.byref(out_i))
    if name == "fmi2GetBooleanStatus":
        return lib.fmi2GetBooleanStatus(c, 3, C.byref(out_i))
    if name == "fmi2GetStringStatus":
        return lib.fmi2GetStringStatus(c, 1, C.byref(String()))
    raise AssertionError(name)


@pytest.mark.parametrize("state", [INST, INIT, DONE, TERM, ERR])
@pytest.mark.parametrize("name", sorted(ALLOWED))
def test_state_machine(name, state, new_any):
    new, pkg = new_any
    vr, names = pkg.vr, names_of(pkg)
    inst = new()
    snapshot = inst.get_state()  # taken in instantiated, valid everywhere
    snapshot_bytes = inst.serialize(snapshot)
    drive(inst, state, vr)
    inst.messages.clear()
    status = call(inst, name, vr, snapshot, snapshot_bytes, names)
    illegal = [m for m in inst.errors() if "illegal call sequence" in m]
    if state in ALLOWED[name]:
        assert not illegal, illegal
        if name == "fmi2GetDirectionalDerivative":
            assert status == ERROR and "providesDirectionalDerivative = false" in inst.errors()[0]
        elif name == "fmi2SetRealInputDerivatives" and not names["interpolates"]:
            assert status == ERROR and "canInterpolateInputs = false" in inst.errors()[0]
        elif name in ("fmi2GetStatus", "fmi2GetIntegerStatus", "fmi2GetStringStatus"):
            assert status == DISCARD  # status information this slave does not have
        else:
            assert status == OK, inst.messages
    else:
        assert status == ERROR
        assert illegal == [f"{name}: illegal call sequence in state {state}"], inst.messages
        # After an error only what the standard allows there is accepted.
        assert inst.step(0.0, 1e-3) == ERROR
        assert inst.errors()[-1] == "fmi2DoStep: illegal call sequence in state error"
        assert inst.get_real([vr[names["output"]]])[0] == OK
        assert inst.lib.fmi2Reset(inst.c) == OK
        pkg.prepare(inst.set_integer, inst.set_real)  # reset returns the parameters to their start values
        inst.init()
        assert inst.step(0.0, 1e-3) == OK
    inst.lib.fmi2FreeFMUstate(inst.c, C.byref(snapshot))


def stepping(new, vr, **kw):
    inst = new(**kw)
    inst.init()
    return inst


def test_unknown_and_wrong_type_value_references(new_any):
    new, pkg = new_any
    vr, n = pkg.vr, names_of(pkg)
    inst = stepping(new, vr)
    assert inst.get_real([vr[n["output"]], 4242])[0] == ERROR
    assert inst.errors() == ["fmi2GetReal: unknown value reference 4242"]
    inst = stepping(new, vr)
    assert inst.get_real([vr[n["integer"]]])[0] == ERROR
    assert f"value reference {vr[n['integer']]} is `{n['integer']}` of type Integer, not Real" in inst.errors()[0]
    inst = stepping(new, vr)
    assert inst.set_integer([vr[n["output"]]], [1]) == ERROR
    assert f"`{n['output']}` of type Real, not Integer" in inst.errors()[0]
    inst = stepping(new, vr)
    st = inst.lib.fmi2GetString(inst.c, array(VR, [vr[n["output"]]]), 1, (String * 1)())
    assert st == ERROR and "not String" in inst.errors()[0]


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_non_finite_input_is_rejected_and_changes_nothing(new_any, bad):
    new, pkg = new_any
    n = names_of(pkg)
    if n["input"] is None:
        pytest.skip(f"{pkg.model} has no input")
    vr = pkg.vr
    inst = stepping(new, vr)
    start = float(pkg.variables[n["input"]].start)
    assert inst.set_real([vr[n["input"]]], [start]) == OK
    assert inst.set_real([vr[n["input"]], vr[n["input"]]], [start, bad]) == ERROR
    msg = inst.errors()[0]
    assert f"`{n['input']}`" in msg and ("NaN" in msg or "inf" in msg) and "not a finite number" in msg
    assert inst.get_real([vr[n["input"]]]) == (OK, [start])


@pytest.mark.parametrize("bad", [math.nan, math.inf])
def test_non_finite_parameter_is_rejected(new_any, bad):
    new, pkg = new_any
    name = next(v.name for v in pkg.md.modelVariables if v.causality == "parameter" and v.type == "Real")
    inst = new()
    assert inst.set_real([pkg.vr[name]], [bad]) == ERROR
    assert f"`{name}`" in inst.errors()[0] and "not a finite number" in inst.errors()[0]


def test_causality_and_variability_rules(new_any):
    new, pkg = new_any
    vr, n = pkg.vr, names_of(pkg)
    inst = stepping(new, vr)
    assert inst.set_real([vr[n["output"]]], [1.0]) == ERROR
    assert f"cannot set `{n['output']}`" in inst.errors()[0] and "it is an output" in inst.errors()[0]
    if n["fixed"]:
        inst = stepping(new, vr)
        assert inst.set_real([vr[n["fixed"]]], [float(pkg.variables[n["fixed"]].start)]) == ERROR
        assert "fixed parameter and initialization has ended" in inst.errors()[0]
    inst = stepping(new, vr)
    assert inst.set_integer([vr[n["integer"]]], [int(pkg.variables[n["integer"]].start)]) == ERROR
    if n["input"]:
        inst = stepping(new, vr)
        assert inst.set_real([vr[n["input"]]], [float(pkg.variables[n["input"]].start)]) == OK


def test_null_arguments(new_any):
    new, pkg = new_any
    vr, n = pkg.vr, names_of(pkg)
    inst = stepping(new, vr)
    lib, c = inst.lib, inst.c
    out = (Real * 1)()
    assert lib.fmi2GetReal(c, None, 1, out) == ERROR
    assert inst.errors()[-1] == "fmi2GetReal: argument `vr[]` is NULL"
    inst = stepping(new, vr)
    assert inst.lib.fmi2GetReal(inst.c, array(VR, [vr[n["output"]]]), 1, None) == ERROR
    assert inst.errors()[-1] == "fmi2GetReal: argument `value[]` is NULL"
    for call in (lambda i: i.lib.fmi2SetDebugLogging(i.c, 1, 2, None), lambda i: i.lib.fmi2GetFMUstate(i.c, None),
                 lambda i: i.lib.fmi2GetRealStatus(i.c, 2, None), lambda i: i.lib.fmi2SetFMUstate(i.c, None),
                 lambda i: i.lib.fmi2SerializeFMUstate(i.c, None, None, 0),
                 lambda i: i.lib.fmi2SetString(i.c, array(VR, [0]), 1, None)):
        inst = stepping(new, vr)
        assert call(inst) == ERROR
    # A NULL instance is refused without a crash.
    assert pkg.lib.fmi2DoStep(None, 0.0, 1e-3, 1) == ERROR
    assert pkg.lib.fmi2GetReal(None, None, 0, None) == ERROR
    pkg.lib.fmi2FreeInstance(None)


def test_instantiate_refuses_bad_arguments(new_any):
    new, pkg = new_any
    inst = new(guid=b"{00000000-0000-0000-0000-000000000000}")
    assert not inst.c
    assert "does not match this FMU's GUID" in inst.errors()[0]
    inst = new(fmu_type=MODEL_EXCHANGE)
    assert not inst.c and "supports only co-simulation" in inst.errors()[0]
    inst = new(name=None)
    assert not inst.c and "instanceName" in inst.errors()[0]
    inst = new(guid=None)
    assert not inst.c and "fmuGUID is NULL" in inst.errors()[0]
    g = pkg.guid
    assert not pkg.lib.fmi2Instantiate(b"x", 1, g, b"", None, 0, 0)
    assert not pkg.lib.fmi2Instantiate(b"x", 1, g, b"", C.byref(Callbacks()), 0, 0)
    # The other FMU's GUID is refused too.
    import xml.etree.ElementTree as ET
    from packages import ALL_FMUS, ROOT
    other = [m for m in ALL_FMUS if m != pkg.model][0]  # any other FMU of the project
    other_guid = ET.parse(ROOT / "modelDescription" / f"{other}.xml").getroot().get("guid").encode()
    assert other_guid != pkg.guid
    inst = new(guid=other_guid)
    assert not inst.c and "does not match this FMU's GUID" in inst.errors()[0]


@pytest.mark.parametrize("resource", [None, b"", b"file:///tmp/a%20b/resources", b"file:/tmp/r",
                                      b"file:////tmp/r", b"file://localhost/tmp/r", b"/tmp/r",
                                      b"C:\\weird\\path"])
def test_any_resource_location_is_accepted(new_any, resource):
    new, pkg = new_any
    inst = new(resource=resource)
    if pkg.is_proxy:
        # A proxy reads its interface from its FMU: a location elsewhere is
        # refused with the reason.
        assert not inst.c
        assert "interface" in inst.errors()[0], inst.errors()
        return
    assert inst.c
    inst.init()
    assert inst.step(0.0, 1e-3) == OK


@pytest.mark.parametrize("form", ["file:///{}", "file:/{}", "file:////{}", "file://localhost/{}", "{}"])
def test_the_resource_location_in_every_form_masters_use(new_any, form):
    new, pkg = new_any
    path = str(pkg.dir / "resources").lstrip("/")
    inst = new(resource=form.format(path if form != "{}" else "/" + path).encode())
    assert inst.c, inst.errors()
    inst.init()
    assert inst.step(0.0, 1e-3) == OK


def test_master_supplied_instance_names_can_be_paths(new_any):
    new, pkg = new_any
    inst = new(name=f"/some/dir/{pkg.model}.fmu#instance".encode())
    assert inst.c
    inst.init()


def corrupt(data, offset):
    b = bytearray(data)
    b[offset] ^= 0x40
    return bytes(b)


def reseal(data, guid):
    """A well-formed state buffer for another GUID (valid checksum)."""
    version = data[8:10]
    glen = struct.unpack_from("<H", data, 10)[0]
    payload = data[12 + glen:-4]
    body = b"FMI2SNAP" + version + struct.pack("<H", len(guid)) + guid + payload
    return body + struct.pack("<I", zlib.crc32(body))


def test_corrupted_or_foreign_state_buffers_are_rejected(new_any):
    new, pkg = new_any
    vr = pkg.vr
    inst = stepping(new, vr)
    for k in range(10):
        inst.step(k * 1e-3, 1e-3)
    good = inst.serialize(inst.get_state())
    assert reseal(good, inst_guid(inst)) == good  # the test's own encoder agrees with the FMU
    cases = {
        "checksum": corrupt(good, len(good) // 2),
        "magic": corrupt(good, 0),
        "truncated": good[:-9],
        "empty": b"",
        "guid": reseal(good, b"{11111111-2222-5333-8444-555555555555}"),
        "version": reseal(good, inst_guid(inst))[:8] + b"\x07\x00" + good[10:],
    }
    expected_words = {"checksum": "corrupted", "magic": "magic", "truncated": "corrupted",
                      "empty": "too short", "guid": "belongs to GUID",
                      "version": "format version 7 is not supported"}
    for what, data in cases.items():
        fresh = stepping(new, vr)
        s = C.c_void_p()
        st = fresh.lib.fmi2DeSerializeFMUstate(fresh.c, data, len(data), C.byref(s))
        assert st == ERROR, what
        assert not s, what
        assert expected_words[what] in fresh.errors()[0], (what, fresh.errors())


def inst_guid(inst):
    data = inst.serialize(inst.get_state())
    glen = struct.unpack_from("<H", data, 10)[0]
    return data[12:12 + glen]


def test_unknown_log_category_is_rejected(new_any):
    new, pkg = new_any
    vr = pkg.vr
    inst = stepping(new, vr)
    cats = (String * 2)(b"logCalls", b"logNonsense")
    assert inst.lib.fmi2SetDebugLogging(inst.c, 1, 2, cats) == ERROR
    assert "unknown log category `logNonsense`" in inst.errors()[0]


def test_debug_logging_honours_categories(new_any):
    new, pkg = new_any
    vr = pkg.vr
    inst = stepping(new, vr)
    inst.messages.clear()
    inst.step(0.0, 1e-3)
    assert inst.messages == []  # logging off: silent on success
    cats = (String * 1)(b"logCalls")
    assert inst.lib.fmi2SetDebugLogging(inst.c, 1, 1, cats) == OK
    inst.step(1e-3, 1e-3)
    assert inst.messages and all(c == "logCalls" for (_, c, _) in inst.messages)
    assert any(m.startswith("fmi2DoStep(t=0.001, h=0.001)") for (_, _, m) in inst.messages)
    assert inst.lib.fmi2SetDebugLogging(inst.c, 0, 0, None) == OK
    inst.messages.clear()
    inst.step(2e-3, 1e-3)
    assert inst.messages == []


def test_do_step_checks_time_step_and_stop_time(new_any):
    new, pkg = new_any
    vr = pkg.vr
    inst = stepping(new, vr)
    assert inst.step(0.5, 1e-3) == ERROR
    assert "does not match the instance time 0" in inst.errors()[0]
    for h in (0.0, -1e-3, math.nan):
        inst = stepping(new, vr)
        assert inst.step(0.0, h) == ERROR
        assert "h > 0" in inst.errors()[0]
    inst = new()
    inst.init(stop=0.0025)
    assert inst.step(0.0, 1e-3) == OK and inst.step(1e-3, 1e-3) == OK
    assert inst.step(2e-3, 1e-3) == ERROR
    assert "would pass the stop time 0.0025" in inst.errors()[0]
    # A step size that drifts in the last digits (seen in masters) is fine.
    inst = stepping(new, vr)
    t = 0.0
    for _ in range(1000):
        assert inst.step(t, 0.0099999999999999985) == OK
        t += 0.01
    last = Real()
    assert inst.lib.fmi2GetRealStatus(inst.c, 2, C.byref(last)) == OK
    assert abs(last.value - 10.0) < 1e-9


def test_status_queries(new_any):
    new, pkg = new_any
    vr = pkg.vr
    inst = stepping(new, vr)
    for k in range(3):
        inst.step(k * 0.25, 0.25)
    r, b, s = Real(), Integer(), C.c_int()
    assert inst.lib.fmi2GetRealStatus(inst.c, 2, C.byref(r)) == OK and r.value == 0.75
    assert inst.lib.fmi2GetBooleanStatus(inst.c, 3, C.byref(b)) == OK and b.value == 0
    assert inst.lib.fmi2GetStatus(inst.c, 0, C.byref(s)) == DISCARD
    assert inst.lib.fmi2GetRealStatus(inst.c, 7, C.byref(r)) == ERROR
    assert "7 is not an fmi2StatusKind" in inst.errors()[0]


def test_recovery_from_error_by_restoring_a_state(new_any):
    new, pkg = new_any
    vr = pkg.vr
    inst = stepping(new, vr)
    inst.step(0.0, 1e-3)
    saved = inst.get_state()
    assert inst.get_real([4242])[0] == ERROR  # an error: the instance is in the error state
    assert inst.step(1e-3, 1e-3) == ERROR  # error state
    assert inst.lib.fmi2SetFMUstate(inst.c, saved) == OK
    assert inst.step(1e-3, 1e-3) == OK
    inst.lib.fmi2FreeFMUstate(inst.c, C.byref(saved))
