"""Behaviour the chapter documents beyond a single reply: default values (§3.1.5) across deactivation and
reboot, motion errors (Table 1: 1010/1012, 1016, 1033; Table 2: 3051), the full motion queue (1000),
recovery mode (2049/2050/2051), the simulated MVK01 (2172, 2173, 2342), program saving and running (1030,
1031, 2063, 3013) and variable errors (1552, 1553).

Every wait is for an event or a barrier with a deadline; every setting changed is restored; motion is
the planner's (small, inside the joint envelope, back to where it started).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping, Sequence
from typing import TYPE_CHECKING

from conformance.checks import (
    ExpectedMessage,
    error_mode_entered,
    messages_of,
    reply_code_documented,
    sequence_connection_closed,
    sequence_step_conformance,
    setting_value_conforms,
    status_after_command,
    values_of,
)
from conformance.engine import SuiteError
from conformance.suite._arguments import number_text
from conformance.suite._cases import make_case
from conformance.suite._driver import ACTIVATION_WAIT_S, EVENT_WAIT_S, MOTION_WAIT_S, REPLY_WAIT_S, Driver
from conformance.suite._errors import stimulate
from conformance.suite._motion_plan import MotionPlanner, run_with_planner
from conformance.transport import DeadlineExceeded, LinkError, ReceivedMessage

if TYPE_CHECKING:
    from conformance.engine import Case, CaseContext
    from conformance.spec import CommandSpec, SpecSet

#: Motion settings changed before DeactivateRobot (values other than every default; §3.1.5).
DEACTIVATION_SETTINGS: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("SetJointVel", ("37",)),
    ("SetJointAcc", ("60",)),
    ("SetCartLinVel", ("123",)),
    ("SetCartAngVel", ("30",)),
    ("SetBlending", ("50",)),
    ("SetVelTimeout", ("0.2",)),
    ("SetTrf", ("1", "2", "3", "4")),
)
#: Boot settings changed before the reboot (initialised at every boot, §3.1.5).
BOOT_SETTINGS: tuple[tuple[str, tuple[str, ...]], ...] = (("SetTimeScaling", ("50",)),)
#: The name a persistent setting gets across the reboot (CC › SetRobotName: letters, digits, hyphens).
REBOOT_NAME = "conformance-reboot"
#: Program number the suite saves (RC › StartSaving: n ≤ 500), never one a user is likely to have.
PROGRAM_NUMBER = 499
#: A velocity above any recovery-mode limit (RC › SetRecoveryMode: "significantly reduced").
RECOVERY_REQUEST = "100"
#: Flooding the queue costs more than 2 s on a slow link: only under these profiles on real robots.
FLOOD_PROFILES = frozenset({"standard", "thorough"})


def _profile_setting(command: CommandSpec) -> str | None:
    """The robot-profile setting of a one-argument setter: its argument's ``profile: settings.<key>``
    in commands.yaml (``SetJointVel`` → ``joint_vel``), or None."""
    if len(command.args) != 1:
        return None
    reference = command.args[0].profile or ""
    section, _, key = reference.partition(".")
    return key if section == "settings" and key and "." not in key else None


def _default(specs: SpecSet, command: CommandSpec) -> list[str] | None:
    """The default of a setter: the robot profile's, else commands.yaml's ``default`` (None: not stated)."""
    key = _profile_setting(command)
    profile = specs.robot.settings.get(key) if key is not None else None
    if profile is not None and isinstance(profile.default, int | float):
        return [number_text(profile.default)]
    default = command.default
    if isinstance(default, dict):
        values = [default.get(arg.name) for arg in command.args]
        return None if any(v is None for v in values) else [str(v) for v in values]
    if isinstance(default, list | tuple):
        return [str(v) for v in default]
    if isinstance(default, int | float) and not isinstance(default, bool):
        return [number_text(default)]
    if isinstance(default, str) and default != "*" and " " not in default:
        return [default]
    return None


def _expect(
    driver: Driver,
    requirement: str,
    step: str,
    received: Sequence[ReceivedMessage],
    expected: Sequence[ExpectedMessage],
    any_order: bool = True,
) -> None:
    driver.judge(sequence_step_conformance, expected, messages_of(received), any_order, requirement, step)


def _wait(driver: Driver, codes: set[int], mark: int, timeout: float = 5.0) -> bool:
    try:
        driver.wait_for(codes, since=mark, timeout=timeout)
        return True
    except DeadlineExceeded:
        return False


def _case(
    specs: SpecSet,
    case_id: str,
    title: str,
    func: Callable[[CaseContext], None],
    requirements: Sequence[str] = (),
    markers: Sequence[str] = ("command",),
    needs: Sequence[str] = (),
    budget_s: float = 40.0,
) -> Case:
    return make_case(
        specs,
        case_id,
        title,
        func,
        requirements=requirements,
        markers=markers,
        needs=needs,
        budget_s=budget_s,
    )


# ---------------------------------------------------------------------------------- §3.1.5 defaults
def _deactivate_by_command(driver: Driver) -> str:
    driver.deactivate()
    return "after DeactivateRobot and ActivateRobot (its default)"


def _deactivate_by_estop(driver: Driver) -> str:
    """§3.1.5: motion settings "are also initialized every time the robot is deactivated (e.g., after an
    emergency stop)"; §3.3.3: the E-Stop deactivates the robot; released, then Reset, it can be activated."""
    mark = driver.control.mark()
    stimulate(driver, "estop 1")
    try:
        driver.wait_for({2004}, since=mark, timeout=EVENT_WAIT_S)
    except DeadlineExceeded:
        pass  # the [2004] is judged by SEQ-ESTOP; the state is what matters here
    stimulate(driver, "estop 0")
    stimulate(driver, "reset")
    return "after an E-Stop, the Reset button and ActivateRobot (its default)"


