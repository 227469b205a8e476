\chapter{Foundation}
\label{chap:foundation}

Everything in QDE changes while the user works: a node is added, a radius is
dragged, a scene is renamed.  The editor must redraw, the renderer must
upload new numbers or compile a new program, and the model must not know who
is watching.  The bottom layer of QDE, \texttt{qde.foundation}, therefore holds
two small things that every other layer uses: a \emph{signal}, by which an
object tells its observers that it changed, and the few \emph{value types}
that cross the layers: a material, a camera and a light.  Neither imports
anything from QDE, nor Qt, nor OpenGL.

\section{Signals}

Qt has signals, but the domain layer may not import Qt, and the rule is worth
keeping: the model must run in a test with no window system at all.  A signal
in QDE is a list of callables.  Whoever wants to follow a change
\emph{connects} a callable; the owner of the signal \emph{emits} it with
arguments that describe the change, and every connected callable is called
with them, in the order in which they were connected.  This is the observer
pattern of Gamma et al.\ \cite{gamma-patterns}, reduced to the part we use.

Two details matter.  The observers are called from a snapshot of the list,
so an observer may disconnect itself (or connect another) while the signal is
being emitted without disturbing the emission in progress.  And an exception
raised by an observer is not swallowed: a failing observer is a bug, and it
should surface where it happened.

@o qde/foundation/signals.py
@{# Tangled from chapters/foundation.w: edit the chapter, not this file.
"""Signals: the Qt-free observer mechanism by which QDE's objects announce changes."""


class Signal:
    """Observers, called in the order they connected, with the arguments of emit()."""

    def __init__(self):
        self._observers = []

    @<Connect and disconnect an observer@>

    @<Call every observer with the arguments of the change@>@}

Connecting returns the observer, so that the caller can keep it for a later
disconnect.  Connecting the same observer twice would call it twice; that is
refused, because it is always a mistake.

@d Connect and disconnect an observer
@{def connect(self, observer):
    """Call observer(*args) on every emit(*args) from now on; returns the observer."""
    if observer in self._observers:
        raise ValueError(f"{observer!r} is already connected")
    self._observers.append(observer)
    return observer

def disconnect(self, observer):
    """Stop calling observer; it must be connected."""
    self._observers.remove(observer)@}

@d Call every observer with the arguments of the change
@{def emit(self, *args):
    """Tell every connected observer, in order, about a change described by args."""
    for observer in tuple(self._observers):
        observer(*args)@| Signal @}

\section{Materials, cameras and lights}

The compiler turns a scene into a shader, but the shader needs more than a
distance function: it needs to know what the surfaces look like, where the
camera stands and where the light comes from.  These are plain values.  They
are produced by the compiler from the material, camera and light nodes of a
scene (chapter~\ref{chap:node-library}) and consumed by the renderer, which
lives in a lower layer and must not depend on the compiler.  So they live
here, at the bottom, as frozen data classes: a value never changes, a new
value replaces it.

All three use world units and linear colours with components from 0 to~1.  A
\emph{material} is the colour of a surface together with the two numbers of
the Phong model \cite{phong1975}: the strength of the specular
highlight and its shininess, the exponent that makes it small and sharp.

