"""``python -m eos_bridge.cli``: the ``eos`` command."""

import sys

from ._main import main

sys.exit(main())