def defaults_on_deactivation(ctx: CaseContext) -> None:
    _defaults_after(ctx, _deactivate_by_command)


def defaults_after_estop(ctx: CaseContext) -> None:
    _defaults_after(ctx, _deactivate_by_estop)


def _defaults_after(ctx: CaseContext, deactivate: Callable[[Driver], str]) -> None:
    driver = Driver(ctx)
    specs = driver.specs
    requirement = "PROTO-DEFAULTS-DEACTIVATION"
    driver.known_state(activated=True)
    changed = [(specs.commands[name], args) for name, args in DEACTIVATION_SETTINGS if name in specs.commands]
    before = {command.name: driver.read_setting(command) for command, _ in changed}
    try:
        for command, args in changed:
            driver.exchange(f"{command.name}({','.join(args)})")
        when = deactivate(driver)
        driver.activate()
        for command, _ in changed:
            default = _default(specs, command)
            if default is None:
                continue
            driver.judge(
                setting_value_conforms,
                requirement,
                command.readback or command.name,
                default,
                driver.read_setting(command),
                when,
            )
    finally:
        driver.known_state(activated=True)
        for command, _ in changed:
            driver.restore_setting(command, before[command.name])


def _reconnect(driver: Driver, deadline_s: float) -> None:
    """Reconnect the shared session once the robot has booted (polling the connection, with a deadline)."""
    end = time.monotonic() + driver.wait_s(deadline_s)
    while True:
        try:
            driver.status()
            return
        except LinkError:
            if time.monotonic() >= end:
                raise
            time.sleep(0.1)  # the robot is still booting: nothing to wait for but the listening socket


