from ndacatch.cli import main

raise SystemExit(main())
