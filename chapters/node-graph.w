\chapter{The node graph}
\label{chap:node-graph}

A scene is built as a graph of nodes.  Each node is an instance of a
definition, with values for its parameters; each connection feeds the output
of one node into a port of another.  A translation node takes a sphere and
hands a moved sphere on; a union takes two shapes; at the end of the graph
stands the scene's output node, which receives the final shape, the camera and
the lights.  This chapter defines the graph and the rules it keeps.

The rules are few, and they are kept at all times, not checked later.  The
graph is \emph{acyclic}: a shape cannot be part of itself.  Every connection
joins an output to a port of the \emph{same type}.  A port that takes one
connection has at most one.  A graph has at most one output node.  A change
that would break a rule is refused with a \texttt{GraphError} that says why,
and a refused change changes nothing: the checks run before the first
assignment, so there is no half-made connection to undo.  Because every
change goes through the graph's methods, the graph can tell its observers
about each one, and the editor and the compiler follow it through its
\texttt{changed} signal.

The graph is a DAG, not a tree: one node may feed several others.  A column
defined once may be moved to three places, and the compiler emits its code
once (chapter~\ref{chap:compiler}).

@o qde/model/graph.py
@{# Tangled from chapters/node-graph.w: edit the chapter, not this file.
"""Node graphs: the nodes of a scene and their connections, kept acyclic."""

@<Import for the graph module@>


class GraphError(ValueError):
    """A change that the graph refuses; the graph is left as it was."""


@<Describe connections and changes@>


@<Hold a node's values and place@>


@<Keep an animated value in its parameter's range@>


@<Replace one component's curve of a node's input@>


class NodeGraph:
    """The nodes of a scene and their connections: a DAG that announces every change."""

    def __init__(self):
        self._nodes = {}
        self._connections = []
        self._into, self._downstream = {}, {}
        self._next_number = 1
        self.changed = Signal()

    @<Look at the nodes and connections of a graph@>

    @<Add a node@>

    @<Remove a node and its connections@>

    @<Connect two ports@>

    @<Say why a connection would be refused@>

    @<Disconnect two ports@>

    @<Set a parameter value@>

    @<Move a node in the graph view@>

    @<Give a component of an input a curve@>

    @<Find whether one node feeds another@>@| GraphError NodeGraph @}

\section{Nodes and connections}

A node has an id, unique within its graph, the definition it instantiates,
the values of its parameters and a position in the editor's view of the
graph.  Nothing of it can be changed except through the graph, so a node
offers its state for reading only; \texttt{values} returns a copy.

@d Hold a node's values and place
@{class Node:
    """An instance of a definition: id, parameter values, place in the graph view."""

    def __init__(self, node_id, definition, values, position, curves=None):
        self.id = node_id
        self.definition = definition
        self._values = values
        self._position = position
        self._curves = curves or {}

    @@property
    def values(self):
        """The parameter values, name -> value (a copy)."""
        return dict(self._values)

    def value(self, name):
        """The value of the parameter called name."""
        return self._values[name]

    @<Read a node's values at a scene time@>

    @@property
    def position(self):
        """Where the node stands in the graph view: (x, y)."""
        return self._position

    def __repr__(self):
        return f"<Node {self.id} {self.definition.id}>"@| Node @}

Every node has one output, so a connection is named by three things: the
node it comes from, the node it goes to and the port it enters.  A change is
described by a small value as well.  Its \texttt{kind} tells an observer
what happened, and \texttt{is\_topology} sorts the kinds into the two
families the compiler cares about: a change of the graph's shape (a node
added or removed, a connection made or broken) may need a new shader, a
change of a value or a position never does.

@d Describe connections and changes
@{@@dataclass(frozen=True)
class Connection:
    """The output of node source feeds the port called input of node target."""

    source: str
    target: str
    input: str


@@dataclass(frozen=True)
class GraphChange:
    """One change of a graph.

    kind is 'added', 'removed', 'connected', 'disconnected', 'value', 'curve' or
    'moved'."""

    kind: str
    node: str
    connections: tuple = ()
    input: str = None

    @@property
    def is_topology(self):
        """True when the change alters which nodes exist or how they are connected."""
        return self.kind in ("added", "removed", "connected", "disconnected")@| Connection GraphChange is_topology @}

