"""The control basis of seed 002 (eos_bridge/haptic, prolog/haptic): the numeric
core's worked values, Φ1 under the supervisor, the Figure 11 claim, the models and
their store."""

import math
import random

import pytest

from eos_bridge import haptic
from eos_bridge.haptic import _core as core

TOL = 1e-9


def _sq_contact(shape, point):
    """The contact of ``shape`` nearest ``point`` (a boundary point)."""
    best = None
    for j, piece in enumerate(shape.pieces):
        for i in range(2001):
            u = piece.length * i / 2000
            p = piece.at(u)[0]
            d = math.dist(p, point)
            if best is None or d < best[0]:
                best = (d, haptic.Contact(j, u))
    return best[1]


# --- μ0: worked values

def test_mu0_of_two_antipodal_contacts_is_zero():
    assert haptic.mu0([(35, 0), (-35, 0)], [(1, 0), (-1, 0)]) == pytest.approx(0.0, abs=TOL)


def test_mu0_of_two_adjacent_square_faces_at_their_midpoints_is_one():
    # the segment between (31, 0) and (0, 31) makes 45 degrees with both inward normals
    assert haptic.mu0([(31, 0), (0, 31)], [(1, 0), (0, 1)]) == pytest.approx(1.0, rel=1e-9)


def test_mu0_of_two_contacts_on_one_face_is_infinite():
    assert haptic.mu0([(10, 31), (-10, 31)], [(0, 1), (0, 1)]) == math.inf


def test_three_contacts_at_120_degrees_on_a_circle_need_almost_no_friction():
    pts = [(35 * math.cos(a), 35 * math.sin(a)) for a in (0, 2 * math.pi / 3, 4 * math.pi / 3)]
    normals = [(p[0] / 35, p[1] / 35) for p in pts]
    assert haptic.mu0(pts, normals, 30.0) < 1e-3
    assert not haptic.force_closure(pts, normals, 0.0, 30.0)   # frictionless: no closure


def test_three_contacts_on_one_face_never_close_and_two_faces_need_mu_one():
    assert haptic.mu0([(31, -10), (31, 0), (31, 10)], [(1, 0)] * 3, 30.0) == math.inf
    # two on the right face, one on the top: the cones' edges meet at mu = 1
    mu = haptic.mu0([(31, -10), (31, 10), (0, 31)], [(1, 0), (1, 0), (0, 1)], 30.0)
    assert mu == pytest.approx(1.0, abs=1e-3)


def test_force_closure_is_monotone_in_mu_at_mu0():
    pts = [(31, 5), (-31, -5), (0, 31)]
    normals = [(1, 0), (-1, 0), (0, 1)]
    mu = haptic.mu0(pts, normals, 30.0)
    assert 0 < mu < math.inf
    assert haptic.force_closure(pts, normals, mu * 1.01, 30.0)
    assert not haptic.force_closure(pts, normals, mu * 0.95, 30.0)


# --- the shapes and the wrench residual

@pytest.mark.parametrize("name", sorted(haptic.OBJECTS))
def test_every_shape_is_a_closed_boundary_with_outward_normals(name):
    s = haptic.shape(name)
    for j, piece in enumerate(s.pieces):
        nxt = s.pieces[(j + 1) % len(s.pieces)]
        assert math.dist(piece.at(piece.length)[0], nxt.at(0.0)[0]) < 1e-9
    # the outward normal points away from the centroid at the boundary's extreme points
    cx, cy = s.centroid()
    for theta in (0.0, math.pi / 2, math.pi, 1.5 * math.pi):
        p, n, _, _ = core.geometry(s, core.contact_at_angle(s, theta))
        assert (p[0] - cx) * n[0] + (p[1] - cy) * n[1] > 0


def test_the_vertices_are_the_polygons_corners_only():
    assert sum(haptic.shape("square").vertex) == 4
    assert sum(haptic.shape("rounded-triangle").vertex) == 0
    assert sum(haptic.shape("peanut").vertex) == 0
    assert sum(haptic.shape("leaf").vertex) == 2
    assert any(not p.convex for p in haptic.shape("peanut").pieces)      # concave waist


def test_a_contact_stops_at_a_vertex_and_crosses_a_smooth_junction():
    sq = haptic.shape("square")
    c = core.move(sq, haptic.Contact(0, 60.0), 10.0)
    assert c.piece == 0 and c.u == pytest.approx(sq.pieces[0].length)
    rt = haptic.shape("rounded-triangle")
    c = core.move(rt, haptic.Contact(1, rt.pieces[1].length - 1.0), 3.0)
    assert c.piece == 2 and c.u == pytest.approx(2.0)


@pytest.mark.parametrize("name,u", [("circle", (10.0, 70.0, 150.0)), ("square", (10.0, 20.0, 40.0)),
                                    ("peanut", (10.0, 90.0, 200.0))])
