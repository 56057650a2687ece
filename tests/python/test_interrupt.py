"""Ctrl-C during run(): Python's own SIGINT handler runs (polled from the engine's per-sample
hook, no second handler), the run stops at the next sample like the CLI's, and
vdsim.Interrupted (a KeyboardInterrupt) carries the partial result, marked "interrupted", with
the HDF5 file marked the same way."""
import os
import signal
import threading
import time

import h5py
import numpy as np
import pytest

import vdsim
from conftest import ROOT

DEMO = ROOT / "configs/weinstock/poly552_damped.yaml"
# Far too long to finish before the signal, short enough that a missed signal fails the test
# in seconds rather than hanging it: the demo simulates ~1500 s per wall second without a file.
LONG = {"simulation.duration": "3000 s"}


@pytest.fixture(autouse=True)
def python_sigint_handler():
    """Python's own handler, whatever the test runner inherited (an ignored SIGINT stays
    ignored by Python at start-up)."""
    old = signal.signal(signal.SIGINT, signal.default_int_handler)
    yield
    signal.signal(signal.SIGINT, old)


def signal_after(seconds, sig=signal.SIGINT):
    t = threading.Timer(seconds, os.kill, args=(os.getpid(), sig))
    t.start()
    return t


def test_ctrl_c_interrupts_a_run(tmp_path):
    out = tmp_path / "run.h5"
    cfg = vdsim.load(DEMO, set=LONG)
    timer = signal_after(0.3)
    start = time.monotonic()
    with pytest.raises(vdsim.Interrupted) as info:
        cfg.run(output=out)
    elapsed = time.monotonic() - start
    timer.join()
    assert isinstance(info.value, KeyboardInterrupt)
    r = info.value.result
    assert r.status == "interrupted" and not r.completed
    assert "interrupted" in r.stop_reason
    assert 1 < r.samples < 300001 and len(r.time) == r.samples
    assert r.time[-1] == r.t_reached < r.t_end
    assert r.states.data.shape == (r.samples, len(r.states.names))
    # Stopped promptly: the poll is every 20 ms of wall time (generous bound for a loaded CI).
    assert elapsed < 30
    with h5py.File(out, "r") as f:
        meta = f["meta"].attrs
        status = meta["status"]
        assert (status.decode() if isinstance(status, bytes) else status) == "interrupted"
        assert meta["samples"] == r.samples
        assert np.array_equal(f["states"][...], r.states.data)


def test_a_handler_that_does_not_raise_lets_the_run_go_on():
    """The user's SIGINT handler is the one that runs (there is no second one): one that only
    counts does not stop the run."""
    seen = []
    old = signal.signal(signal.SIGINT, lambda s, f: seen.append(s))
    try:
        timer = signal_after(0.05)
        r = vdsim.run(DEMO, set={"simulation.duration": "600 s"})
        timer.join()
    finally:
        signal.signal(signal.SIGINT, old)
    assert r.completed and seen == [signal.SIGINT]


def test_an_exception_from_a_handler_stops_the_run_and_keeps_the_result():
    def handler(s, f):
        raise RuntimeError("stop here")
    old = signal.signal(signal.SIGINT, handler)
    try:
        timer = signal_after(0.2)
        with pytest.raises(RuntimeError, match="stop here") as info:
            vdsim.run(DEMO, set=LONG)
        timer.join()
    finally:
        signal.signal(signal.SIGINT, old)
    assert info.value.result.status == "interrupted"
