"""Writing outputs so that a failed, cancelled or killed run leaves nothing half-written.

Every file is first written under a short hidden temporary name in its destination folder
(``.sc<pid>-<n>`` and the output's extension: never longer than the user's name allows).
Inside an :class:`OutputTransaction` (one per algorithm run) every output of the run is
renamed to its final name at the end, together; on any failure (also a cancel) every
temporary file is removed and files that existed before the run are left as they were.
Temporary files of runs that were killed (their process is gone) are removed the next
time a run writes into that folder.
"""

import contextlib
import itertools
import os
import re
import shutil
import threading
import time

from ..i18n import tr

#: ``.sc<pid>-<n>`` followed by the output's extension(s)
_TEMPORARY = re.compile(r"^\.sc(\d+)-\d+(\..*)?$")
#: the temporary names of Slope Change 0.1 (``.<name>.partial-<8 hex>``), without a pid:
#: removed once a day old
_OLD_TEMPORARY = re.compile(r"^\..+\.partial-[0-9a-f]{8}$")
#: the longest extension a temporary name copies from its final name
_LONGEST_EXTENSION = 16
#: where the process of a temporary file cannot be asked (Windows, old names): stale after
#: a day
_STALE_SECONDS = 86400.0

_counter = itertools.count(1)
_local = threading.local()


def output_extension(path):
    """The extension of ``path`` that a temporary copy keeps (``.copc.laz`` counts as one)."""
    name = os.path.basename(path)
    if name.lower().endswith(".copc.laz"):
        return name[-len(".copc.laz") :]
    extension = os.path.splitext(name)[1]
    return extension if len(extension) <= _LONGEST_EXTENSION else ""


def is_temporary(name):
    """True when the file name ``name`` is a temporary name of this module."""
    return _TEMPORARY.match(os.path.basename(name)) is not None


def remove_stale_temporaries(folder):
    """Remove the temporary files in ``folder`` whose run is over (killed, or power cut)."""
    with contextlib.suppress(OSError):
        for name in os.listdir(folder):
            path = os.path.join(folder, name)
            match = _TEMPORARY.match(name)
            if match is not None and int(match.group(1)) != os.getpid():
                stale = not _run_alive(int(match.group(1)), path)
            else:
                stale = _OLD_TEMPORARY.match(name) is not None and _older_than_a_day(path)
            if stale:
                _remove_path(path)


def _older_than_a_day(path):
    return time.time() - os.path.getmtime(path) > _STALE_SECONDS


def _run_alive(pid, path):
    """True while the process ``pid`` that wrote ``path`` may still be running."""
    if os.name == "nt":  # os.kill would end the process there: go by the file's age
        return not _older_than_a_day(path)
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except OSError:  # e.g. another user's process
        return True
    return True


def _new_temporary(path):
    """A new temporary name for the output ``path``, in its folder (which must exist)."""
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        raise ValueError(
            tr("The output folder '{folder}' does not exist. Create it first.").format(
                folder=folder
            )
        )
    remove_stale_temporaries(folder)
    name = f".sc{os.getpid()}-{next(_counter)}{output_extension(path)}"
    return os.path.join(folder, name)


def _companions(temporary):
    """The files of the output written as ``temporary``: the file itself and the files
    a format writes beside it (a shapefile's .dbf, a GeoPackage's -wal...), as
    (path, the part after the temporary name's stem)."""
    folder, name = os.path.split(temporary)
    stem = name[: len(name) - len(output_extension(name))]
    found = []
    with contextlib.suppress(OSError):
        for other in os.listdir(folder):
            if other == stem or other.startswith(stem + "."):
                found.append((os.path.join(folder, other), other[len(stem) :]))
    return found


def _remove_path(path):
    """Remove the file or folder (a virtual point cloud's tiles) ``path``, if it is there."""
    if os.path.isdir(path) and not os.path.islink(path):
        shutil.rmtree(path, ignore_errors=True)
        return
    with contextlib.suppress(OSError):
        os.remove(path)


def replace_path(temporary, final):
    """Give the file or folder ``temporary`` the name ``final``, replacing what has that
    name (a folder is moved aside first and removed once the new one is in place)."""
    _drop_kept(_rename_together([(temporary, final)]))


def _rename_together(renames):
    """Rename each ``(temporary, final)`` of ``renames``, replacing what the final names
    hold, all or none: what a final name held is kept aside until every rename is done, and
    put back when one fails. Returns ``(final, where its old content is kept or None)`` for
    each rename (see :func:`_drop_kept`, :func:`_undo`)."""
    done = []  # (temporary, final, where the final name's old content is kept, or None)
    try:
        for temporary, final in renames:
            kept = None
            if os.path.lexists(final):
                kept = f"{_new_temporary(final)}.old"
                os.replace(final, kept)
            done.append((temporary, final, kept))
            os.replace(temporary, final)
    except BaseException:
        for temporary, final, kept in reversed(done):
            with contextlib.suppress(OSError):
                if not os.path.lexists(temporary):
                    os.replace(final, temporary)
                if kept is not None:
                    os.replace(kept, final)
        raise
    return [(final, kept) for _, final, kept in done]


