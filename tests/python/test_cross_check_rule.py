"""scripts/cross_check.py's validation rule is fmpy's (fmpy.cross_check.validate_result, the rule
of the FMI Cross-Check): on the Reference FMUs' results (tests/reference_fmus/fmusim, each
model's Co-Simulation result judged against its Model Exchange result), unscaled and scaled by
1.05 to 1.5, shifted in time, and cut short, both give the same verdict every time, and both
verdicts occur."""
import importlib.util
import warnings

import numpy as np
import pytest

from conftest import ROOT

SPEC = importlib.util.spec_from_file_location("cross_check", ROOT / "scripts" / "cross_check.py")
OURS = importlib.util.module_from_spec(SPEC)
SPEC.loader.exec_module(OURS)
FOLDER = ROOT / "tests" / "reference_fmus" / "fmusim"
MODELS = ["BouncingBall", "Dahlquist", "Feedthrough", "Resource", "Stair", "VanDerPol"]


def numeric(path):
    """The numeric columns of an fmusim CSV: names and a float array."""
    lines = path.read_text().splitlines()
    names = [n.strip('"') for n in lines[0].split(",")]
    rows = [line.split(",") for line in lines[1:] if line.strip()]
    keep = []
    for j, n in enumerate(names):
        try:
            [float(r[j]) for r in rows]
            keep.append(j)
        except ValueError:
            pass
    data = np.array([[float(r[j]) for j in keep] for r in rows])
    return [names[j] for j in keep], data


def structured(names, data):
    return np.array([tuple(r) for r in data], dtype=[(n, float) for n in names])


def variants(names, data):
    """The result as it is, scaled, shifted in time and cut short: (label, names, data)."""
    yield "as is", names, data
    for s in (1.05, 1.12, 1.25, 1.5):
        scaled = data.copy()
        scaled[:, 1:] *= s
        yield f"x{s}", names, scaled
    for dt in (0.02, 0.3):
        shifted = data.copy()
        shifted[:, 1:] = np.array([np.interp(data[:, 0] - dt, data[:, 0], data[:, j])
                                   for j in range(1, data.shape[1])]).T
        yield f"{dt} s late", names, shifted
    yield "cut short", names, data[: len(data) // 2]


@pytest.mark.parametrize("model", MODELS)
def test_our_rule_gives_fmpy_s_verdicts(model):
    from fmpy.cross_check import validate_result
    ref_names, ref = numeric(FOLDER / f"fmi2-{model}-me.csv")
    res_names, res = numeric(FOLDER / f"fmi2-{model}-cs.csv")
    t0, t1 = ref[0, 0], ref[-1, 0]
    verdicts = []
    for label, names, data in variants(res_names, res):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", DeprecationWarning)  # fmpy's scipy import path
            theirs = validate_result(structured(names, data), structured(ref_names, ref), t0, t1)
        ours = OURS.validate((names, data), (ref_names, ref), t0, t1)
        assert (ours is None) == (theirs is None), (model, label, ours, theirs)
        verdicts.append(ours is None)
    assert verdicts[0], f"{model}: its own Co-Simulation result fails against Model Exchange"
    assert not all(verdicts), f"{model}: nothing fails: the variants have no teeth"
