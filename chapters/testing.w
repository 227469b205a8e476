\chapter{Tests against the truth}
\label{chap:testing}

The tests of the earlier chapters compare QDE with itself: the GLSL form
of a node with its numpy form, the GL renderer with the reference
renderer, a node with the same node at other parameter values. Such a
test catches a bug in one of two forms, and it is blind to a bug made in
both. When the suite was once tried, by hand, against 28 plausible bugs
made one at a time in the tangled code, five went unnoticed. Four of
them for exactly that reason: the smooth union without its correction
term or with another constant in it, the smooth difference without its
correction, and a rotation turning the other way, each made in both
forms, which kept agreeing. The fifth, a save without its
\texttt{fsync}, because no test looked at what a save does in what
order. Every one of them changes what a user sees or keeps.

This chapter adds what compares QDE with something outside it. First,
values derived by hand from each definition: distances at chosen points
for every node, colours in closed form for the terms of the shading, and
the pixel where the camera must show a point. Each table is checked
against the numpy form and against the GLSL form run on the GPU through
\texttt{sample\_map} (Section~\ref{sec:sample-map}) or the GL renderer,
so that a bug in either form, or in both, fails. Second, the habit of
\emph{mutation testing} \cite{demillo-mutation, jia-harman-mutation}: a
table of plausible bugs, kept in this chapter, is applied one at a time
to a copy of the tangled tree, and the tests must fail for each one. A
bug that survives names a test that is missing.

\section{Distances derived by hand}
\label{sec:truth-distances}

A test builds its scene from a tree of nodes written as nested tuples
\texttt{(type, values, *inputs)}; the inputs feed the node's ports in
order. A camera and lights can be added for the tests of shading.

@d Build a compiled scene from a tree of nodes
@{def truth_scene(tree, camera=None, lights=()):
    """The compiled scene of a tree (type, values, *inputs) of nodes, with an optional
    camera (its values) and lights (type, values)."""
    scenes = SceneGraph()
    graph = scenes.root.graph

    def add(node):
        type_id, values, *inputs = node
        made = graph.add_node(LIBRARY[type_id], values)
        for port, child in zip(LIBRARY[type_id].ports, inputs):
            graph.connect(add(child), made.id, port.name)
        return made.id
    output = graph.add_node(LIBRARY["output"])
    graph.connect(add(tree), output.id, "shape")
    if camera is not None:
        camera_node = graph.add_node(LIBRARY["camera"], camera)
        graph.connect(camera_node.id, output.id, "camera")
    for kind, values in lights:
        graph.connect(graph.add_node(LIBRARY[kind], values).id, output.id, "lights")
    return compile_scene(scenes.root)


def moved_to(offset, shape):
    return ("translate", {"offset": offset}, shape)


def ball(radius):
    return ("sphere", {"radius": radius})@| truth_scene moved_to @}

A table is a list of points with the distance that the definition gives
there. The numpy form computes in double precision and must meet each
value to $10^{-12}$; the GLSL form sees points and parameters rounded to
single precision (Section~\ref{sec:sample-map}) and must meet it to
$10^{-5}$.

@d Check both forms against a table of distances
@{def both_forms(compiled, points):
    """The values (N, 2) of the numpy form and of the GLSL form at points."""
    return {"numpy": compiled.evaluate(points), "glsl": sample_map(compiled, points)}


def assert_distances(tree, table):
    """Both forms give the hand-derived distance of each (point, distance)."""
    points = np.array([point for point, _ in table], np.float64)
    expected = np.array([distance for _, distance in table])
    for form, values in both_forms(truth_scene(tree), points).items():
        tolerance = 1e-12 if form == "numpy" else 1e-5
        wrong = np.flatnonzero(np.abs(values[:, 0] - expected) > tolerance)
        assert wrong.size == 0, (f"{form}: at {points[wrong].tolist()} "
                                 f"{values[wrong, 0].tolist()}, "
                                 f"not {expected[wrong].tolist()}")@| both_forms assert_distances @}

\subsection{Primitives}

Each primitive gets points inside, outside along each axis, and beyond an
edge or a corner, where the nearest point of the surface is known from
the shape alone. The box of half-extents $(1, \frac12, \frac14)$ is
$\frac14$ deep at its centre and $\sqrt2$ from the point $(2, \frac32, 0)$,
whose nearest point is the edge at $(1, \frac12, 0)$. The torus lies in
the $xz$ plane: $-r$ on its core circle, $R - r$ at the centre, and
$\sqrt{R^2 + \frac14} - r$ at $(0, \frac12, 0)$, which tells the $xz$ plane
from the $xy$ plane. The cone of radius $\frac12$ and height $1$ has its
base at $y = -\frac12$ and its apex at $y = \frac12$; its side is the line
$(\rho - \frac12) + \frac12(y + \frac12) = 0$ in the half-plane of
$\rho = \lVert\mathbf p_{xz}\rVert$ and $y$, so the centre is
$\frac14/\sqrt{5/4} = \sqrt5/10$ inside it and $(1, 0, 0)$ is
$\frac34/\sqrt{5/4} = 0.3\sqrt5$ outside, the foot of the perpendicular
$(0.4, -0.3)$ lying on the side.

@d Tabulate the distances of the primitives
@{S2, S3, S5 = math.sqrt(2.0), math.sqrt(3.0), math.sqrt(5.0)
PRIMITIVES = {
    "sphere": (
        ball(1.0),
        [((0, 0, 0), -1.0), ((2, 0, 0), 1.0), ((0, -3, 0), 2.0), ((1, 2, 2), 2.0),
         ((0, 0, 0.5), -0.5)]),
    "box": (
        ("box", {"half_size": (1.0, 0.5, 0.25)}),
        [((2, 0, 0), 1.0), ((0, 0, 0), -0.25), ((0, 2, 0), 1.5), ((0, 0, -1), 0.75),
         ((0.9, 0, 0), -0.1), ((2, 1.5, 0), S2), ((-2, 1.5, 1.25), S3)]),
    "rounded_box": (
        ("rounded_box", {"half_size": (1.0, 1.0, 1.0), "radius": 0.25}),
        [((2, 0, 0), 1.0), ((0, 0, 0), -1.0), ((0, 0, -1.5), 0.5),
         ((2, 2, 0), 1.25 * S2 - 0.25), ((2, 2, 2), 1.25 * S3 - 0.25)]),
    "torus": (
        ("torus", {"major_radius": 1.0, "minor_radius": 0.25}),
        [((1, 0, 0), -0.25), ((0, 0, -1), -0.25), ((0, 0, 0), 0.75),
         ((2, 0, 0), 0.75), ((1, 1, 0), 0.75), ((0, 1, 0), S2 - 0.25),
         ((0, 0.5, 0), 0.5 * S5 - 0.25)]),
    "plane": (
        ("plane", {"normal": (3.0, 4.0, 0.0), "offset": 1.0}),
        [((3, 4, 0), 4.0), ((0, 0, 0), -1.0), ((0.6, 0.8, 7), 0.0),
         ((-4, 3, 2), -1.0)]),
}@| S2 S3 S5 @}

The cylinder, the capsule and the cone stand along $y$.

@d Tabulate the distances of the primitives along the y axis
@{PRIMITIVES.update({
    "cylinder": (
        ("cylinder", {"radius": 0.5, "half_height": 1.0}),
        [((0, 0, 0), -0.5), ((2, 0, 0), 1.5), ((0, 3, 0), 2.0), ((0, -1.5, 0), 0.5),
         ((0, 0.9, 0), -0.1), ((1.5, 2, 0), S2), ((0.3, 0, 0.4), 0.0)]),
    "capsule": (
        ("capsule", {"half_height": 0.5, "radius": 0.25}),
        [((0, 0, 0), -0.25), ((0, 1, 0), 0.25), ((1, 0, 0), 0.75),
         ((0, -1.75, 0), 1.0), ((0, 0, -0.5), 0.25),
         ((0.3, 0.9, 0.4), math.sqrt(0.41) - 0.25)]),
    "cone": (
        ("cone", {"radius": 0.5, "height": 1.0}),
        [((0, 0, 0), -S5 / 10), ((0, 1.5, 0), 1.0), ((0, -1.5, 0), 1.0),
         ((1.5, -0.5, 0), 1.0), ((1, 0, 0), 0.3 * S5), ((0, 0.5, 1), 2 / S5),
         ((0, -0.4, 0), -0.1)]),
})@}

The twisted box turns its cross-section by $\tau y$ about the $y$ axis
and divides the box's distance by its Lipschitz factor $L$
(Chapter~\ref{chap:node-library}). With $\tau = \pi/2$ a quarter turn at
$y = 1$ swaps the extents along $x$ and $z$, and at $y = \frac12$ the
eighth turn tells a twist to the left from one to the right: the point
$(0.3, \frac12, 0.3)$ is turned onto the $z$ axis, $(0.3, \frac12, -0.3)$
onto the $x$ axis.

