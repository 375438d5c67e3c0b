"""The typed model: frozen, built from the YAML keys, and convertible to the protocol codec's types."""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any

import pytest

from conformance.protocol import FieldType, PayloadSpec, decode_payload
from conformance.spec import SpecSet, command_name_of, load_specs
from spec.spec_tree import BASELINE, SpecTree


def test_model_objects_are_frozen(baseline_specs: SpecSet) -> None:
    code = baseline_specs.codes[2200]
    with pytest.raises(dataclasses.FrozenInstanceError):
        code.title = "changed"  # type: ignore[misc]
    with pytest.raises(TypeError):
        baseline_specs.codes[9999] = code  # type: ignore[index]
    with pytest.raises(TypeError):
        code.payload.values["x"] = (1,)  # type: ignore[index]


def test_a_fields_payload_becomes_a_protocol_payload_spec_with_field_types(baseline_specs: SpecSet) -> None:
    spec = baseline_specs.codes[2200].payload_spec()
    assert spec == PayloadSpec(
        fields=("t", "theta1", "theta2", "d3", "theta4"),
        types=(FieldType.TIMESTAMP, FieldType.FLOAT, FieldType.FLOAT, FieldType.FLOAT, FieldType.FLOAT),
    )
    decoded = decode_payload("58675156984,1.5,-2,0,90", spec)
    assert decoded.values[0] == 58675156984 and not decoded.issues


def test_a_text_payload_becomes_a_descriptive_payload_spec(baseline_specs: SpecSet) -> None:
    spec = baseline_specs.codes[2000].payload_spec()
    assert spec.is_descriptive and spec.text == "Motors activated."


def test_allowed_values_reach_the_payload_spec(baseline_specs: SpecSet) -> None:
    assert baseline_specs.codes[3070].payload_spec().values == {"state": (0, 1, 2)}


def test_monitoring_flags_are_none_outside_table_3_and_booleans_inside(baseline_specs: SpecSet) -> None:
    assert (baseline_specs.codes[1001].chg, baseline_specs.codes[1001].prd) == (None, None)
    assert (baseline_specs.codes[2044].chg, baseline_specs.codes[2044].opt) == (False, False)


def test_an_argument_range_comes_from_the_robot_profile(baseline_specs: SpecSet) -> None:
    theta1 = baseline_specs.commands["MoveJoints"].args[0]
    assert theta1.profile == "joints.theta1"
    assert theta1.resolved_range(baseline_specs.robot) == (-140, 140)
    assert theta1.range_error == 1007


def test_an_argument_without_profile_or_bounds_has_an_open_range(baseline_specs: SpecSet) -> None:
    x = baseline_specs.commands["SetTrf"].args[0]
    assert x.resolved_range(baseline_specs.robot) == (None, None)


def test_the_robot_profile_resolves_dotted_keys_to_ranges(baseline_specs: SpecSet) -> None:
    robot = baseline_specs.robot
    joint_vel = robot.lookup("settings.joint_vel")
    assert joint_vel is not None and (joint_vel.min, joint_vel.max, joint_vel.default) == (0.001, 100, 25)
    assert robot.lookup("joints.theta9") is None
    assert robot.lookup("model") is None  # a value, not a range
    assert robot.monitoring["interval"].default == 0.015


def test_command_names_are_found_in_commands_as_sent() -> None:
    assert command_name_of("-MoveJoints(0,0,0,0)") == "MoveJoints"
    assert command_name_of("GetStatusRobot") == "GetStatusRobot"
    assert command_name_of("  SetJointVel (5)") == "SetJointVel"


def test_spec_set_looks_commands_up_as_sent(baseline_specs: SpecSet) -> None:
    assert baseline_specs.command("-MoveJoints(1,2,3,4)").id == "CMD-MoveJoints"


def test_a_list_expectation_keeps_its_order_and_an_any_order_block_says_so(baseline_specs: SpecSet) -> None:
    estop = baseline_specs.sequences["SEQ-ESTOP"]
    pressed, released = estop.steps[0], estop.steps[1]
    assert pressed.stimulus == "estop 1" and pressed.expect is not None and pressed.expect.any_order
    assert [m.code for m in pressed.expect.messages] == [3070, 2044, 2004]
    assert pressed.status == {"as": 0}
    assert pressed.refused[0].send == "MoveJoints(0,0,0,0)" and pressed.refused[0].code == 1005
    assert released.expect is not None and not released.expect.any_order
    # payload fields are text, as on the wire, whether the YAML wrote 2 or "2"
    assert released.expect.messages[0].payload == ("2",)
    assert estop.setup[0].send == "ActivateRobot"


def test_a_chapter_name_can_point_to_a_differently_spelt_entry(baseline_specs: SpecSet) -> None:
    chapter = {item.name: item for item in baseline_specs.protocol.chapter_commands or ()}
    assert chapter["SetTRF"].command == "SetTrf" and chapter["SetTRF"].errata == "ERRATA-I-48"
    assert chapter["MoveJoints"].command == "MoveJoints"


def test_requirements_hold_every_id_of_every_file_with_kind_and_source(baseline_specs: SpecSet) -> None:
    requirements = baseline_specs.requirements
    assert requirements["CODE-2200"].source_file == "codes.yaml"
    assert requirements["CMD-MoveJoints"].section == "MC › MoveJoints (p. 130)"
    assert requirements["SEQ-ESTOP"].title == "E-Stop"
    assert requirements["PROTO-COMMAND-CASE"].kind == "open"
    assert requirements["ERRATA-I-17"].kind == "open" and requirements["ERRATA-I-9"].kind == "must"
    expected = {*map(str, (c.id for c in baseline_specs.codes.values()))}
    expected |= {c.id for c in baseline_specs.commands.values()} | set(baseline_specs.sequences)
    expected |= {r.id for r in baseline_specs.protocol.rules} | set(baseline_specs.errata)
    assert set(requirements) == expected


