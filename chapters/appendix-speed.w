\section{The benchmark package}
\label{sec:bench-boilerplate}

The benchmarks of \texttt{qde.bench} are modules run with
\texttt{python -m}; the package itself exports nothing.

@o qde/bench/__init__.py
@{# Tangled from chapters/appendix-speed.w: edit the chapter, not this file.
"""QDE's benchmarks, each run as python -m qde.bench.NAME, writing to build/bench/."""@}

\section{The speed-against-error benchmark}

The benchmark imports the renderer before anything that imports OpenGL, so
that PyOpenGL is set up for EGL (Section~\ref{sec:headless}), and takes
\texttt{pyplot} from the plots' own module, which has chosen the back end
and the type (chapter~\ref{chap:speed}).

@d Import for the speed-against-error benchmark
@{"""python -m qde.bench.speed_error: speed against error of the tracing options.

Writes build/bench/speed_error.csv, plots, pictures and the numbers of the thesis."""

import collections
import dataclasses
import itertools
import math
import os
import time
from pathlib import Path

from qde.render import (Frame, Renderer, ShadingOptions,  # first: EGL
                        TracingOptions, headless_context)

import numpy as np
from OpenGL import GL
from PIL import Image

import qde
from qde.bench.machine import processor
from qde.bench.plots import plt, save_figure
from qde.storage.files import write_csv, write_file
from qde.bench.render import measure
from qde.compiler import compile_scene
from qde.model import load_project
from matplotlib.lines import Line2D@}

\section{The other rows of the board}
\label{sec:board-rows}

Rows 1 to 7 of the board of Section~\ref{sec:speed-scenes} repeat the
pattern of row 0: eight pieces, each with its translation, seven unions and
one material.

@d Add the nodes of row 1 of the board
@{{"id": "r1c0", "type": "sphere", "inputs": {"radius": 0.344}},
{"id": "r1c0_at", "type": "translate", "inputs": {"offset": [-3.15, 0.344, -2.25]}},
{"id": "r1c1", "type": "box", "inputs": {"half_size": [0.24, 0.15, 0.24]}},
{"id": "r1c1_at", "type": "translate", "inputs": {"offset": [-2.25, 0.15, -2.25]}},
{"id": "r1c2", "type": "cone", "inputs": {"radius": 0.3, "height": 0.645}},
{"id": "r1c2_at", "type": "translate", "inputs": {"offset": [-1.35, 0.322, -2.25]}},
{"id": "r1c3", "type": "capsule", "inputs": {"half_height": 0.264, "radius": 0.16}},
{"id": "r1c3_at", "type": "translate", "inputs": {"offset": [-0.45, 0.424, -2.25]}},
{"id": "r1c4", "type": "torus",
 "inputs": {"major_radius": 0.26, "minor_radius": 0.09}},
{"id": "r1c4_at", "type": "translate", "inputs": {"offset": [0.45, 0.09, -2.25]}},
{"id": "r1c5", "type": "rounded_box",
 "inputs": {"half_size": [0.26, 0.201, 0.26], "radius": 0.06}},
{"id": "r1c5_at", "type": "translate", "inputs": {"offset": [1.35, 0.201, -2.25]}},
{"id": "r1c6", "type": "cylinder", "inputs": {"radius": 0.34, "half_height": 0.05}},
{"id": "r1c6_at", "type": "translate", "inputs": {"offset": [2.25, 0.05, -2.25]}},
{"id": "r1c7", "type": "cylinder", "inputs": {"radius": 0.22, "half_height": 0.149}},
{"id": "r1c7_at", "type": "translate", "inputs": {"offset": [3.15, 0.149, -2.25]}},
{"id": "r1_u1", "type": "union"}, {"id": "r1_u2", "type": "union"},
{"id": "r1_u3", "type": "union"}, {"id": "r1_u4", "type": "union"},
{"id": "r1_u5", "type": "union"}, {"id": "r1_u6", "type": "union"},
{"id": "r1_u7", "type": "union"},
{"id": "r1_look", "type": "material",
 "inputs": {"colour": [0.16, 0.42, 0.78], "specular": 0.6, "shininess": 60.0}}@}

