"""Why a feature output could not be written, in the user's words, with its real cause."""

from qgis.core import QgsProcessingException

from slopechange.i18n import tr


def creation_failure(destination, error):
    """The ``QgsProcessingException`` of a feature output ``destination`` that QGIS could not
    create: QGIS's own reason (GDAL's, e.g. a name the format does not allow) is the cause,
    not a full disk."""
    reason = " ".join(str(error).split()) or tr("QGIS gave no reason")
    return QgsProcessingException(
        tr(
            "Could not write {path}: {reason}. Choose another file name or format; no output "
            "was written."
        ).format(path=destination.split("|")[0], reason=reason.rstrip("."))
    )
