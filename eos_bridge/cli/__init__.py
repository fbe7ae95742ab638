"""The ``eos`` command: every subcommand's parser, its checks and its dispatch.

:func:`main` parses the command line, checks every input before any work (one line
and exit status 2 for what is wrong) and calls the room that does the work.
"""

from ._main import main

__all__ = ["main"]
