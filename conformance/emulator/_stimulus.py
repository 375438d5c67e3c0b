"""The stimulus port: physical safety signals of an emulator (interfaces.md, docs/contracts.md).

A real robot's E-Stop, P-Stops, Reset button, key switch and enabling device are wires; the emulator
takes them as text commands, one per NUL or newline, and answers each with one line: ``ok`` or
``error: <why>``. The command set is documented in docs/contracts.md and README.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Protocol

if TYPE_CHECKING:
    from conformance.emulator._handlers import Robot

OPERATION_MODES = {"locked": 0, "automatic": 1, "manual": 2}
#: Stimuli with a 1 (press, assert) or 0 (release, clear) argument, and the robot method each calls
#: (looked up on the robot, so a mutant's override is the one called).
SWITCHES = {
    "estop": "stimulus_estop",
    "pstop1": "stimulus_pstop1",
    "pstop2": "stimulus_pstop2",
    "enabling-device": "stimulus_enabling_device",
    "minor-error": "stimulus_minor_error",
    "torque-limit": "stimulus_torque_limit",
    "drive-overload": "stimulus_drive_overload",
    "firmware-upgrade": "stimulus_firmware_upgrade",
    "mastering-lost": "stimulus_mastering_lost",
    "tool-firmware-outdated": "stimulus_tool_firmware_outdated",
    "variable-store-fault": "stimulus_variable_store_fault",
}
#: Stimuli without an argument, and the robot method each calls.
ACTIONS = {
    "reset": "stimulus_reset",
    "voltage-fluctuation": "stimulus_voltage_fluctuation",
    "reboot": "reboot",
    "redundancy-fault": "stimulus_redundancy_fault",
    "standstill-fault": "stimulus_standstill_fault",
    "drop-connection": "stimulus_drop_connection",
    "hard-deceleration": "stimulus_hard_deceleration",
}
#: Table 1 faults the stimulus port can raise (docs/contracts.md "fault CODE").
FAULT_CODES = frozenset(
    {3005, 3006, 3009, 3014, 3026, 3027, 3029, 3037, 3041, 3042, 3043, 3044, 3045, 3046, 3047, 3049, 3050}
)


class EmulatorControl(Protocol):
    """What a stimulus needs from the emulator besides the robot."""

    def close_control(self) -> None: ...


class StimulusHandler:
    """Parses one stimulus line and calls the robot's ``stimulus_*`` method."""

    def __init__(self, robot: Robot, emulator: EmulatorControl) -> None:
        self.robot = robot
        self.emulator = emulator

    def execute(self, line: str) -> str:
        words = line.split()
        if not words:
            return "error: empty command"
        name, args = words[0].lower(), words[1:]
        try:
            return self.dispatch(name, args)
        except ValueError as error:
            return f"error: {error}"

    def dispatch(self, name: str, args: list[str]) -> str:
        robot = self.robot
        if name in SWITCHES:
            getattr(robot, SWITCHES[name])(_switch(name, args))
        elif name in ACTIONS:
            _no_args(name, args)
            if name == "drop-connection" and not robot.link.control_connected:
                raise ValueError("no control connection")
            getattr(robot, ACTIONS[name])()
        elif name == "operation-mode":
            if len(args) != 1 or args[0].lower() not in OPERATION_MODES:
                raise ValueError("operation-mode needs locked, automatic or manual")
            robot.stimulus_operation_mode(OPERATION_MODES[args[0].lower()])
        elif name == "fault":
            if len(args) != 1 or not args[0].isdigit() or int(args[0]) not in FAULT_CODES:
                raise ValueError(f"fault needs one of {', '.join(str(c) for c in sorted(FAULT_CODES))}")
            robot.stimulus_fault(int(args[0]))
        elif name == "status":
            return self.status_line()
        else:
            raise ValueError(f"unknown stimulus {name!r}")
        robot.publish_status()
        return "ok"

    def status_line(self) -> str:
        robot = self.robot
        stops = ",".join(f"{code}={state}" for code, state in robot.safety.items())
        status = ",".join(str(v) for v in robot.status_fields())
        mode = {v: k for k, v in OPERATION_MODES.items()}[robot.operation_mode]
        return (
            f"ok status={status} mode={mode} enabling-device={int(robot.enabling_device_pressed)} "
            f"torque-limit={int(robot.torque_limit_exceeded)} queue={len(robot.motion.queue)} stops={stops}"
        )


def _switch(name: str, args: list[str]) -> bool:
    if len(args) != 1 or args[0] not in {"0", "1"}:
        raise ValueError(f"{name} needs 1 or 0")
    return args[0] == "1"


def _no_args(name: str, args: list[str]) -> None:
    if args:
        raise ValueError(f"{name} takes no argument")
