"""The robot's side of its connections: the control-port copy of monitoring, the watchdog, the banner.

§3.1.1 (one control connection, the [3000] banner), RC › SetCtrlPortMonitoring (p. 204: the monitoring
stream copied to the control port), RC › ConnectionWatchdog (p. 194) and §3.3.6 (the connection-drop
stop). The sockets themselves are the server's (:class:`~conformance.emulator.Emulator`); the robot
reaches them through a :class:`RobotLink`.
"""

from __future__ import annotations

import asyncio
from typing import TYPE_CHECKING, Protocol

if TYPE_CHECKING:
    from conformance.emulator._robot import RobotCore


class RobotLink(Protocol):
    """What the robot needs from the server: deliver bytes, close connections."""

    @property
    def control_connected(self) -> bool: ...

    def send_control(self, data: bytes) -> None: ...

    def send_monitors(self, data: bytes) -> None: ...

    def close_control(self) -> None: ...

    def close_all(self) -> None: ...


class NullLink:
    """A link to nowhere (a robot without a server, e.g. in unit tests)."""

    @property
    def control_connected(self) -> bool:
        return False

    def send_control(self, data: bytes) -> None:
        pass

    def send_monitors(self, data: bytes) -> None:
        pass

    def close_control(self) -> None:
        pass

    def close_all(self) -> None:
        pass


class Connections:
    """The link to the clients and what the robot keeps about them."""

    def __init__(self, robot: RobotCore, link: RobotLink | None) -> None:
        self.robot = robot
        self.link: RobotLink = link if link is not None else NullLink()
        self._watchdog: asyncio.TimerHandle | None = None
        self.boot()

    def boot(self) -> None:
        #: SetCtrlPortMonitoring(1): every monitoring message is also sent on the control port (§3.1.2).
        self.ctrl_port_monitoring = False
        #: Table 1 [3002]: while a firmware upgrade is in progress new control connections are refused.
        self.firmware_upgrading = False
        self.watchdog_timeout = 0.0

    def send(self, data: bytes, *, control: bool, monitoring: bool) -> None:
        """One message to the control port and/or every monitoring connection; with SetCtrlPortMonitoring(1)
        the control port also gets every monitoring message, once (§3.1.2 note)."""
        if monitoring:
            self.link.send_monitors(data)
        if control or (monitoring and self.ctrl_port_monitoring):
            self.link.send_control(data)

    def banner_text(self) -> str:
        """§3.1.1/Table 2 [3000]; format the vendor client parses (model, one-digit revision, ' v')."""
        return self.robot.spec.banner_text(self.robot.config.firmware)

    # ----------------------------------------------------------------------------------------------
    # Connection watchdog (§3.3.6; RC › ConnectionWatchdog)
    # ----------------------------------------------------------------------------------------------
    def arm_watchdog(self, timeout: float) -> None:
        self.cancel_watchdog()
        self.watchdog_timeout = timeout
        self._watchdog = self.robot.loop.call_later(timeout, self.watchdog_expired)

    def cancel_watchdog(self) -> None:
        if self._watchdog is not None:
            self._watchdog.cancel()
            self._watchdog = None
        self.watchdog_timeout = 0.0

    @property
    def watchdog_armed(self) -> bool:
        return self._watchdog is not None

    def watchdog_expired(self) -> None:
        """No refresh in time: stop, raise the connection-drop stop and close the control connection."""
        self._watchdog = None
        self.watchdog_timeout = 0.0
        self.robot.safety.connection_dropped_stop()
        self.link.close_control()

    # ----------------------------------------------------------------------------------------------
    # The control connection (§3.1.1, §3.3.6)
    # ----------------------------------------------------------------------------------------------
    def control_connection_opened(self) -> None:
        self.robot.safety.connection_reopened()

    def control_connection_closed(self) -> None:
        """The control client went away: a drop while moving stops the robot (§3.3.6, facts T25)."""
        self.ctrl_port_monitoring = False
        if self.robot.motion.moving and not self.watchdog_armed:
            self.robot.safety.connection_dropped_stop()

    def stimulus_firmware_upgrade(self, upgrading: bool) -> None:
        """Table 1 [3002]: while a firmware upgrade is in progress new control connections are refused."""
        self.firmware_upgrading = upgrading

    def stimulus_drop_connection(self) -> None:
        """The robot sees the control connection drop (§3.3.6)."""
        self.link.close_control()