@o qde/foundation/values.py
@{# Tangled from chapters/foundation.w: edit the chapter, not this file.
"""Small value types that cross the layers: materials, cameras and lights."""

@<Import for the value types@>


@@dataclass(frozen=True)
class Material:
    """The look of a surface: linear colour (r, g, b) in 0..1, Phong specular terms."""

    colour: tuple = (0.8, 0.8, 0.8)
    specular: float = 0.5
    shininess: float = 32.0


@<Hold a camera's place and lens@>


@<Hold a light's kind, place and colour@>@}

A camera looks from its \emph{position} towards its \emph{target}; the
\emph{up} vector fixes the roll around that line of sight, and the vertical
field of view, in degrees, fixes how much of the world the image holds.  The
default camera stands a little above the ground and looks at the origin, so
that a scene without a camera node still shows what lies at its centre.

@d Hold a camera's place and lens
@{@@dataclass(frozen=True)
class Camera:
    """A pinhole camera from position to target; fov_degrees: vertical field of view."""

    position: tuple = (0.0, 1.5, 6.0)
    target: tuple = (0.0, 0.0, 0.0)
    up: tuple = (0.0, 1.0, 0.0)
    fov_degrees: float = 45.0@}

A light is either a \emph{point} light, which shines from a position in all
directions, or a \emph{directional} light, which is infinitely far away and
shines along one direction everywhere, like the sun.  Rather than two types
we have one with a \texttt{kind}: the renderer sums the contributions of all
lights in one loop, and a point light uses its \texttt{position} where a
directional light uses its \texttt{direction}, the direction in which its
light travels.  Each light has a colour and an intensity that scales it.

@d Hold a light's kind, place and colour
@{@@dataclass(frozen=True)
class Light:
    """A point light (shining from position) or a directional one (along direction)."""

    kind: str
    position: tuple = (0.0, 0.0, 0.0)
    direction: tuple = (0.0, -1.0, 0.0)
    colour: tuple = (1.0, 1.0, 1.0)
    intensity: float = 1.0

    def __post_init__(self):
        if self.kind not in ("point", "directional"):
            raise ValueError(f"a light is 'point' or 'directional', not {self.kind!r}")@| Material Camera Light @}

\section{The tests of the foundation}

Every layer above relies on the promises of this chapter without looking
again: that an observer hears every change, in the order it connected,
and that a camera or a light cannot change behind the back of whoever
holds it.  The tests check these promises one by one, with no window, no
GL context and no project, since the foundation needs none of them.

@o tests/test_foundation.py
@{# Tangled from chapters/foundation.w: edit the chapter, not this file.
"""The foundation: signals call their observers in order, and the value types are
frozen and checked."""

import dataclasses

import pytest

from qde.foundation import Camera, Light, Material, Signal


@<Test that a signal calls its observers in order and once each@>


@<Test that an emission survives changes to its observers and passes on errors@>


@<Test that the value types are frozen and a light has one of two kinds@>@}

The first tests hold the signal to its contract: observers are called in
the order in which they connected, with the arguments of the emission;
one that disconnected is not called again, and disconnecting it twice is
an error, as is connecting it twice.  An editor panel that was closed
and still heard the model would draw into a dead widget; one connected
twice would do each piece of work twice.

@d Test that a signal calls its observers in order and once each
@{def test_a_signal_calls_its_observers_in_order_with_the_arguments():
    signal, calls = Signal(), []
    signal.connect(lambda *args: calls.append(("first", args)))
    signal.connect(lambda *args: calls.append(("second", args)))
    signal.emit(1, "two")
    assert calls == [("first", (1, "two")), ("second", (1, "two"))]


def test_a_disconnected_observer_is_no_longer_called():
    signal, calls = Signal(), []
    observer = signal.connect(calls.append)
    signal.emit(1)
    signal.disconnect(observer)
    signal.emit(2)
    assert calls == [1]
    with pytest.raises(ValueError):
        signal.disconnect(observer)


def test_connecting_an_observer_twice_is_refused():
    signal = Signal()
    observer = signal.connect(print)
    with pytest.raises(ValueError, match="already connected"):
        signal.connect(observer)@}

The two details of the emission are tested next.  An observer that
disconnects itself while the signal is being emitted does not disturb
the others (the emission works from a snapshot of the list), and an
exception in an observer reaches the code that emitted the signal
instead of vanishing, so that a failing observer is seen where it fails.

@d Test that an emission survives changes to its observers and passes on errors
@{def test_an_observer_may_disconnect_itself_while_the_signal_is_emitted():
    signal, calls = Signal(), []

    def once(value):
        calls.append(("once", value))
        signal.disconnect(once)
    signal.connect(once)
    signal.connect(lambda value: calls.append(("always", value)))
    signal.emit(1)
    signal.emit(2)
    assert calls == [("once", 1), ("always", 1), ("always", 2)]


def test_an_exception_in_an_observer_is_not_swallowed():
    signal = Signal()
    signal.connect(lambda: 1 / 0)
    with pytest.raises(ZeroDivisionError):
        signal.emit()@}

The value types are frozen: assigning to a field of a camera raises,
so a camera handed to the renderer is the camera it draws.  Their
defaults are the ones the prose above gives, and a light is a point
light or a directional one and nothing else: a misspelt kind is refused
when the light is made, not when the renderer meets it.

@d Test that the value types are frozen and a light has one of two kinds
@{def test_value_types_are_frozen_and_have_useful_defaults():
    camera = Camera()
    assert camera.target == (0.0, 0.0, 0.0) and camera.fov_degrees == 45.0
    assert Material().colour == (0.8, 0.8, 0.8)
    with pytest.raises(dataclasses.FrozenInstanceError):
        camera.fov_degrees = 60.0
    assert Light("directional", direction=(0.0, -1.0, 0.0)) == Light("directional")


def test_a_light_is_either_a_point_or_a_directional_light():
    assert Light("point", position=(1.0, 2.0, 3.0)).position == (1.0, 2.0, 3.0)
    with pytest.raises(ValueError, match="'point' or 'directional'"):
        Light("spot")@}
