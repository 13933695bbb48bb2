"""Accuracy and speed of the vegetation tools (issue 21).

Usage: ``PYTHONPATH=. .venv/bin/python bench/bench_vegetation.py [accuracy] [speed]``
(default both; ``SHARED_DATA=folder`` where the shared data is not beside the repository).

accuracy: the classified ALS files of the shared data, stripped of their classes and
returns (x, y, z only, as a photogrammetric cloud): the Ground Filter on each whole file,
the classifier trained on the west half's classes and applied to the east half, and the
Cloth Simulation Filter (``cloth-simulation-filter``, requirements-test.txt) on the same
points in four settings; kappa, ground recall and commission against the file's ground
class. ``las_chablais3`` is scored on its ground (2) and vegetation (4) points, as its
README counts them (class 15 left out of the score, not of the cloud); ``Topography`` on
ground against every other class (water, 9, included).

speed: 1 M points of the synthetic slope, Classify Vegetation's step (ground surface,
dimensionality at 3 scales, classifier) against Morphometry with R the largest scale.
"""

from __future__ import annotations

import contextlib
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import laspy  # noqa: E402
import numpy as np  # noqa: E402
from synthetic import rough_slope  # noqa: E402

from slopechange.engine.classifier import kappa  # noqa: E402
from slopechange.engine.ground import interpolate_heights  # noqa: E402
from slopechange.engine.morphometry import morphometry  # noqa: E402
from slopechange.workflow.log import SilentLog  # noqa: E402
from slopechange.workflow.vegetation import (  # noqa: E402
    ClassifyStep,
    FeatureSettings,
    GroundSettings,
    ground_heights,
    point_features,
    train_classifier,
)

#: the shared data folder: beside the repository (as the tests find it), or SHARED_DATA
DATA = os.environ.get(
    "SHARED_DATA",
    os.path.join(
        os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))),
        "shared",
        "data",
    ),
)
#: file, the classes scored (None: all), the classifier's scales (m) and the cell size the
#: help page asks for, about the ground points' spacing (m, from the files' READMEs)
FILES = {
    "las_chablais3": ("lidartree_chablais3_alpine_als/las_chablais3.laz", (2, 4), (1, 2, 4), 1.0),
    "Topography": ("lidr_topography_hilly_als/Topography.laz", None, (1, 2, 4), 3.0),
}
WATER = 9
#: CSF's settings tried: (slope smoothing, cloth resolution m, rigidness)
CSF_SETTINGS = [(True, 0.5, 1), (True, 1.0, 1), (False, 0.5, 3), (False, 1.0, 3)]


def scores(truth: np.ndarray, ground: np.ndarray) -> str:
    """Kappa, ground recall and commission (share of the points called ground that are not)."""
    recall = ground[truth].mean()
    commission = (ground & ~truth).sum() / max(ground.sum(), 1)
    return f"kappa {kappa(truth, ground):.3f}  recall {recall:.3f}  commission {commission:.3f}"


@contextlib.contextmanager
def quiet():
    """CSF prints its progress on the C standard output: sent to /dev/null here."""
    sys.stdout.flush()
    saved = os.dup(1)
    os.dup2(os.open(os.devnull, os.O_WRONLY), 1)
    try:
        yield
    finally:
        os.dup2(saved, 1)


def csf_ground(xyz: np.ndarray, smooth: bool, resolution: float, rigidness: int) -> np.ndarray:
    """The ground mask of the Cloth Simulation Filter (Zhang et al. 2016) on ``xyz``."""
    import CSF

    csf = CSF.CSF()
    csf.params.bSloopSmooth = smooth
    csf.params.cloth_resolution = resolution
    csf.params.rigidness = rigidness
    csf.params.class_threshold = 0.5
    csf.setPointCloud(xyz)
    ground, other = CSF.VecInt(), CSF.VecInt()
    with quiet():
        csf.do_filtering(ground, other, exportCloth=False)
    mask = np.zeros(len(xyz), dtype=bool)
    mask[np.asarray(ground, dtype=np.int64)] = True
    return mask


