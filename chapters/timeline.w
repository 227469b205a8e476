\chapter{The time line and animated parameters}
\label{chap:timeline}

So far a QDE scene stands still: the renderer takes a time, but no value
depends on it.  The 2017 design makes an animation from two ideas.  A
\emph{time line} composes a film from scenes that follow one another, each
shown for a while; and any parameter of a node may change with time along a
\emph{curve} of keys, the F-curves of Blender and the animated parameters
of TiXL.  The curves themselves are the subject of
chapter~\ref{chap:curves}.  This chapter puts them on the nodes, keeps the
time line, stores both in the project file, and evaluates a film, frame by
frame, into the values that the renderer already takes.  All of it is
domain: pure Python, tested without a window.

Three rules shape the design.  \emph{Times are seconds}, as floats; a frame
number is derived from a time and a frame rate where it is shown or
rendered, and never stored, so that changing the frame rate of a film moves
nothing in it.  \emph{Playing recompiles nothing}: an animation changes
values, never the graph's shape, so a frame is a new binding of the same
topology (section~\ref{sec:binding}).  And \emph{animation costs only what
it animates}: where the renderer compiles values as constants, in the player
and on the command line, the parameters that no curve reaches stay
constants, and only those that change are read from uniforms.

\section{Clips on a time line}
\label{sec:timeline}

A \emph{clip} shows one scene from a start time for a duration.  Its
interval is half-open, $[s, s + d)$, so that two clips that meet at a time
$t$ do not both claim it: $t$ belongs to the later one.  A clip also has an
\emph{offset} into the scene's own time, so that a scene can be entered in
the middle of its motion.  At time $t$ of the film a clip shows its scene at
the \emph{local time}
\begin{equation}
  \tau(t) = t - s + o .
  \label{eq:local-time}
\end{equation}

@o qde/model/timeline.py
@{# Tangled from chapters/timeline.w: edit the chapter, not this file.
"""The time line: clips that show scenes one after another, a tempo, a loop range."""

@<Import for the time line of a project@>


class TimelineError(ValueError):
    """A change of the time line that is refused; nothing was changed."""


@<A clip shows one scene for a while@>


@<A tempo counts time in bars and beats@>


@<Hold the time line of a project@>


@<Check that a number of the time line is finite@>@| TimelineError @}

@d A clip shows one scene for a while
@{@@dataclass(frozen=True)
class Clip:
    """Scene from start (seconds) for duration, at scene time offset at its start."""

    scene: object
    start: float
    duration: float
    offset: float = 0.0

    def __post_init__(self):
        _finite("a clip's start", self.start)
        _finite("a clip's duration", self.duration)
        _finite("a clip's offset", self.offset)
        if self.start < 0.0:
            raise TimelineError(f"a clip starts at 0 s or later, not {self.start} s")
        if self.duration <= 0.0:
            raise TimelineError(f"a clip lasts longer than 0 s, not {self.duration} s")

    @@property
    def end(self):
        """The first time after the clip."""
        return self.start + self.duration

    def contains(self, time):
        """True when the clip shows its scene at time: start <= time < end."""
        return self.start <= time < self.end

    def local_time(self, time):
        """The scene's own time at time of the film."""
        return time - self.start + self.offset@| Clip @}

A film is cut to music more often than not, and a musician counts in bars
and beats.  A \emph{tempo} of $b$ beats per minute with $n$ beats to the bar
gives a beat of $60/b$ seconds and a bar of $60n/b$.  Time $t$ lies in beat
$\lfloor t b / 60 \rfloor$, counted from zero; the position shown to a user
counts bars and beats from one, as musicians do: at 120 beats per minute in
4/4, $t = 2.75$\,s is bar~2, beat~2 and half of it.  Snapping rounds a time
to the nearest beat or bar.

@d A tempo counts time in bars and beats
@{@@dataclass(frozen=True)
class Tempo:
    """bpm beats per minute, beats_per_bar beats to the bar."""

    bpm: float
    beats_per_bar: int = 4

    def __post_init__(self):
        _finite("a tempo", self.bpm)
        if self.bpm <= 0.0:
            raise TimelineError(f"a tempo is more than 0 beats per minute, not {self.bpm}")
        if not isinstance(self.beats_per_bar, int) or self.beats_per_bar < 1:
            raise TimelineError(f"a bar has 1 or more beats, not {self.beats_per_bar!r}")

    @@property
    def beat(self):
        """The length of a beat in seconds."""
        return 60.0 / self.bpm

    @@property
    def bar(self):
        """The length of a bar in seconds."""
        return self.beat * self.beats_per_bar

    def position(self, time):
        """(bar, beat, fraction of the beat) at time; bars and beats count from 1."""
        beats = time / self.beat
        whole = math.floor(beats + 1e-9)
        bar, beat = divmod(whole, self.beats_per_bar)
        return bar + 1, beat + 1, max(0.0, beats - whole)

    def snap(self, time, unit="beat"):
        """time rounded to the nearest beat or bar."""
        length = {"beat": self.beat, "bar": self.bar}[unit]
        return round(time / length) * length@| Tempo @}

The time line of a project has one track.  Only one scene is seen at a
time, so a second track could only hide the first; what a second track is
for in a video editor, a cross-fade, is a matter of post-processing.  The
clips are kept in the order of their start times, and none overlaps another:
a clip that would is refused with the reason, which names both clips.  A
gap between clips is allowed and shows black.  The time line also keeps the
film's frame rate, its tempo, if it has one, and a loop range for playback,
if one is set; each change is announced by the signal \texttt{changed}.

@d Hold the time line of a project
@{class Timeline:
    """The clips of a film on one track, in time order, with fps, tempo and loop."""

    def __init__(self, clips=(), fps=30.0, tempo=None, loop=None):
        self._clips = []
        self.fps, self.tempo, self.loop = 30.0, None, None
        self.changed = Signal()
        self.set_fps(fps)
        self.set_tempo(tempo)
        self.set_loop(loop)
        for clip in clips:
            self.add(clip)

    @@property
    def clips(self):
        """The clips, by start time."""
        return tuple(self._clips)

    @@property
    def length(self):
        """The end of the last clip; 0 s for an empty time line."""
        return max((clip.end for clip in self._clips), default=0.0)

    @<Find the clip that shows a time@>

    @<Refuse a clip that overlaps another@>

    @<Add, remove and replace clips@>

    @<Set the frame rate, the tempo and the loop range@>@| Timeline @}

Since the clips are ordered and do not overlap, the clip that shows time
$t$ is the last one that starts at or before $t$, if $t$ falls before its
end; a bisection finds it.

