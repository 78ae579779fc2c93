"""cvbvs/paper/claims.yaml and cvbvs.paper.claims: the paper's claims, their validation and
evaluation."""

import re
from collections import Counter
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
import yaml

from cvbvs.paper import claims as C
from cvbvs.paper import vocabulary as V
from cvbvs.paper.claims import evaluate, evaluate_all, evaluate_trend, load_claims
from cvbvs.paper.vocabulary import LABELS, SECTIONS, SWEEP_RANGES, VERDICTS, flag_word

PAPER = Path(__file__).resolve().parents[2] / "shared" / "paper" / "zhou2016-cvbvs.txt"
if not PAPER.exists():
    PAPER = Path("/work/shared/paper/zhou2016-cvbvs.txt")

#: The pipeline's grids (config/config.yaml), the same as the paper's inferred grids.
GRIDS = {"kbN": 1.4725e10 * np.arange(2, 141), "mu": 5.308e-4 * np.arange(30, 170),
         "fp": 4.2076e-4 * np.arange(12, 136), "dx": np.arange(-60, 61) / 120}
OMEGAS = {"kbN": (1.58, 1.95, 3.15), "mu": (1.15, 1.95, 3.15), "fp": (1.15, 1.95, 3.15),
          "dx": (1.07, 1.95, 2.98)}
DOFS = ["y1", "y2", "yb1", "yb2"]


@pytest.fixture(scope="module")
def claims():
    return load_claims()


@pytest.fixture(scope="module")
def by_id(claims):
    return {c["id"]: c for c in claims}


def make_ds(study, x, labels, omega=1.95, amp=None):
    """A study dataset with motion labels (names) and, optionally, amplitudes per value."""
    x = np.asarray(x, dtype=float)
    codes = np.array([LABELS.index(s) for s in labels], dtype=np.int8)
    coord = V.COORDINATES[study]
    ds = xr.Dataset(coords={coord: x, "dof": DOFS}, attrs={"omega": omega, "parameter": coord})
    ds["motion"] = xr.DataArray(codes, dims=coord, attrs={
        "flag_values": np.arange(len(LABELS), dtype=np.int8), "flag_meanings": " ".join(flag_word(s) for s in LABELS)})
    a = np.ones(x.size) if amp is None else np.asarray(amp, dtype=float)
    ds["displacement_max"] = ((coord, "dof"), np.outer(a / 2, np.ones(len(DOFS))))
    ds["displacement_min"] = ((coord, "dof"), -np.outer(a / 2, np.ones(len(DOFS))))
    return ds


def claim(**kw):
    base = {"id": "test", "section": "3.2", "study": "kbN", "omega": 1.95, "kind": "interval",
            "lower": 2.945e10, "upper": 8.835e10, "bounds": "closed", "motion": "period-5",
            "quote": "q"}
    base.update(kw)
    return C.validate_claim(base)


# --------------------------------------------------------------------------- the YAML
def test_yaml_loads_and_validates(claims):
    assert 100 <= len(claims) <= 200
    assert len({c["id"] for c in claims}) == len(claims)
    for c in claims:
        assert set(c) == set(C.FIELDS)
        assert c["quote"].strip()


def test_claims_in_paper_order(claims):
    order = [SECTIONS.index(c["section"]) for c in claims]
    assert order == sorted(order)
    counts = Counter(c["section"] for c in claims)
    assert counts["abstract"] >= 4 and counts["4"] >= 10
    assert counts["3.2"] >= 30 and counts["3.3"] >= 30 and counts["3.4"] >= 30
    assert counts["3.5"] >= 12 and counts["3.1"] >= 2
    at = Counter((c["study"], c["omega"]) for c in claims if c["kind"] in ("interval", "point"))
    assert at[("kbN", 1.95)] >= 15 and at[("kbN", 1.58)] >= 9 and at[("kbN", 3.15)] >= 6
    assert at[("mu", 1.95)] >= 20 and at[("fp", 1.95)] >= 18 and at[("dx", 1.95)] >= 10


