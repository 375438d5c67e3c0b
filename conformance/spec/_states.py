"""specs/states.yaml as types, and :class:`StateModel`: the robot's state machine as a pure function.

The model answers two questions for any command or stimulus and any state: would the robot refuse it,
and with which code (``precondition_failure``), and what is the state afterwards (``apply``,
``stimulate``). No I/O and no clock: the suite derives its set-up, undo and expected-status tables
from it, the emulator can take its preconditions from it, and a stateful test can run on it.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import TYPE_CHECKING, Any

from conformance.protocol import parse_float

if TYPE_CHECKING:
    from conformance.spec._model import CommandSpec

Scalar = int | float
#: A variable's value: a number, or a set of names (``kind: names``).
Value = Scalar | frozenset[str]
#: A state: every variable of states.yaml and its value.
State = Mapping[str, Value]

#: The [2007] fields among the variables (RT › GetStatusRobot p. 288); the suite reads them back.
STATUS_VARIABLES = ("as", "hs", "sm", "es", "pm", "eob", "eom")


@dataclass(frozen=True)
class ArgValue:
    """A value taken from the command's argument ``arg`` (``else_setting``: the setting's value when the
    argument is left out, e.g. ActivateSim's mode comes from SetSimModeCfg)."""

    arg: str
    else_setting: str | None = None


@dataclass(frozen=True)
class Contains:
    """A condition on a set of names: it holds the command's argument ``arg``."""

    arg: str


ConditionValue = Scalar | tuple[Scalar, ...] | Contains
Condition = Mapping[str, ConditionValue]


@dataclass(frozen=True)
class EffectClause:
    """One clause of an effect: applied when ``when`` holds in the state before the command."""

    when: Condition = field(default_factory=lambda: MappingProxyType({}))
    set: Mapping[str, Scalar | ArgValue] = field(default_factory=lambda: MappingProxyType({}))
    add: Mapping[str, ArgValue] = field(default_factory=lambda: MappingProxyType({}))
    remove: Mapping[str, ArgValue] = field(default_factory=lambda: MappingProxyType({}))
    boot: bool = False  # every variable back to its boot value, before the clause's own changes
    open: bool = False  # not stated by the manual: followed by the model, never judged by the suite
    notes: str | None = None

    def written(self) -> tuple[str, ...]:
        return (*self.set, *self.add, *self.remove)


@dataclass(frozen=True)
class Documentation:
    """Where the protocol shows a variable: a payload field of a code, a code, or a command's argument."""

    code: int | None = None
    field: str | None = None
    command: str | None = None
    arg: str | None = None

    def __str__(self) -> str:
        if self.command is not None:
            return f"{self.command} argument {self.arg}"
        return f"[{self.code}] field {self.field}" if self.field is not None else f"[{self.code}]"


@dataclass(frozen=True)
class StateVariable:
    name: str
    documented_by: Documentation
    boot: Value
    section: str
    kind: str = "value"  # value | names
    values: tuple[Scalar, ...] | None = None  # None: any number
    slow: bool = False  # a change moves brakes and power stages (seconds, not a reply's time)
    errata: tuple[str, ...] = ()
    notes: str | None = None


@dataclass(frozen=True)
class Guard:
    """A precondition: ``when`` must hold (while ``only_when`` holds), else the robot answers ``code``."""

    id: str
    code: int
    section: str
    when: Condition = field(default_factory=lambda: MappingProxyType({}))
    only_when: Condition = field(default_factory=lambda: MappingProxyType({}))
    args: Mapping[str, tuple[Scalar, ...]] = field(default_factory=lambda: MappingProxyType({}))
    requires: str | None = None  # the commands.yaml `requires` word the guard states
    setup: tuple[str, ...] = ()  # commands that make the guard hold ("{arg}" filled from the command)
    release: tuple[str, ...] = ()  # commands that undo the set-up
    errata: tuple[str, ...] = ()
    notes: str | None = None


@dataclass(frozen=True)
class GuardUse:
    """A guard as a command uses it; ``code`` when the command answers another code than the guard's."""

    guard: str
    code: int | None = None


@dataclass(frozen=True)
class CommandGroup:
    id: str
    commands: tuple[str, ...]
    guards: tuple[GuardUse, ...]
    effect: tuple[EffectClause, ...]
    section: str
    errata: tuple[str, ...] = ()
    notes: str | None = None


@dataclass(frozen=True)
class CommandEntry:
    name: str
    guards: tuple[GuardUse, ...]
    effect: tuple[EffectClause, ...]
    section: str
    undo: tuple[str, ...] = ()
    errata: tuple[str, ...] = ()
    notes: str | None = None