def persistent_across_reboot(ctx: CaseContext) -> None:
    driver = Driver(ctx)
    specs = driver.specs
    if not ctx.target.is_emulator:
        ctx.skip("RebootRobot restarts the robot: only on an emulator (a run with --stimulus-port)")
    persistent = "PROTO-PERSISTENT"
    boot = "PROTO-DEFAULTS-BOOT"
    reboot = specs.commands["RebootRobot"]
    name_setter = specs.commands["SetRobotName"]
    driver.known_state(activated=False)
    original = driver.read_setting(name_setter)
    if original is None:
        ctx.skip("GetRobotName gave no name to restore")
    name = REBOOT_NAME if original[0] != REBOOT_NAME else REBOOT_NAME + "2"
    boot_changed = [(specs.commands[n], args) for n, args in BOOT_SETTINGS if n in specs.commands]
    boot_before = {command.name: driver.read_setting(command) for command, _ in boot_changed}
    try:
        driver.exchange(f"SetRobotName({name})")
        for command, args in boot_changed:
            driver.exchange(f"{command.name}({','.join(args)})")
        link = driver.control
        mark = driver.send("RebootRobot()")
        closed = link.closed_by_peer(driver.wait_s(ACTIVATION_WAIT_S))
        replies = [m for m in link.since(mark) if m.message is not None]
        if replies and replies[0].message is not None:
            driver.judge(
                reply_code_documented, reboot, replies[0].message, specs.codes, model=specs.robot.serves
            )
        waited = driver.wait_s(ACTIVATION_WAIT_S)
        driver.judge(sequence_connection_closed, closed, waited, reboot.id, "RebootRobot (§3.3.8)")
        if not closed:
            return
        _reconnect(driver, ACTIVATION_WAIT_S)
        driver.judge(
            setting_value_conforms,
            persistent,
            name_setter.readback or name_setter.name,
            [name],
            driver.read_setting(name_setter),
            "after RebootRobot (a persistent parameter keeps the value last set)",
        )
        for command, _ in boot_changed:
            default = _default(specs, command)
            if default is not None:
                driver.judge(
                    setting_value_conforms,
                    boot,
                    command.readback or command.name,
                    default,
                    driver.read_setting(command),
                    "after RebootRobot (initialised at boot)",
                )
    finally:
        if ctx.target.stimulus_port is not None:
            stimulate(driver, "reset")  # §3.3.8: motors powered again by the Reset button ([3083][0])
        driver.known_state(activated=False)
        driver.exchange(f"SetRobotName({original[0]})")
        for command, _ in boot_changed:
            driver.restore_setting(command, boot_before[command.name])


# ---------------------------------------------------------------------------------- motion errors
def _judge_motion_error(driver: Driver, code: int, mark: int, alternates: tuple[int, ...] = ()) -> None:
    codes = {code, *alternates}
    seen = _wait(driver, codes, mark)
    window = driver.control.since(mark)
    got = next((m.code for m in window if m.code in codes), code)
    spec = driver.specs.codes[got if got is not None else code]
    driver.judge(error_mode_entered, spec, driver.status_message(), seen)
    if alternates:
        _expect(driver, f"CODE-{code}", "the blocked move", window, [ExpectedMessage(code, None, alternates)])


def unreachable_pose(driver: Driver, planner: MotionPlanner) -> None:
    planner.working_posture()
    _x, _y, z, gamma = planner.pose()
    geometry = driver.specs.robot.geometry
    reach = sum(float(str(geometry.get(key, 125.0))) for key in ("link1_mm", "link2_mm"))
    mark = driver.control.mark()
    args = [number_text(reach + 200.0), "0", number_text(z), number_text(gamma)]
    driver.exchange(f"MovePose({','.join(args)})")
    _judge_motion_error(driver, 1016, mark)


def start_conf_mismatch(driver: Driver, planner: MotionPlanner) -> None:
    planner.working_posture()
    auto_conf = driver.specs.commands["SetAutoConf"]
    previous = driver.read_setting(auto_conf)
    elbow = 1 if planner.joints()[1] > 0 else -1
    pose = planner.pose()
    try:
        mark = driver.control.mark()
        driver.exchange(f"SetConf({-elbow})")
        driver.exchange("MoveLin(" + ",".join(number_text(v) for v in pose) + ")")
        _judge_motion_error(driver, 1033, mark)
    finally:
        driver.known_state(activated=True)
        driver.restore_setting(auto_conf, previous if previous is not None else ["1"])


