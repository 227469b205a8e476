\chapter{The render view}
\label{chap:render-view}

The render view is the panel of the editor that shows the current scene
as the renderer of Chapter~\ref{chap:rendering} draws it, all the time,
while the user edits values, rewires the graph and looks around with the
mouse.  Its difficulty is speed.  On the machine QDE is built on,
llvmpipe runs the tracer on two CPU cores and draws the demo at about five
frames a second at $640\times360$ (Section~\ref{sec:render-speed}): a view
that drew every frame at full size would freeze the editor for
$200\,$ms after each movement of a slider.  The panel therefore renders
\emph{progressively}: a small picture at once, the full one when the user
pauses, and never so much work in one go that the user interface waits
for it.

Three modules share the work, one per layer.  \texttt{qde.render.progressive}
is a technical service without Qt: it refines one view of a
\texttt{Renderer} into a full-size image in pieces of bounded cost, and it
is tested headless.  \texttt{qde.editor.orbit} is pure mathematics: the
editor's camera, which orbits, pans and zooms without touching the
project.  \texttt{qde.editor.render\_view} is the widget that joins them to
the scene compiler, the mouse and Qt's event loop.

\section{Progressive rendering}
\label{sec:progressive}

The cost of a frame is, to a good approximation, proportional to the
number of pixels it traces: every pixel runs the same shader, and the
shader's work is the number of map evaluations along its rays.  Two
consequences shape the design.  First, a picture with a quarter of the
width and a quarter of the height costs a sixteenth: the demo's
$200\,$ms become about $13\,$ms, fast enough to follow a drag.  That
picture, scaled up with linear filtering, is the \emph{preview}.  Second,
the full picture can be cut into pieces whose costs add up to the cost of
the whole: a horizontal band of rows, drawn with the scissor test, costs
what its pixels cost, because llvmpipe runs the shader only on the small
blocks of pixels that meet the scissor rectangle.

\subsection{Exact bands}

A band must not be a small picture of its own.  The ray of a pixel
depends on the pixel's window coordinates and on the size of the whole
image, \texttt{render\_resolution} in equation~\eqref{eq:camera-ray}.  The
bands are therefore drawn into one full-size target, with the full-size
viewport and the full size as resolution, and only the scissor rectangle
changes from band to band.  Every pixel then runs exactly the
computation it runs in a frame drawn at once, so a finished refinement
equals \texttt{Renderer.render} at full size pixel for pixel; a test
checks that bit for bit.  The preview, likewise, is exactly what a render
at the reduced size gives.

\subsection{Bands that fit a budget}

The user interface must never wait for more than about one
\emph{budget} $B$ for each piece of work.  The budget follows from the
goal of the issue, at most $50\,$ms from a value edit to the next frame
on the screen: an edit that arrives while a band is being drawn waits
for the rest of that band, up to one budget, and then for the preview of
the new values, up to another, and a few milliseconds go to binding the
values and presenting.  $B = 20\,$ms leaves that margin.  A band
must therefore hold as many rows as can be traced in $B$, and the cost of
rows is far from uniform.  In the demo a row of sky is cheap; a row along
the horizon, where the rays graze the ground plane and spend most of
their step budget, costs several times as much; a row of the foreground,
with its shadows and occlusion, lies between.  Sizing the next band by
the cost of the last one would overrun the budget by that factor
wherever the picture passes from sky to horizon.
The preview knows better.  Its second attachment holds, for every one of
its pixels, the primary and shadow step counts and whether the ray hit
(Section~\ref{sec:raw-data}): a map of where the work is.  The predicted
work of a pixel is
\begin{equation}
  w = 1 + n_{\text{primary}} + n_{\text{shadow}} + 9\,h,
  \label{eq:pixel-work}
\end{equation}
one unit for the pixel itself, one per map evaluation along its rays, and
nine for a hit $h$, the four evaluations of the normal and the five of
ambient occlusion.  A row of the full image gets the work of the preview
row it lies in, times the ratio of the widths.  What a unit costs in
seconds, $c$, is first the preview's time divided by the preview's work,
and after each band the band's time divided by its predicted work.  The
next band, from row $r$ on, takes the largest number of rows $n$
with
\begin{equation}
  c \sum_{i=r}^{r+n-1} W_i \;\leq\; B,
  \label{eq:band-rows}
\end{equation}
where $W_i$ is the predicted work of row $i$.  Every draw also pays a
constant (the uniforms are uploaded, the end of the work is waited for),
and llvmpipe shades pixels in small blocks rather than one by one, so a
band of one row costs nearly what a band of two costs.  The bands
therefore have a floor of four rows, \texttt{MIN\_BAND\_ROWS}, which
spreads the constant; four rows of a panel's width stay within the
budget.  The constant is part of every measured time, so $c$ comes out
slightly too large for small bands and the bands slightly too small: the
rule errs on the side of a responsive interface.

The planner is plain Python: it never reads a clock itself, it is told
how long each band took, so its tests run with invented costs.

@d Size the bands of a refinement to a time budget
@{class BandPlanner:
    """Sizes the bands of a refinement so that each costs about `budget` seconds,
    from a prediction of each row's work and the measured cost of the bands."""

    def __init__(self, budget, minimum_rows=MIN_BAND_ROWS):
        self.budget = budget
        self.minimum_rows = minimum_rows
        self.seconds_per_work = None
        self._cumulative = np.zeros(1)

    def start(self, row_work, seconds_per_work):
        """Begin a refinement of len(row_work) rows, top row first: row_work predicts the
        work of each row in any unit, seconds_per_work what one unit costs."""
        work = np.maximum(np.asarray(row_work, np.float64), 1e-9)
        self._cumulative = np.concatenate([[0.0], np.cumsum(work)])
        self.seconds_per_work = seconds_per_work

    def next_rows(self, first):
        """How many rows from row `first` on fit the budget: at least minimum_rows (or
        what is left), at most all that are left."""
        affordable = self._cumulative[first] + self.budget / self.seconds_per_work
        last = int(np.searchsorted(self._cumulative, affordable, side="right")) - 1
        remaining = len(self._cumulative) - 1 - first
        return min(max(self.minimum_rows, last - first), remaining)

    def record(self, first, rows, seconds):
        """Learn what a unit of work costs from a band of `rows` rows that took
        `seconds`."""
        work = self._cumulative[first + rows] - self._cumulative[first]
        self.seconds_per_work = max(seconds, 1e-9) / work@| BandPlanner MIN_BAND_ROWS @}

\subsection{A preview that fits the budget}

