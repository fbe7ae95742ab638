"""Jaw faces of the user's own (eos_bridge.jaw.faces, run_jaw(vertices=...))."""

import pytest

from eos_bridge.jaw.faces import face_from_vertices, face_shape
from eos_bridge.bridge import Var
from eos_bridge.jaw.gripper import ALL_FACES, run_jaw
from eos_bridge.episode.scene import ArgumentError


def thesis_face(eng, name):
    (_, edges, shape) = eng.once("jaw_faces", "face", name, Var(), Var())
    return edges, shape


@pytest.mark.parametrize("name", ALL_FACES)
def test_the_vertices_of_each_face_give_its_edges_and_shape(eng, name):
    edges, shape = thesis_face(eng, name)
    vertices = [edge[0] for edge in edges]
    own_edges, own_shape = face_from_vertices(vertices)
    assert own_edges == [[[float(v) for v in a], [float(v) for v in b]] for a, b in edges]
    # Section 6.2.1's classes, as faces.pl records them by hand.
    assert own_shape == shape


def test_shape_classes():
    assert face_shape([[-1, -1], [1, -1], [1, 1], [-1, 1]]) == [2, "even"]
    assert face_shape([[0, -2], [1, 0], [0, 1], [-1, 0]]) == [1, "even"]      # a kite
    assert face_shape([[-2, -1], [2, -1], [0, 2]]) == [1, "odd"]              # isosceles
    assert face_shape([[-2, -1], [3, -1], [0, 2]]) == [0, "odd"]              # scalene
    # a rectangle: two side lengths, symmetric, not regular
    assert face_shape([[-2, -1], [2, -1], [2, 1], [-2, 1]]) == [1, "even"]


@pytest.mark.parametrize("vertices, message", [
    ([[0, -1], [-1, 1], [1, 1]], "counter-clockwise"),
    ([[1, 1], [2, 1], [2, 2]], "surround the disc's centre"),
    ([[-1, -1], [1, 1], [1, -1], [-1, 1]], "side 1 crosses side 3"),
    ([[0, 0], [1, 1]], "at least 3 points"),
    ([[0, -1], [1, 1], [-1, float("nan")]], "finite numbers"),
    ([[-1, 0], [0, 0], [1, 0]], "enclose an area .they lie on one line"),
    ("square", "at least 3 points"),
])
def test_bad_vertices_are_named(vertices, message):
    with pytest.raises(ArgumentError, match=message) as error:
        face_from_vertices(vertices)
    assert error.value.argument == "vertices"


def test_a_bad_shape_is_named():
    with pytest.raises(ArgumentError, match=r"shape must be \[0\|1\|2"):
        face_from_vertices([[-1, -1], [1, -1], [0, 1]], shape=[3, "odd"])


def test_a_face_given_by_vertices_runs_as_the_named_face(eng):
    edges, _ = thesis_face(eng, "square2")
    own = run_jaw("my_square", vertices=[edge[0] for edge in edges])
    named = run_jaw("square2")
    assert own.face == "my_square" and named.face == "square2"
    assert (own.outcome, own.cycles, own.discs_tried, own.rotary_angle) == \
        (named.outcome, named.cycles, named.discs_tried, named.rotary_angle)
    with pytest.raises(ArgumentError, match="face must name the face of the vertices"):
        run_jaw("square2", vertices=[edge[0] for edge in edges])
