import os
import pathlib
import subprocess
import sys

import pytest

BUILD = os.environ.get("BIRP_BUILD_DIR")


def test_cmake_install_puts_an_importable_module_in_site_packages(tmp_path):
    if not BUILD:
        pytest.fail("BIRP_BUILD_DIR must name the build tree: run through ctest")
    subprocess.run(["cmake", "--install", BUILD, "--component", "python", "--prefix", tmp_path],
                   check=True, capture_output=True)
    installed = list(tmp_path.glob("lib/python3*/*-packages/birp*.so"))
    assert len(installed) == 1, list(tmp_path.rglob("*"))
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(installed[0].parent)
    result = subprocess.run([sys.executable, "-c", "import birp; print(birp.__file__)"], env=env,
                            cwd=tmp_path, capture_output=True, text=True, check=True)
    assert pathlib.Path(result.stdout.strip()) == installed[0]
