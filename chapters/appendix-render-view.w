\section{The render view's modules}
\label{sec:render-view-boilerplate}

The imports of the three modules of Chapter~\ref{chap:render-view}.  The
widget imports \texttt{qde.render} before anything that imports OpenGL, so
that PyOpenGL is set up for EGL, which also reaches Qt's GLX context
(Section~\ref{sec:renderer}); Qt comes through its one door
(Section~\ref{sec:qt-door}).

@d Import for the progressive module
@{"""Progressive rendering of one view: a preview at once, then exact bands in a budget."""

import math
import time

import numpy as np
from OpenGL import GL

from qde.render.options import ShadingOptions, TracingOptions, View
from qde.render.target import FloatTarget@}

@d Import for the orbit module
@{"""The editor camera: orbit, pan and dolly of a Camera, as pure functions."""

import dataclasses
import math

import numpy as np@}

@d Import for the render view module
@{"""The render view: the current scene drawn progressively in a QOpenGLWidget."""

import dataclasses
import math

from qde.render import Renderer, ShaderError, ShadingOptions, TracingOptions, View
from qde.render.progressive import ProgressiveRenderer
from qde.render.renderer import frame_uniforms

from OpenGL import GL  # after qde.render, which chooses the platform

from qde.compiler import SceneCompiler
from qde.editor.orbit import dolly, orbit, pan, pixel_size
from qde.editor.qt import QOpenGLWidget, QtCore, Qt, Signal
from qde.foundation import Camera@}