def test_the_gradient_is_the_derivative_where_the_local_model_holds(name, u):
    # noiseless, away from vertices and junctions: d eps/du by central differences
    s = haptic.shape(name)
    contacts = [core.move(s, haptic.Contact(0, 0.0), x, across_vertices=True) for x in u]
    grads = core.gradient(core.sense(s, contacts, None), 30.0)
    h = 1e-5
    for i in range(3):
        up = list(contacts)
        down = list(contacts)
        up[i] = core.move(s, contacts[i], h)
        down[i] = core.move(s, contacts[i], -h)
        numeric = (core.wrench_residual(core.sense(s, up, None), 30.0)
                   - core.wrench_residual(core.sense(s, down, None), 30.0)) / (2 * h)
        assert grads[i] == pytest.approx(numeric, rel=1e-5, abs=1e-9)


def test_unit_normal_forces_on_opposite_faces_have_zero_residual():
    s = haptic.shape("square")
    contacts = [_sq_contact(s, (31, 3)), _sq_contact(s, (-31, 3))]
    assert core.wrench_residual(core.sense(s, contacts, None), 30.0) == pytest.approx(0, abs=1e-18)


# --- Φ1 under the supervisor

def test_the_same_seed_gives_the_same_trial_bit_for_bit():
    a = haptic.grasp_trial("rounded-triangle", 3, 7)
    b = haptic.grasp_trial("rounded-triangle", 3, 7)
    c = haptic.grasp_trial("rounded-triangle", 3, 8)
    assert a.states == b.states and a.mu0 == b.mu0
    assert a.states != c.states


def test_noiseless_phi1_converges_on_a_circle_to_an_antipodal_grasp():
    for seed in range(5):
        r = haptic.grasp_trial("circle", 2, seed, noise=False)
        assert r.outcome == "converged"
        assert r.mu0_true < 0.05
        assert r.states[-1][2] < 1e-2


def test_the_supervisor_stops_at_convergence_or_the_probe_limit():
    p = haptic.params()
    for seed in range(6):
        r = haptic.grasp_trial("peanut", 3, seed)
        assert r.outcome in ("converged", "limit")
        assert r.probes <= p["max_probes"] + 1
        if r.outcome == "limit":
            assert r.probes == p["max_probes"] + 1
        assert r.events[-1][1] == r.outcome


def test_a_trial_rejects_a_bad_contact_count():
    with pytest.raises(ValueError, match="contacts must be 2 or 3"):
        haptic.grasp_trial("square", 4, 0)
    with pytest.raises(ValueError, match="unknown object"):
        haptic.shape("dodecahedron")


# --- Figure 11: convex polygons stay in the lower half plane

def _rises(name, contacts, seeds, noise):
    out = []
    for seed in seeds:
        r = haptic.grasp_trial(name, contacts, seed, noise=noise)
        out.append([s for s in r.states if s[3] is not None and s[3] > 0])
    return out


@pytest.mark.parametrize("name", ["triangle", "irregular-triangle", "square", "trapezoid"])
def test_figure11_convex_polygons_never_enter_the_upper_half_plane_without_noise(name):
    for k in (2, 3):
        assert not any(_rises(name, k, range(12), noise=False))


@pytest.mark.parametrize("name", ["rounded-triangle", "peanut"])
def test_figure11_rounded_and_concave_shapes_do(name):
    rises = [s for trial in _rises(name, 3, range(12), noise=False) for s in trial]
    assert rises and max(s[3] for s in rises) > 0.05


def _band(eps, k):
    """The spread of a sensed rate from noise alone: two probes' ε_w, each off by
    about 2 sqrt(k ε) σ + k σ² (σ the sensed force's direction and magnitude error)."""
    sigma = math.hypot(math.radians(2.5), 0.025)
    return math.sqrt(2) * (2 * math.sqrt(k * eps) * sigma + k * sigma * sigma)


@pytest.mark.parametrize("name", ["triangle", "square"])
def test_figure11_with_the_seeds_noise_convex_polygons_rise_only_within_noise(name):
    for k in (2, 3):
        for seed in range(12):
            r = haptic.grasp_trial(name, k, seed)
            for before, after in zip(r.states, r.states[1:]):
                if after[3] is not None and after[3] > 0:
                    assert after[3] < 3 * _band(max(before[2], after[2]), k)


# --- models and their store

def test_a_model_counts_its_cells_and_similarity_has_a_full_diagonal(tmp_path):
    store = haptic.HapticStore(tmp_path / "h.sqlite")
    a = haptic.build_model("square", 2, 8, store=store)
    assert store.count("square", 2) == 8
    b = haptic.build_model("square", 2, 8, store=store)     # read back, not rerun
    assert store.count() == 8
    assert a.cells.keys() == b.cells.keys() and a.equilibria == b.equilibria
    assert haptic.similarity(a, a) == (a.visited, 100.0)
    c = haptic.build_model("circle", 2, 8)
    matches, pct = haptic.similarity(a, c)
    assert 0 <= matches < min(a.visited, c.visited) and pct < 100.0
    store.close()


def test_the_phase_plane_cell_of_a_rise_is_in_the_upper_half():
    g = haptic.Grid()
    assert g.cell(0.5, 0.01)[1] == 1 and g.cell(0.5, -0.01)[1] == -1
    assert g.cell(0.5, None) == (g.cell(0.5, 0.01)[0], None, None)
    assert g.cell(1e-9, -1e-12) == (0, -1, 0)                 # clipped to the grid


