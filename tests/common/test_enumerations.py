"""Selectors are FMI Enumerations with named items (fmpy reads the types),
no Integer parameter that picks an alternative is left a bare number, a
code that is no item is refused by the FMU, and the command line takes an
item by name as well as by code, with a suggestion for a misspelt one."""
import re
import subprocess

import pytest
from fmpy import read_model_description

from fmi2_ctypes import ERROR, OK
from packages import ALL_FMUS, COSIM, DIST, INTEGER_DIST, packaged

# The selectors each FMU declares, with the item names of their codes.
SELECTORS = {
    "MuscleArmController": {"mode": {1: "pi", 2: "pi_ff", 3: "pi_p_ff"},
                            "ref_der_source": {1: "input", 2: "input_derivatives", 3: "backward_difference"}},
    "HydraulicMuscleArm": {"solver": {1: "dopri5", 2: "rodas", 3: "rk4_fixed", 4: "rodas_fixed"},
                           "load": {0: "muscles", 1: "ports_connected"}},
    "PneumaticPairController": {"mode": {1: "p", 2: "pi", 3: "pid", 4: "pressure_pid"}},
    "PneumaticMusclePair": {"valve": {1: "mpye", 2: "regulators"}},
    "PneumaticRobotController": {"mode": {1: "max_stiffness", 2: "fixed_mean", 3: "pd_gravity"},
                                 "force_model": {1: "area_minus_membrane", 2: "proportional"}},
    "PneumaticRobotArm": {"force_model": {1: "area_minus_membrane", 2: "proportional"}},
    "TcpPath": {"path": {1: "hold", 2: "line", 3: "circle"}, "elbow": {1: "positive", -1: "mirrored"}},
    "ReferenceSignals": {f"kind{k}": {0: "constant", 1: "step", 2: "smooth_step", 3: "ramp", 4: "sine", 5: "chirp", 6: "table"}
                         for k in range(1, 5)},
}
# The proxies carry their plant's inputs and outputs, none of its parameters,
# so no selector.

# A description that lists codes ("1 = PI", "0 constant", "+1 = ...") marks
# an Integer that selects an alternative.
LISTS_CODES = re.compile(r"(^|[:;,]\s*)[+-]?\d\s*(=|\s[a-z])")


@pytest.mark.parametrize("model", ALL_FMUS)
def test_every_selector_is_an_enumeration_with_its_items(model):
    md = read_model_description(str(DIST / f"{model}.fmu"), validate=True)
    types = {t.name: t for t in md.typeDefinitions}
    expected = SELECTORS.get(model, {})
    for v in md.modelVariables:
        if v.name in expected:
            assert v.type == "Enumeration", f"{model}.{v.name} is {v.type}"
            t = v.declaredType
            assert t is not None and t.name in types, f"{model}.{v.name}: declared type missing"
            assert t.name not in {w.name for w in md.modelVariables}
            items = {int(i.value): i.name for i in t.items}
            assert items == expected[v.name], f"{model}.{v.name}"
            assert all(i.description for i in t.items), f"{model}.{v.name}: every item has a label"
            assert int(v.start) in items
        elif v.type == "Integer" and v.causality == "parameter":
            assert not LISTS_CODES.search(v.description or ""), \
                f"{model}.{v.name} lists codes in its description but is a bare Integer: {v.description}"
    assert set(expected) <= {v.name for v in md.modelVariables}, model


def test_the_code_check_recognises_a_bare_selector():
    """The pattern above must catch the descriptions selectors had when they
    were Integers, or the test of bare selectors could not fail."""
    for text in ["Control law: 1 = PI, 2 = PI + model feedforward",
                 "Signal kind: 0 constant (offset), 1 step, 2 smooth step",
                 "Elbow branch of the inverse kinematics: +1 = angle of link 2"]:
        assert LISTS_CODES.search(text), text
    for text in ["Encoder counts per revolution (2500 CPR decoded x4)", "UDP port of the bench",
                 "Most changes of the input the block keeps while their dead time runs (16 bytes each)"]:
        assert not LISTS_CODES.search(text), text


def test_a_code_that_is_no_item_is_refused(new_raw, tmp_path_factory):
    """TcpPath's elbow is +1 or -1: 0 lies inside [min, max] but is no item."""
    pkg = packaged("TcpPath", tmp_path_factory)
    inst = new_raw(pkg)
    vr = pkg.vr["elbow"]
    assert inst.set_integer([vr], [0]) == ERROR
    assert f"`elbow` (vr {vr}) = 0 is not one of its items: 1 (positive) or -1 (mirrored)" in inst.errors()[0]
    # The error put that instance in the error state: a new one.
    assert new_raw(pkg).set_integer([vr], [-1]) == OK


def run_closed_loop(tmp_path, mode, name):
    out = tmp_path / f"{name}.csv"
    r = subprocess.run([str(COSIM), "run", str(DIST / "MuscleArmClosedLoop.ssp"), "--stop", "0.2",
                        "--param", f"controller.mode={mode}", "--log", "plant.theta", "--out", str(out)],
                       capture_output=True, text=True, timeout=120)
    return r, out


def test_the_command_line_takes_an_item_by_name_or_code(tmp_path):
    by_name, a = run_closed_loop(tmp_path, "pi_p_ff", "name")
    by_code, b = run_closed_loop(tmp_path, "3", "code")
    other, c = run_closed_loop(tmp_path, "pi", "other")
    assert by_name.returncode == by_code.returncode == other.returncode == 0, by_name.stderr + by_code.stderr
    assert a.read_bytes() == b.read_bytes()
    assert a.read_bytes() != c.read_bytes(), "the mode must change the run"
    typo, _ = run_closed_loop(tmp_path, "pi_f", "typo")
    assert typo.returncode != 0
    assert "`controller.mode` has no item `pi_f`; did you mean `pi_ff`?" in typo.stderr, typo.stderr
    assert "pi (1), pi_ff (2), pi_p_ff (3)" in typo.stderr, typo.stderr


@pytest.mark.parametrize("model", ALL_FMUS)
def test_the_integer_selector_copy_differs_only_in_the_selectors_types(model):
    """dist/integer-selectors/ holds each FMU for masters that skip
    Enumeration variables: the same binary and GUID, every selector an
    Integer with the same range and start, everything else unchanged, and
    it passes fmpy's validation."""
    from fmpy.validation import validate_fmu
    import zipfile
    enum_path, int_path = DIST / f"{model}.fmu", INTEGER_DIST / f"{model}.fmu"
    a = read_model_description(str(enum_path), validate=True)
    b = read_model_description(str(int_path), validate=True)
    assert validate_fmu(str(int_path)) == []
    assert a.guid == b.guid and not b.typeDefinitions
    assert [v.name for v in a.modelVariables] == [v.name for v in b.modelVariables]
    for x, y in zip(a.modelVariables, b.modelVariables):
        same = (x.valueReference, x.causality, x.variability, x.start, x.min, x.max) == \
               (y.valueReference, y.causality, y.variability, y.start, y.min, y.max)
        assert same, f"{model}.{x.name}"
        assert y.type == ("Integer" if x.type == "Enumeration" else x.type), f"{model}.{x.name}"
    with zipfile.ZipFile(enum_path) as za, zipfile.ZipFile(int_path) as zb:
        binaries = [n for n in za.namelist() if n.startswith("binaries/")]
        assert binaries and all(za.read(n) == zb.read(n) for n in binaries)
