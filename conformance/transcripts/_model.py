"""The transcript format (docs/transcripts.md): a model, its JSON Schema and a loader with lint rules.

Pure: no sockets, no engine. A transcript is loaded from YAML (safe loader), validated against
``transcript.schema.json``, then cross-checked (connection names, requirement ids and codes the specs
know, payload field names) so a typo is a lint line, not a case that silently passes.
"""

from __future__ import annotations

import json
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from functools import cache
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING, Any

import yaml

if TYPE_CHECKING:
    from conformance.spec import SpecSet

FORMAT_VERSION = 1
#: The ports a connection may be made to (§3.1.1 control 10000, §3.1.2 monitoring 10001).
PORTS = ("control", "monitor")
#: Terminators a command may end with (§3.1.3: NUL; a line feed is read as one too).
TERMINATORS = ("\x00", "\n", "\r\n", "")


class TranscriptError(Exception):
    """A transcript that does not load or breaks a lint rule; ``problems`` lists every one."""

    def __init__(self, path: str, problems: Sequence[str]) -> None:
        super().__init__(f"{path}: " + "; ".join(problems))
        self.path = path
        self.problems = tuple(problems)


@dataclass(frozen=True)
class FieldMatch:
    """One payload field: ``exact`` text, a ``number`` within ``tolerance``, a ``regex``, or ``any``."""

    kind: str  # exact | number | regex | any
    text: str = ""
    number: float = 0.0
    tolerance: float = 0.0

    def describe(self) -> str:
        if self.kind == "any":
            return "*"
        if self.kind == "number":
            return f"{self.number:g}±{self.tolerance:g}" if self.tolerance else f"{self.number:g}"
        if self.kind == "regex":
            return f"/{self.text}/"
        return self.text


@dataclass(frozen=True)
class MessageMatch:
    """What one expected message must be: its code and, optionally, its payload."""

    code: int
    payload: tuple[FieldMatch, ...] | None = None  # every field, by position
    fields: tuple[tuple[int, str, FieldMatch], ...] = ()  # (position, name, matcher): only these
    text: str | None = None  # the whole body, exactly
    regex: str | None = None  # the whole body matches (re.fullmatch)
    optional: bool = False  # the manual leaves its presence open: never missing
    requirement: str | None = None

    def describe(self) -> str:
        if self.payload is not None:
            body = ",".join(f.describe() for f in self.payload)
        elif self.fields:
            body = ",".join(f"{name}={m.describe()}" for _pos, name, m in self.fields)
        elif self.text is not None:
            body = self.text
        elif self.regex is not None:
            body = f"/{self.regex}/"
        else:
            body = "…"
        shown = f"[{self.code:04d}][{body}]"
        return f"{shown} (optional)" if self.optional else shown


@dataclass(frozen=True)
class AnyOrder:
    """Messages that must all come, in any order among themselves (the manual's "along with")."""

    members: tuple[MessageMatch, ...]

    def describe(self) -> str:
        return "any order {" + ", ".join(m.describe() for m in self.members) + "}"


Item = MessageMatch | AnyOrder


@dataclass(frozen=True)
class Connect:
    name: str
    port: str
    at: float | None = None


@dataclass(frozen=True)
class Close:
    name: str
    at: float | None = None


@dataclass(frozen=True)
class Send:
    on: str
    data: bytes  # exactly what goes on the wire, terminator included
    at: float | None = None

    def text(self) -> str:
        return self.data.decode("latin-1").rstrip("\x00\r\n")


@dataclass(frozen=True)
class Stimulus:
    command: str
    at: float | None = None


@dataclass(frozen=True)
class Expect:
    """Messages that must follow on ``on`` (in order, others interleaved unless ``nothing_else``)."""

    on: str
    items: tuple[Item, ...] = ()
    nothing_else: bool = False  # proven by a SyncCmdQueue barrier (control connections only)
    closed: bool = False  # then the endpoint closes the connection
    within: float | None = None
    requirement: str | None = None
    at: float | None = None

    def describe(self) -> str:
        parts = [item.describe() for item in self.items]
        if self.nothing_else:
            parts.append("nothing else")
        if self.closed:
            parts.append("then the connection closed by the endpoint")
        return ", ".join(parts) if parts else "nothing"


@dataclass(frozen=True)
class Wait:
    """An event with a deadline (never a sleep): a message matching ``match`` on ``on``."""

    on: str
    match: MessageMatch
    within: float
    requirement: str | None = None
    at: float | None = None


Step = Connect | Close | Send | Stimulus | Expect | Wait


@dataclass(frozen=True)
class Transcript:
    id: str
    title: str
    requirements: tuple[str, ...]
    section: str
    steps: tuple[Step, ...]
    recovery: tuple[Step, ...] = ()
    robot: str = "mcs500"
    firmware: str = ""
    needs: frozenset[str] = field(default_factory=frozenset)
    description: str = ""
    path: str = ""

    @property
    def stimulated(self) -> bool:
        return any(isinstance(step, Stimulus) for step in (*self.steps, *self.recovery))

    @property
    def case_needs(self) -> frozenset[str]:
        """What the run must offer: the declared needs, and a stimulus port when a step uses one."""
        return self.needs | ({"stimulus"} if self.stimulated else set())

    def sent_commands(self) -> tuple[str, ...]:
        return tuple(step.text() for step in self.steps if isinstance(step, Send))


