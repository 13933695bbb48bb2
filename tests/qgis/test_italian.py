"""The Italian translation: QGIS started in Italian shows the dialogs' labels, the help and
the error messages in Italian; the catalogue covers every text of the plugin."""

import json
import os
import subprocess
import sys
import sysconfig

from locations import BUILD, REPO

#: QGIS started with the Italian locale override (Settings > Options > General), as a user
#: of San Leo would; prints the labels of a dialog, an error message and a help text
ITALIAN_SCRIPT = """
import json, sys
from qgis.core import QgsApplication, QgsSettings, QgsProcessingException
app = QgsApplication([], True)
QgsApplication.initQgis()
QgsSettings().setValue("locale/overrideFlag", True)
QgsSettings().setValue("locale/userLocale", "it")
sys.path.append("/usr/share/qgis/python/plugins")
sys.path.insert(0, sys.argv[1])
from processing.core.Processing import Processing
Processing.initialize()
import processing
from processing.gui.AlgorithmDialog import AlgorithmDialog
from qgis.PyQt.QtWidgets import QLabel
import slope_change
plugin = slope_change.classFactory(None)
plugin.initProcessing()
algorithm = QgsApplication.processingRegistry().algorithmById("slopechange:clusterzones")
dialog = AlgorithmDialog(algorithm)
labels = [label.text() for label in dialog.findChildren(QLabel)]
try:
    processing.run("slopechange:clusterzones", {"INPUT": sys.argv[2], "LOD": 0.1,
                   "ZONES": "TEMPORARY_OUTPUT"})
    error = ""
except QgsProcessingException as exception:
    error = str(exception)
print("REPORT" + json.dumps({"labels": labels, "error": error, "name": algorithm.displayName(),
      "help": algorithm.shortHelpString()[:400]}))
"""


def test_qgis_in_italian_shows_italian_labels_and_messages(tmp_path):
    script = tmp_path / "italian.py"
    script.write_text(ITALIAN_SCRIPT, encoding="utf-8")
    env = {**os.environ, "QT_QPA_PLATFORM": "offscreen"}
    env["QGIS_CUSTOM_CONFIG_PATH"] = str(tmp_path / "profile")
    env["PYTHONPATH"] = sysconfig.get_paths()["purelib"]
    missing = str(tmp_path / "nowhere" / "distances.laz")
    completed = subprocess.run(
        [sys.executable, str(script), BUILD, missing],
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
    )
    lines = [line for line in completed.stdout.splitlines() if line.startswith("REPORT")]
    assert lines, completed.stdout[-2000:] + completed.stderr[-2000:]
    report = json.loads(lines[0][len("REPORT") :])
    labels = " | ".join(report["labels"])
    for text in (
        "Livello di rilevabilità (m)",
        "Fattore moltiplicativo F",
        "Attributo della distanza (vuoto: avg_distance)",
    ):
        assert text in labels, labels
    assert "Multiplication factor" not in labels
    assert report["name"] == "Zone per raggruppamento"
    assert report["help"].startswith("<p>Raggruppa in zone i punti la cui variazione supera")
    # the message under processing.run's own heading (QGIS's, untranslated in this test)
    assert report["error"].splitlines()[-1] == (
        f"Il file di nuvola di punti {missing} non esiste. Controllate il percorso e il nome."
    )


def test_every_text_has_an_italian_translation(qgis_app):
    """The catalogue is up to date with the sources and every text is translated (run
    scripts/update_translations.py after changing a text, then translate the new ones)."""
    sys.path.insert(0, os.path.join(REPO, "scripts"))
    import update_translations

    path = os.path.join(REPO, "i18n", "slope_change_it.ts")
    translations = update_translations.read_ts(path)
    untranslated = [
        text[:80] for text in update_translations.source_texts() if text not in translations
    ]
    assert untranslated == []
    # the compiled catalogue is the .ts's: every text translates as the .ts says
    from qgis.PyQt.QtCore import QCoreApplication, QTranslator

    translator = QTranslator()
    assert translator.load(path[:-3] + ".qm")
    QCoreApplication.installTranslator(translator)
    try:
        stale = [
            source[:80]
            for source, translation in translations.items()
            if QCoreApplication.translate("SlopeChange", source) != translation
        ]
    finally:
        QCoreApplication.removeTranslator(translator)
    assert stale == []
