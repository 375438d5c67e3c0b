"""Status, monitoring-stream, motion and sequence checks."""

from __future__ import annotations

from checks.builders import CODES, message
from conformance.checks import (
    Deviation,
    ExpectedMessage,
    Note,
    checkpoint_reported,
    cycle_timestamps,
    enabled_set_reported,
    end_of_cycle_last,
    eob_eom_conformance,
    monitoring_period_conformance,
    periodic_set_conformance,
    position_reached,
    sequence_step_conformance,
    status_after_command,
    status_change_announced,
    timestamps_monotonic,
)
from conformance.protocol import RobotMessage


def cycles(count: int, period_us: int = 15000, start: int = 1_000_000) -> list[RobotMessage]:
    stream: list[RobotMessage] = []
    for index in range(count):
        t = start + index * period_us
        stream += [
            message("[2026][0.0000,0.0000,0.0000,0.0000]"),
            message("[2027][225.0000,0.0000,0.0000,0.0000]"),
            message(f"[2228][{t},0,0,0,0]"),
            message(f"[2230][{t}]"),
        ]
    return stream


def test_a_status_with_the_expected_fields_passes() -> None:
    status = message("[2007][1,1,0,0,0,1,1]")
    assert status_after_command(status, {"as": 1, "es": 0, "hs": None}, "CMD-ActivateRobot", "x") == []


def test_a_status_with_a_wrong_field_is_a_deviation() -> None:
    status = message("[2007][0,0,0,0,0,1,1]")
    (finding,) = status_after_command(status, {"as": 1}, "CMD-ActivateRobot", "ActivateRobot")
    assert isinstance(finding, Deviation)
    assert "as=0" in finding.observed


def test_a_status_with_a_missing_field_is_a_deviation() -> None:
    (finding,) = status_after_command(message("[2007][1,1,0,0,0,1]"), {"as": 1}, "R", "x")
    assert "not 7 integers" in finding.message


def test_no_status_at_all_is_a_deviation() -> None:
    assert len(status_after_command(None, {"as": 1}, "R", "x")) == 1


def test_a_status_change_announced_on_monitoring_passes() -> None:
    stream = [message("[2007][0,0,0,0,0,1,1]"), message("[2007][1,1,0,0,0,1,1]")]
    assert status_change_announced(stream, {"as": 1}, "MON-STATE-ON-CHANGE", "ActivateRobot") == []


def test_a_status_change_not_announced_is_a_deviation() -> None:
    stream = [message("[2007][0,0,0,0,0,1,1]")]
    (finding,) = status_change_announced(stream, {"as": 1}, "MON-STATE-ON-CHANGE", "ActivateRobot")
    assert finding.requirement == "MON-STATE-ON-CHANGE"


def test_a_mean_period_equal_to_the_interval_passes() -> None:
    stamps = cycle_timestamps(cycles(20))
    assert monitoring_period_conformance(stamps, 0.015, "MON-INTERVAL") == []


def test_a_doubled_period_is_a_deviation() -> None:
    stamps = cycle_timestamps(cycles(20, period_us=30000))
    (finding,) = monitoring_period_conformance(stamps, 0.015, "MON-INTERVAL")
    assert isinstance(finding, Deviation)


def test_arrival_times_at_the_wrong_rate_are_a_deviation() -> None:
    stamps = cycle_timestamps(cycles(20))
    arrivals = [index * 0.05 for index in range(20)]
    (finding,) = monitoring_period_conformance(stamps, 0.015, "MON-INTERVAL", arrival_times=arrivals)
    assert "arrive" in finding.message


def test_too_few_cycles_are_a_deviation() -> None:
    assert len(monitoring_period_conformance([1, 2], 0.015, "MON-INTERVAL")) == 1


def test_cycles_with_exactly_the_expected_codes_pass() -> None:
    findings = periodic_set_conformance(cycles(5), {2026, 2027, 2228}, CODES, "MON-DEFAULT-PERIODIC")
    assert findings == []


