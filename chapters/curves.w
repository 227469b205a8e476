\chapter{Animation curves}
\label{chap:curves}

An animated parameter is a function of time.  The user does not write
that function down; they set \emph{keys}, values at chosen times, and say
for each key how the value goes on from there to the next key.  The
function that joins the keys is the parameter's \emph{curve}.  This chapter
defines curves: the kinds of interpolation between keys, what a curve does
before its first key and after its last, and the few ways in which the
editor changes one.  It is pure mathematics in the domain layer, with no
Qt and no OpenGL, so that the editor's curve view, the player and the tests
all evaluate the very same function.

A key is a time $t_i$ in seconds, a value $v_i$ and the name of the
interpolation from $t_i$ to $t_{i+1}$.  There are four, chosen so that each
answers one need of an animator:
\begin{description}
\item[constant] holds $v_i$ until the next key, where the value jumps: a
  light switched on, a shape swapped for another, a cut.
\item[linear] goes at constant speed: a rotation that turns evenly, a
  camera that travels without easing.
\item[smooth] passes through the keys without corners and without ever
  leaving the range of two neighbouring keys: the default, because it does
  what an animator expects of a curve they have not shaped by hand.
\item[bezier] is shaped by hand, with two tangent handles at every key, the
  form that Blender's graph editor, After Effects and most other animation
  systems offer~\cite{blender-fcurves}.
\end{description}
Outside its keys a curve either \emph{holds} the value of its end key or
\emph{cycles}, repeating the keys over and over with the period
$t_n - t_0$, for a light that blinks or a shape that breathes.  A cycle
starts each period at the first key's value, so it runs on without a jump
where the last key repeats the first one's value.  Figure~\ref{fig:curves}
shows the four interpolations on the same keys.
\paragraph{Vectors animate per component.}
A parameter of a vector type (a position, a size, a colour) has one curve
per component, not one curve of vectors.  This is Blender's way: an
F-curve animates one number, and the location of an object has three of
them, indexed 0, 1 and~2~\cite{blender-fcurves}.  The reasons are those of
the editor.  A handle is a point in the plane of time and value, so it can
be drawn and dragged in a curve view only for a scalar; a handle in
$(t, \mathbb{R}^3)$ could not be shown.  Components are keyed
independently: an animator raises a ball (its $y$) without touching its
$x$ and $z$, and keys its height at other times than its sideways drift.
And the per-component curves keep every promise of this chapter: a smooth
curve of each component stays in the range of its keys, so a smoothly
animated position stays within the box of its two neighbouring keys.  A
vector whose components are all keyed at the same times moves, with
constant and linear keys, exactly as a curve of vectors would; a smooth
curve that never overshoots is defined for numbers only, and so is made of
its components anyway.

@o qde/model/curves.py
@{# Tangled from chapters/curves.w: edit the chapter, not this file.
"""Animation curves: keys in time, the interpolation from each key to the next, and
what a curve does before its first and after its last key."""

@<Import for the curves module@>

INTERPOLATIONS = ("constant", "linear", "smooth", "bezier")
EXTRAPOLATIONS = ("hold", "cycle")


@<Name the place of a bad curve@>


@<Hold one key of a curve@>


@<Evaluate a curve through its keys@>


@<Check the parts of a curve@>


@<Find the slopes of the smooth interpolation@>


@<Evaluate a cubic Hermite segment@>


@<Give a Bézier segment its handles@>


@<Evaluate a Bézier segment@>


@<Solve the Bézier segment for its parameter@>@}

\begin{figure}[ht]
\centering
\includegraphics[width=\textwidth]{figures/curves.pdf}
\caption{The four interpolations through the same four keys (black), held
before the first key and cycled after the last (grey), where each period
starts again at the first key's value.  The smooth curve
stays flat between the two keys of equal value, where the Catmull--Rom
curve (dotted) overshoots them; the Bézier curve follows its handles
(orange), automatic at the second key.}
\label{fig:curves}
\end{figure}

\section{Keys and curves}

A key is a small frozen value, like the other values of the domain: a
curve never changes, an edit makes a new curve (section~\ref{sec:curve-edits}),
and the undo history keeps the old one.  The two handles of a key are
\emph{relative} to it, $(\Delta t, \Delta v)$, so that moving a key moves
its handles along; the left handle points back in time ($\Delta t \le 0$),
the right one forward ($\Delta t \ge 0$).  A handle that is
\texttt{None} is automatic (section~\ref{sec:bezier}).  A key's left handle
matters only when the segment before it is a Bézier, its right one only
when its own interpolation is.

@d Hold one key of a curve
@{@@dataclass(frozen=True)
class Key:
    """A value at a time (seconds), and how the curve goes on to the next key.

    left and right are the Bezier handles (dt, dv) before and after the key, relative
    to it: dt <= 0 on the left, dt >= 0 on the right; None: an automatic handle."""

    time: float
    value: float
    interpolation: str = "smooth"
    left: tuple = None
    right: tuple = None@| Key @}

An error says what is wrong and where in the curve, as the errors of
documents do (chapter~\ref{chap:node-definitions}): the place, such as
\texttt{keys[2].time}, and the reason.  It keeps the two apart as well, so
that the reader of a project file can put the place of the curve in the
file in front, as in
\begin{quote}
\texttt{scenes[0].nodes[3].animation.radius[0].keys[2].time:}\\
\texttt{keys out of order (2.0 after 3.0)}
\end{quote}

@d Name the place of a bad curve
@{class CurveError(ValueError):
    """A curve, or an edit of one, that is refused; names the place in the curve."""

    def __init__(self, reason, place=""):
        super().__init__(f"{place}: {reason}" if place else reason)
        self.reason, self.place = reason, place@| CurveError @}

A curve holds its keys in the order of their times, at least one, and the
names of its two extrapolations.  Constructing it checks all of it and
brings the numbers to floats and the handles to tuples, so that a curve
read from JSON, with lists and integers, equals the one the editor made.
It also finds, once, what every evaluation needs: the times of the keys,
for a binary search, and the slopes of the smooth interpolation at the keys
(section~\ref{sec:smooth}).  Neither is part of the curve's value: two
curves are equal when their keys and extrapolations are.

