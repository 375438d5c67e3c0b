"""A byte-rewriting TCP proxy between the suite and a robot endpoint (usually the bundled emulator).

The tests of a suite that must survive deviating endpoints need endpoints that deviate in one precise
way. Rather than one mutant emulator per deviation, this proxy sits between the suite and a conformant
endpoint and rewrites the wire: each robot→client NUL-terminated frame goes through a list of rules
(replace a code, drop a field, reorder, delay, duplicate, truncate the banner...), and each
client→robot command (split on NUL or LF) through the command rules (drop or rewrite a command).
Without rules it is byte-exact. It talks only to loopback by default.

In-process::

    with WireProxy("127.0.0.1", robot.control_port, robot.monitor_port,
                   rules=[ReplaceCode(2000, 2001), DropCommand("SyncCmdQueue")]) as proxy:
        proxy.control_port, proxy.monitor_port   # point the suite here

From the command line (for humans and for bench/hostile_endpoints.py)::

    python3 tests/wire/proxy.py --upstream-control 10000 --upstream-monitor 10001 \
        --listen-control 20000 --listen-monitor 20001 --rule "replace 2000 2001" --rule "delay 2 control"

Rule syntax of ``--rule`` (one rule per option, words separated by blanks; an optional last word
``control``, ``monitor`` or ``both`` chooses the port, default ``both``; ``N`` is a code)::

    replace OLD NEW [count=K] [when=REGEX]   ReplaceCode: frames [OLD] become [NEW] (first K only)
    drop N                                   DropCode: frames [N] are never delivered
    drop-field N INDEX                       DropField: remove comma-separated field INDEX of [N]
    add-field N VALUE                        AddField: append VALUE as one more field of [N]
    reorder FIRST SECOND                     ReorderPair: [FIRST] then [SECOND] arrive as SECOND, FIRST
    delay SECONDS [N]                        Delay: every frame (or every [N]) arrives SECONDS later
    duplicate N                              Duplicate: every [N] is delivered twice
    truncate-banner KEEP                     TruncateBanner: the [3000] body keeps KEEP bytes
    drop-banner                              DropBanner: the [3000] banner is never delivered
    rewrite N REGEX REPLACEMENT              RewriteBody: re.sub on the body of [N] ("*" = every code)
    drop-command NAME                        DropCommand: command NAME(...) is never forwarded
    delay-command SECONDS [NAME]             DelayCommand: commands (or NAME) reach the robot late
    reset-after SECONDS | reset-after-frames K   ResetAfter: reset everything, then refuse connections
    no-monitor                               do not listen on the monitoring port (refuse it)

Semantics shared by the rules: "first K" counters and ResetAfter's clock are proxy-wide (the first
accepted connection starts the clock); banner rules act on the first [3000] frame of each connection.
"""

from __future__ import annotations

import argparse
import contextlib
import re
import select
import selectors
import signal
import socket
import struct
import sys
import threading
import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field, replace
from typing import Literal, Self

Port = Literal["control", "monitor"]
PortSelector = Literal["control", "monitor", "both"]

_FRAME_RE = re.compile(rb"\A\[(\d+)\]\[(.*)\]\Z", re.DOTALL)
_COMMAND_NAME_RE = re.compile(rb"\A\s*([A-Za-z_][A-Za-z0-9_]*)")
# How long a select() may block: the bound on how late a stop, a flush deadline or a reset is noticed.
_TICK = 0.02
_JOIN_TIMEOUT = 2.0


@dataclass(frozen=True)
class WireFrame:
    """One robot→client frame without its NUL terminator, as the rules see it."""

    raw: bytes
    port: Port
    # Bodies are decoded as UTF-8 with surrogateescape: any byte string survives a decode/encode
    # round trip unchanged, and rules may still put any Unicode text in.
    #: Delivery delay (s) requested by Delay rules; order is kept, so it also delays later frames.
    delay: float = 0.0
    #: Reset the proxy once this frame has been delivered (ResetAfter(frames=...)).
    reset_after: bool = False

    @property
    def code(self) -> int | None:
        match = _FRAME_RE.match(self.raw)
        return int(match.group(1)) if match else None

    @property
    def body(self) -> str | None:
        match = _FRAME_RE.match(self.raw)
        return match.group(2).decode("utf-8", "surrogateescape") if match else None

    def with_message(self, code: int, body: str) -> WireFrame:
        return replace(self, raw=b"[%04d][%s]" % (code, body.encode("utf-8", "surrogateescape")))

    def with_body(self, body: str) -> WireFrame:
        code = self.code
        assert code is not None, "with_body on a frame that is not [code][body]"
        return self.with_message(code, body)


