"""From a profile's SI values to the dimensionless coefficients of Eqs. 5-8.

Scales (Eq. 5): lengths by L, time by 1/Omega with Omega = sqrt(EI/(rho A))/L^2, and -- our
choice, so that the two vehicle equations and the beam equations share one unit -- forces by
F* = rho A L^2 Omega^2 = EI/L^2.  A mass m then becomes m/(rho A L), a spring k becomes
k/(rho A L Omega^2), a cubic spring k3 becomes k3 L/(rho A Omega^2), a damper c becomes
c/(rho A L Omega) and a cubic damper c3 becomes c3 L Omega/(rho A).  Dividing the vehicle rows by
their mass recovers the coefficients printed in Eq. 7 (e.g. kt2 L^2/(m1 Omega^2)).

Beam rows (Galerkin, int phi_i phi_j = delta_ij/2):
    1/2 y_bj'' + 1/2 cb_hat y_bj' + 1/2 ((j pi)^4 + kbL) y_bj + kbN * P_j(y_b)
        = [F_in phi_j(b) + (f0 + fp sin(omega_tau tau)) phi_j(x0)] / F*
with cb_hat = cb/(rho A Omega), kbL = kb1 L^4/(EI), kbN = kb2 L^6/(EI) = kb2 L^2/(rho A Omega^2)
(Eq. 8), fp = Fp/F*, f0 = F0/F*.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, fields, replace
from typing import Any

from .profile import Profile, ProfileError

#: Names a caller may override at the dimensionless level (``simulate(profile, kbN=...)``).
OVERRIDABLE = ("kbN", "kbL", "mu", "fp", "f0", "omega", "b", "x0", "dx", "n_modes")


@dataclass(frozen=True)
class Coefficients:
    """Every dimensionless coefficient of the model, for one parameter point.

    Vehicle quantities are in the common force unit F* (see module docstring).  Three
    sprung-mass ratios are kept apart because option ``mu_scope`` may change only one of them.
    """

    n_modes: int
    b: float  #: vehicle position x = B/L
    x0: float  #: exciter position x = X0/L
    # beam
    cb: float  #: cb/(rho A Omega)
    kbL: float  #: kb1 L^4/(EI)
    kbN: float  #: kb2 L^6/(EI)
    # vehicle
    mu1: float  #: m1/(rho A L)
    mu2_vehicle: float  #: m2/(rho A L) in the sprung-mass equation
    mu2_inertia: float  #: m2/(rho A L) in the inertia term of F_in (Eq. 8's mu)
    mu2_weight: float  #: m2/(rho A L) in the weight on the beam
    kt1: float
    kt2: float
    ct1: float
    ct2: float
    ks1: float
    ks2: float
    cs1: float
    cs2: float
    g: float  #: g/(L Omega^2)
    # load
    f0: float  #: F0/F*, signed along +y (option f0_direction applied)
    fp: float  #: Fp/F*
    omega: float  #: the dimensionless omega as given (unit: option omega_unit)
    # switches (numeric copies of the options the model needs)
    interaction_sign: float  #: -1 for Eq. 7 (Newton), +1 for Eq. 4
    gravity_on_beam: bool
    gravity_on_vehicle: bool
    cubic_projection: str
    omega_unit: str

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    @property
    def mu(self) -> float:
        """Eq. 8's mass ratio mu = m2/(rho A L) (the value in the interaction force)."""
        return self.mu2_inertia

    @property
    def dx(self) -> float:
        """Eq. 8's position relation b - x0."""
        return self.b - self.x0


@dataclass(frozen=True)
class Scales:
    """The SI scales of the nondimensionalisation, for turning results back into SI."""

    L: float  #: m
    Omega: float  #: rad/s
    force: float  #: N, F* = rho A L^2 Omega^2
    mass: float  #: kg, rho A L


