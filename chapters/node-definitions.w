\chapter{Node definitions}
\label{chap:node-definitions}

A node graph is made of nodes, and every node is an instance of a
\emph{node definition}: the description of one kind of node, such as
``sphere'' or ``smooth union''.  A definition says what the node is called,
which inputs it has and of what type, what it produces, and how its distance
function is computed.  This chapter defines the format of those descriptions,
the checks that every definition file must pass, and the library that loads
them.

\section{Definitions are data}

The 2017 design kept node definitions in files, one per node type, so that
new nodes could be added without changing the program.  We keep that idea.
But the original files embedded Python code that the editor ran when the node
was used, which made every definition a program with the user's rights: a
node downloaded from a colleague could read any file or delete it.  QDE's
definitions are \emph{data}.  A definition file is a JSON document; it holds
numbers, names and two short texts that describe the node's distance function,
one in GLSL for the graphics card and one in a small formula language for
numpy.  Neither text is ever given to Python's \texttt{exec} or
\texttt{eval}.  The GLSL text is compiled by the graphics driver, which can do
nothing but compute; the formula text is parsed by QDE into a syntax tree,
checked against a short list of allowed constructs and turned into numpy
operations (section~\ref{sec:formulas}).  And no identifier of the generated
shader is taken from a file: the compiler replaces every name that a
definition declares by one it makes itself (chapter~\ref{chap:compiler}).

Here is a complete definition, the sphere of the built-in library:

\begin{verbatim}
{
  "id": "sphere",
  "name": "Sphere",
  "category": "primitive",
  "description": "A sphere of the given radius around the origin.",
  "inputs": [
    {"name": "radius", "type": "float", "default": 1.0, "min": 0.0}
  ],
  "output": "sdf",
  "distance": "exact",
  "glsl": ["return vec2(length(p) - radius, 0.0);"],
  "numpy": ["return vec2(length(p) - radius, 0.0)"]
}
\end{verbatim}

The two forms compute the same thing: at the point \texttt{p}, a pair of
numbers, the signed distance and the index of the material.  A primitive
returns material 0, the default; the material node of
section~\ref{sec:material-node} sets another.  The fields of a definition are:

\begin{center}
\begin{tabular}{@@{}lp{0.66\textwidth}@@{}}
\toprule
Field & Meaning \\
\midrule
\texttt{id} & The node type's identifier, lower case with underscores; equal
  to the file's name without \texttt{.json}. \\
\texttt{name}, \texttt{category}, \texttt{description} & What the editor
  shows: the name, the group in its palette, a sentence of help. \\
\texttt{inputs} & A list of inputs, each with a \texttt{name} and a
  \texttt{type}; see below. \\
\texttt{output} & What the node produces: \texttt{"sdf"} (a distance
  function), \texttt{"camera"}, \texttt{"light"}, or \texttt{null} for the
  scene's output node, which produces nothing and is where the graph ends. \\
\texttt{distance} & For a distance function: \texttt{"exact"} when the value
  is the Euclidean distance to the surface (given exact inputs),
  \texttt{"bound"} when it never exceeds that distance. \\
\texttt{lipschitz} & Optional: a formula over the parameters giving the
  factor $L$ by which the node would steepen the distance; its forms divide
  by it (section~\ref{sec:twisted-box}). \\
\texttt{bounds} & Optional: two formulas over the parameters and the
  boxes of the shape inputs giving the corners of an axis-aligned box that
  holds the node's solid (section~\ref{sec:bounds}); without them the node
  is taken to reach everywhere. \\
\texttt{skip} & Optional, for a node with two shape inputs that it calls at
  its own point: a formula over the parameters giving the margin by which the
  second input's value must exceed the first's for the node's value to be the
  first input's; a compiled map skips the second input where its box is that
  far (chapter~\ref{chap:bounds}). \\
\texttt{derived} & Optional: values that the forms read, computed once per
  frame on the CPU from the parameters and the boxes of the shape inputs. \\
\texttt{warnings} & Optional: conditions under which the node cannot keep
  its promise, each with the sentence that the editor shows. \\
\texttt{record} & Optional: the node also makes a material, camera or light
  from its parameters (section~\ref{sec:records}). \\
\texttt{glsl}, \texttt{glsl\_helpers} & The GLSL form: the body of a
  function of \texttt{vec3 p} returning \texttt{vec2}, and helper functions
  it calls. \\
\texttt{numpy} & The numpy form, in the formula language. \\
\bottomrule
\end{tabular}
\end{center}

Texts that run over several lines (a description, a form) are written either
as one string or as a list of lines, which keeps the JSON readable.

\section{Inputs, parameters and ports}

An input is either a \emph{parameter} or a \emph{port}.  A parameter holds a
value that the user sets with a slider or a text field: a radius, an offset,
a colour.  A port receives a connection from another node's output: the shape
that a translation moves, the camera of the scene.  The type decides which it
is.  Parameter types are numbers and small vectors; each is stored in the
shader as one or more floats, and the table below gives how many.

\begin{center}
\begin{tabular}{@@{}lll@@{}}
\toprule
Type & Value in a file & Floats \\
\midrule
\texttt{float} & a number & 1 \\
\texttt{int} & a whole number & 1 \\
\texttt{bool} & \texttt{true} or \texttt{false} & 1 \\
\texttt{enum} & one of the input's \texttt{options} (a name) & 1 (its index) \\
\texttt{vec2}, \texttt{vec3}, \texttt{vec4} & a list of 2, 3, 4 numbers & 2, 3, 4 \\
\texttt{colour} & a list of 3 numbers, linear, 0 to 1 & 3 \\
\texttt{file} & a path, \texttt{""} for none & 0 \\
\bottomrule
\end{tabular}
\end{center}

Port types are the four things a node can produce: \texttt{sdf},
\texttt{camera}, \texttt{light} and \texttt{post}, a post-processing
effect (chapter~\ref{chap:post-processing}), whose record types
\texttt{EFFECT\_TYPES} that chapter defines.  A connection joins an output to a port of
the same type, so a camera can never be plugged into a union.  A port takes
one connection, unless it is marked \texttt{"many": true}; the output node's
lights port is such a port.

@d List the types of inputs and outputs
@{PARAMETER_TYPES = {"float": 1, "int": 1, "bool": 1, "enum": 1,
                   "vec2": 2, "vec3": 3, "vec4": 4, "colour": 3, "file": 0}
PORT_TYPES = ("sdf", "camera", "light", "post")
RECORD_TYPES = {"material": Material, "camera": Camera, "light": Light, **EFFECT_TYPES}@| PARAMETER_TYPES PORT_TYPES RECORD_TYPES @}

An input of a node type is a small frozen value.  A parameter carries its
default, the value that a new node starts with, and may carry a range
(\texttt{min}, \texttt{max}, applied to each component of a vector) or, for an
enumeration, its options.  A vector that the node uses as a direction (a
plane's normal, a rotation's axis, a light's direction, a camera's up) is
marked \texttt{"direction": true}: it must be longer than $10^{-6}$, since a
zero direction has no meaning and would make every pixel NaN.

@d Describe an input of a node type
@{@@dataclass(frozen=True)
class Input:
    """An input of a node type: a parameter, which holds a value, or a port."""

    name: str
    type: str
    default: object = None
    minimum: float = None
    maximum: float = None
    options: tuple = ()
    many: bool = False
    description: str = ""
    direction: bool = False

    @@property
    def is_port(self):
        """True for an input that takes connections rather than a value."""
        return self.type in PORT_TYPES

    @@property
    def size(self):
        """The number of floats that hold the parameter's value in the shader."""
        return PARAMETER_TYPES[self.type]

    @<Check a value for a parameter@>

    @<Encode a parameter value as floats@>@| Input is_port @}

Every value that enters QDE, from a definition's default, a project file or
the editor, passes one check: the parameter's \texttt{check}.  It returns the
value in a normal form (a float, an int, a bool, an option's name, or a tuple
of floats) or raises \texttt{ValueError} with a message that says what was
expected and what came.  The message names no place: the caller knows the
place and puts it in front, so the same check serves
\texttt{"sphere.json: inputs[0].default: ..."} and
\texttt{"scenes[2].nodes[5].inputs.radius: ..."}.

