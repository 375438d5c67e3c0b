"""Open behaviour is informational and a vanished endpoint is an error: neither is a deviation."""

from __future__ import annotations

from conformance.emulator import Emulator, Invocation, Robot
from conformance.emulator._server import ControlConnection
from conformance.engine import Outcome
from mutants.harness import run_cases


def test_open_rules_are_informational_and_record_what_the_emulator_did() -> None:
    verdicts = run_cases(["PROTO-MONITOR-COMMANDS", "PROTO-ARGUMENT-NUMBERS"])
    results = verdicts.by_id()
    assert set(results) == {"PROTO-MONITOR-COMMANDS", "PROTO-ARGUMENT-NUMBERS"}
    monitor = results["PROTO-MONITOR-COMMANDS"]
    assert monitor.outcome is Outcome.INFORMATIONAL, verdicts.describe()
    # The reference emulator ignores bytes on the monitoring port (errata X-7) and keeps the stream.
    assert "got no [2083]" in monitor.notes[0].observed
    assert "stayed open" in monitor.notes[0].observed
    numbers = results["PROTO-ARGUMENT-NUMBERS"]
    assert numbers.outcome is Outcome.INFORMATIONAL, verdicts.describe()
    assert "1e2 -> [2015]" in numbers.notes[0].observed
    assert verdicts.deviations() == []


class VanishesOnSecondControl(Emulator):
    """Stops listening and goes silent (without closing) when a second control client comes: a dead
    link or a crashed endpoint, which the suite cannot tell from a robot that misbehaves on purpose."""

    def refuse_control_connection(self, connection: ControlConnection) -> None:
        for server in self._servers:
            server.close()
        connection.close()
        if self.control is not None:
            self.control.transport.pause_reading()  # the first connection stays open but goes deaf


def test_an_endpoint_that_vanishes_is_an_error_of_the_link_not_a_deviation() -> None:
    verdicts = run_cases(["PROTO-CONTROL-SECOND-REFUSED"], emulator_class=VanishesOnSecondControl)
    (result,) = verdicts.results
    assert result.outcome is Outcome.ERROR, verdicts.describe()
    assert not any(d.requirement == "PROTO-CONTROL-SINGLE" for d in result.deviations)


class OtherSuccessForEtherNetIp(Robot):
    """EnableEtherNetIp answered with a success response of its own ([2087], in no table) instead of the
    generic [2085]: its page prints no reply, so commands.yaml has replies in open_keys (ERRATA-R-1)."""

    def reply_code(self, invocation: Invocation, fallback: int) -> int:
        if invocation.name == "EnableEtherNetIp":
            return 2087
        return super().reply_code(invocation, fallback)


def test_another_success_reply_to_a_command_whose_page_prints_none_is_informational() -> None:
    verdicts = run_cases(["CMD-EnableEtherNetIp"], robot_class=OtherSuccessForEtherNetIp)
    (result,) = verdicts.results
    assert result.outcome is Outcome.INFORMATIONAL, verdicts.describe()
    assert verdicts.deviations() == []
    assert any("[2087]" in note.message and "replies open" in note.message for note in result.notes)


class ErrorForEtherNetIp(Robot):
    """EnableEtherNetIp(0) refused with [1005], an error that does not fit it (ERRATA-R-1: still judged)."""

    def reply_code(self, invocation: Invocation, fallback: int) -> int:
        if invocation.name == "EnableEtherNetIp":
            return 1005
        return super().reply_code(invocation, fallback)


def test_a_refusal_that_does_not_fit_such_a_command_is_still_a_deviation() -> None:
    verdicts = run_cases(["CMD-EnableEtherNetIp"], robot_class=ErrorForEtherNetIp)
    assert "CMD-EnableEtherNetIp" in verdicts.deviation_requirements(), verdicts.describe()
