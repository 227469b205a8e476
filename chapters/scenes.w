\chapter{Scenes and projects}
\label{chap:scenes}

A work made with QDE is rarely one scene.  A short film has an opening, a
middle and an end; a game level has rooms.  The 2017 design organises the
scenes of a \emph{project} in a tree, the \emph{scene graph}, whose root is
the project's main scene and cannot be deleted.  Each scene owns one node
graph.  This chapter defines scenes, the scene graph and the project, and the
file in which a project is kept.

\section{Scenes and the scene graph}

A scene has a name, unique in its project, so that a scene can be named on
the command line (\texttt{python -m qde.render demo.json --scene Intro}); it
has a node graph; and it has a place in the tree: a parent (none for the
root) and an ordered list of children.  As with nodes, the tree is changed
only through its owner, the scene graph, which checks each change and
announces it on its \texttt{changed} signal.

@o qde/model/scenes.py
@{# Tangled from chapters/scenes.w: edit the chapter, not this file.
"""Scenes and the scene graph: a project's tree of scenes, each with a node graph."""

@<Import for the scenes module@>


class SceneError(ValueError):
    """A change of the scene graph that is refused; nothing was changed."""


@<Hold a scene and its graph@>


@@dataclass(frozen=True)
class SceneChange:
    """A change of the scene graph: 'created', 'renamed', 'deleted' or 'moved'."""

    kind: str
    scene: Scene


@<Hold the tree of scenes@>


@<Check the name of a scene@>@| SceneError SceneChange @}

The scene graph holds the root and the \texttt{changed} signal; each of its
changes is a method of its own, shown after the scene itself.

@d Hold the tree of scenes
@{class SceneGraph:
    """The tree of a project's scenes; its root stays, every change is announced."""

    def __init__(self, root_name="Main"):
        self.root = Scene(_scene_name(root_name))
        self._named = {self.root.name: self.root}
        self.changed = Signal()

    @<Walk and search the scene tree@>

    @<Create a scene@>

    @<Rename a scene@>

    @<Delete a scene and its descendants@>

    @<Put a deleted scene back into the tree@>

    @<Move a scene to another place in the tree@>

    @<Check that a scene belongs to this scene graph@>@| SceneGraph @}

@d Hold a scene and its graph
@{class Scene:
    """A named node graph with a place in the scene tree."""

    def __init__(self, name):
        self._name = name
        self.graph = NodeGraph()
        self._parent = None
        self._children = []

    @@property
    def name(self):
        """The scene's name, unique in its project."""
        return self._name

    @@property
    def parent(self):
        """The scene above this one; None for the root."""
        return self._parent

    @@property
    def children(self):
        """The scenes directly below this one, in order."""
        return tuple(self._children)

    def __repr__(self):
        return f"<Scene {self._name!r}>"@| Scene @}

The scenes are visited in the order of the tree: a scene before its
children, the children in their order.  This is also the order in which they
are saved, so a parent is always read before its children.

@d Walk and search the scene tree
@{def __iter__(self):
    """Every scene, each before its children."""
    waiting = [self.root]
    while waiting:
        scene = waiting.pop()
        yield scene
        waiting.extend(reversed(scene._children))

def find(self, name):
    """The scene called name."""
    scene = self._named.get(name) if isinstance(name, str) else None
    if scene is None:
        raise SceneError(f"no scene called {shown(name)}")
    return scene@}

A name is a text that is not blank, and it must differ from the names of all
other scenes.  A new scene goes below the root unless a parent is given, and
after its siblings unless an index is given.

@d Create a scene
@{def create(self, name, parent=None, index=None):
    """Add an empty scene below parent (default: the root) at index (default: last)."""
    parent = self._own(parent or self.root)
    name = self._free_name(name)
    scene = Scene(name)
    scene._parent = parent
    parent._children.insert(len(parent._children) if index is None else index, scene)
    self._named[name] = scene
    self.changed.emit(SceneChange("created", scene))
    return scene

def _free_name(self, name, scene=None):
    name = _scene_name(name)
    if self._named.get(name, scene) is not scene:
        raise SceneError(f"there is already a scene called {name!r}")
    return name@}

@d Rename a scene
@{def rename(self, scene, name):
    """Give a scene a new name."""
    name = self._free_name(name, self._own(scene))
    if name != scene._name:
        del self._named[scene._name]
        scene._name = name
        self._named[name] = scene
        self.changed.emit(SceneChange("renamed", scene))@}

Deleting a scene deletes the scenes below it as well: they belong to it, as
the rooms of a level belong to the level.  The root is the one scene that
cannot be deleted; without it a project would have no scene to start with.

@d Delete a scene and its descendants
@{def delete(self, scene):
    """Remove a scene and every scene below it; the root cannot be deleted."""
    if self._own(scene) is self.root:
        raise SceneError("the root scene cannot be deleted")
    scene._parent._children.remove(scene)
    for below in self._scene_and_below(scene):
        del self._named[below.name]
    self.changed.emit(SceneChange("deleted", scene))@}

Moving a scene reorders it among its siblings or hangs it below another
parent.  A scene cannot move below itself or one of its own descendants,
which would cut the tree in two, and the root stays where it is.

A deleted scene is not destroyed: it keeps its graph, its children and the
link to its old parent.  The editor's undo puts it back with
\texttt{restore}, at the place it had, so that every reference to it, and to
the scenes below it, is valid again.  Its name must still be free (a scene
made since may have taken it).

@d Put a deleted scene back into the tree
@{def restore(self, scene, parent, index):
    """Put a deleted scene, with the scenes below it, back at index below parent."""
    parent = self._own(parent)
    try:
        self._own(scene)
    except SceneError:
        pass
    else:
        raise SceneError(f"scene {scene.name!r} is part of the project already")
    for below in self._scene_and_below(scene):
        self._free_name(below.name)
    scene._parent = parent
    parent._children.insert(index, scene)
    self._named.update((b.name, b) for b in self._scene_and_below(scene))
    self.changed.emit(SceneChange("created", scene))@}

