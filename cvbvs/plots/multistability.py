"""What several starts per value add to a bifurcation diagram (studies with ``starts``): the
Poincare samples of every other attractor a value's starts reached (open rings in the
attractor's motion colour; attractor 0 is the one from rest, already drawn as dots), and a
triangle at the top of the panel at each value whose attractors are not robust to the step
size (``attractor_robust`` = 0: a start reached another attractor at twice the steps per
period)."""

from __future__ import annotations

import numpy as np
from matplotlib.transforms import blended_transform_factory

from ..analysis.classify import MOTION_CODES
from ..paper.vocabulary import period_label
from . import style as st

OTHER_ATTRACTORS = "other attractors (several starts)"
NOT_ROBUST = "not robust to the step size"
NOT_ROBUST_COLOUR = "#d62728"


def _label_of_code(code: int) -> str:
    names = {v: k for k, v in MOTION_CODES.items()}
    return names.get(int(code)) or period_label(int(code))


def draw_attractors(ax, ds, dof: str, size: float) -> dict[str, str]:
    """Draw the other attractors and the robustness marks; returns legend entries."""
    legend: dict[str, str] = {}
    if "attractor_poincare_displacement" not in ds:
        return legend
    p = st.parameter_name(ds)
    x = ds[p].values.astype(float)
    pts = ds["attractor_poincare_displacement"].sel(dof=dof).transpose(
        p, "attractor", "attractor_period").values
    codes = ds["attractor_motion"].transpose(p, "attractor").values
    for j in range(1, pts.shape[1]):
        for i in np.flatnonzero(codes[:, j] >= 0):
            y = pts[i, j][np.isfinite(pts[i, j])]
            colour = st.motion_colour(_label_of_code(codes[i, j]))
            ax.scatter(np.full(y.size, x[i]), y, s=size * 3, facecolors="none",
                       edgecolors=colour, linewidths=0.4, rasterized=True
                       ).set_gid("attractor:other")
            legend[OTHER_ATTRACTORS] = "0.4"
    robust = ds["attractor_robust"].transpose(p, "attractor").values
    bad = (robust == 0).any(axis=1)
    if bad.any():
        trans = blended_transform_factory(ax.transData, ax.transAxes)
        line, = ax.plot(x[bad], np.full(bad.sum(), 0.97), ls="none", marker="v", ms=3.5,
                        color=NOT_ROBUST_COLOUR, transform=trans, clip_on=False)
        line.set_gid("not-robust")
        legend[NOT_ROBUST] = NOT_ROBUST_COLOUR
    return legend
