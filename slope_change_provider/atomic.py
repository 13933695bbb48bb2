"""Writing output files so that a failed or cancelled run leaves nothing half-written."""

import contextlib
import os
import uuid


@contextlib.contextmanager
def atomic_destination(path):
    """Yield a temporary path next to ``path``; it becomes ``path`` when the block succeeds
    and is removed when it fails (also on cancel). The file gets the user's usual permissions.
    """
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        raise ValueError(f"The output folder '{folder}' does not exist. Create it first.")
    temporary = os.path.join(folder, f".{os.path.basename(path)}.partial-{uuid.uuid4().hex[:8]}")
    try:
        yield temporary
        os.replace(temporary, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.remove(temporary)
        raise
