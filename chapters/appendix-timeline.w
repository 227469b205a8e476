\section{The time line and the animation commands}

@d Import for the time line of a project
@{import bisect
import math
from dataclasses import dataclass

from qde.foundation import Signal
from qde.storage.documents import shown@}

@d Import for the animation commands
@{import dataclasses

from qde.app.history import Command
from qde.model import GraphError
from qde.model.curves import Curve, Key@}
