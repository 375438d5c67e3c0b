"""``meca-conformance replay --lint``: every transcript loads and is consistent with the specs."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, TextIO

from conformance.transcripts._model import TranscriptError, load_transcripts

if TYPE_CHECKING:
    from conformance.spec import SpecSet


def lint_transcripts(paths: Sequence[Path], specs: SpecSet, out: TextIO) -> int:
    """The number of problems in the transcripts of ``paths`` (files, or directories of ``*.yaml``);
    each is written to ``out`` as one line, then a count."""
    files = [f for p in paths for f in (sorted(p.glob("*.yaml")) if p.is_dir() else [p])]
    problems = 0
    for file in files:
        try:
            load_transcripts([file], specs=specs)
        except TranscriptError as error:
            for problem in error.problems:
                out.write(f"{error.path}: {problem}\n")
                problems += 1
    try:
        load_transcripts(paths, specs=specs)
    except TranscriptError as error:
        if "is also the id of" in str(error):
            out.write(f"{error}\n")
            problems += 1
    out.write(f"{len(files)} transcripts, {problems} problems\n")
    return problems