@dataclass(frozen=True)
class StimulusRule:
    """A stimulus-port command (its first word) with the arguments this rule covers (() = none)."""

    stimulus: str
    effect: tuple[EffectClause, ...]
    section: str
    args: tuple[str, ...] = ()
    errata: tuple[str, ...] = ()
    notes: str | None = None


@dataclass(frozen=True)
class EventSpec:
    """A message the robot sends on its own; ``reports`` is the variable whose change it announces."""

    code: int
    section: str
    reports: str | None = None
    errata: tuple[str, ...] = ()
    notes: str | None = None


@dataclass(frozen=True)
class StatesSpec:
    """states.yaml, as loaded (in file order; duplicates are kept for the linter to report)."""

    variables: tuple[StateVariable, ...]
    guards: tuple[Guard, ...]
    groups: tuple[CommandGroup, ...]
    entries: tuple[CommandEntry, ...]
    stimuli: tuple[StimulusRule, ...]
    events: tuple[EventSpec, ...]


@dataclass(frozen=True)
class CommandRule:
    """What states.yaml says about one command: its guards (resolved), effect and undo, and where from."""

    name: str
    source: str  # "entry" or "group <id>"
    guards: tuple[tuple[Guard, int], ...]  # each guard with the code this command answers
    effect: tuple[EffectClause, ...]
    undo: tuple[str, ...]
    section: str


# --------------------------------------------------------------------------------------------------
# Building from schema-valid YAML
# --------------------------------------------------------------------------------------------------
def _scalar(value: Any) -> Scalar:
    return value if isinstance(value, int | float) and not isinstance(value, bool) else int(value)


def _condition(data: Any) -> Condition:
    built: dict[str, ConditionValue] = {}
    for name, value in (data or {}).items():
        if isinstance(value, list):
            built[str(name)] = tuple(_scalar(item) for item in value)
        elif isinstance(value, dict):
            built[str(name)] = Contains(str(value["contains"]["arg"]))
        else:
            built[str(name)] = _scalar(value)
    return MappingProxyType(built)


def _arg_value(data: Mapping[str, Any]) -> ArgValue:
    return ArgValue(str(data["arg"]), data.get("else_setting"))


def _clause(data: Mapping[str, Any]) -> EffectClause:
    sets = {
        str(name): _arg_value(value) if isinstance(value, dict) else _scalar(value)
        for name, value in (data.get("set") or {}).items()
    }
    return EffectClause(
        when=_condition(data.get("when")),
        set=MappingProxyType(sets),
        add=MappingProxyType({str(k): _arg_value(v) for k, v in (data.get("add") or {}).items()}),
        remove=MappingProxyType({str(k): _arg_value(v) for k, v in (data.get("remove") or {}).items()}),
        boot=bool(data.get("boot", False)),
        open=bool(data.get("open", False)),
        notes=data.get("notes"),
    )


def _effect(data: Any) -> tuple[EffectClause, ...]:
    return tuple(_clause(item) for item in data or ())


def _guard_uses(data: Any) -> tuple[GuardUse, ...]:
    return tuple(
        GuardUse(item) if isinstance(item, str) else GuardUse(str(item["guard"]), item.get("code"))
        for item in data or ()
    )


def _strings(data: Any) -> tuple[str, ...]:
    return tuple(str(item) for item in data or ())


