"""The jump claims judged on located folds (cvbvs.paper.claims.folds), on hand-made
continuation files (test data in the shape of cvbvs.continuation.Branch)."""

import numpy as np
import pytest

from cvbvs.continuation import BifurcationPoint, Branch
from cvbvs.paper.claims.folds import fold_verdicts
from cvbvs.paper.claims.load import load_claims
from cvbvs.pipeline.orbits import Continuation, OrbitJob, write_orbits

DIM = 8
FIXED = {"mu": 5.3e-2, "fp": 3.1e-2, "b": 0.25, "x0": 0.5}


def _continuation(folder, parameter, values, folds, omega, profile="literal"):
    values = np.asarray(values, float)
    n = values.size
    points = [BifurcationPoint(kind="fold", parameter=f, state=np.zeros(DIM),
                               multipliers=np.ones(DIM, complex), amplitude=np.zeros(3),
                               index=0, test_value=0.0) for f in folds]
    branch = Branch(parameter=parameter, values=values, states=np.zeros((n, DIM)), periods=1,
                    multipliers=np.full((n, DIM), 0.5 + 0j), stable=np.ones(n, bool),
                    amplitude=np.zeros((n, 3)), amplitude_names=("y1", "y2", "midspan"),
                    arclength=np.arange(n, dtype=float), points=points, stop_reason="bound")
    fixed = {k: v for k, v in FIXED.items() if k != parameter}
    job = OrbitJob(profile, parameter, float(values[0]), float(values[-1]),
                   fixed={**fixed, "omega": omega})
    write_orbits(Continuation(folder.name, job), [(branch, None)], folder)
    return folder


@pytest.fixture
def claims():
    return {c["id"]: c for c in load_claims()}


def test_a_fold_in_the_region_agrees_and_none_there_disagrees(tmp_path, claims):
    kb = np.linspace(2.945e10, 206.15e10, 50)
    inside = _continuation(tmp_path / "in", "kbN", kb, [30e10], 1.58)
    outside = _continuation(tmp_path / "out", "kbN", kb, [100e10], 1.58)
    claim = [claims["3.2-w1.58-4"]]  # a jump in [22.088, 48.593]e10 at omega = 1.58
    assert fold_verdicts(claim, [inside])["3.2-w1.58-4"]["verdict"] == "agrees"
    v = fold_verdicts(claim, [outside])["3.2-w1.58-4"]
    assert v["verdict"] == "disagrees"
    assert v["details"]["out"]["folds"] == [100.0]  # in the paper's unit, 1e10
    assert fold_verdicts(claim, [inside, outside])["3.2-w1.58-4"]["verdict"] == "partly"


def test_only_continuations_of_the_claims_parameter_omega_and_profile_count(tmp_path, claims):
    kb = np.linspace(2.945e10, 206.15e10, 50)
    other_omega = _continuation(tmp_path / "w", "kbN", kb, [30e10], 1.95)
    diagnostic = _continuation(tmp_path / "d", "kbN", kb, [30e10], 1.58, "diagnostic")
    short = _continuation(tmp_path / "s", "kbN", np.linspace(3e11, 2e12, 9), [], 1.58)
    claim = [claims["3.2-w1.58-4"]]
    for folders in ([other_omega], [diagnostic], []):
        assert fold_verdicts(claim, folders)["3.2-w1.58-4"]["verdict"] == "not testable"
    # a continuation that does not cover the region cannot say there is no fold in it
    assert fold_verdicts(claim, [short])["3.2-w1.58-4"]["verdict"] == "not testable"


def test_a_point_claim_is_widened_by_its_grid_step(tmp_path, claims):
    mu = np.linspace(1.592e-2, 8.971e-2, 40)
    near = _continuation(tmp_path / "near", "mu", mu, [2.123e-2 + 4e-4], 1.95)
    far = _continuation(tmp_path / "far", "mu", mu, [2.123e-2 + 7e-4], 1.95)
    claim = [claims["3.3-w1.95-3"]]  # within 5.308e-4 of 2.123e-2
    assert fold_verdicts(claim, [near])["3.3-w1.95-3"]["verdict"] == "agrees"
    assert fold_verdicts(claim, [far])["3.3-w1.95-3"]["verdict"] == "disagrees"