def _drop_kept(committed):
    """Remove the old contents that the renames ``committed`` kept aside: they are final."""
    for _, kept in committed:
        if kept is not None:
            _remove_path(kept)


def _undo(committed):
    """Undo the renames ``committed`` (the latest first): remove what they put in place and
    give back what the names held before."""
    for final, kept in reversed(committed):
        _remove_path(final)
        if kept is not None:
            with contextlib.suppress(OSError):
                os.replace(kept, final)


def _remove_output(temporary):
    for path, _ in _companions(temporary):
        _remove_path(path)


class OutputTransaction:
    """All outputs of one run, committed together or not at all.

    ``with OutputTransaction() as transaction:`` makes it the current transaction of the
    thread (see :func:`atomic_destination`); :meth:`commit` renames every output to its
    final name; leaving the block without a commit removes every temporary file.

    Inside another transaction of the thread (a model's, whose steps each have their own),
    a commit renames its outputs (the next steps read them) but keeps what they replaced
    until the outer transaction ends: an outer commit makes them final, leaving the outer
    block without one puts the replaced files back and removes the new ones.
    """

    def __init__(self):
        self._outputs = {}  # final path -> temporary path, in the order written
        self._finals = {}  # every temporary path of the run -> its final path
        self._previous = None
        self._checks = []
        self._inner = []  # (final, kept old content or None) of inner transactions' commits
        #: the output whose writing failed last (for messages), None before any failure
        self.failed = None

    def __enter__(self):
        self._previous = getattr(_local, "transaction", None)
        _local.transaction = self
        return self

    def __exit__(self, *exc_info):
        _local.transaction = self._previous
        self.rollback()
        return False

    def temporary(self, path):
        """The temporary name under which the output ``path`` is written in this run."""
        final = os.path.abspath(path)
        if final in self._outputs:
            _remove_output(self._outputs.pop(final))
        self._outputs[final] = _new_temporary(final)
        self._finals[self._outputs[final]] = final
        return self._outputs[final]

    def discard(self, path):
        """Forget the output ``path`` and remove what was written of it."""
        self.failed = os.path.abspath(path)
        temporary = self._outputs.pop(self.failed, None)
        if temporary:
            _remove_output(temporary)

    def written_path(self, path):
        """Where the output ``path`` is until the commit (``path`` when not in this run)."""
        return self._outputs.get(os.path.abspath(path), path)

    def final_text(self, text):
        """``text`` with every temporary path of this run replaced by its final path (for
        the results a run returns and its messages)."""
        for temporary, final in self._finals.items():
            text = text.replace(temporary, final)
        return text

    def temporaries(self):
        """The temporary paths of this run's outputs."""
        return list(self._outputs.values())

    def before_commit(self, check):
        """Run ``check()`` (which raises to refuse) at the commit, before any output is
        renamed: a condition that may have changed during the run."""
        self._checks.append(check)

    def commit(self):
        """Give every output its final name (the report, written last, appears last), all
        of them or none: every check runs and every name is checked first, and a rename
        that fails puts back what the names held before."""
        for check in self._checks:
            check()
        renames = []
        for final, temporary in self._outputs.items():
            if os.path.isdir(final):
                raise IsADirectoryError(21, tr("A folder has the output's name"), final)
            stem = final[: len(final) - len(output_extension(final))]
            renames += [(path, stem + rest) for path, rest in _companions(temporary)]
        for path, final in renames:
            if os.path.lexists(final) and os.path.isdir(path) != os.path.isdir(final):
                raise FileExistsError(17, tr("A file or folder is in the way of an output"), final)
        committed = self._inner + _rename_together(renames)
        self._outputs.clear()
        self._inner = []
        if self._previous is not None:
            self._previous._inner += committed
        else:
            _drop_kept(committed)

    def rollback(self):
        """Remove every temporary file of this run and undo the commits of the transactions
        inside it; files that existed before are as they were."""
        while self._outputs:
            _remove_output(self._outputs.popitem()[1])
        _undo(self._inner)
        self._inner = []


def current_transaction():
    """The thread's :class:`OutputTransaction`, None outside one."""
    return getattr(_local, "transaction", None)


@contextlib.contextmanager
def atomic_destination(path):
    """Yield a temporary path for the output ``path``. Inside an :class:`OutputTransaction`
    it becomes ``path`` when the transaction commits; outside one, when the block succeeds.
    When the block fails (also on cancel) it is removed. The file gets the user's usual
    permissions."""
    transaction = current_transaction()
    if transaction is not None:
        temporary = transaction.temporary(path)
        try:
            yield temporary
        except BaseException:
            transaction.discard(path)
            raise
        return
    temporary = _new_temporary(path)
    try:
        yield temporary
        os.replace(temporary, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.remove(temporary)
        raise


@contextlib.contextmanager
def temporary_folder(near):
    """Yield a new hidden folder in the folder of the file ``near`` for a run's scratch files
    (``.sc<pid>-<n>.tiles``); removed at the end, on failure, and when stale."""
    folder = _new_temporary(os.path.join(os.path.dirname(os.path.abspath(near)), "scratch.tiles"))
    os.mkdir(folder)
    try:
        yield folder
    finally:
        _remove_path(folder)
