"""``eos sweep`` and ``eos results``: their parsers, their checks and their printing.

:mod:`eos_bridge.experiments.sweep` does the work (a spec into tasks, the tasks run into
the store); this module reads the command line, checks everything before any episode
runs (one line and exit status 2 for what is wrong) and prints the summary, or reads a
store back (:mod:`eos_bridge.experiments.store`) as a summary, JSON lines, CSV or Parquet.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from ..checks.limits import MAX_EPISODES, SEED_MAX, ArgumentError
from ..checks.paths import Outputs, atomic_write, check_writable_file
from ..episode.calibrations import apply_to_spec
from ..episode.overrides import validate_overrides
from ..experiments import (Spec, SpecError, Store, StoreError, StoreFull, SweepInterrupted,
                           cluster_client, iter_export, load_spec, load_spec_table,
                           model_version, parse_spec, parse_where, run_tasks, select,
                           shipped_specs, spec_tasks)
from ._common import add_worker_options, error_line

__all__ = ["add_commands", "main_sweep", "main_results"]


def _short(value) -> str:
    text = json.dumps(value) if not isinstance(value, str) else repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def add_commands(commands) -> None:
    """Add ``eos sweep`` and ``eos results`` to the ``eos`` command's subparsers."""
    sweep = commands.add_parser("sweep", help="run a grid of episodes (a TOML spec) into a "
                                              "results store, locally or on a Dask cluster")
    sweep.add_argument("spec", nargs="?", metavar="SPEC",
                       help="a spec file (TOML), or the name of a shipped spec (--list)")
    sweep.add_argument("--list", action="store_true", help="list the shipped specs")
    sweep.add_argument("--store", metavar="FILE", default="out/eos.sqlite",
                       help="the SQLite results store (default out/eos.sqlite)")
    add_worker_options(sweep)
    sweep.add_argument("--force", action="store_true",
                       help="rerun episodes already done, and run a grid above "
                            f"{MAX_EPISODES} episodes")
    sweep.add_argument("--seeds", metavar="LIST", help="replace the spec's seeds: 0,1,2 or 0-9")
    sweep.add_argument("--set", metavar="NAME=VALUE", action="append", default=[],
                       help="fix an option (VALUE as JSON or a word; params.NAME for a "
                            "constant); repeatable")
    sweep.add_argument("--vary", metavar="NAME=V1,V2,...", action="append", default=[],
                       help="make an option an axis; repeatable")
    sweep.add_argument("--calibration", metavar="NAME|FILE",
                       help="every episode under a calibration's overrides (eos calibrate); "
                            "the spec's [params] and --set params.NAME win")
    results = commands.add_parser("results", help="read a results store back")
    results.add_argument("store", metavar="STORE", help="the SQLite results store")
    results.add_argument("--where", metavar="NAME=VALUE", action="append", default=[],
                         help="only rows whose column (sweep, status, outcome, seed, kind, "
                              "host, model), parameter (radius) or constant (params.NAME) "
                              "equals VALUE, a value of the kind stored; sweep=S matches "
                              "every episode S asked for; repeatable")
    results.add_argument("--json", metavar="FILE", nargs="?", const="-",
                         help="one JSON object per episode (default: on stdout)")
    results.add_argument("--csv", metavar="FILE", nargs="?", const="-",
                         help="one CSV row per episode (default: on stdout)")
    results.add_argument("--parquet", metavar="FILE", help="a Parquet file (through pyarrow)")


def _parse_value(text: str, flag: str = "a value"):
    try:
        return json.loads(text)
    except json.JSONDecodeError:
        return text.strip()
    except RecursionError:  # Python's decoder recurses once per level
        raise SpecError(f"{flag}: the value nests too deep") from None


