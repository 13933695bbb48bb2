"""What every Slope Change algorithm is: its identity and toolbox group, its help, and
one output transaction around its run that turns every error into one plain message. The
shared helpers are mixins, one concern each: :mod:`.declarations` (parameters),
:mod:`.checks` (before any work), :mod:`.surveys` (inputs as the core takes them) and
:mod:`.layer_outputs` (feature outputs).

The algorithms stay thin: they read parameters (parameters.py), call one core entry
and emit the outputs.
"""

import contextlib
import threading
import traceback

from qgis.core import (
    Qgis,
    QgsProcessingAlgorithm,
    QgsProcessingContext,
    QgsProcessingException,
)
from qgis.PyQt.QtGui import QIcon

from slopechange.engine.progress import Canceled
from slopechange.errors import SlopeChangeError
from slopechange.i18n import translatable

from .checks import InputChecks
from .declarations import ParameterDeclarations
from .help import _tr, help_text
from .layer_outputs import LayerOutputs
from .resources import ICON_PATH
from .surveys import SurveyInputs

#: the toolbox groups, by id: preparing the surveys, measuring change, following it in time
GROUPS = {
    "preparation": translatable("Preparation"),
    "change": translatable("Change"),
    "timeseries": translatable("Time series"),
}


class SlopeChangeAlgorithm(
    ParameterDeclarations, InputChecks, SurveyInputs, LayerOutputs, QgsProcessingAlgorithm
):
    """Base class: naming, help, point cloud parameters and engine plumbing."""

    def __init__(self):
        super().__init__()
        # names of the point cloud input parameters, filled by add_point_cloud_input and
        # add_point_clouds_input (several clouds)
        self._point_cloud_inputs = []
        self._point_cloud_lists = []

    # --- identity -------------------------------------------------------------------------
    #: set by each algorithm: its id, the name shown, comma-separated search tags, its
    #: toolbox group (a key of GROUPS); the help text is resources/help/<id>.html
    ALGORITHM_ID = ""
    DISPLAY_NAME = ""
    TAGS = ""
    GROUP = ""

    def tr(self, text):
        """``text`` in the language of QGIS (i18n/; one context for the whole plugin)."""
        return _tr(text)

    def name(self):
        return self.ALGORITHM_ID

    def displayName(self):
        return self.tr(self.DISPLAY_NAME)

    def tags(self):
        """The search tags in English and in the language of QGIS."""
        return list(dict.fromkeys(self.TAGS.split(",") + self.tr(self.TAGS).split(",")))

    def shortHelpString(self):
        return help_text(self.ALGORITHM_ID)

    def createInstance(self):
        return type(self)()

    def group(self):
        return self.tr(GROUPS[self.GROUP])

    def groupId(self):
        return self.GROUP

    def icon(self):
        return QIcon(ICON_PATH)

    def helpUrl(self):
        return "https://github.com/slope-change/slope-change#algorithms"

    def processAlgorithm(self, parameters, context, feedback):
        """Run :meth:`run_algorithm` in one output transaction: every output appears at the
        end, together, or none does. An error becomes one plain message; a traceback goes
        to the log (shown with ``--verbose``); in ``qgis_process`` SIGTERM cancels."""
        self.require_dependencies()
        from slopechange.engine.jit import first_compile_notice
        from slopechange.io import OutputTransaction

        notice = first_compile_notice()
        if notice:
            feedback.pushInfo(notice)

        with _cancel_on_sigterm(feedback), OutputTransaction() as transaction:
            try:
                results = self.run_algorithm(parameters, context, feedback)
                results = _final_outputs(results, context, transaction)
                transaction.commit()
                return results
            except QgsProcessingException as error:
                raise QgsProcessingException(transaction.final_text(str(error))) from None
            except Exception as error:  # noqa: BLE001 (the user must never see a traceback)
                message = self.user_message(error)
                if message is None:
                    _log_traceback(context, feedback)
                    message = self.fault_message(error)
                raise QgsProcessingException(transaction.final_text(message)) from None

    def user_message(self, error):
        """The one-sentence message of an error the user can fix (a Slope Change error, a
        cancel, no memory, a file that cannot be written); None for a fault of the plugin."""
        if isinstance(error, SlopeChangeError):
            return str(error)
        if isinstance(error, Canceled):
            return self.tr("Cancelled: no output was written.")
        if isinstance(error, MemoryError):
            return self.tr(
                "Not enough memory for this cloud. Close other programs, or split the cloud "
                "into tiles and run the tiles one by one."
            )
        if isinstance(error, OSError):
            return self.file_error(error)
        return None

    def fault_message(self, error):
        """An unexpected error as a fault of Slope Change, with its first line only."""
        cause = (str(error).strip().splitlines() or [""])[0][:300]
        return self.tr(
            "Unexpected error in {} ({}: {}). Check the inputs and parameters; if they look "
            "right, please report it with the log of a run with --verbose (in QGIS: the Log "
            "Messages panel)."
        ).format(self.displayName(), type(error).__name__, cause)

    def run_algorithm(self, parameters, context, feedback):
        """The algorithm itself; returns the outputs dict."""
        raise NotImplementedError


@contextlib.contextmanager
def _cancel_on_sigterm(feedback):
    """In ``qgis_process`` (on its main thread) SIGTERM cancels the run, so that it stops
    cleanly; the desktop and scripts keep their own signal handling."""
    import signal

    from qgis.core import QgsApplication

    if (
        QgsApplication.platform() != "qgis_process"
        or threading.current_thread() is not threading.main_thread()
    ):
        yield
        return
    previous = signal.signal(signal.SIGTERM, lambda *_: feedback.cancel())
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous if previous is not None else signal.SIG_DFL)


def _final_outputs(results, context, transaction):
    """``results`` under the final names of the outputs; the run's own handles on the
    temporary files are closed before the rename."""
    temporaries = transaction.temporaries()

    def temporary(text):
        return isinstance(text, str) and any(path in text for path in temporaries)

    store = context.temporaryLayerStore()
    for layer_id, layer in list(store.mapLayers().items()):
        if temporary(layer.source()):
            store.removeMapLayer(layer_id)
    return {
        name: transaction.final_text(value) if temporary(value) else value
        for name, value in results.items()
    }


def _log_traceback(context, feedback):
    """The current exception's traceback in the QGIS log, and in the run's log only when
    it is verbose (``qgis_process --verbose``): never on the user's screen otherwise."""
    from qgis.core import QgsMessageLog

    text = traceback.format_exc()
    QgsMessageLog.logMessage(text, "Slope Change", Qgis.MessageLevel.Info)
    if context.logLevel() == getattr(Qgis, "ProcessingLogLevel", QgsProcessingContext).Verbose:
        feedback.pushDebugInfo(text)
