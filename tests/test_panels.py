"""The scene tree and the parameter view (chapter "The scene tree and the parameter view").

Driven through the real widgets with key and mouse events under Xvfb; the model is checked after every step,
and undo and redo must keep the widgets in step with it.
"""

from pathlib import Path

import pytest

from qde.app import Document, commands
from qde.editor.parameter_editors import (PARAMETER_EDITORS, FileEditor, NumberEditor, SwitchEditor,
                                          VectorEditor,
                                          WholeNumberEditor, slider_span)
from qde.editor.parameters import ParameterView
from qde.editor.qt import QAction, Qt, QtCore, QtGui, QtWidgets
from qde.editor.scene_tree import SCENE_MIME_TYPE, SceneTree, free_scene_name
from qde.model import Input, NodeDefinition

DEMO = Path(__file__).resolve().parent.parent / "build" / "qde" / "projects" / "demo.json"


@pytest.fixture
def document():
    return Document.open(DEMO)


def shown(widget, qtbot):
    """widget, shown in an active window, with the status messages it sends kept in widget.messages."""
    qtbot.addWidget(widget)
    widget.resize(520, 420)
    with qtbot.waitExposed(widget):
        widget.show()
    with qtbot.waitActive(widget):
        widget.activateWindow()
    widget.messages = []
    if hasattr(widget, "status_message"):
        widget.status_message.connect(widget.messages.append)
    return widget


@pytest.fixture
def tree(qtbot, document):
    made = shown(SceneTree(document), qtbot)
    made.setFocus()
    return made


@pytest.fixture
def view(qtbot, document):
    return shown(ParameterView(document), qtbot)


def undo_steps(document):
    """Undo everything; the number of undo steps there were."""
    count = 0
    while document.undo() is not None:
        count += 1
    return count


# ---------------------------------------------------------------- the scene tree

def model_shape(scene):
    return (scene.name, len(scene.graph.nodes), [model_shape(child) for child in scene.children])


def tree_shape(item):
    return (item.text(0), int(item.text(1)), [tree_shape(item.child(i)) for i in range(item.childCount())])


def in_step(tree, document):
    """The tree's items show the scene graph: names, order, counts, and the current scene."""
    assert tree.topLevelItemCount() == 1
    assert tree_shape(tree.topLevelItem(0)) == model_shape(document.project.scenes.root)
    assert tree.selected_scene() is document.scene
    return True


def item_of(tree, name):
    found = tree.findItems(name, Qt.MatchFlag.MatchExactly | Qt.MatchFlag.MatchRecursive, 0)
    assert len(found) == 1, name
    return found[0]


def click(qtbot, tree, name, double=False):
    """Click the item of a scene; a double click is a click followed by Qt's double-click event, as from X."""
    centre = tree.visualItemRect(item_of(tree, name)).center()
    qtbot.mouseClick(tree.viewport(), Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, centre)
    if double:
        qtbot.mouseDClick(tree.viewport(), Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, centre)


def editing(qtbot, tree):
    """Wait until the tree has a scene's name open for editing."""
    qtbot.waitUntil(lambda: tree.state() == QtWidgets.QAbstractItemView.State.EditingState, timeout=2000)


def name_editor(tree):
    """The open editor of a scene's name."""
    editors = [child for child in tree.viewport().findChildren(QtWidgets.QLineEdit) if child.isVisible()]
    assert len(editors) == 1
    return editors[0]


def type_name(qtbot, tree, name):
    """Type name into the open name editor (its text is selected) and press Enter."""
    editor = name_editor(tree)
    editor.selectAll()
    qtbot.keyClicks(editor, name)
    qtbot.keyClick(editor, Qt.Key.Key_Return)
    qtbot.waitUntil(lambda: tree.state() != QtWidgets.QAbstractItemView.State.EditingState)


def test_the_tree_shows_the_scenes_with_their_node_counts(tree, document):
    assert [scene.name for scene in document.project.scenes] == ["Main", "Operations", "Replication"]
    assert in_step(tree, document)
    main = item_of(tree, "Main")
    assert main.text(1) == str(len(document.project.scenes.root.graph.nodes))
    assert "with the scenes below" in main.toolTip(0)


