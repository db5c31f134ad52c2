"""The parameter cases the Python tests run every registry warp with.

The warps themselves come from the registry (``mcwarp.registry()``); this file only
chooses shape-parameter values: for each parameter name, the values to sweep.  A new
warp with existing parameter names is tested with no change here.
"""
import itertools
import math

import numpy as np

import mcwarp

AXES = {
    "+z": (0.0, 0.0, 1.0),
    "oblique": (0.36, 0.48, 0.8),
    "-z": (0.0, 0.0, -1.0),
    "near-z": (1e-8, 0.0, -1.0),  # within 1e-8 of -z: the Duff et al. frame must hold
}

#: Values swept per parameter name, as (label, value).
PARAM_VALUES = {
    "exponent": [("n=0", 0.0), ("n=1", 1.0), ("n=10", 10.0), ("n=1e3", 1e3), ("n=1e6", 1e6),
                 ("n=1e9", 1e9)],
    "axis": [("oblique", AXES["oblique"]), ("+z", AXES["+z"]), ("-z", AXES["-z"]),
             ("near-z", AXES["near-z"])],
    "half_angle": [("pi", math.pi), ("pi/2", math.pi / 2), ("0.3", 0.3), ("1e-2", 1e-2),
                   ("1e-4", 1e-4), ("1e-5", 1e-5)],
    "one_minus_cos": [("t=2", 2.0), ("t=1", 1.0), ("t=0.05", 0.05), ("t=5e-11", 5e-11),
                      ("t=1e-14", 1e-14)],
}
#: For warps with several parameters the sweep is one parameter at a time, the
#: others held at these defaults.
DEFAULTS = {"exponent": ("n=1e3", 1e3), "axis": ("oblique", AXES["oblique"]), "half_angle": ("0.3", 0.3)}

DTYPES = [np.float32, np.float64]


class Case:
    """A warp with concrete parameter values."""

    def __init__(self, warp, labels, values):
        self.warp = warp
        self.params = tuple(values)
        self.id = warp.stem + ("[" + ",".join(labels) + "]" if labels else "")
        self.kw = dict(zip((p.name for p in warp.params), values))

    def __repr__(self):
        return self.id

    def forward(self, u, **kw):
        return self.warp.forward(u, *self.params, **kw)

    def pdf(self, x, **kw):
        return self.warp.pdf(x, *self.params, **kw)

    def inverse(self, x, **kw):
        return self.warp.inverse(x, *self.params, **kw)

    @property
    def axis(self):
        a = np.asarray(self.kw.get("axis", (0.0, 0.0, 1.0)), dtype=np.float64)
        return a / np.linalg.norm(a)

    @property
    def support_t(self):
        """The support in t = 1 - cos(theta) about the axis: 2, 1 or the cone's t_max."""
        if "half_angle" in self.kw:
            return 2.0 * math.sin(0.5 * self.kw["half_angle"]) ** 2
        if "one_minus_cos" in self.kw:
            return self.kw["one_minus_cos"]
        if "exponent" in self.kw or self.warp.domain == "hemisphere":
            return 1.0
        return 2.0

    def lobe_t(self, tail=1e-3):
        """t about the axis containing all but `tail` of the mass (Phong lobes), else
        the support: the cap that chi-square bins are laid over."""
        n = self.kw.get("exponent")
        if n is None:
            return self.support_t
        return min(1.0, -math.expm1(math.log(tail) / (n + 1.0)))


def cases():
    """Every registry warp with its parameter sweep (one parameter at a time)."""
    out, seen = [], set()
    for w in mcwarp.registry():
        names = [p.name for p in w.params]
        if not names:
            out.append(Case(w, [], []))
            continue
        for i, name in enumerate(names):
            for value in PARAM_VALUES[name]:
                chosen = [value if k == i else DEFAULTS[n] for k, n in enumerate(names)]
                case = Case(w, [c[0] for c in chosen], [c[1] for c in chosen])
                if case.id not in seen:
                    seen.add(case.id)
                    out.append(case)
    return out


CASES = cases()
