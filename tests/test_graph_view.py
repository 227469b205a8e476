"""The node graph view, driven like a user drives it: real key presses, clicks and drags."""

from pathlib import Path

import pytest

pytest.importorskip("PyQt5")


from qde.app import NODES_MIME_TYPE, Document, commands  # noqa: E402
from qde.editor.graph_view import MAX_ZOOM, MIN_ZOOM, GraphView  # noqa: E402
from qde.editor.node_items import ERROR_COLOUR, PORT_COLOURS, NodeItem  # noqa: E402
from qde.editor.qt import QtCore, QtGui, QtWidgets, Qt  # noqa: E402
from harness import (at, drag, empty_spot, move_mouse, port_point, qtest,  # noqa: E402
                     title_point)

DEMO = Path(__file__).resolve().parent.parent / "build" / "qde" / "projects" / "demo.json"
LEFT, MIDDLE, RIGHT = (Qt.MouseButton.LeftButton, Qt.MouseButton.MiddleButton,
                       Qt.MouseButton.RightButton)
NO_KEYS = Qt.KeyboardModifier.NoModifier


@pytest.fixture
def document():
    return Document.open(DEMO)


@pytest.fixture
def view(qtbot, document):
    made = GraphView(document)
    qtbot.addWidget(made)
    made.resize(1200, 800)
    made.show()
    qtbot.waitExposed(made)
    made.setFocus()
    yield made
    made.detach()


# Helpers: the model's side and the user's side

def add(document, type_id, position):
    """Add a node through a command (not through the view) and return its id."""
    definition = document.project.library[type_id]
    return document.do(commands.AddNode(document.scene, definition, position)).node_id


def graph(view):
    return view.document.scene.graph


def assert_items_match(view):
    """The view shows exactly the nodes and connections of the current scene's graph."""
    nodes = {node.id for node in graph(view).nodes}
    assert set(view.node_items()) == nodes
    assert set(view.edge_items()) == set(graph(view).connections)
    items = view.scene().items()
    assert sum(isinstance(item, NodeItem) for item in items) == len(nodes)
    for node in graph(view).nodes:
        assert view.node_item(node.id).pos() == QtCore.QPointF(*node.position)


def snapshot(view):
    """What the graph holds, as plain values."""
    return ([(n.id, n.definition.id, n.position) for n in graph(view).nodes],
            graph(view).connections)


def frame_on(view, *node_ids):
    view.document.select_nodes(node_ids)
    view.frame_selection()


# Drawing

def test_items_show_the_graph_with_ports_only(view, document):
    assert_items_match(view)
    translate = view.node_item("dome_place")
    assert set(translate.inputs) == {"shape"}, "parameters are not ports"
    assert translate.output is not None and translate.output.type == "sdf"
    out = view.node_item("out")
    assert out.output is None
    assert [port.type for port in out.inputs.values()] == ["sdf", "camera", "light", "post"]
    assert len(set(PORT_COLOURS.values())) == len(PORT_COLOURS)


def test_scene_change_shows_the_other_graph(view, document):
    other = [scene for scene in document.project.scenes if scene.name == "Operations"][0]
    document.select_scene(other)
    assert_items_match(view)
    add(document, "sphere", (0.0, 1200.0))
    assert_items_match(view)


# Adding nodes

def test_tab_sphere_enter_adds_a_sphere_at_the_cursor(view, document, qtbot):
    spot = empty_spot(view)
    qtest().mouseMove(view.viewport(), spot)
    before = {node.id for node in graph(view).nodes}
    qtbot.keyClick(view, Qt.Key.Key_Tab)
    assert view.search.isVisible()
    qtbot.keyClicks(view.search.field, "sphere")
    assert view.search.matches() == ["sphere"]
    qtbot.keyClick(view.search.field, Qt.Key.Key_Return)
    assert not view.search.isVisible()
    (new,) = {node.id for node in graph(view).nodes} - before
    assert graph(view).node(new).definition.id == "sphere"
    assert view.node_item(new).sceneBoundingRect().contains(view.mapToScene(spot))
    assert document.selection == {new}
    document.undo()
    assert_items_match(view)
    document.redo()
    assert_items_match(view)


