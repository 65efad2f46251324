"""pip install . : the Python module `lsgrain` built by the project's own CMake.

Offline, with Debian's setuptools, wheel and pybind11 (docs/python.md):
    python3 -m venv --system-site-packages v && v/bin/pip install --no-index --no-build-isolation .
build_ext configures CMake (library and module only: no tests, apps or LIGGGHTS) in build-pip/
(LSGRAIN_PIP_BUILD=DIR to change; a second install rebuilds only what changed), builds the
module and installs it with liblsgrain beside it, the auditwheel layout:
    site-packages/lsgrain.cpython-*.so       RUNPATH $ORIGIN/lsgrain.libs
    site-packages/lsgrain.libs/liblsgrain.so
ccache is used when CMAKE_CXX_COMPILER_LAUNCHER says so or ccache is on PATH.
"""
import os
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = os.path.dirname(os.path.abspath(__file__))
LIBS = "lsgrain.libs"  # liblsgrain's folder beside the module


def project_version():
    text = open(os.path.join(HERE, "CMakeLists.txt"), encoding="utf-8").read()
    return re.search(r"project\(lsgrain VERSION ([0-9.]+)", text).group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = os.path.abspath(os.environ.get("LSGRAIN_PIP_BUILD", os.path.join(HERE, "build-pip")))
        launcher = os.environ.get("CMAKE_CXX_COMPILER_LAUNCHER") or shutil.which("ccache") or ""
        configure = [
            "cmake", "-S", HERE, "-B", build, "-DCMAKE_BUILD_TYPE=Release",
            "-DLSGRAIN_BUILD_TESTS=OFF", "-DLSGRAIN_BUILD_APPS=OFF", "-DLSGRAIN_WITH_LIGGGHTS=OFF",
            "-DLSGRAIN_BUILD_PYTHON=ON", "-DPython_EXECUTABLE=" + sys.executable,
            # The build tree's binaries carry the installed RUNPATH: the module finds liblsgrain in
            # lsgrain.libs/ beside it, wherever site-packages is.
            "-DCMAKE_BUILD_WITH_INSTALL_RPATH=ON", "-DCMAKE_INSTALL_RPATH=$ORIGIN/" + LIBS,
        ]
        if launcher:
            configure.append("-DCMAKE_CXX_COMPILER_LAUNCHER=" + launcher)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL") or str(os.cpu_count() or 1)
        subprocess.check_call(configure)
        subprocess.check_call(["cmake", "--build", build, "--target", "lsgrain_python", "-j", jobs])
        module = [f for f in os.listdir(os.path.join(build, "python")) if f.startswith("lsgrain.") and f.endswith(".so")]
        if len(module) != 1:
            raise RuntimeError("lsgrain: expected one module in %s/python, found %s" % (build, module))
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.join(os.path.dirname(target), LIBS), exist_ok=True)
        shutil.copy2(os.path.join(build, "python", module[0]), target)
        for f in os.listdir(os.path.join(build, "lib")):  # liblsgrain.so and any versioned names
            if f.startswith("liblsgrain") and ".so" in f:
                shutil.copy2(os.path.join(build, "lib", f), os.path.join(os.path.dirname(target), LIBS, f))


setup(
    name="lsgrain",
    version=project_version(),
    description="Railway-ballast particles as OpenVDB level sets: shape, Firey abrasion, LS-DEM triaxial tests",
    license="MIT",
    python_requires=">=3.9",
    install_requires=["numpy"],
    ext_modules=[Extension("lsgrain", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    zip_safe=False,
    options={"build": {"build_base": os.path.join("build-pip", "setuptools")}},  # not CMake's build/
)
