"""Benchmark of Registration on the synthetic rough slope, side by side with CloudCompare.

The compared survey (a scar and a bulge, bench/synthetic.py) is moved by a known rigid motion
(0.05° about the vertical through the slope's centre, then 3, −2, 4 cm); the points farther
than 0.15 side from the changes drive the fit. Prints the time of the reference normals
(Morphometry, R = 1 m), of the registration, the iterations, the RMS before/after, the RMS of
the same fit with no motion (noise only), the registration error and the recovered-motion
error: the largest and mean distance of the slope's points from where they should be; then
the worst motion of the pair never misaligned (on the stable areas, and on one 12 m square
of them), which must stay within the noise.

When ``CloudCompare`` and ``xvfb-run`` are found, the same driving points (text files, local
coordinates) are registered by CloudCompare's command-line ``-ICP`` (point to point), with
its default random sampling and with every point, and its time (load time subtracted) and
recovered-motion error are printed too.

Usage: ``PYTHONPATH=. .venv/bin/python bench/bench_registration.py [millions]`` (default 1).
"""

from __future__ import annotations

import glob
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import numpy as np  # noqa: E402
from scipy.spatial import cKDTree  # noqa: E402
from synthetic import DENSITY, rough_slope  # noqa: E402

from slopechange.engine.morphometry import morphometry  # noqa: E402
from slopechange.engine.registration import (  # noqa: E402
    RegistrationSettings,
    apply_transform,
    register,
)

SHIFT = np.array([0.03, -0.02, 0.04])  # m
ANGLE_Z = np.radians(0.05)
LOCAL = np.array([500000.0, 5000000.0, 0.0])  # subtracted for CloudCompare's text files