def test_the_search_groups_filters_and_closes(view, document, qtbot):
    view.open_search(empty_spot(view))
    headings = [view.search.list.topLevelItem(i).text(0)
                for i in range(view.search.list.topLevelItemCount())]
    assert headings[:2] == ["Primitive", "Operation"]
    assert len(view.search.matches()) == len(document.project.library)
    qtbot.keyClicks(view.search.field, "repet")
    assert set(view.search.matches()) == {"infinite_repetition", "limited_repetition",
                                          "polar_repetition"}
    qtbot.keyClick(view.search.field, Qt.Key.Key_Down)
    qtbot.keyClick(view.search.field, Qt.Key.Key_Escape)
    assert not view.search.isVisible()
    assert document.history.undo_text == ""


def test_right_click_opens_the_search_and_down_picks_the_second(view, document, qtbot):
    spot = empty_spot(view)
    qtest().mouseClick(view.viewport(), RIGHT, NO_KEYS, spot)
    assert view.search.isVisible()
    qtbot.keyClicks(view.search.field, "box")
    first, second = view.search.matches()[:2]
    qtbot.keyClick(view.search.field, Qt.Key.Key_Down)
    qtbot.keyClick(view.search.field, Qt.Key.Key_Enter)
    assert graph(view).nodes[-1].definition.id == second != first


# Connecting

@pytest.fixture
def free_pair(view, document):
    """A new sphere and a new translation far from the demo's nodes, in view."""
    sphere = add(document, "sphere", (2000.0, 0.0))
    move = add(document, "translate", (2250.0, 40.0))
    frame_on(view, sphere, move)
    return sphere, move


def test_dragging_an_output_onto_an_input_connects(view, document, free_pair):
    sphere, move = free_pair
    drag(view, port_point(view, sphere), port_point(view, move, "shape"))
    assert graph(view).connections_into(move, "shape")[0].source == sphere
    assert_items_match(view)
    document.undo()
    assert not graph(view).connections_into(move, "shape")
    assert_items_match(view)


def test_dragging_an_input_onto_an_output_connects(view, document, free_pair):
    sphere, move = free_pair
    drag(view, port_point(view, move, "shape"), port_point(view, sphere))
    assert graph(view).connections_into(move, "shape")[0].source == sphere
    assert_items_match(view)


def _refused_case(view, document, case):
    sphere = add(document, "sphere", (2000.0, 0.0))
    move = add(document, "translate", (2250.0, 40.0))
    other = add(document, "translate", (2500.0, 40.0))
    camera = add(document, "camera", (2000.0, 150.0))
    document.do(commands.Connect(document.scene, move, other, "shape"))
    frame_on(view, sphere, move, other, camera)
    if case == "type":
        return camera, move
    if case == "cycle":
        return other, move
    return sphere, other                 # occupied: other.shape is fed by move


@pytest.mark.parametrize("case", ["type", "cycle", "occupied"])
def test_a_refused_drag_changes_nothing_and_says_why(view, document, qtbot, case):
    source, target = _refused_case(view, document, case)
    reason = graph(view).refusal(source, target, "shape")
    assert reason
    messages = []
    view.status_message.connect(messages.append)
    connections, undo_text = graph(view).connections, document.history.undo_text
    seen = {}

    def look():
        port = view.node_item(target).inputs["shape"]
        seen["port"] = port.state
        seen["rubber"] = view._connection_drag.rubber.pen().color().name()

    drag(view, port_point(view, source), port_point(view, target, "shape"), before_release=look)
    assert seen == {"port": "refused", "rubber": QtGui.QColor(ERROR_COLOUR).name()}
    assert reason in messages
    assert graph(view).connections == connections
    assert document.history.undo_text == undo_text
    assert_items_match(view)
    assert view.node_item(target).inputs["shape"].state is None


def test_dragging_an_output_onto_an_output_is_refused(view, document, free_pair):
    sphere, move = free_pair
    messages = []
    view.status_message.connect(messages.append)
    drag(view, port_point(view, sphere), port_point(view, move))
    assert not graph(view).connections_into(move)
    assert any("output" in message for message in messages)


