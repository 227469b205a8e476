\chapter{Bounding volumes}
\label{chap:bounds}

A map of $n$ primitives costs $n$ primitive evaluations at every point the
tracer asks about, though near any one point only a few of them can be the
nearest.  A city of five hundred buildings, trees and streets asks every
building at every step of every ray, also the ones behind the camera.  The
classic remedy is the one of ray tracers \cite{kay-kajiya}: give each
sub-graph a box that holds its solid, and do not ask a sub-graph whose box is
farther than what the map already knows.  Sphere tracing permits this as long
as the map stays a bound of the distance and stays 1-Lipschitz
\cite{hart-sphere-tracing}; this chapter shows that the skip below keeps
both, and more: it changes the value of the map only where nothing near a
surface depends on it.

\section{The skip and why it is exact near surfaces}
\label{sec:skip}

Every distance node already has a box (section~\ref{sec:bounds}): the
compiler measures it once per frame from the node's parameters and the boxes
of its inputs, conservatively, so that the node's solid lies inside.  Let
$B(p)$ be the signed distance from $p$ to the box of an input $b$ of a union:
\[
  B(p) = \bigl\lVert \max(d, 0) \bigr\rVert + \min\bigl(\max(d_x, d_y, d_z), 0\bigr),
  \qquad d = \max(l - p,\; p - h),
\]
with $l$ and $h$ the box's low and high corner.  Outside the box $B$ is the
Euclidean distance to it, so $B(p) \le \operatorname{dist}(p, S_b)$ for the
solid $S_b$ inside it; inside the box $B \le 0$.  Let $b(p)$ be the input's
value, a bound of its distance: $|b(p)| \le \operatorname{dist}(p, \partial
S_b)$, with the sign of the side.  Put
\[
  b'(p) = \max\bigl(b(p), B(p)\bigr).
\]
Outside $S_b$, $b'$ is the larger of two lower bounds of the distance, so a
lower bound again, and positive.  Inside $S_b$, every path from $p$ out of
the box crosses $\partial S_b$ first, so $-B(p) \ge \operatorname{dist}(p,
\partial S_b) \ge -b(p)$, and $b' = b$.  The maximum of two 1-Lipschitz
functions is 1-Lipschitz.  So $b'$ is a bound of the same kind as $b$, with
the same sign everywhere and the same values inside.

