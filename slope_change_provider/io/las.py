"""Reading and writing point clouds (LAS/LAZ 1.2–1.4, COPC, ASCII text), free of QGIS.

Coordinates are kept in file units (scale and offset applied). Writing keeps
every input dimension, adds the results as LAS extra-bytes dimensions, stores
the coordinate reference system as a WKT VLR and the run's metadata as a JSON
VLR, and replaces the destination only once the whole file is written.
"""

from __future__ import annotations

import datetime
import importlib.util
import itertools
import json
import os
import re
import struct
import warnings
from dataclasses import dataclass, field

import laspy
import numpy as np

from .atomic import atomic_destination
from .engine.progress import Progress

CHUNK_POINTS = 1_000_000
METADATA_USER_ID = "SlopeChange"
METADATA_RECORD_ID = 1
TEXT_SUFFIXES = (".txt", ".csv", ".xyz", ".asc")
_PROJECTION_USER_IDS = ("LASF_Projection", "liblas")
_DROPPED_VLRS = ("LasZipVlr", "ExtraBytesVlr", "CopcInfoVlr", "CopcHierarchyVlr")
# point format written for COPC (point formats 6-8 only) by input point format
_COPC_POINT_FORMAT = {0: 6, 1: 6, 2: 7, 3: 7, 4: 6, 5: 7, 6: 6, 7: 7, 8: 8, 9: 6, 10: 8}
_SCAN_ANGLE_STEP = 0.006  # degrees per unit of the LAS 1.4 scan_angle
_RANGE_BITS = (
    laspy.vlrs.known.ExtraBytesStruct.MIN_BIT_MASK | laspy.vlrs.known.ExtraBytesStruct.MAX_BIT_MASK
)
_VLR_HEADER = struct.Struct("<H16sHH32s")
_WKT1_KEYWORDS = ("PROJCS[", "GEOGCS[", "GEOCCS[", "COMPD_CS[", "VERT_CS[", "LOCAL_CS[")
_EXACT_UNITS = {"us survey foot": 1200.0 / 3937.0, "foot": 0.3048, "metre": 1.0, "meter": 1.0}


class PointCloudError(Exception):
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


def output_format(path: str) -> str:
    """The format written for ``path`` by its extension: "copc", "las", "laz" or "text"."""
    name = os.path.basename(path).lower()
    if name.endswith(".copc.laz"):
        return "copc"
    for suffix, kind in ((".las", "las"), (".laz", "laz")):
        if name.endswith(suffix):
            return kind
    if name.endswith(TEXT_SUFFIXES):
        return "text"
    raise PointCloudError(
        f"'{os.path.basename(path)}' has an unknown point cloud extension. "
        "Use .copc.laz, .las, .laz or a text file (.txt, .csv, .xyz, .asc)."
    )


# ----------------------------------------------------------------------------- reading


def read_point_cloud(path: str, progress: Progress | None = None) -> PointCloud:
    """Read a LAS/LAZ/COPC or ASCII text point cloud completely into memory; also an
    Entwine Point Tile (``ept.json``, LAZ data) or a virtual point cloud (``.vpc``): the
    point cloud layers that QGIS opens without PDAL."""
    if not os.path.isfile(path):
        raise PointCloudError(f"The point cloud file '{path}' does not exist. Check the path.")
    name = os.path.basename(path).lower()
    if name.endswith(".json") or name.endswith(".vpc"):
        cloud = _read_collection(path, progress)
    else:
        cloud = (_read_text if output_format(path) == "text" else _read_las)(path, progress)
    if cloud.n == 0:
        raise PointCloudError(f"The point cloud '{path}' contains no points.")
    return cloud


def _read_las(path: str, progress: Progress | None) -> PointCloud:
    try:
        reader = laspy.open(path)
    except (laspy.LaspyException, OSError, ValueError) as error:
        raise PointCloudError(
            f"'{path}' is not a readable LAS/LAZ file ({error}). The file may be damaged or "
            "not a point cloud; try opening it in CloudCompare or re-exporting it."
        ) from error
    with reader:
        header = reader.header
        if header.are_points_compressed and not laspy.LazBackend.detect_available():
            raise PointCloudError(
                f"'{path}' is compressed (LAZ), but no LAZ decompressor is installed. "
                "Install one with: pip install lazrs"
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
                f"'{path}' could not be read completely ({error}). The file is probably "
                "truncated or damaged; copy or export it again."
            ) from error
    if done != n:
        raise PointCloudError(
            f"'{path}' announces {n} points but holds {done}. The file is probably truncated; "
            "copy or export it again."
        )
    return PointCloud(xyz, attributes, _crs_wkt(header), _metadata(header, path), path, header)


