"""The ``posebridge`` entry point: help for every command, --version, and one exit status (2) for
errors the user can fix, each told in one line (issue 12, item 8).

The commands and the version are checked against what the issue names and what pyproject.toml
says, not against the code's own tables.
"""
from __future__ import annotations

import subprocess
import sys
import tomllib
from importlib import metadata
from pathlib import Path

import pytest

from posebridge import cli

ROOT = Path(__file__).resolve().parents[1]
COMMANDS = ["run", "convert", "bench", "models", "vmc"]


def posebridge(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "posebridge.cli", *args], capture_output=True, text=True,
                          cwd=ROOT, timeout=120)


def test_help_lists_every_command_with_a_line_each(capsys):
    assert cli.main(["--help"]) == 0
    out = capsys.readouterr().out
    for name in COMMANDS:
        line = next((ln for ln in out.splitlines() if ln.split()[:1] == [name]), None)
        assert line and len(line.split()) > 2, (name, out)        # the name, then what it does
    assert cli.main([]) == 2 and "convert" in capsys.readouterr().err   # no command: the help, as an error


def test_version_is_the_distributions():
    pyproject = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    try:
        expected = metadata.version("posebridge")
    except metadata.PackageNotFoundError:
        expected = pyproject["version"]
    p = posebridge("--version")
    assert p.returncode == 0 and p.stdout == f"posebridge {expected}\n" and p.stderr == ""


def test_version_from_a_checkout_that_is_not_installed(monkeypatch, tmp_path):
    def missing(name):
        raise metadata.PackageNotFoundError(name)

    monkeypatch.setattr(metadata, "version", missing)
    assert cli.version() == tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["version"]
    other = tmp_path / "pyproject.toml"           # somebody else's project is not ours
    other.write_text('[project]\nname = "other"\nversion = "9.9"\n')
    assert cli.version(other) == "unknown" and cli.version(tmp_path / "none.toml") == "unknown"


@pytest.mark.parametrize("group, subcommands", [("bench", ["solver", "inference", "outputs", "vrma", "pipeline"]),
                                                ("models", ["install"]), ("vmc", ["monitor"])])
def test_group_help_lists_its_commands(group, subcommands):
    p = posebridge(group, "--help")
    assert p.returncode == 0 and p.stderr == "", p.stderr
    assert all(s in p.stdout for s in subcommands), p.stdout


@pytest.mark.parametrize("argv", [["models", "install", "--help"], ["vmc", "monitor", "--help"],
                                  ["run", "--help"], ["convert", "--help"]])
def test_subcommand_help(argv, capsys):
    assert cli.main(argv) == 0
    assert capsys.readouterr().out.startswith(f"usage: posebridge {' '.join(argv[:-1])}")


@pytest.mark.parametrize("argv, needle", [
    (["frobnicate"], "unknown command 'frobnicate'"),
    (["run", "--no-such-flag"], "unrecognized arguments: --no-such-flag"),
    (["convert"], "required"),
    (["convert", "missing.landmarks.jsonl", "-o", "out.pose.jsonl"], "missing.landmarks.jsonl"),
    (["bench"], "bench needs a command"),
    (["bench", "nope"], "unknown bench command 'nope'"),
    (["vmc"], "vmc needs a command"),
    (["vmc", "listen"], "unknown vmc command 'listen'"),
    (["vmc", "monitor", "--port", "99999"], "port 99999 out of range"),
    (["vmc", "monitor", "--duration", "-1"], "positive number of seconds"),
    (["vmc", "monitor", "--host", "no.such.host.invalid"], "cannot resolve"),
])
def test_user_errors_exit_2_with_one_line(argv, needle, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert cli.main(argv) == 2
    captured = capsys.readouterr()
    lines = captured.err.splitlines()
    assert len(lines) == 1 and lines[0].startswith("posebridge: error: ") and needle in lines[0], captured.err
    assert "Traceback" not in captured.err


@pytest.mark.parametrize("argv", [["models"], ["models", "uninstall"]])
def test_models_usage_errors_exit_2(argv, capsys):
    # models parses its own arguments (bridge/inference/models.py): argparse's usage and error.
    assert cli.main(argv) == 2
    err = capsys.readouterr().err
    assert "install" in err and "Traceback" not in err
