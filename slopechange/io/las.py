"""LAS/LAZ 1.2–1.4 and COPC files through laspy (LAZ through lazrs), free of QGIS.

Coordinates are kept in file units (scale and offset applied). Writing keeps every input
dimension, adds the results as LAS extra-bytes dimensions (float NaN = no-data, with the
real value ranges), stores the coordinate reference system as a WKT VLR and the run's
metadata as a JSON VLR (user id ``SlopeChange``, record 1).
"""

from __future__ import annotations

import datetime
import json
import os
import struct
import warnings

import laspy
import numpy as np

from ..engine.progress import Progress
from ..i18n import tr
from .cloud import CHUNK_POINTS, PointCloud, PointCloudError

METADATA_USER_ID = "SlopeChange"
METADATA_RECORD_ID = 1
_PROJECTION_USER_IDS = ("LASF_Projection", "liblas")
_DROPPED_VLRS = ("LasZipVlr", "ExtraBytesVlr", "CopcInfoVlr", "CopcHierarchyVlr")
# point format written for COPC (point formats 6-8 only) by input point format
_COPC_POINT_FORMAT = {0: 6, 1: 6, 2: 7, 3: 7, 4: 6, 5: 7, 6: 6, 7: 7, 8: 8, 9: 6, 10: 8}
_SCAN_ANGLE_STEP = 0.006  # degrees per unit of the LAS 1.4 scan_angle
_RANGE_BITS = (
    laspy.vlrs.known.ExtraBytesStruct.MIN_BIT_MASK | laspy.vlrs.known.ExtraBytesStruct.MAX_BIT_MASK
)
_VLR_HEADER = struct.Struct("<H16sHH32s")

# ----------------------------------------------------------------------------- reading


def read_las(path: str, progress: Progress | None) -> PointCloud:
    """The points of the LAS/LAZ/COPC file ``path`` (LAZ needs lazrs), every dimension kept."""
    try:
        reader = laspy.open(path)
    except (laspy.LaspyException, OSError, ValueError) as error:
        raise PointCloudError(
            tr(
                "'{path}' is not a readable LAS/LAZ file ({error}). The file may be damaged or "
                "not a point cloud; try opening it in CloudCompare or re-exporting it."
            ).format(path=path, error=error)
        ) from error
    with reader:
        header = reader.header
        if header.are_points_compressed and not laspy.LazBackend.detect_available():
            raise PointCloudError(
                tr(
                    "'{path}' is compressed (LAZ), but no LAZ decompressor is installed. "
                    "Install one with: pip install lazrs"
                ).format(path=path)
            )
        n = header.point_count
        xyz = np.empty((n, 3), dtype=np.float64)
        attributes: dict[str, np.ndarray] = {}
        done = 0
        try:
            for chunk in reader.chunk_iterator(CHUNK_POINTS):
                stop = done + len(chunk)
                for axis, name in enumerate("xyz"):
                    xyz[done:stop, axis] = chunk[name]
                for name in chunk.point_format.dimension_names:
                    if name in ("X", "Y", "Z"):
                        continue
                    values = chunk[name]
                    if name not in attributes:
                        attributes[name] = np.empty((n, *values.shape[1:]), values.dtype)
                    attributes[name][done:stop] = values
                done = stop
                if progress is not None:
                    progress.step(done / n)
        except (laspy.LaspyException, OSError, ValueError, RuntimeError) as error:
            raise PointCloudError(
                tr(
                    "'{path}' could not be read completely ({error}). The file is probably "
                    "truncated or damaged; copy or export it again."
                ).format(path=path, error=error)
            ) from error
    if done != n:
        raise PointCloudError(
            tr(
                "'{path}' announces {count} points but holds {found}. The file is probably "
                "truncated; copy or export it again."
            ).format(path=path, count=n, found=done)
        )
    metadata = header_metadata(header, path)
    return PointCloud(xyz, attributes, header_crs_wkt(header), metadata, path, header)


def _all_vlrs(header: laspy.LasHeader) -> list:
    """The VLRs and the extended VLRs of ``header``."""
    return list(header.vlrs) + list(header.evlrs or [])


def header_crs_wkt(header: laspy.LasHeader) -> str | None:
    """The CRS of a LAS header as WKT: its WKT VLR, else its GeoTIFF keys; None if absent."""
    for vlr in _all_vlrs(header):
        if isinstance(vlr, laspy.vlrs.known.WktCoordinateSystemVlr) and vlr.string.strip("\0 "):
            return vlr.string.strip("\0 ")
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            crs = header.parse_crs()
    except (ImportError, RuntimeError, ValueError, laspy.LaspyException):  # no pyproj or PROJ db
        return None
    return crs.to_wkt() if crs is not None else None


