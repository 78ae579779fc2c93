"""The paper's facts in one place: motion labels, display scales, symbols, tables, thresholds.

Motion labels are spelled one way everywhere in the code, the claims and the book:
``"period-3"``, ``"quasi-periodic"``, ``"chaotic"``, ``"transient"``, ``"unbounded"``,
``"undecided"``.  Only the CF attribute ``flag_meanings`` of a dataset's int ``motion``
variable spells them with underscores (``period_3 quasi_periodic ...``), because a CF flag
meaning is one blank-free word; :func:`flag_word` and :func:`label_of_flag` convert at that
boundary and nowhere else.

Display facts follow the paper's printing: kbN in units of 1e10, mu and fp in 1e-2, dx as is
(:data:`PARAMETER_EXPONENT`, :data:`DISPLAY_SCALE`); Tables 2-5 are built from the studies of
:data:`TABLE_STUDIES`.  The thresholds of the claim verdicts are defined at the end.
"""

from __future__ import annotations

import re

# --------------------------------------------------------------------------- motion labels
PERIOD_PREFIX = "period-"
QUASI_PERIODIC = "quasi-periodic"
CHAOTIC = "chaotic"
TRANSIENT = "transient"
UNBOUNDED = "unbounded"
UNDECIDED = "undecided"
#: The largest period the classifier looks for (and the claims name).
MAX_PERIOD = 12


def period_label(k: int) -> str:
    """3 -> 'period-3'."""
    return f"{PERIOD_PREFIX}{int(k)}"


_PERIOD_RE = re.compile(r"period-([1-9][0-9]*)")


def period_of(label: str) -> int | None:
    """'period-3' -> 3; None for a label that is no period."""
    m = _PERIOD_RE.fullmatch(str(label))
    return int(m[1]) if m else None


def is_periodic(label: str) -> bool:
    """A period-k label, any k >= 1 (labels above MAX_PERIOD are accepted in datasets)."""
    k = period_of(label)
    return k is not None and k >= 1


PERIODS = tuple(period_label(k) for k in range(1, MAX_PERIOD + 1))
PERIOD_1 = PERIODS[0]
#: Every label a dataset may carry, in the display order of count tables.
LABELS = PERIODS + (QUASI_PERIODIC, CHAOTIC, TRANSIENT, UNDECIDED, UNBOUNDED)
LABEL_ORDER = LABELS
#: Labels that say the classifier could not decide (left out of every fraction and count).
NOT_DECIDED = (UNDECIDED, TRANSIENT)
#: Motion kinds (the label without its period), as classify reports them; the order gives
#: the int8 flags of the ``motion_kind`` variable.
MOTION_KINDS = (UNDECIDED, "periodic", QUASI_PERIODIC, CHAOTIC, UNBOUNDED, TRANSIENT)


def is_label(name: str) -> bool:
    return name in LABELS or is_periodic(name)


def flag_word(label: str) -> str:
    """A label as a CF flag meaning (one word): 'quasi-periodic' -> 'quasi_periodic'."""
    return str(label).replace("-", "_")


def label_of_flag(word: str) -> str:
    """A CF flag meaning back to its label: 'period_3' -> 'period-3'."""
    return str(word).replace("_", "-")


def sort_labels(labels) -> list[str]:
    """Distinct labels in :data:`LABEL_ORDER` (unknown ones last, alphabetically)."""
    rank = {k: i for i, k in enumerate(LABEL_ORDER)}
    return sorted(set(labels), key=lambda s: (rank.get(s, len(rank)), s))


# --------------------------------------------------------------------------- claims' words
#: "periodic" (any period-k) and "mixed" (at least two types) are claim words, not labels.
PERIODIC = "periodic"
MIXED = "mixed"
#: Motion names a claim may use.
CLAIM_MOTIONS = PERIODS + (PERIODIC, QUASI_PERIODIC, CHAOTIC, MIXED)
VERDICTS = ("agrees", "partly", "disagrees", "not testable")
SECTIONS = ("abstract", "3.1", "3.2", "3.3", "3.4", "3.5", "4")
#: The studies a claim may be about, and the coordinate of each study's datasets.
COORDINATES = {"kbN": "kbN", "mu": "mu", "fp": "fp", "dx": "dx", "convergence": "n_modes"}
CLAIM_STUDIES = tuple(COORDINATES) + ("general",)
CONVERGENCE_PARAMETER = "n_modes"

# --------------------------------------------------------------------------- display facts
#: Powers of ten the paper prints each parameter in (kbN x 1e10, mu and fp x 1e-2).
PARAMETER_EXPONENT = {"kbN": 10, "kbL": 0, "mu": -2, "fp": -2, "f0": -2, "dx": 0, "b": 0,
                      "x0": 0, "n_modes": 0, "omega": 0}