The graph keeps its nodes in the order they were added and its connections
in the order they were made.  Both orders matter: they make the compiler's
output, and a saved file, the same every time.  A port's connections come
in the order they were made, which is the order of the lights of a scene.

@d Look at the nodes and connections of a graph
@{@@property
def nodes(self):
    """The nodes, in the order they were added."""
    return tuple(self._nodes.values())

@@property
def connections(self):
    """The connections, in the order they were made."""
    return tuple(self._connections)

def node(self, node_id):
    """The node with the given id."""
    try:
        return self._nodes[node_id]
    except KeyError:
        raise GraphError(f"no node {shown(node_id)}") from None

def connections_into(self, node_id, input=None):
    """The connections into a node (into its port input, if given), in order."""
    if input is not None:
        return tuple(self._into.get((node_id, input), ()))
    return tuple(c for c in self._connections if c.target == node_id)

def sink(self):
    """The output node, where the graph ends; None while the graph has none."""
    return next((n for n in self._nodes.values() if n.definition.output is None), None)@| connections_into @}

\section{Changing a graph}

Adding a node checks its values against the definition, starting from the
defaults.  A new node gets the id \texttt{n1}, \texttt{n2}, and so on; a
project file brings its own ids, which must be new to the graph.  A node
goes after the others unless an \texttt{index} in their order is given:
the editor's undo puts a removed node back where it stood, so that undoing
gives the very document of before (chapter~\ref{chap:application}).

@d Add a node
@{def add_node(self, definition, values=None, position=(0.0, 0.0), node_id=None,
             index=None, curves=None):
    """Add and return a node of definition, with values for some parameters and
    curves for some (as Node.curves gives them), at index in the order of the nodes
    (default: last)."""
    if node_id is None:
        while f"n{self._next_number}" in self._nodes:
            self._next_number += 1
        node_id = f"n{self._next_number}"
    @<Refuse a node id that is malformed or taken@>
    @<Refuse a second output node@>
    checked = definition.defaults()
    for name, value in (values or {}).items():
        checked[name] = self._checked_value(node_id, definition, name, value)
    position = self._checked_position(node_id, position)
    curves = self._checked_curves(node_id, definition, curves)
    node = Node(node_id, definition, checked, position, curves)
    if index is None:
        self._nodes[node_id] = node
    else:
        order = list(self._nodes.items())
        order.insert(index, (node_id, node))
        self._nodes = dict(order)
    self.changed.emit(GraphChange("added", node_id))
    return node@| add_node @}

@d Refuse a node id that is malformed or taken
@{if not isinstance(node_id, str) or not re.fullmatch(r"[A-Za-z0-9_-]+", node_id):
    raise GraphError(f"a node id is made of letters, digits, '_' and '-', "
                     f"not {shown(node_id)}")
if node_id in self._nodes:
    raise GraphError(f"there is already a node {node_id}")@}

The output node is where the compiler starts, so there may be only one.

@d Refuse a second output node
@{if definition.output is None and self.sink() is not None:
    raise GraphError(f"the graph already has an output node, {self.sink().id}")@}

Removing a node removes the connections into and out of it along with it,
and announces all of it as one change.

@d Remove a node and its connections
@{def remove_node(self, node_id):
    """Remove a node together with every connection into or out of it."""
    self.node(node_id)
    broken = tuple(c for c in self._connections if node_id in (c.source, c.target))
    for connection in broken:
        self._forget(connection)
    del self._nodes[node_id]
    self.changed.emit(GraphChange("removed", node_id, broken))@| remove_node @}

Connecting two ports is where the graph's rules are enforced.  Each rule is
one refusal, and all of them run before anything is recorded.  Like a node,
a connection goes last unless an \texttt{index} is given.

