"""How good a final grasp is, beyond the thesis's own test.

:mod:`.measures` computes the classical measures of the three contacts (the grasp
matrix, the Ferrari-Canny epsilon, Li's angle, the thesis's Equation 22 test);
:mod:`.acceptance` decides with them whether the controller accepts a grasp
(the ``closure`` setting); :mod:`.physics` drops the grasp into MuJoCo and sees whether
it holds.  The reproduction report's sections on them are
:mod:`eos_bridge.experiments.quality_report` and
:mod:`eos_bridge.experiments.closure_report`; :func:`eos_bridge.plot.plot_grasp` draws one.
"""

from .acceptance import closure_label, closure_params, grasp_epsilon, grasp_holds
from .measures import final_quality, grasp_quality, grasp_triangle
from .physics import PhysicsUnavailable, verify_final, verify_grasp

__all__ = ["grasp_quality", "final_quality", "grasp_triangle", "closure_params",
           "closure_label", "grasp_epsilon", "grasp_holds", "verify_grasp",
           "verify_final", "PhysicsUnavailable"]
