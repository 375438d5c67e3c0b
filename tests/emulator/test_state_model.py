"""The emulator's usage restrictions are those of specs/states.yaml (StateModel.usage_restriction_failure).

Every command, in every combination of activation, error mode and module presence, with valid arguments
and with an I/O bank that does not exist: the emulator's ``check_preconditions`` refuses with exactly the
code the state model gives (or accepts where it gives none). The emulator asks the model itself, so what
this holds is the translation of the robot's own state (activated, error mode, module) into the model's.
"""

from __future__ import annotations

import itertools
from pathlib import Path

import pytest

from conformance.emulator import CommandRefused, EmulatedSpec, EmulatorConfig, Robot
from conformance.emulator._state_store import StateStore
from conformance.spec import SpecSet, load_specs
from conformance.suite._arguments import valid_args


@pytest.fixture(scope="module")
def specs() -> SpecSet:
    return load_specs()


def _emulator_refusal(robot: Robot, name: str, args: list[str], *, bank: int | None = None) -> int | None:
    """The code check_preconditions refuses with (None: accepted); ``bank`` replaces a valid ``bid``
    after validation, which would refuse a bank other than 1 before the preconditions."""
    rule = robot.spec.command(name)
    values = robot.validate_arguments(rule, tuple(args))
    if bank is not None:
        values = (bank, *values[1:])
    try:
        robot.check_preconditions(name, rule, values)
    except CommandRefused as refused:
        return refused.code
    return None


@pytest.mark.parametrize(
    ("activated", "in_error", "module"), list(itertools.product((False, True), (False, True), (False, True)))
)
def test_the_emulator_refuses_each_command_with_the_code_of_the_state_model(
    specs: SpecSet, tmp_path: Path, activated: bool, in_error: bool, module: bool
) -> None:
    robot = Robot(EmulatorConfig(io_module_present=module), EmulatedSpec(specs), StateStore(tmp_path))
    robot.activated, robot.safety.error = activated, in_error and activated  # error mode needs activation
    model = specs.state_model
    state = model.with_values(
        model.boot_state(), **{"as": int(activated), "es": int(robot.safety.error), "io_module": int(module)}
    )
    compared = 0
    for command in specs.commands.values():
        if "mcs500" not in command.robots:
            continue
        args = valid_args(specs, command)
        banks: list[int | None] = [None]
        if command.args and command.args[0].name == "bid":
            banks.append(2)  # a bank the MVK01 does not have ([1043])
        for bank in banks:
            form = args if bank is None else [str(bank), *args[1:]]
            emulator = _emulator_refusal(robot, command.name, args, bank=bank)
            expected = model.usage_restriction_failure(command.name, state, form)
            assert emulator == expected, (command.name, form)
            compared += 1
    assert compared > 150
