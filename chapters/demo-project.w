\chapter{The demo project}
\label{chap:demo}

QDE ships with one project, the \emph{demo}, which \texttt{make run} renders
while there is no editor, which the benchmarks time, and which the tests
compare between the GL renderer and the reference renderer. It is meant to
be looked at, and also to exercise every part of the renderer at once:
nine primitives of eight kinds (a ground plane, a sphere, a rounded box, a
torus, a capsule, a cylinder, a cone, a box, and a second sphere repeated
seven times), a smooth union, a limited repetition, rotations and
translations, six materials, a camera, and two lights, a warm point light and a cool
directional one, whose soft shadows cross each other on the ground.
Ambient occlusion darkens the creases where the objects stand on the
ground and where the dome meets its plinth.

\begin{center}
\includegraphics[width=0.9\textwidth]{demo.png}\\
\small The demo scene, rendered by \texttt{make run} at $640\times360$.
\end{center}

The project is a file of the format of Chapter~\ref{chap:scenes}, written
by hand. Its one scene, \texttt{Main}, is a node graph; the file lists the
nodes and then the connections. Node ids are names, so that an error
message (\texttt{scenes[0].nodes[9]...}) and the source map of the
compiled shader point at something a reader recognises. A node's
\texttt{position} places it in the editor's graph view; the columns below
read from left (primitives) to right (the output). Two smaller scenes
below the main one (Section~\ref{sec:demo-more-scenes}) show the node
types that the main scene does not use, so that the comparison of the two
renderers covers every node of the library.

\begin{figure}[t]
\centering
\includegraphics[width=0.92\textwidth]{figures/demo-graph.pdf}
\caption{The node graph of the demo's scene \texttt{Main}, each node where
its \texttt{position} puts it in the editor's graph view, with its id above
its type; every connection runs from a node's output on the right to an
input on the left of the node it feeds.  Primitives stand in the left
column, their moves and materials to the right of them, the joins and the
output at the right.  Drawn from the project file by \texttt{make pdf}
(\texttt{qde.bench.graph\_figure}).}
\label{fig:demo-graph}
\end{figure}

Figure~\ref{fig:demo-graph} shows the graph that the sections below build
piece by piece.  It is drawn from the loaded project, not from a copy of
it: the module reads the demo through the project format and draws every
node at its position and every connection between the nodes' sides.

