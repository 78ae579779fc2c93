"""The Galerkin-discretised CVBVS (Eq. 7) as matrices and arrays, and its linearisation.

Coordinates q = (y1, y2, y_b1 .. y_bn), m = n + 2 of them; the state is z = (q, q').
In the force unit F* (see :mod:`cvbvs.model.dimensionless`) the equations read

    M q'' + C q' + K q + g(q, q') = f_static + f_dyn sin(omega_tau tau)

Row 0 (unsprung mass):  mu1 y1'' + F_tire - F_susp = -mu1 g          [g only if gravity 'full']
Row 1 (sprung mass):    mu2 y2'' + F_susp = -mu2 g
Row 2+j (beam mode j):  1/2 y_bj'' - s (mu1 y1'' + mu2c y2'') phi_j(b) + 1/2 cb y_bj'
                        + 1/2 ((j pi)^4 + kbL) y_bj + kbN P_j(y_b)
                        = -(mu1 + mu2w) g phi_j(b) + (f0 + fp sin(omega_tau tau)) phi_j(x0)

with F_tire = kt1 d + kt2 d^3 + ct1 d' + ct2 d'^3, d = y1 - y_b(b), and F_susp likewise with
e = y2 - y1.  s = -1 is Eq. 7 (F_in = -(m1+m2) g - (m1 y1'' + m2 y2''), Newton's third law),
s = +1 is Eq. 4.  The beam rows see the vehicle only through its inertia, exactly as Eq. 7
writes it; with s = -1 this equals the tire force.  M is block-triangular and invertible.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .dimensionless import Coefficients
from .galerkin import CubicCollocation, cubic_collocation, mode_shapes


@dataclass(frozen=True)
class System:
    """Everything the integrator needs, as plain arrays (one parameter point)."""

    coeffs: Coefficients
    M: np.ndarray  #: (m, m) mass matrix
    C: np.ndarray  #: (m, m) linear damping
    K: np.ndarray  #: (m, m) linear stiffness
    Minv: np.ndarray
    phi_b: np.ndarray  #: (n,) mode shapes at the vehicle
    phi_x0: np.ndarray  #: (n,) mode shapes at the exciter
    f_static: np.ndarray  #: (m,) constant forces (weight, F0)
    f_dyn: np.ndarray  #: (m,) amplitude of the harmonic force
    omega_tau: float  #: forcing frequency in tau units
    vehicle_cubic: np.ndarray  #: (kt2, ct2, ks2, cs2)
    cubic: CubicCollocation  #: the foundation's cubic projection, kbN folded in

    @property
    def n_modes(self) -> int:
        return self.coeffs.n_modes

    @property
    def m(self) -> int:
        return self.coeffs.n_modes + 2

    @property
    def period(self) -> float:
        return 2.0 * np.pi / self.omega_tau

    # --- the vector field, in numpy (reference path; the kernels in integrate.py mirror it) ---
    def internal_cubic(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """g(q, q'): the cubic tire, suspension and foundation forces."""
        kt2, ct2, ks2, cs2 = self.vehicle_cubic
        d = q[0] - self.phi_b @ q[2:]
        dd = v[0] - self.phi_b @ v[2:]
        e = q[1] - q[0]
        de = v[1] - v[0]
        tire = kt2 * d**3 + ct2 * dd**3
        susp = ks2 * e**3 + cs2 * de**3
        out = np.zeros(self.m)
        out[0] = tire - susp
        out[1] = susp
        out[2:] += self.cubic.apply(q[2:])
        return out

    def rhs(self, tau: float, z: np.ndarray) -> np.ndarray:
        """dz/dtau (numpy; for scipy reference integrations and checks)."""
        m = self.m
        q, v = z[:m], z[m:]
        force = self.f_static + self.f_dyn * np.sin(self.omega_tau * tau)
        force = force - self.K @ q - self.C @ v - self.internal_cubic(q, v)
        return np.concatenate([v, self.Minv @ force])

    def first_order_matrix(self, K: np.ndarray | None = None) -> np.ndarray:
        """A = [[0, I], [-M^-1 K, -M^-1 C]], the linear part of dz/dtau."""
        m = self.m
        K = self.K if K is None else K
        return np.block([[np.zeros((m, m)), np.eye(m)],
                         [-self.Minv @ K, -self.Minv @ self.C]])

    def beam_displacement(self, q_beam: np.ndarray, x: np.ndarray | float) -> np.ndarray:
        """y_b(x, tau) = sum_r phi_r(x) y_br(tau); ``q_beam`` has the modes on its last axis."""
        return np.asarray(q_beam) @ mode_shapes(x, self.n_modes).T


def assemble(coeffs: Coefficients, omega_tau: float | None = None) -> System:
    """Build the matrices of one parameter point.

    ``omega_tau`` (the forcing frequency in tau units) is resolved from ``coeffs.omega`` and
    ``coeffs.omega_unit`` unless given.
    """
    c = coeffs
    n = c.n_modes
    m = n + 2
    phi_b = mode_shapes(c.b, n)
    phi_x0 = mode_shapes(c.x0, n)
    beam = slice(2, m)
    s = c.interaction_sign

    M = np.zeros((m, m))
    M[0, 0] = c.mu1
    M[1, 1] = c.mu2_vehicle
    M[beam, beam] = 0.5 * np.eye(n)
    M[beam, 0] = -s * c.mu1 * phi_b
    M[beam, 1] = -s * c.mu2_inertia * phi_b

    def two_point(k_tire: float, k_susp: float, k_beam: np.ndarray) -> np.ndarray:
        # Tire between y1 and y_b(b), suspension between y1 and y2, beam rows diagonal.
        out = np.zeros((m, m))
        out[0, 0] = k_tire + k_susp
        out[0, 1] = -k_susp
        out[0, beam] = -k_tire * phi_b
        out[1, 0] = -k_susp
        out[1, 1] = k_susp
        out[beam, beam] = np.diag(k_beam)
        return out

    r = np.arange(1, n + 1)
    K = two_point(c.kt1, c.ks1, 0.5 * ((r * np.pi) ** 4 + c.kbL))
    C = two_point(c.ct1, c.cs1, np.full(n, 0.5 * c.cb))

    f_static = np.zeros(m)
    if c.gravity_on_vehicle:
        f_static[0] -= c.mu1 * c.g
        f_static[1] -= c.mu2_vehicle * c.g
    if c.gravity_on_beam:
        f_static[beam] -= (c.mu1 + c.mu2_weight) * c.g * phi_b
    f_static[beam] += c.f0 * phi_x0
    f_dyn = np.zeros(m)
    f_dyn[beam] = c.fp * phi_x0

    system = System(
        coeffs=c, M=M, C=C, K=K, Minv=np.linalg.inv(M), phi_b=phi_b, phi_x0=phi_x0,
        f_static=f_static, f_dyn=f_dyn, omega_tau=np.nan,
        vehicle_cubic=np.array([c.kt2, c.ct2, c.ks2, c.cs2]),
        cubic=cubic_collocation(n, c.cubic_projection).scaled(c.kbN),
    )
    if omega_tau is None:
        omega_tau = resolve_omega(system)
    return _with_omega(system, omega_tau)


def _with_omega(system: System, omega_tau: float) -> System:
    from dataclasses import replace

    return replace(system, omega_tau=float(omega_tau))


def resolve_omega(system: System) -> float:
    """The forcing frequency in tau units that ``coeffs.omega`` means (option omega_unit)."""
    c = system.coeffs
    if c.omega_unit == "Omega":
        return c.omega
    if c.omega_unit == "pi_squared":
        return c.omega * np.pi**2
    k = int(c.omega_unit.split("_")[1])
    freqs = linearise(system).frequencies
    if k > len(freqs):
        raise ValueError(f"omega_unit natural_{k}: the system has only {len(freqs)} modes")
    return c.omega * freqs[k - 1]


# --- linearisation --------------------------------------------------------------------------


@dataclass(frozen=True)
class Linearisation:
    """Static equilibrium and the small-oscillation modes about it."""

    q_static: np.ndarray  #: (m,) static equilibrium
    frequencies: np.ndarray  #: damped natural frequencies |lambda|, ascending, tau units
    damping_ratios: np.ndarray  #: -Re(lambda)/|lambda| (negative: unstable)
    eigenvalues: np.ndarray  #: one of each conjugate pair, ordered as ``frequencies``
    stable: bool  #: every eigenvalue has a negative real part
    K_tangent: np.ndarray  #: K + dg/dq at q_static


def static_equilibrium(system: System, max_iter: int = 100) -> np.ndarray:
    """Solve K q + g(q, 0) = f_static by Newton's method with backtracking.

    Starts from the linear solution; with hardening cubic springs that overestimates the
    deflection, from where Newton's iterates decrease monotonically.
    """
    zero = np.zeros(system.m)

    def residual(q):
        return system.K @ q + system.internal_cubic(q, zero) - system.f_static

    q = np.linalg.solve(system.K, system.f_static)
    r = residual(q)
    scale = np.abs(system.f_static).max() + np.finfo(float).tiny
    for _ in range(max_iter):
        if np.abs(r).max() <= 1e-14 * scale:
            return q
        step = np.linalg.solve(tangent_stiffness(system, q), r)
        t = 1.0
        while True:
            trial = q - t * step
            r_trial = residual(trial)
            if np.abs(r_trial).max() < np.abs(r).max() or t < 1e-6:
                break
            t *= 0.5
        if np.abs(trial - q).max() <= 4 * np.finfo(float).eps * np.abs(q).max():
            return trial
        q, r = trial, r_trial
    raise RuntimeError("static equilibrium: Newton's method did not converge")


def tangent_stiffness(system: System, q: np.ndarray) -> np.ndarray:
    """K + dg/dq at (q, q' = 0) (the cubic dampers do not contribute at zero velocity)."""
    kt2, _ct2, ks2, _cs2 = system.vehicle_cubic
    m = system.m
    d = q[0] - system.phi_b @ q[2:]
    e = q[1] - q[0]
    grad_d = np.zeros(m)
    grad_d[0] = 1.0
    grad_d[2:] = -system.phi_b
    grad_e = np.zeros(m)
    grad_e[1], grad_e[0] = 1.0, -1.0
    J = system.K.copy()
    row_tire = 3 * kt2 * d**2 * grad_d
    row_susp = 3 * ks2 * e**2 * grad_e
    J[0] += row_tire - row_susp
    J[1] += row_susp
    J[2:, 2:] += system.cubic.jacobian(q[2:])
    return J


def linearise(system: System) -> Linearisation:
    """Natural frequencies and damping ratios of the system linearised about equilibrium."""
    q_s = static_equilibrium(system)
    Kt = tangent_stiffness(system, q_s)
    lam = np.linalg.eigvals(system.first_order_matrix(Kt))
    # keep one eigenvalue of each complex pair (Im >= 0); real ones are overdamped modes
    lam = lam[lam.imag >= -1e-12 * np.abs(lam).max()]
    order = np.argsort(np.abs(lam))
    lam = lam[order]
    freqs = np.abs(lam)
    zeta = -lam.real / freqs
    return Linearisation(q_static=q_s, frequencies=freqs, damping_ratios=zeta, eigenvalues=lam,
                         stable=bool(np.all(lam.real < 0)), K_tangent=Kt)
