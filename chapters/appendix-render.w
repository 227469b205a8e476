\section{The rendering package}
\label{sec:render-boilerplate}

The package \texttt{qde.render} re-exports its public names. Before any of
its modules imports OpenGL it chooses PyOpenGL's EGL platform, so that a
context can be opened without a window system
(Section~\ref{sec:headless}); a caller that has already chosen a platform
(for instance a Qt program on GLX) keeps its choice.  The names are
imported when they are first asked for (Python's module
\texttt{\_\_getattr\_\_}), not when the package is, so that the reference
renderer, its camera, options and frames can be imported, and tested,
where there is no OpenGL at all; a test checks that importing the reference
loads no OpenGL module.

@o qde/render/__init__.py
@{# Tangled from chapters/appendix-render.w: edit the chapter, not this file.
"""QDE's renderer: sphere tracing of compiled scenes in GLSL, headless through EGL."""

import importlib
import os

os.environ.setdefault("PYOPENGL_PLATFORM", "egl")

# Each public name and the module that defines it; imported on first use.
_MODULES = {
    "CameraFrame": "camera", "camera_frame": "camera",
    "ContextError": "context", "HeadlessContext": "context",
    "headless_context": "context", "Frame": "frame", "PostChain": "post",
    "apply_effects_reference": "post_reference", "VIEW_KINDS": "options",
    "ShadingOptions": "options", "TracingOptions": "options", "View": "options",
    "ShaderError": "program", "ShaderProgram": "program", "build_program": "program",
    "render_reference": "reference", "Renderer": "renderer",
    "build_tracer_program": "renderer", "with_constant_parameters": "renderer",
    "sample_map": "sampling", "FloatTarget": "target",
}
__all__ = sorted(_MODULES)


def __getattr__(name):
    if name not in _MODULES:
        raise AttributeError(f"module 'qde.render' has no attribute {name!r}")
    value = getattr(importlib.import_module(f"qde.render.{_MODULES[name]}"), name)
    globals()[name] = value
    return value@}


\subsection{Imports}

@d Import for the context module
@{"""Headless OpenGL contexts through EGL on Mesa's surfaceless platform."""

import ctypes

from OpenGL import EGL, platform@}

@d Import for the target module
@{"""Off-screen RGBA32F framebuffers that read back into numpy."""

import numpy as np
from OpenGL import GL@}

@d Import for the program module
@{"""Full-screen shader programs around a compiled map, with errors that name the node."""

import re

import numpy as np
from OpenGL import GL@}

@d Import for the sampling module
@{"""Evaluate a compiled scene's GLSL map at given points on the GPU."""

import numpy as np
from OpenGL import GL

from qde.render.context import headless_context
from qde.render.program import build_program
from qde.render.target import FloatTarget@}

@d Import for the options module
@{"""The options of a frame: how rays are traced, how hits are lit, what a pixel shows."""

import dataclasses@}

@d Import for the camera module
@{"""The camera frame shared by the GL renderer and the reference renderer."""

import dataclasses

import numpy as np@}

@d Import for the lighting module
@{"""Lights and materials in the terms of the tracer's shader."""

import numpy as np

from qde.foundation import Material@}

@d Import for the frame module
@{"""Rendered frames: colour and raw per-pixel data, and PNG output."""

import dataclasses
import io

import numpy as np
from PIL import Image

from qde.storage.files import write_file@}

@d Import for the renderer module
@{"""The sphere-tracing renderer: one full-screen pass around a compiled map."""

import collections
import dataclasses
import math
import re
from pathlib import Path

import numpy as np
from OpenGL import GL

from qde.render.camera import camera_frame
from qde.render.frame import Frame
from qde.render.lighting import (MAX_LIGHTS, MAX_MATERIALS, light_radiance, light_vector,
                                 material_table)
from qde.render.options import VIEW_KINDS, ShadingOptions, TracingOptions, View
from qde.render.post import PostChain
from qde.render.program import build_program
from qde.render.target import FloatTarget@}

@d Import for the reference renderer
@{"""The reference renderer: the sphere tracer in numpy float64, oracle of the GL one."""

import numpy as np

from qde.render.camera import camera_frame
from qde.render.frame import Frame
from qde.render.lighting import light_radiance, light_vector, material_table
from qde.render.options import ShadingOptions, TracingOptions, View@}

PyOpenGL chooses its platform when \texttt{OpenGL.GL} is first imported, so
the two front ends import \texttt{qde.render} (which chooses EGL) before
anything from OpenGL.

@d Import for the rendering command
@{"""python -m qde.render PROJECT.json --scene NAME --size 640x360 --time 0 -o out.png
(or --shadertoy out.glsl)"""

import argparse
import dataclasses
import math
import sys
from pathlib import Path

from qde.render import (VIEW_KINDS, ContextError, Renderer, ShaderError,  # first: EGL
                        TracingOptions, View, headless_context)
from qde.app.shadertoy import shadertoy_shader
from qde.compiler import SceneAnimation
from qde.model import ProjectError, load_project
from qde.storage.files import write_file@}

@d Import for the render benchmark
@{"""python -m qde.bench.render: frame rates and step counts of the demo scene.

Writes build/bench/render.csv and the numbers of the thesis, render_numbers.tex."""

import collections
import functools
import os
import time
from pathlib import Path

from qde.render import (FloatTarget, Renderer, ShadingOptions,  # first: EGL
                        TracingOptions, headless_context)

import numpy as np
from OpenGL import GL

import qde
from qde.bench.machine import processor
from qde.storage.files import write_csv, write_file
from qde.compiler import SceneAnimation
from qde.model import load_project@}

The figure of sphere tracing traces with the reference renderer's own loop and draws
with the plots' module.

@d Import for the tracing figure
@{import sys

import numpy as np

from qde.bench.plots import figure_path, plt, save_figure
from qde.compiler import compile_scene
from qde.model import NodeLibrary, SceneGraph
from qde.render.options import TracingOptions
from qde.render.reference import trace_rays@}

@d Import for the specialisation benchmark
@{"""python -m qde.bench.specialise: the demo's frame rate on the specialised paths.

Writes build/bench/specialise.csv and the numbers of the thesis,
specialise_numbers.tex."""

import functools
import itertools
import os
import time
from pathlib import Path

from qde.render import FloatTarget, Renderer, headless_context  # first: EGL

import numpy as np
from OpenGL import GL

import qde
from qde.bench.machine import processor
from qde.bench.render import DEMO_PROJECT, time_in_turns
from qde.compiler import SceneAnimation, SceneCompiler
from qde.model import load_project
from qde.render.renderer import CONSTANT_OPTIONS
from qde.storage.files import write_csv, write_file@}
