"""The I/O package's public API (a stub re-exporting the old modules until the split lands)."""

from ..atomic import (
    OutputTransaction,
    atomic_destination,
    current_transaction,
    is_temporary,
    output_extension,
    remove_stale_temporaries,
)
from ..pointcloud_io import (
    PointCloud,
    PointCloudError,
    file_survey_date,
    is_geographic,
    output_format,
    read_point_cloud,
    survey_date,
    vertical_unit_factor,
    write_point_cloud,
)

#: file endings read as point clouds without any QGIS provider
INPUT_FILE_ENDINGS = (".las", ".laz", ".txt", ".csv", ".xyz", ".asc", ".pts", ".json", ".vpc")

__all__ = [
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
