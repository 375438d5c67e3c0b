"""Driver.judge: the run's check selection decides what is judged, and a check may only report on the
requirements it declares."""

from __future__ import annotations

from types import SimpleNamespace
from typing import Any

import pytest

from conformance.app import RunConfig
from conformance.checks import (
    Check,
    Deviation,
    Finding,
    payload_conforms,
    reply_as_documented,
    reply_code_documented,
)
from conformance.checks import _registry as registry
from conformance.engine import RunOptions, SuiteError
from conformance.protocol import parse_message
from conformance.spec import SpecSet, load_specs
from conformance.suite import Driver


@pytest.fixture(scope="module")
def specs() -> SpecSet:
    return load_specs()


def _driver(specs: SpecSet, **options: Any) -> tuple[Driver, list[Finding]]:
    reported: list[Finding] = []
    ctx = SimpleNamespace(specs=specs, options=RunOptions(**options), report=lambda *f: reported.extend(f))
    return Driver(ctx), reported  # type: ignore[arg-type]


def _wrong_status() -> Any:
    parsed = parse_message(b"[2007][1,0,0]")
    assert parsed.message is not None
    return parsed.message


def test_a_selected_check_reports_what_it_finds(specs: SpecSet) -> None:
    driver, reported = _driver(specs, checks=("payload_conforms",))
    found = driver.judge(payload_conforms, _wrong_status(), specs.codes[2007])
    assert [f.requirement for f in found] == ["CODE-2007"] and reported == found
    assert reported[0].section == specs.requirements["CODE-2007"].section


def test_a_check_left_out_by_checks_judges_nothing(specs: SpecSet) -> None:
    driver, reported = _driver(specs, checks=("reply_code_documented",))
    assert driver.judge(payload_conforms, _wrong_status(), specs.codes[2007]) == []
    assert reported == []


def test_a_check_left_out_by_exclude_checks_judges_nothing(specs: SpecSet) -> None:
    # --exclude-checks reaches the engine as the names RunConfig selects (every check but those).
    driver, reported = _driver(specs, checks=RunConfig(exclude_checks=("payload_*",)).selected_checks())
    assert driver.judge(payload_conforms, _wrong_status(), specs.codes[2007]) == []
    wrong = parse_message(b"[2153][25]").message
    assert wrong is not None
    assert driver.judge(reply_code_documented, specs.commands["GetJointVel"], wrong, specs.codes)
    assert [f.requirement for f in reported] == ["CMD-GetJointVel"]


def test_a_finding_on_a_requirement_the_check_does_not_judge_is_the_suites_error(
    specs: SpecSet, monkeypatch: pytest.MonkeyPatch
) -> None:
    def stray() -> list[Finding]:
        return [Deviation(requirement="PROTO-BANNER", expected="e", observed="o", message="m")]

    check = Check("stray_check", stray, "reports on what it does not judge", ("CMD-*",), ())
    monkeypatch.setitem(registry._CHECKS, "stray_check", check)
    driver, reported = _driver(specs)
    with pytest.raises(SuiteError, match="stray_check reported on PROTO-BANNER"):
        driver.judge(check)
    assert reported == []


def test_judge_once_reports_a_shared_paths_finding_the_first_time_only(specs: SpecSet) -> None:
    from conformance.engine._memory import RunMemory

    reported: list[Finding] = []
    memory = RunMemory()

    def report_once(key: str, *findings: Finding) -> bool:
        if not memory.first_time(key):
            return False
        reported.extend(findings)
        return True

    ctx = SimpleNamespace(
        specs=specs, options=RunOptions(), report=reported.extend, report_once=report_once, memory=memory
    )
    driver = Driver(ctx)  # type: ignore[arg-type]
    for _ in range(3):
        driver.judge_once(
            "setup-reply:CMD-ActivateRobot", reply_as_documented, "CMD-ActivateRobot", "x", None, {2000}
        )
    assert [f.requirement for f in reported] == ["CMD-ActivateRobot"]
