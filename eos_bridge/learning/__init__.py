"""The learned sub-rating (Equation 24 of Section 7.2, beyond the thesis).

:mod:`.credit` assigns each finished episode's outcome back to the (agent, context)
rows of the cycles that led to it (Monte Carlo credit) and writes the table that
``--learned`` gives the agents; :mod:`.store` reads the episodes from the results
store; :mod:`.evaluate` compares the learned table with the thesis's weights on scenes
held out from the learning.
"""

from .credit import LearnError, learn_table, read_episodes, write_table
from .store import check_source, episodes_from_store, open_episodes
from .evaluate import Plan, verdict

__all__ = ["learn_table", "read_episodes", "write_table", "LearnError", "episodes_from_store",
           "open_episodes", "check_source", "Plan", "verdict"]
