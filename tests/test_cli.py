"""The command line: usage errors exit 2 with one line on stderr and no traceback (interfaces.md)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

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


@pytest.mark.parametrize("option", ["--checks", "--exclude-checks"])
def test_an_unknown_check_name_exits_2_with_one_line_naming_the_option(option: str) -> None:
    result = run_cli("run", "--dry-run", option, "reply_code_documented,no_such_check")
    assert result.returncode == 2
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    assert lines == [
        f"meca-conformance: error: {option}: no check is named 'no_such_check' "
        "(`meca-conformance checks` lists them)"
    ], result.stderr


def test_an_unknown_check_name_stops_a_live_run_before_its_first_case(tmp_path: Path) -> None:
    result = run_cli("run", "--checks", "no_such_check", "--report-dir", str(tmp_path / "r"))
    assert result.returncode == 2
    assert "--checks: no check is named 'no_such_check'" in result.stderr
    assert "Traceback" not in result.stderr


def test_known_check_names_and_globs_are_accepted() -> None:
    selection = ("--select", "CMD-GetJointVel", "--checks", "reply_*,payload_conforms")
    result = run_cli("run", "--dry-run", *selection)
    assert result.returncode == 0, result.stderr


def test_checks_lists_every_registered_check_with_what_it_judges_and_enforces() -> None:
    from conformance.checks import registered_checks

    result = run_cli("checks")
    assert result.returncode == 0, result.stderr
    names = [line for line in result.stdout.splitlines() if line and not line.startswith(" ")]
    assert set(registered_checks()) <= set(names)
    block = result.stdout.split("joint_positions_within_limits\n", 1)[1]
    assert "judges:   CODE-*" in block.splitlines()[1]
    assert "robots.joints@monitoring" in block.splitlines()[2]
    assert "commands.emits@control" in result.stdout  # the recorded gaps are listed too


def test_checks_json_gives_each_check_its_requirements_and_spec_keys() -> None:
    import json

    result = run_cli("checks", "--json")
    assert result.returncode == 0, result.stderr
    listing = json.loads(result.stdout)
    by_name = {entry["name"]: entry for entry in listing["checks"]}
    assert "CMD-SetEob" in by_name["reply_for_argument"]["requirements"]
    assert by_name["reply_for_argument"]["enforces"] == ["commands.replies_by_arg@reply"]
    assert "commands.replies" in listing["spec_keys"]
    assert set(listing["recorded_gaps"]) == {"commands.emits@control", "commands.emits@monitoring"}
