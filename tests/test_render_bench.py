"""The render benchmark's timing: configurations measured together keep their own step counts and
sizes, and every frame is timed."""

import numpy as np

from qde.bench.render import DEMO_PROJECT, RUNS, measure_together
from qde.compiler import compile_scene
from qde.model import load_project
from qde.render import ShadingOptions, TracingOptions


def test_configurations_measured_together_keep_their_own_counts(renderer, monkeypatch):
    renderer.set_scene(compile_scene(load_project(DEMO_PROJECT).scenes.root))
    drawn, draw = [], renderer.draw

    def counted(width, height, tracing, *rest, **named):
        drawn.append((width, height, tracing))
        draw(width, height, tracing, *rest, **named)
    monkeypatch.setattr(renderer, "draw", counted)
    configurations = [(renderer, 64, 36, TracingOptions(), ShadingOptions()),
                      (renderer, 32, 18, TracingOptions(shadow_steps=0), ShadingOptions()),
                      (renderer, 64, 36, TracingOptions(omega=1.0, best_candidate=False),
                       ShadingOptions())]
    relaxed, unshadowed, plain = measure_together(configurations)
    for _, width, height, tracing, _ in configurations:
        # a warm-up frame and RUNS timed frames, each drawn; the frame for the counts is
        # rendered off screen (Renderer.render traces it without draw)
        assert drawn.count((width, height, tracing)) == 1 + RUNS
    assert RUNS >= 3  # a median of at least three timed frames
    for (_, width, height, tracing, shading), measured in zip(configurations,
                                                             (relaxed, unshadowed, plain)):
        frame = renderer.render(width, height, tracing, shading)
        assert measured.mean_steps == float(frame.steps.mean())
        assert measured.mean_shadow_steps == float(frame.shadow_steps.mean())
        assert np.isfinite(measured.fps_median) and 0.0 < measured.fps_min <= measured.fps_median
    assert unshadowed.mean_shadow_steps == 0.0 < relaxed.mean_shadow_steps
    assert relaxed.mean_steps < plain.mean_steps
