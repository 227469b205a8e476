\chapter{The editor}
\label{chap:editor}

The editor is the face of QDE that a user sees first, and where scenes are
built.  Its window follows the mock-up of the 2017 design: five panels, the
\emph{scene graph} (1), the \emph{node graph} (2), the \emph{parameter
view} (3), the \emph{render view} (4) and the \emph{time line} (5).  Each is
a dock that the user can move, float, close and bring back, and the window
remembers where the user put them.  The picture below is the real window,
taken by \texttt{make pdf} under a virtual X server, with the demo project
open.

\begin{center}
\includegraphics[width=\textwidth]{editor.png}\\
\small The editor with the demo project: scene graph (left), node graph
(centre), render view and parameters (right), time line, dope sheet and
curves (bottom).
\end{center}

The window itself holds little: it puts the panels in their places, gives
them the open document of the application layer
(chapter~\ref{chap:application}), and offers what every desktop program
offers: menus with the usual shortcuts, files opened and saved safely, a
title that says whether there is unsaved work, and an autosave that brings
the work back after a crash.  Each panel is a chapter of its own: the scene
tree and the parameter view (chapter~\ref{chap:panels}), the node graph
(chapter~\ref{chap:graph-view}), the render view
(chapter~\ref{chap:render-view}), and the time line, which the animation
editor (chapter~\ref{chap:animation-editor}) accompanies with two more
docks, the dope sheet and the curve view.

\section{Qt behind one door}
\label{sec:qt-door}

Every module of the user interface imports Qt from \texttt{qde.editor.qt}
and from nowhere else, so that a move from PyQt5 to PyQt6 touches this one
file.  Two things make that promise hold.  The modules use Qt's enumerations
by their full, scoped names (\texttt{Qt.Key.Key\_Tab} rather than
\texttt{Qt.Key\_Tab}), which PyQt5 accepts and PyQt6 requires; and the few
classes that Qt~6 moved to another module (\texttt{QAction},
\texttt{QShortcut}, \texttt{QOpenGLWidget}) are taken from here by name.
A test of the architecture chapter checks that no other module imports
\texttt{PyQt5}.

@o qde/editor/qt.py
@{# Tangled from chapters/editor.w: edit the chapter, not this file.
"""The one door through which QDE's user interface imports Qt (PyQt5 today)."""

from PyQt5 import QtCore, QtGui, QtTest, QtWidgets
from PyQt5.QtCore import Qt
from PyQt5.QtCore import pyqtSignal as Signal
from PyQt5.QtWidgets import QAction, QActionGroup, QOpenGLWidget, QShortcut

QT_BINDING = "PyQt5"


@<Ask Qt for OpenGL 3.3 core contexts@>


__all__ = ["QAction", "QActionGroup", "QOpenGLWidget", "QShortcut", "QT_BINDING",
           "Qt", "QtCore", "QtGui", "QtTest", "QtWidgets", "Signal",
           "use_gl33_core"]@}

The renderer's shaders are GLSL 3.30, so every GL context the editor opens
must be an OpenGL 3.3 core-profile one.  Qt takes the format of a widget's
context from the application's default format, which must be set before
the first widget is made.

@d Ask Qt for OpenGL 3.3 core contexts
@{def use_gl33_core():
    """Make OpenGL 3.3 core the format of every GL context Qt opens from now on."""
    form = QtGui.QSurfaceFormat()
    form.setVersion(3, 3)
    form.setProfile(QtGui.QSurfaceFormat.OpenGLContextProfile.CoreProfile)
    QtGui.QSurfaceFormat.setDefaultFormat(form)@| use_gl33_core QT_BINDING @}

\section{Keys that a panel claims}
\label{sec:claimed-keys}

Several panels have keys of their own that the window's menus have too:
Del deletes nodes in the node graph, a clip in the time line and keys in
the dope sheet; Ctrl+C copies whatever the panel shows.  Qt asks a widget
whether it wants a key before it tries the window's shortcuts, with the
event \texttt{ShortcutOverride}; a panel that accepts it gets the key.
Every such panel says which action a key press means in one method,
\texttt{\_key\_action}, which returns the action to run or \texttt{None},
and takes the rest from this small base class: it claims exactly the keys
it has an action for, and runs the action when the key arrives.

@o qde/editor/keys.py
@{# Tangled from chapters/editor.w: edit the chapter, not this file.
"""Keys that a panel claims ahead of the window's shortcuts."""

from qde.editor.qt import QtCore


class ClaimedKeys:
    """A widget base whose keys, given by _key_action(event) -> callable or None,
    win over the window's shortcuts while it has the keyboard."""

    def _key_action(self, event):
        return None

    def event(self, event):
        if event.type() == QtCore.QEvent.Type.ShortcutOverride and self._key_action(event):
            event.accept()
            return True
        return super().event(event)

    def keyPressEvent(self, event):
        action = self._key_action(event)
        if action is None:
            super().keyPressEvent(event)
        else:
            action()@| ClaimedKeys @}

\section{What a panel follows and what it says}
\label{sec:panel-following}

A panel watches the signals of its document: the selection, the graph,
the time line, the playhead.  It connects its observers when it is made
and must disconnect them when Qt destroys it, or a signal of the document
would call into a dead widget.  \texttt{follow} does both for a list of
(signal, observer) pairs and returns the list, so that a panel whose graph
changes can replace a pair in it.  A panel that reports refusals in the
status bar emits a message only when it differs from the last, so that a
drag refused at every step says so once.

@o qde/editor/following.py
@{# Tangled from chapters/editor.w: edit the chapter, not this file.
"""The signals a panel follows for its life, and the messages it says once."""


def follow(widget, followed):
    """Connect every (signal, observer) pair of the list followed, and disconnect
    the pairs it holds then when widget is destroyed; returns followed."""
    for signal, observer in followed:
        signal.connect(observer)
    widget.destroyed.connect(lambda *_: [signal.disconnect(observer)
                                         for signal, observer in followed])
    return followed


class SaysOnce:
    """A widget base with a signal status_message and a str _message: _say emits a
    message only when it differs from the last one."""

    def _say(self, message):
        if message != self._message:
            self._message = message
            self.status_message.emit(message)@| follow SaysOnce @}

\section{The main window}
\label{sec:main-window}

The main window is made once per run of the editor; the documents come and
go in it.  When the user opens a file, the panels that show a document (the
scene tree, the node graph and the parameter view) are made anew for the new
document, while the render view, which owns a GL context and its compiled
programs, stays and is told which scene to show.  The window keeps the
places of its panels, its size and the recently opened files in
\texttt{QSettings}, and it writes recovery files through a
\texttt{Recovery} of the application layer; both are given to it, so that
a test can give it its own.

@o qde/editor/window.py
@{# Tangled from chapters/editor.w: edit the chapter, not this file.
"""The editor's main window: five dockable panels around one open document."""

@<Import for the main window module@>

AUTOSAVE_SECONDS = 30
RECENT_FILES = 8


class MainWindow(QtWidgets.QMainWindow):
    """The editor: scene tree, node graph, parameters, render view, time line,
    dope sheet and curves."""

    def __init__(self, settings, recovery, document=None):
        super().__init__()
        self.settings, self.recovery = settings, recovery
        self.document = None
        self.setDockNestingEnabled(True)
        @<Make the render view, which outlives documents, and the docks@>
        @<Make the menus and their actions@>
        @<Make the status bar@>
        @<Save a recovery file every thirty seconds of changes@>
        self.set_document(document or Document.new())
        self._default_state = self.saveState()
        @<Restore the layout of the last session@>

    @<Show a document in the panels@>

    @<Join the panels of the animation editor in the window@>

    @<Make an action of a menu@>

    @<Keep the title and the Edit menu up to date@>

    @<Open, save and export files@>

    @<Ask the user, in one replaceable place@>

    @<Offer to restore the work of a crashed editor@>

    @<Remember the layout and the recent files@>

    @<Show the About box with the versions in use@>

    @<Save a picture of the window@>

    @<Make a window that leaves nothing behind@>
@| MainWindow AUTOSAVE_SECONDS RECENT_FILES @}

\subsection{The panels}

