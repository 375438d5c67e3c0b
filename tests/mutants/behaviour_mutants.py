"""Broken emulators for the behaviour cases (§3.1.5 defaults and persistence, 1016, recovery mode)."""

from __future__ import annotations

from typing import Any

from conformance.emulator import Invocation, Robot, Settings
from conformance.emulator._robot import ActiveSegment, QueuedCommand, Value


class _SettingsKeptOnDeactivation(Settings):
    def reset_deactivation_settings(self) -> None:
        return


class SettingsKeptOnDeactivation(Robot):
    """DeactivateRobot keeps the motion settings (§3.1.5: they are re-initialised at deactivation)."""

    settings_class = _SettingsKeptOnDeactivation


class _PersistentLostOnReboot(Settings):
    def stored_or_default(self, name: str) -> tuple[Value, ...]:
        return self.default_of(name)


class PersistentLostOnReboot(Robot):
    """A reboot loads the factory value of persistent parameters (§3.1.5: they persist on the SD drive)."""

    settings_class = _PersistentLostOnReboot


class UnreachablePoseIgnored(Robot):
    """MovePose to a pose out of reach is silently skipped (Table 1: [1016] and error mode)."""

    def run_MovePose(self, item: QueuedCommand, now: float) -> ActiveSegment | None:
        target = item.target_pose if item.target_pose is not None else self._pose(item)
        if self.solve_pose(target, self.motion.joints, self.desired_elbow()) is None:
            return None
        return super().run_MovePose(item, now)


class RecoveryModeReplyMissing(Robot):
    """SetRecoveryMode(1) changes the mode without [2049] (Table 2, RC › SetRecoveryMode)."""

    def cmd_SetRecoveryMode(self, inv: Invocation) -> None:
        enabled = self._flag(inv)
        self.settings.store_values("SetRecoveryMode", (enabled,))
        if not enabled:
            self.emit_state(2050, self.text_for(2050))


#: (name, emulator config, case patterns, requirements a deviation must be reported on)
BEHAVIOUR_MUTANTS: tuple[tuple[str, dict[str, Any], tuple[str, ...], frozenset[str]], ...] = (
    (
        "settings-kept-on-deactivation",
        {"robot_class": SettingsKeptOnDeactivation},
        ("PROTO-DEFAULTS-DEACTIVATION",),
        frozenset({"PROTO-DEFAULTS-DEACTIVATION"}),
    ),
    (
        "persistent-lost-on-reboot",
        {"robot_class": PersistentLostOnReboot},
        ("PROTO-PERSISTENT",),
        frozenset({"PROTO-PERSISTENT"}),
    ),
    (
        "unreachable-pose-ignored",
        {"robot_class": UnreachablePoseIgnored},
        ("CODE-1016",),
        frozenset({"CODE-1016"}),
    ),
    (
        "recovery-mode-reply-missing",
        {"robot_class": RecoveryModeReplyMissing},
        ("CODE-2049",),
        frozenset({"CODE-2049"}),
    ),
)
