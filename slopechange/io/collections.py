"""Point clouds made of several LAS/LAZ/COPC files: an Entwine Point Tile (``ept.json``,
LAZ data) or a virtual point cloud (``.vpc``, a STAC FeatureCollection), the collections
that QGIS opens without PDAL. Read whole, as one cloud. Free of QGIS."""

from __future__ import annotations

import json
import os
import re

import numpy as np

from ..engine.progress import Progress
from ..i18n import tr
from .cloud import PointCloud, PointCloudError
from .las import read_las


def collection_files(path: str) -> tuple[list[str], str | None]:
    """The LAS/LAZ/COPC files of an EPT (``ept.json``) or a VPC, and the CRS it declares."""
    try:
        with open(path, encoding="utf-8") as stream:
            description = json.load(stream)
    except (OSError, ValueError) as error:
        raise PointCloudError(
            tr("'{path}' is not a readable EPT or VPC description ({error}).").format(
                path=path, error=error
            )
        ) from error
    if not isinstance(description, dict):
        raise PointCloudError(
            tr(
                "'{path}' holds a JSON {kind}, not the JSON object of an EPT (ept.json) or a "
                "virtual point cloud (.vpc). Check that it is the right file."
            ).format(path=path, kind=type(description).__name__)
        )
    folder = os.path.dirname(os.path.abspath(path))
    if "features" in description or path.lower().endswith(".vpc"):
        return _vpc_files(path, description, folder)
    if "dataType" not in description:
        raise PointCloudError(
            tr(
                "'{path}' has no 'dataType': it is neither an Entwine Point Tile description "
                "(ept.json) nor a virtual point cloud (.vpc). Check that it is the right file."
            ).format(path=path)
        )
    if description["dataType"] != "laszip":
        raise PointCloudError(
            tr(
                "'{path}' is an EPT with '{kind}' data; only LAZ data (dataType laszip) can be "
                "read. Convert it to COPC (e.g. with untwine or PDAL)."
            ).format(path=path, kind=description["dataType"])
        )
    srs = description.get("srs", {})
    if not isinstance(srs, dict):
        raise PointCloudError(
            tr("'{path}' has an 'srs' that is not a JSON object, as EPT needs.").format(path=path)
        )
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
            tr(
                "'{path}' is not a virtual point cloud: it must be a GeoJSON FeatureCollection "
                "with a list of features (as written by PDAL's build_vpc or QGIS)."
            ).format(path=path)
        )
    files, wkt = [], None
    for number, feature in enumerate(features, start=1):
        assets = feature.get("assets") if isinstance(feature, dict) else None
        if not isinstance(assets, dict) or not all(
            isinstance(asset, dict) and isinstance(asset.get("href"), str)
            for asset in assets.values()
        ):
            raise PointCloudError(
                tr(
                    "Feature {number} of '{path}' is not a STAC item whose assets each have an "
                    "'href' (the path of its point cloud file). Build the VPC again."
                ).format(number=number, path=path)
            )
        files += [_asset_file(path, folder, asset["href"]) for asset in assets.values()]
        properties = feature.get("properties")
        wkt = wkt or (properties.get("proj:wkt2") if isinstance(properties, dict) else None)
    return files, wkt


#: an href with a scheme (http://, s3://, file://...): a URL, not a path
_URL = re.compile(r"^[A-Za-z][A-Za-z0-9+.-]*://")


def _asset_file(path: str, folder: str, href: str) -> str:
    """The file of the asset ``href`` of the virtual point cloud ``path`` (in ``folder``).

    The rule: an href is a path relative to the VPC's folder (as the STAC and VPC
    specifications intend, and as PDAL and QGIS write it) that stays inside that folder or
    below it; a URL (nothing is ever fetched), an absolute path and a path that climbs out of
    the folder (``../``) are refused."""
    if _URL.match(href):
        raise PointCloudError(
            tr(
                "'{path}' lists the remote asset {href}: only local files next to the VPC or "
                "below its folder can be read (nothing is downloaded). Download the files, "
                "then build the VPC again from them."
            ).format(path=path, href=href)
        )
    relative = os.path.normpath(href)
    if os.path.isabs(href) or relative == os.pardir or relative.startswith(os.pardir + os.sep):
        raise PointCloudError(
            tr(
                "'{path}' lists the file {href}, outside the VPC's folder: an asset must be a "
                "path relative to the folder of the .vpc, in it or below it. Move the .vpc "
                "next to its files, or build it again there."
            ).format(path=path, href=href)
        )
    return os.path.join(folder, relative)


def read_collection(path: str, progress: Progress | None) -> PointCloud:
    """All the points of an EPT or a VPC, as one cloud (dimensions common to all files)."""
    files, wkt = collection_files(path)
    if not files:
        raise PointCloudError(tr("'{path}' lists no point data file.").format(path=path))
    parts = []
    for number, name in enumerate(files):
        part_progress = None
        if progress is not None:
            part_progress = progress.sub(number / len(files), (number + 1) / len(files))
        parts.append(read_las(name, part_progress))
    names = [name for name in parts[0].attributes if all(name in p.attributes for p in parts)]
    return PointCloud(
        np.concatenate([part.xyz for part in parts]),
        {name: np.concatenate([part.attributes[name] for part in parts]) for name in names},
        wkt or parts[0].crs_wkt,
        parts[0].metadata,
        path,
    )
