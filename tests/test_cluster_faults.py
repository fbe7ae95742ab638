"""Faults of the sweep's model key, its cluster, its spec and the engine's deep terms.

Through the real ``eos`` command in a subprocess where the fault is in a command;
a real Dask cluster started by the sweep's own code for its security.  Each test
failed before the change it comes with.
"""

import json
import os
import shutil
import socket
import subprocess
import sys
from pathlib import Path

import pytest

from eos_bridge.experiments import store as store_mod
from eos_bridge.bridge import prolog_dir

PACKAGE = Path(store_mod.__file__).resolve().parents[1]   # eos_bridge/


def eos(*args, timeout=120, **kw):
    return subprocess.run([sys.executable, "-m", "eos_bridge.cli", *args],
                          capture_output=True, text=True, timeout=timeout, **kw)


def one_line(done, needle):
    """Exit 2, exactly one line on stderr naming ``needle``, no traceback."""
    lines = done.stderr.strip().splitlines()
    assert done.returncode == 2, done.stderr
    assert len(lines) == 1, done.stderr
    assert needle in lines[0], lines[0]
    assert "Traceback" not in done.stderr
    return lines[0]


# ---------------------------------------------------------------------------
# The model version covers every file that can decide a result
# ---------------------------------------------------------------------------


@pytest.fixture
def package_copy(tmp_path):
    """A copy of the package's tree (Python, specs, C source) and of its Prolog folder."""
    pkg = tmp_path / "eos_bridge"
    shutil.copytree(PACKAGE, pkg, ignore=shutil.ignore_patterns("__pycache__", "*.so"))
    pl = tmp_path / "prolog"
    shutil.copytree(prolog_dir(), pl, ignore=shutil.ignore_patterns("__pycache__"))
    return [("eos_bridge", pkg), ("prolog", pl)]


VERSIONS = {"numpy": "1", "scipy": "1", "pyswip": "0.3", "swipl": "90004"}


@pytest.mark.parametrize("suffix", [".py", ".pl", ".toml", ".c"])
def test_the_model_key_moves_with_an_edit_of_any_file_of_each_kind(package_copy, suffix):
    """Every file of the kind, found by walking the copy (no list of names: files move)."""
    before = store_mod.model_digest(package_copy, VERSIONS)
    files = [p for _, root in package_copy for p in sorted(root.rglob(f"*{suffix}"))]
    assert files, suffix
    for path in files:
        data = path.read_bytes()
        path.write_bytes(data + b"\n")  # one byte more
        assert store_mod.model_digest(package_copy, VERSIONS) != before, path
        path.write_bytes(data)
    assert store_mod.model_digest(package_copy, VERSIONS) == before


def test_the_model_key_covers_a_new_file_and_a_rename(package_copy):
    pkg = dict(package_copy)["eos_bridge"]
    before = store_mod.model_digest(package_copy, VERSIONS)
    (pkg / "brand_new_module.py").write_text("X = 1\n")
    added = store_mod.model_digest(package_copy, VERSIONS)
    assert added != before
    (pkg / "brand_new_module.py").rename(pkg / "renamed_module.py")
    assert store_mod.model_digest(package_copy, VERSIONS) not in (before, added)


def test_the_model_key_ignores_byte_code_and_moves_with_a_library(package_copy):
    pkg = dict(package_copy)["eos_bridge"]
    before = store_mod.model_digest(package_copy, VERSIONS)
    (pkg / "__pycache__").mkdir(exist_ok=True)
    (pkg / "__pycache__" / "sim.cpython-311.pyc").write_bytes(b"\0\1\2")
    assert store_mod.model_digest(package_copy, VERSIONS) == before
    for name in VERSIONS:
        assert store_mod.model_digest(package_copy, dict(VERSIONS, **{name: "9"})) != before