@d Evaluate a curve through its keys
@{@@dataclass(frozen=True)
class Curve:
    """Keys at strictly increasing times (at least one), held or cycled outside."""

    keys: tuple
    before: str = "hold"
    after: str = "hold"
    _times: tuple = field(init=False, repr=False, compare=False)
    _slopes: tuple = field(init=False, repr=False, compare=False)

    def __post_init__(self):
        keys = _checked_keys(self.keys)
        for place in ("before", "after"):
            _check_name(getattr(self, place), EXTRAPOLATIONS, "extrapolation", place)
        object.__setattr__(self, "keys", keys)
        object.__setattr__(self, "_times", tuple(key.time for key in keys))
        object.__setattr__(self, "_slopes", _smooth_slopes(keys))

    @<Evaluate a curve at a time@>

    @<Find the key at a time@>

    @<Add, remove and move the keys of a curve@>

    @<Change the interpolation and the handles of keys@>@| Curve @}

Each check is one refusal with its own message.  Times must strictly
increase: two keys at the same time would give the curve two values there.

@d Check the parts of a curve
@{def _checked_keys(keys):
    """The keys as a tuple of keys of floats; a CurveError names the first fault."""
    if isinstance(keys, Key) or not isinstance(keys, (list, tuple)) or not keys:
        raise CurveError(f"a curve has at least one key, not {shown(keys)}", "keys")
    keys = tuple(_checked_key(key, f"keys[{i}]") for i, key in enumerate(keys))
    for index in range(1, len(keys)):
        earlier, later = keys[index - 1].time, keys[index].time
        if later == earlier:
            raise CurveError(f"two keys at {later}", f"keys[{index}].time")
        if later < earlier:
            raise CurveError(f"keys out of order ({later} after {earlier})",
                             f"keys[{index}].time")
    return keys


@<Check the fields of one key@>


def _check_name(name, names, kind, place):
    if not isinstance(name, str) or name not in names:
        raise CurveError(f"unknown {kind} {shown(name)}; expected one of "
                         f"{', '.join(names)}", place)@}

A handle is two finite numbers, and its time points away from its key.

@d Check the fields of one key
@{def _checked_key(key, place):
    if not isinstance(key, Key):
        raise CurveError(f"expected a Key, got {shown(key)}", place)
    time = _number(key.time, f"{place}.time")
    value = _number(key.value, f"{place}.value")
    _check_name(key.interpolation, INTERPOLATIONS, "interpolation",
                f"{place}.interpolation")
    left = _handle(key.left, -1.0, f"{place}.left")
    right = _handle(key.right, 1.0, f"{place}.right")
    return Key(time, value, key.interpolation, left, right)


def _number(number, place):
    if (isinstance(number, bool) or not isinstance(number, numbers.Real)
            or not math.isfinite(number)):
        raise CurveError(f"expected a finite number, got {shown(number)}", place)
    return float(number)


def _handle(handle, direction, place):
    if handle is None:
        return None
    if not isinstance(handle, (list, tuple)) or len(handle) != 2:
        raise CurveError(f"a handle is two numbers (dt, dv), not {shown(handle)}",
                         place)
    dt, dv = (_number(part, f"{place}[{i}]") for i, part in enumerate(handle))
    if dt * direction < 0:
        side, sign = ("left", "<=") if direction < 0 else ("right", ">=")
        raise CurveError(f"the time of a {side} handle is {sign} 0, not {dt}", place)
    return (dt, dv)@}

\section{Evaluation}

To evaluate a curve at a time $t$, the extrapolations first bring $t$ into
the span $[t_0, t_n]$ of the keys; a binary search then finds the segment
$[t_i, t_{i+1})$ that holds it, and the interpolation of key $i$ gives the
value.  Where $t$ is the time of a key, the value is that key's value
itself, not the result of a formula that should equal it: a curve that
passes through its keys only up to rounding would make a key that the user
typed as $1$ show as $0.9999999999999998$.

@d Evaluate a curve at a time
@{def value(self, time):
    """The value of the curve at time (seconds)."""
    time = self._inside(_number(time, "time"))
    index = bisect.bisect_right(self._times, time) - 1
    key = self.keys[index]
    if key.time == time:
        return key.value
    return self._between(index, time)

@<Bring a time into the span of the keys@>

@<Interpolate between two keys@>@}

Holding is the value of the end key.  Cycling takes the time modulo the
period $P = t_n - t_0$, $t' = t_0 + ((t - t_0) \bmod P)$.  Python's
\texttt{\%} of floats gives a result of the divisor's sign, so times before
the first key wrap forward as well; in rare cases it rounds to $P$ itself,
and $t_0 + P$ may round past $t_n$, hence the last \texttt{min}.  A curve of
one key has no period and holds.

@d Bring a time into the span of the keys
@{def _inside(self, time):
    """time, brought into [first key, last key] by the extrapolations."""
    first, last = self._times[0], self._times[-1]
    if first <= time <= last:
        return time
    extrapolation = self.before if time < first else self.after
    if extrapolation == "hold" or first == last:
        return first if time < first else last
    return min(first + (time - first) % (last - first), last)@}

Between two keys, $s = (t - t_i)/h_i$ with $h_i = t_{i+1} - t_i$ is the
fraction of the segment gone by, and each interpolation is a function of
it: the constant and the linear ones here, the smooth and the Bézier ones
in the sections that follow.

@d Interpolate between two keys
@{def _between(self, index, time):
    start, end = self.keys[index], self.keys[index + 1]
    if start.interpolation == "constant":
        return start.value
    span = end.time - start.time
    fraction = (time - start.time) / span
    if start.interpolation == "linear":
        return start.value + (end.value - start.value) * fraction
    if start.interpolation == "smooth":
        slopes = self._slopes[index] * span, self._slopes[index + 1] * span
        low, high = sorted((start.value, end.value))
        value = _hermite(start.value, end.value, *slopes, fraction)
        return min(max(value, low), high)
    return _bezier(start, end, time)@}

\section{The smooth interpolation}
\label{sec:smooth}

A smooth segment is a cubic Hermite polynomial: the cubic with the values
$v_i, v_{i+1}$ and the slopes $m_i, m_{i+1}$ (in value per second) at the
two ends of the segment.  With $s \in [0, 1]$ and the Hermite basis
\begin{equation}
\begin{aligned}
H_{00}(s) &= 2s^3 - 3s^2 + 1, & H_{10}(s) &= s^3 - 2s^2 + s,\\
H_{01}(s) &= -2s^3 + 3s^2, & H_{11}(s) &= s^3 - s^2,
\end{aligned}
\end{equation}
it is
\begin{equation}
\label{eq:hermite}
p(s) = H_{00}(s)\,v_i + H_{10}(s)\,h_i m_i + H_{01}(s)\,v_{i+1}
       + H_{11}(s)\,h_i m_{i+1}.
