"""Linear limits: closed-form harmonic response, natural frequencies, and the measured numbers
of shared/REPRODUCTION-NOTES.md.

The linear matrices are our own symmetric physical form (reference_model): M = diag(m1, m2,
int phi_i phi_j), K and C from a tire element on d = y1 - yb(b) and a suspension element on
e = y2 - y1 (K = kt1 grad d grad d^T + ks1 grad e grad e^T + beam block), not the
inertia (block-triangular) form cvbvs assembles.
"""

import math

import numpy as np
import pytest
import scipy.linalg

import reference_model as rm
from cvbvs.model.dimensionless import coefficients, report
from cvbvs.model.system import assemble, linearise, static_equilibrium
from cvbvs.model.profile import load_profile
from cvbvs.solve.simulate import RunSettings, run
from verify_helpers import pair, profile, relative_to_range, run_cvbvs

# --- 2. steady-state harmonic response of the linear system ---------------------------------


def first_order(ref, K=None):
    M, C = ref.mass_matrix(), ref.damping_matrix()
    K = ref.stiffness_matrix() if K is None else K
    m = ref.m
    return np.block([[np.zeros((m, m)), np.eye(m)],
                     [-np.linalg.solve(M, K), -np.linalg.solve(M, C)]])


def harmonic_amplitude(ref):
    """Complex Y with q_dyn(tau) = Im(Y exp(i omega tau)) for the load fp sin(omega tau):
    (K - omega^2 M + i omega C) Y = F (the standard frequency-response solution)."""
    w = ref.omega
    H = ref.stiffness_matrix() - w**2 * ref.mass_matrix() + 1j * w * ref.damping_matrix()
    return np.linalg.solve(H, ref.dynamic_force().astype(complex))


def fit_harmonic(res, dpp):
    """Mean and complex amplitude (Im convention) of each column of the dense record.

    Sample k sits at tau = (N + k/dpp) T, i.e. at forcing phase 2 pi k / dpp; a DFT over whole
    periods separates the mean and the fundamental exactly for a trigonometric polynomial.
    """
    D = res.dense
    k = np.arange(D.shape[0])
    e = np.exp(-2j * np.pi * k / dpp)
    mean = D.mean(axis=0)
    c1 = 2.0 * (e[:, None] * D).mean(axis=0)  # z ~ mean + Re(c1 e^{i theta})
    Y = 1j * c1  # Re(c1 e^{i theta}) = Im(i c1 e^{i theta})
    fitted = mean + np.real(c1[None, :] * np.conj(e)[:, None])
    return mean, Y, np.abs(D - fitted).max(axis=0)


LINEAR_CASES = [
    # (profile, omega in tau units or None = the first damped natural frequency, label)
    ("literal", 1.95, "literal at omega = 1.95"),
    ("literal", "mode1", "literal at the sprung-mass mode (y2 lags 57 deg)"),
    ("diagnostic", "mode1", "diagnostic (kb1 = 0, light damping) at its first mode"),
]


