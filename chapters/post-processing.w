\chapter{Post-processing}
\label{chap:post-processing}
\input{bench/post_numbers.tex}

The renderer of Chapter~\ref{chap:rendering} computes, for every pixel, the
light that reaches the camera, and encodes it for the display. Between the
two steps there is room for what a camera and a film do to light on its way
to the picture: the glow of bright light scattered in the lens, a grade of
exposure and colour, the darkening towards the corners, the grain of the
film. The 2017 design lists such effects among the nodes; this chapter adds
four of them: \emph{bloom}, \emph{colour grading}, a \emph{vignette} and
\emph{film grain}. They chain in any order.

\section{Effects are records}
\label{sec:effects-are-records}

An effect has parameters that a user sets, animates and saves, and it acts
on the picture, not on the distance function. That is what a light is too:
a node whose parameters become a record for the renderer
(Section~\ref{sec:records}). So an effect is a record node. Each effect is
a definition file with \texttt{"output": "post"}, a fourth port type, and a
record type of its own; the output node has an input
\texttt{\{"name": "post", "type": "post", "many": true\}}, and the order of
its connections is the order of the chain. Nothing else has to learn about
effects: the parameter view edits their values, the history undoes the
edits, the project file saves them, curves animate them, and the compiler
collects their records in connection order, as it does for lights
(Section~\ref{sec:binding}), into the compiled scene's \texttt{effects}. A
project file written before this chapter connects nothing to \texttt{post}
and loads as before, with an empty chain. Effect values are records, not
parameters of the map, so they never enter \texttt{qde\_params}: they are
uniforms of the post-processing passes, sent anew every frame, and a change
of an effect's value compiles nothing.

The records are small frozen value types of the foundation layer, like
\texttt{Light}; their fields are the parameters, with the defaults of the
definition files.

@o qde/foundation/effects.py
@{# Tangled from chapters/post-processing.w: edit the chapter, not this file.
"""The post-processing effects as value types: bloom, colour grade, vignette, grain."""

from dataclasses import dataclass


@<Describe the bloom and the colour grade as values@>


@<Describe the vignette and the film grain as values@>


EFFECT_TYPES = {"bloom": Bloom, "colour_grade": ColourGrade, "vignette": Vignette,
                "film_grain": FilmGrain}@| EFFECT_TYPES @}

@d Describe the bloom and the colour grade as values
@{@@dataclass(frozen=True)
class Bloom:
    """Light above threshold, blurred over a mip chain (radius: Gaussian sigma in
    texels of each level) and added back times intensity."""

    threshold: float = 1.0
    intensity: float = 0.6
    radius: float = 2.0


@@dataclass(frozen=True)
class ColourGrade:
    """Exposure (stops), contrast and saturation, then lift, gamma and gain per
    channel, then the 3D LUT of the .cube file lut (empty: none)."""

    exposure: float = 0.0
    contrast: float = 1.0
    saturation: float = 1.0
    lift: tuple = (0.0, 0.0, 0.0)
    gamma: tuple = (1.0, 1.0, 1.0)
    gain: tuple = (1.0, 1.0, 1.0)
    lut: str = ""@| Bloom ColourGrade @}

@d Describe the vignette and the film grain as values
@{@@dataclass(frozen=True)
class Vignette:
    """Darkens towards the corners: by intensity beyond radius, over softness (both
    as fractions of the half diagonal)."""

    intensity: float = 0.5
    radius: float = 0.5
    softness: float = 0.5


@@dataclass(frozen=True)
class FilmGrain:
    """Multiplicative noise of amplitude intensity; the same seed and frame give the
    same grain, and the grain changes rate times a second."""

    intensity: float = 0.08
    seed: int = 0
    rate: float = 24.0@| Vignette FilmGrain @}

\subsection{The node definitions}

The four definitions are data like every other
(Chapter~\ref{chap:node-library}); their ranges keep each pass well defined:
a softness and a contrast above zero, a blur radius of at most eight
texels, so that a blur never reads more than $2\lceil 3\cdot 8\rceil + 1 =
49$ texels a pixel.

@o qde/nodes/bloom.json
@{{
  "id": "bloom",
  "name": "Bloom",
  "category": "post",
  "description": "Light above the threshold glows: blurred over a mip chain, added back.",
  "inputs": [
    {"name": "threshold", "type": "float", "default": 1.0, "min": 0.0},
    {"name": "intensity", "type": "float", "default": 0.6, "min": 0.0, "max": 10.0},
    {"name": "radius", "type": "float", "default": 2.0, "min": 0.25, "max": 8.0}
  ],
  "output": "post",
  "record": {"type": "bloom"}
}
@}

@o qde/nodes/colour_grade.json
@{{
  "id": "colour_grade",
  "name": "Colour grade",
  "category": "post",
  "description": "Exposure, contrast, saturation, then lift, gamma and gain per channel.",
  "inputs": [
    {"name": "exposure", "type": "float", "default": 0.0, "min": -10.0, "max": 10.0},
    {"name": "contrast", "type": "float", "default": 1.0, "min": 0.01, "max": 4.0},
    {"name": "saturation", "type": "float", "default": 1.0, "min": 0.0, "max": 4.0},
    {"name": "lift", "type": "vec3", "default": [0.0, 0.0, 0.0],
     "min": -1.0, "max": 1.0},
    {"name": "gamma", "type": "vec3", "default": [1.0, 1.0, 1.0],
     "min": 0.01, "max": 10.0},
    {"name": "gain", "type": "vec3", "default": [1.0, 1.0, 1.0],
     "min": 0.0, "max": 10.0},
    {"name": "lut", "type": "file", "default": "",
     "description": "A 3D LUT, a .cube file, applied last; empty: none."}
  ],
  "output": "post",
  "record": {"type": "colour_grade"}
}
@}

@o qde/nodes/vignette.json
@{{
  "id": "vignette",
  "name": "Vignette",
  "category": "post",
  "description": "Darkens the picture towards its corners.",
  "inputs": [
    {"name": "intensity", "type": "float", "default": 0.5, "min": 0.0, "max": 1.0},
    {"name": "radius", "type": "float", "default": 0.5, "min": 0.0, "max": 2.0},
    {"name": "softness", "type": "float", "default": 0.5, "min": 0.01, "max": 2.0}
  ],
  "output": "post",
  "record": {"type": "vignette"}
}
@}

@o qde/nodes/film_grain.json
@{{
  "id": "film_grain",
  "name": "Film grain",
  "category": "post",
  "description": "Grain from a seed: the same seed and time give the same frame.",
  "inputs": [
    {"name": "intensity", "type": "float", "default": 0.08, "min": 0.0, "max": 1.0},
    {"name": "seed", "type": "int", "default": 0, "min": 0},
    {"name": "rate", "type": "float", "default": 24.0, "min": 0.0, "max": 240.0}
  ],
  "output": "post",
  "record": {"type": "film_grain"}
}
@}

\subsection{A look from a \texttt{.cube} file}
\label{sec:cube}

