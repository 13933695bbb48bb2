"""A survey: one cloud with its CRS, its conversion to metres, its date and its label.

The conversion to metres lives here, once: the method measures in metres, whatever units
the cloud's coordinates are in (a compound CRS with heights in feet is converted, never
mixed), and results go back to the file's units only where they are drawn.
"""

from __future__ import annotations

import datetime
from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError
from ..i18n import tr
from ..io import PointCloud, read_point_cloud, vertical_unit_factor
from .log import Log


@dataclass(frozen=True)
class Crs:
    """A coordinate reference system as the workflow needs it: ``wkt`` (written into the
    outputs), ``name`` (an authority code or description, for messages), ``geographic``
    (coordinates in degrees) and ``source_wkt``, the WKT as given (file or parameter), from
    which the units are read."""

    wkt: str
    name: str
    geographic: bool
    source_wkt: str


@dataclass
class Survey:
    """``cloud`` in the CRS ``crs`` (None: unknown, coordinates taken as metres); ``factors``
    multiply (x, y, z) in file units into metres."""

    cloud: PointCloud
    crs: Crs | None
    factors: tuple[float, float, float] = (1.0, 1.0, 1.0)
    label: str = "input"
    date: datetime.date | None = None
    _metres: np.ndarray | None = field(default=None, repr=False)

    @property
    def is_metric(self) -> bool:
        return self.factors == (1.0, 1.0, 1.0)

    @property
    def crs_wkt(self) -> str | None:
        """The CRS as WKT for the outputs, None when unknown."""
        return None if self.crs is None else self.crs.wkt

    @property
    def xyz_metres(self) -> np.ndarray:
        """The cloud's coordinates in metres, converted once (the cloud's own array when it
        is already metric)."""
        if self._metres is None:
            self._metres = self.to_metres(self.cloud.xyz)
        return self._metres

    def to_metres(self, xyz: np.ndarray) -> np.ndarray:
        """``xyz`` (n, 3) in file units as metres (the same array when already metric)."""
        return xyz if self.is_metric else xyz * self.factors

    def position_in_metres(self, position) -> np.ndarray | None:
        """A position (x, y, z) in the file's units, such as a sensor's, as metres like the
        coordinates; None stays None."""
        if position is None:
            return None
        return self.to_metres(np.asarray([position], dtype=float))[0]

    def to_file_units(self, xyz_metres: np.ndarray) -> np.ndarray:
        """The inverse of :meth:`to_metres`."""
        return xyz_metres if self.is_metric else xyz_metres / self.factors


def make_survey(cloud: PointCloud, crs: Crs | None, label: str, log: Log) -> Survey:
    """The survey of ``cloud`` in ``crs``; a geographic CRS (degrees) is refused, a cloud
    without CRS is taken in metres (with a warning), as is a metadata record ignored."""
    ignored = getattr(cloud.metadata, "warning", None)
    if ignored:
        log.warning(ignored)
    if crs is None:
        log.warning(
            tr(
                "The {label} cloud has no coordinate reference system; its coordinates are "
                "taken as metres. Set the CRS parameter to give it one."
            ).format(label=label)
        )
        return Survey(cloud, None, label=label)
    if crs.geographic:
        raise InputError(
            tr(
                "The {label} cloud is in a geographic CRS ({crs}), with coordinates in degrees. "
                "The method measures distances in metres: reproject the cloud to a projected "
                "CRS (e.g. UTM) first, or set the CRS parameter if the file's CRS is wrong."
            ).format(label=label, crs=crs.name)
        )
    horizontal, vertical = vertical_unit_factor(crs.source_wkt)
    survey = Survey(cloud, crs, (horizontal, horizontal, vertical), label)
    if not survey.is_metric:
        log.info(
            tr(
                "The {label} cloud's CRS ({crs}) has x/y in units of {horizontal:g} m and "
                "heights in units of {vertical:g} m: coordinates are converted to metres for "
                "the computation; all lengths, distances and areas in the results are in metres."
            ).format(label=label, crs=crs.name, horizontal=horizontal, vertical=vertical)
        )
    return survey


def open_survey(path, crs_of, label: str, log: Log, progress=None) -> Survey:
    """The survey in the file ``path``; ``crs_of(cloud)`` gives its :class:`Crs` (the CRS
    parameter's or the file's, None when unknown)."""
    cloud = read_point_cloud(path, progress)
    return make_survey(cloud, crs_of(cloud), label, log)


def check_same_crs(reference: Survey, compared: Survey) -> None:
    """Refuse two surveys in different CRSs: distances across them would be meaningless."""
    first, second = reference.crs, compared.crs
    if first is None or second is None or first.wkt == second.wkt or first.name == second.name:
        return  # one CRS unknown, or one CRS (the same authority code written twice)
    raise InputError(
        tr(
            "The reference cloud is in {first} but the compared cloud is in {second}. Reproject "
            "one of them so that both use the same CRS (e.g. with PDAL or CloudCompare), or set "
            "the CRS parameter if a file's CRS is wrong."
        ).format(first=first.name, second=second.name)
    )
