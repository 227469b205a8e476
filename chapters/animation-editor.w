\chapter{The animation editor}
\label{chap:animation-editor}

With a time line and curves in the model, a project is a film, and the
editor needs panels to make one.  Four are new, and each answers one
question of the user.  The \emph{time line} says what is shown when: the
clips of the track, one box per clip, named by its scene, with a ruler, a
playhead and a loop range.  The \emph{key buttons} beside the parameters
say whether a value moves and set or remove its keys.  The \emph{dope
sheet} says when the selected node's values change: one row per animated
channel, one diamond per key.  The \emph{curve view} says how one channel
changes between its keys, and lets the user shape the curve with the
tangent handles of Bézier keys.  The picture below is the editor with the
demo film open, taken by \texttt{make pdf}.

\begin{center}
\includegraphics[width=\textwidth]{animation-editor.png}\\
\small The editor with the demo film: the time line with its clips and a
loop range over the clip under the playhead (bottom), the dope sheet of
the selected node (bottom left) and the curve view of one of its
channels, with the tangent handles of its keys (bottom right).
\end{center}

The panels keep the rule of the application layer
(chapter~\ref{chap:application}): a view never changes the model.  Every
edit is a command handed to \texttt{document.do}: a clip is added, removed
or changed by \texttt{AddClip}, \texttt{RemoveClip} and
\texttt{ChangeClip}, the loop range by \texttt{SetTimeline}, and every
edit of keys, whatever its kind, by one \texttt{SetCurves} that names the
new curves of the channels it touches.  A drag is one undo step: each of
its steps is a command computed from the state at the press, and all carry
the merge key of one gesture of the document (section~\ref{sec:history}).
The playhead is not part of the project: it is the document's
\texttt{time}, set with \texttt{Document.set\_time}, like the current
scene, and moving it is no undo step.

The panels follow the conventions that users of animation programs bring
along, those of Blender's animation editors \cite{blender-animation}:
diamonds for keys, a dope sheet of channels and a graph of one channel
with tangent handles, keys set with a button beside the value, Space to
play, the arrows to step frames.

The arithmetic of the panels, which time a pixel shows, where the ruler
has its ticks, which frame comes next, is kept in a module without Qt,
\texttt{qde.editor.timing}, and tested without a window, as the style of
QDE asks for pure maths (the widgets only draw and forward input).

\section{Time and pixels}
\label{sec:time-axis}

Each panel of this chapter draws time from left to right, and the curve
view draws values from bottom to top.  Both are the same map, an
\emph{axis}: a value $v$ is drawn at the pixel
\begin{equation}
  p(v) = p_0 + (v - v_0)\,s, \qquad v(p) = v_0 + \frac{p - p_0}{s},
  \label{eq:axis}
\end{equation}
where $v_0$ is the value at the pixel $p_0$ and $s$ the pixels per unit
(negative for the value axis, since pixels grow downwards).  Zooming by a
factor $f$ about the pixel $q$ keeps the value under $q$ where it is:
$s' = f s$ and $v_0' = v(q) - (q - p_0)/s'$.  Framing the values from
$a$ to $b$ into the pixels from $P$ to $Q$ gives $s = (Q - P)/(b - a)$
and $v_0 = a$ at $p_0 = P$; an empty range ($a = b$) is widened by one
unit, so that a single key is framed too.