def test_clicking_a_scene_makes_it_the_current_scene(qtbot, tree, document):
    click(qtbot, tree, "Operations")
    assert document.scene.name == "Operations"
    document.select_scene(document.project.scenes.find("Replication"))
    assert tree.selected_scene().name == "Replication"
    assert in_step(tree, document)


def test_insert_creates_a_child_scene_that_is_named_by_typing(qtbot, tree, document):
    click(qtbot, tree, "Operations")
    qtbot.keyClick(tree, Qt.Key.Key_Insert)
    editing(qtbot, tree)
    type_name(qtbot, tree, "Intro")
    intro = document.project.scenes.find("Intro")
    assert intro.parent.name == "Operations" and document.scene is intro
    assert in_step(tree, document)
    tree.setFocus()
    control_shift = Qt.KeyboardModifier.ControlModifier | Qt.KeyboardModifier.ShiftModifier
    qtbot.keyClick(tree, Qt.Key.Key_N, control_shift)
    editing(qtbot, tree)
    qtbot.keyClick(name_editor(tree), Qt.Key.Key_Escape)
    tree.setFocus()
    qtbot.keyClick(tree, Qt.Key.Key_Insert)
    editing(qtbot, tree)
    qtbot.keyClick(name_editor(tree), Qt.Key.Key_Escape)
    assert [scene.name for scene in intro.children] == ["Scene"]
    assert [scene.name for scene in intro.children[0].children] == ["Scene 2"]
    assert in_step(tree, document)
    assert undo_steps(document) == 4          # create, rename, create, create
    assert [scene.name for scene in document.project.scenes] == ["Main", "Operations", "Replication"]
    assert tree_shape(tree.topLevelItem(0)) == model_shape(document.project.scenes.root)
    document.redo()
    document.redo()
    assert document.project.scenes.find("Intro").parent.name == "Operations"
    assert tree_shape(tree.topLevelItem(0)) == model_shape(document.project.scenes.root)


def test_a_new_scene_gets_the_first_free_name(document):
    scenes = document.project.scenes
    assert free_scene_name(scenes) == "Scene"
    document.do(commands.CreateScene(scenes, "Scene"))
    document.do(commands.CreateScene(scenes, "Scene 2"))
    assert free_scene_name(scenes) == "Scene 3"


def test_f2_and_double_click_rename_in_place_and_undo_renames_back(qtbot, tree, document):
    click(qtbot, tree, "Operations")
    qtbot.keyClick(tree, Qt.Key.Key_F2)
    type_name(qtbot, tree, "Shapes")
    assert document.project.scenes.find("Shapes") is document.scene
    click(qtbot, tree, "Replication", double=True)
    type_name(qtbot, tree, "Copies")
    assert [scene.name for scene in document.project.scenes] == ["Main", "Shapes", "Copies"]
    assert in_step(tree, document)
    document.undo()
    assert item_of(tree, "Replication") and in_step(tree, document)
    document.undo()
    assert item_of(tree, "Operations") and in_step(tree, document)
    document.redo()
    assert item_of(tree, "Shapes") and in_step(tree, document)


@pytest.mark.parametrize("name, reason", [("Replication", "already"), ("   ", "blank")])
def test_a_refused_name_keeps_the_old_one_and_says_why(qtbot, tree, document, name, reason):
    click(qtbot, tree, "Operations")
    qtbot.keyClick(tree, Qt.Key.Key_F2)
    type_name(qtbot, tree, name)
    assert item_of(tree, "Operations").text(0) == "Operations"
    assert [scene.name for scene in document.project.scenes] == ["Main", "Operations", "Replication"]
    assert len(tree.messages) == 1 and reason in tree.messages[0]
    assert document.history.undo_text == ""


def test_the_root_refuses_to_be_deleted_and_says_why(qtbot, tree, document):
    click(qtbot, tree, "Main")
    tree.confirm_delete = lambda scene, count: pytest.fail("the root must be refused before asking")
    qtbot.keyClick(tree, Qt.Key.Key_Delete)
    assert "root" in tree.messages[-1]
    assert document.history.undo_text == "" and in_step(tree, document)