@d Tabulate the distances of the twisted box
@{TWIST, RIM = 0.5 * math.pi, math.hypot(0.5, 0.25)
TWIST_LIPSCHITZ = 0.5 * (TWIST * RIM + math.sqrt((TWIST * RIM) ** 2 + 4.0))
PRIMITIVES["twisted_box"] = (
    ("twisted_box", {"half_size": (0.5, 1.0, 0.25), "twist": TWIST}),
    [(p, d / TWIST_LIPSCHITZ) for p, d in [
        ((1, 0, 0), 0.5), ((0, 0, 1), 0.75), ((0, 0, 0), -0.25), ((0.5, 1, 0), 0.25),
        ((0, 1, 0.5), 0.0), ((0, 3, 0), 2.0), ((0.3, 0.5, 0.3), 0.3 * S2 - 0.25),
        ((0.3, 0.5, -0.3), 0.3 * S2 - 0.5)]])


@@pytest.mark.parametrize("type_id", sorted(PRIMITIVES))
def test_every_primitive_has_its_hand_derived_distances(type_id):
    assert_distances(*PRIMITIVES[type_id])


def test_the_table_holds_every_primitive_of_the_library():
    primitives = {d.id for d in LIBRARY if d.category == "primitive"}
    assert primitives | {"twisted_box"} == set(PRIMITIVES)@| TWIST_LIPSCHITZ @}

\subsection{Operations}

The smooth minimum of Chapter~\ref{chap:node-library},
\[ h = \max(k - |a - b|, 0)/k, \qquad
   \operatorname{smin}_k(a, b) = \min(a, b) - h^2 \tfrac k4, \]
has three values that a table can hold: where $a = b$, $h = 1$ and the
crease is filled by $\frac k4$; where $|a - b| = \frac k2$, $h = \frac12$
and by $\frac k{16}$; where $|a - b| \ge k$ it is the plain minimum. The
smooth intersection is $-\operatorname{smin}_k(-a, -b)$ and the smooth
difference $-\operatorname{smin}_k(-a, b)$, so their counterparts are
$\max(a, b) + \frac k4$ and $\max(a, -b) + \frac k4$. Two unit spheres,
$a$ at the origin and $b$ at $(1, 0, 0)$, give every case on the $x$ axis:
between them $a = x - 1$ and $b = -x$, equal at $x = \frac12$ and
$\frac k2$ apart at $x = \frac12 + \frac k4$; beyond $b$, $a = -b$ at
$x = \frac32$; far out at $x = 3$, $a = 2$ and $b = 1$; at $x = -1.2$,
$a = 0.2$ and $b = 1.2$.

@d Tabulate the values of the operations
@{BLEND = 0.4
PAIR = (ball(1.0), moved_to((1.0, 0.0, 0.0), ball(1.0)))
FILL, HALF_FILL = BLEND / 4, BLEND / 16
OPERATIONS = {
    "union": ({}, [((3, 0, 0), 1.0), ((-1.2, 0, 0), 0.2), ((0.5, 0, 0), -0.5)]),
    "intersection": ({}, [((3, 0, 0), 2.0), ((-1.2, 0, 0), 1.2),
                          ((0.5, 0, 0), -0.5)]),
    "difference": ({}, [((3, 0, 0), 2.0), ((-1.2, 0, 0), 0.2), ((1.5, 0, 0), 0.5),
                        ((0.5, 0, 0), 0.5)]),
    "smooth_union": ({"k": BLEND}, [((0.5, 0, 0), -0.5 - FILL),
                                    ((0.5 + FILL, 0, 0), -0.5 - FILL - HALF_FILL),
                                    ((3, 0, 0), 1.0), ((-1.2, 0, 0), 0.2)]),
    "smooth_intersection": ({"k": BLEND}, [
        ((0.5, 0, 0), -0.5 + FILL), ((0.5 + FILL, 0, 0), -0.5 + FILL + HALF_FILL),
        ((3, 0, 0), 2.0), ((-1.2, 0, 0), 1.2)]),
    "smooth_difference": ({"k": BLEND}, [((1.5, 0, 0), 0.5 + FILL),
                                         ((1.5 - FILL, 0, 0), 0.5 + FILL + HALF_FILL),
                                         ((3, 0, 0), 2.0), ((-1.2, 0, 0), 0.2)]),
}


@@pytest.mark.parametrize("type_id", sorted(OPERATIONS))
def test_every_operation_has_its_analytic_values(type_id):
    values, table = OPERATIONS[type_id]
    assert_distances((type_id, values, *PAIR), table)


def test_the_table_holds_every_operation_of_the_library():
    assert {d.id for d in LIBRARY if d.category == "operation"} == set(OPERATIONS)@| BLEND FILL HALF_FILL PAIR OPERATIONS @}

An operation also passes on a material: a union that of the nearer
surface, an intersection that of the farther one, which bounds the
result, and a difference always that of $a$. With $a$ red and $b$ blue,
$a$ is nearer at $x = -1.2$ and at $x = 0.45$, $b$ at $x = 3$.

@d Check the materials that the operations pass on
@{def coloured(colour, shape):
    return ("material", {"colour": colour}, shape)


RED, BLUE = (1.0, 0.0, 0.0), (0.0, 0.0, 1.0)
SURFACES = {"union": [RED, BLUE, RED], "intersection": [BLUE, RED, BLUE],
            "difference": [RED, RED, RED], "smooth_union": [RED, BLUE, RED],
            "smooth_intersection": [BLUE, RED, BLUE],
            "smooth_difference": [RED, RED, RED]}


@@pytest.mark.parametrize("type_id", sorted(SURFACES))
def test_every_operation_passes_on_the_material_its_definition_names(type_id):
    a, b = coloured(RED, PAIR[0]), coloured(BLUE, PAIR[1])
    compiled = truth_scene((type_id, OPERATIONS[type_id][0], a, b))
    points = [(-1.2, 0, 0), (3, 0, 0), (0.45, 0, 0)]
    for form, values in both_forms(compiled, points).items():
        colours = [compiled.materials[int(m)].colour for m in values[:, 1]]
        assert np.allclose(colours, SURFACES[type_id]), (form, colours)@| SURFACES @}

\subsection{Transforms and their handedness}

A rotation by $\theta$ about the unit axis $\mathbf k$ takes $\mathbf p$
to $R\mathbf p = \mathbf p\cos\theta + (\mathbf k\times\mathbf p)\sin\theta
+ \mathbf k(\mathbf k\cdot\mathbf p)(1 - \cos\theta)$ (Rodrigues' formula,
the right-hand rule), so the rotated shape is evaluated at $R^{-1}\mathbf
p$, the same formula with $-\theta$. A sign flipped in both forms turns
every shape the other way and keeps the forms in agreement; the tests
therefore say where a turned shape must lie. A small cube offset along
$+x$ and turned by $+90^\circ$ about $y$ lies along $-z$, about $z$ along
$+y$; one offset along $+y$ turned about $x$ lies along $+z$; a turn by
$120^\circ$ about $(1, 1, 1)$ takes $x$ to $y$, and one by $-90^\circ$
about $y$ takes $x$ to $+z$. Each placement is checked by three points: the
cube's centre, the point opposite it through the origin, and a point one
unit beside it. Translations are folded by the compiler into the frame
of the point (Section~\ref{sec:origin}), and two of them, one inside the
other, must add up.

@d Place a small cube by a rotation
@{CUBE = ("box", {"half_size": (0.25, 0.25, 0.25)})


def turned(axis, angle, offset):
    return ("rotate", {"axis": axis, "angle": angle}, moved_to(offset, CUBE))


def cube_at(centre):
    """Distances to the small cube at centre (on an axis, 2 from the origin)."""
    centre = np.array(centre, np.float64)
    beside = centre + ([0.0, 1.0, 0.0] if centre[1] == 0 else [1.0, 0.0, 0.0])
    return [(centre.tolist(), -0.25), ((-centre).tolist(), 3.75),
            (beside.tolist(), 0.75)]@| CUBE cube_at @}