def _seeds(text: str, force: bool = False) -> list:
    """``0,1,2`` or ``0-9`` (inclusive) or a mix, counted before the list is built.

    Raises
    ------
    ValueError
        For a part that is not an integer or a range of two.
    SpecError
        For a seed out of 0..SEED_MAX, or more than :data:`MAX_EPISODES` seeds
        without ``force``.
    """
    ranges = []
    for part in text.split(","):
        part = part.strip()
        lo, sep, hi = part.partition("-")
        lo, hi = (int(lo), int(hi)) if sep else (int(part), int(part))
        if not 0 <= lo <= hi <= SEED_MAX:
            raise SpecError(f"--seeds must give seeds from 0 to {SEED_MAX}, low to high, "
                            f"got {_short(part)}")
        ranges.append((lo, hi))
    count = sum(hi - lo + 1 for lo, hi in ranges)
    if count > MAX_EPISODES and not force:
        raise SpecError(f"--seeds {_short(text)} gives {count} seeds; a sweep runs at most "
                        f"{MAX_EPISODES} episodes without --force")
    return [seed for lo, hi in ranges for seed in range(lo, hi + 1)]


def _cli_spec(args) -> Spec:
    """The spec with ``--set``, ``--vary`` and ``--seeds`` applied (SpecError if bad)."""
    data, source = load_spec_table(args.spec)
    for item in args.set:
        name, sep, raw = item.partition("=")
        if not sep or not name.strip():
            raise SpecError(f"--set must be NAME=VALUE, got {_short(item)}")
        name = name.strip()
        if name.startswith("params."):
            data.setdefault("params", {})[name[7:]] = _parse_value(raw, f"--set {name}")
        else:
            data.setdefault("fixed", {})[name] = _parse_value(raw, f"--set {name}")
            data.get("axes", {}).pop(name, None)
            data.get("axes", {}).pop(name.replace("_", "-"), None)
    for item in args.vary:
        name, sep, raw = item.partition("=")
        if not sep or not name.strip():
            raise SpecError(f"--vary must be NAME=V1,V2,..., got {_short(item)}")
        name = name.strip()
        values = _parse_value(raw, f"--vary {name}") if raw.strip().startswith("[") else \
            [_parse_value(v, f"--vary {name}") for v in raw.split(",")]
        data.setdefault("axes", {})[name] = values
        data.get("fixed", {}).pop(name, None)
    if args.seeds is not None:
        try:
            data["seeds"] = _seeds(args.seeds, force=getattr(args, "force", False))
        except SpecError:
            raise
        except ValueError:
            raise SpecError(f"--seeds must be a list such as 0,1,2 or 0-9, got "
                            f"{_short(args.seeds)}") from None
    spec = parse_spec(data, source)
    if getattr(args, "calibration", None) is not None:  # beneath the spec's own constants

        try:
            apply_to_spec(spec, args.calibration)
        except ArgumentError as error:
            raise SpecError(f"--calibration {error.reason}") from None
    return spec


def _check_constants(spec: Spec) -> None:
    """Check a spec's constants (``[params]`` and each value of a ``params.NAME`` axis)
    as ``eos run --param`` does, names and ranges, before anything runs; SpecError.

    This starts the engine in this process (to read the constants of ``params.pl``)
    only for a spec that has constants."""
    axes = [name for name in spec.axes if name.startswith("params.")]
    if not spec.params and not axes:
        return

    try:
        validate_overrides(spec.params)
        for name in axes:
            for value in spec.axes[name]:
                validate_overrides({name[len("params."):]: value})
    except ArgumentError as error:
        raise SpecError(f"{spec.source}: {error}") from None


