# Not in the book: the harness of the tests (an X server, a user's mouse), not a test of QDE.
"""The test harness, kept out of the book: a virtual X server for the tests that open windows,
started once per test session when there is no display (pytest -p harness), and the mouse of
a user, for the tests of the node graph and the editor."""

import os
import shutil

import pytest

from qde.editor.qt import Qt, QtCore, QtGui, QtTest, QtWidgets
from qde.render.context import release_headless_context

LEFT = Qt.MouseButton.LeftButton
NO_KEYS = Qt.KeyboardModifier.NoModifier

_server = None


def pytest_configure(config):
    """Start Xvfb and point DISPLAY at it, unless a display exists or Xvfb is missing."""
    global _server
    if os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY") or not shutil.which("Xvfb"):
        return
    from qde.editor.display import VirtualDisplay

    _server = VirtualDisplay()


def pytest_unconfigure(config):
    """Stop the X server of the session, unless Qt still holds a connection to it: Qt's
    application lives until the interpreter exits, and the server (started with -terminate)
    ends by itself when that last client goes; killing it first would make Qt abort."""
    if _server is not None and QtWidgets.QApplication.instance() is None:
        _server.stop()


def qtest():
    """Qt's QTest, which sends real mouse and key events."""
    return QtTest.QTest


def at(view, scene_point):
    """The point of the viewport where scene_point is drawn."""
    return view.mapFromScene(scene_point)


def port_point(view, node_id, input=None):
    """Where a node's output port (or its input port called input) is in the viewport."""
    item = view.node_item(node_id)
    port = item.output if input is None else item.inputs[input]
    return at(view, port.scenePos())


def title_point(view, node_id):
    """A point on the title of a node in the viewport."""
    return at(view, view.node_item(node_id).scenePos() + QtCore.QPointF(50.0, 10.0))


def move_mouse(view, point, buttons=Qt.MouseButton.NoButton, modifier=NO_KEYS):
    """Move the mouse over the viewport to point, with buttons held down.

    QTest.mouseMove of Qt 5 moves the cursor, and the event that the move
    causes holds no buttons, which ends a rubber band; so a move during a drag
    is sent as Qt's own mouse event, with the buttons."""
    if buttons == Qt.MouseButton.NoButton:
        qtest().mouseMove(view.viewport(), point)
        return
    event = QtGui.QMouseEvent(QtCore.QEvent.Type.MouseMove, QtCore.QPointF(point),
                              QtCore.QPointF(view.viewport().mapToGlobal(point)),
                              Qt.MouseButton.NoButton, buttons, modifier)
    QtWidgets.QApplication.sendEvent(view.viewport(), event)


def drag(view, start, end, button=LEFT, steps=6, modifier=NO_KEYS, before_release=None):
    """Press at start, move in steps to end, release: a real drag on the viewport."""
    test = qtest()
    test.mousePress(view.viewport(), button, modifier, start)
    for step in range(1, steps + 1):
        move_mouse(view, start + (end - start) * step / steps, button, modifier)
    if before_release is not None:
        before_release()
    test.mouseRelease(view.viewport(), button, modifier, end)


def empty_spot(view):
    """A point of the viewport with no item under it."""
    for x in range(20, view.viewport().width(), 37):
        for y in range(20, view.viewport().height(), 41):
            spot = QtCore.QPoint(x, y)
            if not view.items(QtCore.QRect(spot.x() - 12, spot.y() - 12, 24, 24)):
                return spot
    raise AssertionError("no empty spot in the view")


@pytest.fixture(autouse=True)
def free_the_thread_for_qt(request):
    """A test with Qt windows may open GL contexts of GLX, which a thread cannot make current
    while the headless EGL context of earlier tests is current: release that one first."""
    if "qtbot" in request.fixturenames:
        release_headless_context()
    yield


def pytest_sessionfinish(session):
    """Qt's windows of earlier tests free their GL objects at exit, in their own contexts,
    which they cannot make current while a later test's headless EGL context is current."""
    release_headless_context()