def test_deleting_a_scene_with_nodes_asks_first(qtbot, tree, document):
    asked = []
    tree.confirm_delete = lambda scene, count: asked.append((scene.name, count)) or answers.pop(0)
    answers = [False, True]
    click(qtbot, tree, "Operations")
    qtbot.keyClick(tree, Qt.Key.Key_Delete)
    assert [scene.name for scene in document.project.scenes] == ["Main", "Operations", "Replication"]
    qtbot.keyClick(tree, Qt.Key.Key_Delete)
    assert [scene.name for scene in document.project.scenes] == ["Main", "Replication"]
    assert asked[0] == asked[1] and asked[0][0] == "Operations" and asked[0][1] > 0
    assert in_step(tree, document)
    document.undo()
    assert [scene.name for scene in document.project.scenes] == ["Main", "Operations", "Replication"]
    assert tree_shape(tree.topLevelItem(0)) == model_shape(document.project.scenes.root)
    document.redo()
    assert tree_shape(tree.topLevelItem(0)) == model_shape(document.project.scenes.root)


def test_deleting_an_empty_scene_does_not_ask(qtbot, tree, document):
    scenes = document.project.scenes
    document.do(commands.CreateScene(scenes, "Empty", scenes.find("Operations")))
    tree.confirm_delete = lambda scene, count: pytest.fail("an empty scene is deleted without asking")
    click(qtbot, tree, "Empty")
    qtbot.keyClick(tree, Qt.Key.Key_Delete)
    assert [scene.name for scene in scenes] == ["Main", "Operations", "Replication"]
    assert in_step(tree, document)


def drop(tree, dragged, target, where="on"):
    """Drag scene dragged over scene target and drop it there: a drag enter, a move and a drop event."""
    rect = tree.visualItemRect(item_of(tree, target))
    point = {"on": rect.center(), "above": QtCore.QPoint(rect.center().x(), rect.top() + 1),
             "below": QtCore.QPoint(rect.center().x(), rect.bottom() - 1)}[where]
    data = tree.mimeData([item_of(tree, dragged)])
    assert data.hasFormat(SCENE_MIME_TYPE)
    move, none = Qt.DropAction.MoveAction, Qt.KeyboardModifier.NoModifier
    enter = QtGui.QDragEnterEvent(point, move, data, Qt.MouseButton.LeftButton, none)
    QtWidgets.QApplication.sendEvent(tree.viewport(), enter)
    over = QtGui.QDragMoveEvent(point, move, data, Qt.MouseButton.LeftButton, none)
    QtWidgets.QApplication.sendEvent(tree.viewport(), over)
    accepted = over.isAccepted()
    QtWidgets.QApplication.sendEvent(tree.viewport(), QtGui.QDropEvent(
        QtCore.QPointF(point), move, data, Qt.MouseButton.LeftButton, none))
    return accepted


def test_dragging_a_scene_moves_it_through_the_history(tree, document):
    scenes = document.project.scenes
    assert drop(tree, "Replication", "Operations")
    assert scenes.find("Replication").parent.name == "Operations"
    assert tree_shape(tree.topLevelItem(0)) == model_shape(scenes.root)
    document.do(commands.CreateScene(scenes, "Last"))
    assert drop(tree, "Last", "Operations", "above")
    assert [scene.name for scene in scenes.root.children] == ["Last", "Operations"]
    assert drop(tree, "Last", "Operations", "below")
    assert [scene.name for scene in scenes.root.children] == ["Operations", "Last"]
    assert tree_shape(tree.topLevelItem(0)) == model_shape(scenes.root)
    assert undo_steps(document) == 4
    assert [scene.name for scene in scenes.root.children] == ["Operations", "Replication"]
    assert tree_shape(tree.topLevelItem(0)) == model_shape(scenes.root)


