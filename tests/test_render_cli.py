"""python -m qde.render: headless rendering of a project file to PNG, with errors that name the problem."""

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
from PIL import Image

from qde.compiler import SceneAnimation
from qde.model import load_project
from qde.render import Renderer, TracingOptions, View, headless_context

BUILD = Path(__file__).resolve().parent.parent / "build"
DEMO = BUILD / "qde" / "projects" / "demo.json"


def run_render(*arguments):
    environment = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    environment["PYTHONPATH"] = str(BUILD)
    return subprocess.run([sys.executable, "-m", "qde.render", *map(str, arguments)], env=environment,
                          capture_output=True, text=True, timeout=120)


def rendered_here(width, height, tracing=TracingOptions(), view=View()):
    """The demo's root scene at time 0 as this process renders it, in 8-bit pixels: what
    the command line must write (a blank or a wrong picture cannot pass for it)."""
    headless_context()
    renderer = Renderer()
    renderer.set_scene(SceneAnimation(load_project(DEMO).scenes.root).at(0.0))
    frame = renderer.render(width, height, tracing=tracing, view=view)
    renderer.delete()
    return np.clip(np.rint(frame.colour[..., :3] * 255.0), 0, 255).astype(int)


def test_the_demo_renders_to_a_png_without_a_display(tmp_path):
    output = tmp_path / "demo.png"
    done = run_render(DEMO, "--scene", "Main", "--size", "64x36", "--time", "0", "-o", output)
    assert done.returncode == 0, done.stderr
    pixels = np.asarray(Image.open(output))
    assert pixels.shape == (36, 64, 3)
    assert pixels.std() > 10  # not blank; and the very picture of the renderer:
    assert np.abs(pixels.astype(int) - rendered_here(64, 36)).max() <= 1


def test_a_debug_view_and_tracing_options_can_be_chosen(tmp_path):
    output = tmp_path / "steps.png"
    done = run_render(DEMO, "--size", "32x18", "--view", "steps", "--omega", "1", "--max-steps", "16",
                      "--best-candidate", "off", "-o", output)
    assert done.returncode == 0, done.stderr
    pixels = np.asarray(Image.open(output)).astype(int)
    assert pixels[..., 0].max() == 255  # some ray used all 16 steps; and every pixel is
    tracing = TracingOptions(omega=1.0, max_steps=16, best_candidate=False)
    assert np.abs(pixels - rendered_here(32, 18, tracing, View("steps"))).max() <= 1


def test_an_unknown_scene_is_named_and_nothing_is_written(tmp_path):
    output = tmp_path / "none.png"
    done = run_render(DEMO, "--scene", "Nowhere", "--size", "32x18", "-o", output)
    assert done.returncode == 1
    assert "Nowhere" in done.stderr and "Traceback" not in done.stderr
    assert not output.exists()


def test_a_bad_size_or_option_is_refused(tmp_path):
    assert run_render(DEMO, "--size", "big", "-o", tmp_path / "x.png").returncode == 2
    done = run_render(DEMO, "--omega", "2.5", "-o", tmp_path / "x.png")
    assert done.returncode == 1 and "TracingOptions.omega" in done.stderr
    assert not (tmp_path / "x.png").exists()


def test_abused_arguments_get_one_line_each_and_write_nothing(tmp_path):
    output = tmp_path / "x.png"
    for arguments, status, message in [
            (("--time", "nan"), 2, "expected a time in seconds, got 'nan'"),
            (("--time", "inf"), 2, "expected a time in seconds, got 'inf'"),
            (("--best-candidate", "maybe"), 2, "expected on or off, got 'maybe'"),
            (("--scene", ""), 1, "qde.render: no scene called ''"),
            (("--size", "16385x1"), 1, "the driver draws at most 16384x16384 pixels")]:
        done = run_render(DEMO, *arguments, "-o", output)
        assert done.returncode == status and message in done.stderr, done.stderr
        assert "Traceback" not in done.stderr and not output.exists()
    done = run_render(DEMO, "-o", tmp_path / "x.jpg")
    assert done.returncode == 2 and "name it *.png" in done.stderr
    (tmp_path / "folder.png").mkdir()
    done = run_render(DEMO, "--size", "8x8", "-o", tmp_path / "folder.png")
    assert done.returncode == 1 and "folder.png: cannot be written: it is not a regular file" in done.stderr
    assert sorted(os.listdir(tmp_path)) == ["folder.png"]


def test_a_node_that_cannot_keep_its_promise_is_named_in_a_warning(tmp_path):
    document = json.loads(DEMO.read_text())
    beads = next(node for scene in document["scenes"] for node in scene["nodes"]
                 if node["id"] == "beads")
    beads["inputs"]["spacing"] = [0.03, 1.0, 1.0]
    project = tmp_path / "far.json"
    project.write_text(json.dumps(document))
    done = run_render(project, "--size", "32x18", "-o", tmp_path / "far.png")
    assert done.returncode == 0, done.stderr
    assert done.stderr.splitlines() == [
        "qde.render: warning: node 'beads': Limited repetition: its shape reaches beyond "
        "four cells; copies further away are left out"]
