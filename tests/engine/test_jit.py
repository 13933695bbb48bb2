"""The first run says that it compiles the kernels; a kernel is compiled once."""

import numba
import numpy as np

from slopechange.engine.jit import first_compile_notice
from slopechange.engine.morphometry import morphometry


def test_the_notice_appears_only_before_any_kernel_is_compiled(tmp_path, monkeypatch):
    morphometry(np.random.default_rng(0).uniform(0, 3, (300, 3)), 1.0)  # cached now
    assert first_compile_notice() is None
    monkeypatch.setattr(numba.config, "CACHE_DIR", str(tmp_path))
    assert "compiled" in first_compile_notice()
    (tmp_path / "engine_0").mkdir()
    (tmp_path / "engine_0" / "grid._cell_runs-1.py311.nbi").write_bytes(b"")
    assert first_compile_notice() is None
