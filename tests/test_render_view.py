"""The render view widget under Xvfb, driven by real mouse events: it refines to the
off-screen picture, looks around without touching the project, follows value edits without
compiling, and keeps the last picture when a node breaks the shader."""

import json
from pathlib import Path

import numpy as np
import pytest

from qde.editor.render_view import RenderView  # imports qde.render first: EGL for PyOpenGL

from qde.app import Document, commands
from qde.compiler import compile_scene
from qde.editor.qt import QtCore, QtGui, QtWidgets, Qt, use_gl33_core
from qde.model import NodeLibrary, load_project
from qde.model.project import project_document
from qde.render import View

BUILD = Path(__file__).resolve().parent.parent / "build"
DEMO = BUILD / "qde" / "projects" / "demo.json"
WIDTH, HEIGHT = 160, 90
REFINED_WITHIN_MS = 30000

use_gl33_core()  # before pytest-qt makes the application and any GL widget exists


@pytest.fixture
def project():
    return load_project(DEMO)


@pytest.fixture
def view(qtbot):
    made = RenderView(preview_divisor=4, idle_delay=0.2)  # longer than a step of a drag
    made.setFixedSize(WIDTH, HEIGHT)
    qtbot.addWidget(made)
    made.show()
    qtbot.waitExposed(made)
    return made


def refined_image(qtbot, view):
    """Wait until the view has refined its picture; the picture as (H, W, 3) uint8."""
    qtbot.waitUntil(lambda: view.is_refined, timeout=REFINED_WITHIN_MS)
    return pixels(view.grab_image())


def pixels(image):
    image = image.convertToFormat(QtGui.QImage.Format.Format_RGB888)
    data = np.frombuffer(image.bits().asstring(image.sizeInBytes()), np.uint8)
    rows = data.reshape(image.height(), image.bytesPerLine())
    return rows[:, :image.width() * 3].reshape(image.height(), image.width(), 3).copy()


def offscreen(view, shown=View()):
    """What the view's renderer draws off screen now, rounded to 8 bits."""
    view.makeCurrent()
    try:
        colour = view.renderer.render(WIDTH, HEIGHT, view=shown).colour[..., :3]
    finally:
        view.doneCurrent()
    return np.clip(np.rint(colour * 255.0), 0, 255).astype(int)


def drag(qtbot, view, button, start, end, modifier=Qt.KeyboardModifier.NoModifier, steps=8):
    """Press, move in steps and release, as a hand would; each move is a QMouseEvent."""
    start, end = QtCore.QPoint(*start), QtCore.QPoint(*end)
    qtbot.mousePress(view, button, modifier, start)
    for step in range(1, steps + 1):
        point = start + (end - start) * step / steps
        move = QtGui.QMouseEvent(QtCore.QEvent.Type.MouseMove, QtCore.QPointF(point),
                                 Qt.MouseButton.NoButton, button, modifier)
        QtWidgets.QApplication.sendEvent(view, move)
        qtbot.wait(5)
    qtbot.mouseRelease(view, button, modifier, end)


def test_the_view_refines_to_the_off_screen_picture(qtbot, view, project):
    frames = []
    view.frame_drawn.connect(lambda fps, w, h, preview: frames.append((w, h, preview, fps)))
    with qtbot.waitSignal(view.compile_succeeded):
        view.show_scene(project.scenes.root)
    shown = refined_image(qtbot, view)
    # Enough: the std only rules out two blank pictures agreeing; the comparison that
    # follows is exact, and the off-screen renderer is held against the reference
    # renderer (test_render_scenes) and against closed forms (test_truth).
    assert shown.std() > 10.0
    assert np.abs(shown.astype(int) - offscreen(view)).max() <= 1
    assert [frame[:3] for frame in frames] == [(40, 23, True), (WIDTH, HEIGHT, False)]
    assert all(fps > 0.0 for *_, fps in frames)


def test_a_drag_turns_the_view_and_leaves_the_project_alone(qtbot, view):
    document = Document.open(DEMO)
    project = document.project
    saved = json.dumps(project_document(project))
    scene_camera = compile_scene(project.scenes.root).camera
    view.show_scene(project.scenes.root)
    before = refined_image(qtbot, view)
    frames = []
    view.frame_drawn.connect(lambda fps, w, h, preview: frames.append((w, h, preview)))
    drag(qtbot, view, Qt.MouseButton.LeftButton, (60, 45), (100, 45))
    turned = view.view_camera()
    assert frames and set(frames) == {(40, 23, True)}  # while the mouse moves: previews
    after = refined_image(qtbot, view)
    assert frames[-1] == (WIDTH, HEIGHT, False)
    assert turned != scene_camera and turned.target == scene_camera.target
    assert np.linalg.norm(np.subtract(turned.position, turned.target)) == pytest.approx(
        np.linalg.norm(np.subtract(scene_camera.position, scene_camera.target)))
    assert (after != before).any(axis=2).mean() > 0.05
    assert np.abs(after.astype(int) - offscreen(view)).max() <= 1
    assert json.dumps(project_document(project)) == saved
    assert not document.modified and document.history.undo_text == ""
    assert compile_scene(project.scenes.root).camera == scene_camera