def test_a_scene_cannot_be_dropped_into_itself_or_below_itself(tree, document):
    scenes = document.project.scenes
    document.do(commands.MoveScene(scenes, scenes.find("Replication"), scenes.find("Operations"), 0))
    assert not drop(tree, "Operations", "Replication")
    assert not drop(tree, "Operations", "Operations")
    assert tree.messages and all("itself" in message for message in tree.messages)
    assert scenes.find("Replication").parent.name == "Operations"
    assert undo_steps(document) == 1
    assert tree_shape(tree.topLevelItem(0)) == model_shape(scenes.root)


def context_menu(qtbot, tree, name, choice):
    """Open the context menu on a scene as a right click does, note what it offers, choose choice."""
    offered = {}

    def choose():
        menu = QtWidgets.QApplication.activePopupWidget()
        offered.update({action.text(): (action.isEnabled(), action.shortcut().toString())
                        for action in menu.actions()})
        menu.setActiveAction(next(action for action in menu.actions() if action.text() == choice))
        qtbot.keyClick(menu, Qt.Key.Key_Return)

    QtCore.QTimer.singleShot(0, choose)
    centre = tree.visualItemRect(item_of(tree, name)).center()
    QtWidgets.QApplication.sendEvent(tree.viewport(), QtGui.QContextMenuEvent(
        QtGui.QContextMenuEvent.Reason.Mouse, centre, tree.viewport().mapToGlobal(centre)))
    return offered


def test_the_context_menu_offers_the_actions_with_their_keys(qtbot, tree, document):
    offered = context_menu(qtbot, tree, "Main", "New child scene")
    assert offered == {"New child scene": (True, "Ins"), "Rename": (True, "F2"), "Delete": (False, "Del")}
    assert [scene.name for scene in document.project.scenes.root.children][-1] == "Scene"
    editing(qtbot, tree)
    qtbot.keyClick(name_editor(tree), Qt.Key.Key_Escape)
    tree.confirm_delete = lambda scene, count: True
    offered = context_menu(qtbot, tree, "Replication", "Delete")
    assert offered["Delete"] == (True, "Del")
    assert [scene.name for scene in document.project.scenes] == ["Main", "Operations", "Scene"]
    assert in_step(tree, document)
    assert [key.toString() for key in tree.create_action.shortcuts()] == ["Ins", "Ctrl+Shift+N"]


def test_the_tree_keeps_its_keys_from_the_windows_shortcuts(qtbot, document):
    window = QtWidgets.QMainWindow()
    tree = SceneTree(document)
    window.setCentralWidget(tree)
    fired = []
    delete_nodes = QAction("Delete nodes", window)
    delete_nodes.setShortcut(QtGui.QKeySequence(QtGui.QKeySequence.StandardKey.Delete))
    delete_nodes.triggered.connect(lambda: fired.append("window"))
    window.addAction(delete_nodes)
    shown(window, qtbot)
    tree.confirm_delete = lambda scene, count: True
    click(qtbot, tree, "Replication")
    tree.setFocus()
    qtbot.keyClick(tree, Qt.Key.Key_Delete)
    assert not fired
    assert [scene.name for scene in document.project.scenes] == ["Main", "Operations"]


def test_the_tree_follows_node_counts(document, tree):
    operations = document.project.scenes.find("Operations")
    document.do(commands.AddNode(operations, document.project.library["sphere"]))
    assert item_of(tree, "Operations").text(1) == str(len(operations.graph.nodes))
    document.undo()
    assert tree_shape(tree.topLevelItem(0)) == model_shape(document.project.scenes.root)


# ---------------------------------------------------------------- the parameter view

EVERY_TYPE = NodeDefinition(
    id="every_type", name="Every type", category="test", description="One parameter of each type.",
    inputs=(Input("size", "float", 0.5, minimum=0.0, maximum=2.0, description="How big."),
            Input("count", "int", 3, minimum=1.0, maximum=9.0),
            Input("on", "bool", True),
            Input("mode", "enum", "soft", options=("hard", "soft", "round")),
            Input("flat", "vec2", (1.0, -2.0)),
            Input("place", "vec3", (0.5, 1.5, -0.25)),
            Input("four", "vec4", (0.0, 0.25, 0.5, 1.0), minimum=0.0),
            Input("tint", "colour", (0.2, 0.4, 0.8), minimum=0.0, maximum=1.0),
            Input("shape", "sdf")),
    output="sdf")