def test_every_trend_and_general_claim_says_how_or_why_not(claims):
    for c in claims:
        if c["kind"] in ("trend", "general"):
            assert isinstance(c["testable"], bool), c["id"]
            assert (c["how"] if c["testable"] else c["why_not"]), c["id"]
    untestable = [c["id"] for c in claims if c["kind"] in ("trend", "general")
                  and not c["testable"]]
    assert "abstract-1" in untestable and "3.4-g2" in untestable


def test_intervals_inside_the_sweep_ranges(claims):
    for c in claims:
        if c["study"] not in SWEEP_RANGES:
            continue
        lo, hi = SWEEP_RANGES[c["study"]]
        for f in ("lower", "upper"):
            v = c[f]
            if v is None:
                continue
            inside = lo - 1e-9 * abs(lo) - 1e-12 <= v <= hi + 1e-9 * abs(hi) + 1e-12
            assert inside or "typo" in (c["note"] or "").lower(), (c["id"], f, v)
        if c["lower"] is not None and c["upper"] is not None:
            assert c["lower"] <= c["upper"]


def test_bounds_on_the_paper_grid_or_documented(claims):
    """Printed bounds sit on the grid the printed values imply, except the rounded sweep
    ends (mu 1.6, 9.0; fp 0.5, 5.7) and values whose note says they are off the grid."""
    for c in claims:
        s = c["study"]
        if s not in V.PAPER_GRID_STEPS:
            continue
        step, scale = V.PAPER_GRID_STEPS[s], V.DISPLAY_SCALE[s]
        for f in ("lower", "upper"):
            v = c[f]
            if v is None or v in SWEEP_RANGES[s]:
                continue
            off = abs(v - round(v / step) * step) / scale
            assert off <= V.EDGE_TOL or "off the" in (c["note"] or ""), (c["id"], f, v, off)


def _normalise(text):
    return re.sub(r"\s+", " ", text).strip()


@pytest.mark.skipif(not PAPER.exists(), reason="paper text not available")
def test_quotes_are_the_papers_words(claims):
    text = _normalise(PAPER.read_text(encoding="utf-8"))
    for c in claims:
        pos = 0
        for piece in c["quote"].split(" ... "):
            i = text.find(_normalise(piece), pos)
            assert i >= 0, (c["id"], piece)
            pos = i + len(_normalise(piece))


SPOT = [
    # id, lower, upper, motion, a fragment of the quote
    ("3.2-w1.95-1", 2.945e10, 4.418e10, "period-5",
     "In the interval [2.945, 4.418]×1010, the coupled system presents periodic-5 motion"),
    ("3.2-w1.95-2", 5.89e10, 17.67e10, "chaotic", "5.89×1010 < kbN < 17.67×1010"),
    ("3.2-w1.95-7", 83.933e10, 89.823e10, "period-3", "[83.933, 89.833]×1010"),
    ("3.2-w1.95-9", 103.075e10, 103.075e10, "chaotic", "kbN=103.075×1010"),
    ("3.2-w1.58-10", 184.063e10, 206.15e10, "period-2", "[184.063, 206.15]×1010"),
    ("3.2-w3.15-6", 159.03e10, 206.15e10, "quasi-periodic", "When kbN > 159.03×1010"),
    ("3.3-w1.95-16", 5.573e-2, 5.573e-2, "period-3", "μ=5.573×10−2"),
    ("3.3-w1.95-21", 7.219e-2, 9.0e-2, "period-1", "[7.219, 9.0]×10−2"),
    ("3.3-w3.15-3", 6.688e-2, 6.741e-2, "chaotic", "[6.688, 6.741]×10−2"),
    ("3.4-w1.95-5", 0.926e-2, 0.926e-2, "period-1", "fp=0.926×102"),
    ("3.4-w1.15-3", 2.945e-2, 4.208e-2, "chaotic", "[2.945, 4.208]×10−2"),
    ("3.4-w3.15-5", 4.754e-2, 4.754e-2, "period-5", "fp=4.754×10−2"),
    ("3.5-w1.95-5", -0.183, -0.133, "chaotic", "[−0.183, −0.133]"),
    ("3.5-w1.95-10", 0.0, 0.0, "quasi-periodic", "quasi-periodic motion at Δx=0"),
]