@d Find the clip that shows a time
@{def clip_at(self, time):
    """The clip that shows time, or None in a gap or outside the film."""
    index = bisect.bisect_right([clip.start for clip in self._clips], time) - 1
    if index >= 0 and self._clips[index].contains(time):
        return self._clips[index]
    return None@| clip_at @}

@d Refuse a clip that overlaps another
@{def refusal(self, clip, ignoring=None):
    """Why clip cannot join the time line (ignoring one clip, which it replaces);
    None when it can."""
    for other in self._clips:
        if other is not ignoring and clip.start < other.end and other.start < clip.end:
            return (f"{_named(clip)} would overlap {_named(other)}")
    return None@}

Every change goes through \texttt{refusal} first, so that a refused change
leaves the time line as it was.  Deleting a scene takes its clips with it;
\texttt{without\_scene} says where they stood, so that an undo can put them
back (section~\ref{sec:animation-commands}).

@d Add, remove and replace clips
@{def add(self, clip):
    """Put clip on the time line; TimelineError if it would overlap another."""
    self._check(clip)
    bisect.insort(self._clips, clip, key=lambda c: c.start)
    self.changed.emit()

def remove(self, clip):
    """Take clip, which the time line holds, off it."""
    self._clips.remove(self._own(clip))
    self.changed.emit()

def replace(self, old, new):
    """Put new where old was (a move or a trim); refused if new would overlap."""
    self._check(new, self._own(old))
    self._clips.remove(old)
    bisect.insort(self._clips, new, key=lambda c: c.start)
    self.changed.emit()

def without_scene(self, scene):
    """Remove every clip of scene; returns the clips removed."""
    removed = [clip for clip in self._clips if clip.scene is scene]
    if removed:
        self._clips = [clip for clip in self._clips if clip.scene is not scene]
        self.changed.emit()
    return removed

def _check(self, clip, ignoring=None):
    if not isinstance(clip, Clip):
        raise TimelineError(f"a time line holds clips, not {shown(clip)}")
    reason = self.refusal(clip, ignoring)
    if reason is not None:
        raise TimelineError(reason)

def _own(self, clip):
    if not any(clip is held for held in self._clips):
        raise TimelineError(f"{_named(clip)} is not on the time line")
    return clip@| without_scene @}

@d Set the frame rate, the tempo and the loop range
@{def set_fps(self, fps):
    """Frames per second for showing and rendering the film."""
    _finite("a frame rate", fps)
    if fps <= 0.0:
        raise TimelineError(f"a frame rate is more than 0 frames per second, not {fps}")
    self.fps = float(fps)
    self.changed.emit()

def set_tempo(self, tempo):
    """A Tempo for bars and beats, or None."""
    if tempo is not None and not isinstance(tempo, Tempo):
        raise TimelineError(f"a tempo is a Tempo or None, not {shown(tempo)}")
    self.tempo = tempo
    self.changed.emit()

def set_loop(self, loop):
    """(start, end) of the range that playback repeats, or None."""
    if loop is not None:
        start, end = loop
        _finite("a loop's start", start)
        _finite("a loop's end", end)
        if not 0.0 <= start < end:
            raise TimelineError(f"a loop range runs forward from 0 s or later, "
                                f"not from {start} s to {end} s")
        loop = (float(start), float(end))
    self.loop = loop
    self.changed.emit()@| set_fps set_tempo set_loop @}

A clip names itself in messages by its scene and its interval.

@d Check that a number of the time line is finite
@{def _finite(what, number):
    if isinstance(number, bool) or not isinstance(number, (int, float)) \
            or not math.isfinite(number):
        raise TimelineError(f"{what} is a finite number of seconds, not {shown(number)}")


def _named(clip):
    name = getattr(clip.scene, "name", clip.scene)
    return f"the clip of {name!r} at {clip.start:g}..{clip.end:g} s"@}

\section{Animated parameters}
\label{sec:animated-inputs}

Any parameter of a number or vector type may carry curves; a Boolean or a
choice cannot, because there is nothing between two of its values.  A whole
number can: its curve is rounded, which makes the count of a repetition
step from one value to the next.  A vector animates \emph{per component},
each with a curve of its own or none, as in Blender: a curve view then
edits scalar curves with scalar tangent handles, a camera can rise without
its other coordinates being keyed, and the monotone interpolation of
chapter~\ref{chap:curves}, which is defined for numbers, needs no vector
form.  Keying an input in the editor keys all of its components at once,
so a user who thinks of a position as one value still gets one.

A node keeps its curves beside its values: for each animated input a tuple
with one curve, or \texttt{None}, per component.  Its value at a scene time
takes each animated component from its curve and the others from the
stored value, and then keeps it in the parameter's range, since a B\'ezier
curve may leave the range its keys lie in.  A direction whose curves pass
through zero length, where it has no meaning, takes the stored value for
that instant.  The stored value stays what it
was; it is what the input shows where it is not animated, and what it goes
back to when its curves are removed.

@d Read a node's values at a scene time
@{@@property
def curves(self):
    """The curves of the animated inputs: name -> (Curve or None per component)."""
    return dict(self._curves)

def value_at(self, name, time):
    """The value of the parameter called name at scene time time."""
    value, curves = self._values[name], self._curves.get(name)
    if curves is None:
        return value
    entry = self.definition.input(name)
    parts = value if isinstance(value, tuple) else (value,)
    parts = [_in_range(entry, curve.value(time) if curve else part)
             for curve, part in zip(curves, parts)]
    if entry.type == "int":
        return int(round(parts[0]))
    if entry.direction and not math.fsum(part * part for part in parts) > 1e-12:
        return value
    return tuple(parts) if isinstance(value, tuple) else parts[0]

def values_at(self, time):
    """Every parameter's value at scene time time, name -> value."""
    return {name: self.value_at(name, time) for name in self._values}@| value_at values_at @}

@d Keep an animated value in its parameter's range
@{ANIMATABLE_TYPES = ("float", "int", "vec2", "vec3", "vec4", "colour")


def _in_range(entry, number):
    low = -math.inf if entry.minimum is None else entry.minimum
    high = math.inf if entry.maximum is None else entry.maximum
    return min(max(number, low), high)@| ANIMATABLE_TYPES @}

The graph gives an input a curve, or takes it away, like any other change:
it checks what it is given and announces a change of kind
\texttt{curve}, which is not one of topology.  A node may also arrive with
its curves, from a file, a paste or an undo.

