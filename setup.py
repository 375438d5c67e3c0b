"""Packaging glue: ships the repository's ``specs/`` inside the wheel as ``conformance/_specs``.

Everything else is in pyproject.toml; setuptools has no declarative way to map a directory outside the
package tree into it.
"""

from setuptools import find_packages, setup

SPEC_PACKAGES = [
    "conformance._specs",
    "conformance._specs.robots",
    "conformance._specs.schema",
    "conformance._transcripts",
]

setup(
    packages=[*find_packages(include=["conformance", "conformance.*"]), *SPEC_PACKAGES],
    package_dir={
        "conformance._specs": "specs",
        "conformance._specs.robots": "specs/robots",
        "conformance._specs.schema": "specs/schema",
        "conformance._transcripts": "fixtures/transcripts",
    },
    package_data={
        "conformance": ["py.typed"],
        "conformance.reporting": ["*.json"],
        "conformance.transcripts": ["*.json"],
        "conformance._transcripts": ["*.yaml"],
        "conformance._specs": ["*.yaml", "*.md"],
        "conformance._specs.robots": ["*.yaml"],
        "conformance._specs.schema": ["*.json"],
    },
)
