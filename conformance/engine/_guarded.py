"""The control channel with the motion guard at the byte layer (belt and braces with ``require``)."""

from __future__ import annotations

from conformance.engine._guard import MotionGuard
from conformance.protocol import Command
from conformance.transport import ControlChannel


class GuardedControlChannel(ControlChannel):
    """A :class:`ControlChannel` whose every write passes the :class:`MotionGuard` first.

    The transport calls ``send_guard`` for commands; raw writes (framing cases) are checked here too, so
    no motion command can leave the suite through ``send_raw`` either.
    """

    motion_guard: MotionGuard | None = None

    def arm(self, guard: MotionGuard) -> None:
        self.motion_guard = guard
        self.send_guard = self._check_command

    def _check_command(self, command: Command) -> None:
        if self.motion_guard is not None:
            self.motion_guard.check(command)

    def send_raw(self, data: bytes) -> int:
        if self.motion_guard is not None:
            self.motion_guard.check(data)
        return super().send_raw(data)
