"""Spectrum and main frequency components, on signals whose components are known exactly."""

from fractions import Fraction

import numpy as np
import pytest

from cvbvs.analysis.spectrum import (amplitude_spectrum, component_name, frequency_components,
                                     label_from_key, parse_component)

P, S = 120, 16  # the real config: 120 dense periods, 16 samples per period
T = np.arange(P * S) / S  # time in forcing periods
GOLDEN = (1 + 5**0.5) / 2


def test_names_of_a_sum_of_cosines_on_whole_periods():
    x = 3.0 + 1.0 * np.cos(2 * np.pi * T / 3) + 0.5 * np.cos(2 * np.pi * T + 0.3) \
        + 0.2 * np.cos(2 * np.pi * 2.5 * T + 1.0)
    fc = frequency_components(x, S)
    assert fc.names() == ["f/3", "f", "5f/2"]
    assert fc.label() == "f/3, f, 5f/2"
    # exact amplitudes (coherent sampling: every line on a bin), mean removed
    np.testing.assert_allclose([p.amplitude for p in fc.peaks], [1.0, 0.5, 0.2], rtol=1e-12)
    assert [(p.numerator, p.denominator) for p in fc.peaks] == [(1, 3), (1, 1), (5, 2)]
    assert not fc.broadband and fc.continuous_fraction < 1e-12 and not fc.irrational


def test_boxcar_window_reads_the_same_lines():
    x = np.cos(2 * np.pi * T / 3) + 0.3 * np.cos(2 * np.pi * 2 * T)
    fc = frequency_components(x, S, window="boxcar")
    assert fc.names() == ["f/3", "2f"]
    np.testing.assert_allclose([p.amplitude for p in fc.peaks], [1.0, 0.3], rtol=1e-12)


def test_thresholds_drop_small_lines():
    x = np.cos(2 * np.pi * T) + 0.005 * np.cos(2 * np.pi * 3 * T)  # 0.5 % < 1 %
    assert frequency_components(x, S).names() == ["f"]
    assert frequency_components(x, S, rel_height=0.001, rel_prominence=0.0005).names() == [
        "f", "3f"]


def test_quasi_periodic_record_names_f_and_flags_the_golden_line():
    x = np.cos(2 * np.pi * T) + 0.5 * np.cos(2 * np.pi * GOLDEN * T + 0.4)
    fc = frequency_components(x, S)
    assert fc.names() == ["f"]
    (g,) = fc.irrational
    assert not g.rational and g.name == "1.618f"
    assert g.ratio == pytest.approx(GOLDEN, abs=0.1 / P)  # refined to a tenth of a bin
    assert not fc.broadband  # discrete lines, no continuum
    assert fc.key() == (("f",), True, False)
    assert fc.label() == "f and incommensurate lines"


def test_off_bin_rational_line_is_still_named():
    # f/7 does not fall on a bin when 7 does not divide P = 120 (17.14 bins)
    x = np.cos(2 * np.pi * T / 7) + 0.5 * np.cos(2 * np.pi * T)
    fc = frequency_components(x, S)
    assert fc.names() == ["f/7", "f"]


def test_white_noise_is_continuous():
    x = np.random.default_rng(1).standard_normal(P * S)
    fc = frequency_components(x, S)
    assert fc.broadband and fc.continuous_fraction > 0.4  # ln 2 ~ 0.69 in expectation
    assert "continuous frequency" in fc.label()


def test_lines_on_noise_are_found_above_the_floor():
    rng = np.random.default_rng(2)
    x = np.cos(2 * np.pi * T) + 0.4 * np.cos(2 * np.pi * 2 * T) + 0.05 * rng.standard_normal(
        P * S)
    fc = frequency_components(x, S)
    assert fc.names()[:2] == ["f", "2f"]
    assert not fc.broadband  # 0.05 noise: ~0.2 % of the energy


def test_chaotic_duffing_record_is_continuous_and_periodic_ones_are_not():
    # Duffing delta=0.3, alpha=-1, beta=1, omega=1.2 (Jordan & Smith 2007, Ch. 13; checked in
    # tests/systems.py): gamma = 0.5 chaotic, 0.28 period-2
    from systems import duffing, forced_run

    kw = dict(transient_periods=300, sampled_periods=P, dense_periods=P, dense_per_period=S)
    chaos = forced_run(duffing(0.3, -1, 1, 0.50, 1.2, 192), [1.0, 0.0], **kw)
    p2 = forced_run(duffing(0.3, -1, 1, 0.28, 1.2, 192), [1.0, 0.0], **kw)
    fc = frequency_components(chaos.dense[:, 0], S)
    assert fc.broadband and fc.continuous_fraction > 0.1, fc.continuous_fraction
    fc2 = frequency_components(p2.dense[:, 0], S)
    assert not fc2.broadband and fc2.continuous_fraction < 1e-12
    assert fc2.names()[:3] == ["f/2", "f", "3f/2"]
    assert all(p.denominator in (1, 2) for p in fc2.peaks)


def test_amplitude_spectrum_needs_whole_periods():
    with pytest.raises(ValueError):
        amplitude_spectrum(np.zeros(100), 16)
    ratio, amp = amplitude_spectrum(np.ones(32), 16)
    assert ratio[1] == 0.5 and np.all(amp == 0)  # a constant has no fluctuation


def test_constant_record_has_no_components():
    fc = frequency_components(np.full(P * S, 2.0), S)
    assert fc.peaks == [] and not fc.broadband


def test_component_names_round_trip():
    for m, q, name in [(1, 1, "f"), (2, 1, "2f"), (1, 3, "f/3"), (5, 2, "5f/2"),
                       (11, 6, "11f/6")]:
        assert component_name(Fraction(m, q)) == name
        assert parse_component(name) == Fraction(m, q)
    assert parse_component("4f/6") == Fraction(2, 3)
    with pytest.raises(ValueError):
        parse_component("3")


def test_label_from_key():
    assert label_from_key((("f", "2f"), False, True)) == "f, 2f and continuous frequency"
    assert label_from_key(((), True, True)) == "incommensurate lines and continuous frequency"


def test_to_dict_and_unknown_option():
    fc = frequency_components(np.cos(2 * np.pi * T), S)
    d = fc.to_dict()
    assert d["label"] == "f" and d["peaks"][0]["name"] == "f"
    with pytest.raises(TypeError):
        frequency_components(np.cos(2 * np.pi * T), S, qmax=3)
