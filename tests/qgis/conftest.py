"""Fixtures of the QGIS tests."""

import pytest


@pytest.fixture
def feedback_recorder(qgis_app):
    """A factory of Processing feedbacks that keep the run's warnings and debug messages."""
    from qgis.core import QgsProcessingFeedback

    class Recorder(QgsProcessingFeedback):
        def __init__(self):
            super().__init__()
            self.warnings = []
            self.debug = []

        def pushWarning(self, text):
            self.warnings.append(text)
            super().pushWarning(text)

        def pushDebugInfo(self, text):
            self.debug.append(text)

    return Recorder
