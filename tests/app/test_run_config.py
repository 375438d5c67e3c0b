"""One RunConfig from either front end: the command line and the pytest plugin map equivalent options onto
equal configurations, a bad value is one line and exit 2 (never a traceback), and a refused run still
leaves its report where interfaces.md says."""

from __future__ import annotations

import dataclasses
import json
import os
import subprocess
import sys
from pathlib import Path
from typing import Any

import jsonschema
import pytest

from conformance import cli, pytest_plugin
from conformance.app import ConfigError, RunConfig
from conformance.cli import build_parser, main, run_config
from conformance.engine import Profile
from conformance.reporting import report_schema

REPO = Path(__file__).resolve().parents[2]


class _Grab:
    """A pytest plugin that keeps the RunConfig the conformance plugin builds from the options."""

    def __init__(self) -> None:
        self.config: RunConfig | None = None

    @pytest.hookimpl(trylast=True)
    def pytest_configure(self, config: pytest.Config) -> None:
        self.config = pytest_plugin.run_config(config)


def plugin_config(tmp_path: Path, *options: str) -> RunConfig:
    """The RunConfig of a pytest session given ``options`` (run in-process, collecting an empty dir)."""
    empty = tmp_path / "nothing-to-collect"
    empty.mkdir(exist_ok=True)
    grab = _Grab()
    plugin = [] if "conformance.pytest_plugin" in _loaded_plugins() else ["-p", "conformance.pytest_plugin"]
    pytest.main([*plugin, "-p", "no:cacheprovider", "-q", "--co", str(empty), *options], plugins=[grab])
    assert grab.config is not None, "the plugin's pytest_configure did not run"
    return grab.config


def _loaded_plugins() -> set[str]:
    import importlib.metadata

    return {ep.value for ep in importlib.metadata.entry_points(group="pytest11")}


def cli_config(*argv: str) -> RunConfig:
    return run_config(build_parser().parse_args(["run", *argv]))


def test_the_command_line_and_the_plugin_build_equal_configs_for_equivalent_options(tmp_path: Path) -> None:
    baseline, specs, report = tmp_path / "known.json", tmp_path / "specs", tmp_path / "report"
    baseline.write_text("[]")  # the plugin reads it at configure time
    common = ["--target", "192.0.2.7", "--control-port", "11000", "--monitor-port", "11001"]
    common += ["--stimulus-port", "11090", "--allow-motion"]
    from_cli = cli_config(
        *common, "--report-dir", str(report), "--profile", "thorough", "--seed", "42",
        "--velocity", "12.5", "--max-duration", "33", "--baseline", str(baseline), "--specs", str(specs),
        "--robot", "ts400.yaml",
    )  # fmt: skip
    from_plugin = plugin_config(
        tmp_path, *common, "--conformance-report-dir", str(report), "--conformance-profile", "thorough",
        "--conformance-seed", "42", "--conformance-velocity", "12.5", "--conformance-max-duration", "33",
        "--conformance-baseline", str(baseline), "--conformance-specs", str(specs),
        "--conformance-robot", "ts400.yaml",
    )  # fmt: skip
    assert from_cli == from_plugin
    assert from_cli.profile is Profile.THOROUGH and from_cli.velocity_percent == 12.5
    assert from_cli.stimulus_port == 11090 and from_cli.baseline == baseline
    assert from_cli.robot == "ts400.yaml"


