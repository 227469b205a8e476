\section{Post-processing}
\label{sec:post-boilerplate}

The imports of the modules of chapter~\ref{chap:post-processing}. The
benchmark, the figure and the tests import \texttt{qde.render} before
anything from OpenGL, so that PyOpenGL chooses the EGL platform.

@d Import for the post-processing passes
@{"""Post-processing: the effect chain as full-screen passes over float targets."""

import os
from pathlib import Path

import numpy as np
from OpenGL import GL

from qde.foundation import Bloom, ColourGrade, FilmGrain, Vignette
from qde.render.post_reference import bloom_sizes
from qde.render.program import build_program
from qde.render.target import FloatTarget
from qde.storage.cube import CubeError, read_cube@}

@d Import for the post-processing reference
@{"""The post-processing effects in numpy float64, oracle of the GL passes."""

import numpy as np

from qde.foundation import Bloom, ColourGrade, FilmGrain, Vignette
from qde.storage.cube import read_cube@}

@d Import for the post-processing tests
@{"""Tests of the post-processing effects: nodes, passes, reference, chain."""

import json
from pathlib import Path

from qde.render import (FloatTarget, PostChain, Renderer, View,  # first: EGL
                        apply_effects_reference, headless_context)
from qde.render.__main__ import main as render_command
from qde.render.progressive import ProgressiveRenderer
from qde.player.film import FilmRenderer
from qde.app.shadertoy import shadertoy_shader

import numpy as np
import pytest
from OpenGL import GL
from PIL import Image

import qde
from qde.compiler import SceneAnimation, SceneCompiler
from qde.editor.node_items import PORT_COLOURS
from qde.foundation import Bloom, ColourGrade, FilmGrain, Vignette
from qde.model import Curve, Key, load_project, save_project
from qde.model.definitions import PORT_TYPES, DefinitionError, load_definition
from qde.storage.cube import CubeError, read_cube@}

@d Import for the post-processing figure
@{import dataclasses
import io
import sys
from pathlib import Path

from qde.render import Renderer, headless_context  # first: EGL

import numpy as np
from PIL import Image

from qde.bench.post import DEMO, DEMO_CHAIN, FIGURE_SIZE
from qde.compiler import SceneAnimation
from qde.foundation import EFFECT_TYPES
from qde.model import load_project
from qde.storage.files import write_file@}

@d Import for the post-processing benchmark
@{import os
import statistics
import time
from pathlib import Path

from qde.render import (FloatTarget, PostChain, Renderer,  # first: EGL
                        ShadingOptions, headless_context)

from OpenGL import GL

import qde
from qde.bench.machine import processor
from qde.compiler import SceneAnimation
from qde.foundation import EFFECT_TYPES, Bloom, ColourGrade, FilmGrain, Vignette
from qde.model import load_project
from qde.storage.files import write_csv, write_file@}
