"""Why a feature output could not be written, in the user's words, with its real cause."""

from qgis.core import QgsProcessingException

from slopechange.i18n import tr

#: words of GDAL's and the system's messages when no room is left
_NO_ROOM = ("disk is full", "no space left", "file too large", "quota")


def creation_failure(destination, error, full_disk):
    """The ``QgsProcessingException`` of a feature output ``destination`` that QGIS could not
    create (``error``, QGIS's): ``full_disk`` when its reason is a full disk, else GDAL's own
    reason (e.g. a layer name the format does not allow), without the SQL GDAL may quote."""
    text = " ".join(str(error).split())
    if any(words in text.lower() for words in _NO_ROOM):
        return full_disk
    reason = text.rpartition("OGR error: ")[2].rstrip(").") or tr("QGIS gave no reason")
    return QgsProcessingException(
        tr(
            "Could not write {path}: {reason}. Choose another file name or format; no output "
            "was written."
        ).format(path=destination.split("|")[0], reason=reason[:200])
    )
