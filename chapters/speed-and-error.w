\chapter{Speed against error}
\label{chap:speed}

Every option of the sphere tracer (Section~\ref{sec:options}) trades speed
for accuracy. A smaller step budget or a larger hit threshold stops rays
sooner and leaves them further from the surface; over-relaxation takes
longer steps that may have to be taken back; the best-candidate rule turns
rays that ran out of steps into hits that may be wrong. Which settings are
good enough, and what do they cost? This chapter measures it. For three
scenes it renders a converged reference, renders the same scenes again with
every combination of a grid of tracing options, and compares: the cost of
each combination in map evaluations per pixel, its error in the colours and
the hit mask against the reference. The renderer's defaults are then chosen
among the combinations that no other one beats in both cost and error, by a
stated rule, and the measured figures of the choice go into a table.

Everything in this chapter that was measured comes from one run of the
benchmark \texttt{python -m qde.bench.speed\_error} (run by
\texttt{make bench}, and by \texttt{make pdf} when its output is missing).
It writes the table \texttt{build/bench/speed\_error.csv}, the plots and
pictures of this chapter, and two small \LaTeX{} files with its numbers
that the text below reads; no measured number in the text is typed by hand.

\input{bench/speed_error_numbers.tex}

The run that made this document took \speedWallSeconds~s on
\speedMachine.

\section{Method}
\label{sec:speed-method}

\subsection{Cost}

The cost of a frame is, on the machine QDE is built on, close to
proportional to the number of times the map is evaluated
(Section~\ref{sec:render-speed}). The raw per-pixel data of the renderer
(Section~\ref{sec:raw-data}) count those evaluations exactly, per pixel,
for the primary ray and for the shadow rays, and unlike a time they are the
same in every run. The benchmark therefore measures cost as the mean number
of \emph{primary steps} per pixel, with its 99th percentile (the rays near
silhouettes and horizons that spend the most), and the mean number of
\emph{shadow steps} per pixel summed over the lights; both means are taken
over all pixels, misses included. It also reports the frame rate, timed as
the render benchmark times one configuration (a warm-up frame, then
\renderRuns{} frames each between two \texttt{glFinish} calls,
Section~\ref{sec:render-speed}), as their median; on a shared two-core machine it varies from run to
run, the step counts do not. The frames are drawn with the parameters
compiled in as constants (Section~\ref{sec:constant-parameters}), as the
player draws them, and with the options as constants
(section~\ref{sec:constant-options}): each configuration of a sweep is a
program of its own, built before its untimed first frame.

\subsection{Error}

The error of an image $x$ is measured against the reference image $r$ of the
same scene, both in display-encoded RGB in $[0, 1]$ as the renderer writes
them into its float target (no rounding to 8 bits), the alpha channel left
out. Over the $N$ pixels $p$ and the three channels $c$,
\begin{equation}
  \mathrm{RMSE} = \sqrt{\frac{1}{3N}\sum_{p}\sum_{c}(x_{pc} - r_{pc})^2},
  \qquad
  \mathrm{PSNR} = 20\log_{10}\frac{1}{\mathrm{RMSE}}\ \mathrm{dB},
  \label{eq:psnr}
\end{equation}
the peak signal being 1. PSNR is a blunt measure of what a viewer
sees~\cite{wang2004}: a few wrong pixels and a faint error everywhere can
have the same PSNR. Two counts say which of the two it is: the percentage
of pixels whose largest channel error exceeds $n/255$,
\[
  \mathrm{off}_n = \frac{100}{N}\,\#\{p : \max_c \lvert x_{pc} - r_{pc}\rvert > n/255\},
\]
for $n = 2$ (a difference that careful eyes may see) and $n = 16$ (a
wrong pixel), and the percentage of pixels whose hit flag differs from the
reference's, $\mathrm{mask} = \frac{100}{N}\#\{p : h_p \ne h^{\mathrm{ref}}_p\}$:
a ray that found a surface where there is none, or missed one.

@d Measure the error of an image against the reference
@{def rmse(colour, reference):
    """The root-mean-square difference of the RGB channels of two (H, W, 4) images."""
    difference = colour[..., :3].astype(np.float64) - reference[..., :3]
    return float(np.sqrt(np.mean(difference ** 2)))


def psnr(colour, reference):
    """The peak signal-to-noise ratio in dB for a peak of 1; inf for equal images."""
    error = rmse(colour, reference)
    return math.inf if error == 0.0 else 20.0 * math.log10(1.0 / error)


def pct_off(colour, reference, levels):
    """The percentage of pixels whose largest RGB error exceeds levels / 255."""
    difference = colour[..., :3].astype(np.float64) - reference[..., :3]
    return 100.0 * float(np.mean(np.abs(difference).max(axis=2) > levels / 255.0))


def pct_mask(hit, reference_hit):
    """The percentage of pixels whose hit flags differ."""
    different = np.asarray(hit) != np.asarray(reference_hit)
    return 100.0 * float(np.mean(different))@| pct_off pct_mask @}

\subsection{The reference}

The reference of a scene is what the tracer converges to: plain sphere
tracing~\cite{hart-sphere-tracing} ($\omega = 1$, no best candidate), a budget of
4000 steps, a hit threshold of $\varepsilon = 10^{-6}$ relative to the
distance travelled, 2000 steps for each shadow ray, the default shading, and
the same float32 RGBA target as every other frame. That it has converged is
checked, not assumed: the scene is rendered once more with both budgets
doubled and $\varepsilon$ halved, and no pixel should then change by more
than $0.5/255$ in any channel. The check records the largest change, the
number of pixels that change by more than that, the number of changed hit
flags, the PSNR of the reference against the refined image, and the most
steps any primary ray of the reference took (which shows how far the budget
of 4000 is from being spent).

@d Render the reference and check its convergence
@{REFERENCE = TracingOptions(max_steps=4000, epsilon=1e-6, omega=1.0,
                           best_candidate=False, shadow_steps=2000)
REFINED = dataclasses.replace(REFERENCE, max_steps=8000, epsilon=5e-7,
                              shadow_steps=4000)
CONVERGED = 0.5 / 255.0


@@dataclasses.dataclass(frozen=True)
class Convergence:
    """How much a reference changes with doubled budgets and halved epsilon."""

    largest_change: float
    pixels_changed: int
    hits_changed: int
    psnr: float
    most_steps: int

    @@property
    def converged(self):
        """True when no pixel changed by more than CONVERGED."""
        return self.pixels_changed == 0@| REFERENCE REFINED CONVERGED Convergence @}

@d Check that a reference has converged
@{def check_convergence(renderer, reference, width, height):
    """The Convergence of `reference` against a frame with REFINED options."""
    refined = renderer.render(width, height, REFINED)
    change = np.abs(refined.colour[..., :3] - reference.colour[..., :3]).max(axis=2)
    return Convergence(largest_change=float(change.max()),
                       pixels_changed=int((change > CONVERGED).sum()),
                       hits_changed=int((refined.hit != reference.hit).sum()),
                       psnr=psnr(refined.colour, reference.colour),
                       most_steps=int(reference.steps.max()))@| check_convergence @}

\speedConvergenceVerdict{} Table~\ref{tab:speed-convergence} has the
figures of the check. A pixel that does change is not one whose ray has
not arrived: its hit point hardly moves. It lies where the shading depends
on the exact hit point more steeply than anywhere else: at a crease, where
an object stands on the ground, or on a feature thinner than the pixel's
footprint, such as a wire. There the tetrahedron of the normal estimate,
whose corners lie about a footprint from the hit point
(Section~\ref{sec:fragment-shader}),
reaches across to the other surface or the other side, and its result
follows every movement of the hit point, however small (where two
materials meet, so does the material, that of the nearer surface). No
budget makes such a pixel settle; a smaller $\varepsilon$ only narrows the
band in which it happens. Such pixels are few, and the PSNR of each
reference against its refined image is far above the errors measured
below, so the references are converged for what they are used for: an
error of the references of that size changes none of the figures of this
chapter in the digits shown.

\begin{table}[ht]
\centering
\input{bench/speed_error_convergence.tex}
\caption{The convergence check of the three references: the reference
against a frame with twice the step budgets and half the hit threshold.}
\label{tab:speed-convergence}
\end{table}

\section{Three scenes}
\label{sec:speed-scenes}

Tracing options matter differently in different scenes, so the sweep runs on
three. The \emph{demo} is the main scene of Chapter~\ref{chap:demo}: nine
primitives on a ground plane, seen from above. The other two are bundled with
QDE for this chapter, as \texttt{qde/projects/many.json} and
\texttt{qde/projects/thin.json}; like the demo they are compared with the
reference renderer by the tests of the rendering chapter, which take every
project in that folder. Their nodes carry no \texttt{position}: they are
read by programs rather than edited, and a node without one sits at the
origin of the graph view. Figure~\ref{fig:speed-scenes} shows the three
references.

\begin{figure}[ht]
\centering
\includegraphics[width=0.32\textwidth]{bench/speed_error_demo.png}\hfill
\includegraphics[width=0.32\textwidth]{bench/speed_error_many.png}\hfill
\includegraphics[width=0.32\textwidth]{bench/speed_error_thin.png}
\caption{The converged references of the three scenes at $320\times180$:
the demo, the board of 64 pieces (\texttt{many.json}) and the scene of thin
features and grazing surfaces (\texttt{thin.json}).}
\label{fig:speed-scenes}
\end{figure}

\subsection{Many primitives: a board of 64 pieces}

The cost of one evaluation of the map grows with the number of primitives,
because the compiled map evaluates every one of them (there are no
bounding volumes, Section~\ref{sec:render-speed}); the cost of a frame is
that times the number of evaluations. The scene \texttt{many.json} makes the
first factor large: a board of $8\times8$ pieces, $0.9$ apart, on a ground
plane, 65 primitives in all. Each piece is a primitive moved to its square
by a translation, which keeps its exact distance exact. Along each diagonal of
the board stands one kind of piece, in the order capped cylinder, sphere,
box, cone, capsule, torus, rounded box and flat disc (a short, wide
cylinder): the piece in row $i$ and column $j$ is of kind $(i + j) \bmod 8$.
Its height is scaled by $s = 0.8 + 0.35 \sin(1.7i + 2.3j)$, which makes
neighbouring heights differ without a visible pattern (the numbers were
computed once, when the file was written). Each row of eight pieces is a
chain of seven unions and has one material, from a palette of four colours
that repeats every four rows; eight more unions join the rows and the ground.
The camera looks down on the board from the front right, so that the
board and the ground around it fill the picture, which fades into the sky
only at the top; two lights,
as in the demo, give each piece two shadows.

