\section{The editor package}

The package \texttt{qde.editor} is the user-interface layer.  Its modules
import Qt only through \texttt{qde.editor.qt} (section~\ref{sec:qt-door}).

@o qde/editor/__init__.py
@{# Tangled from chapters/appendix-editor.w: edit the chapter, not this file.
"""QDE's editor: the user-interface layer (Qt, through qde.editor.qt only)."""@}

@d Import for the main window module
@{import functools
import tempfile
import time
from pathlib import Path

import OpenGL
from OpenGL import GL

import qde
from qde.app import Document, Recovery, commands
from qde.app.shadertoy import shadertoy_shader
from qde.compiler import compile_scene
from qde.editor.graph_view import GraphView
from qde.editor.key_buttons import KeyedParameterView
from qde.editor.key_views import CurveView, DopeSheet
from qde.editor.qt import QT_BINDING, QActionGroup, Qt, QtCore, QtGui, QtWidgets
from qde.editor.render_view import RenderView
from qde.editor.scene_tree import SceneTree
from qde.editor.timeline import TimelinePanel
from qde.editor.timing import time_in_scene
from qde.model import GraphError, ProjectError
from qde.render import VIEW_KINDS, Renderer, ShaderError
from qde.storage.files import write_file@}

@d Import for the editor command
@{import argparse
import os
import sys
from pathlib import Path

# qde.render chooses PyOpenGL's platform before OpenGL is imported
import qde.render  # noqa: F401
from qde.app import Recovery
from qde.editor.display import VirtualDisplay
from qde.editor.qt import QtCore, QtWidgets, use_gl33_core
from qde.editor.window import MainWindow
from qde.storage.files import FileWriteError@}

@d Import for the display module
@{import os
import shutil
import subprocess@}

@d Import for the editor benchmark
@{import math
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy

import qde
# qde.render chooses PyOpenGL's platform before OpenGL is imported
import qde.render  # noqa: F401
from qde.app import commands
from qde.bench.machine import processor
from qde.editor.display import VirtualDisplay
from qde.editor.qt import QtCore, QtWidgets, use_gl33_core
from qde.editor.window import MainWindow
from qde.storage.files import write_csv, write_file@}
