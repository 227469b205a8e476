\chapter{The scene tree and the parameter view}
\label{chap:panels}

Two of the editor's five panels show the model as lists rather than
pictures.  The \emph{scene tree} (panel~1 of the 2017 design) shows the
project's scenes as the tree they form; the user creates, renames, deletes
and moves scenes in it, and choosing a scene shows its node graph.  The
\emph{parameter view} (panel~3) shows the parameters of the selected node as
a column of editors, a slider for a radius, three fields for a position, a
check box for a switch, and every change the user makes there becomes a
command in the document's history.

Both panels follow the rule of the application layer
(chapter~\ref{chap:application}): a view never changes the model.  It builds
a command and hands it to \texttt{document.do}, and it learns what changed,
by its own command, by an undo or a redo, from the model's signals alone.
A panel therefore has two halves that never call each other: one turns the
user's input into commands, the other turns the model's announcements into
what the panel shows.  Because a panel never updates itself after its own
command, an undo cannot leave it behind.

\section{The scene tree}
\label{sec:scene-tree}

The scene tree is a \texttt{QTreeWidget} with two columns, the scene's name
and its number of nodes.  Each item holds its scene, and the tree keeps a
table from scene to item, so that a change announced for a scene finds its
item at once.  The items are the view's own copy of the tree's shape; the
model's \texttt{SceneChange}s keep them in step one change at a time,
without rebuilding the whole tree and losing what the user has folded.

@o qde/editor/scene_tree.py
@{# Tangled from chapters/panels.w: edit the chapter, not this file.
"""The scene tree: a project's scenes, which the user changes through commands."""

@<Imports of the scene tree module@>

SCENE_MIME_TYPE = "application/x-qde-scene"


@<Read the scene that a drag carries@>


@<Find a free name for a new scene@>


@<Hand a typed name to the scene tree instead of the item@>


class SceneTree(ClaimedKeys, QtWidgets.QTreeWidget):
    """The tree of a document's scenes with their node counts; every edit is a command."""

    status_message = Signal(str)

    def __init__(self, document, parent=None):
        super().__init__(parent)
        self.document = document
        self._items = {}
        self._following = False
        self._drag_refusal = None
        @<Set up the columns, editing and dragging of the scene tree@>
        @<Make the actions of the scene tree@>
        @<Follow the document and its scene graph@>
        self._rebuild()

    @<Build the items of the scene tree@>

    @<Put the item of a scene where the scene graph has it@>

    @<Follow a change of the scene graph@>

    @<Show the node count of every scene@>

    @<Show the document's current scene as selected@>

    @<Create a child scene and start renaming it@>

    @<Rename a scene in place@>

    @<Delete a scene after asking@>

    @<Move a scene by drag and drop@>

    @<Run the actions of the scene tree from keys and the context menu@>

    @<Run a command of the scene tree and report a refusal@>


@<Walk a scene and the scenes below it@>


@<Make an action that carries its keys@>@| SceneTree SCENE_MIME_TYPE status_message @}

The first column stretches, the count keeps the width of its digits.  Names
are edited in place on a double click or F2, the keys users of file managers
know; the delegate that edits them is shown below.  Dragging is an internal
move, one scene at a time.

@d Set up the columns, editing and dragging of the scene tree
@{self.setColumnCount(2)
self.setHeaderLabels(["Scene", "Nodes"])
self.header().setStretchLastSection(False)
self.header().setSectionResizeMode(0, QtWidgets.QHeaderView.ResizeMode.Stretch)
self.header().setSectionResizeMode(1, QtWidgets.QHeaderView.ResizeMode.ResizeToContents)
self.setSelectionMode(QtWidgets.QAbstractItemView.SelectionMode.SingleSelection)
self.setEditTriggers(QtWidgets.QAbstractItemView.EditTrigger.DoubleClicked
                     | QtWidgets.QAbstractItemView.EditTrigger.EditKeyPressed)
self.setItemDelegate(_RenameDelegate(self))
self.setDragDropMode(QtWidgets.QAbstractItemView.DragDropMode.InternalMove)
self.setContextMenuPolicy(Qt.ContextMenuPolicy.CustomContextMenu)
self.customContextMenuRequested.connect(self._show_menu)
self.itemSelectionChanged.connect(self._select_scene)@}

The tree follows three signals: the scene graph's changes, the document's
current scene, and the document's \texttt{changed}, which comes after every
command, undo and redo and is the moment to recount the nodes.  The model's
signals hold their observers, so when the widget is destroyed it lets go of
them; otherwise a closed panel would be called for the next change.

@d Follow the document and its scene graph
@{follow(self, [(document.project.scenes.changed, self._scenes_changed),
              (document.scene_changed, self._show_current),
              (document.changed, self._show_counts)])@}

\subsection{Keeping the items in step with the scene graph}

The tree is built once, from the root down.  A new item holds its scene and
is made together with the items of the scenes below it, which matters when
an undo brings back a deleted scene with its children.  Every scene can be
dragged; the root only out of the tree, onto the time line
(chapter~\ref{chap:animation-editor}), since a drop within the tree would
put it below itself, which the tree refuses.

@d Build the items of the scene tree
@{def _rebuild(self):
    self._following = True
    self.clear()
    self._items = {}
    self.addTopLevelItem(self._new_item(self.document.project.scenes.root))
    self.expandAll()
    self._following = False
    self._show_counts()
    self._show_current(self.document.scene)

def _new_item(self, scene):
    item = QtWidgets.QTreeWidgetItem([scene.name, ""])
    item.setData(0, Qt.ItemDataRole.UserRole, scene)
    item.setTextAlignment(1, Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter)
    item.setFlags(Qt.ItemFlag.ItemIsSelectable | Qt.ItemFlag.ItemIsEnabled
                  | Qt.ItemFlag.ItemIsEditable | Qt.ItemFlag.ItemIsDropEnabled
                  | Qt.ItemFlag.ItemIsDragEnabled)
    self._items[scene] = item
    for child in scene.children:
        item.addChild(self._new_item(child))
    return item@}

