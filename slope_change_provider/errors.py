"""The errors Slope Change reports to the user in one sentence.

Only these (and a cancel) become plain messages; any other exception is a fault of Slope
Change, reported with its traceback in the log.
"""


class SlopeChangeError(Exception):
    """An error the user can fix; its text is one sentence for a geologist."""


class InputError(SlopeChangeError):
    """The user's data or files are at fault (what is wrong, what to do)."""


class ParameterError(SlopeChangeError):
    """A setting is wrong (which one, what to give instead)."""