@d Move a scene to another place in the tree
@{def move(self, scene, index, parent=None):
    """Put scene at index among the children of parent (default: its own parent)."""
    self._own(scene)
    parent = self._own(parent or scene._parent or self.root)
    if scene is self.root:
        raise SceneError("the root scene cannot be moved")
    above = parent
    while above is not None:
        if above is scene:
            raise SceneError(f"scene {scene.name!r} cannot move below itself")
        above = above._parent
    siblings = [child for child in parent._children if child is not scene]
    if not 0 <= index <= len(siblings):
        raise SceneError(f"index {index} is outside 0..{len(siblings)}")
    scene._parent._children.remove(scene)
    parent._children.insert(index, scene)
    scene._parent = parent
    self.changed.emit(SceneChange("moved", scene))@}

Every method checks that the scenes it is given belong to this scene graph.
The scene graph keeps a table of its scenes by name, which makes the names
unique and finding a scene by name cheap; a scene belongs to the graph when
the table holds it under its name.  Deleting a scene takes it, and the
scenes below it, out of the table, so a scene of another project, a deleted
one or one below a deleted one is refused, and a project of $10^4$ scenes
loads in linear time.

@d Check that a scene belongs to this scene graph
@{def _own(self, scene):
    if self._named.get(getattr(scene, "name", None)) is not scene:
        raise SceneError(f"scene {shown(getattr(scene, 'name', scene))} is not part "
                         "of this project")
    return scene

@@staticmethod
def _scene_and_below(scene):
    waiting = [scene]
    while waiting:
        below = waiting.pop()
        yield below
        waiting.extend(below._children)@}

Names are stripped of surrounding blanks, so that \texttt{" Intro"} and
\texttt{"Intro"} cannot be two scenes, and must be printable
(section~\ref{sec:documents}).

@d Check the name of a scene
@{def _scene_name(name):
    if not isinstance(name, str) or not visible(name):
        raise SceneError(f"a scene's name is a printable text that is not blank, "
                         f"not {shown(name)}")
    return name.strip()@}

\section{Projects}

A project holds the scene graph and the node library from which its nodes
are made.  The library is the built-in one unless the caller brings another,
with user folders added.

@o qde/model/project.py
@{# Tangled from chapters/scenes.w: edit the chapter, not this file.
"""Projects: the scenes and node library of one work, and the file that keeps them."""

@<Import for the project module@>


class ProjectError(DocumentError):
    """A project file that cannot be read; the message names the file and place."""


class Project:
    """One work made with QDE: a node library, a tree of scenes and a time line."""

    def __init__(self, library=None, scenes=None, timeline=None):
        self.library = library if library is not None else NodeLibrary.load()
        self.scenes = scenes if scenes is not None else SceneGraph()
        self.timeline = timeline if timeline is not None else first_timeline(self.scenes)


@<Make the time line that a project has when its file has none@>


@<Load a project from a file@>


@<Save a project to a file@>


@<Write the document of a project@>


@<Read the document of a project@>


@<Write the time line of a project@>


@<Read the time line of a project@>


@<Read the curves of a node@>@| ProjectError Project @}

\section{The project file}

A project is kept in one JSON file.  It lists the scenes in the order of
the tree, each with the name of its parent, its nodes and its connections:

\begin{verbatim}
{
  "version": 1,
  "scenes": [
    {"name": "Main", "parent": null,
     "nodes": [
       {"id": "n1", "type": "sphere", "position": [0, 0], "inputs": {"radius": 1.0}},
       {"id": "n2", "type": "output", "position": [200, 0], "inputs": {}}
     ],
     "connections": [{"from": "n1", "to": "n2", "input": "shape"}]}
  ]
}
\end{verbatim}

The list is flat rather than nested so that every place in the file has a
short name: the radius above is \texttt{scenes[0].nodes[0].inputs.radius}.  A
node's \texttt{inputs} hold the values of its parameters; its ports are
filled by the connections.  All values are written, not only those that differ
from the defaults, so that a later change of a default does not change a
saved work.

Loading and saving are split between two layers.  The storage layer knows
files and JSON: it reads a document with the places of its values
(section~\ref{sec:documents}) and writes one atomically.  The model knows what
the document means.  This keeps the storage layer below the domain, where the
architecture puts it, and it lets the same checks serve a file, a clipboard
or a test.

@d Load a project from a file
@{def load_project(path, library=None):
    """The project in the file at path; ProjectError names the place of a mistake."""
    library = library if library is not None else NodeLibrary.load()
    return read_project(read_document(path, ProjectError), library)@| load_project @}

@d Save a project to a file
@{def save_project(project, path):
    """Write project to path; the old file stays until the new one is complete."""
    write_document(path, project_document(project), ProjectError)@| save_project @}

Writing the document is a walk over the tree.  Tuples become JSON lists on
their way out.  The nodes and connections of a graph are written by a
function of their own, which can also write a part of a graph: the nodes
with the given ids and the connections between them.  The editor's
clipboard holds such a part (chapter~\ref{chap:application}).

@d Write the document of a project
@{def project_document(project):
    """The project as a JSON value."""
    scenes = [{"name": scene.name, "parent": scene.parent.name if scene.parent else None,
               **graph_document(scene.graph)} for scene in project.scenes]
    return {"version": 2, "timeline": timeline_document(project.timeline),
            "scenes": scenes}


def graph_document(graph, node_ids=None):
    """The nodes of graph (those of node_ids, if given) and the connections between
    them, as the JSON value of a project file's scene."""
    nodes = [node for node in graph.nodes if node_ids is None or node.id in node_ids]
    kept = {node.id for node in nodes}
    return {
        "nodes": [{"id": node.id, "type": node.definition.id,
                   "position": list(node.position),
                   "inputs": {name: list(v) if isinstance(v, tuple) else v
                              for name, v in node.values.items()},
                   **({"animation": curves_document(node)} if node.curves else {})}
                  for node in nodes],
        "connections": [{"from": c.source, "to": c.target, "input": c.input}
                        for c in graph.connections if {c.source, c.target} <= kept]}@| project_document graph_document @}

