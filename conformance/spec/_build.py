"""Turning schema-valid YAML data into the model of ``_model``.

Only called on data that passed its JSON Schema, so types are trusted here; what the schema cannot say
(defaults, derived ports) is decided here, next to the key it concerns.
"""

from __future__ import annotations

from collections.abc import Mapping
from types import MappingProxyType
from typing import Any

from conformance.spec._model import (
    ArgSpec,
    CartesianForm,
    ChapterCommand,
    CodeSpec,
    CommandSpec,
    Erratum,
    ErratumSource,
    Expectation,
    ExpectedMessage,
    PayloadModel,
    ProtocolRule,
    ProtocolSpec,
    Range,
    Reading,
    Refusal,
    RobotProfile,
    SequenceSpec,
    Step,
    range_of,
)


def _strings(value: Any) -> tuple[str, ...]:
    return tuple(str(item) for item in value or ())


def _ints(value: Any) -> tuple[int, ...]:
    return tuple(int(item) for item in value or ())


def _number(value: Any) -> float | None:
    return None if value is None else float(value)


def build_payload(data: Mapping[str, Any]) -> PayloadModel:
    values = {str(name): _ints(allowed) for name, allowed in (data.get("values") or {}).items()}
    return PayloadModel(
        fields=_strings(data.get("fields")),
        types=_strings(data.get("types")),
        repeat=bool(data.get("repeat", False)),
        min_count=int(data.get("min_count", 0)),
        text=data.get("text"),
        values=MappingProxyType(values),
    )


def _default_ports(tables: tuple[str, ...]) -> tuple[str, ...]:
    # Table 1 and Table 2 codes are sent on the control port, Table 3 codes on the monitoring port
    # (§3.2.1, §3.2.2, §3.2.3); a code only on a command page is a control-port reply.
    ports = []
    if "error" in tables or "response" in tables or not tables:
        ports.append("control")
    if "monitoring" in tables:
        ports.append("monitoring")
    return tuple(ports)


def build_code(data: Mapping[str, Any]) -> CodeSpec:
    tables = _strings(data["tables"])
    readings = tuple(
        Reading(
            source=str(reading["source"]),
            payload=build_payload(reading["payload"]) if "payload" in reading else None,
            code=reading.get("code"),
            commands=_strings(reading.get("commands")),
            errata=reading.get("errata"),
            accepted=bool(reading.get("accepted", False)),
            ports=_strings(reading.get("ports")),
            robots=_strings(reading.get("robots")),
            tables=_strings(reading.get("tables")),
            notes=reading.get("notes"),
        )
        for reading in data.get("readings") or ()
    )
    return CodeSpec(
        code=int(data["code"]),
        id=str(data["id"]),
        section=str(data["section"]),
        tables=tables,
        title=str(data["title"]),
        payload=build_payload(data["payload"]),
        commands=_strings(data.get("commands")),
        ports=_strings(data["ports"]) if "ports" in data else _default_ports(tables),
        chg=data.get("chg"),
        opt=data.get("opt"),
        prd=data.get("prd"),
        error_mode=str(data.get("error_mode", "not-stated")),
        robots=_strings(data["robots"]) if "robots" in data else ("mcs500",),
        readings=readings,
        errata=_strings(data.get("errata")),
        notes=data.get("notes"),
    )


def build_arg(data: Mapping[str, Any]) -> ArgSpec:
    values = data.get("values")
    may_accept = data.get("may_accept")
    profile_by = data.get("profile_by")
    return ArgSpec(
        name=str(data["name"]),
        type=str(data["type"]),
        unit=data.get("unit"),
        min=_number(data.get("min")),
        max=_number(data.get("max")),
        values=tuple(values) if values is not None else None,
        profile=data.get("profile"),
        optional=bool(data.get("optional", False)),
        default=data.get("default"),
        range_error=data.get("range_error"),
        also_accepts=tuple(data.get("also_accepts") or ()),
        may_accept=(_number(may_accept.get("min")), _number(may_accept.get("max"))) if may_accept else None,
        profile_by=MappingProxyType({str(k): str(v) for k, v in profile_by["keys"].items()})
        if profile_by
        else None,
        depends_on=data.get("depends_on") or (str(profile_by["arg"]) if profile_by else None),
        pattern=data.get("pattern"),
        max_length=data.get("max_length"),
        notes=data.get("notes"),
    )


