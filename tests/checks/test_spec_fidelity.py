"""Issue 9 (spec fidelity): the repository's specs judge a robot that follows the chapter as conformant.

Each test runs a check against the real ``specs/`` entry: the reading the sources support passes (or is
at most a note), the one they refute is still a deviation.
"""

from __future__ import annotations

import pytest

from checks.builders import message, observed
from conformance.checks import (
    Deviation,
    Note,
    payload_conforms,
    reply_code_documented,
    sent_on_documented_port,
    variant_handled,
)
from conformance.spec import SpecSet, load_specs


@pytest.fixture(scope="module")
def specs() -> SpecSet:
    return load_specs()


# ---------------------------------------------------------------- 1. CODE-3085 (ERRATA-I-24)
def test_a_standstill_fault_reported_as_3085_1_fits_the_code_as_section_3_3_10_sends_it(
    specs: SpecSet,
) -> None:
    assert payload_conforms(message("[3085][1]"), specs.codes[3085]) == []


def test_a_standstill_fault_state_outside_0_1_2_is_still_a_deviation(specs: SpecSet) -> None:
    (finding,) = payload_conforms(message("[3085][3]"), specs.codes[3085])
    assert isinstance(finding, Deviation)
    assert finding.requirement == "CODE-3085"


def test_every_payload_the_standstill_sequence_requires_fits_code_3085(specs: SpecSet) -> None:
    sequence = specs.sequences["SEQ-STANDSTILL-FAULT"]
    payloads = [
        m.payload
        for step in (*sequence.steps, *sequence.recovery)
        if step.expect is not None
        for m in step.expect.messages
        if m.code == 3085 and m.payload is not None
    ]
    assert payloads, "the sequence expects [3085] payloads"
    for payload in payloads:
        assert payload_conforms(message(f"[3085][{','.join(payload)}]"), specs.codes[3085]) == []


# ---------------------------------------------------------------- 2. CODE-2340 / CODE-2341 without an MVK01
@pytest.mark.parametrize("code", [2340, 2341])
def test_a_module_less_reply_without_pin_values_is_informational_not_a_deviation(
    specs: SpecSet, code: int
) -> None:
    findings = payload_conforms(message(f"[{code}][12500,1]"), specs.codes[code])
    assert findings and all(isinstance(f, Note) for f in findings), findings


@pytest.mark.parametrize("code", [2340, 2341])
def test_a_reply_with_eight_pins_passes_and_one_with_three_is_a_deviation(specs: SpecSet, code: int) -> None:
    assert payload_conforms(message(f"[{code}][12500,1,0,1,0,0,0,0,0,1]"), specs.codes[code]) == []
    (finding,) = payload_conforms(message(f"[{code}][12500,1,0,1,0]"), specs.codes[code])
    assert isinstance(finding, Deviation)


# ---------------------------------------------------------------- 3. ERRATA-I-31 applied
def test_set_cart_lin_vel_is_a_producer_of_2051_like_every_velocity_setter(specs: SpecSet) -> None:
    for name in ("SetCartLinVel", "SetCartAngVel", "SetJointVel", "SetCartAcc", "SetJointAcc"):
        assert name in specs.codes[2051].commands, name
        assert 2051 in specs.commands[name].emits, name


def test_a_2051_after_set_cart_lin_vel_is_judged_like_one_after_set_cart_ang_vel(specs: SpecSet) -> None:
    reply = message("[2051][Cartesian linear velocity 150 will be limited to 15 due to recovery mode]")
    lin = reply_code_documented(specs.commands["SetCartLinVel"], reply, specs.codes)
    ang = reply_code_documented(specs.commands["SetCartAngVel"], reply, specs.codes)
    assert not [f for f in lin if isinstance(f, Deviation)]
    assert [type(f) for f in lin] == [type(f) for f in ang]


# ---------------------------------------------------------------- 4. ERRATA-S-2 / ERRATA-P-6 match the data
def test_the_vendor_client_names_are_in_the_command_set_open_and_named_by_errata_p_6(specs: SpecSet) -> None:
    vendor = sorted(name for name, command in specs.commands.items() if command.source == "mecademicpy")
    assert vendor == ["GetFwVersionFull", "GetRtI2t", "GetRtTemperature", "ResetPStop2"]
    erratum = specs.errata["ERRATA-P-6"]
    for name in vendor:
        assert specs.commands[name].open, name
        assert name in erratum.reading, name
        assert f"CMD-{name}" in erratum.affects, name
    assert "not in the spec's command set" not in erratum.reading


