"""What the run remembers about the endpoint from one case to the next.

One deviation must not cascade: a set-up the endpoint could not be brought through (activation, a
readable status, the monitoring port …) is remembered as a :class:`Blocker`, so every later case that
needs it ends ``blocked`` at once instead of waiting for the same failure again; a finding about a
shared path (a wrong reply to ``ActivateRobot`` during a set-up, an unanswered ``SyncCmdQueue``) is
reported once for the run; and the barrier falls back to another command when the endpoint ignores
``SyncCmdQueue``.
"""

from __future__ import annotations

import enum
import threading
from dataclasses import dataclass


class BarrierMode(enum.StrEnum):
    """How the suite proves that nothing earlier is still pending on the control port."""

    SYNC = "SyncCmdQueue"  # RC › SyncCmdQueue: [2097][n] echoes the marker
    STATUS = "GetStatusRobot"  # fallback: the [2007] reply to GetStatusRobot, answered in order
    REPLY = "reply"  # last resort: the first reply to the command itself, under its deadline


@dataclass(frozen=True)
class Blocker:
    """A set-up the endpoint's own deviation made unreachable for the rest of the run."""

    requirement: str  # the requirement the endpoint broke (e.g. CMD-ActivateRobot)
    reason: str  # what happened, in one line
    case_id: str  # the case in which it happened (where its deviation is reported)

    def describe(self) -> str:
        return f"blocked by {self.requirement}: {self.reason} (see case {self.case_id})"


class RunMemory:
    """Facts about the endpoint learnt during the run (shared by every case; thread-safe)."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._blockers: dict[str, Blocker] = {}
        self._once: set[str] = set()
        self._numbers: dict[str, int] = {}
        self.barrier = BarrierMode.SYNC
        self.banner_missing = False
        self.failed_probes = 0  # liveness probes in a row that got no answer at all

    def blocker(self, goal: str) -> Blocker | None:
        with self._lock:
            return self._blockers.get(goal)

    def block(self, goal: str, blocker: Blocker) -> Blocker:
        """Remember that ``goal`` cannot be reached; the first blocker of a goal stays."""
        with self._lock:
            return self._blockers.setdefault(goal, blocker)

    def first_time(self, key: str) -> bool:
        """True the first time ``key`` is asked for in the run (findings reported once per run)."""
        with self._lock:
            if key in self._once:
                return False
            self._once.add(key)
            return True

    def seen(self, key: str) -> bool:
        """True once ``key`` was passed to :meth:`first_time`."""
        with self._lock:
            return key in self._once

    def next_number(self, series: str, first: int) -> int:
        """The next number of ``series`` in this run, counting from ``first``: ids that the endpoint
        must see only once per run (checkpoints), counted per run so that every run starts afresh."""
        with self._lock:
            value = self._numbers.get(series, first)
            self._numbers[series] = value + 1
            return value
