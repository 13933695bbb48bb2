"""ASCII text point clouds: one point per line, ``x y z [more columns]``, an optional header
line of column names, separated by spaces, tabs, commas or semicolons. Free of QGIS and of
laspy."""

from __future__ import annotations

import itertools
import os
import re

import numpy as np

from ..engine.progress import Progress
from ..i18n import tr
from .cloud import CHUNK_POINTS, PointCloud, PointCloudError


def read_text(path: str, progress: Progress | None) -> PointCloud:
    """The points of the text file ``path``; columns named by the header line (x, y, z found
    by name, in any order) or ``x y z column_4 ...`` without one."""
    size = max(os.path.getsize(path), 1)
    with open(path, encoding="utf-8", errors="replace") as lines:
        first = next((line for line in lines if line.strip()), "")
        separator = next((s for s in (",", ";", "\t") if s in first), None)
        tokens = [t.strip().strip("\"'") for t in first.lstrip("/# ").split(separator)]
        has_header = not all(is_number(t) for t in tokens)
        blocks = [] if has_header else [parse_rows([first], separator, path)]
        consumed = len(first)
        while True:
            block = list(itertools.islice((line for line in lines if line.strip()), CHUNK_POINTS))
            if not block:
                break
            blocks.append(parse_rows(block, separator, path))
            consumed += sum(map(len, block))
            if progress is not None:
                progress.step(consumed / size)
    columns = next((b.shape[1] for b in blocks), len(tokens))
    if columns < 3 or any(b.shape[1] != columns for b in blocks):
        raise PointCloudError(
            tr(
                "'{path}' does not hold at least three numeric columns x y z on every line. "
                "Save the points as text with one point per line: x y z [more columns]."
            ).format(path=path)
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
            tr(
                "'{path}' has {count:,} points whose x, y or z is not a number (nan, inf or "
                "empty), the first on line {line}. Remove those lines and run again."
            ).format(path=path, count=int(broken.sum()), line=first)
        )
    attributes = {
        name: np.ascontiguousarray(table[:, i])
        for i, name in enumerate(names)
        if i not in xyz_columns
    }
    return PointCloud(xyz, attributes, None, {}, path)


def is_number(token: str) -> bool:
    """True when ``token`` reads as a number (then a first line is data, not a header)."""
    try:
        float(token)
    except ValueError:
        return False
    return True


def parse_rows(rows: list[str], separator: str | None, path: str) -> np.ndarray:
    """The numbers of the text lines ``rows`` of ``path`` as a (lines, columns) table."""
    try:
        return np.loadtxt(rows, delimiter=separator, ndmin=2, dtype=np.float64)
    except ValueError as error:
        raise PointCloudError(
            tr(
                "'{path}' has a line that is not numeric x y z ({error}). Every line after the "
                "optional header line must hold numbers only."
            ).format(path=path, error=error)
        ) from error


def write_text(
    path: str,
    kind: str,
    cloud: PointCloud,
    new_attributes: dict[str, np.ndarray],
    metadata: dict,
    crs_wkt: str | None,
    progress: Progress,
) -> None:
    """Text with a header line ``x y z name ...``, NaN as ``nan``; coordinates with as many
    decimals as the input's LAS scale holds (at least 0.1 mm). Comma-separated when ``path``
    ends in ``.csv``, else space-separated. Text holds no metadata and no CRS: ``kind``,
    ``metadata`` and ``crs_wkt`` (the writers' common arguments) are not used."""
    separator = "," if path.lower().endswith(".csv") else " "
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