def test_dragging_an_edge_off_its_input_disconnects(view, document):
    frame_on(view, "dome", "dome_place")
    (connection,) = graph(view).connections_into("dome_place", "shape")
    start = port_point(view, "dome_place", "shape")
    drag(view, start, start + QtCore.QPoint(0, 300))
    assert not graph(view).connections_into("dome_place", "shape")
    assert connection not in view.edge_items()
    document.undo()
    assert graph(view).connections_into("dome_place", "shape") == (connection,)
    assert view.edge_item(connection).isVisible()
    assert_items_match(view)


def test_dragging_an_edge_to_another_input_reconnects_in_one_step(view, document):
    move = add(document, "translate", (180.0, 40.0))
    frame_on(view, "dome", "dome_place", move)
    undo_text = document.history.undo_text
    drag(view, port_point(view, "dome_place", "shape"), port_point(view, move, "shape"))
    assert not graph(view).connections_into("dome_place", "shape")
    assert graph(view).connections_into(move, "shape")[0].source == "dome"
    document.undo()
    assert graph(view).connections_into("dome_place", "shape")[0].source == "dome"
    assert not graph(view).connections_into(move, "shape")
    assert_items_match(view)
    assert document.history.undo_text == undo_text, "the reconnection was one step"


def test_esc_ends_a_connection_drag_without_a_change(view, document, qtbot, free_pair):
    sphere, move = free_pair
    undo_text = document.history.undo_text
    target = port_point(view, move, "shape")
    drag(view, port_point(view, sphere), target,
         before_release=lambda: qtbot.keyClick(view, Qt.Key.Key_Escape))
    assert not graph(view).connections_into(move)
    assert document.history.undo_text == undo_text
    assert view.node_item(move).inputs["shape"].state is None
    assert_items_match(view)


# Moving and selecting

def test_dragging_selected_nodes_moves_them_in_one_undo_step(view, document):
    frame_on(view, "dome", "plinth")
    document.select_nodes(["dome", "plinth"])
    before = {i: graph(view).node(i).position for i in ("dome", "plinth", "ring")}
    undo_before = document.history.undo_text
    start = title_point(view, "dome")
    drag(view, start, start + QtCore.QPoint(80, 40), steps=8)
    after = {i: graph(view).node(i).position for i in before}
    shift = (after["dome"][0] - before["dome"][0], after["dome"][1] - before["dome"][1])
    assert shift[0] > 10 and shift[1] > 5
    assert after["plinth"] == (before["plinth"][0] + shift[0], before["plinth"][1] + shift[1])
    assert after["ring"] == before["ring"]
    assert_items_match(view)
    document.undo()
    assert {i: graph(view).node(i).position for i in before} == before
    assert document.history.undo_text == undo_before
    assert_items_match(view)


def test_clicking_selects_and_the_document_selection_shows(view, document):
    qtest().mouseClick(view.viewport(), LEFT, NO_KEYS, title_point(view, "ring"))
    assert document.selection == {"ring"}
    qtest().mouseClick(view.viewport(), LEFT, Qt.KeyboardModifier.ControlModifier,
                       title_point(view, "dome"))
    assert document.selection == {"ring", "dome"}
    document.select_nodes(["plinth"])
    assert [i for i, item in view.node_items().items() if item.isSelected()] == ["plinth"]


def test_the_connections_of_selected_nodes_are_lit(view, document):
    document.select_nodes(["dome_place"])
    lit = {c for c, edge in view.edge_items().items() if edge.pen().widthF() > 2.5}
    assert lit == {c for c in graph(view).connections if "dome_place" in (c.source, c.target)}


def test_a_rubber_band_selects_the_nodes_it_touches(view, document):
    frame_on(view, "dome", "plinth")
    document.select_nodes([])
    box = view.node_item("dome").sceneBoundingRect().united(
        view.node_item("dome_place").sceneBoundingRect())
    start = at(view, box.topLeft() - QtCore.QPointF(15.0, 15.0))
    end = at(view, box.bottomRight() - QtCore.QPointF(20.0, 20.0))
    drag(view, start, end)
    assert document.selection == {"dome", "dome_place"}


