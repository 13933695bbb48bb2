"""Slope Change: a QGIS Processing provider for point-cloud change detection on unstable slopes.

The method itself is the QGIS-free package ``slopechange`` inside this folder (also
installable with pip); the plugin puts this folder first on Python's path so that the core
is imported under its own name, ``slopechange``, the name a Dask worker resolves too.
"""

import os
import sys

_HERE = os.path.dirname(os.path.abspath(__file__))
if _HERE not in sys.path:
    sys.path.insert(0, _HERE)


def classFactory(iface):
    """Return the plugin object QGIS loads; nothing heavy is imported here."""
    from .slope_change_provider.plugin import SlopeChangePlugin

    return SlopeChangePlugin(iface)