@pytest.mark.parametrize("cid, lower, upper, motion, fragment", SPOT)
def test_spot_checks_against_the_paper(by_id, cid, lower, upper, motion, fragment):
    c = by_id[cid]
    assert c["lower"] == pytest.approx(lower) and c["upper"] == pytest.approx(upper)
    assert c["motion"] == motion
    assert fragment in c["quote"]
    assert c["kind"] == ("point" if lower == upper else "interval")


def test_spot_check_lists_and_omegas(by_id):
    c = by_id["3.2-w1.95-4"]
    assert c["motion"] == ["period-1", "period-3", "period-5", "period-6", "quasi-periodic"]
    assert (c["lower"], c["upper"], c["omega"]) == (29.45e10, 57.428e10, 1.95)
    assert by_id["3.2-w1.58-1"]["omega"] == 1.58 and by_id["3.3-w1.15-1"]["variable"] == "yb1"
    assert by_id["3.2-w1.95-10"]["exceptions"] == [117.8e10, 119.273e10]
    assert by_id["3.4-w3.15-7"]["bounds"] == "half-open"
    assert by_id["3.4-w3.15-7"]["open_end"] == "lower"


@pytest.mark.parametrize("cid, word", [
    ("3.2-w1.95-7", "89.823"), ("3.2-w1.95-15", "176.7"), ("3.4-w1.95-5", "10⁻²"),
    ("3.4-w3.15-5", "does not contain"), ("3.4-w3.15-6", "off the fp grid"),
    ("3.5-w1.95-9", "Contradiction"), ("3.5-w1.95-10", "Contradiction"),
    ("3.2-w3.15-2", "Contradiction"), ("3.3-g3", "Contradiction"),
])
def test_typos_and_contradictions_are_documented(by_id, cid, word):
    assert word in by_id[cid]["note"]


# --------------------------------------------------------------------------- validation
def _write(tmp_path, entries):
    p = tmp_path / "claims.yaml"
    p.write_text(yaml.safe_dump({"claims": entries}, allow_unicode=True), encoding="utf-8")
    return p


GOOD = {"id": "x-1", "section": "3.2", "study": "kbN", "omega": 1.95, "kind": "interval",
        "lower": 2.945e10, "upper": 4.418e10, "bounds": "closed", "motion": "period-5",
        "quote": "q"}


@pytest.mark.parametrize("change, field", [
    ({"colour": "red"}, "colour"),
    ({"kind": "range"}, "kind"),
    ({"lower": 5e10}, "lower"),
    ({"motion": "period-13"}, "motion"),
    ({"motion": ["period-1"]}, "motion"),
    ({"motion": "quasiperiodic"}, "motion"),
    ({"lower": "2.945e10"}, "lower"),
    ({"section": "3.9"}, "section"),
    ({"study": "speed"}, "study"),
    ({"bounds": "half-open"}, "open_end"),
    ({"variable": "y3"}, "variable"),
    ({"exceptions": [9e10]}, "exceptions"),
    ({"kind": "point"}, "upper"),
    ({"omega": None}, "omega"),
    ({"testable": True}, "testable"),
])
def test_validation_names_claim_and_field(tmp_path, change, field):
    with pytest.raises(ValueError, match=rf"'x-1'.*'{field}'"):
        load_claims(_write(tmp_path, [{**GOOD, **change}]))


