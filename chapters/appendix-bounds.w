\section{Bounding volumes}

The city generator builds its project with the domain's own classes and
writes the file through \texttt{write\_file}, whole or not at all.

@d Import for the city generator
@{import json
import math
import sys
from pathlib import Path
from random import Random

from qde.model.project import Project, project_document
from qde.storage.files import write_file@}

The tests of bounding volumes compare the GPU's map through
\texttt{sample\_map} and the renderer's pictures; the small scene is built
with the model's classes.

@d Import for the tests of bounding volumes
@{import functools
import json
import math
from pathlib import Path

import numpy
import pytest

from qde.render import Renderer, headless_context, sample_map  # first: EGL
import qde
from qde.compiler import compile_scene
from qde.compiler.topology import Topology
from qde.model import NodeGraph, NodeLibrary, load_project
from qde.model.city import city_project
from qde.model.curves import Curve, Key
from qde.model.definitions import BUILTIN_FOLDER, DefinitionError, load_definition
from qde.model.project import project_document@}

The benchmark imports the renderer first, so that PyOpenGL is set up for
EGL, and measures with the render benchmark's interleaved rounds; the
figure takes \texttt{pyplot} from the plots' own module.

@d Import for the benchmark of bounding volumes
@{from pathlib import Path

from qde.render import (Renderer, ShadingOptions, TracingOptions,  # first: EGL
                        headless_context)

import qde
from qde.bench.render import measure_together
from qde.compiler import compile_scene
from qde.model import load_project
from qde.model.city import city_project
from qde.storage.files import write_csv, write_file@}

@d Import for the figure of bounding volumes
@{import csv
import sys
from pathlib import Path

import qde
from qde.bench.plots import plt@}
