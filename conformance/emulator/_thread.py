"""An emulator on a background thread, for tests and for ``meca-conformance run`` without --target."""

from __future__ import annotations

import asyncio
import threading
from types import TracebackType

from conformance.emulator._config import EmulatorConfig
from conformance.emulator._server import Emulator


class EmulatorThread:
    """Runs an :class:`Emulator` on its own event loop; ``start()`` returns once the ports are bound.

    >>> with EmulatorThread(EmulatorConfig()) as emulator:   # doctest: +SKIP
    ...     connect(("127.0.0.1", emulator.control_port))
    """

    def __init__(self, config: EmulatorConfig | None = None) -> None:
        self.config = config if config is not None else EmulatorConfig()
        self._thread: threading.Thread | None = None
        self._loop: asyncio.AbstractEventLoop | None = None
        self._ready = threading.Event()
        self._stopping: asyncio.Event | None = None
        self._error: BaseException | None = None
        self.emulator: Emulator | None = None

    @property
    def control_port(self) -> int:
        return self._require().control_port

    @property
    def monitor_port(self) -> int:
        return self._require().monitor_port

    @property
    def stimulus_port(self) -> int | None:
        return self._require().stimulus_port

    @property
    def host(self) -> str:
        return self.config.host

    @property
    def loop(self) -> asyncio.AbstractEventLoop:
        if self._loop is None:
            raise RuntimeError("emulator not started")
        return self._loop

    def _require(self) -> Emulator:
        if self.emulator is None:
            raise RuntimeError("emulator not started")
        return self.emulator

    def start(self, timeout: float = 10.0) -> tuple[int, int, int | None]:
        """Start the thread; returns (control, monitoring, stimulus) ports. Raises what start() raised."""
        if self._thread is not None:
            raise RuntimeError("already started")
        self._thread = threading.Thread(target=self._run, name="mcs500-emulator", daemon=True)
        self._thread.start()
        if not self._ready.wait(timeout):
            raise TimeoutError("the emulator did not start in time")
        if self._error is not None:
            self._thread.join(timeout)
            raise self._error
        return (self.control_port, self.monitor_port, self.stimulus_port)

    def _run(self) -> None:
        loop = asyncio.new_event_loop()
        self._loop = loop
        try:
            loop.run_until_complete(self._serve())
        finally:
            loop.close()

    async def _serve(self) -> None:
        emulator_class = self.config.emulator_class or Emulator
        self._stopping = asyncio.Event()
        try:
            self.emulator = emulator_class(self.config)
            await self.emulator.start()
        except BaseException as error:
            self._error = error
            self._ready.set()
            return
        self._ready.set()
        try:
            await self._stopping.wait()
        finally:
            await self.emulator.stop()

    def call(self, function: object, *args: object) -> None:
        """Run ``function(*args)`` on the emulator's loop (thread-safe)."""
        if not callable(function):
            raise TypeError("not callable")
        self.loop.call_soon_threadsafe(function, *args)

    def stop(self, timeout: float = 10.0) -> None:
        thread, self._thread = self._thread, None
        if thread is None:
            return
        loop, stopping = self._loop, self._stopping
        if loop is not None and stopping is not None and not loop.is_closed():
            try:
                loop.call_soon_threadsafe(stopping.set)
            except RuntimeError:
                pass
        thread.join(timeout)

    def __enter__(self) -> EmulatorThread:
        self.start()
        return self

    def __exit__(
        self, exc_type: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None
    ) -> None:
        self.stop()
