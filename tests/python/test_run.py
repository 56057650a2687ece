"""vdsim.run and the introspection functions against `vdsim run` / `vdsim models` on the same
config. A Python run calls the same simulate() with the same settings as the CLI, so every array
must equal the CLI's HDF5 run file bit for bit (np.array_equal, no tolerance)."""
import h5py
import numpy as np
import pytest

import vdsim
from conftest import ROOT

DEMO = ROOT / "configs/weinstock/poly552_damped.yaml"
# 2 s of the demo keeps the test short; the override goes through the same --set path.
SHORT = {"simulation.duration": "2 s"}


def read_run(path):
    with h5py.File(path, "r") as f:
        groups = {}
        for g in ("states", "outputs", "inputs"):
            groups[g] = (f[g][...], [n.decode() if isinstance(n, bytes) else n
                                     for n in f[g].attrs["names"]],
                         [u.decode() if isinstance(u, bytes) else u for u in f[g].attrs["units"]])
        meta = dict(f["meta"].attrs)
        events = (f["events/time"][...], [n.decode() if isinstance(n, bytes) else n
                                         for n in f["events/name"][...]],
                  f["events/direction"][...])
        return f["time"][...], groups, meta, events


def test_run_equals_cli_run_file(cli, tmp_path):
    out = tmp_path / "cli.h5"
    cli("run", DEMO, "-o", out, "--force", "-q", "--set", "simulation.duration=2 s")
    t, groups, meta, events = read_run(out)
    r = vdsim.run(DEMO, set=SHORT)
    assert r.status == "completed" and r.completed
    assert np.array_equal(r.time, t)
    for name, ch in (("states", r.states), ("outputs", r.outputs), ("inputs", r.inputs)):
        data, names, units = groups[name]
        assert ch.names == names and ch.units == units
        assert np.array_equal(ch.data, data), name
    assert list(r.events.name) == events[1]
    assert np.array_equal(r.events.time, events[0])
    assert r.samples == meta["samples"] and r.samples == len(t)
    assert r.t_reached == meta["t_reached"]
    assert r.model_type == meta["model_type"] and r.speed == meta["speed"]
    assert r.integrator == meta["integrator"]
    # Solver statistics of the same run are the same counts.
    with h5py.File(out, "r") as f:
        solver = dict(f["meta/solver"].attrs)
    for k in ("steps", "rhs_evaluations", "jacobian_evaluations", "error_test_failures"):
        assert r.statistics[k] == solver[k], k
    # A channel by name, with its unit.
    i = r.states.names.index("ws1.y")
    assert np.array_equal(r.states["ws1.y"], groups["states"][0][:, i])
    assert r.states.unit("ws1.y") == "m"
    assert r["ws1.y"] is not None and np.array_equal(r["time"], t)


def test_run_writes_the_same_run_file(cli, tmp_path):
    """run(output=...) writes the CLI's run file: same datasets, same /meta (but times)."""
    a, b = tmp_path / "cli.h5", tmp_path / "py.h5"
    cli("run", DEMO, "-o", a, "--force", "-q", "--set", "simulation.duration=1 s")
    r = vdsim.run(DEMO, set={"simulation.duration": "1 s"}, output=b)
    assert r.output == str(b)
    ta, ga, ma, _ = read_run(a)
    tb, gb, mb, _ = read_run(b)
    assert np.array_equal(ta, tb)
    for g in ga:
        assert np.array_equal(ga[g][0], gb[g][0]) and ga[g][1:] == gb[g][1:]
    for k in set(ma) | set(mb):
        if k in ("created", "wall_time"):
            continue
        assert k in ma and k in mb, k
        assert np.array_equal(np.asarray(ma[k]), np.asarray(mb[k])), k
    # An existing file is not replaced without force=True, as with the CLI.
    with pytest.raises(vdsim.Error, match="exists"):
        vdsim.run(DEMO, set={"simulation.duration": "1 s"}, output=b)
    vdsim.run(DEMO, set={"simulation.duration": "0.1 s"}, output=b, force=True)


def test_loads_equals_load(root):
    text = DEMO.read_text()
    a = vdsim.run(DEMO, set={"simulation.duration": "0.5 s"})
    b = vdsim.loads(text, name=str(DEMO), set={"simulation.duration": "0.5 s"}).run()
    assert np.array_equal(a.states.data, b.states.data)
    # Overrides as a list of --set strings are the same as a dict.
    c = vdsim.load(DEMO, set=["simulation.duration=0.5 s"]).run()
    assert np.array_equal(a.states.data, c.states.data)


def test_config_introspection(cli):
    cfg = vdsim.load(DEMO)
    assert cfg.model_type == "two_axle_vehicle"
    assert cfg.speed == pytest.approx(60 * 0.3048, rel=1e-15)  # 60 ft/s, exact factor
    assert "ws1.y" in cfg.states and "ws1.alignment" in cfg.inputs
    assert cfg.text == DEMO.read_text()


