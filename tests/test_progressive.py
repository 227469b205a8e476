"""Progressive rendering, headless: the preview is a small render, the refined image is the
full render bit for bit, presenting shows the best of both, and bands fit the budget."""

import itertools
from pathlib import Path

import numpy as np
import pytest

from qde.render import FloatTarget, Renderer, View, headless_context
from qde.render.progressive import BandPlanner, ProgressiveRenderer

from OpenGL import GL  # after qde.render, which chooses PyOpenGL's platform

from qde.compiler import compile_scene
from qde.model import load_project

DEMO = Path(__file__).resolve().parent.parent / "build" / "qde" / "projects" / "demo.json"
WIDTH, HEIGHT = 160, 90


@pytest.fixture(scope="module")
def demo_renderer():
    headless_context()
    renderer = Renderer()
    renderer.set_scene(compile_scene(load_project(DEMO).scenes.root))
    yield renderer
    renderer.delete()


def refine_all(progressive):
    bands = []
    while not progressive.finished:
        first = progressive.rows_done
        progressive.refine()
        bands.append(progressive.rows_done - first)
    return bands


def test_the_preview_is_the_render_at_a_quarter_of_each_side(demo_renderer):
    progressive = ProgressiveRenderer(demo_renderer, preview_divisor=4)
    progressive.start(WIDTH, HEIGHT)
    assert progressive.preview_size == (40, 23) and not progressive.finished
    expected = demo_renderer.render(40, 23).colour
    assert np.array_equal(progressive.preview_colour(), expected)
    progressive.delete()


@pytest.mark.parametrize("budget", [1e-9, 0.02])
def test_a_finished_refinement_is_the_full_render_bit_for_bit(demo_renderer, budget):
    progressive = ProgressiveRenderer(demo_renderer, budget=budget, preview_divisor=4)
    view = View(kind="shaded")
    progressive.start(WIDTH, HEIGHT, view=view, time=0.5)
    bands = refine_all(progressive)
    assert sum(bands) == HEIGHT
    if budget < 1e-6:
        assert bands == [4] * 22 + [2]  # a budget nothing fits: the fewest rows a band has
    expected = demo_renderer.render(WIDTH, HEIGHT, view=view, time=0.5).colour
    assert np.array_equal(progressive.colour(), expected)
    progressive.delete()