\end{equation}
Neighbouring segments share the slope at their common key, so the curve
is $C^1$ wherever two smooth segments meet, whatever the slopes are.  The
slopes decide the rest, and a common choice of animation systems, the
Catmull--Rom slope $(v_{i+1} - v_{i-1})/(t_{i+1} - t_{i-1})$, is a bad one
for an animator: it overshoots.  A ball keyed at rest on the floor and then
lifted dips below the floor before it rises; a light keyed to stay at full
brightness for a while goes brighter than full in between.  The smooth
interpolation of QDE never overshoots: between two keys its value stays
between their values.

@d Evaluate a cubic Hermite segment
@{def _hermite(v0, v1, d0, d1, s):
    """The cubic Hermite polynomial at s in [0, 1], with the values v0, v1 and the
    derivatives d0, d1 (with respect to s) at its ends."""
    s2 = s * s
    s3 = s2 * s
    return ((2 * s3 - 3 * s2 + 1) * v0 + (s3 - 2 * s2 + s) * d0
            + (3 * s2 - 2 * s3) * v1 + (s3 - s2) * d1)@| _hermite @}

\subsection{Slopes that do not overshoot}

Fritsch and Carlson~\cite{fritsch-carlson-1980} found when a Hermite cubic
is monotone.  Let $\Delta_i = (v_{i+1} - v_i)/h_i$ be the secant of the
segment and, for $\Delta_i \ne 0$, $\alpha = m_i/\Delta_i$ and
$\beta = m_{i+1}/\Delta_i$ the slopes relative to it.  The cubic is
monotone on the segment if
\begin{equation}
\label{eq:monotone}
0 \le \alpha \le 3 \quad\text{and}\quad 0 \le \beta \le 3,
\end{equation}
a square inside the exact region of their paper.  The square is easy to
prove.  The derivative of~\eqref{eq:hermite}, divided by $h_i\Delta_i$, is
\[
g(s) = 6s(1-s) + \alpha\,(1-s)(1-3s) + \beta\,s(3s-2),
\]
which for each $s$ is affine in $(\alpha, \beta)$, so that its least value
on the square is at a corner; and at the corners it is
$g = 6s(1-s)$, $3(1-s)^2$, $3s^2$ and $3(1-2s)^2$ for $(\alpha,\beta) =
(0,0)$, $(3,0)$, $(0,3)$ and $(3,3)$, never negative.  So $p$ moves in the
direction of $\Delta_i$ all along the segment, and stays between $v_i$ and
$v_{i+1}$.

The slopes of Fritsch and Butland~\cite{fritsch-butland-1984} meet the
condition.  At an interior key $k$, between the secants $\Delta_{k-1}$ and
$\Delta_k$ of the segments of lengths $h_{k-1}$ and $h_k$, the slope is a
weighted harmonic mean of the two secants,
\begin{equation}
\label{eq:fritsch-butland}
m_k = \frac{w_1 + w_2}{w_1/\Delta_{k-1} + w_2/\Delta_k}, \qquad
w_1 = 2h_k + h_{k-1}, \quad w_2 = h_k + 2h_{k-1},
\end{equation}
when the two secants have the same sign, and $m_k = 0$ when they do not
(the key is a local extremum) or one of them is $0$.  The mean has the sign
of the secants, so $\alpha, \beta \ge 0$.  For positive secants (negative
ones alike), leaving out a term of the denominator makes the fraction
larger, so
\[
m_k \le \frac{w_1 + w_2}{w_1}\,\Delta_{k-1}
    = \frac{3(h_{k-1} + h_k)}{2h_k + h_{k-1}}\,\Delta_{k-1} \le 3\,\Delta_{k-1},
\]
and in the same way $m_k \le 3\Delta_k$: the slope is at most three times
either secant, and~\eqref{eq:monotone} holds on both sides of the key.  At the first and the last key there is one secant only,
and the slope is that secant, $\alpha = 1$ or $\beta = 1$; a curve of two
smooth keys is therefore a straight line.  A segment between two keys of
equal value has a zero secant, hence zero slopes at both ends, and is flat.

The slope at a key does not depend on the interpolation of its neighbours,
so a smooth segment next to a linear or a Bézier one keeps its promise of
no overshoot; it is $C^1$ only where both sides are smooth.  In
floating-point arithmetic the polynomial may still step outside the range
of its keys by a rounding error, and the evaluation clamps it to the range;
the argument above says that the clamp changes nothing else.

@d Find the slopes of the smooth interpolation
@{def _smooth_slopes(keys):
    """The slope (value per second) of the smooth interpolation at each key: the
    Fritsch-Butland mean of the two secants inside, the one secant at the ends."""
    if len(keys) == 1:
        return (0.0,)
    secants = [(b.value - a.value) / (b.time - a.time)
               for a, b in zip(keys, keys[1:])]
    slopes = [secants[0]]
    for k in range(1, len(keys) - 1):
        before, after = secants[k - 1], secants[k]
        if (before > 0 and after > 0) or (before < 0 and after < 0):
            h0, h1 = keys[k].time - keys[k - 1].time, keys[k + 1].time - keys[k].time
            w1, w2 = 2 * h1 + h0, h1 + 2 * h0
            slopes.append((w1 + w2) / (w1 / before + w2 / after))
        else:
            slopes.append(0.0)
    slopes.append(secants[-1])
    return tuple(slopes)@| _smooth_slopes @}

\section{The Bézier interpolation}
\label{sec:bezier}

