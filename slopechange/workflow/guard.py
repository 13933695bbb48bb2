"""The engine refuses a value with a ValueError in words: the workflow reports it as a
:class:`~slopechange.errors.ParameterError`."""

import contextlib

from ..errors import ParameterError


@contextlib.contextmanager
def engine_refusals():
    """Inside this block, an engine's ValueError becomes a ParameterError (same text)."""
    try:
        yield
    except ValueError as error:
        raise ParameterError(str(error)) from None
