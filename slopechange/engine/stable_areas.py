"""Level of Detection from the distances measured on stable areas (thesis 4.2, 5.1.4.3).

The user draws polygons around parts of the slope that did not move; the distances of the
points inside them are pure noise (registration, roughness, instrument), and their spread
gives the Level of Detection (LoD) above which a distance counts as a real change. At San
Leo the LoD is the standard deviation of the averaged distances on the stable areas.
"""

from __future__ import annotations

import numpy as np

from ..i18n import tr
from .jit import jit
from .progress import Progress

LOD_METHODS = ("std", "1.96std", "p95abs", "user")
_POINTS_PER_CHUNK = 1 << 20

_STAT_KEYS = (
    "points",
    "valid",
    "no_data",
    "mean",
    "std",
    "rmse",
    "p95_abs",
    "median",
    "min",
    "max",
)


@jit
def _even_odd_inside(px, py, x1, y1, x2, y2, band_start, band_edges, band_height, y0):
    """Even-odd (crossing number) test of each point against the edges of one polygon.

    Edges are bucketed in horizontal bands, so a point only tests the edges of its band.
    """
    n = px.shape[0]
    n_bands = band_start.shape[0] - 1
    inside = np.zeros(n, dtype=np.bool_)
    for p in range(n):
        x = px[p]
        y = py[p]
        band = int((y - y0) / band_height)
        if band < 0:
            band = 0
        elif band >= n_bands:
            band = n_bands - 1
        crossings = False
        for k in range(band_start[band], band_start[band + 1]):
            e = band_edges[k]
            ya = y1[e]
            yb = y2[e]
            if (ya > y) != (yb > y):
                x_cross = x1[e] + (y - ya) * (x2[e] - x1[e]) / (yb - ya)
                if x < x_cross:
                    crossings = not crossings
        inside[p] = crossings
    return inside


def _polygon_edges(polygon: list[np.ndarray]):
    """Edges (x1, y1, x2, y2) of every ring of a polygon; closing vertices are dropped."""
    starts, ends = [], []
    for ring in polygon:
        ring = np.asarray(ring, dtype=np.float64)[:, :2]
        if len(ring) > 1 and np.array_equal(ring[0], ring[-1]):
            ring = ring[:-1]
        if len(ring) < 3:
            continue
        starts.append(ring)
        ends.append(np.roll(ring, -1, axis=0))
    if not starts:
        return None
    a = np.concatenate(starts)
    b = np.concatenate(ends)
    return a[:, 0].copy(), a[:, 1].copy(), b[:, 0].copy(), b[:, 1].copy()


def _edge_bands(y1, y2, y0, y_max):
    """Bucket edges into horizontal bands: CSR (band_start, band_edges) and band height."""
    n_edges = y1.shape[0]
    n_bands = int(min(max(1, 2 * np.sqrt(n_edges)), 4096))
    band_height = max((y_max - y0) / n_bands, np.finfo(np.float64).tiny)
    lo = np.clip(((np.minimum(y1, y2) - y0) / band_height).astype(np.int64), 0, n_bands - 1)
    hi = np.clip(((np.maximum(y1, y2) - y0) / band_height).astype(np.int64), 0, n_bands - 1)
    span = hi - lo + 1
    edge_of = np.repeat(np.arange(n_edges, dtype=np.int64), span)
    offset = np.arange(edge_of.shape[0]) - np.repeat(np.cumsum(span) - span, span)
    band_of = lo[edge_of] + offset
    order = np.argsort(band_of, kind="stable")
    band_start = np.zeros(n_bands + 1, dtype=np.int64)
    np.cumsum(np.bincount(band_of, minlength=n_bands), out=band_start[1:])
    return band_start, edge_of[order], band_height


def points_in_polygons(
    xy: np.ndarray, polygons: list[list[np.ndarray]], progress=None
) -> np.ndarray:
    """Index of the first polygon containing each point (map x, y), -1 outside all.

    Each polygon is ``[exterior ring, hole rings...]`` of (m, 2) vertices, closed or not;
    the even-odd rule makes holes (and any self-overlap) outside. A point inside several
    overlapping polygons counts once, for the first. Points are pre-selected by each
    polygon's bounding box (on the points sorted by x), then tested by a numba kernel.
    """
    progress = Progress.optional(progress)
    xy = np.asarray(xy, dtype=np.float64)
    n = xy.shape[0]
    result = np.full(n, -1, dtype=np.int32)
    if n == 0 or not polygons:
        return result
    order = np.argsort(xy[:, 0])
    xs = xy[order, 0]
    for i, polygon in enumerate(polygons):
        edges = _polygon_edges(polygon)
        if edges is not None:
            x1, y1, x2, y2 = edges
            x_lo, x_hi = x1.min(), x1.max()
            y_lo, y_hi = y1.min(), y1.max()
            span = order[np.searchsorted(xs, x_lo, "left") : np.searchsorted(xs, x_hi, "right")]
            y = xy[span, 1]
            candidates = span[(y >= y_lo) & (y <= y_hi) & (result[span] < 0)]
            bands = _edge_bands(y1, y2, y_lo, y_hi)
            for start in range(0, candidates.size, _POINTS_PER_CHUNK):
                chunk = candidates[start : start + _POINTS_PER_CHUNK]
                inside = _even_odd_inside(xy[chunk, 0], xy[chunk, 1], x1, y1, x2, y2, *bands, y_lo)
                result[chunk[inside]] = i
                progress.step((i + start / candidates.size) / len(polygons))
        progress.step((i + 1) / len(polygons))
    return result


