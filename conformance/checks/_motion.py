"""Checks on motion feedback: checkpoints, end of block / end of movement, reached positions."""

from __future__ import annotations

from collections.abc import Collection, Sequence

from conformance.checks._findings import Deviation, Finding
from conformance.checks._registry import check
from conformance.checks._values import first_int, floats_of
from conformance.protocol import RobotMessage
from conformance.transcript import TranscriptEntry

CHECKPOINT_REACHED = 3030  # Table 2: "[3030][n] Checkpoint n was reached."
CHECKPOINT_DISCARDED = 3040  # Table 2: "[3040][n] Checkpoint n is discarded before reaching it …"
END_OF_BLOCK = (
    3012  # Table 2: "[3012][End of block.] No motion command in queue and robot joints do not move."
)
END_OF_MOVEMENT = 3004  # Table 2: "[3004][End of movement.] The robot has stopped moving."


@check(judges=("CODE-3030", "CODE-3040"))
def checkpoint_reported(
    checkpoints: Sequence[int],
    messages: Sequence[RobotMessage],
    cleared: bool,
    reached_requirement: str = "CODE-3030",
    discarded_requirement: str = "CODE-3040",
    transcript: tuple[TranscriptEntry, ...] = (),
) -> list[Finding]:
    """Each checkpoint set is reported once: [3030][n] when reached, in order, or [3040][n] when discarded.

    MC › SetCheckpoint (p. 151): [3030][n] when the queue reaches it; [3040][n] when it is discarded
    (motion cleared, deactivation, error, safety stop). Without ``cleared`` every checkpoint must be
    reached; after ClearMotion each one is either reached or discarded, exactly once.
    """
    reached = [first_int(m) for m in messages if m.code == CHECKPOINT_REACHED]
    discarded = [first_int(m) for m in messages if m.code == CHECKPOINT_DISCARDED]
    findings: list[Finding] = []
    if not cleared:
        if [n for n in reached if n in checkpoints] != list(checkpoints):
            findings.append(
                Deviation(
                    requirement=reached_requirement,
                    expected=" ".join(f"[3030][{n}]" for n in checkpoints),
                    observed=" ".join(f"[3030][{n}]" for n in reached) or "no [3030]",
                    message="checkpoints were not all reported as reached, in order",
                    transcript=transcript,
                )
            )
        stray = [n for n in discarded if n in checkpoints]
        if stray:
            findings.append(
                Deviation(
                    requirement=discarded_requirement,
                    expected="no [3040] when no motion was cleared",
                    observed=" ".join(f"[3040][{n}]" for n in stray),
                    message="checkpoints were discarded although the motion completed",
                    transcript=transcript,
                )
            )
        return findings
    unaccounted = [n for n in checkpoints if reached.count(n) + discarded.count(n) == 0]
    twice = [n for n in checkpoints if reached.count(n) + discarded.count(n) > 1]
    if unaccounted:
        findings.append(
            Deviation(
                requirement=discarded_requirement,
                expected=" ".join(f"[3030][{n}] or [3040][{n}]" for n in unaccounted),
                observed=f"reached {reached or 'none'}, discarded {discarded or 'none'}",
                message="pending checkpoints were neither reached nor discarded when the motion was cleared",
                transcript=transcript,
            )
        )
    if twice:
        findings.append(
            Deviation(
                requirement=discarded_requirement,
                expected="each checkpoint reported exactly once",
                observed=f"reported more than once: {twice}",
                message="a checkpoint was reported both reached and discarded, or twice",
                transcript=transcript,
            )
        )
    return findings


@check(judges=("CODE-3012", "CODE-3004"))
def eob_eom_conformance(
    messages: Sequence[RobotMessage],
    eob_enabled: bool,
    eom_enabled: bool,
    eob_requirement: str = "CODE-3012",
    eom_requirement: str = "CODE-3004",
    transcript: tuple[TranscriptEntry, ...] = (),
) -> list[Finding]:
    """After a block of motion ends, [3012] comes once if EOB is on, [3004] at least once if EOM is on.

    RC › SetEob (p. 205), SetEom (p. 206): enabled, the robot sends [3012] when the queue is empty and the
    joints stop, and [3004] when the robot stops moving; disabled, neither is sent. ``messages`` covers
    one block of motion, from its first command until the robot is idle again.
    """
    findings: list[Finding] = []
    eob = sum(1 for m in messages if m.code == END_OF_BLOCK)
    eom = sum(1 for m in messages if m.code == END_OF_MOVEMENT)
    if eob_enabled and eob != 1:
        findings.append(
            Deviation(
                requirement=eob_requirement,
                expected="one [3012][End of block.] when the block ends (EOB enabled)",
                observed=f"{eob} [3012]",
                message="end of block was not reported exactly once",
                transcript=transcript,
            )
        )
    if not eob_enabled and eob:
        findings.append(
            Deviation(
                requirement=eob_requirement,
                expected="no [3012] (EOB disabled)",
                observed=f"{eob} [3012]",
                message="end of block was reported although disabled",
                transcript=transcript,
            )
        )
    if eom_enabled and eom == 0:
        findings.append(
            Deviation(
                requirement=eom_requirement,
                expected="[3004][End of movement.] when the robot stops (EOM enabled)",
                observed="no [3004]",
                message="end of movement was not reported",
                transcript=transcript,
            )
        )
    if not eom_enabled and eom:
        findings.append(
            Deviation(
                requirement=eom_requirement,
                expected="no [3004] (EOM disabled)",
                observed=f"{eom} [3004]",
                message="end of movement was reported although disabled",
                transcript=transcript,
            )
        )
    return findings


