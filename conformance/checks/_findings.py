"""What a check finds: a deviation from the manual, or a note where the manual leaves behaviour open."""

from __future__ import annotations

from dataclasses import dataclass

from conformance.transcript import TranscriptEntry


@dataclass(frozen=True)
class Deviation:
    """The endpoint broke a documented rule (the requirement ``requirement`` of ``specs/``)."""

    requirement: str
    section: str
    expected: str
    observed: str
    message: str
    transcript: tuple[TranscriptEntry, ...] = ()


@dataclass(frozen=True)
class Note:
    """Informational: what was observed where the sources leave the behaviour open; never a deviation."""

    requirement: str
    section: str
    observed: str
    message: str


Finding = Deviation | Note
