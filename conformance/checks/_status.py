"""Checks on the robot status ``[2007][as, hs, sm, es, pm, eob, eom]`` (RT › GetStatusRobot; facts §4)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from conformance.checks._findings import Deviation, Finding
from conformance.checks._registry import check
from conformance.protocol import RobotMessage
from conformance.transcript import TranscriptEntry

#: Field order of [2007] (RT › GetStatusRobot, p. 288).
STATUS_FIELDS: tuple[str, ...] = ("as", "hs", "sm", "es", "pm", "eob", "eom")
STATUS_CODE = 2007


def status_values(status: RobotMessage, fields: Sequence[str] = STATUS_FIELDS) -> dict[str, int] | None:
    """The [2007] fields by name, or None when the body is not a list of integers of the right length."""
    if status.code != STATUS_CODE:
        return None
    parts = [part.strip() for part in status.body.split(",")] if status.body else []
    if len(parts) < len(fields):
        return None
    values: dict[str, int] = {}
    for name, part in zip(fields, parts, strict=False):
        try:
            values[name] = int(part)
        except ValueError:
            return None
    return values


def _describe(expected: Mapping[str, int | None]) -> str:
    return ", ".join(f"{name}={value}" for name, value in expected.items() if value is not None)


@check(judges=("CMD-*", "SEQ-*", "PROTO-*", "CODE-*", "MON-*"), enforces=("safety.status@step",))
def status_after_command(
    status: RobotMessage | None,
    expected: Mapping[str, int | None],
    requirement: str,
    after: str,
    fields: Sequence[str] = STATUS_FIELDS,
    transcript: tuple[TranscriptEntry, ...] = (),
) -> list[Finding]:
    """After a command the [2007] status fields have the values the command documents.

    RT › GetStatusRobot: as activated, hs homed, sm simulation, es error, pm paused, eob end of block, eom
    end of movement. Fields expected as None (e.g. hs on an MCS500, not stated) are not judged.
    """
    wanted = {name: value for name, value in expected.items() if value is not None}
    if status is None:
        return [
            Deviation(
                requirement=requirement,
                expected=f"a [2007] status with {_describe(wanted)}",
                observed="no [2007] status",
                message=f"no status was received after {after}",
                transcript=transcript,
            )
        ]
    values = status_values(status, fields)
    if values is None:
        return [
            Deviation(
                requirement=requirement,
                expected=f"[2007][{', '.join(fields)}] with {_describe(wanted)}",
                observed=str(status),
                message=f"the status after {after} is not {len(fields)} integers",
                transcript=transcript,
            )
        ]
    wrong = {name: values.get(name) for name, value in wanted.items() if values.get(name) != value}
    if not wrong:
        return []
    return [
        Deviation(
            requirement=requirement,
            expected=_describe(wanted),
            observed=f"{status} ({', '.join(f'{name}={value}' for name, value in wrong.items())})",
            message=f"after {after} the status has {', '.join(sorted(wrong))} other than documented",
            transcript=transcript,
        )
    ]


@check(judges=("CMD-*", "MON-*", "CODE-*", "PROTO-*"), enforces=("codes.chg@monitoring",))
def status_change_announced(
    messages: Sequence[RobotMessage],
    expected: Mapping[str, int | None],
    requirement: str,
    after: str,
    fields: Sequence[str] = STATUS_FIELDS,
    transcript: tuple[TranscriptEntry, ...] = (),
) -> list[Finding]:
    """A status change is announced on the monitoring port by a [2007] with the new values.

    §3.1.2: the monitoring connection reports "the robot's initial state upon connection, then all
    subsequent status changes"; Table 3 ticks [2007] in the chg column.
    """
    wanted = {name: value for name, value in expected.items() if value is not None}
    statuses = [m for m in messages if m.code == STATUS_CODE]
    for status in statuses:
        values = status_values(status, fields)
        if values is not None and all(values.get(name) == value for name, value in wanted.items()):
            return []
    observed = ", ".join(str(status) for status in statuses[-3:]) or "no [2007] at all"
    return [
        Deviation(
            requirement=requirement,
            expected=f"a [2007] with {_describe(wanted)} on the monitoring port",
            observed=observed,
            message=f"the status change after {after} was not announced on the monitoring port",
            transcript=transcript,
        )
    ]