def value_in(editor):
    """The value an editor shows, read from its widgets."""
    if isinstance(editor, NumberEditor):
        return editor.field.value()
    if isinstance(editor, WholeNumberEditor):
        return round(editor.field.value())
    if isinstance(editor, VectorEditor):
        return tuple(field.value() for field in editor.fields)
    if isinstance(editor, SwitchEditor):
        return editor.box.isChecked()
    if isinstance(editor, FileEditor):
        return editor.line.text()
    return editor.box.currentText()


def select(document, node_id, scene=None):
    if scene is not None:
        document.select_scene(scene)
    document.select_nodes({node_id})


def node_value(document, node_id, name):
    return document.scene.graph.node(node_id).value(name)


def field_of(view, name, component=0):
    editor = view.editors[name]
    return editor.fields[component] if isinstance(editor, VectorEditor) else editor.field


def type_into(qtbot, field, text):
    """Put the keyboard focus into a number field, replace its text by typing, press Enter."""
    field.setFocus()
    field.selectAll()
    qtbot.keyClicks(field, text)
    qtbot.keyClick(field, Qt.Key.Key_Return)


def test_every_parameter_of_the_library_gets_its_editor_showing_the_value(view, document):
    seen = set()
    for definition in [*document.project.library, EVERY_TYPE]:
        if definition.output is None:
            continue
        node_id = document.do(commands.AddNode(document.scene, definition)).node_id
        select(document, node_id)
        assert list(view.editors) == [parameter.name for parameter in definition.parameters]
        assert definition.name in view.title.text() and node_id in view.title.text()
        for parameter in definition.parameters:
            editor = view.editors[parameter.name]
            assert type(editor) is PARAMETER_EDITORS[parameter.type]
            assert value_in(editor) == pytest.approx(node_value(document, node_id, parameter.name), abs=5e-4)
            seen.add(parameter.type)
    assert seen == set(PARAMETER_EDITORS)


def test_the_view_says_when_no_node_or_many_are_selected(view, document):
    assert "No node selected" in view.title.text() and not view.editors
    document.select_nodes({"camera", "dome"})
    assert "2 nodes selected" in view.title.text() and not view.editors
    select(document, "camera")
    assert list(view.editors) == ["position", "target", "up", "fov_degrees"]
    document.select_scene(document.project.scenes.find("Operations"))
    assert not view.editors


def test_a_typed_value_is_one_undo_step_and_undo_shows_the_old_value(qtbot, view, document):
    select(document, "dome")
    assert field_of(view, "radius").value() == pytest.approx(0.62)
    type_into(qtbot, field_of(view, "radius"), "1.5")
    assert node_value(document, "dome", "radius") == 1.5
    type_into(qtbot, field_of(view, "radius"), "0.75")
    document.undo()
    assert field_of(view, "radius").value() == 1.5
    document.undo()
    assert node_value(document, "dome", "radius") == pytest.approx(0.62)
    assert field_of(view, "radius").value() == pytest.approx(0.62)
    assert document.history.undo_text == ""
    document.redo()
    assert field_of(view, "radius").value() == 1.5 and node_value(document, "dome", "radius") == 1.5


def test_typed_values_are_clamped_to_the_range(qtbot, view, document):
    select(document, "camera")
    type_into(qtbot, field_of(view, "fov_degrees"), "500")
    assert node_value(document, "camera", "fov_degrees") == 179.0
    type_into(qtbot, field_of(view, "fov_degrees"), "-3")
    assert node_value(document, "camera", "fov_degrees") == 1.0
    select(document, "dome")
    type_into(qtbot, field_of(view, "radius"), "-2")
    assert node_value(document, "dome", "radius") == 0.0
    type_into(qtbot, field_of(view, "radius"), "25")
    assert node_value(document, "dome", "radius") == 25.0
    assert view.editors["radius"].slider.value() == view.editors["radius"].slider.maximum() // 2
    assert not view.messages


