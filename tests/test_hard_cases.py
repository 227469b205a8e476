"""Hard cases of sphere tracing (chapter "Hard cases"): each against an analytic or brute-force reference, for
every tracing option of the grid, on small images.  The scenes and the measurements are those of
qde.bench.hard_cases, which checks every frame it draws for NaN, infinity and step budgets; the tests assert
what the chapter claims of the measurements."""

import numpy as np
import pytest

from qde.bench.hard_cases import (BALLS, BUDGETS, DIRECTION, LARGEST_FACTOR, LIBRARY, OFFSETS, OMEGAS, ONE_CELL,
                                  SUN, TRACINGS, TWIST_SIZE, WITHOUT_FACTOR, Build, CheckedRenderer,
                                  altered_library, check_frame, ellipsoid, far_errors, far_scene,
                                  ground_shadow_factors, normal_errors, relaxed_shells, repeated,
                                  repetition_map_error, terminator_rows, trace_ellipsoid, trace_plane,
                                  trace_repetition, trace_twisted, twisted, twisted_references, plane_scene, rays)
from qde.compiler import compile_scene
from qde.render import TracingOptions, View, render_reference


def name(tracing):
    return (f"{tracing.max_steps}-{tracing.epsilon:g}-w{tracing.omega:g}"
            f"-{'candidate' if tracing.best_candidate else 'plain'}")


every_tracing = pytest.mark.parametrize("tracing", TRACINGS, ids=[name(t) for t in TRACINGS])


@pytest.fixture(scope="module")
def draw():
    """draw(compiled, tracing, view=..., shading=..., size=...) -> Frame, checked, one renderer per topology."""
    renderer = CheckedRenderer()
    yield renderer.draw
    renderer.delete()


def test_a_frame_with_a_ray_past_its_budget_is_refused(draw):
    """The check every measurement relies on can fail."""
    frame = draw(repeated(), TracingOptions(max_steps=64))
    with pytest.raises(ValueError, match="frame.steps"):
        check_frame(frame, TracingOptions(max_steps=frame.steps.max() - 1), 1)
    frame.colour[0, 0, 0] = np.nan
    with pytest.raises(ValueError, match="NaN"):
        check_frame(frame, TracingOptions(max_steps=64), 1)


# --- 1. a plane seen at grazing angles up to the horizon ------------------------------------------------------

@every_tracing
def test_a_plane_is_hit_where_the_analytic_ray_meets_it_up_to_the_horizon(draw, tracing):
    case = trace_plane(draw, tracing)
    assert case.wrong_hits == 0, "a hit where the plane lies beyond the maximum distance"
    assert case.wrong_misses_with_steps == 0, "a miss within reach by a ray with steps left"
    if tracing.best_candidate or case.needed_steps <= tracing.max_steps:
        assert case.wrong == 0
    assert case.through == 0, "a ray went through the plane"
    assert case.outside_hit_test == 0
    assert case.step_deviation <= 1, "the steps differ from equation (plane-steps)"


@pytest.mark.parametrize("step_scale", [1.0, 0.5])
def test_a_ray_that_runs_out_of_steps_towards_a_plane_is_shown_at_the_plane(draw, step_scale):
    """The candidate's point, where the last two samples of f point, is the exact hit on a plane,
    whatever the step scale."""
    compiled = plane_scene()
    tracing = TracingOptions(max_steps=24, epsilon=1e-4, step_scale=step_scale)
    frame = draw(compiled, tracing)
    camera, directions = rays(compiled)
    sine = -directions[..., 1]
    resolved = frame.hit & (frame.steps == tracing.max_steps)
    assert resolved.sum() > 500
    t_plane = camera.eye[1] / sine[resolved]
    assert np.allclose(frame.distance[resolved], t_plane, rtol=1e-3)


def test_the_fixed_rule_steps_towards_a_plane_by_omega_from_the_first_step(draw):
    """Keinert et al.'s rule over a plane: where every relaxed step passes the overlap test, omega (1 + s) <= 2,
    every step is omega times the distance, so the ray stops at the first i with
    (1 - omega s)^i <= epsilon / (s + epsilon), after i + 1 evaluations."""
    compiled = plane_scene()
    tracing = TracingOptions(max_steps=256, epsilon=1e-3, omega=1.6, relaxation="fixed")
    frame = draw(compiled, tracing)
    camera, directions = rays(compiled)
    sine = -directions[..., 1]
    arrived = frame.hit & (frame.steps < tracing.max_steps) & (tracing.omega * (1.0 + sine) <= 2.0)
    s = sine[arrived]
    predicted = np.ceil(np.log(tracing.epsilon / (s + tracing.epsilon)) / np.log(1.0 - tracing.omega * s)) + 1
    assert arrived.sum() > 4000
    assert np.abs(frame.steps[arrived] - predicted).max() <= 1


# --- 2. thin shells -------------------------------------------------------------------------------------------

