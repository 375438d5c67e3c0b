"""The bundled reference emulator as a run's target (``run`` without ``--target``, the plugin, mutants)."""

from __future__ import annotations

import contextlib
from collections.abc import Iterator
from typing import Any

from conformance.engine import Target, describe_error


class UsageError(Exception):
    """A problem with what the user asked for or with what the run needs: one line on stderr, exit 2."""


@contextlib.contextmanager
def bundled_emulator(**config: Any) -> Iterator[Target]:
    """The reference emulator on free loopback ports, as the run's target. ``config`` overrides
    :class:`EmulatorConfig` fields (e.g. a mutant's ``robot_class``). A start failure is a
    :class:`UsageError` (one line, exit 2), not a traceback. The emulator is imported here, when a run
    needs it: a run against ``--target`` and the plugin's start-up do not load it."""
    from conformance.emulator import EmulatorConfig, EmulatorThread

    settings: dict[str, Any] = {"host": "127.0.0.1", "control_port": 0, "monitor_port": 0, "stimulus_port": 0}
    emulator = EmulatorThread(EmulatorConfig(**(settings | config)))
    try:
        emulator.start()
    except Exception as error:
        raise UsageError(f"cannot start the bundled emulator: {describe_error(error)}") from None
    try:
        yield Target(
            host=emulator.host,
            control_port=emulator.control_port,
            monitor_port=emulator.monitor_port,
            stimulus_port=emulator.stimulus_port,
            emulated=True,
        )
    finally:
        emulator.stop()
