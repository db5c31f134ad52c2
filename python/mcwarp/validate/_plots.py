"""Picture of a chi-square result: observed, expected and their standardised difference."""
from __future__ import annotations

import numpy as np

_LABELS = {"interval": ("x", None), "square": ("x", "y"), "box": ("x", "y"),
           "disk": ("x", "y"), "triangle": ("b0", "b1"), "cap": ("phi", "t = 1 - cos(theta)")}


def _ticks(edges, count=5):
    """Positions (bin-edge indices) and labels of a few edges."""
    n = len(edges) - 1
    at = np.unique(np.linspace(0, n, min(count, n + 1)).round().astype(int))
    return at, [f"{edges[k]:.3g}" for k in at]


def plot_chi2(result, path):
    """Save a picture of a :class:`Chi2Result` to ``path``.

    Three panels side by side: observed counts, expected counts, and the standardised
    difference ``(observed - expected) / sqrt(expected)`` (cells expecting nothing but
    holding samples in a highlight colour). Cells are drawn in the grid's index space,
    one row of the picture per row of cells and one column per column, so that adaptive
    cells (equal in probability, unequal in size) and cells reaching to infinity are all
    visible; the axes are labelled with the cells' edges (for rows with columns of their
    own, the column axis gives the column index). Needs matplotlib, imported here only;
    no pyplot state is touched.
    """
    try:
        from matplotlib import colormaps
        from matplotlib.figure import Figure
    except ImportError as exc:
        raise ImportError("plot_chi2 needs matplotlib (pip install matplotlib)") from exc
    observed = np.asarray(result.observed, dtype=np.float64)
    expected = np.asarray(result.expected, dtype=np.float64)
    with np.errstate(divide="ignore", invalid="ignore"):
        residual = np.where(expected > 0.0, (observed - expected) / np.sqrt(expected),
                            np.where(observed > 0.0, np.nan, 0.0))
    domain = result.domain
    labels = _LABELS.get(domain.kind if domain is not None else "square", ("x", "y"))
    edges = tuple(result.edges) if result.edges else ()
    n_rows, n_cols = observed.shape
    fig = Figure(figsize=(15.0, 4.6), layout="constrained")
    axes = fig.subplots(1, 3)
    finite = np.isfinite(residual)
    limit = max(float(np.abs(residual[finite]).max()) if finite.any() else 1.0, 1e-12)
    top = max(float(observed.max()), float(expected.max()), 1.0)
    panels = [("observed", observed, "viridis", (0.0, top)),  # one scale for both counts
              ("expected", expected, "viridis", (0.0, top)),
              ("(obs - exp) / sqrt(exp)", residual,
               colormaps["RdBu_r"].with_extremes(bad="lime"), (-limit, limit))]
    col_edges = None
    if len(edges) == 1:
        col_edges = edges[0]
    elif len(edges) == 2 and (edges[1] == edges[1][0]).all():
        col_edges = edges[1][0]
    for ax, (title, table, cmap, (low, high)) in zip(axes, panels):
        ax.set_title(title)
        if col_edges is not None:
            at, names = _ticks(col_edges)
            ax.set_xticks(at, names)
            ax.set_xlabel(labels[0])
        else:
            ax.set_xlabel(f"{labels[0]}: column of cells in its row")
        if table.shape[0] == 1:
            position = np.arange(n_cols + 1)
            ax.stairs(np.nan_to_num(table[0]), position, color="tab:blue")
            ax.axhline(0.0, color="grey", linewidth=0.8)
            ax.set_ylim(1.05 * low, 1.05 * high)
            stray = np.isnan(table[0])
            ax.plot(np.flatnonzero(stray) + 0.5, np.zeros(int(stray.sum())), "o", color="lime")
            continue
        if len(edges) == 2:
            at, names = _ticks(edges[0])
            ax.set_yticks(at, names)
        ax.set_ylabel(labels[1])
        image = ax.imshow(table, origin="lower", extent=(0, n_cols, 0, n_rows), aspect="auto",
                          cmap=cmap, interpolation="nearest", vmin=low, vmax=high)
        fig.colorbar(image, ax=ax)
    lines = str(result).splitlines()
    fig.suptitle("\n".join(lines[:2] if "beyond t_max" in str(result) else lines[:1]))
    fig.savefig(path, dpi=100)
