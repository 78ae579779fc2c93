"""Every figure kind on the pipeline's own datasets: the tiny runs under .test/ (skipped if
absent) and, marked slow, the full run's files under results/datasets."""

from pathlib import Path

import pytest
from test_plots_data import flat

from cvbvs.plots import make_figure
from cvbvs.plots import style as st
from cvbvs.plots.registry import load

ROOT = Path(__file__).resolve().parents[1]
TINY = sorted((ROOT / ".test" / "results" / "datasets").glob("*/omega*.nc"))
FULL = sorted((ROOT / "results" / "datasets").glob("*/omega*.nc"))


def kinds_for(path: Path) -> list[tuple[str, dict]]:
    if path.parent.name == "convergence":
        return [("convergence", {}), ("envelope", {})]
    return [("bifurcation", {}), ("spectrum_map", {}), ("spectrum_3d", {}),
            ("four_panel", {"index": 0}), ("envelope", {})]


def check(path: Path, out: Path):
    ds = load(path)
    p = st.parameter_name(ds)
    for kind, options in kinds_for(path):
        fig = make_figure(kind, ds, out_stem=out / f"{path.parent.name}-{path.stem}-{kind}",
                          formats=("png",), dpi=72, **options)
        assert fig.axes
        if kind == "bifurcation":
            assert flat(fig.axes[-1].get_xlabel()).startswith(st.SYMBOLS[p])
            offsets = fig.axes[0].collections[0].get_offsets()
            finite = ds["poincare_displacement"].sel(dof="y2").notnull().sum().item()
            assert len(offsets) == finite
    return sorted(out.glob(f"{path.parent.name}-{path.stem}-*.png"))


@pytest.mark.skipif(not TINY, reason="no .test/results/datasets (run the tiny pipeline)")
@pytest.mark.parametrize("path", TINY, ids=lambda p: f"{p.parent.name}/{p.name}")
def test_tiny_datasets(path, tmp_path):
    pngs = check(path, tmp_path)
    assert len(pngs) == len(kinds_for(path))
    assert all(p.stat().st_size > 3000 for p in pngs)


@pytest.mark.slow
@pytest.mark.skipif(not FULL, reason="no results/datasets")
@pytest.mark.parametrize("path", FULL, ids=lambda p: f"{p.parent.name}/{p.name}")
def test_full_datasets(path, tmp_path):
    pngs = check(path, tmp_path)
    assert len(pngs) == len(kinds_for(path))
