% QDE: the master document of the literate program.
% Tangle:  python3 tools/nuweb.py -t -p build src.w   (make tangle)
% Weave:   python3 tools/nuweb.py -r -o -p build src.w (make pdf, through thesis.tex)
% Chapters are included in reading order; each one is a self-contained part of the story.

@i chapters/introduction.w
@i chapters/architecture.w
@i chapters/building.w
@i chapters/foundation.w
@i chapters/node-definitions.w
@i chapters/node-graph.w
@i chapters/scenes.w
@i chapters/node-library.w
@i chapters/compiler.w
@i chapters/rendering.w
@i chapters/bounds.w
@i chapters/reference-renderer.w
@i chapters/demo-project.w
@i chapters/speed-and-error.w
@i chapters/hard-cases.w
@i chapters/handwritten.w
@i chapters/interactive-speed.w
@i chapters/testing.w
@i chapters/application.w
@i chapters/editor.w
@i chapters/panels.w
@i chapters/graph-view.w
@i chapters/render-view.w
@i chapters/curves.w
@i chapters/timeline.w
@i chapters/animation-editor.w
@i chapters/player.w
@i chapters/post-processing.w
@i chapters/shadertoy.w

% One bibliography for the whole thesis; each part of the story brings its own entries.
\begin{thebibliography}{99}
\addcontentsline{toc}{chapter}{\bibname}
\InputIfFileExists{chapters/bib-intro.tex}{}{}
\InputIfFileExists{chapters/bib-model.tex}{}{}
\InputIfFileExists{chapters/bib-render.tex}{}{}
\InputIfFileExists{chapters/bib-compile.tex}{}{}
\InputIfFileExists{chapters/bib-bounds.tex}{}{}
\InputIfFileExists{chapters/bib-speed.tex}{}{}
\InputIfFileExists{chapters/bib-hard.tex}{}{}
\InputIfFileExists{chapters/bib-testing.tex}{}{}
\InputIfFileExists{chapters/bib-editor.tex}{}{}
\InputIfFileExists{chapters/bib-animation-editor.tex}{}{}
\InputIfFileExists{chapters/bib-curves.tex}{}{}
\InputIfFileExists{chapters/bib-player.tex}{}{}
\InputIfFileExists{chapters/bib-post.tex}{}{}
\InputIfFileExists{chapters/bib-shadertoy.tex}{}{}
\end{thebibliography}

\appendix
\chapter{Boilerplate}
\label{chap:boilerplate}
This appendix gathers what a reader of the story does not need at first:
the files that make folders into Python packages, the imports at the top of
each module, and other code that says nothing new about QDE.

@i chapters/appendix-architecture.w
@i chapters/appendix-model.w
@i chapters/appendix-render.w
@i chapters/appendix-bounds.w
@i chapters/appendix-speed.w
@i chapters/appendix-handwritten.w
@i chapters/appendix-interactive-speed.w
@i chapters/appendix-testing.w
@i chapters/appendix-application.w
@i chapters/appendix-editor.w
@i chapters/appendix-panels.w
@i chapters/appendix-graph-view.w
@i chapters/appendix-render-view.w
@i chapters/appendix-curves.w
@i chapters/appendix-timeline.w
@i chapters/appendix-animation-editor.w
@i chapters/appendix-player.w
@i chapters/appendix-post-processing.w
@i chapters/appendix-shadertoy.w

\chapter{Indices}
\label{chap:indices}
\section*{Files}
Every file that tangling writes into \texttt{build/}, with the fragments that
define it.

@f

\section*{Fragments}
Every fragment, with the page of its definition and the pages that use it.

@m

\section*{Identifiers}
The names that the fragments define, with the pages where they are defined
(underlined) and used.

@u
