"""A stricter acceptance of the grasp: ``--closure thesis|epsilon:E|physics`` (issue 12).

Beyond the thesis.  The grasp stage ends when the thesis's active-closure test
(Equations 19-22) holds on the EP1 estimate (``controller:plan(grasp)``).  With
``closure="epsilon:E"`` it goes on until, besides, the Ferrari-Canny epsilon of
the contacts on the same *estimated* shape reaches E; with ``closure="physics"``
until the MuJoCo check of ``eos verify`` holds the *true* object (a trial in the
simulated world).  The setting is the constants ``closure_acceptance``,
``closure_epsilon`` and ``closure_physics_checks`` of ``prolog/params.pl``, set
for one run through :mod:`eos_bridge.episode.overrides`; ``prolog/acceptance.pl`` and
``prolog/trial.pl`` are the Prolog side, and :func:`grasp_epsilon` and
:func:`grasp_holds` the foreign predicates behind them.

* :func:`closure_params` -- the overrides of a ``closure`` value, or an
  :class:`~eos_bridge.checks.limits.ArgumentError` naming ``closure``.
* :func:`closure_label` -- the ``closure`` value of a run's overrides.
"""

from __future__ import annotations

import math
from typing import Optional

import numpy as np

from ..checks.limits import EPSILON_MAX, ArgumentError, clip
from . import measures as quality
from . import physics

__all__ = ["MODES", "closure_params", "closure_label", "grasp_epsilon", "grasp_holds",
           "estimate_object"]

#: The acceptances: the thesis's test alone, and two stricter ones.
MODES = ("thesis", "epsilon", "physics")

_USAGE = "must be thesis, epsilon:E (E a number above 0 and at most {hi:g}) or physics, got {got}"


def _refuse(value) -> ArgumentError:
    return ArgumentError("closure", _USAGE.format(hi=EPSILON_MAX,
                                                  got=clip(repr(value))))


def closure_params(closure) -> dict:
    """The ``params.pl`` overrides of a ``closure`` value.

    Parameters
    ----------
    closure : str or None
        ``"thesis"`` (or None: the default, no override), ``"epsilon:E"`` with
        ``0 < E <= EPSILON_MAX`` (:mod:`eos_bridge.checks.limits`), or
        ``"physics"``.

    Returns
    -------
    dict
        ``{}`` for the thesis (so that a default run is the thesis's, key for
        key); else ``closure_acceptance`` and, for epsilon, ``closure_epsilon``.

    Raises
    ------
    ArgumentError
        Naming ``closure``, for anything else.
    """
    if closure is None:
        return {}
    if not isinstance(closure, str):
        raise _refuse(closure)
    text = closure.strip()
    if text == "thesis":
        return {}
    if text == "physics":
        return {"closure_acceptance": "physics"}
    mode, sep, number = text.partition(":")
    if mode != "epsilon" or not sep:
        raise _refuse(closure)
    try:
        goal = float(number)
    except ValueError:
        raise _refuse(closure) from None
    if not (math.isfinite(goal) and 0.0 < goal <= EPSILON_MAX):
        raise _refuse(closure)
    return {"closure_acceptance": "epsilon", "closure_epsilon": goal}


def closure_label(overrides: Optional[dict]) -> str:
    """The ``closure`` value (``"thesis"``, ``"epsilon:E"``, ``"physics"``) of overrides."""
    overrides = overrides or {}
    mode = overrides.get("closure_acceptance", "thesis")
    if mode == "epsilon":
        return f"epsilon:{float(overrides.get('closure_epsilon', 0.05)):g}"
    return str(mode)


def merge(params: Optional[dict], closure) -> Optional[dict]:
    """``params`` with the overrides of ``closure``; an :class:`ArgumentError` if
    both set the acceptance, or if ``params`` names an unknown acceptance."""
    extra = closure_params(closure)
    params = dict(params or {})
    if extra and any(k in params for k in extra):
        raise ArgumentError("closure", "and params both set the acceptance; give one")
    params.update(extra)
    mode = params.get("closure_acceptance")
    if mode is not None and mode not in MODES:
        raise ArgumentError("params", f"closure_acceptance must be one of "
                                      f"{', '.join(MODES)}, got {clip(repr(mode))}")
    return params or None


def estimate_object(centre, radius, axis, contacts) -> list:
    """The object term of an estimated shape, for the measures of :mod:`eos_bridge.quality.measures`.

    A sphere (``axis`` ``"none"``) is itself.  An estimated cylinder has no ends:
    it is taken as a cylinder of the estimate's axis and radius whose middle is
    at the contacts' mean along the axis (the torque reference of the measures;
    the EP1 estimate's own coordinate along the axis is where it was read, not
    the object's middle), and long enough that no contact meets an end.
    """
    c = [float(v) for v in centre]
    r = float(radius)
    if axis in (None, "none"):
        return ["sphere", c + [r]]
    k = "xyz".index(str(axis))
    pts = np.asarray(contacts, dtype=float)
    mid = float(pts[:, k].mean())
    reach = float(np.abs(pts[:, k] - mid).max()) + 2.0 * r + 1.0
    c[k] = 0.0
    return ["cyl", c + [r, mid - reach, mid + reach], str(axis)]


def grasp_epsilon(contacts, centre, radius, mu, axis) -> float:
    """The Ferrari-Canny epsilon of three contacts on an estimated shape.

    :func:`eos_bridge.quality.measures.ferrari_canny` of the 8-edge pyramids at the
    contacts, with the estimate's inward normals and torques about its centre
    divided by its radius (as ``final.quality`` measures the true object).
    """
    pts = np.asarray(contacts, dtype=float).reshape(3, 3)
    obj = estimate_object(centre, radius, axis, pts)
    ref, rho = quality.object_frame(obj)
    w = quality.edge_wrenches(pts, quality.contact_normals(pts, obj), ref, rho, mu)
    return quality.ferrari_canny(w)


def grasp_holds(contacts, env, mu) -> bool:
    """The MuJoCo verdict (all 14 directions held at 5 N per finger, water) of the
    contacts on the true object they touch among ``env``.

    The first dropped direction ends the check (the verdict needs no more).
    """
    pts = np.asarray(contacts, dtype=float).reshape(3, 3)
    _, obj, _ = quality.grasped_object(pts, env)
    model = physics._Sim(obj, pts, quality.contact_normals(pts, obj), quality._mu(mu),
                         physics.DENSITY)
    return physics._all_held(model, physics.GRIP)