def test_a_store_refuses_a_folder(tmp_path):
    with pytest.raises(ValueError, match="is a directory"):
        haptic.HapticStore(tmp_path)
    with pytest.raises(ValueError, match="does not exist"):
        haptic.HapticStore(tmp_path / "no" / "h.sqlite")


def test_the_figure_is_written(tmp_path):
    model = haptic.build_model("triangle", 2, 4)
    path = haptic.phase_plane(model, tmp_path / "t.png")
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


# --- recognition, compensation and (de)allocation (Sections 3.2, 4)

def _square_models(trials=10):
    return {"square": {2: haptic.build_model("square", 2, trials),
                       3: haptic.build_model("square", 3, trials)}}


def test_a_circle_trace_matches_the_circles_model_not_the_triangles():
    models = {"circle": {2: haptic.build_model("circle", 2, 12)},
              "triangle": {2: haptic.build_model("triangle", 2, 12)}}
    trial = haptic.grasp_trial("circle", 2, 500)               # a seed no model holds
    names = haptic.recognise([(s[2], s[3]) for s in trial.states], models, 2)
    assert names == ["circle"]


def test_adjacent_faces_converge_badly_and_the_policy_decides_what_follows():
    thetas = (0.0, math.pi / 2)                                 # two adjacent faces
    models = _square_models()
    plain = haptic.grasp_trial("square", 2, 3, thetas=thetas, models=models)
    assert plain.outcome == "converged" and plain.mu0 > 0.5    # stuck on its faces
    assert not [e for e in plain.events if e[1] in ("compensate", "allocate")]
    comp = haptic.grasp_trial("square", 2, 3, thetas=thetas, models=models,
                              policy={"mu_task": 0.1, "compensate": True})
    assert [e for e in comp.events if e[1] == "compensate"]
    if comp.outcome == "converged":                             # ends only on a good grasp
        assert comp.mu0 <= 0.1
    alloc = haptic.grasp_trial("square", 2, 3, thetas=thetas, models=models,
                               policy={"mu_task": 0.1, "allocate": True})
    added = [e for e in alloc.events if e[1] == "allocate"]
    assert len(added) == 1 and len(alloc.final_points) in (2, 3)
    assert alloc.notes[0][1] == "inserted"
    # the largest gap of (0, 90) degrees is halved: the new contact at 225 degrees
    assert alloc.notes[0][3] == pytest.approx(225.0, abs=1.0)


def test_a_removal_needs_three_contacts_and_follows_an_insertion():
    models = {n: {k: haptic.build_model(n, k, 10) for k in (2, 3)}
              for n in ("square", "trapezoid", "triangle")}
    for seed in range(4):
        r = haptic.figure20_run(models, seed=seed)
        kinds = [e[1] for e in r.events]
        if "remove" in kinds:
            assert "allocate" in kinds and kinds.index("allocate") < kinds.index("remove")
            assert len(r.final_points) == 2
        if r.outcome == "converged":
            assert r.mu0 <= 0.1                                  # the supervisor's stop rule
        assert set(r.candidates) <= set(models)


# --- beside the EOS

def test_beside_the_eos_on_its_sphere_and_cylinder():
    from eos_bridge.haptic._beside import beside_eos

    rows = {row["object"]: row for row in beside_eos(random_trials=2)}
    assert set(rows) == {"sphere", "cylinder"}
    for row in rows.values():
        assert row["eos_outcome"] == "tip_grasp"
        # the EOS's grasp has LP force closure at its mu = 0.5: mu0 is at most that
        assert row["eos_quality"]["force_closure_lp"] is True
        assert 0 < row["eos_mu0_space"] <= row["eos_quality"]["mu"] + 1e-3
        assert row["less_friction"] in ("control basis", "EOS", "equal")
    sphere = rows["sphere"]
    # the section is off the sphere's centre: every normal leaves the plane by beta,
    # tan beta = d / r, which friction alone must hold, for the EOS and for Phi1 alike
    r = sphere["section_radius"]
    tan_beta = math.sqrt(30.0 ** 2 - r * r) / r
    assert r < 30.0
    assert sphere["eos_mu0_space"] >= tan_beta - 2e-3
    assert sphere["phi1_from_eos_mu0_space"] >= tan_beta - 2e-3
    assert rows["cylinder"]["section_radius"] == pytest.approx(30.0)


def test_every_haptic_constant_is_in_the_ledger_with_its_source():
    from pathlib import Path

    root = Path(__file__).parents[1]
    ledger = (root / "docs" / "fidelity.md").read_text().split("## Seed 002: the control basis")[1]
    p = haptic.params()
    assert p
    for name in p:
        assert f"| `{name}` |" in ledger, name
    import re

    text = (root / "prolog" / "haptic" / "params.pl").read_text()
    sources = re.findall(r'^haptic_constant\(\w+, .*?,\n    "(.*?)"\)\.', text, re.M | re.S)
    assert len(sources) == len(p)
    for source in sources:
        assert source.startswith("assumed: ") or "seed line" in source, source