def test_models_and_parameters(cli):
    text = cli("models").stdout
    names = [m["name"] for m in vdsim.models()]
    assert names and all(n in text for n in names)
    for m in vdsim.models():
        assert m["summary"] in text
    for m in vdsim.models():
        p = vdsim.parameters(m["name"])
        text = cli("models", m["name"]).stdout
        assert p.text in text and str(p) == p.text
        lines = {l.split()[0]: l for l in text.splitlines()
                 if l.startswith("  ") and not l.startswith("    ") and not l.startswith("  (")}
        # Every parameter line of the CLI is parsed, with its unit and default.
        assert [q.key for q in p] == list(lines), m["name"]
        for q in p:
            line = lines[q.key]
            assert (f"[{q.unit}]" in line) == bool(q.unit)
            assert q.required == ("optional" not in line.split(":")[0])
            if q.default:
                assert f"default {q.default}" in line
    mass = [q for q in vdsim.parameters("two_axle_vehicle") if q.key == "body_mass"][0]
    assert mass.unit == "kg" and mass.required
    with pytest.raises(vdsim.InputError, match="unknown model type"):
        vdsim.parameters("no_such_model")


def test_linearise_is_the_analysis_linearisation(cli, tmp_path):
    """linearise() gives the matrices the FRF is built from: at a frequency f, C (jωI − A)⁻¹ B u
    + D u from the returned matrices must reproduce `vdsim frf` to solver round-off. Tolerance:
    both solve the same 14×14 complex system, by LU in Eigen and in LAPACK; the difference is a
    few ulps × the condition number (< 1e4 away from resonance-free poles here), so 1e-9 relative
    is ample and still catches a wrong matrix or a transposition (O(1) errors)."""
    cfg = vdsim.load(DEMO)
    lin = cfg.linearise()
    n = len(lin.states)
    assert lin.A.shape == (n, n) and lin.B.shape == (n, len(lin.inputs))
    assert lin.C.shape == (len(lin.outputs), n) and lin.D.shape == (len(lin.outputs), len(lin.inputs))
    assert lin.states == cfg.states and lin.speed == cfg.speed
    out = tmp_path / "frf.h5"
    cli("frf", DEMO, "--input", "ws1.alignment", "--outputs", "ws1.y,body.y",
        "--frequencies", "0.5:2:0.5", "-o", out, "--force")
    with h5py.File(out, "r") as f:
        data = f["frf/data"][...]
    j = lin.inputs.index("ws1.alignment")
    for row in data:
        w = 2 * np.pi * row[0]
        x = np.linalg.solve(1j * w * np.eye(n) - lin.A, lin.B[:, j])
        for k, name in enumerate(["ws1.y", "body.y"]):
            h = x[lin.states.index(name)]
            assert abs(abs(h) - row[2 + 2 * k]) <= 1e-9 * row[2 + 2 * k]
    # At another speed: the model rebuilt there (A depends on V through the creep terms).
    other = cfg.linearise(speed=30.0)
    assert other.speed == 30.0 and not np.array_equal(other.A, lin.A)


def test_read_profile(tmp_path):
    """read_profile reads a profile file as `type: file` does: distance and channels in SI."""
    mm = tmp_path / "p.csv"
    x = np.linspace(0.0, 10.0, 41)
    z = 3.0 * np.sin(x)  # mm
    mm.write_text("distance [m],left [mm],right [m]\n" +
                  "".join(f"{a!r},{b!r},{-b!r}\n" for a, b in zip(x, z)))
    p = vdsim.read_profile(mm)
    assert p.names == ["distance", "left", "right"] and p.units == ["m", "m", "m"]
    assert p.file_units == ["m", "mm", "m"]
    assert np.array_equal(p["distance"], x)
    # mm → m is one multiplication (or division) by 1000: within 1 ulp of either, so 2.3e-16
    # relative (one rounding) bounds it; a wrong factor is off by orders of magnitude.
    assert np.allclose(p["left"], z / 1000.0, rtol=2.3e-16, atol=0)
    assert np.array_equal(p["right"], -z)  # in m: SI, as written
    # A column without its unit is refused (it would be read as metres, silently), with the
    # file and line, as the CLI does.
    bare = tmp_path / "bare.csv"
    bare.write_text("distance [m],left\n0,1\n1,2\n")
    with pytest.raises(vdsim.InputError, match="has no unit") as e:
        vdsim.read_profile(bare)
    assert e.value.line == 1
    with pytest.raises(vdsim.Error, match="cannot open"):
        vdsim.read_profile(tmp_path / "none.csv")
