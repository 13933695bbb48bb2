"""Fixtures of the engine tests: the real clouds they compare with independent results."""

import os

import pytest

TESTS = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
#: small golden files committed with the tests (tests/data/README.md names their sources)
GOLDEN = os.path.join(TESTS, "data")
#: the larger shared data folder, beside the repository when it is there
SHARED = os.path.join(os.path.dirname(os.path.dirname(TESTS)), "shared", "data")

#: data set -> (path under tests/data or None, path under the shared data folder)
REAL_DATA = {
    "autzen": ("autzen_bmx_2010_2023", "pdal_autzen_bmx_2010_2023"),
    "mountain": (
        "hexbin_crop_mountain_als/hexbin-crop.laz",
        "pdal_hexbin_crop_mountain_als/hexbin-crop.las",
    ),
    # 3.4 MB, too large to commit: only in the shared data folder
    "outcrop": (None, "cloudcompare_qcompass_rock_outcrop/example_data.laz"),
}


@pytest.fixture(scope="session")
def real_data():
    """``real_data(name)``: the path of a data set of :data:`REAL_DATA`, the committed golden
    copy first. Missing, the test is skipped, or FAILS when ``CI`` is set (in CI every
    real-data test must run)."""

    def locate(name):
        golden, shared = REAL_DATA[name]
        for path in (golden and os.path.join(GOLDEN, golden), os.path.join(SHARED, shared)):
            if path and os.path.exists(path):
                return path
        message = f"the real data set {name!r} is neither in {GOLDEN} nor in {SHARED}"
        if os.environ.get("CI"):
            pytest.fail(message)
        pytest.skip(message)

    return locate
