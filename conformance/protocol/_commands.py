"""Commands ``Name``, ``Name()``, ``Name(a,b)`` and the silent ``-`` prefix (chapter §3.1.3).

§3.1.3: "Each command has a defined name and may include arguments inside parentheses", e.g.
``ActivateRobot()``, ``SetJointVel(50)``, ``MoveJoints(20,-20,-50,45)``; "A dash (-) can be added before
the command name to ask the robot to handle the command silently". Motion-command arguments are
"separated by commas and spaces (optional)" (MC chapter introduction). The errata accept a name without
parentheses (the vendor client sends ``ActivateRobot``).

Arguments stay text: what a value means (number, name, JSON) is the command's business, decided by the
spec, so the codec neither rounds numbers nor guesses types.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from conformance.protocol._issues import IssueRule, ProtocolIssue
from conformance.protocol._messages import split_fields

_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")


@dataclass(frozen=True)
class Command:
    """A command as sent by a client: name, raw argument texts, silent prefix, parentheses or not."""

    name: str
    args: tuple[str, ...] = ()
    silent: bool = False
    parens: bool = True

    def text(self) -> str:
        """The command text without terminator; blanks are never added (the robot needs none)."""
        prefix = "-" if self.silent else ""
        if not self.parens and not self.args:
            return f"{prefix}{self.name}"
        return f"{prefix}{self.name}({','.join(self.args)})"

    def __str__(self) -> str:
        return self.text()


def command(name: str, *args: object, silent: bool = False) -> Command:
    """Build a :class:`Command` from Python values (numbers keep Python's shortest repr)."""
    return Command(name, tuple(_arg_text(arg) for arg in args), silent=silent)


def _arg_text(arg: object) -> str:
    if isinstance(arg, bool):
        return str(int(arg))
    if isinstance(arg, float) and arg.is_integer() and abs(arg) < 1e15:
        return str(int(arg))
    return str(arg)


def encode_command(cmd: Command, terminator: bytes = b"\x00") -> bytes:
    """The bytes a client sends: ASCII text plus the terminator (NUL, or an end-line, §3)."""
    if terminator not in (b"\x00", b"\n", b"\r\n"):
        raise ValueError(f"not a terminator of the TCP/Text API: {terminator!r}")
    return cmd.text().encode("ascii") + terminator


@dataclass(frozen=True)
class ParsedCommand:
    """A frame read as a command: the command when its structure is readable, and every issue.

    ``command`` is None when the frame cannot be a command at all (empty, bad name, unbalanced
    parentheses); a robot answers those with 1001 (unknown/empty) or 1002 (syntax, Table 1).
    """

    command: Command | None
    issues: tuple[ProtocolIssue, ...] = ()

    @property
    def syntax_error(self) -> bool:
        """True when the frame breaks §3.1.3's syntax (Table 1: 1002, "a parenthesis or a comma")."""
        syntax = {IssueRule.UNBALANCED_PARENTHESES, IssueRule.TEXT_AFTER_ARGUMENTS, IssueRule.MISSING_COMMA}
        return any(issue.rule in syntax for issue in self.issues)


def parse_command(text: str) -> ParsedCommand:
    """Read one frame's text (terminator removed) as a command."""
    issues: list[ProtocolIssue] = []
    stripped = text.strip()
    if stripped == "":
        return ParsedCommand(None, (ProtocolIssue(IssueRule.EMPTY_COMMAND, "empty command", 0),))
    silent = stripped.startswith("-")
    body = stripped[1:] if silent else stripped
    open_paren = body.find("(")
    name = (body if open_paren < 0 else body[:open_paren]).strip()
    if _NAME.match(name) is None:
        issues.append(ProtocolIssue(IssueRule.BAD_COMMAND_NAME, f"{name!r} is not a command name", 0))
        if ")" in body and open_paren < 0:
            issues.append(ProtocolIssue(IssueRule.UNBALANCED_PARENTHESES, "')' without '('"))
        return ParsedCommand(None, tuple(issues))
    if open_paren < 0:
        return ParsedCommand(Command(name, (), silent=silent, parens=False), ())
    close_paren = body.rfind(")")
    if close_paren < open_paren:
        issues.append(
            ProtocolIssue(IssueRule.UNBALANCED_PARENTHESES, "'(' without a closing ')'", open_paren)
        )
        inner = body[open_paren + 1 :]
        partial = tuple(part.strip() for part in split_fields(inner)) if inner.strip() else ()
        return ParsedCommand(Command(name, partial, silent=silent), tuple(issues))
    inner = body[open_paren + 1 : close_paren]
    after = body[close_paren + 1 :]
    if after.strip():
        issues.append(ProtocolIssue(IssueRule.TEXT_AFTER_ARGUMENTS, f"{after!r} after ')'", close_paren + 1))
    if inner.count("(") != inner.count(")"):
        issues.append(ProtocolIssue(IssueRule.UNBALANCED_PARENTHESES, "nested parentheses do not balance"))
    args: tuple[str, ...] = ()
    if inner.strip():
        args = tuple(part.strip() for part in split_fields(inner))
        for arg in args:
            # "1 2" where "1,2" was meant: Table 1's 1002 "a parenthesis or a comma has been omitted".
            if re.fullmatch(r"[+-]?[\d.]+(?:[eE][+-]?\d+)?\s+[+-]?[\d.]+(?:[eE][+-]?\d+)?", arg):
                issues.append(ProtocolIssue(IssueRule.MISSING_COMMA, f"blank between numbers in {arg!r}"))
    return ParsedCommand(Command(name, args, silent=silent), tuple(issues))
