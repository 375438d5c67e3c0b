"""Checks on setting values read back (§3.1.5 Default values: boot, deactivation, persistent)."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

from conformance.checks._findings import Deviation, Finding
from conformance.checks._registry import check
from conformance.protocol import parse_float
from conformance.transcript import TranscriptEntry

if TYPE_CHECKING:
    from conformance.spec import CommandSpec


def _same(expected: str, read: str, tolerance: float) -> bool:
    a, b = parse_float(expected), parse_float(read)
    if a is not None and b is not None:
        return abs(a - b) <= tolerance + 1e-9 * max(abs(a), abs(b))
    return expected.strip() == read.strip()


@check(
    judges=("CMD-*", "PROTO-*"),
    enforces=("commands.default@readback", "commands.persistence@readback"),
)
def setting_value_conforms(
    requirement: str,
    setting: str,
    expected: Sequence[str],
    read: Sequence[str] | None,
    why: str,
    tolerance: float = 1e-6,
    transcript: tuple[TranscriptEntry, ...] = (),
) -> list[Finding]:
    """A setting read back has the value the spec gives for that moment (its default, or the value kept).

    §3.1.5: defaults are initialised at every boot, motion-command defaults also at every deactivation,
    and persistent parameters keep the value last set across deactivation, reboot and power-off. Numbers
    are compared within ``tolerance``, anything else as text; only the first ``len(expected)`` values read
    count (a reply may carry more fields, e.g. a timestamp first is already stripped by the caller).
    """
    wanted = [str(value) for value in expected]
    if read is None:
        return [
            Deviation(
                requirement=requirement,
                expected=f"{setting} reads {wanted} {why}",
                observed="no readable reply",
                message=f"{setting} could not be read back {why}",
                transcript=tuple(transcript),
            )
        ]
    got = [str(value) for value in read]
    if len(got) >= len(wanted) and all(_same(w, g, tolerance) for w, g in zip(wanted, got, strict=False)):
        return []
    return [
        Deviation(
            requirement=requirement,
            expected=f"{setting} reads {wanted} {why}",
            observed=f"{got}",
            message=f"{setting} is not {wanted} {why}",
            transcript=tuple(transcript),
        )
    ]


def _same_value(sent: str, read: str, tolerance: float) -> bool:
    a, b = parse_float(sent), parse_float(read)
    if a is not None and b is not None:
        return math.isclose(a, b, rel_tol=1e-6, abs_tol=tolerance)
    return sent.strip() == read.strip()


@check(judges=("CMD-*",), enforces=("commands.readback@setting",))
def setting_reads_back(
    command: CommandSpec,
    sent: Sequence[str],
    read: Sequence[str] | None,
    tolerance: float = 1e-6,
    transcript: tuple[TranscriptEntry, ...] = (),
) -> list[Finding]:
    """A setting reads back, through its documented getter, the value it was just set to.

    commands.yaml ``readback`` names the Get command of each setter (e.g. SetJointVel → GetJointVel,
    MC › SetJointVel / DR › GetJointVel); numbers agree to 1e-6 relative (the readback's rounding) or
    ``tolerance``. Variadic setters (SetRealTimeMonitoring: the set reported by [2117]) and real-time
    states (GetRt…: they follow with a delay) are judged by their own cases.
    """
    if read is None:
        return [
            Deviation(
                requirement=command.id,
                expected=f"{command.readback} reads back {list(sent)}",
                observed="no readable reply",
                message=f"the value set by {command.name} could not be read back",
                transcript=transcript,
            )
        ]
    if command.variadic or (command.readback or "").startswith("GetRt"):
        return []
    compared = list(read[: len(sent)])
    same = all(_same_value(s, r, tolerance) for s, r in zip(sent, compared, strict=False))
    if len(compared) >= len(sent) and same:
        return []
    return [
        Deviation(
            requirement=command.id,
            expected=f"{command.readback} reads back {list(sent)}",
            observed=f"{list(read)}",
            message=f"the value read back after {command.name} differs from the value set",
            transcript=transcript,
        )
    ]