A quarter of each side suits a small view; but a view of $1600\times1000$
pixels has seven times the pixels of $640\times360$, and by the same
reckoning its quarter-size preview would cost about $90\,$ms.  The divisor $s$ of the preview is chosen
from the measured cost of a pixel, $p$ seconds, as the smallest integer
for which the preview fits the budget,
\begin{equation}
  s = \Bigl\lceil \sqrt{p\,W H / B}\, \Bigr\rceil, \qquad 1 \leq s \leq 16,
  \label{eq:preview-divisor}
\end{equation}
and $4$ before anything has been measured.  The cost $p$ is an average
over the whole picture: it is measured by every preview and by every
finished refinement, never by a single band, whose pixels may all be sky
or all horizon.  It is also smoothed, $p \leftarrow (p +
p_{\text{new}})/2$, so that one draw slowed down by another program on
the same cores does not make the preview of the next movement jump in
resolution.  For the same reason the divisor has some hysteresis: it is
kept while the preview it gives is predicted to cost between a third of
the budget and the budget, a range wider than the step from one divisor
to the next ($(s+1)^2/s^2 \leq 2.25$ for $s \geq 2$), and only outside
that range is equation~\eqref{eq:preview-divisor} applied again.  The preview is
$\lceil W/s\rceil \times \lceil H/s\rceil$ pixels.  Where the whole image
fits the budget, $s = 1$: the ``preview'' is then the full picture, drawn
straight into the full-size target, and there is nothing left to refine.
A caller may fix the divisor instead, as the tests do.

@d Choose the divisor of the preview
@{def _preview_divisor(self, width, height):
    if self.preview_divisor is not None:
        return self.preview_divisor
    if self._seconds_per_pixel is None:
        return self._divisor
    predicted = self._seconds_per_pixel * width * height / self._divisor ** 2
    if not self.budget / 3 <= predicted <= self.budget:
        needed = math.sqrt(self._seconds_per_pixel * width * height / self.budget)
        self._divisor = min(MAX_PREVIEW_DIVISOR, max(1, math.ceil(needed)))
    return self._divisor

def _learn_pixel_cost(self, seconds, pixels):
    measured = seconds / pixels
    previous = self._seconds_per_pixel
    if previous is not None:
        measured = (previous + measured) / 2
    self._seconds_per_pixel = measured@}

\subsection{Starting, refining, presenting}

A \texttt{ProgressiveRenderer} refines one view at a time.
\texttt{start} discards whatever it had, draws the preview at once and
prepares the bands; \texttt{refine} draws the next band;
\texttt{present} puts the best image there is into the framebuffer the
caller has bound, a Qt widget's for example.  Anything that changes the
picture (new values, another camera, another size, other options) is a
reason for the caller to \texttt{start} again; the renderer's own scene is
set by the caller through \texttt{Renderer.set\_scene}, as before.

@o qde/render/progressive.py
@{# Tangled from chapters/render-view.w: edit the chapter, not this file.
@<Import for the progressive module@>

MAX_PREVIEW_DIVISOR = 16
MIN_BAND_ROWS = 4


@<Size the bands of a refinement to a time budget@>


class ProgressiveRenderer:
    """Renders one view of a Renderer progressively: a preview at reduced size at once,
    then the full-size image in bands that each cost about `budget` seconds."""

    def __init__(self, renderer, budget=0.02, preview_divisor=None,
                 clock=time.perf_counter):
        self.renderer = renderer
        self.budget = budget
        self.preview_divisor = preview_divisor
        self._clock = clock
        self._planner = BandPlanner(budget)
        self._seconds_per_pixel = None
        self._divisor = 4
        self._preview = FloatTarget(2)
        self._full = FloatTarget(2)
        self._processed = FloatTarget(1)
        self._request = None
        self.width = self.height = self.rows_done = 0
        self.preview_size = (0, 0)
        self.preview_seconds = self.refinement_seconds = 0.0

    @<Start a view with its preview@>

    @<Draw the next band of the refinement@>

    @<Present the best image in the bound framebuffer@>

    @<Present the best image through the effect chain@>

    @<Look at the state of a refinement@>

    @<Choose the divisor of the preview@>

    @<Time a draw to the end of its work@>

    def delete(self):
        """Free the three targets."""
        self._preview.delete()
        self._full.delete()
        self._processed.delete()@| ProgressiveRenderer MAX_PREVIEW_DIVISOR @}

Both targets have the two attachments of \texttt{Renderer.render},
colour and raw data, although the full-size image needs only its colour.
llvmpipe translates a shader into machine code at its first draw, and
again for every layout of framebuffer it is drawn into; for the tracer
that costs far more than a frame.  With one layout a new program is
translated once, at its preview, and its first band is as cheap as the
others (with a colour-only full-size target, the first band after each
topology edit took longer than the preview before it).

Starting a view draws the preview and turns its raw data into the
prediction of equation~\eqref{eq:pixel-work}.  OpenGL counts rows from the
bottom, and \texttt{FloatTarget.read} has turned them already, so row 0 of
the prediction is the top row of the picture, which is refined first:
the picture fills in from the top, the way one reads.

