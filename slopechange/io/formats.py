"""The point cloud formats in ONE table, and the reading and writing through it.

Each format names its file endings, the function that reads it and the one that writes it
(None: read only). The accepted input endings (:data:`INPUT_FILE_ENDINGS`), the output format
of a path (:func:`output_format`) and the dispatch of :func:`read_point_cloud` and
:func:`write_point_cloud` all come from this table, nowhere else.

The readers and writers are named, not imported: they need laspy, and the plugin must load
(and show the install command) without it. They are imported at the first read or write.
"""

from __future__ import annotations

import datetime
import importlib
import importlib.util
import os
from dataclasses import dataclass
from typing import Callable

import numpy as np

from ..engine.progress import Progress
from ..i18n import tr
from .atomic import atomic_destination
from .cloud import PointCloud, PointCloudError, plain_write_errors
from .crs import stored_wkt


@dataclass(frozen=True)
class Format:
    """A point cloud format: its file endings (lower case, the longest first where one ends
    another) and its reader and writer, as ``module:function`` of this package."""

    name: str
    endings: tuple[str, ...]
    reader: str
    writer: str | None = None
    compressed: bool = False  # written through the LAZ compressor lazrs
    noun: str | None = None  # for messages: "a text file (.txt, .csv, ...)"
    atomic: bool = False  # the writer itself makes the output appear whole (several files)

    def read(self) -> Callable[[str, Progress | None], PointCloud]:
        """The function ``(path, progress) -> PointCloud`` that reads this format."""
        return _function(self.reader)

    def write(self) -> Callable[..., None]:
        """The function ``(path, kind, cloud, new_attributes, metadata, crs_wkt, progress)``
        that writes this format (``kind`` is :attr:`name`)."""
        return _function(self.writer)

    def describe(self) -> str:
        """The endings for a message: ``.las`` or ``a text file (.txt, .csv)``."""
        endings = ", ".join(self.endings)
        return f"a {self.noun} ({endings})" if self.noun else endings


#: every format Slope Change reads, in the order endings are tried (``.copc.laz`` before
#: ``.laz``)
FORMATS = (
    Format("copc", (".copc.laz",), "las:read_las", "las:write_las", compressed=True),
    Format("las", (".las",), "las:read_las", "las:write_las"),
    Format("laz", (".laz",), "las:read_las", "las:write_las", compressed=True),
    Format(
        "text",
        (".txt", ".csv", ".xyz", ".asc"),
        "text:read_text",
        "text:write_text",
        noun="text file",
    ),
    Format("ept", (".json",), "collections:read_collection"),  # ept.json
    Format(
        "vpc",
        (".vpc",),
        "collections:read_collection",
        "tiled_output:write_vpc",
        compressed=True,
        noun="virtual point cloud of COPC tiles",
        atomic=True,
    ),
)

#: the file endings read as point clouds without any QGIS provider
INPUT_FILE_ENDINGS = tuple(ending for kind in FORMATS for ending in kind.endings)


def _function(name: str) -> Callable:
    """The function ``module:function`` of this package, its module imported now."""
    module, function = name.split(":")
    return getattr(importlib.import_module(f".{module}", __package__), function)


def file_format(path: str) -> Format | None:
    """The format of ``path`` by its ending (any case), None when no format has it."""
    name = os.path.basename(path).lower()
    return next((kind for kind in FORMATS if name.endswith(kind.endings)), None)


def output_format(path: str) -> str:
    """The format written for ``path`` by its extension: "copc", "las", "laz", "text" or
    "vpc"."""
    return _output(path).name


def _output(path: str) -> Format:
    """The format written for ``path``; a :class:`PointCloudError` when none is."""
    kind = file_format(path)
    if kind is None or kind.writer is None:
        raise _unknown_extension(path)
    return kind


def _unknown_extension(path: str) -> PointCloudError:
    """The error for a path whose ending no written format has: it names those endings."""
    writable = [kind.describe() for kind in FORMATS if kind.writer is not None]
    return PointCloudError(
        tr("'{name}' has an unknown point cloud extension. Use {formats} or {last}.").format(
            name=os.path.basename(path), formats=", ".join(writable[:-1]), last=writable[-1]
        )
    )


def read_point_cloud(path: str, progress: Progress | None = None) -> PointCloud:
    """Read a LAS/LAZ/COPC or ASCII text point cloud completely into memory; also an
    Entwine Point Tile (``ept.json``, LAZ data) or a virtual point cloud (``.vpc``): the
    point cloud layers that QGIS opens without PDAL."""
    if not os.path.isfile(path):
        raise PointCloudError(
            tr("The point cloud file '{path}' does not exist. Check the path.").format(path=path)
        )
    kind = file_format(path)
    if kind is None:
        raise _unknown_extension(path)
    cloud = kind.read()(path, progress)
    if cloud.n == 0:
        raise PointCloudError(tr("The point cloud '{path}' contains no points.").format(path=path))
    return cloud


def file_survey_date(path: str) -> datetime.date | None:
    """The survey date in the header of the LAS/LAZ/COPC file ``path``, read without its
    points; None for other files or when the header has none."""
    kind = file_format(path)
    if kind is None or kind.reader != "las:read_las":
        return None
    return _function("las:header_survey_date")(path)


def write_point_cloud(
    path: str,
    cloud: PointCloud,
    new_attributes: dict[str, np.ndarray],
    metadata: dict | None = None,
    crs_wkt: str | None = None,
    progress: Progress | None = None,
) -> None:
    """Write ``cloud`` with ``new_attributes`` added to ``path`` (format by extension).

    Every input dimension is kept; a new attribute replaces an input dimension of the
    same name. ``metadata`` (default: the cloud's) is stored as JSON and ``crs_wkt``
    (default: the cloud's CRS) as WKT. The file appears only when complete.
    """

    kind = _output(path)
    _check_output(path, kind, cloud, new_attributes)
    metadata = cloud.metadata if metadata is None else metadata
    crs_wkt = stored_wkt(crs_wkt, cloud.crs_wkt)
    progress = progress or Progress()
    write = kind.write()
    with plain_write_errors(path):
        if kind.atomic:
            write(path, kind.name, cloud, new_attributes, metadata, crs_wkt, progress)
            return
        with atomic_destination(path) as temporary:
            write(temporary, kind.name, cloud, new_attributes, metadata, crs_wkt, progress)


def _check_output(
    path: str, kind: Format, cloud: PointCloud, new_attributes: dict[str, np.ndarray]
) -> None:
    """Refuse before any work: the input as output, attributes of the wrong length, a LAZ
    output without lazrs."""
    if os.path.abspath(path) == os.path.abspath(cloud.source) or (
        os.path.exists(path)
        and os.path.exists(cloud.source)
        and os.path.samefile(path, cloud.source)
    ):
        raise PointCloudError(
            tr(
                "The output '{path}' is the input point cloud. Choose another output file; the "
                "input is never overwritten."
            ).format(path=path)
        )
    for name, values in new_attributes.items():
        if values.shape != (cloud.n,):
            raise PointCloudError(
                tr("Attribute '{name}' has {shape} values for {count} points.").format(
                    name=name, shape=values.shape, count=cloud.n
                )
            )
    if kind.compressed and importlib.util.find_spec("lazrs") is None:
        raise PointCloudError(
            tr(
                "Writing '{name}' needs the LAZ compressor lazrs. Install it with: pip install "
                "lazrs"
            ).format(name=os.path.basename(path))
        )