class Stream:
    """Per-connection, per-direction state handed to the rules (e.g. 'has the banner been seen')."""

    def __init__(self, port: Port) -> None:
        self.port = port
        self.state: dict[int, object] = {}

    def get(self, rule: object, default: object) -> object:
        return self.state.setdefault(id(rule), default)

    def put(self, rule: object, value: object) -> None:
        self.state[id(rule)] = value


@dataclass
class Rule:
    """Base of every rule: by default it forwards everything unchanged."""

    port: PortSelector = field(default="both", kw_only=True)

    def applies_to(self, port: Port) -> bool:
        return self.port == "both" or self.port == port

    def describe(self) -> str:
        raise NotImplementedError

    def _on(self) -> str:
        return "" if self.port == "both" else f" on the {self.port} port"

    # Robot → client.
    def on_frame(self, frame: WireFrame, stream: Stream) -> list[WireFrame]:
        return [frame]

    def flush_deadline(self, stream: Stream) -> float | None:
        """When held-back frames must go out even if no further frame comes (monotonic time)."""
        return None

    def flush(self, stream: Stream, now: float, final: bool) -> list[WireFrame]:
        """Frames held back whose deadline has passed (all of them when ``final``)."""
        return []

    # Client → robot.
    def on_command(self, command: bytes, stream: Stream) -> list[bytes]:
        return [command]

    @property
    def has_command_side(self) -> bool:
        return False

    # Proxy-wide.
    def reset_due(self, first_connection: float | None, now: float) -> bool:
        return False


class _Counter:
    """A proxy-wide "first K" counter, shared by every connection (hence the lock)."""

    def __init__(self, limit: int | None) -> None:
        self.limit = limit
        self.used = 0
        self.lock = threading.Lock()

    def take(self) -> bool:
        with self.lock:
            if self.limit is not None and self.used >= self.limit:
                return False
            self.used += 1
            return True


@dataclass
class ReplaceCode(Rule):
    """Frames [old] are delivered as [new] (body kept); optionally only when the body matches."""

    old: int
    new: int
    when_body: str | None = None
    count: int | None = None
    _counter: _Counter = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        self._counter = _Counter(self.count)

    def describe(self) -> str:
        when = f" when the body matches /{self.when_body}/" if self.when_body else ""
        first = "" if self.count is None else f" (the first {self.count} only)"
        return f"replace code [{self.old}] with [{self.new}]{when}{first}{self._on()}"

    def on_frame(self, frame: WireFrame, stream: Stream) -> list[WireFrame]:
        body = frame.body
        if frame.code != self.old or body is None:
            return [frame]
        if self.when_body is not None and not re.search(self.when_body, body):
            return [frame]
        if not self._counter.take():
            return [frame]
        return [frame.with_message(self.new, body)]


@dataclass
class DropCode(Rule):
    """Frames [code] are never delivered."""

    code: int

    def describe(self) -> str:
        return f"drop every [{self.code}] frame{self._on()}"

    def on_frame(self, frame: WireFrame, stream: Stream) -> list[WireFrame]:
        return [] if frame.code == self.code else [frame]


@dataclass
class DropField(Rule):
    """The comma-separated field ``index`` of [code] bodies is removed (nothing if it has fewer)."""

    code: int
    index: int

    def describe(self) -> str:
        return f"drop field {self.index} of [{self.code}]{self._on()}"

    def on_frame(self, frame: WireFrame, stream: Stream) -> list[WireFrame]:
        body = frame.body
        if frame.code != self.code or body is None:
            return [frame]
        fields = body.split(",")
        if -len(fields) <= self.index < len(fields):
            del fields[self.index]
        return [frame.with_body(",".join(fields))]