def _collection_files(path: str) -> tuple[list[str], str | None]:
    """The LAS/LAZ/COPC files of an EPT (``ept.json``) or a VPC, and the CRS it declares."""
    try:
        with open(path, encoding="utf-8") as stream:
            description = json.load(stream)
    except (OSError, ValueError) as error:
        raise PointCloudError(
            f"'{path}' is not a readable EPT or VPC description ({error})."
        ) from error
    if not isinstance(description, dict):
        raise PointCloudError(
            f"'{path}' holds a JSON {type(description).__name__}, not the JSON object of an "
            "EPT (ept.json) or a virtual point cloud (.vpc). Check that it is the right file."
        )
    folder = os.path.dirname(os.path.abspath(path))
    if "features" in description or path.lower().endswith(".vpc"):
        return _vpc_files(path, description, folder)
    if "dataType" not in description:
        raise PointCloudError(
            f"'{path}' has no 'dataType': it is neither an Entwine Point Tile description "
            "(ept.json) nor a virtual point cloud (.vpc). Check that it is the right file."
        )
    if description["dataType"] != "laszip":
        raise PointCloudError(
            f"'{path}' is an EPT with '{description['dataType']}' data; only LAZ data "
            "(dataType laszip) can be read. Convert it to COPC (e.g. with untwine or PDAL)."
        )
    srs = description.get("srs", {})
    if not isinstance(srs, dict):
        raise PointCloudError(f"'{path}' has an 'srs' that is not a JSON object, as EPT needs.")
    data = os.path.join(folder, "ept-data")
    files = (
        sorted(os.path.join(data, name) for name in os.listdir(data) if name.endswith(".laz"))
        if os.path.isdir(data)
        else []
    )
    return files, srs.get("wkt")


def _vpc_files(path: str, description: dict, folder: str) -> tuple[list[str], str | None]:
    """The data files and CRS of a virtual point cloud: a STAC FeatureCollection whose
    features (STAC items) have assets with an ``href``."""
    features = description.get("features")
    if description.get("type") != "FeatureCollection" or not isinstance(features, list):
        raise PointCloudError(
            f"'{path}' is not a virtual point cloud: it must be a GeoJSON FeatureCollection "
            "with a list of features (as written by PDAL's build_vpc or QGIS)."
        )
    files, wkt = [], None
    for number, feature in enumerate(features, start=1):
        assets = feature.get("assets") if isinstance(feature, dict) else None
        if not isinstance(assets, dict) or not all(
            isinstance(asset, dict) and isinstance(asset.get("href"), str)
            for asset in assets.values()
        ):
            raise PointCloudError(
                f"Feature {number} of '{path}' is not a STAC item whose assets each have an "
                "'href' (the path of its point cloud file). Build the VPC again."
            )
        files += [os.path.join(folder, asset["href"]) for asset in assets.values()]
        properties = feature.get("properties")
        wkt = wkt or (properties.get("proj:wkt2") if isinstance(properties, dict) else None)
    return files, wkt


def _read_collection(path: str, progress: Progress | None) -> PointCloud:
    """All the points of an EPT or a VPC, as one cloud (dimensions common to all files)."""
    files, wkt = _collection_files(path)
    if not files:
        raise PointCloudError(f"'{path}' lists no point data file.")
    parts = []
    for number, name in enumerate(files):
        part_progress = None
        if progress is not None:
            part_progress = progress.sub(number / len(files), (number + 1) / len(files))
        parts.append(_read_las(name, part_progress))
    names = [name for name in parts[0].attributes if all(name in p.attributes for p in parts)]
    return PointCloud(
        np.concatenate([part.xyz for part in parts]),
        {name: np.concatenate([part.attributes[name] for part in parts]) for name in names},
        wkt or parts[0].crs_wkt,
        parts[0].metadata,
        path,
    )