@d Start a view with its preview
@{def start(self, width, height, tracing=TracingOptions(), shading=ShadingOptions(),
          view=View(), time=0.0):
    """Discard the refinement and draw the preview of a width x height view now."""
    self._request = (tracing, shading, view, time)
    self.width, self.height, self.rows_done = width, height, 0
    self.refinement_seconds = 0.0
    divisor = self._preview_divisor(width, height)
    if divisor == 1:
        self._full.bind(width, height)
        self.preview_size = (width, height)
        self.preview_seconds = self._timed(width, height)
        self.rows_done = height
        self._learn_pixel_cost(self.preview_seconds, width * height)
        return
    size = self.preview_size = (-(-width // divisor), -(-height // divisor))
    self._preview.bind(*size)
    self.preview_seconds = self._timed(*size)
    self._learn_pixel_cost(self.preview_seconds, size[0] * size[1])
    raw = self._preview.read(1)
    pixel_work = 1.0 + raw[..., 2] + raw[..., 3] + 9.0 * (raw[..., 0] > 0.5)
    preview_rows = pixel_work.sum(axis=1)
    rows = np.minimum(np.arange(height) * size[1] // height, size[1] - 1)
    self._planner.start(preview_rows[rows] * (width / size[0]),
                        self.preview_seconds / preview_rows.sum())@}

A band is the next rows that the planner allows, from the top: in GL's
coordinates the rectangle from $y = H - r - n$ to $H - r$.  The scissor
test is switched off again at once, because it also clips every later
clear and blit of whoever shares the context.

@d Draw the next band of the refinement
@{def refine(self):
    """Draw the next band into the full-size image; True when the image is finished."""
    if self.finished:
        return True
    first = self.rows_done
    rows = self._planner.next_rows(first)
    self._full.bind(self.width, self.height)
    GL.glEnable(GL.GL_SCISSOR_TEST)
    GL.glScissor(0, self.height - first - rows, self.width, rows)
    try:
        seconds = self._timed(self.width, self.height)
    finally:
        GL.glDisable(GL.GL_SCISSOR_TEST)
    self._planner.record(first, rows, seconds)
    self.refinement_seconds += seconds
    self.rows_done = first + rows
    if self.finished:
        self._learn_pixel_cost(self.refinement_seconds, self.width * self.height)
    return self.finished@}

A draw is timed to the end of its work, not to the moment the commands
were queued: \texttt{glFinish} waits until llvmpipe has traced the last
pixel.  Without it the next call would pay for this one.

@d Time a draw to the end of its work
@{def _timed(self, width, height):
    tracing, shading, view, scene_time = self._request
    began = self._clock()
    self.renderer.trace(width, height, tracing, shading, view, scene_time,
                        linear=bool(self.renderer.effects(view)))
    GL.glFinish()
    return self._clock() - began@}

Presenting copies with \texttt{glBlitFramebuffer}: the preview scaled to
the whole destination with linear filtering, then the refined rows over
its top part, one pixel for one.  The blit converts the float colour to
the destination's format; it honours the scissor test, so the test is
switched off first, whoever left it on.  A
destination of another size than the view (a window resized since the
last \texttt{start}) gets the same picture scaled.

@d Present the best image in the bound framebuffer
@{def present(self, framebuffer, width, height):
    """Blit the best image there is into `framebuffer` (width x height): the preview
    scaled up with linear filtering, with the refined rows over it."""
    if self._request is None:
        return
    GL.glDisable(GL.GL_SCISSOR_TEST)
    if self.renderer.effects(self._request[2]):
        self._present_processed(framebuffer, width, height)
        return
    done, full_height = self.rows_done, self.height
    if done < full_height:
        self._preview.bind(*self.preview_size)
        self._blit(framebuffer, (0, 0, *self.preview_size), (0, 0, width, height),
                   GL.GL_LINEAR)
    if done > 0:
        self._full.bind(self.width, full_height)
        top = height - round(done * height / full_height)
        self._blit(framebuffer, (0, full_height - done, self.width, full_height),
                   (0, top, width, height), GL.GL_NEAREST)
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, framebuffer)
    GL.glViewport(0, 0, width, height)

def _blit(self, framebuffer, source, destination, filtering):
    GL.glReadBuffer(GL.GL_COLOR_ATTACHMENT0)
    GL.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, framebuffer)
    GL.glBlitFramebuffer(*source, *destination, GL.GL_COLOR_BUFFER_BIT, filtering)@}

A scene with post-processing effects (chapter~\ref{chap:post-processing})
is traced in linear colour, preview and bands alike, and the chain runs when
the image is presented. A bloom or a vignette is a property of the whole
picture, so the view does not patch refined rows into a processed preview:
it shows the preview through the chain until the full image is done, and
then the full image through the chain, into a third target that is blitted
like the others. (At the preview's size the blur of a bloom, which counts in
texels, reaches a little further than it will.)

@d Present the best image through the effect chain
@{def _present_processed(self, framebuffer, width, height):
    shading, scene_time = self._request[1], self._request[3]
    source, size, filtering = self._preview, self.preview_size, GL.GL_LINEAR
    if self.finished:
        source, size, filtering = self._full, (self.width, self.height), GL.GL_NEAREST
    self._processed.bind(*size)
    self.renderer.post_process(source.texture(0), *size, shading.gamma, scene_time)
    self._processed.bind(*size)
    self._blit(framebuffer, (0, 0, *size), (0, 0, width, height), filtering)
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, framebuffer)
    GL.glViewport(0, 0, width, height)@}

The rest is for the widget's status bar and for the tests: whether the
image is finished, and the two images read back.

@d Look at the state of a refinement
@{@@property
def finished(self):
    """True when the full-size image is complete."""
    return self._request is not None and self.rows_done >= self.height

def preview_colour(self):
    """The preview's colour, (h, w, 4) float32, row 0 at the top."""
    return self._preview.read(0)

def colour(self):
    """The full-size image's colour, (H, W, 4) float32 (rows not refined yet: stale)."""
    return self._full.read(0)@| preview_colour @}


\section{The editor camera}
\label{sec:orbit}

Looking around a scene is not editing it.  The render view keeps a camera
of its own, the \emph{editor camera}, which starts as the scene's camera
and which the mouse turns, shifts and brings closer; the project changes
only when the user says so (``set scene camera from view'', a command of
the editor's window that reads \texttt{view\_camera()}).  The moves are
those of every modelling tool: the camera orbits about its target, pans in
the plane of the view, and dollies towards the target.  Each is a function
from a \texttt{Camera} to a new \texttt{Camera}, of the same field of view
and up vector; no state is kept between moves, so the module is pure
mathematics and tested as such.

Let $t$ be the target, $e$ the eye, $v = e - t$ the offset of the eye and
$d = \lVert v \rVert$ its distance.  With $\hat u$ the unit up vector, the
offset splits into its height $v\cdot\hat u$ and its horizontal part
$h = v - (v\cdot\hat u)\,\hat u$, of direction $\hat h = h / \lVert h\rVert$;
the eye's elevation is $\beta = \operatorname{atan2}(v\cdot\hat u,
\lVert h\rVert)$.  An orbit by the angles $\alpha$ about the up axis
(yaw) and $\delta$ upwards (pitch) turns the horizontal direction by
Rodrigues' rotation, which for a vector perpendicular to the axis is
\begin{equation}
  \hat h' = \hat h \cos\alpha + (\hat u \times \hat h) \sin\alpha ,
  \label{eq:orbit-yaw}
\end{equation}
raises the elevation to $\beta' = \min(\beta_{\max}, \max(-\beta_{\max},
\beta + \delta))$ and puts the eye back at the same distance:
\begin{equation}
  e' = t + d \left( \cos\beta'\, \hat h' + \sin\beta'\, \hat u \right).
  \label{eq:orbit-eye}
\end{equation}
The elevation stops at $\beta_{\max} = 89^\circ$: at $90^\circ$ the view
direction would be parallel to the up vector and the camera would have no
frame (Section~\ref{sec:camera}).  An eye straight above the target, which
has no horizontal direction, is given the one of the world's $x$ axis
projected into the horizontal plane (or of $z$, if $x$ is the up axis).

