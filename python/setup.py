"""Builds mapsim._mapsim with CMake from the repository around this folder (README, "Python").

MAPSIM_BUILD_DIR names a configured build tree to reuse (scripts/test.sh passes its own); without it a
Torch-free tree of its own is configured under setuptools' build folder.
"""
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent.parent


def project_version():
    """The version of project(VERSION) in CMakeLists.txt, the one source of MAPSim's version."""
    match = re.search(r"project\(MAPSim VERSION ([0-9.]+)", (ROOT / "CMakeLists.txt").read_text())
    if not match:
        raise RuntimeError(f"{ROOT / 'CMakeLists.txt'}: no project(MAPSim VERSION ...)")
    return match.group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = os.environ.get("MAPSIM_BUILD_DIR")
        if build:
            build = Path(build).resolve()
        else:
            build = Path(self.build_temp).resolve() / "cmake"
            subprocess.run(["cmake", "-S", str(ROOT), "-B", str(build), "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
                            "-DMAPSIM_WITH_BENCHMARK=OFF", "-DMAPSIM_BUILD_TESTS=OFF", "-DMAPSIM_BUILD_BENCH=OFF",
                            f"-DPYTHON_EXECUTABLE={sys.executable}"], check=True)
        subprocess.run(["cmake", "--build", str(build), "--target", "_mapsim", "-j", str(os.cpu_count() or 1)],
                       check=True)
        built = sorted((build / "python").glob("_mapsim*.so"))
        if len(built) != 1:
            raise RuntimeError(f"{build / 'python'}: expected one _mapsim*.so, found {len(built)}")
        target = Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built[0], target)


setup(version=project_version(), ext_modules=[Extension("mapsim._mapsim", sources=[])],
      cmdclass={"build_ext": CMakeBuild})
