\chapter{The application layer}
\label{chap:application}

The chapters so far built a model that can be changed and a renderer that
can draw it.  A user needs more than that: a change must be taken back when
it was a mistake, a document must know whether it holds unsaved work, and
the work must survive a crash.  These are the concerns of the
\emph{application layer} of the 2017 design, between the user interface and
the domain.  It lives in the package \texttt{qde.app}, which, like the
domain, imports neither Qt nor OpenGL, so that everything the editor does
to a project can be tested without a window.

The layer rests on one rule: \emph{views never change the model}.  A view
that wants a change builds a \emph{command}, a small object that knows how
to make the change and how to take it back, and hands it to the document.
The document runs it and keeps it in its \emph{history}.  The views learn of
the change the way they learn of every change: through the model's own
signals (\texttt{NodeGraph.changed}, \texttt{SceneGraph.changed}), whether
it came from a command, an undo or a redo.  So there is one model and one
history, and no edit can bypass the history, which is the defect most
reported of comparable tools.  This is the command pattern
\cite{gamma-patterns}, in the form of Qt's undo framework, but written in
plain Python to keep the layer free of Qt.

\section{Commands and the history}
\label{sec:history}

A command has a \texttt{text} for the Edit menu (``Undo Add Sphere''), a
\texttt{do} that makes the change and an \texttt{undo} that takes it back.
\texttt{do} runs again for a redo, so it must give the same result the
second time: a node added by a redo gets the id it got the first time,
because later commands in the history refer to it by that id.

A drag of a slider or of a node sends many commands, one for each step of
the mouse, but the user thinks of it as one change and wants one undo to
take all of it back.  Commands therefore have a \texttt{merge\_key}.  Two
consecutive commands with the same key, not \texttt{None}, become one step:
the later one is folded into the earlier one by \texttt{merge}.  The view
makes the key unique to one drag by including a \emph{gesture}, a number
the document hands out once per press of the mouse
(section~\ref{sec:document}).

@o qde/app/history.py
@{# Tangled from chapters/application.w: edit the chapter, not this file.
"""Undoable commands and the linear history that runs, undoes and redoes them."""

@<Import for the history module@>


@<Make every change of a project a command@>


class History:
    """The commands done and undone, with the point at which the document was
    saved."""

    def __init__(self):
        self._done = []
        self._undone = []
        self._clean = 0
        self.changed = Signal()

    @<Run a command and record it, merging the steps of a drag@>

    @<Undo and redo the latest command@>

    @<Say what undo and redo would do, and whether the document is saved@>
@| History @}

@d Make every change of a project a command
@{class Command:
    """One undoable change of a project: do() makes it (again), undo() takes it
    back."""

    text = ""
    merge_key = None

    def do(self):
        """Make the change; raise GraphError or SceneError, changing nothing, if
        refused."""
        raise NotImplementedError

    def undo(self):
        """Take the change back."""
        raise NotImplementedError

    def merge(self, later):
        """Fold a later command with the same merge_key into this one; False if
        not."""
        return False@| Command @}

A command that the model refuses raises in \texttt{do} and is not
recorded; since the model checks before it changes anything, nothing has
changed either.  A new command throws away what was undone: the history is
linear, as users of every editor expect.  If the saved state was among the
commands thrown away, no state of the history is the saved one any more.

A command merges with the one before only while that one is the latest
thing done and is not the saved state: a drag after a save must leave the
saved state reachable by undo.

@d Run a command and record it, merging the steps of a drag
@{def push(self, command):
    """Do command and record it as the latest step (or as part of the latest)."""
    command.do()
    if self._clean is not None and self._clean > len(self._done):
        self._clean = None
    self._undone.clear()
    latest = self._done[-1] if self._done else None
    merges = (latest is not None and command.merge_key is not None
              and latest.merge_key == command.merge_key
              and self._clean != len(self._done) and latest.merge(command))
    if not merges:
        self._done.append(command)
    self.changed.emit()
    return command@}

@d Undo and redo the latest command
@{def undo(self):
    """Take back the latest command; returns it (None when there is nothing to
    undo)."""
    if not self._done:
        return None
    command = self._done.pop()
    command.undo()
    self._undone.append(command)
    self.changed.emit()
    return command

def redo(self):
    """Do again the command undone last; returns it (None when there is none)."""
    if not self._undone:
        return None
    command = self._undone.pop()
    command.do()
    self._done.append(command)
    self.changed.emit()
    return command@}

@d Say what undo and redo would do, and whether the document is saved
@{@@property
def undo_text(self):
    """The text of the command that undo would take back; '' when there is none."""
    return self._done[-1].text if self._done else ""

@@property
def redo_text(self):
    """The text of the command that redo would do again; '' when there is none."""
    return self._undone[-1].text if self._undone else ""

@@property
def is_clean(self):
    """True when the document is as it was last saved (or loaded)."""
    return self._clean == len(self._done)

def set_clean(self, clean=True):
    """Mark the present state as saved, or (clean=False) as saved nowhere."""
    self._clean = len(self._done) if clean else None
    self.changed.emit()@| undo_text redo_text is_clean set_clean @}

\section{The commands of the node graph}
\label{sec:graph-commands}

Each change that the graph offers (chapter~\ref{chap:node-graph}) has its
command.  The commands keep what they need to take the change back, found
when they first run; their \texttt{undo} puts the graph back exactly as it
was, including the order of its nodes and connections, so that the saved
file after an undo is the file of before, byte for byte.

@o qde/app/commands.py
@{# Tangled from chapters/application.w: edit the chapter, not this file.
"""The undoable commands of the editor: every change of a project is one of
these."""

@<Import for the commands module@>


@<Add a node, and remove it again@>


@<Remove nodes with their connections, and put them back@>


@<Connect and disconnect two ports@>


@<Set a parameter value, merging the steps of a drag@>


@<Move nodes, merging the steps of a drag@>


@<Paste nodes from the clipboard@>


@<Set the scene's camera from a view@>


@<Change the scene tree@>


@<Run several commands as one@>@}

A node is added with the values and at the place the view chose; its id is
the graph's choice the first time and the same id on a redo.

@d Add a node, and remove it again
@{class AddNode(Command):
    """Add a node of a definition to a scene's graph; node_id is known after do()."""

    def __init__(self, scene, definition, position=(0.0, 0.0), values=None):
        self.scene, self.definition = scene, definition
        self.position, self.values = position, values
        self.node_id = None
        self.text = f"Add {definition.name}"

    def do(self):
        node = self.scene.graph.add_node(self.definition, self.values, self.position,
                                         self.node_id)
        self.node_id = node.id

    def undo(self):
        self.scene.graph.remove_node(self.node_id)@| AddNode @}