A created or moved scene is handled the same way: its item, new or old, is
put below its parent's item at the scene's index among its siblings.  An
item already in its place stays, so a change announced twice does no harm.

@d Put the item of a scene where the scene graph has it
@{def _place(self, scene):
    item = self._items.get(scene) or self._new_item(scene)
    holder = self._items[scene.parent]
    index = scene.parent.children.index(scene)
    if holder.indexOfChild(item) != index:
        if item.parent() is not None:
            item.parent().removeChild(item)
        holder.insertChild(min(index, holder.childCount()), item)
        holder.setExpanded(True)
        self.expandRecursively(self.indexFromItem(item))@}

A deleted scene takes its item with it, and the table forgets the items of
the scenes below it too.  While the tree changes its items, the selection
that Qt moves about is not the user's choice and is not passed on to the
document; the current scene is shown again afterwards.

@d Follow a change of the scene graph
@{def _scenes_changed(self, change):
    self._following = True
    try:
        if change.kind == "deleted":
            item = self._items.get(change.scene)
            if item is not None and item.parent() is not None:
                item.parent().removeChild(item)
            for scene in _scene_and_below(change.scene):
                self._items.pop(scene, None)
        elif change.kind == "renamed":
            self._items[change.scene].setText(0, change.scene.name)
        else:
            self._place(change.scene)
    finally:
        self._following = False
    self._show_counts()
    self._show_current(self.document.scene)@}

The count is the number of nodes in the scene's own graph; its tool tip
adds the nodes of the scenes below, which a delete would take along.

@d Show the node count of every scene
@{def _show_counts(self, *_):
    for scene, item in self._items.items():
        own = len(scene.graph.nodes)
        below = sum(len(s.graph.nodes) for s in _scene_and_below(scene))
        item.setText(1, str(own))
        tip = f"{scene.name}: {_nodes(own)}"
        if below != own:
            tip += f", {_nodes(below)} with the scenes below"
        item.setToolTip(0, tip)
        item.setToolTip(1, tip)@}

Counting walks a scene and the scenes below it, the same walk that tells
the tree which items a deleted scene takes along.

@d Walk a scene and the scenes below it
@{def _scene_and_below(scene):
    yield scene
    for child in scene.children:
        yield from _scene_and_below(child)


def _nodes(count):
    return f"{count} node" if count == 1 else f"{count} nodes"@}

\subsection{Choosing a scene}

Selecting an item makes its scene the document's current scene, which the
node graph view follows.  The other direction, a current scene chosen
elsewhere (or by the document after a delete), selects its item; the flag
keeps that selection from being sent back.

@d Show the document's current scene as selected
@{def _select_scene(self):
    scene = self.selected_scene()
    if not self._following and scene is not None and scene is not self.document.scene:
        self.document.select_scene(scene)

def _show_current(self, scene):
    item = self._items.get(scene)
    if item is not None and item is not self.currentItem():
        self._following = True
        self.setCurrentItem(item, 0)
        self._following = False

def selected_scene(self):
    """The scene of the current item; None when there is none."""
    item = self.currentItem()
    return None if item is None else item.data(0, Qt.ItemDataRole.UserRole)@| selected_scene @}

\subsection{Creating, renaming and deleting}

A new scene is made below the selected one and called \texttt{Scene}, or
\texttt{Scene 2}, \texttt{Scene 3} and so on if that name is taken, as file
managers name a new folder.  It is selected at once and its name is opened
for editing, so that the user's next keys name it.  The editor is opened
when Qt has finished handling the key or the menu that asked for the scene:
a context menu gives the focus back to the tree as it closes, and an editor
opened before that would lose the focus and close again at once.

@d Find a free name for a new scene
@{def free_scene_name(scenes, base="Scene"):
    """base, or base followed by the first number from 2 that no scene's name has."""
    taken = {scene.name for scene in scenes}
    name, number = base, 2
    while name in taken:
        name, number = f"{base} {number}", number + 1
    return name@| free_scene_name @}

The new scene's name is only a start; the rename that follows it is a
command of its own, so one undo takes back the name and a second the scene.

@d Create a child scene and start renaming it
@{def create_child(self):
    """Create a scene below the selected one, select it and open its name for editing."""
    scenes = self.document.project.scenes
    command = self._do(commands.CreateScene(scenes, free_scene_name(scenes),
                                            self.selected_scene() or scenes.root),
                       "Cannot create a scene")
    if command is not None:
        item = self._items[command.scene]
        self.setCurrentItem(item, 0)
        self.scrollToItem(item)
        QtCore.QTimer.singleShot(0, lambda: self.editItem(item, 0))
    return None if command is None else command.scene@| create_child @}

Editing a name in place would normally write the typed text straight into
the item, which is the view's copy, not the model.  The tree's delegate
hands the text to the tree instead, which asks the model for the change
through a \texttt{RenameScene} command.  The item's text changes only when
the model announces the new name; a refused name, blank or taken, leaves
the old one in place, and the reason goes to the status bar.

@d Hand a typed name to the scene tree instead of the item
@{class _RenameDelegate(QtWidgets.QStyledItemDelegate):
    """Edits a scene's name; the typed name goes to the tree, which asks the model."""

    def createEditor(self, parent, option, index):
        return super().createEditor(parent, option, index.siblingAtColumn(0))

    def setEditorData(self, editor, index):
        editor.setText(index.siblingAtColumn(0).data())

    def setModelData(self, editor, model, index):
        self.parent().rename(self.parent().itemFromIndex(index).data(
            0, Qt.ItemDataRole.UserRole), editor.text())@}

The tree's \texttt{rename} is what the delegate calls, and F2 and the
context menu open the editor for it.  A name that only differs by blanks
around it is no change and makes no command.

@d Rename a scene in place
@{def rename(self, scene, name):
    """Give scene the new name through a command; a refusal goes to status_message."""
    if name.strip() != scene.name:
        self._do(commands.RenameScene(self.document.project.scenes, scene, name),
                 f"Cannot rename {scene.name!r}")

def rename_selected(self):
    """Open the name of the selected scene for editing."""
    item = self.currentItem()
    if item is not None:
        self.editItem(item, 0)@| rename rename_selected @}