def test_pan_and_zoom_move_the_editor_camera_and_reset_brings_back_the_scene(qtbot, view,
                                                                              project):
    view.show_scene(project.scenes.root)
    first = refined_image(qtbot, view)
    scene_camera = view.view_camera()
    drag(qtbot, view, Qt.MouseButton.MiddleButton, (80, 45), (90, 40))
    panned = view.view_camera()
    shift = np.subtract(panned.position, scene_camera.position)
    assert shift == pytest.approx(np.subtract(panned.target, scene_camera.target))
    assert np.linalg.norm(shift) > 0.0
    drag(qtbot, view, Qt.MouseButton.LeftButton, (80, 45), (70, 50),
         Qt.KeyboardModifier.ShiftModifier)
    assert view.view_camera().target != panned.target  # Shift + left pans too
    wheel = QtGui.QWheelEvent(QtCore.QPointF(80, 45), QtCore.QPointF(view.mapToGlobal(
        QtCore.QPoint(80, 45))), QtCore.QPoint(), QtCore.QPoint(0, 120),
        Qt.MouseButton.NoButton, Qt.KeyboardModifier.NoModifier, Qt.ScrollPhase.NoScrollPhase,
        False)
    before_zoom = view.view_camera()
    QtWidgets.QApplication.sendEvent(view, wheel)
    zoomed = view.view_camera()
    distance = lambda c: np.linalg.norm(np.subtract(c.position, c.target))  # noqa: E731
    assert distance(zoomed) == pytest.approx(0.85 * distance(before_zoom))
    assert (refined_image(qtbot, view) != first).any()
    view.reset_camera()
    assert view.view_camera() == scene_camera
    assert np.array_equal(refined_image(qtbot, view), first)


def test_a_value_edit_changes_the_picture_without_a_compile_and_undo_restores_it(qtbot, view):
    document = Document.open(DEMO)
    view.show_scene(document.scene)
    before = refined_image(qtbot, view)
    compiles = view.renderer.compile_count
    document.do(commands.SetValue(document.scene, "ground_look", "colour", (0.3, 0.5, 0.3)))
    after = refined_image(qtbot, view)
    assert view.renderer.compile_count == compiles
    assert (after != before).any(axis=2).mean() > 0.01
    assert np.abs(after.astype(int) - offscreen(view)).max() <= 1
    document.undo()
    assert np.array_equal(refined_image(qtbot, view), before)
    assert view.renderer.compile_count == compiles


def test_the_scene_camera_set_from_the_view_shows_what_the_view_showed(qtbot, view):
    document = Document.open(DEMO)
    view.show_scene(document.scene)
    original = refined_image(qtbot, view)
    drag(qtbot, view, Qt.MouseButton.LeftButton, (60, 45), (90, 60))
    turned, turned_camera = refined_image(qtbot, view), view.view_camera()
    document.do(commands.set_camera(document.scene, turned_camera, document.project.library))
    assert compile_scene(document.scene).camera == turned_camera
    view.reset_camera()  # now the scene's camera is the one the view had
    assert view.view_camera() == turned_camera
    assert np.abs(refined_image(qtbot, view).astype(int) - turned.astype(int)).max() <= 1
    document.undo()  # the view follows the scene's camera back
    assert np.array_equal(refined_image(qtbot, view), original)


def test_a_debug_view_compiles_once_and_the_time_not_at_all(qtbot, view, project):
    view.show_scene(project.scenes.root)
    shaded = refined_image(qtbot, view)
    compiles = view.renderer.compile_count
    view.set_view_kind("normals")
    normals = refined_image(qtbot, view)
    assert view.view_kind == "normals" and (normals != shaded).any(axis=2).mean() > 0.5
    assert np.abs(normals.astype(int) - offscreen(view, View(kind="normals"))).max() <= 1
    assert view.renderer.compile_count == compiles + 1
    view.set_time(2.0)
    refined_image(qtbot, view)
    view.set_view_kind("shaded")
    refined_image(qtbot, view)
    assert view.renderer.compile_count == compiles + 1
    with pytest.raises(ValueError, match="kind"):
        view.set_view_kind("x-ray")


