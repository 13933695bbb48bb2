"""Vegetation out of the change: the ground filter (SMRF, engine/ground.py) and the
vegetation classifier trained from examples (CANUPO's multi-scale dimensionality,
engine/features.py and engine/classifier.py), as steps that run on a whole survey or tile
by tile (workflow/tiled.py) with the same code.

The classifier's features are the dimensionality at each scale and the height above the
ground filter's surface; its output classes follow the LAS codes: 2 ground or rock, 3, 4, 5
low, medium and high vegetation by the height above that surface.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass

import numpy as np

from ..engine.classifier import Classifier, train
from ..engine.features import dimensionality
from ..engine.ground import ground_filter
from ..engine.progress import Progress
from ..engine.stable_areas import points_in_polygons
from ..errors import InputError
from ..i18n import tr, translatable
from ..io.atomic import atomic_destination
from ..report import Report
from .log import Log
from .vegetation_settings import (
    HEIGHT_FEATURE,
    FeatureSettings,
    GroundSettings,
)

#: LAS classes of the examples: ground or rock, and vegetation (low, medium, high)
GROUND_CLASS = 2
VEGETATION_CLASSES = (3, 4, 5)
#: the ground filter's class for the rest (LAS "unclassified")
OTHER_CLASS = 1
#: heights (m) above the ground surface where vegetation turns from low (3) to medium (4)
#: and from medium to high (5)
VEGETATION_HEIGHTS_M = (0.5, 2.0)


def ground_heights(xyz_m: np.ndarray, settings: GroundSettings, progress=None):
    """The ground mask and the height above the ground surface (m) of the points."""
    return ground_filter(
        xyz_m,
        settings.cell_size,
        settings.max_window,
        math.tan(math.radians(settings.terrain_slope)),
        settings.height_threshold,
        settings.slope_scalar,
        progress,
    )


def point_features(xyz_m: np.ndarray, settings: FeatureSettings, progress=None):
    """(n, features) of the points (:attr:`FeatureSettings.names`) and their height above
    the ground surface (m)."""
    progress = Progress.optional(progress)
    ground, height = ground_heights(xyz_m, settings.ground, progress.sub(0.0, 0.1))
    dims = dimensionality(xyz_m, settings.scales, progress.sub(0.1, 1.0))
    return np.column_stack([dims, height, ground]).astype(np.float32), height


def vegetation_classes(vegetation: np.ndarray, height: np.ndarray) -> np.ndarray:
    """uint8 LAS classes: 2 where not ``vegetation``, else 3, 4 or 5 by the ``height``
    above the ground (:data:`VEGETATION_HEIGHTS_M`)."""
    classes = np.full(vegetation.shape, GROUND_CLASS, dtype=np.uint8)
    low, medium = VEGETATION_HEIGHTS_M
    classes[vegetation] = np.where(
        height[vegetation] < low, 3, np.where(height[vegetation] < medium, 4, 5)
    )
    return classes


@dataclass(frozen=True)
class GroundFilterStep:
    """The ground filter of a tile's points (a step of workflow/tiled.py): classification 2
    for ground, 1 for the rest, and the height above the ground surface."""

    settings: GroundSettings

    @property
    def halo_m(self) -> float:
        return self.settings.halo_m

    def counts(self, attributes: dict) -> dict:
        """Ground and other points (summed over the tiles)."""
        ground = int((attributes["classification"] == GROUND_CLASS).sum())
        return {"ground": ground, "other": len(attributes["classification"]) - ground}

    def __call__(self, clouds, xyz_m, progress):
        ground, height = ground_heights(xyz_m[0], self.settings, progress)
        return {
            "classification": np.where(ground, GROUND_CLASS, OTHER_CLASS).astype(np.uint8),
            HEIGHT_FEATURE: height.astype(np.float32),
        }


@dataclass(frozen=True, eq=False)
class ClassifyStep:
    """The trained ``classifier`` applied to a tile's points (a step of workflow/tiled.py):
    classification 2 (ground, rock) or 3–5 (vegetation by height), the confidence of the
    class given (0.5–1) and the height above the ground surface."""

    classifier: Classifier

    @property
    def features(self) -> FeatureSettings:
        return FeatureSettings.of(self.classifier.settings)

    @property
    def halo_m(self) -> float:
        return self.features.halo_m

    def counts(self, attributes: dict) -> dict:
        """Points per class given (summed over the tiles)."""
        classes = attributes["classification"]
        return {
            str(code): int((classes == code).sum()) for code in (GROUND_CLASS, *VEGETATION_CLASSES)
        }

    def __call__(self, clouds, xyz_m, progress):
        features, height = point_features(xyz_m[0], self.features, progress)
        probability = self.classifier.probability(features)
        vegetation = probability > 0.5
        return {
            "classification": vegetation_classes(vegetation, height),
            "confidence": np.where(vegetation, probability, 1.0 - probability).astype(np.float32),
            HEIGHT_FEATURE: height.astype(np.float32),
        }


GROUND_DTYPES = {"classification": np.dtype(np.uint8), HEIGHT_FEATURE: np.dtype(np.float32)}
CLASSIFY_DTYPES = {**GROUND_DTYPES, "confidence": np.dtype(np.float32)}
#: what one task holds per point of its halo box (measured like tiled.py's figures)
GROUND_BYTES_PER_POINT = 300.0
CLASSIFY_BYTES_PER_POINT = 500.0


def example_labels(classes: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The examples among LAS ``classes`` (2 ground or rock, 3–5 vegetation; other codes
    ignored): a mask of the examples and, for them, True for vegetation."""
    classes = np.asarray(classes)
    vegetation = np.isin(classes, VEGETATION_CLASSES)
    used = vegetation | (classes == GROUND_CLASS)
    return used, vegetation[used]


