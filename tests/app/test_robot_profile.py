"""The robot profile drives the code (issue 10, item 5): ``--robot`` picks a profile of specs/robots/ or a
profile file; the emulator acts as it and the suite tests against it. The test-only TS400 profile
(fixtures/robots/ts400.yaml: other model, product type, banner, narrower joint limits) proves that both
follow the profile rather than MCS500 constants."""

from __future__ import annotations

import io
import json
import shutil
import socket
from collections.abc import Iterator
from pathlib import Path

import pytest

from conformance.app import ConfigError, RunConfig, run_suite
from conformance.cli import main
from conformance.emulator import EmulatorConfig, EmulatorThread, SpecsNotLoaded
from conformance.spec import SpecError, load_specs, select_robot

REPO = Path(__file__).resolve().parents[2]
TS400 = REPO / "fixtures" / "robots" / "ts400.yaml"
#: Cases whose verdict depends on the profile: identity, joint limits and joint numbers, joint moves.
PROFILE_CASES = (
    "PROTO-BANNER*,CMD-GetProductType*,CMD-GetJointLimits*,CMD-MoveJoints*,CMD-SetCartAcc*,CMD-SetCartLinVel*"
)


@pytest.fixture
def ts400_emulator(tmp_path: Path) -> Iterator[EmulatorThread]:
    emulator = EmulatorThread(EmulatorConfig(robot=str(TS400), state_dir=tmp_path / "state"))
    emulator.start()
    try:
        yield emulator
    finally:
        emulator.stop()


def _ask(emulator: EmulatorThread, *commands: str) -> list[str]:
    """The banner, then the first reply to each command (control port, NUL-terminated messages)."""
    with socket.create_connection(("127.0.0.1", emulator.control_port), timeout=5) as control:
        buffer = b""

        def message() -> str:
            nonlocal buffer
            while b"\0" not in buffer:
                buffer += control.recv(4096)
            text, _, buffer = buffer.partition(b"\0")
            return text.decode()

        replies = [message()]
        for command in commands:
            control.sendall(command.encode() + b"\0")
            replies.append(message())
        return replies


def test_the_test_profile_loads_with_the_repository_specs_and_serves_the_mcs500_commands() -> None:
    specs = select_robot(load_specs(), str(TS400))
    assert specs.robot.model == "ts400" and specs.robot.product_type == "TS400"
    assert specs.robot.serves == "mcs500" and specs.robot.joint_count == 4
    assert specs.robot.joints["d3"].min == -80.0 and specs.robot.joints["theta1"].max == 125.0
    assert set(specs.robots) == {"mcs500", "ts400"}
    assert load_specs().robot.model == "mcs500"  # the loaded specs themselves are not changed


def test_an_unknown_robot_model_is_refused_with_the_models_there_are() -> None:
    with pytest.raises(SpecError, match=r"no robot profile 'scara9' \(known: mcs500\)"):
        select_robot(load_specs(), "scara9")


def test_a_profile_file_whose_joint_order_misses_a_joint_is_refused_by_the_robot_joints_rule(
    tmp_path: Path,
) -> None:
    broken = tmp_path / "broken.yaml"
    text = TS400.read_text()
    broken.write_text(
        text.replace("joint_order: [theta1, theta2, d3, theta4]", "joint_order: [theta1, theta2, d3]")
    )
    with pytest.raises(SpecError) as refused:
        select_robot(load_specs(), str(broken))
    assert {problem.rule for problem in refused.value.problems} == {"robot-joints"}


def test_the_emulator_started_with_the_test_profile_acts_as_it(ts400_emulator: EmulatorThread) -> None:
    # GetJointLimits gives the factory limits while SetJointLimitsCfg is 0 (CC p. 182).
    banner, product, d3_limits, theta1_limits, joint_five = _ask(
        ts400_emulator, "GetProductType", "GetJointLimits(3)", "GetJointLimits(1)", "GetJointLimits(5)"
    )
    assert banner == "[3000][Connected to TS400 R2 v11.1.4]"
    assert product == "[2084][TS400]"
    assert d3_limits == "[2090][3,-80.000000,0.000000]"
    assert theta1_limits == "[2090][1,-120.000000,125.000000]"
    assert joint_five.startswith("[1003]")  # joint numbers 1 to the profile's joint count