#: The same as scale factors (a value in the paper's unit is value / scale).
DISPLAY_SCALE = {p: 10.0**e for p, e in PARAMETER_EXPONENT.items()}


def display_scale(parameter: str) -> float:
    """The paper's unit of a parameter or of a claim's study (1 when it prints none)."""
    return DISPLAY_SCALE.get(COORDINATES.get(parameter, parameter), 1.0)


#: Symbols as text (tables, the book's prose).
TEXT_SYMBOLS = {"kbN": "kbN", "kbL": "kbL", "mu": "μ", "fp": "fp", "f0": "f0", "b": "b",
                "x0": "x0", "dx": "Δx", "n_modes": "n", "omega": "ω"}
#: Symbols as mathtext (figures): the swept parameters and the plotted coordinates.
MATH_SYMBOLS = {"y1": "$y_1$", "y2": "$y_2$", "kbN": "$k_{bN}$", "mu": r"$\mu$",
                "fp": "$f_p$", "dx": r"$\Delta x$", "n_modes": "$n$", "kbL": "$k_{bL}$",
                "f0": "$f_0$", "b": "$b$", "x0": "$x_0$", "yb_midspan": r"$y_b(1/2,\tau)$",
                "yb_vehicle": r"$y_b(b,\tau)$", "yb_exciter": r"$y_b(x_0,\tau)$",
                "omega": r"$\omega$"}

#: The paper's Tables 2-5: table number -> the study (swept parameter) it is built from.
TABLE_STUDIES = {2: "kbN", 3: "mu", 4: "fp", 5: "dx"}
#: The paper's section about each swept parameter, and its title.
STUDY_SECTIONS = {"kbN": "3.2", "mu": "3.3", "fp": "3.4", "dx": "3.5"}
STUDY_TITLES = {"kbN": "Nonlinear support stiffness", "mu": "Mass ratio",
                "fp": "Excitation amplitude", "dx": "Relative position"}
#: The paper's parameter studies: section, table, symbol and title of each.
PAPER_STUDIES = {p: {"section": STUDY_SECTIONS[p], "table": n, "symbol": TEXT_SYMBOLS[p],
                     "title": STUDY_TITLES[p]} for n, p in TABLE_STUDIES.items()}
#: Sweep ranges as the paper states or implies them (shared/paper/sweeps.md).
SWEEP_RANGES = {"kbN": (2.945e10, 206.15e10), "mu": (1.6e-2, 9.0e-2),
                "fp": (0.5e-2, 5.7e-2), "dx": (-0.5, 0.5)}
#: Grid steps implied by the printed values (sweeps.md).
PAPER_GRID_STEPS = {"kbN": 1.4725e10, "mu": 5.308e-4, "fp": 4.2076e-4, "dx": 1 / 120}

# --------------------------------------------------------------------------- claim thresholds
#: Fraction of matching values at or above which an interval claim agrees.
AGREE_FRACTION = 0.8
#: Fraction of matching values below which an interval claim disagrees.
DISAGREE_FRACTION = 0.2
#: A grid value within this distance of a printed bound is "on" the bound (display units:
#: the paper prints 3 decimals of kbN/1e10, mu/1e-2, fp/1e-2 and dx).
EDGE_TOL = 1e-3
#: A point claim is compared with the nearest grid value only if it is this close
#: (display units; covers the rounded sweep labels such as mu = 1.6 for 1.592, fp = 0.5 for 0.505).
POINT_TOL = 1e-2
#: |Spearman rho| of amplitude against the parameter for a monotone trend to agree / be partly.
RHO_AGREE = 0.5
RHO_PARTLY = 0.2
#: Relative change of the amplitude between neighbouring grid values that counts as a jump.
JUMP_RELATIVE = 0.3
#: Relative difference of the amplitudes at n = 2 and n = 3 below which they are "the same".
CONVERGENCE_RTOL = 0.05
#: Tolerance when matching a claim's omega with a dataset's ``omega`` attribute.
OMEGA_TOL = 1e-6

# --------------------------------------------------------------------------- studies
#: Studies named ``examples-...`` hold the paper's single example points (four-panel
#: figures), not sweeps: the claims are never judged on them.
EXAMPLE_PREFIX = "examples-"


def is_example(study_name: str) -> bool:
    return study_name.startswith(EXAMPLE_PREFIX)


#: The studies of the paper itself, by their names in config/config.yaml (and
#: config/paper.yaml's ``only``): its four sweeps, the convergence study and the example
#: points.  The pipeline runs them, their tables and figures and the paper's book first.
PAPER_STUDY_NAMES = (*TABLE_STUDIES.values(), "convergence")


def is_paper_study(study_name: str) -> bool:
    return study_name in PAPER_STUDY_NAMES or is_example(study_name)