@pytest.mark.parametrize("hook, match", [
    ({"name": "nonsense"}, "needs name"),
    ({"name": "across_omega", "metric": "chaotic_fraction", "expect": "up"}, "expect"),
    ({"name": "across_omega", "metric": "chaos", "expect": "increasing"}, "unknown metric"),
    ({"name": "across_omega", "metric": "chaotic_fraction", "expect": "max_at"}, "at"),
    ({"name": "halves", "metric": "switch_rate", "expect": "lower_higher", "colour": 1},
     "no parameter"),
    ({"name": "types_present", "types": ["chaos"]}, "unknown motions"),
])
def test_validation_of_hooks(tmp_path, hook, match):
    trend = {"id": "t-1", "section": "4", "study": "general", "kind": "trend", "quote": "q",
             "testable": True, "how": "somehow", "hook": hook}
    with pytest.raises(ValueError, match=rf"'t-1'.*'hook'.*{match}"):
        load_claims(_write(tmp_path, [trend]))


def test_validation_of_trend_fields_and_duplicates(tmp_path):
    trend = {"id": "t-1", "section": "4", "study": "general", "kind": "general", "quote": "q"}
    with pytest.raises(ValueError, match="'t-1'.*'testable'"):
        load_claims(_write(tmp_path, [trend]))
    with pytest.raises(ValueError, match="'t-1'.*'how'"):
        load_claims(_write(tmp_path, [{**trend, "testable": True}]))
    with pytest.raises(ValueError, match="'t-1'.*'why_not'"):
        load_claims(_write(tmp_path, [{**trend, "testable": False}]))
    with pytest.raises(ValueError, match="'x-1'.*'id'.*duplicate"):
        load_claims(_write(tmp_path, [GOOD, GOOD]))
    assert len(load_claims(_write(tmp_path, [GOOD, {**trend, "testable": False,
                                                     "why_not": "no data"}]))) == 2


# --------------------------------------------------------------------------- evaluate
X = 1.4725e10 * np.arange(2, 12)          # kbN 2.945e10 ... 16.195e10, 10 values


def test_evaluate_interval_verdicts():
    c = claim(lower=X[0], upper=X[4])       # five values
    agree = make_ds("kbN", X, ["period-5"] * 4 + ["chaotic"] + ["period-1"] * 5)
    r = evaluate(c, agree)
    assert r["verdict"] == "agrees" and r["fraction"] == pytest.approx(0.8)
    assert r["n_values"] == 5 and r["counts"] == {"period-5": 4, "chaotic": 1}
    assert r["values"] == pytest.approx(X[:5].tolist())
    partly = make_ds("kbN", X, ["period-5"] * 2 + ["chaotic"] * 8)
    assert evaluate(c, partly)["verdict"] == "partly"
    disagree = make_ds("kbN", X, ["period-1"] * 10)
    r = evaluate(c, disagree)
    assert r["verdict"] == "disagrees" and r["fraction"] == 0
    outside = claim(lower=150e10, upper=160e10)
    r = evaluate(outside, disagree)
    assert r["verdict"] == "not testable" and r["n_values"] == 0


def test_evaluate_open_bounds_exceptions_and_undecided():
    labels = ["chaotic"] + ["period-2"] * 3 + ["chaotic"] * 6
    ds = make_ds("kbN", X, labels)
    c = claim(lower=X[0], upper=X[4], bounds="open", motion="period-2")
    r = evaluate(c, ds)
    assert r["n_values"] == 3 and r["verdict"] == "agrees"
    assert evaluate(c, ds, honour_open=False)["verdict"] == "partly"
    half = claim(lower=X[0], upper=X[3], bounds="half-open", open_end="lower",
                 motion="period-2")
    assert evaluate(half, ds)["n_values"] == 3
    ex = claim(lower=X[0], upper=X[4], motion="period-2", exceptions=[X[0], X[4]])
    r = evaluate(ex, ds)
    assert r["excluded"] == pytest.approx([X[0], X[4]]) and r["verdict"] == "agrees"
    assert evaluate(ex, ds, drop_exceptions=False)["verdict"] == "partly"
    und = make_ds("kbN", X, ["undecided"] * 3 + ["period-5"] * 2 + ["period-1"] * 5)
    r = evaluate(claim(lower=X[0], upper=X[4]), und)
    assert r["n_decided"] == 2 and r["verdict"] == "agrees"
    r = evaluate(claim(lower=X[0], upper=X[2]), und)
    assert r["verdict"] == "not testable" and r["reason"] == "no decided label"
    unb = make_ds("kbN", X, ["unbounded"] * 10)
    assert evaluate(claim(), unb)["verdict"] == "disagrees"


