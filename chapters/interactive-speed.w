\chapter{Interactive speed}
\label{chap:interactive-speed}

A user feels three speeds: the frame rate of the player, the frame rate of
the editor while a value is being dragged, and the wait between an edit
that changes the graph's shape and the first picture of it.  The chapters
before this one built the levers that move them; this chapter states the
targets that QDE sets itself, measures each of them in the run of
\texttt{make bench} that made this document, and says which it meets.

\input{bench/targets_numbers.tex}

\begin{table}[t]
\centering
\begin{tabular}{@@{}llrrl@@{}}
\toprule
Target & What it measures & Value & Target & Met \\
\midrule
\input{bench/targets_table.tex}
\bottomrule
\end{tabular}
\caption{The six targets of interactive speed, as \texttt{make bench} measured
them on \targetsMachine{} (llvmpipe, no GPU), also written to
\texttt{build/bench/targets.csv}.  Ratios compare configurations timed in
turns within one run.}
\label{tab:targets}
\end{table}

\section{The cost of a frame}
\label{sec:cost-model}

The time of a frame is close to the number of evaluations of the map per
pixel times the cost of one evaluation, times the pixels.  A pixel costs
its primary steps $s_p$, the steps $s_s$ of its shadow rays, and, where its
ray hits, four evaluations for the normal and five for ambient occlusion:
\[
  E = s_p + s_s + 9\,h, \qquad h \in \{0, 1\}.
\]
Every lever of this book works on one factor.  Tracing with relaxation and
the shadow budget (Chapter~\ref{chap:speed}) lower $E$; compiling the
values in (Section~\ref{sec:specialise}), evaluating one cell of a
repetition where the shape fits (Section~\ref{sec:one-cell}) and skipping
the children of a union by their boxes (Chapter~\ref{chap:bounds}) lower the
cost of one evaluation; compiling the map into fewer places in the tracer
(Section~\ref{sec:compile-once}) lowers the wait after a topology edit,
not the frame.  The hand-written shader of
Chapter~\ref{chap:handwritten} is the yardstick: what a skilled author gets
for the same picture with none of QDE's generality.

\section{The targets}

Each target is read from the table of the benchmark that measures it, in
the same run; \texttt{qde.bench.targets} runs last and gathers them.  A
target is met when its value is at least its target, or, for a time, at
most.

@o qde/bench/targets.py
@{# Tangled from chapters/interactive-speed.w: edit the chapter, not this file.
"""python -m qde.bench.targets: the targets of interactive speed, gathered from the
tables of the other benchmarks of the same run into build/bench/targets.csv."""

@<Import for the targets of interactive speed@>

BENCH = Path(qde.__file__).resolve().parent.parent / "bench"


@<Read a benchmark's table by its first column@>


@<Compute each target from the table that measures it@>


@<Write the targets as a table and for the text@>


if __name__ == "__main__":
    sys.exit(main())
@}

A benchmark's table is a CSV file whose first column names a row.  A
missing file or row is an error that says which, so that a target can never
be computed from a stale or partial run.

@d Read a benchmark's table by its first column
@{class MissingMeasurement(Exception):
    """A table or a row that a target needs is not there."""


def table(name, key=None):
    """{row name: row} of build/bench/<name>.csv; key picks the row name from a row
    (by default its first column)."""
    path = BENCH / f"{name}.csv"
    try:
        with path.open(newline="") as file:
            rows = list(csv.DictReader(file))
    except OSError:
        raise MissingMeasurement(f"{path}: missing; run make bench") from None
    first = key or (lambda row: next(iter(row.values())))
    return Rows(path, {first(row): row for row in rows})


class Rows(dict):
    """The rows of one table, by name; a missing one is a MissingMeasurement."""

    def __init__(self, path, rows):
        super().__init__(rows)
        self.path = path

    def __missing__(self, name):
        raise MissingMeasurement(f"{self.path}: no row {name!r}")@| MissingMeasurement Rows @}

