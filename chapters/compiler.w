\chapter{The compiler}
\label{chap:compiler}

The compiler turns the node graph of a scene into what the renderer runs: a
GLSL function \texttt{qde\_map} that gives, for a point, the distance to the
scene and the material there; the values of all parameters, to be uploaded
as uniforms; the scene's materials, camera and lights; and, as a second
rendering of the same graph, a numpy function that computes the same map for
many points at once in double precision.  This chapter describes how.

Three ideas carry it.  First, \emph{only what the output reaches} is
compiled: a node that is not connected, directly or through others, to the
scene's output node costs nothing, however large the graph around it.
Second, every reached distance node becomes \emph{one} GLSL function, which
calls the functions of the nodes that feed it; a node that feeds three others
is still emitted once, because the graph is a DAG and not a tree.  Third,
\emph{values are not code}: every parameter of every reached node lives in
one uniform array, \texttt{qde\_params}, and the GLSL reads it from there.
Changing a radius changes a number in that array and nothing in the text, so
the renderer uploads it and compiles nothing.  Only a change of the graph's
shape can change the text, and then the compiler says so.

\section{What the compiler makes}

The result of a compilation is a frozen value, the \emph{compiled scene}.
Its fields are the interface between the compiler and the renderer
(chapter~\ref{chap:rendering}):

\begin{center}
\begin{tabular}{@@{}lp{0.72\textwidth}@@{}}
\toprule
Field & Meaning \\
\midrule
\texttt{glsl} & GLSL 3.30 text without a \texttt{\#version} line: the
  declaration \texttt{uniform float qde\_params[$n$];} ($n\ge1$), helper
  functions, one function per reached distance node, and \texttt{vec2
  qde\_map(vec3 p)}: in \texttt{x} the distance, already divided by the
  Lipschitz factor of any node that has one (section~\ref{sec:twisted-box}),
  so that it is safe to step by; in \texttt{y} the material index.  The
  point \texttt{p} is taken relative to \texttt{origin}
  (section~\ref{sec:origin}). \\
\texttt{parameters} & The current values for \texttt{qde\_params}, float32. \\
\texttt{origin} & The point of world space, in double precision, that
  \texttt{p} $= 0$ of the GLSL map stands for: the camera's position unless
  the caller chose another. \\
\texttt{topology\_key} & A digest of \texttt{glsl}: two compiled scenes have
  the same key exactly when they have the same text. \\
\texttt{evaluate(points)} & The numpy map: $(N,3)$ points of world space
  in, $(N,2)$ distances and materials out, float64. \\
\texttt{materials} & The materials by index; index 0 is the default. \\
\texttt{camera}, \texttt{lights} & The scene's camera (a default one when
  the scene has none) and its lights. \\
\texttt{effects} & The records of the post-processing effects connected to
  the output, in the order of their connections
  (chapter~\ref{chap:post-processing}). \\
\texttt{source\_map} & Triples (first line, last line, node id) of the
  \texttt{glsl} text, so that a compile error can name its node. \\
\texttt{live} & The slots that an animation changes
  (section~\ref{sec:live-slots}). \\
\texttt{warnings} & Pairs (node id, sentence), one for each node that cannot
  keep its promise for the current values (section~\ref{sec:bounds}). \\
\texttt{bounds} & The low and high corner of a box that holds the scene's
  solid, in world space. \\
\bottomrule
\end{tabular}
\end{center}

@o qde/compiler/compiled.py
@{# Tangled from chapters/compiler.w: edit the chapter, not this file.
"""The compiled scene: what the compiler hands to the renderer."""

@<Import for the compiled scene@>


@<Hold a compiled scene@>@}

The numpy map is the one field that is a function.  It is stored as a
private field and called through \texttt{evaluate}, which checks the points
and always returns a fresh $(N,2)$ float64 array.

@d Hold a compiled scene
@{@@dataclass(frozen=True, eq=False)
class CompiledScene:
    """A compiled scene: GLSL map, uniform values, records and the same map in numpy."""

    glsl: str
    parameters: numpy.ndarray
    topology_key: str
    materials: tuple
    camera: Camera
    lights: tuple
    source_map: tuple
    origin: tuple
    live: tuple
    _evaluator: object = field(repr=False)
    warnings: tuple = ()
    bounds: tuple = None
    effects: tuple = ()

    def evaluate(self, points):
        """The map at points (N, 3): (N, 2) float64 distances and material indices."""
        points = numpy.array(points, dtype=numpy.float64)
        if points.ndim != 2 or points.shape[1] != 3:
            raise ValueError(f"expected points of shape (N, 3), got {points.shape}")
        values = numpy.broadcast_to(self._evaluator(points), (len(points), 2))
        return numpy.array(values, dtype=numpy.float64)@| CompiledScene @}

One function makes a compiled scene from a scene, and it reads as the
summary of this chapter: find the graph's \emph{topology}, then bind the
graph's values to it.  The two halves are the next two sections; how a scene
that keeps changing is compiled again and again is the subject of
section~\ref{sec:following}.

@o qde/compiler/compilation.py
@{# Tangled from chapters/compiler.w: edit the chapter, not this file.
"""Compiling a scene, once or as it changes."""

@<Import for the compilation module@>


def compile_scene(scene, origin=None, bounds=False):
    """Compile a scene's graph into GLSL, values, records and a numpy evaluator.

    The GLSL map takes points relative to origin, a point of world space; by default
    the camera's position. With bounds, its unions skip inputs whose boxes are far
    (chapter on bounding volumes; it does not pay on llvmpipe)."""
    return Topology.of(scene.graph, bounds).bind(scene.graph, origin)


@<Follow a scene and say what each change needs@>@| compile_scene @}

\section{The topology of a graph}

A compilation has two halves.  The first depends only on the graph's
shape: which nodes the output reaches, in which order their functions
are emitted, where in \texttt{qde\_params} each of their parameters lives,
which material index each material node has, and the GLSL text.  This half
we call the graph's \emph{topology}.  The second half reads the current
values: it fills the parameter array, makes the records and builds the numpy
evaluator.  Keeping the halves apart is what makes a value change cheap: the
topology of the last compilation still holds, and only the second half runs
again (section~\ref{sec:following}).