@cache
def transcript_schema() -> dict[str, Any]:
    text = resources.files("conformance.transcripts").joinpath("transcript.schema.json").read_text("utf-8")
    schema: dict[str, Any] = json.loads(text)
    return schema


def _schema_problems(document: object) -> list[str]:
    import jsonschema

    validator = jsonschema.Draft202012Validator(transcript_schema())
    problems = []
    for error in sorted(validator.iter_errors(document), key=lambda e: list(e.absolute_path)):
        where = "/".join(str(p) for p in error.absolute_path) or "(top)"
        # oneOf failures are long: name the step and the first thing its best branch rejects.
        best = error
        if error.context:
            best = min(error.context, key=lambda e: (len(e.absolute_path) * -1, str(e.message)))
        problems.append(f"schema: {where}: {best.message}")
    return problems


class _Builder:
    """Turns a schema-valid document into the model, collecting lint problems on the way."""

    def __init__(self, specs: SpecSet | None) -> None:
        self.specs = specs
        self.problems: list[str] = []

    def requirement(self, where: str, requirement: object) -> str | None:
        if requirement is None:
            return None
        text = str(requirement)
        if self.specs is not None and text not in self.specs.requirements:
            self.problems.append(f"{where}: requirement {text!r} is not in specs/")
        return text

    def field_match(self, value: object) -> FieldMatch:
        if value is None:
            return FieldMatch("any")
        if isinstance(value, Mapping):
            if "number" in value:
                return FieldMatch(
                    "number", number=float(value["number"]), tolerance=float(value.get("tolerance", 0))
                )
            pattern = str(value["regex"])
            self._check_regex("payload", pattern)
            return FieldMatch("regex", text=pattern)
        return FieldMatch("exact", text=str(value))

    def _check_regex(self, where: str, pattern: str) -> None:
        try:
            re.compile(pattern)
        except re.error as error:
            self.problems.append(f"{where}: not a regular expression {pattern!r}: {error}")

    def message(self, where: str, raw: Mapping[str, Any]) -> MessageMatch:
        code = int(raw["code"])
        spec = self.specs.codes.get(code) if self.specs is not None else None
        if self.specs is not None and spec is None:
            self.problems.append(f"{where}: code [{code}] is not in specs/codes.yaml")
        kinds = [key for key in ("payload", "fields", "text", "regex") if key in raw]
        if len(kinds) > 1:
            self.problems.append(f"{where}: give one of payload, fields, text, regex (not {kinds})")
        payload = None if "payload" not in raw else tuple(self.field_match(v) for v in raw["payload"])
        named: list[tuple[int, str, FieldMatch]] = []
        if "fields" in raw:
            names: Sequence[str] = (
                tuple(spec.payload.fields) if spec is not None and spec.payload.fields else ()
            )
            if self.specs is not None and not names:
                self.problems.append(f"{where}: [{code}] has no named payload fields in specs/codes.yaml")
            for name, value in raw["fields"].items():
                if names and name not in names:
                    self.problems.append(f"{where}: [{code}] has no field {name!r} (fields: {list(names)})")
                    continue
                position = list(names).index(name) if names else -1
                named.append((position, str(name), self.field_match(value)))
        if "regex" in raw:
            self._check_regex(where, str(raw["regex"]))
        return MessageMatch(
            code=code,
            payload=payload,
            fields=tuple(named),
            text=None if "text" not in raw else str(raw["text"]),
            regex=None if "regex" not in raw else str(raw["regex"]),
            optional=bool(raw.get("optional", False)),
            requirement=self.requirement(where, raw.get("requirement")),
        )

    def steps(self, where: str, raws: Sequence[Mapping[str, Any]], ports: dict[str, str]) -> tuple[Step, ...]:
        built: list[Step] = []
        open_names: set[str] = set()
        for index, raw in enumerate(raws):
            here = f"{where}[{index}]"
            at = raw.get("at")
            at_s = None if at is None else float(at)
            if "connect" in raw:
                name = str(raw["connect"])
                port = str(raw.get("port") or (name if name in PORTS else ""))
                if not port:
                    self.problems.append(f"{here}: connection {name!r} needs a port (control or monitor)")
                    port = "control"
                if ports.get(name, port) != port:
                    self.problems.append(f"{here}: connection {name!r} was a {ports[name]} connection")
                ports[name] = port
                open_names.add(name)
                built.append(Connect(name, port, at_s))
                continue
            if "close" in raw:
                name = str(raw["close"])
                self._known(here, name, ports)
                open_names.discard(name)
                built.append(Close(name, at_s))
                continue
            if "stimulus" in raw:
                built.append(Stimulus(str(raw["stimulus"]), at_s))
                continue
            if "send" in raw or "raw" in raw:
                on = str(raw.get("conn", "control"))
                self._known(here, on, ports)
                if ports.get(on) == "monitor":
                    pass  # whether the monitoring port reads anything is left open (errata X-7): allowed
                if "raw" in raw:
                    data = str(raw["raw"]).encode("latin-1", errors="replace")
                    if "terminator" in raw:
                        self.problems.append(f"{here}: raw already holds its terminator")
                else:
                    data = (str(raw["send"]) + str(raw.get("terminator", "\x00"))).encode(
                        "latin-1", "replace"
                    )
                built.append(Send(on, data, at_s))
                continue
            if "wait" in raw:
                body = raw["wait"]
                on = str(body.get("conn", "control"))
                self._known(here, on, ports)
                built.append(
                    Wait(
                        on,
                        self.message(f"{here}/wait/for", body["for"]),
                        float(body["within"]),
                        self.requirement(here, body.get("requirement")),
                        at_s,
                    )
                )
                continue
            body = raw["expect"]
            on = str(body.get("conn", "control"))
            self._known(here, on, ports)
            items: list[Item] = []
            for position, item in enumerate(body.get("messages", [])):
                if "any_order" in item:
                    members = tuple(
                        self.message(f"{here}/messages[{position}]/any_order[{k}]", member)
                        for k, member in enumerate(item["any_order"])
                    )
                    items.append(AnyOrder(members))
                else:
                    items.append(self.message(f"{here}/messages[{position}]", item))
            nothing_else = bool(body.get("nothing_else", False))
            if nothing_else and ports.get(on) == "monitor":
                # The barrier is SyncCmdQueue on the control port; the monitoring port sends periodic data.
                self.problems.append(f"{here}: nothing_else needs a control connection, {on!r} is a monitor")
            if not items and not body.get("closed", False) and not nothing_else:
                self.problems.append(f"{here}: an expect needs messages, nothing_else or closed")
            built.append(
                Expect(
                    on,
                    tuple(items),
                    nothing_else,
                    bool(body.get("closed", False)),
                    None if body.get("within") is None else float(body["within"]),
                    self.requirement(here, body.get("requirement")),
                    at_s,
                )
            )
        return tuple(built)

    def _known(self, where: str, name: str, ports: Mapping[str, str]) -> None:
        if name not in ports:
            self.problems.append(f"{where}: connection {name!r} is used before any connect step opens it")