def reorientation_180(driver: Driver, planner: MotionPlanner) -> None:
    planner.working_posture()
    joints = planner.joints()
    limits = driver.specs.robot.joints.get("theta4")
    low = limits.min if limits is not None and limits.min is not None else -180.0
    high = limits.max if limits is not None and limits.max is not None else 180.0
    turn = 180.0 if joints[3] + 185.0 <= high else -180.0 if joints[3] - 185.0 >= low else 0.0
    if turn == 0.0:
        driver.ctx.skip("joint 4 has no room for a 180 degree reorientation")
    x, y, z, gamma = planner.pose()
    mark = driver.control.mark()
    driver.exchange("MoveLin(" + ",".join(number_text(v) for v in (x, y, z, gamma + turn)) + ")")
    planner.moved = True
    _judge_motion_error(driver, 1010, mark, (1012,))  # ERRATA-I-39: either code


def move_duration_too_short(driver: Driver, planner: MotionPlanner) -> None:
    commands = driver.specs.commands
    setters = [commands[n] for n in ("SetMoveMode", "SetMoveDurationCfg", "SetMoveDuration")]
    before = {command.name: driver.read_setting(command) for command in setters}
    target = planner.joint_target()
    try:
        mark = driver.control.mark()
        for text in ("SetMoveMode(1)", "SetMoveDurationCfg(4)", "SetMoveDuration(0.001)"):
            driver.exchange(text)
        driver.exchange("MoveJoints(" + ",".join(number_text(v) for v in target) + ")")
        planner.moved = True
        _judge_motion_error(driver, 3051, mark)
    finally:
        driver.known_state(activated=True)
        for command in setters:
            driver.restore_setting(command, before[command.name])


def queue_full(driver: Driver, planner: MotionPlanner) -> None:
    ctx = driver.ctx
    if not ctx.target.is_emulator and str(ctx.options.profile) not in FLOOD_PROFILES:
        ctx.skip("flooding the motion queue takes long on a robot: standard and thorough profiles only")
    requirement = "PROTO-QUEUE-FULL"
    code_1000 = "CODE-1000"
    queue = driver.specs.robot.data.get("queue")
    capacity = int(queue.get("capacity", 13000)) if hasattr(queue, "get") else 13000
    driver.await_reply("PauseMotion()", {2042}, REPLY_WAIT_S)
    try:
        link = driver.control
        mark = link.mark()
        link.send_raw(b"Delay(0.001)\x00" * (capacity + 5))
        window = driver.barrier(mark, timeout=MOTION_WAIT_S)
        full = [m for m in window if m.code == 1000]
        driver.judge_payloads(full[:1], ())
        _expect(
            driver,
            requirement,
            f"{capacity + 5} queued Delay while paused",
            full[:1],
            [ExpectedMessage(1000)],
        )
        if full:
            driver.judge(status_after_command, driver.status_message(), {"es": 0}, code_1000, "[1000]")
    finally:
        driver.clear_motion()
        driver.resume()


