"""The monitoring port's periodic stream (§3.1.2, §3.2.3, Table 3).

Every monitoring interval (SetMonitoringInterval, default 0.015 s) each monitoring connection — and the
control connection after SetCtrlPortMonitoring(1) — receives the periodic set followed by ``[2230][t]``,
"all data for current cycle has been sent". One cycle is encoded once and written to every connection.

The cycle runs on an absolute timeline, ``deadline_k = start + k·period``, so scheduling latency never
accumulates into a drift of the mean period; a cycle that is late by more than one period is skipped
rather than bunched up. Changing the interval restarts the timeline from now.
"""

from __future__ import annotations

import asyncio
from collections.abc import Callable
from typing import TYPE_CHECKING

from conformance.emulator._monitoring_content import ON_CHANGE_CODES

if TYPE_CHECKING:
    from conformance.emulator._robot import RobotCore, Value


SendFunction = Callable[[bytes], None]


class MonitoringCycle:
    """Periodic sender; override :meth:`cycle_bytes`, :meth:`period` or :meth:`next_deadline` in a mutant."""

    def __init__(self, robot: RobotCore, send: SendFunction) -> None:
        self.robot = robot
        self._send = send
        self._handle: asyncio.Handle | None = None
        self._loop: asyncio.AbstractEventLoop | None = None
        self._start = 0.0
        self._index = 0
        self._period = 0.015
        self.cycles = 0
        self._last_on_change: dict[int, tuple[Value, ...]] = {}

    def start(self) -> None:
        if self._handle is None:
            self._loop = asyncio.get_running_loop()
            self.restart_timeline()

    async def stop(self) -> None:
        if self._handle is not None:
            self._handle.cancel()
            self._handle = None
        self._loop = None

    def restart_timeline(self) -> None:
        """Start a timeline now (at start, and when SetMonitoringInterval changes the period)."""
        if self._loop is None:
            return
        if self._handle is not None:
            self._handle.cancel()
        self._period = self.period()
        self._start = self._loop.time()
        self._index = 0
        self._handle = self._loop.call_soon(self._tick)

    def period(self) -> float:
        return self.robot.monitoring.period()

    def next_deadline(self, start: float, index: int, period: float) -> float:
        """Absolute schedule: no accumulated drift (the k-th cycle is due at start + k·period)."""
        return start + index * period

    def cycle_bytes(self, now: float) -> bytes:
        """The bytes of one cycle: the periodic messages, [2230] last; on-change optional data first."""
        robot = self.robot
        parts: list[bytes] = []
        for code in ON_CHANGE_CODES:
            if code in robot.monitoring.realtime_codes:
                values = robot.monitoring.realtime_values(code, now)
                body = robot.monitoring.realtime_body(code, now)
                if values is not None and body is not None and self._last_on_change.get(code) != values:
                    self._last_on_change[code] = values
                    parts.append(robot.format_message(code, body))
            else:
                self._last_on_change.pop(code, None)
        for code, body in robot.monitoring.periodic_messages(now):
            parts.append(robot.format_message(code, body))
        return b"".join(parts)

    def _tick(self) -> None:
        loop = self._loop
        if loop is None:
            return
        now = loop.time()
        try:
            self._send(self.cycle_bytes(now))
        except Exception:  # a broken cycle must never kill the stream (robustness, issue 8)
            pass
        self.cycles += 1
        self._index += 1
        deadline = self.next_deadline(self._start, self._index, self._period)
        now = loop.time()
        if deadline < now - self._period:  # far behind (a stalled loop): skip, do not bunch up
            self._index = int((now - self._start) / self._period) + 1
            deadline = self.next_deadline(self._start, self._index, self._period)
        self._handle = loop.call_at(deadline, self._tick)
