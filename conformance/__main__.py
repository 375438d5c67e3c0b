"""``python -m conformance`` is the ``meca-conformance`` command."""

from conformance.cli import main

raise SystemExit(main())