def test_the_spec_set_knows_its_version_ports_and_directory(baseline_specs: SpecSet) -> None:
    assert baseline_specs.version == "1.0.0"
    assert (baseline_specs.protocol.control_port, baseline_specs.protocol.monitoring_port) == (10000, 10001)
    assert baseline_specs.protocol.max_decimals == 9
    assert baseline_specs.specs_dir == BASELINE.resolve()


def test_meca500_only_commands_say_what_an_mcs500_may_answer(baseline_specs: SpecSet) -> None:
    command = baseline_specs.commands["GetGripperForce"]
    assert not command.runs_on("mcs500") and command.other_robot_replies == (1001,)


def test_load_specs_gives_the_same_spec_set_while_the_files_are_unchanged(tmp_path: Path) -> None:
    import shutil

    shutil.copytree(BASELINE, tmp_path / "specs")
    first = load_specs(tmp_path / "specs")
    assert load_specs(tmp_path / "specs") is first
    codes = tmp_path / "specs" / "codes.yaml"
    codes.write_text(
        codes.read_text(encoding="utf-8").replace("Motors activated", "Motors on"), encoding="utf-8"
    )
    changed = load_specs(tmp_path / "specs")
    assert changed is not first and changed.codes[2000].payload.text == "Motors on."


def _extended_tree(tmp_path: Path) -> tuple[SpecTree, dict[str, Any]]:
    """A baseline copy whose SetJointVel entry carries every extension key the suite reads."""
    tree = SpecTree(BASELINE, tmp_path / "specs")
    entry = tree.first("commands.yaml", "commands", lambda item: item["name"] == "SetJointVel")
    entry.update(
        example="SetJointVel(50)",
        disruptive=True,
        open=True,
        open_keys=["replies", "requires"],
        emits=[2007],
        replies_by_arg={"p": {"50": [2152], "100": [2152, 2007]}},
        accepts_arity=[0, 2],
        arity_reading="a robot may take no argument",
        source="mecademicpy",
    )
    entry["args"][0].update(range_error=1007, also_accepts=[0, "auto"], may_accept={"min": 100, "max": 150})
    return tree, entry


def test_command_extension_keys_in_the_yaml_appear_typed_on_the_model(tmp_path: Path) -> None:
    tree, _ = _extended_tree(tmp_path)
    tree.flush()
    command = load_specs(tree.root).commands["SetJointVel"]
    assert command.example == "SetJointVel(50)"
    assert command.disruptive is True and command.open is True
    assert command.open_keys == ("replies", "requires")
    assert command.emits == (2007,)
    assert command.accepts_arity == (0, 2) and command.arity_reading == "a robot may take no argument"
    assert command.source == "mecademicpy"
    assert {arg: dict(by_value) for arg, by_value in command.replies_by_arg.items()} == {
        "p": {"50": (2152,), "100": (2152, 2007)}
    }
    with pytest.raises(TypeError):
        command.replies_by_arg["p"]["0"] = (2152,)  # type: ignore[index]


def test_argument_extension_keys_in_the_yaml_appear_typed_on_the_model(tmp_path: Path) -> None:
    tree, _ = _extended_tree(tmp_path)
    tree.flush()
    arg = load_specs(tree.root).commands["SetJointVel"].args[0]
    assert arg.range_error == 1007
    assert arg.also_accepts == (0, "auto")
    assert arg.may_accept == (100.0, 150.0)


def test_extension_keys_left_out_take_their_typed_defaults(baseline_specs: SpecSet) -> None:
    command = baseline_specs.commands["SetTrf"]
    assert (command.example, command.disruptive, command.open, command.source) == (None, False, False, None)
    assert (command.open_keys, command.emits, command.accepts_arity) == ((), (), ())
    assert dict(command.replies_by_arg) == {}
    arg = command.args[0]
    assert (arg.range_error, arg.also_accepts, arg.may_accept, arg.profile_by) == (None, (), None, None)


@pytest.mark.parametrize(
    ("key", "value"),
    [
        ("example", 12),
        ("disruptive", "yes"),
        ("open", 1),
        ("open_keys", "replies"),
        ("emits", ["2007"]),
        ("replies_by_arg", {"p": {"50": 2152}}),
        ("accepts_arity", [-1]),
        ("source", "somewhere"),
    ],
)
def test_a_command_extension_key_of_the_wrong_type_is_refused_by_the_schema(
    tmp_path: Path, key: str, value: object
) -> None:
    tree, entry = _extended_tree(tmp_path)
    entry[key] = value
    problem = tree.assert_rejected("commands.yaml", entry["id"], "schema")
    assert key in problem.message


@pytest.mark.parametrize(
    ("key", "value"),
    [
        ("range_error", "1007"),
        ("also_accepts", 0),
        ("may_accept", [100, 150]),
        ("profile_by", {"arg": "n"}),
    ],
)
def test_an_argument_extension_key_of_the_wrong_type_is_refused_by_the_schema(
    tmp_path: Path, key: str, value: object
) -> None:
    tree, entry = _extended_tree(tmp_path)
    entry["args"][0][key] = value
    problem = tree.assert_rejected("commands.yaml", entry["id"], "schema")
    assert key in problem.message