def present_into(progressive, target):
    """Present into a float target of our own, as a widget presents into its framebuffer."""
    target.bind(WIDTH, HEIGHT)
    framebuffer = GL.glGetIntegerv(GL.GL_DRAW_FRAMEBUFFER_BINDING)
    GL.glClearColor(0.0, 0.0, 0.0, 0.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    progressive.present(framebuffer, WIDTH, HEIGHT)
    return target.read(0)


def test_presenting_shows_the_refined_rows_over_the_scaled_preview(demo_renderer):
    progressive = ProgressiveRenderer(demo_renderer, budget=1e-9, preview_divisor=4)
    target = FloatTarget(1)
    progressive.start(WIDTH, HEIGHT)
    preview_only = present_into(progressive, target)
    assert (preview_only[..., 3] > 0).all()  # the preview covers the whole destination
    for _ in range(8):
        progressive.refine()
    assert progressive.rows_done == 32
    partly = present_into(progressive, target)
    full = demo_renderer.render(WIDTH, HEIGHT).colour
    assert np.array_equal(partly[:32], full[:32])
    assert np.array_equal(partly[32:], preview_only[32:])
    assert not np.array_equal(preview_only[:32], full[:32])
    refine_all(progressive)
    assert np.array_equal(present_into(progressive, target), full)
    target.delete()
    progressive.delete()


def test_preview_and_bands_draw_into_one_framebuffer_layout(demo_renderer):
    # llvmpipe translates a shader again for every layout it draws into; one layout means
    # that a new program is translated once, at its preview, and not again at its first band.
    progressive = ProgressiveRenderer(demo_renderer)
    assert progressive._preview.attachments == progressive._full.attachments == 2
    progressive.delete()


def test_starting_again_discards_the_refinement(demo_renderer):
    progressive = ProgressiveRenderer(demo_renderer, preview_divisor=4)
    progressive.start(WIDTH, HEIGHT)
    refine_all(progressive)
    progressive.start(WIDTH, HEIGHT, view=View(kind="normals"))
    assert progressive.rows_done == 0 and not progressive.finished
    refine_all(progressive)
    expected = demo_renderer.render(WIDTH, HEIGHT, view=View(kind="normals")).colour
    assert np.array_equal(progressive.colour(), expected)
    progressive.delete()


def test_the_preview_divisor_follows_the_measured_cost_of_a_pixel(demo_renderer):
    # A fake clock: every draw seems to take 0.1 s.
    ticks = itertools.count()
    progressive = ProgressiveRenderer(demo_renderer, budget=0.025,
                                      clock=lambda: _alternate(ticks))
    progressive.start(WIDTH, HEIGHT)
    assert progressive.preview_size == (40, 23)  # nothing measured yet: a quarter
    assert progressive.preview_seconds == pytest.approx(0.1)
    # 0.1 s for 40 x 23 pixels; 160 x 90 pixels in 0.025 s need a divisor of
    # ceil(sqrt(0.1 / 920 * 14400 / 0.025)) = 8.
    progressive.start(WIDTH, HEIGHT)
    assert progressive.preview_size == (20, 12)
    progressive.delete()


def test_the_preview_divisor_stays_while_the_preview_costs_a_third_to_all_of_the_budget(
        demo_renderer):
    # Each draw seems to take 8 ms: 40 x 23 pixels at a divisor of 4 cost 0.4 of the budget
    # of 20 ms. Equation (preview-divisor) alone would choose ceil(2.5) = 3.
    ticks = itertools.count()
    progressive = ProgressiveRenderer(demo_renderer, budget=0.02,
                                      clock=lambda: _alternate(ticks, 0.008))
    for _ in range(3):
        progressive.start(WIDTH, HEIGHT)
        assert progressive.preview_size == (40, 23)
    progressive.delete()


def _alternate(ticks, seconds=0.1):
    """0, s, 1, 1 + s, 2, 2 + s, ...: each (start, end) pair of a draw is s seconds apart."""
    n = next(ticks)
    return n // 2 + seconds * (n % 2)


def test_a_cheap_image_is_drawn_whole_at_once(demo_renderer):
    ticks = itertools.count()
    progressive = ProgressiveRenderer(demo_renderer, budget=0.025,
                                      clock=lambda: next(ticks) * 1e-6)
    progressive.start(WIDTH, HEIGHT)  # measures a microsecond per draw
    progressive.start(WIDTH, HEIGHT)
    assert progressive.preview_size == (WIDTH, HEIGHT) and progressive.finished
    assert np.array_equal(progressive.colour(), demo_renderer.render(WIDTH, HEIGHT).colour)
    progressive.delete()


# The planner, with invented costs: seconds = overhead + cost of a unit x true work.

def simulate(planner, true_work, seconds_per_work, overhead=0.0):
    cumulative = np.concatenate([[0.0], np.cumsum(true_work)])
    first, bands = 0, []
    while first < len(true_work):
        rows = planner.next_rows(first)
        seconds = overhead + seconds_per_work * (cumulative[first + rows] - cumulative[first])
        planner.record(first, rows, seconds)
        bands.append((first, rows, seconds))
        first += rows
    return bands


def test_bands_of_uniform_rows_hold_what_the_budget_buys():
    planner = BandPlanner(0.025)
    planner.start(np.full(100, 10.0), 0.0001)  # a row costs 1 ms
    bands = simulate(planner, np.full(100, 10.0), 0.0001)
    assert [rows for _, rows, _ in bands] == [25, 25, 25, 25]


def test_bands_follow_the_predicted_work_from_cheap_sky_to_dear_objects():
    work = np.concatenate([np.full(60, 2.0), np.full(60, 12.0), np.full(60, 5.0)])
    planner = BandPlanner(0.025, minimum_rows=1)
    planner.start(work, 0.0002)
    bands = simulate(planner, work, 0.0002)
    assert sum(rows for _, rows, _ in bands) == 180
    assert all(seconds <= 0.025 * 1.0001 for _, _, seconds in bands)
    assert all(seconds >= 0.025 * 0.75 for _, _, seconds in bands[:-1])


def test_a_wrong_first_estimate_is_corrected_by_the_first_band():
    work = np.full(200, 10.0)
    planner = BandPlanner(0.025)
    planner.start(work, 0.00005)  # thinks a row costs 0.5 ms; it costs 2 ms
    bands = simulate(planner, work, 0.0002)
    assert bands[0][1] == 50 and bands[0][2] == pytest.approx(0.1)
    assert all(rows == 12 for _, rows, _ in bands[1:-1])


def test_rows_dearer_than_the_budget_still_go_in_the_smallest_band():
    work = np.array([1.0, 1000.0, 1.0, 1.0, 1.0, 1.0])
    planner = BandPlanner(0.025, minimum_rows=1)
    planner.start(work, 0.001)
    bands = simulate(planner, work, 0.001)
    assert [(first, rows) for first, rows, _ in bands] == [(0, 1), (1, 1), (2, 4)]
    planner = BandPlanner(0.025)
    planner.start(work, 0.001)
    assert [(first, rows) for first, rows, _ in simulate(planner, work, 0.001)] == [(0, 4), (4, 2)]


def test_a_fixed_overhead_makes_bands_smaller_not_larger():
    work = np.full(300, 10.0)
    planner = BandPlanner(0.025)
    planner.start(work, 0.0001)
    bands = simulate(planner, work, 0.0001, overhead=0.005)
    assert all(seconds <= 0.025 + 0.005 for _, _, seconds in bands)
    assert all(seconds <= 0.025 * 1.0001 for _, _, seconds in bands[1:])
