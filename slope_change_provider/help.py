"""The help pages of the algorithms, in the language of QGIS (plain text for qgis_process)."""

import os

from qgis.PyQt.QtCore import QCoreApplication

from .resources import HELP_DIR


def help_text(algorithm_id):
    """resources/help/<id>.html in the language of QGIS, on one line (the dialog makes a
    paragraph of every line); in ``qgis_process``, which prints it as it is, plain text."""
    from qgis.core import QgsApplication

    path = os.path.join(HELP_DIR, f"{algorithm_id}.html")
    with open(path, encoding="utf-8") as help_file:
        text = " ".join(_tr(help_file.read()).split())
    return plain_text(text) if QgsApplication.platform() == "qgis_process" else text


def plain_text(html_text):
    """``html_text`` as plain text: one paragraph per <p>, "- " before each list item, the
    tags dropped and the entities (&gt;, &amp;) decoded."""
    import html
    import re

    text = re.sub(r"\s*<li>\s*", "\n- ", html_text, flags=re.IGNORECASE)
    text = re.sub(r"\s*</?(p|ul|ol|br|h\d)\b[^>]*>\s*", "\n\n", text, flags=re.IGNORECASE)
    text = html.unescape(re.sub(r"</?[a-zA-Z][^>]*>", "", text))
    text = re.sub(r"\n{3,}", "\n\n", re.sub(r"[ \t]+", " ", text))
    return "\n".join(line.strip() for line in text.strip().splitlines())


def _tr(text):
    return QCoreApplication.translate("SlopeChange", text)