@pytest.mark.parametrize("name, omega, label", LINEAR_CASES, ids=[c[2] for c in LINEAR_CASES])
def test_linear_steady_state_matches_closed_form(name, omega, label):
    p = profile(name, linear=True)
    over = {"kbN": 0.0}
    if omega == "mode1":
        ref0 = rm.from_profile(p, omega=1.0, **over)
        lam = np.linalg.eigvals(first_order(ref0))
        lam = lam[lam.imag > 0]
        omega = float(np.sort(lam.imag)[0])  # first damped natural frequency
    system, ref = pair(p, omega, **over)
    assert ref.kt2 == ref.ks2 == ref.ct2 == ref.cs2 == ref.kbN == 0.0

    lam = np.linalg.eigvals(first_order(ref))
    decay = -lam.real.max()  # slowest decay rate
    assert decay > 0
    T = ref.period
    n_trans = int(math.ceil(34.0 / (decay * T)))  # transient decayed by e^-34 ~ 2e-15
    dpp, spp = 32, 2048  # at 512 the tiny y_b2 velocity (2e-10) is off by 1.8e-5 (literal)
    res = run(system, RunSettings(transient_periods=n_trans, sampled_periods=2,
                                  steps_per_period=spp, dense_per_period=dpp,
                                  initial="static"))
    assert res.status == "ok"
    m = ref.m
    mean, Y_cv, resid = fit_harmonic(res, dpp)

    Y = harmonic_amplitude(ref)
    Y_full = np.concatenate([Y, 1j * ref.omega * Y])  # velocities: d/dtau of Im(Y e^{iwt})
    rel = np.abs(Y_cv - Y_full) / np.abs(Y_full)
    assert rel.max() <= 1e-6, rel
    # phase separately (radians), for the report
    dphase = np.abs(np.angle(Y_cv / Y_full))
    assert dphase.max() <= 1e-6, dphase
    # mean = our static solution (gravity 'paper' + F0 on literal; zero on diagnostic)
    q_s = np.linalg.solve(ref.stiffness_matrix(), ref.static_force())
    np.testing.assert_allclose(mean[:m], q_s, rtol=0, atol=1e-6 * np.abs(Y).max())
    assert np.abs(mean[m:]).max() <= 1e-6 * np.abs(Y_full[m:]).max()
    # and nothing but the mean and the fundamental is left in the record
    assert (resid / np.abs(Y_full)).max() <= 1e-6


def test_near_resonance_case_really_has_a_phase_lag():
    # guards LINEAR_CASES: at the first mode the response lags the load by ~90 deg in y2
    p = profile("diagnostic", linear=True)
    ref = rm.from_profile(p, omega=1.0, kbN=0.0)
    lam = np.linalg.eigvals(first_order(ref))
    ref = ref.with_(omega=float(np.sort(lam[lam.imag > 0].imag)[0]))
    Y = harmonic_amplitude(ref)
    assert 0.3 < abs(np.angle(Y[2])) < math.pi - 0.3


# --- 6. natural frequencies ------------------------------------------------------------------


def undamped_frequencies(ref, q=None):
    """sqrt of the generalized eigenvalues of (K_tangent, M), our symmetric matrices."""
    K = ref.stiffness_matrix() if q is None else ref.tangent_stiffness(q)
    assert np.allclose(K, K.T, rtol=0, atol=1e-12 * np.abs(K).max())
    w2 = scipy.linalg.eigh(K, ref.mass_matrix(), eigvals_only=True)
    assert np.all(w2 > 0)
    return np.sqrt(np.sort(w2))


@pytest.mark.parametrize("name", ["literal", "light-beam", "diagnostic"])
@pytest.mark.parametrize("n, b", [(2, 0.25), (3, 0.37), (5, 0.61)])
def test_undamped_natural_frequencies(name, n, b):
    p = profile(name, undamped=True, unloaded=True)
    system, ref = pair(p, 1.0, n_modes=n, b=b, f0=0.0)
    lin = linearise(system)
    assert np.all(lin.q_static == 0)
    want = undamped_frequencies(ref)
    np.testing.assert_allclose(lin.frequencies, want, rtol=1e-10)
    assert np.abs(lin.damping_ratios).max() < 1e-8


STATIC_CASES = {
    # diagnostic + weight: kb1 = 0, the cubic foundation carries the static load alone
    "diagnostic-weight": ("diagnostic", {"options": {"gravity": "paper"}}, {}),
    # literal with kbN from the paper's swept range and a stronger load
    "literal-kbN1e12": ("literal", {"load": {"table1_load": 2.0e6}}, {"kbN": 1e12}),
    # gravity on the masses, stiffened cubic tire and suspension so they matter
    "light-beam-full": ("light-beam", {"options": {"gravity": "full"},
                                       "vehicle": {"ks2": 3e12, "kt2": 4e13},
                                       "beam": {"kb1": 0.0}}, {"kbN": 1e10}),
}