Removing nodes takes their connections with them.  The command notes, before
it removes anything, where each node and each connection stood in the
graph's order; the undo puts the nodes back at those places in increasing
order, then the connections, so that each lands where it was.

@d Remove nodes with their connections, and put them back
@{class RemoveNodes(Command):
    """Remove nodes and every connection into or out of them."""

    def __init__(self, scene, node_ids):
        self.scene, self.node_ids = scene, tuple(dict.fromkeys(node_ids))
        names = [scene.graph.node(node_id).definition.name
                 for node_id in self.node_ids]
        self.text = (f"Delete {names[0]}" if len(names) == 1
                     else f"Delete {len(names)} nodes")

    def do(self):
        graph, gone = self.scene.graph, set(self.node_ids)
        self._nodes = [(index, node) for index, node in enumerate(graph.nodes)
                       if node.id in gone]
        self._connections = [(index, c) for index, c in enumerate(graph.connections)
                             if c.source in gone or c.target in gone]
        for node_id in self.node_ids:
            graph.remove_node(node_id)

    def undo(self):
        graph = self.scene.graph
        for index, node in self._nodes:
            graph.add_node(node.definition, node.values, node.position, node.id,
                           index, node.curves)
        for index, c in self._connections:
            graph.connect(c.source, c.target, c.input, index)@| RemoveNodes @}

A connection made by a command is the latest of the graph's connections, so
undoing it and doing it again keeps the order.  A connection broken by a
command goes back to its place.  Within a batch (below), a node that an
earlier step adds has no id yet when the batch is made; such a node is
named by the \texttt{AddNode} command that adds it, and its id is looked up
when the connection is made.

@d Connect and disconnect two ports
@{class Connect(Command):
    """Feed the output of node source into the port called input of node target."""

    def __init__(self, scene, source, target, input):
        self.scene, self.source = scene, source
        self.target, self.input = target, input
        self.text = f"Connect {_named(source)} to {_named(target)}.{input}"

    def do(self):
        source, target = (n.node_id if isinstance(n, AddNode) else n
                          for n in (self.source, self.target))
        self.connection = self.scene.graph.connect(source, target, self.input)

    def undo(self):
        self.scene.graph.disconnect(self.connection)


def _named(node):
    return node.definition.name if isinstance(node, AddNode) else node


class Disconnect(Command):
    """Break a connection of a scene's graph."""

    def __init__(self, scene, connection):
        self.scene, self.connection = scene, connection
        self.text = (f"Disconnect {connection.source} from "
                     f"{connection.target}.{connection.input}")

    def do(self):
        self._index = self.scene.graph.connections.index(self.connection)
        self.scene.graph.disconnect(self.connection)

    def undo(self):
        c = self.connection
        self.scene.graph.connect(c.source, c.target, c.input,
                                 self._index)@| Connect Disconnect @}

Setting a value remembers the value of before the first time it runs.  A
later step of the same drag of the same parameter is folded in by taking
its value; the value of before stays the one of before the drag.

@d Set a parameter value, merging the steps of a drag
@{class SetValue(Command):
    """Give a parameter of a node a new value."""

    def __init__(self, scene, node_id, name, value, merge_key=None):
        self.scene, self.node_id, self.name, self.value = scene, node_id, name, value
        self.merge_key = merge_key
        self.text = f"Set {node_id}.{name}"
        self._before = None

    def do(self):
        node = self.scene.graph.node(self.node_id)
        before = node.value(self.name)
        self.scene.graph.set_value(self.node_id, self.name, self.value)
        if self._before is None:
            self._before = before

    def undo(self):
        self.scene.graph.set_value(self.node_id, self.name, self._before)

    def merge(self, later):
        if ((later.scene, later.node_id, later.name)
                != (self.scene, self.node_id, self.name)):
            return False
        self.value = later.value
        return True@| SetValue @}

Moving nodes works the same way for any number of nodes: several selected
nodes dragged together are one command per step, and the steps of a drag
merge into one.

@d Move nodes, merging the steps of a drag
@{class MoveNodes(Command):
    """Place nodes at new positions in the graph view: {node_id: (x, y)}."""

    def __init__(self, scene, positions, merge_key=None):
        self.scene, self.positions = scene, dict(positions)
        self.merge_key = merge_key
        self.text = "Move node" if len(self.positions) == 1 else "Move nodes"
        self._before = {}

    def do(self):
        graph = self.scene.graph
        for node_id, position in self.positions.items():
            self._before.setdefault(node_id, graph.node(node_id).position)
            graph.move(node_id, position)

    def undo(self):
        for node_id, position in self._before.items():
            self.scene.graph.move(node_id, position)

    def merge(self, later):
        if later.scene is not self.scene:
            return False
        self.positions.update(later.positions)
        for node_id, position in later._before.items():
            self._before.setdefault(node_id, position)
        return True@| MoveNodes @}

\subsection{Copy and paste}
\label{sec:clipboard}

The clipboard holds nodes as text: the part of a project file's scene that
the copied nodes make, written by \texttt{graph\_document}
(chapter~\ref{chap:scenes}) with the connections between them.  Text can
travel through the system's clipboard, from one scene to another and from
one running editor to another, and it is read back by the same checked
reader that reads a project file, so a pasted text that was edited by hand
is refused with the place of its mistake.  Output nodes are not copied: a
graph has one, and a pasted second one would be refused.

@o qde/app/clipboard.py
@{# Tangled from chapters/application.w: edit the chapter, not this file.
"""Nodes on the clipboard: a part of a scene, as the text of a project file's
scene."""

@<Import for the clipboard module@>

NODES_MIME_TYPE = "application/x-qde-nodes"


@<Write copied nodes as text@>


@<Read pasted nodes into a graph of their own@>@| NODES_MIME_TYPE @}

@d Write copied nodes as text
@{def copy_nodes(scene, node_ids):
    """The nodes of node_ids in scene (not the output node) and the connections
    between them, as clipboard text."""
    kept = {node.id for node in scene.graph.nodes
            if node.id in set(node_ids) and node.definition.output is not None}
    return json.dumps({"qde": "nodes", **graph_document(scene.graph, kept)},
                      indent=1)@| copy_nodes @}

The pasted text is read into a new, empty graph first.  Every check of the
model runs there, and only a part that passes them all reaches the scene.

