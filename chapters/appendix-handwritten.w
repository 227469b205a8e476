\section{The hand-written shader}

@d Import for the hand-written shader's benchmark
@{import functools
import os
import re
import statistics
import tempfile
from pathlib import Path

import qde
from qde.render import (Renderer, ShadingOptions, TracingOptions,  # first: EGL
                        headless_context)
from qde.render.program import build_program
from qde.render.target import FloatTarget
from OpenGL import GL
from qde.bench.hard_cases import altered_library
from qde.bench.render import time_in_turns
from qde.bench.machine import processor
from qde.bench.speed_error import REFERENCE, psnr
from qde.compiler import compile_scene
from qde.model import load_project
from qde.storage.files import write_csv, write_file@}

@d Import for the tests of the hand-written shader
@{import pytest

from qde.render import Renderer, headless_context  # first: it chooses EGL for OpenGL
from qde.render.context import release_headless_context
from qde.bench.handwritten import (DEMO, SHADER, TARGET_PSNR, HandwrittenShader,
                                   tune_steps, with_steps)
from qde.bench.speed_error import REFERENCE, psnr
from qde.compiler import compile_scene
from qde.model import load_project@}
