"""Choosing the robot profile a run is about (``--robot``): a model of ``specs/robots/`` or a file.

A profile file outside the spec directory (a test-only profile in ``fixtures/robots/``, a variant a
user writes) is read, validated against ``robot.schema.json`` and checked as the repository's own
profiles are: its joints agree with its ``joint_order``, and every argument profile key of the commands
it serves resolves in it. It is then used with the spec directory's commands, codes and sequences.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Iterator
from pathlib import Path

from conformance.spec._build import build_robot
from conformance.spec._location import schema_dir
from conformance.spec._model import CommandSpec, RobotProfile, SpecSet
from conformance.spec._problems import Problem, SpecError
from conformance.spec._schema import ROBOT_SCHEMA, validate_document
from conformance.spec._yaml import read_yaml

#: The model name in a [3000] banner ("Connected to MCS500 R1 v11.1.4", Table 2/3).
_BANNER_MODEL = re.compile(r"Connected to\s+([A-Za-z0-9]+)", re.IGNORECASE)


def is_profile_path(choice: str) -> bool:
    """True when a ``--robot`` value names a file rather than a model of ``specs/robots/``."""
    return choice.endswith((".yaml", ".yml")) or "/" in choice or "\\" in choice


def select_robot(specs: SpecSet, choice: str | None) -> SpecSet:
    """``specs`` about the robot ``choice`` names: a model of ``specs/robots/`` (``meca500``), or the
    path of a profile file; ``None`` keeps the primary model. Raises :class:`SpecError` (one problem
    naming the file, or the models there are) when the choice cannot be used."""
    if choice is None:
        return specs
    if is_profile_path(choice):
        return specs.for_robot(load_robot_file(Path(choice), specs))
    robot = specs.robots.get(choice.lower())
    if robot is None:
        known = ", ".join(sorted(specs.robots)) or "none"
        raise SpecError("robots", choice, "robot-model", f"no robot profile {choice!r} (known: {known})")
    return specs if robot is specs.robot else specs.for_robot(robot)


def robot_named_by_banner(specs: SpecSet, banner_text: str) -> RobotProfile | None:
    """The profile whose banner model the [3000] text names (``Connected to MCS500 …``), if any."""
    match = _BANNER_MODEL.search(banner_text)
    if match is None:
        return None
    named = match.group(1).lower()
    for robot in specs.robots.values():
        model = robot.banner_model()
        if named in {robot.model.lower(), (model or "").lower(), (robot.product_type or "").lower()}:
            return robot
    return None


def load_robot_file(path: Path, specs: SpecSet) -> RobotProfile:
    """The profile in ``path``, validated and checked against the commands of ``specs``."""
    display = str(path)
    loaded = read_yaml(path, display)
    problems = list(loaded.problems)
    if not problems:
        problems.extend(validate_document(loaded.data, schema_dir() / ROBOT_SCHEMA, display, loaded.digest))
    if problems:
        raise SpecError.from_problems(problems)
    robot = build_robot(loaded.data, display)
    problems.extend(joint_problems(robot))
    problems.extend(_unresolved_keys(robot, specs.commands.values()))
    if problems:
        raise SpecError.from_problems(problems)
    return robot


def joint_problems(robot: RobotProfile) -> Iterator[Problem]:
    """``joint_order`` names each joint of ``joints`` once, and ``joint_count`` (when stated) is its
    length: a joint vector's arity and the n of SetJointLimits(n, …) come from it."""
    order = robot.joint_order
    if sorted(order) != sorted(robot.joints):
        yield Problem(
            robot.source_file,
            "joint_order",
            "robot-joints",
            f"joint_order {list(order)} does not name the joints {sorted(robot.joints)} once each",
        )
    stated = robot.node("joint_count")
    if isinstance(stated, int) and stated != len(order):
        yield Problem(
            robot.source_file,
            "joint_count",
            "robot-joints",
            f"joint_count is {stated} but joint_order has {len(order)} joints",
        )


def _unresolved_keys(robot: RobotProfile, commands: Iterable[CommandSpec]) -> Iterator[Problem]:
    for command in commands:
        if not robot.runs(command.robots):
            continue
        for arg in command.args:
            keys = [arg.profile] if arg.profile else []
            keys.extend(arg.profile_by.values() if arg.profile_by else ())
            for key in keys:
                if robot.lookup(key) is None:
                    yield Problem(
                        robot.source_file,
                        command.id,
                        "profile-ref",
                        f"arg {arg.name} of {command.name}: profile {key} is not a range in "
                        f"{robot.source_file}",
                    )
