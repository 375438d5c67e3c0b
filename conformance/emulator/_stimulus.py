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
#: Stimuli with a 1 (press, assert) or 0 (release, clear) argument, and the part and method each calls
#: (looked up on the robot's part, so a mutant's override is the one called).
SWITCHES = {
    "estop": ("safety", "stimulus_estop"),
    "pstop1": ("safety", "stimulus_pstop1"),
    "pstop2": ("safety", "stimulus_pstop2"),
    "enabling-device": ("safety", "stimulus_enabling_device"),
    "minor-error": ("safety", "stimulus_minor_error"),
    "torque-limit": ("safety", "stimulus_torque_limit"),
    "drive-overload": ("safety", "stimulus_drive_overload"),
    "firmware-upgrade": ("connections", "stimulus_firmware_upgrade"),
    "mastering-lost": ("safety", "stimulus_mastering_lost"),
    "tool-firmware-outdated": ("safety", "stimulus_tool_firmware_outdated"),
    "variable-store-fault": ("safety", "stimulus_variable_store_fault"),
}
#: Stimuli without an argument, and the part (None: the robot itself) and method each calls.
ACTIONS: dict[str, tuple[str | None, str]] = {
    "reset": ("safety", "stimulus_reset"),
    "voltage-fluctuation": ("safety", "stimulus_voltage_fluctuation"),
    "reboot": (None, "reboot"),
    "redundancy-fault": ("safety", "stimulus_redundancy_fault"),
    "standstill-fault": ("safety", "stimulus_standstill_fault"),
    "drop-connection": ("connections", "stimulus_drop_connection"),
    "hard-deceleration": ("safety", "stimulus_hard_deceleration"),
}
#: Table 1 faults the stimulus port can raise (docs/contracts.md "fault CODE").
FAULT_CODES = frozenset(
    {3005, 3006, 3009, 3014, 3026, 3027, 3029, 3037, 3041, 3042, 3043, 3044, 3045, 3046, 3047, 3049, 3050}
)


class EmulatorControl(Protocol):
    """What a stimulus needs from the emulator besides the robot."""

    def close_control(self) -> None: ...


class StimulusHandler:
    """Parses one stimulus line and calls the ``stimulus_*`` method of the robot's part it concerns."""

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
            part, method = SWITCHES[name]
            getattr(getattr(robot, part), method)(_switch(name, args))
        elif name in ACTIONS:
            _no_args(name, args)
            if name == "drop-connection" and not robot.link.control_connected:
                raise ValueError("no control connection")
            owner, method = ACTIONS[name]
            getattr(robot if owner is None else getattr(robot, owner), method)()
        elif name == "operation-mode":
            if len(args) != 1 or args[0].lower() not in OPERATION_MODES:
                raise ValueError("operation-mode needs locked, automatic or manual")
            robot.safety.stimulus_operation_mode(OPERATION_MODES[args[0].lower()])
        elif name == "fault":
            if len(args) != 1 or not args[0].isdigit() or int(args[0]) not in FAULT_CODES:
                raise ValueError(f"fault needs one of {', '.join(str(c) for c in sorted(FAULT_CODES))}")
            robot.safety.stimulus_fault(int(args[0]))
        elif name == "status":
            return self.status_line()
        else:
            raise ValueError(f"unknown stimulus {name!r}")
        robot.publish_status()
        return "ok"

    def status_line(self) -> str:
        robot = self.robot
        stops = ",".join(f"{code}={state}" for code, state in robot.safety.states.items())
        status = ",".join(str(v) for v in robot.status_fields())
        mode = {v: k for k, v in OPERATION_MODES.items()}[robot.safety.operation_mode]
        safety = robot.safety
        return (
            f"ok status={status} mode={mode} enabling-device={int(safety.enabling_device_pressed)} "
            f"torque-limit={int(safety.torque_limit_exceeded)} queue={len(robot.motion.queue)} stops={stops}"
        )


def _switch(name: str, args: list[str]) -> bool:
    if len(args) != 1 or args[0] not in {"0", "1"}:
        raise ValueError(f"{name} needs 1 or 0")
    return args[0] == "1"


def _no_args(name: str, args: list[str]) -> None:
    if args:
        raise ValueError(f"{name} takes no argument")
