"""The strategies of conformance.strategies say what the spec says: valid values inside every range and
value set, invalid ones outside every accepted one, frames that decode to the frames they announce."""

from __future__ import annotations

import re

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from conformance.protocol import Frame, FrameDecoder, parse_command
from conformance.spec import CommandSpec, SpecSet, load_specs
from conformance.strategies import (
    DECIDED_KINDS,
    OPEN_RULES,
    UNKNOWN_PREFIX,
    FrameKind,
    FramePlan,
    Invocation,
    Probe,
    ProbeKind,
    Query,
    argument_probes,
    boundary_invocations,
    boundary_values,
    domain_of,
    domains_of,
    explicit_frame_plans,
    frame_plans,
    generatable,
    invocations,
    unknown_names,
    valid_invocation,
    valid_values,
    wrong_case_names,
)

SPECS: SpecSet = load_specs()
GENERATABLE = [c for c in SPECS.commands.values() if generatable(SPECS, c) and c.args]
QUERIES = [Query("GetRobotSerial()", 2083), Query("GetFwVersion()", 2081), Query("GetProductType()", 2084)]
KNOWN = frozenset(name.lower() for name in SPECS.commands)


def _command(name: str) -> CommandSpec:
    return SPECS.commands[name]


def test_a_range_of_the_robot_profile_gives_its_bounds_and_their_neighbours_first() -> None:
    # specs/robots/mcs500.yaml: SetConfTurn ct in -10…10 (MC › SetConfTurn)
    assert boundary_values(domain_of(SPECS, _command("SetConfTurn"), 0))[:4] == ("10", "-10", "9", "-9")
    # a value set: the largest, the smallest, then the others
    assert boundary_values(domain_of(SPECS, _command("SetMoveDurationCfg"), 0)) == ("4", "0", "1")


def test_an_in_band_special_and_a_may_accept_range_are_neither_past_a_bound() -> None:
    checkpoint = domain_of(SPECS, _command("SetCheckpoint"), 0)  # 1–8000, may accept 8001–8191
    assert checkpoint.outer_high() == 8191
    assert not checkpoint.accepts(8001) and checkpoint.may_be_accepted(8001)
    approach = domain_of(SPECS, _command("SetMoveJumpApproachVel"), 0)  # 0.001–700, 0 = cancel
    assert approach.accepts(0) and not approach.accepts(0.0005)


def test_the_first_boundary_example_puts_every_argument_at_its_upper_bound_with_blanks_after_commas() -> None:
    first = boundary_invocations(SPECS, _command("SetMoveJumpHeight"))[0]
    assert first.text == "SetMoveJumpHeight(102, 102, 102, 102)"
    assert boundary_invocations(SPECS, _command("GetJointLimits"))[0].text == "GetJointLimits(4)"


@settings(max_examples=300)
@given(st.data())
def test_a_valid_invocation_parses_to_its_command_with_every_argument_accepted(data: st.DataObject) -> None:
    command = data.draw(st.sampled_from(GENERATABLE))
    invocation = data.draw(valid_invocation(SPECS, command))
    parsed = parse_command(invocation.text)
    assert parsed.command is not None and not parsed.issues, invocation.text
    assert parsed.command.name == command.name
    assert parsed.command.args == invocation.args
    for domain, text in zip(domains_of(SPECS, command), invocation.args, strict=False):
        if domain.numeric:
            assert domain.accepts(float(text)), (invocation.text, domain)
            assert "e" not in text.lower() and len(text.partition(".")[2]) <= 6, text
        elif domain.pattern is not None:
            assert re.fullmatch(domain.pattern, text), text


@settings(max_examples=500)
@given(st.data())
def test_a_decided_probe_past_a_bound_is_outside_every_accepted_value_and_never_moves_a_joint(
    data: st.DataObject,
) -> None:
    command = data.draw(st.sampled_from(GENERATABLE))
    base = boundary_invocations(SPECS, command)[0].args
    probe = data.draw(argument_probes(SPECS, command, base, DECIDED_KINDS))
    assert probe.kind in DECIDED_KINDS and probe.expected, probe
    if probe.kind in (ProbeKind.PAST_BOUND, ProbeKind.HUGE):
        assert probe.argument is not None
        domain = domain_of(SPECS, command, probe.argument)
        value = float(parse_command(probe.text).command.args[probe.argument])  # type: ignore[union-attr]
        assert not domain.accepts(value) and not domain.may_be_accepted(value), probe
        assert not domain.joint, "a joint position of a motion command is never sent past its limit"
        assert probe.expected == {command.args[probe.argument].range_error or 1003}


