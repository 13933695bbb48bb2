"""The Italian translation: QGIS started in Italian shows the dialogs' labels, the help, the
error and log messages (the adapter's and the core's) and the HTML reports in Italian; the
catalogue covers every text of the plugin."""

import html
import json
import os
import re
import string
import subprocess
import sys
import sysconfig

from clouds import plane_points, write_las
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

# the core's texts: a Morphometry report, the core's log of a Level of Detection run, then a
# refusal raised by the core (a cloud without the distance attribute)
from qgis.core import QgsProcessingFeedback
class Feedback(QgsProcessingFeedback):
    def __init__(self):
        super().__init__()
        self.log = []
    def pushInfo(self, text):
        self.log.append(text)
    def pushWarning(self, text):
        self.log.append(text)
folder = sys.argv[4]
processing.run("slopechange:morphometry", {"INPUT": sys.argv[3], "CUBE_HALF_SIDE": 1.5,
               "OUTPUT": folder + "/morphometry.copc.laz", "REPORT": folder + "/morphometry.html"})
feedback = Feedback()
processing.run("slopechange:levelofdetection", {"INPUT": folder + "/morphometry.copc.laz",
               "FIELD": "slope", "METHOD": 3, "LOD_VALUE": 0.5, "REPORT": "TEMPORARY_OUTPUT"},
               feedback=feedback)
try:
    processing.run("slopechange:clusterzones", {"INPUT": folder + "/morphometry.copc.laz",
                   "LOD": 0.1, "ZONES": "TEMPORARY_OUTPUT"})
    core_error = ""
except QgsProcessingException as exception:
    core_error = str(exception)
# a tiled run's refusal: a memory limit too small for one tile with its neighbourhoods
try:
    processing.run("slopechange:morphometry", {"INPUT": sys.argv[3], "CUBE_HALF_SIDE": 3.0,
                   "MEMORY_LIMIT": 0.001, "OUTPUT": folder + "/tiled.copc.laz"})
    tiled_error = ""
except QgsProcessingException as exception:
    tiled_error = str(exception)
print("REPORT" + json.dumps({"labels": labels, "error": error, "name": algorithm.displayName(),
      "help": algorithm.shortHelpString()[:400], "core_error": core_error, "log": feedback.log,
      "tiled_error": tiled_error}))
"""


def test_qgis_in_italian_shows_italian_labels_and_messages(tmp_path):
    script = tmp_path / "italian.py"
    script.write_text(ITALIAN_SCRIPT, encoding="utf-8")
    env = {**os.environ, "QT_QPA_PLATFORM": "offscreen"}
    env["QGIS_CUSTOM_CONFIG_PATH"] = str(tmp_path / "profile")
    env["PYTHONPATH"] = sysconfig.get_paths()["purelib"]
    missing = str(tmp_path / "nowhere" / "distances.laz")
    cloud = write_las(tmp_path / "plane.las", plane_points(40.0, 45.0, n=3000, noise=0.01))
    completed = subprocess.run(
        [sys.executable, str(script), BUILD, missing, cloud, str(tmp_path)],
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
    # a refusal raised by the core (not the adapter), translated by the hook the plugin installs
    assert report["core_error"].splitlines()[-1] == (
        "La nuvola non ha l'attributo 'avg_distance'. Eseguite prima Distanza normale, oppure "
        "scegliete uno dei suoi attributi numerici: " + report["core_error"].split(": ")[-1]
    ), report["core_error"]
    assert "normal_x" in report["core_error"]
    # the core's log lines (a warning and an info of workflow.lod)
    assert (
        "Livello di rilevabilità 0.5000 m (valore dell'utente; nessuna area stabile)"
        in (report["log"])
    ), report["log"]
    assert any(line.startswith("'slope' non è una delle distanze") for line in report["log"])
    # a tiled run's refusal (workflow.tiled), with its numbers written as in English
    assert re.fullmatch(
        r"Il limite di memoria di 0\.001 GB è troppo basso per vicinati che arrivano a [\d.]+ "
        r"unità: un tassello con il suo bordo richiede [\d.]+ GB, e si calcolano \d+ tasselli "
        r"alla volta\. Portate il limite di memoria \(MEMORY_LIMIT\) almeno a [\d.]+ GB\.",
        report["tiled_error"].splitlines()[-1],
    ), report["tiled_error"]
    assert not (tmp_path / "tiled.copc.laz").exists()
    # the report: its language, title, headings, table headers and captions in Italian, the
    # numbers written as in English
    page = (tmp_path / "morphometry.html").read_text(encoding="utf-8")
    assert '<html lang="it">' in page
    assert re.search(r"<h1>([^<]*)</h1>", page).group(1) == "Morfometria"
    headings = [html.unescape(text) for text in re.findall(r"<h2[^>]*>([^<]*)</h2>", page)]
    assert headings == ["Direzione di immersione", "Pendenza, rugosità e densità"]
    headers = {html.unescape(text) for text in re.findall(r"<th[^>]*>([^<]*)</th>", page)}
    assert {"Parametro", "Valore", "Attributo", "Media", "Mediana", "Statistica"} <= headers
    assert "Parameter" not in headers and "Mean" not in headers
    captions = " ".join(re.findall(r"<(?:fig)?caption>([^<]*)</(?:fig)?caption>", page))
    assert "Diagramma a rosa di azimuth" in captions and "Istogramma di slope (°)" in captions
    assert "Scritto da Slope Change il" in page
    stats = re.search(r"direzione media \(°\)</td><td>([^<]*)</td>", page).group(1)
    assert re.fullmatch(r"\d+(\.\d+)?", stats), stats  # a decimal point, as in English
    assert abs(float(stats) - 45.0) < 1.0  # the plane dips towards 45°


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
    # no text of the core is built inside tr() (an f-string the extractor cannot see)
    assert update_translations.built_texts() == []

    # every translation keeps its text's placeholders ({name}, {count:,}, {:.1f})
    def placeholders(text):
        return sorted(
            (name, spec) for _, name, spec, _ in string.Formatter().parse(text) if name is not None
        )

    changed = [
        source[:80]
        for source, translation in translations.items()
        if "{" in source and placeholders(source) != placeholders(translation)
    ]
    assert changed == []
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
