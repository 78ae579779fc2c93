"""Continuation on the CVBVS itself (cvbvs.continuation.orbits with the kernel's PeriodMap):
the orbits it finds at the paper's grid values are the attractors of long brute-force runs
(cvbvs.simulate), and the interface refuses what it cannot continue."""

from __future__ import annotations

import numpy as np
import pytest

from cvbvs import simulate
from cvbvs.continuation import ContinuationSettings, continue_orbits
from cvbvs.model.profile import ProfileError
from cvbvs.solve.settle import tolerance

#: the kbN study's fixed values (config/config.yaml), and its grid step
FIXED = {"mu": 5.3e-2, "fp": 3.1e-2, "b": 0.25, "x0": 0.5}
KBN_STEP = 1.4725e10
SETTINGS = ContinuationSettings()


def assert_is_the_attractor(branch, j, **values):
    """The branch's point j equals the state after 400 periods from rest, to 1e-9 of each
    coordinate's range (plus the samples' rounding floor, cvbvs.solve.settle.tolerance)."""
    run = simulate("literal", **values, transient_periods=400, sampled_periods=4,
                   dense_per_period=64)
    assert run.status == "ok"
    error = np.abs(run.final_state - branch.states[j])
    assert np.all(error <= tolerance(run.dense, 1e-9)), error / np.ptp(run.dense, axis=0)
    assert branch.stable[j]


def test_kbn_branch_ends_on_paper_grid_values_at_the_attractors():
    br = continue_orbits("literal", {**FIXED, "omega": 1.95}, "kbN", 40 * KBN_STEP,
                         44 * KBN_STEP, settings=SETTINGS)
    assert br.stop_reason == "bound" and br.parameter == "kbN"
    assert br.values[0] == 40 * KBN_STEP and br.values[-1] == 44 * KBN_STEP
    assert br.states.shape == (len(br), 8) and br.multipliers.shape == (len(br), 8)
    for j in (0, -1):
        assert_is_the_attractor(br, j, **FIXED, omega=1.95, kbN=float(br.values[j]))


def test_omega_branches_meet_the_paper_omegas_at_the_attractors():
    kbn = 1.045475e12
    low = continue_orbits("literal", {**FIXED, "kbN": kbn}, "omega", 1.58, 1.95,
                          settings=SETTINGS)
    high = continue_orbits("literal", {**FIXED, "kbN": kbn}, "omega", 3.15, 1.95,
                           settings=SETTINGS)  # downwards: lam runs 0 -> 1 all the same
    assert low.values[-1] == high.values[-1] == 1.95
    assert np.all(np.diff(high.values) < 0)
    # the same orbit reached from both sides
    assert np.all(np.abs(low.states[-1] - high.states[-1]) <= 1e-9 * np.abs(
        low.states[-1]).max())
    for br, j in ((low, 0), (low, -1), (high, 0)):
        assert_is_the_attractor(br, j, **FIXED, kbN=kbn, omega=float(br.values[j]))
    # amplitudes: half ranges of y1, y2 and the midspan, positive
    assert low.amplitude_names == ("y1", "y2", "midspan") and np.all(low.amplitude > 0)


@pytest.mark.parametrize("parameter,overrides,message", [
    ("n_modes", {}, "cannot be continued"),
    ("speed", {}, "cannot be continued"),
    ("kbN", {"kbN": 1e12}, "also among the fixed"),
])
def test_refuses_a_parameter_it_cannot_continue(parameter, overrides, message):
    with pytest.raises(ProfileError, match=message):
        continue_orbits("literal", overrides, parameter, 1.0, 2.0, settings=SETTINGS)


def test_settings_name_the_bad_field():
    with pytest.raises(ProfileError, match="continuation.ds_max"):
        ContinuationSettings(ds_max=-1)
    with pytest.raises(ProfileError, match="continuation.dense_per_period"):
        ContinuationSettings(dense_per_period=100)
