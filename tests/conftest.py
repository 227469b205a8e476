# Not in the book: set-up for the tests (the tangled tree on the path, a GL renderer).
"""Shared test set-up: the tangled package under build/ is what the tests import."""

import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
BUILD = ROOT / "build"
if str(BUILD) not in sys.path:
    sys.path.insert(0, str(BUILD))


@pytest.fixture(scope="module")
def renderer():
    """A GL renderer on the shared headless context, released after the module's tests."""
    from qde.render import Renderer, headless_context

    headless_context()
    made = Renderer()
    yield made
    made.delete()
