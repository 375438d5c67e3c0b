"""The spec model: ``specs/*.yaml`` loaded with a safe loader, validated, cross-checked and typed.

``load_specs()`` gives a :class:`SpecSet` or raises :class:`SpecError`; ``lint_main`` and
``coverage_main`` implement ``meca-conformance spec lint`` and ``spec coverage`` (docs/contracts.md).
"""

from conformance.spec._crosschecks import leading_section
from conformance.spec._loader import PRIMARY_MODEL, Inspection, inspect_specs, load_specs
from conformance.spec._location import default_specs_dir
from conformance.spec._model import (
    ArgSpec,
    ChapterCommand,
    CodeSpec,
    CommandSpec,
    Erratum,
    ErratumSource,
    Expectation,
    ExpectedMessage,
    PayloadModel,
    ProtocolRule,
    ProtocolSpec,
    Range,
    Reading,
    Refusal,
    Requirement,
    RobotProfile,
    SequenceSpec,
    SpecSet,
    Step,
    command_name_of,
)
from conformance.spec._problems import RULES, Problem, SpecError
from conformance.spec._reports import coverage_lines, coverage_main, lint_main
from conformance.spec._vocabulary import (
    CATEGORIES,
    ERROR_MODES,
    EXECUTIONS,
    FIELD_TYPES,
    PERSISTENCES,
    PORTS,
    REQUIRES,
    ROBOT_MODELS,
    SAFETY_SECTIONS,
    STATUS_FIELDS,
    STIMULUS_COMMANDS,
    TABLES,
)

__all__ = [
    "CATEGORIES",
    "ERROR_MODES",
    "EXECUTIONS",
    "FIELD_TYPES",
    "PERSISTENCES",
    "PORTS",
    "PRIMARY_MODEL",
    "REQUIRES",
    "ROBOT_MODELS",
    "RULES",
    "SAFETY_SECTIONS",
    "STATUS_FIELDS",
    "STIMULUS_COMMANDS",
    "TABLES",
    "ArgSpec",
    "ChapterCommand",
    "CodeSpec",
    "CommandSpec",
    "Erratum",
    "ErratumSource",
    "Expectation",
    "ExpectedMessage",
    "Inspection",
    "PayloadModel",
    "Problem",
    "ProtocolRule",
    "ProtocolSpec",
    "Range",
    "Reading",
    "Refusal",
    "Requirement",
    "RobotProfile",
    "SequenceSpec",
    "SpecError",
    "SpecSet",
    "Step",
    "command_name_of",
    "coverage_lines",
    "coverage_main",
    "default_specs_dir",
    "inspect_specs",
    "leading_section",
    "lint_main",
    "load_specs",
]
