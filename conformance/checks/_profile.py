"""Checks against the robot profile (``specs/robots/<model>.yaml``): where the robot says its joints are."""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING

from conformance.checks._findings import Deviation, Finding
from conformance.checks._registry import check
from conformance.protocol import RobotMessage, parse_float
from conformance.transcript import TranscriptEntry

if TYPE_CHECKING:
    from conformance.spec import CodeSpec, Range

#: Readbacks are rounded (the [2026] values to 1e-3 deg); a value this far past a limit is still on it.
LIMIT_TOLERANCE = 1e-3


@check(judges=("CODE-*",), enforces=("robots.joints@control", "robots.joints@monitoring"))
def joint_positions_within_limits(
    message: RobotMessage,
    code: CodeSpec,
    joints: Mapping[str, Range],
    transcript: tuple[TranscriptEntry, ...] = (),
) -> list[Finding]:
    """Every joint position a message reports lies within the robot profile's joint limits.

    BT › Joint positions (facts §7): the factory limits bound every joint (user limits, SetJointLimits,
    "must lie inside the factory limits"; even recovery mode only allows motion outside the *user* limits).
    So a [2026], [2200], [2210] … whose fields are joint positions names a posture the robot cannot have,
    on the control port (GetJoints, GetRtJointPos) as on the monitoring stream. A body that does not have
    the documented field count is left to ``payload_conforms``.
    """
    fields = code.payload.fields
    if not set(fields) & set(joints):
        return []
    values = message.body.split(",") if message.body else []
    if len(values) != len(fields):
        return []
    outside: list[str] = []
    for name, text in zip(fields, values, strict=True):
        limits = joints.get(name)
        value = parse_float(text.strip())
        if limits is None or value is None:
            continue
        low = limits.min if limits.min is not None else float("-inf")
        high = limits.max if limits.max is not None else float("inf")
        if not low - LIMIT_TOLERANCE <= value <= high + LIMIT_TOLERANCE:
            outside.append(f"{name} = {value:g} outside [{low:g}, {high:g}]")
    if not outside:
        return []
    return [
        Deviation(
            requirement=code.id,
            expected="joint positions within the profile's joint limits",
            observed=str(message),
            message=f"[{message.code}] reports a joint outside its limits: " + "; ".join(outside),
            transcript=transcript,
        )
    ]