def build_command(data: Mapping[str, Any]) -> CommandSpec:
    return CommandSpec(
        name=str(data["name"]),
        id=str(data["id"]),
        section=str(data["section"]),
        category=str(data["category"]),
        execution=str(data["execution"]),
        chapter_section=data.get("chapter_section"),
        args=tuple(build_arg(arg) for arg in data.get("args") or ()),
        variadic=bool(data.get("variadic", False)),
        default=data.get("default"),
        persistence=str(data.get("persistence", "none")),
        replies=_ints(data.get("replies")),
        errors=_ints(data.get("errors")),
        requires=_strings(data.get("requires")),
        readback=data.get("readback"),
        robots=_strings(data["robots"]),
        other_robot_replies=_ints(data.get("other_robot_replies")),
        errata=_strings(data.get("errata")),
        source=data.get("source"),
        open=bool(data.get("open", False)),
        open_keys=_strings(data.get("open_keys")),
        emits=_ints(data.get("emits")),
        replies_by_arg=MappingProxyType(
            {
                str(arg): MappingProxyType({str(value): _ints(codes) for value, codes in by_value.items()})
                for arg, by_value in (data.get("replies_by_arg") or {}).items()
            }
        ),
        accepts_arity=_ints(data.get("accepts_arity")),
        arity_reading=data.get("arity_reading"),
        example=data.get("example"),
        disruptive=bool(data.get("disruptive", False)),
        constraints=_constraints(data.get("constraints")),
        notes=data.get("notes"),
    )


def _constraints(value: Any) -> tuple[str, ...]:
    if value is None:
        return ()
    return (str(value),) if isinstance(value, str) else _strings(value)


def _build_message(data: Mapping[str, Any]) -> ExpectedMessage:
    payload = data.get("payload")
    return ExpectedMessage(
        code=int(data["code"]),
        # "1" and 1 mean the same field text; the wire carries text, so the model keeps text.
        payload=tuple(_field_text(item) for item in payload) if payload is not None else None,
        port=data.get("port"),
        optional=bool(data.get("optional", False)),
        notes=data.get("notes"),
    )


def _field_text(value: Any) -> str:
    if isinstance(value, float) and value.is_integer():
        return str(int(value))
    return str(value)


def _build_expectation(data: Any) -> Expectation | None:
    if data is None:
        return None
    if isinstance(data, list):
        # The short form `expect: [{code: 2000}]`: a list, in the order given.
        return Expectation(messages=tuple(_build_message(item) for item in data))
    return Expectation(
        messages=tuple(_build_message(item) for item in data["messages"]),
        any_order=bool(data.get("any_order", False)),
        notes=data.get("notes"),
        since_step=int(data["since_step"]) if data.get("since_step") is not None else None,
    )


def _build_step(data: Mapping[str, Any]) -> Step:
    return Step(
        stimulus=data.get("stimulus"),
        send=data.get("send"),
        expect=_build_expectation(data.get("expect")),
        status=MappingProxyType({str(key): int(value) for key, value in (data.get("status") or {}).items()}),
        refused=tuple(
            Refusal(send=str(item["send"]), code=int(item["code"]), notes=item.get("notes"))
            for item in data.get("refused") or ()
        ),
        notes=data.get("notes"),
        connection=data.get("connection"),
        motion=data.get("motion"),
    )


def build_sequence(data: Mapping[str, Any]) -> SequenceSpec:
    return SequenceSpec(
        id=str(data["id"]),
        section=str(data["section"]),
        title=str(data["title"]),
        steps=tuple(_build_step(step) for step in data["steps"]),
        needs=_strings(data.get("needs")),
        setup=tuple(_build_step(step) for step in data.get("setup") or ()),
        recovery=tuple(_build_step(step) for step in data.get("recovery") or ()),
        errata=_strings(data.get("errata")),
        notes=data.get("notes"),
    )


