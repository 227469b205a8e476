\section{The Shadertoy export}

@d Import for the Shadertoy export
@{import ast
import dataclasses
import math
import re
import textwrap

import numpy

from qde.compiler.glsl import EMPTY, substitute
from qde.compiler.topology import Topology
from qde.foundation import Camera, Light, Material
from qde.model.curves import _bezier_handles, _smooth_slopes
from qde.model.definitions import Derived
from qde.model.formulas import CONSTANTS
from qde.render.camera import camera_frame
from qde.render.options import ShadingOptions, TracingOptions, View
from qde.render.renderer import (TRACER_BODY, frame_uniforms,
                                 with_constant_parameters)@}

@d Import for the Shadertoy listing
@{import sys
from pathlib import Path

import qde
from qde.app.shadertoy import shadertoy_shader
from qde.model import load_project
from qde.storage.files import write_file@}

@d Import for the tests of the Shadertoy export
@{import ast
from pathlib import Path

import numpy
import pytest

import qde
from qde.render import Renderer, headless_context  # first: it chooses EGL for OpenGL
from OpenGL import GL
from qde.app.shadertoy import _CurveFunctions, _Formula, shadertoy_shader
from qde.bench.shadertoy import es_picture, es_program, measure, shadertoy_picture
from qde.bench.shadertoy_listing import main as listing
from qde.compiler import SceneAnimation
from qde.model import load_project
from qde.render.__main__ import main as render_command@}

@d Import for the Shadertoy benchmark
@{import os
import statistics
import time as time_module
from pathlib import Path

import numpy

import qde
from qde.render import Renderer, ShaderError, headless_context  # first: EGL
from qde.render.program import FULL_SCREEN_VERTEX_SHADER
from qde.render.target import FloatTarget
from OpenGL import GL
from qde.app.shadertoy import shadertoy_shader
from qde.bench.machine import processor
from qde.compiler import SceneAnimation
from qde.model import load_project
from qde.storage.files import write_csv, write_file@}
