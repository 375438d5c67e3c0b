"""Persistent settings of the emulated robot (§3.1.5 Default values).

"Certain parameter values are persistent: they have manufacturer's default values, but the changes you
make to these are written on an SD drive and persist even if you power off the robot." The emulator's
SD drive is one JSON file under ``--state-dir``; without a state dir the values live in memory only.
"""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path

JsonValue = None | bool | int | float | str | list["JsonValue"] | dict[str, "JsonValue"]

STATE_FILE_NAME = "mcs500-emulator-state.json"


class StateStore:
    """Key/value store of persistent settings, written atomically after every change."""

    def __init__(self, state_dir: Path | None) -> None:
        self._path = state_dir / STATE_FILE_NAME if state_dir is not None else None
        self._values: dict[str, JsonValue] = {}
        if self._path is not None and self._path.exists():
            try:
                loaded = json.loads(self._path.read_text(encoding="utf-8"))
            except (OSError, ValueError):
                loaded = {}
            if isinstance(loaded, dict):
                self._values = {str(key): value for key, value in loaded.items()}

    @property
    def path(self) -> Path | None:
        return self._path

    def get(self, key: str) -> JsonValue:
        return self._values.get(key)

    def __contains__(self, key: str) -> bool:
        return key in self._values

    def items(self) -> list[tuple[str, JsonValue]]:
        return list(self._values.items())

    def set(self, key: str, value: JsonValue) -> None:
        self._values[key] = value
        self._write()

    def delete(self, key: str) -> None:
        if self._values.pop(key, None) is not None:
            self._write()

    def _write(self) -> None:
        if self._path is None:
            return
        self._path.parent.mkdir(parents=True, exist_ok=True)
        fd, temporary = tempfile.mkstemp(prefix=".state-", dir=self._path.parent)
        try:
            with os.fdopen(fd, "w", encoding="utf-8") as handle:
                json.dump(self._values, handle, indent=1, sort_keys=True)
            os.replace(temporary, self._path)
        except BaseException:
            Path(temporary).unlink(missing_ok=True)
            raise