@d Read pasted nodes into a graph of their own
@{def read_nodes(text, library):
    """The NodeGraph that clipboard text describes; GraphError names a mistake."""
    try:
        value = json.loads(text)
    except (TypeError, json.JSONDecodeError):
        raise GraphError("the clipboard holds no QDE nodes") from None
    document = Located(value, "", "clipboard", GraphError)
    if not isinstance(value, dict) or value.get("qde") != "nodes":
        document.fail("the clipboard holds no QDE nodes")
    document.only("qde", "nodes", "connections")
    graph = NodeGraph()
    read_graph(document, graph, library)
    return graph@| copy_nodes read_nodes @}

Pasting adds the nodes of that graph to the scene under new ids, shifted by
an offset so that a copy does not hide its original, and then the
connections between them under the new ids.  The first run chooses the ids;
a redo uses the same ones.

@d Paste nodes from the clipboard
@{class PasteNodes(Command):
    """Add the nodes of clipboard text to a scene; node_ids are known after do()."""

    def __init__(self, scene, text, library, offset=(40.0, 40.0)):
        self.scene, self.offset = scene, offset
        self._pasted = read_nodes(text, library)
        self.node_ids = ()
        self.text = "Paste" if self._pasted.nodes else "Paste nothing"

    def do(self):
        graph, (dx, dy) = self.scene.graph, self.offset
        chosen = iter(self.node_ids)
        renamed = {}
        for node in self._pasted.nodes:
            x, y = node.position
            added = graph.add_node(node.definition, node.values, (x + dx, y + dy),
                                   next(chosen, None), curves=node.curves)
            renamed[node.id] = added.id
        for c in self._pasted.connections:
            graph.connect(renamed[c.source], renamed[c.target], c.input)
        self.node_ids = tuple(renamed.values())

    def undo(self):
        for node_id in reversed(self.node_ids):
            self.scene.graph.remove_node(node_id)@| PasteNodes @}

\subsection{Several commands as one}

Some changes of the user are several changes of the model, such as setting
the scene's camera to the view, which sets four parameters.  A
\texttt{Batch} runs its commands in order as one step, and undoes them in
the reverse order.  If one of them is refused, those that ran are taken back
before the refusal is passed on, so a batch too changes all or nothing.

@d Run several commands as one
@{class Batch(Command):
    """Several commands as one undo step."""

    def __init__(self, text, commands):
        self.text, self.commands = text, tuple(commands)

    def do(self):
        done = []
        try:
            for command in self.commands:
                command.do()
                done.append(command)
        except (GraphError, SceneError):
            for command in reversed(done):
                command.undo()
            raise

    def undo(self):
        for command in reversed(self.commands):
            command.undo()@| Batch @}

The editor's render view has a camera of its own, which the user moves to
look around without changing the project
(chapter~\ref{chap:render-view}).  ``Set scene camera from view'' copies it
into the scene's camera node, the one connected to the output node; a scene
without one gets a camera node, connected to its output.  An input of the
camera that is animated is keyed at the scene time of the playhead instead
(chapter~\ref{chap:timeline}), since a value that a curve overrides would
show nothing.

@d Set the scene's camera from a view
@{def set_camera(scene, camera, library, time=0.0):
    """The command that makes camera (a Camera value) the camera of scene, keying
    the inputs that are animated at scene time time."""
    graph = scene.graph
    output = graph.sink()
    if output is None:
        raise GraphError("the scene has no output node to take a camera")
    values = {"position": tuple(camera.position), "target": tuple(camera.target),
              "up": tuple(camera.up), "fov_degrees": float(camera.fov_degrees)}
    feeding = graph.connections_into(output.id, "camera")
    if feeding:
        node = graph.node(feeding[0].source)
        return Batch("Set Camera from View",
                     [key_value(scene, node.id, name, value, time) if name in node.curves
                      else SetValue(scene, node.id, name, value)
                      for name, value in values.items()])
    x, y = output.position
    adding = AddNode(scene, library["camera"], (x - 220.0, y + 120.0), values)
    return Batch("Set Camera from View",
                 [adding,
                  Connect(scene, adding, output.id, "camera")])@| set_camera @}

\section{The commands of the scene tree}

The scene tree has four changes (chapter~\ref{chap:scenes}), and each has
its command.  A scene that a command creates is, on a redo, the very same
scene object, put back with \texttt{SceneGraph.restore}; likewise a deleted
scene comes back as itself, with its graph and the scenes below it.  So
every command later in the history that refers to the scene still finds
it.

@d Change the scene tree
@{class CreateScene(Command):
    """Add an empty scene below parent; scene is known after do()."""

    def __init__(self, scenes, name, parent=None, index=None):
        self.scenes, self.name, self.parent, self.index = scenes, name, parent, index
        self.scene = None
        self.text = f"Create Scene {name}"

    def do(self):
        if self.scene is None:
            self.scene = self.scenes.create(self.name, self.parent, self.index)
            self.parent = self.scene.parent
            self.index = self.parent.children.index(self.scene)
        else:
            self.scenes.restore(self.scene, self.parent, self.index)

    def undo(self):
        self.scenes.delete(self.scene)


@<Rename, delete and move a scene@>@| CreateScene @}

@d Rename, delete and move a scene
@{@<Rename a scene, undoably@>


@<Delete a scene with the scenes below it, undoably@>


@<Move a scene to another place in the tree, undoably@>@}

Renaming remembers the name of before, so that undo can give it back.

@d Rename a scene, undoably
@{class RenameScene(Command):
    """Give a scene a new name."""

    def __init__(self, scenes, scene, name):
        self.scenes, self.scene, self.name = scenes, scene, name
        self.text = f"Rename Scene {scene.name}"

    def do(self):
        self._before = self.scene.name
        self.scenes.rename(self.scene, self.name)

    def undo(self):
        self.scenes.rename(self.scene, self._before)@| RenameScene @}

Deleting remembers the place of the scene among its siblings; undo puts
the very same scene object back there, with the scenes below it.

@d Delete a scene with the scenes below it, undoably
@{class DeleteScene(Command):
    """Remove a scene and the scenes below it (and their clips from timeline)."""

    def __init__(self, scenes, scene, timeline=None):
        self.scenes, self.scene, self.timeline = scenes, scene, timeline
        self.text = f"Delete Scene {scene.name}"

    def do(self):
        self._parent = self.scene.parent
        self._index = self._parent.children.index(self.scene) if self._parent else 0
        self.scenes.delete(self.scene)
        @<Take the clips of the deleted scenes off the time line@>

    def undo(self):
        self.scenes.restore(self.scene, self._parent, self._index)
        for clip in self._clips:
            self.timeline.add(clip)@| DeleteScene @}