@o qde/compiler/topology.py
@{# Tangled from chapters/compiler.w: edit the chapter, not this file.
"""The topology of a graph: reached nodes, their order, parameter slots and GLSL."""

@<Import for the topology module@>


@<Describe a reached distance node@>


@<Derive the topology of a graph and bind it to the graph's values@>


@<Find the nodes that the output reaches@>


@<Name the function that a shape input calls@>


@<Give each parameter its slots@>


@<Plan which nodes work relative to the origin@>


@<Find the inputs that a union may skip@>


@<Read a node's values for its numpy form@>


@<Measure a node's box, its derived values and its warnings@>@}

The class \texttt{Topology} holds the first half; its two methods derive it
from a graph and bind a graph's current values to it.  The functions after
it in the module are the steps of the derivation.

@d Derive the topology of a graph and bind it to the graph's values
@{@@dataclass(frozen=True)
class Topology:
    """What the compiler derives from a graph's shape alone; it binds the values."""

    nodes: tuple
    records: tuple
    parameter_count: int
    sink: str
    root: str
    folds: tuple = ()
    unfoldings: tuple = ()
    skips: tuple = ()
    glsl: str = ""
    source_map: tuple = ()
    key: str = ""

    @<Derive the topology of a graph@>

    @<Bind the values of a graph to its topology@>@| Topology @}

The fields hold the reached distance nodes in the walk's order, the ids of
the reached nodes that make cameras and lights, the length of
\texttt{qde\_params}, the output node, the function that \texttt{qde\_map}
calls, the plan for evaluating relative to the camera
(section~\ref{sec:origin}), and the generated text with its source map and
key.

For each reached distance node the topology records the name of its
generated GLSL function, the function that each of its shape inputs calls,
the slots of its parameters and, for a material node, its material index.

@d Describe a reached distance node
@{@@dataclass(frozen=True)
class ReachedNode:
    """A distance node that the output reaches, as the compiler places it."""

    node_id: str
    definition: NodeDefinition
    function: str
    calls: dict
    slots: dict
    material: int = None@| ReachedNode @}

\subsection{Reaching the nodes}

The walk starts at the output node and follows every connection upstream.
It is a depth-first search that appends a node after all the nodes that feed
it (post-order), so that in the resulting list every node comes after its
inputs, which is the order in which GLSL needs its functions declared.  A node
reached twice is appended once.  The ports are followed in the order of the
definition's inputs and, within a port, in the order of its connections, so
the list depends only on the graph's shape, never on node ids or on the order
in which nodes were added.  The walk keeps its own stack rather than
recursing, so a long chain of nodes cannot exhaust Python's recursion limit.

@d Find the nodes that the output reaches
@{def _reached(graph):
    """The ids of the nodes the output reaches, each after the nodes that feed it."""
    sink = graph.sink()
    if sink is None:
        return []
    sources = {}
    for c in graph.connections:
        sources.setdefault((c.target, c.input), []).append(c.source)

    def feeding(node_id):
        ports = graph.node(node_id).definition.ports
        return iter([s for p in ports for s in sources.get((node_id, p.name), [])])
    order, seen, stack = [], {sink.id}, [(sink.id, feeding(sink.id))]
    while stack:
        node_id, waiting = stack[-1]
        source = next((s for s in waiting if s not in seen), None)
        if source is None:
            stack.pop()
            order.append(node_id)
        else:
            seen.add(source)
            stack.append((source, feeding(source)))
    return order@}

\subsection{Parameter slots}

Each parameter of a reached distance node that its GLSL form uses gets as
many consecutive slots of \texttt{qde\_params} as it has floats
(chapter~\ref{chap:node-definitions}); a node with a Lipschitz factor gets one
more slot for it, and each derived value that the GLSL form reads
(section~\ref{sec:bounds}) as many as it has floats.  Parameters that the GLSL form does not mention, such as
the colour of a material, get none: they reach the renderer through the
records.  Which names a form mentions is a property of its text and is
found by the same tokenizer that substitutes them
(section~\ref{sec:substitution}).

@d Give each parameter its slots
@{def _slots(definition, first):
    """Slots from first on for the parameters the GLSL uses, and the next free slot.

    The slots map name -> (first slot, input); input is None for the Lipschitz
    factor and a Derived for a derived value."""
    used = glsl_names(definition.glsl)
    slots = {}
    for entry in definition.parameters:
        if entry.name in used:
            slots[entry.name] = (first, entry)
            first += entry.size
    if definition.lipschitz is not None:
        slots["lipschitz"] = (first, None)
        first += 1
    for entry in definition.derived:
        if entry.name in used:
            slots[entry.name] = (first, entry)
            first += entry.size
    return slots, first@}

With the reached nodes and their slots the topology is complete.  Each
distance node gets the function name \texttt{qde\_n$k$}, $k$ its position
among the reached distance nodes; each material node the next material
index, counting from 1.  A shape input calls the function of the node
connected to it or, when nothing is connected, \texttt{qde\_empty}, the empty
shape, whose distance is $10^{20}$ everywhere.  The empty shape is the
neutral element of the union, so a union with one input connected is that
input, and a scene whose output has no shape shows the background.  The
nodes that make cameras and lights are kept for the second half.  Last,
the plan of section~\ref{sec:origin} decides which nodes work relative to
the camera; it may add slots and small functions of its own.

@d Derive the topology of a graph
@{@@classmethod
def of(cls, graph, bounds=False):
    """The topology of graph: what the output reaches and how it is laid out; with
    bounds, unions skip an input whose box is far (chapter on bounding volumes)."""
    nodes, records, functions, count, materials = [], [], {}, 0, 0
    for node_id in _reached(graph):
        definition = graph.node(node_id).definition
        if definition.output != "sdf":
            records += [node_id] if definition.record else []
            continue
        functions[node_id] = f"qde_n{len(nodes) + 1}"
        calls = {port.name: _called(graph, functions, node_id, port.name)
                 for port in definition.ports}
        slots, count = _slots(definition, count)
        material = None
        if definition.record == "material":
            materials += 1
            material = materials
        nodes.append(ReachedNode(node_id, definition, functions[node_id], calls, slots,
                                 material))
    sink = graph.sink()
    shapes = [p.name for p in sink.definition.ports if p.type == "sdf"] if sink else []
    root = _called(graph, functions, sink.id, shapes[0]) if shapes else EMPTY
    folds, unfoldings, count = _fold(graph, nodes, sink, count)
    skips, count = _skips(nodes, count) if bounds else ((), count)
    topology = cls(tuple(nodes), tuple(records), max(count, 1), sink and sink.id, root,
                   folds, unfoldings, skips)
    glsl, source_map = generate_glsl(topology)
    return dataclasses.replace(topology, glsl=glsl, source_map=source_map,
                               key=hashlib.sha256(glsl.encode()).hexdigest())@}

The output node's shape input, like every other, calls the function of the
node connected to it, or the empty shape when there is none.

@d Name the function that a shape input calls
@{def _called(graph, functions, node_id, port):
    """The GLSL function that the shape input port of node_id calls."""
    connected = graph.connections_into(node_id, port)
    return functions[connected[0].source] if connected else EMPTY@}

\section{Generating GLSL}
\label{sec:substitution}

A node's GLSL form is written with the names of its own inputs: the
sphere says \texttt{length(p) - radius}, the translation
\texttt{shape(p - offset)}.  To place it in a shader, the compiler replaces
those names by what they stand for in this scene.  A parameter becomes its
slots, read back in its own type:

\begin{center}
\begin{tabular}{@@{}ll@@{}}
\toprule
Parameter & In the generated GLSL \\
\midrule
\texttt{float} & \texttt{qde\_params[$k$]} \\
\texttt{int}, \texttt{enum} & \texttt{int(qde\_params[$k$])} \\
\texttt{bool} & \texttt{(qde\_params[$k$] != 0.0)} \\
\texttt{vec3}, \texttt{colour} & \texttt{vec3(qde\_params[$k$], qde\_params[$k+1$], qde\_params[$k+2$])} \\
\bottomrule
\end{tabular}
\end{center}

A shape input becomes the name of the function it calls; a helper function
of the definition becomes the name generated for it; \texttt{lipschitz}
becomes its slot and \texttt{material} the node's material index.  Every
name that the generated text declares at its top level is thus made by the
compiler and begins with \texttt{qde\_}; the only names taken from the files
are the local variables and arguments inside a form's functions, which cannot
collide with anything outside them.

The replacement works on tokens, not on characters, so that the \texttt{a}
of a union is replaced but the \texttt{a} in \texttt{first.a} or in
\texttt{max} is not.  A token is a number, an identifier, a run of blanks
or any other single character; an identifier right after a dot is a swizzle
or a field and stays as it is.  Numbers are tokens of their own so that the
exponent of \texttt{1e20} is not taken for a name.

@o qde/compiler/glsl.py
@{# Tangled from chapters/compiler.w: edit the chapter, not this file.
"""GLSL generation: generated names substituted into the nodes' forms, and qde_map."""

@<Import for the GLSL generator@>

EMPTY = "qde_empty"

@<Split GLSL text into tokens@>


@<Read a parameter back from its slots@>


@<Read how a form hands its point to its shape inputs@>


@<Turn the calls of a form at its point into values@>


@<Plan which combinators are evaluated together@>


@<Write the distance to a box in GLSL@>


@<Assemble the GLSL of a topology@>@| EMPTY @}

@d Split GLSL text into tokens
@{_NUMBER = r"\d+\.?\d*(?:[eE][+-]?\d+)?|\.\d+(?:[eE][+-]?\d+)?"
_TOKEN = re.compile(_NUMBER + r"|[A-Za-z_]\w*|\s+|.", re.DOTALL)


@@functools.lru_cache(maxsize=None)
def _tokens(text):
    """The tokens of text, each flagged True if it is a name that may be substituted."""
    tokens, previous = [], ""
    for token in _TOKEN.findall(text):
        name = (token[0].isalpha() or token[0] == "_") and previous != "."
        tokens.append((token, name))
        if not token.isspace():
            previous = token
    return tuple(tokens)


def glsl_names(text):
    """The identifiers that text uses and that a substitution could replace."""
    return {token for token, name in _tokens(text) if name}


def substitute(text, replacements):
    """text with every replaceable identifier found in replacements replaced."""
    return "".join(replacements.get(token, token) if name else token
                   for token, name in _tokens(text))@| glsl_names substitute @}

@d Read a parameter back from its slots
@{def _read_back(entry, first):
    slots = [f"qde_params[{first + index}]" for index in range(entry.size)]
    if entry.type in ("int", "enum"):
        return f"int({slots[0]})"
    if entry.type == "bool":
        return f"({slots[0]} != 0.0)"
    if entry.size == 1:
        return slots[0]
    return f"vec{entry.size}({', '.join(slots)})"


def _replacements(reached, helpers):
    """What each name of a reached node's GLSL form stands for in the shader."""
    names = dict(helpers)
    names.update(reached.calls)
    for name, (first, entry) in reached.slots.items():
        names[name] = _read_back(entry, first) if entry else f"qde_params[{first}]"
    if reached.material is not None:
        names["material"] = f"{reached.material}.0"
    return names@}

The shader is assembled in four parts: the uniform array, the helper
functions, the node functions and the map.  Helper functions come first,
each definition's once, however many of its nodes the scene holds; their
names are \texttt{qde\_h$k$}, numbered in the order of first use.  Then the
empty shape, if a shape input is left unconnected, and then one function per
reached node, in the order of the walk, each followed by the unfoldings
that call it (section~\ref{sec:origin}).  While it writes, the generator
counts lines and notes for each function the lines it occupies and the node
it belongs to; a helper's lines belong to the first node that uses it.

@d Assemble the GLSL of a topology
@{def generate_glsl(topology):
    """The GLSL of a topology and its source map of (first line, last line, node id)."""
    lines = [f"uniform float qde_params[{topology.parameter_count}];"]
    source_map, helpers, count = [], {}, 0

    def emit(text, node_id):
        first = len(lines) + 2
        lines.extend(["", *text.split("\n")])
        if node_id is not None:
            source_map.append((first, len(lines), node_id))
    for reached in topology.nodes:
        if reached.definition not in helpers:
            names = helpers[reached.definition] = {}
            for name, _ in reached.definition.glsl_helpers:
                count += 1
                names[name] = f"qde_h{count}"
            for _, text in reached.definition.glsl_helpers:
                emit(substitute(text, names), reached.node_id)
    if topology.root == EMPTY or any(EMPTY in r.calls.values() for r in topology.nodes):
        emit(f"vec2 {EMPTY}(vec3 p) {{\n    return vec2(1e20, 0.0);\n}}", None)
    if topology.skips:
        emit(BOX_DISTANCE, None)
    leaving = {(u.caller, u.port): u.function for u in topology.unfoldings}
    plan = SharingPlan(topology, leaving)
    for reached in topology.nodes:
        names = _replacements(reached, helpers[reached.definition])
        names.update(plan.called[reached.node_id])
        @<Emit the functions of a reached node@>
        @<Emit the unfoldings that call the node@>
    root = next((function for (caller, _), function in leaving.items()
                 if caller == topology.sink), topology.root)
    emit(f"vec2 qde_map(vec3 p) {{\n    return {root}(p);\n}}", topology.sink)
    return "\n".join(lines) + "\n", tuple(source_map)@| generate_glsl @}

\subsection{Shared nodes are evaluated once}
\label{sec:sharing}

A node may feed several others, and if each of them called the node's
function, a union that takes one node into both of its inputs would call
it twice, and twenty such unions stacked on each other would call the
first node $2^{20}$ times per evaluation of the map.  The GLSL compiler
inlines every call, so the program would also be $2^{20}$ times as long:
the hardening issue reported over a minute of compiling for a twenty-level
``diamond'' of this kind.  Within one map
evaluation, though, most nodes are asked for their distance at one point
only.  A node that calls each of its shape inputs at its own point $p$ and
uses $p$ for nothing else (section~\ref{sec:origin} calls it a node that
passes its point on unchanged: the unions, intersections, smooth blends
and materials) needs only the values of its inputs, not their functions.
Such a node is a \emph{combinator}, and it is emitted as a function of
values, \texttt{qde\_v$k$}, with each call \texttt{a(p)} of its form
replaced by a parameter.

A group of combinators that call one another at the same point is then
evaluated in straight-line code, each once, in the function of the
combinator where the group is entered: its \emph{entry}, a combinator that
something other than a combinator calls (the map, an unfolding, or a node
that moves the point).  The entry's function \texttt{qde\_n$k$} calls every
node below the group once, in the order of the walk, keeps the results in
variables, and passes them to the value functions in the same order.  A
combinator that is only ever reached from other combinators at their point
needs no function of a point at all.  Nodes that move the point keep their
functions, since their inputs are asked at another point.  So every node is
evaluated once per evaluation of the map at each point at which the map
asks for it, whatever the shape of the graph, and the program grows with
the number of nodes (section~\ref{sec:hostile-files} tests a twenty-level
diamond and a braid).  One case costs a factor of two: a folded combinator
(section~\ref{sec:origin}) reaches each input that is not folded through an
unfolding of its own, so two such inputs that share the nodes below them
are two groups, and the shared part is evaluated once in each.

@d Plan which combinators are evaluated together
@{class SharingPlan:
    """Which reached nodes are combinators, which of them are entries, and the
    function that each shape input of each node calls."""

    def __init__(self, topology, leaving):
        self.nodes = {r.function: r for r in topology.nodes}
        self.combinators = {r.node_id for r in topology.nodes
                            if r.definition.ports and moved_point(r.definition) == ""}
        self.called = {r.node_id: {port: leaving.get((r.node_id, port), function)
                                   for port, function in r.calls.items()}
                       for r in topology.nodes}
        root = next((function for (caller, _), function in leaving.items()
                     if caller == topology.sink), topology.root)
        entered = {root} | {u.callee for u in topology.unfoldings}
        entered |= {function for r in topology.nodes if r.node_id not in self.combinators
                    for function in self.called[r.node_id].values()}
        self.entries = {self.nodes[f].node_id for f in entered if f in self.nodes}
        self.by_id = {r.node_id: r for r in topology.nodes}
        self.order = {r.node_id: index for index, r in enumerate(topology.nodes)}
        self.skips = {skip.node_id: skip for skip in topology.skips}

    @<Find the combinators and inputs of a group@>

    @<Write the straight-line evaluation of a group@>

    @<Write the lazy evaluation of a group that skips inputs@>

    @<Evaluate a group's value, a skipped input in a branch@>

    @<Open and close the branch of a skipped input@>@| SharingPlan @}

@d Find the combinators and inputs of a group
@{def group(self, entry):
    """The combinators evaluated in entry's function, inputs first, and the
    functions (of a point) that they call."""
    members, outside, waiting = {entry}, [], [entry]
    while waiting:
        for function in self.called[waiting.pop()].values():
            callee = self.nodes.get(function)
            if callee is not None and callee.node_id in self.combinators:
                if callee.node_id not in members:
                    members.add(callee.node_id)
                    waiting.append(callee.node_id)
            elif function not in outside:
                outside.append(function)
    return sorted(members, key=self.order.get), outside@}

@d Write the straight-line evaluation of a group
@{def straight_line(self, entry):
    """The body of an entry's function: every input of its group once, then every
    combinator of the group once, then the entry's value."""
    members, outside = self.group(entry)
    if any(node_id in self.skips for node_id in members):
        return self.lazy_line(entry, members, outside)
    lines = [f"vec2 qde_i{index + 1} = {function}(p);"
             for index, function in enumerate(outside)]
    value = {function: f"qde_i{index + 1}" for index, function in enumerate(outside)}
    for node_id in members:
        reached = self.by_id[node_id]
        value[reached.function] = "qde_c" + reached.function[len("qde_n"):]
        inputs = ", ".join(value[self.called[node_id][port.name]]
                           for port in reached.definition.ports)
        lines.append(f"vec2 {value[reached.function]} = "
                     f"{_value_function(reached)}({inputs});")
    return "\n".join(lines) + f"\nreturn {value[self.by_id[entry].function]};"@}

A combinator's value function takes one parameter per shape input,
\texttt{qde\_in1}, \texttt{qde\_in2} and so on in the order of the inputs;
the calls of its form become reads of the parameters.  A
node that is not a combinator, or a combinator that is an entry, also gets
its function of a point, the first with its own body, the second with the
straight-line evaluation of its group.

@d Emit the functions of a reached node
@{title = f"// {reached.definition.id}\n"
if reached.node_id in plan.combinators:
    ports = [port.name for port in reached.definition.ports]
    names.update({port: f"qde_in{index + 1}" for index, port in enumerate(ports)})
    body = substitute(as_values(reached.definition.glsl, ports), names)
    parameters = ", ".join(f"vec2 qde_in{index + 1}" for index in range(len(ports)))
    emit(f"{title}vec2 {_value_function(reached)}({parameters}) {{\n"
         + textwrap.indent(body, "    ") + "\n}", reached.node_id)
if reached.node_id not in plan.combinators:
    body = substitute(reached.definition.glsl, names)
elif reached.node_id in plan.entries:
    body = plan.straight_line(reached.node_id)
else:
    body = None
if body is not None:
    emit(f"{title}vec2 {reached.function}(vec3 p) {{\n"
         + textwrap.indent(body, "    ") + "\n}", reached.node_id)@}

@d Turn the calls of a form at its point into values
@{def as_values(text, ports):
    """text with each call port(p) of a shape input replaced by the name port."""
    out, tokens, index = [], _tokens(text), 0
    while index < len(tokens):
        token, name = tokens[index]
        call = [t for t, _ in tokens[index + 1:index + 8] if not t.isspace()][:3]
        if name and token in ports and call == ["(", "p", ")"]:
            out.append(token)
            index += 1
            while tokens[index][0] != ")":
                index += 1
        else:
            out.append(token)
        index += 1
    return "".join(out)


def _value_function(reached):
    return "qde_v" + reached.function[len("qde_n"):]@| as_values @}

\section{Binding the values}
\label{sec:binding}

The second half of a compilation reads the graph's current values into a
topology.  Each parameter that has slots is encoded into them; the Lipschitz
factor of a node is computed from its definition's formula and the node's
values and written into its slot.  The records come next: the default
material followed by those of the material nodes in index order, the first
camera the output reaches (or the default camera), the lights and the
post-processing effects, each in the order of their connections.  Last, the numpy evaluator is built.  None of this
touches the GLSL text, and neither does the origin of the GLSL map, which is
the camera's position unless the caller names another
(section~\ref{sec:origin}).

@d Bind the values of a graph to its topology
@{def bind(self, graph, origin=None, time=0.0, editing=frozenset()):
    """The compiled scene of this topology with the values of graph at scene time
    time; its GLSL map works relative to origin (by default the camera's position).
    The inputs of the nodes in `editing` are live, as if animated."""
    parameters = numpy.zeros(self.parameter_count, dtype=numpy.float32)
    environments, boxes, warnings = {}, {EMPTY: EMPTY_BOX}, []
    for reached in self.nodes:
        node = graph.node(reached.node_id)
        environment = environments[reached.node_id] = _values(node, time)
        boxes[reached.function], said = _measure(reached, environment, boxes)
        warnings += said
        for name, (first, entry) in reached.slots.items():
            if entry is None:
                factor = reached.definition.lipschitz.evaluate(environment)
                value = (float(numpy.asarray(factor).reshape(-1)[0]),)
                environment[name] = numpy.array(value)
            elif isinstance(entry, Derived):
                value = tuple(environment[name].tolist())
            else:
                value = entry.encode(node.value_at(name, time))
            parameters[first:first + len(value)] = value
        if reached.material is not None:
            environment["material"] = numpy.array([float(reached.material)])
    materials = [_record(graph.node(r.node_id), time) for r in self.nodes if r.material]
    makers = [graph.node(node_id) for node_id in self.records]
    cameras = [_record(n, time) for n in makers if n.definition.record == "camera"]
    lights = [_record(n, time) for n in makers if n.definition.record == "light"]
    effects = [_record(n, time) for n in makers if n.definition.output == "post"]
    camera = cameras[0] if cameras else Camera()
    moving = origin is None and any(n.curves or n.id in editing for n in makers
                                    if n.definition.record == "camera")
    origin = numpy.array(camera.position if origin is None else origin, dtype=float)
    @<Write the frame origins of the folded nodes into the parameters@>
    return CompiledScene(self.glsl, parameters, self.key, (Material(), *materials),
                         camera, tuple(lights), self.source_map, tuple(origin.tolist()),
                         self.live_slots(graph, moving, editing),
                         build_evaluator(self, environments), tuple(warnings),
                         tuple(corner.tolist() for corner in boxes[self.root]),
                         tuple(effects))

@<Find the parameter slots that an animation changes@>@}

The numpy forms see each parameter as an array of its floats, in the shape
the formula language expects: a radius has shape $(1)$, an offset $(3)$.

@d Read a node's values for its numpy form
@{def _values(node, time):
    """A node's parameter values at scene time time as the arrays its numpy form
    reads."""
    return {entry.name: numpy.array(entry.encode(node.value_at(entry.name, time)),
                                    dtype=float)
            for entry in node.definition.parameters}


def _record(node, time):
    return node.definition.make_record(node.values_at(time))@}

Boxes are measured in the walk's order, so a node's shape inputs have theirs
when its own is computed (section~\ref{sec:bounds}).  The same pass computes
the node's derived values, which go into its environment, where the numpy
form reads them, and into its slots, where the GLSL form does; and it keeps
the sentence of every warning whose condition holds, naming the node.
Boxes are clipped to $\pm10^{20}$, the distance of the empty shape, so that
no infinity reaches a slot, and a box whose low corner lies above its high
one on any axis is the empty box.

@d Measure a node's box, its derived values and its warnings
@{EMPTY_BOX = (numpy.full(3, 1e20), numpy.full(3, -1e20))
EVERYWHERE = (numpy.full(3, -1e20), numpy.full(3, 1e20))


def _measure(reached, environment, boxes):
    """The box of a reached node and the (node id, sentence) pairs of the warnings that
    hold for it; its derived values are added to environment. boxes maps the functions
    of its inputs to theirs."""
    definition = reached.definition
    names = dict(environment)
    for port, function in reached.calls.items():
        names[f"{port}_low"], names[f"{port}_high"] = boxes[function]
    for entry in definition.derived:
        environment[entry.name] = names[entry.name] = _sized(
            entry.formula.evaluate(names), entry.size)
    box = EVERYWHERE
    if definition.bounds is not None:
        box = tuple(_sized(corner.evaluate(names), 3) for corner in definition.bounds)
        box = EMPTY_BOX if numpy.any(box[0] > box[1]) else box
    warnings = [(reached.node_id, f"{definition.name}: {text}")
                for when, text in definition.warnings
                if numpy.any(numpy.asarray(when.evaluate(names)) != 0)]
    return box, warnings


def _sized(value, size):
    value = numpy.asarray(value, dtype=float).reshape(-1)
    return numpy.clip(numpy.broadcast_to(value, (size,)), -1e20, 1e20)@| EMPTY_BOX EVERYWHERE @}

\section{Evaluating relative to the camera}
\label{sec:origin}

The shader computes in single precision: a float32 number has 24 bits of
mantissa, so near a coordinate of $10^4$ neighbouring values are
$2^{-10} \approx 10^{-3}$ apart, and near $10^5$ about $8\cdot10^{-3}$.  A
scene built far from the world's origin, or a camera that has travelled
there, is then traced through points that snap to a coarse grid, and the
picture dissolves into noise: Chapter~\ref{chap:hard-cases} measures how
far the pictures of plain world coordinates stray at offsets from $10^2$ to
$10^5$ (Table~\ref{tab:hard-far}).  What matters for a picture is not where the
scene is but where it is \emph{relative to the camera}; near the camera,
where the detail is, that difference is small, and small numbers are
precise.  The GLSL map therefore takes points relative to an origin $o$,
by default the camera's position: the renderer starts its rays at $o - o =
0$ and sends lights relative to $o$ as well
(section~\ref{sec:uniforms}), and the map must turn such a point
$p_{\text{rel}}$ into the point $o + p_{\text{rel}}$ of each node's own
coordinates without ever forming the large number $o + p_{\text{rel}}$ in
float32.

It can, wherever the graph above a node only moves points.  A translation
by $t$ hands its input the point $p - t$, and
\[
  (o + p_{\text{rel}}) - t = (o - t) + p_{\text{rel}},
\]
where $o - t$ is computed on the CPU in double precision.  If the scene
and the camera were moved together by $T$, then $o = e + T$ and the
translation that moved the scene has $t = T + t_0$, so $o - t = e - t_0$ is
the small number it would be without $T$: the large parts cancel exactly,
before anything is rounded to float32.  So the compiler gives every node
that only moves points a \emph{frame}: a point of world space $c$, held in
float64 on the CPU, such that the node's own point is $c + p$ for the
$p$ that the shader hands it.  The output hands the root the frame $c = o$.
A node that passes its point on unchanged (a union, a material, the
Boolean and smooth operations) hands its inputs its own frame; a
translation by $t$ hands its input the frame $c - t$ and the point
unchanged, so its own slot holds $0$.  We call such a node \emph{folded}:
its move has been folded into the frame.  Every other node (a sphere, a
rotation, a repetition) needs its own coordinates, so a call from a folded
node into it adds the caller's frame, $q + c$, from three slots that hold
$c$ rounded to float32; a folded translation does the same by holding $t -
c$ in its own slot, $q - (t - c) = q + c - t$.  Only there is a float64
number rounded, and after the cancellation it is small.

All of this is values, not text: the frames come from the camera and the
translations, the GLSL only reads slots.  Moving the camera, or a
translation, changes numbers in \texttt{qde\_params} and compiles nothing,
as section~\ref{sec:following} requires.  What is text is which nodes are
folded, and that is decided from the graph's shape.  A node is folded when
it moves points only, it has exactly one caller among the reached nodes,
and that caller is folded (or is the output).  The rule about one caller
keeps the frame of a node a single value: a sub-graph shared by two callers
might be reached through two different translations, so it works in its
own coordinates and each of its callers adds its own frame.

Two things the folding cannot do.  It cannot see through a node that is not
a pure move: a rotation above a translation (a shape moved far away and
then turned about the world's origin) turns $o + p_{\text{rel}}$ as a whole,
so the rotation is called at $q + c$ with $c$ large, and precision is lost
as in world coordinates; pushing the frame through the rotation ($R^{-1}c$
on the CPU) would be possible but is not done.  And it cannot help a node
whose own coordinates are large, such as a sphere of radius $10^5$, whose
surface near the camera is still far from the sphere's centre.  The test
of Chapter~\ref{chap:hard-cases} measures both sides of the line
(Table~\ref{tab:hard-far}): scene and camera moved together by up to
$10^5$, with and without a rotation above the moved group, against the
picture of the unmoved scene.  Calling \texttt{compile\_scene(scene,
origin=(0, 0, 0))} gives back plain world coordinates: every frame is then
relative to the world's origin, and the renderer sends the eye as it is.

The numpy evaluator does not take part.  It computes in double precision,
where coordinates of $10^5$ still carry eleven decimal places, so it works
in world coordinates, and the reference renderer with it
(Chapter~\ref{chap:reference}).  That is also what makes the comparison of
the two maps (\texttt{sample\_map} against \texttt{evaluate},
section~\ref{sec:sample-map}) a test of the folding: the points are given
in world coordinates to both, and the GPU's side subtracts the origin first.

\subsection{Which forms only move points}

Whether a node only moves its point is a property of its GLSL form's text,
read with the tokenizer of section~\ref{sec:substitution}: the form may use
the name \texttt{p} only as the whole argument of calls of its shape
inputs, either as \texttt{a(p)} for every shape input, or as
\texttt{shape(p - v)} with \texttt{v} one of its \texttt{vec3} inputs and a
single shape input.  The union's \texttt{a(p)} and \texttt{b(p)}, the
material's \texttt{shape(p).x} and the translation's \texttt{shape(p -
offset)} qualify; the sphere's \texttt{length(p)}, the rotation's
\texttt{shape(p * c - \dots)} and the repetitions' \texttt{shape(p -
spacing * \dots)} do not.  So a user's node that only moves points is
folded like the built-in ones, with no list of node types in the compiler.