def test_the_model_key_is_the_same_whatever_the_prolog_folder_s_place(package_copy, tmp_path):
    """Installed, the Prolog folder is inside the package; editable, beside it."""
    pkg, pl = dict(package_copy)["eos_bridge"], dict(package_copy)["prolog"]
    beside = store_mod.model_digest(package_copy, VERSIONS)
    shutil.move(str(pl), str(pkg / "prolog"))
    inside = store_mod.model_digest([("eos_bridge", pkg), ("prolog", pkg / "prolog")], VERSIONS)
    assert inside == beside


def test_the_model_version_names_the_libraries():
    """The model version's digest is model_digest of the package and its Prolog folder with
    the versions of numpy, scipy, pyswip and the SWI-Prolog that the engine runs."""
    from importlib import metadata

    import numpy
    import scipy

    from eos_bridge import __version__
    from eos_bridge.bridge import engine
    from eos_bridge.bridge import Var

    _, swipl = engine().once("user", "current_prolog_flag", "version", Var())
    versions = {"numpy": numpy.__version__, "scipy": scipy.__version__,
                "pyswip": metadata.version("pyswip"), "swipl": str(swipl)}
    roots = [("eos_bridge", PACKAGE), ("prolog", prolog_dir())]
    assert store_mod.model_version() == f"{__version__}+{store_mod.model_digest(roots, versions)}"
    assert versions["swipl"].isdigit() and int(versions["swipl"]) >= 90000
    assert versions["pyswip"].startswith("0.3")


# ---------------------------------------------------------------------------
# The local Dask cluster admits no one but the sweep
# ---------------------------------------------------------------------------


def _listening(pids) -> set:
    import psutil

    ports = set()
    for pid in pids:
        for conn in psutil.Process(pid).net_connections(kind="inet"):
            if conn.status == psutil.CONN_LISTEN:
                ports.add((conn.laddr.ip, conn.laddr.port))
    return ports


def _http_answers(port: int) -> bytes:
    with socket.create_connection(("127.0.0.1", port), timeout=3) as s:
        s.sendall(b"GET /info/main/workers.html HTTP/1.0\r\nHost: localhost\r\n\r\n")
        try:
            return s.recv(64)
        except OSError:  # reset: a TLS server meeting plain text
            return b""


def _tls_with_own_certificate(port: int, cert_file: Path, key_file: Path) -> bytes:
    """A TLS client with a certificate of its own (not the run's): what it reads."""
    import ssl

    context = ssl.SSLContext(ssl.PROTOCOL_TLS_CLIENT)
    context.check_hostname = False
    context.verify_mode = ssl.CERT_NONE
    context.load_cert_chain(cert_file, key_file)
    with socket.create_connection(("127.0.0.1", port), timeout=3) as raw:
        try:
            with context.wrap_socket(raw) as s:
                s.sendall(b"\0" * 16)
                return s.recv(64)
        except (ssl.SSLError, OSError):
            return b""


def test_the_local_cluster_refuses_clients_without_the_run_s_certificate(tmp_path):
    import psutil
    from distributed import Client
    from distributed.security import Security

    from eos_bridge.cluster import local_cluster

    client, cluster = local_cluster(2)
    try:
        client.wait_for_workers(2, timeout=60)
        assert client.submit(sum, [1, 2]).result(timeout=60) == 3  # the sweep's own client
        address = cluster.scheduler_address
        assert address.startswith("tls://127.0.0.1:")
        me = psutil.Process()
        pids = [me.pid] + [p.pid for p in me.children(recursive=True)]
        ports = _listening(pids)
        # the scheduler, two nannies and two workers, each on the loopback only
        assert len(ports) == 5 and {ip for ip, _ in ports} == {"127.0.0.1"}, ports
        assert ("127.0.0.1", 8787) not in ports
        mine = Security.temporary()  # an intruder's own certificate
        cert, key = tmp_path / "cert.pem", tmp_path / "key.pem"
        cert.write_text(mine.tls_client_cert)
        key.write_text(mine.tls_client_key)
        for _, port in ports:
            assert not _http_answers(port).startswith(b"HTTP/"), port  # no HTTP port
            assert _tls_with_own_certificate(port, cert, key) == b"", port
        for kwargs in ({"address": address.replace("tls://", "tcp://")},
                       {"address": address, "security": mine}):
            with pytest.raises(OSError):  # distributed's CommClosedError is one
                Client(timeout=5, **kwargs)
    finally:
        client.close()
        cluster.close()