@o qde/editor/timing.py
@{# Tangled from chapters/animation-editor.w: edit the chapter, not this file.
"""The arithmetic of the time panels, without Qt: axes, ruler ticks, frames,
playback and the scene time at the playhead."""

@<Import for the timing module@>


@<Map values to pixels and back on an axis@>


@<Choose the ticks of a ruler@>


@<Name a time in seconds, frames or bars@>


@<Step the playhead by frames and find the neighbouring key@>


@<Wrap the playback time into the loop range@>


@<Say which part of a clip a pixel is on, and change a clip by a drag@>


@<Find the scene time at the playhead@>


@<Find the curves of the selected node@>


@<Say where an input's keys are from the playhead@>@}

@d Map values to pixels and back on an axis
@{@@dataclasses.dataclass(frozen=True)
class Axis:
    """Values drawn at pixels: pixel(v) = offset + (v - start) * scale."""

    start: float = 0.0
    scale: float = 100.0
    offset: float = 0.0

    def pixel(self, value):
        """The pixel at which value is drawn."""
        return self.offset + (value - self.start) * self.scale

    def value(self, pixel):
        """The value drawn at pixel."""
        return self.start + (pixel - self.offset) / self.scale

    def zoomed(self, factor, pixel):
        """The axis zoomed by factor, keeping the value at pixel in place."""
        scale = self.scale * factor
        return Axis(self.value(pixel) - (pixel - self.offset) / scale, scale,
                    self.offset)

    def panned(self, pixels):
        """The axis moved so that what was at pixel p is at p + pixels."""
        return Axis(self.start - pixels / self.scale, self.scale, self.offset)

    @@staticmethod
    def framing(low, high, first, last):
        """The axis that draws values low..high at the pixels first..last."""
        if high - low < 1e-9:
            low, high = low - 0.5, high + 0.5
        return Axis(low, (last - first) / (high - low), first)@| Axis @}

\subsection{The ruler}

A ruler shows its labelled ticks at a \emph{round} step, the least one
that leaves at least a label's width, about 70 pixels, between two
labels, and unlabelled minor ticks between them.  What is round depends
on the unit the user chose.  In seconds the steps are 1, 2 and 5 times a
power of ten, with five, four and five minor ticks; in frames they are
the same numbers of whole frames, never less than one; in bars they are
one beat, then one bar and its doublings, 2, 4, 8 bars and so on, with a
minor tick at every beat.  A tick's time is computed from its number $i$,
$t_i = i\,\Delta$, never by adding steps, so that ticks far out stay on
the grid.

@d Choose the ticks of a ruler
@{Tick = collections.namedtuple("Tick", "time label major")


def ruler_ticks(axis, width, unit="seconds", fps=30.0, beat=None, beats_per_bar=4,
                spacing=70.0):
    """The ticks of a ruler over the pixels 0..width: labelled ones at a round
    step at least spacing pixels apart, minor ones between them."""
    step, minor, name = _ruler_step(axis.scale, unit, fps, beat, beats_per_bar,
                                    spacing)
    low, high = sorted((axis.value(0.0), axis.value(float(width))))
    ticks = []
    first, last = math.ceil(low / minor - 1e-9), math.floor(high / minor + 1e-9)
    for i in range(first, last + 1):
        time = i * minor
        major = abs(time / step - round(time / step)) < 1e-6
        ticks.append(Tick(time, name(time) if major else "", major))
    return ticks


@<Choose a round step of the ruler for its unit@>@| Tick ruler_ticks @}

The step and the names of its ticks are chosen together, per unit.  In
bars the names are the 1-based bar, followed by the beat where the step
is shorter than a bar, as a musician counts: \texttt{3} and \texttt{3.2}.

@d Choose a round step of the ruler for its unit
@{def _ruler_step(scale, unit, fps, beat, beats_per_bar, spacing):
    """(labelled step, minor step, name of a time) in seconds."""
    least = spacing / abs(scale)
    if unit == "bars" and beat:
        bar = beat * beats_per_bar
        step = beat if beat >= least else bar * 2 ** max(0, math.ceil(
            math.log2(least / bar)))
        beats = lambda t: round(t / beat)  # noqa: E731
        if step < bar:
            return step, step, lambda t: (f"{beats(t) // beats_per_bar + 1}."
                                          f"{beats(t) % beats_per_bar + 1}")
        return (step, beat if step <= bar else max(bar, step / 4),
                lambda t: f"{beats(t) // beats_per_bar + 1}")
    if unit == "frames":
        frames, parts = _round_step(max(1.0, least * fps))
        minor = frames / parts if frames / parts >= 1 else frames
        return frames / fps, minor / fps, lambda t: f"{round(t * fps)}"
    step, parts = _round_step(least)
    decimals = max(0, -math.floor(math.log10(step) + 1e-9))
    return step, step / parts, lambda t: f"{t:.{decimals}f}"


def _round_step(least):
    """The least of 1, 2, 5 times a power of ten that is at least least, with its
    number of minor parts."""
    power = 10.0 ** math.floor(math.log10(least))
    for mantissa, parts in ((1, 5), (2, 4), (5, 5), (10, 5)):
        if mantissa * power >= least * (1 - 1e-9):
            return mantissa * power, parts@}

The transport shows the playhead's time in the unit of the ruler: seconds
with two decimals, the frame number, or bar, beat and the hundredths of
the beat.

@d Name a time in seconds, frames or bars
@{def time_text(time, unit="seconds", fps=30.0, beat=None, beats_per_bar=4):
    """The time as the transport shows it in unit."""
    if unit == "frames":
        return f"frame {round(time * fps)}"
    if unit == "bars" and beat:
        bar, count, fraction = Tempo(60.0 / beat, beats_per_bar).position(time)
        return f"bar {bar} beat {count}.{min(99, round(fraction * 100)):02d}"
    return f"{time:.2f} s"@| time_text @}

\section{The playhead}
\label{sec:playhead}

The arrow keys move the playhead by one frame.  Frames are not stored
(the time line's times are seconds), so a step goes to the next frame
\emph{boundary}: from a time $t$ at $f$ frames a second, the frame
$n = tf$ (a fraction between two frames) steps right to
$\lfloor n\rfloor + 1$ and left to $\lceil n\rceil - 1$, and then on by
whole frames, never below frame 0.  A time within a millionth of a frame
of a boundary counts as on it.  Shift with an arrow goes to the previous
or next key of the selected node, the nearest key time strictly before or
after the playhead.

@d Step the playhead by frames and find the neighbouring key
@{def frame_step(time, fps, frames):
    """The time of the frame boundary frames away from time (left for frames < 0)."""
    position = time * fps
    if frames > 0:
        frame = math.floor(position + 1e-6) + frames
    else:
        frame = math.ceil(position - 1e-6) + frames
    return max(0, frame) / fps


def snap_to_frame(time, fps):
    """The frame boundary nearest to time."""
    return round(time * fps) / fps


def neighbour_time(times, time, direction, tolerance=1e-6):
    """The nearest of times strictly after time (direction > 0) or before it;
    None when there is none."""
    if direction > 0:
        return min((t for t in times if t > time + tolerance), default=None)
    return max((t for t in times if t < time - tolerance), default=None)@| frame_step snap_to_frame neighbour_time @}

Playing follows the wall clock: the time at a tick is the time at the
start of playing plus the seconds elapsed since, so a frame that takes
longer to render than its share is not shown late, it is skipped.  Inside
a loop range $[a, b)$ a time $t \ge b$ wraps to
$a + ((t - a) \bmod (b - a))$.  Without a loop range the whole time line
is the loop.

@d Wrap the playback time into the loop range
@{def looped(time, start, end):
    """time wrapped into [start, end) when it has passed end."""
    if end - start <= 0 or time < end:
        return time
    return start + math.fmod(time - start, end - start)@| looped @}

\section{Clips on the track}
\label{sec:clip-geometry}

A clip is drawn as a box from $p(\mathit{start})$ to $p(\mathit{end})$.
Its two edges, the outer five pixels at each end, trim it; the rest is
its body, which moves it; as in the node graph, a press becomes a drag
once the mouse has moved three pixels.  A box too narrow for two edges
and a body is cut in thirds.  A move adds the mouse's way in seconds, $\delta$, to the
start.  Trimming the end adds $\delta$ to the duration.  Trimming the
start moves the start by $\delta$ and takes $\delta$ from the duration
and adds it to the offset, so that the picture at every time the clip
still covers stays the same: the local time
$t - \mathit{start} + \mathit{offset}$ does not change.  A clip keeps at
least one frame, and its offset does not go below zero: a clip shows
nothing of its scene before the scene's time 0.

@d Say which part of a clip a pixel is on, and change a clip by a drag
@{EDGE_PIXELS = 5
DRAG_THRESHOLD = 3


def clip_part(x, left, right, edge=EDGE_PIXELS):
    """'start', 'end' or 'body' for the pixel x of a clip drawn from left to
    right; None when x is outside it."""
    if not left <= x <= right:
        return None
    edge = min(edge, (right - left) / 3)
    if x < left + edge:
        return "start"
    if x > right - edge:
        return "end"
    return "body"


def dragged_clip(start, duration, offset, part, delta, shortest):
    """(start, duration, offset) of a clip whose part was dragged by delta
    seconds."""
    if part == "body":
        return max(0.0, start + delta), duration, offset
    if part == "end":
        return start, max(shortest, duration + delta), offset
    delta = min(max(delta, -offset, -start), duration - shortest)
    return start + delta, duration - delta, offset + delta@| clip_part dragged_clip EDGE_PIXELS @}

\section{The scene time at the playhead}
\label{sec:scene-time}

The render view shows one scene, the document's current scene, as it did
before the time line; what changes is the time at which it shows it.  The
playhead is a time of the film, and a scene has times of its own: a clip
shows its scene at the local time $t - \mathit{start} + \mathit{offset}$.
So the \emph{scene time at the playhead} is that local time when the clip
under the playhead shows the current scene, and the playhead's own time
otherwise: a scene looked at in a gap, or while the playhead is over
another scene's clip, runs on the film's clock.  When the playhead
crosses into a clip of another scene, by playing or scrubbing, the time
line makes that scene the current one (section~\ref{sec:timeline-dock}),
and the render view, the node graph and the parameters follow it, as
they follow a scene chosen in the scene tree.  That is the whole
interaction of the playhead with \texttt{Document.scene}: the render view
needs no film of its own, and what it shows is always what the other
panels edit.

The keys of the dope sheet and the curve view are in scene time too, and
the way back from a scene time to the film's, for the next key with
Shift+$\rightarrow$, is the inverse map through the same clip.

@d Find the scene time at the playhead
@{def time_in_scene(document):
    """The time of the document's current scene at the playhead."""
    clip = document.project.timeline.clip_at(document.time)
    if clip is not None and clip.scene is document.scene:
        return clip.local_time(document.time)
    return document.time


def film_time(document, time):
    """The time of the film at which the current scene is at time, through the
    clip under the playhead."""
    clip = document.project.timeline.clip_at(document.time)
    if clip is not None and clip.scene is document.scene:
        return time - clip.offset + clip.start
    return time@| time_in_scene film_time @}

The panels of keys show the curves of the selected node, one per
animated \emph{channel}: an input of one number, or one component of a
vector input, since vectors animate per component (Blender's way).  A
channel is named \texttt{(input, component)}.

@d Find the curves of the selected node
@{def selected_node(document):
    """The one node selected in the current scene, or None."""
    if len(document.selection) != 1:
        return None
    node_id = next(iter(document.selection))
    present = {node.id: node for node in document.scene.graph.nodes}
    return present.get(node_id)


def node_curves(node):
    """{(input, component): Curve} of the animated channels of node, in the
    order of its definition's parameters."""
    if node is None:
        return {}
    animated = node.curves
    return {(parameter.name, component): curve
            for parameter in node.definition.parameters
            for component, curve in enumerate(animated.get(parameter.name, ()))
            if curve is not None}


def selected_curves(document):
    """The curves of the selected node's animated channels."""
    return node_curves(selected_node(document))@| selected_node node_curves selected_curves @}

\subsection{What a key button shows}

The key button of an input says where its keys lie from the playhead: a
key \emph{here} (at the scene time of the playhead, in any of the input's
components), keys on both sides but none here (\emph{between}), keys only
\emph{before} or only \emph{after}, or \emph{none}, an input that does
not move.

@d Say where an input's keys are from the playhead
@{def key_state(curves, time, tolerance=1e-6):
    """'here', 'between', 'before', 'after' or 'none': where the keys of the
    curves (None for a component that does not move) are from time."""
    times = [key.time for curve in curves if curve is not None for key in curve.keys]
    if any(abs(t - time) <= tolerance for t in times):
        return "here"
    before = any(t < time for t in times)
    after = any(t > time for t in times)
    return {(True, True): "between", (True, False): "before",
            (False, True): "after"}.get((before, after), "none")@| key_state @}

\section{The time line dock}
\label{sec:timeline-dock}

The time line dock replaces the first one of the editor
(chapter~\ref{chap:editor}), which had a play button and a scrubber.  It
has two parts.  The \emph{transport bar} holds the play button, the
playhead's time and the switch of the ruler's unit (seconds, frames or
bars; bars only when the time line has a tempo).  Below it, the
\emph{track view} draws the ruler, the loop range, the clips and the
playhead, and takes the mouse:

\begin{itemize}
\item a press or drag in the ruler moves the playhead, to whole frames;
\item Shift and a drag in the ruler draws a loop range, and the two
  handles at its ends move its ends; Shift and a click without a drag
  clears it;
\item a press on a clip selects it, a drag of its body moves it, a drag
  of an edge trims that end (section~\ref{sec:clip-geometry}), all to
  whole frames; Del removes the selected clip;
\item a scene dragged from the scene tree and dropped on the track
  becomes a clip where it is dropped;
\item the wheel zooms about the pointer, the middle button pans, and F
  frames the whole time line.
\end{itemize}

A refusal of the model, a clip moved onto another or dropped where there
is no room, goes to the status bar with the time line's reason, and the
clip stays where it was last allowed to be.

@o qde/editor/timeline.py
@{# Tangled from chapters/animation-editor.w: edit the chapter, not this file.
"""The time line dock: the transport, the ruler, the loop range and the clips of
the track, edited through commands."""

@<Import for the time line dock@>

DEFAULT_CLIP_SECONDS = 5.0
RULER_HEIGHT, TRACK_HEIGHT = 24, 44
UNITS = ("seconds", "frames", "bars")


@<Draw a ruler and a playhead@>


@<Play the time line from a panel with a transport bar above the track@>


@<Remember the state of a drag on the track@>


@<Draw the track and turn the mouse on it into commands@>@| DEFAULT_CLIP_SECONDS UNITS RULER_HEIGHT @}

The panel holds the transport and the track view; the track view draws
and edits the time line.

@d Play the time line from a panel with a transport bar above the track
@{class TimelinePanel(QtWidgets.QWidget):
    """The transport bar above the track view; it plays the time line."""

    status_message = Signal(str)
    unit_changed = Signal(str)

    def __init__(self, document, parent=None):
        super().__init__(parent)
        self.document = document
        self.track = TrackView(document)
        self.track.status_message.connect(self.status_message)
        @<Lay out the transport bar above the track@>
        @<Make the transport's actions with their keys@>
        @<Set up the clock of playback@>
        @<Follow the playhead and the time line in the transport@>

    @<Play and pause by the wall clock@>

    @<Move the playhead by frames, to the ends and to keys@>

    @<Make the current scene follow the playhead into a clip@>

    @<Show the playhead's time and the units the time line offers@>@| TimelinePanel @}

@d Draw the track and turn the mouse on it into commands
@{class TrackView(SaysOnce, ClaimedKeys, QtWidgets.QWidget):
    """The ruler, the loop range, the clips and the playhead of the time line."""

    status_message = Signal(str)

    @<Make a track view of a document@>

    @<Draw the ruler, the loop range, the clips and the playhead@>

    @<Let tests reach the places of the track@>

    @<Find the clip and the part of it under the mouse@>

    @<Send the mouse on the track to the gesture it starts@>

    @<Move the playhead and draw the loop range in the ruler@>

    @<Move and trim a clip as one command@>

    @<Take the keys of the track view@>

    @<Zoom, pan and frame the track@>

    @<Add a clip of a scene dropped on the track@>

    @<Run a command of the time line, or say why it was refused@>@| TrackView @}

The transport bar is one row: the play button, the time, the unit.  Its
widgets take no keyboard focus, so the keys stay with the track view,
where Del and F mean something.

@d Lay out the transport bar above the track
@{self.play_button = QtWidgets.QToolButton()
self.play_button.setText("Play")
self.play_button.setCheckable(True)
self.play_button.setFocusPolicy(Qt.FocusPolicy.NoFocus)
self.play_button.toggled.connect(self.set_playing)
self.time_label = QtWidgets.QLabel()
self.time_label.setMinimumWidth(150)
self.unit_box = QtWidgets.QComboBox()
self.unit_box.addItems([unit.capitalize() for unit in UNITS])
self.unit_box.setFocusPolicy(Qt.FocusPolicy.NoFocus)
self.unit_box.currentIndexChanged.connect(self._choose_unit)
bar = QtWidgets.QHBoxLayout()
bar.setContentsMargins(4, 2, 4, 0)
for widget in (self.play_button, self.time_label):
    bar.addWidget(widget)
bar.addStretch(1)
bar.addWidget(QtWidgets.QLabel("Ruler:"))
bar.addWidget(self.unit_box)
layout = QtWidgets.QVBoxLayout(self)
layout.setContentsMargins(0, 0, 0, 0)
layout.setSpacing(2)
layout.addLayout(bar)
layout.addWidget(self.track, 1)@}

\subsection{The transport}

The keys of the transport are those of every player and of Blender:
Space plays and pauses, Home and End go to the start and the end of the
time line, the arrows step one frame, and Shift with an arrow goes to the
previous or the next key of the selected node.  They are actions with
those keys, in the window's Playback menu, and they work wherever time is
shown: in the time line, the dope sheet, the curve view and the render
view (their Qt context is the widget with its children).  Elsewhere the
keys keep their usual meaning: the arrows move in the scene tree, Home
frames the node graph, Space types a blank in a field.

@d Make the transport's actions with their keys
@{self.transport_actions = []
for text, key, slot in (
        ("Play / Pause", "Space", self.toggle_playing),
        ("Go to Start", "Home", self.go_to_start),
        ("Go to End", "End", self.go_to_end),
        ("Previous Frame", "Left", lambda: self.step_frames(-1)),
        ("Next Frame", "Right", lambda: self.step_frames(1)),
        ("Previous Key", "Shift+Left", lambda: self.step_key(-1)),
        ("Next Key", "Shift+Right", lambda: self.step_key(1))):
    action = QAction(text, self)
    action.setShortcut(QtGui.QKeySequence(key))
    action.setShortcutContext(Qt.ShortcutContext.WidgetWithChildrenShortcut)
    action.triggered.connect(lambda checked=False, slot=slot: slot())
    self.addAction(action)
    self.transport_actions.append(action)@}

The clock is a \texttt{QElapsedTimer}, Qt's monotonic clock, read by a
timer that ticks every ten milliseconds while playing; a tick that comes
late, because a frame took long to render, finds the clock further on,
and the frames in between are never shown.

@d Set up the clock of playback
@{self._clock = QtCore.QElapsedTimer()
self._origin = 0.0
self._ticker = QtCore.QTimer(self)
self._ticker.setInterval(10)
self._ticker.timeout.connect(self._tick)@}

Playing starts from the playhead, unless the playhead is outside the loop
range: then from the loop's start.  The range is read again at every
tick, so a loop range drawn while playing applies at once.  A time line
without clips has nothing to play.

@d Play and pause by the wall clock
@{def set_playing(self, playing):
    """Start or stop playing from the playhead."""
    start, end = self._play_range()
    playing = playing and end > start
    if playing and not start <= self.document.time < end:
        self.document.set_time(start)
    self._origin = self.document.time
    self._clock.start()
    if playing:
        self._ticker.start()
    else:
        self._ticker.stop()
    self.play_button.blockSignals(True)
    self.play_button.setChecked(playing)
    self.play_button.blockSignals(False)
    self.play_button.setText("Pause" if playing else "Play")

def toggle_playing(self):
    self.set_playing(not self.is_playing)

@@property
def is_playing(self):
    return self._ticker.isActive()

def _play_range(self):
    timeline = self.document.project.timeline
    return timeline.loop if timeline.loop is not None else (0.0, timeline.length)

def _tick(self):
    start, end = self._play_range()
    elapsed = self._clock.elapsed() / 1000.0
    self.document.set_time(looped(self._origin + elapsed, start, end))@| set_playing toggle_playing is_playing @}

A step of a frame, or a jump, while playing goes on playing from the new
place.  The keys of the selected node are in scene time; they are turned
into the film's time through the clip under the playhead
(section~\ref{sec:scene-time}).

@d Move the playhead by frames, to the ends and to keys
@{def go_to(self, time):
    """Put the playhead at time (not before 0)."""
    self.document.set_time(max(0.0, time))
    if self.is_playing:
        self._origin = self.document.time
        self._clock.restart()

def go_to_start(self):
    self.go_to(0.0)

def go_to_end(self):
    self.go_to(self.document.project.timeline.length)

def step_frames(self, frames):
    """Move the playhead by frames whole frames."""
    fps = self.document.project.timeline.fps
    self.go_to(frame_step(self.document.time, fps, frames))

def step_key(self, direction):
    """Move the playhead to the previous (-1) or next (1) key of the selected
    node."""
    times = [film_time(self.document, key.time) for curve in selected_curves(
        self.document).values() for key in curve.keys]
    found = neighbour_time(times, self.document.time, direction)
    if found is not None:
        self.go_to(found)@| go_to go_to_start go_to_end step_frames step_key @}

When the playhead comes into another clip, and that clip shows another
scene than the current one, the scene becomes the current one.  Only the
crossing does this: a scene chosen in the scene tree while the playhead
stands still stays chosen.

@d Make the current scene follow the playhead into a clip
@{def _follow_playhead(self, time):
    clip = self.document.project.timeline.clip_at(time)
    if clip != self._clip_at_playhead:
        self._clip_at_playhead = clip
        if clip is not None and clip.scene is not self.document.scene:
            self.document.select_scene(clip.scene)
    self._show_time()@}

The panel follows the playhead and the time line: the time is shown in
the ruler's unit, and bars are offered only while the time line has a
tempo.  As the other panels do, it lets go of the document's signals when
it is destroyed.

@d Follow the playhead and the time line in the transport
@{timeline = document.project.timeline
self._clip_at_playhead = timeline.clip_at(document.time)
self._followed = follow(self, [(document.time_changed, self._follow_playhead),
                               (timeline.changed, self._show_time)])
self._show_time()@}

@d Show the playhead's time and the units the time line offers
@{def _show_time(self, *_):
    timeline = self.document.project.timeline
    tempo = timeline.tempo
    bars = self.unit_box.model().item(UNITS.index("bars"))
    bars.setEnabled(tempo is not None)
    if tempo is None and self.track.unit == "bars":
        self.unit_box.setCurrentIndex(0)
    self.time_label.setText(time_text(
        self.document.time, self.track.unit, timeline.fps,
        tempo.beat if tempo else None, tempo.beats_per_bar if tempo else 4))

def _choose_unit(self, index):
    self.track.set_unit(UNITS[index])
    self._show_time()
    self.unit_changed.emit(UNITS[index])@}

\subsection{The track view}

The track view is a plain widget that paints itself: the ruler in the
top 24 pixels, the track below it.  Its horizontal axis
(equation~\eqref{eq:axis}) frames the whole time line, with a margin, until
the user zooms or pans; from then on it stays where the user put it.  It
follows the time line, whose changes it draws, and the playhead.

@d Make a track view of a document
@{def __init__(self, document, parent=None):
    super().__init__(parent)
    self.document = document
    self.axis = Axis(-0.5, 60.0, 0.0)
    self.unit = "seconds"
    self.selected = None
    self._fitting, self._drag, self._pan = True, None, None
    self._message = None
    self.setMinimumHeight(RULER_HEIGHT + TRACK_HEIGHT + 8)
    self.setFocusPolicy(Qt.FocusPolicy.StrongFocus)
    self.setAcceptDrops(True)
    self.setMouseTracking(True)
    timeline = document.project.timeline
    follow(self, [(timeline.changed, self._timeline_changed),
                  (document.time_changed, self._time_moved)])

@<Follow the time line and the playhead on the track@>@}

A change of the time line may take the selected clip away (an undo of its
move puts the clip of before back), and it may make the time line longer,
which a framed view follows.

@d Follow the time line and the playhead on the track
@{def _timeline_changed(self):
    if self.selected not in self.document.project.timeline.clips:
        self.selected = None
    if self._fitting:
        self.frame_all()
    self.update()

def _time_moved(self, time):
    self.update()

def set_unit(self, unit):
    """Show the ruler in 'seconds', 'frames' or 'bars'."""
    self.unit = unit
    self.update()

def set_axis(self, axis):
    """Show the track through axis (an Axis), as a zoom of the user would."""
    self.axis, self._fitting = axis, False
    self.update()@| set_axis @}

Painting goes from the back to the front: the ruler with its ticks, the
clips, the loop range over both, and the playhead over everything.  A
clip's colour is chosen by its scene's place in the scene tree, so that
the clips of one scene look alike and keep their colour from one run to
the next: the hue of the $i$-th scene is $20^\circ + 137.5^\circ\,i$,
steps of the golden angle, which keep the hues of neighbours far apart
however many scenes there are.

@d Draw the ruler, the loop range, the clips and the playhead
@{def paintEvent(self, event):
    painter = QtGui.QPainter(self)
    painter.setRenderHint(QtGui.QPainter.RenderHint.Antialiasing)
    painter.fillRect(self.rect(), QtGui.QColor(43, 43, 46))
    painter.fillRect(0, 0, self.width(), RULER_HEIGHT, QtGui.QColor(58, 58, 62))
    timeline = self.document.project.timeline
    draw_ticks(painter, self.axis, self.width(), RULER_HEIGHT, self.unit, timeline)
    for clip in timeline.clips:
        self._draw_clip(painter, clip)
    self._draw_loop(painter)
    draw_playhead(painter, self.axis.pixel(self.document.time), self.height())
    painter.end()

def _draw_clip(self, painter, clip):
    box = self.clip_rect(clip)
    colour = scene_colour(list(self.document.project.scenes).index(clip.scene))
    painter.setBrush(colour)
    selected = clip is self.selected
    painter.setPen(QtGui.QPen(QtGui.QColor("white") if selected else colour.darker(),
                              2 if selected else 1))
    painter.drawRoundedRect(QtCore.QRectF(box).adjusted(0.5, 0.5, -0.5, -0.5), 4, 4)
    painter.setPen(QtGui.QColor(20, 20, 20))
    text = box.adjusted(6, 0, -6, 0)
    name = painter.fontMetrics().elidedText(clip.scene.name,
                                            Qt.TextElideMode.ElideRight, text.width())
    painter.drawText(text, int(Qt.AlignmentFlag.AlignVCenter), name)

@<Draw the loop range and its handles@>@}

The loop range is a band over the ruler and, lighter, over the track, so
that the colours of the clips still show, with a line and a handle, a
small triangle, at each of its ends.  While the user draws or moves it,
the band shows the range of the drag.

@d Draw the loop range and its handles
@{def _draw_loop(self, painter):
    loop = self._shown_loop()
    if loop is None:
        return
    left, right = (self.axis.pixel(t) for t in loop)
    painter.fillRect(QtCore.QRectF(left, 0, right - left, RULER_HEIGHT),
                     QtGui.QColor(255, 196, 0, 70))
    painter.fillRect(QtCore.QRectF(left, RULER_HEIGHT, right - left,
                                   self.height() - RULER_HEIGHT),
                     QtGui.QColor(255, 196, 0, 18))
    painter.setPen(QtGui.QPen(QtGui.QColor(255, 196, 0), 1))
    painter.setBrush(QtGui.QColor(255, 196, 0))
    for x, side in ((left, 1), (right, -1)):
        painter.drawLine(QtCore.QLineF(x, 0, x, self.height()))
        painter.drawPolygon(QtGui.QPolygonF([
            QtCore.QPointF(x, 0), QtCore.QPointF(x + side * 8, 0),
            QtCore.QPointF(x, RULER_HEIGHT - 8)]))

def _shown_loop(self):
    drag = self._drag
    if drag is not None and drag.kind == "loop":
        return tuple(sorted((drag.anchor, drag.moving)))
    return self.document.project.timeline.loop@}

The ruler and the playhead are drawn by two functions that the dope
sheet and the curve view share with the track.  The ruler takes the fps
and the tempo from the time line; in bars without a tempo it falls back to
seconds.

@d Draw a ruler and a playhead
@{def draw_ticks(painter, axis, width, height, unit, timeline):
    """Draw the ticks of a ruler height pixels high over the pixels 0..width."""
    tempo = timeline.tempo
    unit = unit if tempo is not None or unit != "bars" else "seconds"
    ticks = ruler_ticks(axis, width, unit, timeline.fps,
                        tempo.beat if tempo else None,
                        tempo.beats_per_bar if tempo else 4)
    painter.setPen(QtGui.QColor(170, 170, 176))
    for tick in ticks:
        x = axis.pixel(tick.time)
        top = height * (0.45 if tick.major else 0.75)
        painter.drawLine(QtCore.QLineF(x, top, x, height))
        if tick.label:
            painter.drawText(QtCore.QPointF(x + 3, height * 0.55), tick.label)


def draw_playhead(painter, x, height):
    """Draw the playhead at the pixel x: a line with a head in the ruler."""
    red = QtGui.QColor(230, 70, 60)
    painter.setPen(QtGui.QPen(red, 1.5))
    painter.drawLine(QtCore.QLineF(x, 0, x, height))
    painter.setBrush(red)
    painter.drawPolygon(QtGui.QPolygonF([QtCore.QPointF(x - 5, 0),
                                         QtCore.QPointF(x + 5, 0),
                                         QtCore.QPointF(x, 8)]))


def scene_colour(index):
    """A light colour of its own for the clips of the scene at index in the tree."""
    return QtGui.QColor.fromHsv(round(20 + index * GOLDEN_ANGLE) % 360, 80, 200)


GOLDEN_ANGLE = 137.508@| draw_ticks draw_playhead scene_colour @}

The places of the track are computed in one spot, which the painting, the
mouse and the tests share: the box of a clip, and the point of the ruler
or of the track at a time.

@d Let tests reach the places of the track
@{def clip_rect(self, clip):
    """The box in which clip is drawn."""
    left, right = self.axis.pixel(clip.start), self.axis.pixel(clip.end)
    return QtCore.QRect(round(left), RULER_HEIGHT + 4, max(1, round(right - left)),
                        TRACK_HEIGHT - 8)

def point_at(self, time, row="track"):
    """The point of the track (row 'track') or of the ruler ('ruler') at time."""
    y = RULER_HEIGHT // 2 if row == "ruler" else RULER_HEIGHT + TRACK_HEIGHT // 2
    return QtCore.QPoint(round(self.axis.pixel(time)), y)@| clip_rect point_at @}

@d Find the clip and the part of it under the mouse
@{def _clip_at(self, point):
    """(clip, part) under point of the track; (None, None) when none."""
    if not RULER_HEIGHT <= point.y() <= RULER_HEIGHT + TRACK_HEIGHT:
        return None, None
    for clip in self.document.project.timeline.clips:
        box = self.clip_rect(clip)
        part = clip_part(point.x(), box.left(), box.left() + box.width())
        if part is not None:
            return clip, part
    return None, None

def _time_at(self, x):
    """The frame boundary nearest to the time at pixel x, not before 0."""
    fps = self.document.project.timeline.fps
    return max(0.0, snap_to_frame(self.axis.value(x), fps))@}

A drag on the track is one of four: a scrub of the playhead, a loop range
drawn or one of its ends moved, or a clip moved or trimmed.  Its state
holds what the press found and the gesture's token.

@d Remember the state of a drag on the track
@{@@dataclasses.dataclass
class _TrackDrag:
    """A drag on the track: kind is 'scrub', 'loop' or 'clip'."""

    kind: str
    start: QtCore.QPoint
    anchor: float = 0.0
    moving: float = 0.0
    clip: object = None
    origin: object = None
    part: str = ""
    token: int = 0
    moved: bool = False
    shift: bool = False@}

A press in the ruler scrubs, or, with Shift or on a handle of the loop
range, starts a loop drag; a press on a clip selects it and starts moving
or trimming it; a press on the empty track clears the selection.  The
middle button pans in both.

@d Send the mouse on the track to the gesture it starts
@{def mousePressEvent(self, event):
    self.setFocus(Qt.FocusReason.MouseFocusReason)
    point, shift = event.pos(), bool(event.modifiers()
                                     & Qt.KeyboardModifier.ShiftModifier)
    if event.button() == Qt.MouseButton.MiddleButton:
        self._pan, self._fitting = point.x(), False
    elif event.button() != Qt.MouseButton.LeftButton:
        return
    elif point.y() < RULER_HEIGHT:
        self._press_ruler(point, shift)
    else:
        self._press_track(point)

def mouseMoveEvent(self, event):
    point = event.pos()
    if self._pan is not None:
        self.axis, self._pan = self.axis.panned(point.x() - self._pan), point.x()
        self.update()
    elif self._drag is not None and self._drag.kind == "clip":
        self._drag_clip_to(point)
    elif self._drag is not None:
        self._drag_ruler_to(point)
    else:
        self._show_cursor(point)

def mouseReleaseEvent(self, event):
    drag, self._drag = self._drag, None
    if event.button() == Qt.MouseButton.MiddleButton:
        self._pan = None
    elif drag is not None and drag.kind == "loop":
        self._set_loop(drag)
    self.update()@}

In the ruler the playhead goes to the frame under the pointer at the
press and at every move.  A loop drag keeps one end, the \emph{anchor},
and moves the other: for a new range the anchor is where the press was,
for a handle it is the other end.  The range is one command, given when
the button is let go; a range shorter than a frame is none, and a Shift
click without a drag clears the range.

@d Move the playhead and draw the loop range in the ruler
@{def _press_ruler(self, point, shift):
    time, loop = self._time_at(point.x()), self.document.project.timeline.loop
    handle = None if loop is None else min(
        loop, key=lambda end: abs(self.axis.pixel(end) - point.x()))
    if handle is not None and abs(self.axis.pixel(handle) - point.x()) <= EDGE_PIXELS:
        other = loop[1] if handle == loop[0] else loop[0]
        self._drag = _TrackDrag("loop", point, anchor=other, moving=handle)
    elif shift:
        self._drag = _TrackDrag("loop", point, anchor=time, moving=time, shift=True)
    else:
        self._drag = _TrackDrag("scrub", point)
        self.document.set_time(time)

def _drag_ruler_to(self, point):
    drag = self._drag
    drag.moved = drag.moved or abs(point.x() - drag.start.x()) >= DRAG_THRESHOLD
    if drag.kind == "scrub":
        self.document.set_time(self._time_at(point.x()))
    else:
        drag.moving = self._time_at(point.x())
        self.update()

def _set_loop(self, drag):
    timeline = self.document.project.timeline
    low, high = sorted((drag.anchor, drag.moving))
    if high - low >= 1.0 / timeline.fps - 1e-9:
        if (low, high) != timeline.loop:
            self._do(animation.SetTimeline(timeline, loop=(low, high)))
    elif drag.shift and not drag.moved and timeline.loop is not None:
        self._do(animation.SetTimeline(timeline, loop=None))@}

A clip drag gives, at every move, the clip that the whole way from the
press makes of the clip as it was at the press, with the way rounded to
whole frames, and asks the time line to put it in place of the clip as it
is now.  All the steps carry the key \texttt{("clip", token)}, so the
history merges them into one \texttt{ChangeClip}.  A step that the time
line refuses changes nothing; the clip waits where it was allowed last,
and the next move that fits goes on from there.  A press that moves less
than three pixels selects and changes nothing.

@d Move and trim a clip as one command
@{def _drag_clip_to(self, point):
    drag = self._drag
    if not drag.moved and abs(point.x() - drag.start.x()) < DRAG_THRESHOLD:
        return
    drag.moved = True
    fps = self.document.project.timeline.fps
    delta = round((point.x() - drag.start.x()) / self.axis.scale * fps) / fps
    origin = drag.origin
    start, duration, offset = dragged_clip(origin.start, origin.duration,
                                           origin.offset, drag.part, delta, 1.0 / fps)
    changed = dataclasses.replace(origin, start=start, duration=duration,
                                  offset=offset)
    if changed == drag.clip:
        return
    timeline = self.document.project.timeline
    if self._do(animation.ChangeClip(timeline, drag.clip, changed,
                                    merge_key=("clip", drag.token))) is not None:
        drag.clip = self.selected = changed

def _press_track(self, point):
    clip, part = self._clip_at(point)
    self.selected = clip
    if clip is not None:
        self._drag = _TrackDrag("clip", point, clip=clip, origin=clip, part=part,
                                token=self.document.gesture())
    self.update()

def _show_cursor(self, point):
    part = self._clip_at(point)[1]
    shape = (Qt.CursorShape.SizeHorCursor if part in ("start", "end")
             else Qt.CursorShape.ArrowCursor)
    self.setCursor(shape)@}

The track takes Del and Backspace, which remove the selected clip, and F,
which frames the time line.  The window's Edit menu has an action for
Del too, which deletes nodes; while the track has the keyboard it claims
the key first (section~\ref{sec:claimed-keys}).

@d Take the keys of the track view
@{def _key_action(self, event):
    held = event.modifiers() & ~Qt.KeyboardModifier.KeypadModifier
    if held:
        return None
    if event.key() in (Qt.Key.Key_Delete, Qt.Key.Key_Backspace) and self.selected:
        return self.delete_selected
    if event.key() == Qt.Key.Key_F:
        return self.frame_all
    return None

def delete_selected(self):
    """Remove the selected clip from the time line."""
    if self.selected is not None:
        self._do(animation.RemoveClip(self.document.project.timeline, self.selected))@}

The wheel zooms by a factor of $1.25$ a notch about the pointer.  Framing
puts the time line's length, at least ten seconds, with a twentieth of it
on either side, into the width of the view; the view then stays framed,
as the time line grows or the dock is resized, until the user zooms or
pans.

@d Zoom, pan and frame the track
@{def wheelEvent(self, event):
    notches = event.angleDelta().y() / 120.0
    if notches:
        self._fitting = False
        self.axis = self.axis.zoomed(1.25 ** notches, event.pos().x())
        self.update()

def frame_all(self):
    """Show the whole time line, and keep it framed until the user zooms or
    pans."""
    self._fitting = True
    length = max(self.document.project.timeline.length, 10.0)
    margin = length / 20
    self.axis = Axis.framing(-margin, length + margin, 0.0,
                             float(max(self.width(), 100)))
    self.update()

def resizeEvent(self, event):
    super().resizeEvent(event)
    if self._fitting:
        self.frame_all()@}

A scene is dragged from the scene tree, which puts its name in the drag
under the tree's own type (chapter~\ref{chap:panels}).  Over the track,
the drag says where the clip would go: from the frame under the pointer,
for five seconds or up to the next clip, whichever is shorter.  What the
time line would refuse, a clip that starts inside another, is said in the
status bar while dragging and refused on the drop.  The drop is a copy:
the scene stays in the tree, and the pointer shows so.

@d Add a clip of a scene dropped on the track
@{def _dropped_clip(self, event):
    """The clip that the scene dragged in event would make; None if it carries no
    scene."""
    scene = dragged_scene(event.mimeData(), self.document.project.scenes)
    if scene is None:
        return None
    timeline = self.document.project.timeline
    start = self._time_at(event.pos().x())
    following = min((clip.start for clip in timeline.clips if clip.start > start),
                    default=start + DEFAULT_CLIP_SECONDS)
    duration = min(DEFAULT_CLIP_SECONDS, following - start)
    return Clip(scene, start, duration if duration > 0 else DEFAULT_CLIP_SECONDS)

def dragEnterEvent(self, event):
    if self._dropped_clip(event) is not None:
        event.setDropAction(Qt.DropAction.CopyAction)
        event.accept()

def dragMoveEvent(self, event):
    clip = self._dropped_clip(event)
    refusal = clip and self.document.project.timeline.refusal(clip)
    event.setDropAction(Qt.DropAction.CopyAction)
    event.setAccepted(clip is not None and refusal is None)
    self._say(f"Cannot add {clip.scene.name} here: {refusal}" if refusal else "")

def dropEvent(self, event):
    clip = self._dropped_clip(event)
    if clip is None:
        event.ignore()
        return
    event.setDropAction(Qt.DropAction.CopyAction)
    event.accept()
    if self._do(animation.AddClip(self.document.project.timeline, clip)):
        self.selected = clip
        self.update()@}

Every command of the track goes through one method, which passes a
refusal of the time line to the status bar and goes on, and clears the
bar of an earlier refusal when a command is done.  The bar hears of a
message only when it changes.

@d Run a command of the time line, or say why it was refused
@{def _do(self, command):
    try:
        done = self.document.do(command)
    except TimelineError as error:
        self._say(f"Refused: {error}")
        return None
    self._say("")
    return done@}

\section{Keys in the parameter view}
\label{sec:key-buttons}

An animated input has two values that a user may mean: the one it has
now, at the playhead, and the curve through its keys.  The parameter view
of chapter~\ref{chap:panels} shows and edits the first, and this section
makes it do so for animated inputs too.  The view of this chapter,
\texttt{KeyedParameterView}, is that view with three changes, made
through two small hooks of it (\texttt{\_row}, the widget of a
parameter's row, and \texttt{\_value}, the value an editor shows):

\begin{itemize}
\item beside the editor of every animatable input (a number or a vector)
  stands a \emph{key button}, a diamond that says where the input's keys
  are from the playhead (section~\ref{sec:scene-time}) and sets a key of
  every component at the playhead with its value there
  (\texttt{key\_input}), or, where there is a key, removes it
  (\texttt{unkey\_input});
\item an animated input's editor shows its value at the scene time of the
  playhead, and shows it again when the playhead moves;
\item an edit of an animated input sets a key at the playhead, with the
  edited value, instead of the value of the input, which the curve would
  hide (\emph{auto-key}, as Blender keys with its auto keying on); a
  slider drag is still one undo step, one \texttt{SetCurves} of merged
  steps.
\end{itemize}

@o qde/editor/key_buttons.py
@{# Tangled from chapters/animation-editor.w: edit the chapter, not this file.
"""Key buttons beside the animatable inputs of the parameter view, and auto-key
for the inputs that are animated."""

@<Import for the key buttons module@>

KEY_TIPS = {
    "here": "A key at the playhead: click to remove it",
    "between": "Animated, no key at the playhead: click to set one",
    "before": "Keys before the playhead only: click to set one here",
    "after": "Keys after the playhead only: click to set one here",
    "none": "Not animated: click to set a key at the playhead",
}


@<Draw a key button as a diamond that says where the keys are@>


class KeyedParameterView(ParameterView):
    """The parameter view with a key button beside every animatable input; an
    animated input shows and keys its value at the playhead."""

    def __init__(self, document, parent=None):
        super().__init__(document, parent)
        @<Follow the playhead in the parameter view@>

    @<Put a key button beside an animatable input's editor@>

    @<Set or remove the key of an input at the playhead@>

    @<Key an edit of an animated input at the playhead@>

    @<Show the values and keys at the playhead@>@| KeyedParameterView KEY_TIPS @}

The button draws a diamond, the mark of a key in every animation program.
Filled, there is a key here; hollow with a filled half, there are keys on
that side only; hollow with a dot, on both sides but not here; hollow and
grey, there are none.  Its tool tip says the same in words.

@d Draw a key button as a diamond that says where the keys are
@{class KeyButton(QtWidgets.QToolButton):
    """A diamond that shows where an input's keys are; a click sets or removes
    the key at the playhead."""

    def __init__(self):
        super().__init__()
        self.state = "none"
        self.setAutoRaise(True)
        self.setFixedSize(22, 22)
        self.setFocusPolicy(Qt.FocusPolicy.NoFocus)
        self.show_state("none")

    def show_state(self, state):
        """Show one of 'here', 'between', 'before', 'after' and 'none'."""
        self.state = state
        self.setToolTip(KEY_TIPS[state])
        self.update()

    @<Paint the diamond of a key button@>


@<Draw a diamond@>@| KeyButton show_state @}

A key button paints over the tool button's own frame, which shows the
hover and the press: the diamond, its half on the side where there are
keys, or the dot of a key before and after.

@d Paint the diamond of a key button
@{def paintEvent(self, event):
    super().paintEvent(event)
    painter = QtGui.QPainter(self)
    painter.setRenderHint(QtGui.QPainter.RenderHint.Antialiasing)
    gold = QtGui.QColor(240, 190, 40)
    colour = gold if self.state != "none" else QtGui.QColor(140, 140, 140)
    centre = QtCore.QPointF(self.rect().center()) + QtCore.QPointF(0.5, 0.5)
    size = 6
    diamond = diamond_polygon(centre, size)
    painter.setPen(QtGui.QPen(colour, 1.5))
    painter.setBrush(gold if self.state == "here" else Qt.BrushStyle.NoBrush)
    painter.drawPolygon(diamond)
    half = {"before": -1, "after": 1}.get(self.state)
    if half is not None:
        painter.setClipRect(QtCore.QRectF(centre.x() - (size if half < 0 else 0),
                                          0, size, self.height()))
        painter.setBrush(gold)
        painter.drawPolygon(diamond)
    elif self.state == "between":
        painter.setBrush(gold)
        painter.drawEllipse(centre, 1.8, 1.8)
    painter.end()@}

@d Draw a diamond
@{def diamond_polygon(centre, size):
    """A diamond of half-diagonal size about centre."""
    x, y = centre.x(), centre.y()
    return QtGui.QPolygonF([QtCore.QPointF(x, y - size), QtCore.QPointF(x + size, y),
                            QtCore.QPointF(x, y + size),
                            QtCore.QPointF(x - size, y)])@| diamond_polygon @}

The row of an animatable input is its editor with the key button on the
right.  The buttons are made with the page, so a new page starts with
none.

@d Put a key button beside an animatable input's editor
@{def _show_selection(self, *_):
    self.key_buttons = {}
    super()._show_selection()

def _row(self, parameter, editor):
    if parameter.type not in ANIMATABLE_TYPES:
        return editor
    button = KeyButton()
    button.clicked.connect(functools.partial(self.toggle_key, parameter.name))
    self.key_buttons[parameter.name] = button
    row = QtWidgets.QWidget()
    layout = QtWidgets.QHBoxLayout(row)
    layout.setContentsMargins(0, 0, 0, 0)
    layout.setSpacing(2)
    layout.addWidget(editor, 1)
    layout.addWidget(button)
    self._show_key(parameter.name)
    return row

def _value(self, node, name):
    if node.curves.get(name):
        return node.value_at(name, time_in_scene(self.document))
    return node.value(name)@}

A click on the button asks the application layer for the command:
\texttt{unkey\_input} where there is a key at the playhead, and
\texttt{key\_input} elsewhere, which keys every component of the input
with its value there, so that a key set between two keys keeps the value
that the curve had at the playhead.

@d Set or remove the key of an input at the playhead
@{def toggle_key(self, name):
    """Set a key of the input name at the playhead, or remove the one there."""
    document, node_id = self.document, self.node_id
    if node_id is None:
        return
    time = time_in_scene(document)
    make = (animation.unkey_input if self.key_buttons[name].state == "here"
            else animation.key_input)
    try:
        command = make(document.scene, node_id, name, time)
        if command is not None:
            document.do(command)
    except (GraphError, CurveError) as error:
        self.status_message.emit(str(error))@| toggle_key @}

An edit of an input without curves is a \texttt{SetValue}, as before.  An
edit of an animated input becomes keys at the playhead, one for every
component, made by the application layer's \texttt{key\_value}: a key
already there gets the new value and keeps its interpolation; elsewhere a
new key is made, and a component without a curve gets a curve of that one
key.

@d Key an edit of an animated input at the playhead
@{def _edit(self, name, value, merge_key):
    node = self._graph.node(self.node_id)
    if not node.curves.get(name):
        return super()._edit(name, value, merge_key)
    try:
        self.document.do(animation.key_value(
            self.document.scene, node.id, name, value, time_in_scene(self.document),
            merge_key))
    except (GraphError, CurveError) as error:
        self.status_message.emit(str(error))
        self.editors[name].show_value(self._value(node, name))@}

The view follows the playhead and the time line, whose clips decide the
scene time; a change of a curve, by a command, an undo or a redo, comes
as the graph's change of kind \texttt{"curve"}.  Each shows the values
and the key buttons again.

@d Follow the playhead in the parameter view
@{timeline = document.project.timeline
follow(self, [(document.time_changed, self._show_time),
              (timeline.changed, self._show_time)])@}

@d Show the values and keys at the playhead
@{def _graph_changed(self, change):
    super()._graph_changed(change)
    if change.kind == "curve" and change.node == self.node_id:
        self._show_input(change.input)

def _show_time(self, *_):
    for name in self.key_buttons:
        self._show_input(name)

def _show_input(self, name):
    node = self._graph.node(self.node_id)
    editor = self.editors.get(name)
    if editor is not None:
        editor.show_value(self._value(node, name))
    self._show_key(name)

def _show_key(self, name):
    button = self.key_buttons.get(name)
    if button is not None and self.node_id is not None:
        curves = self._graph.node(self.node_id).curves.get(name, ())
        button.show_state(key_state(curves, time_in_scene(self.document)))@}

\section{Views of keys}
\label{sec:key-views}

The dope sheet and the curve view show the keys of the selected node, in
the scene's time, and share everything but their vertical axis.  The dope
sheet draws a row per animated channel and a diamond per key; the curve
view draws one channel's values over time, with its keys on the curve.  In
both:

\begin{itemize}
\item a click on a key selects it, Ctrl or Shift with a click adds it to
  the selection or takes it out, and a drag over empty space draws a box
  that selects the keys in it (with Ctrl or Shift, adds them);
\item a drag of a selected key moves all selected keys in time, so that
  the pressed key lands on a whole frame; in the curve view the drag
  moves them in value too;
\item the context menu of a key, or the keys C, L, S and B, set the
  interpolation of the selected keys from them to the next to constant,
  linear, smooth or Bézier; Del removes them;
\item Ctrl+C copies the selected keys, Ctrl+V pastes them at the
  playhead, each at its distance from the earliest copied key, into the
  channels of the same names of the selected node;
\item the wheel zooms time about the pointer, the middle button pans, F
  frames all keys, and the playhead is drawn at the scene time.
\end{itemize}

Each edit is one \texttt{SetCurves} built from the methods of
\texttt{Curve}; a drag's steps are computed from the curves at the press
and merged by their gesture's key.  What the curves refuse, a key moved
onto or past another, is said in the status bar, and the keys stay where
the last allowed step put them.

@o qde/editor/key_views.py
@{# Tangled from chapters/animation-editor.w: edit the chapter, not this file.
"""The dope sheet and the curve view: the selected node's keys, edited through
SetCurves commands."""

@<Import for the key views module@>

KEYS_MIME_TYPE = "application/x-qde-keys"
KEY_REACH = 7
INTERPOLATION_KEYS = {"constant": "C", "linear": "L", "smooth": "S", "bezier": "B"}
INTERPOLATION_NAMES = {"constant": "Constant", "linear": "Linear", "smooth": "Smooth",
                       "bezier": "Bézier"}


@<Remember the state of a drag of keys@>


@<Show, select and edit the keys of the selected node@>


@<Group selected keys by their channel@>


@<Draw keys, boxes and the names of channels@>


@<Write copied keys as text and read them back@>


@<Draw the rows and diamonds of the dope sheet@>


@<Draw one channel as a curve with its keys and handles@>@| KEYS_MIME_TYPE INTERPOLATION_KEYS INTERPOLATION_NAMES @}

The two views are one class with two subclasses, which differ in their
vertical axis, in where they draw their keys, and in a few gestures of
their own.

@d Show, select and edit the keys of the selected node
@{class KeyView(SaysOnce, ClaimedKeys, QtWidgets.QWidget):
    """What the dope sheet and the curve view share: the selected node's keys on
    a time axis, selected, moved, retimed and copied through SetCurves."""

    status_message = Signal(str)
    TIME_LEFT = 0

    @<Make a view of the selected node's keys@>

    @<Follow the selected node and its curves@>

    @<Find the key under the mouse and the keys in a box@>

    @<Send the mouse on the keys to the gesture it starts@>

    @<Move the selected keys as one command@>

    @<Change the interpolation of the selected keys and delete them@>

    @<Copy and paste keys at the playhead@>

    @<Take the keys of a view of keys@>

    @<Zoom and pan the time of a view of keys@>

    @<Run a key edit as one SetCurves, or say why it was refused@>@| KeyView @}

A selected key is named by its channel and its index in the channel's
curve.  Indices stay valid through a move, since moved keys keep their
order, and the selection drops those that an undo or a deletion leaves
without a key.

@d Make a view of the selected node's keys
@{def __init__(self, document, parent=None):
    super().__init__(parent)
    self.document = document
    self.axis = Axis(-0.5, 80.0, float(self.TIME_LEFT))
    self.unit = "seconds"
    self.selected = set()
    self._node_id = None
    self._drag = self._pan = self._message = None
    self._fitting = True
    self.setFocusPolicy(Qt.FocusPolicy.StrongFocus)
    self.setMinimumSize(240, 190)
    self.setContextMenuPolicy(Qt.ContextMenuPolicy.PreventContextMenu)
    timeline = document.project.timeline
    follow(self, [(document.changed, self._model_changed),
                  (document.selection_changed, self._model_changed),
                  (document.scene_changed, self._model_changed),
                  (document.time_changed, self._model_changed),
                  (timeline.changed, self._model_changed)])
    self._model_changed()

def set_unit(self, unit):
    """Show the ruler in 'seconds', 'frames' or 'bars'."""
    self.unit = unit
    self.update()

def sizeHint(self):
    return QtCore.QSize(640, 220)@}

@d Follow the selected node and its curves
@{def curves(self):
    """{channel: Curve} of the selected node."""
    return selected_curves(self.document)

def _model_changed(self, *_):
    node = selected_node(self.document)
    node_id = None if node is None else node.id
    curves = self.curves()
    if node_id != self._node_id:
        self._node_id, self.selected, self._drag = node_id, set(), None
        self._node_changed()
        self.frame_all()
    self.selected = {(channel, index) for channel, index in self.selected
                     if channel in curves and index < len(curves[channel].keys)}
    self.update()

def _node_changed(self):
    """Called when another node (or none) is selected."""

def resizeEvent(self, event):
    super().resizeEvent(event)
    if self._fitting:
        self.frame_all()@}

Each view says where it draws its keys, \texttt{key\_points}; finding the
key under the mouse and the keys in a box is then the same for both.  A
key is found within seven pixels of its centre, the nearest of several
winning.

@d Find the key under the mouse and the keys in a box
@{def key_points(self):
    """{(channel, index): QPointF} where the keys are drawn."""
    raise NotImplementedError

def _key_at(self, point):
    reach = [(QtCore.QLineF(QtCore.QPointF(point), place).length(), key)
             for key, place in self.key_points().items()]
    reach = [(distance, key) for distance, key in reach if distance <= KEY_REACH]
    return min(reach)[1] if reach else None

def _keys_in(self, box):
    return {key for key, place in self.key_points().items()
            if QtCore.QRectF(box).contains(place)}@}

A drag of keys, of a tangent handle or of a box remembers where it
started, the curves at the press, and the gesture's token.

@d Remember the state of a drag of keys
@{@@dataclasses.dataclass
class _KeyDrag:
    """A drag in a view of keys: kind is 'keys', 'handle', 'box' or 'scrub'."""

    kind: str
    start: QtCore.QPoint
    origins: dict = dataclasses.field(default_factory=dict)
    pressed: tuple = None
    token: int = 0
    end: QtCore.QPoint = None
    moved: bool = False
    toggled: bool = False@}

The left button on a key selects it and starts moving the selection; on
empty space it starts a box.  Each view may first claim a press for
gestures of its own (\texttt{\_press}): the dope sheet for its ruler and
its labels, the curve view for its tangent handles.  The right button
opens the menu of the key under it.

@d Send the mouse on the keys to the gesture it starts
@{def mousePressEvent(self, event):
    self.setFocus(Qt.FocusReason.MouseFocusReason)
    point = event.pos()
    toggled = bool(event.modifiers() & (Qt.KeyboardModifier.ControlModifier
                                        | Qt.KeyboardModifier.ShiftModifier))
    if event.button() == Qt.MouseButton.MiddleButton:
        self._pan, self._fitting = point, False
    elif event.button() == Qt.MouseButton.RightButton:
        key = self._key_at(point)
        if key is not None and key not in self.selected:
            self.selected = {key}
        self.update()
        if self.selected:
            self.show_menu(point)
    elif event.button() == Qt.MouseButton.LeftButton and not self._press(point):
        self._press_key(point, self._key_at(point), toggled)
    self.update()

def _press(self, point):
    """Start a gesture of the view's own at point; True if it did."""
    return False

@<Select a pressed key and start moving it, or start a box@>

@<Follow the mouse while a gesture on keys is under way@>@}

A press on a key makes it the selection, unless it is selected already;
with Ctrl or Shift it goes in or out of the selection.  A press on a
selected key starts a move of all selected keys, and tells the view which
channel was pressed.

@d Select a pressed key and start moving it, or start a box
@{def _press_key(self, point, key, toggled):
    if key is None:
        if not toggled:
            self.selected = set()
        self._drag = _KeyDrag("box", point, end=point, toggled=toggled)
        return
    if toggled:
        self.selected ^= {key}
    elif key not in self.selected:
        self.selected = {key}
    self._chosen(key[0])
    if key in self.selected:
        self._drag = _KeyDrag("keys", point, self.curves(), key,
                              self.document.gesture())

def _chosen(self, channel):
    """Called when a key of channel is pressed."""@}

@d Follow the mouse while a gesture on keys is under way
@{def mouseMoveEvent(self, event):
    point, drag = event.pos(), self._drag
    if self._pan is not None:
        self._pan_by(point - self._pan)
        self._pan = point
    elif drag is not None and drag.kind == "box":
        drag.end = point
    elif drag is not None:
        if not drag.moved and (point - drag.start).manhattanLength() < DRAG_THRESHOLD:
            return
        drag.moved = True
        getattr(self, f"_drag_{drag.kind}_to")(point)
    self.update()

def mouseReleaseEvent(self, event):
    drag, self._drag = self._drag, None
    if event.button() == Qt.MouseButton.MiddleButton:
        self._pan = None
    elif drag is not None and drag.kind == "box":
        inside = self._keys_in(QtCore.QRect(drag.start, event.pos()).normalized())
        self.selected = self.selected | inside if drag.toggled else inside
    self.update()@}

A move of keys computes the new curves from those at the press: the
selected keys of each channel moved by $\delta t$ and, in the curve view,
$\delta v$, where $\delta t$ is the way of the mouse in seconds, rounded
so that the pressed key lands on a frame.  All steps carry the key
\texttt{("keys", token)}.

@d Move the selected keys as one command
@{def _drag_keys_to(self, point):
    drag = self._drag
    channel, index = drag.pressed
    pressed = drag.origins[channel].keys[index].time
    fps = self.document.project.timeline.fps
    way = self.axis.value(point.x()) - self.axis.value(drag.start.x())
    delta = snap_to_frame(pressed + way, fps) - pressed
    change = self._value_change(drag.start, point)
    self._edit(lambda: {c: drag.origins[c].moved_keys(indices, delta, change)
                        for c, indices in by_channel(self.selected).items()},
               "Move keys", ("keys", drag.token))

def _value_change(self, start, point):
    """The change of value that a drag from start to point makes (none here)."""
    return 0.0

def _drag_scrub_to(self, point):
    fps = self.document.project.timeline.fps
    time = snap_to_frame(self.axis.value(point.x()), fps)
    self.document.set_time(max(0.0, film_time(self.document, time)))@}

@d Group selected keys by their channel
@{def by_channel(selected):
    """{channel: sorted indices} of the selected keys."""
    grouped = {}
    for channel, index in sorted(selected):
        grouped.setdefault(channel, []).append(index)
    return grouped@| by_channel @}

The interpolation belongs to a key and rules the segment from it to the
next key.  The menu shows the interpolation of the selected keys checked,
where they all have the same; its entries name their keys.  Deleting keys
may leave a channel without keys, and then without a curve: the input is
no longer animated and has its own value again.

@d Change the interpolation of the selected keys and delete them
@{def set_interpolation(self, interpolation):
    """Give the selected keys the interpolation (one of INTERPOLATIONS)."""
    curves = self.curves()
    self._edit(lambda: {c: curves[c].with_interpolation(indices, interpolation)
                        for c, indices in by_channel(self.selected).items()},
               f"Set {INTERPOLATION_NAMES[interpolation]} Interpolation")

def delete_selected(self):
    """Remove the selected keys."""
    curves, selected = self.curves(), self.selected
    self.selected = set()
    self._edit(lambda: {c: curves[c].without_keys(indices)
                        for c, indices in by_channel(selected).items()},
               "Delete Keys")

def show_menu(self, point):
    """The menu of the selected keys: their interpolation, and Delete."""
    curves = self.curves()
    used = {curves[c].keys[i].interpolation for c, i in self.selected}
    menu = QtWidgets.QMenu(self)
    for interpolation in INTERPOLATIONS:
        action = menu.addAction(INTERPOLATION_NAMES[interpolation])
        action.setShortcut(QtGui.QKeySequence(INTERPOLATION_KEYS[interpolation]))
        action.setCheckable(True)
        action.setChecked(used == {interpolation})
        action.triggered.connect(functools.partial(self.set_interpolation,
                                                   interpolation))
    menu.addSeparator()
    remove = menu.addAction("Delete Keys")
    remove.setShortcut(QtGui.QKeySequence(QtGui.QKeySequence.StandardKey.Delete))
    remove.triggered.connect(self.delete_selected)
    menu.exec(self.mapToGlobal(point))@| set_interpolation show_menu @}

Keys travel through the system's clipboard as text, as nodes do
(section~\ref{sec:clipboard}): each key with its channel, its time from
the earliest copied key, its value, interpolation and handles.  Pasting
reads the text back through the checks of \texttt{Key} and
\texttt{Curve}, so a text edited by hand is refused with the reason.  A
pasted key goes to the channel of the same input and component of the
selected node, where that node has such an input, and replaces a key at
the same time; the pasted keys are selected afterwards.

@d Copy and paste keys at the playhead
@{def copy(self):
    """Put the selected keys on the clipboard."""
    curves = self.curves()
    keys = [(channel, curves[channel].keys[index])
            for channel, index in sorted(self.selected)]
    if keys:
        text = copied_keys_text(keys)
        data = QtCore.QMimeData()
        data.setData(KEYS_MIME_TYPE, text.encode("utf-8"))
        data.setText(text)
        QtWidgets.QApplication.clipboard().setMimeData(data)

@<Paste the keys on the clipboard at the playhead@>@}

@d Paste the keys on the clipboard at the playhead
@{def paste(self):
    """Paste the keys on the clipboard at the playhead."""
    data = QtWidgets.QApplication.clipboard().mimeData()
    node = selected_node(self.document)
    if node is None:
        self._say("Select one node to paste keys into")
        return
    text = (bytes(data.data(KEYS_MIME_TYPE)).decode("utf-8")
            if data.hasFormat(KEYS_MIME_TYPE) else data.text())
    time, sizes = time_in_scene(self.document), animatable_sizes(node)
    pasted = []

    def changed():
        found = dict(self.curves())
        for (name, component), key in read_copied_keys(text):
            if component < sizes.get(name, 0):
                key = dataclasses.replace(key, time=time + key.time)
                curve = found.get((name, component))
                found[name, component] = (Curve((key,)) if curve is None
                                          else curve.with_key(key))
                pasted.append(((name, component), key.time))
        return {channel: found[channel] for channel, _ in pasted}
    if self._edit(changed, "Paste Keys"):
        curves = self.curves()
        self.selected = {(c, curves[c].index_at(t)) for c, t in pasted}@}

The text is a small JSON document, like the clipboard's nodes.

@d Write copied keys as text and read them back
@{def copied_keys_text(keys):
    """The [(channel, Key)] as clipboard text, times from the earliest key."""
    first = min(key.time for _, key in keys)
    entries = []
    for (name, component), key in keys:
        entry = {"input": name, "component": component, "time": key.time - first,
                 "value": key.value, "interpolation": key.interpolation}
        entry.update({side: list(getattr(key, side)) for side in ("left", "right")
                      if getattr(key, side) is not None})
        entries.append(entry)
    return json.dumps({"qde": "keys", "keys": entries}, indent=1)


@<Read copied keys from clipboard text@>@| copied_keys_text @}

Reading takes each entry apart and makes a curve of each key alone, which
runs the checks of a key (a finite time and value, a known interpolation,
handles of the right sign) before anything is pasted.

@d Read copied keys from clipboard text
@{def read_copied_keys(text):
    """[(channel, Key)] of clipboard text; CurveError when it holds no keys."""
    nothing = CurveError("the clipboard holds no QDE keys")
    try:
        document = json.loads(text)
        if not isinstance(document, dict) or document.get("qde") != "keys":
            raise nothing
        found = [((entry["input"], int(entry["component"])),
                  Key(float(entry["time"]), float(entry["value"]),
                      entry.get("interpolation", "smooth"),
                      _pair(entry.get("left")), _pair(entry.get("right"))))
                 for entry in document["keys"]]
    except (TypeError, ValueError, KeyError):
        raise nothing from None
    for _, key in found:
        Curve((key,))
    return found


def _pair(value):
    return None if value is None else (float(value[0]), float(value[1]))


def animatable_sizes(node):
    """{input: number of components} of node's animatable inputs."""
    return {parameter.name: parameter.size for parameter in node.definition.parameters
            if parameter.type in ANIMATABLE_TYPES}@| read_copied_keys animatable_sizes @}

The views answer their keys while they have the keyboard, and claim
those that the window's menus also have (Del, Ctrl+C, Ctrl+V, Ctrl+A)
before the menus see them.

@d Take the keys of a view of keys
@{def _key_action(self, event):
    standard = QtGui.QKeySequence.StandardKey
    for key, action in ((standard.Copy, self.copy), (standard.Paste, self.paste),
                        (standard.SelectAll, self.select_all)):
        if event.matches(key):
            return action
    if event.modifiers() & ~Qt.KeyboardModifier.KeypadModifier:
        return None
    if event.key() in (Qt.Key.Key_Delete, Qt.Key.Key_Backspace) and self.selected:
        return self.delete_selected
    if event.key() == Qt.Key.Key_F:
        return self.frame_all
    for interpolation, letter in INTERPOLATION_KEYS.items():
        if event.key() == QtGui.QKeySequence(letter)[0] and self.selected:
            return functools.partial(self.set_interpolation, interpolation)
    return None

def select_all(self):
    """Select every key the view shows."""
    self.selected = set(self.key_points())
    self.update()@}

The wheel zooms time by a factor of 1.25 a notch about the pointer, the
middle button moves time with the mouse; the curve view adds its value
axis to both.  Framing fits the times of the keys into the view, with a
tenth of their span on either side and at least a second in all.

@d Zoom and pan the time of a view of keys
@{def wheelEvent(self, event):
    notches = event.angleDelta().y() / 120.0
    if notches:
        self._fitting = False
        self._zoom(1.25 ** notches, event.pos(), event.modifiers())
        self.update()

def _zoom(self, factor, point, modifiers):
    self.axis = self.axis.zoomed(factor, point.x())

def _pan_by(self, shift):
    self.axis = self.axis.panned(shift.x())

def frame_all(self):
    """Show all keys, and keep them framed until the user zooms or pans."""
    self._fitting = True
    times = [key.time for curve in self._framed_curves() for key in curve.keys]
    low, high = (min(times), max(times)) if times else (0.0, 10.0)
    margin = max(1.0 - (high - low), 0.0) / 2 + (high - low) / 10
    self.axis = Axis.framing(low - margin, high + margin, self.TIME_LEFT + 8.0,
                             float(max(self.width(), self.TIME_LEFT + 100) - 8))
    self.update()

def _framed_curves(self):
    return list(self.curves().values())@}

Every key edit is made in one place.  The new curves are computed inside
it, so that a refusal of \texttt{Curve} (keys out of order, a handle of
the wrong sign) is caught like a refusal of the command, said in the
status bar, and changes nothing.

@d Run a key edit as one SetCurves, or say why it was refused
@{def _edit(self, changed, text, merge_key=None):
    """Run SetCurves with the curves that changed() gives ({channel: Curve or
    None}); None when refused."""
    node_id = self._node_id
    try:
        curves = changed()
        if not curves or node_id is None:
            return None
        done = self.document.do(animation.SetCurves(
            self.document.scene,
            {(node_id, name, component): curve
             for (name, component), curve in curves.items()}, text,
            merge_key=merge_key))
    except (CurveError, GraphError) as error:
        self._say(str(error))
        return None
    self._say("")
    return done@}

\subsection{The dope sheet}

The dope sheet is a table of time: a column of labels, one row per
animated channel of the selected node, and the ruler above.  The key
$k$ of the channel in row $r$ is drawn at
\[
  \bigl(p(t_k),\ h_{\mathrm{ruler}} + (r + \tfrac12)\,h_{\mathrm{row}}\bigr),
\]
with $p$ the time axis of equation~\eqref{eq:axis}, which starts right of
the labels.  A press on a label, or on a key, chooses that channel for
the curve view; a press in the ruler moves the playhead.

@d Draw the rows and diamonds of the dope sheet
@{class DopeSheet(KeyView):
    """The keys of the selected node: a row per animated channel, a diamond per
    key."""

    channel_chosen = Signal(object)
    TIME_LEFT, ROW_HEIGHT = 130, 20

    def key_points(self):
        rows = self.curves()
        return {(channel, index): QtCore.QPointF(self.axis.pixel(key.time),
                                                 self.row_middle(row))
                for row, (channel, curve) in enumerate(rows.items())
                for index, key in enumerate(curve.keys)}

    def row_middle(self, row):
        """The y of the middle of row."""
        return RULER_HEIGHT + (row + 0.5) * self.ROW_HEIGHT

    def _press(self, point):
        channels = list(self.curves())
        row = math.floor((point.y() - RULER_HEIGHT) / self.ROW_HEIGHT)
        if point.y() < RULER_HEIGHT and point.x() >= self.TIME_LEFT:
            self._drag = _KeyDrag("scrub", point, moved=True)
            self._drag_scrub_to(point)
            return True
        if point.x() < self.TIME_LEFT and 0 <= row < len(channels):
            self._chosen(channels[row])
            return True
        return False

    def _chosen(self, channel):
        self.channel_chosen.emit(channel)

    @<Paint the dope sheet@>@| DopeSheet channel_chosen row_middle @}

Painting draws the label column, headed by the node's id, the ruler,
stripes for the rows, the keys as diamonds, selected ones white, the box
of a box selection and the playhead at the scene time.

@d Paint the dope sheet
@{def paintEvent(self, event):
    painter = QtGui.QPainter(self)
    painter.setRenderHint(QtGui.QPainter.RenderHint.Antialiasing)
    painter.fillRect(self.rect(), QtGui.QColor(43, 43, 46))
    curves, left = self.curves(), self.TIME_LEFT
    painter.fillRect(0, 0, left, self.height(), QtGui.QColor(52, 52, 56))
    painter.fillRect(left, 0, self.width(), RULER_HEIGHT, QtGui.QColor(58, 58, 62))
    node = selected_node(self.document)
    painter.setPen(QtGui.QColor(150, 150, 156))
    painter.drawText(QtCore.QRectF(8, 0, left - 12, RULER_HEIGHT),
                     int(Qt.AlignmentFlag.AlignVCenter), node.id if node else "")
    if not curves:
        painter.setPen(QtGui.QColor(150, 150, 150))
        painter.drawText(self.rect().adjusted(left + 10, RULER_HEIGHT, 0, 0),
                         int(Qt.AlignmentFlag.AlignCenter),
                         "No keys: set one with a key button of the parameters")
    for row, channel in enumerate(curves):
        y = self.row_middle(row)
        if row % 2:
            painter.fillRect(QtCore.QRectF(0, y - self.ROW_HEIGHT / 2, self.width(),
                                           self.ROW_HEIGHT), QtGui.QColor(48, 48, 52))
        painter.setPen(QtGui.QColor(210, 210, 210))
        painter.drawText(QtCore.QRectF(8, y - self.ROW_HEIGHT / 2, left - 12,
                                       self.ROW_HEIGHT),
                         int(Qt.AlignmentFlag.AlignVCenter),
                         channel_label(node, channel))
    painter.setClipRect(left, 0, self.width() - left, self.height())
    draw_ticks(painter, self.axis, self.width(), RULER_HEIGHT, self.unit,
               self.document.project.timeline)
    for key, place in self.key_points().items():
        draw_key(painter, place, key in self.selected)
    draw_box(painter, self._drag)
    playhead = self.axis.pixel(time_in_scene(self.document))
    draw_playhead(painter, playhead, self.height())
    painter.end()@}

Both views draw keys and boxes alike, and name a channel by its input,
with the component's letter for a vector: \texttt{radius},
\texttt{position.y}, \texttt{colour.g}.

@d Draw keys, boxes and the names of channels
@{def channel_label(node, channel):
    """The name of channel of node as the views show it."""
    name, component = channel
    parameter = {p.name: p for p in node.definition.parameters}.get(name)
    if parameter is None or parameter.size == 1:
        return name
    letters = "rgb" if parameter.type == "colour" else "xyzw"
    return f"{name}.{letters[component]}"


def draw_key(painter, place, selected, size=5.5):
    """A key as a diamond at place, white when selected."""
    painter.setPen(QtGui.QPen(QtGui.QColor(20, 20, 20), 1))
    painter.setBrush(QtGui.QColor(255, 255, 255) if selected
                     else QtGui.QColor(240, 190, 40))
    painter.drawPolygon(diamond_polygon(place, size))


def draw_box(painter, drag):
    """The box of a box selection under way."""
    if drag is not None and drag.kind == "box":
        painter.setPen(QtGui.QPen(QtGui.QColor(120, 170, 255), 1,
                                  Qt.PenStyle.DashLine))
        painter.setBrush(QtGui.QColor(120, 170, 255, 40))
        painter.drawRect(QtCore.QRect(drag.start, drag.end).normalized())@| channel_label draw_key draw_box @}

\subsection{The curve view}

The curve view shows one channel: the one chosen in the dope sheet, or
the selected node's first.  Its value axis is the map of
equation~\eqref{eq:axis} with a negative scale, so that values grow
upwards; F frames the keys in both axes, with the values the curve takes
between them, so that a Bézier segment that swings beyond its keys stays
in sight.  The curve itself is drawn as a polyline through its value at
every second pixel, computed by \texttt{Curve.value}, the very function
that the renderer's uniforms come from: what the view shows is what plays.

A selected key shows its tangent handles where a Bézier segment uses
them: its right handle if its own interpolation is Bézier, its left one
if the key before it is.  A handle $(\Delta t, \Delta v)$ is drawn from
the key $(t, v)$ to $(t + \Delta t, v + \Delta v)$; an automatic one,
which the key does not store, is flat and a third of the segment long, as
the curve computes it.  Dragging a handle's end sets that handle to where
the pointer is, its time part kept on its side of the key (at most 0 for
the left handle, at least 0 for the right), through
\texttt{Curve.with\_handles}.

@d Draw one channel as a curve with its keys and handles
@{class CurveView(KeyView):
    """One channel of the selected node as a curve; keys move in time and value,
    Bézier handles with the mouse."""

    def __init__(self, document, parent=None):
        self.channel = None
        self.values = Axis(0.0, -60.0, 200.0)
        super().__init__(document, parent)

    @<Choose the channel that the curve view shows@>

    @<Find the tangent handles of the selected keys@>

    @<Drag a tangent handle and keys in value@>

    @<Zoom, pan and frame both axes of the curve view@>

    @<Paint the curve view@>@| CurveView @}

The channel shown is the one chosen, while the selected node has it, and
the node's first otherwise; a new node starts again from its first.

@d Choose the channel that the curve view shows
@{def show_channel(self, channel):
    """Show the channel (input, component) of the selected node."""
    self.channel = channel
    self.selected = {key for key in self.selected if key[0] == channel}
    self.frame_all()

def shown_channel(self):
    """The channel shown: the chosen one, else the node's first; None if none."""
    curves = self.curves()
    return self.channel if self.channel in curves else next(iter(curves), None)

def _node_changed(self):
    self.channel = None

def key_points(self):
    channel = self.shown_channel()
    if channel is None:
        return {}
    return {(channel, index): QtCore.QPointF(self.axis.pixel(key.time),
                                             self.values.pixel(key.value))
            for index, key in enumerate(self.curves()[channel].keys)}@| show_channel shown_channel @}

@d Find the tangent handles of the selected keys
@{def handle_points(self):
    """{(channel, index, side): (key point, handle point)} of the selected keys'
    handles that a Bézier segment uses."""
    channel, found = self.shown_channel(), {}
    if channel is None:
        return found
    keys = self.curves()[channel].keys
    for index in sorted(i for c, i in self.selected if c == channel):
        key = keys[index]
        sides = []
        if index + 1 < len(keys) and key.interpolation == "bezier":
            third = (keys[index + 1].time - key.time) / 3
            sides.append(("right", key.right or (third, 0.0)))
        if index > 0 and keys[index - 1].interpolation == "bezier":
            third = (key.time - keys[index - 1].time) / 3
            sides.append(("left", key.left or (-third, 0.0)))
        for side, (dt, dv) in sides:
            found[channel, index, side] = (
                self._point(key.time, key.value),
                self._point(key.time + dt, key.value + dv))
    return found

def _point(self, time, value):
    return QtCore.QPointF(self.axis.pixel(time), self.values.pixel(value))@| handle_points @}

@d Drag a tangent handle and keys in value
@{def _press(self, point):
    for handle, (_, end) in self.handle_points().items():
        if QtCore.QLineF(QtCore.QPointF(point), end).length() <= KEY_REACH:
            self._drag = _KeyDrag("handle", point, self.curves(), handle,
                                  self.document.gesture())
            return True
    return False

def _drag_handle_to(self, point):
    drag = self._drag
    channel, index, side = drag.pressed
    origin = drag.origins[channel]
    key = origin.keys[index]
    dt = self.axis.value(point.x()) - key.time
    dv = self.values.value(point.y()) - key.value
    left, right = key.left, key.right
    if side == "left":
        left = (min(dt, 0.0), dv)
    else:
        right = (max(dt, 0.0), dv)
    self._edit(lambda: {channel: origin.with_handles(index, left=left, right=right)},
               "Move Handle", ("handle", drag.token))

def _value_change(self, start, point):
    return self.values.value(point.y()) - self.values.value(start.y())@}

Ctrl with the wheel zooms the values instead of time; the middle button
moves both.  Framing takes the span of the values from the keys, the
handles' ends and the curve sampled between the first key and the last.

@d Zoom, pan and frame both axes of the curve view
@{def _zoom(self, factor, point, modifiers):
    if modifiers & Qt.KeyboardModifier.ControlModifier:
        self.values = self.values.zoomed(factor, point.y())
    else:
        super()._zoom(factor, point, modifiers)

def _pan_by(self, shift):
    super()._pan_by(shift)
    self.values = self.values.panned(shift.y())

def _framed_curves(self):
    channel = self.shown_channel()
    return [] if channel is None else [self.curves()[channel]]

def frame_all(self):
    super().frame_all()
    values = []
    for curve in self._framed_curves():
        first, last = curve.keys[0].time, curve.keys[-1].time
        values += [curve.value(first + (last - first) * i / 200) for i in range(201)]
        values += [key.value for key in curve.keys]
    values += [self.values.value(end.y()) for _, end in self.handle_points().values()]
    low, high = (min(values), max(values)) if values else (0.0, 1.0)
    margin = max(high - low, 1e-3) / 8
    self.values = Axis.framing(low - margin, high + margin,
                               float(max(self.height(), RULER_HEIGHT + 60) - 8),
                               RULER_HEIGHT + 8.0)
    self.update()@}

The curve view paints a grid of round values (the ticks of a ruler on
the value axis), the ruler of time, the curve, the handles of the
selected keys, the keys, the box of a selection and the playhead, and
names its channel in the top right corner, away from the values of the
grid.

@d Paint the curve view
@{def paintEvent(self, event):
    painter = QtGui.QPainter(self)
    painter.setRenderHint(QtGui.QPainter.RenderHint.Antialiasing)
    painter.fillRect(self.rect(), QtGui.QColor(43, 43, 46))
    for tick in ruler_ticks(self.values, self.height(), spacing=40.0):
        if tick.major:
            y = self.values.pixel(tick.time)
            painter.setPen(QtGui.QColor(62, 62, 68))
            painter.drawLine(QtCore.QLineF(0, y, self.width(), y))
            painter.setPen(QtGui.QColor(150, 150, 156))
            painter.drawText(QtCore.QPointF(4, y - 3), tick.label)
    painter.fillRect(0, 0, self.width(), RULER_HEIGHT, QtGui.QColor(58, 58, 62))
    draw_ticks(painter, self.axis, self.width(), RULER_HEIGHT, self.unit,
               self.document.project.timeline)
    channel = self.shown_channel()
    if channel is not None:
        self._paint_channel(painter, channel)
    draw_box(painter, self._drag)
    playhead = self.axis.pixel(time_in_scene(self.document))
    draw_playhead(painter, playhead, self.height())
    painter.end()

@<Paint the curve of a channel with its handles and keys@>@}

The curve is drawn over the whole width, beyond the keys too, where it
holds or cycles; the handles go under the keys, which stay on top.

@d Paint the curve of a channel with its handles and keys
@{def _paint_channel(self, painter, channel):
    curve = self.curves()[channel]
    line = QtGui.QPolygonF([self._point(self.axis.value(x),
                                        curve.value(self.axis.value(x)))
                            for x in range(0, self.width() + 2, 2)])
    painter.setPen(QtGui.QPen(QtGui.QColor(110, 200, 255), 1.6))
    painter.drawPolyline(line)
    painter.setPen(QtGui.QPen(QtGui.QColor(200, 200, 200), 1))
    for start, end in self.handle_points().values():
        painter.drawLine(QtCore.QLineF(start, end))
        painter.drawEllipse(end, 3.5, 3.5)
    for key, place in self.key_points().items():
        draw_key(painter, place, key in self.selected)
    painter.setPen(QtGui.QColor(220, 220, 220))
    painter.drawText(QtCore.QRectF(0, RULER_HEIGHT + 2, self.width() - 8, 20),
                     int(Qt.AlignmentFlag.AlignRight),
                     channel_label(selected_node(self.document), channel))@}

\section{The panels in the window}
\label{sec:animation-window}

The window of chapter~\ref{chap:editor} makes the panels of this chapter
for every document it shows, in three docks along its bottom: the time
line above, the dope sheet and the curves side by side below it, and it
uses the keyed parameter view in place of the plain one.  It joins them in
three ways: a channel chosen in the dope sheet is shown in the curve
view; the unit of the time line's ruler is that of the other two rulers;
and the actions of the transport are the window's Playback menu and work
in the dope sheet, the curve view and the render view as in the time
line.  The render view shows the current scene at the scene time of the
playhead, again whenever the playhead moves, the scene changes or the
clips do.

@d Join the panels of the animation editor in the window
@{def _join_animation_panels(self):
    self.dope_sheet.channel_chosen.connect(self.curve_view.show_channel)
    for view in (self.dope_sheet, self.curve_view):
        self.timeline.unit_changed.connect(view.set_unit)
    actions = self.timeline.transport_actions
    self.playback_menu.clear()
    self.playback_menu.addActions(actions)
    for action in self.render_view.actions():
        self.render_view.removeAction(action)
    for widget in (self.dope_sheet, self.curve_view, self.render_view):
        widget.addActions(actions)

def _show_time(self, *_):
    self.render_view.set_time(time_in_scene(self.document))@}

\section{How the animation editor is tested}
\label{sec:animation-editor-tests}

The tests are in two parts.  The arithmetic of
section~\ref{sec:time-axis} and after is tested without a window: the
axis and its zoom, the ticks of the ruler in each unit, the steps of the
playhead, the loop, the parts of a clip and what a drag makes of them.
The panels are tested as the user uses them, under the virtual X server
of the test harness, with real clicks, key presses and mouse drags:

\begin{itemize}
\item keys are set with the key button of an input at two positions of the
  playhead, the second one's value is typed into the field (auto-key), and
  the button shows a key here, between, before and after; in the dope
  sheet a drag moves one key by one second and is one undo step; the key
  L makes the first key linear, and the curve then has the value of a
  straight line between the keys; undoing everything gives the project's
  text of the start, byte for byte;
\item in the curve view, a drag of the automatic handle of a Bézier key
  sets the handle and bends the curve, a drag of a key moves it in value,
  a box selects keys, Ctrl+C and Ctrl+V copy them to the playhead, Del
  removes them; each is one undo step;
\item in the time line, two scenes dragged from the scene tree and dropped
  on the track become clips, and a third dropped inside one of them is
  refused with the reason; a clip is moved and trimmed at both ends by
  drags, each one undo step, a trim from the start keeping the picture in
  place; a move onto the other clip is refused with the reason in the
  status bar; a Shift drag in the ruler sets the loop range, and a press
  there moves the playhead; Del removes a clip; undo gives back the
  start;
\item with the keyboard in the time line, $\rightarrow$ and $\leftarrow$
  move the playhead by one frame, End and Home go to the ends,
  Shift+$\rightarrow$ goes to the next key, and Space plays by the clock
  and pauses;
\item in the editor's window, the Playback menu has the transport's
  actions and $\rightarrow$ works in the render view; a channel chosen in
  the dope sheet is the curve view's; the playhead entering a clip of
  another scene makes it the current scene, and moving within the clip
  does not take back a scene chosen since.
\end{itemize}

The tests of drags count the steps of the history; they were checked once
against views whose drags give no merge key, and then fail: a drag of six
moves of the mouse is six undo steps.

@o tests/test_animation_editor.py
@{# Tangled from chapters/animation-editor.w: edit the chapter, not this file.
"""The panels of chapter 'The animation editor': the arithmetic without a window,
the time line, key buttons, dope sheet and curve view with real mouse and keys."""

@<Import for the animation editor tests@>


@<Test the axis, the ruler and the steps of the playhead@>


@<Test the parts of a clip and what a drag makes of them@>


@<Show the panels of the animation editor for a test@>


@<Test keys set in the parameter view and edited in the dope sheet@>


@<Test the curve view's handles, moves in value, box, copy and paste@>


@<Test clips dropped, moved, trimmed and refused on the time line@>


@<Test the keys of the transport@>


@<Test the panels joined in the editor's window@>@}

@d Import for the animation editor tests
@{import json
import types
from pathlib import Path

import pytest
from harness import drag

from qde.app import Document, Recovery, animation, commands
from qde.editor.key_buttons import KeyedParameterView
from qde.editor.key_views import CurveView, DopeSheet
from qde.editor.qt import Qt, QtCore, QtGui, QtWidgets
from qde.editor.scene_tree import SCENE_MIME_TYPE, SceneTree
from qde.editor.timeline import TimelinePanel
from qde.editor.timing import (Axis, clip_part, dragged_clip, frame_step, looped,
                               neighbour_time, ruler_ticks, time_text)
from qde.editor.window import MainWindow
from qde.model import Clip
from qde.model.curves import Curve, Key
from qde.model.project import project_document

DEMO = Path(__file__).resolve().parent.parent / "qde" / "projects" / "demo.json"
SHIFT = Qt.KeyboardModifier.ShiftModifier


def text(document):
    """The document as the text of its file."""
    return json.dumps(project_document(document.project), indent=2)@}

The axis keeps the value under the pointer when it zooms, and the ruler
chooses its steps as section~\ref{sec:time-axis} says: at 100 pixels a
second, labels every second with minor ticks every fifth, every 50
frames at 30 frames a second, and every bar (two seconds at 120 beats a
minute) with a tick per beat.

@d Test the axis, the ruler and the steps of the playhead
@{def test_an_axis_maps_back_and_forth_and_zooms_about_the_pointer():
    axis = Axis(-0.5, 80.0, 130.0)
    assert axis.value(axis.pixel(3.25)) == pytest.approx(3.25)
    zoomed = axis.zoomed(2.0, 400.0)
    assert zoomed.value(400.0) == pytest.approx(axis.value(400.0))
    assert zoomed.scale == 160.0
    framed = Axis.framing(2.0, 4.0, 300.0, 100.0)
    assert framed.pixel(2.0) == 300.0 and framed.pixel(4.0) == pytest.approx(100.0)
    assert Axis.framing(1.0, 1.0, 0.0, 10.0).pixel(1.0) == pytest.approx(5.0)


def test_the_ruler_has_round_steps_in_seconds_frames_and_bars():
    axis = Axis(0.0, 100.0, 0.0)
    seconds = ruler_ticks(axis, 400)
    assert [t.label for t in seconds if t.major] == ["0", "1", "2", "3", "4"]
    assert len(seconds) == 21
    frames = ruler_ticks(axis, 400, "frames", fps=30.0)
    assert [t.label for t in frames if t.major] == ["0", "50", "100"]
    bars = ruler_ticks(axis, 400, "bars", beat=0.5, beats_per_bar=4)
    assert [t.label for t in bars if t.major] == ["1", "2", "3"]
    assert [t.time for t in bars][:3] == [0.0, 0.5, 1.0]
    close = ruler_ticks(Axis(0.0, 300.0, 0.0), 600, "bars", beat=0.5)
    assert [t.label for t in close][:3] == ["1.1", "1.2", "1.3"]
    assert time_text(2.25, "bars", beat=0.5) == "bar 2 beat 1.50"
    assert time_text(2.0, "frames", fps=24.0) == "frame 48"


@<Test the steps of the playhead and the loop@>@}

A step from a time between two frames goes to the nearer boundary on its
side; a step left from frame 0 stays there.

@d Test the steps of the playhead and the loop
@{def test_the_playhead_steps_to_frame_boundaries_and_loops():
    assert frame_step(1.0, 30.0, 1) == pytest.approx(31 / 30)
    assert frame_step(1.01, 30.0, -1) == pytest.approx(1.0)
    assert frame_step(1.01, 30.0, 1) == pytest.approx(31 / 30)
    assert frame_step(0.0, 30.0, -1) == 0.0
    assert neighbour_time([1.0, 2.0, 3.0], 2.0, 1) == 3.0
    assert neighbour_time([1.0, 2.0, 3.0], 2.0, -1) == 1.0
    assert neighbour_time([1.0, 2.0], 2.0, 1) is None
    assert looped(4.5, 1.0, 3.0) == pytest.approx(2.5)
    assert looped(2.5, 1.0, 3.0) == 2.5@}

A trim from the start moves the start and the offset together, so the
local time at every time the clip still covers stays the same; a clip
keeps at least one frame.

@d Test the parts of a clip and what a drag makes of them
@{def test_a_clip_has_two_edges_and_a_body_and_a_trim_keeps_the_picture():
    assert [clip_part(x, 100, 200) for x in (99, 101, 150, 198)] == [
        None, "start", "body", "end"]
    assert [clip_part(x, 100, 106) for x in (101, 103, 105)] == [
        "start", "body", "end"]
    start, duration, offset = dragged_clip(2.0, 4.0, 0.5, "start", 1.0, 1 / 30)
    assert (start, duration, offset) == (3.0, 3.0, 1.5)
    local = lambda t, s, o: t - s + o  # noqa: E731
    assert local(4.0, start, offset) == local(4.0, 2.0, 0.5)
    assert dragged_clip(2.0, 4.0, 0.0, "start", -1.0, 1 / 30) == (2.0, 4.0, 0.0)
    assert dragged_clip(2.0, 4.0, 0.0, "end", -9.0, 0.1) == (2.0, 0.1, 0.0)
    assert dragged_clip(2.0, 4.0, 0.0, "body", -5.0, 0.1) == (0.0, 4.0, 0.0)@}

The panels are tested one at a time, each in a window of its own, on a
new document: its root scene holds a sphere, a camera and a light, and its
time line one clip of the root scene from 0 to 10 seconds, in which the
scene time is the film's.  The harness's drags work on a view's viewport;
a plain widget is its own.

@d Show the panels of the animation editor for a test
@{def shown(qtbot, widget, width=900, height=300):
    """widget in an active window of its own, with its status messages kept in
    widget.messages."""
    qtbot.addWidget(widget)
    widget.resize(width, height)
    with qtbot.waitExposed(widget):
        widget.show()
    with qtbot.waitActive(widget):
        widget.activateWindow()
    widget.messages = []
    widget.status_message.connect(widget.messages.append)
    return widget


def surface(widget):
    """A widget as the harness's drag wants it: something with a viewport."""
    return types.SimpleNamespace(viewport=lambda: widget)


def click(qtbot, widget, point, modifier=Qt.KeyboardModifier.NoModifier):
    qtbot.mouseClick(widget, Qt.MouseButton.LeftButton, modifier, point)


@@pytest.fixture
def document():
    made = Document.new()
    made.select_nodes({"sphere"})
    return made@}

The first test is the session of the issue: keys through the key button
at two positions of the playhead, the second one's value typed, the key
moved in the dope sheet, its neighbour made linear, the curve checked,
and all of it undone.

@d Test keys set in the parameter view and edited in the dope sheet
@{def test_keys_set_with_the_key_button_are_moved_retimed_and_undone(qtbot, document):
    original = text(document)
    view = shown(qtbot, KeyedParameterView(document), 420, 420)
    button = view.key_buttons["radius"]
    assert button.state == "none" and "camera" not in view.key_buttons
    document.set_time(1.0)
    qtbot.mouseClick(button, Qt.MouseButton.LeftButton)
    document.set_time(3.0)
    qtbot.mouseClick(view.key_buttons["radius"], Qt.MouseButton.LeftButton)
    field = view.editors["radius"].field
    field.setFocus()
    field.selectAll()
    qtbot.keyClicks(field, "2")
    qtbot.keyClick(field, Qt.Key.Key_Return)
    (curve,) = document.scene.graph.node("sphere").curves["radius"]
    assert [(key.time, key.value) for key in curve.keys] == [(1.0, 1.0), (3.0, 2.0)]
    states = {}
    for time in (3.0, 2.0, 4.0, 0.5):
        document.set_time(time)
        states[time] = view.key_buttons["radius"].state
    assert states == {3.0: "here", 2.0: "between", 4.0: "before", 0.5: "after"}
    assert view.editors["radius"].field.value() == 1.0
    @<Move the later key in the dope sheet and make the earlier one linear@>
    steps = 0
    while document.undo():
        steps += 1
    assert steps == 5 and text(document) == original@}

A drag of the diamond of the key at 3 seconds to the place of 2 seconds is
one undo step; the key L then makes the first key linear, and the value
half way between the keys is half way between their values.

@d Move the later key in the dope sheet and make the earlier one linear
@{sheet = shown(qtbot, DopeSheet(document))
points = sheet.key_points()
late, early = points[("radius", 0), 1], points[("radius", 0), 0]
target = QtCore.QPointF(sheet.axis.pixel(2.0), late.y())
drag(surface(sheet), late.toPoint(), target.toPoint())
sphere = document.scene.graph.node("sphere")
assert [key.time for key in sphere.curves["radius"][0].keys] == [1.0, 2.0]
assert document.history.undo_text == "Move keys"
click(qtbot, sheet, early.toPoint())
assert sheet.selected == {(("radius", 0), 0)}
qtbot.keyClick(sheet, Qt.Key.Key_L)
assert sphere.curves["radius"][0].keys[0].interpolation == "linear"
assert sphere.value_at("radius", 1.5) == pytest.approx(1.5)
assert sphere.value_at("radius", 1.25) == pytest.approx(1.25)@}

The curve view is tested on a curve of two keys made by a command, the
first a Bézier key with automatic handles.  Its right handle, dragged 40
pixels up, gets the value of those pixels and lifts the curve after the
key; the second key, dragged 30 pixels down, loses the value of those
pixels and stays at its time.

@d Test the curve view's handles, moves in value, box, copy and paste
@{def test_the_curve_view_moves_handles_and_keys_and_copies_keys(qtbot, document):
    original = text(document)
    document.do(animation.SetCurves(document.scene, {("sphere", "radius", 0): Curve((
        Key(0.0, 1.0, "bezier"), Key(2.0, 2.0)))}, "Keys"))
    view = shown(qtbot, CurveView(document), 700, 320)
    sphere = document.scene.graph.node("sphere")
    before = sphere.value_at("radius", 0.5)
    click(qtbot, view, view.key_points()[("radius", 0), 0].toPoint())
    ((handle, (_, end)),) = view.handle_points().items()
    assert handle == (("radius", 0), 0, "right")
    drag(surface(view), end.toPoint(), end.toPoint() - QtCore.QPoint(0, 40))
    rise = 40 / abs(view.values.scale)
    (curve,) = sphere.curves["radius"]
    assert curve.keys[0].right == pytest.approx((2 / 3, rise), abs=0.02)
    assert sphere.value_at("radius", 0.5) > before
    assert document.history.undo_text == "Move Handle"
    late = view.key_points()[("radius", 0), 1].toPoint()
    drag(surface(view), late, late + QtCore.QPoint(0, 30))
    key = sphere.curves["radius"][0].keys[1]
    assert key.time == 2.0
    assert key.value == pytest.approx(2.0 - 30 / abs(view.values.scale), abs=1e-6)
    @<Box-select, copy, paste and delete keys in the curve view@>
    while document.undo():
        pass
    assert text(document) == original@}

A box from the top left corner to the bottom right one selects both keys;
pasted at the playhead at 5 seconds, they make keys at 5 and 7, which Del
removes again.

@d Box-select, copy, paste and delete keys in the curve view
@{drag(surface(view), QtCore.QPoint(2, 30), QtCore.QPoint(698, 318))
assert view.selected == {(("radius", 0), 0), (("radius", 0), 1)}
view.setFocus()
qtbot.keyClick(view, Qt.Key.Key_C, Qt.KeyboardModifier.ControlModifier)
document.set_time(5.0)
qtbot.keyClick(view, Qt.Key.Key_V, Qt.KeyboardModifier.ControlModifier)
keys = sphere.curves["radius"][0].keys
assert [k.time for k in keys] == [0.0, 2.0, 5.0, 7.0]
assert keys[2].right == keys[0].right and keys[3].value == keys[1].value
assert view.selected == {(("radius", 0), 2), (("radius", 0), 3)}
qtbot.keyClick(view, Qt.Key.Key_Delete)
assert [k.time for k in sphere.curves["radius"][0].keys] == [0.0, 2.0]@}

The time line starts without clips here, the new document's one clip
removed, so that two scenes can be dropped where the test wants them.  The
drop is the drag enter, move and drop events that Qt sends, carrying what
the scene tree puts in a drag (its own drag runs a loop of its own that
waits for the window system).  The track is shown at 60 pixels a second,
so that a pixel is less than a frame.

@d Test clips dropped, moved, trimmed and refused on the time line
@{def drop_scene(tree, track, name, time):
    """Drag the scene called name from the tree onto the track at time."""
    match = Qt.MatchFlag.MatchExactly | Qt.MatchFlag.MatchRecursive
    item = tree.findItems(name, match)
    data = tree.mimeData(item)
    assert data.hasFormat(SCENE_MIME_TYPE)
    point, copy = track.point_at(time), Qt.DropAction.CopyAction
    none = Qt.KeyboardModifier.NoModifier
    for kind in (QtGui.QDragEnterEvent, QtGui.QDragMoveEvent):
        QtWidgets.QApplication.sendEvent(track, kind(point, copy, data,
                                                     Qt.MouseButton.LeftButton, none))
    QtWidgets.QApplication.sendEvent(track, QtGui.QDropEvent(
        QtCore.QPointF(point), copy, data, Qt.MouseButton.LeftButton, none))


def test_clips_are_dropped_moved_trimmed_and_refused(qtbot, document):
    original, timeline = text(document), document.project.timeline
    scenes = document.project.scenes
    for name in ("Intro", "Outro"):
        document.do(commands.CreateScene(scenes, name))
    document.do(animation.RemoveClip(timeline, timeline.clips[0]))
    tree = shown(qtbot, SceneTree(document), 200, 300)
    panel = shown(qtbot, TimelinePanel(document), 1000, 120)
    track = panel.track
    track.set_axis(Axis(-0.5, 60.0, 0.0))
    drop_scene(tree, track, "Intro", 1.0)
    drop_scene(tree, track, "Outro", 8.0)
    assert [(c.scene.name, c.start, c.end) for c in timeline.clips] == [
        ("Intro", 1.0, 6.0), ("Outro", 8.0, 13.0)]
    drop_scene(tree, track, "Outro", 3.0)
    assert len(timeline.clips) == 2 and "overlap" in panel.messages[-1]
    @<Move and trim the first clip, and refuse a move onto the second@>
    qtbot.keyClick(track, Qt.Key.Key_Delete)
    assert [c.scene.name for c in timeline.clips] == ["Intro"]
    steps = 0
    while document.undo():
        steps += 1
    assert steps == 10 and text(document) == original@}

Each drag is one step of the history (ten steps in all, from the two new
scenes to the deleted clip); the trim of the start keeps the
local time of the clip's last frame.  The move that would overlap the
second clip says so and leaves the first where it was.

@d Move and trim the first clip, and refuse a move onto the second
@{def way(seconds):
    return QtCore.QPoint(round(seconds * track.axis.scale), 0)

middle = track.clip_rect(timeline.clips[0]).center()
drag(surface(track), middle, middle + way(1.0))
assert (timeline.clips[0].start, timeline.clips[0].end) == (2.0, 7.0)
assert document.history.undo_text == "Change Clip Intro"
box = track.clip_rect(timeline.clips[0])
end = QtCore.QPoint(box.right() - 1, box.center().y())
drag(surface(track), end, end - way(0.5))
start = QtCore.QPoint(box.left() + 1, box.center().y())
local = timeline.clips[0].local_time(6.0)
drag(surface(track), start, start + way(1.0))
clip = timeline.clips[0]
assert (clip.start, clip.end, clip.offset) == (3.0, 6.5, 1.0)
assert clip.local_time(6.0) == pytest.approx(local)
middle = track.clip_rect(clip).center()
drag(surface(track), middle, middle + way(4.0), steps=1)
assert timeline.clips[0] is clip and "overlap" in panel.messages[-1]
drag(surface(track), track.point_at(2.0, "ruler"), track.point_at(4.0, "ruler"),
     modifier=SHIFT)
assert timeline.loop == (2.0, 4.0) and document.history.undo_text == "Set loop"
click(qtbot, track, track.point_at(3.0, "ruler"))
assert document.time == 3.0
click(qtbot, track, track.clip_rect(timeline.clips[1]).center())@}

The keys of the transport are given to the time line, as the user gives
them with the keyboard in it.  Playing follows the clock: a fifth of a
second of playing moves the playhead by about that.

@d Test the keys of the transport
@{def test_the_transport_steps_frames_jumps_to_keys_and_plays(qtbot, document):
    panel = shown(qtbot, TimelinePanel(document), 900, 120)
    track, frame = panel.track, 1 / document.project.timeline.fps
    track.setFocus()
    qtbot.keyClick(track, Qt.Key.Key_Right)
    qtbot.keyClick(track, Qt.Key.Key_Right)
    assert document.time == pytest.approx(2 * frame)
    qtbot.keyClick(track, Qt.Key.Key_Left)
    assert document.time == pytest.approx(frame)
    qtbot.keyClick(track, Qt.Key.Key_End)
    assert document.time == 10.0
    qtbot.keyClick(track, Qt.Key.Key_Home)
    assert document.time == 0.0 and panel.time_label.text() == "0.00 s"
    for time in (0.5, 2.0):
        document.do(animation.key_input(document.scene, "sphere", "radius", time))
    qtbot.keyClick(track, Qt.Key.Key_Right, SHIFT)
    qtbot.keyClick(track, Qt.Key.Key_Right, SHIFT)
    assert document.time == 2.0
    qtbot.keyClick(track, Qt.Key.Key_Left, SHIFT)
    assert document.time == 0.5
    qtbot.keyClick(track, Qt.Key.Key_Space)
    assert panel.is_playing
    qtbot.wait(200)
    qtbot.keyClick(track, Qt.Key.Key_Space)
    assert not panel.is_playing and 0.6 < document.time < 1.5@}

\section{The picture of this chapter}
\label{sec:animation-figure}

The picture at the start of this chapter is made by \texttt{make pdf}
with a small program of its own, \texttt{python -m
qde.editor.animation\_figure PNG}, which does what a user would do to get
the same view: it opens the demo film in the editor's window, with
settings and a recovery folder of its own as the editor's screenshot run
has, selects the node whose keys show the most (as said below), moves the
playhead into the node's clip, sets a loop range over that clip (a
command, in a document that is never saved), shows in the curve view the
channel with the most keys, selects its keys so that their tangent
handles show, waits until the render view has refined its picture, and
writes a picture of the window.
Without a display it starts a virtual X server of its own.

@o qde/editor/animation_figure.py
@{# Tangled from chapters/animation-editor.w: edit the chapter, not this file.
"""python -m qde.editor.animation_figure PNG [PROJECT]: the editor with a film (the
demo's by default) at a moment of it, a node with keys selected."""

@<Import for the animation figure@>

DEMO = Path(qde.__file__).parent / "projects" / "demo.json"


def main(argv=None):
    """Write the picture of the animation editor to the PNG named in argv."""
    path, *project = sys.argv[1:] if argv is None else argv
    server = None
    if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        server = VirtualDisplay()
    try:
        return _shoot(Path(path), Path(project[0]) if project else DEMO)
    finally:
        if server is not None:
            server.stop()


@<Open the demo film and show the node with the most keys@>


@<Find the moment of the film that the picture shows@>


@<Show the moment of the film in the window@>


if __name__ == "__main__":
    sys.exit(main())@}

@d Open the demo film and show the node with the most keys
@{def _shoot(path, project):
    use_gl33_core()
    application = QtWidgets.QApplication(sys.argv[:1])
    window = MainWindow.on_its_own()
    window.show()
    if not window.open_file(project):
        return 1
    _show_moment(window)
    try:
        window.save_picture(path)
    except FileWriteError as error:
        print(f"qde.editor.animation_figure: {error}", file=sys.stderr)
        return 1
    window.ask_save_changes = lambda: "discard"
    window.close()
    return 0@}

The node shown is the one of all scenes on the time line whose keys have
the most tangent handles set by hand, then the most kinds of
interpolation, then the most keys, so that the curve view has the most to
show; the channel is the one of its channels with the most keys, and the
clip the first one that shows the node's scene.  The playhead stands
at two fifths of the clip.

@d Find the moment of the film that the picture shows
@{def _moment(project):
    """(clip, node, channel) that the picture shows; (None, None, None) if the film
    has no keys."""
    found = []
    for clip in project.timeline.clips:
        for node in clip.scene.graph.nodes:
            curves = node_curves(node)
            keys = [key for curve in curves.values() for key in curve.keys]
            if curves:
                score = (sum(key.left is not None or key.right is not None
                             for key in keys),
                         len({key.interpolation for key in keys}), len(keys))
                channel = max(curves, key=lambda c: len(curves[c].keys))
                found.append((score, clip, node, channel))
    if not found:
        return None, None, None
    return max(found, key=lambda entry: entry[0])[1:]@}

A film without keys still makes a picture, of its first clip, and the
program says that the dope sheet and the curves are empty.

@d Show the moment of the film in the window
@{def _show_moment(window):
    document = window.document
    clip, node, channel = _moment(document.project)
    if clip is None:
        print("qde.editor.animation_figure: the film has no keys: the dope sheet "
              "and the curves are empty", file=sys.stderr)
        clip = document.project.timeline.clips[0]
    document.set_time(clip.start + 0.4 * clip.duration)
    document.select_scene(clip.scene)
    document.do(animation.SetTimeline(document.project.timeline,
                                      loop=(clip.start, clip.end)))
    if node is not None:
        document.select_nodes({node.id})
        window.curve_view.show_channel(channel)
        window.curve_view.select_all()
        window.curve_view.frame_all()@}

The window is the editor's own, with settings and a recovery folder of
the test's, as in the editor's tests (chapter~\ref{chap:editor}).

@d Test the panels joined in the editor's window
@{def test_the_window_joins_the_panels_and_follows_the_playhead(qtbot, tmp_path):
    settings = QtCore.QSettings(str(tmp_path / "editor.ini"),
                                QtCore.QSettings.Format.IniFormat)
    window = MainWindow(settings, Recovery(tmp_path / "recovery"))
    window.ask_save_changes = lambda: "discard"
    qtbot.addWidget(window)
    with qtbot.waitExposed(window):
        window.show()
    with qtbot.waitActive(window):
        window.activateWindow()
    document, scenes = window.document, window.document.project.scenes
    assert [a.text() for a in window.playback_menu.actions()][:3] == [
        "Play / Pause", "Go to Start", "Go to End"]
    view = window.render_view
    view.setFocus()
    qtbot.keyClick(view, Qt.Key.Key_Right)
    assert document.time == pytest.approx(1 / document.project.timeline.fps)
    document.select_nodes({"point_light"})
    document.do(animation.key_input(document.scene, "point_light", "position", 0.0))
    click(qtbot, window.dope_sheet, QtCore.QPoint(20, round(
        window.dope_sheet.row_middle(1))))
    assert window.curve_view.shown_channel() == ("position", 1)
    intro = document.do(commands.CreateScene(scenes, "Intro")).scene
    document.do(animation.AddClip(document.project.timeline, Clip(intro, 10.0, 5.0)))
    document.set_time(12.0)
    assert document.scene is intro
    document.select_scene(scenes.root)
    document.set_time(12.5)
    assert document.scene is scenes.root@}
