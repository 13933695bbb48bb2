"""Normal Distance engine: square prism comparison and cube averaging (thesis 4.1.2.2)."""

import brute_force
import numpy as np
import pytest

from slopechange.engine.morphometry import morphometry
from slopechange.engine.normal_distance import (
    cube_average,
    m3c2_level_of_detection,
    normal_distance,
    point_level_of_detection,
)
from slopechange.engine.progress import Canceled, Progress

from .planes import noisy_plane, plane_normal


def normals_of(xyz, half_side=1.0):
    out = morphometry(xyz, half_side)
    return np.column_stack([out["normal_x"], out["normal_y"], out["normal_z"]]).astype(float)


def central(xyz, radius):
    """Points within ``radius`` (m, horizontally) of the cloud's centre."""
    centre = xyz[:, :2].mean(axis=0)
    return np.hypot(*(xyz[:, :2] - centre).T) <= radius


def test_plane_shifted_along_its_normal():
    normal = plane_normal(30.0, 120.0)
    reference = noisy_plane(normal, seed=1)
    compared = noisy_plane(normal, seed=2) + 0.25 * normal
    normals = np.tile(normal, (len(reference), 1))
    out = normal_distance(reference, compared, normals, 0.5, 2.0, 0.0)
    inner = central(reference, 3.0)
    np.testing.assert_allclose(out["distance"][inner], 0.25, atol=1e-6)
    for k, axis in enumerate("xyz"):
        np.testing.assert_allclose(out[f"distance_{axis}"][inner], 0.25 * normal[k], atol=1e-6)
    assert np.all(out["compared_points"][inner] > 30)
    np.testing.assert_allclose(out["avg_distance"][inner], out["distance"][inner], atol=1e-6)


@pytest.mark.parametrize("azimuth", [45.0, 135.0, 225.0, 315.0])
def test_tilted_planes_in_every_quadrant(azimuth):
    normal = plane_normal(40.0, azimuth)
    reference = noisy_plane(normal, noise=0.01, seed=3)
    compared = noisy_plane(normal, noise=0.01, seed=4) - 0.2 * normal
    out = normal_distance(reference, compared, normals_of(reference), 0.5, 2.0, 1.0)
    inner = central(reference, 2.5)
    assert abs(np.median(out["distance"][inner]) + 0.2) < 0.005
    assert abs(np.median(out["avg_distance"][inner]) + 0.2) < 0.005
    np.testing.assert_allclose(np.median(out["distance_z"][inner]), -0.2 * normal[2], atol=0.005)


def slope_with_changes(seed, changed):
    """A 30° slope dipping east; ``changed`` adds a 0.5 m scar and a 0.3 m bulge along n."""
    normal = plane_normal(30.0, 90.0)
    xyz = noisy_plane(normal, side=24.0, spacing=0.125, noise=0.01, seed=seed)
    scar = np.hypot(xyz[:, 0] + 5.0, xyz[:, 1]) < 3.0
    bulge = np.hypot(xyz[:, 0] - 5.0, xyz[:, 1]) < 3.0
    if changed:
        xyz[scar] -= 0.5 * normal
        xyz[bulge] += 0.3 * normal
    return xyz, normal


def cores(xyz):
    """Points well inside the scar and the bulge footprints (away from their edges)."""
    return np.hypot(xyz[:, 0] + 5.0, xyz[:, 1]) < 1.5, np.hypot(xyz[:, 0] - 5.0, xyz[:, 1]) < 1.5


def test_scar_and_bulge_and_sign_convention():
    first, _ = slope_with_changes(5, changed=False)
    second, _ = slope_with_changes(6, changed=True)
    out = normal_distance(first, second, normals_of(first), 0.5, 2.0, 0.5)
    scar, bulge = cores(first)
    assert abs(np.median(out["distance"][scar]) + 0.5) < 0.01
    assert abs(np.median(out["distance"][bulge]) - 0.3) < 0.01
    assert np.mean(out["significant"][scar | bulge]) > 0.99
    stable = (~scar) & (~bulge) & (np.abs(first[:, 0]) < 10) & (np.abs(first[:, 1]) < 10)
    stable &= np.hypot(first[:, 0] + 5.0, first[:, 1]) > 4.5
    stable &= np.hypot(first[:, 0] - 5.0, first[:, 1]) > 4.5
    assert abs(np.median(out["distance"][stable])) < 0.003
    # Second survey as reference: the signs reverse.
    swapped = normal_distance(second, first, normals_of(second), 0.5, 2.0, 0.5)
    scar, bulge = cores(second)
    assert abs(np.median(swapped["distance"][scar]) - 0.5) < 0.01
    assert abs(np.median(swapped["distance"][bulge]) + 0.3) < 0.01


