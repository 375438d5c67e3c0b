"""The engine against deviating endpoints: silence judged by a liveness probe, blocked set-ups, the run's
bound and merged findings — on fake cases against a tiny in-test endpoint (tests/engine/engine_fakes.py)."""

from __future__ import annotations

import json
import time
from pathlib import Path
from typing import Any
from xml.etree import ElementTree

import jsonschema
from engine_fakes import CaseSet, FakeEndpoint, case, fake_specs, run_args, status_passes

from conformance.app import run_suite
from conformance.checks._findings import Deviation, merge_findings
from conformance.engine import CaseContext
from conformance.reporting._json import report_schema


def _target(endpoint: FakeEndpoint, report_dir: Path, **overrides: object) -> Any:
    return run_args(
        report_dir, target="127.0.0.1", control_port=endpoint.port, monitor_port=endpoint.port, **overrides
    )


def _report(report_dir: Path) -> dict[str, Any]:
    loaded: dict[str, Any] = json.loads((report_dir / "report.json").read_text())
    jsonschema.validate(loaded, report_schema())
    return loaded


def _cases(report_dir: Path) -> dict[str, dict[str, Any]]:
    return {entry["id"]: entry for entry in _report(report_dir)["cases"]}


def waits_for_an_answer_that_never_comes(ctx: CaseContext) -> None:
    """Sends a command the endpoint ignores and waits for its reply (the spec demands one)."""
    ctx.control.request("Ignored()", [2999], timeout=ctx.timeout(1.0))


def test_silence_from_an_endpoint_that_still_answers_is_a_deviation_on_the_requirement_that_asked(
    tmp_path: Path,
) -> None:
    with FakeEndpoint(ignores={"Ignored"}) as endpoint:
        cases = CaseSet(
            [case("CMD-Ignored", waits_for_an_answer_that_never_comes), case("A-2", status_passes)]
        )
        code = run_suite(_target(endpoint, tmp_path), specs=fake_specs(), collect=cases)
    assert code == 1
    entries = _cases(tmp_path)
    silent = entries["CMD-Ignored"]
    assert silent["outcome"] == "deviation"
    (deviation,) = silent["deviations"]
    assert deviation["requirement"] == "CMD-Ignored"
    assert deviation["expected"].startswith("a message with code [2999] on the control port")
    assert "nothing came" in deviation["observed"] and "GetStatusRobot" in deviation["observed"]
    assert entries["A-2"]["outcome"] == "passed"


def test_silence_from_an_endpoint_that_answers_nothing_is_an_error_and_the_run_stops_waiting(
    tmp_path: Path,
) -> None:
    with FakeEndpoint() as endpoint:

        def goes_mute(ctx: CaseContext) -> None:
            endpoint.mute.set()
            ctx.control.request("GetStatusRobot()", [2007], timeout=ctx.timeout(1.0))

        cases = CaseSet(
            [case("A-1", status_passes), case("A-2", goes_mute)]
            + [case(f"B-{n}", status_passes, budget_s=30) for n in range(20)]
        )
        started = time.monotonic()
        code = run_suite(_target(endpoint, tmp_path), specs=fake_specs(), collect=cases)
        elapsed = time.monotonic() - started
    assert code == 2
    entries = _cases(tmp_path)
    assert entries["A-2"]["outcome"] == "error" and entries["A-2"]["deviations"] == []
    assert "did not answer the liveness probe" in entries["A-2"]["reason"]
    assert all(entries[f"B-{n}"]["outcome"] == "error" for n in range(20))
    assert "stopped answering" in entries["B-19"]["reason"]
    assert not any(entry["deviations"] for entry in entries.values())
    # Two probes, each a wait on the session and a new connection (liveness 2 s × 0.5 quick), then
    # nothing more is waited for: not 20 case budgets.
    assert elapsed < 20


