"""The suite's argument vocabulary lives in :mod:`conformance.strategies._arguments` (one place for the
fixed cases and the generated ones); the names stay importable from here."""

from conformance.strategies._arguments import (
    InvalidValue,
    example_args,
    invalid_values,
    invocation,
    number_text,
    valid_args,
    valid_value,
    wrong_arity,
)

__all__ = [
    "InvalidValue",
    "example_args",
    "invalid_values",
    "invocation",
    "number_text",
    "valid_args",
    "valid_value",
    "wrong_arity",
]
