"""Progress reporting and cancellation for the engine, free of QGIS.

The Processing algorithms wrap a ``QgsProcessingFeedback`` in a :class:`Progress`;
engine functions call :meth:`Progress.step` between chunks of work, which reports the
fraction done and raises :class:`Canceled` as soon as the user has asked to stop.
"""

from __future__ import annotations

from typing import Callable, Optional


class Canceled(Exception):
    """The user asked to stop; no result is to be written."""


class Progress:
    """A slice ``[start, end]`` (fractions of the whole job) of a progress bar.

    ``report`` receives a percentage (0–100) of the whole job; ``is_canceled``
    returns True once the user has asked to stop.
    """

    def __init__(
        self,
        report: Optional[Callable[[float], None]] = None,
        is_canceled: Optional[Callable[[], bool]] = None,
        start: float = 0.0,
        end: float = 1.0,
    ) -> None:
        self._report = report
        self._is_canceled = is_canceled
        self.start = start
        self.end = end

    @staticmethod
    def optional(progress: Optional[Progress]) -> Progress:
        """``progress``, or a silent Progress that never stops when it is None: the one way
        an engine function takes an optional ``progress`` argument."""
        return Progress() if progress is None else progress

    def canceled(self) -> bool:
        """True when the user has asked to stop."""
        return bool(self._is_canceled and self._is_canceled())

    def step(self, fraction: float) -> None:
        """Report ``fraction`` (0–1) of this slice as done, then stop if cancelled."""
        if self._report is not None:
            fraction = min(max(fraction, 0.0), 1.0)
            self._report(100.0 * (self.start + fraction * (self.end - self.start)))
        if self.canceled():
            raise Canceled()

    def sub(self, start: float, end: float) -> Progress:
        """The part ``[start, end]`` (fractions of this slice) as a slice of its own."""
        span = self.end - self.start
        return Progress(
            self._report,
            self._is_canceled,
            self.start + start * span,
            self.start + end * span,
        )
