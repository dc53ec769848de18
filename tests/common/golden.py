"""The studies' CSV files, byte for byte: the sha256 of every CSV that
`cosim meller`, `cosim takosoglu` and `cosim hildebrandt` write, recorded in
tests/golden/study-csv.sha256. A change of the master, of its number
formatting or of its step loop must leave every one of them as it was; a
change of the physics that moves them on purpose records them again:

    python3 tests/common/golden.py --record

(after build-scripts/build-fmus.sh), and says why in its commit.
timing.csv holds wall times, not results, and is left out."""
import hashlib
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent.parent
MANIFEST = ROOT / "tests" / "golden" / "study-csv.sha256"
STUDIES = ["meller", "takosoglu", "hildebrandt"]
NOT_RESULTS = {"timing.csv"}


def digests(out):
    """{file name: sha256} of the CSV results in a study's output folder."""
    return {p.name: hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(pathlib.Path(out).glob("*.csv")) if p.name not in NOT_RESULTS}


def recorded(study):
    """{file name: sha256} recorded for `study`."""
    rows = {}
    for line in MANIFEST.read_text().splitlines():
        if line.strip() and not line.startswith("#"):
            digest, path = line.split()
            folder, name = path.split("/", 1)
            if folder == study:
                rows[name] = digest
    return rows


def assert_same(out, study):
    """The study's CSVs in `out` are the recorded bytes, file for file."""
    now, then = digests(out), recorded(study)
    assert then, f"{MANIFEST} records nothing for {study}"
    missing = sorted(set(then) - set(now))
    new = sorted(set(now) - set(then))
    changed = sorted(n for n in set(now) & set(then) if now[n] != then[n])
    assert not (missing or new or changed), (
        f"cosim {study}: {len(changed)} CSV files changed {changed[:5]}, missing {missing[:5]}, new {new[:5]}; "
        "if the change is meant, record them again: python3 tests/common/golden.py --record")


def record():
    cosim = ROOT / "target" / "release" / "cosim"
    lines = ["# sha256 of every CSV result of the three studies (tests/common/golden.py --record)"]
    with tempfile.TemporaryDirectory() as tmp:
        for study in STUDIES:
            out = pathlib.Path(tmp) / study
            subprocess.run([str(cosim), study, "--dist", str(ROOT / "dist"), "--out", str(out)], check=True,
                           capture_output=True)
            lines += [f"{d}  {study}/{name}" for name, d in digests(out).items()]
    MANIFEST.write_text("\n".join(lines) + "\n")
    print(f"{MANIFEST.relative_to(ROOT)}: {len(lines) - 1} files")


if __name__ == "__main__":
    if sys.argv[1:] != ["--record"]:
        sys.exit("usage: python3 tests/common/golden.py --record")
    record()
