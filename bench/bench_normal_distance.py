"""Benchmark of Normal Distance on the synthetic survey pair, next to py4dgeo's M3C2.

Usage: ``PYTHONPATH=. .venv/bin/python bench/bench_normal_distance.py [--only=WHICH] [millions]``
(default 1 and 10; WHICH is ours or py4dgeo, to time whole processes against each other).
Normals: cube R = 1 m; prism r = 0.5 m, Za = 5 m; averaging Ra = 1 m; uncertainty included.
At sizes up to 2 M, py4dgeo M3C2 (if installed) runs on the same pair with normal radius 1,
cylinder radius 0.5 and max_distance 2.5 (its half-length: the same 5 m search) and 5.0 (the
setting of the earlier 24.9 s measurement).
"""

from __future__ import annotations

import os
import resource
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import numpy as np  # noqa: E402
from synthetic import survey_pair  # noqa: E402

from slopechange.engine.morphometry import morphometry  # noqa: E402
from slopechange.engine.normal_distance import normal_distance  # noqa: E402


def peak_gb() -> float:
    """Peak resident memory of this process so far (GB)."""
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024**2


def ours(reference, compared):
    start = time.perf_counter()
    attributes = morphometry(reference, 1.0)
    normals = np.column_stack([attributes[f"normal_{a}"] for a in "xyz"])
    del attributes
    middle = time.perf_counter()
    result = normal_distance(reference, compared, normals, 0.5, 5.0, 1.0, 0.0)
    end = time.perf_counter()
    print(
        f"  ours: normals {middle - start:.2f} s + normal distance {end - middle:.2f} s "
        f"= {end - start:.2f} s; median |distance| {np.nanmedian(np.abs(result['distance'])):.4f}"
        f" m, empty prisms {np.isnan(result['distance']).mean():.2%}, peak RSS {peak_gb():.2f} GB"
    )
    return result


def py4dgeo_m3c2(reference, compared, distance=None, max_distances=(2.5, 5.0)):
    try:
        import py4dgeo
    except ImportError:
        print("  py4dgeo not installed")
        return
    py4dgeo.set_py4dgeo_logfile(os.path.join(tempfile.gettempdir(), "py4dgeo.log"))
    for max_distance in max_distances:
        start = time.perf_counter()
        m3c2 = py4dgeo.M3C2(
            epochs=(py4dgeo.Epoch(reference), py4dgeo.Epoch(compared)),
            corepoints=reference,
            cyl_radius=0.5,
            normal_radii=[1.0],
            max_distance=max_distance,
        )
        theirs, _ = m3c2.run()
        elapsed = time.perf_counter() - start
        if distance is None:
            print(
                f"  py4dgeo {py4dgeo.__version__} M3C2 (max_distance {max_distance}): "
                f"{elapsed:.2f} s"
            )
            continue
        valid = ~np.isnan(theirs) & ~np.isnan(distance)
        difference = distance[valid] - theirs[valid]
        print(
            f"  py4dgeo {py4dgeo.__version__} M3C2 (max_distance {max_distance}): {elapsed:.2f} s;"
            f" vs ours: r = {np.corrcoef(distance[valid], theirs[valid])[0, 1]:.4f}, median "
            f"difference {np.median(difference) * 1000:.2f} mm, std {np.std(difference) * 1000:.2f}"
            f" mm, peak RSS {peak_gb():.2f} GB"
        )


def main(sizes: list[float], only: str | None = None) -> None:
    """Time ours and py4dgeo's on pairs of ``sizes`` million points; ``only`` runs one of them
    (for timing whole processes against each other)."""
    if only != "py4dgeo":
        start = time.perf_counter()
        reference, compared = survey_pair(3000)
        ours(reference, compared)
        print(f"compile / cache load + tiny run: {time.perf_counter() - start:.2f} s")
    for millions in sizes:
        print(f"{millions:g} M + {millions:g} M points")
        reference, compared = survey_pair(int(millions * 1e6))
        if only == "py4dgeo":
            py4dgeo_m3c2(reference, compared, max_distances=(2.5,))
            continue
        result = ours(reference, compared)
        if millions <= 2 and only is None:
            py4dgeo_m3c2(reference, compared, result["distance"].astype(np.float64))
        del reference, compared, result


if __name__ == "__main__":
    arguments = sys.argv[1:]
    selected = None
    if arguments and arguments[0].startswith("--only="):
        selected = arguments.pop(0).split("=", 1)[1]
    main([float(a) for a in arguments] or [1.0, 10.0], selected)
