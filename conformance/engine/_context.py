"""What a case sees of the run: specs, target, options, channels, and where findings go."""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from typing import TYPE_CHECKING, Any, NoReturn

from conformance.checks._findings import Deviation, Finding, Note, locate
from conformance.checks._liveness import monitoring_port_served
from conformance.checks._registry import check_enabled
from conformance.engine._case import CaseBlocked, CaseDeadlineExceeded, SkipCase, SuiteError
from conformance.engine._channels import ChannelFactory
from conformance.engine._guard import MotionGuard
from conformance.engine._memory import Blocker, RunMemory
from conformance.engine._options import RunOptions, Target
from conformance.engine._waits import WAIT_SECONDS, Wait
from conformance.engine._wording import shown_message
from conformance.transcript import Recorder
from conformance.transport import LinkError

if TYPE_CHECKING:
    from conformance.spec import SpecSet
    from conformance.transport import ControlChannel, MonitoringChannel, StimulusChannel

MOTION_NOT_ALLOWED = "motion not allowed on a real target without --allow-motion"
NO_STIMULUS_PORT = "no stimulus port given (--stimulus-port)"
#: Table 1: "Another user is already connected, closing connection." (one control client, §3.1.1)
ANOTHER_USER_CONNECTED = 3001


def _close_quietly(channel: Any) -> None:
    try:
        channel.close()
    except Exception:  # closing a broken link must not turn a verdict into an error
        pass


class ControlSession:
    """The shared control connection of a run: opened on first use, dropped when a case loses it.

    A robot accepts one control client at a time (§3.1.1), so every case shares this one session rather
    than opening its own; a case that needs the slot (connection rules) calls ``release_control()``.
    """

    def __init__(
        self,
        factory: ChannelFactory,
        recorder: Recorder,
        guard: MotionGuard,
        timeout: float,
        on_banner: Callable[[Any], None] | None = None,
        memory: RunMemory | None = None,
    ) -> None:
        self._factory = factory
        self._recorder = recorder
        self._guard = guard
        self._timeout = timeout
        self._on_banner = on_banner
        self.memory = memory if memory is not None else RunMemory()
        self._channel: ControlChannel | None = None
        self._lock = threading.RLock()

    @property
    def is_open(self) -> bool:
        return self._channel is not None

    def get(self) -> ControlChannel:
        with self._lock:
            if self._channel is not None and _lost(self._channel):
                self.drop()
            if self._channel is None:
                self._channel = self._connect()
                if self._on_banner is not None:
                    self._on_banner(self._channel)
            return self._channel

    def _connect(self) -> ControlChannel:
        """Open the session; while the robot still holds the previous connection (3001), retry briefly.

        A case that released the session closes its own connections at its end, and the robot may take
        a moment to notice; refusing the next case's session for that would be the suite's fault. The
        retries are bounded by the connect timeout, and what a 3001 means is judged only by the cases
        about connection rules, on their own channels.
        """
        deadline = time.monotonic() + self._timeout
        pause = 0.02
        while True:
            # An endpoint that sent no banner before is not waited for again: what it sends still lands
            # in the channel's messages, and PROTO-BANNER is judged by its own case.
            read_banner = not self.memory.banner_missing
            channel = self._factory.open_control(
                self._recorder, self._guard.fork(), self._timeout, read_banner
            )
            if getattr(channel, "banner_missing", False) is True:
                self.memory.banner_missing = True
            if _banner_code(channel) != ANOTHER_USER_CONNECTED:
                return channel
            _close_quietly(channel)
            if time.monotonic() + pause > deadline:
                raise SuiteError("the endpoint still refuses the control connection with [3001]")
            threading.Event().wait(pause)
            pause = min(pause * 2, 0.5)

    def current(self) -> ControlChannel | None:
        """The session's channel if one is open (even if the peer has just closed it), else None."""
        with self._lock:
            return self._channel

    def probe_alive(self, timeout: float) -> str | None:
        """Is the endpoint alive? How it answered (one line), or None when nothing answered.

        First the shared session, if it is still open: ``GetStatusRobot()`` and any message after it.
        Then a fresh control connection (the session is dropped first: a robot takes one control client,
        §3.1.1): any first message — the [3000] banner, even a [3001] refusal — proves it alive.
        """
        channel = self._channel
        if channel is not None and not _lost(channel):
            try:
                mark = channel.send("GetStatusRobot()")
                answer = channel.wait_for(lambda _message: True, timeout=timeout, since=mark)
            except Exception:  # any failure here only means: not proven alive this way
                pass
            else:
                self.memory.failed_probes = 0
                return f"it answered GetStatusRobot() on the control connection ({shown_message(answer)})"
        self.drop()
        try:
            fresh = self._factory.open_control(self._recorder, self._guard.fork(), timeout, False)
        except Exception:  # a connection that cannot be made proves nothing alive
            self.memory.failed_probes += 1
            return None
        try:
            first = fresh.wait_for(lambda _message: True, timeout=timeout)
        except Exception:  # nothing came, or the connection broke: not alive this way
            self.memory.failed_probes += 1
            return None
        finally:
            _close_quietly(fresh)
        self.memory.failed_probes = 0
        return f"a new control connection got {shown_message(first)}"

    def drop(self) -> None:
        """Close the session (if any); the next use reconnects."""
        with self._lock:
            channel, self._channel = self._channel, None
        if channel is not None:
            _close_quietly(channel)


