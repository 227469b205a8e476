\chapter{The reference renderer}
\label{chap:reference}

How do we know that the picture of Chapter~\ref{chap:rendering} is right?
Looking at it tells us that it is plausible, not that every step of the
tracer, every shadow and every fog factor is what the text says. The
reference renderer is a second implementation of the same tracer, written
in numpy in double precision against the compiler's numpy evaluator
(\texttt{CompiledScene.evaluate}) instead of the GLSL map. It uses the same
camera frame (Section~\ref{sec:camera}), the same options, the same rules
for hits, fall-backs and candidates, the same shading, and returns the
same \texttt{Frame}. Where the two pictures agree, two independent
programs, in two languages and two precisions, agree on what the formulas
mean; where they differ, one of them is wrong, and the raw per-pixel data
of both say where.

They cannot agree exactly. The GPU computes in single precision, so a ray
that grazes a silhouette may take one step more on one side than on the
other and end as a hit in one picture and as a miss in the other. The
tests therefore ask for agreement within $2/255$ on at least $99.5\,\%$ of
the pixels, and for hit masks that differ on at most $0.2\,\%$ of them,
on every bundled scene at $160\times 90$.

The reference is slow on purpose: it is written for clarity. It is still
vectorised, because a loop over pixels in Python would make the tests take
minutes. Each stage works on all rays that are still \emph{active} at
once: the tracer evaluates the map at the current points of all active
rays in one call, retires the rays that hit or escaped, and goes on with
the rest. The arrays below are therefore indexed by ray, and
\texttt{active} holds the indices of the rays still walking.

@o qde/render/reference.py
@{# Tangled from chapters/reference-renderer.w: edit the chapter, not this file.
@<Import for the reference renderer@>


@<Render a frame with the reference renderer@>


@<Find the primary rays of all pixels@>


@<Trace all rays by relaxed sphere tracing in numpy@>


@<Relax a step for the slope of the distance, in numpy@>


@<Shade the hits in numpy@>


@<Estimate the normals in numpy@>


@<Estimate ambient occlusion in numpy@>


@<Trace soft shadows in numpy@>


@<Find the direction and distance of a light in numpy@>


@<Show the debug views in numpy@>


@<Add sky, fog and gamma in numpy@>
@}

\section{A frame}

The entry point mirrors \texttt{Renderer.render}: the same arguments, the
same \texttt{Frame}. It traces every pixel, then computes colours for the
view that was asked for. \texttt{time} is accepted for symmetry only: the
numpy evaluator has no notion of time, just as no node of the library reads
\texttt{render\_time} yet.

@d Render a frame with the reference renderer
@{def render_reference(compiled, width, height, tracing=TracingOptions(),
                     shading=ShadingOptions(), view=View(), time=0.0):
    """Render `compiled` like Renderer.render, in float64 through compiled.evaluate."""
    camera = camera_frame(compiled.camera, height)
    directions = primary_directions(camera, width, height)
    hit, t, material, steps = trace_rays(compiled.evaluate, camera.eye, directions,
                                         tracing, camera.pixel_angle)
    colour = np.zeros((len(directions), 3))
    shadow_steps = np.zeros(len(directions))
    @<Colour every pixel for the chosen view@>
    raw = np.stack([hit.astype(np.float64), t, steps, shadow_steps], axis=1)
    rgba = np.concatenate([colour, np.ones((len(directions), 1))], axis=1)
    return Frame(rgba.reshape(height, width, 4), raw.reshape(height, width, 4))@| render_reference @}

The branches are those of the shader's \texttt{main}
(Section~\ref{sec:raw-data}); only hits are shaded, and their footprint
$\max(\theta t, 10^{-4})$ sets both the normal's step and the shadow rays'
offset.