@d Check a value for a parameter
@{def check(self, value):
    """The value in normal form, or ValueError saying what was expected and came."""
    if self.type == "file":
        if not isinstance(value, str) or any(c in value for c in "\n\r\0"):
            raise ValueError(f"expected a path of one line, got {shown(value)}")
        return value
    if self.type == "bool":
        if not isinstance(value, bool):
            raise ValueError(f"expected true or false, got {shown(value)}")
        return value
    if self.type == "enum":
        if not isinstance(value, str) or value not in self.options:
            choices = ", ".join(repr(option) for option in self.options)
            raise ValueError(f"expected one of {choices}, got {shown(value)}")
        return value
    if self.type == "int":
        if not isinstance(value, int) or isinstance(value, bool) \
                or abs(value) > 2 ** 24:
            raise ValueError(f"expected a whole number within ±16777216, "
                             f"got {shown(value)}")
        return self._within_range(value)
    if self.size == 1:
        return self._within_range(finite_number(value))
    if not isinstance(value, (list, tuple)) or len(value) != self.size:
        raise ValueError(f"expected a list of {self.size} numbers, got {shown(value)}")
    vector = tuple(self._within_range(finite_number(component)) for component in value)
    if self.direction and not math.fsum(c * c for c in vector) > 1e-12:
        raise ValueError(f"expected a direction, longer than 1e-6, got {shown(value)}")
    return vector

def _within_range(self, number):
    if self.minimum is not None and number < self.minimum:
        raise ValueError(f"{number} is below the minimum {self.minimum}")
    if self.maximum is not None and number > self.maximum:
        raise ValueError(f"{number} is above the maximum {self.maximum}")
    return number@}

A number is read by \texttt{finite\_number} of the storage layer
(section~\ref{sec:documents}), which every number of a document passes.
A whole number must also be one that the shader's floats hold exactly,
$|n| \le 2^{24}$, since the shader reads it from a float.
A \texttt{file} parameter names a file that the renderer reads, such as the
3D LUT of the colour grade (chapter~\ref{chap:post-processing}); it is a
path of one line, the empty text meaning none, and holds no floats, so it
belongs to record nodes only, and it cannot be animated.


In the shader every parameter is a run of floats in one uniform array.  A
boolean becomes 1 or 0 and an option its index among the options; the GLSL
form reads them back as \texttt{bool} and \texttt{int}
(section~\ref{sec:substitution}).

@d Encode a parameter value as floats
@{def encode(self, value):
    """The floats that hold a checked value of this parameter in the shader."""
    if self.type == "file":
        return ()
    if self.type == "enum":
        return (float(self.options.index(value)),)
    if self.size == 1:
        return (float(value),)
    return tuple(float(component) for component in value)@}

\section{Records: materials, cameras and lights}
\label{sec:records}

Some nodes describe not a shape but a value for the renderer: a camera, a
light, a material.  Rather than teaching the compiler about each of them, a
definition says that it makes a \emph{record}: one of the value types of
chapter~\ref{chap:foundation}, built from those of the node's parameters whose
names are fields of that type, plus any constant fields the definition fixes.
The point light, for instance, declares

\begin{verbatim}
"record": {"type": "light", "constants": {"kind": "point"}}
\end{verbatim}

and has parameters called \texttt{position}, \texttt{colour} and
\texttt{intensity}, which are fields of \texttt{Light}.  The compiler collects
the records of all nodes that the scene's output reaches.  A material node is
at the same time a distance function: it passes its shape through and stamps
it with the index of its material, which the compiler assigns.

@d Make the record of a node from its values
@{def make_record(self, values):
    """The Material, Camera or Light that a node of this type makes from its values."""
    kind = RECORD_TYPES[self.record]
    names = {field.name for field in dataclasses.fields(kind)}
    fields = {name: value for name, value in values.items() if name in names}
    return kind(**fields, **self.constants)@| make_record @}

\section{The formula language}
\label{sec:formulas}

The numpy form of a node is written in a formula language that borrows
Python's syntax and GLSL's vocabulary.  The syntax is Python's because
Python's own parser, the \texttt{ast} module \cite{python-ast}, can then read it; the
vocabulary is GLSL's so that the two forms of a node look alike and can be
compared line by line.  The numpy form of the box, for instance, reads

\begin{verbatim}
q = abs(p) - half_size
return vec2(length(max(q, 0.0)) + min(max(q.x, max(q.y, q.z)), 0.0), 0.0)
\end{verbatim}

A formula is evaluated for many points at once.  Every value is a numpy array
whose last axis holds the components: a point is an array of shape $(N,3)$,
a distance one of shape $(N,1)$, a parameter \texttt{half\_size} one of shape
$(3)$.  With this convention numpy's broadcasting does what GLSL does: a
scalar times a vector scales each component, \texttt{max(q, 0.0)} works
component by component, \texttt{q.x} picks the first component and keeps the
last axis.  A node's result is a pair, shape $(N,2)$, like GLSL's
\texttt{vec2}: distance and material.

The language has four statements: an assignment to a name; a loop
\texttt{for i in range(N):} with a whole number $N$; a \texttt{return}, which
ends the formula; and, at the top, \texttt{def} for a helper function with
plain arguments, which sees only its arguments, the built-in functions and the
helpers defined before it.  Expressions are numbers, names, the arithmetic
operators, one comparison at a time, \texttt{and}, \texttt{or}, \texttt{not},
the conditional \texttt{a if c else b} (which, as for GLSL's \texttt{c ? a :
b}, chooses point by point), calls of known functions and swizzles such as
\texttt{p.xz}.  There are no strings, no subscripts, no attributes other than
swizzles, no imports, no lambdas and no keyword arguments.  Anything else is
refused when the definition is loaded, with the line.

@o qde/model/formulas.py
@{# Tangled from chapters/node-definitions.w: edit the chapter, not this file.
"""The numpy form of a node: a language with Python's syntax and GLSL's functions.

A formula is parsed by Python's ast module, checked against a short list of allowed
constructs and translated into closures over numpy.  Nothing is run by exec or eval.
"""

@<Import for the formula language@>


class FormulaError(ValueError):
    """A formula that the language refuses; the message names the line."""


@<List the functions and constants a formula may use@>


class Formula:
    """A checked formula, ready to be evaluated on numpy arrays."""

    def __init__(self, text, run):
        self.text = text
        self._run = run

    @<Parse and check a formula@>

    @<Evaluate a formula@>


@<Translate a syntax tree into closures@>@| FormulaError Formula @}

A formula is parsed either as a sequence of statements, the numpy form of a
node, or as one expression, as the \texttt{lipschitz} field is.  The caller
names the inputs (values the formula may read), the ports (functions it may
call, one per input shape) and the names among the inputs that it may also
assign, such as \texttt{p}.

@d Parse and check a formula
@{@@classmethod
def parse(cls, text, inputs=(), ports=(), assignable=(), expression=False):
    """Check text as a formula (or one expression) that reads inputs and calls ports."""
    try:
        tree = ast.parse(text, mode="eval" if expression else "exec")
    except SyntaxError as error:
        raise FormulaError(f"line {error.lineno}: {error.msg}") from None
    translator = _Translator(inputs, ports, assignable, helpers={})
    if expression:
        return cls(text, translator.expression(tree.body, set(inputs)))
    if not tree.body:
        raise FormulaError("line 1: the formula is empty")
    bound = set(inputs) | set(assignable)
    return cls(text, translator.body(tree.body, bound, "the formula"))@}

Evaluating a formula runs its closures on a fresh copy of the environment,
the mapping from input names to arrays and from port names to functions.
Like the graphics card, the evaluator does not stop at a division by zero or
the square root of a negative number; it yields an infinity or NaN and says
nothing, so numpy's warnings are silenced here.

@d Evaluate a formula
@{def evaluate(self, environment):
    """The formula's value, given arrays for its inputs and functions for its ports."""
    with numpy.errstate(all="ignore"):
        return self._run(dict(environment))@}

The built-in functions are GLSL's, with GLSL's meaning.  Most are numpy's own
functions under GLSL's name.  The rest are written out, because their
definitions differ: GLSL's \texttt{mod} is $x - y\lfloor x/y\rfloor$, which
\texttt{numpy.mod} matches only up to rounding, so we write out the formula
of the GLSL specification; \texttt{mix} is the linear blend
$x(1-a) + ya$, and \texttt{length}, \texttt{dot} and \texttt{normalize} reduce
over the last axis and keep it.  A vector constructor accepts any mixture of
scalars and vectors whose components add up, and \texttt{vec3(s)} repeats a
single scalar, as GLSL does.  Each entry gives the function and how many
arguments it takes.

@d List the functions and constants a formula may use
@{def _components(value):
    value = numpy.asarray(value, dtype=float)
    return value.reshape(1) if value.ndim == 0 else value


def _vector(size):
    def construct(*parts):
        arrays = [_components(part) for part in parts]
        if len(arrays) == 1 and arrays[0].shape[-1] == 1:
            arrays = arrays * size
        leading = numpy.broadcast_shapes(*(array.shape[:-1] for array in arrays))
        result = numpy.concatenate(
            [numpy.broadcast_to(array, leading + array.shape[-1:]) for array in arrays],
            axis=-1)
        if result.shape[-1] != size:
            raise FormulaError(f"vec{size} needs {size} components, "
                               f"got {result.shape[-1]}")
        return result
    return construct


def _length(value):
    value = _components(value)
    return numpy.sqrt(numpy.sum(value * value, axis=-1, keepdims=True))


@<Tabulate the built-in functions@>


@<List the operators of the formula language@>@}

