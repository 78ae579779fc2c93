"""The compiled inner loop: force evaluation and the ETDRK4 / RK4 steppers.

This module holds only numba code, so that it can be compiled two ways from one source:
just in time (``numba.njit(cache=True)``, the fallback) or ahead of time into a plain
extension module (:mod:`cvbvs.solve.aot`), which a per-value pipeline job loads without importing
numba at all.  :mod:`cvbvs.solve.integrate` chooses.  Keep the signatures here in step with
:data:`cvbvs.solve.aot.SIGNATURE` and :data:`~cvbvs.solve.aot.VARIATIONAL_SIGNATURE`.
Two exported functions: :func:`integrate_steps` (the state, optionally one renormalised
tangent: every run) and :func:`integrate_variational` (the state and a matrix of tangents:
the monodromy matrix of shooting).

The named steps of :func:`integrate_steps` (recording, an ETDRK4 step and its tangent, an RK4
step and its tangent) are compiled with ``forceinline=True`` (LLVM's alwaysinline): as plain
calls, or inlined by numba itself (``inline="always"``), the reference counting of their two
dozen array arguments made a step 1.6-1.9 times slower (benchmarks/core.py --only a
--against REV measures a kernel against an earlier revision's, interleaved).
"""

import numpy as np
from numba import njit

#: Where each matrix sits in the ``lin`` stack of :class:`cvbvs.solve.integrate.Stepper`.  The
#: one home of the order; :mod:`cvbvs.solve.blocks` reads it from this source for the packing
#: (without numba).  It must be in this file: numba's disk cache is invalidated only by edits
#: of this file and keeps the constants it was compiled with, so an imported order could go
#: stale.
LIN_MIK = 0  #: M^-1 K (m x m), the linear part of RK4
LIN_MIC = 1  #: M^-1 C (m x m)
LIN_MI = 2  #: M^-1 (m x m)
LIN_E = 3  #: exp(hA) (2m x 2m), ETDRK4
LIN_E2 = 4  #: exp(hA/2) (2m x 2m)
LIN_Q = 5  #: h/2 phi_1(hA/2) B (2m x m)
LIN_F1 = 6  #: h f_1(hA) B (2m x m), Cox & Matthews' update weights
LIN_F2 = 7
LIN_F3 = 8
LIN_COUNT = 9  #: blocks in the stack

STATUS_OK = 0
STATUS_UNBOUNDED = 1


@njit(cache=True)
def _load_and_cubic(z, tau, m, omega, phi_b, f_static, f_dyn, veh, ce, cp, out):
    """out = f_static + f_dyn sin(omega tau) - g(q, q'): every non-linear or forcing term.

    The foundation's cubic is evaluated at q collocation points (``ce``, ``cp``: the (q, n)
    evaluate and kbN-scaled project matrices of cvbvs.galerkin.CubicCollocation): 4 n q flops.
    """
    n = m - 2
    yb = 0.0
    vb = 0.0
    for r in range(n):
        yb += phi_b[r] * z[2 + r]
        vb += phi_b[r] * z[m + 2 + r]
    d = z[0] - yb
    dd = z[m] - vb
    e = z[1] - z[0]
    de = z[m + 1] - z[m]
    tire = veh[0] * d * d * d + veh[1] * dd * dd * dd
    susp = veh[2] * e * e * e + veh[3] * de * de * de
    s = np.sin(omega * tau)
    for r in range(m):
        out[r] = f_static[r] + f_dyn[r] * s
    out[0] -= tire - susp
    out[1] -= susp
    for p in range(ce.shape[0]):
        u = 0.0
        for i in range(n):
            u += ce[p, i] * z[2 + i]
        u3 = u * u * u
        for j in range(n):
            out[2 + j] -= cp[p, j] * u3


@njit(cache=True)
def _load_and_cubic_tangent(z, dz, m, phi_b, veh, ce, cp, out):
    """out = (d r / d z) dz: the directional derivative of :func:`_load_and_cubic`."""
    n = m - 2
    yb = 0.0
    vb = 0.0
    dyb = 0.0
    dvb = 0.0
    for r in range(n):
        yb += phi_b[r] * z[2 + r]
        vb += phi_b[r] * z[m + 2 + r]
        dyb += phi_b[r] * dz[2 + r]
        dvb += phi_b[r] * dz[m + 2 + r]
    d = z[0] - yb
    dd = z[m] - vb
    e = z[1] - z[0]
    de = z[m + 1] - z[m]
    tire = 3.0 * (veh[0] * d * d * (dz[0] - dyb) + veh[1] * dd * dd * (dz[m] - dvb))
    susp = 3.0 * (veh[2] * e * e * (dz[1] - dz[0]) + veh[3] * de * de * (dz[m + 1] - dz[m]))
    for r in range(m):
        out[r] = 0.0
    out[0] = susp - tire
    out[1] = -susp
    for p in range(ce.shape[0]):  # d(u^3) = 3 u^2 du at each collocation point
        u = 0.0
        du = 0.0
        for i in range(n):
            u += ce[p, i] * z[2 + i]
            du += ce[p, i] * dz[2 + i]
        g = 3.0 * u * u * du
        for j in range(n):
            out[2 + j] -= cp[p, j] * g


