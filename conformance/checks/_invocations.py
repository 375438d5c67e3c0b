"""Checks on whole invocations: a valid one is carried out, a refused one changes nothing, and the
spellings the manual leaves open are recorded (the verdicts of the generated cases, docs/generated.md)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING

from conformance.checks._findings import Deviation, Finding, Note
from conformance.checks._registry import check
from conformance.protocol import RobotMessage
from conformance.transcript import TranscriptEntry

if TYPE_CHECKING:
    from conformance.spec import CodeSpec, CommandSpec


def is_refusal(code: int, codes: Mapping[int, CodeSpec]) -> bool:
    """A Table 1 error; a code the tables do not list counts as one too (it is no documented success)."""
    spec = codes.get(code)
    return spec is None or "error" in spec.tables


@check(judges=("CMD-*",), enforces=("commands.args@robot",))
def valid_invocation_accepted(
    command: CommandSpec,
    sent: str,
    reply: RobotMessage | None,
    codes: Mapping[int, CodeSpec],
    success: str | None = None,
    transcript: tuple[TranscriptEntry, ...] = (),
) -> list[Finding]:
    """A valid invocation, sent in a state its page allows, is not refused.

    §3.1.3 and each command's page: an argument inside its documented range (min, max, allowed values)
    is valid, and Table 1's refusals ([1003] argument error and the others) are for invalid input or an
    unmet state. ``success`` names what was expected instead (the command's replies by default); no
    reply at all is ``command_answered``'s verdict, not this one.
    """
    if reply is None or not is_refusal(reply.code, codes):
        return []
    if success is None:
        success = " or ".join(f"[{code}]" for code in command.replies) or "no refusal"
    return [
        Deviation(
            requirement=command.id,
            expected=f"{success} for {sent} (its arguments are inside the documented ranges)",
            observed=str(reply),
            message=f"{command.name} refused a valid invocation: {sent}",
            transcript=transcript,
        )
    ]


@check(judges=("CMD-*",), enforces=("commands.args@robot",))
def refused_motion_not_carried_out(
    command: CommandSpec,
    sent: str,
    before: Sequence[float],
    after: Sequence[float],
    tolerance: float,
    transcript: tuple[TranscriptEntry, ...] = (),
) -> list[Finding]:
    """A motion command with an invalid argument moves nothing: the joints stay where they were.

    Table 1: "[1003][Argument error.] Wrong number of arguments or invalid input"; a refused command is
    not queued (§3.1.4: only accepted motion commands are added to the motion queue), so the joints read
    after it are those read before, within ``tolerance`` (degrees, or mm for a prismatic joint).
    """
    if all(abs(a - b) <= tolerance for a, b in zip(after, before, strict=False)):
        return []
    return [
        Deviation(
            requirement=command.id,
            expected=f"no motion after {sent} (refused)",
            observed=f"joints {list(before)} -> {list(after)}",
            message=f"an invalid {command.name} moved the robot",
            transcript=transcript,
        )
    ]


# No spec key: the forms recorded here are exactly those no spec constrains (the open rules).
@check(judges=("PROTO-*",), enforces=())
def open_forms_recorded(requirement: str, answers: Mapping[str, Mapping[str, int]]) -> list[Finding]:
    """How an endpoint answered the spellings the manual leaves open is recorded, never judged.

    §3.1.3 states the syntax of a command, not what becomes of an exponent, a tenth decimal, an empty
    argument, a non-ASCII character, another case or a blank elsewhere (the open rules of
    protocol.yaml, ERRATA-X): ``answers`` maps each kind of form to how often it got each answer
    ("accepted", "refused [1003]", "no reply"), and the finding is one note per ``requirement``. No form
    sent, no note: a note claiming answers nobody saw would be a hard-coded result.
    """
    lines = []
    for kind, counts in answers.items():
        shown = ", ".join(
            f"{answer} ×{count}" for answer, count in sorted(counts.items(), key=lambda item: -item[1])
        )
        if shown:
            lines.append(f"{kind}: {shown}")
    if not lines:
        return []
    return [
        Note(
            requirement=requirement,
            observed="; ".join(lines),
            message="generated forms the manual leaves open (recorded only)",
        )
    ]
