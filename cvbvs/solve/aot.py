"""Ahead-of-time compilation of :mod:`cvbvs.solve.kernels`, and loading the compiled module.

A sweep runs one short process per parameter value.  Importing numba and loading its cache
costs such a process about 0.5-0.75 s, more than the physics of a value, so the pipeline
compiles the kernels once (``python -m cvbvs.solve.aot DIR``) into an ordinary extension module
that needs only numpy at run time.  The module's name carries a hash of the kernel source, so
an edited kernel is never served by a stale build: :func:`load` then returns None and
:mod:`cvbvs.solve.integrate` falls back to numba's JIT.

The module is compiled for the processor it is built on (``target_cpu = "host"``, as numba's
JIT compiles), not for generic x86-64: the column-by-column products of the kernel vectorise
with that processor's widest registers.  Measured at n = 2 (diagnostic profile, one core): a
plain step 0.61 us generic, 0.50 us host; a step with its tangent 1.14 against 0.91 us.  The
results are the same bits (no fused multiply-adds: numba allows none without fastmath;
tests/test_integrate_parts.py compares the build with the JIT kernel).  A build records the
processor it was made for (``<module>.cpu``); :func:`load` serves it only to the same
processor, so a job on another kind of node (a heterogeneous cluster) falls back to the JIT
instead of meeting instructions its processor lacks.

numba.pycc is deprecated (numba 0.57+) but still works; the JIT fallback keeps every path
usable if it goes away.
"""

from __future__ import annotations

import hashlib
import importlib.machinery
import importlib.util
import os
import platform
import sys
from pathlib import Path

#: Signatures of the exported kernels (must match cvbvs.solve.kernels.integrate_steps).
SIGNATURE = (
    "void(f8[::1], i8, i8, f8, f8, f8, i8, f8[:, :, ::1], f8[::1], f8[::1], f8[::1], f8[::1], "
    "f8[:, ::1], f8[:, ::1], i8, i8, f8[:, ::1], i8, i8, f8[:, ::1], f8, "
    "i8[::1], f8[::1], i8, i8, f8[::1])"
)
#: Signature of cvbvs.solve.kernels.integrate_variational (the (2m, k) tangent matrix last).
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


def host_processor() -> str:
    """The processor a host build is for: its model and instruction-set flags (Linux's
    /proc/cpuinfo), else what :mod:`platform` knows."""
    try:
        with open("/proc/cpuinfo") as info:
            lines = [line for line in info if line.startswith(("model name", "flags"))]
        if lines:
            return "".join(sorted(set(lines))).strip()
    except OSError:
        pass
    return f"{platform.machine()} {platform.processor()}"


def _processor_file(module: Path) -> Path:
    return module.with_name(module.name.split(".")[0] + ".cpu")


def load(directory: str | os.PathLike | None = None):
    """The compiled kernel module from ``directory`` (default: $CVBVS_AOT_DIR), or None.

    None when no directory is configured or it holds no build of the current kernel source
    for this processor.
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
            record = _processor_file(path)
            if not record.is_file() or record.read_text() != host_processor():
                return None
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
    cc.target_cpu = "host"  # see the module docstring
    cc.export("integrate_steps", SIGNATURE)(kernels.integrate_steps.py_func)
    cc.export("integrate_variational", VARIATIONAL_SIGNATURE)(
        kernels.integrate_variational.py_func)
    # the processor first: a build interrupted after it is still one for this processor
    _processor_file(directory / module_name()).write_text(host_processor())
    cc.compile()
    found = [directory / f"{module_name()}{suffix}"
             for suffix in importlib.machinery.EXTENSION_SUFFIXES]
    found = [p for p in found if p.is_file()]
    if not found:
        raise RuntimeError(f"numba.pycc produced no module in {directory}")
    return found[0]


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: python -m cvbvs.solve.aot OUTPUT_DIR")
    print(build(sys.argv[1]))
