"""LAS, LAZ and text outputs written tile by tile (the ``.las``, ``.laz``, ``.txt``, ``.csv``
and ``.xyz`` writers of :func:`.tiled_output.open_tiled_writer`).

A task (a thread or a Dask worker) encodes its tile into a scratch file: the LAS point
records of its points (in the output's point format, scales and offsets), or their text
lines. The writer, in the run's process, appends each tile to the output as it arrives: laspy
writes the records chunk by chunk (LAZ compressed by lazrs, as the in-memory writer does) and
fills in the header's bounds, point count and points by return when the output is complete;
the extra-bytes ranges are those of every point written (NaN no-data ignored). Text gets its
header line first and each tile's lines after it. Any tiles are taken, in any order: the
output holds the tiles' points one tile after another.
"""

from __future__ import annotations

import contextlib
import os
import shutil
from dataclasses import dataclass

import laspy
import numpy as np

from ..i18n import tr
from .cloud import CHUNK_POINTS, PointCloud, PointCloudError, plain_write_errors
from .las import _ExtraBytesRanges
from .text import TextLayout
from .tiled_output import TiledWriter, TileEncoder, _Layout


@contextlib.contextmanager
def streamed_writer(path: str, temporary: str, layout: _Layout, depth: int):
    """The writer of the LAS, LAZ or text output ``path`` (``layout.kind``) into the file
    ``temporary``; the output is complete when the block ends without error."""
    with plain_write_errors(path):
        if layout.kind == "text":
            writer = _TextWriter(path, temporary, layout, depth)
        else:
            writer = _LasWriter(path, temporary, layout, depth)
    with contextlib.closing(writer):
        yield writer
        with plain_write_errors(path):
            writer.finish()


@dataclass(frozen=True)
class _EncodedFile:
    """A tile encoded into its scratch file ``path``: ``points`` records or lines."""

    path: str
    points: int


def _no_point() -> PointCloudError:
    return PointCloudError(tr("No tile holds any point: there is nothing to write."))


class _LasWriter(TiledWriter):
    """A LAS or LAZ file from tiles of raw point records, written through laspy."""

    def __init__(self, path: str, temporary: str, layout: _Layout, depth: int):
        super().__init__(path, layout, depth, f"{temporary}.tile")
        self.temporary = temporary
        self.header = layout.header()
        self.ranges = _ExtraBytesRanges(self.header)
        self.out = laspy.open(
            temporary, mode="w", header=self.header, do_compress=layout.kind == "laz"
        )

    def encoder(self) -> TileEncoder:
        return _RecordsEncoder(self.path, self.layout)

    def add_encoded(self, encoded) -> None:
        if encoded is None:
            return
        point_format = self.header.point_format
        with plain_write_errors(self.path):
            stored = np.memmap(encoded.path, dtype=point_format.dtype(), mode="r")
            for start in range(0, len(stored), CHUNK_POINTS):
                record = laspy.ScaleAwarePointRecord(
                    np.array(stored[start : start + CHUNK_POINTS]),
                    point_format,
                    self.header.scales,
                    self.header.offsets,
                )
                self.ranges.grow(record)
                self.out.write_points(record)
            del stored
            os.remove(encoded.path)

    def finish(self) -> None:
        """Complete the header (bounds, counts) and the extra-bytes ranges."""
        if self.out.header.point_count == 0:
            raise _no_point()
        self.out.close()
        self.ranges.rewrite(self.temporary)  # laspy's own ranges are wrong for NaN no-data

    def close(self) -> None:
        """Close the file (a run that failed leaves it to be removed) and the scratch file."""
        if not self.out.done:
            self.out.dest.close()
        with contextlib.suppress(OSError):
            os.remove(self.scratch)


class _RecordsEncoder(TileEncoder):
    """A tile's points as raw LAS point records in the output's layout."""

    def _encode(self, tile: PointCloud, new_attributes: dict, scratch: str):
        header = self.layout.header()
        columns = self.layout.columns(tile, new_attributes)
        record = self.layout.records(header, tile, columns)
        record.array.tofile(scratch)
        return _EncodedFile(scratch, len(record))


class _TextWriter(TiledWriter):
    """A text file: its header line, then the lines of each tile."""

    def __init__(self, path: str, temporary: str, layout: _Layout, depth: int):
        super().__init__(path, layout, depth, f"{temporary}.tile")
        self.text = TextLayout.of(path, layout.template, layout.new_dtypes)
        self.points = 0
        self.out = open(temporary, "wb")  # closed by close()
        # the tiles' lines are written as text files: with the system's line ends
        self.out.write(self.text.header_line().replace("\n", os.linesep).encode("utf-8"))

    def encoder(self) -> TileEncoder:
        return _TextEncoder(self.path, self.layout, self.text)

    def add_encoded(self, encoded) -> None:
        if encoded is not None:
            with plain_write_errors(self.path):
                self._append(encoded.path)
            self.points += encoded.points

    def _append(self, path: str) -> None:
        with open(path, "rb") as stream:
            shutil.copyfileobj(stream, self.out, 1 << 24)
        os.remove(path)

    def finish(self) -> None:
        """Refuse an output without any point."""
        if not self.points:
            raise _no_point()

    def close(self) -> None:
        """Close the file and remove the scratch file."""
        self.out.close()
        with contextlib.suppress(OSError):
            os.remove(self.scratch)


class _TextEncoder(TileEncoder):
    """A tile's points as the lines of a text output."""

    def __init__(self, path: str, layout: _Layout, text: TextLayout):
        super().__init__(path, layout)
        self.text = text

    def _encode(self, tile: PointCloud, new_attributes: dict, scratch: str):
        with open(scratch, "w", encoding="utf-8") as out:
            self.text.write_rows(out, tile, new_attributes)
        return _EncodedFile(scratch, tile.n)