Deleting a scene deletes the scenes below it.  The root is refused before
anything is asked.  A scene that holds nodes, its own or those of the
scenes below, is deleted only after the user says yes; the question is a
method of its own, so that a test can answer it.  The delete can be undone,
and the question says so.

@d Delete a scene after asking
@{def delete_selected(self):
    """Delete the selected scene and those below it; the root refuses, nodes ask first."""
    scene = self.selected_scene()
    if scene is None:
        return
    if scene.parent is None:
        self.status_message.emit(f"Cannot delete {scene.name!r}: it is the root scene, "
                                 "where the project starts")
        return
    count = sum(len(s.graph.nodes) for s in _scene_and_below(scene))
    if count == 0 or self.confirm_delete(scene, count):
        project = self.document.project
        self._do(commands.DeleteScene(project.scenes, scene, project.timeline),
                 f"Cannot delete {scene.name!r}")

def confirm_delete(self, scene, count):
    """Ask whether scene and its count nodes should go; True for yes."""
    below = sum(1 for _ in _scene_and_below(scene)) - 1
    what = f" and the {below} scene{'s' * (below != 1)} below it" if below else ""
    buttons = QtWidgets.QMessageBox.StandardButton
    answer = QtWidgets.QMessageBox.question(
        self, "Delete scene",
        f"Delete the scene {scene.name!r}{what}, with {_nodes(count)}?\n"
        "Edit \N{RIGHTWARDS ARROW} Undo brings it back.",
        buttons.Yes | buttons.No, buttons.No)
    return answer == buttons.Yes@| delete_selected confirm_delete @}

Every command of the tree goes through one method, which turns a refusal of
the model into a line for the status bar.

@d Run a command of the scene tree and report a refusal
@{def _do(self, command, failure):
    try:
        return self.document.do(command)
    except SceneError as error:
        self.status_message.emit(f"{failure}: {error}")
        return None@}

\subsection{Moving a scene by drag and drop}

Qt's own internal move would move the items itself, behind the model's back.
The tree therefore starts its drags itself, with a small payload of its own
type that names the dragged scene, and on the drop it runs a
\texttt{MoveScene}; the items move when the model announces the move.  The
same payload, dropped on the time line as a copy, adds a clip of the
scene there.

@d Move a scene by drag and drop
@{def mimeTypes(self):
    return [SCENE_MIME_TYPE]

def mimeData(self, items):
    data = QtCore.QMimeData()
    data.setData(SCENE_MIME_TYPE, items[0].text(0).encode("utf-8"))
    return data

def startDrag(self, actions):
    item = self.currentItem()
    if item is not None:
        drag = QtGui.QDrag(self)
        drag.setMimeData(self.mimeData([item]))
        drag.exec(Qt.DropAction.MoveAction | Qt.DropAction.CopyAction,
                  Qt.DropAction.MoveAction)

@<Say where a drop puts a scene@>

@<Refuse a drop that would put a scene below itself@>

@<Move the dropped scene through a command@>@| mimeTypes mimeData startDrag @}

Where a drop lands is decided as Qt draws its drop indicator: near the top
edge of an item the scene goes above it, near the bottom edge below it, in
between into it as its last child; below all items, it goes to the end of
the root's children.  The margin is Qt's, a fifth of the row's height
within 2 to 12 pixels.  The index is counted among the siblings without the
moved scene, as \texttt{MoveScene} counts it.

@d Say where a drop puts a scene
@{def _drop_place(self, scene, position):
    """The parent and index at which a drop at position puts scene."""
    item = self.itemAt(position)
    target = self.document.project.scenes.root if item is None else item.data(
        0, Qt.ItemDataRole.UserRole)
    parent, index = target, len(target.children)
    if item is not None and target.parent is not None:
        rect = self.visualItemRect(item)
        margin = min(max(2, round(rect.height() / 5.5)), 12)
        if position.y() - rect.top() < margin:
            parent, index = target.parent, target.parent.children.index(target)
        elif rect.bottom() - position.y() < margin:
            parent, index = target.parent, target.parent.children.index(target) + 1
    siblings = parent.children
    if scene in siblings and siblings.index(scene) < index:
        index -= 1
    return parent, index@}

A scene cannot go below itself or below one of its own descendants.  The
drag says so while the pointer is over such a place, once per place, and
the drop refuses it; anything else the model might refuse is reported by
the command.

A dragged scene travels by name, under the tree's own MIME type, so that
other panels can take it too: the time line makes a clip of a scene
dropped on its track (chapter~\ref{chap:animation-editor}).  Both read it
with one function, which gives \texttt{None} for anything else.

@d Read the scene that a drag carries
@{def dragged_scene(mime, scenes):
    """The scene of scenes that the data of a drag names, or None."""
    if not mime.hasFormat(SCENE_MIME_TYPE):
        return None
    try:
        return scenes.find(bytes(mime.data(SCENE_MIME_TYPE)).decode("utf-8"))
    except (SceneError, UnicodeDecodeError):
        return None@| dragged_scene @}

@d Refuse a drop that would put a scene below itself
@{def _dragged(self, event):
    """The scene that a drag carries and where it would land, or None."""
    scene = dragged_scene(event.mimeData(), self.document.project.scenes)
    return None if scene is None else (scene, *self._drop_place(scene, event.pos()))

def _refusal(self, scene, parent):
    above = parent
    while above is not None and above is not scene:
        above = above.parent
    if above is scene:
        return f"Cannot move {scene.name!r} into itself or a scene below it"
    return None

def dragEnterEvent(self, event):
    super().dragEnterEvent(event)
    event.setAccepted(self._dragged(event) is not None)

def dragMoveEvent(self, event):
    super().dragMoveEvent(event)
    dragged = self._dragged(event)
    refusal = dragged and self._refusal(*dragged[:2])
    event.setAccepted(dragged is not None and refusal is None)
    if refusal and refusal != self._drag_refusal:
        self.status_message.emit(refusal)
    self._drag_refusal = refusal@}