A Bézier segment is the cubic Bézier curve in the plane of time and value
through the four control points
\begin{equation}
P_0 = (t_i, v_i), \quad P_1 = P_0 + r_i, \quad P_2 = P_3 + l_{i+1}, \quad
P_3 = (t_{i+1}, v_{i+1}),
\end{equation}
where $r_i$ is the right handle of key $i$ and $l_{i+1}$ the left handle of
key $i+1$:
\begin{equation}
\label{eq:bezier}
B(u) = (1-u)^3 P_0 + 3(1-u)^2u\,P_1 + 3(1-u)u^2\,P_2 + u^3 P_3, \qquad
u \in [0, 1].
\end{equation}
The curve leaves $P_0$ towards $P_1$ and arrives at $P_3$ from $P_2$, so the
handles are the tangents at the keys, and their lengths say how far the
curve follows them.  An automatic handle is flat and a third of the
segment long, $r_i = (h_i/3, 0)$ and $l_{i+1} = (-h_i/3, 0)$: with both
handles automatic the time coordinate of~\eqref{eq:bezier} is exactly
$t_i + u h_i$ and the value is $v_i + (v_{i+1} - v_i)(3s^2 - 2s^3)$, the
``ease in, ease out'' of a value that starts and stops at rest.  Two Bézier
segments meet with $C^1$ continuity where the two handles of their
common key are aligned, in particular where both are automatic.

@d Evaluate a Bézier segment
@{def _bezier(start, end, time):
    """The value at time of the Bezier segment from key start to key end."""
    span = end.time - start.time
    (dt1, dv1), (dt2, dv2) = _bezier_handles(start, end, span)
    u = _bezier_parameter(dt1 / span, -dt2 / span, (time - start.time) / span)
    r = 1.0 - u
    v0, v1 = start.value, end.value
    return (r * r * r * v0 + 3 * r * r * u * (v0 + dv1) + 3 * r * u * u * (v1 + dv2)
            + u * u * u * v1)@| _bezier @}

\subsection{Time must not run backwards}

A curve in the plane is not necessarily the graph of a function: if the
handles reach past each other, the curve makes a loop and has two values
at some times.  Write the time coordinate of~\eqref{eq:bezier} relative to
the segment, with $a = r_{i,t}/h_i \ge 0$ and $b = -l_{i+1,t}/h_i \ge 0$
the handles' lengths in time:
\begin{equation}
\label{eq:bezier-time}
x(u) = 3(1-u)^2u\,a + 3(1-u)u^2(1-b) + u^3,
\qquad
x'(u) = 3\bigl((1-u)^2 a + 2(1-u)u\,(1 - a - b) + u^2 b\bigr).
\end{equation}
When $a + b \le 1$ all three terms of $x'$ are non-negative, and they
vanish together nowhere inside $(0, 1)$, so $x$ increases strictly from
$0$ to $1$ and each time has exactly one parameter $u$.  Handles whose
lengths in time add up to more than the segment are therefore scaled down
together, both by the factor $1/(a + b)$, which keeps their directions, and with them the tangents at the keys.  This is the correction
that Blender applies to the two handles of an F-curve segment before it
evaluates it (\texttt{BKE\_fcurve\_correct\_bezpart}), in the form that
scales both by one factor~\cite{blender-fcurves}.  The stored handles are
left as the user set them, so that moving a key back restores the curve.

@d Give a Bézier segment its handles
@{def _bezier_handles(start, end, span):
    """The right handle of start and the left handle of end, automatic ones made, both
    scaled down together where their lengths in time add up to more than span."""
    right = start.right if start.right is not None else (span / 3, 0.0)
    left = end.left if end.left is not None else (-span / 3, 0.0)
    reach = right[0] - left[0]
    if reach > span:
        scale = span / reach
        right = (right[0] * scale, right[1] * scale)
        left = (left[0] * scale, left[1] * scale)
    return right, left@| _bezier_handles @}

\subsection{Solving for the parameter}

The value at a time $t$ needs the parameter $u$ with
$x(u) = (t - t_i)/h_i$.  The cubic could be solved in closed form, but its
leading coefficient, $3(a + b) - 2$, vanishes for automatic handles, the
most common case, and is small near them, where Cardano's formulas divide
by it and lose their precision.  QDE solves it by Newton's method, safeguarded by
bisection: since $x$ increases, the root stays in a bracket
$[\mathit{low}, \mathit{high}]$ that every evaluation narrows, and a Newton
step that would leave the bracket, or a zero derivative at a handle of
length $0$, is replaced by the bracket's midpoint.  The start is $u = x$,
which is the root itself for automatic handles, where $x(u) = u$; Newton's
method then converges quadratically, bisection at worst gains one bit per
step, and the loop ends when a step changes $u$ by no more than the
precision of a double near $1$.

@d Solve the Bézier segment for its parameter
@{def _bezier_parameter(a, b, x):
    """The parameter u in [0, 1] at which the time of a Bezier segment, with handles
    of relative lengths a, b >= 0 (a + b <= 1), reaches the fraction x of it."""
    low, high, u = 0.0, 1.0, x
    for _ in range(200):
        r = 1.0 - u
        error = 3 * r * u * (r * a + u * (1.0 - b)) + u * u * u - x
        if error == 0.0:
            return u
        if error < 0.0:
            low = u
        else:
            high = u
        slope = 3 * (r * r * a + 2 * r * u * (1.0 - a - b) + u * u * b)
        newton = u - error / slope if slope > 0.0 else math.nan
        following = newton if low < newton < high else 0.5 * (low + high)
        if abs(following - u) <= 2.0 ** -52:
            return following
        u = following
    return u@| _bezier_parameter @}

\section{Editing a curve}
\label{sec:curve-edits}

The editor changes curves only through commands
(chapter~\ref{chap:application}), and every command that edits keys is
built from the methods of this section.  Each returns a new curve and
leaves the old one as it was, for the command's undo.  A key is found by
its time within a tolerance, so that a key set at the playhead is found
again at the playhead after a round trip through a file or a frame number.

@d Find the key at a time
@{def index_at(self, time, tolerance=1e-9):
    """The index of the key nearest to time, if it is at most tolerance away."""
    index = bisect.bisect_left(self._times, time)
    near = [i for i in (index - 1, index) if 0 <= i < len(self._times)]
    best = min(near, key=lambda i: abs(self._times[i] - time))
    return best if abs(self._times[best] - time) <= tolerance else None@| index_at @}

Setting a key at the time of one that exists replaces it; keys are
addressed by their indices, which must exist; removing the last key leaves
no curve, and the parameter is then no longer animated.

