"""The pytest plugin: one item per case, outcomes mapped to pytest's, composes with -k and --junitxml."""

from __future__ import annotations

import importlib.metadata
import os
import subprocess
import sys
import textwrap
import xml.etree.ElementTree as ElementTree
from pathlib import Path

from engine_fakes import FakeEndpoint

REPO = Path(__file__).resolve().parents[2]
ENGINE_TESTS = Path(__file__).resolve().parent

FAKE_SUITE = '''
"""A fake suite package: four cases, one of each pytest outcome."""
from engine_fakes import case, crashes, moves_after_asking, status_deviates, status_passes

def collect_cases(specs):
    return [
        case("CMD-GetStatusRobot", status_passes),
        case("CMD-GetStatusRobot-2", status_deviates, markers=["command", "code"]),
        case("CMD-MoveJoints", moves_after_asking, needs=["motion"], markers=["motion"]),
        case("CODE-9999", crashes, markers=["code", "error-mode"]),
    ]
'''

FAKE_CONFTEST = """
import conformance.spec
from engine_fakes import fake_specs

conformance.spec.load_specs = lambda specs_dir=None: fake_specs()
"""


def _plugin_is_installed() -> bool:
    return any(
        ep.value == "conformance.pytest_plugin" for ep in importlib.metadata.entry_points(group="pytest11")
    )


BLOCKING_SUITE = '''
"""A fake suite whose first case finds a set-up the endpoint breaks; the next two need it."""
from conformance.checks._findings import Deviation
from engine_fakes import case


def needs_activation(ctx):
    ctx.check_blocked("activated")
    ctx.report(
        Deviation(
            requirement="CMD-ActivateRobot", expected="[2000]", observed="[2001]", message="did not activate"
        )
    )
    ctx.block("activated", "CMD-ActivateRobot", "ActivateRobot() answered [2001]")


def collect_cases(specs):
    return [case(f"CMD-Case{n}", needs_activation) for n in range(3)]
'''


def _run_pytest(
    tmp_path: Path, port: int, *extra: str, suite: str = FAKE_SUITE
) -> subprocess.CompletedProcess[str]:
    (tmp_path / "fakesuite").mkdir(exist_ok=True)
    (tmp_path / "fakesuite" / "__init__.py").write_text(textwrap.dedent(suite))
    (tmp_path / "conftest.py").write_text(textwrap.dedent(FAKE_CONFTEST))
    environment = dict(os.environ)
    environment["PYTHONPATH"] = os.pathsep.join([str(tmp_path), str(ENGINE_TESTS), str(REPO)])
    plugin = [] if _plugin_is_installed() else ["-p", "conformance.pytest_plugin"]
    command = [
        sys.executable, "-m", "pytest", *plugin, "-p", "no:cacheprovider", "-p", "no:randomly",
        "--conformance-suite", "fakesuite", "--pyargs", "fakesuite",
        "--target", "127.0.0.1", "--control-port", str(port), "--monitor-port", str(port),
        "-rA", *extra,
    ]  # fmt: skip
    return subprocess.run(
        command, cwd=tmp_path, env=environment, capture_output=True, text=True, timeout=120, check=False
    )


def test_each_case_is_one_pytest_item_named_by_its_id(tmp_path: Path) -> None:
    with FakeEndpoint() as endpoint:
        completed = _run_pytest(tmp_path, endpoint.port, "--collect-only", "-q")
    assert completed.returncode == 0, completed.stdout + completed.stderr
    items = [line for line in completed.stdout.splitlines() if "::" in line]
    assert [item.rsplit("::", 1)[1] for item in items] == [
        "CMD-GetStatusRobot", "CMD-GetStatusRobot-2", "CMD-MoveJoints", "CODE-9999",
    ]  # fmt: skip


def test_outcomes_map_to_pass_fail_skip_and_junitxml(tmp_path: Path) -> None:
    with FakeEndpoint() as endpoint:
        completed = _run_pytest(
            tmp_path, endpoint.port, f"--junitxml={tmp_path / 'junit.xml'}",
            f"--conformance-report-dir={tmp_path / 'report'}",
        )  # fmt: skip
    output = completed.stdout + completed.stderr
    assert completed.returncode == 1, output
    assert "2 failed, 1 passed, 1 skipped" in output
    assert "motion not allowed on a real target without --allow-motion" in output
    assert "homing state set on a robot without homing" in output
    suite = ElementTree.parse(tmp_path / "junit.xml").getroot().find("testsuite")
    assert suite is not None
    names = [testcase.get("name") for testcase in suite.iter("testcase")]
    assert names == ["CMD-GetStatusRobot", "CMD-GetStatusRobot-2", "CMD-MoveJoints", "CODE-9999"]
    assert (tmp_path / "report" / "report.json").exists()


