"""The renderer on compiled scenes: the bundled projects against the reference, value changes
without compiles, and a broken node definition that keeps the last good picture."""

import json
from pathlib import Path

import numpy as np
import pytest

from qde.render import Renderer, ShaderError, headless_context, render_reference
from qde.compiler import SceneCompiler, compile_scene
from qde.model import NodeLibrary, load_project

# The city (chapter "Bounding volumes") is too large a program to compile twice more here;
# its own tests compare it with and without bounds.
PROJECTS = sorted(path for path in (Path(__file__).resolve().parent.parent / "build" / "qde"
                                    / "projects").glob("*.json") if path.name != "city.json")
BUNDLED = [(path, scene.name) for path in PROJECTS for scene in load_project(path).scenes]
WIDTH, HEIGHT = 160, 90


@pytest.fixture(scope="module", autouse=True)
def context():
    headless_context()


def test_the_demo_project_is_bundled_with_its_scenes():
    assert {"Main", "Operations", "Replication"} <= {name for path, name in BUNDLED if path.name == "demo.json"}


@pytest.mark.parametrize("path, name", BUNDLED, ids=[f"{p.stem}:{n}" for p, n in BUNDLED])
def test_every_bundled_scene_matches_the_reference(path, name):
    compiled = compile_scene(load_project(path).scenes.find(name))
    reference = render_reference(compiled, WIDTH, HEIGHT)
    for constant in (False, True):
        renderer = Renderer(constant_parameters=constant)
        renderer.set_scene(compiled)
        gl = renderer.render(WIDTH, HEIGHT)
        renderer.delete()
        assert np.isfinite(gl.colour).all() and np.isfinite(gl.raw).all()
        close = (np.abs(gl.colour - reference.colour).max(axis=2) <= 2.0 / 255.0).mean()
        assert close >= 0.995, (constant, close)
        assert (gl.hit != reference.hit).mean() <= 0.002
        # Enough: these only rule out an empty frame agreeing with an empty reference;
        # the pixels themselves are compared above, and the colours of shading are held
        # to closed forms in test_truth.
        assert gl.hit.mean() > 0.3 and gl.colour[..., :3].std() > 0.05


def test_a_value_change_re_renders_without_a_compile():
    scene = load_project(PROJECTS[0]).scenes.root
    follower, needs = SceneCompiler(scene), []
    follower.updated.connect(lambda compiled, need: needs.append(need))
    renderer = Renderer()
    renderer.set_scene(follower.compiled)
    before = renderer.render(80, 45)
    scene.graph.set_value("ground_look", "colour", (0.3, 0.5, 0.3))
    assert needs == ["uniforms"] and renderer.set_scene(follower.compiled) == "uniforms"
    after = renderer.render(80, 45)
    assert renderer.compile_count == 1
    assert (after.colour != before.colour).any(axis=2).mean() > 0.01
    renderer.delete()


def test_with_constant_parameters_a_value_change_compiles_and_draws_the_same():
    scene = load_project(PROJECTS[0]).scenes.root
    constant, uniform = Renderer(constant_parameters=True), Renderer()
    constant.set_scene(compile_scene(scene))
    scene.graph.set_value("ring", "minor_radius", 0.2345678)
    compiled = compile_scene(scene)
    assert constant.set_scene(compiled) == "program" and constant.compile_count == 2
    uniform.set_scene(compiled)
    difference = np.abs(constant.render(80, 45).colour - uniform.render(80, 45).colour)
    assert difference.max() <= 1.0 / 255.0


def test_a_broken_node_definition_keeps_the_last_image_and_names_the_node(tmp_path):
    broken = json.loads((Path(__file__).resolve().parent.parent / "build" / "qde" / "nodes" / "sphere.json").read_text())
    broken.update(id="wobbly_sphere", name="Wobbly sphere", glsl=["return vec2(length(p) - radius * wobble, 0.0);"])
    (tmp_path / "wobbly_sphere.json").write_text(json.dumps(broken))
    project = load_project(PROJECTS[0], NodeLibrary.load(tmp_path))
    graph = project.scenes.root.graph
    renderer = Renderer()
    renderer.set_scene(compile_scene(project.scenes.root))
    good = renderer.render(80, 45)
    graph.remove_node("dome")
    graph.add_node(project.library["wobbly_sphere"], {"radius": 0.6}, node_id="wobbly")
    graph.connect("wobbly", "dome_place", "shape")
    with pytest.raises(ShaderError) as caught:
        renderer.set_scene(compile_scene(project.scenes.root))
    assert caught.value.node_id == "wobbly" and "wobble" in str(caught.value)
    again = renderer.render(80, 45)
    assert np.array_equal(again.colour, good.colour) and renderer.compile_count == 1
