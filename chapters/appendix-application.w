\section{The application package}

The package \texttt{qde.app} gathers the names that the user interface
uses.

@o qde/app/__init__.py
@{# Tangled from chapters/appendix-application.w: edit the chapter, not this file.
"""The application layer: the open document, undoable commands, clipboard and
recovery.

No Qt and no OpenGL: everything here is tested without a window. The one exception,
qde.app.shadertoy (not imported here), reads the renderer's tracer and uniforms and so
imports qde.render, but it calls no GL function."""

from qde.app import commands
from qde.app.clipboard import NODES_MIME_TYPE, copy_nodes, read_nodes
from qde.app.document import Document
from qde.app.history import Command, History
from qde.app.recovery import Recovery

__all__ = ["Command", "Document", "History", "NODES_MIME_TYPE", "Recovery",
           "commands", "copy_nodes", "read_nodes"]@}

@d Import for the history module
@{from qde.foundation import Signal@}

@d Import for the commands module
@{from qde.app.animation import key_value
from qde.app.clipboard import read_nodes
from qde.app.history import Command
from qde.model import GraphError, SceneError@}

@d Import for the clipboard module
@{import json

from qde.model import GraphError, NodeGraph
from qde.model.project import graph_document, read_graph
from qde.storage.documents import Located@}

@d Import for the document module
@{import itertools
from pathlib import Path

from qde.app.history import History
from qde.foundation import Signal
from qde.model import Project, ProjectError, load_project, save_project@}

@d Import for the recovery module
@{import os
from pathlib import Path

from qde.app.document import Document
from qde.model import NodeLibrary, ProjectError
from qde.model.project import project_document, read_project
from qde.storage.documents import read_document, write_document@}
