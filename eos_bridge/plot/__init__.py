"""The thesis's figures of one episode: the agent execution profile (Figures 26, 29,
43, 44), the snapshots of the hand (Figures 25, 28) and the contact-position map.

matplotlib is imported only when a figure is drawn.
"""

from .episode import contact_map_figure, execution_profile, plot_episode, snapshots

__all__ = ["plot_episode", "execution_profile", "snapshots", "contact_map_figure"]