def build_transcript(document: object, *, specs: SpecSet | None = None, path: str = "") -> Transcript:
    """The transcript of a parsed YAML document; :class:`TranscriptError` lists every problem."""
    where = path or "<transcript>"
    problems = _schema_problems(document)
    if problems or not isinstance(document, Mapping):
        raise TranscriptError(where, problems or ["not a mapping"])
    builder = _Builder(specs)
    requirements = tuple(str(r) for r in document["requirements"])
    for requirement in requirements:
        builder.requirement("requirements", requirement)
    ports: dict[str, str] = {}
    steps = builder.steps("steps", document["steps"], ports)
    recovery = builder.steps("recovery", document.get("recovery", []), dict(ports))
    if builder.problems:
        raise TranscriptError(where, builder.problems)
    return Transcript(
        id=str(document["id"]),
        title=str(document["title"]),
        requirements=requirements,
        section=str(document["section"]),
        steps=steps,
        recovery=recovery,
        robot=str(document.get("robot", "mcs500")),
        firmware=str(document.get("firmware", "")),
        needs=frozenset(str(n) for n in document.get("needs", [])),
        description=str(document.get("description", "")),
        path=path,
    )


def load_transcript(path: Path, *, specs: SpecSet | None = None) -> Transcript:
    """Read, validate and cross-check one transcript file."""
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as error:
        raise TranscriptError(str(path), [f"cannot read: {error.strerror or error}"]) from None
    try:
        document = yaml.safe_load(text)
    except yaml.YAMLError as error:
        raise TranscriptError(str(path), [f"not YAML: {str(error).splitlines()[0]}"]) from None
    return build_transcript(document, specs=specs, path=str(path))


def load_transcripts(paths: Sequence[Path], *, specs: SpecSet | None = None) -> list[Transcript]:
    """Every transcript of ``paths`` (files, or directories of ``*.yaml``); ids must be unique."""
    files: list[Path] = []
    for path in paths:
        files += sorted(path.glob("*.yaml")) if path.is_dir() else [path]
    loaded = [load_transcript(file, specs=specs) for file in files]
    seen: dict[str, str] = {}
    for transcript in loaded:
        if transcript.id in seen:
            raise TranscriptError(
                transcript.path, [f"id {transcript.id!r} is also the id of {seen[transcript.id]}"]
            )
        seen[transcript.id] = transcript.path
    return loaded


def dump_transcript(document: Mapping[str, Any]) -> str:
    """YAML text of a transcript document (bytes that are not printable are escaped by the dumper)."""
    return yaml.safe_dump(dict(document), sort_keys=False, allow_unicode=False, width=110)