def scales(profile: Profile) -> Scales:
    be = profile.beam
    Omega = math.sqrt(be["E"] * be["I"] / (be["rho"] * be["A"])) / be["L"] ** 2
    mass = be["rho"] * be["A"] * be["L"]
    return Scales(L=be["L"], Omega=Omega, force=mass * be["L"] * Omega**2, mass=mass)


def coefficients(profile: Profile, **overrides: Any) -> Coefficients:
    """The dimensionless coefficients of ``profile``, with dimensionless overrides applied.

    Precedence: ``overrides`` > ``profile.dimensionless`` > what Table 1 (``profile``'s SI
    values) implies.  ``dx`` sets b and/or x0 according to option ``dx_moves``.
    """
    for key in overrides:
        if key not in OVERRIDABLE:
            raise ProfileError(f"override {key!r}: unknown (allowed: {list(OVERRIDABLE)})")
    be, ve, lo, ge, op = (profile.beam, profile.vehicle, profile.load, profile.geometry,
                          profile.options)
    sc = scales(profile)
    L, Om, rhoA = be["L"], sc.Omega, be["rho"] * be["A"]
    EI = be["E"] * be["I"]

    def spring(k):
        return k / (rhoA * L * Om**2)

    def spring3(k):
        return k * L / (rhoA * Om**2)

    def damper(c):
        return c / (rhoA * L * Om)

    def damper3(c):
        return c * L * Om / rhoA

    F0 = lo["table1_load"] if op["table1_load_is"] == "F0" else 0.0
    Fp = lo["table1_load"] if op["table1_load_is"] == "Fp" else 0.0
    mu2_table = ve["m2"] / sc.mass
    implied = {
        "kbN": be["kb2"] * L**6 / EI,
        "kbL": be["kb1"] * L**4 / EI,
        "mu": mu2_table,
        "fp": Fp / sc.force,
        "f0": F0 / sc.force,
        "omega": 2 * math.pi * lo["omega0_hz"] / Om,
    }
    if op["omega_unit"] != "Omega" and "omega" not in profile.dimensionless:
        # Table 1's 20 Hz is a physical frequency: it only means something in tau units.
        implied["omega"] = _convert_omega_from_tau(implied["omega"], op["omega_unit"])
    values = {**implied, **profile.dimensionless}
    values.update({k: v for k, v in overrides.items() if k not in ("b", "x0", "dx", "n_modes")})

    n_modes = overrides.get("n_modes", ge["n_modes"])
    b = overrides.get("b", ge["b"])
    x0 = overrides.get("x0", ge["x0"])
    clash = geometry_clash(op["dx_moves"], overrides)
    if clash:
        raise ProfileError(f"dx: {clash}")
    if "dx" in overrides:
        b, x0 = _positions_for_dx(overrides["dx"], b, x0, op["dx_moves"])
    _check_override_ranges(values, n_modes, b, x0)

    mu = values["mu"]
    everywhere = op["mu_scope"] == "everywhere"
    gravity = op["gravity"]
    return Coefficients(
        n_modes=int(n_modes), b=float(b), x0=float(x0),
        cb=be["cb"] / (rhoA * Om), kbL=values["kbL"], kbN=values["kbN"],
        mu1=ve["m1"] / sc.mass,
        mu2_vehicle=mu if everywhere else mu2_table,
        mu2_inertia=mu,
        mu2_weight=mu if everywhere else mu2_table,
        kt1=spring(ve["kt1"]), kt2=spring3(ve["kt2"]),
        ct1=damper(ve["ct1"]), ct2=damper3(ve["ct2"]),
        ks1=spring(ve["ks1"]), ks2=spring3(ve["ks2"]),
        cs1=damper(ve["cs1"]), cs2=damper3(ve["cs2"]),
        g=ve["g"] / (L * Om**2),
        f0=values["f0"] * (1.0 if op["f0_direction"] == "as_printed" else -1.0),
        fp=values["fp"], omega=values["omega"],
        interaction_sign=-1.0 if op["interaction_sign"] == "newton" else 1.0,
        gravity_on_beam=gravity in ("paper", "full"),
        gravity_on_vehicle=gravity == "full",
        cubic_projection=op["cubic_projection"],
        omega_unit=op["omega_unit"],
    )


