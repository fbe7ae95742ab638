"""The reproduction's section on grasp quality (issue 12, design.md §9).

:func:`verify_records` runs the MuJoCo check (:func:`eos_bridge.quality.physics.verify_final`)
of every grasped run's final grasp over worker processes, like the episodes, and
stores it in the record's result as ``verify``; :func:`quality_section` turns the
records into the report's lines: how many of the grasps the thesis's test
accepts are force closure by epsilon on the true object and how many hold in
physics, epsilon and the physics verdict against the radius, and the runs where
the thesis's test and physics disagree.  Both are pure functions of the
records (``results.json``) but for the simulation itself.
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Optional

from ..quality import measures as quality
from ..quality import physics
from ..quality.physics import verify_final
from ._executor import run_local

__all__ = ["PHYSICS_SCOPES", "grasped", "physics_todo", "verify_results", "verify_records",
           "PhysicsFollowUps", "physics_task", "quality_section"]


def grasped(records: list) -> list:
    """The records of runs that ended in a tip grasp with a quality block."""
    return [r for r in records
            if r.get("experiment") not in ("jaw", "closure")  # closure: its own section
            and r.get("result", {}).get("outcome") == "tip_grasp"
            and (r["result"].get("final") or {}).get("quality")]


def _verify_task(task: tuple) -> tuple:
    index, final, mu, kwargs = task

    start = time.perf_counter()
    out = verify_final(final, mu, **kwargs)
    if out is not None:
        out["wall_s"] = time.perf_counter() - start
    return index, out


def _raise(task: tuple, message: str):
    raise RuntimeError(f"the physics check of record {task[0]} failed in its worker: {message}")


def _cache_key(final: dict, mu, kwargs: dict) -> Optional[str]:
    """The physics check's inputs as a hash: the grasp (contacts, the object they touch),
    mu, the options, ``physics.py``'s own text and MuJoCo's version; None without a grasp."""
    import hashlib
    import json


    grasp = quality.final_grasp(final)
    if grasp is None:
        return None
    pts, index, obj, _ = grasp
    doc = {"contacts": pts.tolist(), "object": obj, "index": index, "mu": mu,
           "options": kwargs, "mujoco": physics._mujoco().__version__,
           "physics": hashlib.sha256(Path(physics.__file__).read_bytes()).hexdigest()}
    return hashlib.sha256(json.dumps(doc, sort_keys=True).encode()).hexdigest()


class _Cache:
    """Physics verdicts by :func:`_cache_key`, in a table ``physics`` of an SQLite file
    (the reproduction's store): a rerun of the reproduction checks only new grasps."""

    def __init__(self, path):
        import sqlite3

        self.db = sqlite3.connect(str(path), timeout=60.0, isolation_level=None)
        self.db.execute("CREATE TABLE IF NOT EXISTS physics "
                        "(key TEXT PRIMARY KEY, verify TEXT NOT NULL)")

    def get(self, key: str):
        import json

        row = self.db.execute("SELECT verify FROM physics WHERE key = ?", (key,)).fetchone()
        return None if row is None else json.loads(row[0])

    def put(self, key: str, verify) -> None:
        import json

        self.db.execute("INSERT OR REPLACE INTO physics (key, verify) VALUES (?, ?)",
                        (key, json.dumps(verify)))

    def close(self) -> None:
        self.db.close()


def verify_results(todo: list, jobs: int = 1, cache=None, **kwargs) -> float:
    """Add ``verify`` (:func:`eos_bridge.quality.physics.verify_final` with ``kwargs``) to each
    record of ``todo``, over ``jobs`` processes; with ``cache`` (an SQLite file) a grasp
    checked before, with the same inputs and the same ``physics.py``, is read back instead.
    Returns the wall-clock seconds (0 without MuJoCo: the records stay as they are)."""
    return _verify_each([(r, kwargs) for r in todo], jobs, cache)


def _verify_each(todo: list, jobs: int, cache) -> float:
    """:func:`verify_results` of ``[(record, kwargs)]``, each record with its own options,
    all in one pool of worker processes (:func:`eos_bridge.experiments._executor.run_local`, no
    engine started in them: the checks are MuJoCo's alone)."""
    try:
        physics._mujoco()
    except Exception:  # the [physics] extra is missing: no check, said in the report
        return 0.0
    start = time.perf_counter()
    store = _Cache(cache) if cache is not None else None
    try:
        tasks, keys = [], {}
        for i, (r, kwargs) in enumerate(todo):
            final, mu = r["result"]["final"], r["result"]["config"]["mu"]
            key = _cache_key(final, mu, kwargs) if store is not None else None
            known = store.get(key) if key is not None else None
            if known is not None:
                r["result"]["verify"] = known
                continue
            keys[i] = key
            tasks.append((i, final, mu, kwargs))
        def on_reply(reply: tuple) -> None:
            i, out = reply
            todo[i][0]["result"]["verify"] = out
            if store is not None and keys.get(i) is not None and out is not None:
                store.put(keys[i], out)

        if tasks:
            run_local(_verify_task, tasks, jobs, on_reply, fail=_raise, engine=False)
    finally:
        if store is not None:
            store.close()
    return time.perf_counter() - start


#: What ``eos reproduce --physics`` checks: ``table8`` (the default) Table 8's grasped
#: runs at every seed, the grip needed searched at the first seed only; ``all`` every
#: grasped run of every experiment with the search; ``none`` no physics check.  One
#: check with the search costs about 3-17 s, so ``all`` at 10 seeds (about 1,100
#: grasps) is hours of CPU where ``table8`` is minutes.
PHYSICS_SCOPES = ("table8", "all", "none")


def physics_task(task: dict) -> Optional[dict]:
    """The physics check of a follow-up task (``kind`` ``physics``, made by
    :class:`PhysicsFollowUps`), in a sweep's worker: what :func:`_verify_task` gives."""
    return _verify_task((None, task["final"], task["mu"], task["options"]))[1]


class PhysicsFollowUps:
    """The physics checks of a reproduction run in its episode workers, each as soon as
    its episode is stored (``follow`` of :func:`eos_bridge.experiments.sweep.run_tasks`).

    They fill the cache of :func:`verify_records` (the ``physics`` table of the store),
    which then reads every verdict back: the records, which of them are checked and
    with which options stay :func:`verify_records`' own.  Here a check is made for an
    episode of ``experiment_tasks`` that :func:`physics_todo` would check under
    ``scope``, with the grip search at the first of ``seeds`` (for ``table8``; the
    first seed with a grasp, which :func:`physics_todo` takes, is that one unless no
    radius grasps at it: then :func:`verify_records` checks what is missing itself).

    Parameters
    ----------
    scope : str
        :data:`PHYSICS_SCOPES`.
    experiment_tasks : list
        ``[(experiment, tasks)]`` of the reproduction (its main experiments).
    seeds : list of int
    cache : str or Path
        The store's file.
    """

    def __init__(self, scope: str, experiment_tasks: list, seeds: list, cache):
        if scope not in PHYSICS_SCOPES:
            raise ValueError(f"physics scope must be one of {', '.join(PHYSICS_SCOPES)}, "
                             f"got {scope!r}")
        self.grip: dict = {}  # episode key -> find_grip
        first = min(seeds) if seeds else 0
        for name, tasks in experiment_tasks:
            for t in tasks:
                if scope == "table8" and name == "table8":
                    self.grip[t["key"]] = t["seed"] == first
                elif scope == "all" and name not in ("jaw", "closure"):
                    self.grip[t["key"]] = True
        self.cache = None
        if self.grip:
            try:
                physics._mujoco()
            except Exception:  # no MuJoCo: no check (verify_records says so)
                self.grip = {}
            else:
                self.cache = _Cache(cache)

    def __call__(self, task: dict, reply: dict) -> list:
        """``[(follow-up task, done)]`` for one stored episode (none or one)."""
        grip = self.grip.get(task["key"])
        result = reply.get("result") or {}
        if grip is None or reply.get("status") != "done" or result.get("outcome") != "tip_grasp" \
                or not (result.get("final") or {}).get("quality"):
            return []
        kwargs = {} if grip else {"find_grip": False}
        final, mu = result["final"], result["config"]["mu"]
        key = _cache_key(final, mu, kwargs)
        if key is None or self.cache.get(key) is not None:
            return []

        def done(answer: dict) -> None:
            if answer.get("status") == "done" and answer.get("result") is not None:
                self.cache.put(key, answer["result"])
            # an error is not kept: verify_records then runs that check itself

        return [({"key": f"physics:{key}", "kind": "physics", "final": final, "mu": mu,
                  "options": kwargs}, done)]

    def close(self) -> None:
        if self.cache is not None:
            self.cache.close()
            self.cache = None


def physics_todo(records: list, scope: str = "table8") -> list:
    """``[(record, find_grip)]``: the grasped records that ``scope`` checks in physics."""
    if scope not in PHYSICS_SCOPES:
        raise ValueError(f"physics scope must be one of {', '.join(PHYSICS_SCOPES)}, "
                         f"got {scope!r}")
    rows = grasped(records)
    if scope == "none":
        return []
    if scope == "all":
        return [(r, True) for r in rows]
    rows = [r for r in rows if r["experiment"] == "table8"]
    first = min((r["params"].get("seed", 0) for r in rows), default=0)
    return [(r, r["params"].get("seed", 0) == first) for r in rows]


def verify_records(records: list, jobs: int = 1, cache=None, scope: str = "table8") -> float:
    """Add ``verify`` to the grasped records that ``scope`` names (:data:`PHYSICS_SCOPES`),
    over ``jobs`` processes.

    Returns the wall-clock seconds.  A machine without MuJoCo leaves the records
    as they are (the section then says so).  ``cache``: see :func:`verify_results`.
    """
    return _verify_each([(r, {} if grip else {"find_grip": False})
                         for r, grip in physics_todo(records, scope)], jobs, cache)


def _label(record: dict) -> str:
    p = record["params"]
    what = p.get("case") or p.get("shape")
    return (f"{record['experiment']}: {what} r {p.get('radius'):g}, finger {p.get('finger')} "
            f"pos {p.get('position')}, w {p.get('weights', [0, 0])[0]:.2f}")


def _held(verify: Optional[dict]) -> str:
    if verify is None:
        return "not run"
    return f"{'held' if verify['held'] else 'dropped'} {verify['directions_held']}/14"


def quality_section(records: list, out: Optional[Path] = None) -> list:
    """The report's lines on grasp quality (Markdown), from the records alone.

    Parameters
    ----------
    records : list of dict
        ``{"experiment", "params", "result"}`` as in ``results.json``; results of
        grasped runs carry ``final.quality`` and, once :func:`verify_records` ran,
        ``verify``.
    out : Path, optional
        The report's folder (unused: the section has no figure).
    """
    rows = grasped(records)
    lines = ["## Grasp quality: the thesis's test, epsilon and physics", ""]
    if not rows:
        return lines + ["No run ended in a tip grasp with quality measures.", ""]
    accepted = [r for r in rows if r["result"]["final"].get("active_closure")]
    fc = [r for r in accepted if r["result"]["final"]["quality"]["epsilon"] > 0]
    checked = [r for r in accepted if r["result"].get("verify") is not None]
    held = [r for r in checked if r["result"]["verify"]["held"]]
    lines += [
        "Every grasped run's final grasp measured on the *true* object at the end of the run "
        "(`final.objects`; the thesis's test itself used the EP1 estimate): the Ferrari-Canny "
        "epsilon (hard-finger contacts, mu of the run, 8-edge friction pyramids, torques about "
        "the object's centre divided by its radius) and the MuJoCo check of `eos verify` (5 N "
        "per finger, the object's weight in water, lengths read as mm, 14 directions; held = "
        "moved < 3 mm and turned < 5 degrees), run over the grasped runs in parallel.",
        "",
        f"- grasps the thesis's test accepts: **{len(accepted)}** of {len(rows)} grasped runs",
        f"- of these, force closure by epsilon on the true object: **{len(fc)}**",
        f"- of these, held in all 14 directions in physics: **{len(held)}** of {len(checked)} "
        "checked" + ("" if checked else " (MuJoCo not installed: no physics check ran)"),
        "",
    ]
    radius_rows = []
    for r in sorted(rows, key=lambda r: (r["params"].get("shape"), r["params"].get("radius"),
                                         r["experiment"])):
        q = r["result"]["final"]["quality"]
        v = r["result"].get("verify")
        t = q["thesis_true"]
        d = "" if t["plane_offset"] is None else f"{t['plane_offset'] / t['plane_offset_max']:.2f}"
        radius_rows.append([_label(r), f"{q['epsilon']:.4f}",
                            "yes" if r["result"]["final"].get("active_closure") else "no",
                            "yes" if t["active_closure"] else "no", d,
                            _held(v),
                            "" if v is None else f"{v['worst_shift_mm']:.3g}",
                            "" if v is None or not v.get("grip_searched", True)
                            else "none" if v.get("grip_needed_n") is None
                            else f"{v['grip_needed_n']:.2g}"])
    lines += ["Every grasped run (sorted by shape and radius): epsilon, the thesis's test on the "
              "estimate and on the true object, d / d_max on the true object, the physics "
              "verdict, the worst shift (mm) and the grip that holds all 14 directions (N, "
              "'none' if none up to 100 N, empty where not searched: `eos reproduce "
              "--physics table8`, the default, searches it at the first seed only, and "
              "checks Table 8's runs alone; `--physics all` checks every grasped run).", ""]
    header = ["run", "epsilon", "thesis (estimate)", "thesis (true)", "d/dmax", "physics",
              "worst shift", "grip needed"]
    lines.append("| " + " | ".join(header) + " |")
    lines.append("|" + "---|" * len(header))
    lines += ["| " + " | ".join(row) + " |" for row in radius_rows]
    lines.append("")
    disagree = [r for r in checked
                if bool(r["result"]["final"].get("active_closure")) != r["result"]["verify"]["held"]]
    disagree += [r for r in rows if r not in accepted and r["result"].get("verify") is not None
                 and r["result"]["verify"]["held"]]
    lines += ["### Where the thesis's test and physics disagree", ""]
    if not disagree:
        lines += ["None: every grasp the thesis's test accepts holds in physics.", ""]
    else:
        for r in disagree:
            q = r["result"]["final"]["quality"]
            v = r["result"]["verify"]
            t = q["thesis_true"]
            lines.append(f"- {_label(r)}: thesis "
                         f"{'accepts' if r['result']['final'].get('active_closure') else 'rejects'}"
                         f", physics {_held(v)} (worst shift {v['worst_shift_mm']:.3g} mm); "
                         f"epsilon {q['epsilon']:.4f}, Li alpha "
                         f"{q['li']['alpha_min_deg'] if q['li']['alpha_min_deg'] is None else round(q['li']['alpha_min_deg'], 2)}"
                         f" deg, d = {t['plane_offset']:.3g} of d_max {t['plane_offset_max']:.3g}")
        lines += ["", "The thesis's test asks only whether *some* squeeze balances; it has no "
                  "margin for a load. Where a larger grip holds (grip needed above 5 N), the "
                  "object is merely heavy for a 5 N squeeze; where none up to 100 N does, the "
                  "geometry itself fails: a grasp whose d is near its limit needs nearly all "
                  "the friction just to balance the squeeze, and slides out.", ""]
    checks = sorted(r["result"]["verify"].get("check_s", 0.0) for r in checked)
    walls = sorted(r["result"]["verify"]["wall_s"] for r in checked)
    if walls:
        lines += [f"One physics check (14 directions) took {checks[0]:.2f}-{checks[-1]:.2f} s "
                  f"(median {checks[len(checks) // 2]:.2f} s); with the search for the grip "
                  f"needed, {walls[0]:.2f}-{walls[-1]:.2f} s (median "
                  f"{walls[len(walls) // 2]:.2f} s), on worker processes that share the "
                  "machine with the episodes.", ""]
    return lines