def main_sweep(args) -> int:
    """``eos sweep``: check everything (exit 2 with one line if bad), then run."""
    if args.list:
        for name in shipped_specs():
            spec = load_spec(name)
            print(f"{name:<22} {spec.size():>5} episodes  {spec.description}")
        return 0
    if args.spec is None:
        return error_line("sweep needs a SPEC file (or --list)")
    if args.jobs is not None and args.scheduler is not None:
        return error_line("--jobs and --scheduler exclude each other")
    jobs, scheduler = None, None
    if args.jobs is not None:
        try:
            jobs = int(str(args.jobs).strip())
        except ValueError:
            jobs = 0
        if jobs < 1:
            return error_line(f"--jobs must be an integer >= 1, got {_short(args.jobs)}")
    if args.scheduler is not None:
        sched = args.scheduler.strip()
        if sched.startswith("local:"):
            n = sched[6:]
            if not n.isdigit() or int(n) < 1:
                return error_line(f"--scheduler local:N needs N >= 1, got {_short(args.scheduler)}")
        else:
            from ..cluster import ClusterError, check_address

            try:
                sched = check_address(sched)
            except ClusterError as error:
                return error_line(str(error))
        scheduler = sched
    try:
        spec = _cli_spec(args)

        if spec.size() > MAX_EPISODES and not args.force:  # counted before it is built
            return error_line(f"{spec.source}: the grid has {spec.size()} episodes; a sweep runs "
                          f"at most {MAX_EPISODES} without --force")
        _check_constants(spec)
        tasks = spec_tasks(spec)
        if all(t["refused"] for t in tasks):
            return error_line(f"{spec.source}: every episode is refused; the first: "
                          f"{tasks[0]['refused']}")
    except SpecError as error:
        return error_line(str(error))
    except MemoryError:
        return error_line("the grid does not fit in memory; make it smaller")
    store_path = Path(args.store)
    from ..cluster import ClusterError

    client = None
    if scheduler is not None and not scheduler.startswith("local:"):
        try:  # a running cluster is reached before the store is opened or created
            client = cluster_client(scheduler)[0]
        except ClusterError as error:
            return error_line(str(error))
    try:
        store = Store(store_path)
    except StoreFull as full:
        return error_line(f"--store {store_path}: {full}; nothing was run", 1)
    except StoreError as error:
        if client is not None:
            client.close()
        return error_line(f"--store {error}")
    try:
        summary = run_tasks(tasks, store, jobs=jobs, scheduler=client or scheduler,
                            force=args.force, quiet=args.quiet, desc=spec.name,
                            note=None if args.quiet else (lambda line: print(line,
                                                                              file=sys.stderr)))
    except StoreFull as full:  # a fault, not bad input: exit 1 as eos run's write failures
        return error_line(f"{full}; the store is sound: free some space and rerun to finish", 1)
    except SweepInterrupted as stop:
        print(f"eos: interrupted: {stop.done} of {stop.total} done (in {store_path}; rerun to "
              "finish the rest)", file=sys.stderr)
        return 130
    except ClusterError as error:
        return error_line(str(error))
    finally:
        store.close()
        if client is not None:
            client.close()
    print(f"{spec.name}: {summary['total']} episodes, {summary['ran']} run now, "
          f"{summary['skipped']} done before, {summary['errors']} errors"
          + (f", {summary['elsewhere']} left to another sweep" if summary["elsewhere"] else "")
          + f"; {summary['wall_s']:.1f} s; store {store_path}")
    return 0


def _where(items: list) -> dict:
    """``{name: text}`` of ``--where NAME=VALUE`` items (typed later, by the store's rows)."""
    where = {}
    for item in items:
        name, sep, raw = item.partition("=")
        if not sep or not name.strip():
            raise SpecError(f"--where must be NAME=VALUE, got {_short(item)}")
        if name.strip() in where:
            raise SpecError(f"--where names {name.strip()!r} twice")
        where[name.strip()] = raw
    return where


def _result_object(row: dict) -> dict:
    return {"key": row["key"], "sweep": row["sweep"], "sweeps": row["sweeps"],
            "kind": row["kind"], "params": row["params"], "seed": row["seed"],
            "status": row["status"], "outcome": row["outcome"],
            "cycles": (row.get("result") or {}).get("cycles")
            if row["kind"] != "jaw" else row["total"],
            "error": row["error"], "wall_s": row["wall_s"], "host": row["host"],
            "model": row["model"], "result": row["result"]}


