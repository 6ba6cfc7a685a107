"""setuptools glue for `pip install .` (pyproject.toml, docs/python.md).

The compiled module is built by the project's CMake (target
wrenchcert_python) in WRENCHCERT_PIP_BUILD_DIR (default build/pip, kept, so
that a second install rebuilds only what changed); the pure-Python files
come from python/wrenchcert/.  The version is project()'s in CMakeLists.txt.
"""

import os
import pathlib
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent


def cmake_version():
    """The version written in project() of the top-level CMakeLists.txt."""
    text = (ROOT / "CMakeLists.txt").read_text()
    match = re.search(r"project\(\s*wrenchcert\s+VERSION\s+([0-9][0-9.]*)", text)
    if not match:
        raise RuntimeError("no `project(wrenchcert VERSION x.y.z` in CMakeLists.txt")
    return match.group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = pathlib.Path(os.environ.get("WRENCHCERT_PIP_BUILD_DIR", ROOT / "build" / "pip"))
        configure = ["cmake", "-S", str(ROOT), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                     "-DWRENCHCERT_PYTHON=ON", f"-DPython3_EXECUTABLE={sys.executable}",
                     "-DWRENCHCERT_BUILD_TESTS=OFF", "-DWRENCHCERT_BUILD_BENCH=OFF", "-DWRENCHCERT_INSTALL=OFF"]
        if shutil.which("ccache"):
            configure.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
        subprocess.run(configure, check=True)
        jobs = os.environ.get("WRENCHCERT_PIP_JOBS", str(os.cpu_count() or 1))
        subprocess.run(["cmake", "--build", str(build), "--target", "wrenchcert_python", "-j", jobs], check=True)
        built = sorted((build / "python" / "wrenchcert").glob("_wrenchcert*.so"))
        if len(built) != 1:
            raise RuntimeError(f"expected one _wrenchcert*.so in {build}/python/wrenchcert, found {built}")
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built[0], target)


if __name__ == "__main__":
    setup(
        version=cmake_version(),
        packages=["wrenchcert"],
        package_dir={"": "python"},
        package_data={"wrenchcert": ["*.pyi", "py.typed"]},
        ext_modules=[Extension("wrenchcert._wrenchcert", sources=[])],
        cmdclass={"build_ext": CMakeBuild},
        zip_safe=False,
    )