@d Add, remove and move the keys of a curve
@{def with_key(self, key):
    """This curve with key added, or put in place of the key at the same time."""
    keys = list(self.keys)
    index = self.index_at(key.time)
    if index is not None:
        keys[index] = key
    else:
        keys.insert(bisect.bisect_left(self._times, key.time), key)
    return dataclasses.replace(self, keys=tuple(keys))

def without_keys(self, indices):
    """This curve without the keys at indices; None when no key is left."""
    gone = self._indices(indices)
    keys = tuple(key for i, key in enumerate(self.keys) if i not in gone)
    return dataclasses.replace(self, keys=keys) if keys else None

@<Move keys in time and value@>

def _indices(self, indices):
    """indices as a set, every one that of a key of this curve."""
    indices = set(indices)
    for index in indices:
        if (isinstance(index, bool) or not isinstance(index, numbers.Integral)
                or not 0 <= index < len(self.keys)):
            raise CurveError(f"no key {shown(index)} in a curve of "
                             f"{len(self.keys)} keys")
    return indices@| with_key without_keys @}

A drag in the dope sheet or the curve view moves the selected keys
together, by the same time and value.  Keys may not pass each other or
meet: the user would lose track of which is which, and the curve's
segments would change their interpolations under the mouse.  It is for
the view to stop a drag before the neighbouring key; the curve refuses a
move that goes past it.

@d Move keys in time and value
@{def moved_keys(self, indices, dt, dv):
    """This curve with the keys at indices moved by dt seconds and dv in value; a
    CurveError if that would change the order of the keys."""
    moving = self._indices(indices)
    keys = tuple(dataclasses.replace(key, time=key.time + dt, value=key.value + dv)
                 if i in moving else key for i, key in enumerate(self.keys))
    times = [key.time for key in keys]
    if any(later <= earlier for earlier, later in zip(times, times[1:])):
        raise CurveError(f"moving keys by {dt} s would change their order")
    return dataclasses.replace(self, keys=keys)@| moved_keys @}

The interpolation of keys is set for a selection at once, the handles for
one key.  \texttt{with\_handles} gives the key exactly the two handles it
is passed, \texttt{None} making a handle automatic again; a view that
drags one handle passes the other one as it is.

@d Change the interpolation and the handles of keys
@{def with_interpolation(self, indices, interpolation):
    """This curve with the keys at indices interpolating with interpolation."""
    _check_name(interpolation, INTERPOLATIONS, "interpolation", "interpolation")
    chosen = self._indices(indices)
    keys = tuple(dataclasses.replace(key, interpolation=interpolation)
                 if i in chosen else key for i, key in enumerate(self.keys))
    return dataclasses.replace(self, keys=keys)

def with_handles(self, index, left=None, right=None):
    """This curve with the handles of the key at index set to left and right (None:
    automatic)."""
    self._indices((index,))
    keys = list(self.keys)
    keys[index] = dataclasses.replace(keys[index], left=left, right=right)
    return dataclasses.replace(self, keys=tuple(keys))@| with_interpolation with_handles @}


\section{The figure of the interpolations}
\label{sec:curve-figure}

Figure~\ref{fig:curves} is drawn by \texttt{python -m qde.bench.curve\_plots},
which \texttt{make pdf} runs when the code has changed.  It evaluates the
curves of this chapter, not a copy of them, so that the figure shows what
QDE computes.  All four panels have the same keys, held before the first
and cycled after the last, and differ in the interpolation of every key
only.  The keys are chosen to show the differences: a rise, two keys of
equal value, and a fall.

@o qde/bench/curve_plots.py
@{# Tangled from chapters/curves.w: edit the chapter, not this file.
@<Import for the figure of the curves@>

KEY_TIMES = (1.0, 2.0, 3.0, 4.5)
KEY_VALUES = (0.0, 2.0, 2.0, 0.5)
SHOWN = (0.0, 8.0)
HANDLES = ((None, (0.35, 1.4)), (None, None), (None, (1.0, 0.9)), ((-0.8, 1.0), None))
FIGURE = Path(qde.__file__).resolve().parent.parent / "figures" / "curves.pdf"


def example_curve(interpolation):
    """The curve of one panel: the figure's keys, all with interpolation."""
    handles = HANDLES if interpolation == "bezier" else ((None, None),) * 4
    keys = tuple(Key(time, value, interpolation, *handle)
                 for time, value, handle in zip(KEY_TIMES, KEY_VALUES, handles))
    return Curve(keys, before="hold", after="cycle")


@<Plot one curve per interpolation@>


@<Draw what lies outside the keys@>


@<Draw the Catmull-Rom curve that the smooth one avoids@>


@<Draw the handles of the Bézier segments@>


if __name__ == "__main__":
    plot_curves(Path(sys.argv[1]) if len(sys.argv) > 1 else FIGURE)@}

Each panel samples its curve at $1601$ times and marks the keys; the
smooth panel adds, dotted, the Catmull--Rom curve through the same keys,
and the Bézier panel the handles as the evaluation uses them.

@d Plot one curve per interpolation
@{def plot_curves(path):
    """Write the figure of the four interpolations to path (PDF, or PNG)."""
    figure, panels = plt.subplots(2, 2, figsize=(6.3, 3.7), sharex=True, sharey=True)
    times = np.linspace(*SHOWN, 1601)
    for axes, interpolation in zip(panels.flat, INTERPOLATIONS):
        curve = example_curve(interpolation)
        _draw_outside(axes, curve)
        if interpolation == "smooth":
            _draw_catmull_rom(axes, curve)
        if interpolation == "bezier":
            _draw_handles(axes, curve)
        axes.plot(times, [curve.value(t) for t in times], color="tab:blue",
                  linewidth=1.3)
        axes.plot(KEY_TIMES, KEY_VALUES, "o", color="black", markersize=3.5, zorder=4)
        extra = " (dotted: Catmull-Rom)" if interpolation == "smooth" else ""
        axes.set_title(interpolation + extra, fontsize=9)
        axes.tick_params(labelsize=7)
        axes.set_ylim(-0.4, 2.9)
    for axes in panels[1]:
        axes.set_xlabel("time (s)", fontsize=8)
    for axes in panels[:, 0]:
        axes.set_ylabel("value", fontsize=8)
    save_figure(figure, path)@| plot_curves @}

@d Draw what lies outside the keys
@{def _draw_outside(axes, curve):
    first, last = curve.keys[0].time, curve.keys[-1].time
    for start, end, name in ((SHOWN[0], first, curve.before),
                             (last, SHOWN[1], curve.after)):
        axes.axvspan(start, end, color="0.92", zorder=0)
        axes.text((start + end) / 2, 2.7, name, fontsize=7, ha="center", va="center",
                  color="0.35")@}

