\chapter{Building QDE}
\label{chap:building}

QDE's sources are this document.  Two operations turn them into something
else: \emph{tangling} extracts the code into files that Python and the
graphics driver can read, and \emph{weaving} turns the whole into the LaTeX
text you are reading.  Both are done by \texttt{nuweb} \cite{briggs-nuweb};
one Makefile drives them, together with the tests, the benchmarks and the
typesetting.

\section{The web}

The master document \texttt{src.w} holds almost nothing itself.  It includes
the chapters, one file each under \texttt{chapters/}, in the order in which
they are best read, followed by the bibliography, the appendix and the
indices.  A chapter is LaTeX text interleaved with \emph{scraps} of code.  A
scrap either defines an output file,
\begin{quote}
\verb|@@o qde/model/graph.py|
\end{quote}
or a named fragment,
\begin{quote}
\verb|@@d Refuse a connection that would close a cycle|
\end{quote}
and its body, between \verb|@@{| and \verb|@@}|, may use other fragments by
name:
\begin{quote}
\verb|@@<Refuse a connection that would close a cycle@@>|
\end{quote}
Definitions
of the same name are joined in the order they appear, so a chapter can add to
a fragment that an earlier chapter started.  When a file is written, every
use is replaced by the fragment's text, and every line of that text after the
first is indented to the column at which the use stood.  This is what makes
the scheme work for Python, whose blocks are made by indentation: a fragment
used inside a method body comes out indented as a method body.

Two rules of nuweb matter for Python in particular.  The character
\verb|@@| starts every nuweb command, so a decorator or the matrix product
must be written \verb|@@@@| in a scrap.  And a fragment whose text ends with
a line break, used on a line of its own, leaves behind a line holding only
the indentation.  QDE's fragments therefore end without a final line break,
and \texttt{make test} fails when a tangled Python file contains a line of
blanks only.

A tangled file says where it comes from.  Every Python file, the two
shaders and \texttt{pyproject.toml} begin with a comment naming the
chapter whose scrap writes them, and that the chapter, not the file, is
what to edit; a comment is not a statement, so a module's docstring stays
its first statement.  JSON has no comments: the node definitions and the
bundled projects say where they come from only in the index of files at the
end of this document.

\section{QDE's own nuweb}

The real \texttt{nuweb} is a C program that is not packaged for the systems
QDE is built on.  QDE therefore carries its own implementation,
\texttt{tools/nuweb.py}: a single Python script that uses only the standard
library.  It is not part of this web (it has to exist before the web can be
tangled) but it is written to be read, and its docstring explains how it
works.  It is held byte for byte to nuweb 1.60 by a corpus of 71 cases
recorded from the real program, which \texttt{make test} runs: the same
flags, the same tangled files, the same woven LaTeX, the same messages and
the same exit codes.

It implements all of nuweb 1.60 that concerns LaTeX: output files and
fragments with their flags (\verb|-d -i -t -cc -c+ -cp|), big scraps,
verbatim, paragraph and math scraps, quoted fragments (\verb|@@q|), scraps
and fragment uses in the running text, abbreviated names, parameters with
all four kinds of argument and the old argument form
\verb|@@<name@@(a@@,b@@)@@>|, block comments (\verb|@@c|), labels
(\verb|@@x|), the change of the escape character (\verb|@@r|), sectors
(\verb|@@s|, \verb|@@S|) with their global fragments and identifiers
(\verb|@@d+|, \verb|@@<+|, \verb|@@+|, \verb|@@-|), declared uses
(\verb|@@*|), the three indices, page references with letters read from the
\texttt{.aux} file, and every command-line flag.  Where nuweb's two passes
over the web disagree, the tool follows both: a pair \verb|@@{ @@}| inside
a scrap is a pair of braces in the tangled file, but the woven scrap ends at
the inner \verb|@@}|, as in nuweb.  Its messages, fatal ones included, use
nuweb's wording; only a file that cannot be written gets a message of its
own, which names the reason.  Fragments may nest as deeply as memory allows:
the expansion keeps its own stack instead of using Python's, so a chain of
5{,}000 fragments is as good as one of five.  Not implemented is nuweb's
HTML output (for webs named \texttt{.hw}), which QDE does not use.

In five places the tool deliberately does better than nuweb 1.60; the corpus
leaves these cases out, because what nuweb does there is a defect that no
user wants.
\begin{itemize}
\item A missing output folder is created.  nuweb warns that it cannot rename
  its temporary file, leaves the temporary file behind and writes nothing,
  which breaks the first build of a fresh checkout.
\item A tangled line may be as long as it likes.  nuweb stops once a line
  reaches column 501, a limit of its fixed buffers that generated data
  tables easily exceed.
