"""Registration engine: ICP on stable areas recovers known motions (issue 11)."""

import contextlib
import dataclasses
import functools
import os
import sys

import numpy as np
import pytest

sys.path.insert(
    0,
    os.path.join(
        os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))), "bench"
    ),
)

from clouds import plane_normal, plane_points  # noqa: E402
from synthetic import rough_slope  # noqa: E402

from slopechange.engine.morphometry import morphometry  # noqa: E402
from slopechange.engine.progress import Canceled, Progress  # noqa: E402
from slopechange.engine.registration import (  # noqa: E402
    NotConvergedError,
    RegistrationError,
    RegistrationSettings,
    TooFewPointsError,
    UndeterminedError,
    apply_transform,
    register,
    rotation_angles,
)

COUNT = 250_000
SIDE = np.sqrt(COUNT / 62.5)  # m, side of the synthetic slope (bench/synthetic.py)
SHIFT = np.array([0.03, -0.02, 0.04])  # m
ANGLE_Z = 0.05  # degrees


def rotation_z(degrees):
    a = np.radians(degrees)
    return np.array([[np.cos(a), -np.sin(a), 0.0], [np.sin(a), np.cos(a), 0.0], [0.0, 0.0, 1.0]])


def motion(centre, degrees=ANGLE_Z, shift=SHIFT):
    """4×4 rotation of ``degrees`` about the vertical through ``centre``, then ``shift``."""
    matrix = np.eye(4)
    matrix[:3, :3] = rotation_z(degrees)
    matrix[:3, 3] = centre + shift - matrix[:3, :3] @ centre
    return matrix


def posed(xyz, dip_direction):
    """The synthetic slope (dipping towards 270°) turned to dip towards ``dip_direction``
    about its centre, or stood up as a vertical face (texture along y) for None."""
    local = xyz - (500000.0, 5000000.0, 300.0)
    if dip_direction is None:
        x, y, z = local.T
        return np.c_[x, z - 0.45 * x, y] + (500000.0, 5000000.0, 300.0)
    turn = rotation_z(270.0 - dip_direction)  # azimuth is clockwise, rotation counter-clockwise
    centre = np.array([SIDE / 2, SIDE / 2, 0.0])
    return (local - centre) @ turn.T + centre + (500000.0, 5000000.0, 300.0)


def outside_changes(raw_compared):
    """Stable mask: the compared points farther than 0.15 side from the scar and the bulge
    (bench/synthetic.py), judged on the unposed slope."""
    x = raw_compared[:, 0] - 500000.0
    y = raw_compared[:, 1] - 5000000.0
    scar = np.hypot(x - 0.3 * SIDE, y - 0.5 * SIDE)
    bulge = np.hypot(x - 0.7 * SIDE, y - 0.5 * SIDE)
    return (scar > 0.15 * SIDE) & (bulge > 0.15 * SIDE)


@functools.cache
def surveys(dip_direction):
    """Reference, its normals, the compared survey (with a scar and a bulge) and its stable
    mask, for one pose."""
    reference = posed(rough_slope(COUNT, seed=0), dip_direction)
    raw = rough_slope(COUNT, seed=1, changed=True)
    compared = posed(raw, dip_direction)
    result = morphometry(reference, 1.0)
    normals = np.c_[result["normal_x"], result["normal_y"], result["normal_z"]]
    return reference, normals.astype(np.float64), compared, outside_changes(raw)


def worst_error(result, moved, truth):
    """Largest distance (m) between the registered points and where they should be."""
    return float(np.max(np.linalg.norm(apply_transform(result.matrix, moved) - truth, axis=1)))


SETTINGS = RegistrationSettings(max_correspondence_distance=0.5, convergence=1e-5)


@pytest.mark.parametrize("dip_direction", [45.0, 135.0, 225.0, 315.0, None])
def test_known_motion_recovered_in_every_quadrant_and_on_a_vertical_face(dip_direction):
    reference, normals, compared, stable = surveys(dip_direction)
    truth = motion(reference.mean(axis=0))
    moved = apply_transform(truth, compared)
    result = register(reference, normals, moved, SETTINGS, stable)
    # Every point of the slope, the scar and the bulge included, within 2 mm of its place.
    assert worst_error(result, moved, compared) < 0.002
    # The recovered motion is the inverse of the applied one.
    assert np.allclose(
        result.rotation_deg, rotation_angles(np.linalg.inv(truth)[:3, :3]), atol=4e-3
    )
    assert result.rms_before > 2.0 * result.rms_after
    # RMS_after within 10 % of the value the fit reaches with no motion at all (noise only).
    noise_only = register(reference, normals, compared, SETTINGS, stable).rms_after
    assert abs(result.rms_after / noise_only - 1.0) < 0.1
    assert result.rms_curve[0] > result.rms_curve[-1] == pytest.approx(result.rms_after)
    assert result.rms_curve.size == result.iterations + 1
    # REGISTRATION_ERROR bounds the error the fit left at 95 %: above the true worst error,
    # and of its order (a few mm on 250,000 points with 1 cm of noise).
    assert worst_error(result, moved, compared) < result.registration_error < 0.005
    assert result.applied and not result.uncertainty.undetermined
    stable_count = int(np.count_nonzero(stable))
    assert result.residuals_after.shape == (stable_count,)
    assert set(result.driving_index) == set(np.flatnonzero(stable))