@o qde/projects/many.json
@{{
  "version": 1,
  "scenes": [
    {"name": "Main", "parent": null,
     "nodes": [
       @<Add the board's ground, joins, camera and lights@>,
       @<Add the nodes of row 0 of the board@>,
       @<Add the nodes of row 1 of the board@>,
       @<Add the nodes of row 2 of the board@>,
       @<Add the nodes of row 3 of the board@>,
       @<Add the nodes of row 4 of the board@>,
       @<Add the nodes of row 5 of the board@>,
       @<Add the nodes of row 6 of the board@>,
       @<Add the nodes of row 7 of the board@>
     ],
     "connections": [
       @<Connect the board's ground, joins, camera and lights@>,
       @<Connect row 0 of the board@>,
       @<Connect row 1 of the board@>,
       @<Connect row 2 of the board@>,
       @<Connect row 3 of the board@>,
       @<Connect row 4 of the board@>,
       @<Connect row 5 of the board@>,
       @<Connect row 6 of the board@>,
       @<Connect row 7 of the board@>
     ]}
  ]
}
@}

The ground, the joins of the rows, the camera and the lights come first.
\texttt{join\_$i$} adds row $i$ to everything before it.

@d Add the board's ground, joins, camera and lights
@{{"id": "ground", "type": "plane",
 "inputs": {"normal": [0.0, 1.0, 0.0], "offset": 0.0}},
{"id": "ground_look", "type": "material",
 "inputs": {"colour": [0.55, 0.52, 0.48], "specular": 0.05, "shininess": 8.0}},
{"id": "join_0", "type": "union"}, {"id": "join_1", "type": "union"},
{"id": "join_2", "type": "union"}, {"id": "join_3", "type": "union"},
{"id": "join_4", "type": "union"}, {"id": "join_5", "type": "union"},
{"id": "join_6", "type": "union"}, {"id": "join_7", "type": "union"},
{"id": "camera", "type": "camera",
 "inputs": {"position": [5.0, 4.4, 7.0], "target": [0.0, 0.2, 0.2],
            "up": [0.0, 1.0, 0.0], "fov_degrees": 42.0}},
{"id": "sun", "type": "point_light",
 "inputs": {"position": [-4.5, 7.0, 3.0], "colour": [1.0, 0.93, 0.82],
            "intensity": 1.15}},
{"id": "sky_light", "type": "directional_light",
 "inputs": {"direction": [-0.6, -0.7, -0.4], "colour": [0.55, 0.65, 1.0],
            "intensity": 0.4}},
{"id": "out", "type": "output", "inputs": {}}@}

@d Connect the board's ground, joins, camera and lights
@{{"from": "ground", "to": "ground_look", "input": "shape"},
{"from": "ground_look", "to": "join_0", "input": "a"},
{"from": "join_0", "to": "join_1", "input": "a"},
{"from": "join_1", "to": "join_2", "input": "a"},
{"from": "join_2", "to": "join_3", "input": "a"},
{"from": "join_3", "to": "join_4", "input": "a"},
{"from": "join_4", "to": "join_5", "input": "a"},
{"from": "join_5", "to": "join_6", "input": "a"},
{"from": "join_6", "to": "join_7", "input": "a"},
{"from": "r0_look", "to": "join_0", "input": "b"},
{"from": "r1_look", "to": "join_1", "input": "b"},
{"from": "r2_look", "to": "join_2", "input": "b"},
{"from": "r3_look", "to": "join_3", "input": "b"},
{"from": "r4_look", "to": "join_4", "input": "b"},
{"from": "r5_look", "to": "join_5", "input": "b"},
{"from": "r6_look", "to": "join_6", "input": "b"},
{"from": "r7_look", "to": "join_7", "input": "b"},
{"from": "join_7", "to": "out", "input": "shape"},
{"from": "camera", "to": "out", "input": "camera"},
{"from": "sun", "to": "out", "input": "lights"},
{"from": "sky_light", "to": "out", "input": "lights"}@}

Row 0 is the row furthest from the camera. Its pieces are \texttt{r0c0} to
\texttt{r0c7}, each moved by \texttt{r0c$j$\_at} to its square; the unions
\texttt{r0\_u1} to \texttt{r0\_u7} add the pieces one by one, and
\texttt{r0\_look} gives the row its colour. The other rows are built the
same way; their nodes and connections are listed in
Appendix~\ref{sec:board-rows}.

@d Add the nodes of row 0 of the board
@{{"id": "r0c0", "type": "cylinder", "inputs": {"radius": 0.22, "half_height": 0.24}},
{"id": "r0c0_at", "type": "translate", "inputs": {"offset": [-3.15, 0.24, -3.15]}},
{"id": "r0c1", "type": "sphere", "inputs": {"radius": 0.318}},
{"id": "r0c1_at", "type": "translate", "inputs": {"offset": [-2.25, 0.318, -3.15]}},
{"id": "r0c2", "type": "box", "inputs": {"half_size": [0.24, 0.127, 0.24]}},
{"id": "r0c2_at", "type": "translate", "inputs": {"offset": [-1.35, 0.127, -3.15]}},
{"id": "r0c3", "type": "cone", "inputs": {"radius": 0.3, "height": 0.802}},
{"id": "r0c3_at", "type": "translate", "inputs": {"offset": [-0.45, 0.401, -3.15]}},
{"id": "r0c4", "type": "capsule", "inputs": {"half_height": 0.22, "radius": 0.16}},
{"id": "r0c4_at", "type": "translate", "inputs": {"offset": [0.45, 0.38, -3.15]}},
{"id": "r0c5", "type": "torus",
 "inputs": {"major_radius": 0.26, "minor_radius": 0.09}},
{"id": "r0c5_at", "type": "translate", "inputs": {"offset": [1.35, 0.09, -3.15]}},
{"id": "r0c6", "type": "rounded_box",
 "inputs": {"half_size": [0.26, 0.226, 0.26], "radius": 0.06}},
{"id": "r0c6_at", "type": "translate", "inputs": {"offset": [2.25, 0.226, -3.15]}},
{"id": "r0c7", "type": "cylinder", "inputs": {"radius": 0.34, "half_height": 0.05}},
{"id": "r0c7_at", "type": "translate", "inputs": {"offset": [3.15, 0.05, -3.15]}},
{"id": "r0_u1", "type": "union"}, {"id": "r0_u2", "type": "union"},
{"id": "r0_u3", "type": "union"}, {"id": "r0_u4", "type": "union"},
{"id": "r0_u5", "type": "union"}, {"id": "r0_u6", "type": "union"},
{"id": "r0_u7", "type": "union"},
{"id": "r0_look", "type": "material",
 "inputs": {"colour": [0.78, 0.3, 0.16], "specular": 0.45, "shininess": 40.0}}@}

@d Connect row 0 of the board
@{{"from": "r0c0", "to": "r0c0_at", "input": "shape"},
{"from": "r0c1", "to": "r0c1_at", "input": "shape"},
{"from": "r0c2", "to": "r0c2_at", "input": "shape"},
{"from": "r0c3", "to": "r0c3_at", "input": "shape"},
{"from": "r0c4", "to": "r0c4_at", "input": "shape"},
{"from": "r0c5", "to": "r0c5_at", "input": "shape"},
{"from": "r0c6", "to": "r0c6_at", "input": "shape"},
{"from": "r0c7", "to": "r0c7_at", "input": "shape"},
{"from": "r0c0_at", "to": "r0_u1", "input": "a"},
{"from": "r0c1_at", "to": "r0_u1", "input": "b"},
{"from": "r0_u1", "to": "r0_u2", "input": "a"},
{"from": "r0c2_at", "to": "r0_u2", "input": "b"},
{"from": "r0_u2", "to": "r0_u3", "input": "a"},
{"from": "r0c3_at", "to": "r0_u3", "input": "b"},
{"from": "r0_u3", "to": "r0_u4", "input": "a"},
{"from": "r0c4_at", "to": "r0_u4", "input": "b"},
{"from": "r0_u4", "to": "r0_u5", "input": "a"},
{"from": "r0c5_at", "to": "r0_u5", "input": "b"},
{"from": "r0_u5", "to": "r0_u6", "input": "a"},
{"from": "r0c6_at", "to": "r0_u6", "input": "b"},
{"from": "r0_u6", "to": "r0_u7", "input": "a"},
{"from": "r0c7_at", "to": "r0_u7", "input": "b"},
{"from": "r0_u7", "to": "r0_look", "input": "shape"}@}

\subsection{Thin features and grazing surfaces}

The scene \texttt{thin.json} is made of what sphere tracing finds hard. Its
camera stands $0.32$ above the ground and looks almost horizontally, so
the ground reaches the horizon, and the rays near the horizon meet it at
grazing angles, where the distance to the ground is small all along the
ray and every step short (the number of steps grows like $1/\sin\alpha$ for
a ray at an angle $\alpha$ to the plane). At $320\times180$ neighbouring
rays are $\theta = 2\tan 20^\circ/180 \approx 0.004$ apart
(Section~\ref{sec:camera}), so a pixel is about $2$~cm wide at a distance of
$5$: the scene's thin parts are about that wide or less.

Two rails, boxes $3$~cm wide and $60$ long, run from under the camera
towards the horizon, thin in the distance and grazed along their length;
one rail is made two by a mirror.
A fence of seven posts ($2.4$~cm thick, a limited repetition) carries three
wires $8$~mm thick, thinner than a pixel, and casts thin shadows. A sheet
$6$~mm thick is turned so that the camera sees its face at a grazing angle,
about $7^\circ$; a hoop of $12$~mm tube stands facing the camera; a disc
$8$~mm thick, tilted by $6^\circ$, floats just below the eye, so its top is
seen almost edge-on; and a $3\times3$ grid of needles, cones of radius
$2$~cm, stands behind it. A point light from the front left and a low,
warm directional light from the front right give long shadows.

@o qde/projects/thin.json
@{{
  "version": 1,
  "scenes": [
    {"name": "Main", "parent": null,
     "nodes": [
       @<Add the nodes of the thin scene's ground and rails@>,
       @<Add the nodes of the thin scene's fence@>,
       @<Add the nodes of the thin scene's sheet and hoop@>,
       @<Add the nodes of the thin scene's disc and needles@>,
       @<Add the nodes of the thin scene's joins, camera and lights@>
     ],
     "connections": [
       @<Connect the thin scene's ground and rails@>,
       @<Connect the thin scene's fence@>,
       @<Connect the thin scene's sheet and hoop@>,
       @<Connect the thin scene's disc and needles@>,
       @<Connect the thin scene's joins, camera and lights@>
     ]}
  ]
}
@}

