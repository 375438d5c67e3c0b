"""Where the engine gets its connections: the transport (live), a recording dry channel, or a test fake.

A :class:`ChannelFactory` opens one kind of channel per call. The engine wraps every factory in a
:class:`TrackingFactory` that counts consecutive connect failures (to tell a dead endpoint from a bad
case) and applies the :class:`~conformance.engine._guard.MotionGuard` to every control connection.
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Protocol, TypeVar, cast

from conformance.engine._case import DryRunStop, SuiteError
from conformance.engine._guard import MotionGuard
from conformance.engine._options import Target
from conformance.transcript import Recorder

if TYPE_CHECKING:
    from conformance.transport import ControlChannel, MonitoringChannel, StimulusChannel

_Channel = TypeVar("_Channel")


class ChannelFactory(Protocol):
    """Opens connections to the target; every byte goes through ``recorder``."""

    def open_control(
        self, recorder: Recorder, guard: MotionGuard, timeout: float, read_banner: bool = True
    ) -> ControlChannel: ...

    def open_monitor(self, recorder: Recorder, timeout: float) -> MonitoringChannel: ...

    def open_stimulus(self, recorder: Recorder, timeout: float) -> StimulusChannel: ...


class TransportChannelFactory:
    """Live connections through :mod:`conformance.transport` to ``target``."""

    def __init__(self, target: Target) -> None:
        self.target = target

    def open_control(
        self, recorder: Recorder, guard: MotionGuard, timeout: float, read_banner: bool = True
    ) -> ControlChannel:
        from conformance.engine._guarded import GuardedControlChannel

        channel = GuardedControlChannel.connect(
            self.target.host, self.target.control_port, recorder, timeout, read_banner=read_banner
        )
        if not isinstance(channel, GuardedControlChannel):  # connect() builds cls(...): always true
            channel.close()
            raise SuiteError("the transport did not open a guarded control channel")
        channel.arm(guard)
        return channel

    def open_monitor(self, recorder: Recorder, timeout: float) -> MonitoringChannel:
        from conformance import transport

        return transport.MonitoringChannel.connect(
            self.target.host, self.target.monitor_port, recorder, timeout
        )

    def open_stimulus(self, recorder: Recorder, timeout: float) -> StimulusChannel:
        from conformance import transport

        if self.target.stimulus_port is None:
            raise SuiteError("the run has no stimulus port (--stimulus-port)")
        return transport.StimulusChannel.connect(
            self.target.host, self.target.stimulus_port, recorder, timeout
        )


@dataclass
class TrackingFactory:
    """Counts connect failures in a row: the engine declares the endpoint gone after ``gone_after``."""

    inner: ChannelFactory
    gone_after: int = 3
    consecutive_failures: int = 0
    last_failure: str = ""
    _lock: threading.Lock = field(default_factory=threading.Lock, repr=False)

    @property
    def endpoint_gone(self) -> bool:
        return self.consecutive_failures >= self.gone_after

    def _opened(self, open_channel: Callable[..., _Channel], *args: Any) -> _Channel:
        """Open through ``inner``; a connect failure counts toward "endpoint gone", a success resets it.

        A :class:`SuiteError` is the suite's own failure (e.g. no stimulus port given), not the endpoint's:
        it never counts (an error of the suite is never blamed on the robot).
        """
        try:
            channel = open_channel(*args)
        except SuiteError:
            raise
        except Exception as error:
            with self._lock:
                self.consecutive_failures += 1
                self.last_failure = describe_error(error)
            raise
        with self._lock:
            self.consecutive_failures = 0
        return channel

    def open_control(
        self, recorder: Recorder, guard: MotionGuard, timeout: float, read_banner: bool = True
    ) -> ControlChannel:
        return self._opened(self.inner.open_control, recorder, guard, timeout, read_banner)

    def open_monitor(self, recorder: Recorder, timeout: float) -> MonitoringChannel:
        return self._opened(self.inner.open_monitor, recorder, timeout)

    def open_stimulus(self, recorder: Recorder, timeout: float) -> StimulusChannel:
        return self._opened(self.inner.open_stimulus, recorder, timeout)


def describe_error(error: BaseException) -> str:
    """One line for a report or stderr: the exception's own message, or its type when it has none."""
    text = str(error).strip().splitlines()[0] if str(error).strip() else ""
    name = type(error).__name__
    return f"{name}: {text}" if text else name


