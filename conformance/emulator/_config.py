"""Configuration of one emulator instance (docs/contracts.md, "Emulator API")."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

from conformance.emulator._kinematics import JointVector
from conformance.emulator._motion import DEFAULT_MAX_JOINT_ACCEL, DEFAULT_MAX_JOINT_SPEED

if TYPE_CHECKING:
    from conformance.emulator._handlers import Robot
    from conformance.emulator._monitoring import MonitoringCycle
    from conformance.emulator._server import Emulator

#: Default firmware: below 11.1.5 the vendor client stays on the text dialect, and from 10.2.1 on it
#: relies on [3040] checkpoint-discarded messages (mecademicpy-interop.md, "Connect handshake").
DEFAULT_FIRMWARE = "11.1.4"


@dataclass
class EmulatorConfig:
    """Everything an emulator needs; every field has a sensible default.

    The ``*_class`` fields are the mutant hooks: ``tests/mutants`` plug in subclasses of
    :class:`~conformance.emulator.Robot`, :class:`~conformance.emulator.MonitoringCycle` or
    :class:`~conformance.emulator.Emulator` that break one behaviour each.
    """

    host: str = "127.0.0.1"
    control_port: int = 0
    monitor_port: int = 0
    stimulus_port: int | None = 0
    firmware: str = DEFAULT_FIRMWARE
    firmware_build: int = 4242
    serial: str = "M500-EMU-0001"
    state_dir: Path | None = None
    specs_dir: Path | None = None
    #: The robot profile to act as (``--robot``): a model of ``specs/robots/`` or the path of a profile
    #: file; None = the primary model (MCS500). Banner, product type, joint limits and ranges follow it.
    robot: str | None = None
    #: Override of the boot monitoring interval (s); None = the robot profile's default (0.015 s).
    monitoring_interval: float | None = None
    #: Override of framing.max_command_length; None = specs/protocol.yaml, else 4096.
    max_command_length: int | None = None
    #: An MVK01 vacuum and I/O module is present (else its commands answer 1044, Table 1).
    io_module_present: bool = False
    #: Joint set at power-on: off the elbow singularity (θ2 = 0) and mid-stroke, so that moves in every
    #: direction are possible. Where a real robot boots is wherever it was left.
    boot_joints: JointVector = (0.0, 90.0, -50.0, 0.0)
    max_joint_speed: JointVector = DEFAULT_MAX_JOINT_SPEED
    max_joint_accel: JointVector = DEFAULT_MAX_JOINT_ACCEL
    robot_class: type[Robot] | None = None
    monitoring_class: type[MonitoringCycle] | None = None
    emulator_class: type[Emulator] | None = None
    #: Extra keyword data for mutants (free use by subclasses).
    extras: dict[str, object] = field(default_factory=dict)