@njit(cache=True)
def _linear_derivative(z, r, m, MiK, MiC, Mi, dz):
    """dz = A z + B r with A = [[0, I], [-M^-1 K, -M^-1 C]], B = [0; M^-1]."""
    for a in range(m):
        dz[a] = z[m + a]
        acc = 0.0
        for b in range(m):
            acc += Mi[a, b] * r[b] - MiK[a, b] * z[b] - MiC[a, b] * z[m + b]
        dz[m + a] = acc


@njit(cache=True)
def _stage(base, Q, r, out):
    """out = base + Q r (one fused pass)."""
    for i in range(out.shape[0]):
        acc = base[i]
        for j in range(r.shape[0]):
            acc += Q[i, j] * r[j]
        out[i] = acc


@njit(cache=True)
def _stage_c(E2, x, Q, r_b, r_0, out):
    """out = E2 x + Q (2 r_b - r_0), ETDRK4's third stage, in one pass."""
    for i in range(out.shape[0]):
        acc = 0.0
        for j in range(x.shape[0]):
            acc += E2[i, j] * x[j]
        for j in range(r_b.shape[0]):
            acc += Q[i, j] * (2.0 * r_b[j] - r_0[j])
        out[i] = acc


@njit(cache=True)
def _etd_update(E, x, F1, F2, F3, r0, r1, r2, r3, out):
    """out = E x + F1 r0 + 2 F2 (r1 + r2) + F3 r3, ETDRK4's update, in one pass."""
    for i in range(out.shape[0]):
        acc = 0.0
        for j in range(x.shape[0]):
            acc += E[i, j] * x[j]
        for j in range(r0.shape[0]):
            acc += F1[i, j] * r0[j] + 2.0 * F2[i, j] * (r1[j] + r2[j]) + F3[i, j] * r3[j]
        out[i] = acc


@njit(cache=True)
def _matvec(Mat, x, out):
    for i in range(Mat.shape[0]):
        acc = 0.0
        for j in range(Mat.shape[1]):
            acc += Mat[i, j] * x[j]
        out[i] = acc


@njit(cache=True, forceinline=True)
def _record(s, z, poincare_start, steps_per_period, poincare, dense_start, dense_stride,
            dense):
    """Store the state of step ``s`` in the Poincare and dense records if it is due there."""
    if s >= poincare_start and (s - poincare_start) % steps_per_period == 0:
        k = (s - poincare_start) // steps_per_period
        if k < poincare.shape[0]:
            poincare[k, :] = z
    if s >= dense_start and (s - dense_start) % dense_stride == 0:
        k = (s - dense_start) // dense_stride
        if k < dense.shape[0]:
            dense[k, :] = z


@njit(cache=True, forceinline=True)
def _renormalise(k, tangent, log_growth):
    """The k-th renormalisation: log_growth[k] = log |tangent| (if k fits), tangent /= |tangent|."""
    norm = np.sqrt(np.sum(tangent * tangent))
    if k < log_growth.shape[0]:
        log_growth[k] = np.log(norm)
    tangent /= norm


@njit(cache=True, forceinline=True)
def _etdrk4_step(z, tau, h, m, omega, E, E2, Q, F1, F2, F3, phi_b, f_static, f_dyn,
                 veh, ce, cp, w, a, b, c, r0, r1, r2, r3, znew):
    """One ETDRK4 step (Cox & Matthews 2002) into ``znew``; leaves the stages a, b, c and
    their forces r0..r3 for :func:`_etdrk4_tangent`.  w = exp(hA/2) z is shared by a, b."""
    _matvec(E2, z, w)
    _load_and_cubic(z, tau, m, omega, phi_b, f_static, f_dyn, veh, ce, cp, r0)
    _stage(w, Q, r0, a)  # a = E2 z + Q r(z)
    _load_and_cubic(a, tau + 0.5 * h, m, omega, phi_b, f_static, f_dyn, veh, ce, cp, r1)
    _stage(w, Q, r1, b)  # b = E2 z + Q r(a)
    _load_and_cubic(b, tau + 0.5 * h, m, omega, phi_b, f_static, f_dyn, veh, ce, cp, r2)
    _stage_c(E2, a, Q, r2, r0, c)  # c = E2 a + Q (2 r(b) - r(z))
    _load_and_cubic(c, tau + h, m, omega, phi_b, f_static, f_dyn, veh, ce, cp, r3)
    _etd_update(E, z, F1, F2, F3, r0, r1, r2, r3, znew)


