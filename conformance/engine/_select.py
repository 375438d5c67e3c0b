"""``--select EXPR``: which cases run.

``EXPR`` is a comma-separated list of terms; a case is selected when any term matches. A term is a
pytest ``-k``-style keyword expression (``and``, ``or``, ``not``, parentheses) over words; a word with a
glob character (``*?[``) matches the case id as a glob, any other word matches when it is a substring of
the case id, title, a requirement id or a marker (case-insensitive). So ``CMD-SetJointVel``,
``CMD-Get*``, ``monitoring and not motion`` and ``SEQ-ESTOP,CODE-3001`` all work.
"""

from __future__ import annotations

import fnmatch
import re
from collections.abc import Callable, Sequence

from conformance.engine._case import Case

_TOKEN = re.compile(r"\s*(\(|\)|[^\s()]+)")
_KEYWORDS = frozenset({"and", "or", "not"})


class SelectionError(ValueError):
    """The expression cannot be parsed; the message is one line for stderr."""


Matcher = Callable[[Case], bool]


def _word_matcher(word: str) -> Matcher:
    lowered = word.lower()
    if any(char in word for char in "*?["):
        return lambda case: fnmatch.fnmatchcase(case.id.lower(), lowered)

    def matches(case: Case) -> bool:
        names = (
            case.id,
            case.title,
            *case.requirements,
            *case.markers,
            *(m.replace("-", "_") for m in case.markers),
        )
        return any(lowered in name.lower() for name in names)

    return matches


class _Parser:
    """expr := or ; or := and ('or' and)* ; and := not ('and' not)* ; not := 'not' not | '(' or ')' | word"""

    def __init__(self, text: str) -> None:
        self.text = text
        self.tokens = _tokenize(text)
        self.position = 0

    def parse(self) -> Matcher:
        if not self.tokens:
            raise SelectionError(f"empty selection term in {self.text!r}")
        matcher = self._or()
        if self.position != len(self.tokens):
            raise SelectionError(f"unexpected {self.tokens[self.position]!r} in selection {self.text!r}")
        return matcher

    def _peek(self) -> str | None:
        return self.tokens[self.position] if self.position < len(self.tokens) else None

    def _take(self) -> str:
        token = self._peek()
        if token is None:
            raise SelectionError(f"selection {self.text!r} ends too early")
        self.position += 1
        return token

    def _or(self) -> Matcher:
        left = self._and()
        while self._peek() == "or":
            self._take()
            left = _either(left, self._and())
        return left

    def _and(self) -> Matcher:
        left = self._not()
        while self._peek() == "and":
            self._take()
            left = _both(left, self._not())
        return left

    def _not(self) -> Matcher:
        token = self._take()
        if token == "not":
            return _negation(self._not())
        if token == "(":
            inner = self._or()
            if self._take() != ")":
                raise SelectionError(f"missing ')' in selection {self.text!r}")
            return inner
        if token == ")" or token in _KEYWORDS:
            raise SelectionError(f"unexpected {token!r} in selection {self.text!r}")
        return _word_matcher(token)


def _either(first: Matcher, second: Matcher) -> Matcher:
    return lambda case: first(case) or second(case)


def _both(first: Matcher, second: Matcher) -> Matcher:
    return lambda case: first(case) and second(case)


def _negation(inner: Matcher) -> Matcher:
    return lambda case: not inner(case)


def _tokenize(text: str) -> list[str]:
    tokens: list[str] = []
    position = 0
    while position < len(text):
        match = _TOKEN.match(text, position)
        if match is None:
            break  # only trailing blanks are left
        tokens.append(match.group(1))
        position = match.end()
    return tokens


def compile_selection(expression: str) -> Matcher:
    """A predicate over cases for ``expression`` (raises :class:`SelectionError`)."""
    terms = [term for term in expression.split(",") if term.strip()]
    if not terms:
        raise SelectionError(f"empty selection {expression!r}")
    matchers = [_Parser(term).parse() for term in terms]
    return lambda case: any(matcher(case) for matcher in matchers)


def select_cases(cases: Sequence[Case], expression: str | None) -> list[Case]:
    if expression is None:
        return list(cases)
    matcher = compile_selection(expression)
    return [case for case in cases if matcher(case)]