def test_evaluate_point_claims():
    ds = make_ds("kbN", X, ["period-1"] * 4 + ["chaotic"] + ["period-3"] * 5)
    p = claim(kind="point", lower=8.84e10, upper=8.84e10, motion="chaotic", bounds=None)
    r = evaluate(p, ds)
    assert r["verdict"] == "agrees" and r["nearest"] == pytest.approx(8.835e10)
    assert r["distance"] == pytest.approx(0.005e10)
    q = claim(kind="point", lower=X[0], upper=X[0], motion="quasi-periodic", bounds=None)
    assert evaluate(q, ds)["verdict"] == "disagrees"
    far = claim(kind="point", lower=9.6e10, upper=9.6e10, motion="chaotic", bounds=None)
    r = evaluate(far, ds)
    assert r["verdict"] == "not testable" and r["distance"] > 0.5e10
    per = claim(kind="point", lower=X[7], upper=X[7], motion="periodic", bounds=None)
    assert evaluate(per, ds)["verdict"] == "agrees"


def test_evaluate_periodic_mixed_and_lists():
    ds = make_ds("kbN", X, ["period-1", "period-3", "period-2", "period-12", "period-3",
                            "quasi-periodic", "chaotic", "quasi-periodic", "chaotic", "chaotic"])
    assert evaluate(claim(lower=X[0], upper=X[4], motion="periodic"), ds)["verdict"] == "agrees"
    assert evaluate(claim(lower=X[0], upper=X[4], motion="period-3"), ds)["verdict"] == "partly"
    assert evaluate(claim(lower=X[5], upper=X[9], motion="mixed"), ds)["verdict"] == "agrees"
    single = make_ds("kbN", X, ["chaotic"] * 10)
    assert evaluate(claim(motion="mixed"), single)["verdict"] == "disagrees"
    lst = claim(lower=X[5], upper=X[9], motion=["quasi-periodic", "chaotic"])
    assert evaluate(lst, ds)["verdict"] == "agrees"
    r = evaluate(lst, single)          # every value matches, but only one of the two types
    assert r["verdict"] == "partly" and "only one" in r["reason"]
    lst2 = claim(lower=X[0], upper=X[9], motion=["period-1", "period-3", "quasi-periodic"])
    assert evaluate(lst2, ds)["verdict"] == "partly"     # 4 of 10


def test_evaluate_refuses_wrong_dataset_and_labels():
    ds = make_ds("kbN", X, ["period-5"] * 10, omega=1.58)
    with pytest.raises(ValueError, match="omega"):
        evaluate(claim(), ds)
    with pytest.raises(ValueError, match="coordinate 'mu'"):
        evaluate(claim(study="mu", lower=2e-2, upper=3e-2), make_ds("kbN", X, ["period-5"] * 10))
    bad = make_ds("kbN", X, ["period-5"] * 10)
    bad["motion"].attrs["flag_meanings"] = " ".join(LABELS[:-1] + ("maybe",))
    with pytest.raises(ValueError, match="unknown motion names"):
        evaluate(claim(), bad)
    other = make_ds("kbN", X, ["period-5"] * 10)
    other["motion_y2"] = other["motion"]
    assert evaluate(claim(), other, motion_var="motion_y2")["verdict"] == "agrees"