# ---------------------------------------------------------------------------------- recovery mode
def recovery_mode(ctx: CaseContext) -> None:
    driver = Driver(ctx)
    driver.known_state(activated=True)
    monitor = ctx.open_monitor()
    monitor_mark = monitor.mark()
    joint_vel = driver.specs.commands["SetJointVel"]
    previous = driver.read_setting(joint_vel)
    try:
        on = driver.exchange("SetRecoveryMode(1)")
        _expect(driver, "CODE-2049", "SetRecoveryMode(1)", on.messages, [ExpectedMessage(2049)])
        read = driver.exchange("GetRecoveryMode()")
        _expect(
            driver, "CMD-GetRecoveryMode", "in recovery mode", read.messages, [ExpectedMessage(2122, ("1",))]
        )
        if ctx.motion_allowed:
            mark = driver.control.mark()
            driver.exchange(f"SetJointVel({RECOVERY_REQUEST})")
            _wait(driver, {2051}, mark, EVENT_WAIT_S)
            _expect(
                driver,
                "CODE-2051",
                f"SetJointVel({RECOVERY_REQUEST}) in recovery mode",
                driver.control.since(mark),
                [ExpectedMessage(2051)],
            )
        off = driver.exchange("SetRecoveryMode(0)")
        _expect(driver, "CODE-2050", "SetRecoveryMode(0)", off.messages, [ExpectedMessage(2050)])
        read = driver.exchange("GetRecoveryMode()")
        _expect(
            driver, "CMD-GetRecoveryMode", "recovery mode off", read.messages, [ExpectedMessage(2122, ("0",))]
        )
        try:
            monitor.wait_for({2050}, timeout=driver.wait_s(EVENT_WAIT_S), since=monitor_mark)
        except DeadlineExceeded:
            pass  # judged below
        _expect(
            driver,
            "CODE-2049",
            "on the monitoring port",
            monitor.since(monitor_mark),
            [ExpectedMessage(2049), ExpectedMessage(2050)],
            any_order=False,
        )
    finally:
        driver.exchange("SetRecoveryMode(0)")
        if ctx.motion_allowed:
            driver.restore_setting(joint_vel, previous)


# ---------------------------------------------------------------------------------- MVK01 simulated
def _vacuum_state(received: ReceivedMessage) -> str | None:
    values = values_of(received.message) if received.message is not None else []
    return values[1] if received.code == 2342 and len(values) > 1 else None


def _state_is(state: str) -> Callable[[ReceivedMessage], bool]:
    return lambda received: _vacuum_state(received) == state


def simulated_module(ctx: CaseContext) -> None:
    driver = Driver(ctx)
    driver.known_state(activated=None)
    probe = driver.exchange("GetVacuumThreshold()")
    absent = probe.code == 1044
    sim = driver.exchange("GetIoSim(1)").message
    previous = values_of(sim)[1] if sim is not None and sim.code == 2056 and len(values_of(sim)) > 1 else "0"
    monitor = ctx.open_monitor()
    try:
        on = driver.exchange("SetIoSim(1,1)")
        _expect(driver, "CMD-SetIoSim", "SetIoSim(1,1)", on.messages, [ExpectedMessage(2056, ("1", "1"))])
        threshold = driver.exchange("GetVacuumThreshold()")
        _expect(
            driver,
            "CODE-2172",
            "GetVacuumThreshold with the module simulated",
            threshold.messages,
            [ExpectedMessage(2172)],
        )
        purge = driver.exchange("GetVacuumPurgeDuration()")
        _expect(
            driver,
            "CODE-2173",
            "GetVacuumPurgeDuration with the module simulated",
            purge.messages,
            [ExpectedMessage(2173)],
        )
        for text, state in (("VacuumGrip_Immediate()", "1"), ("VacuumRelease_Immediate()", "0")):
            mark = monitor.mark()
            driver.exchange(text)
            try:
                monitor.wait_for(_state_is(state), timeout=driver.wait_s(EVENT_WAIT_S), since=mark)
            except DeadlineExceeded:
                pass  # judged below
            changes = [m for m in monitor.since(mark) if m.code == 2342][-1:]
            driver.judge_payloads(changes, ())
            _expect(
                driver,
                "CODE-2342",
                f"{text}: the vacuum state change on the monitoring port (v = {state})",
                [m for m in changes if _vacuum_state(m) == state],
                [ExpectedMessage(2342)],
            )
        driver.exchange("SetIoSim(1,0)")
        if absent:
            again = driver.exchange("GetVacuumThreshold()")
            _expect(
                driver,
                "CODE-1044",
                "GetVacuumThreshold, no module present or simulated",
                again.messages,
                [ExpectedMessage(1044)],
            )
    finally:
        driver.exchange("VacuumRelease_Immediate()")
        driver.exchange(f"SetIoSim(1,{previous})")