def main_results(args) -> int:
    """``eos results STORE``: read a store back (a summary, or JSON lines, CSV, Parquet).

    Everything is checked before the store is read: the output path (it must be a
    regular file or new, in a folder that can be written), then the store (opened
    read-only, checked whole), then the ``--where`` names and values against what
    the store holds.
    """
    chosen = [f for f in ("json", "csv", "parquet") if getattr(args, f) is not None]
    if len(chosen) > 1:
        return error_line("give one of --json, --csv, --parquet")
    try:
        where = _where(args.where)
    except SpecError as error:
        return error_line(str(error))
    for flag in chosen:
        target = getattr(args, flag)
        if target == "-":
            if flag == "parquet":
                return error_line("--parquet needs a FILE")
            continue
        try:
            check_writable_file(f"--{flag}", target)
        except ValueError as error:
            hint = "" if flag == "parquet" else "; for standard output give -"
            return error_line(f"--{flag} {getattr(error, 'reason', error)}{hint}")
    path = Path(args.store)
    try:
        with Store(path, readonly=True) as store:
            rows = store.rows()
    except StoreError as error:
        return error_line(f"STORE {error}")
    try:
        typed = parse_where(rows, where)
    except ValueError as error:
        return error_line(f"--where {error}")
    rows = select(rows, typed)
    fmt = chosen[0] if chosen else None
    target = getattr(args, fmt) if fmt else None
    try:
        if fmt == "json":
            lines = [json.dumps(_result_object(r)) for r in rows]
            _write_text(target, "".join(line + "\n" for line in lines))
        elif fmt == "csv":
            import csv
            import io

            flat = list(iter_export(rows))
            buf = io.StringIO()
            names = list(flat[0]) if flat else ["key"]
            writer = csv.DictWriter(buf, fieldnames=names)
            writer.writeheader()
            writer.writerows(flat)
            _write_text(target, buf.getvalue())
        elif fmt == "parquet":
            import pyarrow as pa
            import pyarrow.parquet as pq


            flat = list(iter_export(rows))
            table = pa.Table.from_pylist(flat) if flat else \
                pa.table({"key": pa.array([], pa.string())})
            with Outputs() as out:
                pq.write_table(table, out.file(target))
        else:
            try:
                current = model_version()
            except Exception:  # noqa: BLE001 - only to mark the rows of this eos's model
                current = None
            _summary(path, rows, args.where if where else None, current)
    except OSError as error:
        return error_line(f"could not write --{fmt} {_short(target)} "
                      f"({error.strerror or error}); nothing was written", 1)
    except ValueError as error:  # the target changed into a device or a pipe meanwhile
        return error_line(f"--{fmt} {getattr(error, 'reason', error)}")
    return 0


def _summary(path: Path, rows: list, where, current: str) -> None:
    """Episodes per sweep (each sweep that asked for an episode counts it), model version,
    status and outcome; the model version this eos computes is marked."""
    from collections import Counter

    by = Counter((sweep, r["model"], r["status"], r["outcome"])
                 for r in rows for sweep in r["sweeps"])
    models = {r["model"] for r in rows}
    print(f"{path}: {len(rows)} episodes" + (f" where {where}" if where else "")
          + (f", of {len(models)} model versions" if len(models) > 1 else ""))
    if by:
        print(f"  {'sweep':<20} {'model':<30} {'status':<6} {'outcome':<12} n")
    for (sweep, model, status, outcome), n in sorted(by.items(), key=lambda kv: tuple(
            str(x) for x in kv[0])):
        mark = f"{model} (this eos)" if model == current else str(model)
        print(f"  {sweep:<20} {mark:<30} {status:<6} {str(outcome):<12} {n}")


def _write_text(target: str, text: str) -> None:
    if target == "-":
        sys.stdout.write(text)
        return

    atomic_write(target, text)
