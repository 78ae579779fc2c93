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
    ("b", {"dx": 0.1}, "over-determine"),
    ("fp", {}, "fp: must be a finite number >= 0"),
])
def test_refuses_a_parameter_it_cannot_continue(parameter, overrides, message):
    with pytest.raises(ProfileError, match=message):
        continue_orbits("literal", overrides, parameter, 0.5 if parameter == "b" else -1.0,
                        0.6 if parameter == "b" else 2.0, settings=SETTINGS)


def test_settings_name_the_bad_field():
    with pytest.raises(ProfileError, match="continuation.ds_max"):
        ContinuationSettings(ds_max=-1)
    with pytest.raises(ProfileError, match="continuation.dense_per_period"):
        ContinuationSettings(dense_per_period=100)


@pytest.mark.slow
def test_frequency_response_switches_onto_the_period_two_branch():
    """Diagnostic profile (rich dynamics): the period-1 branch from omega = 0.5 pi^2 has period
    doublings; the switched branch holds period-2 orbits of the kernel's map that long
    brute-force runs stay on where they are stable."""
    from cvbvs.continuation import frequency_response

    settings = ContinuationSettings(transient_periods=1500)
    branches = frequency_response("diagnostic", {"kbN": 1.0e11}, 0.5, 0.535,
                                  settings=settings)
    main, children = branches[0], branches[1:]
    doublings = [p for p in main.points if p.kind == "period-doubling"]
    assert doublings and len(children) == len(doublings)
    for child, pd in zip(children, doublings):
        assert child.periods == 2 and child.origin is pd
        assert abs(pd.critical + 1) < 1e-6
    p2 = children[0]
    stable = np.flatnonzero(p2.stable)
    assert stable.size
    j = int(stable[stable.size // 2])
    run = simulate("diagnostic", kbN=1.0e11, omega=float(p2.values[j]), initial="given",
                   initial_state=tuple(p2.states[j]), transient_periods=400,
                   sampled_periods=4, dense_per_period=64)
    tol = tolerance(run.dense, 1e-9)
    assert np.all(np.abs(run.poincare[0] - p2.states[j]) <= tol)  # period 2: back after 400
    assert np.any(np.abs(run.poincare[1] - p2.states[j]) > 1e3 * tol)  # and not after 401
