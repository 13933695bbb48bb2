"""Reading and writing point clouds (LAS/LAZ 1.2–1.4, COPC, EPT, VPC, ASCII text) and the
atomic writing of every output of a run, free of QGIS. This is the package's public API;
importing it needs no laspy (the plugin loads without it and says what to install).

* ``formats``: the one table of formats; :func:`read_point_cloud`, :func:`write_point_cloud`,
  :func:`output_format`, :data:`INPUT_FILE_ENDINGS`.
* ``cloud``: :class:`PointCloud` and :class:`PointCloudError` (an ``errors.InputError``).
* ``las``, ``copc``, ``collections`` (EPT/VPC), ``text``: one module per kind of file.
* ``crs``: WKT units and kinds; ``atomic``: temporary names and the run's output transaction.
* ``regions``: reading a cloud box by box (import ``io.regions`` itself: it needs laspy).
"""

from .atomic import (
    OutputTransaction,
    atomic_destination,
    current_transaction,
    is_temporary,
    output_extension,
    remove_stale_temporaries,
)
from .cloud import CHUNK_POINTS, PointCloud, PointCloudError, survey_date
from .crs import is_geographic, vertical_unit_factor
from .formats import (
    FORMATS,
    INPUT_FILE_ENDINGS,
    file_survey_date,
    output_format,
    read_point_cloud,
    write_point_cloud,
)

__all__ = [
    "CHUNK_POINTS",
    "FORMATS",
    "INPUT_FILE_ENDINGS",
    "OutputTransaction",
    "PointCloud",
    "PointCloudError",
    "atomic_destination",
    "current_transaction",
    "file_survey_date",
    "is_geographic",
    "is_temporary",
    "output_extension",
    "output_format",
    "read_point_cloud",
    "remove_stale_temporaries",
    "survey_date",
    "vertical_unit_factor",
    "write_point_cloud",
]
