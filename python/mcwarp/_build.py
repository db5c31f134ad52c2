"""cffi (API mode, out-of-line) build of ``mcwarp._mcwarp`` over the batch ABI.

The declarations are not kept by hand: the C preprocessor expands the registry
(``csrc/mcwarp/impl/protos.h``, which includes no system header) into plain
prototypes, and those are the cdef.  The extension compiles the module sources with
the same pinned floating-point flags as the C tests: no ``-ffast-math``; FMA
contraction off, so results do not depend on the compiler's fusing choices;
``-fno-math-errno`` and ``-fno-trapping-math``, which change no result (IEEE
rounding, NaN and infinity semantics stay) but let sqrt inline and the branch-free
selects of the warps vectorise.

`make sanitize` sets two variables for its separate, instrumented build (both unset, the
default, leave the build exactly as above): ``MCWARP_SANITIZE``, compiler flags added to
the compile and link lines (the Makefile's SAN_FLAGS), and ``MCWARP_OBJECTS``, a static
library of csrc/ already compiled with them (position-independent), linked instead of
compiling the module sources a second time.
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
#: make sanitize's switches (see above); empty for every normal build.
SANITIZE = shlex.split(os.environ.get("MCWARP_SANITIZE", ""))
OBJECTS = os.environ.get("MCWARP_OBJECTS", "")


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
    sources=[] if OBJECTS else [_source(m) for m in SOURCES],
    include_dirs=[CSRC],
    extra_compile_args=CFLAGS + SANITIZE,
    extra_link_args=SANITIZE,
    extra_objects=[OBJECTS] if OBJECTS else [],
    libraries=["m"],
)

if __name__ == "__main__":
    # `python _build.py [DIR]`: the extension into DIR/mcwarp/ (default: here)
    import sys
    ffibuilder.compile(tmpdir=sys.argv[1] if len(sys.argv) > 1 else ".", verbose=True)
