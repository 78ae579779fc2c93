"""cvbvs trajectories against DOP853 on the independent reference model, and mirror symmetry.

The reference right-hand side (tests/reference_model.py) is derived from Eq. 2 of Zhou et al.
(2016) with the tire force acting on the beam by Newton's third law; it shares no code with
cvbvs.  Errors are measured relative to the oscillation range (max - min) of each coordinate
over the reference trajectory.
"""

import math

import numpy as np
import pytest

import reference_model as rm
from cvbvs.solve.simulate import RunSettings, run, simulate
from verify_helpers import pair, profile, relative_to_range, run_cvbvs, static_state

DENSE = 32  # samples per period in both records
TOL = 1e-8  # relative to the oscillation range


def reference_track(ref, z0, periods, rtol=1e-12):
    t = np.arange(periods * DENSE + 1) * ref.period / DENSE
    Z, _ = rm.integrate(ref, z0, t, rtol=rtol)
    return Z


def compare(system, ref, z0, periods, method, spp, rtol=1e-12):
    Z = reference_track(ref, z0, periods, rtol=rtol)
    res = run_cvbvs(system, z0, periods + 1, method=method, steps_per_period=spp,
                    dense_per_period=DENSE)
    # poincare[k] is z at tau = k T (transient 0): compare with the reference at k T
    err_p = relative_to_range(res.poincare, Z[::DENSE], Z)
    err_d = relative_to_range(res.dense[:periods * DENSE + 1], Z, Z)
    return err_p, err_d, res


# literal: omega = 1.95 (tau units), stiff: integrate 2 periods only (~1e5 DOP853 evaluations)
# light-beam: omega = 1.95, stiffer (wheel hop near 958 in tau units): 2 periods
# diagnostic: omega = 1.95 pi^2, strongly nonlinear (cubic foundation force >> linear)
CASES = {
    "literal": dict(omega=1.95, periods=2),
    "light-beam": dict(omega=1.95, periods=2),
    "diagnostic": dict(omega=1.95 * math.pi**2, periods=15),
}


def diagnostic_start(m):
    """A nonzero start for the diagnostic profile: the beam bent, the vehicle displaced."""
    z0 = np.zeros(2 * m)
    z0[:4] = [1.5e-4, 2.4e-4, 3e-4, -9e-5]
    z0[m + 2] = 5e-4  # y_b1'
    return z0


@pytest.mark.parametrize("name", ["literal", "light-beam"])
def test_etdrk4_matches_dop853_from_static_equilibrium(name):
    case = CASES[name]
    system, ref = pair(profile(name), case["omega"])
    z0 = static_state(ref)  # our own Newton solution (gravity 'paper' + F0)
    err_p, err_d, res = compare(system, ref, z0, case["periods"], "etdrk4", 2048)
    # measured: literal 9.2e-10 / 1.5e-9, light-beam 7.9e-10 / 1.4e-9 (Poincare / dense)
    assert err_p.max() <= TOL, err_p
    assert err_d.max() <= TOL, err_d


@pytest.mark.parametrize("method, spp", [("etdrk4", 4096), ("rk4", 4096)])
def test_diagnostic_matches_dop853_from_given_state(method, spp):
    # measured (Poincare / dense): etdrk4 4096 ~4e-10 / ~5e-10 (2048 gives 4.4e-9 / 7.3e-9,
    # too close to the tolerance); rk4 4096 1.05e-9 / 8.0e-9
    case = CASES["diagnostic"]
    system, ref = pair(profile("diagnostic"), case["omega"])
    z0 = diagnostic_start(ref.m)
    err_p, err_d, res = compare(system, ref, z0, case["periods"], method, spp)
    assert np.array_equal(res.poincare[0], z0)
    assert err_p.max() <= TOL, err_p
    assert err_d.max() <= TOL, err_d


def test_initial_static_is_our_static_equilibrium():
    for name in ("literal", "light-beam"):
        for kw in ({}, {"kbN": 1e12, "n_modes": 3, "b": 0.3}):
            system, ref = pair(profile(name), 1.95, **kw)
            res = run(system, RunSettings(transient_periods=0, sampled_periods=1,
                                          steps_per_period=64, dense_per_period=8))
            q = ref.static_equilibrium()
            np.testing.assert_allclose(res.poincare[0][:ref.m], q, rtol=0,
                                       atol=1e-12 * np.abs(q).max())
            assert np.all(res.poincare[0][ref.m:] == 0)


