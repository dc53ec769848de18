"""Helpers of the sweep and identification tests: the cosim binary run in
the repository's root, and a small sweep of the real system."""
import csv
import subprocess
import sys

import pytest

from packages import COSIM, ROOT

PYTHON = ROOT / "python"
if str(PYTHON) not in sys.path:
    sys.path.insert(0, str(PYTHON))

# A small sweep of the real system: the PI's Eq. 9 step under two plant
# parameters, a run of about 15 ms per point.
SMALL = ["--system", "meller2018", "--controllers", "pi", "--experiments", "step",
         "--param", "plant.m_load=uniform:0..9.07", "--param", "plant.beta_e=lognormal:6e6,0.3"]


def cosim(*args, check=True, timeout=600):
    """Runs the cosim binary in the repository's root (where dist/ is)."""
    if not COSIM.exists():
        pytest.fail(f"{COSIM} is missing: run build-scripts/build-fmus.sh first")
    done = subprocess.run([str(COSIM), *map(str, args)], cwd=ROOT, capture_output=True, text=True, timeout=timeout)
    if check and done.returncode != 0:
        raise AssertionError(f"cosim {' '.join(map(str, args))} failed: {done.stderr}")
    return done


def rows(path):
    """The rows of a CSV file the commands write, as dicts by header."""
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def one_line_error(*args):
    """The one line a refused cosim command prints on stderr (and nothing
    on stdout)."""
    done = cosim(*args, check=False, timeout=60)
    assert done.returncode != 0 and done.stdout == "", done.stdout
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1, done.stderr
    return lines[0]