The ground is the demo's. A rail is a box $60$ long that reaches from under the camera to $56$ units behind the scene's centre; a mirror across the plane $x = 0$ makes the second rail.

@d Add the nodes of the thin scene's ground and rails
@{{"id": "ground", "type": "plane",
 "inputs": {"normal": [0.0, 1.0, 0.0], "offset": 0.0}},
{"id": "ground_look", "type": "material",
 "inputs": {"colour": [0.55, 0.52, 0.48], "specular": 0.05, "shininess": 8.0}},
{"id": "rail", "type": "box", "inputs": {"half_size": [0.015, 0.02, 30.0]}},
{"id": "rail_at", "type": "translate", "inputs": {"offset": [0.45, 0.02, -26.0]}},
{"id": "rails", "type": "mirror",
 "inputs": {"mirror_x": true, "mirror_y": false, "mirror_z": false}},
{"id": "rails_look", "type": "material",
 "inputs": {"colour": [0.3, 0.3, 0.33], "specular": 0.8, "shininess": 60.0}}@}

@d Connect the thin scene's ground and rails
@{{"from": "ground", "to": "ground_look", "input": "shape"},
{"from": "rail", "to": "rail_at", "input": "shape"},
{"from": "rail_at", "to": "rails", "input": "shape"},
{"from": "rails", "to": "rails_look", "input": "shape"}@}

One post, repeated seven times $0.8$ apart along $x$, and one wire, turned to lie along $x$ and repeated three times $0.22$ apart in height, make the fence.

@d Add the nodes of the thin scene's fence
@{{"id": "post", "type": "cylinder", "inputs": {"radius": 0.012, "half_height": 0.4}},
{"id": "posts", "type": "limited_repetition",
 "inputs": {"spacing": [0.8, 1.0, 1.0], "limit": [3.0, 0.0, 0.0]}},
{"id": "posts_at", "type": "translate", "inputs": {"offset": [0.0, 0.4, -1.5]}},
{"id": "wire", "type": "cylinder", "inputs": {"radius": 0.004, "half_height": 2.6}},
{"id": "wire_turn", "type": "rotate",
 "inputs": {"axis": [0.0, 0.0, 1.0], "angle": 90.0}},
{"id": "wires", "type": "limited_repetition",
 "inputs": {"spacing": [1.0, 0.22, 1.0], "limit": [0.0, 1.0, 0.0]}},
{"id": "wires_at", "type": "translate", "inputs": {"offset": [0.0, 0.5, -1.5]}},
{"id": "fence", "type": "union"},
{"id": "fence_look", "type": "material",
 "inputs": {"colour": [0.8, 0.8, 0.78], "specular": 0.6, "shininess": 50.0}}@}

@d Connect the thin scene's fence
@{{"from": "post", "to": "posts", "input": "shape"},
{"from": "posts", "to": "posts_at", "input": "shape"},
{"from": "wire", "to": "wire_turn", "input": "shape"},
{"from": "wire_turn", "to": "wires", "input": "shape"},
{"from": "wires", "to": "wires_at", "input": "shape"},
{"from": "posts_at", "to": "fence", "input": "a"},
{"from": "wires_at", "to": "fence", "input": "b"},
{"from": "fence", "to": "fence_look", "input": "shape"}@}

The sheet is a box $6$~mm thick, turned by $105^\circ$ about the vertical so that its face is seen at a grazing angle; the hoop is a torus turned to stand upright.

@d Add the nodes of the thin scene's sheet and hoop
@{{"id": "sheet", "type": "box", "inputs": {"half_size": [0.7, 0.45, 0.003]}},
{"id": "sheet_turn", "type": "rotate",
 "inputs": {"axis": [0.0, 1.0, 0.0], "angle": 105.0}},
{"id": "sheet_at", "type": "translate", "inputs": {"offset": [-1.3, 0.45, 0.3]}},
{"id": "sheet_look", "type": "material",
 "inputs": {"colour": [0.85, 0.85, 0.82], "specular": 0.3, "shininess": 20.0}},
{"id": "hoop", "type": "torus",
 "inputs": {"major_radius": 0.42, "minor_radius": 0.006}},
{"id": "hoop_turn", "type": "rotate",
 "inputs": {"axis": [1.0, 0.0, 0.0], "angle": 90.0}},
{"id": "hoop_at", "type": "translate", "inputs": {"offset": [1.15, 0.43, 0.4]}},
{"id": "hoop_look", "type": "material",
 "inputs": {"colour": [0.9, 0.68, 0.2], "specular": 0.7, "shininess": 80.0}}@}

@d Connect the thin scene's sheet and hoop
@{{"from": "sheet", "to": "sheet_turn", "input": "shape"},
{"from": "sheet_turn", "to": "sheet_at", "input": "shape"},
{"from": "sheet_at", "to": "sheet_look", "input": "shape"},
{"from": "hoop", "to": "hoop_turn", "input": "shape"},
{"from": "hoop_turn", "to": "hoop_at", "input": "shape"},
{"from": "hoop_at", "to": "hoop_look", "input": "shape"}@}

The disc is a cylinder $8$~mm thick, tilted by $6^\circ$ about $x$; the needles are one cone, repeated in a $3\times3$ grid $12$~cm apart.

@d Add the nodes of the thin scene's disc and needles
@{{"id": "disc", "type": "cylinder", "inputs": {"radius": 0.55, "half_height": 0.004}},
{"id": "disc_turn", "type": "rotate",
 "inputs": {"axis": [1.0, 0.0, 0.0], "angle": 6.0}},
{"id": "disc_at", "type": "translate", "inputs": {"offset": [0.0, 0.22, 0.9]}},
{"id": "disc_look", "type": "material",
 "inputs": {"colour": [0.16, 0.42, 0.78], "specular": 0.6, "shininess": 60.0}},
{"id": "needle", "type": "cone", "inputs": {"radius": 0.02, "height": 0.9}},
{"id": "needles", "type": "limited_repetition",
 "inputs": {"spacing": [0.12, 1.0, 0.12], "limit": [1.0, 0.0, 1.0]}},
{"id": "needles_at", "type": "translate", "inputs": {"offset": [-0.35, 0.45, -0.4]}},
{"id": "needles_look", "type": "material",
 "inputs": {"colour": [0.78, 0.3, 0.16], "specular": 0.45, "shininess": 40.0}}@}

@d Connect the thin scene's disc and needles
@{{"from": "disc", "to": "disc_turn", "input": "shape"},
{"from": "disc_turn", "to": "disc_at", "input": "shape"},
{"from": "disc_at", "to": "disc_look", "input": "shape"},
{"from": "needle", "to": "needles", "input": "shape"},
{"from": "needles", "to": "needles_at", "input": "shape"},
{"from": "needles_at", "to": "needles_look", "input": "shape"}@}

Six unions join the parts; the camera stands between the rails.

@d Add the nodes of the thin scene's joins, camera and lights
@{{"id": "join_1", "type": "union"}, {"id": "join_2", "type": "union"},
{"id": "join_3", "type": "union"}, {"id": "join_4", "type": "union"},
{"id": "join_5", "type": "union"}, {"id": "join_6", "type": "union"},
{"id": "camera", "type": "camera",
 "inputs": {"position": [0.25, 0.32, 4.2], "target": [0.0, 0.28, 0.0],
            "up": [0.0, 1.0, 0.0], "fov_degrees": 40.0}},
{"id": "sun", "type": "point_light",
 "inputs": {"position": [-3.0, 3.2, 3.5], "colour": [1.0, 0.93, 0.82],
            "intensity": 1.1}},
{"id": "low_sun", "type": "directional_light",
 "inputs": {"direction": [-0.55, -0.3, -0.78], "colour": [1.0, 0.8, 0.6],
            "intensity": 0.5}},
{"id": "out", "type": "output", "inputs": {}}@}

@d Connect the thin scene's joins, camera and lights
@{{"from": "ground_look", "to": "join_1", "input": "a"},
{"from": "rails_look", "to": "join_1", "input": "b"},
{"from": "join_1", "to": "join_2", "input": "a"},
{"from": "fence_look", "to": "join_2", "input": "b"},
{"from": "join_2", "to": "join_3", "input": "a"},
{"from": "sheet_look", "to": "join_3", "input": "b"},
{"from": "join_3", "to": "join_4", "input": "a"},
{"from": "hoop_look", "to": "join_4", "input": "b"},
{"from": "join_4", "to": "join_5", "input": "a"},
{"from": "disc_look", "to": "join_5", "input": "b"},
{"from": "join_5", "to": "join_6", "input": "a"},
{"from": "needles_look", "to": "join_6", "input": "b"},
{"from": "join_6", "to": "out", "input": "shape"},
{"from": "camera", "to": "out", "input": "camera"},
{"from": "sun", "to": "out", "input": "lights"},
{"from": "low_sun", "to": "out", "input": "lights"}@}

\section{The sweep}
\label{sec:speed-sweep}

The grid has four step budgets, three hit thresholds, three relaxation
factors and the best-candidate rule off and on: $4\cdot3\cdot3\cdot2 = 72$
configurations per scene, all at the reference's shadow budget of 2000
steps, so that the shadows are as good as the reference's and the error is
that of the primary rays alone. Then, at the renderer's defaults for the
primary rays, five shadow budgets are measured on their own. The maximal
distance stays at the default, $100$. Last, at the defaults' budget,
threshold and candidate rule, and again at the reference's shadow budget,
the two rules of relaxation of Section~\ref{sec:sphere-tracing}, adaptive
and fixed, are measured at the grid's two factors above 1, beside plain
tracing: five rows per scene that stay out of the table of the grid,
whose columns name no rule.

@d List the scenes and the grid of the sweep
@{SCENES = ("demo", "many", "thin")
PROJECTS = Path(qde.__file__).parent / "projects"
WIDTH, HEIGHT = 320, 180
GRID = {"max_steps": (32, 64, 128, 256),
        "epsilon": (1e-2, 1e-3, 1e-4),
        "omega": (1.0, 1.2, 1.6),
        "best_candidate": (False, True)}
SHADOW_STEPS = (8, 16, 32, 64, 128)
RULES_COMPARED = tuple(
    [TracingOptions(omega=1.0, best_candidate=False, shadow_steps=REFERENCE.shadow_steps)]
    + [TracingOptions(omega=omega, relaxation=rule, shadow_steps=REFERENCE.shadow_steps)
       for rule in ("fixed", "adaptive") for omega in GRID["omega"][1:]])


def grid_configurations(grid=GRID, shadow_steps=REFERENCE.shadow_steps):
    """TracingOptions for every combination of the grid's values at one shadow
    budget."""
    return [TracingOptions(shadow_steps=shadow_steps, **dict(zip(grid, values)))
            for values in itertools.product(*grid.values())]@| GRID SHADOW_STEPS RULES_COMPARED grid_configurations @}