@d Colour every pixel for the chosen view
@{if view.kind == "steps":
    colour[:] = heat(steps / tracing.max_steps)
elif view.kind == "slice":
    colour[:] = distance_slice(compiled.evaluate, camera, directions, view, tracing,
                               shading)
else:
    if view.kind == "shaded":
        colour[~hit] = encode(sky(directions[~hit], shading), shading)
    points = camera.eye + t[hit, None] * directions[hit]
    footprint = np.maximum(camera.pixel_angle * t[hit], 1e-4)
    normals = tetrahedron_normals(compiled.evaluate, points, footprint, directions[hit])
    if view.kind == "normals":
        colour[hit] = 0.5 + 0.5 * normals
    elif view.kind == "shadows":
        colour[hit], shadow_steps[hit] = shadow_factors(compiled, points, normals,
                                                        footprint, tracing, shading)
    else:
        lit, shadow_steps[hit] = shade(compiled, points, normals, directions[hit],
                                       material[hit], footprint, tracing, shading)
        colour[hit] = encode(fog(lit, directions[hit], t[hit], shading,
                                 tracing.max_distance), shading)@}

\section{Rays}

The pixel in row $i$ (from the top) and column $j$ of a $W\times H$ image
has its centre at window coordinates $(j + \frac12,\; H - i - \frac12)$,
$y$ upwards as in GL; equation~\eqref{eq:camera-ray} turns those into
directions:
\[
  s = \frac{(2x - W,\; 2y - H)}{H},\qquad
  d = \frac{f + \tan(\phi/2)(s_x r + s_y u)}{\lVert\cdot\rVert}.
\]

@d Find the primary rays of all pixels
@{def primary_directions(camera, width, height):
    """Unit ray directions (H * W, 3), row-major from the top-left pixel."""
    x = np.arange(width) + 0.5
    y = height - np.arange(height) - 0.5
    sx, sy = np.meshgrid((2.0 * x - width) / height, (2.0 * y - height) / height)
    rays = (camera.forward + camera.tan_half_fov * (sx.reshape(-1, 1) * camera.right
                                                    + sy.reshape(-1, 1) * camera.up))
    return rays / np.linalg.norm(rays, axis=1, keepdims=True)@| primary_directions @}

\section{Tracing}

This is the loop of Section~\ref{sec:sphere-tracing}, run for all rays at
once. Per step every active ray evaluates $f$ at $e + t d$, then exactly
one of three things happens to it: the overlap test of
equation~\eqref{eq:relaxation}, $r_i + r_{i+1} < s_i$ after a relaxed step
($s_i > r_i$) with the radii $r = \lambda\lvert f\rvert$ of the step scale
$\lambda$, fails and the ray steps back to $t_i + r_i$; or $f \le
\varepsilon t$ and it hits; or it measures the slope $m$ of
equation~\eqref{eq:slope}, remembers the sample as its candidate and steps
on by $\omega_i r$ with the factor of
equation~\eqref{eq:adaptive-relaxation} (or, under the fixed rule, by
$\omega r$ until its first failure), escaping when $t > t_{\max}$.
After the budget, a ray that neither hit nor escaped is resolved by its
candidate when \texttt{best\_candidate} is on: a hit at $t^\ast$ of
equation~\eqref{eq:candidate} if its last sample lies within the pixel's
cone, $f < \theta t$, with a falling distance, $m < 0$, and $t^\ast \le
t_{\max}$.

@d Trace all rays by relaxed sphere tracing in numpy
@{def trace_rays(evaluate, origin, directions, options, pixel_angle):
    """Trace rays from `origin` along `directions` (N, 3); returns the arrays (N,)
    hit, t, material and steps."""
    count = len(directions)
    t, previous, step = np.zeros(count), np.zeros(count), np.zeros(count)
    relaxing = np.ones(count, bool)
    candidate_t, candidate_slope = np.zeros(count), np.zeros(count)
    candidate_distance, candidate_material = np.full(count, 1e30), np.zeros(count)
    hit, escaped = np.zeros(count, bool), np.zeros(count, bool)
    material, steps = np.zeros(count), np.zeros(count)
    active = np.arange(count)
    for _ in range(options.max_steps):
        if active.size == 0:
            break
        sample = evaluate(origin + t[active, None] * directions[active])
        d = sample[:, 0]
        steps[active] += 1.0
        @<Step the unsafe rays back to the plain step@>
        @<Retire the rays that hit@>
        @<Step the other rays on and retire those that escaped@>
    @<Resolve the rays that ran out of steps by their candidates@>
    return hit, t, material, steps@| trace_rays @}

