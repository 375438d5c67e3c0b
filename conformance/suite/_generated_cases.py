"""Generated cases (ids ``GEN-…``): Hypothesis properties over every command of specs/commands.yaml.

The fixed cases send what someone thought of (the manual's example, one value past each bound); these
send what the strategies of :mod:`conformance.strategies` draw from the same spec, boundaries and
their neighbours first (docs/generated.md):

- ``GEN-VALID/…``: a valid invocation, in a state that allows it, is never answered with an error and
  never leaves the robot in error mode; a setter followed by its readback returns what was set (to the
  readback's rounding, as the fixed accepted cases compare);
- ``GEN-INVALID/…``: an argument past its bound, of the wrong type or count, an unknown name, an
  omitted parenthesis get their documented code ([1003] or the argument's own, [1001], [1002]) —
  never silence, never motion, never error mode;
- ``GEN-OPEN-FORMS``: spellings the manual leaves open (exponents, more than nine decimals, empty
  arguments, non-ASCII, another case, blanks elsewhere) are recorded as notes, and must leave the
  connection usable and the robot out of error mode;
- ``GEN-FRAMES``: split, coalesced, mixed-terminator, unterminated, NUL-broken and over-long writes are
  answered frame by frame as §3 says, and the connection stays usable;
- ``GEN-MONITORING-STREAM``: whatever the control port was sent, the monitoring stream keeps its
  period, its periodic set and its format;
- ``GEN-CHECKPOINT`` and ``GEN-MOTION`` (motion allowed only): any checkpoint id of the range is
  reported when reached; a joint move inside the profile's limits less a margin is carried out.

Which commands a case may send is decided here, with the fixed cases' own data (never sent, set-ups,
undo steps, settings not restored): a generated case sends a command only when what it does can be put
back, and on a real robot never a persistent setting.
"""

from __future__ import annotations

import itertools
from collections import Counter
from collections.abc import Callable, Mapping, Sequence
from dataclasses import replace
from typing import TYPE_CHECKING

from hypothesis import strategies as st

from conformance.checks import (
    checkpoint_reported,
    cycle_timestamps,
    end_of_cycle_last,
    frames_answered_in_order,
    invalid_argument_rejected,
    messages_of,
    monitoring_period_conformance,
    open_forms_recorded,
    position_reached,
    precondition_refusal,
    refused_motion_not_carried_out,
    reply_code_documented,
    runs_on_model,
    setting_reads_back,
    status_after_command,
    syntax_error_rejected,
    timestamps_monotonic,
    unknown_command_rejected,
    valid_invocation_accepted,
    values_of,
)
from conformance.strategies import (
    DECIDED_KINDS,
    OPEN_RULES,
    FramePlan,
    Invocation,
    Probe,
    ProbeKind,
    Query,
    argument_probes,
    boundary_invocations,
    domain_of,
    explicit_frame_plans,
    frame_plans,
    generatable,
    invocations,
    number_text,
    syntax_probe,
    unknown_names,
    valid_values,
    wrong_case_names,
)
from conformance.suite._cases import make_case, rule
from conformance.suite._command_cases import (
    BARRIER_COMMAND,
    NOT_RESTORED,
    PROGRAM_COMMANDS,
    READBACK_TOLERANCE,
    SAFE_ARGS,
    _arguments,
    _is_refusal,
    _judge_reply,
)
from conformance.suite._driver import ASYNCHRONOUS_CODES, EVENT_WAIT_S, Driver, background_codes
from conformance.suite._generated import Property, PropertyRunner
from conformance.suite._monitoring_cases import (
    _judge_periodic_set,
    _judge_stream,
    collect_cycles,
    optional_codes,
)
from conformance.suite._motion_plan import MARGIN, MotionPlanner
from conformance.transport import DeadlineExceeded

if TYPE_CHECKING:
    from conformance.engine import Case, CaseContext
    from conformance.spec import CommandSpec, SpecSet
    from conformance.transcript import TranscriptEntry
    from conformance.transport import ReceivedMessage

