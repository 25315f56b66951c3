"""``python -m seatfem.cli``: the same as the ``seatfem`` command."""

from seatfem.cli import main

raise SystemExit(main())