Each panel lives in a \texttt{QDockWidget} with an object name, by which
\texttt{saveState} remembers its place.  The default layout puts the scene
tree on the left, the node graph in the middle, the render view and the
parameters on the right, one above the other, and the time line along the
bottom, above the dope sheet and the curves, side by side.  The window has no central widget: every panel is a dock, so
every panel can move.

@d Make the render view, which outlives documents, and the docks
@{self.setCentralWidget(None)
self.docks = {}
self.render_view = RenderView()
self.scene_tree = self.graph_view = self.parameters = None
self.timeline = self.dope_sheet = self.curve_view = None
side = Qt.DockWidgetArea
for key, title, area in (("scenes", "Scene Graph", side.LeftDockWidgetArea),
                         ("graph", "Node Graph", side.LeftDockWidgetArea),
                         ("render", "Render View", side.RightDockWidgetArea),
                         ("parameters", "Parameters", side.RightDockWidgetArea),
                         ("timeline", "Time Line", side.BottomDockWidgetArea),
                         ("dope", "Dope Sheet", side.BottomDockWidgetArea),
                         ("curves", "Curves", side.BottomDockWidgetArea)):
    dock = self.docks[key] = QtWidgets.QDockWidget(title, self)
    dock.setObjectName(f"{key}-dock")
    self.addDockWidget(area, dock)
@<Place the docks of the default layout@>
self.render_view.frame_drawn.connect(self._show_frame_rate)
self.render_view.compile_failed.connect(self._show_compile_error)
self.render_view.compile_succeeded.connect(self._clear_compile_errors)
self.render_view.warned.connect(self._show_warnings)@}

@d Place the docks of the default layout
@{docks, across, down = self.docks, Qt.Orientation.Horizontal, Qt.Orientation.Vertical
self.splitDockWidget(docks["scenes"], docks["graph"], across)
self.splitDockWidget(docks["render"], docks["parameters"], down)
self.splitDockWidget(docks["timeline"], docks["dope"], down)
self.splitDockWidget(docks["dope"], docks["curves"], across)
docks["render"].setWidget(self.render_view)
self.render_view.setMinimumSize(320, 180)
self.resize(1500, 980)
self.resizeDocks([docks["scenes"], docks["graph"], docks["render"]],
                 [220, 700, 580], across)
self.resizeDocks([docks["render"], docks["parameters"]], [380, 300], down)
self.resizeDocks([docks["dope"], docks["curves"]], [750, 750], across)
self.resizeDocks([docks["timeline"], docks["dope"]], [110, 200], down)@}

A new document gets new panels.  The window connects what the panels say
to the status bar, the render view's compile errors to the node graph, and
the document's changes to the title, the Edit menu and the render view.
The render view follows the scene being edited, at the scene time of the
playhead (section~\ref{sec:scene-time}), and the panels of the animation
editor are joined as section~\ref{sec:animation-window} says.

@d Show a document in the panels
@{def set_document(self, document):
    """Show document in every panel; the one shown before is dropped."""
    self.document = document
    self.scene_tree = SceneTree(document)
    self.graph_view = GraphView(document)
    self.parameters = KeyedParameterView(document)
    self.timeline = TimelinePanel(document)
    self.dope_sheet, self.curve_view = DopeSheet(document), CurveView(document)
    for key, panel in (("scenes", self.scene_tree), ("graph", self.graph_view),
                       ("parameters", self.parameters), ("timeline", self.timeline),
                       ("dope", self.dope_sheet), ("curves", self.curve_view)):
        old = self.docks[key].widget()
        self.docks[key].setWidget(panel)
        if old is not None:
            old.deleteLater()
        panel.status_message.connect(self.say)
    self._join_animation_panels()
    document.state_changed.connect(self._show_state)
    document.scene_changed.connect(self.render_view.show_scene)
    document.selection_changed.connect(self._edit_selection)
    for changed in (document.scene_changed, document.time_changed,
                    document.project.timeline.changed):
        changed.connect(self._show_time)
    self.render_view.show_scene(document.scene)
    self._edit_selection()
    self._show_time()
    self._show_state()

def _edit_selection(self):
    self.render_view.set_editing(self.document.selection)

def say(self, message, seconds=8):
    """Show message in the status bar for seconds (0: until the next message)."""
    self.statusBar().showMessage(message, 1000 * seconds)@| set_document @}

The status bar says what is happening: messages of the panels on the left,
and on the right the frame rate the render view really reaches and the
resolution of what it shows, marked as a preview while it refines.  A node
whose shader part fails to compile is marked in the node graph, and the
message stays in the status bar; the render view keeps the last good
picture (chapter~\ref{chap:render-view}).  A node that warns, such as a
repetition whose shape reaches too far for it (section~\ref{sec:bounds}),
is marked the same way with its sentence, and the first warning stays in
the status bar until the next message.

@d Make the status bar
@{self.frame_rate = QtWidgets.QLabel("")
self.statusBar().addPermanentWidget(self.frame_rate)@}

@d Report frames and compile errors in the status bar and the node graph
@{def _show_frame_rate(self, fps, width, height, preview):
    state = "preview" if preview else "refined"
    self.frame_rate.setText(f"{fps:.1f} fps · {width}×{height} {state}")

def _show_compile_error(self, node_id, message):
    if node_id:
        self.graph_view.mark_error(node_id, message)
    first = message.splitlines()[0] if message else ""
    self.say(f"Compile error: {first}", seconds=0)

def _clear_compile_errors(self):
    self.graph_view.clear_errors()

def _show_warnings(self, warnings):
    self.graph_view.clear_errors()
    for node_id, sentence in warnings:
        self.graph_view.mark_error(node_id, sentence)
    if warnings:
        self.say(f"Warning: {warnings[0][1]}", seconds=0)@}

\subsection{Menus and shortcuts}

The menus are the four of every desktop program, with Qt's standard key
sequences, so that the shortcuts are those the user's platform expects,
and a fifth, Playback, which the time line of each document fills with
its transport (section~\ref{sec:animation-window}).
Redo answers to all three sequences that users bring along:
Ctrl+Shift+Z, Ctrl+Y and the platform's own, each once (a key sequence
given twice to one action would be ambiguous, and Qt would run neither).  The Edit menu's node
commands act on the node graph; where another panel has the keyboard and
the key means something there (Del in the scene tree, Ctrl+C in a text
field), that panel claims the key first, by Qt's shortcut-override rule.
An action is made by one small function, which keeps the table of menus
readable.

@d Make the menus and their actions
@{keys = QtGui.QKeySequence.StandardKey
menu = self.menuBar().addMenu("&File")
self._action(menu, "&New", self.new_document, keys.New)
self._action(menu, "&Open…", self.open_dialog, keys.Open)
self.recent_menu = menu.addMenu("Open &Recent")
self._action(menu, "&Save", self.save, keys.Save)
self._action(menu, "Save &As…", self.save_as, keys.SaveAs)
self._action(menu, "&Export Image…", self.export_dialog, "Ctrl+E")
self._action(menu, "Export S&hadertoy…", self.export_shadertoy_dialog)
menu.addSeparator()
self._action(menu, "&Quit", self.close, keys.Quit)
menu = self.menuBar().addMenu("&Edit")
self.undo_action = self._action(menu, "&Undo", lambda: self.document.undo(),
                                keys.Undo)
self.redo_action = self._action(menu, "&Redo", lambda: self.document.redo(),
                                keys.Redo, "Ctrl+Shift+Z", "Ctrl+Y")
menu.addSeparator()
for text, method, key in (("Cu&t", "cut", keys.Cut), ("&Copy", "copy", keys.Copy),
                          ("&Paste", "paste", keys.Paste),
                          ("&Delete", "delete_selection", keys.Delete),
                          ("D&uplicate", "duplicate", "Ctrl+D"),
                          ("Select &All", "select_all", keys.SelectAll)):
    self._action(menu, text, functools.partial(self._on_graph, method), key)
@<Make the View and Help menus@>@}

@d Make the View and Help menus
@{menu = self.menuBar().addMenu("&View")
for dock in self.docks.values():
    menu.addAction(dock.toggleViewAction())
self._action(menu, "Reset &Layout", self.reset_layout)
menu.addSeparator()
kinds = menu.addMenu("&Debug View")
group = QActionGroup(self)
for kind in VIEW_KINDS:
    action = self._action(kinds, kind.capitalize(),
                          functools.partial(self.render_view.set_view_kind, kind))
    action.setCheckable(True)
    action.setChecked(kind == "shaded")
    group.addAction(action)
self._action(menu, "Set Scene &Camera from View", self.set_camera_from_view)
self._action(menu, "Reset View Camera", self.render_view.reset_camera)
self.playback_menu = self.menuBar().addMenu("&Playback")
self._action(self.menuBar().addMenu("&Help"), "&About QDE", self.about)@}

