"""The core as pip installs it: a venv of its own, made by the system's Python WITHOUT its
site packages (no QGIS, no GDAL, no Debian numpy), with the repository pip-installed into it
(and dask.distributed, at the versions this checkout is tested with). Built once under
``build/library-venv`` and reused; the package itself is installed again from this checkout
at each use, from a clean copy of its sources (a build never sees stale files)."""

import hashlib
import os
import re
import shutil
import subprocess
import tempfile

from locations import BUILD, REPO

VENV = os.path.join(BUILD, "library-venv")
PYTHON = os.path.join(VENV, "bin", "python")
DASK = os.path.join(VENV, "bin", "dask")


def readme_example() -> str:
    """The Python code block of the README's "Python" section."""
    with open(os.path.join(REPO, "README.md"), encoding="utf-8") as stream:
        text = stream.read()
    section = text[text.index("\n## Python\n") :]
    section = section[: section.index("\n## ", 1)]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


def _client_numpy() -> str:
    """The numpy of the tests' Python (QGIS's): a worker unpickles what it sends."""
    import numpy

    return numpy.__version__


def _sources() -> str:
    """A clean copy of what pip builds (pyproject.toml, README.md, slopechange/)."""
    folder = tempfile.mkdtemp(prefix="slopechange-sdist-")
    for name in ("pyproject.toml", "README.md"):
        shutil.copy(os.path.join(REPO, name), folder)
    shutil.copytree(
        os.path.join(REPO, "slopechange"),
        os.path.join(folder, "slopechange"),
        ignore=shutil.ignore_patterns("__pycache__", "*.pyc"),
    )
    return folder


def library_python() -> str:
    """The venv's python, with this checkout's ``slopechange`` installed by pip."""
    with open(os.path.join(REPO, "pyproject.toml"), "rb") as a:
        with open(os.path.join(REPO, "constraints.txt"), "rb") as b:
            key = hashlib.sha1(a.read() + b.read() + _client_numpy().encode()).hexdigest()[:12]
    stamp = os.path.join(VENV, f".installed-{key}")
    sources = _sources()
    pip = [PYTHON, "-m", "pip", "install", "-q", "--disable-pip-version-check"]
    try:
        if not os.path.exists(stamp):
            shutil.rmtree(VENV, ignore_errors=True)
            subprocess.run(["/usr/bin/python3", "-m", "venv", VENV], check=True)
            with tempfile.NamedTemporaryFile("w", suffix=".txt", delete=False) as pins:
                pins.write(f"numpy=={_client_numpy()}\n")
            constraints = ["-c", os.path.join(REPO, "constraints.txt"), "-c", pins.name]
            subprocess.run([*pip, *constraints, f"{sources}[distributed]"], check=True)
            subprocess.run([*pip, "setuptools>=61", "wheel"], check=True)  # for the reuse
            os.remove(pins.name)
            open(stamp, "w").close()
        else:  # the dependencies are there: only this checkout's package again
            subprocess.run(
                [*pip, "--no-deps", "--no-build-isolation", "--force-reinstall", sources],
                check=True,
            )
    finally:
        shutil.rmtree(sources, ignore_errors=True)
    return PYTHON


def plain_env() -> dict:
    """The environment of a process of the venv: nothing of the tests' Python path."""
    return {
        name: value
        for name, value in os.environ.items()
        if not name.startswith(("PYTHON", "QGIS")) and name != "VIRTUAL_ENV"
    }
