"""The test harness, kept out of the book: an X server of its own for the tests that open
windows, started once per test session when there is no display (pytest -p harness)."""

import os
import shutil
import subprocess

_server = None


def pytest_configure(config):
    """Start Xvfb and point DISPLAY at it, unless a display exists or Xvfb is missing."""
    global _server
    if os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY") or not shutil.which("Xvfb"):
        return
    read, write = os.pipe()
    _server = subprocess.Popen(["Xvfb", "-displayfd", str(write), "-screen", "0", "1600x1000x24",
                                "-nolisten", "tcp"], pass_fds=(write,),
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(write)
    number = b""
    while not number.endswith(b"\n"):
        chunk = os.read(read, 16)
        if not chunk:
            raise RuntimeError("Xvfb did not start")
        number += chunk
    os.close(read)
    os.environ["DISPLAY"] = f":{number.decode().strip()}"
    os.environ.setdefault("QT_QPA_PLATFORM", "xcb")


def pytest_unconfigure(config):
    """Stop the X server of the session."""
    if _server is not None:
        _server.terminate()
        _server.wait(timeout=10)
