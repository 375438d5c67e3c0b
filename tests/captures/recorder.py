"""A recording TCP forwarder on loopback: clients connect to it, it connects to the endpoint, and every
byte both ways goes into a synthetic capture (``pcapfile.CaptureBuilder``), as tcpdump on lo would see it."""

from __future__ import annotations

import socket
import threading
from pathlib import Path

from captures.pcapfile import CaptureBuilder, Connection


class RecordingForwarder:
    """Listen on one free port per upstream port; forward and record. ``ports[upstream] = listen port``."""

    def __init__(self, upstream_ports: list[int], host: str = "127.0.0.1") -> None:
        self.host = host
        self.builder = CaptureBuilder()
        self._lock = threading.Lock()
        self._listeners: dict[int, socket.socket] = {}
        self.ports: dict[int, int] = {}
        self._threads: list[threading.Thread] = []
        self._sockets: list[socket.socket] = []
        self._stopped = threading.Event()
        for upstream in upstream_ports:
            listener = socket.create_server((host, 0))
            listener.settimeout(0.1)
            self._listeners[upstream] = listener
            self.ports[upstream] = listener.getsockname()[1]

    def __enter__(self) -> RecordingForwarder:
        for upstream, listener in self._listeners.items():
            thread = threading.Thread(target=self._accept, args=(listener, upstream), daemon=True)
            thread.start()
            self._threads.append(thread)
        return self

    def __exit__(self, *_exc: object) -> None:
        self._stopped.set()
        for sock in self._sockets:
            try:
                sock.close()
            except OSError:
                pass
        for thread in self._threads:
            thread.join(timeout=2)
        for listener in self._listeners.values():
            listener.close()

    def write(self, path: Path, *, pcapng: bool = False) -> Path:
        with self._lock:
            return self.builder.write(path, pcapng=pcapng)

    def _accept(self, listener: socket.socket, upstream: int) -> None:
        while not self._stopped.is_set():
            try:
                client, address = listener.accept()
            except TimeoutError:
                continue
            except OSError:
                return
            server = socket.create_connection((self.host, upstream))
            self._sockets += [client, server]
            with self._lock:
                connection = self.builder.open(address[1], listener.getsockname()[1])
            for source, sink, from_client in ((client, server, True), (server, client, False)):
                thread = threading.Thread(
                    target=self._pump, args=(source, sink, from_client, connection), daemon=True
                )
                thread.start()
                self._threads.append(thread)

    def _pump(
        self, source: socket.socket, sink: socket.socket, from_client: bool, connection: Connection
    ) -> None:
        """Forward one direction; its end is that side's FIN (half close), as a TCP stack would send it."""
        while True:
            try:
                data = source.recv(65536)
            except OSError:
                data = b""
            with self._lock:
                if data:
                    self.builder.send(connection, from_client, data)
                else:
                    self.builder.fin(connection, from_client)
            if not data:
                try:
                    sink.shutdown(socket.SHUT_WR)
                except OSError:
                    pass
                return
            try:
                sink.sendall(data)
            except OSError:
                return
