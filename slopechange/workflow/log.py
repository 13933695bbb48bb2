"""The log the workflow writes to: the QGIS adapter maps it to the run's feedback."""

from typing import Protocol


class Log(Protocol):
    """Where the workflow says what it does (``info``) and what the user should check
    (``warning``)."""

    def info(self, text: str) -> None: ...

    def warning(self, text: str) -> None: ...


class SilentLog:
    """A :class:`Log` that keeps its messages (scripts, tests, Dask workers)."""

    def __init__(self):
        self.infos: list[str] = []
        self.warnings: list[str] = []

    def info(self, text: str) -> None:
        self.infos.append(text)

    def warning(self, text: str) -> None:
        self.warnings.append(text)
