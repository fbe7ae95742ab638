"""A physics check of a run's final grasp in MuJoCo (``eos verify``, design.md §9).

The object is a free body of the *true* shape and pose (``final.objects``), and
three fingertips touch it at the final contacts.  Each fingertip is a small
sphere (the thesis's probe radius) on three slide joints held by stiff position
servos; the servo along the inward normal aims ``grip / kp`` inside the object,
so that it squeezes with ``grip`` newtons.  The object's weight (``density``
times its volume, times g) is then applied at its centre of mass in each of the
14 directions (+-x, +-y, +-z and the eight diagonals), one at a time, from the
same squeezed start.  A direction is *held* if the object moved less than
``max_shift`` (3 mm) and turned less than ``max_turn`` (5 degrees).

Units.  The thesis gives no length unit; its lengths are read as millimetres
(the wrist's half-side 40 mm, links 20/50/50 mm: a hand of human size).  The
simulation is in SI: metres, kilograms, newtons, seconds.  ``density`` is in
kg/m^3 (default 1000, water); ``grip`` in newtons per finger (default 5).

Contacts: condim 3 (point contacts with friction, as the quality measures'
hard fingers), elliptic friction cones, the run's mu on every geom, and no-slip
iterations so that a held contact does not creep.  Gravity is off: the load is
the only external force, applied as ``xfrc_applied``.

MuJoCo (PyPI ``mujoco``) is the optional extra ``[physics]``; it is imported on
first use, and a missing install is a :class:`PhysicsUnavailable` error.
"""

from __future__ import annotations

import math
import time
from typing import Optional

import numpy as np

from . import measures as quality
from .. import sim

__all__ = ["PhysicsUnavailable", "DIRECTIONS", "GRIP", "DENSITY", "MAX_SHIFT_MM",
           "MAX_TURN_DEG", "verify_grasp", "verify_final", "object_mass"]

#: Default squeeze per finger, newtons (issue 12).
GRIP = 5.0
#: Default density, kg/m^3 (water).
DENSITY = 1000.0
#: A direction is held if the object moved less than this (mm) ...
MAX_SHIFT_MM = 3.0
#: ... and turned less than this (degrees).
MAX_TURN_DEG = 5.0
#: Assumed: servo stiffness (N/m) of every fingertip joint: the squeeze's
#: set-point lies grip/KP = 0.5 mm inside the object at the default grip.
KP = 1.0e4
#: Assumed: fingertip mass (kg) and joint damping (N s/m), near critical.
TIP_MASS = 0.02
DAMPING = 2.0 * math.sqrt(KP * TIP_MASS)
#: Assumed: time step (s), squeeze time before the load, load time (s).
TIMESTEP = 5e-4
SETTLE_S = 0.15
LOAD_S = 0.35
G = 9.81

#: The 14 load directions: the six axes and the eight diagonals (unit vectors).
DIRECTIONS = tuple(
    [tuple(float(v) for v in s * np.eye(3)[k]) for k in range(3) for s in (1, -1)]
    + [tuple(float(v) / math.sqrt(3) for v in (a, b, c))
       for a in (1, -1) for b in (1, -1) for c in (1, -1)])

DIRECTION_NAMES = ("+x", "-x", "+y", "-y", "+z", "-z") + tuple(
    f"{'+' if a > 0 else '-'}x{'+' if b > 0 else '-'}y{'+' if c > 0 else '-'}z"
    for a in (1, -1) for b in (1, -1) for c in (1, -1))


class PhysicsUnavailable(RuntimeError):
    """MuJoCo is not installed (the optional extra ``[physics]``)."""


def _mujoco():
    try:
        import mujoco
    except ImportError as exc:  # pragma: no cover - make setup installs it
        raise PhysicsUnavailable("MuJoCo is not installed: pip install 'eos-bridge[physics]' "
                                 "(make setup does)") from exc
    return mujoco