@d Tabulate where the transforms put their shapes
@{TRANSFORMS = {
    "translate": (
        moved_to((1.0, 2.0, 3.0), ball(0.5)),
        [((1, 2, 3), -0.5), ((1, 2, 4), 0.5), ((0, 0, 0), math.sqrt(14) - 0.5)]),
    "translate twice": (
        moved_to((0.0, 2.0, 0.0), moved_to((1.0, 0.0, 0.0), ball(0.5))),
        [((1, 2, 0), -0.5), ((1, 0, 0), 1.5), ((-1, -2, 0), math.sqrt(20) - 0.5)]),
    "rotate about y": (turned((0, 1, 0), 90.0, (2, 0, 0)),
                       cube_at((0, 0, -2)) + [((2, 0, 0), 1.75 * S2)]),
    "rotate about z": (turned((0, 0, 1), 90.0, (2, 0, 0)), cube_at((0, 2, 0))),
    "rotate about x": (turned((1, 0, 0), 90.0, (0, 2, 0)), cube_at((0, 0, 2))),
    "rotate about a diagonal": (turned((1, 1, 1), 120.0, (2, 0, 0)),
                                cube_at((0, 2, 0))),
    "rotate backwards": (turned((0, 1, 0), -90.0, (2, 0, 0)), cube_at((0, 0, 2))),
    "scale": (
        ("scale", {"factor": 2.0}, moved_to((1, 0, 0), ball(0.5))),
        [((2, 0, 0), -1.0), ((4, 0, 0), 1.0), ((0, 0, 0), 1.0), ((2, 0, 1.5), 0.5)]),
    "non_uniform_scale": (
        ("non_uniform_scale", {"factors": (2.0, 1.0, 0.5)}, ball(1.0)),
        [((4, 0, 0), 0.5), ((0, 0, 0), -0.5), ((0, 3, 0), 1.0), ((1.9, 0, 0), -0.025),
         ((0, 0, 0.6), 0.1), ((0, 0, 1), 0.5)]),
}@| TRANSFORMS @}

The non-uniform scale by $\mathbf f = (2, 1, \frac12)$ of the unit sphere
is an ellipsoid of those semi-axes, measured by the node as
$(\lVert\mathbf p/\mathbf f\rVert - 1)\min_i f_i$, a bound: $\frac12$ at
$(4, 0, 0)$, though the surface is 2 away there.

@d Test the transforms against their tables
@{@@pytest.mark.parametrize("case", sorted(TRANSFORMS))
def test_every_transform_puts_its_shape_where_the_right_hand_rule_says(case):
    assert_distances(*TRANSFORMS[case])


def test_the_table_holds_every_transform_of_the_library():
    transforms = {d.id for d in LIBRARY if d.category == "transform"}
    transforms.remove("twisted_box")
    assert transforms == {case.split()[0] for case in TRANSFORMS}@}

\subsection{Folds}

A fold puts copies of its shape where its definition says, and nowhere
else. The mirror copies a sphere of radius $\frac12$ across the chosen
planes only: mirrored in $x$, the copy at $(-1, 0.3, 0)$ exists and none
at $(-1, -0.3, 0)$. The polar repetition of count $n$ puts copies every
$360^\circ/n$ about $y$, starting at the child: for $n = 6$ a sphere at
$(2, 0, 0)$ has copies at $(2\cos 60^\circ j, 0, 2\sin 60^\circ j)$, and
the point $(0, 0, 2)$ between two of them is $\sqrt{1 + (2 - \sqrt3)^2}$
from the nearest centre. The infinite repetition puts a copy in the
centre of every cell; the limited one only in the cells within its limit,
so that beyond the limit the outermost copy is the nearest.

@d Tabulate where the folds put their copies
@{SIXTHS = [(2.0 * math.cos(a), 0.0, 2.0 * math.sin(a))
          for a in np.radians(range(0, 360, 60))]
FOLDS = {
    "mirror x": (
        ("mirror", {"mirror_x": True}, moved_to((1.0, 0.3, 0.0), ball(0.5))),
        [((1, 0.3, 0), -0.5), ((-1, 0.3, 0), -0.5), ((-1, -0.3, 0), 0.1),
         ((1, 0.3, -1), 0.5)]),
    "mirror y and z": (
        ("mirror", {"mirror_x": False, "mirror_y": True, "mirror_z": True},
         moved_to((1.0, 0.3, 0.4), ball(0.5))),
        [((1, -0.3, -0.4), -0.5), ((1, 0.3, -0.4), -0.5), ((1, -0.3, 0.4), -0.5),
         ((-1, 0.3, 0.4), 1.5)]),
    "polar_repetition": (
        ("polar_repetition", {"count": 6}, moved_to((2.0, 0.0, 0.0), ball(0.5))),
        [(c, -0.5) for c in SIXTHS]
        + [((0, 0, 2), math.sqrt(1 + (2 - S3) ** 2) - 0.5), ((2, 1, 0), 0.5),
           ((0, 0, 0), 1.5)]),
    "polar_repetition of four": (
        ("polar_repetition", {"count": 4}, moved_to((2.0, 0.0, 0.0), ball(0.5))),
        [((0, 0, 2), -0.5), ((0, 0, -2), -0.5), ((-2, 0, 0), -0.5),
         ((S2, 0, S2), math.sqrt(8 - 4 * S2) - 0.5)]),
}@| SIXTHS FOLDS @}

The lattices put a copy at the centre of every cell, or of every cell
within the limit; a child off its cell's centre has its nearest copy in
the neighbouring cell, which the node must search: at $x = -0.9$ the
nearest copy of a sphere placed at $x = 0.8$ is the one at $-1.2$, in the
cell beside the point's own. A child narrower than its cell takes the
node's one-cell form (Section~\ref{sec:one-cell}); a child that reaches
into the next cells takes its window, and each form has cases of its own.

@d Tabulate where the lattices put their copies
@{FOLDS.update({
    "infinite_repetition": (
        ("infinite_repetition", {"spacing": (2.0, 3.0, 4.0)}, ball(0.5)),
        [((2, 0, 0), -0.5), ((4, -3, 8), -0.5), ((1, 0, 0), 0.5), ((0, 1.5, 0), 1.0),
         ((0, 0, -8), -0.5), ((1.6, 2.6, 3.6), math.sqrt(0.48) - 0.5)]),
    "infinite_repetition off the centre": (
        ("infinite_repetition", {"spacing": (2.0, 2.0, 2.0)},
         moved_to((0.8, 0.0, 0.0), ball(0.5))),
        [((-1.2, 0, 0), -0.5), ((-0.9, 0, 0), -0.2), ((0.8, 0, 2), -0.5),
         ((2.8, 0, 0), -0.5), ((-0.2, 0, 0), 0.5)]),
    "infinite_repetition reaching the next cell": (
        ("infinite_repetition", {"spacing": (1.0, 1.0, 1.0)},
         moved_to((0.3, 0.0, 0.0), ball(0.6))),
        [((0.3, 0, 0), -0.6), ((-0.7, 0, 0), -0.6), ((0.7, 0, 0), -0.2),
         ((0.3, 0, 0.95), -0.55)]),
    "limited_repetition": (
        ("limited_repetition", {"spacing": (1.0, 1.0, 1.0), "limit": (1.0, 0.0, 2.0)},
         ball(0.25)),
        [((1, 0, -2), -0.25), ((-1, 0, 2), -0.25), ((2.5, 0, 0), 1.25),
         ((0, 1, 0), 0.75), ((0, 0, 3), 0.75), ((3, 0, 3), S5 - 0.25)]),
    "limited_repetition reaching the next cell": (
        ("limited_repetition", {"spacing": (1.0, 1.0, 1.0), "limit": (1.0, 0.0, 0.0)},
         ball(0.6)),
        [((1, 0, 0), -0.6), ((-1, 0, 0), -0.6), ((1.5, 0, 0), -0.1),
         ((2.5, 0, 0), 0.9)]),
})


@@pytest.mark.parametrize("case", sorted(FOLDS))
def test_every_fold_puts_its_copies_where_its_definition_says(case):
    assert_distances(*FOLDS[case])


def test_the_table_holds_every_fold_of_the_library():
    folds = {d.id for d in LIBRARY if d.category == "replication"}
    assert folds == {case.split()[0] for case in FOLDS}@}

\section{Colours in closed form}
\label{sec:truth-colours}

The shading of Chapter~\ref{chap:rendering} is a sum of terms, each of
which can be isolated by a scene and a light: with the fog switched off,
a pixel's colour is then a formula of the material and the light alone.
Each test renders with the GL renderer and with the reference renderer
and holds both to the formula.

@d Render a scene with both renderers
@{@@pytest.fixture(scope="module")
def gl():
    headless_context()
    made = Renderer()
    yield made
    made.delete()


NO_FOG = ShadingOptions(fog_density=0.0)


def frames(gl, compiled, width, height, shading=NO_FOG, tracing=TracingOptions()):
    """The frames of the GL renderer and of the reference renderer."""
    gl.set_scene(compiled)
    return {"glsl": gl.render(width, height, tracing, shading),
            "numpy": render_reference(compiled, width, height, tracing, shading)}


def encoded(linear, shading=NO_FOG):
    return np.clip(np.asarray(linear, np.float64), 0.0, 1.0) ** (1.0 / shading.gamma)@| NO_FOG @}

Ground that faces up, lit only by a light below it, shows its ambient
term alone. The ground occludes nothing above itself, so the occlusion is
1; its normal is $+y$, so the ambient light is the sky's zenith colour;
and the light adds nothing, since $\mathbf n\cdot\mathbf l = -1$. Every
pixel of the ground therefore has the colour
$(\rho\, a\, \mathbf c_{\text{zenith}})^{1/\gamma}$, with albedo $\rho$ and
ambient weight $a$. The light must add nothing because it lies behind
the surface, not merely because the ground shadows it, so the test is
made once more with the shadows switched off.

