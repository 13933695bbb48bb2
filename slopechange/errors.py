"""The errors Slope Change reports to the user, free of QGIS.

Only these become one-sentence messages for a geologist (the QGIS adapter turns them into a
``QgsProcessingException`` with ``str(error)``); any other exception is a fault of Slope
Change and keeps its traceback.
"""


class SlopeChangeError(Exception):
    """An error the user can fix; ``str()`` is one sentence: what is wrong, what to do."""


class InputError(SlopeChangeError):
    """The user's data or files are at fault (a damaged cloud, a missing file, a full disk)."""


class ParameterError(SlopeChangeError):
    """A setting is wrong (a length out of range, options that exclude each other)."""
