"""``meca-conformance emulate``: serve the reference emulator until Ctrl-C or SIGTERM."""

from __future__ import annotations

import argparse
import asyncio
import errno
import gc
import signal
import sys
from pathlib import Path

from conformance.emulator._config import DEFAULT_FIRMWARE, EmulatorConfig
from conformance.emulator._server import Emulator
from conformance.emulator._specs import SpecsNotLoaded

EXIT_OK = 0
EXIT_USAGE = 2


def config_from_args(args: argparse.Namespace) -> EmulatorConfig:
    firmware = getattr(args, "firmware", None) or DEFAULT_FIRMWARE
    parts = firmware.split(".")
    if len(parts) != 3 or not all(part.isdigit() for part in parts):
        raise ValueError(f"firmware must be X.Y.Z, not {firmware!r}")
    state_dir = getattr(args, "state_dir", None)
    specs = getattr(args, "specs", None)
    return EmulatorConfig(
        host=getattr(args, "host", "127.0.0.1"),
        control_port=int(getattr(args, "control_port", 10000)),
        monitor_port=int(getattr(args, "monitor_port", 10001)),
        stimulus_port=getattr(args, "stimulus_port", 10090),
        firmware=firmware,
        state_dir=Path(state_dir) if state_dir is not None else None,
        specs_dir=Path(specs) if specs is not None else None,
        robot=getattr(args, "robot", None),
    )


async def serve(config: EmulatorConfig, announce: bool = True) -> int:
    try:
        emulator = (config.emulator_class or Emulator)(config)
    except SpecsNotLoaded as error:  # no built-in copy of the specs to serve instead (_specs)
        sys.stderr.write(f"meca-conformance: error: {error}\n")
        return EXIT_USAGE
    try:
        await emulator.start()
    except OSError as error:
        if error.errno in (errno.EADDRINUSE, errno.EACCES) or "address already in use" in str(error).lower():
            sys.stderr.write(
                f"meca-conformance: error: cannot listen on {config.host}: port in use ({error.strerror})\n"
            )
        else:
            sys.stderr.write(f"meca-conformance: error: cannot listen on {config.host}: {error}\n")
        return EXIT_USAGE
    # Everything loaded so far (specs, modules) lives as long as the process. Freezing it keeps
    # the collector from re-scanning it: a full collection of the ~33 000 start-up objects takes ~9 ms
    # here, more than half a monitoring period (default 15 ms, §3.1.2), and would delay a cycle.
    gc.collect()
    gc.freeze()
    stop = asyncio.Event()
    loop = asyncio.get_running_loop()
    for signum in (signal.SIGINT, signal.SIGTERM):
        try:
            loop.add_signal_handler(signum, stop.set)
        except (NotImplementedError, RuntimeError):
            pass
    if announce:
        stimulus = f", stimulus {emulator.stimulus_port}" if emulator.stimulus_port is not None else ""
        print(
            f"{emulator.robot.spec.product_type()} emulator (firmware {config.firmware}) "
            f"listening on {config.host}: "
            f"control {emulator.control_port}, monitoring {emulator.monitor_port}{stimulus}",
            flush=True,
        )
    try:
        await stop.wait()
    finally:
        await emulator.stop()
    return EXIT_OK


def emulate_main(args: argparse.Namespace) -> int:
    """Entry point of ``meca-conformance emulate`` (docs/contracts.md, CLI dispatch)."""
    try:
        config = config_from_args(args)
    except ValueError as error:
        sys.stderr.write(f"meca-conformance: error: {error}\n")
        return EXIT_USAGE
    try:
        return asyncio.run(serve(config))
    except KeyboardInterrupt:
        return EXIT_OK