def _statistics(values: np.ndarray) -> dict:
    """Statistics of one set of distances (m); NaN where they are undefined."""
    valid = values[np.isfinite(values)]
    stats = {
        "points": int(values.size),
        "valid": int(valid.size),
        "no_data": int(values.size - valid.size),
    }
    if valid.size == 0:
        stats.update({key: float("nan") for key in _STAT_KEYS[3:]})
        return stats
    stats.update(
        {
            "mean": float(valid.mean()),
            "std": float(valid.std(ddof=1)) if valid.size > 1 else float("nan"),
            "rmse": float(np.sqrt(np.mean(valid * valid))),
            "p95_abs": float(np.percentile(np.abs(valid), 95.0)),
            "median": float(np.median(valid)),
            "min": float(valid.min()),
            "max": float(valid.max()),
        }
    )
    return stats


def stable_statistics(values: np.ndarray, polygon_index: np.ndarray, n_polygons: int) -> dict:
    """Distance statistics (m) on the stable areas, overall and per polygon.

    ``polygon_index`` comes from :func:`points_in_polygons`. Returns ``{"overall": {...},
    "polygons": [{...} per polygon]}`` with points (inside), valid (finite), no_data, mean,
    std (ddof=1), rmse, p95_abs (95th percentile of |d|), median, min, max.
    """
    values = np.asarray(values, dtype=np.float64)
    polygon_index = np.asarray(polygon_index)
    inside = (polygon_index >= 0) & (polygon_index < n_polygons)
    order = np.argsort(polygon_index[inside], kind="stable")
    grouped = values[inside][order]
    counts = np.bincount(polygon_index[inside], minlength=n_polygons)[:n_polygons]
    groups = np.split(grouped, np.cumsum(counts)[:-1]) if n_polygons else []
    return {"overall": _statistics(values[inside]), "polygons": [_statistics(g) for g in groups]}


def lod_from_stable_values(
    values, method: str, user_value: float | None = None, correct_bias: bool = False
) -> dict:
    """Level of Detection (m) from the distances on the stable areas (thesis 4.2).

    ``method``: ``"std"`` σ of the stable distances (thesis, San Leo), ``"1.96std"`` the
    95 % confidence half-width 1.96 σ, ``"p95abs"`` the 95th percentile of |d|, ``"user"``
    the given ``user_value`` (stable distances optional, only reported). With
    ``correct_bias`` the mean (a systematic offset, e.g. residual registration) is removed
    before p95abs; σ is unaffected by it. Returns lod, mean, std, rmse, stable_points and
    bias_corrected.
    """
    if method not in LOD_METHODS:
        raise ValueError(
            f"Unknown Level of Detection method {method!r}; use one of {', '.join(LOD_METHODS)}."
        )
    values = np.asarray([] if values is None else values, dtype=np.float64).ravel()
    stats = _statistics(values)
    if method == "user":
        if user_value is None or not np.isfinite(user_value) or user_value <= 0:
            raise ValueError(
                tr("The 'user' Level of Detection method needs a positive value (in metres).")
            )
        lod = float(user_value)
    else:
        if stats["valid"] == 0:
            raise ValueError(
                tr(
                    "No valid distance on the stable areas: check that the polygons cover "
                    "compared points with a distance value."
                )
            )
        if method == "p95abs":
            valid = values[np.isfinite(values)]
            if correct_bias:
                valid = valid - stats["mean"]
            lod = float(np.percentile(np.abs(valid), 95.0))
        else:
            if stats["valid"] < 2:
                raise ValueError(
                    tr(
                        "The standard deviation needs at least 2 valid distances on the stable "
                        "areas."
                    )
                )
            lod = stats["std"] * (1.96 if method == "1.96std" else 1.0)
    return {
        "lod": lod,
        "mean": stats["mean"],
        "std": stats["std"],
        "rmse": stats["rmse"],
        "stable_points": stats["valid"],
        "bias_corrected": bool(correct_bias),
    }
