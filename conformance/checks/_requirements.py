"""Requirement ids of the protocol rules the checks enforce, and how open rules become notes.

Command and code checks take their requirement from the spec entry they judge (``CMD-…``, ``CODE-…``);
rules of ``specs/protocol.yaml`` are named here once, with the chapter section they come from, so that a
check can cite them without the whole spec set. :func:`soften_open` turns a deviation on a rule whose
``kind`` is ``open`` (the manual leaves the behaviour open) into a note: what was observed is recorded,
never counted against the endpoint.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Protocol

from conformance.checks._findings import Deviation, Finding, Note, locate


@dataclass(frozen=True)
class Rule:
    """A requirement id and the chapter section that states it."""

    id: str
    section: str


# §3.2: "[4-digit code][text message OR comma-separated return values]".
MESSAGE_GRAMMAR = Rule("PROTO-MESSAGE-FORMAT", "3.2")
# §3.2: "formatted as ASCII strings".
ASCII_ONLY = Rule("PROTO-ASCII", "3.2")
# §3 intro and §3.2.3 note: NUL-terminated strings, "separated by a single null-character".
MESSAGE_FRAMING = Rule("PROTO-MESSAGE-NUL", "3.2.3")
# §3.2: "integers or IEEE-754 floating-point numbers with up to nine decimal places".
NUMBER_FORMAT = Rule("PROTO-NUMBER-FORMAT", "3.2")
# §3.2.3 note: "there are no blank spaces in any of these messages" (monitoring port).
NO_BLANKS = Rule("PROTO-MONITOR-NO-BLANKS", "3.2.3")
# Tables typeset ", " between fields; blanks on the control port are informational (I-7).
CONTROL_BLANKS = Rule("PROTO-CONTROL-BLANKS", "3.2.2")
# §3.2: only the four-digit code is stable (a code outside the tables is recorded).
CODE_ONLY = Rule("PROTO-CODE-ONLY", "3.2")
# Table 2 / Table 3: the banner [3000] confirms a connection on both ports.
BANNER = Rule("PROTO-BANNER", "3.2.2")
BANNER_FIRST = Rule("PROTO-BANNER-FIRST", "3.2.2")
BANNER_TEXT = Rule("PROTO-BANNER-TEXT", "3.2.2")
# §3.1.1: one control connection at a time; Table 1 (3001): a second one gets [3001] and is closed.
CONTROL_SINGLE = Rule("PROTO-CONTROL-SINGLE", "3.1.1")
SECOND_CONTROL_REFUSED = Rule("PROTO-CONTROL-SECOND-REFUSED", "3.2.1")
# §3.1.2: multiple monitoring connections are allowed.
MULTIPLE_MONITORING = Rule("PROTO-MONITOR-MULTIPLE", "3.1.2")
# §3 intro: NUL-terminated commands; "an end-line character may replace the null terminator".
NUL_TERMINATOR = Rule("PROTO-TERMINATOR-NUL", "3")
EOL_TERMINATOR = Rule("PROTO-TERMINATOR-EOL", "3")
CRLF_TERMINATOR = Rule("PROTO-TERMINATOR-CRLF", "3")  # open: one end-line character is stated
# §3.1.3: command syntax; the '-' prefix; a name without parentheses (errata P-3).
COMMAND_SYNTAX = Rule("PROTO-COMMAND-SYNTAX", "3.1.3")
SILENT_PREFIX = Rule("PROTO-SILENT-PREFIX", "3.1.3")
SILENT_PREFIX_REPLIES = Rule("PROTO-SILENT-PREFIX-REPLIES", "3.1.3")  # open (ERRATA-R-10)
NO_PARENS = Rule("PROTO-COMMAND-NO-PARENS", "3.1.3")
# Table 1: 3003 over-long, 1001 unknown, 1002 syntax, 1003 argument error.
MAX_LENGTH = Rule("PROTO-MAX-LENGTH", "3.2.1")
UNKNOWN_COMMAND = Rule("PROTO-UNKNOWN-COMMAND", "3.2.1")
SYNTAX_ERROR = Rule("PROTO-SYNTAX-ERROR", "3.2.1")
ARGUMENT_ERROR = Rule("PROTO-ARGUMENT-ERROR", "3.2.1")
# §3.1.2 note / RC › SetCtrlPortMonitoring: the monitoring stream copied to the control port.
CONTROL_COPY = Rule("PROTO-CTRL-PORT-MONITORING", "3.1.2")
# §3.1.4 and §3.2.2: queued vs instantaneous execution, no success reply for motion.
QUEUED = Rule("PROTO-QUEUED", "3.1.4")
INSTANTANEOUS = Rule("PROTO-INSTANTANEOUS", "3.1.4")
MOTION_NO_REPLY = Rule("PROTO-MOTION-NO-SUCCESS-REPLY", "3.2.2")
# §3.1.5: defaults at boot / deactivation, persistence.
DEFAULTS_DEACTIVATION = Rule("PROTO-DEFAULTS-DEACTIVATION", "3.1.5")
# §3.3.1: error mode.
ERROR_MODE_ENTER = Rule("PROTO-ERROR-MODE-ENTER", "3.3.1")
ERROR_MODE_REFUSE = Rule("PROTO-ERROR-MODE-REFUSE-1011", "3.3.1")
ERROR_MODE_DATA_REQUESTS = Rule("PROTO-ERROR-MODE-DATA-REQUESTS", "3.3.1")
ERROR_MODE_CLEARS_QUEUE = Rule("PROTO-ERROR-MODE-CLEARS-QUEUE", "3.3.1")
ERROR_MODE_RESET = Rule("PROTO-ERROR-MODE-RESET", "3.3.1")
ERROR_MODE_RESUME_NEEDED = Rule("PROTO-ERROR-MODE-RESUME-NEEDED", "3.3.1")
REJECTED_ON_RECEIPT = Rule("PROTO-ERROR-MODE-REJECTED-ON-RECEIPT-NO-ERROR", "3.2.1")
# §3.1.2 / §3.2.3 monitoring.
MONITORING_STATE_ON_CONNECT = Rule("MON-STATE-ON-CONNECT", "3.1.2")
MONITORING_STATE_CHANGES = Rule("MON-STATE-ON-CHANGE", "3.2.3")
MONITORING_DEFAULT_SET = Rule("MON-DEFAULT-PERIODIC", "3.2.3")
MONITORING_DEFAULT_FRAMES = Rule("MON-DEFAULT-PERIODIC-FRAMES", "3.2.3")
MONITORING_INTERVAL = Rule("MON-INTERVAL", "3.2.3")
MONITORING_OPTIONAL_OFF = Rule("MON-OPTIONAL-OFF-BY-DEFAULT", "3.2.3")
MONITORING_OPTIONAL_ENABLED = Rule("MON-OPTIONAL-ENABLED", "RC › SetRealTimeMonitoring (p. 209)")
MONITORING_REPLACE = Rule("MON-REALTIME-REPLACE", "RC › SetRealTimeMonitoring (p. 209)")
MONITORING_ALL = Rule("MON-REALTIME-ALL", "RC › SetRealTimeMonitoring (p. 209)")
MONITORING_END_OF_CYCLE = Rule("MON-END-OF-CYCLE", "3.2.3")
MONITORING_TIMESTAMPS = Rule("MON-TIMESTAMP-MONOTONIC", "RC › SetRtc (p. 212)")
MONITORING_CHECKPOINT = Rule("MON-CHECKPOINT-3030", "MC › SetCheckpoint (p. 151)")

PROTOCOL_RULES: tuple[Rule, ...] = (
    MESSAGE_GRAMMAR,
    ASCII_ONLY,
    MESSAGE_FRAMING,
    NUMBER_FORMAT,
    NO_BLANKS,
    CONTROL_BLANKS,
    CODE_ONLY,
    BANNER,
    BANNER_FIRST,
    BANNER_TEXT,
    CONTROL_SINGLE,
    SECOND_CONTROL_REFUSED,
    MULTIPLE_MONITORING,
    NUL_TERMINATOR,
    EOL_TERMINATOR,
    CRLF_TERMINATOR,
    COMMAND_SYNTAX,
    SILENT_PREFIX,
    SILENT_PREFIX_REPLIES,
    NO_PARENS,
    MAX_LENGTH,
    UNKNOWN_COMMAND,
    SYNTAX_ERROR,
    ARGUMENT_ERROR,
    CONTROL_COPY,
    QUEUED,
    INSTANTANEOUS,
    MOTION_NO_REPLY,
    DEFAULTS_DEACTIVATION,
    ERROR_MODE_ENTER,
    ERROR_MODE_REFUSE,
    ERROR_MODE_DATA_REQUESTS,
    ERROR_MODE_CLEARS_QUEUE,
    ERROR_MODE_RESET,
    ERROR_MODE_RESUME_NEEDED,
    REJECTED_ON_RECEIPT,
    MONITORING_STATE_ON_CONNECT,
    MONITORING_STATE_CHANGES,
    MONITORING_DEFAULT_SET,
    MONITORING_DEFAULT_FRAMES,
    MONITORING_INTERVAL,
    MONITORING_OPTIONAL_OFF,
    MONITORING_OPTIONAL_ENABLED,
    MONITORING_REPLACE,
    MONITORING_ALL,
    MONITORING_END_OF_CYCLE,
    MONITORING_TIMESTAMPS,
    MONITORING_CHECKPOINT,
)


class RequirementLike(Protocol):
    """What :func:`soften_open` needs of a ``conformance.spec.Requirement``."""

    @property
    def kind(self) -> str: ...

    @property
    def section(self) -> str: ...


def soften_open(findings: Iterable[Finding], requirements: Mapping[str, RequirementLike]) -> list[Finding]:
    """Deviations on ``open`` requirements become notes; every section is taken from the spec entry."""
    result: list[Finding] = []
    for finding in findings:
        located = locate(finding, requirements)
        requirement = requirements.get(finding.requirement)
        if isinstance(located, Deviation) and requirement is not None and requirement.kind == "open":
            result.append(
                Note(
                    requirement=located.requirement,
                    section=located.section,
                    observed=located.observed,
                    message=f"{located.message} (the sources leave this open; expected by our reading: "
                    f"{located.expected})",
                )
            )
        else:
            result.append(located)
    return result
