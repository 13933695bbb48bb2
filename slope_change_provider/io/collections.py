"""Point clouds made of several LAS/LAZ/COPC files: an Entwine Point Tile (``ept.json``,
LAZ data) or a virtual point cloud (``.vpc``, a STAC FeatureCollection), the collections
that QGIS opens without PDAL. Read whole, as one cloud. Free of QGIS."""

from __future__ import annotations

import json
import os

import numpy as np

from ..engine.progress import Progress
from .cloud import PointCloud, PointCloudError
from .las import read_las


def collection_files(path: str) -> tuple[list[str], str | None]:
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


def read_collection(path: str, progress: Progress | None) -> PointCloud:
    """All the points of an EPT or a VPC, as one cloud (dimensions common to all files)."""
    files, wkt = collection_files(path)
    if not files:
        raise PointCloudError(f"'{path}' lists no point data file.")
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
