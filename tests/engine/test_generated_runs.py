"""The generated cases in a run: seed printed and stored, examples counted per case, reproducible from
the seed, no motion on a real target without --allow-motion, --examples-db checked (issue 12, item 4)."""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Any

import pytest
from engine_fakes import run_args

from conformance.app import run_suite
from conformance.cli import build_parser, main, run_config
from conformance.emulator import EmulatorConfig, EmulatorThread
from conformance.engine import Runner, RunOptions, Target, TransportChannelFactory
from conformance.engine._options import Profile
from conformance.spec import load_specs
from conformance.suite import collect_cases

MOTION_CASES = {"GEN-VALID/queued", "GEN-INVALID/queued", "GEN-CHECKPOINT", "GEN-MOTION"}


def _report(report_dir: Path) -> dict[str, Any]:
    loaded: dict[str, Any] = json.loads((report_dir / "report.json").read_text())
    return loaded


def test_a_run_prints_and_stores_the_seed_and_counts_the_examples_of_each_generated_case(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    config = run_args(tmp_path, select="GEN-* or CMD-GetRobotSerial", seed=5)
    assert run_suite(config) == 0
    assert "profile: quick, seed: 5" in capsys.readouterr().out
    report = _report(tmp_path)
    assert report["suite"]["seed"] == 5
    cases = {entry["id"]: entry for entry in report["cases"]}
    assert cases["CMD-GetRobotSerial"]["examples"] is None
    generated = {case_id: entry for case_id, entry in cases.items() if case_id.startswith("GEN-")}
    assert len(generated) == 9
    for case_id, entry in generated.items():
        assert entry["outcome"] in ("passed", "informational"), entry
        assert entry["examples"] >= 1, case_id


def _sent(seed: int) -> list[bytes]:
    """What GEN-FRAMES sent to a fresh emulator with ``seed`` (the barrier's own numbers left out)."""
    specs = load_specs()
    cases = [case for case in collect_cases(specs) if case.id == "GEN-FRAMES"]
    config = EmulatorConfig(host="127.0.0.1", control_port=0, monitor_port=0, stimulus_port=0)
    with EmulatorThread(config) as emulator:
        target = Target("127.0.0.1", emulator.control_port, emulator.monitor_port, emulated=True)
        options = RunOptions(profile=Profile.QUICK, seed=seed, allow_motion=True)
        runner = Runner(specs=specs, target=target, options=options, factory=TransportChannelFactory(target))
        record = runner.run(cases)
    assert record.results[0].outcome.value == "passed"
    return [
        re.sub(rb"SyncCmdQueue\(\d+\)", b"SyncCmdQueue(n)", entry.data)
        for entry in record.recorder.entries
        if entry.direction == "tx" and entry.channel == "control"
    ]


def test_the_same_seed_sends_the_same_bytes_and_another_seed_others() -> None:
    first, again, other = _sent(11), _sent(11), _sent(12)
    assert first == again
    assert first != other


def test_on_a_real_target_without_allow_motion_the_generated_motion_cases_are_skipped(
    tmp_path: Path,
) -> None:
    config = EmulatorConfig(host="127.0.0.1", control_port=0, monitor_port=0, stimulus_port=0)
    with EmulatorThread(config) as emulator:
        config = run_args(
            tmp_path,
            select="GEN-*",
            target="127.0.0.1",
            control_port=emulator.control_port,
            monitor_port=emulator.monitor_port,
        )
        assert run_suite(config) == 0
    cases = {entry["id"]: entry for entry in _report(tmp_path)["cases"]}
    for case_id in MOTION_CASES:
        assert cases[case_id]["outcome"] == "skipped", cases[case_id]
        assert "--allow-motion" in cases[case_id]["reason"]
    assert {c for c, e in cases.items() if e["outcome"] != "skipped"} == set(cases) - MOTION_CASES


def test_an_examples_db_that_is_a_file_is_a_usage_error(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    file = tmp_path / "db"
    file.write_text("not a directory")
    argv = ["run", "--examples-db", str(file), "--select", "GEN-FRAMES", "--report-dir", str(tmp_path / "r")]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--examples-db: not a directory" in err[0], err


def test_examples_db_and_shrink_reach_the_run_options(tmp_path: Path) -> None:
    args = build_parser().parse_args(["run", "--examples-db", str(tmp_path), "--shrink", "--seed", "3"])
    options = run_config(args).run_options(emulated=False)
    assert options.examples_db == str(tmp_path) and options.shrink is True and options.seed == 3
    assert options.shrinks(emulated=False)
    plain = run_config(build_parser().parse_args(["run"])).run_options(emulated=False)
    assert plain.examples_db is None and not plain.shrinks(emulated=False) and plain.shrinks(emulated=True)


def test_a_dry_run_lists_the_generated_cases_without_connecting(capsys: pytest.CaptureFixture[str]) -> None:
    assert run_suite(run_args(Path("unused"), select="GEN-*", dry_run=True)) == 0
    out = capsys.readouterr().out
    for case_id in ("GEN-VALID/instantaneous", "GEN-FRAMES", "GEN-MONITORING-STREAM"):
        assert f"\n{case_id}  " in out
