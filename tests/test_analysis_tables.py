"""Tables 2-5: the parser of the paper's transcription, range merging and the outputs."""

import csv
import textwrap

import numpy as np
import pytest

from cvbvs.analysis import tables
from cvbvs.analysis.tables import (PAPER_TABLES, comparison_markdown, merge_ranges,
                                   parse_components, parse_paper_tables, parse_range,
                                   to_markdown, write_csv)

SAMPLE = textwrap.dedent("""\
    # Tables

    ## Table 2 – Main frequency components for different nonlinear support stiffness (kbN, ×10^10)

    | # | ω | Range (×10^10) | Main frequency components | Implied regime (inferred) | Body text over this range | Conf. |
    |---|---|---|---|---|---|---|
    | 1 | 1.58 | 2.945 ≤ kbN ≤ 20.615 | f/3, 2f/3, f, 7f/5 [sic: 7f/3?], 3f | P3 | chaos | M |
    | 2 | 1.58 | 20.615 < kbN ≤ 50.065 | f, 2f, 3f and frequency demultiplication | QP | x | **L** (why) |

    ## Table 5 – Main frequency components for different position relation (Δx)

    | # | ω | Range | Main frequency components | Implied regime (inferred) | Body text over this range | Conf. |
    |---|---|---|---|---|---|---|
    | 1 | 1.95 | −0.383 < Δx < −0.317 | f/6, 5f/6, f, etc. | QP | QP | H |
    """)


def test_parser_on_a_sample(tmp_path):
    p = tmp_path / "tables.md"
    p.write_text(SAMPLE, encoding="utf-8")
    t = parse_paper_tables(p)
    assert sorted(t) == [2, 5]
    r1, r2 = t[2]
    assert (r1.index, r1.omega) == (1, 1.58)
    assert r1.low == pytest.approx(2.945e10) and r1.high == pytest.approx(20.615e10)
    assert r1.low_inclusive and r1.high_inclusive
    assert r1.components == ["f/3", "2f/3", "f", "7f/5", "3f"] and r1.sic == ["7f/3?"]
    assert r1.confidence == "M"
    assert not r2.low_inclusive and r2.extras == ["frequency demultiplication"]
    assert r2.confidence == "L"
    (r5,) = t[5]
    assert (r5.low, r5.high) == (-0.383, -0.317) and r5.extras == ["etc."]
    assert r5.contains(-0.35) and not r5.contains(-0.317)


@pytest.mark.skipif(not PAPER_TABLES.exists(), reason="transcription not available")
def test_parser_on_the_transcription():
    t = parse_paper_tables()
    # row counts the transcriber checked (12/15/14/9)
    assert {k: len(v) for k, v in t.items()} == {2: 12, 3: 15, 4: 14, 5: 9}
    assert [r.omega for r in t[2]].count(1.95) == 6
    row = t[3][6]  # Table 3 row 7, omega 1.95: the f/6 side-bands
    assert row.index == 7 and row.components[0] == "f/6" and row.extras == ["etc."]
    assert t[4][2].extras == ["continuous frequency"]
    assert t[5][0].omega == 1.07 and t[5][0].components == ["f", "2f", "3f", "4f", "5f"]
    for rows in t.values():
        for r in rows:
            assert r.low < r.high and r.components


def test_parse_helpers():
    assert parse_range("20.615 < kbN ≤ 50.065") == (20.615, 50.065, False, True, "kbN")
    assert parse_range("−0.5 < Δx < −0.367")[:2] == (-0.5, -0.367)
    with pytest.raises(ValueError):
        parse_range("about 3")
    names, sic, extras = parse_components("f, 2f, 3f and frequency demultiplication.")
    assert names == ["f", "2f", "3f"] and extras == ["frequency demultiplication"]
    names, _, extras = parse_components("f/3, 2f/3, f, 4f/3, …, 4f, etc.")
    assert names == ["f/3", "2f/3", "f", "4f/3", "4f"] and extras == ["etc."]
    with pytest.raises(ValueError):
        parse_components("f, two f")