@d Read how a form hands its point to its shape inputs
@{def moved_point(definition):
    """How a form hands its point to its shape inputs: '' if it calls each of them at p,
    the name of a vec3 input v if it calls its one shape input at p - v, else None."""
    ports = {port.name for port in definition.ports}
    vectors = {entry.name for entry in definition.parameters if entry.type == "vec3"}
    words = [(token, name) for token, name in _tokens(definition.glsl)
             if not token.isspace()]
    moves, calls = set(), 0
    for index, (token, name) in enumerate(words):
        if name and token in ports:
            call = [word for word, _ in words[index + 1:index + 6]]
            if call[:3] == ["(", "p", ")"]:
                moves.add("")
            elif call[:3] == ["(", "p", "-"] and call[4:5] == [")"] and call[3] in vectors:
                moves.add(call[3])
            else:
                return None
            calls += 1
    uses = sum(1 for token, name in words if name and token == "p")
    if uses != calls or len(moves) != 1:
        return None
    move = moves.pop()
    return move if not move or len(ports) == 1 else None@| moved_point @}

\subsection{The plan}

The plan is made with the topology.  It first lists, for every reached
node, the calls that reach it: the output's shape input and every shape
input of a reached node.  Walking the nodes from the output down, callers
before the nodes they call, it folds each node that only moves points and
has one caller, a folded one.  Each folded node records its caller, its
move (the input it moves by, if any, with its slot) and whether the node it
calls is folded too, in which case the move goes into that node's frame
instead of into the slot.

