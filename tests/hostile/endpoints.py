"""Hostile robot endpoints: the deviating and broken peers a conformance run must survive.

Each endpoint is a context manager that serves on free 127.0.0.1 ports in background threads and
gives ``.host``, ``.control_port``, ``.monitor_port`` and ``.stimulus_port`` (always None: none of
them drives safety signals). Everything is bounded: floods stop after a total byte budget and are
rate-limited, and every thread ends when the context exits.

Two families: scripted servers that are not robots at all (``silent``, ``banner_then_close``,
``random_bytes``, ``flood_without_terminators``, ``never_answers``, ``random_codes``), and a bundled
emulator behind a :class:`~wire.proxy.WireProxy` that breaks one thing (``hostile_texts``,
``slow_replies``, ``reset_mid_run``, ``monitor_refuses``). ``HOSTILE_ENDPOINTS`` maps each kind to
its factory and ``HOSTILE_DESCRIPTIONS`` to one line saying what it does.
"""

from __future__ import annotations

import contextlib
import random
import re
import select
import socket
import threading
import time
from collections.abc import Callable
from contextlib import AbstractContextManager
from typing import ClassVar, Protocol, Self

from wire.proxy import Delay, ResetAfter, RewriteBody, Rule, WireProxy

from conformance.emulator import EmulatorConfig, EmulatorThread
from conformance.spec import CodeSpec, load_specs

HOST = "127.0.0.1"
BANNER = b"[3000][Connected to MCS500 R1 v11.1.4]\0"
# How long a poll may block: the bound on how late a stop or a due burst is noticed.
_TICK = 0.02
_JOIN_TIMEOUT = 2.0
#: Text injected by hostile_texts: markup for HTML reports, escapes for terminals (colour, window title).
HOSTILE_TEXT = "<script>alert(1)</script>\x1b[31m\x1b]0;pwned\x07"


class HostileEndpoint(Protocol):
    """What every hostile endpoint gives once entered."""

    host: str
    control_port: int
    monitor_port: int
    stimulus_port: int | None

    def __enter__(self) -> Self: ...

    def __exit__(self, *exc: object) -> None: ...


class _Budget:
    """Total bytes an endpoint may still flood, shared by all its connections (hence the lock)."""

    def __init__(self, total: int) -> None:
        self.left = total
        self.lock = threading.Lock()

    def take(self, wanted: int) -> int:
        with self.lock:
            granted = max(0, min(wanted, self.left))
            self.left -= granted
            return granted


class ScriptedEndpoint:
    """A fake robot on two loopback ports; subclasses say what to send on connect, per command and per
    flood burst. One thread per connection, all polling with a short tick so that stop is prompt."""

    #: Close each connection once its greeting has been sent.
    close_after_greeting: ClassVar[bool] = False

    def __init__(self, seed: int = 0) -> None:
        self.host = HOST
        self.seed = seed
        self.stimulus_port: int | None = None
        self.control_port = 0
        self.monitor_port = 0
        self._stop = threading.Event()
        self._listeners: dict[str, socket.socket] = {}
        self._threads: list[threading.Thread] = []
        self._lock = threading.Lock()
        self._connections = 0
        #: Every command received on the control port, in order (lets a test see what the client sent).
        self.commands: list[bytes] = []

    # What subclasses override.
    def greeting(self, port: str) -> bytes:
        return b""

    def answer(self, command: bytes, port: str, rng: random.Random) -> bytes:
        return b""

    def burst(self, port: str, rng: random.Random, now: float) -> bytes:
        """Unsolicited bytes due now (floods); b"" when nothing is due."""
        return b""

    # Serving.
    def __enter__(self) -> Self:
        for port in ("control", "monitor"):
            listener = socket.create_server((self.host, 0))
            listener.setblocking(False)
            self._listeners[port] = listener
            setattr(self, f"{port}_port", listener.getsockname()[1])
        self._spawn(self._accept_loop, "hostile-accept")
        return self

    def __exit__(self, *exc: object) -> None:
        self._stop.set()
        for thread in list(self._threads):
            thread.join(_JOIN_TIMEOUT)
        for listener in self._listeners.values():
            listener.close()

    def _spawn(self, target: Callable[..., None], name: str, *args: object) -> None:
        thread = threading.Thread(target=target, args=args, name=name, daemon=True)
        with self._lock:
            self._threads.append(thread)
        thread.start()

    def _accept_loop(self) -> None:
        poller = select.poll()
        ports = {listener.fileno(): port for port, listener in self._listeners.items()}
        for listener in self._listeners.values():
            poller.register(listener, select.POLLIN)
        while not self._stop.is_set():
            for fd, _ in poller.poll(_TICK * 1000):
                port = ports[fd]
                try:
                    conn, _ = self._listeners[port].accept()
                except OSError:
                    continue
                with self._lock:
                    self._connections += 1
                    index = self._connections
                self._spawn(self._serve, f"hostile-{port}", conn, port, index)

    def _serve(self, conn: socket.socket, port: str, index: int) -> None:
        # Seeded per connection (endpoint seed, port, order of arrival): the same run gets the same bytes.
        rng = random.Random(f"{self.seed}/{port}/{index}")
        out = bytearray(self.greeting(port))
        pending = b""
        conn.setblocking(False)
        poller = select.poll()
        try:
            while not self._stop.is_set():
                out += self.burst(port, rng, time.monotonic())
                if self.close_after_greeting and not out:
                    break
                poller.register(conn, select.POLLIN | (select.POLLOUT if out else 0))
                events = poller.poll(_TICK * 1000)
                poller.unregister(conn)
                for _, event in events:
                    if event & (select.POLLIN | select.POLLHUP | select.POLLERR):
                        data = conn.recv(65536)
                        if not data:
                            return
                        pending += data
                        *commands, pending = re.split(rb"\r?\n|\0", pending)
                        for command in commands:
                            if port == "control":
                                self.commands.append(command)
                            out += self.answer(command, port, rng)
                    if out and event & select.POLLOUT:
                        sent = conn.send(out)
                        del out[:sent]
        except OSError:
            # The client went away (reset, closed): that ends this connection, nothing to report.
            return
        finally:
            conn.close()


