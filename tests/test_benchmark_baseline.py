"""The scipy baseline of benchmarks/core.py integrates ``_common.numba_rhs``, a compiled
System.rhs through the kernel's own force routine: it must stay the model's right-hand side
(it broke once, silently, when the force routine's arguments changed), or the speed-ups
against scipy would compare different equations."""

import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "benchmarks"))

from _common import build_system, numba_rhs, static_state  # noqa: E402


@pytest.mark.parametrize("profile", ["literal", "diagnostic"])
def test_compiled_rhs_is_the_models(profile):
    system = build_system(profile)
    rhs = numba_rhs(system)
    rng = np.random.default_rng(7)
    for tau in (0.0, 0.37, 2.9):
        z = static_state(system) + rng.normal(size=2 * system.m) * 1e-4
        want = system.rhs(tau, z)
        np.testing.assert_allclose(rhs(tau, z), want, rtol=1e-12,
                                   atol=1e-12 * np.abs(want).max())
