"""Whole-process time and peak memory of Morphometry and Normal Distance through
``qgis_process``, tiled at the default memory limit (2 GB) against the run in memory.

Usage: ``PYTHONPATH=. .venv/bin/python bench/bench_tiled.py [--only=tiled] [millions]
[algorithm]`` (default: 10 morphometry; or normaldistance; ``--only=tiled`` skips the run in
memory, which needs ~30 GB at 100 M + 100 M). Writes the synthetic rough slope
(bench/synthetic.py) as LAZ into a temporary folder (``TMPDIR``), runs each case under
``/usr/bin/time -v`` and prints the wall time and the maximum resident memory of the
whole ``qgis_process``, and the tiled run's own log line (tiles, peak memory).
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
import sysconfig
import tempfile

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import laspy  # noqa: E402
import numpy as np  # noqa: E402
from synthetic import rough_slope  # noqa: E402

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def write_laz(path: str, xyz: np.ndarray) -> None:
    header = laspy.LasHeader(point_format=6, version="1.4")
    header.offsets, header.scales = np.floor(xyz.min(axis=0)), np.full(3, 0.001)
    with laspy.open(path, mode="w", header=header) as writer:
        for start in range(0, len(xyz), 2_000_000):
            chunk = laspy.ScaleAwarePointRecord.zeros(
                len(xyz[start : start + 2_000_000]), header=header
            )
            chunk.x, chunk.y, chunk.z = xyz[start : start + 2_000_000].T
            writer.write_points(chunk)


def write_pair(folder: str, count: int) -> tuple[str, str]:
    """The synthetic survey pair of ``count`` points each as ``a.laz`` (reference) and
    ``b.laz`` (compared: another sampling, with the scar and the bulge) in ``folder``."""
    reference, compared = (os.path.join(folder, name) for name in ("a.laz", "b.laz"))
    write_laz(reference, rough_slope(count, 0))
    write_laz(compared, rough_slope(count, 1, changed=True))
    return reference, compared


def environment(profile: str) -> dict:
    build = os.path.join(REPO, "build")
    os.makedirs(build, exist_ok=True)
    link = os.path.join(build, "slope_change")
    if not os.path.islink(link):
        os.symlink(os.path.relpath(REPO, build), link)
    env = dict(os.environ, QT_QPA_PLATFORM="offscreen", QGIS_PLUGINPATH=build)
    env["QGIS_CUSTOM_CONFIG_PATH"] = profile
    env["PYTHONPATH"] = sysconfig.get_paths()["purelib"]
    subprocess.run(
        ["qgis_process", "plugins", "enable", "slope_change"],
        env=env,
        check=True,
        capture_output=True,
    )
    return env


def timed(env: dict, arguments: list[str]) -> tuple[float, float, int, str]:
    """Wall seconds, peak resident GB, exit code and the tiles log line of one
    ``qgis_process run``."""
    completed = subprocess.run(
        ["/usr/bin/time", "-v", "qgis_process", "run", *arguments],
        env=env,
        capture_output=True,
        text=True,
    )
    wall = re.search(r"Elapsed \(wall clock\) time.*: (?:(\d+):)?(\d+):([\d.]+)", completed.stderr)
    hours, minutes, seconds = (float(g or 0) for g in wall.groups())
    peak = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", completed.stderr).group(1))
    if completed.returncode:
        print(completed.stderr[-2000:])
    tiles = re.findall(r".*tiles with points.*", completed.stdout)
    wall_s = hours * 3600 + minutes * 60 + seconds
    return wall_s, peak / 1024**2, completed.returncode, (tiles or [""])[-1].strip()


def main(millions: float, algorithm: str, only: str | None = None) -> None:
    with tempfile.TemporaryDirectory() as folder:
        count = int(millions * 1e6)
        reference = os.path.join(folder, "a.laz")
        if algorithm == "normaldistance":
            reference, compared = write_pair(folder, count)
            inputs = [f"REFERENCE={reference}", f"COMPARED={compared}", "MAX_LENGTH=3"]
        else:
            write_laz(reference, rough_slope(count, 0))
            inputs = [f"INPUT={reference}"]
        env = environment(os.path.join(folder, "profile"))
        cases = {"tiled, MEMORY_LIMIT=2": "2", "in memory (MEMORY_LIMIT=1000)": "1000"}
        if only == "tiled":
            del cases["in memory (MEMORY_LIMIT=1000)"]
        for label, limit in cases.items():
            output = os.path.join(folder, f"out_{limit}.copc.laz")
            wall, peak, code, tiles = timed(
                env,
                [
                    f"slopechange:{algorithm}",
                    "--",
                    *inputs,
                    f"OUTPUT={output}",
                    f"MEMORY_LIMIT={limit}",
                ],
            )
            print(
                f"{algorithm} {millions:g} M points, {label}: {wall:.1f} s, peak RSS "
                f"{peak:.2f} GB, exit {code} {tiles}"
            )
            if os.path.exists(output):
                os.remove(output)


if __name__ == "__main__":
    arguments = sys.argv[1:]
    only = None
    if arguments and arguments[0].startswith("--only="):
        only = arguments.pop(0).split("=", 1)[1]
    main(
        float(arguments[0]) if arguments else 10.0,
        arguments[1] if len(arguments) > 1 else "morphometry",
        only,
    )