def small_spec(path: Path, seeds=(0,), radii=(30.0,), max_cycles=20, extra="", params=""):
    path.write_text(f'name = "small"\nseeds = {list(seeds)}\n{extra}\n[fixed]\nshape = "sphere"\n'
                    f'finger = 3\nmax_cycles = {max_cycles}\n[axes]\nradius = {list(radii)}\n'
                    + (f"[params]\n{params}\n" if params else ""))
    return path


@pytest.mark.parametrize("address,needle", [
    ("tcp://127.0.0.1:1", "no Dask scheduler answered within 5 s"),
    ("bogus://x", "unknown protocol 'bogus'"),
    ("tls://127.0.0.1:1", "TLS settings"),
    ("tcp://127.0.0.1:99999", "port from 1 to 65535"),
    ("127.0.0.1", "HOST:PORT"),
])
def test_a_bad_or_silent_scheduler_is_one_line_and_nothing_written(tmp_path, address, needle):
    # a silent scheduler's message names the seconds the client waited: the run's 5 s,
    # which it passes to Client (Dask's own connect timeout is 30 s)
    store = tmp_path / "s.sqlite"
    done = eos("sweep", str(small_spec(tmp_path / "s.toml")), "--store", str(store),
               "--scheduler", address, timeout=60)
    one_line(done, needle)
    assert list(tmp_path.iterdir()) == [tmp_path / "s.toml"]  # no store made


def test_local_workers_are_capped_at_the_runs_and_the_cores(tmp_path):
    cores = os.cpu_count() or 1
    one = eos("sweep", str(small_spec(tmp_path / "one.toml")), "--store",
              str(tmp_path / "one.sqlite"), "--scheduler", "local:1000", timeout=120)
    assert one.returncode == 0, one.stderr
    assert ("on a local Dask cluster of 1 worker process (--scheduler local:1000 capped at "
            "the 1 to run)") in one.stderr
    # the worker's engine thread is detached when it closes: SWI-Prolog's cleanup at
    # its exit no longer fails (it printed this at the end of every Dask sweep)
    assert "Failed to stop Prolog threads" not in one.stderr
    many = cores + 1
    spec = small_spec(tmp_path / "many.toml", seeds=range(many), max_cycles=5)
    jobs = eos("sweep", str(spec), "--store", str(tmp_path / "many.sqlite"), "--jobs", "1000",
               timeout=120)
    assert jobs.returncode == 0, jobs.stderr
    plural = "es" if cores != 1 else ""
    assert (f"on {cores} local worker process{plural} (--jobs 1000 capped at the {cores} "
            f"cores)") in jobs.stderr


# ---------------------------------------------------------------------------
# A term nested 30,000 deep is an error, not a segfault
# ---------------------------------------------------------------------------

DEEP = "f(" * 30_000 + "a" + ")" * 30_000


@pytest.fixture
def deep_files(tmp_path):
    (tmp_path / "deep.pl").write_text(f"deep :- X = {DEEP}, write(X), nl.\n")
    (tmp_path / "term.pl").write_text(DEEP + ".\n")
    (tmp_path / "learned.pl").write_text(f"learned(ep1, {DEEP}, 0.5).\n")
    nested = "[" * 30_000 + "]" * 30_000
    (tmp_path / "deep.json").write_text(
        '{"object": {"enclosing_volume": ' + nested + ', "dimension": 3, "components": '
        '["body"]}, "components": [], "views": [], "relations": []}')
    return tmp_path


