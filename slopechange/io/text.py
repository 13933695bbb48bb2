"""ASCII text point clouds: one point per line, ``x y z [more columns]``, an optional header
line of column names, separated by spaces, tabs, commas or semicolons. Free of QGIS and of
laspy."""

from __future__ import annotations

import itertools
import os
import re
from dataclasses import dataclass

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
    layout = TextLayout.of(path, cloud, {name: v.dtype for name, v in new_attributes.items()})
    with open(path, "w", encoding="utf-8") as out:
        out.write(layout.header_line())
        layout.write_rows(out, cloud, new_attributes, progress)


@dataclass(frozen=True)
class TextLayout:
    """The columns of a text output: their names, number formats and separator."""

    names: tuple[str, ...]
    formats: tuple[str, ...]
    separator: str

    @classmethod
    def of(cls, path: str, template: PointCloud, new_dtypes: dict[str, np.dtype]) -> TextLayout:
        """The layout of the output ``path`` of the points of ``template`` (its dimensions and
        LAS header; a new attribute replaces a dimension of the same name) with new
        attributes of ``new_dtypes``."""
        separator = "," if path.lower().endswith(".csv") else " "
        dtypes = {name: values.dtype for name, values in template.attributes.items()}
        dtypes.update({name: np.dtype(dtype) for name, dtype in new_dtypes.items()})
        decimals = 4
        if template._header is not None:
            finest = float(np.min(template._header.scales))
            decimals = int(min(max(np.ceil(-np.log10(finest) - 1e-9), 4), 8))
        names, formats = ["x", "y", "z"], [f"%.{decimals}f"] * 3
        for name, dtype in dtypes.items():
            names.append(re.sub(r"\s+", "_", name))
            formats.append({"f": "%.10g" if dtype.itemsize > 4 else "%.7g"}.get(dtype.kind, "%d"))
        return cls(tuple(names), tuple(formats), separator)

    def header_line(self) -> str:
        """The first line: the column names."""
        return self.separator.join(self.names) + "\n"

    def write_rows(
        self,
        out,
        cloud: PointCloud,
        new_attributes: dict[str, np.ndarray],
        progress: Progress | None = None,
    ) -> None:
        """Write one line per point of ``cloud`` with ``new_attributes`` to the text stream
        ``out``, :data:`CHUNK_POINTS` at a time."""
        columns = list({**cloud.attributes, **new_attributes}.values())
        for start in range(0, cloud.n, CHUNK_POINTS):
            part = slice(start, start + CHUNK_POINTS)
            table = np.column_stack(
                [cloud.xyz[part]] + [v[part].astype(np.float64) for v in columns]
            )
            np.savetxt(out, table, fmt=list(self.formats), delimiter=self.separator)
            if progress is not None:
                progress.step(min(start + CHUNK_POINTS, cloud.n) / cloud.n)