Colourists keep a look as a 3D lookup table, and the \texttt{.cube} format
of Adobe's \emph{Cube LUT Specification}~\cite{adobe-cube} is the one every
grading tool reads and writes. It is text: keywords first,
\texttt{LUT\_3D\_SIZE}~$N$ (2 to 256), optionally \texttt{TITLE},
\texttt{DOMAIN\_MIN} and \texttt{DOMAIN\_MAX} (the input range, $[0,1]$ by
default), then $N^3$ lines of three numbers, the output colour at the
lattice points, red changing fastest, then green, then blue. Lines that
start with \texttt{\#} and empty lines are comments. The colour grade has a
\texttt{file} parameter \texttt{lut}: when it names a file, the table is
applied after lift, gamma and gain. Such a file is made for display-encoded
colour, so the grade encodes with the renderer's $\gamma$, looks the colour
up by trilinear interpolation between the eight lattice points around it
(clamped to the domain), and decodes the result again; what comes out of a
LUT is no brighter than white, which is why it is applied last. A relative
path is read from the current folder.

A bad file is refused with one line that names the file and the line, as
every bad input of QDE is, before anything is drawn: a 1D table, an
unknown keyword, a keyword after the data, a line that is not three
numbers, a size out of range, the wrong number of lines. The reader is a
service of the storage layer; the renderer calls it.

@o qde/storage/cube.py
@{# Tangled from chapters/post-processing.w: edit the chapter, not this file.
"""Read 3D LUTs from .cube files (Adobe Cube LUT Specification 1.0)."""

import math
from pathlib import Path

import numpy as np


class CubeError(ValueError):
    """A .cube file that cannot be read; the message names the file and the line."""


@<Read a 3D LUT from a cube file@>


@<Read the keyword lines of a cube file@>@| CubeError @}

@d Read a 3D LUT from a cube file
@{def read_cube(path):
    """(table (N, N, N, 3) float32 indexed [blue, green, red], domain minimum (3),
    domain maximum (3)) of the .cube file at path; CubeError names file and line."""
    try:
        lines = Path(path).read_text(encoding="utf-8").splitlines()
    except (OSError, UnicodeDecodeError) as error:
        raise CubeError(f"{path}: cannot read the LUT: {error}") from None
    header = {"DOMAIN_MIN": (0.0, 0.0, 0.0), "DOMAIN_MAX": (1.0, 1.0, 1.0)}
    rows = []
    for number, line in enumerate(lines, 1):
        words = line.split()
        if not words or words[0].startswith("#"):
            continue
        place = f"{path}:{number}"
        if words[0][0].isalpha():
            if rows:
                raise CubeError(f"{place}: the keyword {words[0]} after the data")
            _keyword(place, words, line, header)
        else:
            rows.append(_three_numbers(place, words))
    @<Check the size and the domain of a cube file@>
    table = np.array(rows, np.float32).reshape(size, size, size, 3)
    return table, np.array(low, np.float32), np.array(high, np.float32)@| read_cube @}

@d Check the size and the domain of a cube file
@{size = header.get("LUT_3D_SIZE")
if size is None:
    raise CubeError(f"{path}:{len(lines)}: no LUT_3D_SIZE")
if len(rows) != size ** 3:
    raise CubeError(f"{path}:{len(lines)}: LUT_3D_SIZE {size} needs {size ** 3} "
                    f"lines of data, the file has {len(rows)}")
low, high = header["DOMAIN_MIN"], header["DOMAIN_MAX"]
if not all(a < b for a, b in zip(low, high)):
    raise CubeError(f"{path}: DOMAIN_MIN must lie below DOMAIN_MAX in every channel")@}

@d Read the keyword lines of a cube file
@{def _keyword(place, words, line, header):
    keyword = words[0]
    if keyword == "TITLE":
        return
    if keyword == "LUT_1D_SIZE":
        raise CubeError(f"{place}: a 1D LUT; the colour grade reads 3D LUTs only")
    if keyword == "LUT_3D_SIZE":
        if len(words) != 2 or not words[1].isdigit() or not 2 <= int(words[1]) <= 256:
            raise CubeError(f"{place}: expected LUT_3D_SIZE and a whole number from 2 "
                            f"to 256, got {line.strip()!r}")
        header[keyword] = int(words[1])
    elif keyword in ("DOMAIN_MIN", "DOMAIN_MAX"):
        header[keyword] = _three_numbers(place, words[1:])
    else:
        raise CubeError(f"{place}: unknown keyword {keyword!r}")


def _three_numbers(place, words):
    try:
        numbers = tuple(float(word) for word in words)
    except ValueError:
        numbers = ()
    if len(numbers) != 3 or not all(math.isfinite(n) for n in numbers):
        raise CubeError(f"{place}: expected three numbers, got {' '.join(words)!r}")
    return numbers@}

\section{Where in the pipeline}
\label{sec:post-where}

The tracer stores $\operatorname{clamp}(c, 0, 1)^{1/\gamma}$, the display
encoding of the linear colour $c$ (Section~\ref{sec:shading}). The effects
run \emph{before} that encoding, on $c$ itself, unclamped, for three reasons.
Bloom is about light brighter than the display can show: a threshold of
$1.2$ means something only where values above $1$ still exist. Exposure is a
multiplication of light, a vignette the fall-off of light towards the edge
of a lens, grain a variation of the exposure of the film: all three are
products, natural in linear light and wrong after a gamma curve. And the
last step stays what it always was: after the chain, the same
$\operatorname{clamp}(\cdot, 0, 1)^{1/\gamma}$ encodes the result, so a
chain of neutral effects gives the picture without effects (a test checks
this). There is no separate tone-mapping curve: the clamp is the
renderer's tone mapping, and the grade's contrast and gain are the means to
shape highlights before it.

So, when the scene has effects, the renderer asks the tracer for linear
colour (\texttt{render\_linear}) in its own float target, and the chain
draws from there into the caller's framebuffer, ending with the encoding.
The picture without effects stays one argument away,
\texttt{post=False} of \texttt{Renderer.render} and \texttt{draw}, and the
debug views never show effects. The speed and error benchmarks and the
comparison with the reference tracer render scenes without effects, and are
untouched.

\section{The passes}
\label{sec:post-chain}

A \texttt{PostChain} runs the effects of a compiled scene as full-screen
passes of one shader program. Each effect reads the image the previous one
wrote and writes into one of two float targets of the full size, which take
turns; the first reads the tracer's linear colour and the last pass, the
encoding, writes into the framebuffer that was bound when
\texttt{apply} was called. The GLSL of all passes is one text, and which
pass a fragment runs is chosen by one integer, \texttt{post\_pass}. It is
declared as a uniform, but each pass is compiled as a program of its own,
at its first use, with the declaration replaced by a constant: the GLSL
compiler then drops the branches of the other passes; the grade is compiled
twice in this way, with and without the look-up of its LUT
(\texttt{post\_has\_lut}, Section~\ref{sec:cube}). On llvmpipe that
matters: the encoding alone took \postAt{encoding_640}\,ms at
$640\times 360$ with the pass as a constant and
\postAt{encoding_uniform_640}\,ms with the pass as a uniform (the benchmark
of Section~\ref{sec:post-cost} times both; \texttt{specialised=False}
keeps the uniform).

Every pass reads texels with \texttt{texelFetch} at integer positions,
clamped to the image, and does its own bilinear interpolation where it
needs one, instead of leaving it to the texture unit. That costs a few
instructions and buys a definition of every pass in exact arithmetic,
which the numpy reference of Section~\ref{sec:post-reference} repeats
operation for operation.

@o qde/render/post.py
@{# Tangled from chapters/post-processing.w: edit the chapter, not this file.
@<Import for the post-processing passes@>

POST_BODY = (Path(__file__).parent / "post.glsl").read_text()
@<Number the passes@>


class PostChain:
    """Runs a chain of effects over a linear RGBA32F texture into the bound
    framebuffer as full-screen passes, ending with the display encoding.
    specialised: a program per pass with the pass number as a constant (False: one
    program, the number a uniform)."""

    def __init__(self, specialised=True):
        self.specialised = specialised
        self._programs = {}
        self._vertex_array = GL.glGenVertexArrays(1)
        self._images = (FloatTarget(1), FloatTarget(1))
        self._levels = []
        self._luts = {}

    @<Apply the effects and encode into the bound framebuffer@>

    @<Draw one pass from one or two textures@>

    @<Run the passes of the bloom@>

    @<Run the single passes of the grade the vignette and the grain@>

    @<Read and upload the LUTs of the effects@>

    def delete(self):
        """Free the programs, the targets and the vertex array."""
        for program in self._programs.values():
            program.delete()
        for target in (*self._images, *(t for level in self._levels for t in level)):
            target.delete()
        for _, texture, _, _, _ in self._luts.values():
            GL.glDeleteTextures([texture])
        GL.glDeleteVertexArrays(1, [self._vertex_array])@| PostChain POST_BODY @}

@d Number the passes
@{ENCODE, BLOOM_THRESHOLD, BLOOM_DOWNSAMPLE, BLOOM_BLUR, BLOOM_UPSAMPLE, BLOOM_ADD, \
    GRADE, VIGNETTE, GRAIN = range(9)@| ENCODE BLOOM_THRESHOLD BLOOM_DOWNSAMPLE BLOOM_BLUR BLOOM_UPSAMPLE BLOOM_ADD GRADE VIGNETTE GRAIN @}

The destination, framebuffer and viewport, is read before the first pass
binds a target of its own, and bound again for the encoding.

@d Apply the effects and encode into the bound framebuffer
@{def apply(self, texture, width, height, effects, gamma, time):
    """Run effects (records, in order) over the linear colour in texture
    (width x height) and draw the encoded picture into the bound framebuffer."""
    destination = int(GL.glGetIntegerv(GL.GL_DRAW_FRAMEBUFFER_BINDING))
    viewport = [int(v) for v in GL.glGetIntegerv(GL.GL_VIEWPORT)]
    GL.glBindVertexArray(self._vertex_array)
    current = texture
    for index, effect in enumerate(effects):
        target = self._images[index % 2]
        if isinstance(effect, Bloom):
            current = self._bloom(effect, current, target, width, height)
        else:
            target.bind(width, height)
            self._single(effect, current, time, gamma)
            current = target.texture(0)
    GL.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, destination)
    GL.glViewport(*viewport)
    self._pass(ENCODE, current, post_gamma=("float", gamma))@}

A pass binds its source texture to unit 0 and, for the passes that combine
two images, a second one to unit 1; the samplers read texels, so the
textures are set to nearest filtering, without which a texture that has no
mipmaps counts as incomplete and reads black. The pass's uniforms come as
keyword arguments, each a GLSL type and a value; the pass number and the
switch of the look-up are uniforms only of the one program that serves
every pass, and constants of the others.

@d Draw one pass from one or two textures
@{def _pass(self, number, source, other=None, lut=False, **uniforms):
    key = (number, lut) if self.specialised else None
    program = self._programs.get(key)
    if program is None:
        text = POST_BODY.replace("uniform int post_pass;",
                                 f"const int post_pass = {number};")
        text = text.replace("uniform bool post_has_lut;",
                            f"const bool post_has_lut = {str(lut).lower()};")
        program = self._programs[key] = build_program(
            "", "", (), text if self.specialised else POST_BODY)
    for unit, texture in enumerate((source, other)):
        if texture is None:
            continue
        GL.glActiveTexture(GL.GL_TEXTURE0 + unit)
        GL.glBindTexture(GL.GL_TEXTURE_2D, texture)
        for parameter in (GL.GL_TEXTURE_MIN_FILTER, GL.GL_TEXTURE_MAG_FILTER):
            GL.glTexParameteri(GL.GL_TEXTURE_2D, parameter, GL.GL_NEAREST)
    GL.glActiveTexture(GL.GL_TEXTURE0)
    program.set("post_source", "int", 0)
    program.set("post_other", "int", 1)
    program.set("post_lut", "int", 2)
    if not self.specialised:
        program.set("post_pass", "int", number)
        program.set("post_has_lut", "int", int(lut))
    for name, (kind, value) in uniforms.items():
        program.set(name, kind, value)
    GL.glDrawArrays(GL.GL_TRIANGLES, 0, 3)@}