The Catmull--Rom slope at an interior key is the secant of its two
neighbours; at the ends it is the one secant, as for the smooth
interpolation.  Between the two keys of equal value it bulges above them.

@d Draw the Catmull-Rom curve that the smooth one avoids
@{def _draw_catmull_rom(axes, curve):
    keys = curve.keys
    slopes = [(b.value - a.value) / (b.time - a.time) for a, b in zip(keys, keys[2:])]
    slopes = [curve._slopes[0], *slopes, curve._slopes[-1]]
    for i, (start, end) in enumerate(zip(keys, keys[1:])):
        span = end.time - start.time
        s = np.linspace(0.0, 1.0, 200)
        d0, d1 = slopes[i] * span, slopes[i + 1] * span
        path = _hermite(start.value, end.value, d0, d1, s)
        axes.plot(start.time + s * span, path, ":", color="tab:red", linewidth=1.1)@}

The handles drawn are those of the evaluation, automatic ones made and long
ones scaled (section~\ref{sec:bezier}); the right handle of the third key
reaches into the segment that the fourth key's handle also reaches into,
and the two are shortened together.

@d Draw the handles of the Bézier segments
@{def _draw_handles(axes, curve):
    for start, end in zip(curve.keys, curve.keys[1:]):
        right, left = _bezier_handles(start, end, end.time - start.time)
        for key, (dt, dv) in ((start, right), (end, left)):
            axes.plot((key.time, key.time + dt), (key.value, key.value + dv), "-s",
                      color="tab:orange", linewidth=0.9, markersize=3,
                      markevery=[1], zorder=3)@}

\section{How the curves are tested}
\label{sec:curve-tests}

The tests of this chapter are tangled into \texttt{build/tests/} and run by
\texttt{make test}.  Each claim of the chapter has its test: the values of
each interpolation, computed by hand; no overshoot, for random curves
drawn by Hypothesis~\cite{hypothesis}; $C^1$ continuity where it is
promised, by one-sided difference quotients; the extrapolations; exact
values at the keys; one message for each refusal; and the edits.

@o tests/test_curves.py
@{# Tangled from chapters/curves.w: edit the chapter, not this file.
"""The curves of chapter 'Animation curves': each interpolation against values
computed by hand, no overshoot, continuity, extrapolation, refusals and edits."""

@<Import for the curve tests@>


@<Draw random curves for the tests@>


@<Test each interpolation against values computed by hand@>


@<Test that the smooth interpolation never overshoots@>


@<Test continuity where the chapter promises it@>


@<Test holding and cycling outside the keys@>


@<Test that a curve passes exactly through its keys@>


@<Test the message of every refused curve@>


@<Test the edits of a curve@>@}

Random curves have up to eight keys, at least $0.1\,$s apart, with values
in $[-10, 10]$; a value is often $0$ or $1$, so that neighbouring keys
with equal values, the flat segments, are drawn often.

@d Draw random curves for the tests
@{@@st.composite
def curves(draw, interpolations=INTERPOLATIONS, min_keys=1):
    """A random curve with keys of the given interpolations."""
    count = draw(st.integers(min_keys, 8))
    gaps = draw(st.lists(st.floats(0.1, 3.0), min_size=count - 1, max_size=count - 1))
    times = itertools.accumulate(gaps, initial=draw(st.floats(-10.0, 10.0)))
    values = st.floats(-10.0, 10.0) | st.sampled_from((0.0, 1.0))
    keys = [Key(time, draw(values), draw(st.sampled_from(interpolations)),
                draw(st.none() | st.tuples(st.floats(-3.0, 0.0), values)),
                draw(st.none() | st.tuples(st.floats(0.0, 3.0), values)))
            for time in times]
    extrapolations = st.sampled_from(EXTRAPOLATIONS)
    return Curve(tuple(keys), draw(extrapolations), draw(extrapolations))@}

The smooth values by hand: for the keys $(0, 0)$, $(1, 1)$, $(3, 2)$ the
secants are $1$ and $\frac12$, the slope at the middle key
by~\eqref{eq:fritsch-butland} with $w_1 = 5$, $w_2 = 4$ is
$9/(5 + 8) = \frac{9}{13}$, and at the middle of the first segment
equation~\eqref{eq:hermite} gives
$\frac18 \cdot 1 + \frac12 \cdot 1 - \frac18 \cdot \frac{9}{13} = \frac{7}{13}$;
at the middle of the second,
$\frac12 + \frac18\cdot 2\cdot\frac{9}{13} + 1 - \frac18\cdot 2\cdot\frac12
= \frac{161}{104}$.  At a peak the slope is $0$.

@d Test each interpolation against values computed by hand
@{def test_constant_and_linear_segments():
    curve = Curve((Key(0, 1, "constant"), Key(2, 3, "linear"), Key(4, 7)))
    assert curve.value(1.999) == 1.0 and curve.value(2) == 3.0
    assert curve.value(3) == 5.0 and curve.value(3.5) == 6.0


def test_smooth_segments():
    curve = Curve((Key(0, 0), Key(1, 1), Key(3, 2)))
    assert curve.value(0.5) == pytest.approx(7 / 13, abs=1e-15)
    assert curve.value(2) == pytest.approx(161 / 104, abs=1e-15)
    peak = Curve((Key(0, 0), Key(1, 1), Key(2, 0)))
    assert peak.value(0.5) == pytest.approx(0.625) == peak.value(1.5)
    assert Curve((Key(0, 1), Key(4, 3))).value(1) == pytest.approx(1.5)


@<Test the Bézier segments against values computed by hand@>@}

The Bézier values by hand: automatic handles give
$3s^2 - 2s^3 = \frac{10}{64}$ at $s = \frac14$; handles $(\pm\frac12, 1)$ on
a segment from $0$ to $0$ give the control values $0, 1, 1, 0$, and by
symmetry $u = \frac12$ at the middle, where the value is
$\frac38 + \frac38 = \frac34$; handles $(\pm 1, 2)$, twice as long as the
segment allows, are halved and give the same.  With flat handles of
lengths $0.9$ and $0.1$, $u = \frac12$ lies at
$x = 2 \cdot \frac38 \cdot 0.9 + \frac18 = 0.8$, where the value is
$\frac12$.  The solver itself is checked on random handles, including
handles of length $0$, where $x'(0) = 0$.

