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
the player two thin shells around the same core.  A test,
\texttt{tests/test\_architecture.py}, reads every tangled module and fails when
a module imports from a layer above its own, when the domain imports Qt or
OpenGL, or when any module but the editor's one door to Qt,
\texttt{qde.editor.qt} (section~\ref{sec:qt-door}), imports PyQt.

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