Each target names its table, its rows and how they combine.  The ratio
against the hand-written shader counts only at equal or better accuracy:
if QDE's picture were worse than the hand-written one, the ratio would
compare different things, and the target is then not met whatever the
frame rates say.

@d Compute each target from the table that measures it
@{TARGETS = (("player_vs_handwritten", 1.0, "ratio"), ("editor_vs_player", 0.8, "ratio"),
           ("board_speedup", 3.0, "ratio"), ("big_scene_fps_320x180", 5.0, "fps"),
           ("topology_edit_demo_ms", 150.0, "ms"),
           ("compile_500_reachable_ms", 2000.0, "ms"))


def measured():
    """{target name: value} from the tables of this run, and whether QDE's picture is
    at least as accurate as the hand-written shader's."""
    hand = table("handwritten")
    special = table("specialise")
    bounds = table("bounds", key=lambda row: f"{row['scene']}/{row['bounds']}")
    compile_edit = table("compile_edit")
    fps = lambda rows, name: float(rows[name]["fps_median"])  # noqa: E731
    accurate = (float(hand["qde_player"]["psnr_db"])
                >= float(hand["handwritten"]["psnr_db"]))
    return {
        "player_vs_handwritten": fps(hand, "qde_player") / fps(hand, "handwritten"),
        "editor_vs_player": fps(special, "editor") / fps(special, "player"),
        "board_speedup": fps(special, "board/player") / fps(special, "board/constant"),
        "big_scene_fps_320x180": fps(bounds, "city/0"),
        "topology_edit_demo_ms": float(compile_edit["topology_edit_demo_ms"]["value"]),
        "compile_500_reachable_ms":
            float(compile_edit["compile_500_reachable_ms"]["value"]),
    }, accurate


def met(name, value, target, unit, accurate=True):
    """Whether a value meets its target: a time at most, anything else at least."""
    if name == "player_vs_handwritten" and not accurate:
        return False
    return value <= target if unit == "ms" else value >= target@}

The table names each target by the name it has in
\texttt{targets.csv}, says in a few words what it measures, and gives the
value with as many digits as the noise of this machine allows.

@d Write the targets as a table and for the text
@{WHAT = {"player_vs_handwritten": "player against the hand-written shader",
        "editor_vs_player": "editor with a node selected against player",
        "board_speedup": "board: player against options as uniforms",
        "big_scene_fps_320x180": "city of 557 primitives, frames/s",
        "topology_edit_demo_ms": "demo: topology edit to first frame",
        "compile_500_reachable_ms": "500 reachable nodes: driver's compile"}


def main():
    try:
        values, accurate = measured()
    except MissingMeasurement as error:
        print(f"qde.bench.targets: {error}", file=sys.stderr)
        return 1
    rows, lines, commands = [["name", "value", "target", "unit"]], [], [
        f"\\newcommand{{\\targetsMachine}}{{{processor()}, {os.cpu_count()} cores}}",
        "\\newcommand{\\target}[2]{\\csname target:#1:#2\\endcsname}"]
    for name, target, unit in TARGETS:
        value, digits = values[name], 0 if unit == "ms" else 2
        verdict = "yes" if met(name, value, target, unit, accurate) else "no"
        relation = "$\\le$" if unit == "ms" else "$\\ge$"
        rows.append([name, f"{value:.3f}", f"{target:g}", unit])
        shown = name.replace("_", "\\_")
        lines.append(f"\\texttt{{{shown}}} & {WHAT[name]} & {value:.{digits}f} & "
                     f"{relation} {target:g} & {verdict} \\\\")
        for field, text in (("value", f"{value:.{digits}f}"), ("met", verdict)):
            commands.append(f"\\expandafter\\def\\csname target:{name}:{field}\\endcsname"
                            f"{{{text}}}")
    write_csv(BENCH / "targets.csv", rows)
    write_file(BENCH / "targets_table.tex", "\n".join(lines) + "\n")
    write_file(BENCH / "targets_numbers.tex", "\n".join(commands) + "\n")
    for name, value, target, unit in rows[1:]:
        print(f"{name:28} {value:>10} {unit:5} target {target}")
    return 0@| WHAT @}
