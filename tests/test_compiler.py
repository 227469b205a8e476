"""The compiler: only what the output reaches is compiled, a shared node is emitted once, values live in
qde_params so that a value change needs no new program, and the scene compiler says which of the two a
change needs."""

import json
import re

import numpy as np
import pytest

from qde.compiler import SceneCompiler, compile_scene
from qde.foundation import Camera, Light, Material
from qde.model import NodeLibrary, SceneGraph
from qde.model.definitions import BUILTIN_FOLDER
from qde.render import sample_map

LIBRARY = NodeLibrary.load()


class Builder:
    """A scene and short ways to add and connect its nodes."""

    def __init__(self, library=LIBRARY):
        self.library = library
        self.scene = SceneGraph().root
        self.graph = self.scene.graph

    def add(self, type_id, **values):
        return self.graph.add_node(self.library[type_id], values).id

    def feed(self, source, target, port="shape"):
        self.graph.connect(source, target, port)
        return target


def node_functions(glsl):
    return re.findall(r"^vec2 (qde_n\d+)\(vec3 p\)", glsl, re.MULTILINE)


def test_a_sub_graph_that_the_output_does_not_reach_is_absent():
    scene = Builder()
    output = scene.add("output")
    scene.feed(scene.add("sphere", radius=0.5), output)
    unreached = scene.feed(scene.feed(scene.add("torus", major_radius=0.123), scene.add("translate")),
                           scene.add("material", colour=(0.0, 1.0, 0.0)))
    scene.feed(scene.add("box"), scene.add("union"), "a")
    compiled = compile_scene(scene.scene)
    assert node_functions(compiled.glsl) == ["qde_n1"]
    assert "torus" not in compiled.glsl and unreached not in {node for _, _, node in compiled.source_map}
    assert compiled.parameters.tolist() == [0.5, *Camera().position]  # the radius, then the frame of the map
    assert compiled.materials == (Material(),)


def test_a_shared_sub_graph_is_emitted_once():
    scene = Builder()
    sphere, union = scene.add("sphere", radius=0.5), scene.add("union")
    for port, offset in (("a", (-1.0, 0.0, 0.0)), ("b", (1.0, 0.0, 0.0))):
        scene.feed(scene.feed(sphere, scene.add("translate", offset=offset)), union, port)
    scene.feed(union, scene.add("output"))
    compiled = compile_scene(scene.scene)
    assert len(node_functions(compiled.glsl)) == 4
    assert compiled.glsl.count("length(p)") == 1
    assert [node for _, _, node in compiled.source_map].count(sphere) == 1
    points = np.random.default_rng(0).uniform(-2, 2, (1000, 3))
    expected = np.minimum(np.linalg.norm(points - (-1, 0, 0), axis=1), np.linalg.norm(points - (1, 0, 0), axis=1))
    assert np.allclose(compiled.evaluate(points)[:, 0], expected - 0.5)


def test_each_definition_s_helpers_are_emitted_once():
    scene = Builder()
    first, second = scene.add("smooth_union"), scene.add("smooth_union")
    scene.feed(scene.add("sphere"), first, "a")
    scene.feed(first, second, "a")
    scene.feed(scene.feed(scene.add("box"), scene.add("smooth_difference"), "a"), second, "b")
    scene.feed(second, scene.add("output"))
    glsl = compile_scene(scene.scene).glsl
    assert re.findall(r"^float (qde_h\d+)\(", glsl, re.MULTILINE) == ["qde_h1", "qde_h2"]
    assert glsl.count("qde_h1(") == 3 and glsl.count("qde_h2(") == 2


def test_every_name_the_shader_declares_is_generated():
    scene = Builder()
    union = scene.add("smooth_union")
    scene.feed(scene.feed(scene.add("capsule"), scene.add("material")), union, "a")
    scene.feed(scene.add("twisted_box"), union, "b")
    scene.feed(union, scene.add("output"))
    glsl = compile_scene(scene.scene).glsl
    declared = re.findall(r"^(?:uniform )?\w+ (\w+)[(\[]", glsl, re.MULTILINE)
    assert declared and all(name.startswith("qde_") for name in declared)
    assert "shape" not in glsl and "half_size" not in glsl and "smin" not in glsl


def test_the_compiled_text_depends_on_the_graph_s_shape_only():
    one = Builder()
    one.feed(one.feed(one.add("sphere", radius=1.0), one.add("translate")), one.add("output"))
    other = Builder()
    output, translate = other.add("output"), other.add("translate", offset=(1.0, 2.0, 3.0))
    other.add("box")
    other.feed(other.add("sphere", radius=3.0), translate)
    other.feed(translate, output)
    first, second = compile_scene(one.scene), compile_scene(other.scene)
    assert first.glsl == second.glsl and first.topology_key == second.topology_key
    assert first.parameters.tolist() != second.parameters.tolist()