def _banner_code(channel: Any) -> int | None:
    try:
        code = getattr(channel.banner, "code", None)
    except Exception:  # a dry-run channel has no banner to read
        return None
    return code if isinstance(code, int) else None


def _lost(channel: Any) -> bool:
    """True when the transport already knows the connection is gone (peer closed or reset)."""
    for name in ("is_closed", "closed"):
        value = getattr(channel, name, None)
        if isinstance(value, bool):
            return value
    return False


#: A case with this little time left had its waits cut short by its deadline.
_OUT_OF_TIME_S = 0.02
#: The set-up goal of every case that needs a monitoring connection.
MONITOR_PORT_GOAL = "monitoring-port"


class CaseContext:
    """Handed to every case function (docs/contracts.md, Engine).

    Channels opened with :meth:`open_control`, :meth:`open_monitor` and :meth:`stimulus` belong to the
    case and are closed when it ends; :attr:`control` is the run's shared session.
    """

    def __init__(
        self,
        *,
        case_id: str,
        specs: SpecSet,
        target: Target,
        options: RunOptions,
        recorder: Recorder,
        factory: ChannelFactory,
        session: ControlSession,
        guard: MotionGuard,
        deadline: float,
    ) -> None:
        self.case_id = case_id
        self.specs = specs
        self.target = target
        self.options = options
        self.recorder = recorder
        self.deadline = deadline  # time.monotonic() by which the case must be done
        self._factory = factory
        self._session = session
        self._guard = guard
        self._owned: list[Any] = []
        self._stimulus: StimulusChannel | None = None
        self._lock = threading.Lock()
        self._expired: str | None = None
        self.deviations: list[Deviation] = []
        self.notes: list[Note] = []
        self.exercised: set[str] = set()

    # ------------------------------------------------------------------ time
    def remaining(self) -> float:
        """Seconds left of the case's budget (never negative)."""
        return max(0.0, self.deadline - time.monotonic())

    def timeout(self, seconds: float) -> float:
        """A wait of ``seconds`` under the standard profile, scaled and capped by the case deadline."""
        return max(0.001, min(self.options.scaled(seconds), self.remaining()))

    def judge_silence(self, silence: Exception) -> None:
        """Before a silence becomes a verdict: was the wait cut short by the case's own deadline?

        Then the endpoint was not given its full wait (a slow endpoint, a case with too little budget
        left): the case ends as ``error`` (deadline exceeded), never as the endpoint's deviation.
        """
        if self.remaining() <= _OUT_OF_TIME_S:
            raise CaseDeadlineExceeded(f"the case's time budget ran out while waiting ({silence})")

    def wait(self, kind: Wait) -> float:
        """The deadline of a wait of ``kind`` (the table of :mod:`conformance.engine._waits`), scaled."""
        return self.timeout(WAIT_SECONDS[kind])

    # ------------------------------------------------------------------ the endpoint across cases
    @property
    def memory(self) -> RunMemory:
        """What the run learnt about the endpoint so far (blockers, barrier, once-only findings)."""
        return self._session.memory

    def probe_alive(self) -> str | None:
        """Ask the endpoint whether it is alive: how it answered, or None (see ControlSession)."""
        self._check_alive()
        if self.options.dry_run:
            return None
        # Not capped by the case's deadline: the runner gives a case that much grace to reach its
        # verdict after its waits ended (runner.VERDICT_GRACE_S).
        return self._session.probe_alive(self.options.scaled(WAIT_SECONDS[Wait.LIVENESS]))

    def check_blocked(self, goal: str) -> None:
        """End the case ``blocked`` when an earlier case found ``goal`` unreachable on this endpoint."""
        blocker = self.memory.blocker(goal)
        if blocker is not None:
            raise CaseBlocked(blocker)

    def block(self, goal: str, requirement: str, reason: str) -> NoReturn:
        """``goal`` cannot be reached because of the endpoint: remember it for the run, end the case.

        The deviation that explains it is reported by the caller (in this case); later cases that need
        ``goal`` end ``blocked`` at once, naming this case.
        """
        blocker = self.memory.block(goal, Blocker(requirement, reason, self.case_id))
        raise CaseBlocked(blocker)

    def report_once(self, key: str, *findings: Finding) -> bool:
        """Report ``findings`` the first time ``key`` is reported in the run (shared paths)."""
        if not self.memory.first_time(key):
            return False
        self.report(*findings)
        return True

    # ------------------------------------------------------------------ channels
    def _check_alive(self) -> None:
        if self._expired is not None:
            raise CaseDeadlineExceeded(self._expired)

    @property
    def control(self) -> ControlChannel:
        """The shared control session: connected on first use, reconnected after a case lost it."""
        self._check_alive()
        return self._session.get()

    @property
    def control_open(self) -> bool:
        """True when the shared control session is connected now (using it would not reconnect)."""
        return self._session.is_open

    def control_if_open(self) -> ControlChannel | None:
        """The shared control session as it is, or None: never connects (unlike :attr:`control`)."""
        self._check_alive()
        return self._session.current()

    def release_control(self) -> None:
        """Close the shared session (for cases about connection rules); the next case reconnects."""
        self._check_alive()
        self._session.drop()

    def _own(self, channel: Any) -> Any:
        with self._lock:
            if self._expired is not None:
                _close_quietly(channel)
                raise CaseDeadlineExceeded(self._expired)
            self._owned.append(channel)
        return channel

    def open_control(self, *, read_banner: bool = True) -> ControlChannel:
        """Another control connection (closed at case end); the endpoint may refuse it with 3001.

        ``read_banner=False`` returns as soon as TCP connects, to observe what the endpoint sends first.
        Cases open connections only through the context: that is what keeps ``--dry-run`` off the
        network and the motion guard on every connection.
        """
        self._check_alive()
        channel: ControlChannel = self._own(
            self._factory.open_control(self.recorder, self._guard.fork(), self.connect_timeout, read_banner)
        )
        return channel

    def open_monitor(self, *, await_first: bool = True) -> MonitoringChannel:
        """A monitoring connection (closed at case end).

        By default it returns once the endpoint has sent its first message (the banner, the state on
        connection, or periodic data, §3.1.2): only then is the connection surely served, so a state
        change the case causes next cannot be missed because the endpoint had not accepted it yet. If
        nothing comes before the connect deadline, or the endpoint closes it, the channel is returned as
        it is and the case judges what it got.
        """
        self._check_alive()
        self.check_blocked(MONITOR_PORT_GOAL)
        try:
            opened = self._factory.open_monitor(self.recorder, self.connect_timeout)
        except LinkError as error:
            self._monitor_port_refused(error)
        channel: MonitoringChannel = self._own(opened)
        if await_first and not self.options.dry_run:
            try:
                channel.wait_for(lambda _message: True, timeout=self.connect_timeout)
            except LinkError:
                pass
        return channel

    def _monitor_port_refused(self, error: LinkError) -> NoReturn:
        """The monitoring port cannot be connected: the endpoint's deviation if its control port still
        answers (§3.1.2: the robot serves port 10001), else the link's failure."""
        alive = self.probe_alive()
        if alive is None:
            raise error
        if check_enabled(monitoring_port_served.name, self.options.checks):
            self.report_once(
                "monitor-port", *monitoring_port_served(self.target.monitor_port, str(error), alive)
            )
        self.block(
            MONITOR_PORT_GOAL, "PROTO-MONITOR-PORT", f"the monitoring port refuses connections ({error})"
        )

    def stimulus(self) -> StimulusChannel:
        """The stimulus channel of the case (opened once, closed at case end); skips without a port."""
        self._check_alive()
        if self.target.stimulus_port is None:
            self.skip(NO_STIMULUS_PORT)
        if self._stimulus is None:
            self._stimulus = self._own(self._factory.open_stimulus(self.recorder, self.connect_timeout))
        return self._stimulus

    @property
    def connect_timeout(self) -> float:
        return min(self.options.connect_timeout_s, max(0.5, self.remaining()))

    @property
    def motion_allowed(self) -> bool:
        return self.target.motion_allowed_by_default or self.options.allow_motion

    # ------------------------------------------------------------------ verdicts
    def require(self, *needs: str) -> None:
        """Skip the case (with the reason) unless the run can meet every need."""
        for need in needs:
            if need == "motion":
                if not self.motion_allowed:
                    self.skip(MOTION_NOT_ALLOWED)
            elif need == "stimulus" or need.startswith("stimulus:"):
                if self.target.stimulus_port is None:
                    self.skip(NO_STIMULUS_PORT)
            elif need == "deactivation":
                continue  # deactivating engages the brakes: safe on any target
            else:
                raise SuiteError(f"case {self.case_id} needs {need!r}, which the engine does not know")

    def report(self, *findings: Finding) -> None:
        """Record findings: a Deviation makes the outcome ``deviation``, a Note ``informational``.

        Each cites the section its requirement has in the specs (findings are built without one).
        """
        requirements = getattr(self.specs, "requirements", None) or {}
        for finding in findings:
            if isinstance(finding, Deviation | Note):
                finding = locate(finding, requirements)
            if isinstance(finding, Deviation):
                self.deviations.append(finding)
            elif isinstance(finding, Note):
                self.notes.append(finding)
            else:
                raise SuiteError(f"not a finding: {finding!r}")

    def exercise(self, *requirement_ids: str) -> None:
        """Count requirements as exercised (coverage) beyond the case's own ``requirements``."""
        self.exercised.update(requirement_ids)

    def skip(self, reason: str) -> NoReturn:
        raise SkipCase(reason)

    # ------------------------------------------------------------------ engine side
    def expire(self, why: str) -> None:
        """Deadline passed: refuse further use and close the case's channels (unblocks its waits)."""
        with self._lock:
            self._expired = why
            owned, self._owned = self._owned, []
        for channel in owned:
            _close_quietly(channel)

    def close_owned(self) -> None:
        with self._lock:
            owned, self._owned = self._owned, []
        for channel in owned:
            _close_quietly(channel)
