\chapter{Architecture}
\label{chap:architecture}

A tool that is to grow for years needs a shape that tells each new piece of
code where it belongs.  QDE takes its shape from the 2017 design: a small set
of components, each with one responsibility, arranged in layers whose
dependencies point in one direction only.

\section{Components}

The original design names the components that a tool of this kind needs
(its Table~6), among them the scene graph, the node graph and the
parameters; the application around them is an editor and a standalone
player.  The table below maps these, and the components QDE adds, onto its
Python packages.

\begin{center}
\begin{tabular}{@@{}p{0.22\textwidth}p{0.47\textwidth}p{0.23\textwidth}@@{}}
\toprule
Component & Responsibility & Package \\
\midrule
Node definitions & Describe one kind of node: its inputs, outputs, parameters and
  its code, as a data file. & \texttt{qde.model} \\
Node graph & The nodes of one scene and the connections between them; a
  directed acyclic graph. & \texttt{qde.model} \\
Scene graph & The tree of scenes of a project, with its root scene. &
  \texttt{qde.model} \\
Parameters & The values of the nodes' inputs, edited by the user and
  uploaded as uniforms. & \texttt{qde.model} \\
Compiler & Turns a node graph into GLSL and into a numpy evaluator. &
  \texttt{qde.compiler} \\
Renderer & Runs the generated shader by sphere tracing, on screen or
  headless. & \texttt{qde.render} \\
Project files & Read and write JSON documents safely; the project format itself
  belongs to the model. & \texttt{qde.storage} \\
Application & The open document, undoable commands, clipboard and recovery. &
  \texttt{qde.app} \\
Editor & The application in which scenes are built. & \texttt{qde.editor} \\
Time line & Clips of scenes in time, curves of animated parameters. &
  \texttt{qde.model} \\
Player & Shows a finished project on its own, or exports it. &
  \texttt{qde.player} \\
\bottomrule
\end{tabular}
\end{center}

Two things have changed against the original.  The compiler is a component of
its own: the original implementation never reached it, and it is the heart of
the system.  And the node definitions hold no executable Python: the original
format embedded code in its definition files, which made every downloaded node
a program with the user's rights.  QDE's definitions are data, checked against
a schema when they are loaded (chapter~\ref{chap:node-definitions}).

\section{Layers}