@d Orbit a camera about its target
@{def orbit(camera, yaw, pitch):
    """The camera turned about its target by yaw radians about the up axis and pitch
    radians upwards; the distance to the target is kept, the elevation stays within
    +-MAX_ELEVATION."""
    target, eye = _vector(camera.target), _vector(camera.position)
    up = _unit(_vector(camera.up))
    offset = eye - target
    distance = np.linalg.norm(offset)
    height = offset @@ up
    across = _horizontal_direction(offset - height * up, up)
    elevation = math.atan2(height, np.linalg.norm(offset - height * up))
    across = across * math.cos(yaw) + np.cross(up, across) * math.sin(yaw)
    elevation = min(MAX_ELEVATION, max(-MAX_ELEVATION, elevation + pitch))
    eye = target + distance * (math.cos(elevation) * across + math.sin(elevation) * up)
    return dataclasses.replace(camera, position=_tuple(eye))@| MAX_ELEVATION @}

@d Find the horizontal direction of an offset
@{def _horizontal_direction(horizontal, up):
    if np.linalg.norm(horizontal) > 1e-12:
        return _unit(horizontal)
    for axis in (np.array([1.0, 0.0, 0.0]), np.array([0.0, 0.0, 1.0])):
        projected = axis - (axis @@ up) * up
        if np.linalg.norm(projected) > 1e-6:
            return _unit(projected)@}

Panning moves eye and target together along the camera's right vector
$r$ and its up vector $u$ (the frame of Section~\ref{sec:camera}), so the
view direction does not change.  To make the point under the mouse follow
the mouse, the widget converts pixels into distances at the target:
neighbouring rays are $2\tan(\phi/2)/H$ radians apart, so one pixel spans
\begin{equation}
  \sigma = \frac{2\, d \tan(\phi/2)}{H}
  \label{eq:pixel-size}
\end{equation}
there, and a drag by $(\Delta x, \Delta y)$ pixels (with $y$ downwards, as
Qt counts) pans by $(-\sigma\Delta x, \sigma\Delta y)$: the scene moves with
the mouse.

@d Pan a camera in the plane of the view
@{def pan(camera, right, up):
    """The camera and its target moved together by `right` along the camera's right
    vector and `up` along its up vector (world units)."""
    forward = _unit(_vector(camera.target) - _vector(camera.position))
    across = _unit(np.cross(forward, _vector(camera.up)))
    upwards = np.cross(across, forward)
    shift = right * across + up * upwards
    return dataclasses.replace(camera, position=_tuple(_vector(camera.position) + shift),
                               target=_tuple(_vector(camera.target) + shift))


def pixel_size(camera, height):
    """The width, at the target's distance, of one pixel of an image `height` high."""
    distance = np.linalg.norm(_vector(camera.target) - _vector(camera.position))
    return 2.0 * distance * math.tan(math.radians(camera.fov_degrees) / 2.0) / height@| pixel_size @}

Zooming moves the eye along the line of sight, $e' = t + f\,v$ for a
factor $f > 0$: a \emph{dolly}, which keeps the field of view and
therefore the perspective of a real camera moved closer.  One notch of
the mouse wheel is the factor $0.85$ in the widget, so that zooming is
the same fraction at every distance.  The eye never comes closer to the
target than \texttt{NEAREST}, for at the target itself there is no view
direction.

@d Dolly a camera towards its target
@{def dolly(camera, factor):
    """The camera moved along its line of sight to `factor` times its distance from the
    target (factor < 1 comes closer), never nearer than NEAREST."""
    if not factor > 0.0:
        raise ValueError(f"dolly: the factor must be positive, not {factor!r}")
    target, eye = _vector(camera.target), _vector(camera.position)
    distance = np.linalg.norm(eye - target)
    eye = target + (eye - target) * (max(NEAREST, factor * distance) / distance)
    return dataclasses.replace(camera, position=_tuple(eye))@| NEAREST @}

@d Convert between vectors and the tuples of a camera
@{def _vector(values):
    return np.asarray(values, np.float64)


def _unit(vector):
    return vector / np.linalg.norm(vector)


def _tuple(vector):
    return tuple(float(component) for component in vector)@}

The module gathers the four functions and their constants.

@o qde/editor/orbit.py
@{# Tangled from chapters/render-view.w: edit the chapter, not this file.
@<Import for the orbit module@>

MAX_ELEVATION = math.radians(89.0)
NEAREST = 1e-3


@<Orbit a camera about its target@>


@<Find the horizontal direction of an offset@>


@<Pan a camera in the plane of the view@>


@<Dolly a camera towards its target@>


@<Convert between vectors and the tuples of a camera@>
@}

\section{The render view widget}
\label{sec:render-view-widget}

\texttt{RenderView} is a \texttt{QOpenGLWidget}: Qt gives it a GL context
of its own and a framebuffer that Qt composes into the window.  It owns a
\texttt{Renderer} that compiles values and options in as constants, but
keeps the values of the nodes being edited uniforms
(section~\ref{sec:specialise}), so that an edit of a selected node uploads
numbers and compiles nothing, and a \texttt{ProgressiveRenderer} around
it.  It follows one scene through a \texttt{SceneCompiler}
(Section~\ref{sec:following}), and its public surface is what the
editor's window needs: \texttt{show\_scene}, \texttt{set\_editing} (the
nodes the user edits, which the window keeps equal to its selection), the
debug view and the time,
the editor camera, and four signals.  \texttt{frame\_drawn} carries the
frame rate of the picture just shown, measured (one over the seconds its
draws took to finish, Section~\ref{sec:progressive}), its resolution, and
whether it was a preview; the status bar shows the first three, and a
benchmark waits for the first preview after an edit.
\texttt{compile\_failed} names the node of a compile error (or is empty
when no node is to blame) with the message, \texttt{compile\_succeeded}
follows every program that builds and the first good scene after a
failure, and \texttt{camera\_changed} every move or reset of the editor
camera.

