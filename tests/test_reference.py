"""The GL renderer against the numpy reference renderer: same camera, same options, same shading."""

import numpy as np
import pytest

from qde.render import ShadingOptions, TracingOptions, View, render_reference
from test_render import hand_scene

WIDTH, HEIGHT = 160, 90


def agreement(gl, reference):
    """(fraction of pixels within 2/255 in every channel, fraction of pixels whose hit flags differ)."""
    error = np.abs(gl.colour - reference.colour).max(axis=2)
    return (error <= 2.0 / 255.0).mean(), (gl.hit != reference.hit).mean()


def mean_error(gl, reference):
    return np.abs(gl.colour - reference.colour).mean()


TRACINGS = {
    "defaults": TracingOptions(),
    "plain": TracingOptions(omega=1.0, best_candidate=False),
    "strong relaxation, small budget": TracingOptions(omega=1.6, max_steps=24, shadow_steps=8),
    "tight epsilon": TracingOptions(epsilon=1e-5, max_steps=256),
    "budget runs out, candidates decide": TracingOptions(max_steps=10, omega=1.5),
    "half steps, candidates decide": TracingOptions(max_steps=16, step_scale=0.5),
    "fixed relaxation, small budget": TracingOptions(relaxation="fixed", max_steps=24),
}


@pytest.mark.parametrize("name", TRACINGS)
def test_the_hand_scene_matches_the_reference(renderer, name):
    scene = hand_scene()
    renderer.set_scene(scene)
    gl = renderer.render(WIDTH, HEIGHT, tracing=TRACINGS[name])
    reference = render_reference(scene, WIDTH, HEIGHT, tracing=TRACINGS[name])
    close, mask = agreement(gl, reference)
    assert close >= 0.995 and mask <= 0.002
    assert mean_error(gl, reference) < 0.1 / 255.0
    assert np.abs(gl.steps - reference.steps).mean() < 0.05
    assert np.abs(gl.shadow_steps - reference.shadow_steps).mean() < 0.05


@pytest.mark.parametrize("kind", ["normals", "steps", "slice"])
def test_the_debug_views_match_the_reference(renderer, kind):
    scene = hand_scene()
    renderer.set_scene(scene)
    view = View(kind=kind, slice_normal=(0.0, 0.0, 1.0), slice_offset=0.1)
    close, _ = agreement(renderer.render(WIDTH, HEIGHT, view=view), render_reference(scene, WIDTH, HEIGHT, view=view))
    assert close >= 0.995


def test_the_shading_options_reach_both_renderers(renderer):
    scene = hand_scene()
    renderer.set_scene(scene)
    shading = ShadingOptions(ambient=0.6, shadow_softness=3.0, occlusion_strength=2.0, fog_density=0.2,
                             sky_zenith=(0.1, 0.1, 0.3), gamma=1.8)
    gl, reference = renderer.render(WIDTH, HEIGHT, shading=shading), render_reference(scene, WIDTH, HEIGHT, shading=shading)
    assert agreement(gl, reference)[0] >= 0.995 and mean_error(gl, reference) < 0.1 / 255.0
    assert np.abs(gl.colour - renderer.render(WIDTH, HEIGHT).colour).max() > 0.1


def test_the_reference_renders_where_there_is_no_opengl():
    """A fresh interpreter imports the reference renderer and draws a frame with it, and
    no module of OpenGL is loaded on the way."""
    import subprocess
    import sys
    from pathlib import Path

    build = Path(__file__).resolve().parent.parent / "build"
    script = ("import sys\n"
              "from qde.compiler import compile_scene\n"
              "from qde.model import load_project\n"
              "from qde.render.reference import render_reference\n"
              f"project = load_project({str(build / 'qde/projects/demo.json')!r})\n"
              "frame = render_reference(compile_scene(project.scenes.root), 8, 6)\n"
              "assert frame.hit.any()\n"
              "print(sorted(m for m in sys.modules if m.split('.')[0] == 'OpenGL'))\n")
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                          env={"PYTHONPATH": str(build), "PATH": "/usr/bin:/bin"},
                          timeout=300)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "[]"
