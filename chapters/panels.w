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

@<Import for the scene tree module@>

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
        self.editItem(item, 0)@| rename_selected @}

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
    return answer == buttons.Yes@| confirm_delete @}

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

@<Import for the parameter view module@>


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

@<Import for the parameter editors module@>


@<Edit one parameter@>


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

@d Edit one parameter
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

    @<Add a widget to an editor and keep the wheel for scrolling@>@| ParameterEditor show_value focus_widget @}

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

\section{The tests of the panels}
\label{sec:panels-tests}

The tests below drive the real widgets under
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

@o tests/test_panels.py
@{# Tangled from chapters/panels.w: edit the chapter, not this file.
"""The scene tree and the parameter view (chapter "The scene tree and the parameter
view").

Driven through the real widgets with key and mouse events under Xvfb; the model is
checked after every step, and undo and redo must keep the widgets in step with it."""

@<Import for the tests of the panels@>

DEMO = Path(qde.__file__).resolve().parent / "projects" / "demo.json"
EDITING = QtWidgets.QAbstractItemView.State.EditingState


@<Test the scene tree as a user drives it@>


@<Test the parameter view as a user drives it@>@}

The tests of the scene tree come first, with the helpers that show a panel.

@d Test the scene tree as a user drives it
@{@<Show a panel of the demo project in an active window@>


@<Compare the scene tree's items with the scene graph@>


@<Click a scene and type its name as a user does@>


@<Test that the tree shows the scenes and a click makes one current@>


@<Test that Insert creates a child scene that is named by typing@>


@<Test that F2 and a double click rename in place or say why not@>


@<Test that the root stays and a scene with nodes asks before it goes@>


@<Test that an empty scene goes without asking and the counts follow@>


@<Test that dragging a scene moves it through the history@>


@<Test that a scene cannot be dropped into itself or below itself@>


@<Open a scene's context menu and choose one of its actions@>


@<Test that the tree's actions have their keys and keep them from the window@>@}

The tests of the parameter view follow, with a node type of their own.

@d Test the parameter view as a user drives it
@{@<Make a node type with a parameter of every type and read its editors@>


@<Select a node and type into its fields@>


@<Test that every parameter gets its editor showing its value@>


@<Test that a typed value or component is one undo step@>


@<Test that typed values are clamped and open ranges get round spans@>


@<Drag a slider's handle with the left button held@>


@<Test that a slider drag is one undo step and stays within its range@>


@<Test that two slider drags are two undo steps@>


@<Test that switches, choices, counts and colours edit through the history@>


@<Test that a path is one step and values set elsewhere make no command@>


@<Test that the wheel is left to the scroll area unless an editor has focus@>


@<Test that the labels come from the names and the tool tips give the range@>@}

Each test opens the demo project afresh and shows a panel in an active
window of its own, with the keyboard focus where a user's click would
put it; the panel's status messages are kept for the test to read.

@d Show a panel of the demo project in an active window
@{@@pytest.fixture
def document():
    return Document.open(DEMO)


def shown(widget, qtbot):
    """widget, shown in an active window, with the status messages it sends kept in
    widget.messages."""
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


@@pytest.fixture
def tree(qtbot, document):
    made = shown(SceneTree(document), qtbot)
    made.setFocus()
    return made


@@pytest.fixture
def view(qtbot, document):
    return shown(ParameterView(document), qtbot)@}

The tree is compared with the model, not with what the test expects: a
walk over the items must give the names, order and node counts of a walk
over the scene graph, and the selected item must be the current scene.

@d Compare the scene tree's items with the scene graph
@{def undo_steps(document):
    """Undo everything; the number of undo steps there were."""
    count = 0
    while document.undo() is not None:
        count += 1
    return count


def model_shape(scene):
    return (scene.name, len(scene.graph.nodes),
            [model_shape(child) for child in scene.children])


def tree_shape(item):
    return (item.text(0), int(item.text(1)),
            [tree_shape(item.child(i)) for i in range(item.childCount())])


def in_step(tree, document):
    """The tree's items show the scene graph: names, order, counts, and the current
    scene."""
    assert tree.topLevelItemCount() == 1
    assert tree_shape(tree.topLevelItem(0)) == model_shape(
        document.project.scenes.root)
    assert tree.selected_scene() is document.scene
    return True


def item_of(tree, name):
    found = tree.findItems(name,
                           Qt.MatchFlag.MatchExactly | Qt.MatchFlag.MatchRecursive, 0)
    assert len(found) == 1, name
    return found[0]@}

A click lands in the middle of a scene's item; a name is typed into the
open editor of the tree, whose text is selected, and confirmed with
Enter.

@d Click a scene and type its name as a user does
@{def click(qtbot, tree, name, double=False):
    """Click the item of a scene; a double click is a click followed by Qt's
    double-click event, as from X."""
    centre = tree.visualItemRect(item_of(tree, name)).center()
    qtbot.mouseClick(tree.viewport(), Qt.MouseButton.LeftButton,
                     Qt.KeyboardModifier.NoModifier, centre)
    if double:
        qtbot.mouseDClick(tree.viewport(), Qt.MouseButton.LeftButton,
                          Qt.KeyboardModifier.NoModifier, centre)


def editing(qtbot, tree):
    """Wait until the tree has a scene's name open for editing."""
    qtbot.waitUntil(lambda: tree.state() == EDITING, timeout=2000)


def name_editor(tree):
    """The open editor of a scene's name."""
    editors = [child for child in tree.viewport().findChildren(QtWidgets.QLineEdit)
               if child.isVisible()]
    assert len(editors) == 1
    return editors[0]


def type_name(qtbot, tree, name):
    """Type name into the open name editor (its text is selected) and press Enter."""
    editor = name_editor(tree)
    editor.selectAll()
    qtbot.keyClicks(editor, name)
    qtbot.keyClick(editor, Qt.Key.Key_Return)
    qtbot.waitUntil(lambda: tree.state() != EDITING)@}

The tree shows the three scenes of the demo with their node counts, a
click makes a scene the current one and a scene made current elsewhere
is selected in the tree; a new scene takes the first free name.

@d Test that the tree shows the scenes and a click makes one current
@{def test_the_tree_shows_the_scenes_with_their_node_counts(tree, document):
    assert [scene.name for scene in document.project.scenes] == ["Main", "Operations",
                                                                 "Replication"]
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


def test_a_new_scene_gets_the_first_free_name(document):
    scenes = document.project.scenes
    assert free_scene_name(scenes) == "Scene"
    document.do(commands.CreateScene(scenes, "Scene"))
    document.do(commands.CreateScene(scenes, "Scene 2"))
    assert free_scene_name(scenes) == "Scene 3"@}

Insert and Ctrl+Shift+N create a child of the current scene, select it
and open its name for typing; Esc keeps the name it was given.  Undoing
all four steps and redoing two keeps the tree in step with the scene
graph at each.

@d Test that Insert creates a child scene that is named by typing
@{def test_insert_creates_a_child_scene_that_is_named_by_typing(qtbot, tree, document):
    click(qtbot, tree, "Operations")
    qtbot.keyClick(tree, Qt.Key.Key_Insert)
    editing(qtbot, tree)
    type_name(qtbot, tree, "Intro")
    intro = document.project.scenes.find("Intro")
    assert intro.parent.name == "Operations" and document.scene is intro
    assert in_step(tree, document)
    tree.setFocus()
    control_shift = (Qt.KeyboardModifier.ControlModifier
                     | Qt.KeyboardModifier.ShiftModifier)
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
    assert [scene.name for scene in document.project.scenes] == ["Main", "Operations",
                                                                 "Replication"]
    assert tree_shape(tree.topLevelItem(0)) == model_shape(
        document.project.scenes.root)
    document.redo()
    document.redo()
    assert document.project.scenes.find("Intro").parent.name == "Operations"
    assert tree_shape(tree.topLevelItem(0)) == model_shape(
        document.project.scenes.root)@}

F2 and a double click open the name for editing in place, and undo
renames back; a name that is taken or blank keeps the old one, makes no
command, and says why once.

@d Test that F2 and a double click rename in place or say why not
@{def test_f2_and_double_click_rename_in_place_and_undo_renames_back(qtbot, tree,
                                                                   document):
    click(qtbot, tree, "Operations")
    qtbot.keyClick(tree, Qt.Key.Key_F2)
    type_name(qtbot, tree, "Shapes")
    assert document.project.scenes.find("Shapes") is document.scene
    click(qtbot, tree, "Replication", double=True)
    type_name(qtbot, tree, "Copies")
    assert [scene.name for scene in document.project.scenes] == ["Main", "Shapes",
                                                                 "Copies"]
    assert in_step(tree, document)
    document.undo()
    assert item_of(tree, "Replication") and in_step(tree, document)
    document.undo()
    assert item_of(tree, "Operations") and in_step(tree, document)
    document.redo()
    assert item_of(tree, "Shapes") and in_step(tree, document)


@@pytest.mark.parametrize("name, reason",
                         [("Replication", "already"), ("   ", "blank")])
def test_a_refused_name_keeps_the_old_one_and_says_why(qtbot, tree, document, name,
                                                       reason):
    click(qtbot, tree, "Operations")
    qtbot.keyClick(tree, Qt.Key.Key_F2)
    type_name(qtbot, tree, name)
    assert item_of(tree, "Operations").text(0) == "Operations"
    assert [scene.name for scene in document.project.scenes] == ["Main", "Operations",
                                                                 "Replication"]
    assert len(tree.messages) == 1 and reason in tree.messages[0]
    assert document.history.undo_text == ""@}

Del on the root says why it cannot be deleted before anything is asked;
Del on a scene with nodes asks first, and the test answers no and then
yes; undo brings the scene back with what was below it.

@d Test that the root stays and a scene with nodes asks before it goes
@{def test_the_root_refuses_to_be_deleted_and_says_why(qtbot, tree, document):
    click(qtbot, tree, "Main")
    tree.confirm_delete = lambda scene, count: pytest.fail(
        "the root must be refused before asking")
    qtbot.keyClick(tree, Qt.Key.Key_Delete)
    assert "root" in tree.messages[-1]
    assert document.history.undo_text == "" and in_step(tree, document)


def test_deleting_a_scene_with_nodes_asks_first(qtbot, tree, document):
    asked = []
    tree.confirm_delete = (lambda scene, count:
                           asked.append((scene.name, count)) or answers.pop(0))
    answers = [False, True]
    click(qtbot, tree, "Operations")
    qtbot.keyClick(tree, Qt.Key.Key_Delete)
    assert [scene.name for scene in document.project.scenes] == ["Main", "Operations",
                                                                 "Replication"]
    qtbot.keyClick(tree, Qt.Key.Key_Delete)
    assert [scene.name for scene in document.project.scenes] == ["Main",
                                                                 "Replication"]
    assert asked[0] == asked[1] and asked[0][0] == "Operations" and asked[0][1] > 0
    assert in_step(tree, document)
    document.undo()
    assert [scene.name for scene in document.project.scenes] == ["Main", "Operations",
                                                                 "Replication"]
    assert tree_shape(tree.topLevelItem(0)) == model_shape(
        document.project.scenes.root)
    document.redo()
    assert tree_shape(tree.topLevelItem(0)) == model_shape(
        document.project.scenes.root)@}

An empty scene goes without a question, and the count of a scene's nodes
follows a node added or taken away by a command from elsewhere.

@d Test that an empty scene goes without asking and the counts follow
@{def test_deleting_an_empty_scene_does_not_ask(qtbot, tree, document):
    scenes = document.project.scenes
    document.do(commands.CreateScene(scenes, "Empty", scenes.find("Operations")))
    tree.confirm_delete = lambda scene, count: pytest.fail(
        "an empty scene is deleted without asking")
    click(qtbot, tree, "Empty")
    qtbot.keyClick(tree, Qt.Key.Key_Delete)
    assert [scene.name for scene in scenes] == ["Main", "Operations", "Replication"]
    assert in_step(tree, document)


def test_the_tree_follows_node_counts(document, tree):
    operations = document.project.scenes.find("Operations")
    document.do(commands.AddNode(operations, document.project.library["sphere"]))
    assert item_of(tree, "Operations").text(1) == str(len(operations.graph.nodes))
    document.undo()
    assert tree_shape(tree.topLevelItem(0)) == model_shape(
        document.project.scenes.root)@}

Qt's own drag runs a loop that waits for the window system, so a drag of
a scene is sent as the enter, move and drop events that Qt would send.
A drop onto, above and below a scene moves the dragged one there through
the history, and four undo steps bring the tree back.

@d Test that dragging a scene moves it through the history
@{def drop(tree, dragged, target, where="on"):
    """Drag scene dragged over scene target and drop it there: a drag enter, a move
    and a drop event."""
    rect = tree.visualItemRect(item_of(tree, target))
    point = {"on": rect.center(),
             "above": QtCore.QPoint(rect.center().x(), rect.top() + 1),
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
    assert [scene.name for scene in scenes.root.children] == ["Operations",
                                                              "Replication"]
    assert tree_shape(tree.topLevelItem(0)) == model_shape(scenes.root)@}

A scene dropped onto itself, or onto a scene below it, is refused while
dragging and on the drop, with a message, and makes no command.

@d Test that a scene cannot be dropped into itself or below itself
@{def test_a_scene_cannot_be_dropped_into_itself_or_below_itself(tree, document):
    scenes = document.project.scenes
    document.do(commands.MoveScene(scenes, scenes.find("Replication"),
                                   scenes.find("Operations"), 0))
    assert not drop(tree, "Operations", "Replication")
    assert not drop(tree, "Operations", "Operations")
    assert tree.messages and all("itself" in message for message in tree.messages)
    assert scenes.find("Replication").parent.name == "Operations"
    assert undo_steps(document) == 1
    assert tree_shape(tree.topLevelItem(0)) == model_shape(scenes.root)@}

The context menu is opened by the event that a right click makes; a
timer then reads the actions it offers and chooses one with Enter, as a
user would.

@d Open a scene's context menu and choose one of its actions
@{def context_menu(qtbot, tree, name, choice):
    """Open the context menu on a scene as a right click does, note what it offers,
    choose choice."""
    offered = {}

    def choose():
        menu = QtWidgets.QApplication.activePopupWidget()
        offered.update({action.text(): (action.isEnabled(),
                                        action.shortcut().toString())
                        for action in menu.actions()})
        menu.setActiveAction(next(action for action in menu.actions()
                                  if action.text() == choice))
        qtbot.keyClick(menu, Qt.Key.Key_Return)

    QtCore.QTimer.singleShot(0, choose)
    centre = tree.visualItemRect(item_of(tree, name)).center()
    QtWidgets.QApplication.sendEvent(tree.viewport(), QtGui.QContextMenuEvent(
        QtGui.QContextMenuEvent.Reason.Mouse, centre,
        tree.viewport().mapToGlobal(centre)))
    return offered@}

The menu offers its three actions with their keys, Delete only below the
root, and a new child scene is left open for typing.  In a main window
whose own Delete action has the key Del, Del in the tree deletes the
scene and not the window's selection of nodes.

@d Test that the tree's actions have their keys and keep them from the window
@{def test_the_context_menu_offers_the_actions_with_their_keys(qtbot, tree, document):
    offered = context_menu(qtbot, tree, "Main", "New child scene")
    assert offered == {"New child scene": (True, "Ins"), "Rename": (True, "F2"),
                       "Delete": (False, "Del")}
    assert [scene.name
            for scene in document.project.scenes.root.children][-1] == "Scene"
    editing(qtbot, tree)
    qtbot.keyClick(name_editor(tree), Qt.Key.Key_Escape)
    tree.confirm_delete = lambda scene, count: True
    offered = context_menu(qtbot, tree, "Replication", "Delete")
    assert offered["Delete"] == (True, "Del")
    assert [scene.name for scene in document.project.scenes] == ["Main", "Operations",
                                                                 "Scene"]
    assert in_step(tree, document)
    assert [key.toString()
            for key in tree.create_action.shortcuts()] == ["Ins", "Ctrl+Shift+N"]


def test_the_tree_keeps_its_keys_from_the_windows_shortcuts(qtbot, document):
    window = QtWidgets.QMainWindow()
    tree = SceneTree(document)
    window.setCentralWidget(tree)
    fired = []
    delete_nodes = QAction("Delete nodes", window)
    delete_nodes.setShortcut(
        QtGui.QKeySequence(QtGui.QKeySequence.StandardKey.Delete))
    delete_nodes.triggered.connect(lambda: fired.append("window"))
    window.addAction(delete_nodes)
    shown(window, qtbot)
    tree.confirm_delete = lambda scene, count: True
    click(qtbot, tree, "Replication")
    tree.setFocus()
    qtbot.keyClick(tree, Qt.Key.Key_Delete)
    assert not fired
    assert [scene.name for scene in document.project.scenes] == ["Main", "Operations"]@}

The parameter view is tried on every node type of the library and on a
test type that has one parameter of each of the eight types, so that an
editor of every kind is shown at least once.  What an editor shows is
read from its widgets.

@d Make a node type with a parameter of every type and read its editors
@{EVERY_TYPE = NodeDefinition(
    id="every_type", name="Every type", category="test",
    description="One parameter of each type.",
    inputs=(Input("size", "float", 0.5, minimum=0.0, maximum=2.0,
                  description="How big."),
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
    return editor.box.currentText()@}

A node is selected through the document, and a value is typed into a
field as a user types it: focus, select all, the keys, Enter.

@d Select a node and type into its fields
@{def select(document, node_id, scene=None):
    if scene is not None:
        document.select_scene(scene)
    document.select_nodes({node_id})


def node_value(document, node_id, name):
    return document.scene.graph.node(node_id).value(name)


def field_of(view, name, component=0):
    editor = view.editors[name]
    if isinstance(editor, VectorEditor):
        return editor.fields[component]
    return editor.field


def type_into(qtbot, field, text):
    """Put the keyboard focus into a number field, replace its text by typing, press
    Enter."""
    field.setFocus()
    field.selectAll()
    qtbot.keyClicks(field, text)
    qtbot.keyClick(field, Qt.Key.Key_Return)@}

Every parameter of every node gets the editor that the table of
section~\ref{sec:parameter-editors} names, showing the node's value,
under a title with its type and id; no node and two nodes selected are
said so, and a scene change empties the view.

@d Test that every parameter gets its editor showing its value
@{def test_every_parameter_of_the_library_gets_its_editor_showing_the_value(
        view, document):
    seen = set()
    for definition in [*document.project.library, EVERY_TYPE]:
        if definition.output is None:
            continue
        node_id = document.do(commands.AddNode(document.scene, definition)).node_id
        select(document, node_id)
        assert list(view.editors) == [parameter.name
                                      for parameter in definition.parameters]
        assert definition.name in view.title.text() and node_id in view.title.text()
        for parameter in definition.parameters:
            editor = view.editors[parameter.name]
            assert type(editor) is PARAMETER_EDITORS[parameter.type]
            assert value_in(editor) == pytest.approx(
                node_value(document, node_id, parameter.name), abs=5e-4)
            seen.add(parameter.type)
    assert seen == set(PARAMETER_EDITORS)


def test_the_view_says_when_no_node_or_many_are_selected(view, document):
    assert "No node selected" in view.title.text() and not view.editors
    document.select_nodes({"camera", "dome"})
    assert "2 nodes selected" in view.title.text() and not view.editors
    select(document, "camera")
    assert list(view.editors) == ["position", "target", "up", "fov_degrees"]
    document.select_scene(document.project.scenes.find("Operations"))
    assert not view.editors@}

A value typed into a field, or into one component of a vector, is one
undo step, and undo shows the old value in the field again.

@d Test that a typed value or component is one undo step
@{def test_a_typed_value_is_one_undo_step_and_undo_shows_the_old_value(
        qtbot, view, document):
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
    assert field_of(view, "radius").value() == 1.5
    assert node_value(document, "dome", "radius") == 1.5


def test_a_vector_component_is_typed_into_its_own_field(qtbot, view, document):
    select(document, "camera")
    type_into(qtbot, field_of(view, "position", 1), "3.25")
    assert node_value(document, "camera", "position") == (4.4, 3.25, 5.6)
    document.undo()
    assert value_in(view.editors["position"]) == pytest.approx((4.4, 2.7, 5.6))@}

A number typed beyond the range is clamped, not mangled, and a radius
typed beyond its slider's span gets a new span with the value in its
middle; open ranges get round spans.

@d Test that typed values are clamped and open ranges get round spans
@{def test_typed_values_are_clamped_to_the_range(qtbot, view, document):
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
    slider = view.editors["radius"].slider
    assert slider.value() == slider.maximum() // 2
    assert not view.messages


def test_open_ranges_get_round_slider_spans():
    radius, angle = Input("r", "float", minimum=0.0), Input("a", "float")
    shininess = Input("s", "float", minimum=1.0)
    assert slider_span(radius, 0.62) == (0.0, 2.0)
    assert slider_span(angle, 35.0) == (-100.0, 100.0)
    assert slider_span(shininess, 40.0) == (1.0, 100.0)
    assert slider_span(Input("f", "float", minimum=1.0, maximum=179.0),
                       40.0) == (1.0, 179.0)@}

A slider is dragged by its handle, found through the style as Qt draws
it, with the left button held; the move is sent as the mouse event that
Qt makes of a real drag (the docstring says why).

@d Drag a slider's handle with the left button held
@{def drag_to(widget, point):
    """Move the mouse with the left button held down to point in widget.

    qtbot.mouseMove (QTest.mouseMove) of Qt 5 warps the X pointer instead, whose
    motion carries no button and arrives late, so the move is sent as the mouse event
    that Qt makes of a real drag."""
    QtWidgets.QApplication.sendEvent(widget, QtGui.QMouseEvent(
        QtCore.QEvent.Type.MouseMove, QtCore.QPointF(point),
        Qt.MouseButton.LeftButton, Qt.MouseButton.LeftButton,
        Qt.KeyboardModifier.NoModifier))


def handle_centre(slider):
    option = QtWidgets.QStyleOptionSlider()
    slider.initStyleOption(option)
    rect = slider.style().subControlRect(QtWidgets.QStyle.ComplexControl.CC_Slider,
                                         option,
                                         QtWidgets.QStyle.SubControl.SC_SliderHandle,
                                         slider)
    return rect.center()@}

A drag of a slider's handle in twenty steps changes the value at every
step and is exactly one undo step, which takes the value back to where
it was; a drag past the end stops at the maximum.

@d Test that a slider drag is one undo step and stays within its range
@{def test_a_slider_drag_is_one_undo_step(qtbot, view, document):
    select(document, "camera")
    slider = view.editors["fov_degrees"].slider
    start = handle_centre(slider)
    qtbot.mousePress(slider, Qt.MouseButton.LeftButton,
                     Qt.KeyboardModifier.NoModifier, start)
    seen = []
    for dx in range(5, 100, 5):
        drag_to(slider, QtCore.QPoint(start.x() + dx, start.y()))
        seen.append(node_value(document, "camera", "fov_degrees"))
    qtbot.mouseRelease(slider, Qt.MouseButton.LeftButton,
                       Qt.KeyboardModifier.NoModifier,
                       QtCore.QPoint(start.x() + 95, start.y()))
    assert len(set(seen)) > 5 and seen == sorted(seen) and seen[-1] > 40.0
    assert field_of(view, "fov_degrees").value() == pytest.approx(seen[-1])
    assert 1.0 <= seen[-1] <= 179.0
    assert undo_steps(document) == 1
    assert node_value(document, "camera", "fov_degrees") == 40.0
    assert field_of(view, "fov_degrees").value() == 40.0


def test_a_slider_stays_within_a_closed_range(qtbot, view, document):
    select(document, "camera")
    slider = view.editors["fov_degrees"].slider
    start = handle_centre(slider)
    qtbot.mousePress(slider, Qt.MouseButton.LeftButton,
                     Qt.KeyboardModifier.NoModifier, start)
    drag_to(slider, QtCore.QPoint(start.x() + 2000, start.y()))
    qtbot.mouseRelease(slider, Qt.MouseButton.LeftButton,
                       Qt.KeyboardModifier.NoModifier,
                       QtCore.QPoint(start.x() + 2000, start.y()))
    assert node_value(document, "camera", "fov_degrees") == 179.0@}

Two drags, however, are two undo steps: the gesture ends with the
release of the button.

@d Test that two slider drags are two undo steps
@{def test_two_slider_drags_are_two_undo_steps(qtbot, view, document):
    select(document, "dome")
    slider = view.editors["radius"].slider
    for dx in (30, -60):
        start = handle_centre(slider)
        qtbot.mousePress(slider, Qt.MouseButton.LeftButton,
                         Qt.KeyboardModifier.NoModifier, start)
        drag_to(slider, QtCore.QPoint(start.x() + dx // 2, start.y()))
        drag_to(slider, QtCore.QPoint(start.x() + dx, start.y()))
        qtbot.mouseRelease(slider, Qt.MouseButton.LeftButton,
                           Qt.KeyboardModifier.NoModifier,
                           QtCore.QPoint(start.x() + dx, start.y()))
    assert undo_steps(document) == 2@}

The check box, the list of options, the whole-number field and the
colour button, with the dialog answered by the test, edit through the
history; undo shows the old values, and undoing the node's addition
empties the view.

@d Test that switches, choices, counts and colours edit through the history
@{def test_switches_choices_whole_numbers_and_colours_edit_through_the_history(
        qtbot, view, document):
    node_id = document.do(commands.AddNode(document.scene, EVERY_TYPE)).node_id
    select(document, node_id)
    box = view.editors["on"].box
    qtbot.mouseClick(box, Qt.MouseButton.LeftButton,
                     pos=QtCore.QPoint(box.height() // 2, box.height() // 2))
    assert node_value(document, node_id, "on") is False
    combo = view.editors["mode"].box
    combo.setFocus()
    qtbot.keyClick(combo, Qt.Key.Key_Down)
    assert node_value(document, node_id, "mode") == "round"
    type_into(qtbot, field_of(view, "count"), "12")
    count = node_value(document, node_id, "count")
    assert count == 9 and type(count) is int
    tint = view.editors["tint"]
    tint.choose_colour = lambda shown: QtGui.QColor(255, 0, 128)
    qtbot.mouseClick(tint.button, Qt.MouseButton.LeftButton)
    red, green, blue = node_value(document, node_id, "tint")
    assert (red, green, blue) == (1.0, 0.0, round((128 / 255) ** 2.2, 3))
    assert value_in(tint) == (red, green, blue)
    for _ in range(4):
        document.undo()
    assert [value_in(view.editors[name])
            for name in ("on", "mode", "count")] == [True, "soft", 3]
    assert value_in(view.editors["tint"]) == pytest.approx((0.2, 0.4, 0.8))
    document.undo()         # the node's addition: the node goes, and the view says so
    assert not view.editors and "No node selected" in view.title.text()@}

A typed path is one undo step and Enter on an unchanged one is none.
Values set by commands from elsewhere are shown, and the view makes no
command of its own when it shows them.

@d Test that a path is one step and values set elsewhere make no command
@{def test_a_typed_path_is_one_undo_step_and_an_unchanged_one_is_none(
        qtbot, view, document):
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
    assert value_in(view.editors["lut"]) == ""
    assert node_value(document, node_id, "lut") == ""


def test_the_view_follows_values_set_elsewhere_without_commands_of_its_own(
        view, document):
    select(document, "camera")
    document.do(commands.SetValue(document.scene, "camera", "fov_degrees", 60.0))
    document.do(commands.SetValue(document.scene, "camera", "up", (0.0, 0.0, 1.0)))
    assert field_of(view, "fov_degrees").value() == 60.0
    assert value_in(view.editors["up"]) == (0.0, 0.0, 1.0)
    assert undo_steps(document) == 2
    assert field_of(view, "fov_degrees").value() == 40.0@}

The mouse wheel over an editor without the focus is left to the scroll
area, so that scrolling through a long list of parameters does not
change them on the way; an editor with the focus takes it.

@d Test that the wheel is left to the scroll area unless an editor has focus
@{def wheel(widget, notches):
    """Turn the mouse wheel over widget; True if the widget took the event (else it
    goes to the parents)."""
    centre = QtCore.QPointF(widget.rect().center())
    event = QtGui.QWheelEvent(centre, QtCore.QPointF(
                                  widget.mapToGlobal(widget.rect().center())),
                              QtCore.QPoint(), QtCore.QPoint(0, 120 * notches),
                              Qt.MouseButton.NoButton,
                              Qt.KeyboardModifier.NoModifier,
                              Qt.ScrollPhase.NoScrollPhase, False)
    QtWidgets.QApplication.sendEvent(widget, event)
    return event.isAccepted()


def test_the_wheel_is_left_to_the_scroll_area_unless_an_editor_has_the_focus(
        view, document):
    """Qt hands an ignored wheel event from X on to the parents, the scroll area; a
    test's own is not."""
    select(document, "camera")
    slider, field = view.editors["fov_degrees"].slider, field_of(view, "position")
    assert not wheel(slider, -1) and not wheel(field, -1)
    assert node_value(document, "camera", "fov_degrees") == 40.0
    assert node_value(document, "camera", "position") == (4.4, 2.7, 5.6)
    field.setFocus()
    assert wheel(field, 1)
    assert node_value(document, "camera", "position")[0] == pytest.approx(5.4)@}

Last, the labels are made from the parameters' names and the tool tips
carry the range.

@d Test that the labels come from the names and the tool tips give the range
@{def test_the_editors_read_well(qtbot, view, document):
    """Not a check of pixels: the labels come from the names, the tool tips carry the
    range."""
    select(document, "camera")
    labels = [label.text() for label in view.widget().findChildren(QtWidgets.QLabel)]
    assert "Fov degrees" in labels
    assert "1 to 179" in view.editors["fov_degrees"].toolTip()@}
