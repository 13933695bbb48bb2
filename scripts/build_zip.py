"""Build the plugin zip that QGIS's "Install from ZIP" accepts: dist/slope_change-VERSION.zip.

The zip has one top folder, ``slope_change``, with the plugin's code, metadata, licence,
icon, styles and models — no tests, benchmarks, sample data or caches.
Usage: python3 scripts/build_zip.py [output folder]
"""

import configparser
import os
import sys
import zipfile

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PLUGIN_NAME = "slope_change"
INCLUDED = [
    "__init__.py",
    "metadata.txt",
    "LICENSE",
    "README.md",
    "requirements.txt",
    "constraints.txt",
    "slopechange",
    "slope_change_provider",
    "algorithms",
    "resources/icon.svg",
    "resources/icon.png",
    "resources/styles",
    "resources/help",
    "resources/models",
    "i18n",
]


def plugin_files():
    """Repository-relative paths of every file that goes into the zip, sorted."""
    files = []
    for entry in INCLUDED:
        path = os.path.join(REPO, entry)
        if os.path.isfile(path):
            files.append(entry)
        for folder, subfolders, names in os.walk(path):
            subfolders[:] = sorted(d for d in subfolders if d != "__pycache__")
            for name in names:
                if not name.endswith((".pyc", ".pyo")):
                    files.append(os.path.relpath(os.path.join(folder, name), REPO))
    return sorted(files)


def build(output_folder):
    """Write the zip into ``output_folder`` and return its path."""
    metadata = configparser.ConfigParser()
    metadata.read(os.path.join(REPO, "metadata.txt"), encoding="utf-8")
    version = metadata.get("general", "version")
    os.makedirs(output_folder, exist_ok=True)
    target = os.path.join(output_folder, f"{PLUGIN_NAME}-{version}.zip")
    partial = target + ".partial"
    with zipfile.ZipFile(partial, "w", zipfile.ZIP_DEFLATED) as archive:
        for relative in plugin_files():
            archive.write(os.path.join(REPO, relative), f"{PLUGIN_NAME}/{relative}")
    os.replace(partial, target)
    return target


if __name__ == "__main__":
    print(build(sys.argv[1] if len(sys.argv) > 1 else os.path.join(REPO, "dist")))
