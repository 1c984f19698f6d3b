"""Provenance of a run: package versions and the git commit of the source tree, as dataset attributes."""

from __future__ import annotations

import functools
import subprocess
import sys
from importlib import metadata
from pathlib import Path

_PACKAGES = ("dcfsim", "numpy", "scipy", "xarray", "h5netcdf", "jsbsim", "pydantic")


def _version(dist: str) -> str:
    try:
        return metadata.version(dist)
    except metadata.PackageNotFoundError:
        return "not installed"


@functools.cache
def git_commit() -> str:
    """HEAD of the source tree, with '+dirty' for uncommitted changes; 'unknown' outside git."""
    root = Path(__file__).resolve().parents[2]
    try:
        head = subprocess.run(
            ["git", "-C", str(root), "rev-parse", "HEAD"], capture_output=True, text=True, timeout=5, check=True
        ).stdout.strip()
        dirty = subprocess.run(
            ["git", "-C", str(root), "status", "--porcelain", "--untracked-files=no"],
            capture_output=True,
            text=True,
            timeout=5,
            check=True,
        ).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return head + ("+dirty" if dirty else "")


@functools.cache
def provenance_attrs() -> dict[str, str]:
    attrs = {f"version_{p}": _version(p) for p in _PACKAGES}
    attrs["version_python"] = sys.version.split()[0]
    attrs["git_commit"] = git_commit()
    return attrs