def test_scar_and_bulge_bias_the_fit_without_the_stable_mask_nor_trimming():
    """The same case with every point driving and no trimming: the change pulls the fit off,
    so the 2 mm bound above is not met by chance."""
    reference, normals, compared, _ = surveys(45.0)
    moved = apply_transform(motion(reference.mean(axis=0)), compared)
    settings = RegistrationSettings(max_correspondence_distance=0.5, trim_fraction=0.0)
    assert worst_error(register(reference, normals, moved, settings), moved, compared) > 0.002


def test_trimming_without_stable_mask_limits_the_bias():
    reference, normals, compared, _ = surveys(135.0)
    moved = apply_transform(motion(reference.mean(axis=0)), compared)
    settings = RegistrationSettings(max_correspondence_distance=0.5, trim_fraction=0.2)
    result = register(reference, normals, moved, settings)
    assert worst_error(result, moved, compared) < 0.01
    assert result.driving_points < 0.81 * COUNT


def test_translation_only_recovers_a_pure_translation():
    reference, normals, compared, stable = surveys(225.0)
    moved = compared + SHIFT
    settings = RegistrationSettings(
        motion="translation", max_correspondence_distance=0.5, convergence=1e-5
    )
    result = register(reference, normals, moved, settings, stable)
    assert np.array_equal(result.matrix[:3, :3], np.eye(3))
    assert np.allclose(result.translation, -SHIFT, atol=5e-4)
    assert np.allclose(result.centroid_shift, -SHIFT, atol=5e-4)


def test_point_to_point_recovers_a_rigid_motion_of_the_same_points():
    reference = posed(rough_slope(20_000, seed=3), 315.0)
    truth = motion(reference.mean(axis=0), degrees=0.2)
    moved = apply_transform(truth, reference)
    settings = RegistrationSettings(
        method="point_to_point", max_correspondence_distance=0.5, convergence=1e-7
    )
    result = register(reference, None, moved, settings)
    assert worst_error(result, moved, reference) < 1e-6
    assert result.rms_after < 1e-6
    assert result.rotation_deg == pytest.approx([0.0, 0.0, -0.2], abs=1e-9)


def test_initial_transform_is_the_starting_point():
    reference, normals, compared, stable = surveys(315.0)
    truth = motion(reference.mean(axis=0))
    moved = apply_transform(truth, compared) + (0.0, 0.0, 2.0)  # beyond the pairing distance
    initial = np.linalg.inv(truth)
    initial[2, 3] -= 2.0
    settings = RegistrationSettings(
        max_correspondence_distance=0.5, convergence=1e-5, initial_transform=initial
    )
    result = register(reference, normals, moved, settings, stable)
    assert result.iterations <= 3
    assert worst_error(result, moved, compared) < 0.002
    with pytest.raises(TooFewPointsError):
        register(reference, normals, moved, SETTINGS, stable)


def test_a_fit_that_does_not_converge_says_so_with_the_last_rms():
    reference, normals, compared, stable = surveys(45.0)
    moved = apply_transform(motion(reference.mean(axis=0)), compared)
    settings = RegistrationSettings(
        max_correspondence_distance=0.5, max_iterations=1, convergence=1e-9
    )
    with pytest.raises(NotConvergedError, match="did not converge in 1 iterations") as error:
        register(reference, normals, moved, settings, stable)
    assert 0.01 < error.value.last_rms < 0.1
    assert f"{error.value.last_rms:.4g} m" in str(error.value)


def test_too_few_stable_points_names_how_many_were_found_and_needed():
    reference, normals, compared, _ = surveys(45.0)
    few = np.zeros(COUNT, dtype=bool)
    few[:25] = True
    with pytest.raises(TooFewPointsError, match="Only 25 .* at least 60") as error:
        register(reference, normals, compared, SETTINGS, few)
    assert (error.value.found, error.value.needed) == (25, 60)
    translation = RegistrationSettings(motion="translation", max_correspondence_distance=0.5)
    assert register(reference, normals, compared, translation, few | ~few).iterations >= 1
    with pytest.raises(TooFewPointsError, match="at least 30") as error:
        register(reference, normals, compared, translation, few & False)
    assert error.value.found == 0


def test_no_overlap_is_refused():
    reference, normals, compared, _ = surveys(45.0)
    with pytest.raises(TooFewPointsError, match="Only 0 .* within 0.5 m") as error:
        register(reference, normals, compared + (500.0, 0.0, 0.0), SETTINGS)
    assert error.value.found == 0


