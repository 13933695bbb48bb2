"""The files a run reads, so that no output is ever written over one of them.

Every input parameter of an algorithm or the workflow model counts: point clouds (files or
layers), several point clouds, vector layers (stable areas, exclusion areas) and plain files
(INITIAL_TRANSFORM). A ``.vpc`` output also writes the folder of its tiles, which must hold
no input and nothing else of the user's (see ``slopechange.io.vpc_folder``).
"""

import os

from qgis.core import (
    QgsMapLayer,
    QgsProcessingFeatureSourceDefinition,
    QgsProcessingUtils,
    QgsProviderRegistry,
)


def input_files(algorithm, parameters, context):
    """The real paths of the files that the input parameters of ``algorithm`` name in
    ``parameters`` (a path, a layer of the project or its id, a list of them)."""
    files = set()
    for definition in algorithm.parameterDefinitions():
        if definition.isDestination():
            continue
        value = parameters.get(definition.name())
        for entry in value if isinstance(value, (list, tuple)) else [value]:
            path = _entry_file(entry, context)
            if path:
                files.add(os.path.realpath(path))
    return files


def written_inputs_problem(path, description, sources):
    """Why writing the output file ``path`` (its parameter's ``description``) would harm
    the inputs ``sources`` (real paths) or a folder of the user's, in words ('' when it
    would not)."""
    from slopechange.io.vpc_folder import tile_folder, tile_folder_problem

    from .help import _tr

    if path in sources:
        return _tr(
            "The output {} would write over the input {}. Choose another file name for {}."
        ).format(description, path, description)
    if not path.lower().endswith(".vpc"):
        return ""
    folder = tile_folder(path) + os.sep
    inside = sorted(source for source in sources if source.startswith(folder))
    if inside:
        return _tr(
            "The output {} would write over the input {}. Choose another file name for {}."
        ).format(description, inside[0], description)
    return tile_folder_problem(path)


def _entry_file(entry, context):
    """The file of one input value, '' when it names none (a number, a memory layer)."""
    if isinstance(entry, QgsProcessingFeatureSourceDefinition):
        entry = entry.source.staticValue()
    if isinstance(entry, str):
        if not entry.strip():
            return ""
        if os.path.isfile(entry.split("|")[0]):
            return entry.split("|")[0]
        entry = QgsProcessingUtils.mapLayerFromString(entry, context, allowLoadingNewLayers=False)
    if not isinstance(entry, QgsMapLayer):
        return ""
    parts = QgsProviderRegistry.instance().decodeUri(entry.providerType(), entry.source())
    path = parts.get("path") or entry.source().split("|")[0]
    return path if os.path.isfile(path) else ""