@pytest.mark.parametrize("case", list(STATIC_CASES))
def test_tangent_frequencies_at_a_nonlinear_static_deflection(case):
    name, sections, over = STATIC_CASES[case]
    p = profile(name, undamped=True, **sections)
    system, ref = pair(p, 1.0, n_modes=3, b=0.3, x0=0.55, **over)
    q_ref = ref.static_equilibrium()
    # the cubic terms really matter at this deflection (else the test would be linear)
    lin_only = np.linalg.solve(ref.stiffness_matrix(), ref.static_force())
    assert np.abs(lin_only - q_ref).max() > 1e-3 * np.abs(q_ref).max()
    q_cv = static_equilibrium(system)
    np.testing.assert_allclose(q_cv, q_ref, rtol=0, atol=1e-11 * np.abs(q_ref).max())
    lin = linearise(system)
    want = undamped_frequencies(ref, q_ref)
    np.testing.assert_allclose(lin.frequencies, want, rtol=1e-9)
    assert not np.allclose(want, undamped_frequencies(ref), rtol=1e-3)


def test_damped_eigenvalues_literal_match_reference():
    # the full damped linearisation about the (nonlinear) static equilibrium
    p = profile("literal")
    system, ref = pair(p, 1.95)
    q = ref.static_equilibrium()
    lam = np.linalg.eigvals(first_order(ref, ref.tangent_stiffness(q)))
    lam = lam[lam.imag > 0]
    lam = lam[np.argsort(np.abs(lam))]
    np.testing.assert_allclose(linearise(system).eigenvalues, lam, rtol=1e-10)


# --- REPRODUCTION-NOTES.md, "Measured: the printed parameters do not give the printed dynamics"


def test_reproduction_notes_numbers():
    p = load_profile("literal")
    assert p.geometry["n_modes"] == 2 and p.geometry["b"] == 0.25
    r = report(p)
    ref = rm.from_profile(p)
    # our own evaluation of the same numbers from the SI values
    assert r["Omega_rad_s"] == pytest.approx(ref.Omega, rel=1e-14)
    assert r["kbL"] == pytest.approx(ref.kbL, rel=1e-13)
    assert r["kbN"] == pytest.approx(ref.kbN, rel=1e-13)
    assert r["mu"] == pytest.approx(ref.mu2, rel=1e-14)
    assert r["omega_of_omega0"] == pytest.approx(ref.omega, rel=1e-14)
    # and the values the notes print (to their printed precision)
    assert abs(r["Omega_rad_s"] - 3.3214) < 5e-5
    assert abs(r["kbL"] - 71984) < 0.5
    assert abs(r["kbN"] - 1.46e6) < 0.005e6
    assert abs(r["mu"] - 1.63) < 0.005
    assert abs(r["omega_of_omega0"] - 37.8) < 0.05
    lam = linearise(assemble(coefficients(p))).eigenvalues
    im = np.sort(lam.imag)
    np.testing.assert_allclose(im[:2], [11.2, 89.9], atol=0.05)
    np.testing.assert_allclose(im[2:], [269, 288], atol=0.5)


def test_eq4_sign_is_unstable_with_growth_rate_11():
    p = load_profile("literal").replace(options={"interaction_sign": "eq4"})
    lin = linearise(assemble(coefficients(p)))
    assert not lin.stable
    assert abs(lin.eigenvalues.real.max() - 11) < 0.5  # REPRODUCTION-NOTES: "real part +11"
    # independently: Eq. 4's second form puts +(m1 y1'' + m2 y2'') on the beam, so the beam
    # rows read Mb yb'' - (mu1 y1'' + mu2 y2'') phi(b) + cb Mb yb' + (S + kbL Mb) yb
    # + kbN P(yb) = -W phi(b) + f phi(x0); the vehicle rows are unchanged
    ref = rm.from_profile(p.replace(options={"interaction_sign": "newton"}))
    m = ref.m
    M = ref.mass_matrix()
    M[2:, 0] = -ref.mu1 * ref.phi_b
    M[2:, 1] = -ref.mu2 * ref.phi_b
    q = lin.q_static  # the static state is the same as with Newton's sign (no inertia)
    np.testing.assert_allclose(q, ref.static_equilibrium(), rtol=0,
                               atol=1e-12 * np.abs(q).max())
    # tangent stiffness and damping: vehicle rows as before (tire + suspension), beam rows
    # without the tire (it reaches the beam only through the inertia term)
    K = ref.tangent_stiffness(q)
    C = ref.damping_matrix()
    u = ref.phiq @ q[2:]
    K[2:, :] = 0.0
    C[2:, :] = 0.0
    K[2:, 2:] = ref.Sb + ref.kbL * ref.Mb + 3 * ref.kbN * ref.phiq.T @ (
        (ref.wq * u**2)[:, None] * ref.phiq)
    C[2:, 2:] = ref.cb * ref.Mb
    A = np.block([[np.zeros((m, m)), np.eye(m)],
                  [-np.linalg.solve(M, K), -np.linalg.solve(M, C)]])
    lam = np.linalg.eigvals(A)
    lam = lam[lam.imag >= 0]
    lam = lam[np.argsort(np.abs(lam))]
    np.testing.assert_allclose(lin.eigenvalues, lam, rtol=1e-9)


