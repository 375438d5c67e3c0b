"""The repository's own specs: they lint clean and hold the chapter's facts.

The code lists below are transcribed from the chapter's tables (Table 1 §3.2.1, Table 2 §3.2.2,
Table 3 §3.2.3 of "TCP/IP communication"), so that these tests need no copy of the chapter. The flag
columns of Table 3 are resolved by column position in the printed manual (facts reference §3.2, §6).
"""

from __future__ import annotations

import io

import pytest

from conformance.protocol import FieldType, PayloadSpec
from conformance.spec import SAFETY_SECTIONS, SpecSet, leading_section, lint_main
from spec.spec_tree import REPO_SPECS, repository_skip_reason

TABLE_1_ERRORS = (
    1000, 1001, 1002, 1003, 1005, 1006, 1007, 1010, 1011, 1012, 1013, 1014, 1016, 1022, 1023, 1024, 1025,
    1026, 1027, 1029, 1030, 1031, 1033, 1038, 1040, 1041, 1042, 1043, 1044, 1550, 1551, 1552, 1553, 1554,
    3001, 3002, 3003, 3005, 3006, 3009, 3014, 3017, 3020, 3025, 3026, 3027, 3029, 3031, 3037, 3039, 3041,
    3042, 3043, 3044, 3045, 3046, 3047, 3049, 3050,
)  # fmt: skip
TABLE_2_RESPONSES = (
    2000, 2002, 2004, 2005, 2006, 2007, 2013, 2014, 2015, 2028, 2029, 2031, 2036, 2042, 2043, 2044, 2045,
    2046, 2047, 2049, 2050, 2051, 2052, 2053, 2054, 2055, 2056, 2060, 2061, 2063, 2064, 2065, 2080, 2081,
    2083, 2084, 2085, 2086, 2088, 2090, 2092, 2093, 2094, 2095, 2096, 2097, 2113, 2116, 2117, 2119, 2122,
    2140, 2149, 2150, 2151, 2152, 2153, 2154, 2155, 2156, 2157, 2158, 2159, 2160, 2161, 2162, 2163, 2164,
    2165, 2166, 2167, 2168, 2169, 2172, 2173, 2174, 2175, 2176, 2177, 2178, 2179, 2181, 2182, 2183, 2189,
    2190, 2191, 2192, 2200, 2201, 2202, 2203, 2204, 2208, 2209, 2210, 2211, 2212, 2213, 2214, 2218, 2219,
    2220, 2228, 2229, 2250, 2251, 2300, 2310, 2320, 2321, 2322, 2330, 2340, 2341, 2342, 2343, 3000, 3004,
    3012, 3013, 3028, 3030, 3032, 3035, 3036, 3040, 3051, 3069, 3070, 3080, 3081, 3082, 3083, 3084, 3085,
    3086, 3087,
)  # fmt: skip
# Table 3 by tick columns.
TABLE_3_CHG = (
    2007, 2015, 2049, 2050, 2079, 2082, 2086, 2095, 2163, 2165, 2167, 2181, 2182, 2183, 2189, 2208, 2209,
    2226, 2227, 2300, 2310, 2320, 2330, 2340, 2341, 2342, 3000, 3028, 3032, 3048, 3069, 3070, 3080, 3081,
    3082, 3083, 3084, 3085, 3086, 3087,
)  # fmt: skip
TABLE_3_PRD = (2026, 2027, 2230)
TABLE_3_CHG_PRD = (2228, 2229)
TABLE_3_OPT_PRD = (2200, 2201, 2202, 2203, 2204, 2210, 2211, 2212, 2213, 2214, 2220, 2321, 2322, 2343)
TABLE_3_CHG_OPT = (2218, 2219)
TABLE_3_NO_TICK = (2044, 2051)
# The online chapter only: two ticks each, whose columns its text does not show (facts §8 S-2).
TABLE_3_TWO_TICKS = (2250, 2251)
TABLE_3_MONITORING = (
    TABLE_3_CHG
    + TABLE_3_PRD
    + TABLE_3_CHG_PRD
    + TABLE_3_OPT_PRD
    + TABLE_3_CHG_OPT
    + TABLE_3_NO_TICK
    + TABLE_3_TWO_TICKS
)

