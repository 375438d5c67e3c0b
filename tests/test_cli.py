"""The command line: usage errors exit 2 with one line on stderr and no traceback (interfaces.md)."""

from __future__ import annotations

import subprocess
import sys

import pytest

from conformance import __version__
from conformance.cli import main


def run_cli(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "conformance", *args], capture_output=True, text=True, timeout=60, check=False
    )


@pytest.mark.parametrize(
    "args",
    [
        ("--no-such-flag",),
        ("run", "--profile", "enormous"),
        ("run", "--control-port", "70000"),
        ("run", "--control-port", "ten"),
        ("emulate", "--monitor-port", "-1"),
        ("spec", "frobnicate"),
        ("frobnicate",),
    ],
)
def test_a_wrong_flag_exits_2_with_one_clear_line_and_no_traceback(args: tuple[str, ...]) -> None:
    result = run_cli(*args)
    assert result.returncode == 2
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    assert len(lines) == 1, result.stderr
    assert lines[0].startswith("meca-conformance: error:")
    assert "Traceback" not in result.stderr


def test_no_sub_command_prints_the_usage_and_exits_2(capsys: pytest.CaptureFixture[str]) -> None:
    assert main([]) == 2
    assert "usage:" in capsys.readouterr().err


def test_spec_without_a_sub_command_exits_2() -> None:
    result = run_cli("spec")
    assert result.returncode == 2
    assert "Traceback" not in result.stderr


def test_version_prints_the_package_version() -> None:
    result = run_cli("--version")
    assert result.returncode == 0
    assert result.stdout.strip() == f"meca-conformance {__version__}"


@pytest.mark.parametrize(
    "args",
    [("--help",), ("run", "--help"), ("emulate", "--help"), ("spec", "--help"), ("spec", "lint", "--help")],
)
def test_every_help_text_prints_and_exits_0(args: tuple[str, ...]) -> None:
    result = run_cli(*args)
    assert result.returncode == 0, result.stderr
    assert result.stdout.startswith("usage:")


def test_a_listing_cut_short_by_its_reader_ends_quietly_with_exit_0() -> None:
    # ``meca-conformance run --list | head -1``: the reader closes the pipe after one line.
    process = subprocess.Popen(
        [sys.executable, "-m", "conformance", "run", "--list"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    )
    assert process.stdout is not None and process.stderr is not None
    first = process.stdout.readline()
    process.stdout.close()
    error = process.stderr.read().decode()
    assert process.wait(timeout=60) == 0, error
    assert first.startswith(b"PROTO-") and error == ""
