"""The C driver of ``make bench`` (bench/bench.c, built into build/bench/libmcwbench.so),
loaded with ctypes so that its C timings run in the same process as the Python ones and
interleave with them.  The timing loops are in C: Python only says which variant to run
and how many times, once per timed sample of a millisecond or more."""
from __future__ import annotations

import ctypes
import json
import os
import subprocess

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
LIBRARY = os.path.join(ROOT, "build", "bench", "libmcwbench.so")

#: The driver's C variants, in its enum order (bench/bench.c).
C_VARIANTS = ("batch", "inline_o2", "inline_native", "inline_proj",
              "naive_o2", "naive_native", "naive_proj", "copy", "copy_ref")


class DriverMissing(RuntimeError):
    pass


def build(quiet=True):
    """``make bench-driver`` in the project root (incremental); raises DriverMissing if
    there is no Makefile (an installed package) or the build fails."""
    if not os.path.exists(os.path.join(ROOT, "Makefile")):
        raise DriverMissing("no Makefile beside the package: run `make bench` from a source checkout")
    r = subprocess.run(["make", "-s", f"-j{os.cpu_count() or 1}", "bench-driver"], cwd=ROOT,
                       capture_output=quiet, text=True)
    if r.returncode != 0:
        raise DriverMissing(f"`make bench-driver` failed:\n{r.stdout}{r.stderr}")


class Driver:
    """ctypes view of libmcwbench.so."""

    def __init__(self, path=LIBRARY, make=True):
        if make:
            build()
        if not os.path.exists(path):
            raise DriverMissing(f"{path} is missing (make bench-driver)")
        lib = ctypes.CDLL(path)
        sig = {
            "mcwb_init": (ctypes.c_int, []),
            "mcwb_case_count": (ctypes.c_int, []),
            "mcwb_case_json": (ctypes.c_char_p, [ctypes.c_int]),
            "mcwb_prepare": (ctypes.c_int, [ctypes.c_int, ctypes.c_size_t]),
            "mcwb_has_variant": (ctypes.c_int, [ctypes.c_int, ctypes.c_int]),
            "mcwb_set_threads": (ctypes.c_int, [ctypes.c_int]),
            "mcwb_time": (ctypes.c_double, [ctypes.c_int, ctypes.c_int, ctypes.c_long]),
            "mcwb_in_ptr": (ctypes.c_void_p, []),
            "mcwb_out_ptr": (ctypes.c_void_p, []),
            "mcwb_param_value": (ctypes.c_int, [ctypes.c_char_p, ctypes.POINTER(ctypes.c_double)]),
            "mcwb_isa_count": (ctypes.c_int, []),
            "mcwb_isa_supported": (ctypes.c_int, [ctypes.c_int]),
            "mcwb_isa_get": (ctypes.c_int, []),
            "mcwb_isa_set": (ctypes.c_int, [ctypes.c_int]),
            "mcwb_isa_name": (ctypes.c_char_p, [ctypes.c_int]),
        }
        for name, (res, args) in sig.items():
            f = getattr(lib, name)
            f.restype, f.argtypes = res, args
        if lib.mcwb_init() != 0:
            raise RuntimeError("bench driver: a benchmark parameter value is refused by its validator")
        self.lib = lib
        self.cases = [json.loads(lib.mcwb_case_json(i)) for i in range(lib.mcwb_case_count())]
        for i, c in enumerate(self.cases):
            c["index"] = i
            c["dtype"] = "float32" if c["prec"] == 32 else "float64"
        self.threads = 1
        self.prepared = None

    # -- parameters and ISA levels
    def param(self, name):
        """The benchmark's value of a shape parameter: a float, or a tuple of floats."""
        buf = (ctypes.c_double * 9)()
        size = self.lib.mcwb_param_value(name.encode(), buf)
        if size < 0:
            raise KeyError(name)
        return float(buf[0]) if size == 1 else tuple(buf[:size])

    def isa_levels(self):
        """[(level, name)] of the dispatch levels this CPU and build support."""
        return [(k, self.lib.mcwb_isa_name(k).decode()) for k in range(self.lib.mcwb_isa_count())
                if self.lib.mcwb_isa_supported(k)]

    def isa_get(self):
        return self.lib.mcwb_isa_get()

    def isa_set(self, level):
        if self.lib.mcwb_isa_set(level) != 0:
            raise ValueError(f"ISA level {level} not supported")

    # -- running
    def set_threads(self, t):
        if self.lib.mcwb_set_threads(t) != t:
            raise RuntimeError(f"could not start {t} threads")
        self.threads = t

    def prepare(self, case, n):
        st = self.lib.mcwb_prepare(case["index"], n)
        self.prepared = (case["index"], n)
        return st

    def has(self, case, variant):
        return bool(self.lib.mcwb_has_variant(case["index"], C_VARIANTS.index(variant)))

    def time(self, variant, threads, inner):
        t = self.lib.mcwb_time(C_VARIANTS.index(variant), threads, inner)
        if t < 0:
            raise ValueError(f"variant {variant} is not available")
        return t

    def _array(self, ptr, case, n, dim):
        ctype = ctypes.c_float if case["prec"] == 32 else ctypes.c_double
        arr = np.ctypeslib.as_array((ctype * (n * dim)).from_address(ptr))
        return arr if dim == 1 else arr.reshape(n, dim)

    def input_array(self, case, n):
        """The prepared input, as a numpy view of the driver's buffer (do not keep it
        across prepare calls)."""
        return self._array(self.lib.mcwb_in_ptr(), case, n, case["dim_in"])

    def output_array(self, case, n):
        return self._array(self.lib.mcwb_out_ptr(), case, n, case["dim_out"])