@d Tabulate the built-in functions
@{FUNCTIONS = {
    "abs": (numpy.abs, 1, 1), "sign": (numpy.sign, 1, 1),
    "floor": (numpy.floor, 1, 1), "ceil": (numpy.ceil, 1, 1),
    "round": (numpy.round, 1, 1),
    "fract": (lambda x: x - numpy.floor(x), 1, 1),
    "mod": (lambda x, y: x - y * numpy.floor(x / y), 2, 2),
    "min": (numpy.minimum, 2, 2), "max": (numpy.maximum, 2, 2),
    "clamp": (lambda x, low, high: numpy.minimum(numpy.maximum(x, low), high), 3, 3),
    "mix": (lambda x, y, a: x * (1.0 - a) + y * a, 3, 3),
    "step": (lambda edge, x: numpy.where(x < edge, 0.0, 1.0), 2, 2),
    "sqrt": (numpy.sqrt, 1, 1), "pow": (numpy.power, 2, 2),
    "exp": (numpy.exp, 1, 1), "log": (numpy.log, 1, 1),
    "sin": (numpy.sin, 1, 1), "cos": (numpy.cos, 1, 1), "tan": (numpy.tan, 1, 1),
    "asin": (numpy.arcsin, 1, 1), "acos": (numpy.arccos, 1, 1),
    "atan": (lambda y, x=None: numpy.arctan(y) if x is None else numpy.arctan2(y, x),
             1, 2),
    "radians": (numpy.radians, 1, 1), "degrees": (numpy.degrees, 1, 1),
    "length": (_length, 1, 1),
    "dot": (lambda a, b: numpy.sum(_components(a) * _components(b), axis=-1,
                                   keepdims=True), 2, 2),
    "cross": (numpy.cross, 2, 2),
    "normalize": (lambda v: v / _length(v), 1, 1),
    "vec2": (_vector(2), 1, 2), "vec3": (_vector(3), 1, 3), "vec4": (_vector(4), 1, 4),
    "float": (lambda x: numpy.asarray(x, dtype=float), 1, 1),
    "int": (numpy.trunc, 1, 1),
}
CONSTANTS = {"pi": math.pi}@| FUNCTIONS CONSTANTS @}

The translator walks the syntax tree once.  It checks each construct as it
meets it and returns, for each, a closure: a function of the environment that
computes the construct's value.  The translator remembers which names are
bound at each point of the formula, so that a name used before it is assigned
is refused at load time, not when a scene is first drawn.

@d Translate a syntax tree into closures
@{class _Translator:
    """Check a formula's syntax tree and translate it into closures."""

    def __init__(self, inputs, ports, assignable, helpers):
        self.inputs = frozenset(inputs)
        self.ports = frozenset(ports)
        self.assignable = frozenset(assignable)
        self.helpers = helpers

    def fail(self, node, message):
        raise FormulaError(f"line {node.lineno}: {message}")

    @<Translate a body of statements@>

    @<Translate an assignment@>

    @<Translate a loop over a range@>

    @<Translate a helper function@>

    @<Translate an expression@>

    @<Translate a name@>

    @<Translate a call@>

    @<Translate a swizzle@>@}

A body is a list of statements of which the last, and only the last, is a
\texttt{return}.  Since a formula has no \texttt{if} statement, that one rule
guarantees that every evaluation returns a value.

@d Translate a body of statements
@{def body(self, statements, bound, what, top=True):
    """A closure running the statements; the last must return the result."""
    bound = set(bound)
    steps = [self.statement(statement, bound, top) for statement in statements[:-1]]
    steps = [step for step in steps if step is not None]
    last = statements[-1]
    if not isinstance(last, ast.Return) or last.value is None:
        self.fail(last, f"{what} must end with a return statement")
    result = self.expression(last.value, bound)

    def run(environment):
        for step in steps:
            step(environment)
        return result(environment)
    return run

def statement(self, node, bound, top):
    if isinstance(node, ast.Assign):
        return self.assignment(node, bound)
    if isinstance(node, ast.For):
        return self.loop(node, bound)
    if isinstance(node, ast.FunctionDef) and top:
        return self.helper(node)
    if isinstance(node, ast.Return):
        self.fail(node, "return must be the last statement")
    self.fail(node, f"{type(node).__name__} statements are not part of the language")@}

An assignment binds one name.  It may not rebind a parameter: in the GLSL
form a parameter is an element of a uniform array and cannot be assigned, and
the two forms should read alike.  Nor may a formula rebind a function or a
constant.

@d Translate an assignment
@{def assignment(self, node, bound):
    if len(node.targets) != 1 or not isinstance(node.targets[0], ast.Name):
        self.fail(node, "an assignment binds one name: name = expression")
    name = node.targets[0].id
    self.check_new_name(node, name)
    value = self.expression(node.value, bound)
    bound.add(name)

    def assign(environment):
        environment[name] = value(environment)
    return assign

def check_new_name(self, node, name):
    if name in self.inputs and name not in self.assignable:
        self.fail(node, f"cannot assign to the input '{name}'")
    if name in FUNCTIONS or name in CONSTANTS or name in self.ports | set(self.helpers):
        self.fail(node, f"cannot assign to '{name}', which is a function or a constant")@}

A loop runs a number of times that is the same for every point: a whole
number, or an expression over values that do not depend on the point, such
as a derived value.  This is how the repetitions of
section~\ref{sec:repetition} visit the cells around a point, as many as
their shape needs.  A count that turns out not to be one whole number is
reported when the formula runs.  The body holds assignments and loops only.

@d Translate a loop over a range
@{def loop(self, node, bound):
    count = node.iter
    if (node.orelse or not isinstance(node.target, ast.Name)
            or not isinstance(count, ast.Call) or not isinstance(count.func, ast.Name)
            or count.func.id != "range" or count.keywords or len(count.args) != 1):
        self.fail(node, "a loop reads: for name in range(N), with N a whole number")
    name, times = node.target.id, self.expression(count.args[0], bound)
    self.check_new_name(node, name)
    bound.add(name)
    steps = [self.statement(statement, bound, top=False) for statement in node.body]
    line = node.lineno

    def repeat(environment):
        value = numpy.asarray(times(environment), dtype=float).reshape(-1)
        if value.size != 1 or value[0] != round(value[0]):
            raise FormulaError(f"line {line}: a loop's count must be one whole number")
        for index in range(int(value[0])):
            environment[name] = index
            for step in steps:
                step(environment)
    return repeat@}

A helper function is translated by a translator of its own, which knows only
the helper's arguments and the helpers defined before it.  A helper can thus
call neither a port nor itself, and it reads no parameter: it is a pure
function of its arguments, just like the GLSL helper it mirrors.

@d Translate a helper function
@{def helper(self, node):
    arguments = node.args
    if (node.decorator_list or node.returns or arguments.defaults or arguments.vararg
            or arguments.kwarg or arguments.kwonlyargs or arguments.posonlyargs):
        self.fail(node, "a helper takes plain arguments: def name(a, b):")
    self.check_new_name(node, node.name)
    names = [argument.arg for argument in arguments.args]
    own = _Translator(names, (), names, dict(self.helpers))
    run = own.body(node.body, set(names), f"the helper '{node.name}'", top=False)

    def call(*values):
        return run(dict(zip(names, values)))
    self.helpers[node.name] = (call, len(names))
    return None@}

Each kind of expression becomes a closure.  Operators map to Python's
operators, which numpy arrays implement element by element; \texttt{**} is
\texttt{pow} and \texttt{\%} is GLSL's \texttt{mod}.  The conditional
expression evaluates both branches and chooses per point with
\texttt{numpy.where}.

@d Translate an expression
@{def expression(self, node, bound):
    """A closure computing the value of an expression from the environment."""
    if isinstance(node, ast.Constant) and type(node.value) in (int, float):
        value = node.value
        return lambda environment: value
    if isinstance(node, ast.Name):
        return self.name(node, bound)
    if isinstance(node, ast.Call):
        return self.call(node, bound)
    if isinstance(node, ast.Attribute):
        return self.swizzle(node, bound)
    if isinstance(node, ast.BinOp) and type(node.op) in _BINARY:
        return self.combine(_BINARY[type(node.op)], [node.left, node.right], bound)
    if isinstance(node, ast.Compare) and len(node.ops) == 1:
        if type(node.ops[0]) in _COMPARE:
            operands = [node.left, node.comparators[0]]
            return self.combine(_COMPARE[type(node.ops[0])], operands, bound)
    if isinstance(node, ast.UnaryOp) and type(node.op) in _UNARY:
        return self.combine(_UNARY[type(node.op)], [node.operand], bound)
    if isinstance(node, ast.BoolOp):
        both = numpy.logical_and if isinstance(node.op, ast.And) else numpy.logical_or
        return self.combine(lambda *v: functools.reduce(both, v), node.values, bound)
    if isinstance(node, ast.IfExp):
        return self.combine(numpy.where, [node.test, node.body, node.orelse], bound)
    if isinstance(node, ast.Constant):
        self.fail(node, f"{node.value!r} is not a number")
    self.fail(node, f"{type(node).__name__} is not part of the formula language")

def combine(self, function, operands, bound):
    parts = [self.expression(operand, bound) for operand in operands]
    return lambda environment: function(*[part(environment) for part in parts])@}