def test_a_deep_term_in_a_prolog_script_is_swipl_s_c_stack_error(deep_files):
    done = eos("prolog", str(deep_files / "deep.pl"), "-g", "deep")
    assert done.returncode == 2, (done.returncode, done.stderr[-300:])
    assert "C-stack limit" in done.stderr and done.stdout == ""


@pytest.mark.parametrize("args", [
    ["run", "--learned", "{d}/learned.pl", "--weights", "0.3,0.5,0.2", "--max-cycles", "5"],
    ["stansfield", "{d}/term.pl"],
    ["stansfield", "{d}/deep.json"],
])
def test_a_deep_term_in_an_input_file_is_one_line_exit_2(deep_files, args):
    done = eos(*[a.format(d=deep_files) for a in args])
    line = one_line(done, "")
    assert len(line) < 500, line[:100]  # the term is not echoed whole
    assert done.stdout == ""


# ---------------------------------------------------------------------------
# A spec: duplicates, sizes and seeds
# ---------------------------------------------------------------------------


@pytest.mark.parametrize("body,needle", [
    ('[fixed]\nmax_cycles = 10\nmax-cycles = 20\n[axes]\nradius = [30.0]\n',
     "gives max_cycles twice (max_cycles and max-cycles)"),
    ('[axes]\nmax_cycles = [10]\nmax-cycles = [20]\n', "gives max_cycles twice"),
    ('[params]\nep1_noise = 0\n[axes.params]\nep1_noise = [0, 0.001]\n',
     "ep1_noise is both in [params] and an axis"),
    ('[axes]\n"params.mu" = [0.5]\n[axes.params]\nmu = [0.6]\n', "params.mu twice"),
    ('[axes]\nradius = [30, 30.0]\n', "radius lists 30.0 twice"),
    ('[axes]\nweights = [[0.3, 0.7], [0.3, 0.7]]\n', "weights lists [0.3, 0.7] twice"),
])
def test_a_spec_that_gives_something_twice_is_refused_naming_it(tmp_path, body, needle):
    spec = tmp_path / "twice.toml"
    spec.write_text('name = "twice"\nseeds = [0]\n' + body)
    done = eos("sweep", str(spec), "--store", str(tmp_path / "t.sqlite"))
    one_line(done, needle)
    assert not (tmp_path / "t.sqlite").exists()


def test_a_huge_seed_range_and_a_huge_grid_are_counted_and_refused(tmp_path):
    import resource

    spec = small_spec(tmp_path / "s.toml")

    def limit_memory():  # the old code built the list first: 1.7 GB for the seeds
        resource.setrlimit(resource.RLIMIT_AS, (1 << 30, 1 << 30))

    done = subprocess.run([sys.executable, "-m", "eos_bridge.cli", "sweep", str(spec),
                           "--store", str(tmp_path / "h.sqlite"), "--seeds", "0-200000000"],
                          capture_output=True, text=True, timeout=60, preexec_fn=limit_memory)
    one_line(done, "gives 200000001 seeds; a sweep runs at most 100000 episodes")
    values = ", ".join(str(25 + i / 1000) for i in range(3200))
    big = tmp_path / "big.toml"
    big.write_text(f'name = "big"\nseeds = [0]\n[fixed]\nshape = "sphere"\n[axes]\n'
                   f'radius = [{values}]\n"params.mu" = [{values}]\n')
    # counted, not built: 10 M episodes' tasks would not fit in the same 1 GB
    done = eos("sweep", str(big), "--store", str(tmp_path / "h.sqlite"), timeout=60,
               preexec_fn=limit_memory)
    one_line(done, "the grid has 10240000 episodes; a sweep runs at most 100000")
    assert not (tmp_path / "h.sqlite").exists()