def build_protocol(data: Mapping[str, Any]) -> ProtocolSpec:
    chapter = data.get("chapter_commands")
    chapter_commands: tuple[ChapterCommand, ...] | None = None
    if chapter is not None:
        chapter_commands = tuple(
            ChapterCommand(name=item, command=item)
            if isinstance(item, str)
            else ChapterCommand(
                name=str(item["name"]),
                command=str(item["command"]),
                section=item.get("section"),
                errata=item.get("errata"),
            )
            for item in chapter
        )
    rules = tuple(
        ProtocolRule(
            id=str(rule["id"]),
            section=str(rule["section"]),
            title=str(rule["title"]),
            text=str(rule["text"]),
            kind=str(rule["kind"]),
            errata=_strings(rule.get("errata")),
            notes=rule.get("notes"),
        )
        for rule in data["rules"]
    )
    return ProtocolSpec(
        ports=MappingProxyType(dict(data["ports"])),
        framing=MappingProxyType(dict(data["framing"])),
        number_format=MappingProxyType(dict(data["number_format"])),
        rules=rules,
        categories=data.get("categories"),
        status_fields=data.get("status_fields"),
        chapter_commands=chapter_commands,
        version=data.get("spec_version"),
    )


def build_erratum(data: Mapping[str, Any]) -> Erratum:
    return Erratum(
        id=str(data["id"]),
        topic=str(data["topic"]),
        sources=tuple(ErratumSource(where=str(s["where"]), says=str(s["says"])) for s in data["sources"]),
        reading=str(data["reading"]),
        reason=str(data["reason"]),
        affects=_strings(data.get("affects")),
        section=str(data.get("section", "")),
        kind=str(data.get("kind", "must")),
        notes=data.get("notes"),
    )


def _cartesian(data: Any) -> CartesianForm | None:
    if not isinstance(data, dict):
        return None
    vendor = data.get("vendor_form")
    vendor = vendor if isinstance(vendor, dict) else {}
    return CartesianForm(
        arity=int(data["arity"]),
        commands=frozenset(str(name) for name in data.get("commands", ())),
        moves=frozenset(str(name) for name in data.get("moves", ())),
        vendor_arity=int(vendor["arity"]) if "arity" in vendor else None,
        vendor_positions=tuple(int(index) for index in vendor.get("positions", ())),
    )


def _ranges(data: Any) -> Mapping[str, Range]:
    # The direct children that are ranges; nested groups stay reachable through RobotProfile.node().
    ranges: dict[str, Range] = {}
    for name, item in (data or {}).items():
        found = range_of(item)
        if found is not None:
            ranges[str(name)] = found
    return MappingProxyType(ranges)


def _frozen(node: Any) -> Any:
    if isinstance(node, dict):
        return MappingProxyType({key: _frozen(value) for key, value in node.items()})
    if isinstance(node, list):
        return tuple(_frozen(item) for item in node)
    return node


def build_robot(data: Mapping[str, Any], source_file: str) -> RobotProfile:
    banner = data.get("banner")
    if isinstance(banner, dict):
        banner = banner.get("format")
    joints = _ranges(data.get("joints"))
    order = data.get("joint_order")
    return RobotProfile(
        model=str(data["model"]),
        joints=joints,
        settings=_ranges(data.get("settings")),
        monitoring=_ranges(data.get("monitoring")),
        joint_order=tuple(str(name) for name in order) if isinstance(order, list) else tuple(joints),
        command_set=str(data.get("command_set") or data["model"]),
        cartesian=_cartesian(data.get("cartesian")),
        work_zone=_frozen(data.get("work_zone") or {}),
        banner=banner,
        geometry=_frozen(data.get("geometry") or {}),
        product_type=data.get("product_type"),
        firmware=_frozen(data.get("firmware")),
        source_file=source_file,
        data=_frozen(data),
    )