def test_errata_s_2_names_the_producers_codes_yaml_gives_2250_and_2251(specs: SpecSet) -> None:
    reading = specs.errata["ERRATA-S-2"].reading
    assert "producers []" not in reading
    for code, name in ((2250, "GetRtTemperature"), (2251, "GetRtI2t")):
        assert specs.codes[code].commands == (name,)
        assert name in reading


# ---------------------------------------------------------------- 7. CODE-3031 is never a TCP message
def test_a_3031_on_the_control_port_is_a_deviation_since_it_lives_in_the_ethernet_ip_assembly(
    specs: SpecSet,
) -> None:
    raw = b"[3031][A previously received text API command was incorrect.]\x00"
    (finding,) = sent_on_documented_port(observed(raw, "control"), specs.codes)
    assert isinstance(finding, Deviation)
    assert finding.requirement == "CODE-3031"


# ---------------------------------------------------------------- ERRATA-R-10: the silent prefix is handled
def test_a_silent_command_refused_as_unknown_is_a_deviation_on_the_must_rule() -> None:
    reference = message("[2007][1,1,0,0,0,1,1]")
    (finding,) = variant_handled(
        "PROTO-SILENT-PREFIX", "-GetStatusRobot()", reference, message("[1001][Unknown]")
    )
    assert isinstance(finding, Deviation)
    assert finding.requirement == "PROTO-SILENT-PREFIX"


def test_a_silent_command_with_another_reply_shape_is_still_handled() -> None:
    reference = message("[2007][1,1,0,0,0,1,1]")
    assert variant_handled("PROTO-SILENT-PREFIX", "-GetStatusRobot()", reference, None) == []
    assert variant_handled("PROTO-SILENT-PREFIX", "x", reference, message("[2007][1,1]")) == []


def test_the_same_replies_and_crlf_are_open_rules_and_their_must_parents_stay_must(specs: SpecSet) -> None:
    kinds = {rid: specs.requirements[rid].kind for rid in specs.requirements if rid.startswith("PROTO-")}
    assert kinds["PROTO-SILENT-PREFIX-REPLIES"] == "open"
    assert kinds["PROTO-TERMINATOR-CRLF"] == "open"
    assert kinds["PROTO-SILENT-PREFIX"] == "must"
    assert kinds["PROTO-TERMINATOR-EOL"] == "must"


# ---------------------------------------------------------------- 5, 6, 8, 9, 10 in the data
def test_pm_after_reset_error_is_one_reading_in_the_sequences_and_the_rule(specs: SpecSet) -> None:
    assert "pm stays 1" in specs.protocol.rule("PROTO-ERROR-MODE-RESUME-NEEDED").text
    for sequence_id in ("SEQ-ERROR-MODE", "SEQ-TORQUE-LIMIT-ERROR"):
        steps = [s for s in specs.sequences[sequence_id].steps if s.send == "ResetError"]
        assert steps and all(s.status.get("pm") == 1 for s in steps), sequence_id


def test_commands_whose_success_reply_is_not_stated_are_all_open_on_replies(specs: SpecSet) -> None:
    for name in (
        "SetMonitoringInterval", "EnableEtherNetIp", "EnableProfinet", "SetNetworkOptions", "SetRobotName",
        "LogTrace", "LogUserCommands", "SetRtc", "RebootRobot", "SwitchToEtherCat",
    ):  # fmt: skip
        assert "replies" in specs.commands[name].open_keys, name
        assert "ERRATA-R-1" in specs.commands[name].errata, name


def test_set_network_options_records_its_category_conflict(specs: SpecSet) -> None:
    command = specs.commands["SetNetworkOptions"]
    assert command.category == "configuration" and command.execution == "instantaneous"
    assert "ERRATA-R-4" in command.errata


def test_the_watchdog_note_says_the_robot_drops_when_no_refresh_arrives_in_time(specs: SpecSet) -> None:
    notes = " ".join(s.notes or "" for s in specs.sequences["SEQ-CONNECTION-WATCHDOG"].steps)
    assert "before 0.5 s have passed without a refresh" not in notes
    assert "no ConnectionWatchdog received before the timeout" in notes


def test_errata_i_1_places_3081_in_section_3_3_4(specs: SpecSet) -> None:
    assert "enabling-device code of 3.3.4" in specs.errata["ERRATA-I-1"].reason
