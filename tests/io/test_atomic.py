"""Atomic writes: temporary names in the output's folder, removed after a killed run; a run's
outputs committed together or not at all (``slopechange.io.atomic``)."""

import errno
import os
import subprocess
import time

import pytest

from slopechange.io import atomic


def test_stale_temporaries_of_dead_runs_are_removed_and_live_ones_kept(tmp_path):
    dead = subprocess.Popen(["true"])
    dead.wait()
    stale = tmp_path / f".sc{dead.pid}-1.copc.laz"
    live = tmp_path / f".sc{os.getppid()}-1.las"
    user = tmp_path / ".scenery.txt"  # not a temporary name: a user's file
    old_style = tmp_path / ".out.las.partial-0123abcd"  # of version 0.1, two days old
    recent_old_style = tmp_path / ".out.las.partial-4567cdef"  # perhaps still running
    for path in (stale, live, user, old_style, recent_old_style):
        path.write_text("x")
    two_days_ago = time.time() - 2 * 86400
    os.utime(old_style, (two_days_ago, two_days_ago))
    with atomic.atomic_destination(str(tmp_path / "out.txt")) as temporary:
        assert len(os.path.basename(temporary)) < 30
        with open(temporary, "w", encoding="utf-8") as handle:
            handle.write("new")
    kept = [live.name, user.name, recent_old_style.name, "out.txt"]
    assert sorted(os.listdir(tmp_path)) == sorted(kept)


def _write_a_report_and_a_shapefile(folder, transaction):
    """``a.html`` and ``b.shp`` (with the ``b.dbf`` a shapefile writes beside it) in the
    transaction."""
    for name in ("a.html", "b.shp"):
        with atomic.atomic_destination(str(folder / name)) as temporary:
            with open(temporary, "w", encoding="utf-8") as handle:
                handle.write("new")
    with open(transaction.written_path(str(folder / "b.shp"))[:-4] + ".dbf", "w") as f:
        f.write("sidecar")


def test_a_transaction_commits_every_output_or_none(tmp_path):
    old = tmp_path / "a.html"
    old.write_text("old")
    with pytest.raises(OSError), atomic.OutputTransaction() as transaction:
        _write_a_report_and_a_shapefile(tmp_path, transaction)
        raise OSError(errno.ENOSPC, "No space left on device")
    assert os.listdir(tmp_path) == ["a.html"] and old.read_text() == "old"
    with atomic.OutputTransaction() as transaction:
        _write_a_report_and_a_shapefile(tmp_path, transaction)
        visible = [name for name in os.listdir(tmp_path) if not name.startswith(".")]
        assert visible == ["a.html"]  # nothing final before the commit
        transaction.commit()
    assert sorted(os.listdir(tmp_path)) == ["a.html", "b.dbf", "b.shp"]
    assert old.read_text() == "new"
