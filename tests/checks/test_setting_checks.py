"""setting_value_conforms: defaults after deactivation / boot, persistent values kept (§3.1.5)."""

from __future__ import annotations

from conformance.checks import Deviation, setting_value_conforms


def test_a_default_read_back_passes_and_numbers_compare_by_value() -> None:
    assert setting_value_conforms("PROTO-DEFAULTS-DEACTIVATION", "GetJointVel", ["25"], ["25.000"], "") == []
    assert setting_value_conforms("PROTO-PERSISTENT", "GetRobotName", ["x1"], ["x1"], "after reboot") == []


def test_a_value_not_reset_is_a_deviation_on_the_requirement() -> None:
    findings = setting_value_conforms(
        "PROTO-DEFAULTS-DEACTIVATION", "GetJointVel", ["25"], ["37"], "after DeactivateRobot"
    )
    assert len(findings) == 1 and isinstance(findings[0], Deviation)
    assert findings[0].requirement == "PROTO-DEFAULTS-DEACTIVATION"
    assert "37" in findings[0].observed


def test_a_missing_or_short_reading_is_a_deviation() -> None:
    assert setting_value_conforms("PROTO-PERSISTENT", "GetRobotName", ["x1"], None, "after reboot")
    assert setting_value_conforms("PROTO-DEFAULTS-BOOT", "GetTrf", ["0", "0", "0", "0"], ["0"], "")
    assert setting_value_conforms("PROTO-PERSISTENT", "GetRobotName", ["x1"], ["mcs500"], "")
