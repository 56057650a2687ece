"""Bad input raises vdsim.InputError carrying the position (file, line, column, key, message) of
every problem, the same problems the CLI reports for the same config (one config reader)."""
import pytest

import vdsim
from conftest import ROOT

BAD = ROOT / "tests/data/configs/bad_keys.yaml"
DEMO = ROOT / "configs/weinstock/poly552_damped.yaml"


def test_config_errors_carry_their_location(cli):
    with pytest.raises(vdsim.InputError) as info:
        vdsim.load(BAD)
    e = info.value
    assert isinstance(e, ValueError) and isinstance(e, vdsim.Error)
    by_key = {p.key: p for p in e.problems}
    assert len(e.problems) == 4
    p = by_key["model.parameters.conicty"]
    assert (p.file, p.line, p.column) == (str(BAD), 9, 5)
    assert "unknown key 'conicty'" in p.message and "conicity" in p.message
    p = by_key["model.parameters.wheelset_mass"]
    assert (p.line, p.column) == (12, 20) and "positive" in p.message
    assert by_key["model.parameters.rolling_radius"].line == 15
    assert by_key["model.parameters.conicity"].message.startswith("missing required key")
    # The first problem is also on the exception itself.
    assert (e.file, e.line, e.column, e.key, e.message) == tuple(e.problems[0])
    # The text is the CLI's message, word for word.
    stderr = cli("check", BAD, check=False).stderr
    assert str(e) in stderr


def test_override_errors():
    with pytest.raises(vdsim.InputError) as info:
        vdsim.load(DEMO, set={"speed": "fast"})
    assert any(p.key == "speed" for p in info.value.problems)
    with pytest.raises(vdsim.InputError) as info:
        vdsim.load(DEMO, set={"model.parameters.conicty": 0.3})
    assert any("conicty" in p.key or "conicty" in p.message for p in info.value.problems)


def test_yaml_text_errors_name_the_text():
    text = DEMO.read_text().replace("conicity: 0.4", "conicity: -0.4")
    with pytest.raises(vdsim.InputError) as info:
        vdsim.loads(text, name="my text")
    p = [p for p in info.value.problems if p.key == "model.parameters.conicity"][0]
    line = [i for i, l in enumerate(text.splitlines(), 1) if "conicity: -0.4" in l][0]
    assert p.file == "my text" and p.line == line
    with pytest.raises(vdsim.InputError) as info:
        vdsim.loads("model: [unclosed", name="broken")
    assert info.value.file == "broken" and info.value.line >= 1


def test_missing_file_and_bad_arguments(tmp_path):
    with pytest.raises(vdsim.InputError, match="cannot open"):
        vdsim.load(tmp_path / "none.yaml")
    cfg = vdsim.load(DEMO)
    with pytest.raises(vdsim.Error):
        cfg.frf([1.0], outputs=["no_such_state"])
    with pytest.raises(vdsim.InputError, match="phase"):
        cfg.frf([1.0], input="alignment+vertical", phase="ninety")
    with pytest.raises(vdsim.InputError):
        cfg.hunting([20.0, 30.0], mode="sideways")
    r = vdsim.run(DEMO, set={"simulation.duration": "0.05 s"})
    with pytest.raises(KeyError, match="ws1.y"):
        r.states["ws9.y"]
