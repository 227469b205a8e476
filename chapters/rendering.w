\chapter{Rendering}
\label{chap:rendering}

The compiler of Chapter~\ref{chap:compiler} turns a scene into one GLSL
function, \texttt{qde\_map}, that answers a single question for any point
$p$ of space: how far is the nearest surface, and what is it made of. This
chapter builds everything that turns that answer into a picture. It is the
part of QDE that talks to the graphics card, so it lives in the
technical-services layer as the package \texttt{qde.render}; the domain
above it never imports OpenGL.

The picture is drawn in one full-screen pass. A fragment shader runs once
per pixel: it sends a ray from the camera through the pixel, walks along the
ray by \emph{sphere tracing}~\cite{hart-sphere-tracing} until the map reports a surface,
and shades the point it found with the Phong sum over all lights, soft
shadows, ambient occlusion and fog~\cite{quilez-articles}. The shader is
a fixed template; only the map changes from scene to scene. Everything that
may change without changing the shape of the scene (parameter values,
camera, lights, materials, and the options of the tracer itself) is a
uniform, so that moving a slider re-uploads a few numbers and compiles
nothing.

The same code draws into a window of the editor, into the player, and into
an off-screen float buffer that is read back into numpy. The last case is
what the tests, the benchmarks and the command-line renderer use, and it
needs no window system at all: Section~\ref{sec:headless} opens an OpenGL
context through EGL on Mesa's surfaceless platform. A numpy twin of the
whole tracer (Chapter~\ref{chap:reference}) serves as the oracle that the
GL image is compared with.

\section{A GL context without a window}
\label{sec:headless}

OpenGL needs a \emph{current context} before it can do anything, and
contexts normally come from a window system. EGL~\cite{egl15} separates the
two: a \emph{platform} says where drawing surfaces come from, and Mesa's
surfaceless platform (\texttt{EGL\_PLATFORM\_SURFACELESS\_MESA}) has none at
all, so a context on it can only draw into framebuffer objects. That is all
we need, and it works with no X server and no \texttt{DISPLAY}. Mesa's
llvmpipe driver then runs the shaders on the CPU.

PyOpenGL chooses its platform (GLX, EGL, \dots) once, when it is first
imported, from the environment variable \texttt{PYOPENGL\_PLATFORM}. The
package therefore sets that variable to \texttt{egl} before any of its
modules imports OpenGL, unless the caller has chosen a platform already
(see the package's \texttt{\_\_init\_\_.py} in
Appendix~\ref{sec:render-boilerplate}).

Opening the context takes four EGL calls: get the surfaceless display,
initialise it, choose a configuration, and create an OpenGL 3.3 core-profile
context, which is what the GLSL 330 of the compiler needs. Each failure is
reported as a \texttt{ContextError} that says which step failed, not as a
raw EGL error.

@o qde/render/context.py
@{# Tangled from chapters/rendering.w: edit the chapter, not this file.
@<Import for the context module@>

# EGL_PLATFORM_SURFACELESS_MESA; PyOpenGL 3.1 has no name for it.
SURFACELESS_PLATFORM = 0x31DD


class ContextError(RuntimeError):
    """No OpenGL context could be opened; the message says which step failed."""


class HeadlessContext:
    """An OpenGL 3.3 core-profile context with no window and no X server."""

    def __init__(self):
        @<Open and initialise the surfaceless EGL display@>
        @<Create an OpenGL 3.3 core context on the display@>
        self.make_current()

    @<Make the headless context current@>

    @<Release the headless context@>


@<Share one headless context per process@>
@| ContextError HeadlessContext SURFACELESS_PLATFORM @}

The display comes from \texttt{eglGetPlatformDisplayEXT}, the entry point
that takes a platform; the plain \texttt{eglGetDisplay} would try X11 and
fail without a \texttt{DISPLAY}. If PyOpenGL was imported for another
platform before \texttt{qde.render} (a program that imported
\texttt{OpenGL.GL} first), its GL functions would not reach an EGL context;
that mistake is named instead of surfacing as an obscure EGL error.

@d Open and initialise the surfaceless EGL display
@{if type(platform.PLATFORM).__name__ != "EGLPlatform":
    chosen = type(platform.PLATFORM).__name__
    raise ContextError(f"PyOpenGL was set up for {chosen}, not EGL: import qde.render "
                       "before OpenGL, or set PYOPENGL_PLATFORM=egl")
self._display = EGL.eglGetPlatformDisplayEXT(
    SURFACELESS_PLATFORM, EGL.EGL_DEFAULT_DISPLAY, None)
major, minor = EGL.EGLint(), EGL.EGLint()
try:
    EGL.eglInitialize(self._display, ctypes.pointer(major), ctypes.pointer(minor))
except EGL.EGLError as error:
    raise ContextError(
        "EGL: cannot initialise the surfaceless display "
        f"(is Mesa's libegl-mesa0 installed?): {error.err}") from None@}

A configuration is still required to create a context, although we never
create a surface; any one that can render OpenGL will do. The context
attributes ask for version 3.3 in the core profile.

@d Create an OpenGL 3.3 core context on the display
@{EGL.eglBindAPI(EGL.EGL_OPENGL_API)
wanted = (EGL.EGLint * 5)(EGL.EGL_RENDERABLE_TYPE, EGL.EGL_OPENGL_BIT,
                          EGL.EGL_SURFACE_TYPE, EGL.EGL_PBUFFER_BIT, EGL.EGL_NONE)
config, found = EGL.EGLConfig(), EGL.EGLint()
EGL.eglChooseConfig(self._display, wanted, ctypes.pointer(config), 1,
                    ctypes.pointer(found))
if found.value < 1:
    raise ContextError("EGL: the surfaceless display offers no OpenGL configuration")
version = (EGL.EGLint * 7)(EGL.EGL_CONTEXT_MAJOR_VERSION, 3,
                           EGL.EGL_CONTEXT_MINOR_VERSION, 3,
                           EGL.EGL_CONTEXT_OPENGL_PROFILE_MASK,
                           EGL.EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL.EGL_NONE)
self._context = EGL.eglCreateContext(self._display, config, EGL.EGL_NO_CONTEXT, version)
if self._context == EGL.EGL_NO_CONTEXT:
    raise ContextError("EGL: the driver refused an OpenGL 3.3 core-profile context")@}

A surfaceless context is made current with no draw and no read surface.

@d Make the headless context current
@{def make_current(self):
    """Make this context the current one of the calling thread."""
    EGL.eglMakeCurrent(self._display, EGL.EGL_NO_SURFACE, EGL.EGL_NO_SURFACE,
                       self._context)@}

A thread has one current context at a time, and through the
vendor-neutral GL library that holds across APIs: while the EGL context is
current, a GLX context (a Qt window's) cannot be made current on the same
thread. \texttt{release} leaves the thread with no current context if
the headless one is current (asking EGL to release a context that another
API holds is itself refused); the next \texttt{headless\_context()} makes
it current again.

@d Release the headless context
@{def release(self):
    """If this context is current in the calling thread, leave the thread with none
    (this one stays open)."""
    address = lambda context: ctypes.cast(context, ctypes.c_void_p).value  # noqa: E731
    if address(EGL.eglGetCurrentContext()) == address(self._context):
        EGL.eglMakeCurrent(self._display, EGL.EGL_NO_SURFACE, EGL.EGL_NO_SURFACE,
                           EGL.EGL_NO_CONTEXT)

def close(self):
    """Destroy the context; GL objects made in it are gone with it."""
    EGL.eglMakeCurrent(self._display, EGL.EGL_NO_SURFACE, EGL.EGL_NO_SURFACE,
                       EGL.EGL_NO_CONTEXT)
    EGL.eglDestroyContext(self._display, self._context)@}

Tests, benchmarks and the command line all want ``a context, now'', and
opening one per call would waste time and leak GL objects across contexts.
\texttt{headless\_context} opens one the first time it is asked and makes
the same one current on every later call.

@d Share one headless context per process
@{_shared_context = None


def headless_context():
    """The process's headless context, opened on first use and made current."""
    global _shared_context
    if _shared_context is None:
        _shared_context = HeadlessContext()
    _shared_context.make_current()
    return _shared_context


def release_headless_context():
    """Leave the calling thread without the headless context, if one was opened."""
    if _shared_context is not None:
        _shared_context.release()@| headless_context release_headless_context @}

\section{Off-screen float targets}
\label{sec:targets}

Whatever the renderer draws off screen goes into a framebuffer object whose
colour attachments are \texttt{RGBA32F} textures: four 32-bit floats per
pixel, with no clamping to $[0,1]$ and no rounding to 8 bits. That matters
twice. The raw per-pixel data of Section~\ref{sec:raw-data} (distances,
step counts) are not colours at all, and the comparison with the reference
renderer must not lose the last bit of a colour to quantisation before it is
measured. A \texttt{FloatTarget} owns such a framebuffer with a given number
of attachments, grows or shrinks it to the requested size, and reads an
attachment back into a numpy array.

@o qde/render/target.py
@{# Tangled from chapters/rendering.w: edit the chapter, not this file.
@<Import for the target module@>


class FloatTarget:
    """A framebuffer of RGBA32F colour attachments that can be read back into numpy."""

    def __init__(self, attachments=1):
        self.attachments = attachments
        self.width = self.height = 0
        self._framebuffer = GL.glGenFramebuffers(1)
        self._textures = [GL.glGenTextures(1) for _ in range(attachments)]

    @<Bind the target at a given size@>

    @<Read one attachment of the target back into numpy@>

    def texture(self, attachment=0):
        """The GL texture of attachment `attachment`, for passes that read it."""
        return self._textures[attachment]

    def delete(self):
        """Free the framebuffer and its textures."""
        GL.glDeleteTextures(self._textures)
        GL.glDeleteFramebuffers(1, [self._framebuffer])
@| FloatTarget @}

Binding allocates texture storage only when the size changes, attaches
every texture, and routes fragment output $i$ to attachment $i$ with
\texttt{glDrawBuffers}. The viewport follows the target's size.  A size
beyond what the driver allows, the largest texture and the largest
viewport, is refused with both numbers before anything is allocated
(llvmpipe allows $16384 \times 16384$).

@d Bind the target at a given size
@{def bind(self, width, height):
    """Make this the draw framebuffer, (re)allocating its textures for width x height."""
    largest = min(GL.glGetIntegerv(GL.GL_MAX_TEXTURE_SIZE),
                  *GL.glGetIntegerv(GL.GL_MAX_VIEWPORT_DIMS))
    if not (0 < width <= largest and 0 < height <= largest):
        raise ValueError(f"size {width}x{height}: the driver draws at most "
                         f"{largest}x{largest} pixels")
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, self._framebuffer)
    if (width, height) != (self.width, self.height):
        for index, texture in enumerate(self._textures):
            GL.glBindTexture(GL.GL_TEXTURE_2D, texture)
            GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA32F, width, height, 0,
                            GL.GL_RGBA, GL.GL_FLOAT, None)
            GL.glFramebufferTexture2D(GL.GL_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0 + index,
                                      GL.GL_TEXTURE_2D, texture, 0)
        self.width, self.height = width, height
    GL.glDrawBuffers(self.attachments,
                     [GL.GL_COLOR_ATTACHMENT0 + i for i in range(self.attachments)])
    GL.glViewport(0, 0, width, height)@}

OpenGL numbers rows from the bottom; images are stored from the top. The
read-back flips the rows once, here, so every array that leaves the
renderer has row 0 at the top of the picture.

@d Read one attachment of the target back into numpy
@{def read(self, attachment=0):
    """Attachment `attachment` as a float32 array (height, width, 4), row 0 at the top."""
    GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, self._framebuffer)
    GL.glReadBuffer(GL.GL_COLOR_ATTACHMENT0 + attachment)
    pixels = np.empty((self.height, self.width, 4), np.float32)
    GL.glReadPixels(0, 0, self.width, self.height, GL.GL_RGBA, GL.GL_FLOAT, pixels)
    return pixels[::-1].copy()@}

\section{Shader programs}
\label{sec:programs}

