"""``meca-conformance replay TRANSCRIPT.yaml…``: run chosen transcripts as cases (the run's report dir,
exit codes and motion guard), or ``--lint`` them."""

from __future__ import annotations

import sys
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, TextIO

from conformance.app._config import RunConfig
from conformance.app._emulator import UsageError
from conformance.app._run import PROG, load_specs, run_suite
from conformance.engine import EXIT_ERROR, Case
from conformance.transcripts import TranscriptError, lint_transcripts, load_transcripts
from conformance.transcripts._cases import transcript_case

if TYPE_CHECKING:
    from conformance.spec import SpecSet


def _existing(paths: Sequence[Path]) -> list[Path]:
    for path in paths:
        if not path.exists():
            raise UsageError(f"no such transcript: {path}")
    return list(paths)


def replay(
    config: RunConfig, transcripts: Sequence[Path], *, out: TextIO | None = None, err: TextIO | None = None
) -> int:
    """Replay ``transcripts`` as ``config`` says (default target: the bundled emulator)."""

    def collect(specs: SpecSet) -> Sequence[Case]:
        try:
            loaded = load_transcripts(_existing(transcripts), specs=specs)
        except TranscriptError as error:
            raise UsageError(f"transcript does not load: {error}") from None
        if not loaded:
            raise UsageError("no transcript given")
        return [transcript_case(specs, transcript) for transcript in loaded]

    return run_suite(config, collect=collect, out=out, err=err)


def lint_replay(
    transcripts: Sequence[Path],
    specs_dir: Path | None,
    *,
    out: TextIO | None = None,
    err: TextIO | None = None,
) -> int:
    """0 when every transcript loads and is consistent with the specs, 1 on problems, 2 when the specs
    or a transcript file cannot be read at all."""
    stdout = out if out is not None else sys.stdout
    stderr = err if err is not None else sys.stderr
    try:
        specs = load_specs(RunConfig(specs_dir=specs_dir))
        paths = _existing(transcripts)
    except UsageError as error:
        stderr.write(f"{PROG}: error: {error}\n")
        return EXIT_ERROR
    return 0 if lint_transcripts(paths, specs, stdout) == 0 else 1