def test_parameters_fill_the_uniform_array_in_their_types():
    scene = Builder()
    polar = scene.add("polar_repetition", count=5)
    scene.feed(scene.feed(scene.add("box", half_size=(0.1, 0.2, 0.3)), scene.add("mirror", mirror_z=True)), polar)
    scene.feed(polar, scene.add("output"))
    compiled = compile_scene(scene.scene)
    assert compiled.parameters.dtype == np.float32
    # The polar repetition derives its spread (a box that reaches the axis: pi), its
    # reach (all five sectors: two on either side), the inner edge and heights of its box.
    assert compiled.parameters.tolist() == pytest.approx(
        [0.1, 0.2, 0.3, 1.0, 0.0, 1.0, 5.0, np.pi, 2.0, -0.1, -0.2, 0.2, *Camera().position])
    # The text is the compiler's contract with the renderer, which uploads the array by
    # slot; that the GLSL reads each slot as its type is what the map's values show.
    assert "uniform float qde_params[15];" in compiled.glsl
    assert "vec3(qde_params[0], qde_params[1], qde_params[2])" in compiled.glsl
    assert "(qde_params[5] != 0.0)" in compiled.glsl and "int(qde_params[6])" in compiled.glsl
    points = np.random.default_rng(5).uniform(-2.0, 2.0, (2000, 3))
    assert np.allclose(sample_map(compiled, points), compiled.evaluate(points), atol=1e-5)


def test_camera_lights_and_materials_become_records():
    scene = Builder()
    output = scene.add("output")
    scene.feed(scene.feed(scene.add("sphere"), scene.add("material", colour=(1.0, 0.0, 0.0), shininess=8.0)), output)
    scene.feed(scene.add("camera", fov_degrees=30.0), output, "camera")
    for kind, values in (("point_light", {"intensity": 2.0}), ("directional_light", {})):
        scene.feed(scene.add(kind, **values), output, "lights")
    scene.add("point_light")
    compiled = compile_scene(scene.scene)
    assert compiled.materials == (Material(), Material((1.0, 0.0, 0.0), 0.5, 8.0))
    assert compiled.camera == Camera(fov_degrees=30.0, target=(0.0, 0.0, 0.0))
    assert compiled.lights == (Light("point", position=(4.0, 6.0, 4.0), intensity=2.0),
                               Light("directional", direction=(-0.4, -1.0, -0.3)))
    assert compiled.parameters.tolist() == [1.0, *compiled.camera.position]
    assert compiled.evaluate([(0.0, 0.0, 0.0)]).tolist() == [[-1.0, 1.0]]


def test_missing_pieces_are_the_empty_shape_and_the_default_camera():
    scene = Builder()
    assert compile_scene(scene.scene).evaluate([(0.0, 0.0, 0.0)]).tolist() == [[1e20, 0.0]]
    output, union = scene.add("output"), scene.add("union")
    scene.feed(scene.add("sphere", radius=2.0), union, "b")
    scene.feed(union, output)
    compiled = compile_scene(scene.scene)
    assert "vec2 qde_empty(vec3 p)" in compiled.glsl and compiled.camera == Camera() and compiled.lights == ()
    assert compiled.evaluate([(0.0, 0.0, 0.0), (3.0, 0.0, 0.0)])[:, 0].tolist() == [-2.0, 1.0]
    assert np.allclose(sample_map(compiled, [(0.0, 0.0, 0.0), (3.0, 0.0, 0.0)])[:, 0], [-2.0, 1.0],
                       atol=1e-5)  # the GLSL's empty input too is nothing, not a surface
    with pytest.raises(ValueError, match=r"expected points of shape \(N, 3\)"):
        compiled.evaluate([1.0, 2.0, 3.0])


def test_the_source_map_names_the_node_of_each_line():
    scene = Builder()
    sphere, translate, output = scene.add("sphere"), scene.add("translate"), scene.add("output")
    scene.feed(scene.feed(sphere, translate), output)
    compiled = compile_scene(scene.scene)
    lines = compiled.glsl.split("\n")
    owners = {node: "\n".join(lines[first - 1:last]) for first, last, node in compiled.source_map}
    assert "length(p) - qde_params[0]" in owners[sphere]
    assert "qde_n1(p - vec3(" in owners[translate] and "length" not in owners[translate]
    assert "vec2 qde_map(vec3 p)" in owners[output]


def test_a_numpy_form_with_the_wrong_shape_is_reported_with_its_node(tmp_path):
    document = json.loads((BUILTIN_FOLDER / "sphere.json").read_text())
    document.update(id="flat", numpy=["return vec3(length(p) - radius, 0.0, 0.0)"])
    (tmp_path / "flat.json").write_text(json.dumps(document))
    scene = Builder(NodeLibrary.load(tmp_path))
    flat = scene.add("flat")
    scene.feed(flat, scene.add("output"))
    with pytest.raises(ValueError, match=rf"{flat} \(.*flat\.json\): the numpy form gave shape \(4, 3\)"):
        compile_scene(scene.scene).evaluate(np.zeros((4, 3)))