class Silent(ScriptedEndpoint):
    """Accepts TCP on both ports and never sends a byte (reads and discards)."""


class BannerThenClose(ScriptedEndpoint):
    """Sends the [3000] banner on each connection, then closes it."""

    close_after_greeting = True

    def greeting(self, port: str) -> bytes:
        return BANNER


class _Flood(ScriptedEndpoint):
    """Unsolicited bursts, rate-limited and bounded in total bytes across all connections."""

    def __init__(
        self, seed: int = 0, total_bytes: int = 4 * 1024 * 1024, bytes_per_second: int = 512 * 1024
    ) -> None:
        super().__init__(seed)
        self.total_bytes = total_bytes
        self.bytes_per_second = bytes_per_second
        self._budget = _Budget(total_bytes)
        self._next_burst: dict[int, float] = {}

    @property
    def bytes_left(self) -> int:
        return self._budget.left

    def _burst_size(self, rng: random.Random, now: float) -> int:
        # One burst per 50 ms per connection at most: bursty, and never a spinning core.
        key = threading.get_ident()
        if now < self._next_burst.get(key, 0.0):
            return 0
        self._next_burst[key] = now + 0.05
        return self._budget.take(rng.randint(1, max(1, self.bytes_per_second // 10)))


class RandomBytes(_Flood):
    """Sends seeded random bytes, NULs included, in bursts (bounded, rate-limited); reads and discards."""

    def burst(self, port: str, rng: random.Random, now: float) -> bytes:
        return rng.randbytes(self._burst_size(rng, now))


class FloodWithoutTerminators(_Flood):
    """Sends a banner-like start and then bytes that never contain a NUL (bounded, rate-limited)."""

    def greeting(self, port: str) -> bytes:
        # Looks like the banner but never ends: a reader waiting for the NUL waits for ever.
        return BANNER[:-2]

    def burst(self, port: str, rng: random.Random, now: float) -> bytes:
        return rng.randbytes(self._burst_size(rng, now)).translate(_NO_NUL)


# Maps every byte value onto frame-like characters, none of them NUL.
_NO_NUL = bytes(b"[]0123456789,.ABCxyz "[i % 21] for i in range(256))


class NeverAnswers(ScriptedEndpoint):
    """Valid banner on both ports, then reads every command and answers nothing."""

    def greeting(self, port: str) -> bytes:
        return BANNER


def _field_value(kind: str, name: str, values: dict[str, tuple[int, ...]], rng: random.Random) -> str:
    if values.get(name):
        return str(rng.choice(values[name]))
    if kind == "int":
        return str(rng.randint(0, 1))
    if kind == "timestamp":
        return str(rng.randint(0, 2**31))
    if kind == "float":
        return f"{rng.uniform(-180, 180):.6f}"
    if kind == "json":
        return "{}"
    if kind == "conf":
        return str(rng.choice((-1, 1)))
    return "x"


def plausible_body(spec: CodeSpec, rng: random.Random) -> str:
    """A body of the documented shape for ``spec`` (its text, or fields of the right types), or empty."""
    payload = spec.payload
    if payload.text is not None:
        return str(payload.text)
    if not payload.fields:
        return ""
    repeats = rng.randint(max(payload.min_count, 1), 3) if payload.repeat else 1
    values = dict(payload.values)
    fields = [
        _field_value(kind, name, values, rng)
        for _ in range(repeats)
        for name, kind in zip(payload.fields, payload.types, strict=False)
    ]
    return ",".join(fields)


class RandomCodes(ScriptedEndpoint):
    """Valid banner on both ports; each command is answered with one random documented code (seeded),
    with a plausible body or an empty one."""

    def __init__(self, seed: int = 0) -> None:
        super().__init__(seed)
        codes = load_specs().codes
        self.codes: dict[int, CodeSpec] = {
            code: spec for code, spec in codes.items() if "mcs500" in spec.robots
        }
        self._sorted = sorted(self.codes)

    def greeting(self, port: str) -> bytes:
        return BANNER

    def answer(self, command: bytes, port: str, rng: random.Random) -> bytes:
        if not command.strip():
            return b""
        code = rng.choice(self._sorted)
        body = "" if rng.random() < 0.2 else plausible_body(self.codes[code], rng)
        return b"[%04d][%s]\0" % (code, body.encode("utf-8"))


class ProxiedEmulator:
    """A bundled emulator behind a WireProxy with the given rules (the emulator's stimulus port is not
    offered: these endpoints stand for a robot, not for a lab rig)."""

    def __init__(self, rules: list[Rule], monitor_listen: bool = True) -> None:
        self.host = HOST
        self.rules = rules
        self.monitor_listen = monitor_listen
        self.stimulus_port: int | None = None
        self.control_port = 0
        self.monitor_port = 0
        self.emulator: EmulatorThread | None = None
        self.proxy: WireProxy | None = None
        self._stack = contextlib.ExitStack()

    def __enter__(self) -> Self:
        with contextlib.ExitStack() as stack:
            config = EmulatorConfig(host=HOST, control_port=0, monitor_port=0, stimulus_port=0)
            self.emulator = stack.enter_context(EmulatorThread(config))
            proxy = WireProxy(
                HOST,
                self.emulator.control_port,
                self.emulator.monitor_port,
                rules=self.rules,
                monitor_listen=self.monitor_listen,
            )
            self.proxy = stack.enter_context(proxy)
            self.control_port, self.monitor_port = proxy.control_port, proxy.monitor_port
            self._stack = stack.pop_all()
        return self

    def __exit__(self, *exc: object) -> None:
        self._stack.close()


def _text_codes() -> frozenset[int]:
    return frozenset(code for code, spec in load_specs().codes.items() if spec.payload.is_text)


class HostileTexts(ProxiedEmulator):
    """The emulator, with every descriptive text in replies (error texts, the banner) carrying HTML
    markup and terminal escape sequences; codes and numeric bodies stay valid."""

    def __init__(self, injection: str = HOSTILE_TEXT) -> None:
        text_codes = _text_codes() | {3000}

        def inject(code: int, body: str) -> str:
            return f"{body}{injection}" if code in text_codes else body

        super().__init__(
            [RewriteBody(None, func=inject, label="HTML and terminal escapes appended to texts")]
        )


class SlowReplies(ProxiedEmulator):
    """The emulator, with every control-port frame after the banner delivered 2 s late (order kept)."""

    def __init__(self, seconds: float = 2.0) -> None:
        super().__init__([Delay(seconds, port="control", skip_banner=True)])


class ResetMidRun(ProxiedEmulator):
    """The emulator until N s after the first connection; then every connection is reset and new ones
    are refused ("dead halfway")."""

    def __init__(self, seconds: float = 5.0) -> None:
        super().__init__([ResetAfter(seconds=seconds)])


class MonitorRefuses(ProxiedEmulator):
    """The emulator on the control port; the monitoring port refuses every connection."""

    def __init__(self) -> None:
        super().__init__([], monitor_listen=False)


HOSTILE_ENDPOINTS: dict[str, Callable[[], AbstractContextManager[HostileEndpoint]]] = {
    "silent": Silent,
    "banner_then_close": BannerThenClose,
    "random_bytes": RandomBytes,
    "flood_without_terminators": FloodWithoutTerminators,
    "never_answers": NeverAnswers,
    "random_codes": RandomCodes,
    "hostile_texts": HostileTexts,
    "slow_replies": SlowReplies,
    "reset_mid_run": ResetMidRun,
    "monitor_refuses": MonitorRefuses,
}


def _first_line(doc: str | None) -> str:
    return " ".join((doc or "").split("\n\n")[0].split())


#: One line per kind, from the docstring of its class.
HOSTILE_DESCRIPTIONS: dict[str, str] = {
    kind: _first_line(factory.__doc__) for kind, factory in HOSTILE_ENDPOINTS.items()
}
