"""The vegetation engine against brute-force references and known answers: multi-scale
dimensionality (CANUPO), the SMRF ground filter, the additive classifier and its file."""

import json

import numpy as np
import pytest

from slopechange.engine.classifier import Classifier, kappa, train
from slopechange.engine.features import dimensionality
from slopechange.engine.ground import ground_filter, interpolate_heights
from slopechange.engine.scales import check_scales
from slopechange.errors import InputError


def _brute_dimensionality(xyz, scales):
    """Linearity, planarity, scattering of every point by numpy's eigvalsh, point by point."""
    out = np.full((len(xyz), 3 * len(scales)), np.nan)
    for i, p in enumerate(xyz):
        for s, scale in enumerate(scales):
            neighbours = xyz[np.all(np.abs(xyz - p) <= scale, axis=1)]
            if len(neighbours) < 3:
                continue
            centred = neighbours - neighbours.mean(axis=0)
            values = np.clip(np.linalg.eigvalsh(centred.T @ centred)[::-1], 0, None)
            p1, p2, p3 = values / values.sum()
            out[i, 3 * s : 3 * s + 3] = (p1 - p2, 2 * (p2 - p3), 3 * p3)
    return out


def test_dimensionality_matches_a_brute_force_reference():
    rng = np.random.default_rng(4)
    xyz = np.vstack(
        [
            rng.uniform(0, 4, (600, 3)) * [1, 1, 0.01],  # a plane
            rng.uniform(0, 1, (300, 3)) + [1, 1, 0.5],  # a volume
            np.column_stack([np.linspace(0, 4, 100), np.full(100, 3.0), np.full(100, 0.2)]),
        ]
    )
    scales = [0.3, 0.6, 1.2]
    found = dimensionality(xyz, [1.2, 0.3, 0.6])  # any order: sorted
    expected = _brute_dimensionality(xyz, scales)
    assert np.array_equal(np.isnan(found), np.isnan(expected))
    finite = np.isfinite(expected)
    assert np.max(np.abs(found[finite] - expected[finite])) < 1e-4
    assert np.allclose(np.nansum(found.reshape(len(xyz), 3, 3), axis=2)[finite[:, ::3]], 1, 1e-5)


def test_a_line_a_plane_and_a_volume_are_1d_2d_and_3d():
    rng = np.random.default_rng(1)
    line = np.column_stack([rng.uniform(0, 10, 500), np.zeros(500), np.zeros(500)])
    plane = np.column_stack([rng.uniform(0, 10, (2000, 2)), np.zeros(2000)])
    volume = rng.uniform(0, 3, (3000, 3))
    for xyz, dominant in ((line, 0), (plane, 1), (volume, 2)):
        features = dimensionality(xyz, [1.0])
        assert np.median(features[:, dominant]) > 0.6


@pytest.mark.parametrize("scales", [[0.5, -1.0], [0.0], [], [float("nan")]])
def test_scales_that_are_not_positive_are_refused(scales):
    with pytest.raises(ValueError, match="scales must be positive"):
        check_scales(scales)


def test_ground_filter_keeps_a_steep_plane_and_removes_what_stands_on_it():
    rng = np.random.default_rng(2)
    x, y = rng.uniform(0, 30, (2, 9000))
    ground = np.column_stack([x, y, 0.7 * x + rng.normal(0, 0.01, x.size)])  # 35°
    boxes = rng.uniform(5, 25, (20, 2))
    objects = np.vstack(
        [
            np.column_stack(
                [
                    bx + rng.uniform(-1, 1, 80),
                    by + rng.uniform(-1, 1, 80),
                    0.7 * bx + rng.uniform(1.0, 4.0, 80),
                ]
            )
            for bx, by in boxes
        ]
    )
    xyz = np.vstack([ground, objects])
    found, height = ground_filter(xyz, 1.0, 6.0, np.tan(np.radians(45)), 0.15, 0.25)
    assert found[: len(ground)].mean() > 0.98
    assert not found[len(ground) :].any()
    assert np.median(np.abs(height[: len(ground)])) < 0.02


def test_the_surface_through_the_lowest_points_is_exact_on_a_plane():
    points = np.array([[0, 0, 1.0], [10, 0, 6.0], [0, 10, 1.0], [10, 10, 6.0]])
    xy = np.array([[5.0, 5.0], [2.5, 7.5], [20.0, 0.0]])
    assert np.allclose(interpolate_heights(points, xy), [3.5, 2.25, 6.0])


def _examples(seed=0, n=4000):
    rng = np.random.default_rng(seed)
    labels = rng.random(n) < 0.3
    height = np.where(labels, rng.uniform(0.5, 10, n), rng.normal(0, 0.1, n))
    planarity = np.where(labels, rng.uniform(0, 0.6, n), rng.uniform(0.5, 1.0, n))
    return np.column_stack([height, planarity]), labels


def test_classifier_learns_a_band_and_its_file_round_trips(tmp_path):
    features, labels = _examples()
    features[::50, 1] = np.nan  # a missing feature gets a bin of its own
    classifier = train(features, labels, ["height", "planarity"], proportional=True)
    test, truth = _examples(seed=1)
    assert kappa(truth, classifier.probability(test) > 0.5) > 0.95
    assert classifier.training["cross_validated_accuracy"] > 0.97
    again = Classifier.from_json(classifier.to_json())
    assert np.array_equal(again.probability(test), classifier.probability(test))
    data = json.loads(classifier.to_json())
    data["weights"][0] = data["weights"][0][:-1]
    with pytest.raises(InputError, match="damaged"):
        Classifier.from_json(json.dumps(data))
    data["version"] = 0
    with pytest.raises(InputError, match="another version"):
        Classifier.from_json(json.dumps(data))
    with pytest.raises(InputError, match="not a vegetation classifier"):
        Classifier.from_json("[1, 2]")


def test_too_few_examples_of_a_class_are_refused():
    features, labels = _examples()
    labels[:] = False
    labels[:10] = True
    with pytest.raises(InputError, match="at least 50 examples"):
        train(features, labels, ["height", "planarity"])


def test_kappa_of_known_tables():
    truth = np.array([1, 1, 0, 0] * 25, dtype=bool)
    assert kappa(truth, truth) == 1.0
    assert kappa(truth, ~truth) == -1.0
    assert kappa(truth, np.ones(100, bool)) == 0.0