@d Give a component of an input a curve
@{def set_curve(self, node_id, name, component, curve):
    """Animate component of the parameter called name along curve; None: stop."""
    node = self.node(node_id)
    curves = self._checked_curves(node_id, node.definition,
                                  {**node._curves, name: _with_component(
                                      node, name, component, curve)})
    if curves != node._curves:
        node._curves = curves
        self.changed.emit(GraphChange("curve", node_id, input=name))

def _checked_curves(self, node_id, definition, curves):
    checked = {}
    for name, parts in (curves or {}).items():
        entry = _animatable(node_id, definition, name)
        parts = tuple(parts)
        if len(parts) != entry.size or not all(
                part is None or isinstance(part, Curve) for part in parts):
            raise GraphError(f"{node_id}.{name}: expected {entry.size} curves or "
                             f"None, got {shown(parts)}")
        if any(parts):
            checked[name] = parts
    return checked@| set_curve @}

@d Replace one component's curve of a node's input
@{def _animatable(node_id, definition, name):
    entry = next((e for e in definition.parameters if e.name == name), None)
    if entry is None or entry.type not in ANIMATABLE_TYPES:
        raise GraphError(f"{node_id}.{name}: only number and vector parameters of "
                         f"node type '{definition.id}' can be animated")
    return entry


def _with_component(node, name, component, curve):
    size = _animatable(node.id, node.definition, name).size
    if not isinstance(component, int) or not 0 <= component < size:
        raise GraphError(f"{node.id}.{name} has components 0..{size - 1}, "
                         f"not {shown(component)}")
    parts = list(node._curves.get(name, (None,) * size))
    parts[component] = curve
    return tuple(parts)@}


\section{The project file, version 2}
\label{sec:project-file-2}

The time line and the curves make a new version of the project file.  The
time line is one more field at the top; the curves of a node are a field
\texttt{animation} beside its \texttt{inputs}, with a list of curves per
animated input, one per component, \texttt{null} for a component without
one:
\begin{verbatim}
{"version": 2,
 "timeline": {"fps": 30, "tempo": {"bpm": 120, "beats_per_bar": 4},
              "loop": null,
              "clips": [{"scene": "Intro", "start": 0, "duration": 6,
                         "offset": 0}]},
 "scenes": [{"name": "Intro", "parent": null, "nodes": [
   {"id": "ball", "type": "sphere", "position": [0, 0],
    "inputs": {"radius": 1.0},
    "animation": {"radius": [
      {"keys": [{"time": 0, "value": 1, "interpolation": "smooth"},
                {"time": 2, "value": 1.5, "interpolation": "bezier",
                 "right": [0.5, 0]},
                {"time": 4, "value": 1, "interpolation": "linear"}],
       "before": "hold", "after": "cycle"}]}}],
   "connections": []}]}
\end{verbatim}
A clip names its scene, which must exist.  A key's handles are written only
where they were set.  A file of version~1 still opens: it has no time line,
and it gets the one a new project has, its root scene for ten seconds, so
that the player can play any file.  Saving always writes version~2.

@d Make the time line that a project has when its file has none
@{DEFAULT_DURATION = 10.0


def first_timeline(scenes):
    """The time line of a new project: the root scene for DEFAULT_DURATION seconds."""
    return Timeline([Clip(scenes.root, 0.0, DEFAULT_DURATION)])@| first_timeline DEFAULT_DURATION @}

@d Write the time line of a project
@{def timeline_document(timeline):
    """The time line as the JSON value of a project file."""
    tempo = timeline.tempo
    return {"fps": timeline.fps,
            "tempo": tempo and {"bpm": tempo.bpm, "beats_per_bar": tempo.beats_per_bar},
            "loop": list(timeline.loop) if timeline.loop else None,
            "clips": [{"scene": clip.scene.name, "start": clip.start,
                       "duration": clip.duration, "offset": clip.offset}
                      for clip in timeline.clips]}


def curves_document(node):
    """The animation field of a node: name -> [curve or None per component]."""
    return {name: [part and curve_document(part) for part in parts]
            for name, parts in node.curves.items()}


def curve_document(curve):
    """A curve as the JSON value of a project file."""
    keys = [{"time": key.time, "value": key.value, "interpolation": key.interpolation,
             **{side: list(handle) for side, handle in
                (("left", key.left), ("right", key.right)) if handle is not None}}
            for key in curve.keys]
    return {"keys": keys, "before": curve.before, "after": curve.after}@| timeline_document curves_document curve_document @}

Reading checks every number where it stands.  A clip that overlaps another
is refused by the time line itself, and its reason is reported at the
clip's place; so are a NaN time, keys out of order and an unknown
interpolation:
\begin{quote}\raggedright
\texttt{film.json: scenes[0].nodes[3].animation.radius[0].keys[2].time:
keys out of order (2.0 after 3.0)}
\end{quote}

@d Read the time line of a project
@{def read_timeline(located, scenes):
    """The time line of a located project file's timeline field."""
    located.only("fps", "tempo", "loop", "clips")
    tempo, loop = located.field("tempo", None), located.field("loop", None)
    try:
        timeline = Timeline(fps=located.field("fps", 30.0).number())
        if tempo.value is not None:
            tempo.only("bpm", "beats_per_bar")
            count = tempo.field("beats_per_bar", 4)
            timeline.set_tempo(Tempo(tempo.field("bpm").number(),
                                     count.check(_whole_number)))
        if loop.value is not None:
            timeline.set_loop(tuple(end.number() for end in loop.items()))
    except TimelineError as error:
        located.fail(str(error))
    for item in located.field("clips", []).items():
        item.only("scene", "start", "duration", "offset")
        try:
            timeline.add(Clip(scenes.find(item.field("scene").text()),
                              *(item.field(k, 0.0).number()
                                for k in ("start", "duration", "offset"))))
        except (SceneError, TimelineError) as error:
            item.fail(str(error))
    return timeline


def _whole_number(value):
    if isinstance(value, bool) or not isinstance(value, int):
        raise ValueError(f"expected a whole number, got {shown(value)}")
    return value@| read_timeline @}

@d Read the curves of a node
@{def read_curves(located, definition):
    """The curves of a located animation field: name -> (Curve or None, ...)."""
    curves = {}
    for name, parts in located.entries():
        if name not in (entry.name for entry in definition.parameters):
            parts.fail(f"node type '{definition.id}' has no parameter '{name}'")
        curves[name] = tuple(None if part.value is None else read_curve(part)
                             for part in parts.items())
    return curves


def read_curve(located):
    """The Curve of a located curve document."""
    located.only("keys", "before", "after")
    keys, previous = [], None
    for item in located.field("keys").items():
        item.only("time", "value", "interpolation", "left", "right")
        time = item.field("time").number()
        if previous is not None and time <= previous:
            item.field("time").fail(f"keys out of order ({time} after {previous})")
        previous = time
        handles = {side: tuple(x.number() for x in item.field(side).items())
                   for side in ("left", "right")
                   if item.field(side, None).value is not None}
        try:
            keys.append(Key(time, item.field("value").number(),
                            item.field("interpolation", "smooth").value, **handles))
        except (CurveError, TypeError) as error:
            item.fail(str(error))
    try:
        return Curve(tuple(keys), located.field("before", "hold").value,
                     located.field("after", "hold").value)
    except CurveError as error:
        located.fail(str(error))@| read_curves read_curve @}

