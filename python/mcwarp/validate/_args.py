"""Argument checks shared by the validation tools, and the random-generator convention."""
from __future__ import annotations

import copy
import math
import operator

import numpy as np


def as_int(value, name, minimum):
    """``value`` as an int >= ``minimum``; integral floats (``1e6``) are accepted."""
    if isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name} must be an integer, got {value!r}")
    try:
        result = operator.index(value)
    except TypeError:
        try:
            as_float = float(value)
        except (TypeError, ValueError):
            raise ValueError(f"{name} must be an integer, got {value!r}") from None
        if not as_float.is_integer():
            raise ValueError(f"{name} must be an integer, got {value!r}") from None
        result = int(as_float)
    if result < minimum:
        raise ValueError(f"{name} must be >= {minimum}, got {result}")
    return result


def as_level(value, name):
    """``value`` as a float strictly between 0 and 1."""
    try:
        result = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number in (0, 1), got {value!r}") from None
    if not 0.0 < result < 1.0:
        raise ValueError(f"{name} must be in (0, 1), got {value!r}")
    return result


def as_positive(value, name):
    """``value`` as a finite float > 0."""
    try:
        result = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a positive number, got {value!r}") from None
    if not (math.isfinite(result) and result > 0.0):
        raise ValueError(f"{name} must be a positive number, got {value!r}")
    return result


_UNSET = object()


def resolve_rng(rng, seed=_UNSET):
    """The generator to hand to a sampler, and the seed that reproduces it.

    numpy/scipy convention: ``rng`` is a :class:`numpy.random.Generator` (used as is), a
    :class:`~numpy.random.BitGenerator`, a :class:`~numpy.random.SeedSequence`, an int
    (or sequence of ints) seed, or None for fresh entropy from the operating system.
    ``seed`` is an alias of ``rng`` (the name of earlier versions); giving both is an
    error.

    The returned record is what reproduces the draw: the int entropy for an int seed or
    None (pass it back as ``rng``); the SeedSequence itself if it was spawned; for a
    Generator or BitGenerator, a copy of ``bit_generator.state`` taken before the draw
    (restore it with ``g.bit_generator.state = record``).
    """
    if seed is not _UNSET:
        if rng is not None:
            raise TypeError("give either rng or its alias seed, not both")
        rng = seed
    if isinstance(rng, np.random.Generator):
        return rng, copy.deepcopy(rng.bit_generator.state)
    if isinstance(rng, np.random.BitGenerator):
        return np.random.Generator(rng), copy.deepcopy(rng.state)
    if isinstance(rng, (bool, np.bool_)):
        raise ValueError(f"rng must be a Generator, an int seed or None, got {rng!r}")
    if isinstance(rng, np.random.SeedSequence):
        sequence = rng
    else:
        try:
            sequence = np.random.SeedSequence(rng)
        except (TypeError, ValueError) as exc:
            raise ValueError(f"rng must be a Generator, an int seed or None, got {rng!r} "
                             f"({exc})") from None
    record = sequence.entropy if not sequence.spawn_key else sequence
    return np.random.default_rng(sequence), record