def test_gap_in_the_compared_cloud_gives_nan_not_zero():
    normal = plane_normal(20.0, 300.0)
    reference = noisy_plane(normal, seed=7)
    compared = noisy_plane(normal, seed=8)
    compared = compared[np.hypot(compared[:, 0], compared[:, 1]) > 2.0]
    out = normal_distance(reference, compared, normals_of(reference), 0.5, 2.0, 0.0)
    hole = np.hypot(reference[:, 0], reference[:, 1]) < 1.0
    assert np.all(np.isnan(out["distance"][hole]))
    assert np.all(np.isnan(out["distance_z"][hole]))
    assert np.all(out["compared_points"][hole] == 0)
    assert np.all(out["significant"][hole] == 0)
    assert np.all(out["reference_points"][hole] > 30)
    assert np.isnan(out["distance"]).sum() < 0.15 * len(reference)


def test_vertical_normals_on_a_horizontally_shifted_slope():
    normal = plane_normal(30.0, 270.0)  # z rises towards +x
    reference = noisy_plane(normal, seed=9)
    compared = noisy_plane(normal, seed=10) + [0.5, 0.0, 0.0]
    vertical = np.tile([0.0, 0.0, 1.0], (len(reference), 1))
    out = normal_distance(reference, compared, vertical, 0.5, 3.0, 0.0)
    inner = central(reference, 2.5)
    expected = -0.5 * np.tan(np.radians(30.0))
    np.testing.assert_allclose(np.median(out["distance"][inner]), expected, atol=0.005)
    np.testing.assert_allclose(out["distance_x"][inner], 0.0)
    np.testing.assert_allclose(out["distance_z"], out["distance"])


def test_fast_path_equals_brute_force():
    rng = np.random.default_rng(13)
    count = 3000
    xy = rng.uniform(0.0, 7.0, (count, 2))
    reference = np.column_stack([xy, 0.8 * xy[:, 0] + rng.normal(0.0, 0.02, count)])
    xy = rng.uniform(0.0, 7.0, (count, 2))
    compared = np.column_stack([xy, 0.8 * xy[:, 0] + 0.1 + rng.normal(0.0, 0.02, count)])
    normals = rng.normal([0.0, 0.0, 1.0], 0.6, (count, 3))  # varied, incl. near-horizontal
    normals[:5] = [[0, 0, 1], [1, 0, 0], [0, -1, 0], [0.6, 0.8, 0], [0, 0, -1]]
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    out = normal_distance(reference, compared, normals, 0.4, 3.0, 0.0)
    expected = brute_force.prism_comparison(reference, compared, normals, 0.4, 3.0)
    for name in ("compared_points", "reference_points"):
        np.testing.assert_array_equal(out[name], expected[name], err_msg=name)
    for name in ("distance", "spread_compared", "spread_reference"):
        np.testing.assert_allclose(out[name], expected[name], rtol=1e-6, atol=1e-7, err_msg=name)


def test_nan_normals_give_nan_and_zero_counts():
    reference = noisy_plane([0.0, 0.0, 1.0], side=3.0, seed=1)
    normals = np.tile([0.0, 0.0, 1.0], (len(reference), 1))
    normals[::7] = np.nan
    out = normal_distance(reference, reference + [0, 0, 0.1], normals, 0.5, 1.0, 0.0)
    for name in (
        "distance",
        "distance_x",
        "spread_reference",
        "spread_compared",
        "lod95",
        "lod95_m3c2",
    ):
        assert np.all(np.isnan(out[name][::7])), name
    for name in ("compared_points", "reference_points", "significant", "significant_m3c2"):
        assert np.all(out[name][::7] == 0), name
    assert not np.isnan(out["distance"][1])