@njit(cache=True, forceinline=True)
def _etdrk4_tangent(z, a, b, c, tangent, m, E, E2, Q, F1, F2, F3, phi_b, veh, ce, cp,
                    dw, da, db, dc, d0, d1, d2, d3, dnew):
    """The same stages as :func:`_etdrk4_step`, differentiated: the new tangent into ``dnew``."""
    _matvec(E2, tangent, dw)
    _load_and_cubic_tangent(z, tangent, m, phi_b, veh, ce, cp, d0)
    _stage(dw, Q, d0, da)
    _load_and_cubic_tangent(a, da, m, phi_b, veh, ce, cp, d1)
    _stage(dw, Q, d1, db)
    _load_and_cubic_tangent(b, db, m, phi_b, veh, ce, cp, d2)
    _stage_c(E2, da, Q, d2, d0, dc)
    _load_and_cubic_tangent(c, dc, m, phi_b, veh, ce, cp, d3)
    _etd_update(E, tangent, F1, F2, F3, d0, d1, d2, d3, dnew)


@njit(cache=True, forceinline=True)
def _rk4_stages(z, tau, h, m, omega, MiK, MiC, Mi, phi_b, f_static, f_dyn, veh, ce, cp,
                a, b, c, r0, r1, r2, r3, k1, k2, k3, k4):
    """The classical RK4 stages: intermediate states a, b, c and slopes k1..k4 (z unchanged,
    so that :func:`_rk4_tangent` can use the same stages before :func:`_rk4_update`)."""
    N = z.shape[0]
    _load_and_cubic(z, tau, m, omega, phi_b, f_static, f_dyn, veh, ce, cp, r0)
    _linear_derivative(z, r0, m, MiK, MiC, Mi, k1)
    for i in range(N):
        a[i] = z[i] + 0.5 * h * k1[i]
    _load_and_cubic(a, tau + 0.5 * h, m, omega, phi_b, f_static, f_dyn, veh, ce, cp, r1)
    _linear_derivative(a, r1, m, MiK, MiC, Mi, k2)
    for i in range(N):
        b[i] = z[i] + 0.5 * h * k2[i]
    _load_and_cubic(b, tau + 0.5 * h, m, omega, phi_b, f_static, f_dyn, veh, ce, cp, r2)
    _linear_derivative(b, r2, m, MiK, MiC, Mi, k3)
    for i in range(N):
        c[i] = z[i] + h * k3[i]
    _load_and_cubic(c, tau + h, m, omega, phi_b, f_static, f_dyn, veh, ce, cp, r3)
    _linear_derivative(c, r3, m, MiK, MiC, Mi, k4)


@njit(cache=True, forceinline=True)
def _rk4_tangent(a, b, c, z, tangent, h, m, MiK, MiC, Mi, phi_b, veh, ce, cp,
                 da, db, dc, d0, d1, d2, d3, t1, t2, t3, t4):
    """RK4 applied to the variational equation on the stages of :func:`_rk4_stages`."""
    N = z.shape[0]
    _load_and_cubic_tangent(z, tangent, m, phi_b, veh, ce, cp, d0)
    _linear_derivative(tangent, d0, m, MiK, MiC, Mi, t1)
    for i in range(N):
        da[i] = tangent[i] + 0.5 * h * t1[i]
    _load_and_cubic_tangent(a, da, m, phi_b, veh, ce, cp, d1)
    _linear_derivative(da, d1, m, MiK, MiC, Mi, t2)
    for i in range(N):
        db[i] = tangent[i] + 0.5 * h * t2[i]
    _load_and_cubic_tangent(b, db, m, phi_b, veh, ce, cp, d2)
    _linear_derivative(db, d2, m, MiK, MiC, Mi, t3)
    for i in range(N):
        dc[i] = tangent[i] + h * t3[i]
    _load_and_cubic_tangent(c, dc, m, phi_b, veh, ce, cp, d3)
    _linear_derivative(dc, d3, m, MiK, MiC, Mi, t4)
    _rk4_update(tangent, h, t1, t2, t3, t4)