@d Connect two ports
@{def connect(self, source, target, input, index=None):
    """Feed the output of node source into the port called input of node target,
    at index in the order of the connections (default: last)."""
    self._check_connection(source, target, input)
    @<Record the connection and tell the observers@>

def _check_connection(self, source, target, input):
    @<Refuse a connection to an unknown node or port@>
    @<Refuse a connection whose types do not match@>
    @<Refuse a second connection to a port that takes one@>
    @<Refuse a connection that would close a cycle@>@}

The editor shows a connection that the graph would refuse while the user
is still dragging it, with the reason in the status bar.  It asks the same
checks, without recording anything: the reason is the message that
\texttt{connect} would raise, so the two can never disagree.

@d Say why a connection would be refused
@{def refusal(self, source, target, input):
    """Why connect(source, target, input) would be refused; None if it would not."""
    try:
        self._check_connection(source, target, input)
    except GraphError as error:
        return str(error)
    return None@}

@d Refuse a connection to an unknown node or port
@{giver, taker = self.node(source), self.node(target)
try:
    port = taker.definition.input(input)
except KeyError as error:
    raise GraphError(f"{target}: {error.args[0]}") from None@}

The type rule covers parameters as well: no node outputs a \texttt{float},
so a shape connected to a radius is simply a mismatch of types, and so is a
connection out of the output node, which has no output.

@d Refuse a connection whose types do not match
@{if giver.definition.output is None:
    raise GraphError(f"{source} is an output node and has no output to connect")
if giver.definition.output != port.type:
    raise GraphError(f"{source} gives {giver.definition.output}, "
                     f"but {target}.{input} takes {port.type}")@}

@d Refuse a second connection to a port that takes one
@{if Connection(source, target, input) in self._into.get((target, input), ()):
    raise GraphError(f"{source} is already connected to {target}.{input}")
if not port.many and self.connections_into(target, input):
    raise GraphError(f"{target}.{input} takes one connection and already has one")@}

A new connection from \texttt{source} to \texttt{target} closes a cycle
exactly when \texttt{source} can already be reached from \texttt{target} by
following connections downstream, including the case where they are the same
node.

@d Refuse a connection that would close a cycle
@{if self._feeds(target, source):
    raise GraphError(f"connecting {source} to {target}.{input} would close a cycle")@}

@d Record the connection and tell the observers
@{connection = Connection(source, target, input)
self._connections.insert(len(self._connections) if index is None else index, connection)
into = self._into.setdefault((target, input), {})
into[connection] = None
if index is not None:
    ordered = sorted(into, key=self._connections.index)
    self._into[target, input] = dict.fromkeys(ordered)
self._downstream.setdefault(source, []).append(target)
self.changed.emit(GraphChange("connected", target, (connection,)))
return connection@}

The search walks downstream from one node, visiting each node once, over a
table of the graph's edges that the graph keeps, with a second table of the
connections into each port (an ordered set, a dictionary without values);
both change with every connection made or broken.  With them, connecting costs time in proportion to the part of the
graph below the new connection, not to the whole graph, so that a file of
$10^4$ chained nodes loads in linear time (section~\ref{sec:hostile-files}).

@d Find whether one node feeds another
@{def _feeds(self, start, goal):
    """True when goal is start or lies downstream of it."""
    downstream = self._downstream
    seen, waiting = set(), [start]
    while waiting:
        node = waiting.pop()
        if node == goal:
            return True
        if node not in seen:
            seen.add(node)
            waiting.extend(downstream.get(node, ()))
    return False@}

Breaking a connection cannot break a rule, so disconnecting needs no
refusal but one: the connection must be one that the graph holds.

@d Disconnect two ports
@{def disconnect(self, connection):
    """Remove a connection that the graph holds."""
    if connection not in self._into.get((connection.target, connection.input), ()):
        raise GraphError(f"{connection.source} is not connected to "
                         f"{connection.target}.{connection.input}")
    self._forget(connection)
    self.changed.emit(GraphChange("disconnected", connection.target, (connection,)))

def _forget(self, connection):
    self._connections.remove(connection)
    del self._into[connection.target, connection.input][connection]
    self._downstream[connection.source].remove(connection.target)@}