def test_level_of_detection_by_hand():
    normal = plane_normal(10.0, 45.0)
    reference = noisy_plane(normal, side=4.0, noise=0.02, seed=1)
    compared = noisy_plane(normal, side=4.0, noise=0.03, seed=2) + 0.05 * normal
    out = normal_distance(reference, compared, normals_of(reference), 0.5, 1.0, 0.0, 0.01)
    i = int(np.argmin(np.hypot(reference[:, 0], reference[:, 1])))
    s1, n1 = float(out["spread_reference"][i]), int(out["reference_points"][i])
    s2, n2 = float(out["spread_compared"][i]), int(out["compared_points"][i])
    assert 0.015 < s1 < 0.025 and 0.025 < s2 < 0.035
    hand = 1.96 * np.sqrt(s1 * s1 + s2 * s2 / n2) + 0.01
    assert out["lod95"][i] == pytest.approx(hand, rel=1e-5)
    m3c2 = 1.96 * (np.sqrt(s1 * s1 / n1 + s2 * s2 / n2) + 0.01)
    assert out["lod95_m3c2"][i] == pytest.approx(m3c2, rel=1e-5)
    assert m3c2_level_of_detection(0.02, 50, 0.03, 40, 0.01) == pytest.approx(
        1.96 * (np.sqrt(0.0004 / 50 + 0.0009 / 40) + 0.01)
    )
    assert point_level_of_detection(0.02, 0.03, 40, 0.01) == pytest.approx(
        1.96 * np.sqrt(0.0004 + 0.0009 / 40) + 0.01
    )
    for flag, lod in (("significant", "lod95"), ("significant_m3c2", "lod95_m3c2")):
        np.testing.assert_array_equal(
            out[flag], (np.abs(out["distance"]) > out[lod]).astype(np.uint8)
        )


def test_cube_average_equals_brute_force():
    rng = np.random.default_rng(21)
    xyz = rng.uniform(0.0, 5.0, (2500, 3))
    values = rng.normal(size=2500)
    values[rng.random(2500) < 0.3] = np.nan
    np.testing.assert_allclose(
        cube_average(xyz, values, 0.6), brute_force.cube_average(xyz, values, 0.6), rtol=1e-12
    )
    np.testing.assert_array_equal(cube_average(xyz, values, 0.0), values)
    assert np.all(np.isnan(cube_average(xyz, np.full(2500, np.nan), 0.6)))


def test_cancel_raises_canceled():
    reference = noisy_plane([0.0, 0.0, 1.0], side=3.0, seed=1)
    normals = np.tile([0.0, 0.0, 1.0], (len(reference), 1))
    calls = []
    progress = Progress(calls.append, lambda: len(calls) >= 2)
    with pytest.raises(Canceled):
        normal_distance(reference, reference, normals, 0.5, 1.0, 1.0, progress=progress)
    with pytest.raises(Canceled):
        cube_average(reference, reference[:, 2], 1.0, Progress(None, lambda: True))


def test_agreement_with_py4dgeo_m3c2(tmp_path):
    py4dgeo = pytest.importorskip("py4dgeo")
    py4dgeo.set_py4dgeo_logfile(str(tmp_path / "py4dgeo.log"))  # not in the working folder
    first, _ = slope_with_changes(5, changed=False)
    second, _ = slope_with_changes(6, changed=True)
    keep = np.abs(first[:, 0]) < 10
    first = first[keep]
    ours = normal_distance(first, second, normals_of(first), 0.5, 2.0, 0.0)
    m3c2 = py4dgeo.M3C2(
        epochs=(py4dgeo.Epoch(first), py4dgeo.Epoch(second)),
        corepoints=first,
        cyl_radius=0.5,
        normal_radii=[1.0],
        max_distance=1.0,  # half-length: the same 2 m long search as our max_length
    )
    theirs, _ = m3c2.run()
    valid = ~np.isnan(theirs) & ~np.isnan(ours["distance"])
    assert valid.mean() > 0.99
    difference = ours["distance"][valid] - theirs[valid]
    # Measured: r = 0.997, median difference 0.02 mm, std 11 mm. Ours is measured from p,
    # M3C2 from the reference cylinder's barycentre: the difference is mostly p's own offset
    # from its local surface (the 1 cm noise), with zero median; the rest comes from the
    # square base (4r², 64 points here) against the cylinder (πr², 50 points) and the cube
    # against the ball for the normals.
    assert np.corrcoef(ours["distance"][valid], theirs[valid])[0, 1] > 0.99
    assert abs(np.median(difference)) < 0.002
    assert 0.007 < np.std(difference) < 0.015