Each configuration of a scene becomes one row of the table: the scene, the
options, the costs, the errors, the frame rate, and whether the options are
the renderer's defaults (\texttt{TracingOptions()}, all fields equal).

@d Write one row of the table
@{COLUMNS = ("scene", "max_steps", "eps", "omega", "candidate", "shadow_steps",
           "mean_steps", "p99_steps", "mean_shadow_steps", "rmse", "psnr",
           "pct_off_2", "pct_off_16", "pct_mask", "fps_median", "is_default")


@@dataclasses.dataclass(frozen=True)
class Row:
    """One configuration of the sweep on one scene: options, costs and errors."""

    scene: str
    tracing: TracingOptions
    mean_steps: float
    p99_steps: float
    mean_shadow_steps: float
    rmse: float
    psnr: float
    pct_off_2: float
    pct_off_16: float
    pct_mask: float
    fps_median: float

    @@property
    def is_default(self):
        """True for the row drawn with the renderer's default tracing options."""
        return self.tracing == TracingOptions()

    @@property
    def in_grid(self):
        """True for a row of the grid, at the reference's shadow budget."""
        return self.tracing.shadow_steps == REFERENCE.shadow_steps@| Row @}

A row is measured from one frame, whose raw data give the step counts and
whose colours and hit flags are compared with the reference, and from the
render benchmark's timing of the same configuration, which gives the frame
rate.

@d Measure one configuration on one scene
@{def measure_configuration(renderer, scene, reference, tracing, width, height):
    """The Row of one configuration, against the reference frame of its scene."""
    frame = renderer.render(width, height, tracing)
    fps_median = measure(renderer, width, height, tracing, ShadingOptions())[0]
    return Row(scene, tracing,
               mean_steps=float(frame.steps.mean()),
               p99_steps=float(np.percentile(frame.steps, 99)),
               mean_shadow_steps=float(frame.shadow_steps.mean()),
               rmse=rmse(frame.colour, reference.colour),
               psnr=psnr(frame.colour, reference.colour),
               pct_off_2=pct_off(frame.colour, reference.colour, 2),
               pct_off_16=pct_off(frame.colour, reference.colour, 16),
               pct_mask=pct_mask(frame.hit, reference.hit),
               fps_median=fps_median)@| measure_configuration @}

A scene's sweep loads its project, compiles the root scene, renders and
checks the reference, measures every configuration of the grid, then
the shadow budgets at the default primary options, and last the rules of
relaxation that Section~\ref{sec:speed-findings} compares, which are kept
apart from the table of the grid. It keeps the reference and the frame of
the defaults for the pictures of this chapter.

@d Sweep the configurations over one scene
@{@@dataclasses.dataclass(frozen=True)
class SceneSweep:
    """The measurements of one scene: its rows, its reference and its check."""

    scene: str
    rows: tuple
    reference: Frame
    default_frame: Frame
    convergence: Convergence
    compared: tuple = ()


def sweep_scene(scene, width, height, configurations, shadow_budgets, compared=()):
    """Measure `configurations`, then the defaults at each of `shadow_budgets`, then
    the relaxation rules `compared`."""
    compiled = compile_scene(load_project(PROJECTS / f"{scene}.json").scenes.root)
    renderer = Renderer(constant_parameters=True)
    renderer.set_scene(compiled)
    reference = renderer.render(width, height, REFERENCE)
    convergence = check_convergence(renderer, reference, width, height)
    shadowed = [dataclasses.replace(TracingOptions(), shadow_steps=budget)
                for budget in shadow_budgets]
    rows = [measure_configuration(renderer, scene, reference, tracing, width, height)
            for tracing in list(configurations) + shadowed + list(compared)]
    default_frame = renderer.render(width, height, TracingOptions())
    renderer.delete()
    count = len(rows) - len(compared)
    return SceneSweep(scene, tuple(rows[:count]), reference, default_frame, convergence,
                      tuple(rows[count:]))@| SceneSweep sweep_scene @}

The table is written as the render benchmark writes its own: under a
temporary name first, then renamed, so that an interrupted run leaves no
half table behind for \texttt{make pdf} to take for a finished one. The
thresholds and factors are written as Python writes them (\texttt{0.001}),
the switch as 0 or 1.

@d Write the rows of the sweep
@{def write_rows(rows, path):
    """Write `rows` to the CSV file `path` (atomically), with the header COLUMNS."""
    path.parent.mkdir(parents=True, exist_ok=True)
    table = [COLUMNS]
    for row in rows:
        tracing = row.tracing
        table.append((row.scene, tracing.max_steps, repr(tracing.epsilon),
                      repr(tracing.omega), int(tracing.best_candidate),
                      tracing.shadow_steps, f"{row.mean_steps:.3f}",
                      f"{row.p99_steps:.1f}", f"{row.mean_shadow_steps:.3f}",
                      f"{row.rmse:.6f}", f"{row.psnr:.3f}",
                      f"{row.pct_off_2:.4f}", f"{row.pct_off_16:.4f}",
                      f"{row.pct_mask:.4f}",
                      f"{row.fps_median:.2f}", int(row.is_default)))
    write_csv(path, table)@}

\section{The Pareto front}
\label{sec:speed-front}

A configuration is worth considering only if no other one is both cheaper
and better. With cost $n$ (mean primary steps) and quality $P$ (PSNR),
configuration $a$ \emph{dominates} $b$ when $n_a \le n_b$ and $P_a \ge P_b$,
and one of the two strictly. The configurations that no other one dominates
form the \emph{Pareto front}: along it, each gain in quality costs steps.
Sorted by cost (and, at equal cost, best first), a configuration is on the
front exactly when it is better than every one before it, or equal to the
one before it, which one pass finds.

@d Find the Pareto front of a set of points
@{def pareto_front(points):
    """The indices of the (cost, quality) points that no other point dominates,
    cheapest first."""
    order = sorted(range(len(points)), key=lambda i: (points[i][0], -points[i][1]))
    front, best = [], -math.inf
    for index in order:
        if points[index][1] > best or (front and points[index] == points[front[-1]]):
            front.append(index)
            best = max(best, points[index][1])
    return front


def front_rows(rows):
    """The rows on the Pareto front of mean primary steps against PSNR."""
    points = [(row.mean_steps, row.psnr) for row in rows]
    return [rows[i] for i in pareto_front(points)]@| pareto_front front_rows @}

Figures~\ref{fig:speed-demo} to~\ref{fig:speed-thin} plot, for each scene,
the PSNR of every configuration of the grid against its mean primary steps,
with the front as a staircase, the target of $40$~dB as a dashed line and
the renderer's defaults as a star; a second panel shows the PSNR at each
shadow budget, labelled with the mean shadow steps it costs. The plots are
drawn with matplotlib~\cite{hunter2007}.
Colour gives $\varepsilon$, the marker's shape $\omega$, and a filled marker
means that the best-candidate rule is on.

Every plot of the thesis is set in the type of the text around it:
Computer Modern, of which the document's Latin Modern is the digital
descendant, ships with matplotlib, and its sizes of 7 to 10 points match
the document's small print.  The one module that all plots import chooses
it, and matplotlib's Agg back end, which draws into files and needs no
window system, before \texttt{pyplot} is imported.

@o qde/bench/plots.py
@{# Tangled from chapters/speed-and-error.w: edit the chapter, not this file.
"""matplotlib for the thesis's plots: files without a window, in the document's type."""

import io
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
matplotlib.rcParams.update({
    "font.family": "serif", "font.serif": ["cmr10"], "mathtext.fontset": "cm",
    "axes.formatter.use_mathtext": True, "axes.unicode_minus": False,
    "font.size": 8})
import matplotlib.pyplot as plt  # noqa: E402  (after the choice of back end)

from qde.storage.files import write_file  # noqa: E402

@<Find where a figure goes and write it there whole@>@}


Every module that draws a figure of this document takes the file to write
as its one argument, with a default under \texttt{build/figures}, and
writes the figure the way QDE writes every file: whole or not at all
(section~\ref{sec:atomic-writes}), so that an interrupted \texttt{make pdf}
leaves no half-drawn figure that looks up to date.

@d Find where a figure goes and write it there whole
@{FIGURES = Path(__file__).resolve().parent.parent.parent / "figures"


def figure_path(arguments, name):
    """The file a figure module draws: its first argument, else build/figures/name."""
    arguments = sys.argv[1:] if arguments is None else arguments
    return Path(arguments[0]) if arguments else FIGURES / name


def save_figure(figure, path, **layout):
    """Lay figure out tightly, write it to path atomically, in the format of path's
    suffix, and close it."""
    figure.tight_layout(**layout)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    drawn = io.BytesIO()
    figure.savefig(drawn, format=path.suffix[1:])
    write_file(path, drawn.getvalue())
    plt.close(figure)@| FIGURES figure_path save_figure @}

@d Plot error against steps with the front
@{def plot_scene(sweep, path):
    """Write the two panels of one scene's plot to `path` (PDF, or PNG to look at)."""
    grid = [row for row in sweep.rows if row.in_grid]
    shadows = [row for row in sweep.rows if not row.in_grid]
    figure, (left, right) = plt.subplots(1, 2, figsize=(6.4, 3.4), sharey=True,
                                         gridspec_kw={"width_ratios": (2.2, 1.0)})
    handles = _draw_grid(left, grid)
    figure.legend(handles=handles, fontsize=7, ncol=5, loc="lower center")
    _draw_shadow_budgets(right, shadows)
    defaults = (TracingOptions(), _at_reference_shadows(TracingOptions()))
    panels = ((left, grid, lambda row: row.mean_steps),
              (right, shadows, lambda row: row.tracing.shadow_steps))
    for axes, rows, cost in panels:
        marked = [row for row in rows if row.tracing in defaults]
        axes.scatter([cost(row) for row in marked], [row.psnr for row in marked],
                     marker="*", s=150, color="black", zorder=3)
        axes.axhline(TARGETS["psnr"], color="0.5", linestyle="--", linewidth=0.8)
    left.set_ylabel("PSNR against the reference (dB)")
    figure.suptitle(f"scene {sweep.scene}", fontsize=10)
    save_figure(figure, path, rect=(0.0, 0.12, 1.0, 1.0))


def _at_reference_shadows(tracing):
    return dataclasses.replace(tracing, shadow_steps=REFERENCE.shadow_steps)@| plot_scene @}