@o qde/editor/render_view.py
@{# Tangled from chapters/render-view.w: edit the chapter, not this file.
@<Import for the render view module@>

ORBIT_RADIANS_PER_PIXEL = math.radians(0.4)
DOLLY_PER_NOTCH = 0.85


class RenderView(QOpenGLWidget):
    """The current scene, rendered continuously: a preview at once after every change,
    refined band by band when idle. The mouse moves an editor camera, never the project."""

    frame_drawn = Signal(float, int, int, bool)
    compile_failed = Signal(str, str)
    compile_succeeded = Signal()
    warned = Signal(object)
    camera_changed = Signal()

    def __init__(self, parent=None, budget=0.02, preview_divisor=None, idle_delay=0.1):
        super().__init__(parent)
        self.budget, self.preview_divisor = budget, preview_divisor
        self.tracing, self.shading = TracingOptions(), ShadingOptions()
        self.renderer = self._progressive = None
        self._compiler = self._pending = self._good = None
        self._broken_key, self._failing, self._warned = None, False, ()
        self._camera, self._drag = None, None
        self._view, self._time, self._editing = View(), 0.0, frozenset()
        self._stale, self._reported = True, None
        @<Set up the timers that take scenes and refine@>
        self.setFocusPolicy(Qt.FocusPolicy.ClickFocus)

    @<Follow a scene through its compiler@>

    @<Take a compiled scene or keep the last good one@>

    @<Choose what the view shows@>

    @<Move the editor camera@>

    @<Make and free the GL objects with the context@>

    @<Paint the preview or the refined picture@>

    @<Refine one band when the user pauses@>

    @<Report the frame just shown@>

    @<Turn mouse drags and the wheel into camera moves@>@| RenderView ORBIT_RADIANS_PER_PIXEL DOLLY_PER_NOTCH @}

\subsection{Following the scene}

Showing a scene means following it: the compiler compiles it once and
then reports each change that the renderer must see, with the new
compiled scene (Section~\ref{sec:following}).  A new scene brings its own
camera, so the editor camera starts again from it.  The picture of the
previous scene is not kept: a scene that does not compile shows nothing
rather than another scene.

@d Follow a scene through its compiler
@{def show_scene(self, scene):
    """Show `scene` from now on, following its changes (None: show nothing)."""
    if self._compiler is not None:
        self._compiler.updated.disconnect(self._follow)
        self._compiler.close()
        self._compiler = None
    self._camera = self._pending = self._good = self._broken_key = None
    self._failing = False
    self._invalidate()
    if scene is None:
        return
    try:
        self._compiler = SceneCompiler(scene)
    except ValueError as error:
        self._fail(getattr(error, "node_id", None) or "", str(error))
        return
    self._compiler.updated.connect(self._follow)
    self._compiler.set_editing(self._editing)
    self._compiler.set_time(self._time)
    self._offer(self._compiler.compiled)

def _follow(self, compiled, need):
    self._offer(compiled)

def set_editing(self, node_ids):
    """Keep the values of the nodes node_ids (the selected ones) uniforms, so that
    editing them compiles nothing; all other values are constants of the program."""
    self._editing = frozenset(node_ids)
    if self._compiler is not None:
        self._compiler.set_editing(self._editing)@| show_scene @}

A compiled scene is offered to the renderer, in the widget's context.
Before that its frame is checked in Python (\texttt{frame\_uniforms} refuses
a camera without a view direction and scenes with too many lights or
materials), so that such a scene is reported and not drawn.  What the
renderer refuses it refuses before it replaces anything
(Section~\ref{sec:renderer}), so after any failure the last good scene
and program stay, and with them the last good picture; the widget does
not even ask for a repaint.  A topology that failed once is not compiled
again for each later value edit, which cannot mend it: its key is
remembered until a compiled scene of another key comes.

A compiled scene is not taken at once but at the next turn of Qt's event
loop, from a single-shot timer of interval zero.  One command may change
the graph several times: the benchmark's topology edit adds a sphere and a
union, disconnects the output and connects three times, all in one
\texttt{Batch}, and the compiler reports a new program twice on the way.
Only the last compiled scene of the turn is worth a program; taking each
would build one that is thrown away at once, and a compile costs far more
than a frame.  The timer fires whether or not the view is painted, so a
compile error still reaches the node graph in the turn after the edit;
a paint that comes first takes the scene itself.  Before the widget is
shown there is no context yet, and the scene waits for the first paint.
A scene taken with a new program, or with other warnings than the last
one (section~\ref{sec:bounds}), is announced with its warnings, so that
the window can mark the nodes that give them.

@d Take a compiled scene or keep the last good one
@{def _offer(self, compiled):
    self._pending = compiled
    self._taking.start()

def _take_pending(self):
    if self._pending is None or self.renderer is None:
        return
    self.makeCurrent()
    try:
        self._take()
    finally:
        self.doneCurrent()

def _take(self):
    compiled, self._pending = self._pending, None
    if compiled.topology_key == self._broken_key:
        return
    shown = self._with_view_camera(compiled)
    try:
        frame_uniforms(shown, 1, 1, self.tracing, self.shading, self._view, self._time)
        need = self.renderer.set_scene(shown)
    except ShaderError as error:
        self._broken_key = compiled.topology_key
        self._fail(error.node_id or "", str(error))
        return
    except ValueError as error:
        self._fail("", str(error))
        return
    self._broken_key, self._good = None, compiled
    compiled_anew = need != "uniforms" or self._failing
    if compiled_anew:
        self._failing = False
        self.compile_succeeded.emit()
    if compiled_anew or compiled.warnings != self._warned:
        self._warned = compiled.warnings
        self.warned.emit(compiled.warnings)
    self._invalidate()

def _fail(self, node_id, message):
    self._failing = True
    self.compile_failed.emit(node_id, message)@}

\subsection{What the view shows}

The scene time is a value of the frame: changing it draws again and
compiles nothing.  The debug views of Section~\ref{sec:debug-views} and the
tracing and shading options are constants of the program
(section~\ref{sec:constant-options}): the first choice of each builds a
program, which the renderer keeps, so that going back and forth between
views builds nothing more.  The scene time also
goes to the compiler, which binds the animated values at it
(chapter~\ref{chap:timeline}); a scene shown anew is bound at the time
the view has, so that a scene change during playback shows the new scene
at its time from its first frame.

@d Choose what the view shows
@{def set_view_kind(self, kind):
    """Show the picture as one of qde.render.VIEW_KINDS ('shaded', 'steps', ...)."""
    self.set_view(dataclasses.replace(self._view, kind=kind))

def set_view(self, view):
    """Show the picture as the qde.render.View `view` (kind, slice plane, contours)."""
    self._view = view
    self._invalidate()

@@property
def view_kind(self):
    """The kind of view shown now."""
    return self._view.kind

def set_time(self, seconds):
    """Draw the scene at scene time `seconds`: its animated values there, and the
    uniform render_time."""
    self._time = float(seconds)
    if self._compiler is not None:
        self._compiler.set_time(self._time)
    self._invalidate()

def set_options(self, tracing=None, shading=None):
    """Trace with `tracing` (TracingOptions) and light with `shading` (ShadingOptions);
    None keeps the current ones."""
    self.tracing = tracing if tracing is not None else self.tracing
    self.shading = shading if shading is not None else self.shading
    self._invalidate()

@@property
def is_refined(self):
    """True when the picture shown is the finished full-size one of the latest scene."""
    return self._pending is None and not self._stale and self._reported == "full"

def grab_image(self):
    """What the view shows, as a QImage."""
    return self.grabFramebuffer()@| set_view_kind set_view set_options is_refined grab_image @}