# Every CamelCase command name in the chapter's text (GetTRF is the chapter's spelling of GetTrf).
CHAPTER_COMMANDS = (
    "ActivateRobot", "ConnectionWatchdog", "Delay", "GetBlending", "GetJointVel", "GetRtCartPos", "GetRtTrf",
    "GetStatusRobot", "GetTRF", "MoveJoints", "MoveLin", "PauseMotion", "ResetError", "ResumeMotion",
    "SetBlending", "SetCheckpoint", "SetCtrlPortMonitoring", "SetJointVel", "SetMonitoringInterval",
    "SetNetworkOptions", "SetPStop2Cfg", "SetRealTimeMonitoring", "SetTrf",
)  # fmt: skip


def _flags(specs: SpecSet, code: int) -> tuple[bool | None, bool | None, bool | None]:
    entry = specs.codes[code]
    return entry.chg, entry.opt, entry.prd


def test_repository_specs_lint_clean() -> None:
    reason = repository_skip_reason()
    if reason is not None:
        pytest.skip(reason)
    out = io.StringIO()
    code = lint_main(REPO_SPECS, out=out)
    assert code == 0, out.getvalue()
    assert out.getvalue().startswith("ok: 7 files, ")


def test_table_3_lists_65_distinct_codes() -> None:
    # Guards the transcription above: 65 rows in Table 3, none counted twice.
    assert len(TABLE_3_MONITORING) == len(set(TABLE_3_MONITORING)) == 65
    assert len(TABLE_1_ERRORS) == 59 and len(TABLE_2_RESPONSES) == 138


@pytest.mark.parametrize(
    ("table", "codes"),
    [("error", TABLE_1_ERRORS), ("response", TABLE_2_RESPONSES), ("monitoring", TABLE_3_MONITORING)],
)
def test_every_code_of_each_chapter_table_is_in_codes_yaml_with_that_table(
    repository_specs: SpecSet, table: str, codes: tuple[int, ...]
) -> None:
    missing = [code for code in codes if code not in repository_specs.codes]
    assert not missing
    without_table = [code for code in codes if table not in repository_specs.codes[code].tables]
    assert not without_table


@pytest.mark.parametrize(
    ("table", "codes"),
    [("error", TABLE_1_ERRORS), ("response", TABLE_2_RESPONSES), ("monitoring", TABLE_3_MONITORING)],
)
def test_no_code_claims_a_chapter_table_that_does_not_list_it(
    repository_specs: SpecSet, table: str, codes: tuple[int, ...]
) -> None:
    claimed = sorted(code for code, entry in repository_specs.codes.items() if table in entry.tables)
    assert claimed == sorted(codes)


@pytest.mark.parametrize(
    ("codes", "flags"),
    [
        (TABLE_3_CHG, (True, False, False)),
        (TABLE_3_PRD, (False, False, True)),
        (TABLE_3_CHG_PRD, (True, False, True)),
        (TABLE_3_OPT_PRD, (False, True, True)),
        (TABLE_3_CHG_OPT, (True, True, False)),
        (TABLE_3_NO_TICK, (False, False, False)),
    ],
    ids=["chg", "prd", "chg-prd", "opt-prd", "chg-opt", "no-tick"],
)
def test_table_3_codes_have_exactly_the_manuals_chg_opt_prd_ticks(
    repository_specs: SpecSet, codes: tuple[int, ...], flags: tuple[bool, bool, bool]
) -> None:
    wrong = {
        code: _flags(repository_specs, code) for code in codes if _flags(repository_specs, code) != flags
    }
    assert not wrong


def test_codes_2250_and_2251_of_the_online_chapter_have_two_ticks(repository_specs: SpecSet) -> None:
    for code in TABLE_3_TWO_TICKS:
        assert sum(bool(flag) for flag in _flags(repository_specs, code)) == 2


