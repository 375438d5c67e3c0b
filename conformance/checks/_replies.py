"""Checks on the reply a command gets: documented code, refusals with the documented error code."""

from __future__ import annotations

import re
from collections.abc import Collection, Mapping, Sequence
from typing import TYPE_CHECKING

from conformance.checks._findings import Deviation, Finding, Note
from conformance.checks._registry import check
from conformance.checks._requirements import MAX_LENGTH as MAX_LENGTH_RULE
from conformance.checks._requirements import SYNTAX_ERROR as SYNTAX_ERROR_RULE
from conformance.checks._requirements import UNKNOWN_COMMAND as UNKNOWN_COMMAND_RULE
from conformance.protocol import RobotMessage
from conformance.transcript import TranscriptEntry

if TYPE_CHECKING:
    from conformance.spec import CodeSpec, CommandSpec

#: The model whose commands are judged when a caller names none (specs: PRIMARY_MODEL; the suite passes
#: ``RobotProfile.serves`` of the profile under test).
MCS500 = "mcs500"

# Table 1 codes any command of a kind may get, with the reason (the pages list them only sometimes).
BUFFER_FULL = 1000  # Table 1: "Maximum number of queued commands reached."
UNKNOWN_COMMAND = 1001  # Table 1: "Unknown or empty command."
SYNTAX_ERROR = 1002  # Table 1: "A parenthesis or a comma has been omitted."
ARGUMENT_ERROR = 1003  # Table 1: "Wrong number of arguments or invalid input (… out of range)."
NOT_ACTIVATED = 1005  # Table 1: "The robot must be activated …"
JOINT_OVER_LIMIT = 1007  # Table 1: a joint is, or would go, outside the limits (MoveJoints…)
IN_ERROR = 1011  # Table 1 and §3.3.1: "The robot is in error."
DEACTIVATION_NEEDED = 1026  # Table 1: "The robot must be deactivated in order to execute this command."
SIM_NEEDS_DEACTIVATION = 1027  # Table 1: simulation mode only while deactivated.
COMMAND_SUCCESSFUL = 2085  # Table 2 and the CC / RC chapter introductions: generic success.
COMMAND_TOO_LONG = 3003  # Table 1: "Command has reached the maximum length."
IO_BANK_ABSENT = 1043  # Table 1: "The specified IO bank is not present on this robot" (bid other than 1).
NO_IO_MODULE = 1044  # Table 1: "There is no vacuum module present on this robot." (MVK01 commands)
ANOTHER_USER = 3001  # Table 1: "Another user is already connected, closing connection."

# Categories whose chapter introduction says a command returns its own reply or the generic [2085].
_GENERIC_SUCCESS_CATEGORIES = frozenset({"configuration", "control"})


def runs_on_model(command: CommandSpec, model: str = MCS500) -> bool:
    """True when the command exists on ``model`` (the profile's ``serves``): ``robots`` lists it, or
    lists no robot at all."""
    robots = tuple(command.robots or ())
    return not robots or model in robots


def generic_codes(command: CommandSpec, model: str = MCS500) -> dict[int, str]:
    """Table 1 / Table 2 codes the command may get although its page does not list them, with why."""
    generic: dict[int, str] = {}
    requires = set(command.requires or ())
    if command.execution == "queued":
        generic[BUFFER_FULL] = "Table 1: the motion queue is full"
        generic[IN_ERROR] = "Table 1 / §3.3.1: queued commands are refused in error mode"
    if command.args or command.variadic:
        generic[ARGUMENT_ERROR] = "Table 1: argument error"
    if "activated" in requires:
        generic[NOT_ACTIVATED] = "Table 1: the robot must be activated"
    if "not-in-error" in requires:
        generic[IN_ERROR] = "Table 1 / §3.3.1: the robot is in error"
    if "deactivated" in requires:
        generic[DEACTIVATION_NEEDED] = "Table 1: the robot must be deactivated"
    if command.category == "accessory" and runs_on_model(command, model):
        generic[NO_IO_MODULE] = "Table 1: no MVK01 vacuum and I/O module present or simulated"
        if any(arg.name == "bid" for arg in command.args):
            generic[IO_BANK_ABSENT] = "Table 1: the I/O bank is not present"
    if command.category in _GENERIC_SUCCESS_CATEGORIES or (
        command.category == "workzone" and command.name.startswith("Set")
    ):
        generic[COMMAND_SUCCESSFUL] = "CC / RC chapter introductions: generic [2085] success"
    return generic