def object_mass(obj, density=DENSITY) -> float:
    """Mass (kg) of an object term whose lengths are millimetres."""
    s = sim._parse_object(obj)
    r = s.radius / 1000.0
    if s.axis < 0:
        return density * 4.0 / 3.0 * math.pi * r ** 3
    return density * math.pi * r ** 2 * (s.hi - s.lo) / 1000.0


def _frame_quat(z: np.ndarray) -> str:
    """A MuJoCo ``zaxis`` attribute: the body's z along ``z``."""
    return " ".join(f"{v:.12g}" for v in z)


def _model_xml(obj, contacts, normals, mu: float) -> str:
    s = sim._parse_object(obj)
    centre, _ = quality.object_frame(obj)
    c = centre / 1000.0
    r = s.radius / 1000.0
    friction = f"{mu:.6g} 0.005 0.0001"
    if s.axis < 0:
        geom = f'<geom type="sphere" size="{r:.9g}"/>'
    else:
        half = 0.5 * (s.hi - s.lo) / 1000.0
        axis = np.eye(3)[s.axis]
        geom = f'<geom type="cylinder" size="{r:.9g} {half:.9g}" zaxis="{_frame_quat(axis)}"/>'
    tip_r = sim.PROBE_RADIUS / 1000.0
    tips, actuators = [], []
    for i in range(3):
        p = np.asarray(contacts[i], dtype=float) / 1000.0
        n = np.asarray(normals[i], dtype=float)
        base = p - n * tip_r  # the tip sphere touches the surface from outside
        tips.append(
            f'<body name="tip{i}" pos="{" ".join(f"{v:.12g}" for v in base)}" '
            f'zaxis="{_frame_quat(n)}">'
            + "".join(f'<joint name="t{i}{a}" type="slide" axis="{ax}" damping="{DAMPING:.6g}"/>'
                      for a, ax in (("x", "1 0 0"), ("y", "0 1 0"), ("z", "0 0 1")))
            + f'<geom type="sphere" size="{tip_r:.9g}" mass="{TIP_MASS}"/></body>')
        actuators.extend(f'<position name="a{i}{a}" joint="t{i}{a}" kp="{KP:.6g}"/>'
                         for a in "xyz")
    return f"""<mujoco model="eos-verify">
  <option timestep="{TIMESTEP}" gravity="0 0 0" cone="elliptic" noslip_iterations="10" impratio="10"
          integrator="implicitfast"/>
  <default><geom condim="3" friction="{friction}" solref="0.002 1"
                 solimp="0.95 0.99 0.0001"/></default>
  <worldbody>
    <body name="object" pos="{" ".join(f"{v:.12g}" for v in c)}">
      <freejoint/>
      {geom}
    </body>
    {"".join(tips)}
  </worldbody>
  <actuator>{"".join(actuators)}</actuator>
</mujoco>"""


def _turn_deg(q0: np.ndarray, q1: np.ndarray) -> float:
    dot = abs(float(np.dot(q0, q1)))
    return math.degrees(2.0 * math.acos(min(1.0, dot)))