def _all_vlrs(header: laspy.LasHeader) -> list:
    return list(header.vlrs) + list(header.evlrs or [])


def _crs_wkt(header: laspy.LasHeader) -> str | None:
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


def _metadata(header: laspy.LasHeader, path: str) -> dict:
    for vlr in _all_vlrs(header):
        if vlr.user_id == METADATA_USER_ID and vlr.record_id == METADATA_RECORD_ID:
            try:
                metadata = json.loads(bytes(vlr.record_data).decode("utf-8"))
            except (UnicodeDecodeError, json.JSONDecodeError):
                metadata = None
            if not isinstance(metadata, dict):
                raise PointCloudError(
                    f"'{path}' has a Slope Change metadata record that is not a JSON object; "
                    "another program changed it. Use the file as Slope Change wrote it, or "
                    "write it again without that record (e.g. export it from CloudCompare)."
                )
            return metadata
    return {}


def _read_text(path: str, progress: Progress | None) -> PointCloud:
    size = max(os.path.getsize(path), 1)
    with open(path, encoding="utf-8", errors="replace") as lines:
        first = next((line for line in lines if line.strip()), "")
        separator = next((s for s in (",", ";", "\t") if s in first), None)
        tokens = [t.strip().strip("\"'") for t in first.lstrip("/# ").split(separator)]
        has_header = not all(_is_number(t) for t in tokens)
        blocks = [] if has_header else [_parse_rows([first], separator, path)]
        consumed = len(first)
        while True:
            block = list(itertools.islice((line for line in lines if line.strip()), CHUNK_POINTS))
            if not block:
                break
            blocks.append(_parse_rows(block, separator, path))
            consumed += sum(map(len, block))
            if progress is not None:
                progress.step(consumed / size)
    columns = next((b.shape[1] for b in blocks), len(tokens))
    if columns < 3 or any(b.shape[1] != columns for b in blocks):
        raise PointCloudError(
            f"'{path}' does not hold at least three numeric columns x y z on every line. "
            "Save the points as text with one point per line: x y z [more columns]."
        )
    table = np.concatenate(blocks) if blocks else np.empty((0, columns))
    names = tokens if has_header and len(tokens) == columns else []
    names = names or ["x", "y", "z"] + [f"column_{i + 1}" for i in range(3, columns)]
    lower = [name.lower() for name in names]
    xyz_columns = [lower.index(a) if a in lower else i for i, a in enumerate("xyz")]
    xyz = np.ascontiguousarray(table[:, xyz_columns])
    broken = ~np.isfinite(xyz).all(axis=1)
    if broken.any():
        first = int(np.argmax(broken)) + 1 + (1 if has_header else 0)
        raise PointCloudError(
            f"'{path}' has {int(broken.sum()):,} points whose x, y or z is not a number (nan, "
            f"inf or empty), the first on line {first}. Remove those lines and run again."
        )
    attributes = {
        name: np.ascontiguousarray(table[:, i])
        for i, name in enumerate(names)
        if i not in xyz_columns
    }
    return PointCloud(xyz, attributes, None, {}, path)


def _is_number(token: str) -> bool:
    try:
        float(token)
    except ValueError:
        return False
    return True


def _parse_rows(rows: list[str], separator: str | None, path: str) -> np.ndarray:
    try:
        return np.loadtxt(rows, delimiter=separator, ndmin=2, dtype=np.float64)
    except ValueError as error:
        raise PointCloudError(
            f"'{path}' has a line that is not numeric x y z ({error}). Every line after the "
            "optional header line must hold numbers only."
        ) from error


# ----------------------------------------------------------------------------- metadata


def survey_date(cloud: PointCloud) -> datetime.date | None:
    """The creation date in the LAS header (the survey date), None if not set or text."""
    return cloud._header.creation_date if cloud._header is not None else None


def file_survey_date(path: str) -> datetime.date | None:
    """The survey date in the header of the LAS/LAZ/COPC file ``path``, read without its
    points; None for other files or when the header has none."""
    if not path.lower().endswith((".las", ".laz")):
        return None
    try:
        with laspy.open(path) as reader:
            return reader.header.creation_date
    except (laspy.LaspyException, OSError, ValueError) as error:
        raise PointCloudError(f"'{path}' is not a readable LAS/LAZ file ({error}).") from error