def test_the_suite_with_the_test_profile_passes_against_the_emulator_started_with_it(tmp_path: Path) -> None:
    out, err = io.StringIO(), io.StringIO()
    config = RunConfig(robot=str(TS400), report_dir=tmp_path / "report", select=PROFILE_CASES)
    assert run_suite(config, out=out, err=err) == 0, out.getvalue() + err.getvalue()
    report = json.loads((tmp_path / "report" / "report.json").read_text())
    assert report["target"]["banner"] == "[3000][Connected to TS400 R2 v11.1.4]"
    assert report["summary"]["deviations"] == 0 and report["summary"]["errors"] == 0
    assert report["summary"]["passed"] >= 10


def test_the_suite_with_the_mcs500_profile_reports_deviations_against_the_test_profile_emulator(
    ts400_emulator: EmulatorThread, tmp_path: Path
) -> None:
    def run(robot: str | None, name: str) -> dict[str, object]:
        config = RunConfig(
            target="127.0.0.1",
            control_port=ts400_emulator.control_port,
            monitor_port=ts400_emulator.monitor_port,
            stimulus_port=ts400_emulator.stimulus_port,
            robot=robot,
            report_dir=tmp_path / name,
            select=PROFILE_CASES,
            allow_motion=True,  # the emulator of this test, not a real robot
        )
        run_suite(config, out=io.StringIO(), err=io.StringIO())
        report: dict[str, object] = json.loads((tmp_path / name / "report.json").read_text())
        return report

    as_mcs500 = run(None, "mcs500")  # no --robot: the banner names TS400, which specs/robots/ lacks
    deviating = {case["id"] for case in as_mcs500["cases"] if case["outcome"] == "deviation"}  # type: ignore[attr-defined]
    # The TS400 accepts SetCartAcc up to 800 %: the MCS500's range case (601, above its 600) is accepted.
    assert "CMD-SetCartAcc/range-p-above" in deviating, deviating
    as_ts400 = run(str(TS400), "ts400")
    assert as_ts400["summary"]["deviations"] == 0, as_ts400["summary"]  # type: ignore[index]
    assert as_ts400["summary"]["errors"] == 0  # type: ignore[index]


def test_without_robot_the_run_takes_the_profile_the_banner_names_when_the_spec_directory_has_it(
    ts400_emulator: EmulatorThread, tmp_path: Path
) -> None:
    specs_dir = tmp_path / "specs"
    shutil.copytree(REPO / "specs", specs_dir)
    shutil.copy(TS400, specs_dir / "robots" / "ts400.yaml")
    config = RunConfig(
        target="127.0.0.1",
        control_port=ts400_emulator.control_port,
        monitor_port=ts400_emulator.monitor_port,
        stimulus_port=ts400_emulator.stimulus_port,
        specs_dir=specs_dir,
        report_dir=tmp_path / "report",
        select=PROFILE_CASES,
        allow_motion=True,  # the emulator of this test, not a real robot
    )
    err = io.StringIO()
    assert run_suite(config, out=io.StringIO(), err=err) == 0, err.getvalue()
    report = json.loads((tmp_path / "report" / "report.json").read_text())
    titles = {case["id"]: case["title"] for case in report["cases"]}
    assert "max 800 (801)" in titles["CMD-SetCartAcc/range-p-above"]  # the TS400's bound, not the MCS500's
    assert "the banner names the model" not in err.getvalue()


def test_an_unknown_robot_on_the_command_line_is_one_line_and_exit_2(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["run", "--robot", "scara9", "--report-dir", str(tmp_path / "report")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("meca-conformance: error: --robot scara9: ") and "known: mcs500" in err
    assert "Traceback" not in err
    assert json.loads((tmp_path / "report" / "report.json").read_text())["error"]  # the report says why


def test_an_empty_robot_name_is_refused_by_the_config() -> None:
    with pytest.raises(ConfigError) as refused:
        RunConfig(robot=" ")
    assert refused.value.field == "robot"


def test_the_emulator_refuses_a_profile_whose_joint_count_its_kinematics_cannot_emulate(
    tmp_path: Path,
) -> None:
    five = tmp_path / "five.yaml"  # a fifth joint: the suite could load it, the 4-axis kinematics not
    text = TS400.read_text().replace("joint_count: 4", "joint_count: 5")
    text = text.replace(
        "joint_order: [theta1, theta2, d3, theta4]", "joint_order: [theta1, theta2, d3, theta4, theta5]"
    )
    five.write_text(
        text.replace("\njoints:\n", "\njoints:\n  theta5: {min: -90, max: 90, unit: deg, kind: revolute}\n")
    )
    assert select_robot(load_specs(), str(five)).robot.joint_count == 5
    with pytest.raises(SpecsNotLoaded, match="the emulator's kinematics has 4 joints"):
        EmulatorThread(EmulatorConfig(robot=str(five), state_dir=tmp_path / "state")).start()
