"""Each of §3.3.1-§3.3.11 has a sequence whose messages are the chapter's (issue 3, "Done when")."""

from __future__ import annotations

import pytest

from conformance.spec import SpecSet

#: The messages each section of the chapter names, transcribed from its text: (code, stop-state value),
#: value None for a message without one. §3.3.6 prints [3081]; errata I-1 reads it as [3086].
CHAPTER_MESSAGES: dict[str, set[tuple[int, str | None]]] = {
    "3.3.1": {(1011, None)},
    "3.3.2": {(3032, "1"), (3032, "2"), (3032, "0"), (2043, None)},
    "3.3.3": {
        (3070, "1"),
        (3070, "2"),
        (3070, "0"),
        (3069, "1"),
        (3069, "2"),
        (3069, "0"),
        (2044, None),
        (2004, None),
    },
    "3.3.4": {(3081, "1"), (3081, "2"), (3081, "0"), (2043, None)},
    "3.3.5": {(3080, "1"), (3080, "2"), (3080, "0")},
    "3.3.6": {(3086, "1"), (3086, "2"), (3086, "0")},
    "3.3.7": {(3082, "1"), (3082, "2"), (3082, "0")},
    "3.3.8": {(3083, "2"), (3083, "0")},
    "3.3.9": {(3084, "1")},
    "3.3.10": {(3085, "1"), (3085, "2"), (3085, "0")},
    "3.3.11": {(3087, "1"), (3087, "2"), (3087, "0")},
}


def _messages_of_section(specs: SpecSet, section: str) -> set[tuple[int, str | None]]:
    found: set[tuple[int, str | None]] = set()
    for sequence in specs.sequences.values():
        if sequence.section != section:
            continue
        for step in (*sequence.setup, *sequence.steps, *sequence.recovery):
            for refusal in step.refused:
                found.add((refusal.code, None))
            if step.expect is None:
                continue
            for message in step.expect.messages:
                payload = tuple(message.payload or ())
                found.add((message.code, payload[0] if payload else None))
                found.add((message.code, None))
    return found


@pytest.mark.parametrize("section", sorted(CHAPTER_MESSAGES, key=lambda s: [int(p) for p in s.split(".")]))
def test_the_sequences_of_each_section_expect_the_messages_the_chapter_names(
    repository_specs: SpecSet, section: str
) -> None:
    missing = CHAPTER_MESSAGES[section] - _messages_of_section(repository_specs, section)
    assert missing == set()


def test_the_connection_drop_uses_3086_per_errata_and_never_3081(repository_specs: SpecSet) -> None:
    codes = {code for code, _value in _messages_of_section(repository_specs, "3.3.6")}
    assert 3086 in codes
    assert 3081 not in codes
    assert all("ERRATA-I-1" in s.errata for s in repository_specs.sequences.values() if s.section == "3.3.6")


def test_both_p_stop_2_configurations_have_a_sequence(repository_specs: SpecSet) -> None:
    assert {"SEQ-PSTOP2-CLEAR", "SEQ-PSTOP2-PAUSE"} <= set(repository_specs.sequences)