@d Check a plane lit only by its ambient light
@{@@pytest.mark.parametrize("shadow_steps", [16, 0])
def test_a_plane_lit_from_below_shows_only_its_ambient_light(gl, shadow_steps):
    albedo = (0.6, 0.4, 0.2)
    compiled = truth_scene(("material", {"colour": albedo, "specular": 1.0},
                      ("plane", {"normal": (0.0, 1.0, 0.0)})),
                     camera={"position": (0.0, 2.0, 4.0), "target": (0.0, 0.0, 0.0)},
                     lights=[("directional_light", {"direction": (0.0, 1.0, 0.0)})])
    zenith = np.asarray(NO_FOG.sky_zenith)
    expected = encoded(np.multiply(albedo, NO_FOG.ambient) * zenith)
    tracing = TracingOptions(shadow_steps=shadow_steps)
    for form, frame in frames(gl, compiled, 48, 32, tracing=tracing).items():
        assert frame.hit[16:].all(), form
        error = np.abs(frame.colour[frame.hit][:, :3] - expected).max()
        assert error <= 1e-3, (form, error)@}

A sphere lit by a point light at the eye is brightest at its centre: at
the centre pixel of an image with an odd number of rows and columns, the
normal, the direction to the light and the direction to the eye are one
and the same, so that the diffuse term is 1, the mirrored light meets the
eye and the highlight is the full specular weight $s$, nothing shadows
the light, nothing occludes the sphere, and the normal $+z$ sees the sky
halfway between horizon and zenith:
\[ \mathbf c = \Bigl(\rho\bigl(a\,\tfrac12(\mathbf c_{\text{horizon}}
   + \mathbf c_{\text{zenith}}) + 1\bigr) + s\Bigr)^{1/\gamma}. \]
Away from the centre every term is smaller, so the centre is the
brightest pixel, by a margin.

@d Check a sphere lit from the eye
@{def test_a_sphere_lit_from_the_eye_is_brightest_at_its_centre(gl):
    albedo, specular, eye = np.array([0.4, 0.3, 0.2]), 0.3, (0.0, 0.0, 4.0)
    glossy = {"colour": tuple(albedo), "specular": specular, "shininess": 8.0}
    compiled = truth_scene(("material", glossy, ball(1.0)),
                     camera={"position": eye, "target": (0.0, 0.0, 0.0),
                             "fov_degrees": 40.0},
                     lights=[("point_light", {"position": eye, "intensity": 1.0})])
    sky = 0.5 * (np.asarray(NO_FOG.sky_horizon) + np.asarray(NO_FOG.sky_zenith))
    expected = encoded(albedo * (NO_FOG.ambient * sky + 1.0) + specular)
    for form, frame in frames(gl, compiled, 33, 33).items():
        centre = frame.colour[16, 16, :3]
        assert np.abs(centre - expected).max() <= 2e-3, (form, centre, expected)
        brightness = frame.colour[..., :3].sum(axis=2) * frame.hit
        brightest = np.unravel_index(np.argmax(brightness), brightness.shape)
        assert brightest == (16, 16), form
        assert brightness[16, 16] - np.sort(brightness.ravel())[-2] > 1e-4, form@}

The highlight lies where the light, mirrored in the surface, meets the
eye. On a black, glossy plane $y = 0$ the highlight is all there is to
see; with the eye at $(0, 1, 4)$ and the light at $(0, 3, -4)$, the
light's image below the plane is $(0, -3, -4)$, and the line from the eye
to that image meets the plane at $(0, 0, 2)$, where the brightest pixel
must be (to within the length that one pixel covers on the plane seen at
that slant, about $0.07$).

@d Check that the highlight is where the mirror direction says
@{def hit_points(compiled, frame):
    """The world points (H, W, 3) where the primary rays stopped."""
    height, width = frame.hit.shape
    camera = camera_frame(compiled.camera, height)
    directions = primary_directions(camera, width, height).reshape(height, width, 3)
    return camera.eye + frame.distance[..., None] * directions


def test_the_highlight_is_where_the_light_is_mirrored_into_the_eye(gl):
    compiled = truth_scene(("material", {"colour": (0.0, 0.0, 0.0), "specular": 1.0,
                                   "shininess": 400.0}, ("plane", {})),
                     camera={"position": (0.0, 1.0, 4.0), "target": (0.0, 0.0, 0.0)},
                     lights=[("point_light", {"position": (0.0, 3.0, -4.0),
                                              "intensity": 0.8})])
    for form, frame in frames(gl, compiled, 64, 64).items():
        brightness = frame.colour[..., 0] * frame.hit
        row, column = np.unravel_index(np.argmax(brightness), brightness.shape)
        assert brightness[row, column] >= 0.8 * encoded(0.8), form
        point = hit_points(compiled, frame)[row, column]
        assert np.linalg.norm(point - (0.0, 0.0, 2.0)) <= 0.07, (form, point)@| hit_points @}

A camera that mirrors the image is caught by where it shows a point. The
pinhole camera looking from $(0, 0, 5)$ at the origin, with vertical
field of view $\phi$, shows the point $(x, y, 0)$ at $\frac h2 \cdot
x/(5\tan\frac\phi2)$ pixels right of the image's centre and $\frac h2
\cdot y/(5\tan\frac\phi2)$ above it, for an image $h$ pixels high. A small
ball at $(1, \frac12, 0)$ must have its pixels centred there, in an image
that is wider than it is high, so that a swap of width and height is
caught too.

@d Check that the camera shows right as right and up as up
@{def test_the_camera_shows_right_as_right_and_up_as_up(gl):
    width, height, tangent = 64, 48, math.tan(math.radians(22.5))
    compiled = truth_scene(moved_to((1.0, 0.5, 0.0), ball(0.3)),
                     camera={"position": (0.0, 0.0, 5.0), "target": (0.0, 0.0, 0.0)})
    column = width / 2 + height / 2 * 1.0 / (5.0 * tangent) - 0.5
    row = height / 2 - height / 2 * 0.5 / (5.0 * tangent) - 0.5
    for form, frame in frames(gl, compiled, width, height).items():
        rows, columns = np.nonzero(frame.hit)
        assert rows.size > 20, form
        assert abs(columns.mean() - column) <= 0.5, (form, columns.mean(), column)
        assert abs(rows.mean() - row) <= 0.5, (form, rows.mean(), row)@}

The tests of this chapter are one file.

@d Tabulate and test the distances of every node
@{@<Tabulate the distances of the primitives@>

@<Tabulate the distances of the primitives along the y axis@>

@<Tabulate the distances of the twisted box@>


@<Tabulate the values of the operations@>


@<Check the materials that the operations pass on@>


@<Place a small cube by a rotation@>


@<Tabulate where the transforms put their shapes@>


@<Test the transforms against their tables@>


@<Tabulate where the folds put their copies@>

@<Tabulate where the lattices put their copies@>@}

@d Test the colours of shading and the camera's pixels
@{@<Render a scene with both renderers@>


@<Check a plane lit only by its ambient light@>


@<Check a sphere lit from the eye@>


@<Check that the highlight is where the mirror direction says@>


@<Check that the camera shows right as right and up as up@>@}

@o tests/test_truth.py
@{# Tangled from chapters/testing.w: edit the chapter, not this file.
@<Import for the tests against the truth@>


@<Build a compiled scene from a tree of nodes@>


@<Check both forms against a table of distances@>


@<Tabulate and test the distances of every node@>


@<Test the colours of shading and the camera's pixels@>
@}

\section{Mutation testing}
\label{sec:mutation}

A test suite is as good as the bugs it catches, and the way to find out
is to make the bugs \cite{demillo-mutation}. A \emph{mutation} is one
plausible bug: a piece of text in one tangled file (or a few, where the
bug would be made in two forms at once) replaced by another. The suite
\emph{kills} the mutation when some test fails with it in place; a
mutation that \emph{survives} is a bug a user could meet and no test
would notice. Mutation tools generate their bugs by rule (every
\texttt{<} made \texttt{<=}, every constant changed) \cite{jia-harman-mutation};
most of what such rules make is either caught at once or changes
nothing a user sees. The table here is written by hand instead, each
entry with the reason a user would care, so that it holds the bugs this
project's chapters could plausibly contain, and it grows with each
feature.

The runner lives in the tangled package, beside the tree it copies; the
repository holds that tree, the tests and the tools.

@d Name the runner's folders and its error
@{BUILD = Path(qde.__file__).resolve().parent.parent
ROOT = BUILD.parent
OUTPUT = BUILD / "bench"


class MutationError(Exception):
    """A mutation that cannot be made, or tests that fail without one."""@| ROOT MutationError @}

