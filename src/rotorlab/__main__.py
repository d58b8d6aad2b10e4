"""``python -m rotorlab``: the ``rotorlab`` command."""

import sys

from .cli import main

sys.exit(main())
