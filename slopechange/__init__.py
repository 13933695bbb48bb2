"""Slope Change: change detection on repeat point-cloud surveys of unstable slopes.

The QGIS-free core of the Slope Change QGIS plugin, usable on its own (a script, a
notebook, a Dask worker). The method follows the PhD thesis "Semi-automatic analysis of
landslide spatio-temporal evolution" (University of Florence), chapter 4.

Packages: ``slopechange.engine`` (numpy/numba kernels on arrays), ``slopechange.io``
(point clouds in and out), ``slopechange.workflow`` (the method's steps with typed
settings). Importing this package loads neither numba nor laspy.
"""

__version__ = "0.1.0"
