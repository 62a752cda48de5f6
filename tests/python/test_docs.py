"""The examples of docs/python.md run as written (all but the morl-baselines one, whose package is
not in Debian): each ```python block in its own interpreter, in an empty folder."""

import os
import re
import subprocess
import sys

import pytest

DOC = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))), "docs", "python.md")
BLOCKS = re.findall(r"```python\n(.*?)```", open(DOC).read(), re.S)


def test_the_doc_has_its_examples():
    assert len(BLOCKS) >= 4


@pytest.mark.parametrize("index", range(len(BLOCKS)))
def test_a_doc_example_runs_as_written(index, tmp_path):
    block = BLOCKS[index]
    if "morl_baselines" in block:
        pytest.skip("morl-baselines is not a Debian package")
    r = subprocess.run([sys.executable, "-c", block], cwd=tmp_path, capture_output=True, text=True,
                       env=dict(os.environ), timeout=300)
    assert r.returncode == 0, f"example {index + 1} of docs/python.md failed:\n{r.stderr[-2000:]}"