@d Connect row 1 of the board
@{{"from": "r1c0", "to": "r1c0_at", "input": "shape"},
{"from": "r1c1", "to": "r1c1_at", "input": "shape"},
{"from": "r1c2", "to": "r1c2_at", "input": "shape"},
{"from": "r1c3", "to": "r1c3_at", "input": "shape"},
{"from": "r1c4", "to": "r1c4_at", "input": "shape"},
{"from": "r1c5", "to": "r1c5_at", "input": "shape"},
{"from": "r1c6", "to": "r1c6_at", "input": "shape"},
{"from": "r1c7", "to": "r1c7_at", "input": "shape"},
{"from": "r1c0_at", "to": "r1_u1", "input": "a"},
{"from": "r1c1_at", "to": "r1_u1", "input": "b"},
{"from": "r1_u1", "to": "r1_u2", "input": "a"},
{"from": "r1c2_at", "to": "r1_u2", "input": "b"},
{"from": "r1_u2", "to": "r1_u3", "input": "a"},
{"from": "r1c3_at", "to": "r1_u3", "input": "b"},
{"from": "r1_u3", "to": "r1_u4", "input": "a"},
{"from": "r1c4_at", "to": "r1_u4", "input": "b"},
{"from": "r1_u4", "to": "r1_u5", "input": "a"},
{"from": "r1c5_at", "to": "r1_u5", "input": "b"},
{"from": "r1_u5", "to": "r1_u6", "input": "a"},
{"from": "r1c6_at", "to": "r1_u6", "input": "b"},
{"from": "r1_u6", "to": "r1_u7", "input": "a"},
{"from": "r1c7_at", "to": "r1_u7", "input": "b"},
{"from": "r1_u7", "to": "r1_look", "input": "shape"}@}

@d Add the nodes of row 2 of the board
@{{"id": "r2c0", "type": "box", "inputs": {"half_size": [0.24, 0.199, 0.24]}},
{"id": "r2c0_at", "type": "translate", "inputs": {"offset": [-3.15, 0.199, -1.35]}},
{"id": "r2c1", "type": "cone", "inputs": {"radius": 0.3, "height": 0.486}},
{"id": "r2c1_at", "type": "translate", "inputs": {"offset": [-2.25, 0.243, -1.35]}},
{"id": "r2c2", "type": "capsule", "inputs": {"half_height": 0.287, "radius": 0.16}},
{"id": "r2c2_at", "type": "translate", "inputs": {"offset": [-1.35, 0.447, -1.35]}},
{"id": "r2c3", "type": "torus",
 "inputs": {"major_radius": 0.26, "minor_radius": 0.09}},
{"id": "r2c3_at", "type": "translate", "inputs": {"offset": [-0.45, 0.09, -1.35]}},
{"id": "r2c4", "type": "rounded_box",
 "inputs": {"half_size": [0.26, 0.162, 0.26], "radius": 0.06}},
{"id": "r2c4_at", "type": "translate", "inputs": {"offset": [0.45, 0.162, -1.35]}},
{"id": "r2c5", "type": "cylinder", "inputs": {"radius": 0.34, "half_height": 0.05}},
{"id": "r2c5_at", "type": "translate", "inputs": {"offset": [1.35, 0.05, -1.35]}},
{"id": "r2c6", "type": "cylinder", "inputs": {"radius": 0.22, "half_height": 0.135}},
{"id": "r2c6_at", "type": "translate", "inputs": {"offset": [2.25, 0.135, -1.35]}},
{"id": "r2c7", "type": "sphere", "inputs": {"radius": 0.304}},
{"id": "r2c7_at", "type": "translate", "inputs": {"offset": [3.15, 0.304, -1.35]}},
{"id": "r2_u1", "type": "union"}, {"id": "r2_u2", "type": "union"},
{"id": "r2_u3", "type": "union"}, {"id": "r2_u4", "type": "union"},
{"id": "r2_u5", "type": "union"}, {"id": "r2_u6", "type": "union"},
{"id": "r2_u7", "type": "union"},
{"id": "r2_look", "type": "material",
 "inputs": {"colour": [0.9, 0.68, 0.2], "specular": 0.7, "shininess": 80.0}}@}

