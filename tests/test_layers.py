"""The layers import one way: the core (the ``slopechange`` package) never imports QGIS, Qt
or the adapter; the adapter's shared modules (``slope_change_provider/``) never import an
algorithm (but the provider, which lists them); ``algorithms/`` holds one algorithm per
module, and no algorithm module imports another."""

import ast
import os

import pytest
from locations import REPO

CORE = os.path.join(REPO, "slopechange")
ADAPTER = os.path.join(REPO, "slope_change_provider")
ALGORITHMS = os.path.join(REPO, "algorithms")
#: the modules of algorithms/, one Processing algorithm each
ALGORITHM_MODULES = {
    name[:-3] for name in os.listdir(ALGORITHMS) if name.endswith(".py") and name != "__init__.py"
}


def _python_files(folder):
    for path, _, names in os.walk(folder):
        for name in sorted(names):
            if name.endswith(".py"):
                yield os.path.join(path, name)


def _imports(path):
    """Every module ``path`` imports, as (dotted name, level of a relative import)."""
    with open(path, encoding="utf-8") as source:
        tree = ast.parse(source.read(), path)
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield alias.name, 0
        elif isinstance(node, ast.ImportFrom):
            module = node.module or ""
            yield module, node.level
            for alias in node.names:  # "from . import parameters"
                yield f"{module}.{alias.name}".strip("."), node.level


def _absolute(path, module, level):
    """The import as a path of names from the repository root ("slope_change_provider.base")."""
    if level == 0:
        return module
    package = os.path.relpath(os.path.dirname(path), REPO).split(os.sep)
    package = package[: len(package) - (level - 1)]
    return ".".join([*package, module]).strip(".")


CORE_FILES = list(_python_files(CORE))


@pytest.mark.parametrize("path", CORE_FILES, ids=lambda path: os.path.relpath(path, REPO))
def test_the_core_imports_no_qgis_no_qt_and_nothing_of_the_adapter(path):
    for module, level in _imports(path):
        name = _absolute(path, module, level)
        first = name.split(".")[0]
        assert first not in ("qgis", "PyQt5", "PyQt6", "processing"), (path, name)
        assert first not in ("algorithms", "slope_change_provider", "slope_change"), (path, name)


ADAPTER_FILES = [path for path in _python_files(ADAPTER) if os.path.basename(path) != "provider.py"]


@pytest.mark.parametrize("path", ADAPTER_FILES, ids=lambda path: os.path.relpath(path, REPO))
def test_the_adapter_shared_modules_import_no_algorithm(path):
    for module, level in _imports(path):
        assert _absolute(path, module, level).split(".")[0] != "algorithms", (path, module)


def test_every_algorithm_module_holds_one_algorithm():
    """algorithms/ holds the algorithms alone: each module defines one class, an algorithm."""
    for name in ALGORITHM_MODULES:
        path = os.path.join(ALGORITHMS, f"{name}.py")
        with open(path, encoding="utf-8") as source:
            tree = ast.parse(source.read(), path)
        classes = [node.name for node in tree.body if isinstance(node, ast.ClassDef)]
        assert len(classes) == 1 and classes[0].endswith("Algorithm"), (name, classes)


@pytest.mark.parametrize("name", sorted(ALGORITHM_MODULES))
def test_no_algorithm_module_imports_another(name):
    path = os.path.join(ALGORITHMS, f"{name}.py")
    for module, level in _imports(path):
        imported = _absolute(path, module, level).split(".")
        if imported[0] == "algorithms" and len(imported) > 1:
            assert imported[1] not in ALGORITHM_MODULES - {name}, (name, ".".join(imported))


def test_the_checks_see_the_imports():
    """The checks above find what they look for (a check that cannot fail is no check)."""
    change_series = os.path.join(ALGORITHMS, "change_series.py")
    names = {_absolute(change_series, *found) for found in _imports(change_series)}
    assert "slope_change_provider.parameters" in names
    assert "slope_change_provider.layers" in names
    assert "slopechange.workflow" in names
    provider = os.path.join(ADAPTER, "provider.py")
    assert any(name.startswith("qgis") for name, _ in _imports(provider))
    assert len(CORE_FILES) > 20 and len(ALGORITHM_MODULES) == 9
    provider = os.path.join(ADAPTER, "provider.py")
    assert any(_absolute(provider, *found).startswith("algorithms") for found in _imports(provider))
