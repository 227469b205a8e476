\section{The player package}
\label{sec:player-boilerplate}

The package \texttt{qde.player} is the player of Chapter~\ref{chap:player}.
Its export modules import no Qt; only the window does, through
\texttt{qde.editor.qt}. Modules that draw import \texttt{qde.render} before
OpenGL, so that PyOpenGL is set up for EGL.

@o qde/player/__init__.py
@{# Tangled from chapters/appendix-player.w: edit the chapter, not this file.
"""QDE's player: a film in a window, or exported headless as frames or video."""@}

@d Import for the player's timing module
@{import math
import re
from fractions import Fraction@}

@d Import for the film renderer
@{import numpy as np

from qde.render import Renderer  # first: it sets PyOpenGL up for EGL

from OpenGL import GL

from qde.compiler import Film@}

@d Import for the video module
@{import os
import shutil
import subprocess
import tempfile
from pathlib import Path

import numpy as np

from qde.player.timing import PlayerError@}

@d Import for the export module
@{import dataclasses
import io
import multiprocessing
import signal
import struct
import sys
import tempfile
import time
from fractions import Fraction
from pathlib import Path

import numpy as np
from PIL import Image

from qde.render import headless_context  # first: it sets PyOpenGL up for EGL
from qde.model import load_project
from qde.player.film import FilmRenderer
from qde.player.timing import (Interrupted, PlayerError, frame_count, frame_span,
                               frame_time, parse_fps)
from qde.player.video import VideoWriter, find_ffmpeg
from qde.storage.files import write_file@}

@d Import for the player window
@{import math
import sys
import time
from fractions import Fraction

import qde.render  # noqa: F401  (first: it sets PyOpenGL up for EGL)
from qde.editor.qt import QOpenGLWidget, Qt, QtCore, QtWidgets, Signal, use_gl33_core
from qde.player.film import FilmRenderer
from qde.player.timing import PlayerError, frame_count, frame_time@}

@d Import for the player command
@{import argparse
import os
import sys
from pathlib import Path

from qde.model import load_project
from qde.player.timing import (Interrupted, PlayerError, frame_count, parse_fps,
                               parse_range, parse_size)@}

@d Import for the contact sheet
@{import io
import sys
import tempfile
from fractions import Fraction
from pathlib import Path

from PIL import Image, ImageDraw, ImageFont

import qde
from qde.model import load_project
from qde.player.export import ExportJob, export, frame_path
from qde.player.timing import frame_time
from qde.storage.files import write_file@}

@d Import for the player benchmark
@{import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy

import qde
import qde.render  # noqa: F401  (first: it sets PyOpenGL up for EGL)
from OpenGL import GL
from qde.bench.machine import processor
from qde.editor.display import VirtualDisplay
from qde.editor.qt import QtCore, QtWidgets, use_gl33_core
from qde.model import load_project
from qde.player.timing import parse_fps
from qde.player.window import PlayerWindow
from qde.storage.files import write_csv, write_file@}
