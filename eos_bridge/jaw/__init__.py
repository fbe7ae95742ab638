"""The second EOS of the thesis (Chapter 6): choosing rotary pin discs for a
reconfigurable jaw gripper.

:func:`run_jaw` runs the jaw gripper's agents on one face (Tables 15-17's faces, or a
polygon of a user's own from :func:`face_from_vertices`) and returns a :class:`JawRun`.
"""

from .faces import face_from_vertices, face_shape
from .gripper import ALL_FACES, FACES, THESIS, DualJawRun, JawRun, run_jaw

__all__ = ["run_jaw", "JawRun", "DualJawRun", "FACES", "ALL_FACES",
           "THESIS", "face_from_vertices", "face_shape"]