def known_motion(centre: np.ndarray) -> np.ndarray:
    """4×4: rotation of ANGLE_Z about the vertical through ``centre``, then SHIFT."""
    c, s = np.cos(ANGLE_Z), np.sin(ANGLE_Z)
    matrix = np.eye(4)
    matrix[:3, :3] = [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
    matrix[:3, 3] = centre + SHIFT - matrix[:3, :3] @ centre
    return matrix


def stable_mask(raw: np.ndarray, side: float) -> np.ndarray:
    """Points farther than 0.15 side from the centres of the scar and the bulge."""
    x, y = raw[:, 0] - 500000.0, raw[:, 1] - 5000000.0
    return (np.hypot(x - 0.3 * side, y - 0.5 * side) > 0.15 * side) & (
        np.hypot(x - 0.7 * side, y - 0.5 * side) > 0.15 * side
    )


def motion_error(matrix, moved, truth, normals) -> str:
    """Largest and mean distance (mm) of the registered points from where they should be,
    and the RMS of its component along the surface ``normals`` (what a distance measured
    along the normal would carry)."""
    error = apply_transform(matrix, moved) - truth
    along = np.einsum("ij,ij->i", error, normals)
    length = np.linalg.norm(error, axis=1)
    return (
        f"largest {1000 * length.max():.2f} mm, mean {1000 * length.mean():.2f} mm, "
        f"along the normal RMS {1000 * np.sqrt(np.mean(along**2)):.3f} mm"
    )


def cloudcompare(folder: str, arguments: list[str]) -> tuple[float, np.ndarray | None]:
    """Run CloudCompare headless on cmp.xyz (aligned) and ref.xyz; its own run time (s) and
    the registration matrix it wrote (local coordinates), if any."""
    for old in glob.glob(os.path.join(folder, "*REGISTRATION_MATRIX*")):
        os.remove(old)
    command = ["xvfb-run", "-a", "CloudCompare", "-SILENT", "-AUTO_SAVE", "OFF"]
    command += ["-O", "cmp.xyz", "-O", "ref.xyz", *arguments]
    run = subprocess.run(command, cwd=folder, capture_output=True, text=True, timeout=3600)
    seconds = float(re.findall(r"Processed finished in ([0-9.]+) s", run.stdout)[-1])
    found = glob.glob(os.path.join(folder, "*REGISTRATION_MATRIX*"))
    return seconds, (np.loadtxt(found[0]) if found else None)


def main(millions: float) -> None:
    count = int(millions * 1e6)
    side = np.sqrt(count / DENSITY)
    reference = rough_slope(count, seed=0)
    raw = rough_slope(count, seed=1, changed=True)
    stable = stable_mask(raw, side)
    truth = known_motion(reference.mean(axis=0))
    moved = apply_transform(truth, raw)
    settings = RegistrationSettings(max_correspondence_distance=0.5, convergence=1e-4)
    tiny = rough_slope(5000)
    register(tiny, np.tile([0.0, 0.0, 1.0], (5000, 1)), tiny + 0.01, settings)  # compile
    start = time.perf_counter()
    normals = morphometry(reference, 1.0)
    normals = np.c_[normals["normal_x"], normals["normal_y"], normals["normal_z"]]
    normals = normals.astype(np.float64)
    print(f"{millions:g} M + {millions:g} M points, {stable.sum():,} driving (stable)")
    print(f"reference normals (Morphometry, R = 1 m): {time.perf_counter() - start:.2f} s")
    start = time.perf_counter()
    result = register(reference, normals, moved, settings, stable)
    elapsed = time.perf_counter() - start
    aligned = register(reference, normals, raw, settings, stable)
    noise_only = aligned.rms_after
    print(
        f"Slope Change point-to-plane: {elapsed:.2f} s, {result.iterations} iterations, "
        f"RMS {1000 * result.rms_before:.2f} -> {1000 * result.rms_after:.3f} mm "
        f"(noise only {1000 * noise_only:.3f} mm, ratio {result.rms_after / noise_only:.3f}), "
        f"registration error (95 % bound) {1000 * result.registration_error:.4f} mm"
    )
    # The pair never misaligned, on the whole stable mask and on one 12 m square of it (nearly
    # one plane): the survey must stay within its noise (issue 22).
    square = stable & (np.abs(raw[:, :2] - raw[:, :2].min(axis=0) - 0.4 * side - 6.0) < 6.0).all(1)
    for name, driving, fit in (
        ("stable areas", stable, aligned),
        ("one 12 m square", square, register(reference, normals, raw, settings, square)),
    ):
        worst = np.linalg.norm(apply_transform(fit.matrix, raw) - raw, axis=1).max()
        print(
            f"  never misaligned, {name} ({driving.sum():,} points): worst motion "
            f"{1000 * worst:.2f} mm, applied {fit.applied}, registration error "
            f"{1000 * fit.registration_error:.2f} mm, undetermined "
            f"{fit.uncertainty.undetermined or 'none'}"
        )
    # Normal of the nearest reference point at each compared point's true place.
    at_truth = normals[cKDTree(reference).query(raw, workers=-1)[1]]
    print(f"  recovered-motion error: {motion_error(result.matrix, moved, raw, at_truth)}")
    if not (shutil.which("CloudCompare") and shutil.which("xvfb-run")):
        print("CloudCompare not found: side-by-side run skipped")
        return
    with tempfile.TemporaryDirectory() as folder:
        np.savetxt(os.path.join(folder, "ref.xyz"), reference - LOCAL, fmt="%.4f")
        np.savetxt(os.path.join(folder, "cmp.xyz"), moved[stable] - LOCAL, fmt="%.4f")
        load, _ = cloudcompare(folder, [])
        shift = np.eye(4)
        shift[:3, 3] = -LOCAL
        runs = (
            ("default sampling", ["-ICP"]),
            (
                "every point, 50 iterations",
                ["-ICP", "-RANDOM_SAMPLING_LIMIT", str(count), "-ITER", "50"],
            ),
        )
        for name, arguments in runs:
            seconds, local = cloudcompare(folder, arguments)
            if local is None:
                print(f"CloudCompare -ICP ({name}): no matrix written")
                continue
            matrix = np.linalg.inv(shift) @ local @ shift
            print(
                f"CloudCompare 2.11 -ICP ({name}): {seconds - load:.2f} s "
                f"(+ {load:.2f} s loading the text files), "
                f"error {motion_error(matrix, moved, raw, at_truth)}"
            )


if __name__ == "__main__":
    main(float(sys.argv[1]) if len(sys.argv) > 1 else 1.0)