@d List the operators of the formula language
@{_BINARY = {ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul,
           ast.Div: operator.truediv, ast.FloorDiv: operator.floordiv,
           ast.Pow: numpy.power, ast.Mod: FUNCTIONS["mod"][0]}
_COMPARE = {ast.Lt: operator.lt, ast.LtE: operator.le, ast.Gt: operator.gt,
            ast.GtE: operator.ge, ast.Eq: operator.eq, ast.NotEq: operator.ne}
_UNARY = {ast.USub: operator.neg, ast.UAdd: operator.pos, ast.Not: numpy.logical_not}@}

A name is an input or a local variable bound earlier, or a constant.  A
function's name used without a call is refused with a message that says so,
because it is the commonest slip: \texttt{shape} instead of
\texttt{shape(p)}.

@d Translate a name
@{def name(self, node, bound):
    name = node.id
    if name in bound:
        return lambda environment: environment[name]
    if name in CONSTANTS:
        value = CONSTANTS[name]
        return lambda environment: value
    if name in FUNCTIONS or name in self.ports or name in self.helpers:
        self.fail(node, f"'{name}' is a function: call it")
    self.fail(node, f"unknown name '{name}'")@}

A call names a port, a helper or a built-in function, with positional
arguments only.  A port is the function of the shape connected to that input;
it takes one array of points and returns their distances and materials.

@d Translate a call
@{def call(self, node, bound):
    if not isinstance(node.func, ast.Name) or node.keywords:
        self.fail(node, "a call names a function and passes plain arguments: f(a, b)")
    name = node.func.id
    if name in self.ports:
        function, least, most = (lambda environment: environment[name]), 1, 1
    elif name in self.helpers:
        helper, count = self.helpers[name]
        function, least, most = (lambda environment: helper), count, count
    elif name in FUNCTIONS:
        builtin, least, most = FUNCTIONS[name]
        function = lambda environment: builtin
    else:
        self.fail(node, f"unknown function '{name}'")
    arguments = [self.expression(argument, bound) for argument in node.args]
    if not least <= len(arguments) <= most:
        wanted = least if least == most else f"{least} to {most}"
        self.fail(node, f"{name}() takes {wanted} arguments, got {len(arguments)}")
    return lambda env: function(env)(*[argument(env) for argument in arguments])@}

The only attributes are swizzles: one to four of the letters \texttt{x},
\texttt{y}, \texttt{z}, \texttt{w}.  This rule is also what keeps a formula
from reaching Python's internals, since every such path starts with an
attribute like \texttt{\_\_class\_\_}.

@d Translate a swizzle
@{def swizzle(self, node, bound):
    if not re.fullmatch(r"[xyzw]{1,4}", node.attr):
        self.fail(node, f"'.{node.attr}' is not a swizzle of x, y, z and w")
    indices = ["xyzw".index(letter) for letter in node.attr]
    value = self.expression(node.value, bound)
    return lambda environment: _components(value(environment))[..., indices]@}

\section{Reading documents with places}
\label{sec:documents}

Definition files and project files are JSON documents written by people, so
they contain mistakes, and a message about a mistake is only useful if it
says where the mistake is.  QDE reads every document through one small
class, \texttt{Located}: a value taken from a document together with its
place, such as \texttt{inputs[0].default} in \texttt{sphere.json}.  Asking a
located value for a field or an item gives another located value whose place
is one step longer; asking it for a number, a text or a choice checks the
type.  Every failure raises an error whose message starts with the file and
the place.  The class belongs to the storage layer, beside the functions that
read and write document files; the model uses it, as the layers allow.

@o qde/storage/documents.py
@{# Tangled from chapters/node-definitions.w: edit the chapter, not this file.
"""Documents: JSON files, read with the place of every value so that errors can name it,
and written atomically."""

@<Import for the documents module@>


class DocumentError(ValueError):
    """A document that cannot be read or has not the expected form; names the place."""


@<Show a value in a message@>


@<Read a number that single precision holds@>


@<Tell whether a text shows something@>


@<Read a document from a file@>


@<Write a document to a file atomically@>


@<Read a value from a document with its place@>@| DocumentError @}

A located value knows its value, its path in the document, the file, and
the error class to raise, so that a definition file fails with a
\texttt{DefinitionError} and a project file with a \texttt{ProjectError}.
\texttt{fail} puts the place in front of a message; \texttt{check} turns
the \texttt{ValueError} of any checking function into a failure at the
place.

@d Read a value from a document with its place
@{_REQUIRED = object()


class Located:
    """A value from a document, with its place (file and path) for errors to name."""

    def __init__(self, value, path="", source="", error=DocumentError):
        self.value, self.path, self.source, self.error = value, path, source, error

    def fail(self, message):
        """Raise the document's error class with the place in front of message."""
        place = ": ".join(part for part in (self.source, self.path) if part)
        raise self.error(f"{place}: {message}" if place else message)

    def check(self, function):
        """function(value); a ValueError it raises becomes an error at this place."""
        try:
            return function(self.value)
        except ValueError as error:
            self.fail(str(error))

    @<Step into the fields and items of a located value@>

    @<Read located values of the expected types@>@| Located @}

Values appear in messages as Python shows them, shortened when they are
long: \texttt{expected a number, got 'big'}.

@d Show a value in a message
@{def shown(value):
    """A value as an error message shows it: Python's repr, at most 40 characters."""
    try:
        text = repr(value)
    except ValueError:
        text = f"an {type(value).__name__} too long to show"
    return text if len(text) <= 40 else text[:37] + "..."@}

A number of a document is an \texttt{int} or a \texttt{float} of Python,
but not a \texttt{bool} (which Python counts as a number), not one of the
non-finite values that Python's JSON reader accepts although JSON has none,
and not one beyond the largest single-precision float, $3.4 \cdot 10^{38}$:
every number ends up in the shader, where such a value would be infinite.
The comparison is made before the conversion, so that an integer of a
thousand digits is refused rather than overflowing.

