"""The test harness, kept out of the book: a virtual X server for the tests that open windows,
started once per test session when there is no display (pytest -p harness)."""

import os
import shutil

_server = None


def pytest_configure(config):
    """Start Xvfb and point DISPLAY at it, unless a display exists or Xvfb is missing."""
    global _server
    if os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY") or not shutil.which("Xvfb"):
        return
    from qde.editor.display import VirtualDisplay

    _server = VirtualDisplay()


def pytest_unconfigure(config):
    """Stop the X server of the session."""
    if _server is not None:
        _server.stop()
