"""The benchmarks' command lines: every option explains itself, and the default footage ships inside
the repository (issue 12: a clone or an install has only what the repository holds). Speed itself is never
asserted here: the benchmarks measure it."""
from __future__ import annotations

import argparse
from pathlib import Path

import pytest

from posebridge.bench import inference as bench_inference, outputs as bench_outputs, pipeline as bench_pipeline, \
    recording as bench_recording, solver as bench_solver

ROOT = Path(__file__).resolve().parents[1]
BENCHES = {"inference": bench_inference, "pipeline": bench_pipeline, "vrma": bench_recording,
           "outputs": bench_outputs, "solver": bench_solver}


def _help(module, monkeypatch, capsys) -> tuple[list[argparse.Action], str]:
    """The options ``module.main`` declares and its --help text (argparse exits 0 after printing)."""
    actions: list[argparse.Action] = []
    add = argparse.ArgumentParser.add_argument

    def recording(self, *args, **kw):
        actions.append(add(self, *args, **kw))
        return actions[-1]

    monkeypatch.setattr(argparse.ArgumentParser, "add_argument", recording)
    with pytest.raises(SystemExit) as info:
        module.main(["--help"])
    assert info.value.code == 0
    return actions, capsys.readouterr().out


@pytest.mark.parametrize("name", list(BENCHES))
def test_every_bench_option_has_a_help_text(name, monkeypatch, capsys):
    actions, text = _help(BENCHES[name], monkeypatch, capsys)
    assert text.startswith(f"usage: posebridge bench {name}")
    options = [a for a in actions if not isinstance(a, argparse._HelpAction)]
    assert options and all(a.help and a.help.strip() for a in options), [a.dest for a in options if not a.help]


@pytest.mark.parametrize("name, flag", [("inference", "video"), ("pipeline", "--video")])
def test_default_footage_ships_inside_the_repository(name, flag, monkeypatch, capsys):
    actions, text = _help(BENCHES[name], monkeypatch, capsys)
    default = Path(next(a for a in actions if flag in (a.dest, *a.option_strings)).default)
    assert default.resolve() == (ROOT / "recordings" / "pose_squats.mp4").resolve() and default.is_file()
    assert "pose_squats.mp4" in text.replace("\n", "").replace(" ", "")   # --help says what the default is
