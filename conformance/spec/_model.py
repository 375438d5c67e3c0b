"""The typed spec model: frozen dataclasses whose attribute names are the YAML keys (docs/contracts.md).

Everything here is immutable: tuples for lists and read-only mappings for mappings, so that the engine,
the checks and the emulator can share one loaded :class:`SpecSet` without copying it.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path
from types import MappingProxyType

from conformance.protocol import FieldType, PayloadSpec
from conformance.spec._states import StateModel, StatesSpec

_EMPTY: Mapping[str, object] = MappingProxyType({})


def _frozen_values() -> Mapping[str, tuple[int, ...]]:
    return MappingProxyType({})


@dataclass(frozen=True)
class PayloadModel:
    """``payload:`` of a code: a descriptive ``text``, or ``fields`` with one of ``types`` each (§3.2)."""

    fields: tuple[str, ...] = ()
    types: tuple[str, ...] = ()
    repeat: bool = False  # the fields repeat (variable-length lists: 2117, 3048, 2550)
    min_count: int = 0  # fewest repetitions when ``repeat``
    text: str | None = None
    values: Mapping[str, tuple[int, ...]] = field(default_factory=_frozen_values)

    @property
    def is_text(self) -> bool:
        return self.text is not None


@dataclass(frozen=True)
class Reading:
    """Another source's version of a code (a duplicate row, a command page, the vendor client)."""

    source: str
    payload: PayloadModel | None = None
    code: int | None = None
    commands: tuple[str, ...] = ()
    errata: str | None = None
    accepted: bool = False  # True: an endpoint that follows this reading is not a deviation
    ports: tuple[str, ...] = ()
    robots: tuple[str, ...] = ()
    tables: tuple[str, ...] = ()
    notes: str | None = None


@dataclass(frozen=True)
class CodeSpec:
    """One entry of codes.yaml: a reply or message code and its documented payload."""

    code: int
    id: str
    section: str
    tables: tuple[str, ...]  # subset of error, response, monitoring: the chapter tables that list it
    title: str
    payload: PayloadModel
    commands: tuple[str, ...] = ()  # producers; () when only the robot emits it
    ports: tuple[str, ...] = ()
    chg: bool | None = None  # Table 3 columns (§3.2.3); None for codes not in Table 3
    opt: bool | None = None
    prd: bool | None = None
    error_mode: str = "not-stated"
    robots: tuple[str, ...] = ("mcs500",)
    readings: tuple[Reading, ...] = ()
    errata: tuple[str, ...] = ()
    notes: str | None = None

    def payload_spec(self) -> PayloadSpec:
        """The payload as the protocol codec decodes it (built once: a capture judges it per message)."""
        cached = self.__dict__.get("_payload_spec")
        if cached is not None:
            return cached  # type: ignore[no-any-return]
        if self.payload.text is not None:
            built = PayloadSpec.descriptive(self.payload.text)
        else:
            built = PayloadSpec(
                fields=self.payload.fields,
                types=tuple(FieldType(name) for name in self.payload.types),
                repeat=self.payload.repeat,
                min_count=self.payload.min_count,
                values=dict(self.payload.values),
            )
        self.__dict__["_payload_spec"] = built  # not a field: equality and hashing ignore it
        return built

    @property
    def is_error(self) -> bool:
        return "error" in self.tables

    @property
    def is_monitoring(self) -> bool:
        return "monitoring" in self.tables


@dataclass(frozen=True)
class Range:
    """A range of a robot profile: ``min``/``max`` (either may be absent), a default and a unit."""

    min: float | None = None
    max: float | None = None
    default: object = None
    unit: str | None = None
    values: tuple[int | float | str, ...] | None = None
    also_accepts: tuple[int | float | str, ...] = ()  # in-band special values outside min/max
    section: str | None = None
    notes: str | None = None

    @property
    def is_range(self) -> bool:
        """Whether it bounds a value at all (a profile key must name such a node)."""
        return self.min is not None or self.max is not None or self.values is not None


_RANGE_KEYS = ("min", "max", "values")


