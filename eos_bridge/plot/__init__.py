"""The thesis's figures of one episode: the agent execution profile (Figures 26, 29,
43, 44), the snapshots of the hand (Figures 25, 28), the contact-position map and a
verified grasp's contacts and forces.

matplotlib is imported only when a figure is drawn, and only by :func:`pyplot`: every
figure of the package, in any room, asks it for ``matplotlib.pyplot``.
"""

from ._pyplot import pyplot
from .episode import (PROFILE_ROWS, contact_map_figure, execution_profile, plot_episode,
                      snapshots, trace_object_term)
from .grasp import plot_grasp

__all__ = ["plot_episode", "execution_profile", "snapshots", "contact_map_figure",
           "plot_grasp", "pyplot", "PROFILE_ROWS", "trace_object_term"]
