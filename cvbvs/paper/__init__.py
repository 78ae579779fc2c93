"""The paper's facts: :mod:`.vocabulary` (labels, symbols, scales, thresholds), the paper's
claims and their verdicts (:mod:`.claims`), and the files that transcribe the paper
(``claims.yaml``, ``paper_tables.md``)."""