The editor camera is \texttt{None} while the view follows the scene's
own camera, so that a change of the camera node shows at once; the first
move of the mouse detaches it.  Either way the renderer draws the last
good compiled scene with the camera replaced.  Its map stays relative to
the origin it was compiled for, the scene camera's position when the view
began to show the scene (Sections~\ref{sec:origin} and~\ref{sec:following}), which keeps full precision as long as the
editor camera looks at the scene from nearby; a scene far from the world's
origin seen from far away would need the map bound again.  Replacing the
camera keeps the topology, so \texttt{set\_scene} only stores the new
compiled scene and needs no GL context.

@d Move the editor camera
@{def view_camera(self):
    """The camera the view is drawn with: the editor camera, or the scene's."""
    if self._camera is not None:
        return self._camera
    latest = self._pending or getattr(self._compiler, "compiled", None) or self._good
    return latest.camera if latest is not None else Camera()

def set_view_camera(self, camera):
    """Look through `camera` (a qde.foundation.Camera); the project does not change."""
    self._camera = camera
    self._show_camera()

def reset_camera(self):
    """Look through the scene's own camera again."""
    self._camera = None
    self._show_camera()

def _show_camera(self):
    if self._good is not None and self.renderer is not None:
        self.renderer.set_scene(self._with_view_camera(self._good))
    self.camera_changed.emit()
    self._invalidate()

def _with_view_camera(self, compiled):
    if self._camera is None:
        return compiled
    return dataclasses.replace(compiled, camera=self._camera)@| view_camera set_view_camera reset_camera @}

\subsection{Drawing without blocking}

The GL objects belong to the widget's context, and Qt may destroy that
context while the widget lives on: a dock widget that is undocked moves
the view to another window.  The objects are freed when Qt announces it;
the scene becomes pending again, and the next \texttt{initializeGL}, in
the new context, builds the program anew.

@d Make and free the GL objects with the context
@{def initializeGL(self):
    self.renderer = Renderer(constant_parameters=True)
    self._progressive = ProgressiveRenderer(self.renderer, self.budget,
                                            self.preview_divisor)
    self.context().aboutToBeDestroyed.connect(self._release)
    self._stale = True

def _release(self):
    self.makeCurrent()
    self._progressive.delete()
    self.renderer.delete()
    self.doneCurrent()
    self.renderer = self._progressive = None
    self._pending, self._good = self._pending or self._good, None@}

Every change, of values, camera, view, time or size, only marks the
picture stale and asks Qt for a paint, so that many changes between two
paints (a fast mouse sends more moves than the preview can follow) cost
one preview.  The paint draws the preview, presents it, and starts the
idle delay again; the refinement waits until no change has come for
\texttt{idle\_delay} seconds, a tenth of a second by default, so that
bands are not drawn only to be thrown away between the steps of a drag.

@d Set up the timers that take scenes and refine
@{self._taking = QtCore.QTimer(self)
self._taking.setSingleShot(True)
self._taking.setInterval(0)
self._taking.timeout.connect(self._take_pending)
self._bands = QtCore.QTimer(self)
self._bands.setInterval(0)
self._bands.timeout.connect(self._refine_band)
self._idle = QtCore.QTimer(self)
self._idle.setSingleShot(True)
self._idle.setInterval(round(idle_delay * 1000))
self._idle.timeout.connect(self._bands.start)@}

@d Paint the preview or the refined picture
@{def _invalidate(self):
    self._stale = True
    self._bands.stop()
    self.update()

def resizeGL(self, width, height):
    self._invalidate()

def paintGL(self):
    if self._pending is not None:
        self._take()
    framebuffer = self.defaultFramebufferObject()
    ratio = self.devicePixelRatioF()
    width = max(1, round(self.width() * ratio))
    height = max(1, round(self.height() * ratio))
    if self._good is None:
        GL.glClearColor(0.16, 0.16, 0.18, 1.0)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        return
    if self._stale:
        self._stale, self._reported = False, None
        self._progressive.start(width, height, self.tracing, self.shading, self._view,
                                self._time)
        self._idle.start()
    self._progressive.present(framebuffer, width, height)
    self._report_frame()@| resizeGL @}

The refinement runs from a timer of interval zero, which Qt fires
whenever its event queue is empty: one band per call, about one budget of
work, then back to the event loop, which handles the user's input and
paints the band.  A change stops the timer at once.

@d Refine one band when the user pauses
@{def _refine_band(self):
    progressive = self._progressive
    if self._stale or self._good is None or progressive is None or progressive.finished:
        self._bands.stop()
        return
    self.makeCurrent()
    try:
        progressive.refine()
    finally:
        self.doneCurrent()
    self.update()@}

Each picture is reported once: the preview when it is first presented,
the full picture when its last band is.  The frame rate of the full
picture counts the time of all its bands, so it reads as the rate at which
whole frames of that size can be traced, the number of
Section~\ref{sec:render-speed}.

@d Report the frame just shown
@{def _report_frame(self):
    progressive = self._progressive
    if progressive.finished and self._reported != "full":
        self._reported = "full"
        seconds = progressive.refinement_seconds or progressive.preview_seconds
        self.frame_drawn.emit(1.0 / max(seconds, 1e-9), progressive.width,
                              progressive.height, False)
    elif not progressive.finished and self._reported is None:
        self._reported = "preview"
        width, height = progressive.preview_size
        fps = 1.0 / max(progressive.preview_seconds, 1e-9)
        self.frame_drawn.emit(fps, width, height, True)@}

\subsection{The mouse}

The bindings are those of Blender and most modelling tools: the left
button orbits, the middle button (or Shift with the left) pans, the wheel
zooms.  Moves follow the metaphor of grabbing the scene: dragging to the
right turns the scene to the right, so the camera goes left (yaw
$\alpha = -\Delta x \cdot 0.4^\circ$); dragging down tips the top of the
scene towards the viewer, so the camera rises ($\delta = \Delta y \cdot
0.4^\circ$, $y$ downwards); panning moves the point under the mouse with
the mouse (equation~\eqref{eq:pixel-size}).  Only the editor camera
changes; the project's document does not, as a test checks.