The shader starts with its uniforms and the two ways of reading a texture:
a texel at an integer position, clamped to the edge, and the bilinear
interpolation between the four texels around a point given in texel units,
texel $i$ having its centre at $i + \frac12$.

@o qde/render/post.glsl
@{// Tangled from chapters/post-processing.w: edit the chapter, not this file.
uniform sampler2D post_source;
uniform sampler2D post_other;
uniform int post_pass;
uniform float post_time;
uniform float post_gamma;
@<Declare the uniforms of the effects@>

out vec4 post_colour;

@<Read texels clamped and interpolated@>

@<Bloom the image in GLSL@>

@<Grade the colours in GLSL@>

@<Vignette and grain the image in GLSL@>

@<Choose the pass of the fragment@>
@}

@d Declare the uniforms of the effects
@{uniform float post_threshold;
uniform float post_radius;
uniform vec2 post_direction;
uniform float post_bloom_scale;
uniform float post_exposure;
uniform float post_contrast;
uniform float post_saturation;
uniform vec3 post_lift;
uniform vec3 post_grade_gamma;
uniform vec3 post_gain;
uniform sampler3D post_lut;
uniform bool post_has_lut;
uniform int post_lut_size;
uniform vec3 post_lut_low;
uniform vec3 post_lut_high;
uniform float post_intensity;
uniform float post_vignette_radius;
uniform float post_softness;
uniform int post_seed;
uniform float post_rate;@| post_threshold post_radius post_direction post_bloom_scale post_exposure post_contrast post_saturation post_lift post_grade_gamma post_gain post_lut post_has_lut post_lut_size post_lut_low post_lut_high post_intensity post_vignette_radius post_softness post_seed post_rate @}

@d Read texels clamped and interpolated
@{vec3 post_fetch(sampler2D image, ivec2 at)
{
    return texelFetch(image, clamp(at, ivec2(0), textureSize(image, 0) - 1), 0).rgb;
}

vec3 post_bilinear(sampler2D image, vec2 at)
{
    vec2 q = at - 0.5;
    vec2 corner = floor(q);
    vec2 w = q - corner;
    ivec2 i = ivec2(corner);
    vec3 low = mix(post_fetch(image, i), post_fetch(image, i + ivec2(1, 0)), w.x);
    vec3 high = mix(post_fetch(image, i + ivec2(0, 1)), post_fetch(image, i + ivec2(1, 1)),
                    w.x);
    return mix(low, high, w.y);
}@| post_fetch post_bilinear @}

The fragment's pass is one branch of a chain of tests on the pass number,
which the compiler resolves. The encoding is the tracer's
(Section~\ref{sec:shading}).

@d Choose the pass of the fragment
@{void main()
{
    ivec2 at = ivec2(gl_FragCoord.xy);
    vec3 colour;
    if (post_pass == 0) {
        colour = pow(clamp(post_fetch(post_source, at), 0.0, 1.0), vec3(1.0 / post_gamma));
    } else if (post_pass <= 2) {
        colour = post_downsample(at, post_pass == 1);
    } else if (post_pass == 3) {
        colour = post_blur(at);
    } else if (post_pass <= 5) {
        colour = post_bloom_combine(at, post_pass == 5);
    } else if (post_pass == 6) {
        colour = post_grade(post_fetch(post_source, at));
    } else if (post_pass == 7) {
        colour = post_fetch(post_source, at) * post_vignette(gl_FragCoord.xy);
    } else {
        colour = post_fetch(post_source, at) * post_grain(at);
    }
    post_colour = vec4(colour, 1.0);
}@}

\subsection{Bloom}
\label{sec:bloom}

Bloom makes bright light spill over its surroundings, as the scattering in
a real lens and eye does~\cite{jimenez-bloom}. Its source is the light
above a threshold $\tau$, channel by channel,
\[
  b = \max(c - \tau, 0),
\]
blurred widely and added back: $c' = c + k\,\overline{b}$ with the
intensity $k$. A blur wide enough to glow, a few per cent of the picture,
would cost hundreds of texels per pixel as one kernel. Instead the bright
part is halved in size level by level, a \emph{mip chain} of
$L = 5$ levels, each the $2\times 2$ mean of the level above (sizes
rounded up, the missing last row or column repeating the edge); every
level is blurred by a separable Gaussian of $\sigma$ = \texttt{radius}
texels \emph{of that level}, horizontally and then vertically, with
$2\lceil 3\sigma\rceil + 1$ normalised taps
\[
  w_i = e^{-i^2/2\sigma^2} \Big/ \sum_{j=-\lceil 3\sigma\rceil}^{\lceil 3\sigma\rceil} e^{-j^2/2\sigma^2}.
\]
A texel of level $\ell$ covers $2^\ell$ pixels, so the same $\sigma$ is a
blur of $2^\ell\sigma$ pixels there, at the cost of a blur of $\sigma$:
the five levels together spread light over up to $2^5\cdot 3\sigma$
pixels for about $\frac13$ of the cost of one full-size blur. On the way
back up, from the coarsest level to the finest, each level adds the level
below it, interpolated bilinearly, $a_\ell = \overline{b}_\ell +
\operatorname{up}(a_{\ell+1})$; the finest sum, interpolated to the full
size and divided by $L$, is $\overline{b}$. Light of every scale then
glows with a soft core and a wide halo, the shape that
Jimenez~\cite{jimenez-bloom} builds the same way. The next level is
halved from the \emph{blurred} one, which widens each level's blur a
little more.

@d Run the passes of the bloom
@{def _bloom(self, bloom, source, target, width, height):
    sizes = bloom_sizes(width, height)
    while len(self._levels) < len(sizes):
        self._levels.append((FloatTarget(1), FloatTarget(1)))
    previous, first = source, True
    for (down, across), size in zip(self._levels, sizes):
        down.bind(*size)
        self._pass(BLOOM_THRESHOLD if first else BLOOM_DOWNSAMPLE, previous,
                   post_threshold=("float", bloom.threshold))
        for direction, into, read in (((1, 0), across, down), ((0, 1), down, across)):
            into.bind(*size)
            self._pass(BLOOM_BLUR, read.texture(0), post_radius=("float", bloom.radius),
                       post_direction=("vec2", direction))
        previous, first = down.texture(0), False
    total = self._levels[len(sizes) - 1][0].texture(0)
    for (down, across), size in reversed(list(zip(self._levels, sizes))[:-1]):
        across.bind(*size)
        self._pass(BLOOM_UPSAMPLE, down.texture(0), total)
        total = across.texture(0)
    target.bind(width, height)
    self._pass(BLOOM_ADD, source, total,
               post_bloom_scale=("float", bloom.intensity / len(sizes)))
    return target.texture(0)@}

In GLSL the three kinds of bloom pass are three functions. The direction
of a blur, $(1, 0)$ or $(0, 1)$, comes as a \texttt{vec2}, the kind of
vector \texttt{ShaderProgram.set} sends, and is turned into texel steps.

@d Bloom the image in GLSL
@{vec3 post_downsample(ivec2 at, bool threshold)
{
    vec3 sum = vec3(0.0);
    for (int k = 0; k < 4; ++k) {
        vec3 c = post_fetch(post_source, 2 * at + ivec2(k & 1, k >> 1));
        sum += threshold ? max(c - post_threshold, 0.0) : c;
    }
    return 0.25 * sum;
}

vec3 post_blur(ivec2 at)
{
    int reach = int(ceil(3.0 * post_radius));
    vec3 sum = vec3(0.0);
    float weights = 0.0;
    for (int i = -reach; i <= reach; ++i) {
        float w = exp(-float(i * i) / (2.0 * post_radius * post_radius));
        sum += w * post_fetch(post_source, at + i * ivec2(post_direction));
        weights += w;
    }
    return sum / weights;
}

vec3 post_bloom_combine(ivec2 at, bool last)
{
    vec2 scale = vec2(textureSize(post_other, 0)) / vec2(textureSize(post_source, 0));
    vec3 other = post_bilinear(post_other, gl_FragCoord.xy * scale);
    return post_fetch(post_source, at) + (last ? post_bloom_scale : 1.0) * other;
}@| post_downsample post_blur post_bloom_combine @}

The sizes of the levels are shared with the reference, which must halve the
same way.

\subsection{Colour grading}
\label{sec:grade}

The grade works on linear light in five steps: exposure in stops $e$,
contrast $\kappa$ around the mid grey $m = 0.18$ (a power law, so that
grey stays grey and black black), saturation $s$ around the luminance
$Y = 0.2126r + 0.7152g + 0.0722b$ of Rec.~709~\cite{itu-bt709}, and the lift
$l$, gain $g$ and gamma $\gamma$ of the colourist's three wheels, each a
triple, channel by channel~\cite{asc-cdl}:
\begin{align*}
  c_1 &= 2^{e}\, c, &
  c_2 &= m\,(\max(c_1, 0)/m)^{\kappa}, &
  c_3 &= Y(c_2) + s\,(c_2 - Y(c_2)), \\
  c_4 &= g\,(c_3 + l\,(1 - c_3)), &
  c' &= \max(c_4, 0)^{1/\gamma}.