@d Connect row 2 of the board
@{{"from": "r2c0", "to": "r2c0_at", "input": "shape"},
{"from": "r2c1", "to": "r2c1_at", "input": "shape"},
{"from": "r2c2", "to": "r2c2_at", "input": "shape"},
{"from": "r2c3", "to": "r2c3_at", "input": "shape"},
{"from": "r2c4", "to": "r2c4_at", "input": "shape"},
{"from": "r2c5", "to": "r2c5_at", "input": "shape"},
{"from": "r2c6", "to": "r2c6_at", "input": "shape"},
{"from": "r2c7", "to": "r2c7_at", "input": "shape"},
{"from": "r2c0_at", "to": "r2_u1", "input": "a"},
{"from": "r2c1_at", "to": "r2_u1", "input": "b"},
{"from": "r2_u1", "to": "r2_u2", "input": "a"},
{"from": "r2c2_at", "to": "r2_u2", "input": "b"},
{"from": "r2_u2", "to": "r2_u3", "input": "a"},
{"from": "r2c3_at", "to": "r2_u3", "input": "b"},
{"from": "r2_u3", "to": "r2_u4", "input": "a"},
{"from": "r2c4_at", "to": "r2_u4", "input": "b"},
{"from": "r2_u4", "to": "r2_u5", "input": "a"},
{"from": "r2c5_at", "to": "r2_u5", "input": "b"},
{"from": "r2_u5", "to": "r2_u6", "input": "a"},
{"from": "r2c6_at", "to": "r2_u6", "input": "b"},
{"from": "r2_u6", "to": "r2_u7", "input": "a"},
{"from": "r2c7_at", "to": "r2_u7", "input": "b"},
{"from": "r2_u7", "to": "r2_look", "input": "shape"}@}

@d Add the nodes of row 3 of the board
@{{"id": "r3c0", "type": "cone", "inputs": {"radius": 0.3, "height": 0.381}},
{"id": "r3c0_at", "type": "translate", "inputs": {"offset": [-3.15, 0.19, -0.45]}},
{"id": "r3c1", "type": "capsule", "inputs": {"half_height": 0.279, "radius": 0.16}},
{"id": "r3c1_at", "type": "translate", "inputs": {"offset": [-2.25, 0.439, -0.45]}},
{"id": "r3c2", "type": "torus",
 "inputs": {"major_radius": 0.26, "minor_radius": 0.09}},
{"id": "r3c2_at", "type": "translate", "inputs": {"offset": [-1.35, 0.09, -0.45]}},
{"id": "r3c3", "type": "rounded_box",
 "inputs": {"half_size": [0.26, 0.122, 0.26], "radius": 0.06}},
{"id": "r3c3_at", "type": "translate", "inputs": {"offset": [-0.45, 0.122, -0.45]}},
{"id": "r3c4", "type": "cylinder", "inputs": {"radius": 0.34, "half_height": 0.05}},
{"id": "r3c4_at", "type": "translate", "inputs": {"offset": [0.45, 0.05, -0.45]}},
{"id": "r3c5", "type": "cylinder", "inputs": {"radius": 0.22, "half_height": 0.158}},
{"id": "r3c5_at", "type": "translate", "inputs": {"offset": [1.35, 0.158, -0.45]}},
{"id": "r3c6", "type": "sphere", "inputs": {"radius": 0.245}},
{"id": "r3c6_at", "type": "translate", "inputs": {"offset": [2.25, 0.245, -0.45]}},
{"id": "r3c7", "type": "box", "inputs": {"half_size": [0.24, 0.294, 0.24]}},
{"id": "r3c7_at", "type": "translate", "inputs": {"offset": [3.15, 0.294, -0.45]}},
{"id": "r3_u1", "type": "union"}, {"id": "r3_u2", "type": "union"},
{"id": "r3_u3", "type": "union"}, {"id": "r3_u4", "type": "union"},
{"id": "r3_u5", "type": "union"}, {"id": "r3_u6", "type": "union"},
{"id": "r3_u7", "type": "union"},
{"id": "r3_look", "type": "material",
 "inputs": {"colour": [0.3, 0.62, 0.55], "specular": 0.35, "shininess": 24.0}}@}

