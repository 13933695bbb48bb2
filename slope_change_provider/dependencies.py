"""Which of the plugin's PyPI dependencies are missing, and how to install them.

The packages are listed as ranges in the plugin's requirements.txt (which QPIP reads) and
pinned to the tested versions in constraints.txt. Without QPIP the plugin installs them itself
(:func:`install_arguments`, run by the start-up notice's Install button) into a folder of
the QGIS profile (``python/slope_change_packages``), which
the plugin adds to the end of ``sys.path``: pip's ``--target`` installs there for QGIS's own
Python on every OS, needs no administrator rights, is allowed on Debian and Ubuntu where the
system Python is externally managed (PEP 668), and changes nothing for other programs. The
numpy QGIS already has is pinned, so pip never replaces it.
"""

import importlib
import importlib.metadata
import importlib.util
import os
import platform
import re
import shlex
import subprocess
import sys

from .resources import PLUGIN_DIR


def _requirements(file_name):
    """{package name: requirement line} of a pip requirements file of the plugin folder."""
    requirements = {}
    with open(os.path.join(PLUGIN_DIR, file_name), encoding="utf-8") as lines:
        for line in lines:
            requirement = line.split("#")[0].strip()
            if requirement:
                requirements[re.split(r"[<>=!~;\[ ]", requirement)[0]] = requirement
    return requirements


def _required():
    """Import name -> the pip requirement: the version tested (constraints.txt) for the
    packages pip installs, the range of requirements.txt for numpy and scipy, which come
    with QGIS (the import names are the package names)."""
    pins = _requirements("constraints.txt")
    return {name: pins.get(name, line) for name, line in _requirements("requirements.txt").items()}


#: import name -> pip requirement, in the order of requirements.txt
REQUIRED = _required()

#: the numpy versions numba 0.61.2 works with: at least the first, below the second
NUMBA_NUMPY_RANGE = ((1, 24), (2, 3))

#: the profile's folder for the packages, below the QGIS profile folder
PACKAGES_FOLDER_NAME = os.path.join("python", "slope_change_packages")


def packages_folder():
    """The folder of the current QGIS profile that holds the packages installed for the
    plugin (created by pip on first install)."""
    from qgis.core import QgsApplication

    return os.path.join(QgsApplication.qgisSettingsDirPath(), PACKAGES_FOLDER_NAME)


def qpip_folder():
    """The site-packages folder where QPIP installs (``pip --prefix`` into the profile's
    ``python/dependencies``); QPIP adds it only in the desktop, not in ``qgis_process``."""
    from qgis.core import QgsApplication

    prefix = os.path.join(QgsApplication.qgisSettingsDirPath(), "python", "dependencies")
    if platform.system() == "Windows":
        return os.path.join(prefix, "Lib", "site-packages")
    version = f"python{sys.version_info.major}.{sys.version_info.minor}"
    return os.path.join(prefix, "lib", version, "site-packages")


def add_packages_folder():
    """Make the packages of :func:`packages_folder` and of QPIP's folder importable (after
    QGIS's own), also when a folder was made after the start (an install in this session):
    Python forgets that it found no folder there."""
    for folder in (os.path.normpath(packages_folder()), os.path.normpath(qpip_folder())):
        if folder not in sys.path:
            sys.path.append(folder)
        sys.path_importer_cache.pop(folder, None)
    importlib.invalidate_caches()


def missing_packages():
    """The pip requirements of the packages that cannot be imported, in a stable order."""
    return [req for name, req in REQUIRED.items() if importlib.util.find_spec(name) is None]


def numpy_version():
    """The version of the numpy this QGIS imports, None when it has none."""
    try:
        return importlib.metadata.version("numpy")
    except importlib.metadata.PackageNotFoundError:
        return None


def _version_tuple(version):
    """(major, minor) of a version string such as '1.24.2'."""
    parts = [int("".join(c for c in part if c.isdigit()) or 0) for part in version.split(".")]
    return tuple((parts + [0, 0])[:2])


def install_requirements(requirements, installed_numpy):
    """The pip requirements to install: the missing ones, with numpy pinned to the version
    QGIS has. numba then comes in the version tested when that numpy suits it, otherwise in
    the version pip finds for that numpy."""
    low, high = NUMBA_NUMPY_RANGE
    wanted = [req for req in requirements if not req.startswith("numpy")]
    if installed_numpy is None:
        return [f"numpy>={low[0]}.{low[1]},<{high[0]}.{high[1]}", *wanted]
    if not low <= _version_tuple(installed_numpy) < high:
        wanted = ["numba" if req.startswith("numba==") else req for req in wanted]
    return [f"numpy=={installed_numpy}", *wanted]


def qgis_python():
    """The command that starts QGIS's own Python in a terminal of this OS (inside QGIS,
    ``sys.executable`` may be the QGIS program itself)."""
    system = platform.system()
    if system == "Windows":
        return "python"  # in the OSGeo4W Shell, QGIS's Python
    if system == "Darwin":
        app = "/Applications/QGIS.app"
        if ".app/Contents/" in sys.executable:
            app = sys.executable.split("/Contents/")[0]
        return f"{app}/Contents/MacOS/bin/python3"
    version = f"python{sys.version_info.major}.{sys.version_info.minor}"
    interpreter = os.path.join(sys.base_prefix, "bin", version)
    return interpreter if os.path.isfile(interpreter) else version


def _is_debian_like():
    """True on Debian, Ubuntu and their derivatives (pip comes as python3-pip there)."""
    try:
        release = platform.freedesktop_os_release()
    except (OSError, AttributeError):
        return False
    return "debian" in f"{release.get('ID', '')} {release.get('ID_LIKE', '')}".split()


def install_arguments(requirements, folder=None):
    """The words of the pip command that installs ``requirements`` for QGIS's Python into
    the profile's packages folder (or ``folder``); pip's own environment variables
    (PIP_INDEX_URL, PIP_FIND_LINKS, PIP_NO_INDEX...) apply."""
    return [
        qgis_python(),
        "-m",
        "pip",
        "install",
        "--target",
        folder or packages_folder(),
        *install_requirements(requirements, numpy_version()),
    ]


def install_command(requirements, folder=None):
    """The one command that installs ``requirements`` for QGIS's Python on this OS."""
    words = install_arguments(requirements, folder)
    if platform.system() == "Windows":
        return subprocess.list2cmdline(words)
    return shlex.join(words)


def install_hint(requirements):
    """What to tell the user when ``requirements`` are missing: the command for this OS."""
    system = platform.system()
    if system == "Windows":
        where = "in the OSGeo4W Shell (Start menu, QGIS folder)"
    else:
        where = "in a terminal"
    note = ""
    if system == "Linux" and _is_debian_like():
        note = " (if pip is missing: sudo apt install python3-pip)"
    return (
        f"Slope Change needs the Python package(s) {', '.join(requirements)}, which this QGIS "
        f"cannot import. Install them for QGIS's own Python {where}{note} with:\n"
        f"{install_command(requirements)}\nthen restart QGIS."
    )