@d Describe a mutation
@{@@dataclass(frozen=True)
class Mutation:
    """A plausible bug: in each (file, text, replacement) of edits, file relative to
    the root of a checkout, every occurrence of text (which must occur) is replaced.
    tests: the pytest arguments that must fail with the bug in place."""

    family: str
    name: str
    why: str
    tests: tuple
    edits: tuple


def family_bugs(family, tests, *entries):
    """The mutations (name, why, *edits) of one family, each run with tests."""
    return [Mutation(family, name, why, tests, tuple(edits))
            for name, why, *edits in entries]@| Mutation family_bugs @}

\subsection{Which tests run}

The whole suite takes minutes on the two cores of this machine, too long
to run once per mutation. Each family of mutations names the test files
that cover its code: those of the chapter that defines the mutated files,
and the tests against the truth wherever they reach it (the nodes, the
compiler, the tracer and shading, the camera). The tests run with
\texttt{-x}, so that a killed mutation costs only the time to its first
failing test. The choice is checked in two ways: before any mutation is
applied, every chosen set of tests must pass on an unmutated copy (so
that a kill means the bug, not a broken test), and a mutation that
survives its set is a missing test in the chapter that the set belongs
to, which is where the test is then added.

@d Choose the tests that cover each family of mutations
@{TRUTH_TESTS = "build/tests/test_truth.py"
NODE_TESTS = (TRUTH_TESTS, "tests/test_library.py")
COMPILER_TESTS = ("tests/test_compiler.py", TRUTH_TESTS)
SHADING_TESTS = (TRUTH_TESTS, "tests/test_render.py",
                 "build/tests/test_reference.py")
GRAPH_TESTS = ("build/tests/test_graph.py", "build/tests/test_scenes.py")
STORAGE_TESTS = ("build/tests/test_writing_files.py",
                 "build/tests/test_hostile_files.py", "build/tests/test_scenes.py")
NUWEB_TESTS = ("tests/test_nuweb.py",)
COMMAND_TESTS = ("build/tests/test_application.py",
                 "build/tests/test_animation_commands.py",
                 "-k", "not random_session and not killed_at_any_moment")
CURVE_TESTS = ("build/tests/test_curves.py",)
TIMELINE_TESTS = ("build/tests/test_timeline.py", "build/tests/test_animation.py")@| TRUTH_TESTS NODE_TESTS COMPILER_TESTS SHADING_TESTS GRAPH_TESTS STORAGE_TESTS NUWEB_TESTS COMMAND_TESTS CURVE_TESTS TIMELINE_TESTS @}

The application's tests leave out the random session and the save
killed at every moment, which take almost a minute between them; the
other tests of the commands undo and redo every kind of command against
the saved file.

\subsection{The table of bugs}

A node's bug is made in its definition file, where it reaches both the
GLSL form and the numpy form at once: that is the bug that the
comparisons between the forms cannot see.

@d List the plausible bugs of the primitives
@{def node_file(type_id):
    return f"build/qde/nodes/{type_id}.json"


PRIMITIVE_BUGS = family_bugs(
    "primitives", NODE_TESTS,
    ("sphere by its diameter", "every sphere is drawn at half its size",
     (node_file("sphere"), "length(p) - radius", "length(p) - 0.5 * radius")),
    ("box without its inside", "the box is hollow to rays that start inside it",
     (node_file("box"), " + min(max(q.x, max(q.y, q.z)), 0.0)", "")),
    ("rounded box not shrunk first", "a rounded box is larger than its size says",
     (node_file("rounded_box"), "abs(p) - half_size + r", "abs(p) - half_size")),
    ("torus standing up", "the ring lies in the xy plane instead of the ground's",
     (node_file("torus"), "length(p.xz)", "length(p.xy)")),
    ("cylinder with its sizes swapped", "radius and height trade places",
     (node_file("cylinder"), "vec2(radius, half_height)",
      "vec2(half_height, radius)")),
    ("capsule with one half", "the capsule is half as long, off its centre",
     (node_file("capsule"), "clamp(p.y, -half_height, half_height)",
      "clamp(p.y, 0.0, half_height)")),
    ("cone of half the height", "the cone's side is not where its base and apex are",
     (node_file("cone"), "vec2(-radius, 2.0 * h)", "vec2(-radius, h)")),
    ("plane with an unnormalised normal", "a plane moves with its normal's length",
     (node_file("plane"), "dot(p, normalize(normal))", "dot(p, normal)")),
    ("twist the other way", "the twisted box turns left where it should turn right",
     (node_file("twisted_box"), "c * p.x - s * p.z", "c * p.x + s * p.z"),
     (node_file("twisted_box"), "s * p.x + c * p.z", "-s * p.x + c * p.z")))@| node_file PRIMITIVE_BUGS @}

The operations' bugs include the three smooth-minimum bugs that the
suite once missed, and bugs of the material an operation passes on or a
material node gives.

@d List the plausible bugs of the operations
@{OPERATION_BUGS = family_bugs(
    "operations", NODE_TESTS,
    ("smooth union without its correction", "the crease is not filled: a hard union",
     (node_file("smooth_union"), " - h * h * k * 0.25", "")),
    ("smooth union with twice the correction", "the blend bulges twice as far",
     (node_file("smooth_union"), "h * h * k * 0.25", "h * h * k * 0.5")),
    ("smooth intersection with a linear blend", "a kink where the blend is smooth",
     (node_file("smooth_intersection"), "h * h * k * 0.25", "h * k * 0.25")),
    ("smooth intersection made hard", "the edge of the intersection is not rounded",
     (node_file("smooth_intersection"), "-smin(-first.x, -second.x, k)",
      "max(first.x, second.x)")),
    ("smooth difference without its correction", "the cut has a sharp edge",
     (node_file("smooth_difference"), " - h * h * k * 0.25", "")),
    ("difference the other way round", "a minus b shows b minus a",
     (node_file("difference"), "max(first.x, -second.x)", "max(-first.x, second.x)")),
    ("intersection as a union", "an intersection shows both shapes whole",
     (node_file("intersection"), "first.x > second.x", "first.x < second.x")),
    ("smooth union's material always a's", "b is painted in a's colour",
     (node_file("smooth_union"), "first.y if first.x < second.x else second.y",
      "first.y")),
    ("material node without its material", "a coloured shape keeps the default grey",
     (node_file("material"), "vec2(shape(p).x, material)", "shape(p)")))@| OPERATION_BUGS @}

The transforms' bugs include the rotation that turns the other way in
both forms, which the suite once missed.

@d List the plausible bugs of the transforms and folds
@{TRANSFORM_BUGS = family_bugs(
    "transforms and folds", NODE_TESTS,
    ("rotation the other way", "every rotated shape turns left for right",
     (node_file("rotate"), "- cross(k, p) * s", "+ cross(k, p) * s")),
    ("rotation in radians", "an angle in degrees is read as radians",
     (node_file("rotate"), "radians(angle)", "angle")),
    ("translation the other way", "a shape moved by +x lies at -x",
     (node_file("translate"), "p - offset", "p + offset")),
    ("scale without its distance", "a scaled shape's distance is off by the factor",
     (node_file("scale"), "h.x * factor", "h.x")),
    ("non-uniform scale multiplied", "the shape shrinks where it should grow",
     (node_file("non_uniform_scale"), "p / factors", "p * factors")),
    ("mirror with x and z swapped", "the copy appears across the wrong plane",
     (node_file("mirror"), "vec3(mirror_x, mirror_y, mirror_z)",
      "vec3(mirror_z, mirror_y, mirror_x)")),
    ("polar repetition from the z axis", "the copies do not start at the child",
     (node_file("polar_repetition"), "atan(p.z, p.x)", "atan(p.x, p.z)")),
    ("polar repetition over half a turn", "twice the copies, half as far apart",
     (node_file("polar_repetition"), "6.283185307179586 / float(count)",
      "3.141592653589793 / float(count)")),
    ("one cell around the copy, not its box", "an off-centre copy's neighbour is lost",
     (node_file("infinite_repetition"), "round((p - box_centre) / spacing)",
      "round(p / spacing)")),
    ("infinite repetition searching the wrong side", "an off-centre copy is lost",
     (node_file("infinite_repetition"), "side = step(0.0, q)",
      "side = step(q, 0.0)")),
    ("limited repetition one cell short", "the last row of copies is missing",
     (node_file("limited_repetition"), "clamp(first + vec3(i, j, k), -limit, limit)",
      "clamp(first + vec3(i, j, k), -limit, limit - 1.0)")))@| TRANSFORM_BUGS @}

The compiler's bugs are in its folding of translations into the frame of
the point (Section~\ref{sec:origin}), its slots of parameters and its
GLSL text for materials and switches.

