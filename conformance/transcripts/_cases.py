"""Transcripts as engine cases (case id = the transcript's id), and where the fixed ones live."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from conformance.engine import Case
from conformance.transcripts._model import Send, Transcript, load_transcripts
from conformance.transcripts._runner import TranscriptRunner

if TYPE_CHECKING:
    from conformance.engine import CaseContext
    from conformance.spec import SpecSet

_PACKAGE_DIR = Path(__file__).resolve().parent.parent

#: What a transcript's steps are about, as the suite's markers (for --select).
_MARKERS = {"3.1": "connection", "3.2": "code", "3.3": "safety"}


def default_transcripts_dir(package_dir: Path | None = None) -> Path:
    """``fixtures/transcripts/`` of a checkout, else the copy packaged as ``conformance/_transcripts``."""
    package = package_dir if package_dir is not None else _PACKAGE_DIR
    checkout = package.parent / "fixtures" / "transcripts"
    if checkout.is_dir():
        return checkout
    return package / "_transcripts"


def transcript_case(specs: SpecSet, transcript: Transcript) -> Case:
    """One case that runs ``transcript``; its requirements count toward coverage."""

    def run(ctx: CaseContext) -> None:
        TranscriptRunner(ctx, transcript).run()

    markers: set[str] = set()
    for prefix, marker in _MARKERS.items():
        if transcript.section.startswith(prefix):
            markers.add(marker)
    if "motion" in transcript.needs:
        markers.add("motion")
    known = tuple(r for r in transcript.requirements if r in specs.requirements) or transcript.requirements
    waits = sum(
        getattr(step, "within", None) or 5.0 for step in transcript.steps if not isinstance(step, Send)
    )
    return Case(
        id=transcript.id,
        title=transcript.title,
        requirements=known,
        section=transcript.section,
        markers=frozenset(markers),
        needs=transcript.case_needs,
        func=run,
        planned_commands=transcript.sent_commands(),
        budget_s=max(20.0, min(120.0, waits)),
    )


def transcript_cases(specs: SpecSet, paths: Sequence[Path] | None = None) -> list[Case]:
    """A case per transcript of ``paths`` (default: the fixed transcripts of ``fixtures/transcripts``)."""
    where = list(paths) if paths is not None else [default_transcripts_dir()]
    where = [path for path in where if path.exists()]
    return [transcript_case(specs, t) for t in load_transcripts(where, specs=specs)]