# --- ETDRK4 on a linear, unforced system: exact up to round-off --------------------------------


@pytest.mark.parametrize("name", ["literal", "light-beam", "diagnostic"])
def test_etdrk4_is_exact_on_the_linear_undamped_system(name):
    # cvbvs.solve.integrate: "the stiff linear modes ... are integrated exactly".  With every cubic
    # term, damper and load off, ETDRK4's step is z -> exp(hA) z, so the only error is the
    # accuracy of exp(hA).  Exact solution by modal superposition of our own eigh(K, M):
    # q(t) = Phi (cos(w t) a + sin(w t)/w b), a = Phi^T M q0, b = Phi^T M v0.
    # Measured with the same kernel and scipy.linalg.expm: 1.2e-12 .. 1e-11.
    omega = 1.95 * math.pi**2 if name == "diagnostic" else 1.95
    p = profile(name, undamped=True, linear=True, unloaded=True)
    system, ref = pair(p, omega, kbN=0.0, fp=0.0, f0=0.0)
    M, K = ref.mass_matrix(), ref.stiffness_matrix()
    w2, Phi = scipy.linalg.eigh(K, M)
    w = np.sqrt(w2)
    m = ref.m
    z0 = np.zeros(2 * m)
    z0[:m] = np.linspace(1, -0.5, m) * 1e-4
    z0[m:] = np.linspace(-0.3, 0.7, m) * 1e-4 * w.min()
    a, b = Phi.T @ M @ z0[:m], Phi.T @ M @ z0[m:]
    periods, dpp = 10, 32
    t = np.arange(periods * dpp)[:, None] * ref.period / dpp
    Z = np.hstack([(np.cos(w * t) * a + np.sin(w * t) / w * b) @ Phi.T,
                   (-w * np.sin(w * t) * a + np.cos(w * t) * b) @ Phi.T])
    res = run_cvbvs(system, z0, periods, steps_per_period=512, dense_per_period=dpp)
    err = relative_to_range(res.dense, Z, Z)
    assert err.max() <= 1e-10, err


@pytest.mark.slow
@pytest.mark.parametrize("name, n, b, x0", [("literal", 4, 0.3, 0.55), ("light-beam", 3, 0.7, 0.2),
                                            ("diagnostic", 5, 0.41, 0.5)])
def test_linear_steady_state_more_modes(name, n, b, x0):
    p = profile(name, linear=True)
    over = dict(kbN=0.0, n_modes=n, b=b, x0=x0)
    ref0 = rm.from_profile(p, omega=1.0, **over)
    lam = np.linalg.eigvals(first_order(ref0))
    for omega in (0.7 * np.sort(lam[lam.imag > 0].imag)[0],
                  float(np.sort(lam[lam.imag > 0].imag)[1])):
        system, ref = pair(p, float(omega), **over)
        decay = -np.linalg.eigvals(first_order(ref)).real.max()
        n_trans = int(math.ceil(34.0 / (decay * ref.period)))
        res = run(system, RunSettings(transient_periods=n_trans, sampled_periods=2,
                                      steps_per_period=4096, dense_per_period=32))
        _, Y_cv, _ = fit_harmonic(res, 32)
        Y = harmonic_amplitude(ref)
        Y_full = np.concatenate([Y, 1j * ref.omega * Y])
        assert (np.abs(Y_cv - Y_full) / np.abs(Y_full)).max() <= 1e-6
