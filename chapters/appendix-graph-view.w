\section{The node graph view}

The node graph view of chapter~\ref{chap:graph-view} takes Qt from the one
door, \texttt{qde.editor.qt}, and the application layer's commands from
\texttt{qde.app}; it never imports the model to change it, only to name the
errors that a refused command raises.

@d Import for the node items module
@{from qde.editor.qt import QtCore, QtGui, QtWidgets, Qt@}

@d Import for the node search module
@{from qde.editor.qt import QtCore, QtGui, QtWidgets, Qt, Signal@}

@d Import for the graph view module
@{import math

from qde.app import NODES_MIME_TYPE, commands, copy_nodes
from qde.editor.node_items import (HEADER_HEIGHT, NODE_WIDTH, EdgeItem, NodeItem,
                                   PortItem)
from qde.editor.following import SaysOnce
from qde.editor.keys import ClaimedKeys
from qde.editor.node_search import NodeSearch
from qde.editor.qt import QtCore, QtGui, QtWidgets, Qt, Signal
from qde.model import GraphError, SceneError@}

Tests, and other panels that want to point at a node (a future ``show in
graph''), reach the items by node id and connection.

@d Let tests and other panels reach the items
@{def node_item(self, node_id):
    """The item that draws the node node_id."""
    return self._nodes[node_id]

def edge_item(self, connection):
    """The item that draws connection."""
    return self._edges[connection]

def node_items(self):
    """The node items by node id (a copy)."""
    return dict(self._nodes)

def edge_items(self):
    """The edge items by connection (a copy)."""
    return dict(self._edges)@| node_item edge_item node_items edge_items @}

The tests of the view (section~\ref{sec:graph-view-tests}) skip themselves
where PyQt is missing, before any module of the editor is imported; the
mouse of the user comes from the test harness.

@d Import for the tests of the graph view
@{from pathlib import Path

import pytest

pytest.importorskip("PyQt5")


import qde  # noqa: E402
from qde.app import NODES_MIME_TYPE, Document, commands  # noqa: E402
from qde.editor.graph_view import MAX_ZOOM, MIN_ZOOM, GraphView  # noqa: E402
from qde.editor.node_items import ERROR_COLOUR, PORT_COLOURS, NodeItem  # noqa: E402
from qde.editor.qt import QtCore, QtGui, QtWidgets, Qt  # noqa: E402
from harness import (at, drag, empty_spot, move_mouse, port_point,  # noqa: E402
                     qtest, title_point)@}