@d Connect row 3 of the board
@{{"from": "r3c0", "to": "r3c0_at", "input": "shape"},
{"from": "r3c1", "to": "r3c1_at", "input": "shape"},
{"from": "r3c2", "to": "r3c2_at", "input": "shape"},
{"from": "r3c3", "to": "r3c3_at", "input": "shape"},
{"from": "r3c4", "to": "r3c4_at", "input": "shape"},
{"from": "r3c5", "to": "r3c5_at", "input": "shape"},
{"from": "r3c6", "to": "r3c6_at", "input": "shape"},
{"from": "r3c7", "to": "r3c7_at", "input": "shape"},
{"from": "r3c0_at", "to": "r3_u1", "input": "a"},
{"from": "r3c1_at", "to": "r3_u1", "input": "b"},
{"from": "r3_u1", "to": "r3_u2", "input": "a"},
{"from": "r3c2_at", "to": "r3_u2", "input": "b"},
{"from": "r3_u2", "to": "r3_u3", "input": "a"},
{"from": "r3c3_at", "to": "r3_u3", "input": "b"},
{"from": "r3_u3", "to": "r3_u4", "input": "a"},
{"from": "r3c4_at", "to": "r3_u4", "input": "b"},
{"from": "r3_u4", "to": "r3_u5", "input": "a"},
{"from": "r3c5_at", "to": "r3_u5", "input": "b"},
{"from": "r3_u5", "to": "r3_u6", "input": "a"},
{"from": "r3c6_at", "to": "r3_u6", "input": "b"},
{"from": "r3_u6", "to": "r3_u7", "input": "a"},
{"from": "r3c7_at", "to": "r3_u7", "input": "b"},
{"from": "r3_u7", "to": "r3_look", "input": "shape"}@}

@d Add the nodes of row 4 of the board
@{{"id": "r4c0", "type": "capsule", "inputs": {"half_height": 0.243, "radius": 0.16}},
{"id": "r4c0_at", "type": "translate", "inputs": {"offset": [-3.15, 0.403, 0.45]}},
{"id": "r4c1", "type": "torus",
 "inputs": {"major_radius": 0.26, "minor_radius": 0.09}},
{"id": "r4c1_at", "type": "translate", "inputs": {"offset": [-2.25, 0.09, 0.45]}},
{"id": "r4c2", "type": "rounded_box",
 "inputs": {"half_size": [0.26, 0.096, 0.26], "radius": 0.06}},
{"id": "r4c2_at", "type": "translate", "inputs": {"offset": [-1.35, 0.096, 0.45]}},
{"id": "r4c3", "type": "cylinder", "inputs": {"radius": 0.34, "half_height": 0.05}},
{"id": "r4c3_at", "type": "translate", "inputs": {"offset": [-0.45, 0.05, 0.45]}},
{"id": "r4c4", "type": "cylinder", "inputs": {"radius": 0.22, "half_height": 0.21}},
{"id": "r4c4_at", "type": "translate", "inputs": {"offset": [0.45, 0.21, 0.45]}},
{"id": "r4c5", "type": "sphere", "inputs": {"radius": 0.185}},
{"id": "r4c5_at", "type": "translate", "inputs": {"offset": [1.35, 0.185, 0.45]}},
{"id": "r4c6", "type": "box", "inputs": {"half_size": [0.24, 0.32, 0.24]}},
{"id": "r4c6_at", "type": "translate", "inputs": {"offset": [2.25, 0.32, 0.45]}},
{"id": "r4c7", "type": "cone", "inputs": {"radius": 0.3, "height": 0.419}},
{"id": "r4c7_at", "type": "translate", "inputs": {"offset": [3.15, 0.21, 0.45]}},
{"id": "r4_u1", "type": "union"}, {"id": "r4_u2", "type": "union"},
{"id": "r4_u3", "type": "union"}, {"id": "r4_u4", "type": "union"},
{"id": "r4_u5", "type": "union"}, {"id": "r4_u6", "type": "union"},
{"id": "r4_u7", "type": "union"},
{"id": "r4_look", "type": "material",
 "inputs": {"colour": [0.78, 0.3, 0.16], "specular": 0.45, "shininess": 40.0}}@}