def test_without_options_both_front_ends_agree_except_that_only_the_command_line_always_writes_a_report(
    tmp_path: Path,
) -> None:
    from_cli, from_plugin = cli_config(), plugin_config(tmp_path)
    assert from_cli.report_dir == Path("conformance-report")  # interfaces.md: the default report dir
    assert from_plugin.report_dir is None  # the plugin writes one only with --conformance-report-dir
    assert dataclasses.replace(from_cli, report_dir=None) == from_plugin == RunConfig()
    assert from_cli.target is None and from_cli.profile is Profile.STANDARD


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["--max-duration", "0"], "--max-duration: must be a number of seconds more than 0, not 0"),
        (["--max-duration", "nan"], "--max-duration: must be a number of seconds more than 0, not nan"),
        (["--select", "(CMD-X"], "--select: "),
        (["--select", "CMD-X and"], "--select: "),
        (["--velocity", "0"], "--velocity: percentage out of range (0, 100]: 0"),
        (["--control-port", "70000"], "--control-port: port out of range 0-65535: 70000"),
        (["--seed", "x"], "--seed: invalid int value: 'x'"),
    ],
)
def test_a_bad_value_is_one_line_on_stderr_and_exit_2_never_a_traceback(
    argv: list[str], message: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    code = _exit_code(main, ["run", "--report-dir", str(tmp_path / "r"), *argv])
    err = capsys.readouterr().err
    assert code == 2
    assert err.count("\n") == 1 and "Traceback" not in err, err
    assert err.startswith("meca-conformance: error: ") and message in err, err


def _exit_code(function: Any, argv: list[str]) -> int:
    try:
        return int(function(argv))
    except SystemExit as stop:  # argparse refuses what its types refuse, with the same one line
        return int(stop.code or 0)


def test_a_run_refused_for_a_bad_value_still_writes_its_report_naming_the_target(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    report_dir = tmp_path / "report"
    argv = ["run", "--target", "192.0.2.7", "--control-port", "11000", "--max-duration", "-1"]
    assert main([*argv, "--report-dir", str(report_dir)]) == 2
    err = capsys.readouterr().err
    report = json.loads((report_dir / "report.json").read_text())
    jsonschema.validate(report, report_schema())
    assert report["error"] == err.removeprefix("meca-conformance: error: ").strip()
    assert report["suite"]["exit_code"] == 2
    assert (report["target"]["host"], report["target"]["control_port"]) == ("192.0.2.7", 11000)
    assert (report_dir / "junit.xml").exists() and (report_dir / "capture.pcap").exists()


def test_a_replay_refused_for_a_bad_value_writes_its_report_too(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    report_dir = tmp_path / "report"
    transcript = tmp_path / "t.yaml"
    transcript.write_text("not read: the options are refused first\n")
    assert main(["replay", str(transcript), "--max-duration", "0", "--report-dir", str(report_dir)]) == 2
    assert capsys.readouterr().err.count("\n") == 1
    assert "--max-duration" in json.loads((report_dir / "report.json").read_text())["error"]


@pytest.mark.parametrize("flag", ["--list", "--dry-run"])
def test_a_listing_or_a_dry_run_refused_for_a_bad_value_writes_no_report(
    flag: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    report_dir = tmp_path / "report"
    assert main(["run", flag, "--max-duration", "0", "--report-dir", str(report_dir)]) == 2
    assert capsys.readouterr().err.count("\n") == 1
    assert not report_dir.exists()


def test_the_plugin_refuses_a_bad_value_with_its_own_option_name_in_one_line(tmp_path: Path) -> None:
    environment = dict(os.environ)
    environment["PYTHONPATH"] = os.pathsep.join(filter(None, [str(REPO), environment.get("PYTHONPATH")]))
    plugin = [] if "conformance.pytest_plugin" in _loaded_plugins() else ["-p", "conformance.pytest_plugin"]
    completed = subprocess.run(
        [sys.executable, "-m", "pytest", *plugin, "-p", "no:cacheprovider", "--co", str(tmp_path),
         "--control-port", "70000", "--conformance-max-duration", "5"],
        cwd=tmp_path, env=environment, capture_output=True, text=True, timeout=120, check=False,
    )  # fmt: skip
    assert completed.returncode == pytest.ExitCode.USAGE_ERROR, completed.stdout + completed.stderr
    assert "ERROR: --control-port: port out of range 0-65535: 70000" in completed.stderr
    assert "Traceback" not in completed.stderr


def test_a_bad_value_is_refused_by_the_config_itself_whichever_front_end_names_it() -> None:
    bad: list[tuple[str, Any]] = [("max_duration_s", 0.0), ("velocity_percent", 101.0), ("monitor_port", -1)]
    for field, value in bad:
        with pytest.raises(ConfigError) as refused:
            RunConfig(**{field: value})
        assert refused.value.field == field
        assert field in pytest_plugin.OPTION_NAMES and field in cli.OPTION_NAMES


def test_the_check_selection_reaches_the_engine_options_as_the_names_of_the_checks_to_apply() -> None:
    from conformance.checks import registered_checks

    every = frozenset(registered_checks())
    first, second = sorted(every)[:2]
    assert RunConfig().run_options(emulated=True).checks is None  # None: every check
    one = RunConfig(checks=(first, second), exclude_checks=(second,))
    assert one.run_options(emulated=True).checks == frozenset({first})
    assert RunConfig(checks=("*",), exclude_checks=(first,)).run_options(emulated=False).checks == every - {
        first
    }
    assert RunConfig(exclude_checks=(first, second)).run_options(emulated=True).checks == every - {
        first,
        second,
    }


@pytest.mark.parametrize(
    ("fields", "field"),
    [({"checks": ("no_such_check",)}, "checks"), ({"exclude_checks": ("no_such_*",)}, "exclude_checks")],
)
def test_an_unknown_check_name_is_refused_naming_the_option_that_gave_it(
    fields: dict[str, tuple[str, ...]], field: str
) -> None:
    with pytest.raises(ConfigError) as refused:
        RunConfig(**fields)  # type: ignore[arg-type]
    assert refused.value.field == field and "no check is named" in refused.value.problem


def test_the_run_options_take_the_velocity_default_of_the_target() -> None:
    config = RunConfig()
    assert config.run_options(emulated=True).velocity_percent == 100.0
    assert config.run_options(emulated=False).velocity_percent == 10.0
    assert RunConfig(velocity_percent=5).run_options(emulated=True).velocity_percent == 5.0
