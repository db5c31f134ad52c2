"""Rotations into and out of the orthonormal frame of an axis (Duff et al. 2017).

The +z forms of the warps sample about the pole; ``to_world`` turns them about any
axis (a cone towards a light, a lobe about a mirror direction), ``to_local`` goes back.
The frame is the branchless one of T. Duff et al., "Building an Orthonormal Basis,
Revisited", JCGT 6(1), 2017, which stays orthonormal for axes at (or within 1e-8 of) -z.
"""
from __future__ import annotations


from ._core import _TAGS, PARAMS, _param_value, as_real_array, check_out, raise_status
from ._mcwarp import ffi, lib


def _rotate(kind, v, axis, out, dtype):
    fname = f"frame_{kind}"
    a = as_real_array(v, "v", fname, dtype)
    if a.ndim == 0 or a.shape[-1] != 3:
        raise ValueError(f"{fname}: v must have shape (..., 3), got {a.shape}")
    res = check_out(out, a.shape, a.dtype, fname)
    tag, ctype = _TAGS[a.dtype]
    ax, keep = _param_value(PARAMS["axis"], axis, fname, a.dtype, ctype)
    status = getattr(lib, f"mcw_frame_{kind}_{tag}_n")(
        a.size // 3, ffi.cast(ctype + " *", ffi.from_buffer(a)), ax,
        ffi.cast(ctype + " *", ffi.from_buffer(res, require_writable=True)))
    raise_status(status, fname, (PARAMS["axis"],), (axis,),
                 lambda: "v must be finite; some values are not")
    return res


def frame_to_world(v, axis, *, out=None, dtype=None):
    """Vectors ``v`` (..., 3) given in the frame of ``axis`` (local z = axis), in world
    coordinates.  ``axis``: 3 finite numbers, not all zero (normalised).  C:
    ``mcw_frame_from_normal_f32/_f64`` + ``mcw_frame_to_world_f32/_f64`` (``mcwarp/frame.h``)."""
    return _rotate("to_world", v, axis, out, dtype)


def frame_to_local(w, axis, *, out=None, dtype=None):
    """World vectors ``w`` (..., 3) in the frame of ``axis``; inverse of :func:`frame_to_world`."""
    return _rotate("to_local", w, axis, out, dtype)