@settings(max_examples=300)
@given(st.data())
def test_an_open_probe_expects_nothing_and_keeps_its_value_inside_the_range(data: st.DataObject) -> None:
    command = data.draw(st.sampled_from(GENERATABLE))
    base = boundary_invocations(SPECS, command)[0].args
    probe = data.draw(argument_probes(SPECS, command, base, frozenset(OPEN_RULES)))
    assert not probe.decided and probe.expected == frozenset()
    rule = SPECS.requirements[OPEN_RULES[probe.kind]]
    # Spellings and case have open rules of their own; the syntax rule states no other blank.
    assert rule.kind == "open" or rule.id == "PROTO-COMMAND-SYNTAX"
    if probe.kind in (ProbeKind.EXPONENT, ProbeKind.MANY_DECIMALS):
        text = parse_command(probe.text).command.args[probe.argument or 0]  # type: ignore[union-attr]
        assert domain_of(SPECS, command, probe.argument or 0).accepts(float(text)), probe


@given(unknown_names(SPECS))
def test_an_unknown_name_is_no_command_of_the_spec_in_any_case(probe: Probe) -> None:
    name = probe.text.split("(", 1)[0]
    assert name.startswith(UNKNOWN_PREFIX) and name.lower() not in KNOWN
    assert probe.expected == {1001}


@given(wrong_case_names([_command("GetRobotSerial"), _command("GetFwVersion")]))
def test_a_wrong_case_name_differs_from_the_command_only_in_case(probe: Probe) -> None:
    name = probe.text[:-2]
    assert probe.command is not None
    assert name != probe.command and name.lower() == probe.command.lower()


@given(invocations(SPECS, [_command("SetIoSim"), _command("SetTorqueLimits")]))
def test_arguments_are_separated_by_a_comma_and_optional_blanks_only(invocation: Invocation) -> None:
    text = invocation.text
    inner = text[text.index("(") + 1 : -1]
    assert re.fullmatch(r"[^ ,]+(, ?[^ ,]+)*", inner), text


def _frames_of(writes: tuple[bytes, ...]) -> list[bytes]:
    decoder = FrameDecoder(accept_eol=True)
    frames: list[bytes] = []
    for data in writes:
        frames += [item.data for item in decoder.feed(data) if isinstance(item, Frame)]
    return frames


@settings(max_examples=300)
@given(frame_plans(QUERIES, KNOWN, 64))
def test_the_writes_of_a_frame_plan_decode_to_the_frames_it_expects(plan: FramePlan) -> None:
    writes, frames, kind = plan.writes, plan.frames, plan.kind
    decoded = _frames_of(writes)
    if kind is FrameKind.OVERLONG:
        decoder = FrameDecoder(max_length=64, accept_eol=True)
        items = [item for data in writes for item in decoder.feed(data)]
        assert len(items) == 2 and not isinstance(items[0], Frame), items
        return
    assert [f.decode("ascii") for f in decoded] == [frame.text for frame in frames], plan
    if kind in (FrameKind.SPLIT, FrameKind.COALESCED, FrameKind.MIXED_TERMINATORS):
        assert all(frame.exact and len(frame.codes) == 1 for frame in frames)


def test_the_explicit_frame_plans_cover_every_kind_once() -> None:
    plans = explicit_frame_plans(QUERIES, KNOWN, 64)
    assert [plan.kind for plan in plans] == list(FrameKind)
    mixed = next(plan for plan in plans if plan.kind is FrameKind.MIXED_TERMINATORS)
    assert [f.requirement for f in mixed.frames] == [
        "PROTO-TERMINATOR-NUL",
        "PROTO-TERMINATOR-EOL",
        "PROTO-TERMINATOR-CRLF",
        "PROTO-TERMINATOR-NUL",
    ]
    embedded = next(plan for plan in plans if plan.kind is FrameKind.EMBEDDED_NUL)
    # "GetRobotSerial" then "()": the bare name is the command (PROTO-COMMAND-NO-PARENS), "()" a refusal
    assert [f.requirement for f in embedded.frames] == ["PROTO-COMMAND-NO-PARENS", "PROTO-UNKNOWN-COMMAND"]


@pytest.mark.parametrize("command", GENERATABLE, ids=[c.name for c in GENERATABLE])
def test_every_generatable_command_has_boundary_examples_and_draws_values(command: CommandSpec) -> None:
    examples = boundary_invocations(SPECS, command)
    assert examples and all(example.name == command.name for example in examples)
    for domain in domains_of(SPECS, command):
        assert not valid_values(domain).is_empty, domain