@d Plan which nodes work relative to the origin
@{@@dataclass(frozen=True)
class Fold:
    """A node that works relative to a frame: the shader hands it p, its own point is
    frame + p. caller: the node (or output) that calls it; move, slot: the vec3 input by
    which it moves points and that input's first slot; carries: its callee is folded."""

    node_id: str
    caller: str
    move: str = None
    slot: int = None
    carries: bool = False


@@dataclass(frozen=True)
class Unfolding:
    """A call from a folded caller's shape input `port` into a node that is not folded:
    `function` calls `callee` at p plus the caller's frame, held in three slots from
    `slot` on."""

    function: str
    callee: str
    caller: str
    port: str
    slot: int


def _fold(graph, nodes, sink, count):
    """The folds (callers first), the unfoldings and the next free slot."""
    if sink is None:
        return (), (), count
    @<Find the calls that reach each node@>
    @<Fold the nodes that only move points and have one folded caller@>
    @<Route the calls out of the folded part through unfoldings@>
    return tuple(folds), tuple(unfoldings), count@| Fold Unfolding @}

A call is a caller, one of its shape inputs and the reached node connected
to it; as in \texttt{\_called}, a port calls the first node connected to
it.

@d Find the calls that reach each node
@{reached = {r.node_id: r for r in nodes}
calls = []
for caller in (sink.id, *reached):
    for port in graph.node(caller).definition.ports:
        connected = graph.connections_into(caller, port.name)
        if connected and connected[0].source in reached:
            calls.append((caller, port.name, connected[0].source))
callers = {}
for caller, port, callee in calls:
    callers.setdefault(callee, []).append(caller)@}

