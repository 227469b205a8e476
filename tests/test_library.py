"""The node library keeps its word: every distance node's GLSL and numpy forms agree when the GLSL runs for
real (llvmpipe), every node marked exact or bound is 1-Lipschitz (and the check catches a wrong non-uniform
scale and an uncorrected twist), and every node marked exact has a gradient of length 1."""

import json

import numpy as np
import pytest

from qde.compiler import compile_scene
from qde.model import NodeLibrary, SceneGraph
from qde.model.definitions import BUILTIN_FOLDER

LIBRARY = NodeLibrary.load()
DISTANCE_NODES = sorted(d.id for d in LIBRARY if d.output == "sdf")

# Parameter values that exercise each node better than its defaults do (a non-uniform scale of (1, 1, 1)
# would hide the difference between its smallest and largest factor).
TEST_VALUES = {
    "non_uniform_scale": {"factors": (0.5, 1.0, 2.0)},
    "rotate": {"axis": (1.0, 2.0, 0.5), "angle": 35.0},
    "scale": {"factor": 1.7},
    "translate": {"offset": (0.3, -0.2, 0.5)},
    "twisted_box": {"twist": 1.5},
    "plane": {"normal": (0.3, 1.0, 0.2), "offset": 0.25},
    "limited_repetition": {"limit": (1.0, 0.0, 2.0)},
    "mirror": {"mirror_y": True},
    "smooth_union": {"k": 0.4}, "smooth_intersection": {"k": 0.4}, "smooth_difference": {"k": 0.4},
    "material": {"colour": (1.0, 0.5, 0.25)},
}

# The shapes fed into the node's shape inputs: (type, values, offset).  Each replication gets a shape for
# which it promises a distance: a centred sphere for the infinite repetition, a box far off its cell's
# centre (but within the cell) for the limited one, a sphere on the x axis for the polar repetition, one on
# the positive side for the mirror.
INPUT_SHAPES = {
    "infinite_repetition": [("sphere", {"radius": 0.4}, (0.0, 0.0, 0.0))],
    "limited_repetition": [("box", {"half_size": (0.2, 0.15, 0.2)}, (0.15, 0.1, -0.2))],
    "polar_repetition": [("sphere", {"radius": 0.5}, (2.0, 0.0, 0.0))],
    "mirror": [("sphere", {"radius": 0.5}, (0.8, 0.3, 0.0))],
}
UNARY_SHAPE = [("box", {"half_size": (0.5, 0.3, 0.4)}, (0.1, 0.2, -0.1))]
BINARY_SHAPES = [("sphere", {"radius": 0.9}, (0.0, 0.0, 0.0)),
                 ("box", {"half_size": (0.6, 0.4, 0.5)}, (0.5, 0.2, -0.1))]


def node_scene(type_id, library=LIBRARY, values=None):
    """A scene whose output shows one node of the given type, its shape inputs fed by simple shapes."""
    scenes = SceneGraph()
    graph = scenes.root.graph
    definition = library[type_id]
    node = graph.add_node(definition, values if values is not None else TEST_VALUES.get(type_id, {}))
    shapes = INPUT_SHAPES.get(type_id, UNARY_SHAPE if len(definition.ports) == 1 else BINARY_SHAPES)
    for port, (shape, shape_values, offset) in zip(definition.ports, shapes):
        placed = graph.add_node(LIBRARY["translate"], {"offset": offset})
        graph.connect(graph.add_node(LIBRARY[shape], shape_values).id, placed.id, "shape")
        graph.connect(placed.id, node.id, port.name)
    graph.connect(node.id, graph.add_node(LIBRARY["output"]).id, "shape")
    return scenes.root


def random_points(count, seed, extent=3.0):
    return np.random.default_rng(seed).uniform(-extent, extent, (count, 3))


def largest_lipschitz_ratio(compiled, seed=1):
    """The largest |f(a) - f(b)| / |a - b| over close and far pairs of random points."""
    rng = np.random.default_rng(seed)
    a = random_points(20000, seed)
    directions = rng.normal(size=a.shape)
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    lengths = np.exp(rng.uniform(np.log(1e-3), np.log(1.0), (len(a), 1)))
    b = np.concatenate([a[:10000] + directions[:10000] * lengths[:10000], random_points(10000, seed + 1)])
    fa, fb = compiled.evaluate(a)[:, 0], compiled.evaluate(b)[:, 0]
    return float(np.max(np.abs(fa - fb) / np.linalg.norm(a - b, axis=1)))


@pytest.mark.parametrize("type_id", [t for t in DISTANCE_NODES if LIBRARY[t].distance in ("exact", "bound")])
def test_every_exact_or_bound_node_is_one_lipschitz(type_id):
    assert largest_lipschitz_ratio(compile_scene(node_scene(type_id))) <= 1 + 1e-4


def altered_library(tmp_path, type_id, new_id, old_text, new_text):
    """A library holding a copy of a built-in node with old_text replaced in its numpy form."""
    document = json.loads((BUILTIN_FOLDER / f"{type_id}.json").read_text())
    numpy_form = "\n".join(document["numpy"])
    assert old_text in numpy_form
    document.update(id=new_id, numpy=numpy_form.replace(old_text, new_text))
    (tmp_path / f"{new_id}.json").write_text(json.dumps(document))
    return NodeLibrary.load(tmp_path)


