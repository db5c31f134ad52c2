"""Build of mcwarp: the cffi extension ``mcwarp._mcwarp`` (see python/mcwarp/_build.py).

The version comes from its one source, the MCW_VERSION_* macros of csrc/mcwarp/common.h."""
import os
import re

from setuptools import setup


def c_version():
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "csrc", "mcwarp", "common.h")
    text = open(path).read()
    return ".".join(re.search(rf"^#define MCW_VERSION_{k} (\d+)$", text, re.M).group(1)
                    for k in ("MAJOR", "MINOR", "PATCH"))


setup(
    version=c_version(),
    cffi_modules=["python/mcwarp/_build.py:ffibuilder"],
)