@d Make an action of a menu
@{def _action(self, menu, text, slot, *keys):
    """Add an action called text to menu, calling slot, with the shortcuts keys."""
    action = menu.addAction(text)
    action.triggered.connect(lambda checked=False: slot())
    sequences = {QtGui.QKeySequence(key).toString(): QtGui.QKeySequence(key)
                 for key in keys}
    action.setShortcuts(list(sequences.values()))
    return action


def _on_graph(self, method):
    getattr(self.graph_view, method)()@}

The window title names the file and carries Qt's modified mark, an
asterisk while there is unsaved work.  The Undo and Redo entries name the
command they would undo or redo, and are greyed out when there is none.

@d Keep the title and the Edit menu up to date
@{def _show_state(self):
    document = self.document
    self.setWindowTitle(f"{document.name}[*] — QDE")
    self.setWindowModified(document.modified)
    history = document.history
    for action, verb, text in ((self.undo_action, "Undo", history.undo_text),
                               (self.redo_action, "Redo", history.redo_text)):
        action.setText(f"&{verb} {text}".rstrip())
        action.setEnabled(bool(text))


@<Report frames and compile errors in the status bar and the node graph@>@}

\subsection{Files}

Every way of leaving the present document, a new one, another file, the
end of the editor, first asks what to do with unsaved work: save it,
discard it, or stay.  A file that cannot be opened is reported with the
loader's message, which names the file and the field
(chapter~\ref{chap:scenes}), and the editor goes on with the document it
had.  A save that fails says why and leaves the old file as it was (the
project file is written atomically); the document stays modified.

@d Open, save and export files
@{def new_document(self):
    """Start a new document, after asking about unsaved work."""
    if self.may_leave_document():
        self.set_document(Document.new())

def open_dialog(self):
    path = self.ask_path("Open Project", save=False)
    if path:
        self.open_file(path)

def open_file(self, path):
    """Open the project file at path; a bad one is reported and nothing changes."""
    if not self.may_leave_document():
        return False
    try:
        document = Document.open(path)
    except ProjectError as error:
        self.tell("Cannot open the project", str(error))
        self._forget_recent(path)
        return False
    self.set_document(document)
    self._remember_recent(path)
    return True

@<Save the document, under its own name or another@>

@<Export the scene as a picture@>

@<Export the scene as a Shadertoy shader@>@| open_file @}

@d Save the document, under its own name or another
@{def save(self):
    """Save to the document's file (asking for one if it has none); True when
    saved."""
    if self.document.path is None:
        return self.save_as()
    return self._save_to(self.document.path)

def save_as(self):
    path = self.ask_path("Save Project As", save=True)
    return bool(path) and self._save_to(path)

def _save_to(self, path):
    try:
        self.document.save(path)
    except ProjectError as error:
        self.tell("Cannot save the project", str(error))
        return False
    self.recovery.discard()
    self._remember_recent(path)
    self.say(f"Saved {path}")
    return True

def may_leave_document(self):
    """True when the present document may be left: saved, discarded or unchanged."""
    if not self.document.modified:
        return True
    answer = self.ask_save_changes()
    return answer == "discard" or (answer == "save" and self.save())@| save_as @}

An exported picture is the scene through its own camera, not the editor's
view camera, rendered in full at the size the user asks for, with the
parameters compiled in as constants (section~\ref{sec:constant-parameters}),
as the command line renders it.  It is drawn in the render view's GL
context and written atomically, like every file QDE writes.

@d Export the scene as a picture
@{def export_dialog(self):
    path = self.ask_path("Export Image", save=True, kind="PNG images (*.png)")
    size = path and self.ask_size()
    if size:
        self.export_image(path, *size)

def export_image(self, path, width, height):
    """Render the current scene through its camera at width x height into a PNG."""
    self.render_view.makeCurrent()
    renderer = Renderer(constant_parameters=True)
    try:
        renderer.set_scene(compile_scene(self.document.scene))
        frame = renderer.render(width, height)
    except (ShaderError, ValueError) as error:
        self.tell("Cannot export the image", str(error))
        return False
    finally:
        renderer.delete()
        self.render_view.doneCurrent()
    try:
        frame.save_png(path)
    except OSError as error:
        self.tell("Cannot export the image", f"{path}: {error.strerror or error}")
        return False
    self.say(f"Exported {path} ({width}×{height})")
    return True@| export_image @}

The scene can also leave QDE as a Shadertoy shader
(chapter~\ref{chap:shadertoy}); it is the current scene, and the shader's
\texttt{iTime} starts at the scene time of the playhead.

@d Export the scene as a Shadertoy shader
@{def export_shadertoy_dialog(self):
    path = self.ask_path("Export Shadertoy", save=True, kind="GLSL shaders (*.glsl)")
    if path:
        self.export_shadertoy(path)

def export_shadertoy(self, path):
    """Write the current scene as a Shadertoy shader that starts at the playhead."""
    document = self.document
    name = document.path.name if document.path else "(unsaved)"
    try:
        text = shadertoy_shader(document.scene, name, start=time_in_scene(document))
        write_file(path, text)
    except (OSError, ValueError) as error:
        self.tell("Cannot export the shader", str(error))
        return False
    self.say(f"Exported {path} for Shadertoy")
    return True@| export_shadertoy @}

\subsection{Questions to the user}

The window asks the user four kinds of question: a file name, a size, what
to do with unsaved changes and whether to restore a crashed session; and
it tells of errors.  Each goes through one method, so that the tests, which
drive the window as a user would, can answer a question without a modal
dialog blocking the test.

@d Ask the user, in one replaceable place
@{def ask_path(self, title, save, kind="QDE projects (*.json)"):
    """A file name chosen by the user, or '' when cancelled."""
    ask = (QtWidgets.QFileDialog.getSaveFileName if save
           else QtWidgets.QFileDialog.getOpenFileName)
    return ask(self, title, str(self.document.path or Path.cwd()), kind)[0]

def ask_size(self):
    """(width, height) for an exported image, or None when cancelled."""
    text, ok = QtWidgets.QInputDialog.getText(self, "Export Image",
                                              "Size (width×height):", text="1280x720")
    width, _, height = text.lower().replace("×", "x").partition("x")
    if ok and width.isdigit() and height.isdigit() and int(width) * int(height) > 0:
        return int(width), int(height)
    if ok:
        self.tell("Cannot export the image",
                  f"expected a size such as 1280x720, got {text!r}")
    return None

def ask_save_changes(self):
    """'save', 'discard' or 'cancel' for the unsaved changes of the document."""
    buttons = QtWidgets.QMessageBox.StandardButton
    answer = QtWidgets.QMessageBox.question(
        self, "Unsaved changes",
        f"{self.document.name} has unsaved changes. Save them?",
        buttons.Save | buttons.Discard | buttons.Cancel, buttons.Save)
    return {buttons.Save: "save", buttons.Discard: "discard"}.get(answer, "cancel")

def ask_restore(self, path):
    """True when the user wants the work in the recovery file at path back."""
    buttons = QtWidgets.QMessageBox.StandardButton
    return QtWidgets.QMessageBox.question(
        self, "Restore unsaved work",
        "QDE did not exit cleanly last time. Restore the unsaved work it kept?",
        buttons.Yes | buttons.No, buttons.Yes) == buttons.Yes

def tell(self, title, message):
    """Show an error message; it is also left in the status bar."""
    self.say(message)
    QtWidgets.QMessageBox.warning(self, title, message)@| ask_save_changes @}

\subsection{Autosave and recovery}

Every thirty seconds the window hands the document to its
\texttt{Recovery} (section~\ref{sec:recovery}), which writes a recovery
file only if something changed since the last one and removes it once the
work is saved.  A failed autosave is said in the status bar and does not
interrupt the user.  When the editor starts, it looks for the recovery
files of editors that did not exit cleanly and offers the newest; whatever
the user answers, the files are then removed, so that the question comes
once.

