\section{The foundation package}

The package \texttt{qde.foundation} gathers the names that the layers above
use, so that they import from one place.

@o qde/foundation/__init__.py
@{# Tangled from chapters/appendix-model.w: edit the chapter, not this file.
"""The foundation layer: the observer mechanism and value types that cross layers."""

from qde.foundation.signals import Signal
from qde.foundation.effects import (EFFECT_TYPES, Bloom, ColourGrade, FilmGrain,
                                    Vignette)
from qde.foundation.values import Camera, Light, Material

__all__ = ["EFFECT_TYPES", "Bloom", "Camera", "ColourGrade", "FilmGrain", "Light",
           "Material", "Signal", "Vignette"]@}

@d Import for the value types
@{from dataclasses import dataclass@}

\section{The model package}

The package \texttt{qde.model} is the domain's description of a project:
node definitions, node graphs, scenes and the project that holds them.

@o qde/model/__init__.py
@{# Tangled from chapters/appendix-model.w: edit the chapter, not this file.
"""The domain model: node definitions, graphs, scenes and projects; no Qt, no OpenGL."""

from qde.model.curves import EXTRAPOLATIONS, INTERPOLATIONS, Curve, CurveError, Key
from qde.model.definitions import (DefinitionError, Input, NodeDefinition, NodeLibrary,
                                   load_definition)
from qde.model.formulas import Formula, FormulaError
from qde.model.graph import Connection, GraphChange, GraphError, Node, NodeGraph
from qde.model.project import Project, ProjectError, load_project, save_project
from qde.model.scenes import Scene, SceneChange, SceneError, SceneGraph
from qde.model.timeline import Clip, Tempo, Timeline, TimelineError

__all__ = ["Clip", "Connection", "Curve", "CurveError", "DefinitionError",
           "EXTRAPOLATIONS", "Formula", "FormulaError", "GraphChange", "GraphError",
           "INTERPOLATIONS", "Input", "Key", "Node", "NodeDefinition", "NodeGraph",
           "NodeLibrary", "Project", "ProjectError", "Scene", "SceneChange", "SceneError",
           "SceneGraph", "Tempo", "Timeline", "TimelineError", "load_definition",
           "load_project", "save_project"]@}

@d Import for the formula language
@{import ast
import functools
import math
import operator
import re

import numpy@}

@d Import for the definitions module
@{import dataclasses
import math
import re
from dataclasses import dataclass
from pathlib import Path

from qde.foundation import EFFECT_TYPES, Camera, Light, Material
from qde.model.formulas import CONSTANTS, FUNCTIONS, Formula, FormulaError
from qde.storage.documents import DocumentError, finite_number, read_document, shown@}

@d Import for the graph module
@{import math
import re
from dataclasses import dataclass

from qde.foundation import Signal
from qde.model.curves import Curve
from qde.storage.documents import shown@}

@d Import for the scenes module
@{from dataclasses import dataclass

from qde.foundation import Signal
from qde.model.graph import NodeGraph
from qde.storage.documents import shown, visible@}

@d Import for the project module
@{from qde.model.curves import Curve, CurveError, Key
from qde.model.definitions import NodeLibrary
from qde.model.graph import GraphError
from qde.model.scenes import SceneError, SceneGraph
from qde.model.timeline import Clip, Tempo, Timeline, TimelineError
from qde.storage.documents import DocumentError, read_document, shown, write_document@}

\section{The storage package}

The package \texttt{qde.storage} reads and writes documents; it knows JSON
and files, and nothing of what a project means.

@o qde/storage/__init__.py
@{# Tangled from chapters/appendix-model.w: edit the chapter, not this file.
"""Technical services for files: JSON documents read with places, written atomically."""

from qde.storage.documents import (DocumentError, Located, read_document, shown,
                                   write_document)

__all__ = ["DocumentError", "Located", "read_document", "shown", "write_document"]@}

@d Import for the documents module
@{import json
from pathlib import Path

from qde.storage.files import FileWriteError, write_file@}

\section{The compiler package}

The package \texttt{qde.compiler} offers \texttt{compile\_scene}, the
compiled scene and the scene compiler; the rest is its own business.

@o qde/compiler/__init__.py
@{# Tangled from chapters/appendix-model.w: edit the chapter, not this file.
"""The compiler: a scene's node graph becomes a GLSL map, uniform values, records
and a numpy evaluator."""

from qde.compiler.animation import Film, SceneAnimation
from qde.compiler.compilation import SceneCompiler, compile_scene
from qde.compiler.compiled import CompiledScene

__all__ = ["CompiledScene", "Film", "SceneAnimation", "SceneCompiler", "compile_scene"]@}

@d Import for the compiled scene
@{from dataclasses import dataclass, field

import numpy

from qde.foundation import Camera@}

@d Import for the compilation module
@{import numpy

from qde.compiler.topology import Topology
from qde.foundation import Signal@}

@d Import for the topology module
@{import collections
import dataclasses
import hashlib
from dataclasses import dataclass

import numpy

from qde.compiler.compiled import CompiledScene
from qde.compiler.evaluator import build_evaluator
from qde.compiler.glsl import EMPTY, generate_glsl, glsl_names, moved_point
from qde.foundation import Camera, Material
from qde.model.definitions import Derived, NodeDefinition@}

@d Import for the GLSL generator
@{import collections
import functools
import re
import textwrap@}

@d Import for the evaluator
@{import numpy

from qde.compiler.glsl import EMPTY@}

\section{The compile benchmark}

The benchmark of section~\ref{sec:compile-benchmark} uses the compiler,
the model and, to time the driver, the renderer.

@d Import for the compile benchmark
@{import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from qde.render import (FloatTarget, Renderer, build_program,  # first: EGL
                        headless_context, with_constant_parameters)

from OpenGL import GL

import qde
from qde.bench.machine import processor
from qde.compiler import compile_scene
from qde.model import NodeLibrary, SceneGraph, load_project
from qde.storage.files import write_csv, write_file@}
