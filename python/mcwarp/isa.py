"""Instruction-set levels of the compiled batch kernels.

One build carries each kernel compiled for several levels (``portable``, and on x86-64
``avx2`` and ``avx512``) and runs the best one this CPU supports.  Every level returns
the same bits, so a level only changes speed, never a result; forcing one is for tests
and benchmarks.  The level is chosen once per process, at the first call, from the
environment variable ``MCWARP_ISA`` (``portable``, ``sse2``, ``avx2`` or ``avx512``) if
set and supported, else the best supported level.
"""
from __future__ import annotations

from ._mcwarp import ffi, lib

__all__ = ["isa", "isa_levels", "set_isa"]

_NAMES = tuple(ffi.string(lib.mcw_isa_name(i)).decode() for i in range(lib.MCW_ISA_COUNT))


def isa() -> str:
    """The name of the level the batch kernels use now."""
    return _NAMES[lib.mcw_isa_get()]


def isa_levels() -> tuple:
    """The names of the levels this build and CPU can run, slowest first."""
    return tuple(n for i, n in enumerate(_NAMES) if lib.mcw_isa_supported(i))


def set_isa(name: str) -> str:
    """Use level ``name`` from now on (process-wide); returns the previous level's name.

    Raises ValueError for a name that is not a level or that this CPU cannot run.  Set it
    before starting threads: a call in flight keeps the level it read."""
    if name == "sse2":
        name = "portable"
    if name not in _NAMES:
        raise ValueError(f"set_isa: name must be one of {', '.join(_NAMES)}, got {name!r}")
    previous = isa()
    if lib.mcw_isa_set(_NAMES.index(name)) != lib.MCW_OK:
        raise ValueError(f"set_isa: level {name!r} is not supported on this CPU "
                         f"(supported: {', '.join(isa_levels())})")
    return previous