def test_evaluate_with_sparse_codes_and_transients():
    """The analysis' codes: k for period-k, 100+ for the others, 0 undecided (int16)."""
    names = [f"period_{k}" for k in range(1, 16)] + ["quasi_periodic", "chaotic", "transient",
                                                     "unbounded", "undecided"]
    codes = list(range(1, 16)) + [100, 101, 102, 103, 0]
    ds = make_ds("kbN", X, ["period-1"] * 10)
    ds["motion"] = xr.DataArray(np.array([5, 5, 102, 0, 15, 101, 101, 1, 1, 1], np.int16),
                                dims="kbN", attrs={"flag_values": np.array(codes, np.int16),
                                                   "flag_meanings": " ".join(names)})
    r = evaluate(claim(lower=X[0], upper=X[3]), ds)
    assert r["verdict"] == "agrees" and r["n_decided"] == 2
    assert r["counts"] == {"period-5": 2, "transient": 1, "undecided": 1}
    assert evaluate(claim(lower=X[4], upper=X[4], motion="periodic"), ds)["verdict"] == "agrees"
    assert evaluate(claim(lower=X[4], upper=X[6], motion="chaotic"), ds)["verdict"] == "partly"


def test_evaluate_on_the_paper_claim(by_id):
    """The brief's example: P5 on [2.945, 4.418]e10 at omega = 1.95 (k = 2, 3)."""
    x = GRIDS["kbN"]
    labels = ["period-5" if v <= 4.418e10 + 1e7 else "period-1" for v in x]
    r = evaluate(by_id["3.2-w1.95-1"], make_ds("kbN", x, labels))
    assert r["verdict"] == "agrees" and r["n_values"] == 2
    assert evaluate(by_id["3.2-w1.95-2"], make_ds("kbN", x, labels))["verdict"] == "disagrees"


def test_untestable_general_claims(by_id):
    ds = make_ds("fp", GRIDS["fp"], ["period-1"] * GRIDS["fp"].size)
    for cid in ("abstract-1", "3.4-g2", "3.1-g1"):
        r = evaluate(by_id[cid], ds)
        assert r["verdict"] == "not testable" and r["reason"] == by_id[cid]["why_not"]
    nohook = {**by_id["3.4-g3"], "hook": None}
    r = evaluate_trend(nohook, ds)
    assert r["verdict"] == "not testable" and "by hand" in r["reason"]


# --------------------------------------------------------------------------- trends
def _trend(hook, **kw):
    base = {"id": "t", "section": "4", "study": "general", "kind": "trend", "quote": "q",
            "testable": True, "how": "h", "hook": hook}
    base.update(kw)
    return C.validate_claim(base)


def test_trend_chaotic_fraction_across_omega():
    x = GRIDS["mu"][:20]
    dss = [make_ds("mu", x, ["chaotic"] * n + ["period-1"] * (20 - n), omega=w)
           for n, w in ((10, 1.15), (6, 1.95), (2, 3.15))]
    dec = _trend({"name": "across_omega", "studies": ["mu"], "metric": "chaotic_fraction",
                  "expect": "decreasing"})
    r = evaluate_trend(dec, dss)
    assert r["verdict"] == "agrees"
    assert r["details"]["mu"]["chaotic_fraction"] == pytest.approx([0.5, 0.3, 0.1])
    inc = _trend({"name": "across_omega", "studies": ["mu"], "metric": "chaotic_fraction",
                  "expect": "increasing"})
    assert evaluate_trend(inc, dss)["verdict"] == "disagrees"
    lag = _trend({"name": "across_omega", "studies": ["mu"], "metric": "first_chaotic",
                  "expect": "max_at", "at": 3.15})
    assert evaluate_trend(lag, dss)["verdict"] == "disagrees"     # chaos starts at x[0] always
    calm = [make_ds("mu", x, ["period-1"] * 20, omega=w) for w in (1.15, 3.15)]
    assert evaluate_trend(dec, calm)["verdict"] == "not testable"
    assert evaluate_trend(dec, dss[:1])["verdict"] == "not testable"   # one omega only
    peak = _trend({"name": "across_omega", "studies": ["mu"], "metric": "switch_rate",
                   "expect": "max_at", "at": 1.95})
    mixed = [make_ds("mu", x, ["period-1"] * 20, omega=1.15),
             make_ds("mu", x, ["chaotic", "period-1"] * 10, omega=1.95),
             make_ds("mu", x, ["period-1"] * 19 + ["chaotic"], omega=3.15)]
    assert evaluate_trend(peak, mixed)["verdict"] == "agrees"