def test_a_vector_component_is_typed_into_its_own_field(qtbot, view, document):
    select(document, "camera")
    type_into(qtbot, field_of(view, "position", 1), "3.25")
    assert node_value(document, "camera", "position") == (4.4, 3.25, 5.6)
    document.undo()
    assert value_in(view.editors["position"]) == pytest.approx((4.4, 2.7, 5.6))


def drag_to(widget, point):
    """Move the mouse with the left button held down to point in widget.

    qtbot.mouseMove (QTest.mouseMove) of Qt 5 warps the X pointer instead, whose motion carries no
    button and arrives late, so the move is sent as the mouse event that Qt makes of a real drag."""
    QtWidgets.QApplication.sendEvent(widget, QtGui.QMouseEvent(
        QtCore.QEvent.Type.MouseMove, QtCore.QPointF(point), Qt.MouseButton.LeftButton,
        Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier))


def handle_centre(slider):
    option = QtWidgets.QStyleOptionSlider()
    slider.initStyleOption(option)
    rect = slider.style().subControlRect(QtWidgets.QStyle.ComplexControl.CC_Slider, option,
                                         QtWidgets.QStyle.SubControl.SC_SliderHandle, slider)
    return rect.center()


def test_a_slider_drag_is_one_undo_step(qtbot, view, document):
    select(document, "camera")
    slider = view.editors["fov_degrees"].slider
    start = handle_centre(slider)
    qtbot.mousePress(slider, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, start)
    seen = []
    for dx in range(5, 100, 5):
        drag_to(slider, QtCore.QPoint(start.x() + dx, start.y()))
        seen.append(node_value(document, "camera", "fov_degrees"))
    qtbot.mouseRelease(slider, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier,
                       QtCore.QPoint(start.x() + 95, start.y()))
    assert len(set(seen)) > 5 and seen == sorted(seen) and seen[-1] > 40.0
    assert field_of(view, "fov_degrees").value() == pytest.approx(seen[-1])
    assert 1.0 <= seen[-1] <= 179.0
    assert undo_steps(document) == 1
    assert node_value(document, "camera", "fov_degrees") == 40.0
    assert field_of(view, "fov_degrees").value() == 40.0


