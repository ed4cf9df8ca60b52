"""``python -m hp67``."""

from .interfaces.cli import main

raise SystemExit(main())
