"""Every command of the facts reference has an entry (issue 3): the manual's pages, group by group.

The names are transcribed here (from reference/mcs500-api-facts.md §2, 189 pages in 8 chapters plus 3
names without a page) so the test needs nothing outside the repository.
"""

from __future__ import annotations

import pytest

from conformance.spec import SpecSet

MANUAL_COMMANDS: dict[str, tuple[str, ...]] = {
    "motion": (
        "Delay",
        "MoveJoints",
        "MoveJointsRel",
        "MoveJointsVel",
        "MoveJump",
        "MoveLin",
        "MoveLinRelTrf",
        "MoveLinRelWrf",
        "MoveLinVelTrf",
        "MoveLinVelWrf",
        "MovePose",
        "SetAutoConf",
        "SetAutoConfTurn",
        "SetBlending",
        "SetCartAcc",
        "SetCartAngVel",
        "SetCartLinVel",
        "SetCheckpoint",
        "SetConf",
        "SetConfTurn",
        "SetJointAcc",
        "SetJointVel",
        "SetJointVelLimit",
        "SetMoveDuration",
        "SetMoveDurationCfg",
        "SetMoveJumpApproachVel",
        "SetMoveJumpHeight",
        "SetMoveMode",
        "SetPayload",
        "SetTorqueLimits",
        "SetTorqueLimitsCfg",
        "SetTrf",
        "SetVelTimeout",
        "SetWrf",
    ),
    "configuration": (
        "EnableEtherNetIp",
        "EnableProfinet",
        "SetCalibrationCfg",
        "SetJointLimits",
        "SetJointLimitsCfg",
        "SetNetworkOptions",
        "SetPStop2Cfg",
        "SetRobotName",
        "SetSimModeCfg",
        "SwitchToEtherCat",
    ),
    "robot control": (
        "ActivateRobot",
        "ActivateSim",
        "ClearMotion",
        "ConnectionWatchdog",
        "DeactivateRobot",
        "DeactivateSim",
        "Home",
        "LogTrace",
        "LogUserCommands",
        "PauseMotion",
        "RebootRobot",
        "ResetError",
        "ResumeMotion",
        "SetCtrlPortMonitoring",
        "SetEob",
        "SetEom",
        "SetMonitoringInterval",
        "SetOfflineProgramLoop",
        "SetRealTimeMonitoring",
        "SetRecoveryMode",
        "SetRtc",
        "SetTimeScaling",
        "StartProgram",
        "StartSaving",
        "StopSaving",
        "SyncCmdQueue",
        "TcpDump",
        "TcpDumpStop",
    ),
    "data request": (
        "GetAutoConf",
        "GetAutoConfTurn",
        "GetBlending",
        "GetCalibrationCfg",
        "GetCartAcc",
        "GetCartAngVel",
        "GetCartLinVel",
        "GetCheckpoint",
        "GetCheckpointDiscarded",
        "GetConf",
        "GetConfTurn",
        "GetEthernetIpEnabled",
        "GetFwVersion",
        "GetJointAcc",
        "GetJointLimits",
        "GetJointLimitsCfg",
        "GetJointVel",
        "GetJointVelLimit",
        "GetModelJointLimits",
        "GetMonitoringInterval",
        "GetMoveDuration",
        "GetMoveDurationCfg",
        "GetMoveJumpApproachVel",
        "GetMoveJumpHeight",
        "GetMoveMode",
        "GetNetworkOptions",
        "GetPStop2Cfg",
        "GetPayload",
        "GetProductType",
        "GetProfinetEnabled",
        "GetRealTimeMonitoring",
        "GetRecoveryMode",
        "GetRobotCalibrated",
        "GetRobotName",
        "GetRobotSerial",
        "GetSimModeCfg",
        "GetTimeScaling",
        "GetTorqueLimits",
        "GetTorqueLimitsCfg",
        "GetTrf",
        "GetVelTimeout",
        "GetWrf",
    ),
    "real-time data request": (
        "GetCmdPendingCount",
        "GetOperationMode",
        "GetRtAccelerometer",
        "GetRtCartPos",
        "GetRtCartVel",
        "GetRtConf",
        "GetRtConfTurn",
        "GetRtJointPos",
        "GetRtJointTorq",
        "GetRtJointVel",
        "GetRtTargetCartPos",
        "GetRtTargetCartVel",
        "GetRtTargetConf",
        "GetRtTargetConfTurn",
        "GetRtTargetJointPos",
        "GetRtTargetJointTorq",
        "GetRtTargetJointVel",
        "GetRtTrf",
        "GetRtWrf",
        "GetRtc",
        "GetSafetyStopStatus",
        "GetStatusRobot",
        "GetTorqueLimitsStatus",
    ),
    "work zone and collision": (
        "GetCollisionCfg",
        "GetCollisionStatus",
        "GetToolSphere",
        "GetWorkZoneCfg",
        "GetWorkZoneLimits",
        "GetWorkZoneStatus",
        "SetCollisionCfg",
        "SetToolSphere",
        "SetWorkZoneCfg",
        "SetWorkZoneLimits",
    ),
    "optional accessories": (
        "GetIoSim",
        "GetRtInputState",
        "GetRtIoStatus",
        "GetRtOutputState",
        "GetRtVacuumPressure",
        "GetRtVacuumState",
        "GetVacuumPurgeDuration",
        "GetVacuumThreshold",
        "SetIoSim",
        "SetOutputState",
        "SetOutputState_Immediate",
        "SetVacuumPurgeDuration",
        "SetVacuumPurgeDuration_Immediate",
        "SetVacuumThreshold",
        "SetVacuumThreshold_Immediate",
        "VacuumGrip",
        "VacuumGrip_Immediate",
        "VacuumRelease",
        "VacuumRelease_Immediate",
        "GetExtToolFwVersion",
        "GetExtToolSim",
        "GetGripperForce",
        "GetGripperRange",
        "GetGripperVel",
        "GetRtExtToolStatus",
        "GetRtGripperForce",
        "GetRtGripperPos",
        "GetRtGripperState",
        "GetRtValveState",
        "GripperClose",
        "GripperOpen",
        "MoveGripper",
        "SetExtToolSim",
        "SetGripperForce",
        "SetGripperRange",
        "SetGripperVel",
        "SetValveState",
    ),
    "variables": (
        "CreateVariable",
        "DeleteVariable",
        "GetVariable",
        "ListVariables",
        "SetVariable",
    ),
    "named without a page": (
        "GetJoints",
        "GetPose",
        "GetStatusGripper",
    ),
}

