"""Number and Markdown formatting shared by the fragments (no computation here)."""

from __future__ import annotations

import math
import re
from typing import Any, Iterable, Sequence

_SUPERSCRIPT = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")
MINUS = "−"


def num(x: Any, sig: int = 4) -> str:
    """A number for prose and tables: 4 significant digits, powers of ten as ×10ⁿ."""
    if x is None:
        return "–"
    if isinstance(x, bool):
        return "yes" if x else "no"
    if isinstance(x, int):
        return str(x).replace("-", MINUS)
    try:
        x = float(x)
    except (TypeError, ValueError):
        return str(x)
    if math.isnan(x):
        return "–"
    if math.isinf(x):
        return "∞" if x > 0 else MINUS + "∞"
    if x == 0:
        return "0"
    e = int(math.floor(math.log10(abs(x))))
    if -3 <= e < 5:
        text = f"{x:.{sig}g}"
        if "e" in text:  # rounding crossed a power of ten
            text = f"{float(text):.{max(sig - 1, 1)}f}".rstrip("0").rstrip(".")
        return text.replace("-", MINUS)
    mant = x / 10.0**e
    mtext = f"{mant:.{sig - 1}f}".rstrip("0").rstrip(".")
    if mtext in ("10", MINUS + "10", "-10"):
        mtext, e = ("1" if mant > 0 else "-1"), e + 1
    mtext = mtext.replace("-", MINUS)
    if mtext in ("1", MINUS + "1"):
        return (MINUS if mant < 0 else "") + "10" + str(e).translate(_SUPERSCRIPT)
    return f"{mtext} × 10" + str(e).translate(_SUPERSCRIPT)


def power(e: float) -> str:
    """10 to a power, as ×10ⁿ text: ``power(1e10)`` -> '10¹⁰'."""
    k = int(round(math.log10(e)))
    return "10" + str(k).translate(_SUPERSCRIPT)


def scaled(x: float, scale: float, sig: int = 5) -> str:
    """A parameter value in the paper's display unit (kbN in 1e10, mu and fp in 1e-2)."""
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "–"
    v = float(x) / scale
    return f"{v:.{sig}g}".replace("-", MINUS)


def pct(part: float, whole: float) -> str:
    if not whole:
        return "–"
    return f"{100.0 * part / whole:.0f} %"


_ESCAPE = re.compile(r"([\\`*_{}\[\]<>$|#])")


def esc(text: Any) -> str:
    """Text that MyST must show as written (quotes of the paper, labels, reasons)."""
    return _ESCAPE.sub(r"\\\1", " ".join(str(text).split()))


def cell(text: Any) -> str:
    return esc(text) if text is not None else ""


def table(headers: Sequence[str], rows: Iterable[Sequence[Any]],
          align: str | None = None) -> str:
    """A Markdown pipe table (:func:`cvbvs.analysis.tables.markdown_table`, the one writer).
    Cells are inserted as given (escape them with :func:`esc`)."""
    from ..analysis.tables import markdown_table

    return markdown_table(headers, rows, align)


def slug(text: str) -> str:
    return re.sub(r"[^a-z0-9]+", "-", str(text).lower()).strip("-")