def test_a_missing_periodic_code_is_a_deviation() -> None:
    stream = [m for m in cycles(5) if m.code != 2027]
    findings = periodic_set_conformance(stream, {2026, 2027, 2228}, CODES, "MON-DEFAULT-PERIODIC")
    assert [f.requirement for f in findings] == ["MON-DEFAULT-PERIODIC"]
    assert "[2027]" in findings[0].observed


def test_a_periodic_code_not_enabled_is_a_deviation() -> None:
    stream = cycles(5)
    stream.insert(1, message("[2200][1000000,0,0,0,0]"))
    stream.insert(7, message("[2200][1015000,0,0,0,0]"))
    findings = periodic_set_conformance(stream, {2026, 2027, 2228}, CODES, "MON-REALTIME-REPLACE")
    assert [type(f) for f in findings] == [Deviation]


def test_an_open_periodic_code_is_reported_as_a_note() -> None:
    findings = periodic_set_conformance(
        cycles(5), {2026, 2027}, CODES, "MON-DEFAULT-PERIODIC", open_codes={2228}
    )
    assert [type(f) for f in findings] == [Note]


def test_no_complete_cycle_is_a_deviation() -> None:
    assert len(periodic_set_conformance(cycles(1), {2026}, CODES, "MON-DEFAULT-PERIODIC")) == 1


def test_2230_after_the_data_of_its_cycle_passes() -> None:
    assert end_of_cycle_last(cycles(5), CODES, "MON-END-OF-CYCLE", "3.2.3") == []


def test_2230_before_the_data_of_its_cycle_is_a_deviation() -> None:
    stream: list[RobotMessage] = []
    for index in range(4):
        t = 1_000_000 + index * 15000
        stream += [message(f"[2230][{t}]"), message("[2026][0,0,0,0]"), message(f"[2228][{t},0,0,0,0]")]
    (finding,) = end_of_cycle_last(stream, CODES, "MON-END-OF-CYCLE", "3.2.3")
    assert "after the cycle's [2230]" in finding.message


def test_a_cycle_never_closed_is_a_deviation() -> None:
    stream = [m for m in cycles(4) if not (m.code == 2230 and m.body == "1015000")]
    (finding,) = end_of_cycle_last(stream, CODES, "MON-END-OF-CYCLE", "3.2.3")
    assert "not closed" in finding.message


def test_monotonic_timestamps_pass() -> None:
    assert timestamps_monotonic(cycles(5), CODES, "MON-TIMESTAMP-MONOTONIC", "RC") == []


def test_a_timestamp_going_back_is_a_deviation() -> None:
    stream = cycles(3) + cycles(2, start=900_000)
    (finding,) = timestamps_monotonic(stream, CODES, "MON-TIMESTAMP-MONOTONIC", "RC")
    assert finding.requirement == "MON-TIMESTAMP-MONOTONIC"


def test_a_repeated_end_of_cycle_timestamp_is_a_deviation() -> None:
    stream = [message("[2230][100]"), message("[2230][100]")]
    assert len(timestamps_monotonic(stream, CODES, "MON-TIMESTAMP-MONOTONIC", "RC")) == 1


def test_the_exact_enabled_set_reported_passes() -> None:
    assert enabled_set_reported(message("[2117][2201]"), {2201}, "MON-REALTIME-REPLACE") == []


def test_a_cumulative_enabled_set_is_a_deviation() -> None:
    (finding,) = enabled_set_reported(message("[2117][2200,2201]"), {2201}, "MON-REALTIME-REPLACE")
    assert finding.requirement == "MON-REALTIME-REPLACE"


def test_every_checkpoint_reached_in_order_passes() -> None:
    stream = [message("[3030][1]"), message("[3012][End of block.]"), message("[3030][2]")]
    assert checkpoint_reported([1, 2], stream, cleared=False) == []


def test_a_dropped_checkpoint_is_a_deviation() -> None:
    (finding,) = checkpoint_reported([1, 2], [message("[3030][1]")], cleared=False)
    assert finding.requirement == "CODE-3030"


def test_a_checkpoint_discarded_without_a_clear_is_a_deviation() -> None:
    findings = checkpoint_reported([1], [message("[3030][1]"), message("[3040][1]")], cleared=False)
    assert [f.requirement for f in findings] == ["CODE-3040"]