Moving remembers the parent and the place of before in the same way.

@d Move a scene to another place in the tree, undoably
@{class MoveScene(Command):
    """Put a scene at index among the children of parent."""

    def __init__(self, scenes, scene, parent, index):
        self.scenes, self.scene = scenes, scene
        self.parent, self.index = parent, index
        self.text = f"Move Scene {scene.name}"

    def do(self):
        self._parent = self.scene.parent
        self._index = self._parent.children.index(self.scene) if self._parent else 0
        self.scenes.move(self.scene, self.index, self.parent)

    def undo(self):
        self.scenes.move(self.scene, self._index, self._parent)@| MoveScene @}

\section{The open document}
\label{sec:document}

A \texttt{Document} is the project that the editor has open, together with
everything the editor knows about it that is not part of the project: the
file it came from, the history, whether it has changed since it was saved,
the scene being edited and the nodes selected in it.  All views of one
window share one document.  Besides the model's own signals it has four of
its own: \texttt{changed} after every command, undo or redo (with the
command), \texttt{scene\_changed} and \texttt{selection\_changed} when the
user looks at another scene or selects other nodes, and
\texttt{state\_changed} when the title of the window or the texts of the
Edit menu may have to change.

@o qde/app/document.py
@{# Tangled from chapters/application.w: edit the chapter, not this file.
"""The open document: a project with its file, history, current scene and
selection."""

@<Import for the document module@>


class Document:
    """A project as the editor has it open."""

    def __init__(self, project, path=None):
        self.project = project
        self.path = Path(path) if path is not None else None
        self.history = History()
        self.scene = project.scenes.root
        self.selection = frozenset()
        self.revision = 0
        self._gestures = itertools.count(1)
        self.changed, self.scene_changed = Signal(), Signal()
        self.selection_changed, self.state_changed = Signal(), Signal()
        self.time, self.time_changed = 0.0, Signal()
        self.history.changed.connect(self.state_changed.emit)
        project.scenes.changed.connect(self._follow_scene_tree)

    @<Open a document from a file, or start a new one@>

    @<Move the playhead of the document@>

    @<Run, undo and redo commands on the document@>

    @<Choose the scene and the nodes the user works on@>

    @<Save the document and say whether it is modified@>@| Document @}

A document comes from a file, or it is new.  A new project is not empty:
like the cube of a new Blender file, its root scene holds a sphere, a
camera and a light, connected to the output, so that the render view shows
something at once and the user sees how a scene is made.

@d Open a document from a file, or start a new one
@{@@classmethod
def open(cls, path, library=None):
    """The document of the project file at path; ProjectError names a mistake."""
    return cls(load_project(path, library), path)

@@classmethod
def new(cls, library=None):
    """A new, unsaved document: a sphere, a camera and a light in the root scene."""
    project = Project(library)
    graph, library = project.scenes.root.graph, project.library
    graph.add_node(library["output"], position=(420.0, 0.0), node_id="out")
    for node_id, position, port, values in (
            ("sphere", (160.0, -80.0), "shape", None),
            ("camera", (160.0, 40.0), "camera", None),
            ("point_light", (160.0, 160.0), "lights", {"position": (3.0, 5.0, 4.0)})):
        graph.add_node(library[node_id], values, position, node_id)
        graph.connect(node_id, "out", port)
    return cls(project)@}

Every command, undo and redo goes through the document, which passes it to
the history and then tidies up what the change may have left behind: nodes
that are gone leave the selection.  The revision counts the changes, so
that the autosave (section~\ref{sec:recovery}) can tell whether there is
anything new to save.  \texttt{gesture} hands out the numbers that make the
steps of one drag merge.

@d Run, undo and redo commands on the document
@{def do(self, command):
    """Run command and record it in the history; a refusal raises and changes
    nothing."""
    self.history.push(command)
    return self._changed(command)

def undo(self):
    """Take back the latest command; returns it, or None."""
    return self._changed(self.history.undo())

def redo(self):
    """Do again the command undone last; returns it, or None."""
    return self._changed(self.history.redo())

def gesture(self):
    """A number not handed out before: the commands of one drag share it in
    merge_key."""
    return next(self._gestures)

def _changed(self, command):
    if command is not None:
        self.revision += 1
        self.changed.emit(command)
        self.select_nodes(self.selection)
    return command@}

The current scene is always one of the project's: when the scene being
edited is deleted, by a command or by an undo, the document moves to the
nearest scene above it that is still there.  The selection holds only ids
of nodes of the current scene, and it is announced only when it changes.

@d Choose the scene and the nodes the user works on
@{def select_scene(self, scene):
    """Edit the node graph of scene from now on."""
    if scene is not self.scene:
        self.scene = scene
        self.selection = frozenset()
        self.scene_changed.emit(scene)

def select_nodes(self, node_ids):
    """Make the nodes of node_ids (those that exist in the current scene) the
    selection."""
    present = {node.id for node in self.scene.graph.nodes}
    selection = frozenset(node_id for node_id in node_ids if node_id in present)
    if selection != self.selection:
        self.selection = selection
        self.selection_changed.emit()

def _follow_scene_tree(self, change):
    if change.kind == "deleted":
        alive = set(self.project.scenes)
        scene = self.scene
        while scene not in alive:
            scene = scene.parent
        self.select_scene(scene)@}

Saving writes the project atomically (chapter~\ref{chap:scenes}): a failed
save raises \texttt{ProjectError} with the reason and leaves the old file
as it was, and the document stays modified.  A successful one marks the
present state of the history as the saved one.

@d Save the document and say whether it is modified
@{def save(self, path=None):
    """Write the project to path (default: its own file); ProjectError says why
    not."""
    path = Path(path) if path is not None else self.path
    if path is None:
        raise ProjectError("the document has no file yet: save it under a name")
    save_project(self.project, path)
    self.path = path
    self.history.set_clean()

@@property
def modified(self):
    """True when the project differs from its file (or has none and was changed)."""
    return not self.history.is_clean

@@property
def name(self):
    """The name of the document's file, or 'Untitled'."""
    return self.path.name if self.path is not None else "Untitled"@}

\section{Recovery after a crash}
\label{sec:recovery}

