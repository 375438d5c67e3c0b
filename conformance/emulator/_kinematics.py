"""SCARA kinematics of the MCS500 (facts §7; BT › Joint numbering, Pose, Reference frames).

Joints 1, 2 and 4 are revolute (degrees), joint 3 is the spline-shaft translation d3 (mm, 0 = fully up,
negative downwards). A pose is {x, y, z, γ}: a position plus one rotation about the vertical axis; all
frames have z up, so every frame transform is a planar rotation plus a translation.

Link lengths are not printed in the manual; facts §7 derives L1 = 125 mm and L2 = 100 mm from the
workspace figure (R225 = L1 + L2, R72 at θ2 = ±145°). The robot profile (``geometry``) may override them.
The elbow configuration ce is the sign of θ2 (errata I-20: the manual's text names θ3, but on the MCS500
the elbow is joint 2), 0 at the elbow singularity θ2 = 0.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

JointVector = tuple[float, float, float, float]


@dataclass(frozen=True)
class Pose:
    """A 4-axis pose: x, y, z in mm and γ (rotation about z) in degrees."""

    x: float
    y: float
    z: float
    gamma: float

    def as_tuple(self) -> tuple[float, float, float, float]:
        return (self.x, self.y, self.z, self.gamma)


IDENTITY = Pose(0.0, 0.0, 0.0, 0.0)


def wrap_degrees(angle: float) -> float:
    """The angle in (-180, 180]."""
    wrapped = math.fmod(angle + 180.0, 360.0)
    if wrapped <= 0.0:
        wrapped += 360.0
    return wrapped - 180.0


def compose(a: Pose, b: Pose) -> Pose:
    """Pose of frame b given in frame a, expressed in a's parent frame (a ∘ b)."""
    rad = math.radians(a.gamma)
    cos, sin = math.cos(rad), math.sin(rad)
    return Pose(
        a.x + cos * b.x - sin * b.y,
        a.y + sin * b.x + cos * b.y,
        a.z + b.z,
        a.gamma + b.gamma,
    )


def invert(a: Pose) -> Pose:
    """The inverse transform of a."""
    rad = math.radians(a.gamma)
    cos, sin = math.cos(rad), math.sin(rad)
    return Pose(-(cos * a.x + sin * a.y), -(-sin * a.x + cos * a.y), -a.z, -a.gamma)


def elbow_configuration(theta2: float, tolerance: float = 1e-6) -> int:
    """ce: 1 (righty) for θ2 > 0, -1 (lefty) for θ2 < 0, 0 at the elbow singularity (facts §7)."""
    if abs(theta2) <= tolerance:
        return 0
    return 1 if theta2 > 0 else -1


def turn_configuration(theta4: float) -> int:
    """ct such that -180° + ct·360° < θ4 ≤ 180° + ct·360° (MC › SetConfTurn; facts §7)."""
    return math.ceil((theta4 - 180.0) / 360.0 - 1e-12)


@dataclass(frozen=True)
class ScaraGeometry:
    """Arm lengths and the flange height at d3 = 0 (mm)."""

    link1_mm: float = 125.0
    link2_mm: float = 100.0
    flange_z_at_zero_mm: float = 0.0

    def flange_pose(self, joints: JointVector) -> Pose:
        """Forward kinematics: the FRF in the BRF for the joint set θ1, θ2, d3, θ4."""
        theta1, theta2, d3, theta4 = joints
        t1 = math.radians(theta1)
        t12 = math.radians(theta1 + theta2)
        return Pose(
            self.link1_mm * math.cos(t1) + self.link2_mm * math.cos(t12),
            self.link1_mm * math.sin(t1) + self.link2_mm * math.sin(t12),
            self.flange_z_at_zero_mm + d3,
            theta1 + theta2 + theta4,
        )

    def inverse(self, flange: Pose, elbow: int, theta4_near: float) -> JointVector | None:
        """Inverse kinematics for one elbow configuration (elbow 1: θ2 ≥ 0, -1: θ2 ≤ 0).

        Returns None when the position is out of the annulus the two links can reach. θ4 is chosen among
        γ - θ1 - θ2 + k·360° as the value nearest to ``theta4_near`` (the turn is free on this robot).
        """
        l1, l2 = self.link1_mm, self.link2_mm
        r2 = flange.x * flange.x + flange.y * flange.y
        cos_t2 = (r2 - l1 * l1 - l2 * l2) / (2.0 * l1 * l2)
        if cos_t2 > 1.0 + 1e-9 or cos_t2 < -1.0 - 1e-9:
            return None
        cos_t2 = max(-1.0, min(1.0, cos_t2))
        t2 = math.acos(cos_t2) * (1.0 if elbow >= 0 else -1.0)
        t1 = math.atan2(flange.y, flange.x) - math.atan2(l2 * math.sin(t2), l1 + l2 * math.cos(t2))
        theta1 = wrap_degrees(math.degrees(t1))
        theta2 = math.degrees(t2)
        theta4 = flange.gamma - theta1 - theta2
        theta4 += 360.0 * round((theta4_near - theta4) / 360.0)
        return (theta1, theta2, flange.z - self.flange_z_at_zero_mm, theta4)


@dataclass(frozen=True)
class JointLimits:
    """Inclusive limits of the four joints (°, °, mm, °)."""

    lower: JointVector
    upper: JointVector

    def violation(self, joints: JointVector, tolerance: float = 1e-6) -> int | None:
        """The 0-based index of the first joint outside its limits, or None."""
        for index, value in enumerate(joints):
            if value < self.lower[index] - tolerance or value > self.upper[index] + tolerance:
                return index
        return None


class Kinematics:
    """Forward/inverse kinematics including the WRF (w.r.t. BRF) and the TRF (w.r.t. FRF)."""

    def __init__(self, geometry: ScaraGeometry) -> None:
        self.geometry = geometry

    def tool_pose(self, joints: JointVector, wrf: Pose, trf: Pose) -> Pose:
        """The TRF w.r.t. the WRF (what GetPose / GetRtTargetCartPos report)."""
        return compose(invert(wrf), compose(self.geometry.flange_pose(joints), trf))

    def joints_for(
        self,
        target: Pose,
        wrf: Pose,
        trf: Pose,
        current: JointVector,
        limits: JointLimits,
        elbow: int | None,
    ) -> JointVector | None:
        """Joint set placing the TRF at ``target`` (in WRF); None when out of reach for the conf.

        ``elbow`` is the desired configuration (None = automatic: the solution nearest to ``current``
        within the limits is taken).
        """
        flange = compose(compose(wrf, target), invert(trf))
        candidates = [elbow] if elbow in (-1, 1) else [1, -1]
        solutions: list[JointVector] = []
        for conf in candidates:
            joints = self.geometry.inverse(flange, conf if conf is not None else 1, current[3])
            if joints is not None and limits.violation(joints) is None:
                solutions.append(joints)
        if not solutions:
            return None
        return min(solutions, key=lambda j: sum((a - b) ** 2 for a, b in zip(j, current, strict=True)))
