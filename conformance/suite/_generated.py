"""Hypothesis inside a case: a property's examples run against the endpoint, the minimal failing one is
the evidence (docs/generated.md).

Like schemathesis, the suite drives Hypothesis from its own runner rather than from pytest: a property is
a function that runs one example on the endpoint and reports findings as any case does; the runner
keeps each example's deviations apart, asks Hypothesis (as ``hypothesis.find`` does) for the minimal
example that deviates, and reports only the deviations of the minimal failing example, with that example,
the seed and the count of examples in the message. Boundary examples run first, without Hypothesis
(the spec's bounds and their neighbours are where range checks go wrong).

Reproducible: every property draws from ``random.Random`` seeded by the run's ``--seed``, the case id and
the property name; Hypothesis' example database is used only when ``--examples-db DIR`` names one, so
a CI job replays the failures of its last run first. Shrinking re-runs an example many times: it is done
against the bundled emulator, on another target only with ``--shrink``. A link failure, a skip, a
blocked set-up or the case's deadline ends the property at once and is raised as such (never a
deviation of the example that was running).
"""

from __future__ import annotations

import random
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Generic, TypeVar

from hypothesis import HealthCheck, Phase, Verbosity, given, settings
from hypothesis.database import DirectoryBasedExampleDatabase
from hypothesis.errors import HypothesisException, Unsatisfiable

from conformance.checks import Deviation, Note

if TYPE_CHECKING:
    from hypothesis.strategies import SearchStrategy

    from conformance.engine import CaseContext

T = TypeVar("T")

#: Seconds of the case's budget kept for its clean-up once a property stops drawing (standard profile).
CLEANUP_RESERVE_S = 5.0


@dataclass(frozen=True)
class FailedExample:
    """One example that deviated: how it is shown, its deviations, its notes and its recorder span."""

    shown: str
    deviations: tuple[Deviation, ...]
    notes: tuple[Note, ...]
    span: tuple[int, int]


class _Deviates(Exception):
    """Raised by the search's test when an example deviated: Hypothesis shrinks it and raises it again."""


def search(
    strategy: SearchStrategy[T],
    condition: Callable[[T], bool],
    *,
    using: settings,
    seed: int,
    database_key: bytes,
) -> T | None:
    """The minimal example of ``strategy`` for which ``condition`` holds, or None (like
    ``hypothesis.find``, which takes the same steps).

    ``find(random=…)`` and ``hypothesis.seed`` switch the example database off (they reproduce one run);
    the suite wants both at once: ``--seed`` decides what is drawn, and ``--examples-db`` replays the
    last run's failures first. So the seed is given the way ``hypothesis.seed`` gives it, through the
    attribute it sets, without its ``database=None``.
    """
    last: list[T] = []

    @using
    @given(strategy)
    def test(value: T) -> None:
        if condition(value):
            last[:] = [value]
            raise _Deviates()

    test._hypothesis_internal_use_seed = seed  # type: ignore[attr-defined]
    test._hypothesis_internal_database_key = database_key  # type: ignore[attr-defined]
    try:
        test()
    except _Deviates:
        return last[0]
    except Unsatisfiable:
        return None
    except HypothesisException:
        # The minimal example no longer deviates when replayed (a flaky endpoint): the last example
        # that deviated is still the evidence.
        return last[0] if last else None
    return None


@dataclass
class Property(Generic[T]):
    """A property of a case: ``run`` sends one example and reports its findings through the case."""

    name: str
    strategy: SearchStrategy[T]
    run: Callable[[T], None]
    explicit: Sequence[T] = ()
    weight: float = 1.0  # max_examples = the profile's examples × weight (at least 1)
    show: Callable[[T], str] = str
    #: Before the minimal example is run once more for its transcript: bring the endpoint to the
    #: state a fresh one is in (deactivated, settings at their defaults); not part of the transcript.
    prepare: Callable[[], None] | None = None
    #: Then, recorded with the example: reach the state the example needs from there (ActivateRobot),
    #: so that the transcript replays on a fresh endpoint without the seed.
    enter: Callable[[], None] | None = None


