"""The IOOS compliance-checker (cf:1.8) on a NetCDF file, as a list of its complaints.

Not our code: the checker is the CF community's tool (compliance-checker, pinned in
requirements.txt), so a file it passes is CF 1.8 by a judge that does not share our code.
"""

import contextlib
import io
import json
import tempfile
from pathlib import Path


def cf_problems(path) -> list[str]:
    """Every error and warning of ``compliance-checker --test cf:1.8`` on ``path``, and any
    exception the checker raised on it (a variable-length string crashed it once)."""
    from compliance_checker.runner import CheckSuite, ComplianceChecker

    CheckSuite.load_all_available_checkers()
    with tempfile.TemporaryDirectory() as tmp:
        report = Path(tmp) / "report.json"
        out = io.StringIO()
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(out):
            _passed, crashed = ComplianceChecker.run_checker(
                str(path), ["cf:1.8"], 0, "normal", output_filename=str(report),
                output_format="json")
        result = json.loads(report.read_text())["cf:1.8"]
    problems = [f"{level}: {p['name']}: {m}" for level in ("high", "medium")
                for p in result[f"{level}_priorities"] for m in p["msgs"]]
    if crashed:
        problems.append(f"the checker raised: {out.getvalue()[-2000:]}")
    return problems
