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
\csname @@@@input\endcsname bench/targets_table.tex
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
would lower the wait after a topology edit, but costs the frame more than
it saves the wait (Section~\ref{sec:compile-map-once}), and the tracer
keeps its six copies.  The hand-written shader of
Chapter~\ref{chap:handwritten} is the yardstick: what a skilled author gets
for the same picture with none of QDE's generality.

Table~\ref{tab:levers} puts the levers side by side, each as the ratio of
two frame rates timed in turns within one run of its benchmark: the frame
rate with the lever over the frame rate without it.  Above one the lever
pays on this machine.

\begin{table}[t]
\centering
\begin{tabular}{@@{}lllr@@{}}
\toprule
Lever & Scene & Benchmark & Ratio \\
\midrule
\csname @@@@input\endcsname bench/levers_table.tex
\bottomrule
\end{tabular}
\caption{What each lever buys: frame rate with it over frame rate without it,
both timed in one run of the named benchmark on \targetsMachine{}.}
\label{tab:levers}
\end{table}

Three findings shape QDE's defaults.  Compiling values in pays most, for
the parameters and again for the options, which is why the player and the
command line compile everything in and the editor everything but what the
user is editing.  A repetition whose shape fits its cell evaluates one
copy of it instead of eight; what that buys a frame depends on the
repetition's share of the map, small in the demo.  And the bounding volumes of Chapter~\ref{chap:bounds} lower
the frame rate on llvmpipe, whose vector lanes run both sides of a branch
unless all of them agree; they stay off by default and are kept for the
graphics cards on which a skipped branch is work not done.  What stays out
of reach on this machine is said in the table of targets: the hand-written
shader's frame rate, the wait after a topology edit, and a city of five
hundred primitives at five frames per second.  Each needs a map that costs
less per evaluation than QDE's general one, or a driver that compiles and
branches as a graphics card's does.

\section{The targets}

Each target is read from the table of the benchmark that measures it, in
the same run; \texttt{qde.bench.targets} runs last and gathers them.  A
target is met when its value is at least its target, or, for a time, at
most. The compile of 500 reachable nodes is the driver's time for the
program with the values as constants, the program that the player and,
since Section~\ref{sec:specialise}, the editor build; a program with
uniform values takes several times as long (Section~\ref{sec:compile-benchmark}).

@o qde/bench/targets.py
@{# Tangled from chapters/interactive-speed.w: edit the chapter, not this file.
"""python -m qde.bench.targets: the targets of interactive speed, gathered from the
tables of the other benchmarks of the same run into build/bench/targets.csv."""

@<Import for the targets of interactive speed@>

BENCH = Path(qde.__file__).resolve().parent.parent / "bench"


@<Read a benchmark's table by its first column@>


@<Compute each target from the table that measures it@>


@<Compute what each lever buys@>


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
            float(compile_edit["compile_500_reachable_constant_ms"]["value"]),
    }, accurate


def met(name, value, target, unit, accurate=True):
    """Whether a value meets its target: a time at most, anything else at least."""
    if name == "player_vs_handwritten" and not accurate:
        return False
    return value <= target if unit == "ms" else value >= target@}

Each lever is the quotient of two rows of one table.

@d Compute what each lever buys
@{LEVERS = (("parameters compiled in", "demo", "specialise", "constant", "uniform"),
          ("options compiled in", "demo", "specialise", "player", "constant"),
          ("options compiled in", "board", "specialise", "board/player",
           "board/constant"),
          ("editing values as uniforms", "demo", "specialise", "editor", "player"),
          ("one cell, not eight", "demo", "handwritten", "qde_player",
           "qde_player_eight_cells"),
          ("bounds on unions", "board", "bounds", "board/1", "board/0"),
          ("bounds on unions", "city", "bounds", "city/1", "city/0"),
          ("no shadow rays", "demo", "handwritten", "qde_player_no_shadows",
           "qde_player"),
          ("no ambient occlusion", "demo", "handwritten", "qde_player_no_occlusion",
           "qde_player"))


def lever_rows():
    """(lever, scene, benchmark, ratio of the frame rates with and without it)."""
    tables = {"specialise": table("specialise"), "handwritten": table("handwritten"),
              "bounds": table("bounds", key=lambda row: f"{row['scene']}/"
                                                        f"{row['bounds']}")}
    return [(lever, scene, name, float(tables[name][with_it]["fps_median"])
             / float(tables[name][without]["fps_median"]))
            for lever, scene, name, with_it, without in LEVERS]@| LEVERS lever_rows @}