A drop that is not refused becomes a \texttt{MoveScene}, unless it puts
the scene where it already is, which would be an undo step that changes
nothing.

@d Move the dropped scene through a command
@{def dropEvent(self, event):
    dragged = self._dragged(event)
    self._drag_refusal = None
    if dragged is None:
        event.ignore()
        return
    scene, parent, index = dragged
    refusal = self._refusal(scene, parent)
    if refusal:
        self.status_message.emit(refusal)
        event.ignore()
        return
    event.setDropAction(Qt.DropAction.MoveAction)
    event.accept()
    if parent is not scene.parent or parent.children.index(scene) != index:
        self._do(commands.MoveScene(self.document.project.scenes, scene, parent, index),
                 f"Cannot move {scene.name!r}")@}

\subsection{Keys and the context menu}

The tree's three actions carry their keys: Insert and Ctrl+Shift+N for a
new child scene, F2 to rename, Del to delete.  The context menu shows them
with their keys.  The keys are the tree's own while it has the keyboard
focus: it claims them before the main window's shortcuts see them, so that
Del in the tree deletes a scene and not the nodes selected in the graph.

@d Make the actions of the scene tree
@{self.create_action = _action(self, "New child scene", ["Ins", "Ctrl+Shift+N"],
                             self.create_child)
self.rename_action = _action(self, "Rename", ["F2"], self.rename_selected)
self.delete_action = _action(self, "Delete", [QtGui.QKeySequence.StandardKey.Delete],
                             self.delete_selected)
self._actions = (self.create_action, self.rename_action, self.delete_action)@}

An action is made with its text, its keys and what it runs.

@d Make an action that carries its keys
@{def _action(parent, text, keys, run):
    made = QAction(text, parent)
    made.setShortcuts([QtGui.QKeySequence(key) for key in keys])
    made.triggered.connect(run)
    return made@}

A key press is matched against the actions' keys, with the keypad's
flag taken off so that the Insert and Del keys of the number pad work too.
The match is made twice: when Qt asks whether the tree wants the key before
it tries the window's shortcuts (\texttt{ShortcutOverride}), and when the
key arrives.  The context menu offers the actions for the scene under the
pointer, and Delete and Rename only where they apply.

@d Run the actions of the scene tree from keys and the context menu
@{def _key_action(self, event):
    modifiers = int(event.modifiers()) & ~int(Qt.KeyboardModifier.KeypadModifier)
    pressed = QtGui.QKeySequence(event.key() | modifiers)
    return next((action.trigger for action in self._actions
                 for key in action.shortcuts()
                 if pressed.matches(key) == QtGui.QKeySequence.SequenceMatch.ExactMatch),
                None)

def _show_menu(self, position):
    item = self.itemAt(position)
    if item is not None:
        self.setCurrentItem(item, 0)
    scene = self.selected_scene()
    self.delete_action.setEnabled(scene is not None and scene.parent is not None)
    self.rename_action.setEnabled(scene is not None)
    menu = QtWidgets.QMenu(self)
    menu.addActions(self._actions)
    menu.exec(self.viewport().mapToGlobal(position))
    self.delete_action.setEnabled(True)
    self.rename_action.setEnabled(True)@}

\section{The parameter view}
\label{sec:parameter-view}

The parameter view shows one node: the one node selected in the current
scene.  With none or several selected it says so and shows no editors.  At
the top stands the node's title, the name of its type and its id, with the
type's description below; then one row per parameter, a label made from the
parameter's name and the editor that its type asks for
(section~\ref{sec:parameter-editors}).

The view is a scroll area, so that a node with many parameters fits a short
dock.  Its page is rebuilt when the selection or the current scene changes,
and only then; a change of a value, from the view itself, from an undo or
from anywhere else, goes to the one editor that shows it.

@o qde/editor/parameters.py
@{# Tangled from chapters/panels.w: edit the chapter, not this file.
"""The parameter view: the selected node's parameters as editors made from its type."""

@<Imports of the parameter view module@>


class ParameterView(QtWidgets.QScrollArea):
    """The parameters of the one selected node; every edit is a SetValue command."""

    status_message = Signal(str)

    def __init__(self, document, parent=None):
        super().__init__(parent)
        self.document = document
        self.node_id = None
        self.editors = {}
        self.setWidgetResizable(True)
        self.setMinimumWidth(260)
        @<Follow the selection, the current scene and its graph@>
        self._show_selection()

    @<Show the page of the selected node@>

    @<Add the rows of a node's parameters@>

    @<Show a changed value in its editor@>

    @<Send an edit to the document as a command@>@| ParameterView @}

The view follows the document's selection and current scene, and the graph
of the current scene; when the scene changes, it leaves the old graph and
follows the new one.  As in the scene tree, it lets go of all of them when
it is destroyed.

@d Follow the selection, the current scene and its graph
@{self._graph = document.scene.graph
self._followed = follow(self, [(document.selection_changed, self._show_selection),
                               (document.scene_changed, self._show_selection),
                               (self._graph.changed, self._graph_changed)])@}

A page is a fresh widget: the title, a form of rows and a stretch below
them.  Setting it as the scroll area's widget deletes the old page with its
editors.

@d Show the page of the selected node
@{def _show_selection(self, *_):
    self._follow_graph(self.document.scene.graph)
    selection, node = self.document.selection, self._selected_node()
    page = QtWidgets.QWidget()
    layout = QtWidgets.QVBoxLayout(page)
    self.title = QtWidgets.QLabel()
    self.title.setWordWrap(True)
    self.title.setTextFormat(Qt.TextFormat.RichText)
    layout.addWidget(self.title)
    self.node_id, self.editors = None if node is None else node.id, {}
    if node is None:
        self.title.setText("<i>No node selected</i>" if not selection else
                           f"<i>{len(selection)} nodes selected: select one to edit "
                           "its parameters</i>")
    else:
        self._add_parameters(node, layout)
    layout.addStretch(1)
    self.setWidget(page)

@<Follow the graph of the current scene@>@}