@d Save a recovery file every thirty seconds of changes
@{self.autosave_timer = QtCore.QTimer(self)
self.autosave_timer.setInterval(AUTOSAVE_SECONDS * 1000)
self.autosave_timer.timeout.connect(self.autosave)
self.autosave_timer.start()@}

@d Offer to restore the work of a crashed editor
@{def autosave(self):
    """Write the recovery file if the document changed since the last autosave."""
    try:
        self.recovery.autosave(self.document)
    except ProjectError as error:
        self.say(f"Autosave failed: {error}")

def offer_recovery(self):
    """Offer the work that a crashed editor left; True when it was restored."""
    orphans = self.recovery.orphans()
    restored = False
    if orphans and self.ask_restore(orphans[0]):
        try:
            self.set_document(Recovery.restore(orphans[0]))
            restored = True
        except ProjectError as error:
            self.tell("Cannot restore the work", str(error))
    for orphan in orphans:
        orphan.unlink(missing_ok=True)
    return restored@| offer_recovery @}

\subsection{Layout, recent files and closing}

The layout of the docks and the size of the window are saved when the
window closes and restored when it opens; View, Reset Layout goes back to
the layout of the code.  The recent files are a list in the settings, newest
first, and the Open Recent menu is made from it each time it changes.  A
file that cannot be opened any more leaves the list.

@d Restore the layout of the last session
@{self.restoreGeometry(self.settings.value("geometry", QtCore.QByteArray()))
self.restoreState(self.settings.value("state", QtCore.QByteArray()))
self._show_recent()@}

@d Remember the layout and the recent files
@{def reset_layout(self):
    self.restoreState(self._default_state)
    for dock in self.docks.values():
        dock.show()

def closeEvent(self, event):
    """Close after asking about unsaved work; keep the layout, drop the recovery
    file."""
    if not self.may_leave_document():
        event.ignore()
        return
    self.settings.setValue("geometry", self.saveGeometry())
    self.settings.setValue("state", self.saveState())
    self.settings.sync()
    self.recovery.discard()
    event.accept()

def recent_files(self):
    """The recently opened project files, newest first."""
    return [str(path) for path in self.settings.value("recent", [], list)]

def _remember_recent(self, path):
    path = str(Path(path).resolve())
    paths = [path] + [p for p in self.recent_files() if p != path]
    self.settings.setValue("recent", paths[:RECENT_FILES])
    self._show_recent()

def _forget_recent(self, path):
    path = str(Path(path).resolve())
    self.settings.setValue("recent", [p for p in self.recent_files() if p != path])
    self._show_recent()

def _show_recent(self):
    self.recent_menu.clear()
    for path in self.recent_files():
        action = self.recent_menu.addAction(path)
        action.triggered.connect(functools.partial(self.open_file, path))
    self.recent_menu.setEnabled(
        bool(self.recent_files()))@| recent_files @}

\subsection{The camera and the About box}

The render view's camera is the editor's, for looking around; it changes
nothing in the project.  ``Set Scene Camera from View'' makes it the
scene's camera, as one undoable command of the application layer
(section~\ref{sec:graph-commands}).

@d Show the About box with the versions in use
@{def set_camera_from_view(self):
    """Make the render view's camera the scene's camera (undoable)."""
    try:
        self.document.do(commands.set_camera(self.document.scene,
                                             self.render_view.view_camera(),
                                             self.document.project.library))
    except GraphError as error:
        self.say(str(error))

def about(self):
    QtWidgets.QMessageBox.about(self, "About QDE", self.versions())

def versions(self):
    """QDE's version and those of Qt, PyQt, PyOpenGL and the GL driver in use."""
    return (f"QDE {qde.__version__}: signed distance scenes, compiled to GLSL "
            f"and rendered by sphere tracing.\n\n"
            f"Qt {QtCore.QT_VERSION_STR}, {QT_BINDING} {QtCore.PYQT_VERSION_STR}, "
            f"PyOpenGL {OpenGL.__version__}\n"
            f"OpenGL: {self.gl_renderer()} ({self._gl_string(GL.GL_VERSION)})")

def gl_renderer(self):
    """The name of the GL driver that draws the render view."""
    return self._gl_string(GL.GL_RENDERER)

def _gl_string(self, name):
    self.render_view.makeCurrent()
    try:
        return (GL.glGetString(name) or b"(no GL context yet)").decode()
    finally:
        self.render_view.doneCurrent()@| gl_renderer @}

\section{Starting the editor}
\label{sec:editor-start}

\begin{verbatim}
python -m qde.editor [PROJECT.json] [--screenshot PNG]
\end{verbatim}

starts the editor, on the project if one is named and on a new document
otherwise, and then offers to restore the work of a crashed editor.  A
project that cannot be opened is reported in a message box, and the editor
starts with a new document.

With \texttt{--screenshot} the editor opens the project, waits until the
render view has refined its picture, writes a picture of the whole window
and exits.  This is how \texttt{make pdf} takes the picture at the start of
this chapter, and how \texttt{make run} shows the editor on a machine with
no display: there, the editor starts a virtual X server of its own, Xvfb,
for as long as it runs.  Without \texttt{--screenshot} and without a
display it says so in one line and exits with status~1.  The screenshot
run asks nothing: it uses settings of its own, so that it neither reads nor
changes the user's layout, and a project it cannot open ends it with the one
line and status~1.

@o qde/editor/__main__.py
@{# Tangled from chapters/editor.w: edit the chapter, not this file.
"""python -m qde.editor [PROJECT.json] [--screenshot PNG]: start QDE's editor."""

@<Import for the editor command@>


@<Parse the editor command's arguments@>


def main(argv=None):
    """Start the editor; with --screenshot, write a picture of the window and exit."""
    arguments = _parser().parse_args(argv)
    if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        if arguments.screenshot is None:
            print("qde.editor: no display "
                  "(neither DISPLAY nor WAYLAND_DISPLAY is set)", file=sys.stderr)
            return 1
        server = VirtualDisplay()
    else:
        server = None
    try:
        return _run(arguments)
    finally:
        if server is not None:
            server.stop()


@<Run the editor's window until it closes or has taken its picture@>


if __name__ == "__main__":
    sys.exit(main())@}

@d Parse the editor command's arguments
@{def _parser():
    parser = argparse.ArgumentParser(prog="python -m qde.editor",
                                     description=main.__doc__)
    parser.add_argument("project", type=Path, nargs="?", help="a project file (JSON)")
    parser.add_argument("--screenshot", type=Path, metavar="PNG",
                        help="write a picture of the window to PNG once the view is "
                             "refined, then exit")
    return parser@}

@d Run the editor's window until it closes or has taken its picture
@{def _run(arguments):
    use_gl33_core()
    application = QtWidgets.QApplication(sys.argv[:1])
    application.setApplicationName("QDE")
    application.setOrganizationName("QDE")
    if arguments.screenshot is not None:
        window = MainWindow.on_its_own()
        window.tell = lambda title, message: print(f"qde.editor: {message}",
                                                   file=sys.stderr)
    else:
        data = QtCore.QStandardPaths.StandardLocation.AppDataLocation
        window = MainWindow(QtCore.QSettings(), Recovery(
            Path(QtCore.QStandardPaths.writableLocation(data)) / "recovery"))
    window.show()
    opened = arguments.project is None or window.open_file(arguments.project)
    if arguments.screenshot is not None:
        return _take_screenshot(window, arguments.screenshot) if opened else 1
    window.offer_recovery()
    return application.exec()


def _take_screenshot(window, path):
    try:
        window.save_picture(path)
    except FileWriteError as error:
        print(f"qde.editor: {error}", file=sys.stderr)
        return 1
    window.close()
    return 0@}

A picture of the window waits for the render view's refined frame, for two
minutes at most, lets Qt finish painting, and is written as a PNG with the
project's one atomic write (section~\ref{sec:atomic-writes}).

@d Save a picture of the window
@{def save_picture(self, path):
    """Write the window, once its render view has refined, as a PNG at path;
    FileWriteError says why not."""
    application = QtWidgets.QApplication.instance()
    deadline = time.monotonic() + 120
    while not self.render_view.is_refined and time.monotonic() < deadline:
        application.processEvents(QtCore.QEventLoop.ProcessEventsFlag.AllEvents, 50)
    for _ in range(10):
        application.processEvents()
    data = QtCore.QByteArray()
    buffer = QtCore.QBuffer(data)
    buffer.open(QtCore.QIODevice.OpenModeFlag.WriteOnly)
    self.grab().save(buffer, "PNG")
    write_file(path, bytes(data))@| save_picture @}

