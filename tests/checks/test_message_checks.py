"""Checks on single messages: grammar, framing, blanks, payload shape and port."""

from __future__ import annotations

from checks.builders import CODES, JOINT_VEL, STATUS, TARGET_JOINTS, message, observed
from conformance.checks import (
    Deviation,
    Note,
    message_framing,
    message_grammar,
    no_blanks_on_monitoring_port,
    payload_conforms,
    sent_on_documented_port,
)


def test_a_well_formed_message_passes_the_grammar() -> None:
    assert message_grammar(observed(b"[2007][1,1,0,0,0,1,1]\x00")) == []


def test_a_three_digit_code_breaks_the_grammar() -> None:
    (finding,) = message_grammar(observed(b"[207][1]"))
    assert isinstance(finding, Deviation)
    assert finding.requirement == "PROTO-MESSAGE-FORMAT"


def test_text_after_the_body_breaks_the_grammar() -> None:
    (finding,) = message_grammar(observed(b"[2007][1,1,0,0,0,1,1]x"))
    assert finding.requirement == "PROTO-MESSAGE-FORMAT"


def test_a_non_ascii_byte_breaks_the_ascii_rule() -> None:
    findings = message_grammar(observed("[2083][M500-é]".encode("latin-1")))
    assert [f.requirement for f in findings] == ["PROTO-ASCII"]


def test_nul_separated_messages_pass_the_framing_check() -> None:
    assert message_framing(b"[3000][Connected to MCS500]\x00[2007][0,0,0,0,0,1,1]\x00", "control") == []


def test_messages_ended_by_line_feeds_break_the_framing_rule() -> None:
    (finding,) = message_framing(b"[3000][Connected to MCS500]\n[2007][0,0,0,0,0,1,1]\n", "monitor")
    assert isinstance(finding, Deviation)
    assert finding.requirement == "PROTO-MESSAGE-NUL"


def test_two_nuls_between_messages_break_the_framing_rule() -> None:
    (finding,) = message_framing(b"[2026][0,0,0,0]\x00\x00[2230][1]\x00", "monitor")
    assert "more than one NUL" in finding.message


def test_a_message_never_terminated_breaks_the_framing_rule() -> None:
    (finding,) = message_framing(b"[2026][0,0,0,0]\x00[2230][15000]", "monitor")
    assert "never terminated" in finding.message


def test_a_monitoring_message_without_blanks_passes() -> None:
    assert no_blanks_on_monitoring_port(observed(b"[2007][1,1,0,0,0,1,1]", "monitor"), CODES) == []


def test_the_banner_text_may_contain_blanks_on_the_monitoring_port() -> None:
    assert no_blanks_on_monitoring_port(observed(b"[3000][Connected to MCS500]", "monitor"), CODES) == []


def test_a_blank_between_values_on_the_monitoring_port_is_a_deviation() -> None:
    (finding,) = no_blanks_on_monitoring_port(observed(b"[2007][1, 1,0,0,0,1,1]", "monitor"), CODES)
    assert isinstance(finding, Deviation)
    assert finding.requirement == "PROTO-MONITOR-NO-BLANKS"


def test_a_blank_between_the_brackets_on_the_monitoring_port_is_a_deviation() -> None:
    (finding,) = no_blanks_on_monitoring_port(observed(b"[2007] [1,1,0,0,0,1,1]", "monitor"), CODES)
    assert isinstance(finding, Deviation)


def test_a_blank_on_the_control_port_is_only_a_note() -> None:
    (finding,) = no_blanks_on_monitoring_port(observed(b"[2007][1, 1,0,0,0,1,1]", "control"), CODES)
    assert isinstance(finding, Note)
    assert finding.requirement == "PROTO-CONTROL-BLANKS"


def test_a_status_with_seven_integers_conforms() -> None:
    assert payload_conforms(message("[2007][1,1,0,0,0,1,1]"), STATUS) == []


