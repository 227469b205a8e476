\chapter{Hard cases}
\label{chap:hard-cases}
\input{bench/hard_cases_numbers.tex}

The measurements of Chapter~\ref{chap:speed} say how far the tracer's
pictures are from converged ones, on average, for ordinary scenes. This
chapter looks where averages hide the failures: at the configurations in
which sphere tracing is known to go wrong, or in which single precision
runs out. Each of the nine cases below is a test in
\texttt{tests/test\_hard\_cases.py}, and each test compares the renderer
with a reference that does not share its weaknesses: an analytic answer
(the intersection of a ray with a plane or an ellipsoid, the normal of a
sphere, the number of steps that tracing a plane takes), or a brute-force
one (the nine boxes of a repetition placed one by one, a ray walked in
double precision in steps of a tenth or a quarter of the distance).

\emph{For every tracing option} means a grid of eighteen sets of options:
each over-relaxation factor $\omega \in \{1, 1.2, 1.6\}$, with the
best-candidate rule off and on, for each of three pairs of step budget and
hit threshold, $(64, 10^{-2})$, $(128, 10^{-3})$ and $(256, 10^{-4})$, from
coarse to fine. Every test renders small images (at most $160\times90$).
The numbers this chapter quotes are measured by the module
\texttt{qde.bench.hard\_cases} (Section~\ref{sec:hard-numbers}), whose
functions the tests call as well; on the build machine, \hardMachine, it
took \hardWallSeconds~s. Every frame a test reads back is checked the
same way before anything else: no NaN and no infinity in the colour or in
the raw data, no ray with more steps than its budget, at least one step
per ray, and no more shadow steps than the lights' budgets allow. A case
that needed something the product did not have got it, in the chapter the
capability belongs to: evaluation relative to the camera
(Section~\ref{sec:origin}) for case~4, the shadow view
(Section~\ref{sec:debug-views}) for case~6, and the step scale
(Section~\ref{sec:sphere-tracing}) for case~8.

Each test was run once against a deliberately broken version of what it
checks, and failed; the section of each case says which. Where the broken
version can be built from a node definition (a wrong scale factor, a
repetition that looks at one cell, a twist without its Lipschitz factor)
or from an option (world coordinates instead of camera-relative ones),
the broken version is itself a test of the file, so that the suite shows
that the check can fail, and the benchmark measures it too. The others
were made once by editing the tangled shader by hand; they are described,
not measured again.

\section{Scenes, frames and the grid}
\label{sec:hard-frames}

The measurements live in one module, \texttt{qde.bench.hard\_cases}; the
tests import its scenes and its measuring functions and assert on what they
return, and the benchmark of Section~\ref{sec:hard-numbers} turns the same
returns into the numbers of the text. The scenes are built with the node
library as a user would build them, one node at a time. A small builder
writes the graph as nested calls: \texttt{node(kind, *shapes, **values)}
adds a node, connects the shapes given to its ports in order, and returns
its id.

@d Build a scene as nested calls
@{class Build:
    """A scene graph written as nested calls: node(kind, *shape inputs, **values)
    returns the node's id."""

    def __init__(self, library=LIBRARY):
        self.library = library
        self.scene = SceneGraph().root
        self.graph = self.scene.graph

    def node(self, kind, *shapes, **values):
        made = self.graph.add_node(self.library[kind], values).id
        for port, shape in zip(self.library[kind].ports, shapes):
            self.graph.connect(shape, made, port.name)
        return made

    def union(self, *shapes):
        joined = shapes[0]
        for shape in shapes[1:]:
            joined = self.node("union", joined, shape)
        return joined

    @<Give the scene its output, camera and lights@>@| Build @}

@d Give the scene its output, camera and lights
@{def finish(self, shape, position, target, fov=45.0, lights=()):
    output = self.node("output", shape)
    camera = self.node("camera", position=tuple(position), target=tuple(target),
                       fov_degrees=fov)
    self.graph.connect(camera, output, "camera")
    for kind, values in lights:
        self.graph.connect(self.node(kind, **values), output, "lights")
    return self.scene@}

The grid of option sets is the product of the three factors $\omega$, the
candidate rule off and on, and the three pairs of budget and threshold.
Most scenes are lit by one sun from above.

@d Build the grid of tracing options
@{LIBRARY = NodeLibrary.load()
WIDTH, HEIGHT = 160, 90
OMEGAS = (1.0, 1.2, 1.6)
BUDGETS = ((64, 1e-2), (128, 1e-3), (256, 1e-4))
TRACINGS = [TracingOptions(max_steps=steps, epsilon=epsilon, omega=omega,
                           best_candidate=candidate)
            for steps, epsilon in BUDGETS for omega in OMEGAS
            for candidate in (False, True)]
SUN = ("directional_light", {"direction": (-0.3, -1.0, -0.5)})@| BUDGETS OMEGAS SUN @}

A broken version of a node is a node of its own: a copy of the built-in
definition, under the id \texttt{broken\_}\emph{id}, with some text of
both its GLSL and its numpy forms replaced. A replacement that changes
nothing is refused, so that a broken version cannot silently be the
original.

@d Make a broken copy of a built-in node
@{def altered_library(folder, type_id, *replacements):
    """A library that also holds 'broken_<type_id>': the built-in node with each (old,
    new) text replaced wherever it occurs in its GLSL and numpy forms, written into
    `folder`; both forms must change."""
    document = json.loads((BUILTIN_FOLDER / f"{type_id}.json").read_text())
    for form in ("glsl", "numpy"):
        text = "\n".join(document[form])
        changed = text
        for old, new in replacements:
            changed = changed.replace(old, new)
        if changed == text:
            raise ValueError(f"altered_library: {type_id}.{form}: "
                             "none of the replaced texts occurs")
        document[form] = changed.split("\n")
    document["id"] = "broken_" + type_id
    Path(folder).mkdir(parents=True, exist_ok=True)
    (Path(folder) / f"broken_{type_id}.json").write_text(json.dumps(document))
    return NodeLibrary.load(folder)@| altered_library @}

Every frame is drawn through one object that keeps a renderer per
topology, so that the many option sets of a scene reuse its compiled
program, and checks the frame before anyone reads it: finite buffers, at
least one step per ray, none past its budget, and no more shadow steps
than the lights allow.

@d Draw frames and check each one
@{class CheckedRenderer:
    """Renders with one Renderer per topology and checks every frame it returns
    (check_frame)."""

    def __init__(self):
        headless_context()
        self._renderers = {}

    def draw(self, compiled, tracing=TracingOptions(), view=View(),
             shading=ShadingOptions(), size=(WIDTH, HEIGHT)):
        renderer = self._renderers.setdefault(compiled.topology_key, Renderer())
        renderer.set_scene(compiled)
        frame = renderer.render(*size, tracing=tracing, shading=shading, view=view)
        check_frame(frame, tracing, len(compiled.lights))
        return frame

    def delete(self):
        for renderer in self._renderers.values():
            renderer.delete()
        self._renderers.clear()@| CheckedRenderer @}

@d Refuse a frame with NaN, infinity or a ray past its budget
@{def check_frame(frame, tracing, lights):
    """Raise ValueError unless both buffers are finite, every ray took a step and none
    ran past its budget."""
    if not (np.isfinite(frame.colour).all() and np.isfinite(frame.raw).all()):
        raise ValueError("frame: NaN or infinity in the colour or the raw data")
    if frame.steps.min() < 1 or frame.steps.max() > tracing.max_steps:
        raise ValueError(f"frame.steps: expected 1 to {tracing.max_steps}, "
                         f"got {frame.steps.min()} to {frame.steps.max()}")
    budget = max(lights, 1) * tracing.shadow_steps
    if frame.shadow_steps.max() > budget:
        raise ValueError(f"frame.shadow_steps: more than {budget}")@| check_frame @}

The references need each pixel's ray exactly as the renderers trace it:
the camera frame and the unit directions come from the reference renderer
(Chapter~\ref{chap:reference}).

@d Find the rays of the pixels
@{def rays(compiled, size=(WIDTH, HEIGHT)):
    """The camera frame and the unit directions (H, W, 3) of the pixels' rays, as both
    renderers trace them."""
    camera = camera_frame(compiled.camera, size[1])
    return camera, primary_directions(camera, *size).reshape(size[1], size[0], 3)@}

\section{What a hit mask may get wrong}
\label{sec:hit-band}

Five of the cases compare hit masks, and a traced mask cannot be compared
with an exact one pixel for pixel without saying where the two may
rightly differ. The tracer reports a hit where some sample of the ray has
$f(r(t_i)) \le \varepsilon t_i$ (Section~\ref{sec:sphere-tracing}); it
sees every surface \emph{inflated} by $\varepsilon t$. Let
\[
  m = \min_{t > 0} \frac{f(e + t d)}{t}
\]
be the ray's \emph{closest relative approach}: $m \le 0$ for a ray that
reaches a surface, $m > 0$ for one that passes it. Then:
\begin{itemize}
\item a ray with $m \le 0$ must be a hit: sphere tracing with a bound
  never passes a surface, so it converges on the first one it meets, and
  the hit test fires on the way, unless the step budget runs out first;
\item a ray with $m > \varepsilon$ can never satisfy the hit test, so it
  must be a miss, unless it ran out of steps with the best-candidate rule
  on, which accepts a candidate up to the pixel's cone, $f/t < \theta$
  (Section~\ref{sec:sphere-tracing});
\item a ray with $0 < m \le \varepsilon$ (or $\theta$) passes the surface
  within the threshold without touching it, and it is a hit only if one
  of its samples happens to fall in the short stretch where $f \le
  \varepsilon t$. Sphere tracing can step over that stretch: approaching
  a silhouette at a closest distance $m t$, a sample a distance $x$ before
  the closest point steps by $\sqrt{m^2t^2 + x^2} \approx x + m^2t^2/2x$,
  past the stretch of half-length $w = t\sqrt{\varepsilon^2 - m^2}$
  whenever $m^2 t^2 / 2w > w$, that is for $m > \sqrt{2/3}\,\varepsilon
  \approx 0.8\,\varepsilon$ past an edge, and for smaller $m$ when the
  step is relaxed. Both answers are right for such a \emph{grazing} ray,
  and which one comes out depends on where the samples fall, so on
  $\omega$ and on the budget.