def accuracy() -> None:
    for name, (path, scored_classes, scales, spacing) in FILES.items():
        las = laspy.read(os.path.join(DATA, path))
        xyz = np.column_stack([las.x, las.y, las.z])  # no class, no return: photogrammetric
        classes = np.asarray(las.classification)
        scored = (
            np.ones(len(xyz), bool) if scored_classes is None else np.isin(classes, scored_classes)
        )
        truth = classes == 2
        west = xyz[:, 0] < np.median(xyz[:, 0])
        east = ~west & scored
        print(f"\n{name}: {len(xyz):,} points, {truth.sum():,} ground, scored {scored.sum():,}")
        start = time.perf_counter()
        ground, _ = ground_heights(xyz, GroundSettings())
        seconds = time.perf_counter() - start
        print(
            f"  Ground Filter (defaults), whole file : {scores(truth[scored], ground[scored])}"
            f"  ({seconds:.2f} s)"
        )
        print(f"  Ground Filter (defaults), east half  : {scores(truth[east], ground[east])}")
        spaced, _ = ground_heights(xyz, GroundSettings(cell_size=spacing))
        print(
            f"  Ground Filter (cell {spacing:g} m, the ground's spacing), whole file : "
            f"{scores(truth[scored], spaced[scored])}"
        )
        # the file's own ground: its vegetation points lying on the surface through its own
        # ground points, which no filter can call anything but ground
        on_ground = np.abs(xyz[:, 2] - interpolate_heights(xyz[truth], xyz[:, :2])) <= 0.15
        lying = on_ground & scored & ~truth
        share = lying.sum() / max(ground[scored].sum(), 1)
        print(
            f"  {lying.sum():,} points the file does not call ground lie within 0.15 m of the "
            f"surface through its own ground points ({share:.0%} "
            f"of the points the filter calls ground), e.g. x {xyz[lying][0, 0]:.2f}, "
            f"y {xyz[lying][0, 1]:.2f}, z {xyz[lying][0, 2]:.2f} (class {classes[lying][0]})"
        )
        if (classes == WATER).any():  # the file's own classes: water is flat, bare and low
            water = classes == WATER
            taken = (ground & water).sum() / max((ground & ~truth).sum(), 1)
            print(
                f"  {water.sum():,} water points (class 9): {(ground & water).sum():,} called "
                f"ground, {taken:.0%} of the filter's commission; without them: "
                f"{scores(truth[~water], ground[~water])}"
            )
        best = None
        for setting in CSF_SETTINGS:
            mask = csf_ground(xyz, *setting)
            line = scores(truth[scored], mask[scored])
            print(f"  CSF {setting}, whole file : {line}")
            value = kappa(truth[scored], mask[scored])
            if best is None or value > best[0]:
                best = (value, setting, mask)
        print(f"  CSF best {best[1]}, east half  : {scores(truth[east], best[2][east])}")
        # training: the west half's classes (vegetation: every class but ground for
        # Topography, whose class 1 holds its vegetation)
        labels = classes.copy() if scored_classes else np.where(classes == 2, 2, 5)
        settings = FeatureSettings(scales)
        training = np.where(west, labels, 0)
        classifier = train_classifier(xyz, training, settings, SilentLog(), True)
        features, _ = point_features(xyz, settings)
        vegetation = classifier.probability(features) > 0.5
        cv = classifier.training["cross_validated_accuracy"]
        print(
            f"  Classify Vegetation (scales {scales}), trained west, east half : "
            f"{scores(truth[east], ~vegetation[east])}  (cross-validated accuracy {cv:.3f})"
        )


def speed(millions: float = 1.0, scales=(0.5, 1.0, 2.0)) -> None:
    xyz = rough_slope(int(millions * 1e6))
    small = rough_slope(5000)
    labels = np.where(small[:, 2] > np.median(small[:, 2]), 5, 2)  # any two classes
    classifier = train_classifier(small, labels, FeatureSettings(scales), SilentLog(), True)
    step = ClassifyStep(classifier)
    morphometry(small, max(scales))  # compile or load every kernel first
    step([None], [small], None)
    for _ in range(2):
        start = time.perf_counter()
        morphometry(xyz, max(scales))
        morphometry_s = time.perf_counter() - start
        start = time.perf_counter()
        step([None], [xyz], None)
        classify_s = time.perf_counter() - start
        print(
            f"{millions:g} M points: Morphometry R = {max(scales):g} m {morphometry_s:.2f} s, "
            f"Classify Vegetation at scales {scales} {classify_s:.2f} s "
            f"= {classify_s / morphometry_s:.2f} x Morphometry"
        )


if __name__ == "__main__":
    asked = sys.argv[1:] or ["accuracy", "speed"]
    if "accuracy" in asked:
        accuracy()
    if "speed" in asked:
        speed()