The nodes are in the walk's order, each after the nodes it calls, so the
reverse order has every caller before the nodes it calls.

@d Fold the nodes that only move points and have one folded caller
@{moves = {r.node_id: moved_point(r.definition) for r in nodes}
folded = {sink.id}
for r in reversed(nodes):
    mine = callers.get(r.node_id, [])
    if moves[r.node_id] is not None and len(mine) == 1 and mine[0] in folded:
        folded.add(r.node_id)
folds, carrying = [], {c for c, _, callee in calls if callee in folded}
for r in reversed(nodes):
    if r.node_id in folded:
        move = moves[r.node_id] or None
        folds.append(Fold(r.node_id, callers[r.node_id][0], move,
                          r.slots[move][0] if move else None, r.node_id in carrying))@}

A call from a folded node that passes its point on unchanged into a node
that is not folded goes through a function of its own, an
\emph{unfolding}, which adds the caller's frame from three new slots at the
end of \texttt{qde\_params}.  A folded translation needs none, because its
own slot does the same.

@d Route the calls out of the folded part through unfoldings
@{unfoldings = []
for caller, port, callee in calls:
    if caller in folded and callee not in folded and not moves.get(caller):
        function = f"qde_u{len(unfoldings) + 1}"
        unfoldings.append(Unfolding(function, reached[callee].function, caller, port,
                                    count))
        count += 3@}

An unfolding is emitted right after the function it calls, which is
before every caller of that function, and the caller's shape input (or
the map, for the output) names the unfolding instead of the callee.  The
numpy evaluator, which works in world coordinates, calls the callee as
before.

@d Emit the unfoldings that call the node
@{for unfolding in topology.unfoldings:
    if unfolding.callee == reached.function:
        frame = ", ".join(f"qde_params[{unfolding.slot + i}]" for i in range(3))
        emit(f"vec2 {unfolding.function}(vec3 p) {{\n"
             f"    return {unfolding.callee}(p + vec3({frame}));\n}}", None)@}

\subsection{The frames, from values}