@pytest.mark.parametrize(
    "changes, message",
    [
        ({"motion": "scale"}, "Unknown motion"),
        ({"method": "point_to_line"}, "Unknown method"),
        ({"max_correspondence_distance": 0.0}, "must be positive"),
        ({"max_correspondence_distance": float("nan")}, "must be a number"),
        ({"max_iterations": 0}, "At least one iteration"),
        ({"convergence": -1.0}, "convergence distance"),
        ({"trim_fraction": 0.7}, "trimmed fraction"),
        ({"initial_transform": np.eye(3)}, "4×4"),
        ({"initial_transform": np.ones((4, 4))}, "0 0 0 1"),
    ],
)
def test_bad_settings_are_refused(changes, message):
    reference, normals, compared, _ = surveys(45.0)
    settings = RegistrationSettings(**{**SETTINGS.__dict__, **changes})
    with pytest.raises(RegistrationError, match=message):
        register(reference, normals, compared, settings)


def test_point_to_plane_needs_normals_and_a_mask_per_point():
    reference, normals, compared, stable = surveys(45.0)
    with pytest.raises(RegistrationError, match="needs the normals"):
        register(reference, None, compared, SETTINGS)
    with pytest.raises(RegistrationError, match="one normal"):
        register(reference, normals[:10], compared, SETTINGS)
    with pytest.raises(RegistrationError, match="one value per compared point"):
        register(reference, normals, compared, SETTINGS, stable[:10])
    assert issubclass(RegistrationError, ValueError)


def test_cancel_stops_the_registration():
    reference, normals, compared, stable = surveys(45.0)
    with pytest.raises(Canceled):
        register(reference, normals, compared, SETTINGS, stable, Progress(is_canceled=lambda: True))


def planes(count, planes_dips, seed):
    """``count`` points (5 mm of noise) on each 20 m square plane (dip, dip direction in
    degrees) through tests/clouds.py's ORIGIN, with their exact unit normals."""
    points = [
        plane_points(dip, direction, count, noise=0.005, seed=seed + number)
        for number, (dip, direction) in enumerate(planes_dips)
    ]
    normals = [np.tile(plane_normal(dip, direction), (count, 1)) for dip, direction in planes_dips]
    return np.vstack(points), np.vstack(normals)


ROAD = [(17.0, 0.0)]  # one plane (dip, dip direction in degrees)
CORNER = [(0.0, 0.0), (90.0, 90.0), (90.0, 0.0)]  # three orthogonal planes


def test_one_plane_leaves_its_in_plane_motion_unmoved_and_three_planes_fix_everything():
    shift = np.array([0.03, -0.02, 0.01])
    for normals_of_planes, undetermined in ((ROAD, 2), (CORNER, 0)):
        reference, normals = planes(20_000, normals_of_planes, seed=0)
        compared = planes(20_000, normals_of_planes, seed=10)[0] + shift
        result = register(reference, normals, compared, SETTINGS)
        moved = apply_transform(result.matrix, compared)
        assert len(result.uncertainty.undetermined) == undetermined
        if undetermined:
            # the in-plane shifts and the rotation about the normal stay as surveyed: the
            # motion is along the plane's normal only, and removes the shift's part on it
            normal = plane_normal(*ROAD[0])
            displacement = moved - compared
            assert np.allclose(displacement, np.outer(displacement @ normal, normal), atol=2e-4)
            assert np.abs(displacement @ normal + shift @ normal).max() < 5e-4
            assert "shift within a plane dipping 17° towards azimuth 0°" in (
                result.uncertainty.undetermined
            )
        else:
            assert np.abs(moved - (compared - shift)).max() < 1e-3
        refusal = pytest.raises(UndeterminedError, match="do not determine")
        with refusal if undetermined else contextlib.nullcontext():
            register(
                reference, normals, compared, dataclasses.replace(SETTINGS, undetermined="refuse")
            )


def test_a_survey_registered_onto_itself_or_onto_an_aligned_survey_is_not_moved():
    reference, normals, compared, stable = surveys(225.0)
    itself = register(reference, normals, reference, SETTINGS, stable)
    assert np.array_equal(itself.matrix, np.eye(4)) and not itself.applied
    assert itself.rms_after == 0.0
    # an aligned, independently sampled survey: kept, or moved by less than its noise allows
    aligned = register(reference, normals, compared, SETTINGS, stable)
    assert worst_error(aligned, compared, compared) < 0.002


def test_the_95_percent_registration_error_covers_the_true_error_in_about_95_percent():
    """40 noisy copies of a 20,000-point slope moved by the known motion, registered on the
    whole overlap (10 % trimmed): the true worst error of the survey's points is inside
    REGISTRATION_ERROR in 34 or more (38 expected), and the bound is not many times it."""
    count = 20_000
    reference = rough_slope(count, seed=0)
    attributes = morphometry(reference, 1.0)
    normals = np.c_[attributes["normal_x"], attributes["normal_y"], attributes["normal_z"]]
    ratios = []
    for trial in range(40):
        truth = rough_slope(count, seed=100 + trial)
        moved = apply_transform(motion(reference.mean(axis=0)), truth)
        result = register(
            reference, normals, moved, RegistrationSettings(max_correspondence_distance=0.5)
        )
        ratios.append(worst_error(result, moved, truth) / result.registration_error)
    inside = int(np.count_nonzero(np.asarray(ratios) <= 1.0))
    assert 34 <= inside
    assert np.median(ratios) > 0.3
