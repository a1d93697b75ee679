"""The one table of run settings (bridge/config.py): the flags, the config file's keys and their
type checks, and the help texts' defaults all come from ``RunSettings``' fields."""
from __future__ import annotations

import argparse
import dataclasses
import math

import pytest

from posebridge import config as cfgmod
from posebridge.config import ConfigError, RunSettings
from posebridge.errors import UserError
from posebridge.run import add_run_arguments


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser()
    add_run_arguments(p)
    return p


def _actions() -> dict[str, argparse.Action]:
    return {a.dest: a for a in _parser()._actions if a.dest != "help"}


def test_every_field_has_one_flag_and_every_flag_one_field():
    fields = [f.name for f in dataclasses.fields(RunSettings)]
    actions = _actions()
    assert list(actions) == fields      # the same settings, in the same order (--help's order)
    for name, a in actions.items():
        assert a.default is None, name   # "not given": the config file's value applies
        assert len(a.option_strings) == 1 and a.option_strings[0].startswith("--"), name


def test_every_field_but_config_is_a_key_with_its_types():
    assert set(cfgmod.KEYS) == {f.name for f in dataclasses.fields(RunSettings)} - {"config"}
    # The types a file may give follow the fields' annotations: numbers take a TOML integer too.
    assert cfgmod.KEYS["speed"] == (int, float) and cfgmod.KEYS["camera_pitch"] == (int, float)
    assert cfgmod.KEYS["threads"] == (int,) and cfgmod.KEYS["mirror"] == (bool,)
    assert cfgmod.KEYS["vmc"] == (list,) and cfgmod.KEYS["token"] == (str,)
    assert cfgmod.KEYS["vmc_in"] == (str, int)       # a port alone: vmc-in = 39540


@pytest.mark.parametrize("name", [f.name for f in dataclasses.fields(RunSettings) if f.name != "config"])
def test_a_wrong_toml_type_is_one_line_naming_the_key(tmp_path, name):
    """For every key: a value of the wrong type is refused in one line that names the key as
    written and what it must be; a value of the right type reaches the settings."""
    key = name.replace("_", "-")
    types = cfgmod.KEYS[name]
    wrong = '{ a = 1 }' if str in types or list in types else '"text"'
    cfg = tmp_path / "c.toml"
    cfg.write_text(f"{key} = {wrong}\n")
    with pytest.raises(ConfigError) as e:
        cfgmod.resolve(_parser().parse_args(["--config", str(cfg)]))
    msg = str(e.value)
    assert f"setting '{key}' must be " in msg and "\n" not in msg and isinstance(e.value, UserError)
    right = {bool: "true", int: "2", str: '"camera:1"', list: '["127.0.0.1:9"]'}[types[-1] if types != (int, float)
                                                                              else int]
    cfg.write_text(f"{key} = {right}\n")
    got = getattr(cfgmod.resolve(_parser().parse_args(["--config", str(cfg)])), name)
    want = {"true": True, "2": 2, '"camera:1"': "camera:1", '["127.0.0.1:9"]': ["127.0.0.1:9"]}[right]
    if name == "record":              # paths in a file are the file's folder's
        want = [str(tmp_path.resolve() / "127.0.0.1:9")]
    assert got == want and type(got) is (float if float in types else type(want)), (name, got)


def test_flags_override_the_file_for_every_field(tmp_path):
    """A flag given beats the file; a flag left out leaves the file's value."""
    cfg = tmp_path / "c.toml"
    cfg.write_text('speed = 2\nmirror = true\nhands = false\nvmc = ["127.0.0.1:1"]\n')
    s = cfgmod.resolve(_parser().parse_args(["--config", str(cfg), "--speed", "0.5", "--vmc", "127.0.0.1:2"]))
    assert (s.speed, s.mirror, s.hands, s.vmc) == (0.5, True, False, ["127.0.0.1:2"])