Every program QDE draws with has the same shape: a vertex shader that
covers the screen, and a fragment shader assembled from three parts,
\[
  \text{fragment source} = \text{\#version 330 core} \;\|\; \text{prelude}
  \;\|\; \text{map} \;\|\; \text{body}.
\]
The \emph{prelude} declares what the renderer provides to the map, the
\emph{map} is the compiler's \texttt{glsl} text, and the \emph{body} is
the part that calls \texttt{qde\_map}: the tracer of
Section~\ref{sec:fragment-shader}, or the point sampler of
Section~\ref{sec:sample-map}.

The vertex shader needs no vertex data: three vertices numbered
$0, 1, 2$ by \texttt{gl\_VertexID} are placed at $(-1,-1)$, $(3,-1)$ and
$(-1,3)$, one triangle that contains the whole square $[-1,1]^2$ of the
screen. One triangle instead of two avoids the diagonal seam along which
both triangles of a quad would shade the same pixels twice.

@d Cover the screen with one triangle
@{FULL_SCREEN_VERTEX_SHADER = """#version 330 core
void main()
{
    vec2 corner = vec2(float((gl_VertexID & 1) << 2) - 1.0,
                       float((gl_VertexID & 2) << 1) - 1.0);
    gl_Position = vec4(corner, 0.0, 1.0);
}
"""@| FULL_SCREEN_VERTEX_SHADER @}

\subsection{Errors that name the node}

A program can fail to compile when a node definition carries a broken GLSL
form. The driver's log then names a line of the assembled source, which
means nothing to the person who edited the node. The compiler hands us a
\texttt{source\_map} of triples (first line, last line, node id), 1-based
within its \texttt{glsl}; since we know on which line of the assembled
source the map starts, a driver line $\ell$ inside the map is map line
$\ell - \ell_0 + 1$, and the entry of the source map containing it names
the node. Mesa writes its messages as
\texttt{0:12(5): error: \dots}, string number, line, column; we read the
line number from the first error.

@d Find the node that a compile error comes from
@{_LOG_LINE = re.compile(r"^\d+:(\d+)\(\d+\): (error: .*)$", re.MULTILINE)


def _shader_error(log, first_map_line, map_line_count, source_map):
    """A ShaderError for a driver log, naming the node that the first error lies in."""
    found = _LOG_LINE.search(log)
    if found is None:
        return ShaderError(f"GLSL: {log.strip()}")
    line, message = int(found.group(1)), found.group(2)
    map_line = line - first_map_line + 1
    if not 1 <= map_line <= map_line_count:
        return ShaderError(f"renderer shader line {line}: {message}", line=line)
    node = next((node for first, last, node in source_map if first <= map_line <= last),
                None)
    place = f"node {node!r}" if node is not None else "the map"
    return ShaderError(f"{place} (map line {map_line}): {message}",
                       node_id=node, line=map_line)@}

@d Name the node of a shader that did not build
@{class ShaderError(Exception):
    """A shader did not compile or link. `node_id` names the scene node that the first
    error lies in, `line` the line within the compiler's GLSL (or the renderer's)."""

    def __init__(self, message, node_id=None, line=None):
        super().__init__(message)
        self.node_id = node_id
        self.line = line@| ShaderError @}

\subsection{Building a program}

\texttt{build\_program} assembles the source, compiles both shaders and
links them. It is the function whose cost the compile benchmark reports as
\texttt{gl\_compile\_ms}: everything from the assembled text to a linked
program. (llvmpipe generates the machine code of a shader lazily, at its
first draw; the renderer's first frame after a new program pays for that.)
Every program enables the vote of \texttt{GL\_ARB\_shader\_group\_vote}
where the driver has it: a bounded map (chapter~\ref{chap:bounds}) asks
whether any pixel of a group of pixels run together needs a sub-graph.

@d Build a program from a prelude, a compiled map and a body
@{VOTE = """#extension GL_ARB_shader_group_vote : enable
#ifdef GL_ARB_shader_group_vote
#define QDE_VOTE
#define qde_any(x) anyInvocationARB(x)
#endif
"""


def build_program(prelude, map_glsl, source_map, body):
    """Compile and link the full-screen program `prelude + map_glsl + body`.

    Raises ShaderError naming the node (via the compiler's source_map) whose GLSL the
    first error lies in; no GL object is left behind when it does."""
    head = "#version 330 core\n" + VOTE + prelude + "\n"
    first_map_line = head.count("\n") + 1
    map_text = map_glsl if map_glsl.endswith("\n") else map_glsl + "\n"
    source = head + map_text + body

    def fail(log):
        return _shader_error(log, first_map_line, map_text.count("\n"), source_map)
    @<Compile the two shaders and link them@>
    return ShaderProgram(program, re.findall(r"\buniform\s+\w+\s+(\w+)", source))@| VOTE build_program @}

Shader and program objects are deleted on every path out, so a broken map
leaves nothing behind; the linked program keeps its compiled shaders alive
by itself.

@d Compile the two shaders and link them
@{shaders = []
try:
    for kind, text in ((GL.GL_VERTEX_SHADER, FULL_SCREEN_VERTEX_SHADER),
                       (GL.GL_FRAGMENT_SHADER, source)):
        shader = GL.glCreateShader(kind)
        shaders.append(shader)
        GL.glShaderSource(shader, text)
        GL.glCompileShader(shader)
        if not GL.glGetShaderiv(shader, GL.GL_COMPILE_STATUS):
            raise fail(_text(GL.glGetShaderInfoLog(shader)))
    program = GL.glCreateProgram()
    for shader in shaders:
        GL.glAttachShader(program, shader)
    GL.glLinkProgram(program)
    if not GL.glGetProgramiv(program, GL.GL_LINK_STATUS):
        log = _text(GL.glGetProgramInfoLog(program))
        GL.glDeleteProgram(program)
        raise fail(log)
finally:
    for shader in shaders:
        GL.glDeleteShader(shader)@}

\subsection{Setting uniforms}

A \texttt{ShaderProgram} wraps the linked program and sets uniforms by
name. Locations are looked up once and remembered. A uniform that the
driver optimised away (for example \texttt{qde\_params} in a scene without
parameters, or the light arrays in the sampler) has location $-1$; setting
it is then quietly nothing, because the shader does not depend on it.  A
name that the source does not declare at all is another matter: it is a
misspelling, or a uniform that a change took away, and setting it raises,
so that no test passes with a value that goes nowhere.  The program knows
its declarations from the text it was built from.

@d Set a linked program's uniforms by name
@{class ShaderProgram:
    """A linked GL program; sets uniforms by name and remembers their locations."""

    def __init__(self, program, declared):
        self.program, self.declared = program, frozenset(declared)
        self._locations = {}

    def use(self):
        """Make this the program of the following draws."""
        GL.glUseProgram(self.program)

    def set(self, name, kind, values):
        """Set uniform `name` of GLSL type `kind` ('int', 'float', 'vec2', 'vec3',
        'vec4') from a number or a sequence; a sequence may fill an array uniform."""
        if name not in self.declared:
            raise KeyError(f"the program declares no uniform {name!r}")
        location = self._locations.get(name)
        if location is None:
            location = self._locations[name] = GL.glGetUniformLocation(self.program, name)
        if location < 0:
            return
        @<Send the values to the uniform location@>

    def delete(self):
        """Free the GL program."""
        GL.glDeleteProgram(self.program)@| ShaderProgram @}

The program must be in use while its uniforms are set (we do not rely on
\texttt{glProgramUniform}, which is OpenGL 4.1). Values become a flat
numpy array of the right type; its length divided by the width of the type
is the count of array elements that are set.

@d Send the values to the uniform location
@{width = _UNIFORM_WIDTHS[kind]
array = np.ascontiguousarray(values, np.int32 if kind == "int" else np.float32)
array = array.reshape(-1)
self.use()
if kind == "int":
    GL.glUniform1iv(location, array.size, array)
else:
    _FLOAT_SETTERS[width](location, array.size // width, array)@}

@d Choose the uniform setter by width
@{_UNIFORM_WIDTHS = {"int": 1, "float": 1, "vec2": 2, "vec3": 3, "vec4": 4}
_FLOAT_SETTERS = {1: GL.glUniform1fv, 2: GL.glUniform2fv,
                  3: GL.glUniform3fv, 4: GL.glUniform4fv}@}

The module puts these pieces together.

@o qde/render/program.py
@{# Tangled from chapters/rendering.w: edit the chapter, not this file.
@<Import for the program module@>

@<Cover the screen with one triangle@>


@<Name the node of a shader that did not build@>


@<Set a linked program's uniforms by name@>


@<Choose the uniform setter by width@>


@<Find the node that a compile error comes from@>


@<Build a program from a prelude, a compiled map and a body@>


def _text(log):
    return log.decode(errors="replace") if isinstance(log, bytes) else str(log)
@}

\section{Evaluating the map at points}
\label{sec:sample-map}

The compiler writes every node twice, once in GLSL and once in numpy, and
the two must agree. The only honest test of that runs the GLSL for real:
\texttt{sample\_map} evaluates a compiled scene's \texttt{qde\_map} on the
GPU (here llvmpipe) at $N$ given points and returns the same $(N, 2)$
array of distance and material that the numpy evaluator returns.

The points travel to the shader in an \texttt{RGBA32F} texture, one texel
per point, laid out in rows of 1024; the result comes back in a float
target of the same layout, one fragment per point. The body of the
program is short: fetch the point of this fragment's texel, call the map,
write the result.

@d Sample the map at points
@{_SAMPLE_BODY = """
uniform sampler2D sample_points;
layout(location = 0) out vec4 sample_value;
void main()
{
    vec3 p = texelFetch(sample_points, ivec2(gl_FragCoord.xy), 0).xyz;
    sample_value = vec4(qde_map(p), 0.0, 1.0);
}
"""@}

The points are given in world coordinates, as to \texttt{evaluate}; the
GLSL map takes them relative to the compiled scene's \texttt{origin}
(section~\ref{sec:origin}), so the origin is subtracted, in double
precision, before the points are converted to float32 on the way in. The
GLSL thus sees each point rounded to single precision; for coordinates of
order 1 that is a relative change of about $6\cdot10^{-8}$, well below the
$10^{-5}$ that the compiler's tests ask for. One program is kept per
topology: sampling the same compiled scene again (with other points or
other parameter values) only uploads.

@o qde/render/sampling.py
@{# Tangled from chapters/rendering.w: edit the chapter, not this file.
@<Import for the sampling module@>

_ROW = 1024

@<Sample the map at points@>

_sampler = {"key": None, "program": None, "points": None, "target": None, "vao": None}


def sample_map(compiled, points):
    """Evaluate `compiled`'s GLSL qde_map at `points` (N, 3) on the GPU; returns (N, 2)
    float64: column 0 the signed distance, column 1 the material index, as
    CompiledScene.evaluate does."""
    points = np.asarray(points, np.float64).reshape(-1, 3)
    headless_context()
    @<Build or reuse the sampling program for the compiled topology@>
    @<Upload the points as a float texture, one texel per point@>
    @<Draw one fragment per point and read the values back@>
@| sample_map @}

@d Build or reuse the sampling program for the compiled topology
@{if _sampler["key"] != compiled.topology_key:
    program = build_program("", compiled.glsl, compiled.source_map, _SAMPLE_BODY)
    if _sampler["program"] is not None:
        _sampler["program"].delete()
    _sampler.update(key=compiled.topology_key, program=program)
if _sampler["target"] is None:
    _sampler.update(points=GL.glGenTextures(1), target=FloatTarget(1),
                    vao=GL.glGenVertexArrays(1))
program = _sampler["program"]@}

Unused texels at the end of the last row hold the origin; their results are
cut off after the read-back. The target is bound first, because allocating
its texture changes the texture bound to unit 0. Nearest filtering is not
needed for \texttt{texelFetch}, but a texture without mipmaps must still
not ask for them, or it counts as incomplete.

@d Upload the points as a float texture, one texel per point
@{count = len(points)
width = max(1, min(count, _ROW))
height = max(1, -(-count // width))
target = _sampler["target"]
target.bind(width, height)
texels = np.zeros((height * width, 4), np.float32)
texels[:count, :3] = points - np.asarray(compiled.origin, np.float64)
GL.glActiveTexture(GL.GL_TEXTURE0)
GL.glBindTexture(GL.GL_TEXTURE_2D, _sampler["points"])
GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA32F, width, height, 0,
                GL.GL_RGBA, GL.GL_FLOAT, texels)@}

The read-back flips rows to the top-first order of images, so it is
flipped back here before the texels are unrolled into point order.

@d Draw one fragment per point and read the values back
@{program.use()
program.set("sample_points", "int", 0)
program.set("qde_params", "float", compiled.parameters)
GL.glBindVertexArray(_sampler["vao"])
GL.glDrawArrays(GL.GL_TRIANGLES, 0, 3)
values = target.read(0)[::-1].reshape(-1, 4)[:count, :2]
return values.astype(np.float64)@}

\section{What the renderer can be asked}
\label{sec:options}

A frame depends on the compiled scene and on three groups of settings,
each a small frozen dataclass with defaults, so that a caller names only
what it changes: \texttt{TracingOptions(max\_steps=64)}. All of them reach
the shader as uniforms; none of them triggers a compile. That is a design
decision for the measurements of speed against error, which
sweep hundreds of combinations of tracing options over the same program.

\emph{Tracing options} control the walk along each ray
(Section~\ref{sec:sphere-tracing}): the step budget, the hit threshold
$\varepsilon$ relative to the distance travelled, the distance at which a
ray counts as escaped, the rule and the largest factor $\omega$ of
over-relaxation (QDE's adaptive rule, or Keinert et al.'s fixed one, kept
for comparison), whether a ray
that runs out of steps is resolved by its candidate, the step budget
of each shadow ray, and the step scale $\lambda$ of maps that are not bounds
(Section~\ref{sec:sphere-tracing}). A value outside its meaningful range is refused
with the field named. The defaults are not guesses: Chapter~\ref{chap:speed}
measures speed against error over a grid of these options and chooses
them there.

@d Describe the options of the sphere tracer
@{RELAXATIONS = ("adaptive", "fixed")


@@dataclasses.dataclass(frozen=True)
class TracingOptions:
    """How rays are traced. A hit is where the distance falls below epsilon * t."""

    max_steps: int = 128
    epsilon: float = 1e-4
    max_distance: float = 100.0
    omega: float = 1.6
    relaxation: str = "adaptive"
    best_candidate: bool = True
    shadow_steps: int = 16
    step_scale: float = 1.0

    def __post_init__(self):
        _require(self, "max_steps", self.max_steps >= 1, "at least 1")
        _require(self, "epsilon", 0.0 < self.epsilon < 1.0, "between 0 and 1")
        _require(self, "max_distance", self.max_distance > 0.0, "positive")
        _require(self, "omega", 1.0 <= self.omega < 2.0, "in [1, 2)")
        _require(self, "relaxation", self.relaxation in RELAXATIONS,
                 "one of " + ", ".join(RELAXATIONS))
        _require(self, "shadow_steps", self.shadow_steps >= 0, "0 (no shadows) or more")
        _require(self, "step_scale", 0.0 < self.step_scale <= 1.0, "in (0, 1]")@| TracingOptions RELAXATIONS @}

\emph{Shading options} are the constants of the lighting model of
Section~\ref{sec:shading}: the strength of the ambient term, the softness
$k$ of the penumbra, the strength and sample spacing of ambient occlusion,
the density of the fog, the two colours of the sky (linear RGB), and the
display gamma. A strength of zero turns ambient occlusion off, and the
shader then does not evaluate it at all; zero shadow steps do the same for
shadows. That is how the benchmark measures what each costs.

@d Describe the options of the lighting model
@{@@dataclasses.dataclass(frozen=True)
class ShadingOptions:
    """Constants of the lighting model; colours are linear RGB."""

    ambient: float = 0.25
    shadow_softness: float = 12.0
    occlusion_strength: float = 1.0
    occlusion_step: float = 0.06
    fog_density: float = 0.015
    sky_horizon: tuple = (0.62, 0.70, 0.80)
    sky_zenith: tuple = (0.22, 0.36, 0.62)
    gamma: float = 2.2

    def __post_init__(self):
        _require(self, "shadow_softness", self.shadow_softness > 0.0, "positive")
        _require(self, "occlusion_step", self.occlusion_step > 0.0, "positive")
        _require(self, "gamma", self.gamma > 0.0, "positive")@| ShadingOptions @}

The \emph{view} chooses what a pixel shows (Section~\ref{sec:debug-views}):
the shaded picture, a heat map of the primary step counts, the distance
field on a slice plane $\{p : n\cdot p = c\}$ with contour lines
\texttt{contour\_spacing} apart, the normals, or the shadow factors.

@d Choose what a pixel shows
@{VIEW_KINDS = ("shaded", "steps", "slice", "normals", "shadows")


@@dataclasses.dataclass(frozen=True)
class View:
    """What each pixel shows: 'shaded', 'steps' (heat map), 'slice' (distance on a
    plane), 'normals' or 'shadows' (the shadow factors of the first three lights)."""

    kind: str = "shaded"
    slice_normal: tuple = (0.0, 1.0, 0.0)
    slice_offset: float = 0.0
    contour_spacing: float = 0.25

    def __post_init__(self):
        _require(self, "kind", self.kind in VIEW_KINDS, "one of " + ", ".join(VIEW_KINDS))
        _require(self, "contour_spacing", self.contour_spacing > 0.0, "positive")@| View VIEW_KINDS @}

@d Refuse an option outside its range, naming the field
@{def _require(options, field, valid, expectation):
    if not valid:
        value = getattr(options, field)
        raise ValueError(f"{type(options).__name__}.{field}: "
                         f"expected {expectation}, got {value!r}")@}

@o qde/render/options.py
@{# Tangled from chapters/rendering.w: edit the chapter, not this file.
@<Import for the options module@>


@<Describe the options of the sphere tracer@>


@<Describe the options of the lighting model@>


@<Choose what a pixel shows@>


@<Refuse an option outside its range, naming the field@>
@}

\section{The camera}
\label{sec:camera}

The scene's camera is a position $e$, a target, an up vector and a vertical
field of view $\phi$. The renderer turns it into an orthonormal frame:
\[
  f = \frac{\text{target} - e}{\lVert \text{target} - e \rVert},\qquad
  r = \frac{f \times \text{up}}{\lVert f \times \text{up} \rVert},\qquad
  u = r \times f .
\]
A pixel whose centre lies at window coordinates $(x, y)$ (in pixels, $y$
upwards, of a $W\times H$ image) has the screen coordinates
$s = (2x - W,\; 2y - H)/H$, so $s_y \in [-1, 1]$ and $s_x$ spans the aspect
ratio, and its ray leaves $e$ in the direction
\begin{equation}
  d = \frac{f + \tan(\phi/2)\,(s_x r + s_y u)}{\lVert f + \tan(\phi/2)\,(s_x r + s_y u) \rVert}.
  \label{eq:camera-ray}
\end{equation}
Neighbouring rays near the centre of the image are
$\theta = 2\tan(\phi/2)/H$ radians apart, so a pixel covers a disc of
radius about $\theta t / 2$ at distance $t$: its \emph{footprint}. The
footprint sets the scale below which detail cannot be seen, and the tracer
uses it for the step of the normal estimate, for the offset of shadow rays,
and to accept a candidate.

The frame is computed once per frame in Python, in double precision, and
shared by the GL renderer and the reference renderer, so the two start
their rays identically. A camera that looks at its own position, or whose
up vector is parallel to the view direction, has no frame; it is refused
with the reason.

@d Build the camera frame
@{@@dataclasses.dataclass(frozen=True)
class CameraFrame:
    """The camera as the tracer uses it: eye, orthonormal right, up and forward,
    tan(fov/2) and the angle between neighbouring pixels."""

    eye: np.ndarray
    right: np.ndarray
    up: np.ndarray
    forward: np.ndarray
    tan_half_fov: float
    pixel_angle: float


def camera_frame(camera, height):
    """The CameraFrame of a scene camera for an image `height` pixels high."""
    eye = np.asarray(camera.position, np.float64)
    forward = np.asarray(camera.target, np.float64) - eye
    if np.linalg.norm(forward) < 1e-12:
        raise ValueError("camera: the target is the position; there is no view direction")
    forward /= np.linalg.norm(forward)
    right = np.cross(forward, np.asarray(camera.up, np.float64))
    if np.linalg.norm(right) < 1e-9 * np.linalg.norm(camera.up):
        raise ValueError("camera: the up vector is parallel to the view direction")
    right /= np.linalg.norm(right)
    tan_half_fov = float(np.tan(np.radians(camera.fov_degrees) / 2.0))
    return CameraFrame(eye, right, np.cross(right, forward), forward, tan_half_fov,
                       2.0 * tan_half_fov / height)@| CameraFrame camera_frame @}

@o qde/render/camera.py
@{# Tangled from chapters/rendering.w: edit the chapter, not this file.
@<Import for the camera module@>


@<Build the camera frame@>
@}

\section{The fragment shader}
\label{sec:fragment-shader}

The body of the tracing program is a GLSL file of its own,
\texttt{qde/render/tracer.glsl}, appended to the compiler's map. It calls
the map through one function, so that the scene is evaluated in exactly
one way everywhere:

@d Evaluate the scene's distance
@{float render_distance(vec3 p)
{
    return qde_map(p).x;
}@| render_distance @}

Its names begin with \texttt{render\_}; the compiler's begin with
\texttt{qde\_}, so the two can never clash.  The shader's fragments declare the
functions, uniforms and constants they define, so that the index of
identifiers at the end lists the shader's names as it lists Python's. The file is built from the
pieces of this section:

@o qde/render/tracer.glsl
@{// QDE's sphere tracer, appended to the compiler's qde_map; generated from
// chapters/rendering.w of QDE's literate program.
@<Declare the uniforms of the tracer@>

@<Evaluate the scene's distance@>

@<Find the ray through a pixel@>

@<Choose the relaxation factor for the slope of the distance@>

@<Trace a ray by relaxed sphere tracing@>

@<Estimate the normal by the tetrahedron technique@>

@<Trace the soft shadow towards a light@>

@<Ambient occlusion from five samples along the normal@>

@<Sum the Phong terms over all lights@>

@<Add the sky, fog and gamma@>

@<Draw the debug views@>

@<Shade one pixel@>
@}

\subsection{Uniforms}

Everything the shader needs besides the map arrives as a uniform: the
camera frame, the tracing and shading options, the lights and the
materials. Lights and materials are fixed-size arrays with a count, so
adding a light or a material changes a number, not the program. A point
light is given by its position, a directional one by the unit vector
\emph{towards} the light; both carry their colour already multiplied by
their intensity, the \emph{radiance} $L$.

The largest numbers of lights and materials are the sizes of those arrays,
and the Python side checks a scene against the same numbers before it
draws; each is defined once, in a fragment that both languages include.
The count of materials includes the default material of index 0.

@d Allow this many lights
@{8@}

@d Allow this many materials
@{64@}

@d Declare the uniforms of the tracer
@{const int RENDER_MAX_LIGHTS = @<Allow this many lights@>;
const int RENDER_MAX_MATERIALS = @<Allow this many materials@>;

@<Declare the uniforms of the camera and of the tracing options@>

@<Declare the uniforms of the lights and of the materials@>

@<Declare the uniforms of the shading and of the view@>

layout(location = 0) out vec4 render_colour;
layout(location = 1) out vec4 render_raw;@| RENDER_MAX_LIGHTS RENDER_MAX_MATERIALS @}

The camera arrives as its frame: the eye, three unit vectors and the
tangent of half the vertical field of view; the angle of one pixel sizes
a pixel's cone, for the best-candidate rule and for a ray's footprint. The tracing options follow
\texttt{TracingOptions} field by field.

@d Declare the uniforms of the camera and of the tracing options
@{uniform vec2 render_resolution;
uniform vec3 render_eye;
uniform vec3 render_right;
uniform vec3 render_up;
uniform vec3 render_forward;
uniform float render_tan_half_fov;
uniform float render_pixel_angle;

uniform int render_max_steps;
uniform float render_epsilon;
uniform float render_max_distance;
uniform float render_omega;
uniform int render_fixed_relaxation;
uniform int render_best_candidate;
uniform int render_shadow_steps;
uniform float render_step_scale;@| render_resolution render_eye render_right render_up render_forward render_tan_half_fov render_pixel_angle render_max_steps render_epsilon render_max_distance render_omega render_fixed_relaxation render_best_candidate render_shadow_steps render_step_scale @}

A light is a flag (point or directional), its vector and its radiance; a
material is its colour and its highlight, the specular weight and the
shininess.

@d Declare the uniforms of the lights and of the materials
@{uniform int render_light_count;
uniform int render_light_is_point[RENDER_MAX_LIGHTS];
uniform vec3 render_light_vector[RENDER_MAX_LIGHTS];
uniform vec3 render_light_radiance[RENDER_MAX_LIGHTS];
uniform int render_material_count;
uniform vec3 render_material_colour[RENDER_MAX_MATERIALS];
uniform vec2 render_material_highlight[RENDER_MAX_MATERIALS];@| render_light_count render_light_is_point render_light_vector render_light_radiance render_material_count render_material_colour render_material_highlight @}

The shading options follow \texttt{ShadingOptions};
\texttt{render\_linear} asks for the linear colour instead of the
display encoding, for the post-processing passes of
chapter~\ref{chap:post-processing}; the last three
uniforms choose what the frame shows: the shaded scene or one of the
diagnostic views (steps, a slice with contour lines, normals, shadows).

@d Declare the uniforms of the shading and of the view
@{uniform float render_ambient;
uniform float render_shadow_softness;
uniform float render_occlusion_strength;
uniform float render_occlusion_step;
uniform float render_fog_density;
uniform vec3 render_sky_horizon;
uniform vec3 render_sky_zenith;
uniform float render_gamma;
uniform int render_linear;

uniform int render_view;
uniform vec4 render_slice_plane;
uniform float render_contour_spacing;@| render_ambient render_shadow_softness render_occlusion_strength render_occlusion_step render_fog_density render_sky_horizon render_sky_zenith render_gamma render_linear render_slice_plane render_contour_spacing @}

\subsection{The ray through a pixel}

\texttt{gl\_FragCoord.xy} is the centre of the pixel in window coordinates,
$y$ upwards, exactly the $(x, y)$ of equation~\eqref{eq:camera-ray}.

@d Find the ray through a pixel
@{vec3 render_ray_direction(vec2 pixel_centre)
{
    vec2 s = (2.0 * pixel_centre - render_resolution) / render_resolution.y;
    vec3 across = s.x * render_right + s.y * render_up;
    return normalize(render_forward + render_tan_half_fov * across);
}@| render_ray_direction @}

\subsection{Sphere tracing with over-relaxation}
\label{sec:sphere-tracing}

Let $f$ be the scene's distance and $r(t) = e + t d$ a ray. If $f$ is a
signed distance, or a \emph{bound} of one (it never overestimates,
$\lvert f(p)\rvert \le \operatorname{dist}(p, \text{surface})$), then the
ball of radius $\lvert f(r(t))\rvert$ around $r(t)$ contains no surface, and
the ray can advance by that much without passing one. That is Hart's
sphere tracing~\cite{hart-sphere-tracing}:
\begin{equation}
  t_0 = 0, \qquad t_{i+1} = t_i + f(r(t_i)),
  \label{eq:sphere-tracing}
\end{equation}
stopped with a hit when $f(r(t_i)) \le \varepsilon\, t_i$, and with a miss
when $t_i > t_{\max}$. The threshold grows with $t$ because what matters
is the surface's distance \emph{relative to the pixel's footprint}
$\theta t/2$ (Section~\ref{sec:camera}): with $\varepsilon$ below $\theta/2$
a reported hit lies closer to the surface than a pixel can resolve.
A negative $f$ at $t_0 = 0$ means the camera is inside a solid; the rule
then reports a hit at $t = 0$, and the pixel shows the material it is in.

Near a surface that the ray passes at a grazing angle, the spheres of
equation~\eqref{eq:sphere-tracing} are small and the steps many. Keinert
et al.~\cite{keinert2014} observe that the ray may step further than the
sphere, by a factor $\omega \in [1, 2)$, as long as the sphere at the new
point still overlaps the previous one: then no surface can lie in the gap.
With $r_i = \lvert f(r(t_i))\rvert$ and a relaxed step $s_i = \omega_i
r_i$,
\begin{equation}
  t_{i+1} = t_i + \omega_i\, r_i \quad\text{unless}\quad
  r_i + r_{i+1} < s_i,
  \label{eq:relaxation}
\end{equation}
and when the test fails, the step was unsafe: the tracer goes back to the
plain step from the previous point, $t_{i+1} \leftarrow t_i + r_i$.
(Keinert et al.'s listing steps back by $\omega s_i$, to $t_i + (2\omega -
\omega^2) r_i$, which is also inside the safe ball; going back to $t_i +
r_i$ is the larger safe step and exactly the plain rule.) For a
1-Lipschitz $f$ a relaxed step cannot end deeper inside a solid than
$r_{i+1} \le (\omega_i - 1)r_i$, which is the failing condition $r_i +
r_{i+1} < s_i$ itself (equality aside); a negative distance therefore
reaches the hit test only at the eye.

Keinert et al.\ relax every step by the same $\omega$ and trace the rest
of the ray plainly after the first failure. A fixed factor is too large
where the ray heads into a surface, and every failure costs an evaluation
that is thrown away; it is too small where the ray runs parallel to a
surface, as over a ground plane towards the horizon, where the spheres
would allow almost twice the radius. B\'alint and
Valasek~\cite{balint-valasek2018} adapt the step to the surface instead,
keeping consecutive spheres overlapping. QDE's rule is in that spirit and
derived here from a linear model of the distance along the ray. The last
two samples give its slope,
\begin{equation}
  m_i = \frac{r_i - r_{i-1}}{t_i - t_{i-1}} \in [-1, 1],
  \label{eq:slope}
\end{equation}
(a 1-Lipschitz $f$ changes by at most the distance between the samples),
and if the distance goes on changing at that rate, the next radius is
$r_{i+1} = r_i + m_i\omega_i r_i$, and the spheres overlap as long as
$r_i + r_{i+1} \ge \omega_i r_i$, that is, $\omega_i \le 2/(1 - m_i)$.
The tracer takes a fraction $\beta = 0.95$ of that, bounded by the
option $\omega$ above and by the plain step below:
\begin{equation}
  \omega_i = \min\Bigl(\omega,\; \max\Bigl(1,\; \frac{2\beta}{1 - m_i}\Bigr)\Bigr),
  \qquad m_0 = -1.
  \label{eq:adaptive-relaxation}
\end{equation}
Head-on ($m_i = -1$) that is the plain step, since the sphere of a surface
straight ahead leaves nothing to gain; parallel to a plane ($m_i =
-\sin\alpha$ at an angle $\alpha$) it is nearly $2\beta$, as much as the
spheres allow, if $\omega$ allows it. Under the model the spheres overlap
by $2(1 - \beta)r_i$, a tenth of the radius, which leaves room for a
surface that bends towards the ray before the test of
equation~\eqref{eq:relaxation} fails. When it fails all the same, the plain step follows, and the slope of the next sample is measured
from the last good one; relaxation goes on from there. The first step
knows no slope and assumes the worst, $m_0 = -1$. With $\omega = 1$ every
step is plain, equation~\eqref{eq:sphere-tracing}: the option's value is
the largest factor the tracer may use, not a factor it always uses. The
option \texttt{relaxation="fixed"} restores Keinert et al.'s rule, every
step $\omega r_i$ until the first failure and plain steps after it, so
that Chapter~\ref{chap:speed} can measure what the adaptive rule gains.

\begin{figure}[t]
\centering
\includegraphics[width=0.62\textwidth]{figures/tracing.pdf}
\caption{One ray of the numpy tracer, the same rule as the shader's, in the
plane $z = 0$ of a scene of a long box and a sphere, with the sphere of
every sample (its radius the distance there).  Plain steps creep along
the box; a fixed $\omega$ jumps further, until a relaxed step ends inside
the sphere, fails the overlap test (red) and falls back to the plain step;
the adaptive rule relaxes as far as the slope of the distance allows and
falls back once, at the sphere.  Drawn by \texttt{make pdf}
(\texttt{qde.bench.tracing\_figure}).}
\label{fig:tracing}
\end{figure}

Figure~\ref{fig:tracing} shows the three rules on one ray.  The figure is
drawn from the tracer itself: the reference's \texttt{trace\_rays}
(chapter~\ref{chap:reference}) is given a map that records the points at
which it is evaluated, and a sample that lies behind the one before it
marks that one as a step that failed the test.

@o qde/bench/tracing_figure.py
@{# Tangled from chapters/rendering.w: edit the chapter, not this file.
"""python -m qde.bench.tracing_figure [PATH]: one ray traced plainly, with a fixed
and with the adaptive relaxation, as chapter 'Rendering' shows it
(by default build/figures/tracing.pdf)."""

@<Import for the tracing figure@>

ORIGIN, DIRECTION = np.array([-2.6, 0.0, 0.0]), np.array([1.0, 0.02, 0.0])
RULES = [("plain", TracingOptions(omega=1.0, best_candidate=False)),
         ("fixed $\\omega = 1.9$",
          TracingOptions(omega=1.9, relaxation="fixed", best_candidate=False)),
         ("adaptive, $\\omega \\leq 1.9$", TracingOptions(omega=1.9))]


@<Build the scene of the tracing figure@>


@<Draw one ray's samples and their spheres@>


@<Draw the three rules into the figure's file@>


if __name__ == "__main__":
    sys.exit(main())
@}

@d Draw the three rules into the figure's file
@{def main(arguments=None):
    compiled = box_and_sphere()
    figure, axes = plt.subplots(len(RULES), 1, figsize=(5.0, 5.2))
    for panel, (title, options) in zip(axes, RULES):
        draw_ray(panel, compiled, title, options)
    save_figure(figure, figure_path(arguments, "tracing.pdf"))
    return 0@}

@d Build the scene of the tracing figure
@{def box_and_sphere():
    """A long box under the ray and a sphere ahead of it, compiled."""
    library = NodeLibrary.load()
    scene = SceneGraph().root
    graph = scene.graph
    union = graph.add_node(library["union"], {}).id
    for port, kind, values, offset in (
            ("a", "box", {"half_size": (3.6, 0.4, 1.0)}, (0.6, -0.9, 0.0)),
            ("b", "sphere", {"radius": 0.5}, (3.0, 0.3, 0.0))):
        shape = graph.add_node(library[kind], values).id
        moved = graph.add_node(library["translate"], {"offset": offset}).id
        graph.connect(shape, moved, "shape")
        graph.connect(moved, union, port)
    graph.connect(union, graph.add_node(library["output"]).id, "shape")
    return compile_scene(scene)@}

@d Draw one ray's samples and their spheres
@{def draw_ray(axes, compiled, title, options):
    samples = []

    def recorded(points):
        samples.append(points.copy())
        return compiled.evaluate(points)
    direction = DIRECTION / np.linalg.norm(DIRECTION)
    trace_rays(recorded, ORIGIN, direction[None], options, 1e-3)
    points = np.concatenate(samples)
    radii = np.abs(compiled.evaluate(points)[:, 0])
    failed = np.append(points[1:, 0] < points[:-1, 0], False)
    x, y = np.meshgrid(np.linspace(-2.8, 3.9, 400), np.linspace(-1.2, 1.4, 160))
    grid = np.stack([x.ravel(), y.ravel(), np.zeros(x.size)], axis=1)
    inside = compiled.evaluate(grid)[:, 0].reshape(x.shape) < 0.0
    axes.contourf(x, y, inside, levels=[0.5, 1.5], colors=["0.75"])
    end = ORIGIN + 6.5 * direction
    axes.plot([ORIGIN[0], end[0]], [ORIGIN[1], end[1]], color="0.4", lw=0.6, ls=":")
    for point, radius, bad in zip(points, radii, failed):
        colour = "tab:red" if bad else "tab:blue"
        axes.add_patch(plt.Circle(point[:2], radius, fill=False, lw=0.7, color=colour,
                                  ls="--" if bad else "-"))
        axes.plot(*point[:2], "x" if bad else ".", color=colour, ms=4)
    axes.set_title(f"{title}: {len(points)} evaluations", fontsize=8)
    axes.set_aspect("equal")
    axes.set(xlim=(-2.8, 3.9), ylim=(-1.2, 1.4), xticks=[], yticks=[])@}

All of this needs $f$ to be a bound. A map that changes faster than the
distance, $\lvert f(a) - f(b)\rvert \le L\lVert a - b\rVert$ with $L > 1$,
lets a step of $f$ pass through a surface; Hart's remedy~\cite{hart-sphere-tracing} is
to step by $f/L$ instead. A node that knows its $L$ divides by it itself
(the twisted box of Section~\ref{sec:twisted-box}); for a map whose $L$ is
only known to the user, the option \texttt{step\_scale} $\lambda \in (0, 1]$
makes every step, primary and shadow, $\lambda$ times as long, safe for $L
\le 1/\lambda$: the radii $r_i$ of equations~\eqref{eq:relaxation}
and~\eqref{eq:slope} become $\lambda\lvert f(r(t_i))\rvert$. The hit test
and the candidate still read $f$ itself, so $\lambda$ changes how fast a
ray arrives, not where it counts as arrived. It is also how a reference is
traced that is slow but sure (Chapter~\ref{chap:hard-cases}).

When the step budget runs out before a hit or an escape, the ray is
creeping: along a surface it grazes, or towards a plane it meets at a
grazing angle, where the distance falls by the factor $1 - \omega_i
\sin\alpha$ per step and the ray approaches the hit point geometrically,
never arriving within a budget of a few hundred steps. Keinert et al.\
keep the \emph{best candidate}, the point of smallest relative distance
$f(r(t_i))/t_i$ seen on the ray, and report it. That point can lie far
behind the ray's end: a ray that passed close by a thin rail, went on,
and then spent its budget creeping over the ground towards the horizon
would report the rail, which the ray at the pixel's centre did not meet
(it passed it by more than $\varepsilon t$, and so does the converged
reference). QDE's candidate is instead where the ray was heading when the
budget ran out. With the option \texttt{best\_candidate} on, a ray whose
last sample $t_n$ lies within the pixel's cone,
\[
  f(r(t_n)) < \theta\, t_n,
\]
and whose distance was falling, $m_n < 0$, becomes a hit where the line of
equation~\eqref{eq:slope} through its last two samples reaches zero,
\begin{equation}
  t^\ast = t_n + \frac{r_n}{-m_n},
  \label{eq:candidate}
\end{equation}
if that lies within $t_{\max}$; every other such ray is a miss, as is
every ray that runs out with the option off. For a ray that creeps
towards a plane, $t^\ast$ is the exact hit, and that ray is shown where
the converged reference shows it: at the right distance, under the right
amount of fog (equation~\eqref{eq:fog}), or as sky when the plane lies
beyond $t_{\max}$. For a ray that grazes a curved surface it is the point
of the tangent to the distance, a guess within the pixel's cone. Steps
that failed the overlap test are not candidates.
Keinert et al.'s rule was QDE's first, and the last sample itself its
second; on the scene of thin features of Chapter~\ref{chap:speed} the
first reported rails and wires that rays had passed by, and the second
showed the ground near the horizon too near, under too little fog (the
paragraph ``Where the thin scene failed'' of that chapter).

The tracer returns $t$ and the material at the hit, and counts its steps
(map evaluations) for the raw data.

@d Trace a ray by relaxed sphere tracing
@{float render_trace(vec3 origin, vec3 direction,
                    out bool hit, out float material, out float steps)
{
    float t = 0.0, previous = 0.0, step = 0.0;
    bool relaxing = true;
    float candidate_t = 0.0, candidate_distance = 1e30, candidate_slope = 0.0;
    float candidate_material = 0.0;
    bool escaped = false;
    hit = false;
    material = 0.0;
    steps = 0.0;
    for (int i = 0; i < render_max_steps; ++i) {
        vec2 sample = qde_map(origin + t * direction);
        float d = sample.x;
        steps += 1.0;
        @<Fall back to the plain step when the spheres do not overlap@>
        if (d <= render_epsilon * t) {
            hit = true;
            material = sample.y;
            break;
        }
        float radius = render_step_scale * d;
        float slope = step > 0.0 ? (radius - previous) / step : -1.0;
        @<Remember the last sample as the candidate@>
        previous = radius;
        step = (relaxing ? render_relaxation(slope) : 1.0) * radius;
        t += step;
        if (t > render_max_distance) {
            escaped = true;
            break;
        }
    }
    @<Resolve a ray that ran out of steps by its candidate@>
    return t;
}@| render_trace @}

A relaxed step is one longer than its radius, so the overlap test needs
no flag of its own; under the fixed rule a failure also ends relaxation
for the rest of the ray:

@d Fall back to the plain step when the spheres do not overlap
@{if (step > previous && render_step_scale * abs(d) + previous < step) {
    t += previous - step;
    step = previous;
    relaxing = render_fixed_relaxation == 0;
    continue;
}@}

The factor of equation~\eqref{eq:adaptive-relaxation} is written so that
it needs no division by zero where the distance grows as fast as it can,
$m_i = 1$: the denominator is kept at least $2\beta/\omega$, where the
factor reaches $\omega$ anyway. Under the fixed rule the factor is
$\omega$ itself.

The share $\beta$ is defined once, for the shader here and for the numpy
tracer of chapter~\ref{chap:reference}.

@d Overlap consecutive spheres by this share
@{0.95@}

@d Choose the relaxation factor for the slope of the distance
@{const float render_overlap_share = @<Overlap consecutive spheres by this share@>;

float render_relaxation(float slope)
{
    if (render_fixed_relaxation != 0) {
        return render_omega;
    }
    float fit = 2.0 * render_overlap_share
        / max(1.0 - slope, 2.0 * render_overlap_share / render_omega);
    return max(1.0, fit);
}@| render_relaxation render_overlap_share @}

@d Remember the last sample as the candidate
@{if (t > 0.0) {
    candidate_t = t;
    candidate_distance = d;
    candidate_slope = slope;
    candidate_material = sample.y;
}@}

@d Resolve a ray that ran out of steps by its candidate
@{if (!hit && !escaped && render_best_candidate != 0
        && candidate_distance < render_pixel_angle * candidate_t
        && candidate_slope < 0.0) {
    float reach = candidate_t + render_step_scale * candidate_distance / -candidate_slope;
    if (reach <= render_max_distance) {
        hit = true;
        t = reach;
        material = candidate_material;
    }
}@}

\subsection{Normals}

The normal is the normalised gradient of $f$. Central differences along the
three axes cost six evaluations; the \emph{tetrahedron technique}
\cite{quilez-normals} gets away with four, sampling $f$ at the corners
$k_1 = (1,-1,-1)$, $k_2 = (-1,-1,1)$, $k_3 = (-1,1,-1)$, $k_4 = (1,1,1)$
of a tetrahedron around $p$:
\begin{equation}
  n = \frac{g}{\lVert g \rVert},\qquad g = \sum_{j=1}^{4} k_j\, f(p + h k_j),
  \label{eq:tetrahedron-normal}
\end{equation}
since $\sum_j k_j k_j^{\mathsf T} = 4I$ turns the sum into $4h\nabla f(p)$
up to second-order terms. The step $h$ is tied to the pixel footprint,
$h = \max(\theta t, 10^{-4})$: smaller steps resolve detail that no pixel
shows and amplify the rounding noise of single precision, larger ones blur
edges that a pixel does show. Where the gradient vanishes (inside a
uniform region, at the eye in a solid) $g$ is zero and the normal would be
NaN; the shader then uses $-d$, the direction back to the eye.

@d Estimate the normal by the tetrahedron technique
@{vec3 render_normal(vec3 p, float h, vec3 direction)
{
    const vec3 corners[4] = vec3[4](vec3(1.0, -1.0, -1.0), vec3(-1.0, -1.0, 1.0),
                                    vec3(-1.0, 1.0, -1.0), vec3(1.0, 1.0, 1.0));
    vec3 g = vec3(0.0);
    for (int j = 0; j < 4; ++j) {
        g += corners[j] * render_distance(p + h * corners[j]);
    }
    float length_g = length(g);
    return length_g > 1e-20 ? g / length_g : -direction;
}@| render_normal @}

\subsection{Shading}
\label{sec:shading}

The colour of a hit is the Phong sum~\cite{phong1975} over all lights plus
an ambient term,
\begin{equation}
  c = \rho\, a\, A(n)
    + \sum_{l} \sigma_l\, L_l \Bigl(\rho \max(0, n\cdot \hat l)
    + k_s \max(0, \hat r_l\cdot v)^{\alpha}\Bigr),
  \label{eq:phong}
\end{equation}
with the material's colour $\rho$ (linear RGB), specular weight $k_s$ and
shininess $\alpha$; $\hat l$ the unit vector towards light $l$, $L_l$ its
radiance, $v = -d$ the direction to the eye, $\hat r_l = 2(n\cdot\hat l)n -
\hat l$ the mirrored light direction, $\sigma_l \in [0,1]$ the soft shadow
towards the light and $a \in [0,1]$ the ambient occlusion. The specular
term is only added where the light is in front of the surface. The
ambient light $A(n)$ is the sky seen by the normal, a blend of the
horizon and zenith colours, times the ambient strength:
$A(n) = k_a\,\operatorname{mix}(\text{horizon}, \text{zenith}, \tfrac12 + \tfrac12 n_y)$.

The material index comes from the map as a float and is rounded to the
nearest material. (The 8 lights and 64 materials of the arrays are the
uniforms' limits; Python refuses more, see Section~\ref{sec:uniforms}.)

@d Sum the Phong terms over all lights
@{vec3 render_shade(vec3 p, vec3 n, vec3 direction, float material, float footprint,
                  inout float shadow_steps)
{
    int index = clamp(int(floor(material + 0.5)), 0, render_material_count - 1);
    vec3 albedo = render_material_colour[index];
    vec2 highlight = render_material_highlight[index];
    vec3 sky = mix(render_sky_horizon, render_sky_zenith, 0.5 + 0.5 * n.y);
    vec3 colour = albedo * render_ambient * render_occlusion(p, n) * sky;
    vec3 origin = p + footprint * n;
    for (int l = 0; l < render_light_count; ++l) {
        @<Find the direction and distance of a light@>
        float diffuse = dot(n, towards);
        if (diffuse <= 0.0) {
            continue;
        }
        float shadow = render_soft_shadow(origin, towards, far, footprint, shadow_steps);
        vec3 mirrored = 2.0 * diffuse * n - towards;
        float facing = max(dot(mirrored, -direction), 0.0);
        float specular = highlight.x * pow(facing, highlight.y);
        colour += shadow * render_light_radiance[l] * (albedo * diffuse + specular);
    }
    return colour;
}@| render_shade @}

A directional light is infinitely far; its shadow ray may run to the
escape distance. A point light's shadow ray stops at the light.

@d Find the direction and distance of a light
@{vec3 towards = render_light_vector[l];
float far = render_max_distance;
if (render_light_is_point[l] != 0) {
    towards -= p;
    far = length(towards);
    towards /= max(far, 1e-20);
}@}

\paragraph{Soft shadows.}
A shadow ray from the surface towards a light traces the same distance
field. Besides stopping when it meets an occluder, it can estimate how
\emph{nearly} it met one: at distance $t$ along the shadow ray, an object
$h = f(p + t\hat l)$ away subtends the angle of about $h/t$ seen from the
surface point, and an area light of angular size $1/k$ would be occluded
in proportion. Quilez's penumbra estimate~\cite{quilez-softshadows} takes
the worst case over the ray,
\begin{equation}
  \sigma = S\Bigl(\min\Bigl(1, \min_i \frac{k\, h_i}{t_i}\Bigr)\Bigr),
  \qquad S(x) = x^2 (3 - 2x),
  \label{eq:soft-shadow}
\end{equation}
where the smoothstep $S$ rounds the edge of the penumbra, $k$ is the
softness option (larger $k$, harder shadows), and the steps are sphere-tracing
steps $t_{i+1} = t_i + \max(\lambda h_i, \delta)$ (with the step scale $\lambda$
of Section~\ref{sec:sphere-tracing}) of at least the footprint
$\delta = \max(\theta t_{\text{hit}}, 10^{-4})$ of the normal's step, so that a shadow ray grazing a surface
cannot spend its whole budget on sub-pixel steps. The ray starts at
$t_0 = \delta$ from the point $p + \delta n$ lifted off the surface by one
footprint, so that it does not find the surface it starts on (``shadow
acne''). It stops when the inner minimum has fallen below $10^{-3}$ (in
shadow, to display precision), when it reaches the light, or when the shadow budget
is spent; a ray whose budget runs out keeps the estimate it has reached,
as if nothing further along came near it.

@d Trace the soft shadow towards a light
@{float render_soft_shadow(vec3 origin, vec3 towards, float far, float footprint,
                         inout float steps)
{
    float light = 1.0;
    float t = footprint;
    for (int i = 0; i < render_shadow_steps && t < far; ++i) {
        float h = render_distance(origin + t * towards);
        steps += 1.0;
        light = min(light, render_shadow_softness * h / t);
        if (light < 1e-3) {
            break;
        }
        t += max(render_step_scale * h, footprint);
    }
    light = clamp(light, 0.0, 1.0);
    return light * light * (3.0 - 2.0 * light);
}@| render_soft_shadow @}

\paragraph{Ambient occlusion.}
A point in a crease sees less of the sky. Evans~\cite{evans2006} estimates
by how much from the distance field itself: along the normal, at distances
$i\Delta$, an unobstructed surface has $f(p + i\Delta n) = i\Delta$, and
every bit less is a nearby occluder. Weighting the near samples most,
\begin{equation}
  a = \operatorname{clamp}\Bigl(1 - \frac{\kappa}{\Delta}
      \sum_{i=1}^{5} 2^{-i}\bigl(i\Delta - f(p + i\Delta n)\bigr),\; 0,\; 1\Bigr),
  \label{eq:occlusion}
\end{equation}
with the strength $\kappa$ and spacing $\Delta$ of the shading options
(a point at the bottom of a narrow slit, $f \approx 0$ at every sample,
has $\sum 2^{-i} i \approx 1.78$, so $\kappa \approx 0.6$ makes it black).

@d Ambient occlusion from five samples along the normal
@{float render_occlusion(vec3 p, vec3 n)
{
    if (render_occlusion_strength <= 0.0) {
        return 1.0;
    }
    float occluded = 0.0, weight = 0.5;
    for (int i = 1; i <= 5; ++i) {
        float along = float(i) * render_occlusion_step;
        occluded += weight * (along - render_distance(p + along * n));
        weight *= 0.5;
    }
    float relative = occluded / render_occlusion_step;
    return clamp(1.0 - render_occlusion_strength * relative, 0.0, 1.0);
}@| render_occlusion @}

\paragraph{Sky, fog and gamma.}
A ray that misses shows the sky, from the horizon colour at and below the
horizon to the zenith colour straight up, $\operatorname{mix}(\text{horizon},
\text{zenith}, \max(0, d_y))$. Fog blends a hit into the sky behind it. A homogeneous medium of density
$\beta$ lets $e^{-\beta t}$ of a surface $t$ away through, but the tracer
sees nothing beyond the escape distance $t_{\max}$: a ground plane that
reaches the horizon would end there at a hard edge, with
$e^{-\beta t_{\max}}$ of it still showing ($22\,\%$ for the default
$\beta = 0.015$ and $t_{\max} = 100$), and rays that graze the ground
near that edge decide, by a step more or less, on which side of it they
fall. The renderer therefore rescales the transmittance so that it
reaches zero at $t_{\max}$,
\begin{equation}
  c' = \operatorname{mix}\bigl(\text{sky}(d),\; c,\; T(t)\bigr),\qquad
  T(t) = \operatorname{clamp}\Bigl(\frac{e^{-\beta t} - e^{-\beta t_{\max}}}
         {1 - e^{-\beta t_{\max}}},\; 0,\; 1\Bigr),
  \label{eq:fog}
\end{equation}
so that the scene has faded completely into the sky where the rays end,
and a ray that escapes and one that stops just short of $t_{\max}$ show
the same colour. $T(0) = 1$ and $T$ falls monotonically, everywhere
$1/(1 - e^{-\beta t_{\max}})$ times as fast as the plain exponential
($1.29$ times for the defaults), so the fog looks a little denser. A density of zero turns
the atmosphere off altogether, fade included ($T = 1$): the scene then
ends at $t_{\max}$ as traced, which is what tests that isolate the
shading ask for.
All of this happens in linear RGB; the stored colour is
$\operatorname{clamp}(c', 0, 1)^{1/\gamma}$, the display encoding, or, when
post-processing follows, $c'$ itself, unclamped.

@d Add the sky, fog and gamma
@{vec3 render_sky(vec3 direction)
{
    return mix(render_sky_horizon, render_sky_zenith, max(direction.y, 0.0));
}

vec3 render_fog(vec3 colour, vec3 direction, float t)
{
    float through = 1.0;
    if (render_fog_density > 0.0) {
        float far = exp(-render_fog_density * render_max_distance);
        through = clamp((exp(-render_fog_density * t) - far) / (1.0 - far), 0.0, 1.0);
    }
    return mix(render_sky(direction), colour, through);
}

vec3 render_encode(vec3 linear)
{
    if (render_linear == 1) {
        return linear;
    }
    return pow(clamp(linear, 0.0, 1.0), vec3(1.0 / render_gamma));
}@| render_sky render_fog render_encode @}

\subsection{Debug views}
\label{sec:debug-views}

Four views show what the tracer does rather than what the scene looks
like. The \emph{step heat map} colours each pixel by its primary step count
$n$ as a fraction $x = n/n_{\max}$ of the budget, from blue (few) through
green to red (the whole budget): $(x,\; 4x(1-x),\; 1-x)$, so the red channel
is exactly $x$. The \emph{distance slice} intersects the ray with the plane
$n\cdot p = c$ and shows $f$ there: orange outside, blue inside, darker
near the surface, with contour lines every \texttt{contour\_spacing} and a
white line on the surface itself~\cite{quilez-articles}. The
\emph{normal view} shows $\tfrac12 + \tfrac12 n$ at hits and black
elsewhere. The \emph{shadow view} shows, at hits, the soft-shadow factors
$\sigma_l$ of equation~\eqref{eq:soft-shadow} that the Phong sum would use
for the first three lights, in the red, green and blue channels: $1$ where
a light is unobstructed, $0$ in full shadow and where the light is behind
the surface, which casts no shadow ray; misses are black. It is how the
test of shadow acne reads the shadows themselves rather than guessing
them from colours (Chapter~\ref{chap:hard-cases}). None of the views is
gamma-encoded: they are data, not pictures.

@d Draw the debug views
@{vec3 render_heat(float x)
{
    return vec3(x, 4.0 * x * (1.0 - x), 1.0 - x);
}

vec3 render_slice(vec3 direction)
{
    float facing = dot(render_slice_plane.xyz, direction);
    float t = (render_slice_plane.w - dot(render_slice_plane.xyz, render_eye)) / facing;
    if (abs(facing) < 1e-6 || t < 0.0 || t > render_max_distance) {
        return render_sky(direction);
    }
    float d = render_distance(render_eye + t * direction);
    vec3 colour = d > 0.0 ? vec3(0.90, 0.60, 0.30) : vec3(0.40, 0.70, 0.85);
    colour *= 1.0 - exp(-4.0 * abs(d));
    colour *= 0.8 + 0.2 * cos(6.2831853 * d / render_contour_spacing);
    float line = 1.5 * render_pixel_angle * t;
    return mix(colour, vec3(1.0), 1.0 - smoothstep(0.0, line, abs(d)));
}

vec3 render_shadow_factors(vec3 p, vec3 n, float footprint, inout float shadow_steps)
{
    vec3 factors = vec3(0.0);
    vec3 origin = p + footprint * n;
    for (int l = 0; l < min(render_light_count, 3); ++l) {
        @<Find the direction and distance of a light@>
        if (dot(n, towards) > 0.0) {
            factors[l] = render_soft_shadow(origin, towards, far, footprint, shadow_steps);
        }
    }
    return factors;
}@| render_heat render_slice render_shadow_factors @}

\subsection{One pixel}
\label{sec:raw-data}

\texttt{main} traces the pixel's ray, shades or visualises what it found,
and writes two outputs: the colour into attachment 0 and the \emph{raw
data} into attachment 1, four floats that tests and benchmarks read back:
the hit flag (1 or 0), the distance $t$ at which the ray stopped, the
number of primary steps, and the number of shadow steps summed over all
lights. The views are numbered in the order of \texttt{VIEW\_KINDS}.

@d Shade one pixel
@{void main()
{
    vec3 direction = render_ray_direction(gl_FragCoord.xy);
    bool hit;
    float material, steps, shadow_steps = 0.0;
    float t = render_trace(render_eye, direction, hit, material, steps);
    vec3 colour;
    if (render_view == 1) {
        colour = render_heat(steps / float(render_max_steps));
    } else if (render_view == 2) {
        colour = render_slice(direction);
    } else if (!hit) {
        colour = render_view >= 3 ? vec3(0.0) : render_encode(render_sky(direction));
    } else {
        vec3 p = render_eye + t * direction;
        float footprint = max(render_pixel_angle * t, 1e-4);
        vec3 n = render_normal(p, footprint, direction);
        if (render_view == 3) {
            colour = 0.5 + 0.5 * n;
        } else if (render_view == 4) {
            colour = render_shadow_factors(p, n, footprint, shadow_steps);
        } else {
            vec3 lit = render_shade(p, n, direction, material, footprint, shadow_steps);
            colour = render_encode(render_fog(lit, direction, t));
        }
    }
    render_colour = vec4(colour, 1.0);
    render_raw = vec4(hit ? 1.0 : 0.0, t, steps, shadow_steps);
}@}

\subsection{Count the copies of the map}
\label{sec:compile-map-once}

A program is compiled as one function.  Mesa's GLSL compiler inlines every
call, and llvmpipe generates the machine code of the whole of
\texttt{main} when the program first draws
(Section~\ref{sec:compile-benchmark}).  Every place that calls the map
therefore costs a copy of the map's code, and a loop of constant length
that the compiler unrolls costs a copy per iteration.  The tracer calls the
map from six places: the trace, the normal's loop over four corners, the
soft shadow (from the Phong sum and, a second time, from the shadow view),
the occlusion's loop over five steps and the slice, up to thirteen copies
once unrolled.

The compile benchmark measures what that costs: besides the tracer, it
builds and draws the \emph{map alone}, a program whose \texttt{main} calls
the map once and does nothing else.  For the graph of 500 reachable nodes,
with its parameters as constants as the player compiles them, the tracer
took \compileAt{1000}{constant}~ms and the map alone
\compileAt{1000}{mapconstant}~ms; with uniform parameters, which a program
takes for values that change without a recompile, \compileAt{1000}{uniform}~ms and
\compileAt{1000}{mapuniform}~ms.  The demo's program goes from a topology
edit to its first $640\times360$ frame read back in
\compileAt{edit}{topology_edit_demo_ms}~ms, of which one frame of the same
program takes \compileAt{edit}{demo_frame_ms}~ms.

Fewer calls were tried, side by side with this tracer and interleaved, on
the benchmark's scenes and the demo.  Each drew the same images to the bit
in every view of every bundled scene.  The forms are gone, so no
benchmark repeats these measurements, and they are given without figures:
\begin{itemize}
\item \emph{Three calls}: the trace; one loop, whose length depends on the
  pixel, for the normal's corners, the occlusion's steps and the slice's
  single sample; and the shadow ray, in one loop over the lights for the
  shaded and the shadow view.  It built the program with constant
  parameters clearly faster, but with uniform parameters slower, and with
  constants it cost the demo a clear part of its frame rate, in every run:
  the corners and steps, unrolled, run faster than a loop that chooses its
  point at every iteration.
\item \emph{One call for everything.}  A tracer whose \texttt{main} is a
  single loop that evaluates the map once per iteration, at a point that a
  small state machine chooses (trace, corners, occlusion steps, a shadow
  ray per light, slice), compiled fastest of all, with constants and with
  uniforms.  But llvmpipe runs a shader on a vector of pixels and executes
  every branch that one of them takes, under a mask: each iteration paid
  for the bookkeeping of every phase, the choice of the next light
  included, and a frame of the demo took several times as long.  A second
  loop for everything after the trace was still markedly slower.
\item \emph{LLVM without its optimisation passes}
  (\texttt{GALLIVM\_PERF=nopt}~\cite{mesa-envvars}) saved little: the time
  goes into code generation, not into those passes.
\end{itemize}
The frame rate is what the user sees all the time, the compile time only
after an edit of the graph's shape, and the speed chapters ask for frame
rate first; so the tracer keeps its six calls, and a topology edit of a
large scene is left to the other levers: a program cache, so that a shape
seen before is not compiled again, Mesa's disk cache across processes
(Section~\ref{sec:compile-benchmark}), and a cheaper map.  Where the time
of one copy goes: a profile of the driver (\texttt{perf}) puts LLVM's
instruction scheduler at the top, comparing memory operations in pairs
(\texttt{MachineInstr::mayAlias}), above its register allocator; the map is
one long block of code with many values live at once.  The compiler's
union of a long chain evaluates all its children before it combines any,
so that all of their results are live together; evaluating each child just
before it is combined made one copy clearly faster to compile in an
experiment.  That belongs to the compiler's emitter, and is left to it.

\section{The renderer}
\label{sec:renderer}

A \texttt{Renderer} holds the compiled scene it draws and the tracing
programs it has built for it. It works in whatever GL context is current when it is made and
used: the headless one of Section~\ref{sec:headless}, or the editor's
Qt context (PyOpenGL's EGL platform calls the GL of a GLX context too, as
both go through the same vendor-neutral library; a test draws into a Qt
window). Its public surface is small:
\texttt{set\_scene} to show a (re)compiled scene, \texttt{draw} to draw a
frame into the framebuffer the caller has bound (a window's), and
\texttt{render} to draw into its own float target and read the result back
as a \texttt{Frame}. It counts the programs it has built in
\texttt{compile\_count}, which is how the tests check that a parameter
change compiles nothing. What it compiles in as constants, the values and
the options, are its two switches (sections~\ref{sec:constant-parameters}
and~\ref{sec:constant-options}).

@o qde/render/renderer.py
@{# Tangled from chapters/rendering.w: edit the chapter, not this file.
@<Import for the renderer module@>

TRACER_BODY = (Path(__file__).parent / "tracer.glsl").read_text()
@<Give the map its prelude@>


@<Build the tracing program for a compiled scene@>


@<Compile the parameter values into the map as constants@>


@<Compile the options of a frame into the tracer as constants@>


@<Keep the programs of the latest keys@>


class Renderer:
    """Draws compiled scenes by sphere tracing in the current GL context. With
    constant_parameters, parameter values other than the live slots are compiled into
    the program (faster frames; a change of such a value needs another program); with
    constant_options, so are the uniforms of CONSTANT_OPTIONS (options, view, count
    and kinds of the lights), or those it names when it is a set of names."""

    def __init__(self, constant_parameters=False, constant_options=True,
                 cache_size=PROGRAM_CACHE_SIZE):
        self.constant_parameters = constant_parameters
        self.constant_options = bool(constant_options)
        self._constant_names = (CONSTANT_OPTIONS if constant_options is True
                                else frozenset(constant_options or ()))
        self.compile_count = 0
        self._programs = ProgramCache(cache_size)
        self._program = self._key = None
        self._options = (TracingOptions(), ShadingOptions(), View())
        self._scene = None
        self._vertex_array = GL.glGenVertexArrays(1)
        self._target = None
        self._post = self._output = None

    @<Show a compiled scene, recompiling only when its topology changed@>

    @<Find or build the program of a scene and its constants@>

    @<Draw a frame into the bound framebuffer@>

    @<Render a frame off screen and read it back@>

    @<Trace the scene into the bound framebuffer@>

    @<Run the effect chain of the scene into the bound framebuffer@>

    @<Release the renderer's GL objects@>


@<Gather the uniforms of a frame@>
@| Renderer TRACER_BODY @}

\subsection{Values change, programs stay}

The compiler promises that two compiled scenes have equal
\texttt{topology\_key}s exactly when their GLSL is equal. A new compiled
scene with the key of the current one differs only in values (parameters,
camera, lights, materials); where those are uniforms, the renderer keeps
its program and the next frame uploads the new values. A program's key is
the topology key and whatever else the renderer compiled into its text:
the constant parameter values and the live slots, and the constant options
of the last frame drawn (section~\ref{sec:constant-options}). Only a new
key needs another program, which the renderer takes from its cache of
recent programs or builds. Files that the scene's effects read, the LUT of a colour
grade (Section~\ref{sec:cube}), are read first, in either case; a bad one
raises a \texttt{CubeError} naming the file and the line. If the build
fails, \texttt{build\_program} has raised a
\texttt{ShaderError} naming the node (Section~\ref{sec:programs}). Either
comes before anything was replaced, so the renderer still holds the last good program
and scene, and keeps drawing them: the editor shows the error next to the
last good image instead of a black window.

@d Show a compiled scene, recompiling only when its topology changed
@{def set_scene(self, compiled):
    """Draw `compiled` from the next frame on. Returns 'uniforms' when the current
    program draws it (nothing is compiled), 'cached' when a program kept from before
    does, 'program' when a new one was built. Raises ShaderError when the new program
    does not compile, CubeError when a LUT of its effects cannot be read; the last
    good scene and program then stay in place."""
    if compiled.effects:
        self._post_chain().prepare(compiled.effects)
    constants = ()
    if self.constant_options:
        constants = option_constants(option_uniforms(compiled, *self._options),
                                     self._constant_names)
    key = (self._scene_key(compiled), constants)
    if self._scene is not None and key == self._key:
        self._scene = compiled
        return "uniforms"
    @<Keep drawing with the current live slots while the values allow it@>
    built_before = self.compile_count
    self._program = self._program_for(key, compiled)
    self._key, self._scene = key, compiled
    return "program" if self.compile_count > built_before else "cached"

def _scene_key(self, compiled):
    """The part of a program's key that the scene gives."""
    if self.constant_parameters:
        constants = constant_values(compiled)
        return compiled.topology_key, constants.tobytes(), compiled.live
    return compiled.topology_key@}

With constant parameters the live slots are part of the key, and the
editor changes them whenever the user selects other nodes
(section~\ref{sec:specialise}). Building the program of the new slots at
once would freeze the editor at every click on a node, for the time of a
compile, and for nothing: the current program draws the new scene exactly,
with its own live slots, as long as the values at the slots it holds as
constants are the new scene's. The renderer then keeps it, and the scene
is kept with the program's live slots, which are the ones the frame's
uniforms fill. Only an edit of a value that the program holds as a constant, the first
edit of a newly selected node, needs the program of the new slots, which
from then on takes every further edit of the node as uniforms. Selecting
and deselecting nodes thus builds nothing by itself.

@d Keep drawing with the current live slots while the values allow it
@{if self._scene is not None and compiled.live != self._scene.live:
    kept = dataclasses.replace(compiled, live=self._scene.live)
    if (self._scene_key(kept), constants) == self._key:
        self._scene = kept
        return "uniforms"@}

The tracing program is the generic \texttt{build\_program} with the
tracer's prelude and body. It is also what the compiler's benchmark times
as \texttt{gl\_compile\_ms}. The prelude gives the map one uniform of its
own, the scene time in seconds (\texttt{--time} of the command line),
which animated nodes may read.

@d Give the map its prelude
@{TRACER_PRELUDE = "uniform float render_time;"@| TRACER_PRELUDE @}

@d Build the tracing program for a compiled scene
@{def build_tracer_program(compiled, constant_parameters=False, constants=()):
    """Compile and link the sphere tracer around `compiled`'s map (raises ShaderError);
    with constant_parameters the current parameter values are compiled in as constants,
    and so are the tracer's uniforms in `constants` (see option_constants)."""
    glsl = with_constant_parameters(compiled) if constant_parameters else compiled.glsl
    body = with_constant_options(TRACER_BODY, constants) if constants else TRACER_BODY
    return build_program(TRACER_PRELUDE, glsl, compiled.source_map, body)@| build_tracer_program @}

\subsection{Parameters as constants}
\label{sec:constant-parameters}

Uniform parameters have a price. The GLSL compiler cannot fold what it
does not know: a rotation node computes $\cos$ and $\sin$ of its angle, a
plane normalises its normal, a translation assembles its offset, at every
evaluation of the map, that is for every step of every ray of every pixel,
although the values are the same all frame long. On llvmpipe that is the largest
single cost of a frame of the demo (Section~\ref{sec:render-speed}). Where values
do not change from frame to frame, in the player, on the command line and
in the benchmark, the renderer can therefore compile them in: with
\texttt{constant\_parameters} the declaration
\texttt{uniform float qde\_params[N];} is replaced by a constant array of
the current values,
\[
  \texttt{const float qde\_params[N] = float[N]($v_0, \dots, v_{N-1}$);}
\]
and the GLSL compiler folds every expression of constants. Nothing else in
the map changes, not even its line numbers, so the source map still holds.
The price moves to value changes: the renderer's program key then includes
the values, and each change compiles a new program, which is right for a
player and wrong for an editor's slider.

Each value is written as Python's \texttt{repr} of the float32 value
widened to double, a decimal that reads back as exactly that float32, so
the constant program starts from exactly the numbers the uniform one would
have been sent. (Folding may still round an expression differently than
the run-time arithmetic would, in the last bit.)

@d Compile the parameter values into the map as constants
@{_PARAMETER_DECLARATION = re.compile(r"^uniform float qde_params\[(\d+)\];$",
                                    re.MULTILINE)


def with_constant_parameters(compiled):
    """compiled.glsl with its qde_params uniform replaced by a constant array of the
    current values, except for the live slots (chapter on the time line)."""
    values = constant_values(compiled)
    found = _PARAMETER_DECLARATION.search(compiled.glsl)
    if found is None or int(found.group(1)) != values.size:
        raise ValueError("the map does not declare "
                         f"'uniform float qde_params[{values.size}];'")
    if not np.isfinite(values).all():
        raise ValueError("parameters: a value is not finite; it cannot be a constant")
    literals = ", ".join(repr(float(value)) for value in values)
    size = values.size
    declaration = f"const float qde_params[{size}] = float[{size}]({literals});"
    return (compiled.glsl[:found.start()] + declaration
            + with_live_slots(compiled.glsl[found.end():], compiled.live))


@<Keep the live slots of a constant map as uniforms@>@| with_constant_parameters @}

\subsection{Options as constants}
\label{sec:constant-options}

The same reasoning holds, more strongly, for the options of a frame. The
step budget, the threshold $\varepsilon$, the relaxation factor $\omega$,
the shadow budget, the shading constants, the view (its kind, slice plane
and contours) and the number and kinds of the lights do not change while
a frame is drawn, and mostly not for many frames; yet
as uniforms they are read at every step of every ray, and the loops they
bound (the steps, the lights, the shadow steps) cannot be unrolled or
specialised. With \texttt{constant\_options}, the default, the renderer
compiles them in (all of \texttt{CONSTANT\_OPTIONS}; a set of uniform
names instead of \texttt{True} chooses others, for the benchmark): the declaration of each such uniform in the tracer's
body, say \texttt{uniform int render\_max\_steps;}, becomes a constant of
the frame's value, \texttt{const int render\_max\_steps = 128;}, and an
array such as \texttt{render\_light\_is\_point} becomes a constant array,
padded with zeros to its declared size. The functions of the tracer are
not touched, nor are the names, so a program built either way is the same
text apart from these declarations. What stays a uniform is what changes
from frame to frame of one view, or what gains nothing as a constant: the
camera, the resolution (a preview and its bands differ in it), the scene
time, \texttt{render\_linear} (one branch per pixel), the vectors and
radiances of the lights (their count and kinds are constants) and the
materials, whose table is indexed by the map's material number
(section~\ref{sec:specialise} measures both). A light dragged in the
editor then changes uniforms only. The options are those of the frame:
\texttt{draw}, \texttt{render} and \texttt{trace} find the program of
their options before they draw, and \texttt{set\_scene} builds the new
scene's with the options of the last frame, so that a compile error is
still raised there, before anything is replaced.

@d Compile the options of a frame into the tracer as constants
@{CONSTANT_OPTIONS = frozenset((
    "render_max_steps", "render_epsilon", "render_max_distance", "render_omega",
    "render_fixed_relaxation", "render_best_candidate", "render_shadow_steps",
    "render_step_scale", "render_ambient", "render_shadow_softness",
    "render_occlusion_strength", "render_occlusion_step", "render_fog_density",
    "render_sky_horizon", "render_sky_zenith", "render_gamma", "render_view",
    "render_slice_plane", "render_contour_spacing", "render_light_count",
    "render_light_is_point"))


def option_constants(uniforms, names=CONSTANT_OPTIONS):
    """((name, GLSL type, numbers), ...) of the uniforms named in `names`, numbers
    rounded to what the shader holds (int32, float32): a key and a program's text."""
    constants = []
    for name, kind, value in uniforms:
        if name in names:
            numbers = np.asarray(value, np.int32 if kind == "int" else np.float32)
            constants.append((name, kind, tuple(numbers.reshape(-1).tolist())))
    return tuple(constants)


@<Declare the constant options in the tracer@>@| CONSTANT_OPTIONS option_constants @}

A declaration is rewritten by a regular expression over the body's lines;
a constant whose uniform the body does not declare, one per line, is an
error, so that a change of the tracer's declarations cannot silently turn
the constants off. Floats are written as in section~\ref{sec:constant-parameters},
the \texttt{repr} of the float32 value, which reads back as exactly that value.

@d Declare the constant options in the tracer
@{_OPTION_DECLARATION = re.compile(
    r"^uniform (int|float|vec[234]) (render_\w+)(?:\[(\w+)\])?;$", re.MULTILINE)
_ARRAY_SIZES = {"RENDER_MAX_LIGHTS": MAX_LIGHTS,
                "RENDER_MAX_MATERIALS": MAX_MATERIALS}
_WIDTHS = {"int": 1, "float": 1, "vec2": 2, "vec3": 3, "vec4": 4}


def with_constant_options(body, constants):
    """The tracer's `body` with the uniform of each of `constants` (as
    option_constants gives them) declared as a constant of its numbers instead."""
    wanted = {name: (kind, numbers) for name, kind, numbers in constants}

    def declare(found):
        kind, name, size = found.groups()
        if name not in wanted:
            return found[0]
        count = 1 if size is None else _ARRAY_SIZES[size]
        value = _constant_value(name, kind, wanted.pop(name)[1], count)
        dimension = "" if size is None else f"[{size}]"
        return f"const {kind} {name}{dimension} = {value};"
    text = _OPTION_DECLARATION.sub(declare, body)
    if wanted:
        missing = ", ".join(sorted(wanted))
        raise ValueError(f"the tracer declares no uniform {missing}")
    return text


@<Write the value of a constant option in GLSL@>@| with_constant_options @}

@d Write the value of a constant option in GLSL
@{def _constant_value(name, kind, numbers, count):
    width = _WIDTHS[kind]
    if not all(math.isfinite(number) for number in numbers):
        raise ValueError(f"{name}: a value is not finite; it cannot be a constant")
    if len(numbers) > width * count:
        raise ValueError(f"{name}: {len(numbers) // width} values for {count}")
    numbers = list(numbers) + [0] * (width * count - len(numbers))
    literals = [str(int(n)) if kind == "int" else repr(float(n)) for n in numbers]
    elements = [", ".join(literals[first:first + width])
                for first in range(0, len(literals), width)]
    if width > 1:
        elements = [f"{kind}({element})" for element in elements]
    if count == 1:
        return elements[0]
    return f"{kind}[{count}]({', '.join(elements)})"@}

A renderer therefore holds several programs for one scene: one for each
set of options it has drawn with, and, with constant parameters, one for
each set of parameter values. Building one costs far more than a frame
(section~\ref{sec:specialise}), so the renderer keeps the latest ones in a
small cache keyed by everything that goes into the text: the topology
key, the constant parameter values and the live slots, and the constant
options. It is bounded, least recently used first out, because every
program holds llvmpipe's machine code; \texttt{PROGRAM\_CACHE\_SIZE} = 8
holds what an editing session returns to (the program of each of a few
recent selections, of the scene without one, of a debug view and of the
topology before an edit that is undone) without growing with the session.
\texttt{compile\_count} counts the programs built, not those found.

@d Keep the programs of the latest keys
@{PROGRAM_CACHE_SIZE = 8


class ProgramCache:
    """At most `size` programs by key; the least recently used one is deleted when a
    program more is put."""

    def __init__(self, size):
        if size < 1:
            raise ValueError(f"cache_size: at least 1, got {size}")
        self.size, self._programs = size, collections.OrderedDict()

    def get(self, key):
        """The program of key (now the most recently used), or None."""
        program = self._programs.get(key)
        if program is not None:
            self._programs.move_to_end(key)
        return program

    def put(self, key, program):
        """Keep program for key, deleting the least recently used beyond the size."""
        self._programs[key] = program
        while len(self._programs) > self.size:
            self._programs.popitem(last=False)[1].delete()

    def __len__(self):
        return len(self._programs)

    def delete(self):
        """Delete every program."""
        for program in self._programs.values():
            program.delete()
        self._programs.clear()@| ProgramCache PROGRAM_CACHE_SIZE @}

The renderer asks its cache first, and builds only what it does not find.
When a program fails to build, nothing has changed: the cache has not
taken it, and the current program stays.

@d Find or build the program of a scene and its constants
@{def _program_for(self, key, compiled):
    program = self._programs.get(key)
    if program is None:
        program = build_tracer_program(compiled, self.constant_parameters, key[1])
        self.compile_count += 1
        self._programs.put(key, program)
    return program@}

The tests of this section are in \texttt{tests/test\_specialise.py}. They
compare the pictures of the specialised programs with those of the uniform
one, and count the programs that are built: an option change builds one, a
return to options drawn before builds none, the cache forgets the least
recently used program first, and a value edit of a node being edited
builds none while any other value edit builds one; a change of the
selection builds nothing until the first edit of a newly selected node.

@o tests/test_specialise.py
@{# Tangled from chapters/rendering.w: edit the chapter, not this file.
"""Specialised programs: options and values as constants, the cache of programs."""

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from qde.render import (Renderer, ShadingOptions, TracingOptions, View,  # first: EGL
                        headless_context)
from qde.compiler import SceneCompiler, compile_scene
from qde.model import load_project
from qde.render.renderer import TRACER_BODY, with_constant_options

DEMO = Path(__file__).resolve().parent.parent / "qde" / "projects" / "demo.json"
WIDTH, HEIGHT = 80, 45


@@pytest.fixture(autouse=True)
def context():
    headless_context()


@<Test that constant options draw what uniform options draw@>


@<Test that the programs of options are built once and kept@>


@<Test that the values of the edited nodes stay uniforms@>@}

Every view kind is drawn three ways: today's uniform program, the player's
constant parameters with uniform options, and everything constant. The
tolerance is that of constant parameters (section~\ref{sec:constant-parameters}):
folding may round an expression differently in the last bit, which moves a
colour by less than one step of eight bits and may flip a pixel at a
silhouette.

@d Test that constant options draw what uniform options draw
@{@@pytest.mark.parametrize("kind", ["shaded", "steps", "slice", "normals", "shadows"])
def test_constant_options_draw_what_uniform_options_draw(kind):
    compiled = compile_scene(load_project(DEMO).scenes.root)
    view = View(kind=kind)
    tracing = TracingOptions(max_steps=96, omega=1.4)
    frames = []
    for parameters, options in ((False, False), (True, False), (True, True)):
        renderer = Renderer(constant_parameters=parameters, constant_options=options)
        renderer.set_scene(compiled)
        frames.append(renderer.render(WIDTH, HEIGHT, tracing, view=view))
        declared = renderer._program.declared
        assert ("render_max_steps" in declared) == (not options)
        renderer.delete()
    uniform = frames[0]
    for frame in frames[1:]:
        close = np.abs(frame.colour - uniform.colour).max(axis=2) <= 1.0 / 255.0
        assert close.mean() >= 0.998
        assert (frame.hit != uniform.hit).mean() <= 0.002


def test_a_declaration_the_tracer_lacks_is_refused():
    with pytest.raises(ValueError, match="render_nothing"):
        with_constant_options(TRACER_BODY, (("render_nothing", "int", (1,)),))
    text = with_constant_options(TRACER_BODY, (("render_light_count", "int", (2,)),))
    assert "const int render_light_count = 2;" in text
    assert "uniform int render_light_count;" not in text@}

@d Test that the programs of options are built once and kept
@{def test_an_option_change_builds_a_program_and_a_return_builds_none():
    compiled = compile_scene(load_project(DEMO).scenes.root)
    renderer = Renderer(constant_parameters=True)
    renderer.set_scene(compiled)
    first = renderer.render(WIDTH, HEIGHT)
    fewer = TracingOptions(max_steps=48)
    coarse = renderer.render(WIDTH, HEIGHT, fewer)
    assert renderer.compile_count == 2 and (coarse.steps <= 48).all()
    assert np.array_equal(renderer.render(WIDTH, HEIGHT).colour, first.colour)
    moved = dataclasses.replace(compiled, camera=dataclasses.replace(
        compiled.camera, position=(4.0, 3.0, 6.0)))
    assert renderer.set_scene(moved) == "uniforms"
    renderer.render(WIDTH, HEIGHT, shading=ShadingOptions())
    assert renderer.compile_count == 2
    renderer.delete()


def test_the_cache_forgets_the_least_recently_used_program_first():
    compiled = compile_scene(load_project(DEMO).scenes.root)
    renderer = Renderer(constant_parameters=True, cache_size=2)
    renderer.set_scene(compiled)
    budgets = [TracingOptions(max_steps=steps) for steps in (128, 50, 60)]
    assert budgets[0] == TracingOptions()  # the options of set_scene's program
    for tracing in budgets:
        renderer.render(8, 8, tracing)
    assert renderer.compile_count == 3
    renderer.render(8, 8, budgets[2])
    renderer.render(8, 8, budgets[1])
    assert renderer.compile_count == 3
    renderer.render(8, 8, budgets[0])
    assert renderer.compile_count == 4
    renderer.delete()


def test_without_constant_options_an_option_change_builds_nothing():
    renderer = Renderer(constant_options=False)
    renderer.set_scene(compile_scene(load_project(DEMO).scenes.root))
    renderer.render(8, 8)
    renderer.render(8, 8, TracingOptions(max_steps=48), view=View(kind="steps"))
    assert renderer.compile_count == 1
    renderer.delete()@}

The editor's path is tested here without a window, through the compiler
that the render view follows; the tests of the render view
(chapter~\ref{chap:render-view}) do the same through the selection of an
editor.  (The dome's radius and the pill's angle are animated in the demo, and
therefore live anyway.)  The ring is placed by a translation that the compiler folds into
the frame of the ring's function (section~\ref{sec:origin}): its offset lives in the
slots of another node, and an edit of it must still build nothing.

@d Test that the values of the edited nodes stay uniforms
@{def test_a_value_edit_of_an_edited_node_builds_nothing_any_other_builds_one():
    scene = load_project(DEMO).scenes.root
    follower, renderer = SceneCompiler(scene), Renderer(constant_parameters=True)
    follower.set_editing({"ring_place", "blend"})
    renderer.set_scene(follower.compiled)
    renderer.render(WIDTH, HEIGHT)
    scene.graph.set_value("ring_place", "offset", (1.5, 0.4, 0.9))
    scene.graph.set_value("blend", "k", 0.45)
    assert renderer.set_scene(follower.compiled) == "uniforms"
    edited = renderer.render(WIDTH, HEIGHT)
    assert renderer.compile_count == 1
    expected = Renderer(constant_parameters=True)
    expected.set_scene(compile_scene(scene))
    difference = np.abs(edited.colour - expected.render(WIDTH, HEIGHT).colour)
    assert (difference.max(axis=2) <= 1.0 / 255.0).mean() >= 0.998
    def edit(node_id, name, value):
        scene.graph.set_value(node_id, name, value)
        return renderer.set_scene(follower.compiled)

    def select(node_ids):
        follower.set_editing(node_ids)
        return renderer.set_scene(follower.compiled)
    assert edit("column", "radius", 0.35) == "program"  # not being edited: built
    assert select({"column"}) == "uniforms"  # a selection alone builds nothing
    assert edit("column", "radius", 0.3) == "program"  # its first edit builds one
    assert edit("column", "radius", 0.35) == "uniforms"
    assert select({"ring_place", "blend"}) == "uniforms"
    assert edit("blend", "k", 0.4) == "cached"  # the program of the first edit
    assert renderer.compile_count == 3
    for made in (renderer, expected):
        made.delete()
    follower.close()@}

\subsection{Drawing}

A frame is one draw call of three vertices, after the uniforms of the frame
have been uploaded. The caller chooses the framebuffer and the viewport; a
Qt view, for example, has bound its own. A scene with post-processing
effects (chapter~\ref{chap:post-processing}) takes a detour: the tracer
writes the linear colour into the renderer's own float target, and the
effect chain draws the finished picture into the caller's framebuffer. The
effects belong to the shaded picture only; a debug view, and a draw with
\texttt{post=False}, show the image without them.

@d Draw a frame into the bound framebuffer
@{def draw(self, width, height, tracing=TracingOptions(), shading=ShadingOptions(),
         view=View(), time=0.0, post=True):
    """Draw the current scene as a width x height image into the bound framebuffer,
    through its effect chain unless post is False or the view is a debug view."""
    if self._program is None:
        raise RuntimeError("Renderer.draw: no scene; call set_scene first")
    effects = self.effects(view, post)
    if not effects:
        self.trace(width, height, tracing, shading, view, time)
        return
    destination = GL.glGetIntegerv(GL.GL_DRAW_FRAMEBUFFER_BINDING)
    viewport = GL.glGetIntegerv(GL.GL_VIEWPORT)
    self._own_target().bind(width, height)
    self.trace(width, height, tracing, shading, view, time, linear=True)
    GL.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, int(destination))
    GL.glViewport(*(int(v) for v in viewport))
    self.post_process(self._target.texture(0), width, height, shading.gamma, time)

def effects(self, view=View(), post=True):
    """The effects that a draw of view applies: the scene's chain, or none for a
    debug view, with post False, or before any scene."""
    if self._scene is None or not post or view.kind != "shaded":
        return ()
    return self._scene.effects

def _own_target(self):
    if self._target is None:
        self._target = FloatTarget(2)
    return self._target@}

Tracing itself is the one draw call, after the uniforms of the frame have
been uploaded; with \texttt{linear} the shader leaves out the display
encoding.  The frame's uniforms name both arrays of parameters, and a
program declares the one its kind needs: \texttt{qde\_params} with
uniform parameters, \texttt{qde\_live} for the live slots of a constant
program that has any (section~\ref{sec:live-slots}); the tracer sets what
the program declares of the two, and every other name strictly.

@d Trace the scene into the bound framebuffer
@{def trace(self, width, height, tracing=TracingOptions(), shading=ShadingOptions(),
          view=View(), time=0.0, linear=False):
    """Trace the current scene into the bound framebuffer, without effects; with
    linear, the shaded colour is linear and unclamped rather than display encoded."""
    if self._program is None:
        raise RuntimeError("Renderer.trace: no scene; call set_scene first")
    uniforms = frame_uniforms(self._scene, width, height, tracing, shading, view, time,
                              linear)
    if self.constant_options:
        self._options = (tracing, shading, view)
        key = (self._key[0], option_constants(uniforms, self._constant_names))
        if key != self._key:
            self._program, self._key = self._program_for(key, self._scene), key
    self._program.use()
    for name, kind, value in uniforms:
        constant = name in PARAMETER_ARRAYS or name in self._constant_names
        if constant and name not in self._program.declared:
            continue
        self._program.set(name, kind, value)
    GL.glBindVertexArray(self._vertex_array)
    GL.glDrawArrays(GL.GL_TRIANGLES, 0, 3)@}

The chain of effects is run by a \texttt{PostChain}
(section~\ref{sec:post-chain}), made when a scene first needs one.

@d Run the effect chain of the scene into the bound framebuffer
@{def post_process(self, texture, width, height, gamma, time):
    """Apply the current scene's effects to the linear colour in `texture` and draw
    the display-encoded result into the bound framebuffer."""
    self._post_chain().apply(texture, width, height, self._scene.effects, gamma, time)

def _post_chain(self):
    if self._post is None:
        self._post = PostChain()
    return self._post@}

Off screen, the renderer draws into a float target with two attachments,
colour and raw data, and reads both back into a \texttt{Frame}
(Section~\ref{sec:frames}). With effects, the chain draws the colour into
a second target of one attachment, and the raw data come from the first.
The target stays bound afterwards; a window
that goes on drawing binds its own framebuffer again, as a Qt view does
before each paint.

@d Render a frame off screen and read it back
@{def render(self, width, height, tracing=TracingOptions(), shading=ShadingOptions(),
           view=View(), time=0.0, post=True):
    """Render the current scene off screen; returns a Frame (colour and raw data),
    the colour through the scene's effects unless post is False."""
    if self._program is None:
        raise RuntimeError("Renderer.render: no scene; call set_scene first")
    effects = self.effects(view, post)
    self._own_target().bind(width, height)
    self.trace(width, height, tracing, shading, view, time, linear=bool(effects))
    if not effects:
        return Frame(self._target.read(0), self._target.read(1))
    if self._output is None:
        self._output = FloatTarget(1)
    self._output.bind(width, height)
    self.post_process(self._target.texture(0), width, height, shading.gamma, time)
    return Frame(self._output.read(0), self._target.read(1))@}

@d Release the renderer's GL objects
@{def delete(self):
    """Free the programs, the targets, the effect chain and the vertex array."""
    self._programs.delete()
    self._program = None
    for owned in (self._target, self._output, self._post):
        if owned is not None:
            owned.delete()
    GL.glDeleteVertexArrays(1, [self._vertex_array])@}

\subsection{The uniforms of a frame}
\label{sec:uniforms}

\texttt{frame\_uniforms} lists, for one frame, every uniform with its GLSL
type and value: the map's parameters and time, the camera frame of
Section~\ref{sec:camera}, the options, the lights and the materials. It is
plain Python and knows nothing of GL, which keeps the translation from the
scene's terms to the shader's in one readable place.

The compiled map takes points relative to the scene's \texttt{origin}, by
default the camera's position (Section~\ref{sec:origin}), so that a scene
far from the world's origin keeps the precision of one near it. Everything
the shader places in space is therefore sent relative to the origin too,
subtracted in double precision before the values are rounded to float32:
the eye (which becomes $0$ for the default origin), the positions of point
lights, and the offset of the slice plane, $n\cdot p = c$ becoming
$n\cdot p_{\text{rel}} = c - n\cdot o$. Directions need no change.

@d Gather the uniforms of a frame
@{PARAMETER_ARRAYS = ("qde_params", "qde_live")


def frame_uniforms(compiled, width, height, tracing, shading, view, time, linear=False):
    """[(name, GLSL type, value)] for every uniform of the tracer in one frame; with
    linear, the shaded colour is left linear for post-processing."""
    camera = camera_frame(compiled.camera, height)
    origin = np.asarray(compiled.origin, np.float64)
    return [
        ("qde_params", "float", compiled.parameters),
        ("qde_live", "float", compiled.parameters[list(compiled.live)]),
        ("render_time", "float", time),
        ("render_resolution", "vec2", (width, height)),
        ("render_eye", "vec3", camera.eye - origin),
        ("render_right", "vec3", camera.right),
        ("render_up", "vec3", camera.up),
        ("render_forward", "vec3", camera.forward),
        ("render_tan_half_fov", "float", camera.tan_half_fov),
        ("render_pixel_angle", "float", camera.pixel_angle),
        ("render_linear", "int", int(linear)),
    ] + option_uniforms(compiled, tracing, shading, view)


def option_uniforms(compiled, tracing, shading, view):
    """The part of frame_uniforms that no frame of one scene and one set of options
    changes: the tracing and shading options, the view, the lights, the materials."""
    origin = np.asarray(compiled.origin, np.float64)
    uniforms = []
    @<Add the tracing and shading options to the uniforms@>
    @<Add the lights to the uniforms@>
    @<Add the materials to the uniforms@>
    return uniforms@| frame_uniforms option_uniforms PARAMETER_ARRAYS @}

@d Add the tracing and shading options to the uniforms
@{uniforms += [
    ("render_max_steps", "int", tracing.max_steps),
    ("render_epsilon", "float", tracing.epsilon),
    ("render_max_distance", "float", tracing.max_distance),
    ("render_omega", "float", tracing.omega),
    ("render_fixed_relaxation", "int", int(tracing.relaxation == "fixed")),
    ("render_best_candidate", "int", int(tracing.best_candidate)),
    ("render_shadow_steps", "int", tracing.shadow_steps),
    ("render_step_scale", "float", tracing.step_scale),
    ("render_ambient", "float", shading.ambient),
    ("render_shadow_softness", "float", shading.shadow_softness),
    ("render_occlusion_strength", "float", shading.occlusion_strength),
    ("render_occlusion_step", "float", shading.occlusion_step),
    ("render_fog_density", "float", shading.fog_density),
    ("render_sky_horizon", "vec3", shading.sky_horizon),
    ("render_sky_zenith", "vec3", shading.sky_zenith),
    ("render_gamma", "float", shading.gamma),
    ("render_view", "int", VIEW_KINDS.index(view.kind)),
    ("render_slice_plane", "vec4",
     (*view.slice_normal, view.slice_offset - np.dot(view.slice_normal, origin))),
    ("render_contour_spacing", "float", view.contour_spacing),
]@}

The shader's arrays have room for \texttt{MAX\_LIGHTS} lights and
\texttt{MAX\_MATERIALS} materials; a scene with more is refused with the
count, rather than drawn with some of them silently missing. Light vectors
follow the convention of the shader: the position of a point light, the
unit vector towards a directional one (see \texttt{light\_vector} in
Section~\ref{sec:lights-and-materials}).

@d Add the lights to the uniforms
@{lights = compiled.lights
if len(lights) > MAX_LIGHTS:
    raise ValueError(f"lights: the renderer draws at most {MAX_LIGHTS}, "
                     f"the scene has {len(lights)}")
nothing = [(0.0, 0.0, 0.0)]
uniforms += [
    ("render_light_count", "int", len(lights)),
    ("render_light_is_point", "int", [int(light.kind == "point") for light in lights]
     or [0]),
    ("render_light_vector", "vec3", [light_vector(light, origin) for light in lights]
     or nothing),
    ("render_light_radiance", "vec3", [light_radiance(light) for light in lights]
     or nothing),
]@}

A scene without any material still needs one for the shader to index;
\texttt{material\_table} (Section~\ref{sec:lights-and-materials}) gives it
the default material.

@d Add the materials to the uniforms
@{if len(compiled.materials) > MAX_MATERIALS:
    raise ValueError(f"materials: the renderer draws at most {MAX_MATERIALS - 1} "
                     f"material nodes, the scene has {len(compiled.materials) - 1}")
colours, highlights = material_table(compiled.materials)
uniforms += [
    ("render_material_count", "int", len(colours)),
    ("render_material_colour", "vec3", colours),
    ("render_material_highlight", "vec2", highlights),
]@}

\subsection{Lights and materials in the shader's terms}
\label{sec:lights-and-materials}

The compiler describes a light in the user's terms: a kind, a position (for
a point light) or the direction in which the light shines (for a
directional one), a colour and an intensity. The shader wants the
position, or the unit vector \emph{towards} the light, and the radiance
$L = \text{intensity}\cdot\text{colour}$; the GL renderer asks for the
position relative to the map's origin. The two conversions are shared
with the reference renderer, so both renderers light the scene
identically; so is the material table, which gives a scene without
materials the default \texttt{Material} of Chapter~\ref{chap:foundation},
a neutral grey.

@d Convert lights and materials to the shader's terms
@{MAX_LIGHTS = @<Allow this many lights@>
MAX_MATERIALS = @<Allow this many materials@>


def light_vector(light, origin=(0.0, 0.0, 0.0)):
    """A point light's position relative to origin, or the unit vector towards a
    directional light."""
    if light.kind == "point":
        return tuple(np.subtract(light.position, origin, dtype=np.float64).tolist())
    shines = np.asarray(light.direction, np.float64)
    return tuple(-shines / np.linalg.norm(shines))


def light_radiance(light):
    """The light's colour times its intensity."""
    return tuple(float(light.intensity) * np.asarray(light.colour, np.float64))


def material_table(materials):
    """(colours (M, 3), highlights (M, 2) = specular weight, shininess) with M >= 1."""
    materials = tuple(materials) or (Material(),)
    colours = [material.colour for material in materials]
    highlights = [(material.specular, material.shininess) for material in materials]
    return np.array(colours, np.float64), np.array(highlights, np.float64)@| MAX_LIGHTS MAX_MATERIALS light_vector light_radiance material_table @}

@o qde/render/lighting.py
@{# Tangled from chapters/rendering.w: edit the chapter, not this file.
@<Import for the lighting module@>


@<Convert lights and materials to the shader's terms@>
@}

\section{Frames and PNG files}
\label{sec:frames}

A \texttt{Frame} is what a render returns: two float arrays of shape
$(H, W, 4)$, row 0 at the top. \texttt{colour} holds display-encoded RGBA
in $[0, 1]$; \texttt{raw} holds per pixel the hit flag, the distance at
which the ray stopped, and the primary and shadow step counts
(Section~\ref{sec:raw-data}). The reference renderer returns the same type,
so tests compare like with like. Writing a PNG rounds the colour to 8 bits;
the file is written under a temporary name and renamed into place, so that
a failed write never leaves half a picture behind.

@d Keep a rendered frame with its raw per-pixel data
@{@@dataclasses.dataclass(frozen=True)
class Frame:
    """A rendered image: colour (H, W, 4) display RGBA in [0, 1] and raw (H, W, 4)
    per-pixel data (hit flag, distance, primary steps, shadow steps); row 0 is the top."""

    colour: np.ndarray
    raw: np.ndarray

    @@property
    def hit(self):
        """Boolean (H, W): did the primary ray hit a surface."""
        return self.raw[..., 0] > 0.5

    @@property
    def distance(self):
        """(H, W): the distance along the primary ray at which tracing stopped."""
        return self.raw[..., 1]

    @@property
    def steps(self):
        """(H, W): primary steps (map evaluations) per pixel."""
        return self.raw[..., 2]

    @@property
    def shadow_steps(self):
        """(H, W): shadow-ray steps per pixel, summed over the lights."""
        return self.raw[..., 3]

    @<Save the frame as a PNG file@>@| Frame @}

@d Save the frame as a PNG file
@{def save_png(self, path):
    """Write the colour as an 8-bit RGB PNG at `path`, atomically."""
    pixels = np.clip(np.rint(self.colour[..., :3] * 255.0), 0, 255).astype(np.uint8)
    png = io.BytesIO()
    Image.fromarray(pixels, "RGB").save(png, format="PNG")
    write_file(path, png.getvalue())@}

@o qde/render/frame.py
@{# Tangled from chapters/rendering.w: edit the chapter, not this file.
@<Import for the frame module@>


@<Keep a rendered frame with its raw per-pixel data@>
@}

\section{The command line}
\label{sec:render-cli}

Until the editor exists, and afterwards for scripts and the build, a
project can be rendered without any window:

\begin{verbatim}
python -m qde.render PROJECT.json --scene NAME --size 640x360 --time 0 -o out.png
\end{verbatim}

It loads the project (Chapter~\ref{chap:scenes}), compiles the named scene
(the root scene when \texttt{--scene} is left out), opens the headless
context, renders one frame with the parameters compiled in as constants
(Section~\ref{sec:constant-parameters}; one frame has no value changes to
fear) and writes the PNG. \texttt{--view} chooses a
debug view, and the tracing options of Section~\ref{sec:options} can be
set by name, so that a picture of, say, the step counts with plain tracing
is one command:
\texttt{--view steps --omega 1 --max-steps 64}.
Every failure, a missing file, an unknown scene, a shader that does not
compile, ends in one line naming the problem and exit status~1, and no
output file is written. The command is the application layer's front end
of the renderer (it may use the compiler and the model, which the renderer
itself may not).

@o qde/render/__main__.py
@{# Tangled from chapters/rendering.w: edit the chapter, not this file.
@<Import for the rendering command@>


@<Parse the rendering command's arguments@>


def main(argv=None):
    """Render one frame of a project's scene to a PNG file; returns the exit status."""
    arguments = _parser().parse_args(argv)
    try:
        @<Render the requested scene to the output file@>
    except (OSError, ValueError, ProjectError, ShaderError, ContextError) as error:
        print(f"qde.render: {error}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
@}

With \texttt{--shadertoy out.glsl} in place of \texttt{-o} it writes the
scene as a Shadertoy shader instead of rendering it
(Chapter~\ref{chap:shadertoy}): the tracing options and the view are
baked in, \texttt{--time} is the scene time at which the shader's
\texttt{iTime} starts, and \texttt{--size} is Shadertoy's to choose.
A node that cannot keep its promise for the values at that time
(section~\ref{sec:bounds}) is named in one line of standard error each,
and the picture is still written.  The command exits with 0 when the picture is written, with 1 after one
line that names what went wrong (the project, the scene, the shader, the
driver or the output file), and, as every \texttt{argparse} command does,
with 2 after a usage message when an argument is malformed.  A switch is
\texttt{on} or \texttt{off} (or 1/0, true/false, yes/no), nothing else; the
output must be named \texttt{*.png}, the one format the command writes.
The size is given as \texttt{WIDTHxHEIGHT} and the time as a finite
number of seconds, at which the scene's animation is bound
(chapter~\ref{chap:timeline}) and which the shader sees as
\texttt{render\_time}; the tracing options default to
those of \texttt{TracingOptions}, so the command line and the library
cannot disagree about the defaults.

@d Parse the rendering command's arguments
@{@<Check the values of the rendering command's arguments@>


def _parser():
    defaults = TracingOptions()
    parser = argparse.ArgumentParser(prog="python -m qde.render",
                                     description=main.__doc__)
    parser.add_argument("project", type=Path, help="the project file (JSON)")
    parser.add_argument("--scene", help="the scene to render (default: the root scene)")
    parser.add_argument("--size", type=_size, default=(640, 360),
                        help="WIDTHxHEIGHT (default 640x360)")
    parser.add_argument("--time", type=_seconds, default=0.0,
                        help="scene time in seconds: the animation's and the shader's")
    parser.add_argument("--view", choices=VIEW_KINDS, default="shaded")
    for field in dataclasses.fields(TracingOptions):
        default = getattr(defaults, field.name)
        kind = _switch if isinstance(default, bool) else type(default)
        option = "--" + field.name.replace("_", "-")
        parser.add_argument(option, type=kind, default=default)
    wanted = parser.add_mutually_exclusive_group(required=True)
    wanted.add_argument("-o", "--output", type=_png, help="the PNG file to write")
    wanted.add_argument("--shadertoy", type=_glsl,
                        help="write the scene as a Shadertoy shader instead; "
                             "its iTime 0 is the scene time --time")
    return parser@}

Each value is checked as it is read, so that a malformed one is a usage
error that names it.

@d Check the values of the rendering command's arguments
@{def _size(text):
    width, _, height = text.partition("x")
    if not (width.isdigit() and height.isdigit() and int(width) > 0 and int(height) > 0):
        raise argparse.ArgumentTypeError(
            f"expected WIDTHxHEIGHT such as 640x360, got {text!r}")
    return int(width), int(height)


def _seconds(text):
    try:
        seconds = float(text)
    except ValueError:
        seconds = math.nan
    if not math.isfinite(seconds):
        raise argparse.ArgumentTypeError(f"expected a time in seconds, got {text!r}")
    return seconds


def _switch(text):
    if text.lower() in ("1", "true", "on", "yes"):
        return True
    if text.lower() in ("0", "false", "off", "no"):
        return False
    raise argparse.ArgumentTypeError(f"expected on or off, got {text!r}")


def _png(text):
    if Path(text).suffix.lower() != ".png":
        raise argparse.ArgumentTypeError(f"the output is a PNG file: name it *.png, "
                                         f"not {text!r}")
    return Path(text)


def _glsl(text):
    if Path(text).suffix.lower() != ".glsl":
        raise argparse.ArgumentTypeError(f"a Shadertoy shader is a GLSL file: name it "
                                         f"*.glsl, not {text!r}")
    return Path(text)@}

@d Render the requested scene to the output file
@{scenes = load_project(arguments.project).scenes
scene = scenes.root if arguments.scene is None else scenes.find(arguments.scene)
compiled = SceneAnimation(scene).at(arguments.time)
for node_id, sentence in compiled.warnings:
    print(f"qde.render: warning: node '{node_id}': {sentence}", file=sys.stderr)
tracing = TracingOptions(**{field.name: getattr(arguments, field.name)
                            for field in dataclasses.fields(TracingOptions)})
if arguments.shadertoy is not None:
    write_file(arguments.shadertoy, shadertoy_shader(
        scene, arguments.project.name, tracing, view=View(kind=arguments.view),
        start=arguments.time))
    return 0
headless_context()
renderer = Renderer(constant_parameters=True)
renderer.set_scene(compiled)
width, height = arguments.size
frame = renderer.render(width, height, tracing=tracing, view=View(kind=arguments.view),
                        time=arguments.time)
frame.save_png(arguments.output)@}

\section{How the renderer is tested}
\label{sec:render-tests}

Every claim of this chapter has a test that runs real GL on llvmpipe, with
no window system and no mocks; each was checked once against a
deliberately broken renderer.

\begin{itemize}
\item \texttt{tests/test\_render.py}: \texttt{sample\_map} agrees with numpy
  on $2\cdot10^4$ random points and follows parameter values; a broken node
  is named in the \texttt{ShaderError}, with its line; the headless context
  opens in a process without \texttt{DISPLAY}; a parameter change draws a
  new picture with no compile, and a new topology compiles once; a
  program that fails to compile leaves the last picture, bit for bit; no
  view and no option set, the camera inside a solid included, writes NaN
  or infinity into either buffer, and no ray exceeds its budget; the heat
  map is the step count; without shadows there are no shadow steps; a PNG
  holds the rounded colour; options out of range are refused by name;
  hits near the escape distance show the sky behind them to within
  $2/255$ (equation~\eqref{eq:fog}); a ray that spends its budget is a hit
  where its last two samples point (equation~\eqref{eq:candidate}), or a
  miss, as recomputed in numpy for $\omega = 1$, beyond its last sample.
\item \texttt{tests/test\_hard\_cases.py} besides its nine cases: a ray
  that spends its budget towards a plane is shown at the plane's exact
  distance, with and without a step scale.
\item \texttt{tests/test\_reference.py}: the GL renderer matches the
  reference renderer (Chapter~\ref{chap:reference}) on a hand-written map
  for seven sets of tracing options (relaxed, plain, strong relaxation with
  a small budget, a tight $\varepsilon$, a budget so small that the best
  candidates decide, that with half steps, and the fixed rule of
  relaxation), for the debug views and
  for changed shading options, in colour, hit mask, primary and shadow step counts.
\item \texttt{tests/test\_render\_scenes.py}: every scene of every bundled
  project, compiled by the real compiler, matches the reference at
  $160\times90$ within $2/255$ on at least $99.5\,\%$ of the pixels with hit
  masks differing on at most $0.2\,\%$, with uniform and with constant
  parameters; a value change through the scene compiler needs no compile;
  constant parameters recompile on a value change and draw what uniform
  ones draw; a broken user node definition is named and the last picture
  stays.
\item \texttt{tests/test\_render\_qt.py}: in a \texttt{QOpenGLWidget} on
  Xvfb, whose context is Qt's own (GLX), \texttt{draw} paints the window
  with the picture that \texttt{render} reads back off screen, to within
  one level of 8 bits.
\item \texttt{tests/test\_render\_cli.py}: the command line renders the
  demo without a display, takes debug views and tracing options, and
  refuses an unknown scene, a bad size and an option out of range with one
  line and no output file.
\item \texttt{tests/test\_render\_bench.py}: configurations that the
  benchmark measures together, taking turns, each keep their own sizes,
  options and step counts, and every frame is timed.
\end{itemize}

\section{Speed}
\label{sec:render-speed}

The renderer is to run in real time on the machine QDE is built on, which
for this project is a two-core virtual machine without a graphics card:
the shaders run on the CPU in llvmpipe. The benchmark
\texttt{python -m qde.bench.render} (run by \texttt{make bench}) renders the
demo project of Chapter~\ref{chap:demo} at three sizes and writes
\texttt{build/bench/render.csv} with one row per measurement:
\texttt{scene,\allowbreak width,\allowbreak height,\allowbreak fps\_median,\allowbreak fps\_min,\allowbreak mean\_steps,\allowbreak p99\_steps}.

Each measurement first draws one frame that is not timed, because llvmpipe
compiles a shader's machine code at its first draw, then times
\texttt{RUNS} frames, each between two \texttt{glFinish} calls so that the
time is that of the finished frame and not of queuing it. The machine is
shared, and its speed drifts over seconds; so where several configurations
are measured together, they take turns, one frame each per round, and a
slow spell slows all of them alike instead of whichever happened to run
in it. The frame rate is reported as the median and the minimum over the
runs. The step counts, which unlike times are deterministic, come from the
raw data of one more frame: the mean primary steps per pixel and their
99th percentile, the mean shadow steps per pixel (summed over the lights)
and the share of pixels that hit a surface, which are the pixels that
also pay for a normal and for ambient occlusion.

@d Time the frames of one configuration
@{Measurement = collections.namedtuple(
    "Measurement", "fps_median fps_min mean_steps p99_steps mean_shadow_steps hits")


def time_in_turns(frames, runs=RUNS):
    """[seconds of each timed frame] of each of frames (functions that draw one frame):
    one untimed frame each, then runs rounds of one frame of each, in turn, each
    finished (glFinish) before its clock stops."""
    def finished(draw):
        draw()
        GL.glFinish()
    for draw in frames:
        finished(draw)
    seconds = [[] for _ in frames]
    for _ in range(runs):
        for draw, times in zip(frames, seconds):
            start = time.perf_counter()
            finished(draw)
            times.append(time.perf_counter() - start)
    return seconds


def measure_together(configurations):
    """The Measurement of each (renderer, width, height, tracing, shading), timed in
    turns; from one more frame the primary steps (mean, 99th percentile), the mean
    shadow steps and the share of pixels that hit."""
    targets = [FloatTarget(2) for _ in configurations]

    def draw(index):
        renderer, width, height, tracing, shading = configurations[index]
        targets[index].bind(width, height)
        renderer.draw(width, height, tracing, shading)
    seconds = time_in_turns([functools.partial(draw, index)
                             for index in range(len(configurations))])
    for target in targets:
        target.delete()
    return [_measurement(configuration, times)
            for configuration, times in zip(configurations, seconds)]


def measure(renderer, width, height, tracing, shading):
    """The Measurement of one configuration."""
    return measure_together([(renderer, width, height, tracing, shading)])[0]


def _measurement(configuration, seconds):
    renderer, width, height, tracing, shading = configuration
    frame = renderer.render(width, height, tracing, shading)
    rates = 1.0 / np.array(seconds)
    return Measurement(float(np.median(rates)), float(rates.min()),
                       float(frame.steps.mean()), float(np.percentile(frame.steps, 99)),
                       float(frame.shadow_steps.mean()), float(frame.hit.mean()))@| time_in_turns measure_together Measurement @}

The demo is measured twice at each of the three sizes: with uniform
parameters, as the editor drew it before section~\ref{sec:specialise}
(scene \texttt{demo}; both rows with the options as constants), and with the
parameters compiled in as constants (Section~\ref{sec:constant-parameters}),
as the player and the command line draw it (scene \texttt{demo/constant}).
Then, at $640\times360$ and with constant parameters, parts of the work are
turned off, one at a time, which says what bounds the frame rate: without
shadows, without ambient occlusion, with neither (primary rays and normals
only), and with plain sphere tracing ($\omega = 1$, no candidates). These
rows carry the variant in the \texttt{scene} column, as in
\texttt{demo/constant/no-shadows}.

@d List the configurations of the render benchmark
@{SIZES = ((320, 180), (640, 360), (1280, 720))
RUNS = 7
VARIANTS = {
    "no-shadows": (TracingOptions(shadow_steps=0), ShadingOptions()),
    "no-occlusion": (TracingOptions(), ShadingOptions(occlusion_strength=0.0)),
    "primary-only": (TracingOptions(shadow_steps=0),
                     ShadingOptions(occlusion_strength=0.0)),
    "plain-tracing": (TracingOptions(omega=1.0, best_candidate=False), ShadingOptions()),
}@| RUNS VARIANTS @}

The benchmark names the machine it ran on (processor, cores, GL renderer)
on its first line of output, and prints each row once all are measured.

@d Run the render benchmark
@{def main():
    """Measure the demo scene; write build/bench/render.csv and render_numbers.tex."""
    headless_context()
    compiled = SceneAnimation(load_project(DEMO_PROJECT).scenes.root).at(0.0)
    renderer_name = GL.glGetString(GL.GL_RENDERER).decode()
    machine = f"{processor()}, {os.cpu_count()} cores, {renderer_name}"
    print(f"machine: {machine}")
    defaults = (TracingOptions(), ShadingOptions())
    plans = []
    for name, constant in (("demo", False), ("demo/constant", True)):
        plans += [(name, constant, width, height, defaults) for width, height in SIZES]
    plans += [(f"demo/constant/{name}", True, 640, 360, options)
              for name, options in VARIANTS.items()]
    renderers = {constant: Renderer(constant_parameters=constant)
                 for constant in (False, True)}
    for renderer in renderers.values():
        renderer.set_scene(compiled)
    results = measure_together([(renderers[constant], width, height, *options)
                                for _, constant, width, height, options in plans])
    rows = []
    for (name, _, width, height, options), result in zip(plans, results):
        rows.append((name, width, height, options, result))
        print("{:>30} {:>5}x{:<4} {:7.1f} fps (min {:6.1f})  steps: mean {:6.1f}, p99 "
              "{:5.0f}, shadow {:5.1f}".format(name, width, height, *result[:5]))
    for renderer in renderers.values():
        renderer.delete()
    write_numbers(rows, machine, OUTPUT.with_name("render_numbers.tex"))
    @<Write the rows of the render benchmark@>@}

@d Write the rows of the render benchmark
@{OUTPUT.parent.mkdir(parents=True, exist_ok=True)
write_csv(OUTPUT, [("scene", "width", "height", "fps_median", "fps_min",
                   "mean_steps", "p99_steps"),
                  *((name, width, height, *(f"{value:.2f}" for value in result[:4]))
                    for name, width, height, _, result in rows)])
print(f"wrote {OUTPUT}")@}

The text reads the measurements from
\texttt{build/bench/render\_numbers.tex}, as the chapter on speed against
error reads its own (Section~\ref{sec:speed-numbers}): no measured number
in the text is typed by hand. \verb|\renderAt|\allowbreak\verb|{demo/constant}|\allowbreak\verb|{640}{fps}| is
the median frame rate of the demo with constant parameters at
$640\times360$; the other fields of a row are \texttt{fpsmin},
\texttt{steps} (mean primary steps), \texttt{p99}, \texttt{shadowsteps},
\texttt{hits} (the percentage of pixels that hit), \texttt{evaluations}
(map evaluations per pixel: the primary and shadow steps, and at hits four
for the normal and, where it is on, five for ambient occlusion) and
\texttt{ratio} (the frame rate against that of \texttt{demo/constant} at
the same size). A row that was not measured shows as \textbf{??}. The
file is written under a temporary name and renamed into place, as the
table is, and before the table: \texttt{make pdf} runs the benchmark
when the table is missing, so the table must not exist without it.

@d Write the numbers of the render benchmark for the text
@{_FIELDS = {"fps": lambda m, o: m.fps_median, "fpsmin": lambda m, o: m.fps_min,
           "steps": lambda m, o: m.mean_steps, "p99": lambda m, o: m.p99_steps,
           "shadowsteps": lambda m, o: m.mean_shadow_steps,
           "hits": lambda m, o: 100.0 * m.hits,
           "evaluations": lambda m, o: (m.mean_steps + m.mean_shadow_steps + m.hits
                                        * (4 + 5 * (o[1].occlusion_strength > 0.0)))}


def write_numbers(rows, machine, path):
    """render_numbers.tex: \\renderMachine, \\renderRuns, the verdicts on the target and
    \\renderAt{scene}{width}{field} for every measured row."""
    special = {c: "\\" + c for c in "&%$#_{}"}
    machine = "".join(special.get(c, c) for c in machine)
    lines = [f"\\newcommand{{\\renderMachine}}{{{machine}}}",
             f"\\newcommand{{\\renderRuns}}{{{RUNS}}}",
             f"\\newcommand{{\\renderTargetVerdict}}{{{_target_verdict(rows)}}}",
             f"\\newcommand{{\\renderPrimaryVerdict}}{{{_primary_verdict(rows)}}}",
             "\\newcommand{\\renderAt}[3]{\\ifcsname render:#1:#2:#3\\endcsname"
             "\\csname render:#1:#2:#3\\endcsname\\else\\textbf{??}\\fi}"]
    constant = {width: result.fps_median for name, width, _, _, result in rows
                if name == "demo/constant"}
    for name, width, _, options, result in rows:
        values = {field: value(result, options) for field, value in _FIELDS.items()}
        values["ratio"] = result.fps_median / constant[width]
        for field, value in values.items():
            digits = 2 if field == "ratio" else 0 if field == "p99" else 1
            lines.append(f"\\expandafter\\def\\csname render:{name}:{width}:{field}"
                         f"\\endcsname{{{value:.{digits}f}}}")
    write_file(path, "\n".join(lines) + "\n")


@<Say whether the demo reaches the target frame rate@>@}

Two verdicts are sentences, so that the text never claims what the
machine did not do: whether the demo at $640\times360$ reaches the target
with uniform and with constant parameters, and whether the frame without
shadows and occlusion reaches it.

@d Say whether the demo reaches the target frame rate
@{def _target_verdict(rows):
    at = {name: result.fps_median for name, width, _, _, result in rows if width == 640}
    reached = [name for name in ("demo", "demo/constant") if at[name] >= TARGET_FPS]
    if len(reached) == 2:
        return "The target is reached with uniform and with constant parameters."
    if reached:
        return ("The target is reached with constant parameters, "
                "\\textbf{not with uniform ones}.")
    return "\\textbf{The target is not reached}, with uniform or with constant parameters."


def _primary_verdict(rows):
    fps = next(result.fps_median for name, width, _, _, result in rows
               if name == "demo/constant/primary-only" and width == 640)
    return ("That alone reaches the target." if fps >= TARGET_FPS
            else "Even that stays below the target.")@}

Every benchmark names the machine it ran on, so that a number in this
document can be traced to its hardware.  The processor's name comes from
Linux's \texttt{/proc/cpuinfo} where there is one, and from Python's
\texttt{platform} module elsewhere; the benchmarks share this one function.

@o qde/bench/machine.py
@{# Tangled from chapters/rendering.w: edit the chapter, not this file.
"""The machine a benchmark runs on, in words."""

import platform
from pathlib import Path


def processor():
    """The processor's model name, e.g. 'Intel(R) Xeon(R) Processor'."""
    cpuinfo = Path("/proc/cpuinfo")
    for line in cpuinfo.read_text().splitlines() if cpuinfo.exists() else ():
        if line.startswith("model name"):
            return line.split(":", 1)[1].strip()
    return platform.processor() or platform.machine()@}

@o qde/bench/render.py
@{# Tangled from chapters/rendering.w: edit the chapter, not this file.
@<Import for the render benchmark@>

DEMO_PROJECT = Path(qde.__file__).parent / "projects" / "demo.json"
OUTPUT = Path(qde.__file__).resolve().parent.parent / "bench" / "render.csv"
TARGET_FPS = 25.0
@<List the configurations of the render benchmark@>


@<Time the frames of one configuration@>


@<Run the render benchmark@>


@<Write the numbers of the render benchmark for the text@>


if __name__ == "__main__":
    main()
@}

\subsection{Specialise the program}
\label{sec:specialise}

\input{bench/specialise_numbers.tex}

What does not change within a frame can be a constant of the program
rather than a uniform, and the GLSL compiler then folds it into the code:
the parameters of the map (section~\ref{sec:constant-parameters}), the
options, the view and the count and kinds of the lights
(section~\ref{sec:constant-options}). A constant costs a program per value,
so where values change every frame, as in an editor, only what the user is
not changing can be one. The editor's render view therefore draws with
constant parameters and constant options, and keeps as uniforms the live
slots: those of animated inputs (section~\ref{sec:live-slots}) and those of
the nodes being edited, the selected ones (\texttt{SceneCompiler.set\_editing},
chapter~\ref{chap:timeline}). A value edit of a selected node uploads
uniforms; an edit of any other value, the undo of an edit of another node
for instance, builds the program of the new constants, and the picture
shows it. A change of the selection alone builds nothing: the current
program still draws the scene exactly (section~\ref{sec:renderer}), and
the program in which the newly selected node's values are uniforms is
built at its first edit.

\paragraph{How many programs.} A renderer builds one program per
combination it draws of topology, constant values, live slots and
constant options, and keeps the latest \texttt{PROGRAM\_CACHE\_SIZE} = 8.
In the player and on the command line that is one program per scene of a
film (the live slots keep an animation in one program), and one more per
set of options asked for. In the editor a session builds a program when a
scene is shown, at the first edit after each change of the selection, at
each topology edit, at each debug view first shown, and at each value
edit of a node that is not selected; returning to any of the last eight
(the program of the previous selection, the view shown before, the
topology before an undo) builds nothing. The progressive renderer draws
its preview and its bands with the same options, so a view's refinement
uses one program; the preview's smaller size is a uniform, the
resolution.

\paragraph{The benchmark.} \texttt{python -m qde.bench.specialise} (run
by \texttt{make bench}) draws the demo at $640\times360$ in
\texttt{RUNS}~=~\specialiseRuns{} interleaved rounds, one frame of each path
per round, each between two \texttt{glFinish} calls, and writes
\texttt{build/bench/specialise.csv} with the columns
\texttt{path,\allowbreak width,\allowbreak height,\allowbreak fps\_median,\allowbreak programs}, the last
the number of programs the path's renderer built. The paths are
\texttt{uniform}, uniform parameters and options (the editor before this
section); \texttt{constant}, constant parameters and uniform options (the
player before it); \texttt{player}, both constant; \texttt{editor}, the
editor's path with the blend node selected, whose radius $k$ changes before
every frame (the frame's time includes binding the new value and handing
the compiled scene to the renderer); and, to measure what did not pay,
\texttt{player+lights}, with also the vectors and radiances of the lights
constant, and \texttt{player+materials}, with also the material table
constant (\texttt{player-lights}, with the count and kinds of the lights
uniforms, measures what those give). All but the editor's path draw the
scene as the player binds it, with the map's origin fixed where the camera
starts (chapter~\ref{chap:timeline}); the editor's follows the animated
camera, so the frames of the folded translations are live slots there. Two rows hold milliseconds in
their \texttt{fps\_median} column, medians over \specialiseSelections{}
nodes selected in turn, and in \texttt{programs} the number of programs
they built: \texttt{selection\_ms} from a change of the selection to the
end of the first frame drawn after it, and \texttt{first\_edit\_ms}
from the first value edit of the newly selected node to the end of its
frame, in which the renderer builds the program of the new live slots.
Both frames are drawn at $160\times90$, the size of the render view's
first preview (a quarter of each side), which is where llvmpipe
translates a new program; Mesa's cache of shaders on disk is switched off,
as in the compiler's benchmark.

\begin{center}
\begin{tabular}{lrrr}
\toprule
path & frames per second & against \texttt{player} & programs built \\
\midrule
\texttt{uniform} & \specialiseAt{uniform}{fps} & \specialiseAt{uniform}{ratio} &
  \specialiseAt{uniform}{programs} \\
\texttt{constant} & \specialiseAt{constant}{fps} & \specialiseAt{constant}{ratio} &
  \specialiseAt{constant}{programs} \\
\texttt{player} & \specialiseAt{player}{fps} & \specialiseAt{player}{ratio} &
  \specialiseAt{player}{programs} \\
\texttt{editor} & \specialiseAt{editor}{fps} & \specialiseAt{editor}{ratio} &
  \specialiseAt{editor}{programs} \\
\texttt{player-lights} & \specialiseAt{player-lights}{fps} &
  \specialiseAt{player-lights}{ratio} & \specialiseAt{player-lights}{programs} \\
\texttt{player+lights} & \specialiseAt{player+lights}{fps} &
  \specialiseAt{player+lights}{ratio} & \specialiseAt{player+lights}{programs} \\
\texttt{player+materials} & \specialiseAt{player+materials}{fps} &
  \specialiseAt{player+materials}{ratio} & \specialiseAt{player+materials}{programs} \\
\bottomrule
\end{tabular}
\end{center}

On \specialiseMachine{}, the editor's path ran at
\specialiseAt{editor}{ratio} times the player's frame rate (the target of
Chapter~\ref{chap:interactive-speed} is $0.8$), where the uniform path of before ran at
\specialiseAt{uniform}{ratio}; the options alone, from \texttt{constant}
to \texttt{player}, gave a factor of \specialiseOptionsGain. A change of
the selection took \specialiseSelectionMs{}~ms to its first frame, and
the first edit after it \specialiseFirstEditMs{}~ms, most of it the
driver's compile and translation of the new program.
\specialiseSelectionVerdict{}

What did not pay: the vectors and radiances of the lights as constants
(\texttt{player+lights}, \specialiseAt{player+lights}{ratio} times the
player: \specialiseLightsVerdict), which would cost a program per step of
a light's drag. The count and kinds of the lights, which bound the loop
over the lights and choose the branch of each, are constants of the
player's program; with them uniform, \texttt{player-lights} runs at
\specialiseAt{player-lights}{ratio} times the player,
\specialiseKindsVerdict. They stay constants because they change only
when the user adds, removes or replaces a light. The material
table as constant arrays (\texttt{player+materials},
\specialiseAt{player+materials}{ratio} times:
\specialiseMaterialsVerdict), indexed by the map's material number, would
cost a program per colour edit. Building the program of a selection while
the previous one goes on drawing would need a second GL context that
compiles in another thread and shares its programs; the editor does not do
that. It postpones the program instead to the first edit, which blocks
for the time above once per selection, and a selection that is only
looked at costs nothing.

@o qde/bench/specialise.py
@{# Tangled from chapters/rendering.w: edit the chapter, not this file.
@<Import for the specialisation benchmark@>

OUTPUT = Path(qde.__file__).resolve().parent.parent / "bench" / "specialise.csv"
BOARD_PROJECT = Path(qde.__file__).parent / "projects" / "many.json"
WIDTH, HEIGHT, RUNS = 640, 360, 9
SELECTED = {"column": ("radius", 0.3), "spike": ("radius", 0.45),
            "crate": ("half_size", (0.3, 0.3, 0.3)), "ring": ("minor_radius", 0.17),
            "plinth": ("radius", 0.1)}
PREVIEW = (WIDTH // 4, HEIGHT // 4)
KINDS = frozenset(("render_light_count", "render_light_is_point"))
LIGHTS = frozenset(("render_light_vector", "render_light_radiance"))
MATERIALS = frozenset(("render_material_count", "render_material_colour",
                       "render_material_highlight"))


@<Make the paths of the specialisation benchmark@>


@<Time the paths of the specialisation benchmark together@>


@<Time a change of the selection to its first frame@>


@<Run the specialisation benchmark@>


@<Say whether a path gains on the player@>


if __name__ == "__main__":
    main()
@}

Each path is a function that draws one frame into the bound target; the
editor's changes the radius of the blend node first.  The board of 65
primitives (Chapter~\ref{chap:speed}) is drawn on the player's path as it
was before this section, with the options as uniforms, and as it is now,
so that Chapter~\ref{chap:interactive-speed} can say what the board gained.

@d Make the paths of the specialisation benchmark
@{PATHS = (("uniform", False, False), ("constant", True, False), ("player", True, True),
         ("player-lights", True, CONSTANT_OPTIONS - KINDS),
         ("player+lights", True, CONSTANT_OPTIONS | LIGHTS),
         ("player+materials", True, CONSTANT_OPTIONS | MATERIALS))
BOARD_PATHS = (("board/constant", True, False), ("board/player", True, True))


def drawn_paths(scene, configurations):
    """{path: (renderer, draw one frame)} of scene for each (path, constant
    parameters, constant options)."""
    compiled, paths = SceneAnimation(scene).at(0.0), {}
    for name, parameters, options in configurations:
        renderer = Renderer(constant_parameters=parameters, constant_options=options)
        renderer.set_scene(compiled)
        paths[name] = (renderer, functools.partial(renderer.draw, WIDTH, HEIGHT))
    return paths


def make_paths(scene):
    """{path: (renderer, draw one frame)} for the demo scene `scene`."""
    paths = drawn_paths(scene, PATHS)
    follower, editor = SceneCompiler(scene), Renderer(constant_parameters=True)
    follower.set_editing({"blend"})
    editor.set_scene(follower.compiled)
    frames = itertools.count()

    def edit_and_draw():
        scene.graph.set_value("blend", "k", 0.25 + 0.01 * (next(frames) % 10))
        if editor.set_scene(follower.compiled) != "uniforms":
            raise SystemExit("qde.bench.specialise: an edit of the selected node "
                             "compiled")
        editor.draw(WIDTH, HEIGHT)
    paths["editor"] = (editor, edit_and_draw)
    return paths@| PATHS BOARD_PATHS drawn_paths make_paths @}

@d Time the paths of the specialisation benchmark together
@{def median_rates(paths):
    """{path: median frames per second} of the paths timed in turns (RUNS rounds)."""
    target = FloatTarget(2)

    def frame(draw):
        target.bind(WIDTH, HEIGHT)
        draw()
    seconds = time_in_turns([functools.partial(frame, draw)
                             for _, draw in paths.values()], RUNS)
    target.delete()
    return {name: float(np.median(1.0 / np.array(times)))
            for name, times in zip(paths, seconds)}@| median_rates @}

@d Time a change of the selection to its first frame
@{def selection_milliseconds(scene):
    """Over the nodes of SELECTED, the median times from a new selection to the end of
    its first preview and from the first edit of the node to the end of its preview,
    and the numbers of programs that the selections and the edits built."""
    follower, renderer = SceneCompiler(scene), Renderer(constant_parameters=True)
    renderer.set_scene(follower.compiled)
    target, times, built = FloatTarget(2), ([], []), [0, 0]
    target.bind(*PREVIEW)
    renderer.draw(*PREVIEW)

    def timed(kind, change):
        GL.glFinish()
        start, compiles = time.perf_counter(), renderer.compile_count
        change()
        renderer.set_scene(follower.compiled)
        renderer.draw(*PREVIEW)
        GL.glFinish()
        times[kind].append(1000.0 * (time.perf_counter() - start))
        built[kind] += renderer.compile_count - compiles
    for node_id, (name, value) in SELECTED.items():
        timed(0, lambda: follower.set_editing({node_id}))
        timed(1, lambda: scene.graph.set_value(node_id, name, value))
    renderer.delete()
    target.delete()
    follower.close()
    return float(np.median(times[0])), float(np.median(times[1])), *built@| selection_milliseconds @}

The rows are written to the table, and the numbers for the text to
\texttt{build/bench/specialise\_numbers.tex}, numbers first, as the render
benchmark does: \verb|\specialiseAt{path}{field}| with the fields
\texttt{fps}, \texttt{ratio} (against \texttt{player}) and
\texttt{programs}.

@d Run the specialisation benchmark
@{def main():
    """Measure the paths; write build/bench/specialise.csv and its numbers."""
    os.environ["MESA_SHADER_CACHE_DISABLE"] = "true"
    headless_context()
    machine = (f"{processor()}, {os.cpu_count()} cores, "
               f"{GL.glGetString(GL.GL_RENDERER).decode()}")
    print(f"machine: {machine}")
    paths = make_paths(load_project(DEMO_PROJECT).scenes.root)
    paths.update(drawn_paths(load_project(BOARD_PROJECT).scenes.root, BOARD_PATHS))
    rates = median_rates(paths)
    selection_ms, first_edit_ms, by_selections, by_edits = selection_milliseconds(
        load_project(DEMO_PROJECT).scenes.root)
    rows = [(name, WIDTH, HEIGHT, rates[name], paths[name][0].compile_count)
            for name in paths]
    rows += [("selection_ms", *PREVIEW, selection_ms, by_selections),
             ("first_edit_ms", *PREVIEW, first_edit_ms, by_edits)]
    for renderer, _ in paths.values():
        renderer.delete()
    for name, width, height, value, programs in rows:
        print(f"{name:>18} {width:>4}x{height:<4} {value:8.2f}  programs {programs}")
    @<Write the numbers of the specialisation benchmark for the text@>
    write_csv(OUTPUT, [("path", "width", "height", "fps_median", "programs"),
                       *((name, width, height, f"{value:.2f}", programs)
                         for name, width, height, value, programs in rows)])
    print(f"wrote {OUTPUT}")@}

@d Write the numbers of the specialisation benchmark for the text
@{special = {c: "\\" + c for c in "&%$#_{}"}
player = rates["player"]
lines = [f"\\newcommand{{\\specialiseMachine}}"
         f"{{{''.join(special.get(c, c) for c in machine)}}}",
         f"\\newcommand{{\\specialiseRuns}}{{{RUNS}}}",
         f"\\newcommand{{\\specialiseSelections}}{{{len(SELECTED)}}}",
         f"\\newcommand{{\\specialiseSelectionMs}}{{{selection_ms:.0f}}}",
         f"\\newcommand{{\\specialiseFirstEditMs}}{{{first_edit_ms:.0f}}}",
         f"\\newcommand{{\\specialiseOptionsGain}}"
         f"{{{player / rates['constant']:.2f}}}",
         "\\newcommand{\\specialiseSelectionVerdict}{"
         + ("That is within the 150~ms that QDE allows a topology edit."
            if first_edit_ms <= 150.0 else "That is \\textbf{longer} than the "
            "150~ms that QDE allows a topology edit.") + "}",
         "\\newcommand{\\specialiseAt}[2]{\\ifcsname specialise:#1:#2\\endcsname"
         "\\csname specialise:#1:#2\\endcsname\\else\\textbf{??}\\fi}"]
lines += [f"\\newcommand{{\\specialise{word}Verdict}}{{{_verdict(rates, path)}}}"
          for word, path in (("Lights", "player+lights"),
                             ("Kinds", "player-lights"),
                             ("Materials", "player+materials"))]
for name, _, _, value, programs in rows[:-2]:
    for field, text in (("fps", f"{value:.1f}"),
                        ("ratio", f"{value / player:.2f}"),
                        ("programs", str(programs))):
        lines.append(f"\\expandafter\\def\\csname specialise:{name}:{field}"
                     f"\\endcsname{{{text}}}")
OUTPUT.parent.mkdir(parents=True, exist_ok=True)
write_file(OUTPUT.with_name("specialise_numbers.tex"), "\n".join(lines) + "\n")@}

A path that makes more or fewer constants than the player's differs from
it only if it runs more than a tenth faster or slower in the one run; less
is within what the machine scatters from round to round, and the text says
so rather than claim a gain or a loss.

@d Say whether a path gains on the player
@{def _verdict(rates, path):
    ratio = rates[path] / rates["player"]
    if ratio > 1.1:
        return "faster than the player"
    if ratio < 1.0 / 1.1:
        return "slower than the player"
    return "within a tenth of the player, the scatter of this shared machine"@}

\subsection{What bounds the frame rate}

\input{bench/render_numbers.tex}

The numbers of this section come from
\texttt{build/bench/render\_numbers.tex}, which the run of the benchmark
that made this document wrote on \renderMachine. For the demo at $640\times360$
the run gave \renderAt{demo}{640}{fps} frames per second with uniform
parameters and \renderAt{demo/constant}{640}{fps} with constant ones; at
$320\times180$, \renderAt{demo}{320}{fps} and
\renderAt{demo/constant}{320}{fps}. For the target of 25 frames per second
at $640\times360$: \renderTargetVerdict{} Times vary from run to run on
this shared machine (the slowest of the \renderRuns{} timed frames at
$640\times360$ with constant parameters ran at
\renderAt{demo/constant}{640}{fpsmin} frames per second), the step counts
not at all. The variants say what bounds the frame rate.

\begin{itemize}
\item \emph{The cost of one evaluation of the map.} The frame time is close
  to proportional to the number of map evaluations times the cost of one.
  A pixel of the demo takes \renderAt{demo/constant}{640}{steps} primary
  steps on average (\renderAt{demo/constant}{640}{p99} at the 99th
  percentile, near the horizon, where rays graze the ground) and
  \renderAt{demo/constant}{640}{shadowsteps} on its two shadow rays; the
  \renderAt{demo/constant}{640}{hits}~\% of the pixels that hit a surface
  add four evaluations for the normal and five for ambient occlusion:
  \renderAt{demo/constant}{640}{evaluations} evaluations per pixel in all,
  of a map with nine primitives, six materials, two rotations and a limited
  repetition that evaluates one cell (Section~\ref{sec:one-cell}). Compiling the
  parameters in as constants is the largest single factor: with uniform
  parameters a frame runs at \renderAt{demo}{640}{ratio} times the rate,
  because the trigonometry of the rotations, the normalisation of the
  plane's normal and the assembly of every offset are done at every
  evaluation instead of being folded away.
\item \emph{Primary rays alone.} With neither shadows nor ambient
  occlusion, only the primary rays and the normals, a frame runs at
  \renderAt{demo/constant/primary-only}{640}{fps} frames per second
  (\renderAt{demo/constant/primary-only}{640}{ratio} times the full
  frame). \renderPrimaryVerdict{} At this size the target needs a map that
  costs less per evaluation, or fewer primary steps, not cheaper shading.
\item \emph{Shadows.} Turning the shadow rays off gives
  \renderAt{demo/constant/no-shadows}{640}{fps} frames per second
  (\renderAt{demo/constant/no-shadows}{640}{ratio} times the full frame).
  A shadow ray that leaves the ground at an elevation $\alpha$ grows its
  step by a factor $1 + \sin\alpha$ per step, so it needs about
  $\log(t_{\max}/\delta) / \log(1 + \sin\alpha)$ steps to reach a light
  $t_{\max}$ away from its start at one footprint $\delta$: few, unless
  $\alpha$ is small. The two shadow rays of a pixel take
  \renderAt{demo/constant}{640}{shadowsteps} steps on average, and
  Chapter~\ref{chap:speed} measures that a budget of 2000 steps per ray
  adds hardly any to that: most shadow rays end by themselves, in shadow
  or at the escape distance, before the budget of
  \texttt{TracingOptions.shadow\_steps} does. Stopping shadow rays at the
  scene's extent instead of the escape distance would save only the last
  few, growing steps (and the renderer does not know the extent; a ground
  plane has none).
\item \emph{Ambient occlusion} costs little: without it a frame runs at
  \renderAt{demo/constant/no-occlusion}{640}{ratio} times the rate (its
  five evaluations are coherent across neighbouring pixels).
  \emph{Relaxation} saves primary steps: plain tracing takes
  \renderAt{demo/constant/plain-tracing}{640}{steps} mean steps against
  \renderAt{demo/constant}{640}{steps}, and runs at
  \renderAt{demo/constant/plain-tracing}{640}{ratio} times the rate.
\end{itemize}

The chapter on speed against error chooses the tracing defaults,
including the shadow budget, on measurements; the levers that lower the
cost of one evaluation, and what each of them buys, are measured side by
side in Chapter~\ref{chap:interactive-speed}.