@d Draw the grid of one scene with its front
@{def _draw_grid(axes, grid):
    colours = dict(zip(GRID["epsilon"], ("tab:red", "tab:orange", "tab:blue")))
    shapes = dict(zip(GRID["omega"], ("o", "s", "^")))
    for row in grid:
        colour = colours[row.tracing.epsilon]
        axes.scatter(row.mean_steps, row.psnr, s=22, marker=shapes[row.tracing.omega],
                     edgecolors=colour, linewidths=0.8,
                     facecolors=colour if row.tracing.best_candidate else "none")
    front = front_rows(grid)
    axes.step([row.mean_steps for row in front], [row.psnr for row in front],
              where="post", color="0.3", linewidth=0.8)
    handles = [_key(marker="o", color=colour, label=rf"$\varepsilon$ = {eps:g}")
               for eps, colour in colours.items()]
    handles += [_key(marker=shape, fillstyle="none", label=rf"$\omega$ = {omega:g}")
                for omega, shape in shapes.items()]
    handles += [_key(marker="o", label="candidates on"),
                _key(marker="o", fillstyle="none", label="candidates off"),
                _key(linestyle="-", linewidth=0.8, label="Pareto front"),
                _key(marker="*", markersize=9, color="black", label="defaults")]
    axes.set_xlabel("mean primary steps per pixel")
    return handles


def _key(**style):
    return Line2D([], [], **{"linestyle": "", "color": "0.3", **style})@}

@d Draw the shadow budgets of one scene
@{def _draw_shadow_budgets(axes, shadows):
    budgets = [row.tracing.shadow_steps for row in shadows]
    axes.plot(budgets, [row.psnr for row in shadows],
              marker="o", markersize=4, linewidth=0.8, color="tab:blue")
    for budget, row in zip(budgets, shadows):
        axes.annotate(f"{row.mean_shadow_steps:.1f}", (budget, row.psnr), fontsize=6,
                      textcoords="offset points", xytext=(0, -15), ha="center")
    axes.set_xscale("log", base=2)
    axes.margins(x=0.15)
    axes.set_xticks(SHADOW_STEPS, [str(budget) for budget in SHADOW_STEPS])
    axes.set_xlabel("shadow step budget")@}

Besides the plots, the benchmark keeps two pictures of each scene: its
reference (Figure~\ref{fig:speed-scenes}), and where the defaults differ
from it, the largest channel error of each pixel, sixteen times amplified,
white for an error of $16/255$ or more (Figure~\ref{fig:speed-errors}).

@d Write the pictures of one scene
@{def write_pictures(sweep, folder):
    """The reference as a PNG, and the error of the defaults, amplified 16 times."""
    sweep.reference.save_png(folder / f"speed_error_{sweep.scene}.png")
    colour, reference = sweep.default_frame.colour, sweep.reference.colour
    error = np.abs(colour[..., :3] - reference[..., :3]).max(axis=2)
    grey = np.clip(np.rint(16.0 * 255.0 * error), 0, 255).astype(np.uint8)
    path = folder / f"speed_error_{sweep.scene}_error.png"
    Image.fromarray(grey, "L").save(path)@| write_pictures @}

\section{Choosing the defaults}
\label{sec:speed-choice}

The renderer has one set of defaults for all scenes, so the choice has to
weigh the scenes against each other. The rule is this. On each scene $s$,
let $P^*_s$ be the best PSNR of any configuration of the grid. A
configuration $c$ falls short of the best by
$\Delta(c) = \max_s \bigl(P^*_s - P_s(c)\bigr)$. The configurations that
fall short by at most $0.5$~dB on every scene (or, if there were none, by as
little as any) are good enough; among them the rule takes the one of least
cost, measured as the geometric mean of the scenes' mean primary steps,
\[
  c^* = \operatorname*{arg\,min}_{c \,:\, \Delta(c) \le \max(0.5,\ \min_{c'}\Delta(c'))}
        \Bigl(\prod_{s} n_s(c)\Bigr)^{1/3}.
\]
The geometric mean makes each scene count by its relative cost: $10\,\%$
fewer steps on the cheap board weigh as much as $10\,\%$ on the expensive
thin scene. The tolerance of $0.5$~dB is the one the targets allow
relaxation to lose. The same rule, with the mean shadow steps as cost,
then picks the shadow budget among the five measured at the chosen primary
options.

@d Choose the defaults by a rule
@{TOLERANCE_DB = 0.5


def choose(rows, cost):
    """The options of `rows` of least geometric-mean `cost` over the scenes among
    those within TOLERANCE_DB of each scene's best PSNR (or as close as any)."""
    by_options = collections.defaultdict(dict)
    for row in rows:
        by_options[row.tracing][row.scene] = row
    scenes = sorted({row.scene for row in rows})
    best = {scene: max(row.psnr for row in rows if row.scene == scene)
            for scene in scenes}
    shortfall = {options: max(best[scene] - per_scene[scene].psnr for scene in scenes)
                 for options, per_scene in by_options.items()}
    allowed = max(TOLERANCE_DB, min(shortfall.values()))

    def mean_cost(options):
        costs = [getattr(by_options[options][scene], cost) for scene in scenes]
        return math.prod(costs) ** (1.0 / len(costs))
    return min((options for options in by_options if shortfall[options] <= allowed),
               key=mean_cost)


def choose_defaults(rows):
    """The tracing options the rule chooses: primary options from the grid, the shadow
    budget from the shadow sweep."""
    grid = [row for row in rows if row.in_grid]
    shadows = [row for row in rows if not row.in_grid]
    budget = choose(shadows, "mean_shadow_steps").shadow_steps
    return dataclasses.replace(choose(grid, "mean_steps"), shadow_steps=budget)@| TOLERANCE_DB choose_defaults @}

The rule chooses \speedChosen. \speedDefaultsAgreement{}
Table~\ref{tab:speed-defaults} gives what the defaults measure on each
scene. \speedVerdict

\begin{table}[ht]
\centering
\input{bench/speed_error_defaults.tex}
\caption{The renderer's defaults (\speedDefaults) on the three scenes at
$320\times180$, against the converged references. The last three lines
compare, at the reference's shadow budget, the defaults' relaxation and
candidate rule with plain tracing ($\omega = 1$, no candidate) at the same
step budget and threshold; a negative loss is a gain.}
\label{tab:speed-defaults}
\end{table}

The targets are checked for each scene: the defaults' PSNR and hit-mask
mismatch, and the saving of relaxation and the candidate rule against plain
tracing at the default step budget and threshold, measured at the
reference's shadow budget so that both frames have the same shadows.

@d Compare the defaults with plain tracing and the targets
@{TARGETS = {"psnr": 40.0, "pct_mask": 0.5, "saving": 15.0, "psnr_loss": 0.5}


@@dataclasses.dataclass(frozen=True)
class Assessment:
    """One scene's defaults, and at the reference's shadow budget, the default primary
    options (relaxed) and plain tracing with the same step budget and threshold."""

    default: Row
    relaxed: Row
    plain: Row

    @@property
    def saving(self):
        """Percent fewer mean primary steps when relaxed, with candidates."""
        return 100.0 * (1.0 - self.relaxed.mean_steps / self.plain.mean_steps)

    @@property
    def psnr_loss(self):
        """How much lower (dB) the relaxed PSNR is than the plain one."""
        return self.plain.psnr - self.relaxed.psnr

    def meets(self):
        """{'psnr', 'mask', 'saving'} -> whether this scene meets that target."""
        return {"psnr": self.default.psnr >= TARGETS["psnr"],
                "mask": self.default.pct_mask <= TARGETS["pct_mask"],
                "saving": (self.saving >= TARGETS["saving"] and
                           self.psnr_loss <= TARGETS["psnr_loss"])}@| Assessment @}

@d Find the rows that assess one scene
@{def assess(sweep):
    """The Assessment of one scene's sweep; the sweep must hold the three rows."""
    found = {row.tracing: row for row in sweep.rows}
    relaxed = _at_reference_shadows(TracingOptions())
    plain = dataclasses.replace(relaxed, omega=1.0, best_candidate=False)
    missing = [options for options in (TracingOptions(), relaxed, plain)
               if options not in found]
    if missing:
        raise ValueError(f"{sweep.scene}: the sweep has no row for {missing[0]}")
    return Assessment(found[TracingOptions()], found[relaxed], found[plain])@| assess @}

\section{What the measurements say}
\label{sec:speed-findings}

\begin{figure}[p]
\centering
\includegraphics[width=\textwidth]{bench/speed_error_demo.pdf}
\caption{Speed against error on the demo: each point is one configuration
of the grid, at the reference's shadow budget; the staircase is the
Pareto front, the star the defaults. Right: the shadow budgets at the
default primary options, each labelled with its mean shadow steps per pixel.}
\label{fig:speed-demo}
\bigskip
\includegraphics[width=\textwidth]{bench/speed_error_many.pdf}
\caption{Speed against error on the board of 64 pieces.}
\label{fig:speed-many}
\end{figure}

\begin{figure}[p]
\centering
\includegraphics[width=\textwidth]{bench/speed_error_thin.pdf}
\caption{Speed against error on the scene of thin features and grazing
surfaces.}
\label{fig:speed-thin}
\bigskip
\includegraphics[width=0.32\textwidth]{bench/speed_error_demo_error.png}\hfill
\includegraphics[width=0.32\textwidth]{bench/speed_error_many_error.png}\hfill
\includegraphics[width=0.32\textwidth]{bench/speed_error_thin_error.png}
\caption{Where the defaults differ from the references: the largest channel
error of each pixel, sixteen times amplified (white: $16/255$ or more), for
the demo, the board and the thin scene.}
\label{fig:speed-errors}
\end{figure}