# ---------------------------------------------------------------------------------- programs, variables
def saving_errors(ctx: CaseContext) -> None:
    if not ctx.target.is_emulator:
        ctx.skip("StartSaving would overwrite an offline program on the robot")
    driver = Driver(ctx)
    driver.known_state(activated=False)
    try:
        first = driver.exchange(f"StartSaving({PROGRAM_NUMBER})")
        _expect(driver, "CODE-2060", "StartSaving", first.messages, [ExpectedMessage(2060)])
        again = driver.exchange(f"StartSaving({PROGRAM_NUMBER})")
        _expect(driver, "CODE-1030", "StartSaving while saving", again.messages, [ExpectedMessage(1030)])
        illegal = driver.exchange("SetEob(1)")
        _expect(driver, "CODE-1031", "SetEob while saving", illegal.messages, [ExpectedMessage(1031)])
        stop = driver.exchange("StopSaving()")
        _expect(driver, "CODE-1031", "StopSaving after the abort", stop.messages, [ExpectedMessage(1022)])
    finally:
        driver.exchange("StopSaving()")


def program_full(ctx: CaseContext) -> None:
    """Table 1 [1029]: "Offline program full. Maximum program size is 13,000 commands. Saving stopped."
    (robots/<model>.yaml offline_programs.max_commands). Saved while activated: each SetJointVel also
    runs at once, so the motion queue never fills first; the setting is put back afterwards."""
    if not ctx.target.is_emulator:
        ctx.skip("StartSaving would overwrite an offline program on the robot")
    driver = Driver(ctx)
    programs = driver.specs.robot.data.get("offline_programs")
    limit = programs.get("max_commands", 13000) if isinstance(programs, Mapping) else 13000
    limit = int(limit) if isinstance(limit, int) else 13000
    driver.known_state(activated=True)
    setter = driver.specs.commands["SetJointVel"]
    before = driver.read_setting(setter)
    try:
        driver.exchange(f"StartSaving({PROGRAM_NUMBER})")
        # One write of the whole program (the suite's own barrier after each would cost minutes).
        driver.control.send_raw(b"SetJointVel(10)\x00" * limit)
        full = driver.exchange("SetJointVel(10)", timeout=MOTION_WAIT_S)
        _expect(
            driver, "CODE-1029", f"command {limit + 1} of a program", full.messages, [ExpectedMessage(1029)]
        )
        stop = driver.exchange("StopSaving()")
        _expect(driver, "CODE-1029", "StopSaving once saving stopped", stop.messages, [ExpectedMessage(1022)])
    finally:
        driver.exchange("StopSaving()")
        driver.known_state(activated=True)
        driver.restore_setting(setter, before)


def program_invalid(ctx: CaseContext) -> None:
    """Table 1 [3020][Offline program … is invalid]: StartProgram of a saved program reported damaged
    ([3014], raised by the stimulus port) is refused (RC › StartProgram lists [3020])."""
    if not ctx.target.is_emulator:
        ctx.skip("StartSaving would overwrite an offline program on the robot")
    driver = Driver(ctx)
    driver.known_state(activated=True)
    try:
        driver.exchange(f"StartSaving({PROGRAM_NUMBER})")
        driver.exchange("Delay(0.01)")
        driver.exchange("StopSaving()")
        mark = driver.control.mark()
        stimulate(driver, "fault 3014")
        _wait(driver, {3014}, mark, REPLY_WAIT_S)
        started = driver.exchange(f"StartProgram({PROGRAM_NUMBER})")
        _expect(
            driver,
            "CODE-3020",
            "StartProgram of a damaged program",
            started.messages,
            [ExpectedMessage(3020)],
        )
    finally:
        driver.exchange(f"StartSaving({PROGRAM_NUMBER})")  # saved anew, empty: no longer damaged
        driver.exchange("StopSaving()")
        driver.known_state(activated=True)