@pytest.mark.parametrize("steps, epsilon", BUDGETS)
@pytest.mark.parametrize("candidate", [False, True])
def test_relaxation_steps_through_no_thin_shell(draw, steps, epsilon, candidate):
    plain, differences = relaxed_shells(draw, steps, epsilon, candidate)
    assert plain.hit.mean() > 0.05
    assert set(differences) == set(OMEGAS[1:])
    for difference in differences.values():
        assert len(difference.unexplained) == 0
        assert len(difference.pixels) <= 0.005 * plain.hit.size


# --- 3. a sphere scaled by (1, 1, 4) and (1, 1, 0.25) ---------------------------------------------------------

@pytest.mark.parametrize("factors", [(1.0, 1.0, 4.0), (1.0, 1.0, 0.25)])
@every_tracing
def test_a_scaled_sphere_is_the_analytic_ellipsoid(draw, factors, tracing):
    case = trace_ellipsoid(draw, ellipsoid(factors), factors, tracing)
    assert (case.outside, case.missed) == (0, 0)


def test_the_ellipsoid_check_catches_the_largest_scale_factor(draw, tmp_path):
    library = altered_library(tmp_path, "non_uniform_scale", LARGEST_FACTOR)
    for factors in ((1.0, 1.0, 4.0), (1.0, 1.0, 0.25)):
        compiled = ellipsoid(factors, library, "broken_non_uniform_scale")
        assert trace_ellipsoid(draw, compiled, factors, TracingOptions()).missed > 100


def test_a_replacement_that_changes_nothing_is_refused(tmp_path):
    with pytest.raises(ValueError, match="twisted_box.glsl"):
        altered_library(tmp_path, "twisted_box", ("no such text", "d"))


# --- 4. scene and camera moved together far from the world's origin --------------------------------------------

@pytest.mark.parametrize("grouped", [True, False], ids=["one-translation", "a-translation-each"])
@every_tracing
def test_a_scene_far_from_the_origin_looks_as_it_does_near_it(draw, grouped, tracing):
    hits, errors = far_errors(draw, tracing, grouped)
    assert hits > 0.5 and len(errors) == len(OFFSETS)
    assert max(largest for largest, _ in errors) <= 1.0 / 255.0


def test_world_coordinates_in_single_precision_break_the_same_check(draw):
    """origin (0, 0, 0) is plain world-space float32: the check above fails from 10^3 on."""
    errors = [largest for largest, _ in far_errors(draw, origin=(0.0, 0.0, 0.0))[1]]
    assert errors[0] <= 1.0 / 255.0 and min(errors[1:]) > 1.0 / 255.0


def test_folding_stops_at_a_rotation_above_the_translation(draw):
    """The limit the chapter names: a rotation above the far translation is evaluated at the large point."""
    largest_at_ten_thousand = far_errors(draw, turned=True)[1][OFFSETS.index(1e4)][0]
    assert largest_at_ten_thousand > 1.0 / 255.0


def test_the_compiler_folds_through_the_nodes_that_only_move_points():
    from qde.compiler.glsl import moved_point
    moves = {definition.id: moved_point(definition) for definition in LIBRARY if definition.output == "sdf"}
    passing = {"union", "intersection", "difference", "smooth_union", "smooth_intersection", "smooth_difference",
               "material"}
    assert {kind for kind, move in moves.items() if move == ""} == passing
    assert {kind: move for kind, move in moves.items() if move} == {"translate": "offset"}


def test_moving_the_camera_or_a_translation_changes_values_only():
    first = compile_scene(far_scene(1e4 * DIRECTION))
    second = compile_scene(far_scene(2e4 * DIRECTION))
    assert first.topology_key == second.topology_key
    assert first.origin == pytest.approx(tuple((0.5, 1.6, 4.0) + 1e4 * DIRECTION))
    assert np.abs(first.parameters).max() < 10.0 and np.abs(second.parameters).max() < 10.0
    assert first.glsl.count("vec2 qde_u") == 1, "only the material's call into the sphere adds a frame"


# --- 5. the camera inside a solid -----------------------------------------------------------------------------

def inside(where):
    """A scene whose camera is inside a solid."""
    scene = Build()
    solids = {
        "sphere": (scene.node("sphere", radius=1.0), (0.2, 0.1, 0.3)),
        "centre of a sphere": (scene.node("sphere", radius=1.0), (0.0, 0.0, 0.0)),
        "box": (scene.node("box", half_size=(1.0, 0.5, 2.0)), (0.5, 0.2, -1.0)),
        "below the ground": (scene.union(scene.node("plane"), scene.node("translate", scene.node("sphere"),
                                                                          offset=(0.0, 1.0, 0.0))), (0.0, -0.5, 2.0)),
        "twisted box": (scene.node("twisted_box", twist=2.0), (0.1, 0.5, 0.0)),
        "ellipsoid": (scene.node("non_uniform_scale", scene.node("sphere"), factors=(1.0, 1.0, 4.0)), (0.0, 0.0, 3.0)),
        "repetition": (scene.node("limited_repetition", scene.node("box", half_size=(0.3, 0.3, 0.3)),
                                  spacing=(1.0, 1.0, 1.0), limit=(2.0, 0.0, 2.0)), (1.1, 0.1, 0.9)),
    }
    shape, eye = solids[where]
    return compile_scene(scene.finish(scene.node("material", shape, colour=(0.3, 0.6, 0.9)), eye,
                                      np.add(eye, (0.3, -0.2, -1.0)), 60.0, [SUN]))