\paragraph{The hit threshold sets the quality.}
On every scene the threshold $\varepsilon$ decides how good the picture can
get, whatever the budget: the best PSNR of the grid is, for
$\varepsilon = 10^{-2}$, $10^{-3}$ and $10^{-4}$, \speedBestPsnrAtTwoDemo,
\speedBestPsnrAtThreeDemo{} and \speedBestPsnrAtFourDemo~dB on the demo,
\speedBestPsnrAtTwoMany, \speedBestPsnrAtThreeMany{} and
\speedBestPsnrAtFourMany~dB on the board, and \speedBestPsnrAtTwoThin,
\speedBestPsnrAtThreeThin{} and \speedBestPsnrAtFourThin~dB on the thin
scene. Only $\varepsilon = 10^{-4}$ can reach $40$~dB. The reason is that
the tracer stops up to $\delta = \varepsilon t$ in front of the surface and
shades the point where it stopped. Most of the shading hardly notices,
but ambient occlusion does (equation~\eqref{eq:occlusion}): in a crease it
compares the distances $f(p + i\Delta n)$ with $i\Delta$, and a point
$\delta$ off the surface reads every one of them larger by about $\delta$,
which changes the occlusion by about $\kappa\delta/\Delta$. With the default
spacing $\Delta = 0.06$ and a hit $8$ units away, $\varepsilon = 10^{-3}$
makes that $13\,\%$ of the ambient term in every crease, $10^{-4}$ only
$1.3\,\%$. The normal's tetrahedron, whose corners reach across edges and
creases, moves with the hit point in the same way. A threshold of
$10^{-4}$ is still far above the precision of single floats
($6\cdot10^{-8}$ relative), so it costs steps, not correctness.

\paragraph{The step budget matters where rays run out.}
A smaller threshold takes more steps, and a budget that is too small then
cuts rays off before they arrive. On the demo at $\varepsilon = 10^{-4}$
and $\omega = 1.6$, 64 steps give
\speedAt{demo}{64}{0.0001}{1.6}{0}{2000}{psnr}~dB without the
best-candidate rule and \speedAt{demo}{64}{0.0001}{1.6}{1}{2000}{psnr}~dB
with it; 128 steps give \speedAt{demo}{128}{0.0001}{1.6}{1}{2000}{psnr}~dB
and 256 steps \speedAt{demo}{256}{0.0001}{1.6}{1}{2000}{psnr}~dB, for
\speedAt{demo}{128}{0.0001}{1.6}{1}{2000}{steps} and
\speedAt{demo}{256}{0.0001}{1.6}{1}{2000}{steps} mean steps. A larger
budget is cheap because only the rays that need it use it: on the board
the mean steps at 128 and at 256 are the same,
\speedAt{many}{128}{0.0001}{1.6}{1}{2000}{steps} and
\speedAt{many}{256}{0.0001}{1.6}{1}{2000}{steps}. On the thin scene the
rays that look along the ground towards the horizon use all of any budget
(the 99th percentile is the budget,
\speedAt{thin}{128}{0.0001}{1.6}{1}{2000}{p99} steps at 128 and
\speedAt{thin}{256}{0.0001}{1.6}{1}{2000}{p99} at 256): a ray that meets
the ground at an angle $\alpha$ approaches its hit point by the factor
$1 - \omega_i\sin\alpha$ per step and does not arrive within any budget of
the grid when $\alpha$ is small. The PSNR climbs from
\speedAt{thin}{64}{0.0001}{1.6}{1}{2000}{psnr} at 64 steps to
\speedAt{thin}{128}{0.0001}{1.6}{1}{2000}{psnr}~dB at 128, and then
hardly at all (\speedAt{thin}{256}{0.0001}{1.6}{1}{2000}{psnr}~dB at
256): the candidate rule places those rays where they were heading, and
more steps only bring them there by walking.

\paragraph{Relaxation saves steps, and the largest factor saves most.}
At the default budget and threshold, relaxation with $\omega = 1.6$ and
candidates needs \speedSavingDemo, \speedSavingMany{} and
\speedSavingThin~\% fewer steps than plain tracing on the three scenes.
A cap of $1.2$ saves less on every scene: the demo takes
\speedAt{demo}{128}{0.0001}{1.2}{1}{2000}{steps} mean steps with it
against \speedAt{demo}{128}{0.0001}{1.6}{1}{2000}{steps}, the board
\speedAt{many}{128}{0.0001}{1.2}{1}{2000}{steps} against
\speedAt{many}{128}{0.0001}{1.6}{1}{2000}{steps}, the thin scene
\speedAt{thin}{128}{0.0001}{1.2}{1}{2000}{steps} against
\speedAt{thin}{128}{0.0001}{1.6}{1}{2000}{steps}. With a fixed factor, as
in Keinert et al.'s rule (Section~\ref{sec:sphere-tracing}), this need
not be so: a longer fixed step fails more easily where the ray heads
into a surface, and each failure costs an evaluation that is thrown
away. Table~\ref{tab:speed-relaxation} measures both rules beside plain
tracing: at $\omega = 1.6$ the adaptive rule takes \speedRuleSavingDemo,
\speedRuleSavingMany{} and \speedRuleSavingThin~\% fewer mean steps than
the fixed one on the three scenes. The factor of
equation~\eqref{eq:adaptive-relaxation} is small where the distance falls
steeply, where a long step would risk failing, and it is large where the
ray runs parallel to a surface, which is where the steps are many; there
a larger cap lets it take the longer steps. Nor does relaxation cost accuracy, since a ray that
walks faster gets further before its budget runs out: on the demo, at the
defaults' budget and threshold, $\omega = 1.6$ reaches
\speedAt{demo}{128}{0.0001}{1.6}{1}{2000}{psnr}~dB and $\omega = 1$
\speedAt{demo}{128}{0.0001}{1.0}{1}{2000}{psnr}~dB.
\speedRelaxationVerdict{} \speedFrontVerdict

\begin{table}[ht]
\centering
\input{bench/speed_error_relaxation.tex}
\caption{The two rules of relaxation of Section~\ref{sec:sphere-tracing}
against plain tracing, at the defaults' step budget, threshold and
candidate rule and at the reference's shadow budget: Keinert et al.'s
fixed factor, plain after the first failure, and QDE's adaptive factor of
equation~\eqref{eq:adaptive-relaxation}, each at the grid's two factors
above 1.}
\label{tab:speed-relaxation}
\end{table}

\paragraph{The best-candidate rule costs nothing.}
It changes no step, only what a ray that ran out of its budget reports:
a hit where its last two samples point, if its last sample lies within
the pixel's cone and the distance was falling, instead of a miss
(Section~\ref{sec:sphere-tracing}). Where budgets are ample it changes
little; where they are not it is worth many decibels, and it is what
turns the thin scene's ground near the horizon from sky into ground:
with the defaults' budget and threshold, plain tracing reaches
\speedAt{thin}{128}{0.0001}{1.0}{0}{2000}{psnr}~dB there, relaxation alone
\speedAt{thin}{128}{0.0001}{1.6}{0}{2000}{psnr}~dB, and relaxation with
candidates \speedAt{thin}{128}{0.0001}{1.6}{1}{2000}{psnr}~dB.

\paragraph{Shadows need few steps.}
A shadow ray steps by at least the pixel's footprint and stops as soon as
it is in full shadow, so most shadow rays end long before the reference's
budget of 2000 steps.
At the default primary options, 8 steps per shadow ray give
\speedAt{demo}{128}{0.0001}{1.6}{1}{8}{psnr}~dB on the demo, 16 steps
\speedAt{demo}{128}{0.0001}{1.6}{1}{16}{psnr}~dB and 128 steps
\speedAt{demo}{128}{0.0001}{1.6}{1}{128}{psnr}~dB; on the thin scene,
with its long shadows of thin wires, 16 steps cost
\speedAt{thin}{128}{0.0001}{1.6}{1}{16}{shadowsteps} shadow steps per pixel
against \speedAt{thin}{128}{0.0001}{1.6}{1}{32}{shadowsteps} for 32, for
\speedAt{thin}{128}{0.0001}{1.6}{1}{16}{psnr} against
\speedAt{thin}{128}{0.0001}{1.6}{1}{32}{psnr}~dB.

\paragraph{Where the thin scene failed.}
Earlier runs of this benchmark found the thin scene below the target of
$40$~dB, and below the saving of $15\,\%$, and each time the flaw was
mended in the renderer rather than hidden by a change of the scene. Its
rays ended at the escape distance of $100$, where the fog still let
$e^{-0.015\cdot100} \approx 22\,\%$ of the ground through, so the end of
the ground was a visible edge between ground and sky; the fog now fades
the scene completely into the sky at the escape distance
(equation~\eqref{eq:fog}). A ray that ran out of steps reported its best
candidate in the sense of Keinert et al., which on this scene was often a
rail, a post or a wire that the ray had passed by before it spent its
budget creeping over the ground; then it reported its last sample, which
showed the ground near the horizon too near, under too little fog; now it
reports where its last samples point (equation~\eqref{eq:candidate}). And
the fixed relaxation factor ended at the first failed step, so that a ray
along the ground that failed a step near a rail or a post crept the rest
of its way plainly; the adaptive factor of
equation~\eqref{eq:adaptive-relaxation} goes on after a failure and, over
the ground, takes the full $\omega$ (Table~\ref{tab:speed-relaxation}
shows the two rules on this scene).

What remains is what the options trade. With the defaults
\speedExhaustedThin~\% of the pixels still use their whole budget, most
of them looking along the ground towards the horizon, but they carry only
\speedExhaustedErrorThin~\% of the squared error, and
\speedExhaustedMaskThin~\% of the pixels whose hit flag differs from the
reference's (\speedMaskThin~\% of all): where the plane ends at
$t_{\max}$, the candidate's point is a hit on one side and sky on the
other, and the ray that falls on the other side than the reference's
costs little colour, because the fog has covered the ground there. The
rest of the error lies on the wires, the hoop and the edges of the rails
and the sheet, all thinner than a pixel: the tracer sees every surface
inflated by $\varepsilon t$ (Section~\ref{sec:sphere-tracing}),
$10^{-4}t$ for the defaults and $10^{-6}t$ for the reference, and a ray
that passes a $4$~mm wire within that band hits it in one frame and
misses it in the other; where both hit, the point where each stopped
differs, and with it the normal of a feature narrower than the
tetrahedron. Only a smaller threshold, at a cost in steps, or more than
one ray per pixel would remove that, and it is what keeps the defaults'
\speedPsnrThin~dB on this scene near the target of $40$~dB.

\section{Writing the numbers for the text}
\label{sec:speed-numbers}

The text of this chapter reads its measured numbers from
\texttt{build/bench/speed\_error\_numbers.tex}, a file of \LaTeX{} commands
that the benchmark writes: \verb|\speedPsnrThin| is the PSNR of the
defaults on the thin scene, \verb|\speedVerdict| the sentence that says
which targets they meet. Any row of the table can be quoted as well:
\verb|\speedAt{demo}{64}{0.0001}{1.2}{1}{2000}{psnr}| is the PSNR of the
demo with 64 steps, $\varepsilon = 10^{-4}$, $\omega = 1.2$, candidates on
and 2000 shadow steps, and a row that was not measured shows as
\textbf{??} rather than as nothing.

