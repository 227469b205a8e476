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
the reference renderer and the demo project.  Two chapters then measure
the renderer: its speed against its error, and its behaviour on the hard cases
where sphere tracing is known to go wrong.  The last chapters build the
editor: the application layer of commands and undo
(chapter~\ref{chap:application}), the main window
(chapter~\ref{chap:editor}) and its panels.
