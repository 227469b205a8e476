"""The GL side of rendering: headless contexts, shader programs, sampling the map on the GPU."""

import dataclasses
import os
import subprocess
import sys
from collections import namedtuple
from pathlib import Path

import numpy as np
import pytest

from qde.render import (ShaderError, ShadingOptions, TracingOptions, View, build_tracer_program,
                        headless_context, sample_map)

BUILD = Path(__file__).resolve().parent.parent / "build"

# A scene written by hand in the compiler's output format: a sphere (radius qde_params[0]) above a
# box (half size qde_params[1]) on the ground plane y = -0.4. Line 2 belongs to node "sphere",
# lines 3-6 to "box", 7-13 to "union".
HAND_GLSL = """uniform float qde_params[2];
float qde_sphere(vec3 p, float r) { return length(p) - r; }
float qde_box(vec3 p, vec3 b)
{
    vec3 q = abs(p) - b;
    return length(max(q, 0.0)) + min(max(q.x, max(q.y, q.z)), 0.0); }
vec2 qde_map(vec3 p)
{
    float a = qde_sphere(p - vec3(0.0, 1.0, 0.0), qde_params[0]);
    float b = qde_box(p, vec3(qde_params[1]));
    vec2 shapes = a < b ? vec2(a, 0.0) : vec2(b, 1.0);
    float ground = p.y + 0.4;
    return ground < shapes.x ? vec2(ground, 2.0) : shapes; }
"""


Camera = namedtuple("Camera", "position target up fov_degrees")
Light = namedtuple("Light", "kind position direction colour intensity")
Material = namedtuple("Material", "colour specular shininess")


@dataclasses.dataclass(frozen=True)
class HandScene:
    glsl: str
    parameters: np.ndarray
    topology_key: str
    source_map: tuple = ((2, 2, "sphere"), (3, 6, "box"), (7, 13, "union"))
    camera: Camera = Camera((2.0, 1.5, 3.0), (0.0, 0.3, 0.0), (0.0, 1.0, 0.0), 50.0)
    lights: tuple = (Light("point", (3.0, 4.0, 2.0), None, (1.0, 0.9, 0.8), 1.0),
                     Light("directional", None, (-1.0, -1.0, -0.5), (0.5, 0.6, 1.0), 0.5))
    materials: tuple = (Material((0.8, 0.2, 0.1), 0.5, 40.0), Material((0.2, 0.5, 0.8), 0.3, 20.0),
                        Material((0.7, 0.7, 0.7), 0.0, 1.0))
    origin: tuple = (0.0, 0.0, 0.0)  # the hand-written map works in world coordinates
    live: tuple = ()  # no slot is animated
    effects: tuple = ()  # no post-processing

    def evaluate(self, points):
        radius, half = (float(v) for v in self.parameters)
        a = np.linalg.norm(points - [0.0, 1.0, 0.0], axis=1) - radius
        q = np.abs(points) - half
        b = np.linalg.norm(np.maximum(q, 0.0), axis=1) + np.minimum(q.max(axis=1), 0.0)
        shapes, material = np.minimum(a, b), np.where(a < b, 0.0, 1.0)
        ground = points[:, 1] + 0.4
        return np.stack([np.minimum(ground, shapes), np.where(ground < shapes, 2.0, material)], axis=1)


def hand_scene(radius=0.5, half=0.4, glsl=HAND_GLSL):
    return HandScene(glsl, np.array([radius, half], np.float32), str(hash(glsl)))


def test_sample_map_agrees_with_numpy_on_random_points():
    scene = hand_scene()
    points = np.random.default_rng(1).uniform(-2.0, 2.0, (20_000, 3))
    gpu, cpu = sample_map(scene, points), scene.evaluate(points)
    assert gpu.shape == (20_000, 2) and gpu.dtype == np.float64
    assert np.allclose(gpu[:, 0], cpu[:, 0], rtol=1e-5, atol=1e-6)
    assert np.mean(gpu[:, 1] == cpu[:, 1]) > 0.999