\section{Evaluating a film}
\label{sec:film}

Animation is evaluated on the CPU, once per frame: binding a topology at a
scene time (section~\ref{sec:binding}) reads every parameter through
\texttt{value\_at}, so that the parameters, materials, camera and lights
of the compiled scene are those of that time.  Nothing of this touches the
GLSL, so the renderer only uploads new uniform values, whatever the curves
do.

Where the renderer compiles values as constants, it must know which of
them change.  A compiled scene therefore lists its \emph{live} slots: those
of an animated input, the Lipschitz factor of a node with any animated
input (it is computed from the node's values), the derived values of a
node with an animated input at or below it (they are computed from its
values and from the boxes of its inputs), and the slots that hold a
frame origin of the folded nodes (section~\ref{sec:origin}) when a
translation above them moves, or the origin itself does, which is the
case when the map follows an animated camera.  The walk follows the same
order as the binding of the frames; it reads only which inputs have curves,
not their values, so the answer is the same at every time, and the program
that keeps the live slots as uniforms serves the whole film.

@d Find the parameter slots that an animation changes
@{def live_slots(self, graph, moving_origin=False, editing=frozenset()):
    """The parameter slots whose values may change with time: those of animated
    inputs and those derived from them (with moving_origin, from the origin too); all
    inputs of the nodes in `editing` count as animated."""
    live, below = set(), {}
    for reached in self.nodes:
        animated = graph.node(reached.node_id).curves
        if reached.node_id in editing:
            animated = set(reached.slots)
        below[reached.function] = bool(animated) or any(
            below.get(function, False) for function in reached.calls.values())
        for name, (first, entry) in reached.slots.items():
            if entry is None:
                changes = bool(animated)
            elif isinstance(entry, Derived):
                changes = below[reached.function]
            else:
                changes = name in animated
            if changes:
                live.update(range(first, first + (entry.size if entry else 1)))
    frames, moves = {self.sink: moving_origin}, {}
    for fold in self.folds:
        frames[fold.node_id] = frames[fold.caller] or moves.get(fold.caller, False)
        if fold.move is not None:
            moves[fold.node_id] = (fold.node_id in editing
                                   or fold.move in graph.node(fold.node_id).curves)
            if not fold.carries and (frames[fold.node_id] or moves[fold.node_id]):
                live.update(range(fold.slot, fold.slot + 3))
    for unfolding in self.unfoldings:
        if frames[unfolding.caller]:
            live.update(range(unfolding.slot, unfolding.slot + 3))
    @<Mark the boxes of skipped inputs live where they change@>
    return tuple(sorted(live))@}

The editor binds its scene at the playhead.  Its compiler keeps the time
and binds again when it moves; what the renderer needs is then, as for any
change of a value, new uniforms.

@d Follow the playhead of the editor
@{def set_time(self, time):
    """Bind the scene at scene time time from now on."""
    if time != self._time:
        self._time = time
        self._bind()@}

The editor edits values as the playhead animates them: while the user drags
a slider of the selected node, its values change from frame to frame.  A
renderer with constant parameters (section~\ref{sec:constant-parameters})
would need a program per frame; the live slots are the way out for animated
values, and they are the way out for edited ones too.  The editor names the
nodes it edits, the selected ones, and the compiler binds their inputs as
live, with what derives from them, as if each input had a curve: a value
edit of a selected node then changes only live slots, and the renderer
keeps its program.  The set changes the live slots and nothing else, so a
change of it is reported as a change of values; the renderer goes on
drawing with the program it has until a value that program holds as a
constant changes (sections~\ref{sec:renderer} and~\ref{sec:specialise}).

@d Follow the nodes that the editor edits
@{def set_editing(self, node_ids):
    """Bind the inputs of the nodes node_ids as live slots from now on (the nodes
    the editor edits); ids the scene does not reach are ignored."""
    editing = frozenset(node_ids)
    if editing != self._editing:
        self._editing = editing
        self._bind()@}

A player needs more than one scene.  \texttt{SceneAnimation} compiles a
scene once and binds it at any of its times.  It fixes the origin of the
map at the camera's position at the scene's time zero: a map that followed
an animated camera would move every folded frame with it and make all of
them live, while a fixed origin keeps them constants.  The precision that
the origin is for (section~\ref{sec:origin}) then holds near where the
camera starts, and fades only as far from there as it would without the
origin; the demo's cameras move a few units.

A \texttt{Film} is the time line with the animation of each of its scenes.
At time $t$ it finds the clip, binds the clip's scene at the local time of
equation~(\ref{eq:local-time}), and returns both; in a gap it returns
\texttt{None}, which a player shows as black.

@o qde/compiler/animation.py
@{# Tangled from chapters/timeline.w: edit the chapter, not this file.
"""Animations: scenes bound at their own times, and films made of them."""

from qde.compiler.topology import Topology


class SceneAnimation:
    """A scene compiled once, bound at any scene time with a fixed origin."""

    def __init__(self, scene):
        self.scene = scene
        self._topology = Topology.of(scene.graph)
        self.origin = self._topology.bind(scene.graph, time=0.0).camera.position

    def at(self, time):
        """The compiled scene at scene time time."""
        return self._topology.bind(self.scene.graph, self.origin, time)


class Film:
    """The time line of a project with the animation of every scene on it."""

    def __init__(self, project):
        self.timeline = project.timeline
        self.duration = self.timeline.length
        self.scenes = {}
        for clip in self.timeline.clips:
            if clip.scene not in self.scenes:
                self.scenes[clip.scene] = SceneAnimation(clip.scene)

    def at(self, time):
        """(clip, compiled scene) at time of the film; None where no clip shows."""
        clip = self.timeline.clip_at(time)
        if clip is None:
            return None
        return clip, self.scenes[clip.scene].at(clip.local_time(time))@| SceneAnimation Film @}

\section{Live slots in a constant program}
\label{sec:live-slots}

The renderer of the player compiles the parameter values into the program
(section~\ref{sec:constant-parameters}).  With an animation it keeps the
live slots apart: they are set to zero in the constant array, so that the
array, and with it the program, is the same at every time, and every read
of a live slot, \texttt{qde\_params[$i$]}, becomes a read of a small uniform
array, \texttt{qde\_live[$j$]}, which the renderer uploads every frame.  The
uniform is declared on the line of the constant array, so that the source
map still holds.  The
program key of the renderer holds the constant values and the live slots,
so a film's frames find the program of the first frame, and a scene change
finds the program of the scene, if the renderer has it.

@d Keep the live slots of a constant map as uniforms
@{_PARAMETER_READ = re.compile(r"qde_params\[(\d+)\]")


def constant_values(compiled):
    """The parameter values that a constant program holds: live slots are 0."""
    values = np.array(compiled.parameters, np.float32)
    values[list(compiled.live)] = 0.0
    return values


def with_live_slots(glsl, live):
    """The rest of a map after its declaration of qde_params, with every read of a
    live slot read from qde_live, declared on the declaration's line."""
    if not live:
        return glsl
    index = {slot: place for place, slot in enumerate(live)}
    glsl = _PARAMETER_READ.sub(
        lambda m: f"qde_live[{index[int(m[1])]}]" if int(m[1]) in index else m[0], glsl)
    return f" uniform float qde_live[{len(live)}];" + glsl@| constant_values with_live_slots @}

\section{Commands that animate}
\label{sec:animation-commands}

Every change of an animation is a command of the application layer
(chapter~\ref{chap:application}), so that it is undone like any other.  The
curves need one command only.  \texttt{SetCurves} gives a set of
\emph{channels}, each named by node, input and component, new curves, or
none; the curve view, the dope sheet and the key buttons build the new
curves with the editing methods of chapter~\ref{chap:curves} and hand them
over.  Setting a key, removing one, moving keys, changing an interpolation,
dragging a tangent handle and pasting keys are then all the same command
with different curves, and a drag merges its steps like any other.  If the
graph refuses one channel, those already changed are put back, so that a
refused command changes nothing.

@o qde/app/animation.py
@{# Tangled from chapters/timeline.w: edit the chapter, not this file.
"""The undoable commands of animation: curves of node inputs and clips on the time
line."""

@<Import for the animation commands@>


@<Give channels of nodes new curves, undoably@>


@<Key an input at a time@>


@<Put clips on the time line, move and remove them, undoably@>


@<Change the frame rate, tempo or loop range, undoably@>@}

@d Give channels of nodes new curves, undoably
@{class SetCurves(Command):
    """Give channels (node_id, input, component) new curves; None: not animated."""

    def __init__(self, scene, curves, text, merge_key=None):
        self.scene, self.curves = scene, dict(curves)
        self.text, self.merge_key = text, merge_key
        self._before = None

    def do(self):
        before = {channel: _curve(self.scene.graph, *channel) for channel in self.curves}
        self._set(self.curves)
        if self._before is None:
            self._before = before

    def undo(self):
        self._set(self._before)

    def merge(self, later):
        if later.scene is not self.scene or set(later.curves) != set(self.curves):
            return False
        self.curves = later.curves
        return True

    def _set(self, curves):
        graph, done = self.scene.graph, {}
        try:
            for (node_id, name, component), curve in curves.items():
                done[node_id, name, component] = _curve(graph, node_id, name, component)
                graph.set_curve(node_id, name, component, curve)
        except GraphError:
            for channel, curve in done.items():
                graph.set_curve(*channel, curve)
            raise


def _curve(graph, node_id, name, component):
    parts = graph.node(node_id).curves.get(name, ())
    return parts[component] if 0 <= component < len(parts) else None@| SetCurves @}

A key button keys an input at the playhead with the value it has there;
editing an animated input keys the value typed.  Both key every component,
keep the time, interpolation and handles of a key that stands at that time
already, changing only its value, and
start a component without a curve with a curve of one key.  Removing the
keys at a time removes the curves that lose their last key.

@d Key an input at a time
@{def key_value(scene, node_id, name, value, time, merge_key=None):
    """The command that keys every component of an input at time with value."""
    node = scene.graph.node(node_id)
    parts = value if isinstance(value, (tuple, list)) else (value,)
    curves = node.curves.get(name, (None,) * len(parts))
    changed = {}
    for component, (curve, part) in enumerate(zip(curves, parts)):
        index = curve.index_at(time) if curve else None
        old = curve.keys[index] if index is not None else Key(float(time), 0.0)
        key = dataclasses.replace(old, value=float(part))
        changed[node_id, name, component] = curve.with_key(key) if curve else Curve((key,))
    return SetCurves(scene, changed, f"Key {node_id}.{name}", merge_key)


def key_input(scene, node_id, name, time):
    """The command that keys an input at time with its value there."""
    return key_value(scene, node_id, name,
                     scene.graph.node(node_id).value_at(name, time), time)


def unkey_input(scene, node_id, name, time):
    """The command that removes the keys of an input at time; None if it has none."""
    changed = {}
    for component, curve in enumerate(scene.graph.node(node_id).curves.get(name, ())):
        index = curve.index_at(time) if curve else None
        if index is not None:
            changed[node_id, name, component] = curve.without_keys([index])
    return SetCurves(scene, changed, f"Remove Key {node_id}.{name}") if changed else None@| key_value key_input unkey_input @}

The clips have three commands.  A move or a trim replaces a clip by
another, and the steps of one drag merge: each step replaces the clip that
the step before put in, so the merged command replaces the first by the
last.

@d Put clips on the time line, move and remove them, undoably
@{class AddClip(Command):
    """Put a clip on the time line."""

    def __init__(self, timeline, clip):
        self.timeline, self.clip = timeline, clip
        self.text = f"Add Clip {clip.scene.name}"

    def do(self):
        self.timeline.add(self.clip)

    def undo(self):
        self.timeline.remove(self.clip)


class RemoveClip(AddClip):
    """Take a clip off the time line."""

    def __init__(self, timeline, clip):
        super().__init__(timeline, clip)
        self.text = f"Remove Clip {clip.scene.name}"

    do, undo = AddClip.undo, AddClip.do


class ChangeClip(Command):
    """Replace a clip by a moved or trimmed one."""

    def __init__(self, timeline, old, new, merge_key=None):
        self.timeline, self.old, self.new = timeline, old, new
        self.merge_key = merge_key
        self.text = f"Change Clip {old.scene.name}"

    def do(self):
        self.timeline.replace(self.old, self.new)

    def undo(self):
        self.timeline.replace(self.new, self.old)

    def merge(self, later):
        if later.timeline is not self.timeline or later.old is not self.new:
            return False
        self.new = later.new
        return True@| AddClip RemoveClip ChangeClip @}

@d Change the frame rate, tempo or loop range, undoably
@{_UNCHANGED = object()


class SetTimeline(Command):
    """Give the time line a new frame rate, tempo or loop range (None: no tempo,
    no loop)."""

    def __init__(self, timeline, fps=_UNCHANGED, tempo=_UNCHANGED, loop=_UNCHANGED,
                 merge_key=None):
        self.timeline, self.merge_key = timeline, merge_key
        self.after = {name: value for name, value in
                      (("fps", fps), ("tempo", tempo), ("loop", loop))
                      if value is not _UNCHANGED}
        self.text = "Set " + ", ".join(self.after) if self.after else "Set nothing"
        self._before = None

    def do(self):
        before = {name: getattr(self.timeline, name) for name in self.after}
        self._apply(self.after)
        if self._before is None:
            self._before = before

    def undo(self):
        self._apply(self._before)

    def merge(self, later):
        if later.timeline is not self.timeline or set(later.after) != set(self.after):
            return False
        self.after = later.after
        return True

    def _apply(self, values):
        for name, value in values.items():
            getattr(self.timeline, f"set_{name}")(value)@| SetTimeline @}

Deleting a scene deletes the scenes below it, and the clips of all of them
leave the time line; undo puts them back after the scenes.

@d Take the clips of the deleted scenes off the time line
@{self._clips = []
if self.timeline is not None:
    waiting = [self.scene]
    while waiting:
        below = waiting.pop()
        self._clips += self.timeline.without_scene(below)
        waiting.extend(below.children)@}

The document keeps the playhead, the time of the film that the editor
shows.  It is not part of the project and not undone: moving the playhead
changes nothing of the work.

@d Move the playhead of the document
@{def set_time(self, time):
    """Put the playhead at time (seconds of the film) and tell the views."""
    if time != self.time:
        self.time = float(time)
        self.time_changed.emit(self.time)@}

\section{How the time line and the animation are tested}
\label{sec:timeline-tests}

The tests of this chapter are tangled into \texttt{tests/} of the build
folder with the others.  The first group asks the time line which clip shows
a time and at what local time, at the exact boundaries of clips, in gaps
and outside the film, and checks that refused changes change nothing.

@o tests/test_timeline.py
@{# Tangled from chapters/timeline.w: edit the chapter, not this file.
"""The time line: clips at times, exact boundaries, gaps, refusals and tempo."""

import math

import pytest

from qde.model import Clip, SceneGraph, Tempo, Timeline, TimelineError

SCENES = SceneGraph("Main")
A, B = SCENES.create("A"), SCENES.create("B")


def film():
    """A at [0, 4) entered 1 s into its time, a gap, B at [5, 8)."""
    return Timeline([Clip(B, 5.0, 3.0), Clip(A, 0.0, 4.0, offset=1.0)])


@<Test which clip shows a time@>


@<Test the refusals of the time line and the tempo@>@}

@d Test which clip shows a time
@{@@pytest.mark.parametrize("time, scene, local", [
    (0.0, A, 1.0), (3.999, A, 4.999), (4.0, None, None), (4.5, None, None),
    (5.0, B, 0.0), (7.5, B, 2.5), (8.0, None, None), (-0.1, None, None)])
def test_the_clip_at_a_time_and_its_local_time(time, scene, local):
    clip = film().clip_at(time)
    assert (clip and clip.scene) == scene
    if clip is not None:
        assert clip.local_time(time) == pytest.approx(local)


def test_clips_that_meet_share_no_time():
    timeline = Timeline([Clip(A, 0.0, 2.0), Clip(B, 2.0, 2.0)])
    assert timeline.clip_at(2.0).scene is B
    assert timeline.clip_at(math.nextafter(2.0, 0.0)).scene is A
    assert [c.scene for c in timeline.clips] == [A, B] and timeline.length == 4.0@}

@d Test the refusals of the time line and the tempo
@{def test_an_overlap_is_refused_with_both_clips_named_and_nothing_changes():
    timeline, changes = film(), []
    timeline.changed.connect(lambda: changes.append(1))
    with pytest.raises(TimelineError, match=r"the clip of 'A' at 3\.\.6 s would "
                       r"overlap the clip of 'A' at 0\.\.4 s"):
        timeline.add(Clip(A, 3.0, 3.0))
    first = timeline.clips[0]
    with pytest.raises(TimelineError, match="would overlap the clip of 'B'"):
        timeline.replace(first, Clip(A, 0.0, 5.5))
    assert timeline.clips == film().clips and changes == []
    timeline.replace(first, Clip(A, 0.0, 5.0))
    assert timeline.clip_at(4.5).scene is A and changes == [1]


@@pytest.mark.parametrize("make, message", [
    (lambda: Clip(A, float("nan"), 1.0), "a clip's start is a finite number"),
    (lambda: Clip(A, 0.0, 0.0), "a clip lasts longer than 0 s, not 0.0 s"),
    (lambda: Clip(A, -1.0, 1.0), "a clip starts at 0 s or later"),
    (lambda: Timeline(fps=0), "a frame rate is more than 0"),
    (lambda: Timeline(loop=(3.0, 1.0)), "a loop range runs forward"),
    (lambda: Tempo(0.0), "a tempo is more than 0 beats per minute"),
    (lambda: Tempo(120.0, 0), "a bar has 1 or more beats")])
def test_bad_times_are_refused_with_one_clear_message(make, message):
    with pytest.raises(TimelineError, match=message):
        make()


def test_a_tempo_counts_bars_and_beats_from_one_and_snaps():
    tempo = Tempo(120.0, 4)
    assert (tempo.beat, tempo.bar) == (0.5, 2.0)
    assert tempo.position(0.0) == (1, 1, 0.0)
    assert tempo.position(2.75) == (2, 2, 0.5)
    assert tempo.snap(2.7) == 2.5 and tempo.snap(2.7, "bar") == 2.0
    assert tempo.snap(2.9) == 3.0 and tempo.snap(3.1, "bar") == 4.0  # nearest, not last
    assert Tempo(150.0, 4).position(1.2) == (1, 4, 0.0)


def test_deleting_a_scene_takes_its_clips_off_the_time_line():
    timeline = film()
    assert [c.start for c in timeline.without_scene(A)] == [0.0]
    assert [c.scene for c in timeline.clips] == [B]@}

The second group animates nodes: values at times, ranges, the file of
version~2 and its errors, the upgrade of version~1, and the live slots.

@o tests/test_animation.py
@{# Tangled from chapters/timeline.w: edit the chapter, not this file.
"""Animated inputs: values at times, files of version 2, live slots, films."""

import dataclasses
import json
import re
from pathlib import Path

import numpy
import pytest

import qde
from qde.compiler import Film, SceneAnimation, compile_scene
from qde.model import (Clip, GraphError, NodeLibrary, Project, ProjectError, Timeline,
                       load_project, save_project)
from qde.model.curves import Curve, Key
from qde.model.project import project_document

LIBRARY = NodeLibrary.load()
DEMO = Path(qde.__file__).parent / "projects" / "demo.json"


def ramp(*points, kind="linear"):
    return Curve(tuple(Key(t, v, kind) for t, v in points))


@<Build a small animated project for the tests@>


@<Test the values of animated inputs@>


@<Test the project file of version 2@>


@<Test the live slots and films@>@}

@d Build a small animated project for the tests
@{def animated_project():
    """A sphere whose radius grows, moved by a translation that rises, in Main;
    a still box in Still; the film shows Main for 2 s, then Still."""
    project = Project(LIBRARY)
    main, still = project.scenes.root, project.scenes.create("Still")
    graph = main.graph
    out = graph.add_node(LIBRARY["output"], node_id="out")
    ball = graph.add_node(LIBRARY["sphere"], node_id="ball")
    lift = graph.add_node(LIBRARY["translate"], node_id="lift")
    graph.connect("ball", "lift", "shape")
    graph.connect("lift", "out", "shape")
    graph.set_curve("ball", "radius", 0, ramp((0.0, 0.5), (2.0, 1.5)))
    graph.set_curve("lift", "offset", 1, ramp((0.0, 0.0), (2.0, 1.0), kind="smooth"))
    still.graph.add_node(LIBRARY["output"], node_id="out")
    still.graph.add_node(LIBRARY["box"], node_id="box")
    still.graph.connect("box", "out", "shape")
    project.timeline = Timeline([Clip(main, 0.0, 2.0), Clip(still, 2.0, 1.0)])
    return project, ball, lift@}

@d Test the values of animated inputs
@{def test_an_animated_input_takes_its_value_from_its_curves():
    project, ball, lift = animated_project()
    assert ball.value_at("radius", 1.0) == 1.0 and ball.value("radius") == 1.0
    assert ball.value_at("radius", 0.0) == 0.5 and ball.value_at("radius", 9.0) == 1.5
    assert lift.value_at("offset", 2.0) == (0.0, 1.0, 0.0)
    assert lift.values_at(0.0)["offset"] == (0.0, 0.0, 0.0)


def test_an_animated_value_stays_in_its_range_and_a_whole_number_is_rounded():
    graph = Project(LIBRARY).scenes.root.graph
    ball = graph.add_node(LIBRARY["sphere"], node_id="ball")
    graph.set_curve("ball", "radius", 0, ramp((0.0, 1.0), (1.0, -1.0)))
    assert ball.value_at("radius", 1.0) == LIBRARY["sphere"].input("radius").minimum
    ring = graph.add_node(LIBRARY["polar_repetition"], node_id="ring")
    graph.set_curve("ring", "count", 0, ramp((0.0, 1.0), (1.0, 4.0)))
    assert ring.value_at("count", 0.45) == 2 and ring.value_at("count", 0.55) == 3


@@pytest.mark.parametrize("name, component, curve, message", [
    ("radius", 1, ramp((0, 1)), r"ball\.radius has components 0\.\.0, not 1"),
    ("radius", 0, "fast", r"ball\.radius: expected 1 curves or None"),
    ("size", 0, ramp((0, 1)), r"ball\.size: only number and vector parameters")])
def test_a_bad_curve_is_refused_and_changes_nothing(name, component, curve, message):
    graph = Project(LIBRARY).scenes.root.graph
    ball = graph.add_node(LIBRARY["sphere"], node_id="ball")
    with pytest.raises(GraphError, match=message):
        graph.set_curve("ball", name, component, curve)
    assert ball.curves == {}@}

A file comes back as it was saved, curves and time line included; a file of
version~1 opens with the first time line; and each kind of mistake gets one
message at its place.

@d Test the project file of version 2
@{def test_a_film_comes_back_from_its_file_as_it_was_saved(tmp_path):
    project, _, _ = animated_project()
    path = tmp_path / "film.json"
    save_project(project, path)
    text = path.read_text()
    again = load_project(path, LIBRARY)
    assert json.loads(text)["version"] == 2
    assert project_document(again) == project_document(project)
    assert [c.scene.name for c in again.timeline.clips] == ["Main", "Still"]


def test_a_file_of_version_1_opens_with_its_root_scene_for_ten_seconds(tmp_path):
    path = tmp_path / "old.json"
    path.write_text(json.dumps({"version": 1, "scenes": [{"name": "Main"}]}))
    clips = load_project(path, LIBRARY).timeline.clips
    assert [(c.scene.name, c.start, c.duration) for c in clips] == [("Main", 0, 10)]


CURVE = "scenes[0].nodes[1].animation.radius[0]"
BAD = [
    (lambda d: d["timeline"]["clips"].append(
        {"scene": "Still", "start": 1.5, "duration": 1}),
     "timeline.clips[2]: the clip of 'Still' at 1.5..2.5 s would overlap"),
    (lambda d: d["timeline"]["clips"][0].update(scene="Nowhere"),
     "timeline.clips[0]: no scene called 'Nowhere'"),
    (lambda d: d["timeline"].update(fps="fast"), "timeline.fps: expected a number"),
    (lambda d: _keys(d)[1].update(time=-1.0),
     CURVE + ".keys[1].time: keys out of order (-1.0 after 0.0)"),
    (lambda d: _keys(d)[0].update(time=float("nan")),
     CURVE + ".keys[0].time: expected a finite number within ±3.4e38, got nan"),
    (lambda d: _keys(d)[0].update(interpolation="cubic"),
     CURVE + ": keys[0].interpolation: unknown interpolation 'cubic'"),
    (lambda d: _keys(d)[0].update(speed=2), CURVE + ".keys[0]: unknown field 'speed'"),
]


def _keys(document):
    return document["scenes"][0]["nodes"][1]["animation"]["radius"][0]["keys"]


@@pytest.mark.parametrize("spoil, message", BAD)
def test_a_bad_time_line_or_curve_gets_one_message_at_its_place(tmp_path, spoil,
                                                                  message):
    project, _, _ = animated_project()
    document = project_document(project)
    spoil(document)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(document))
    with pytest.raises(ProjectError, match=re.escape(message)):
        load_project(path, LIBRARY)@}

