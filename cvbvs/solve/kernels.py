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
def _load_and_cubic(z, sin_t, m, phi_b, f_static, f_dyn, veh, ce, cp, out):
    """out = f_static + f_dyn sin(omega tau) - g(q, q'): every non-linear or forcing term
    (``sin_t`` = sin(omega tau), from :func:`_load_phases`).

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
    for r in range(m):
        out[r] = f_static[r] + f_dyn[r] * sin_t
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


# The matrix-vector products of ETDRK4 take the transposed matrices (C-ordered, ``MT[j, i] =
# M[i, j]``, from :func:`_transposed`) and run column by column, the innermost loop along a
# contiguous column: each output element still sums its products in the order j = 0, 1, ..
# from the same start, so the results are the row-by-row dot products' bit for bit, but LLVM
# vectorises the loop across output elements under strict IEEE arithmetic (a dot product it
# cannot).  Measured with the JIT at n = 2 (benchmarks/core.py --only a / s --against
# 0c5d6b5, with the shared sine and due-step counters below): a plain step 0.83, a step with
# its tangent 0.73 of the row-by-row kernel's time; at n = 12, 33, 49 about 0.6.


@njit(cache=True)
def _matvec(MT, x, out):
    """out = M x."""
    for i in range(out.shape[0]):
        out[i] = 0.0
    for j in range(x.shape[0]):
        xj = x[j]
        for i in range(out.shape[0]):
            out[i] += MT[j, i] * xj


@njit(cache=True)
def _stage(base, QT, r, out):
    """out = base + Q r."""
    for i in range(out.shape[0]):
        out[i] = base[i]
    for j in range(r.shape[0]):
        rj = r[j]
        for i in range(out.shape[0]):
            out[i] += QT[j, i] * rj


@njit(cache=True)
def _stage_c(E2T, x, QT, r_b, r_0, out):
    """out = E2 x + Q (2 r_b - r_0), ETDRK4's third stage."""
    _matvec(E2T, x, out)
    for j in range(r_b.shape[0]):
        sj = 2.0 * r_b[j] - r_0[j]
        for i in range(out.shape[0]):
            out[i] += QT[j, i] * sj


@njit(cache=True)
def _etd_update(ET, x, F1T, F2T, F3T, r0, r1, r2, r3, out):
    """out = E x + F1 r0 + 2 F2 (r1 + r2) + F3 r3, ETDRK4's update."""
    _matvec(ET, x, out)
    for j in range(r0.shape[0]):
        a0 = r0[j]
        a12 = r1[j] + r2[j]
        a3 = r3[j]
        for i in range(out.shape[0]):
            out[i] += F1T[j, i] * a0 + 2.0 * F2T[j, i] * a12 + F3T[j, i] * a3


@njit(cache=True)
def _transposed(lin, m):
    """ETDRK4's matrices in the ``lin`` stack, transposed and C-ordered for :func:`_matvec`:
    exp(hA), exp(hA/2), Q, F1, F2, F3."""
    return (np.ascontiguousarray(lin[LIN_E].T), np.ascontiguousarray(lin[LIN_E2].T),
            np.ascontiguousarray(lin[LIN_Q, :, :m].T),
            np.ascontiguousarray(lin[LIN_F1, :, :m].T),
            np.ascontiguousarray(lin[LIN_F2, :, :m].T),
            np.ascontiguousarray(lin[LIN_F3, :, :m].T))


@njit(cache=True, forceinline=True)
def _first_due(s, start, stride):
    """The first step >= s of the steps start + k stride (k >= 0)."""
    if s <= start:
        return start
    return start + (s - start + stride - 1) // stride * stride


@njit(cache=True, forceinline=True)
def _record(s, z, start, stride, record, due):
    """Store the state of step ``s`` in ``record[k]`` if s = start + k stride, the step ``due``
    (from :func:`_first_due`), and return the next due step.  Counting down to the next due
    step instead of testing s - start modulo stride saves the step two integer divisions."""
    if s != due:
        return due
    k = (s - start) // stride
    if k < record.shape[0]:
        record[k, :] = z
    return due + stride


