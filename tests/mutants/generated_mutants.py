"""Emulators broken where only generated cases look: a boundary value the fixed cases never send, a
spelling they never use (issue 12, item 6).

Each mutant names the generated case that must catch it and the requirement its deviation is on;
``test_generated_mutants.py`` shows the generated case catching it and the fixed suite not catching it.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any

from conformance.emulator import CommandRefused, Emulator, Robot
from conformance.emulator._robot import Value
from conformance.emulator._server import ControlConnection
from conformance.protocol import Command
from conformance.spec import CommandSpec


class JointLimitsQueryOffByOne(Robot):
    """GetJointLimits(n) refuses its upper bound n = 4 with [1003]: an off-by-one range check
    (``n < 4`` for DR › GetJointLimits' 1 ≤ n ≤ 4). The fixed cases ask for joint 1 and send 0 and 5."""

    def validate_arguments(self, spec: CommandSpec | None, args: tuple[str, ...]) -> tuple[Value, ...]:
        values = super().validate_arguments(spec, args)
        if spec is not None and spec.name == "GetJointLimits" and values and values[0] == 4:
            raise CommandRefused(1003)
        return values


class BlankAfterCommaRejected(Robot):
    """SetIoSim with a blank after a comma is answered [1002] (§3.1.3: arguments are "separated by
    commas and spaces (optional)"). The fixed blank case uses SetRealTimeMonitoring only."""

    def handle_text(self, text: str, command: Command) -> None:
        if command.name == "SetIoSim" and ", " in text:
            self.reply(1002, command_text=text)
            return
        super().handle_text(text, command)


class CheckpointMaxRefused(Robot):
    """SetCheckpoint(8000) is refused with [1003]: the range check excludes MC › SetCheckpoint's upper
    bound (1–8000). The fixed cases use ids from 7001 up, one per checkpoint, and never reach 8000."""

    def validate_arguments(self, spec: CommandSpec | None, args: tuple[str, ...]) -> tuple[Value, ...]:
        values = super().validate_arguments(spec, args)
        if spec is not None and spec.name == "SetCheckpoint" and values and values[0] == 8000:
            raise CommandRefused(1003)
        return values


class LfAfterNulDropped(Emulator):
    """In one write, a command ended by LF after one ended by NUL is dropped: the reader picks the
    terminator of a write from its first frame (§3: an end-of-line may replace the NUL,
    PROTO-TERMINATOR-EOL). The fixed LF cases send one command per write."""

    def control_opened(self, connection: ControlConnection) -> None:
        super().control_opened(connection)
        receive = connection.codec.receive_data

        def per_write(data: bytes) -> None:
            first = data.find(b"\x00")
            if first < 0:
                receive(data)
                return
            kept = [data[: first + 1]]
            pieces = re.split(rb"(\x00|\r?\n)", data[first + 1 :])
            for text, end in zip(pieces[0::2], [*pieces[1::2], b""], strict=True):
                if end in (b"\n", b"\r\n"):
                    continue  # the end-of-line frame of a NUL write: lost
                kept.append(text + end)
            receive(b"".join(kept))

        connection.codec.receive_data = per_write  # type: ignore[method-assign]


@dataclass(frozen=True)
class GeneratedMutant:
    """A broken emulator, the generated case that catches it and the requirement it deviates on."""

    name: str
    config: dict[str, Any]
    case: str
    requirement: str

    @property
    def description(self) -> str:
        broken = next(iter(self.config.values()))
        return (getattr(broken, "__doc__", "") or "").strip()


GENERATED_MUTANTS: tuple[GeneratedMutant, ...] = (
    GeneratedMutant(
        "joint-limits-query-off-by-one",
        {"robot_class": JointLimitsQueryOffByOne},
        "GEN-VALID/instantaneous",
        "CMD-GetJointLimits",
    ),
    GeneratedMutant(
        "blank-after-comma-rejected",
        {"robot_class": BlankAfterCommaRejected},
        "GEN-VALID/instantaneous",
        "CMD-SetIoSim",
    ),
    GeneratedMutant(
        "lf-after-nul-dropped",
        {"emulator_class": LfAfterNulDropped},
        "GEN-FRAMES",
        "PROTO-TERMINATOR-EOL",
    ),
    GeneratedMutant(
        "checkpoint-max-refused",
        {"robot_class": CheckpointMaxRefused},
        "GEN-CHECKPOINT",
        "CMD-SetCheckpoint",
    ),
)


class AllGeneratedOnlyBugs(JointLimitsQueryOffByOne, BlankAfterCommaRejected, CheckpointMaxRefused):
    """Every bug above at once: what the fixed suite is run against (one run instead of one per bug)."""