def program_runs(ctx: CaseContext) -> None:
    if not ctx.target.is_emulator:
        ctx.skip("StartSaving and StartProgram would overwrite and run an offline program on the robot")
    driver = Driver(ctx)
    driver.known_state(activated=True)
    try:
        driver.exchange(f"StartSaving({PROGRAM_NUMBER})")
        driver.exchange("Delay(0.01)")
        stop = driver.exchange("StopSaving()")
        _expect(
            driver, "CODE-2061", "StopSaving", stop.messages, [ExpectedMessage(2061), ExpectedMessage(2065)]
        )
        mark = driver.control.mark()
        driver.exchange(f"StartProgram({PROGRAM_NUMBER})")
        _wait(driver, {3013}, mark, REPLY_WAIT_S)
        _expect(
            driver,
            "CODE-2063",
            "StartProgram then the end of the program",
            driver.control.since(mark),
            [ExpectedMessage(2063), ExpectedMessage(3013)],
            any_order=False,
        )
    finally:
        driver.exchange("StopSaving()")
        driver.known_state(activated=True)


def variable_errors(ctx: CaseContext) -> None:
    driver = Driver(ctx)
    driver.known_state(activated=None)
    listed = driver.exchange("ListVariables()").message
    existing = set(values_of(listed)) if listed is not None and listed.code == 2550 else set()
    bad, unknown = "conformance.bad", "conformance.absent"
    if unknown in existing:
        raise SuiteError(f"the robot already has a variable {unknown}: the case would delete it")
    try:
        create = driver.exchange(f"CreateVariable({bad},[1,)")
        _expect(
            driver,
            "CODE-1552",
            "CreateVariable with an invalid value",
            create.messages,
            [ExpectedMessage(1552)],
        )
        delete = driver.exchange(f"DeleteVariable({unknown})")
        _expect(
            driver, "CODE-1553", "DeleteVariable of an unknown name", delete.messages, [ExpectedMessage(1553)]
        )
    finally:
        after = driver.exchange("ListVariables()").message
        names = set(values_of(after)) if after is not None and after.code == 2550 else set()
        for name in (bad, unknown):
            if name in names and name not in existing:
                driver.exchange(f"DeleteVariable({name})")


def _motion_error_case(
    specs: SpecSet,
    case_id: str,
    title: str,
    body: Callable[[Driver, MotionPlanner], None],
    requirements: Sequence[str],
) -> Case:
    """A planned move the robot must block with an error (and error mode), run by the planner."""
    return _case(
        specs,
        case_id,
        title,
        run_with_planner(body),
        requirements,
        markers=["motion", "error-mode"],
        needs=["motion"],
        budget_s=60.0,
    )