def alternate_codes(command: CommandSpec, codes: Mapping[int, CodeSpec]) -> dict[int, str]:
    """Codes another source gives for the command (a table row naming it as producer), with the source."""
    documented = set(command.replies or ()) | set(command.errors or ())
    alternates: dict[int, str] = {}
    for code, spec in codes.items():
        if code in documented:
            continue
        if command.name in tuple(spec.commands or ()):
            tables = ", ".join(f"Table {_TABLE_NUMBER.get(t, t)}" for t in spec.tables) or spec.section
            alternates[code] = f"{spec.id} ({tables})"
    return alternates


_TABLE_NUMBER = {"error": "1", "response": "2", "monitoring": "3"}


@check(judges=("CMD-*",), enforces=("commands.replies@reply", "commands.errors@reply"))
def reply_code_documented(
    command: CommandSpec,
    reply: RobotMessage,
    codes: Mapping[int, CodeSpec],
    transcript: tuple[TranscriptEntry, ...] = (),
    *,
    model: str = MCS500,
) -> list[Finding]:
    """The code a command gets is one of its replies or errors, or a generic code that fits it.

    Generic codes: 1003 for commands with arguments, 1005 / 1026 / 1011 for unmet preconditions, 1000
    and 1011 for queued commands, 2085 for configuration and robot-control commands (their chapter
    introductions). A code that another source attributes to the command (errata) is a note. A
    Meca500-only command may get its spec's ``other_robot_replies`` on an MCS500; anything else is a note.
    """
    if not runs_on_model(command, model):
        if reply.code in tuple(command.other_robot_replies or ()):
            return []
        return [
            Note(
                requirement=command.id,
                observed=str(reply),
                message=f"{command.name} is not a command of the {model}; it answered [{reply.code}] "
                f"(the spec expects one of {sorted(command.other_robot_replies or ()) or 'nothing stated'})",
            )
        ]
    allowed = set(command.replies or ()) | set(command.errors or ()) | set(generic_codes(command, model))
    if reply.code in allowed:
        return []
    alternates = alternate_codes(command, codes)
    if reply.code in alternates:
        return [
            Note(
                requirement=command.id,
                observed=str(reply),
                message=f"{command.name} answered [{reply.code}], the code {alternates[reply.code]} "
                f"gives; the "
                f"reading chosen is {sorted(command.replies or ())} ({_errata_of(command)})",
            )
        ]
    if reply.code == IN_ERROR:
        # Errata I-16: §3.3.1 refuses every command in error mode, the pages allow most in any state.
        return [
            Note(
                requirement=command.id,
                observed=str(reply),
                message=f"{command.name} answered [1011] (in error); §3.3.1 and the command pages "
                f"disagree (I-16)",
            )
        ]
    if "replies" in command.open_keys and _success_code(reply.code, codes):
        # Commands whose pages print no reply of their own (ERRATA-R-1): the generic [2085] is our
        # reading, so another success response is recorded, never blamed.
        return [
            Note(
                requirement=command.id,
                observed=str(reply),
                message=f"{command.name} answered [{reply.code}]: its page prints no reply (replies "
                f"open); the "
                f"reading chosen is {sorted(command.replies or ())}",
            )
        ]
    return [
        Deviation(
            requirement=command.id,
            expected=_expected_codes(command, model),
            observed=str(reply),
            message=f"{command.name} got [{reply.code}], which is neither one of its documented replies "
            f"or errors "
            "nor a generic code that applies to it",
            transcript=transcript,
        )
    ]


def _success_code(code: int, codes: Mapping[int, CodeSpec]) -> bool:
    """A response code (2000-2999, §3.2.2) that is no Table 1 error."""
    spec = codes.get(code)
    return 2000 <= code <= 2999 and (spec is None or "error" not in spec.tables)