def test_sample_map_uses_the_current_parameter_values():
    points = np.array([[0.0, 3.0, 0.0], [3.0, 0.0, 0.0]])
    assert np.allclose(sample_map(hand_scene(0.5, 0.4), points)[:, 0], [1.5, 0.4], atol=1e-6)
    assert np.allclose(sample_map(hand_scene(1.0, 0.2), points)[:, 0], [1.0, 0.4], atol=1e-6)
    assert np.allclose(sample_map(hand_scene(1.0, 0.2), points + [0, 1, 0])[:, 0], [2.0, 1.4], atol=1e-6)


def test_a_single_point_and_a_partial_last_row_come_back_in_order():
    scene = hand_scene()
    points = np.column_stack([np.linspace(1.0, 9.0, 1500), np.zeros(1500), np.zeros(1500)])
    assert np.allclose(sample_map(scene, points), scene.evaluate(points), atol=1e-5)
    assert np.allclose(sample_map(scene, points[:1]), scene.evaluate(points[:1]), atol=1e-6)


def test_a_broken_node_is_named_in_the_error():
    broken = HAND_GLSL.replace("vec3 q = abs(p) - b;", "vec3 q = abs(p) - undefined_size;")
    with pytest.raises(ShaderError) as caught:
        sample_map(hand_scene(glsl=broken), np.zeros((1, 3)))
    assert caught.value.node_id == "box"
    assert caught.value.line == 5
    assert "node 'box'" in str(caught.value) and "undefined_size" in str(caught.value)