@d Step the unsafe rays back to the plain step
@{relaxed = step[active] > previous[active]
unsafe = relaxed & (options.step_scale * np.abs(d) + previous[active] < step[active])
back = active[unsafe]
t[back] += previous[back] - step[back]
step[back] = previous[back]
relaxing[back] = options.relaxation != "fixed"@}

@d Retire the rays that hit
@{arrived = ~unsafe & (d <= options.epsilon * t[active])
hit[active[arrived]] = True
material[active[arrived]] = sample[arrived, 1]@}

The slope of the first sample, which has no step behind it, is $-1$, and
the factor of equation~\eqref{eq:adaptive-relaxation} is the adaptive
branch of the shader's function \texttt{render\_relaxation}, element by
element:

@d Step the other rays on and retire those that escaped
@{moving = ~unsafe & ~arrived
ray, dm = active[moving], d[moving]
radius = options.step_scale * dm
slope = np.full(len(ray), -1.0)
stepped = step[ray] > 0.0
slope[stepped] = (radius[stepped] - previous[ray[stepped]]) / step[ray[stepped]]
started = t[ray] > 0.0
candidate_t[ray[started]] = t[ray[started]]
candidate_distance[ray[started]] = dm[started]
candidate_slope[ray[started]] = slope[started]
candidate_material[ray[started]] = sample[moving, 1][started]
previous[ray] = radius
if options.relaxation == "fixed":
    factor = np.where(relaxing[ray], options.omega, 1.0)
else:
    factor = relaxation(slope, options.omega)
step[ray] = factor * radius
t[ray] += step[ray]
out = t[ray] > options.max_distance
escaped[ray[out]] = True
walking = unsafe.copy()
walking[moving] = ~out
active = active[walking]@}

@d Relax a step for the slope of the distance, in numpy
@{OVERLAP_SHARE = @<Overlap consecutive spheres by this share@>


def relaxation(slope, omega):
    """The factor of each step for the slopes (N,) of the distance along the rays."""
    share = 2.0 * OVERLAP_SHARE
    return np.maximum(1.0, share / np.maximum(1.0 - slope, share / omega))@| OVERLAP_SHARE @}

@d Resolve the rays that ran out of steps by their candidates
@{if options.best_candidate:
    falling = (~hit & ~escaped & (candidate_distance < pixel_angle * candidate_t)
               & (candidate_slope < 0.0))
    reach = np.full(count, np.inf)
    reach[falling] = (candidate_t[falling] + options.step_scale
                      * candidate_distance[falling] / -candidate_slope[falling])
    resolved = falling & (reach <= options.max_distance)
    hit[resolved] = True
    t[resolved] = reach[resolved]
    material[resolved] = candidate_material[resolved]@}

\section{Normals}

The tetrahedron estimate of equation~\eqref{eq:tetrahedron-normal},
$g = \sum_j k_j f(p + h k_j)$, with the footprint as $h$, and $-d$ where
$g$ vanishes.

@d Estimate the normals in numpy
@{_CORNERS = np.array([[1.0, -1.0, -1.0], [-1.0, -1.0, 1.0],
                     [-1.0, 1.0, -1.0], [1.0, 1.0, 1.0]])


def tetrahedron_normals(evaluate, points, step, directions):
    """Unit normals (N, 3) at `points` by the tetrahedron technique, steps `step` (N,)."""
    g = np.zeros_like(points)
    for corner in _CORNERS:
        g += corner * evaluate(points + step[:, None] * corner)[:, :1]
    length = np.linalg.norm(g, axis=1, keepdims=True)
    flat = length[:, 0] <= 1e-20
    g[flat], length[flat] = -directions[flat], 1.0
    return g / length@| tetrahedron_normals @}

\section{Shading}

