"""The wheel's compiled part, built by the project's own CMake (pyproject.toml)."""
import os
import pathlib
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).parent.resolve()


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        target = pathlib.Path(self.get_ext_fullpath(ext.name)).resolve()
        build = pathlib.Path(self.build_temp).resolve() / "cmake"
        subprocess.check_call(["cmake", "-S", str(ROOT), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                               "-DDSEM_BUILD_TESTS=OFF", "-DDSEM_BUILD_BENCH=OFF",
                               f"-DPython_EXECUTABLE={sys.executable}"])
        subprocess.check_call(["cmake", "--build", str(build), "--target", "_dsem", "-j", str(os.cpu_count() or 1)])
        built = next((build / "python" / "dsem").glob("_dsem*.so"))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built, target)


setup(packages=["dsem"], package_dir={"dsem": "python/dsem"},
      ext_modules=[Extension("dsem._dsem", sources=[])], cmdclass={"build_ext": CMakeBuild})