@d Connect row 4 of the board
@{{"from": "r4c0", "to": "r4c0_at", "input": "shape"},
{"from": "r4c1", "to": "r4c1_at", "input": "shape"},
{"from": "r4c2", "to": "r4c2_at", "input": "shape"},
{"from": "r4c3", "to": "r4c3_at", "input": "shape"},
{"from": "r4c4", "to": "r4c4_at", "input": "shape"},
{"from": "r4c5", "to": "r4c5_at", "input": "shape"},
{"from": "r4c6", "to": "r4c6_at", "input": "shape"},
{"from": "r4c7", "to": "r4c7_at", "input": "shape"},
{"from": "r4c0_at", "to": "r4_u1", "input": "a"},
{"from": "r4c1_at", "to": "r4_u1", "input": "b"},
{"from": "r4_u1", "to": "r4_u2", "input": "a"},
{"from": "r4c2_at", "to": "r4_u2", "input": "b"},
{"from": "r4_u2", "to": "r4_u3", "input": "a"},
{"from": "r4c3_at", "to": "r4_u3", "input": "b"},
{"from": "r4_u3", "to": "r4_u4", "input": "a"},
{"from": "r4c4_at", "to": "r4_u4", "input": "b"},
{"from": "r4_u4", "to": "r4_u5", "input": "a"},
{"from": "r4c5_at", "to": "r4_u5", "input": "b"},
{"from": "r4_u5", "to": "r4_u6", "input": "a"},
{"from": "r4c6_at", "to": "r4_u6", "input": "b"},
{"from": "r4_u6", "to": "r4_u7", "input": "a"},
{"from": "r4c7_at", "to": "r4_u7", "input": "b"},
{"from": "r4_u7", "to": "r4_look", "input": "shape"}@}