def vertical_unit_factor(crs_wkt: str | None) -> tuple[float, float]:
    """Metres per coordinate unit of (x/y, z) for a WKT1/WKT2 CRS; (1.0, 1.0) if unknown.

    A compound CRS gives its vertical CRS's unit for z, otherwise z is taken in the
    horizontal unit. For a geographic CRS the horizontal value is the angular unit
    as written (radians per unit); check :func:`is_geographic` first.
    """
    root = _parse_wkt(crs_wkt)
    if root is None:
        return 1.0, 1.0
    horizontal, vertical = _horizontal_and_vertical(root)
    xy = _unit_factor(horizontal) if horizontal is not None else None
    z = _unit_factor(vertical) if vertical is not None else None
    xy = 1.0 if xy is None else xy
    if z is None:
        z = 1.0 if horizontal is None or _is_geographic_node(horizontal) else xy
    return xy, z


def is_geographic(crs_wkt: str | None) -> bool:
    """True when the horizontal CRS is geographic (longitude/latitude in angles)."""
    root = _parse_wkt(crs_wkt)
    if root is None:
        return False
    horizontal, _ = _horizontal_and_vertical(root)
    return horizontal is not None and _is_geographic_node(horizontal)


_WKT_TOKEN = re.compile(r'\s*("(?:[^"]|"")*"|[\[\]\(\),]|[^\[\]\(\),"]+)')
_VERTICAL = ("VERT_CS", "VERTCRS", "VERTICALCRS")
_COMPOUND = ("COMPD_CS", "COMPOUNDCRS")
_GEOGRAPHIC = ("GEOGCS", "GEOGCRS", "GEOGRAPHICCRS")
_UNITS = ("UNIT", "LENGTHUNIT", "ANGLEUNIT")


def _parse_wkt(text: str | None) -> list | None:
    """WKT as nested lists ``[KEYWORD, value-or-node, ...]``, None if not WKT."""
    if not text:
        return None
    tokens = [t for t in _WKT_TOKEN.findall(text) if t.strip()]
    stack: list[list] = [[]]
    try:
        for token in tokens:
            if token in "[(":
                node = [stack[-1].pop()]
                stack[-1].append(node)
                stack.append(node)
            elif token in "])":
                stack.pop()
            elif token != ",":
                stack[-1].append(token.strip())
    except (IndexError, TypeError):
        return None
    root = stack[0][0] if len(stack) == 1 and stack[0] and isinstance(stack[0][0], list) else None
    return root


def _children(node: list, keywords: tuple[str, ...]) -> list[list]:
    return [c for c in node[1:] if isinstance(c, list) and c[0].upper() in keywords]


def _horizontal_and_vertical(root: list) -> tuple[list | None, list | None]:
    if root[0].upper() == "BOUNDCRS":
        sources = _children(root, ("SOURCECRS",))
        crs = [c for c in sources[0][1:] if isinstance(c, list)] if sources else []
        root = crs[0] if crs else root
    if root[0].upper() in _COMPOUND:
        parts = [c for c in root[1:] if isinstance(c, list) and c[0].upper() != "ID"]
        vertical = next((p for p in parts if p[0].upper() in _VERTICAL), None)
        horizontal = next((p for p in parts if p[0].upper() not in _VERTICAL), None)
        return horizontal, vertical
    if root[0].upper() in _VERTICAL:
        return None, root
    return root, None


def _is_geographic_node(node: list) -> bool:
    keyword = node[0].upper()
    if keyword in _GEOGRAPHIC:
        return True
    cs = _children(node, ("CS",))
    return keyword in ("GEODCRS", "GEODETICCRS") and bool(cs) and cs[0][1].lower() == "ellipsoidal"


def _unit_factor(node: list) -> float | None:
    """Factor of the CRS's own unit (not of its base CRS), from UNIT or an AXIS unit."""
    units = _children(node, _UNITS) or [
        u for axis in _children(node, ("AXIS",)) for u in _children(axis, _UNITS)
    ]
    if not units or len(units[0]) < 3:
        return None
    name = units[0][1].strip('"').lower()
    try:
        return _EXACT_UNITS.get(name, float(units[0][2]))
    except ValueError:
        return None


