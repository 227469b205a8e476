\chapter{Introduction}
\label{chap:introduction}

\section{What QDE is}

QDE is a tool for modelling, composing and rendering real-time computer
graphics.  Its scenes are not made of triangles but of \emph{signed distance
functions}: a solid is described by a function $f\colon\mathbb{R}^3\to\mathbb{R}$
whose value at a point is the distance to the solid's surface, negative inside
and positive outside.  A sphere of radius $r$ around the origin is
$f(\mathbf{p}) = \lVert\mathbf{p}\rVert - r$; the union of two solids is the
minimum of their functions; moving a solid by $\mathbf{t}$ is evaluating its
function at $\mathbf{p}-\mathbf{t}$.  A handful of such rules, combined, give
surprisingly rich shapes: rounded machinery, endless colonnades, soft organic
blends.  The demoscene has made whole films this way, in programs of a few
kilobytes \cite{quilez-sdf}.

Such a function is drawn by \emph{sphere tracing} \cite{hart-sphere-tracing}.
For each pixel a ray leaves the camera; since no surface is nearer than
$f(\mathbf{p})$, the ray may safely advance by that distance, evaluate $f$
again, advance again, and so on until the distance is tiny (a hit) or the ray
has gone too far (a miss).  The whole image is one fragment shader run once
per pixel, and modern graphics hardware runs it in real time.

QDE is to have two faces.  The \emph{editor} is where a scene is built: a node
graph whose nodes are primitives, operations, transforms, materials, lights and
a camera; a scene graph that organises scenes into a tree; and a time line that
sequences them.  The \emph{player} shows the finished work on its own, without
the editor.  This document builds what both of them stand on: the model of
scenes and node graphs, the compiler that turns a node graph into a shader,
and the renderer that runs it, on screen or headless, together with the
reference renderer and the measurements that check it; then the editor
itself, which \texttt{make run} starts on the bundled demo project; and
last the time line, the animation curves and the player, which plays a
film in a window or exports it as frames or a video
(chapters~\ref{chap:curves} to~\ref{chap:player}).  Effects such as bloom,
colour grading, a vignette and film grain finish the picture
(chapter~\ref{chap:post-processing}), and a scene can also leave QDE
altogether, as one Shadertoy shader (chapter~\ref{chap:shadertoy}).

\section{The problem}

The usual way of writing a signed-distance scene is one large fragment
shader, written by hand.  The scene's distance function is a deeply nested
expression of \texttt{min}, \texttt{max} and primitive calls; the camera,
lights and materials are constants scattered through the code; every change is
an edit of the source, followed by a recompile and a look at the result.  This
works for the author of a four-kilobyte intro.  It does not work for an artist
who wants to move a light with a slider, nor for a team that wants to reuse a
column from one scene in the next, nor for anyone who wants to know whether
the picture on the screen is \emph{right}: a hand-written shader has no model
that could be checked against anything.

QDE therefore keeps the scene as data and the shader as a product of that
data.  The node graph is the model; the shader is generated from it, and only
from the part of it that the output actually uses (``model only what a scene
needs'').  Parameters that the user changes interactively become uniforms, so
that dragging a slider re-uploads a few numbers instead of recompiling the
program.  And because the same graph can be evaluated a second way, by numpy
on the processor in double precision, every image the graphics card produces
can be compared with a reference image computed independently.  That
comparison is what lets us speak about speed and accuracy in numbers rather
than impressions: how many steps a ray needs, how far an image is from the
converged one, and which tracing options buy speed without visible error.

\section{Where QDE comes from}

QDE goes back to a master thesis of 2017, which designed the system: its
components, its layers, the format of its node definitions and the behaviour
of its editor.  The implementation that accompanied the thesis stopped short
of the central step: it never compiled a node graph into a shader.  This
document takes the design up again and carries it through.  Where we keep a
decision of the original design we say so; where we depart from it, for
example by refusing executable code in node definition files, we say why.

\section{One frame, from a file to its pixels}
\label{sec:one-frame}

Before any of its parts, here is the whole of QDE at work, as the command
\texttt{python -m qde.render} runs it to turn the demo project into the
picture below.  Its heart, shortened, is seven lines
(section~\ref{sec:render-cli}):

