"""The study functions against the CLI's HDF5 tables (`-o tables.h5`, one group per table with
`data`, `columns`, `units`) on the same config and the same speeds/frequencies. The CLI and the
module call the same library function (src/studies, src/io/iri_file.hpp), so the tables must be
equal bit for bit: np.array_equal (NaN == NaN) with no tolerance, and the same columns and units.

Speeds are given to the CLI as plain numbers (m/s), so the CLI adds no display-unit column; the
Python lists are computed as the CLI's range parser does (FROM + STEP·k in double)."""
import h5py
import numpy as np
import pytest

import vdsim
from conftest import ROOT

SAMPLE = ROOT / "configs/weinstock/poly552_sample.yaml"
NONLINEAR = ROOT / "configs/weinstock/poly552_nonlinear.yaml"


def cli_range(start, stop, step):
    """The CLI's FROM:TO:STEP (cli/table_output.cpp parse_range)."""
    n = int(np.floor((stop - start) / step * (1 + 1e-12)))
    return [start + step * k for k in range(n + 1)]


def read_tables(path):
    out = {}
    with h5py.File(path, "r") as f:
        for name, g in f.items():
            dec = lambda a: [x.decode() if isinstance(x, bytes) else str(x) for x in a]
            out[name] = (g["data"][...], dec(g.attrs["columns"]), dec(g.attrs["units"]),
                         {k: dec(g[k][...]) for k in g if k != "data"})
    return out


def assert_table_equal(table, stored):
    data, columns, units, text = stored
    assert table.columns == columns
    assert table.units == units
    assert table.data.shape == data.shape
    assert np.array_equal(table.data, data, equal_nan=True)
    if table.text_column:
        assert table.text == text[table.text_column]


def test_modes(cli, tmp_path):
    out = tmp_path / "modes.h5"
    cli("modes", SAMPLE, "--speeds", "5:60:5", "-o", out, "--force")
    stored = read_tables(out)
    modes, crossings = vdsim.modes(SAMPLE, cli_range(5.0, 60.0, 5.0))
    assert_table_equal(modes, stored["modes"])
    assert_table_equal(crossings, stored["crossings"])
    assert modes.unit("frequency_hz") == "Hz"
    rec = modes.records()
    assert rec.dtype.names[: len(modes.columns)] == tuple(modes.columns)


def test_critical_speed(cli, tmp_path):
    out = tmp_path / "vc.h5"
    p = cli("critical-speed", SAMPLE, "--linear", "--speeds", "5:70", "-o", out, "--force")
    stored = read_tables(out)
    step = (70.0 - 5.0) / 200  # FROM:TO without STEP: 200 intervals
    speeds = [5.0 + step * k for k in range(201)]
    r = vdsim.critical_speed(SAMPLE, speeds)
    assert_table_equal(r.crossings, stored["crossings"])
    assert_table_equal(r.summary, stored["critical_speed"])
    assert r.speed == stored["critical_speed"][0][0, 0]
    assert f"{r.speed:.6g} m/s" in p.stdout


def test_frf(cli, tmp_path):
    out = tmp_path / "frf.h5"
    cli("frf", SAMPLE, "--input", "alignment", "--outputs", "ws1.y,body.y,body.accel_y",
        "--frequencies", "0.1:5:0.1", "-o", out, "--force")
    t = vdsim.frf(SAMPLE, cli_range(0.1, 5.0, 0.1), input="alignment",
                  outputs=["ws1.y", "body.y", "body.accel_y"])
    assert_table_equal(t, read_tables(out)["frf"])
    # The phased sum of two channels (Chapman's road), with the phase as a quantity.
    road = ROOT / "configs/chapman/semitrailer_bode.yaml"
    out2 = tmp_path / "frf2.h5"
    cli("frf", road, "--input", "left+right", "--phase", "-90 deg", "--frequencies", "0.5:3:0.5",
        "-o", out2, "--force")
    t2 = vdsim.frf(road, cli_range(0.5, 3.0, 0.5), input="left+right", phase="-90 deg")
    assert_table_equal(t2, read_tables(out2)["frf"])


def test_hunting_bifurcation(cli, tmp_path):
    out = tmp_path / "hunting.h5"
    args = ["--speeds", "28:32:2", "--settle", "2", "--measure", "1"]
    cli("hunting", NONLINEAR, *args, "-o", out, "--force")
    stored = read_tables(out)
    t = vdsim.hunting(NONLINEAR, cli_range(28.0, 32.0, 2.0), settle=2, measure=1)
    assert set(t) == set(stored)
    for name in t:
        assert_table_equal(t[name], stored[name])


def test_iri(cli, tmp_path):
    profile = ROOT.parent / "shared/refdata/iri/en13036-5_low_dx0.05.txt"
    if not profile.exists():
        pytest.skip("needs ../shared/refdata")  # the suite runs beside ../shared
    out = tmp_path / "iri.csv"
    p = cli("iri", profile, "--dx", "0.25 m", "--csv", out, "--force")
    r = vdsim.iri(profile, dx=0.25)
    # The CLI writes this table only as CSV, with 12 significant digits (iostream precision
    # 12 = printf %.12g): the module's table printed the same way must give the same text.
    lines = [l for l in out.read_text().splitlines() if l and not l.startswith("#")]
    assert lines[0] == ",".join(f"{c} [{u}]" if u else c for c, u in zip(r.table.columns,
                                                                           r.table.units))
    rows = [",".join(f"{v:.12g}" for v in row) for row in r.table.data]
    assert rows == lines[1:]
    for ch, v in r.iri.items():
        assert f"overall IRI {ch}: {v:.6f} m/km" in p.stdout
    assert r.dx == 0.25


@pytest.mark.parametrize("mode", ["bisection", "ramp-up"])
def test_hunting_other_modes(cli, tmp_path, mode):
    out = tmp_path / "hunting.h5"
    cli("hunting", NONLINEAR, "--mode", mode, "--speeds", "24:34:5", "--settle", "2",
        "--measure", "1", "-o", out, "--force")
    stored = read_tables(out)
    t = vdsim.hunting(NONLINEAR, cli_range(24.0, 34.0, 5.0), mode=mode, settle=2, measure=1)
    assert set(t) == set(stored)
    for name in t:
        assert_table_equal(t[name], stored[name])