\end{align*}
Lift raises the blacks and leaves white where it is, gain scales
everything, gamma bends the middle. The defaults $e = 0$, $\kappa = s = 1$,
$l = 0$, $g = \gamma = 1$ change nothing (but negative values, which the
tracer never writes, to zero). Last comes the look-up table of
Section~\ref{sec:cube}, if the grade names one.

@d Grade the colours in GLSL
@{@<Look a colour up in the LUT@>

vec3 post_grade(vec3 c)
{
    c *= exp2(post_exposure);
    c = 0.18 * pow(max(c, 0.0) / 0.18, vec3(post_contrast));
    float luminance = dot(c, vec3(0.2126, 0.7152, 0.0722));
    c = luminance + post_saturation * (c - luminance);
    c = post_gain * (c + post_lift * (1.0 - c));
    c = pow(max(c, 0.0), 1.0 / post_grade_gamma);
    return post_has_lut ? post_look_up(c) : c;
}@| post_grade @}

The look-up reads the eight lattice points around the colour with
\texttt{texelFetch} and interpolates them in the order red, green, blue,
as the reference does.

@d Look a colour up in the LUT
@{vec3 post_lattice(ivec3 i, int r, int g, int b)
{
    return texelFetch(post_lut, i + ivec3(r, g, b), 0).rgb;
}

vec3 post_look_up(vec3 c)
{
    vec3 encoded = pow(clamp(c, 0.0, 1.0), vec3(1.0 / post_gamma));
    vec3 u = clamp((encoded - post_lut_low) / (post_lut_high - post_lut_low), 0.0, 1.0);
    vec3 q = u * float(post_lut_size - 1);
    ivec3 i = min(ivec3(floor(q)), ivec3(post_lut_size - 2));
    vec3 w = q - vec3(i);
    vec3 c00 = mix(post_lattice(i, 0, 0, 0), post_lattice(i, 1, 0, 0), w.x);
    vec3 c10 = mix(post_lattice(i, 0, 1, 0), post_lattice(i, 1, 1, 0), w.x);
    vec3 c01 = mix(post_lattice(i, 0, 0, 1), post_lattice(i, 1, 0, 1), w.x);
    vec3 c11 = mix(post_lattice(i, 0, 1, 1), post_lattice(i, 1, 1, 1), w.x);
    vec3 looked = mix(mix(c00, c10, w.y), mix(c01, c11, w.y), w.z);
    return pow(max(looked, 0.0), vec3(post_gamma));
}@| post_lattice post_look_up @}

\subsection{Vignette and grain}
\label{sec:vignette-grain}

The vignette multiplies by
$1 - k\,\operatorname{smoothstep}(r, r + w, d)$, where $d$ is the distance
of the pixel's centre from the picture's centre as a fraction of the half
diagonal ($d = 1$ in the corners), $k$ the intensity, $r$ the radius where
the darkening begins and $w$ the softness over which it reaches $k$.

Grain multiplies by $\max(1 + k\,n, 0)$ with a noise value $n \in [-1, 1)$
per pixel. Reproducible frames need noise that is a function, not a random
generator: $n$ is computed from the pixel $(x, y)$, the seed and the frame
number $f = \lfloor t\cdot\text{rate}\rfloor$ by nesting an integer hash,
$h = H(x + H(y + H(\text{seed} + H(f))))$ in 32-bit unsigned arithmetic,
with Wellons's \emph{lowbias32} hash~\cite{wellons-hash} as $H$, and $n =
2\lfloor h/2^8\rfloor/2^{24} - 1$. The same seed and scene time give the same
grain on every machine; the grain changes \texttt{rate} times a second, as
the grain of film changes with each frame, and a rate of 0 freezes it. An
integer hash has another merit here: numpy's \texttt{uint32} arithmetic
wraps exactly as GLSL's \texttt{uint} does, so the reference reproduces the
grain bit for bit.

@d Vignette and grain the image in GLSL
@{float post_vignette(vec2 position)
{
    vec2 size = vec2(textureSize(post_source, 0));
    float d = length(position - 0.5 * size) / (0.5 * length(size));
    return 1.0 - post_intensity * smoothstep(post_vignette_radius,
                                             post_vignette_radius + post_softness, d);
}

uint post_hash(uint x)
{
    x ^= x >> 16u;
    x *= 0x7feb352du;
    x ^= x >> 15u;
    x *= 0x846ca68bu;
    x ^= x >> 16u;
    return x;
}

float post_grain(ivec2 at)
{
    uint frame = uint(max(floor(post_time * post_rate), 0.0));
    uint h = post_hash(uint(at.x) + post_hash(uint(at.y)
                       + post_hash(uint(post_seed) + post_hash(frame))));
    float n = float(h >> 8u) * (2.0 / 16777216.0) - 1.0;
    return max(1.0 + post_intensity * n, 0.0);
}@| post_vignette post_hash post_grain @}

The three single-pass effects differ only in their uniforms; the grade
also binds its LUT, if it has one, to texture unit 2.

@d Run the single passes of the grade the vignette and the grain
@{def _single(self, effect, source, time, gamma):
    if isinstance(effect, ColourGrade):
        self._pass(GRADE, source, lut=bool(effect.lut), **self._lut_uniforms(effect.lut),
                   post_gamma=("float", gamma), post_exposure=("float", effect.exposure),
                   post_contrast=("float", effect.contrast),
                   post_saturation=("float", effect.saturation),
                   post_lift=("vec3", effect.lift),
                   post_grade_gamma=("vec3", effect.gamma),
                   post_gain=("vec3", effect.gain))
    elif isinstance(effect, Vignette):
        self._pass(VIGNETTE, source, post_intensity=("float", effect.intensity),
                   post_vignette_radius=("float", effect.radius),
                   post_softness=("float", effect.softness))
    elif isinstance(effect, FilmGrain):
        self._pass(GRAIN, source, post_intensity=("float", effect.intensity),
                   post_seed=("int", effect.seed), post_rate=("float", effect.rate),
                   post_time=("float", time))
    else:
        raise ValueError(f"post-processing: unknown effect {effect!r}")@}

A LUT is read when a scene that names it is set
(\texttt{Renderer.set\_scene} calls \texttt{prepare}), and read again
there when the file has changed since: its modification time and size are
the stamp. Drawing uses the table that was read, so that a file that goes
bad while the view is open is reported at the next edit, not in the
middle of a paint. The table becomes a 3D texture of RGB floats whose
$x$, $y$ and $z$ are red, green and blue, which is the order of the file.

@d Read and upload the LUTs of the effects
@{def prepare(self, effects):
    """Read the LUT of each colour grade among effects, again if its file changed
    since; raises CubeError naming the file and the line of a bad one."""
    for effect in effects:
        if isinstance(effect, ColourGrade) and effect.lut:
            self._read_lut(effect.lut)

def _read_lut(self, path):
    try:
        status = os.stat(path)
    except OSError as error:
        raise CubeError(f"{path}: cannot read the LUT: {error.strerror}") from None
    stamp, known = (status.st_mtime_ns, status.st_size), self._luts.get(path)
    if known is not None and known[0] == stamp:
        return known
    table, low, high = read_cube(path)
    texture = known[1] if known is not None else GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_3D, texture)
    for parameter in (GL.GL_TEXTURE_MIN_FILTER, GL.GL_TEXTURE_MAG_FILTER):
        GL.glTexParameteri(GL.GL_TEXTURE_3D, parameter, GL.GL_NEAREST)
    size = table.shape[0]
    GL.glTexImage3D(GL.GL_TEXTURE_3D, 0, GL.GL_RGB32F, size, size, size, 0, GL.GL_RGB,
                    GL.GL_FLOAT, np.ascontiguousarray(table))
    self._luts[path] = (stamp, texture, low, high, size)
    return self._luts[path]

def _lut_uniforms(self, path):
    if not path:
        return {}
    _, texture, low, high, size = self._luts.get(path) or self._read_lut(path)
    GL.glActiveTexture(GL.GL_TEXTURE2)
    GL.glBindTexture(GL.GL_TEXTURE_3D, texture)
    GL.glActiveTexture(GL.GL_TEXTURE0)
    return {"post_lut_size": ("int", size), "post_lut_low": ("vec3", low),
            "post_lut_high": ("vec3", high)}@}

\section{The reference in numpy}
\label{sec:post-reference}

The reference renderer (Chapter~\ref{chap:reference}) is the oracle of the
GL tracer; \texttt{apply\_effects\_reference} is that of the passes. It
takes the linear colour as the renderer reads it back, row 0 at the top,
and returns the encoded picture. Since GL counts rows from the bottom and
the mip chain pairs rows from there (and the grain hashes GL's pixel
coordinates), the reference turns the image upside down first and back at
the end; in between, every step is the formula of its GL pass in float64.