def train_classifier(
    xyz_m, classes, settings: FeatureSettings, log: Log, proportional: bool, progress=None
):
    """The classifier trained on the points ``xyz_m`` (m) whose LAS ``classes`` are examples
    (:func:`example_labels`); the features of every point are computed (neighbourhoods
    include the points that are not examples). ``proportional``: the examples are in the
    survey's proportions (a classified part of it; see engine.classifier.train); else
    (polygons drawn in plan) the points of vegetation examples that the ground filter finds
    on the ground are left out."""
    settings.check()
    used, vegetation = example_labels(classes)
    if not used.any():
        raise InputError(
            tr(
                "No training example: no point is classified 2 (ground or rock) or 3 to 5 "
                "(vegetation). Classify a part of the cloud, or draw training areas."
            )
        )
    features, _ = point_features(xyz_m, settings, progress)
    if not proportional:  # a vegetation polygon drawn in plan holds the ground under it
        on_ground = features[used, -1] == 1
        used[np.flatnonzero(used)[vegetation & on_ground]] = False
        vegetation = vegetation[~(vegetation & on_ground)]
    classifier = train(features[used], vegetation, settings.names, proportional)
    classifier.settings = settings.metadata()
    record = classifier.training
    log.info(
        tr(
            "Trained on {ground:,} ground or rock and {vegetation:,} vegetation examples: "
            "cross-validated accuracy {accuracy:.1%}."
        ).format(
            ground=record["examples"]["ground"],
            vegetation=record["examples"]["vegetation"],
            accuracy=record["cross_validated_accuracy"],
        )
    )
    classifier.training["plane_sample"] = plane_sample(classifier, features[used], vegetation)
    return classifier


#: examples of each class drawn in the report's feature-space plot
PLOT_POINTS_PER_CLASS = 1500


