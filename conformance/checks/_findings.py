"""What a check finds: a deviation from the manual, or a note where the manual leaves behaviour open.

Findings are built with keywords only (a positional ``Deviation("X", "3.2", …)`` is a TypeError), and
nobody passes their ``section`` by hand: it is looked up from the requirement id when the finding is
reported (:func:`locate`, called by ``soften_open``, the Driver and the case context), so a finding
always cites the section its requirement has in ``specs/``.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from typing import Protocol, TypeVar

from conformance.transcript import TranscriptEntry


@dataclass(frozen=True, kw_only=True)
class Deviation:
    """The endpoint broke a documented rule (the requirement ``requirement`` of ``specs/``)."""

    requirement: str
    expected: str
    observed: str
    message: str
    section: str = ""  # filled from the requirement when reported (locate), never by hand
    transcript: tuple[TranscriptEntry, ...] = ()
    count: int = 1  # findings of the same rule on the same message kind merged into this one
    last_observed: str = ""  # the observation of the last of them, when count > 1


@dataclass(frozen=True, kw_only=True)
class Note:
    """Informational: what was observed where the sources leave the behaviour open; never a deviation."""

    requirement: str
    observed: str
    message: str
    section: str = ""  # filled from the requirement when reported (locate), never by hand
    count: int = 1
    last_observed: str = ""


Finding = Deviation | Note
_F = TypeVar("_F", Deviation, Note)
_Located = TypeVar("_Located", bound=Deviation | Note)


class SectionSource(Protocol):
    """What :func:`locate` needs of a ``conformance.spec.Requirement``."""

    @property
    def section(self) -> str: ...


def locate(finding: _Located, requirements: Mapping[str, SectionSource]) -> _Located:
    """``finding`` with the section its requirement has in the specs (``CMD-X/suffix`` looks up
    ``CMD-X``); a requirement the specs do not list keeps the section it has."""
    requirement = requirements.get(finding.requirement) or requirements.get(
        finding.requirement.split("/", 1)[0]
    )
    section = getattr(requirement, "section", None)  # fakes in tests may describe a requirement only
    if not isinstance(section, str) or section == finding.section:
        return finding
    return replace(finding, section=section)


_CODE = re.compile(r"\[(\d{4})\]")
_NUMBER = re.compile(r"-?\d+(?:\.\d+)?")


def _merge_key(finding: Deviation | Note) -> tuple[str, ...]:
    """One rule on one message kind: the requirement, the code the finding is about, and what it
    expects with its numbers blanked (so 687 periodic messages with one wrong field make one key)."""
    code = next(
        (m.group(1) for text in (finding.observed, getattr(finding, "expected", ""), finding.message)
         if (m := _CODE.search(text))),
        "",
    )  # fmt: skip
    expected = _NUMBER.sub("#", getattr(finding, "expected", ""))
    return (type(finding).__name__, finding.requirement, code, expected)


def merge_findings(findings: Sequence[_F]) -> tuple[_F, ...]:
    """Merge the findings of one rule on one message kind: the first is kept, with the count and the
    last observation, in the order the first of each kind came."""
    merged: dict[tuple[str, ...], _F] = {}
    for finding in findings:
        key = _merge_key(finding)
        first = merged.get(key)
        if first is None:
            merged[key] = finding
        else:
            merged[key] = replace(first, count=first.count + finding.count, last_observed=finding.observed)
    return tuple(merged.values())