INSIDE = ("sphere", "centre of a sphere", "box", "below the ground", "twisted box", "ellipsoid", "repetition")


@pytest.mark.parametrize("where", INSIDE)
def test_a_camera_inside_a_solid_sees_the_solid_at_distance_zero_for_every_option(draw, where):
    compiled = inside(where)
    assert compiled.evaluate([compiled.camera.position])[0, 0] < 0.0
    frames = [draw(compiled, tracing, size=(64, 36)) for tracing in TRACINGS]
    first = frames[0]
    assert first.hit.all() and (first.distance == 0.0).all() and (first.steps == 1).all()
    for frame in frames[1:]:
        assert np.array_equal(frame.raw, first.raw) and np.array_equal(frame.colour, first.colour)
    reference = render_reference(compiled, 64, 36)
    check_frame(reference, TracingOptions(), len(compiled.lights))
    assert np.array_equal(reference.raw[..., :3], first.raw[..., :3])
    assert np.abs(reference.colour - first.colour).max() <= 2.0 / 255.0
    for kind in ("normals", "shadows", "steps", "slice"):
        draw(compiled, TracingOptions(), View(kind=kind), size=(64, 36))


# --- 6. shadow acne -------------------------------------------------------------------------------------------

@every_tracing
def test_a_plane_facing_its_lights_is_fully_lit(draw, tracing):
    hits, factors = ground_shadow_factors(draw, tracing)
    assert hits > 0.4 and factors.shape[1] == 3
    assert np.abs(factors - 1.0).max() <= 1e-3


@every_tracing
def test_the_terminator_of_a_sphere_darkens_monotonically(draw, tracing):
    """Along every row through the sphere, from its brightest pixel to the dark side, the brightness never
    rises; the light comes from the right, so the terminator runs down the middle of the sphere."""
    rows = terminator_rows(draw, tracing)
    assert len(rows) > 20
    for along in rows:
        assert along[0] > 0.3 and along.min() == 0.0
        assert np.diff(along).max() <= 1e-5


# --- 7. a limited repetition of a box off its cell's centre -----------------------------------------------------

def test_the_repetition_is_the_union_of_its_nine_boxes_in_numpy():
    assert repetition_map_error(repeated()) < 1e-12


@every_tracing
def test_the_repetition_traces_as_the_union_of_its_nine_boxes(draw, tracing):
    hits, differing, relative = trace_repetition(draw, tracing)
    assert hits > 0.1
    assert differing == 0
    assert relative <= 1e-5


def test_one_cell_instead_of_eight_is_caught(draw, tmp_path):
    """Evaluating the point's own cell and forgetting the other copies is not the union."""
    library = altered_library(tmp_path, "limited_repetition", *ONE_CELL)
    broken = repeated(library, "broken_limited_repetition")
    assert repetition_map_error(broken) > 0.1
    assert trace_repetition(draw, TracingOptions(), broken)[1] > 10


# --- 8. a twisted box ------------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def references():
    """Per hit threshold, the twisted box traced slowly but surely: steps of a quarter, 4000 of them."""
    return twisted_references()


@every_tracing
def test_the_twisted_box_with_its_lipschitz_factor_matches_a_careful_reference(draw, references, tracing):
    reference = references[tracing.epsilon]
    assert reference.steps.max() < 4000 and reference.hit.mean() > 0.1
    assert reference.hit.shape == (TWIST_SIZE[1], TWIST_SIZE[0])
    assert len(trace_twisted(draw, references, tracing).unexplained) == 0


def test_the_twisted_box_without_its_factor_is_caught(draw, references, tmp_path):
    library = altered_library(tmp_path, "twisted_box", WITHOUT_FACTOR)
    broken = twisted(library, "broken_twisted_box")
    assert len(trace_twisted(draw, references, TracingOptions(), broken).unexplained) > 10


# --- 9. normals -------------------------------------------------------------------------------------------------

@every_tracing
def test_normals_are_within_a_degree_of_the_analytic_ones_away_from_edges(draw, tracing):
    """Within 1 degree on the box's faces and on the large sphere; on any sphere within the tetrahedron's
    bias, atan(h / 2R) for the step h and the radius R (the chapter derives it), which is 1 degree at R = 29 h."""
    errors = normal_errors(draw, tracing)
    error, bias, curvature, away = errors.error, errors.bias, errors.curvature, errors.away
    assert away.mean() > 0.5 and np.isfinite(curvature).sum() > 500 and np.isinf(curvature).sum() > 300
    assert (error[away] <= 1.02 * bias[away] + 0.05).all()
    large = away & (curvature >= BALLS[0][1])
    assert bias[large].max() < 0.95 and error[large].max() <= 1.0
    assert bias[curvature == BALLS[1][1]].max() > 1.0, "the small sphere shows where the bias exceeds a degree"
