\section{The tests against the truth}

The tests import the renderer first, so that PyOpenGL is set up for EGL
(Section~\ref{sec:headless}), and build their scenes from the built-in
library.

@d Import for the tests against the truth
@{"""Tests against the truth (chapter "Tests against the truth"): distances, colours and
pixels derived by hand from the definitions, for every node, the terms of the shading
and the camera; each one holds for the numpy form and for the GLSL form on the GPU."""

import math

from qde.render import (Renderer, ShadingOptions, TracingOptions,  # first: EGL
                        camera_frame, headless_context, render_reference,
                        sample_map)
from qde.render.reference import primary_directions

import numpy as np
import pytest

from qde.compiler import compile_scene
from qde.model import NodeLibrary, SceneGraph

LIBRARY = NodeLibrary.load()@}

\section{The mutation runner}

The runner needs no renderer of its own: every set of tests runs in a
process of its own.

@d Import for the mutation runner
@{"""python -m qde.bench.mutate [NAME ...]: mutation testing (chapter "Tests against the
truth"). Applies each plausible bug of the table to a copy of the tangled tree, runs
the tests that cover it, and writes build/bench/mutate.csv and mutate.tex."""

import datetime
import os
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import qde
from qde.bench.machine import processor
from qde.storage.files import write_csv, write_file@}