@d Turn mouse drags and the wheel into camera moves
@{def mousePressEvent(self, event):
    shifted = event.modifiers() & Qt.KeyboardModifier.ShiftModifier
    if event.button() == Qt.MouseButton.MiddleButton or (
            event.button() == Qt.MouseButton.LeftButton and shifted):
        self._drag = ("pan", event.pos())
    elif event.button() == Qt.MouseButton.LeftButton:
        self._drag = ("orbit", event.pos())
    else:
        super().mousePressEvent(event)

def mouseMoveEvent(self, event):
    if self._drag is None:
        return super().mouseMoveEvent(event)
    mode, last = self._drag
    dx, dy = event.pos().x() - last.x(), event.pos().y() - last.y()
    self._drag = (mode, event.pos())
    camera = self.view_camera()
    if mode == "orbit":
        step = ORBIT_RADIANS_PER_PIXEL
        camera = orbit(camera, -dx * step, dy * step)
    else:
        size = pixel_size(camera, max(1, self.height()))
        camera = pan(camera, -dx * size, dy * size)
    self.set_view_camera(camera)

def mouseReleaseEvent(self, event):
    self._drag = None

def wheelEvent(self, event):
    notches = event.angleDelta().y() / 120.0
    if notches:
        self.set_view_camera(dolly(self.view_camera(), DOLLY_PER_NOTCH ** notches))@}


\subsection{What a benchmark reads}

The issue's goals are latencies: from a value edit to the next frame on
the screen (at most $50\,$ms), from a topology edit to the next frame (at
most $300\,$ms), and the longest stall of the user interface during a
drag (at most $100\,$ms).  The design answers them by construction, and
the benchmark of the editor's chapter measures them.  After a value edit
the first frame is one preview, whose divisor~\eqref{eq:preview-divisor}
keeps it near one budget, plus the compiler's binding of the new values
and a blit; if a band was being drawn when the edit came, the edit waits
for the rest of that band, about one more budget.  A topology edit adds
the driver's work on the new program, once per command however many
steps it has, and once per program, since its first band reuses the
translation of its preview.  That work is the one cost the view cannot
cut into pieces: the driver compiles and links, and llvmpipe translates
the shader into machine code at the first draw, which for the tracer
takes longer than the compile.  Mesa keeps translated shaders in a cache
on disk, so a topology seen before (the one an undo brings back) is
cheap again.  During a drag the event loop
runs one preview per paint and no band at all (the idle delay keeps the
refinement away), so its longest stall is the dearest preview.  What the
benchmark needs from the widget is when the first frame after a change
is shown: it is the first \texttt{frame\_drawn} after the change, whose
last argument says whether it was a preview; \texttt{is\_refined} says
when the full picture is up.  A slot with the first three arguments
only, as a status bar has, may be connected too: PyQt drops the
arguments a slot does not take.

\section{How the render view is tested}
\label{sec:render-view-tests}

The tests use the real renderer on llvmpipe and, for the widget, a real
\texttt{QOpenGLWidget} on Xvfb driven by mouse events; nothing is mocked
but the clock of the band planner.  Each was checked once against a
deliberately broken version (bands traced at the wrong resolution, a
camera move that does not reach the renderer, a renderer with constant
parameters).

\begin{itemize}
\item \texttt{tests/test\_progressive.py}, headless: the preview at a
  divisor of four is, bit for bit, the render at
  $\lceil W/4\rceil\times\lceil H/4\rceil$; a finished refinement is, bit
  for bit, \texttt{Renderer.render} at full size, both with the smallest
  bands a budget allows and with the default budget, and after a restart
  with another view; preview and bands draw into targets of one layout;
  presenting a half-refined view shows exactly the
  refined rows above exactly the scaled preview, and a finished one the
  full render; with a fake clock, the divisor follows the measured cost of
  a pixel (equation~\eqref{eq:preview-divisor}), stays while the preview
  costs between a third of the budget and the budget, and an image that
  fits the budget is drawn whole at once.  The band planner, with invented
  costs: uniform rows give bands of what the budget buys; rows of three
  different costs give bands that never exceed the budget and fill at
  least three quarters of it; a wrong first estimate is corrected after
  one band; rows dearer than the budget go in the smallest band; a
  constant cost per draw makes bands smaller, never larger.
\item \texttt{tests/test\_orbit.py}: a quarter turn about the up axis
  moves the eye from the front to the side, exactly; pitch moves it on its
  circle and stops at $\pm 89^\circ$; any sequence of orbits keeps the
  distance and the target, also about a tilted up axis and from straight
  above; pan moves eye and target by the same vector, across the view
  direction; a pixel at the target spans
  equation~\eqref{eq:pixel-size}; a dolly scales the distance and stops
  at \texttt{NEAREST}.
\item \texttt{tests/test\_render\_view.py}, under Xvfb at $160\times90$:
  the widget refines to the picture that its renderer draws off screen,
  within one level of 8 bits, after a preview of $40\times23$ pixels and a
  full frame reported in that order; a left drag draws only previews
  while the mouse moves, turns the picture but leaves the project's
  document, the scene's camera and the undo history as they were, and
  keeps the distance to the target; middle drag and Shift with the left
  button pan, the wheel dollies by $0.85$ a notch, and resetting the
  camera brings back the first picture pixel for pixel; a value edit by
  the application's \texttt{SetValue} command changes the picture
  without a compile, and its undo brings back the old picture pixel for
  pixel; the scene camera set from the view (the command of
  Section~\ref{sec:graph-commands}) shows what the view showed, and its
  undo the first picture; a debug view and the time draw again without a
  compile; another scene is compiled and drawn with its own camera; a
  node whose GLSL does not compile is named in \texttt{compile\_failed},
  is not compiled again for a value edit, and leaves the last picture
  pixel for pixel until it is removed; a camera without a view direction
  is reported with an empty node and not drawn; a view in a dock widget
  that is undocked gets a new GL context from Qt and draws the same
  picture again in it.
\end{itemize}
\section{The tests of the editor camera}
\label{sec:orbit-tests}

The moves of the editor camera (section~\ref{sec:orbit}) are plain
functions of a camera, so their tests need neither a window nor a GL
context: they compare the moved camera with the geometry of
equations~\eqref{eq:orbit-yaw} to~\eqref{eq:pixel-size}, to twelve
digits where the answer is exact.  Two cameras serve throughout: one in
front of the origin on the $z$ axis, whose moves are easy to work out
by hand, and the demo's camera, which looks at its target at a slant.