@check(
    judges=("CMD-*",),
    enforces=(
        "commands.args@robot",
        "robots.joints@arguments",
        "robots.settings@arguments",
        "robots.monitoring@arguments",
    ),
)
def invalid_argument_rejected(
    command: CommandSpec,
    sent: str,
    reply: RobotMessage | None,
    joint_argument: bool = False,
    transcript: tuple[TranscriptEntry, ...] = (),
    range_error: int | None = None,
) -> list[Finding]:
    """A command with a wrong number of arguments or an out-of-range value is refused with [1003].

    Table 1: "[1003][Argument error.] Wrong number of arguments or invalid input (e.g., the argument is
    out of range)". A joint position outside the limits may instead get the command's own [1007] (Table
    1, MoveJoints page) when ``joint_argument`` is true; an argument whose spec names its own
    ``range_error`` (e.g. [1043] for an I/O bank other than 1) may get that code.
    """
    expected = {ARGUMENT_ERROR}
    if joint_argument and JOINT_OVER_LIMIT in tuple(command.errors or ()):
        expected.add(JOINT_OVER_LIMIT)
    if range_error is not None:
        expected.add(range_error)
    return _refused_with(command.id, sent, reply, expected, "an argument error", transcript)


@check(judges=("PROTO-*", "CMD-*"))
def unknown_command_rejected(
    sent: str,
    reply: RobotMessage | None,
    requirement: str = UNKNOWN_COMMAND_RULE.id,
    transcript: tuple[TranscriptEntry, ...] = (),
) -> list[Finding]:
    """An unknown (or empty) command name is answered with [1001].

    Table 1: "[1001][Empty command or command unrecognized. - Command: '…'] Unknown or empty command."
    """
    return _refused_with(requirement, sent, reply, {UNKNOWN_COMMAND}, "an unknown command", transcript)


@check(judges=("PROTO-*", "CMD-*"))
def syntax_error_rejected(
    sent: str,
    reply: RobotMessage | None,
    requirement: str = SYNTAX_ERROR_RULE.id,
    transcript: tuple[TranscriptEntry, ...] = (),
) -> list[Finding]:
    """A command with a missing parenthesis or comma is answered with [1002].

    Table 1: "[1002][Syntax error, symbol missing. - Command: '…'] A parenthesis or a comma has been
    omitted."
    """
    return _refused_with(requirement, sent, reply, {SYNTAX_ERROR}, "a syntax error", transcript)


@check(judges=("PROTO-MAX-LENGTH", "CODE-3003"))
def overlong_command_rejected(
    sent_length: int,
    reply: RobotMessage | None,
    requirement: str = MAX_LENGTH_RULE.id,
    transcript: tuple[TranscriptEntry, ...] = (),
) -> list[Finding]:
    """Too many characters before the terminator are answered with [3003].

    Table 1: "[3003][Command has reached the maximum length.] Too many characters before the NULL
    character."
    """
    return _refused_with(
        requirement,
        f"a command of {sent_length} characters",
        reply,
        {COMMAND_TOO_LONG},
        "an over-long command",
        transcript,
    )


# Which code an unmet precondition gets (Table 1), by the ``requires`` value that is not met.
_REFUSAL_BY_PRECONDITION: dict[str, int] = {
    "activated": NOT_ACTIVATED,
    "deactivated": DEACTIVATION_NEEDED,
    "not-in-error": IN_ERROR,
}


@check(judges=("CMD-*",), enforces=("commands.requires@reply",))
def precondition_refusal(
    command: CommandSpec,
    unmet: str,
    reply: RobotMessage | None,
    transcript: tuple[TranscriptEntry, ...] = (),
) -> list[Finding]:
    """A command whose precondition is unmet is refused with the documented code.

    Not activated → [1005], needs deactivation → [1026] (simulation commands [1027]), in error → [1011]
    (Table 1; §3.3.1). When the command's page does not list the code (e.g. DeactivateRobot while
    deactivated, an instantaneous command in error mode), the manual leaves the reply open: a note.
    """
    expected_code = _REFUSAL_BY_PRECONDITION.get(unmet)
    if expected_code is None:
        raise ValueError(f"unknown precondition {unmet!r}")
    errors = set(command.errors or ())
    expected = {expected_code}
    if unmet == "deactivated" and SIM_NEEDS_DEACTIVATION in errors:
        expected = {SIM_NEEDS_DEACTIVATION, DEACTIVATION_NEEDED}
    stated = bool(expected & errors) or (unmet == "not-in-error" and command.execution == "queued")
    if unmet == "deactivated" and "deactivated" in tuple(command.requires or ()):
        stated = True  # Table 1 defines [1026] for exactly this case
    if reply is not None and reply.code == NO_IO_MODULE and "module-present" in tuple(command.requires or ()):
        return [_module_absent(command, reply, unmet)]
    findings = _refused_with(
        command.id,
        command.name,
        reply,
        expected,
        f"an unmet precondition ({unmet})",
        transcript,
    )
    if stated or not findings:
        return findings
    return [
        Note(
            requirement=command.id,
            observed=str(reply) if reply is not None else "no reply",
            message=f"{command.name} with its precondition '{unmet}' unmet: the page states no error code "
            f"(by Table 1 it would be {sorted(expected)})",
        )
    ]


