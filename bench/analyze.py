"""Benchmark of ``meca-conformance analyze`` against tshark on the same capture (not a test).

Generates a synthetic capture on 127.0.0.1 of at least 100 000 packets: one monitoring connection whose
every 1 ms cycle (the emulator's default periodic set, taken from a running emulator, timestamps moving)
is one TCP segment followed by the client's ACK every other segment, plus a control connection with
GetStatusRobot / GetJointVel exchanges. Then times, on that file,

(a) ``python3 -m conformance analyze FILE`` (reading, reassembly and judging both sides, report written);
(b) when tshark is installed (``apt-get install tshark``; never installed in CI): ``tshark -r FILE -q
    -z follow,tcp,raw,N`` for each of the two TCP streams (what tshark needs to hand out each stream's
    reassembled bytes), and ``tshark -r FILE -T fields -e tcp.stream -e tcp.payload`` (one pass).

Goal: analyze no slower than tshark's stream extraction.

    python3 bench/analyze.py [--packets 100000] [--keep FILE]
"""

from __future__ import annotations

import argparse
import os
import platform
import re
import resource
import shutil
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path[:0] = [str(ROOT), str(ROOT / "tests")]

from captures.pcapfile import ACK, CaptureBuilder, tcp_frame  # noqa: E402

from conformance.emulator import EmulatorConfig, EmulatorThread  # noqa: E402


def emulator_cycle() -> list[bytes]:
    """One monitoring cycle of the emulator's default set (messages without their NUL, [2230] last)."""
    thread = EmulatorThread(EmulatorConfig())
    thread.start()
    try:
        with socket.create_connection(("127.0.0.1", thread.monitor_port), timeout=5) as sock:
            data = b""
            while data.count(b"[2230]") < 3:
                data += sock.recv(65536)
    finally:
        thread.stop()
    frames = data.split(b"\x00")
    ends = [i for i, frame in enumerate(frames) if frame.startswith(b"[2230]")]
    return frames[ends[0] + 1 : ends[1] + 1]


_STAMP = re.compile(rb"^(\[\d{4}\]\[)(\d+)")


def build_capture(path: Path, packets: int) -> int:
    cycle = emulator_cycle()
    builder = CaptureBuilder()
    monitor = builder.open(41001, 10001)
    control = builder.open(41000, 10000)
    builder.send(control, False, b"[3000][Connected to MCS500 R1 v11.1.4]\x00")
    builder.send(control, True, b"ActivateRobot()\x00")  # GetJointVel needs the robot activated
    builder.send(control, False, b"[2000][Motors activated.]\x00")
    builder.send(monitor, False, b"[3000][Connected to MCS500 R1 v11.1.4]\x00")
    stamp = 1_000_000
    exchanges = (
        (b"GetStatusRobot()\x00", b"[2007][1,1,0,0,0,1,1]\x00"),
        (b"GetJointVel()\x00", b"[2152][25.000]\x00"),
    )
    n = 0
    while len(builder.packets) < packets:
        stamp += 1000  # a 1 ms monitoring interval, in µs (RC › SetMonitoringInterval)
        body = b"".join(_STAMP.sub(rb"\g<1>" + str(stamp).encode(), frame) + b"\x00" for frame in cycle)
        builder.send(monitor, False, body)
        n += 1
        if n % 2 == 0:
            builder.raw(tcp_frame(41001, 10001, monitor.client_seq, monitor.server_seq, ACK))
        if n % 50 == 0:
            command, reply = exchanges[(n // 50) % 2]
            builder.send(control, True, command)
            builder.send(control, False, reply)
    builder.close(control)
    builder.close(monitor)
    builder.write(path)
    return len(builder.packets)


#: CPU seconds (user + system) of the children waited for so far: the machine may be shared, so the CPU
#: time is printed beside the wall time (a loaded machine stretches the wall time, not the CPU time).
def _children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


CPU: dict[str, float] = {}


def timed(command: list[str]) -> tuple[float, subprocess.CompletedProcess[bytes]]:
    started, cpu = time.perf_counter(), _children_cpu()
    done = subprocess.run(command, capture_output=True, check=False)
    CPU["last"] = _children_cpu() - cpu
    return time.perf_counter() - started, done


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0] if __doc__ else None)
    parser.add_argument("--packets", type=int, default=100_000)
    parser.add_argument("--keep", type=Path, default=None, help="write the capture here and keep it")
    args = parser.parse_args(argv)
    workdir = Path(tempfile.mkdtemp(prefix="bench-analyze-"))
    capture = args.keep or workdir / "bench.pcap"
    count = build_capture(capture, args.packets)
    size = capture.stat().st_size
    print(f"capture: {count} packets, {size / 1e6:.1f} MB ({capture})")
    ours, done = timed(
        [
            sys.executable,
            "-m",
            "conformance",
            "analyze",
            str(capture),
            "--report-dir",
            str(workdir / "report"),
        ]
    )
    ours_cpu = CPU["last"]
    print(f"analyze: {ours:.2f} s, CPU {ours_cpu:.2f} s (exit {done.returncode})")
    if done.returncode != 0:
        sys.stderr.write(done.stdout.decode()[-2000:] + done.stderr.decode()[-2000:])
    tshark = shutil.which("tshark")
    if tshark is None:
        print("tshark: not installed (apt-get install tshark) — no comparison")
        return 0 if done.returncode == 0 else 1
    follow = follow_cpu = 0.0
    for stream in (0, 1):
        seconds, _ = timed([tshark, "-r", str(capture), "-q", "-z", f"follow,tcp,raw,{stream}"])
        follow += seconds
        follow_cpu += CPU["last"]
    fields, _ = timed([tshark, "-r", str(capture), "-T", "fields", "-e", "tcp.stream", "-e", "tcp.payload"])
    fields_cpu = CPU["last"]
    print(
        f"tshark follow,tcp,raw (2 streams): {follow:.2f} s, CPU {follow_cpu:.2f} s   "
        f"ratio analyze/tshark {ours / follow:.2f} (CPU {ours_cpu / follow_cpu:.2f})"
    )
    print(
        f"tshark -T fields tcp.payload:      {fields:.2f} s, CPU {fields_cpu:.2f} s   "
        f"ratio analyze/tshark {ours / fields:.2f} (CPU {ours_cpu / fields_cpu:.2f})"
    )
    print(f"machine: {platform.machine()} {os.cpu_count()} CPU, Python {platform.python_version()}")
    return 0 if done.returncode == 0 else 1


if __name__ == "__main__":
    raise SystemExit(main())
