"""The extraction cache of validation/cosim.py: processes that end without their exit handlers
(pool workers are ended by a signal) leave nothing behind, one FMU build is extracted once,
racing or failing fills leave no partial folder, and unused entries are pruned."""
import os
import subprocess
import sys
import time

import pytest

import cosim

ROOT = cosim.ROOT

# A process that opens an instance and ends without running its exit handlers, like a pool worker.
CHILD = """
import os, sys
sys.path.insert(0, {validation!r})
import cosim
s = cosim.Slave(cosim.fmu_path("RackForceObserver"), "child")
s.step(1e-3)
os._exit(0)
"""


@pytest.fixture
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv("EPS_FMU_CACHE", str(tmp_path / "cache"))
    cosim.cleanup()
    yield tmp_path / "cache"
    cosim.cleanup()


def test_processes_that_skip_their_exit_handlers_share_one_extraction(cache, tmp_path):
    if not cosim.fmu_path("RackForceObserver").is_file():
        pytest.skip("FMUs not built (make fmus)")
    env = dict(os.environ, TMPDIR=str(tmp_path / "tmp"))
    (tmp_path / "tmp").mkdir()
    code = CHILD.format(validation=str(ROOT / "validation"))
    for _ in range(3):
        subprocess.run([sys.executable, "-c", code], env=env, check=True, timeout=60)
    entries = sorted(p.name for p in cache.iterdir())
    assert len(entries) == 1 and entries[0].startswith("RackForceObserver-"), entries
    assert list((tmp_path / "tmp").iterdir()) == [], "a process left a temporary folder"


def test_a_new_build_of_the_same_file_is_extracted_again(cache, tmp_path):
    src = cosim.fmu_path("RackForceObserver")
    if not src.is_file():
        pytest.skip("FMUs not built (make fmus)")
    fmu = tmp_path / "RackForceObserver.fmu"
    fmu.write_bytes(src.read_bytes())
    first = cosim._extracted(fmu)[1]
    fmu.write_bytes(src.read_bytes() + b"\0")  # another build: other bytes, same path
    os.utime(fmu, ns=(time.time_ns() + 10**9,) * 2)
    second = cosim._extracted(fmu)[1]
    assert first != second


def test_a_failing_fill_leaves_no_partial_folder_and_raises(cache):
    def fill(d):
        (d / "half").write_text("x")
        raise ValueError("disk full")

    with pytest.raises(ValueError, match="disk full"):
        cosim.cached_dir("k1", fill)
    assert list(cache.iterdir()) == []


def test_a_lost_race_keeps_the_winners_folder(cache):
    def fill_and_race(d):
        (d / "mine").write_text("loser")
        winner = cache / "k2"
        winner.mkdir()
        (winner / "theirs").write_text("winner")

    got = cosim.cached_dir("k2", fill_and_race)
    assert sorted(p.name for p in got.iterdir()) == ["theirs"]
    assert [p.name for p in cache.iterdir()] == ["k2"]


def test_entries_unused_for_the_keep_time_are_pruned_and_used_ones_kept(cache):
    old = cosim.cached_dir("old", lambda d: (d / "f").write_text("1"))
    used = cosim.cached_dir("used", lambda d: (d / "f").write_text("2"))
    dead = cache / ".partial-dead"
    dead.mkdir()
    past = time.time() - cosim.CACHE_KEEP_S - 60
    for p in (old, used):
        os.utime(p, (past, past))
    os.utime(dead, (time.time() - 7200,) * 2)
    assert cosim.cached_dir("used", lambda d: pytest.fail("filled again")) == used  # a use touches it
    cosim.cached_dir("new", lambda d: (d / "f").write_text("3"))
    assert sorted(p.name for p in cache.iterdir()) == ["new", "used"]
