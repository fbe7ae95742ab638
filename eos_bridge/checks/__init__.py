"""What a user gives is checked before any work: numbers against their documented
ranges (:mod:`.limits`) and output paths against what can be written (:mod:`.paths`).

Either check fails with one line naming the option and exit status 2; the outputs are
then written atomically (:func:`atomic_write`, :class:`Outputs`), so a run that fails or
is interrupted leaves no half-written file and replaces no file that was not its own.
"""

from .limits import ArgumentError, check_int, check_real, clip
from .paths import (NotReplaceable, Outputs, atomic_open, atomic_write, check_writable_dir,
                    check_writable_file, file_kind)

__all__ = ["ArgumentError", "check_int", "check_real", "clip",
           "check_writable_file", "check_writable_dir", "file_kind", "atomic_write",
           "atomic_open", "Outputs", "NotReplaceable"]
