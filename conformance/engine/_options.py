"""How a run is configured (RunOptions) and what it runs against (Target)."""

from __future__ import annotations

import enum
from dataclasses import dataclass, field

from conformance.engine._waits import RUN_BOUND_S


class Profile(enum.StrEnum):
    """How hard a run looks: time budgets and Hypothesis example counts scale with it."""

    QUICK = "quick"
    STANDARD = "standard"
    THOROUGH = "thorough"


@dataclass(frozen=True)
class ProfileSettings:
    """``time_scale`` multiplies every case budget and suite wait; ``examples`` is for Hypothesis."""

    time_scale: float
    examples: int


PROFILE_SETTINGS: dict[Profile, ProfileSettings] = {
    Profile.QUICK: ProfileSettings(time_scale=0.5, examples=10),
    Profile.STANDARD: ProfileSettings(time_scale=1.0, examples=50),
    Profile.THOROUGH: ProfileSettings(time_scale=3.0, examples=300),
}

#: Conservative joint velocity for suite motion on a real robot (percent of the maximum).
DEFAULT_REAL_VELOCITY_PERCENT = 10.0
#: On the bundled emulator nothing can be hurt; full speed keeps the run short.
DEFAULT_EMULATOR_VELOCITY_PERCENT = 100.0


def velocity_percent(requested: float | None, emulated: bool) -> float:
    """The suite's motion velocity: ``requested`` (``--velocity``), else the target's default.

    Raises ValueError outside (0, 100] percent (the range of SetJointVel, MC › SetJointVel).
    """
    if requested is None:
        return DEFAULT_EMULATOR_VELOCITY_PERCENT if emulated else DEFAULT_REAL_VELOCITY_PERCENT
    if not 0 < requested <= 100:
        raise ValueError(f"the velocity must be in (0, 100] percent, not {requested:g}")
    return float(requested)


@dataclass(frozen=True)
class RunOptions:
    """Run-level knobs a case may read (``ctx.options``)."""

    allow_motion: bool = False
    profile: Profile = Profile.STANDARD
    seed: int = 0
    velocity_percent: float = DEFAULT_REAL_VELOCITY_PERCENT
    dry_run: bool = False
    connect_timeout_s: float = 5.0
    max_duration_s: float | None = None  # --max-duration; None: RUN_BOUND_S scaled by the profile
    #: The names of the checks the suite applies (``RunConfig.selected_checks`` of ``--checks`` and
    #: ``--exclude-checks``); None: every check. A check left out judges nothing (``suite.Driver.judge``).
    checks: frozenset[str] | None = None
    #: Replaces the profile's time scale (tests that prove a missing message shorten every wait).
    time_scale_override: float | None = None

    @property
    def run_bound_s(self) -> float:
        """The run ends by then, whatever the endpoint does (``_waits.RUN_BOUND_S``, README)."""
        if self.max_duration_s is not None:
            return self.max_duration_s
        return self.scaled(RUN_BOUND_S)

    @property
    def examples(self) -> int:
        """Hypothesis ``max_examples`` for this profile."""
        return PROFILE_SETTINGS[self.profile].examples

    @property
    def time_scale(self) -> float:
        if self.time_scale_override is not None:
            return self.time_scale_override
        return PROFILE_SETTINGS[self.profile].time_scale

    def scaled(self, seconds: float) -> float:
        """A time budget of the ``standard`` profile, scaled to this run's profile."""
        return seconds * self.time_scale


@dataclass
class Target:
    """The endpoint: from the command line, then ``banner`` and ``firmware`` from the first connection."""

    host: str
    control_port: int
    monitor_port: int
    stimulus_port: int | None = None
    emulated: bool = False
    banner: str | None = None
    firmware: str | None = None
    #: What the first connection told about the endpoint that the run must say once, at the start
    #: (no banner, another robot model, a firmware the specs do not cover).
    warnings: list[str] = field(default_factory=list)

    @property
    def is_emulator(self) -> bool:
        """The bundled emulator, or a target with a stimulus port (only emulators have one, interfaces.md).

        Such a target may be sent what a real robot must be spared (offline programs, reboots, a full
        queue); motion still needs ``--allow-motion`` unless the target is the bundled emulator.
        """
        return self.emulated or self.stimulus_port is not None

    @property
    def motion_allowed_by_default(self) -> bool:
        """Only the bundled emulator runs motion without ``--allow-motion``."""
        return self.emulated