#: option dx_moves -> the positions a dx sets (so they cannot also be given)
DX_SETS = {"vehicle": ("b",), "exciter": ("x0",), "both": ("b", "x0")}


def geometry_clash(dx_moves: str, given) -> str | None:
    """Why the geometry keys ``given`` (a subset of b, x0, dx) over-determine the positions,
    or None: dx sets b and/or x0 (option dx_moves), so a position it sets cannot be given
    too -- one of the two would be silently ignored."""
    if "dx" not in given:
        return None
    clash = [k for k in DX_SETS[dx_moves] if k in given]
    if not clash:
        return None
    sets = {"vehicle": "b = x0 + dx", "exciter": "x0 = b - dx",
            "both": "b = (1 + dx)/2 and x0 = (1 - dx)/2"}[dx_moves]
    return (f"dx and {' and '.join(clash)} over-determine the geometry (with option "
            f"dx_moves = {dx_moves}, dx sets {sets}): give one of them")


def _positions_for_dx(dx: float, b: float, x0: float, moves: str) -> tuple[float, float]:
    if moves == "vehicle":
        return x0 + dx, x0
    if moves == "exciter":
        return b, b - dx
    return 0.5 + dx / 2, 0.5 - dx / 2


def _convert_omega_from_tau(omega_tau: float, unit: str) -> float:
    if unit == "pi_squared":
        return omega_tau / math.pi**2
    raise ProfileError(
        f"options.omega_unit: {unit!r} needs an explicit dimensionless.omega (a natural "
        "frequency depends on the other parameters)"
    )


def _check_override_ranges(values: dict, n_modes: Any, b: Any, x0: Any) -> None:
    if isinstance(n_modes, bool) or not isinstance(n_modes, int) or n_modes < 1:
        raise ProfileError(f"n_modes: must be an integer >= 1, got {n_modes!r}")
    for name, value in (("b", b), ("x0", x0)):
        if not isinstance(value, (int, float)) or not 0.0 <= value <= 1.0:
            raise ProfileError(f"{name}: must lie in [0, 1], got {value!r}")
    for name in ("kbN", "kbL", "fp", "f0"):
        v = values[name]
        if not isinstance(v, (int, float)) or not math.isfinite(v) or v < 0:
            raise ProfileError(f"{name}: must be a finite number >= 0, got {v!r}")
    for name in ("mu", "omega"):
        v = values[name]
        if not isinstance(v, (int, float)) or not math.isfinite(v) or v <= 0:
            raise ProfileError(f"{name}: must be a finite number > 0, got {v!r}")


def report(profile: Profile, **overrides: Any) -> dict[str, float]:
    """Every dimensionless number Table 1 implies, with the SI scales (for the book and tests)."""
    sc = scales(profile)
    c = coefficients(profile, **overrides)
    be = profile.beam
    return {
        "Omega_rad_s": sc.Omega,
        "force_scale_N": sc.force,
        "mass_scale_kg": sc.mass,
        "kbL": c.kbL,
        "kbN": c.kbN,
        "mu": c.mu,
        "mu1": c.mu1,
        "f0": c.f0,
        "fp": c.fp,
        "omega_of_omega0": 2 * math.pi * profile.load["omega0_hz"] / sc.Omega,
        "cb": c.cb,
        "g": c.g,
        "weight_on_beam": (c.mu1 + c.mu2_weight) * c.g,
        "kt1": c.kt1, "ks1": c.ks1, "ct1": c.ct1, "cs1": c.cs1,
        "kt2": c.kt2, "ks2": c.ks2, "ct2": c.ct2, "cs2": c.cs2,
        "beam_mass_kg": be["rho"] * be["A"] * be["L"],
    }