def test_sweep_seeds_take_eos_run_s_range(tmp_path):
    from eos_bridge.checks.limits import SEED_MAX
    from eos_bridge.experiments.sweep import parse_spec

    spec = parse_spec({"name": "s", "seeds": [2**31, SEED_MAX]})
    assert spec.seeds == [2**31, SEED_MAX]
    done = eos("sweep", str(small_spec(tmp_path / "s.toml")), "--store",
               str(tmp_path / "x.sqlite"), "--seeds", f"{SEED_MAX + 1}")
    one_line(done, f"--seeds must give seeds from 0 to {SEED_MAX}")


# ---------------------------------------------------------------------------
# Every constant has its range, checked before anything runs
# ---------------------------------------------------------------------------


@pytest.mark.parametrize("param,needle", [
    ("mu=-1", "mu: the value must be from 0 to 10"),
    ("ep1_noise=-1", "ep1_noise: the value must be from 0 to 10"),
    ("weight=[0.5, 1.5]", "weight: each number of the value must be from 0 to 1"),
    ("nosuch=1", "no constant nosuch"),
])
def test_eos_run_refuses_a_constant_out_of_its_range(tmp_path, param, needle):
    done = eos("run", "--param", param, "--max-cycles", "5", cwd=tmp_path)
    one_line(done, needle)
    assert done.stdout == ""


@pytest.mark.parametrize("params,needle", [
    ("nosuch = 1", "no constant nosuch"),
    ("mu = -1.0", "mu: the value must be from 0 to 10"),
    ("mu = 18446744073709551617", "integer within 64 bits"),
])
def test_a_sweep_refuses_a_bad_constant_before_anything_runs(tmp_path, params, needle):
    store = tmp_path / "c.sqlite"
    spec = small_spec(tmp_path / "c.toml", params=params)
    one_line(eos("sweep", str(spec), "--store", str(store)), needle)
    axis = small_spec(tmp_path / "a.toml", extra="")
    axis.write_text(axis.read_text() + f'"params.{params.split()[0]}" = [0.5, '
                    f'{params.split("=")[1].strip()}]\n')
    one_line(eos("sweep", str(axis), "--store", str(store)), needle)
    assert not store.exists()


def test_every_number_constant_has_a_range_that_holds_its_default():
    from eos_bridge.episode.overrides import RANGES, param_defaults, validate_overrides

    def numbers(value):  # the numbers of a constant's value (pairs are dicts), not booleans
        if isinstance(value, dict):
            value = list(value.values())
        if isinstance(value, (list, tuple)):
            return [x for item in value for x in numbers(item)]
        return [value] if isinstance(value, (int, float)) and not isinstance(value, bool) else []

    defaults = param_defaults()
    with_numbers = {name for name, value in defaults.items() if numbers(value)}
    assert with_numbers == set(RANGES)
    for name in RANGES:  # a default outside its range is an ArgumentError here
        assert validate_overrides({name: defaults[name]}) == {name: defaults[name]}


# ---------------------------------------------------------------------------
# eos verify: run's ranges on the result, contacts on the object
# ---------------------------------------------------------------------------


@pytest.fixture(scope="module")
def baseline_result():
    done = eos("run", "--json")
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout)


def _edit(result, how):
    out = json.loads(json.dumps(result))
    how(out)
    return out


@pytest.mark.parametrize("how,needle", [
    (lambda r: r["final"]["objects"][0][1].__setitem__(3, 1e7), "radius must be a number"),
    (lambda r: r["final"]["contacts"].extend(r["final"]["contacts"] * 100),
     "at most 9 contacts"),
    (lambda r: r["final"]["contacts"][0]["point"].__setitem__(0, 1e6), "point x"),
    (lambda r: r["final"]["objects"][0][1].__setitem__(0, 200.0), "units off"),
    (lambda r: r["config"].__setitem__("mu", -1), "config.mu"),
    (lambda r: r["final"].__setitem__("objects", [["cube", [0, 0, 0, 1]]]), "final.objects[0]"),
])
def test_verify_refuses_a_result_out_of_run_s_ranges_or_off_its_object(tmp_path,
                                                                        baseline_result, how,
                                                                        needle):
    path = tmp_path / "edited.json"
    path.write_text(json.dumps(_edit(baseline_result, how)))
    done = eos("verify", str(path), timeout=60)  # radius 1e7 hung > 60 s: TimeoutExpired
    one_line(done, needle)
    assert done.stdout == ""  # refused before the check: no verdict printed


