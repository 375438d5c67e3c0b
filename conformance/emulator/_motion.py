"""Trajectories of the emulated MCS500 as pure functions of time (MC chapter; BT › Position and velocity
modes).

A queued motion command becomes a :class:`Segment`: a start time on the event loop's monotonic clock,
a duration, and the joint set at any instant. Nothing here sleeps or touches a socket; the robot's
motion task plays the segments in real time and the monitoring cycle samples them.

Profiles are deliberately simple (an issue permits it): position moves use a synchronised trapezoidal
velocity profile — every joint starts and stops together, the slowest joint sets the duration —
Cartesian moves interpolate the pose on a straight line with a trapezoidal speed along the path, and
velocity moves run at a constant velocity until the velocity timeout (MC › SetVelTimeout) and stop just
before a joint limit without an error (MC › MoveJointsVel). Blending is not modelled: every move ends at
standstill (MC › SetBlending allows the robot to blend; it does not require it).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

from conformance.emulator._kinematics import JointLimits, JointVector, Pose, wrap_degrees

#: Top rated joint speeds at SetJointVel(100) (°/s, °/s, mm/s, °/s) and accelerations at
#: SetJointAcc(100). The manual leaves the maxima to the user manual (facts §2.1 MoveJointsVel); these are
#: plausible values of the same order, overridable through EmulatorConfig.
DEFAULT_MAX_JOINT_SPEED: JointVector = (420.0, 720.0, 1000.0, 2000.0)
DEFAULT_MAX_JOINT_ACCEL: JointVector = (4000.0, 7000.0, 10000.0, 20000.0)
#: Cartesian acceleration at SetCartAcc(100) (mm/s² and °/s²).
DEFAULT_MAX_CART_LINEAR_ACCEL = 10000.0
DEFAULT_MAX_CART_ANGULAR_ACCEL = 10000.0

ZERO_JOINTS: JointVector = (0.0, 0.0, 0.0, 0.0)


def _vec(values: list[float] | tuple[float, ...]) -> JointVector:
    return (values[0], values[1], values[2], values[3])


@dataclass(frozen=True)
class TrapezoidProfile:
    """Normalised progress s(τ) ∈ [0, 1] over [0, duration] with symmetric acceleration phases."""

    duration: float
    accel_time: float

    @classmethod
    def for_distance(cls, distance: float, speed: float, accel: float) -> TrapezoidProfile:
        """The fastest trapezoid covering ``distance`` with the speed and acceleration bounds."""
        if distance <= 0.0 or speed <= 0.0 or accel <= 0.0:
            return cls(0.0, 0.0)
        if distance <= speed * speed / accel:  # triangular: never reaches the speed
            accel_time = math.sqrt(distance / accel)
            return cls(2.0 * accel_time, accel_time)
        accel_time = speed / accel
        return cls(distance / speed + accel_time, accel_time)

    @classmethod
    def for_duration(cls, duration: float, accel_fraction: float = 0.25) -> TrapezoidProfile:
        """A trapezoid of a given duration (time-based move mode, MC › SetMoveMode(1))."""
        duration = max(duration, 0.0)
        return cls(duration, duration * min(max(accel_fraction, 0.0), 0.5))

    def progress(self, elapsed: float) -> float:
        duration, ramp = self.duration, self.accel_time
        if duration <= 0.0 or elapsed >= duration:
            return 1.0
        if elapsed <= 0.0:
            return 0.0
        if ramp <= 0.0:
            return elapsed / duration
        peak = 1.0 / (duration - ramp)
        accel = peak / ramp
        if elapsed < ramp:
            return 0.5 * accel * elapsed * elapsed
        if elapsed <= duration - ramp:
            return peak * (elapsed - 0.5 * ramp)
        remaining = duration - elapsed
        return 1.0 - 0.5 * accel * remaining * remaining

    def rate(self, elapsed: float) -> float:
        """ds/dτ (1/s)."""
        duration, ramp = self.duration, self.accel_time
        if duration <= 0.0 or elapsed <= 0.0 or elapsed >= duration:
            return 0.0
        if ramp <= 0.0:
            return 1.0 / duration
        peak = 1.0 / (duration - ramp)
        if elapsed < ramp:
            return peak * elapsed / ramp
        if elapsed <= duration - ramp:
            return peak
        return peak * (duration - elapsed) / ramp


class Segment:
    """One piece of trajectory; subclasses define the joint set as a function of elapsed time."""

    #: True for velocity-mode moves (stopped, not resumed, by PauseMotion; MC › MoveLinVelTrf).
    velocity_mode = False
    #: True when the robot stands still for the whole segment (Delay).
    stationary = False

    def __init__(self, start_time: float, duration: float) -> None:
        self.start_time = start_time
        self.duration = max(duration, 0.0)

    @property
    def end_time(self) -> float:
        return self.start_time + self.duration

    def joints_at(self, now: float) -> JointVector:
        raise NotImplementedError

    def joint_velocity_at(self, now: float, step: float = 1e-3) -> JointVector:
        if self.stationary or now <= self.start_time or now >= self.end_time:
            return ZERO_JOINTS
        before = self.joints_at(now - step / 2)
        after = self.joints_at(now + step / 2)
        return _vec([(b - a) / step for a, b in zip(before, after, strict=True)])

    def is_finished(self, now: float) -> bool:
        return now >= self.end_time


class HoldSegment(Segment):
    """Standing still for a time (MC › Delay; time-scaled by SetTimeScaling)."""

    stationary = True

    def __init__(self, start_time: float, duration: float, joints: JointVector) -> None:
        super().__init__(start_time, duration)
        self.joints = joints

    def joints_at(self, now: float) -> JointVector:
        return self.joints


class JointSegment(Segment):
    """A synchronised joint-space move (MoveJoints, MoveJointsRel, MovePose, MoveJump legs)."""

    def __init__(self, start_time: float, start: JointVector, end: JointVector, profile: TrapezoidProfile):
        super().__init__(start_time, profile.duration)
        self.start = start
        self.end = end
        self.profile = profile

    def joints_at(self, now: float) -> JointVector:
        s = self.profile.progress(now - self.start_time)
        return _vec([a + (b - a) * s for a, b in zip(self.start, self.end, strict=True)])


class CartesianSegment(Segment):
    """A straight line of the TCP in the WRF with linear interpolation of γ (MoveLin, MoveLinRel*)."""

    def __init__(
        self,
        start_time: float,
        start_pose: Pose,
        end_pose: Pose,
        start_joints: JointVector,
        solve: Callable[[Pose, JointVector], JointVector | None],
        profile: TrapezoidProfile,
    ) -> None:
        super().__init__(start_time, profile.duration)
        self.start_pose = start_pose
        self.end_pose = end_pose
        self.start_joints = start_joints
        self.solve = solve
        self.profile = profile
        self._last: tuple[float, JointVector] = (-1.0, start_joints)

    def pose_at_progress(self, s: float) -> Pose:
        a, b = self.start_pose, self.end_pose
        return Pose(
            a.x + (b.x - a.x) * s,
            a.y + (b.y - a.y) * s,
            a.z + (b.z - a.z) * s,
            a.gamma + (b.gamma - a.gamma) * s,
        )

    def joints_at(self, now: float) -> JointVector:
        s = self.profile.progress(now - self.start_time)
        if self._last[0] == s:
            return self._last[1]
        joints = self.solve(self.pose_at_progress(s), self._last[1])
        if joints is None:  # checked when planned; keep the last reachable set if rounding disagrees
            joints = self._last[1]
        self._last = (s, joints)
        return joints


class JointVelocitySegment(Segment):
    """Constant joint velocity until the timeout, stopping just before a joint limit (MC › MoveJointsVel)."""

    velocity_mode = True

    def __init__(
        self,
        start_time: float,
        start: JointVector,
        velocity: JointVector,
        timeout: float,
        limits: JointLimits,
    ):
        stop_after = timeout
        for index, speed in enumerate(velocity):
            if speed > 0:
                stop_after = min(stop_after, max(0.0, (limits.upper[index] - start[index]) / speed))
            elif speed < 0:
                stop_after = min(stop_after, max(0.0, (limits.lower[index] - start[index]) / speed))
        super().__init__(start_time, stop_after)
        self.start = start
        self.velocity = velocity

    def joints_at(self, now: float) -> JointVector:
        elapsed = min(max(now - self.start_time, 0.0), self.duration)
        return _vec([p + v * elapsed for p, v in zip(self.start, self.velocity, strict=True)])


class CartesianVelocitySegment(Segment):
    """Constant TCP velocity until the timeout; stops (no error) where the next pose is unreachable."""

    velocity_mode = True

    def __init__(
        self,
        start_time: float,
        start_pose: Pose,
        start_joints: JointVector,
        linear: tuple[float, float, float],
        angular: float,
        timeout: float,
        solve: Callable[[Pose, JointVector], JointVector | None],
        step: float = 0.005,
    ) -> None:
        self.start_pose = start_pose
        self.linear = linear
        self.angular = angular
        self.solve = solve
        # Find where the path leaves the reachable set, in steps of 5 ms.
        samples: list[JointVector] = [start_joints]
        elapsed = 0.0
        while elapsed < timeout:
            elapsed = min(timeout, elapsed + step)
            joints = solve(self.pose_after(elapsed), samples[-1])
            if joints is None:
                elapsed -= step
                break
            samples.append(joints)
        super().__init__(start_time, max(elapsed, 0.0))
        self._samples = samples
        self._step = step

    def pose_after(self, elapsed: float) -> Pose:
        p = self.start_pose
        vx, vy, vz = self.linear
        return Pose(
            p.x + vx * elapsed, p.y + vy * elapsed, p.z + vz * elapsed, p.gamma + self.angular * elapsed
        )

    def joints_at(self, now: float) -> JointVector:
        elapsed = min(max(now - self.start_time, 0.0), self.duration)
        index = min(int(elapsed / self._step), len(self._samples) - 1)
        base = self._samples[index]
        following = self._samples[min(index + 1, len(self._samples) - 1)]
        fraction = (elapsed - index * self._step) / self._step if index + 1 < len(self._samples) else 0.0
        return _vec([a + (b - a) * fraction for a, b in zip(base, following, strict=True)])


def joint_move_profile(
    start: JointVector,
    end: JointVector,
    speed: JointVector,
    accel: JointVector,
) -> TrapezoidProfile:
    """Synchronised trapezoid: the joint needing the longest time sets the duration and the ramps."""
    best = TrapezoidProfile(0.0, 0.0)
    for index in range(4):
        distance = abs(end[index] - start[index])
        candidate = TrapezoidProfile.for_distance(distance, speed[index], accel[index])
        if candidate.duration > best.duration:
            best = candidate
    return best


def cartesian_move_profile(
    start: Pose,
    end: Pose,
    linear_speed: float,
    angular_speed: float,
    linear_accel: float,
    angular_accel: float,
) -> TrapezoidProfile:
    """Trapezoid along a straight line, limited by the linear and the angular speed (MC › SetCartLinVel)."""
    distance = math.dist(start.as_tuple()[:3], end.as_tuple()[:3])
    rotation = abs(end.gamma - start.gamma)
    linear = TrapezoidProfile.for_distance(distance, linear_speed, linear_accel)
    angular = TrapezoidProfile.for_distance(rotation, angular_speed, angular_accel)
    return linear if linear.duration >= angular.duration else angular


def path_is_reachable(
    start_pose: Pose,
    end_pose: Pose,
    start_joints: JointVector,
    solve: Callable[[Pose, JointVector], JointVector | None],
    samples: int = 64,
) -> tuple[bool, JointVector]:
    """Whether every sampled pose of a straight line has a solution (Table 1, 1016 'along the path').

    Returns the joint set at the end of the line (the start set when unreachable).
    """
    joints = start_joints
    for index in range(1, samples + 1):
        s = index / samples
        pose = Pose(
            start_pose.x + (end_pose.x - start_pose.x) * s,
            start_pose.y + (end_pose.y - start_pose.y) * s,
            start_pose.z + (end_pose.z - start_pose.z) * s,
            start_pose.gamma + (end_pose.gamma - start_pose.gamma) * s,
        )
        solved = solve(pose, joints)
        if solved is None:
            return False, start_joints
        # Cartesian moves stay in one workspace zone: a jump of the elbow sign is a singularity crossing.
        if joints[1] * solved[1] < 0 and abs(joints[1] - solved[1]) > 1.0:
            return False, start_joints
        joints = solved
    return True, joints


def shortest_rotation(start_gamma: float, end_gamma: float) -> float:
    """End γ unwrapped to the start so that the interpolation rotates the short way."""
    return start_gamma + wrap_degrees(end_gamma - start_gamma)
