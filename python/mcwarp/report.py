"""Error against run time: which estimator reaches a given error soonest (``make report``).

For each integration problem with a closed-form reference, every estimator that
applies to it is run at N = 2^k samples for growing k (until a time budget is used),
R times with independent seeds.  For each (estimator, N) the report gives the RMSE
against the reference over the R runs, the relative RMSE, the mean with its standard
error, and the mean wall time of one estimate; per estimator it fits the slope of
log RMSE against log N and against log time, and compares them with theory; it
gives the efficiency 1 / (MSE x time) and the speed-up over the naive estimator at
equal error.

Timing: the timed region is one whole estimate -- drawing or generating the points
(C batch kernels), warping them (C), evaluating f/p (numpy) and averaging.  The fixed
cost of a call (Python argument checks, allocation; about the time of the N = 16
estimate) is reported apart as ``overhead``.

Scenes (``--scene NAME``, repeatable; all by default):

``pi``          pi by hit-or-miss in the quarter disk (the lecture's demo), plain and
                jittered, against the trapezoid and Simpson rules on 4 sqrt(1 - x^2).
``dimensions``  the curse of dimensionality: on [0,1]^d, d = 1, 2, 4, 7 (7-D is the
                lecture's motion-blurred soft shadows through a finite aperture), a smooth
                product prod (pi/2) sin(pi x_i) (integral 1) and the indicator of a ball
                of radius 0.45 (visibility); tensor Simpson, plain MC, Latin hypercube,
                Owen-scrambled Sobol, and at d = 2 the jittered grid.
``uniform-sky`` irradiance under a uniform sky: uniform hemisphere vs cosine sampling
                (zero variance: the lecture's "p proportional to f").
``sky-sun``     irradiance under a sky 1 + z plus a sun (a cap of half-angle 0.1 rad, 30
                degrees from the zenith, radiance 50): uniform, cosine, stratified
                (jittered) cosine, Sobol cosine.
``glossy``      a normalised Phong lobe cos^n at normal incidence times cos(theta) times an
                environment 1 + z, exponents 1 to 1e4: uniform, cosine, Phong sampling,
                and MIS of cosine + Phong (balance and power heuristics).
``area-light``  direct light from a spherical light 30 degrees from the zenith, seen under
                half-angles 0.5 to 1e-3 rad (soft shadows): uniform hemisphere, cosine,
                cone (solid angle) sampling and sampling the light's area.
``polygon-light`` irradiance from a one-sided Lambertian triangle or square light facing
                the shading point, 30 degrees from the zenith, at distances 0.5 to 1000 times
                its size (the closed form is Lambert's polygon formula, evaluated in mpmath):
                cosine sampling, sampling the light's area (converted to solid angle) and
                sampling its solid angle (Arvo's spherical triangle, Urena's spherical
                rectangle). Near, solid-angle sampling has the lower variance (what is left
                is the cosine factor; area sampling adds the spread of 1/r^2 and cos_y);
                far, the two have the same variance and the cheaper area sampling wins on
                time; cosine sampling rarely hits a far light.

Run ``python -m mcwarp.report`` (or ``mcwarp-report``); ``--help`` lists the options.
"""
from __future__ import annotations

import argparse
import csv
import dataclasses
import io
import json
import math
import os
import sys
import time

import numpy as np

import mcwarp

# --------------------------------------------------------------------------- model


@dataclasses.dataclass(frozen=True)
class Estimator:
    """One way to estimate a problem's integral.

    ``run(n, rng)`` returns one estimate from about n samples; ``points(n)`` the
    number of samples it really uses for a requested n (tensor rules and grids round
    it); ``theory`` the expected slope of log RMSE against log N; ``randomised``
    False for deterministic rules (run once, their error is their bias)."""

    name: str
    run: object
    theory: float | None = -0.5
    points: object = None
    randomised: bool = True
    naive: bool = False

    def n_actual(self, n):
        return self.points(n) if self.points else n


@dataclasses.dataclass(frozen=True)
class Problem:
    scene: str
    variant: str
    reference: float
    estimators: tuple
    note: str = ""

    @property
    def label(self):
        return f"{self.scene} [{self.variant}]" if self.variant else self.scene


def _hit_or_miss(points):
    return 4.0 * np.mean(np.einsum("ij,ij->i", points, points) < 1.0)


