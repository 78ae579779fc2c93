"""The paper's claims, claim by claim, and their comparison with our bifurcation data.

``cvbvs/paper/claims.yaml`` lists every interval and point claim of Sections 3.1-3.5 of Zhou
et al. (2016) and every testable statement of the abstract and the conclusions, in paper
order, with the paper's words (``quote``), the typos found in them (``note``) and, for trends
and general statements, whether and how they can be tested (``testable``, ``how`` /
``why_not``, and an optional machine-readable ``hook``).  Motions are spelled as in
:mod:`cvbvs.paper.vocabulary` (``period-3``, ``quasi-periodic``, ...).

One module per job:

- :mod:`.load` -- :func:`load_claims` reads and validates the YAML; a bad entry raises
  :class:`ValueError` naming the claim id and the field;
- :mod:`.labels` -- the motion labels of a dataset, matched against a claimed motion;
- :mod:`.verdicts` -- :func:`evaluate` (an interval or point claim against one study dataset
  of one omega) and :func:`evaluate_all` (every claim against a set of datasets);
- :mod:`.metrics` and :mod:`.hooks` -- :func:`evaluate_trend`, trend and general claims
  through the hook the claim names.

Motion labels in a dataset: an int variable (default ``motion``) along the swept parameter's
coordinate (``kbN``, ``mu``, ``fp``, ``dx``; ``n_modes`` for the convergence study) with the
CF attributes ``flag_values`` and ``flag_meanings`` (e.g. those of
:func:`cvbvs.analysis.classify.motion_flags`), and the dataset attribute ``omega``.  Trend
hooks that use amplitudes also need ``displacement_max`` / ``displacement_min`` (param, dof).

Example::

    from cvbvs.paper.claims import load_claims, evaluate, evaluate_all
    claims = {c["id"]: c for c in load_claims()}
    evaluate(claims["3.2-w1.95-1"], ds)          # ds: kbN study at omega = 1.95, with "motion"
    evaluate_all([ds_kbN_158, ds_kbN_195, ...])  # every claim, one result dict each
"""

from .hooks import METRICS, TREND_HOOKS, evaluate_trend
from .labels import decode_labels, matches
from .load import CLAIM_KINDS, CLAIMS_FILE, FIELDS, claims_by_id, load_claims, validate_claim
from .verdicts import evaluate, evaluate_all

__all__ = ["CLAIM_KINDS", "CLAIMS_FILE", "FIELDS", "METRICS", "TREND_HOOKS", "claims_by_id",
           "decode_labels", "evaluate", "evaluate_all", "evaluate_trend", "load_claims",
           "matches", "validate_claim"]