Binding computes the frames in double precision, callers first: the output
hands the root the origin $o$, a folded node that passes its point on hands
its own frame, and a folded translation by $t$ its frame less $t$.  A
folded translation whose input is folded too holds $0$ in its slot; one
whose input is not holds $t - c$.  Each unfolding holds its caller's frame.
Only these last two kinds of number are rounded to float32.

@d Write the frame origins of the folded nodes into the parameters
@{frames, moved = {self.sink: origin}, {}
for fold in self.folds:
    frame = frames[fold.node_id] = frames[fold.caller] - moved.get(fold.caller, 0.0)
    if fold.move is not None:
        move = numpy.array(graph.node(fold.node_id).value_at(fold.move, time),
                           dtype=float)
        moved[fold.node_id] = move
        parameters[fold.slot:fold.slot + 3] = 0.0 if fold.carries else move - frame
for unfolding in self.unfoldings:
    parameters[unfolding.slot:unfolding.slot + 3] = frames[unfolding.caller]
@<Write the boxes of the skipped inputs into the parameters@>@}

\section{The numpy evaluator}

The evaluator mirrors the GLSL.  Each reached node becomes a Python function
of an array of points, which evaluates the node's numpy form with the node's
values, the point, and, for each shape input, the function of the node
connected to it; the functions are made in the walk's order, so each one's
inputs already exist.  A shared node is one function called from several
places.  Like the shader (section~\ref{sec:sharing}), it evaluates a node
once for the points at which its callers ask it: each function remembers
the array of points of its last call and its result, and a caller that
passes the same array on, as a combinator does, gets the result again.
The evaluator is given a fresh array for every evaluation of the map, so a
remembered result never outlives the evaluation that made it.  The empty shape is a function returning the same
$10^{20}$ as its GLSL twin.

A form may compute a distance that does not depend on the point, such as
the empty shape or a plane through a constant; the result is broadcast to
$(N, 2)$, and a form whose result cannot be is reported with its node and
file rather than failing somewhere downstream.

@o qde/compiler/evaluator.py
@{# Tangled from chapters/compiler.w: edit the chapter, not this file.
"""The numpy evaluator: the graph of the GLSL as Python functions of point arrays."""

@<Import for the evaluator@>


def build_evaluator(topology, environments):
    """The numpy map of a topology: (N, 3) points to (N, 2) distances and materials."""
    functions = {EMPTY: _empty}
    for reached in topology.nodes:
        environment = dict(environments[reached.node_id])
        environment.update({port: functions[f] for port, f in reached.calls.items()})
        functions[reached.function] = _node_function(reached, environment)
    return functions[topology.root]


def _empty(points):
    return numpy.broadcast_to(numpy.array([1e20, 0.0]), (len(points), 2))


def _node_function(reached, environment):
    formula = reached.definition.numpy
    last = [None, None]

    def evaluate(points):
        if last[0] is points:
            return last[1]
        result = formula.evaluate({**environment, "p": points})
        try:
            result = numpy.broadcast_to(result, (len(points), 2))
        except ValueError:
            where = f"{reached.node_id} ({reached.definition.source})"
            raise ValueError(f"{where}: the numpy form gave shape "
                             f"{numpy.shape(result)}, not (N, 2)") from None
        last[:] = points, result
        return result
    return evaluate@| build_evaluator @}

\section{Value changes and topology changes}
\label{sec:following}

An editor changes a scene many times a second while the user drags a
slider, and each change should cost as little as it can.  A
\texttt{SceneCompiler} follows one scene: it compiles it once, connects to
its graph's \texttt{changed} signal, and after every change tells its own
observers what the renderer must do, through its signal \texttt{updated},
with the new compiled scene and one of two words:

\begin{description}
\item[\texttt{"uniforms"}] The GLSL text is the same; parameters, materials,
  camera or lights differ.  The renderer keeps its program and uploads the
  new values.
\item[\texttt{"program"}] The GLSL text differs.  The renderer compiles a new
  program.
\end{description}

It decides by comparing results, not by guessing from the kind of change.  A
change of a value keeps the topology; the compiler binds the new values to it
and compares the values.  A change of the graph's shape gives a new topology,
and the compiler compares the keys.  Many such changes need no new program
at all: a node added beside the graph, or a connection made in a part that
the output does not reach.  And when nothing that the renderer sees has
changed, as when a node is moved in the graph view or a value changes in an
unreached node, the compiler says nothing.  Since the key depends on the
graph's shape only, a sub-graph replaced by another of the same shape (a
sphere for a sphere of another radius) comes back to the key of before, and a
renderer that keeps its programs by key finds the old one.

The map's origin (section~\ref{sec:origin}) is fixed where the scene's
camera is when the compiler starts following it, as the player fixes it
for a film (chapter~\ref{chap:timeline}): an animated camera, or an edit of
the camera node, then moves the eye, a uniform, and not the origin, into
which the frames of the folded translations are computed.  Were it to
follow the camera, those frames would change with every step of the
playhead, and an editor that compiles values in as constants
(section~\ref{sec:specialise}) would need them all as uniforms.  The
precision of the origin then holds near where the camera was; a scene
shown anew starts from its camera again.

@d Follow a scene and say what each change needs
@{class SceneCompiler:
    """Keeps a scene's compiled form up to date and tells what each change needs."""

    def __init__(self, scene):
        self._graph = scene.graph
        self._time, self._editing = 0.0, frozenset()
        self._topology = Topology.of(self._graph)
        self._origin = self._topology.bind(self._graph).origin
        self.compiled = self._topology.bind(self._graph, self._origin)
        self.updated = Signal()
        self._graph.changed.connect(self._follow)

    def close(self):
        """Stop following the scene."""
        self._graph.changed.disconnect(self._follow)

    @<Follow the playhead of the editor@>

    @<Follow the nodes that the editor edits@>

    def _follow(self, change):
        if change.is_topology:
            self._topology = Topology.of(self._graph)
        self._bind()

    def _bind(self):
        compiled = self._topology.bind(self._graph, self._origin, self._time,
                                       self._editing)
        need = _what_changed(self.compiled, compiled)
        self.compiled = compiled
        if need is not None:
            self.updated.emit(compiled, need)


def _what_changed(old, new):
    if old.topology_key != new.topology_key:
        return "program"
    def records(compiled):
        return compiled.materials, compiled.camera, compiled.lights, compiled.effects
    same_values = (numpy.array_equal(old.parameters, new.parameters)
                   and old.live == new.live)
    return None if same_values and records(old) == records(new) else "uniforms"@| SceneCompiler @}

\section{How fast the compiler is}
\label{sec:compile-benchmark}

