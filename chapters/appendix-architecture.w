\section{The layer figure}

The figure of the layers reads Python's syntax trees and draws with the
thesis's plotting set-up.

@d Import for the layer figure
@{import ast
import sys
from pathlib import Path

import qde
from qde.bench.plots import figure_path, plt, save_figure@}