A value is checked by the parameter's own \texttt{check}; the error names the
node and the parameter.  Setting a parameter to the value it already has is
no change and is not announced.

@d Set a parameter value
@{def set_value(self, node_id, name, value):
    """Give the parameter called name of a node a new value."""
    node = self.node(node_id)
    value = self._checked_value(node_id, node.definition, name, value)
    if value != node._values[name]:
        node._values[name] = value
        self.changed.emit(GraphChange("value", node_id, input=name))

def _checked_value(self, node_id, definition, name, value):
    try:
        parameter = definition.input(name)
    except KeyError as error:
        raise GraphError(f"{node_id}: {error.args[0]}") from None
    if parameter.is_port:
        raise GraphError(f"{node_id}.{name} is a port: it takes a connection, "
                         "not a value")
    try:
        return parameter.check(value)
    except ValueError as error:
        raise GraphError(f"{node_id}.{name}: {error}") from None@| set_value @}

Moving a node changes only where the graph view draws it.  The move is
announced all the same, so that the view follows and a saved file keeps the
place; the compiler, seeing no change of topology and no new value, has
nothing to tell the renderer (section~\ref{sec:following}).  A position is
two finite numbers.

@d Move a node in the graph view
@{def move(self, node_id, position):
    """Place a node at position (x, y) in the graph view."""
    node = self.node(node_id)
    node._position = self._checked_position(node_id, position)
    self.changed.emit(GraphChange("moved", node_id))

def _checked_position(self, node_id, position):
    if not isinstance(position, (list, tuple)) or len(position) != 2 or not all(
            isinstance(c, (int, float)) and not isinstance(c, bool)
            and math.isfinite(c) for c in position):
        raise GraphError(f"{node_id}: a position is two numbers, "
                         f"not {shown(position)}")
    return (float(position[0]), float(position[1]))@}

\section{The tests of the node graph}
\label{sec:graph-tests}

The tests check the rules of the start of the chapter one at a time, on
small graphs of the bundled nodes: each rule refuses what it should with
a \texttt{GraphError} that names the place, and a refused change leaves
the graph exactly as it was and tells no observer.  That last promise is
what lets the editor try a change and report the refusal without any
undo of its own.  The tests need no window and no GL: the graph is
domain code.

@o tests/test_graph.py
@{# Tangled from chapters/node-graph.w: edit the chapter, not this file.
"""The node graph: a DAG of typed connections whose refused changes change nothing,
and whose every change is announced."""

import pytest

from qde.model import Connection, GraphChange, GraphError, NodeGraph, NodeLibrary

LIBRARY = NodeLibrary.load()


@<Watch a graph's changes and take snapshots of what it holds@>


@<Test that nodes get fresh ids and that bad values are refused with the place@>


@<Test that changes are announced once and connections join matching types@>


@<Test that a refused connection changes nothing and announces nothing@>


@<Test that longer cycles are refused and that many-ports keep their order@>


@<Test that removing a node or a connection is one announced change@>@}

Three helpers serve all tests: a graph whose changes are collected in a
list, a snapshot of everything a graph holds (to compare before and after
a refused change), and the addition of a bundled node by its type.

@d Watch a graph's changes and take snapshots of what it holds
@{def watched_graph():
    graph, changes = NodeGraph(), []
    graph.changed.connect(changes.append)
    return graph, changes


def snapshot(graph):
    """Everything a graph holds, for comparing before and after a refused change."""
    return (
        [(n.id, n.definition.id, n.values, n.position) for n in graph.nodes],
        graph.connections,
    )


def add(graph, type_id, **values):
    return graph.add_node(LIBRARY[type_id], values).id@}

A new node gets the next free id and the default values of its
definition, given values are converted to the parameter's type, and an
id that a file chose is skipped by later ones.  A bad value, an unknown
input or node, a taken or malformed id and a position that is not two
numbers are each refused with a message that names the node and the
input, and leave the graph as it was.