@d Read a number that single precision holds
@{FLOAT32_MAX = 3.4028234663852886e38


def finite_number(value):
    """value as a float, if it is a number that float32 holds; else ValueError."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ValueError(f"expected a number, got {shown(value)}")
    if not abs(value) <= FLOAT32_MAX:
        raise ValueError(f"expected a finite number within ±3.4e38, got {shown(value)}")
    return float(value)@| finite_number FLOAT32_MAX @}

A name must show something: a text that is printable, in Python's sense,
has no control characters (no NUL, no line break), no lone surrogate, which
could not be written back as UTF-8, and no invisible formatting character
such as a zero-width space; it must also hold more than blanks.

@d Tell whether a text shows something
@{def visible(text):
    """True for a printable text that is not blank."""
    return text.isprintable() and bool(text.strip())@| visible @}

A field is required unless the caller gives a default, and an object may be
restricted to the fields its format knows, so that a misspelt field name
(\texttt{"defualt"}) is refused rather than silently ignored.

@d Step into the fields and items of a located value
@{def field(self, key, default=_REQUIRED):
    """The located value of field key; if it is missing, default or an error."""
    mapping = self.mapping()
    if key not in mapping and default is _REQUIRED:
        self.fail(f"missing field '{key}'")
    path = f"{self.path}.{key}" if self.path else key
    return Located(mapping.get(key, default), path, self.source, self.error)

def only(self, *keys):
    """Refuse any field of this object other than keys."""
    for key in self.mapping():
        if key not in keys:
            self.fail(f"unknown field '{key}'")

def entries(self):
    """The (key, located value) pairs of an object."""
    return [(key, self.field(key)) for key in self.mapping()]

def items(self):
    """The located items of a list."""
    if not isinstance(self.value, list):
        self.fail(f"expected a list, got {shown(self.value)}")
    return [Located(item, f"{self.path}[{index}]", self.source, self.error)
            for index, item in enumerate(self.value)]@}

@d Read located values of the expected types
@{def mapping(self):
    """The value, which must be an object."""
    if not isinstance(self.value, dict):
        self.fail(f"expected an object, got {shown(self.value)}")
    return self.value

def text(self):
    """The value, which must be a printable string that shows something."""
    if not isinstance(self.value, str) or not visible(self.value):
        self.fail(f"expected a printable text, got {shown(self.value)}")
    return self.value

def lines(self):
    """A text given as one string or as a list of lines, joined by line breaks."""
    if isinstance(self.value, list) and all(isinstance(s, str) for s in self.value):
        return "\n".join(self.value)
    if not isinstance(self.value, str):
        self.fail(f"expected a string or a list of lines, got {shown(self.value)}")
    return self.value

def number(self):
    """The value, which must be a finite number that float32 holds."""
    return self.check(finite_number)

def choice(self, *options):
    """The value, which must be one of options (None may be one of them), of the
    same type: true is not 1, nor 1.0."""
    if not any(self.value == o and type(self.value) is type(o) for o in options):
        named = ", ".join("null" if o is None else repr(o) for o in options)
        self.fail(f"expected one of {named}, got {shown(self.value)}")
    return self.value@}

Reading a document file can fail in three ways, and each is reported with
the file's name: the file does not exist or cannot be read, its text is not
JSON (then with line and column, or with the reason where Python's reader
refuses valid JSON: an integer of more than 4300 digits, a nesting deeper
than its stack), or, later, its content does not have the expected form.

@d Read a document from a file
@{def read_document(path, error=DocumentError):
    """The JSON document in the file at path, as a Located value (errors: error)."""
    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as problem:
        why = getattr(problem, "strerror", None) or problem
        raise error(f"{path}: cannot be read: {why}") from None
    try:
        value = json.loads(text)
    except json.JSONDecodeError as problem:
        where = f"line {problem.lineno}, column {problem.colno}"
        raise error(f"{path}: {where}: {problem.msg}") from None
    except ValueError as problem:
        raise error(f"{path}: {problem}") from None
    except RecursionError:
        raise error(f"{path}: the document nests lists and objects too deeply") from None
    return Located(value, "", str(path), error)@| read_document @}

\section{Checking a definition file}

A definition file is checked field by field against the table at the start
of this chapter and turned into a frozen \texttt{NodeDefinition}.
The forms are parsed here too, so that a definition that loads is one the
compiler can use.

@o qde/model/definitions.py
@{# Tangled from chapters/node-definitions.w: edit the chapter, not this file.
"""Node definitions: the description of a kind of node, loaded from JSON and checked."""

@<Import for the definitions module@>


class DefinitionError(DocumentError):
    """A definition file that QDE refuses; the message names the file and the field."""


@<List the types of inputs and outputs@>


@<Reserve the names that no input may have@>


@<Describe an input of a node type@>


@<Describe a kind of node@>


@<Check the inputs of a definition file@>


@<Check the record and the forms of a definition file@>


@<Load definitions from files@>@| DefinitionError @}

A definition records what the file said, in checked form, plus the file it
came from, so that the renderer can name it when its GLSL fails to compile.

@d Describe a kind of node
@{@@dataclass(frozen=True, eq=False)
class NodeDefinition:
    """One kind of node: inputs, output and the two forms of its distance function."""

    id: str
    name: str
    category: str
    description: str
    inputs: tuple
    output: str = None
    distance: str = None
    lipschitz: Formula = None
    bounds: tuple = None
    skip: Formula = None
    derived: tuple = ()
    warnings: tuple = ()
    record: str = None
    constants: dict = dataclasses.field(default_factory=dict)
    glsl: str = ""
    glsl_helpers: tuple = ()
    numpy: Formula = None
    source: str = ""

    @<Find the inputs and defaults of a definition@>

    @<Make the record of a node from its values@>

    @<Build a definition from a checked document@>@| NodeDefinition @}

A definition's inputs are found by name, or taken as the parameters (which
hold values) and the ports (which take connections), each in the file's
order; the defaults are the values of a new node.

@d Find the inputs and defaults of a definition
@{def input(self, name):
    """The input called name."""
    for candidate in self.inputs:
        if candidate.name == name:
            return candidate
    raise KeyError(f"node type '{self.id}' has no input {shown(name)}")

@@property
def parameters(self):
    """The inputs that hold values, in order."""
    return tuple(entry for entry in self.inputs if not entry.is_port)

@@property
def ports(self):
    """The inputs that take connections, in order."""
    return tuple(entry for entry in self.inputs if entry.is_port)

def defaults(self):
    """The parameter values of a new node: name -> value."""
    return {entry.name: entry.default for entry in self.parameters}@}

Building a definition checks the identifier and the output first, because
the output decides what else the file may hold: which inputs, which
record, and whether the
remaining fields must be present: a distance function needs a distance kind
and both forms, and every other node may have none of them.

@d Build a definition from a checked document
@{@@classmethod
def from_document(cls, document):
    """Check a definition document (a Located value) and build its definition."""
    document.only("id", "name", "category", "description", "inputs", "output",
                  "distance", "lipschitz", "bounds", "skip", "derived", "warnings",
                  "record", "glsl", "glsl_helpers", "numpy")
    identifier = document.field("id").check(_identifier)
    output = document.field("output").choice(None, *PORT_TYPES)
    inputs = _check_inputs(document.field("inputs"), output)
    record, constants = _check_record(document.field("record", None), output, inputs)
    fields = dict(id=identifier, name=document.field("name").text(),
                  category=document.field("category").text(),
                  description=document.field("description").lines(), inputs=inputs,
                  output=output, record=record, constants=constants,
                  source=document.source)
    if output == "sdf":
        fields.update(_check_forms(document, inputs, record))
    else:
        for key in ("distance", "lipschitz", "bounds", "skip", "derived", "warnings",
                    "glsl", "glsl_helpers", "numpy"):
            if document.field(key, None).value is not None:
                document.field(key).fail(f"only a node whose output is 'sdf' "
                                         f"has a {key}")
    return cls(**fields)@| from_document @}

Names are lower-case identifiers.  An input may not be called like a
built-in function, a GLSL keyword or one of the three names that the
compiler provides to every form: \texttt{p}, the point; \texttt{lipschitz},
the node's Lipschitz factor; \texttt{material}, the index of the node's
material.  The compiler substitutes an input's name wherever it occurs in the
GLSL form, so an input called \texttt{length} would break every call of
\texttt{length}.

@d Reserve the names that no input may have
@{_GLSL_WORDS = frozenset("""
    attribute bool break bvec2 bvec3 bvec4 const continue discard do else false float
    for if in inout int ivec2 ivec3 ivec4 mat2 mat3 mat4 out return struct true uniform
    vec2 vec3 vec4 void while""".split())
PROVIDED = ("p", "lipschitz", "material")
RESERVED = _GLSL_WORDS | set(FUNCTIONS) | set(CONSTANTS) | set(PROVIDED)


def _identifier(value):
    if not isinstance(value, str) or not re.fullmatch(r"[a-z][a-z0-9_]*", value):
        raise ValueError("expected a lower-case identifier such as 'smooth_union', "
                         f"got {shown(value)}")
    if value.startswith(("qde_", "gl_")):
        raise ValueError("names starting with 'qde_' or 'gl_' are reserved, "
                         f"got {shown(value)}")
    return value


def _input_name(value):
    if _identifier(value) in RESERVED:
        raise ValueError(f"'{value}' is reserved and cannot name an input")
    return value@| PROVIDED RESERVED @}

The inputs are checked one by one.  The range and options are read before
the default, so that the default is checked by the same \texttt{check} as
every later value.  A port is refused where the node's output makes no
sense of it: a distance function may have shape ports only, a camera or a
light none, and the output node ports of every type, of which at most one is
a shape, because that shape is the scene.

@d Check the inputs of a definition file
@{def _check_inputs(located, output):
    inputs, names = [], set()
    for item in located.items():
        item.only("name", "type", "default", "min", "max", "options", "many",
                  "description", "direction")
        name = item.field("name").check(_input_name)
        if name in names:
            item.field("name").fail(f"a second input called '{name}'")
        names.add(name)
        kind = item.field("type").choice(*PARAMETER_TYPES, *PORT_TYPES)
        entry = Input(name, kind, description=item.field("description", "").lines())
        if kind == "file" and output == "sdf":
            item.field("type").fail("a distance function has no file parameter")
        inputs.append(_check_port(item, entry, output) if entry.is_port
                      else _check_parameter(item, entry))
    if output is None and sum(entry.type == "sdf" for entry in inputs) > 1:
        located.fail("an output node takes at most one shape")
    return tuple(inputs)


@<Check an input that is a port@>


@<Check an input that is a parameter@>@}

A port takes connections and no values.  Which port types a node may have
depends on its output, as said above; only a port of lights, cameras or effects may
take \texttt{many} connections, since a shape input joins exactly one shape.

@d Check an input that is a port
@{def _check_port(item, entry, output):
    allowed = {"sdf": ("sdf",), None: PORT_TYPES}.get(output, ())
    if entry.type not in allowed:
        item.field("type").fail(f"a node whose output is {output or 'null'} "
                                f"has no {entry.type} input")
    for key in ("default", "min", "max", "options", "direction"):
        if item.field(key, None).value is not None:
            item.field(key).fail("a port takes connections, not values")
    many = item.field("many", False).check(_boolean)
    if many and entry.type == "sdf":
        item.field("many").fail("a shape input takes one connection")
    return dataclasses.replace(entry, many=many)@}

A parameter takes values and no connections.  A range belongs to numbers
only, and options to an enum only; the default is checked last, by the
parameter's own \texttt{check}, once the range and the options are known.

@d Check an input that is a parameter
@{def _check_parameter(item, entry):
    if item.field("many", None).value is not None:
        item.field("many").fail("only a port takes connections")
    numeric = entry.type not in ("bool", "enum", "file")
    bounds = {}
    for key, attribute in (("min", "minimum"), ("max", "maximum")):
        if item.field(key, None).value is not None:
            if not numeric:
                item.field(key).fail(f"a {entry.type} has no range")
            bounds[attribute] = item.field(key).number()
    if bounds.get("minimum", -math.inf) > bounds.get("maximum", math.inf):
        item.fail("min is above max")
    options = ()
    if entry.type == "enum":
        options = tuple(option.text() for option in item.field("options").items())
        if not options or len(set(options)) != len(options):
            item.field("options").fail("expected a list of different names")
    elif item.field("options", None).value is not None:
        item.field("options").fail("only an enum has options")
    direction = item.field("direction", False).check(_boolean)
    if direction and entry.type not in ("vec2", "vec3", "vec4"):
        item.field("direction").fail("only a vector can be a direction")
    entry = dataclasses.replace(entry, options=options, direction=direction, **bounds)
    return dataclasses.replace(entry, default=item.field("default").check(entry.check))


def _boolean(value):
    if not isinstance(value, bool):
        raise ValueError(f"expected true or false, got {shown(value)}")
    return value@}

A record names one of the three record types, and its constants must be
fields of that type.  To be sure that the node can make its record, the check
makes one from the defaults: the point light's record is built once, right
here, and a misspelt constant or an impossible light kind is caught with the
file's name.  A camera node must make a camera, a light node a light, an
effect node one of the effects, and
of the distance functions only a material node makes a record.

@d Check the record and the forms of a definition file
@{def _check_record(located, output, inputs):
    if located.value is None:
        if output in ("camera", "light", "post"):
            made = "an effect" if output == "post" else f"a {output}"
            located.fail(f"a node whose output is '{output}' makes {made} record")
        return None, {}
    located.only("type", "constants")
    record = located.field("type").choice(*RECORD_TYPES)
    if record not in {"sdf": ("material",), "post": tuple(EFFECT_TYPES)}.get(output,
                                                                          (output,)):
        located.field("type").fail(f"a node whose output is {output or 'null'} "
                                   f"cannot make a {record}")
    constants = dict(located.field("constants", {}).mapping())
    kind = RECORD_TYPES[record]
    names = {field.name for field in dataclasses.fields(kind)}
    values = {entry.name: entry.default for entry in inputs if entry.name in names}
    for name in constants:
        if name not in names:
            located.field("constants").fail(f"'{name}' is not a field of a {record}")
    try:
        kind(**values, **constants)
    except (TypeError, ValueError) as error:
        located.fail(f"cannot make a {record} from the defaults: {error}")
    return record, constants


@<Check the GLSL and numpy forms@>@}

The forms are checked last, when the inputs are known.  The GLSL form cannot
be compiled here, because the model knows no OpenGL, but it must not use the
compiler's own prefix \texttt{qde\_}, nor \texttt{gl\_}, which GLSL keeps
for itself.  Helper functions have names, which the
compiler will replace by generated ones.  The numpy form is parsed: it may read
the parameters and \texttt{p} (and \texttt{lipschitz} and \texttt{material}
where the definition has them), assign \texttt{p}, and call each shape input.
The Lipschitz factor is an expression over the parameters.

@d Check the GLSL and numpy forms
@{def _check_forms(document, inputs, record):
    parameters = [entry.name for entry in inputs if not entry.is_port]
    ports = [entry.name for entry in inputs if entry.is_port]
    provided = ["p"] + ["material"] * (record == "material")
    lipschitz = None
    if document.field("lipschitz", None).value is not None:
        provided.append("lipschitz")
        lipschitz = _formula(document.field("lipschitz"), inputs=parameters,
                             expression=True)
    sizes = _check_derived(document, parameters, ports)
    provided += [entry.name for entry in sizes["derived"]]
    helpers, taken = [], set(parameters) | set(ports) | set(provided)
    for item in document.field("glsl_helpers", []).items():
        item.only("name", "glsl")
        name = item.field("name").check(_input_name)
        if name in taken:
            item.field("name").fail(f"'{name}' already names an input or helper")
        taken.add(name)
        helpers.append((name, _glsl(item.field("glsl"))))
    return dict(distance=document.field("distance").choice("exact", "bound"),
                lipschitz=lipschitz, **sizes,
                glsl=_glsl(document.field("glsl")), glsl_helpers=tuple(helpers),
                numpy=_formula(document.field("numpy"), inputs=parameters + provided,
                               ports=ports, assignable=["p"]))


@<Check the bounds, derived values and warnings of a definition@>


def _glsl(located):
    text = located.lines()
    if re.search(r"\b(qde_|gl_)", text):
        located.fail("names starting with 'qde_' or 'gl_' are the compiler's")
    return text


def _formula(located, **names):
    try:
        return Formula.parse(located.lines(), **names)
    except FormulaError as error:
        located.fail(str(error))@}

\subsection{Boxes, derived values and warnings}
\label{sec:bounds}

Some promises of a node hold only for some inputs.  A repetition's distance
is a bound only if it looks at every copy that can be nearer than the ones it
evaluates, and which those are depends on how far its shape reaches
(section~\ref{sec:repetition}).  A definition can therefore say three more
things, all as expressions of the formula language, evaluated on the CPU
once per frame and never per point.  Its \texttt{bounds} are the low and the
high corner of an axis-aligned box that holds the node's solid, written over
its parameters and the boxes of its shape inputs: a port \texttt{shape}
contributes \texttt{shape\_low} and \texttt{shape\_high}.  An input with
nothing connected has the empty box, from $+10^{20}$ to $-10^{20}$, and a node
without bounds, a plane for instance, the box from $-10^{20}$ to $+10^{20}$:
boxes are conservative, never too small.  Its \texttt{derived} values are
computed from the same names and from the derived values before them, get
slots like the parameters, and are read
by both forms under their own names; this is how a repetition learns, per
frame, how many neighbouring cells it must visit.  Its \texttt{warnings}
are conditions over all of these, each with a sentence: where a condition
holds for any component, the compiler reports the node with the sentence,
and the editor shows it.

@d Check the bounds, derived values and warnings of a definition
@{@@dataclass(frozen=True)
class Derived:
    """A value that a node's forms read, computed once per frame on the CPU."""

    name: str
    type: str
    formula: Formula

    @@property
    def size(self):
        return {"float": 1, "vec3": 3}[self.type]


def _check_derived(document, parameters, ports):
    boxes = [f"{port}_{corner}" for port in ports for corner in ("low", "high")]
    names = parameters + boxes
    bounds = None
    if document.field("bounds", None).value is not None:
        corners = document.field("bounds").items()
        if len(corners) != 2:
            document.field("bounds").fail("expected two formulas, the low and the high "
                                          "corner")
        bounds = tuple(_formula(c, inputs=names, expression=True) for c in corners)
    skip = None
    if document.field("skip", None).value is not None:
        if len(ports) != 2:
            document.field("skip").fail("only a node with two shape inputs can skip "
                                        "its second")
        skip = _formula(document.field("skip"), inputs=parameters, expression=True)
    derived = []
    for item in document.field("derived", []).items():
        item.only("name", "type", "formula")
        name = item.field("name").check(_input_name)
        if name in names + ports:
            item.field("name").fail(f"'{name}' already names an input or a value")
        derived.append(Derived(name, item.field("type").choice("float", "vec3"),
                               _formula(item.field("formula"), inputs=names,
                                        expression=True)))
        names.append(name)
    warnings = []
    for item in document.field("warnings", []).items():
        item.only("when", "text")
        warnings.append((_formula(item.field("when"), inputs=names, expression=True),
                         item.field("text").text()))
    return dict(bounds=bounds, skip=skip, derived=tuple(derived),
                warnings=tuple(warnings))@| Derived @}