@d Add the nodes of row 5 of the board
@{{"id": "r5c0", "type": "torus",
 "inputs": {"major_radius": 0.26, "minor_radius": 0.09}},
{"id": "r5c0_at", "type": "translate", "inputs": {"offset": [-3.15, 0.09, 1.35]}},
{"id": "r5c1", "type": "rounded_box",
 "inputs": {"half_size": [0.26, 0.091, 0.26], "radius": 0.06}},
{"id": "r5c1_at", "type": "translate", "inputs": {"offset": [-2.25, 0.091, 1.35]}},
{"id": "r5c2", "type": "cylinder", "inputs": {"radius": 0.34, "half_height": 0.05}},
{"id": "r5c2_at", "type": "translate", "inputs": {"offset": [-1.35, 0.05, 1.35]}},
{"id": "r5c3", "type": "cylinder", "inputs": {"radius": 0.22, "half_height": 0.272}},
{"id": "r5c3_at", "type": "translate", "inputs": {"offset": [-0.45, 0.272, 1.35]}},
{"id": "r5c4", "type": "sphere", "inputs": {"radius": 0.144}},
{"id": "r5c4_at", "type": "translate", "inputs": {"offset": [0.45, 0.144, 1.35]}},
{"id": "r5c5", "type": "box", "inputs": {"half_size": [0.24, 0.313, 0.24]}},
{"id": "r5c5_at", "type": "translate", "inputs": {"offset": [1.35, 0.313, 1.35]}},
{"id": "r5c6", "type": "cone", "inputs": {"radius": 0.3, "height": 0.555}},
{"id": "r5c6_at", "type": "translate", "inputs": {"offset": [2.25, 0.277, 1.35]}},
{"id": "r5c7", "type": "capsule", "inputs": {"half_height": 0.156, "radius": 0.16}},
{"id": "r5c7_at", "type": "translate", "inputs": {"offset": [3.15, 0.316, 1.35]}},
{"id": "r5_u1", "type": "union"}, {"id": "r5_u2", "type": "union"},
{"id": "r5_u3", "type": "union"}, {"id": "r5_u4", "type": "union"},
{"id": "r5_u5", "type": "union"}, {"id": "r5_u6", "type": "union"},
{"id": "r5_u7", "type": "union"},
{"id": "r5_look", "type": "material",
 "inputs": {"colour": [0.16, 0.42, 0.78], "specular": 0.6, "shininess": 60.0}}@}

@d Connect row 5 of the board
@{{"from": "r5c0", "to": "r5c0_at", "input": "shape"},
{"from": "r5c1", "to": "r5c1_at", "input": "shape"},
{"from": "r5c2", "to": "r5c2_at", "input": "shape"},
{"from": "r5c3", "to": "r5c3_at", "input": "shape"},
{"from": "r5c4", "to": "r5c4_at", "input": "shape"},
{"from": "r5c5", "to": "r5c5_at", "input": "shape"},
{"from": "r5c6", "to": "r5c6_at", "input": "shape"},
{"from": "r5c7", "to": "r5c7_at", "input": "shape"},
{"from": "r5c0_at", "to": "r5_u1", "input": "a"},
{"from": "r5c1_at", "to": "r5_u1", "input": "b"},
{"from": "r5_u1", "to": "r5_u2", "input": "a"},
{"from": "r5c2_at", "to": "r5_u2", "input": "b"},
{"from": "r5_u2", "to": "r5_u3", "input": "a"},
{"from": "r5c3_at", "to": "r5_u3", "input": "b"},
{"from": "r5_u3", "to": "r5_u4", "input": "a"},
{"from": "r5c4_at", "to": "r5_u4", "input": "b"},
{"from": "r5_u4", "to": "r5_u5", "input": "a"},
{"from": "r5c5_at", "to": "r5_u5", "input": "b"},
{"from": "r5_u5", "to": "r5_u6", "input": "a"},
{"from": "r5c6_at", "to": "r5_u6", "input": "b"},
{"from": "r5_u6", "to": "r5_u7", "input": "a"},
{"from": "r5c7_at", "to": "r5_u7", "input": "b"},
{"from": "r5_u7", "to": "r5_look", "input": "shape"}@}

