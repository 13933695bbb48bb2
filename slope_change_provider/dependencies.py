"""Which of the plugin's PyPI dependencies are missing, and how to install them."""

import importlib.util
import platform

#: import name -> the pip requirement the plugin is tested with (requirements.txt)
REQUIRED = {
    "numpy": "numpy",
    "scipy": "scipy",
    "laspy": "laspy==2.6.1",
    "lazrs": "lazrs==0.7.0",
    "numba": "numba==0.61.2",
}


def missing_packages():
    """The pip requirements of the packages that cannot be imported, in a stable order."""
    return [req for name, req in REQUIRED.items() if importlib.util.find_spec(name) is None]


def install_hint(requirements):
    """A sentence telling the user how to install ``requirements`` into QGIS's Python."""
    packages = " ".join(requirements)
    if platform.system() == "Windows":
        where = "from the OSGeo4W Shell"
        command = f"python -m pip install {packages}"
    else:
        where = "in a terminal"
        command = f"python3 -m pip install --user {packages}"
    return (
        f"Slope Change needs the Python package(s) {', '.join(requirements)}, which this QGIS "
        f"cannot import. Install them {where} with: {command} — then restart QGIS."
    )