The view follows the graph of the current scene, and only that one; the
node it shows is the selection's one node, if it is in that graph.

@d Follow the graph of the current scene
@{def _follow_graph(self, graph):
    if graph is not self._graph:
        self._followed.remove((self._graph.changed, self._graph_changed))
        self._graph.changed.disconnect(self._graph_changed)
        self._graph = graph
        self._followed.append((graph.changed, self._graph_changed))
        graph.changed.connect(self._graph_changed)

def _selected_node(self):
    present = {node.id: node for node in self._graph.nodes}
    if len(self.document.selection) == 1:
        return present.get(next(iter(self.document.selection)))
    return None@}

The title names the node's type and, in grey, its id.  Each editor is made
by \texttt{make\_editor} from the parameter, shown with the node's value,
and its edits are tied to the parameter's name.  A label's tool tip is the
parameter's description and range, so a user who wonders what
\texttt{k} means finds out where the value is.  Two small methods are the hooks by
which the animation editor (chapter~\ref{chap:animation-editor}) adds a
key button to a row and shows an animated value at the playhead:
\texttt{\_row} gives the widget of a parameter's row, here the editor
itself, and \texttt{\_value} the value an editor shows, here the node's.

@d Add the rows of a node's parameters
@{def _add_parameters(self, node, layout):
    definition = node.definition
    self.title.setText(f"<b>{html.escape(definition.name)}</b> "
                       f"<span style='color: gray'>{html.escape(node.id)}</span>"
                       f"<br><small>{html.escape(definition.description)}</small>")
    form = QtWidgets.QFormLayout()
    form.setFieldGrowthPolicy(form.FieldGrowthPolicy.AllNonFixedFieldsGrow)
    for parameter in definition.parameters:
        editor = make_editor(parameter, self.document.gesture)
        editor.show_value(self._value(node, parameter.name))
        editor.edited.connect(functools.partial(self._edit, parameter.name))
        label = QtWidgets.QLabel(parameter_label(parameter))
        label.setToolTip(parameter_tip(parameter))
        label.setBuddy(editor.focus_widget())
        self.editors[parameter.name] = editor
        form.addRow(label, self._row(parameter, editor))
    if not definition.parameters:
        form.addRow(QtWidgets.QLabel("<i>This node has no parameters.</i>"))
    layout.addLayout(form)

def _row(self, parameter, editor):
    return editor

def _value(self, node, name):
    return node.value(name)@}

The graph announces every change; the view cares about the values of its
node, and about its node being removed or coming back.  A new value goes to
its editor's \texttt{show\_value}, which changes what the editor shows
without reporting an edit, so an undo never produces a command and a
command never produces a second one.

@d Show a changed value in its editor
@{def _graph_changed(self, change):
    if change.kind == "value" and change.node == self.node_id:
        editor = self.editors.get(change.input)
        if editor is not None:
            editor.show_value(self._value(self._graph.node(self.node_id),
                                          change.input))
    elif change.kind in ("added", "removed") and (
            change.node == self.node_id or change.node in self.document.selection):
        self._show_selection()@}

An edit becomes a \texttt{SetValue}.  The editor supplies the merge key:
\texttt{None} for a typed value, which is an undo step of its own, and the
key of its gesture for each step of a drag, which the history merges into
one.  The editors keep their values within the parameter's range, so the
model has nothing to refuse; should it refuse all the same, the editor is
set back to the model's value and the reason goes to the status bar.

@d Send an edit to the document as a command
@{def _edit(self, name, value, merge_key):
    scene, node_id = self.document.scene, self.node_id
    try:
        self.document.do(commands.SetValue(scene, node_id, name, value,
                                           merge_key=merge_key))
    except GraphError as error:
        self.status_message.emit(str(error))
        self.editors[name].show_value(self._value(scene.graph.node(node_id), name))@}

\section{Editors generated from the definition}
\label{sec:parameter-editors}

Which editor a parameter gets is decided by its type, and by nothing else:
one table maps each parameter type of
chapter~\ref{chap:node-definitions} to the class of its editor.  A new
parameter type needs one new row and one new class, and no node ever needs
an editor of its own; the range and the options come from the definition.

\begin{center}
\begin{tabular}{@@{}ll@@{}}
\toprule
Type & Editor \\
\midrule
\texttt{float} & a slider and a number field \\
\texttt{int} & a number field without decimals \\
\texttt{bool} & a check box \\
\texttt{enum} & a list of the options \\
\texttt{vec2}, \texttt{vec3}, \texttt{vec4} & one number field per component \\
\texttt{colour} & three number fields and a colour button \\
\bottomrule
\end{tabular}
\end{center}

@o qde/editor/parameter_editors.py
@{# Tangled from chapters/panels.w: edit the chapter, not this file.
"""Editors of parameter values, one class per parameter type, chosen by one table."""

@<Imports of the parameter editors module@>


@<The editor of a parameter@>


@<Enter a number within a parameter's range@>


@<Choose the span of a parameter's slider@>


@<Build the editor of a number parameter@>


@<Build the editor of a whole-number parameter@>


@<Build the editor of a vector parameter@>


@<Build the editor of a colour parameter@>


@<Build the editors of switches and choices@>


PARAMETER_EDITORS = {"float": NumberEditor, "int": WholeNumberEditor,
                     "bool": SwitchEditor, "enum": ChoiceEditor,
                     "vec2": VectorEditor, "vec3": VectorEditor, "vec4": VectorEditor,
                     "colour": ColourEditor, "file": FileEditor}


def make_editor(parameter, gesture):
    """The editor for parameter's type; gesture() gives the token of a new drag."""
    return PARAMETER_EDITORS[parameter.type](parameter, gesture)


@<Label a parameter and explain it@>@| PARAMETER_EDITORS make_editor @}

