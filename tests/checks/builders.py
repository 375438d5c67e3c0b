"""Hand-built spec entries and observed messages for the check tests (independent of specs/*.yaml)."""

from __future__ import annotations

from collections.abc import Mapping

from conformance.checks import ObservedMessage
from conformance.protocol import RobotMessage, parse_message
from conformance.spec import ArgSpec, CodeSpec, CommandSpec, PayloadModel, Reading


def code(
    number: int,
    fields: tuple[str, ...] = (),
    types: tuple[str, ...] = (),
    *,
    text: str | None = None,
    ports: tuple[str, ...] = ("control",),
    tables: tuple[str, ...] = ("response",),
    commands: tuple[str, ...] = (),
    prd: bool | None = None,
    opt: bool | None = None,
    chg: bool | None = None,
    error_mode: str = "none",
    values: Mapping[str, tuple[int, ...]] | None = None,
    readings: tuple[Reading, ...] = (),
    repeat: bool = False,
) -> CodeSpec:
    payload = PayloadModel(fields=fields, types=types, text=text, values=dict(values or {}), repeat=repeat)
    return CodeSpec(
        code=number,
        id=f"CODE-{number}",
        section="3.2.2",
        tables=tables,
        title=f"code {number}",
        payload=payload,
        commands=commands,
        ports=ports,
        chg=chg,
        opt=opt,
        prd=prd,
        error_mode=error_mode,
        readings=readings,
    )


def command(
    name: str,
    *,
    category: str = "data",
    execution: str = "instantaneous",
    args: tuple[ArgSpec, ...] = (),
    replies: tuple[int, ...] = (),
    errors: tuple[int, ...] = (),
    requires: tuple[str, ...] = ("any",),
    robots: tuple[str, ...] = ("mcs500",),
    other_robot_replies: tuple[int, ...] = (),
    errata: tuple[str, ...] = (),
) -> CommandSpec:
    return CommandSpec(
        name=name,
        id=f"CMD-{name}",
        section=f"DR › {name} (p. 1)",
        category=category,
        execution=execution,
        args=args,
        replies=replies,
        errors=errors,
        requires=requires,
        robots=robots,
        other_robot_replies=other_robot_replies,
        errata=errata,
    )


def message(text: str) -> RobotMessage:
    parsed = parse_message(text.encode("ascii"))
    assert parsed.message is not None, text
    return parsed.message


def observed(raw: bytes, port: str = "control", time: float = 0.0) -> ObservedMessage:
    frame = raw[:-1] if raw.endswith(b"\x00") else raw
    parsed = parse_message(frame)
    return ObservedMessage(parsed.message, raw, parsed.issues, time, port)


STATUS = code(
    2007, ("as", "hs", "sm", "es", "pm", "eob", "eom"), ("int",) * 7, ports=("control", "monitoring")
)
JOINTS = code(
    2026, ("theta1", "theta2", "d3", "theta4"), ("float",) * 4, ports=("monitoring",), prd=True, opt=False
)
POSE = code(2027, ("x", "y", "z", "gamma"), ("float",) * 4, ports=("monitoring",), prd=True, opt=False)
WRF = code(
    2228,
    ("t", "x", "y", "z", "gamma"),
    ("timestamp", "float", "float", "float", "float"),
    ports=("control", "monitoring"),
    prd=True,
    opt=False,
    chg=True,
)
TARGET_JOINTS = code(
    2200,
    ("t", "theta1", "theta2", "d3", "theta4"),
    ("timestamp", "float", "float", "float", "float"),
    ports=("control", "monitoring"),
    prd=True,
    opt=True,
    readings=(
        Reading(
            source="Table 3",
            payload=PayloadModel(fields=("t", "theta1", "theta2", "d3theta4")),
            errata="ERRATA-I-9",
        ),
    ),
)
END_OF_CYCLE = code(2230, ("t",), ("timestamp",), ports=("monitoring",), prd=True, opt=False)
BANNER = code(3000, text="Connected to …", ports=("control", "monitoring"))
JOINT_VEL = code(2152, ("p",), ("float",), commands=("GetJointVel",))
MOTION_ERROR = code(3005, text="Error of motion.", tables=("error",), error_mode="enters")
CODES: dict[int, CodeSpec] = {
    spec.code: spec for spec in (STATUS, JOINTS, POSE, WRF, TARGET_JOINTS, END_OF_CYCLE, BANNER, JOINT_VEL)
}
