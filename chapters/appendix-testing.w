\section{The tests against the truth}

The tests import the renderer first, so that PyOpenGL is set up for EGL
(Section~\ref{sec:headless}), and build their scenes from the built-in
library.

@d Imports of the tests against the truth
@{"""Tests against the truth (chapter "Tests against the truth"): distances, colours and
pixels derived by hand from the definitions, for every node, the terms of the shading
and the camera; each one holds for the numpy form and for the GLSL form on the GPU."""

import math

from qde.render import (Renderer, ShadingOptions, camera_frame,  # first: EGL
                        headless_context, render_reference, sample_map)
from qde.render.reference import primary_directions

import numpy as np
import pytest

from qde.compiler import compile_scene
from qde.model import NodeLibrary, SceneGraph

LIBRARY = NodeLibrary.load()@| LIBRARY @}