def test_cleared_checkpoints_reported_as_discarded_pass() -> None:
    stream = [message("[3030][1]"), message("[3040][2]"), message("[3040][3]")]
    assert checkpoint_reported([1, 2, 3], stream, cleared=True) == []


def test_cleared_checkpoints_never_reported_are_a_deviation() -> None:
    (finding,) = checkpoint_reported([1, 2, 3], [message("[3030][1]")], cleared=True)
    assert finding.requirement == "CODE-3040"


def test_end_of_block_once_and_end_of_movement_pass() -> None:
    stream = [message("[3004][End of movement.]"), message("[3012][End of block.]")]
    assert eob_eom_conformance(stream, eob_enabled=True, eom_enabled=True) == []


def test_missing_end_of_block_is_a_deviation() -> None:
    (finding,) = eob_eom_conformance([message("[3004][x]")], eob_enabled=True, eom_enabled=True)
    assert finding.requirement == "CODE-3012"


def test_end_of_movement_while_disabled_is_a_deviation() -> None:
    stream = [message("[3004][x]"), message("[3012][x]")]
    (finding,) = eob_eom_conformance(stream, eob_enabled=True, eom_enabled=False)
    assert finding.requirement == "CODE-3004"


def test_a_position_within_tolerance_passes() -> None:
    reply = message("[2200][100,10.0001,0,-5,0]")
    assert position_reached(reply, [10, 0, -5, 0], 0.01, "CMD-MoveJoints") == []


def test_a_position_off_target_is_a_deviation() -> None:
    (finding,) = position_reached(message("[2200][100,9,0,-5,0]"), [10, 0, -5, 0], 0.01, "CMD-MoveJoints")
    assert isinstance(finding, Deviation)


ESTOP = [ExpectedMessage(3070, ("1",)), ExpectedMessage(2044), ExpectedMessage(2004)]


def test_expected_messages_in_any_order_pass() -> None:
    observed = [message("[2004][Motors deactivated.]"), message("[3070][1]"), message("[2044][cleared]")]
    assert sequence_step_conformance(ESTOP, observed, True, "SEQ-ESTOP", "estop 1") == []


def test_a_missing_sequence_message_is_a_deviation() -> None:
    observed = [message("[3070][1]"), message("[2044][cleared]")]
    (finding,) = sequence_step_conformance(ESTOP, observed, True, "SEQ-ESTOP", "estop 1")
    assert finding.requirement == "SEQ-ESTOP"
    assert "[2004]" in finding.message


def test_a_wrong_payload_in_a_sequence_is_a_deviation() -> None:
    observed = [message("[3070][2]"), message("[2044][x]"), message("[2004][x]")]
    assert len(sequence_step_conformance(ESTOP, observed, True, "SEQ-ESTOP", "estop 1")) == 1


def test_messages_out_of_the_required_order_are_a_deviation() -> None:
    steps = [ExpectedMessage(3070, ("2",)), ExpectedMessage(3070, ("0",))]
    observed = [message("[3070][0]"), message("[3070][2]")]
    assert len(sequence_step_conformance(steps, observed, False, "SEQ-ESTOP", "reset")) == 1
    assert sequence_step_conformance(steps, observed[::-1], False, "SEQ-ESTOP", "reset") == []


def test_an_alternate_code_and_a_missing_optional_message_are_notes() -> None:
    steps = [ExpectedMessage(3086, ("1",), alternates=(3081,)), ExpectedMessage(2004, optional=True)]
    findings = sequence_step_conformance(steps, [message("[3081][1]")], True, "SEQ-DROP", "drop")
    assert [type(f) for f in findings] == [Note, Note]


def test_a_state_code_that_is_also_periodic_may_come_twice_in_a_cycle() -> None:
    stream = cycles(3)
    stream.insert(6, message("[2228][1015001,0,0,5,0]"))  # WRF changed: chg message between the data
    assert end_of_cycle_last(stream, CODES, "MON-END-OF-CYCLE", "3.2.3") == []
