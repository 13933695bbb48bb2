"""The core's translation hook (no QGIS): English until a translator is installed, and
English in a process of its own (a script, a Dask worker) whatever the adapter did."""

import subprocess
import sys

import pytest
from locations import REPO

from slopechange import i18n
from slopechange.errors import ParameterError
from slopechange.report import Report
from slopechange.workflow.settings import ZoneSettings


@pytest.fixture
def italian():
    """A stand-in translator for two texts, removed after the test."""
    texts = {
        "The multiplication factor F must be greater than 0 (got {factor}); the thesis found "
        "12.8–13 best at San Leo.": "F deve essere maggiore di 0 (indicato: {factor}).",
        "Parameter": "Parametro",
    }
    i18n.install_translator(lambda text: texts.get(text, text), "it")
    yield
    i18n.install_translator(None)


def test_english_without_a_translator():
    assert i18n.language() == "en"
    assert i18n.tr("Parameter") == "Parameter"
    with pytest.raises(ParameterError, match=r"^The multiplication factor F .*\(got -1\.0\)"):
        ZoneSettings(factor=-1.0)


def test_an_installed_translator_translates_messages_and_reports(italian):
    with pytest.raises(ParameterError) as refused:
        ZoneSettings(factor=-1.0)
    assert str(refused.value) == "F deve essere maggiore di 0 (indicato: -1.0)."
    report = Report("Prova")
    report.add_parameters({"factor": 2.5})
    page = report.html()
    assert '<html lang="it">' in page and '<th class="text">Parametro</th>' in page
    assert ">2.5</td>" in page  # numbers as in English
    # a text the translator does not know stays English
    assert "Parameters used" in page


def test_uninstalling_gives_english_again(italian):
    i18n.install_translator(None)
    assert i18n.language() == "en" and i18n.tr("Parameter") == "Parameter"


def test_a_process_of_its_own_gets_english():
    """A script or a Dask worker process imports the core afresh: no translator, English."""
    code = (
        "from slopechange.workflow.settings import ZoneSettings\n"
        "try:\n    ZoneSettings(factor=0)\nexcept Exception as error:\n    print(error)\n"
    )
    completed = subprocess.run(
        [sys.executable, "-c", code], cwd=REPO, capture_output=True, text=True, check=True
    )
    assert completed.stdout.startswith("The multiplication factor F must be greater than 0")