def plane_sample(classifier: Classifier, features: np.ndarray, vegetation: np.ndarray) -> dict:
    """A regular sample of the examples in the classifier's plane, for the report."""
    plane = classifier.project(features)
    sample = {}
    for name, members in (("ground", ~vegetation), ("vegetation", vegetation)):
        index = np.flatnonzero(members)
        index = index[:: max(1, index.size // PLOT_POINTS_PER_CLASS)]
        sample[name] = np.round(plane[index], 4).tolist()
    return sample


def save_classifier(classifier: Classifier, path: str) -> None:
    """Write the classifier's file (it appears only when complete)."""
    with atomic_destination(path) as temporary:
        with open(temporary, "w", encoding="utf-8") as handle:
            handle.write(classifier.to_json())


def load_classifier(path: str) -> Classifier:
    """The classifier saved in ``path``; a missing, damaged or other version's file is
    refused (InputError)."""
    name = os.path.basename(path)
    try:
        with open(path, encoding="utf-8") as handle:
            text = handle.read()
    except (OSError, UnicodeDecodeError):
        raise InputError(
            tr("The classifier file {name} cannot be read: choose a saved classifier.").format(
                name=name
            )
        ) from None
    classifier = Classifier.from_json(text, tr("The classifier file {name}").format(name=name))
    try:
        features = FeatureSettings.of(classifier.settings)
        ok = features.names == classifier.names
    except (KeyError, TypeError, ValueError):
        ok = False
    if not ok:
        raise InputError(
            tr(
                "The classifier file {name} is damaged (its features do not match its "
                "settings): train the classifier again."
            ).format(name=name)
        )
    return classifier


def area_classes(survey, areas, classes: list[int], progress=None) -> np.ndarray:
    """The LAS class of each point of ``survey`` from the training polygon it lies in
    (``classes``: one LAS code per polygon of ``areas``; 0 outside every polygon)."""
    part = points_in_polygons(survey.cloud.xyz[:, :2], areas.parts, progress)
    inside = part >= 0
    if not inside.any():
        low, high = survey.cloud.xyz.min(axis=0), survey.cloud.xyz.max(axis=0)
        raise InputError(
            tr(
                "No point of the cloud lies in the training areas: draw them over the cloud "
                "(its points span x {x0:.1f} to {x1:.1f}, y {y0:.1f} to {y1:.1f}), in any CRS."
            ).format(x0=low[0], x1=high[0], y0=low[1], y1=high[1])
        )
    owner = np.asarray(areas.part_owner)[part[inside]]
    labels = np.zeros(survey.cloud.n, dtype=np.int64)
    labels[inside] = np.asarray(classes, dtype=np.int64)[owner]
    return labels


#: the classes the outputs hold, with their names in the reports
CLASS_NAMES = {
    OTHER_CLASS: translatable("other (not ground)"),
    GROUND_CLASS: translatable("ground or rock"),
    3: translatable("low vegetation"),
    4: translatable("medium vegetation"),
    5: translatable("high vegetation"),
}
CLASS_COLOURS = {1: "#9e9e9e", 2: "#a6611a", 3: "#b8e186", 4: "#4dac26", 5: "#1b7837"}


def _add_counts(report: Report, counts: dict) -> None:
    codes = sorted(int(code) for code in counts)
    labels = [f"{code} {tr(CLASS_NAMES.get(code, ''))}" for code in codes]
    report.add_bar_chart(
        labels,
        [counts[str(code)] for code in codes],
        tr("points"),
        [CLASS_COLOURS.get(code, "#777777") for code in codes],
        tr("Points per class"),
    )


def ground_report(source: str, settings: GroundSettings, counts: dict, sample: dict) -> Report:
    """Ground Filter: its settings, points per class, the heights above the surface."""
    report = Report(tr("Ground filter"), subtitle=source)
    report.add_parameters(settings.metadata())
    report.add_heading(tr("Classes"))
    _add_counts(report, counts)
    report.add_heading(tr("Height above the ground surface"))
    report.add_histogram(HEIGHT_FEATURE, sample[HEIGHT_FEATURE], "m")
    return report


def classifier_report(source: str, classifier: Classifier, counts: dict) -> Report:
    """Classify Vegetation: the classifier's plane with its examples and boundary (as
    CANUPO draws it), its cross-validated accuracy, and the points given each class."""
    report = Report(tr("Vegetation classification"), subtitle=source)
    features = FeatureSettings.of(classifier.settings)
    report.add_parameters(
        {
            tr("scales (m)"): ", ".join(f"{scale:g}" for scale in features.scales),
            **{f"ground_{name}": value for name, value in features.ground.metadata().items()},
            tr("features"): ", ".join(classifier.names),
        }
    )
    training = classifier.training
    report.add_heading(tr("Training"))
    if "examples" in training:
        report.add_table(
            [tr("measure"), tr("value")],
            [
                [tr("ground or rock examples"), training["examples"]["ground"]],
                [tr("vegetation examples"), training["examples"]["vegetation"]],
                [tr("cross-validated accuracy"), f"{training['cross_validated_accuracy']:.1%}"],
                [tr("cross-validated kappa"), f"{training['cross_validated_kappa']:.3f}"],
                [tr("ground recall"), f"{training['ground_recall']:.1%}"],
                [tr("vegetation recall"), f"{training['vegetation_recall']:.1%}"],
            ],
            tr("{folds}-fold cross-validation on the examples").format(folds=training["folds"]),
        )
    sample = training.get("plane_sample", {})
    report.add_scatter(
        {
            tr("ground or rock examples"): (np.asarray(sample.get("ground", [])), "#a6611a"),
            tr("vegetation examples"): (np.asarray(sample.get("vegetation", [])), "#1b7837"),
        },
        tr("log-odds of vegetation (boundary at 0)"),
        tr("linear discriminant of the features"),
        boundary_x=0.0,
        caption=tr("The examples in the classifier's plane, with its decision boundary"),
    )
    report.add_heading(tr("Classes"))
    _add_counts(report, counts)
    return report
