"""TCP servers of the emulator: control (10000), monitoring (10001) and stimulus (10090) ports.

§3.1.1: one control connection at a time — a second one gets [3001] and is closed (Table 1).
§3.1.2: many monitoring connections, each getting the banner, the state messages and the periodic stream.
§3 introduction: commands are NUL-terminated, an end-line may replace the NUL; the framing and the
command grammar come from :mod:`conformance.protocol` (the shared sans-IO codec).
"""

from __future__ import annotations

import asyncio
import collections
import ipaddress
import logging
from typing import cast

from conformance.emulator._config import EmulatorConfig
from conformance.emulator._handlers import Robot
from conformance.emulator._monitoring import MonitoringCycle
from conformance.emulator._specs import EmulatedSpec, load_spec_set
from conformance.emulator._state_store import StateStore
from conformance.emulator._stimulus import StimulusHandler
from conformance.protocol import (
    NEED_DATA,
    CommandReceived,
    CommandTooLong,
    EndOfStream,
    FrameDecoder,
    FrameTooLong,
    IssueRule,
    MalformedCommand,
    RobotConnection,
)
from conformance.spec import SpecSet

LOG = logging.getLogger("conformance.emulator")

#: A monitoring client that stops reading is dropped once this much output is pending (no unbounded
#: buffering; the robot's own behaviour toward slow readers is not stated).
MAX_PENDING_OUTPUT = 8 * 1024 * 1024
_SYNTAX_RULES = {IssueRule.UNBALANCED_PARENTHESES, IssueRule.TEXT_AFTER_ARGUMENTS, IssueRule.MISSING_COMMA}


class _Connection(asyncio.Protocol):
    def __init__(self, emulator: Emulator) -> None:
        self.emulator = emulator
        self.transport: asyncio.Transport | None = None
        self.closed = False

    def connection_made(self, transport: asyncio.BaseTransport) -> None:
        self.transport = cast(asyncio.Transport, transport)

    def write(self, data: bytes) -> None:
        transport = self.transport
        if transport is None or self.closed or transport.is_closing():
            return
        if transport.get_write_buffer_size() > MAX_PENDING_OUTPUT:
            self.close()
            return
        transport.write(data)

    def close(self) -> None:
        if self.transport is not None and not self.transport.is_closing():
            self.transport.close()


class ControlConnection(_Connection):
    """The control port (§3.1.1)."""

    def __init__(self, emulator: Emulator) -> None:
        super().__init__(emulator)
        self.codec = RobotConnection(max_frame_length=emulator.max_command_length, accept_eol=True)
        self.admitted = False

    def connection_made(self, transport: asyncio.BaseTransport) -> None:
        super().connection_made(transport)
        self.admitted = self.emulator.admit_control_connection(self)
        if not self.admitted:
            self.emulator.refuse_control_connection(self)
            return
        self.emulator.control_opened(self)

    def data_received(self, data: bytes) -> None:
        if not self.admitted or self.closed:
            return
        self.codec.receive_data(data)
        self.emulator.process_control_events(self)

    def eof_received(self) -> bool | None:
        return None

    def connection_lost(self, exc: Exception | None) -> None:
        self.closed = True
        if self.admitted:
            self.emulator.control_closed(self)


class MonitorConnection(_Connection):
    """The monitoring port (§3.1.2); what clients send on it is ignored (facts T6: not stated)."""

    def connection_made(self, transport: asyncio.BaseTransport) -> None:
        super().connection_made(transport)
        self.emulator.monitor_opened(self)

    def data_received(self, data: bytes) -> None:
        pass

    def connection_lost(self, exc: Exception | None) -> None:
        self.closed = True
        self.emulator.monitors.discard(self)