Saving is the user's decision; losing an hour of work to a crash should not
be.  While a document has changes, the editor writes it every 30 seconds to
a \emph{recovery file} in a folder of its own (by default the user's data
folder that Qt names).  A clean exit removes the file.  A file that is still
there when the editor starts was left by an editor that did not exit
cleanly, and the editor offers to restore it.

Each running editor writes its own file, named by its process id, so that
two editors do not overwrite each other's; a file whose process no longer
runs is an orphan, left by a crash.  The file holds the project and the
path of the file it came from, written atomically like a project file, so
that a crash during the autosave leaves the previous recovery file.  A
restored document has that path again, and is modified: its changes are
not in its file yet.

@o qde/app/recovery.py
@{# Tangled from chapters/application.w: edit the chapter, not this file.
"""Recovery files: autosaves of the open document, offered again after a crash."""

@<Import for the recovery module@>


class Recovery:
    """The recovery files in a folder; this process writes its own."""

    def __init__(self, folder):
        self.folder = Path(folder)
        self.path = self.folder / f"recovery-{os.getpid()}.json"
        self._revision = None

    @<Write the document to the recovery file when it has changed@>

    @<Find the recovery files that crashed editors left@>

    @<Restore a document from a recovery file@>


@<Tell whether a process runs@>@| Recovery @}

@d Write the document to the recovery file when it has changed
@{def autosave(self, document):
    """Write document to this process's recovery file if it changed since the last
    autosave and is not saved; returns True when a file was written."""
    if not document.modified:
        self.discard()
        return False
    if document.revision == self._revision and self.path.exists():
        return False
    self.folder.mkdir(parents=True, exist_ok=True)
    path = str(document.path) if document.path is not None else None
    write_document(self.path, {"qde": "recovery", "path": path,
                               "project": project_document(document.project)},
                   ProjectError)
    self._revision = document.revision
    return True

def discard(self):
    """Remove this process's recovery file (on a clean exit, or when all is saved)."""
    self.path.unlink(missing_ok=True)
    self._revision = None@}

@d Find the recovery files that crashed editors left
@{def orphans(self):
    """The recovery files of editors that no longer run, newest first."""
    found = []
    for path in self.folder.glob("recovery-*.json"):
        number = path.stem.removeprefix("recovery-")
        if number.isdigit() and int(number) != os.getpid() and not _runs(int(number)):
            found.append(path)
    return sorted(found, key=lambda path: path.stat().st_mtime, reverse=True)@}

Whether a process runs is asked with the signal 0, which checks and sends
nothing; a process of another user, which may not be signalled, runs.