@d Add the nodes of row 6 of the board
@{{"id": "r6c0", "type": "rounded_box",
 "inputs": {"half_size": [0.26, 0.111, 0.26], "radius": 0.06}},
{"id": "r6c0_at", "type": "translate", "inputs": {"offset": [-3.15, 0.111, 2.25]}},
{"id": "r6c1", "type": "cylinder", "inputs": {"radius": 0.34, "half_height": 0.05}},
{"id": "r6c1_at", "type": "translate", "inputs": {"offset": [-2.25, 0.05, 2.25]}},
{"id": "r6c2", "type": "cylinder", "inputs": {"radius": 0.22, "half_height": 0.323}},
{"id": "r6c2_at", "type": "translate", "inputs": {"offset": [-1.35, 0.323, 2.25]}},
{"id": "r6c3", "type": "sphere", "inputs": {"radius": 0.137}},
{"id": "r6c3_at", "type": "translate", "inputs": {"offset": [-0.45, 0.137, 2.25]}},
{"id": "r6c4", "type": "box", "inputs": {"half_size": [0.24, 0.275, 0.24]}},
{"id": "r6c4_at", "type": "translate", "inputs": {"offset": [0.45, 0.275, 2.25]}},
{"id": "r6c5", "type": "cone", "inputs": {"radius": 0.3, "height": 0.72}},
{"id": "r6c5_at", "type": "translate", "inputs": {"offset": [1.35, 0.36, 2.25]}},
{"id": "r6c6", "type": "capsule", "inputs": {"half_height": 0.121, "radius": 0.16}},
{"id": "r6c6_at", "type": "translate", "inputs": {"offset": [2.25, 0.281, 2.25]}},
{"id": "r6c7", "type": "torus",
 "inputs": {"major_radius": 0.26, "minor_radius": 0.09}},
{"id": "r6c7_at", "type": "translate", "inputs": {"offset": [3.15, 0.09, 2.25]}},
{"id": "r6_u1", "type": "union"}, {"id": "r6_u2", "type": "union"},
{"id": "r6_u3", "type": "union"}, {"id": "r6_u4", "type": "union"},
{"id": "r6_u5", "type": "union"}, {"id": "r6_u6", "type": "union"},
{"id": "r6_u7", "type": "union"},
{"id": "r6_look", "type": "material",
 "inputs": {"colour": [0.9, 0.68, 0.2], "specular": 0.7, "shininess": 80.0}}@}

@d Connect row 6 of the board
@{{"from": "r6c0", "to": "r6c0_at", "input": "shape"},
{"from": "r6c1", "to": "r6c1_at", "input": "shape"},
{"from": "r6c2", "to": "r6c2_at", "input": "shape"},
{"from": "r6c3", "to": "r6c3_at", "input": "shape"},
{"from": "r6c4", "to": "r6c4_at", "input": "shape"},
{"from": "r6c5", "to": "r6c5_at", "input": "shape"},
{"from": "r6c6", "to": "r6c6_at", "input": "shape"},
{"from": "r6c7", "to": "r6c7_at", "input": "shape"},
{"from": "r6c0_at", "to": "r6_u1", "input": "a"},
{"from": "r6c1_at", "to": "r6_u1", "input": "b"},
{"from": "r6_u1", "to": "r6_u2", "input": "a"},
{"from": "r6c2_at", "to": "r6_u2", "input": "b"},
{"from": "r6_u2", "to": "r6_u3", "input": "a"},
{"from": "r6c3_at", "to": "r6_u3", "input": "b"},
{"from": "r6_u3", "to": "r6_u4", "input": "a"},
{"from": "r6c4_at", "to": "r6_u4", "input": "b"},
{"from": "r6_u4", "to": "r6_u5", "input": "a"},
{"from": "r6c5_at", "to": "r6_u5", "input": "b"},
{"from": "r6_u5", "to": "r6_u6", "input": "a"},
{"from": "r6c6_at", "to": "r6_u6", "input": "b"},
{"from": "r6_u6", "to": "r6_u7", "input": "a"},
{"from": "r6c7_at", "to": "r6_u7", "input": "b"},
{"from": "r6_u7", "to": "r6_look", "input": "shape"}@}

