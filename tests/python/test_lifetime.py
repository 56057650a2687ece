"""Reference counts and lifetimes: results own their arrays (NumPy arrays over the engine's
buffers, freed with the last view), configs outlive nothing they lend, and 1000 runs do not
grow the process."""
import gc
import sys

import numpy as np

import vdsim
from conftest import ROOT

TINY = ROOT / "configs/weinstock/r42_kinematic_wheelset.yaml"
# 0.5 s at 0.005 s: 101 samples of 1 + 2 states + outputs + inputs, a few ms a run.
SET = {"simulation.duration": "0.5 s"}


def rss_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * 4096


def test_arrays_outlive_their_result_and_config():
    cfg = vdsim.load(TINY, set=SET)
    r = cfg.run()
    y = r.states["ws.y"]
    data = r.states.data
    expected = data.copy()
    del r, cfg
    gc.collect()
    # The views keep the buffer alive (the capsule frees it with the last reference).
    assert np.array_equal(data, expected) and np.array_equal(y, expected[:, 0])
    assert not data.flags.writeable
    # No reference cycles or extra references held by the module: only ours (and getrefcount's).
    r2 = vdsim.run(TINY, set=SET)
    t = r2.time
    assert sys.getrefcount(t) == 3  # t, r2.time, the argument


def test_no_leak_over_1000_runs():
    cfg = vdsim.load(TINY, set=SET)
    for _ in range(50):  # warm up the allocator and NumPy's caches
        cfg.run()
    gc.collect()
    before = rss_bytes()
    per_run = 0
    for _ in range(1000):
        r = cfg.run()
        per_run = r.states.data.nbytes + r.outputs.data.nbytes + r.inputs.data.nbytes + r.time.nbytes
        del r
    gc.collect()
    growth = rss_bytes() - before
    # A leak of one run's arrays per run would grow RSS by 1000 × per_run (≈ 5 MB here);
    # allowing a quarter of that catches it while leaving room for allocator fragmentation.
    print(f"RSS growth over 1000 runs: {growth / 1e6:.2f} MB (one run's arrays: {per_run} B)")
    assert per_run * 1000 > 4e6
    assert growth < 0.25 * per_run * 1000


def test_no_leak_over_1000_loads_and_failed_loads():
    text = TINY.read_text()
    for _ in range(50):
        vdsim.loads(text, set=SET)
    gc.collect()
    before = rss_bytes()
    for i in range(1000):
        vdsim.loads(text, set=SET)
        try:
            vdsim.loads(text, set={"speed": "fast"})
        except vdsim.InputError:
            pass
    gc.collect()
    growth = rss_bytes() - before
    print(f"RSS growth over 1000 loads + 1000 failed loads: {growth / 1e6:.2f} MB")
    # A config holds the text (~0.9 kB) and the model; leaking either per load is ≥ 1 MB.
    assert growth < 1e6


def test_runs_in_threads_equal_serial_runs():
    """The GIL is released while the engine runs, so threads run cases in parallel; one config
    is shared (immutable) and each run has its own integrator, so the results equal serial runs
    bit for bit."""
    from concurrent.futures import ThreadPoolExecutor
    speeds = ["50 mph", "60 mph", "70 mph", "80 mph"]
    configs = [vdsim.load(TINY, set={**SET, "speed": v}) for v in speeds]
    serial = [c.run().states.data for c in configs]
    with ThreadPoolExecutor(max_workers=2) as pool:
        threaded = list(pool.map(lambda c: c.run().states.data, configs))
    for a, b in zip(serial, threaded):
        assert np.array_equal(a, b)
    shared = configs[0]
    with ThreadPoolExecutor(max_workers=2) as pool:
        again = list(pool.map(lambda _: shared.run().states.data, range(4)))
    assert all(np.array_equal(a, serial[0]) for a in again)