@dataclass
class AddField(Rule):
    """``value`` is appended to [code] bodies as one more comma-separated field."""

    code: int
    value: str

    def describe(self) -> str:
        return f"append field {self.value!r} to [{self.code}]{self._on()}"

    def on_frame(self, frame: WireFrame, stream: Stream) -> list[WireFrame]:
        body = frame.body
        if frame.code != self.code or body is None:
            return [frame]
        return [frame.with_body(f"{body},{self.value}" if body else self.value)]


@dataclass
class ReorderPair(Rule):
    """[first] immediately followed by [second] arrive swapped.

    [first] is held back until the next frame decides; if none comes within ``flush_after`` seconds it
    is delivered as is (so a lone [first] is late by at most that, never lost).
    """

    first_code: int
    second_code: int
    flush_after: float = 0.2

    def describe(self) -> str:
        return (
            f"swap [{self.first_code}] and a directly following [{self.second_code}]"
            f" (hold [{self.first_code}] at most {self.flush_after} s){self._on()}"
        )

    def _held(self, stream: Stream) -> tuple[WireFrame, float] | None:
        return stream.get(self, None)  # type: ignore[return-value]

    def on_frame(self, frame: WireFrame, stream: Stream) -> list[WireFrame]:
        held = self._held(stream)
        out: list[WireFrame] = []
        if held is not None:
            stream.put(self, None)
            if frame.code == self.second_code:
                return [frame, held[0]]
            out.append(held[0])
        if frame.code == self.first_code:
            stream.put(self, (frame, time.monotonic() + self.flush_after))
            return out
        return [*out, frame]

    def flush_deadline(self, stream: Stream) -> float | None:
        held = self._held(stream)
        return held[1] if held else None

    def flush(self, stream: Stream, now: float, final: bool) -> list[WireFrame]:
        held = self._held(stream)
        if held is None or (not final and now < held[1]):
            return []
        stream.put(self, None)
        return [held[0]]


@dataclass
class Delay(Rule):
    """Every frame (or every [code]) is delivered ``seconds`` later; order is kept, so frames after a
    delayed one wait for it. ``skip_banner`` leaves the first [3000] of each connection on time."""

    seconds: float
    code: int | None = None
    skip_banner: bool = False

    def describe(self) -> str:
        what = "every frame" if self.code is None else f"every [{self.code}]"
        banner = " except the banner" if self.skip_banner else ""
        return f"delay {what}{banner} by {self.seconds} s{self._on()}"

    def on_frame(self, frame: WireFrame, stream: Stream) -> list[WireFrame]:
        if self.code is not None and frame.code != self.code:
            return [frame]
        if self.skip_banner and frame.code == 3000 and not stream.get(self, False):
            stream.put(self, True)
            return [frame]
        return [replace(frame, delay=max(frame.delay, self.seconds))]


@dataclass
class Duplicate(Rule):
    """Every [code] is delivered twice in a row."""

    code: int

    def describe(self) -> str:
        return f"deliver every [{self.code}] twice{self._on()}"

    def on_frame(self, frame: WireFrame, stream: Stream) -> list[WireFrame]:
        return [frame, frame] if frame.code == self.code else [frame]


class _BannerRule(Rule):
    """Acts on the first [3000] frame of each connection only."""

    def _is_banner(self, frame: WireFrame, stream: Stream) -> bool:
        if frame.code != 3000 or stream.get(self, False):
            return False
        stream.put(self, True)
        return True


@dataclass
class TruncateBanner(_BannerRule):
    """The banner's body keeps its first ``keep_bytes`` bytes; with ``keep_framing=False`` the whole
    frame is cut to ``keep_bytes`` bytes instead (no closing bracket: a malformed frame)."""

    keep_bytes: int
    keep_framing: bool = True

    def describe(self) -> str:
        what = "body" if self.keep_framing else "frame"
        return f"truncate the banner {what} to {self.keep_bytes} bytes{self._on()}"

    def on_frame(self, frame: WireFrame, stream: Stream) -> list[WireFrame]:
        if not self._is_banner(frame, stream):
            return [frame]
        if not self.keep_framing:
            return [replace(frame, raw=frame.raw[: self.keep_bytes])]
        raw = (frame.body or "").encode("utf-8", "surrogateescape")[: self.keep_bytes]
        return [frame.with_body(raw.decode("utf-8", "surrogateescape"))]


