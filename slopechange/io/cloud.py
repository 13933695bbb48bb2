"""The point cloud of one survey as the I/O package reads and writes it, and its error."""

from __future__ import annotations

import contextlib
import datetime
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from ..errors import InputError
from ..i18n import tr

if TYPE_CHECKING:  # laspy is only needed once a file is read: the plugin loads without it
    import laspy

#: points read or written per step (the progress and cancel granularity)
CHUNK_POINTS = 1_000_000


class PointCloudError(InputError):
    """A point cloud cannot be read or written; the message says why and what to do."""


@dataclass
class PointCloud:
    """Points of one survey: coordinates, other dimensions, CRS and Slope Change metadata."""

    xyz: np.ndarray  # (n, 3) float64, C-contiguous, file units
    attributes: dict[str, np.ndarray]  # every other input dimension, by name
    crs_wkt: str | None  # from the LAS WKT VLR or GeoTIFF keys, None if absent
    metadata: dict  # JSON stored by an earlier Slope Change run, {} if none
    source: str  # path it was read from
    _header: laspy.LasHeader | None = field(default=None, repr=False)  # LAS input only

    @property
    def n(self) -> int:
        """Number of points."""
        return len(self.xyz)


def survey_date(cloud: PointCloud) -> datetime.date | None:
    """The creation date in the LAS header (the survey date), None if not set or text."""
    return cloud._header.creation_date if cloud._header is not None else None


@contextlib.contextmanager
def plain_write_errors(path: str):
    """Turn a failure to write ``path`` (a full disk, a file-size limit, a compressor error)
    into a :class:`PointCloudError` a user understands."""
    import laspy  # here only: the plugin loads without laspy

    try:
        yield
    except (OSError, RuntimeError, laspy.LaspyException) as error:  # LazrsError: RuntimeError
        reason = error.strerror if isinstance(error, OSError) and error.strerror else error
        raise PointCloudError(
            tr(
                "Could not write {path} ({reason}): the disk is probably full, or the file is "
                "larger than this folder allows. Free some space or choose another folder."
            ).format(path=path, reason=reason)
        ) from error


def _opaque(records: np.ndarray) -> np.ndarray:
    """``records`` as one opaque item per point (numpy copies those much faster)."""
    size = records.dtype.itemsize * (records.shape[1] if records.ndim > 1 else 1)
    raw = np.ascontiguousarray(records).view(np.uint8).reshape(len(records), size)
    return raw.view(np.dtype((np.void, size)))[:, 0]


def take_rows(records: np.ndarray, points: np.ndarray) -> np.ndarray:
    """``records[points]`` (raw point records, or rows of a 2-D array), taken as opaque
    items (ten times faster for LAS records)."""
    taken = _opaque(records)[points]
    return taken.view(records.dtype).reshape(len(taken), *records.shape[1:])
