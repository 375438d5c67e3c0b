"""Benchmark of the emulator's monitoring period (not a test; performance goals live here).

Measures the period between consecutive [2230] end-of-cycle messages as seen by monitoring clients, at
the default interval (0.015 s) and at 1 ms, with 1 and with 50 clients, and prints a table: mean period
error (goal < 1 % at the default) and p99 jitter (|period - interval|, goal < 2 ms at the default).

Reading the two jitter columns: "p99 jitter" is what the clients see (the emulator's schedule plus
delivery and this process's own wake-ups); "p99 t jitter" comes from the [2230][t] timestamps, i.e. when
the emulator's cycle actually ran. When both are close, the jitter is the emulator's (timer lateness,
the machine's other load); when only the first is high, it is delivery or this client process. The
floor of ~0.8 ms is the selector's 1 ms timeout resolution (epoll rounds the wait up to whole ms).

    python bench/monitoring_period.py [--seconds 3]
"""

from __future__ import annotations

import argparse
import itertools
import os
import re
import selectors
import socket
import statistics
import subprocess
import sys
import time
from pathlib import Path
from typing import NamedTuple

REPO = Path(__file__).resolve().parents[1]
END_OF_CYCLE = b"[2230]["


class EmulatorProcess:
    """``meca-conformance emulate`` in its own process, so the clients here do not share its GIL."""

    def __init__(self) -> None:
        env = dict(os.environ, PYTHONPATH=str(REPO) + os.pathsep + os.environ.get("PYTHONPATH", ""))
        command = [
            sys.executable,
            "-m",
            "conformance",
            "emulate",
            "--control-port",
            "0",
            "--monitor-port",
            "0",
        ]
        command += ["--stimulus-port", "0"]
        self.process = subprocess.Popen(command, stdout=subprocess.PIPE, text=True, env=env)
        assert self.process.stdout is not None
        line = self.process.stdout.readline()
        match = re.search(r"control (\d+), monitoring (\d+)", line)
        if match is None:
            self.process.kill()
            raise RuntimeError(f"the emulator did not start: {line!r}")
        self.control_port, self.monitor_port = int(match.group(1)), int(match.group(2))

    def set_interval(self, interval: float) -> socket.socket:
        control = socket.create_connection(("127.0.0.1", self.control_port))
        control.sendall(f"SetMonitoringInterval({interval})\0".encode())
        data = b""
        while b"[2085]" not in data and b"[1003]" not in data:
            data += control.recv(4096)
        return control

    def close(self) -> None:
        self.process.terminate()
        self.process.wait(10)


class Row(NamedTuple):
    mean_period: float  # s, between arrivals of [2230] at the clients
    mean_error: float  # % of the interval
    p99_arrival_jitter: float  # ms, |period - interval| at the clients (includes delivery)
    p99_timestamp_jitter: float  # ms, from the [2230][t] timestamps (the emulator's own schedule)
    cycles: int


def measure(interval: float, clients: int, seconds: float) -> Row:
    """Period statistics over every client's [2230] arrivals and timestamps."""
    emulator = EmulatorProcess()
    control = emulator.set_interval(interval)
    try:
        selector = selectors.DefaultSelector()
        buffers: dict[socket.socket, bytes] = {}
        arrivals: dict[socket.socket, list[float]] = {}
        stamps: dict[socket.socket, list[float]] = {}
        for _ in range(clients):
            sock = socket.create_connection(("127.0.0.1", emulator.monitor_port))
            sock.setblocking(False)
            selector.register(sock, selectors.EVENT_READ)
            buffers[sock] = b""
            arrivals[sock] = []
            stamps[sock] = []
        warmup_end = time.monotonic() + 0.3
        end = warmup_end + seconds
        while time.monotonic() < end:
            for key, _ in selector.select(timeout=0.1):
                sock = key.fileobj
                assert isinstance(sock, socket.socket)
                data = sock.recv(1 << 16)
                now = time.monotonic()
                buffer = buffers[sock] + data
                *frames, buffers[sock] = buffer.split(b"\0")
                if now >= warmup_end:
                    for frame in frames:
                        if frame.startswith(END_OF_CYCLE):
                            arrivals[sock].append(now)
                            stamps[sock].append(int(frame[len(END_OF_CYCLE) : -1]) / 1e6)
        periods: list[float] = []
        stamped: list[float] = []
        for sock, times in arrivals.items():
            periods.extend(b - a for a, b in itertools.pairwise(times))
            stamped.extend(b - a for a, b in itertools.pairwise(stamps[sock]))
            selector.unregister(sock)
            sock.close()
    finally:
        control.close()
        emulator.close()
    if not periods or not stamped:
        return Row(float("nan"), float("nan"), float("nan"), float("nan"), 0)
    mean = statistics.fmean(periods)
    return Row(
        mean,
        100.0 * abs(mean - interval) / interval,
        _p99_jitter(periods, interval) * 1000.0,
        _p99_jitter(stamped, interval) * 1000.0,
        len(periods) // clients,
    )


def _p99_jitter(periods: list[float], interval: float) -> float:
    jitter = sorted(abs(p - interval) for p in periods)
    return jitter[min(len(jitter) - 1, int(0.99 * len(jitter)))]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0] if __doc__ else None)
    parser.add_argument("--seconds", type=float, default=3.0, help="measuring time per row")
    args = parser.parse_args()
    header = ("interval", "clients", "cycles", "mean period", "mean error", "p99 jitter", "p99 t jitter")
    widths = (9, 7, 7, 12, 11, 11, 13)
    print(" ".join(f"{name:>{width}}" for name, width in zip(header, widths, strict=True)))
    for interval, clients in ((0.015, 1), (0.015, 50), (0.001, 1), (0.001, 50)):
        row = measure(interval, clients, args.seconds)
        print(
            f"{interval * 1000:>7.1f}ms {clients:>7} {row.cycles:>7} {row.mean_period * 1000:>10.3f}ms "
            f"{row.mean_error:>10.2f}% {row.p99_arrival_jitter:>9.3f}ms {row.p99_timestamp_jitter:>11.3f}ms"
        )
    print("goal at the default interval: mean error < 1 %, p99 jitter < 2 ms")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