@check(judges=("CMD-*",))
def position_reached(
    reported: RobotMessage | None,
    target: Sequence[float],
    tolerance: float,
    requirement: str,
    skip_timestamp: bool = True,
    transcript: tuple[TranscriptEntry, ...] = (),
) -> list[Finding]:
    """After a move completes, the reported joint set or pose equals the target within a tolerance.

    MC › MoveJoints / MovePose: the robot moves to the given joint set or pose; GetRtTargetJointPos
    [2200][t, θ1, θ2, d3, θ4] and GetRtTargetCartPos [2201][t, x, y, z, γ] report where it is.
    """
    numbers = floats_of(reported) if reported is not None else None
    if numbers is not None and skip_timestamp:
        numbers = numbers[1:]
    wanted = ", ".join(f"{v:g}" for v in target)
    if numbers is None or len(numbers) != len(target):
        return [
            Deviation(
                requirement=requirement,
                expected=f"position ({wanted})",
                observed=str(reported) if reported is not None else "no position reported",
                message="the reached position could not be read",
                transcript=transcript,
            )
        ]
    errors = [abs(a - b) for a, b in zip(numbers, target, strict=True)]
    if max(errors) <= tolerance:
        return []
    return [
        Deviation(
            requirement=requirement,
            expected=f"position ({wanted}) ± {tolerance:g}",
            observed=str(reported),
            message=f"the robot did not reach the target (largest error {max(errors):g})",
            transcript=transcript,
        )
    ]


#: A pose that has not moved reads back within this (mm, degrees: the readbacks' rounding).
UNMOVED_TOLERANCE = 0.001
#: A pose shifted by a TRF change reads back within this of the shift (MC › SetTrf).
POSE_TOLERANCE = 0.01


def _same_pose(a: Sequence[float], b: Sequence[float]) -> bool:
    return len(a) == len(b) and all(abs(x - y) <= UNMOVED_TOLERANCE for x, y in zip(a, b, strict=True))


@check(judges=("PROTO-*", "CMD-*"))
def queued_setting_in_order(
    requirement: str,
    start: Sequence[float],
    while_paused: Sequence[float],
    after: Sequence[float],
    z_shift_mm: float,
    transcript: tuple[TranscriptEntry, ...] = (),
) -> list[Finding]:
    """A queued setting takes effect when the queue reaches it: not before the motion queued ahead of it.

    §3.1.4: queued commands "are executed in the order they are received", after the motion before
    them. A SetTrf(…, z + ``z_shift_mm``) queued behind a paused MoveJoints leaves the TCP pose
    (GetRtCartPos) at ``start`` while paused, and moves it by ``z_shift_mm`` along z once resumed.
    """
    findings: list[Finding] = []
    if not _same_pose(while_paused, start):
        findings.append(
            Deviation(
                requirement=requirement,
                expected=f"TCP pose still {list(start)} while the queued SetTrf waits behind the paused "
                "motion",
                observed=f"{list(while_paused)}",
                message="a queued setting took effect before the motion queued ahead of it",
                transcript=transcript,
            )
        )
    shifted = len(after) >= 3 and len(start) >= 3
    if not shifted or (
        abs(abs(after[2] - start[2]) - z_shift_mm) > POSE_TOLERANCE
        or abs(after[0] - start[0]) > POSE_TOLERANCE
        or abs(after[1] - start[1]) > POSE_TOLERANCE
    ):
        findings.append(
            Deviation(
                requirement=requirement,
                expected=f"TCP pose {list(start)} shifted {z_shift_mm:g} mm along z once the queue reached "
                "SetTrf",
                observed=f"{list(after)}",
                message="the queued SetTrf did not take effect when the queue reached it",
                transcript=transcript,
            )
        )
    return findings


@check(judges=("PROTO-*", "CMD-*"))
def motion_not_answered(
    requirement: str,
    received: Sequence[RobotMessage],
    asynchronous: Collection[int],
    transcript: tuple[TranscriptEntry, ...] = (),
) -> list[Finding]:
    """An accepted motion command gets no reply of its own (only events: checkpoints, EOB, EOM …).

    §3.2.2: "motion commands … do not return a response" when accepted; §3.1.4: they are queued.
    ``received`` is everything up to the barrier after the command; ``asynchronous`` the codes the robot
    sends on its own there.
    """
    replies = [message for message in received if message.code not in asynchronous]
    if not replies:
        return []
    return [
        Deviation(
            requirement=requirement,
            expected="no reply to an accepted motion command",
            observed=str(replies[0]),
            message="a motion command got a reply",
            transcript=transcript,
        )
    ]
