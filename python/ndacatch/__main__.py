"""`python -m ndacatch`: the `ndacatch` command line."""

from ndacatch.cli import main

raise SystemExit(main())