@d Test that nodes get fresh ids and that bad values are refused with the place
@{def test_nodes_get_fresh_ids_and_default_values():
    graph, changes = watched_graph()
    first, second = add(graph, "sphere"), add(graph, "box", half_size=[1, 2, 3])
    assert (first, second) == ("n1", "n2")
    assert graph.node(first).values == {"radius": 1.0}
    assert graph.node(second).value("half_size") == (1.0, 2.0, 3.0)
    assert changes == [GraphChange("added", "n1"), GraphChange("added", "n2")]
    graph.add_node(LIBRARY["sphere"], node_id="n3")
    assert add(graph, "sphere") == "n4"


def test_a_bad_value_or_id_is_refused_with_the_place():
    graph, changes = watched_graph()
    sphere = add(graph, "sphere")
    for action, message in [
        (lambda: graph.set_value(sphere, "radius", "big"),
         "n1.radius: expected a number, got 'big'"),
        (lambda: graph.set_value(sphere, "radius", -2.0),
         "n1.radius: -2.0 is below the minimum 0.0"),
        (lambda: graph.set_value(sphere, "radus", 2.0),
         "n1: node type 'sphere' has no input 'radus'"),
        (lambda: graph.set_value("n9", "radius", 2.0), "no node 'n9'"),
        (lambda: graph.add_node(LIBRARY["sphere"], node_id="n1"),
         "there is already a node n1"),
        (lambda: graph.add_node(LIBRARY["sphere"], node_id="n 2"),
         "a node id is made of letters"),
        (lambda: graph.add_node(LIBRARY["sphere"], {"radius": "big"}),
         "n2.radius: expected a number"),
        (lambda: graph.move(sphere, (1.0,)), "n1: a position is two numbers"),
    ]:
        before = snapshot(graph)
        with pytest.raises(GraphError, match=message):
            action()
        assert snapshot(graph) == before
    assert changes == [GraphChange("added", "n1")]@}

A value change is announced once, and not at all when the value does not
change, so that the renderer is not asked to redraw for nothing; neither
it nor a move is a change of topology, which is what spares a compile.
A connection joins an output to a port of its type, and is announced as
a change of topology.

@d Test that changes are announced once and connections join matching types
@{def test_a_value_change_is_announced_once_and_only_when_it_changes_something():
    graph, changes = watched_graph()
    sphere = add(graph, "sphere")
    graph.set_value(sphere, "radius", 2.0)
    graph.set_value(sphere, "radius", 2.0)
    graph.move(sphere, (10, 20))
    assert changes[1:] == [
        GraphChange("value", sphere, input="radius"),
        GraphChange("moved", sphere),
    ]
    assert graph.node(sphere).position == (10.0, 20.0)
    assert [change.is_topology for change in changes] == [True, False, False]


def test_connections_join_an_output_to_a_port_of_the_same_type():
    graph, changes = watched_graph()
    sphere, union, output, camera = (
        add(graph, kind) for kind in ("sphere", "union", "output", "camera")
    )
    made = [graph.connect(sphere, union, "a"), graph.connect(union, output, "shape"),
            graph.connect(camera, output, "camera")]
    assert graph.connections == tuple(made) == (Connection(sphere, union, "a"),
                                               Connection(union, output, "shape"),
                                               Connection(camera, output, "camera"))
    assert changes[-1] == GraphChange("connected", output, (made[-1],))
    assert changes[-1].is_topology@}

Every way a connection can be refused is tried on the same small graph:
types that do not match, an unknown port, an output node as a source, a
port that is taken, a connection that exists, and a cycle of one node.
For each, the message is the one the user reads in the status bar, and
the graph and its observers see nothing.