#: Commands whose effect is the monitoring stream itself: never sent by a generated case (their own
#: fixed cases set and restore them, and the stream property judges the stream they configure).
MONITORING_SETTERS = frozenset({"SetMonitoringInterval", "SetRealTimeMonitoring", "SetCtrlPortMonitoring"})
#: Cycles collected after each example of the stream property (six periods to average).
STREAM_CYCLES = 7
#: Largest joint step of a generated move from where the robot is (degrees, or mm for d3): small moves,
#: inside the limits less the planner's margin.
MOTION_REACH = 10.0
#: How close a reached joint set must be to the target (the fixed motion cases' tolerance).
POSITION_TOLERANCE = 0.01
#: The states a generated valid command is sent in, and the ``requires`` each allows.
ACTIVATED, DEACTIVATED = "activated", "deactivated"


# ---------------------------------------------------------------------------------------------- selection
def _restorable(specs: SpecSet, command: CommandSpec) -> bool:
    """A command whose effect a case can put back: a query, or a setter with a readback that is not the
    status, changing no activation or simulation mode, leaving no stated [2007] field, needing no
    set-up and no undo step of its own (specs/states.yaml: those are the fixed cases')."""
    name = command.name
    model, args = specs.state_model, _arguments(specs, command)
    if model.activation_before(name) is not None or model.status_after(name):
        return False
    if model.undo(name, args) or model.setup(name, args) or model.cleanup(name, args):
        return False
    if name in SAFE_ARGS or name in NOT_RESTORED or name in PROGRAM_COMMANDS or name in MONITORING_SETTERS:
        return False
    if name in (BARRIER_COMMAND, "RebootRobot") or command.disruptive or command.open:
        return False
    if command.name.startswith("Get"):
        return True
    return bool(command.readback) and command.readback != "GetStatusRobot"


def generated_commands(specs: SpecSet, *, emulator: bool, queued: bool) -> list[CommandSpec]:
    """The MCS500 commands a generated case sends (instantaneous ones, or the queued settings): spec
    enough to generate (:func:`generatable`), restorable, no I/O module needed, not a move. On a target
    that is not an emulator, no persistent setting (a real robot keeps it across power-off)."""
    chosen: list[CommandSpec] = []
    for command in specs.commands.values():
        if (
            not runs_on_model(command, specs.robot.serves)
            or not generatable(specs, command)
            or not _restorable(specs, command)
        ):
            continue
        if command.name.startswith("Move") or command.name == "SetCheckpoint":
            continue  # moves and checkpoints have their own properties
        if "module-present" in command.requires:
            continue
        if (command.execution == "queued" or command.category == "motion") != queued:
            continue
        if command.persistence == "persistent" and not emulator:
            continue
        chosen.append(command)
    return chosen


def _allowed_in(command: CommandSpec, state: str) -> bool:
    requires = set(command.requires) - {"any", "not-in-error"}
    return not requires or requires == {state}


def _queries(specs: SpecSet) -> list[Query]:
    """Commands without arguments, answered in any state by one documented code that the robot never
    sends on its own (a state or periodic code could not be told from a reply): the frames property's
    vocabulary (whatever an endpoint makes of the bytes, nothing runs)."""
    background = background_codes(specs)
    found: list[Query] = []
    for command in specs.commands.values():
        if (
            not runs_on_model(command, specs.robot.serves)
            or command.open
            or command.args
            or not command.name.startswith("Get")
        ):
            continue
        if set(command.requires) - {"any"} or len(command.replies) != 1 or "replies" in command.open_keys:
            continue
        if command.replies[0] in background:
            continue
        found.append(Query(f"{command.name}()", command.replies[0]))
    return found


# ---------------------------------------------------------------------------------------------- helpers
def _examples(ctx: CaseContext, commands: Sequence[CommandSpec]) -> list[Invocation]:
    """The boundary examples of ``commands``: the profile's number per command, interleaved so that
    every command gets its first (upper bounds, blanks after commas) before any gets its second."""
    per_command = [boundary_invocations(ctx.specs, c)[: ctx.options.boundaries] for c in commands]
    ordered: list[Invocation] = []
    for position in range(ctx.options.boundaries):
        ordered.extend(examples[position] for examples in per_command if position < len(examples))
    return ordered


def _fresh(driver: Driver) -> Callable[[], None]:
    """The state a fresh endpoint is in: out of error, deactivated (motion settings back at their
    defaults, §3.1.5). The reproduction of a failing example starts from there."""

    def prepare() -> None:
        driver.known_state(activated=False)

    return prepare


def _entering(driver: Driver, state: str) -> Callable[[], None]:
    """From the fresh state to ``state`` (ActivateRobot when activated), recorded with the example."""

    def enter() -> None:
        driver.known_state(activated=state == ACTIVATED)

    return enter