def range_of(node: object) -> Range | None:
    """The :class:`Range` a profile node describes: a mapping with min, max or values; else None."""
    if not isinstance(node, Mapping) or not any(key in node for key in _RANGE_KEYS):
        return None
    values = node.get("values")
    low, high = node.get("min"), node.get("max")
    return Range(
        min=float(low) if isinstance(low, int | float) else None,
        max=float(high) if isinstance(high, int | float) else None,
        default=node.get("default"),
        unit=node.get("unit") if isinstance(node.get("unit"), str) else None,
        values=tuple(values) if isinstance(values, list | tuple) else None,
        also_accepts=tuple(node.get("also_accepts") or ()),
        section=node.get("section") if isinstance(node.get("section"), str) else None,
        notes=node.get("notes") if isinstance(node.get("notes"), str) else None,
    )


@dataclass(frozen=True)
class CartesianForm:
    """robots/<model>.yaml ``cartesian``: the pose vector of the Cartesian commands and the padded
    form the vendor client sends (interop "Cartesian arguments"; ERRATA-P-1)."""

    arity: int
    commands: frozenset[str]
    moves: frozenset[str] = frozenset()
    vendor_arity: int | None = None
    #: Where value i of the pose stands in the vendor form; every other value there must be 0.
    vendor_positions: tuple[int, ...] = ()


@dataclass(frozen=True)
class RobotProfile:
    """robots/<model>.yaml: joint limits, setting ranges and defaults, identity of one model."""

    model: str
    joints: Mapping[str, Range]
    settings: Mapping[str, Range]
    monitoring: Mapping[str, Range]
    #: The keys of ``joints`` in the order of a joint vector (joint n is ``joint_order[n-1]``).
    joint_order: tuple[str, ...] = ()
    #: The model whose rows of commands.yaml and codes.yaml (their ``robots`` lists) this robot serves.
    command_set: str = ""
    cartesian: CartesianForm | None = None
    work_zone: Mapping[str, object] = field(default_factory=lambda: _EMPTY)
    banner: str | None = None  # a regular expression for the [3000] text
    geometry: Mapping[str, object] = field(default_factory=lambda: _EMPTY)
    product_type: str | None = None
    firmware: object = None
    source_file: str = ""
    data: Mapping[str, object] = field(default_factory=lambda: _EMPTY)  # the whole file, as loaded

    @property
    def joint_count(self) -> int:
        """The arity of a joint vector (GetJoints, MoveJoints, the joint-limit commands' ``n``)."""
        return len(self.joint_order)

    @property
    def serves(self) -> str:
        """The model name to look for in a command's or code's ``robots`` list."""
        return self.command_set or self.model

    def runs(self, robots: tuple[str, ...]) -> bool:
        """True when an entry whose ``robots`` list is ``robots`` applies to this robot (an empty list
        means every robot)."""
        return not robots or self.serves in robots

    def banner_model(self) -> str | None:
        """The model name this robot's banner gives (``banner.template``), e.g. ``MCS500``."""
        template = self.node("banner.template")
        if isinstance(template, str):
            match = re.match(r"Connected to\s+(\S+)", template)
            if match is not None:
                return match.group(1)
        return self.product_type

    def node(self, key: str) -> object:
        """The value at a dotted key of the profile file (``settings.move_jump_approach_vel.vel``)."""
        node: object = self.data
        for part in key.split("."):
            if not isinstance(node, Mapping) or part not in node:
                return None
            node = node[part]
        return node

    def lookup(self, key: str) -> Range | None:
        """The range that a dotted ``profile:`` key (``joints.theta1``, ``checkpoint``) names, or None."""
        return range_of(self.node(key))

    def banner_matches(self, text: str) -> bool:
        return self.banner is None or re.fullmatch(self.banner, text) is not None


