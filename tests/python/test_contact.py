"""vdsim.contact() against `vdsim contact SPEC --csv --conicity-csv` on the Manchester S1002 /
UIC60 pair. Both call io::contact_study (src/io/profile_geometry_config.hpp), so the module's
doubles, printed with the digits the CLI's CSV gives each column, must be the CSV's text
exactly: string equality of the formatted value, i.e. |module - CSV| <= half a unit of the
CSV's last printed digit, the whole rounding the CSV applies and nothing more. An empty CSV
cell (a wheel with fewer than two contact points) must be NaN in the module.

One sweep of 2001 shifts takes about a second; the CLI runs once and the module once (module-
scoped fixtures), plus a small 201-shift sweep from YAML text."""
import csv
import re

import numpy as np
import pytest

import vdsim
from conftest import ROOT

SPEC = ROOT / "configs/contact/manchester_s1002_uic60.yaml"


def csv_digits(j):
    """The significant digits the CLI's --csv prints in column j (src/cli/contact_command.cpp
    write_csv): 9, the potential 12; per contact point 9, the ellipse semi-axes 6, Kalker 5."""
    if j < 11:
        return 12 if j == 8 else 9
    k = (j - 11) % 13
    return 9 if k < 8 else 6 if k < 10 else 5


def fmt_g(v, digits):
    """C++ fmt's {:.Ng} (printf %.Ng): the same text as Python's format(v, ".Ng")."""
    return format(v, f".{digits}g")


@pytest.fixture(scope="module")
def cli_out(cli, tmp_path_factory):
    d = tmp_path_factory.mktemp("contact")
    p = cli("contact", SPEC, "--csv", d / "t.csv", "--conicity-csv", d / "c.csv")
    read = lambda f: list(csv.reader(open(f, newline="")))
    return read(d / "t.csv"), read(d / "c.csv"), p.stdout


@pytest.fixture(scope="module")
def result():
    return vdsim.contact(SPEC)


def assert_matches_csv(table, rows, digits):
    header, body = rows[0], rows[1:]
    assert [f"{c} [{u}]" for c, u in zip(table.columns, table.units)] == header
    assert table.data.shape == (len(body), len(header))
    for i, row in enumerate(body):
        for j, cell in enumerate(row):
            v = table.data[i, j]
            if cell == "":
                assert np.isnan(v), (i, header[j])
            else:
                assert fmt_g(v, digits(j)) == cell, (i, header[j], v, cell)


def test_shift_table_is_the_cli_csv(result, cli_out):
    assert_matches_csv(result.shifts, cli_out[0], csv_digits)
    t = result.shifts
    assert t.unit("delta_r") == "m" and t.unit("left1_normal_force") == "N"
    assert len(t["y"]) == 2001 and t["y"][1000] == 0.0
    # Two-point contact somewhere (the count may exceed the two points tabulated), and NaN
    # stands for an absent second point.
    two = t["points_left"] >= 2
    assert two.any() and not np.isnan(t["left2_s_wheel"][two]).any()
    assert np.isnan(t["left2_s_wheel"][~two]).all()


def test_conicity_table_is_the_cli_csv(result, cli_out):
    assert_matches_csv(result.conicity, cli_out[1], lambda j: 6)
    assert result.conicity.columns == ["amplitude", "harmonic", "kinematic"]


def test_centred_values_are_the_cli_printout(result, cli_out):
    out = cli_out[2]
    kg = re.search(r"kg = (\S+) N/m \(normals\), (\S+) N/m \(potential\)", out)
    assert fmt_g(result.kg, 4) == kg.group(1)
    assert fmt_g(result.centred["kg_potential"], 4) == kg.group(2)
    assert fmt_g(result.k_psi, 4) == re.search(r"k_psi = (\S+) N m/rad", out).group(1)
    assert f"{result.tan_gamma_e_3mm:.4f}" == re.search(r"at 3 mm = (\S+)", out).group(1)
    r0 = re.search(r"rolling radius\s+(\S+) mm", out).group(1)
    assert f"{result.centred['rolling_radius'] * 1e3:.3f}" == r0
    # tan γe at 3 mm is the conicity table's harmonic value at 3 mm (its 12th row, 0.25 mm steps).
    assert result.conicity.data[11, 0] == pytest.approx(3e-3, abs=1e-15)
    assert result.conicity["harmonic"][11] == result.tan_gamma_e_3mm


def test_yaml_text_and_overrides(result):
    # The text named as the spec file (relative profile paths resolve beside it), with the
    # shifts cut to ±1 mm by an override: the same y grid, so the same centred contact point.
    small = vdsim.contact(SPEC.read_text(), set={"shifts.max": "1 mm"}, name=str(SPEC))
    assert len(small.shifts["y"]) == 201
    assert small.centred["rolling_radius"] == result.centred["rolling_radius"]
    assert small.centred["contact_angle"] == result.centred["contact_angle"]


def test_bad_key_names_file_and_line(tmp_path):
    text = SPEC.read_text().replace("gauge_depth:", "gauge_dept:")
    line = [i for i, l in enumerate(text.splitlines(), 1) if l.startswith("gauge_dept:")][0]
    bad = tmp_path / "bad.yaml"
    bad.write_text(text.replace("profiles/", str(SPEC.parent / "profiles") + "/"))
    with pytest.raises(vdsim.InputError) as info:
        vdsim.contact(bad)
    e = info.value
    assert (e.file, e.line, e.key) == (str(bad), line, "gauge_dept")
    assert "unknown key 'gauge_dept'" in e.message
    with pytest.raises(vdsim.InputError, match="cannot open"):
        vdsim.contact(tmp_path / "none.yaml")