def _refused(
    driver: Driver,
    command: CommandSpec,
    invocation: Invocation,
    reply: ReceivedMessage | None,
    success: str | None = None,
) -> None:
    """Judge that a valid invocation was not refused. ``success`` names the success code(s) in brackets,
    so that the transcript of the example expects them where the refusal came (transcripts._record)."""
    message = reply.message if reply is not None else None
    driver.judge(valid_invocation_accepted, command, invocation.text, message, driver.specs.codes, success)


def _not_in_error(driver: Driver, requirement: str, after: str) -> None:
    """PROTO-ERROR-MODE-REJECTED-ON-RECEIPT-NO-ERROR (§3.2.1) and, for valid commands, the command's own:
    the robot is not in error mode after ``after``."""
    driver.judge(status_after_command, driver.status_message(), {"es": 0}, requirement, after)


# ---------------------------------------------------------------------------------------------- GEN-VALID
def _reads_back(command: CommandSpec) -> bool:
    """A setter whose readback the fixed accepted cases compare (real-time states follow with a delay)."""
    return bool(command.readback) and not str(command.readback).startswith(("GetRt", "GetStatusRobot"))


def _valid_example(driver: Driver, invocation: Invocation) -> None:
    """Send a valid invocation; judge its reply, its readback and the error state, then restore."""
    specs = driver.specs
    command = specs.commands[invocation.name]
    driver.exercise(command.id)
    before = driver.read_setting(command, invocation.args) if command.readback else None
    exchange = driver.exchange(invocation.text)
    reported = len(driver.ctx.deviations)
    success = _judge_reply(driver, command, exchange, invocation.args)
    try:
        if not success and len(driver.ctx.deviations) == reported:  # one deviation per reply
            _refused(driver, command, invocation, exchange.reply)
        if success and _reads_back(command):
            read = driver.read_setting(command, invocation.args)
            tolerance = READBACK_TOLERANCE.get(command.name, 1e-6)
            driver.judge(setting_reads_back, command, invocation.args, read, tolerance)
        _not_in_error(driver, command.id, invocation.text)
    finally:
        if success:
            driver.restore_setting(command, before)


def _valid_properties(
    driver: Driver, commands: Sequence[CommandSpec], states: Sequence[str]
) -> list[tuple[str, Property[Invocation]]]:
    ctx = driver.ctx
    properties: list[tuple[str, Property[Invocation]]] = []
    done: set[str] = set()
    for state in states:
        allowed = [c for c in commands if _allowed_in(c, state)]
        if not allowed:
            continue
        first = [c for c in allowed if c.name not in done]  # boundary examples once per command
        done.update(c.name for c in allowed)
        prop: Property[Invocation] = Property(
            name=f"valid-{state}",
            strategy=invocations(ctx.specs, allowed),
            run=lambda example: _valid_example(driver, example),
            explicit=_examples(ctx, first),
            weight=0.3,
            prepare=_fresh(driver),
            enter=_entering(driver, state),
        )
        properties.append((state, prop))
    return properties


def _valid_case(specs: SpecSet, suffix: str, *, queued: bool) -> Case:
    def run(ctx: CaseContext) -> None:
        driver = Driver(ctx)
        commands = generated_commands(specs, emulator=ctx.target.is_emulator, queued=queued)
        runner = PropertyRunner(ctx)
        states = [ACTIVATED] if queued else [DEACTIVATED, ACTIVATED]
        try:
            for state, prop in _valid_properties(driver, commands, states):
                driver.known_state(activated=state == ACTIVATED)
                runner.check(prop)
        finally:
            driver.known_state(activated=True)

    return make_case(
        specs,
        f"GEN-VALID/{suffix}",
        f"Generated valid {suffix} commands get no error, leave no error mode and read back as set",
        run,
        # Each command counts as exercised when an example sends it (its boundary examples send all).
        requirements=["PROTO-COMMAND-SYNTAX"],
        markers=["command"],
        needs=["motion", "deactivation"] if queued else ["deactivation"],
        budget_s=90.0,
    )