\end{itemize}
The tests therefore accept a difference from the truth only on grazing
rays and, as misses, on rays that ran out of steps; everything else must
agree. To tell a grazing ray from one that crosses a surface, the test
computes $m$ by brute force for every pixel that differs: it walks the ray
in double precision in steps of $f/10$, which for a bound can never pass a
surface and samples the neighbourhood of the closest approach densely,
keeps the smallest $f/t$, and reports $0$ when $f$ falls below $10^{-9}t$.
A grazing ray must then have $0 < m \le 1.05$ times its threshold, the
$5\,\%$ covering the difference between the single precision of the
shader and the double precision of the walk.

\paragraph{The measurement.} Each pixel's threshold is $\varepsilon$, or,
for a ray that ran out of steps with the candidate rule on, the larger of
$\varepsilon$ and the pixel's cone $\theta$.

@d Find the threshold of each pixel
@{def thresholds(frame, tracing, pixel_angle):
    """Per pixel, the relative distance below which the tracer may report a hit:
    epsilon, or the pixel's cone for a ray that ran out of steps with the
    best-candidate rule on; and which rays ran out of steps."""
    exhausted = frame.steps >= tracing.max_steps
    cone = tracing.epsilon
    if tracing.best_candidate:
        cone = max(tracing.epsilon, pixel_angle)
    return np.where(exhausted, cone, tracing.epsilon), exhausted@| thresholds @}

The closest relative approach is found by the walk described above, for
the rays of the differing pixels only.

@d Walk a ray for its closest relative approach
@{def closest_approach(evaluate, eye, directions, far, fraction=0.1, budget=200_000):
    """min over t of f(e + t d) / t along each ray (N, 3), by sphere tracing in float64
    with steps of `fraction` f: 0 for a ray that reaches a surface (f below 1e-9 t)."""
    t = np.full(len(directions), 1e-6)
    closest = np.full(len(directions), np.inf)
    active = np.arange(len(directions))
    for _ in range(budget):
        if active.size == 0:
            return closest
        f = evaluate(eye + t[active, None] * directions[active])[:, 0]
        closest[active] = np.minimum(closest[active], f / t[active])
        arrived = f <= 1e-9 * t[active]
        closest[active[arrived]] = 0.0
        t[active] += fraction * f
        active = active[~arrived & (t[active] <= far)]
    raise RuntimeError(f"closest_approach: {active.size} rays still walking "
                       f"after {budget} steps")@| closest_approach @}

A comparison of masks keeps every differing pixel with what explains it:
its closest approach in units of its threshold, whether that makes it
grazing, whether its ray ran out of steps and whether the tracer called it
a hit. What is neither grazing nor a miss that ran out of steps is
\emph{unexplained}, and the tests require that there be none.

@d Classify the pixels where two masks differ
@{@@dataclasses.dataclass(frozen=True)
class MaskDifference:
    """The pixels (K, 2) where a traced hit mask differs from the truth, with, for each,
    its closest approach over its threshold, whether it is grazing, whether its ray
    ran out of steps and whether it was a hit."""
    pixels: np.ndarray
    approach: np.ndarray
    grazing: np.ndarray
    exhausted: np.ndarray
    hit: np.ndarray

    @@property
    def unexplained(self):
        """The differing pixels that are neither grazing nor misses by rays that ran out
        of steps."""
        return self.pixels[~(self.grazing | (~self.hit & self.exhausted))]


def compare_masks(hit, truth, frame, tracing, compiled, directions):
    """Classify the pixels where the traced mask `hit` of `frame` differs from
    `truth`."""
    camera = camera_frame(compiled.camera, hit.shape[0])
    threshold, exhausted = thresholds(frame, tracing, camera.pixel_angle)
    pixels = np.argwhere(hit != truth)
    rows, columns = pixels.T
    closest = closest_approach(compiled.evaluate, camera.eye, directions[rows, columns],
                               tracing.max_distance)
    approach = closest / threshold[rows, columns]
    grazing = (closest > 0.0) & (approach <= 1.05)
    return MaskDifference(pixels, approach, grazing, exhausted[rows, columns],
                          hit[rows, columns])@| MaskDifference compare_masks @}

\section{A plane up to the horizon}
\label{sec:hard-plane}

\paragraph{What it tests.} The ground plane $y = 0$ seen from a height
$h = 2$, looking slightly down, so that the image holds rays at every
angle from steep to parallel with the plane, and the sky above the
horizon. Near the horizon sphere tracing is at its slowest: a ray whose
direction makes an angle with sine $s$ with the plane reduces its distance
only by a factor $1 - \omega s$ per step.

\paragraph{Reference.} The analytic intersection $t^* = h/s$. For an
exact linear $f$ the tracer's whole walk is known in closed form. Along
the ray the distance falls at the rate $s$, so the slope of
equation~\eqref{eq:slope} is $m_i = -s$ from the second sample on, and the
factor of equation~\eqref{eq:adaptive-relaxation} is the constant $w =
\min\bigl(\omega, \max(1, 2\beta/(1 + s))\bigr)$ after a plain first step.
Then $f_i = h(1 - s)(1 - w s)^{i-1}$ and $t_i = (h - f_i)/s$ for $i \ge
1$, and the ray stops at the first $i$ with $f_i \le \varepsilon t_i$,
that is, with $f_i/h \le \varepsilon/(s + \varepsilon)$:
\begin{equation}
  (1 - s)(1 - w s)^{i-1} \le \frac{\varepsilon}{s + \varepsilon}, \qquad
  n(s) = \Bigl\lceil \frac{\ln\bigl(\varepsilon/((s+\varepsilon)(1 - s))\bigr)}{\ln(1 - w s)} \Bigr\rceil + 2
  \label{eq:plane-steps}
\end{equation}
map evaluations (the relaxed steps all pass the overlap test, since $w(1
+ s) \le 2\beta < 2$; for $\omega = 1$, $w = 1$ and the count is that of
plain tracing, $\lceil\ln(\varepsilon/(s + \varepsilon))/\ln(1 -
s)\rceil + 1$). The test requires:
\begin{itemize}
\item the hit mask equals $t^* \le t_{\max}$, except in a band just beyond
  the maximum distance, and except for rays that ran out of steps;
\item no ray with steps left misses, no hit lies beyond the plane, and the
  distance of every hit from the plane along the ray obeys the hit test;
\item when the best-candidate rule is on, or the budget is at least the
  largest $n(s)$ of the rays within reach, no mismatch at all;
\item every ray within reach that arrives takes $n(s)$ steps, to within
  one, for every $\omega$.
\end{itemize}
The band is the only tolerance, and it is forced by the hit test: a ray
whose intersection lies beyond $t_{\max}$ still comes within $\varepsilon
t$ of the plane before $t_{\max}$ when $s(t^* - t_{\max}) \le \varepsilon
t_{\max}$, that is for
\[
  t_{\max} < t^* \le t_{\max}\,(1 + \varepsilon/s),
\]
with $\theta$ in place of $\varepsilon$ for a ray that ran out of steps
with candidates on. Such a ray is a hit or not as its samples fall. At
$\varepsilon = 10^{-2}$ the band holds \hardPlaneBandCoarse{} pixels of
the $160\times90$ image, \hardPlaneBandMedium{} at $10^{-3}$ and
\hardPlaneBandFine{} at $10^{-4}$.

\paragraph{What it proved.} Outside the band, every mask equals the
analytic one but for misses by rays that spent their budget, in
\hardPlaneSoundSets{} of the eighteen option sets.
Equation~\eqref{eq:plane-steps} predicts the tracer: for every $\omega$
every arriving ray's step count differs from $n(s)$ by at most
\hardPlaneStepDeviation, and the largest $n(s)$ of the rays within reach
is \hardPlaneStepsPlainMedium{} and \hardPlaneStepsPlainFine{} steps for
plain tracing at $\varepsilon = 10^{-3}$ and $10^{-4}$,
\hardPlaneStepsRelaxedMedium{} and \hardPlaneStepsRelaxedFine{} for
$\omega = 1.2$, \hardPlaneStepsOverrelaxedMedium{} and
\hardPlaneStepsOverrelaxedFine{} for $\omega = 1.6$; of the
\hardPlaneSufficientSets{} option sets whose budget covers it and whose
image has no band, \hardPlaneSufficientAgreeing{} show exactly that
number as their largest step count. So plain tracing with 128 steps at
$\varepsilon = 10^{-3}$ and no candidates cannot reach the plane near the horizon:
\hardPlaneMissedOutOfSteps{} pixels within reach come out as misses, all
of them rays that spent their budget. The candidate rule repairs them
(\hardPlaneMissedWithCandidates{} remain), and so does relaxation, which
needs \hardPlaneStepsRelaxedMedium{} of the 128 steps: near the horizon
over-relaxation is not an optimisation but what makes the budget
suffice.

\paragraph{Where it breaks.} Nowhere inside the band; the cost does,
since $n(s) \approx \ln(s/\varepsilon)/(\omega s)$ grows like $1/s$, so a
larger maximum distance (a smaller $s$ at the boundary) or a finer
$\varepsilon$ needs a proportionally larger budget. Broken versions, made
by hand: a tracer without the escape test (hits beyond the maximum
distance), an absolute instead of a relative threshold ($f \le
\varepsilon$), and a loop that runs one step past its budget; each failed
the test for some of the option sets, the last for those whose budget
some ray spends.

\paragraph{The measurement.} The scene is the plane alone, seen from
$(0, 2, 0)$ towards a point just below the horizon.
Equation~\eqref{eq:plane-steps} takes its factor from the reference
renderer's \texttt{relaxation}, the numpy form of the shader's.

@d Predict the steps to a plane
@{def plane_scene():
    scene = Build()
    return compile_scene(scene.finish(scene.node("plane"), (0.0, 2.0, 0.0),
                                      (0.0, 1.6, -10.0), lights=[SUN]))


def steps_to_a_plane(height_sine, epsilon, omega):
    """Map evaluations that relaxed sphere tracing takes to a plane seen under the sine
    s of its angle, equation (plane-steps): a plain first step, then steps by the
    factor w of the slope -s, until (1 - s)(1 - w s)^(i-1) <= epsilon / (s + epsilon)."""
    factor = relaxation(-height_sine, omega)
    remaining = epsilon / ((height_sine + epsilon) * (1.0 - height_sine))
    return np.ceil(np.log(remaining) / np.log(1.0 - factor * height_sine)) + 2@| plane_scene steps_to_a_plane @}

One traced frame gives all the counts the test and the text need: the
pixels that break each rule of the test, the size of the band, the misses
by rays that spent their budget, and the steps predicted and taken.