def test_a_status_with_a_missing_field_does_not_conform() -> None:
    (finding,) = payload_conforms(message("[2007][1,1,0,0,0,1]"), STATUS)
    assert isinstance(finding, Deviation)
    assert finding.requirement == "CODE-2007"


def test_a_float_where_an_integer_is_documented_does_not_conform() -> None:
    (finding,) = payload_conforms(message("[2007][1,1,0,0.5,0,1,1]"), STATUS)
    assert "not-an-integer" in finding.message


def test_ten_decimals_break_the_number_format() -> None:
    (finding,) = payload_conforms(message("[2152][25.0000000001]"), JOINT_VEL)
    assert isinstance(finding, Deviation)
    assert finding.requirement == "PROTO-NUMBER-FORMAT"


def test_nine_decimals_are_allowed() -> None:
    assert payload_conforms(message("[2152][25.000000001]"), JOINT_VEL) == []


def test_a_value_outside_the_enumeration_does_not_conform() -> None:
    from checks.builders import code

    activation = code(2007, ("as",), ("int",), values={"as": (0, 1)})
    (finding,) = payload_conforms(message("[2007][7]"), activation)
    assert "value-not-allowed" in finding.message


def test_a_payload_matching_only_another_reading_is_a_note() -> None:
    (finding,) = payload_conforms(message("[2200][15000,0,0,0]"), TARGET_JOINTS)
    assert isinstance(finding, Note)
    assert "ERRATA-I-9" in finding.message


def test_a_status_on_the_monitoring_port_is_on_a_documented_port() -> None:
    assert sent_on_documented_port(observed(b"[2007][1,1,0,0,0,1,1]", "monitor"), CODES) == []


def test_a_control_only_reply_on_the_monitoring_port_is_a_deviation() -> None:
    (finding,) = sent_on_documented_port(observed(b"[2152][25]", "monitor"), CODES)
    assert isinstance(finding, Deviation)
    assert finding.requirement == "CODE-2152"


def test_monitoring_data_on_the_control_port_needs_control_port_monitoring() -> None:
    cycle_end = observed(b"[2230][15000]", "control")
    assert isinstance(sent_on_documented_port(cycle_end, CODES)[0], Deviation)
    assert sent_on_documented_port(cycle_end, CODES, control_port_monitoring=True) == []


def test_a_code_outside_the_tables_is_only_a_note() -> None:
    (finding,) = sent_on_documented_port(observed(b"[3033][1]", "control"), CODES)
    assert isinstance(finding, Note)


def test_a_value_another_accepted_reading_allows_is_a_note() -> None:
    from checks.builders import code
    from conformance.spec import PayloadModel, Reading

    standstill = code(
        3085,
        ("state",),
        ("int",),
        values={"state": (0, 2)},
        readings=(
            Reading(
                source="3.3.10",
                payload=PayloadModel(fields=("state",), types=("int",), values={"state": (0, 1, 2)}),
                accepted=True,
                errata="ERRATA-I-24",
            ),
        ),
    )
    (finding,) = payload_conforms(message("[3085][1]"), standstill)
    assert isinstance(finding, Note)
    assert isinstance(payload_conforms(message("[3085][7]"), standstill)[0], Deviation)


def test_a_port_only_another_reading_gives_is_a_note() -> None:
    from checks.builders import code
    from conformance.spec import Reading

    version = code(
        2082,
        ("version",),
        ("string",),
        ports=("monitoring",),
        readings=(Reading(source="mecademicpy", ports=("control", "monitoring"), accepted=True),),
    )
    (finding,) = sent_on_documented_port(observed(b"[2082][11.1.4.4242]", "control"), {2082: version})
    assert isinstance(finding, Note)


def test_a_code_commands_name_as_a_reply_is_documented_on_the_control_port() -> None:
    from checks.builders import code

    version = code(2082, ("version",), ("string",), ports=("monitoring",))
    found = sent_on_documented_port(
        observed(b"[2082][11.1.4.4242]", "control"), {2082: version}, False, (), {2082}
    )
    assert found == []