# ---------------------------------------------------------------------------------------------- GEN-INVALID
def _judge_probe(
    driver: Driver, probe: Probe, reply: ReceivedMessage | None, entries: tuple[TranscriptEntry, ...]
) -> None:
    specs = driver.specs
    message = reply.message if reply is not None else None
    if probe.kind is ProbeKind.UNKNOWN_NAME:
        driver.judge(unknown_command_rejected, probe.text, message, "PROTO-UNKNOWN-COMMAND", entries)
        return
    if probe.kind is ProbeKind.SYNTAX:
        driver.judge(syntax_error_rejected, probe.text, message, "PROTO-SYNTAX-ERROR", entries)
        return
    command = specs.commands[probe.command or ""]
    range_error = next(iter(probe.expected - {1003}), None)
    driver.judge(invalid_argument_rejected, command, probe.text, message, False, entries, range_error)


def _probe_example(driver: Driver, probe: Probe, planner: MotionPlanner | None) -> None:
    """Send a probe; judge the refusal, the error state and (queued commands) that nothing moved; put
    back whatever a wrongly accepted probe changed."""
    specs = driver.specs
    command = specs.commands.get(probe.command) if probe.command else None
    if command is not None:
        driver.exercise(command.id)
    before = driver.read_setting(command) if command is not None and command.readback else None
    queued = command is not None and (command.execution == "queued" or command.category == "motion")
    joints = planner.joints() if planner is not None and queued else None
    exchange = driver.exchange(probe.text)
    refused = exchange.reply is not None and exchange.code is not None and _is_refusal(specs, exchange.code)
    try:
        _judge_probe(driver, probe, exchange.reply, exchange.transcript)
        if refused:
            _not_in_error(driver, "PROTO-ERROR-MODE-REJECTED-ON-RECEIPT-NO-ERROR", probe.text)
        if joints is not None and planner is not None and command is not None:
            after = planner.joints()
            planner.moved = planner.moved or list(after) != list(joints)  # put back whatever moved
            driver.judge(
                refused_motion_not_carried_out, command, probe.text, joints, after, POSITION_TOLERANCE
            )
    finally:
        if not refused and command is not None:
            driver.restore_setting(command, before)
            if queued:
                driver.known_state(activated=True)  # ClearMotion whatever was wrongly queued


def _precondition_run(driver: Driver, unmet: str) -> Callable[[Invocation], None]:
    """A valid invocation while the state its page requires is not there: refused with the
    precondition's code (Table 1: [1005] not activated, [1026] activated; the check decides where the
    page states no code); whatever a wrong acceptance changed is put back."""

    def run(invocation: Invocation) -> None:
        command = driver.specs.commands[invocation.name]
        driver.exercise(command.id)
        before = driver.read_setting(command, invocation.args) if _reads_back(command) else None
        exchange = driver.exchange(invocation.text)
        refused = exchange.code is not None and _is_refusal(driver.specs, exchange.code)
        try:
            driver.judge(precondition_refusal, command, unmet, exchange.message, exchange.transcript)
            if refused:
                _not_in_error(driver, "PROTO-ERROR-MODE-REJECTED-ON-RECEIPT-NO-ERROR", invocation.text)
        finally:
            if not refused:
                driver.restore_setting(command, before)

    return run


def _base_args(driver: Driver, command: CommandSpec, planner: MotionPlanner | None) -> list[str]:
    """Valid arguments to break one at a time: a motion command's leave the robot where it is."""
    if planner is not None and command.category == "motion":
        return planner.still_args(command)
    return _arguments(driver.specs, command)


def _probe_strategy(
    driver: Driver, commands: Sequence[CommandSpec], planner: MotionPlanner | None, decided: bool
) -> st.SearchStrategy[Probe]:
    """The decided probes (documented codes) or the open ones of ``commands``, and names: unknown ones
    ([1001]) with the decided, queries in another case with the open (sent only to queries: an endpoint
    that takes the name anyway changes nothing)."""
    specs = driver.specs
    kinds = DECIDED_KINDS if decided else frozenset(OPEN_RULES)
    per_command = [argument_probes(specs, c, _base_args(driver, c, planner), kinds) for c in commands]
    forms = st.one_of(*[strategy for strategy in per_command if not strategy.is_empty])
    if decided:
        names = unknown_names(specs)
    else:
        queries = [
            c
            for c in specs.commands.values()
            if c.name.startswith("Get") and runs_on_model(c, specs.robot.serves) and not c.open
        ]
        names = wrong_case_names([c for c in queries if set(c.requires) <= {"any"}])
    # A third of the draws are names, the rest argument forms (one_of would flatten the per-command
    # alternatives and leave the names one branch among hundreds).
    return st.sampled_from((forms, forms, names)).flatmap(lambda chosen: chosen)


