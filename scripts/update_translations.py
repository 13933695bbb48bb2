"""Update i18n/slope_change_<language>.ts from the sources and compile the .qm files.

Every text the plugin shows goes through ``tr`` / ``_tr`` / ``QCoreApplication.translate``
in the one context ``SlopeChange`` (see slope_change_provider/help.py); the core's texts
(errors, log lines, reports) through ``slopechange.i18n.tr``, which the adapter points at the
same context; the help pages (resources/help/*.html) are messages too. New texts are added
unfinished, translations of texts that still exist are kept, texts that are gone are dropped.
Then ``lrelease`` (Debian: qttools5-dev-tools) compiles each .ts into the .qm the plugin loads.
Usage: python3 scripts/update_translations.py [language...]   (default: every .ts in i18n/)
"""

import ast
import glob
import os
import subprocess
import sys
import xml.etree.ElementTree as ElementTree

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
I18N = os.path.join(REPO, "i18n")
CONTEXT = "SlopeChange"
SOURCES = ("algorithms", "slope_change_provider", "slopechange")
#: class attributes whose text the algorithms translate (SlopeChangeAlgorithm.displayName, tags)
TRANSLATED_ATTRIBUTES = ("DISPLAY_NAME", "TAGS")


def _is_translate_call(node):
    """True for ``tr("…")``, ``_tr("…")``, ``x.tr("…")``, ``….translate(ctx, "…")`` and
    ``translatable("…")`` (a text translated where it is used)."""
    function = node.func
    name = getattr(function, "id", None) or getattr(function, "attr", None)
    return name in ("tr", "_tr", "translate", "translatable")


def _is_translated_attribute(node):
    """True for an algorithm's ``DISPLAY_NAME = "…"`` or ``TAGS = "…"`` (given to tr)."""
    return (
        isinstance(node, ast.Assign)
        and any(getattr(target, "id", None) in TRANSLATED_ATTRIBUTES for target in node.targets)
        and isinstance(node.value, ast.Constant)
        and isinstance(node.value.value, str)
        and bool(node.value.value)
    )


def _python_files():
    """Every Python source of the plugin, in a stable order."""
    for folder in SOURCES:
        yield from sorted(glob.glob(os.path.join(REPO, folder, "**", "*.py"), recursive=True))


def _text_argument(node):
    """The text argument of ``node`` when it is a translate call, else None."""
    if isinstance(node, ast.Call) and _is_translate_call(node) and node.args:
        return node.args[-1] if len(node.args) == 2 else node.args[0]
    return None


def built_texts():
    """``path:line`` of every translate call of the core whose text is built (an f-string,
    a concatenation, a ``.format`` or ``.join`` inside the call): the extractor cannot see
    such a text, so it would stay English. Write ``tr("… {name} …").format(name=…)``
    instead (a looked-up text, ``tr(KIND[sign])``, is marked ``translatable`` where defined)."""
    found = []
    for path in _python_files():
        if not path.startswith(os.path.join(REPO, "slopechange", "")):
            continue
        with open(path, encoding="utf-8") as source:
            tree = ast.parse(source.read())
        for node in ast.walk(tree):
            argument = _text_argument(node)
            formatted = isinstance(argument, ast.Call) and getattr(argument.func, "attr", "") in (
                "format",
                "join",
            )
            if isinstance(argument, (ast.JoinedStr, ast.BinOp)) or formatted:
                found.append(f"{os.path.relpath(path, REPO)}:{node.lineno}")
    return found


def source_texts():
    """Every literal text given to a translate call, then the help pages, in file order."""
    texts = []
    for path in _python_files():
        with open(path, encoding="utf-8") as source:
            tree = ast.parse(source.read())
        for node in ast.walk(tree):
            if _is_translated_attribute(node):
                texts.append(node.value.value)
            argument = _text_argument(node)
            if isinstance(argument, ast.Constant) and isinstance(argument.value, str):
                texts.append(argument.value)
    for path in sorted(glob.glob(os.path.join(REPO, "resources", "help", "*.html"))):
        with open(path, encoding="utf-8") as page:
            texts.append(page.read())
    return list(dict.fromkeys(texts))


def read_ts(path):
    """{source: translation} of the finished messages of a .ts file ({} when absent)."""
    if not os.path.isfile(path):
        return {}
    translations = {}
    for message in ElementTree.parse(path).getroot().iter("message"):
        translation = message.find("translation")
        if translation is not None and translation.get("type") != "unfinished":
            translations[message.findtext("source")] = translation.text or ""
    return translations


def write_ts(path, language, texts, translations):
    """Write the .ts of ``language`` with ``texts``, translated where ``translations`` has them."""
    root = ElementTree.Element("TS", version="2.1", language=language)
    context = ElementTree.SubElement(root, "context")
    ElementTree.SubElement(context, "name").text = CONTEXT
    for text in texts:
        message = ElementTree.SubElement(context, "message")
        ElementTree.SubElement(message, "source").text = text
        translation = ElementTree.SubElement(message, "translation")
        if text in translations:
            translation.text = translations[text]
        else:
            translation.set("type", "unfinished")
    ElementTree.indent(root)
    with open(path, "w", encoding="utf-8") as ts_file:
        ts_file.write('<?xml version="1.0" encoding="utf-8"?>\n<!DOCTYPE TS>\n')
        ts_file.write(ElementTree.tostring(root, encoding="unicode") + "\n")


def main(languages):
    texts = source_texts()
    for language in languages:
        path = os.path.join(I18N, f"slope_change_{language}.ts")
        translations = read_ts(path)
        write_ts(path, language, texts, translations)
        subprocess.run(["lrelease", "-silent", path], check=True)
        done = sum(text in translations for text in texts)
        print(f"{path}: {done} of {len(texts)} texts translated")


if __name__ == "__main__":
    found = [os.path.basename(path)[13:-3] for path in glob.glob(os.path.join(I18N, "*.ts"))]
    main(sys.argv[1:] or found or ["it"])