@o tests/test_orbit.py
@{# Tangled from chapters/render-view.w: edit the chapter, not this file.
"""The editor camera's moves, as exact geometry: orbit keeps the distance, pan keeps
the view direction, dolly keeps the line of sight."""

import math

import numpy as np
import pytest

from qde.editor.orbit import MAX_ELEVATION, NEAREST, dolly, orbit, pan, pixel_size
from qde.foundation import Camera

FRONT = Camera(position=(0.0, 0.0, 5.0), target=(0.0, 0.0, 0.0), up=(0.0, 1.0, 0.0),
               fov_degrees=40.0)


DEMO = Camera(position=(4.4, 2.7, 5.6), target=(0.0, 0.45, -0.1), up=(0.0, 1.0, 0.0),
              fov_degrees=40.0)


@<Measure the distance from a camera's eye to its target@>


@<Test that an orbit turns the eye on its circle and stops short of the pole@>


@<Test that an orbit keeps distance and target about any up axis@>


@<Test that pan and dolly move the camera as the mouse asks@>@}

The distance between eye and target is what a helper of the tests
measures, since an orbit must keep it.

@d Measure the distance from a camera's eye to its target
@{def distance(camera):
    return float(np.linalg.norm(np.subtract(camera.position, camera.target)))@}

A quarter turn about the up axis takes the eye from the front of the
target to its side, and a half turn behind it, with target, up vector
and field of view as they were.  A pitch moves the eye up its circle and
stops at \texttt{MAX\_ELEVATION}, however far the mouse goes: a user who
drags past the pole would otherwise see the picture flip upside down.

@d Test that an orbit turns the eye on its circle and stops short of the pole
@{def test_a_quarter_turn_about_the_up_axis_moves_the_eye_from_front_to_side():
    turned = orbit(FRONT, math.pi / 2, 0.0)
    assert turned.position == pytest.approx((5.0, 0.0, 0.0), abs=1e-12)
    assert (turned.target, turned.up, turned.fov_degrees) == (
        FRONT.target,
        FRONT.up,
        40.0,
    )
    assert orbit(FRONT, -math.pi / 2, 0.0).position == pytest.approx(
        (-5.0, 0.0, 0.0), abs=1e-12
    )
    assert orbit(FRONT, math.pi, 0.0).position == pytest.approx(
        (0.0, 0.0, -5.0), abs=1e-12
    )


def test_pitch_raises_the_eye_on_its_circle_and_stops_short_of_the_pole():
    raised = orbit(FRONT, 0.0, math.radians(30.0))
    assert raised.position == pytest.approx(
        (0.0, 5.0 * 0.5, 5.0 * math.sqrt(3) / 2), abs=1e-12
    )
    top = orbit(FRONT, 0.0, math.radians(120.0))
    elevation = math.asin(top.position[1] / 5.0)
    assert elevation == pytest.approx(MAX_ELEVATION) and top.position[2] > 0.0
    bottom = orbit(FRONT, 0.0, -10.0)
    assert math.asin(bottom.position[1] / 5.0) == pytest.approx(-MAX_ELEVATION)@}

Any sequence of orbits keeps the distance and the target of the demo's
slanted camera, so that a user can turn about a model for as long as
they like without drifting away from it.  An up vector that is not the
$y$ axis, and not of unit length, is the axis of the turn; and a camera
straight above its target, where the up vector and the line of sight
coincide, still orbits, to the highest elevation allowed.

@d Test that an orbit keeps distance and target about any up axis
@{def test_orbit_keeps_the_distance_and_the_target_of_any_camera():
    camera = DEMO
    for yaw, pitch in [(0.3, 0.1), (-1.2, 0.4), (2.0, -0.7), (0.01, 1.5)]:
        camera = orbit(camera, yaw, pitch)
        assert distance(camera) == pytest.approx(distance(DEMO), rel=1e-12)
        assert camera.target == DEMO.target


def test_orbit_about_a_tilted_up_axis_turns_about_that_axis():
    tilted = Camera(
        position=(5.0, 0.0, 0.0), target=(0.0, 0.0, 0.0), up=(0.0, 0.0, 2.0)
    )
    assert orbit(tilted, math.pi / 2, 0.0).position == pytest.approx(
        (0.0, 5.0, 0.0), abs=1e-12
    )


def test_a_camera_straight_above_its_target_still_orbits():
    above = Camera(
        position=(0.0, 5.0, 0.0), target=(0.0, 0.0, 0.0), up=(0.0, 1.0, 0.0)
    )
    turned = orbit(above, 0.0, 0.0)
    assert distance(turned) == pytest.approx(5.0)
    assert math.asin(turned.position[1] / 5.0) == pytest.approx(MAX_ELEVATION)@}

A pan moves eye and target by the same vector, of the length asked for
and across the line of sight, so that the picture slides under the
mouse without turning.  A pixel at the target spans the height of the
view over the number of rows, equation~\eqref{eq:pixel-size}, which is
what makes a pan follow the mouse pixel for pixel.  A dolly scales the
distance and nothing else, undoes itself with the inverse factor, stops
at \texttt{NEAREST}, and refuses a factor that is not positive.

@d Test that pan and dolly move the camera as the mouse asks
@{def test_pan_moves_eye_and_target_equally_across_the_view():
    moved = pan(FRONT, 1.0, 2.0)  # right is +x, up is +y for a camera on +z
    assert moved.position == pytest.approx((1.0, 2.0, 5.0), abs=1e-12)
    assert moved.target == pytest.approx((1.0, 2.0, 0.0), abs=1e-12)
    shifted = pan(DEMO, 0.7, -0.3)
    delta_eye = np.subtract(shifted.position, DEMO.position)
    delta_target = np.subtract(shifted.target, DEMO.target)
    assert delta_eye == pytest.approx(delta_target, abs=1e-12)
    assert np.linalg.norm(delta_eye) == pytest.approx(math.hypot(0.7, 0.3))
    forward = np.subtract(DEMO.target, DEMO.position)
    assert float(delta_eye @@ forward) == pytest.approx(0.0, abs=1e-12)


def test_a_pixel_at_the_target_spans_the_height_of_the_view_over_the_rows():
    assert pixel_size(FRONT, 100) == pytest.approx(
        2 * 5.0 * math.tan(math.radians(20.0)) / 100
    )


def test_dolly_scales_the_distance_along_the_line_of_sight():
    closer = dolly(FRONT, 0.5)
    assert (
        closer.position == pytest.approx((0.0, 0.0, 2.5))
        and closer.target == FRONT.target
    )
    back = dolly(dolly(DEMO, 0.85), 1 / 0.85)
    assert back.position == pytest.approx(DEMO.position, abs=1e-12)
    assert distance(dolly(FRONT, 1e-9)) == pytest.approx(NEAREST)
    with pytest.raises(ValueError, match="positive"):
        dolly(FRONT, 0.0)@}