Every editor is a row widget with the same two duties.  It shows a value
when told (\texttt{show\_value}), and it reports the user's edits on its
\texttt{edited} signal with the value and a merge key.  All of an editor's
reports pass through \texttt{\_report}, which stays silent while the editor
is being shown a value: Qt's widgets emit their change signals for a value
set by the program just as for one set by the user, and this one flag is
what keeps the view from answering the model's announcements with new
commands.

@d The editor of a parameter
@{class ParameterEditor(QtWidgets.QWidget):
    """The editor of one parameter: show_value(value) in, edited(value, merge_key) out."""

    edited = Signal(object, object)

    def __init__(self, parameter, gesture):
        super().__init__()
        self.parameter = parameter
        self._gesture = gesture
        self._showing = False
        self.row = QtWidgets.QHBoxLayout(self)
        self.row.setContentsMargins(0, 0, 0, 0)
        self.setToolTip(parameter_tip(parameter))

    def show_value(self, value):
        """Show value without reporting it as an edit."""
        self._showing = True
        try:
            self._show(value)
        finally:
            self._showing = False

    def focus_widget(self):
        """The widget that takes the keyboard focus for this editor."""
        return self.row.itemAt(0).widget()

    def _report(self, value, merge_key=None):
        if not self._showing:
            self.edited.emit(value, merge_key)

    @<Add a widget to an editor and keep the wheel for scrolling@>@| ParameterEditor show_value focus_widget edited @}

An editor sits in a scroll area, and Qt's fields, sliders and lists take
the mouse wheel whenever the pointer is over them: scrolling down a long
list of parameters would change every value it passes.  So each widget of
an editor takes the keyboard focus only by a click or Tab, and a wheel
event over a widget without the focus is passed on to the scroll area; a
widget with the focus takes the wheel as usual, each notch an undo step of
its own.

@d Add a widget to an editor and keep the wheel for scrolling
@{def _add(self, widget, stretch=0):
    widget.setFocusPolicy(Qt.FocusPolicy.StrongFocus)
    widget.installEventFilter(self)
    self.row.addWidget(widget, stretch)
    return widget

def eventFilter(self, watched, event):
    if event.type() == QtCore.QEvent.Type.Wheel and not watched.hasFocus():
        event.ignore()
        return True
    return False@}

\subsection{Numbers}

All numbers are entered in one kind of field, a \texttt{QDoubleSpinBox}
bounded by the parameter's range (an open end is bounded far away).  Qt's
spin box refuses to let the user type a number outside its range: typing
\texttt{500} into a field that ends at 179 stops at \texttt{50}, which is
not what the user meant.  The field therefore lets any number be typed and
corrects it to the nearest end of the range when the user presses Enter or
leaves the field, so that the typed value is clamped rather than mangled.
The field reports a typed value only when it is finished
(\texttt{keyboardTracking} off), so a typed number is one undo step.  It
uses the C locale, a point for the decimals on every machine.  Qt sizes a
spin box to show the longest number of its range, which for an open range
is a billion; the field asks for the width of \texttt{-0000.000} at most,
and, being allowed to shrink below that, makes do with that of
\texttt{-0.000}, so that all fields of the view are alike and three of
them fit a narrow dock.

@d Enter a number within a parameter's range
@{class NumberField(QtWidgets.QDoubleSpinBox):
    """A field for one number of a parameter; a typed number is clamped to the range."""

    FAR = 1e9

    def __init__(self, parameter, decimals=3):
        super().__init__()
        self.setLocale(QtCore.QLocale.c())
        self.setDecimals(decimals)
        low = -self.FAR if parameter.minimum is None else parameter.minimum
        high = self.FAR if parameter.maximum is None else parameter.maximum
        self.setRange(low, high)
        self.setKeyboardTracking(False)
        self.setSizePolicy(QtWidgets.QSizePolicy.Policy.Preferred,
                           QtWidgets.QSizePolicy.Policy.Fixed)
        nearest = QtWidgets.QAbstractSpinBox.CorrectionMode.CorrectToNearestValue
        self.setCorrectionMode(nearest)

    def validate(self, text, position):
        state, text, position = super().validate(text, position)
        if state == QtGui.QValidator.State.Invalid and _NUMBER.fullmatch(text.strip()):
            state = QtGui.QValidator.State.Intermediate
        return state, text, position

    def fixup(self, text):
        try:
            number = float(text.strip())
        except ValueError:
            return super().fixup(text)
        return self.textFromValue(min(max(number, self.minimum()), self.maximum()))

    def sizeHint(self):
        return self._capped(super().sizeHint(), "-0000.000")

    def minimumSizeHint(self):
        return self._capped(super().minimumSizeHint(), "-0.000")

    def _capped(self, hint, text):
        room = self.fontMetrics().horizontalAdvance(text) + 28
        return QtCore.QSize(min(hint.width(), room), hint.height())


_NUMBER = re.compile(r"[+-]?(\d+\.?\d*|\.\d+)?([eE][+-]?\d*)?")@| NumberField @}

A slider needs two ends, and many parameters have one or none: a radius
starts at zero and has no upper limit, an angle has no limit at all.  For
an open end the slider reaches a \emph{round} number (1, 2 or 5 times a
power of ten) at least twice the value's size, and at least 1, beyond zero
or the closed end, so a radius of 0.62 gets a slider from 0 to 2, a
shininess of 40 one from 1 to 100 and an angle of 35 one from $-100$ to
100.  The field beside the slider
is not bound by the span: a value typed beyond it is kept, and the slider
takes a new span around it.  The slider has a thousand steps; a value taken
from it is rounded to the decimals that one step resolves.

@d Choose the span of a parameter's slider
@{def slider_span(parameter, value):
    """The (low, high) ends of a slider for parameter around value."""
    low, high = parameter.minimum, parameter.maximum
    if low is not None and high is not None:
        return float(low), float(high)
    reach = max(1.0, 2.0 * abs(value))
    if low is not None:
        return float(low), _round_up(max(low, 0.0) + reach)
    if high is not None:
        return -_round_up(max(-high, 0.0) + reach), float(high)
    return -_round_up(reach), _round_up(reach)


def _round_up(size):
    """The least of 1, 2 or 5 times a power of ten that is at least size."""
    power = 10.0 ** math.floor(math.log10(size))
    return next(power * step for step in (1, 2, 5, 10) if power * step >= size)@| slider_span @}