@d Write the numbers of the text
@{def write_numbers(sweeps, chosen, machine, seconds, folder):
    """speed_error_numbers.tex: a LaTeX command for every number the text quotes;
    speed_error_defaults.tex and speed_error_convergence.tex: the two tables."""
    assessments = [assess(sweep) for sweep in sweeps]
    commands = {"WallSeconds": f"{seconds:.0f}", "Machine": _latex_text(machine),
                "Chosen": _in_words(chosen), "Defaults": _in_words(TracingOptions()),
                "DefaultsAgreement": _agreement(chosen),
                "Verdict": _verdict(assessments),
                "FrontVerdict": _front_verdict(sweeps),
                "RelaxationVerdict": _relaxation_verdict(sweeps),
                "ConvergenceVerdict": _convergence_verdict(sweeps)}
    for sweep, assessment in zip(sweeps, assessments):
        commands.update(_scene_numbers(sweep, assessment))
    lines = [f"\\newcommand{{\\speed{name}}}{{{value}}}"
             for name, value in commands.items()]
    lines += _row_lookups(sweeps)
    _write_text(folder / "speed_error_numbers.tex", "\n".join(lines))
    for name, text in (("defaults", _defaults_table(assessments)),
                       ("convergence", _convergence_table(sweeps)),
                       ("relaxation", _relaxation_table(sweeps))):
        _write_text(folder / f"speed_error_{name}.tex", text)@}

Per scene, the commands carry the scene's name with a capital
(\verb|\speedMaskDemo|). Besides the figures of the defaults' table, they
say what percentage of the pixels of the defaults' frame used their whole
step budget, what share of the frame's squared error those pixels carry and what share
of its hit-mask mismatches they are, and the
best PSNR of the grid at each threshold (\verb|\speedBestPsnrAtFourDemo| for
$\varepsilon = 10^{-4}$).

@d Sum up the numbers of one scene
@{_EXPONENTS = {1: "One", 2: "Two", 3: "Three", 4: "Four", 5: "Five", 6: "Six"}


def _scene_numbers(sweep, assessment):
    name, default = sweep.scene.capitalize(), assessment.default
    grid = [row for row in sweep.rows if row.in_grid]
    frame, reference = sweep.default_frame, sweep.reference
    squared = ((frame.colour[..., :3] - reference.colour[..., :3]) ** 2).sum(axis=2)
    exhausted = frame.steps >= TracingOptions().max_steps
    share = squared[exhausted].sum() / squared.sum() if squared.sum() > 0 else 0.0
    mismatched = frame.hit != reference.hit
    mask_share = (mismatched & exhausted).sum() / max(mismatched.sum(), 1)
    numbers = {"Psnr": _number(default.psnr, 1), "Mask": _number(default.pct_mask, 2),
               "Steps": _number(default.mean_steps, 1),
               "ShadowSteps": _number(default.mean_shadow_steps, 1),
               "Fps": _number(default.fps_median, 1),
               "Saving": _number(assessment.saving, 1),
               "PsnrLoss": _number(assessment.psnr_loss, 1),
               "BestPsnr": _number(max(row.psnr for row in grid), 1),
               "Exhausted": _number(100.0 * exhausted.mean(), 1),
               "ExhaustedError": _number(100.0 * share, 1),
               "ExhaustedMask": _number(100.0 * mask_share, 0),
               "RuleSaving": _number(_rule_saving(sweep), 1)}
    for epsilon in GRID["epsilon"]:
        best = max(row.psnr for row in grid if row.tracing.epsilon == epsilon)
        exponent = _EXPONENTS[round(-math.log10(epsilon))]
        numbers["BestPsnrAt" + exponent] = _number(best, 1)
    return {key + name: value for key, value in numbers.items()}@}

@d Quote any row of the table
@{_QUOTED = {"psnr": ("psnr", 1), "steps": ("mean_steps", 1), "p99": ("p99_steps", 0),
           "shadowsteps": ("mean_shadow_steps", 1), "mask": ("pct_mask", 2),
           "offtwo": ("pct_off_2", 2), "offsixteen": ("pct_off_16", 2)}


def _row_lookups(sweeps):
    name = "speed:#1:#2:#3:#4:#5:#6:#7"
    lines = [f"\\newcommand{{\\speedAt}}[7]{{\\ifcsname {name}\\endcsname"
             f"\\csname {name}\\endcsname\\else\\textbf{{??}}\\fi}}"]
    for row in (row for sweep in sweeps for row in sweep.rows):
        tracing = row.tracing
        key = (f"speed:{row.scene}:{tracing.max_steps}:{tracing.epsilon!r}:"
               f"{tracing.omega!r}:{int(tracing.best_candidate)}:"
               f"{tracing.shadow_steps}")
        for field, (attribute, digits) in _QUOTED.items():
            value = _number(getattr(row, attribute), digits)
            lines.append(f"\\expandafter\\def\\csname {key}:{field}\\endcsname"
                         f"{{{value}}}")
    return lines@}

The two tables are plain \texttt{tabular}s; the chapter puts them into
\texttt{table} environments with their captions.

@d Write the tables of the defaults and of the convergence checks
@{@<Write the table of the defaults@>


@<Write the table of the convergence checks@>


@<Write the table of the relaxation rules@>@}

The table of the defaults has one column for each scene and one row for
each figure: first what the defaults cost and how good their picture is,
then, under a rule, how they compare with plain tracing.  A figure is a
label, the function that reads it from a scene's assessment, and its digits.

@d Write the table of the defaults
@{_DEFAULT_FIGURES = (
    ("mean primary steps", lambda a: a.default.mean_steps, 1),
    ("99th percentile of primary steps", lambda a: a.default.p99_steps, 0),
    ("mean shadow steps", lambda a: a.default.mean_shadow_steps, 1),
    ("PSNR (dB)", lambda a: a.default.psnr, 1),
    (r"pixels off by more than $2/255$ (\%)", lambda a: a.default.pct_off_2, 2),
    (r"pixels off by more than $16/255$ (\%)", lambda a: a.default.pct_off_16, 2),
    (r"hit-mask mismatch (\%)", lambda a: a.default.pct_mask, 2),
    ("frames per second (median)", lambda a: a.default.fps_median, 1),
    None,
    ("plain tracing: mean primary steps", lambda a: a.plain.mean_steps, 1),
    (r"saving of relaxation and candidates (\%)", lambda a: a.saving, 1),
    ("PSNR lost against plain tracing (dB)", lambda a: a.psnr_loss, 1))


def _defaults_table(assessments):
    scenes = [a.default.scene for a in assessments]
    lines = [r"\begin{tabular}{l" + "r" * len(scenes) + "}", r"\toprule",
             " & ".join([""] + scenes) + r" \\", r"\midrule"]
    for figure in _DEFAULT_FIGURES:
        if figure is None:
            lines.append(r"\midrule")
            continue
        label, value, digits = figure
        cells = [_number(value(a), digits) for a in assessments]
        lines.append(" & ".join([label] + cells) + r" \\")
    return "\n".join(lines + [r"\bottomrule", r"\end{tabular}"])@}

The table of the convergence checks has one row for each scene, with the
figures of the check of its reference.

@d Write the table of the convergence checks
@{def _convergence_table(sweeps):
    lines = [r"\begin{tabular}{lrrrrr}", r"\toprule",
             r"scene & most steps & largest change & pixels changed & hits changed"
             r" & PSNR (dB) \\",
             r" & & ($1/255$) & ($> 0.5/255$) & & \\", r"\midrule"]
    for sweep in sweeps:
        check = sweep.convergence
        cells = [sweep.scene, str(check.most_steps),
                 _number(255.0 * check.largest_change, 2), str(check.pixels_changed),
                 str(check.hits_changed), _number(check.psnr, 1)]
        lines.append(" & ".join(cells) + r" \\")
    return "\n".join(lines + [r"\bottomrule", r"\end{tabular}"])@}

The table of the relaxation rules has a block for each scene, a row for
each rule and factor measured, with the costs and errors of the grid's
table. Its one derived figure, quoted per scene as
\verb|\speedRuleSavingDemo|, is how many percent fewer mean steps the
adaptive rule takes than the fixed one at the largest factor.

@d Write the table of the relaxation rules
@{def _relaxation_table(sweeps):
    lines = [r"\begin{tabular}{llrrrrr}", r"\toprule",
             r"scene & rule & $\omega$ & mean steps & p99 steps & PSNR (dB)"
             r" & mask (\%) \\"]
    for sweep in sweeps:
        lines.append(r"\midrule")
        for index, row in enumerate(sweep.compared):
            rule = row.tracing.relaxation if row.tracing.omega > 1.0 else "plain"
            cells = [sweep.scene if index == 0 else "", rule, f"{row.tracing.omega:g}",
                     _number(row.mean_steps, 1), _number(row.p99_steps, 0),
                     _number(row.psnr, 1), _number(row.pct_mask, 2)]
            lines.append(" & ".join(cells) + r" \\")
    return "\n".join(lines + [r"\bottomrule", r"\end{tabular}"])


def _rule_saving(sweep):
    largest = max(GRID["omega"])
    steps = {row.tracing.relaxation: row.mean_steps for row in sweep.compared
             if row.tracing.omega == largest}
    return 100.0 * (1.0 - steps["adaptive"] / steps["fixed"])@}

The sentences that depend on the measurements are generated too: which
targets the defaults meet, and whether the references passed their check.

@d Say in words what the measurements show
@{@<Say whether the defaults are the rule's choice and meet the targets@>


@<Say whether the defaults lie on the Pareto front@>


@<Say whether the largest relaxation costs accuracy@>


@<Say whether the references passed their check@>@}

The first sentences say whether the defaults of \texttt{TracingOptions} are
the ones the rule chose, and which of the three targets they meet on which
scene.