def test_simulate_is_assemble_plus_run():
    # the one-call API builds the same system as coefficients -> assemble
    p = profile("diagnostic")
    omega = 1.95 * math.pi**2
    a = simulate(p, omega=omega, transient_periods=1, sampled_periods=2, steps_per_period=2048,
                 dense_per_period=32, initial="zero")
    system, ref = pair(p, omega)
    z0 = np.zeros(2 * ref.m)
    Z = reference_track(ref, z0, 3)
    # poincare[k] is at tau = (1 + k) T
    assert relative_to_range(a.poincare, Z[DENSE::DENSE][:2], Z).max() < TOL


# --- mirror symmetry ---------------------------------------------------------------------------
# phi_r(1 - x) = sin(r pi - r pi x) = (-1)^(r+1) phi_r(x): mirroring b -> 1-b and x0 -> 1-x0
# maps a solution to one with the same vehicle motion and the even beam modes negated.  The
# cubic tensor T_jikl is invariant because it vanishes unless j+i+k+l is even.

def mirror_sign(m):
    sign = np.ones(m)
    sign[2:] = [(-1) ** (r + 1) for r in range(1, m - 1)]
    return np.concatenate([sign, sign])


@pytest.mark.parametrize("name, omega, n, b, x0, periods", [
    ("diagnostic", 1.95 * math.pi**2, 4, 0.25, 0.4, 12),
    ("diagnostic", 1.95 * math.pi**2, 3, 0.3, 0.5, 12),
    ("literal", 1.95, 3, 0.25, 0.45, 6),
])
def test_mirror_symmetry(name, omega, n, b, x0, periods):
    p = profile(name)
    sa, ra = pair(p, omega, n_modes=n, b=b, x0=x0)
    sb, rb = pair(p, omega, n_modes=n, b=1 - b, x0=1 - x0)
    z0 = static_state(ra)
    if name == "diagnostic":  # equilibrium is 0 there: start off it
        z0 = np.zeros(2 * ra.m)
        z0[:ra.m] = np.linspace(1e-4, -1e-4, ra.m)
    S = mirror_sign(ra.m)
    a = run_cvbvs(sa, z0, periods, steps_per_period=512)
    b_ = run_cvbvs(sb, S * z0, periods, steps_per_period=512)
    rng = a.dense.max(0) - a.dense.min(0)
    err = (np.abs(S * a.dense - b_.dense) / rng).max(0)
    assert err.max() <= 1e-9, err
    # and the odd-mode/vehicle coordinates really are unchanged, the even ones flipped
    assert np.abs(a.dense[:, 3]).max() > 0


# --- slow, stronger variants -----------------------------------------------------------------

@pytest.mark.slow
@pytest.mark.parametrize("name, periods, spp", [("literal", 6, 4096), ("light-beam", 4, 4096),
                                                 ("diagnostic", 20, 8192)])
def test_long_trajectories_tighter_reference(name, periods, spp):
    # n = 4 modes, vehicle off the quarter point; the diagnostic's higher modes make it much
    # harder than at n = 2 (ETDRK4 error 2.8e-7 at 2048 steps over 20 periods)
    omega = CASES[name]["omega"]
    system, ref = pair(profile(name), omega, n_modes=4, b=0.3)
    z0 = static_state(ref) if name != "diagnostic" else diagnostic_start(ref.m)
    # two DOP853 references (rtol 1e-12 and 1e-13) bound the reference's own error
    Z12 = reference_track(ref, z0, periods, rtol=1e-12)
    Z13 = reference_track(ref, z0, periods, rtol=1e-13)
    assert relative_to_range(Z12, Z13, Z13).max() < 1e-9
    res = run_cvbvs(system, z0, periods + 1, steps_per_period=spp, dense_per_period=DENSE)
    err_p = relative_to_range(res.poincare, Z13[::DENSE], Z13)
    err_d = relative_to_range(res.dense[:periods * DENSE + 1], Z13, Z13)
    assert err_p.max() <= TOL and err_d.max() <= TOL, (err_p, err_d)
