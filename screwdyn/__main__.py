"""``python -m screwdyn``: the same command line as the ``screwdyn`` script."""

from screwdyn.cli import main

raise SystemExit(main())