@d Say whether the defaults are the rule's choice and meet the targets
@{def _agreement(chosen):
    if chosen == TracingOptions():
        return r"These are the defaults of \texttt{TracingOptions}."
    return (r"\textbf{The defaults of \texttt{TracingOptions} differ from them}; they "
            "should be changed to the rule's choice, and the benchmark run again.")


def _verdict(assessments):
    targets = (("psnr", "the PSNR target of 40~dB"),
               ("mask", r"the hit-mask target of 0.5~\%"),
               ("saving", r"the step-saving target (15~\% fewer steps than plain "
                          "tracing for at most 0.5~dB less PSNR)"))
    parts = []
    for key, target in targets:
        met = [a.default.scene for a in assessments if a.meets()[key]]
        missed = [a.default.scene for a in assessments if not a.meets()[key]]
        where = ("on every scene" if not missed else "on no scene" if not met else
                 f"on {_and(met)} but \\textbf{{not on {_and(missed)}}}")
        parts.append(f"{target} {where}")
    return "The defaults meet " + "; ".join(parts) + "."@}

Where the defaults are not on a scene's Pareto front, the sentence names
the cheapest configuration of the grid that is at least as fast and at
least as good, with its steps and its PSNR beside theirs, each shown with
as many decimals (up to three) as it takes to tell the two apart.

@d Say whether the defaults lie on the Pareto front
@{def _front_verdict(sweeps):
    on, off = [], []
    default = _at_reference_shadows(TracingOptions())
    for sweep in sweeps:
        grid = [row for row in sweep.rows if row.in_grid]
        if any(row.tracing == default for row in front_rows(grid)):
            on.append(sweep.scene)
            continue
        row = next(row for row in grid if row.tracing == default)
        better = min((other for other in grid if other.mean_steps <= row.mean_steps
                      and other.psnr >= row.psnr), key=lambda other: other.mean_steps)
        off.append(f"on {sweep.scene} they are not: {_in_words(better.tracing)} "
                   f"costs {_beside(better.mean_steps, row.mean_steps, ' steps')}, "
                   f"for {_beside(better.psnr, row.psnr, '~dB')}")
    if not off:
        return "The defaults lie on the Pareto front of every scene."
    start = f"The defaults lie on the Pareto front of {_and(on)}; " if on else ""
    return start + "; ".join(off) + "."


def _beside(value, other, unit):
    """'value unit instead of other unit', with the fewest decimals that differ."""
    for digits in (1, 2, 3):
        shown, instead = _number(value, digits), _number(other, digits)
        if shown != instead:
            return f"{shown}{unit} instead of {instead}{unit}"
    return f"the same {_number(value, 1)}{unit}"@}

Whether relaxation costs accuracy is said by comparing, at every step
budget and threshold of the grid with candidates on, the largest $\omega$
of the grid with plain steps, $\omega = 1$, and naming each case where the
relaxed PSNR is lower.

@d Say whether the largest relaxation costs accuracy
@{def _relaxation_verdict(sweeps):
    largest = max(GRID["omega"])
    lower = []
    for sweep in sweeps:
        found = {row.tracing: row for row in sweep.rows if row.in_grid}
        for tracing, row in found.items():
            if tracing.omega != largest or not tracing.best_candidate:
                continue
            plain = found[dataclasses.replace(tracing, omega=1.0)]
            if row.psnr < plain.psnr:
                lower.append(f"{sweep.scene} at {tracing.max_steps} steps and "
                             f"$\\varepsilon = {_power(tracing.epsilon)}$ "
                             f"({_number(row.psnr, 1)} against "
                             f"{_number(plain.psnr, 1)}~dB)")
    start = (f"At every step budget and threshold of the grid with candidates on, "
             f"$\\omega = {largest:g}$ has a PSNR at least as high as $\\omega = 1$")
    if not lower:
        return start + " on every scene."
    return start + ", except on " + _and(lower) + "."@}

The last sentence reports the convergence checks of the references; the
scenes are joined into a list in words, as in the sentences above.

@d Say whether the references passed their check
@{def _convergence_verdict(sweeps):
    failed = [sweep for sweep in sweeps if not sweep.convergence.converged]
    if not failed:
        return ("All three references pass the check: no pixel changes by more "
                "than 0.5/255.")
    counts = [f"{_pixels(sweep.convergence.pixels_changed)} of the {sweep.scene} scene"
              for sweep in failed]
    pixels = sum(sweep.convergence.pixels_changed for sweep in failed)
    verb = "changes" if pixels == 1 else "change"
    return (r"\textbf{The check fails}, strictly read: it finds "
            f"{_and(counts)} that {verb} by more than 0.5/255.")


def _pixels(count):
    return "1 pixel" if count == 1 else f"{count} pixels"


def _and(words):
    if len(words) == 1:
        return words[0]
    return ", ".join(words[:-1]) + " and " + words[-1]@}

Numbers are written with a true minus sign (and none on a zero), options in words, and free
text (the machine's name) with \LaTeX's special characters escaped. Each
file is written under a temporary name and renamed into place.

@d Format numbers, options and text for LaTeX
@{def _number(value, digits):
    if math.isinf(value):
        return r"$\infty$"
    text = f"{value:.{digits}f}"
    if float(text) == 0.0:
        text = text.lstrip("-")
    return text.replace("-", "$-$")


def _in_words(tracing):
    rule = "on" if tracing.best_candidate else "off"
    return (f"at most {tracing.max_steps} steps, "
            f"$\\varepsilon = {_power(tracing.epsilon)}$, "
            f"$\\omega = {tracing.omega:g}$, the best-candidate rule {rule} and "
            f"{tracing.shadow_steps} steps per shadow ray")


def _power(value):
    mantissa, exponent = f"{value:.0e}".split("e")
    power = f"10^{{{int(exponent)}}}"
    return power if mantissa == "1" else f"{mantissa}\\cdot {power}"


def _latex_text(text):
    special = {c: "\\" + c for c in "&%$#_{}"}
    special.update({"~": r"\textasciitilde{}", "^": r"\textasciicircum{}",
                    "\\": r"\textbackslash{}"})
    return "".join(special.get(c, c) for c in text)


def _write_text(path, text):
    write_file(path, text + "\n")@}

\section{Running the benchmark}

The benchmark names the machine, sweeps the scenes one after the other,
printing a line for each, chooses the defaults, and writes its files. The
table comes last: \texttt{make pdf} runs the benchmark only when the table
is missing, so the table must not exist unless everything else does.

@d Run the speed-against-error benchmark
@{def main():
    """Sweep the three scenes; write the table, plots, pictures and numbers."""
    start = time.perf_counter()
    headless_context()
    renderer_name = GL.glGetString(GL.GL_RENDERER).decode()
    machine = f"{processor()}, {os.cpu_count()} cores, {renderer_name}"
    print(f"machine: {machine}")
    sweeps = []
    for scene in SCENES:
        sweeps.append(sweep_scene(scene, WIDTH, HEIGHT, grid_configurations(),
                                  SHADOW_STEPS, RULES_COMPARED))
        _report_scene(sweeps[-1], time.perf_counter() - start)
    rows = [row for sweep in sweeps for row in sweep.rows]
    chosen = choose_defaults(rows)
    OUTPUT.mkdir(parents=True, exist_ok=True)
    for sweep in sweeps:
        plot_scene(sweep, OUTPUT / f"speed_error_{sweep.scene}.pdf")
        write_pictures(sweep, OUTPUT)
    seconds = time.perf_counter() - start
    write_numbers(sweeps, chosen, machine, seconds, OUTPUT)
    write_rows(rows, OUTPUT / "speed_error.csv")
    print(f"chosen defaults: {chosen}")
    if chosen != TracingOptions():
        print(f"the renderer's defaults differ: {TracingOptions()}")
    print(f"wrote {OUTPUT / 'speed_error.csv'} ({len(rows)} rows); "
          f"wall time {seconds:.0f} s")@}

@d Report one scene's sweep
@{def _report_scene(sweep, seconds):
    check = sweep.convergence
    state = "converged" if check.converged else "NOT CONVERGED"
    print(f"{sweep.scene}: reference {state} (largest change "
          f"{255 * check.largest_change:.2f}/255, {check.pixels_changed} pixels over "
          f"0.5/255, PSNR {check.psnr:.1f} dB, most steps {check.most_steps})")
    assessment = assess(sweep)
    default = assessment.default
    print(f"  defaults: {default.mean_steps:.1f} steps, PSNR {default.psnr:.2f} dB, "
          f"mask {default.pct_mask:.3f} %, {default.fps_median:.1f} fps; saving "
          f"{assessment.saving:.1f} % for {assessment.psnr_loss:.2f} dB "
          f"({assessment.meets()}); {seconds:.0f} s so far")@}

The module puts the pieces together, in the order of this chapter: the
measurements, the pictures, the choice of the defaults, the text, and the
run.

@d Sweep the scenes and measure every configuration
@{@<Render the reference and check its convergence@>


@<List the scenes and the grid of the sweep@>


@<Measure the error of an image against the reference@>


@<Check that a reference has converged@>


@<Write one row of the table@>


@<Measure one configuration on one scene@>


@<Sweep the configurations over one scene@>


@<Write the rows of the sweep@>@}

@d Draw the sweeps as plots and pictures
@{@<Find the Pareto front of a set of points@>


@<Plot error against steps with the front@>


@<Draw the grid of one scene with its front@>


@<Draw the shadow budgets of one scene@>


@<Write the pictures of one scene@>@}

@d Choose the defaults and assess them
@{@<Choose the defaults by a rule@>


@<Compare the defaults with plain tracing and the targets@>


@<Find the rows that assess one scene@>@}

@d Write the numbers, tables and sentences of the text
@{@<Write the numbers of the text@>


@<Sum up the numbers of one scene@>


@<Quote any row of the table@>


@<Write the tables of the defaults and of the convergence checks@>


@<Say in words what the measurements show@>


@<Format numbers, options and text for LaTeX@>@}

@d Run the benchmark and report on it
@{@<Run the speed-against-error benchmark@>


@<Report one scene's sweep@>@}

The module writes into the folder
\texttt{bench} beside the tangled package it runs from, that is into
\texttt{build/bench/} when it runs as \texttt{PYTHONPATH=build python -m
qde.bench.speed\_error}, and into \texttt{\$(BUILD)/bench/} for a build
folder chosen with \texttt{make pdf BUILD=\dots}, where that build's
\texttt{pdflatex} looks for it.

@o qde/bench/speed_error.py
@{# Tangled from chapters/speed-and-error.w: edit the chapter, not this file.
@<Import for the speed-against-error benchmark@>

OUTPUT = Path(qde.__file__).resolve().parent.parent / "bench"
@<Sweep the scenes and measure every configuration@>


@<Draw the sweeps as plots and pictures@>


@<Choose the defaults and assess them@>


@<Write the numbers, tables and sentences of the text@>


@<Run the benchmark and report on it@>


if __name__ == "__main__":
    main()
@}