The number editor pairs the slider with a field.  A drag of the slider is
one gesture: pressing the handle takes a fresh token from the document, and
every value during the drag is reported with the key
\texttt{("value", token)}, which the history merges into one undo step.  A
click beside the handle or an arrow key moves the slider by a step and is
an undo step of its own, as is every value typed into the field.

@d Build the editor of a number parameter
@{class NumberEditor(ParameterEditor):
    """A slider and a field for a float parameter; a slider drag is one gesture."""

    STEPS = 1000

    def __init__(self, parameter, gesture):
        super().__init__(parameter, gesture)
        self.field = NumberField(parameter)
        self.slider = QtWidgets.QSlider(Qt.Orientation.Horizontal)
        self.slider.setRange(0, self.STEPS)
        self.slider.setPageStep(self.STEPS // 20)
        self._add(self.field, 1)
        self._add(self.slider, 2)
        self._span, self._drag = None, None
        self.slider.sliderPressed.connect(self._press)
        self.slider.sliderReleased.connect(self._release)
        self.slider.valueChanged.connect(self._slide)
        self.field.valueChanged.connect(self._report)

    def _press(self):
        self._drag = ("value", self._gesture())

    def _release(self):
        self._drag = None

    def _slide(self, step):
        low, high = self._span
        decimals = max(0, math.ceil(-math.log10((high - low) / self.STEPS)))
        self._report(round(low + (high - low) * step / self.STEPS, decimals), self._drag)

    def _show(self, value):
        self.field.setValue(value)
        if self._span is None or not self._span[0] <= value <= self._span[1]:
            self._span = slider_span(self.parameter, value)
        low, high = self._span
        self.slider.setValue(round((value - low) / (high - low) * self.STEPS))@| NumberEditor @}

A whole number is entered in the same field with no decimals; the editor
reports it as an \texttt{int}, the type the model keeps.  A range of whole
numbers begins at the first whole number inside it.

@d Build the editor of a whole-number parameter
@{class WholeNumberEditor(ParameterEditor):
    """A field without decimals for an int parameter."""

    def __init__(self, parameter, gesture):
        super().__init__(parameter, gesture)
        self.field = NumberField(parameter, decimals=0)
        if parameter.minimum is not None:
            self.field.setMinimum(math.ceil(parameter.minimum))
        if parameter.maximum is not None:
            self.field.setMaximum(math.floor(parameter.maximum))
        self._add(self.field)
        self.field.valueChanged.connect(lambda number: self._report(round(number)))

    def _show(self, value):
        self.field.setValue(value)@| WholeNumberEditor @}

\subsection{Vectors and colours}

A vector gets one field per component, side by side, each bound by the
parameter's range, which applies to every component.  A field's tool tip
names its component.  Editing one component reports the whole vector, with
the other components as the model has them, not as the fields round them
to three decimals.

@d Build the editor of a vector parameter
@{class VectorEditor(ParameterEditor):
    """One field per component of a vec2, vec3, vec4 or colour parameter."""

    COMPONENTS = "xyzw"

    def __init__(self, parameter, gesture):
        super().__init__(parameter, gesture)
        self.fields = []
        self._value = parameter.default
        for index, component in enumerate(self.COMPONENTS[:parameter.size]):
            field = NumberField(parameter)
            field.setToolTip(f"{parameter.name}.{component}")
            field.valueChanged.connect(functools.partial(self._edit_component, index))
            self.fields.append(self._add(field, 1))

    def value(self):
        """The vector the editor shows, as a tuple."""
        return tuple(self._value)

    def _edit_component(self, index, number):
        self._report(self._value[:index] + (number,) + self._value[index + 1:])

    def _show(self, value):
        self._value = tuple(value)
        for field, component in zip(self.fields, value):
            field.setValue(component)@| VectorEditor @}

A colour is a vector of three components, red, green and blue, each a
linear value from 0 to 1, with a button beside the fields that shows the
colour and opens Qt's colour dialog.  Both the button and the dialog live
in the display's encoding, not in linear values, so the editor converts:
the swatch shows $c^{1/\gamma}$ of the linear value $c$, as the renderer
encodes its image (section~\ref{sec:shading}), and a colour chosen in the
dialog becomes $c = e^{\gamma}$ of its encoded component $e$, rounded to
the decimals the fields show.  The dialog is
opened by a method of its own, so that a test can choose a colour without
a modal dialog.

@d Build the editor of a colour parameter
@{class ColourEditor(VectorEditor):
    """Three fields for a linear RGB colour and a button that opens a colour dialog."""

    COMPONENTS = "rgb"
    GAMMA = ShadingOptions().gamma

    def __init__(self, parameter, gesture):
        super().__init__(parameter, gesture)
        self.button = QtWidgets.QToolButton()
        self.button.setToolTip("Choose a colour")
        self.button.setIconSize(QtCore.QSize(28, 14))
        self.button.clicked.connect(self._choose)
        self._add(self.button)

    def choose_colour(self, shown):
        """The colour the user picks starting from shown (a QColor); None if cancelled."""
        chosen = QtWidgets.QColorDialog.getColor(shown, self,
                                                 f"Choose {self.parameter.name}")
        return chosen if chosen.isValid() else None

    def _choose(self):
        chosen = self.choose_colour(self._encoded(self.value()))
        if chosen is not None:
            decimals = self.fields[0].decimals()
            self._report(tuple(round(part ** self.GAMMA, decimals)
                               for part in chosen.getRgbF()[:3]))

    def _encoded(self, linear):
        return QtGui.QColor.fromRgbF(*(min(max(c, 0.0), 1.0) ** (1 / self.GAMMA)
                                       for c in linear))

    def _show(self, value):
        super()._show(value)
        swatch = QtGui.QPixmap(self.button.iconSize())
        swatch.fill(self._encoded(value))
        self.button.setIcon(QtGui.QIcon(swatch))@| ColourEditor choose_colour @}

\subsection{Switches, choices and files}

A boolean is a check box, an enumeration a list of its options in the
definition's order.  The model keeps an option by its name, so the editor
reports the name and finds a name's place when shown one.  A file, such as
the LUT of a colour grade, is a line of text whose path is reported when
the user leaves the line or presses Enter, and only if it changed.

@d Build the editors of switches and choices
@{class SwitchEditor(ParameterEditor):
    """A check box for a bool parameter."""

    def __init__(self, parameter, gesture):
        super().__init__(parameter, gesture)
        self.box = QtWidgets.QCheckBox()
        self.box.toggled.connect(self._report)
        self._add(self.box)
        self.row.addStretch(1)

    def _show(self, value):
        self.box.setChecked(value)


class ChoiceEditor(ParameterEditor):
    """A list of the options of an enum parameter."""

    def __init__(self, parameter, gesture):
        super().__init__(parameter, gesture)
        self.box = QtWidgets.QComboBox()
        self.box.addItems(parameter.options)
        self.box.currentIndexChanged.connect(
            lambda index: self._report(self.parameter.options[index]))
        self._add(self.box)

    def _show(self, value):
        self.box.setCurrentIndex(self.parameter.options.index(value))


class FileEditor(ParameterEditor):
    """A line for the path of a file parameter; empty: no file."""

    def __init__(self, parameter, gesture):
        super().__init__(parameter, gesture)
        self.line = QtWidgets.QLineEdit()
        self.line.setPlaceholderText("no file")
        self.line.editingFinished.connect(self._finished)
        self._add(self.line, 1)
        self._shown = ""

    def _show(self, value):
        self._shown = value
        self.line.setText(value)

    def _finished(self):
        if self.line.text().strip() != self._shown:
            self._report(self.line.text().strip())@| SwitchEditor ChoiceEditor FileEditor @}

\subsection{Labels and tool tips}

A parameter's label is its name with the underscores taken out, so
\texttt{fov\_degrees} reads \emph{Fov degrees}.  Its tool tip is the
definition's description of the parameter, if it has one, followed by its
type and range, so that a user sees the limits before running into them.

@d Label a parameter and explain it
@{def parameter_label(parameter):
    """The name of parameter as a label: 'fov_degrees' reads 'Fov degrees'."""
    return parameter.name.replace("_", " ").capitalize()


def parameter_tip(parameter):
    """The description of parameter, with its type and range."""
    low, high = parameter.minimum, parameter.maximum
    limits = ("" if low is None and high is None else
              f", at least {low:g}" if high is None else
              f", at most {high:g}" if low is None else f", {low:g} to {high:g}")
    if parameter.options:
        limits = ": " + ", ".join(parameter.options)
    tip = f"{parameter.name} ({parameter.type}{limits})"
    return f"{parameter.description}\n{tip}" if parameter.description else tip@| parameter_label parameter_tip @}

\section{How the panels are tested}
\label{sec:panels-tests}

The tests, in \texttt{tests/test\_panels.py}, drive the real widgets under
Xvfb with the keys and the mouse, on the demo project opened through
\texttt{Document.open}, and after every step compare the widgets with the
model rather than with what the test expects the widgets to show.  For the
scene tree, a walk over its items must give the names, order and node
counts of a walk over the scene graph, and its selection must be the
document's current scene.  The tests check:

\begin{itemize}
\item Insert and Ctrl+Shift+N create a child scene, selected and opened for
  naming; typing a name and Enter names it; new scenes are called
  \emph{Scene}, \emph{Scene 2}, and so on.  Undoing all of it, and redoing
  part of it, keeps the tree in step.
\item F2 and a double click rename in place; a taken or blank name keeps the
  old one, makes no command and says why on \texttt{status\_message}.
\item Del on the root makes no command and says why, before anything is
  asked; Del on a scene with nodes asks (the test answers no, then yes);
  an empty scene goes without asking; undo brings a deleted scene back
  with the scenes below it.
\item A drop above, below and onto a scene moves it through
  \texttt{MoveScene}; a drop onto itself or a scene below it is refused,
  with a message, while dragging and on the drop.  Qt's drag runs a loop of
  its own that waits for the window system, so these tests send the drag's
  enter, move and drop events that Qt would send.
\item The context menu, opened as a right click opens it, offers the three
  actions with their keys, Delete only below the root; choosing
  \emph{New child scene} leaves the new name open for typing.
\item With the tree in a main window whose Delete action has the key Del,
  Del in the tree deletes the scene and not the window's selection.
\end{itemize}

For the parameter view:

\begin{itemize}
\item A node of every type of the library, and one of a test type with a
  parameter of each of the eight types, gets the editor the table names,
  showing the node's values, under a title with its type and id; none or
  two selected nodes are said so.
\item A value typed into a field, or into one component of a vector, is one
  undo step; undo shows the old value again in the field.  A number typed
  beyond the range (500 for a field of view that ends at 179, $-3$, $-2$
  for a radius) is clamped, not mangled; a radius typed beyond its
  slider's span gets a new span.
\item A drag of a slider's handle, pressed, moved in twenty steps and
  released, changes the value at every step and is exactly one undo step;
  two drags are two; a drag past the end stops at the maximum.
\item The check box, the list of options, the whole-number field and the
  colour button (with the dialog answered by the test) edit through the
  history, and undo shows the old values; undoing the node's addition
  empties the view.
\item Values set by commands from elsewhere are shown and make no command of
  the view's own; the mouse wheel over an editor without the focus is left
  to the scroll area.
\end{itemize}

Each of these tests was checked once against a broken panel: without the
flag that keeps \texttt{show\_value} silent, without the gesture of a
slider drag, without the clamping of a typed number, without placing the
item of a created scene, without claiming the keys before the window's
shortcuts, and without the filter of the wheel, some of them fail.
