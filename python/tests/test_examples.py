import os
import pathlib
import subprocess
import sys

import pytest

EXAMPLES = pathlib.Path(__file__).resolve().parent.parent / "examples"


@pytest.mark.parametrize("example,outputs", [
    ("paper_2d.py", ["paper_2d.svg"]),
    ("pouring.py", ["pouring.svg", "pouring.birp", "pouring_motion.csv"]),
])
def test_the_examples_run_and_write_their_figures(tmp_path, example, outputs):
    env = {**os.environ, "MPLBACKEND": "Agg"}
    result = subprocess.run([sys.executable, EXAMPLES / example, tmp_path], env=env,
                            capture_output=True, text=True, check=False)
    assert result.returncode == 0, result.stderr
    for name in outputs:
        assert (tmp_path / name).stat().st_size > 1000, name
    for name in outputs:
        if name.endswith(".svg"):
            assert (tmp_path / name).read_text().lstrip().startswith("<?xml")
