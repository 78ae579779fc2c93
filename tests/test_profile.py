"""Profile loading and validation: every bad field is named; the defaults are documented."""

import math

import pytest
import yaml

from cvbvs.model.dimensionless import coefficients, report
from cvbvs.model.profile import OPTIONS, Profile, ProfileError, builtin_profiles, load_profile


def literal_dict():
    return load_profile("literal").to_dict()


def test_builtin_profiles_load_and_round_trip():
    assert {"literal", "light-beam", "diagnostic"} <= set(builtin_profiles())
    for name in builtin_profiles():
        p = load_profile(name)
        assert Profile.from_dict(yaml.safe_load(p.to_yaml())) == p
        assert set(p.options) == set(OPTIONS)


def test_every_option_has_a_documented_default_among_its_values():
    for name, (allowed, default, why) in OPTIONS.items():
        assert default in allowed, name
        assert len(why) > 40, f"option {name} needs a reason for its default"


@pytest.mark.parametrize(
    "mutate, field",
    [
        (lambda d: d["vehicle"].update(m3=1.0), "profile.vehicle.m3"),
        (lambda d: d.update(colour="red"), "profile.colour"),
        (lambda d: d["beam"].update(L="long"), "profile.beam.L"),
        (lambda d: d["vehicle"].update(m1=0.0), "profile.vehicle.m1"),
        (lambda d: d["vehicle"].update(m2=-5.0), "profile.vehicle.m2"),
        (lambda d: d["vehicle"].update(kt1=0.0), "profile.vehicle.kt1"),
        (lambda d: d["beam"].update(E=-1.0), "profile.beam.E"),
        (lambda d: d["beam"].update(kb2=-1.0), "profile.beam.kb2"),
        (lambda d: d["geometry"].update(n_modes=0), "profile.geometry.n_modes"),
        (lambda d: d["geometry"].update(n_modes=2.5), "profile.geometry.n_modes"),
        (lambda d: d["geometry"].update(b=1.2), "profile.geometry.b"),
        (lambda d: d["geometry"].update(x0=-0.1), "profile.geometry.x0"),
        (lambda d: d["options"].update(gravity="sideways"), "profile.options.gravity"),
        (lambda d: d["options"].update(colour="red"), "profile.options.colour"),
        (lambda d: d["dimensionless"].update(kbM=1.0), "profile.dimensionless.kbM"),
        (lambda d: d["dimensionless"].update(mu=0.0), "profile.dimensionless.mu"),
        (lambda d: d["beam"].pop("rho"), "profile.beam.rho"),
        (lambda d: d["load"].update(omega0_hz=math.inf), "profile.load.omega0_hz"),
        (lambda d: d["vehicle"].update(g=True), "profile.vehicle.g"),
    ],
)
def test_invalid_field_is_named(mutate, field):
    d = literal_dict()
    mutate(d)
    with pytest.raises(ProfileError) as err:
        Profile.from_dict(d)
    assert str(err.value).startswith(field + ":"), str(err.value)


