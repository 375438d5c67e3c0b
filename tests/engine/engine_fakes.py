"""Small stand-ins for the engine's tests: a TCP endpoint on 127.0.0.1, fake specs and fake cases."""

from __future__ import annotations

import re
import socket
import threading
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path
from types import SimpleNamespace
from typing import Any

from conformance.app import RunConfig
from conformance.checks._findings import Deviation, Note
from conformance.engine import Case, CaseContext, Profile

BANNER = b"[3000][Connected to MCS500 v11.1.4.]\x00"


@dataclass(frozen=True)
class FakeCommand:
    name: str
    category: str
    execution: str


def fake_specs() -> Any:
    commands = {
        spec.name: spec
        for spec in (
            FakeCommand("MoveJoints", "motion", "queued"),
            FakeCommand("SetJointVel", "motion", "queued"),
            FakeCommand("GripperOpen", "accessory", "queued"),
            FakeCommand("GetStatusRobot", "realtime", "instantaneous"),
            FakeCommand("SyncCmdQueue", "control", "instantaneous"),
            FakeCommand("ActivateRobot", "control", "instantaneous"),
        )
    }
    requirements = {
        rid: SimpleNamespace(id=rid)
        for rid in ("CMD-GetStatusRobot", "CMD-MoveJoints", "CODE-2007", "CODE-3000", "SEQ-ESTOP", "PROTO-X")
    }
    codes = {
        2007: SimpleNamespace(code=2007),
        3000: SimpleNamespace(code=3000),
        1001: SimpleNamespace(code=1001),
    }
    return SimpleNamespace(
        version="test-1",
        commands=commands,
        codes=codes,
        requirements=requirements,
        sequences={"SEQ-ESTOP": SimpleNamespace(id="SEQ-ESTOP")},
    )


class FakeEndpoint:
    """A tiny robot on 127.0.0.1: banner, then answers GetStatusRobot and SyncCmdQueue; records bytes.

    ``close_after_banner`` makes it a dying endpoint: it sends the banner and closes every connection.
    """

    def __init__(
        self, *, close_after_banner: bool = False, refuse_first: int = 0, ignores: Iterable[str] = ()
    ) -> None:
        self.close_after_banner = close_after_banner
        self.refuse_first = refuse_first  # this many connections get [3001] and are closed
        self.ignores = frozenset(ignores)  # commands it never answers (a deviating endpoint)
        #: Once set, the endpoint still accepts and reads but sends nothing at all (not alive).
        self.mute = threading.Event()
        self.listener = socket.create_server(("127.0.0.1", 0))
        self.port: int = self.listener.getsockname()[1]
        self.received = bytearray()
        self.accepted = 0
        self._lock = threading.Lock()
        self._threads: list[threading.Thread] = []
        self._sockets: list[socket.socket] = []
        self._running = True
        self._acceptor = threading.Thread(target=self._accept_loop, daemon=True)
        self._acceptor.start()

    def _accept_loop(self) -> None:
        while self._running:
            try:
                connection, _ = self.listener.accept()
            except OSError:
                return
            with self._lock:
                self.accepted += 1
                self._sockets.append(connection)
            thread = threading.Thread(target=self._serve, args=(connection,), daemon=True)
            thread.start()
            self._threads.append(thread)

    def _serve(self, connection: socket.socket) -> None:
        try:
            with self._lock:
                refuse = self.accepted <= self.refuse_first
            if refuse:
                connection.sendall(b"[3001][Another user is already connected, closing connection.]\x00")
                return
            if not self.mute.is_set():
                connection.sendall(BANNER)
            if self.close_after_banner:
                connection.shutdown(socket.SHUT_RDWR)
                connection.close()
                return
            buffer = b""
            while True:
                data = connection.recv(4096)
                if not data:
                    return
                with self._lock:
                    self.received += data
                buffer += data
                while b"\x00" in buffer:
                    frame, buffer = buffer.split(b"\x00", 1)
                    command = frame.decode("ascii", errors="replace")
                    if self.mute.is_set() or command.split("(", 1)[0].strip() in self.ignores:
                        continue
                    connection.sendall(self.reply(command))
        except OSError:
            return
        finally:
            connection.close()

    def reply(self, command: str) -> bytes:
        name = command.split("(", 1)[0].strip()
        if name == "GetStatusRobot":
            return b"[2007][1,1,0,0,0,1,1]\x00"
        if name == "SyncCmdQueue":
            match = re.search(r"\((\d+)\)", command)
            return f"[2097][{match.group(1) if match else 0}]\x00".encode()
        return f"[1001][Empty command or command unrecognized. - Command: '{command}']\x00".encode()

    def stop(self) -> None:
        self._running = False
        try:
            self.listener.shutdown(socket.SHUT_RDWR)  # wakes the accept() (Linux); close alone does not
        except OSError:
            pass
        self.listener.close()
        with self._lock:
            sockets = list(self._sockets)
        for connection in sockets:
            try:
                connection.shutdown(socket.SHUT_RDWR)
            except OSError:
                pass
            connection.close()

    def __enter__(self) -> FakeEndpoint:
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()