def test_select_all_and_frame(view, document, qtbot):
    qtbot.keyClick(view, Qt.Key.Key_A, Qt.KeyboardModifier.ControlModifier)
    assert document.selection == {node.id for node in graph(view).nodes}
    document.select_nodes(["ring"])
    qtbot.keyClick(view, Qt.Key.Key_F)
    centre = view.mapToScene(view.viewport().rect().center())
    assert view.node_item("ring").sceneBoundingRect().adjusted(-40, -40, 40, 40).contains(centre)
    qtbot.keyClick(view, Qt.Key.Key_Home)
    assert all_shown(view)


# Zooming and panning

def wheel(view, point, steps):
    event = QtGui.QWheelEvent(QtCore.QPointF(point),
                              QtCore.QPointF(view.viewport().mapToGlobal(point)),
                              QtCore.QPoint(0, 0), QtCore.QPoint(0, 120 * steps),
                              Qt.MouseButton.NoButton, NO_KEYS, Qt.ScrollPhase.NoScrollPhase, False)
    QtWidgets.QApplication.sendEvent(view.viewport(), event)


def test_the_wheel_zooms_around_the_cursor_within_limits(view):
    point = QtCore.QPoint(300, 200)
    under = view.mapToScene(point)
    zoom = view.transform().m11()
    wheel(view, point, 2)
    assert view.transform().m11() > zoom
    assert QtCore.QLineF(view.mapToScene(point), under).length() < 2.0 / view.transform().m11()
    for _ in range(40):
        wheel(view, point, 3)
    assert view.transform().m11() == pytest.approx(MAX_ZOOM)
    for _ in range(80):
        wheel(view, point, -3)
    assert view.transform().m11() == pytest.approx(MIN_ZOOM)


def all_shown(view):
    shown = view.mapToScene(view.viewport().rect()).boundingRect()
    return all(shown.contains(item.sceneBoundingRect()) for item in view.node_items().values())


def test_a_new_view_fits_the_graph_until_the_user_zooms(view, qtbot):
    assert all_shown(view)
    view.resize(500, 300)
    qtbot.wait(20)
    assert all_shown(view)
    wheel(view, QtCore.QPoint(200, 150), 3)
    zoom = view.transform().m11()
    view.resize(900, 700)
    qtbot.wait(20)
    assert view.transform().m11() == zoom


def test_the_middle_button_pans(view, document):
    positions = {node.id: node.position for node in graph(view).nodes}
    before = view.mapToScene(QtCore.QPoint(400, 400))
    drag(view, QtCore.QPoint(400, 400), QtCore.QPoint(500, 450), button=MIDDLE)
    shift = view.mapToScene(QtCore.QPoint(400, 400)) - before
    zoom = view.transform().m11()
    assert shift.x() == pytest.approx(-100 / zoom, abs=2)
    assert shift.y() == pytest.approx(-50 / zoom, abs=2)
    assert {node.id: node.position for node in graph(view).nodes} == positions


# Deleting, duplicating, copying, pasting

@pytest.mark.parametrize("key", [Qt.Key.Key_Delete, Qt.Key.Key_Backspace])
def test_delete_removes_the_selection_and_undo_brings_back_its_connections(view, document,
                                                                           qtbot, key):
    touching = [c for c in graph(view).connections if "dome_place" in (c.source, c.target)]
    document.select_nodes(["dome_place", "ring"])
    qtbot.keyClick(view, key)
    assert "dome_place" not in view.node_items() and "ring" not in view.node_items()
    assert_items_match(view)
    document.undo()
    assert set(touching) <= set(graph(view).connections)
    assert_items_match(view)
    document.redo()
    assert_items_match(view)


def test_ctrl_d_duplicates_with_inner_connections(view, document, qtbot):
    nodes, connections = len(graph(view).nodes), len(graph(view).connections)
    document.select_nodes(["dome", "dome_place"])
    qtbot.keyClick(view, Qt.Key.Key_D, Qt.KeyboardModifier.ControlModifier)
    assert len(graph(view).nodes) == nodes + 2
    assert len(graph(view).connections) == connections + 1
    new = document.selection
    assert len(new) == 2 and not new & {"dome", "dome_place"}
    (inner,) = [c for c in graph(view).connections if c.target in new]
    assert inner.source in new
    assert_items_match(view)
    document.undo()
    assert len(graph(view).nodes) == nodes
    assert_items_match(view)


