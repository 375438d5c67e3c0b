"""The JSON Schemas: valid draft 2020-12, every $ref resolves, and their enums are the contract's lists."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import jsonschema
import pytest
import referencing

from conformance.protocol import FieldType
from conformance.spec import (
    CATEGORIES,
    ERROR_MODES,
    EXECUTIONS,
    FIELD_TYPES,
    PERSISTENCES,
    PORTS,
    REQUIRES,
    ROBOT_MODELS,
    STATUS_FIELDS,
    TABLES,
)
from spec.spec_tree import REPO_SPECS

SCHEMA_DIR = REPO_SPECS / "schema"
SCHEMAS = ("codes", "commands", "safety", "protocol", "errata", "states", "robot")


def _schema(name: str) -> dict[str, Any]:
    schema: dict[str, Any] = json.loads((SCHEMA_DIR / f"{name}.schema.json").read_text(encoding="utf-8"))
    return schema


def _refs(node: object) -> list[str]:
    if isinstance(node, dict):
        found = [node["$ref"]] if isinstance(node.get("$ref"), str) else []
        return found + [ref for value in node.values() for ref in _refs(value)]
    if isinstance(node, list):
        return [ref for item in node for ref in _refs(item)]
    return []


def test_the_schema_directory_holds_exactly_the_seven_schemas() -> None:
    assert sorted(path.name for path in SCHEMA_DIR.glob("*.json")) == sorted(
        f"{n}.schema.json" for n in SCHEMAS
    )


@pytest.mark.parametrize("name", SCHEMAS)
def test_each_schema_is_a_valid_draft_2020_12_schema_whose_refs_resolve(name: str) -> None:
    schema = _schema(name)
    assert schema["$schema"] == "https://json-schema.org/draft/2020-12/schema"
    jsonschema.Draft202012Validator.check_schema(schema)
    resource = referencing.Resource.from_contents(schema)
    resolver = referencing.Registry().with_resource(schema["$id"], resource).resolver(base_uri=schema["$id"])
    for ref in _refs(schema):
        resolver.lookup(ref)


@pytest.mark.parametrize("name", ["codes", "commands", "safety", "protocol", "errata"])
def test_entry_schemas_refuse_unknown_keys_to_catch_typos(name: str) -> None:
    schema = _schema(name)
    assert schema["additionalProperties"] is False
    entries = [
        definition for key, definition in schema["$defs"].items() if key in {"code", "command", "sequence"}
    ]
    entries += [schema["$defs"][key] for key in ("rule", "erratum") if key in schema["$defs"]]
    assert entries and all(entry["additionalProperties"] is False for entry in entries)


def test_field_types_are_the_protocol_codecs_field_types() -> None:
    assert FIELD_TYPES == tuple(member.value for member in FieldType)
    assert tuple(_schema("codes")["$defs"]["field_type"]["enum"]) == FIELD_TYPES
    arg_types = _schema("commands")["$defs"]["arg_type"]["enum"]
    assert set(FIELD_TYPES) <= set(arg_types)


def test_codes_schema_enums_are_the_contract_lists() -> None:
    code = _schema("codes")["$defs"]["code"]["properties"]
    assert tuple(code["tables"]["items"]["enum"]) == TABLES
    assert tuple(code["ports"]["items"]["enum"]) == PORTS
    assert tuple(code["error_mode"]["enum"]) == ERROR_MODES
    assert tuple(code["robots"]["items"]["enum"]) == ROBOT_MODELS


def test_commands_schema_enums_are_the_contract_lists() -> None:
    command = _schema("commands")["$defs"]["command"]["properties"]
    assert tuple(command["category"]["enum"]) == CATEGORIES
    assert tuple(command["execution"]["enum"]) == EXECUTIONS
    assert tuple(command["persistence"]["enum"]) == PERSISTENCES
    assert tuple(command["requires"]["items"]["enum"]) == REQUIRES
    assert tuple(command["robots"]["items"]["enum"]) == ROBOT_MODELS


def test_states_schema_guard_requires_are_the_contract_words_a_guard_can_state() -> None:
    guard = _schema("states")["$defs"]["guard"]["properties"]
    assert tuple(guard["requires"]["enum"]) == tuple(word for word in REQUIRES if word != "any")


def test_safety_schema_status_has_exactly_the_2007_fields() -> None:
    status = _schema("safety")["$defs"]["status"]
    assert tuple(status["properties"]) == STATUS_FIELDS and status["additionalProperties"] is False


def test_the_section_pattern_is_the_same_in_every_schema() -> None:
    patterns = {_schema(name)["$defs"]["section"]["pattern"] for name in SCHEMAS}
    assert len(patterns) == 1


def test_the_repository_schemas_are_the_ones_the_loader_uses() -> None:
    # From a checkout the loader reads specs/schema itself; from an installed package, the copy the
    # wheel ships (conformance/_specs/schema). Either way the content must be the repository's.
    from conformance.spec._location import schema_dir

    loaded = {path.name: path.read_bytes() for path in Path(schema_dir()).glob("*.json")}
    repository = {path.name: path.read_bytes() for path in SCHEMA_DIR.glob("*.json")}
    assert loaded == repository