The live slots are those the curves reach, and no others: binding at two
times changes exactly the live slots, a value that no curve reaches is a
constant, and a film gives each time its clip and the scene at the local
time.  With OpenGL, a frame drawn by the program that keeps the live slots
as uniforms equals the frame of a program with every value constant.

@d Test the live slots and films
@{def test_exactly_the_live_slots_change_with_time():
    project, _, _ = animated_project()
    animation = SceneAnimation(project.scenes.root)
    early, late = animation.at(0.0), animation.at(1.5)
    changed = numpy.flatnonzero(early.parameters != late.parameters)
    assert set(changed) <= set(early.live) and len(changed) > 0
    assert early.live == late.live and early.origin == late.origin
    still = compile_scene(project.scenes.find("Still"))
    assert still.live == ()


def test_the_demo_film_starts_each_scene_at_the_values_of_its_still_picture():
    project = load_project(DEMO, LIBRARY)
    kinds = set()
    for clip in project.timeline.clips:
        for node in clip.scene.graph.nodes:
            assert node.values_at(clip.local_time(clip.start)) == node.values
            kinds.update(key.interpolation for parts in node.curves.values()
                         for curve in parts if curve for key in curve.keys)
    assert kinds == {"constant", "linear", "smooth", "bezier"}
    assert Film(project).duration == 20.0 and len(project.timeline.clips) == 3


def test_a_film_shows_each_clip_at_its_local_time():
    project, _, _ = animated_project()
    film = Film(project)
    clip, compiled = film.at(1.0)
    assert clip.scene.name == "Main" and film.duration == 3.0
    radius = SceneAnimation(project.scenes.root).at(1.0).parameters
    assert numpy.array_equal(compiled.parameters, radius)
    assert film.at(2.0)[0].scene.name == "Still" and film.at(3.0) is None


def test_a_program_with_live_uniforms_draws_what_a_constant_one_draws():
    from qde.render import Renderer, headless_context
    headless_context()
    project, _, _ = animated_project()
    animation = SceneAnimation(project.scenes.root)
    live, constant = Renderer(constant_parameters=True), Renderer(True)
    live.set_scene(animation.at(0.0))
    for time in (0.5, 1.5):
        frame = animation.at(time)
        assert live.set_scene(frame) == "uniforms"
        still = dataclasses.replace(frame, live=())
        constant.set_scene(still)
        drawn, expected = live.render(48, 27), constant.render(48, 27)
        assert numpy.array_equal(drawn.raw, expected.raw)
        assert numpy.abs(drawn.colour - expected.colour).max() <= 1e-6
    assert live.compile_count == 1@}