def test_copy_switch_scene_paste_brings_nodes_and_inner_connections(view, document, qtbot):
    document.select_nodes(["dome", "dome_place"])
    qtbot.keyClick(view, Qt.Key.Key_C, Qt.KeyboardModifier.ControlModifier)
    data = QtWidgets.QApplication.clipboard().mimeData()
    assert data.hasFormat(NODES_MIME_TYPE) and data.hasText()
    other = [scene for scene in document.project.scenes if scene.name == "Replication"][0]
    document.select_scene(other)
    nodes, connections = len(other.graph.nodes), len(other.graph.connections)
    qtbot.keyClick(view, Qt.Key.Key_V, Qt.KeyboardModifier.ControlModifier)
    assert len(other.graph.nodes) == nodes + 2
    assert len(other.graph.connections) == connections + 1
    new = document.selection
    assert {other.graph.node(i).definition.id for i in new} == {"sphere", "translate"}
    assert_items_match(view)
    document.undo()
    assert len(other.graph.nodes) == nodes
    assert_items_match(view)


def test_cut_puts_the_nodes_on_the_clipboard_and_deletes_them(view, document, qtbot):
    document.select_nodes(["ring"])
    qtbot.keyClick(view, Qt.Key.Key_X, Qt.KeyboardModifier.ControlModifier)
    assert "ring" not in view.node_items()
    assert '"ring"' in QtWidgets.QApplication.clipboard().text()
    qtbot.keyClick(view, Qt.Key.Key_V, Qt.KeyboardModifier.ControlModifier)
    (pasted,) = document.selection
    assert graph(view).node(pasted).definition.id == "torus"
    assert_items_match(view)


def test_pasting_text_that_is_not_nodes_says_why(view, document, qtbot):
    QtWidgets.QApplication.clipboard().setText("not nodes")
    messages = []
    view.status_message.connect(messages.append)
    nodes = len(graph(view).nodes)
    qtbot.keyClick(view, Qt.Key.Key_V, Qt.KeyboardModifier.ControlModifier)
    assert len(graph(view).nodes) == nodes
    assert messages and messages[-1]


def test_undo_and_redo_of_every_edit_keep_the_items_in_step(view, document, qtbot, free_pair):
    sphere, move = free_pair
    drag(view, port_point(view, sphere), port_point(view, move, "shape"))
    start = title_point(view, move)
    drag(view, start, start + QtCore.QPoint(30, 30))
    document.select_nodes([sphere, move])
    qtbot.keyClick(view, Qt.Key.Key_D, Qt.KeyboardModifier.ControlModifier)
    qtbot.keyClick(view, Qt.Key.Key_Delete)
    last = snapshot(view)
    while document.undo() is not None:
        assert_items_match(view)
    assert snapshot(view) != last
    while document.redo() is not None:
        assert_items_match(view)
    assert snapshot(view) == last


# Compile errors

def red_pixels(view):
    image = view.grab().toImage()
    red = QtGui.QColor(ERROR_COLOUR)
    count = 0
    for y in range(0, image.height(), 2):
        for x in range(0, image.width(), 2):
            colour = QtGui.QColor(image.pixel(x, y))
            if abs(colour.red() - red.red()) + abs(colour.green() - red.green()) \
                    + abs(colour.blue() - red.blue()) < 60:
                count += 1
    return count


def test_a_failing_node_is_marked_red_with_its_message(view, document):
    frame_on(view, "ring_place")
    assert red_pixels(view) == 0
    view.mark_error("ring_place", "0:12(3): error: 'offset' undeclared")
    item = view.node_item("ring_place")
    assert item.error == "0:12(3): error: 'offset' undeclared"
    assert item.boundingRect().height() > item.box().height() + 20
    assert red_pixels(view) > 50
    view.clear_errors()
    assert item.error is None
    assert red_pixels(view) == 0


def test_an_error_mark_survives_undoing_the_removal_of_its_node(view, document, qtbot):
    view.mark_error("ring_place", "broken")
    document.select_nodes(["ring_place"])
    qtbot.keyClick(view, Qt.Key.Key_Delete)
    document.undo()
    assert view.node_item("ring_place").error == "broken"
