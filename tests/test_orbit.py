"""The editor camera's moves, as exact geometry: orbit keeps the distance, pan keeps the view
direction, dolly keeps the line of sight."""

import math

import numpy as np
import pytest

from qde.editor.orbit import MAX_ELEVATION, NEAREST, dolly, orbit, pan, pixel_size
from qde.foundation import Camera

FRONT = Camera(position=(0.0, 0.0, 5.0), target=(0.0, 0.0, 0.0), up=(0.0, 1.0, 0.0),
               fov_degrees=40.0)
DEMO = Camera(position=(4.4, 2.7, 5.6), target=(0.0, 0.45, -0.1), up=(0.0, 1.0, 0.0),
              fov_degrees=40.0)


def distance(camera):
    return float(np.linalg.norm(np.subtract(camera.position, camera.target)))


def test_a_quarter_turn_about_the_up_axis_moves_the_eye_from_front_to_side():
    turned = orbit(FRONT, math.pi / 2, 0.0)
    assert turned.position == pytest.approx((5.0, 0.0, 0.0), abs=1e-12)
    assert (turned.target, turned.up, turned.fov_degrees) == (FRONT.target, FRONT.up, 40.0)
    assert orbit(FRONT, -math.pi / 2, 0.0).position == pytest.approx((-5.0, 0.0, 0.0), abs=1e-12)
    assert orbit(FRONT, math.pi, 0.0).position == pytest.approx((0.0, 0.0, -5.0), abs=1e-12)


def test_pitch_raises_the_eye_on_its_circle_and_stops_short_of_the_pole():
    raised = orbit(FRONT, 0.0, math.radians(30.0))
    assert raised.position == pytest.approx((0.0, 5.0 * 0.5, 5.0 * math.sqrt(3) / 2), abs=1e-12)
    top = orbit(FRONT, 0.0, math.radians(120.0))
    elevation = math.asin(top.position[1] / 5.0)
    assert elevation == pytest.approx(MAX_ELEVATION) and top.position[2] > 0.0
    bottom = orbit(FRONT, 0.0, -10.0)
    assert math.asin(bottom.position[1] / 5.0) == pytest.approx(-MAX_ELEVATION)


def test_orbit_keeps_the_distance_and_the_target_of_any_camera():
    camera = DEMO
    for yaw, pitch in [(0.3, 0.1), (-1.2, 0.4), (2.0, -0.7), (0.01, 1.5)]:
        camera = orbit(camera, yaw, pitch)
        assert distance(camera) == pytest.approx(distance(DEMO), rel=1e-12)
        assert camera.target == DEMO.target


def test_orbit_about_a_tilted_up_axis_turns_about_that_axis():
    tilted = Camera(position=(5.0, 0.0, 0.0), target=(0.0, 0.0, 0.0), up=(0.0, 0.0, 2.0))
    assert orbit(tilted, math.pi / 2, 0.0).position == pytest.approx((0.0, 5.0, 0.0), abs=1e-12)


def test_a_camera_straight_above_its_target_still_orbits():
    above = Camera(position=(0.0, 5.0, 0.0), target=(0.0, 0.0, 0.0), up=(0.0, 1.0, 0.0))
    turned = orbit(above, 0.0, 0.0)
    assert distance(turned) == pytest.approx(5.0)
    assert math.asin(turned.position[1] / 5.0) == pytest.approx(MAX_ELEVATION)


def test_pan_moves_eye_and_target_equally_across_the_view():
    moved = pan(FRONT, 1.0, 2.0)  # right is +x, up is +y for a camera on +z
    assert moved.position == pytest.approx((1.0, 2.0, 5.0), abs=1e-12)
    assert moved.target == pytest.approx((1.0, 2.0, 0.0), abs=1e-12)
    shifted = pan(DEMO, 0.7, -0.3)
    delta_eye = np.subtract(shifted.position, DEMO.position)
    delta_target = np.subtract(shifted.target, DEMO.target)
    assert delta_eye == pytest.approx(delta_target, abs=1e-12)
    assert np.linalg.norm(delta_eye) == pytest.approx(math.hypot(0.7, 0.3))
    forward = np.subtract(DEMO.target, DEMO.position)
    assert float(delta_eye @ forward) == pytest.approx(0.0, abs=1e-12)


def test_a_pixel_at_the_target_spans_the_height_of_the_view_over_the_rows():
    assert pixel_size(FRONT, 100) == pytest.approx(2 * 5.0 * math.tan(math.radians(20.0)) / 100)


def test_dolly_scales_the_distance_along_the_line_of_sight():
    closer = dolly(FRONT, 0.5)
    assert closer.position == pytest.approx((0.0, 0.0, 2.5)) and closer.target == FRONT.target
    back = dolly(dolly(DEMO, 0.85), 1 / 0.85)
    assert back.position == pytest.approx(DEMO.position, abs=1e-12)
    assert distance(dolly(FRONT, 1e-9)) == pytest.approx(NEAREST)
    with pytest.raises(ValueError, match="positive"):
        dolly(FRONT, 0.0)