@d Count the steps of a traced plane
@{@@dataclasses.dataclass(frozen=True)
class PlaneCase:
    """A traced plane against the analytic one; counts of pixels unless named
    otherwise."""
    wrong_hits: int               # hits beyond the maximum distance, outside the band
    wrong_misses_with_steps: int  # misses within reach, outside the band, steps left
    wrong: int                    # pixels outside the band that differ from the truth
    band: int                     # pixels in the band beyond the maximum distance
    missed_out_of_steps: int      # misses within reach by rays that spent their budget
    needed_steps: int             # the largest n(s) of the rays within reach
    most_steps: int               # the largest step count of the frame
    through: int                  # hits beyond the plane
    outside_hit_test: int         # hits whose distance from the plane fails the hit test
    step_deviation: float         # the largest |steps - n(s)| within reach, steps left@| PlaneCase @}

@d Trace the plane and compare it with the analytic one
@{def trace_plane(draw, tracing):
    compiled = plane_scene()
    frame = draw(compiled, tracing)
    camera, directions = rays(compiled)
    sine = -directions[..., 1]
    with np.errstate(divide="ignore"):
        t_plane = np.where(sine > 0.0, camera.eye[1] / sine, np.inf)
    reach = tracing.max_distance
    within, hit = t_plane <= reach, frame.hit
    threshold, exhausted = thresholds(frame, tracing, camera.pixel_angle)
    with np.errstate(divide="ignore", invalid="ignore"):
        band = (t_plane > reach) & (t_plane <= reach * (1.0 + 1.05 * threshold / sine))
        predicted = steps_to_a_plane(sine, tracing.epsilon, tracing.omega)
    wrong = (hit != within) & ~band
    t = frame.distance[hit]
    counted = within & ~exhausted
    short = sine[hit] * (t_plane[hit] - t) > 1.05 * threshold[hit] * t + 1e-6
    return PlaneCase(
        wrong_hits=int((wrong & hit).sum()),
        wrong_misses_with_steps=int((wrong & ~exhausted).sum()),
        wrong=int(wrong.sum()), band=int(band.sum()),
        missed_out_of_steps=int((within & ~hit & exhausted).sum()),
        needed_steps=int(predicted[within].max()), most_steps=int(frame.steps.max()),
        through=int((t > t_plane[hit] * (1 + 1e-5)).sum()),
        outside_hit_test=int(short.sum()),
        step_deviation=float(np.abs(frame.steps - predicted)[counted].max()))@| trace_plane @}

The numbers of the text name the threshold (\emph{Coarse}, \emph{Medium},
\emph{Fine} for $10^{-2}$, $10^{-3}$, $10^{-4}$) and the factor
(\emph{Plain}, \emph{Relaxed}, \emph{Overrelaxed} for $\omega = 1$, $1.2$,
$1.6$): \verb|\hardPlaneStepsRelaxedMedium| is the largest $n(s)$ for
$\omega = 1.2$ at $\varepsilon = 10^{-3}$. A \emph{sound} option set is
one whose frame breaks no rule but the misses of spent budgets.

@d Measure the plane for the text
@{def measure_plane(draw, note, folder):
    cases = {tracing: trace_plane(draw, tracing) for tracing in TRACINGS}
    for tracing, case in cases.items():
        if not tracing.best_candidate:
            level = THRESHOLD_NAMES[tracing.epsilon]
            note(f"PlaneSteps{OMEGA_NAMES[tracing.omega]}{level}", case.needed_steps)
            if tracing.omega == 1.0:
                note(f"PlaneBand{level}", case.band)
    sufficient = [case for tracing, case in cases.items()
                  if case.needed_steps <= tracing.max_steps and case.band == 0]
    note("PlaneSufficientSets", len(sufficient))
    note("PlaneSufficientAgreeing",
         sum(case.most_steps == case.needed_steps for case in sufficient))
    note("PlaneStepDeviation", int(max(case.step_deviation for case in cases.values())))
    note("PlaneSoundSets", sum(case.wrong_hits == case.wrong_misses_with_steps
                               == case.through == case.outside_hit_test == 0
                               for case in cases.values()))
    for candidate, name in ((False, "PlaneMissedOutOfSteps"),
                            (True, "PlaneMissedWithCandidates")):
        tracing = TracingOptions(max_steps=128, epsilon=1e-3, omega=1.0,
                                 best_candidate=candidate)
        note(name, cases[tracing].missed_out_of_steps)@| measure_plane @}

\section{Thin shells}
\label{sec:hard-shells}

\paragraph{What it tests.} Relaxation steps further than the distance
allows and relies on the overlap test of equation~\eqref{eq:relaxation} to
notice when it has stepped into or through something. The thinner the
object, the smaller the evidence. The scene is a $3\times3$ grid of thin
plates (boxes) and opened spherical shells (a sphere less a smaller one,
cut open towards the camera so that the rays see the inside and the rim),
of thickness $10^{-3}$, $3\cdot10^{-3}$ and $10^{-2}$ across and at
distances 5, 15 and 50 down, each turned so that many rays meet it at
grazing angles.

\paragraph{Reference.} Plain tracing of the same scene, $\omega = 1$, with
the same budget and threshold: the hit masks of $\omega = 1.2$ and $1.6$
must equal it, except on grazing rays (Section~\ref{sec:hit-band}), and
differ on at most $0.5\,\%$ of the pixels, the tolerance of the hit-mask
target of Chapter~\ref{chap:speed}.

\paragraph{What it proved.} Relaxation never stepped through a shell: no
pixel that plain tracing hits because its ray crosses a shell is missed
with $\omega > 1$, for any budget, threshold or candidate setting
(\hardShellsUnexplained{} differences that are not grazing). Without
candidates, the masks differ on \hardShellsRelaxedCoarse{} pixels ($\omega
= 1.2$) and \hardShellsOverrelaxedCoarse{} pixels ($\omega = 1.6$) of the
14\,400 at $\varepsilon = 10^{-2}$, on \hardShellsRelaxedMedium{} and
\hardShellsOverrelaxedMedium{} pixels at $10^{-3}$ and on
\hardShellsRelaxedFine{} and \hardShellsOverrelaxedFine{} pixels at
$10^{-4}$; of the \hardShellsDiffering{}
differing pixels of all settings, \hardShellsGrazing{} are grazing rays,
with a closest approach between $\hardShellsApproachLow$ and
$\hardShellsApproachHigh$ times their threshold. They are most at the
coarsest threshold, where the band of Section~\ref{sec:hit-band} is
widest, as one would expect of the factor of
equation~\eqref{eq:adaptive-relaxation}: it is largest where a ray runs
parallel to a surface, so a relaxed ray that grazes a shell puts fewer
samples into the band than the plain ray does. The thinness does not enter:
at distance 50 the hit threshold $\varepsilon t$ is at least $5\cdot10^{-3}$
and inflates every shell beyond its thickness, and nearer, the overlap
test does its job. The broken version, relaxation without the fall-back
(made by hand), missed pixels by the thousand and failed the test.

\paragraph{Where it breaks.} Not at these sizes. A shell thinner than the
spacing of float32 numbers at its distance would be sampled by points
that cannot lie inside it; the spacing at 50 is $\hardShellsSpacing$,
more than two orders of magnitude below the thinnest shell here, and for any
$\varepsilon$ of the grid the hit threshold is larger still.

\paragraph{The measurement.} The nine shells are built in a loop: plates
where row and column add up to an even number, opened spherical shells
elsewhere, each turned and then placed on a cone of directions around the
view axis at its row's distance.

@d Build the grid of thin shells
@{THICKNESSES, DISTANCES = (1e-3, 3e-3, 1e-2), (5.0, 15.0, 50.0)


def thin_shells():
    """A 3 x 3 grid of thin plates and opened spherical shells: thickness across,
    distance from the eye down."""
    scene = Build()
    shapes = []
    for row, distance in enumerate(DISTANCES):
        for column, thickness in enumerate(THICKNESSES):
            size = 0.09 * distance
            if (row + column) % 2 == 0:
                shell = scene.node("box", half_size=(size, size, thickness / 2))
                shell = scene.node("rotate", shell, axis=(1.0, 0.3 * column - 0.3, 0.2),
                                   angle=62.0 + 8 * column + 4 * row)
            else:
                shell = scene.node("difference", scene.node("sphere", radius=size),
                                   scene.node("sphere", radius=size - thickness))
                lid = scene.node("box", half_size=(1.1 * size,) * 3)
                lid = scene.node("translate", lid, offset=(0.0, 0.0, 0.75 * size))
                shell = scene.node("rotate", scene.node("difference", shell, lid),
                                   axis=(0.3, 1.0, 0.0), angle=-20.0 + 20 * column)
            across, up = np.radians(22.0 * (column - 1)), np.radians(12.0 * (row - 1))
            centre = distance * np.array([np.sin(across) * np.cos(up), np.sin(up),
                                          -np.cos(across) * np.cos(up)])
            shapes.append(scene.node("translate", shell, offset=tuple(centre)))
    return compile_scene(scene.finish(scene.union(*shapes), (0.0, 0.0, 0.0),
                                      (0.0, 0.0, -1.0), 50.0, [SUN]))@| thin_shells @}

For one budget, threshold and candidate setting, the plain frame is the
reference and each relaxed frame's mask is compared with it.

@d Compare the relaxed shells with the plain ones
@{def relaxed_shells(draw, steps, epsilon, candidate):
    """The plain frame of the shells, and per omega > 1 the difference of its mask from
    the plain one."""
    compiled = thin_shells()
    _, directions = rays(compiled)
    frames = {}
    for omega in OMEGAS:
        tracing = TracingOptions(max_steps=steps, epsilon=epsilon, omega=omega,
                                 best_candidate=candidate)
        frames[omega] = tracing, draw(compiled, tracing)
    plain = frames[1.0][1]
    differences = {
        omega: compare_masks(frame.hit, plain.hit, frame, tracing, compiled, directions)
        for omega, (tracing, frame) in frames.items() if omega > 1.0}
    return plain, differences@| relaxed_shells @}

The text quotes the differences without candidates, and over all six
settings the unexplained and the grazing differences and the range of
their closest approaches; and the spacing of float32 numbers at the
farthest distance.

@d Measure the shells for the text
@{def measure_shells(draw, note, folder):
    differences = []
    for steps, epsilon in BUDGETS:
        for candidate in (False, True):
            by_omega = relaxed_shells(draw, steps, epsilon, candidate)[1]
            differences += by_omega.values()
            for omega, difference in by_omega.items():
                if not candidate:
                    note(f"Shells{OMEGA_NAMES[omega]}{THRESHOLD_NAMES[epsilon]}",
                         len(difference.pixels))
    approaches = np.concatenate([each.approach for each in differences])
    note("ShellsUnexplained", sum(len(each.unexplained) for each in differences))
    note("ShellsGrazing", int(sum(each.grazing.sum() for each in differences)))
    note("ShellsDiffering", sum(len(each.pixels) for each in differences))
    note("ShellsApproachLow", approaches.min(), f"{approaches.min():.2f}")
    note("ShellsApproachHigh", approaches.max(), f"{approaches.max():.2f}")
    spacing = float(np.spacing(np.float32(DISTANCES[-1])))
    note("ShellsSpacing", spacing, _scientific(spacing))@| measure_shells @}

\section{A scaled sphere}
\label{sec:hard-ellipsoid}

\paragraph{What it tests.} The non-uniform scale of
Chapter~\ref{chap:node-library} is a bound: it multiplies the distance of
the unscaled shape, evaluated at $p/s$, by the smallest factor, $f(p) =
\min_i s_i\,(\lVert p/s\rVert - 1)$ for a unit sphere. The test traces a
unit sphere scaled by $(1, 1, 4)$, a cigar, and by $(1, 1, 0.25)$, a disc,
each seen obliquely.

\paragraph{Reference.} The analytic test of a ray against the ellipsoid
with semi-axes $s$: $\lVert(e + td)/s\rVert = 1$ is a quadratic in $t$. The
bound also tells exactly where the tracer's hit test fires:
$f \le \varepsilon t$ is $\lVert p/s\rVert \le 1 + \varepsilon t/\min_i
s_i$, the ellipsoid scaled by $1 + \varepsilon t/\min_i s_i$. So every
hit must lie on a ray that meets the ellipsoid scaled by that factor (with
$t$ at most the distance to the far side of the ellipsoid, and $\theta$ for
rays resolved by a candidate), and every ray that meets the true
ellipsoid must be a hit unless it ran out of steps.

\paragraph{What it proved.} No mismatch for either shape and any of the
eighteen option sets (\hardEllipsoidWrong{} in all). The inflation is
visible in the numbers: at $\varepsilon = 10^{-2}$ the tracer reports
\hardEllipsoidCigarExtra{} (cigar) and \hardEllipsoidDiscExtra{} (disc)
hits more than the \hardEllipsoidCigarExact{} and \hardEllipsoidDiscExact{}
of the analytic ellipsoids, all within
the inflated one; the disc's are more because its smallest factor, $0.25$,
magnifies the threshold fourfold. With the \emph{largest} factor instead
of the smallest (the node's distance then overestimates by up to four
times), the check fails completely: every ray overshoots the whole
ellipsoid, and \hardEllipsoidCigarLargestFactorMissed{} and
\hardEllipsoidDiscLargestFactorMissed{} rays that meet the ellipsoids
miss them.

\paragraph{Where it breaks.} Where the factors differ much, the bound is
loose in the directions of the larger factors: the steps there are shorter
than they could be (the cost), and the hit region grows by
$\varepsilon t/\min_i s_i$ rather than $\varepsilon t$ (the error, at
coarse thresholds, of a slightly fat silhouette).

\paragraph{The measurement.} The cigar is seen from farther away than the
disc. The analytic test solves the quadratic; a ray meets the ellipsoid
if the quadratic has a root and its larger root lies in front of the eye.

@d Build the scaled sphere and the analytic ellipsoid
@{def ellipsoid(factors, library=LIBRARY, kind="non_uniform_scale"):
    scene = Build(library)
    eye = (3.0, 2.0, 5.0) if factors[2] > 1.0 else (2.0, 0.6, 2.2)
    shape = scene.node(kind, scene.node("sphere", radius=1.0), factors=factors)
    return compile_scene(scene.finish(shape, eye, (0.0, 0.0, 0.0), 60.0, [SUN]))


def meets_ellipsoid(eye, directions, axes, scale=1.0):
    """Whether each ray meets the ellipsoid with semi-axes scale * axes: |(e + t d) /
    axes| = scale, t >= 0."""
    origin, along = eye / axes, directions / axes
    a, b = (along * along).sum(-1), 2.0 * along @@ origin
    c = origin @@ origin - scale * scale
    discriminant = b * b - 4.0 * a * c
    return (discriminant >= 0.0) & (-b + np.sqrt(np.maximum(discriminant, 0.0)) >= 0.0)@| meets_ellipsoid @}

The inflated ellipsoid takes the largest threshold of the frame and the
distance to the far side of the ellipsoid, with the 5\,\% of
Section~\ref{sec:hit-band}.

@d Count the traced hits against the ellipsoid
@{@@dataclasses.dataclass(frozen=True)
class EllipsoidCase:
    hits: int     # traced hits
    exact: int    # rays that meet the analytic ellipsoid
    outside: int  # hits outside the inflated ellipsoid
    missed: int   # rays that meet the ellipsoid, missed with steps left


def trace_ellipsoid(draw, compiled, factors, tracing):
    frame = draw(compiled, tracing)
    camera, directions = rays(compiled)
    axes = np.array(factors)
    threshold, exhausted = thresholds(frame, tracing, camera.pixel_angle)
    far = np.linalg.norm(camera.eye) + axes.max()
    exact = meets_ellipsoid(camera.eye, directions, axes)
    scale = 1.0 + 1.05 * threshold.max() * far / axes.min()
    inflated = meets_ellipsoid(camera.eye, directions, axes, scale)
    return EllipsoidCase(int(frame.hit.sum()), int(exact.sum()),
                         int((frame.hit & ~inflated).sum()),
                         int((~frame.hit & exact & ~exhausted).sum()))@| EllipsoidCase trace_ellipsoid @}

The broken node takes the largest factor in place of the smallest; the
text quotes the misses it causes with the default options.

@d Measure the ellipsoids for the text
@{FACTORS = {"Cigar": (1.0, 1.0, 4.0), "Disc": (1.0, 1.0, 0.25)}
LARGEST_FACTOR = ("min(factors.x, min(factors.y, factors.z))",
                  "max(factors.x, max(factors.y, factors.z))")


def measure_ellipsoids(draw, note, folder):
    broken = altered_library(folder, "non_uniform_scale", LARGEST_FACTOR)
    wrong = 0
    for shape, factors in FACTORS.items():
        compiled = ellipsoid(factors)
        cases = {tracing: trace_ellipsoid(draw, compiled, factors, tracing)
                 for tracing in TRACINGS}
        wrong += sum(case.outside + case.missed for case in cases.values())
        coarse = [case.hits - case.exact for tracing, case in cases.items()
                  if tracing.epsilon == 1e-2]
        note(f"Ellipsoid{shape}Exact", cases[TRACINGS[0]].exact)
        note(f"Ellipsoid{shape}Extra", max(coarse), _range(coarse))
        compiled = ellipsoid(factors, broken, "broken_non_uniform_scale")
        case = trace_ellipsoid(draw, compiled, factors, TracingOptions())
        note(f"Ellipsoid{shape}LargestFactorMissed", case.missed)
    note("EllipsoidWrong", wrong)@| FACTORS LARGEST_FACTOR measure_ellipsoids @}

\section{Far from the origin}
\label{sec:hard-far}

\paragraph{What it tests.} A small scene (a ground plane, a sphere with a
material, a box and a torus, a point light and a directional one) and its
camera, moved together by $10^2$, $10^3$, $10^4$ and $10^5$ along a
direction with all three components non-zero, must look exactly as the
unmoved scene does. The scene is built twice: as one group under a single
translation, and with a translation of its own for each shape.

\paragraph{Reference.} The unmoved scene, rendered with the same options:
every pixel within $1/255$ in every channel.

\paragraph{What it proved.} This case needed a capability the renderer did
not have: it sent the eye to the shader as a float32 point of world space,
and every evaluation of the map started from $e + t d$ rounded to float32.
The compiler now evaluates the map relative to the camera, by folding the
camera's position into the translations of the graph in double precision
(Section~\ref{sec:origin}), and the renderer sends the eye and the lights
relative to it (Section~\ref{sec:uniforms}). With it, the moved scenes
give the \emph{same} pictures as the unmoved one: the largest difference
of a channel, for both forms of the scene, every offset and every option
set, is $\hardFarRelativeEveryOption/255$. The large parts of
the translations and of the camera's position cancel in double precision
before anything is rounded to float32, so the GPU receives the very
numbers it receives for the unmoved scene. Moving the camera or a
translation changes values and no GLSL, so nothing is compiled when the
camera moves; a test checks that, and another which nodes of the library
the compiler folds through: the seven that pass their point on unchanged
(the Boolean and smooth operations and the material) and the translation.

The same test with the origin at $(0, 0, 0)$, which is plain world-space
float32, fails from \hardFarWorldFailsFrom{} on (Table~\ref{tab:hard-far}; default options,
$160\times90$). The case compares colours only, not hit masks; what the
table shows going wrong is, we expect, mostly the shading, whose normals,
shadows and occlusion are computed from differences of nearby distances
that float32 can no longer resolve. At $10^3$ a few pixels at edges and
contacts are wrong (\hardFarWorldOffThree{} of them); at $10^5$, where neighbouring float32 numbers are
$\hardFarSpacing$ apart~\cite{goldberg1991}, \hardFarWorldOffFive{} of
the picture is noise.

\begin{table}[ht]
\centering
\begin{tabular}{@@{}lrrrr@@{}}
\toprule
Offset & $10^2$ & $10^3$ & $10^4$ & $10^5$ \\
\midrule
World coordinates: largest error ($/255$) & \hardFarWorldErrorTwo & \hardFarWorldErrorThree & \hardFarWorldErrorFour & \hardFarWorldErrorFive \\
World coordinates: pixels off by more than $1/255$ & \hardFarWorldOffTwo & \hardFarWorldOffThree & \hardFarWorldOffFour & \hardFarWorldOffFive \\
Rotation above the translation: largest error & \hardFarTurnedErrorTwo & \hardFarTurnedErrorThree & \hardFarTurnedErrorFour & \hardFarTurnedErrorFive \\
Rotation above the translation: pixels off & \hardFarTurnedOffTwo & \hardFarTurnedOffThree & \hardFarTurnedOffFour & \hardFarTurnedOffFive \\
Relative to the camera: largest error & \hardFarRelativeErrorTwo & \hardFarRelativeErrorThree & \hardFarRelativeErrorFour & \hardFarRelativeErrorFive \\
\bottomrule
\end{tabular}
\caption{The scene and camera moved together: the largest channel error
against the unmoved scene, and the share of pixels off by more than $1/255$,
in world coordinates (origin $0$), relative to the camera with a rotation
above the moved group, and relative to the camera.}
\label{tab:hard-far}
\end{table}

\paragraph{Where it breaks.} Folding passes only through nodes that merely
move points. A rotation above the translation (the moved group turned
about the world's origin, camera and lights turned with it) is evaluated
at the large point $q + c$ of Section~\ref{sec:origin}, and precision is
lost as in world coordinates: the largest error is
$\hardFarTurnedErrorFour/255$ at $10^4$
(Table~\ref{tab:hard-far}, and a test that keeps this claim true). So is
a shape whose own coordinates are large, such as a plane given a large
offset instead of a translation, and a sub-graph shared by two callers
that holds the far translation itself: a shared node works in its own
coordinates, so its callers hand it the large point.
Floating origins in large virtual worlds answer the same problem by moving
the world to the viewer~\cite{thorne2005}; the folding does it for the
graph, without changing the scene.

\paragraph{The measurement.} The scene is built for an offset, either
grouped or with a translation per shape; \texttt{turned} puts a rotation
about the $y$ axis above the group and turns the camera and the lights
with it.

@d Move the small scene far away
@{def far_scene(offset, grouped=True, turned=False):
    """A plane, a sphere, a box and a torus, and the camera and a point light, all moved
    by offset: as one group under a translation, or each shape by a translation of
    its own; turned puts a rotation above the group."""
    offset = np.asarray(offset, float)
    scene = Build()

    def place(shape, position):
        moved = np.add(position, 0.0 if grouped else offset)
        return scene.node("translate", shape, offset=tuple(moved))
    ball = scene.node("material", scene.node("sphere", radius=0.6),
                      colour=(0.8, 0.3, 0.2))
    box = scene.node("box", half_size=(0.4, 0.4, 0.4))
    world = scene.union(place(scene.node("plane"), (0.0, 0.0, 0.0)),
                        place(ball, (0.0, 0.6, 0.0)), place(box, (1.2, 0.4, -0.5)),
                        place(scene.node("torus"), (-1.3, 0.25, 0.2)))
    turn = np.eye(3)
    if grouped:
        world = scene.node("translate", world, offset=tuple(offset))
    if turned:
        world = scene.node("rotate", world, axis=(0.0, 1.0, 0.0), angle=30.0)
        angle = np.radians(30.0)
        turn = np.array([[np.cos(angle), 0.0, np.sin(angle)], [0.0, 1.0, 0.0],
                         [-np.sin(angle), 0.0, np.cos(angle)]])
    lights = [("point_light", {"position": tuple(turn @@ ((3.0, 5.0, 2.0) + offset))}),
              ("directional_light", {"direction": tuple(turn @@ (-0.4, -1.0, -0.3)),
                                     "intensity": 0.5})]
    return scene.finish(world, turn @@ ((0.5, 1.6, 4.0) + offset),
                        turn @@ ((0.0, 0.4, 0.0) + offset), lights=lights)@| far_scene @}

The comparison renders the unmoved scene once and each moved one against
it; \texttt{origin} is passed to the compiler, so that $(0, 0, 0)$ gives
plain world coordinates.

@d Compare the moved scenes with the unmoved one
@{OFFSETS = (1e2, 1e3, 1e4, 1e5)
DIRECTION = np.array([1.0, 0.3, -0.7])


def far_errors(draw, tracing=TracingOptions(), grouped=True, turned=False, origin=None):
    """The share of hits of the unmoved scene, and per offset of OFFSETS the largest
    channel error of the moved scene against the unmoved one and the share of pixels
    off by more than 1/255 in some channel."""
    near = draw(compile_scene(far_scene((0.0, 0.0, 0.0), grouped, turned)), tracing)
    errors = []
    for offset in OFFSETS:
        scene = far_scene(offset * DIRECTION, grouped, turned)
        moved = draw(compile_scene(scene, origin), tracing)
        error = np.abs(moved.colour - near.colour).max(axis=2)
        errors.append((float(error.max()), float((error > 1.0 / 255.0).mean())))
    return float(near.hit.mean()), errors@| OFFSETS DIRECTION far_errors @}

The table's rows are measured with the default options; the claim for the
camera-relative evaluation is measured for both forms and all option sets.

@d Measure the far scenes for the text
@{def measure_far(draw, note, folder):
    for form, errors in (("World", far_errors(draw, origin=(0.0, 0.0, 0.0))[1]),
                         ("Turned", far_errors(draw, turned=True)[1]),
                         ("Relative", far_errors(draw)[1])):
        for power, (largest, share) in zip(("Two", "Three", "Four", "Five"), errors):
            note(f"Far{form}Error{power}", 255.0 * largest, _in_255(largest))
            note(f"Far{form}Off{power}", share, _percent(share))
        if form == "World":
            failing = [offset for offset, (largest, _) in zip(OFFSETS, errors)
                       if largest > 1.0 / 255.0]
            note("FarWorldFailsFrom", failing[0] if failing else "none",
                 f"$10^{{{round(np.log10(failing[0]))}}}$" if failing else "no offset")
    largest = max(error for tracing in TRACINGS for grouped in (True, False)
                  for error, _ in far_errors(draw, tracing, grouped)[1])
    note("FarRelativeEveryOption", 255.0 * largest, _in_255(largest))
    spacing = float(np.spacing(np.float32(OFFSETS[-1])))
    note("FarSpacing", spacing, _scientific(spacing))@| measure_far @}

\section{The camera inside a solid}
\label{sec:hard-inside}

\paragraph{What it tests.} A camera inside a sphere (and at its exact
centre, where the gradient vanishes), a box, the ground below a sphere, a
twisted box, a scaled sphere and a repetition of boxes.

\paragraph{The documented behaviour.} The first sample is the eye itself,
at $t = 0$, where $f < 0 = \varepsilon\cdot 0$: the hit test fires before
any step, the overlap test having nothing to compare yet, so every pixel is
a hit at distance $0$ after exactly one evaluation of the map, whatever the
options. The pixel shows the material it is in. Its normal is the
gradient of $f$ at the eye, pointing out of the solid, or, where the
gradient vanishes (the centre of the sphere), $-d$, the direction back
along the ray (Section~\ref{sec:fragment-shader}). Its shadow rays start
inside the solid, see a negative distance and return at once with the
factor $0$, so only the ambient term lights it, and fog adds nothing at
$t = 0$. The picture is therefore the solid's colour, nearly uniform.

\paragraph{Reference.} That behaviour, checked literally: every pixel a
hit, distance $0$, one step; for every one of the eighteen option sets,
raw data and colour identical bit for bit; the reference renderer's raw
data identical and its colour within $2/255$; and no NaN or infinity in
any of the debug views.

\paragraph{What it proved.} All of it, for all seven solids. A tracer
whose hit test asks for $\lvert f\rvert \le \varepsilon t$, a common
variant, fails it: from inside it steps backwards by the negative
distance.

\section{Shadow acne}
\label{sec:hard-acne}

\paragraph{What it tests.} A surface that shadows itself where it should
not. The tracer's defences (Section~\ref{sec:shading}) are that a hit
point lies outside the solid ($f \ge 0$, since the tracer never passes a
surface), and that a shadow ray starts one footprint $\delta$ off the
surface and one footprint along the ray. The test reads the shadow
factors themselves, through the shadow view (Section~\ref{sec:debug-views}),
which shows the $\sigma_l$ of equation~\eqref{eq:soft-shadow} of the first
three lights in the three channels.

\paragraph{Reference.} Two analytic facts. A plane facing its lights is
fully lit: the scene is the ground alone under three directional lights at
elevations of $90^\circ$, $45^\circ$ and $20^\circ$, and every hit pixel
must show $\sigma = 1 \pm 10^{-3}$ for each light. And the brightness of a
sphere lit from the side falls monotonically from its brightest point
across the terminator, where $n\cdot\hat l$ reaches $0$: with the ambient
term and fog off and no specular highlight, the brightness is $\sigma
L\rho\,(n\cdot\hat l)$, and along every row through the sphere it must
never rise (by more than $10^{-5}$) from the row's brightest pixel to the
dark side.

\paragraph{What it proved.} The shadow factor of the plane differs from
$1$ by at most $\hardAcnePlaneDeviation$ on any hit pixel, for every light
and option set, and the largest rise along a row of the sphere is
$\hardAcneTerminatorRise$. Removing the lift off the surface alone does not
bring acne back, because the first shadow sample, a footprint along the
ray towards a light in front of the surface, is then still outside; a lift
in the wrong direction (into the surface) turns every factor to $0$ and
fails both tests.

\paragraph{Where it breaks.} Not through acne but through the penumbra
estimate itself. Along a plane lit at an elevation $\alpha$, a shadow ray
from the surface sees $h = \delta + t\sin\alpha$, so $k h/t$ tends to $k
\sin\alpha$: below $\arcsin(1/k) \approx 4.8^\circ$ (for the default
softness $k = 12$) the estimate darkens the plane with its own shadow,
towards $S(k\sin\alpha)$. With the default budget of 16 shadow steps the
ray gives up before its estimate has come down, and the plane looks
nearly lit (a median factor of
$\hardAcneGrazingTwoBudget$ at $2^\circ$ and $\hardAcneGrazingOneBudget$
at $1^\circ$); with 2000 steps the plane's median factor comes out as the
formula says, $\hardAcneGrazingTwoCareful$ at $2^\circ$ and
$\hardAcneGrazingOneCareful$ at $1^\circ$ (predicted
$\hardAcneGrazingTwoPredicted$ and $\hardAcneGrazingOnePredicted$).

\paragraph{The measurement.} The ground is lit by directional lights given
by elevation and azimuth; the shadow view gives their factors at the hit
pixels.

@d Light the ground and read its shadow factors
@{def lit_ground(elevations=(90.0, 45.0, 20.0), azimuths=(0.0, 30.0, 200.0)):
    """The ground plane alone under directional lights at the given elevations and
    azimuths (degrees)."""
    scene = Build()
    lights = []
    for elevation, azimuth in zip(np.radians(elevations), np.radians(azimuths)):
        direction = (-np.cos(elevation) * np.cos(azimuth), -np.sin(elevation),
                     -np.cos(elevation) * np.sin(azimuth))
        lights.append(("directional_light", {"direction": direction}))
    return compile_scene(scene.finish(scene.node("plane"), (0.0, 1.5, 4.0),
                                      (0.0, 0.0, -4.0), 60.0, lights))


def ground_shadow_factors(draw, tracing, compiled=None):
    """The share of hits, and the shadow factors (N, 3) of the hit pixels of the lit
    ground."""
    frame = draw(compiled or lit_ground(), tracing, View(kind="shadows"))
    return float(frame.hit.mean()), frame.colour[frame.hit][:, :3].astype(float)@| lit_ground ground_shadow_factors @}

The sphere is lit from the right, without ambient light and fog; each row
through it is read from its brightest pixel towards the dark side.

@d Light a sphere from the side and read its rows
@{def lit_sphere():
    scene = Build()
    ball = scene.node("material", scene.node("sphere", radius=1.0),
                      colour=(0.8, 0.8, 0.8), specular=0.0)
    light = ("directional_light", {"direction": (-1.0, 0.0, 0.0)})
    return compile_scene(scene.finish(ball, (0.0, 0.0, 4.0), (0.0, 0.0, 0.0), 40.0,
                                      [light]))


def terminator_rows(draw, tracing):
    """Along every row with more than ten hits, the brightness from the brightest pixel
    to the dark side."""
    shading = ShadingOptions(ambient=0.0, fog_density=0.0)
    frame = draw(lit_sphere(), tracing, shading=shading)
    brightness = frame.colour[..., :3].sum(axis=2)
    rows = []
    for row in range(frame.hit.shape[0]):
        if frame.hit[row].sum() > 10:
            along = brightness[row, frame.hit[row]][::-1]
            rows.append(along[along.argmax():])
    return rows@| lit_sphere terminator_rows @}

Where the estimate breaks, the ground is lit by one light at a low
elevation; the median factor of its hit pixels is compared with
$S(k\sin\alpha)$.

@d Build the ground under a grazing light
@{def smoothstep(x):
    x = np.clip(x, 0.0, 1.0)
    return x * x * (3.0 - 2.0 * x)


def grazing_light_shadow(draw, elevation, shadow_steps,
                         softness=ShadingOptions().shadow_softness):
    """The median shadow factor of the ground lit at a low elevation (degrees), and the
    factor S(k sin alpha) that the penumbra estimate tends to."""
    compiled = lit_ground((elevation,), (30.0,))
    tracing = TracingOptions(shadow_steps=shadow_steps)
    _, factors = ground_shadow_factors(draw, tracing, compiled)
    predicted = smoothstep(softness * np.sin(np.radians(elevation)))
    return float(np.median(factors[:, 0])), float(predicted)@| grazing_light_shadow @}

@d Measure shadow acne for the text
@{def measure_acne(draw, note, folder):
    deviation = max(np.abs(ground_shadow_factors(draw, tracing)[1] - 1.0).max()
                    for tracing in TRACINGS)
    note("AcnePlaneDeviation", float(deviation), f"{deviation:.1e}" if deviation else "0")
    rise = max(float(np.diff(row).max())
               for tracing in TRACINGS for row in terminator_rows(draw, tracing))
    note("AcneTerminatorRise", rise, f"{rise:.1e}" if rise > 0.0 else "0")
    for elevation, name in ((1.0, "One"), (2.0, "Two")):
        budget, _ = grazing_light_shadow(draw, elevation, TracingOptions().shadow_steps)
        careful, predicted = grazing_light_shadow(draw, elevation, 2000)
        note(f"AcneGrazing{name}Budget", budget, f"{budget:.2f}")
        note(f"AcneGrazing{name}Careful", careful, f"{careful:.2f}")
        note(f"AcneGrazing{name}Predicted", predicted,
             f"{predicted:.2f}")@| measure_acne @}

\section{A limited repetition of an off-centre box}
\label{sec:hard-repetition}

\paragraph{What it tests.} The limited repetition of
Section~\ref{sec:repetition} evaluates the shape in as many cells around
the point's own as the shape's box requires, here, since the box fits in
its cell with a margin, the own cell alone (Section~\ref{sec:one-cell}),
and bounds the distance to every copy it leaves out, because a shape off
its cell's centre may be nearer in a neighbouring cell. The test makes
$3\times1\times3$ copies of a box of half-size $(0.4, 0.3, 0.5)$ moved by
$(0.45, 0, -0.3)$ from the centre of cells 2 wide, and looks at them from
above and aside, so that neighbours hide each other.

\paragraph{Reference.} The brute-force union of the nine boxes, each moved
to its place by its own translation. On $2\cdot10^4$ random points the
repetition's numpy map must never exceed the union's, and must equal it
within $0.15$ of a box, the gap between the boxes and their cells' walls;
and for every option set the GL renderer must draw both with the same hit
mask and the same distances.

\paragraph{What it proved.} The maps agree to $\hardRepetitionMapError$
where they must, the rounding of double precision; the masks differ on
\hardRepetitionMaskDifferences{} pixels in all eighteen option sets and
the distances agree to $\hardRepetitionDistanceError$ relative, the
rounding of single precision. A repetition that evaluates the point's
own cell and forgets the copies it leaves out, as the infinite repetition
once did, exceeds the distance by up to $\hardRepetitionOneCellError$ and
changes \hardRepetitionOneCellPixels{} pixels of the mask.

\paragraph{Where it breaks.} Nowhere that the box of the shape describes:
a shape that reaches into the next cells widens the neighbourhood, up to
four cells on either side, and beyond that the node warns.

\paragraph{The measurement.} The repetition and the nine boxes share the
box, its offset, the spacing and the view.

@d Build the repeated box and its nine copies
@{SPACING, LIMIT = (2.0, 2.0, 2.0), (1.0, 0.0, 1.0)
ONE_CELL = (("round((p - box_centre) / spacing)", "round(p / spacing)"),
            ("vec2(min(inner, others), own.y)", "own"))
GAP = 0.15
CELL_BOX, CELL_OFFSET = (0.4, 0.3, 0.5), (0.45, 0.0, -0.3)
EYE, TARGET = (3.5, 4.0, 5.5), (0.0, 0.0, 0.0)


def repeated(library=LIBRARY, kind="limited_repetition"):
    scene = Build(library)
    box = scene.node("translate", scene.node("box", half_size=CELL_BOX),
                     offset=CELL_OFFSET)
    copies = scene.node(kind, box, spacing=SPACING, limit=LIMIT)
    return compile_scene(scene.finish(copies, EYE, TARGET, lights=[SUN]))


def nine_boxes():
    """The brute-force union: the nine boxes placed one by one."""
    scene = Build()
    cells = [np.multiply((i, 0, k), SPACING) for i in (-1, 0, 1) for k in (-1, 0, 1)]
    boxes = [scene.node("translate", scene.node("box", half_size=CELL_BOX),
                        offset=tuple(np.add(CELL_OFFSET, cell))) for cell in cells]
    return compile_scene(scene.finish(scene.union(*boxes), EYE, TARGET, lights=[SUN]))@| nine_boxes ONE_CELL GAP @}

@d Compare the repetition with the nine boxes
@{def repetition_map_error(compiled):
    """The largest error of a repetition's numpy map against the nine boxes' on 20 000
    random points: above the union anywhere, or off it within GAP of a box."""
    points = np.random.default_rng(3).uniform(-5.0, 5.0, (20_000, 3))
    union = nine_boxes().evaluate(points)[:, 0]
    error = compiled.evaluate(points)[:, 0] - union
    return float(max(error.max(), np.abs(error[union < GAP]).max()))


def trace_repetition(draw, tracing, compiled=None):
    """The share of hits of the repetition, the pixels whose mask differs from the nine
    boxes', and the largest difference of the distances of common hits relative to
    the largest distance."""
    copies, union = draw(compiled or repeated(), tracing), draw(nine_boxes(), tracing)
    both = copies.hit & union.hit
    t = union.distance[both]
    relative = np.abs(copies.distance[both] - t).max() / t.max() if both.any() else np.inf
    differing = int((copies.hit != union.hit).sum())
    return float(copies.hit.mean()), differing, float(relative)@| repetition_map_error trace_repetition @}

The broken repetition evaluates the copy of the point's own cell alone, the cells
centred on the copies' places rather than on the box, and forgets the copies it
leaves out: its value is that copy's.

@d Measure the repetition for the text
@{def measure_repetition(draw, note, folder):
    error = repetition_map_error(repeated())
    note("RepetitionMapError", error, _scientific(error))
    traced = [trace_repetition(draw, tracing) for tracing in TRACINGS]
    note("RepetitionMaskDifferences", max(differing for _, differing, _ in traced))
    relative = max(distance for _, _, distance in traced)
    note("RepetitionDistanceError", relative, _scientific(relative))
    library = altered_library(folder, "limited_repetition", *ONE_CELL)
    broken = repeated(library, "broken_limited_repetition")
    error = repetition_map_error(broken)
    note("RepetitionOneCellError", error, f"{error:.2f}")
    note("RepetitionOneCellPixels", trace_repetition(draw, TracingOptions(), broken)[1])@| measure_repetition @}

\section{A twisted box}
\label{sec:hard-twist}

\paragraph{What it tests.} A distance that is not 1-Lipschitz. The twisted
box of Section~\ref{sec:twisted-box}, half-size $(0.5, 1.2, 0.5)$ twisted
by 4 radians per unit of height, changes up to $L = \hardTwistLipschitz$
times faster than the point moves (the node's formula of
Section~\ref{sec:twisted-box}); the node divides by that factor. The test traces it with
every option set at $96\times54$.

\paragraph{Reference.} Hart's remedy for a map whose Lipschitz constant is
not known is to step by a fraction of the distance~\cite{hart-sphere-tracing}. The
reference renderer traces the twisted box slowly but surely, in double
precision with the step scale $\lambda = 1/4$ of
Section~\ref{sec:sphere-tracing} and 4000 steps, plain, once for each hit
threshold of the grid; it needs at most \hardTwistReferenceSteps{}
steps. The GL mask must equal it except on grazing rays and on rays
that ran out of steps.

\paragraph{What it proved.} With the node's factor,
\hardTwistUnexplained{} pixels differ for any other reason. The
differences that remain are \hardTwistGrazing{} grazing rays per option
set, and, with candidates on, \hardTwistCandidates{} rays that ran out of
steps (the divided distance makes steps about three times shorter near the
surface) and were resolved by their candidates within the pixel's cone.
Without the factor the same check finds \hardTwistWithoutFactor{} pixels
per option set that no rule explains, rays that jumped through corners of
the twisted box.

\paragraph{Where it breaks.} The price of the factor is the budget: a
bound $L$ times too small needs about $L$ times the steps near surfaces,
so with small budgets the candidate rule, not the hit test, decides the
silhouettes of the twisted box.

\paragraph{The measurement.} The node's Lipschitz factor is evaluated by
its own formula, for the half-size and the twist of the test:
$L = \tfrac12\bigl(\lvert k\rvert r + \sqrt{(kr)^2 + 4}\bigr)$ with $r$ the
radius of the box's cross-section, $\lVert(x, z)\rVert$.

@d Build the twisted box with its Lipschitz factor
@{TWIST_HALF_SIZE, TWIST = (0.5, 1.2, 0.5), 4.0
TWIST_SIZE, TWIST_REACH = (96, 54), 20.0
WITHOUT_FACTOR = ("d / lipschitz", "d")


def twisted(library=LIBRARY, kind="twisted_box"):
    scene = Build(library)
    shape = scene.node(kind, half_size=TWIST_HALF_SIZE, twist=TWIST)
    return compile_scene(scene.finish(shape, (2.0, 1.2, 2.6), (0.0, 0.0, 0.0), 55.0,
                                      [SUN]))


def twist_lipschitz(half_size=TWIST_HALF_SIZE, twist=TWIST):
    """The twisted box's Lipschitz factor by the node's formula: (|k| r + sqrt((k r)^2 +
    4)) / 2, r = |(x, z)|."""
    radius = np.hypot(half_size[0], half_size[2])
    return 0.5 * (abs(twist) * radius + np.sqrt((twist * radius) ** 2 + 4.0))@| twist_lipschitz WITHOUT_FACTOR @}

The careful references are traced once per threshold, without shadows;
each traced frame is compared with the reference of its threshold.

@d Trace the twisted box carefully and compare
@{def twisted_references():
    """Per hit threshold of BUDGETS, the twisted box traced slowly but surely: steps of
    a quarter, 4000 of them."""
    compiled = twisted()
    references = {}
    for _, epsilon in BUDGETS:
        careful = TracingOptions(max_steps=4000, epsilon=epsilon, step_scale=0.25,
                                 max_distance=TWIST_REACH, shadow_steps=0)
        references[epsilon] = render_reference(compiled, *TWIST_SIZE, tracing=careful)
        check_frame(references[epsilon], careful, len(compiled.lights))
    return references


def trace_twisted(draw, references, tracing, compiled=None):
    """The twisted box traced with `tracing` out to TWIST_REACH, its mask compared with
    the reference's."""
    tracing = dataclasses.replace(tracing, max_distance=TWIST_REACH)
    compiled = compiled or twisted()
    frame = draw(compiled, tracing, size=TWIST_SIZE)
    _, directions = rays(compiled, TWIST_SIZE)
    truth = references[tracing.epsilon].hit
    return compare_masks(frame.hit, truth, frame, tracing, compiled, directions)@| twisted_references trace_twisted @}

@d Measure the twisted box for the text
@{def measure_twist(draw, note, folder):
    note("TwistLipschitz", twist_lipschitz(), f"{twist_lipschitz():.2f}")
    references = twisted_references()
    note("TwistReferenceSteps",
         int(max(reference.steps.max() for reference in references.values())))
    cases = {tracing: trace_twisted(draw, references, tracing) for tracing in TRACINGS}
    grazing = [int((case.grazing & ~case.exhausted).sum()) for case in cases.values()]
    note("TwistGrazing", max(grazing), _range(grazing))
    resolved = [int(case.exhausted.sum()) for tracing, case in cases.items()
                if tracing.best_candidate]
    note("TwistCandidates", max(resolved), _range(resolved))
    note("TwistUnexplained", sum(len(case.unexplained) for case in cases.values()))
    broken = twisted(altered_library(folder, "twisted_box", WITHOUT_FACTOR),
                     "broken_twisted_box")
    unexplained = [len(trace_twisted(draw, references, tracing, broken).unexplained)
                   for tracing in TRACINGS]
    note("TwistWithoutFactor", max(unexplained), _range(unexplained))@| measure_twist @}

\section{Normals}
\label{sec:hard-normals}

\paragraph{What it tests.} The tetrahedron estimate of the normal,
equation~\eqref{eq:tetrahedron-normal}, with the step $h$ tied to the
pixel's footprint, on a box, a large sphere (radius 1.5) and a small one
(radius 0.4), read through the normal view.

\paragraph{Reference.} The analytic normals: the face normal of the box,
away from its edges (farther than $3\sqrt3\,h$ from every edge, three
times the reach of the tetrahedron's corners), and the radial direction of
a sphere, at the hit point the tracer reports. The sphere needs one more
piece of analysis, because the estimate is biased there. Expanding $f(p +
hk_j)$ to second order, the first-order terms give $4h\nabla f$ (the text
of Section~\ref{sec:fragment-shader}); the second-order terms are
$\tfrac{h^2}{2}\sum_j k_j\,(k_j^{\mathsf T} H k_j)$ with the Hessian $H =
(I - nn^{\mathsf T})/R$ of a sphere's distance at radius $R$, and since the
corners of the tetrahedron have $\sum_j k_{jx}k_{jy}k_{jz} = 4$ this does
not vanish:
\[
  g = 4h\Bigl(n - \frac{h}{R}\,(n_y n_z,\; n_x n_z,\; n_x n_y)\Bigr) + O(h^3).
\]
The part of the correction perpendicular to $n$ is at most $\tfrac12$
(for $n$ in a coordinate plane at $45^\circ$ between two axes), so the
estimated normal is off by at most
\begin{equation}
  \arctan\frac{h}{2R}
  \label{eq:normal-bias}
\end{equation}
on a sphere of radius $R$: one degree for $R = 29h$. The test requires,
for every option set, every pixel on the box away from edges and on the
large sphere within $1^\circ$, every pixel on either sphere within the
bias~\eqref{eq:normal-bias} (with $2\,\%$ and $0.05^\circ$ to spare), and
that the small sphere indeed has pixels whose bias exceeds a degree.

\paragraph{What it proved.} On the box's faces, away from edges, the
largest error is $\hardNormalsFace^\circ$: the estimate is exact for a
linear $f$. On the large sphere the largest error over all option sets is
$\hardNormalsLarge^\circ$, on the small one $\hardNormalsSmall^\circ$; the
largest ratio of error to the bias that equation~\eqref{eq:normal-bias}
predicts for the pixel lies between $\hardNormalsRatioLow$ and
$\hardNormalsRatioHigh$ in every option set, so the bound is the error and
not just a bound.
At the edges of the box the estimate blends two faces (up to
$\hardNormalsEdges^\circ$ off, the normal of a rounded edge a footprint
wide), and it is finite there, as everywhere. Three broken versions, made
by hand, each failed the test: a step four times the footprint (four
times the bias), a tetrahedron with one corner mirrored, and a step of
$10^{-4}$ footprints, at which the rounding of single precision dominates
the differences.

\paragraph{Where it breaks.} On anything curved more tightly than about
29 footprints: small spheres far away, thin cylinders, fillets. The
error is of first order in $h/R$, and it could be made second order by
central differences along the three axes (six evaluations instead of four,
whose odd terms cancel) or halved by a step of half a footprint; neither
is needed for the one-degree claim at the sizes the scenes are seen at.

\paragraph{The measurement.} Two spheres and a box, each placed by a
translation. The analytic normal of a hit point is that of the nearest
shape; on the box it is the normal of the face the point lies outside of
most, and a point counts as away from the edges when its second-largest
coordinate beyond the box is more than three tetrahedron reaches inside.

@d Build the spheres and the box with their analytic normals
@{BALLS = ((np.array([-1.3, 0.2, -1.0]), 1.5), (np.array([0.3, 1.0, 1.0]), 0.4))
BLOCK_CENTRE, BLOCK = np.array([1.4, 0.0, 0.0]), np.array([0.6, 0.5, 0.7])


def spheres_and_box():
    scene = Build()
    shapes = [scene.node("translate", scene.node("sphere", radius=radius),
                         offset=tuple(centre)) for centre, radius in BALLS]
    block = scene.node("box", half_size=tuple(BLOCK))
    shapes.append(scene.node("translate", block, offset=tuple(BLOCK_CENTRE)))
    return compile_scene(scene.finish(scene.union(*shapes), (1.0, 1.5, 3.5),
                                      (0.0, 0.0, 0.0), 45.0, [SUN]))


def analytic_normals(points, step):
    """For points on the spheres and the box: the analytic normals (N, 3), the radius of
    curvature (inf on the box), and whether a point lies more than three times the
    tetrahedron's reach from every edge of the box."""
    distances = [np.linalg.norm(points - centre, axis=1) - radius
                 for centre, radius in BALLS]
    beyond = np.abs(points - BLOCK_CENTRE) - BLOCK
    distances.append(np.linalg.norm(np.maximum(beyond, 0.0), axis=1)
                     + np.minimum(beyond.max(axis=1), 0.0))
    nearest = np.abs(np.array(distances)).argmin(axis=0)
    rows, face = np.arange(len(points)), beyond.argmax(axis=1)
    normals = np.zeros_like(points)
    normals[rows, face] = np.sign((points - BLOCK_CENTRE)[rows, face])
    curvature = np.full(len(points), np.inf)
    for index, (centre, radius) in enumerate(BALLS):
        on = nearest == index
        radial = points[on] - centre
        normals[on] = radial / np.linalg.norm(radial, axis=1, keepdims=True)
        curvature[on] = radius
    reach = 3.0 * np.sqrt(3.0) * step
    away = (nearest < len(BALLS)) | (np.sort(beyond, axis=1)[:, -2] < -reach)
    return normals, curvature, away@| spheres_and_box analytic_normals @}

The normal view encodes $\tfrac12 + \tfrac12 n$; the step $h$ is the
pixel's footprint at the hit, as the shader takes it.

@d Measure the angle of each estimated normal
@{@@dataclasses.dataclass(frozen=True)
class NormalErrors:
    """Per hit pixel of the normal view: the angle (degrees) between the estimated and
    the analytic normal, the bias atan(h / 2R) of equation (normal-bias), the radius
    of curvature (inf on the box), away from edges."""
    error: np.ndarray
    bias: np.ndarray
    curvature: np.ndarray
    away: np.ndarray


def normal_errors(draw, tracing):
    compiled = spheres_and_box()
    frame = draw(compiled, tracing, View(kind="normals"))
    camera, directions = rays(compiled)
    t = frame.distance[frame.hit].astype(float)
    points = camera.eye + t[:, None] * directions[frame.hit]
    step = np.maximum(camera.pixel_angle * t, 1e-4)
    expected, curvature, away = analytic_normals(points, step)
    estimated = 2.0 * frame.colour[frame.hit][:, :3].astype(float) - 1.0
    cosine = (np.einsum("ij,ij->i", estimated, expected)
              / np.linalg.norm(estimated, axis=1))
    error = np.degrees(np.arccos(np.clip(cosine, -1.0, 1.0)))
    bias = np.degrees(np.arctan(step / (2.0 * curvature)))
    return NormalErrors(error, bias, curvature, away)@| NormalErrors normal_errors @}

@d Measure the normals for the text
@{def measure_normals(draw, note, folder):
    errors = [normal_errors(draw, tracing) for tracing in TRACINGS]
    face = max(e.error[np.isinf(e.curvature) & e.away].max() for e in errors)
    note("NormalsFace", face, f"{face:.2f}" if face else "0")
    for name, radius in (("Large", BALLS[0][1]), ("Small", BALLS[1][1])):
        largest = max(e.error[e.curvature == radius].max() for e in errors)
        note(f"Normals{name}", largest, f"{largest:.2f}")
    ratios = []
    for e in errors:
        curved = np.isfinite(e.curvature)
        ratios.append((e.error[curved] / e.bias[curved]).max())
    note("NormalsRatioLow", min(ratios), f"{min(ratios):.3f}")
    note("NormalsRatioHigh", max(ratios), f"{max(ratios):.3f}")
    edges = max(e.error[np.isinf(e.curvature) & ~e.away].max() for e in errors)
    note("NormalsEdges", edges, f"{edges:.0f}")@| measure_normals @}

\section{Writing the numbers of this chapter}
\label{sec:hard-numbers}

The text of this chapter reads its measured numbers from
\texttt{build/bench/hard\_cases\_numbers.tex}, a file of \LaTeX{} commands
written by \texttt{PYTHONPATH=build python -m qde.bench.hard\_cases}
(\texttt{make bench} runs it, and \texttt{make pdf} when the file
\texttt{hard\_cases.csv} is missing). Each case contributes its numbers
through a function \texttt{measure\_}\emph{case}\texttt{(draw, note,
folder)}, shown in the case's section: \texttt{draw} renders a checked
frame, \texttt{note(name, value, text)} records the number
\verb|\hard|\emph{name} with its value for the CSV file and its text for
\LaTeX{} (by default the value itself), and \texttt{folder} is a scratch
folder for broken copies of nodes. Numbers the text quotes as ranges over
the option sets are written as ``low to high''.

@d Format the numbers of the text
@{THRESHOLD_NAMES = {1e-2: "Coarse", 1e-3: "Medium", 1e-4: "Fine"}
OMEGA_NAMES = {1.0: "Plain", 1.2: "Relaxed", 1.6: "Overrelaxed"}


def _in_255(error):
    if error == 0.0:
        return "0"
    return f"{255.0 * error:.{2 if error < 1.0 / 255.0 else 1}f}"


def _percent(share):
    return "0" if share == 0.0 else f"{100.0 * share:.{2 if share < 0.1 else 1}f}\\,\\%"


def _range(values):
    low, high = min(values), max(values)
    return f"{low}" if low == high else f"{low} to {high}"


def _scientific(value, digits=1):
    mantissa, exponent = f"{value:.{digits}e}".split("e")
    return f"{mantissa}\\cdot10^{{{int(exponent)}}}"@}

Both files are written atomically, through a partial file renamed into
place, so that an interrupted run leaves no half-written file behind.

@d Write the numbers and their rows
@{def write_numbers(numbers, path):
    """The LaTeX commands \\hard<Name> of the numbers (name, value, text), written
    atomically."""
    lines = [f"\\newcommand{{\\hard{name}}}{{{text}}}" for name, _, text in numbers]
    write_file(path, "\n".join(lines) + "\n")


def write_rows(numbers, path):
    """One row name,value per number, written atomically."""
    write_csv(path, [("name", "value"), *((name, value) for name, value, _ in numbers)])@}

The benchmark runs the cases one after another, printing the time so far
after each, names the machine, and writes the commands and then the CSV
file: \texttt{make pdf} makes the measurements only when the CSV file is
missing, so it must not exist unless the commands do.

@d Run the measurements of the hard cases
@{MEASUREMENTS = (measure_plane, measure_shells, measure_ellipsoids, measure_far,
                measure_acne, measure_repetition, measure_twist, measure_normals)


def main():
    """Measure every hard case; write hard_cases_numbers.tex, then hard_cases.csv."""
    start = time.perf_counter()
    renderer = CheckedRenderer()
    machine = f"{os.cpu_count()} cores, {GL.glGetString(GL.GL_RENDERER).decode()}"
    numbers = []

    def note(name, value, text=None):
        numbers.append((name, value, f"{value}" if text is None else text))
    with tempfile.TemporaryDirectory() as folder:
        for measure in MEASUREMENTS:
            measure(renderer.draw, note, folder)
            print(f"{measure.__name__}: {time.perf_counter() - start:.1f} s")
    renderer.delete()
    seconds = time.perf_counter() - start
    note("Machine", machine, machine.replace("_", "\\_").replace("%", "\\%"))
    note("WallSeconds", round(seconds), f"{seconds:.0f}")
    OUTPUT.mkdir(parents=True, exist_ok=True)
    write_numbers(numbers, OUTPUT / "hard_cases_numbers.tex")
    write_rows(numbers, OUTPUT / "hard_cases.csv")
    print(f"machine: {machine}; wrote {OUTPUT / 'hard_cases.csv'} "
          f"({len(numbers)} rows); wall time {seconds:.0f} s")@| MEASUREMENTS @}

The module writes into the folder \texttt{bench} beside the tangled
package it runs from, as the benchmark of Chapter~\ref{chap:speed} does.
\texttt{qde.render} is imported first, because it chooses the EGL
platform before OpenGL is loaded.

The module gathers the fragments of this chapter in its order: first the
tools that every case uses, from the grid of options to the formatting of
numbers, then the cases one section after another.

@d Provide the tools that every hard case uses
@{@<Build the grid of tracing options@>


@<Build a scene as nested calls@>


@<Make a broken copy of a built-in node@>


@<Draw frames and check each one@>


@<Refuse a frame with NaN, infinity or a ray past its budget@>


@<Find the rays of the pixels@>


@<Find the threshold of each pixel@>


@<Walk a ray for its closest relative approach@>


@<Classify the pixels where two masks differ@>


@<Format the numbers of the text@>@}

The first four cases are about stepping along a ray: the plane, the thin
shells, the scaled sphere and the scene far from the origin.

@d Gather the cases of planes, shells, scales and distance
@{@<Test the case of the plane@>


@<Test the case of the thin shells@>


@<Test the case of the scaled sphere@>


@<Test the case of the scene far from the origin@>@}

The other four are about shading and about distances that are bounds
(the camera inside a solid is a test only and quotes no numbers):
shadow acne, the limited repetition, the twisted box and the normals.

@d Gather the cases of shadows, bounds and normals
@{@<Test the case of shadow acne@>


@<Test the case of the limited repetition@>


@<Test the case of the twisted box@>


@<Test the case of the normals@>@}

Each case is its scene, its comparison and its numbers, in the order of
its section.


@d Test the case of the plane
@{@<Predict the steps to a plane@>


@<Count the steps of a traced plane@>


@<Trace the plane and compare it with the analytic one@>


@<Measure the plane for the text@>@}

@d Test the case of the thin shells
@{@<Build the grid of thin shells@>


@<Compare the relaxed shells with the plain ones@>


@<Measure the shells for the text@>@}

@d Test the case of the scaled sphere
@{@<Build the scaled sphere and the analytic ellipsoid@>


@<Count the traced hits against the ellipsoid@>


@<Measure the ellipsoids for the text@>@}

@d Test the case of the scene far from the origin
@{@<Move the small scene far away@>


@<Compare the moved scenes with the unmoved one@>


@<Measure the far scenes for the text@>@}

@d Test the case of shadow acne
@{@<Light the ground and read its shadow factors@>


@<Light a sphere from the side and read its rows@>


@<Build the ground under a grazing light@>


@<Measure shadow acne for the text@>@}

@d Test the case of the limited repetition
@{@<Build the repeated box and its nine copies@>


@<Compare the repetition with the nine boxes@>


@<Measure the repetition for the text@>@}

@d Test the case of the twisted box
@{@<Build the twisted box with its Lipschitz factor@>


@<Trace the twisted box carefully and compare@>


@<Measure the twisted box for the text@>@}

@d Test the case of the normals
@{@<Build the spheres and the box with their analytic normals@>


@<Measure the angle of each estimated normal@>


@<Measure the normals for the text@>@}

The imports put \texttt{qde.render} first, for the reason given above.

@d Import for the hard-case measurements
@{import dataclasses
import json
import os
import tempfile
import time
from pathlib import Path

from qde.render import (Renderer, ShadingOptions, TracingOptions, View,  # first: EGL
                        camera_frame, headless_context, render_reference)
from qde.render.reference import primary_directions, relaxation

import numpy as np
from OpenGL import GL

import qde
from qde.compiler import compile_scene
from qde.model import NodeLibrary, SceneGraph
from qde.model.definitions import BUILTIN_FOLDER
from qde.storage.files import write_csv, write_file@}

@o qde/bench/hard_cases.py
@{# Tangled from chapters/hard-cases.w: edit the chapter, not this file.
"""The measurements of the chapter "Hard cases": scenes, references, the numbers."""

@<Import for the hard-case measurements@>

OUTPUT = Path(qde.__file__).resolve().parent.parent / "bench"
@<Provide the tools that every hard case uses@>


@<Gather the cases of planes, shells, scales and distance@>


@<Gather the cases of shadows, bounds and normals@>


@<Write the numbers and their rows@>


@<Run the measurements of the hard cases@>


if __name__ == "__main__":
    main()
@}