The screenshot, the editor's benchmark and the animation editor's picture
each want a window that neither reads nor changes the user's layout and
recovery files.  Such a window keeps both in a temporary folder of its own,
which goes when the window goes.

@d Make a window that leaves nothing behind
@{@@classmethod
def on_its_own(cls):
    """A window with settings and recovery files in a temporary folder of its own."""
    folder = tempfile.TemporaryDirectory()
    settings = QtCore.QSettings(f"{folder.name}/editor.ini",
                                QtCore.QSettings.Format.IniFormat)
    window = cls(settings, Recovery(folder.name))
    window._own_folder = folder
    return window@| on_its_own @}

The virtual X server is started with \texttt{-displayfd}, by which Xvfb
itself chooses a free display number and tells it through a pipe, so two
servers started at once never collide, and with \texttt{-terminate}, by
which it ends when its last client has gone, so that it cannot outlive the
program that started it.  The test harness uses the same class.

@o qde/editor/display.py
@{# Tangled from chapters/editor.w: edit the chapter, not this file.
"""A virtual X server (Xvfb) for a run with no display."""

@<Import for the display module@>


class VirtualDisplay:
    """Xvfb on a free display, made the DISPLAY of this process until stop()."""

    def __init__(self, size="1600x1000x24"):
        if shutil.which("Xvfb") is None:
            raise SystemExit("qde.editor: no display, and Xvfb is not installed "
                             "(make setup installs it)")
        read, write = os.pipe()
        self._server = subprocess.Popen(
            ["Xvfb", "-displayfd", str(write), "-screen", "0", size,
             "-nolisten", "tcp", "-terminate"],
            pass_fds=(write,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(write)
        number = b""
        while not number.endswith(b"\n"):
            chunk = os.read(read, 16)
            if not chunk:
                raise SystemExit("qde.editor: Xvfb did not start")
            number += chunk
        os.close(read)
        os.environ["DISPLAY"] = f":{number.decode().strip()}"
        os.environ.setdefault("QT_QPA_PLATFORM", "xcb")

    def stop(self):
        """End the server."""
        self._server.terminate()
        self._server.wait(timeout=10)@| VirtualDisplay @}

\section{How responsive the editor is}
\label{sec:editor-speed}
\input{bench/editor_numbers.tex}

An editor is judged by how quickly it answers.  The benchmark
\texttt{qde.editor.benchmark}, run by \texttt{make bench}, opens the demo
in the real window (under a virtual X server where there is no display)
and measures three things a user feels:

\begin{description}
\item[\texttt{value\_edit\_first\_frame}] the time from a parameter edit,
  one command of the application layer as the parameter view sends it, to
  the moment the render view has drawn the first frame that shows it (a
  preview at reduced resolution), from a refined view;
\item[\texttt{topology\_edit\_frame}] the same for a change of the graph's
  shape: a sphere added and joined to the scene by a new union (one
  command of six steps), twenty times, each a shape the driver has not
  compiled before;
\item[\texttt{topology\_edit\_frame\_cached}] the same for undo and redo
  of those edits, shapes the driver has compiled before: Mesa keeps
  compiled shaders in a cache on disk, which the benchmark starts empty, in
  a folder of its own, so that the first row measures first compilations;
\item[\texttt{drag\_longest\_stall}] the longest time the user-interface
  thread did not come back to its event loop while a parameter was dragged
  for ten seconds, sixty steps a second, measured by a timer that ticks
  every five milliseconds.
\end{description}

The goals are those of the issue that asked for the editor: 50~ms, 300~ms
and 100~ms.  On \editorMachine{}, with the render view at
\editorViewSize{} pixels, the medians (95th percentiles) of
\editorEdits{} edits and \editorDrags{} drags were:

\begin{center}
\begin{tabular}{@@{}lrrl@@{}}
\toprule
Measure & Median (ms) & 95th pct.\ (ms) & Goal \\
\midrule
value edit to first frame & \editorAt{value_edit_first_frame}{median} &
  \editorAt{value_edit_first_frame}{p95} & \editorVerdict{value_edit_first_frame} \\
topology edit to frame & \editorAt{topology_edit_frame}{median} &
  \editorAt{topology_edit_frame}{p95} & \editorVerdict{topology_edit_frame} \\
\quad the same, compiled before & \editorAt{topology_edit_frame_cached}{median} &
  \editorAt{topology_edit_frame_cached}{p95} &
  \editorVerdict{topology_edit_frame_cached} \\
longest stall in a drag & \editorAt{drag_longest_stall}{median} &
  \editorAt{drag_longest_stall}{p95} & \editorVerdict{drag_longest_stall} \\
\bottomrule
\end{tabular}
\end{center}

The benchmark edits the blend node with the node selected, as a user
edits a node in the parameter panel: the render view keeps the values of
the selected nodes uniforms and compiles all others in
(section~\ref{sec:specialise}), so a value edit recompiles nothing: the
render view uploads the new uniforms and draws a preview.  Selecting the
node built one program before the first edit.  A topology edit compiles a new GLSL program, and on
llvmpipe that compilation, not QDE's Python, is most of its time
(chapter~\ref{chap:compiler} measures the driver's compile times); it
blocks the user-interface thread while it runs, which is where the editor
still falls short of a drag's smoothness.

@o qde/editor/benchmark.py
@{# Tangled from chapters/editor.w: edit the chapter, not this file.
"""How responsive the editor is: edits to frames on screen, stalls during a drag
(build/bench/editor.csv and editor_numbers.tex)."""

@<Import for the editor benchmark@>

DEMO = Path(qde.__file__).parent / "projects" / "demo.json"
OUTPUT = Path(qde.__file__).resolve().parent.parent / "bench" / "editor.csv"
EDITS, DRAGS, DRAG_SECONDS = 20, 3, 10.0
GOALS_MS = {"value_edit_first_frame": 50.0, "topology_edit_frame": 300.0,
            "topology_edit_frame_cached": 300.0, "drag_longest_stall": 100.0}


def main():
    """Measure the editor on the demo; write the table and the numbers for the
    text."""
    server, cache = None, tempfile.TemporaryDirectory()
    os.environ["MESA_SHADER_CACHE_DIR"] = cache.name
    if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        server = VirtualDisplay()
    try:
        rows, size, renderer = _measure()
    finally:
        if server is not None:
            server.stop()
    machine = f"{processor()}, {os.cpu_count()} cores, {renderer}"
    print(f"machine: {machine}")
    @<Write the rows and numbers of the editor benchmark@>


@<Open the demo in a window and wait for events@>


@<Time an edit until the render view shows it@>


@<Time the longest stall of a drag@>


if __name__ == "__main__":
    main()@| GOALS_MS @}

The window is the editor's own, with settings and a recovery folder of the
benchmark's, so that a run leaves nothing behind.  Waiting is done by
running the event loop, as the editor does when it waits for the user.

@d Open the demo in a window and wait for events
@{def _measure():
    use_gl33_core()
    application = QtWidgets.QApplication(sys.argv[:1])
    window = MainWindow.on_its_own()
    window.show()
    window.open_file(DEMO)
    view = window.render_view
    _wait(application, lambda: view.is_refined)
    document, scene = window.document, window.document.scene
    document.select_nodes({"blend"})
    value = [_edit_to_frame(application, view, lambda i=i: document.do(
        commands.SetValue(scene, "blend", "k", 0.25 + 0.05 * (i % 2))))
        for i in range(EDITS)]
    topology = [_edit_to_frame(application, view,
                               lambda i=i: _join_a_sphere(document, i))
                for i in range(EDITS)]
    cached = [_edit_to_frame(application, view,
                             document.redo if i % 2 else document.undo)
              for i in range(EDITS)]
    for _ in range(EDITS):
        document.undo()
    stalls = [_longest_stall(application, document, scene) for _ in range(DRAGS)]
    size = f"{view.width()}$\\times${view.height()}"
    renderer = window.gl_renderer()
    while document.undo():
        pass
    window.close()
    return {"value_edit_first_frame": value, "topology_edit_frame": topology,
            "topology_edit_frame_cached": cached,
            "drag_longest_stall": stalls}, size, renderer


def _wait(application, done, seconds=180.0):
    deadline = time.perf_counter() + seconds
    while not done():
        if time.perf_counter() > deadline:
            raise SystemExit("qde.editor.benchmark: the render view did not answer")
        application.processEvents(QtCore.QEventLoop.ProcessEventsFlag.AllEvents, 5)@}

Each edit starts from a refined view, as when the user has looked at the
picture before the next change.  The first frame the render view reports
after the edit is the one that shows it: the edit has made the view's
picture stale, so its next paint starts again from the changed scene.

@d Time an edit until the render view shows it
@{def _edit_to_frame(application, view, edit):
    _wait(application, lambda: view.is_refined)
    frames = []
    report = view.frame_drawn.connect(
        lambda *frame: frames.append(time.perf_counter()))
    start = time.perf_counter()
    edit()
    _wait(application, lambda: frames)
    view.frame_drawn.disconnect(report)
    return 1000.0 * (frames[0] - start)


def _join_a_sphere(document, number):
    scene, library = document.scene, document.project.library
    graph = scene.graph
    shape = graph.connections_into("out", "shape")[0]
    x = 900.0 + 100.0 * number
    sphere = commands.AddNode(scene, library["sphere"], (x, 900.0), {"radius": 0.3})
    union = commands.AddNode(scene, library["union"], (x, 1000.0))
    document.do(commands.Batch("Join a sphere", [
        sphere, union, commands.Disconnect(scene, shape),
        commands.Connect(scene, shape.source, union, "a"),
        commands.Connect(scene, sphere, union, "b"),
        commands.Connect(scene, union, "out", "shape")]))@}

@d Time the longest stall of a drag
@{def _longest_stall(application, document, scene):
    ticks, token = [], document.gesture()
    ticker = QtCore.QTimer()
    ticker.setInterval(5)
    ticker.timeout.connect(lambda: ticks.append(time.perf_counter()))
    stepper = QtCore.QTimer()
    stepper.setInterval(16)
    start = time.perf_counter()
    stepper.timeout.connect(lambda: document.do(commands.SetValue(
        scene, "blend", "k", 0.3 + 0.1 * math.sin(time.perf_counter() - start),
        merge_key=("value", token))))
    ticker.start()
    stepper.start()
    _wait(application, lambda: time.perf_counter() - start > DRAG_SECONDS)
    ticker.stop()
    stepper.stop()
    document.undo()
    return 1000.0 * max(b - a for a, b in zip(ticks, ticks[1:]))@}

The table and the numbers for the text are written under temporary names
and renamed into place, as the other benchmarks write theirs.  A verdict
compares the median with the goal.

@d Write the rows and numbers of the editor benchmark
@{OUTPUT.parent.mkdir(parents=True, exist_ok=True)
special = {c: "\\" + c for c in "&%$#_{}"}
lines = [f"\\newcommand{{\\editorMachine}}"
         f"{{{''.join(special.get(c, c) for c in machine)}}}",
         f"\\newcommand{{\\editorViewSize}}{{{size}}}",
         f"\\newcommand{{\\editorEdits}}{{{EDITS}}}",
         f"\\newcommand{{\\editorDrags}}{{{DRAGS}}}",
         "\\newcommand{\\editorAt}[2]{\\csname editor:#1:#2\\endcsname}",
         "\\newcommand{\\editorVerdict}[1]{\\csname editor:#1:verdict\\endcsname}"]
table = [("measure", "median_ms", "p95_ms")]
for measure, samples in rows.items():
    median, p95 = statistics.median(samples), float(numpy.percentile(samples, 95))
    goal = GOALS_MS[measure]
    verdict = f"{'within' if median <= goal else 'above'} {goal:.0f} ms"
    table.append((measure, f"{median:.1f}", f"{p95:.1f}"))
    print(f"{measure:>24}: median {median:7.1f} ms, p95 {p95:7.1f} ms ({verdict})")
    for field, text in (("median", f"{median:.0f}"), ("p95", f"{p95:.0f}"),
                        ("verdict", verdict)):
        lines.append(f"\\expandafter\\def\\csname editor:{measure}:{field}\\endcsname"
                     f"{{{text}}}")
write_file(OUTPUT.with_name("editor_numbers.tex"), "\n".join(lines) + "\n")
write_csv(OUTPUT, table)
print(f"wrote {OUTPUT}")@}

\section{How the editor is tested}
\label{sec:editor-tests}

The editor is tested as a user uses it: through the real window, under a
virtual X server that the test harness starts, with real key presses and
mouse drags sent to the widgets, and by looking at the pixels the render
view shows.  The questions that a dialog would ask (a file name, what to do
with unsaved changes) are answered by replacing the window's one method
for each (section~\ref{sec:main-window}); everything else runs as it runs
for the user.  The tests of the panels are in their chapters; this one
tests the window and a whole session.

@o tests/test_editor.py
@{# Tangled from chapters/editor.w: edit the chapter, not this file.
"""The editor's window, driven as a user drives it (chapter 'The editor')."""

@<Import for the editor tests@>


@<Make a window with settings and a recovery folder of its own@>


@<Test a whole session of a user@>


@<Test the title, the Edit menu and the questions about unsaved work@>


@<Test that bad files are reported and nothing is lost@>


@<Test that a warning marks its node and stays in the status bar@>


@<Test that an edit of the selected node builds no program@>


@<Test recovery, recent files and the layout across runs@>


@<Test the editor's command line@>@}

@d Import for the editor tests
@{import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from harness import drag, empty_spot, port_point, qtest, title_point

from qde.app import Document, Recovery, commands
from qde.editor.qt import Qt, QtCore, QtGui, use_gl33_core
from qde.editor.window import MainWindow
from qde.model.project import project_document

BUILD = Path(__file__).resolve().parent.parent
DEMO = BUILD / "qde" / "projects" / "demo.json"
CTRL, SHIFT = Qt.KeyboardModifier.ControlModifier, Qt.KeyboardModifier.ShiftModifier

use_gl33_core()


def text(document):
    """The document as the text of its file."""
    return json.dumps(project_document(document.project), indent=2) + "\n"


def shown(qtbot, window):
    """The render view's picture once refined, as (H, W, 3) bytes."""
    view = window.render_view
    qtbot.waitUntil(lambda: view.is_refined, timeout=120000)
    image = view.grab_image().convertToFormat(QtGui.QImage.Format.Format_RGB888)
    rows = np.frombuffer(image.bits().asstring(image.sizeInBytes()), np.uint8)
    rows = rows.reshape(image.height(), image.bytesPerLine())
    return rows[:, :3 * image.width()].reshape(image.height(), image.width(),
                                                3).copy()@}

Each test gets a window whose settings and recovery files live in a
folder of the test's own, so that no test sees another's layout, recent
files or autosaves.  Its messages are collected rather than shown, and
unsaved work is discarded when the test closes it, unless a test answers
otherwise.

@d Make a window with settings and a recovery folder of its own
@{def settings_in(folder):
    return QtCore.QSettings(str(folder / "editor.ini"),
                            QtCore.QSettings.Format.IniFormat)



@@pytest.fixture
def window(qtbot, tmp_path):
    made = MainWindow(settings_in(tmp_path), Recovery(tmp_path / "recovery"))
    made.told = []
    made.tell = lambda title, message: made.told.append(message)
    made.ask_save_changes = lambda: "discard"
    qtbot.addWidget(made)
    made.show()
    made.activateWindow()
    qtbot.waitActive(made)
    return made


@@pytest.fixture
def project(tmp_path):
    """A copy of the demo that a test may change."""
    path = tmp_path / "demo.json"
    shutil.copy(DEMO, path)
    return path@}

The session is the one that the editor's issue asks for: open the demo;
Tab, ``sphere'', Enter; connect the sphere into a union, which first means
dragging the union's second input off the shape it had; set the sphere's
radius in the parameter view; undo three times and redo once; save;
reopen.  The file must then be the demo with a sphere added and the
union's input free, which a fresh document reaches by two commands.  On
the way the render view's picture must change with the radius and come
back to the very same pixels when the radius is undone.

@d Test a whole session of a user
@{def test_a_user_builds_edits_undoes_saves_and_reopens(qtbot, window, project):
    window.ask_path = lambda *question, **kind: str(project)
    qtbot.keyClick(window, Qt.Key.Key_O, CTRL)
    graph, parameters = window.graph_view, window.parameters
    assert window.document.path == project
    @<Add a sphere through the search and connect it to the union's free input@>
    @<Edit the sphere's radius, undo, redo and save with the keys@>
    @<Build the document the session should have saved@>
    assert project.read_text() == text(expected) == text(Document.open(project))


def click(view, point):
    qtest().mouseClick(view.viewport(), Qt.MouseButton.LeftButton,
                       Qt.KeyboardModifier.NoModifier, point)@}

The user opens the search with Tab where the mouse is, types the node's
name and takes it with Return; the new sphere is selected.  Two drags move
the union's second input from its old source to the sphere.

@d Add a sphere through the search and connect it to the union's free input
@{graph.setFocus()
spot = empty_spot(graph)
qtbot.mouseMove(graph.viewport(), spot)
qtbot.keyClick(graph, Qt.Key.Key_Tab)
qtbot.keyClicks(graph.search.field, "sphere")
qtbot.keyClick(graph.search.field, Qt.Key.Key_Return)
(sphere,) = window.document.selection
drag(graph, port_point(graph, "join_5", "b"), empty_spot(graph))
drag(graph, port_point(graph, sphere), port_point(graph, "join_5", "b"))
feeding = window.document.scene.graph.connections_into("join_5", "b")
assert feeding[0].source == sphere
connected = shown(qtbot, window)@}

The radius is typed into the parameter panel, and the picture changes; an
undo gives back the very pixels.  Two more undos take back the new
connection and the breaking of the old one, a redo breaks it again, and
Ctrl+S saves.

@d Edit the sphere's radius, undo, redo and save with the keys
@{click(graph, title_point(graph, sphere))
field = parameters.editors["radius"].field
field.setFocus()
field.selectAll()
qtbot.keyClicks(field, "0.4")
qtbot.keyClick(field, Qt.Key.Key_Return)
assert window.document.scene.graph.node(sphere).value("radius") == 0.4
assert (shown(qtbot, window) != connected).any()
click(graph, empty_spot(graph))
qtbot.keyClick(window, Qt.Key.Key_Z, CTRL)
assert np.array_equal(shown(qtbot, window), connected)
qtbot.keyClick(window, Qt.Key.Key_Z, CTRL)
qtbot.keyClick(window, Qt.Key.Key_Z, CTRL)
qtbot.keyClick(window, Qt.Key.Key_Z, CTRL | SHIFT)
qtbot.keyClick(window, Qt.Key.Key_S, CTRL)
assert not window.isWindowModified()@}

@d Build the document the session should have saved
@{expected = Document.open(DEMO)
scene, library = expected.scene, expected.project.library
position = window.document.scene.graph.node(sphere).position
expected.do(commands.AddNode(scene, library["sphere"], position))
expected.do(commands.Disconnect(scene,
                                scene.graph.connections_into("join_5", "b")[0]))@}

The title carries the file's name and Qt's modified mark; the Edit menu
names what Undo and Redo would do; and every way out of a modified
document asks first, and stays when the user cancels.

@d Test the title, the Edit menu and the questions about unsaved work
@{def test_the_title_and_the_edit_menu_follow_the_document(qtbot, window, project):
    window.open_file(project)
    assert window.windowTitle() == "demo.json[*] — QDE"
    assert not window.isWindowModified()
    assert not window.undo_action.isEnabled()
    window.document.do(commands.SetValue(window.document.scene, "dome", "radius",
                                         0.7))
    assert window.isWindowModified()
    assert window.undo_action.text() == "&Undo Set dome.radius"
    qtbot.keyClick(window, Qt.Key.Key_Z, CTRL)
    assert not window.isWindowModified()
    assert window.redo_action.text() == "&Redo Set dome.radius"
    qtbot.keyClick(window, Qt.Key.Key_Y, CTRL)
    assert window.isWindowModified()


@@pytest.mark.parametrize("answer, stays", [("cancel", True), ("discard", False),
                                           ("save", False)])
def test_leaving_a_modified_document_asks_first(qtbot, window, project, answer,
                                                stays):
    window.open_file(project)
    window.document.do(commands.SetValue(window.document.scene, "dome", "radius",
                                         0.7))
    questions = []
    window.ask_save_changes = lambda: questions.append(answer) or answer
    window.new_document()
    assert questions == [answer]
    assert (window.document.path == project) is stays
    saved = Document.open(project).scene.graph.node("dome").value("radius")
    assert (saved == 0.7) is (answer == "save")


def test_closing_a_modified_document_that_the_user_keeps_leaves_the_window_open(
        window):
    window.document.do(commands.SetValue(window.document.scene, "sphere", "radius",
                                         2.0))
    window.ask_save_changes = lambda: "cancel"
    assert not window.close() and window.isVisible()@}

Every kind of mistake that the loader refuses is tried on the window: the
message names the file and the place, it is shown, and the document that
was open stays open.  A failed save says why and leaves the old file as it
was.  An exported picture is the one that the command line renders.

@d Test that bad files are reported and nothing is lost
@{@<List the kinds of bad file that the loader refuses@>


@<Test that a bad file is reported by its place and the open document stays@>


@<Test that a missing file and a failed save are reported@>


@<Test that an exported picture is the one the command line renders@>


@<Test that an exported shader is the one the command line writes@>@}

Each kind of bad file comes with its text and a part of the message it
must give.

@d List the kinds of bad file that the loader refuses
@{BAD = {
    "not JSON": ("{", "line 1, column 2"),
    "not a project": ("[]", "expected an object"),
    "a wrong version": ('{"version": 7, "scenes": []}', "version: expected one of 1"),
    "no scene": ('{"version": 1, "scenes": []}', "at least one scene"),
    "an unknown node": ('{"version": 1, "scenes": [{"name": "M", "parent": null, '
                        '"nodes": [{"id": "a", "type": "blob"}]}]}',
                        "scenes[0].nodes[0].type"),
    "a bad value": ('{"version": 1, "scenes": [{"name": "M", "parent": null, '
                    '"nodes": [{"id": "a", "type": "sphere", '
                    '"inputs": {"radius": "big"}}]}]}',
                    "scenes[0].nodes[0].inputs.radius: expected a number, got 'big'"),
    "a cycle": ('{"version": 1, "scenes": [{"name": "M", "parent": null, '
                '"nodes": [{"id": "a", "type": "translate"}, '
                '{"id": "b", "type": "translate"}], '
                '"connections": [{"from": "a", "to": "b", "input": "shape"}, '
                '{"from": "b", "to": "a", "input": "shape"}]}]}',
                "would close a cycle"),
    "an unknown parent": ('{"version": 1, "scenes": [{"name": "M", "parent": null}, '
                          '{"name": "N", "parent": "X"}]}', "no scene called 'X'"),
}@}

The message names the file and the place of the mistake, it is shown once,
and the document that was open stays open, unchanged.

@d Test that a bad file is reported by its place and the open document stays
@{@@pytest.mark.parametrize("kind", BAD)
def test_a_bad_file_is_reported_by_place_and_the_open_document_stays(window, tmp_path,
                                                                      project, kind):
    window.open_file(project)
    before = text(window.document)
    bad = tmp_path / "bad.json"
    bad.write_text(BAD[kind][0])
    assert not window.open_file(bad)
    assert len(window.told) == 1 and window.told[0].startswith(f"{bad}: ")
    assert BAD[kind][1] in window.told[0]
    assert window.document.path == project and text(window.document) == before@}

A file that is not there cannot be read, and a save into a folder that is
not there cannot be written; both say so, and the old file stays as it was.

@d Test that a missing file and a failed save are reported
@{def test_a_missing_file_and_a_failed_save_are_reported_and_keep_the_old_file(
        window, project, tmp_path):
    assert not window.open_file(tmp_path / "missing.json")
    assert "cannot be read" in window.told[-1]
    window.open_file(project)
    before = project.read_text()
    window.document.do(commands.SetValue(window.document.scene, "dome", "radius",
                                         0.7))
    window.ask_path = lambda *question, **kind: str(tmp_path / "no folder" / "x.json")
    assert not window.save_as()
    assert "cannot be written" in window.told[-1]
    assert window.isWindowModified() and project.read_text() == before@}

The editor's export and the command line of chapter~\ref{chap:rendering}
render the same document at the same size; the pictures must be equal.

@d Test that an exported picture is the one the command line renders
@{def test_an_exported_picture_is_the_one_the_command_line_renders(window, project,
                                                                 tmp_path):
    window.open_file(project)
    assert window.export_image(tmp_path / "editor.png", 96, 54)
    environment = dict(os.environ, PYTHONPATH=str(BUILD))
    subprocess.run([sys.executable, "-m", "qde.render", str(project),
                    "--size", "96x54", "-o", str(tmp_path / "cli.png")],
                   env=environment, check=True)
    exported, rendered = (QtGui.QImage(str(tmp_path / name))
                          for name in ("editor.png", "cli.png"))
    assert exported.size() == QtCore.QSize(96, 54) and exported == rendered@}

A value that a node cannot serve is not an error: the picture is drawn,
and the node says what it cannot promise.  The user types a spacing into
the row of beads that makes each bead span ten cells; the node is
marked with its sentence and the status bar keeps the warning; undo takes
both away.

@d Test that a warning marks its node and stays in the status bar
@{def test_a_warning_marks_its_node_and_stays_in_the_status_bar(qtbot, window, project):
    window.open_file(project)
    graph = window.graph_view
    graph.frame_all()
    click(graph, title_point(graph, "beads"))
    field = window.parameters.editors["spacing"].fields[0]
    field.setFocus()
    field.selectAll()
    qtbot.keyClicks(field, "0.03")
    qtbot.keyClick(field, Qt.Key.Key_Return)
    item = graph.node_item("beads")
    qtbot.waitUntil(lambda: item.error is not None)
    assert "its shape reaches beyond four cells" in item.error
    assert window.statusBar().currentMessage().startswith("Warning: Limited repetition")
    qtbot.keyClick(window, Qt.Key.Key_Z, CTRL)
    qtbot.waitUntil(lambda: item.error is None)@}

The render view compiles every value in but those of the selected nodes
(section~\ref{sec:specialise}).  Selecting a node builds nothing; its first
edit builds the program in which its values are uniforms, and further edits
build nothing.  An edit of another node, which is not selected, builds a
program and shows; its undo finds the program of before.

@d Test that an edit of the selected node builds no program
@{def test_an_edit_of_the_selected_node_builds_no_program(qtbot, window, project):
    window.open_file(project)
    document, view = window.document, window.render_view
    shown(qtbot, window)
    compiles = view.renderer.compile_count
    document.select_nodes({"blend"})
    shown(qtbot, window)
    assert view.renderer.compile_count == compiles

    def edit(node_id, name, value, built):
        document.do(commands.SetValue(document.scene, node_id, name, value))
        picture = shown(qtbot, window)
        assert view.renderer.compile_count == compiles + built, (node_id, value)
        return picture
    first = edit("blend", "k", 0.45, 1)
    second = edit("blend", "k", 0.6, 1)
    other = edit("column", "radius", 0.45, 2)
    assert (first != second).any() and (other != second).any()
    document.undo()
    assert np.array_equal(shown(qtbot, window), second)
    assert view.renderer.compile_count == compiles + 2@}

The Shadertoy export of the menu is the command line's too, with the
shader's time starting at the playhead's scene time; a file that cannot be
written is told, not raised.

@d Test that an exported shader is the one the command line writes
@{def test_an_exported_shader_is_the_one_the_command_line_writes(window, project,
                                                               tmp_path):
    window.open_file(project)
    window.document.set_time(2.5)
    assert window.export_shadertoy(tmp_path / "editor.glsl")
    environment = dict(os.environ, PYTHONPATH=str(BUILD))
    subprocess.run([sys.executable, "-m", "qde.render", str(project), "--time", "2.5",
                    "--shadertoy", str(tmp_path / "cli.glsl")],
                   env=environment, check=True)
    exported = (tmp_path / "editor.glsl").read_text()
    assert exported == (tmp_path / "cli.glsl").read_text()
    assert not window.export_shadertoy(tmp_path / "missing" / "x.glsl")
    assert "cannot be written" in window.told[-1]@}

A recovery file left by a crashed editor is offered at the next start and
restores the edits; whatever the answer, it is asked once.  The recent
files and the layout outlive the window, in its settings.

@d Test recovery, recent files and the layout across runs
@{@<Test that the work of a crashed editor is offered once@>


@<Test that recent files and the layout outlive the window@>@}

The recovery file of a crashed editor is made by hand: a document autosaved
under the number of a process that no longer runs.  The autosave of a
running window writes its changes, and a save removes them.

@d Test that the work of a crashed editor is offered once
@{@@pytest.mark.parametrize("restore", [True, False])
def test_the_work_of_a_crashed_editor_is_offered_once(qtbot, window, tmp_path,
                                                      project, restore):
    crashed = Document.open(project)
    crashed.do(commands.SetValue(crashed.scene, "dome", "radius", 0.7))
    Recovery(tmp_path / "recovery").autosave(crashed)
    orphan = tmp_path / "recovery" / "recovery-999999999.json"
    (tmp_path / "recovery" / f"recovery-{os.getpid()}.json").rename(orphan)
    window.ask_restore = lambda path: restore
    assert window.offer_recovery() is restore
    if restore:
        assert window.document.modified and window.document.path == project
        assert text(window.document) == text(crashed)
    assert not orphan.exists() and not window.offer_recovery()


def test_the_autosave_writes_the_changes_and_a_save_removes_them(window, project):
    window.open_file(project)
    window.document.do(commands.SetValue(window.document.scene, "dome", "radius",
                                         0.7))
    window.autosave()
    restored = Recovery.restore(window.recovery.path)
    assert text(restored) == text(window.document)
    qtbot_free_save = window.save()
    assert qtbot_free_save and not window.recovery.path.exists()@}

A second window with the settings of the first finds the file that the
first opened among its recent files, and the time line that it hid hidden.

@d Test that recent files and the layout outlive the window
@{def test_recent_files_and_the_layout_outlive_the_window(qtbot, tmp_path, project):
    first = MainWindow(settings_in(tmp_path), Recovery(tmp_path / "recovery"))
    qtbot.addWidget(first)
    first.show()
    first.open_file(project)
    first.docks["timeline"].hide()
    first.close()
    second = MainWindow(settings_in(tmp_path), Recovery(tmp_path / "recovery"))
    qtbot.addWidget(second)
    second.show()
    assert second.recent_files() == [str(project.resolve())]
    assert ([a.text() for a in second.recent_menu.actions()]
            == [str(project.resolve())])
    assert not second.docks["timeline"].isVisible()
    second.reset_layout()
    assert second.docks["timeline"].isVisible()@}

The command line is tested as a user starts it, in a process of its own:
with no display and no \texttt{--screenshot} it says so in one line;
with \texttt{--screenshot} it writes the picture of the window, here with
a virtual X server of its own; and a bad project is one line, not a
traceback.

@d Test the editor's command line
@{def editor(*arguments, display=None):
    environment = {key: value for key, value in os.environ.items()
                   if key not in ("DISPLAY", "WAYLAND_DISPLAY")}
    environment["PYTHONPATH"] = str(BUILD)
    return subprocess.run([sys.executable, "-m", "qde.editor", *map(str, arguments)],
                          env=environment, capture_output=True, text=True,
                          timeout=300)



def test_without_a_display_the_editor_says_so_in_one_line():
    done = editor(DEMO)
    assert done.returncode == 1 and done.stderr.strip().count("\n") == 0
    assert "no display" in done.stderr


def test_a_screenshot_shows_the_whole_window_with_the_demo(tmp_path):
    done = editor(DEMO, "--screenshot", tmp_path / "editor.png")
    assert done.returncode == 0, done.stderr
    picture = QtGui.QImage(str(tmp_path / "editor.png"))
    assert picture.width() >= 1200 and picture.height() >= 700


def test_a_bad_project_on_the_command_line_is_one_line(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text("{")
    done = editor(bad, "--screenshot", tmp_path / "editor.png")
    assert done.returncode == 1 and "Traceback" not in done.stderr
    assert f"{bad}: line 1, column 2" in done.stderr
    assert not (tmp_path / "editor.png").exists()@}