\item Non-ASCII fragment names are accepted where a fragment is used, as they
  are where it is defined.  nuweb accepts them in \verb|@@d| but stops on
  them in \verb|@@<...@@>|, so such a fragment could be defined but never
  used.
\item Windows line ends (CRLF) are read as line ends.  nuweb keeps the
  carriage return in fragment names, so that a definition written on such a
  line never matches its uses.
\item An identifier is found wherever it is used.  nuweb keeps a scrap's text
  in blocks of 1{,}024 bytes and reads past the end of a block when it looks
  at the character before a possible use, so a use that begins exactly at a
  block boundary goes missing from the index, depending on where the scrap
  happens to start.
\end{itemize}

Like nuweb, it writes each output file to a temporary file first and replaces
the old file only when the bytes differ.  An unchanged file keeps its
modification time, so tangling after no change rewrites nothing, and a fatal
error in the web never leaves a half-written file behind.

\section{The Makefile}

Everything is built by one Makefile at the top of the repository.

\begin{center}
\begin{tabular}{@@{}lp{0.7\textwidth}@@{}}
\toprule
Target & What it does \\
\midrule
\texttt{make setup} & Installs the Debian packages that QDE needs (TeX, Mesa
  with EGL, Xvfb) when run as root, or prints the exact \texttt{apt-get}
  command otherwise; creates \texttt{.venv} with the pinned Python packages of
  \texttt{requirements.txt}.  A second run does nothing. \\
\texttt{make tangle} & Makes the folders of the web's output files, then
  writes the code into \texttt{build/}: the package \texttt{build/qde},
  importable with \texttt{PYTHONPATH=build}. \\
\texttt{make test} & Setup and tangle, then checks the tangled code
  (\texttt{compileall}, no indentation-only lines, no fragment name defined
  twice, which nuweb would silently join), runs the tests with pytest
  and the nuweb conformance corpus of \texttt{../shared}; a checkout without
  it says so in one line and skips the corpus. \\
\texttt{make pdf} & Weaves \texttt{build/src.tex} and runs \texttt{pdflatex}
  on \texttt{thesis.tex} until the cross-references settle:
  \texttt{build/thesis.pdf}. \\
\texttt{make run} & Setup and tangle, then starts QDE. \\
\texttt{make bench} & Runs the benchmarks; their tables land in
  \texttt{build/bench/}. \\
\texttt{make mutate} & Mutation testing
  (Section~\ref{sec:mutation}): applies each plausible bug of a table to a
  copy of \texttt{build/} and runs the tests that cover it; every bug must
  make a test fail. \\
\texttt{make clean} & Removes \texttt{build/}. \\
\bottomrule
\end{tabular}
\end{center}

Every target runs the project's own tool, \texttt{tools/nuweb.py}, but any
nuweb~1.60 will do: \texttt{make NUWEB=nuweb tangle} and \texttt{make
NUWEB=nuweb pdf} use the stock program.  Stock nuweb writes an output file
only into a folder that exists, so \texttt{make tangle} first makes the
folders that the \texttt{@@o} lines of the web name.

Weaving needs more than one pass.  nuweb writes page numbers into its
cross-references (``fragment defined on page 12''), and it learns them from
the \texttt{.aux} file that the previous LaTeX run left.  The document around
the woven text, \texttt{thesis.tex}, includes it with \verb|\include{src}|, so
that LaTeX writes the woven text's labels into a file of their own,
\texttt{build/src.aux}, which is where nuweb looks.  \texttt{make pdf}
alternates weaving and typesetting until nuweb no longer asks for another run
and LaTeX reports no changed or undefined references; five rounds are allowed.

\section{Adding a chapter}

A new part of QDE is a new chapter:
\begin{enumerate}
\item Create \texttt{chapters/NAME.w}, starting with \verb|\chapter{...}| and
  a paragraph that says what problem the chapter solves.
\item Include it in \texttt{src.w} with \verb|@@i chapters/NAME.w| at the place
  in the story where a reader needs it.
\item Write prose first, then short fragments (rarely more than 25 lines) whose
  names are sentences.  State the formula a fragment implements above it.
  Put imports and other boilerplate into the appendix, not into the story.
\item End the chapter with a section ``The tests of \ldots'' that writes
  them as \verb|@@o tests/test_NAME.py|, in fragments named for what each
  checks; they are tangled into \texttt{build/tests}, which
  \texttt{make test} runs.  Each source the
  chapter cites gets a bibliography entry in one of the files
  \texttt{chapters/bib-*.tex}.
\item Run \texttt{make test} and \texttt{make pdf}, and read the chapter in the
  PDF as a reader would.
\end{enumerate}
