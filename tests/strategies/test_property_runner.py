"""The runner of generated properties: reproducible from the seed, shrinking only where allowed, the
example database replayed first, boundary examples before Hypothesis, link failures never a verdict."""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path

import pytest
from hypothesis import strategies as st

from conformance.checks import Deviation, Finding, Note
from conformance.engine import RunOptions, Target
from conformance.engine._options import Profile
from conformance.suite._generated import Property, PropertyRunner
from conformance.transcript import Recorder
from conformance.transport import LinkError


@dataclass
class FakeContext:
    """What PropertyRunner reads of a CaseContext (a real one needs channels it never uses)."""

    options: RunOptions
    target: Target
    case_id: str = "GEN-TEST"
    recorder: Recorder = field(default_factory=Recorder)
    deviations: list[Deviation] = field(default_factory=list)
    notes: list[Note] = field(default_factory=list)
    examples_run: int | None = None
    transcript_span: tuple[int, int] | None = None
    deadline: float = field(default_factory=lambda: time.monotonic() + 60.0)

    def remaining(self) -> float:
        return max(0.0, self.deadline - time.monotonic())

    def report(self, *findings: Finding) -> None:
        for finding in findings:
            (self.deviations if isinstance(finding, Deviation) else self.notes).append(finding)  # type: ignore[arg-type]


def _context(
    *, seed: int = 0, emulated: bool = True, shrink: bool | None = None, db: Path | None = None
) -> FakeContext:
    database = str(db) if db is not None else None
    options = RunOptions(profile=Profile.STANDARD, seed=seed, shrink=shrink, examples_db=database)
    return FakeContext(options, Target("127.0.0.1", 1, 2, emulated=emulated))


def _over(limit: int, ctx: FakeContext, seen: list[int]) -> Property[int]:
    """Deviates for every x >= limit; records what it was given (in the context's recorder too)."""

    def run(x: int) -> None:
        seen.append(x)
        ctx.recorder.record("control", "tx", f"X({x})\0".encode(), 10000, 1)
        if x >= limit:
            ctx.report(
                Deviation(requirement="CMD-X", expected=f"x < {limit}", observed=str(x), message=f"x is {x}")
            )
        else:
            ctx.report(Note(requirement="CMD-X", observed=str(x), message="below"))

    return Property(name="over", strategy=st.integers(0, 10**6), run=run, show=lambda x: f"X({x})")


def test_a_failure_is_shrunk_to_the_minimal_example_and_reported_with_it() -> None:
    ctx = _context()
    seen: list[int] = []
    failure = PropertyRunner(ctx).check(_over(1000, ctx, seen))  # type: ignore[arg-type]
    assert failure is not None and failure.shown == "X(1000)"
    (deviation,) = ctx.deviations
    assert "X(1000)" in deviation.message and "shrunk" in deviation.message and "seed 0" in deviation.message
    assert ctx.examples_run == len(seen)
    # The transcript span is the minimal example's alone (run once more at the end).
    assert ctx.transcript_span is not None
    first, end = ctx.transcript_span
    assert [e.data for e in ctx.recorder.entries[first:end]] == [b"X(1000)\0"]


def test_the_same_seed_draws_the_same_examples_and_another_seed_others() -> None:
    draws = []
    for seed in (7, 7, 8):
        ctx = _context(seed=seed)
        seen: list[int] = []
        assert PropertyRunner(ctx).check(_over(10**7, ctx, seen)) is None  # type: ignore[arg-type]
        draws.append(seen)
    assert draws[0] == draws[1]
    assert draws[0] != draws[2]
    assert len(draws[0]) == RunOptions(profile=Profile.STANDARD).examples


def test_against_a_target_that_is_not_the_bundled_emulator_nothing_is_shrunk_unless_asked() -> None:
    for shrink, expected_shrunk in ((None, False), (True, True)):
        ctx = _context(seed=3, emulated=False, shrink=shrink)
        seen: list[int] = []
        failure = PropertyRunner(ctx).check(_over(1000, ctx, seen))  # type: ignore[arg-type]
        assert failure is not None
        assert (failure.shown == "X(1000)") is expected_shrunk, failure.shown
        assert ("not shrunk" in ctx.deviations[0].message) is not expected_shrunk


def test_boundary_examples_run_first_and_a_failing_one_is_reported_as_is() -> None:
    ctx = _context()
    seen: list[int] = []
    prop = _over(1000, ctx, seen)
    prop.explicit = (5, 1000, 2)
    failure = PropertyRunner(ctx).check(prop)  # type: ignore[arg-type]
    assert seen[:2] == [5, 1000] and failure is not None and failure.shown == "X(1000)"
    assert "boundary example" in ctx.deviations[0].message


def test_the_example_database_replays_the_last_failure_first(tmp_path: Path) -> None:
    first = _context(seed=1, db=tmp_path)
    assert PropertyRunner(first).check(_over(1000, first, [])) is not None  # type: ignore[arg-type]
    assert any(tmp_path.rglob("*")), "the failing example was saved"
    again = _context(seed=99, db=tmp_path)
    seen: list[int] = []
    assert PropertyRunner(again).check(_over(1000, again, seen)) is not None  # type: ignore[arg-type]
    assert seen[0] == 1000, seen[:5]


def test_notes_of_examples_before_the_failure_are_kept_and_those_of_shrinking_are_not() -> None:
    ctx = _context()
    PropertyRunner(ctx).check(_over(1000, ctx, []))  # type: ignore[arg-type]
    below = [n for n in ctx.notes if n.message == "below"]
    assert below and all(int(n.observed) < 1000 for n in below)
    assert len(below) < RunOptions().examples + 1


def test_a_link_failure_ends_the_property_and_is_raised_not_reported() -> None:
    ctx = _context()
    calls: list[int] = []

    def run(x: int) -> None:
        calls.append(x)
        raise LinkError("the endpoint closed the connection")

    with pytest.raises(LinkError):
        PropertyRunner(ctx).check(Property(name="broken", strategy=st.integers(), run=run))  # type: ignore[arg-type]
    assert calls == calls[:1] and ctx.deviations == []
