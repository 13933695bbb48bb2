"""Where the tests find the plugin, its sample data and the shared real clouds."""

import os

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BUILD = os.path.join(REPO, "build")
PLUGIN_NAME = "slope_change"
SHARED_DATA = os.path.join(os.path.dirname(REPO), "shared", "data")
SAMPLE = os.path.join(REPO, "resources", "sample")
