"""Build of mcwarp: the cffi extension ``mcwarp._mcwarp`` (see python/mcwarp/_build.py)."""
from setuptools import setup

setup(
    cffi_modules=["python/mcwarp/_build.py:ffibuilder"],
)