The table names each target by the name it has in
\texttt{targets.csv}, says in a few words what it measures, and gives the
value with as many digits as the noise of this machine allows.

@d Write the targets as a table and for the text
@{WHAT = {"player_vs_handwritten": "player against the hand-written shader",
        "editor_vs_player": "editor with a node selected against player",
        "board_speedup": "board: player against options as uniforms",
        "big_scene_fps_320x180": "city of 557 primitives, frames/s",
        "topology_edit_demo_ms": "demo: topology edit to first frame",
        "compile_500_reachable_ms": "500 reachable nodes: new program built"}


def main():
    try:
        (values, accurate), levers = measured(), lever_rows()
    except MissingMeasurement as error:
        print(f"qde.bench.targets: {error}", file=sys.stderr)
        return 1
    rows, lines, commands = [["name", "value", "target", "unit"]], [], [
        f"\\newcommand{{\\targetsMachine}}{{{processor()}, {os.cpu_count()} cores}}"]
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
    write_file(BENCH / "levers_table.tex", "".join(
        f"{lever} & {scene} & \\texttt{{{name}}} & {ratio:.2f} \\\\\n"
        for lever, scene, name, ratio in levers))
    for name, value, target, unit in rows[1:]:
        print(f"{name:28} {value:>10} {unit:5} target {target}")
    return 0@| WHAT @}

\section{The tests of the targets}

The targets are arithmetic on tables, and the tests check the arithmetic
on tables written for them: a target computed from the right rows, a time
met when it is short enough and a rate when it is high enough, the ratio
against the hand-written shader refused when QDE's picture is the less
accurate, and a missing row named rather than guessed.

@o tests/test_targets.py
@{# Tangled from chapters/interactive-speed.w: edit the chapter, not this file.
"""The targets of interactive speed, computed from tables written for the tests."""

import pytest

from qde.bench import targets

TABLES = {
    "handwritten": ["shader,fps_median,psnr_db", "handwritten,10,41", "qde_player,8,46",
                    "qde_player_eight_cells,7,46", "qde_player_no_shadows,12,25",
                    "qde_player_no_occlusion,9,38"],
    "specialise": ["path,fps_median", "uniform,2", "constant,8", "player,10",
                   "editor,9", "board/constant,3", "board/player,4"],
    "bounds": ["scene,width,height,bounds,fps_median", "board,640,360,0,4",
               "board,640,360,1,3", "city,320,180,0,2", "city,320,180,1,1"],
    "compile_edit": ["name,value,unit", "topology_edit_demo_ms,140,ms",
                     "compile_500_reachable_constant_ms,2500,ms"]}


@<Write the tables of the tests and compute their targets@>
@}

@d Write the tables of the tests and compute their targets
@{@@pytest.fixture
def tables(tmp_path, monkeypatch):
    for name, lines in TABLES.items():
        (tmp_path / f"{name}.csv").write_text("\n".join(lines) + "\n")
    monkeypatch.setattr(targets, "BENCH", tmp_path)
    return tmp_path


def test_each_target_comes_from_its_rows(tables):
    values, accurate = targets.measured()
    assert values == {"player_vs_handwritten": 0.8, "editor_vs_player": 0.9,
                      "board_speedup": 4 / 3, "big_scene_fps_320x180": 2.0,
                      "topology_edit_demo_ms": 140.0,
                      "compile_500_reachable_ms": 2500.0}
    assert accurate
    assert targets.met("topology_edit_demo_ms", 140.0, 150.0, "ms")
    assert not targets.met("compile_500_reachable_ms", 2500.0, 2000.0, "ms")
    assert targets.met("editor_vs_player", 0.9, 0.8, "ratio")
    assert not targets.met("player_vs_handwritten", 1.2, 1.0, "ratio", accurate=False)
    ratios = {lever + "/" + scene: ratio for lever, scene, _, ratio
              in targets.lever_rows()}
    assert ratios["one cell, not eight/demo"] == 8 / 7


def test_a_run_writes_every_target_and_a_missing_row_is_named(tables, capsys):
    assert targets.main() == 0
    rows = (tables / "targets.csv").read_text().splitlines()
    assert [row.split(",")[0] for row in rows[1:]] == [t[0] for t in targets.TARGETS]
    (tables / "specialise.csv").write_text("path,fps_median\nplayer,10\n")
    assert targets.main() == 1
    assert "specialise.csv: no row 'editor'" in capsys.readouterr().err@}
