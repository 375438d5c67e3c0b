"""Where the spec directory is: in the checkout the package was imported from, or inside the package.

setup.py ships the repository's ``specs/`` in the wheel as ``conformance/_specs``. A checkout (also an
editable install) has no ``_specs`` but has ``specs/`` next to the package; there the checkout's files
are the ones being edited, so they win whenever the package itself is imported from that checkout.
"""

from __future__ import annotations

from pathlib import Path

import conformance

_PACKAGE_DIR = Path(conformance.__file__).resolve().parent


def _checkout_specs(package_dir: Path) -> Path | None:
    root = package_dir.parent
    # A checkout has its packaging files beside the package; a site-packages directory does not.
    if (root / "specs").is_dir() and (root / "pyproject.toml").is_file():
        return root / "specs"
    return None


def default_specs_dir(package_dir: Path | None = None) -> Path:
    """The ``specs/`` directory the suite ships with (``package_dir`` is for tests)."""
    package = package_dir if package_dir is not None else _PACKAGE_DIR
    checkout = _checkout_specs(package)
    if checkout is not None:
        return checkout
    packaged = package / "_specs"
    if packaged.is_dir():
        return packaged
    # Neither exists: name the checkout location, so that the linter's "file-missing" line says where
    # it looked.
    return package.parent / "specs"


def schema_dir() -> Path:
    """The suite's own JSON Schemas (the model is written against these, see _schema)."""
    return default_specs_dir() / "schema"