The Phong sum of equation~\eqref{eq:phong},
\[
  c = \rho\, a\, A(n) + \sum_l \sigma_l L_l\bigl(\rho\max(0, n\cdot\hat l)
      + k_s \max(0, \hat r_l\cdot v)^\alpha\bigr),
\]
over the same light and material tables as the shader
(Section~\ref{sec:lights-and-materials}). A light behind the surface
($n\cdot\hat l \le 0$) contributes nothing and casts no shadow ray, so its
shadow steps are not counted, as in the shader.

@d Shade the hits in numpy
@{def shade(compiled, points, normals, directions, material, footprint, tracing, shading):
    """Linear colours (N, 3) of hits by the Phong sum, and their shadow steps (N,)."""
    colours, highlights = material_table(compiled.materials)
    index = np.clip(np.floor(material + 0.5), 0, len(colours) - 1).astype(int)
    albedo, (specular, shininess) = colours[index], highlights[index].T
    ambient = np.asarray(shading.sky_horizon) + (0.5 + 0.5 * normals[:, 1:2]) * (
        np.asarray(shading.sky_zenith) - np.asarray(shading.sky_horizon))
    occlusion = ambient_occlusion(compiled.evaluate, points, normals, shading)
    colour = albedo * shading.ambient * occlusion[:, None] * ambient
    origins = points + footprint[:, None] * normals
    steps = np.zeros(len(points))
    for light in compiled.lights:
        @<Add one light's Phong term in numpy@>
    return colour, steps@| shade @}

@d Add one light's Phong term in numpy
@{towards, far = towards_light(light, points, tracing)
diffuse = np.einsum("ij,ij->i", normals, towards)
lit = diffuse > 0.0
shadow = soft_shadows(compiled.evaluate, origins[lit], towards[lit], far[lit],
                      footprint[lit], tracing, shading, steps, np.flatnonzero(lit))
mirrored = 2.0 * diffuse[lit, None] * normals[lit] - towards[lit]
facing = np.maximum(np.einsum("ij,ij->i", mirrored, -directions[lit]), 0.0)
highlight = specular[lit] * facing ** shininess[lit]
colour[lit] += (shadow[:, None] * np.asarray(light_radiance(light))
                * (albedo[lit] * diffuse[lit, None] + highlight[:, None]))@}

\paragraph{Ambient occlusion.} Equation~\eqref{eq:occlusion}:
$a = \operatorname{clamp}(1 - \frac{\kappa}{\Delta}\sum_{i=1}^{5}
2^{-i}(i\Delta - f(p + i\Delta n)), 0, 1)$, and $a = 1$ when the strength
$\kappa$ is zero.

@d Estimate ambient occlusion in numpy
@{def ambient_occlusion(evaluate, points, normals, shading):
    """Ambient occlusion (N,) in [0, 1] from five samples along the normals."""
    if shading.occlusion_strength <= 0.0:
        return np.ones(len(points))
    occluded = np.zeros(len(points))
    for i in range(1, 6):
        along = i * shading.occlusion_step
        occluded += 0.5 ** i * (along - evaluate(points + along * normals)[:, 0])
    relative = occluded / shading.occlusion_step
    return np.clip(1.0 - shading.occlusion_strength * relative, 0.0, 1.0)@| ambient_occlusion @}

The unit vector towards a light and the distance to it are those of the
shader: towards the light's position for a point light, which is that far
away; along the fixed direction for a directional light, which is as far
as the escape distance.

@d Find the direction and distance of a light in numpy
@{def towards_light(light, points, tracing):
    """Unit vectors (N, 3) from `points` towards `light`, and the distances (N,) to it."""
    towards = np.broadcast_to(np.asarray(light_vector(light)), points.shape).copy()
    far = np.full(len(points), tracing.max_distance)
    if light.kind == "point":
        towards -= points
        far = np.linalg.norm(towards, axis=1)
        towards /= np.maximum(far, 1e-20)[:, None]
    return towards, far@| towards_light @}

\paragraph{Soft shadows.} Equation~\eqref{eq:soft-shadow}: march from
$t = \delta$ with steps $\max(\lambda h, \delta)$, keep $\min(1, k h/t)$, stop below
$10^{-3}$, at the light or at the budget, then apply $S(x) = x^2(3-2x)$.
The shadow steps are added into \texttt{steps} at the pixels
\texttt{where}.