def test_a_setup_the_endpoint_breaks_is_reported_once_and_blocks_later_cases_at_once(tmp_path: Path) -> None:
    attempts: list[str] = []

    def needs_activation(ctx: CaseContext) -> None:
        ctx.check_blocked("activated")
        attempts.append(ctx.case_id)
        ctx.report_once(
            "setup-failed:activated",
            Deviation(
                requirement="CMD-ActivateRobot",
                section="RC › ActivateRobot",
                expected="[2000]",
                observed="[2001]",
                message="did not activate",
            ),
        )
        ctx.block("activated", "CMD-ActivateRobot", "ActivateRobot() answered [2001]; as=0")

    with FakeEndpoint() as endpoint:
        cases = CaseSet(
            [case(f"C-{n}", needs_activation, requirements=[f"CMD-C{n}"]) for n in range(12)]
            + [case("A-9", status_passes)]
        )
        code = run_suite(_target(endpoint, tmp_path), specs=fake_specs(), collect=cases)
    assert code == 1  # the deviation that blocks them is reported
    assert attempts == ["C-0"]  # the set-up was tried once, not twelve times
    report = _report(tmp_path)
    entries = {entry["id"]: entry for entry in report["cases"]}
    first = entries["C-0"]
    assert first["outcome"] == "deviation"
    assert first["deviations"][0]["requirement"] == "CMD-ActivateRobot"
    assert first["reason"].startswith("could not go on: blocked by CMD-ActivateRobot")
    for n in range(1, 12):
        entry = entries[f"C-{n}"]
        assert entry["outcome"] == "blocked" and entry["deviations"] == []
        assert entry["reason"] == (
            "blocked by CMD-ActivateRobot: ActivateRobot() answered [2001]; as=0 (see case C-0)"
        )
    assert entries["A-9"]["outcome"] == "passed"
    assert report["summary"]["blocked"] == 11 and report["summary"]["deviations"] == 1
    # Blocked cases exercised nothing: their requirements stay unexercised.
    assert report["coverage"]["requirements"]["exercised"] >= 1
    junit = ElementTree.parse(tmp_path / "junit.xml").getroot()
    blocked = [c for c in junit.iter("testcase") if c.find("skipped") is not None]
    assert len(blocked) == 11
    assert all(c.find("skipped").get("type") == "blocked" for c in blocked)  # type: ignore[union-attr]


def test_every_run_ends_by_its_bound_and_says_why_the_rest_did_not_run(tmp_path: Path) -> None:
    with FakeEndpoint(ignores={"Ignored"}) as endpoint:
        cases = CaseSet([case(f"S-{n}", waits_for_an_answer_that_never_comes) for n in range(40)])
        started = time.monotonic()
        code = run_suite(_target(endpoint, tmp_path, max_duration_s=3.0), specs=fake_specs(), collect=cases)
        elapsed = time.monotonic() - started
    assert elapsed < 3.0 + 5.0  # the bound, plus one probe of the case that was running
    report = _report(tmp_path)
    assert report["suite"]["bound_s"] == 3.0
    outcomes = [entry["outcome"] for entry in report["cases"]]
    assert outcomes[0] == "deviation" and outcomes[-1] == "error"
    assert report["cases"][-1]["reason"].startswith("not run: the run reached its bound of 3 s")
    assert code == 1


def test_findings_of_one_rule_on_one_message_kind_are_merged_with_a_count_and_the_last_example() -> None:
    findings = [
        Deviation(
            requirement="MON-X",
            section="3.1.2",
            expected="[2026] with 4 fields",
            observed=f"[2026][{n},1,2]",
            message="field missing",
        )
        for n in range(687)
    ] + [
        Deviation(
            requirement="MON-X",
            section="3.1.2",
            expected="[2027] with 4 fields",
            observed="[2027][1,2]",
            message="field missing",
        )
    ]
    merged = merge_findings(findings)
    assert len(merged) == 2
    first, other = merged
    assert first.count == 687 and first.observed == "[2026][0,1,2]"
    assert first.last_observed == "[2026][686,1,2]"
    assert other.count == 1 and other.last_observed == ""


def test_the_merged_count_reaches_report_json(tmp_path: Path) -> None:
    def repeats(ctx: CaseContext) -> None:
        ctx.control.request("GetStatusRobot()", [2007], timeout=ctx.timeout(5))
        for n in range(50):
            ctx.report(
                Deviation(
                    requirement="CODE-2007",
                    section="3.2.2",
                    expected="7 fields",
                    observed=f"[2007][{n}]",
                    message="short status",
                )
            )

    with FakeEndpoint() as endpoint:
        run_suite(_target(endpoint, tmp_path), specs=fake_specs(), collect=CaseSet([case("R-1", repeats)]))
    (deviation,) = _cases(tmp_path)["R-1"]["deviations"]
    assert deviation["count"] == 50 and deviation["last_observed"] == "[2007][49]"