@d Add the nodes of row 7 of the board
@{{"id": "r7c0", "type": "cylinder", "inputs": {"radius": 0.34, "half_height": 0.05}},
{"id": "r7c0_at", "type": "translate", "inputs": {"offset": [-3.15, 0.05, 3.15]}},
{"id": "r7c1", "type": "cylinder", "inputs": {"radius": 0.22, "half_height": 0.345}},
{"id": "r7c1_at", "type": "translate", "inputs": {"offset": [-2.25, 0.345, 3.15]}},
{"id": "r7c2", "type": "sphere", "inputs": {"radius": 0.165}},
{"id": "r7c2_at", "type": "translate", "inputs": {"offset": [-1.35, 0.165, 3.15]}},
{"id": "r7c3", "type": "box", "inputs": {"half_size": [0.24, 0.219, 0.24]}},
{"id": "r7c3_at", "type": "translate", "inputs": {"offset": [-0.45, 0.219, 3.15]}},
{"id": "r7c4", "type": "cone", "inputs": {"radius": 0.3, "height": 0.858}},
{"id": "r7c4_at", "type": "translate", "inputs": {"offset": [0.45, 0.429, 3.15]}},
{"id": "r7c5", "type": "capsule", "inputs": {"half_height": 0.114, "radius": 0.16}},
{"id": "r7c5_at", "type": "translate", "inputs": {"offset": [1.35, 0.274, 3.15]}},
{"id": "r7c6", "type": "torus",
 "inputs": {"major_radius": 0.26, "minor_radius": 0.09}},
{"id": "r7c6_at", "type": "translate", "inputs": {"offset": [2.25, 0.09, 3.15]}},
{"id": "r7c7", "type": "rounded_box",
 "inputs": {"half_size": [0.26, 0.179, 0.26], "radius": 0.06}},
{"id": "r7c7_at", "type": "translate", "inputs": {"offset": [3.15, 0.179, 3.15]}},
{"id": "r7_u1", "type": "union"}, {"id": "r7_u2", "type": "union"},
{"id": "r7_u3", "type": "union"}, {"id": "r7_u4", "type": "union"},
{"id": "r7_u5", "type": "union"}, {"id": "r7_u6", "type": "union"},
{"id": "r7_u7", "type": "union"},
{"id": "r7_look", "type": "material",
 "inputs": {"colour": [0.3, 0.62, 0.55], "specular": 0.35, "shininess": 24.0}}@}

@d Connect row 7 of the board
@{{"from": "r7c0", "to": "r7c0_at", "input": "shape"},
{"from": "r7c1", "to": "r7c1_at", "input": "shape"},
{"from": "r7c2", "to": "r7c2_at", "input": "shape"},
{"from": "r7c3", "to": "r7c3_at", "input": "shape"},
{"from": "r7c4", "to": "r7c4_at", "input": "shape"},
{"from": "r7c5", "to": "r7c5_at", "input": "shape"},
{"from": "r7c6", "to": "r7c6_at", "input": "shape"},
{"from": "r7c7", "to": "r7c7_at", "input": "shape"},
{"from": "r7c0_at", "to": "r7_u1", "input": "a"},
{"from": "r7c1_at", "to": "r7_u1", "input": "b"},
{"from": "r7_u1", "to": "r7_u2", "input": "a"},
{"from": "r7c2_at", "to": "r7_u2", "input": "b"},
{"from": "r7_u2", "to": "r7_u3", "input": "a"},
{"from": "r7c3_at", "to": "r7_u3", "input": "b"},
{"from": "r7_u3", "to": "r7_u4", "input": "a"},
{"from": "r7c4_at", "to": "r7_u4", "input": "b"},
{"from": "r7_u4", "to": "r7_u5", "input": "a"},
{"from": "r7c5_at", "to": "r7_u5", "input": "b"},
{"from": "r7_u5", "to": "r7_u6", "input": "a"},
{"from": "r7c6_at", "to": "r7_u6", "input": "b"},
{"from": "r7_u6", "to": "r7_u7", "input": "a"},
{"from": "r7c7_at", "to": "r7_u7", "input": "b"},
{"from": "r7_u7", "to": "r7_look", "input": "shape"}@}
