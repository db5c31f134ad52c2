"""cffi (API mode, out-of-line) build of ``mcwarp._mcwarp`` over the batch ABI.

The declarations are not kept by hand: the C preprocessor expands the registry
(``csrc/mcwarp/impl/protos.h``, which includes no system header) into plain
prototypes, and those are the cdef.  The extension compiles the module sources with
the same pinned floating-point flags as the C tests: no ``-ffast-math``; FMA
contraction off, so results do not depend on the compiler's fusing choices;
``-fno-math-errno`` and ``-fno-trapping-math``, which change no result (IEEE
rounding, NaN and infinity semantics stay) but let sqrt inline and the branch-free
selects of the warps vectorise.
"""
import os
import shlex
import subprocess
import sysconfig

from cffi import FFI

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CSRC = os.path.join(ROOT, "csrc")
#: Every C source of csrc/ (each module's kernels, and the registry table).
SOURCES = sorted(n[:-2] for n in os.listdir(CSRC) if n.endswith(".c"))
#: Pinned floating-point behaviour, shared with the Makefile's C builds.
CFLAGS = ["-std=c99", "-O3", "-ffp-contract=off", "-fno-math-errno", "-fno-trapping-math"]


def _preprocess(path):
    cc = os.environ.get("CC") or sysconfig.get_config_var("CC") or "cc"
    cmd = shlex.split(cc) + ["-E", "-P", "-I", CSRC, path]
    return subprocess.run(cmd, check=True, capture_output=True, text=True).stdout


def _source(name):
    path = os.path.join(CSRC, name + ".c")
    # setuptools prefers paths relative to the project root, where pip runs the build
    return os.path.relpath(path) if os.getcwd() == ROOT else path


ffibuilder = FFI()
ffibuilder.cdef(_preprocess(os.path.join(CSRC, "mcwarp", "impl", "protos.h")))
ffibuilder.set_source(
    "mcwarp._mcwarp",
    '#include "mcwarp/batch.h"\n',
    sources=[_source(m) for m in SOURCES],
    include_dirs=[CSRC],
    extra_compile_args=CFLAGS,
    libraries=["m"],
)

if __name__ == "__main__":
    ffibuilder.compile(verbose=True)