def build_states(data: Mapping[str, Any]) -> StatesSpec:
    variables = []
    for item in data["variables"]:
        doc = item["documented_by"]
        kind = str(item.get("kind", "value"))
        boot: Value = frozenset(_strings(item["boot"])) if kind == "names" else _scalar(item["boot"])
        values = item.get("values")
        variables.append(
            StateVariable(
                name=str(item["name"]),
                documented_by=Documentation(
                    doc.get("code"), doc.get("field"), doc.get("command"), doc.get("arg")
                ),
                boot=boot,
                section=str(item["section"]),
                kind=kind,
                values=tuple(_scalar(v) for v in values) if values is not None else None,
                slow=bool(item.get("slow", False)),
                errata=_strings(item.get("errata")),
                notes=item.get("notes"),
            )
        )
    guards = tuple(
        Guard(
            id=str(item["id"]),
            code=int(item["code"]),
            section=str(item["section"]),
            when=_condition(item.get("when")),
            only_when=_condition(item.get("only_when")),
            args=MappingProxyType(
                {str(k): tuple(_scalar(v) for v in values) for k, values in (item.get("args") or {}).items()}
            ),
            requires=item.get("requires"),
            setup=_strings(item.get("setup")),
            release=_strings(item.get("release")),
            errata=_strings(item.get("errata")),
            notes=item.get("notes"),
        )
        for item in data["guards"]
    )
    commands = data["commands"]
    groups = tuple(
        CommandGroup(
            id=str(item["id"]),
            commands=_strings(item["commands"]),
            guards=_guard_uses(item["guards"]),
            effect=_effect(item["effect"]),
            section=str(item["section"]),
            errata=_strings(item.get("errata")),
            notes=item.get("notes"),
        )
        for item in commands["groups"]
    )
    entries = tuple(
        CommandEntry(
            name=str(item["name"]),
            guards=_guard_uses(item["guards"]),
            effect=_effect(item["effect"]),
            section=str(item["section"]),
            undo=_strings(item.get("undo")),
            errata=_strings(item.get("errata")),
            notes=item.get("notes"),
        )
        for item in commands["entries"]
    )
    stimuli = tuple(
        StimulusRule(
            stimulus=str(item["stimulus"]),
            effect=_effect(item["effect"]),
            section=str(item["section"]),
            args=_strings(item.get("args")),
            errata=_strings(item.get("errata")),
            notes=item.get("notes"),
        )
        for item in data["stimuli"]
    )
    events = tuple(
        EventSpec(
            code=int(item["code"]),
            section=str(item["section"]),
            reports=item.get("reports"),
            errata=_strings(item.get("errata")),
            notes=item.get("notes"),
        )
        for item in data["events"]
    )
    return StatesSpec(tuple(variables), guards, groups, entries, stimuli, events)


# --------------------------------------------------------------------------------------------------
# The model
# --------------------------------------------------------------------------------------------------
def _number(text: str) -> Scalar | None:
    parsed = parse_float(text)
    if parsed is None:
        return None
    return int(parsed) if parsed.is_integer() else parsed