@o qde/render/post_reference.py
@{# Tangled from chapters/post-processing.w: edit the chapter, not this file.
@<Import for the post-processing reference@>

BLOOM_LEVELS = 5


@<Size the bloom's levels@>


def apply_effects_reference(linear, effects, gamma, time):
    """Effects (records, in order) applied in numpy to a linear image (H, W, >= 3),
    row 0 at the top; returns the display-encoded (H, W, 4) float32 picture."""
    image = np.asarray(linear, np.float64)[::-1, :, :3]
    for effect in effects:
        image = _REFERENCE_EFFECTS[type(effect)](effect, image, time, gamma)
    encoded = np.clip(image, 0.0, 1.0) ** (1.0 / gamma)
    picture = np.ones(image.shape[:2] + (4,), np.float32)
    picture[..., :3] = encoded[::-1]
    return picture


@<Halve blur and interpolate images in numpy@>


@<Bloom the image in numpy@>


@<Grade, vignette and grain the image in numpy@>


_REFERENCE_EFFECTS = {Bloom: _bloom, ColourGrade: _grade, Vignette: _vignette,
                      FilmGrain: _grain}@| apply_effects_reference BLOOM_LEVELS @}

@d Size the bloom's levels
@{def bloom_sizes(width, height):
    """(width, height) of each level of the bloom's mip chain, finest first."""
    sizes = []
    while len(sizes) < BLOOM_LEVELS and (width, height) != (1, 1):
        width, height = -(-width // 2), -(-height // 2)
        sizes.append((width, height))
    return sizes or [(1, 1)]@| bloom_sizes @}

@d Halve blur and interpolate images in numpy
@{def _halve(image):
    rows, columns = image.shape[0] % 2, image.shape[1] % 2
    padded = np.pad(image, ((0, rows), (0, columns), (0, 0)), mode="edge")
    height, width = padded.shape[0] // 2, padded.shape[1] // 2
    return padded.reshape(height, 2, width, 2, 3).mean(axis=(1, 3))


def _blur(image, sigma, axis):
    reach = int(np.ceil(np.float32(3.0) * np.float32(sigma)))
    offsets = np.arange(-reach, reach + 1)
    weights = np.exp(-offsets.astype(np.float64) ** 2 / (2.0 * sigma * sigma))
    count = image.shape[axis]
    total = sum(w * np.take(image, np.clip(np.arange(count) + i, 0, count - 1), axis=axis)
                for i, w in zip(offsets, weights))
    return total / weights.sum()


def _resize(image, height, width):
    for axis, size in ((0, height), (1, width)):
        count = image.shape[axis]
        q = (np.arange(size) + 0.5) * (count / size) - 0.5
        corner = np.floor(q)
        w = (q - corner).reshape([-1 if a == axis else 1 for a in range(3)])
        i = corner.astype(int)
        low = np.take(image, np.clip(i, 0, count - 1), axis=axis)
        high = np.take(image, np.clip(i + 1, 0, count - 1), axis=axis)
        image = low + w * (high - low)
    return image@}

@d Bloom the image in numpy
@{def _bloom(bloom, image, time, gamma):
    levels, previous = [], np.maximum(image - bloom.threshold, 0.0)
    for _ in bloom_sizes(image.shape[1], image.shape[0]):
        level = _blur(_blur(_halve(previous), bloom.radius, 1), bloom.radius, 0)
        levels.append(level)
        previous = level
    total = levels[-1]
    for level in reversed(levels[:-1]):
        total = level + _resize(total, *level.shape[:2])
    return image + bloom.intensity / len(levels) * _resize(total, *image.shape[:2])@}

@d Grade, vignette and grain the image in numpy
@{def _grade(grade, image, time, gamma):
    c = image * 2.0 ** grade.exposure
    c = 0.18 * (np.maximum(c, 0.0) / 0.18) ** grade.contrast
    luminance = (c @@ np.array([0.2126, 0.7152, 0.0722]))[..., None]
    c = luminance + grade.saturation * (c - luminance)
    c = np.asarray(grade.gain) * (c + np.asarray(grade.lift) * (1.0 - c))
    c = np.maximum(c, 0.0) ** (1.0 / np.asarray(grade.gamma))
    return _look_up(read_cube(grade.lut), c, gamma) if grade.lut else c


def _vignette(vignette, image, time, gamma):
    height, width = image.shape[:2]
    y, x = np.mgrid[0:height, 0:width] + 0.5
    d = np.hypot(x - 0.5 * width, y - 0.5 * height) / (0.5 * np.hypot(width, height))
    t = np.clip((d - vignette.radius) / vignette.softness, 0.0, 1.0)
    return image * (1.0 - vignette.intensity * t * t * (3.0 - 2.0 * t))[..., None]


@<Hash the pixels into grain in numpy@>


@<Look colours up in a LUT in numpy@>@}

@d Look colours up in a LUT in numpy
@{def _look_up(lut, c, gamma):
    table, low, high = (np.asarray(part, np.float64) for part in lut)
    size = table.shape[0]
    u = np.clip((np.clip(c, 0.0, 1.0) ** (1.0 / gamma) - low) / (high - low), 0.0, 1.0)
    q = u * (size - 1)
    i = np.minimum(np.floor(q).astype(int), size - 2)
    w = q - i
    red, green, blue = i[..., 0], i[..., 1], i[..., 2]

    def lattice(r, g, b):
        return table[blue + b, green + g, red + r]

    def mix(a, b, weight):
        return a + weight[..., None] * (b - a)
    c00 = mix(lattice(0, 0, 0), lattice(1, 0, 0), w[..., 0])
    c10 = mix(lattice(0, 1, 0), lattice(1, 1, 0), w[..., 0])
    c01 = mix(lattice(0, 0, 1), lattice(1, 0, 1), w[..., 0])
    c11 = mix(lattice(0, 1, 1), lattice(1, 1, 1), w[..., 0])
    looked = mix(mix(c00, c10, w[..., 1]), mix(c01, c11, w[..., 1]), w[..., 2])
    return np.maximum(looked, 0.0) ** gamma@}

@d Hash the pixels into grain in numpy
@{def _hash(x):
    x = x ^ (x >> np.uint32(16))
    x = x * np.uint32(0x7FEB352D)
    x = x ^ (x >> np.uint32(15))
    x = x * np.uint32(0x846CA68B)
    return x ^ (x >> np.uint32(16))


def _grain(grain, image, time, gamma):
    height, width = image.shape[:2]
    frame = max(np.floor(np.float32(time) * np.float32(grain.rate)), 0.0)
    inner = _hash(np.array([grain.seed], np.uint32) + _hash(np.array([frame], np.uint32)))
    y, x = np.mgrid[0:height, 0:width].astype(np.uint32)
    h = _hash(x + _hash(y + inner))
    n = (h >> np.uint32(8)).astype(np.float64) * (2.0 / 16777216.0) - 1.0
    return image * np.maximum(1.0 + grain.intensity * n, 0.0)[..., None]@}


\section{How the effects are tested}
\label{sec:post-tests}

The tests check the claims of this chapter where they are made. The
effects are nodes like others: a project of before this chapter loads with
an empty chain, the chain follows the order of the connections, and an
effect's new value is a matter of uniforms. Each effect, and chains of all
four in two orders, match the numpy reference within $2/255$ on at least
$99.5\,\%$ of the pixels, first on a synthetic HDR image of odd size (values
up to 3, so that the bloom has light above its threshold, and rows and
columns that do not halve evenly), then on the demo as the renderer draws
it. A neutral chain leaves the picture as it was, the grain is reproducible,
the debug views and \texttt{post=False} show no effects, a window's
framebuffer gets the same picture as \texttt{render}, and the command line,
the player and the editor's render view show the picture with the chain. A
LUT matches the reference too, and bad \texttt{.cube} files are refused in
one line.

@o tests/test_post.py
@{# Tangled from chapters/post-processing.w: edit the chapter, not this file.
@<Import for the post-processing tests@>


@<Build scenes and images for the post-processing tests@>


@<Test that effects are nodes of the graph@>


@<Test the definitions of effects and of files@>


@<Test the passes against the reference@>


@<Test what a chain leaves unchanged@>


@<Test the chain in windows and on the command line@>


@<Test the chain in the player and the render view@>


@<Test the LUTs of the colour grade@>


@<Test that bad cube files are refused in one line@>


@<Test that a bad LUT keeps the last scene@>@}

A scene for the tests is the demo's root scene with effects connected to its
output; an image is a float texture filled from numpy, and the GL chain is
run on it into a target and read back.

@d Build scenes and images for the post-processing tests
@{DEMO = Path(qde.__file__).parent / "projects" / "demo.json"


def demo_with(*effects):
    """The demo project with effect nodes (id, values) connected to the root's output."""
    project = load_project(DEMO)
    graph = project.scenes.root.graph
    for identifier, values in effects:
        node = graph.add_node(project.library[identifier], values)
        graph.connect(node.id, graph.sink().id, "post")
    return project


def gl_chain(image, effects, gamma=2.2, time=0.0, specialised=True):
    """The GL chain's encoded picture of a linear image (H, W, 4), row 0 at the top."""
    headless_context()
    height, width = image.shape[:2]
    source, output, chain = FloatTarget(1), FloatTarget(1), PostChain(specialised)
    try:
        source.bind(width, height)
        GL.glBindTexture(GL.GL_TEXTURE_2D, source.texture(0))
        GL.glTexSubImage2D(GL.GL_TEXTURE_2D, 0, 0, 0, width, height, GL.GL_RGBA,
                           GL.GL_FLOAT, np.ascontiguousarray(image[::-1], np.float32))
        output.bind(width, height)
        chain.apply(source.texture(0), width, height, effects, gamma, time)
        return output.read(0)
    finally:
        for owned in (source, output, chain):
            owned.delete()


def hdr_image(height=55, width=97, seed=7):
    """A linear image with smooth gradients, noise and a few spots up to 3."""
    rng = np.random.default_rng(seed)
    y, x = np.mgrid[0:height, 0:width] / np.array([height, width])[:, None, None]
    image = np.ones((height, width, 4))
    image[..., 0], image[..., 1] = x, y
    image[..., 2] = 0.5 + 0.3 * np.sin(9.0 * x * y)
    image[..., :3] += 0.1 * rng.random((height, width, 3))
    for row, column in rng.integers(0, [height, width], size=(6, 2)):
        image[max(row - 2, 0):row + 2, max(column - 2, 0):column + 2, :3] = 3.0
    return image.astype(np.float32)


def agreement(picture, reference):
    """The fraction of pixels whose channels all lie within 2/255 of the reference."""
    return (np.abs(picture - reference)[..., :3].max(axis=-1) <= 2.0 / 255.0).mean()@}

@d Test that effects are nodes of the graph
@{def test_a_project_without_effects_loads_with_an_empty_chain():
    scene = load_project(DEMO).scenes.root
    assert scene.graph.sink().definition.input("post").many
    assert SceneAnimation(scene).at(0.0).effects == ()


def test_the_chain_follows_the_order_of_the_connections():
    project = demo_with(("film_grain", {"seed": 5}), ("bloom", {"radius": 3.0}))
    graph = project.scenes.root.graph
    assert SceneAnimation(project.scenes.root).at(0.0).effects == (
        FilmGrain(seed=5), Bloom(radius=3.0))
    grain = next(c for c in graph.connections_into(graph.sink().id, "post"))
    graph.disconnect(grain)
    graph.connect(grain.source, grain.target, "post")
    assert [type(e) for e in SceneAnimation(project.scenes.root).at(0.0).effects] == [
        Bloom, FilmGrain]


def test_an_effect_value_is_a_uniform_and_can_be_animated():
    project = demo_with(("vignette", {}))
    scene = project.scenes.root
    compiler = SceneCompiler(scene)
    needs = []
    compiler.updated.connect(lambda compiled, need: needs.append(need))
    vignette = scene.graph.connections_into(scene.graph.sink().id, "post")[0].source
    scene.graph.set_value(vignette, "intensity", 0.9)
    assert needs == ["uniforms"] and compiler.compiled.effects == (Vignette(0.9),)
    scene.graph.set_curve(vignette, "radius", 0,
                          Curve((Key(0.0, 0.2, "linear"), Key(2.0, 1.0, "linear"))))
    assert SceneAnimation(scene).at(1.0).effects[0].radius == pytest.approx(0.6)
    compiler.close()@}

The definitions of the effects pass the checks of
Chapter~\ref{chap:node-definitions}, which refuse an effect that makes no
record and a file parameter on a shape.

@d Test the definitions of effects and of files
@{def test_the_node_graph_has_a_colour_for_every_port_type():
    assert set(PORT_COLOURS) == set(PORT_TYPES)


def test_an_effect_node_without_its_record_is_refused_naming_the_file(tmp_path):
    path = tmp_path / "glow.json"
    path.write_text(json.dumps({"id": "glow", "name": "Glow", "category": "post",
                                "description": "", "inputs": [], "output": "post"}))
    with pytest.raises(DefinitionError, match="glow.json.*makes an effect record"):
        load_definition(path)


def test_a_file_is_a_path_of_one_line_and_no_parameter_of_a_shape(tmp_path):
    lut = load_project(DEMO).library["colour_grade"].input("lut")
    assert lut.check("looks/warm.cube") == "looks/warm.cube" and lut.encode("a") == ()
    for bad in ("two\nlines", 3, None):
        with pytest.raises(ValueError, match="a path of one line"):
            lut.check(bad)
    path = tmp_path / "ball.json"
    path.write_text(json.dumps({"id": "ball", "name": "Ball", "category": "primitive",
                                "description": "", "output": "sdf", "distance": "exact",
                                "inputs": [{"name": "skin", "type": "file",
                                            "default": ""}],
                                "glsl": "return vec2(length(p) - 1.0, 0.0);",
                                "numpy": "return vec2(length(p) - 1.0, 0.0)"}))
    with pytest.raises(DefinitionError, match="ball.json: inputs.0..type: a distance"):
        load_definition(path)@}

@d Test the passes against the reference
@{CHAINS = {
    "bloom": (Bloom(threshold=0.9, intensity=0.8, radius=2.5),),
    "grade": (ColourGrade(exposure=-0.4, contrast=1.3, saturation=0.6,
                          lift=(0.03, 0.0, -0.02), gamma=(1.2, 1.0, 0.8),
                          gain=(1.1, 0.9, 1.0)),),
    "vignette": (Vignette(intensity=0.8, radius=0.2, softness=0.7),),
    "grain": (FilmGrain(intensity=0.3, seed=11),),
}
CHAINS["all"] = sum(CHAINS.values(), ())
CHAINS["all reversed"] = CHAINS["all"][::-1]


@@pytest.mark.parametrize("name", CHAINS)
def test_each_effect_and_chain_matches_the_reference(name):
    image = hdr_image()
    picture = gl_chain(image, CHAINS[name], time=0.7)
    reference = apply_effects_reference(image, CHAINS[name], 2.2, 0.7)
    unchanged = apply_effects_reference(image, (), 2.2, 0.7)
    assert np.abs(reference - unchanged).max() > 4.0 / 255.0
    assert agreement(picture, reference) >= 0.995


def test_one_program_for_every_pass_draws_the_same_picture():
    image = hdr_image()
    one_program = gl_chain(image, CHAINS["all"], time=0.7, specialised=False)
    assert np.abs(gl_chain(image, CHAINS["all"], time=0.7) - one_program).max() < 1e-6


def test_the_order_of_a_chain_matters():
    image = hdr_image()
    forward = gl_chain(image, CHAINS["all"])
    assert agreement(forward, gl_chain(image, CHAINS["all reversed"])) < 0.9


def test_the_demo_through_a_chain_matches_the_reference():
    headless_context()
    compiled = SceneAnimation(demo_with(("bloom", {"threshold": 0.8}), ("colour_grade",
                              {"saturation": 1.4}), ("vignette", {})).scenes.root).at(0.0)
    renderer, linear = Renderer(), FloatTarget(2)
    try:
        renderer.set_scene(compiled)
        picture = renderer.render(128, 72).colour
        linear.bind(128, 72)
        renderer.trace(128, 72, linear=True)
        reference = apply_effects_reference(linear.read(0), compiled.effects, 2.2, 0.0)
    finally:
        renderer.delete()
        linear.delete()
    assert agreement(picture, reference) >= 0.995@}

@d Test what a chain leaves unchanged
@{def test_a_neutral_chain_gives_the_picture_without_effects():
    headless_context()
    neutral = demo_with(("bloom", {"intensity": 0.0}), ("colour_grade", {}),
                        ("vignette", {"intensity": 0.0}),
                        ("film_grain", {"intensity": 0.0}))
    renderer = Renderer()
    try:
        renderer.set_scene(SceneAnimation(neutral.scenes.root).at(0.0))
        assert len(renderer.effects()) == 4
        with_chain, without = renderer.render(96, 54), renderer.render(96, 54, post=False)
    finally:
        renderer.delete()
    assert np.abs(with_chain.colour - without.colour).max() < 1e-5
    assert np.array_equal(with_chain.raw, without.raw)


def test_grain_is_the_same_for_the_same_seed_and_frame():
    image = hdr_image(30, 40)
    grain = FilmGrain(intensity=0.5, seed=3, rate=24.0)
    first, again = gl_chain(image, (grain,), time=1.0), gl_chain(image, (grain,), time=1.0)
    assert np.array_equal(first, again)
    other_seed = gl_chain(image, (FilmGrain(0.5, 4, 24.0),), time=1.0)
    next_frame = gl_chain(image, (grain,), time=1.0 + 1.0 / 24.0)
    assert agreement(first, other_seed) < 0.5 and agreement(first, next_frame) < 0.5
    frozen = FilmGrain(0.5, 3, 0.0)
    assert np.array_equal(gl_chain(image, (frozen,), time=0.0),
                          gl_chain(image, (frozen,), time=5.0))


def test_debug_views_and_post_false_show_no_effects():
    headless_context()
    plain = SceneAnimation(load_project(DEMO).scenes.root).at(0.0)
    processed = SceneAnimation(demo_with(("vignette", {"intensity": 1.0}))
                               .scenes.root).at(0.0)
    renderer = Renderer()
    try:
        renderer.set_scene(plain)
        normals = renderer.render(64, 36, view=View("normals"))
        shaded = renderer.render(64, 36)
        assert renderer.set_scene(processed) == "uniforms"
        assert np.array_equal(renderer.render(64, 36, view=View("normals")).colour,
                              normals.colour)
        assert np.array_equal(renderer.render(64, 36, post=False).colour, shaded.colour)
        assert agreement(renderer.render(64, 36).colour, shaded.colour) < 0.9
    finally:
        renderer.delete()@}

A window's framebuffer is stood in for by a target that the test binds,
as a Qt view binds its own; the renderer must find it, however many
targets of its own it binds in between.

@d Test the chain in windows and on the command line
@{def test_a_draw_into_a_bound_framebuffer_gets_the_rendered_picture():
    headless_context()
    compiled = SceneAnimation(demo_with(("bloom", {}), ("film_grain", {}))
                              .scenes.root).at(0.5)
    renderer, window = Renderer(), FloatTarget(1)
    try:
        renderer.set_scene(compiled)
        rendered = renderer.render(80, 45, time=0.5).colour
        window.bind(80, 45)
        renderer.draw(80, 45, time=0.5)
        assert np.array_equal(window.read(0), rendered)
    finally:
        renderer.delete()
        window.delete()


def test_the_command_line_writes_the_picture_through_the_chain(tmp_path):
    project = demo_with(("colour_grade", {"exposure": 1.0}), ("vignette", {}))
    save_project(project, tmp_path / "graded.json")
    assert render_command([str(tmp_path / "graded.json"), "--size", "64x36",
                           "-o", str(tmp_path / "graded.png")]) == 0
    assert render_command([str(DEMO), "--size", "64x36",
                           "-o", str(tmp_path / "plain.png")]) == 0
    graded = np.asarray(Image.open(tmp_path / "graded.png"), np.float64) / 255.0
    plain = np.asarray(Image.open(tmp_path / "plain.png"), np.float64) / 255.0
    renderer = Renderer(constant_parameters=True)
    try:
        renderer.set_scene(SceneAnimation(project.scenes.root).at(0.0))
        expected = renderer.render(64, 36).colour[..., :3]
    finally:
        renderer.delete()
    assert np.abs(graded - expected).max() <= 0.5 / 255.0 + 1e-6
    assert agreement(graded, plain) < 0.9


def test_a_shadertoy_export_names_the_effects_it_leaves_out():
    scene = demo_with(("bloom", {}), ("film_grain", {})).scenes.root
    first = shadertoy_shader(scene, "demo").splitlines()[0]
    assert first == "// This scene's post-processing, left out: Bloom, FilmGrain."
    assert "left out" not in shadertoy_shader(load_project(DEMO).scenes.root,
                                               "demo").splitlines()[0]@}

The player's window and its export, and the editor's render view, draw
through the same renderer, each in its own way.

@d Test the chain in the player and the render view
@{def test_the_player_shows_and_exports_the_film_through_the_chain():
    headless_context()
    film = FilmRenderer(demo_with(("vignette", {"intensity": 1.0})))
    window, plain = FloatTarget(1), Renderer(constant_parameters=True)
    try:
        exported = film.pixels(1.0, 64, 36)
        window.bind(64, 36)
        film.draw(1.0, 64, 36)
        shown = np.clip(np.rint(window.read(0)[..., :3] * 255.0), 0, 255)
        plain.set_scene(film.film.at(1.0)[1])
        unprocessed = plain.render(64, 36, time=1.0, post=False).colour[..., :3]
    finally:
        plain.delete()
        window.delete()
    assert np.array_equal(shown, exported)
    assert exported[0, 0].max() < 0.5 * 255.0 * unprocessed[0, 0].max()


def test_the_render_view_presents_its_finished_image_through_the_chain():
    headless_context()
    compiled = SceneAnimation(demo_with(("bloom", {}), ("vignette", {"intensity": 1.0}))
                              .scenes.root).at(0.0)
    renderer, window = Renderer(), FloatTarget(1)
    progressive = ProgressiveRenderer(renderer, budget=0.02)
    try:
        renderer.set_scene(compiled)
        expected = renderer.render(96, 54).colour
        progressive.start(96, 54)
        while not progressive.refine():
            pass
        window.bind(96, 54)
        progressive.present(int(GL.glGetIntegerv(GL.GL_DRAW_FRAMEBUFFER_BINDING)), 96, 54)
        assert np.abs(window.read(0) - expected).max() < 1e-6
    finally:
        progressive.delete()
        renderer.delete()
        window.delete()@}

A LUT for the tests is written from a function of the lattice point; a
bad file is one line away from a good one.

@d Test the LUTs of the colour grade
@{def write_cube(path, size, colour, head="TITLE \"test\"\nLUT_3D_SIZE {size}\n"):
    """Write a .cube file whose entry at lattice point (r, g, b) is colour(r, g, b)."""
    steps = np.linspace(0.0, 1.0, size)
    rows = [" ".join(f"{v:.6f}" for v in colour(r, g, b))
            for b in steps for g in steps for r in steps]
    path.write_text(head.format(size=size) + "\n".join(rows) + "\n")
    return str(path)


def test_a_lut_matches_the_reference_and_an_identity_lut_changes_nothing(tmp_path):
    image = hdr_image()
    look = write_cube(tmp_path / "look.cube", 9, lambda r, g, b: (g * g, r ** 0.5, 1 - b))
    grade = ColourGrade(exposure=-0.3, saturation=1.2, lut=look)
    reference = apply_effects_reference(image, (grade,), 2.2, 0.0)
    assert agreement(reference, apply_effects_reference(image, (), 2.2, 0.0)) < 0.5
    assert agreement(gl_chain(image, (grade,)), reference) >= 0.995
    same = write_cube(tmp_path / "same.cube", 2, lambda r, g, b: (r, g, b))
    plain = gl_chain(image, (ColourGrade(exposure=-0.3),))
    assert np.abs(gl_chain(image, (ColourGrade(exposure=-0.3, lut=same),))
                  - plain).max() < 1e-5@}

@d Test that bad cube files are refused in one line
@{BAD_CUBES = {
    "LUT_1D_SIZE 4\n": ":1: a 1D LUT",
    "LUT_3D_SIZE 1\n": ":1: expected LUT_3D_SIZE and a whole number from 2",
    "LUT_3D_SIZE 2\nGAMMA 2\n": ":2: unknown keyword 'GAMMA'",
    "LUT_3D_SIZE 2\n0 0 0\nTITLE \"late\"\n": ":3: the keyword TITLE after the data",
    "LUT_3D_SIZE 2\n0 0 zero\n": ":2: expected three numbers, got '0 0 zero'",
    "LUT_3D_SIZE 2\n0 0 0\n1 1 1\n": ":3: LUT_3D_SIZE 2 needs 8 lines of data",
    "# no size\n0 0 0\n": ":2: no LUT_3D_SIZE",
}


@@pytest.mark.parametrize("text", BAD_CUBES)
def test_a_bad_cube_file_is_refused_naming_file_and_line(tmp_path, text):
    path = tmp_path / "bad.cube"
    path.write_text(text)
    with pytest.raises(CubeError) as refusal:
        read_cube(path)
    assert str(refusal.value).startswith(str(path) + BAD_CUBES[text])
    assert "\n" not in str(refusal.value)@}

A bad LUT in a scene is refused when the scene is set, and the renderer
keeps the scene it had; the command line says so in one line.

@d Test that a bad LUT keeps the last scene
@{def test_a_bad_lut_keeps_the_last_scene_and_fails_the_command_in_one_line(
        tmp_path, capsys):
    headless_context()
    bad = tmp_path / "bad.cube"
    bad.write_text("LUT_3D_SIZE 2\n0 0 0\n")
    project = demo_with(("colour_grade", {"lut": str(bad)}))
    renderer = Renderer()
    try:
        renderer.set_scene(SceneAnimation(load_project(DEMO).scenes.root).at(0.0))
        with pytest.raises(CubeError, match="bad.cube:2: LUT_3D_SIZE 2 needs 8"):
            renderer.set_scene(SceneAnimation(project.scenes.root).at(0.0))
        assert renderer.effects() == ()
    finally:
        renderer.delete()
    save_project(project, tmp_path / "bad.json")
    picture = tmp_path / "out.png"
    assert render_command([str(tmp_path / "bad.json"), "-o", str(picture)]) == 1
    error = capsys.readouterr().err
    assert error.count("\n") == 1 and "bad.cube:2:" in error and not picture.exists()@}

\section{Before and after}
\label{sec:post-figure}

Figure~\ref{fig:post} shows the first scene of the demo as \texttt{make pdf}
renders it, at $640\times 360$, without and with the chain
\texttt{DEMO\_CHAIN}: a bloom of the highlights and the bright horizon, a
warm grade with a little more contrast and saturation, a vignette and a
light grain, in this order. The figure is drawn by
\texttt{python -m qde.bench.post\_figure}, which connects the four effect
nodes to the demo's output as a user would and renders both pictures with
the renderer of the command line.

\begin{figure}[ht]
\centering
\IfFileExists{figures/post.png}{\includegraphics[width=\textwidth]{figures/post.png}}{}
\caption{The demo without post-processing (left) and through bloom, colour
grade, vignette and grain (right).}
\label{fig:post}
\end{figure}

@o qde/bench/post_figure.py
@{# Tangled from chapters/post-processing.w: edit the chapter, not this file.
"""python -m qde.bench.post_figure OUT.png: the demo before and after its effect chain."""

@<Import for the post-processing figure@>


def demo_with_chain(chain):
    """The demo project with effect nodes for the records of chain on the root's output."""
    project = load_project(DEMO)
    graph = project.scenes.root.graph
    kinds = {kind: identifier for identifier, kind in EFFECT_TYPES.items()}
    for effect in chain:
        node = graph.add_node(project.library[kinds[type(effect)]],
                              dataclasses.asdict(effect))
        graph.connect(node.id, graph.sink().id, "post")
    return project


def main(argv=None):
    """Write the before-and-after picture to the path given."""
    path = Path((argv or sys.argv[1:])[0])
    headless_context()
    pictures = []
    for project in (load_project(DEMO), demo_with_chain(DEMO_CHAIN)):
        renderer = Renderer(constant_parameters=True)
        renderer.set_scene(SceneAnimation(project.scenes.root).at(0.0))
        colour = renderer.render(*FIGURE_SIZE).colour[..., :3]
        renderer.delete()
        pictures.append(np.clip(np.rint(colour * 255.0), 0, 255).astype(np.uint8))
    gap = np.full((FIGURE_SIZE[1], 8, 3), 255, np.uint8)
    png = io.BytesIO()
    side_by_side = np.concatenate([pictures[0], gap, pictures[1]], axis=1)
    Image.fromarray(side_by_side).save(png, "PNG")
    write_file(path, png.getvalue())


if __name__ == "__main__":
    main()@| demo_with_chain @}

\section{What the effects cost}
\label{sec:post-cost}

\texttt{python -m qde.bench.post} (in \texttt{make bench}, and run by
\texttt{make pdf} when its table is older than the code) times the chain on
\postMachine. The source of every pass is the demo's first scene, traced
once in linear colour at each size; each effect of \texttt{DEMO\_CHAIN} is
run alone, the whole chain once, and the encoding alone (an empty chain,
the pass every chain ends with), each \texttt{PostChain.apply} timed up to
\texttt{glFinish}, in \postRounds{} rounds in turns, together with one
trace of the scene for comparison. The table gives medians; an effect's
cost is the median over the rounds of its chain's time less the
encoding's in the same round (a difference of neighbours, which a slower
stretch of the shared machine disturbs less than a difference of medians),
and its share is that cost over the median trace of the frame. The numbers are
\texttt{build/bench/post.csv}.