@pytest.mark.parametrize("type_id, old_text, new_text", [
    ("non_uniform_scale", "min(factors.x, min(factors.y, factors.z))", "max(factors.x, max(factors.y, factors.z))"),
    ("twisted_box", "d / lipschitz", "d"),
])
def test_the_lipschitz_check_catches_a_node_that_breaks_its_word(tmp_path, type_id, old_text, new_text):
    """The largest factor instead of the smallest, or a twist without its Lipschitz factor, is caught."""
    library = altered_library(tmp_path, type_id, "broken_" + type_id, old_text, new_text)
    scene = node_scene("broken_" + type_id, library, TEST_VALUES[type_id])
    assert library["broken_" + type_id].distance == "bound"
    assert largest_lipschitz_ratio(compile_scene(scene)) > 1.2


def gradient_lengths(compiled, points, step=1e-5):
    offsets = np.eye(3) * step
    gradient = np.stack([(compiled.evaluate(points + d)[:, 0] - compiled.evaluate(points - d)[:, 0]) / (2 * step)
                         for d in offsets], axis=1)
    return np.linalg.norm(gradient, axis=1)


@pytest.mark.parametrize("type_id", [t for t in DISTANCE_NODES if LIBRARY[t].distance == "exact"])
def test_every_exact_node_has_a_gradient_of_length_one(type_id):
    """Only a point within one difference step (1e-5) of a ridge of the distance, where the
    one-sided gradients differ, may fail; of 5000 random points none is expected to, and
    at most 5 (0.1 %) are allowed."""
    lengths = gradient_lengths(compile_scene(node_scene(type_id)), random_points(5000, 7))
    assert np.count_nonzero(np.abs(lengths - 1.0) >= 1e-3) <= 5


def test_the_gradient_check_catches_a_bound_that_is_not_exact():
    lengths = gradient_lengths(compile_scene(node_scene("non_uniform_scale")), random_points(5000, 7))
    assert np.mean(np.abs(lengths - 1.0) < 1e-3) < 0.5


def test_a_rounded_box_caps_its_radius_at_the_smallest_half_size():
    """A cube rounded by more than its half-size is the sphere inscribed in it, not a shape inside out."""
    points = random_points(2000, 11, extent=1.5)
    rounded = compile_scene(node_scene("rounded_box", values={"half_size": (0.5, 0.5, 0.5), "radius": 2.0}))
    distance = rounded.evaluate(points)[:, 0]
    assert np.allclose(distance, np.linalg.norm(points, axis=1) - 0.5, atol=1e-12)


def box_distance(points, centre, half_size):
    """The exact distance to a box, written here from its formula, not through a node."""
    q = np.abs(points - np.asarray(centre)) - np.asarray(half_size)
    return np.linalg.norm(np.maximum(q, 0.0), axis=1) + np.minimum(q.max(axis=1), 0.0)


def test_the_limited_repetition_is_the_union_of_its_copies():
    """Nine boxes far off their cells' centres, against the nine boxes' distances computed
    by hand (not against the node itself with another limit)."""
    values = {"spacing": (1.2, 1.0, 1.2), "limit": (1.0, 0.0, 1.0)}
    repeated = compile_scene(node_scene("limited_repetition", values=values))
    points = random_points(20000, 3)
    (_, shape_values, offset), = INPUT_SHAPES["limited_repetition"]
    cells = [(i * 1.2, 0.0, k * 1.2) for i in (-1, 0, 1) for k in (-1, 0, 1)]
    union = np.min([box_distance(points, np.add(cell, offset), shape_values["half_size"])
                    for cell in cells], axis=0)
    got = repeated.evaluate(points)[:, 0]
    # A bound everywhere; exact within the gap between a box and its cell's walls,
    # min(spacing / 2 - reach) = 0.2, and never below the distance or that gap.
    assert np.all(got <= union + 1e-12)
    assert np.allclose(got[union < 0.2], union[union < 0.2], atol=1e-12)
    assert np.all(got >= np.minimum(union, 0.2) - 1e-12)


def test_a_union_takes_the_material_of_the_nearer_surface():
    scenes = SceneGraph()
    graph = scenes.root.graph
    union = graph.add_node(LIBRARY["union"])
    for port, offset in (("a", -1.0), ("b", 1.0)):
        material = graph.add_node(LIBRARY["material"])
        moved = graph.add_node(LIBRARY["translate"], {"offset": (offset, 0.0, 0.0)})
        graph.connect(graph.add_node(LIBRARY["sphere"], {"radius": 0.5}).id, moved.id, "shape")
        graph.connect(moved.id, material.id, "shape")
        graph.connect(material.id, union.id, port)
    graph.connect(union.id, graph.add_node(LIBRARY["output"]).id, "shape")
    compiled = compile_scene(scenes.root)
    assert compiled.evaluate([(-1.2, 0, 0), (0.9, 0, 0)])[:, 1].tolist() == [1.0, 2.0]
    assert len(compiled.materials) == 3


@pytest.fixture(scope="module")
def sample_map():
    from qde.render import sample_map
    return sample_map


@pytest.mark.parametrize("type_id", DISTANCE_NODES)
def test_glsl_and_numpy_agree_for_every_node_type(sample_map, type_id):
    compiled = compile_scene(node_scene(type_id))
    points = random_points(10000, 11)
    on_gpu, on_cpu = sample_map(compiled, points), compiled.evaluate(points)
    error = np.abs(on_gpu[:, 0] - on_cpu[:, 0]) / np.maximum(np.abs(on_cpu[:, 0]), 1.0)
    assert error.max() <= 1e-5, f"{type_id}: largest relative error {error.max():.2e}"
    assert np.array_equal(on_gpu[:, 1], on_cpu[:, 1])
