"""Builders shared by the I/O tests, as fixtures: a textured slope cloud, results of every
type a run adds, and small read/write chunks (to test progress and cancel on few points)."""

import pytest
from io_checks import ORIGIN, UTM42
from io_checks import computed_results as _computed_results
from io_checks import textured_slope as _textured_slope

from slopechange.io import las, text


@pytest.fixture(scope="session")
def textured_slope():
    """``textured_slope(n, seed=0, las_header=True)`` -> a :class:`PointCloud` of a slope."""
    return _textured_slope


@pytest.fixture(scope="session")
def computed_results():
    """``computed_results(n, seed=1)`` -> results of every dtype, keyed by name."""
    return _computed_results


@pytest.fixture
def chunk_points(monkeypatch):
    """``chunk_points(n)``: the LAS and text readers and writers work ``n`` points at a time
    (for this test only)."""

    def set_chunk(n):
        for module in (las, text):
            monkeypatch.setattr(module, "CHUNK_POINTS", n)

    return set_chunk


@pytest.fixture(scope="session")
def utm42():
    """The WKT1 of WGS 84 / UTM zone 42N, the CRS of :func:`textured_slope`."""
    return UTM42


@pytest.fixture(scope="session")
def slope_origin():
    """The corner (file units) of the points of :func:`textured_slope`."""
    return ORIGIN.copy()
