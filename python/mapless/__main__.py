"""``python -m mapless`` is the ``mapless`` command."""

import sys

from .cli import main

sys.exit(main())