# --------------------------------------------------------------------------------------------------
# Dry run: channels that record what would be sent and answer nothing.


@dataclass
class DryLog:
    """Every command the cases of a dry run would send, per case, in order."""

    sent: list[tuple[str, str]] = field(default_factory=list)  # (channel, command text)

    def clear(self) -> None:
        self.sent.clear()


def _command_text(command: object) -> str:
    if isinstance(command, bytes | bytearray):
        return bytes(command).decode("latin-1").rstrip("\x00\r\n")
    text = getattr(command, "text", None)
    if callable(text):
        return str(text())
    return str(command)


class DryControlChannel:
    """Records sends; any wait for a reply stops the case (:class:`DryRunStop`): replies decide the rest.

    Mirrors the surface of :class:`conformance.transport.ControlChannel` (and of the monitoring channel).
    """

    def __init__(self, log: DryLog, guard: MotionGuard, channel: str = "control") -> None:
        self._log = log
        self._guard = guard
        self._channel = channel
        self.closed = False
        self.port = 0

    @property
    def banner(self) -> Any:
        raise DryRunStop("the connection banner")

    @property
    def messages(self) -> list[Any]:
        return []

    def mark(self) -> int:
        return 0

    def since(self, mark: int) -> list[Any]:
        return []

    def send(self, command: object, terminator: bytes = b"\x00") -> int:
        self._guard.check(command + "\x00" if isinstance(command, str) else command)
        self._log.sent.append((self._channel, _command_text(command)))
        return 0

    def send_raw(self, data: bytes) -> int:
        self._guard.check(data)
        self._log.sent.append((self._channel, _command_text(data)))
        return 0

    def request(self, command: object, *args: Any, **kwargs: Any) -> Any:
        self.send(command)
        raise DryRunStop(f"the reply to {_command_text(command)}")

    def exchange(self, command: object, *args: Any, **kwargs: Any) -> Any:
        self.send(command)
        raise DryRunStop(f"the replies to {_command_text(command)}")

    def wait_for(self, *args: Any, **kwargs: Any) -> Any:
        raise DryRunStop("a message")

    def wait_until(self, *args: Any, **kwargs: Any) -> Any:
        raise DryRunStop("messages")

    def barrier(self, *args: Any, **kwargs: Any) -> Any:
        self._log.sent.append((self._channel, "SyncCmdQueue(n)"))
        raise DryRunStop("the SyncCmdQueue barrier")

    def collect(self, *args: Any, **kwargs: Any) -> Any:
        raise DryRunStop("monitoring messages")

    def closed_by_peer(self, *args: Any, **kwargs: Any) -> bool:
        raise DryRunStop("the endpoint to close the connection")

    def close(self) -> None:
        self.closed = True


class DryStimulusChannel:
    def __init__(self, log: DryLog) -> None:
        self._log = log
        self.closed = False

    def send(self, text: str, *args: Any, **kwargs: Any) -> str:
        self._log.sent.append(("stimulus", text))
        raise DryRunStop(f"the stimulus reply to {text!r}")

    def close(self) -> None:
        self.closed = True


class DryChannelFactory:
    """Opens nothing: channels that record what the case sends (``--dry-run``)."""

    def __init__(self, log: DryLog) -> None:
        self.log = log

    def open_control(
        self, recorder: Recorder, guard: MotionGuard, timeout: float, read_banner: bool = True
    ) -> ControlChannel:
        return cast("ControlChannel", DryControlChannel(self.log, guard))

    def open_monitor(self, recorder: Recorder, timeout: float) -> MonitoringChannel:
        return cast("MonitoringChannel", DryControlChannel(self.log, MotionGuard((), True), "monitor"))

    def open_stimulus(self, recorder: Recorder, timeout: float) -> StimulusChannel:
        return cast("StimulusChannel", DryStimulusChannel(self.log))
