"""Executing a transcript through the engine's :class:`CaseContext` channels (one case per transcript).

Connections are the context's, so the motion guard sits on every control connection and a dry run
connects to nothing. The shared control session is released first: the transcript's own ``connect``
steps say which connections exist (§3.1.1: one control client at a time). A failed expectation is a
deviation on its requirement and ends the steps; the recovery steps run whatever happened and are never
verdicts. Silence becomes a deviation only when the endpoint still answers the liveness probe.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

from conformance.checks import Deviation
from conformance.engine import CaseDeadlineExceeded, SuiteError, Wait
from conformance.engine._wording import requirement_section
from conformance.transcripts._match import MatchResult, describe_window, match_items
from conformance.transcripts._model import (
    Close,
    Connect,
    Expect,
    Send,
    Step,
    Stimulus,
    Transcript,
)
from conformance.transcripts._model import Wait as WaitStep
from conformance.transport import DeadlineExceeded, LinkError, ReceivedMessage

if TYPE_CHECKING:
    from conformance.engine import CaseContext

#: Table 1: "Another user is already connected, closing connection." (§3.1.1)
ANOTHER_USER_CONNECTED = 3001


class _Failed(Exception):
    """An expectation failed (already reported): the transcript's steps end here."""


class TranscriptRunner:
    """Runs one transcript in a case; what it finds goes to ``ctx.report``."""

    def __init__(self, ctx: CaseContext, transcript: Transcript) -> None:
        self.ctx = ctx
        self.transcript = transcript
        self.channels: dict[str, Any] = {}
        self.ports: dict[str, str] = {}
        self.cursors: dict[str, int] = {}
        self.sent: set[str] = set()  # connections with a command sent since their last expect

    # ------------------------------------------------------------------ the case
    def run(self) -> None:
        ctx = self.ctx
        ctx.require(*sorted(self.transcript.case_needs))
        ctx.exercise(*self.transcript.requirements)
        ctx.release_control()
        try:
            for step in self.transcript.steps:
                self.step(step)
        except _Failed:
            pass
        finally:
            self.recover()

    def recover(self) -> None:
        for step in self.transcript.recovery:
            try:
                self.step(step, verdict=False)
            except CaseDeadlineExceeded:
                raise
            except Exception:  # recovery is best effort: what it gets is never a verdict
                continue
        for name in list(self.channels):
            self._close(name)

    # ------------------------------------------------------------------ steps
    def step(self, step: Step, verdict: bool = True) -> None:
        if isinstance(step, Connect):
            self._connect(step)
        elif isinstance(step, Close):
            self._close(step.name)
        elif isinstance(step, Send):
            channel = self._channel(step.on)
            mark = channel.send_raw(step.data)
            # The next expect looks at what follows the first command sent since the last expect: replies
            # to a burst of commands may come before its last one is sent.
            if step.on not in self.sent:
                self.sent.add(step.on)
                self.cursors[step.on] = max(self.cursors.get(step.on, 0), mark)
        elif isinstance(step, Stimulus):
            reply = self.ctx.stimulus().send(step.command, timeout=self.ctx.wait(Wait.REPLY))
            if not reply.startswith("ok") and verdict:
                raise SuiteError(f"the stimulus port refused {step.command!r}: {reply}")
        elif isinstance(step, WaitStep):
            self._expect(
                Expect(step.on, (step.match,), within=step.within, requirement=step.requirement), verdict
            )
        else:
            self._expect(step, verdict)

    def _connect(self, step: Connect) -> None:
        """Open ``step.name``; while the robot still holds this transcript's or the previous case's
        connection a first control connection may get [3001] (§3.1.1): it is retried for the connect
        deadline only when no other control connection of the transcript is open."""
        if step.name in self.channels:
            self._close(step.name)
        self.ports[step.name] = step.port
        channel: Any
        if step.port == "monitor":
            channel = self.ctx.open_monitor()
        else:
            others = any(
                p == "control" and n in self.channels for n, p in self.ports.items() if n != step.name
            )
            deadline = time.monotonic() + self.ctx.connect_timeout
            pause = 0.02
            while True:
                channel = self.ctx.open_control()
                banner = getattr(channel, "banner", None)
                if others or getattr(banner, "code", None) != ANOTHER_USER_CONNECTED:
                    break
                if time.monotonic() + pause > deadline:
                    break
                channel.close()
                time.sleep(pause)  # a bounded back-off between connection attempts, not a wait for an event
                pause = min(pause * 2, 0.5)
        self.channels[step.name] = channel
        self.cursors[step.name] = 0

    def _close(self, name: str) -> None:
        channel = self.channels.pop(name, None)
        if channel is not None:
            try:
                channel.close()
            except Exception:  # closing a broken link proves nothing
                pass

    def _channel(self, name: str) -> Any:
        channel = self.channels.get(name)
        if channel is None:
            raise SuiteError(f"transcript {self.transcript.id}: connection {name!r} is not open")
        return channel

    # ------------------------------------------------------------------ expectations
    def _requirement(self, step: Expect, result: MatchResult | None) -> str:
        if result is not None:
            for missing in result.missing:
                if missing.requirement:
                    return missing.requirement
        return step.requirement or self.transcript.requirements[0]

    def _expect(self, step: Expect, verdict: bool) -> None:
        channel = self._channel(step.on)
        self.sent.discard(step.on)
        start = self.cursors.get(step.on, 0)
        timeout = self.ctx.timeout(step.within) if step.within is not None else self.ctx.wait(Wait.REPLY)
        items = step.items
        window: Sequence[ReceivedMessage]
        silence: LinkError | None = None
        try:
            window = channel.wait_until(
                lambda got: match_items(items, got).complete, timeout=timeout, since=start
            )
        except LinkError as error:  # the deadline passed, or the endpoint closed the connection
            silence = error
            window = channel.since(start)
        if silence is None and step.nothing_else:
            try:
                window = channel.barrier(timeout=self.ctx.wait(Wait.BARRIER), since=start)
            except LinkError as error:
                silence = error
                window = channel.since(start)
        result = match_items(items, window, exact=step.nothing_else)
        self.cursors[step.on] = start + (
            len(window) + 1 if step.nothing_else and silence is None else result.end
        )
        problem = ""
        if not result.complete:
            problem = "missing " + ", ".join(m.describe() for m in result.missing)
        elif step.nothing_else and result.extra:
            problem = "other messages came: " + describe_window([window[i] for i in result.extra])
        elif step.closed and not channel.closed_by_peer(timeout):
            problem = f"the connection stayed open {timeout:g} s"
        if not problem:
            return
        if not verdict:
            raise _Failed(problem)
        if silence is not None and not isinstance(silence, DeadlineExceeded) and not step.closed:
            # The endpoint closed or reset the connection: the link's failure, never a verdict (the
            # transport's rule); only a silence on an open connection is put to the liveness probe.
            # Where the step expects the close (a [3001] refusal, §3.1.1), what did not come before it
            # is the verdict.
            raise silence
        if silence is not None or (step.closed and problem.startswith("the connection")):
            self._judge_silence(silence or DeadlineExceeded(problem, timeout=timeout))
        requirement = self._requirement(step, result)
        where = f"on {step.on} ({self.ports.get(step.on, '?')} port)"
        self.ctx.report(
            Deviation(
                requirement=requirement,
                section=requirement_section(self.ctx.specs, requirement, self.transcript.section),
                expected=f"{step.describe()} {where} within {timeout:g} s",
                observed=describe_window(window) + (f" ({silence})" if silence is not None else ""),
                message=f"transcript {self.transcript.id}: {problem}",
            )
        )
        raise _Failed(problem)

    def _judge_silence(self, silence: LinkError) -> None:
        """Silence is a verdict only on an endpoint that is alive (README, "Deviating endpoints")."""
        self.ctx.judge_silence(silence)
        if self.ctx.probe_alive() is None:
            raise LinkError(f"{silence}; the endpoint does not answer the liveness probe")
