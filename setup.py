"""Builds the _crawlerlab extension with the project's CMake for `pip install .` (pyproject.toml).

The version is CMakeLists.txt's project version, so the package, the module's __version__ and
the C++ build never disagree. The CMake build goes to setuptools' build_temp; only the extension
target and what it links are built (no tests, no executable).
"""
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent


def project_version():
    text = (ROOT / "CMakeLists.txt").read_text()
    m = re.search(r"project\(\s*CrawlerLab\s+VERSION\s+([0-9.]+)", text)
    if not m:
        raise RuntimeError("CMakeLists.txt: no project(CrawlerLab VERSION x.y.z)")
    return m.group(1)


def pybind11_hint():
    """-Dpybind11_DIR for CMake when the pybind11 Python package is importable: with build
    isolation, pip installs it into the build environment (pyproject.toml's requires), where
    CMake would not look; without, it is the system's (Debian's pybind11-dev has it too)."""
    try:
        import pybind11
        return [f"-Dpybind11_DIR={pybind11.get_cmake_dir()}"]
    except (ImportError, AttributeError, RuntimeError):
        return []


class CMakeBuild(build_ext):
    """Configures the project with this interpreter and builds the crawlerlab_python target."""

    def build_extension(self, ext):
        if shutil.which("cmake") is None:
            raise RuntimeError("pip install: needs cmake (Debian: apt-get install cmake; the project's "
                               "scripts/install-deps.sh installs every package the build needs)")
        build = Path(self.build_temp).resolve() / "cmake"
        build.mkdir(parents=True, exist_ok=True)
        subprocess.run(["cmake", "-S", str(ROOT), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                        f"-DPython3_EXECUTABLE={sys.executable}", "-DCRAWLERLAB_BUILD_TESTS=OFF",
                        "-DCRAWLERLAB_MPI=OFF", *pybind11_hint()], check=True)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 1))
        subprocess.run(["cmake", "--build", str(build), "--target", "crawlerlab_python", "-j", jobs], check=True)
        built = sorted((build / "python" / "crawlerlab").glob("_crawlerlab*.so"))
        if not built:
            raise RuntimeError(f"pip install: the CMake build made no _crawlerlab module in {build}/python/crawlerlab")
        target = Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built[-1], target)


setup(version=project_version(), ext_modules=[Extension("crawlerlab._crawlerlab", sources=[])],
      cmdclass={"build_ext": CMakeBuild})