@d Test the Bézier segments against values computed by hand
@{def test_bezier_segments():
    automatic = Curve((Key(0, 0, "bezier"), Key(1, 1)))
    assert automatic.value(0.25) == pytest.approx(10 / 64, abs=1e-15)
    for length, rise in ((0.5, 1), (1, 2)):
        hump = Curve((Key(0, 0, "bezier", right=(length, rise)),
                      Key(1, 0, left=(-length, rise))))
        assert hump.value(0.5) == pytest.approx(0.75, abs=1e-15)
    lopsided = Curve((Key(0, 0, "bezier", right=(0.9, 0)), Key(1, 1, left=(-0.1, 0))))
    assert lopsided.value(0.8) == pytest.approx(0.5, abs=1e-12)


@@given(st.floats(0, 1), st.floats(0, 1), st.floats(0, 1))
def test_the_bezier_solver_finds_the_time(a, b, x):
    a, b = (a, b) if a + b <= 1 else (a / (a + b), b / (a + b))
    u = _bezier_parameter(a, b, x)
    assert 0 <= u <= 1
    r = 1 - u
    assert 3 * r * u * (r * a + u * (1 - b)) + u ** 3 == pytest.approx(x, abs=1e-12)@}

No overshoot is checked three ways: the slopes lie in the square
of~\eqref{eq:monotone}; the polynomial itself, without the clamp, moves in
one direction along each segment, up to rounding; and the curve's values
stay between the two keys of their segment, whatever the interpolations of
the neighbouring segments.  With Catmull--Rom slopes all three fail.

@d Test that the smooth interpolation never overshoots
@{@@given(curves(min_keys=2))
def test_smooth_slopes_lie_in_the_square_of_fritsch_and_carlson(curve):
    for i, (start, end) in enumerate(zip(curve.keys, curve.keys[1:])):
        secant = (end.value - start.value) / (end.time - start.time)
        m0, m1 = curve._slopes[i], curve._slopes[i + 1]
        if secant == 0:
            assert m0 == m1 == 0
        else:
            assert 0 <= m0 / secant <= 3 and 0 <= m1 / secant <= 3


@@given(curves(min_keys=2), st.lists(st.floats(0, 1), min_size=1, max_size=30))
def test_smooth_segments_are_monotone_and_stay_between_their_keys(curve, fractions):
    for i, (start, end) in enumerate(zip(curve.keys, curve.keys[1:])):
        if start.interpolation != "smooth":
            continue
        low, high = sorted((start.value, end.value))
        span = end.time - start.time
        d0, d1 = curve._slopes[i] * span, curve._slopes[i + 1] * span
        path = [_hermite(start.value, end.value, d0, d1, s)
                for s in sorted(fractions)]
        rising = end.value >= start.value
        assert all((b - a if rising else a - b) >= -1e-12
                   for a, b in zip(path, path[1:]))
        for s in fractions:
            assert low <= curve.value(start.time + s * span) <= high@}

A slope is estimated on each side of a key by a one-sided difference
quotient of second order, $(\mp 3f(t) \pm 4f(t \pm \epsilon) \mp
f(t \pm 2\epsilon))/(2\epsilon)$, whose error is of the order of
$\epsilon^2$; with $\epsilon = 10^{-5}$ it is far below the jump in slope
that a wrong slope at a key would make.

@d Test continuity where the chapter promises it
@{def one_sided_slopes(curve, time, step=1e-5):
    """The slope of the curve just before and just after time."""
    f = curve.value
    before = (3 * f(time) - 4 * f(time - step) + f(time - 2 * step)) / (2 * step)
    after = (-3 * f(time) + 4 * f(time + step) - f(time + 2 * step)) / (2 * step)
    return before, after


@@given(curves(interpolations=("smooth",), min_keys=3))
def test_smooth_curves_are_c1_at_their_keys(curve):
    for index, key in enumerate(curve.keys[1:-1], 1):
        before, after = one_sided_slopes(curve, key.time)
        assert before == pytest.approx(after, abs=1e-3)
        assert before == pytest.approx(curve._slopes[index], abs=1e-3)


def test_bezier_curves_are_c1_where_the_handles_are_aligned():
    aligned = Curve((Key(0, 0, "bezier"),
                     Key(1, 1, "bezier", (-0.3, -0.6), (0.2, 0.4)),
                     Key(2, 0, "bezier")))
    for slope in one_sided_slopes(aligned, 1.0):
        assert slope == pytest.approx(2.0, abs=1e-3)
    automatic = Curve((Key(0, 0, "bezier"), Key(1, 1, "bezier"), Key(3, 0)))
    for slope in one_sided_slopes(automatic, 1.0):
        assert slope == pytest.approx(0.0, abs=1e-3)@}

The keys of the extrapolation tests run from $1$ to $3$, so that the
period of a cycle is $2$: the time $4$ repeats $2$, and the times $0$ and
$-0.5$, before the keys, repeat $2$ and $1.5$.  Random curves without jumps
then repeat themselves a whole number of periods away, except at the ends
of a period, where a cycle jumps from the last key's value to the first's.

@d Test holding and cycling outside the keys
@{def test_hold_outside_the_keys():
    curve = Curve((Key(1, 0, "linear"), Key(3, 2)))
    assert curve.value(0) == 0.0 and curve.value(-1e9) == 0.0
    assert curve.value(10) == 2.0 and curve.value(1e9) == 2.0


def test_cycle_outside_the_keys():
    curve = Curve((Key(1, 0, "linear"), Key(3, 2)), before="cycle", after="cycle")
    for time, value in ((4, 1.0), (0, 1.0), (-0.5, 0.5), (7.5, 0.5)):
        assert curve.value(time) == pytest.approx(value)
    assert curve.value(5) == 0.0
    one_way = Curve((Key(1, 0, "linear"), Key(3, 2)), after="cycle")
    assert one_way.value(0) == 0.0 and one_way.value(4) == pytest.approx(1.0)
    alone = Curve((Key(1, 5),), before="cycle", after="cycle")
    assert alone.value(-3) == 5.0 == alone.value(8)


@@given(curves(("linear", "smooth", "bezier"), min_keys=2), st.floats(0, 1),
       st.integers(-3, 3))
def test_a_cycle_repeats_the_keys(curve, fraction, periods):
    fraction = 0.01 + 0.98 * fraction
    cycling = Curve(curve.keys, "cycle", "cycle")
    first, last = curve.keys[0].time, curve.keys[-1].time
    time = first + fraction * (last - first)
    assert cycling.value(time + periods * (last - first)) == pytest.approx(
        cycling.value(time), abs=1e-5)@}