@check(judges=("CMD-*",), enforces=("commands.requires@reply",))
def refused_in_error_mode(
    command: CommandSpec,
    reply: RobotMessage | None,
    transcript: tuple[TranscriptEntry, ...] = (),
) -> list[Finding]:
    """In error mode a queued (motion) command is refused with [1011]; other commands either way → note.

    §3.3.1: while in error mode the robot "responds with the message [1011][The robot is in error.] until
    it receives a ResetError command"; the command pages let data requests run in any state (I-16).
    """
    if reply is not None and reply.code == NO_IO_MODULE and "module-present" in tuple(command.requires or ()):
        return [_module_absent(command, reply, "not-in-error")]
    if command.execution == "queued" or command.category == "motion":
        return _refused_with(
            command.id,
            command.name,
            reply,
            {IN_ERROR},
            "a command in error mode",
            transcript,
        )
    observed = str(reply) if reply is not None else "no reply"
    if reply is not None and reply.code == IN_ERROR:
        what = "refused it with [1011] (as §3.3.1 says)"
    else:
        what = "executed it (as its page allows in any state)"
    return [
        Note(
            requirement=command.id,
            observed=observed,
            message=f"in error mode the robot {what}: {command.name}",
        )
    ]


@check(judges=("CODE-*",), enforces=("codes.error_mode@status",))
def error_mode_entered(
    code: CodeSpec,
    status: RobotMessage | None,
    error_seen: bool,
    transcript: tuple[TranscriptEntry, ...] = (),
) -> list[Finding]:
    """An error that enters error mode is sent, and the next [2007] shows es = 1 (and pm = 1).

    §3.3.1: "When this occurs, the robot sets the value of es (error state) to 1 in the response [2007]".
    Whether a code enters error mode is the code's ``error_mode`` in ``specs/codes.yaml``; where the manual
    does not say (``not-stated``), what happened is a note.
    """
    findings: list[Finding] = []
    mode = code.error_mode
    if not error_seen:
        findings.append(
            Deviation(
                requirement=code.id,
                expected=f"[{code.code}] sent when the fault occurs",
                observed="no such message",
                message=f"the fault was raised but [{code.code}] never arrived",
                transcript=transcript,
            )
        )
    es = _status_field(status, 3)
    pm = _status_field(status, 4)
    observed = str(status) if status is not None else "no [2007]"
    if mode in ("enters", "not-resettable"):
        if es != 1:
            findings.append(
                Deviation(
                    requirement=code.id,
                    expected="[2007] with es = 1 (error mode)",
                    observed=observed,
                    message=f"after [{code.code}] the robot is not in error mode",
                    transcript=transcript,
                )
            )
        elif pm != 1:
            findings.append(
                Deviation(
                    requirement=code.id,
                    expected="[2007] with pm = 1 while in error mode (GetStatusRobot page)",
                    observed=observed,
                    message=f"in error mode after [{code.code}] the motion is not paused",
                    transcript=transcript,
                )
            )
    elif mode == "none":
        if es == 1:
            findings.append(
                Deviation(
                    requirement=code.id,
                    expected="no error mode ([2007] es = 0)",
                    observed=observed,
                    message=f"[{code.code}] is not an error, yet the robot entered error mode",
                    transcript=transcript,
                )
            )
    else:
        findings.append(
            Note(
                requirement=code.id,
                observed=observed,
                message=f"whether [{code.code}] enters error mode is not stated; es = {es}",
            )
        )
    return findings


