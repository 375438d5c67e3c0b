"""Each lint rule, proven to fire: break one thing in a copy of the specs and see file, entry and rule.

Every test runs on a copy of the small baseline (fixtures/broken-specs/baseline) and on a copy of the
repository's own specs. ``test_cli_spec_lint_exits_1_on_each_broken_spec`` replays every one of them
through ``python -m conformance spec lint --specs DIR``.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest

from conformance.spec import RULES, leading_section
from spec.spec_tree import BASELINE, SpecTree

BreakTest = Callable[[SpecTree], None]
_BREAKS: dict[str, list[BreakTest]] = {}


def breaks(rule: str) -> Callable[[BreakTest], BreakTest]:
    """Register a test as one that proves ``rule`` fires (the CLI test and the rule census use this)."""
    assert rule in RULES, rule

    def register(test: BreakTest) -> BreakTest:
        _BREAKS.setdefault(rule, []).append(test)
        return test

    return register


def _first_arg_with_profile(specs: SpecTree) -> tuple[dict[str, Any], dict[str, Any]]:
    for command in specs.entries("commands.yaml", "commands"):
        for arg in command.get("args") or ():
            if "profile" in arg and "mcs500" in command["robots"]:
                return command, arg
    raise AssertionError("no argument with a profile key")


def _expected_messages(step: dict[str, Any]) -> list[dict[str, Any]]:
    expect = step.get("expect") or []
    messages: list[dict[str, Any]] = expect["messages"] if isinstance(expect, dict) else expect
    return messages


# ------------------------------------------------------------------------------- files and YAML
@breaks("file-missing")
def test_lint_reports_a_missing_spec_file(specs: SpecTree) -> None:
    specs.remove("safety.yaml")
    specs.assert_rejected("safety.yaml", "-", "file-missing")


@breaks("file-missing")
def test_lint_reports_a_missing_robot_profile(specs: SpecTree) -> None:
    specs.remove("robots/mcs500.yaml")
    specs.assert_rejected("robots/mcs500.yaml", "-", "file-missing")


@breaks("yaml-syntax")
def test_lint_reports_a_yaml_syntax_error_as_one_line_with_its_position(specs: SpecTree) -> None:
    specs.set_text("codes.yaml", 'spec_version: "1.0.0"\ncodes:\n  - {code: 1001, id: CODE-1001\n')
    problem = specs.assert_rejected("codes.yaml", "-", "yaml-syntax")
    assert "line " in problem.message and "\n" not in problem.message


@breaks("yaml-syntax")
def test_lint_refuses_a_yaml_tag_that_would_construct_a_python_object(specs: SpecTree) -> None:
    # The safe loader constructs plain data only: a python/object tag is an error, never a call.
    specs.set_text("errata.yaml", "errata: !!python/object/apply:os.system ['echo unsafe']\n")
    specs.assert_rejected("errata.yaml", "-", "yaml-syntax")


@breaks("duplicate-key")
def test_lint_reports_a_key_repeated_in_one_mapping(specs: SpecTree) -> None:
    command = specs.first("commands.yaml", "commands", lambda entry: "errors" in entry)
    text = specs.text("commands.yaml")
    marker = f"  id: {command['id']}\n"
    assert marker in text
    specs.set_text("commands.yaml", text.replace(marker, marker + "  errors: []\n", 1))
    specs.assert_rejected("commands.yaml", command["id"], "duplicate-key")


# ------------------------------------------------------------------------------- JSON Schemas
@breaks("schema")
def test_lint_rejects_a_misspelt_key(specs: SpecTree) -> None:
    code = specs.first("codes.yaml", "codes")
    code["tabels"] = code.pop("tables")
    problem = specs.assert_rejected("codes.yaml", code["id"], "schema")
    assert "tabels" in problem.message


@breaks("schema")
def test_lint_rejects_a_field_type_outside_the_contract(specs: SpecTree) -> None:
    code = specs.first("codes.yaml", "codes", lambda entry: entry["payload"].get("types"))
    code["payload"]["types"][0] = "double"
    problem = specs.assert_rejected("codes.yaml", code["id"], "schema")
    assert "payload" in problem.message and "double" in problem.message


@breaks("schema")
def test_lint_rejects_a_category_outside_the_contract(specs: SpecTree) -> None:
    command = specs.first("commands.yaml", "commands")
    command["category"] = "movement"
    specs.assert_rejected("commands.yaml", command["id"], "schema")


@breaks("schema")
def test_lint_rejects_a_status_field_that_2007_does_not_have(specs: SpecTree) -> None:
    sequence = specs.first("safety.yaml", "sequences")
    sequence["steps"][0]["status"] = {"activated": 0}
    specs.assert_rejected("safety.yaml", sequence["id"], "schema")


@breaks("schema")
def test_lint_rejects_a_protocol_rule_of_unknown_kind(specs: SpecTree) -> None:
    rule = specs.first("protocol.yaml", "rules")
    rule["kind"] = "should"
    specs.assert_rejected("protocol.yaml", rule["id"], "schema")


@breaks("schema")
def test_lint_rejects_a_joint_limit_that_is_not_a_number(specs: SpecTree) -> None:
    profile = specs.doc("robots/mcs500.yaml")
    profile["joints"]["theta1"]["min"] = "-140 deg"
    specs.assert_rejected("robots/mcs500.yaml", "joints.theta1", "schema")


# ------------------------------------------------------------------------------- identities
@breaks("unique-ids")
def test_lint_rejects_two_sequences_with_one_id(specs: SpecTree) -> None:
    first, second = specs.entries("safety.yaml", "sequences")[:2]
    second["id"] = first["id"]
    specs.assert_rejected("safety.yaml", first["id"], "unique-ids")


@breaks("unique-names")
def test_lint_rejects_a_command_listed_twice(specs: SpecTree) -> None:
    commands = specs.entries("commands.yaml", "commands")
    commands.append(dict(commands[0]))
    specs.assert_rejected("commands.yaml", commands[0]["id"], "unique-names")


@breaks("unique-names")
def test_lint_rejects_command_names_that_differ_only_in_case(specs: SpecTree) -> None:
    commands = specs.entries("commands.yaml", "commands")
    twin = {key: value for key, value in commands[0].items() if key != "chapter_section"}
    twin["name"] = commands[0]["name"].upper()
    twin["id"] = f"CMD-{twin['name']}"
    commands.append(twin)
    specs.assert_rejected("commands.yaml", twin["id"], "unique-names")


@breaks("unique-codes")
def test_lint_rejects_a_code_listed_twice(specs: SpecTree) -> None:
    codes = specs.entries("codes.yaml", "codes")
    codes.append(dict(codes[0]))
    specs.assert_rejected("codes.yaml", codes[0]["id"], "unique-codes")


@breaks("id-format")
def test_lint_rejects_a_code_id_that_does_not_name_its_code(specs: SpecTree) -> None:
    code = specs.first("codes.yaml", "codes")
    code["id"] = "CODE-0001"
    specs.assert_rejected("codes.yaml", "CODE-0001", "id-format")


@breaks("id-format")
def test_lint_rejects_a_command_id_that_does_not_name_its_command(specs: SpecTree) -> None:
    command = specs.first("commands.yaml", "commands")
    command["id"] = "CMD-Something"
    specs.assert_rejected("commands.yaml", "CMD-Something", "id-format")


@breaks("spec-version")
def test_lint_rejects_files_that_state_different_spec_versions(specs: SpecTree) -> None:
    specs.doc("commands.yaml")["spec_version"] = "9.9.9"
    specs.assert_rejected("commands.yaml", "spec_version", "spec-version")


# ------------------------------------------------------------------------------- references
@breaks("code-exists")
def test_lint_rejects_a_reply_code_missing_from_codes_yaml(specs: SpecTree) -> None:
    command = specs.first("commands.yaml", "commands", lambda entry: entry.get("replies"))
    command["replies"].append(9998)
    problem = specs.assert_rejected("commands.yaml", command["id"], "code-exists")
    assert "9998" in problem.message


@breaks("code-exists")
def test_lint_rejects_an_error_code_missing_from_codes_yaml(specs: SpecTree) -> None:
    command = specs.first("commands.yaml", "commands")
    command["errors"] = [*command.get("errors", []), 9998]
    specs.assert_rejected("commands.yaml", command["id"], "code-exists")


@breaks("code-exists")
def test_lint_rejects_a_safety_step_expecting_a_code_missing_from_codes_yaml(specs: SpecTree) -> None:
    sequence = specs.first(
        "safety.yaml", "sequences", lambda s: any(_expected_messages(t) for t in s["steps"])
    )
    step = next(step for step in sequence["steps"] if _expected_messages(step))
    _expected_messages(step)[0]["code"] = 9998
    specs.assert_rejected("safety.yaml", sequence["id"], "code-exists")


@breaks("sequence-payload-fits")
def test_lint_rejects_a_safety_step_expecting_a_value_its_code_refuses(specs: SpecTree) -> None:
    # ERRATA-I-24: the tables' [3085][0/2] against SEQ-STANDSTILL-FAULT's [3085][1] was such a case.
    codes = {c["code"]: c for c in specs.entries("codes.yaml", "codes")}

    def single_int_payload(message: dict[str, Any]) -> bool:
        code = codes.get(message["code"], {})
        return bool(message.get("payload")) and code.get("payload", {}).get("types") == ["int"]

    sequence = specs.first(
        "safety.yaml",
        "sequences",
        lambda s: any(single_int_payload(m) for t in s["steps"] for m in _expected_messages(t)),
    )
    message = next(m for t in sequence["steps"] for m in _expected_messages(t) if single_int_payload(m))
    payload = codes[message["code"]]["payload"]
    payload["values"] = {payload["fields"][0]: [int(message["payload"][0]) + 100]}
    problem = specs.assert_rejected("safety.yaml", sequence["id"], "sequence-payload-fits")
    assert f"[{message['code']}][{message['payload'][0]}]" in problem.message


@breaks("producers-agree")
def test_lint_rejects_a_reply_whose_code_does_not_name_the_command(specs: SpecTree) -> None:
    command = specs.first("commands.yaml", "commands", lambda entry: entry.get("replies"))
    code = next(c for c in specs.entries("codes.yaml", "codes") if c["code"] == command["replies"][0])
    code["commands"] = [name for name in code.get("commands", []) if name != command["name"]]
    code["readings"] = [r for r in code.get("readings", []) if command["name"] not in r.get("commands", [])]
    problem = specs.assert_rejected("commands.yaml", command["id"], "producers-agree")
    assert str(command["replies"][0]) in problem.message


@breaks("command-exists")
def test_lint_rejects_a_producer_command_missing_from_commands_yaml(specs: SpecTree) -> None:
    code = specs.first("codes.yaml", "codes")
    code["commands"] = [*code.get("commands", []), "NoSuchCommand"]
    specs.assert_rejected("codes.yaml", code["id"], "command-exists")


@breaks("command-exists")
def test_lint_rejects_a_readback_that_names_no_command(specs: SpecTree) -> None:
    command = specs.first("commands.yaml", "commands", lambda entry: entry.get("readback"))
    command["readback"] = "GetNothing"
    specs.assert_rejected("commands.yaml", command["id"], "command-exists")


@breaks("command-exists")
def test_lint_rejects_a_sequence_that_sends_an_unknown_command(specs: SpecTree) -> None:
    sequence = specs.first("safety.yaml", "sequences")
    sequence["steps"].append({"send": "NoSuchCommand(1,2)"})
    problem = specs.assert_rejected("safety.yaml", sequence["id"], "command-exists")
    assert "NoSuchCommand" in problem.message


@breaks("errata-exists")
def test_lint_rejects_a_reference_to_an_erratum_that_does_not_exist(specs: SpecTree) -> None:
    command = specs.first("commands.yaml", "commands")
    command["errata"] = ["ERRATA-Z-99"]
    specs.assert_rejected("commands.yaml", command["id"], "errata-exists")


@breaks("errata-exists")
def test_lint_rejects_a_framing_errata_key_naming_no_erratum(specs: SpecTree) -> None:
    specs.doc("protocol.yaml")["framing"]["max_command_length_errata"] = ["ERRATA-Z-98"]
    specs.assert_rejected("protocol.yaml", "framing", "errata-exists")


@breaks("affects-exists")
def test_lint_rejects_an_erratum_affecting_an_unknown_requirement(specs: SpecTree) -> None:
    erratum = specs.first("errata.yaml", "errata")
    erratum["affects"] = [*erratum["affects"], "CMD-NoSuchCommand"]
    specs.assert_rejected("errata.yaml", erratum["id"], "affects-exists")


@breaks("profile-ref")
def test_lint_rejects_a_profile_key_missing_from_the_robot_profile(specs: SpecTree) -> None:
    command, arg = _first_arg_with_profile(specs)
    arg["profile"] = "joints.theta9"
    problem = specs.assert_rejected("commands.yaml", command["id"], "profile-ref")
    assert "joints.theta9" in problem.message


@breaks("profile-ref")
def test_lint_rejects_a_profile_key_that_names_no_range(specs: SpecTree) -> None:
    command, arg = _first_arg_with_profile(specs)
    arg["profile"] = "model"
    specs.assert_rejected("commands.yaml", command["id"], "profile-ref")


@breaks("range-agrees-with-profile")
def test_lint_rejects_a_literal_bound_that_disagrees_with_the_profile(specs: SpecTree) -> None:
    profile = specs.doc("robots/mcs500.yaml")
    for command in specs.entries("commands.yaml", "commands"):
        for arg in command.get("args") or ():
            node: Any = profile
            for part in str(arg.get("profile", "-")).split("."):
                node = node.get(part) if isinstance(node, dict) else None
            if isinstance(node, dict) and isinstance(node.get("min"), int | float):
                arg["min"] = node["min"] - 1
                specs.assert_rejected("commands.yaml", command["id"], "range-agrees-with-profile")
                return
    raise AssertionError("no argument whose profile has a min")


@breaks("chapter-commands-covered")
def test_lint_rejects_a_chapter_command_without_an_entry(specs: SpecTree) -> None:
    protocol = specs.doc("protocol.yaml")
    protocol.setdefault("chapter_commands", []).append("NoSuchCommand")
    specs.assert_rejected("protocol.yaml", "NoSuchCommand", "chapter-commands-covered")


@breaks("chapter-commands-covered")
def test_lint_reports_protocol_yaml_without_its_chapter_commands_list(specs: SpecTree) -> None:
    specs.doc("protocol.yaml").pop("chapter_commands", None)
    specs.assert_rejected("protocol.yaml", "chapter_commands", "chapter-commands-covered")


@breaks("chapter-commands-covered")
def test_lint_rejects_a_command_with_chapter_section_left_out_of_chapter_commands(specs: SpecTree) -> None:
    command = specs.first("commands.yaml", "commands", lambda entry: entry.get("chapter_section"))
    protocol = specs.doc("protocol.yaml")
    protocol["chapter_commands"] = [
        item
        for item in protocol["chapter_commands"]
        if (item if isinstance(item, str) else item["command"]).casefold() != command["name"].casefold()
    ]
    specs.assert_rejected("commands.yaml", command["id"], "chapter-commands-covered")


@breaks("chapter-sections-covered")
def test_lint_rejects_a_safety_section_without_a_sequence(specs: SpecTree) -> None:
    safety = specs.doc("safety.yaml")
    safety["sequences"] = [s for s in safety["sequences"] if leading_section(s["section"]) != "3.3.5"]
    specs.assert_rejected("safety.yaml", "3.3.5", "chapter-sections-covered")


# ------------------------------------------------------------------------------- codes
@breaks("monitoring-flags")
def test_lint_rejects_a_table_3_code_without_its_prd_flag(specs: SpecTree) -> None:
    code = specs.first("codes.yaml", "codes", lambda entry: "monitoring" in entry["tables"])
    del code["prd"]
    problem = specs.assert_rejected("codes.yaml", code["id"], "monitoring-flags")
    assert "prd" in problem.message


@breaks("monitoring-flags")
def test_lint_rejects_monitoring_flags_on_a_code_outside_table_3(specs: SpecTree) -> None:
    code = specs.first("codes.yaml", "codes", lambda entry: "monitoring" not in entry["tables"])
    code["chg"] = True
    specs.assert_rejected("codes.yaml", code["id"], "monitoring-flags")


@breaks("payload-shape")
def test_lint_rejects_a_payload_with_fewer_types_than_fields(specs: SpecTree) -> None:
    code = specs.first("codes.yaml", "codes", lambda entry: len(entry["payload"].get("fields", ())) > 1)
    code["payload"]["types"].pop()
    problem = specs.assert_rejected("codes.yaml", code["id"], "payload-shape")
    assert "types for" in problem.message


@breaks("payload-shape")
def test_lint_rejects_allowed_values_for_a_field_the_payload_lacks(specs: SpecTree) -> None:
    code = specs.first("codes.yaml", "codes", lambda entry: entry["payload"].get("fields"))
    code["payload"]["values"] = {"no_such_field": [0, 1]}
    specs.assert_rejected("codes.yaml", code["id"], "payload-shape")


# ------------------------------------------------------------------------------- sequences
@breaks("stimulus-known")
def test_lint_rejects_a_stimulus_the_stimulus_port_does_not_have(specs: SpecTree) -> None:
    sequence = specs.first("safety.yaml", "sequences", lambda s: any("stimulus" in t for t in s["steps"]))
    step = next(step for step in sequence["steps"] if "stimulus" in step)
    step["stimulus"] = "estp 1"
    specs.assert_rejected("safety.yaml", sequence["id"], "stimulus-known")


@breaks("needs-declared")
def test_lint_rejects_a_sequence_that_does_not_declare_the_stimulus_it_uses(specs: SpecTree) -> None:
    sequence = specs.first("safety.yaml", "sequences", lambda s: any("stimulus" in t for t in s["steps"]))
    sequence["needs"] = []
    specs.assert_rejected("safety.yaml", sequence["id"], "needs-declared")


@breaks("since-step-earlier")
def test_lint_rejects_a_window_that_opens_at_a_later_step(specs: SpecTree) -> None:
    sequence = specs.first("safety.yaml", "sequences", lambda s: len(s["steps"]) >= 2)
    step = next(step for step in sequence["steps"] if "expect" in step)
    expect = step["expect"]
    step["expect"] = {"messages": expect, "since_step": 99} if isinstance(expect, list) else expect
    step["expect"]["since_step"] = 99
    specs.assert_rejected("safety.yaml", sequence["id"], "since-step-earlier")


@breaks("robot-model")
def test_lint_rejects_a_robot_profile_whose_model_differs_from_its_file_name(specs: SpecTree) -> None:
    specs.doc("robots/mcs500.yaml")["model"] = "mcs600"
    specs.assert_rejected("robots/mcs500.yaml", "model", "robot-model")


@breaks("robot-joints")
def test_lint_rejects_a_robot_profile_whose_joint_order_misses_a_joint(specs: SpecTree) -> None:
    specs.doc("robots/mcs500.yaml")["joint_order"] = ["theta1", "theta2", "d3"]
    specs.assert_rejected("robots/mcs500.yaml", "joint_order", "robot-joints")


# ------------------------------------------------------------------------------- states.yaml
def _group(specs: SpecTree, group_id: str) -> dict[str, Any]:
    groups: list[dict[str, Any]] = specs.doc("states.yaml")["commands"]["groups"]
    return next(group for group in groups if group["id"] == group_id)


@breaks("states-commands-covered")
def test_lint_rejects_a_command_that_states_yaml_does_not_place(specs: SpecTree) -> None:
    group = _group(specs, "ready-for-motion")
    name = group["commands"].pop(0)
    problem = specs.assert_rejected("states.yaml", name, "states-commands-covered")
    assert "in no group" in problem.message


@breaks("states-commands-covered")
def test_lint_rejects_a_command_named_by_two_groups(specs: SpecTree) -> None:
    _group(specs, "any-state")["commands"].append("MoveJoints")
    specs.assert_rejected("states.yaml", "MoveJoints", "states-commands-covered")


@breaks("states-stimuli-covered")
def test_lint_rejects_a_stimulus_without_a_rule(specs: SpecTree) -> None:
    stimuli: list[dict[str, Any]] = specs.doc("states.yaml")["stimuli"]
    stimuli[:] = [rule for rule in stimuli if rule["stimulus"] != "status"]
    specs.assert_rejected("states.yaml", "status", "states-stimuli-covered")


@breaks("states-variables-documented")
def test_lint_rejects_a_variable_documented_by_a_field_its_code_lacks(specs: SpecTree) -> None:
    variables: list[dict[str, Any]] = specs.doc("states.yaml")["variables"]
    estop = next(variable for variable in variables if variable["name"] == "estop")
    estop["documented_by"] = {"code": 3070, "field": "level"}
    problem = specs.assert_rejected("states.yaml", "estop", "states-variables-documented")
    assert "level" in problem.message


@breaks("states-references")
def test_lint_rejects_an_effect_on_an_undeclared_variable(specs: SpecTree) -> None:
    _group(specs, "ready-for-motion")["effect"].append({"set": {"moving": 1}})
    problem = specs.assert_rejected("states.yaml", "group ready-for-motion", "states-references")
    assert "moving" in problem.message


@breaks("states-agree-with-commands")
def test_lint_rejects_guards_that_do_not_state_the_commands_requires(specs: SpecTree) -> None:
    _group(specs, "ready-for-motion")["guards"].remove("not-in-error")
    problem = specs.assert_rejected("commands.yaml", "CMD-MoveJoints", "states-agree-with-commands")
    assert "not-in-error" in problem.message


@breaks("states-agree-with-commands")
def test_lint_rejects_a_guard_code_the_command_does_not_list(specs: SpecTree) -> None:
    entries: list[dict[str, Any]] = specs.doc("states.yaml")["commands"]["entries"]
    resume = next(entry for entry in entries if entry["name"] == "ResumeMotion")
    resume["guards"][0] = {"guard": "activated", "code": 1011}
    problem = specs.assert_rejected("commands.yaml", "CMD-ResumeMotion", "states-agree-with-commands")
    assert "[1011]" in problem.message


@breaks("states-agree-with-safety")
def test_lint_rejects_a_refusal_code_the_state_model_does_not_give(specs: SpecTree) -> None:
    sequence = specs.first("safety.yaml", "sequences", lambda entry: entry["id"] == "SEQ-ESTOP")
    sequence["steps"][0]["refused"][0]["code"] = 1011
    problem = specs.assert_rejected("safety.yaml", "SEQ-ESTOP", "states-agree-with-safety")
    assert "[1005]" in problem.message


@breaks("states-agree-with-safety")
def test_lint_rejects_a_status_field_the_state_model_contradicts(specs: SpecTree) -> None:
    sequence = specs.first("safety.yaml", "sequences", lambda entry: entry["id"] == "SEQ-ESTOP")
    sequence["steps"][0]["status"] = {"as": 1}
    problem = specs.assert_rejected("safety.yaml", "SEQ-ESTOP", "states-agree-with-safety")
    assert "status as" in problem.message


# ------------------------------------------------------------------------------- census and CLI
def test_every_lint_rule_has_a_broken_spec_that_proves_it_fires() -> None:
    assert sorted(RULES) == sorted(_BREAKS)


_ALL_BREAKS = [test for tests in _BREAKS.values() for test in tests]


@pytest.mark.parametrize(
    "break_test", _ALL_BREAKS, ids=[test.__name__.removeprefix("test_") for test in _ALL_BREAKS]
)
def test_cli_spec_lint_exits_1_on_each_broken_spec(break_test: BreakTest, tmp_path: Path) -> None:
    break_test(SpecTree(BASELINE, tmp_path / "specs", cli=True))
