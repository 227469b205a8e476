\section{The targets of interactive speed}

The targets read CSV files and name the machine as every benchmark does.

@d Import for the targets of interactive speed
@{import csv
import os
import sys
from pathlib import Path

import qde
from qde.bench.machine import processor
from qde.storage.files import write_csv, write_file@}
