"""Problems found in a spec directory, the exception that carries them, and the named lint rules."""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from types import MappingProxyType

# Every rule the loader and the linter apply, with what it guards. A problem always names one of these,
# so that a user can look the rule up and a test can prove that each one fires (tests/spec).
RULES: Mapping[str, str] = MappingProxyType(
    {
        "file-missing": "every spec file exists (codes, commands, safety, protocol, errata, states, "
        "robots/mcs500)",
        "yaml-syntax": "every file parses as YAML with the safe loader",
        "duplicate-key": "no mapping in a YAML file repeats a key (YAML would silently keep the last one)",
        "schema": "every file validates against its JSON Schema in specs/schema/",
        "unique-ids": "no requirement id appears twice, within a file or across files",
        "unique-names": "no command name appears twice in commands.yaml",
        "unique-codes": "no code appears twice in codes.yaml",
        "id-format": "code ids are CODE-<code> and command ids CMD-<name> (docs/contracts.md)",
        "spec-version": "every file that states spec_version states the same one",
        "code-exists": "every code named in commands.yaml and safety.yaml has an entry in codes.yaml",
        "command-exists": "every command named by codes, readbacks and sequence steps has an entry",
        "producers-agree": "a command's success reply names the command among the code's producers",
        "errata-exists": "every errata reference names an entry of errata.yaml",
        "affects-exists": "every requirement id an erratum affects exists",
        "robot-model": "robots/<model>.yaml states model: <model> (profile keys resolve by file name)",
        "robot-joints": "a profile's joint_order names each of its joints once and joint_count is its length",
        "profile-ref": "every argument profile key resolves to a range in robots/<model>.yaml",
        "range-agrees-with-profile": "a literal min/max of an argument equals the profile's bound",
        "chapter-commands-covered": "each command named in protocol.yaml chapter_commands has an entry",
        "chapter-sections-covered": "every section 3.3.1-3.3.11 has a safety sequence",
        "monitoring-flags": "Table 3 entries have chg/opt/prd (§3.2.3), entries outside Table 3 have none",
        "payload-shape": "payload types match fields one for one; values name fields; repeat rules hold",
        "stimulus-known": "every stimulus is a command of the stimulus port (docs/contracts.md)",
        "needs-declared": "a sequence that uses a stimulus lists it in needs",
        "sequence-payload-fits": "a payload a safety step expects fits its code's payload in codes.yaml",
        "since-step-earlier": "since_step names this or an earlier step; connection and motion only in steps",
        "states-commands-covered": "states.yaml names every command of commands.yaml once (by a group or "
        "an entry)",
        "states-stimuli-covered": "states.yaml has a rule for every stimulus-port command, one per argument",
        "states-variables-documented": "every states.yaml variable is a documented field: a code's payload "
        "field, a code, or a command's argument",
        "states-references": "states.yaml names declared variables, guards, commands, arguments and codes, "
        "each declared once, with values the variable takes",
        "states-agree-with-commands": "a command's guards state its commands.yaml requires, with a code "
        "among its errors (or emits) unless the page leaves it open",
        "states-agree-with-safety": "run through the model, safety.yaml's refused codes and status fields "
        "are what states.yaml gives",
    }
)


@dataclass(frozen=True)
class Problem:
    """One thing wrong with the specs: where (file, entry), which rule, and what."""

    file: str  # path relative to the spec directory, e.g. "commands.yaml" or "robots/mcs500.yaml"
    entry: str  # the entry's id (or name/code), "codes[3]" when it has none, "-" for the whole file
    rule: str  # a key of RULES
    message: str

    def __str__(self) -> str:
        return f"{self.file}: {self.entry}: {self.rule}: {self.message}"


class SpecError(Exception):
    """The specs do not load: the first problem, with every problem found in ``problems``."""

    def __init__(
        self, file: str, entry: str, rule: str, message: str, problems: Iterable[Problem] = ()
    ) -> None:
        self.file = file
        self.entry = entry
        self.rule = rule
        self.message = message
        first = Problem(file, entry, rule, message)
        self.problems: tuple[Problem, ...] = tuple(problems) or (first,)
        super().__init__(str(first))

    @classmethod
    def from_problems(cls, problems: Iterable[Problem]) -> SpecError:
        found = tuple(problems)
        if not found:
            raise ValueError("a SpecError needs at least one problem")
        first = found[0]
        return cls(first.file, first.entry, first.rule, first.message, found)