#: facts §10: commands with a page of their own, per chapter, and the Meca500-only ones among them.
PAGES_PER_CHAPTER = {
    "motion": 34,
    "configuration": 10,
    "robot control": 28,
    "data request": 42,
    "real-time data request": 23,
    "work zone and collision": 10,
    "optional accessories": 37,
    "variables": 5,
}
MECA500_ONLY_PAGES = 21


def test_the_transcribed_lists_have_the_counts_of_the_facts_reference() -> None:
    pages = {group: len(names) for group, names in MANUAL_COMMANDS.items() if group != "named without a page"}
    assert pages == PAGES_PER_CHAPTER
    assert sum(pages.values()) == 189
    assert len(MANUAL_COMMANDS["named without a page"]) == 3


@pytest.mark.parametrize("group", sorted(MANUAL_COMMANDS))
def test_every_command_of_the_manual_has_an_entry(repository_specs: SpecSet, group: str) -> None:
    missing = [name for name in MANUAL_COMMANDS[group] if name not in repository_specs.commands]
    assert missing == []


def test_exactly_the_manuals_meca500_only_commands_are_marked_meca500(repository_specs: SpecSet) -> None:
    paged = {
        name for group, names in MANUAL_COMMANDS.items() if group != "named without a page" for name in names
    }
    meca500_only = {name for name in paged if repository_specs.commands[name].robots == ("meca500",)}
    assert len(meca500_only) == MECA500_ONLY_PAGES
    assert {"Home", "SetOfflineProgramLoop", "GetRtAccelerometer"} <= meca500_only


def test_entries_beyond_the_manual_are_marked_with_their_source(repository_specs: SpecSet) -> None:
    manual = {name for names in MANUAL_COMMANDS.values() for name in names}
    extra = {name: spec for name, spec in repository_specs.commands.items() if name not in manual}
    assert set(extra) == {"GetFwVersionFull", "GetRtTemperature", "GetRtI2t", "ResetPStop2"}
    assert {spec.source for spec in extra.values()} == {"mecademicpy"}
    assert {repository_specs.commands[name].source for name in MANUAL_COMMANDS["named without a page"]} == {
        "manual-no-page"
    }