@d Tell whether a process runs
@{def _runs(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True@}

A recovery file is read with the checks of a project file; a broken one
is reported like a broken project and can be thrown away.

@d Restore a document from a recovery file
@{@@staticmethod
def restore(path, library=None):
    """The document saved in the recovery file at path (modified, with its old
    file)."""
    document = read_document(path, ProjectError)
    document.only("qde", "path", "project")
    document.field("qde").choice("recovery")
    original = document.field("path")
    library = library if library is not None else NodeLibrary.load()
    restored = Document(read_project(document.field("project"), library),
                        original.text() if original.value is not None else None)
    restored.history.set_clean(False)
    return restored@}

\section{How the application layer is tested}
\label{sec:application-tests}

The tests of this chapter are part of it: they are tangled into
\texttt{build/tests/} and run by \texttt{make test}.  None of them needs a
window or a GL context.  The first group checks the history's bookkeeping;
the second, each command against the document it leaves, compared as the
text of the saved file; the third, a long random session of the user, and
the last, saving and recovery under \texttt{SIGKILL}.

@o tests/test_application.py
@{# Tangled from chapters/application.w: edit the chapter, not this file.
"""The application layer of chapter 'The application layer': commands, history,
documents, clipboard and recovery, without a window."""

@<Import for the application tests@>


@<Test the history's undo, redo, merging and saved state@>


@<Test that every command's undo gives back the file of before@>


@<Test copy and paste between scenes@>


@<Test the commands of the scene tree@>


@<Test a long random session of the user@>


@<Test saving and recovery under SIGKILL@>@}

The document is compared as the file it would save, so that ``the same
document'' means the same bytes.

@d Import for the application tests
@{import collections
import json
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from qde.app import Document, Recovery, commands, copy_nodes
from qde.foundation import Camera
from qde.model import GraphError, ProjectError, SceneError, load_project
from qde.model.project import project_document

DEMO = Path(__file__).resolve().parent.parent / "qde" / "projects" / "demo.json"


def text(document):
    """The document as the text of its file."""
    return json.dumps(project_document(document.project), indent=2)@}

The history is tested in two parts: the names of the commands and the saved
state first, then the merging of the steps of a drag.

@d Test the history's undo, redo, merging and saved state
@{@<Test that undo and redo name the command and track the saved state@>


@<Test that the steps of a drag merge into one undo step@>@}

Undo and redo name the command they would run, and the document knows
whether it is the one saved, even after the saved state was thrown away
with the commands undone.

@d Test that undo and redo name the command and track the saved state
@{def test_undo_and_redo_name_the_command_and_track_the_saved_state(tmp_path):
    document = Document.open(DEMO)
    scene = document.scene
    assert not document.modified and document.history.undo_text == ""
    document.do(commands.SetValue(scene, "dome", "radius", 0.7))
    assert document.modified and document.history.undo_text == "Set dome.radius"
    document.undo()
    assert not document.modified and document.history.redo_text == "Set dome.radius"
    document.redo()
    document.save(tmp_path / "saved.json")
    assert not document.modified
    document.undo()
    assert document.modified
    document.do(commands.SetValue(scene, "dome", "radius", 0.9))
    assert document.modified and not document.history.redo_text
    while document.undo():
        pass
    assert document.modified, "the saved state was thrown away with the redo branch"@}

The steps of one drag are one undo step, two drags are two, and a drag that
goes on after a save does not fold itself into the saved state.

@d Test that the steps of a drag merge into one undo step
@{def test_the_steps_of_one_drag_are_one_undo_step_and_two_drags_are_two():
    document = Document.open(DEMO)
    scene, before = document.scene, text(Document.open(DEMO))
    for drag in range(2):
        token = document.gesture()
        for step in range(5):
            document.do(commands.SetValue(scene, "dome", "radius",
                                          0.5 + 0.1 * step + drag,
                                          merge_key=("value", token)))
        token = document.gesture()
        for step in range(5):
            document.do(commands.MoveNodes(scene,
                                           {"dome": (step, drag), "blend": (0, step)},
                                           merge_key=("move", token)))
    assert scene.graph.node("dome").value("radius") == pytest.approx(1.9)
    after = text(document)
    for _ in range(2 * 2):
        document.undo()
    assert text(document) == before and not document.history.undo_text
    for _ in range(2 * 2):
        document.redo()
    assert text(document) == after  # each drag's redo gives its last step


def test_a_drag_after_a_save_does_not_merge_into_the_saved_state(tmp_path):
    document = Document.open(DEMO)
    key = ("value", document.gesture())
    document.do(commands.SetValue(document.scene, "dome", "radius", 0.6,
                                  merge_key=key))
    document.save(tmp_path / "saved.json")
    document.do(commands.SetValue(document.scene, "dome", "radius", 0.7,
                                  merge_key=key))
    document.undo()
    assert not document.modified
    assert document.scene.graph.node("dome").value("radius") == 0.6@}

Each command is run on the demo, undone and done again; after the undo the
file must be the one of before, and after the redo the one after the first
run.  A refused command changes nothing and is not recorded.

@d Test that every command's undo gives back the file of before
@{@<Make one command of every kind@>


@<Test that undo and redo of every kind of command give back the files@>


@<Test that a refused command changes nothing@>


@<Test that setting the camera adds a camera where there is none@>@}

There is one command of every kind, each made on the demo's main scene.
The connection is broken first, so that connecting it again is allowed.

@d Make one command of every kind
@{def connect_what_was_disconnected(scene):
    connection = scene.graph.connections[3]
    scene.graph.disconnect(connection)
    return commands.Connect(scene, connection.source, connection.target,
                            connection.input)


CAMERA = Camera((1.0, 2.0, 3.0), (0.0, 0.5, 0.0), (0.0, 1.0, 0.0), 50.0)
MAKERS = {
    "add": lambda s, lib: commands.AddNode(s, lib["torus"], (10.0, 20.0),
                                           {"major_radius": 2.0}),
    "remove": lambda s, lib: commands.RemoveNodes(s, ["dome", "plinth", "sun"]),
    "disconnect": lambda s, lib: commands.Disconnect(s, s.graph.connections[3]),
    "connect": lambda s, lib: connect_what_was_disconnected(s),
    "set": lambda s, lib: commands.SetValue(s, "dome", "radius", 0.25),
    "move": lambda s, lib: commands.MoveNodes(s, {"dome": (1.0, 2.0),
                                                  "plinth": (3.0, 4.0)}),
    "paste": lambda s, lib: commands.PasteNodes(s, copy_nodes(s, ["dome", "blend"]),
                                                lib),

    "camera": lambda s, lib: commands.set_camera(s, CAMERA, lib),
}@}

Each of them changes the file; its undo gives back the file of before, and
its redo the file of after.

@d Test that undo and redo of every kind of command give back the files
@{@@pytest.mark.parametrize("kind", MAKERS)
def test_undo_gives_back_the_file_of_before_and_redo_the_file_after(kind):
    document = Document.open(DEMO)
    command = MAKERS[kind](document.scene, document.project.library)
    before = text(document)
    document.do(command)
    after = text(document)
    assert after != before
    document.undo()
    assert text(document) == before
    document.redo()
    assert text(document) == after@}

Commands that the model refuses leave the project as it was and do not
show up in the history.

@d Test that a refused command changes nothing
@{def test_a_refused_command_changes_nothing_and_is_not_recorded():
    document = Document.open(DEMO)
    before = text(document)
    for refused in (commands.Connect(document.scene, "out", "dome", "shape"),
                    commands.Connect(document.scene, "camera", "blend", "a"),
                    commands.SetValue(document.scene, "dome", "radius", -1.0)):
        with pytest.raises(GraphError):
            document.do(refused)
    assert text(document) == before and not document.history.undo_text@}

Setting the camera from the view in a scene without a camera node adds one
and connects it to the output, in one step that one undo takes back.

@d Test that setting the camera adds a camera where there is none
@{def test_setting_the_camera_of_a_scene_without_one_adds_and_connects_a_camera():

    document = Document.new()
    scene, library = document.scene, document.project.library
    document.do(commands.RemoveNodes(scene, ["camera"]))
    document.do(commands.set_camera(scene, CAMERA, library))
    feeding = scene.graph.connections_into("out", "camera")
    assert scene.graph.node(feeding[0].source).value("position") == (1.0, 2.0, 3.0)
    document.undo()
    assert not scene.graph.connections_into("out", "camera")@}

Copied nodes keep their connections among each other and lose those to
nodes that were not copied; the output node is not copied.  A text that is
not QDE's, or a hand-edited one with a mistake, is refused with its place.

@d Test copy and paste between scenes
@{def test_pasting_into_another_scene_keeps_the_connections_between_the_copies():
    document = Document.open(DEMO)
    main, library = document.scene, document.project.library
    copied = copy_nodes(main, ["dome", "dome_place", "plinth_place", "blend", "out"])
    other = document.project.scenes.find("Operations")
    count = len(other.graph.nodes)
    paste = document.do(commands.PasteNodes(other, copied, library))
    assert len(paste.node_ids) == 4 and len(other.graph.nodes) == count + 4
    inner = [c for c in other.graph.connections if c.target in paste.node_ids]
    assert sorted(c.input for c in inner) == ["a", "b", "shape"]
    assert all(c.source in paste.node_ids for c in inner)
    pasted = other.graph.node(paste.node_ids[0])
    assert pasted.position == (main.graph.node("dome").position[0] + 40.0,
                               main.graph.node("dome").position[1] + 40.0)


@@pytest.mark.parametrize("clipboard, message", [
    ("hello", "no QDE nodes"),
    ('{"qde": "nodes", "nodes": [{"id": "a", "type": "blob"}]}',
     "clipboard: nodes[0].type: unknown node type 'blob'"),
    ('{"qde": "nodes", "nodes": '
     '[{"id": "a", "type": "sphere", "inputs": {"radius": -2}}]}',
     "nodes[0].inputs.radius: -2.0 is below the minimum 0.0"),
])
def test_a_bad_clipboard_is_refused_with_its_place(clipboard, message):
    document = Document.open(DEMO)
    with pytest.raises(GraphError) as refusal:
        commands.PasteNodes(document.scene, clipboard, document.project.library)
    assert message in str(refusal.value)@}

@d Test the commands of the scene tree
@{def test_a_deleted_scene_comes_back_with_its_children_and_graph():
    document = Document.open(DEMO)
    scenes = document.project.scenes
    operations = scenes.find("Operations")
    child = document.do(commands.CreateScene(scenes, "Child", operations)).scene
    document.do(commands.AddNode(child, document.project.library["sphere"]))
    before = text(document)
    document.select_scene(child)
    document.do(commands.DeleteScene(scenes, operations))
    assert document.scene is scenes.root, "the document left the deleted scene"
    document.undo()
    assert text(document) == before and scenes.find("Child") is child


def test_create_rename_move_and_their_undo_keep_the_same_scene_objects():
    document = Document.open(DEMO)
    scenes = document.project.scenes
    before = text(document)
    created = document.do(commands.CreateScene(scenes, "Intro", index=0))
    document.do(commands.RenameScene(scenes, created.scene, "Opening"))
    document.do(commands.MoveScene(scenes, created.scene, scenes.find("Operations"),
                                   0))
    after = text(document)
    for _ in range(3):
        document.undo()
    assert text(document) == before
    for _ in range(3):
        document.redo()
    assert text(document) == after and scenes.find("Opening") is created.scene
    with pytest.raises(SceneError):
        document.do(commands.DeleteScene(scenes, scenes.root))@}

The random session is the user who does everything, in any order, on any
scene: a hundred sessions of a hundred steps each, drawn by hypothesis
\cite{hypothesis}.  After each step every graph of the project must still
keep the rules of chapter~\ref{chap:node-graph}, and a refused step must
have changed nothing.  At the end, undoing everything must give the file
of the start and redoing everything the file of the end, byte for byte.

@d Test a long random session of the user
@{LIBRARY = load_project(DEMO).library
NAMES = st.sampled_from(["Main", "Intro", "Outro", "Room", " ", "Room 2"])


@<Draw a random command of the user@>


@<Draw a random value for a parameter@>


@<Check that every graph of a project keeps the rules@>


@<Test that a random session keeps the rules and undoes to the very file@>@}

A step of the user is drawn in two stages: first its kind, then what it
works on.  Undo and redo need nothing more; the commands of the scene tree
need a scene, the others a node of the scene.

@d Draw a random command of the user
@{def random_command(document, draw):
    """A command (or 'undo' / 'redo') of a random kind on random parts of the
    project."""
    scenes = document.project.scenes
    scene = draw(st.sampled_from(list(scenes)))
    graph, ids = scene.graph, [node.id for node in scene.graph.nodes]
    kind = draw(st.sampled_from(["add", "remove", "connect", "disconnect", "set",
                                 "move", "create", "rename", "delete", "move scene",
                                 "paste", "undo", "redo"]))
    pick = lambda items: draw(st.sampled_from(items))  # noqa: E731
    if kind in ("undo", "redo"):
        return kind
    if kind == "add":
        return commands.AddNode(scene, pick(sorted(LIBRARY, key=lambda d: d.id)))
    if kind in ("create", "rename", "delete", "move scene"):
        return {"create": lambda: commands.CreateScene(scenes, draw(NAMES), scene),
                "rename": lambda: commands.RenameScene(scenes, scene, draw(NAMES)),
                "delete": lambda: commands.DeleteScene(scenes, scene),
                "move scene": lambda: commands.MoveScene(
                    scenes, scene, pick(list(scenes)),
                    draw(st.integers(0, 3)))}[kind]()
    @<Draw a random command on a node of the scene@>@}

A command on a node needs a scene with nodes; a kind that does not fit the
node drawn (a connection to a node without ports, say) is no step at all.

@d Draw a random command on a node of the scene
@{if not ids:
    return None
node = graph.node(pick(ids))
if kind == "remove":
    return commands.RemoveNodes(scene, draw(st.lists(st.sampled_from(ids),
                                                     min_size=1, max_size=3)))
if kind == "connect" and node.definition.ports:
    port = pick(node.definition.ports).name
    return commands.Connect(scene, pick(ids), node.id, port)
if kind == "disconnect" and graph.connections:
    return commands.Disconnect(scene, pick(graph.connections))
if kind == "set" and node.definition.parameters:
    parameter = pick(node.definition.parameters)
    return commands.SetValue(scene, node.id, parameter.name,
                             random_value(draw, parameter))
if kind == "move":
    return commands.MoveNodes(scene, {node.id: (draw(st.integers(-99, 99)), 0.0)},
                              merge_key=draw(st.sampled_from([None, "drag"])))
if kind == "paste":
    origin = pick([other for other in scenes if other.graph.nodes])
    copied = draw(st.lists(st.sampled_from([n.id for n in origin.graph.nodes]),
                           min_size=1, max_size=4))
    return commands.PasteNodes(scene, copy_nodes(origin, copied), LIBRARY)
return None@}

Values are drawn of the parameter's type but often outside its range, so
that the session also tries what the model must refuse.

@d Draw a random value for a parameter
@{def random_value(draw, parameter):
    """A value for parameter, often outside its range: the model must refuse those."""
    if parameter.type == "bool":
        return draw(st.booleans())
    if parameter.type == "enum":
        return draw(st.sampled_from(parameter.options + ("nonsense",)))
    if parameter.type == "file":
        return draw(st.sampled_from(("", "look.cube", "two\nlines", 3)))
    if parameter.type == "int":
        return draw(st.integers(-2, 12))
    number = st.floats(-3.0, 3.0, allow_nan=False)
    return (draw(number) if parameter.size == 1
            else draw(st.lists(number, min_size=parameter.size,
                               max_size=parameter.size)))@}

The session itself runs a hundred steps, checks the rules after each, and
then undoes and redoes all of it.

@d Test that a random session keeps the rules and undoes to the very file
@{@@settings(max_examples=100, deadline=None, suppress_health_check=list(HealthCheck))
@@given(st.data())
def test_a_random_session_keeps_the_rules_and_undoes_to_the_very_file(data):
    document = Document.open(DEMO, LIBRARY)
    start = text(document)
    for _ in range(100):
        command = random_command(document, data.draw)
        if command in ("undo", "redo"):
            getattr(document, command)()
        elif command is not None:
            before = text(document)
            try:
                document.do(command)
            except (GraphError, SceneError):
                assert text(document) == before, (
                    "a refused command changed the project")

        assert_rules_kept(document.project)
    end, steps = text(document), 0
    while document.undo():
        steps += 1
    assert text(document) == start
    for _ in range(steps):
        document.redo()
    assert text(document) == end@}

The rules are checked from the outside, by reading the graph: every
connection joins an output to a port of its type, a port that takes one
connection has at most one, there is at most one output node, and the
connections can be ordered so that every node comes after the nodes that
feed it (Kahn's algorithm), which is possible exactly when there is no
cycle.

@d Check that every graph of a project keeps the rules
@{def assert_rules_kept(project):
    for scene in project.scenes:
        graph = scene.graph
        nodes = {node.id: node for node in graph.nodes}
        assert sum(node.definition.output is None for node in nodes.values()) <= 1
        filled = collections.Counter((c.target, c.input) for c in graph.connections)
        waiting, feeds = dict.fromkeys(nodes, 0), collections.defaultdict(list)
        for c in graph.connections:
            port = nodes[c.target].definition.input(c.input)
            assert nodes[c.source].definition.output == port.type
            assert port.many or filled[c.target, c.input] == 1
            waiting[c.target] += 1
            feeds[c.source].append(c.target)
        ready = [node_id for node_id, count in waiting.items() if count == 0]
        while ready:
            for target in feeds[ready.pop()]:
                waiting[target] -= 1
                if waiting[target] == 0:
                    ready.append(target)
        assert not any(waiting.values()), f"{scene.name}: the graph has a cycle"@}

Saving is tested the hard way: a process that saves the demo over and over,
alternating between two versions of it, is killed with \texttt{SIGKILL} at
a random moment, fifty times.  Each time the file must be one of the two
versions, whole.  The same kind of killed process shows that a recovery
file brings the edits back.

@d Test saving and recovery under SIGKILL
@{@<Start a child process that edits the demo@>


@<Test that a save killed at any moment leaves a whole file@>


@<Test that the edits of a killed editor come back@>


@<Test that autosaves and failed saves leave the document as it was@>@}

The two versions of the demo that the saving process alternates between are
made in the test's own process; a child process says ``ready'' once it has
opened its document, so that it is not killed before it has started.

@d Start a child process that edits the demo
@{def versions(radii):
    found = []
    for radius in radii:
        document = Document.open(DEMO, LIBRARY)
        document.do(commands.SetValue(document.scene, "dome", "radius", radius))
        found.append(json.dumps(project_document(document.project), indent=2) + "\n")
    return found


def start(script, *arguments):
    environment = dict(os.environ, PYTHONPATH=str(DEMO.parents[2]))
    child = subprocess.Popen([sys.executable, "-c", script, *map(str, arguments)],
                             stdout=subprocess.PIPE, text=True, env=environment)
    assert child.stdout.readline().strip() == "ready"
    return child@}

The saving process alternates between the two versions as fast as it can,
and is killed fifty times at a random moment of its work.

@d Test that a save killed at any moment leaves a whole file
@{SAVER = textwrap.dedent("""
    import sys
    from qde.app import Document, commands
    document = Document.open(sys.argv[1])
    print("ready", flush=True)
    radius = 0.5
    while True:
        radius = 1.25 - radius
        document.do(commands.SetValue(document.scene, "dome", "radius", radius))
        document.save(sys.argv[2])
""")


def test_a_save_killed_at_any_moment_leaves_the_old_or_the_new_file(tmp_path):
    target = tmp_path / "work.json"
    old, new = versions([0.5, 0.75])
    target.write_text(old)
    generator = __import__("random").Random(9)
    for _ in range(50):
        child = start(SAVER, DEMO, target)
        time.sleep(generator.uniform(0.0, 0.05))
        child.send_signal(signal.SIGKILL)
        child.wait()
        assert target.read_text() in (old, new)@}

The editor that is killed has made one edit and written its recovery file;
the restored document has the edit, is modified, and belongs to the demo's
file.

@d Test that the edits of a killed editor come back
@{RECOVERING = textwrap.dedent("""
    import sys, time
    from qde.app import Document, Recovery, commands
    document = Document.open(sys.argv[1])
    document.do(commands.SetValue(document.scene, "dome", "radius", 0.75))
    Recovery(sys.argv[2]).autosave(document)
    print("ready", flush=True)
    time.sleep(60)
""")


def test_the_edits_of_a_killed_editor_come_back_from_its_recovery_file(tmp_path):
    child = start(RECOVERING, DEMO, tmp_path)
    child.send_signal(signal.SIGKILL)
    child.wait()
    orphans = Recovery(tmp_path).orphans()
    assert len(orphans) == 1
    restored = Recovery.restore(orphans[0], LIBRARY)
    assert restored.modified and restored.path == DEMO
    assert text(restored) + "\n" == versions([0.75])[0]@}

An autosave writes only when something changed since the last one, and a
saved document needs no recovery file; a save that fails says why and
leaves the document modified.  The projects that QDE ships are laid out
by hand for the reader (chapter~\ref{chap:demo}) and may leave positions
to their defaults, so their bytes are not the saver's; what must hold is
that a shipped project, saved, describes the same project, and is a file
that opens and saves as itself, byte for byte.

@d Test that autosaves and failed saves leave the document as it was
@{def test_an_autosave_writes_only_what_changed_and_a_saved_document_needs_none(
        tmp_path):
    document = Document.open(DEMO, LIBRARY)
    recovery = Recovery(tmp_path)
    assert not recovery.autosave(document)
    document.do(commands.SetValue(document.scene, "dome", "radius", 0.75))
    assert recovery.autosave(document) and not recovery.autosave(document)
    assert recovery.orphans() == [], "the file of a running editor is no orphan"
    document.save(tmp_path / "saved.json")
    assert not recovery.autosave(document) and not recovery.path.exists()


def test_a_failed_save_says_why_and_keeps_the_document_modified(tmp_path):
    document = Document.open(DEMO, LIBRARY)
    document.do(commands.SetValue(document.scene, "dome", "radius", 0.75))
    with pytest.raises(ProjectError, match="cannot be written"):
        document.save(tmp_path / "no such folder" / "work.json")
    assert document.modified and document.path == DEMO


@@pytest.mark.parametrize("bundled", sorted(DEMO.parent.glob("*.json")),
                         ids=lambda path: path.name)
def test_every_bundled_project_saves_to_a_file_that_saves_as_itself(bundled, tmp_path):
    first, second = tmp_path / "first.json", tmp_path / "second.json"
    Document.open(bundled, LIBRARY).save(first)
    Document.open(first, LIBRARY).save(second)
    assert second.read_bytes() == first.read_bytes()
    assert text(Document.open(first, LIBRARY)) == text(Document.open(bundled, LIBRARY))@}
