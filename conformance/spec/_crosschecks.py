"""The cross-checks: rules that a JSON Schema cannot state because they span entries or files.

Each rule is a function from the loaded parts to problems, registered under its name in ``CHECKS`` (the
names are the keys of ``_problems.RULES``). They run on lists, before the entries are put in mappings,
so that a duplicate is still there to be reported.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass
from typing import Any

from conformance.protocol import decode_payload, parse_command
from conformance.spec._model import (
    ArgSpec,
    CodeSpec,
    CommandSpec,
    Erratum,
    PayloadModel,
    ProtocolSpec,
    RobotProfile,
    SequenceSpec,
    command_name_of,
)
from conformance.spec._problems import RULES, Problem
from conformance.spec._states import (
    STATUS_VARIABLES,
    ArgValue,
    Condition,
    Contains,
    EffectClause,
    State,
    StateModel,
    StatesSpec,
)
from conformance.spec._vocabulary import SAFETY_SECTIONS, STIMULUS_COMMANDS

CODES = "codes.yaml"
COMMANDS = "commands.yaml"
SAFETY = "safety.yaml"
PROTOCOL = "protocol.yaml"
ERRATA = "errata.yaml"
STATES = "states.yaml"


@dataclass(frozen=True)
class SpecParts:
    """Every file of a spec directory, built, in file order; ``raw`` is the YAML data per file."""

    codes: tuple[CodeSpec, ...]
    commands: tuple[CommandSpec, ...]
    sequences: tuple[SequenceSpec, ...]
    protocol: ProtocolSpec
    errata: tuple[Erratum, ...]
    robots: Mapping[str, RobotProfile]  # model -> profile
    raw: Mapping[str, Any]  # file name relative to the spec directory -> loaded YAML
    states: StatesSpec

    def requirement_ids(self) -> Iterator[tuple[str, str]]:
        """(id, file) of every requirement, in file order."""
        for code in self.codes:
            yield code.id, CODES
        for command in self.commands:
            yield command.id, COMMANDS
        for sequence in self.sequences:
            yield sequence.id, SAFETY
        for rule in self.protocol.rules:
            yield rule.id, PROTOCOL
        for erratum in self.errata:
            yield erratum.id, ERRATA


Check = Callable[[SpecParts], Iterator[Problem]]
CHECKS: dict[str, Check] = {}


def _rule(name: str) -> Callable[[Check], Check]:
    if name not in RULES:
        raise ValueError(f"rule {name} is not described in RULES")

    def register(check: Check) -> Check:
        CHECKS[name] = check
        return check

    return register


@_rule("unique-ids")
def _unique_ids(parts: SpecParts) -> Iterator[Problem]:
    # A requirement id is the stable key of reports and baselines (docs/contracts.md): it must name one
    # entry only, across all files.
    first_file: dict[str, str] = {}
    for requirement_id, file in parts.requirement_ids():
        if requirement_id in first_file:
            other = first_file[requirement_id]
            where = "earlier in this file" if other == file else f"in {other}"
            yield Problem(file, requirement_id, "unique-ids", f"id {requirement_id} is already used {where}")
        else:
            first_file[requirement_id] = file


@_rule("unique-names")
def _unique_names(parts: SpecParts) -> Iterator[Problem]:
    # The chapter does not say whether names are case-sensitive (facts T11), so two entries that differ
    # only in case could not be told apart by a robot that ignores case.
    seen: dict[str, str] = {}
    for command in parts.commands:
        folded = command.name.casefold()
        if folded in seen:
            other = seen[folded]
            detail = "twice" if other == command.name else f"as {other} already (names differ only in case)"
            yield Problem(COMMANDS, command.id, "unique-names", f"command {command.name} is listed {detail}")
        else:
            seen[folded] = command.name


@_rule("unique-codes")
def _unique_codes(parts: SpecParts) -> Iterator[Problem]:
    seen: set[int] = set()
    for code in parts.codes:
        if code.code in seen:
            yield Problem(CODES, code.id, "unique-codes", f"code {code.code} is listed twice")
        seen.add(code.code)


@_rule("id-format")
def _id_format(parts: SpecParts) -> Iterator[Problem]:
    for code in parts.codes:
        if code.id != f"CODE-{code.code}":
            yield Problem(CODES, code.id, "id-format", f"the id of code {code.code} must be CODE-{code.code}")
    for command in parts.commands:
        if command.id != f"CMD-{command.name}":
            yield Problem(
                COMMANDS, command.id, "id-format", f"the id of {command.name} must be CMD-{command.name}"
            )


@_rule("spec-version")
def _spec_version(parts: SpecParts) -> Iterator[Problem]:
    reference = parts.raw.get(CODES, {}).get("spec_version")
    for file, document in parts.raw.items():
        version = document.get("spec_version") if isinstance(document, dict) else None
        if version is not None and reference is not None and version != reference:
            yield Problem(
                file,
                "spec_version",
                "spec-version",
                f"spec_version {version} differs from {CODES}'s {reference}",
            )


@_rule("code-exists")
def _code_exists(parts: SpecParts) -> Iterator[Problem]:
    known = {code.code for code in parts.codes}
    for command in parts.commands:
        by_arg = tuple(
            code for by_value in command.replies_by_arg.values() for v in by_value.values() for code in v
        )
        range_errors = tuple(arg.range_error for arg in command.args if arg.range_error is not None)
        for key, codes in (
            ("replies", command.replies),
            ("errors", command.errors),
            ("other_robot_replies", command.other_robot_replies),
            ("emits", command.emits),
            ("replies_by_arg", by_arg),
            ("range_error", range_errors),
        ):
            for number in codes:
                if number not in known:
                    yield Problem(COMMANDS, command.id, "code-exists", f"{key}: {number} is not in {CODES}")
    for sequence in parts.sequences:
        for where, step in _steps(sequence):
            expected = step.expect.messages if step.expect is not None else ()
            for message in expected:
                if message.code not in known:
                    yield Problem(
                        SAFETY,
                        sequence.id,
                        "code-exists",
                        f"{where} expect: {message.code} is not in {CODES}",
                    )
            for refusal in step.refused:
                if refusal.code not in known:
                    yield Problem(
                        SAFETY,
                        sequence.id,
                        "code-exists",
                        f"{where} refused: {refusal.code} is not in {CODES}",
                    )
    for code in parts.codes:
        for reading in code.readings:
            if reading.code is not None and reading.code not in known:
                yield Problem(
                    CODES,
                    code.id,
                    "code-exists",
                    f"reading {reading.source!r}: {reading.code} is not in {CODES}",
                )


@_rule("producers-agree")
def _producers_agree(parts: SpecParts) -> Iterator[Problem]:
    # codes.yaml and commands.yaml state the same fact from both ends (Table 2's "Command" column):
    # when they disagree, a check judging a reply by its code would contradict one judging it by its
    # command. An accepted reading (another source's attribution) counts as a producer too.
    producers: dict[int, set[str]] = {}
    for code in parts.codes:
        names = producers.setdefault(code.code, set(code.commands))
        for reading in code.readings:
            if reading.accepted:
                names.update(reading.commands)
    for command in parts.commands:
        for number in command.replies:
            known = producers.get(number)
            if known is not None and command.name not in known:
                yield Problem(
                    COMMANDS,
                    command.id,
                    "producers-agree",
                    f"replies: {number} does not name {command.name} among its commands in {CODES}",
                )


@_rule("command-exists")
def _command_exists(parts: SpecParts) -> Iterator[Problem]:
    known = {command.name for command in parts.commands}

    def missing(name: str) -> bool:
        return command_name_of(name) not in known

    for code in parts.codes:
        for name in code.commands:
            if missing(name):
                yield Problem(CODES, code.id, "command-exists", f"commands: {name} is not in {COMMANDS}")
        for reading in code.readings:
            for name in reading.commands:
                if missing(name):
                    yield Problem(
                        CODES,
                        code.id,
                        "command-exists",
                        f"reading {reading.source!r}: {name} is not in {COMMANDS}",
                    )
    for command in parts.commands:
        if command.readback is not None and missing(command.readback):
            yield Problem(
                COMMANDS, command.id, "command-exists", f"readback: {command.readback} is not in {COMMANDS}"
            )
    for sequence in parts.sequences:
        for where, step in _steps(sequence):
            sent = [step.send] if step.send is not None else []
            sent += [refusal.send for refusal in step.refused]
            for text in sent:
                if missing(text):
                    yield Problem(
                        SAFETY,
                        sequence.id,
                        "command-exists",
                        f"{where}: {command_name_of(text)} (in {text!r}) is not in {COMMANDS}",
                    )


@_rule("errata-exists")
def _errata_exists(parts: SpecParts) -> Iterator[Problem]:
    # Every key named `errata` or `*_errata`, in any file, refers to errata.yaml entries (protocol.yaml
    # has e.g. framing.max_command_length_errata); walking the raw data finds them all.
    known = {erratum.id for erratum in parts.errata}
    for file, document in parts.raw.items():
        for entry, key, reference in _errata_references(document, "-"):
            if reference not in known:
                yield Problem(file, entry, "errata-exists", f"{key}: {reference} is not in {ERRATA}")


@_rule("affects-exists")
def _affects_exists(parts: SpecParts) -> Iterator[Problem]:
    known = {requirement_id for requirement_id, _ in parts.requirement_ids()}
    for erratum in parts.errata:
        for requirement_id in erratum.affects:
            if requirement_id not in known:
                yield Problem(
                    ERRATA, erratum.id, "affects-exists", f"affects: {requirement_id} is no requirement id"
                )


def _profile_keys(arg: ArgSpec) -> Iterator[str]:
    if arg.profile is not None:
        yield arg.profile
    if arg.profile_by is not None:
        yield from arg.profile_by.values()


@_rule("profile-ref")
def _profile_ref(parts: SpecParts) -> Iterator[Problem]:
    for command in parts.commands:
        for arg in command.args:
            for key in _profile_keys(arg):
                for model in command.robots:
                    message = _unresolved(parts.robots.get(model), model, key)
                    if message is not None:
                        yield Problem(COMMANDS, command.id, "profile-ref", f"arg {arg.name}: {message}")


def _unresolved(robot: RobotProfile | None, model: str, key: str) -> str | None:
    if robot is None:
        return f"profile {key} needs robots/{model}.yaml, which is missing"
    if robot.node(key) is None:
        return f"profile {key} is not in {robot.source_file}"
    if robot.lookup(key) is None:
        return f"profile {key} in {robot.source_file} is not a range (no min, max or values)"
    return None


@_rule("range-agrees-with-profile")
def _range_agrees(parts: SpecParts) -> Iterator[Problem]:
    # A literal bound next to a profile key is a second copy of one fact; if they differ, one is wrong.
    for command in parts.commands:
        for arg in command.args:
            if arg.profile is None:
                continue
            for model in command.robots:
                robot = parts.robots.get(model)
                limits = robot.lookup(arg.profile) if robot is not None else None
                if robot is None or limits is None:
                    continue  # reported by profile-ref
                where = f"{robot.source_file} {arg.profile}"
                for bound, literal, profiled in (("min", arg.min, limits.min), ("max", arg.max, limits.max)):
                    if literal is None or profiled is None or math.isclose(literal, profiled, abs_tol=1e-9):
                        continue
                    yield Problem(
                        COMMANDS,
                        command.id,
                        "range-agrees-with-profile",
                        f"arg {arg.name}: {bound} {literal:g} but {where}.{bound} is {profiled:g}",
                    )
                if (
                    arg.values is not None
                    and limits.values is not None
                    and set(arg.values) != set(limits.values)
                ):
                    yield Problem(
                        COMMANDS,
                        command.id,
                        "range-agrees-with-profile",
                        f"arg {arg.name}: values {list(arg.values)} but {where}.values is "
                        f"{list(limits.values)}",
                    )


@_rule("chapter-commands-covered")
def _chapter_commands(parts: SpecParts) -> Iterator[Problem]:
    # The chapter text is not shipped, so protocol.yaml keeps the list of the command names it mentions.
    chapter = parts.protocol.chapter_commands
    if chapter is None:
        yield Problem(
            PROTOCOL,
            "chapter_commands",
            "chapter-commands-covered",
            "key missing: list every command name the TCP/IP communication chapter mentions",
        )
        return
    by_name = {command.name: command for command in parts.commands}
    folded = {command.name.casefold(): command for command in parts.commands}
    covered: set[str] = set()
    for item in chapter:
        # The chapter writes GetTRF where the command page says GetTrf (ERRATA I-48); the case
        # sensitivity of names is not stated, so a match that differs only in case counts.
        command = by_name.get(item.command) or folded.get(item.command.casefold())
        if command is None:
            yield Problem(
                PROTOCOL,
                item.name,
                "chapter-commands-covered",
                f"the chapter names {item.command}: not in {COMMANDS}",
            )
            continue
        covered.add(command.name)
        if command.chapter_section is None:
            yield Problem(
                COMMANDS,
                command.id,
                "chapter-commands-covered",
                f"the chapter names {item.name} (protocol.yaml chapter_commands): chapter_section missing",
            )
    for command in parts.commands:
        if command.chapter_section is not None and command.name not in covered:
            yield Problem(
                COMMANDS,
                command.id,
                "chapter-commands-covered",
                f"chapter_section {command.chapter_section}, but not in protocol.yaml chapter_commands",
            )


_LEADING_SECTION = re.compile(r"3(?:\.[0-9]+)+")


def leading_section(section: str) -> str | None:
    """The chapter section a ``section:`` value starts with (``"3.3.6; RC › …"`` -> ``"3.3.6"``)."""
    match = _LEADING_SECTION.match(section.strip())
    return match.group(0) if match else None


@_rule("chapter-sections-covered")
def _chapter_sections(parts: SpecParts) -> Iterator[Problem]:
    covered = {leading_section(sequence.section) for sequence in parts.sequences}
    for section in SAFETY_SECTIONS:
        if section not in covered:
            yield Problem(
                SAFETY, section, "chapter-sections-covered", f"no sequence has section {section} (§{section})"
            )


@_rule("monitoring-flags")
def _monitoring_flags(parts: SpecParts) -> Iterator[Problem]:
    # §3.2.3: the chg, opt and prd columns belong to Table 3; a code outside it has no such column.
    for code in parts.codes:
        flags = {"chg": code.chg, "opt": code.opt, "prd": code.prd}
        if code.is_monitoring:
            absent = [name for name, value in flags.items() if value is None]
            if absent:
                yield Problem(
                    CODES,
                    code.id,
                    "monitoring-flags",
                    f"in Table 3 (monitoring) but {', '.join(absent)} missing",
                )
        else:
            present = [name for name, value in flags.items() if value is not None]
            if present:
                yield Problem(
                    CODES,
                    code.id,
                    "monitoring-flags",
                    f"not in Table 3 (monitoring) but has {', '.join(present)}",
                )


@_rule("payload-shape")
def _payload_shape(parts: SpecParts) -> Iterator[Problem]:
    for code in parts.codes:
        for message in _payload_problems(code.payload, strict=True):
            yield Problem(CODES, code.id, "payload-shape", f"payload: {message}")
        for reading in code.readings:
            if reading.payload is not None:
                for message in _payload_problems(reading.payload, strict=False):
                    yield Problem(CODES, code.id, "payload-shape", f"reading {reading.source!r}: {message}")


def _payload_problems(payload: PayloadModel, *, strict: bool) -> Iterator[str]:
    # §3.2: a body is a descriptive text or comma-separated return values in a documented order; the
    # decoder pairs each field with its type, and `values` constrains a field by name.
    if payload.text is not None:
        return
    # A reading may give only the fields as printed (e.g. Table 3's "d3 θ4"); types are optional there.
    if (strict or payload.types) and len(payload.types) != len(payload.fields):
        yield f"{len(payload.types)} types for {len(payload.fields)} fields"
    if len(set(payload.fields)) != len(payload.fields):
        repeated = sorted({name for name in payload.fields if payload.fields.count(name) > 1})
        yield f"field names repeated: {', '.join(repeated)}"
    for name in payload.values:
        if name not in payload.fields:
            yield f"values: {name} is not a field"
    if payload.min_count and not payload.repeat:
        yield "min_count without repeat: true"


@_rule("stimulus-known")
def _stimulus_known(parts: SpecParts) -> Iterator[Problem]:
    for sequence in parts.sequences:
        for where, step in _steps(sequence):
            if step.stimulus is not None and step.stimulus.split()[0] not in STIMULUS_COMMANDS:
                yield Problem(
                    SAFETY,
                    sequence.id,
                    "stimulus-known",
                    f"{where}: {step.stimulus!r} is not one of {', '.join(STIMULUS_COMMANDS)}",
                )


@_rule("needs-declared")
def _needs_declared(parts: SpecParts) -> Iterator[Problem]:
    # The engine skips a sequence whose needs the run cannot meet (no stimulus port): an undeclared
    # stimulus would make the case fail instead of being skipped with its reason.
    for sequence in parts.sequences:
        needs = set(sequence.needs)
        for where, step in _steps(sequence):
            if step.stimulus is None:
                continue
            word = step.stimulus.split()[0]
            if "stimulus" not in needs and f"stimulus:{word}" not in needs:
                yield Problem(
                    SAFETY,
                    sequence.id,
                    "needs-declared",
                    f"{where} uses stimulus {word!r}: needs lacks stimulus:{word}",
                )


@_rule("since-step-earlier")
def _since_step_earlier(parts: SpecParts) -> Iterator[Problem]:
    # A window that opens at a later step (or outside ``steps``) would judge messages the step cannot
    # have caused; set-up and recovery steps are never verdicts, so they have no window to widen.
    for sequence in parts.sequences:
        for part in ("setup", "steps", "recovery"):
            for index, step in enumerate(getattr(sequence, part)):
                since = step.expect.since_step if step.expect is not None else None
                if since is None:
                    continue
                if part != "steps" or since > index + 1:
                    yield Problem(
                        SAFETY,
                        sequence.id,
                        "since-step-earlier",
                        f"{part}[{index}] since_step {since}: must name this or an earlier step of steps",
                    )
        for part in ("setup", "recovery"):
            for index, step in enumerate(getattr(sequence, part)):
                if step.connection is not None or step.motion is not None:
                    yield Problem(
                        SAFETY,
                        sequence.id,
                        "since-step-earlier",
                        f"{part}[{index}]: connection/motion are judged in steps only",
                    )


@_rule("sequence-payload-fits")
def _sequence_payload_fits(parts: SpecParts) -> Iterator[Problem]:
    # One reading everywhere (ERRATA-I-24): a sequence that requires a value its code's payload refuses
    # would blame every endpoint, whichever of the two it follows.
    codes = {code.code: code for code in parts.codes}
    for sequence in parts.sequences:
        for where, step in _steps(sequence):
            for message in step.expect.messages if step.expect is not None else ():
                code = codes.get(message.code)
                if code is None or message.payload is None or code.payload.text is not None:
                    continue
                issues = decode_payload(",".join(message.payload), code.payload_spec()).issues
                if issues:
                    yield Problem(
                        SAFETY,
                        sequence.id,
                        "sequence-payload-fits",
                        f"{where} expect: [{message.code}][{','.join(message.payload)}] does not fit "
                        f"{code.id}'s payload: " + "; ".join(str(issue) for issue in issues),
                    )


# --------------------------------------------------------------------------------------------------
# states.yaml (the state machine) against itself and the other files
# --------------------------------------------------------------------------------------------------
def _command_names(states: StatesSpec) -> Iterator[tuple[str, str]]:
    """(command name, where) for every command states.yaml names, in file order."""
    for group in states.groups:
        for name in group.commands:
            yield name, f"group {group.id}"
    for entry in states.entries:
        yield entry.name, "an entry"


@_rule("states-commands-covered")
def _states_commands_covered(parts: SpecParts) -> Iterator[Problem]:
    # Every command resolves to an explicit precondition and effect: no catch-all default, so that a
    # command added to commands.yaml must be placed (and its requires agree, see below).
    known = {command.name for command in parts.commands}
    named: dict[str, str] = {}
    for name, where in _command_names(parts.states):
        if name not in known:
            yield Problem(STATES, name, "states-commands-covered", f"{where} names {name}: not in {COMMANDS}")
        elif name in named:
            yield Problem(
                STATES, name, "states-commands-covered", f"named by {named[name]} and again by {where}"
            )
        else:
            named[name] = where
    for command in parts.commands:
        if command.name not in named:
            yield Problem(
                STATES,
                command.name,
                "states-commands-covered",
                f"{command.name} of {COMMANDS} is in no group and has no entry",
            )


@_rule("states-stimuli-covered")
def _states_stimuli_covered(parts: SpecParts) -> Iterator[Problem]:
    seen: set[tuple[str, str | None]] = set()
    words: set[str] = set()
    for rule in parts.states.stimuli:
        label = " ".join((rule.stimulus, *rule.args[:1]))
        if rule.stimulus not in STIMULUS_COMMANDS:
            yield Problem(
                STATES,
                label,
                "states-stimuli-covered",
                f"{rule.stimulus!r} is not one of {', '.join(STIMULUS_COMMANDS)}",
            )
        words.add(rule.stimulus)
        for arg in rule.args or (None,):
            if (rule.stimulus, arg) in seen:
                shown = f"{rule.stimulus} {arg}" if arg is not None else rule.stimulus
                yield Problem(STATES, label, "states-stimuli-covered", f"{shown!r} has two rules")
            seen.add((rule.stimulus, arg))
    for word in STIMULUS_COMMANDS:
        if word not in words:
            yield Problem(STATES, word, "states-stimuli-covered", f"stimulus {word!r} has no rule")


@_rule("states-variables-documented")
def _states_variables_documented(parts: SpecParts) -> Iterator[Problem]:
    # A variable the protocol does not show could not be observed by the suite nor set by a client.
    codes = {code.code: code for code in parts.codes}
    commands = {command.name: command for command in parts.commands}
    for variable in parts.states.variables:
        doc = variable.documented_by
        problem = None
        if doc.command is not None:
            command = commands.get(doc.command)
            if command is None:
                problem = f"documented_by: {doc.command} is not in {COMMANDS}"
            elif doc.arg not in {arg.name for arg in command.args}:
                problem = f"documented_by: {doc.command} has no argument {doc.arg}"
        elif doc.code is not None:
            code = codes.get(doc.code)
            if code is None:
                problem = f"documented_by: {doc.code} is not in {CODES}"
            elif doc.field is not None and doc.field not in code.payload.fields:
                fields = list(code.payload.fields)
                problem = f"documented_by: [{doc.code}] has no field {doc.field} (fields: {fields})"
        if variable.name in STATUS_VARIABLES and (doc.code, doc.field) != (2007, variable.name):
            problem = f"{variable.name} is a [2007] field: documented_by must be [2007] field {variable.name}"
        if problem is not None:
            yield Problem(STATES, variable.name, "states-variables-documented", problem)


def _clauses(states: StatesSpec) -> Iterator[tuple[str, str | None, EffectClause]]:
    """(entry label, command name or None, clause) for every effect clause."""
    for group in states.groups:
        for clause in group.effect:
            yield f"group {group.id}", None, clause
    for entry in states.entries:
        for clause in entry.effect:
            yield entry.name, entry.name, clause
    for rule in states.stimuli:
        for clause in rule.effect:
            yield " ".join((rule.stimulus, *rule.args[:1])), None, clause


@_rule("states-references")
def _states_references(parts: SpecParts) -> Iterator[Problem]:
    states = parts.states
    rule = "states-references"
    variables = {}
    for variable in states.variables:
        if variable.name in variables:
            yield Problem(STATES, variable.name, rule, f"variable {variable.name} is declared twice")
        variables[variable.name] = variable
    guards = {}
    for guard in states.guards:
        if guard.id in guards:
            yield Problem(STATES, guard.id, rule, f"guard {guard.id} is declared twice")
        guards[guard.id] = guard
    commands = {command.name: command for command in parts.commands}
    codes = {code.code for code in parts.codes}

    def check_condition(label: str, key: str, condition: Condition) -> Iterator[Problem]:
        for name, wanted in condition.items():
            variable = variables.get(name)
            if variable is None:
                yield Problem(STATES, label, rule, f"{key}: {name} is no variable")
                continue
            if isinstance(wanted, Contains) != (variable.kind == "names"):
                yield Problem(STATES, label, rule, f"{key}: {name} is a {variable.kind} variable")
                continue
            allowed = variable.values
            listed = (
                wanted if isinstance(wanted, tuple) else () if isinstance(wanted, Contains) else (wanted,)
            )
            for value in listed:
                if allowed is not None and value not in allowed:
                    yield Problem(STATES, label, rule, f"{key}: {name} takes {list(allowed)}, not {value}")

    def check_clause(label: str, command: str | None, clause: EffectClause) -> Iterator[Problem]:
        yield from check_condition(label, "when", clause.when)
        arg_names = {arg.name for arg in commands[command].args} if command in commands else None
        for key, changes in (("set", clause.set), ("add", clause.add), ("remove", clause.remove)):
            for name, value in changes.items():
                variable = variables.get(name)
                if variable is None:
                    yield Problem(STATES, label, rule, f"{key}: {name} is no variable")
                    continue
                if (key == "set") == (variable.kind == "names"):
                    yield Problem(STATES, label, rule, f"{key}: {name} is a {variable.kind} variable")
                if isinstance(value, ArgValue):
                    if arg_names is None or value.arg not in arg_names:
                        yield Problem(
                            STATES,
                            label,
                            rule,
                            f"{key}: {name} from argument {value.arg}, which "
                            f"{command or 'this rule'} does not have",
                        )
                    if value.else_setting is not None and value.else_setting not in commands:
                        yield Problem(
                            STATES,
                            label,
                            rule,
                            f"{key}: else_setting {value.else_setting} is not in {COMMANDS}",
                        )
                elif variable.values is not None and value not in variable.values:
                    yield Problem(
                        STATES, label, rule, f"set: {name} takes {list(variable.values)}, not {value}"
                    )

    for guard in states.guards:
        yield from check_condition(guard.id, "when", guard.when)
        yield from check_condition(guard.id, "only_when", guard.only_when)
        for text in (*guard.setup, *guard.release):
            if command_name_of(text) not in commands:
                yield Problem(
                    STATES, guard.id, rule, f"{text!r}: {command_name_of(text)} is not in {COMMANDS}"
                )
    for label, command, clause in _clauses(states):
        yield from check_clause(label, command, clause)
    uses = [(f"group {g.id}", g.guards) for g in states.groups] + [(e.name, e.guards) for e in states.entries]
    for label, used in uses:
        for use in used:
            if use.guard not in guards:
                yield Problem(STATES, label, rule, f"guards: {use.guard} is no guard")
            if use.code is not None and use.code not in codes:
                yield Problem(STATES, label, rule, f"guards: code {use.code} is not in {CODES}")
    for entry in states.entries:
        for text in entry.undo:
            if command_name_of(text) not in commands:
                yield Problem(
                    STATES, entry.name, rule, f"undo {text!r}: {command_name_of(text)} is not in {COMMANDS}"
                )
    for guard in states.guards:
        if guard.code not in codes:
            yield Problem(STATES, guard.id, rule, f"code {guard.code} is not in {CODES}")
    for event in states.events:
        if event.code not in codes:
            yield Problem(STATES, f"event {event.code}", rule, f"code {event.code} is not in {CODES}")
        if event.reports is not None and event.reports not in variables:
            yield Problem(STATES, f"event {event.code}", rule, f"reports: {event.reports} is no variable")


@_rule("states-agree-with-commands")
def _states_agree_with_commands(parts: SpecParts) -> Iterator[Problem]:
    # commands.yaml's `requires` and `errors` and states.yaml's guards state one fact twice: each
    # command's guards must state exactly its requires, and answer with a code its page lists.
    model = StateModel(parts.states, {command.name: command for command in parts.commands})
    for command in parts.commands:
        resolved = model.rule(command.name)
        if resolved is None:
            continue  # states-commands-covered
        stated = {guard.requires for guard, _ in resolved.guards if guard.requires is not None}
        required = set(command.requires) - {"any"}
        where = f"{resolved.source} ({STATES})"
        if stated != required:
            yield Problem(
                COMMANDS,
                command.id,
                "states-agree-with-commands",
                f"requires {sorted(required)} but the guards of {where} state {sorted(stated)}",
            )
        if command.open or {"requires", "errors"} & set(command.open_keys):
            continue
        arg_names = {arg.name for arg in command.args}
        for guard, code in resolved.guards:
            if guard.args and not set(guard.args) & arg_names:
                continue  # an argument guard on a command without that argument never fires
            if code not in command.errors and code not in command.emits:
                yield Problem(
                    COMMANDS,
                    command.id,
                    "states-agree-with-commands",
                    f"guard {guard.id} of {where} answers [{code}], not among errors {list(command.errors)}",
                )


def _normal_state(model: StateModel) -> State:
    # safety.yaml's header: before set-up the robot is activated, not in error, not paused, no stop,
    # the key on Automatic (the boot state otherwise).
    return model.with_values(model.boot_state(), **{"as": 1, "hs": 1})


@_rule("states-agree-with-safety")
def _states_agree_with_safety(parts: SpecParts) -> Iterator[Problem]:
    # Run each sequence's set-up and steps through the model: a refusal it states must be the code the
    # model gives in that state, and a [2007] field a step's own effect writes must have the stated value.
    model = StateModel(parts.states, {command.name: command for command in parts.commands})
    for sequence in parts.sequences:
        state = _normal_state(model)
        for part in ("setup", "steps"):
            for index, step in enumerate(getattr(sequence, part)):
                where = f"{part}[{index}]"
                written: set[str] = set()
                before = state
                if step.stimulus is not None:
                    word, *rest = step.stimulus.split()
                    stimulus = model.stimulus_rule(word, rest[0] if rest else None)
                    if stimulus is not None:
                        for clause in model.matched_clauses(stimulus.effect, before):
                            written.update(model.variables if clause.boot else clause.written())
                    state = model.stimulate(word, before, rest[0] if rest else None)
                if step.send is not None:
                    name, args = _sent(step.send)
                    resolved = model.rule(name)
                    if resolved is not None and model.precondition_failure(name, before, args) is None:
                        named = dict(zip((arg.name for arg in model.commands[name].args), args, strict=False))
                        for clause in model.matched_clauses(resolved.effect, before, named):
                            written.update(model.variables if clause.boot else clause.written())
                        state = model.apply(name, before, args)
                for field_name, expected in step.status.items():
                    if field_name in written and state.get(field_name) != expected:
                        yield Problem(
                            SAFETY,
                            sequence.id,
                            "states-agree-with-safety",
                            f"{where} status {field_name}: {expected}, but {STATES} gives "
                            f"{state.get(field_name)}",
                        )
                for refusal in step.refused:
                    name, args = _sent(refusal.send)
                    code = model.precondition_failure(name, state, args)
                    if code != refusal.code:
                        given = f"[{code}]" if code is not None else "acceptance"
                        yield Problem(
                            SAFETY,
                            sequence.id,
                            "states-agree-with-safety",
                            f"{where} refused {refusal.send!r} with [{refusal.code}], but {STATES} "
                            f"gives {given}",
                        )


def _sent(text: str) -> tuple[str, tuple[str, ...]]:
    parsed = parse_command(text).command
    if parsed is None:
        return command_name_of(text), ()
    return parsed.name, tuple(parsed.args)


def _steps(sequence: SequenceSpec) -> Iterator[tuple[str, Any]]:
    for part in ("setup", "steps", "recovery"):
        for index, step in enumerate(getattr(sequence, part)):
            yield f"{part}[{index}]", step


def _errata_references(node: Any, entry: str) -> Iterator[tuple[str, str, str]]:
    if isinstance(node, dict):
        label = node.get("id") if isinstance(node.get("id"), str) else None
        entry = label or entry
        for key, value in node.items():
            if isinstance(key, str) and (key == "errata" or key.endswith("_errata")):
                references = value if isinstance(value, list) else [value]
                for reference in references:
                    if isinstance(reference, str):
                        yield entry, key, reference
            else:
                # At the top of a file the section key (e.g. framing) is the best name for the entry.
                yield from _errata_references(value, str(key) if entry == "-" else entry)
    elif isinstance(node, list):
        for item in node:
            yield from _errata_references(item, entry)


def run_checks(parts: SpecParts) -> list[Problem]:
    problems: list[Problem] = []
    for check in CHECKS.values():
        problems.extend(check(parts))
    return problems