class IgnoredMetadata(dict):
    """No Slope Change metadata (an empty dict) because the record found could not be read;
    ``warning`` says so, for the survey's log (see ``workflow.make_survey``)."""

    def __init__(self, warning: str):
        super().__init__()
        self.warning = warning


def header_metadata(header: laspy.LasHeader, path: str) -> dict:
    """The Slope Change metadata (JSON VLR) of the header of ``path``, {} if it has none; a
    record that is not a JSON object is ignored (an :class:`IgnoredMetadata`): the points are
    fine, only what an earlier run noted is lost."""
    for vlr in _all_vlrs(header):
        if vlr.user_id == METADATA_USER_ID and vlr.record_id == METADATA_RECORD_ID:
            try:
                metadata = json.loads(bytes(vlr.record_data).decode("utf-8"))
            except (UnicodeDecodeError, json.JSONDecodeError):
                metadata = None
            if not isinstance(metadata, dict):
                return IgnoredMetadata(
                    tr(
                        "'{path}' has a Slope Change metadata record that is not a JSON object "
                        "(another program changed it): the record is ignored and the cloud is "
                        "read as one without Slope Change metadata."
                    ).format(path=path)
                )
            return metadata
    return {}


def header_survey_date(path: str) -> datetime.date | None:
    """The survey date (creation date) in the header of the LAS/LAZ/COPC file ``path``, read
    without its points; None when the header has none."""
    try:
        with laspy.open(path) as reader:
            return reader.header.creation_date
    except (laspy.LaspyException, OSError, ValueError) as error:
        raise PointCloudError(
            tr("'{path}' is not a readable LAS/LAZ file ({error}).").format(path=path, error=error)
        ) from error


def write_las(path, kind, cloud, new_attributes, metadata, crs_wkt, progress):
    """Write the LAS, LAZ or COPC (``kind`` "las", "laz", "copc") file of
    :func:`~.formats.write_point_cloud` at ``path``."""
    header, columns = _las_layout(cloud, new_attributes, kind, metadata, crs_wkt)
    ranges = _ExtraBytesRanges(header)

    def records(index: np.ndarray | slice) -> laspy.ScaleAwarePointRecord:
        record = _point_records(header, columns, cloud.xyz, index)
        ranges.grow(record)
        return record

    if kind == "copc":
        from . import copc  # needs lazrs, checked by write_point_cloud

        copc.write_copc(path, header, cloud.xyz, records, progress)
        return
    with laspy.open(path, mode="w", header=header, do_compress=kind == "laz") as out:
        for start in range(0, cloud.n, CHUNK_POINTS):
            out.write_points(records(slice(start, start + CHUNK_POINTS)))
            progress.step(min(start + CHUNK_POINTS, cloud.n) / cloud.n)
    ranges.rewrite(path)  # laspy's writer fills its own ranges, wrong for NaN no-data


def _las_layout(
    cloud: PointCloud,
    new_attributes: dict[str, np.ndarray],
    kind: str,
    metadata: dict,
    crs_wkt: str | None,
) -> tuple[laspy.LasHeader, dict[str, np.ndarray]]:
    """The output header and the values of every output dimension but X, Y, Z."""
    source = cloud._header
    point_format = source.point_format.id if source is not None else 6
    version = str(source.version) if source is not None else "1.4"
    if kind == "copc":
        point_format, version = _COPC_POINT_FORMAT[point_format], "1.4"
    header = laspy.LasHeader(version=version, point_format=point_format)
    columns = _output_columns(cloud, new_attributes, header)
    header.add_extra_dims(_extra_dimensions(columns, new_attributes, source, header))
    if source is not None:
        header.scales, header.offsets = source.scales, source.offsets
        header.creation_date = source.creation_date
        header.file_source_id, header.uuid = source.file_source_id, source.uuid
        kept = [
            v
            for v in source.vlrs
            if type(v).__name__ not in _DROPPED_VLRS
            and not (v.user_id == METADATA_USER_ID and v.record_id == METADATA_RECORD_ID)
            and not (crs_wkt and v.user_id in _PROJECTION_USER_IDS)
        ]
        header.vlrs.extend(kept)
    else:
        header.scales, header.offsets = text_scales_offsets(cloud.xyz)
    if crs_wkt:
        header.vlrs.append(laspy.vlrs.known.WktCoordinateSystemVlr(crs_wkt))
    # LAS 1.4 point formats 6-10 must flag WKT even without a CRS
    header.global_encoding.wkt = version == "1.4" and (bool(crs_wkt) or point_format >= 6)
    if metadata:
        payload = json.dumps(metadata).encode("utf-8")
        if len(payload) > 65535:
            raise PointCloudError(tr("The run metadata is larger than a LAS VLR can hold (64 KB)."))
        header.vlrs.append(
            laspy.VLR(METADATA_USER_ID, METADATA_RECORD_ID, "Slope Change metadata", payload)
        )
    header.generating_software = "Slope Change (QGIS)"
    return header, columns