@d List the plausible bugs of the compiler
@{def compiler_file(module):
    return f"build/qde/compiler/{module}.py"


COMPILER_BUGS = family_bugs(
    "compiler", COMPILER_TESTS,
    ("folded frames moved the other way", "nested translations add up wrongly",
     (compiler_file("topology"), "frames[fold.caller] - moved.get(fold.caller, 0.0)",
      "frames[fold.caller] + moved.get(fold.caller, 0.0)")),
    ("folded offset from the wrong end", "a moved shape is mirrored about the eye",
     (compiler_file("topology"), "0.0 if fold.carries else move - frame",
      "0.0 if fold.carries else frame - move")),
    ("one slot per parameter", "a vector parameter overwrites the next one",
     (compiler_file("topology"), "first += entry.size", "first += 1")),
    ("materials off by one in GLSL", "each shape shows its neighbour's material",
     (compiler_file("glsl"), 'f"{reached.material}.0"',
      'f"{reached.material - 1}.0"')),
    ("switches inverted in GLSL", "a switch that is on acts as off on the GPU",
     (compiler_file("glsl"), "({slots[0]} != 0.0)", "({slots[0]} == 0.0)")))@| compiler_file COMPILER_BUGS @}

The tracer's and the shading's bugs are made in both of their forms,
the GLSL of the tracer and the reference renderer, where the comparison
of the two renderers cannot see them; one bug of the hit test is made in
the GLSL alone, as a check that the comparison itself still works. The
camera's frame is shared by both renderers, so a bug in it is in both.

@d List the plausible bugs of the tracer, the shading and the camera
@{TRACER_FILE = "build/qde/render/tracer.glsl"
REFERENCE_FILE = "build/qde/render/reference.py"
CAMERA_FILE = "build/qde/render/camera.py"
SHADING_BUGS = family_bugs(
    "tracer, shading and camera", SHADING_TESTS,
    ("highlight facing away", "the highlight appears where the eye cannot see it",
     (TRACER_FILE, "dot(mirrored, -direction)", "dot(mirrored, direction)"),
     (REFERENCE_FILE, '"ij,ij->i", mirrored, -directions[lit]',
      '"ij,ij->i", mirrored, directions[lit]')),
    ("ambient sky upside down", "ground takes the horizon's colour as its ambient",
     (TRACER_FILE, "0.5 + 0.5 * n.y", "0.5 - 0.5 * n.y"),
     (REFERENCE_FILE, "(0.5 + 0.5 * normals[:, 1:2])",
      "(0.5 - 0.5 * normals[:, 1:2])")),
    ("lights shine through from behind", "a light below the ground darkens it",
     (TRACER_FILE, "if (diffuse <= 0.0) {", "if (diffuse <= -2.0) {"),
     (REFERENCE_FILE, "lit = diffuse > 0.0", "lit = diffuse > -2.0")),
    ("gamma applied the wrong way", "every picture is too dark",
     (TRACER_FILE, "vec3(1.0 / render_gamma)", "vec3(render_gamma)"),
     (REFERENCE_FILE, "** (1.0 / shading.gamma)", "** shading.gamma")),
    ("hit test without the footprint", "far surfaces take more steps (GLSL only)",
     (TRACER_FILE, "if (d <= render_epsilon * t) {", "if (d <= render_epsilon) {")),
    ("sun from the wrong side", "a directional light shines from where it points to",
     ("build/qde/render/lighting.py", "-shines / np.linalg.norm(shines)",
      "shines / np.linalg.norm(shines)")),
    ("mirrored camera", "the picture shows left as right",
     (CAMERA_FILE, "np.cross(forward, np.asarray(camera.up, np.float64))",
      "np.cross(np.asarray(camera.up, np.float64), forward)")),
    ("field of view doubled", "the picture shows twice the angle it should",
     (CAMERA_FILE, "np.radians(camera.fov_degrees) / 2.0",
      "np.radians(camera.fov_degrees)")),
    ("aspect by the width", "a wide picture is squashed",
     (TRACER_FILE, "/ render_resolution.y;", "/ render_resolution.x;"),
     (REFERENCE_FILE, "(2.0 * x - width) / height, (2.0 * y - height) / height",
      "(2.0 * x - width) / width, (2.0 * y - height) / width")))@| TRACER_FILE REFERENCE_FILE CAMERA_FILE SHADING_BUGS @}

The rules of the graph and of the scene tree keep a project sound; a rule
that is not enforced lets a user make a graph that cannot be compiled or
a tree that loses scenes.

@d List the plausible bugs of the graph and scene rules
@{GRAPH_FILE, SCENES_FILE = "build/qde/model/graph.py", "build/qde/model/scenes.py"
GRAPH_BUGS = family_bugs(
    "graph and scene rules", GRAPH_TESTS,
    ("cycles accepted", "a connection closes a loop and the compiler never ends",
     (GRAPH_FILE, "if self._feeds(target, source):", "if False:")),
    ("ports matched by name", "no shape can be connected to anything",
     (GRAPH_FILE, "if giver.definition.output != port.type:",
      "if giver.definition.output != port.name:")),
    ("one-connection ports take many", "a second shape silently replaces the first",
     (GRAPH_FILE, "if not port.many and self.connections_into(target, input):",
      "if port.many and self.connections_into(target, input):")),
    ("a scene moved below itself", "the scene and its children vanish from the tree",
     (SCENES_FILE, "        above = parent\n", "        above = parent._parent\n")),
    ("a deleted scene's children keep their names", "names stay taken by lost scenes",
     (SCENES_FILE, "in self._scene_and_below(scene):\n            del self._named",
      "in [scene]:\n            del self._named")))@| GRAPH_FILE SCENES_FILE GRAPH_BUGS @}

Storage must keep what a user saved, whole, across a crash: the first of
these bugs is the one the suite once missed.

@d List the plausible bugs of storage
@{FILES_FILE, PROJECT_FILE = "build/qde/storage/files.py", "build/qde/model/project.py"
STORAGE_BUGS = family_bugs(
    "storage", STORAGE_TESTS,
    ("save without fsync", "a crash after saving can leave an empty project file",
     (FILES_FILE, "os.fsync(file.fileno())", "pass")),
    ("folder not synced", "a crash can forget that the new file replaced the old",
     (FILES_FILE, "_sync_folder(target.parent)", "pass")),
    ("saved file unreadable by others", "the file's mode is that of a temporary file",
     (FILES_FILE, "os.chmod(temporary, mode)", "pass")),
    ("temporary file elsewhere", "the rename crosses file systems and is not atomic",
     (FILES_FILE, "suffix=\".tmp\", dir=target.parent)", "suffix=\".tmp\")")),
    ("future versions accepted", "a newer file is read as if it were understood",
     (PROJECT_FILE, 'field("version").choice(1, 2)',
      'field("version").choice(1, 2, 3)')),
    ("saved as version 1", "a saved film cannot be opened again",
     (PROJECT_FILE, '{"version": 2, "timeline"', '{"version": 1, "timeline"')))@| FILES_FILE PROJECT_FILE STORAGE_BUGS @}

The nuweb tool lies outside \texttt{build/}; its bugs are made in the
copy of \texttt{tools/nuweb.py} that the mutation's checkout holds, and
its own tests run the copy.

@d List the plausible bugs of the nuweb tool
@{NUWEB_FILE = "tools/nuweb.py"
NUWEB_BUGS = family_bugs(
    "the nuweb tool", NUWEB_TESTS,
    ("uses lose their column", "tangled Python loses its fragments' indentation",
     (NUWEB_FILE, "return prefix + ' ' * line[0]", "return prefix")),
    ("unchanged files rewritten", "each tangle touches every file; make redoes all",
     (NUWEB_FILE, "        if not always_replace:\n",
      "        if always_replace:\n")),
    ("a doubled escape kept double", "every @@@@ in the code comes out as @@@@",
     (NUWEB_FILE, "out.append(Token('@@', esc, shown_name, line))",
      "out.append(Token('@@', esc + esc, shown_name, line))")))@| NUWEB_FILE NUWEB_BUGS @}

The editor's commands must undo to exactly the state before them,
whatever was merged into them.

@d List the plausible bugs of the editor's commands
@{COMMANDS_FILE = "build/qde/app/commands.py"
COMMAND_BUGS = family_bugs(
    "editor commands", COMMAND_TESTS,
    ("undoing a delete loses the connections", "deleted nodes come back unconnected",
     (COMMANDS_FILE, "graph.connect(c.source, c.target, c.input, index)", "pass")),
    ("a merged edit redoes its first step", "redo after a drag gives back its start",
     (COMMANDS_FILE, "        self.value = later.value\n        return True",
      "        return True")),
    ("merged moves forget where they started", "undo of a drag moves a node half way",
     (COMMANDS_FILE, "self._before.setdefault(node_id, position)",
      "self._before[node_id] = position")),
    ("a restored connection goes last", "undo of a disconnect reorders the lights",
     (COMMANDS_FILE, "                                 self._index)",
      "                                 None)")))@| COMMANDS_FILE COMMAND_BUGS @}

The Shadertoy exporter (Chapter~\ref{chap:shadertoy}) must write a shader
that draws what QDE draws, from the scene time that the user chose.

