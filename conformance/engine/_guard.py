"""The motion guard: no motion or queued command leaves the suite unless motion is allowed.

Cases already ``require('motion')`` before they move; the guard is the second line of defence (belt and
braces) and sits where bytes are about to be written. Which commands count comes from
``specs/commands.yaml``: every command of category ``motion`` or with execution ``queued`` (the queue is
what moves the robot, and queued accessory commands move the gripper). Names are compared without case:
the manual does not say whether the robot reads them case-sensitively (facts T11), so a case probing
``movejoints`` must not slip through.
"""

from __future__ import annotations

import re
import threading
from collections.abc import Iterable
from typing import Protocol

from conformance.engine._case import MotionNotAllowed

_NAME = re.compile(rb"\s*-?\s*([A-Za-z_][A-Za-z0-9_]*)")
_TERMINATORS = re.compile(rb"[\x00\r\n]")


class MotionGuard:
    """Refuses (raises :class:`MotionNotAllowed`) to send any motion command while motion is not allowed.

    One guard is made per connection: it keeps the unterminated tail of what was sent, so a command split
    across several writes is recognised when its name completes.
    """

    def __init__(self, motion_commands: Iterable[str], allowed: bool) -> None:
        self.motion_commands = frozenset(name.lower() for name in motion_commands)
        self.allowed = allowed
        self._pending = b""
        self._lock = threading.Lock()

    def fork(self) -> MotionGuard:
        """A guard with the same rules for another connection (its own unterminated tail)."""
        return MotionGuard(self.motion_commands, self.allowed)

    def check(self, data: bytes | str | object) -> None:
        """Raise before ``data`` is sent if it carries a motion command; otherwise remember its tail."""
        if self.allowed:
            return
        payload = _as_bytes(data)
        with self._lock:
            pieces = _TERMINATORS.split(self._pending + payload)
            for piece in pieces:
                name = _command_name(piece)
                if name is not None and name.lower() in self.motion_commands:
                    raise MotionNotAllowed(
                        f"refused to send the motion command {name!r}: motion is not allowed on a real "
                        "target without --allow-motion"
                    )
            self._pending = pieces[-1][-256:]


def _command_name(piece: bytes) -> str | None:
    match = _NAME.match(piece)
    if match is None:
        return None
    return match.group(1).decode("ascii")


def _as_bytes(data: bytes | str | object) -> bytes:
    if isinstance(data, bytes | bytearray | memoryview):
        return bytes(data)
    if isinstance(data, str):
        return data.encode("latin-1", errors="replace")
    text = getattr(data, "text", None)  # conformance.protocol.Command
    if callable(text):
        return str(text()).encode("latin-1", errors="replace") + b"\x00"
    return str(data).encode("latin-1", errors="replace")


class CommandLike(Protocol):
    """What the guard reads of a :class:`conformance.spec.CommandSpec`."""

    @property
    def name(self) -> str: ...

    @property
    def category(self) -> str: ...

    @property
    def execution(self) -> str: ...


def motion_command_names(commands: Iterable[CommandLike]) -> frozenset[str]:
    """Names of the commands of ``specs/commands.yaml`` that move the robot (motion category or queued)."""
    return frozenset(
        spec.name for spec in commands if spec.category == "motion" or spec.execution == "queued"
    )