class StimulusConnection(_Connection):
    """The stimulus port: one text command per NUL or newline, one reply line each."""

    def __init__(self, emulator: Emulator) -> None:
        super().__init__(emulator)
        self.decoder = FrameDecoder(max_length=1024, accept_eol=True)

    def data_received(self, data: bytes) -> None:
        for frame in self.decoder.feed(data):
            if isinstance(frame, FrameTooLong):
                self.write(b"error: line too long\n")
                continue
            text = frame.data.decode("ascii", errors="replace").strip()
            if not text:
                continue
            reply = self.emulator.stimulus.execute(text)
            self.write(reply.encode("ascii", errors="replace") + b"\n")

    def connection_lost(self, exc: Exception | None) -> None:
        self.closed = True
        self.emulator.stimulus_clients.discard(self)

    def connection_made(self, transport: asyncio.BaseTransport) -> None:
        super().connection_made(transport)
        self.emulator.stimulus_clients.add(self)


class Emulator:
    """The reference MCS500 on three TCP ports (asyncio). ``await start()``, then the ports are bound.

    Mutant hooks here: :meth:`admit_control_connection`, :meth:`refuse_control_connection`,
    :meth:`monitor_opened` (what a monitoring client gets on connection), :meth:`banner`.
    """

    def __init__(self, config: EmulatorConfig | None = None, specs: SpecSet | None = None) -> None:
        self.config = config if config is not None else EmulatorConfig()
        self.spec = EmulatedSpec(
            specs if specs is not None else load_spec_set(self.config.specs_dir, self.config.robot)
        )
        #: The longest command accepted (Table 1 [3003]): the config's override, else protocol.yaml's.
        self.max_command_length = (
            self.config.max_command_length
            if self.config.max_command_length is not None
            else self.spec.max_command_length()
        )
        self.store = StateStore(self.config.state_dir)
        robot_class = self.config.robot_class or Robot
        self.robot: Robot = robot_class(self.config, self.spec, self.store, link=self)
        self.control: ControlConnection | None = None
        self.monitors: set[MonitorConnection] = set()
        self.stimulus_clients: set[StimulusConnection] = set()
        self.stimulus = StimulusHandler(self.robot, self)
        monitoring_class = self.config.monitoring_class or MonitoringCycle
        self.monitoring = monitoring_class(self.robot, self.send_cycle)
        self.robot.interval_listener = self.monitoring.restart_timeline
        #: Commands received on the control port, silent ('-') ones excluded (§3.1.3 note).
        self.command_log: collections.deque[str] = collections.deque(maxlen=1000)
        self._servers: list[asyncio.Server] = []
        self.control_port = 0
        self.monitor_port = 0
        self.stimulus_port: int | None = None

    # -- lifecycle -----------------------------------------------------------------------------------
    async def start(self) -> None:
        """Bind the three ports (port 0 = any free port) and start the monitoring cycle."""
        loop = asyncio.get_running_loop()
        self.robot._loop = loop
        host = self.config.host
        try:
            control = await loop.create_server(
                lambda: ControlConnection(self), host, self.config.control_port
            )
            self._servers.append(control)
            monitor = await loop.create_server(
                lambda: MonitorConnection(self), host, self.config.monitor_port
            )
            self._servers.append(monitor)
            if self.config.stimulus_port is not None:
                stimulus = await loop.create_server(
                    lambda: StimulusConnection(self), stimulus_host(host), self.config.stimulus_port
                )
                self._servers.append(stimulus)
                self.stimulus_port = _port_of(stimulus)
        except BaseException:
            await self._close_servers()
            raise
        self.control_port = _port_of(control)
        self.monitor_port = _port_of(monitor)
        self.monitoring.start()

    async def stop(self) -> None:
        """Close every connection and server; cancel the timers."""
        await self.monitoring.stop()
        self.robot.connections.cancel_watchdog()
        self.robot.motion.cancel_timer()
        if self.robot.tcpdump is not None:
            self.robot.tcpdump.cancel()
        self.close_all()
        for client in list(self.stimulus_clients):
            client.close()
        await self._close_servers()

    async def _close_servers(self) -> None:
        servers, self._servers = self._servers, []
        for server in servers:
            server.close()
        for server in servers:
            try:
                await asyncio.wait_for(server.wait_closed(), timeout=2.0)
            except (TimeoutError, OSError):
                pass

    # -- RobotLink -----------------------------------------------------------------------------------
    @property
    def control_connected(self) -> bool:
        return self.control is not None

    def send_control(self, data: bytes) -> None:
        if self.control is not None:
            self.control.write(data)

    def send_monitors(self, data: bytes) -> None:
        for monitor in list(self.monitors):
            monitor.write(data)

    def close_control(self) -> None:
        if self.control is not None:
            self.control.close()

    def close_all(self) -> None:
        self.close_control()
        for monitor in list(self.monitors):
            monitor.close()

    def send_cycle(self, data: bytes) -> None:
        """One monitoring cycle to every monitoring client, and to control with SetCtrlPortMonitoring(1)."""
        self.send_monitors(data)
        if self.robot.connections.ctrl_port_monitoring:
            self.send_control(data)

    # -- connections ---------------------------------------------------------------------------------
    def banner(self) -> bytes:
        """[3000][Connected to MCS500 R1 vX.Y.Z] (Table 2/3; vendor client's connect regex)."""
        return self.robot.format_message(3000, self.robot.connections.banner_text())

    def admit_control_connection(self, connection: ControlConnection) -> bool:
        """§3.1.1: "Only one control connection is allowed at a time"; none during a firmware upgrade."""
        return self.control is None and not self.robot.connections.firmware_upgrading

    def refuse_control_connection(self, connection: ControlConnection) -> None:
        """Table 1 [3001]: "The robot disconnects from the user immediately after sending this message";
        [3002] "A firmware upgrade is in progress (connection refused)" while one is."""
        code = 3002 if self.robot.connections.firmware_upgrading else 3001
        connection.write(self.robot.format_message(code, self.robot.text_for(code)))
        connection.close()

    def control_opened(self, connection: ControlConnection) -> None:
        self.control = connection
        connection.write(self.banner())
        self.robot.connections.control_connection_opened()

    def control_closed(self, connection: ControlConnection) -> None:
        if self.control is connection:
            self.control = None
            self.robot.connections.control_connection_closed()

    def monitor_opened(self, connection: MonitorConnection) -> None:
        """Banner, then the robot's state (chg messages, §3.1.2 "reports the robot's initial state")."""
        self.monitors.add(connection)
        parts = [self.banner()]
        parts.extend(
            self.robot.format_message(code, body)
            for code, body in self.robot.monitoring.connection_state_messages()
        )
        connection.write(b"".join(parts))

    def process_control_events(self, connection: ControlConnection) -> None:
        """Answer every complete frame (Table 1: 1001, 1002, 3003 for what is not a valid command)."""
        robot = self.robot
        while self.control is connection and not connection.closed:
            event = connection.codec.next_event()
            if event is NEED_DATA or isinstance(event, EndOfStream):
                return
            try:
                if isinstance(event, CommandReceived):
                    text = event.raw.decode("ascii").strip()
                    if not event.command.silent:
                        self.command_log.append(text)
                    if event.syntax_error:
                        robot.handle_malformed(text, empty=False, syntax=True)
                    else:
                        robot.handle_text(text, event.command)
                elif isinstance(event, MalformedCommand):
                    if event.raw == b"":
                        continue  # the vendor client sends a lone NUL right after connecting
                    text = event.raw.decode("ascii", errors="replace").strip()
                    syntax = any(issue.rule in _SYNTAX_RULES for issue in event.issues)
                    robot.handle_malformed(text, empty=event.empty, syntax=syntax)
                elif isinstance(event, CommandTooLong):
                    robot.handle_too_long()
            except Exception:  # never let one command kill the emulator (issue 8, robustness)
                LOG.exception("emulator failed on a control-port event")
                robot.reply(1040)


def stimulus_host(host: str) -> str:
    """Where the stimulus port listens: loopback only (interfaces.md, "Stimulus port"), whatever --host
    says. It presses the E-Stop and reboots the robot; the network must not reach it."""
    if host == "localhost":
        return host
    try:
        return host if ipaddress.ip_address(host).is_loopback else "127.0.0.1"
    except ValueError:
        return "127.0.0.1"


def _port_of(server: asyncio.Server) -> int:
    sockets = server.sockets
    if not sockets:
        return 0
    port: int = sockets[0].getsockname()[1]
    return port