\section{The library}

The library is the set of node types a project can use.  It is loaded from
the built-in folder, which is tangled from chapter~\ref{chap:node-library}
into \texttt{qde/nodes/}, and from any number of user folders, in that order.
Each \texttt{*.json} file of a folder is one definition, and its name must
be its id; the files are read in the order of their names, so that a library
is the same on every machine.  Two definitions with the same id are refused:
a user folder cannot silently replace the built-in sphere.

@d Load definitions from files
@{BUILTIN_FOLDER = Path(__file__).resolve().parent.parent / "nodes"


def load_definition(path):
    """The definition in the JSON file at path; DefinitionError names file and field."""
    document = read_document(path, DefinitionError)
    definition = NodeDefinition.from_document(document)
    if definition.id != Path(path).stem:
        document.field("id").fail(f"'{definition.id}' differs from the file name "
                                  f"'{Path(path).name}'")
    return definition


@<Keep the definitions of a library by id@>@| BUILTIN_FOLDER load_definition @}

A library is made from definitions, and refuses a second one with the same
id, naming both files.  \texttt{NodeLibrary.load} is the usual way to make
one: the built-in folder first, then the user folders, each read in the
order of its file names.

@d Keep the definitions of a library by id
@{class NodeLibrary:
    """The node types a project can use, by id: built-in ones and user folders' ones."""

    def __init__(self, definitions):
        self._definitions = {}
        for definition in definitions:
            earlier = self._definitions.get(definition.id)
            if earlier is not None:
                raise DefinitionError(f"{definition.source}: id: '{definition.id}' is "
                                      f"already defined by {earlier.source}")
            self._definitions[definition.id] = definition

    @@classmethod
    def load(cls, *folders):
        """The built-in definitions followed by those of the given user folders."""
        paths = []
        for folder in (BUILTIN_FOLDER, *map(Path, folders)):
            if not folder.is_dir():
                raise DefinitionError(f"{folder}: not a folder of node definitions")
            paths += sorted(folder.glob("*.json"))
        return cls(load_definition(path) for path in paths)

    def __getitem__(self, identifier):
        try:
            return self._definitions[identifier]
        except KeyError:
            raise KeyError(f"unknown node type {shown(identifier)}") from None

    def __contains__(self, identifier):
        return identifier in self._definitions

    def __iter__(self):
        return iter(self._definitions.values())

    def __len__(self):
        return len(self._definitions)@| NodeLibrary @}