@njit(cache=True, forceinline=True)
def _rk4_update(x, h, k1, k2, k3, k4):
    """x += h/6 (k1 + 2 k2 + 2 k3 + k4), in place."""
    for i in range(x.shape[0]):
        x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])


@njit(cache=True)
def integrate_steps(z, step0, step1, h, tau0, omega, method, lin, phi_b, f_static, f_dyn,
                    veh, ce, cp, poincare_start, steps_per_period, poincare,
                    dense_start, dense_stride, dense, bound, info, tangent, renorm_start,
                    renorm_stride, log_growth):
    """Advance ``z`` in place from global step ``step0`` to ``step1``.

    Flat arguments, because the ahead-of-time build exports this signature; Python code calls
    it through :func:`cvbvs.solve.integrate.advance`, whose structures name the groups:
    (``phi_b`` .. ``cp``) :class:`~cvbvs.solve.integrate.SystemArrays`, (``poincare_start`` ..
    ``dense``) :class:`~cvbvs.solve.integrate.Record`, (``tangent`` .. ``log_growth``)
    :class:`~cvbvs.solve.integrate.Tangent`.

    ``lin`` stacks the method's matrices, zero-padded to (9, 2m, 2m), in the order of the
    ``LIN_*`` constants above.  The state at
    step s is written to ``poincare[k]`` when s = poincare_start + k * steps_per_period and to
    ``dense[k]`` when s = dense_start + k * dense_stride (for k inside the arrays).  On return
    ``info`` holds (status, last step reached).  ``ce``, ``cp`` are the (q, n) matrices of the
    foundation's cubic (:class:`cvbvs.galerkin.CubicCollocation`, kbN folded into ``cp``).

    If ``tangent`` is not empty it is a perturbation that is advanced from step
    ``renorm_start`` on by the exact derivative of the same discrete map (the variational
    equations with the analytic Jacobian, discretised consistently), and renormalised to unit
    length every ``renorm_stride`` steps; the k-th renormalisation stores the log of the
    growth factor in ``log_growth[k]`` (Benettin et al. 1980).
    """
    N = z.shape[0]
    m = N // 2
    MiK = lin[LIN_MIK, :m, :m]
    MiC = lin[LIN_MIC, :m, :m]
    Mi = lin[LIN_MI, :m, :m]
    E = lin[LIN_E]
    E2 = lin[LIN_E2]
    Q = lin[LIN_Q, :, :m]
    F1 = lin[LIN_F1, :, :m]
    F2 = lin[LIN_F2, :, :m]
    F3 = lin[LIN_F3, :, :m]
    info[0] = STATUS_OK
    with_tangent = tangent.shape[0] == N
    # stage values of the state (a, b, c) and of the tangent (da, db, dc), forces r*, dr*
    a = np.empty(N)
    b = np.empty(N)
    c = np.empty(N)
    znew = np.empty(N)
    w = np.empty(N)
    dw = np.empty(N)
    da = np.empty(N)
    db = np.empty(N)
    dc = np.empty(N)
    dnew = np.empty(N)
    r0 = np.empty(m)
    r1 = np.empty(m)
    r2 = np.empty(m)
    r3 = np.empty(m)
    d0 = np.empty(m)
    d1 = np.empty(m)
    d2 = np.empty(m)
    d3 = np.empty(m)
    k1 = np.empty(N)
    k2 = np.empty(N)
    k3 = np.empty(N)
    k4 = np.empty(N)
    t1 = np.empty(N)
    t2 = np.empty(N)
    t3 = np.empty(N)
    t4 = np.empty(N)
    for s in range(step0, step1 + 1):
        _record(s, z, poincare_start, steps_per_period, poincare, dense_start, dense_stride,
                dense)
        # s > step0: a chained call's first step is the previous call's last, renormalised
        # there already (again here, it would overwrite that log growth with log 1 = 0)
        if (with_tangent and s > renorm_start and s > step0
                and (s - renorm_start) % renorm_stride == 0):
            _renormalise((s - renorm_start) // renorm_stride - 1, tangent, log_growth)
        if s == step1:
            break
        tau = tau0 + s * h
        advance_tangent = with_tangent and s >= renorm_start
        if method == 0:
            _etdrk4_step(z, tau, h, m, omega, E, E2, Q, F1, F2, F3, phi_b, f_static,
                         f_dyn, veh, ce, cp, w, a, b, c, r0, r1, r2, r3, znew)
            if advance_tangent:
                _etdrk4_tangent(z, a, b, c, tangent, m, E, E2, Q, F1, F2, F3, phi_b, veh,
                                ce, cp, dw, da, db, dc, d0, d1, d2, d3, dnew)
                tangent[:] = dnew
            z[:] = znew
        else:
            _rk4_stages(z, tau, h, m, omega, MiK, MiC, Mi, phi_b, f_static, f_dyn, veh, ce, cp,
                        a, b, c, r0, r1, r2, r3, k1, k2, k3, k4)
            if advance_tangent:
                _rk4_tangent(a, b, c, z, tangent, h, m, MiK, MiC, Mi, phi_b, veh, ce, cp,
                             da, db, dc, d0, d1, d2, d3, t1, t2, t3, t4)
            _rk4_update(z, h, k1, k2, k3, k4)
        for i in range(m):
            if not abs(z[i]) <= bound:  # also catches NaN
                info[0] = STATUS_UNBOUNDED
                info[1] = s + 1
                return
    info[1] = step1


@njit(cache=True)
def integrate_variational(z, step0, step1, h, tau0, omega, method, lin, phi_b, f_static,
                          f_dyn, veh, ce, cp, poincare_start, steps_per_period, poincare,
                          dense_start, dense_stride, dense, bound, info, columns):
    """:func:`integrate_steps` with a matrix of tangent vectors instead of one.

    Each row of ``columns`` (k, 2m) is a perturbation advanced with the state, in the same
    pass, by the exact derivative of the discrete map (the same stage routines as the single
    tangent of :func:`integrate_steps`), never renormalised: started from the identity, the
    rows end as the transposed Jacobian of the map from ``step0`` to ``step1`` (the monodromy
    matrix over whole periods, :mod:`cvbvs.solve.shooting`).  A separate function, so that
    the plain and single-tangent steps of :func:`integrate_steps` stay as they were.
    """
    N = z.shape[0]
    m = N // 2
    MiK = lin[LIN_MIK, :m, :m]
    MiC = lin[LIN_MIC, :m, :m]
    Mi = lin[LIN_MI, :m, :m]
    E = lin[LIN_E]
    E2 = lin[LIN_E2]
    Q = lin[LIN_Q, :, :m]
    F1 = lin[LIN_F1, :, :m]
    F2 = lin[LIN_F2, :, :m]
    F3 = lin[LIN_F3, :, :m]
    info[0] = STATUS_OK
    a = np.empty(N)
    b = np.empty(N)
    c = np.empty(N)
    znew = np.empty(N)
    w = np.empty(N)
    dw = np.empty(N)
    da = np.empty(N)
    db = np.empty(N)
    dc = np.empty(N)
    dnew = np.empty(N)
    r0 = np.empty(m)
    r1 = np.empty(m)
    r2 = np.empty(m)
    r3 = np.empty(m)
    d0 = np.empty(m)
    d1 = np.empty(m)
    d2 = np.empty(m)
    d3 = np.empty(m)
    k1 = np.empty(N)
    k2 = np.empty(N)
    k3 = np.empty(N)
    k4 = np.empty(N)
    t1 = np.empty(N)
    t2 = np.empty(N)
    t3 = np.empty(N)
    t4 = np.empty(N)
    for s in range(step0, step1 + 1):
        _record(s, z, poincare_start, steps_per_period, poincare, dense_start, dense_stride,
                dense)
        if s == step1:
            break
        tau = tau0 + s * h
        if method == 0:
            _etdrk4_step(z, tau, h, m, omega, E, E2, Q, F1, F2, F3, phi_b, f_static,
                         f_dyn, veh, ce, cp, w, a, b, c, r0, r1, r2, r3, znew)
            for j in range(columns.shape[0]):
                col = columns[j]
                _etdrk4_tangent(z, a, b, c, col, m, E, E2, Q, F1, F2, F3, phi_b, veh,
                                ce, cp, dw, da, db, dc, d0, d1, d2, d3, dnew)
                col[:] = dnew
            z[:] = znew
        else:
            _rk4_stages(z, tau, h, m, omega, MiK, MiC, Mi, phi_b, f_static, f_dyn, veh, ce, cp,
                        a, b, c, r0, r1, r2, r3, k1, k2, k3, k4)
            for j in range(columns.shape[0]):
                _rk4_tangent(a, b, c, z, columns[j], h, m, MiK, MiC, Mi, phi_b, veh, ce, cp,
                             da, db, dc, d0, d1, d2, d3, t1, t2, t3, t4)
            _rk4_update(z, h, k1, k2, k3, k4)
        for i in range(m):
            if not abs(z[i]) <= bound:  # also catches NaN
                info[0] = STATUS_UNBOUNDED
                info[1] = s + 1
                return
    info[1] = step1
