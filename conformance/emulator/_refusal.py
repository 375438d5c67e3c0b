"""The refusal of a command on receipt: an error code instead of its execution (Table 1)."""

from __future__ import annotations


class CommandRefused(Exception):
    """A command answered with an error code on receipt (never error mode, §3.3.1)."""

    def __init__(self, code: int, text: str | None = None) -> None:
        super().__init__(code, text)
        self.code = code
        self.text = text
