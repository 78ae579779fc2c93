"""Writing an output file: atomically, and with a message that says why it failed.

Every writer of the pipeline (:func:`cvbvs.pipeline.pointfile.write_point_npz`,
:func:`cvbvs.pipeline.dataset.write_netcdf`) writes a temporary file in the same folder and
renames it, so an interrupted run never leaves a truncated file under the final name.  A
write that fails -- a full disk above all, which netCDF reports as "NetCDF: HDF error" --
becomes one :class:`OutputError` naming the file and the cause.
"""

from __future__ import annotations

import errno
import os
import shutil
from contextlib import contextmanager
from pathlib import Path
from typing import Callable

#: below this many free bytes a failed write is put down to a full disk (netCDF-C/HDF5 do
#: not always pass ENOSPC on)
_NEARLY_FULL = 1 << 20


class OutputError(OSError):
    """An output file could not be written; the message names it and says why."""


def _why(path: Path, err: BaseException) -> str:
    folder = path.parent
    while not folder.exists() and folder != folder.parent:
        folder = folder.parent
    try:
        free = shutil.disk_usage(folder).free
    except OSError:
        free = None
    code = getattr(err, "errno", None)
    refused = code in (errno.EACCES, errno.EPERM, errno.EROFS, errno.ENOENT, errno.EISDIR)
    if code == errno.ENOSPC or (not refused and free is not None and free < _NEARLY_FULL):
        left = f"; {free} bytes free on {folder}" if free is not None else ""
        return (f"{path}: no space left on device{left} -- free some space (or write the "
                f"results elsewhere) and rerun: nothing was written under this name")
    return f"{path}: cannot be written ({type(err).__name__}: {err})"


def atomic_write(path: str | os.PathLike, write: Callable[[Path], None]) -> Path:
    """``write(tmp)`` to a temporary file beside ``path``, then rename it to ``path``."""
    path = Path(path)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        write(tmp)
        os.replace(tmp, path)
    except (OSError, RuntimeError) as err:  # netCDF4 raises RuntimeError for HDF errors
        if isinstance(err, OutputError):
            raise
        raise OutputError(_why(path, err)) from err
    finally:
        try:
            tmp.unlink()
        except OSError:
            pass
    return path


@contextmanager
def script_log(path: str | os.PathLike):
    """The log of a workflow script: stderr goes to it.  An :class:`OutputError` or a
    ``PointFileError`` (a bad input file) is also printed on the terminal, where the user
    looks, and ends the job with status 1 -- even when the log itself cannot be written
    (a full disk)."""
    import sys

    from .pointfile import PointFileError

    try:
        log = open(path, "w")
    except OSError:
        log = open(os.devnull, "w")
    sys.stderr = log
    try:
        yield log
    except (OutputError, PointFileError) as err:
        message = f"cvbvs: {err}"
        for stream in (log, sys.__stderr__):
            try:
                print(message, file=stream, flush=True)
            except OSError:
                pass
        raise SystemExit(1) from None
    finally:
        sys.stderr = sys.__stderr__
        try:
            log.close()
        except OSError:
            pass