@check(judges=("PROTO-*", "CMD-*"))
def equivalent_reply(
    requirement: str,
    variant: str,
    reference: RobotMessage | None,
    reply: RobotMessage | None,
    transcript: tuple[TranscriptEntry, ...] = (),
    same_values: bool = False,
) -> list[Finding]:
    """A variant form of a command (silent prefix, end-line terminator, no parentheses) gets the same reply.

    §3.1.3: the '-' prefix only asks the robot not to log the command; §3: an end-line may replace the
    NUL; arguments are "separated by commas and spaces (optional)". The reply code must equal the
    canonical form's, and return values must have the same shape; with ``same_values`` (a variant that
    must do exactly the same, e.g. a blank after a comma) the values themselves, blanks aside.
    """
    if reference is None:
        raise ValueError("the canonical form got no reply: the suite cannot compare")
    if reply is not None and reply.code == reference.code and _shape(reply) == _shape(reference):
        if not same_values or reply.body.replace(" ", "") == reference.body.replace(" ", ""):
            return []
        return [
            Deviation(
                requirement=requirement,
                expected=str(reference),
                observed=str(reply),
                message=f"{variant} changed what the command did",
                transcript=transcript,
            )
        ]
    return [
        Deviation(
            requirement=requirement,
            expected=f"the reply to the canonical form: [{reference.code}] with {_shape(reference)} value(s)",
            observed=str(reply) if reply is not None else "no reply",
            message=f"{variant} got a different reply than the canonical form",
            transcript=transcript,
        )
    ]


@check(judges=("PROTO-*", "CMD-*"))
def variant_handled(
    requirement: str,
    variant: str,
    reference: RobotMessage | None,
    reply: RobotMessage | None,
    transcript: tuple[TranscriptEntry, ...] = (),
) -> list[Finding]:
    """A variant form of a command is handled, not refused as unknown ([1001]) or malformed ([1002]).

    §3.1.3 note: the '-' prefix asks the robot "to handle the command silently (i.e., without logging
    it …)": the command is still handled. Whether the replies are identical is ``equivalent_reply``.
    """
    if reference is None:
        raise ValueError("the canonical form got no reply: the suite cannot compare")
    refusals = {UNKNOWN_COMMAND, SYNTAX_ERROR}
    if reply is None or reply.code not in refusals or reference.code in refusals:
        return []
    return [
        Deviation(
            requirement=requirement,
            expected=f"the command handled, as its canonical form ([{reference.code}])",
            observed=str(reply),
            message=f"{variant} was refused as an unknown or malformed command",
            transcript=transcript,
        )
    ]


@check(judges=("PROTO-CONTROL-SECOND-REFUSED", "PROTO-CONTROL-UPGRADE-REFUSED"))
def second_control_connection_refused(
    requirement: str,
    section: str,
    first_message: RobotMessage | None,
    closed_by_robot: bool,
    transcript: tuple[TranscriptEntry, ...] = (),
    refusal: int = ANOTHER_USER,
) -> list[Finding]:
    """A control connection the robot cannot serve gets its refusal code and is then closed by the robot.

    §3.1.1: "Only one control connection is allowed at a time"; Table 1: "[3001][Another user is already
    connected, closing connection.] … The robot disconnects from the user immediately after sending this
    message"; "[3002][A firmware upgrade is in progress (connection refused).]" (``refusal`` = 3002).
    ``section`` is not used (a finding's section comes from its requirement): it stays while
    ``capture/_analyze`` passes it.
    """
    del section
    findings: list[Finding] = []
    if first_message is None or first_message.code != refusal:
        findings.append(
            Deviation(
                requirement=requirement,
                expected=f"[{refusal}] as the first message, then the connection closed",
                observed=str(first_message) if first_message is not None else "no message",
                message=f"a control connection the robot cannot serve was not refused with [{refusal}]",
                transcript=transcript,
            )
        )
    if not closed_by_robot:
        findings.append(
            Deviation(
                requirement=requirement,
                expected=f"the robot closes the connection it refused with [{refusal}]",
                observed="the connection stayed open",
                message="the refused control connection was not closed by the robot",
                transcript=transcript,
            )
        )
    return findings


@check(
    judges=("PROTO-BANNER*",),
    enforces=(
        "robots.banner@control",
        "robots.banner@monitoring",
        "protocol.ports@control",
        "protocol.ports@monitoring",
    ),
)
def banner_received(
    requirement: str,
    section: str,
    port: str,
    first_message: RobotMessage | None,
    pattern: str | None = None,
    transcript: tuple[TranscriptEntry, ...] = (),
) -> list[Finding]:
    """The first message on a new control or monitoring connection is the banner [3000].

    Table 2: "[3000][Connected to … x_x_x.x.x.] Confirms connection to robot"; Table 3 lists it for the
    monitoring port. The text after "Connected to" is elided in the manual: a banner that does not match
    the robot profile's pattern is only a note. ``section`` is not used (a finding's section comes from
    its requirement): it stays while ``capture/_analyze`` passes it.
    """
    del section
    if first_message is None or first_message.code != 3000:
        return [
            Deviation(
                requirement=requirement,
                expected="[3000][Connected to …] as the first message",
                observed=str(first_message) if first_message is not None else "no message",
                message=f"no banner on a new {port} connection",
                transcript=transcript,
            )
        ]
    if pattern and re.search(pattern, first_message.body) is None:
        return [
            Note(
                requirement=requirement,
                observed=str(first_message),
                message=f"the {port} banner does not match the profile's pattern {pattern!r}",
            )
        ]
    return []


