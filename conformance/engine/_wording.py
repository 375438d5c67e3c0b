"""How the engine words what it saw, for reports and the console: a received message, a requirement's
section, and text from the endpoint made safe to print."""

from __future__ import annotations

from typing import Any

#: Terminal control characters an endpoint's text may carry (ANSI escapes, bells): never printed raw.
_CONTROL = {code: f"\\x{code:02x}" for code in [*range(0x00, 0x20), 0x7F] if code != 0x0A}


def printable(text: str) -> str:
    """``text`` with every control character but the newline escaped, so an endpoint cannot drive the
    terminal it is printed on."""
    return text.translate(_CONTROL)


def shown_message(received: Any) -> str:
    """A received message as a report shows it: ``[2007][0,0,…]`` (cut short), or its raw bytes."""
    code, body = getattr(received, "code", None), getattr(received, "body", None)
    text = f"[{code:04d}][{body}]" if isinstance(code, int) else repr(getattr(received, "raw", b"")[:60])
    return text if len(text) <= 80 else text[:77] + "..."


def requirement_section(specs: Any, requirement: str, default: str = "") -> str:
    """The manual section of ``requirement`` in ``specs`` (``default`` when the specs do not list it)."""
    found = getattr(specs, "requirements", {}).get(requirement)
    return str(getattr(found, "section", default)) if found is not None else default