@dataclass(frozen=True)
class ArgSpec:
    """One argument of a command (``args:`` in commands.yaml)."""

    name: str
    type: str
    unit: str | None = None
    min: float | None = None
    max: float | None = None
    values: tuple[int | float | str, ...] | None = None
    profile: str | None = None  # dotted key of a range in robots/<model>.yaml
    optional: bool = False
    default: object = None
    # Extensions (documented in the header of specs/commands.yaml):
    range_error: int | None = None  # the code for an out-of-range value (None: 1003, Table 1)
    also_accepts: tuple[int | float | str, ...] = ()  # in-band special values outside min/max
    may_accept: tuple[float | None, float | None] | None = (
        None  # beyond the manual's range, never a deviation
    )
    profile_by: Mapping[str, str] | None = None  # value of the `depends_on` argument -> profile key
    depends_on: str | None = None
    pattern: str | None = None
    max_length: int | None = None
    notes: str | None = None

    def resolved_range(self, robot: RobotProfile) -> tuple[float | None, float | None]:
        """(min, max) of the argument: the profile's bound where it has one, else the literal bound.

        The lint rule ``range-agrees-with-profile`` guarantees that the two agree when both exist.
        """
        low, high = self.min, self.max
        if self.profile is not None:
            limits = robot.lookup(self.profile)
            if limits is not None:
                low = limits.min if limits.min is not None else low
                high = limits.max if limits.max is not None else high
        return low, high

    def resolved_values(self, robot: RobotProfile) -> tuple[int | float | str, ...] | None:
        """The allowed values: the literal ``values``, else the profile's, else None (any value)."""
        if self.values is not None:
            return self.values
        if self.profile is not None:
            limits = robot.lookup(self.profile)
            if limits is not None:
                return limits.values
        return None


@dataclass(frozen=True)
class CommandSpec:
    """One entry of commands.yaml."""

    name: str
    id: str
    section: str
    category: str
    execution: str  # queued | instantaneous (§3.1.4)
    chapter_section: str | None = None
    args: tuple[ArgSpec, ...] = ()
    variadic: bool = False
    default: object = None
    persistence: str = "none"
    replies: tuple[int, ...] = ()
    errors: tuple[int, ...] = ()
    requires: tuple[str, ...] = ()
    readback: str | None = None
    robots: tuple[str, ...] = ("mcs500",)
    other_robot_replies: tuple[int, ...] = ()
    errata: tuple[str, ...] = ()
    # Extensions (documented in the header of specs/commands.yaml):
    source: str | None = None  # None: has a manual page; manual-no-page; mecademicpy
    open: bool = False  # the manual does not say how an MCS500 behaves: checks are informational
    open_keys: tuple[str, ...] = ()  # keys whose content the manual does not fully state
    emits: tuple[int, ...] = ()  # messages caused besides the reply (never demanded by command checks)
    replies_by_arg: Mapping[str, Mapping[str, tuple[int, ...]]] = field(
        default_factory=lambda: MappingProxyType({})
    )
    accepts_arity: tuple[int, ...] = ()
    arity_reading: str | None = None
    example: str | None = None
    disruptive: bool = False  # closes or disables the TCP/IP link
    constraints: tuple[str, ...] = ()
    notes: str | None = None

    @property
    def queued(self) -> bool:
        return self.execution == "queued"

    def runs_on(self, model: str) -> bool:
        return model in self.robots


@dataclass(frozen=True)
class ExpectedMessage:
    """A message a step expects: its code and, when given, its payload fields as text."""

    code: int
    payload: tuple[str, ...] | None = None
    port: str | None = None  # control | monitoring; None: either
    optional: bool = False
    notes: str | None = None


@dataclass(frozen=True)
class Expectation:
    """The messages after a step; ``any_order`` when the manual gives no order ("along with")."""

    messages: tuple[ExpectedMessage, ...]
    any_order: bool = False
    notes: str | None = None
    since_step: int | None = None  # the window opens at this earlier step of ``steps`` (1-based)


@dataclass(frozen=True)
class Refusal:
    """A command sent during the step and the error code that refuses it."""

    send: str
    code: int
    notes: str | None = None


@dataclass(frozen=True)
class Step:
    """One step of a sequence: a stimulus and/or a command, then what must follow."""

    stimulus: str | None = None  # a stimulus-port command, e.g. "estop 1"
    send: str | None = None  # a command as sent, e.g. "MoveJoints(0,0,0,0)"
    expect: Expectation | None = None
    status: Mapping[str, int] = field(default_factory=lambda: MappingProxyType({}))  # [2007] fields after
    refused: tuple[Refusal, ...] = ()
    notes: str | None = None
    connection: str | None = None  # "closed": the robot closes the control connection (§3.3.6)
    motion: str | None = None  # "stopped": the robot stands still once the messages are there (§3.3.6)


@dataclass(frozen=True)
class SequenceSpec:
    """One entry of safety.yaml: an error or safety-stop sequence of §3.3."""

    id: str
    section: str
    title: str
    steps: tuple[Step, ...]
    needs: tuple[str, ...] = ()
    setup: tuple[Step, ...] = ()
    recovery: tuple[Step, ...] = ()
    errata: tuple[str, ...] = ()
    notes: str | None = None

    def all_steps(self) -> tuple[Step, ...]:
        return self.setup + self.steps + self.recovery


