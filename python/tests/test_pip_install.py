import os
import pathlib
import subprocess
import sys

PYTHON_DIR = pathlib.Path(__file__).resolve().parent.parent


def test_pip_install_builds_the_module_with_cmake_offline_into_a_venv(tmp_path):
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", venv], check=True)
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["BIRP_PIP_BUILD_DIR"] = str(tmp_path / "build")
    result = subprocess.run([venv / "bin" / "pip", "install", "--no-build-isolation", "--no-index",
                             "--no-cache-dir", PYTHON_DIR], env=env, cwd=tmp_path,
                            capture_output=True, text=True, check=False)
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-3000:]
    assert (tmp_path / "build" / "cmake" / "CMakeCache.txt").is_file()  # the project's own build
    check = ("import birp; m = birp.fit(birp.synthesize('bezier2d'), samples=50); "
             "print(birp.__file__, len(m.blob))")
    result = subprocess.run([venv / "bin" / "python", "-c", check], env=env, cwd=tmp_path,
                            capture_output=True, text=True, check=True)
    location, size = result.stdout.split()
    assert pathlib.Path(location).is_relative_to(venv) and int(size) > 1000