\section{The tests of the node definitions}
\label{sec:definitions-tests}

A node definition is a file that a user may write, so the tests of this
chapter are mostly tests of refusal: every field that can be wrong is made
wrong in a copy of the sphere's file, one at a time, and each must be
refused with a message that names the file and the field.  The others
check the library as the chapters after this one expect to find it, the
parameters' checks of a value, and the formula language in which the
numpy forms are written.  The ids that the library must hold are the
nodes of chapter~\ref{chap:node-library}.

@o tests/test_definitions.py
@{# Tangled from chapters/node-definitions.w: edit the chapter, not this file.
"""Node definitions: the built-in library loads, user folders add to it, bad files are
refused by file and field, and the numpy forms are a formula language that never
reaches Python's exec or eval."""

import ast
import json
from pathlib import Path

import numpy as np
import pytest

import qde

from qde.model import (DefinitionError, Formula, FormulaError, NodeLibrary,
                       load_definition)
from qde.model.definitions import BUILTIN_FOLDER

BUILTIN_IDS = {
    "sphere", "box", "rounded_box", "torus", "cylinder", "capsule", "cone", "plane",
    "union", "intersection", "difference",
    "smooth_union", "smooth_intersection", "smooth_difference",
    "translate", "rotate", "scale", "non_uniform_scale", "twisted_box",
    "infinite_repetition", "limited_repetition", "polar_repetition", "mirror",
    "material", "camera", "point_light", "directional_light", "output",
    "bloom", "colour_grade", "vignette", "film_grain",
}


@<Read the sphere's definition and write definitions into a folder@>


@<Test that the library holds the built-in nodes and user folders add to it@>


@<Change one field of a definition document@>


@<List the mistakes of a definition file and their messages@>


@<Test that a bad definition is refused naming the file and the field@>


@<Test that ports and records are refused where they make no sense@>


@<Test that parameters check, normalise and encode their values@>


@<Test that the formula language computes as GLSL does@>


@<Test that formulas never reach exec or eval and loops count whole numbers@>@}

The tests start from the sphere's own file and write their definitions
into a folder of their own.

@d Read the sphere's definition and write definitions into a folder
@{def sphere_document():
    return json.loads((BUILTIN_FOLDER / "sphere.json").read_text())


def write(folder, name, document):
    path = Path(folder) / f"{name}.json"
    path.write_text(document if isinstance(document, str) else json.dumps(document))
    return path@}

The built-in library holds exactly the nodes of the library chapter;
every shape says whether its distance is exact or a bound and has both
its GLSL and its numpy form, and no other node has either.  A user
folder adds its definitions, with their file as their source, but cannot
replace a built-in one, and a folder that does not exist is named.

@d Test that the library holds the built-in nodes and user folders add to it
@{def test_the_built_in_library_holds_every_node_of_the_chapter():
    library = NodeLibrary.load()
    assert {definition.id for definition in library} == BUILTIN_IDS
    for definition in library:
        if definition.output == "sdf":
            assert definition.distance in ("exact", "bound")
            assert definition.glsl and definition.numpy
        else:
            assert definition.distance is None and definition.numpy is None
    assert library["non_uniform_scale"].distance == "bound"
    assert library["output"].input("lights").many


def test_a_user_folder_adds_its_definitions(tmp_path):
    document = dict(sphere_document(), id="ball", name="Ball")
    write(tmp_path, "ball", document)
    library = NodeLibrary.load(tmp_path)
    assert len(library) == len(BUILTIN_IDS) + 1
    assert library["ball"].source == str(tmp_path / "ball.json")
    assert library["ball"].input("radius").default == 1.0


def test_a_user_definition_cannot_replace_a_built_in_one(tmp_path):
    write(tmp_path, "sphere", sphere_document())
    with pytest.raises(DefinitionError,
                       match=r"sphere\.json: id: 'sphere' is already defined by "
                             r".*nodes/sphere\.json"):
        NodeLibrary.load(tmp_path)


def test_a_missing_folder_is_named(tmp_path):
    with pytest.raises(DefinitionError, match="nowhere: not a folder"):
        NodeLibrary.load(tmp_path / "nowhere")@}

A bad file is made by one change of the sphere's document: a value put at
a path of keys, or the key deleted.

@d Change one field of a definition document
@{def change(path, value):
    """A function that changes the sphere's document at path (a list of keys) to value
    (None: delete)."""
    def apply(document):
        *above, last = path
        target = document
        for key in above:
            target = target[key]
        if value is None:
            del target[last]
        else:
            target[last] = value
        return document
    return apply@}

The mistakes are listed in two parts, each mistake with the message that
it must give.

@d List the mistakes of a definition file and their messages
@{BAD_FILES = [
    @<List the mistakes in the fields and inputs of a definition@>
    @<List the mistakes in the forms of a definition@>
]@}

The mistakes in the fields and the inputs are names that are missing,
unknown or malformed, values of the wrong type or range, and reserved
names, which would collide with the generated GLSL.

@d List the mistakes in the fields and inputs of a definition
@{(change(["name"], None), "ball.json: missing field 'name'"),
(change(["colour"], "red"), "ball.json: unknown field 'colour'"),
(change(["id"], "Ball"), "ball.json: id: expected a lower-case identifier"),
(change(["id"], "sphere2"),
 "ball.json: id: 'sphere2' differs from the file name"),
(change(["output"], "mesh"),
 "ball.json: output: expected one of null, 'sdf', 'camera', 'light', 'post', "
 "got 'mesh'"),
(change(["inputs", 0, "type"], "flaot"),
 "ball.json: inputs[0].type: expected one of 'float'"),
(change(["inputs", 0, "defualt"], 1.0),
 "ball.json: inputs[0]: unknown field 'defualt'"),
(change(["inputs", 0, "default"], "big"),
 "ball.json: inputs[0].default: expected a number, got 'big'"),
(change(["inputs", 0, "default"], -1.0),
 "ball.json: inputs[0].default: -1.0 is below the minimum 0.0"),
(change(["inputs", 0, "default"], None),
 "ball.json: inputs[0]: missing field 'default'"),
(change(["inputs", 0, "name"], "length"),
 "ball.json: inputs[0].name: 'length' is reserved"),
(change(["inputs", 0, "name"], "qde_radius"),
 "ball.json: inputs[0].name: names starting with 'qde_'"),
(change(["inputs", 0, "options"], ["a"]),
 "ball.json: inputs[0].options: only an enum has options"),
(change(["inputs", 0, "many"], True),
 "ball.json: inputs[0].many: only a port takes connections"),@}

The mistakes in the forms are a distance that is neither exact nor a
bound, a record of the wrong kind, GLSL that uses QDE's reserved names,
numpy forms that try to leave the formula language (an import,
\texttt{exec}, \texttt{eval}, a dunder attribute) or use a name they do
not have, and faulty bounds, derived values and warnings.

@d List the mistakes in the forms of a definition
@{(change(["distance"], "approximate"),
 "ball.json: distance: expected one of 'exact', 'bound'"),
(change(["distance"], None), "ball.json: missing field 'distance'"),
(change(["record"], {"type": "camera"}),
 "ball.json: record.type: a node whose output is sdf cannot make a camera"),
(change(["glsl"], ["return vec2(length(p) - qde_params[0], 0.0);"]),
 "ball.json: glsl: names starting with 'qde_'"),
(change(["numpy"], ["import os", "return p"]),
 "ball.json: numpy: line 1: Import statements are not part"),
(change(["numpy"], ["return exec('1')"]),
 "ball.json: numpy: line 1: unknown function 'exec'"),
(change(["numpy"], ["return eval(p)"]),
 "ball.json: numpy: line 1: unknown function 'eval'"),
(change(["numpy"], ["return p.__class__"]),
 "ball.json: numpy: line 1: '.__class__' is not a swizzle"),
(change(["numpy"], ["q = p", "return vec2(length(q) - radus, 0.0)"]),
 "ball.json: numpy: line 2: unknown name 'radus'"),
(change(["numpy"], ["radius = 2.0", "return p"]),
 "ball.json: numpy: line 1: cannot assign to the input 'radius'"),
(change(["numpy"], ["return vec2(length(p) - radius,"]),
 "ball.json: numpy: line 1: "),
(change(["lipschitz"], "length(p)"),
 "ball.json: lipschitz: line 1: unknown name 'p'"),
(change(["bounds"], ["-vec3(radius)"]),
 "ball.json: bounds: expected two formulas"),
(change(["bounds"], ["-vec3(radius)", "p"]),
 "ball.json: bounds[1]: line 1: unknown name 'p'"),
(change(["derived"], [{"name": "radius", "type": "float", "formula": "1.0"}]),
 "ball.json: derived[0].name: 'radius' already names an input or a value"),
(change(["derived"], [{"name": "size", "type": "vec2", "formula": "1.0"}]),
 "ball.json: derived[0].type: expected one of 'float', 'vec3'"),
(change(["warnings"], [{"when": "radius > 1.0"}]),
 "ball.json: warnings[0]: missing field 'text'"),@}

