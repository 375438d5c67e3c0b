"""Benchmark of the sans-IO codec against mecademicpy 3.0.3's parser (not a test; the goals live here).

Two streams, cut in 1460-byte chunks (one Ethernet MSS):

* monitoring: 1 ms cycles of what the emulator sends with every real-time message enabled
  (``SetRealTimeMonitoring(All)``): the codes of ``Robot.periodic_codes()``, [2230][t] last; bodies are
  the emulator's shapes (timestamp in µs, then floats with 6 decimals) with values that move;
* control: a mix of control-port replies ([2007] status, [2026]/[2027], texts, checkpoints …).

For each, in the same process, messages per second of CPU time of

(a) ours: ``ClientConnection.receive_data`` + ``events`` (every pending event at once) +
    ``decode_payload`` of every body against its code's PayloadSpec from specs/codes.yaml (every field
    validated; the run fails on any issue).
    A body that conforms has its values converted when first read: the goal's figure is the verdict on
    every field; "ours, every value read" also reads ``.values`` of every message (what a client that
    uses every number pays);
(b) mecademicpy: what its receive loop (``RobotBase._rx_thread_fct_common``) does per chunk and message,
    ``decode('ascii').split('\\0')`` with the remainder, ``Message.from_string``, then
    ``tools.string_to_numbers`` of the body (its float parsing) for the messages with numbers.

Goal: ours ≥ 2 × mecademicpy and ≥ 100 000 messages/s.

    python bench/codec.py [--messages 220000] [--repeat 5]
"""

from __future__ import annotations

import argparse
import asyncio
import random
import statistics
import sys
import time
from collections.abc import Callable
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))  # the checkout's package, not an installed one

from conformance.protocol import (  # noqa: E402
    ClientConnection,
    MessageReceived,
    PayloadSpec,
    decode_payload,
    encode_message,
    format_number,
)
from conformance.spec import load_specs  # noqa: E402

CHUNK = 1460


def monitoring_codes() -> tuple[int, ...]:
    """The periodic codes of the emulator's cycle with every real-time message enabled, [2230] last."""
    from conformance.emulator import EmulatedSpec, EmulatorConfig, Robot, load_spec_set
    from conformance.emulator._state_store import StateStore

    async def codes() -> tuple[int, ...]:
        spec = EmulatedSpec(load_spec_set(None))
        robot = Robot(EmulatorConfig(), spec, StateStore(None), loop=asyncio.get_running_loop())
        robot.monitoring.realtime_codes = robot.monitoring.resolve_realtime_items(["All"])
        return tuple(code for code, _ in robot.monitoring.periodic_messages(robot.now()))

    return asyncio.run(codes())


def monitoring_stream(count: int, specs: dict[int, PayloadSpec]) -> bytes:
    rng = random.Random(2230)
    codes = monitoring_codes()
    parts: list[bytes] = []
    t = 58_675_156_984
    while len(parts) < count:
        t += 1000  # 1 ms cycle
        for code in codes:
            spec = specs[code]
            fields = [
                str(t) if kind.value == "timestamp" else format_number(rng.uniform(-360.0, 360.0), 6)
                for kind in spec.types
            ]
            parts.append(encode_message(code, ",".join(fields)))
    return b"".join(parts[:count])


CONTROL_REPLIES = [
    (2007, "1,1,0,0,0,1,1"),
    (2026, "12.500000,-40.250000,-80.000000,33.125000"),
    (2027, "190.000000,-20.500000,120.000000,45.000000"),
    (2000, "Motors activated."),
    (2002, "Homing done."),
    (3012, "End of block."),
    (3030, "7"),
    (2015, "50.000000"),
    (3004, "End of movement."),
    (2013, "0.000000,0.000000,0.000000,0.000000"),
    (1005, "The robot is not activated."),
    (2044, "1"),
]


def control_stream(count: int) -> bytes:
    return b"".join(encode_message(*CONTROL_REPLIES[i % len(CONTROL_REPLIES)]) for i in range(count))