The bounded map is the map with every second input $b$ of a union or smooth
union replaced by $b'$.  The union's value is $\min(a, b')$, and it is
$a$ wherever $B(p) > a(p)$, since then $b' \ge B > a$: there $b$ need not be
evaluated at all.  The library's smooth minimum
\[
  \operatorname{smin}_k(x, y) = \min(x, y) - \tfrac{k}{4}\,h^2, \qquad
  h = \max\bigl(k - |x - y|, 0\bigr)/k,
\]
blends only where $|x - y| < k$: for $y \ge x + k$, $h = 0$ and the value is
$x$, with the material of $x$.  So a smooth union with radius $k$ is $a$
wherever $B(p) > a(p) + k$.  A definition says this margin in its field
\texttt{skip} (0 for the union, $k$ for the smooth union), so that a user's
blend can say its own; the compiler checks nothing else of the form, and
asks for the margin only of a node that calls both its inputs at its own
point.  The inputs are evaluated in order, the first always, the second
inside a branch:

\begin{center}
\begin{tabular}{@@{}ll@@{}}
\toprule
Where & The bounded union's value \\
\midrule
$B(p) > a(p) + m$ & $a(p)$, and $b$ is not evaluated \\
elsewhere & the node's form of $a(p)$ and $b'(p) = \max(b(p), B(p))$ \\
\bottomrule
\end{tabular}
\end{center}

Both rows are the same function, $\operatorname{op}(a, b')$, which the
previous paragraphs showed to be a bound, 1-Lipschitz where the map is, of
the same sign as the unbounded map everywhere.  Since the union, the smooth
minimum and $\max$ are non-decreasing in each argument, the bounded map $f'$
is never below the unbounded map $f$, and it equals $f$ at every point where
no input's value is below its box's distance; for exact distances that is
everywhere, and inside every solid it holds for any bound.  Where the two
differ, $f' > f$ by at most what $f$ underestimated: $f'$ is the tighter
bound, and sphere tracing with it takes steps at least as long and never
crosses a surface.  The surfaces, their normals (taken from the values at
points within $10^{-3}$ of the surface, where $f' = f$ unless a box lies
that close) and the shadows are those of the unbounded map; what can differ is the
number of steps, and through the tracer's stopping rule a hit a fraction of
its threshold $\varepsilon t$ nearer the surface.  The tests of
section~\ref{sec:bounds-tests} hold the two pictures to the tolerances with
which the shader meets the reference.

A box that does not help costs nothing wrong: a plane's box is all of space,
whose distance is about $-10^{20}$ and never exceeds a value; an empty box
is written as all of space, so that it never skips either.  Shadow and
occlusion rays ask the same map and so skip the same sub-graphs.

\section{The compiler's part}
\label{sec:skip-compiler}

Which unions may skip is topology: a reached node whose definition has a
margin and which passes its point on unchanged (a combinator,
section~\ref{sec:sharing}), with something connected to its second input.
A skip is not free: the box distance costs about as much as a box, a
branch costs where neighbouring pixels disagree, and every branch makes
the program larger and slower to compile.  Skipping one primitive saves
about what the test costs; the compiler therefore skips only an input whose
sub-graph holds at least \texttt{SKIPPED\_PRIMITIVES} $= 8$ primitives
(counted with repetition where the sub-graph shares nodes) and that no other
node calls: a shared input is evaluated for its other caller anyway
(section~\ref{sec:sharing}).  Both are properties of the shape alone.  Each
such node gets seven slots at the end of \texttt{qde\_params}: the box of
its second input and the margin.  Bounds are asked for:
\texttt{compile\_scene(scene, bounds=True)}.  By default, and with
\texttt{bounds=False}, the compiler makes no skips, and the map is exactly
the one of the previous chapters; section~\ref{sec:bounds-bench} says why
the default is off.

@d Find the inputs that a union may skip
@{@@dataclass(frozen=True)
class Skip:
    """A node that skips its second shape input `port`, the function `callee`, where
    that input's box is far: the box's corners and the margin in the seven slots
    from `slot` on."""

    node_id: str
    port: str
    callee: str
    slot: int


SKIPPED_PRIMITIVES = 8


def _skips(nodes, count):
    """The skips of the reached nodes that may skip an input; the next free slot."""
    skips, primitives = [], {EMPTY: 0}
    callers = collections.Counter(f for r in nodes for f in r.calls.values())
    for r in nodes:
        primitives[r.function] = (not r.calls) + sum(primitives[f]
                                                     for f in r.calls.values())
        if r.definition.skip is None or moved_point(r.definition) != "":
            continue
        port = r.definition.ports[1].name
        callee = r.calls[port]
        if primitives[callee] >= SKIPPED_PRIMITIVES and callers[callee] == 1:
            skips.append(Skip(r.node_id, port, callee, count))
            count += 7
    return tuple(skips), count@| Skip SKIPPED_PRIMITIVES @}

The boxes are values: binding writes them once per frame, in the
coordinates of the point that the node's function is handed.  A folded
node (section~\ref{sec:origin}) is handed its own point less its frame, so
its box is moved by its frame; any other node is handed its own point.
A slot of a constant program is a constant (chapter~\ref{chap:rendering}),
so the player's boxes are literals; the editor's are uniforms.

@d Write the boxes of the skipped inputs into the parameters
@{for skip in self.skips:
    low, high = boxes[skip.callee]
    if numpy.any(low > high):
        low, high = EVERYWHERE
    frame = frames.get(skip.node_id, 0.0)
    margin = graph.node(skip.node_id).definition.skip.evaluate(
        environments[skip.node_id])
    corners = numpy.clip(numpy.concatenate([low - frame, high - frame]), -1e20, 1e20)
    parameters[skip.slot:skip.slot + 7] = (
        *corners, float(numpy.asarray(margin).reshape(-1)[0]))@}

A box changes with time where anything below the skipped input is
animated, where the node's frame moves with an animated camera or
translation, and the margin where the node itself is animated: those
slots are live, so that an animated scene moves its boxes frame by frame
through the derived-value machinery (section~\ref{sec:live-slots}).

@d Mark the boxes of skipped inputs live where they change
@{for skip in self.skips:
    if (below[skip.callee] or frames.get(skip.node_id, False)
            or graph.node(skip.node_id).curves):
        live.update(range(skip.slot, skip.slot + 7))@}

The shader measures the distance to a box with one function, emitted once
when any node skips.  It is written with $\max(l - p, p - h)$ rather than
with the box's centre and half-size, so that a box that reaches $\pm10^{20}$
along an axis loses nothing to rounding in float32.

@d Write the distance to a box in GLSL
@{BOX_DISTANCE = """#ifndef QDE_VOTE
#define qde_any(x) (x)
#endif
float qde_box_distance(vec3 p, vec3 low, vec3 high) {
    vec3 d = max(low - p, p - high);
    return length(max(d, 0.0)) + min(max(d.x, max(d.y, d.z)), 0.0);
}"""@| BOX_DISTANCE @}

Inside a group of combinators (section~\ref{sec:sharing}) the
straight-line code evaluates every input first.  A group with a node that
skips is written lazily instead: each value is evaluated where it is
needed, the inputs of a node in their order, and a skipped input in the
branch that needs it.  A value that two nodes of the group read is
evaluated once, first, as before, so that sharing still costs one
evaluation; everything else is read once and lives in the block that reads
it.  The walk keeps its own stack of steps, each of which may hand back
steps to take next, since a chain of a thousand unions is a thousand levels
deep.

@d Write the lazy evaluation of a group that skips inputs
@{def lazy_line(self, entry, members, outside):
    """The body of an entry's function whose group skips inputs: the values that two
    nodes read, then the entry's value, each input where it is needed."""
    functions = {self.by_id[node_id].function: node_id for node_id in members}
    uses = collections.Counter(self.called[node_id][port.name] for node_id in members
                               for port in self.by_id[node_id].definition.ports)
    names = {function: f"qde_i{index + 1}" for index, function in enumerate(outside)}
    names.update({f: "qde_c" + f[len("qde_n"):] for f in functions})
    shared = [f for f in outside if uses[f] > 1]
    shared += [f for f in functions if uses[f] > 1]
    state, body = (names, set(), functions), []
    root = self.by_id[entry].function
    steps = [self._value_steps(f, body, state) for f in reversed(shared + [root])]
    while steps:
        steps.extend(reversed(steps.pop()()))
    return "\n".join(body) + f"\nreturn {names[root]};"@| lazy_line @}

A step evaluates one value into a list of lines.  An input from outside the
group is one call; a node of the group first evaluates its inputs, then
calls its value function.  A skipping node opens a branch after its first
input: its value starts as the first input's, and the second input is
evaluated, entering the node as $\max(b, B)$, only where the test of
section~\ref{sec:skip} fails.

A processor does not run one pixel at a time.  A GPU runs a group of
pixels in lockstep, and llvmpipe runs eight in the lanes of one vector
register; a branch whose condition differs between the lanes of a group is
run by all of them, with the results of the lanes that did not want it
masked out.  The test is therefore asked of the whole group,
\texttt{anyInvocationARB} of the extension
\texttt{GL\_ARB\_shader\_group\_vote} \cite{arb-group-vote}: the group
skips the input when none of its pixels needs it, and otherwise all of them
evaluate it.  That is exact as well, since for a pixel that could have
skipped, $\operatorname{op}(a, b') = a$ by the table.  On a GPU the vote
makes the branch the same for the whole group, so that the group jumps over
the sub-graph.  llvmpipe, as section~\ref{sec:bounds-bench} measures, does
not: it runs the arm of a conditional with its lanes masked, also when no
lane is active, and only its loops end early when all their lanes are done,
so on llvmpipe a skip saves nothing and costs its test and the masking.
Where the driver lacks the extension (the Shadertoy export, written for
WebGL), the vote is the pixel's own test.

@d Evaluate a group's value, a skipped input in a branch
@{def _value_steps(self, function, lines, state):
    """The step that evaluates function's value into lines, once per group."""
    names, done, functions = state

    def step():
        if function in done:
            return []
        done.add(function)
        if function not in functions:
            lines.append(f"vec2 {names[function]} = {function}(p);")
            return []
        node_id = functions[function]
        reached = self.by_id[node_id]
        ports = reached.definition.ports
        inputs = [self.called[node_id][port.name] for port in ports]
        if node_id in self.skips:
            return self._skip_steps(node_id, inputs, lines, state)
        call = f"{_value_function(reached)}({', '.join(names[f] for f in inputs)})"
        return [self._value_steps(f, lines, state) for f in inputs] + [
            lambda: lines.append(f"vec2 {names[function]} = {call};") or []]
    return step@}

The branch is opened after the first input's lines and closed when the
second input's lines, which go into a list of their own, are complete.

@d Open and close the branch of a skipped input
@{def _skip_steps(self, node_id, inputs, lines, state):
    """The steps of a node that skips its second input where that input's box is
    farther than its first input's value plus the margin."""
    names, slot = state[0], self.skips[node_id].slot
    reached, inner = self.by_id[node_id], []
    mine, first, second = (names[f] for f in (reached.function, *inputs))
    distance = "qde_d" + reached.function[len("qde_n"):]
    low, high = (", ".join(f"qde_params[{slot + 3 * c + i}]" for i in range(3))
                 for c in (0, 1))

    def open_branch():
        lines.extend([f"vec2 {mine} = {first};",
                      f"float {distance} = qde_box_distance(p, vec3({low}),",
                      f"                                    vec3({high}));",
                      f"if (qde_any({distance} - qde_params[{slot + 6}]"
                      f" <= {first}.x)) {{"])
        return [self._value_steps(inputs[1], inner, state), close_branch]

    def close_branch():
        bounded = f"vec2(max({second}.x, {distance}), {second}.y)"
        value = f"{_value_function(reached)}({first}, {bounded})"
        lines.extend(["    " + line for line in inner])
        lines.extend([f"    {mine} = {value};", "}"])
        return []
    return [self._value_steps(inputs[0], lines, state), open_branch]@}

\section{A city of five hundred primitives}
\label{sec:city}

\begin{figure}[t]
\centering
\includegraphics[width=0.9\textwidth]{figures/city.png}
\caption{The bundled city at $640\times360$, as \texttt{python -m qde.render}
draws it with its defaults: 557 primitives in blocks of buildings and parks
of trees, rendered by \texttt{make pdf} from the generated project.}
\label{fig:city}
\end{figure}

A scene that bounds can help is one where most of the scene is far from most
points: a city.  QDE bundles one, \texttt{qde/projects/city.json}, generated
at build time by the module below (\texttt{make} runs it after tangling,
and it rewrites the file only when its text changes, so that nothing made
from the package's files is made again for nothing).  The city is a grid of
six by six blocks between streets; a block is a pavement slab with four to
nine buildings, or a park, a lawn with trees.  A building is a body, a roof
slab and, for the taller ones, a setback tier or a water tank; a tree is a
trunk and a crown, two spheres blended by a smooth union.  Street lamps stand
along one avenue, a limited repetition of one lamp, so that repetition has
its place but makes few of the primitives.  Everything comes from one
pseudo-random generator with a fixed seed, so every build writes the same
city.

The graph is built the way a bounding volume hierarchy is: every union is a
balanced tree over its pieces in their order on the ground, so that the box
of every inner union is small.  Materials cannot be per building, since a
scene holds at most 63 of them; each row of blocks has one material for its
bodies, one for its roofs, one for its pavements and one each for the lawns,
trunks and crowns of its parks.  The row is the union of those parts, and
each part a tree over the row's blocks, each block's share a tree over its
pieces.

@o qde/model/city.py
@{# Tangled from chapters/bounds.w: edit the chapter, not this file.
"""python -m qde.model.city PATH: write the bundled city, a project of five hundred
primitives, to PATH (only when its text changes)."""

@<Import for the city generator@>

BLOCKS, BLOCK, STREET, SEED = 6, 4.0, 1.4, 11
PARKS = {(1, 4), (2, 1), (3, 3), (4, 0), (5, 4), (0, 2), (4, 5)}


@<Build the graph of the city@>


@<Make the buildings and trees of a block@>


@<Write the city where it changes@>


@<Write the city file only when its text changes@>@| BLOCKS BLOCK STREET SEED PARKS @}

A \texttt{CityBuilder} holds the graph and adds nodes with a shape input
already connected; \texttt{balanced} joins a list of shapes by a tree of
unions, halving the list at each level.

@d Build the graph of the city
@{class CityBuilder:
    """Adds the nodes of the city to a graph."""

    def __init__(self, library, graph):
        self.library, self.graph = library, graph

    def node(self, kind, shapes=(), **values):
        """A new node of type kind with values; shapes are connected to its shape
        inputs in order."""
        made = self.graph.add_node(self.library[kind], values)
        ports = [port.name for port in self.library[kind].ports]
        for port, shape in zip(ports, shapes):
            self.graph.connect(shape, made.id, port)
        return made.id

    def placed(self, kind, at, **values):
        """A primitive of type kind moved to at."""
        return self.node("translate", [self.node(kind, **values)], offset=list(at))

    def balanced(self, shapes):
        """The union of shapes: a balanced tree of unions over them in order."""
        if len(shapes) == 1:
            return shapes[0]
        half = len(shapes) // 2
        return self.node("union", [self.balanced(shapes[:half]),
                                   self.balanced(shapes[half:])])

    def coloured(self, shapes, colour, specular=0.2, shininess=16.0):
        """The union of shapes with one material, or None where there are none."""
        if not shapes:
            return None
        return self.node("material", [self.balanced(shapes)], colour=list(colour),
                         specular=specular, shininess=shininess)@| CityBuilder @}

A block's pieces go into lists by kind.  A building is a box standing on the
slab, the taller ones with a roof slab a little larger than their top; one
in three tall
buildings gets a setback tier, and one in two of the others a water tank
on its roof.  A park's six trees stand on a jittered three by two grid.

@d Make the buildings and trees of a block
@{def block_pieces(city, random, x, z, park, parts):
    """Add the pieces of the block whose corner is (x, z) to the lists of parts."""
    centre = (x + BLOCK / 2, 0.06, z + BLOCK / 2)
    slab = city.placed("box", centre, half_size=[BLOCK / 2, 0.06, BLOCK / 2])
    parts["lawn" if park else "pavement"].append(slab)
    if park:
        park_trees(city, random, x, z, parts)
        return
    @<Put up the buildings of a block@>


def park_trees(city, random, x, z, parts):
    """Add the trees of the park whose corner is (x, z) to the lists of parts."""
    for i in range(6):
        tx = x + 0.8 + (i % 3) * 1.2 + random.uniform(-0.25, 0.25)
        tz = z + 1.0 + (i // 3) * 2.0 + random.uniform(-0.4, 0.4)
        size = random.uniform(0.35, 0.55)
        parts["trunk"].append(city.placed("cylinder", (tx, 0.12 + size, tz),
                                          radius=0.07, half_height=size))
        crown = city.node("smooth_union", [
            city.placed("sphere", (tx, 0.3 + 2.2 * size, tz), radius=size),
            city.placed("sphere", (tx + 0.15, 0.3 + 2.8 * size, tz),
                        radius=0.7 * size)],
            k=0.25)
        parts["crown"].append(crown)@| block_pieces park_trees @}

The buildings stand on a grid of two or three lots each way, taller near
the centre of the city.

@d Put up the buildings of a block
@{across, along = random.randint(2, 3), random.randint(2, 3)
cell = ((BLOCK - 0.4) / across, (BLOCK - 0.4) / along)
downtown = 1.0 - math.hypot(x + BLOCK / 2, z + BLOCK / 2) / (BLOCKS * BLOCK)
for i in range(across * along):
    bx = x + 0.2 + (i % across + 0.5) * cell[0]
    bz = z + 0.2 + (i // across + 0.5) * cell[1]
    half = [cell[0] * random.uniform(0.3, 0.42), 0.0,
            cell[1] * random.uniform(0.3, 0.42)]
    half[1] = random.uniform(0.3, 0.8) + 2.6 * downtown * random.random()
    top = 0.12 + 2 * half[1]
    parts["body"].append(city.placed("box", (bx, 0.12 + half[1], bz),
                                     half_size=half))
    if half[1] > 0.8:
        parts["roof"].append(city.placed("box", (bx, top + 0.03, bz), half_size=[
            half[0] + 0.04, 0.03, half[2] + 0.04]))
    if half[1] > 1.2 and random.random() < 0.4:
        tier = [0.6 * half[0], 0.3 * half[1], 0.6 * half[2]]
        parts["body"].append(city.placed("box", (bx, top + tier[1], bz),
                                         half_size=tier))
    elif random.random() < 0.5:
        parts["roof"].append(city.placed("cylinder", (bx, top + 0.16, bz),
                                         radius=0.12, half_height=0.12))@}

The rows of blocks run along $z$, the blocks of a row along $x$, the grid
centred on the world's origin.  Each part of a row has its material, the
bodies' colour shifting a little from row to row.  The lamps stand along
the middle street, the ground is a plane under all of it, the first input of
the top union, so that the city's tree is skipped where the ground is
nearer than the city's box.

@d Write the city where it changes
@{LOOKS = {"pavement": ((0.62, 0.6, 0.57), 0.1, 8.0),
         "body": ((0.8, 0.74, 0.64), 0.3, 24.0),
         "roof": ((0.36, 0.34, 0.36), 0.2, 16.0),
         "lawn": ((0.3, 0.52, 0.22), 0.05, 8.0),
         "trunk": ((0.4, 0.27, 0.16), 0.05, 8.0),
         "crown": ((0.2, 0.45, 0.16), 0.1, 8.0)}


def city_project(library=None, rows=BLOCKS):
    """The bundled city as a project of one scene; with rows, its first rows of
    blocks only (the benchmark's smaller cities)."""
    project = Project(library)
    city = CityBuilder(project.library, project.scenes.root.graph)
    random = Random(SEED)
    span = BLOCKS * BLOCK + (BLOCKS - 1) * STREET
    made = []
    for row in range(rows):
        parts = {kind: [] for kind in LOOKS}
        z = row * (BLOCK + STREET) - span / 2
        for column in range(BLOCKS):
            x = column * (BLOCK + STREET) - span / 2
            block_pieces(city, random, x, z, (row, column) in PARKS, parts)
        tint = 0.1 * math.sin(1.7 * row + 0.4)
        looks = [city.coloured(parts[kind], [min(1.0, c + tint * (kind == "body"))
                                             for c in colour], specular, shininess)
                 for kind, (colour, specular, shininess) in LOOKS.items()]
        made.append(city.balanced([look for look in looks if look]))
    @<Stand lamps along the middle street and lay the ground@>
    shape = city.node("union", [ground, city.balanced(made + [lamps])])
    @<Place the camera and the lights of the city@>
    return project@| city_project LOOKS @}

The module's command writes the file through \texttt{write\_file}, and
only when the text it would write differs from what the file holds.

@d Write the city file only when its text changes
@{def main(arguments):
    """Write the city to the path of arguments[0] unless the file holds it already."""
    path = Path(arguments[0])
    text = json.dumps(project_document(city_project()), indent=2) + "\n"
    if not path.is_file() or path.read_text() != text:
        write_file(path, text)


if __name__ == "__main__":
    main(sys.argv[1:])@}

A lamp is a pole and a bulb, repeated thirteen times along the east side
of the middle street; the ground is a plane of asphalt.

@d Stand lamps along the middle street and lay the ground
@{lamp = city.node("union", [city.placed("cylinder", (0.0, 0.5, 0.0), radius=0.04,
                                       half_height=0.5),
                           city.placed("sphere", (0.0, 1.05, 0.0), radius=0.09)])
lamp = city.node("translate", [lamp], offset=[STREET / 2 - 0.2, 0.0, 0.0])
lamps = city.node("limited_repetition", [lamp], spacing=[1.0, 1.0, 2.5],
                  limit=[0.0, 0.0, 6.0])
lamps = city.node("material", [lamps], colour=[0.9, 0.85, 0.6], specular=0.6,
                  shininess=48.0)
ground = city.node("material", [city.node("plane")], colour=[0.22, 0.22, 0.24],
                   specular=0.1, shininess=8.0)@}

The camera looks down on the city from above one corner, low enough for the
streets to run into the distance; a sun shines from high above and
behind the city, and a blue sky light fills the shadows.

@d Place the camera and the lights of the city
@{camera = city.node("camera", position=[-17.0, 9.5, 19.0], target=[1.5, 0.0, -1.0],
                   fov_degrees=48.0)
sun = city.node("directional_light", direction=[0.55, -0.8, 0.35],
                colour=[1.0, 0.94, 0.84], intensity=1.2)
sky = city.node("directional_light", direction=[-0.4, -0.6, -0.7],
                colour=[0.55, 0.65, 1.0], intensity=0.35)
output = city.node("output")
graph = project.scenes.root.graph
graph.connect(shape, output, "shape")
graph.connect(camera, output, "camera")
for light in (sun, sky):
    graph.connect(light, output, "lights")@}

\section{Tests}
\label{sec:bounds-tests}

The tests hold the bounded map to what section~\ref{sec:skip} claims, on
the board and the city, each compiled with bounds and without.
On points sampled in and around each scene's box, on the GPU: the bounded
map is never below the unbounded one, it has the same sign, it equals it
wherever the unbounded map is at most $0$, and no pair of samples shows a
Lipschitz quotient above the larger of $1$ and the unbounded map's own.
The traced pictures have the same hit mask and the colours agree within
the tolerances of the bundled scenes against the reference
(section~\ref{sec:render-tests}).  Smaller tests check the parts: the
map without bounds is the old one, a skipped input's box follows an
animation, a definition with a margin needs two shape inputs, and the city
is what this chapter says.

@o tests/test_bounds.py
@{# Tangled from chapters/bounds.w: edit the chapter, not this file.
"""The bounded map against the unbounded one, and the city."""

@<Import for the tests of bounding volumes@>

@<Compile the three scenes with bounds and without@>


@<Test the bounded map on sampled points@>


@<Test that bounds keep the picture@>


@<Build a sphere and a far row of spheres@>


@<Test the parts of the bounds@>


@<Test the city@>@}

The scenes are compiled once per module.  The demo has no union whose
second input holds eight primitives, so its bounded map is its unbounded
one; the GPU's tests take the board and the city.  The whole city is a program that
takes minutes to build on llvmpipe (section~\ref{sec:bounds-bench}), too long
for every run of the tests, so the GPU's tests take its first row of
blocks, a hundred primitives with a park, the lamps and the ground.

@d Compile the three scenes with bounds and without
@{PROJECTS = Path(qde.__file__).parent / "projects"
SCENES = {"demo": ("demo.json", "Main"), "board": ("many.json", None),
          "city": (None, None)}
SIZES = {"board": (160, 90), "city": (128, 72)}
SKIPPING = list(SIZES)


@@functools.lru_cache(maxsize=None)
def compiled(name, bounds):
    path, scene = SCENES[name]
    scenes = (load_project(PROJECTS / path) if path else city_project(rows=1)).scenes
    return compile_scene(scenes.find(scene) if scene else scenes.root, bounds=bounds)


def samples(scene, count=20000, seed=5):
    """Points in and around the scene's box (cut to 30 units) and their neighbours
    at random offsets of up to 0.05."""
    low, high = (numpy.clip(corner, -30.0, 30.0) for corner in scene.bounds)
    low, high = low - 1.0, numpy.maximum(high, low + 2.0) + 1.0
    random = numpy.random.default_rng(seed)
    points = random.uniform(low, high, (count, 3))
    return points, points + random.uniform(-0.05, 0.05, (count, 3))@}

@d Test the bounded map on sampled points
@{def test_the_demo_has_no_input_large_enough_to_skip():
    assert compiled("demo", True).glsl == compiled("demo", False).glsl


@@pytest.mark.parametrize("name", SKIPPING)
def test_the_bounded_map_is_a_tighter_bound_of_the_same_sign(name):
    headless_context()
    plain, bounded = compiled(name, False), compiled(name, True)
    assert bounded.glsl.count("qde_box_distance(") > 1
    points, near = samples(plain)
    f, g = sample_map(plain, points)[:, 0], sample_map(bounded, points)[:, 0]
    tolerance = 1e-5 * (1.0 + numpy.abs(f))
    assert (g >= f - tolerance).all()
    assert (numpy.sign(g) == numpy.sign(f))[numpy.abs(f) > 1e-4].all()
    inside = f <= 0.0
    assert numpy.abs(g - f)[inside].max(initial=0.0) <= 1e-5
    step = numpy.linalg.norm(near - points, axis=1)
    quotient = [numpy.abs(sample_map(scene, near)[:, 0] - values) / step
                for scene, values in ((plain, f), (bounded, g))]
    assert quotient[1].max() <= max(1.0, quotient[0].max()) + 1e-2@}

@d Test that bounds keep the picture
@{@@pytest.mark.parametrize("name", SKIPPING)
def test_bounds_keep_the_hit_mask_and_the_colours(name):
    headless_context()
    width, height = SIZES[name]
    frames = []
    for bounds in (False, True):
        renderer = Renderer(constant_parameters=True)
        renderer.set_scene(compiled(name, bounds))
        frames.append(renderer.render(width, height))
        renderer.delete()
    plain, bounded = frames
    assert (plain.hit == bounded.hit).all()
    error = numpy.abs(plain.colour - bounded.colour).max(axis=2)
    assert (error <= 2.0 / 255.0).mean() >= 0.995
    assert plain.hit.mean() > 0.3@}

A small scene shows the parts: a sphere at the origin and, as the second
input of a union, a row of eight spheres that a translation moves along $x$
from $4$ to $8$ over two seconds.

@d Build a sphere and a far row of spheres
@{def far_pair(library):
    """A union of a sphere and an animated translation of a row of eight spheres."""
    graph = NodeGraph()
    near = graph.add_node(library["sphere"]).id
    pair = None
    for k in range(8):
        moved = graph.add_node(library["translate"],
                               {"offset": [-0.5 + k / 7.0, 0.0, 0.0]}).id
        ball = graph.add_node(library["sphere"], {"radius": 0.4}).id
        graph.connect(ball, moved, "shape")
        if pair is None:
            pair = moved
            continue
        joined = graph.add_node(library["union"]).id
        graph.connect(pair, joined, "a")
        graph.connect(moved, joined, "b")
        pair = joined
    away = graph.add_node(library["translate"], {"offset": [4.0, 0.0, 0.0]}).id
    graph.set_curve(away, "offset", 0, Curve((Key(0.0, 4.0, "linear"),
                                              Key(2.0, 8.0, "linear"))))
    graph.connect(pair, away, "shape")
    top = graph.add_node(library["union"]).id
    graph.connect(near, top, "a")
    graph.connect(away, top, "b")
    graph.connect(top, graph.add_node(library["output"]).id, "shape")
    return graph, top@| far_pair @}

Without bounds nothing is skipped; with them the union skips the row, whose
box, written into the slots, follows the animation and is live.

@d Test the parts of the bounds
@{def test_without_bounds_the_map_skips_nothing_and_with_them_the_box_follows_time():
    library = NodeLibrary.load()
    graph, top = far_pair(library)
    assert not Topology.of(graph).skips
    assert "qde_box_distance" not in Topology.of(graph).glsl
    topology = Topology.of(graph, bounds=True)
    (skip,) = topology.skips
    assert skip.node_id == top and skip.port == "b"
    for time, x in ((0.0, 4.0), (1.0, 6.0)):
        scene = topology.bind(graph, origin=(0.0, 0.0, 0.0), time=time)
        box = scene.parameters[skip.slot:skip.slot + 7]
        assert box == pytest.approx([x - 0.9, -0.4, -0.4, x + 0.9, 0.4, 0.4, 0.0])
        assert set(range(skip.slot, skip.slot + 7)) <= set(scene.live)


def test_a_margin_needs_two_shape_inputs(tmp_path):
    sphere = json.loads((BUILTIN_FOLDER / "sphere.json").read_text())
    path = tmp_path / "sphere.json"
    path.write_text(json.dumps({**sphere, "skip": "0.0"}))
    with pytest.raises(DefinitionError, match="skip: only a node with two shape"):
        load_definition(path)@}

The city is tested as a product: it is generated the same every time, the
bundled file is the generated one, it holds at least five hundred
primitives, not copies, and its unions form balanced trees.

@d Test the city
@{def test_the_city_is_generated_the_same_and_holds_five_hundred_primitives():
    document = project_document(city_project())
    assert document == project_document(city_project())
    assert json.loads((PROJECTS / "city.json").read_text()) == document
    project = load_project(PROJECTS / "city.json")
    graph = project.scenes.root.graph
    reached = Topology.of(graph).nodes
    primitives = [r for r in reached if not r.definition.ports]
    assert len(primitives) >= 500
    depth = {}
    for r in reached:
        depth[r.function] = 1 + max((depth.get(f, 0) for f in r.calls.values()),
                                    default=0)
    assert max(depth.values()) <= 3 * math.log2(len(primitives))@}

\section{What bounds buy}
\label{sec:bounds-bench}

The benchmark \texttt{python -m qde.bench.bounds} (run by \texttt{make
bench}, and by \texttt{make pdf} when its table is missing) draws the demo
and the board at $640\times360$ and the city at $320\times180$, each with
bounds and without, with constant parameters (the player's path), all in
one interleaved series of rounds (section~\ref{sec:render-speed}).  Next to
the median frame rate it gives the map evaluations per pixel: primary steps
plus shadow steps, plus, for a pixel that hits, 4 for the normal and 5 for
the ambient occlusion.  That count is nearly the same with and without
bounds, since the tracer takes the same steps; what bounds change is the
cost of one evaluation.  The figure measures cities of 1, 2, 3 and all 6
rows of blocks in the same way, at $320\times180$.

@o qde/bench/bounds.py
@{# Tangled from chapters/bounds.w: edit the chapter, not this file.
"""python -m qde.bench.bounds: frame rates with bounding volumes and without.

Writes build/bench/bounds.csv, bounds_sizes.csv and bounds_numbers.tex."""

@<Import for the benchmark of bounding volumes@>

CASES = (("demo", 640, 360), ("board", 640, 360), ("city", 320, 180))
CITY_ROWS = (1, 2, 3)
OUTPUT = Path(qde.__file__).resolve().parent.parent / "bench" / "bounds.csv"


@<Load the scenes of the benchmark of bounding volumes@>


@<Measure every scene with bounds and without, interleaved@>


@<Write the tables of bounding volumes@>


@<Write the rows of the table of bounding volumes@>


if __name__ == "__main__":
    main()@| CASES CITY_ROWS @}

@d Load the scenes of the benchmark of bounding volumes
@{def bench_scene(name):
    """The scene called name: demo, board or city."""
    projects = Path(qde.__file__).parent / "projects"
    if name == "demo":
        return load_project(projects / "demo.json").scenes.find("Main")
    file = {"board": "many.json", "city": "city.json"}[name]
    return load_project(projects / file).scenes.root


def evaluations(measurement):
    """Map evaluations per pixel: steps, shadow steps, normal and occlusion."""
    return (measurement.mean_steps + measurement.mean_shadow_steps
            + 9.0 * measurement.hits)@| bench_scene @}

@d Measure every scene with bounds and without, interleaved
@{def main():
    """Measure; write the tables and print them."""
    headless_context()
    plans = [(name, width, height, bench_scene(name))
             for name, width, height in CASES]
    plans += [(f"city/{rows}", 320, 180, city_project(rows=rows).scenes.root)
              for rows in CITY_ROWS]
    configurations, rows = [], []
    for name, width, height, measured in plans:
        for bounds in (False, True):
            renderer = Renderer(constant_parameters=True)
            renderer.set_scene(compile_scene(measured, bounds=bounds))
            primitives = sum(not n.definition.ports and n.definition.output == "sdf"
                             for n in measured.graph.nodes)
            configurations.append((renderer, width, height, TracingOptions(),
                                   ShadingOptions()))
            rows.append((name, width, height, bounds, primitives))
    results = measure_together(configurations)
    for (renderer, *_), row, result in zip(configurations, rows, results):
        renderer.delete()
        print("{:>8} {:>4}x{:<4} bounds {:d}: {:6.2f} fps, {:6.1f} evaluations"
              .format(*row[:4], result.fps_median, evaluations(result)))
    write_tables(rows, results)@}

@d Write the tables of bounding volumes
@{def write_tables(rows, results):
    """bounds.csv (the three scenes), bounds_sizes.csv (the cities, for the figure)
    and bounds_numbers.tex (the ratios the chapter quotes)."""
    header = ("scene", "width", "height", "bounds", "fps_median",
              "evaluations_per_pixel")
    lines = [(name, width, height, int(bounds), f"{result.fps_median:.2f}",
              f"{evaluations(result):.1f}")
             for (name, width, height, bounds, _), result in zip(rows, results)]
    write_csv(OUTPUT, [header, *(line for line in lines if "/" not in line[0])])
    sizes = [(name, primitives, int(bounds), f"{result.fps_median:.2f}")
             for (name, _, _, bounds, primitives), result in zip(rows, results)
             if name.startswith("city")]
    write_csv(OUTPUT.with_name("bounds_sizes.csv"),
              [("scene", "primitives", "bounds", "fps_median"), *sizes])
    fps = {(name, bounds): result.fps_median
           for (name, _, _, bounds, _), result in zip(rows, results)}
    words = {"demo": "Demo", "board": "Board", "city": "City"}
    commands = [f"\\newcommand{{\\bounds{words[name]}Ratio}}"
                f"{{{fps[name, True] / fps[name, False]:.2f}}}" for name, *_ in CASES]
    commands.append(f"\\newcommand{{\\boundsCityFps}}{{{fps['city', True]:.2f}}}")
    write_file(OUTPUT.with_name("bounds_numbers.tex"), "\n".join(commands) + "\n")
    write_file(OUTPUT.with_name("bounds_table.tex"), table_rows(rows, results))
    print(f"wrote {OUTPUT}")@| write_tables @}

The chapter's table is written as its rows, which the chapter puts between
its header and its rule.

@d Write the rows of the table of bounding volumes
@{def table_rows(rows, results):
    """The rows of the chapter's table: scene, size, primitives, and for each way
    the frame rate and the evaluations per pixel, then the ratio of the rates."""
    found = {(row[0], row[3]): (row, result) for row, result in zip(rows, results)}
    lines = []
    for name, width, height in CASES:
        (_, _, _, _, primitives), plain = found[name, False]
        bounded = found[name, True][1]
        lines.append(f"{name} & ${width}\\times{height}$ & {primitives} & "
                     f"{plain.fps_median:.2f} & {evaluations(plain):.1f} & "
                     f"{bounded.fps_median:.2f} & {evaluations(bounded):.1f} & "
                     f"{bounded.fps_median / plain.fps_median:.2f} \\\\")
    return "\n".join(lines) + "\n"@| table_rows @}

\input{bench/bounds_numbers.tex}

\begin{table}[t]
\centering
\begin{tabular}{@@{}lrrrrrrr@@{}}
\toprule
& & & \multicolumn{2}{c}{without bounds} & \multicolumn{2}{c}{with bounds} & \\
Scene & Size & Primitives & fps & evaluations & fps & evaluations & ratio \\
\midrule
\csname @@@@input\endcsname bench/bounds_table.tex
\bottomrule
\end{tabular}
\caption{Frame rates (medians of interleaved rounds) and map evaluations per
pixel with bounding volumes and without, constant parameters, on the
machine of the render benchmark; the ratio is that of the frame rates.}
\label{tab:bounds}
\end{table}

\begin{figure}[t]
\centering
\includegraphics[width=0.62\textwidth]{figures/bounds.pdf}
\caption{Frame rate against the number of primitives: the city's first 1, 2
and 3 rows of blocks and the whole city, at $320\times180$, with bounding
volumes and without.}
\label{fig:bounds}
\end{figure}

Table~\ref{tab:bounds} gives the measurements, and they are a negative
result.  With bounds the city runs at \boundsCityRatio{} times its frame
rate without them (\boundsCityFps{} frames per second), the board at
\boundsBoardRatio{} times; the demo, which has no input large enough to
skip, compiles to the same program both ways, and its ratio of
\boundsDemoRatio{} is the noise of the machine.  The evaluations per pixel
are the same both ways, as section~\ref{sec:skip} says they must be: the
tracer takes the same steps.  What should have changed is the cost of one
evaluation, and on llvmpipe it grows: the box tests and the masked branches
are added, and nothing is taken away, because llvmpipe runs a conditional's
arm whether or not any lane needs it (section~\ref{sec:skip-compiler}).
Figure~\ref{fig:bounds} shows the same for cities of growing size: both
curves fall with the number of primitives, the bounded one below the other.
The same was seen, while this chapter was written and not by the
benchmark, with the plain per-pixel \texttt{if} before the vote was added,
and with a threshold of two primitives instead of eight, which made the
loss larger and the programs slower to compile.

So bounds are off by default.  The mechanism is kept, because it is exact
(its tests hold), because on a GPU, whose groups of pixels branch as one,
the skipped work is not run at all, and because the same boxes would serve
a form of skipping that llvmpipe can run, a loop whose iterations visit
only the sub-graphs near the point; none of this was measured here, for
want of a GPU, and the thesis claims no speed-up from it.  The board gains
nothing for another reason as well: it is a chain, its 64 pieces hang one
below the other from a chain of unions, each union's second input one
piece, too small to skip; regrouping such a chain into a balanced tree,
which the union's associativity permits, is left for later.  The city's
program is large, and the driver takes minutes to compile it on llvmpipe,
with bounds or without; that is a matter for the compile time.

The figure reads the cities' table and draws the frame rate against the
number of primitives, with bounds and without.

@o qde/bench/bounds_figure.py
@{# Tangled from chapters/bounds.w: edit the chapter, not this file.
"""python -m qde.bench.bounds_figure PATH: frame rate against primitive count."""

@<Import for the figure of bounding volumes@>


def main(arguments=None):
    """Draw build/bench/bounds_sizes.csv into PATH (by default
    build/figures/bounds.pdf)."""
    arguments = sys.argv[1:] if arguments is None else arguments
    build = Path(qde.__file__).resolve().parent.parent
    path = Path(arguments[0]) if arguments else build / "figures" / "bounds.pdf"
    with open(build / "bench" / "bounds_sizes.csv", newline="") as table:
        rows = list(csv.DictReader(table))
    figure, axes = plt.subplots(figsize=(4.2, 2.4))
    for bounds, label, mark in (("0", "without bounds", "o--"),
                                ("1", "with bounds", "s-")):
        points = sorted((int(r["primitives"]), float(r["fps_median"]))
                        for r in rows if r["bounds"] == bounds)
        axes.plot(*zip(*points), mark, label=label, ms=3, lw=0.8)
    axes.set(xlabel="primitives", ylabel="frames per second", ylim=(0, None))
    axes.legend(frameon=False)
    figure.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())@}
