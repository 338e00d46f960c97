"""Builds the extension with the project's CMake build (python/CMakeLists.txt), not setuptools'."""
import os
import pathlib
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent.parent


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        # BIRP_PIP_BUILD_DIR: where the CMake build goes instead of setuptools' build folder.
        build = pathlib.Path(os.environ.get("BIRP_PIP_BUILD_DIR", self.build_temp)).resolve() / "cmake"
        subprocess.run(["cmake", "-S", str(ROOT), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                        "-DBIRP_BUILD_PYTHON=ON", "-DBIRP_BUILD_TESTS=OFF",
                        "-DBIRP_BUILD_BENCHMARKS=OFF", f"-DPython3_EXECUTABLE={sys.executable}"],
                       check=True)
        subprocess.run(["cmake", "--build", str(build), "--target", "birp_python", "-j",
                        str(os.cpu_count() or 1)], check=True)
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(build / "python" / target.name, target)


setup(ext_modules=[Extension("birp", sources=[])], cmdclass={"build_ext": CMakeBuild})
