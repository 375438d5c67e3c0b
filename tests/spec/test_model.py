"""The typed model: frozen, built from the YAML keys, and convertible to the protocol codec's types."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest

from conformance.protocol import FieldType, PayloadSpec, decode_payload
from conformance.spec import SpecSet, command_name_of, load_specs
from spec.spec_tree import BASELINE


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
