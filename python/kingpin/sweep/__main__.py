"""``python -m kingpin.sweep PLAN.toml``: the console script ``kingpin-sweep``."""

import sys

from .cli import main

sys.exit(main())