\begin{center}
\begin{minipage}{0.86\textwidth}
\begin{verbatim}
scenes = load_project(arguments.project).scenes
scene = scenes.find(arguments.scene)
compiled = SceneAnimation(scene).at(arguments.time)
headless_context()
renderer = Renderer(constant_parameters=True)
renderer.set_scene(compiled)
renderer.render(width, height, tracing=tracing).save_png(arguments.output)
\end{verbatim}
\end{minipage}
\end{center}

\begin{center}
\includegraphics[width=0.62\textwidth]{demo.png}\\
\small The frame these lines make of the demo project (chapter~\ref{chap:demo}).
\end{center}

\emph{Load.}  The project file is JSON: scenes in a tree, each a node graph
of nodes with values and the connections between them, and a time line.
Reading it checks every field once, where it is read, and names the place
of a mistake (chapter~\ref{chap:scenes}); the kinds of nodes are not built
into the program but read from definition files (chapters~\ref{chap:node-definitions}
and~\ref{chap:node-library}).

\emph{Compile.}  The compiler walks the graph from its output node and
writes one GLSL function per node that the output reaches, each node's
definition supplying its own text; what depends on the graph's shape alone,
the \emph{topology}, is kept apart from the values, so that a value edit
recompiles nothing (chapter~\ref{chap:compiler}).  Binding the values at
the requested time evaluates the animation curves
(chapter~\ref{chap:timeline}) and, once per frame on the processor, what
the nodes derive from their values: Lipschitz factors, and the boxes that
tell a repetition how many cells it must look at
(section~\ref{sec:bounds}).

\emph{Render.}  The renderer links the compiled map into a fragment shader
around the sphere tracer and draws one triangle that covers the screen
(chapter~\ref{chap:rendering}): each pixel's ray steps by the map's distance,
over-relaxed where that is safe (section~\ref{sec:sphere-tracing}), and a hit
is shaded with soft shadows, ambient occlusion and fog
(section~\ref{sec:shading}); effects such as bloom then run as passes over
the float image (chapter~\ref{chap:post-processing}).  A second renderer in
numpy does the same without a graphics card and is the reference that the
first is measured against (chapter~\ref{chap:reference}).

\emph{Save.}  The frame is read back, encoded and written as a PNG, through
one function that writes every file of QDE: beside its target, synced and
renamed into place, so that a failure leaves the old file as it was
(section~\ref{sec:atomic-writes}).

The editor (chapters~\ref{chap:application} to~\ref{chap:animation-editor})
runs the same path many times a second, with the parameters as uniforms so
that a drag compiles nothing, and the player (chapter~\ref{chap:player})
runs it once per frame of a film.

\section{How to read this document}

This document is a \emph{literate program} \cite{knuth-literate}.  The code of
QDE is split into fragments, each introduced by the prose that explains it;
the tool \texttt{nuweb} (in QDE's own compatible implementation) extracts the
fragments into the Python packages, shader templates and data files that run,
and also typesets this document from the same sources.  A fragment's name is a
short sentence saying what it does; where a fragment uses another, the name
appears in angle brackets with the page number of its definition, and each
fragment lists where it is defined and where it is used.  The indices at the
end list every file, fragment and identifier.

Chapter~\ref{chap:architecture} lays out the architecture: the components and
the layers they live in.  Chapter~\ref{chap:building} explains how the document
and the program are built from the same sources.  The chapters after them
follow the data: from the small foundation and the node definitions, through
the node graph, scenes and the node library, to the compiler, the renderer,
the reference renderer and the demo project.  Three chapters then measure
and test the renderer: its speed against its error, its behaviour on the
hard cases where sphere tracing is known to go wrong, and the tests that
hold every node and shading term against values derived by hand, with the
table of plausible bugs that they must catch.  The chapters after them build
the editor: the application layer of commands and undo
(chapter~\ref{chap:application}), the main window
(chapter~\ref{chap:editor}) and its panels; then the animation curves, the
time line and their editors, the player, the post-processing effects and
the export to Shadertoy.

A first reading may skip the building of the document
(chapter~\ref{chap:building}), the three chapters of measurements and tests
(chapters~\ref{chap:speed}, \ref{chap:hard-cases} and~\ref{chap:testing}),
whose results the other chapters quote where they need them, the sections
on how each chapter's code is tested, and the appendix
(chapter~\ref{chap:boilerplate}), which holds the imports and other
boilerplate.
