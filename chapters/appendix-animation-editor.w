\section{The animation editor's modules}
\label{sec:animation-editor-boilerplate}

The imports of the modules of chapter~\ref{chap:animation-editor}.
The arithmetic of \texttt{qde.editor.timing} needs nothing but the
standard library; the widgets take Qt from its one door
(section~\ref{sec:qt-door}) and the commands from the application layer.

@d Import for the timing module
@{import collections
import dataclasses
import math

from qde.model import Tempo@}

@d Import for the time line dock
@{import dataclasses

from qde.app import animation
from qde.editor.following import SaysOnce, follow
from qde.editor.keys import ClaimedKeys
from qde.editor.qt import QAction, Qt, QtCore, QtGui, QtWidgets, Signal
from qde.editor.scene_tree import dragged_scene
from qde.editor.timing import (DRAG_THRESHOLD, EDGE_PIXELS, Axis, clip_part,
                               dragged_clip, film_time, frame_step, looped,
                               neighbour_time, ruler_ticks, selected_curves,
                               snap_to_frame, time_text)
from qde.model.timeline import Clip, TimelineError@}

@d Import for the key buttons module
@{import functools

from qde.app import animation
from qde.editor.following import follow
from qde.editor.parameters import ParameterView
from qde.editor.qt import Qt, QtCore, QtGui, QtWidgets
from qde.editor.timing import key_state, time_in_scene
from qde.model import GraphError
from qde.model.curves import CurveError
from qde.model.graph import ANIMATABLE_TYPES@}

@d Import for the key views module
@{import dataclasses
import functools
import json
import math

from qde.app import animation
from qde.editor.key_buttons import diamond_polygon
from qde.editor.following import SaysOnce, follow
from qde.editor.keys import ClaimedKeys
from qde.editor.qt import Qt, QtCore, QtGui, QtWidgets, Signal
from qde.editor.timeline import RULER_HEIGHT, draw_playhead, draw_ticks
from qde.editor.timing import (DRAG_THRESHOLD, Axis, film_time, ruler_ticks,
                               time_in_scene, selected_curves, selected_node,
                               snap_to_frame)
from qde.model import GraphError
from qde.model.curves import INTERPOLATIONS, Curve, CurveError, Key
from qde.model.graph import ANIMATABLE_TYPES@}

The picture's program opens the editor's window as the editor's command
line does (section~\ref{sec:editor-start}).

@d Import for the animation figure
@{import os
import sys
from pathlib import Path

import qde
# qde.render chooses PyOpenGL's platform before OpenGL is imported
import qde.render  # noqa: F401
from qde.app import animation
from qde.editor.display import VirtualDisplay
from qde.editor.qt import QtWidgets, use_gl33_core
from qde.editor.timing import node_curves
from qde.editor.window import MainWindow
from qde.storage.files import FileWriteError@}