class _Sim:
    """One model of a grasp, reset and loaded once per direction."""

    def __init__(self, obj, contacts, normals, mu, density):
        mujoco = _mujoco()
        self.mj = mujoco
        self.model = mujoco.MjModel.from_xml_string(_model_xml(obj, contacts, normals, mu))
        mass = object_mass(obj, density)
        body = self.model.body("object").id
        # the object's inertia from its true mass (the geom's default density is not ours)
        scale = mass / float(self.model.body_mass[body])
        self.model.body_mass[body] = mass
        self.model.body_inertia[body] *= scale
        self.body = body
        self.weight = mass * G
        self.data = mujoco.MjData(self.model)
        self.qadr = self.model.jnt_qposadr[self.model.body_jntadr[body]]

    def squeeze(self, grip: float) -> None:
        """Squeeze with ``grip`` and no load; keep that state as every direction's start."""
        m, d, mj = self.model, self.data, self.mj
        mj.mj_resetData(m, d)
        d.ctrl[:] = 0.0
        d.ctrl[2::3] = grip / KP  # the normal servo aims grip/KP inside the object
        mj.mj_step(m, d, int(SETTLE_S / TIMESTEP))
        # the contact's own give shortens the servo's stretch: aim deeper by what is missing
        pressed = np.linalg.norm(np.array(self.contact_forces()), axis=1)
        if np.all(pressed > 0):
            d.ctrl[2::3] += (grip - pressed) / KP
            mj.mj_step(m, d, int(SETTLE_S / TIMESTEP))
        self.ctrl = d.ctrl.copy()
        self.start = (d.qpos.copy(), d.qvel.copy(), d.qacc_warmstart.copy(), d.time)
        self.grip = grip
        self.forces = self.contact_forces()

    def contact_forces(self) -> list:
        """World-frame force (N) each fingertip exerts on the object now (3 x 3)."""
        m, d, mj = self.model, self.data, self.mj
        out = np.zeros((3, 3))
        tips = [m.body(f"tip{i}").id for i in range(3)]
        local = np.zeros(6)
        for k in range(d.ncon):
            con = d.contact[k]
            bodies = (m.geom_bodyid[con.geom1], m.geom_bodyid[con.geom2])
            if self.body not in bodies:
                continue
            other = bodies[1] if bodies[0] == self.body else bodies[0]
            if other not in tips:
                continue
            mj.mj_contactForce(m, d, k, local)
            frame = np.array(con.frame).reshape(3, 3)  # rows: normal, tangents
            world = frame.T @ local[:3]  # the force on geom2 from geom1
            sign = 1.0 if bodies[1] == self.body else -1.0
            out[tips.index(other)] += sign * world
        return out.tolist()

    def run(self, grip: float, direction) -> tuple:
        """Shift (mm) and turn (degrees) of the object under its weight along ``direction``."""
        m, d, mj = self.model, self.data, self.mj
        if getattr(self, "grip", None) != grip:
            self.squeeze(grip)
        qpos, qvel, warm, t0 = self.start
        d.qpos[:], d.qvel[:], d.qacc_warmstart[:], d.time = qpos, qvel, warm, t0
        d.ctrl[:] = self.ctrl
        pos0 = qpos[self.qadr:self.qadr + 3]
        quat0 = qpos[self.qadr + 3:self.qadr + 7]
        load = self.weight * np.asarray(direction, dtype=float)
        steps = int(LOAD_S / TIMESTEP)
        ramp = 5
        chunk = max(1, steps // (4 * ramp))
        for k in range(ramp):  # the load rises over the first fifth of the time
            d.xfrc_applied[self.body, :3] = load * (k + 1) / ramp
            mj.mj_step(m, d, chunk)
        mj.mj_step(m, d, steps - ramp * chunk)
        d.xfrc_applied[self.body, :] = 0.0
        shift_mm = 1000.0 * float(np.linalg.norm(d.qpos[self.qadr:self.qadr + 3] - pos0))
        turn = _turn_deg(quat0, d.qpos[self.qadr + 3:self.qadr + 7])
        return shift_mm, turn

    def check(self, grip: float, max_shift=MAX_SHIFT_MM, max_turn=MAX_TURN_DEG) -> list:
        rows = []
        for name, direction in zip(DIRECTION_NAMES, DIRECTIONS):
            shift, turn = self.run(grip, direction)
            held = bool(math.isfinite(shift) and shift < max_shift and turn < max_turn)
            rows.append({"direction": name, "shift_mm": shift, "turn_deg": turn, "held": held})
        return rows


def _positive(value, name: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)) \
            or not math.isfinite(float(value)) or float(value) <= 0:
        raise ValueError(f"{name} must be a number > 0, got {value!r}")
    return float(value)