@d Test that a refused connection changes nothing and announces nothing
@{REFUSED = [
    ("camera", "union", "a", "n4 gives camera, but n2.a takes sdf"),
    (
        "sphere",
        "camera",
        "fov_degrees",
        "n1 gives sdf, but n4.fov_degrees takes float",
    ),
    ("sphere", "camera", "position", "n1 gives sdf, but n4.position takes vec3"),
    ("sphere", "union", "c", "n2: node type 'union' has no input 'c'"),
    ("output", "union", "b", "n3 is an output node and has no output to connect"),
    ("box", "union", "a", "n2.a takes one connection and already has one"),
    ("sphere", "union", "a", "n1 is already connected to n2.a"),
    ("union", "union", "b", "connecting n2 to n2.b would close a cycle"),
]


@@pytest.mark.parametrize("source, target, port, message", REFUSED)
def test_a_refused_connection_changes_nothing_and_announces_nothing(
    source, target, port, message
):
    graph = NodeGraph()
    ids = {
        kind: add(graph, kind)
        for kind in ("sphere", "union", "output", "camera", "box")
    }
    graph.connect(ids["sphere"], ids["union"], "a")
    before, changes = snapshot(graph), []
    graph.changed.connect(changes.append)
    with pytest.raises(GraphError, match=message):
        graph.connect(ids[source], ids[target], port)
    assert snapshot(graph) == before and changes == []@}

A cycle through four nodes is found as well as one through one, and the
same chain still accepts a shape at its head.  A port marked as taking
many connections keeps them in the order they were made (the lights of
the output node, whose order is the order of the light uniforms), and a
second output node is refused.

@d Test that longer cycles are refused and that many-ports keep their order
@{def test_a_connection_that_would_close_a_longer_cycle_is_refused():
    graph = NodeGraph()
    chain = [add(graph, "translate") for _ in range(4)]
    for upstream, downstream in zip(chain, chain[1:]):
        graph.connect(upstream, downstream, "shape")
    before = snapshot(graph)
    with pytest.raises(
        GraphError, match="connecting n4 to n1.shape would close a cycle"
    ):
        graph.connect(chain[-1], chain[0], "shape")
    assert snapshot(graph) == before
    graph.connect(add(graph, "sphere"), chain[0], "shape")


def test_a_port_marked_many_takes_several_connections_in_order():
    graph = NodeGraph()
    output = add(graph, "output")
    lights = [
        add(graph, "point_light"),
        add(graph, "directional_light"),
        add(graph, "point_light"),
    ]
    for light in lights:
        graph.connect(light, output, "lights")
    assert [c.source for c in graph.connections_into(output, "lights")] == lights


def test_a_graph_has_at_most_one_output_node():
    graph = NodeGraph()
    output = add(graph, "output")
    before = snapshot(graph)
    with pytest.raises(GraphError, match="the graph already has an output node, n1"):
        add(graph, "output")
    assert snapshot(graph) == before and graph.sink().id == output@}

Removing a node removes its connections with it, in one change that
lists them, so that an undo can bring back the node and its connections
together.  A connection is removed on its own by disconnecting it, and a
node or a connection that is gone cannot be removed again.

@d Test that removing a node or a connection is one announced change
@{def test_removing_a_node_removes_its_connections_in_one_change():
    graph, changes = watched_graph()
    sphere, translate, output = (
        add(graph, "sphere"),
        add(graph, "translate"),
        add(graph, "output"),
    )
    into = graph.connect(sphere, translate, "shape")
    out_of = graph.connect(translate, output, "shape")
    graph.remove_node(translate)
    assert [n.id for n in graph.nodes] == [sphere, output] and graph.connections == ()
    assert changes[-1] == GraphChange("removed", translate, (into, out_of))
    with pytest.raises(GraphError, match="no node 'n2'"):
        graph.remove_node(translate)


def test_disconnecting_removes_one_connection():
    graph, changes = watched_graph()
    sphere, output = add(graph, "sphere"), add(graph, "output")
    connection = graph.connect(sphere, output, "shape")
    graph.disconnect(connection)
    assert graph.connections == () and changes[-1] == GraphChange(
        "disconnected", output, (connection,)
    )
    with pytest.raises(GraphError, match="n1 is not connected to n2.shape"):
        graph.disconnect(connection)@}