@dataclass
class DropBanner(_BannerRule):
    """The banner (first [3000] of each connection) is never delivered."""

    def describe(self) -> str:
        return f"drop the [3000] banner{self._on()}"

    def on_frame(self, frame: WireFrame, stream: Stream) -> list[WireFrame]:
        return [] if self._is_banner(frame, stream) else [frame]


@dataclass
class RewriteBody(Rule):
    """The body of [code] (every code when None) is rewritten by ``func``, or by ``re.sub(pattern,
    repl)``. Frames that are not [code][body] are left alone."""

    code: int | None
    func: Callable[[int, str], str] | None = None
    pattern: str | None = None
    repl: str = ""
    label: str | None = None

    def describe(self) -> str:
        what = "every body" if self.code is None else f"the body of [{self.code}]"
        how = self.label or (f"s/{self.pattern}/{self.repl}/" if self.pattern is not None else "a function")
        return f"rewrite {what} with {how}{self._on()}"

    def on_frame(self, frame: WireFrame, stream: Stream) -> list[WireFrame]:
        code, body = frame.code, frame.body
        if code is None or body is None or (self.code is not None and code != self.code):
            return [frame]
        if self.func is not None:
            body = self.func(code, body)
        if self.pattern is not None:
            body = re.sub(self.pattern, self.repl, body)
        return [frame.with_body(body)]


def command_name(command: bytes) -> str | None:
    """The name of a text command (``SyncCmdQueue`` of ``SyncCmdQueue(7)``), None when there is none."""
    match = _COMMAND_NAME_RE.match(command)
    return match.group(1).decode("ascii") if match else None


@dataclass
class DropCommand(Rule):
    """Command ``name`` (case-insensitive, like the robot) is never forwarded to the robot."""

    name: str

    def describe(self) -> str:
        return f"never forward the command {self.name}{self._on()}"

    @property
    def has_command_side(self) -> bool:
        return True

    def on_command(self, command: bytes, stream: Stream) -> list[bytes]:
        name = command_name(command)
        return [] if name is not None and name.lower() == self.name.lower() else [command]


@dataclass
class RewriteCommand(Rule):
    """Command ``name`` is forwarded as ``func(command text)`` instead."""

    name: str
    func: Callable[[str], str]

    def describe(self) -> str:
        return f"rewrite the command {self.name} before forwarding it{self._on()}"

    @property
    def has_command_side(self) -> bool:
        return True

    def on_command(self, command: bytes, stream: Stream) -> list[bytes]:
        name = command_name(command)
        if name is None or name.lower() != self.name.lower():
            return [command]
        return [self.func(command.decode("latin-1")).encode("latin-1")]


@dataclass
class DelayCommand(Rule):
    """Every command (or command ``name``) reaches the robot ``seconds`` late; later commands wait
    behind it (order kept). Shows races between the control port and another path to the robot,
    e.g. a stimulus sent straight to the emulator after a command still in flight."""

    seconds: float
    name: str | None = None

    def describe(self) -> str:
        what = "every command" if self.name is None else f"the command {self.name}"
        return f"forward {what} {self.seconds} s late{self._on()}"

    @property
    def has_command_side(self) -> bool:
        return True

    def on_command(self, command: bytes, stream: Stream) -> list[bytes]:
        name = command_name(command)
        if self.name is None or (name is not None and name.lower() == self.name.lower()):
            # Blocking this session's client→robot reader is what keeps the later commands behind it.
            time.sleep(self.seconds)
        return [command]


@dataclass
class ResetAfter(Rule):
    """ "Dead halfway": after ``seconds`` (counted from the first accepted connection) or after
    ``frames`` robot→client frames have been delivered, every connection is reset (SO_LINGER 0 then
    close: the peer sees ECONNRESET) and the listeners are closed, so new connections are refused."""

    seconds: float | None = None
    frames: int | None = None
    _counter: _Counter = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        if (self.seconds is None) == (self.frames is None):
            raise ValueError("ResetAfter takes exactly one of seconds= or frames=")
        self._counter = _Counter(self.frames)

    def describe(self) -> str:
        when = f"{self.seconds} s after the first connection" if self.seconds is not None else None
        when = when or f"after {self.frames} delivered frames"
        return f"reset every connection {when}, then refuse new ones"

    def on_frame(self, frame: WireFrame, stream: Stream) -> list[WireFrame]:
        if self.frames is None:
            return [frame]
        self._counter.take()
        if self._counter.used == self.frames:
            return [replace(frame, reset_after=True)]
        return [frame]

    def reset_due(self, first_connection: float | None, now: float) -> bool:
        if self.seconds is None or first_connection is None:
            return False
        return now - first_connection >= self.seconds


