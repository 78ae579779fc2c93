"""The paper's figures (and our extensions): name -> kind, inputs, options, caption.

Pure data, importable without matplotlib: the workflow reads it to build the DAG (which
figures this config can draw, and the analysed datasets each reads).  Drawing them is
:mod:`cvbvs.plots.registry`'s job.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from . import paths


#: What a figure of each kind shows and what to look for in it: the second half of every
#: caption (the first says which figure of the paper it is and of what).
READING = {
    "convergence": "Time responses for n = 1, 2, 3 modes overlaid as the paper draws them, "
                   "and each response's difference from the one with the most modes against "
                   "n (log scale): it falls as n grows when the Galerkin expansion converges.",
    "bifurcation": "One dot per forcing period after the transient (a Poincare section) "
                   "against the swept parameter: one dot per value is period-1 motion, k "
                   "dots period-k, a band or cloud quasi-periodic or chaotic motion; the "
                   "colours are the classified motion type, crosses unbounded values.",
    "bifurcation_omegas": "The same Poincare sections at each excitation frequency, one "
                          "panel per omega: compare where the motion stops being period-1.",
    "spectrum_3d": "The amplitude spectrum of the steady state at each value, frequency in "
                   "units of the forcing frequency f: lines at f alone are period-1, extra "
                   "lines at f/k period-k, a continuous floor chaos.",
    "spectrum_3d_omegas": "The same spectra at the other excitation frequencies.",
    "spectrum_map": "The spectra as a heat map (value x frequency / f, colour the amplitude "
                    "on a log scale): sub-harmonic rows (f/2, f/3) and broad bands show "
                    "where the motion leaves period-1.",
    "spectrum_map_omegas": "The same heat maps at the other excitation frequencies.",
    "four_panel": "Waveform, spectrum, phase portrait and Poincare section of one value: a "
                  "closed curve and one Poincare point is period-1, k points period-k, a "
                  "closed ring quasi-periodic motion, a scattered set chaos.",
    "envelope": "The envelope max |y_b(x, tau)| and the extremes of the beam's displacement "
                "along its length for representative values, with the position of the "
                "maximum against the parameter: the abstract claims it is not at midspan.",
}


def _paper(kind, inputs, caption, **options):
    caption = f"{caption}. {READING[kind]}" if kind in READING else caption
    return {"kind": kind, "inputs": list(inputs), "options": options, "caption": caption}


def _build_paper_figures() -> dict[str, dict[str, Any]]:
    figs: dict[str, dict[str, Any]] = {
        "fig03": _paper("convergence", [("convergence", 1.95)],
                        "Fig. 3: responses of y2 and yb for n = 1, 2, 3, convergence to the "
                        "largest n and against the extrapolated limit"),
    }
    bif = {  # figure number at omega = 1.95, figure number of the two other speeds
        "kbN": (5, 9, (1.58, 3.15)), "mu": (10, 14, (1.15, 3.15)),
        "fp": (15, 19, (1.15, 3.15)), "dx": (20, 24, (1.07, 2.98)),
    }
    for study, (n1, n2, others) in bif.items():
        one = [(study, 1.95)]
        two = [(study, w) for w in others]
        figs[f"fig{n1:02d}a"] = _paper("bifurcation", one,
                                       f"Fig. {n1}(a): bifurcation diagrams of y2, yb1 ({study})")
        figs[f"fig{n1:02d}b"] = _paper("spectrum_3d", one,
                                       f"Fig. {n1}(b): 3-D frequency spectra ({study})")
        figs[f"fig{n1:02d}b_map"] = _paper("spectrum_map", one,
                                           f"Fig. {n1}(b) as heat maps ({study})")
        figs[f"fig{n2:02d}a"] = _paper("bifurcation_omegas", two,
                                       f"Fig. {n2}(a1, a2): bifurcation diagrams of yb1 "
                                       f"({study})", dofs=["yb1"])
        figs[f"fig{n2:02d}b"] = _paper("spectrum_3d_omegas", two,
                                       f"Fig. {n2}(b1, b2): 3-D spectra of yb1 ({study})",
                                       dof="yb1")
        figs[f"fig{n2:02d}b_map"] = _paper("spectrum_map_omegas", two,
                                           f"Fig. {n2}(b) as heat maps ({study})", dof="yb1")
        allw = sorted(set(others) | {1.95})
        figs[f"{study}_omegas"] = _paper("bifurcation_omegas", [(study, w) for w in allw],
                                         f"Bifurcation diagrams of y2, yb1 at every omega "
                                         f"({study})", dofs=["y2", "yb1"])
        figs[f"{study}_envelope"] = _paper("envelope", one,
                                           f"Displacement along the beam ({study})")
    examples = {
        "kbN": [(6, 55.955e10, "quasi-periodic"), (7, 103.075e10, "chaotic"),
                (8, 176.7e10, "period-2 (value of the body text)")],
        "mu": [(11, 3.45e-2, "quasi-periodic"), (12, 5.573e-2, "period-3"),
               (13, 6.847e-2, "chaotic")],
        "fp": [(16, 0.926e-2, "period-1"), (17, 1.388e-2, "quasi-periodic"),
               (18, 2.609e-2, "chaotic")],
        "dx": [(21, -0.367, "quasi-periodic"), (22, -0.117, "period-3"),
               (23, -0.083, "chaotic")],
    }
    for study, rows in examples.items():
        src = [(f"examples-{study}", 1.95)]
        for num, value, claim in rows:
            figs[f"fig{num:02d}"] = _paper("four_panel", src,
                                           f"Fig. {num}: {study} = {value:g}, paper: {claim}",
                                           value=value)
        figs[f"examples_{study}_envelope"] = _paper(
            "envelope", src, f"Displacement along the beam at the example points ({study})",
            indices=None, count=4)
    figs["fig08_caption"] = _paper("four_panel", [("examples-kbN", 1.95)],
                                   "Fig. 8 at the caption's kbN = 17.67e10", value=17.67e10)
    # Our extensions at omega = 1.95: the diagnostic profile, and the kbN sweep under other
    # readings of the paper (config/config.yaml, "Extensions").
    extensions = {
        "diag-kbN": "diagnostic profile (not a reading of the paper), kbN sweep",
        "diag-fp": "diagnostic profile (not a reading of the paper), fp sweep",
        "kbN-eq7": "kbN sweep with the cubic term as Eq. 7 prints it",
        "kbN-gravity-full": "kbN sweep with gravity also on the vehicle masses",
        "kbN-light-beam": "kbN sweep with A = 0.77 m^2 (light-beam profile)",
    }
    for study, what in extensions.items():
        src = [(study, 1.95)]
        figs[f"{study}_bifurcation"] = _paper("bifurcation", src,
                                              f"Bifurcation diagrams of y2, yb1: {what}",
                                              lyapunov=True)
        figs[f"{study}_spectrum_map"] = _paper("spectrum_map", src,
                                               f"Frequency spectra as heat maps: {what}")
    return figs


PAPER_FIGURES: dict[str, dict[str, Any]] = _build_paper_figures()


def dataset_path(root: str | Path, study: str, omega: float) -> Path:
    """The pipeline's file of one study and omega under ``root``: ``root/study/omega<omega>.nc``."""
    return Path(root) / study / f"omega{paths.format_number(omega)}.nc"


def paper_inputs(name: str, root: str | Path | None = None) -> list[Path]:
    """The analysed datasets the named figure reads, in order (default: the pipeline's
    ``results/analysed``)."""
    figure = PAPER_FIGURES[name]
    if root is None:
        return [Path(paths.analysed_file(s, paths.format_number(w)))
                for s, w in figure["inputs"]]
    return [dataset_path(root, s, w) for s, w in figure["inputs"]]