def test_showing_another_scene_compiles_it_and_draws_it(qtbot, view, project):
    view.show_scene(project.scenes.root)
    main = refined_image(qtbot, view)
    child = project.scenes.root.children[0]
    with qtbot.waitSignal(view.compile_succeeded):
        view.show_scene(child)
    other = refined_image(qtbot, view)
    assert (other != main).any(axis=2).mean() > 0.05
    assert view.view_camera() == compile_scene(child).camera


def test_a_broken_node_keeps_the_last_picture_and_is_named(qtbot, view, tmp_path):
    sphere = json.loads((BUILD / "qde" / "nodes" / "sphere.json").read_text())
    sphere.update(id="wobbly_sphere", name="Wobbly sphere",
                  glsl=["return vec2(length(p) - radius * wobble, 0.0);"])
    (tmp_path / "wobbly_sphere.json").write_text(json.dumps(sphere))
    project = load_project(DEMO, NodeLibrary.load(tmp_path))
    graph = project.scenes.root.graph
    view.show_scene(project.scenes.root)
    graph.remove_node("dome")
    good = refined_image(qtbot, view)
    compiles = view.renderer.compile_count
    failures = []
    view.compile_failed.connect(lambda node, message: failures.append((node, message)))
    graph.add_node(project.library["wobbly_sphere"], {"radius": 0.6}, node_id="wobbly")
    graph.connect("wobbly", "dome_place", "shape")
    qtbot.waitUntil(lambda: bool(failures))  # taken in the next turn of the event loop
    assert len(failures) == 1 and failures[0][0] == "wobbly" and "wobble" in failures[0][1]
    graph.set_value("wobbly", "radius", 0.7)  # the same broken topology: not compiled again
    qtbot.wait(100)
    assert len(failures) == 1 and view.renderer.compile_count == compiles
    assert np.array_equal(refined_image(qtbot, view), good)
    with qtbot.waitSignal(view.compile_succeeded):
        graph.remove_node("wobbly")
    assert np.array_equal(refined_image(qtbot, view), good)


def test_a_repetition_whose_shape_reaches_too_far_is_named_in_a_warning(qtbot, view, project):
    view.show_scene(project.scenes.root)
    refined_image(qtbot, view)
    warnings = []
    view.warned.connect(warnings.append)
    graph = project.scenes.root.graph
    spacing = graph.node("beads").value("spacing")
    graph.set_value("beads", "spacing", (0.03, 1.0, 1.0))  # beads of radius 0.16
    qtbot.waitUntil(lambda: bool(warnings))
    (node_id, sentence), = warnings[-1]
    assert node_id == "beads" and "reaches beyond four cells" in sentence
    graph.set_value("beads", "spacing", spacing)
    qtbot.waitUntil(lambda: warnings[-1] == ())


def test_a_camera_without_a_view_direction_is_reported_and_not_drawn(qtbot, view, project):
    view.show_scene(project.scenes.root)
    good = refined_image(qtbot, view)
    failures = []
    view.compile_failed.connect(lambda node, message: failures.append((node, message)))
    graph = project.scenes.root.graph
    graph.set_value("camera", "target", graph.node("camera").value("position"))
    qtbot.waitUntil(lambda: bool(failures))
    assert failures and failures[0][0] == "" and "view direction" in failures[0][1]
    assert np.array_equal(refined_image(qtbot, view), good)
    with qtbot.waitSignal(view.compile_succeeded):
        graph.set_value("camera", "target", (0.0, 0.45, -0.1))


def test_a_view_in_a_dock_that_is_undocked_draws_its_picture_again(qtbot, project):
    window = QtWidgets.QMainWindow()
    qtbot.addWidget(window)
    window.setCentralWidget(QtWidgets.QLabel("graph"))
    dock = QtWidgets.QDockWidget("Render view", window)
    view = RenderView(preview_divisor=4, idle_delay=0.05)
    view.setFixedSize(WIDTH, HEIGHT)
    dock.setWidget(view)
    window.addDockWidget(Qt.DockWidgetArea.RightDockWidgetArea, dock)
    window.show()
    qtbot.waitExposed(window)
    view.show_scene(project.scenes.root)
    docked = refined_image(qtbot, view)
    first_renderer = view.renderer
    dock.setFloating(True)  # Qt gives the view a new window, and a new GL context
    qtbot.waitUntil(lambda: view.renderer is not first_renderer and view.is_refined,
                    timeout=REFINED_WITHIN_MS)
    assert np.array_equal(refined_image(qtbot, view), docked)
