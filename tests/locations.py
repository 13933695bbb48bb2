"""Where the tests find the plugin, its sample data and the shared real clouds.

A module of its own, not ``conftest.py``: each test folder may have its ``conftest.py``, and
pytest imports all of them under the one name ``conftest``, so ``from conftest import ...``
would find whichever was imported last.
"""

import os

import pytest

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BUILD = os.path.join(REPO, "build")
PLUGIN_NAME = "slope_change"
SHARED_DATA = os.path.join(os.path.dirname(REPO), "shared", "data")
SAMPLE = os.path.join(REPO, "resources", "sample")

#: for tests on the real clouds of ../shared/data (beside the repository in CI)
needs_shared_data = pytest.mark.skipif(
    not os.path.isdir(SHARED_DATA), reason="the shared data folder is not beside the repository"
)
