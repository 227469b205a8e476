\section{The panels' imports}

The scene tree, the parameter view and the parameter editors take Qt from
the one door of section~\ref{sec:qt-door} and the commands from the
application layer.

@d Import for the scene tree module
@{from qde.app import commands
from qde.editor.following import follow
from qde.editor.keys import ClaimedKeys
from qde.editor.qt import QAction, Qt, QtCore, QtGui, QtWidgets, Signal
from qde.model import SceneError@}

@d Import for the parameter view module
@{import functools
import html

from qde.app import commands
from qde.editor.following import follow
from qde.editor.parameter_editors import make_editor, parameter_label, parameter_tip
from qde.editor.qt import Qt, QtWidgets, Signal
from qde.model import GraphError@}

The colour editor takes the display's gamma from the renderer's shading
options, so that its swatch shows a colour as the rendered image does.

@d Import for the parameter editors module
@{import functools
import math
import re

from qde.editor.qt import Qt, QtCore, QtGui, QtWidgets, Signal
from qde.render.options import ShadingOptions@}

The tests of the panels (section~\ref{sec:panels-tests}) import the widgets
they drive and the model's types of a definition, for a node type of their
own.

@d Import for the tests of the panels
@{from pathlib import Path

import pytest

import qde
from qde.app import Document, commands
from qde.editor.parameter_editors import (PARAMETER_EDITORS, FileEditor, NumberEditor,
                                          SwitchEditor, VectorEditor,
                                          WholeNumberEditor, slider_span)
from qde.editor.parameters import ParameterView
from qde.editor.qt import QAction, Qt, QtCore, QtGui, QtWidgets
from qde.editor.scene_tree import SCENE_MIME_TYPE, SceneTree, free_scene_name
from qde.model import Input, NodeDefinition@}
