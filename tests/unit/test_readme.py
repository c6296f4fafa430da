"""The README's Python examples run as written, each on its own (a user copies one block).

Each ```python block of README.md is run in a fresh interpreter in an empty directory; the test
fails if any block raises (the README's own printed values are not asserted here: the numbers they
show come from the functions that the reference tests check).
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

README = Path(__file__).parents[2] / "README.md"
BLOCKS = re.findall(r"^```python\n(.*?)^```", README.read_text(encoding="utf-8"), flags=re.S | re.M)


def test_the_readme_has_python_examples():
    # guards the parametrised test below against a change of the fence style that would leave it empty
    assert len(BLOCKS) >= 3


@pytest.mark.parametrize("block", BLOCKS, ids=[f"block{k + 1}" for k in range(len(BLOCKS))])
def test_readme_python_block_runs_on_its_own(block, tmp_path):
    env = os.environ | {"MPLBACKEND": "Agg"}
    run = subprocess.run([sys.executable, "-c", block], cwd=tmp_path, env=env, capture_output=True, text=True,
                         timeout=600)
    assert run.returncode == 0, run.stderr[-2000:]
