"""mcwarp: Monte Carlo sampling warps with their pdfs and inverses.

Every warp maps uniform samples u in [0, 1)^d to points on a disk, sphere,
hemisphere, lobe or cone; its density ``<stem>_pdf`` (in a stated measure) and its
inverse are separate functions, because multiple importance sampling evaluates one
strategy's pdf at another's samples.  The functions take and return numpy arrays
(float32 stays float32, float64 stays float64) and run the compiled C99 kernels of
``csrc/`` (``mcwarp/<module>.h`` for C users).

>>> import numpy as np, mcwarp
>>> u = np.random.default_rng(0).random((4, 2))
>>> w = mcwarp.square_to_cosine_hemisphere(u)
>>> bool(np.allclose(mcwarp.cosine_hemisphere_to_square(w), u))
True

``mcwarp.registry()`` lists the warps; ``mcwarp.validate`` tests samplers
(chi-square, pdf integrals, round trips) and ``mcwarp.report`` measures error
against run time.
"""
from ._mcwarp import ffi as _ffi, lib as _lib
from ._core import FUNCTIONS, PARAMS, REGISTRY, UNIT_TOLERANCE, Function, Param, Warp, exported_functions
from .frame import frame_to_local, frame_to_world
from .isa import isa, isa_levels, set_isa
from .estimator import RunningStats
from .mis import balance_heuristic, choose_strategy, one_sample_mis_weight, power_heuristic
from .multijitter import cmj, pmj02
from .pointsets import (halton, jittered_2d, latin_hypercube, sample_uniform_disk_rejection, sobol,
                        stratified_1d)
from .tabulated import AliasTable, Distribution1D, Distribution1DLinear, Distribution2D

#: The C library's version (MCW_VERSION_STRING of csrc/mcwarp/common.h, its one source).
__version__ = _ffi.string(_lib.mcw_version()).decode()
del _ffi, _lib

globals().update(exported_functions())


def registry():
    """The warps compiled into this build, as a tuple of :class:`Warp` records."""
    return REGISTRY


def functions():
    """The functions that are not warps compiled into this build (microfacet D, Lambda,
    G1, G2, ...), as a tuple of :class:`Function` records."""
    return FUNCTIONS


__all__ = sorted(
    list(exported_functions())
    + ["frame_to_local", "frame_to_world", "halton", "jittered_2d", "latin_hypercube", "sample_uniform_disk_rejection", "sobol",
       "stratified_1d",
       "balance_heuristic", "power_heuristic", "one_sample_mis_weight", "choose_strategy",
       "RunningStats", "cmj", "pmj02",
       "registry", "functions", "isa", "isa_levels", "set_isa", "Warp", "Function", "Param", "PARAMS", "UNIT_TOLERANCE", "__version__",
       "AliasTable", "Distribution1D", "Distribution1DLinear", "Distribution2D"]
)