def test_merge_ranges_paper_format():
    values = np.array([1, 2, 3, 4, 5, 6]) * 2.945e10
    labels = ["f", "f", "f/2, f", "f/2, f", "f/2, f", "f"]
    motions = ["period-1", "period-1", "period-2", "period-2", "transient", "period-1"]
    rows = merge_ranges(values, labels, omega=1.95, symbol="kbN", scale=1e10, motions=motions)
    assert [r.range_text for r in rows] == ["2.945 ≤ kbN ≤ 5.89", "5.89 < kbN ≤ 14.725",
                                            "14.725 < kbN ≤ 17.67"]
    assert [r.n_values for r in rows] == [2, 3, 1]
    assert rows[1].motions == "period-2 x2, transient x1"
    assert rows[0].first == pytest.approx(2.945) and rows[2].last == pytest.approx(17.67)
    with pytest.raises(ValueError):
        merge_ranges([1, 2], ["f"])


def test_csv_markdown_and_comparison(tmp_path):
    p = tmp_path / "tables.md"
    p.write_text(SAMPLE, encoding="utf-8")
    paper = parse_paper_tables(p)[2]
    rows = merge_ranges(np.array([3.0, 10.0, 30.0, 40.0]) * 1e10, ["f", "f", "f, 2f", "f, 2f"],
                        omega=1.58, symbol="kbN", scale=1e10)
    out = write_csv(rows, tmp_path / "t2.csv")
    with open(out, encoding="utf-8") as fh:
        got = list(csv.DictReader(fh))
    assert [g["components"] for g in got] == ["f", "f, 2f"]
    assert got[1]["range_text"] == "10 < kbN ≤ 40"
    md = to_markdown(rows, "Table 2, omega 1.58")
    # cells, whatever the padding of the columns
    md_rows = [[c.strip() for c in ln.strip("|").split("|")] for ln in md.splitlines()
               if ln.startswith("|")]
    assert md.startswith("### Table 2") and md_rows[2][:3] == ["1.58", "3 ≤ kbN ≤ 10", "f"]
    assert set(md_rows[1][0]) <= {"-", ":"}  # the header rule
    cmp = comparison_markdown(rows, paper, 2)
    lines = [ln for ln in cmp.splitlines() if ln.startswith("| 1.58")]
    assert len(lines) == 2
    assert "#1" in lines[0] and "2.945 ≤ kbN ≤ 20.615" in lines[0]
    # overlaps use the sampled values of a run (30..40), not the printed range (10 < kbN)
    assert rows[0].paper_rows == "#1" and rows[1].paper_rows == "#2"
    wide = merge_ranges(np.array([3.0, 40.0]) * 1e10, ["f", "f"], omega=1.58, symbol="kbN",
                        scale=1e10)
    tables.annotate_overlaps(wide, paper, 1e10)
    assert wide[0].paper_rows == "#1, #2"


def test_study_ranges_from_an_analysis_dataset():
    xr = pytest.importorskip("xarray")
    a = xr.Dataset({"main_components": ("mu", np.array(["f", "f", "f/3, f"], dtype=object)),
                    "motion_label": ("mu", np.array(["period-1", "period-1", "period-3"],
                                              dtype=object))},
                   coords={"mu": [0.016, 0.017, 0.018]}, attrs={"parameter": "mu",
                                                                 "omega": 1.95})
    rows = tables.study_ranges(a)
    assert [r.range_text for r in rows] == ["1.6 ≤ μ ≤ 1.7", "1.7 < μ ≤ 1.8"]
    assert rows[0].omega == 1.95 and rows[1].motions == "period-3 x1"


def test_write_table(tmp_path):
    xr = pytest.importorskip("xarray")
    p = tmp_path / "tables.md"
    p.write_text(SAMPLE, encoding="utf-8")

    def analysis(omega, labels):
        n = len(labels)
        return xr.Dataset({"main_components": ("kbN", np.array(labels, dtype=object)),
                           "motion_label": ("kbN", np.array(["period-1"] * n, dtype=object))},
                          coords={"kbN": 2.945e10 * np.arange(1, n + 1)},
                          attrs={"parameter": "kbN", "omega": omega})

    out = tables.write_table([analysis(1.95, ["f", "f/2, f"]), analysis(1.58, ["f", "f"])], 2,
                             tmp_path / "out", paper_path=p)
    assert sorted(out) == ["comparison", "csv", "markdown"]
    text = out["comparison"].read_text(encoding="utf-8")
    assert "| 1.58 | 2.945 ≤ kbN ≤ 5.89 | f |" in text and "| 1.95 |" in text
    with open(out["csv"], encoding="utf-8") as fh:
        got = list(csv.DictReader(fh))
    assert [g["omega"] for g in got] == ["1.58", "1.95", "1.95"]
    with pytest.raises(ValueError):
        tables.write_table([analysis(1.58, ["f"])], 3, tmp_path / "x", paper_path=p)
