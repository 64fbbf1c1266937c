"""``python -m mapless.cli``."""

import sys

from . import main

sys.exit(main())
