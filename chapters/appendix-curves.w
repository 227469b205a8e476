\section{The curves module and its tests}

The curves module needs the standard library only, and the storage
package's way of showing a value in a message.

@d Import for the curves module
@{import bisect
import dataclasses
import math
import numbers
from dataclasses import dataclass, field

from qde.storage.documents import shown@}

The tests of the curves use private functions of the module as well: the
Hermite polynomial without the clamp and the solver of the Bézier
parameter.

@d Import for the curve tests
@{import itertools
import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from qde.model import EXTRAPOLATIONS, INTERPOLATIONS, Curve, CurveError, Key
from qde.model.curves import _bezier_parameter, _hermite@}

The figure of the curves takes \texttt{pyplot} from the plots' own module,
set for files and the document's type, and uses two private functions of
the curves module: the Hermite polynomial, for the Catmull--Rom curve, and
the handles of a Bézier segment as the evaluation uses them.

@d Import for the figure of the curves
@{"""python -m qde.bench.curve_plots [PATH]: the figure of chapter 'Animation curves',
one curve per interpolation, written to build/figures/curves.pdf."""

import sys
from pathlib import Path

import numpy as np

import qde
from qde.model import INTERPOLATIONS, Curve, Key
from qde.bench.plots import plt, save_figure
from qde.model.curves import _bezier_handles, _hermite@}