# ----------------------------------------------------------------------------- writing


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
    kind = output_format(path)
    if os.path.abspath(path) == os.path.abspath(cloud.source) or (
        os.path.exists(path)
        and os.path.exists(cloud.source)
        and os.path.samefile(path, cloud.source)
    ):
        raise PointCloudError(
            f"The output '{path}' is the input point cloud. Choose another output file; "
            "the input is never overwritten."
        )
    for name, values in new_attributes.items():
        if values.shape != (cloud.n,):
            raise PointCloudError(
                f"Attribute '{name}' has {values.shape} values for {cloud.n} points."
            )
    if kind in ("copc", "laz") and importlib.util.find_spec("lazrs") is None:
        raise PointCloudError(
            f"Writing '{os.path.basename(path)}' needs the LAZ compressor lazrs. "
            "Install it with: pip install lazrs"
        )
    metadata = cloud.metadata if metadata is None else metadata
    crs_wkt = _output_wkt(crs_wkt, cloud.crs_wkt)
    progress = progress or Progress()
    try:
        with atomic_destination(path) as temporary:
            if kind == "text":
                separator = "," if path.lower().endswith(".csv") else " "
                _write_text(temporary, cloud, new_attributes, progress, separator)
            else:
                _write_las(temporary, kind, cloud, new_attributes, metadata, crs_wkt, progress)
    except (OSError, RuntimeError, laspy.LaspyException) as error:  # LazrsError: RuntimeError
        reason = error.strerror if isinstance(error, OSError) and error.strerror else error
        raise PointCloudError(
            f"Could not write {path} ({reason}): the disk is probably full, or the "
            "file is larger than this folder allows. Free some space or choose another folder."
        ) from error


def _write_las(path, kind, cloud, new_attributes, metadata, crs_wkt, progress):
    """Write the LAS, LAZ or COPC file of :func:`write_point_cloud` at ``path``."""
    header, columns = _las_layout(cloud, new_attributes, kind, metadata, crs_wkt)
    ranges = _ExtraBytesRanges(header)

    def records(index: np.ndarray | slice) -> laspy.ScaleAwarePointRecord:
        record = _point_records(header, columns, cloud.xyz, index)
        ranges.grow(record)
        return record

    if kind == "copc":
        from . import copc  # needs lazrs, checked above

        copc.write_copc(path, header, cloud.xyz, records, progress)
        return
    with laspy.open(path, mode="w", header=header, do_compress=kind == "laz") as out:
        for start in range(0, cloud.n, CHUNK_POINTS):
            out.write_points(records(slice(start, start + CHUNK_POINTS)))
            progress.step(min(start + CHUNK_POINTS, cloud.n) / cloud.n)
    ranges.rewrite(path)  # laspy's writer fills its own ranges, wrong for NaN no-data