Reading is the same walk in reverse, with a check at every step.  The first
scene is the root; every other one names a parent that came before it.  The
nodes are added to the scene's graph, then the connections are made, and any
refusal of the graph becomes an error at the place of the node or connection
that caused it.

@d Read the document of a project
@{def read_project(document, library):
    """The project described by a project document (a Located value)."""
    version = document.field("version").choice(1, 2)
    document.only("version", "scenes", *(["timeline"] if version == 2 else []))
    items = document.field("scenes").items()
    if not items:
        document.field("scenes").fail("a project has at least one scene, its root")
    scenes = None
    for index, item in enumerate(items):
        item.only("name", "parent", "nodes", "connections")
        name, parent = item.field("name"), item.field("parent", None)
        if index == 0:
            if parent.value is not None:
                parent.fail("the first scene is the root and has no parent")
            scenes = SceneGraph(name.text())
            scene = scenes.root
        else:
            try:
                scene = scenes.create(name.text(), scenes.find(parent.text()))
            except SceneError as error:
                item.fail(str(error))
        read_graph(item, scene.graph, library)
    located = document.field("timeline", None)
    timeline = None if located.value is None else read_timeline(located, scenes)
    return Project(library, scenes, timeline)


@<Read the nodes and connections of a scene@>@| read_project read_graph @}

A node's type must be in the library, and its inputs must be parameters of
that type.  Each value goes through the parameter's \texttt{check} at its own
place, so the message reads
\begin{quote}\raggedright
\texttt{demo.json: scenes[2].nodes[5].inputs.radius: expected a number, got 'big'}
\end{quote}

@d Read the nodes and connections of a scene
@{def read_graph(item, graph, library):
    """Add the nodes and connections of a located scene document to graph."""
    for located in item.field("nodes", []).items():
        located.only("id", "type", "position", "inputs", "animation")
        kind = located.field("type")
        if not isinstance(kind.value, str) or kind.value not in library:
            kind.fail(f"unknown node type {shown(kind.value)}")
        definition = library[kind.value]
        values = {}
        for name, value in located.field("inputs", {}).entries():
            if name not in (entry.name for entry in definition.parameters):
                value.fail(f"node type '{definition.id}' has no parameter '{name}'")
            values[name] = value.check(definition.input(name).check)
        position = [x.number() for x in located.field("position", [0, 0]).items()]
        curves = read_curves(located.field("animation", {}), definition)
        try:
            graph.add_node(definition, values, position, located.field("id").text(),
                           curves=curves)
        except GraphError as error:
            located.fail(str(error))
    for located in item.field("connections", []).items():
        located.only("from", "to", "input")
        try:
            graph.connect(*(located.field(k).text() for k in ("from", "to", "input")))
        except GraphError as error:
            located.fail(str(error))@}

\section{Writing files atomically}
\label{sec:atomic-writes}

A project file is the user's work.  If QDE stopped in the middle of saving,
because the disk was full or the power failed, a file written in place would
be half old and half new, and both versions would be lost.  Every file that
QDE writes, a project, a picture, a frame of a film or a table of
measurements, is therefore written by one function, \texttt{write\_file}.
It writes the new content to a temporary file in the same folder, flushes it
to the disk, moves it over the old file with \texttt{os.replace}, which POSIX
performs as one step, and flushes the folder, so that the rename itself
survives a power failure.  Until the rename the old file is intact; after it
the new one is complete.  If anything fails on the way, the temporary file
is removed, the old file is untouched, and the error names the user's path,
not the temporary one.  The new file keeps the permissions of the old one.

Some targets are not files to replace.  A symbolic link is followed, so
that the file it points to gets the new content and the link stays a link.
A folder, a FIFO or a device is refused: replacing \texttt{/dev/null} by a
regular file, as root may, would break the machine.  A temporary file holds
the number of the process that writes it; one left behind by a process that
was killed is removed by the next write beside it.

@o qde/storage/files.py
@{# Tangled from chapters/scenes.w: edit the chapter, not this file.
"""Writing files atomically: the one way in which QDE writes a file."""

import csv
import errno
import glob
import io
import os
import stat
import tempfile
from pathlib import Path


class FileWriteError(OSError):
    """A file that could not be written; the message names the user's path."""


@<Write a file atomically@>


@<Find the mode of the target and refuse a target that is not a file@>


@<Remove the temporary files of killed writers@>


def write_csv(path, rows):
    """Write rows (the first one the header) as a CSV file, atomically."""
    table = io.StringIO(newline="")
    csv.writer(table).writerows(rows)
    write_file(path, table.getvalue())@| FileWriteError write_csv @}

@d Write a file atomically
@{def write_file(path, data):
    """Write data (bytes, or text as UTF-8) to path; the old file stays until the new
    one is complete. FileWriteError names path."""
    path = Path(path)
    data = data.encode("utf-8") if isinstance(data, str) else bytes(data)
    target = path.resolve() if path.is_symlink() else path
    try:
        mode = _mode_of(target)
        _remove_stale(target)
        handle, temporary = tempfile.mkstemp(prefix=f".{target.name}.{os.getpid()}.",
                                             suffix=".tmp", dir=target.parent)
    except OSError as problem:
        raise FileWriteError(f"{path}: cannot be written: {_why(problem)}") from None
    try:
        @<Write the temporary file, flush it and put it in the target's place@>
    except BaseException as problem:
        Path(temporary).unlink(missing_ok=True)
        if isinstance(problem, OSError):
            raise FileWriteError(f"{path}: cannot be written: {_why(problem)}") from None
        raise@| write_file @}

The content reaches the disk before the rename, and the rename reaches it
before the function returns.

@d Write the temporary file, flush it and put it in the target's place
@{with os.fdopen(handle, "wb") as file:
    file.write(data)
    file.flush()
    os.fsync(file.fileno())
os.chmod(temporary, mode)
os.replace(temporary, target)
_sync_folder(target.parent)@}

