"""vsgrasp.report(folder): a bench folder's report page, as `vsgrasp report DIR` writes it (the same script,
<assets>/report/make_report.py, run by Debian's python3)."""

from __future__ import annotations

import os
import pathlib
import shutil
import subprocess
import sys
from typing import List, Union

from . import _vsgrasp

PathLike = Union[str, "os.PathLike[str]"]
_INSTALL = "install the Debian packages python3 and python3-jinja2 (apt-get install python3 python3-jinja2)"


def _python() -> str:
    """$VSGRASP_REPORT_PYTHON, else Debian's /usr/bin/python3 (python3-jinja2's), else this interpreter."""
    for candidate in (os.environ.get("VSGRASP_REPORT_PYTHON"), "/usr/bin/python3"):
        if candidate and (os.access(candidate, os.X_OK) or shutil.which(candidate)):
            return candidate
    return sys.executable


def report_command(folder: PathLike) -> List[str]:
    """The argv that writes folder's report."""
    script = os.path.join(_vsgrasp.assets_dir(), "report", "make_report.py")
    return [_python(), script, os.fspath(folder)]


def report(folder: PathLike) -> pathlib.Path:
    """Writes folder/report.html and folder/report_files/ from a bench folder (docs/bench.md) and returns
    the page's path. Raises ValueError for a bad bench folder (exit 2 of the script; the message names the
    file and the key, and nothing is written) and RuntimeError when a Debian package is missing or the
    report cannot be written (exit 1)."""
    if not isinstance(folder, (str, os.PathLike)):
        raise TypeError(f"report(): folder must be a str or os.PathLike, not {type(folder).__name__} ({folder!r})")
    argv = report_command(folder)
    try:
        done = subprocess.run(argv, stdin=subprocess.DEVNULL, capture_output=True, text=True)
    except OSError as e:
        raise RuntimeError(f"report(): cannot start {argv[0]}: {e.strerror}; {_INSTALL}") from None
    message = done.stderr.strip() or f"{argv[1]} exited with status {done.returncode}"
    if done.returncode == 2:
        raise ValueError(message)
    if done.returncode != 0:
        raise RuntimeError(message)
    return pathlib.Path(os.fspath(folder)).resolve() / "report.html"