def test_trend_amplitude_along_parameter_and_argmax():
    x = GRIDS["kbN"][:30]
    down = make_ds("kbN", x, ["period-1"] * 30, amp=np.linspace(2, 1, 30))
    up = make_ds("kbN", x, ["period-1"] * 30, amp=np.linspace(1, 2, 30), omega=3.15)
    c = _trend({"name": "along_parameter", "studies": ["kbN"], "expect": "decreasing",
                "dofs": ["y2", "yb1"]})
    assert evaluate_trend(c, down)["verdict"] == "agrees"
    assert evaluate_trend(c, up)["verdict"] == "disagrees"
    assert evaluate_trend(c, [down, up])["verdict"] == "partly"
    xd = GRIDS["dx"]
    bump = np.exp(-((xd + 0.2) / 0.05) ** 2)
    arg = _trend({"name": "argmax_away", "studies": ["dx"], "value": 0.0})
    assert evaluate_trend(arg, make_ds("dx", xd, ["period-1"] * xd.size, amp=bump)
                          )["verdict"] == "agrees"
    centre = np.exp(-(xd / 0.05) ** 2)
    assert evaluate_trend(arg, make_ds("dx", xd, ["period-1"] * xd.size, amp=centre)
                          )["verdict"] == "disagrees"


def test_trend_halves_jump_symmetry_types():
    x = GRIDS["fp"][:40]
    lab = ["chaotic", "period-3"] * 10 + ["period-1"] * 20
    ds = make_ds("fp", x, lab)
    lower = _trend({"name": "halves", "studies": ["fp"], "metric": "switch_rate",
                    "expect": "lower_higher"})
    assert evaluate_trend(lower, ds)["verdict"] == "agrees"
    upper = _trend({"name": "halves", "studies": ["fp"], "metric": "complex_fraction",
                    "expect": "upper_higher"})
    assert evaluate_trend(upper, ds)["verdict"] == "disagrees"
    amp = np.ones(40)
    amp[25:] = 3.0
    jds = make_ds("fp", x, lab, amp=amp)
    jump = _trend({"name": "jump", "studies": ["fp"], "at": float(x[25])})
    assert evaluate_trend(jump, jds)["verdict"] == "agrees"
    nojump = _trend({"name": "jump", "studies": ["fp"]}, lower=float(x[0]), upper=float(x[20]))
    assert evaluate_trend(nojump, jds)["verdict"] == "disagrees"
    xd = GRIDS["dx"]
    half = ["period-1"] * 30 + ["chaotic"] * 31
    sym = half + half[::-1][1:]
    sym_c = _trend({"name": "symmetry", "studies": ["dx"]})
    assert evaluate_trend(sym_c, make_ds("dx", xd, sym))["verdict"] == "agrees"
    asym = ["period-1"] * 61 + ["chaotic"] * 60
    assert evaluate_trend(sym_c, make_ds("dx", xd, asym))["verdict"] == "disagrees"
    types = _trend({"name": "types_present", "studies": ["fp"],
                    "types": ["periodic", "quasi-periodic", "chaotic"]})
    assert evaluate_trend(types, ds)["verdict"] == "partly"       # no quasi-periodic value
    assert evaluate_trend(types, make_ds("fp", x, ["quasi-periodic"] + lab[1:])
                          )["verdict"] == "agrees"
    trans = _trend({"name": "transition", "studies": ["fp"], "from_types": ["chaotic"],
                    "to_types": ["periodic"]})
    assert evaluate_trend(trans, ds)["verdict"] == "agrees"
    alt = _trend({"name": "alternation", "studies": ["fp"], "min_changes": 2})
    assert evaluate_trend(alt, ds)["verdict"] == "agrees"
    assert evaluate_trend(alt, make_ds("fp", x, ["period-1"] * 40))["verdict"] == "disagrees"