def _explicit_probes(
    driver: Driver, commands: Sequence[CommandSpec], planner: MotionPlanner | None
) -> list[Probe]:
    """Boundary examples of the invalid property: for each command, its first bounded argument one step
    above its upper bound (half the commands under the quick profile, all under the others)."""
    found: list[Probe] = []
    for command in commands:
        base = _base_args(driver, command, planner)
        for index, arg in enumerate(command.args):
            domain = domain_of(driver.specs, command, index)
            high = domain.outer_high()
            if domain.joint or not domain.numeric or high is None:
                continue
            args = list(base)
            value = high + domain.step()
            if domain.accepts(value) or domain.may_be_accepted(value):
                continue
            args[index] = number_text(value)
            found.append(
                Probe(
                    f"{command.name}({','.join(args)})",
                    command.name,
                    ProbeKind.PAST_BOUND,
                    frozenset({arg.range_error or 1003}),
                    f"just above {arg.name} max",
                    index,
                )
            )
            break
    return found[: max(1, len(found) * driver.ctx.options.boundaries // 2)]


def _invalid_case(specs: SpecSet, suffix: str, *, queued: bool) -> Case:
    def run(ctx: CaseContext) -> None:
        driver = Driver(ctx)
        driver.known_state(activated=True)
        commands = generated_commands(specs, emulator=ctx.target.is_emulator, queued=queued)
        planner = MotionPlanner(driver) if queued else None
        if queued:
            commands += [
                c for c in specs.commands.values() if c.category == "motion" and c.name.startswith("Move")
            ]
        allowed = [c for c in commands if _allowed_in(c, ACTIVATED)]
        runner = PropertyRunner(ctx)
        try:
            runner.check(
                Property(
                    name="invalid",
                    strategy=_probe_strategy(driver, allowed, planner, decided=True),
                    run=lambda probe: _probe_example(driver, probe, planner),
                    explicit=_explicit_probes(driver, allowed, planner),
                    weight=0.6,
                    prepare=_fresh(driver),
                    enter=_entering(driver, ACTIVATED),
                )
            )
            if not queued:
                for state, unmet in ((DEACTIVATED, ACTIVATED), (ACTIVATED, DEACTIVATED)):
                    unmet_by = [c for c in commands if unmet in c.requires]
                    if not unmet_by:
                        continue
                    driver.known_state(activated=state == ACTIVATED)
                    runner.check(
                        Property(
                            name=f"precondition-{unmet}",
                            strategy=invocations(specs, unmet_by),
                            run=_precondition_run(driver, unmet),
                            weight=0.2,
                            prepare=_fresh(driver),
                            enter=_entering(driver, state),
                        )
                    )
        finally:
            driver.known_state(activated=True)
            if planner is not None:
                planner.return_home()

    extra = [] if queued else ["CODE-1005", "CODE-1026"]
    return make_case(
        specs,
        f"GEN-INVALID/{suffix}",
        f"Generated ({suffix} commands): invalid arguments, names, syntax"
        + ("" if queued else " and unmet preconditions")
        + " get their documented code",
        run,
        requirements=[
            "PROTO-ARGUMENT-ERROR",
            "CODE-1003",
            "PROTO-UNKNOWN-COMMAND",
            "CODE-1001",
            "PROTO-SYNTAX-ERROR",
            "CODE-1002",
            "PROTO-ERROR-MODE-REJECTED-ON-RECEIPT-NO-ERROR",
            *extra,
        ],
        markers=["command", "code"],
        needs=["motion"] if queued else ["deactivation"],
        budget_s=90.0,
    )


# ---------------------------------------------------------------------------------------------- GEN-OPEN
def _open_case(specs: SpecSet) -> Case:
    def run(ctx: CaseContext) -> None:
        driver = Driver(ctx)
        driver.known_state(activated=True)
        commands = [
            c
            for c in generated_commands(specs, emulator=ctx.target.is_emulator, queued=False)
            if _allowed_in(c, ACTIVATED)
        ]
        tally: dict[ProbeKind, Counter[str]] = {}

        def example(probe: Probe) -> None:
            command = specs.commands.get(probe.command) if probe.command else None
            before = driver.read_setting(command) if command is not None and command.readback else None
            exchange = driver.exchange(probe.text)
            message = exchange.message
            refused = message is not None and _is_refusal(specs, message.code)
            answered = (
                "no reply" if message is None else f"refused [{message.code}]" if refused else "accepted"
            )
            tally.setdefault(probe.kind, Counter())[answered] += 1
            try:
                if message is not None and command is not None:
                    driver.judge(reply_code_documented, command, message, specs.codes, exchange.transcript)
                _not_in_error(driver, "PROTO-ERROR-MODE-REJECTED-ON-RECEIPT-NO-ERROR", probe.text)
            finally:
                if not refused and command is not None:
                    driver.restore_setting(command, before)

        runner = PropertyRunner(ctx)
        try:
            runner.check(
                Property(
                    name="open",
                    strategy=_probe_strategy(driver, commands, None, decided=False),
                    run=example,
                    weight=0.4,
                    prepare=_fresh(driver),
                    enter=_entering(driver, ACTIVATED),
                )
            )
        finally:
            driver.known_state(activated=True)
        by_rule: dict[str, dict[str, Mapping[str, int]]] = {}
        for kind, answers in sorted(tally.items()):
            by_rule.setdefault(OPEN_RULES[kind], {})[kind.value] = answers
        for requirement, answers_by_kind in by_rule.items():
            driver.judge(open_forms_recorded, requirement, answers_by_kind)

    return make_case(
        specs,
        "GEN-OPEN-FORMS",
        "Generated: spellings the manual leaves open are recorded; the robot stays usable and out of error",
        run,
        requirements=[
            "PROTO-ARGUMENT-NUMBERS",
            "PROTO-COMMAND-CASE",
            "PROTO-COMMAND-SYNTAX",
            "PROTO-ERROR-MODE-REJECTED-ON-RECEIPT-NO-ERROR",
        ],
        markers=["command"],
        budget_s=60.0,
    )


# ---------------------------------------------------------------------------------------------- GEN-FRAMES
def _replies(driver: Driver, window: Sequence[ReceivedMessage]) -> list[ReceivedMessage]:
    background = background_codes(driver.specs)
    return [
        m for m in window if m.code is None or (m.code not in ASYNCHRONOUS_CODES and m.code not in background)
    ]


def _frame_requirement(driver: Driver, requirement: str) -> str:
    """The over-long limit is the emulator's own choice (protocol.yaml framing): against another
    endpoint it is PROTO-MAX-LENGTH, open (ERRATA-X-1), as the fixed case decides."""
    if requirement == "CODE-3003" and not driver.ctx.target.emulated:
        return "PROTO-MAX-LENGTH"
    return requirement


def _judge_frames(driver: Driver, plan: FramePlan, replies: Sequence[ReceivedMessage]) -> None:
    """Each frame's reply in order (frames_answered_in_order), on the requirement this endpoint is
    judged by for it."""
    frames = [replace(f, requirement=_frame_requirement(driver, f.requirement)) for f in plan.frames]
    driver.judge(frames_answered_in_order, frames, replies, driver.specs.codes, str(plan), plan.kind.value)


def _frames_case(specs: SpecSet) -> Case:
    limit = int(str(specs.protocol.framing.get("max_command_length", 4096)))

    def run(ctx: CaseContext) -> None:
        driver = Driver(ctx)
        driver.known_state(activated=None)
        queries = _queries(specs)
        known = frozenset(name.lower() for name in specs.commands)

        def example(plan: FramePlan) -> None:
            link = driver.control
            mark = link.mark()
            for data in plan.writes:
                link.send_raw(data)
            window = driver.barrier(mark)
            _judge_frames(driver, plan, _replies(driver, window))
            _not_in_error(driver, "PROTO-ERROR-MODE-REJECTED-ON-RECEIPT-NO-ERROR", plan.kind.value)

        runner = PropertyRunner(ctx)
        runner.check(
            Property(
                name="frames",
                strategy=frame_plans(queries, known, limit),
                run=example,
                explicit=explicit_frame_plans(queries, known, limit),
                weight=0.6,
            )
        )

    return make_case(
        specs,
        "GEN-FRAMES",
        "Generated writes (split, coalesced, mixed terminators, unterminated, NUL inside, over-long) are "
        "answered frame by frame",
        run,
        requirements=[
            "PROTO-TERMINATOR-NUL",
            "PROTO-TERMINATOR-EOL",
            "PROTO-TERMINATOR-CRLF",
            "PROTO-EMPTY-FRAME",
            "PROTO-COMMAND-NO-PARENS",
            "PROTO-UNKNOWN-COMMAND",
            "PROTO-SYNTAX-ERROR",
            "PROTO-MAX-LENGTH",
            "CODE-3003",
        ],
        markers=["connection"],
        budget_s=60.0,
    )


# ------------------------------------------------------------------------------------------- GEN-MONITORING
def _stream_case(specs: SpecSet) -> Case:
    def run(ctx: CaseContext) -> None:
        driver = Driver(ctx)
        driver.known_state(activated=None)
        reply = driver.exchange("GetMonitoringInterval()").message
        interval = (
            float(values_of(reply)[0]) if reply is not None and reply.code == 2116 and reply.body else 0.015
        )
        enabled = driver.exchange("GetRealTimeMonitoring()").message
        items = values_of(enabled) if enabled is not None and enabled.code == 2117 else []
        optional = {int(v) for v in items if v.isdigit()} & set(optional_codes(specs))
        monitor = ctx.open_monitor()
        queries = _queries(specs)
        known = frozenset(name.lower() for name in specs.commands)
        texts = st.one_of(
            st.sampled_from([q.text for q in queries]),
            unknown_names(specs).map(lambda probe: probe.text),
            st.sampled_from([syntax_probe(q.text[:-2], ()).text for q in queries]),
        )
        sent = st.one_of(texts, frame_plans(queries, known, 64))
        cycle_rule, cycle_section = rule(specs, "MON-END-OF-CYCLE")
        stamp_rule, stamp_section = rule(specs, "MON-TIMESTAMP-MONOTONIC")
        set_rule, set_section = rule(specs, "MON-DEFAULT-PERIODIC")

        def example(batch: list[str | FramePlan]) -> None:
            start = monitor.mark()
            for item in batch:
                if isinstance(item, str):
                    driver.exchange(item)
                else:
                    mark = driver.control.mark()
                    for data in item.writes:
                        driver.control.send_raw(data)
                    driver.barrier(mark)
            received = collect_cycles(driver, monitor, STREAM_CYCLES, since=start, per_cycle_s=interval * 3)
            messages = messages_of(received)
            _judge_stream(driver, received)
            driver.judge(end_of_cycle_last, messages, specs.codes, cycle_rule, cycle_section)
            driver.judge(timestamps_monotonic, messages, specs.codes, stamp_rule, stamp_section)
            _judge_periodic_set(driver, received, optional, set_rule, set_section)
            stamps = cycle_timestamps(messages)
            periods.extend(b - a for a, b in itertools.pairwise(stamps))

        # The periods between consecutive cycles inside the examples' windows, judged together at the
        # end: a mean of six periods is stretched by a sixth by one cycle the endpoint skips because its
        # machine stalled (the emulator skips rather than bunches, a robot may too), a mean of all by
        # little. Between examples the suite itself draws and shrinks (the bundled emulator shares its
        # process): those stretches are not the endpoint's period.
        periods: list[int] = []
        runner = PropertyRunner(ctx)
        runner.check(
            Property(
                name="stream",
                strategy=st.lists(sent, min_size=1, max_size=4),
                run=example,
                weight=0.2,
                show=lambda batch: " ; ".join(str(item) for item in batch),
            )
        )
        if runner.examples:  # windows that waited for cycles (none ran: nothing to judge)
            stamps = list(itertools.accumulate(periods, initial=0))  # the windows' periods end to end
            driver.judge(monitoring_period_conformance, stamps, interval, "MON-INTERVAL", 0.25)

    return make_case(
        specs,
        "GEN-MONITORING-STREAM",
        "Generated control-port traffic never changes the monitoring stream's period, set or format",
        run,
        requirements=[
            "MON-INTERVAL",
            "MON-END-OF-CYCLE",
            "MON-TIMESTAMP-MONOTONIC",
            "MON-DEFAULT-PERIODIC",
            "PROTO-MONITOR-NO-BLANKS",
        ],
        markers=["monitoring"],
        budget_s=60.0,
    )


# ---------------------------------------------------------------------------------------------- motion
def _checkpoint_case(specs: SpecSet) -> Case:
    command = specs.commands["SetCheckpoint"]

    def run(ctx: CaseContext) -> None:
        driver = Driver(ctx)
        driver.known_state(activated=True)
        domain = domain_of(specs, command, 0)
        code = specs.codes.get(3030)

        def example(number: str) -> None:
            mark = driver.control.mark()
            invocation = Invocation(command.name, (number,))
            exchange = driver.exchange(invocation.text)
            if exchange.code is not None and _is_refusal(specs, exchange.code):
                _refused(driver, command, invocation, exchange.reply, f"no refusal, then [3030][{number}]")
                return
            try:
                driver.control.wait_for(
                    lambda r: r.code == 3030 and (r.body or "").strip() == number,
                    timeout=driver.wait_s(EVENT_WAIT_S),
                    since=mark,
                )
            except DeadlineExceeded as silence:
                ctx.judge_silence(silence)
                window = messages_of(driver.control.since(mark))
                driver.judge(checkpoint_reported, [int(number)], window, False)
            if code is not None:
                ctx.exercise(code.id)

        from conformance.strategies import boundary_values

        runner = PropertyRunner(ctx)
        try:
            runner.check(
                Property(
                    name="checkpoint",
                    strategy=valid_values(domain),
                    run=example,
                    explicit=list(boundary_values(domain))[: 2 * ctx.options.boundaries],
                    weight=0.3,
                    show=lambda number: f"SetCheckpoint({number})",
                    prepare=_fresh(driver),
                    enter=_entering(driver, ACTIVATED),
                )
            )
        finally:
            driver.known_state(activated=True)

    return make_case(
        specs,
        "GEN-CHECKPOINT",
        "Generated: SetCheckpoint(n) for any n of its range is reported reached with [3030][n]",
        run,
        requirements=["CMD-SetCheckpoint", "CODE-3030"],
        markers=["motion"],
        needs=["motion"],
        budget_s=60.0,
    )


def _motion_case(specs: SpecSet) -> Case:
    command = specs.commands["MoveJoints"]

    def run(ctx: CaseContext) -> None:
        driver = Driver(ctx)
        driver.known_state(activated=True)
        planner = MotionPlanner(driver)
        previous = planner.conservative_velocity()
        home = list(planner.home)
        limits = [planner._limits(index) for index in range(4)]  # the profile's limits less MARGIN
        steps = st.tuples(*[st.integers(-int(MOTION_REACH), int(MOTION_REACH)) for _ in range(4)])

        def target_of(deltas: tuple[int, ...]) -> tuple[float, ...]:
            return tuple(
                min(high, max(low, value + delta))
                for value, delta, (low, high) in zip(home, deltas, limits, strict=True)
            )

        def example(deltas: tuple[int, ...]) -> None:
            target = target_of(deltas)
            invocation = Invocation(command.name, tuple(number_text(v) for v in target))
            exchange = driver.exchange(invocation.text)
            planner.moved = True
            if exchange.code is not None and _is_refusal(specs, exchange.code):
                _refused(driver, command, invocation, exchange.reply)
                return
            planner.checkpoint()
            reached = driver.exchange("GetRtTargetJointPos()").message
            driver.judge(position_reached, reached, target, POSITION_TOLERANCE, command.id)
            _not_in_error(driver, command.id, invocation.text)

        runner = PropertyRunner(ctx)
        try:
            runner.check(
                Property(
                    name="move-joints",
                    strategy=steps,
                    run=example,
                    weight=0.04,
                    show=lambda deltas: f"MoveJoints({','.join(number_text(v) for v in target_of(deltas))})",
                )
            )
        finally:
            driver.known_state(activated=True)
            planner.return_home()
            if previous is not None:
                driver.exchange(f"SetJointVel({previous})")

    return make_case(
        specs,
        "GEN-MOTION",
        f"Generated MoveJoints within {MOTION_REACH:g} of the start, inside the joint limits less "
        f"{MARGIN:g}, reach their target",
        run,
        requirements=["CMD-MoveJoints"],
        markers=["motion"],
        needs=["motion"],
        budget_s=60.0,
    )


def generated_cases(specs: SpecSet) -> list[Case]:
    """Every generated case, in run order (after the fixed cases they complement)."""
    return [
        _valid_case(specs, "instantaneous", queued=False),
        _valid_case(specs, "queued", queued=True),
        _invalid_case(specs, "instantaneous", queued=False),
        _invalid_case(specs, "queued", queued=True),
        _open_case(specs),
        _frames_case(specs),
        _stream_case(specs),
        _checkpoint_case(specs),
        _motion_case(specs),
    ]