def _refused_with(
    requirement: str,
    sent: str,
    reply: RobotMessage | None,
    expected: Collection[int],
    what: str,
    transcript: tuple[TranscriptEntry, ...],
) -> list[Finding]:
    if reply is not None and reply.code in expected:
        return []
    wanted = " or ".join(f"[{code}]" for code in sorted(expected))
    if reply is None:
        return [
            Deviation(
                requirement=requirement,
                expected=f"{sent} refused with {wanted}",
                observed="no reply (the command was accepted silently)",
                message=f"{what} was not refused: {sent}",
                transcript=transcript,
            )
        ]
    return [
        Deviation(
            requirement=requirement,
            expected=f"{sent} refused with {wanted}",
            observed=str(reply),
            message=f"{what} got [{reply.code}] instead of {wanted}: {sent}",
            transcript=transcript,
        )
    ]


def _module_absent(command: CommandSpec, reply: RobotMessage, unmet: str) -> Note:
    return Note(
        requirement=command.id,
        observed=str(reply),
        message=f"{command.name}: no I/O module and the precondition '{unmet}' unmet at once; which "
        f"refusal comes "
        "first is not stated",
    )


def _errata_of(command: CommandSpec) -> str:
    return ", ".join(command.errata or ()) or "errata"


def _expected_codes(command: CommandSpec, model: str) -> str:
    parts = [f"replies {sorted(command.replies or ())}"]
    if command.errors:
        parts.append(f"errors {sorted(command.errors)}")
    generic = generic_codes(command, model)
    if generic:
        parts.append(f"generic {sorted(generic)}")
    return "; ".join(parts)


def _shape(message: RobotMessage) -> int:
    """How many comma-separated values a body has (0 when empty, -1 for a descriptive text)."""
    if message.body == "":
        return 0
    if any(char.isalpha() for char in message.body.replace("e-", "").replace("e+", "")):
        return -1
    return message.body.count(",") + 1


def _status_field(status: RobotMessage | None, index: int) -> int | None:
    if status is None or status.code != 2007:
        return None
    values = [part.strip() for part in status.body.split(",")]
    if index >= len(values):
        return None
    try:
        return int(values[index])
    except ValueError:
        return None


def replies_for_arguments(command: CommandSpec, args: Sequence[str]) -> frozenset[int] | None:
    """The replies ``replies_by_arg`` gives for ``args`` (None: the command's reply does not depend on
    them, or no argument sent has an entry)."""
    for index, arg in enumerate(command.args):
        mapping = command.replies_by_arg.get(arg.name)
        if mapping is not None and index < len(args):
            codes = mapping.get(str(args[index]).strip())
            if codes is not None:
                return frozenset(codes)
    return None


@check(judges=("CMD-*",), enforces=("commands.replies_by_arg@reply",))
def reply_for_argument(
    command: CommandSpec,
    args: Sequence[str],
    reply: RobotMessage,
    codes: Mapping[int, CodeSpec],
    transcript: tuple[TranscriptEntry, ...] = (),
) -> list[Finding]:
    """A command whose reply depends on an argument's value gets the reply of the value it was sent with.

    commands.yaml ``replies_by_arg`` (e.g. RC › SetEob: "[2054][End of block is enabled.]" for 1, "[2055]
    … disabled." for 0). A refusal (a Table 1 error, or a code outside the tables) is not a reply to
    judge here: ``reply_code_documented`` judges it.
    """
    wanted = replies_for_arguments(command, args)
    spec = codes.get(reply.code)
    if wanted is None or reply.code in wanted or spec is None or "error" in spec.tables:
        return []
    sent = f"{command.name}({','.join(args)})"
    return [
        Deviation(
            requirement=command.id,
            expected=f"[{'] or ['.join(str(code) for code in sorted(wanted))}] for {sent}",
            observed=str(reply),
            message=f"{command.name} answered with the reply of another argument value",
            transcript=transcript,
        )
    ]


