"""Feature outputs (zones, tables) written through the run's output transaction, and a
failed write in words (a full disk said so)."""

import contextlib
import errno
import os

from qgis.core import (
    Qgis,
    QgsField,
    QgsProcessingException,
    QgsProcessingOutputLayerDefinition,
    QgsProperty,
    QgsVectorLayer,
)
from qgis.PyQt.QtCore import QMetaType, QVariant

from .checks import _is_file_destination
from .compat import FAST_INSERT

#: the errors of a write that found no room: no space, file too large, quota
FULL_DISK = (errno.ENOSPC, errno.EFBIG, getattr(errno, "EDQUOT", errno.ENOSPC))


class LayerOutputs:
    """The feature outputs of :class:`.base.SlopeChangeAlgorithm`."""

    def file_error(self, error, path=None):
        """``error`` (an ``OSError``) on ``path`` in words: a full disk is said so."""
        from slopechange.io import current_transaction

        transaction = current_transaction()
        # a failed write without a file name is the one of the output that just failed
        failed = transaction.failed if transaction is not None else None
        path = getattr(error, "filename", None) or path or failed or ""
        if getattr(error, "errno", None) in FULL_DISK:
            return self.tr(
                "Could not write {}: the disk is full or the file may not grow larger ({}). "
                "Free some space or choose another folder; no output was written."
            ).format(path, error.strerror or error)
        return self.tr(
            "{}: {}. Check that the file or folder exists and that you may write there."
        ).format(error.strerror or error, path)

    def layer_path(self, parameters, name, context):
        """The file behind a vector layer input, '' when there is none."""
        layer = self.parameterAsVectorLayer(parameters, name, context)
        return layer.source().split("|")[0] if layer is not None else ""

    def write_layer(self, parameters, name, context, fields, geometry_type, crs, features):
        """Write ``features`` to the feature output ``name`` and close it; returns its
        destination id (see :meth:`layer_sink`)."""
        with self.layer_sink(parameters, name, context, fields, geometry_type, crs) as sink:
            for feature in features:
                sink.add(feature)
        return sink.id

    @contextlib.contextmanager
    def layer_sink(self, parameters, name, context, fields, geometry_type, crs):
        """The feature output ``name`` open for the block: its ``add(feature)`` writes a
        feature at once; closed after the block, then its ``id`` is the destination id. A
        file is written under a temporary name of the run's output transaction (renamed
        with the run's other outputs at the end); a failed write (a full disk) becomes one
        plain message naming the user's file."""
        from slopechange.io import current_transaction, output_extension

        destination = self.parameterAsOutputLayer(parameters, name, context) or ""
        transaction = current_transaction()
        added_name = ""
        if transaction is not None and _is_file_destination(destination):
            path, _, options = destination.partition("|")
            definition = QgsProcessingOutputLayerDefinition(parameters[name])
            definition.sink = QgsProperty.fromValue(transaction.temporary(path))
            # QGIS loads the final file on completion (registered by parameterAsOutputLayer
            # above), never the temporary one
            definition.destinationProject = None
            # the layer inside a GeoPackage is named after the user's file, not the temporary
            layer = options.partition("layername=")[2].split("|")[0]
            if layer or output_extension(path).lower() in (".gpkg", ".sqlite"):
                stem = os.path.basename(path)[: -len(output_extension(path))]
                definition.createOptions = {**definition.createOptions, "layerName": layer or stem}
                # the id names the layer only when the user did, as it does without this
                added_name = "" if layer else f"|layername={stem}"
            parameters = {**parameters, name: definition}
        failed = QgsProcessingException(
            self.tr(
                "Could not write {}: the disk may be full, or the file not allowed to grow. "
                "Free some space or choose another folder; no output was written."
            ).format(destination.split("|")[0])
        )
        try:
            sink, sink_id = self.parameterAsSink(
                parameters, name, context, fields, geometry_type, crs
            )
        except QgsProcessingException as error:
            from .outputs import creation_failure

            raise creation_failure(destination, error, failed) from None
        if sink is None:
            raise failed
        if added_name and sink_id.endswith(added_name):
            sink_id = sink_id[: -len(added_name)]
        out = _LayerSink(sink, failed)
        try:
            yield out
            if not sink.flushBuffer():
                raise failed
        finally:
            out.sink = sink = None  # closes the file
        count = out.count
        if transaction is not None and _is_file_destination(destination):
            written_path = transaction.written_path(destination.split("|")[0])
            if output_extension(written_path).lower() == ".csv":
                quote_only_text(written_path)
            # some drivers (CSV) drop a failed write silently: read the file back
            written = QgsVectorLayer(sink_id, "written", "ogr")
            if not written.isValid() or written.featureCount() != count:
                raise failed
        out.id = sink_id


def new_field(name, kind):
    """A ``QgsField`` of ``kind`` "int", "double" or "string", typed for QGIS 3.34 to 4."""
    if Qgis.versionInt() >= 33800:
        types = {
            "int": QMetaType.Type.Int,
            "double": QMetaType.Type.Double,
            "string": QMetaType.Type.QString,
        }
    else:
        types = {"int": QVariant.Int, "double": QVariant.Double, "string": QVariant.String}
    return QgsField(name, types[kind])


def quote_only_text(path):
    """Rewrite the CSV file ``path`` with quotes only where a value needs them (a comma, a
    quote, a line break): GDAL's CSV driver quotes whole numbers as if they were text."""
    import csv

    with open(path, newline="", encoding="utf-8") as table:
        rows = list(csv.reader(table))
    with open(path, "w", newline="", encoding="utf-8") as table:
        csv.writer(table, lineterminator=os.linesep).writerows(rows)


class _LayerSink:
    """A feature output open for writing (see :meth:`SlopeChangeAlgorithm.layer_sink`)."""

    def __init__(self, sink, failed: QgsProcessingException):
        self.sink, self.failed, self.count, self.id = sink, failed, 0, ""

    def add(self, feature) -> None:
        """Write ``feature`` now."""
        try:
            added = self.sink.addFeature(feature, FAST_INSERT)
        except QgsProcessingException:
            added = False
        if not added:
            raise self.failed
        self.count += 1
