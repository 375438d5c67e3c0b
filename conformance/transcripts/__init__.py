"""Transcripts: YAML scripts of what to send and what must come back (docs/transcripts.md).

The model, loader (schema + lint) and matcher are pure; :class:`TranscriptRunner` executes one through
an engine :class:`~conformance.engine.CaseContext`; :func:`transcript_cases` makes them engine cases;
:func:`failing_case_transcript` writes the transcript of a failed case from its recorded bytes;
:func:`lint_transcripts` is ``meca-conformance replay --lint`` (``conformance.app`` runs a replay).
"""

from conformance.transcripts._lint import lint_transcripts
from conformance.transcripts._match import MatchResult, Message, match_items, message_matches
from conformance.transcripts._model import (
    AnyOrder,
    Close,
    Connect,
    Expect,
    FieldMatch,
    MessageMatch,
    Send,
    Stimulus,
    Transcript,
    TranscriptError,
    Wait,
    build_transcript,
    dump_transcript,
    load_transcript,
    load_transcripts,
    transcript_schema,
)

__all__ = [
    "AnyOrder",
    "Close",
    "Connect",
    "Expect",
    "FieldMatch",
    "MatchResult",
    "Message",
    "MessageMatch",
    "Send",
    "Stimulus",
    "Transcript",
    "TranscriptError",
    "Wait",
    "build_transcript",
    "dump_transcript",
    "lint_transcripts",
    "load_transcript",
    "load_transcripts",
    "match_items",
    "message_matches",
    "transcript_schema",
]