def _jittered_shape(n):
    k = int(round(math.log2(n)))
    nx = 2 ** ((k + 1) // 2)
    return nx, n // nx


def _odd_at_most(n, d):
    """The largest odd m >= 3 with m^d <= n (a composite Simpson rule per axis)."""
    m = int(math.floor(n ** (1.0 / d) + 1e-9))
    m -= (m + 1) % 2
    return max(m, 3)


def _newton_cotes(m, simpson):
    """Nodes and weights on [0, 1] of the composite trapezoid or Simpson rule, m nodes."""
    x = np.linspace(0.0, 1.0, m)
    h = 1.0 / (m - 1)
    if simpson:
        w = np.full(m, 2.0)
        w[1::2] = 4.0
        w[0] = w[-1] = 1.0
        w *= h / 3
    else:
        w = np.full(m, h)
        w[0] = w[-1] = h / 2
    return x, w


def _tensor_rule(f, m, d):
    """Tensor Simpson on [0,1]^d with m^d nodes; f evaluated at every node (the honest cost)."""
    x, w = _newton_cotes(m, True)
    grids = np.meshgrid(*([x] * d), indexing="ij")
    pts = np.stack([g.ravel() for g in grids], axis=-1)
    wts = np.ones(m**d)
    for g in np.meshgrid(*([w] * d), indexing="ij"):
        wts *= g.ravel()
    return float(np.dot(wts, f(pts)))


# --------------------------------------------------------------------------- scenes


def _scene_pi():
    quarter = lambda x: 4.0 * np.sqrt(np.maximum(0.0, 1.0 - x * x))  # noqa: E731

    def rule(simpson):
        def run(n, rng):
            x, w = _newton_cotes(n, simpson)
            return float(np.dot(w, quarter(x)))
        return run

    odd = lambda n: n + 1  # noqa: E731  (m = n + 1 nodes, odd for n = 2^k)
    return [Problem("pi", "", math.pi, (
        Estimator("hit-or-miss", lambda n, rng: _hit_or_miss(rng.random((n, 2))), -0.5, naive=True),
        Estimator("jittered hit-or-miss",
                  lambda n, rng: _hit_or_miss(mcwarp.jittered_2d(*_jittered_shape(n), rng=rng)),
                  -0.75),
        Estimator("trapezoid", rule(False), -1.5, points=odd, randomised=False),
        Estimator("Simpson", rule(True), -1.5, points=odd, randomised=False),
    ), "Trapezoid and Simpson integrate 4 sqrt(1 - x^2) on [0, 1] (the sqrt at x = 1 "
       "limits both to N^-1.5).")]


def _ball_volume(d, r):
    return math.pi ** (d / 2) * r**d / math.gamma(d / 2 + 1)


def _scene_dimensions():
    problems = []
    radius = 0.45
    smooth = lambda x: np.prod(0.5 * np.pi * np.sin(np.pi * x), axis=1)  # noqa: E731
    ball = lambda x: (np.sum((x - 0.5) ** 2, axis=1) <= radius * radius).astype(np.float64)  # noqa: E731
    for kind, f in (("smooth", smooth), ("ball", ball)):
        for d in (1, 2, 4, 7):
            reference = 1.0 if kind == "smooth" else _ball_volume(d, radius)
            if kind == "smooth":
                theory = {"Simpson": -4.0 / d, "MC": -0.5, "LHS": -1.5 if d == 1 else -0.5, "Sobol": -1.5}
            else:
                theory = {"Simpson": -1.0 / d, "MC": -0.5, "LHS": -1.0 if d == 1 else -0.5,
                          "Sobol": -0.5 - 0.5 / d}

            def make(f=f, d=d, kind=kind):
                return (
                    Estimator("tensor Simpson", lambda n, rng: _tensor_rule(f, _odd_at_most(n, d), d),
                              theory["Simpson"], points=lambda n: _odd_at_most(n, d) ** d, randomised=False),
                    Estimator("plain MC", lambda n, rng: float(np.mean(f(rng.random((n, d))))),
                              theory["MC"], naive=True),
                    Estimator("Latin hypercube",
                              lambda n, rng: float(np.mean(f(mcwarp.latin_hypercube(n, d, rng=rng)))),
                              theory["LHS"]),
                    Estimator("Owen-Sobol", lambda n, rng: float(np.mean(f(mcwarp.sobol(n, d, rng=rng)))),
                              theory["Sobol"]),
                ) + ((  # the jittered grid is a 2-D point set: only where d = 2
                    Estimator("jittered grid",
                              lambda n, rng: float(np.mean(f(mcwarp.jittered_2d(*_jittered_shape(n), rng=rng)))),
                              -1.0 if kind == "smooth" else -0.75),) if d == 2 else ())
            problems.append(Problem("dimensions", f"{kind} d={d}", reference, make()))
    return problems


def _cosine_dirs(u):
    return mcwarp.square_to_cosine_hemisphere(u)


def _scene_uniform_sky():
    def uniform(n, rng):
        w = mcwarp.square_to_uniform_hemisphere(rng.random((n, 2)))
        return float(np.mean(w[:, 2] / mcwarp.square_to_uniform_hemisphere_pdf(w)))

    def cosine(n, rng):
        w = _cosine_dirs(rng.random((n, 2)))
        return float(np.mean(w[:, 2] / mcwarp.square_to_cosine_hemisphere_pdf(w)))

    return [Problem("uniform-sky", "", math.pi, (
        Estimator("uniform hemisphere", uniform, -0.5, naive=True),
        Estimator("cosine", cosine, None),
    ), "Cosine sampling has f/p = pi for every sample: zero variance, error at rounding level.")]


SUN_DIR = np.array([0.5, 0.0, math.sqrt(3) / 2])  # 30 degrees from the zenith
SUN_HALF_ANGLE = 0.1
SUN_RADIANCE = 50.0


def _sky_sun_radiance(w):
    t_sun = 2 * math.sin(SUN_HALF_ANGLE / 2) ** 2
    in_sun = 1.0 - w @ SUN_DIR <= t_sun
    return 1.0 + w[:, 2] + SUN_RADIANCE * in_sun


def _scene_sky_sun():
    ref = math.pi + 2 * math.pi / 3 + SUN_RADIANCE * math.pi * math.sin(SUN_HALF_ANGLE) ** 2 * SUN_DIR[2]

    def cosine_with(points):
        def run(n, rng):
            w = _cosine_dirs(points(n, rng))
            return float(np.mean(_sky_sun_radiance(w) * w[:, 2] / mcwarp.square_to_cosine_hemisphere_pdf(w)))
        return run

    def uniform(n, rng):
        w = mcwarp.square_to_uniform_hemisphere(rng.random((n, 2)))
        return float(np.mean(_sky_sun_radiance(w) * w[:, 2] / mcwarp.square_to_uniform_hemisphere_pdf(w)))

    return [Problem("sky-sun", "", ref, (
        Estimator("uniform hemisphere", uniform, -0.5, naive=True),
        Estimator("cosine", cosine_with(lambda n, rng: rng.random((n, 2))), -0.5),
        Estimator("jittered cosine", cosine_with(lambda n, rng: mcwarp.jittered_2d(*_jittered_shape(n), rng=rng)),
                  -0.75),
        Estimator("Sobol cosine", cosine_with(lambda n, rng: mcwarp.sobol(n, 2, rng=rng)), -0.75),
    ), "The sun's edge is a discontinuity, so stratification gains N^-0.75, not more.")]


def _scene_glossy():
    problems = []
    for n_exp in (1.0, 10.0, 100.0, 1e3, 1e4):
        ref = (n_exp + 1) / (n_exp + 2) + (n_exp + 1) / (n_exp + 3)

        def f(w, n_exp=n_exp):  # BRDF lobe x cos x environment (1 + z)
            return mcwarp.square_to_phong_lobe_pdf(w, n_exp) * w[:, 2] * (1.0 + w[:, 2])

        def uniform(n, rng, f=f):
            w = mcwarp.square_to_uniform_hemisphere(rng.random((n, 2)))
            return float(np.mean(f(w) / mcwarp.square_to_uniform_hemisphere_pdf(w)))

        def cosine(n, rng, f=f):
            w = _cosine_dirs(rng.random((n, 2)))
            return float(np.mean(f(w) / mcwarp.square_to_cosine_hemisphere_pdf(w)))

        def phong(n, rng, f=f, n_exp=n_exp):
            w = mcwarp.square_to_phong_lobe(rng.random((n, 2)), n_exp)
            return float(np.mean(f(w) / mcwarp.square_to_phong_lobe_pdf(w, n_exp)))

        def mis_run(n, rng, power, f=f, n_exp=n_exp):
            # two-sample MIS (Veach 1997): n/2 samples from each strategy, each weighted
            # by the heuristic over both pdfs at that sample (power 1: balance, 2: power)
            m = max(n // 2, 1)
            wc = _cosine_dirs(rng.random((m, 2)))
            wp = mcwarp.square_to_phong_lobe(rng.random((m, 2)), n_exp)
            est = 0.0
            for w, own in ((wc, 0), (wp, 1)):
                p = (mcwarp.square_to_cosine_hemisphere_pdf(w), mcwarp.square_to_phong_lobe_pdf(w, n_exp))
                weight = p[own] ** power / (p[0] ** power + p[1] ** power)
                est += float(np.mean(weight * f(w) / p[own]))
            return est

        problems.append(Problem("glossy", f"n={n_exp:g}", ref, (
            Estimator("uniform hemisphere", uniform, -0.5, naive=True),
            Estimator("cosine", cosine, -0.5),
            Estimator("Phong", phong, -0.5),
            Estimator("MIS balance", lambda n, rng, r=mis_run: r(n, rng, 1.0), -0.5),
            Estimator("MIS power", lambda n, rng, r=mis_run: r(n, rng, 2.0), -0.5),
        )))
    return problems


LIGHT_DIR = np.array([0.5, 0.0, math.sqrt(3) / 2])  # 30 degrees from the zenith, distance 1


def _scene_area_light():
    problems = []
    cos_light = float(LIGHT_DIR[2])
    for alpha in (0.5, 0.1, 1e-2, 1e-3):
        radius = math.sin(alpha)              # a sphere of this radius at distance 1
        t_max = 2 * math.sin(alpha / 2) ** 2  # 1 - cos(alpha)
        le = 1.0 / (math.pi * radius**2 * cos_light)  # radiance that makes E = 1

        def hits(w, t_max=t_max):
            return (1.0 - w @ LIGHT_DIR) <= t_max

        def uniform(n, rng, le=le, hits=hits):
            w = mcwarp.square_to_uniform_hemisphere(rng.random((n, 2)))
            return float(np.mean(le * w[:, 2] * hits(w) / mcwarp.square_to_uniform_hemisphere_pdf(w)))

        def cosine(n, rng, le=le, hits=hits):
            w = _cosine_dirs(rng.random((n, 2)))
            return float(np.mean(le * w[:, 2] * hits(w) / mcwarp.square_to_cosine_hemisphere_pdf(w)))

        def cone(n, rng, le=le, alpha=alpha):
            local = mcwarp.square_to_uniform_cone(rng.random((n, 2)), alpha)
            w = mcwarp.frame_to_world(local, LIGHT_DIR)
            return float(np.mean(le * w[:, 2] / mcwarp.square_to_uniform_cone_pdf(local, alpha)))

        def area(n, rng, le=le, radius=radius):
            # a uniform point y on the light's surface; solid-angle pdf r^2 / (A |cos_y|);
            # points on the far side are hidden by the light itself (contribute 0)
            normal = mcwarp.square_to_uniform_sphere(rng.random((n, 2)))
            y = LIGHT_DIR + radius * normal
            r2 = np.einsum("ij,ij->i", y, y)
            w = y / np.sqrt(r2)[:, None]
            cos_y = -np.einsum("ij,ij->i", normal, w)
            visible = cos_y > 0
            contrib = le * w[:, 2] * 4 * math.pi * radius**2 * np.where(visible, cos_y, 0.0) / r2
            return float(np.mean(contrib))

        problems.append(Problem("area-light", f"half-angle {alpha:g}", 1.0, (
            Estimator("uniform hemisphere", uniform, -0.5, naive=True),
            Estimator("cosine", cosine, -0.5),
            Estimator("cone (solid angle)", cone, -0.5),
            Estimator("light area", area, -0.5),
        )))
    return problems


def _lambert_irradiance(vertices, radiance):
    """Irradiance at the origin (normal +z) from a Lambertian polygon of constant radiance
    entirely above the horizon: E = L/2 sum_i theta_i (n . unit(a_i x a_i+1)) (Lambert 1760;
    e.g. Arvo 1995), in mpmath so distant polygons (cancelling terms) stay exact."""
    import mpmath

    mpmath.mp.dps = 40
    pts = [[mpmath.mpf(float(c)) for c in v] for v in vertices]
    units = []
    for v in pts:
        r = mpmath.sqrt(sum(c * c for c in v))
        units.append([c / r for c in v])
    total = mpmath.mpf(0)
    for i in range(len(units)):
        a, b = units[i], units[(i + 1) % len(units)]
        cx, cy, cz = a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]
        norm = mpmath.sqrt(cx * cx + cy * cy + cz * cz)
        theta = mpmath.atan2(norm, sum(x * y for x, y in zip(a, b)))
        total += theta * cz / norm
    return float(abs(total) * radiance / 2)


POLYGON_DIR = np.array([0.5, 0.0, math.sqrt(3) / 2])  # the light's centre: 30 degrees from the zenith


def _polygon_light(kind, distance):
    """Vertices (k, 3) of a unit-size light facing the origin at the given distance."""
    c = distance * POLYGON_DIR
    n = -POLYGON_DIR                                  # faces the shading point
    b1 = np.array([POLYGON_DIR[2], 0.0, -POLYGON_DIR[0]])  # in the light's plane
    b2 = np.cross(n, b1)
    if kind == "triangle":  # equilateral, circumradius 1 / sqrt(3) (unit edges)
        angles = np.array([0.0, 2.0, 4.0]) * math.pi / 3
        return c + (np.cos(angles)[:, None] * b1 + np.sin(angles)[:, None] * b2) / math.sqrt(3)
    return c + 0.5 * np.array([-b1 - b2, b1 - b2, b1 + b2, -b1 + b2])  # unit square


def _ray_hits_polygon(w, verts):
    """Does the ray from the origin along w hit the convex polygon (vertices in order)?"""
    normal = np.cross(verts[1] - verts[0], verts[2] - verts[0])
    denom = w @ normal
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (verts[0] @ normal) / denom
    hit = (t > 0) & np.isfinite(t)
    x = w * np.where(hit, t, 0.0)[:, None]
    for i in range(len(verts)):
        a, b = verts[i], verts[(i + 1) % len(verts)]
        hit &= np.cross(b - a, x - a) @ normal >= 0
    return hit


def _polygon_solid_angle(kind, verts):
    """The light's solid angle, as 1 / the uniform solid-angle pdf of mcwarp's sampler."""
    u = np.full((1, 2), 0.5)
    if kind == "triangle":
        return float(1 / mcwarp.square_to_spherical_triangle_pdf(
            mcwarp.square_to_spherical_triangle(u, verts), verts)[0])
    rect = np.stack([verts[0], verts[1] - verts[0], verts[3] - verts[0]])
    return float(1 / mcwarp.square_to_spherical_rectangle_pdf(
        mcwarp.square_to_spherical_rectangle(u, rect), rect)[0])


def _scene_polygon_light():
    problems = []
    radiance = 1.0
    for kind in ("triangle", "square"):
        for distance in (0.5, 10.0, 1000.0):
            verts = _polygon_light(kind, distance)
            ref = _lambert_irradiance(verts, radiance)
            le = radiance / ref                          # scaled so that E = 1
            normal = np.cross(verts[1] - verts[0], verts[2] - verts[0])
            area = 0.5 * np.linalg.norm(normal) if kind == "triangle" else 1.0
            normal = normal / np.linalg.norm(normal)

            def cosine(n, rng, le=le, verts=verts):
                w = _cosine_dirs(rng.random((n, 2)))
                return float(np.mean(le * w[:, 2] * _ray_hits_polygon(w, verts)
                                     / mcwarp.square_to_cosine_hemisphere_pdf(w)))

            def light_area(n, rng, le=le, verts=verts, kind=kind, area=area, normal=normal):
                u = rng.random((n, 2))
                if kind == "triangle":
                    y = mcwarp.square_to_uniform_triangle_3d(u, verts)
                else:
                    y = verts[0] + u[:, :1] * (verts[1] - verts[0]) + u[:, 1:] * (verts[3] - verts[0])
                r2 = np.einsum("ij,ij->i", y, y)
                w = y / np.sqrt(r2)[:, None]
                cos_y = np.abs(w @ normal)               # solid-angle pdf: r^2 / (A cos_y)
                return float(np.mean(le * w[:, 2] * area * cos_y / r2))

            def solid_angle(n, rng, le=le, verts=verts, kind=kind):
                u = rng.random((n, 2))
                if kind == "triangle":
                    w = mcwarp.square_to_spherical_triangle(u, verts)
                    p = mcwarp.square_to_spherical_triangle_pdf(w, verts)
                else:
                    rect = np.stack([verts[0], verts[1] - verts[0], verts[3] - verts[0]])
                    w = mcwarp.square_to_spherical_rectangle(u, rect)
                    p = mcwarp.square_to_spherical_rectangle_pdf(w, rect)
                return float(np.mean(le * w[:, 2] / p))

            problems.append(Problem("polygon-light", f"{kind} at {distance:g}", 1.0, (
                Estimator("cosine", cosine, -0.5, naive=True),
                Estimator("light area", light_area, -0.5),
                Estimator("solid angle", solid_angle, -0.5),
            ), f"A unit-edge {kind} light, distance {distance:g} (solid angle "
               f"{_polygon_solid_angle(kind, verts):.2g} sr)."))
    return problems


SCENES = {
    "pi": _scene_pi,
    "dimensions": _scene_dimensions,
    "uniform-sky": _scene_uniform_sky,
    "sky-sun": _scene_sky_sun,
    "glossy": _scene_glossy,
    "area-light": _scene_area_light,
    "polygon-light": _scene_polygon_light,
}


def problems(names=None):
    """The problems of the named scenes (all by default), in scene order."""
    names = list(SCENES) if not names else list(names)
    unknown = [n for n in names if n not in SCENES]
    if unknown:
        raise ValueError(f"unknown scene(s) {unknown}; choose from {list(SCENES)}")
    return [p for name in SCENES if name in names for p in SCENES[name]()]


# --------------------------------------------------------------------------- measuring


@dataclasses.dataclass(frozen=True)
class Row:
    """One estimator at one N: R estimates, their RMSE against the reference and time."""

    scene: str
    variant: str
    estimator: str
    n: int
    repeats: int
    seconds: float
    mean: float
    std_error: float
    rmse: float
    rel_rmse: float
    reference: float


def _crc(text):
    import zlib

    return zlib.crc32(text.encode())


def measure(problem, est, *, log2_min=4, log2_max=20, repeats=32, budget=1.0, seed=0):
    """Rows of one estimator on one problem, N = 2^log2_min, ... while the time budget
    (seconds for the whole series) allows the next level (predicted as twice the last)."""
    rows, spent, last_n, last_cost = [], 0.0, None, 0.0
    for k in range(log2_min, log2_max + 1):
        n_req = 2**k
        n = est.n_actual(n_req)
        if n == last_n:
            continue
        if rows and spent + 2.0 * last_cost > budget:
            break
        reps = repeats if est.randomised else 1
        if not rows:  # one untimed warm-up call (first-touch allocation, caches)
            est.run(n_req, np.random.default_rng([seed, _crc(problem.label), _crc(est.name), 0, 2**31]))
        values, times = np.empty(reps), np.empty(reps)
        for r in range(reps):
            rng = np.random.default_rng([seed, _crc(problem.label), _crc(est.name), k, r])
            t0 = time.perf_counter()
            values[r] = est.run(n_req, rng)
            times[r] = time.perf_counter() - t0
        last_cost, last_n = float(times.sum()), n
        spent += last_cost
        err = values - problem.reference
        rmse = float(np.sqrt(np.mean(err**2)))
        se = float(np.std(values, ddof=1) / math.sqrt(reps)) if reps > 1 else 0.0
        rows.append(Row(problem.scene, problem.variant, est.name, n, reps, float(times.mean()),
                        float(values.mean()), se, rmse, rmse / abs(problem.reference), problem.reference))
    return rows


@dataclasses.dataclass(frozen=True)
class Fit:
    """Per-estimator summary of one problem."""

    scene: str
    variant: str
    estimator: str
    theory: float | None
    slope_n: float | None      # d log RMSE / d log N
    slope_time: float | None   # d log RMSE / d log time
    n_max: int
    seconds: float             # time of one estimate at n_max
    rmse: float
    overhead: float            # time of one estimate at the smallest N
    efficiency: float | None   # 1 / (MSE x time) at n_max
    speedup: float | None      # time of the naive estimator / this one's, at equal error
    speedup_kind: str | None   # "measured", "at least" (a lower bound) or "extrapolated"


FIT_MIN_N = 256  # slopes are fitted from here on (below it, fixed costs and pre-asymptotics)
RMSE_FLOOR = 1e-14  # RMSEs below this are rounding, not sampling error


def _slope(x, y):
    keep = (np.asarray(y) > RMSE_FLOOR) & (np.asarray(x) > 0)
    x, y = np.asarray(x)[keep], np.asarray(y)[keep]
    if len(x) < 2 or np.ptp(np.log(x)) == 0:
        return None
    return float(np.polyfit(np.log(x), np.log(y), 1)[0])


def rmse_at_time(rows, t):
    """The RMSE an estimator reaches in time t, by log-log interpolation of its rows
    (None outside the measured time range)."""
    ts = np.array([r.seconds for r in rows])
    es = np.array([max(r.rmse, RMSE_FLOOR) for r in rows])
    order = np.argsort(ts)
    ts, es = ts[order], es[order]
    if not ts[0] <= t <= ts[-1]:
        return None
    return float(np.exp(np.interp(np.log(t), np.log(ts), np.log(es))))


def time_to_error(rows, eps):
    """The time an estimator needs to reach RMSE eps, and how it was found:
    ``"measured"`` (log-log interpolation between two of its rows), ``"at most"`` (its
    first row is already better: the time of that row bounds it), ``"extrapolated"``
    (beyond its last row, along its fitted slope against time), or (None, None)."""
    ts = np.array([r.seconds for r in rows])
    es = np.array([max(r.rmse, RMSE_FLOOR) for r in rows])
    if np.all(es <= RMSE_FLOOR) or es[0] <= eps:
        return float(ts[0]), "at most"
    for i in range(len(rows) - 1):
        lo, hi = sorted((es[i], es[i + 1]))
        if lo <= eps <= hi and es[i] != es[i + 1]:
            f = (math.log(eps) - math.log(es[i])) / (math.log(es[i + 1]) - math.log(es[i]))
            return float(math.exp(math.log(ts[i]) + f * (math.log(ts[i + 1]) - math.log(ts[i])))), "measured"
    big = [r for r in rows if r.n >= FIT_MIN_N] or rows
    s = _slope([r.seconds for r in big], [r.rmse for r in big])
    if s is None or s >= 0:
        return None, None
    return float(ts[-1] * (eps / es[-1]) ** (1.0 / s)), "extrapolated"


def summarise(problem, series):
    """Fits of every estimator of a problem; series maps estimator name -> rows."""
    naive = next((e for e in problem.estimators if e.naive), None)
    ref_rows = series.get(naive.name) if naive else None
    fits = []
    for est in problem.estimators:
        rows = series[est.name]
        big = [r for r in rows if r.n >= FIT_MIN_N] or rows
        last = rows[-1]
        zero = last.rmse <= RMSE_FLOOR
        slope_n = None if zero else _slope([r.n for r in big], [r.rmse for r in big])
        slope_t = None if zero else _slope([r.seconds for r in big], [r.rmse for r in big])
        eff = None if zero else 1.0 / (last.rmse**2 * last.seconds)
        speedup, kind = None, None
        if est is naive:
            speedup, kind = 1.0, "measured"
        elif ref_rows is not None:
            # the time this estimator needs for the naive estimator's final error
            t_est, how = time_to_error(rows, ref_rows[-1].rmse)
            if t_est:
                speedup = ref_rows[-1].seconds / t_est
                kind = {"at most": "at least", "measured": "measured", "extrapolated": "extrapolated"}[how]
        fits.append(Fit(problem.scene, problem.variant, est.name, est.theory, slope_n, slope_t,
                        last.n, last.seconds, last.rmse, rows[0].seconds, eff, speedup, kind))
    return fits


@dataclasses.dataclass
class Results:
    problems: list
    rows: list
    fits: list
    settings: dict

    def series(self, label):
        p = next(p for p in self.problems if p.label == label)
        return {e.name: [r for r in self.rows if r.scene == p.scene and r.variant == p.variant
                         and r.estimator == e.name] for e in p.estimators}

    def fit(self, label, estimator):
        p = next(p for p in self.problems if p.label == label)
        return next(f for f in self.fits if f.scene == p.scene and f.variant == p.variant
                    and f.estimator == estimator)


def run(scenes=None, *, log2_min=4, log2_max=20, repeats=32, budget=1.0, seed=0, progress=False,
        log2_max_for=None):
    """Measure every estimator of every problem of the scenes; returns :class:`Results`.
    ``log2_max_for`` optionally maps a scene name to its own largest log2 N."""
    probs = problems(scenes)
    work = [(p, e) for p in probs for e in p.estimators]
    bar = None
    if progress:
        try:
            from tqdm import tqdm

            # disable=None: no bar when stderr is not a terminal (CI logs stay clean)
            bar = tqdm(total=len(work), desc="mcwarp report", unit="series", file=sys.stderr,
                       disable=None, mininterval=0.5)
        except ImportError:
            bar = None
    rows, fits = [], []
    for p in probs:
        series = {}
        top = (log2_max_for or {}).get(p.scene, log2_max)
        for e in p.estimators:
            if bar:
                bar.set_postfix_str(f"{p.label}: {e.name}"[:48])
            series[e.name] = measure(p, e, log2_min=log2_min, log2_max=top, repeats=repeats,
                                     budget=budget, seed=seed)
            rows += series[e.name]
            if bar:
                bar.update()
        fits += summarise(p, series)
    if bar:
        bar.close()
    settings = dict(log2_min=log2_min, log2_max=log2_max, repeats=repeats, budget=budget, seed=seed,
                    scenes=sorted({p.scene for p in probs}, key=list(SCENES).index),
                    log2_max_for=log2_max_for or {}, version=mcwarp.__version__)
    return Results(probs, rows, fits, settings)


# --------------------------------------------------------------------------- output


def _fmt(x, spec=".3g", none="-"):
    if x is None:
        return none
    if isinstance(x, float) and math.isinf(x):
        return "inf"
    return format(x, spec)


SUMMARY_HEADER = ("estimator", "N max", "ms/est", "RMSE", "rel RMSE", "slope/N", "theory",
                  "slope/time", "1/(MSE t)", "speed-up", "overhead ms")


def _summary_cells(f, rel):
    return (f.estimator, str(f.n_max), _fmt(1e3 * f.seconds), _fmt(f.rmse), _fmt(rel),
            _fmt(f.slope_n, "+.2f"), _fmt(f.theory, "+.2f", "0 var" if f.theory is None else "-"),
            _fmt(f.slope_time, "+.2f"), _fmt(f.efficiency),
            ({"at least": ">=", "extrapolated": "~"}.get(f.speedup_kind, "") + _fmt(f.speedup, ".3g")
             + ("x" if f.speedup else "")),
            _fmt(1e3 * f.overhead))


def _problem_fits(results, p):
    return [f for f in results.fits if f.scene == p.scene and f.variant == p.variant]


def format_table(results):
    """Readable terminal tables: one per problem, one line per estimator."""
    out = [f"mcwarp {mcwarp.__version__}: error against run time "
           f"(R = {results.settings['repeats']} runs per N, seed {results.settings['seed']})"]
    for p in results.problems:
        out.append(f"\n{p.label}: reference {p.reference:.12g}" + (f"  -- {p.note}" if p.note else ""))
        cells = [SUMMARY_HEADER] + [_summary_cells(f, f.rmse / abs(p.reference)) for f in _problem_fits(results, p)]
        widths = [max(len(c[i]) for c in cells) for i in range(len(SUMMARY_HEADER))]
        for c in cells:
            out.append("  ".join(c[i].ljust(widths[i]) if i == 0 else c[i].rjust(widths[i])
                                 for i in range(len(c))))
    return "\n".join(out)


def to_json(results):
    return json.dumps({
        "settings": results.settings,
        "problems": [{"scene": p.scene, "variant": p.variant, "reference": p.reference, "note": p.note,
                      "estimators": [e.name for e in p.estimators]} for p in results.problems],
        "rows": [dataclasses.asdict(r) for r in results.rows],
        "fits": [{k: (None if isinstance(v, float) and math.isinf(v) else v)
                  for k, v in dataclasses.asdict(f).items()} for f in results.fits],
    }, indent=1)


def to_csv(results):
    buf = io.StringIO()
    fields = [f.name for f in dataclasses.fields(Row)]
    w = csv.DictWriter(buf, fieldnames=fields, lineterminator="\n")
    w.writeheader()
    for r in results.rows:
        w.writerow(dataclasses.asdict(r))
    return buf.getvalue()


HOW_TO_READ = """\
How to read it: each panel plots the RMSE of one estimator (over R independent runs)
against the wall time of one estimate, both on log scales; down and to the left is
better. At equal time, the lower curve wins; at equal error, the curve further left.
Dashed lines show each estimator's theoretical slope (against N, which is also the
slope against time once the fixed cost per call is amortised), drawn through its last
point. Plain Monte Carlo falls at -1/2 whatever the dimension; stratified and
low-discrepancy points fall faster on smooth integrands; tensor quadrature wins in low
dimension and loses in high; zero-variance estimators sit at rounding level (plotted
at 1e-16). Points start at N = 64: below it the time is the fixed cost of a call.
"""


def to_markdown(results, pngs):
    s = results.settings
    out = ["# mcwarp report: error against run time", "",
           f"mcwarp {s['version']}; R = {s['repeats']} runs per N, N = 2^{s['log2_min']} and up "
           f"(largest 2^{s['log2_max']}, or a scene's own), time budget {s['budget']:g} s per "
           f"estimator, seed {s['seed']}. Regenerate with `make report` "
           f"(`python -m mcwarp.report --help` for options).", "", HOW_TO_READ]
    if "summary" in pngs:
        out += [f"![summary]({os.path.basename(pngs['summary'])})", ""]
    out += ["Columns: N max, the largest N run; ms/est, the time of one estimate there; RMSE and "
            "relative RMSE there; slope/N and slope/time, fitted slopes of log RMSE from N = "
            f"{FIT_MIN_N} on, with the theoretical slope against N; 1/(MSE t), the efficiency; "
            "speed-up, how much sooner than the naive estimator it reaches the naive "
            "estimator's final error (>= : already better at its smallest N, so a lower bound; "
            "~ : extrapolated along its fitted slope); overhead, "
            "the time of an estimate at the smallest N (the fixed cost of a call).", ""]
    for scene in s["scenes"]:
        out += [f"## {scene}", ""]
        if scene in pngs:
            out += [f"![{scene}]({os.path.basename(pngs[scene])})", ""]
        for p in [p for p in results.problems if p.scene == scene]:
            out += [f"### {p.label} (reference {p.reference:.12g})", ""]
            if p.note:
                out += [p.note, ""]
            out.append("| " + " | ".join(SUMMARY_HEADER) + " |")
            out.append("|" + "---|" * len(SUMMARY_HEADER))
            for f in _problem_fits(results, p):
                out.append("| " + " | ".join(_summary_cells(f, f.rmse / abs(p.reference))) + " |")
            out.append("")
    return "\n".join(out) + "\n"


PLOT_MIN_N = 64  # below it the time is the fixed cost of a call, not of the samples


def _plot_problem(ax, results, p):
    from matplotlib.ticker import NullFormatter

    series = results.series(p.label)
    fits = {f.estimator: f for f in _problem_fits(results, p)}
    for i, (name, rows) in enumerate(series.items()):
        rows = [r for r in rows if r.n >= PLOT_MIN_N] or rows
        t = np.array([r.seconds for r in rows])
        e = np.maximum([r.rmse for r in rows], 1e-16)
        line, = ax.loglog(t, e, "o-", ms=3, lw=1.2, label=name, color=f"C{i}")
        f = fits[name]
        if f.theory is not None and len(rows) > 1:
            tt = np.array([t[0], t[-1]])
            ax.loglog(tt, e[-1] * (tt / t[-1]) ** f.theory, "--", lw=0.8, color=line.get_color())
    ax.set_title(p.label, fontsize=9)
    ax.set_xlabel("time per estimate [s]", fontsize=8)
    ax.set_ylabel("RMSE", fontsize=8)
    ax.tick_params(labelsize=7)
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.grid(True, which="major", alpha=0.3)
    ax.legend(fontsize=6, loc="best")


SUMMARY_PANELS = ("pi", "dimensions [smooth d=7]", "dimensions [ball d=4]", "uniform-sky", "sky-sun",
                  "glossy [n=1000]", "area-light [half-angle 0.01]", "polygon-light [triangle at 0.5]")


def plot(results, out_dir):
    """One PNG per scene and a summary PNG; returns {name: path}."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    paths = {}
    for scene in results.settings["scenes"]:
        probs = [p for p in results.problems if p.scene == scene]
        cols = min(4, len(probs))
        rows = math.ceil(len(probs) / cols)
        fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.4 * rows), squeeze=False)
        for ax, p in zip(axes.flat, probs):
            _plot_problem(ax, results, p)
        for ax in list(axes.flat)[len(probs):]:
            ax.set_visible(False)
        fig.suptitle(f"{scene}: RMSE against time (dashed: theoretical slopes)", fontsize=10)
        fig.tight_layout()
        paths[scene] = os.path.join(out_dir, f"{scene}.png")
        fig.savefig(paths[scene], dpi=110)
        plt.close(fig)
    labels = [p.label for p in results.problems]
    chosen = [lab for lab in SUMMARY_PANELS if lab in labels] or labels[:6]
    cols = min(4, len(chosen))
    rows = math.ceil(len(chosen) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.4 * rows), squeeze=False)
    for ax, lab in zip(axes.flat, chosen):
        _plot_problem(ax, results, next(p for p in results.problems if p.label == lab))
    for ax in list(axes.flat)[len(chosen):]:
        ax.set_visible(False)
    fig.suptitle("mcwarp: error against run time, one problem per scene", fontsize=10)
    fig.tight_layout()
    paths["summary"] = os.path.join(out_dir, "summary.png")
    fig.savefig(paths["summary"], dpi=110)
    plt.close(fig)
    return paths


def write(results, out_dir, *, pictures=True):
    """results.json, results.csv, report.md and the PNGs in out_dir; returns the paths."""
    os.makedirs(out_dir, exist_ok=True)
    paths = {"json": os.path.join(out_dir, "results.json"), "csv": os.path.join(out_dir, "results.csv"),
             "md": os.path.join(out_dir, "report.md")}
    with open(paths["json"], "w") as fh:
        fh.write(to_json(results))
    with open(paths["csv"], "w") as fh:
        fh.write(to_csv(results))
    pngs = plot(results, out_dir) if pictures else {}
    with open(paths["md"], "w") as fh:
        fh.write(to_markdown(results, pngs))
    paths.update(pngs)
    return paths


#: CI mode: every scene to 2^13, the dimensions to 2^17 (>= 1e5 points for tensor Simpson
#: in d = 4 and 7), R = 32 so that standard errors are themselves reliable.
QUICK = dict(repeats=32, budget=1.0, log2_max=13, log2_max_for={"dimensions": 17})


def main(argv=None):
    parser = argparse.ArgumentParser(
        prog="mcwarp-report", description="Error against run time of competing Monte Carlo estimators.",
        epilog=f"scenes: {', '.join(SCENES)}")
    parser.add_argument("--scene", action="append", choices=list(SCENES), metavar="NAME",
                        help="a scene to run (repeatable; default: all)")
    parser.add_argument("--budget", type=float, default=2.0,
                        help="seconds one estimator may spend on one problem (default 2.0)")
    parser.add_argument("--repeats", type=int, default=32, help="independent runs per N (default 32)")
    parser.add_argument("--seed", type=int, default=0, help="seed of all runs (default 0)")
    parser.add_argument("--max-log2", type=int, default=20, help="largest N = 2^this (default 20)")
    parser.add_argument("--out", default="report", help="output folder (default report/)")
    parser.add_argument("--quick", action="store_true",
                        help="CI mode: N up to 2^13 (2^17 for dimensions), under 30 s")
    parser.add_argument("--format", choices=("table", "json", "csv"), default="table",
                        help="what to print (files are always written)")
    parser.add_argument("--no-plots", action="store_true", help="skip the PNGs")
    args = parser.parse_args(argv)
    if args.repeats < 2:
        parser.error("--repeats must be at least 2")
    if not 4 <= args.max_log2 <= 26:
        parser.error("--max-log2 must be between 4 and 26")
    if args.budget <= 0:
        parser.error("--budget must be positive")
    kw = dict(repeats=args.repeats, budget=args.budget, log2_max=args.max_log2)
    if args.quick:
        kw.update(QUICK)
    results = run(args.scene, seed=args.seed, progress=args.format == "table", **kw)
    paths = write(results, args.out, pictures=not args.no_plots)
    if args.format == "table":
        print(format_table(results))
        print(f"\nwrote {', '.join(sorted(paths.values()))}")
    elif args.format == "json":
        print(to_json(results))
    else:
        print(to_csv(results), end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
