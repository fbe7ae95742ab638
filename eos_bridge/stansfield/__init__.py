"""Stansfield's knowledge-based grasp rules (seed 001) beside the EOS.

The rules themselves are Prolog (``prolog/stansfield/``); this room runs them on the
objects the EOS grasps (:func:`episode_stansfield`), on a user's file
(:func:`file_grasp_set`), and writes the report's section comparing the two.
"""

from .rules import (check_overrides, episode_stansfield, file_grasp_set, format_grasps,
                    run_with_stansfield, stansfield_section, summary_lines)

__all__ = ["episode_stansfield", "run_with_stansfield", "file_grasp_set", "format_grasps",
           "stansfield_section", "summary_lines", "check_overrides"]
