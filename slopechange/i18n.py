"""The language of the core's texts (error messages, log lines, reports), free of QGIS.

Core modules write ``tr("… {name} …").format(name=…)``: the text given to :func:`tr` is a
constant, so that scripts/update_translations.py finds it (context ``SlopeChange``, as the
adapter's). The QGIS adapter installs a translator when the plugin or the provider loads
(:func:`install_translator`); without one (a script, a test, a Dask worker in its own
process) every text stays English, the source language.
"""

from typing import Callable

_translator: Callable[[str], str] | None = None
_language = "en"


def tr(text: str) -> str:
    """``text`` in the installed language; unchanged (English) when none is installed."""
    return text if _translator is None else _translator(text)


def translatable(text: str) -> str:
    """``text`` unchanged, marked for the extractor: a constant translated where it is shown
    (``tr(KIND[sign])``), not where it is defined (it may also be written into a file)."""
    return text


def language() -> str:
    """The language of the installed translator ("en" without one), e.g. for ``<html lang>``."""
    return _language


def install_translator(translate: Callable[[str], str] | None, language_code: str = "en") -> None:
    """Translate the core's texts with ``translate`` (None: English again), whose language
    is ``language_code``."""
    global _translator, _language
    _translator, _language = translate, language_code if translate is not None else "en"