A new file gets the permissions that the user's umask gives; an existing
one keeps its own, and must be a regular file.

@d Find the mode of the target and refuse a target that is not a file
@{def _mode_of(target):
    try:
        status = target.stat()
    except FileNotFoundError:
        umask = os.umask(0)
        os.umask(umask)
        return 0o666 & ~umask
    if not stat.S_ISREG(status.st_mode):
        raise OSError(errno.EINVAL, "it is not a regular file")
    return stat.S_IMODE(status.st_mode)


def _sync_folder(folder):
    descriptor = os.open(folder, os.O_RDONLY)
    try:
        os.fsync(descriptor)
    finally:
        os.close(descriptor)


def _why(problem):
    return problem.strerror or str(problem)@}

@d Remove the temporary files of killed writers
@{def _remove_stale(target):
    """Remove the temporary files beside target of processes that no longer run."""
    for stale in target.parent.glob(f".{glob.escape(target.name)}.*.tmp"):
        owner = stale.name[len(target.name) + 2:].split(".")[0]
        if owner.isdigit() and not _running(int(owner)):
            stale.unlink(missing_ok=True)


def _running(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        pass
    return True@}

The tests try each kind of target and each way of failing: a link, a
folder, a FIFO, a device, a file-size limit that stops the write half way
(which is what a full disk does), and a temporary file left by a killed
process.

@o tests/test_writing_files.py
@{# Tangled from chapters/scenes.w: edit the chapter, not this file.
"""write_file: links followed, odd targets refused, failures leave the old file."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

from qde.storage.files import FileWriteError, write_file


@<Test the order of the writes and the targets that are refused@>


@<Test writes that fail half way and writers that were killed@>@}

@d Test the order of the writes and the targets that are refused
@{def test_the_content_is_on_the_disk_before_the_rename_and_the_rename_after(
        tmp_path, monkeypatch):
    calls, target = [], tmp_path / "work.json"
    real_fsync, real_replace = os.fsync, os.replace

    def fsync(descriptor):
        calls.append(("fsync", os.path.isdir(f"/proc/self/fd/{descriptor}")))
        real_fsync(descriptor)

    def replace(source, destination):
        calls.append(("replace", Path(source).parent == tmp_path, Path(destination).name))
        real_replace(source, destination)
    monkeypatch.setattr(os, "fsync", fsync)
    monkeypatch.setattr(os, "replace", replace)
    write_file(target, "{}")
    assert calls == [("fsync", False), ("replace", True, "work.json"), ("fsync", True)]


def test_a_link_is_followed_and_stays_a_link(tmp_path):
    (tmp_path / "real.txt").write_text("old")
    os.symlink("real.txt", tmp_path / "link.txt")
    write_file(tmp_path / "link.txt", "new")
    assert os.path.islink(tmp_path / "link.txt")
    assert (tmp_path / "real.txt").read_text() == "new"


@@pytest.mark.parametrize("make", [os.mkdir, os.mkfifo])
def test_a_folder_or_a_fifo_is_refused_and_kept(tmp_path, make):
    target = tmp_path / "odd"
    make(target)
    with pytest.raises(FileWriteError, match=f"{target}: cannot be written: "
                       "it is not a regular file"):
        write_file(target, b"data")
    assert os.listdir(tmp_path) == ["odd"]


def test_a_device_is_refused():
    with pytest.raises(FileWriteError, match="/dev/full: .*not a regular file"):
        write_file("/dev/full", b"data")@}

@d Test writes that fail half way and writers that were killed
@{def test_a_write_stopped_half_way_names_the_path_and_keeps_the_old_file(tmp_path):
    target = tmp_path / "big.bin"
    target.write_bytes(b"old")
    script = ("import resource, sys\n"
              "resource.setrlimit(resource.RLIMIT_FSIZE, (1000, 1000))\n"
              "from qde.storage.files import write_file, FileWriteError\n"
              "try:\n    write_file(sys.argv[1], bytes(5000))\n"
              "except FileWriteError as e:\n    print(e)\n")
    done = subprocess.run([sys.executable, "-c", script, str(target)],
                          capture_output=True, text=True, env=os.environ)
    assert done.stdout.startswith(f"{target}: cannot be written: File too large")
    assert target.read_bytes() == b"old" and os.listdir(tmp_path) == ["big.bin"]


def test_the_temporary_file_of_a_killed_writer_is_removed_by_the_next(tmp_path):
    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"],
                          capture_output=True, text=True).stdout.strip()
    stale = tmp_path / f".film.json.{dead}.abc.tmp"
    mine = tmp_path / f".film.json.{os.getpid()}.xyz.tmp"
    stale.write_text("half")
    mine.write_text("in progress")
    write_file(tmp_path / "film.json", "{}")
    assert sorted(os.listdir(tmp_path)) == sorted(["film.json", mine.name])@}

A document is JSON text written with \texttt{write\_file}.  The text is
made before anything is opened, so a value that cannot be written as JSON
leaves no trace at all.

@d Write a document to a file atomically
@{def write_document(path, value, error=DocumentError):
    """Write value as JSON to path; the old file stays until the new one is whole."""
    text = json.dumps(value, indent=2, ensure_ascii=False) + "\n"
    try:
        write_file(path, text)
    except FileWriteError as problem:
        raise error(str(problem)) from None@| write_document @}

\section{Hostile files}
\label{sec:hostile-files}

A project file may come from anywhere, and the loader must answer every one
of them with a project or with one \texttt{ProjectError} that names the
place, never with another exception.  The checks that make this true sit
where each value is read: numbers that single precision holds, whole numbers
that the shader's floats hold exactly, names that print, a version that is
the number~1 or~2 and not \texttt{true} or \texttt{1.0}, and the two ways in
which Python's JSON reader refuses valid JSON, very long integers and very
deep nesting.  The tests below try each of these, and then a fuzzer made
with Hypothesis \cite{hypothesis} mutates the demo project: it
replaces a value somewhere in the file by another (of any JSON type,
including huge numbers, NaN, odd text and deep nesting) or removes a field,
and the loader must give a project or a \texttt{ProjectError} within a
second for each.

@o tests/test_hostile_files.py
@{# Tangled from chapters/scenes.w: edit the chapter, not this file.
"""Hostile project files: each gives a project or one ProjectError naming the place."""

import copy
import json
import re
from pathlib import Path

import numpy
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from qde.render import sample_map  # first: EGL
import qde
from qde.compiler import compile_scene
from qde.model import NodeLibrary, Project, ProjectError, load_project

LIBRARY = NodeLibrary.load()
DEMO = json.loads((Path(qde.__file__).parent / "projects" / "demo.json").read_text())


@<Test the numbers, names and versions that a project file may hold@>


@<Mutate the demo project and load it@>


@<Test that a shared node is evaluated once@>@}

@d Test the numbers, names and versions that a project file may hold
@{def node_input(document, value, name="radius"):
    document["scenes"][0]["nodes"][2]["inputs"][name] = value
    return "scenes[0].nodes[2].inputs." + name


TEXTS = [
    (lambda d: node_input(d, 10 ** 401), "expected a finite number within ±3.4e38"),
    (lambda d: node_input(d, 1e39), "within ±3.4e38, got 1e+39"),
    (lambda d: d.update(version=True), "version: expected one of 1, 2, got True"),
    (lambda d: d.update(version=1.0), "version: expected one of 1, 2, got 1.0"),
    (lambda d: d["scenes"][1].update(name="Intro\nOutro"), "expected a printable text"),
    (lambda d: d["scenes"][1].update(name="\u200b"), "expected a printable text"),
    (lambda d: d["scenes"][1].update(name="A\x00"), "expected a printable text"),
    (lambda d: d["scenes"][1].update(name="\ud800"), "expected a printable text"),
]


@@pytest.mark.parametrize("spoil, message", TEXTS)
def test_a_bad_value_is_refused_at_its_place(tmp_path, spoil, message):
    document = copy.deepcopy(DEMO)
    spoil(document)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(document), encoding="utf-8", errors="surrogatepass")
    with pytest.raises(ProjectError, match=message.replace("+", r"\+")):
        load_project(path, LIBRARY)


DIRECTIONS = [(definition.id, entry) for definition in LIBRARY
              for entry in definition.parameters if entry.direction]


@@pytest.mark.parametrize("kind, entry", DIRECTIONS, ids=[k for k, _ in DIRECTIONS])
def test_a_zero_direction_is_refused(kind, entry):
    assert {k for k, _ in DIRECTIONS} >= {"plane", "rotate", "camera",
                                          "directional_light"}
    for tiny in (0.0, 1e-30):
        with pytest.raises(ValueError, match="expected a direction, longer than 1e-6"):
            entry.check([tiny] * entry.size)


@@pytest.mark.parametrize("text, message", [
    ('{"version": 1, "scenes": [' + "1" * 5000 + "]}", "limit"),
    ("[" * 100000 + "]" * 100000, "nests lists and objects too deeply")])
def test_json_that_python_refuses_is_one_error_naming_the_file(tmp_path, text,
                                                                 message):
    path = tmp_path / "deep.json"
    path.write_text(text)
    with pytest.raises(ProjectError, match=f"deep.json: .*{message}"):
        load_project(path, LIBRARY)@}

@d Mutate the demo project and load it
@{LEAVES = st.one_of(
    st.none(), st.booleans(), st.integers(), st.integers(-10 ** 500, 10 ** 500),
    st.floats(allow_nan=True, allow_infinity=True), st.text(max_size=12),
    st.just("\ud800"), st.just([[[[[[[[[[]]]]]]]]]]))
VALUES = st.recursive(LEAVES, lambda inner: st.lists(inner, max_size=3)
                      | st.dictionaries(st.text(max_size=8), inner, max_size=3),
                      max_leaves=6)


def places(value, path=()):
    """Every place in a JSON value, as a path of keys and indices."""
    yield path
    items = value.items() if isinstance(value, dict) else enumerate(value) \
        if isinstance(value, list) else ()
    for key, inner in items:
        yield from places(inner, path + (key,))


PLACES = [place for place in places(DEMO) if place]


@@settings(max_examples=60, deadline=1000,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@@given(st.sampled_from(PLACES), VALUES, st.booleans())
def test_a_mutated_project_loads_or_is_refused_with_a_project_error(tmp_path, place,
                                                                    value, remove):
    document = copy.deepcopy(DEMO)
    *above, last = place
    holder = document
    for key in above:
        holder = holder[key]
    if remove and isinstance(holder, dict):
        del holder[last]
    else:
        holder[last] = value
    path = tmp_path / "mutated.json"
    path.write_text(json.dumps(document), encoding="utf-8", errors="surrogatepass")
    try:
        load_project(path, LIBRARY)
    except ProjectError:
        pass@}

A graph may also be hostile by its shape alone.  Twenty unions stacked so
that each takes the one below it into both inputs, a \emph{diamond}, and a
\emph{braid} of twenty levels of two unions that each take both unions of
the level below, ask for the node at the bottom $2^{20}$ times if every
call is made.  The test compiles both and checks that the program calls
each value function at most twice (section~\ref{sec:sharing} says why
twice) and grows linearly with the levels, and that the GL map still equals
the numpy map, which evaluates shared nodes once too.

@d Test that a shared node is evaluated once
@{def stacked(levels, braid):
    """A sphere under levels of unions: one per level (diamond) or two (braid)."""
    project = Project(LIBRARY)
    graph = project.scenes.root.graph
    graph.add_node(LIBRARY["output"], node_id="out")
    below = [graph.add_node(LIBRARY["sphere"], node_id="ball").id] * 2
    for level in range(levels):
        made = [graph.add_node(LIBRARY["union"], node_id=f"u{level}_{side}").id
                for side in range(2 if braid else 1)]
        for union in made:
            graph.connect(below[0], union, "a")
            graph.connect(below[-1], union, "b")
        below = made * (1 if braid else 2)
    graph.connect(below[0], "out", "shape")
    return compile_scene(project.scenes.root)


@@pytest.mark.parametrize("braid", [False, True], ids=["diamond", "braid"])
def test_a_shared_node_is_evaluated_once_per_point(braid):
    small, large = stacked(10, braid), stacked(20, braid)
    for function in set(re.findall(r"vec2 (qde_v\d+)\(", large.glsl)):
        assert large.glsl.count(function + "(") <= 3
    assert len(large.glsl) < 2.2 * len(small.glsl)
    points = numpy.random.default_rng(7).uniform(-2.0, 2.0, (64, 3))
    expected = numpy.linalg.norm(points, axis=1) - 1.0
    assert numpy.allclose(large.evaluate(points)[:, 0], expected)
    assert numpy.allclose(sample_map(large, points)[:, 0], expected, atol=1e-5)@}

Size is a hostile input too.  The benchmark \texttt{python -m
qde.bench.loading} (run by \texttt{make bench}) writes three projects of
$10^4$ elements each, a chain of translations, a flat tree of scenes and a
scene with that many lights, and measures the median time of three loads of
each, and of compiling the chain, into \texttt{build/bench/loading.csv}
with the columns \texttt{case,elements,load\_s,compile\_s,machine}.  With
the tables that the graph (chapter~\ref{chap:node-graph}) and the scene
graph keep, each change of a graph costs time in proportion to what it
touches, not to the whole graph, and the CSV file has the times.

@o qde/bench/loading.py
@{# Tangled from chapters/scenes.w: edit the chapter, not this file.
"""python -m qde.bench.loading: load and compile times of projects of 10^4 elements."""

import json
import statistics
import tempfile
import time
from pathlib import Path

from qde.bench.machine import processor
from qde.compiler import compile_scene
from qde.model import load_project
from qde.storage.files import write_csv

SIZE = 10_000


@<Make the large projects of the loading benchmark@>


def main():
    """Time loading (and compiling) each large project; write loading.csv."""
    rows = []
    with tempfile.TemporaryDirectory() as folder:
        for case, document in large_projects().items():
            path = Path(folder) / f"{case}.json"
            path.write_text(json.dumps(document))
            loads, compiles = [], []
            for _ in range(3):
                start = time.perf_counter()
                project = load_project(path)
                loads.append(time.perf_counter() - start)
                start = time.perf_counter()
                compile_scene(project.scenes.root)
                compiles.append(time.perf_counter() - start)
            rows.append([case, SIZE, f"{statistics.median(loads):.3f}",
                         f"{statistics.median(compiles):.3f}", processor()])
            print(f"{case}: load {rows[-1][2]} s, compile {rows[-1][3]} s")
    out = Path("build/bench/loading.csv")
    out.parent.mkdir(parents=True, exist_ok=True)
    write_csv(out, [["case", "elements", "load_s", "compile_s", "machine"], *rows])


if __name__ == "__main__":
    main()@}

@d Make the large projects of the loading benchmark
@{def large_projects():
    """Three project documents: a chain of translations, many scenes, many lights."""
    chain = [{"id": "out", "type": "output"}, {"id": "t0", "type": "sphere"}]
    chain += [{"id": f"t{i}", "type": "translate",
               "inputs": {"offset": [0.0, 0.001, 0.0]}} for i in range(1, SIZE)]
    links = [{"from": f"t{i - 1}", "to": f"t{i}", "input": "shape"}
             for i in range(1, SIZE)]
    links.append({"from": f"t{SIZE - 1}", "to": "out", "input": "shape"})
    lights = [{"id": "out", "type": "output"}]
    lights += [{"id": f"l{i}", "type": "point_light"} for i in range(SIZE)]
    lit = [{"from": f"l{i}", "to": "out", "input": "lights"} for i in range(SIZE)]
    scenes = [{"name": f"S{i}", "parent": "Main"} for i in range(SIZE)]

    def project(root, more=()):
        return {"version": 2, "scenes": [{"name": "Main", **root}, *more]}
    return {"chain": project({"nodes": chain, "connections": links}),
            "scenes": project({}, scenes),
            "lights": project({"nodes": lights, "connections": lit})}@}

\section{The tests of scenes and projects}
\label{sec:scenes-tests}

The tests of this section hold the scene graph and the project file to
the rules of the chapter: the root stays, a refused change of the tree
changes nothing, a saved project loads as it was and saves to the same
text, and a bad file is refused with the one line that names the file
and the place.  They need no window and no GL.

@o tests/test_scenes.py
@{# Tangled from chapters/scenes.w: edit the chapter, not this file.
"""Scenes, the scene graph and project files: an undeletable root, refused changes
that change nothing, files that come back as they were saved, errors that name the
place, and writes that are atomic."""

import json
import os

import pytest

from qde.model import (NodeLibrary, Project, ProjectError, SceneChange, SceneError,
                       SceneGraph, load_project,
                       save_project)

LIBRARY = NodeLibrary.load()


@<Read a scene graph as names and parents in the order of the tree@>


@<Test that scenes are created, renamed, moved and deleted with their subtree@>


@<Test that a refused change of the scene graph changes nothing@>


@<Make a small project and read what it holds@>


@<Test that a saved project loads as it was and saves to the same text@>


@<Spoil one place of a saved project file@>


@<Test that a bad project file is refused naming the file and the place@>


@<Test that a failed save leaves the old file and writes nothing@>@}

A scene graph is compared as the list of its scenes with the names of
their parents, in the order of the tree.

@d Read a scene graph as names and parents in the order of the tree
@{def tree(scenes):
    """The scene graph as (name, parent name) pairs in the order of the tree."""
    return [(scene.name, scene.parent.name if scene.parent else None)
            for scene in scenes]@}

Scenes are created, renamed, moved before others and below others, and
deleted with the scenes below them; each change is announced once, in
order, and a scene is found by its name.  A deleted scene, and every
scene that was below it, is no longer part of the project, so that a
panel that still holds one cannot rename a scene that the user no longer
sees.

@d Test that scenes are created, renamed, moved and deleted with their subtree
@{def test_scenes_are_created_renamed_reordered_and_deleted():
    scenes, changes = SceneGraph("Main"), []
    scenes.changed.connect(changes.append)
    intro, middle = scenes.create("Intro"), scenes.create("Middle")
    detail = scenes.create("Detail", parent=middle)
    scenes.rename(intro, "Opening")
    scenes.move(middle, 0)
    assert tree(scenes) == [("Main", None), ("Middle", "Main"), ("Detail", "Middle"),
                            ("Opening", "Main")]
    scenes.move(detail, 1, parent=scenes.root)
    assert tree(scenes) == [("Main", None), ("Middle", "Main"), ("Detail", "Main"),
                            ("Opening", "Main")]
    scenes.delete(middle)
    assert tree(scenes) == [("Main", None), ("Detail", "Main"), ("Opening", "Main")]
    assert [change.kind for change in changes] == (
        ["created"] * 3 + ["renamed", "moved", "moved", "deleted"])
    assert changes[-1] == SceneChange("deleted", middle)
    assert scenes.find("Detail") is detail


def test_a_deleted_scene_and_the_scenes_below_it_are_no_longer_part_of_the_project():
    scenes = SceneGraph()
    intro = scenes.create("Intro")
    detail = scenes.create("Detail", parent=intro)
    scenes.delete(intro)
    for gone in (intro, detail):
        with pytest.raises(SceneError, match="is not part of this project"):
            scenes.rename(gone, "Again")@}

Every change that the scene graph refuses is tried on the same small
tree: deleting or moving the root, a name that is taken (also with
spaces around it) or blank, a move below itself, an index out of range,
a scene of another project, and a name that no scene has.  Each is
refused with its message and leaves the tree and its observers as they
were.

@d Test that a refused change of the scene graph changes nothing
@{REFUSED = [
    (lambda s: s.delete(s.root), "the root scene cannot be deleted"),
    (lambda s: s.move(s.root, 0), "the root scene cannot be moved"),
    (lambda s: s.create("Intro"), "there is already a scene called 'Intro'"),
    (lambda s: s.rename(s.find("Intro"), " Main "),
     "there is already a scene called 'Main'"),
    (lambda s: s.create("   "),
     "a scene's name is a printable text that is not blank"),
    (lambda s: s.move(s.find("Intro"), 0, parent=s.find("Close-up")),
     "cannot move below itself"),
    (lambda s: s.move(s.find("Intro"), 0, parent=s.find("Intro")),
     "cannot move below itself"),
    (lambda s: s.move(s.find("Intro"), 5), "index 5 is outside 0..0"),
    (lambda s: s.delete(SceneGraph().root), "is not part of this project"),
    (lambda s: s.find("Outro"), "no scene called 'Outro'"),
]


@@pytest.mark.parametrize("action, message", REFUSED)
def test_a_refused_change_of_the_scene_graph_changes_nothing(action, message):
    scenes = SceneGraph("Main")
    intro = scenes.create("Intro")
    scenes.create("Close-up", parent=intro)
    scenes.create("Outro")
    scenes.delete(scenes.find("Outro"))
    before, changes = tree(scenes), []
    scenes.changed.connect(changes.append)
    with pytest.raises(SceneError, match=message):
        action(scenes)
    assert tree(scenes) == before and changes == []@}

A project made in code, with a repetition, a mirror, two lights and
three scenes, is the material of the file tests.  Its content is
compared as the scenes with their nodes, values, positions and
connections.

@d Make a small project and read what it holds
@{def demo_project():
    project = Project(LIBRARY, SceneGraph("Main"))
    graph = project.scenes.root.graph
    output = graph.add_node(LIBRARY["output"], position=(300, 0))
    sphere = graph.add_node(LIBRARY["sphere"], {"radius": 0.75})
    mirror = graph.add_node(LIBRARY["mirror"], {"mirror_z": True})
    polar = graph.add_node(LIBRARY["polar_repetition"], {"count": 7})
    graph.connect(sphere.id, mirror.id, "shape")
    graph.connect(mirror.id, polar.id, "shape")
    graph.connect(polar.id, output.id, "shape")
    for kind in ("directional_light", "point_light"):
        graph.connect(graph.add_node(LIBRARY[kind]).id, output.id, "lights")
    intro = project.scenes.create("Intro")
    project.scenes.create("Close-up", parent=intro)
    intro.graph.add_node(LIBRARY["camera"], {"fov_degrees": 30.0}, position=(5, 6))
    return project


def content(project):
    return [(scene.name, scene.parent.name if scene.parent else None,
             [(n.id, n.definition.id, n.values, n.position)
              for n in scene.graph.nodes],
             scene.graph.connections) for scene in project.scenes]@}

A saved project loads with the same content, its file holds every value
in the form of the example above, and saving the loaded project gives
the same text byte for byte: a project that is opened and saved without
a change does not change in version control.

@d Test that a saved project loads as it was and saves to the same text
@{def test_a_saved_project_loads_as_it_was(tmp_path):
    project, path = demo_project(), tmp_path / "demo.json"
    save_project(project, path)
    loaded = load_project(path, LIBRARY)
    assert content(loaded) == content(project)
    document = json.loads(path.read_text())
    assert document["scenes"][0]["nodes"][1] == {"id": "n2", "type": "sphere",
                                                 "position": [0.0, 0.0],
                                                  "inputs": {"radius": 0.75}}
    save_project(loaded, tmp_path / "again.json")
    assert (tmp_path / "again.json").read_text() == path.read_text()@}

Each mistake that a hand-edited file may hold is made in the saved demo
project, one at a time: a bad value, a fraction where a whole number is
needed, an unknown parameter, node type or field, a duplicate id, a bad
position, connections that the graph refuses, a parent that does not
exist, a scene name that is taken, a root with a parent, a version this
QDE does not know, and no scenes.

@d Spoil one place of a saved project file
@{def spoiled(path, change):
    """Save the demo project to path, change its document with change, and write it
    back."""
    save_project(demo_project(), path)
    document = json.loads(path.read_text())
    change(document)
    path.write_text(json.dumps(document))
    return path


BAD_PROJECTS = [
    @<List the mistakes in the nodes of a project file@>
    @<List the mistakes in the connections and scenes of a project file@>
]@}

The mistakes in the nodes are those of their values, their types and
their ids; each message names the node by its index in the file.

@d List the mistakes in the nodes of a project file
@{(lambda d: d["scenes"][0]["nodes"][1]["inputs"].update(radius="big"),
 "scenes[0].nodes[1].inputs.radius: expected a number, got 'big'"),
(lambda d: d["scenes"][0]["nodes"][3]["inputs"].update(count=2.5),
 "scenes[0].nodes[3].inputs.count: expected a whole number within ±16777216, "
 "got 2.5"),
(lambda d: d["scenes"][0]["nodes"][1]["inputs"].update(radus=1),
 "scenes[0].nodes[1].inputs.radus: node type 'sphere' has no parameter 'radus'"),
(lambda d: d["scenes"][0]["nodes"][1].update(type="blob"),
 "scenes[0].nodes[1].type: unknown node type 'blob'"),
(lambda d: d["scenes"][0]["nodes"][2].update(id="n1"),
 "scenes[0].nodes[2]: there is already a node n1"),
(lambda d: d["scenes"][0]["nodes"][2].update(position=[1, "left"]),
 "scenes[0].nodes[2].position[1]: expected a number, got 'left'"),@}

The mistakes in the connections are those that the graph refuses
(section~\ref{sec:graph-tests}), named by their index in the file; those
of the scenes and of the file itself follow.

@d List the mistakes in the connections and scenes of a project file
@{(lambda d: d["scenes"][0]["connections"].append({"from": "n3", "to": "n2",
                                                 "input": "radius"}),
 "scenes[0].connections[5]: n3 gives sdf, but n2.radius takes float"),
(lambda d: d["scenes"][0]["connections"].append({"from": "n1", "to": "n2",
                                                 "input": "radius"}),
 "scenes[0].connections[5]: n1 is an output node and has no output to connect"),
(lambda d: d["scenes"][0]["connections"].append({"from": "n4", "to": "n2",
                                                 "input": "shape"}),
 "scenes[0].connections[5]: n2: node type 'sphere' has no input 'shape'"),
(lambda d: d["scenes"][0]["connections"][0].update(to="n4"),
 "scenes[0].connections[1]: n4.shape takes one connection and already has one"),
(lambda d: d["scenes"][2].update(parent="Outro"),
 "scenes[2]: no scene called 'Outro'"),
(lambda d: d["scenes"][1].update(name="Main"),
 "scenes[1]: there is already a scene called 'Main'"),
(lambda d: d["scenes"][0].update(parent="Intro"),
 "scenes[0].parent: the first scene is the root and has no parent"),
(lambda d: d.update(version=3), "version: expected one of 1, 2, got 3"),
(lambda d: d.update(scenes=[]),
 "scenes: a project has at least one scene, its root"),
(lambda d: d.update(author="me"), "unknown field 'author'"),@}

Each spoiled file is refused with exactly one message: the path of the
file and then the place and the reason of the graph or the scene graph.
A file that is missing, or is not JSON, is named too, with the line and
column where the JSON goes wrong.

@d Test that a bad project file is refused naming the file and the place
@{@@pytest.mark.parametrize("change, message", BAD_PROJECTS)
def test_a_bad_project_file_is_refused_naming_file_and_place(tmp_path, change,
                                                             message):
    path = spoiled(tmp_path / "demo.json", change)
    with pytest.raises(ProjectError) as refusal:
        load_project(path, LIBRARY)
    assert str(refusal.value) == f"{path}: {message}"


def test_a_file_that_is_missing_or_not_json_is_named(tmp_path):
    with pytest.raises(ProjectError,
                       match=r"missing\.json: cannot be read: No such file"):
        load_project(tmp_path / "missing.json", LIBRARY)
    (tmp_path / "broken.json").write_text('{"version": 1,\n"scenes": [}')
    with pytest.raises(ProjectError, match=r"broken\.json: line 2, column 12: "):
        load_project(tmp_path / "broken.json", LIBRARY)@}

A save that fails at the last moment, when the new file replaces the old
one, leaves the old file as it was and no temporary file beside it; the
next save that succeeds keeps the file's permissions.  A value that
cannot be written as JSON writes nothing at all.

@d Test that a failed save leaves the old file and writes nothing
@{def test_a_failed_save_leaves_the_old_file_intact_and_no_temporary_file(tmp_path,
                                                                        monkeypatch):
    path = tmp_path / "demo.json"
    save_project(demo_project(), path)
    os.chmod(path, 0o640)
    old = path.read_bytes()
    changed = demo_project()
    changed.scenes.rename(changed.scenes.find("Intro"), "Prologue")

    def power_failure(source, target):
        raise OSError(28, "No space left on device")
    monkeypatch.setattr(os, "replace", power_failure)
    with pytest.raises(ProjectError,
                       match=r"demo\.json: cannot be written: "
                             r"No space left on device"):
        save_project(changed, path)
    monkeypatch.undo()
    assert path.read_bytes() == old
    assert sorted(p.name for p in tmp_path.iterdir()) == ["demo.json"]
    save_project(changed, path)
    assert "Prologue" in path.read_text() and os.stat(path).st_mode & 0o777 == 0o640
    assert sorted(p.name for p in tmp_path.iterdir()) == ["demo.json"]


def test_a_value_that_is_not_json_writes_nothing(tmp_path):
    from qde.storage import write_document
    with pytest.raises(TypeError):
        write_document(tmp_path / "odd.json", {"value": object()})
    assert list(tmp_path.iterdir()) == []@}