class PropertyRunner:
    """Runs the properties of one case (``ctx``), counting examples and keeping the first failure."""

    def __init__(self, ctx: CaseContext) -> None:
        self.ctx = ctx
        self.examples = 0
        self.first_failure: FailedExample | None = None
        self._escaped: BaseException | None = None
        ctx.examples_run = 0

    # ------------------------------------------------------------------ Hypothesis settings
    def _settings(self, weight: float) -> settings:
        options = self.ctx.options
        phases = [Phase.explicit, Phase.reuse, Phase.generate]
        if options.shrinks(self.ctx.target.emulated):
            phases.append(Phase.shrink)
        database = DirectoryBasedExampleDatabase(options.examples_db) if options.examples_db else None
        return settings(
            max_examples=max(1, round(options.examples * weight)),
            database=database,
            phases=phases,
            deadline=None,
            derandomize=False,  # the Random below is seeded from --seed: reproducible, and per seed
            suppress_health_check=list(HealthCheck),
            verbosity=Verbosity.quiet,
            report_multiple_bugs=False,
        )

    def _seed(self, name: str) -> int:
        """The property's own seed: the run's ``--seed``, the case and the property (stable across runs
        and Python processes, unlike ``hash``)."""
        return random.Random(f"{self.ctx.options.seed}:{self.ctx.case_id}:{name}").getrandbits(64)

    # ------------------------------------------------------------------ one example
    def _out_of_time(self) -> bool:
        return self.ctx.remaining() <= self.ctx.options.scaled(CLEANUP_RESERVE_S)

    def _attempt(self, prop: Property[T], example: T) -> FailedExample | None:
        """Run ``example``; its findings are taken back from the case and returned when it deviated."""
        ctx = self.ctx
        deviations, notes = len(ctx.deviations), len(ctx.notes)
        first = ctx.recorder.mark()
        self.examples += 1
        ctx.examples_run = self.examples
        try:
            prop.run(example)
        finally:
            found = tuple(ctx.deviations[deviations:])
            noted = tuple(ctx.notes[notes:])
            del ctx.deviations[deviations:]
            del ctx.notes[notes:]
        if self.first_failure is None and not found:
            ctx.notes.extend(noted)  # notes of examples before any failure; not those of shrinking
        if not found:
            return None
        return FailedExample(prop.show(example), found, noted, (first, ctx.recorder.mark()))

    # ------------------------------------------------------------------ a property
    def check(self, prop: Property[T]) -> FailedExample | None:
        """Run ``prop``: its explicit examples, then Hypothesis; report the minimal failure, if any."""
        if self._escaped is not None:
            raise self._escaped
        for example in prop.explicit:
            if self._out_of_time():
                return None
            failure = self._attempt(prop, example)
            if failure is not None:
                return self._report(prop, example, failure, shrunk=False)
        failures: dict[str, FailedExample] = {}

        def deviates(example: T) -> bool:
            if self._escaped is not None or self._out_of_time():
                return False
            try:
                failure = self._attempt(prop, example)
            except BaseException as error:  # a skip, a link failure, a blocked set-up: ends the case
                self._escaped = error
                return False
            if failure is None:
                return False
            failures[failure.shown] = failure
            return True

        minimal = search(
            prop.strategy,
            deviates,
            using=self._settings(prop.weight),
            seed=self._seed(prop.name),
            database_key=f"meca-conformance:{self.ctx.case_id}:{prop.name}".encode(),
        )
        if self._escaped is not None:
            raise self._escaped
        if minimal is None or not failures:
            return None
        shown = prop.show(minimal)
        failure = failures.get(shown) or next(reversed(failures.values()))
        return self._report(prop, minimal, failure, shrunk=self.ctx.options.shrinks(self.ctx.target.emulated))

    def _report(
        self, prop: Property[T], example: T, failure: FailedExample, *, shrunk: bool
    ) -> FailedExample:
        """Report the failure's findings with the example; run it once more from a fresh state so that
        the case's transcript is that example alone and replays without the seed."""
        reproduced = self._reproduce(prop, example) or failure
        how = "shrunk" if shrunk else ("boundary example" if example in prop.explicit else "not shrunk")
        where = (
            f"generated example ({how}, property {prop.name}, seed {self.ctx.options.seed}, "
            f"after {self.examples} examples): {reproduced.shown}"
        )
        for deviation in reproduced.deviations:
            self.ctx.report(replace(deviation, message=f"{deviation.message} — {where}"))
        self.ctx.notes.extend(reproduced.notes)
        if self.first_failure is None:
            self.first_failure = reproduced
            self.ctx.transcript_span = reproduced.span
        return reproduced

    def _reproduce(self, prop: Property[T], example: T) -> FailedExample | None:
        if self._out_of_time():
            return None
        if prop.prepare is not None:
            prop.prepare()
        mark = self.ctx.recorder.mark()
        if prop.enter is not None:
            prop.enter()
        failure = self._attempt(prop, example)
        if failure is None:
            return None
        return replace(failure, span=(mark, failure.span[1]))
