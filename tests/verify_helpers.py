"""Shared set-up for the verification tests: the cvbvs side and the reference side of a point.

Only the public cvbvs API is used here.  Every expected value in the tests comes from
``reference_model`` (our own physics) or from closed forms, never from cvbvs.
"""

from __future__ import annotations

import math

import numpy as np

import reference_model as rm
from cvbvs.model.dimensionless import coefficients
from cvbvs.model.system import assemble
from cvbvs.model.profile import load_profile
from cvbvs.solve.simulate import RunSettings, run

#: Dampers of the beam and the vehicle, all set to zero by ``undamped``.
DAMPERS = dict(beam={"cb": 0.0}, vehicle={"cs1": 0.0, "cs2": 0.0, "ct1": 0.0, "ct2": 0.0})
#: Cubic springs, all set to zero by ``linear``.
CUBICS = dict(beam={"kb2": 0.0}, vehicle={"ks2": 0.0, "kt2": 0.0, "cs2": 0.0, "ct2": 0.0})


def profile(name: str, *, undamped=False, linear=False, unloaded=False, **sections):
    """A built-in profile with omega measured in tau units (option omega_unit = 'Omega').

    ``undamped`` zeroes every damper, ``linear`` every cubic coefficient (and the kbN
    override, via the caller passing kbN=0), ``unloaded`` removes F0 and gravity.
    """
    p = load_profile(name)
    updates: dict[str, dict] = {"options": {"omega_unit": "Omega"}}

    def merge(extra):
        for sec, vals in extra.items():
            updates.setdefault(sec, {}).update(vals)

    if undamped:
        merge(DAMPERS)
    if linear:
        merge(CUBICS)
    if unloaded:
        merge({"load": {"table1_load": 0.0}, "options": {"gravity": "off"}})
    merge(sections)
    p = p.replace(**updates)
    if linear and "kbN" in p.dimensionless:
        d = dict(p.dimensionless)
        d["kbN"] = 0.0
        p = p.replace(dimensionless=d)
    return p


def pair(p, omega: float, **overrides):
    """(cvbvs System, reference model) of one point; ``omega`` in tau units."""
    system = assemble(coefficients(p, omega=omega, **overrides))
    ref = rm.from_profile(p, omega=omega, **overrides)
    assert math.isclose(system.omega_tau, ref.omega, rel_tol=1e-15)
    return system, ref


def run_cvbvs(system, z0, periods, *, method="etdrk4", steps_per_period=2048,
              dense_per_period=32, transient=0):
    res = run(system, RunSettings(transient_periods=transient, sampled_periods=periods,
                                  steps_per_period=steps_per_period,
                                  dense_per_period=dense_per_period, method=method,
                                  initial="given",
                                  initial_state=tuple(float(v) for v in z0)))
    assert res.status == "ok"
    return res


def static_state(ref):
    """z0 = (q_static, 0) from the reference model's own Newton solve."""
    return np.concatenate([ref.static_equilibrium(), np.zeros(ref.m)])


def relative_to_range(a, b, reference_track):
    """max over samples of |a - b| / (max - min of the reference track), per coordinate."""
    rng = reference_track.max(axis=0) - reference_track.min(axis=0)
    assert np.all(rng > 0)
    return (np.abs(np.asarray(a) - np.asarray(b)) / rng).max(axis=0)


def convergence_order(steps, errors):
    """Least-squares slope of log(error) against log(h) (h ~ 1/steps)."""
    h = 1.0 / np.asarray(steps, dtype=float)
    return np.polyfit(np.log(h), np.log(np.asarray(errors)), 1)[0]