def test_1001_is_an_error_only_with_a_descriptive_text(repository_specs: SpecSet) -> None:
    entry = repository_specs.codes[1001]
    assert entry.tables == ("error",)
    assert entry.payload.is_text and entry.payload_spec().is_descriptive
    assert (entry.chg, entry.opt, entry.prd) == (None, None, None)
    assert "control" in entry.ports


def test_2007_is_a_response_and_a_chg_monitoring_message_with_the_seven_status_fields(
    repository_specs: SpecSet,
) -> None:
    entry = repository_specs.codes[2007]
    assert set(entry.tables) == {"response", "monitoring"}
    assert _flags(repository_specs, 2007) == (True, False, False)
    assert entry.payload.fields == ("as", "hs", "sm", "es", "pm", "eob", "eom")
    assert "GetStatusRobot" in entry.commands


def test_2200_is_optional_periodic_with_timestamp_and_four_joints(repository_specs: SpecSet) -> None:
    entry = repository_specs.codes[2200]
    assert _flags(repository_specs, 2200) == (False, True, True)
    assert entry.payload.fields == ("t", "theta1", "theta2", "d3", "theta4")
    spec = entry.payload_spec()
    assert isinstance(spec, PayloadSpec)
    assert spec.types == (
        FieldType.TIMESTAMP,
        FieldType.FLOAT,
        FieldType.FLOAT,
        FieldType.FLOAT,
        FieldType.FLOAT,
    )


def test_2230_is_periodic_only_and_carries_a_timestamp(repository_specs: SpecSet) -> None:
    entry = repository_specs.codes[2230]
    assert entry.tables == ("monitoring",)
    assert _flags(repository_specs, 2230) == (False, False, True)
    assert entry.payload_spec().types == (FieldType.TIMESTAMP,)


def test_2218_is_sent_on_change_once_enabled(repository_specs: SpecSet) -> None:
    assert _flags(repository_specs, 2218) == (True, True, False)


def test_2044_is_a_monitoring_message_without_ticks(repository_specs: SpecSet) -> None:
    entry = repository_specs.codes[2044]
    assert "monitoring" in entry.tables
    assert _flags(repository_specs, 2044) == (False, False, False)


def test_3086_takes_the_values_0_1_and_2(repository_specs: SpecSet) -> None:
    payload = repository_specs.codes[3086].payload
    assert len(payload.fields) == 1
    assert payload.values[payload.fields[0]] == (0, 1, 2)


def test_every_code_builds_a_protocol_payload_spec(repository_specs: SpecSet) -> None:
    for entry in repository_specs.codes.values():
        spec = entry.payload_spec()
        assert spec.is_descriptive or len(spec.fields) == len(spec.types)


def test_move_joints_has_four_arguments_within_the_mcs500_joint_limits(repository_specs: SpecSet) -> None:
    # BT › Joint positions: −140…140°, −145…145°, −102…0 mm; joint 4 ±10 turns (facts §7).
    command = repository_specs.commands["MoveJoints"]
    assert len(command.args) == 4
    ranges = [arg.resolved_range(repository_specs.robot) for arg in command.args]
    assert ranges == [(-140, 140), (-145, 145), (-102, 0), (-3600, 3600)]
    assert command.execution == "queued" and command.replies == ()


def test_every_safety_section_of_the_chapter_has_a_sequence(repository_specs: SpecSet) -> None:
    covered = {leading_section(sequence.section) for sequence in repository_specs.sequences.values()}
    assert set(SAFETY_SECTIONS) <= covered
    assert len(SAFETY_SECTIONS) == 11


def test_protocol_yaml_lists_every_command_the_chapter_names(repository_specs: SpecSet) -> None:
    listed = {item.name for item in repository_specs.protocol.chapter_commands or ()}
    assert listed == set(CHAPTER_COMMANDS)


def test_every_command_the_chapter_names_has_an_entry(repository_specs: SpecSet) -> None:
    names = {name.casefold() for name in repository_specs.commands}
    assert [name for name in CHAPTER_COMMANDS if name.casefold() not in names] == []