def test_keyword_and_marker_selection_compose_with_the_plugin(tmp_path: Path) -> None:
    with FakeEndpoint() as endpoint:
        by_keyword = _run_pytest(tmp_path, endpoint.port, "-k", "GetStatusRobot and not 2")
        by_marker = _run_pytest(tmp_path, endpoint.port, "-m", "error_mode")
    assert "1 passed, 3 deselected" in by_keyword.stdout, by_keyword.stdout
    assert "1 failed, 3 deselected" in by_marker.stdout, by_marker.stdout


def test_the_plugin_leaves_an_ordinary_test_run_alone(tmp_path: Path) -> None:
    (tmp_path / "test_plain.py").write_text("def test_plain():\n    assert True\n")
    environment = dict(os.environ, PYTHONPATH=os.pathsep.join([str(ENGINE_TESTS), str(REPO)]))
    plugin = [] if _plugin_is_installed() else ["-p", "conformance.pytest_plugin"]
    completed = subprocess.run(
        [sys.executable, "-m", "pytest", *plugin, "-p", "no:cacheprovider", "-q", str(tmp_path)],
        cwd=tmp_path, env=environment, capture_output=True, text=True, timeout=120, check=False,
    )  # fmt: skip
    assert completed.returncode == 0, completed.stdout + completed.stderr
    assert "1 passed" in completed.stdout


def test_xdist_with_several_workers_is_refused_against_a_real_target(tmp_path: Path) -> None:
    with FakeEndpoint() as endpoint:
        completed = _run_pytest(tmp_path, endpoint.port, "-n", "2")
    assert completed.returncode != 0
    assert "one control connection" in completed.stderr + completed.stdout


def test_a_velocity_outside_0_to_100_percent_is_a_usage_error_not_a_traceback(tmp_path: Path) -> None:
    with FakeEndpoint() as endpoint:
        completed = _run_pytest(tmp_path, endpoint.port, "--conformance-velocity", "500")
    output = completed.stdout + completed.stderr
    assert completed.returncode == 4, output  # pytest's exit code for a usage error
    assert "--conformance-velocity: the velocity must be in (0, 100] percent, not 500" in output
    assert "Traceback" not in output


def test_an_unreadable_baseline_is_a_usage_error_not_a_traceback(tmp_path: Path) -> None:
    baseline = tmp_path / "baseline.json"
    baseline.write_text("{not json")
    with FakeEndpoint() as endpoint:
        completed = _run_pytest(tmp_path, endpoint.port, f"--conformance-baseline={baseline}")
    output = completed.stdout + completed.stderr
    assert completed.returncode == 4, output
    assert "--conformance-baseline: baseline" in output and "is not JSON" in output
    assert "Traceback" not in output


def test_a_baseline_turns_a_known_deviation_into_an_xfail(tmp_path: Path) -> None:
    baseline = tmp_path / "baseline.json"
    baseline.write_text('[{"case": "CMD-GetStatusRobot-2"}]')
    with FakeEndpoint() as endpoint:
        completed = _run_pytest(tmp_path, endpoint.port, f"--conformance-baseline={baseline}")
    output = completed.stdout + completed.stderr
    assert "1 failed, 1 passed, 1 skipped, 1 xfailed" in output, output


def test_a_blocked_case_is_skipped_with_the_deviation_that_blocks_it(tmp_path: Path) -> None:
    with FakeEndpoint() as endpoint:
        completed = _run_pytest(tmp_path, endpoint.port, suite=BLOCKING_SUITE)
    output = completed.stdout + completed.stderr
    assert completed.returncode == 1, output  # the deviation that blocks the others fails its item
    assert "1 failed, 2 skipped" in output, output
    assert "blocked by CMD-ActivateRobot: ActivateRobot() answered [2001] (see case CMD-Case0)" in output


def test_an_unknown_check_name_is_a_usage_error_of_the_plugin(tmp_path: Path) -> None:
    with FakeEndpoint() as endpoint:
        completed = _run_pytest(tmp_path, endpoint.port, "--conformance-exclude-checks=no_such_check")
    output = completed.stdout + completed.stderr
    assert completed.returncode == 4, output  # pytest's exit code for a usage error
    assert "--conformance-exclude-checks: no check is named 'no_such_check'" in output
    assert "Traceback" not in output


def test_known_check_names_are_accepted_and_the_fake_suite_runs_as_without_them(tmp_path: Path) -> None:
    with FakeEndpoint() as endpoint:
        plain = _run_pytest(tmp_path, endpoint.port)
        selected = _run_pytest(
            tmp_path, endpoint.port, "--conformance-checks=reply_*", "--conformance-exclude-checks=payload_*"
        )
    output = selected.stdout + selected.stderr
    assert selected.returncode == plain.returncode, output
    assert "no check is named" not in output
    # the fake suite reports by hand, not through checks: the same items fail and pass
    assert plain.stdout.splitlines()[-1].split(" in ")[0] == selected.stdout.splitlines()[-1].split(" in ")[0]