@d Test that a curve passes exactly through its keys
@{@@given(curves())
def test_a_curve_passes_exactly_through_its_keys(curve):
    for key in curve.keys:
        assert curve.value(key.time) == key.value
    if curve.before == "hold":
        assert curve.value(curve.keys[0].time - 1) == curve.keys[0].value@}

Every refusal of a curve, each with its one message; the place and the
reason are also apart, for the reader of project files.

@d Test the message of every refused curve
@{@<Refuse to construct a curve from bad keys@>


@<Refuse bad edits of a curve@>


@@pytest.mark.parametrize("make, message", REFUSED + REFUSED_EDITS)
def test_every_refusal_has_its_message(make, message):
    with pytest.raises(CurveError) as refusal:
        make()
    assert str(refusal.value) == message
    place, _, reason = message.partition(": ")
    if refusal.value.place:
        assert (refusal.value.place, refusal.value.reason) == (place, reason)@}

@d Refuse to construct a curve from bad keys
@{REFUSED = [
    (lambda: Curve(()), "keys: a curve has at least one key, not ()"),
    (lambda: Curve((1.0,)), "keys[0]: expected a Key, got 1.0"),
    (lambda: Curve((Key(math.nan, 0),)),
     "keys[0].time: expected a finite number, got nan"),
    (lambda: Curve((Key(0, math.inf),)),
     "keys[0].value: expected a finite number, got inf"),
    (lambda: Curve((Key(0, "1"),)),
     "keys[0].value: expected a finite number, got '1'"),
    (lambda: Curve((Key(0, 0), Key(3, 1), Key(2, 0))),
     "keys[2].time: keys out of order (2.0 after 3.0)"),
    (lambda: Curve((Key(0, 0), Key(0, 1))), "keys[1].time: two keys at 0.0"),
    (lambda: Curve((Key(0, 0, "cubic"),)), "keys[0].interpolation: unknown "
     "interpolation 'cubic'; expected one of constant, linear, smooth, bezier"),
    (lambda: Curve((Key(0, 0),), before="loop"),
     "before: unknown extrapolation 'loop'; expected one of hold, cycle"),
    (lambda: Curve((Key(0, 0),), after=None),
     "after: unknown extrapolation None; expected one of hold, cycle"),
    (lambda: Curve((Key(0, 0, left=(0.5, 0)),)),
     "keys[0].left: the time of a left handle is <= 0, not 0.5"),
    (lambda: Curve((Key(0, 0, right=(-0.5, 0)),)),
     "keys[0].right: the time of a right handle is >= 0, not -0.5"),
    (lambda: Curve((Key(0, 0, left=(1,)),)),
     "keys[0].left: a handle is two numbers (dt, dv), not (1,)"),
    (lambda: Curve((Key(0, 0, right=(0.1, math.nan)),)),
     "keys[0].right[1]: expected a finite number, got nan"),
    (lambda: Curve((Key(0, 0),)).value(math.nan),
     "time: expected a finite number, got nan"),
]@}

@d Refuse bad edits of a curve
@{TWO = Curve((Key(0, 0), Key(1, 1)))
REFUSED_EDITS = [
    (lambda: TWO.without_keys([2]), "no key 2 in a curve of 2 keys"),
    (lambda: TWO.without_keys([-1]), "no key -1 in a curve of 2 keys"),
    (lambda: TWO.moved_keys([0], 1.0, 0),
     "moving keys by 1.0 s would change their order"),
    (lambda: TWO.moved_keys([1], -2.0, 0),
     "moving keys by -2.0 s would change their order"),
    (lambda: TWO.with_interpolation([0], "cubic"), "interpolation: unknown "
     "interpolation 'cubic'; expected one of constant, linear, smooth, bezier"),
    (lambda: TWO.with_handles(1, left=(1, 0)),
     "keys[1].left: the time of a left handle is <= 0, not 1.0"),
    (lambda: TWO.with_key(Key(0.5, 0, "linear ")), "keys[1].interpolation: unknown "
     "interpolation 'linear '; expected one of constant, linear, smooth, bezier"),
]@}

The edits: each gives the curve that the chapter says, and leaves the
curve it was called on as it was.

@d Test the edits of a curve
@{def test_the_edits_of_a_curve():
    curve = Curve((Key(0, 0), Key(2, 2, "linear")), after="cycle")
    assert curve.index_at(2) == 1 and curve.index_at(2 + 1e-10) == 1
    assert curve.index_at(1) is None and curve.index_at(1, tolerance=1.0) in (0, 1)
    added = curve.with_key(Key(1, 5, "constant"))
    assert [key.time for key in added.keys] == [0.0, 1.0, 2.0]
    assert added.after == "cycle"
    replaced = added.with_key(Key(1 + 1e-12, 6))
    assert len(replaced.keys) == 3 and replaced.keys[1] == Key(1 + 1e-12, 6)
    assert added.without_keys([0, 2]).keys == (Key(1, 5, "constant"),)
    assert added.without_keys(range(3)) is None
    moved = added.moved_keys([1, 2], 0.5, -1)
    assert moved.keys[1:] == (Key(1.5, 4, "constant"), Key(2.5, 1, "linear"))
    bezier = added.with_interpolation([0, 1], "bezier")
    assert [k.interpolation for k in bezier.keys] == ["bezier", "bezier", "linear"]
    handled = added.with_handles(1, left=(-0.25, 1), right=[0.5, 0])
    assert (handled.keys[1].left, handled.keys[1].right) == ((-0.25, 1.0), (0.5, 0.0))
    assert handled.with_handles(1).keys[1] == added.keys[1]
    assert handled.moved_keys([1], 0.1, 0).keys[1].left == (-0.25, 1.0)
    assert curve == Curve((Key(0, 0), Key(2, 2, "linear")), after="cycle")


def test_a_curve_from_lists_and_integers_equals_one_of_floats():
    read = Curve([Key(0, 1, "bezier", left=[-1, 0], right=[1, 2]), Key(3, 4)])
    made = Curve((Key(0.0, 1.0, "bezier", (-1.0, 0.0), (1.0, 2.0)), Key(3.0, 4.0)))
    assert read == made and hash(read) == hash(made)
    assert isinstance(read.keys, tuple) and isinstance(read.keys[0].time, float)@}
