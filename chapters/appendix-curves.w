\section{The curves module and its tests}

The curves module needs the standard library only, and the storage
package's way of showing a value in a message.

@d Imports of the curves module
@{import bisect
import dataclasses
import math
import numbers
from dataclasses import dataclass, field

from qde.storage.documents import shown@}

The tests of the curves use private functions of the module as well: the
Hermite polynomial without the clamp and the solver of the Bézier
parameter.

@d Imports of the curve tests
@{import itertools
import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from qde.model import EXTRAPOLATIONS, INTERPOLATIONS, Curve, CurveError, Key
from qde.model.curves import _bezier_parameter, _hermite@}