@njit(cache=True, forceinline=True)
def _renormalise(k, tangent, log_growth):
    """The k-th renormalisation: log_growth[k] = log |tangent| (if k fits), tangent /= |tangent|."""
    norm = np.sqrt(np.sum(tangent * tangent))
    if k < log_growth.shape[0]:
        log_growth[k] = np.log(norm)
    tangent /= norm


@njit(cache=True, forceinline=True)
def _load_phases(tau, h, omega):
    """sin(omega t) at a step's start, middle and end: the two middle stages share one."""
    return np.sin(omega * tau), np.sin(omega * (tau + 0.5 * h)), np.sin(omega * (tau + h))


@njit(cache=True, forceinline=True)
def _etdrk4_step(z, tau, h, m, omega, E, E2, Q, F1, F2, F3, phi_b, f_static, f_dyn,
                 veh, ce, cp, w, a, b, c, r0, r1, r2, r3, znew):
    """One ETDRK4 step (Cox & Matthews 2002) into ``znew``; leaves the stages a, b, c and
    their forces r0..r3 for :func:`_etdrk4_tangent`.  w = exp(hA/2) z is shared by a, b."""
    sin_0, sin_half, sin_1 = _load_phases(tau, h, omega)
    _matvec(E2, z, w)
    _load_and_cubic(z, sin_0, m, phi_b, f_static, f_dyn, veh, ce, cp, r0)
    _stage(w, Q, r0, a)  # a = E2 z + Q r(z)
    _load_and_cubic(a, sin_half, m, phi_b, f_static, f_dyn, veh, ce, cp, r1)
    _stage(w, Q, r1, b)  # b = E2 z + Q r(a)
    _load_and_cubic(b, sin_half, m, phi_b, f_static, f_dyn, veh, ce, cp, r2)
    _stage_c(E2, a, Q, r2, r0, c)  # c = E2 a + Q (2 r(b) - r(z))
    _load_and_cubic(c, sin_1, m, phi_b, f_static, f_dyn, veh, ce, cp, r3)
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
    sin_0, sin_half, sin_1 = _load_phases(tau, h, omega)
    _load_and_cubic(z, sin_0, m, phi_b, f_static, f_dyn, veh, ce, cp, r0)
    _linear_derivative(z, r0, m, MiK, MiC, Mi, k1)
    for i in range(N):
        a[i] = z[i] + 0.5 * h * k1[i]
    _load_and_cubic(a, sin_half, m, phi_b, f_static, f_dyn, veh, ce, cp, r1)
    _linear_derivative(a, r1, m, MiK, MiC, Mi, k2)
    for i in range(N):
        b[i] = z[i] + 0.5 * h * k2[i]
    _load_and_cubic(b, sin_half, m, phi_b, f_static, f_dyn, veh, ce, cp, r2)
    _linear_derivative(b, r2, m, MiK, MiC, Mi, k3)
    for i in range(N):
        c[i] = z[i] + h * k3[i]
    _load_and_cubic(c, sin_1, m, phi_b, f_static, f_dyn, veh, ce, cp, r3)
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
    E, E2, Q, F1, F2, F3 = _transposed(lin, m)  # transposed, as the products take them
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
    poincare_due = _first_due(step0, poincare_start, steps_per_period)
    dense_due = _first_due(step0, dense_start, dense_stride)
    # renormalised at s > renorm_start and s > step0: a chained call's first step is the
    # previous call's last, renormalised there already (again here, it would overwrite that
    # log growth with log 1 = 0)
    renorm_due = _first_due(max(step0, renorm_start) + 1, renorm_start, renorm_stride)
    for s in range(step0, step1 + 1):
        poincare_due = _record(s, z, poincare_start, steps_per_period, poincare, poincare_due)
        dense_due = _record(s, z, dense_start, dense_stride, dense, dense_due)
        if with_tangent and s == renorm_due:
            _renormalise((s - renorm_start) // renorm_stride - 1, tangent, log_growth)
            renorm_due += renorm_stride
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


# --- the matrix tangent of shooting: every routine on all columns at once ------------------
# A tangent matrix V is (2m, k) C-ordered: row i is coordinate i of the k tangent vectors, so
# the innermost loops run along contiguous columns with no reduction between them, which
# LLVM vectorises under strict IEEE arithmetic (a matrix-vector product's dot product it
# cannot).  The state-dependent factors of the force's derivative are computed once per
# stage, not once per column.


@njit(cache=True, forceinline=True)
def _mat_mat(A, X, out):
    """out = A X (A: (r, s), X: (s, k))."""
    for i in range(A.shape[0]):
        for c in range(X.shape[1]):
            out[i, c] = 0.0
        for j in range(A.shape[1]):
            a = A[i, j]
            for c in range(X.shape[1]):
                out[i, c] += a * X[j, c]


@njit(cache=True, forceinline=True)
def _mat_mat_add(A, X, out):
    """out += A X."""
    for i in range(A.shape[0]):
        for j in range(A.shape[1]):
            a = A[i, j]
            for c in range(X.shape[1]):
                out[i, c] += a * X[j, c]


@njit(cache=True, forceinline=True)
def _load_tangent_matrix(z, dZ, m, phi_b, veh, ce, cp, out, dy, dv):
    """out = (d r / d z) dZ for every column of dZ: :func:`_load_and_cubic_tangent` on all
    columns (``dy``, ``dv``: work rows of length k)."""
    n = m - 2
    k = dZ.shape[1]
    yb = 0.0
    vb = 0.0
    for r in range(n):
        yb += phi_b[r] * z[2 + r]
        vb += phi_b[r] * z[m + 2 + r]
    d = z[0] - yb
    dd = z[m] - vb
    e = z[1] - z[0]
    de = z[m + 1] - z[m]
    td = 3.0 * veh[0] * d * d
    tdd = 3.0 * veh[1] * dd * dd
    se = 3.0 * veh[2] * e * e
    sde = 3.0 * veh[3] * de * de
    for c in range(k):
        dy[c] = 0.0
        dv[c] = 0.0
    for r in range(n):
        p = phi_b[r]
        for c in range(k):
            dy[c] += p * dZ[2 + r, c]
            dv[c] += p * dZ[m + 2 + r, c]
    for c in range(k):
        tire = td * (dZ[0, c] - dy[c]) + tdd * (dZ[m, c] - dv[c])
        susp = se * (dZ[1, c] - dZ[0, c]) + sde * (dZ[m + 1, c] - dZ[m, c])
        out[0, c] = susp - tire
        out[1, c] = -susp
    for j in range(n):
        for c in range(k):
            out[2 + j, c] = 0.0
    for q in range(ce.shape[0]):  # d(u^3) = 3 u^2 du at each collocation point
        u = 0.0
        for i in range(n):
            u += ce[q, i] * z[2 + i]
        g = 3.0 * u * u
        for c in range(k):
            dy[c] = 0.0
        for i in range(n):
            w = ce[q, i]
            for c in range(k):
                dy[c] += w * dZ[2 + i, c]
        for j in range(n):
            w = cp[q, j] * g
            for c in range(k):
                out[2 + j, c] -= w * dy[c]


@njit(cache=True, forceinline=True)
def _etdrk4_tangent_matrix(z, a, b, c, V, m, E, E2, Q, F1, F2, F3, phi_b, veh, ce, cp,
                           dW, DA, DB, DC, D0, D1, D2, D3, S, Vnew, dy, dv):
    """:func:`_etdrk4_tangent` on every column of V: the new tangents into ``Vnew`` (``S``:
    an (m, k) work matrix)."""
    k = V.shape[1]
    _mat_mat(E2, V, dW)
    _load_tangent_matrix(z, V, m, phi_b, veh, ce, cp, D0, dy, dv)
    DA[:, :] = dW
    _mat_mat_add(Q, D0, DA)
    _load_tangent_matrix(a, DA, m, phi_b, veh, ce, cp, D1, dy, dv)
    DB[:, :] = dW
    _mat_mat_add(Q, D1, DB)
    _load_tangent_matrix(b, DB, m, phi_b, veh, ce, cp, D2, dy, dv)
    _mat_mat(E2, DA, DC)
    for i in range(m):
        for col in range(k):
            S[i, col] = 2.0 * D2[i, col] - D0[i, col]
    _mat_mat_add(Q, S, DC)  # DC = E2 DA + Q (2 D2 - D0)
    _load_tangent_matrix(c, DC, m, phi_b, veh, ce, cp, D3, dy, dv)
    _mat_mat(E, V, Vnew)
    _mat_mat_add(F1, D0, Vnew)
    for i in range(m):
        for col in range(k):
            S[i, col] = 2.0 * (D1[i, col] + D2[i, col])
    _mat_mat_add(F2, S, Vnew)
    _mat_mat_add(F3, D3, Vnew)


@njit(cache=True, forceinline=True)
def _linear_derivative_matrix(X, R, m, MiK, MiC, Mi, out):
    """:func:`_linear_derivative` on every column: out = A X + B R."""
    k = X.shape[1]
    for a in range(m):
        for c in range(k):
            out[a, c] = X[m + a, c]
            out[m + a, c] = 0.0
        for b in range(m):
            mi, mk, mc = Mi[a, b], MiK[a, b], MiC[a, b]
            for c in range(k):
                out[m + a, c] += mi * R[b, c] - mk * X[b, c] - mc * X[m + b, c]


@njit(cache=True, forceinline=True)
def _rk4_tangent_matrix(a, b, c, z, V, h, m, MiK, MiC, Mi, phi_b, veh, ce, cp,
                        DA, DB, DC, D0, D1, D2, D3, T1, T2, T3, T4, dy, dv):
    """:func:`_rk4_tangent` on every column of V, in place."""
    N = z.shape[0]
    k = V.shape[1]
    _load_tangent_matrix(z, V, m, phi_b, veh, ce, cp, D0, dy, dv)
    _linear_derivative_matrix(V, D0, m, MiK, MiC, Mi, T1)
    for i in range(N):
        for col in range(k):
            DA[i, col] = V[i, col] + 0.5 * h * T1[i, col]
    _load_tangent_matrix(a, DA, m, phi_b, veh, ce, cp, D1, dy, dv)
    _linear_derivative_matrix(DA, D1, m, MiK, MiC, Mi, T2)
    for i in range(N):
        for col in range(k):
            DB[i, col] = V[i, col] + 0.5 * h * T2[i, col]
    _load_tangent_matrix(b, DB, m, phi_b, veh, ce, cp, D2, dy, dv)
    _linear_derivative_matrix(DB, D2, m, MiK, MiC, Mi, T3)
    for i in range(N):
        for col in range(k):
            DC[i, col] = V[i, col] + h * T3[i, col]
    _load_tangent_matrix(c, DC, m, phi_b, veh, ce, cp, D3, dy, dv)
    _linear_derivative_matrix(DC, D3, m, MiK, MiC, Mi, T4)
    for i in range(N):
        for col in range(k):
            V[i, col] += h / 6.0 * (T1[i, col] + 2.0 * T2[i, col] + 2.0 * T3[i, col]
                                    + T4[i, col])


@njit(cache=True)
def integrate_variational(z, step0, step1, h, tau0, omega, method, lin, phi_b, f_static,
                          f_dyn, veh, ce, cp, poincare_start, steps_per_period, poincare,
                          dense_start, dense_stride, dense, bound, info, tangents):
    """:func:`integrate_steps` with a matrix of tangent vectors instead of one.

    The k columns of ``tangents`` (2m, k) are perturbations advanced with the state, in the
    same pass, by the exact derivative of the discrete map (the differentiated stages of
    :func:`_etdrk4_step` / :func:`_rk4_stages`, on all columns at once), never renormalised:
    started from the identity they end as the Jacobian of the map from ``step0`` to
    ``step1`` (the monodromy matrix over whole periods, :mod:`cvbvs.solve.shooting`).  A
    separate function, so that the plain and single-tangent steps of
    :func:`integrate_steps` stay as they were.
    """
    N = z.shape[0]
    m = N // 2
    k = tangents.shape[1]
    MiK = lin[LIN_MIK, :m, :m]
    MiC = lin[LIN_MIC, :m, :m]
    Mi = lin[LIN_MI, :m, :m]
    E = lin[LIN_E]
    E2 = lin[LIN_E2]
    Q = lin[LIN_Q, :, :m]
    F1 = lin[LIN_F1, :, :m]
    F2 = lin[LIN_F2, :, :m]
    F3 = lin[LIN_F3, :, :m]
    ET, E2T, QT, F1T, F2T, F3T = _transposed(lin, m)  # for the state's step
    info[0] = STATUS_OK
    a = np.empty(N)
    b = np.empty(N)
    c = np.empty(N)
    znew = np.empty(N)
    w = np.empty(N)
    r0 = np.empty(m)
    r1 = np.empty(m)
    r2 = np.empty(m)
    r3 = np.empty(m)
    k1 = np.empty(N)
    k2 = np.empty(N)
    k3 = np.empty(N)
    k4 = np.empty(N)
    dW = np.empty((N, k))
    DA = np.empty((N, k))
    DB = np.empty((N, k))
    DC = np.empty((N, k))
    Vnew = np.empty((N, k))
    T1 = np.empty((N, k))
    T2 = np.empty((N, k))
    T3 = np.empty((N, k))
    T4 = np.empty((N, k))
    D0 = np.empty((m, k))
    D1 = np.empty((m, k))
    D2 = np.empty((m, k))
    D3 = np.empty((m, k))
    S = np.empty((m, k))
    dy = np.empty(k)
    dv = np.empty(k)
    poincare_due = _first_due(step0, poincare_start, steps_per_period)
    dense_due = _first_due(step0, dense_start, dense_stride)
    for s in range(step0, step1 + 1):
        poincare_due = _record(s, z, poincare_start, steps_per_period, poincare, poincare_due)
        dense_due = _record(s, z, dense_start, dense_stride, dense, dense_due)
        if s == step1:
            break
        tau = tau0 + s * h
        if method == 0:
            _etdrk4_step(z, tau, h, m, omega, ET, E2T, QT, F1T, F2T, F3T, phi_b, f_static,
                         f_dyn, veh, ce, cp, w, a, b, c, r0, r1, r2, r3, znew)
            _etdrk4_tangent_matrix(z, a, b, c, tangents, m, E, E2, Q, F1, F2, F3, phi_b,
                                   veh, ce, cp, dW, DA, DB, DC, D0, D1, D2, D3, S, Vnew,
                                   dy, dv)
            tangents[:, :] = Vnew
            z[:] = znew
        else:
            _rk4_stages(z, tau, h, m, omega, MiK, MiC, Mi, phi_b, f_static, f_dyn, veh, ce, cp,
                        a, b, c, r0, r1, r2, r3, k1, k2, k3, k4)
            _rk4_tangent_matrix(a, b, c, z, tangents, h, m, MiK, MiC, Mi, phi_b, veh, ce, cp,
                                DA, DB, DC, D0, D1, D2, D3, T1, T2, T3, T4, dy, dv)
            _rk4_update(z, h, k1, k2, k3, k4)
        for i in range(m):
            if not abs(z[i]) <= bound:  # also catches NaN
                info[0] = STATUS_UNBOUNDED
                info[1] = s + 1
                return
    info[1] = step1