\begin{center}
\begin{tabular}{lrrrr}
\toprule
 & \multicolumn{2}{c}{$640\times 360$} & \multicolumn{2}{c}{$1280\times 720$} \\
effect & ms & of a frame & ms & of a frame \\
\midrule
bloom & \postAt{bloom_640} & \postAt{bloom_share_640}\,\% & \postAt{bloom_1280} & \postAt{bloom_share_1280}\,\% \\
colour grade & \postAt{colour_grade_640} & \postAt{colour_grade_share_640}\,\% & \postAt{colour_grade_1280} & \postAt{colour_grade_share_1280}\,\% \\
vignette & \postAt{vignette_640} & \postAt{vignette_share_640}\,\% & \postAt{vignette_1280} & \postAt{vignette_share_1280}\,\% \\
film grain & \postAt{film_grain_640} & \postAt{film_grain_share_640}\,\% & \postAt{film_grain_1280} & \postAt{film_grain_share_1280}\,\% \\
all four & \postAt{all_640} & \postAt{all_share_640}\,\% & \postAt{all_1280} & \postAt{all_share_1280}\,\% \\
\midrule
encoding alone & \postAt{encoding_640} & & \postAt{encoding_1280} & \\
\quad with the pass a uniform & \postAt{encoding_uniform_640} & & \postAt{encoding_uniform_1280} & \\
tracing the frame & \postAt{frame_640} & & \postAt{frame_1280} & \\
\bottomrule
\end{tabular}
\end{center}

