"""Ahead-of-time compilation of :mod:`cvbvs.solve.kernels`, and loading the compiled module.

A sweep runs one short process per parameter value.  Importing numba and loading its cache
costs such a process about 0.5-0.75 s, more than the physics of a value, so the pipeline
compiles the kernels once (``python -m cvbvs.solve.aot DIR``) into an ordinary extension module
that needs only numpy at run time.  The module's name carries a hash of the kernel source, so
an edited kernel is never served by a stale build: :func:`load` then returns None and
:mod:`cvbvs.solve.integrate` falls back to numba's JIT.

numba.pycc is deprecated (numba 0.57+) but still works; the JIT fallback keeps every path
usable if it goes away.
"""

from __future__ import annotations

import hashlib
import importlib.machinery
import importlib.util
import os
import sys
from pathlib import Path

#: Signatures of the exported kernels (must match cvbvs.solve.kernels.integrate_steps).
SIGNATURE = (
    "void(f8[::1], i8, i8, f8, f8, f8, i8, f8[:, :, ::1], f8[::1], f8[::1], f8[::1], f8[::1], "
    "f8[:, ::1], f8[:, ::1], i8, i8, f8[:, ::1], i8, i8, f8[:, ::1], f8, "
    "i8[::1], f8[::1], i8, i8, f8[::1])"
)
#: Signature of cvbvs.solve.kernels.integrate_variational (the tangent matrix, C order, last).
VARIATIONAL_SIGNATURE = (
    "void(f8[::1], i8, i8, f8, f8, f8, i8, f8[:, :, ::1], f8[::1], f8[::1], f8[::1], f8[::1], "
    "f8[:, ::1], f8[:, ::1], i8, i8, f8[:, ::1], i8, i8, f8[:, ::1], f8, "
    "i8[::1], f8[:, ::1])"
)
ENV_VAR = "CVBVS_AOT_DIR"


def source_hash() -> str:
    """Hash of the kernel source and of this file's signatures (first 12 hex digits)."""
    text = (Path(__file__).with_name("kernels.py").read_bytes() + SIGNATURE.encode()
            + VARIATIONAL_SIGNATURE.encode())
    return hashlib.sha256(text).hexdigest()[:12]


def module_name() -> str:
    return f"_cvbvs_kernels_{source_hash()}"


def load(directory: str | os.PathLike | None = None):
    """The compiled kernel module from ``directory`` (default: $CVBVS_AOT_DIR), or None.

    None when no directory is configured or it holds no build of the current kernel source.
    """
    directory = directory or os.environ.get(ENV_VAR)
    if not directory:
        return None
    name = module_name()
    for suffix in importlib.machinery.EXTENSION_SUFFIXES:
        path = Path(directory) / f"{name}{suffix}"
        if path.is_file():
            if name in sys.modules:
                return sys.modules[name]
            spec = importlib.util.spec_from_file_location(name, path)
            module = importlib.util.module_from_spec(spec)
            spec.loader.exec_module(module)
            sys.modules[name] = module
            return module
    return None


def build(directory: str | os.PathLike) -> Path:
    """Compile the kernels into ``directory``; returns the path of the extension module."""
    import warnings

    from numba.core.errors import NumbaPendingDeprecationWarning

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", NumbaPendingDeprecationWarning)
        from numba.pycc import CC

    from . import kernels
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    cc = CC(module_name())
    cc.output_dir = str(directory)
    cc.verbose = False
    cc.export("integrate_steps", SIGNATURE)(kernels.integrate_steps.py_func)
    cc.export("integrate_variational", VARIATIONAL_SIGNATURE)(
        kernels.integrate_variational.py_func)
    cc.compile()
    found = [p for p in directory.iterdir() if p.name.startswith(module_name())]
    if not found:
        raise RuntimeError(f"numba.pycc produced no module in {directory}")
    return found[0]


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: python -m cvbvs.solve.aot OUTPUT_DIR")
    print(build(sys.argv[1]))
