"""The committed independent reference of the forward model is what its script writes.

tests/independent_reference.rs compares the crate's forward runs with the CSVs in
tests/independent/; this test reruns the independent NumPy implementation
(tests/independent/npsauv_reference.py) and checks that it writes the same files, so the reference
cannot drift from its origin by a hand edit.
"""
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
FOLDER = ROOT / "tests" / "independent"


def test_the_script_writes_the_committed_reference(tmp_path):
    subprocess.run([sys.executable, str(FOLDER / "npsauv_reference.py"), "--out", str(tmp_path)],
                   check=True, capture_output=True)
    written = sorted(p.name for p in tmp_path.glob("*.csv"))
    committed = sorted(p.name for p in FOLDER.glob("*.csv"))
    assert written == committed and len(written) >= 4, (written, committed)
    for name in written:
        assert (tmp_path / name).read_text() == (FOLDER / name).read_text(), name


def test_the_remus100_script_writes_the_committed_reference(tmp_path):
    folder = FOLDER / "remus100"
    subprocess.run([sys.executable, str(folder / "remus100_reference.py"), "--out", str(tmp_path)],
                   check=True, capture_output=True)
    written = sorted(p.name for p in tmp_path.glob("*.csv"))
    committed = sorted(p.name for p in folder.glob("*.csv"))
    assert written == committed and len(written) >= 5, (written, committed)
    for name in written:
        assert (tmp_path / name).read_text() == (folder / name).read_text(), name