The third group runs the commands through a document, as the editor does,
and checks that undoing all of them gives back the very file of before.

@o tests/test_animation_commands.py
@{# Tangled from chapters/timeline.w: edit the chapter, not this file.
"""The commands of animation: keys, clips and the time line, undone byte for byte."""

import json

import pytest

from qde.app import Document
from qde.app.animation import (AddClip, ChangeClip, RemoveClip, SetCurves, SetTimeline,
                               key_input, key_value, unkey_input)
from qde.app.commands import DeleteScene
from qde.model import Clip, Curve, GraphError, Key, Tempo, TimelineError
from qde.model.project import project_document


def text(document):
    return json.dumps(project_document(document.project))


@<Test the commands that key inputs@>


@<Test the commands of the time line@>@}

@d Test the commands that key inputs
@{def test_keys_set_and_removed_through_commands_undo_to_the_file_of_before():
    document = Document.new()
    scene, before = document.scene, text(document)
    document.do(key_input(scene, "sphere", "radius", 0.0))
    document.do(key_value(scene, "sphere", "radius", 2.0, 1.0))
    ball = scene.graph.node("sphere")
    assert ball.value_at("radius", 0.5) == pytest.approx(1.5)
    document.do(key_value(scene, "point_light", "position", (0.0, 9.0, 0.0), 1.0))
    assert len(scene.graph.node("point_light").curves["position"]) == 3
    document.do(unkey_input(scene, "sphere", "radius", 1.0))
    assert ball.value_at("radius", 0.5) == 1.0
    assert unkey_input(scene, "sphere", "radius", 7.0) is None
    handled = Curve((Key(0.0, 1.0, "bezier", right=(0.4, 0.2)), Key(2.0, 3.0)))
    document.do(SetCurves(scene, {("sphere", "radius", 0): handled}, "Handles"))
    document.do(key_value(scene, "sphere", "radius", 1.5, 0.0))
    assert ball.curves["radius"][0].keys[0] == Key(0.0, 1.5, "bezier", right=(0.4, 0.2))
    while document.undo():
        pass
    assert text(document) == before


def test_a_drag_of_a_key_is_one_step_and_a_refusal_changes_nothing():
    document = Document.new()
    scene = document.scene
    document.do(key_value(scene, "sphere", "radius", 1.0, 0.0))
    keyed = text(document)
    gesture = document.gesture()
    for value in (1.2, 1.4, 1.6):
        document.do(key_value(scene, "sphere", "radius", value, 0.0, ("drag", gesture)))
    assert scene.graph.node("sphere").value_at("radius", 0.0) == 1.6
    document.undo()
    assert text(document) == keyed
    curve = scene.graph.node("sphere").curves["radius"][0]
    with pytest.raises(GraphError):
        document.do(SetCurves(scene, {("sphere", "radius", 0): None,
                                      ("sphere", "radius", 5): curve}, "Bad"))
    assert text(document) == keyed@}

