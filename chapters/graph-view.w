\chapter{The node graph view}
\label{chap:graph-view}

The node graph view is the panel where a scene is built: its nodes stand in
boxes, connections run from an output on the right of one box to a port on
the left of another, and the user adds, connects, moves, copies and deletes
nodes with the mouse and the keys that Blender, TiXL and Material Maker have
taught.  This chapter draws the graph of chapter~\ref{chap:node-graph} and
turns the user's gestures into the commands of the application layer
(chapter~\ref{chap:application}).

\paragraph{Why items of our own.}  Libraries of node editors for Qt exist
(NodeGraphQt, QtNodes, the \texttt{nodeeditor} package), and each brings
what a node editor needs: boxes, ports, curves, a rubber band.  Each brings
as well a model of its own, nodes and ports and connections that it keeps,
checks and changes itself, and most bring an undo stack of their own.  To use
one, QDE would keep two models of every graph in step: a node dragged in the
library's model would have to be copied into QDE's, a node added by an undo
in QDE's would have to be made again in the library's, and every path that
forgets one direction is an edit that the history misses, the defect that
issue~9 names as the one users of comparable tools report most.  The parts
of such a library that QDE would keep (a rounded box, a cubic curve) are the
small parts.  So the view is made of plain \texttt{QGraphicsItem}s that hold
nothing but what they draw: every item is made from the model, and remade or
moved when the model says that it changed.  There is one model and one
history.

The rule that follows is the whole design of the view:
\begin{itemize}
\item The view \emph{never} changes the graph.  A gesture ends in a command
  given to \texttt{document.do}; the view learns of the result, like of an
  undo or a redo, from the graph's \texttt{changed} signal.
\item The view asks the model before it shows anything as possible: a
  connection dragged over a port is drawn as refused exactly when
  \texttt{graph.refusal} gives a reason, and the reason is the text that the
  status bar shows.  The view never tries a change to see whether it works.
\end{itemize}

The view lives in three modules: \texttt{node\_items} draws nodes, ports and
connections; \texttt{graph\_view} shows a scene's graph and takes the mouse
and the keys; \texttt{node\_search} is the popup that adds a node.

\section{What a node looks like}
\label{sec:node-items}

A node is a rounded box.  Its header has the colour of the node's category
and says what the node is and which one: the name of its definition in bold,
its id below in a smaller face.  Below the header each port of the node's
definition has a row, with a small disc on the left edge; the node's one
output has a disc on the right edge, in the first row.  Parameters have no
rows: they hold values, not connections, and the parameter view edits them.  The output node has no output disc.  A disc has
the colour of its type, so that a camera's orange output visibly does not
belong in a union's green ports; a port that takes many connections (the
lights of the output node) is drawn as a pill, the way Blender draws its
multi-input sockets.

The measures are chosen for the bundled projects, whose nodes stand 150
units apart in columns and 100 apart in rows: a box 128 wide leaves room for
the curves between columns, and even the output node, with three ports, is
shorter than a row.  The view draws a unit of the model as one pixel at
zoom~1.

@d Choose the measures and colours of the node graph
@{NODE_WIDTH = 128.0
HEADER_HEIGHT = 32.0
ROW_HEIGHT = 18.0
PORT_RADIUS = 5.0
CORNER = 6.0
ERROR_WIDTH = 220.0

CATEGORY_COLOURS = {"primitive": "#3f6fa8", "operation": "#3f8a55",
                    "transform": "#7b55a8", "replication": "#2f8c8c",
                    "material": "#b0672e", "scene": "#56606e", "post": "#8e4a6e"}
OTHER_CATEGORY_COLOUR = "#5a5a5a"
PORT_COLOURS = {"sdf": "#4fc9a4", "camera": "#e89b3c", "light": "#f0dc5a",
                "post": "#c678dd"}
BODY_COLOUR = "#303133"
OUTLINE_COLOUR = "#121212"
SELECTED_COLOUR = "#ffb347"
ERROR_COLOUR = "#e0443e"
TEXT_COLOUR = "#e8e8e8"
DIM_TEXT_COLOUR = "#a8acb0"@| NODE_WIDTH HEADER_HEIGHT PORT_COLOURS CATEGORY_COLOURS ERROR_COLOUR @}

The items draw their text in the application's font, at sizes of their own.

@d Choose a font for the node graph
@{def _font(size, bold=False):
    font = QtGui.QFont(QtWidgets.QApplication.font())
    font.setPointSizeF(size)
    font.setBold(bold)
    return font@}

@o qde/editor/node_items.py
@{# Tangled from chapters/graph-view.w: edit the chapter, not this file.
"""Node graph items: node boxes, their ports and the edges between them."""

@<Import for the node items module@>

@<Choose the measures and colours of the node graph@>


@<Choose a font for the node graph@>


class PortItem(QtWidgets.QGraphicsItem):
    """A port of a node: an input on the left edge or the output on the right edge."""

    @<Make a port of a node@>

    @<Draw a port, showing whether it would take the dragged connection@>


class NodeItem(QtWidgets.QGraphicsItem):
    """A node of the graph: a rounded box with a title, its ports and maybe an error."""

    @<Make a node item with its ports@>

    @<Measure a node item@>

    @<Draw a node's box@>

    @<Draw the names of a node's ports@>

    @<Mark a node as failing and show why@>


class EdgeItem(QtWidgets.QGraphicsPathItem):
    """A connection drawn as a cubic curve from an output to an input."""

    @<Draw a connection as a cubic curve@>@| PortItem NodeItem EdgeItem @}

A port item is a child of its node's item, so that it moves with the box.  It
knows which port it is (its node, the input's name, or \texttt{None} for the
output) and its type.  While a connection is dragged the view gives the port
under the mouse a \texttt{state}, \texttt{"accepted"} or
\texttt{"refused"}, which the port shows with a white or a red ring.  A
port under the mouse grows a little, to say that it can be taken.  The port
keeps its own note of the hover, from Qt's hover events: asking Qt whether
the item is under the mouse asks the window system where the cursor is, a
round trip for every port at every repaint.

@d Make a port of a node
@{def __init__(self, node_item, name, type, is_output, many=False):
    super().__init__(node_item)
    self.node_item = node_item
    self.name = name
    self.type = type
    self.is_output = is_output
    self.many = many
    self.state = None
    self._hovered = False
    self.setCacheMode(QtWidgets.QGraphicsItem.CacheMode.DeviceCoordinateCache)
    self.setAcceptHoverEvents(True)
    self.setCursor(Qt.CursorShape.CrossCursor)
    self.setZValue(2)

@@property
def node_id(self):
    """The id of the node whose port this is."""
    return self.node_item.node_id

def set_state(self, state):
    """Show the port as a drop target: None, 'accepted' or 'refused'."""
    if state != self.state:
        self.state = state
        self.update()

def hoverEnterEvent(self, event):
    self._hovered = True
    self.update()

def hoverLeaveEvent(self, event):
    self._hovered = False
    self.update()@| node_id set_state @}

@d Draw a port, showing whether it would take the dragged connection
@{def boundingRect(self):
    reach = PORT_RADIUS + 4
    tall = 3 if self.many else 0
    return QtCore.QRectF(-reach, -reach - tall, 2 * reach, 2 * (reach + tall))

def paint(self, painter, option, widget=None):
    painter.setRenderHint(QtGui.QPainter.RenderHint.Antialiasing)
    radius = PORT_RADIUS + (1.5 if self.state or self._hovered else 0)
    ring = {"refused": ERROR_COLOUR, "accepted": "#ffffff"}.get(self.state, "#151515")
    painter.setPen(QtGui.QPen(QtGui.QColor(ring), 1.6 if self.state else 1.2))
    painter.setBrush(QtGui.QColor(PORT_COLOURS.get(self.type, "#cccccc")))
    if self.many:
        painter.drawRoundedRect(QtCore.QRectF(-radius, -radius - 3, 2 * radius,
                                              2 * radius + 6), radius, radius)
    else:
        painter.drawEllipse(QtCore.QPointF(0, 0), radius, radius)@}