def test_headless_rendering_needs_no_display():
    environment = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    environment["PYTHONPATH"] = str(BUILD)
    script = ("import numpy as np; from qde.render import headless_context; from OpenGL import GL;"
              "headless_context(); print(GL.glGetString(GL.GL_VERSION).decode())")
    done = subprocess.run([sys.executable, "-c", script], env=environment, capture_output=True,
                          text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    assert "Core Profile" in done.stdout


def test_a_parameter_change_re_renders_without_a_compile(renderer):
    renderer.set_scene(hand_scene(0.5, 0.4))
    before, compiles = renderer.render(80, 45), renderer.compile_count
    assert renderer.set_scene(hand_scene(0.9, 0.4)) == "uniforms"
    after = renderer.render(80, 45)
    assert renderer.compile_count == compiles
    assert (after.colour != before.colour).any(axis=2).mean() > 0.05
    assert renderer.set_scene(hand_scene(glsl=HAND_GLSL + "// another topology")) == "program"
    assert renderer.compile_count == compiles + 1


def test_a_broken_node_keeps_the_last_image_and_names_the_node(renderer):
    renderer.set_scene(hand_scene())
    good = renderer.render(80, 45)
    broken = HAND_GLSL.replace("length(p) - r", "length(p) - r * missing_factor")
    with pytest.raises(ShaderError) as caught:
        renderer.set_scene(hand_scene(glsl=broken))
    assert caught.value.node_id == "sphere" and caught.value.line == 2
    again = renderer.render(80, 45)
    assert np.array_equal(again.colour, good.colour) and np.array_equal(again.raw, good.raw)


def test_the_tracer_program_is_what_set_scene_compiles():
    """A linked program that holds the scene's parameters and the tracer's uniforms, and
    that GL forgets when it is deleted (a nonzero name alone would prove nothing)."""
    from OpenGL import GL

    headless_context()
    program = build_tracer_program(hand_scene())
    name = program.program
    assert GL.glIsProgram(name) and GL.glGetProgramiv(name, GL.GL_LINK_STATUS) == GL.GL_TRUE
    for uniform in ("qde_params", "render_epsilon", "render_right", "render_ambient"):
        assert GL.glGetUniformLocation(name, uniform) >= 0, uniform
    program.set("render_epsilon", "float", 1e-3)
    with pytest.raises(KeyError, match="the program declares no uniform 'render_epsilom'"):
        program.set("render_epsilom", "float", 1e-3)  # a misspelling goes nowhere silently no more
    GL.glUseProgram(0)  # a program in use is only marked for deletion
    program.delete()
    assert not GL.glIsProgram(name)


OPTION_SETS = [TracingOptions(), TracingOptions(omega=1.0, best_candidate=False),
               TracingOptions(max_steps=8, omega=1.9, shadow_steps=0), TracingOptions(epsilon=1e-6, max_steps=512)]


@pytest.mark.parametrize("tracing", OPTION_SETS)
@pytest.mark.parametrize("inside", [False, True])
def test_no_output_buffer_holds_nan_or_inf(renderer, tracing, inside):
    scene = hand_scene()
    if inside:
        scene = dataclasses.replace(scene, camera=Camera((0.0, 1.0, 0.1), (0.0, 1.0, -1.0), (0.0, 1.0, 0.0), 60.0))
    renderer.set_scene(scene)
    for kind in ("shaded", "steps", "slice", "normals"):
        frame = renderer.render(64, 36, tracing=tracing, view=View(kind=kind))
        assert np.isfinite(frame.colour).all() and np.isfinite(frame.raw).all(), kind
        assert frame.steps.max() <= tracing.max_steps
    if inside:
        assert frame.hit.all() and (frame.distance == 0.0).all()


def test_the_heat_map_shows_the_step_counts(renderer):
    renderer.set_scene(hand_scene())
    tracing = TracingOptions(max_steps=64)
    steps = renderer.render(64, 36, tracing=tracing).steps
    heat = renderer.render(64, 36, tracing=tracing, view=View(kind="steps")).colour
    assert np.allclose(heat[..., 0], steps / 64, atol=1e-6)
    assert steps.min() >= 1 and steps.max() > 2 * steps.min()


def test_turning_shadows_and_occlusion_off_costs_no_shadow_steps(renderer):
    renderer.set_scene(hand_scene())
    with_shadows = renderer.render(64, 36)
    without = renderer.render(64, 36, tracing=TracingOptions(shadow_steps=0),
                              shading=ShadingOptions(occlusion_strength=0.0))
    assert with_shadows.shadow_steps.max() > 0 and without.shadow_steps.max() == 0
    assert (without.colour[with_shadows.hit] >= with_shadows.colour[with_shadows.hit] - 1e-6).all()


def test_a_png_holds_the_rounded_colour(renderer, tmp_path):
    from PIL import Image
    renderer.set_scene(hand_scene())
    frame = renderer.render(48, 27)
    frame.save_png(tmp_path / "frame.png")
    pixels = np.asarray(Image.open(tmp_path / "frame.png"))
    assert pixels.shape == (27, 48, 3)
    assert np.array_equal(pixels, np.rint(frame.colour[..., :3] * 255).astype(np.uint8))
    assert not list(tmp_path.glob("*.partial"))


@pytest.mark.parametrize("options, field", [(lambda: TracingOptions(omega=2.0), "TracingOptions.omega"),
                                            (lambda: TracingOptions(max_steps=0), "TracingOptions.max_steps"),
                                            (lambda: TracingOptions(relaxation="keinert"),
                                             "TracingOptions.relaxation"),
                                            (lambda: View(kind="depth"), "View.kind")])
def test_an_option_out_of_range_is_refused_by_name(options, field):
    with pytest.raises(ValueError, match=field):
        options()


def test_a_second_context_can_be_opened_and_closed_beside_the_shared_one():
    from OpenGL import GL
    from qde.render import HeadlessContext
    shared = headless_context()
    extra = HeadlessContext()
    assert GL.glGetString(GL.GL_VERSION)
    extra.close()
    assert headless_context() is shared
    points = np.array([[0.0, 3.0, 0.0]])
    assert np.allclose(sample_map(hand_scene(), points)[:, 0], [1.5], atol=1e-6)


# A camera just above the ground plane y = -0.4 of the hand scene, looking towards its horizon.
LOW_CAMERA = Camera((0.0, -0.1, 3.0), (0.0, -0.16, -10.0), (0.0, 1.0, 0.0), 40.0)


def test_the_fog_has_covered_the_ground_where_the_rays_end(renderer):
    """Hits near the escape distance show the sky behind them, so the ground ends in no visible edge."""
    from qde.render.camera import camera_frame
    from qde.render.reference import encode, primary_directions, sky
    camera = Camera((0.0, 3.0, 4.0), (0.0, -0.4, -2.0), (0.0, 1.0, 0.0), 60.0)
    scene = dataclasses.replace(hand_scene(), camera=camera)
    renderer.set_scene(scene)
    tracing, shading = TracingOptions(max_distance=10.0), ShadingOptions(fog_density=0.1)
    frame = renderer.render(160, 90, tracing=tracing, shading=shading)
    far = frame.hit & (frame.distance > 0.95 * tracing.max_distance)
    near = frame.hit & (frame.distance < 0.6 * tracing.max_distance)
    directions = primary_directions(camera_frame(scene.camera, 90), 160, 90).reshape(90, 160, 3)
    behind = encode(sky(directions.reshape(-1, 3), shading), shading).reshape(90, 160, 3)
    difference = np.abs(frame.colour[..., :3] - behind).max(axis=2)
    assert far.sum() > 50 and difference[far].max() <= 2.0 / 255.0
    assert near.sum() > 500 and difference[near].mean() > 0.02, "the scene near the eye is not the sky"


def test_a_ray_that_runs_out_of_steps_reports_where_its_last_samples_point(renderer):
    """With omega = 1 the samples of a ray are t_(i+1) = t_i + f(t_i); a ray that spends its budget is a hit
    where the line through its last two samples of f reaches zero, if its last sample lies in the pixel's
    cone and f was falling, and a miss otherwise; neither its smallest f/t nor its last sample decides."""
    from qde.render.camera import camera_frame
    from qde.render.reference import primary_directions
    scene = dataclasses.replace(hand_scene(), camera=LOW_CAMERA)
    renderer.set_scene(scene)
    tracing = TracingOptions(max_steps=12, omega=1.0, best_candidate=True)
    frame = renderer.render(160, 90, tracing=tracing)
    camera = camera_frame(scene.camera, 90)
    directions = primary_directions(camera, 160, 90)
    spent = frame.steps.reshape(-1) == tracing.max_steps
    samples = np.zeros((spent.sum(), tracing.max_steps))
    distances = np.zeros_like(samples)
    t = np.zeros(spent.sum())
    for i in range(tracing.max_steps):
        d = scene.evaluate(camera.eye + t[:, None] * directions[spent])[:, 0]
        samples[:, i], distances[:, i] = t, d
        t = t + d
    slope = (distances[:, -1] - distances[:, -2]) / (samples[:, -1] - samples[:, -2])
    reach = samples[:, -1] + distances[:, -1] / -np.minimum(slope, -1e-30)
    expected = ((distances[:, -1] < camera.pixel_angle * samples[:, -1]) & (slope < 0.0)
                & (reach <= tracing.max_distance))
    hit = frame.hit.reshape(-1)[spent]
    certain = np.abs(distances[:, -1] / samples[:, -1] - camera.pixel_angle) > 1e-3 * camera.pixel_angle
    assert certain.sum() > 100 and 0 < hit.sum() < len(hit)
    assert np.array_equal(hit[certain], expected[certain])
    reported = frame.distance.reshape(-1)[spent][hit & expected]
    assert np.allclose(reported, reach[hit & expected], rtol=1e-3)
    assert (np.abs(reported - samples[:, -1][hit & expected]) > 1e-2 * reported).sum() > 10, \
        "the hit lies beyond the last sample"
