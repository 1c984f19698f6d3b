"""The manual's examples run as written: every ```bash block of docs/manual.md marked <!-- runnable -->,
line by line, from a scratch folder that sees the repository's experiments/ (each must exit 0)."""

import re
import shlex
import subprocess
import sys

import pytest

from .conftest import REPO

pytestmark = pytest.mark.slow


def _runnable_lines():
    text = (REPO / "docs" / "manual.md").read_text()
    blocks = re.findall(r"<!-- runnable -->\s*```bash\n(.*?)```", text, flags=re.S)
    return [line for block in blocks for line in block.splitlines() if line.strip() and not line.startswith("#")]


def test_the_manual_has_runnable_examples():
    assert len(_runnable_lines()) >= 5


def test_the_manual_examples_run_as_written(tmp_path):
    (tmp_path / "experiments").symlink_to(REPO / "experiments")
    for line in _runnable_lines():
        argv = shlex.split(line)
        assert argv[0] == "dcfsim", line
        done = subprocess.run([sys.executable, "-m", "experiments.apps.cli", *argv[1:]], cwd=tmp_path,
                              capture_output=True, text=True, timeout=600)
        assert done.returncode == 0, (line, done.stderr[-2000:])