def test_trend_convergence():
    n = np.arange(1, 9)
    ds = xr.Dataset(coords={"n_modes": n, "dof": DOFS, "sample": np.arange(50)},
                    attrs={"omega": 1.95})
    amp = np.array([0.5, 1.0, 1.01, 1.02, 1.02, 1.02, 1.02, 1.02])
    ds["displacement_max"] = (("n_modes", "dof"), np.outer(amp / 2, np.ones(len(DOFS))))
    ds["displacement_min"] = (("n_modes", "dof"), -np.outer(amp / 2, np.ones(len(DOFS))))
    wave = np.sin(np.linspace(0, 6, 50))
    ds["yb_midspan"] = (("n_modes", "sample"), np.outer(amp, wave))
    ds["yb_exciter"] = (("n_modes", "sample"), np.outer([0.1, 0.2, 0.5, 0.8, 1, 1, 1, 1], wave))
    small = _trend({"name": "convergence", "check": "n1_smaller", "dofs": ["y2", "yb_midspan"]})
    assert evaluate_trend(small, ds)["verdict"] == "agrees"
    close = _trend({"name": "convergence", "check": "n2_n3_close", "dofs": ["y2", "yb_midspan"]})
    assert evaluate_trend(close, ds)["verdict"] == "agrees"
    conv = _trend({"name": "convergence", "check": "n2_converged",
                   "dofs": ["y2", "yb_midspan", "yb_exciter"]})
    r = evaluate_trend(conv, ds)
    assert r["verdict"] == "partly" and r["details"]["yb_exciter"]["verdict"] == "disagrees"


def _study_sets(rng):
    """Random labels and amplitudes on the pipeline grids, every study and omega."""
    out = []
    for study, x in GRIDS.items():
        for w in OMEGAS[study]:
            lab = rng.choice(["period-1", "period-2", "period-3", "quasi-periodic", "chaotic",
                              "undecided"], size=x.size, p=[0.5, 0.1, 0.1, 0.1, 0.15, 0.05])
            out.append(make_ds(study, x, lab, omega=w, amp=rng.uniform(0.5, 2, x.size)))
    n = np.arange(1, 9)
    conv = xr.Dataset(coords={"n_modes": n, "dof": DOFS, "sample": np.arange(16)},
                      attrs={"omega": 1.95})
    conv["displacement_max"] = (("n_modes", "dof"), rng.uniform(1, 2, (8, 4)))
    conv["displacement_min"] = (("n_modes", "dof"), -rng.uniform(1, 2, (8, 4)))
    for v in ("yb_midspan", "yb_exciter"):
        conv[v] = (("n_modes", "sample"), rng.normal(size=(8, 16)))
    return out + [conv]


def test_every_claim_evaluates(claims):
    results = evaluate_all(_study_sets(np.random.default_rng(1)), claims)
    assert [r["id"] for r in results] == [c["id"] for c in claims]
    assert {r["verdict"] for r in results} <= set(VERDICTS)
    by = {r["id"]: r for r in results}
    assert by["abstract-1"]["verdict"] == "not testable"
    tested = [c for c in claims if c["kind"] in ("interval", "point")]
    assert all(by[c["id"]]["verdict"] != "not testable" or by[c["id"]]["n_decided"] == 0
               for c in tested)
    for c in claims:
        if c["kind"] in ("trend", "general") and c["testable"]:
            assert by[c["id"]]["details"], c["id"]
    assert evaluate_all([], claims)[10]["verdict"] == "not testable"