The compiler runs on every change of a graph's shape, while the user works,
so its cost matters, and so does the cost of what it makes: the driver must
compile the generated text before the first frame.  The benchmark
\texttt{python -m qde.bench.compile} (run by \texttt{make bench}) builds scenes
of 10, 100, 1000 and 5000 nodes.  In each, half of the nodes form a chain of moved
primitives joined by unions that feeds the output, and the other half an
equal chain that feeds nothing.  It measures the median time of
\texttt{compile\_scene} over five runs, the length of the generated GLSL, and
the median time over three runs (one at 5000 nodes, where a run takes many
seconds) that the driver needs to turn the text into
a program that has drawn: a new \texttt{Renderer}
(chapter~\ref{chap:rendering}) is given the compiled scene, which compiles
and links the sphere tracer around the map, and draws one frame of a single
pixel, once with the parameters as uniforms (values that change without a
recompile) and once with them compiled in as constants (the player's and the
command line's path).
The frame is part of the measurement because llvmpipe generates the
machine code of a shader only when it is first used, and that is the larger
part of the cost.  Mesa's cache of compiled shaders on disk is switched off
for these runs, so that every run compiles.

Two more measurements follow what a user feels.  The \emph{topology edit}
inserts a translation by nothing between the demo's output and the shape it
shows, which changes the program and not the picture, and times the
compilation, the new program and its first frame of $640\times360$ pixels
read back, in the player's renderer; the median of five edits, each a
topology of its own, is compared with one more frame of the same program.
The \emph{disk cache} is measured across processes, because a process
keeps what it built anyway.

\input{bench/compile_numbers.tex}

On \compileMachine{}, the run that made this document measured (medians
in milliseconds; the driver's columns are the tracer and the map alone,
each with uniform and with constant parameters):
\begin{center}
\begin{tabular}{rrrrrr}
nodes & \texttt{compile\_scene} & tracer, uniform & tracer, const.
      & map, uniform & map, const. \\
\hline
10 & \compileAt{10}{python} & \compileAt{10}{uniform} & \compileAt{10}{constant}
   & \compileAt{10}{mapuniform} & \compileAt{10}{mapconstant} \\
100 & \compileAt{100}{python} & \compileAt{100}{uniform} & \compileAt{100}{constant}
   & \compileAt{100}{mapuniform} & \compileAt{100}{mapconstant} \\
1000 & \compileAt{1000}{python} & \compileAt{1000}{uniform} & \compileAt{1000}{constant}
   & \compileAt{1000}{mapuniform} & \compileAt{1000}{mapconstant} \\
5000 & \compileAt{5000}{python} & \compileAt{5000}{uniform} & \compileAt{5000}{constant}
   & \compileAt{5000}{mapuniform} & \compileAt{5000}{mapconstant} \\
\end{tabular}
\end{center}
The compiler itself is never what the user waits for; the driver is
(Section~\ref{sec:compile-map-once} says where its time goes).  A topology
edit of the demo reaches its first frame in
\compileAt{edit}{topology_edit_demo_ms}~ms, where a frame alone takes
\compileAt{edit}{demo_frame_ms}~ms.  With Mesa's disk cache, the program of
the 500-node scene took \compileAt{edit}{disk_cache_first_ms}~ms in a
process that found the cache empty and \compileAt{edit}{disk_cache_second_ms}~ms
in the next one, which found it there.  The cache helps whenever a program
comes back in a new process, after a restart of the editor or in the
player, and QDE leaves it on, as Mesa has it by default; the benchmarks
switch it off only to measure the compilation itself.  Within one process
it cannot help an edit, since a new topology is a new text.

The unreached half is there to show that it costs nothing in the shader: the
benchmark also compiles each scene without it and checks that the text is the
same, so the size of the shader follows the reached nodes only.  The Python
time does include one pass over all of the graph's nodes, to find the output,
and one over all of its connections, to index them by the port they enter;
both are cheap.

@o qde/bench/compile.py
@{# Tangled from chapters/compiler.w: edit the chapter, not this file.
"""python -m qde.bench.compile: compile time and shader size, 10 to 5000 nodes, the
demo's topology edit and Mesa's disk cache."""

@<Import for the compile benchmark@>

SIZES = (10, 100, 1000, 5000)
DRIVER_RUNS = {10: 3, 100: 3, 1000: 3, 5000: 1}
ONLY_CONSTANT_FROM = 5000
OUTPUT = Path("build") / "bench" / "compile.csv"
EDIT_OUTPUT = OUTPUT.with_name("compile_edit.csv")
NUMBERS = OUTPUT.with_name("compile_numbers.tex")
PRIMITIVES = ("sphere", "box", "torus", "cylinder", "capsule", "cone", "rounded_box")
DEMO_PROJECT = Path(qde.__file__).parent / "projects" / "demo.json"
EDIT_SIZE = (640, 360)
EDITS = 5


@<Build a benchmark scene whose output reaches half of its nodes@>


@<Time the compiler and the driver on one scene@>


@<Time the driver on the map alone@>


@<Time a topology edit of the demo to its first frame@>


@<Time the driver with Mesa's disk cache, cold and warm@>


@<Run the compile benchmark@>


@<Time the driver four ways on one scene@>


@<Write the rows and the numbers of the compile benchmark@>


if __name__ == "__main__":
    main()@}

A chain is grown three nodes at a time: a primitive, a translation that moves
it to its own place, and a union with everything so far.  A chain of any
length is made exact with one or two more translations at its end.

@d Build a benchmark scene whose output reaches half of its nodes
@{def benchmark_scene(library, size, unreached=True):
    """A scene of size nodes, half of them reached from the output.

    Without the other half, the unreached one, if unreached is false."""
    scene = SceneGraph().root
    reached = size // 2
    output = scene.graph.add_node(library["output"])
    _chain(scene.graph, library, reached - 1, output.id)
    if unreached:
        _chain(scene.graph, library, size - reached, None)
    return scene


def _chain(graph, library, count, sink):
    if count == 0:
        return
    made = [graph.add_node(library[PRIMITIVES[0]])]
    while len(made) + 3 <= count:
        index = len(made)
        primitive = graph.add_node(library[PRIMITIVES[index % len(PRIMITIVES)]])
        offset = (index * 0.5, 0.0, (index % 7) * 0.5)
        moved = graph.add_node(library["translate"], {"offset": offset})
        union = graph.add_node(library["union"])
        graph.connect(primitive.id, moved.id, "shape")
        graph.connect(made[-1].id, union.id, "a")
        graph.connect(moved.id, union.id, "b")
        made += [primitive, moved, union]
    while len(made) < count:
        moved = graph.add_node(library["translate"], {"offset": (0.0, 0.1, 0.0)})
        graph.connect(made[-1].id, moved.id, "shape")
        made.append(moved)
    if sink is not None:
        graph.connect(made[-1].id, sink, "shape")@}

@d Time the compiler and the driver on one scene
@{def median_milliseconds(action, runs):
    """The median wall-clock time of action() over runs, in ms, and its last result."""
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        result = action()
        times.append((time.perf_counter() - start) * 1000.0)
    return statistics.median(times), result


def gl_compile_milliseconds(compiled, runs=3, constant_parameters=False):
    """The median time for a new renderer to build a program and draw one pixel."""
    headless_context()

    def build():
        renderer = Renderer(constant_parameters=constant_parameters)
        renderer.set_scene(compiled)
        renderer.render(1, 1)
        renderer.delete()
    return median_milliseconds(build, runs)[0]@| median_milliseconds gl_compile_milliseconds @}

The map alone is drawn by a program of its own, which calls the map once,
at a point that depends on the pixel, so that the driver cannot fold the
call away.

@d Time the driver on the map alone
@{MAP_ALONE = """layout(location = 0) out vec4 map_value;
void main()
{
    map_value = vec4(qde_map(vec3(gl_FragCoord.xy, 0.0)), 0.0, 1.0);
}
"""


def map_alone_milliseconds(compiled, runs=3, constant_parameters=False):
    """The same for a program that calls the map once and does nothing else."""
    headless_context()
    glsl = compiled.glsl
    if constant_parameters:
        glsl = with_constant_parameters(compiled)
    target, vertices = FloatTarget(1), GL.glGenVertexArrays(1)

    def build():
        program = build_program("", glsl, compiled.source_map, MAP_ALONE)
        target.bind(1, 1)
        program.use()
        if not constant_parameters:
            program.set("qde_params", "float", compiled.parameters)
        GL.glBindVertexArray(vertices)
        GL.glDrawArrays(GL.GL_TRIANGLES, 0, 3)
        target.read(0)
        program.delete()
    milliseconds = median_milliseconds(build, runs)[0]
    target.delete()
    GL.glDeleteVertexArrays(1, [vertices])
    return milliseconds@| map_alone_milliseconds MAP_ALONE @}

@d Time a topology edit of the demo to its first frame
@{def topology_edit_milliseconds(edits=EDITS):
    """(median ms from a topology edit of the demo's scene Main to its first frame at
    EDIT_SIZE read back, median ms of one more frame of the same program), with the
    player's renderer (constant parameters)."""
    headless_context()
    scene = load_project(DEMO_PROJECT).scenes.root
    translate = NodeLibrary.load()["translate"]
    renderer = Renderer(constant_parameters=True)
    renderer.set_scene(compile_scene(scene))
    renderer.render(*EDIT_SIZE)
    frame_ms = median_milliseconds(lambda: renderer.render(*EDIT_SIZE), 3)[0]
    times = []
    for _ in range(edits):
        _insert_translation(scene.graph, translate)
        start = time.perf_counter()
        need = renderer.set_scene(compile_scene(scene))
        renderer.render(*EDIT_SIZE)
        times.append((time.perf_counter() - start) * 1000.0)
        if need != "program":
            raise SystemExit("compile benchmark: a demo edit built no program")
    renderer.delete()
    return statistics.median(times), frame_ms


def _insert_translation(graph, translate):
    """Put a translation by nothing between the output and the shape it shows."""
    shown = graph.connections_into(graph.sink().id, "shape")[0]
    moved = graph.add_node(translate)
    graph.disconnect(shown)
    graph.connect(shown.source, moved.id, "shape")
    graph.connect(moved.id, shown.target, "shape")@| topology_edit_milliseconds @}

Mesa keeps what it compiled in a cache on disk, keyed by a digest of the
shader's text and the driver's build, unless
\texttt{MESA\_SHADER\_CACHE\_DISABLE} is true~\cite{mesa-envvars}.  The cache
lives in \texttt{MESA\_SHADER\_CACHE\_DIR}, by default
\texttt{\$XDG\_CACHE\_HOME/mesa\_shader\_cache} or
\texttt{\textasciitilde/.cache/mesa\_shader\_cache}, and holds at most
\texttt{MESA\_SHADER\_CACHE\_MAX\_SIZE} (by default a gigabyte).  Whether it
pays shows only across processes: the benchmark starts itself twice on an
empty cache folder of its own, and each process builds and draws the program
of the 500-node scene once and prints the time.

@d Time the driver with Mesa's disk cache, cold and warm
@{def disk_cache_milliseconds(size):
    """(first, second): the driver's ms for the benchmark scene of size nodes in two
    new processes that share one new, empty shader cache."""
    with tempfile.TemporaryDirectory() as folder:
        environment = dict(os.environ, MESA_SHADER_CACHE_DIR=folder,
                           MESA_SHADER_CACHE_DISABLE="false")
        times = []
        for _ in range(2):
            done = subprocess.run(
                [sys.executable, "-m", "qde.bench.compile", "--driver-once",
                 str(size)],
                env=environment, capture_output=True, text=True, check=False)
            if done.returncode != 0:
                last = (done.stderr.strip().splitlines() or ["no message"])[-1]
                raise SystemExit(f"compile benchmark: the cache probe failed: {last}")
            times.append(float(done.stdout.split()[-1]))
    return tuple(times)


def driver_once(size):
    """What one probe process prints: the driver's ms for one build of size nodes."""
    compiled = compile_scene(benchmark_scene(NodeLibrary.load(), size))
    print(f"{gl_compile_milliseconds(compiled, runs=1):.1f}")@| disk_cache_milliseconds driver_once @}

@d Run the compile benchmark
@{def main():
    if sys.argv[1:2] == ["--driver-once"]:
        return driver_once(int(sys.argv[2]))
    os.environ["MESA_SHADER_CACHE_DISABLE"] = "true"
    library = NodeLibrary.load()
    rows = []
    for size in SIZES:
        scene = benchmark_scene(library, size)
        python_ms, compiled = median_milliseconds(lambda: compile_scene(scene), runs=5)
        alone = compile_scene(benchmark_scene(library, size, unreached=False))
        if alone.glsl != compiled.glsl:
            raise SystemExit(f"{size} nodes: the unreached half changed the GLSL")
        rows.append((size, size // 2, python_ms, len(compiled.glsl),
                     driver_milliseconds(compiled, size)))
    edit_ms, frame_ms = topology_edit_milliseconds()
    first_ms, second_ms = disk_cache_milliseconds(1000)
    at_500 = next(row for row in rows if row[1] == 500)
    edit = [("topology_edit_demo_ms", edit_ms), ("demo_frame_ms", frame_ms),
            ("topology_edit_demo_program_ms", edit_ms - frame_ms),
            ("compile_500_reachable_ms", at_500[4]["uniform"]),
            ("compile_500_reachable_constant_ms", at_500[4]["constant"]),
            ("disk_cache_first_ms", first_ms), ("disk_cache_second_ms", second_ms)]
    write_results(rows, edit)@}

The driver is timed four ways on each scene: the tracer and the map alone,
each with uniform and with constant parameters, one after the other in
each run, so that a change of the machine's load falls on all four alike.
At 5000 nodes a single
build takes tens of seconds, so there the benchmark times only the path of
the player, once.

@d Time the driver four ways on one scene
@{def driver_milliseconds(compiled, size):
    """{field: median ms or None} of the driver's four measurements of one scene,
    interleaved run by run; from ONLY_CONSTANT_FROM nodes on, the tracer with
    constants alone, once."""
    measured = [entry for entry in DRIVER_FIELDS
                if size < ONLY_CONSTANT_FROM or entry[0] == "constant"]
    times = {field: [] for field, _, _ in DRIVER_FIELDS}
    for _ in range(DRIVER_RUNS[size]):
        for field, measure, constant in measured:
            times[field].append(measure(compiled, 1, constant_parameters=constant))
    return {field: statistics.median(values) if values else None
            for field, values in times.items()}


DRIVER_FIELDS = (("uniform", gl_compile_milliseconds, False),
                 ("constant", gl_compile_milliseconds, True),
                 ("mapuniform", map_alone_milliseconds, False),
                 ("mapconstant", map_alone_milliseconds, True))@| driver_milliseconds DRIVER_FIELDS @}

\begin{sloppypar}
The benchmark writes three files into \texttt{build/bench/}.
\texttt{compile.csv} has one row per size, with the columns \texttt{nodes},
\texttt{reachable}, \texttt{python\_ms}, \texttt{glsl\_chars},
\texttt{gl\_compile\_ms}, \texttt{gl\_compile\_constant\_ms},
\texttt{map\_alone\_ms} and \texttt{map\_alone\_constant\_ms}; a cell is
empty where that size was not measured that way.
\texttt{compile\_edit.csv} has one row \texttt{name,value,unit} per figure
of the edit and the cache, the form that the targets of the speed chapters
read.  \texttt{compile\_numbers.tex} holds the macros through which this
document quotes them.
\end{sloppypar}

@d Write the rows and the numbers of the compile benchmark
@{COLUMNS = ("nodes", "reachable", "python_ms", "glsl_chars", "gl_compile_ms",
           "gl_compile_constant_ms", "map_alone_ms", "map_alone_constant_ms")


def _shown(value):
    return "" if value is None else f"{value:.1f}"


def write_results(rows, edit):
    OUTPUT.parent.mkdir(parents=True, exist_ok=True)
    write_csv(OUTPUT, [COLUMNS, *[(n, r, f"{p:.3f}", c, *map(_shown, times.values()))
                                  for n, r, p, c, times in rows]])
    write_csv(EDIT_OUTPUT, [["name", "value", "unit"],
                            *[(name, f"{value:.1f}", "ms") for name, value in edit]])
    machine = f"{processor()}, {os.cpu_count()} cores"
    lines = [f"\\newcommand{{\\compileMachine}}{{{machine}}}",
             "\\newcommand{\\compileAt}[2]{\\ifcsname compile:#1:#2\\endcsname"
             "\\csname compile:#1:#2\\endcsname\\else\\textbf{??}\\fi}"]
    for n, _, p, c, times in rows:
        for field, value in (("python", p), ("chars", c), *times.items()):
            text = "---" if value is None else f"{value:,.0f}"
            lines.append(f"\\expandafter\\def\\csname compile:{n}:{field}\\endcsname"
                         f"{{{text}}}")
    for name, value in edit:
        lines.append(f"\\expandafter\\def\\csname compile:edit:{name}\\endcsname"
                     f"{{{value:,.0f}}}")
    write_file(NUMBERS, "\n".join(lines) + "\n")
    print(f"compile benchmark on {machine}, medians in ms; written to {OUTPUT}, "
          f"{EDIT_OUTPUT} and {NUMBERS}")
    print(" ".join(COLUMNS))
    for n, r, p, c, times in rows:
        print(n, r, f"{p:.1f}", c, *map(_shown, times.values()))
    for name, value in edit:
        print(f"{name} {value:.1f} ms")@}

The edit of the benchmark must be a topology edit that leaves the picture
alone, or it would time something else; a test checks both on the demo,
with the numpy form of the map.

@o tests/test_compile_bench.py
@{# Tangled from chapters/compiler.w: edit the chapter, not this file.
"""The compile benchmark's edit changes the demo's program and not its distances."""

import numpy as np

from qde.bench.compile import DEMO_PROJECT, _insert_translation
from qde.compiler import compile_scene
from qde.model import NodeLibrary, load_project


def test_the_benchmarks_edit_changes_the_program_and_not_the_distances():
    scene = load_project(DEMO_PROJECT).scenes.root
    before = compile_scene(scene)
    _insert_translation(scene.graph, NodeLibrary.load()["translate"])
    after = compile_scene(scene)
    assert after.topology_key != before.topology_key
    points = np.random.default_rng(1).uniform(-4.0, 4.0, (200, 3))
    assert np.array_equal(before.evaluate(points), after.evaluate(points))@}
