"""Continuation of periodic orbits (cvbvs.continuation), validated against answers that share
none of its code: closed forms, first-order harmonic balance, and brute-force sweeps of
DOP853 runs (tests/periodic_maps.py, Hairer's Fortran code through scipy) that carry the state
from one grid value to the next, as an experimenter turning a knob would.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.linalg import expm

from cvbvs.continuation import ContinuationSettings
from cvbvs.continuation.arclength import switch_at_doubling, trace_branch
from cvbvs.continuation.seeds import seeds_from_labels, trace_seeds
from periodic_maps import Duffing, Family, VanDerPol

SETTINGS = ContinuationSettings(dense_per_period=32, ds_max=0.05)


def brute_force(dmap: Duffing, z, periods: int, samples: int = 16):
    """(final state, Poincare samples of the last ``samples`` periods, half range of x over
    the last period) after ``periods`` forcing periods from z."""
    r = dmap.integrator(z)
    poincare = []
    for n in range(1, periods + 1):
        r.integrate(n * dmap.period)
        assert r.successful()
        if n > periods - samples:
            poincare.append(r.y.copy())
    last = dmap(r.y, 1, dense_per_period=64).dense
    return r.y.copy(), np.array(poincare), 0.5 * np.ptp(last[:, 0])


def settle(dmap: Duffing, z, max_periods: int, chunk: int = 16):
    """(final state, last ``chunk`` Poincare samples, their period k) of a brute-force run
    from z, stopped once :func:`period_of` decides (k = 0: undecided after max_periods)."""
    r = dmap.integrator(z)
    scale = np.ptp(dmap(z, 1, dense_per_period=32).dense, axis=0)
    n, k = 0, 0
    while n < max_periods and not k:
        poincare = []
        for _ in range(chunk):
            n += 1
            r.integrate(n * dmap.period)
            assert r.successful()
            poincare.append(r.y.copy())
        poincare = np.array(poincare)
        k = period_of(poincare, scale)
    return r.y.copy(), poincare, k


def period_of(poincare: np.ndarray, scale: np.ndarray, converged: float = 1e-9,
              split: float = 1e-5) -> int:
    """The period k in 1, 2, 4, 8 of the samples, 0 while undecided.

    k is the smallest with P[n] = P[n - k] to ``converged`` x each coordinate's range over
    the orbit (``scale``), provided every smaller candidate differs by at least ``split`` x
    the range: a period-1 orbit approached with a multiplier near -1 alternates about it, so
    its samples repeat after two periods long before they do after one.
    """
    d = {k: (np.abs(poincare[k:] - poincare[:-k]) / scale).max() for k in (1, 2, 4, 8)}
    for k in (1, 2, 4, 8):
        if d[k] <= converged:
            return k if all(d[j] >= split for j in (1, 2, 4) if j < k) else 0
    return 0


# --- the linear oscillator: closed forms ------------------------------------------------------

LINEAR = Duffing(delta=0.2, alpha=1.0, beta=0.0, gamma=1.0, omega=0.5)


@pytest.fixture(scope="module")
def linear_branch():
    return trace_branch(Family(LINEAR, "omega"), "omega", np.zeros(2), 0.5, 2.0, periods=1,
                        settings=SETTINGS)


class FromZeroFamily(Family):
    """The family with no system below p = 0 (as dx < -0.5 has none: the vehicle would be
    off the beam)."""

    def period_map(self, p):
        if p < 0:
            raise ValueError(f"{self.parameter} = {p} < 0")
        return super().period_map(p)


def test_a_branch_starts_at_the_end_of_the_parameters_domain():
    # the derivative in the parameter is one-sided there; the response is linear in gamma
    branch = trace_branch(FromZeroFamily(LINEAR, "gamma"), "gamma", np.zeros(2), 0.0, 1.0,
                          periods=1, settings=SETTINGS)
    assert branch.stop_reason == "bound" and branch.values[0] == 0.0
    assert branch.values[-1] == pytest.approx(1.0)
    expected = branch.values * abs(linear_response(LINEAR.omega)) / LINEAR.gamma
    assert np.allclose(branch.amplitude[:, 0], expected, rtol=1e-7, atol=1e-9)


def linear_response(omega):
    """x(t) = Re(gamma H e^{i omega t}), H = 1 / (1 - omega^2 + i delta omega)."""
    return LINEAR.gamma / (1 - omega**2 + 1j * LINEAR.delta * omega)


def test_linear_frequency_response_is_the_closed_form(linear_branch):
    br = linear_branch
    assert br.stop_reason == "bound" and br.values[0] == 0.5 and br.values[-1] == 2.0
    assert br.values.size > 20 and not br.points
    H = linear_response(br.values)
    exact = np.c_[H.real, (1j * br.values * H).real]  # the orbit's state at t = 0
    assert np.abs(br.states - exact).max() <= 1e-9 * np.abs(H).max()
    # the amplitude from the spectrally refined dense record (32 samples a period)
    assert np.allclose(br.amplitude[:, 0], np.abs(H), rtol=1e-7, atol=0)
    # it passes the resonance: the peak lies at omega = sqrt(1 - delta^2/2)
    assert br.values.min() < np.sqrt(1 - LINEAR.delta**2 / 2) < br.values.max()


def test_linear_multipliers_are_exp_of_T_eigenvalues(linear_branch):
    A = np.array([[0.0, 1.0], [-1.0, -LINEAR.delta]])
    for omega, mu in zip(linear_branch.values[::7], linear_branch.multipliers[::7]):
        exact = np.linalg.eigvals(expm(A * 2 * np.pi / omega))
        exact = exact[np.argsort(-np.abs(exact), kind="stable")]
        assert np.abs(np.sort_complex(mu) - np.sort_complex(exact)).max() <= 1e-8
    assert linear_branch.stable.all()


# --- the hardening Duffing oscillator: folds and harmonic balance --------------------------

HARDENING = Duffing(delta=0.1, alpha=1.0, beta=0.2, gamma=0.3, omega=0.5)


@pytest.fixture(scope="module")
def hardening_branch():
    z = HARDENING(np.zeros(2), 200).state
    return trace_branch(Family(HARDENING, "omega"), "omega", z, 0.5, 2.5, periods=1,
                        settings=SETTINGS)


def test_hardening_branch_has_two_folds_and_an_unstable_middle(hardening_branch):
    br = hardening_branch
    folds = [p for p in br.points if p.kind == "fold"]
    assert [p.kind for p in br.points] == ["fold", "fold"]
    upper, lower = folds  # along the arclength: up the resonance peak, back along the middle
    assert upper.parameter > lower.parameter
    for p in folds:
        assert abs(p.critical - 1) < 1e-6
    between = slice(upper.index + 1, lower.index + 1)
    assert not br.stable[between].any()
    assert br.stable[:upper.index + 1].all() and br.stable[lower.index + 1:].all()
    assert np.all(np.diff(br.values[:upper.index + 1]) > 0)
    assert np.all(np.diff(br.values[between]) < 0)


def test_folds_agree_with_brute_force_up_and_down_sweeps(hardening_branch):
    upper, lower = (p.parameter for p in hardening_branch.points)
    step = 0.01  # the sweeps' resolution
    grid = np.round(np.arange(1.10, 1.42 + step / 2, step), 10)

    def sweep(values):
        z, amplitudes = np.zeros(2), []
        for omega in values:
            z, _, a = brute_force(HARDENING.with_(omega=float(omega), rtol=1e-10, atol=1e-11),
                                  z, 150)
            amplitudes.append(a)
        return np.array(amplitudes)

    def jump(values, amplitudes):
        ratio = amplitudes[1:] / amplitudes[:-1]
        i = np.flatnonzero((ratio > 1.5) | (ratio < 1 / 1.5))
        assert i.size == 1, (values, amplitudes)
        return values[i[0]], values[i[0] + 1]

    before, after = jump(grid, sweep(grid))  # up: falls off the upper branch at its fold
    assert before < upper < after
    before, after = jump(grid[::-1], sweep(grid[::-1]))  # down: jumps up at the lower fold
    assert after < lower < before


def harmonic_balance(omega, d: Duffing):
    """First-order harmonic balance, x = A cos(omega t - phi):
    A^2 [(1 - omega^2 + 3/4 beta A^2)^2 + (delta omega)^2] = gamma^2, the real roots A."""
    c = 0.75 * d.beta
    k = d.alpha - omega**2
    # in u = A^2: c^2 u^3 + 2 c k u^2 + (k^2 + delta^2 omega^2) u - gamma^2 = 0
    roots = np.roots([c * c, 2 * c * k, k * k + (d.delta * omega) ** 2, -d.gamma**2])
    u = roots[np.abs(roots.imag) < 1e-12].real
    return np.sqrt(u[u > 0])


def test_small_amplitude_branch_agrees_with_harmonic_balance(hardening_branch):
    br = hardening_branch
    checked = 0
    for omega, a, stable in zip(br.values, br.amplitude[:, 0], br.stable):
        hb = harmonic_balance(omega, HARDENING)
        if hb.size != 1 or a > 0.3:
            continue
        # what first-order HB leaves out, the third harmonic, beta A^3 / (4 |1 - 9 omega^2|)
        # to leading order: the difference is that (measured: 0.99992 - 1.014 of it here)
        neglected = HARDENING.beta * hb[0] ** 3 / (4 * abs(1 - 9 * omega**2))
        assert abs(a - hb[0]) <= 1.05 * neglected + 1e-10
        assert abs(a - hb[0]) <= 1e-3 * a
        checked += 1
    assert checked >= 10


# --- the softening-hardening (double-well) Duffing cascade ---------------------------------

CASCADE = Duffing(delta=0.3, alpha=-1.0, beta=1.0, gamma=0.20, omega=1.2)  # test_analysis_classify
CASCADE_GRID = np.round(np.arange(0.2000, 0.2900 + 1e-9, 0.0025), 10)


@pytest.fixture(scope="module")
def cascade():
    """The period-1, -2 and -4 branches of the in-well orbit, in gamma, by branch switching."""
    family = Family(CASCADE, "gamma")
    z = CASCADE(np.array([1.0, 0.0]), 200).state
    branches = [trace_branch(family, "gamma", z, 0.20, 0.30, periods=1, settings=SETTINGS)]
    for _ in range(2):
        pd = [p for p in branches[-1].points if p.kind == "period-doubling"][0]
        branches.append(switch_at_doubling(family, "gamma", pd, branches[-1],
                                           settings=SETTINGS))
    return branches


@pytest.fixture(scope="module")
def cascade_settled():
    """Brute force up the grid from (1, 0), the state carried over: the period at each value
    and the settled state there."""
    z, periods, states = np.array([1.0, 0.0]), [], []
    for gamma in CASCADE_GRID:
        z, _, k = settle(CASCADE.with_(gamma=float(gamma), rtol=1e-11, atol=1e-12), z, 4000)
        periods.append(k)
        states.append(z)
    return np.array(periods), np.array(states)


@pytest.fixture(scope="module")
def cascade_sweep(cascade_settled):
    return cascade_settled[0]


def test_period_doublings_lie_between_the_brute_force_period_changes(cascade, cascade_sweep):
    p1, p2, p4 = cascade
    assert [b.periods for b in cascade] == [1, 2, 4]
    first = [p for p in p1.points if p.kind == "period-doubling"][0].parameter
    second = [p for p in p2.points if p.kind == "period-doubling"][0].parameter
    for k, gamma in ((1, first), (2, second)):
        i = np.flatnonzero(cascade_sweep == k)[-1]  # the last grid value of period k
        assert cascade_sweep[i + 1] == 2 * k, cascade_sweep
        assert CASCADE_GRID[i] < gamma < CASCADE_GRID[i + 1]
    assert p1.stable[:p1.points[0].index + 1].all() and not p1.stable[-1]
    assert p2.stable[0] and p2.origin is not None


def test_period_two_branch_is_a_brute_force_attractor(cascade):
    """A point of the switched branch, between the doublings, is the brute-force attractor."""
    p2 = cascade[1]
    i = int(np.argmin(np.abs(p2.values - 0.28)))
    d = CASCADE.with_(gamma=float(p2.values[i]), rtol=1e-11, atol=1e-12)
    _, poincare, _ = brute_force(d, p2.states[i], 400, samples=4)
    assert p2.stable[i]
    scale = np.ptp(d(p2.states[i], 2, dense_per_period=32).dense, axis=0)
    ends = poincare[-2:, :2]
    assert min(np.abs(ends - p2.states[i]).max(axis=1) / scale.max()) <= 1e-8


def test_seeded_from_the_brute_force_period_two_states_the_points_bracket_both_changes(
        cascade_settled):
    """The researcher's route (cvbvs.continuation.seeds): no start from rest, only the
    brute-force attractors.  Seeded from its period-2 run alone, traced both ways until it
    loses stability and switched at its points, the located points lie between the grid
    values of the brute-force changes P1 -> P2 and P2 -> P4, each the period doubling of the
    period-k orbit (the first met along the period-2 branch traced down, where it merges
    with the period-1 orbit, not a fold)."""
    periods, states = cascade_settled
    labels = [f"period-{k}" if k else "undecided" for k in periods]
    seeds = [s for s in seeds_from_labels(CASCADE_GRID, labels, states) if s.periods == 2]
    assert len(seeds) == 1 and seeds[0].run[0] < seeds[0].value < seeds[0].run[1]
    settings = ContinuationSettings(dense_per_period=32, ds_max=0.05, max_unstable=2)
    pairs, failures = trace_seeds(Family(CASCADE, "gamma"), "gamma", seeds, 0.20, 0.30,
                                  settings=settings)
    assert failures == []
    located = [(p.kind, p.periods, p.parameter) for b, _ in pairs for p in b.points]
    for k in (1, 2):
        i = np.flatnonzero(periods == k)[-1]  # the last grid value of period k
        assert periods[i + 1] == 2 * k
        inside = {(kind, j) for kind, j, g in located if CASCADE_GRID[i] < g < CASCADE_GRID[i + 1]}
        # the period-k orbit's doubling, the first met along the period-2 branch traced down
        assert inside == {("period-doubling", k)}, (k, located)
    # the seed's two halves end where they lose stability, not at the grid's ends
    halves = [b for b, origin in pairs if origin is None]
    assert [b.seed["periods"] for b in halves] == [2, 2]
    assert {b.stop_reason for b in halves} <= {"unstable", "bound"}
    assert any(b.stop_reason == "unstable" for b in halves)
    # switched at the period doubling onto the period-4 branch
    assert any(b.periods == 4 and origin is not None for b, origin in pairs)


class PitchforkMap:
    """z1 -> (1 + sinh p) z1 - z1^3, z2 -> z2 / 2: the fixed point z1 = 0 meets the branch
    z1^2 = sinh p at p = 0 (a pitchfork; its multiplier 1 + sinh p passes +1 without a
    fold; sinh, not p, so that no secant step lands exactly on the singular point)."""

    dim = 2
    amplitude_names = ("z1",)

    def __init__(self, p):
        self.p = p

    def __call__(self, z, periods=1, *, jacobian=False, dense_per_period=0):
        from types import SimpleNamespace

        z = np.asarray(z, float)
        z1, p = z[0], self.p
        state = np.array([(1 + np.sinh(p)) * z1 - z1**3, 0.5 * z[1]])
        J = np.array([[1 + np.sinh(p) - 3 * z1**2, 0.0], [0.0, 0.5]])
        dense = np.array([z, state]) if dense_per_period else None
        return SimpleNamespace(state=state, jacobian=J if jacobian else None, dense=dense,
                               status="ok")


class PitchforkFamily:
    dim = 2
    amplitude_names = ("z1",)

    def period_map(self, p):
        return PitchforkMap(float(p))

    def amplitude(self, dense):
        return np.array([np.ptp(dense[:, 0]) / 2])


def test_switch_at_a_branch_point_follows_the_other_branch():
    """Along z1 = 0 from p = -0.5 the pitchfork is located at p = 0 as a branch point; the
    switch lands on z1^2 = sinh p (the closed form), not back on z1 = 0, and its orbits are
    stable (multiplier 1 - 2 sinh p)."""
    from cvbvs.continuation.arclength import switch_at_branch_point

    settings = ContinuationSettings(dense_per_period=1, ds_max=0.05, state_scale=1.0)
    family = PitchforkFamily()
    trivial = trace_branch(family, "p", np.zeros(2), -0.5, 0.5, periods=1, settings=settings)
    (bp,) = trivial.points
    assert bp.kind == "branch-point" and abs(bp.parameter) < 1e-9
    other = switch_at_branch_point(family, "p", bp, trivial, settings=settings)
    assert other.stop_reason == "bound" and len(other) > 5
    z1, p = other.states[:, 0], other.values
    assert np.all(np.abs(z1) > 0) and np.allclose(z1**2, np.sinh(p), rtol=0, atol=1e-10)
    expected = 1 - 2 * np.sinh(p)  # and z2's 0.5: the multipliers come ordered by modulus
    assert np.abs(other.multipliers - expected[:, None]).min(axis=1).max() <= 1e-9
    assert other.stable[1:].all()


# --- the forced van der Pol oscillator: a Neimark-Sacker point ----------------------------

VDP = VanDerPol(eps=0.1, gamma=0.5, omega=1.3)
VDP_GRID = np.round(np.arange(0.92, 1.04 + 1e-9, 0.04), 10)


def test_neimark_sacker_point_lies_where_brute_force_turns_from_torus_to_period_one():
    """Below the point the forced orbit is unstable, a complex pair outside the unit circle,
    and the motion stays on the torus of the free oscillation; above, it is the attractor.
    First-order averaging puts the point where the orbit's amplitude is sqrt(2) (the forced
    response's amplitude at which the negative damping is quenched, independent of omega)."""
    start = np.array([VDP.gamma / (1 - VDP.omega**2), 0.0])  # the linear response
    br = trace_branch(Family(VDP, "gamma"), "gamma", start, 0.5, 1.5, periods=1,
                      settings=SETTINGS)
    assert [p.kind for p in br.points] == ["neimark-sacker"]
    ns = br.points[0]
    assert abs(abs(ns.critical) - 1) < 1e-6 and abs(ns.critical.imag) > 0.5
    assert abs(ns.amplitude[0] - np.sqrt(2)) < VDP.eps * 0.1
    assert not br.stable[:ns.index + 1].any() and br.stable[ns.index + 1:].all()
    kinds = []
    for gamma in VDP_GRID:
        d = VDP.with_(gamma=float(gamma), rtol=1e-10, atol=1e-11)
        z = d(start, 300).state  # off the unstable orbit, or onto the stable one
        _, poincare, k = settle(d, z, 3000)
        spread = np.ptp(poincare[:, 0]) / np.ptp(d(z, 1, dense_per_period=32).dense[:, 0])
        kinds.append("period-1" if k == 1 else "torus" if spread > 1e-2 else "undecided")
    i = kinds.index("period-1")
    assert kinds[:i] == ["torus"] * i and kinds[i:] == ["period-1"] * (len(kinds) - i), kinds
    assert VDP_GRID[i - 1] < ns.parameter < VDP_GRID[i]


def test_branch_point_test_tells_a_crossing_branch_from_a_fold():
    """At a singular M - I: G_lam in its range (another branch crosses) or not (a fold)."""
    from cvbvs.continuation.bifurcations import is_branch_point

    rng = np.random.default_rng(3)
    Q, _ = np.linalg.qr(rng.standard_normal((4, 4)))
    M = np.eye(4) + Q @ np.diag([0.0, -0.5, -0.9, 0.3]) @ Q.T  # multiplier exactly +1
    in_range = (M - np.eye(4)) @ rng.standard_normal(4)
    assert is_branch_point(M, in_range)
    assert not is_branch_point(M, in_range + 0.5 * np.linalg.norm(in_range) * Q[:, 0])