def _output_columns(
    cloud: PointCloud, new_attributes: dict[str, np.ndarray], header: laspy.LasHeader
) -> dict[str, np.ndarray]:
    """The values of every output dimension but X, Y, Z, in the point format of ``header``:
    the input's dimensions, then the new ones (replacing a dimension of the same name)."""
    source = cloud._header
    standard = set(header.point_format.dimension_names)
    columns = {**cloud.attributes, **new_attributes}
    if source is None:  # text: each point is the first of one return (LAS needs 1-15)
        for name in ("return_number", "number_of_returns"):
            columns.setdefault(name, np.ones(cloud.n, np.uint8))
    if "scan_angle" in standard and "scan_angle_rank" in columns and "scan_angle" not in columns:
        columns["scan_angle"] = np.round(columns["scan_angle_rank"] / _SCAN_ANGLE_STEP)
    if source is not None:  # standard dimensions the output point format lacks are dropped
        lost = set(source.point_format.dimension_names) - standard
        lost -= set(source.point_format.extra_dimension_names)
        columns = {k: v for k, v in columns.items() if k not in lost or k in new_attributes}
    return columns


def _extra_dimensions(
    columns: dict[str, np.ndarray],
    new_attributes: dict[str, np.ndarray],
    source: laspy.LasHeader | None,
    header: laspy.LasHeader,
) -> list[laspy.ExtraBytesParams]:
    """The extra-bytes dimensions of the output: the input's as they were, the new ones in
    their dtype."""
    standard = set(header.point_format.dimension_names)
    inherited = (
        {d.name: d for d in source.point_format.extra_dimensions} if source is not None else {}
    )
    extra = []
    for name, values in columns.items():
        dim = inherited.get(name) if name not in new_attributes else None
        if name in standard:
            continue
        if dim is None:
            extra.append(_extra_bytes(name, values, "Slope Change result"))
        else:  # laspy does not read the no-data field back: floats get NaN again
            no_data = _nan_no_data(dim.dtype) if dim.scales is None else None
            extra.append(
                laspy.ExtraBytesParams(
                    name, dim.dtype, dim.description, dim.offsets, dim.scales, no_data
                )
            )
    return extra