@dataclass(frozen=True)
class ProtocolRule:
    """A connection, framing or monitoring rule of protocol.yaml."""

    id: str
    section: str
    title: str
    text: str
    kind: str  # must | open
    errata: tuple[str, ...] = ()
    notes: str | None = None


@dataclass(frozen=True)
class ChapterCommand:
    """A command name as the chapter spells it (``name``) and the entry it means (``command``)."""

    name: str
    command: str
    section: str | None = None
    errata: str | None = None


@dataclass(frozen=True)
class ProtocolSpec:
    """protocol.yaml. ``framing``, ``number_format``, ``categories`` and ``status_fields`` stay as data."""

    ports: Mapping[str, object]
    framing: Mapping[str, object]
    number_format: Mapping[str, object]
    rules: tuple[ProtocolRule, ...]
    categories: object = None
    status_fields: object = None
    chapter_commands: tuple[ChapterCommand, ...] | None = None  # None: the key is missing
    version: str | None = None

    @property
    def control_port(self) -> int:
        return int(str(self.ports["control"]))

    @property
    def monitoring_port(self) -> int:
        return int(str(self.ports["monitoring"]))

    @property
    def max_decimals(self) -> int:
        return int(str(self.number_format.get("max_decimals", 9)))

    def rule(self, rule_id: str) -> ProtocolRule:
        for rule in self.rules:
            if rule.id == rule_id:
                return rule
        raise KeyError(rule_id)


@dataclass(frozen=True)
class ErratumSource:
    where: str
    says: str


@dataclass(frozen=True)
class Erratum:
    """One entry of errata.yaml: an inconsistency in the sources and the reading chosen."""

    id: str
    topic: str
    sources: tuple[ErratumSource, ...]
    reading: str
    reason: str
    affects: tuple[str, ...]
    section: str = ""
    kind: str = "must"
    notes: str | None = None


@dataclass(frozen=True)
class Requirement:
    """A requirement id of any spec file, with where it comes from (for coverage and reports)."""

    id: str
    section: str
    title: str
    kind: str  # must | open
    source_file: str


@dataclass(frozen=True)
class SpecSet:
    """Everything in one spec directory, loaded, validated and cross-checked."""

    version: str
    codes: Mapping[int, CodeSpec]
    commands: Mapping[str, CommandSpec]
    sequences: Mapping[str, SequenceSpec]
    protocol: ProtocolSpec
    robot: RobotProfile  # the profile of the robot under test (default: the primary model, MCS500)
    errata: Mapping[str, Erratum]
    requirements: Mapping[str, Requirement]  # every id of every file
    robots: Mapping[str, RobotProfile] = field(default_factory=lambda: MappingProxyType({}))
    specs_dir: Path | None = None
    states: StatesSpec = field(default_factory=lambda: StatesSpec((), (), (), (), (), ()))  # states.yaml

    @property
    def state_model(self) -> StateModel:
        """The state machine of states.yaml over these commands (built once per SpecSet)."""
        cached = self.__dict__.get("_state_model")
        if cached is None:
            cached = StateModel(self.states, self.commands)
            self.__dict__["_state_model"] = cached  # not a field: equality and hashing ignore it
        return cached

    def for_robot(self, robot: RobotProfile) -> SpecSet:
        """The same specs about another robot profile (``--robot``): ``robot`` becomes :attr:`robot`
        and one of :attr:`robots`."""
        robots = dict(self.robots)
        robots[robot.model] = robot
        return replace(self, robot=robot, robots=MappingProxyType(robots))

    def command(self, name: str) -> CommandSpec:
        """The command ``name`` (a leading silent-prefix dash and arguments are ignored)."""
        return self.commands[command_name_of(name)]

    def code(self, code: int) -> CodeSpec:
        return self.codes[code]


_COMMAND_NAME = re.compile(r"-?\s*([A-Za-z_][A-Za-z0-9_]*)")


def command_name_of(text: str) -> str:
    """The command name in a command as sent: ``-MoveJoints(0,0,0,0)`` -> ``MoveJoints``."""
    match = _COMMAND_NAME.match(text.strip())
    return match.group(1) if match else text.strip()