def _output_wkt(crs_wkt: str | None, input_wkt: str | None) -> str | None:
    """The WKT to store: the input's own text when ``crs_wkt`` is None or the same CRS (kept
    byte for byte), otherwise ``crs_wkt`` in WKT1, the OGC 2001 WKT that LAS 1.4 cites: a
    WKT2 is converted (kept when GDAL's osr is missing or the CRS has no WKT1 form)."""
    if crs_wkt is None or crs_wkt == input_wkt:
        return input_wkt
    try:
        from osgeo import gdal, osr
    except ImportError:
        return crs_wkt
    gdal.PushErrorHandler("CPLQuietErrorHandler")
    try:
        given = osr.SpatialReference()
        if given.ImportFromWkt(crs_wkt) != 0:
            return crs_wkt
        if input_wkt:
            source = osr.SpatialReference()
            if source.ImportFromWkt(input_wkt) == 0 and source.IsSame(given):
                return input_wkt
        if crs_wkt.lstrip().upper().startswith(_WKT1_KEYWORDS):
            return crs_wkt
        return given.ExportToWkt() or crs_wkt
    except RuntimeError:  # osr.UseExceptions() was called: a WKT osr cannot read or write
        return crs_wkt
    finally:
        gdal.PopErrorHandler()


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
    header.add_extra_dims(extra)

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
        header.scales, header.offsets = _text_scales_offsets(cloud.xyz)
    if crs_wkt:
        header.vlrs.append(laspy.vlrs.known.WktCoordinateSystemVlr(crs_wkt))
    # LAS 1.4 point formats 6-10 must flag WKT even without a CRS
    header.global_encoding.wkt = version == "1.4" and (bool(crs_wkt) or point_format >= 6)
    if metadata:
        payload = json.dumps(metadata).encode("utf-8")
        if len(payload) > 65535:
            raise PointCloudError("The run metadata is larger than a LAS VLR can hold (64 KB).")
        header.vlrs.append(
            laspy.VLR(METADATA_USER_ID, METADATA_RECORD_ID, "Slope Change metadata", payload)
        )
    header.generating_software = "Slope Change (QGIS)"
    return header, columns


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
        if self.vlr is None or not len(record):
            return
        for descriptor in self.vlr.extra_bytes_structs:
            name = descriptor.format_name()
            raw = np.asarray(record.array[name]).reshape(len(record), -1)
            wide = {"f": np.float64, "i": np.int64, "u": np.uint64}[raw.dtype.kind]
            low = np.fmin.reduce(raw, axis=0).astype(wide)  # fmin and fmax skip NaN
            high = np.fmax.reduce(raw, axis=0).astype(wide)
            if name in self.low:
                low, high = np.fmin(low, self.low[name]), np.fmax(high, self.high[name])
            self.low[name], self.high[name] = low, high
            if np.isnan(low.astype(np.float64)).any():  # an element without any value yet
                continue
            count = len(low)
            np.frombuffer(descriptor._min, dtype=wide)[:count] = low
            np.frombuffer(descriptor._max, dtype=wide)[:count] = high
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
        raise PointCloudError(f"Attribute '{name}' of type {dtype} cannot be stored in LAS.")
    if len(name.encode("utf-8")) > 32:
        raise PointCloudError(f"Attribute name '{name}' is longer than the 32 bytes LAS allows.")
    return laspy.ExtraBytesParams(name, dtype, description, no_data=_nan_no_data(dtype))


def _nan_no_data(dtype: np.dtype) -> list[float] | None:
    """NaN as the no-data value of each element of a float dimension, None otherwise."""
    dtype = np.dtype(dtype)
    return [np.nan] * (dtype.shape[0] if dtype.shape else 1) if dtype.base.kind == "f" else None


def _text_scales_offsets(xyz: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """0.1 mm resolution (coarser if needed to fit the 32-bit LAS integers)."""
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
            "The coordinates do not fit the LAS scale and offset of the input. "
            "Write the result as text (.txt) instead."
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


def _write_text(
    path: str,
    cloud: PointCloud,
    new_attributes: dict[str, np.ndarray],
    progress: Progress,
    separator: str = " ",
) -> None:
    """Text with a header line ``x y z name ...``, NaN as ``nan``; coordinates with as many
    decimals as the input's LAS scale holds (at least 0.1 mm)."""
    columns = {**cloud.attributes, **new_attributes}
    decimals = 4
    if cloud._header is not None:
        finest = float(np.min(cloud._header.scales))
        decimals = int(min(max(np.ceil(-np.log10(finest) - 1e-9), 4), 8))
    names, formats = ["x", "y", "z"], [f"%.{decimals}f"] * 3
    for name, values in columns.items():
        names.append(re.sub(r"\s+", "_", name))
        formats.append(
            {"f": "%.10g" if values.dtype.itemsize > 4 else "%.7g"}.get(values.dtype.kind, "%d")
        )
    with open(path, "w", encoding="utf-8") as out:
        out.write(separator.join(names) + "\n")
        for start in range(0, cloud.n, CHUNK_POINTS):
            part = slice(start, start + CHUNK_POINTS)
            table = np.column_stack(
                [cloud.xyz[part]] + [v[part].astype(np.float64) for v in columns.values()]
            )
            np.savetxt(out, table, fmt=formats, delimiter=separator)
            progress.step(min(start + CHUNK_POINTS, cloud.n) / cloud.n)
