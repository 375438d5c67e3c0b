"""``meca-conformance replay TRANSCRIPT.yaml…``: run chosen transcripts as cases (the run's report dir,
exit codes and motion guard), or ``--lint`` them."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any, TextIO

from conformance.engine import Case, UsageError, run_main
from conformance.transcripts._cases import transcript_case
from conformance.transcripts._model import TranscriptError, load_transcripts

PROG = "meca-conformance"


def _paths(args: argparse.Namespace) -> list[Path]:
    paths = [Path(p) for p in getattr(args, "transcripts", [])]
    for path in paths:
        if not path.exists():
            raise UsageError(f"no such transcript: {path}")
    return paths


def replay_main(args: argparse.Namespace, *, out: TextIO | None = None, err: TextIO | None = None) -> int:
    """Replay the transcripts of ``args.transcripts`` against ``--target`` (default: the bundled emulator)."""
    stderr = err if err is not None else sys.stderr
    stdout = out if out is not None else sys.stdout
    if getattr(args, "lint", False):
        return lint_main(args, stdout, stderr)

    def collect(specs: Any) -> Sequence[Case]:
        try:
            transcripts = load_transcripts(_paths(args), specs=specs)
        except TranscriptError as error:
            raise UsageError(f"transcript does not load: {error}") from None
        if not transcripts:
            raise UsageError("no transcript given")
        return [transcript_case(specs, transcript) for transcript in transcripts]

    return run_main(args, collect=collect, out=out, err=err)


def lint_main(args: argparse.Namespace, out: TextIO, err: TextIO) -> int:
    """0 when every transcript loads and is consistent with specs/, else 1 (one line per problem)."""
    from conformance.spec import SpecError, load_specs

    try:
        specs = load_specs(getattr(args, "specs", None))
        paths = _paths(args)
    except (SpecError, UsageError) as error:
        err.write(f"{PROG}: error: {error}\n")
        return 2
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
    return 0 if problems == 0 else 1