def test_two_slider_drags_are_two_undo_steps(qtbot, view, document):
    select(document, "dome")
    slider = view.editors["radius"].slider
    for dx in (30, -60):
        start = handle_centre(slider)
        qtbot.mousePress(slider, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, start)
        drag_to(slider, QtCore.QPoint(start.x() + dx // 2, start.y()))
        drag_to(slider, QtCore.QPoint(start.x() + dx, start.y()))
        qtbot.mouseRelease(slider, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier,
                           QtCore.QPoint(start.x() + dx, start.y()))
    assert undo_steps(document) == 2


def test_a_slider_stays_within_a_closed_range(qtbot, view, document):
    select(document, "camera")
    slider = view.editors["fov_degrees"].slider
    start = handle_centre(slider)
    qtbot.mousePress(slider, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, start)
    drag_to(slider, QtCore.QPoint(start.x() + 2000, start.y()))
    qtbot.mouseRelease(slider, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier,
                       QtCore.QPoint(start.x() + 2000, start.y()))
    assert node_value(document, "camera", "fov_degrees") == 179.0


def test_switches_choices_whole_numbers_and_colours_edit_through_the_history(qtbot, view, document):
    node_id = document.do(commands.AddNode(document.scene, EVERY_TYPE)).node_id
    select(document, node_id)
    box = view.editors["on"].box
    qtbot.mouseClick(box, Qt.MouseButton.LeftButton, pos=QtCore.QPoint(box.height() // 2, box.height() // 2))
    assert node_value(document, node_id, "on") is False
    combo = view.editors["mode"].box
    combo.setFocus()
    qtbot.keyClick(combo, Qt.Key.Key_Down)
    assert node_value(document, node_id, "mode") == "round"
    type_into(qtbot, field_of(view, "count"), "12")
    assert node_value(document, node_id, "count") == 9 and type(node_value(document, node_id, "count")) is int
    tint = view.editors["tint"]
    tint.choose_colour = lambda shown: QtGui.QColor(255, 0, 128)
    qtbot.mouseClick(tint.button, Qt.MouseButton.LeftButton)
    red, green, blue = node_value(document, node_id, "tint")
    assert (red, green, blue) == (1.0, 0.0, round((128 / 255) ** 2.2, 3))
    assert value_in(tint) == (red, green, blue)
    for _ in range(4):
        document.undo()
    assert [value_in(view.editors[name]) for name in ("on", "mode", "count")] == [True, "soft", 3]
    assert value_in(view.editors["tint"]) == pytest.approx((0.2, 0.4, 0.8))
    document.undo()                          # the node's addition: the node goes, and the view says so
    assert not view.editors and "No node selected" in view.title.text()


def test_a_typed_path_is_one_undo_step_and_an_unchanged_one_is_none(qtbot, view, document):
    grade = document.project.library["colour_grade"]
    node_id = document.do(commands.AddNode(document.scene, grade)).node_id
    select(document, node_id)
    view.editors["lut"].line.setFocus()
    qtbot.keyClicks(view.editors["lut"].line, "look.cube")
    qtbot.keyClick(view.editors["lut"].line, Qt.Key.Key_Return)
    assert node_value(document, node_id, "lut") == "look.cube"
    view.editors["lut"].line.setFocus()
    qtbot.keyClick(view.editors["lut"].line, Qt.Key.Key_Return)
    document.undo()                          # one step back is the empty path again
    assert value_in(view.editors["lut"]) == "" and node_value(document, node_id, "lut") == ""


def test_the_view_follows_values_set_elsewhere_without_commands_of_its_own(view, document):
    select(document, "camera")
    document.do(commands.SetValue(document.scene, "camera", "fov_degrees", 60.0))
    document.do(commands.SetValue(document.scene, "camera", "up", (0.0, 0.0, 1.0)))
    assert field_of(view, "fov_degrees").value() == 60.0
    assert value_in(view.editors["up"]) == (0.0, 0.0, 1.0)
    assert undo_steps(document) == 2
    assert field_of(view, "fov_degrees").value() == 40.0


def wheel(widget, notches):
    """Turn the mouse wheel over widget; True if the widget took the event (else it goes to the parents)."""
    centre = QtCore.QPointF(widget.rect().center())
    event = QtGui.QWheelEvent(centre, QtCore.QPointF(widget.mapToGlobal(widget.rect().center())),
                              QtCore.QPoint(), QtCore.QPoint(0, 120 * notches), Qt.MouseButton.NoButton,
                              Qt.KeyboardModifier.NoModifier, Qt.ScrollPhase.NoScrollPhase, False)
    QtWidgets.QApplication.sendEvent(widget, event)
    return event.isAccepted()


def test_the_wheel_is_left_to_the_scroll_area_unless_an_editor_has_the_focus(view, document):
    """Qt hands an ignored wheel event from X on to the parents, the scroll area; a test's own is not."""
    select(document, "camera")
    slider, field = view.editors["fov_degrees"].slider, field_of(view, "position")
    assert not wheel(slider, -1) and not wheel(field, -1)
    assert node_value(document, "camera", "fov_degrees") == 40.0
    assert node_value(document, "camera", "position") == (4.4, 2.7, 5.6)
    field.setFocus()
    assert wheel(field, 1)
    assert node_value(document, "camera", "position")[0] == pytest.approx(5.4)


def test_open_ranges_get_round_slider_spans():
    radius, angle = Input("r", "float", minimum=0.0), Input("a", "float")
    shininess = Input("s", "float", minimum=1.0)
    assert slider_span(radius, 0.62) == (0.0, 2.0)
    assert slider_span(angle, 35.0) == (-100.0, 100.0)
    assert slider_span(shininess, 40.0) == (1.0, 100.0)
    assert slider_span(Input("f", "float", minimum=1.0, maximum=179.0), 40.0) == (1.0, 179.0)


def test_the_editors_read_well(qtbot, view, document):
    """Not a check of pixels: the labels come from the names, the tool tips carry the range."""
    select(document, "camera")
    labels = [label.text() for label in view.widget().findChildren(QtWidgets.QLabel)]
    assert "Fov degrees" in labels
    assert "1 to 179" in view.editors["fov_degrees"].toolTip()