@d List the plausible bugs of the Shadertoy exporter
@{EXPORTER_FILE = "build/qde/app/shadertoy.py"
EXPORTER_BUGS = family_bugs(
    "Shadertoy exporter", ("build/tests/test_shadertoy.py",),
    ("the export starts at time 0", "an excerpt of a film plays from its beginning",
     (EXPORTER_FILE, "qde_setup(iResolution.xy, START + iTime);",
      "qde_setup(iResolution.xy, iTime);")),
    ("values written with four digits", "the exported scene is not quite the scene",
     (EXPORTER_FILE, 'text = f"{number:.9g}"', 'text = f"{number:.4g}"')),
    ("a moving difference turned around", "an animated offset moves the other way",
     (EXPORTER_FILE, 'f"({_scalar(x)} - {_scalar(y)})"',
      'f"({_scalar(y)} - {_scalar(x)})"')))@| EXPORTER_FILE EXPORTER_BUGS @}

The post-processing passes (Chapter~\ref{chap:post-processing}) must do
in GLSL what their numpy reference does; a bug in one form is a picture
that the user did not ask for.

@d List the plausible bugs of the post-processing passes
@{POST_FILE = "build/qde/render/post.glsl"
POST_BUGS = family_bugs(
    "post-processing", ("build/tests/test_post.py",),
    ("bloom gathers the whole image", "everything glows, not only the highlights",
     (POST_FILE, "sum += threshold ? max(c - post_threshold, 0.0) : c;", "sum += c;")),
    ("a blur along one axis only", "the glow smears sideways",
     (POST_FILE, "at + i * ivec2(post_direction)", "at + i * ivec2(1, 0)")),
    ("saturation turned around", "more saturation gives less colour",
     (POST_FILE, "c = luminance + post_saturation * (c - luminance);",
      "c = c + post_saturation * (luminance - c);")),
    ("a vignette about the corner", "the picture darkens from one corner",
     (POST_FILE, "length(position - 0.5 * size)", "length(position)")),
    ("the grain forgets its seed", "two seeds give the same grain",
     (POST_FILE, "post_hash(uint(post_seed) + post_hash(frame))",
      "post_hash(post_hash(frame))")),
    ("lift raises the highlights", "the lift brightens white instead of black",
     (POST_FILE, "c + post_lift * (1.0 - c)", "c + post_lift * c")))@| POST_FILE POST_BUGS @}

The curves of the animation are pure functions of time and their keys.

@d List the plausible bugs of the curves
@{CURVES_FILE = "build/qde/model/curves.py"
CURVE_BUGS = family_bugs(
    "curves", CURVE_TESTS,
    ("linear keys run backwards", "a linear move starts at its end",
     (CURVES_FILE, "start.value + (end.value - start.value) * fraction",
      "end.value + (start.value - end.value) * fraction")),
    ("uneven keys weighted the other way", "a smooth curve bends at the wrong key",
     (CURVES_FILE, "w1, w2 = 2 * h1 + h0, h1 + 2 * h0",
      "w1, w2 = h1 + 2 * h0, 2 * h1 + h0")),
    ("a turning key not flat", "a smooth curve runs past its peak",
     (CURVES_FILE, "            slopes.append(0.0)",
      "            slopes.append(before)")),
    ("a loop measured from zero", "a loop jumps when its first key is not at 0",
     (CURVES_FILE, "first + (time - first) % (last - first)",
      "first + (time - first) % last")),
    ("a Hermite basis without its constant", "smooth curves start from nothing",
     (CURVES_FILE, "(2 * s3 - 3 * s2 + 1) * v0", "(2 * s3 - 3 * s2) * v0")),
    ("a constant key holds the next value", "a step comes one key early",
     (CURVES_FILE, "return start.value\n        span",
      "return end.value\n        span")))@| CURVES_FILE CURVE_BUGS @}

The time line decides which scene is seen when, and at what scene time.

@d List the plausible bugs of the time line
@{TIMELINE_FILE = "build/qde/model/timeline.py"
TIMELINE_BUGS = family_bugs(
    "time line", TIMELINE_TESTS,
    ("a clip shows its end", "two clips claim the same frame at a cut",
     (TIMELINE_FILE, "return self.start <= time < self.end",
      "return self.start <= time <= self.end")),
    ("offset subtracted", "a clip that starts later in its scene starts earlier",
     (TIMELINE_FILE, "time - self.start + self.offset",
      "time - self.start - self.offset")),
    ("bars counted from zero", "the transport shows bar 0 at the start",
     (TIMELINE_FILE, "return bar + 1, beat + 1", "return bar, beat + 1")),
    ("overlap tested against the start", "a clip may be dropped over another's end",
     (TIMELINE_FILE, "other.start < clip.end", "other.start < clip.start")),
    ("snap rounds down", "a key dragged just before a beat snaps to the one before",
     (TIMELINE_FILE, "round(time / length) * length",
      "math.floor(time / length) * length")))@| TIMELINE_FILE TIMELINE_BUGS @}

\subsection{The runner}

Each mutation is made in a checkout of its own: a temporary folder with
copies of \texttt{build/qde}, \texttt{build/tests}, \texttt{tests/} and
\texttt{tools/}, laid out as in the repository, since the tests find the
package and the tool beside themselves. The tangled tree itself is never
touched. A text that no longer occurs in its file (because the code
moved on) stops the run with the mutation's name: the table must follow
the code.

@d Make a checkout with a mutation in place
@{def checkout(into, mutation=None):
    """Copy what the tests read into the folder into; apply mutation's edits there.
    Returns the number of places changed."""
    skip = shutil.ignore_patterns("__pycache__", "*.pyc")
    for part in ("qde", "tests"):
        shutil.copytree(BUILD / part, into / "build" / part, ignore=skip)
    shutil.copytree(ROOT / "tests", into / "tests", ignore=skip)
    shutil.copytree(ROOT / "tools", into / "tools", ignore=skip)
    changed = 0
    for path, text, replacement in (mutation.edits if mutation else ()):
        file = into / path
        source = file.read_text(encoding="utf-8")
        if text not in source:
            raise MutationError(f"mutation {mutation.name!r}: {path} no longer "
                                f"holds {text!r}")
        changed += source.count(text)
        file.write_text(source.replace(text, replacement), encoding="utf-8")
    return changed@| checkout @}

The tests run as \texttt{make test} runs them, with the checkout's
package and harness first on the path, in a process of their own with a
time limit: a bug that makes a test hang is killed by the limit. Exit
status 1 (a test failed) and 2 (a module did not even import) kill the
mutation; any other failure is the runner's and stops it.

@d Run a set of tests in a checkout
@{def run_tests(root, tests, limit=600):
    """('passed' | 'failed' | 'timeout', seconds) of pytest on tests in root."""
    environment = {**os.environ, "PYTHONDONTWRITEBYTECODE": "1",
                   "PYTHONPATH": f"{root / 'build'}{os.pathsep}{root / 'tests'}"}
    command = [sys.executable, "-m", "pytest", "-q", "-x", "-p", "harness",
               "-p", "no:cacheprovider", *tests]
    start = time.perf_counter()
    try:
        done = subprocess.run(command, cwd=root, env=environment, capture_output=True,
                              text=True, timeout=limit)
    except subprocess.TimeoutExpired:
        return "timeout", time.perf_counter() - start
    seconds = time.perf_counter() - start
    if done.returncode not in (0, 1, 2):
        tail = (done.stdout + done.stderr).strip().splitlines()[-3:]
        raise MutationError(f"pytest {' '.join(tests)}: exit {done.returncode}: "
                            + " / ".join(tail))
    return ("passed" if done.returncode == 0 else "failed"), seconds@| run_tests @}

The run first checks every set of tests on an unmutated checkout, then
applies the mutations one at a time, each in a fresh checkout, and
records for each whether it was killed and how long that took. Named
mutations (by the start of their names) can be run alone while a test
is written; only a run of the whole table writes its results.

@d Run the mutations and record what survived
@{def run_mutations(mutations, limit=600):
    """The rows (mutation, outcome, seconds) of running mutations."""
    with tempfile.TemporaryDirectory(prefix="qde-mutate-") as folder:
        clean = Path(folder) / "clean"
        checkout(clean)
        for tests in dict.fromkeys(m.tests for m in mutations):
            outcome, seconds = run_tests(clean, tests, limit)
            print(f"unmutated: {outcome} in {seconds:.0f} s: {' '.join(tests)}",
                  flush=True)
            if outcome != "passed":
                raise MutationError(f"the unmutated tests fail: {' '.join(tests)}")
        rows = []
        for number, mutation in enumerate(mutations, 1):
            root = Path(folder) / f"m{number}"
            checkout(root, mutation)
            outcome, seconds = run_tests(root, mutation.tests, limit)
            shutil.rmtree(root)
            result = "survived" if outcome == "passed" else "killed"
            rows.append((mutation, result, seconds))
            print(f"{number:3d} {result:8s} {seconds:5.1f} s  {mutation.name}",
                  flush=True)
    return rows@| run_mutations @}