@o qde/bench/graph_figure.py
@{# Tangled from chapters/demo-project.w: edit the chapter, not this file.
"""python -m qde.bench.graph_figure [PATH]: the node graph of the demo's scene Main as
the editor places it (by default build/figures/demo-graph.pdf)."""

import sys
from pathlib import Path

import qde
from qde.bench.plots import figure_path, plt, save_figure
from qde.model.project import load_project

DEMO = Path(qde.__file__).parent / "projects" / "demo.json"
WIDTH, HEIGHT = 128.0, 40.0


@<Draw a scene's nodes where the editor places them, joined by their connections@>


def main(arguments=None):
    figure, axes = plt.subplots(figsize=(6.3, 3.9))
    draw_graph(axes, load_project(DEMO).scenes.find("Main").graph)
    save_figure(figure, figure_path(arguments, "demo-graph.pdf"), pad=0.2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
@}

A node's position is the top left corner of its box in the graph view,
whose $y$ axis points down; the figure turns it upright.  A connection
leaves the middle of its source's right side and enters the left side of
its target, at the height of the input it feeds among the target's
inputs, so that the two shapes of a union arrive one above the other.

@d Draw a scene's nodes where the editor places them, joined by their connections
@{def draw_graph(axes, graph):
    """Draw graph's nodes as boxes at their positions and its connections as arrows."""
    corner = {node.id: node.position for node in graph.nodes}
    for node in graph.nodes:
        x, y = node.position
        axes.add_patch(plt.Rectangle((x, -y - HEIGHT), WIDTH, HEIGHT, zorder=2,
                                     facecolor="0.95", edgecolor="0.3", linewidth=0.5))
        axes.text(x + WIDTH / 2, -y - 0.36 * HEIGHT, node.id, ha="center", va="center",
                  fontsize=5.2, family="monospace", zorder=3)
        axes.text(x + WIDTH / 2, -y - 0.74 * HEIGHT, node.definition.name, ha="center",
                  va="center", fontsize=4.5, style="italic", color="0.35", zorder=3)
    for connection in graph.connections:
        ports = [port.name for port in graph.node(connection.target).definition.ports]
        share = (ports.index(connection.input) + 1) / (len(ports) + 1)
        (x0, y0), (x1, y1) = corner[connection.source], corner[connection.target]
        axes.annotate("", xy=(x1, -y1 - share * HEIGHT),
                      xytext=(x0 + WIDTH, -y0 - HEIGHT / 2),
                      arrowprops={"arrowstyle": "-|>", "color": "0.4", "linewidth": 0.5,
                                  "shrinkA": 0, "shrinkB": 0, "mutation_scale": 5})
    xs = [x for x, _ in corner.values()]
    ys = [y for _, y in corner.values()]
    axes.set_xlim(min(xs) - 10, max(xs) + WIDTH + 10)
    axes.set_ylim(-max(ys) - HEIGHT - 10, -min(ys) + 10)
    axes.set_aspect("equal")
    axes.axis("off")@| draw_graph @}


@o qde/projects/demo.json
@{{
  "version": 2,
  "timeline": @<Lay out the demo film's time line@>,
  "scenes": [
    {"name": "Main", "parent": null,
     "nodes": [
       @<Add the nodes of the demo's ground@>,
       @<Add the nodes of the demo's centrepiece@>,
       @<Add the nodes of the demo's ring and pill@>,
       @<Add the nodes of the demo's back row@>,
       @<Add the nodes of the demo's row of beads@>,
       @<Add the nodes that join the demo's shapes@>,
       @<Add the demo's camera, lights and output@>
     ],
     "connections": [
       @<Connect the demo's ground and centrepiece@>,
       @<Connect the demo's ring and pill@>,
       @<Connect the demo's back row@>,
       @<Connect the demo's row of beads@>,
       @<Join the demo's shapes@>,
       @<Connect the demo's camera and lights@>
     ]},
    @<Add the demo's scene of operations@>,
    @<Add the demo's scene of replications@>
  ]
}
@}

\section{The ground}

Everything stands on the plane $y = 0$, an exact distance. Its material is
a warm grey without much of a highlight, so that the shadows and the
ambient occlusion on it read clearly.

@d Add the nodes of the demo's ground
@{{"id": "ground", "type": "plane", "position": [0, 0],
 "inputs": {"normal": [0.0, 1.0, 0.0], "offset": 0.0}},
{"id": "ground_look", "type": "material", "position": [150, 0],
 "inputs": {"colour": [0.55, 0.52, 0.48], "specular": 0.05, "shininess": 8.0}}@}

\section{The centrepiece: a smooth union}

In the middle, a dome grows out of its plinth: a sphere of radius $0.62$
centred at height $0.95$, and a rounded box of half size
$(0.62, 0.32, 0.62)$ resting on the ground, joined by a smooth union with
$k = 0.3$ (Chapter~\ref{chap:node-library}), whose fillet is the soft
collar between the two. The smooth union is a bound, not an exact
distance, which the tracer handles as any other bound. A glossy
terracotta shows the highlight of the point light on the dome.

@d Add the nodes of the demo's centrepiece
@{{"id": "dome", "type": "sphere", "position": [0, 100], "inputs": {"radius": 0.62},
 "animation": @<Let the demo's dome breathe@>},
{"id": "dome_place", "type": "translate", "position": [150, 100],
 "inputs": {"offset": [0.0, 0.95, 0.0]}},
{"id": "plinth", "type": "rounded_box", "position": [0, 200],
 "inputs": {"half_size": [0.62, 0.32, 0.62], "radius": 0.08}},
{"id": "plinth_place", "type": "translate", "position": [150, 200],
 "inputs": {"offset": [0.0, 0.32, 0.0]}},
{"id": "blend", "type": "smooth_union", "position": [300, 150], "inputs": {"k": 0.3}},
{"id": "blend_look", "type": "material", "position": [450, 150],
 "inputs": {"colour": [0.78, 0.30, 0.16], "specular": 0.45, "shininess": 40.0}}@}

@d Connect the demo's ground and centrepiece
@{{"from": "ground", "to": "ground_look", "input": "shape"},
{"from": "dome", "to": "dome_place", "input": "shape"},
{"from": "plinth", "to": "plinth_place", "input": "shape"},
{"from": "dome_place", "to": "blend", "input": "a"},
{"from": "plinth_place", "to": "blend", "input": "b"},
{"from": "blend", "to": "blend_look", "input": "shape"}@}

\section{The ring and the pill}

To the right in front, a blue torus lies flat on the ground; to the left, a
golden capsule leans at $35^\circ$, turned about the $z$ axis before it is
moved into place (transforms apply to the shape they receive, so the order
of the chain is rotate, then translate). Both are exact distances.

@d Add the nodes of the demo's ring and pill
@{{"id": "ring", "type": "torus", "position": [0, 300],
 "inputs": {"major_radius": 0.5, "minor_radius": 0.15}},
{"id": "ring_place", "type": "translate", "position": [150, 300],
 "inputs": {"offset": [1.85, 0.15, 0.55]},
 "animation": @<Let the demo's ring hop@>},
{"id": "ring_look", "type": "material", "position": [300, 300],
 "inputs": {"colour": [0.16, 0.42, 0.78], "specular": 0.6, "shininess": 60.0}},
{"id": "pill", "type": "capsule", "position": [0, 400],
 "inputs": {"half_height": 0.45, "radius": 0.22}},
{"id": "pill_tilt", "type": "rotate", "position": [150, 400],
 "inputs": {"axis": [0.0, 0.0, 1.0], "angle": 35.0},
 "animation": @<Tilt the demo's pill@>},
{"id": "pill_place", "type": "translate", "position": [300, 400],
 "inputs": {"offset": [-1.75, 0.55, 0.6]}},
{"id": "pill_look", "type": "material", "position": [450, 400],
 "inputs": {"colour": [0.90, 0.68, 0.20], "specular": 0.7, "shininess": 80.0}}@}

@d Connect the demo's ring and pill
@{{"from": "ring", "to": "ring_place", "input": "shape"},
{"from": "ring_place", "to": "ring_look", "input": "shape"},
{"from": "pill", "to": "pill_tilt", "input": "shape"},
{"from": "pill_tilt", "to": "pill_place", "input": "shape"},
{"from": "pill_place", "to": "pill_look", "input": "shape"}@}

\section{The back row}

Behind the centrepiece, spread out so that the dome hides none of them
from the camera, stand a cylinder (back left), a box turned by $30^\circ$
about the vertical (back right) and a cone (right), united and given one
sea-green material: one material node colours a whole sub-graph.

@d Add the nodes of the demo's back row
@{{"id": "column", "type": "cylinder", "position": [0, 500],
 "inputs": {"radius": 0.28, "half_height": 0.55}},
{"id": "column_place", "type": "translate", "position": [150, 500],
 "inputs": {"offset": [-2.5, 0.55, -1.0]}},
{"id": "spike", "type": "cone", "position": [0, 600],
 "inputs": {"radius": 0.4, "height": 1.0}},
{"id": "spike_place", "type": "translate", "position": [150, 600],
 "inputs": {"offset": [2.3, 0.5, -1.0]}},
{"id": "crate", "type": "box", "position": [0, 700],
 "inputs": {"half_size": [0.25, 0.25, 0.25]}},
{"id": "crate_turn", "type": "rotate", "position": [150, 700],
 "inputs": {"axis": [0.0, 1.0, 0.0], "angle": 30.0}},
{"id": "crate_place", "type": "translate", "position": [300, 700],
 "inputs": {"offset": [0.9, 0.25, -2.3]}},
{"id": "back_row", "type": "union", "position": [450, 600], "inputs": {}},
{"id": "back_row_crate", "type": "union", "position": [600, 650], "inputs": {}},
{"id": "back_look", "type": "material", "position": [750, 650],
 "inputs": {"colour": [0.30, 0.62, 0.55], "specular": 0.35, "shininess": 24.0}}@}

@d Connect the demo's back row
@{{"from": "column", "to": "column_place", "input": "shape"},
{"from": "spike", "to": "spike_place", "input": "shape"},
{"from": "crate", "to": "crate_turn", "input": "shape"},
{"from": "crate_turn", "to": "crate_place", "input": "shape"},
{"from": "column_place", "to": "back_row", "input": "a"},
{"from": "spike_place", "to": "back_row", "input": "b"},
{"from": "back_row", "to": "back_row_crate", "input": "a"},
{"from": "crate_place", "to": "back_row_crate", "input": "b"},
{"from": "back_row_crate", "to": "back_look", "input": "shape"}@}

\section{A row of beads: repetition}

In front of everything lies a row of seven pearl-white beads: one sphere
of radius $0.16$, repeated by a limited repetition with spacing $0.55$
along $x$ and limits $(3, 0, 0)$, that is $2\cdot 3 + 1 = 7$ copies along
$x$ and one along $y$ and $z$ (Section~\ref{sec:repetition}). The graph holds
one sphere; the shader evaluates it at the nearest cells only.

@d Add the nodes of the demo's row of beads
@{{"id": "bead", "type": "sphere", "position": [0, 800], "inputs": {"radius": 0.16}},
{"id": "beads", "type": "limited_repetition", "position": [150, 800],
 "inputs": {"spacing": [0.55, 1.0, 1.0], "limit": [3.0, 0.0, 0.0]}},
{"id": "beads_place", "type": "translate", "position": [300, 800],
 "inputs": {"offset": [0.0, 0.16, 1.9]}},
{"id": "beads_look", "type": "material", "position": [450, 800],
 "inputs": {"colour": [0.85, 0.85, 0.82], "specular": 0.8, "shininess": 100.0}}@}

@d Connect the demo's row of beads
@{{"from": "bead", "to": "beads", "input": "shape"},
{"from": "beads", "to": "beads_place", "input": "shape"},
{"from": "beads_place", "to": "beads_look", "input": "shape"}@}

\section{Joining the shapes}

A union takes two shapes, so the six coloured groups are joined by a chain
of five unions, the ground first.

@d Add the nodes that join the demo's shapes
@{{"id": "join_1", "type": "union", "position": [900, 100], "inputs": {}},
{"id": "join_2", "type": "union", "position": [950, 200], "inputs": {}},
{"id": "join_3", "type": "union", "position": [1000, 300], "inputs": {}},
{"id": "join_4", "type": "union", "position": [1050, 400], "inputs": {}},
{"id": "join_5", "type": "union", "position": [1100, 500], "inputs": {}}@}

@d Join the demo's shapes
@{{"from": "ground_look", "to": "join_1", "input": "a"},
{"from": "blend_look", "to": "join_1", "input": "b"},
{"from": "join_1", "to": "join_2", "input": "a"},
{"from": "ring_look", "to": "join_2", "input": "b"},
{"from": "join_2", "to": "join_3", "input": "a"},
{"from": "pill_look", "to": "join_3", "input": "b"},
{"from": "join_3", "to": "join_4", "input": "a"},
{"from": "back_look", "to": "join_4", "input": "b"},
{"from": "join_4", "to": "join_5", "input": "a"},
{"from": "beads_look", "to": "join_5", "input": "b"},
{"from": "join_5", "to": "out", "input": "shape"}@}

\section{Camera and lights}

The camera looks from the front right and a little above, down at the
centrepiece, with a vertical field of view of $40^\circ$ that frames all
objects with some ground around them. The warm point light stands high to
the front left, so the fronts of the objects are lit and their shadows
fall back and to the right, where the camera sees them; the weaker,
bluish directional light shines from the front right and casts a second,
cool shadow of each object to the left. Where the two shadows overlap
the ground is darkest.

@d Add the demo's camera, lights and output
@{{"id": "camera", "type": "camera", "position": [1100, 0],
 "inputs": {"position": [4.4, 2.7, 5.6], "target": [0.0, 0.45, -0.1],
            "up": [0.0, 1.0, 0.0], "fov_degrees": 40.0},
 "animation": @<Fly the demo's camera@>},
{"id": "sun", "type": "point_light", "position": [1100, 700],
 "inputs": {"position": [-4.0, 6.0, 2.5], "colour": [1.0, 0.93, 0.82],
            "intensity": 1.15},
 "animation": @<Move the demo's sun along its course@>},
{"id": "sky_light", "type": "directional_light", "position": [1100, 800],
 "inputs": {"direction": [-0.7, -0.6, -0.5], "colour": [0.55, 0.65, 1.0],
            "intensity": 0.4}},
{"id": "out", "type": "output", "position": [1300, 300], "inputs": {}}@}

@d Connect the demo's camera and lights
@{{"from": "camera", "to": "out", "input": "camera"},
{"from": "sun", "to": "out", "input": "lights"},
{"from": "sky_light", "to": "out", "input": "lights"}@}

\section{Two more scenes}
\label{sec:demo-more-scenes}

The scene \texttt{Operations}, a child of \texttt{Main}, lines up the
operations and transforms that the main scene leaves out: a rounded box
with a sphere cut out of it by a smooth difference; a die, the
intersection of a box and a sphere; the smooth intersection of a cylinder
and a sphere; an ellipsoid, a sphere stretched by a non-uniform scale; and
behind them a twisted box and a torus made smaller by a uniform scale.
One light from the front left and a directional light from the right
light them.

@D Add the demo's scene of operations
@{{"name": "Operations", "parent": "Main",
 "nodes": [
   {"id": "ground", "type": "plane", "position": [0, 0],
    "inputs": {"normal": [0.0, 1.0, 0.0], "offset": 0.0}},
   {"id": "ground_look", "type": "material", "position": [150, 0],
    "inputs": {"colour": [0.55, 0.52, 0.48], "specular": 0.05, "shininess": 8.0}},
   {"id": "block", "type": "rounded_box", "position": [0, 100],
    "inputs": {"half_size": [0.42, 0.42, 0.42], "radius": 0.05}},
   {"id": "scoop", "type": "sphere", "position": [0, 200], "inputs": {"radius": 0.45}},
   {"id": "scoop_place", "type": "translate", "position": [150, 200],
    "inputs": {"offset": [0.0, 0.4, 0.4]}},
   {"id": "cut", "type": "smooth_difference", "position": [300, 150],
    "inputs": {"k": 0.08}},
   {"id": "cut_place", "type": "translate", "position": [450, 150],
    "inputs": {"offset": [-2.1, 0.42, 0.0]}},
   {"id": "cut_look", "type": "material", "position": [600, 150],
    "inputs": {"colour": [0.78, 0.30, 0.16], "specular": 0.45, "shininess": 40.0}},
   {"id": "die_box", "type": "box", "position": [0, 300],
    "inputs": {"half_size": [0.4, 0.4, 0.4]}},
   {"id": "die_ball", "type": "sphere", "position": [0, 400], "inputs": {"radius": 0.54}},
   {"id": "die", "type": "intersection", "position": [150, 350], "inputs": {}},
   {"id": "die_place", "type": "translate", "position": [300, 350],
    "inputs": {"offset": [-0.7, 0.4, 0.0]}},
   {"id": "die_look", "type": "material", "position": [450, 350],
    "inputs": {"colour": [0.85, 0.85, 0.82], "specular": 0.6, "shininess": 60.0}},
   {"id": "drum", "type": "cylinder", "position": [0, 500],
    "inputs": {"radius": 0.4, "half_height": 0.45}},
   {"id": "drum_ball", "type": "sphere", "position": [0, 600],
    "inputs": {"radius": 0.55}},
   {"id": "drum_cut", "type": "smooth_intersection", "position": [150, 550],
    "inputs": {"k": 0.1}},
   {"id": "drum_place", "type": "translate", "position": [300, 550],
    "inputs": {"offset": [0.7, 0.45, 0.0]}},
   {"id": "drum_look", "type": "material", "position": [450, 550],
    "inputs": {"colour": [0.16, 0.42, 0.78], "specular": 0.6, "shininess": 60.0}},
   {"id": "egg", "type": "sphere", "position": [0, 700], "inputs": {"radius": 0.4}},
   {"id": "egg_stretch", "type": "non_uniform_scale", "position": [150, 700],
    "inputs": {"factors": [1.0, 0.8, 1.5]}},
   {"id": "egg_place", "type": "translate", "position": [300, 700],
    "inputs": {"offset": [2.1, 0.32, 0.0]}},
   {"id": "egg_look", "type": "material", "position": [450, 700],
    "inputs": {"colour": [0.90, 0.68, 0.20], "specular": 0.7, "shininess": 80.0}},
   {"id": "twist", "type": "twisted_box", "position": [0, 800],
    "inputs": {"half_size": [0.22, 0.6, 0.22], "twist": 1.5},
    "animation": @<Wring the demo's twisted box@>},
   {"id": "twist_place", "type": "translate", "position": [150, 800],
    "inputs": {"offset": [-1.4, 0.6, -1.5]}},
   {"id": "hoop", "type": "torus", "position": [0, 900],
    "inputs": {"major_radius": 0.55, "minor_radius": 0.2}},
   {"id": "hoop_shrink", "type": "scale", "position": [150, 900],
    "inputs": {"factor": 0.8},
    "animation": @<Let the demo's hoop swell@>},
   {"id": "hoop_place", "type": "translate", "position": [300, 900],
    "inputs": {"offset": [1.4, 0.16, -1.5]}},
   {"id": "back", "type": "union", "position": [450, 850], "inputs": {}},
   {"id": "back_look", "type": "material", "position": [600, 850],
    "inputs": {"colour": [0.30, 0.62, 0.55], "specular": 0.35, "shininess": 24.0}},
   {"id": "join_1", "type": "union", "position": [800, 100], "inputs": {}},
   {"id": "join_2", "type": "union", "position": [850, 200], "inputs": {}},
   {"id": "join_3", "type": "union", "position": [900, 300], "inputs": {}},
   {"id": "join_4", "type": "union", "position": [950, 400], "inputs": {}},
   {"id": "join_5", "type": "union", "position": [1000, 500], "inputs": {}},
   {"id": "camera", "type": "camera", "position": [1000, 0],
    "inputs": {"position": [0.5, 3.4, 4.6], "target": [0.0, 0.3, -0.6],
               "up": [0.0, 1.0, 0.0], "fov_degrees": 45.0},
    "animation": @<Dolly the camera of operations@>},
   {"id": "lamp", "type": "point_light", "position": [1000, 700],
    "inputs": {"position": [-3.5, 5.0, 3.5], "colour": [1.0, 0.93, 0.82],
               "intensity": 1.1}},
   {"id": "fill", "type": "directional_light", "position": [1000, 800],
    "inputs": {"direction": [-0.8, -0.5, -0.3], "colour": [0.55, 0.65, 1.0],
               "intensity": 0.4}},
   {"id": "out", "type": "output", "position": [1200, 300], "inputs": {}}
 ],
 "connections": [
   {"from": "ground", "to": "ground_look", "input": "shape"},
   {"from": "scoop", "to": "scoop_place", "input": "shape"},
   {"from": "block", "to": "cut", "input": "a"},
   {"from": "scoop_place", "to": "cut", "input": "b"},
   {"from": "cut", "to": "cut_place", "input": "shape"},
   {"from": "cut_place", "to": "cut_look", "input": "shape"},
   {"from": "die_box", "to": "die", "input": "a"},
   {"from": "die_ball", "to": "die", "input": "b"},
   {"from": "die", "to": "die_place", "input": "shape"},
   {"from": "die_place", "to": "die_look", "input": "shape"},
   {"from": "drum", "to": "drum_cut", "input": "a"},
   {"from": "drum_ball", "to": "drum_cut", "input": "b"},
   {"from": "drum_cut", "to": "drum_place", "input": "shape"},
   {"from": "drum_place", "to": "drum_look", "input": "shape"},
   {"from": "egg", "to": "egg_stretch", "input": "shape"},
   {"from": "egg_stretch", "to": "egg_place", "input": "shape"},
   {"from": "egg_place", "to": "egg_look", "input": "shape"},
   {"from": "twist", "to": "twist_place", "input": "shape"},
   {"from": "hoop", "to": "hoop_shrink", "input": "shape"},
   {"from": "hoop_shrink", "to": "hoop_place", "input": "shape"},
   {"from": "twist_place", "to": "back", "input": "a"},
   {"from": "hoop_place", "to": "back", "input": "b"},
   {"from": "back", "to": "back_look", "input": "shape"},
   {"from": "ground_look", "to": "join_1", "input": "a"},
   {"from": "cut_look", "to": "join_1", "input": "b"},
   {"from": "join_1", "to": "join_2", "input": "a"},
   {"from": "die_look", "to": "join_2", "input": "b"},
   {"from": "join_2", "to": "join_3", "input": "a"},
   {"from": "drum_look", "to": "join_3", "input": "b"},
   {"from": "join_3", "to": "join_4", "input": "a"},
   {"from": "egg_look", "to": "join_4", "input": "b"},
   {"from": "join_4", "to": "join_5", "input": "a"},
   {"from": "back_look", "to": "join_5", "input": "b"},
   {"from": "join_5", "to": "out", "input": "shape"},
   {"from": "camera", "to": "out", "input": "camera"},
   {"from": "lamp", "to": "out", "input": "lights"},
   {"from": "fill", "to": "out", "input": "lights"}
 ]}@}

The scene \texttt{Replication}, the second child of \texttt{Main}, shows
the remaining ways of making many shapes from one: a ring of eight
golden pillars, one capsule placed on the positive $x$ axis and repeated
around the $y$ axis by a polar repetition; in its middle four red blocks,
one box mirrored across the planes $x = 0$ and $z = 0$; and around them a
field of white beads without end, one sphere repeated by an infinite
repetition every $1.2$ units along $x$ and $z$ (and every $1000$ along $y$,
which keeps a single layer on the ground), shifted so that no bead
touches the ring or the blocks.

@D Add the demo's scene of replications
@{{"name": "Replication", "parent": "Main",
 "nodes": [
   {"id": "ground", "type": "plane", "position": [0, 0],
    "inputs": {"normal": [0.0, 1.0, 0.0], "offset": 0.0}},
   {"id": "ground_look", "type": "material", "position": [150, 0],
    "inputs": {"colour": [0.55, 0.52, 0.48], "specular": 0.05, "shininess": 8.0}},
   {"id": "pillar", "type": "capsule", "position": [0, 100],
    "inputs": {"half_height": 0.35, "radius": 0.12}},
   {"id": "pillar_place", "type": "translate", "position": [150, 100],
    "inputs": {"offset": [1.3, 0.47, 0.0]}},
   {"id": "pillars", "type": "polar_repetition", "position": [300, 100],
    "inputs": {"count": 8},
    "animation": @<Grow the ring of pillars@>},
   {"id": "pillars_look", "type": "material", "position": [450, 100],
    "inputs": {"colour": [0.90, 0.68, 0.20], "specular": 0.7, "shininess": 80.0}},
   {"id": "block", "type": "box", "position": [0, 200],
    "inputs": {"half_size": [0.15, 0.2, 0.15]}},
   {"id": "block_place", "type": "translate", "position": [150, 200],
    "inputs": {"offset": [0.3, 0.2, 0.3]}},
   {"id": "blocks", "type": "mirror", "position": [300, 200],
    "inputs": {"mirror_x": true, "mirror_y": false, "mirror_z": true}},
   {"id": "blocks_look", "type": "material", "position": [450, 200],
    "inputs": {"colour": [0.78, 0.30, 0.16], "specular": 0.45, "shininess": 40.0}},
   {"id": "bead", "type": "sphere", "position": [0, 300], "inputs": {"radius": 0.15}},
   {"id": "field", "type": "infinite_repetition", "position": [150, 300],
    "inputs": {"spacing": [1.2, 1000.0, 1.2]}},
   {"id": "field_place", "type": "translate", "position": [300, 300],
    "inputs": {"offset": [0.6, 0.15, 0.6]},
    "animation": @<Let the field of beads drift@>},
   {"id": "field_look", "type": "material", "position": [450, 300],
    "inputs": {"colour": [0.85, 0.85, 0.82], "specular": 0.8, "shininess": 100.0}},
   {"id": "join_1", "type": "union", "position": [600, 100], "inputs": {}},
   {"id": "join_2", "type": "union", "position": [650, 200], "inputs": {}},
   {"id": "join_3", "type": "union", "position": [700, 300], "inputs": {}},
   {"id": "camera", "type": "camera", "position": [700, 0],
    "inputs": {"position": [3.2, 2.4, 4.2], "target": [0.0, 0.3, 0.0],
               "up": [0.0, 1.0, 0.0], "fov_degrees": 45.0},
    "animation": @<Orbit the camera of replications@>},
   {"id": "lamp", "type": "point_light", "position": [700, 400],
    "inputs": {"position": [-3.0, 5.5, 3.0], "colour": [1.0, 0.93, 0.82],
               "intensity": 1.1}},
   {"id": "fill", "type": "directional_light", "position": [700, 500],
    "inputs": {"direction": [-0.7, -0.6, -0.5], "colour": [0.55, 0.65, 1.0],
               "intensity": 0.4}},
   {"id": "out", "type": "output", "position": [900, 200], "inputs": {}}
 ],
 "connections": [
   {"from": "ground", "to": "ground_look", "input": "shape"},
   {"from": "pillar", "to": "pillar_place", "input": "shape"},
   {"from": "pillar_place", "to": "pillars", "input": "shape"},
   {"from": "pillars", "to": "pillars_look", "input": "shape"},
   {"from": "block", "to": "block_place", "input": "shape"},
   {"from": "block_place", "to": "blocks", "input": "shape"},
   {"from": "blocks", "to": "blocks_look", "input": "shape"},
   {"from": "bead", "to": "field", "input": "shape"},
   {"from": "field", "to": "field_place", "input": "shape"},
   {"from": "field_place", "to": "field_look", "input": "shape"},
   {"from": "ground_look", "to": "join_1", "input": "a"},
   {"from": "pillars_look", "to": "join_1", "input": "b"},
   {"from": "join_1", "to": "join_2", "input": "a"},
   {"from": "blocks_look", "to": "join_2", "input": "b"},
   {"from": "join_2", "to": "join_3", "input": "a"},
   {"from": "field_look", "to": "join_3", "input": "b"},
   {"from": "join_3", "to": "out", "input": "shape"},
   {"from": "camera", "to": "out", "input": "camera"},
   {"from": "lamp", "to": "out", "input": "lights"},
   {"from": "fill", "to": "out", "input": "lights"}
 ]}@}

\section{The film}
\label{sec:demo-film}

The demo is also a film of twenty seconds, which \texttt{make run} and the
player show (chapters~\ref{chap:timeline} and~\ref{chap:curves}).  Its time
line shows the three scenes one after another, \texttt{Main} for eight
seconds, then \texttt{Operations} and \texttt{Replication} for six each, at
30 frames per second and a tempo of 120 beats per minute, so that every
scene change falls on a bar line.  Each scene starts at its own time zero,
where every curve has the value that the node's input holds, so the still
pictures of the scenes, which the tests and the thesis show, are the first
frames of their clips.

@d Lay out the demo film's time line
@{{"fps": 30, "tempo": {"bpm": 120, "beats_per_bar": 4}, "loop": null,
 "clips": [{"scene": "Main", "start": 0, "duration": 8, "offset": 0},
           {"scene": "Operations", "start": 8, "duration": 6, "offset": 0},
           {"scene": "Replication", "start": 14, "duration": 6, "offset": 0}]}@}

In \texttt{Main} the camera swings a third of the way around the
centrepiece on smooth curves, which ease into the middle key and never
overshoot it; the dome breathes, a B\'ezier curve with flat handles that
cycles every four seconds; the ring hops on a smooth curve that cycles
every second; the pill snaps from one tilt to the next on constant keys;
and the sun moves across the sky at a constant speed, on a linear curve,
so that the shadows sweep the ground.

@d Fly the demo's camera
@{{"position": [
  {"keys": [{"time": 0, "value": 4.4}, {"time": 4, "value": 0.0},
            {"time": 8, "value": -3.6}]},
  {"keys": [{"time": 0, "value": 2.7}, {"time": 4, "value": 3.3},
            {"time": 8, "value": 2.6}]},
  {"keys": [{"time": 0, "value": 5.6}, {"time": 4, "value": 7.1},
            {"time": 8, "value": 6.2}]}]}@}

@d Let the demo's dome breathe
@{{"radius": [
  {"keys": [{"time": 0, "value": 0.62, "interpolation": "bezier"},
            {"time": 2, "value": 0.72, "interpolation": "bezier"},
            {"time": 4, "value": 0.62, "interpolation": "bezier"}],
   "after": "cycle"}]}@}

@d Let the demo's ring hop
@{{"offset": [null,
  {"keys": [{"time": 0, "value": 0.15}, {"time": 0.5, "value": 0.55},
            {"time": 1, "value": 0.15}],
   "after": "cycle"},
  null]}@}

@d Tilt the demo's pill
@{{"angle": [
  {"keys": [{"time": 0, "value": 35, "interpolation": "constant"},
            {"time": 2, "value": 0, "interpolation": "constant"},
            {"time": 4, "value": -35, "interpolation": "constant"},
            {"time": 6, "value": 0, "interpolation": "constant"}]}]}@}

@d Move the demo's sun along its course
@{{"position": [
  {"keys": [{"time": 0, "value": -4.0, "interpolation": "linear"},
            {"time": 8, "value": 4.0, "interpolation": "linear"}]},
  null, null]}@}

In \texttt{Operations} the camera dollies to the left on linear keys, the
twisted box wrings itself one way and back on smooth keys, which changes
its Lipschitz factor with it, and the hoop swells on a B\'ezier curve whose
handles are set, slow out of the first key and quick into the next.

@d Dolly the camera of operations
@{{"position": [
  {"keys": [{"time": 0, "value": 0.5, "interpolation": "linear"},
            {"time": 6, "value": -1.5, "interpolation": "linear"}]},
  {"keys": [{"time": 0, "value": 3.4, "interpolation": "linear"},
            {"time": 6, "value": 2.6, "interpolation": "linear"}]},
  null]}@}

@d Wring the demo's twisted box
@{{"twist": [
  {"keys": [{"time": 0, "value": 1.5}, {"time": 3, "value": -1.5},
            {"time": 6, "value": 1.5}]}]}@}

@d Let the demo's hoop swell
@{{"factor": [
  {"keys": [{"time": 0, "value": 0.8, "interpolation": "bezier",
             "right": [2.0, 0.0]},
            {"time": 3, "value": 1.05, "interpolation": "bezier",
             "left": [-0.3, -0.1], "right": [1.0, 0.0]},
            {"time": 6, "value": 0.8, "interpolation": "bezier",
             "left": [-1.0, 0.0]}]}]}@}

In \texttt{Replication} the camera orbits the ring on smooth keys, the
ring gains pillars, a whole number on a linear curve that the node rounds,
and the field of beads drifts one cell of $1.2$ units every two seconds,
a linear curve that cycles, seamless because the repetition looks the same
one cell on.

@d Orbit the camera of replications
@{{"position": [
  {"keys": [{"time": 0, "value": 3.2}, {"time": 3, "value": -1.0},
            {"time": 6, "value": -4.2}]},
  {"keys": [{"time": 0, "value": 2.4}, {"time": 3, "value": 3.4},
            {"time": 6, "value": 2.4}]},
  {"keys": [{"time": 0, "value": 4.2}, {"time": 3, "value": 5.2},
            {"time": 6, "value": 3.0}]}]}@}

@d Grow the ring of pillars
@{{"count": [
  {"keys": [{"time": 0, "value": 8, "interpolation": "linear"},
            {"time": 6, "value": 12, "interpolation": "linear"}]}]}@}

@d Let the field of beads drift
@{{"offset": [
  {"keys": [{"time": 0, "value": 0.6, "interpolation": "linear"},
            {"time": 2, "value": 1.8, "interpolation": "linear"}],
   "after": "cycle"},
  null, null]}@}