class _ExtraBytesRanges:
    """The real minimum and maximum of each extra-bytes dimension over the points written
    (NaN no-data ignored), kept up to date in the header's descriptors; a dimension with
    no value yet declares no range."""

    def __init__(self, header: laspy.LasHeader):
        vlrs = header.vlrs.get("ExtraBytesVlr")
        self.vlr = vlrs[0] if vlrs else None
        self.low: dict[str, np.ndarray] = {}
        self.high: dict[str, np.ndarray] = {}
        for descriptor in self.vlr.extra_bytes_structs if self.vlr else []:
            descriptor.options &= ~_RANGE_BITS

    def grow(self, record: laspy.ScaleAwarePointRecord) -> None:
        """Widen the ranges to the values (as stored) of ``record``."""
        self.include(*self.ranges_of(record))

    def ranges_of(self, record: laspy.ScaleAwarePointRecord) -> tuple[dict, dict]:
        """The minimum and maximum (NaN where no value) of each extra-bytes dimension of
        ``record`` (as stored), by name: what :meth:`include` takes."""
        low, high = {}, {}
        if self.vlr is None or not len(record):
            return low, high
        for descriptor in self.vlr.extra_bytes_structs:
            name = descriptor.format_name()
            raw = np.asarray(record.array[name]).reshape(len(record), -1)
            wide = {"f": np.float64, "i": np.int64, "u": np.uint64}[raw.dtype.kind]
            low[name] = np.fmin.reduce(raw, axis=0).astype(wide)  # fmin and fmax skip NaN
            high[name] = np.fmax.reduce(raw, axis=0).astype(wide)
        return low, high

    def include(self, low: dict, high: dict) -> None:
        """Widen the ranges to the minima ``low`` and maxima ``high`` (from
        :meth:`ranges_of`, e.g. of a tile encoded elsewhere)."""
        if self.vlr is None:
            return
        for descriptor in self.vlr.extra_bytes_structs:
            name = descriptor.format_name()
            if name not in low:
                continue
            lows, highs = low[name], high[name]
            if name in self.low:
                lows, highs = np.fmin(lows, self.low[name]), np.fmax(highs, self.high[name])
            self.low[name], self.high[name] = lows, highs
            if np.isnan(lows.astype(np.float64)).any():  # an element without any value yet
                continue
            count, wide = len(lows), lows.dtype
            np.frombuffer(descriptor._min, dtype=wide)[:count] = lows
            np.frombuffer(descriptor._max, dtype=wide)[:count] = highs
            descriptor.options |= _RANGE_BITS

    def rewrite(self, path: str) -> None:
        """Write the descriptors over those of the LAS/LAZ file ``path`` (same size)."""
        if self.vlr is None:
            return
        data = self.vlr.record_data_bytes()
        with open(path, "r+b") as stream:
            head = stream.read(104)
            (header_size,) = struct.unpack_from("<H", head, 94)
            (count,) = struct.unpack_from("<I", head, 100)
            stream.seek(header_size)
            for _ in range(count):
                _, user, record_id, length, _ = _VLR_HEADER.unpack(stream.read(_VLR_HEADER.size))
                if user.rstrip(b"\0") == b"LASF_Spec" and record_id == 4 and length == len(data):
                    stream.write(data)
                    return
                stream.seek(length, os.SEEK_CUR)
        raise RuntimeError("the extra-bytes descriptors were not found again in the file")


def _extra_bytes(name: str, values: np.ndarray, description: str) -> laspy.ExtraBytesParams:
    """Extra-bytes dimension for ``values`` in their dtype; floats get NaN as no-data."""
    dtype = np.dtype(np.uint8) if values.dtype == np.bool_ else values.dtype
    if dtype.kind not in "uif" or dtype.itemsize > 8 or values.ndim != 1:
        raise PointCloudError(
            tr("Attribute '{name}' of type {dtype} cannot be stored in LAS.").format(
                name=name, dtype=dtype
            )
        )
    if len(name.encode("utf-8")) > 32:
        raise PointCloudError(
            tr("Attribute name '{name}' is longer than the 32 bytes LAS allows.").format(name=name)
        )
    return laspy.ExtraBytesParams(name, dtype, description, no_data=_nan_no_data(dtype))


def _nan_no_data(dtype: np.dtype) -> list[float] | None:
    """NaN as the no-data value of each element of a float dimension, None otherwise."""
    dtype = np.dtype(dtype)
    return [np.nan] * (dtype.shape[0] if dtype.shape else 1) if dtype.base.kind == "f" else None


def text_scales_offsets(xyz: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The LAS scales and offsets a cloud without a LAS header (text) is written with, from
    its points ``xyz`` (file units): offsets the floor of their minimum, 0.1 mm resolution
    (coarser if needed to fit the 32-bit LAS integers)."""
    lo, hi = xyz.min(axis=0), xyz.max(axis=0)
    offsets = np.floor(lo)
    needed = (hi - offsets) / 2.0e9
    scales = np.maximum(1e-4, 10.0 ** np.ceil(np.log10(np.maximum(needed, 1e-300))))
    return scales, offsets


def _point_records(
    header: laspy.LasHeader,
    columns: dict[str, np.ndarray],
    xyz: np.ndarray,
    index: np.ndarray | slice,
) -> laspy.ScaleAwarePointRecord:
    """Point records of the points ``index`` in the output layout."""
    coordinates = xyz[index]
    record = laspy.ScaleAwarePointRecord.zeros(len(coordinates), header=header)
    integers = np.round((coordinates - header.offsets) / header.scales)
    if len(integers) and (integers.min() < -(2**31) or integers.max() >= 2**31):
        raise PointCloudError(
            tr(
                "The coordinates do not fit the LAS scale and offset of the input. Write the "
                "result as text (.txt) instead."
            )
        )
    for axis, name in enumerate("XYZ"):
        record[name] = integers[:, axis].astype(np.int32)
    for name in record.point_format.dimension_names:
        if name in columns:
            values = columns[name][index]
            if values.dtype.kind == "f" and record[name].dtype.kind != "f":
                values = np.nan_to_num(values)
            record[name] = values.astype(record[name].dtype)
    return record