def _apply(
    rules: Sequence[Rule], frames: Iterable[WireFrame], stream: Stream, start: int = 0
) -> list[WireFrame]:
    """Run frames through rules[start:], in order; each rule maps one frame to zero or more."""
    current = list(frames)
    for rule in rules[start:]:
        if not rule.applies_to(stream.port):
            continue
        current = [out for frame in current for out in rule.on_frame(frame, stream)]
    return current


def _reset(sock: socket.socket) -> None:
    """Close so that the peer gets a RST (ECONNRESET), not an orderly FIN."""
    with contextlib.suppress(OSError):
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_LINGER, struct.pack("ii", 1, 0))
    with contextlib.suppress(OSError):
        sock.close()


class _Session:
    """One client connection and its upstream connection: three threads (robot→rules, →client writer,
    client→robot), so a Delay never blocks reading and commands flow while replies wait."""

    def __init__(self, proxy: WireProxy, port: Port, client: socket.socket, upstream: socket.socket) -> None:
        self.proxy = proxy
        self.port = port
        self.client = client
        self.upstream = upstream
        self.rules = [rule for rule in proxy.rules if rule.applies_to(port)]
        self.command_rules = [rule for rule in self.rules if rule.has_command_side]
        self.down = Stream(port)
        self.up = Stream(port)
        self.closed = threading.Event()
        self._cond = threading.Condition()
        self._queue: list[tuple[float, bytes, bool]] = []  # (due, bytes, reset after sending)
        self._last_due = 0.0
        self._down_eof = False
        self.threads = [
            threading.Thread(target=self._guard(self._read_robot), name=f"proxy-{port}-robot", daemon=True),
            threading.Thread(target=self._guard(self._write_client), name=f"proxy-{port}-write", daemon=True),
            threading.Thread(target=self._guard(self._read_client), name=f"proxy-{port}-client", daemon=True),
        ]
        self._done = 0
        self._done_lock = threading.Lock()

    def start(self) -> None:
        for thread in self.threads:
            thread.start()

    def _guard(self, target: Callable[[], None]) -> Callable[[], None]:
        # A peer that resets or a proxy that stops makes socket calls fail: that ends the session quietly
        # (printing tracebacks from a test helper would bury the real failure).
        def run() -> None:
            try:
                target()
            except (OSError, ValueError):
                self.abort()
            finally:
                with self._done_lock:
                    self._done += 1
                    last = self._done == len(self.threads)
                if last:
                    self.close()

        return run

    def stopping(self) -> bool:
        return self.closed.is_set() or self.proxy._stop.is_set()

    # Robot → client: split into frames, apply the rules, queue with due times.
    def _read_robot(self) -> None:
        pending = b""
        while not self.stopping():
            deadlines = [d for rule in self.rules if (d := rule.flush_deadline(self.down)) is not None]
            timeout = _TICK if not deadlines else max(0.0, min(min(deadlines) - time.monotonic(), _TICK))
            readable = _wait_readable(self.upstream, timeout)
            self._flush(final=False)
            if not readable:
                continue
            data = self.upstream.recv(65536)
            if not data:
                break
            if not self.rules:
                # Transparent: forward as received, so even an unterminated frame arrives at once.
                self._enqueue_raw(data, 0.0, False)
                continue
            pending += data
            *complete, pending = pending.split(b"\0")
            if complete:
                frames = [WireFrame(raw, self.port) for raw in complete]
                self._enqueue(_apply(self.rules, frames, self.down))
        self._flush(final=True)
        if pending and not self.stopping():
            # An unterminated tail is forwarded as is: a transparent proxy must be byte-exact.
            self._enqueue_raw(pending, 0.0, False)
        with self._cond:
            self._down_eof = True
            self._cond.notify_all()

    def _flush(self, final: bool) -> None:
        now = time.monotonic()
        for index, rule in enumerate(self.rules):
            released = rule.flush(self.down, now, final)
            if released:
                self._enqueue(_apply(self.rules, released, self.down, start=index + 1))

    def _enqueue(self, frames: list[WireFrame]) -> None:
        for frame in frames:
            self._enqueue_raw(frame.raw + b"\0", frame.delay, frame.reset_after)

    def _enqueue_raw(self, data: bytes, delay: float, reset_after: bool) -> None:
        with self._cond:
            # Never earlier than the previous frame: delays keep the order.
            due = max(time.monotonic() + delay, self._last_due)
            self._last_due = due
            self._queue.append((due, data, reset_after))
            self._cond.notify_all()

    def _write_client(self) -> None:
        while True:
            with self._cond:
                while not self._queue and not self._down_eof and not self.stopping():
                    self._cond.wait(_TICK)
                if self.stopping():
                    return
                if not self._queue:
                    break  # robot side ended and everything was delivered
                due, data, reset_after = self._queue[0]
                wait = due - time.monotonic()
                if wait > 0:
                    self._cond.wait(min(wait, _TICK))
                    continue
                self._queue.pop(0)
            self.client.sendall(data)
            if reset_after:
                self.proxy.die()
                return
        with contextlib.suppress(OSError):
            self.client.shutdown(socket.SHUT_WR)

    # Client → robot: raw when no command rule applies (byte-exact, no latency), else per command.
    def _read_client(self) -> None:
        pending = b""
        while not self.stopping():
            if not _wait_readable(self.client, _TICK):
                continue
            data = self.client.recv(65536)
            if not data:
                break
            if not self.command_rules:
                self.upstream.sendall(data)
                continue
            pending += data
            for command, terminator in _split_commands(pending):
                if terminator is None:
                    pending = command
                    break
                # One command at a time: a rule that holds one back must not hold back those before it.
                out = b"".join(rewritten + terminator for rewritten in self._apply_commands(command))
                if out:
                    self.upstream.sendall(out)
            else:
                pending = b""
        if pending and not self.stopping():
            self.upstream.sendall(pending)
        with contextlib.suppress(OSError):
            self.upstream.shutdown(socket.SHUT_WR)

    def _apply_commands(self, command: bytes) -> list[bytes]:
        current = [command]
        for rule in self.command_rules:
            current = [out for cmd in current for out in rule.on_command(cmd, self.up)]
        return current

    def abort(self) -> None:
        """Reset both sides (peer sees ECONNRESET) and wake every thread."""
        self.closed.set()
        _reset(self.client)
        _reset(self.upstream)
        with self._cond:
            self._cond.notify_all()

    def close(self) -> None:
        self.closed.set()
        for sock in (self.client, self.upstream):
            with contextlib.suppress(OSError):
                sock.close()
        with self._cond:
            self._cond.notify_all()
        self.proxy._forget(self)