Each mistake, written to \texttt{ball.json}, is refused by
\texttt{load\_definition} with a message that begins with the file's
path and holds the expected text, so that a user who writes a node type
is told which file and which field to fix.  A file that is not JSON is
refused with the line and the column.

@d Test that a bad definition is refused naming the file and the field
@{@@pytest.mark.parametrize("mutate, message", BAD_FILES)
def test_a_bad_definition_is_refused_naming_file_and_field(tmp_path, mutate, message):
    path = write(tmp_path, "ball", mutate(dict(sphere_document(), id="ball")))
    with pytest.raises(DefinitionError) as refusal:
        load_definition(path)
    assert str(refusal.value).startswith(str(path.parent) + "/"), refusal.value
    assert message in str(refusal.value)


def test_a_file_that_is_not_json_is_refused_with_line_and_column(tmp_path):
    path = write(tmp_path, "ball", '{"id": "ball",\n  "name" "Ball"}')
    with pytest.raises(DefinitionError,
                       match=r"ball\.json: line 2, column 10: "
                             r"Expecting ':' delimiter"):
        load_definition(path)@}

Ports and records are refused where they make no sense: a distance on a
camera, a camera without its record, a shape port on a camera, a
constant that is not a field of a camera, and a light whose defaults do
not make a light.

@d Test that ports and records are refused where they make no sense
@{def test_ports_and_records_are_refused_where_they_make_no_sense(tmp_path):
    camera = json.loads((BUILTIN_FOLDER / "camera.json").read_text())
    refusals = [
        (dict(camera, distance="exact"),
         "camera.json: distance: only a node whose output is 'sdf' has a distance"),
        ({key: value for key, value in camera.items() if key != "record"},
         "camera.json: record: a node whose output is 'camera' makes a camera "
         "record"),
        (dict(camera, inputs=camera["inputs"] + [{"name": "scene", "type": "sdf"}]),
         "camera.json: inputs[4].type: a node whose output is camera has no sdf "
         "input"),
        (dict(camera, record={"type": "camera", "constants": {"zoom": 2}}),
         "camera.json: record.constants: 'zoom' is not a field of a camera"),
    ]
    light = json.loads((BUILTIN_FOLDER / "point_light.json").read_text())
    refusals.append((dict(light,
                          record={"type": "light", "constants": {"kind": "spot"}}),
                     "point_light.json: record: cannot make a light from the "
                     "defaults"))
    for document, message in refusals:
        path = write(tmp_path, document["id"], document)
        with pytest.raises(DefinitionError) as refusal:
            load_definition(path)
        assert message in str(refusal.value)@}

A parameter checks a value and brings it to its one form: a list of three
numbers becomes a tuple of floats, a whole number refuses a fraction, a
truth value and a text, a flag takes only true or false, and no number
may be NaN.  An enumeration is stored as the index of its option, which
is what the shader receives.

@d Test that parameters check, normalise and encode their values
@{def test_parameters_check_and_normalise_their_values():
    library = NodeLibrary.load()
    factors = library["non_uniform_scale"].input("factors")
    assert factors.check([1, 2, 3]) == (1.0, 2.0, 3.0)
    for wrong, message in [([1, 2], "expected a list of 3 numbers"),
                           ([1, 2, 0], "0.0 is below the minimum 0.001"),
                           ("big", "expected a list of 3 numbers")]:
        with pytest.raises(ValueError, match=message):
            factors.check(wrong)
    count = library["polar_repetition"].input("count")
    assert count.check(5) == 5 and count.encode(5) == (5.0,)
    for wrong in (2.5, True, "6"):
        with pytest.raises(ValueError, match="expected a whole number"):
            count.check(wrong)
    mirror = library["mirror"].input("mirror_y")
    assert mirror.check(True) is True and mirror.encode(True) == (1.0,)
    with pytest.raises(ValueError, match="expected true or false, got 1"):
        mirror.check(1)
    with pytest.raises(ValueError,
                       match="expected a finite number within ±3.4e38, got nan"):
        library["sphere"].input("radius").check(float("nan"))


def test_an_enumeration_is_stored_as_the_index_of_its_option(tmp_path):
    document = dict(sphere_document(), id="ball")
    document["inputs"] = document["inputs"] + [{"name": "axis", "type": "enum",
                                                "options": ["x", "y", "z"],
                                                "default": "y"}]
    axis = load_definition(write(tmp_path, "ball", document)).input("axis")
    assert axis.default == "y" and axis.encode("z") == (2.0,)
    with pytest.raises(ValueError, match="expected one of 'x', 'y', 'z', got 'w'"):
        axis.check("w")@}

The formula language computes as GLSL does where the two differ from
Python: \texttt{mod} and \texttt{fract} of negative numbers, swizzles and
constructors, \texttt{length} row by row, a conditional expression per
element, loops and helpers.  A helper sees only its arguments, as a GLSL
function does.

@d Test that the formula language computes as GLSL does
@{def test_the_formula_language_computes_as_glsl_does():
    def value(text, **inputs):
        names = {name: np.asarray(v, dtype=float) for name, v in inputs.items()}
        return Formula.parse(text, inputs=names).evaluate(names)
    assert value("return mod(-1.0, 3.0)") == 2.0
    assert value("return fract(-0.25)") == 0.75
    assert value("return vec3(2.0)").tolist() == [2.0, 2.0, 2.0]
    assert value("return vec4(v.xz, 1.0, v.y)",
                 v=[1, 2, 3]).tolist() == [1.0, 3.0, 1.0, 2.0]
    assert value("return length(v)",
                 v=[[3, 4, 0], [0, 0, 2]]).tolist() == [[5.0], [2.0]]
    assert value("return v if v.x > 0.0 else -v",
                 v=[[1, 2], [-1, 2]]).tolist() == [[1, 2], [1, -2]]
    assert value("return clamp(v, 0.0, 1.0)",
                 v=[-1, 0.5, 2]).tolist() == [0.0, 0.5, 1.0]
    assert value("t = 0.0\nfor i in range(4):\n    t = t + i\nreturn t") == 6.0
    assert value("def twice(x):\n    return 2.0 * x\nreturn twice(v)",
                 v=[1.5]).tolist() == [3.0]


def test_a_helper_sees_only_its_arguments():
    with pytest.raises(FormulaError, match="line 2: unknown name 'radius'"):
        Formula.parse("def grow(x):\n    return x + radius\nreturn grow(p)",
                      inputs=["p", "radius"])
    with pytest.raises(FormulaError, match="line 2: unknown function 'shape'"):
        Formula.parse("def look(x):\n    return shape(x)\nreturn look(p)",
                      inputs=["p"], ports=["shape"])@}

The claim of section~\ref{sec:formulas}, that nothing of a definition
reaches \texttt{exec} or \texttt{eval}, is read off the syntax tree of
the tangled module itself: it calls neither, nor any other function
that runs text as code.  A loop whose count is not one whole number is
reported when it runs, with its line.

@d Test that formulas never reach exec or eval and loops count whole numbers
@{def test_the_formula_language_never_calls_exec_or_eval():
    """The claim of the chapter, read off the tangled module's own syntax tree."""
    source = Path(qde.__file__).resolve().parent / "model" / "formulas.py"
    called = {node.func.id for node in ast.walk(ast.parse(source.read_text()))
              if isinstance(node, ast.Call) and isinstance(node.func, ast.Name)}
    assert not called & {"exec", "eval", "compile", "__import__", "getattr"}


def test_a_loop_whose_count_is_not_one_whole_number_is_reported_when_it_runs():
    formula = Formula.parse("total = 0.0\nfor i in range(n):\n"
                            "    total = total + 1.0\nreturn total", inputs=["n"])
    assert formula.evaluate({"n": np.array([3.0])}) == 3.0
    with pytest.raises(FormulaError,
                       match="line 2: a loop's count must be one whole number"):
        formula.evaluate({"n": np.array([2.5])})@}
