"""Scenarios from Python: the CLI's reader, overrides and messages."""

import math

import pytest

import packsim
from packsim._toml import toml_value
from conftest import HSP


def test_load_applies_overrides_as_set_does():
    s = packsim.Scenario.load(HSP, overrides={"feed.batch": 5, "particles.count": 40, "container.kind": "box"})
    settings = s.settings
    assert settings["feed"]["batch"] == 5
    assert settings["particles"]["count"] == 40
    assert settings["container"]["kind"] == "box"
    assert s.overrides == {"feed.batch": 5, "particles.count": 40, "container.kind": "box"}


def test_with_overrides_keeps_the_earlier_ones():
    s = packsim.Scenario.load(HSP, overrides={"feed.batch": 5}).with_overrides({"seed": 9})
    assert s.settings["feed"]["batch"] == 5 and s.settings["seed"] == 9


def test_from_toml_reads_text():
    text = HSP.read_text()
    s = packsim.Scenario.from_toml(text, name="mine.toml", overrides={"particles.count": 12})
    assert s.settings["particles"]["count"] == 12
    assert s.name == "mine.toml"


def test_to_toml_is_the_resolved_scenario_of_a_run(small_run_dir):
    s = packsim.Scenario.load(HSP, overrides={"particles.count": 30})
    assert s.to_toml() == (small_run_dir / "scenario.resolved.toml").read_text()


def test_syntax_error_raises_input_error_with_file_line_column():
    with pytest.raises(packsim.InputError) as e:
        packsim.Scenario.from_toml("seed = 1\n[particles]\ncount = = 3\n", name="broken.toml")
    assert str(e.value).startswith("broken.toml:3:")
    assert e.value.problems[0]["file"] == "broken.toml"
    assert e.value.problems[0]["line"] == 3
    assert e.value.problems[0]["column"] > 0
    assert isinstance(e.value, ValueError)


def test_unknown_key_names_the_key_and_a_suggestion():
    with pytest.raises(packsim.InputError) as e:
        packsim.Scenario.load(HSP, overrides={"feed.bach": 2})
    assert "feed.bach" in str(e.value) and "batch" in str(e.value)
    assert e.value.problems[0]["file"] == "--set"


def test_range_error_is_found_by_validate_with_its_location(tmp_path):
    path = tmp_path / "neg.toml"
    path.write_text(HSP.read_text().replace("diameter = 0.005", "diameter = -0.005"))
    s = packsim.Scenario.load(path)  # reading checks syntax and types only, as the CLI's reader
    with pytest.raises(packsim.InputError) as e:
        s.validate()
    line = next(i for i, l in enumerate(path.read_text().splitlines(), 1) if l.startswith("diameter"))
    problem = next(p for p in e.value.problems if p["key"] == "particles.diameter")
    assert (problem["file"], problem["line"]) == (str(path), line)
    assert f"{path}:{line}:" in str(e.value)


def test_the_message_is_the_one_the_cli_prints(tmp_path):
    from conftest import cli
    path = tmp_path / "neg.toml"
    path.write_text(HSP.read_text().replace("diameter = 0.005", "diameter = -0.005"))
    printed = cli("validate", path, check=False)
    assert printed.returncode == 2
    with pytest.raises(packsim.InputError) as e:
        packsim.Scenario.load(path).validate()
    assert str(e.value) + "\n" == printed.stderr


@pytest.mark.parametrize("value, text", [
    (True, "true"), (False, "false"), (5, "5"), (0.1, "0.1"), (1e-05, "1e-05"), (2.0, "2.0"),
    (math.inf, "inf"), ("box", '"box"'), ('a"b', '"a\\"b"'), ([1, 2.5], "[1, 2.5]"),
])
def test_python_values_become_toml(value, text):
    assert toml_value(value) == text


def test_numpy_scalars_become_toml():
    import numpy as np
    assert toml_value(np.int64(3)) == "3"
    assert toml_value(np.float64(0.25)) == "0.25"
    assert toml_value(np.bool_(True)) == "true"
