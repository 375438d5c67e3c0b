"""A plain getter and setter need no code: added to a copy of specs/, the emulator answers them and the
suite generates and passes their cases (issue 10, "Done when").

The pair is made up (``SetFooBar`` / ``GetFooBar`` with reply codes 2901 and 2902, which no manual
table uses): nothing in the emulator or the suite knows these names.
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest

from conformance.emulator import EmulatorConfig, EmulatorThread
from conformance.spec import default_specs_dir, inspect_specs

from .conftest import Wire

SET_REPLY, GET_REPLY = 2901, 2902

FOO_BAR_COMMANDS = """
  - name: SetFooBar
    id: CMD-SetFooBar
    section: "CC › SetFooBar (test-only)"
    category: configuration
    execution: instantaneous
    args:
      - {name: f, type: float, unit: mm, min: 1, max: 50}
      - {name: m, type: int, values: [0, 2]}
    variadic: false
    default: {f: 7, m: 0}
    persistence: persistent
    replies: [2901]
    errors: [1003]
    requires: [any]
    readback: GetFooBar
    robots: [mcs500]
    example: "SetFooBar(12.5,2)"

  - name: GetFooBar
    id: CMD-GetFooBar
    section: "DR › GetFooBar (test-only)"
    category: data
    execution: instantaneous
    args: []
    variadic: false
    persistence: none
    replies: [2902]
    errors: []
    requires: [any]
    robots: [mcs500]
    example: "GetFooBar()"
"""

FOO_BAR_CODES = """codes:
  - code: 2901
    id: CODE-2901
    section: "CC › SetFooBar (test-only)"
    tables: []
    title: Foo bar set
    payload: {text: "Foo bar set."}
    commands: [SetFooBar]
    ports: [control]
    error_mode: none
    robots: [mcs500]
  - code: 2902
    id: CODE-2902
    section: "DR › GetFooBar (test-only)"
    tables: []
    title: Foo bar
    payload: {fields: [f, m], types: [float, int], values: {m: [0, 2]}}
    commands: [GetFooBar]
    ports: [control]
    error_mode: none
    robots: [mcs500]
"""


@pytest.fixture
def foo_bar_specs(tmp_path: Path) -> Path:
    """A copy of specs/ with the SetFooBar / GetFooBar pair, its two reply codes and its place in the state
    machine (the any-state group); it lints clean."""
    specs = tmp_path / "specs"
    shutil.copytree(default_specs_dir(), specs)
    commands = specs / "commands.yaml"
    commands.write_text(commands.read_text(encoding="utf-8") + FOO_BAR_COMMANDS, encoding="utf-8")
    codes = specs / "codes.yaml"
    text = codes.read_text(encoding="utf-8")
    assert text.count("\ncodes:\n") == 1
    codes.write_text(text.replace("\ncodes:\n", "\n" + FOO_BAR_CODES, 1), encoding="utf-8")
    # states.yaml names every command once: the pair has no usage restriction (requires [any]).
    states = specs / "states.yaml"
    text = states.read_text(encoding="utf-8")
    group = "      commands: [EnableEtherNetIp, EnableProfinet, SwitchToEtherCat,"
    assert text.count(group) == 1
    states.write_text(text.replace(group, group.replace("[", "[SetFooBar, GetFooBar, "), 1), encoding="utf-8")
    inspection = inspect_specs(specs)
    assert inspection.problems == ()
    return specs


def _emulator(specs: Path, state: Path) -> EmulatorThread:
    return EmulatorThread(EmulatorConfig(specs_dir=specs, state_dir=state))


@pytest.fixture
def foo_bar_emulator(foo_bar_specs: Path, tmp_path: Path) -> Iterator[EmulatorThread]:
    with _emulator(foo_bar_specs, tmp_path / "state") as emulator:
        yield emulator


def _control(emulator: EmulatorThread) -> Wire:
    wire = Wire(emulator.control_port)
    wire.wait_for(3000)
    return wire


def test_the_emulator_answers_a_plain_setter_and_getter_that_only_the_spec_defines(
    foo_bar_specs: Path, foo_bar_emulator: EmulatorThread, tmp_path: Path
) -> None:
    wire = _control(foo_bar_emulator)
    try:
        default = wire.request("GetFooBar()")
        assert (default.code, default.body) == (GET_REPLY, "7,0")  # commands.yaml ``default``
        accepted = wire.request("SetFooBar(12.5,2)")
        assert (accepted.code, accepted.body) == (SET_REPLY, "Foo bar set.")
        read = wire.request("GetFooBar()")
        assert read.code == GET_REPLY
        assert [float(value) for value in read.body.split(",")] == [12.5, 2.0]
        for refused in ("SetFooBar(50.5,2)", "SetFooBar(0.5,2)", "SetFooBar(12.5,1)", "SetFooBar(12.5)"):
            assert wire.request(refused).code == 1003, refused  # ``min``/``max``, ``values``, arity
        assert [float(value) for value in wire.request("GetFooBar()").body.split(",")] == [12.5, 2.0]
    finally:
        wire.close()
    # ``persistence: persistent`` (§3.1.5): the value is on the emulator's SD card after a power cycle.
    with _emulator(foo_bar_specs, tmp_path / "state") as rebooted:
        wire = _control(rebooted)
        try:
            assert [float(value) for value in wire.request("GetFooBar()").body.split(",")] == [12.5, 2.0]
        finally:
            wire.close()


def _run_suite(specs: Path, emulator: EmulatorThread, report_dir: Path) -> tuple[int, dict[str, str]]:
    """``meca-conformance run`` with ``specs`` against ``emulator``, the FooBar cases only."""
    completed = subprocess.run(
        [
            sys.executable,
            "-m",
            "conformance",
            "run",
            "--specs",
            str(specs),
            "--target",
            "127.0.0.1",
            "--control-port",
            str(emulator.control_port),
            "--monitor-port",
            str(emulator.monitor_port),
            "--select",
            "FooBar",
            "--report-dir",
            str(report_dir),
        ],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    report = json.loads((report_dir / "report.json").read_text(encoding="utf-8"))
    return completed.returncode, {case["id"]: case["outcome"] for case in report["cases"]}


def test_the_suite_generates_the_cases_of_a_new_plain_command_and_they_pass_against_the_emulator(
    foo_bar_specs: Path, foo_bar_emulator: EmulatorThread, tmp_path: Path
) -> None:
    code, outcomes = _run_suite(foo_bar_specs, foo_bar_emulator, tmp_path / "report")
    assert {"CMD-SetFooBar", "CMD-GetFooBar", "CMD-SetFooBar/arity"} <= set(outcomes)
    assert any(case.startswith("CMD-SetFooBar/range-f-") for case in outcomes)
    assert any(case.startswith("CMD-SetFooBar/range-m-") for case in outcomes)
    assert set(outcomes.values()) == {"passed"}, outcomes
    assert code == 0


def test_the_generated_cases_fail_on_an_emulator_that_does_not_know_the_new_command(
    foo_bar_specs: Path, tmp_path: Path
) -> None:
    # The same cases against an emulator started with the unmodified specs (it answers [1001]): the
    # cases judge the endpoint, they do not pass whatever it does.
    with _emulator(default_specs_dir(), tmp_path / "state") as unaware:
        code, outcomes = _run_suite(foo_bar_specs, unaware, tmp_path / "report")
    assert outcomes["CMD-SetFooBar"] == "deviation"
    assert outcomes["CMD-GetFooBar"] == "deviation"
    assert code == 1
