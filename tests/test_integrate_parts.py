"""Pieces of the integrator checked against independent implementations."""

import sys

import numpy as np
import pytest
import scipy.linalg

from cvbvs.solve import aot
from cvbvs.model.dimensionless import coefficients
from cvbvs.solve.integrate import expm, kernel, phi_functions
from cvbvs.model.system import assemble
from cvbvs.model.profile import load_profile


@pytest.mark.parametrize("profile", ["literal", "light-beam", "diagnostic"])
@pytest.mark.parametrize("spp", [64, 512, 4096])
def test_expm_matches_scipy_on_the_model_matrices(profile, spp):
    s = assemble(coefficients(load_profile(profile), omega=1.95))
    Z = s.first_order_matrix() * s.period / spp
    ref = scipy.linalg.expm(Z)
    # both are scaling-and-squaring methods; on these badly scaled matrices they agree to ~1e-12
    assert np.abs(expm(Z) - ref).max() <= 1e-11 * np.abs(ref).max()


def test_phi_functions_against_their_series_for_a_scalar_and_a_defective_matrix():
    import math

    z = -3.7
    e, p1, p2, p3 = (x[0, 0] for x in phi_functions(np.array([[z]])))
    assert e == pytest.approx(math.exp(z), rel=1e-14)
    assert p1 == pytest.approx((math.exp(z) - 1) / z, rel=1e-13)
    assert p2 == pytest.approx((math.exp(z) - 1 - z) / z**2, rel=1e-12)
    assert p3 == pytest.approx((math.exp(z) - 1 - z - z**2 / 2) / z**3, rel=1e-11)
    # a Jordan block: phi_k(J) = sum_j J^j/(j+k)!, exact for nilpotent J (J^2 = 0)
    J = np.array([[0.0, 1.0], [0.0, 0.0]])
    _, q1, q2, q3 = phi_functions(J)
    for k, q in ((1, q1), (2, q2), (3, q3)):
        expected = np.eye(2) / math.factorial(k) + J / math.factorial(k + 1)
        np.testing.assert_allclose(q, expected, rtol=1e-14, atol=1e-16)


def test_ahead_of_time_kernel_gives_the_jit_result(tmp_path, monkeypatch):
    from cvbvs.solve.kernels import integrate_steps as jit_kernel
    from cvbvs.solve.simulate import RunSettings, run

    aot.build(tmp_path)
    module = aot.load(tmp_path)
    assert module is not None
    s = assemble(coefficients(load_profile("diagnostic")))
    settings = RunSettings(transient_periods=10, sampled_periods=10, steps_per_period=256)
    results = {}
    for name, fn in (("aot", module.integrate_steps), ("jit", jit_kernel)):
        monkeypatch.setattr("cvbvs.solve.integrate.kernel", lambda fn=fn, name=name: (fn, name))
        results[name] = run(s, settings).poincare
    # the same bits: the host build and the JIT compile the same operations, in order
    np.testing.assert_array_equal(results["aot"], results["jit"])
    # and the state-and-tangent-matrix kernel of shooting
    from cvbvs.solve.kernels import integrate_variational as jit_variational
    from cvbvs.solve.shooting import PeriodMap

    z0 = run(s, settings).final_state
    jacobians = {}
    for name, fn in (("aot", module.integrate_variational), ("jit", jit_variational)):
        monkeypatch.setattr("cvbvs.solve.integrate.variational_kernel",
                            lambda fn=fn, name=name: (fn, name))
        jacobians[name] = PeriodMap(s, steps_per_period=256)(z0, jacobian=True).jacobian
    np.testing.assert_array_equal(jacobians["aot"], jacobians["jit"])
    # a build of other source is not served, nor one for another processor
    name = aot.module_name()
    monkeypatch.setattr(aot, "module_name", lambda: "_cvbvs_kernels_000000000000")
    assert aot.load(tmp_path) is None
    monkeypatch.setattr(aot, "module_name", lambda: name)
    monkeypatch.delitem(sys.modules, name)
    assert aot.load(tmp_path) is not None
    monkeypatch.delitem(sys.modules, name)
    monkeypatch.setattr(aot, "host_processor", lambda: "another processor")
    assert aot.load(tmp_path) is None


def test_kernel_choice_falls_back_to_jit_without_a_build(monkeypatch, tmp_path):
    monkeypatch.setenv(aot.ENV_VAR, str(tmp_path))
    kernel.cache_clear()
    try:
        assert kernel()[1] == "jit"
    finally:
        kernel.cache_clear()
