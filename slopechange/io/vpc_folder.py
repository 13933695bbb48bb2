"""The tile folder of a virtual point cloud output must never replace what the user keeps.

A ``.vpc`` output keeps its tiles in the folder of its name without ``.vpc``
(``survey.vpc`` -> ``survey/``). Writing it replaces that folder only when the folder is
the tile folder of the ``.vpc`` being replaced (every entry a tile file that the old
``.vpc`` lists); a user's folder of that name, or a file, is refused before any work and
again just before the outputs are renamed. Free of QGIS and laspy.
"""

from __future__ import annotations

import os

from ..i18n import tr
from .atomic import output_extension
from .cloud import PointCloudError


def tile_folder(vpc_path: str) -> str:
    """The folder of the tiles of the virtual point cloud ``vpc_path``: its name without
    ``.vpc``."""
    return vpc_path[: len(vpc_path) - len(output_extension(vpc_path))]


def tile_folder_problem(vpc_path: str) -> str:
    """Why the tiles of the output ``vpc_path`` cannot go to their folder, in words ('' when
    they can): a file has the folder's name, or a folder of that name holds anything but the
    tiles that the ``.vpc`` it replaces lists."""
    folder = tile_folder(os.path.abspath(vpc_path))
    if not os.path.lexists(folder):
        return ""
    if os.path.islink(folder) or not os.path.isdir(folder):
        return tr(
            "{folder} is in the way of the output {path}: a virtual point cloud keeps its tiles "
            "in the folder of its name. Rename or move {folder}, or choose another output name; "
            "nothing was written."
        ).format(folder=folder, path=vpc_path)
    listed = _listed_files(vpc_path)
    entries = [os.path.join(folder, name) for name in os.listdir(folder)]
    if all(os.path.isfile(entry) and os.path.realpath(entry) in listed for entry in entries):
        return ""
    return tr(
        "The folder {folder} holds files that are not the tiles of {path}, and a virtual point "
        "cloud keeps its tiles in the folder of its name. Move or rename {folder}, or choose "
        "another output name; nothing was written."
    ).format(folder=folder, path=vpc_path)


def check_tile_folder(vpc_path: str) -> None:
    """Raise a :class:`PointCloudError` when :func:`tile_folder_problem` finds one."""
    problem = tile_folder_problem(vpc_path)
    if problem:
        raise PointCloudError(problem)


def _listed_files(vpc_path: str) -> set[str]:
    """The real paths of the data files that the existing ``vpc_path`` lists (none when it
    is missing or not a virtual point cloud)."""
    from .collections import collection_files

    if not os.path.isfile(vpc_path):
        return set()
    try:
        files, _ = collection_files(vpc_path)
    except PointCloudError:
        return set()
    return {os.path.realpath(name) for name in files}