def behaviour_cases(specs: SpecSet) -> list[Case]:
    motion = ("motion",)
    return [
        _case(
            specs,
            "PROTO-DEFAULTS-DEACTIVATION",
            "Motion settings return to their defaults after DeactivateRobot",
            defaults_on_deactivation,
            ["ERRATA-I-21", "CMD-SetJointVel", "CMD-SetCartLinVel", "CMD-SetBlending", "CMD-SetTrf"],
            # The settings are motion commands (queued): the motion guard would refuse them.
            needs=["deactivation", "motion"],
        ),
        _case(
            specs,
            "PROTO-DEFAULTS-DEACTIVATION/estop",
            "Motion settings return to their defaults after an E-Stop (§3.1.5)",
            defaults_after_estop,
            ["PROTO-DEFAULTS-DEACTIVATION", "CMD-SetJointVel", "CMD-SetTrf"],
            markers=["command", "safety"],
            needs=["deactivation", "motion", "stimulus", "stimulus:estop", "stimulus:reset"],
        ),
        _case(
            specs,
            "PROTO-PERSISTENT",
            "A persistent setting survives RebootRobot; boot settings return to their defaults",
            persistent_across_reboot,
            ["PROTO-DEFAULTS-BOOT", "CMD-RebootRobot", "CMD-SetRobotName", "CMD-SetTimeScaling"],
            needs=["deactivation"],
            budget_s=60.0,
        ),
        _motion_error_case(
            specs,
            "CODE-1016",
            "MovePose to a pose out of reach gets [1016] and error mode",
            unreachable_pose,
            ["CMD-MovePose"],
        ),
        _motion_error_case(
            specs,
            "CODE-1033",
            "MoveLin with a desired elbow opposite to the current one gets [1033] and error mode",
            start_conf_mismatch,
            ["CMD-SetConf", "CMD-MoveLin"],
        ),
        _motion_error_case(
            specs,
            "CODE-1010",
            "A linear move needing a 180 degree reorientation is blocked ([1010] or [1012])",
            reorientation_180,
            ["CODE-1012", "ERRATA-I-39", "CMD-MoveLin"],
        ),
        _motion_error_case(
            specs,
            "CODE-3051",
            "A time-based move shorter than possible gets [3051] with SetMoveDurationCfg(4)",
            move_duration_too_short,
            ["CMD-SetMoveDurationCfg", "CMD-SetMoveDuration", "CMD-SetMoveMode"],
        ),
        _case(
            specs,
            "PROTO-QUEUE-FULL",
            "A queued command beyond the queue capacity gets [1000]",
            run_with_planner(queue_full),
            ["CODE-1000"],
            markers=["motion"],
            needs=motion,
            budget_s=90.0,
        ),
        _case(
            specs,
            "CODE-2049",
            "SetRecoveryMode(1) gives [2049], a capped velocity [2051], SetRecoveryMode(0) [2050]",
            recovery_mode,
            [
                "CODE-2050",
                "CODE-2051",
                "CMD-SetRecoveryMode",
                "CMD-GetRecoveryMode",
                "ERRATA-I-13",
                "ERRATA-I-31",
            ],
        ),
        _case(
            specs,
            "CODE-2172",
            "With the MVK01 simulated: thresholds [2172], purge duration [2173], vacuum state [2342]",
            simulated_module,
            ["CODE-2173", "CODE-2342", "CMD-SetIoSim", "CMD-GetVacuumThreshold", "ERRATA-I-47"],
        ),
        _case(
            specs,
            "CODE-1030",
            "StartSaving while saving gets [1030]; a state change while saving aborts it with [1031]",
            saving_errors,
            ["CODE-1031", "CMD-StartSaving"],
        ),
        _case(
            specs,
            "CODE-1029",
            "A command beyond the offline-program size (13,000) gets [1029] and saving stops",
            program_full,
            ["CMD-StartSaving", "CMD-StopSaving"],
            needs=["motion"],
        ),
        _case(
            specs,
            "CODE-3020",
            "StartProgram of a saved program reported damaged ([3014]) gets [3020]",
            program_invalid,
            ["CMD-StartProgram", "CODE-3014"],
            needs=["motion", "stimulus", "stimulus:fault"],
        ),
        _case(
            specs,
            "CODE-2063",
            "A saved program runs: [2061]/[2065] at StopSaving, [2063] at StartProgram, [3013] at its end",
            program_runs,
            ["CODE-3013", "CODE-2061", "CODE-2065", "CMD-StartProgram"],
            needs=motion,
        ),
        _case(
            specs,
            "CODE-1552",
            "CreateVariable with an invalid value gets [1552]; DeleteVariable of an unknown name [1553]",
            variable_errors,
            ["CODE-1553", "CMD-CreateVariable", "CMD-DeleteVariable"],
        ),
    ]
