"""What the emulator takes from the spec files: data, never behaviour (architecture.md).

The emulator reads argument counts and ranges, reply codes, defaults, persistence classes, execution
(queued or not), preconditions (``requires``), code texts and the robot profile from
``conformance.spec.load_specs()``; every rule about *what happens* is written in this package. The specs
are the single source of those facts: the emulator keeps no copy of commands.yaml, so a spec directory
that does not load stops it (:class:`SpecsNotLoaded`) instead of serving built-in lists that could drift
from the suite's. The spec model is read through attribute access only (``_attr``); the few defaults
below cover optional keys of the robot profile and protocol.yaml, each citing the manual.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path

from conformance.emulator._kinematics import JointLimits, JointVector, ScaraGeometry
from conformance.spec import SpecError, load_specs

#: Used when specs/protocol.yaml gives no framing.max_command_length (Table 1, 3003: not stated).
DEFAULT_MAX_COMMAND_LENGTH = 4096
#: Motion-queue capacity when the robot profile gives none (CY Table 14 FifoSpace: 13,000 commands).
DEFAULT_QUEUE_CAPACITY = 13000

#: Factory joint limits (facts §7, BT › Joint positions): θ1 ±140°, θ2 ±145°, d3 −102…0 mm, θ4 ±3600°.
DEFAULT_JOINT_LIMITS = JointLimits((-140.0, -145.0, -102.0, -3600.0), (140.0, 145.0, 0.0, 3600.0))

#: Default periodic set of the monitoring port (§3.1.2, Table 3 prd without opt; errata I-22 resolved
#: in favour of Table 3, unless specs/protocol.yaml MON-DEFAULT-PERIODIC says otherwise).
DEFAULT_PERIODIC_CODES: tuple[int, ...] = (2026, 2027, 2228, 2229)

#: Codes SetRealTimeMonitoring accepts (RC › SetRealTimeMonitoring, p. 209) with their names.
REALTIME_CODES: dict[int, str] = {
    2200: "TargetJointPos",
    2201: "TargetCartPos",
    2202: "TargetJointVel",
    2203: "TargetJointTorq",
    2204: "TargetCartVel",
    2210: "JointPos",
    2211: "CartPos",
    2212: "JointVel",
    2213: "JointTorq",
    2214: "CartVel",
    2218: "Conf",
    2219: "ConfTurn",
    2343: "VacuumPressure",
    2250: "Temperature",  # online chapter only (facts §8.2 S-2); the vendor client's GetRtTemperature
    2251: "I2t",
}


@dataclass(frozen=True)
class ArgumentRule:
    """One argument of a command (commands.yaml ``args``)."""

    name: str
    type: str = "float"
    min: float | None = None
    max: float | None = None
    values: tuple[object, ...] | None = None
    optional: bool = False
    #: Code for a value out of range or not allowed (commands.yaml ``range_error``; default 1003).
    range_error: int = 1003
    #: In-band special values outside min/max (``also_accepts``, e.g. 0 = cancel, ``All``).
    also_accepts: tuple[object, ...] = ()
    #: A range a robot may accept beyond the manual's (``may_accept``, e.g. checkpoints 8001–8191).
    may_accept: tuple[float | None, float | None] | None = None
    pattern: str | None = None
    max_length: int | None = None

    @property
    def joint_limited(self) -> bool:
        """The range is a joint limit: checked when the command executes (1007), not on receipt."""
        return self.range_error == 1007


@dataclass(frozen=True)
class CommandRule:
    """One entry of commands.yaml, reduced to what the emulator needs."""

    name: str
    category: str = "control"
    execution: str = "instantaneous"
    args: tuple[ArgumentRule, ...] | None = None
    variadic: bool = False
    default: tuple[object, ...] | None = None
    persistence: str = "none"
    replies: tuple[int, ...] = ()
    errors: tuple[int, ...] = ()
    requires: frozenset[str] = frozenset()
    readback: str | None = None
    robots: tuple[str, ...] = ("mcs500",)
    other_robot_replies: tuple[int, ...] = ()
    #: Messages the command causes besides its reply (commands.yaml ``emits``, e.g. a Table 3 chg code).
    emits: tuple[int, ...] = ()

    @property
    def queued(self) -> bool:
        return self.execution == "queued"

    @property
    def meca500_only(self) -> bool:
        return "mcs500" not in self.robots and "meca500" in self.robots


@dataclass(frozen=True)
class SettingRange:
    minimum: float | None
    maximum: float | None
    default: float | None


@dataclass
class Catalog:
    """Spec data as plain values (built by :func:`build_catalog` from a loaded ``SpecSet``)."""

    commands: dict[str, CommandRule] = field(default_factory=dict)
    code_texts: dict[int, str] = field(default_factory=dict)
    code_fields: dict[int, tuple[str, ...]] = field(default_factory=dict)
    joint_limits: JointLimits = DEFAULT_JOINT_LIMITS
    settings: dict[str, SettingRange] = field(default_factory=dict)
    geometry: ScaraGeometry = field(default_factory=ScaraGeometry)
    monitoring_interval: SettingRange = field(default_factory=lambda: SettingRange(0.001, 1.0, 0.015))
    max_command_length: int = DEFAULT_MAX_COMMAND_LENGTH
    #: Motion-queue capacity (robot profile ``queue.capacity``; CY Table 14 FifoSpace; Table 1 [1000]).
    queue_capacity: int = DEFAULT_QUEUE_CAPACITY
    program_capacity: int = DEFAULT_QUEUE_CAPACITY  # commands in one offline program (Table 1 [1029])
    periodic_codes: tuple[int, ...] = DEFAULT_PERIODIC_CODES
    product_type: str = "MCS500"
    _folded: dict[str, str] = field(default_factory=dict)

    def lookup(self, name: str) -> CommandRule | None:
        """The rule for a command name; exact spelling first, then case-insensitively (errata I-48)."""
        rule = self.commands.get(name)
        if rule is not None:
            return rule
        if not self._folded:
            self._folded = {key.lower(): key for key in self.commands}
        canonical = self._folded.get(name.lower())
        return self.commands.get(canonical) if canonical is not None else None

    def readback_of(self, getter: str) -> CommandRule | None:
        """The setter whose ``readback`` is ``getter``."""
        for rule in self.commands.values():
            if rule.readback is not None and rule.readback.lower() == getter.lower():
                return rule
        return None


def _attr(obj: object, name: str, default: object = None) -> object:
    if isinstance(obj, Mapping):
        return obj.get(name, default)
    return getattr(obj, name, default)


def _float(value: object) -> float | None:
    if isinstance(value, bool):
        return float(value)
    if isinstance(value, int | float):
        return float(value)
    if isinstance(value, str):
        try:
            return float(value)
        except ValueError:
            return None
    return None


def _tuple(value: object) -> tuple[object, ...]:
    if value is None:
        return ()
    if isinstance(value, str | bytes):
        return (value,)
    if isinstance(value, Iterable):
        return tuple(value)
    return (value,)


def _ints(value: object) -> tuple[int, ...]:
    return tuple(int(v) for v in _tuple(value) if isinstance(v, int | str) and str(v).lstrip("-").isdigit())


def _profile_node(robot: object, path: str) -> object:
    lookup = getattr(robot, "lookup", None)
    if callable(lookup):
        try:
            found: object = lookup(path)
        except Exception:
            found = None
        if found is not None:
            return found
    node: object = robot
    for part in path.split("."):
        node = _attr(node, part)
        if node is None:
            return None
    return node


def _argument(arg: object, robot: object) -> ArgumentRule:
    name = str(_attr(arg, "name", "value"))
    kind = str(_attr(arg, "type", "float"))
    low, high = _float(_attr(arg, "min")), _float(_attr(arg, "max"))
    values = _attr(arg, "values")
    also = list(_tuple(_attr(arg, "also_accepts")))
    profile = _attr(arg, "profile")
    if isinstance(profile, str) and profile:
        node = _profile_node(robot, profile)
        if node is not None:
            p_low, p_high = _float(_attr(node, "min")), _float(_attr(node, "max"))
            low = p_low if p_low is not None else low
            high = p_high if p_high is not None else high
            if values is None:
                values = _attr(node, "values")
            also.extend(_tuple(_attr(node, "also_accepts")))
    may = _attr(arg, "may_accept")
    may_accept: tuple[float | None, float | None] | None = None
    if isinstance(may, tuple | list) and len(may) == 2:
        may_accept = (_float(may[0]), _float(may[1]))
    elif may is not None:
        may_accept = (_float(_attr(may, "min")), _float(_attr(may, "max")))
    range_error = _attr(arg, "range_error")
    max_length = _attr(arg, "max_length")
    pattern = _attr(arg, "pattern")
    return ArgumentRule(
        name=name,
        type=kind,
        min=low,
        max=high,
        values=_tuple(values) if values is not None else None,
        optional=bool(_attr(arg, "optional", False)),
        range_error=int(range_error) if isinstance(range_error, int) else 1003,
        also_accepts=tuple(also),
        may_accept=may_accept,
        pattern=pattern if isinstance(pattern, str) else None,
        max_length=max_length if isinstance(max_length, int) else None,
    )


def _default_values(value: object) -> tuple[object, ...] | None:
    if value is None:
        return None
    if isinstance(value, Mapping):
        return tuple(value.values())
    return _tuple(value)


def _command_rule(entry: object, robot: object) -> CommandRule:
    args_raw = _attr(entry, "args")
    args = tuple(_argument(a, robot) for a in _tuple(args_raw)) if args_raw is not None else None
    default = _default_values(_attr(entry, "default"))
    readback = _attr(entry, "readback")
    return CommandRule(
        name=str(_attr(entry, "name")),
        category=str(_attr(entry, "category", "control")),
        execution=str(_attr(entry, "execution", "instantaneous")),
        args=args,
        variadic=bool(_attr(entry, "variadic", False)),
        default=default,
        persistence=str(_attr(entry, "persistence", "none") or "none"),
        replies=_ints(_attr(entry, "replies")),
        errors=_ints(_attr(entry, "errors")),
        requires=frozenset(str(r) for r in _tuple(_attr(entry, "requires"))),
        readback=str(readback) if readback else None,
        robots=tuple(str(r).lower() for r in _tuple(_attr(entry, "robots"))) or ("mcs500",),
        other_robot_replies=_ints(_attr(entry, "other_robot_replies")),
        emits=_ints(_attr(entry, "emits")),
    )


def _joint_limits(robot: object) -> JointLimits:
    joints = _attr(robot, "joints")
    if joints is None:
        return DEFAULT_JOINT_LIMITS
    lower = list(DEFAULT_JOINT_LIMITS.lower)
    upper = list(DEFAULT_JOINT_LIMITS.upper)
    for index, key in enumerate(("theta1", "theta2", "d3", "theta4")):
        node = _attr(joints, key)
        low, high = _float(_attr(node, "min")), _float(_attr(node, "max"))
        if low is not None:
            lower[index] = low
        if high is not None:
            upper[index] = high
    as_vector: tuple[JointVector, JointVector] = (
        (lower[0], lower[1], lower[2], lower[3]),
        (upper[0], upper[1], upper[2], upper[3]),
    )
    return JointLimits(*as_vector)


def _settings(robot: object) -> dict[str, SettingRange]:
    result: dict[str, SettingRange] = {}
    settings = _attr(robot, "settings")
    if isinstance(settings, Mapping):
        for key, node in settings.items():
            result[str(key)] = SettingRange(
                _float(_attr(node, "min")), _float(_attr(node, "max")), _float(_attr(node, "default"))
            )
    return result


def _geometry(robot: object) -> ScaraGeometry:
    node = _attr(robot, "geometry")
    base = ScaraGeometry()
    if node is None:
        return base
    link1 = _float(_attr(node, "link1_mm"))
    link2 = _float(_attr(node, "link2_mm"))
    z0 = _float(_attr(node, "flange_z_at_d3_zero_mm"))
    if z0 is None:
        z0 = _float(_attr(node, "flange_z_at_zero_mm"))
    return ScaraGeometry(
        link1 if link1 is not None else base.link1_mm,
        link2 if link2 is not None else base.link2_mm,
        z0 if z0 is not None else base.flange_z_at_zero_mm,
    )


def _periodic_codes(protocol: object) -> tuple[int, ...]:
    """MON-DEFAULT-PERIODIC in protocol.yaml, if it lists codes (in a ``codes`` key or its text)."""
    for rule in _tuple(_attr(protocol, "rules")):
        if _attr(rule, "id") != "MON-DEFAULT-PERIODIC":
            continue
        codes = list(_ints(_attr(rule, "codes")))
        text = str(_attr(rule, "text", ""))
        codes.extend(int(word) for word in _words(text) if word in {"2026", "2027", "2228", "2229"})
        # Table 3's reading (errata I-22): 2228/2229 stay in the set (MON-DEFAULT-PERIODIC-FRAMES).
        return tuple(dict.fromkeys(c for c in (*codes, *DEFAULT_PERIODIC_CODES) if c != 2230))
    return DEFAULT_PERIODIC_CODES


def _words(text: str) -> list[str]:
    word = ""
    words: list[str] = []
    for char in text:
        if char.isdigit():
            word += char
            continue
        if word:
            words.append(word)
        word = ""
    if word:
        words.append(word)
    return words


def _queue_capacity(robot: object, section: str = "queue", key: str = "capacity") -> int:
    data = _attr(robot, "data")
    queue = data.get(section) if isinstance(data, Mapping) else None
    capacity = queue.get(key) if isinstance(queue, Mapping) else None
    return int(capacity) if isinstance(capacity, int | float) and capacity > 0 else DEFAULT_QUEUE_CAPACITY


def build_catalog(specs: object) -> Catalog:
    """Reduce a loaded ``SpecSet`` to a :class:`Catalog`."""
    robot = _attr(specs, "robot")
    catalog = Catalog()
    if robot is not None:
        catalog.joint_limits = _joint_limits(robot)
        catalog.settings = _settings(robot)
        catalog.geometry = _geometry(robot)
        product = _attr(robot, "product_type")
        if isinstance(product, str) and product:
            catalog.product_type = product
        catalog.queue_capacity = _queue_capacity(robot)
        catalog.program_capacity = _queue_capacity(robot, "offline_programs", "max_commands")
        monitoring = _attr(robot, "monitoring")
        interval = _attr(monitoring, "interval") if monitoring is not None else None
        if interval is not None:
            catalog.monitoring_interval = SettingRange(
                _float(_attr(interval, "min")) or 0.001,
                _float(_attr(interval, "max")) or 1.0,
                _float(_attr(interval, "default")) or 0.015,
            )
    commands = _attr(specs, "commands")
    if isinstance(commands, Mapping):
        entries: Iterable[object] = commands.values()
    else:
        entries = _tuple(commands)
    for entry in entries:
        rule = _command_rule(entry, robot)
        catalog.commands[rule.name] = rule
    codes = _attr(specs, "codes")
    code_entries = codes.values() if isinstance(codes, Mapping) else _tuple(codes)
    for code_entry in code_entries:
        code = _attr(code_entry, "code")
        if not isinstance(code, int):
            continue
        payload = _attr(code_entry, "payload")
        text = _attr(payload, "text") if payload is not None else None
        if isinstance(text, str) and text:
            catalog.code_texts[code] = text
        fields = _attr(payload, "fields") if payload is not None else None
        if fields:
            catalog.code_fields[code] = tuple(str(f) for f in _tuple(fields))
    protocol = _attr(specs, "protocol")
    if protocol is not None:
        framing = _attr(protocol, "framing")
        length = _attr(framing, "max_command_length") if framing is not None else None
        if isinstance(length, int) and length > 0:
            catalog.max_command_length = length
        catalog.periodic_codes = _periodic_codes(protocol)
    return catalog


class SpecsNotLoaded(Exception):
    """The spec directory does not load; the emulator has no built-in copy of it to fall back on.

    ``str()`` is the one line the CLI prints after ``meca-conformance: error: ``:
    ``the specs do not load: <file>: <entry>: <rule>: <message>`` (the first problem found).
    """

    def __init__(self, detail: str, problems: tuple[object, ...] = ()) -> None:
        self.detail = detail
        self.problems = problems
        super().__init__(f"the specs do not load: {detail}")


def load_catalog(specs_dir: Path | None) -> Catalog:
    """Load the specs through ``conformance.spec``; raise :class:`SpecsNotLoaded` when they do not load."""
    try:
        specs = load_specs(specs_dir)
    except SpecError as error:
        raise SpecsNotLoaded(str(error), error.problems) from error
    except OSError as error:  # e.g. an unreadable file: no Problem to name, so name the path
        where = error.filename if error.filename is not None else specs_dir
        raise SpecsNotLoaded(f"{where}: -: file-missing: {error.strerror or error}") from error
    return build_catalog(specs)