def _split_commands(data: bytes) -> list[tuple[bytes, bytes | None]]:
    """Split on NUL, LF or CRLF; the last element has terminator None when unterminated."""
    out: list[tuple[bytes, bytes | None]] = []
    start = 0
    for match in re.finditer(rb"\r\n|\n|\0", data):
        out.append((data[start : match.start()], match.group()))
        start = match.end()
    if start < len(data):
        out.append((data[start:], None))
    return out


def _wait_readable(sock: socket.socket, timeout: float) -> bool:
    poller = select.poll()
    poller.register(sock, select.POLLIN | select.POLLPRI)
    # POLLHUP/POLLERR count as readable: the next recv() reports the EOF or the error.
    return bool(poller.poll(timeout * 1000))


def free_port(host: str = "127.0.0.1") -> int:
    """A port nobody listens on (bound then released): connecting to it is refused."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as sock:
        sock.bind((host, 0))
        port: int = sock.getsockname()[1]
        return port


class WireProxy:
    """The proxy: one listener per port (monitoring optional), one session per accepted connection."""

    def __init__(
        self,
        upstream_host: str,
        control_port: int,
        monitor_port: int,
        rules: Sequence[Rule] = (),
        monitor_listen: bool = True,
        listen_host: str = "127.0.0.1",
        listen_control: int = 0,
        listen_monitor: int = 0,
    ) -> None:
        self.upstream_host = upstream_host
        self.upstream_ports: dict[Port, int] = {"control": control_port, "monitor": monitor_port}
        self.rules = list(rules)
        self.monitor_listen = monitor_listen
        self.listen_host = listen_host
        self._listen_ports: dict[Port, int] = {"control": listen_control, "monitor": listen_monitor}
        self._listeners: dict[Port, socket.socket] = {}
        self._sessions: set[_Session] = set()
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._dead = threading.Event()
        self._first_connection: float | None = None
        self._thread: threading.Thread | None = None
        self.control_port = 0
        self.monitor_port = 0
        #: Every accepted connection, as (port, monotonic time): lets a test see that a connection came.
        self.accepted: list[tuple[Port, float]] = []

    def describe(self) -> str:
        lines = [rule.describe() for rule in self.rules]
        if not self.monitor_listen:
            lines.append("refuse every connection to the monitoring port")
        return "; ".join(lines) or "transparent"

    @property
    def dead(self) -> bool:
        """True once a ResetAfter rule fired: every connection was reset and new ones are refused."""
        return self._dead.is_set()

    def start(self) -> Self:
        for port in ("control", "monitor"):
            if port == "monitor" and not self.monitor_listen:
                self.monitor_port = self._listen_ports["monitor"] or free_port(self.listen_host)
                continue
            listener = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
            listener.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
            listener.bind((self.listen_host, self._listen_ports[port]))
            listener.listen(16)
            listener.setblocking(False)
            self._listeners[port] = listener
            setattr(self, f"{port}_port", listener.getsockname()[1])
        self._thread = threading.Thread(target=self._accept_loop, name="proxy-accept", daemon=True)
        self._thread.start()
        return self

    def __enter__(self) -> Self:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.stop()

    def _accept_loop(self) -> None:
        with selectors.DefaultSelector() as selector:
            for port, listener in self._listeners.items():
                selector.register(listener, selectors.EVENT_READ, port)
            while not self._stop.is_set() and not self._dead.is_set():
                for key, _ in selector.select(_TICK):
                    self._accept(key.fileobj, key.data)  # type: ignore[arg-type]
                now = time.monotonic()
                if any(rule.reset_due(self._first_connection, now) for rule in self.rules):
                    self.die()

    def _accept(self, listener: socket.socket, port: Port) -> None:
        try:
            client, _ = listener.accept()
        except OSError:
            return
        client.setblocking(True)
        self.accepted.append((port, time.monotonic()))
        if self._first_connection is None:
            self._first_connection = time.monotonic()
        try:
            upstream = socket.create_connection((self.upstream_host, self.upstream_ports[port]), timeout=5.0)
        except OSError:
            # An upstream that refuses is shown to the client as a reset, the nearest thing on the wire.
            _reset(client)
            return
        upstream.settimeout(None)
        for sock in (client, upstream):
            with contextlib.suppress(OSError):
                sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        session = _Session(self, port, client, upstream)
        with self._lock:
            if self._stop.is_set() or self._dead.is_set():
                _reset(client)
                _reset(upstream)
                return
            self._sessions.add(session)
        session.start()

    def _forget(self, session: _Session) -> None:
        with self._lock:
            self._sessions.discard(session)

    def _close_listeners(self) -> None:
        for listener in self._listeners.values():
            with contextlib.suppress(OSError):
                listener.close()

    def die(self) -> None:
        """Reset every connection and refuse new ones (ResetAfter's "dead halfway")."""
        if self._dead.is_set():
            return
        self._dead.set()
        # Closing a listener makes the kernel refuse (RST) every later connect to its port.
        self._close_listeners()
        with self._lock:
            sessions = list(self._sessions)
        for session in sessions:
            session.abort()

    def stop(self) -> None:
        self._stop.set()
        if self._thread is not None and self._thread is not threading.current_thread():
            self._thread.join(_JOIN_TIMEOUT)
        self._close_listeners()
        with self._lock:
            sessions = list(self._sessions)
        for session in sessions:
            session.closed.set()
            for sock in (session.client, session.upstream):
                with contextlib.suppress(OSError):
                    sock.shutdown(socket.SHUT_RDWR)
        for session in sessions:
            for thread in session.threads:
                if thread is not threading.current_thread():
                    thread.join(_JOIN_TIMEOUT)
            session.close()


# ---------------------------------------------------------------------------------------------------
# Command line


_PORT_WORDS = ("control", "monitor", "both")


def parse_rule(text: str) -> Rule | None:
    """One ``--rule`` (syntax in the module docstring); None for ``no-monitor``. ValueError if wrong."""
    words = text.split()
    if not words:
        raise ValueError("empty rule")
    port: PortSelector = "both"
    if len(words) > 1 and words[-1] in _PORT_WORDS:
        port = words.pop()  # type: ignore[assignment]
    kind, args = words[0], words[1:]
    options = dict(arg.split("=", 1) for arg in args if "=" in arg)
    plain = [arg for arg in args if "=" not in arg]
    try:
        if kind == "replace":
            count = int(options["count"]) if "count" in options else None
            when = options.get("when")
            return ReplaceCode(int(plain[0]), int(plain[1]), when_body=when, count=count, port=port)
        if kind == "drop":
            return DropCode(int(plain[0]), port=port)
        if kind == "drop-field":
            return DropField(int(plain[0]), int(plain[1]), port=port)
        if kind == "add-field":
            return AddField(int(plain[0]), plain[1], port=port)
        if kind == "reorder":
            return ReorderPair(int(plain[0]), int(plain[1]), port=port)
        if kind == "delay":
            return Delay(float(plain[0]), int(plain[1]) if len(plain) > 1 else None, port=port)
        if kind == "duplicate":
            return Duplicate(int(plain[0]), port=port)
        if kind == "truncate-banner":
            return TruncateBanner(int(plain[0]), port=port)
        if kind == "drop-banner":
            return DropBanner(port=port)
        if kind == "rewrite":
            code = None if plain[0] == "*" else int(plain[0])
            return RewriteBody(code, pattern=plain[1], repl=plain[2] if len(plain) > 2 else "", port=port)
        if kind == "drop-command":
            return DropCommand(plain[0], port=port)
        if kind == "delay-command":
            return DelayCommand(float(plain[0]), plain[1] if len(plain) > 1 else None, port=port)
        if kind == "reset-after":
            return ResetAfter(seconds=float(plain[0]))
        if kind == "reset-after-frames":
            return ResetAfter(frames=int(plain[0]))
        if kind == "no-monitor":
            return None
    except (IndexError, KeyError) as exc:
        raise ValueError(f"rule {text!r}: missing argument") from exc
    raise ValueError(f"unknown rule kind {kind!r}")


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0] if __doc__ else None)
    parser.add_argument("--upstream-host", default="127.0.0.1")
    parser.add_argument("--upstream-control", type=int, default=10000)
    parser.add_argument("--upstream-monitor", type=int, default=10001)
    parser.add_argument("--listen-host", default="127.0.0.1")
    parser.add_argument("--listen-control", type=int, default=20000)
    parser.add_argument("--listen-monitor", type=int, default=20001)
    parser.add_argument("--rule", action="append", default=[], help="a rule (see the module docstring)")
    args = parser.parse_args(argv)
    rules: list[Rule] = []
    monitor_listen = True
    for text in args.rule:
        try:
            rule = parse_rule(text)
        except ValueError as exc:
            print(f"proxy: {exc}", file=sys.stderr)
            return 2
        if rule is None:
            monitor_listen = False
        else:
            rules.append(rule)
    proxy = WireProxy(
        args.upstream_host,
        args.upstream_control,
        args.upstream_monitor,
        rules=rules,
        monitor_listen=monitor_listen,
        listen_host=args.listen_host,
        listen_control=args.listen_control,
        listen_monitor=args.listen_monitor,
    )
    stop = threading.Event()
    # SIGTERM (the benchmark's way to end it) and Ctrl-C both stop cleanly.
    signal.signal(signal.SIGTERM, lambda *_: stop.set())
    try:
        proxy.start()
    except OSError as exc:
        print(f"proxy: cannot listen: {exc}", file=sys.stderr)
        return 2
    print(
        f"proxy: control {proxy.listen_host}:{proxy.control_port}"
        f" monitor {proxy.listen_host}:{proxy.monitor_port}"
        f" -> {args.upstream_host}:{args.upstream_control}/{args.upstream_monitor}: {proxy.describe()}",
        flush=True,
    )
    try:
        while not stop.wait(0.2):
            pass
    except KeyboardInterrupt:
        pass
    finally:
        proxy.stop()
    return 0


if __name__ == "__main__":
    sys.exit(main())