The bloom is the effect that costs most: \postAt{bloom_640}\,ms at
$640\times 360$, \postAt{bloom_share_640}\,\% of the time the frame takes
to trace; each of the others is one pass of a few instructions per pixel.
The bloom draws $4L = 20$ passes:
three on each level, one up from each level but the coarsest, and the
full-size one that adds the glow. Apart from that last one, most of the
pixels they draw lie in the first level, a quarter of the picture, whose
two blurs read $2\lceil 3\sigma\rceil + 1$ texels a pixel each. Over the whole chain
the four effects add \postAt{all_share_640}\,\% to a frame at
$640\times 360$ and \postAt{all_share_1280}\,\% at $1280\times 720$:
on llvmpipe, where tracing is slow, post-processing is cheap beside it.
Where a chain costs too much, the bloom is the effect to make smaller
first: fewer levels, or a smaller radius.

@o qde/bench/post.py
@{# Tangled from chapters/post-processing.w: edit the chapter, not this file.
"""python -m qde.bench.post: ms per frame of each post-processing effect at 640x360
and 1280x720 (build/bench/post.csv and post_numbers.tex)."""

@<Import for the post-processing benchmark@>

DEMO = Path(qde.__file__).parent / "projects" / "demo.json"
OUTPUT = Path(qde.__file__).resolve().parent.parent / "bench" / "post.csv"
SIZES, ROUNDS, FIGURE_SIZE = ((640, 360), (1280, 720)), 15, (640, 360)
@<Choose the chain of the demo's figure@>


@<Time the effects in turns at one size@>


@<Measure the effects and write the table@>


if __name__ == "__main__":
    main()@| DEMO_CHAIN FIGURE_SIZE @}