@d Test the commands of the time line
@{def test_clips_are_added_moved_removed_and_put_back():
    document = Document.new()
    timeline, root = document.project.timeline, document.project.scenes.root
    before = text(document)
    intro = document.project.scenes.create("Intro")
    second = Clip(intro, 10.0, 5.0)
    document.do(AddClip(timeline, second))
    with pytest.raises(TimelineError, match="would overlap"):
        document.do(AddClip(timeline, Clip(intro, 12.0, 5.0)))
    gesture, clip = document.gesture(), second
    for start in (11.0, 12.0, 13.0):
        moved = Clip(intro, start, 5.0)
        document.do(ChangeClip(timeline, clip, moved, ("clip", gesture)))
        clip = moved
    assert timeline.clip_at(17.5).scene is intro
    document.undo()
    assert timeline.clips[-1] is second
    document.do(RemoveClip(timeline, timeline.clips[0]))
    document.do(SetTimeline(timeline, fps=24.0, tempo=Tempo(90.0), loop=(1.0, 2.0)))
    assert (timeline.fps, timeline.loop) == (24.0, (1.0, 2.0))
    document.do(DeleteScene(document.project.scenes, intro, timeline))
    assert timeline.clips == ()
    while document.undo():
        pass
    document.project.scenes.delete(intro)
    assert text(document) == before and timeline.clips[0].scene is root


def test_the_playhead_moves_without_a_step_in_the_history():
    document, times = Document.new(), []
    document.time_changed.connect(times.append)
    document.set_time(2.5)
    document.set_time(2.5)
    assert times == [2.5] and not document.modified@}
