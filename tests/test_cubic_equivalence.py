"""The quadrature cubic against the old tensor kernel (commit benchmarks/_common.TENSOR_REVISION,
read from git) on a few points of the tiny configuration: same labels, and Poincare samples
that differ no more than a one-ulp change of the force moves them (benchmarks/
cubic_equivalence.py runs the same comparison on a sample of the paper's studies)."""

import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "benchmarks"))

import cubic_equivalence as eq  # noqa: E402
from _common import tensor_kernel  # noqa: E402


@pytest.fixture(scope="module")
def points():
    try:
        tensor_kernel()
    except RuntimeError as exc:  # a copy without the git history
        pytest.skip(str(exc))
    pts = eq.chosen_points(ROOT / ".test/config/config.yaml", tiny=True, per_study=0)
    # one literal kbN value, one diagnostic fp value, one dx value and n = 3 of convergence
    pick = {("kbN", 0), ("fp", 3), ("dx", 1), ("convergence", 2)}
    seen: dict = {}
    out = []
    for p in pts:
        k = seen.get(p.study, 0)
        seen[p.study] = k + 1
        if (p.study, k) in pick:
            out.append(p)
    assert len(out) == len(pick)
    return out


def test_labels_and_samples_agree_with_the_tensor_kernel(points):
    for p in points:
        r = eq.compare(p)
        assert r["label_new"] == r["label_old"], p
        # rounding-level: within 10 times what one ulp of the force does, and far below the
        # classifier's 1e-3 tolerance
        assert r["rel_block"] <= 10 * max(r["floor_block"], 1e-15), (p, r)
        assert r["rel_block"] < 1e-11, (p, r)