A node item stands at the node's position, which is the top left corner of
its box.  It is selectable, so that Qt's rubber band and selection work on
it, but not movable: Qt would move it by itself, and a move must be a
command (section~\ref{sec:moving-nodes}).  Each port's tool tip gives its
name, its type and the definition's description of it.  A selected node
comes to the front, so that a node dragged over another is drawn above it.
Nodes and ports keep their picture in a pixmap at the zoom of the view
(Qt's device coordinate cache), so that a drag, which only moves them,
draws each box once and then copies it, instead of drawing every box with
its text, shadow and ports again at every step of the mouse.

@d Make a node item with its ports
@{def __init__(self, node):
    super().__init__()
    self.node_id = node.id
    self.definition = node.definition
    self.error = None
    self._error_text = ""
    self.setFlag(QtWidgets.QGraphicsItem.GraphicsItemFlag.ItemIsSelectable)
    self.setCacheMode(QtWidgets.QGraphicsItem.CacheMode.DeviceCoordinateCache)
    self.setZValue(1)
    self.setPos(*node.position)
    self.setToolTip(self.definition.description)
    self.inputs = {}
    for row, port in enumerate(self.definition.ports):
        item = self.inputs[port.name] = PortItem(self, port.name, port.type, False,
                                                 port.many)
        item.setPos(0.0, self._row_y(row))
        item.setToolTip(f"{port.name} ({port.type}{', many' if port.many else ''})"
                        + (f": {port.description}" if port.description else ""))
    self.output = None
    if self.definition.output is not None:
        self.output = PortItem(self, None, self.definition.output, True)
        self.output.setPos(NODE_WIDTH, self._row_y(0))
        self.output.setToolTip(f"output ({self.definition.output})")

def itemChange(self, change, value):
    if change == QtWidgets.QGraphicsItem.GraphicsItemChange.ItemSelectedHasChanged:
        self.setZValue(3 if self.error else 2 if value else 1)
    return super().itemChange(change, value)@}

The box is as tall as its rows; what the item covers reaches a little
further, over the discs on both edges and over an error message below the
box.  Its \emph{shape}, which decides what a click or the rubber band hits,
is the box alone.

@d Measure a node item
@{def _row_y(self, row):
    return HEADER_HEIGHT + ROW_HEIGHT * row + ROW_HEIGHT / 2 + 3

@@property
def height(self):
    """The height of the box: the header and a row for each port (at least one)."""
    return HEADER_HEIGHT + ROW_HEIGHT * max(1, len(self.inputs)) + 8

def box(self):
    """The node's box, in the item's coordinates."""
    return QtCore.QRectF(0.0, 0.0, NODE_WIDTH, self.height)

def boundingRect(self):
    rect = self.box().adjusted(-PORT_RADIUS - 4, -3, PORT_RADIUS + 4, 5)
    if self.error:
        rect = rect.united(self._error_rect().adjusted(-2, -2, 2, 2))
    return rect

def shape(self):
    path = QtGui.QPainterPath()
    path.addRoundedRect(self.box(), CORNER, CORNER)
    return path

def input_anchor(self, name):
    """Where a connection into the port called name ends, in the scene."""
    return self.inputs[name].scenePos()

def output_anchor(self):
    """Where a connection out of the node starts, in the scene."""
    return self.output.scenePos()@| input_anchor output_anchor @}

The box is drawn in three layers: a soft shadow, the body, and the header,
which is the part of the rounded body above the header's lower edge, so that
its top corners are round and its bottom edge straight.  The outline says
the node's state: orange when it is selected, red when its shader part
failed, near black otherwise.  A name that does not fit is cut with an
ellipsis (the tool tip has the definition's description).

@d Draw a node's box
@{def paint(self, painter, option, widget=None):
    painter.setRenderHint(QtGui.QPainter.RenderHint.Antialiasing)
    painter.setRenderHint(QtGui.QPainter.RenderHint.TextAntialiasing)
    body = QtGui.QPainterPath()
    body.addRoundedRect(self.box(), CORNER, CORNER)
    painter.setPen(Qt.PenStyle.NoPen)
    painter.setBrush(QtGui.QColor(0, 0, 0, 70))
    painter.drawPath(body.translated(2.0, 3.0))
    painter.setBrush(QtGui.QColor(BODY_COLOUR))
    painter.drawPath(body)
    header = QtGui.QPainterPath()
    header.addRect(QtCore.QRectF(0, 0, NODE_WIDTH, HEADER_HEIGHT))
    painter.setBrush(QtGui.QColor(CATEGORY_COLOURS.get(self.definition.category,
                                                       OTHER_CATEGORY_COLOUR)))
    painter.drawPath(body.intersected(header))
    outline = (QtGui.QPen(QtGui.QColor(ERROR_COLOUR), 2.4) if self.error else
               QtGui.QPen(QtGui.QColor(SELECTED_COLOUR), 2.0) if self.isSelected() else
               QtGui.QPen(QtGui.QColor(OUTLINE_COLOUR), 1.0))
    painter.setPen(outline)
    painter.setBrush(Qt.BrushStyle.NoBrush)
    painter.drawPath(body)
    self._paint_title(painter)
    self._paint_labels(painter)
    if self.error:
        self._paint_error(painter)

@<Write a node's name and id in its header@>@}

The name is the definition's, in bold; the id below it is lighter and
smaller, since it tells apart nodes of a kind rather than saying what they
do.

@d Write a node's name and id in its header
@{def _paint_title(self, painter):
    width = NODE_WIDTH - 14
    for text, font, colour, top, elide in (
            (self.definition.name, _font(8.2, True), TEXT_COLOUR, 3,
             Qt.TextElideMode.ElideRight),
            (self.node_id, _font(7.0), "#c8ffffff", 17, Qt.TextElideMode.ElideMiddle)):
        painter.setFont(font)
        painter.setPen(QtGui.QColor(colour))
        shown = QtGui.QFontMetricsF(font).elidedText(text, elide, width)
        painter.drawText(QtCore.QRectF(7, top, width, 14),
                         Qt.AlignmentFlag.AlignLeft | Qt.AlignmentFlag.AlignVCenter,
                         shown)@}

Each port's row names the port beside its disc; the output's row names the
type it gives.

@d Draw the names of a node's ports
@{def _paint_labels(self, painter):
    painter.setFont(_font(7.5))
    painter.setPen(QtGui.QColor(DIM_TEXT_COLOUR))
    middle = Qt.AlignmentFlag.AlignVCenter
    for item in self.inputs.values():
        painter.drawText(QtCore.QRectF(10, item.pos().y() - 8, NODE_WIDTH / 2, 16),
                         Qt.AlignmentFlag.AlignLeft | middle, item.name)
    if self.output is not None:
        painter.drawText(QtCore.QRectF(NODE_WIDTH / 2 - 10, self.output.pos().y() - 8,
                                       NODE_WIDTH / 2, 16),
                         Qt.AlignmentFlag.AlignRight | middle, self.output.type)@}

A node whose part of the shader fails to compile is marked in red, and the
compiler's message stands below its box in a red panel, wrapped to a width a
little wider than the box and cut after six lines; the whole message is the
node's tool tip.  The render view finds the failing node and the main
window tells the graph view (section~\ref{sec:compile-errors}); the item only
shows it.  A failing node is drawn above its neighbours, so that its message
is not hidden by the node below.

@d Mark a node as failing and show why
@{def set_error(self, message):
    """Mark the node as failing with message, or as fine with None."""
    self.prepareGeometryChange()
    self.error = message
    lines = (message or "").splitlines()
    self._error_text = "\n".join(lines[:6]) + ("\n\u2026" if len(lines) > 6 else "")
    self.setToolTip(message or self.definition.description)
    self.setZValue(3 if message else 2 if self.isSelected() else 1)
    self.update()

def _error_rect(self):
    metrics = QtGui.QFontMetricsF(_font(7.5))
    text = metrics.boundingRect(QtCore.QRectF(0, 0, ERROR_WIDTH - 12, 1000),
                                Qt.TextFlag.TextWordWrap, self._error_text)
    return QtCore.QRectF(0, self.height + 6, ERROR_WIDTH, text.height() + 10)

def _paint_error(self, painter):
    rect = self._error_rect()
    painter.setPen(QtGui.QPen(QtGui.QColor(ERROR_COLOUR), 1.2))
    painter.setBrush(QtGui.QColor(70, 18, 18, 235))
    painter.drawRoundedRect(rect, 4, 4)
    painter.setPen(QtGui.QColor("#ffd9d6"))
    painter.setFont(_font(7.5))
    painter.drawText(rect.adjusted(6, 5, -6, -5), Qt.TextFlag.TextWordWrap,
                     self._error_text)@| set_error @}

A connection is a cubic B\'ezier curve from the output's disc $P_0$ to the
input's disc $P_3$,
\begin{equation}
B(t) = (1-t)^3 P_0 + 3(1-t)^2 t\, P_1 + 3(1-t) t^2 P_2 + t^3 P_3,
\qquad P_1 = P_0 + (r, 0),\quad P_2 = P_3 - (r, 0),
\end{equation}
whose inner control points lie level with the ends, so that the curve
leaves the output to the right and enters the input from the left;
$r = \max(|x_3 - x_0|/2,\ 40)$ makes it an S between nodes far apart and a
loop that still leaves to the right when the input lies left of the output.
The curve has the colour of the type it carries, brighter and wider when it
touches a selected node, so that a selection shows where its node's shape
comes from and goes to; a connection that the graph would refuse is drawn
dashed and red.  Curves lie below the boxes and
take no clicks: a connection is taken by its input's disc
(section~\ref{sec:connecting}).

@d Draw a connection as a cubic curve
@{def __init__(self, type, connection=None):
    super().__init__()
    self.connection = connection
    self.type = type
    self.setZValue(0)
    self.setAcceptedMouseButtons(Qt.MouseButton.NoButton)
    self._refused = self._highlighted = False
    self._restyle()

def set_refused(self, refused):
    """Draw the curve as refused (dashed, red) or as carrying its type."""
    self._refused = refused
    self._restyle()

def set_highlighted(self, highlighted):
    """Draw the curve brighter and wider, for a connection of a selected node."""
    if highlighted != self._highlighted:
        self._highlighted = highlighted
        self._restyle()

@<Choose the pen of a connection@>

def set_ends(self, start, end):
    """Draw the curve from the point start (an output) to the point end (an input)."""
    reach = max(abs(end.x() - start.x()) * 0.5, 40.0)
    path = QtGui.QPainterPath(start)
    path.cubicTo(start + QtCore.QPointF(reach, 0), end - QtCore.QPointF(reach, 0), end)
    self.setPath(path)@| set_refused set_highlighted set_ends @}

A refused curve is red whatever it carries; otherwise its type gives the
colour, and a highlight makes it lighter, opaque and wider.

@d Choose the pen of a connection
@{def _restyle(self):
    if self._refused:
        pen = QtGui.QPen(QtGui.QColor(ERROR_COLOUR), 2.2, Qt.PenStyle.DashLine)
    else:
        colour = QtGui.QColor(PORT_COLOURS.get(self.type, "#cccccc"))
        colour = colour.lighter(135) if self._highlighted else colour
        colour.setAlpha(255 if self._highlighted else 210)
        pen = QtGui.QPen(colour, 3.0 if self._highlighted else 2.2)
    pen.setCapStyle(Qt.PenCapStyle.RoundCap)
    self.setPen(pen)@}


\section{A view that follows the model}
\label{sec:following-graph}

A \texttt{GraphView} is made with the document it shows.  It draws the
graph of the document's current scene, and follows three signals: the
document's \texttt{scene\_changed}, which puts another graph in front of it;
the graph's \texttt{changed}, which says what changed in the graph, whether a
command of this view did it, a command of another panel, an undo or a redo;
and the document's \texttt{selection\_changed}.  Besides the methods of its
gestures, it offers to the window the methods of the Edit menu
(\texttt{copy}, \texttt{cut}, \texttt{paste}, \texttt{delete\_selection},
\texttt{duplicate}, \texttt{select\_all}, \texttt{frame\_selection}), the
marking of compile errors (\texttt{mark\_error}, \texttt{clear\_errors}) and
one Qt signal, \texttt{status\_message}, with a line for the status bar.

@o qde/editor/graph_view.py
@{# Tangled from chapters/graph-view.w: edit the chapter, not this file.
"""The node graph view: a scene's graph in QDE's own items, edited by commands."""

@<Import for the graph view module@>

@<Choose the measures of the graph view@>


@<Remember the state of a gesture@>


@<Name the ends of a connection@>


class GraphView(SaysOnce, ClaimedKeys, QtWidgets.QGraphicsView):
    """The node graph of a document's current scene; every edit is a command."""

    status_message = Signal(str)

    @<Make a graph view of a document@>

    @<Show a scene's graph@>

    @<Follow the changes of the graph@>

    @<Make and drop the items of nodes and connections@>

    @<Keep the selection of the view and of the document alike@>

    @<Zoom around the cursor@>

    @<Frame the selection@>

    @<Draw the grid behind the graph@>

    @<Turn the mouse and the keys into commands@>

    @<Delete and duplicate the selection@>

    @<Copy and paste nodes through the clipboard@>

    @<Mark the nodes whose shader parts fail@>

    @<Let tests and other panels reach the items@>@| GraphView status_message @}

The gestures of the mouse and the keys make the largest part of the view;
each is a section of its own below.

@d Turn the mouse and the keys into commands
@{@<Find the port or node under the mouse@>

@<Send the mouse to the gesture it starts@>

@<Start moving nodes@>

@<Move the nodes with the mouse as one command@>

@<Pick up a connection at a port@>

@<Refuse a connection while dragging@>

@<Drop a connection on a port@>

@<End the gestures@>

@<Take the keys of the graph view@>

@<Add the node chosen in the search at the cursor@>@}

The view keeps a table from node ids to node items and one from connections
to edge items; these tables are the only state it adds to the model's.  Its
Qt scene is large and fixed, so that the user can pan anywhere without the
scroll area clamping the view to the items (the scroll bars are hidden;
panning is the middle button's).

@d Make a graph view of a document
@{def __init__(self, document, parent=None):
    super().__init__(parent)
    self.document = document
    self.setScene(QtWidgets.QGraphicsScene(self))
    self.scene().setSceneRect(-50000.0, -50000.0, 100000.0, 100000.0)
    self._set_up_viewing()
    self._nodes, self._edges, self._errors, self._views = {}, {}, {}, {}
    self._model_scene = self._graph = None
    self._syncing = False
    self._connection_drag = self._node_drag = self._pan = self._mouse = None
    self._message = ""
    self._fitting = False
    self._add_at = QtCore.QPointF()
    self._library = document.project.library
    self.search = NodeSearch(self._library, self)
    self.search.chosen.connect(self._add_chosen)
    self.scene().selectionChanged.connect(self._selection_to_document)
    document.scene_changed.connect(self._show_scene)
    document.selection_changed.connect(self._selection_from_document)
    self._show_scene(document.scene)

def detach(self):
    """Stop following the document (before the view is thrown away)."""
    self.document.scene_changed.disconnect(self._show_scene)
    self.document.selection_changed.disconnect(self._selection_from_document)
    if self._graph is not None:
        self._graph.changed.disconnect(self._follow)
        self._graph = None

@<Set the view up for looking at a graph@>@}

The view is drawn antialiased, and whole: the grid behind the graph moves
with it, so Qt's partial updates would leave seams.  It zooms and pans by
its own rules (section~\ref{sec:looking-around}), not by Qt's anchors; a left
drag on empty space is Qt's rubber band, which selects every node whose box
it touches.  It takes the keyboard focus when clicked, and follows the mouse
even when no button is held, to know where the cursor is when Tab is pressed.

@d Set the view up for looking at a graph
@{def _set_up_viewing(self):
    self.setRenderHints(QtGui.QPainter.RenderHint.Antialiasing
                        | QtGui.QPainter.RenderHint.TextAntialiasing
                        | QtGui.QPainter.RenderHint.SmoothPixmapTransform)
    view = QtWidgets.QGraphicsView
    self.setViewportUpdateMode(view.ViewportUpdateMode.FullViewportUpdate)
    self.setTransformationAnchor(view.ViewportAnchor.NoAnchor)
    self.setResizeAnchor(view.ViewportAnchor.AnchorViewCenter)
    self.setDragMode(view.DragMode.RubberBandDrag)
    self.setRubberBandSelectionMode(Qt.ItemSelectionMode.IntersectsItemShape)
    self.setHorizontalScrollBarPolicy(Qt.ScrollBarPolicy.ScrollBarAlwaysOff)
    self.setVerticalScrollBarPolicy(Qt.ScrollBarPolicy.ScrollBarAlwaysOff)
    self.setFrameShape(QtWidgets.QFrame.Shape.NoFrame)
    self.setFocusPolicy(Qt.FocusPolicy.StrongFocus)
    self.setMouseTracking(True)@}

Showing a scene means following its graph instead of the last one, and
making the items afresh.  Where the view looked in a scene is remembered
when the user goes to another, and given back when they return; a scene seen
for the first time is framed whole (section~\ref{sec:looking-around}).  Any
gesture under way ends: its nodes belong to the old scene.  While the items
are made, the view does not pass Qt's selection back to the document
(section~\ref{sec:selection}).

@d Show a scene's graph
@{def _show_scene(self, scene):
    if self._graph is not None:
        self._graph.changed.disconnect(self._follow)
        self._views[self._model_scene] = (self.transform(), self._centre())
    self._cancel_gestures()
    self._model_scene, self._graph = scene, scene.graph
    self._graph.changed.connect(self._follow)
    self._syncing = True
    try:
        self._nodes.clear()
        self._edges.clear()
        self._errors.clear()
        self.scene().clear()
        for node in self._graph.nodes:
            self._add_node_item(node)
        for connection in self._graph.connections:
            self._add_edge_item(connection)
    finally:
        self._syncing = False
    self._selection_from_document()
    self._restore_view(scene)@}

Each kind of change of the graph has one answer.  A removed node takes its
connections with it, and the change lists them.  A node put back by an undo
arrives as an \texttt{added} change followed by one \texttt{connected}
change for each of its connections, so that the view needs no knowledge of
how undo works.  A value change alters nothing that the view draws.

@d Follow the changes of the graph
@{def _follow(self, change):
    if change.kind == "added":
        self._add_node_item(self._graph.node(change.node))
    elif change.kind == "removed":
        self._remove_node_item(change.node, change.connections)
    elif change.kind == "connected":
        for connection in change.connections:
            self._add_edge_item(connection)
    elif change.kind == "disconnected":
        for connection in change.connections:
            self._remove_edge_item(connection)
    elif change.kind == "moved":
        self._nodes[change.node].setPos(*self._graph.node(change.node).position)
        for connection, edge in self._edges.items():
            if change.node in (connection.source, connection.target):
                self._place_edge(edge)@}

A node that comes back keeps the error mark it had (the render view reports
errors per node id, and an undo of a deletion does not fix a shader).  A
connection's curve runs between the anchors of its two nodes' ports.

@d Make and drop the items of nodes and connections
@{def _add_node_item(self, node):
    item = self._nodes[node.id] = NodeItem(node)
    self.scene().addItem(item)
    if node.id in self._errors:
        item.set_error(self._errors[node.id])

def _remove_node_item(self, node_id, connections):
    if node_id in self._connection_drag_nodes():
        self._cancel_gestures()
    for connection in connections:
        self._remove_edge_item(connection)
    self.scene().removeItem(self._nodes.pop(node_id))

def _add_edge_item(self, connection):
    edge = EdgeItem(self._nodes[connection.source].output.type, connection)
    edge.set_highlighted(self._nodes[connection.source].isSelected()
                         or self._nodes[connection.target].isSelected())
    self._edges[connection] = edge
    self.scene().addItem(edge)
    self._place_edge(edge)

def _remove_edge_item(self, connection):
    edge = self._edges.pop(connection, None)
    if edge is not None:
        self.scene().removeItem(edge)

def _place_edge(self, edge):
    connection = edge.connection
    edge.set_ends(self._nodes[connection.source].output_anchor(),
                  self._nodes[connection.target].input_anchor(connection.input))@}

\subsection{Selection}
\label{sec:selection}

The document owns the selection, so that the parameter view and the graph
view show the same nodes; Qt's scene has a selection of its own, which the
rubber band and clicks change.  The two are kept alike in both directions,
and a flag keeps each direction from answering the other: when the view
passes its selection to the document, the document's signal comes back and
is ignored, and when the document's selection is shown on the items, the
items' signals are ignored.  Removing a selected node's item changes Qt's
selection, and the document hears of that as well.  Every change of Qt's
selection also lights up the curves of the selected nodes.

@d Keep the selection of the view and of the document alike
@{def _selected_ids(self):
    return [node_id for node_id, item in self._nodes.items() if item.isSelected()]

def _selection_to_document(self):
    selected = set(self._selected_ids())
    for connection, edge in self._edges.items():
        edge.set_highlighted(bool(selected & {connection.source, connection.target}))
    if not self._syncing:
        self._syncing = True
        try:
            self.document.select_nodes(self._selected_ids())
        finally:
            self._syncing = False

def _selection_from_document(self):
    if not self._syncing:
        self._syncing = True
        try:
            for node_id, item in self._nodes.items():
                item.setSelected(node_id in self.document.selection)
        finally:
            self._syncing = False

def _select(self, node_ids):
    self.document.select_nodes([i for i in node_ids if i in self._nodes])

def select_all(self):
    """Select every node of the scene."""
    self._select(self._nodes)@}

\section{Looking around: zoom, pan, frame}
\label{sec:looking-around}

The wheel zooms around the cursor: the point of the graph under the cursor
stays under it, as in every map and every node editor.  If $s$ is the scene
point under the cursor before the zoom and $s'$ the one after, the view
scrolls by $(s - s')\,z$ pixels at the new zoom $z$ to bring $s$ back.  One
notch of the wheel (120 eighths of a degree) zooms by
$1.0015^{120} \approx 1.2$; the zoom stays between 0.2, where a hundred
nodes fit in a panel, and 3, where a port's disc is 30 pixels wide.

@d Choose the measures of the graph view
@{BACKGROUND_COLOUR = "#1e1f21"
GRID_COLOURS = ((20.0, "#26282b"), (100.0, "#2f3236"))
MIN_ZOOM, MAX_ZOOM, FRAME_ZOOM = 0.2, 3.0, 1.25
WHEEL_ZOOM = 1.0015
PORT_REACH = 9
DRAG_THRESHOLD = 3@| MIN_ZOOM MAX_ZOOM @}

@d Zoom around the cursor
@{def _zoom(self):
    return self.transform().m11()

def _centre(self):
    return self.mapToScene(self.viewport().rect().center())

def zoom_by(self, factor, view_point=None):
    """Zoom by factor (within limits), keeping the graph's point under view_point."""
    if view_point is None:
        view_point = self.viewport().rect().center()
    before = self.mapToScene(view_point)
    self._fitting = False
    zoom = min(MAX_ZOOM, max(MIN_ZOOM, self._zoom() * factor))
    self.setTransform(QtGui.QTransform.fromScale(zoom, zoom))
    self._scroll_by((before - self.mapToScene(view_point)) * zoom)

def _scroll_by(self, shift):
    for bar, step in ((self.horizontalScrollBar(), shift.x()),
                      (self.verticalScrollBar(), shift.y())):
        bar.setValue(bar.value() + round(step))

def wheelEvent(self, event):
    self.zoom_by(WHEEL_ZOOM ** event.angleDelta().y(), event.position().toPoint())
    event.accept()@| zoom_by @}

F frames the selection, or the whole graph when nothing is selected, and
Home the whole graph, as in Blender: the
view zooms so that the nodes fill it with a margin, but never closer than
1.25, so that a single framed node does not fill the screen.  A scene shown
for the first time is framed whole, and stays framed while the view changes
its size (as the window lays out its docks, or the user drags a dock's
edge), until the user zooms, pans or frames for himself.

@d Frame the selection
@{def frame_selection(self):
    """Fit the selected nodes (all nodes if none is selected) into the view."""
    selected = [self._nodes[i] for i in self._selected_ids()]
    self._fitting = False
    self._frame(selected or list(self._nodes.values()))

def frame_all(self):
    """Fit every node of the scene into the view."""
    self._fitting = False
    self._frame(list(self._nodes.values()))

def _frame(self, items):
    rect = QtCore.QRectF()
    for item in items:
        rect = rect.united(item.sceneBoundingRect())
    rect.adjust(-30.0, -30.0, 30.0, 30.0)
    size = self.viewport().size()
    zoom = min(size.width() / rect.width(), size.height() / rect.height(), FRAME_ZOOM)
    zoom = max(MIN_ZOOM, zoom)
    self.setTransform(QtGui.QTransform.fromScale(zoom, zoom))
    self.centerOn(rect.center())

def _restore_view(self, scene):
    self._fitting = scene not in self._views
    if self._fitting:
        self._frame(list(self._nodes.values()))
    else:
        transform, centre = self._views[scene]
        self.setTransform(transform)
        self.centerOn(centre)

def resizeEvent(self, event):
    super().resizeEvent(event)
    if self._fitting:
        self._frame(list(self._nodes.values()))@| frame_selection @}

Behind the graph lies a dark grid of two weights, a fine line every 20
units and a stronger one every 100, which gives a sense of scale and of
movement while panning.  A grid whose lines would come closer than seven
pixels is left out, so that a far zoom is not a grey blur.  The lines are
cosmetic (width 0): one pixel at every zoom; they run along the pixel rows
and columns, so they are drawn without antialiasing, which would only blur
them and slow the drawing.

@d Draw the grid behind the graph
@{def drawBackground(self, painter, rect):
    painter.fillRect(rect, QtGui.QColor(BACKGROUND_COLOUR))
    painter.setRenderHint(QtGui.QPainter.RenderHint.Antialiasing, False)
    for step, colour in GRID_COLOURS:
        if step * self._zoom() < 7:
            continue
        lines = []
        x = math.floor(rect.left() / step) * step
        while x < rect.right():
            lines.append(QtCore.QLineF(x, rect.top(), x, rect.bottom()))
            x += step
        y = math.floor(rect.top() / step) * step
        while y < rect.bottom():
            lines.append(QtCore.QLineF(rect.left(), y, rect.right(), y))
            y += step
        painter.setPen(QtGui.QPen(QtGui.QColor(colour), 0))
        painter.drawLines(lines)@}

\section{The mouse}

A press of the mouse starts one of four gestures, chosen by the button and
by what lies under the cursor: the middle button pans; the right button
opens the search for a node to add (section~\ref{sec:adding}); the left
button on a port starts a connection (section~\ref{sec:connecting}), on a
node moves it (section~\ref{sec:moving-nodes}), and on empty space draws
Qt's rubber band.  A port is found within nine pixels of the cursor, a
little more than its disc, since discs are small targets at a far zoom; of
several, the nearest wins.

@d Find the port or node under the mouse
@{def _port_at(self, view_point, excluded=None):
    reach = QtCore.QRect(view_point.x() - PORT_REACH, view_point.y() - PORT_REACH,
                         2 * PORT_REACH, 2 * PORT_REACH)
    point = self.mapToScene(view_point)
    ports = [item for item in self.items(reach)
             if isinstance(item, PortItem) and item is not excluded]
    return min(ports, key=lambda port: QtCore.QLineF(port.scenePos(), point).length(),
               default=None)

def _node_at(self, view_point):
    item = self.itemAt(view_point)
    while item is not None and not isinstance(item, NodeItem):
        item = item.parentItem()
    return item@}

A gesture in progress gets the moves and the release of its button; only
without one does Qt see them, for its rubber band.  Every move is
remembered, for a Tab pressed while the cursor is outside the view's window.

@d Send the mouse to the gesture it starts
@{def mousePressEvent(self, event):
    self.setFocus(Qt.FocusReason.MouseFocusReason)
    button = event.button()
    if button == Qt.MouseButton.MiddleButton:
        self._pan, self._fitting = event.pos(), False
        self.viewport().setCursor(Qt.CursorShape.ClosedHandCursor)
    elif button == Qt.MouseButton.RightButton:
        self.open_search(event.pos())
    elif button == Qt.MouseButton.LeftButton and self._port_at(event.pos()) is not None:
        self._start_connection(self._port_at(event.pos()), event.pos())
    elif button == Qt.MouseButton.LeftButton and self._node_at(event.pos()) is not None:
        self._press_node(self._node_at(event.pos()), event)
    else:
        super().mousePressEvent(event)

def mouseMoveEvent(self, event):
    self._mouse = event.pos()
    if self._pan is not None:
        shift = event.pos() - self._pan
        self._pan = event.pos()
        self._scroll_by(QtCore.QPointF(-shift))
    elif self._node_drag is not None:
        self._drag_nodes_to(event.pos())
    elif self._connection_drag is not None:
        self._drag_connection_to(event.pos())
    else:
        super().mouseMoveEvent(event)

def mouseReleaseEvent(self, event):
    button = event.button()
    if self._pan is not None and button == Qt.MouseButton.MiddleButton:
        self._pan = None
        self.viewport().unsetCursor()
    elif self._node_drag is not None and button == Qt.MouseButton.LeftButton:
        self._release_nodes()
    elif self._connection_drag is not None and button == Qt.MouseButton.LeftButton:
        self._drag_connection_to(event.pos())
        self._drop_connection()
    else:
        super().mouseReleaseEvent(event)@}

\subsection{Moving nodes}
\label{sec:moving-nodes}

A press on a node selects it, unless it is selected already; with Ctrl or
Shift held the press adds it to the selection or takes it out.  All the
selected nodes then move with the mouse.  Each move of the mouse is a
\texttt{MoveNodes} command that puts every selected node at its place at the
press plus the way the mouse has gone since; all the commands of one drag
carry the merge key \texttt{("move", token)}, with a token that the document
gave at the press, so the history merges them into one step
(section~\ref{sec:history}), and one undo
puts the nodes back where they stood before the drag.  Because each command
gives absolute places computed from the press, merged steps and rounding
cannot drift.  A press that moves less than three pixels is a click: it
moves nothing and records nothing, and a click on one of several selected
nodes selects that node alone, as in Blender.

@d Remember the state of a gesture
@{class _NodeDrag:
    """Nodes being dragged: the press, its gesture token, where the nodes stood then."""

    def __init__(self, token, start, origins, clicked, toggled):
        self.token = token
        self.start = start
        self.origins = origins
        self.clicked = clicked
        self.toggled = toggled
        self.moved = False


class _ConnectionDrag:
    """A connection being dragged from the port fixed, maybe picked up from an input."""

    def __init__(self, fixed, detached, rubber):
        self.fixed = fixed
        self.detached = detached
        self.rubber = rubber
        self.target = None
        self.reason = None@}

@d Start moving nodes
@{def _press_node(self, node, event):
    toggled = bool(event.modifiers() & (Qt.KeyboardModifier.ControlModifier
                                        | Qt.KeyboardModifier.ShiftModifier))
    if toggled:
        node.setSelected(not node.isSelected())
    elif not node.isSelected():
        self._select([node.node_id])
    if node.isSelected():
        origins = {i: self._graph.node(i).position for i in self._selected_ids()}
        self._node_drag = _NodeDrag(self.document.gesture(), event.pos(), origins,
                                    node.node_id, toggled)@}

@d Move the nodes with the mouse as one command
@{def _drag_nodes_to(self, view_point):
    drag = self._node_drag
    if not drag.moved and (view_point - drag.start).manhattanLength() < DRAG_THRESHOLD:
        return
    drag.moved = True
    shift = self.mapToScene(view_point) - self.mapToScene(drag.start)
    positions = {i: (x + shift.x(), y + shift.y())
                 for i, (x, y) in drag.origins.items()}
    self._do(commands.MoveNodes, self._model_scene, positions,
             merge_key=("move", drag.token))

def _release_nodes(self):
    drag, self._node_drag = self._node_drag, None
    if not drag.moved and not drag.toggled and len(drag.origins) > 1:
        self._select([drag.clicked])@}

\subsection{Connecting ports}
\label{sec:connecting}

A connection is made by dragging from one port to another, in either
direction: from an output to an input, or from a free input back to an
output.  While the button is held a rubber curve runs from the fixed port to
the cursor, and snaps to a port that the cursor comes near.  As in Blender,
a press on an input that already has a connection picks that connection up
by its end instead: its curve is hidden, the rubber curve runs from the
connection's source, and where the user lets go decides what becomes of it.
Let go over empty space, and the connection is broken (a
\texttt{Disconnect} command); over another input, it moves there (a
\texttt{Disconnect} and a \texttt{Connect} in one \texttt{Batch}, one undo
step); over its own input, nothing happens.  An input that takes many
connections gives up the one made last.

@d Pick up a connection at a port
@{def _start_connection(self, port, view_point):
    detached, fixed = None, port
    if not port.is_output:
        connections = self._graph.connections_into(port.node_id, port.name)
        if connections:
            detached = connections[-1]
            fixed = self._nodes[detached.source].output
            self._edges[detached].hide()
    rubber = EdgeItem(fixed.type)
    rubber.setZValue(4)
    self.scene().addItem(rubber)
    self._connection_drag = _ConnectionDrag(fixed, detached, rubber)
    self._drag_connection_to(view_point)

def _connection_drag_nodes(self):
    drag = self._connection_drag
    if drag is None:
        return set()
    if drag.detached is None:
        return {drag.fixed.node_id}
    return {drag.fixed.node_id, drag.detached.source, drag.detached.target}@}

Over a port, the drag asks the graph whether it would take the connection,
with \texttt{graph.refusal}, which runs the very checks of
\texttt{connect} and changes nothing (chapter~\ref{chap:node-graph}): a
type that does not match, a cycle, an input that takes one connection and
has one.  The view adds one refusal of its own, which the graph cannot
phrase since it never sees such a request: an output dragged to an output,
or an input to an input.  A refused port gets a red ring, the rubber curve
turns red and dashed, and the reason goes to the status bar; an accepted
port gets a white ring, and the status bar says what letting go will do.
A connection picked up and held over its own input is accepted: letting go
there changes nothing, though the graph, which still holds the connection,
would call it occupied.  The status bar hears of a message only when it
changes, not at every move of the mouse.

@d Refuse a connection while dragging
@{def _drag_connection_to(self, view_point):
    drag = self._connection_drag
    port = self._port_at(view_point, excluded=drag.fixed)
    if drag.target is not None and drag.target is not port:
        drag.target.set_state(None)
    drag.target, drag.reason = port, None
    end = self.mapToScene(view_point)
    if port is not None:
        drag.reason = self._refusal(drag.fixed, port, drag.detached)
        port.set_state("refused" if drag.reason else "accepted")
        end = port.scenePos()
    ends = (drag.fixed.scenePos(), end)
    drag.rubber.set_ends(*(ends if drag.fixed.is_output else reversed(ends)))
    drag.rubber.set_refused(drag.reason is not None)
    self._say(drag.reason or self._drop_text(drag))

def _refusal(self, fixed, port, detached):
    if fixed.is_output == port.is_output:
        side, other = ("output", "input") if port.is_output else ("input", "output")
        return f"an {side} connects to an {other}, not to another {side}"
    source, target = (fixed, port) if fixed.is_output else (port, fixed)
    wanted = (source.node_id, target.node_id, target.name)
    if detached is not None and _ends(detached) == wanted:
        return None
    return self._graph.refusal(*wanted)

@<Run a command, or say why the model refused it@>@}

Every gesture ends in a command given to the document.  The view asks
before it offers a change, but the model has the last word, and a command
that it refuses (a second output node, text on the clipboard that is not
nodes) changes nothing and raises \texttt{GraphError} or
\texttt{SceneError} with the reason, when it is made or when it is done.
So the view makes and runs every command in one place, \texttt{\_do}, which
passes the reason to the status bar and goes on.  An exception must not leave a Qt event handler,
where PyQt would end the program.  A command that is done clears the
status bar of the reason a drag gave.

@d Run a command, or say why the model refused it
@{def _do(self, kind, *arguments, **options):
    try:
        command = self.document.do(kind(*arguments, **options))
    except (GraphError, SceneError) as error:
        self._say(str(error))
        return None
    self._say("")
    return command@}

A connection is compared with the ends a drag would give it by the three
names that make it.

@d Name the ends of a connection
@{def _ends(connection):
    return (connection.source, connection.target, connection.input)@}

@d Drop a connection on a port
@{def _drop_text(self, drag):
    if drag.target is None:
        if drag.detached is None:
            return ""
        gone = drag.detached
        return f"release to disconnect {gone.source} from {gone.target}.{gone.input}"
    source, target = ((drag.fixed, drag.target) if drag.fixed.is_output
                      else (drag.target, drag.fixed))
    return f"connect {source.node_id} to {target.node_id}.{target.name}"

def _drop_connection(self):
    drag = self._connection_drag
    self._end_connection_drag()
    scene, port, detached = self._model_scene, drag.target, drag.detached
    if port is not None and drag.reason is None:
        source, target = ((drag.fixed, port) if drag.fixed.is_output
                          else (port, drag.fixed))
        wanted = (source.node_id, target.node_id, target.name)
        if detached is None:
            self._do(commands.Connect, scene, *wanted)
        elif _ends(detached) != wanted:
            self._do(commands.Batch, "Reconnect", [commands.Disconnect(scene, detached),
                                                   commands.Connect(scene, *wanted)])
    elif port is None and detached is not None:
        self._do(commands.Disconnect, scene, detached)@}

A gesture ends when its button is let go, when Esc is pressed, or when the
scene it works on goes away.  Ending a connection's drag takes the rubber
curve away and shows the picked-up connection again, if the graph still
holds it.

@d End the gestures
@{def _end_connection_drag(self):
    drag, self._connection_drag = self._connection_drag, None
    if drag is not None:
        if drag.target is not None:
            drag.target.set_state(None)
        self.scene().removeItem(drag.rubber)
        if drag.detached in self._edges:
            self._edges[drag.detached].show()

def _cancel_gestures(self):
    self._end_connection_drag()
    self._node_drag = self._pan = None@}

\section{The keys}

The view answers the keys that users of node editors bring along: Tab
opens the search for a node to add; Del and Backspace delete the selection;
Ctrl+D duplicates it; F frames it and Home the whole graph; Esc ends a drag.  Copy, cut, paste and
select all are Qt's standard keys, so that they are Ctrl+C and Cmd+C where
each is the rule.  Two details of Qt need care.  Qt uses Tab to move the
focus to the next widget before any widget sees the key, so the view takes
Tab in \texttt{event}, ahead of that.  And the window's Edit menu has
actions with the same keys; while the view has the focus it claims them
(section~\ref{sec:claimed-keys}), so that the keys work on the
nodes, and the menu's actions call the same methods when used from the
menu.

@d Take the keys of the graph view
@{def event(self, event):
    if (event.type() == QtCore.QEvent.Type.KeyPress and event.key() == Qt.Key.Key_Tab
            and not event.modifiers() & (Qt.KeyboardModifier.ControlModifier
                                         | Qt.KeyboardModifier.AltModifier)):
        self.open_search()
        return True
    return super().event(event)

def _key_action(self, event):
    standard = QtGui.QKeySequence.StandardKey
    for key, action in ((standard.Copy, self.copy), (standard.Cut, self.cut),
                        (standard.Paste, self.paste),
                        (standard.SelectAll, self.select_all)):
        if event.matches(key):
            return action
    held = event.modifiers() & ~Qt.KeyboardModifier.KeypadModifier
    if event.key() in (Qt.Key.Key_Delete, Qt.Key.Key_Backspace) and not held:
        return self.delete_selection
    if event.key() == Qt.Key.Key_D and held == Qt.KeyboardModifier.ControlModifier:
        return self.duplicate
    if event.key() == Qt.Key.Key_F and not held:
        return self.frame_selection
    if event.key() == Qt.Key.Key_Home and not held:
        return self.frame_all
    if event.key() == Qt.Key.Key_Escape and (self._connection_drag or self._node_drag):
        return self._cancel_gestures
    return None@}

\section{Adding a node}
\label{sec:adding}

Tab, or a right click, opens a small popup at the cursor: a search field
above the node library, grouped by category.  Typing filters the list at
once; Enter adds the node that is highlighted, which is the first match
unless the arrow keys chose another; a click adds the node clicked; Esc, or a
click elsewhere, closes the popup.  This is TiXL's Tab and Blender's Shift+A
search: a user who knows the name of a node never needs the mouse.  The new
node is placed so that the cursor holds the middle of its header, as if it
had just been picked up there, and it becomes the selection, so that the
parameter view shows it at once.  The graph may refuse the node (a second
output node); the status bar then says why.

@d Add the node chosen in the search at the cursor
@{def open_search(self, view_point=None):
    """Open the "add node" popup at view_point (default: the mouse cursor)."""
    if view_point is None:
        view_point = self.viewport().mapFromGlobal(QtGui.QCursor.pos())
        if not self.viewport().rect().contains(view_point):
            view_point = self._mouse or self.viewport().rect().center()
    self._add_at = self.mapToScene(view_point)
    self.search.popup(self.viewport().mapToGlobal(view_point))

def _add_chosen(self, type_id):
    position = (self._add_at.x() - NODE_WIDTH / 2, self._add_at.y() - HEADER_HEIGHT / 2)
    command = self._do(commands.AddNode, self._model_scene, self._library[type_id],
                       position)
    if command is not None:
        self._select([command.node_id])@| open_search @}

The popup is a widget of its own, in the module \texttt{node\_search}.  It
is a Qt popup window: it takes the keyboard while it is open and closes when
the user clicks elsewhere.  It knows nothing of documents; it emits
\texttt{chosen} with the id of the node type the user picked.

@o qde/editor/node_search.py
@{# Tangled from chapters/graph-view.w: edit the chapter, not this file.
"""The "add node" popup: the node library by category, searched by typing."""

@<Import for the node search module@>

CATEGORY_ORDER = ("primitive", "operation", "transform", "replication", "material",
                  "scene", "post")
TYPE_ROLE = Qt.ItemDataRole.UserRole
MOST_ROWS = 16

@<Give the search the dark look of the graph view@>


class NodeSearch(QtWidgets.QFrame):
    """A popup with a search field over the node library; emits chosen(type_id)."""

    chosen = Signal(str)

    @<Make the search popup@>

    @<List the library by category@>

    @<Filter the list as the user types@>

    @<Steer the list from the search field@>

    @<Pop the search up at the cursor@>@| NodeSearch @}

The list is a tree one level deep: a heading for each category, which cannot
be chosen, and below it the category's node types by name.  The keyboard
stays in the search field all the time; the list takes no focus, and the
field passes the arrow keys, Enter and Esc on to it.

@d Make the search popup
@{def __init__(self, library, parent=None):
    super().__init__(parent, Qt.WindowType.Popup)
    self.setObjectName("nodeSearch")
    self.setStyleSheet(SEARCH_STYLE)
    self.field = QtWidgets.QLineEdit(self)
    self.field.setPlaceholderText("Search nodes\u2026")
    self.field.setClearButtonEnabled(True)
    self.list = QtWidgets.QTreeWidget(self)
    self.list.setHeaderHidden(True)
    self.list.setRootIsDecorated(False)
    self.list.setIndentation(10)
    self.list.setFocusPolicy(Qt.FocusPolicy.NoFocus)
    layout = QtWidgets.QVBoxLayout(self)
    layout.setContentsMargins(4, 4, 4, 4)
    layout.setSpacing(4)
    layout.addWidget(self.field)
    layout.addWidget(self.list)
    self.setFixedWidth(230)
    self._fill(library)
    self.field.textChanged.connect(self._filter)
    self.field.installEventFilter(self)
    self.list.itemActivated.connect(self._choose)
    self.list.itemClicked.connect(self._choose)@}

The popup opens over the graph, so it takes the graph's dark colours and the
blue of a selection, whatever style the rest of the application has.

@d Give the search the dark look of the graph view
@{SEARCH_STYLE = """
QFrame#nodeSearch { background: #2b2d30; border: 1px solid #111213; }
QLineEdit { background: #1e1f21; color: #e8e8e8; border: 1px solid #44484e;
            border-radius: 3px; padding: 3px 5px; selection-background-color: #3d6fa8; }
QTreeWidget { background: #2b2d30; color: #e0e0e0; border: none; outline: 0; }
QTreeWidget::item { padding: 2px 0px; }
QTreeWidget::item:selected, QTreeWidget::branch:selected { background: #3d6fa8;
                                                         color: #ffffff; }
"""@}

The categories come in the order in which a scene is built, from shapes
through what combines and moves them to the scene's camera and lights; a
category that a user folder brings and this order does not know comes
after them, by name.

@d List the library by category
@{def _fill(self, library):
    groups = {}
    for definition in library:
        groups.setdefault(definition.category, []).append(definition)
    known = len(CATEGORY_ORDER)
    order = sorted(groups, key=lambda category: (
        CATEGORY_ORDER.index(category) if category in CATEGORY_ORDER else known,
        category))
    heading_font = QtGui.QFont(self.font())
    heading_font.setBold(True)
    for category in order:
        heading = QtWidgets.QTreeWidgetItem(self.list, [category.capitalize()])
        heading.setFlags(Qt.ItemFlag.ItemIsEnabled)
        heading.setFont(0, heading_font)
        heading.setForeground(0, QtGui.QBrush(QtGui.QColor("#9aa0a6")))
        for definition in sorted(groups[category], key=lambda d: d.name.lower()):
            item = QtWidgets.QTreeWidgetItem(heading, [definition.name])
            item.setData(0, TYPE_ROLE, definition.id)
            item.setToolTip(0, definition.description)
        heading.setExpanded(True)
    self._filter("")@}

A node type matches when every word typed occurs in its name, its id or its
category, ignoring case: ``sph'' finds the sphere, ``smooth un'' the smooth
union, ``light'' both lights, ``repl'' all the replications.  A heading
whose types are all hidden is hidden too, and the first match is
highlighted, ready for Enter.  The popup grows and shrinks with the list, up to
sixteen rows, so that a search with two matches is a small box near the
cursor.

@d Filter the list as the user types
@{def matches(self):
    """The type ids that the search shows, in the order of the list."""
    return [item.data(0, TYPE_ROLE) for item in self._shown_items()]

def _shown_items(self):
    shown = []
    for index in range(self.list.topLevelItemCount()):
        heading = self.list.topLevelItem(index)
        shown += [heading.child(i) for i in range(heading.childCount())
                  if not heading.child(i).isHidden()]
    return shown

def _filter(self, text):
    words = text.lower().split()
    for index in range(self.list.topLevelItemCount()):
        heading = self.list.topLevelItem(index)
        for i in range(heading.childCount()):
            item = heading.child(i)
            said = f"{item.text(0)} {item.data(0, TYPE_ROLE)} {heading.text(0)}".lower()
            item.setHidden(not all(word in said for word in words))
        heading.setHidden(all(heading.child(i).isHidden()
                              for i in range(heading.childCount())))
    shown = self._shown_items()
    self.list.setCurrentItem(shown[0] if shown else None)
    self._fit(len(shown) + sum(not self.list.topLevelItem(i).isHidden()
                               for i in range(self.list.topLevelItemCount())))

def _fit(self, rows):
    row = max(self.list.sizeHintForRow(0), 16)
    self.list.setFixedHeight(min(MOST_ROWS, max(rows, 1)) * row + 6)
    self.adjustSize()@}

@d Steer the list from the search field
@{def eventFilter(self, watched, event):
    if watched is self.field and event.type() == QtCore.QEvent.Type.KeyPress:
        key = event.key()
        if key in (Qt.Key.Key_Down, Qt.Key.Key_Up):
            self._step(1 if key == Qt.Key.Key_Down else -1)
            return True
        if key in (Qt.Key.Key_Return, Qt.Key.Key_Enter):
            self._choose(self.list.currentItem())
            return True
        if key == Qt.Key.Key_Escape:
            self.close()
            return True
    return super().eventFilter(watched, event)

def _step(self, step):
    shown = self._shown_items()
    if shown:
        current = self.list.currentItem()
        index = shown.index(current) if current in shown else -1
        self.list.setCurrentItem(shown[max(0, min(len(shown) - 1, index + step))])

def _choose(self, item):
    if item is not None and item.data(0, TYPE_ROLE) is not None:
        self.close()
        self.chosen.emit(item.data(0, TYPE_ROLE))@}

The popup opens with an empty search, its corner at the cursor, moved in
where it would run over the edge of the screen.

@d Pop the search up at the cursor
@{def popup(self, global_point):
    """Show the popup at global_point with an empty search, the field focused."""
    self.field.clear()
    self._filter("")
    self.list.scrollToTop()
    place = QtCore.QRect(global_point, self.size())
    screen = QtWidgets.QApplication.screenAt(global_point)
    if screen is not None:
        area = screen.availableGeometry()
        place.moveRight(min(place.right(), area.right()))
        place.moveBottom(min(place.bottom(), area.bottom()))
    self.move(place.topLeft())
    self.show()
    self.activateWindow()
    self.field.setFocus(Qt.FocusReason.PopupFocusReason)@}

\section{Deleting, duplicating, copying and pasting}

Every one of these is one command, and so one undo step, however many nodes
it touches.  Deleting removes the selected nodes with all their connections
(\texttt{RemoveNodes}); undoing it puts the nodes back with the connections
they had, into and out of the rest of the graph.  Duplicating is copying and
pasting at once, without the clipboard: \texttt{copy\_nodes}
(section~\ref{sec:clipboard}) writes the selected nodes and the connections
among them as text, and
\texttt{PasteNodes} makes new nodes from the text, with new ids, a little
below and to the right of the originals.  The copies become the selection,
so that a drag right after Ctrl+D moves them, not the originals.

@d Delete and duplicate the selection
@{def delete_selection(self):
    """Remove the selected nodes with their connections, as one command."""
    ids = self._selected_ids()
    if ids:
        self._do(commands.RemoveNodes, self._model_scene, ids)

def duplicate(self):
    """Copy the selection and its inner connections beside it; select the copy."""
    ids = self._selected_ids()
    if ids:
        self._paste_text(copy_nodes(self._model_scene, ids))

def _paste_text(self, text):
    command = self._do(commands.PasteNodes, self._model_scene, text, self._library)
    if command is not None and command.node_ids:
        self._select(command.node_ids)
        self.ensureVisible(self._nodes[command.node_ids[-1]], 40, 40)@| delete_selection @}

Copy puts the same text on the system clipboard, twice: under QDE's own
MIME type, which a paste prefers, and as plain text, which a user can paste
into a message or a file and back.  The clipboard is the system's, so a
paste works in another scene, in another document, and in another QDE.  A
paste reads the clipboard's QDE nodes, or its text; text that is not QDE
nodes is refused by \texttt{PasteNodes}, and the status bar says why.  The
output node is never copied (\texttt{copy\_nodes} leaves it out): a scene
has only one.

@d Copy and paste nodes through the clipboard
@{def copy(self):
    """Put the selected nodes and their inner connections on the system clipboard."""
    ids = self._selected_ids()
    if ids:
        text = copy_nodes(self._model_scene, ids)
        data = QtCore.QMimeData()
        data.setData(NODES_MIME_TYPE, QtCore.QByteArray(text.encode("utf-8")))
        data.setText(text)
        QtWidgets.QApplication.clipboard().setMimeData(data)
        self._say(f"copied {len(ids)} node{'s' if len(ids) != 1 else ''}")

def cut(self):
    """Copy the selection to the clipboard and delete it."""
    self.copy()
    self.delete_selection()

def paste(self):
    """Paste the nodes on the system clipboard into this scene and select them."""
    data = QtWidgets.QApplication.clipboard().mimeData()
    if data is not None and data.hasFormat(NODES_MIME_TYPE):
        self._paste_text(bytes(data.data(NODES_MIME_TYPE)).decode("utf-8"))
    elif data is not None and data.hasText():
        self._paste_text(data.text())@}

\section{Compile errors}
\label{sec:compile-errors}

When the shader part of a node fails to compile, the render view keeps its
last good image and reports the failing node; the window passes the report
to \texttt{mark\_error}, and the node turns red with the message on it
(section~\ref{sec:node-items}).  A successful compile
calls \texttt{clear\_errors}.  The marks belong to the scene shown: going to
another scene drops them, and its compile will report its own.

@d Mark the nodes whose shader parts fail
@{def mark_error(self, node_id, message):
    """Mark a node of the current scene as failing, with message shown on it."""
    self._errors[node_id] = message
    if node_id in self._nodes:
        self._nodes[node_id].set_error(message)

def clear_errors(self):
    """Take every error mark away."""
    for node_id in self._errors:
        if node_id in self._nodes:
            self._nodes[node_id].set_error(None)
    self._errors.clear()@| mark_error clear_errors @}

\section{The tests of the node graph view}
\label{sec:graph-view-tests}

The tests below drive the view as a user does, with key presses and mouse presses, moves and releases on its
viewport, under Xvfb; they look at the graph and the history to see what
happened, and after every edit, undo and redo compare the items with the
graph: one node item per node at the node's position, one edge item per
connection.  They check:
\begin{itemize}
\item that the items show the demo's graph, with ports and not parameters,
  no output on the output node, and follow a change of scene;
\item Tab, typing ``sphere'' and Enter add a sphere under the cursor, select
  it, and undo and redo take it away and back; the popup lists the library by
  category, filters as one types, takes Down and Esc; a right click opens it;
\item a drag from an output to an input connects, and so does one from an
  input to an output; a drag that the graph refuses (a type mismatch, a
  cycle, an occupied input) shows the port and the rubber curve as refused,
  emits the graph's reason on \texttt{status\_message}, and leaves the graph
  and the history as they were; an output dragged to an output is refused;
  Esc during a drag ends it without a change;
\item a connection dragged off its input is broken, and undo brings it back;
  dragged to another input, it moves there in one undo step;
\item a drag of two selected nodes moves both by the same amount as one undo
  step, and undo puts them back; clicks and Ctrl+clicks select, and the
  document's selection shows on the items, and the curves of the selected
  nodes light up; a rubber band selects what it touches; Ctrl+A selects
  all, F frames the selection and Home the whole graph;
\item the wheel zooms around the cursor and stops at the limits; the middle
  button pans without moving any node; a new view shows the whole graph, and
  goes on doing so as it is resized, until the user zooms;
\item Del and Backspace delete the selection and undo restores its
  connections; Ctrl+D duplicates two connected nodes with their connection;
  Ctrl+C, a change of scene and Ctrl+V paste them with their connection into
  the other scene; Ctrl+X puts a node on the clipboard and deletes it, and
  Ctrl+V brings it back; pasting text that is not nodes says why;
\item undoing a sequence of such edits one by one, and redoing it, keeps the
  items in step with the graph at every step and ends where it began;
\item a node marked as failing is drawn with red pixels and its message, and
  is clean again after \texttt{clear\_errors}; the mark survives deleting the
  node and undoing that.
\end{itemize}
The tests can fail: with the refusal left out of the drag, the three refused
drags fail, and with a fresh gesture token for every step of a move, the
test of the move's single undo step fails.  Qt~5's \texttt{QTest.mouseMove}
moves the cursor, but the move it causes carries no buttons, which would end
Qt's rubber band; so a move with a button held is sent as Qt's own mouse
event with the buttons, through the same event delivery as a real one.

@o tests/test_graph_view.py
@{# Tangled from chapters/graph-view.w: edit the chapter, not this file.
"""The node graph view, driven like a user drives it: real key presses, clicks and
drags."""

@<Import for the tests of the graph view@>

DEMO = Path(qde.__file__).resolve().parent / "projects" / "demo.json"
LEFT, MIDDLE, RIGHT = (Qt.MouseButton.LeftButton, Qt.MouseButton.MiddleButton,
                       Qt.MouseButton.RightButton)
NO_KEYS = Qt.KeyboardModifier.NoModifier


@<Open the demo project in a graph view on the screen@>


@<Add nodes, frame them and compare the items with the graph@>


@<Test that the items show the graph of the current scene@>


@<Test that Tab or a right click opens the search and Enter adds the node@>


@<Test that the search groups, filters and closes without a change@>


@<Test that a drag between an output and an input connects them@>


@<Test that a refused drag changes nothing and says why@>


@<Test that a drag onto an output or one ended by Esc changes nothing@>


@<Test that an edge dragged off disconnects and onto an input reconnects@>


@<Test that dragged nodes move in one undo step and clicks select@>


@<Test that a selection lights its edges and that F and Home frame it@>


@<Test that the wheel zooms around the cursor within the limits@>


@<Test that a new view fits the graph and the middle button pans@>


@<Test that Del deletes and Ctrl+D duplicates, and that undo restores@>


@<Test that copy, cut and paste carry nodes with their inner connections@>


@<Test that a bad paste says why and undo and redo keep the items in step@>


@<Test that a failing node is marked red until its errors are cleared@>@}

Each test opens the demo project afresh and shows its graph in a view of
$1200\times800$ pixels with the keyboard focus, as the editor does.

@d Open the demo project in a graph view on the screen
@{@@pytest.fixture
def document():
    return Document.open(DEMO)


@@pytest.fixture
def view(qtbot, document):
    made = GraphView(document)
    qtbot.addWidget(made)
    made.resize(1200, 800)
    made.show()
    qtbot.waitExposed(made)
    made.setFocus()
    yield made
    made.detach()@}

The helpers work on the model's side, through commands and the
document's selection, so that what they set up is not what is tested.
The check that follows every edit compares the items with the graph:
one node item per node at the node's position, one edge item per
connection, and nothing else.

@d Add nodes, frame them and compare the items with the graph
@{def add(document, type_id, position):
    """Add a node through a command (not through the view) and return its id."""
    definition = document.project.library[type_id]
    return document.do(commands.AddNode(document.scene, definition, position)).node_id


def graph(view):
    return view.document.scene.graph


def assert_items_match(view):
    """The view shows exactly the nodes and connections of the current scene's
    graph."""
    nodes = {node.id for node in graph(view).nodes}
    assert set(view.node_items()) == nodes
    assert set(view.edge_items()) == set(graph(view).connections)
    items = view.scene().items()
    assert sum(isinstance(item, NodeItem) for item in items) == len(nodes)
    for node in graph(view).nodes:
        assert view.node_item(node.id).pos() == QtCore.QPointF(*node.position)


def snapshot(view):
    """What the graph holds, as plain values."""
    return ([(n.id, n.definition.id, n.position) for n in graph(view).nodes],
            graph(view).connections)


def frame_on(view, *node_ids):
    view.document.select_nodes(node_ids)
    view.frame_selection()@}

The items show the demo's graph with ports for the shapes and none for
the parameters, which the parameter panel edits; each port type has its
own colour; and another scene's graph replaces the first when the user
selects it.

@d Test that the items show the graph of the current scene
@{def test_items_show_the_graph_with_ports_only(view, document):
    assert_items_match(view)
    translate = view.node_item("dome_place")
    assert set(translate.inputs) == {"shape"}, "parameters are not ports"
    assert translate.output is not None and translate.output.type == "sdf"
    out = view.node_item("out")
    assert out.output is None
    assert [port.type for port in out.inputs.values()] == ["sdf", "camera",
                                                           "light", "post"]
    assert len(set(PORT_COLOURS.values())) == len(PORT_COLOURS)


def test_scene_change_shows_the_other_graph(view, document):
    other = [scene for scene in document.project.scenes
             if scene.name == "Operations"][0]
    document.select_scene(other)
    assert_items_match(view)
    add(document, "sphere", (0.0, 1200.0))
    assert_items_match(view)@}

Tab, the word ``sphere'' and Enter add a sphere under the cursor and
select it, and undo and redo take it away and back; a right click opens
the same search, and Down picks the second match.

@d Test that Tab or a right click opens the search and Enter adds the node
@{def test_tab_sphere_enter_adds_a_sphere_at_the_cursor(view, document, qtbot):
    spot = empty_spot(view)
    qtest().mouseMove(view.viewport(), spot)
    before = {node.id for node in graph(view).nodes}
    qtbot.keyClick(view, Qt.Key.Key_Tab)
    assert view.search.isVisible()
    qtbot.keyClicks(view.search.field, "sphere")
    assert view.search.matches() == ["sphere"]
    qtbot.keyClick(view.search.field, Qt.Key.Key_Return)
    assert not view.search.isVisible()
    (new,) = {node.id for node in graph(view).nodes} - before
    assert graph(view).node(new).definition.id == "sphere"
    assert view.node_item(new).sceneBoundingRect().contains(view.mapToScene(spot))
    assert document.selection == {new}
    document.undo()
    assert_items_match(view)
    document.redo()
    assert_items_match(view)


def test_right_click_opens_the_search_and_down_picks_the_second(view, document,
                                                                qtbot):
    spot = empty_spot(view)
    qtest().mouseClick(view.viewport(), RIGHT, NO_KEYS, spot)
    assert view.search.isVisible()
    qtbot.keyClicks(view.search.field, "box")
    first, second = view.search.matches()[:2]
    qtbot.keyClick(view.search.field, Qt.Key.Key_Down)
    qtbot.keyClick(view.search.field, Qt.Key.Key_Enter)
    assert graph(view).nodes[-1].definition.id == second != first@}

The search lists the whole library by category, filters as the user
types, and closes with Esc without a trace in the history.

@d Test that the search groups, filters and closes without a change
@{def test_the_search_groups_filters_and_closes(view, document, qtbot):
    view.open_search(empty_spot(view))
    headings = [view.search.list.topLevelItem(i).text(0)
                for i in range(view.search.list.topLevelItemCount())]
    assert headings[:2] == ["Primitive", "Operation"]
    assert len(view.search.matches()) == len(document.project.library)
    qtbot.keyClicks(view.search.field, "repet")
    assert set(view.search.matches()) == {"infinite_repetition", "limited_repetition",
                                          "polar_repetition"}
    qtbot.keyClick(view.search.field, Qt.Key.Key_Down)
    qtbot.keyClick(view.search.field, Qt.Key.Key_Escape)
    assert not view.search.isVisible()
    assert document.history.undo_text == ""@}

A drag from an output to an input connects the two, and so does one in
the other direction; undo takes the connection away.  The pair of new
nodes far from the demo's own keeps the drags clear of other ports.

@d Test that a drag between an output and an input connects them
@{@@pytest.fixture
def free_pair(view, document):
    """A new sphere and a new translation far from the demo's nodes, in view."""
    sphere = add(document, "sphere", (2000.0, 0.0))
    move = add(document, "translate", (2250.0, 40.0))
    frame_on(view, sphere, move)
    return sphere, move


def test_dragging_an_output_onto_an_input_connects(view, document, free_pair):
    sphere, move = free_pair
    drag(view, port_point(view, sphere), port_point(view, move, "shape"))
    assert graph(view).connections_into(move, "shape")[0].source == sphere
    assert_items_match(view)
    document.undo()
    assert not graph(view).connections_into(move, "shape")
    assert_items_match(view)


def test_dragging_an_input_onto_an_output_connects(view, document, free_pair):
    sphere, move = free_pair
    drag(view, port_point(view, move, "shape"), port_point(view, sphere))
    assert graph(view).connections_into(move, "shape")[0].source == sphere
    assert_items_match(view)@}

A drag that the graph refuses, for a type mismatch, a cycle or an input
that is taken, shows the port and the rubber curve in the error colour
while the mouse is still down, says the graph's reason on
\texttt{status\_message}, and leaves the graph and the history as they
were.  The reason comes from \texttt{refusal}, the same method that
\texttt{connect} asks, so that the view cannot promise what the graph
refuses.

@d Test that a refused drag changes nothing and says why
@{def _refused_case(view, document, case):
    sphere = add(document, "sphere", (2000.0, 0.0))
    move = add(document, "translate", (2250.0, 40.0))
    other = add(document, "translate", (2500.0, 40.0))
    camera = add(document, "camera", (2000.0, 150.0))
    document.do(commands.Connect(document.scene, move, other, "shape"))
    frame_on(view, sphere, move, other, camera)
    if case == "type":
        return camera, move
    if case == "cycle":
        return other, move
    return sphere, other                 # occupied: other.shape is fed by move


@@pytest.mark.parametrize("case", ["type", "cycle", "occupied"])
def test_a_refused_drag_changes_nothing_and_says_why(view, document, qtbot, case):
    source, target = _refused_case(view, document, case)
    reason = graph(view).refusal(source, target, "shape")
    assert reason
    messages = []
    view.status_message.connect(messages.append)
    connections, undo_text = graph(view).connections, document.history.undo_text
    seen = {}

    def look():
        port = view.node_item(target).inputs["shape"]
        seen["port"] = port.state
        seen["rubber"] = view._connection_drag.rubber.pen().color().name()

    drag(view, port_point(view, source), port_point(view, target, "shape"),
         before_release=look)
    assert seen == {"port": "refused", "rubber": QtGui.QColor(ERROR_COLOUR).name()}
    assert reason in messages
    assert graph(view).connections == connections
    assert document.history.undo_text == undo_text
    assert_items_match(view)
    assert view.node_item(target).inputs["shape"].state is None@}

An output dropped on an output is refused too, and Esc during a drag
ends it with no change.

@d Test that a drag onto an output or one ended by Esc changes nothing
@{def test_dragging_an_output_onto_an_output_is_refused(view, document, free_pair):
    sphere, move = free_pair
    messages = []
    view.status_message.connect(messages.append)
    drag(view, port_point(view, sphere), port_point(view, move))
    assert not graph(view).connections_into(move)
    assert any("output" in message for message in messages)


def test_esc_ends_a_connection_drag_without_a_change(view, document, qtbot,
                                                     free_pair):
    sphere, move = free_pair
    undo_text = document.history.undo_text
    target = port_point(view, move, "shape")
    drag(view, port_point(view, sphere), target,
         before_release=lambda: qtbot.keyClick(view, Qt.Key.Key_Escape))
    assert not graph(view).connections_into(move)
    assert document.history.undo_text == undo_text
    assert view.node_item(move).inputs["shape"].state is None
    assert_items_match(view)@}

A connection dragged off its input is broken, and undo brings it back;
dragged to another input, it moves there in one undo step.

@d Test that an edge dragged off disconnects and onto an input reconnects
@{def test_dragging_an_edge_off_its_input_disconnects(view, document):
    frame_on(view, "dome", "dome_place")
    (connection,) = graph(view).connections_into("dome_place", "shape")
    start = port_point(view, "dome_place", "shape")
    drag(view, start, start + QtCore.QPoint(0, 300))
    assert not graph(view).connections_into("dome_place", "shape")
    assert connection not in view.edge_items()
    document.undo()
    assert graph(view).connections_into("dome_place", "shape") == (connection,)
    assert view.edge_item(connection).isVisible()
    assert_items_match(view)


def test_dragging_an_edge_to_another_input_reconnects_in_one_step(view, document):
    move = add(document, "translate", (180.0, 40.0))
    frame_on(view, "dome", "dome_place", move)
    undo_text = document.history.undo_text
    drag(view, port_point(view, "dome_place", "shape"),
         port_point(view, move, "shape"))
    assert not graph(view).connections_into("dome_place", "shape")
    assert graph(view).connections_into(move, "shape")[0].source == "dome"
    document.undo()
    assert graph(view).connections_into("dome_place", "shape")[0].source == "dome"
    assert not graph(view).connections_into(move, "shape")
    assert_items_match(view)
    assert document.history.undo_text == undo_text, "the reconnection was one step"@}

A drag of two selected nodes moves both by the same amount, leaves the
others where they were, and is one undo step however many moves the
mouse made.  Clicks and Ctrl+clicks select, and a selection made
elsewhere shows on the items.

@d Test that dragged nodes move in one undo step and clicks select
@{def test_dragging_selected_nodes_moves_them_in_one_undo_step(view, document):
    frame_on(view, "dome", "plinth")
    document.select_nodes(["dome", "plinth"])
    before = {i: graph(view).node(i).position for i in ("dome", "plinth", "ring")}
    undo_before = document.history.undo_text
    start = title_point(view, "dome")
    drag(view, start, start + QtCore.QPoint(80, 40), steps=8)
    after = {i: graph(view).node(i).position for i in before}
    shift = (after["dome"][0] - before["dome"][0],
             after["dome"][1] - before["dome"][1])
    assert shift[0] > 10 and shift[1] > 5
    assert after["plinth"] == (before["plinth"][0] + shift[0],
                               before["plinth"][1] + shift[1])
    assert after["ring"] == before["ring"]
    assert_items_match(view)
    document.undo()
    assert {i: graph(view).node(i).position for i in before} == before
    assert document.history.undo_text == undo_before
    assert_items_match(view)


def test_clicking_selects_and_the_document_selection_shows(view, document):
    qtest().mouseClick(view.viewport(), LEFT, NO_KEYS, title_point(view, "ring"))
    assert document.selection == {"ring"}
    qtest().mouseClick(view.viewport(), LEFT, Qt.KeyboardModifier.ControlModifier,
                       title_point(view, "dome"))
    assert document.selection == {"ring", "dome"}
    document.select_nodes(["plinth"])
    assert [i for i, item in view.node_items().items()
            if item.isSelected()] == ["plinth"]@}

The curves of the selected nodes are drawn wider, a rubber band selects
the nodes it touches, Ctrl+A selects all, F frames the selection and
Home the whole graph.

@d Test that a selection lights its edges and that F and Home frame it
@{def test_the_connections_of_selected_nodes_are_lit(view, document):
    document.select_nodes(["dome_place"])
    lit = {c for c, edge in view.edge_items().items() if edge.pen().widthF() > 2.5}
    assert lit == {c for c in graph(view).connections
                   if "dome_place" in (c.source, c.target)}


def test_a_rubber_band_selects_the_nodes_it_touches(view, document):
    frame_on(view, "dome", "plinth")
    document.select_nodes([])
    box = view.node_item("dome").sceneBoundingRect().united(
        view.node_item("dome_place").sceneBoundingRect())
    start = at(view, box.topLeft() - QtCore.QPointF(15.0, 15.0))
    end = at(view, box.bottomRight() - QtCore.QPointF(20.0, 20.0))
    drag(view, start, end)
    assert document.selection == {"dome", "dome_place"}


def test_select_all_and_frame(view, document, qtbot):
    qtbot.keyClick(view, Qt.Key.Key_A, Qt.KeyboardModifier.ControlModifier)
    assert document.selection == {node.id for node in graph(view).nodes}
    document.select_nodes(["ring"])
    qtbot.keyClick(view, Qt.Key.Key_F)
    centre = view.mapToScene(view.viewport().rect().center())
    around = view.node_item("ring").sceneBoundingRect().adjusted(-40, -40, 40, 40)
    assert around.contains(centre)
    qtbot.keyClick(view, Qt.Key.Key_Home)
    assert all_shown(view)@}

The wheel is sent as Qt's own wheel event, one notch being 120 eighths
of a degree.  It zooms around the cursor, so that the point under the
cursor stays under it, and stops at \texttt{MIN\_ZOOM} and
\texttt{MAX\_ZOOM}.

@d Test that the wheel zooms around the cursor within the limits
@{def wheel(view, point, steps):
    event = QtGui.QWheelEvent(QtCore.QPointF(point),
                              QtCore.QPointF(view.viewport().mapToGlobal(point)),
                              QtCore.QPoint(0, 0), QtCore.QPoint(0, 120 * steps),
                              Qt.MouseButton.NoButton, NO_KEYS,
                              Qt.ScrollPhase.NoScrollPhase, False)
    QtWidgets.QApplication.sendEvent(view.viewport(), event)


def test_the_wheel_zooms_around_the_cursor_within_limits(view):
    point = QtCore.QPoint(300, 200)
    under = view.mapToScene(point)
    zoom = view.transform().m11()
    wheel(view, point, 2)
    assert view.transform().m11() > zoom
    assert QtCore.QLineF(view.mapToScene(point),
                         under).length() < 2.0 / view.transform().m11()
    for _ in range(40):
        wheel(view, point, 3)
    assert view.transform().m11() == pytest.approx(MAX_ZOOM)
    for _ in range(80):
        wheel(view, point, -3)
    assert view.transform().m11() == pytest.approx(MIN_ZOOM)@}

A new view shows the whole graph and goes on doing so as it is resized,
until the user zooms; the middle button pans by the distance the mouse
moved and moves no node.

@d Test that a new view fits the graph and the middle button pans
@{def all_shown(view):
    shown = view.mapToScene(view.viewport().rect()).boundingRect()
    return all(shown.contains(item.sceneBoundingRect())
               for item in view.node_items().values())


def test_a_new_view_fits_the_graph_until_the_user_zooms(view, qtbot):
    assert all_shown(view)
    view.resize(500, 300)
    qtbot.wait(20)
    assert all_shown(view)
    wheel(view, QtCore.QPoint(200, 150), 3)
    zoom = view.transform().m11()
    view.resize(900, 700)
    qtbot.wait(20)
    assert view.transform().m11() == zoom


def test_the_middle_button_pans(view, document):
    positions = {node.id: node.position for node in graph(view).nodes}
    before = view.mapToScene(QtCore.QPoint(400, 400))
    drag(view, QtCore.QPoint(400, 400), QtCore.QPoint(500, 450), button=MIDDLE)
    shift = view.mapToScene(QtCore.QPoint(400, 400)) - before
    zoom = view.transform().m11()
    assert shift.x() == pytest.approx(-100 / zoom, abs=2)
    assert shift.y() == pytest.approx(-50 / zoom, abs=2)
    assert {node.id: node.position for node in graph(view).nodes} == positions@}

Del and Backspace delete the selection, and undo brings back the nodes
with every connection they had; Ctrl+D duplicates two connected nodes
with the connection between them and selects the copies.

@d Test that Del deletes and Ctrl+D duplicates, and that undo restores
@{@@pytest.mark.parametrize("key", [Qt.Key.Key_Delete, Qt.Key.Key_Backspace])
def test_delete_removes_the_selection_and_undo_brings_back_its_connections(
        view, document, qtbot, key):
    touching = [c for c in graph(view).connections
                if "dome_place" in (c.source, c.target)]
    document.select_nodes(["dome_place", "ring"])
    qtbot.keyClick(view, key)
    assert "dome_place" not in view.node_items() and "ring" not in view.node_items()
    assert_items_match(view)
    document.undo()
    assert set(touching) <= set(graph(view).connections)
    assert_items_match(view)
    document.redo()
    assert_items_match(view)


def test_ctrl_d_duplicates_with_inner_connections(view, document, qtbot):
    nodes, connections = len(graph(view).nodes), len(graph(view).connections)
    document.select_nodes(["dome", "dome_place"])
    qtbot.keyClick(view, Qt.Key.Key_D, Qt.KeyboardModifier.ControlModifier)
    assert len(graph(view).nodes) == nodes + 2
    assert len(graph(view).connections) == connections + 1
    new = document.selection
    assert len(new) == 2 and not new & {"dome", "dome_place"}
    (inner,) = [c for c in graph(view).connections if c.target in new]
    assert inner.source in new
    assert_items_match(view)
    document.undo()
    assert len(graph(view).nodes) == nodes
    assert_items_match(view)@}

Ctrl+C puts the nodes on the clipboard both in QDE's own type and as
text; a change of scene and Ctrl+V paste them with their connection into
the other scene.  Ctrl+X deletes what it copies, and Ctrl+V brings it
back.

@d Test that copy, cut and paste carry nodes with their inner connections
@{def test_copy_switch_scene_paste_brings_nodes_and_inner_connections(view, document,
                                                                    qtbot):
    document.select_nodes(["dome", "dome_place"])
    qtbot.keyClick(view, Qt.Key.Key_C, Qt.KeyboardModifier.ControlModifier)
    data = QtWidgets.QApplication.clipboard().mimeData()
    assert data.hasFormat(NODES_MIME_TYPE) and data.hasText()
    other = [scene for scene in document.project.scenes
             if scene.name == "Replication"][0]
    document.select_scene(other)
    nodes, connections = len(other.graph.nodes), len(other.graph.connections)
    qtbot.keyClick(view, Qt.Key.Key_V, Qt.KeyboardModifier.ControlModifier)
    assert len(other.graph.nodes) == nodes + 2
    assert len(other.graph.connections) == connections + 1
    new = document.selection
    assert {other.graph.node(i).definition.id for i in new} == {"sphere", "translate"}
    assert_items_match(view)
    document.undo()
    assert len(other.graph.nodes) == nodes
    assert_items_match(view)


def test_cut_puts_the_nodes_on_the_clipboard_and_deletes_them(view, document, qtbot):
    document.select_nodes(["ring"])
    qtbot.keyClick(view, Qt.Key.Key_X, Qt.KeyboardModifier.ControlModifier)
    assert "ring" not in view.node_items()
    assert '"ring"' in QtWidgets.QApplication.clipboard().text()
    qtbot.keyClick(view, Qt.Key.Key_V, Qt.KeyboardModifier.ControlModifier)
    (pasted,) = document.selection
    assert graph(view).node(pasted).definition.id == "torus"
    assert_items_match(view)@}

Pasting text that is not nodes adds nothing and says why.  A sequence of
the edits above, undone one by one and redone, keeps the items in step
with the graph at every step and ends where it began.

@d Test that a bad paste says why and undo and redo keep the items in step
@{def test_pasting_text_that_is_not_nodes_says_why(view, document, qtbot):
    QtWidgets.QApplication.clipboard().setText("not nodes")
    messages = []
    view.status_message.connect(messages.append)
    nodes = len(graph(view).nodes)
    qtbot.keyClick(view, Qt.Key.Key_V, Qt.KeyboardModifier.ControlModifier)
    assert len(graph(view).nodes) == nodes
    assert messages and messages[-1]


def test_undo_and_redo_of_every_edit_keep_the_items_in_step(view, document, qtbot,
                                                            free_pair):
    sphere, move = free_pair
    drag(view, port_point(view, sphere), port_point(view, move, "shape"))
    start = title_point(view, move)
    drag(view, start, start + QtCore.QPoint(30, 30))
    document.select_nodes([sphere, move])
    qtbot.keyClick(view, Qt.Key.Key_D, Qt.KeyboardModifier.ControlModifier)
    qtbot.keyClick(view, Qt.Key.Key_Delete)
    last = snapshot(view)
    while document.undo() is not None:
        assert_items_match(view)
    assert snapshot(view) != last
    while document.redo() is not None:
        assert_items_match(view)
    assert snapshot(view) == last@}

A node that fails to compile is drawn with its message and in red, which
the test counts in a picture of the view, and is clean again after
\texttt{clear\_errors}; the mark survives deleting the node and undoing
that.

@d Test that a failing node is marked red until its errors are cleared
@{def red_pixels(view):
    image = view.grab().toImage()
    red = QtGui.QColor(ERROR_COLOUR)
    count = 0
    for y in range(0, image.height(), 2):
        for x in range(0, image.width(), 2):
            colour = QtGui.QColor(image.pixel(x, y))
            if abs(colour.red() - red.red()) + abs(colour.green() - red.green()) \
                    + abs(colour.blue() - red.blue()) < 60:
                count += 1
    return count


def test_a_failing_node_is_marked_red_with_its_message(view, document):
    frame_on(view, "ring_place")
    assert red_pixels(view) == 0
    view.mark_error("ring_place", "0:12(3): error: 'offset' undeclared")
    item = view.node_item("ring_place")
    assert item.error == "0:12(3): error: 'offset' undeclared"
    assert item.boundingRect().height() > item.box().height() + 20
    assert red_pixels(view) > 50
    view.clear_errors()
    assert item.error is None
    assert red_pixels(view) == 0


def test_an_error_mark_survives_undoing_the_removal_of_its_node(view, document,
                                                                qtbot):
    view.mark_error("ring_place", "broken")
    document.select_nodes(["ring_place"])
    qtbot.keyClick(view, Qt.Key.Key_Delete)
    document.undo()
    assert view.node_item("ring_place").error == "broken"@}