@d Trace soft shadows in numpy
@{def soft_shadows(evaluate, origins, towards, far, footprint, tracing, shading, steps,
                 where):
    """Shadow factors (N,) of rays from `origins` towards a light `far` away; adds the
    steps into `steps` at the indices `where`."""
    light, t = np.ones(len(origins)), footprint.copy()
    active = np.arange(len(origins))
    for _ in range(tracing.shadow_steps):
        active = active[t[active] < far[active]]
        if active.size == 0:
            break
        h = evaluate(origins[active] + t[active, None] * towards[active])[:, 0]
        steps[where[active]] += 1.0
        light[active] = np.minimum(light[active], shading.shadow_softness * h / t[active])
        t[active] += np.maximum(tracing.step_scale * h, footprint[active])
        active = active[light[active] >= 1e-3]
    light = np.clip(light, 0.0, 1.0)
    return light * light * (3.0 - 2.0 * light)@| soft_shadows @}

\section{Sky, fog, gamma and the debug views}

These are the pure functions of the shader's last steps: the sky gradient
$\operatorname{mix}(\text{horizon}, \text{zenith}, \max(0, d_y))$, the fog of
equation~\eqref{eq:fog}, $c' = \operatorname{mix}(\text{sky}(d), c, T(t))$ with
$T(t) = \operatorname{clamp}((e^{-\beta t} - e^{-\beta t_{\max}})/(1 -
e^{-\beta t_{\max}}), 0, 1)$, or $T = 1$ without fog, and the display encoding $\operatorname{clamp}(c', 0, 1)^{1/\gamma}$.

@d Add sky, fog and gamma in numpy
@{def sky(directions, shading):
    """The sky colour (N, 3) seen along `directions`."""
    horizon, zenith = np.asarray(shading.sky_horizon), np.asarray(shading.sky_zenith)
    return horizon + np.maximum(directions[:, 1:2], 0.0) * (zenith - horizon)


def fog(colour, directions, t, shading, max_distance):
    """Blend `colour` seen at distance t into the sky behind it, fully at max_distance."""
    behind = sky(directions, shading)
    through = np.ones(len(t))
    if shading.fog_density > 0.0:
        far = np.exp(-shading.fog_density * max_distance)
        through = np.clip((np.exp(-shading.fog_density * t) - far) / (1.0 - far), 0.0, 1.0)
    return behind + through[:, None] * (colour - behind)


def encode(linear, shading):
    """Display encoding of linear colours."""
    return np.clip(linear, 0.0, 1.0) ** (1.0 / shading.gamma)@| fog @}

The heat map $(x, 4x(1-x), 1-x)$ and the distance slice of
Section~\ref{sec:debug-views}, the latter evaluated at the intersections
of the rays with the plane $n\cdot p = c$; and the shadow view, the
factors $\sigma_l$ of the first three lights, $0$ for a light behind the
surface, with the shadow rays counted as in shading.

@d Show the debug views in numpy
@{def heat(x):
    """The heat-map colour (N, 3) of step fractions x (N,)."""
    return np.stack([x, 4.0 * x * (1.0 - x), 1.0 - x], axis=1)


def distance_slice(evaluate, camera, directions, view, tracing, shading):
    """The distance-slice view (N, 3) of the plane slice_normal . p = slice_offset."""
    normal = np.asarray(view.slice_normal, np.float64)
    facing = directions @@ normal
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (view.slice_offset - normal @@ camera.eye) / facing
    on = (np.abs(facing) >= 1e-6) & (t >= 0.0) & (t <= tracing.max_distance)
    colour = sky(directions, shading)
    d = evaluate(camera.eye + t[on, None] * directions[on])[:, 0]
    shade_of = np.where(d[:, None] > 0.0, [0.90, 0.60, 0.30], [0.40, 0.70, 0.85])
    shade_of *= (1.0 - np.exp(-4.0 * np.abs(d)))[:, None]
    shade_of *= (0.8 + 0.2 * np.cos(2.0 * np.pi * d / view.contour_spacing))[:, None]
    line = 1.5 * camera.pixel_angle * t[on]
    x = np.clip(np.abs(d) / line, 0.0, 1.0)
    edge = 1.0 - x * x * (3.0 - 2.0 * x)
    colour[on] = shade_of + edge[:, None] * (1.0 - shade_of)
    return colour


def shadow_factors(compiled, points, normals, footprint, tracing, shading):
    """The shadow factors (N, 3) of the first three lights, and the shadow steps (N,)."""
    factors, steps = np.zeros((len(points), 3)), np.zeros(len(points))
    origins = points + footprint[:, None] * normals
    for index, light in enumerate(compiled.lights[:3]):
        towards, far = towards_light(light, points, tracing)
        lit = np.einsum("ij,ij->i", normals, towards) > 0.0
        factors[lit, index] = soft_shadows(compiled.evaluate, origins[lit], towards[lit],
                                           far[lit], footprint[lit], tracing, shading,
                                           steps, np.flatnonzero(lit))
    return factors, steps@| distance_slice shadow_factors @}

\section{The tests of the reference renderer}
\label{sec:reference-tests}

The tests hold the two renderers to the agreement promised at the start
of the chapter: within $2/255$ on at least $99.5\,\%$ of the pixels, hit
masks that differ on at most $0.2\,\%$, at $160\times90$.  They draw the
scene written by hand in the tests of the GL renderer (a sphere over a
box on a ground plane, with its GLSL map and its numpy evaluator side by
side), so that a disagreement is a fault of a renderer and not of the
compiler.

@o tests/test_reference.py
@{# Tangled from chapters/reference-renderer.w: edit the chapter, not this file.
"""The GL renderer against the numpy reference renderer: same camera, same options,
same shading."""

import numpy as np
import pytest

from qde.render import (Renderer, ShadingOptions, TracingOptions, View,
                        headless_context, render_reference)
from test_render import hand_scene

WIDTH, HEIGHT = 160, 90


@<Give the tests one GL renderer on the headless context@>


@<Measure how far a GL frame lies from the reference frame@>


@<Test that both renderers agree under every kind of tracing options@>


@<Test that the debug views and the shading options agree@>


@<Test that the reference draws a frame without loading OpenGL@>@}

The tests draw with one GL renderer for the whole module, on the
headless context, and release it after the last test.

@d Give the tests one GL renderer on the headless context
@{@@pytest.fixture(scope="module")
def renderer():
    """A GL renderer on the shared headless context, released after the tests."""
    headless_context()
    made = Renderer()
    yield made
    made.delete()@}

Agreement is measured in two numbers: the share of pixels within $2/255$
in every channel, and the share whose hit flags differ.  The mean error
is the third, stricter, measure: many small differences that each pass
the first test would still show in it.

@d Measure how far a GL frame lies from the reference frame
@{def agreement(gl, reference):
    """(fraction of pixels within 2/255 in every channel, fraction of pixels whose hit
    flags differ)."""
    error = np.abs(gl.colour - reference.colour).max(axis=2)
    return (error <= 2.0 / 255.0).mean(), (gl.hit != reference.hit).mean()


def mean_error(gl, reference):
    return np.abs(gl.colour - reference.colour).mean()@}

The options of the tracer change which rays hit and how many steps they
take, so the comparison runs under each kind of option set that
Chapter~\ref{chap:rendering} describes: the defaults; plain sphere
tracing; a strong relaxation with a small budget, where the overlap test
and its fall-back do the work; a tight $\varepsilon$; budgets so small
that the best candidate decides most pixels; half steps; and a fixed
relaxation.  For each, colours, hit masks, step counts and shadow step
counts must agree: a user who turns one knob of the tracer must see in
the GL picture what the text says that knob does.

@d Test that both renderers agree under every kind of tracing options
@{TRACINGS = {
    "defaults": TracingOptions(),
    "plain": TracingOptions(omega=1.0, best_candidate=False),
    "strong relaxation, small budget": TracingOptions(
        omega=1.6, max_steps=24, shadow_steps=8
    ),
    "tight epsilon": TracingOptions(epsilon=1e-5, max_steps=256),
    "budget runs out, candidates decide": TracingOptions(max_steps=10, omega=1.5),
    "half steps, candidates decide": TracingOptions(max_steps=16, step_scale=0.5),
    "fixed relaxation, small budget": TracingOptions(
        relaxation="fixed", max_steps=24
    ),
}


@@pytest.mark.parametrize("name", TRACINGS)
def test_the_hand_scene_matches_the_reference(renderer, name):
    scene = hand_scene()
    renderer.set_scene(scene)
    gl = renderer.render(WIDTH, HEIGHT, tracing=TRACINGS[name])
    reference = render_reference(scene, WIDTH, HEIGHT, tracing=TRACINGS[name])
    close, mask = agreement(gl, reference)
    assert close >= 0.995 and mask <= 0.002
    assert mean_error(gl, reference) < 0.1 / 255.0
    assert np.abs(gl.steps - reference.steps).mean() < 0.05
    assert np.abs(gl.shadow_steps - reference.shadow_steps).mean() < 0.05@}

The debug views and the shading options are compared too.  The shading
test also checks that the options change the picture at all (by more
than $0.1$ in some channel), so that options that neither renderer reads
cannot pass as agreement.

@d Test that the debug views and the shading options agree
@{@@pytest.mark.parametrize("kind", ["normals", "steps", "slice"])
def test_the_debug_views_match_the_reference(renderer, kind):
    scene = hand_scene()
    renderer.set_scene(scene)
    view = View(kind=kind, slice_normal=(0.0, 0.0, 1.0), slice_offset=0.1)
    close, _ = agreement(
        renderer.render(WIDTH, HEIGHT, view=view),
        render_reference(scene, WIDTH, HEIGHT, view=view),
    )
    assert close >= 0.995


def test_the_shading_options_reach_both_renderers(renderer):
    scene = hand_scene()
    renderer.set_scene(scene)
    shading = ShadingOptions(
        ambient=0.6,
        shadow_softness=3.0,
        occlusion_strength=2.0,
        fog_density=0.2,
        sky_zenith=(0.1, 0.1, 0.3),
        gamma=1.8,
    )
    gl = renderer.render(WIDTH, HEIGHT, shading=shading)
    reference = render_reference(scene, WIDTH, HEIGHT, shading=shading)
    assert (
        agreement(gl, reference)[0] >= 0.995
        and mean_error(gl, reference) < 0.1 / 255.0
    )
    assert np.abs(gl.colour - renderer.render(WIDTH, HEIGHT).colour).max() > 0.1@}

The reference renderer must work where OpenGL does not, since the player
and the tests of the domain may run on a machine without it.  A fresh
interpreter, with no path to the tests' set-up, loads the demo project,
draws an $8\times6$ frame with the reference, and lists the modules of
OpenGL it has loaded: none.

@d Test that the reference draws a frame without loading OpenGL
@{def test_the_reference_renders_where_there_is_no_opengl():
    """A fresh interpreter imports the reference renderer and draws a frame with it,
    and no module of OpenGL is loaded on the way."""
    import subprocess
    import sys
    from pathlib import Path

    import qde

    build = Path(qde.__file__).resolve().parent.parent
    script = (
        "import sys\n"
        "from qde.compiler import compile_scene\n"
        "from qde.model import load_project\n"
        "from qde.render.reference import render_reference\n"
        f"project = load_project({str(build / 'qde/projects/demo.json')!r})\n"
        "frame = render_reference(compile_scene(project.scenes.root), 8, 6)\n"
        "assert frame.hit.any()\n"
        "print(sorted(m for m in sys.modules if m.split('.')[0] == 'OpenGL'))\n"
    )
    done = subprocess.run(
        [sys.executable, "-c", script],
        capture_output=True,
        text=True,
        env={"PYTHONPATH": str(build), "PATH": "/usr/bin:/bin"},
        timeout=300,
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "[]"@}