def followed(scene):
    compiler, reports = SceneCompiler(scene.scene), []
    compiler.updated.connect(lambda compiled, need: reports.append((need, compiled)))
    return compiler, reports


def test_a_value_change_needs_uniforms_and_a_new_shape_needs_a_program():
    scene = Builder()
    output, sphere = scene.add("output"), scene.add("sphere", radius=1.0)
    scene.feed(sphere, output)
    compiler, reports = followed(scene)
    before = compiler.compiled
    scene.graph.set_value(sphere, "radius", 2.0)
    assert [need for need, _ in reports] == ["uniforms"]
    assert reports[-1][1].topology_key == before.topology_key and reports[-1][1].parameters.tolist() == [2.0, *Camera().position]
    assert compiler.compiled.evaluate([(0.0, 0.0, 0.0)])[0, 0] == -2.0
    scene.graph.disconnect(scene.graph.connections[0])
    scene.feed(scene.feed(sphere, scene.add("translate")), output)
    assert [need for need, _ in reports] == ["uniforms", "program", "program"]
    assert compiler.compiled.topology_key != before.topology_key


def test_a_change_that_the_renderer_cannot_see_is_not_reported():
    scene = Builder()
    output, sphere = scene.add("output"), scene.add("sphere")
    scene.feed(sphere, output)
    compiler, reports = followed(scene)
    box = scene.add("box")
    scene.graph.set_value(box, "half_size", (1.0, 1.0, 1.0))
    scene.graph.move(sphere, (40.0, 50.0))
    scene.feed(box, scene.add("translate"))
    assert reports == []
    compiler.close()
    scene.graph.set_value(sphere, "radius", 3.0)
    assert reports == []


def test_swapping_a_node_for_one_of_the_same_type_gives_back_the_same_program():
    scene = Builder()
    output, small, large = scene.add("output"), scene.add("sphere", radius=0.5), scene.add("sphere", radius=2.0)
    scene.feed(small, output)
    compiler, reports = followed(scene)
    before = compiler.compiled.topology_key
    scene.graph.disconnect(scene.graph.connections[0])
    scene.feed(large, output)
    assert [need for need, _ in reports] == ["program", "program"]
    assert compiler.compiled.topology_key == before and compiler.compiled.parameters.tolist() == [2.0, *Camera().position]


def test_a_record_change_needs_uniforms():
    scene = Builder()
    output, light = scene.add("output"), scene.add("point_light")
    scene.feed(light, output, "lights")
    compiler, reports = followed(scene)
    scene.graph.set_value(light, "intensity", 3.0)
    assert [need for need, _ in reports] == ["uniforms"] and compiler.compiled.lights[0].intensity == 3.0


def test_every_parameter_type_reads_back_the_same_on_the_gpu(tmp_path):
    """A user node with an int, a bool, an enum, a vec2, a vec4 and a colour, run on llvmpipe and in numpy."""
    from qde.render import sample_map
    document = {
        "id": "sampler", "name": "Sampler", "category": "test", "description": "Every parameter type.",
        "inputs": [{"name": "whole", "type": "int", "default": 3}, {"name": "flag", "type": "bool", "default": True},
                   {"name": "axis", "type": "enum", "options": ["x", "y", "z"], "default": "z"},
                   {"name": "pair", "type": "vec2", "default": [0.25, -0.5]},
                   {"name": "quad", "type": "vec4", "default": [1.0, 2.0, 3.0, 4.0]},
                   {"name": "tint", "type": "colour", "default": [0.1, 0.2, 0.3]}],
        "output": "sdf", "distance": "bound",
        "glsl": ["float on = flag ? 1.0 : -1.0;",
                 "float d = float(whole) * p.x + on * dot(pair, p.yz) + float(axis) + dot(quad.xyz, tint) * quad.w;",
                 "return vec2(d, 0.0);"],
        "numpy": ["on = 1.0 if flag else -1.0",
                  "d = float(whole) * p.x + on * dot(pair, p.yz) + float(axis) + dot(quad.xyz, tint) * quad.w",
                  "return vec2(d, 0.0)"],
    }
    (tmp_path / "sampler.json").write_text(json.dumps(document))
    scene = Builder(NodeLibrary.load(tmp_path))
    node = scene.add("sampler")
    scene.feed(node, scene.add("output"))
    points = np.random.default_rng(5).uniform(-1, 1, (2000, 3))
    for values in ({}, {"flag": False, "axis": "x", "whole": -2}):
        for name, value in values.items():
            scene.graph.set_value(node, name, value)
        compiled = compile_scene(scene.scene)
        assert np.allclose(sample_map(compiled, points), compiled.evaluate(points), atol=1e-5)