def test_verify_says_held_in_k_of_14_directions(tmp_path, baseline_result):
    from eos_bridge.cli.verify import summary_line

    common = {"grip_n": 5, "weight_n": 1.1, "worst_shift_mm": 9.0, "worst_turn_deg": 3.0,
              "grip_needed_n": None, "wall_s": 1.0}
    assert summary_line(dict(common, held=False, directions_held=0)).startswith(
        "verify: DROPPED, held in 0 of 14 directions at 5 N")
    path = tmp_path / "run.json"
    path.write_text(json.dumps(baseline_result))
    done = eos("verify", str(path), timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith("verify: held in 14 of 14 directions at 5 N per finger")


NESTED = "[" * 30_000 + "]" * 30_000


@pytest.mark.parametrize("args,needle", [
    (["verify", "{d}/deep.json"], "nests too deep"),
    (["run", "--param", f"weight={NESTED}"], "--param weight: the value nests too deep"),
    (["sweep", "{d}/s.toml", "--store", "{d}/x.sqlite", "--set", f"weights={NESTED}"],
     "--set weights: the value nests too deep"),
    (["sweep", "{d}/s.toml", "--store", "{d}/x.sqlite", "--vary", f"weights={NESTED}"],
     "--vary weights: the value nests too deep"),
    (["sweep", "{d}/deep.toml", "--store", "{d}/x.sqlite"], "nests too deep to be a spec"),
])
def test_a_deep_value_read_in_python_is_one_line_exit_2(tmp_path, args, needle):
    """Python's JSON and TOML readers recurse once per level: RecursionError tracebacks."""
    (tmp_path / "deep.json").write_text(NESTED)
    (tmp_path / "deep.toml").write_text(f'name = "d"\n[axes]\nradius = {NESTED}\n')
    small_spec(tmp_path / "s.toml")
    one_line(eos(*[a.replace("{d}", str(tmp_path)) for a in args]), needle)
    assert not (tmp_path / "x.sqlite").exists()


def test_a_running_eos_sweep_s_cluster_admits_no_other_client(tmp_path):
    """The same through the command: while ``eos sweep --scheduler local:2`` runs."""
    import signal
    import time

    import psutil
    from distributed import Client

    spec = small_spec(tmp_path / "long.toml", seeds=range(40), max_cycles=2000)  # stopped early
    proc = subprocess.Popen([sys.executable, "-m", "eos_bridge.cli", "sweep", str(spec),
                             "--store", str(tmp_path / "l.sqlite"), "--scheduler", "local:2",
                             "--quiet"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            start_new_session=True)
    try:
        ports, deadline = set(), time.monotonic() + 90
        while len(ports) < 5 and time.monotonic() < deadline and proc.poll() is None:
            time.sleep(0.5)
            try:
                me = psutil.Process(proc.pid)
                ports = _listening([me.pid] + [p.pid for p in me.children(recursive=True)])
            except psutil.Error:  # a process ended between the listing and the look
                continue
        assert len(ports) >= 5, (ports, proc.poll())
        assert {ip for ip, _ in ports} == {"127.0.0.1"} and ("127.0.0.1", 8787) not in ports
        for _, port in ports:
            assert not _http_answers(port).startswith(b"HTTP/"), port
            with pytest.raises(OSError):  # a plain client: no code runs on the workers
                Client(f"tcp://127.0.0.1:{port}", timeout=3)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGINT)
        proc.communicate(timeout=120)