def chunks_of(stream: bytes) -> list[bytes]:
    return [stream[i : i + CHUNK] for i in range(0, len(stream), CHUNK)]


def ours(chunks: list[bytes], specs: dict[int, PayloadSpec], read_values: bool = False) -> int:
    connection = ClientConnection()
    decoded = 0
    for chunk in chunks:
        connection.receive_data(chunk)
        for event in connection.events():
            assert isinstance(event, MessageReceived) and not event.issues, event
            message = event.message
            result = decode_payload(message.body, specs[message.code])
            if result.issues:
                raise AssertionError(f"{message}: {result.issues}")
            if read_values:
                result.values  # noqa: B018  (converted on first read)
            decoded += 1
    return decoded


def theirs_factory() -> Callable[[list[bytes]], int]:
    from mecademicpy.robot_classes import Message
    from mecademicpy.tools import string_to_numbers

    def theirs(chunks: list[bytes]) -> int:
        # RobotBase._rx_thread_fct_common, minus the socket and the queue
        decoded = 0
        remainder = ""
        for raw_responses in chunks:
            responses = raw_responses.decode("ascii").split("\0")
            if remainder != "":
                responses[0] = remainder + responses[0]
            remainder = responses[-1]
            for response in responses[:-1]:
                message = Message.from_string(response)
                data = message.data
                if data and (data[0].isdigit() or data[0] == "-"):  # numbers, not a descriptive text
                    string_to_numbers(data)
                decoded += 1
        return decoded

    return theirs


def rates(run: Callable[[], int], expected: int, repeat: int) -> list[float]:
    """Messages per second of this process's CPU time: on a shared machine the wall clock also counts
    the other processes' turns, which would make the ratio a measure of the load."""
    result = []
    for _ in range(repeat):
        start = time.process_time()
        count = run()
        elapsed = time.process_time() - start
        assert count == expected, (count, expected)
        result.append(count / elapsed)
    return result


def summary(values: list[float]) -> str:
    return f"min {min(values):>9,.0f}  median {statistics.median(values):>9,.0f}  max {max(values):>9,.0f}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--messages", type=int, default=220_000)
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    spec_set = load_specs()
    specs = {code: item.payload_spec() for code, item in spec_set.codes.items()}
    theirs = theirs_factory()
    codes = monitoring_codes()
    print(f"monitoring cycle: {len(codes)} messages, {', '.join(f'[{c}]' for c in codes)}")
    ok = True
    for name, stream in (
        ("monitoring", monitoring_stream(args.messages, specs)),
        ("control", control_stream(args.messages)),
    ):
        chunks = chunks_of(stream)
        print(f"\n{name}: {args.messages} messages, {len(stream)} bytes, {len(chunks)} chunks of {CHUNK}")
        mine: list[float] = []
        every: list[float] = []
        vendor: list[float] = []
        for _ in range(args.repeat):  # interleaved, so a load change on a shared machine hits all three
            mine += rates(lambda chunks=chunks: ours(chunks, specs), args.messages, 1)
            every += rates(lambda chunks=chunks: ours(chunks, specs, True), args.messages, 1)
            vendor += rates(lambda chunks=chunks: theirs(chunks), args.messages, 1)
        ratio = statistics.median(mine) / statistics.median(vendor)
        print(f"  ours        (msg/s) {summary(mine)}")
        every_ratio = statistics.median(every) / statistics.median(vendor)
        print(f"  ours, every value read (msg/s) {summary(every)}  ratio {every_ratio:.2f}")
        print(f"  mecademicpy (msg/s) {summary(vendor)}")
        print(f"  ratio ours/theirs (medians) {ratio:.2f}  (goal ≥ 2.00; ours ≥ 100,000 msg/s)")
        if ratio < 2.0 or statistics.median(mine) < 100_000:
            ok = False
            print(f"  goal missed: {ratio / 2.0:.0%} of the 2× goal")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
