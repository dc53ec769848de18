"""Regression tests for what fuzzing found, over every packaged FMU: a
restored state is checked as strictly as the calls that would have made it,
a buffer larger than the state is accepted, a blank instance name is
refused, and the communication point is checked relative to the times, not
to the step."""
import ctypes as C
import math
import struct
import zlib

import pytest

from fmi2_ctypes import ERROR, OK


def stepping(new, **kw):
    inst = new(**kw)
    inst.init()
    return inst


def parts(data):
    """(header, payload) of a sealed state: magic, version, GUID, length | payload."""
    glen = struct.unpack_from("<H", data, 10)[0]
    head = 12 + glen + 4
    return data[:head], bytearray(data[head:-4])


def reseal(head, payload):
    body = head[:-4] + struct.pack("<I", len(payload)) + bytes(payload)
    return body + struct.pack("<I", zlib.crc32(body))


# Offsets in the layer's payload: machine state u8, time, start, (bool, stop),
# (bool, tolerance), last successful time, dirty, variable count, then the
# Real slots, one per variable, in value-reference order.
REALS = 1 + 8 + 8 + 1 + 8 + 1 + 8 + 8 + 1 + 4


def restore(inst, data):
    s = C.c_void_p()
    st = inst.lib.fmi2DeSerializeFMUstate(inst.c, bytes(data), len(data), C.byref(s))
    if s:
        inst.lib.fmi2FreeFMUstate(inst.c, C.byref(s))
    return st


def test_a_resealed_state_with_a_wrong_payload_is_refused(new_any):
    new, pkg = new_any
    inst = stepping(new)
    for k in range(5):
        assert inst.step(k * 1e-3, 1e-3) == OK
    good = inst.serialize(inst.get_state())
    head, payload = parts(good)
    assert reseal(head, payload) == good  # the test's encoder agrees with the FMU's
    assert restore(stepping(new), good) == OK
    real = next(v for v in pkg.md.modelVariables if v.type == "Real" and v.causality == "parameter"
                and (v.max is not None or v.min is not None))
    outside = float(real.max) * 2 + 1 if real.max is not None else float(real.min) - 1 - abs(float(real.min))
    cases = []
    for machine in (4, 9, 0, 42):  # stepInProgress, fatal, and no state at all
        p = bytearray(payload)
        p[0] = machine
        cases.append((p, "machine state"))
    p = bytearray(payload)
    struct.pack_into("<d", p, 1, math.nan)  # the time
    cases.append((p, "time = NaN"))
    p = bytearray(payload)
    struct.pack_into("<d", p, REALS + 8 * real.valueReference, outside)
    cases.append((p, f"`{real.name}`"))
    p = bytearray(payload)
    struct.pack_into("<d", p, REALS + 8 * real.valueReference, math.inf)
    cases.append((p, "not a finite number"))
    for p, words in cases:
        fresh = stepping(new)
        assert restore(fresh, reseal(head, p)) == ERROR, words
        msg = fresh.errors()[0]
        assert ("FMU state refused" in msg or "invalid" in msg) and words in msg, fresh.errors()


def test_a_buffer_larger_than_the_state_is_accepted(new_any):
    new, _ = new_any
    inst = stepping(new)
    s = inst.get_state()
    size = C.c_size_t()
    assert inst.lib.fmi2SerializedFMUstateSize(inst.c, s, C.byref(size)) == OK
    buf = C.create_string_buffer(size.value + 100)
    assert inst.lib.fmi2SerializeFMUstate(inst.c, s, buf, size.value + 100) == OK
    assert buf.raw[:8] == b"FMI2SNAP"
    small = C.create_string_buffer(size.value - 1)
    assert inst.lib.fmi2SerializeFMUstate(inst.c, s, small, size.value - 1) == ERROR
    assert "needs" in inst.errors()[0]


def test_a_state_of_another_instance_or_a_foreign_pointer_is_refused(new_any):
    new, _ = new_any
    a, b = stepping(new), stepping(new)
    s = a.get_state()
    assert b.lib.fmi2SetFMUstate(b.c, s) == ERROR
    assert "not an FMU state of this instance" in b.errors()[0]
    junk = C.create_string_buffer(64)  # readable memory that is no state
    c = stepping(new)
    assert c.lib.fmi2SetFMUstate(c.c, C.cast(junk, C.c_void_p)) == ERROR
    assert a.lib.fmi2SetFMUstate(a.c, s) == OK


def test_a_blank_instance_name_is_refused(new_any):
    new, _ = new_any
    inst = new(name=b"   ")
    assert not inst.c and "blank" in inst.errors()[0]


def test_the_communication_point_is_checked_however_long_the_step(new_any):
    new, _ = new_any
    inst = stepping(new)
    assert inst.step(-1.0, 1e10) == ERROR
    assert "does not match the instance time 0" in inst.errors()[0]


def test_an_absurd_input_is_refused_and_never_kept(new_any):
    """The finding of cosim/fuzz/corpus/regressions.txt line 1: the pair
    controller took phi = -1.797e308 with fmi2OK and its derivative state
    overflowed. Every FMU now declares the physical range of its Real
    inputs; a value outside it (or an input of any FMU at -1.797e308) is
    refused with fmi2Error naming the variable and the value, and what the
    instance keeps still serializes and restores."""
    new, pkg = new_any
    inputs = [v for v in pkg.md.modelVariables if v.type == "Real" and v.causality == "input"]
    if not inputs:
        pytest.skip(f"{pkg.md.coSimulation.modelIdentifier} has no Real input")
    for v in inputs:
        assert v.min is not None and v.max is not None, f"input `{v.name}` declares no range"
        inst = stepping(new)
        assert inst.step(0.0, 1e-3) == OK
        saved = inst.serialize(inst.get_state())
        assert inst.set_real([v.valueReference], [-1.797e308]) == ERROR
        msg = inst.errors()[0]
        assert f"`{v.name}`" in msg and "-1.797e308" in msg and "below its minimum" in msg, msg
        # The refusal changed nothing: the state from before still restores.
        assert restore(stepping(new), saved) == OK