The results are a CSV file, one row per mutation, and a \LaTeX{} file
with the score and one table per family, which this chapter shows.
\texttt{make mutate} keeps a copy of the \LaTeX{} file in
\texttt{chapters/mutate-results.tex}, so that the thesis can be typeset
without the minutes that the run takes; the file says when and on
what machine it was measured.

@d Write the rows of the mutations and their table
@{def write_results(rows, seconds):
    """build/bench/mutate.csv and build/bench/mutate.tex of the rows of a run."""
    OUTPUT.mkdir(parents=True, exist_ok=True)
    write_csv(OUTPUT / "mutate.csv",
              [("family", "mutation", "result", "seconds", "files"),
               *((m.family, m.name, result, f"{s:.1f}",
                  " ".join(dict.fromkeys(path for path, _, _ in m.edits)))
                 for m, result, s in rows)])
    killed = sum(result == "killed" for _, result, _ in rows)
    when = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    lines = [f"% Written by python -m qde.bench.mutate on {when}.",
             f"\\newcommand{{\\mutateKilled}}{{{killed}}}",
             f"\\newcommand{{\\mutateTotal}}{{{len(rows)}}}",
             f"\\newcommand{{\\mutateWhen}}{{{when}}}",
             f"\\newcommand{{\\mutateMachine}}{{{os.cpu_count()} cores, "
             f"{processor()}}}",
             f"\\newcommand{{\\mutateMinutes}}{{{seconds / 60.0:.0f}}}"]
    lines += ["\\newcommand{\\mutateTables}{%", *family_tables(rows), "}"]
    write_file(OUTPUT / "mutate.tex", "\n".join(lines) + "\n")


def family_tables(rows):
    """One small table per family of mutations, two side by side."""
    lines = []
    for number, family in enumerate(dict.fromkeys(m.family for m, _, _ in rows)):
        lines += ["\\begin{minipage}[t]{0.49\\textwidth}\\centering\\footnotesize",
                  "\\begin{tabular}{p{4.5cm}rr}", "\\toprule",
                  f"\\multicolumn{{3}}{{l}}{{\\emph{{{family}}}}}\\\\", "\\midrule"]
        lines += [f"{m.name} & {result} & {s:.1f}\\,s\\\\"
                  for m, result, s in rows if m.family == family]
        lines += ["\\bottomrule", "\\end{tabular}", "\\end{minipage}"]
        lines.append("\\hfill" if number % 2 == 0 else "\\par\\medskip")
    return lines@| family_tables @}

@d Run the table of mutations from the command line
@{MUTATIONS = (PRIMITIVE_BUGS + OPERATION_BUGS + TRANSFORM_BUGS + COMPILER_BUGS
             + SHADING_BUGS + GRAPH_BUGS + STORAGE_BUGS + NUWEB_BUGS + COMMAND_BUGS
             + EXPORTER_BUGS + POST_BUGS + CURVE_BUGS + TIMELINE_BUGS)


def main(arguments=None):
    """Run every mutation, or those whose names start with one of the arguments."""
    names = sys.argv[1:] if arguments is None else arguments
    chosen = [m for m in MUTATIONS
              if not names or any(m.name.startswith(n) for n in names)]
    if not chosen:
        raise SystemExit(f"mutate: no mutation is called {' or '.join(names)}")
    start = time.perf_counter()
    try:
        rows = run_mutations(chosen)
    except MutationError as error:
        raise SystemExit(f"mutate: {error}") from None
    seconds = time.perf_counter() - start
    survivors = [m.name for m, result, _ in rows if result == "survived"]
    print(f"mutate: {len(rows) - len(survivors)} of {len(rows)} killed "
          f"in {seconds:.0f} s"
          + (f"; survived: {', '.join(survivors)}" if survivors else ""))
    if not names:
        write_results(rows, seconds)
        print(f"mutate: wrote {OUTPUT / 'mutate.csv'} and {OUTPUT / 'mutate.tex'}")
    return 1 if survivors else 0@| MUTATIONS @}

The table is the bugs of every family, in the order of the chapters.

@d List the plausible bugs of every family
@{@<List the plausible bugs of the primitives@>


@<List the plausible bugs of the operations@>


@<List the plausible bugs of the transforms and folds@>


@<List the plausible bugs of the compiler@>


@<List the plausible bugs of the tracer, the shading and the camera@>


@<List the plausible bugs of the graph and scene rules@>


@<List the plausible bugs of storage@>


@<List the plausible bugs of the nuweb tool@>


@<List the plausible bugs of the editor's commands@>


@<List the plausible bugs of the Shadertoy exporter@>


@<List the plausible bugs of the post-processing passes@>


@<List the plausible bugs of the curves@>


@<List the plausible bugs of the time line@>@}

@o qde/bench/mutate.py
@{# Tangled from chapters/testing.w: edit the chapter, not this file.
@<Import for the mutation runner@>


@<Name the runner's folders and its error@>


@<Describe a mutation@>


@<Choose the tests that cover each family of mutations@>


@<List the plausible bugs of every family@>


@<Make a checkout with a mutation in place@>


@<Run a set of tests in a checkout@>


@<Run the mutations and record what survived@>


@<Write the rows of the mutations and their table@>


@<Run the table of mutations from the command line@>


if __name__ == "__main__":
    sys.exit(main())
@}

\subsection{What the mutations found}
\label{sec:mutation-results}

\input{chapters/mutate-results.tex}

The first run of the table, on 17 December 2026 when these tests were
written, killed 60 of its then 68 mutations. Each of the eight survivors taught something, and
each is now killed:
\begin{itemize}
\item \emph{Limited repetition one cell short}, first made in the clamp
  that finds the point's cell: the node searches the neighbouring cells
  within the limit as well, and so restores the missing copy. The
  mutation changed nothing a user sees (an \emph{equivalent} mutation);
  the table now makes the bug in the clamp of the cells searched, which
  the tests kill.
\item \emph{Folded frames moved the other way}: no test put a translation
  inside another, where the compiler's frames add up; the transforms'
  table now does (\texttt{translate twice}).
\item \emph{Lights shine through from behind}: the plane under a light
  from below was kept dark by its own shadow, not by the test of the
  normal against the light; the test now runs with shadows off as well.
\item \emph{A scene moved below itself}: the tests refused a move below
  a child, never one into the scene itself; now they do.
\item \emph{Temporary file elsewhere}: the test of the order of writes
  did not say where the temporary file lies; a file made in another
  folder is renamed across file systems, which is not atomic. The test
  now records the folder.
\item \emph{A merged edit undoes to its last step}, first made in where
  the value before an edit is kept: the command runs again only on redo,
  after undo has put the first value back, so it was equivalent. The bug
  that replaced it, a merged edit that redoes its first step, survived
  too: no test redid a drag. The drag test now redoes both drags.
\item \emph{Smooth keys overshoot}, first made by removing the clamp of
  the smooth interpolation: the Fritsch--Butland slopes never overshoot,
  so the clamp guards only against rounding and the mutation was
  equivalent. Two bugs of the slopes replaced it, and were killed.
\item \emph{Snap rounds down}: the test snapped only times that round
  down; it now snaps one that rounds up.
\end{itemize}
The five bugs that the suite once missed (the introduction of this
chapter) are in the table too: the two of the smooth union, the one of
the smooth difference, the rotation the other way and the save without
\texttt{fsync}; the tests against the truth and the recorded order of
writes kill each of them.

The last run, of \mutateWhen{} on \mutateMachine, killed \mutateKilled{}
of \mutateTotal{} mutations in \mutateMinutes{} minutes (the seconds of
each mutation include copying the tree and starting pytest):

\mutateTables

\section{Weak tests}
\label{sec:weak-tests}

The same search through the suite found tests that could hardly fail.
Each is strengthened, or says in a comment why it is enough:
\begin{itemize}
\item The command line's picture was checked to have a spread of
  colours (\texttt{std > 10}), and its debug view to have one saturated
  pixel; both are now compared pixel by pixel with the picture that the
  renderer draws in the test's own process.
\item The tracer program was checked to have a name greater than 0; it is
  now checked to be linked, to hold the scene's parameters and the
  tracer's uniforms, and to be gone after \texttt{delete}.
\item The render benchmark's test asserted only that its module constant
  \texttt{RUNS} is at least 3; it now counts the frames drawn for each
  configuration.
\item Every exact node was allowed 2\,\% of points with a gradient that
  is not of length 1; no point of the 5000 fails, and now at most 5 may.
\item The limited repetition was checked against itself with another
  limit; it is now checked against nine boxes whose distances the test
  computes from the box's formula.
\item The compiler's layout of parameters and its empty input were
  checked as text of the generated GLSL only; the text stays (it is the
  contract with the renderer, which uploads the array by slot), and the
  GLSL is now also evaluated at points.
\item The test that primitives are negative at one point and positive at
  another is replaced by the tables of Section~\ref{sec:truth-distances}.
\item The spread of colours that the view and the bundled scenes are
  checked for stays, with a comment: it only rules out that two blank
  pictures agree, and the pictures themselves are compared exactly.
\end{itemize}