def test_help_shows_the_fields_defaults():
    """The defaults in --help are the fields' own, derived from them (not written twice)."""
    actions = _actions()
    d = RunSettings()
    assert f"(default {d.vmc[0]})" in actions["vmc"].help
    assert f"(default {d.ws})" in actions["ws"].help
    assert f"(default {d.speed})" in actions["speed"].help
    assert f"default {d.camera_fov:g}," in actions["camera_fov"].help
    assert f"(default {d.log_interval:g}, 0 = off)" in actions["log_interval"].help
    assert f", default {d.smoothing_lag})" in actions["smoothing_lag"].help
    assert "{" not in "".join(a.help for a in actions.values())    # no template left unfilled


def test_the_flags_spellings_come_from_the_fields():
    actions = _actions()
    assert actions["hands"].option_strings == ["--no-hands"] and actions["hands"].const is False
    assert actions["no_vmc"].option_strings == ["--no-vmc"] and actions["no_vmc"].const is True
    assert actions["record"].option_strings == ["--record"] and isinstance(actions["record"], argparse._AppendAction)
    assert actions["smoothing_lag"].type is int and actions["speed"].type is float
    assert actions["root"].choices == ("relative", "absolute")
    p = _parser()
    assert p.parse_args(["--no-hands", "--smoothing-lag", "2"]).hands is False
    with pytest.raises(SystemExit):
        p.parse_args(["--root", "sideways"])


def test_convert_takes_the_shared_settings_with_the_tables_defaults():
    from posebridge.convert import add_convert_arguments
    p = argparse.ArgumentParser()
    add_convert_arguments(p)
    args = p.parse_args(["in.landmarks.jsonl", "-o", "out.vrma"])
    d = RunSettings()
    for name in (*cfgmod.WORLD_SETTINGS, "smoothing_lag", "smoothing_strength", "no_smoothing", "threads"):
        assert getattr(args, name) == getattr(d, name), name
    assert math.isclose(p.parse_args(["i", "-o", "o.vrma", "--camera-fov", "75"]).camera_fov, 75.0)
    helps = {a.dest: a.help for a in p._actions}
    assert helps["camera_fov"] == _actions()["camera_fov"].help     # one text for both commands


#: Each value rule of the table, as CONTRACT.md's command line states it: (setting, refused values,
#: accepted values). The refusal names the flag, from a flag and from a config file alike.
VALUE_RULES = [
    ("speed", [0, -1, 1e-4, 2000.0, math.nan], [1e-3, 1.0, 1e3]),
    ("fps", [0, -5.0], [0.5, 30.0]),
    ("duration", [0, -1.0], [0.1, 3600.0]),
    ("log_interval", [-1.0, math.inf, math.nan], [0.0, 5.0]),
]


def _toml_number(v: float) -> str:
    return {math.inf: "inf", -math.inf: "-inf"}.get(v, "nan" if math.isnan(v) else repr(float(v)))


@pytest.mark.parametrize("name,bad,good", VALUE_RULES, ids=[r[0] for r in VALUE_RULES])
def test_the_tables_value_rules_hold_for_flags_and_files(tmp_path, name, bad, good):
    """Every setting with a value rule (and only those in VALUE_RULES) is checked once the layers
    are merged: a bad value is one line naming the flag, whether a flag or the file gave it."""
    flag = "--" + name.replace("_", "-")
    cfg = tmp_path / "c.toml"
    for v in bad:
        cfg.write_text(f"{name.replace('_', '-')} = {_toml_number(v)}\n")
        for argv in ([flag, str(v)], ["--config", str(cfg)]):
            with pytest.raises(UserError) as e:
                cfgmod.resolve(_parser().parse_args(argv))
            assert str(e.value).startswith(flag) and "\n" not in str(e.value), (argv, str(e.value))
    for v in good:
        assert getattr(cfgmod.resolve(_parser().parse_args([flag, str(v)])), name) == v
    checked = {n for n, e in cfgmod.TABLE.items() if e.spelling.check}
    assert checked == {r[0] for r in VALUE_RULES}
