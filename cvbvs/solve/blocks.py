"""Where each matrix of a :class:`~cvbvs.solve.integrate.Stepper` sits in its ``lin`` stack.

The order has one home, the ``LIN_*`` constants of ``kernels.py``, which the numba kernel
unpacks by (numba's disk cache tracks edits of that file only, so the constants cannot live
elsewhere).  This module reads them from that file's source, so that :meth:`Stepper.build`
packs by the same names without importing numba: ``blocks.E`` is ``kernels.LIN_E``.
"""

import ast
from pathlib import Path


def _constants() -> dict[str, int]:
    tree = ast.parse(Path(__file__).with_name("kernels.py").read_text())
    out = {}
    for node in tree.body:
        if (isinstance(node, ast.Assign) and len(node.targets) == 1
                and isinstance(node.targets[0], ast.Name)
                and node.targets[0].id.startswith("LIN_")
                and isinstance(node.value, ast.Constant)):
            out[node.targets[0].id[len("LIN_"):]] = node.value.value
    return out


globals().update(_constants())
MIK: int
MIC: int
MI: int
E: int
E2: int
Q: int
F1: int
F2: int
F3: int
COUNT: int