@d Choose the chain of the demo's figure
@{DEMO_CHAIN = (Bloom(threshold=0.75, intensity=1.2, radius=2.5),
              ColourGrade(exposure=0.1, contrast=1.15, saturation=1.25,
                          lift=(0.01, 0.0, -0.01), gamma=(1.0, 1.0, 1.0),
                          gain=(1.06, 1.0, 0.9)),
              Vignette(intensity=0.55, radius=0.45, softness=0.6),
              FilmGrain(intensity=0.05, seed=1, rate=24.0))@}

Within a round every configuration is timed once, and the trace of the
frame once (into the source again, which it leaves as it was), so that a
slower stretch of the shared machine falls on all of them alike. The first
round only warms up: llvmpipe translates a program for each layout of
framebuffer at its first draw into it.

@d Time the effects in turns at one size
@{def _time_at(renderer, chains, size, configurations):
    """{name: [seconds of each round]} for the configurations and the frame's trace."""
    source, output = FloatTarget(2), FloatTarget(1)
    gamma = ShadingOptions().gamma
    source.bind(*size)
    renderer.trace(*size, linear=True)
    times = {name: [] for name in (*configurations, "frame")}
    for round in range(ROUNDS + 1):
        for name, effects in configurations.items():
            output.bind(*size)
            GL.glFinish()
            began = time.perf_counter()
            chain = chains.get(name, chains[""])
            chain.apply(source.texture(0), *size, effects, gamma, 0.0)
            GL.glFinish()
            times[name].append(time.perf_counter() - began)
        source.bind(*size)
        began = time.perf_counter()
        renderer.trace(*size, linear=True)
        GL.glFinish()
        times["frame"].append(time.perf_counter() - began)
    source.delete()
    output.delete()
    return {name: values[1:] for name, values in times.items()}@}

@d Measure the effects and write the table
@{def main():
    """Time each effect of DEMO_CHAIN, the chain and the encoding at both sizes."""
    headless_context()
    renderer = Renderer(constant_parameters=True)
    renderer.set_scene(SceneAnimation(load_project(DEMO).scenes.root).at(0.0))
    chains = {"": PostChain(), "encoding_uniform": PostChain(specialised=False)}
    names = {kind: name for name, kind in EFFECT_TYPES.items()}
    configurations = {"encoding": (), **{names[type(e)]: (e,) for e in DEMO_CHAIN},
                      "all": DEMO_CHAIN, "encoding_uniform": ()}
    rows, numbers = [("width", "height", "chain", "median_ms", "effect_ms",
                      "percent_of_frame")], {}
    for size in SIZES:
        times = _time_at(renderer, chains, size, configurations)
        frame = 1000.0 * statistics.median(times["frame"])
        for name, values in times.items():
            median = 1000.0 * statistics.median(values)
            cost = median
            if name in EFFECT_TYPES or name == "all":
                cost = 1000.0 * statistics.median(
                    [t - e for t, e in zip(values, times["encoding"])])
            share = 100.0 * cost / frame
            rows.append((*size, name, f"{median:.2f}", f"{cost:.2f}", f"{share:.2f}"))
            numbers[f"{name}_{size[0]}"] = f"{cost:.1f}"
            numbers[f"{name}_share_{size[0]}"] = f"{share:.1f}"
    renderer_name = GL.glGetString(GL.GL_RENDERER).decode()
    machine = f"{processor()}, {os.cpu_count()} cores, {renderer_name}"
    _write(rows, numbers, machine)
    for row in rows:
        print(*row, sep="\t")


@<Write the numbers of the post-processing benchmark@>@}

The numbers for the text are \TeX{} definitions, looked up by name as the
player's are (Section~\ref{sec:player-speed}).

@d Write the numbers of the post-processing benchmark
@{def _write(rows, numbers, machine):
    special = {c: "\\" + c for c in "&%$#_{}"}
    lines = [f"\\newcommand{{\\postMachine}}"
             f"{{{''.join(special.get(c, c) for c in machine)}}}",
             f"\\newcommand{{\\postRounds}}{{{ROUNDS}}}",
             "\\newcommand{\\postAt}[1]{\\csname post:#1\\endcsname}"]
    lines += [f"\\expandafter\\def\\csname post:{name}\\endcsname{{{value}}}"
              for name, value in numbers.items()]
    write_file(OUTPUT.with_name("post_numbers.tex"), "\n".join(lines) + "\n")
    write_csv(OUTPUT, [*rows, ("machine", machine)])
    print(f"wrote {OUTPUT}")@}
