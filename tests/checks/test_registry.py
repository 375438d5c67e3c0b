"""The registry of checks, the selection expressions, open rules as notes, and offline re-judging."""

from __future__ import annotations

import pytest

from conformance.checks import (
    Deviation,
    Note,
    observe_stream,
    registered_checks,
    select_checks,
    soften_open,
)
from conformance.spec import Requirement

REQUIRED_CHECKS = {
    "reply_code_documented",
    "payload_conforms",
    "message_grammar",
    "message_framing",
    "no_blanks_on_monitoring_port",
    "sent_on_documented_port",
    "status_after_command",
    "invalid_argument_rejected",
    "unknown_command_rejected",
    "syntax_error_rejected",
    "precondition_refusal",
    "monitoring_period_conformance",
    "periodic_set_conformance",
    "end_of_cycle_last",
    "timestamps_monotonic",
    "checkpoint_reported",
    "eob_eom_conformance",
    "error_mode_entered",
    "refused_in_error_mode",
    "sequence_step_conformance",
}


def test_every_required_check_is_registered_with_its_property() -> None:
    checks = registered_checks()
    assert REQUIRED_CHECKS <= set(checks)
    for check in checks.values():
        assert check.property and check.function.__name__ == check.name


def test_a_selection_picks_names_and_globs_and_removes_exclusions() -> None:
    assert select_checks("payload_conforms") == {"payload_conforms"}
    assert "end_of_cycle_last" not in select_checks("-end_of_cycle_last")
    assert select_checks("monitoring_*,-monitoring_period_conformance") == {"monitoring_port_served"}
    assert select_checks(None) == set(registered_checks())


def test_an_unknown_check_name_is_a_usage_error() -> None:
    with pytest.raises(KeyError):
        select_checks("no_such_check")


def test_a_deviation_on_an_open_rule_becomes_a_note() -> None:
    requirements = {
        "PROTO-MAX-LENGTH": Requirement("PROTO-MAX-LENGTH", "3.2.1", "t", "open", "protocol.yaml"),
        "PROTO-BANNER": Requirement("PROTO-BANNER", "3.2.2", "t", "must", "protocol.yaml"),
    }
    findings = soften_open(
        [
            Deviation(
                requirement="PROTO-MAX-LENGTH",
                section="x",
                expected="[3003]",
                observed="no reply",
                message="m",
            ),
            Deviation(
                requirement="PROTO-BANNER", section="x", expected="[3000]", observed="nothing", message="m"
            ),
        ],
        requirements,
    )
    assert [type(f) for f in findings] == [Note, Deviation]
    assert findings[1].section == "3.2.2"


def test_a_recorded_stream_is_split_into_messages_for_offline_judging() -> None:
    observed = observe_stream(
        [(1.0, b"[3000][Connected]\x00[2007][0,0"), (2.0, b",0,0,0,1,1]\x00")], "monitor"
    )
    assert [o.message.code for o in observed if o.message] == [3000, 2007]
    assert observed[1].port == "monitoring" and observed[1].time == 2.0


def test_every_registered_check_is_shown_failing_by_a_test_of_its_own() -> None:
    from pathlib import Path

    here = Path(__file__).parent
    text = "".join(
        p.read_text(encoding="utf-8") for p in here.glob("test_*.py") if p.name != "test_registry.py"
    )
    untested = [name for name in registered_checks() if f"{name}(" not in text]
    assert untested == []


def test_every_check_names_the_requirements_it_judges() -> None:
    from conformance.spec import load_specs

    specs = load_specs()
    for check in registered_checks().values():
        assert check.judges, check.name
        assert any(check.judges_requirement(rid) for rid in specs.requirements), check.name


def test_a_finding_cannot_be_built_positionally() -> None:
    with pytest.raises(TypeError):
        Deviation("CMD-GetJointVel", "[2152]", "nothing", "m")  # type: ignore[misc]
    with pytest.raises(TypeError):
        Note("CMD-GetJointVel", "nothing", "m")  # type: ignore[misc]


def test_a_reported_finding_takes_the_section_of_its_requirement() -> None:
    from conformance.spec import load_specs

    specs = load_specs()
    (located,) = soften_open(
        [Deviation(requirement="CMD-MoveJoints/reached", expected="e", observed="o", message="m")],
        specs.requirements,
    )
    assert located.section == specs.requirements["CMD-MoveJoints"].section


def test_no_finding_in_the_suite_or_the_checks_is_given_its_section_by_hand() -> None:
    import ast
    from pathlib import Path

    import conformance

    root = Path(conformance.__file__).parent
    # The client checks look the section up by requirement id in the mapping they are given
    # (analyze reports them without the Driver); soften_open is the lookup itself.
    allowed = {root / "checks" / "_client.py", root / "checks" / "_requirements.py"}
    handed: list[str] = []
    for path in [*root.glob("suite/*.py"), *root.glob("checks/*.py"), *root.glob("engine/*.py")]:
        if path in allowed:
            continue
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Call) and getattr(node.func, "id", None) in ("Deviation", "Note"):
                if any(keyword.arg == "section" for keyword in node.keywords):
                    handed.append(f"{path.name}:{node.lineno}")
    assert handed == []


def test_a_selection_of_checks_minus_exclusions() -> None:
    # --checks A --exclude-checks B reaches select_checks as [A, "-B"] (RunConfig.selected_checks).
    from conformance.checks import UnknownCheck, select_checks

    assert select_checks(["payload_*", "-payload_conforms"]) == set()
    everything_but = select_checks(["-reply_code_documented"])
    assert "reply_code_documented" not in everything_but
    assert "payload_conforms" in everything_but
    with pytest.raises(UnknownCheck, match="no_such_check"):
        select_checks(["-no_such_check"])