@check(judges=("CMD-*",), enforces=("commands.replies@reply",))
def command_answered(
    command: CommandSpec,
    reply: RobotMessage | None,
    transcript: tuple[TranscriptEntry, ...] = (),
) -> list[Finding]:
    """An instantaneous command with documented replies is answered before the barrier after it.

    §3.1.4 and §3.2.2: an instantaneous command is executed at once and answered by its response code;
    a queued (motion) command has no success reply (PROTO-MOTION-NO-SUCCESS-REPLY). Where the page
    prints no reply (``replies`` open, ERRATA-R-1) silence is recorded as a note.
    """
    if (
        reply is not None
        or not command.replies
        or command.execution == "queued"
        or command.category == "motion"
    ):
        return []
    if "replies" in command.open_keys:
        return [Note(requirement=command.id, observed="no reply", message=f"{command.name} was not answered")]
    return [
        Deviation(
            requirement=command.id,
            expected=f"a reply among {sorted(command.replies)}",
            observed="no reply before the barrier",
            message=f"{command.name} was not answered",
            transcript=transcript,
        )
    ]


@check(judges=("SEQ-*",), enforces=("safety.refused@step",))
def refused_during_step(
    requirement: str,
    step: str,
    sent: str,
    code: int,
    reply: RobotMessage | None,
    transcript: tuple[TranscriptEntry, ...] = (),
) -> list[Finding]:
    """While a sequence step's condition holds, each command the step names is refused with its code.

    safety.yaml ``refused``, e.g. §3.3.1: in error mode the robot "responds with the message [1011][The
    robot is in error.] until it receives a ResetError command".
    """
    return _refused_with(requirement, sent, reply, {code}, f"{step}: a command the step refuses", transcript)


@check(judges=("PROTO-*", "CMD-*", "CODE-*", "SEQ-*"))
def reply_as_documented(
    requirement: str,
    sent: str,
    reply: RobotMessage | None,
    expected: Collection[int],
    transcript: tuple[TranscriptEntry, ...] = (),
) -> list[Finding]:
    """A command that a rule (not only the command's own entry) gives a reply for gets one of its codes.

    §3.3.1: ResetError in error mode answers "[2005][The error was reset.]", and [2006] when there is
    no error; RC › ResumeMotion [2043]; Table 1: [1007] for a joint target beyond its limits; a command
    after an over-long one is handled normally (Table 1, [3003]: only the over-long one is refused).
    """
    if reply is not None and reply.code in expected:
        return []
    wanted = " or ".join(f"[{code}]" for code in sorted(expected))
    observed = str(reply) if reply is not None else "no reply"
    return [
        Deviation(
            requirement=requirement,
            expected=f"{sent} answered {wanted}",
            observed=observed,
            message=f"{sent} was answered {observed}, not {wanted}",
            transcript=transcript,
        )
    ]


@check(judges=("CODE-*",))
def activation_refused(
    code: CodeSpec,
    reply: RobotMessage | None,
    activated: bool,
    codes: Mapping[int, CodeSpec],
    condition: str,
    transcript: tuple[TranscriptEntry, ...] = (),
) -> list[Finding]:
    """While a safety condition holds ActivateRobot fails: a Table 1 error, and the robot stays deactivated.

    §3.3.3: the E-Stop removes motor power; Table 1 "[1013][Activation failed.]". Another Table 1 error
    than ``code`` is a note (the chapter names [1013] for a failed activation without saying it is the
    only one).
    """
    observed = str(reply) if reply is not None else "no reply"
    spec = codes.get(reply.code) if reply is not None else None
    error = reply is not None and (spec is None or "error" in spec.tables)
    if activated or not error:
        return [
            Deviation(
                requirement=code.id,
                expected=f"[{code.code}] to ActivateRobot while {condition}; robot not activated",
                observed=f"{observed}; as={int(activated)}",
                message=f"ActivateRobot did not fail while {condition}",
                transcript=transcript,
            )
        ]
    if reply is not None and reply.code != code.code:
        return [
            Note(
                requirement=code.id,
                observed=observed,
                message=f"ActivateRobot while {condition} was refused with another Table 1 error than "
                f"[{code.code}]",
            )
        ]
    return []