class StateModel:
    """The state machine of states.yaml over the commands of commands.yaml (pure; states are mappings).

    ``args`` are the command's arguments as sent (text), in the order of its commands.yaml ``args``.
    """

    def __init__(self, states: StatesSpec, commands: Mapping[str, CommandSpec]) -> None:
        self.states = states
        self.commands = commands
        self.variables: Mapping[str, StateVariable] = MappingProxyType(
            {variable.name: variable for variable in reversed(states.variables)}
        )
        self.guards: Mapping[str, Guard] = MappingProxyType(
            {guard.id: guard for guard in reversed(states.guards)}
        )
        rules: dict[str, CommandRule] = {}
        for group in states.groups:
            for name in group.commands:
                rules.setdefault(
                    name, self._rule(name, f"group {group.id}", group.guards, group.effect, (), group.section)
                )
        for entry in states.entries:
            # An entry is the explicit rule for its command, whatever a group says (the linter reports both).
            rules[entry.name] = self._rule(
                entry.name, "entry", entry.guards, entry.effect, entry.undo, entry.section
            )
        self._rules: Mapping[str, CommandRule] = MappingProxyType(rules)

    def _rule(
        self,
        name: str,
        source: str,
        uses: Sequence[GuardUse],
        effect: tuple[EffectClause, ...],
        undo: tuple[str, ...],
        section: str,
    ) -> CommandRule:
        guards = tuple(
            (self.guards[use.guard], use.code if use.code is not None else self.guards[use.guard].code)
            for use in uses
            if use.guard in self.guards
        )
        return CommandRule(name, source, guards, effect, undo, section)

    # ----------------------------------------------------------------------------- lookup
    def rule(self, command: str) -> CommandRule | None:
        """The rule for ``command`` (its entry, else its group), or None when states.yaml has none."""
        return self._rules.get(command)

    def stimulus_rule(self, stimulus: str, arg: str | None = None) -> StimulusRule | None:
        """The rule for a stimulus-port command (first word) and its argument, or None."""
        for rule in self.states.stimuli:
            if rule.stimulus != stimulus:
                continue
            if (arg is None and not rule.args) or (arg is not None and arg in rule.args):
                return rule
        return None

    def boot_state(self) -> State:
        """Every variable at its boot value (power-up, §3.1.5)."""
        return MappingProxyType({name: variable.boot for name, variable in self.variables.items()})

    def with_values(self, state: State, **values: Value) -> State:
        """``state`` with some variables changed (the model's states are read-only mappings)."""
        changed = dict(state)
        changed.update(values)
        return MappingProxyType(changed)

    @property
    def event_codes(self) -> frozenset[int]:
        """Codes the robot sends on its own, never as the reply to a command (states.yaml events)."""
        return frozenset(event.code for event in self.states.events)

    # ----------------------------------------------------------------------------- preconditions
    def failed_guard(self, command: str, state: State, args: Sequence[str] = ()) -> tuple[Guard, int] | None:
        """The first guard of ``command`` that ``state`` (and ``args``) does not meet, with its code."""
        rule = self._rules.get(command)
        if rule is None:
            return None
        named = self._named_args(command, args)
        for guard, code in rule.guards:
            if self._guard_fails(guard, state, named):
                return guard, code
        return None

    def _guard_fails(self, guard: Guard, state: State, named: Mapping[str, str]) -> bool:
        if not self._holds(guard.only_when, state, named):
            return False
        if not self._holds(guard.when, state, named):
            return True
        for arg, allowed in guard.args.items():
            text = named.get(arg)
            if text is not None and _number(text) not in allowed:
                return True
        return False

    def precondition_failure(self, command: str, state: State, args: Sequence[str] = ()) -> int | None:
        """The code that refuses ``command`` in ``state``, or None when the command is accepted."""
        failed = self.failed_guard(command, state, args)
        return failed[1] if failed is not None else None

    def usage_restriction_failure(self, command: str, state: State, args: Sequence[str] = ()) -> int | None:
        """The code of the first unmet guard that states a commands.yaml ``requires`` word (the usage
        restrictions a robot checks on receipt: [1005], [1026]/[1027], [1011], [1043]/[1044]), or None.
        The other guards (activation blocked, a stop still present) are the command's own behaviour."""
        rule = self._rules.get(command)
        named = self._named_args(command, args)
        for guard, code in rule.guards if rule is not None else ():
            if guard.requires is not None and self._guard_fails(guard, state, named):
                return code
        return None

    # ----------------------------------------------------------------------------- effects
    def apply(
        self,
        command: str,
        state: State,
        args: Sequence[str] = (),
        settings: Mapping[str, Sequence[str]] | None = None,
    ) -> State:
        """The state after ``command`` was accepted (its preconditions are not checked here).

        ``settings``: values of settings as text (``{"SetSimModeCfg": ["2"]}``) for effects that fall back
        to a setting; absent ones take their commands.yaml default.
        """
        rule = self._rules.get(command)
        if rule is None:
            return state
        return self._apply_clauses(rule.effect, state, self._named_args(command, args), settings or {})

    def step(self, command: str, state: State, args: Sequence[str] = ()) -> tuple[int | None, State]:
        """(refusal code or None, state after): the command as the robot receives it."""
        code = self.precondition_failure(command, state, args)
        return (code, state) if code is not None else (None, self.apply(command, state, args))

    def stimulate(self, stimulus: str, state: State, arg: str | None = None) -> State:
        """The state after a stimulus-port command (unknown ones change nothing)."""
        rule = self.stimulus_rule(stimulus, arg)
        if rule is None:
            return state
        return self._apply_clauses(rule.effect, state, {}, {})

    def matched_clauses(
        self, effect: Sequence[EffectClause], state: State, args: Mapping[str, str] | None = None
    ) -> Iterator[EffectClause]:
        """The clauses of ``effect`` whose ``when`` holds in ``state``."""
        for clause in effect:
            if self._holds(clause.when, state, args or {}):
                yield clause

    def _apply_clauses(
        self,
        effect: Sequence[EffectClause],
        state: State,
        named: Mapping[str, str],
        settings: Mapping[str, Sequence[str]],
    ) -> State:
        after = dict(state)
        for clause in self.matched_clauses(effect, state, named):  # conditions read the state before
            if clause.boot:
                after.update(self.boot_state())
            for variable, value in clause.set.items():
                resolved = self._resolve(value, named, settings)
                if resolved is not None:
                    after[variable] = resolved
            for variable, value in clause.add.items():
                name = named.get(value.arg)
                current = after.get(variable, frozenset())
                if name is not None and isinstance(current, frozenset):
                    after[variable] = current | {name}
            for variable, value in clause.remove.items():
                name = named.get(value.arg)
                current = after.get(variable, frozenset())
                if name is not None and isinstance(current, frozenset):
                    after[variable] = current - {name}
        return MappingProxyType(after)

    def _resolve(
        self, value: Scalar | ArgValue, named: Mapping[str, str], settings: Mapping[str, Sequence[str]]
    ) -> Scalar | None:
        if not isinstance(value, ArgValue):
            return value
        text = named.get(value.arg)
        if text is None and value.else_setting is not None:
            text = self._setting(value.else_setting, settings)
        return _number(text) if text is not None else None

    def _setting(self, setter: str, settings: Mapping[str, Sequence[str]]) -> str | None:
        if settings.get(setter):
            return str(settings[setter][0])
        spec = self.commands.get(setter)
        default = spec.default if spec is not None else None
        if isinstance(default, list | tuple):
            default = default[0] if default else None
        return None if default is None or isinstance(default, dict) else str(default)

    def _named_args(self, command: str, args: Sequence[str]) -> dict[str, str]:
        spec = self.commands.get(command)
        if spec is None:
            return {}
        return {arg.name: str(text).strip() for arg, text in zip(spec.args, args, strict=False)}

    @staticmethod
    def _holds(condition: Condition, state: State, named: Mapping[str, str]) -> bool:
        for variable, wanted in condition.items():
            value = state.get(variable)
            if isinstance(wanted, Contains):
                name = named.get(wanted.arg)
                if not isinstance(value, frozenset) or name is None or name not in value:
                    return False
            elif isinstance(wanted, tuple):
                if value not in wanted:
                    return False
            elif value != wanted:
                return False
        return True

    # ----------------------------------------------------------------------------- what the suite derives
    def status_after(self, command: str) -> Mapping[str, int]:
        """[2007] fields every accepted ``command`` leaves at a constant value the manual states: the
        unconditional, stated ``set`` clauses of its effect (RT › GetStatusRobot)."""
        rule = self._rules.get(command)
        fields: dict[str, int] = {}
        for clause in rule.effect if rule is not None else ():
            if clause.when or clause.open:
                continue
            for variable, value in clause.set.items():
                if variable in STATUS_VARIABLES and isinstance(value, int):
                    fields[variable] = value
        return MappingProxyType(fields)

    def status_from_args(self, command: str) -> Mapping[str, ArgValue]:
        """[2007] fields an accepted ``command`` sets from an argument (ActivateSim: sm from its mode)."""
        rule = self._rules.get(command)
        fields: dict[str, ArgValue] = {}
        for clause in rule.effect if rule is not None else ():
            if clause.when or clause.open:
                continue
            for variable, value in clause.set.items():
                if variable in STATUS_VARIABLES and isinstance(value, ArgValue):
                    fields[variable] = value
        return MappingProxyType(fields)

    def activation_before(self, command: str) -> bool | None:
        """The activation state (``as``) in which an accepted ``command`` really changes a slow variable:
        its guard's value of ``as`` if it has one, else the opposite of what it sets; None when it
        changes no slow variable (activation, simulation mode: brakes and power stages, seconds)."""
        rule = self._rules.get(command)
        if rule is None:
            return None
        slow = {name for name, variable in self.variables.items() if variable.slow}
        if not any(variable in slow for clause in rule.effect for variable in clause.set):
            return None
        for guard, _ in rule.guards:
            wanted = guard.when.get("as")
            if isinstance(wanted, int) and not guard.only_when:
                return bool(wanted)
        for clause in rule.effect:
            value = clause.set.get("as")
            if isinstance(value, int) and not clause.when:
                return not bool(value)
        return None

    def undo(self, command: str, args: Sequence[str] = ()) -> tuple[str, ...]:
        """Commands that bring back what an accepted ``command`` changed (``{arg}`` filled in)."""
        rule = self._rules.get(command)
        return self._fill(rule.undo if rule is not None else (), command, args)

    def setup(self, command: str, args: Sequence[str] = ()) -> tuple[str, ...]:
        """Commands that make the guards with a set-up hold (e.g. the variable GetVariable reads)."""
        rule = self._rules.get(command)
        texts = [text for guard, _ in rule.guards for text in guard.setup] if rule is not None else []
        return self._fill(tuple(texts), command, args)

    def cleanup(self, command: str, args: Sequence[str] = ()) -> tuple[str, ...]:
        """Commands that remove what ``setup`` made, except what the command itself removes (an
        accepted DeleteVariable deletes the variable its set-up created)."""
        rule = self._rules.get(command)
        if rule is None:
            return ()
        removed = {variable for clause in rule.effect for variable in clause.remove}
        texts: list[str] = []
        for guard, _ in rule.guards:
            if not guard.setup:
                continue
            if any(
                isinstance(wanted, Contains) and variable in removed
                for variable, wanted in guard.when.items()
            ):
                continue
            texts.extend(guard.release)
        return self._fill(tuple(texts), command, args)

    def _fill(self, texts: tuple[str, ...], command: str, args: Sequence[str]) -> tuple[str, ...]:
        named = self._named_args(command, args)
        filled = []
        for text in texts:
            for name, value in named.items():
                text = text.replace("{" + name + "}", value)
            filled.append(text)
        return tuple(filled)