def verify_grasp(contacts, obj, mu, *, grip=GRIP, density=DENSITY, find_grip=True,
                 max_grip=100.0) -> dict:
    """Simulate a three-contact grasp under its weight in the 14 directions.

    Parameters
    ----------
    contacts : array_like (3, 3)
        The fingertip contacts (mm) of fingers 1, 2, 3.
    obj : sequence
        The true object term (mm).
    mu : float
        Coefficient of friction on every contact.
    grip : float
        Squeeze per finger, N (> 0).
    density : float
        kg/m^3 (> 0).
    find_grip : bool
        Also search the smallest grip that holds all 14 directions (bisection
        over whole checks, up to ``max_grip``).

    Returns
    -------
    dict
        ``held`` (all 14 held), ``directions_held``, ``directions`` (per
        direction: shift in mm, turn in degrees, held), ``worst_shift_mm``,
        ``worst_turn_deg``, ``grip_needed_n`` (None if no grip up to
        ``max_grip`` holds, or not searched), ``grip_n``, ``density``,
        ``weight_n``, ``mass_kg``, ``mu``, ``contact_forces_n`` (the force each
        fingertip exerts on the object after the squeeze, before any load,
        world frame), ``check_s`` (the 14-direction verdict), ``wall_s`` (with
        the grip search), and the criteria.
    """
    start = time.perf_counter()
    pts = np.asarray(contacts, dtype=float)
    if pts.shape != (3, 3) or not np.all(np.isfinite(pts)):
        raise ValueError(f"contacts must be three finite points (3 x 3), got {contacts!r}")
    mu = quality._mu(mu)
    grip = _positive(grip, "grip")
    density = _positive(density, "density")
    normals = quality.contact_normals(pts, obj)
    model = _Sim(obj, pts, normals, mu, density)
    rows = model.check(grip)
    check_s = time.perf_counter() - start
    forces = model.forces  # after the squeeze at grip, before any load
    held = sum(r["held"] for r in rows)
    needed: Optional[float] = None
    if find_grip:
        needed = _grip_needed(model, grip if held == len(rows) else None, max_grip)
    return {
        "held": held == len(rows),
        "directions_held": int(held),
        "directions": rows,
        "worst_shift_mm": max(r["shift_mm"] for r in rows),
        "worst_turn_deg": max(r["turn_deg"] for r in rows),
        "grip_n": grip,
        "grip_needed_n": needed,
        "grip_searched": bool(find_grip),
        "contact_forces_n": forces,
        "density_kg_m3": density,
        "mass_kg": object_mass(obj, density),
        "weight_n": model.weight,
        "mu": mu,
        "criteria": {"max_shift_mm": MAX_SHIFT_MM, "max_turn_deg": MAX_TURN_DEG,
                     "length_unit": "mm", "load_s": LOAD_S},
        "check_s": check_s,
        "wall_s": time.perf_counter() - start,
    }


def _all_held(model: _Sim, grip: float) -> bool:
    for direction in DIRECTIONS:
        shift, turn = model.run(grip, direction)
        if not (math.isfinite(shift) and shift < MAX_SHIFT_MM and turn < MAX_TURN_DEG):
            return False
    return True


def _grip_needed(model: _Sim, holding: Optional[float], max_grip: float,
                 rel: float = 0.1) -> Optional[float]:
    """The smallest grip (N, to ``rel``) that holds all 14 directions, or None."""
    if holding is None:
        lo, hi = GRIP if GRIP < max_grip else 0.0, None
        g = max(GRIP, 1.0)
        while g < max_grip:
            g = min(2.0 * g, max_grip)
            if _all_held(model, g):
                hi = g
                break
            lo = g
        if hi is None:
            return None
    else:
        lo, hi = 0.0, holding
    while hi - lo > rel * hi:
        mid = 0.5 * (lo + hi)
        if _all_held(model, mid):
            hi = mid
        else:
            lo = mid
    return hi


def verify_final(final: dict, mu, **kwargs) -> Optional[dict]:
    """:func:`verify_grasp` of a run's ``final`` block; None without a tip grasp."""
    grasp = quality.final_grasp(final)
    if grasp is None:
        return None
    pts, index, obj, _ = grasp
    out = verify_grasp(pts, obj, mu, **kwargs)
    out["object_index"] = int(index)
    return out
