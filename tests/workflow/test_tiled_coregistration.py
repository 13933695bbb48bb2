"""Co-registration tile by tile (issue 10) against the in-memory co-registration: the same
fit (matrix, iterations, driving points) and the same moved cloud point for point, with a
motion larger than the first gathering margin and points moved across the output's
columns. No QGIS needed."""

from __future__ import annotations

import os

import numpy as np
import pytest
from clouds import write_las
from test_tiled import DENSITY, _slope

from slopechange.engine.progress import Progress
from slopechange.engine.registration import apply_transform
from slopechange.io import read_point_cloud, write_point_cloud
from slopechange.workflow import StableAreas, coregister
from slopechange.workflow.log import SilentLog
from slopechange.workflow.settings import CoregistrationSettings, NormalSettings
from slopechange.workflow.survey import Survey
from slopechange.workflow.tiled import TiledSettings
from slopechange.workflow.tiled_registration import coregister_tiled, write_moved_tiled

CORNER = np.array([500_000.0, 4_600_000.0, 300.0])


def motion(centre, angle_deg, shift):
    """4×4: rotation of ``angle_deg`` about the vertical through ``centre``, then ``shift``."""
    c, s = np.cos(np.radians(angle_deg)), np.sin(np.radians(angle_deg))
    matrix = np.eye(4)
    matrix[:3, :3] = [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
    matrix[:3, 3] = centre + np.asarray(shift) - matrix[:3, :3] @ centre
    return matrix


COUNT = 30_000
SIDE = np.sqrt(COUNT / DENSITY)


@pytest.fixture(scope="module")
def pair(tmp_path_factory):
    folder = tmp_path_factory.mktemp("tiled_registration")
    reference = _slope(COUNT, 0)
    truth = _slope(COUNT, 1, changed=True)
    moved = truth @ motion(CORNER + SIDE / 2, 0.08, (0.0, 0.0, 0.0))[:3, :3].T
    moved = moved + motion(CORNER + SIDE / 2, 0.08, (0.04, -0.03, 0.05))[:3, 3]
    tag = np.arange(COUNT, dtype=np.int32)
    return {
        "reference": write_las(folder / "reference.las", reference, epsg=None),
        "compared": write_las(folder / "compared.las", moved, epsg=None, extra={"tag": tag}),
        "folder": folder,
    }


def _survey(path, label, whole=True):
    if whole:
        cloud = read_point_cloud(path)
    else:
        from slopechange.io.regions import empty_cloud

        cloud = empty_cloud(path)
    return Survey(cloud, None, label=label)


def _areas():
    boxes = [(0.0, 0.0, SIDE, 0.25 * SIDE), (0.1 * SIDE, 0.75 * SIDE, 0.9 * SIDE, SIDE)]
    parts = [
        [np.array([(x0, y0), (x1, y0), (x1, y1), (x0, y1)]) + CORNER[:2]]
        for x0, y0, x1, y1 in boxes
    ]
    return StableAreas(parts, [0, 1], ["bottom", "top"])


SETTINGS = CoregistrationSettings(
    normal=NormalSettings(cube_half_side=1.0), max_distance=0.5, convergence=1e-5
)


def _both(pair, areas, settings, memory_gb, margin_m=None):
    whole = coregister(
        _survey(pair["reference"], "reference"),
        _survey(pair["compared"], "compared"),
        areas,
        settings,
        SilentLog(),
        Progress(),
    )
    log = SilentLog()
    tiled = coregister_tiled(
        _survey(pair["reference"], "reference", False),
        _survey(pair["compared"], "compared", False),
        areas,
        settings,
        TiledSettings(memory_gb),
        str(pair["folder"]),
        log,
        Progress(),
        margin_m,
    )
    return whole, tiled, log


@pytest.mark.parametrize("stable", [True, False])
def test_the_tiled_fit_is_the_fit_in_memory(pair, stable):
    areas = _areas() if stable else None
    whole, tiled, log = _both(pair, areas, SETTINGS, 0.03, margin_m=0.005)
    np.testing.assert_allclose(tiled.fit.matrix, whole.fit.matrix, rtol=0, atol=1e-9)
    assert tiled.fit.iterations == whole.fit.iterations
    assert tiled.fit.driving_points == whole.fit.driving_points
    assert tiled.fit.registration_error == pytest.approx(whole.fit.registration_error, rel=1e-9)
    assert tiled.names == whole.names
    # the fit moved points beyond the first margin of 5 mm: the reference was gathered again
    assert any("again" in text for text in log.infos), log.infos
    for table in ("before", "after"):
        expected, found = getattr(whole, table), getattr(tiled, table)
        for a, b in zip(
            [expected["overall"], *expected["polygons"]], [found["overall"], *found["polygons"]]
        ):
            assert a.keys() == b.keys()
            for key in a:
                assert b[key] == pytest.approx(a[key], rel=1e-9, nan_ok=True), key


@pytest.mark.parametrize("text", [False, True])
def test_the_moved_cloud_written_in_columns_is_the_cloud_moved_in_memory(pair, tmp_path, text):
    """A compared survey turned by 2° (INITIAL_TRANSFORM undoing most of it): its points
    move across the output's columns, each written once where the in-memory run puts it,
    from a LAS survey (on its grid) and from a text one (µm, off any grid: both outputs
    are laid on the moved points' own bounds)."""
    from slopechange.io.regions import cloud_extent

    truth = read_point_cloud(pair["compared"])
    turn = motion(CORNER + SIDE / 2, 2.0, (0.3, -0.2, 0.0))
    turned = truth.xyz @ turn[:3, :3].T + turn[:3, 3]
    if text:
        path = str(tmp_path / "turned.xyz")
        table = np.column_stack([turned, truth.attributes["tag"]])
        np.savetxt(path, table, fmt="%.6f %.6f %.6f %d", header="X Y Z tag", comments="")
    else:
        path = write_las(
            tmp_path / "turned.las", turned, epsg=None, extra={"tag": truth.attributes["tag"]}
        )
    coarse = np.linalg.inv(motion(CORNER + SIDE / 2, 1.97, (0.28, -0.21, 0.0)))
    settings = CoregistrationSettings(
        normal=NormalSettings(cube_half_side=1.0),
        max_distance=0.5,
        convergence=1e-5,
        initial_transform=tuple(map(tuple, coarse)),
    )
    whole, tiled, _ = _both({**pair, "compared": path}, _areas(), settings, 0.03)
    np.testing.assert_allclose(tiled.fit.matrix, whole.fit.matrix, rtol=0, atol=1e-9)
    in_memory = str(tmp_path / "whole.copc.laz")
    write_point_cloud(in_memory, whole.moved.cloud, {})
    for name in ("tiled.copc.laz", "tiled.vpc"):
        output = str(tmp_path / name)
        summary = write_moved_tiled(
            _survey(path, "compared", False),
            whole.matrix_file,
            output,
            {},
            TiledSettings(0.004),
            Progress(),
        )
        assert summary.tiles > 4 and summary.points == COUNT
        a, b = read_point_cloud(output), read_point_cloud(in_memory)
        order_a, order_b = np.argsort(a.attributes["tag"]), np.argsort(b.attributes["tag"])
        np.testing.assert_array_equal(a.xyz[order_a], b.xyz[order_b])
        assert set(a.attributes) == set(b.attributes)
        for dimension, values in b.attributes.items():
            np.testing.assert_array_equal(a.attributes[dimension][order_a], values[order_b])
        extent = cloud_extent(output)
        assert np.all(np.asarray(extent.mins) <= a.xyz.min(axis=0))
        assert np.all(np.asarray(extent.maxs) >= a.xyz.max(axis=0))
        if text:  # the same grid: the same header bounds, those of the points
            assert (extent.mins, extent.maxs) == (
                cloud_extent(in_memory).mins,
                cloud_extent(in_memory).maxs,
            )
    # the survey moved in memory is the one its output holds (what a Change Series measures)
    order = np.argsort(whole.moved.cloud.attributes["tag"])
    np.testing.assert_array_equal(whole.moved.cloud.xyz[order], a.xyz[order_a])
    assert not [name for name in os.listdir(tmp_path) if name.startswith(".sc")]


#: the compared survey's motion is at most ~9 cm (4, 3, 5 cm and 0.08° at 15 m): a largest
#: correspondence distance of 15 cm finds it and keeps the reach (2 d_max + margin = 0.45 m)
#: small against the 22 m slope, so its patches (3.6 m) are many
NEAR = CoregistrationSettings(
    normal=NormalSettings(cube_half_side=1.0), max_distance=0.15, convergence=1e-5
)
PATCHED_GB = 0.01
TRUTH = motion(CORNER + SIDE / 2, 0.08, (0.04, -0.03, 0.05))


@pytest.fixture(scope="module")
def still_pair(tmp_path_factory):
    """The slope surveyed twice without change, the second survey moved by ``TRUTH``."""
    folder = tmp_path_factory.mktemp("tiled_registration_still")
    moved = apply_transform(TRUTH, _slope(COUNT, 1))
    return {
        "reference": write_las(folder / "reference.las", _slope(COUNT, 0), epsg=None),
        "compared": write_las(folder / "compared.las", moved, epsg=None),
        "folder": folder,
    }


@pytest.fixture(scope="module")
def patched(still_pair):
    """Without stable areas, at a limit the reference around every compared point exceeds:
    the fit in memory; the tiled fit, its log and the driving points it was given."""
    from slopechange.workflow import tiled_registration

    given = []

    def recording(reference_xyz, normals, compared_xyz, *arguments):
        given.append(compared_xyz.copy())
        return fit_motion(reference_xyz, normals, compared_xyz, *arguments)

    fit_motion = tiled_registration.fit_motion
    tiled_registration.fit_motion = recording
    try:
        whole, tiled, log = _both(still_pair, None, NEAR, PATCHED_GB)
    finally:
        tiled_registration.fit_motion = fit_motion
    return whole, tiled, log, given[-1]


def test_every_kth_point_would_not_fit_the_reference_around_them(still_pair):
    """What the every-k-th thinning alone would gather (the reference within the reach of
    every k-th compared point, as many as half the budget holds) leaves no room for the
    fewest driving points: this limit needs the patches."""
    from scipy.spatial import cKDTree

    from slopechange.workflow.tiled_registration import (
        MIN_DRIVING_POINTS,
        REGISTRATION_BYTES_PER_POINT,
    )

    budget = PATCHED_GB * 1e9 / REGISTRATION_BYTES_PER_POINT
    compared = read_point_cloud(still_pair["compared"]).xyz
    driving = compared[:: int(np.ceil(len(compared) / (budget / 2)))]
    reach = 3 * NEAR.max_distance  # the first gathering's margin is d_max
    distance = cKDTree(driving).query(read_point_cloud(still_pair["reference"]).xyz)[0]
    assert np.count_nonzero(distance <= reach) > budget - MIN_DRIVING_POINTS


def test_without_stable_areas_the_fit_is_driven_by_patches_and_recovers_the_motion(patched):
    import re

    from slopechange.workflow.tiled_registration import PATCH_REACHES

    whole, tiled, log, driving = patched
    line = next(text for text in log.warnings if "square patches" in text)
    kept, taken, patches, side = re.search(
        r"by the ([\d,]+) of them .* inside ([\d,]+) of ([\d,]+) square patches of ([\d.]+) m",
        line,
    ).groups()
    kept, taken, patches = (int(v.replace(",", "")) for v in (kept, taken, patches))
    assert float(side) == pytest.approx(PATCH_REACHES * 3 * NEAR.max_distance)
    assert 1 < taken < patches and kept == len(driving) < COUNT / 3
    assert not any("taken regularly" in text for text in log.warnings)
    # the fit undoes the known motion: the slope's corners, moved and registered back,
    # land within 1 cm of where they were. The fit on every point in memory lands them
    # within about 4 mm (two independent samplings of a rough slope, 1 cm noise); one on
    # a tenth of them is up to √10 ≈ 3 times less certain in its random part, and 1 cm is
    # a third of the motion's smallest component (3 cm), so a fit missing the motion fails
    corners = CORNER + np.array([[0.0, 0.0, 0.0], [SIDE, 0.0, 10.0], [SIDE, SIDE, 0.0]])
    for fit in (whole.fit, tiled.fit):
        back = apply_transform(fit.matrix, apply_transform(TRUTH, corners))
        assert np.abs(back - corners).max() < 0.01


def test_the_patches_are_spread_over_the_whole_survey(patched):
    """The driving points of the patches span the slope: their bounding box covers most
    of it in both directions, and they are far fewer than the compared points."""
    _, tiled, _, driving = patched
    assert len(driving) < COUNT / 3
    span = (driving[:, :2].max(axis=0) - driving[:, :2].min(axis=0)) / SIDE
    assert np.all(span > 0.9), span


def test_the_patches_around_a_point_and_the_lines_kept_against_brute_force():
    """Each point is counted for exactly the patches whose square grown by the reach holds
    it; the rows (columns) kept never touch and run from the first to the last."""
    from slopechange.workflow.tiled_registration import PatchGrid, spread_lines

    rng = np.random.default_rng(3)
    grid = PatchGrid.over(rng.uniform(0.0, 50.0, (200, 2)), 4.0)
    xy = rng.uniform(-2.0, 52.0, (3000, 2))
    found = grid.around(xy, 1.5)
    expected = []
    for index in range(grid.columns * grid.rows):
        lo = np.asarray(grid.origin) + grid.side * np.array(
            [index % grid.columns, index // grid.columns]
        )
        inside = np.all((xy >= lo - 1.5) & (xy < lo + grid.side + 1.5), axis=1)
        expected += [index] * int(inside.sum())
    np.testing.assert_array_equal(np.sort(found), np.sort(expected))
    for count in range(1, 30):
        for stride in range(2, 12):
            kept = np.flatnonzero(spread_lines(count, stride))
            assert len(kept) == -(-count // stride) and np.all(np.diff(kept) >= 2)
            if len(kept) > 1:
                assert kept[0] == 0 and kept[-1] == count - 1
