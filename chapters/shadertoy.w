\chapter{A scene as a Shadertoy shader}
\label{chap:shadertoy}

Users of tools like QDE ask for one thing again and again: to take the
shader out of the tool and run it without the tool, most often on
Shadertoy~\cite{shadertoy-howto}, where a shader is one fragment program
that defines
\texttt{void mainImage(out vec4 fragColor, in vec2 fragCoord)} and reads the
site's uniforms, among them \texttt{iTime} (seconds since the shader
started) and \texttt{iResolution} (the size of the picture in pixels).
This chapter makes that program from a scene:
\begin{verbatim}
python -m qde.render PROJECT.json --scene NAME --shadertoy out.glsl
\end{verbatim}
writes one self-contained file that can be pasted unchanged into the
``Image'' tab of a new Shadertoy.  It draws what the renderer of
chapter~\ref{chap:rendering} draws: the same map, traced and shaded by the
same tracer, with the parameters compiled in as constants, the camera,
the lights and the tracing options baked in, and every animated value a
function of \texttt{iTime} that evaluates its curves in GLSL.

Nothing of the export is a second implementation of the renderer.  The map
is the compiler's text with the constants that the command line compiles in
(section~\ref{sec:constant-parameters}); the tracer is the file
\texttt{tracer.glsl} itself, read from the package, with its uniform
declarations rewritten.  What the export adds is what the CPU does for
the renderer on every frame: evaluate the curves, derive the slots that
depend on animated values, place the camera and the lights.  That part
becomes a GLSL function, \texttt{qde\_setup}, which \texttt{mainImage}
calls before it traces the pixel.

\section{What the exported file holds}

The file is, from top to bottom:
\begin{enumerate}
\item a comment that names QDE, the project and the scene, how the scene's
  time follows \texttt{iTime}, what is left out, and the licence;
\item the globals that stand for the renderer's per-frame uniforms, and the
  functions of the animation curves (section~\ref{sec:curves-in-glsl});
\item the compiler's map, whose parameters are a constant array except the
  \emph{live} slots (chapter~\ref{chap:timeline}), which are read from a
  global array \texttt{qde\_live} that \texttt{qde\_setup} fills;
\item the tracer, in which every tracing, shading and view option is a
  constant, and the camera, the lights and the materials are globals;
\item \texttt{qde\_setup(resolution, time)}, which writes those globals for
  one frame, and \texttt{mainImage}, which calls it and then the tracer's
  own \texttt{main}, renamed.
\end{enumerate}

Shadertoy compiles a shader as GLSL ES 3.00, the language of WebGL~2,
with the site's own prelude: the version line, the precisions, the
declarations of its uniforms and a \texttt{main} that calls
\texttt{mainImage}.  GLSL ES is stricter than the desktop GLSL 3.30 that
QDE's renderer uses~\cite{glsl-es-300}: an integer is never converted to a
float implicitly, a global may be initialised only by a constant
expression, and it reserves some words that GLSL 3.30 leaves free.  The
tracer uses one of them, \texttt{sample}, as the name of a local variable;
the export renames every such word (section~\ref{sec:uniforms-to-constants}).
The tests compile the exported file as GLSL ES 3.00 in the headless
context, so a construct that Shadertoy would refuse fails them.

\subsection{Time, origin and the clip}

Two decisions shape what \texttt{qde\_setup} computes.