The components are arranged in five layers (the original's Table~7).  Each
layer may use the layers below it, not only the one directly below: the layers
are \emph{relaxed} \cite{larman-uml}.  No layer uses a layer above it.

\begin{center}
\begin{tabular}{@@{}lll@@{}}
\toprule
Layer & What lives there & Packages \\
\midrule
User interface & windows, views, widgets & \texttt{qde.editor}, \texttt{qde.player} \\
Application & documents, commands, front ends & \texttt{qde.app}, \texttt{qde.bench}, \\
  & & \texttt{\_\_main\_\_} \\
Domain & the model and the compiler; pure Python and numpy &
  \texttt{qde.model}, \texttt{qde.compiler} \\
Technical services & OpenGL, files & \texttt{qde.render}, \texttt{qde.storage} \\
Foundation & small value types, change signals & \texttt{qde.foundation} \\
\bottomrule
\end{tabular}
\end{center}

Two kinds of module belong to the application layer although they live
inside other packages: a package's \texttt{\_\_main\_\_} module, which is its
command-line front end (\texttt{python -m qde.render} loads a project, compiles
it and renders it, and so uses every layer below), and the benchmarks of
\texttt{qde.bench}, which drive the compiler and the renderer as a user would.
The editor's command line (\texttt{python -m qde.editor}) and its benchmark
are the exception that proves the rule: they open the editor's window, so
they belong to the user interface, with the window.

The placement of the technical services \emph{below} the domain looks odd at
first: surely the renderer uses the model, not the other way round?  It does
use what the compiler makes of the model, but only through a small value, the
compiled scene, which the domain hands down.  The rule that matters most is
that the domain imports neither Qt nor OpenGL.  It keeps the model testable on
any machine, with no window and no graphics card, and it keeps the editor and
the player two thin shells around the same core.

\begin{figure}[t]
\centering
\includegraphics[width=0.9\textwidth]{figures/layers.pdf}
\caption{QDE's packages in their layers, with an arrow for every package
that imports from another.  The box \emph{front ends} holds the command
lines (\texttt{\_\_main\_\_} modules) of packages below the application
layer; today that is \texttt{qde.render}'s.  The arrows are read from the
tangled code by \texttt{qde.bench.layers} each time \texttt{make pdf} runs,
so the figure cannot drift from the code: every arrow points sideways
within a layer or down.}
\label{fig:layers}
\end{figure}

Figure~\ref{fig:layers} draws the packages and what they import.  The
figure and the tests of this chapter share one reading of the code: the
layer of each package, the layer of a module, and the modules that a module
imports.

@o qde/bench/layers.py
@{# Tangled from chapters/architecture.w: edit the chapter, not this file.
"""python -m qde.bench.layers [PATH]: QDE's packages in their layers and the imports
between them, read from the tangled code, drawn as chapter 'Architecture' shows them
(by default build/figures/layers.pdf)."""

@<Import for the layer figure@>

PACKAGE = Path(qde.__file__).parent
@<Give each package its layer@>


@<Read the modules of the package and what they import@>


@<Draw the packages in their layers with their imports@>


if __name__ == "__main__":
    sys.exit(main())
@}

The table of layers is the rule itself.  A package's \texttt{\_\_main\_\_}
module is its command line, a front end of the application layer, unless
the package is itself a part of the user interface (the editor's command
line opens the editor's window).

@d Give each package its layer
@{LAYERS = {"editor": 4, "player": 4, "app": 3, "bench": 3, "model": 2, "compiler": 2,
          "render": 1, "storage": 1, "foundation": 0}
LAYER_NAMES = ("foundation", "technical services", "domain", "application",
               "user interface")
FRONT_ENDS = "front ends"


def layer_of(module, path):
    """The layer of a dotted qde module name at path."""
    parts = module.split(".")
    if len(parts) < 2 or parts[1] not in LAYERS:
        return 0
    if path.name == "__main__.py" and module == ".".join(parts[:2]) + ".__main__":
        return max(LAYERS["app"], LAYERS[parts[1]])
    return LAYERS[parts[1]]


def box_of(module, path):
    """The box of the figure that a module belongs to: its package, or the front ends."""
    parts = module.split(".")
    if len(parts) < 2:
        return None
    if layer_of(module, path) != LAYERS.get(parts[1]):
        return FRONT_ENDS
    return parts[1]@| LAYERS LAYER_NAMES FRONT_ENDS layer_of box_of @}

A module's imports are read from its syntax tree, not by running it:
\texttt{import a.b} and \texttt{from a.b import c} both name the module
\texttt{a.b}; relative imports do not occur in QDE.

@d Read the modules of the package and what they import
@{def imported_modules(path):
    """The names of the modules that the Python file at path imports."""
    tree = ast.parse(path.read_text(), filename=str(path))
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            yield from (alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            yield node.module


def modules(package=PACKAGE):
    """(dotted name, path) of every module of the tangled package."""
    for path in sorted(package.rglob("*.py")):
        relative = path.relative_to(package.parent).with_suffix("")
        yield ".".join(part for part in relative.parts if part != "__init__"), path


def package_imports(package=PACKAGE):
    """The pairs (importer, imported) of the figure's boxes, one per pair."""
    pairs = set()
    for name, path in modules(package):
        importer = box_of(name, path)
        for target in imported_modules(path):
            imported = box_of(target, Path(target)) if target.startswith("qde.") else None
            if importer and imported and imported != importer:
                pairs.add((importer, imported))
    return sorted(pairs)@| imported_modules package_imports @}

The figure places each layer on a row of its own, the lowest at the
bottom, and each package at a fixed place on its row.  An arrow runs from a
package to each package it imports from, bent a little so that arrows
between the same rows do not lie on top of each other.

@d Draw the packages in their layers with their imports
@{PLACES = {"editor": 2.5, "player": 7.5, "app": 0.8, FRONT_ENDS: 5.0, "bench": 9.2,
          "model": 3.0, "compiler": 7.0, "render": 3.0, "storage": 7.0,
          "foundation": 5.0}


def place(box):
    """The centre of a box in the figure: its place on its layer's row."""
    layer = LAYERS["app"] if box == FRONT_ENDS else LAYERS[box]
    return PLACES[box], 1.4 * layer


def main(arguments=None):
    figure, axes = plt.subplots(figsize=(5.6, 3.6))
    for layer, name in enumerate(LAYER_NAMES):
        axes.text(-0.6, 1.4 * layer, name, ha="right", va="center", style="italic")
        axes.axhline(1.4 * layer - 0.7, color="0.85", linewidth=0.5)
    for box in PLACES:
        x, y = place(box)
        label = box if box == FRONT_ENDS else f"qde.{box}"
        axes.text(x, y, label, ha="center", va="center", zorder=4,
                  family="serif" if box == FRONT_ENDS else "monospace",
                  bbox={"boxstyle": "round,pad=0.35", "facecolor": "0.95",
                        "edgecolor": "0.3", "linewidth": 0.6})
    for importer, imported in package_imports():
        axes.annotate("", xy=place(imported), xytext=place(importer),
                      arrowprops={"arrowstyle": "-|>", "color": "0.35",
                                  "linewidth": 0.5, "shrinkA": 9, "shrinkB": 9,
                                  "connectionstyle": "arc3,rad=0.08"})
    axes.set_xlim(-2.6, 10.2)
    axes.set_ylim(-0.7, 1.4 * 4 + 0.7)
    axes.axis("off")
    save_figure(figure, figure_path(arguments, "layers.pdf"))
    return 0@}

\section{The tests of the layers}

The tests read every tangled module through the same functions as the
figure.  They fail when a module imports from a layer above its own, when
the domain or the foundation imports Qt or OpenGL, or when any module but
the editor's one door to Qt, \texttt{qde.editor.qt}
(section~\ref{sec:qt-door}), imports PyQt.  A fourth test shows that the
rule can fail at all: an upward import written into a file is found.

@o tests/test_architecture.py
@{# Tangled from chapters/architecture.w: edit the chapter, not this file.
"""The layer rule of chapter 'Architecture': imports point down only, and the domain
is free of Qt and OpenGL."""

from pathlib import Path

from qde.bench.layers import LAYERS, imported_modules, layer_of, modules

FORBIDDEN_IN_DOMAIN = ("PyQt5", "OpenGL")


@<Test that imports point down only and the domain needs no Qt or OpenGL@>


@<Test that the rule catches an upward import and only the door imports Qt@>
@}

@d Test that imports point down only and the domain needs no Qt or OpenGL
@{def test_imports_point_down_only():
    wrong = []
    for name, path in modules():
        own = layer_of(name, path)
        for target in imported_modules(path):
            theirs = layer_of(target, Path(target))
            if target.startswith("qde.") and theirs > own:
                wrong.append(f"{name} (layer {own}) imports {target} (layer {theirs})")
    assert not wrong, "\n".join(wrong)


def test_domain_needs_neither_qt_nor_opengl():
    wrong = []
    for name, path in modules():
        if layer_of(name, path) == LAYERS["model"] or name.startswith("qde.foundation"):
            wrong += [f"{name} imports {target}" for target in imported_modules(path)
                      if target.split(".")[0] in FORBIDDEN_IN_DOMAIN]
    assert not wrong, "\n".join(wrong)@}

@d Test that the rule catches an upward import and only the door imports Qt
@{def test_the_rule_catches_an_upward_import(tmp_path):
    upward = tmp_path / "signals.py"
    upward.write_text("import qde.render.context\n")
    assert layer_of("qde.foundation.signals", upward) < layer_of("qde.render.context",
                                                                  Path("x"))
    assert list(imported_modules(upward)) == ["qde.render.context"]


def test_only_the_qt_door_imports_qt():
    """The editor reaches Qt through qde.editor.qt alone, so a move to PyQt6 touches
    one file."""
    wrong = [f"{name} imports {target}" for name, path in modules()
             if name != "qde.editor.qt" for target in imported_modules(path)
             if target.split(".")[0] in ("PyQt5", "PyQt6")]
    assert not wrong, "\n".join(wrong)@}


\section{The package}

The top of the package says in its docstring what this chapter says; it holds
no code of its own.  Each subpackage is introduced by the chapter that
defines it.

@o qde/__init__.py
@{# Tangled from chapters/architecture.w: edit the chapter, not this file.
"""QDE: modelling, composing and rendering real-time graphics with distance functions.

Layers, each using only the layers below it:

- user interface: qde.editor, qde.player
- application: qde.app (documents, commands, undo, the Shadertoy export), qde.bench,
  and each package's __main__ (its command line)
- domain: qde.model (node definitions, node graph, scenes), qde.compiler
- technical services: qde.render (OpenGL, tracing and post-processing passes),
  qde.storage (JSON documents, .cube LUTs and atomic writes on disk)
- foundation: qde.foundation (value types, effect records, change signals)

The domain imports neither Qt nor OpenGL.
"""

__version__ = "0.1.0"@}