def test_invalid_yaml_file_is_named(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("beam: [unclosed\n")
    with pytest.raises(ProfileError, match="not valid YAML"):
        load_profile(bad)
    with pytest.raises(ProfileError, match="neither a built-in profile"):
        load_profile(tmp_path / "missing.yaml")


def test_overrides_are_validated_by_name():
    p = load_profile("literal")
    with pytest.raises(ProfileError, match="override 'kbn'"):
        coefficients(p, kbn=1.0)
    with pytest.raises(ProfileError, match="^b:"):
        coefficients(p, b=1.5)
    with pytest.raises(ProfileError, match="^n_modes:"):
        coefficients(p, n_modes=0)
    with pytest.raises(ProfileError, match="^mu:"):
        coefficients(p, mu=-1.0)


def test_table1_dimensionless_values_match_reproduction_notes():
    """REPRODUCTION-NOTES.md, 'Measured': values computed by hand from Table 1 and Eqs. 5, 8."""
    r = report(load_profile("literal"))
    assert r["Omega_rad_s"] == pytest.approx(3.3214, abs=1e-4)
    assert r["kbL"] == pytest.approx(71_984, rel=1e-4)
    assert r["kbN"] == pytest.approx(1.46e6, rel=5e-3)
    assert r["mu"] == pytest.approx(1.63, rel=5e-3)
    assert r["omega_of_omega0"] == pytest.approx(37.8, rel=2e-3)
    # sweeps.md: m2/(rho A L^2) = 9.07e-2, kb1/(rho A Omega^2) = 7.2e4
    assert r["mu"] / 18.0 == pytest.approx(9.07e-2, rel=1e-3)
    # A = 0.77 puts mu at the start of the swept range (1.6e-2)
    assert report(load_profile("light-beam"))["mu"] == pytest.approx(1.63e-2, rel=5e-3)


def test_hand_computed_coefficients():
    """Eq. 7's coefficients, recomputed here from Table 1 with the paper's own grouping."""
    p = load_profile("literal")
    c = coefficients(p)
    L, E, A, I, rho = 18.0, 2.0e11, 7.7e-3, 3.5e-4, 7850.0
    Om = math.sqrt(E * I / (rho * A)) / L**2
    m1, m2 = 364.0, 1776.0
    # Eq. 7 divides the unsprung row by m1: kt2 L^2/(m1 Omega^2), cs2 Omega L^2/m1, ...
    assert c.kt2 / c.mu1 == pytest.approx(4.0e6 * L**2 / (m1 * Om**2), rel=1e-12)
    assert c.cs2 / c.mu2_vehicle == pytest.approx(5.0e4 * Om * L**2 / m2, rel=1e-12)
    assert c.ct1 / c.mu1 == pytest.approx(2.0e4 / (m1 * Om), rel=1e-12)
    assert c.cb == pytest.approx(3.0e2 / (rho * A * Om), rel=1e-12)
    assert c.kbN == pytest.approx(3.0e6 * L**2 / (rho * A * Om**2), rel=1e-12)
    assert c.f0 == pytest.approx(5.0e4 / (rho * A * L**2 * Om**2), rel=1e-12)
    assert c.g == pytest.approx(9.81 / (L * Om**2), rel=1e-12)


def test_options_change_what_they_say():
    p = load_profile("literal")
    inertia_only = p.replace(options={"mu_scope": "inertia_only"})
    c_all = coefficients(p, mu=0.05)
    c_in = coefficients(inertia_only, mu=0.05)
    assert c_all.mu2_vehicle == c_all.mu2_weight == c_all.mu2_inertia == 0.05
    assert c_in.mu2_inertia == 0.05 and c_in.mu2_vehicle == pytest.approx(1.6323, rel=1e-4)
    assert coefficients(p.replace(options={"f0_direction": "downward"})).f0 < 0
    d = literal_dict()
    d["options"]["table1_load_is"] = "Fp"
    d["dimensionless"] = {}
    as_fp = coefficients(Profile.from_dict(d))
    assert as_fp.f0 == 0.0 and as_fp.fp == pytest.approx(0.2314, rel=1e-3)
    # dx moves the vehicle, the exciter, or both about midspan
    assert coefficients(p, dx=-0.2).b == pytest.approx(0.3)
    ex = coefficients(p.replace(options={"dx_moves": "exciter"}), dx=-0.2)
    assert (ex.b, ex.x0) == (pytest.approx(0.25), pytest.approx(0.45))
    both = coefficients(p.replace(options={"dx_moves": "both"}), dx=-0.2)
    assert (both.b, both.x0) == (pytest.approx(0.4), pytest.approx(0.6))
    assert coefficients(p.replace(options={"interaction_sign": "eq4"})).interaction_sign == 1.0
    off = coefficients(p.replace(options={"gravity": "off"}))
    assert not off.gravity_on_beam and not off.gravity_on_vehicle