\emph{The scene's time.}  The command line renders a scene at a scene time,
\texttt{--time} (chapter~\ref{chap:rendering}); on the film, a clip shows
its scene at the scene time $t - \mathit{start} + \mathit{offset}$
(chapter~\ref{chap:timeline}).  The export draws one scene, not a film,
so its time is the scene's own:
\[
  t_{\text{scene}} = t_0 + \texttt{iTime},
\]
with $t_0$ the command line's \texttt{--time}, 0 by default.  A shader that
Shadertoy starts (or restarts) at $\texttt{iTime} = 0$ therefore shows the
scene from $t_0$ on; to reproduce a clip, give its offset as $t_0$.  The
editor's export passes the time of its playhead.

\emph{The origin.}  The renderer's map works relative to an origin, the
camera's position, so that a scene far from the world's origin stays
precise (section~\ref{sec:origin}); the frames of the folded nodes are then
differences of the camera's position and the translations, computed in
double precision on the CPU, and live when the camera moves.  In a shader
they would be float32 expressions of \texttt{iTime} that subtract two
curves, which undoes the point of the frames.  The export therefore binds
the scene relative to the world's origin, \texttt{origin = (0, 0, 0)}:
every frame is then a sum of translations alone, constant unless a
translation is animated, and the eye and the point lights are sent as
they are.  For the scenes that QDE's files hold, which sit near the
world's origin, the two choices draw the same picture within rounding, and
the tests compare the export with the renderer's own, camera-relative
picture.  A scene built $10^5$ units away would lose the precision that
section~\ref{sec:origin} wins back; Shadertoy has no double precision to
win it with.

\subsection{Derived values}

Three kinds of slot are not an input's value but derived from values on
the CPU, and an animation makes them live.  Each becomes an expression of
\texttt{time} built from the expressions of the inputs it is derived from.
\begin{description}
\item[Frames] of folded nodes and unfoldings (section~\ref{sec:origin}):
  with the world's origin these are sums and differences of translations;
  the export writes them as such, in the order in which binding computes
  them, with numbers where a part is constant.
\item[Lipschitz factors] (section~\ref{sec:twisted-box}): the factor is a
  formula of the node's inputs in the formula language, whose syntax is
  Python's.  The export writes the formula in GLSL: a name becomes the
  input's expression, $x^{2}$ (\texttt{x ** 2}) becomes \texttt{x * x}
  (GLSL's \texttt{pow} is undefined for a negative base, and a twist may be
  negative), another power \texttt{pow}, \texttt{round} GLSL's
  \texttt{roundEven} (numpy rounds half to even), and every number a float
  literal.  A formula that uses anything else is refused with the node's
  name, rather than exported wrong.
\item[The camera, the lights and the materials]: \texttt{qde\_setup}
  derives the camera's frame (chapter~\ref{chap:rendering}) from the
  position, target, up vector and field of view, exactly as
  \texttt{camera\_frame} does,
  \[
    f = \frac{t - e}{\lVert t - e\rVert},\quad
    r = \frac{f \times u}{\lVert f \times u\rVert},\quad
    u' = r \times f,\quad
    \tan\frac{\varphi}{2},\quad
    \alpha = \frac{2\tan(\varphi/2)}{h},
  \]
  with $h$ the height of \texttt{iResolution}; a light's vector and
  radiance and a material's colour and highlight as
  \texttt{light\_vector}, \texttt{light\_radiance} and
  \texttt{material\_table} do.  These are computed even when nothing in
  them is animated: one mechanism, and a few operations per pixel.  The
  camera is still checked on the CPU at export time, so a camera without a
  view direction is refused there, with the renderer's message.
\end{description}

An animated input itself becomes what \texttt{Node.value\_at} makes of its
curves: the curve's value, clamped to the input's range, rounded (half to
even, GLSL's \texttt{roundEven}) for an integer, and, for a direction whose
curves pass through the zero vector, the input's static value instead.

\section{Exporting a scene}

The exporter is a function of the application layer: it uses the compiler
(topology, binding, live slots), the model (curves) and the renderer
(the tracer's text and its uniforms), which only a layer above all three
may do.  It calls no GL function; only its tests need a context.

@o qde/app/shadertoy.py
@{# Tangled from chapters/shadertoy.w: edit the chapter, not this file.
"""A scene of QDE exported as one self-contained Shadertoy "Image" shader."""

@<Import for the Shadertoy export@>

WORLD_ORIGIN = (0.0, 0.0, 0.0)


@<Export a scene as the text of a Shadertoy shader@>


@<Write the comment at the top of an exported shader@>


@<Call the tracer from Shadertoy's entry point@>


@<Bake a scene's values into GLSL expressions of time@>


@<Write numbers and vectors as GLSL@>


@<Write a Lipschitz formula in GLSL@>


@<Write the curves as GLSL functions of time@>


@<Turn the tracer's uniforms into constants and globals@>


@<Rename the words that GLSL ES reserves@>@}

The function reads as the list of the file's parts.  The uniforms of one
frame, as the renderer would set them, give the values of every option;
the map with constant parameters is the renderer's own
(\texttt{with\_constant\_parameters}), with its declaration of
\texttt{qde\_live} turned from a uniform into a global.  The setup is
written before the curves are listed, because writing it is what finds
the curves that it calls.

@d Export a scene as the text of a Shadertoy shader
@{def shadertoy_shader(scene, project_name, tracing=TracingOptions(),
                     shading=ShadingOptions(), view=View(), start=0.0):
    """The text of a Shadertoy Image shader that draws scene as QDE's renderer does,
    at scene time start + iTime; project_name names the project in its comment."""
    values = _SceneValues(scene.graph)
    compiled = values.compiled
    camera_frame(compiled.camera, 1)
    uniforms = frame_uniforms(compiled, 1, 1, tracing, shading, view, 0.0)
    tracer = _tracer_declarations(TRACER_BODY,
                                  {name: value for name, _, value in uniforms})
    constant_map = with_constant_parameters(compiled).replace(
        " uniform float qde_live[", "\nfloat qde_live[")
    code = _with_es_names(_wrapped(constant_map) + "\n" + tracer)
    setup = values.setup()
    main_image = _MAIN_IMAGE.replace("START", _literal(start))
    return "\n".join([_header(scene.name, project_name, start, compiled.effects),
                      "float render_time;\nvec4 qde_frag_coord;\n",
                      *values.curves.functions(), code, setup, main_image])@| shadertoy_shader @}

The comment at the top says where the file comes from and what it is.
QDE's project has no licence of its own to pass on, so the comment says
whose the scene is, and which licence Shadertoy applies to a shader whose
author names none~\cite{shadertoy-howto}.  Post-processing that QDE runs as
passes of its own over the traced picture (chapter~\ref{chap:post-processing})
cannot be part of a one-pass Image shader, and the comment says that it is
left out; a first line names the effects of the scene that are.

@d Write the comment at the top of an exported shader
@{def _header(scene, project, start, effects=()):
    left_out = ", ".join(type(effect).__name__ for effect in effects)
    named = f"// This scene's post-processing, left out: {left_out}.\n" if effects else ""
    return named + textwrap.dedent(f"""\
        // Scene "{scene}" of the QDE project {project}, exported by QDE as a
        // Shadertoy "Image" shader: QDE's compiled map and its sphere tracer, with
        // the parameters, camera, lights and options baked in. The scene's time is
        // {_literal(start)} s + iTime. Post-processing, which QDE runs as passes of
        // its own after this one, is left out. The scene is its author's; Shadertoy
        // licenses a shader whose author names no licence under CC BY-NC-SA 3.0.
        """)@}

Shadertoy calls \texttt{mainImage} once per pixel.  It sets the frame's
values, hands the pixel's position to the tracer, runs the tracer's
\texttt{main} (renamed \texttt{qde\_render\_pixel}) and returns its colour.
The tracer's second output, the raw data of the debug views, is computed
and dropped.

@d Call the tracer from Shadertoy's entry point
@{_MAIN_IMAGE = """void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    qde_setup(iResolution.xy, START + iTime);
    qde_frag_coord = vec4(fragCoord, 0.0, 1.0);
    qde_render_pixel();
    fragColor = render_colour;
}
"""@}

\subsection{The values of a frame}

One object collects what the export derives from the graph: the topology,
the scene bound at the world's origin (its constant slots are those of
every time), and the curve functions it has written so far.

@d Bake a scene's values into GLSL expressions of time
@{class _SceneValues:
    """The values of a scene's graph as GLSL: numbers where they are constant,
    expressions of the setup's argument `time` where they are animated."""

    def __init__(self, graph):
        self.graph = graph
        self.topology = Topology.of(graph)
        self.compiled = self.topology.bind(graph, WORLD_ORIGIN, 0.0)
        self.curves = _CurveFunctions()
        self.measures = []

    @<Read an input as GLSL at the scene's time@>

    @<Read the fields of a node's record as GLSL@>

    @<Write the live slots as expressions of time@>

    @<Measure the boxes and derived values in GLSL@>

    @<Write the function that sets the values of a frame@>

    @<Place the camera from its fields@>

    @<Set the lights and the materials from their fields@>@}

An input is read as the floats that encode it in the shader
(\texttt{Input.encode}), each a number or a GLSL expression, following
\texttt{Node.value\_at} step by step.

@d Read an input as GLSL at the scene's time
@{def parts(self, node, name):
    """The floats that encode input name of node at the scene's time: numbers where
    they are constant, GLSL expressions of time where they are animated."""
    entry = node.definition.input(name)
    constant = entry.encode(node.value(name))
    curves = node.curves.get(name)
    if curves is None:
        return list(constant)
    parts = [part if curve is None else _in_range(entry, self.curves.call(curve))
             for curve, part in zip(curves, constant)]
    if entry.type == "int":
        return [f"roundEven({parts[0]})"]
    if entry.direction:
        self.curves.uses("direction")
        chosen = f"qde_direction({_vector(parts)}, {_vector(constant)})"
        return [f"{chosen}.{'xyzw'[i]}" for i in range(len(parts))]
    return parts

def value(self, node, name):
    """Input name of node as one GLSL value of its type (float or vecN)."""
    return _vector(self.parts(node, name))@}

A node that makes a record (a camera, a light, a material) fills the
record's fields from its inputs of the same names and from its
definition's constants, as \texttt{make\_record} does; a field that neither
gives keeps the record type's default.

@d Read the fields of a node's record as GLSL
@{def fields(self, node, record_type):
    """The fields of the record_type that node makes: GLSL values, or the
    definition's constants as they are."""
    names = {entry.name for entry in node.definition.parameters}
    fields = {}
    for field in dataclasses.fields(record_type):
        if field.name in names:
            fields[field.name] = self.value(node, field.name)
        elif field.name in node.definition.constants:
            fields[field.name] = node.definition.constants[field.name]
        else:
            fields[field.name] = _vector(_floats(field.default))
    return fields

def makers(self, kind):
    """The reached nodes that make records of kind, in the compiler's order."""
    nodes = [self.graph.node(node_id) for node_id in self.topology.records]
    return [node for node in nodes if node.definition.record == kind]@}

The live slots are written in the order in which
\texttt{Topology.bind} fills the parameters: first the inputs and the
Lipschitz factors, node by node, then the frames, callers first.  A frame
is a list of three parts; \texttt{\_minus} subtracts two of them part by
part, in double precision where both are numbers, as binding does.  Only
the live slots are kept; the others are in the constant array already.
A derived value (section~\ref{sec:bounds}) is read from a variable of the
setup, which the next section computes.  The box of an input that a union may skip
(chapter~\ref{chap:bounds}) is, where it changes with time, the box of all
space, which never skips: the export gives up that saving for animated
boxes rather than compute them per frame in the shader.

@d Write the live slots as expressions of time
@{def live_slots(self):
    """The live slots of the map as GLSL expressions of time, slot -> expression."""
    slots, live = {}, set(self.compiled.live)
    for reached in self.topology.nodes:
        node = self.graph.node(reached.node_id)
        for name, (first, entry) in reached.slots.items():
            if isinstance(entry, Derived):
                slots.update(enumerate(self.derived(reached, entry), first))
            elif entry is not None:
                slots.update(enumerate(self.parts(node, name), first))
            elif first in live:
                slots[first] = self.lipschitz(reached, node)
    frames, moved = {self.topology.sink: [0.0, 0.0, 0.0]}, {}
    for fold in self.topology.folds:
        frame = frames[fold.node_id] = _minus(frames[fold.caller],
                                              moved.get(fold.caller, [0.0] * 3))
        if fold.move is not None:
            move = self.parts(self.graph.node(fold.node_id), fold.move)
            moved[fold.node_id] = move
            slots.update(enumerate([0.0] * 3 if fold.carries else _minus(move, frame),
                                   fold.slot))
    for unfolding in self.topology.unfoldings:
        slots.update(enumerate(frames[unfolding.caller], unfolding.slot))
    for skip in self.topology.skips:
        slots.update(enumerate([-1e20] * 3 + [1e20] * 3 + [0.0], skip.slot))
    return {slot: slots[slot] for slot in self.compiled.live}

def lipschitz(self, reached, node):
    """The Lipschitz factor of a reached node as a GLSL expression of its inputs."""
    names = {entry.name: self.value(node, entry.name)
             for entry in node.definition.parameters}
    tree = ast.parse(reached.definition.lipschitz.text.strip(), mode="eval")
    return _Formula(names, reached.node_id).glsl(tree.body)@}

A derived value that changes with time depends on the node's inputs and on
the boxes of the shapes below it, which change with theirs.  The setup
therefore measures, once per frame as \texttt{Topology.bind} does, every
reached node's box and derived values, in the walk's order, each in a
variable named after the node's function; the formulas are the
definitions' own, written in GLSL as the Lipschitz factors are, and a box
that is empty on one axis becomes the empty box, as on the CPU.  Only a
scene with a live derived value gets these lines.

@d Measure the boxes and derived values in GLSL
@{def derived(self, reached, entry):
    """The parts of a reached node's derived value, read from the setup's variables."""
    if not self.measures:
        self.measure()
    variable = f"{reached.function}_{entry.name}"
    return [variable] if entry.size == 1 else [f"{variable}.{c}" for c in "xyz"]

def measure(self):
    """The setup's lines that compute every reached node's box and derived values."""
    boxes = {EMPTY: ("vec3(1e20)", "vec3(-1e20)")}
    for reached in self.topology.nodes:
        node, tag = self.graph.node(reached.node_id), reached.function
        names = {entry.name: self.value(node, entry.name)
                 for entry in node.definition.parameters}
        for port, function in reached.calls.items():
            names[f"{port}_low"], names[f"{port}_high"] = boxes[function]
        formula = _Formula(names, reached.node_id, "box")
        for entry in node.definition.derived:
            kind = "float" if entry.size == 1 else "vec3"
            self.measures.append(f"{kind} {tag}_{entry.name} = "
                                 f"{formula.glsl(_tree(entry.formula))};")
            names[entry.name] = f"{tag}_{entry.name}"
        boxes[tag] = ("vec3(-1e20)", "vec3(1e20)")
        if node.definition.bounds is not None:
            low, high = (formula.glsl(_tree(c)) for c in node.definition.bounds)
            self.measures += [f"vec3 {tag}_low = {low};", f"vec3 {tag}_high = {high};",
                              f"if (any(greaterThan({tag}_low, {tag}_high))) "
                              f"{{ {tag}_low = vec3(1e20); {tag}_high = vec3(-1e20); }}"]
            boxes[tag] = (f"{tag}_low", f"{tag}_high")@}

The setup writes the globals of one frame: the scene's time (the
renderer's \texttt{render\_time}, which a node's form may read), the
resolution, the live slots, the camera, the lights and the materials.

@d Write the function that sets the values of a frame
@{def setup(self):
    """The GLSL function qde_setup(resolution, time) that sets a frame's globals."""
    lines = ["render_time = time;", "render_resolution = resolution;"]
    live = self.live_slots()
    lines += self.measures + [f"qde_live[{index}] = {_scalar(live[slot])};"
                              for index, slot in enumerate(self.compiled.live)]
    lines += self.camera_lines() + self.light_lines() + self.material_lines()
    body = textwrap.indent("\n".join(_wrapped(line) for line in lines), "    ")
    return f"void qde_setup(vec2 resolution, float time)\n{{\n{body}\n}}\n"@}

The camera is the first one the output reaches, or the default camera
when it reaches none; its frame is the one of the formula above, with the
eye relative to the world's origin.

@d Place the camera from its fields
@{def camera_lines(self):
    """The lines of the setup that set the camera's globals."""
    cameras = self.makers("camera")
    if cameras:
        fields = self.fields(cameras[0], Camera)
    else:
        fields = {field.name: _vector(_floats(getattr(Camera(), field.name)))
                  for field in dataclasses.fields(Camera)}
    return [f"vec3 eye = {fields['position']};",
            f"vec3 forward = normalize({fields['target']} - eye);",
            f"vec3 right = normalize(cross(forward, {fields['up']}));",
            "render_eye = eye;",
            "render_right = right;",
            "render_up = cross(right, forward);",
            "render_forward = forward;",
            f"render_tan_half_fov = tan(radians({fields['fov_degrees']}) / 2.0);",
            "render_pixel_angle = 2.0 * render_tan_half_fov / resolution.y;"]@}

A light's kind is a constant of its definition, so whether it is a point
light is known at export time and sits in a constant array; its vector and
radiance are set per frame.  The materials come in the compiler's order,
after the default material at index~0.

@d Set the lights and the materials from their fields
@{def light_lines(self):
    """The lines of the setup that set the lights' vectors and radiances."""
    lines = []
    for index, node in enumerate(self.makers("light")):
        fields = self.fields(node, Light)
        point = fields["kind"] == "point"
        vector = fields["position"] if point else f"-normalize({fields['direction']})"
        lines += [f"render_light_vector[{index}] = {vector};",
                  f"render_light_radiance[{index}] = "
                  f"{fields['intensity']} * {fields['colour']};"]
    return lines

def material_lines(self):
    """The lines of the setup that set the materials' colours and highlights."""
    default = {field.name: _vector(_floats(getattr(Material(), field.name)))
               for field in dataclasses.fields(Material)}
    tables = [default] + [self.fields(self.graph.node(r.node_id), Material)
                          for r in self.topology.nodes if r.material]
    lines = []
    for index, fields in enumerate(tables):
        lines += [f"render_material_colour[{index}] = {fields['colour']};",
                  f"render_material_highlight[{index}] = "
                  f"vec2({fields['specular']}, {fields['shininess']});"]
    return lines@}

\subsection{Numbers, vectors and ranges}

A number is written with nine significant digits, which is what a float32
needs to come back unchanged from its decimal form, and with a point or an
exponent, so that it is a float literal in GLSL ES too; a value that is
not finite cannot be a literal and is refused.  A part is a
number or a GLSL expression; a vector of parts is a constructor; the range
of an input becomes \texttt{clamp}, \texttt{max} or \texttt{min}.  Long
lines (the constant array of the parameters, a setup line) are wrapped at
spaces, never inside a comment.

@d Write numbers and vectors as GLSL
@{def _literal(number):
    number = float(number)
    if not math.isfinite(number):
        raise ValueError(f"the value {number} is not finite; a shader cannot hold it")
    text = f"{number:.9g}"
    return text if "." in text or "e" in text else text + ".0"


def _scalar(part):
    return part if isinstance(part, str) else _literal(part)


def _vector(parts):
    parts = [_scalar(part) for part in parts]
    return parts[0] if len(parts) == 1 else f"vec{len(parts)}({', '.join(parts)})"


def _floats(value):
    values = value if isinstance(value, (tuple, list)) else [value]
    return [float(v) for v in values]


def _minus(a, b):
    return [float(x - y) if not isinstance(x, str) and not isinstance(y, str)
            else f"({_scalar(x)} - {_scalar(y)})" for x, y in zip(a, b)]


def _in_range(entry, expression):
    low, high = entry.minimum, entry.maximum
    if low is not None and high is not None:
        return f"clamp({expression}, {_literal(low)}, {_literal(high)})"
    if low is not None:
        return f"max({expression}, {_literal(low)})"
    return expression if high is None else f"min({expression}, {_literal(high)})"


def _wrapped(text, width=86):
    return "\n".join(textwrap.fill(line, width, subsequent_indent="        ",
                                   break_long_words=False, break_on_hyphens=False)
                     if len(line) > width and "//" not in line else line
                     for line in text.split("\n"))@}

\subsection{Lipschitz factors in GLSL}

The formula is parsed as one Python expression, as the formula language
parses it, and written back node by node.

@d Write a Lipschitz formula in GLSL
@{def _tree(formula):
    return ast.parse(formula.text.strip(), mode="eval").body


class _Formula:
    """A Lipschitz formula of the formula language, written in GLSL."""

    OPERATORS = {ast.Add: "+", ast.Sub: "-", ast.Mult: "*", ast.Div: "/"}
    FUNCTIONS = {"round": "roundEven"}
    COMPARISONS = {ast.Lt: "<", ast.LtE: "<=", ast.Gt: ">", ast.GtE: ">="}

    def __init__(self, names, place, what="Lipschitz factor"):
        self.names, self.place, self.what = names, place, what

    def glsl(self, tree):
        """The GLSL of the syntax tree of an expression."""
        if isinstance(tree, ast.Name) and tree.id in self.names:
            return f"({self.names[tree.id]})"
        if isinstance(tree, ast.Constant) and type(tree.value) in (int, float):
            return _literal(tree.value)
        if isinstance(tree, ast.Name) and tree.id in CONSTANTS:
            return _literal(CONSTANTS[tree.id])
        if isinstance(tree, ast.IfExp):
            return (f"({self.glsl(tree.test)} ? {self.glsl(tree.body)} : "
                    f"{self.glsl(tree.orelse)})")
        if isinstance(tree, ast.Compare) and type(tree.ops[0]) in self.COMPARISONS:
            operator = self.COMPARISONS[type(tree.ops[0])]
            right = self.glsl(tree.comparators[0])
            return f"({self.glsl(tree.left)} {operator} {right})"
        if isinstance(tree, ast.Attribute):
            return f"{self.glsl(tree.value)}.{tree.attr}"
        if isinstance(tree, ast.UnaryOp) and isinstance(tree.op, ast.USub):
            return f"(-{self.glsl(tree.operand)})"
        if isinstance(tree, ast.BinOp) and type(tree.op) in self.OPERATORS:
            operator = self.OPERATORS[type(tree.op)]
            return f"({self.glsl(tree.left)} {operator} {self.glsl(tree.right)})"
        if isinstance(tree, ast.BinOp) and isinstance(tree.op, ast.Pow):
            base = self.glsl(tree.left)
            if isinstance(tree.right, ast.Constant) and tree.right.value == 2:
                return f"({base} * {base})"
            return f"pow({base}, {self.glsl(tree.right)})"
        if isinstance(tree, ast.Call) and isinstance(tree.func, ast.Name):
            name = self.FUNCTIONS.get(tree.func.id, tree.func.id)
            return f"{name}({', '.join(self.glsl(a) for a in tree.args)})"
        raise ValueError(f"{self.place}: its {self.what} changes with time and "
                         f"uses {ast.unparse(tree)!r}, which the export cannot write "
                         "in GLSL")@}

\section{Curves in GLSL}
\label{sec:curves-in-glsl}

Each animation curve becomes one GLSL function, \texttt{qde\_curve$k$} of
the time $t$, that computes what \texttt{Curve.value}
(chapter~\ref{chap:curves}) computes, in the same steps.  First the
extrapolation brings $t$ into $[t_0, t_n]$, the times of the first and
the last key: a held side clamps, a cycled side takes
\[
  t \mapsto \min\bigl(t_0 + \operatorname{mod}(t - t_0,\; t_n - t_0),\; t_n\bigr),
\]
where GLSL's $\operatorname{mod}(x, y) = x - y\lfloor x/y\rfloor$ is
Python's \texttt{\%} for a positive $y$.  Then a chain of comparisons
finds the segment $[t_i, t_{i+1})$, and the segment's interpolation gives
the value at $s = (t - t_i)/(t_{i+1} - t_i)$: $v_i$ for a constant key,
$v_i + (v_{i+1} - v_i)\,s$ for a linear one, and for the other two:

\emph{Smooth} is the cubic Hermite polynomial
\[
  h(s) = (2s^3 - 3s^2 + 1)\,v_i + (s^3 - 2s^2 + s)\,d_i
       + (3s^2 - 2s^3)\,v_{i+1} + (s^3 - s^2)\,d_{i+1},
\]
clamped to $[\min(v_i, v_{i+1}), \max(v_i, v_{i+1})]$, with the slopes $d$
of the Fritsch--Butland rule~\cite{fritsch-butland-1984} times the segment's
length.  The slopes depend on the keys only, so the CPU computes them, with
the curves chapter's own function, and the GLSL holds them as constants.

\emph{Bezier} is the cubic with control values $v_i$, $v_i + \Delta v_1$,
$v_{i+1} + \Delta v_2$, $v_{i+1}$, whose time is a cubic of the curve
parameter $u$ too; the value at $s$ needs the $u$ at which the time reaches
$s$.  The GLSL solves for it as the curves chapter does, with Newton steps
kept inside a bracket that each step halves at least, in float32, for
at most 64 steps.  The handles, scaled where they overlap
in time, are the curves chapter's \texttt{\_bezier\_handles}, so the two
cannot disagree about them.

@d Write the curves as GLSL functions of time
@{class _CurveFunctions:
    """The GLSL functions of a scene's curves, one per curve, and the helpers that
    they use."""

    def __init__(self):
        self._names, self._texts, self._helpers = {}, [], set()

    def call(self, curve):
        """The GLSL call of curve's function at time; the function is written once."""
        name = self._names.get(id(curve))
        if name is None:
            name = self._names[id(curve)] = f"qde_curve{len(self._names) + 1}"
            self._texts.append(self._function(name, curve))
        return f"{name}(time)"

    def uses(self, helper):
        """Note that the shader needs the helper function called helper."""
        self._helpers.add(helper)

    def functions(self):
        """The helpers that the curves use, then the curves' functions."""
        helpers = [text for name, text in _HELPERS if name in self._helpers]
        return helpers + self._texts

    @<Write the function of one curve@>

    @<Write the value of one segment of a curve@>


@<Evaluate Hermite and Bezier segments in GLSL@>@}

@d Write the function of one curve
@{def _function(self, name, curve):
    keys = curve.keys
    first, last = _literal(keys[0].time), _literal(keys[-1].time)
    lines = []
    if len(keys) > 1:
        for side, outside in (("before", f"t < {first}"), ("after", f"t > {last}")):
            if getattr(curve, side) == "cycle":
                lines.append(f"if ({outside}) t = min({first} + mod(t - {first}, "
                             f"{_literal(keys[-1].time - keys[0].time)}), {last});")
        lines.append(f"t = clamp(t, {first}, {last});")
        slopes = _smooth_slopes(keys)
        for index in range(len(keys) - 1):
            lines.append(f"if (t < {_literal(keys[index + 1].time)}) "
                         f"return {self._segment(keys, slopes, index)};")
    lines.append(f"return {_literal(keys[-1].value)};")
    body = textwrap.indent("\n".join(_wrapped(line) for line in lines), "    ")
    return f"float {name}(float t)\n{{\n{body}\n}}\n"@}

@d Write the value of one segment of a curve
@{def _segment(self, keys, slopes, index):
    start, end = keys[index], keys[index + 1]
    v0, v1 = _literal(start.value), _literal(end.value)
    span = end.time - start.time
    s = f"(t - {_literal(start.time)}) / {_literal(span)}"
    if start.interpolation == "constant":
        return v0
    if start.interpolation == "linear":
        return f"{v0} + {_literal(end.value - start.value)} * ({s})"
    if start.interpolation == "smooth":
        self.uses("hermite")
        low, high = sorted((start.value, end.value))
        d0, d1 = slopes[index] * span, slopes[index + 1] * span
        return (f"clamp(qde_hermite({v0}, {v1}, {_literal(d0)}, {_literal(d1)}, "
                f"{s}), {_literal(low)}, {_literal(high)})")
    self.uses("bezier")
    (dt1, dv1), (dt2, dv2) = _bezier_handles(start, end, span)
    return (f"qde_bezier({v0}, {_literal(start.value + dv1)}, "
            f"{_literal(end.value + dv2)}, {v1}, {_literal(dt1 / span)}, "
            f"{_literal(-dt2 / span)}, {s})")@}

The helpers are GLSL twins of the curves chapter's \texttt{\_hermite} and
\texttt{\_bezier\_parameter}, and of the rule of \texttt{Node.value\_at}
that keeps a direction's static value where its curves reach the zero
vector.  The Bezier solver stops where a step moves $u$ by at most
$10^{-7}$, about the spacing of float32 numbers below 1.

@d Evaluate Hermite and Bezier segments in GLSL
@{_HELPERS = (
    ("hermite", """float qde_hermite(float v0, float v1, float d0, float d1, float s)
{
    float s2 = s * s;
    float s3 = s2 * s;
    return (2.0 * s3 - 3.0 * s2 + 1.0) * v0 + (s3 - 2.0 * s2 + s) * d0
        + (3.0 * s2 - 2.0 * s3) * v1 + (s3 - s2) * d1;
}
"""),
    ("bezier", """float qde_bezier(float v0, float c0, float c1, float v1,
                 float a, float b, float x)
{
    float low = 0.0, high = 1.0, u = x;
    for (int i = 0; i < 64; ++i) {
        float r = 1.0 - u;
        float error = 3.0 * r * u * (r * a + u * (1.0 - b)) + u * u * u - x;
        if (error == 0.0) {
            break;
        }
        low = error < 0.0 ? u : low;
        high = error < 0.0 ? high : u;
        float slope = 3.0 * (r * r * a + 2.0 * r * u * (1.0 - a - b) + u * u * b);
        float newton = slope > 0.0 ? u - error / slope : -1.0;
        float following = low < newton && newton < high ? newton : 0.5 * (low + high);
        bool settled = abs(following - u) <= 1e-7;
        u = following;
        if (settled) {
            break;
        }
    }
    float r = 1.0 - u;
    return r * r * r * v0 + 3.0 * r * r * u * c0 + 3.0 * r * u * u * c1
        + u * u * u * v1;
}
"""),
    ("direction", """vec3 qde_direction(vec3 v, vec3 fallback)
{
    return dot(v, v) > 1e-12 ? v : fallback;
}
"""))@}

\section{The tracer without uniforms}
\label{sec:uniforms-to-constants}

The tracer declares its inputs as uniforms, one per line, in the form
\texttt{uniform TYPE NAME;} or \texttt{uniform TYPE NAME[SIZE];}, and its
two outputs with \texttt{layout(location = $n$) out vec4 NAME;}.  The export
rewrites these lines and nothing else.  A uniform that changes from frame
to frame (the resolution, the camera, the lights' vectors and radiances,
the materials) becomes a global of the same name, which
\texttt{qde\_setup} writes.  Every other uniform becomes a constant with the
value that \texttt{frame\_uniforms} gives it, the renderer's own list, so
that an option added to the renderer is exported without a change here; an
array constant is padded with zeros to the size the tracer declares for
it.  The outputs become globals, \texttt{gl\_FragCoord} the global
\texttt{qde\_frag\_coord} that \texttt{mainImage} sets, and \texttt{main}
becomes \texttt{qde\_render\_pixel}; the renaming uses the compiler's
tokenizer (section~\ref{sec:substitution}), so no other name changes.

@d Turn the tracer's uniforms into constants and globals
@{_UNIFORM = re.compile(r"^uniform (\w+) (\w+)(?:\[(\w+)\])?;$", re.MULTILINE)
_OUTPUT = re.compile(r"^layout\(location = \d+\) out (vec4 \w+;)$", re.MULTILINE)
_SIZE = re.compile(r"^const int (\w+) = (\d+);$", re.MULTILINE)
_WIDTHS = {"int": 1, "float": 1, "vec2": 2, "vec3": 3, "vec4": 4}
PER_FRAME = ("render_resolution", "render_eye", "render_right", "render_up",
             "render_forward", "render_tan_half_fov", "render_pixel_angle",
             "render_light_vector", "render_light_radiance", "render_material_colour",
             "render_material_highlight")


def _tracer_declarations(body, values):
    """The tracer's text with constants and globals for its uniforms and outputs."""
    sizes = {name: int(size) for name, size in _SIZE.findall(body)}

    def declaration(found):
        kind, name, size = found.groups()
        if name in PER_FRAME:
            return f"{kind} {name}{f'[{size}]' if size else ''};"
        if name not in values:
            raise ValueError(f"the tracer's uniform {name} is neither set per frame "
                             "by the export nor given a value by frame_uniforms")
        if size is None:
            return f"const {kind} {name} = {_constant(kind, values[name])};"
        rows = numpy.asarray(values[name], float).reshape(-1, _WIDTHS[kind]).tolist()
        rows += [[0.0] * _WIDTHS[kind]] * (sizes[size] - len(rows))
        items = ", ".join(_constant(kind, row) for row in rows)
        return _wrapped(f"const {kind} {name}[{size}] = {kind}[{size}]({items});")
    body = _OUTPUT.sub(r"\1", _UNIFORM.sub(declaration, body))
    return substitute(body, {"gl_FragCoord": "qde_frag_coord",
                             "main": "qde_render_pixel"})


def _constant(kind, value):
    parts = numpy.asarray(value, dtype=float).reshape(-1).tolist()
    if kind == "int":
        return str(int(parts[0]))
    if kind == "float":
        return _literal(parts[0])
    return f"{kind}({', '.join(_literal(part) for part in parts)})"@| PER_FRAME @}

GLSL ES 3.00 reserves words for future use that GLSL 3.30 lets a program
name its variables with~\cite{glsl-es-300}.  The export renames each of
them, wherever the map or the tracer uses one as a name, to itself with
the prefix \texttt{qde\_}, which no node's form or tracer name begins with
otherwise.

@d Rename the words that GLSL ES reserves
@{_ES_RESERVED = ("sample", "patch", "subroutine", "common", "partition", "active",
                "filter", "resource", "coherent", "restrict", "readonly", "writeonly",
                "buffer", "shared", "atomic_uint")


def _with_es_names(text):
    return substitute(text, {word: f"qde_{word}" for word in _ES_RESERVED})@}

\section{The exported shader of a small scene}
\label{sec:shadertoy-listing}

The project \texttt{qde/projects/shadertoy.json} holds one small scene,
\texttt{Sampler}, made to exercise the export: a ground whose colour runs
through smooth keys past the top of its range (so the clamp to $[0, 1]$
matters) and cycles, a sphere whose radius has Bezier keys with handles of
its own, one key held constant, cycled on both sides, moved by a linear and
cycled translation, a twisted box whose twist, and with it its Lipschitz
factor, grows linearly, a camera that moves on an automatic Bezier curve
and zooms linearly from a key at 1~s (so that it holds before), and a point
light that swings along smooth keys from 1~s on, cycled before them, and a
directional light whose direction passes through the zero vector at 2~s,
where the light keeps its static direction.  Every interpolation and both
extrapolations are there, and every kind of derived slot.

@o qde/projects/shadertoy.json
@{{
  "version": 2,
  "timeline": {"fps": 30, "tempo": null, "loop": null,
               "clips": [{"scene": "Sampler", "start": 0, "duration": 6,
                          "offset": 0}]},
  "scenes": [
    {"name": "Sampler", "parent": null,
     "nodes": [
       @<Add the sampler's ground and ball@>,
       @<Add the sampler's twisted bar and their blend@>,
       @<Add the sampler's camera and lights@>,
       {"id": "out", "type": "output", "position": [800, 100], "inputs": {}}
     ],
     "connections": [
       {"from": "ground", "to": "ground_look", "input": "shape"},
       {"from": "ball", "to": "ball_place", "input": "shape"},
       {"from": "bar", "to": "bar_place", "input": "shape"},
       {"from": "ball_place", "to": "blend", "input": "a"},
       {"from": "bar_place", "to": "blend", "input": "b"},
       {"from": "blend", "to": "blend_look", "input": "shape"},
       {"from": "ground_look", "to": "join", "input": "a"},
       {"from": "blend_look", "to": "join", "input": "b"},
       {"from": "join", "to": "out", "input": "shape"},
       {"from": "camera", "to": "out", "input": "camera"},
       {"from": "lamp", "to": "out", "input": "lights"},
       {"from": "fill", "to": "out", "input": "lights"}
     ]}
  ]
}@}

The ground and the ball carry the smooth and the Bezier keys, the bar the
linear twist, and the camera and the lights the rest.

@d Add the sampler's ground and ball
@{{"id": "ground", "type": "plane", "position": [0, 0],
 "inputs": {"normal": [0.0, 1.0, 0.0], "offset": 0.0}},
{"id": "ground_look", "type": "material", "position": [150, 0],
 "inputs": {"colour": [0.55, 0.52, 0.48], "specular": 0.05, "shininess": 8.0},
 "animation": {"colour": [
   {"keys": [{"time": 0, "value": 0.4, "interpolation": "smooth"},
             {"time": 2, "value": 1.3, "interpolation": "smooth"},
             {"time": 3, "value": 0.9, "interpolation": "smooth"},
             {"time": 5, "value": 0.2}], "after": "cycle"},
   null, null]}},
{"id": "ball", "type": "sphere", "position": [0, 100], "inputs": {"radius": 0.6},
 "animation": {"radius": [
   {"keys": [{"time": 0, "value": 0.5, "interpolation": "bezier",
              "right": [0.4, 0.3]},
             {"time": 2, "value": 0.8, "interpolation": "bezier",
              "left": [-1.5, 0.1]},
             {"time": 3.5, "value": 0.55, "interpolation": "constant"},
             {"time": 4, "value": 0.7}],
    "before": "cycle", "after": "cycle"}]}},
{"id": "ball_place", "type": "translate", "position": [150, 100],
 "inputs": {"offset": [-0.8, 0.7, 0.0]},
 "animation": {"offset": [
   {"keys": [{"time": 0, "value": -1.2, "interpolation": "linear"},
             {"time": 3, "value": -0.4, "interpolation": "linear"},
             {"time": 6, "value": -1.2}], "after": "cycle"},
   null, null]}}@}

@d Add the sampler's twisted bar and their blend
@{{"id": "bar", "type": "twisted_box", "position": [0, 200],
 "inputs": {"half_size": [0.3, 0.7, 0.3], "twist": 1.0},
 "animation": {"twist": [
   {"keys": [{"time": 0, "value": 0.0, "interpolation": "linear"},
             {"time": 6, "value": 2.4}]}]}},
{"id": "bar_place", "type": "translate", "position": [150, 200],
 "inputs": {"offset": [0.9, 0.7, 0.0]}},
{"id": "blend", "type": "smooth_union", "position": [300, 150],
 "inputs": {"k": 0.25}},
{"id": "blend_look", "type": "material", "position": [450, 150],
 "inputs": {"colour": [0.78, 0.3, 0.16], "specular": 0.45, "shininess": 40.0}},
{"id": "join", "type": "union", "position": [600, 100], "inputs": {}}@}

@d Add the sampler's camera and lights
@{{"id": "camera", "type": "camera", "position": [600, 0],
 "inputs": {"position": [0.0, 1.8, 4.5], "target": [0.0, 0.6, 0.0],
            "up": [0.0, 1.0, 0.0], "fov_degrees": 45.0},
 "animation": {"position": [
   {"keys": [{"time": 0, "value": 0.0, "interpolation": "bezier"},
             {"time": 6, "value": 1.5}]},
   null, null],
               "fov_degrees": [
   {"keys": [{"time": 1, "value": 45.0, "interpolation": "linear"},
             {"time": 5, "value": 38.0}]}]}},
{"id": "lamp", "type": "point_light", "position": [600, 200],
 "inputs": {"position": [-3.0, 5.0, 3.0], "colour": [1.0, 0.93, 0.82],
            "intensity": 1.1},
 "animation": {"position": [null, null,
   {"keys": [{"time": 1, "value": 3.0, "interpolation": "smooth"},
             {"time": 3, "value": -2.0, "interpolation": "smooth"},
             {"time": 6, "value": 3.0}], "before": "cycle"}]}},
{"id": "fill", "type": "directional_light", "position": [600, 300],
 "inputs": {"direction": [-0.8, -0.5, -0.3], "colour": [0.55, 0.65, 1.0],
            "intensity": 0.4},
 "animation": {"direction": [
   {"keys": [{"time": 0, "value": -0.8, "interpolation": "linear"},
             {"time": 4, "value": 0.8}]},
   {"keys": [{"time": 0, "value": -0.5, "interpolation": "linear"},
             {"time": 4, "value": 0.5}]},
   {"keys": [{"time": 0, "value": -0.3, "interpolation": "linear"},
             {"time": 4, "value": 0.3}]}]}}@}

\texttt{make pdf} exports the scene at $t_0 = 0$ with
\texttt{python -m qde.bench.shadertoy\_listing}, which writes the shader to
\texttt{build/figures/shadertoy.glsl} and, wrapped for \LaTeX, to
\texttt{build/figures/shadertoy.tex}; this is the file, in full, as it
would be pasted into Shadertoy.

@o qde/bench/shadertoy_listing.py
@{# Tangled from chapters/shadertoy.w: edit the chapter, not this file.
"""python -m qde.bench.shadertoy_listing OUT.tex: the Sampler scene exported as a
Shadertoy shader, as OUT.glsl and wrapped in a verbatim environment as OUT.tex."""

@<Import for the Shadertoy listing@>

SAMPLER = Path(qde.__file__).parent / "projects" / "shadertoy.json"


def main(argv=None):
    """Write the listing of the thesis; returns the exit status."""
    arguments = sys.argv[1:] if argv is None else argv
    if len(arguments) != 1 or not arguments[0].endswith(".tex"):
        print("usage: python -m qde.bench.shadertoy_listing OUT.tex", file=sys.stderr)
        return 2
    output = Path(arguments[0])
    scene = load_project(SAMPLER).scenes.find("Sampler")
    text = shadertoy_shader(scene, SAMPLER.name)
    write_file(output.with_suffix(".glsl"), text)
    write_file(output, "{\\footnotesize\n\\begin{verbatim}\n" + text
               + "\\end{verbatim}\n}\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())@}

\input{figures/shadertoy.tex}

\section{Running it as Shadertoy does}
\label{sec:shadertoy-run}

To know that the file works on Shadertoy without a browser, QDE runs it as
Shadertoy does: behind the site's prelude, which declares all of the
uniforms of an Image shader and ends in a \texttt{main} that calls
\texttt{mainImage}, compiled as GLSL ES 3.00 in the headless context
(Mesa's llvmpipe accepts GLSL ES in a desktop context), with a GLSL ES
vertex shader of its own, and drawn with \texttt{iResolution} and
\texttt{iTime} set.  The tests and the benchmark below share the code,
which lives in the benchmark's module.

@o qde/bench/shadertoy.py
@{# Tangled from chapters/shadertoy.w: edit the chapter, not this file.
"""python -m qde.bench.shadertoy: the demo's scenes exported and run as Shadertoy
runs them, against QDE's renderer: agreement and time per frame
(build/bench/shadertoy.csv, shadertoy_numbers.tex)."""

@<Import for the Shadertoy benchmark@>

OUTPUT = Path("build") / "bench" / "shadertoy.csv"
DEMO = Path(qde.__file__).parent / "projects" / "demo.json"
SIZE, RUNS, TIME = (640, 360), 9, 1.0


@<Declare the inputs of a Shadertoy Image shader and its main@>


@<Compile and link a GLSL ES program@>


@<Run an exported shader as Shadertoy runs it@>


@<Measure an export against QDE's renderer@>


@<Run the Shadertoy benchmark@>


if __name__ == "__main__":
    main()@}

The prelude follows the list of inputs on Shadertoy's page of
instructions~\cite{shadertoy-howto}; the \texttt{main} after the file is
the one the site appends.

@d Run an exported shader as Shadertoy runs it
@{def draw_es(program, target, width, height, **uniforms):
    """Draw program over target at width x height; uniforms are floats or vec3s."""
    target.bind(width, height)
    GL.glUseProgram(program)
    for name, value in uniforms.items():
        location = GL.glGetUniformLocation(program, name)
        if numpy.size(value) == 3:
            GL.glUniform3f(location, *value)
        else:
            GL.glUniform1f(location, value)
    vertices = GL.glGenVertexArrays(1)
    GL.glBindVertexArray(vertices)
    GL.glDrawArrays(GL.GL_TRIANGLES, 0, 3)
    GL.glDeleteVertexArrays(1, [vertices])


def es_picture(program, width, height, **uniforms):
    """What program draws over a new width x height float target, row 0 on top."""
    target = FloatTarget(1)
    try:
        draw_es(program, target, width, height, **uniforms)
        return target.read(0)
    finally:
        target.delete()


def shadertoy_program(text):
    """An exported shader behind Shadertoy's prelude and main, compiled and linked."""
    return es_program(SHADERTOY_PRELUDE + text + SHADERTOY_MAIN)


def shadertoy_picture(text, time, width, height):
    """The picture of an exported shader at iTime time, as Shadertoy draws it."""
    program = shadertoy_program(text)
    try:
        return es_picture(program, width, height, iResolution=(width, height, 1.0),
                          iTime=time)[..., :3]
    finally:
        GL.glDeleteProgram(program)@| draw_es es_picture shadertoy_program shadertoy_picture @}

@d Declare the inputs of a Shadertoy Image shader and its main
@{SHADERTOY_PRELUDE = """#version 300 es
precision highp float;
precision highp int;
precision mediump sampler3D;
uniform vec3 iResolution;
uniform float iTime;
uniform float iTimeDelta;
uniform float iFrameRate;
uniform int iFrame;
uniform float iChannelTime[4];
uniform vec3 iChannelResolution[4];
uniform vec4 iMouse;
uniform sampler2D iChannel0;
uniform sampler2D iChannel1;
uniform sampler2D iChannel2;
uniform sampler2D iChannel3;
uniform vec4 iDate;
uniform float iSampleRate;
out vec4 shadertoy_colour;
"""
SHADERTOY_MAIN = """
void main()
{
    vec4 colour = vec4(0.0, 0.0, 0.0, 1.0);
    mainImage(colour, gl_FragCoord.xy);
    colour.w = 1.0;
    shadertoy_colour = colour;
}
"""@}

The vertex shader is the renderer's full-screen triangle, in GLSL ES.

@d Compile and link a GLSL ES program
@{ES_VERTEX_SHADER = FULL_SCREEN_VERTEX_SHADER.replace("#version 330 core",
                                                     "#version 300 es")


def es_program(fragment):
    """A linked GL program of the GLSL ES vertex shader and fragment; ShaderError
    with the driver's log if it does not compile."""
    headless_context()
    shaders = []
    for kind, text in ((GL.GL_VERTEX_SHADER, ES_VERTEX_SHADER),
                       (GL.GL_FRAGMENT_SHADER, fragment)):
        shader = GL.glCreateShader(kind)
        GL.glShaderSource(shader, text)
        GL.glCompileShader(shader)
        if not GL.glGetShaderiv(shader, GL.GL_COMPILE_STATUS):
            log = GL.glGetShaderInfoLog(shader).decode(errors="replace")
            for made in [*shaders, shader]:
                GL.glDeleteShader(made)
            raise ShaderError(f"GLSL ES: {log.strip()}")
        shaders.append(shader)
    program = GL.glCreateProgram()
    for shader in shaders:
        GL.glAttachShader(program, shader)
        GL.glDeleteShader(shader)
    GL.glLinkProgram(program)
    if not GL.glGetProgramiv(program, GL.GL_LINK_STATUS):
        log = GL.glGetProgramInfoLog(program).decode(errors="replace")
        GL.glDeleteProgram(program)
        raise ShaderError(f"GLSL ES: {log.strip()}")
    return program@| es_program @}

The benchmark exports each scene of the demo and measures, at
640$\times$360 and scene time 1~s (where every scene is animated), two
things: how well the exported picture agrees with QDE's renderer, as the
share of pixels within $2/255$ and the largest difference of a colour
channel, and what a frame costs, for the exported program and for the
renderer's constant program (section~\ref{sec:constant-parameters}), each
drawn into its float target and finished with \texttt{glFinish}, with no
read-back.  Both programs are compiled and have drawn once before the
clock starts; the two are timed in turn, nine times each, and the
medians and their ratio are reported.

@d Measure an export against QDE's renderer
@{def measure(scene, time=TIME, size=SIZE, runs=RUNS):
    """(share of pixels within 2/255, largest difference in 1/255, median ms per frame
    of the export, of QDE's renderer) for scene at time."""
    width, height = size
    program = shadertoy_program(shadertoy_shader(scene, DEMO.name))
    renderer = Renderer(constant_parameters=True)
    one, two = FloatTarget(1), FloatTarget(2)
    inputs = {"iResolution": (width, height, 1.0), "iTime": time}
    try:
        renderer.set_scene(SceneAnimation(scene).at(time))
        ours = renderer.render(width, height, time=time).colour[..., :3]
        theirs = es_picture(program, width, height, **inputs)[..., :3]
        difference = numpy.abs(ours - theirs).max(axis=-1)
        draws = {"export": lambda: draw_es(program, one, width, height, **inputs),
                 "qde": lambda: (two.bind(width, height),
                                 renderer.draw(width, height, time=time))}
        times = {name: [] for name in draws}
        for _ in range(runs):
            for name, draw in draws.items():
                start = time_module.perf_counter()
                draw()
                GL.glFinish()
                times[name].append(1000.0 * (time_module.perf_counter() - start))
    finally:
        renderer.delete()
        one.delete()
        two.delete()
        GL.glDeleteProgram(program)
    share = float(numpy.mean(difference <= 2.0 / 255.0))
    return (share, 255.0 * float(difference.max()),
            statistics.median(times["export"]), statistics.median(times["qde"]))@}

@d Run the Shadertoy benchmark
@{def main():
    headless_context()
    machine = (f"{processor()}, {os.cpu_count()} cores, "
               f"{GL.glGetString(GL.GL_RENDERER).decode()}")
    rows = [(scene.name, *measure(scene)) for scene in load_project(DEMO).scenes]
    write_csv(OUTPUT, [("scene", "share_within_2", "max_difference_255", "export_ms",
                        "qde_ms"),
                       *[(n, f"{a:.5f}", f"{d:.2f}", f"{e:.1f}", f"{q:.1f}")
                         for n, a, d, e, q in rows]])
    special = {c: "\\" + c for c in "&%$#_{}"}
    lines = [f"\\newcommand{{\\shadertoyMachine}}"
             f"{{{''.join(special.get(c, c) for c in machine)}}}",
             f"\\newcommand{{\\shadertoySize}}{{{SIZE[0]}$\\times${SIZE[1]}}}",
             f"\\newcommand{{\\shadertoyComparison}}{{{_comparison(rows)}}}",
             "\\newcommand{\\shadertoyRows}{"
             + "".join(f"{n} & {100 * a:.2f} & {d:.1f} & {e:.0f} & {q:.0f} & "
                       f"{e / q:.2f} \\\\ " for n, a, d, e, q in rows) + "}"]
    write_file(OUTPUT.with_name("shadertoy_numbers.tex"), "\n".join(lines) + "\n")
    print(f"Shadertoy export on {machine}, {SIZE[0]}x{SIZE[1]}, medians of {RUNS}; "
          f"written to {OUTPUT}")
    print("scene within_2/255 max_diff/255 export_ms qde_ms ratio")
    for n, a, d, e, q in rows:
        print(f"{n:12s} {100 * a:9.2f}% {d:8.1f} {e:9.1f} {q:7.1f} {e / q:6.2f}")


def _comparison(rows):
    ratios = [e / q for _, _, _, e, q in rows]
    if max(ratios) < 1.0:
        return "less time than the renderer's program on every scene"
    if min(ratios) > 1.0:
        return "more time than the renderer's program on every scene"
    return "about as much time as the renderer's program, less on some scenes"@}

\input{bench/shadertoy_numbers.tex}

\begin{table}[ht]
\centering
\begin{tabular}{@@{}lrrrrr@@{}}
\toprule
Scene & within $2/255$ (\%) & largest difference ($1/255$) & export (ms) &
  QDE (ms) & ratio \\
\midrule
\shadertoyRows
\bottomrule
\end{tabular}
\caption{The demo's scenes exported and run as Shadertoy runs them, against
QDE's renderer, at \shadertoySize{} and scene time 1~s: agreement of the
pictures and median time per frame (\shadertoyMachine).}
\label{tab:shadertoy}
\end{table}

Table~\ref{tab:shadertoy} has the numbers of the last run of
\texttt{make pdf}.  The pictures agree on all but a few pixels; the
largest difference is that of those few.  In this run the exported program
took \shadertoyComparison{}, although it places the camera and the lights
again for every pixel, which is little next to tracing the pixel's rays
through the map.  It writes one output where
the renderer writes two (the raw data of the debug views), and its options
are constants, so the driver's compiler can drop the branches of the other
views; how much each of these counts was not measured.  On a machine shared
with other work, as this one is, the times vary from run to run; the
two programs are timed in turn so that both see the same load.

\section{Tests}

The tests run an exported file as Shadertoy runs it
(section~\ref{sec:shadertoy-run}) and compare the picture with QDE's
renderer at the same scene time, as the command line renders it: the
colours must agree within $2/255$ on at least 99\,\% of the pixels.  The
times include animated ones, and at each time other than 0 the test also
checks that QDE's picture there differs from the exported picture at
$\texttt{iTime} = 0$, so that a shader that ignored \texttt{iTime} would
fail.  Each of the following deliberately broken exports was run once
against these tests, and each failed them: \texttt{iTime} left out of the
scene's time, a cycle that adds the first key's time instead of
subtracting it, the Lipschitz factor of an animated node held at 1, an
integer input rounded down instead of to the nearest, the Hermite
polynomial with its two slopes swapped, a Bezier solver that stops at a
step of $10^{-2}$, a direction without its static fallback, the pixel
angle taken from the width instead of the height, and frames that add
where they should subtract.

@o tests/test_shadertoy.py
@{# Tangled from chapters/shadertoy.w: edit the chapter, not this file.
"""The Shadertoy export: compiled as Shadertoy compiles it, drawn as QDE draws
it."""

@<Import for the tests of the Shadertoy export@>

PROJECTS = Path(qde.__file__).parent / "projects"
DEMO, SAMPLER = PROJECTS / "demo.json", PROJECTS / "shadertoy.json"
WIDTH, HEIGHT = 160, 90


@<Test the export against QDE's own renderer@>


@<Test the curves of the export against the curves of the model@>


@<Test the export's command line and its refusals@>@}

The scenes are the three of the demo and the sampler of
section~\ref{sec:shadertoy-listing}, at times inside their animations,
on a key, before the first key (a cycled and a held side) and long after
the last.  The export with a start time $t_0$ is checked once: at
$\texttt{iTime} = 0.4$ it must show the scene at $t_0 + 0.4$.

@d Test the export against QDE's own renderer
@{def qde_picture(scene, time):
    """The picture that QDE's renderer draws of scene at scene time time."""
    headless_context()
    renderer = Renderer(constant_parameters=True)
    try:
        renderer.set_scene(SceneAnimation(scene).at(time))
        return renderer.render(WIDTH, HEIGHT, time=time).colour[..., :3]
    finally:
        renderer.delete()


def exported_picture(text, time):
    """The picture of an exported shader at iTime time, as Shadertoy draws it."""
    return shadertoy_picture(text, time, WIDTH, HEIGHT)


def agreeing(a, b):
    """The share of the pixels whose colours agree within 2/255."""
    return float(numpy.mean(numpy.abs(a - b).max(axis=-1) <= 2.0 / 255.0))


@@pytest.mark.parametrize("project, name, times", [
    (DEMO, "Main", (0.0, 1.3, 5.1)), (DEMO, "Operations", (2.2, 9.0)),
    (DEMO, "Replication", (1.0, 3.7)),
    (SAMPLER, "Sampler", (-2.5, 0.7, 2.0, 3.5, 4.5, 15.2))])
def test_the_export_draws_what_qde_draws(project, name, times):
    scene = load_project(project).scenes.find(name)
    text = shadertoy_shader(scene, project.name)
    still = exported_picture(text, 0.0)
    for time in times:
        expected = qde_picture(scene, time)
        assert agreeing(exported_picture(text, time), expected) >= 0.99, time
        if time != 0.0:
            assert agreeing(still, expected) < 0.99, f"{name} does not move at {time}"


def test_the_export_starts_at_the_given_scene_time():
    scene = load_project(SAMPLER).scenes.find("Sampler")
    text = shadertoy_shader(scene, SAMPLER.name, start=1.5)
    assert agreeing(exported_picture(text, 0.4), qde_picture(scene, 1.9)) >= 0.99@}

The pictures could agree while a curve is wrong where no pixel shows it;
so every curve of the demo and of the sampler is also evaluated on its own,
in a GLSL ES program that writes, for row $j$ and column $i$ of a float
target, the value of curve $j$ at $t = i/64 - 4$: times from 4~s before
the first key to well after the last, on a grid that float32 holds
exactly and that hits every key.  The values must match
\texttt{Curve.value} within float32 rounding.

@d Test the curves of the export against the curves of the model
@{def every_curve():
    for project in (DEMO, SAMPLER):
        for scene in load_project(project).scenes:
            for node in scene.graph.nodes:
                for parts in node.curves.values():
                    yield from (curve for curve in parts if curve is not None)


def test_every_curve_has_the_values_of_the_model_in_glsl():
    curves = list(every_curve())
    functions = _CurveFunctions()
    calls = [functions.call(curve) for curve in curves]
    rows = "".join(f"    if (row == {j}) value = {call};\n"
                   for j, call in enumerate(calls))
    fragment = ("#version 300 es\nprecision highp float;\nout vec4 colour;\n"
                + "\n".join(functions.functions()) + "\nvoid main()\n{\n"
                + "    float time = floor(gl_FragCoord.x) / 64.0 - 4.0;\n"
                + "    int row = int(gl_FragCoord.y);\n    float value = 0.0;\n"
                + rows + "    colour = vec4(value);\n}\n")
    program = es_program(fragment)
    try:
        values = es_picture(program, 1280, len(curves))[::-1, :, 0]
    finally:
        GL.glDeleteProgram(program)
    times = numpy.arange(1280) / 64.0 - 4.0
    for curve, row in zip(curves, values):
        expected = [curve.value(float(time)) for time in times]
        numpy.testing.assert_allclose(row, expected, rtol=1e-5, atol=2e-5)@}

The command line writes the file through \texttt{write\_file}; its text is
the one \texttt{shadertoy\_shader} makes.  A scene that does not exist and
a file that cannot be written end in one line and exit status~1 with
nothing written; an output that is not a \texttt{.glsl} file, or an export
and a picture asked for at once, are usage errors (status~2).  The
benchmark's measurement and the listing of the thesis are run once, small.
A Lipschitz formula that the export cannot write is refused with its
node's name.

@d Test the export's command line and its refusals
@{def test_the_command_line_writes_the_shader(tmp_path):
    output = tmp_path / "demo.glsl"
    arguments = [str(DEMO), "--scene", "Main", "--shadertoy", str(output)]
    assert render_command(arguments) == 0
    text = output.read_text()
    assert text.startswith('// Scene "Main" of the QDE project demo.json')
    scene = load_project(DEMO).scenes.find("Main")
    assert text == shadertoy_shader(scene, "demo.json")
    assert "void mainImage(out vec4 fragColor, in vec2 fragCoord)" in text


@@pytest.mark.parametrize("arguments, status, message", [
    (["--scene", "Nowhere"], 1, "Nowhere"),
    (["--shadertoy", "{tmp}/missing/x.glsl"], 1, "cannot be written"),
])
def test_a_failed_export_says_why_in_one_line(tmp_path, capsys, arguments, status,
                                              message):
    arguments = [a.replace("{tmp}", str(tmp_path)) for a in arguments]
    if "--shadertoy" not in arguments:
        arguments += ["--shadertoy", str(tmp_path / "x.glsl")]
    assert render_command([str(DEMO), *arguments]) == status
    error = capsys.readouterr().err
    assert message in error and error.count("\n") == 1
    assert not list(tmp_path.rglob("*.glsl"))


@@pytest.mark.parametrize("arguments", [
    ["--shadertoy", "x.txt"], ["--shadertoy", "x.glsl", "-o", "x.png"], []])
def test_a_malformed_export_is_a_usage_error(arguments):
    with pytest.raises(SystemExit) as stopped:
        render_command([str(DEMO), *arguments])
    assert stopped.value.code == 2


def test_the_benchmark_and_the_listing_export_what_they_say(tmp_path):
    scene = load_project(DEMO).scenes.find("Operations")
    share, largest, export_ms, qde_ms = measure(scene, size=(48, 27), runs=1)
    assert share >= 0.99 and export_ms > 0.0 and qde_ms > 0.0
    assert listing([str(tmp_path / "listing.tex")]) == 0
    text = (tmp_path / "listing.glsl").read_text()
    sampler = load_project(SAMPLER).scenes.find("Sampler")
    assert text == shadertoy_shader(sampler, "shadertoy.json")
    tex = (tmp_path / "listing.tex").read_text()
    assert tex.startswith("{\\footnotesize\n\\begin{verbatim}\n" + text)


def test_a_lipschitz_formula_beyond_the_export_is_refused_by_its_node():
    tree = ast.parse("twist if twist > 0 and twist < 1 else 1.0", mode="eval").body
    with pytest.raises(ValueError, match="^bar: its Lipschitz factor"):
        _Formula({"twist": "qde_curve1(time)"}, "bar").glsl(tree)@}
