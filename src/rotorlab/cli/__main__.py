"""``python -m rotorlab.cli``: the ``rotorlab`` command."""

import sys

from . import main

sys.exit(main())