def free_port() -> int:
    """A port nothing listens on (bound, then released)."""
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port: int = probe.getsockname()[1]
    return port


def case(
    case_id: str,
    func: Callable[[CaseContext], None],
    *,
    needs: Iterable[str] = (),
    markers: Iterable[str] = ("command",),
    requirements: Iterable[str] | None = None,
    budget_s: float = 10.0,
    title: str | None = None,
) -> Case:
    return Case(
        id=case_id,
        title=title or f"fake case {case_id}",
        requirements=tuple(requirements) if requirements is not None else (case_id,),
        section="3.1.1",
        markers=frozenset(markers),
        needs=frozenset(needs),
        func=func,
        budget_s=budget_s,
    )


def status_passes(ctx: CaseContext) -> None:
    reply = ctx.control.request("GetStatusRobot()", [2007], timeout=ctx.timeout(5))
    ctx.exercise("CODE-2007")
    assert reply.code == 2007


def status_deviates(ctx: CaseContext) -> None:
    ctx.control.request("GetStatusRobot()", [2007], timeout=ctx.timeout(5))
    ctx.report(
        Deviation(
            requirement="CMD-GetStatusRobot",
            section="RT › GetStatusRobot (p. 288)",
            expected="[2007][as,hs,sm,es,pm,eob,eom] with hs 0",
            observed="[2007][1,1,0,0,0,1,1]",
            message="homing state set on a robot without homing",
        )
    )


def status_note(ctx: CaseContext) -> None:
    ctx.control.request("GetStatusRobot()", [2007], timeout=ctx.timeout(5))
    ctx.report(
        Note(
            requirement="PROTO-X",
            section="3.1.2",
            observed="commands on 10001 ignored",
            message="the manual leaves it open",
        )
    )


def moves_without_asking(ctx: CaseContext) -> None:
    """A buggy case: sends motion without require('motion'); the guard must stop it."""
    ctx.control.send("MoveJoints(0,0,0,0)")


def moves_after_asking(ctx: CaseContext) -> None:
    ctx.control.send("MoveJoints(0,0,0,0)")
    ctx.control.barrier(timeout=ctx.timeout(5))


def crashes(ctx: CaseContext) -> None:
    raise ZeroDivisionError("suite bug")


def waits_forever(ctx: CaseContext) -> None:
    ctx.control.wait_for([9999], timeout=600)


def run_args(report_dir: Path, **overrides: Any) -> RunConfig:
    """The configuration of a quick run writing to ``report_dir``; ``overrides`` are RunConfig fields."""
    values: dict[str, Any] = {"report_dir": report_dir, "profile": Profile.QUICK}
    values.update(overrides)
    return RunConfig(**values)


@dataclass
class CaseSet:
    """A ``collect`` callable for run_suite that hands out fixed cases."""

    cases: list[Case] = field(default_factory=list)

    def __call__(self, specs: Any) -> list[Case]:
        return list(self.cases)
