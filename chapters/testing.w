\chapter{Tests against the truth}
\label{chap:testing}

The tests of the earlier chapters compare QDE with itself: the GLSL form
of a node with its numpy form, the GL renderer with the reference
renderer, a node with the same node at other parameter values. Such a
test catches a bug in one of two forms, and it is blind to a bug made in
both. When the suite was tried against plausible bugs made one at a time
in the tangled code, 5 of 28 went unnoticed for exactly that reason
(\texttt{issues show 15}): the smooth union without its correction term
or with another constant in it, the smooth difference without its
correction, a rotation turning the other way, and a save without its
\texttt{fsync}. Every one of them changes what a user sees or keeps,
and the forms, changing together, kept agreeing.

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
@{def scene(tree, camera=None, lights=()):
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


def moved(offset, node):
    return ("translate", {"offset": offset}, node)


def sphere(radius):
    return ("sphere", {"radius": radius})@| scene moved sphere @}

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
    """Both forms give the hand-derived distance of each (point, distance) of table."""
    points = np.array([point for point, _ in table], np.float64)
    expected = np.array([distance for _, distance in table])
    for form, values in both_forms(scene(tree), points).items():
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
    "sphere": (sphere(1.0), [((0, 0, 0), -1.0), ((2, 0, 0), 1.0), ((0, -3, 0), 2.0),
                             ((1, 2, 2), 2.0), ((0, 0, 0.5), -0.5)]),
    "box": (("box", {"half_size": (1.0, 0.5, 0.25)}),
            [((2, 0, 0), 1.0), ((0, 0, 0), -0.25), ((0, 2, 0), 1.5), ((0, 0, -1), 0.75),
             ((0.9, 0, 0), -0.1), ((2, 1.5, 0), S2), ((-2, 1.5, 1.25), S3)]),
    "rounded_box": (("rounded_box", {"half_size": (1.0, 1.0, 1.0), "radius": 0.25}),
                    [((2, 0, 0), 1.0), ((0, 0, 0), -1.0), ((0, 0, -1.5), 0.5),
                     ((2, 2, 0), 1.25 * S2 - 0.25), ((2, 2, 2), 1.25 * S3 - 0.25)]),
    "torus": (("torus", {"major_radius": 1.0, "minor_radius": 0.25}),
              [((1, 0, 0), -0.25), ((0, 0, -1), -0.25), ((0, 0, 0), 0.75),
               ((2, 0, 0), 0.75), ((1, 1, 0), 0.75), ((0, 1, 0), S2 - 0.25),
               ((0, 0.5, 0), 0.5 * S5 - 0.25)]),
    "cylinder": (("cylinder", {"radius": 0.5, "half_height": 1.0}),
                 [((0, 0, 0), -0.5), ((2, 0, 0), 1.5), ((0, 3, 0), 2.0),
                  ((0, -1.5, 0), 0.5), ((0, 0.9, 0), -0.1), ((1.5, 2, 0), S2),
                  ((0.3, 0, 0.4), 0.0)]),
    "capsule": (("capsule", {"half_height": 0.5, "radius": 0.25}),
                [((0, 0, 0), -0.25), ((0, 1, 0), 0.25), ((1, 0, 0), 0.75),
                 ((0, -1.75, 0), 1.0), ((0, 0, -0.5), 0.25),
                 ((0.3, 0.9, 0.4), math.sqrt(0.41) - 0.25)]),
    "cone": (("cone", {"radius": 0.5, "height": 1.0}),
             [((0, 0, 0), -S5 / 10), ((0, 1.5, 0), 1.0), ((0, -1.5, 0), 1.0),
              ((1.5, -0.5, 0), 1.0), ((1, 0, 0), 0.3 * S5), ((0, 0.5, 1), 2 / S5),
              ((0, -0.4, 0), -0.1)]),
    "plane": (("plane", {"normal": (3.0, 4.0, 0.0), "offset": 1.0}),
              [((3, 4, 0), 4.0), ((0, 0, 0), -1.0), ((0.6, 0.8, 7), 0.0),
               ((-4, 3, 2), -1.0)]),
}@| PRIMITIVES S2 S3 S5 @}

The twisted box turns its cross-section by $\tau y$ about the $y$ axis
and divides the box's distance by its Lipschitz factor $L$
(Chapter~\ref{chap:node-library}). With $\tau = \pi/2$ a quarter turn at
$y = 1$ swaps the extents along $x$ and $z$, and at $y = \frac12$ the
eighth turn tells a twist to the left from one to the right: the point
$(0.3, \frac12, 0.3)$ is turned onto the $z$ axis, $(0.3, \frac12, -0.3)$
onto the $x$ axis.

@d Tabulate the distances of the twisted box
@{TWIST, RIM = 0.5 * math.pi, math.hypot(0.5, 0.25)
L = 0.5 * (TWIST * RIM + math.sqrt((TWIST * RIM) ** 2 + 4.0))
PRIMITIVES["twisted_box"] = (
    ("twisted_box", {"half_size": (0.5, 1.0, 0.25), "twist": TWIST}),
    [(p, d / L) for p, d in [((1, 0, 0), 0.5), ((0, 0, 1), 0.75), ((0, 0, 0), -0.25),
                             ((0.5, 1, 0), 0.25), ((0, 1, 0.5), 0.0), ((0, 3, 0), 2.0),
                             ((0.3, 0.5, 0.3), 0.3 * S2 - 0.25),
                             ((0.3, 0.5, -0.3), 0.3 * S2 - 0.5)]])


@@pytest.mark.parametrize("type_id", sorted(PRIMITIVES))
def test_every_primitive_has_its_hand_derived_distances(type_id):
    assert_distances(*PRIMITIVES[type_id])


def test_the_table_holds_every_primitive_of_the_library():
    primitives = {d.id for d in LIBRARY if d.category == "primitive"}
    assert primitives | {"twisted_box"} == set(PRIMITIVES)@| L @}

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
@{K = 0.4
PAIR = (sphere(1.0), moved((1.0, 0.0, 0.0), sphere(1.0)))
OPERATIONS = {
    "union": ({}, [((3, 0, 0), 1.0), ((-1.2, 0, 0), 0.2), ((0.5, 0, 0), -0.5)]),
    "intersection": ({}, [((3, 0, 0), 2.0), ((-1.2, 0, 0), 1.2), ((0.5, 0, 0), -0.5)]),
    "difference": ({}, [((3, 0, 0), 2.0), ((-1.2, 0, 0), 0.2), ((1.5, 0, 0), 0.5),
                        ((0.5, 0, 0), 0.5)]),
    "smooth_union": ({"k": K}, [((0.5, 0, 0), -0.5 - K / 4),
                                ((0.5 + K / 4, 0, 0), -0.5 - K / 4 - K / 16),
                                ((3, 0, 0), 1.0), ((-1.2, 0, 0), 0.2)]),
    "smooth_intersection": ({"k": K}, [((0.5, 0, 0), -0.5 + K / 4),
                                       ((0.5 + K / 4, 0, 0), -0.5 + K / 4 + K / 16),
                                       ((3, 0, 0), 2.0), ((-1.2, 0, 0), 1.2)]),
    "smooth_difference": ({"k": K}, [((1.5, 0, 0), 0.5 + K / 4),
                                     ((1.5 - K / 4, 0, 0), 0.5 + K / 4 + K / 16),
                                     ((3, 0, 0), 2.0), ((-1.2, 0, 0), 0.2)]),
}


@@pytest.mark.parametrize("type_id", sorted(OPERATIONS))
def test_every_operation_has_its_analytic_values(type_id):
    values, table = OPERATIONS[type_id]
    assert_distances((type_id, values, *PAIR), table)


def test_the_table_holds_every_operation_of_the_library():
    assert {d.id for d in LIBRARY if d.category == "operation"} == set(OPERATIONS)@| K PAIR OPERATIONS @}

An operation also passes on a material: a union that of the nearer
surface, an intersection that of the farther one, which bounds the
result, and a difference always that of $a$. With $a$ red and $b$ blue,
$a$ is nearer at $x = -1.2$ and at $x = 0.45$, $b$ at $x = 3$.

@d Check the materials that the operations pass on
@{def coloured(colour, node):
    return ("material", {"colour": colour}, node)


RED, BLUE = (1.0, 0.0, 0.0), (0.0, 0.0, 1.0)
SURFACES = {"union": [RED, BLUE, RED], "intersection": [BLUE, RED, BLUE],
            "difference": [RED, RED, RED], "smooth_union": [RED, BLUE, RED],
            "smooth_intersection": [BLUE, RED, BLUE], "smooth_difference": [RED, RED, RED]}


@@pytest.mark.parametrize("type_id", sorted(SURFACES))
def test_every_operation_passes_on_the_material_its_definition_names(type_id):
    a, b = coloured(RED, PAIR[0]), coloured(BLUE, PAIR[1])
    compiled = scene((type_id, OPERATIONS[type_id][0], a, b))
    points = [(-1.2, 0, 0), (3, 0, 0), (0.45, 0, 0)]
    for form, values in both_forms(compiled, points).items():
        colours = [compiled.materials[int(m)].colour for m in values[:, 1]]
        assert np.allclose(colours, SURFACES[type_id]), (form, colours)@| coloured SURFACES @}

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
unit beside it.

@d Tabulate where the transforms put their shapes
@{CUBE = ("box", {"half_size": (0.25, 0.25, 0.25)})


def turned(axis, angle, offset):
    return ("rotate", {"axis": axis, "angle": angle}, moved(offset, CUBE))


def cube_at(centre):
    """Distances to the small cube at centre (on an axis, 2 from the origin)."""
    centre = np.array(centre, np.float64)
    beside = centre + ([0.0, 1.0, 0.0] if centre[1] == 0 else [1.0, 0.0, 0.0])
    return [(centre.tolist(), -0.25), ((-centre).tolist(), 3.75), (beside.tolist(), 0.75)]


TRANSFORMS = {
    "translate": (moved((1.0, 2.0, 3.0), sphere(0.5)),
                  [((1, 2, 3), -0.5), ((1, 2, 4), 0.5), ((0, 0, 0), math.sqrt(14) - 0.5)]),
    "rotate about y": (turned((0, 1, 0), 90.0, (2, 0, 0)),
                       cube_at((0, 0, -2)) + [((2, 0, 0), 1.75 * S2)]),
    "rotate about z": (turned((0, 0, 1), 90.0, (2, 0, 0)), cube_at((0, 2, 0))),
    "rotate about x": (turned((1, 0, 0), 90.0, (0, 2, 0)), cube_at((0, 0, 2))),
    "rotate about a diagonal": (turned((1, 1, 1), 120.0, (2, 0, 0)), cube_at((0, 2, 0))),
    "rotate backwards": (turned((0, 1, 0), -90.0, (2, 0, 0)), cube_at((0, 0, 2))),
    "scale": (("scale", {"factor": 2.0}, moved((1, 0, 0), sphere(0.5))),
              [((2, 0, 0), -1.0), ((4, 0, 0), 1.0), ((0, 0, 0), 1.0), ((2, 0, 1.5), 0.5)]),
    "non_uniform_scale": (("non_uniform_scale", {"factors": (2.0, 1.0, 0.5)}, sphere(1.0)),
                          [((4, 0, 0), 0.5), ((0, 0, 0), -0.5), ((0, 3, 0), 1.0),
                           ((1.9, 0, 0), -0.025), ((0, 0, 0.6), 0.1), ((0, 0, 1), 0.5)]),
}@| CUBE turned cube_at TRANSFORMS @}

The non-uniform scale by $\mathbf f = (2, 1, \frac12)$ of the unit sphere
is an ellipsoid of those semi-axes, measured by the node as
$(\lVert\mathbf p/\mathbf f\rVert - 1)\min_i f_i$, a bound: $\frac12$ at
$(4, 0, 0)$, though the surface is 2 away there.

@d Test the transforms against their tables
@{@@pytest.mark.parametrize("case", sorted(TRANSFORMS))
def test_every_transform_puts_its_shape_where_the_right_hand_rule_says(case):
    assert_distances(*TRANSFORMS[case])


def test_the_table_holds_every_transform_of_the_library():
    transforms = {d.id for d in LIBRARY if d.category == "transform"} - {"twisted_box"}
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
@{SIXTHS = [(2.0 * math.cos(a), 0.0, 2.0 * math.sin(a)) for a in np.radians(range(0, 360, 60))]
FOLDS = {
    "mirror x": (("mirror", {"mirror_x": True}, moved((1.0, 0.3, 0.0), sphere(0.5))),
                 [((1, 0.3, 0), -0.5), ((-1, 0.3, 0), -0.5), ((-1, -0.3, 0), 0.1),
                  ((1, 0.3, -1), 0.5)]),
    "mirror y and z": (("mirror", {"mirror_x": False, "mirror_y": True, "mirror_z": True},
                        moved((1.0, 0.3, 0.4), sphere(0.5))),
                       [((1, -0.3, -0.4), -0.5), ((1, 0.3, -0.4), -0.5),
                        ((1, -0.3, 0.4), -0.5), ((-1, 0.3, 0.4), 1.5)]),
    "polar_repetition": (("polar_repetition", {"count": 6},
                          moved((2.0, 0.0, 0.0), sphere(0.5))),
                         [(c, -0.5) for c in SIXTHS]
                         + [((0, 0, 2), math.sqrt(1 + (2 - S3) ** 2) - 0.5),
                            ((0, 2, 0), 2 * S2 - 0.5), ((0, 0, 0), 1.5)]),
    "polar_repetition of four": (("polar_repetition", {"count": 4},
                                  moved((2.0, 0.0, 0.0), sphere(0.5))),
                                 [((0, 0, 2), -0.5), ((0, 0, -2), -0.5), ((-2, 0, 0), -0.5),
                                  ((S2, 0, S2), math.sqrt(8 - 4 * S2) - 0.5)]),
    "infinite_repetition": (("infinite_repetition", {"spacing": (2.0, 3.0, 4.0)},
                             sphere(0.5)),
                            [((2, 0, 0), -0.5), ((4, -3, 8), -0.5), ((1, 0, 0), 0.5),
                             ((0, 1.5, 0), 1.0), ((0, 0, -8), -0.5),
                             ((1, 1.5, 2), math.sqrt(7.25) - 0.5)]),
    "limited_repetition": (("limited_repetition", {"spacing": (1.0, 1.0, 1.0),
                                                   "limit": (1.0, 0.0, 2.0)}, sphere(0.25)),
                           [((1, 0, -2), -0.25), ((-1, 0, 2), -0.25), ((2.5, 0, 0), 1.25),
                            ((0, 1, 0), 0.75), ((0, 0, 3), 0.75), ((3, 0, 3), S5 - 0.25)]),
}


@@pytest.mark.parametrize("case", sorted(FOLDS))
def test_every_fold_puts_its_copies_where_its_definition_says(case):
    assert_distances(*FOLDS[case])


def test_the_table_holds_every_fold_of_the_library():
    folds = {d.id for d in LIBRARY if d.category == "replication"}
    assert folds == {case.split()[0] for case in FOLDS}@| SIXTHS FOLDS @}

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


def frames(gl, compiled, width, height, shading=NO_FOG):
    """The frames of the GL renderer and of the reference renderer."""
    gl.set_scene(compiled)
    return {"glsl": gl.render(width, height, shading=shading),
            "numpy": render_reference(compiled, width, height, shading=shading)}


def encoded(linear, shading=NO_FOG):
    return np.clip(np.asarray(linear, np.float64), 0.0, 1.0) ** (1.0 / shading.gamma)@| gl frames encoded NO_FOG @}

Ground that faces up, lit only by a light below it, shows its ambient
term alone. The ground occludes nothing above itself, so the occlusion is
1; its normal is $+y$, so the ambient light is the sky's zenith colour;
and the light adds nothing, since $\mathbf n\cdot\mathbf l = -1$. Every
pixel of the ground therefore has the colour
$(\rho\, a\, \mathbf c_{\text{zenith}})^{1/\gamma}$, with albedo $\rho$ and
ambient weight $a$.

@d Check a plane lit only by its ambient light
@{def test_a_plane_lit_from_below_shows_only_its_ambient_light(gl):
    albedo = (0.6, 0.4, 0.2)
    compiled = scene(("material", {"colour": albedo, "specular": 1.0},
                      ("plane", {"normal": (0.0, 1.0, 0.0)})),
                     camera={"position": (0.0, 2.0, 4.0), "target": (0.0, 0.0, 0.0)},
                     lights=[("directional_light", {"direction": (0.0, 1.0, 0.0)})])
    zenith = np.asarray(NO_FOG.sky_zenith)
    expected = encoded(np.multiply(albedo, NO_FOG.ambient) * zenith)
    for form, frame in frames(gl, compiled, 48, 32).items():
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
    compiled = scene(("material", {"colour": tuple(albedo), "specular": specular,
                                   "shininess": 8.0}, sphere(1.0)),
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
    compiled = scene(("material", {"colour": (0.0, 0.0, 0.0), "specular": 1.0,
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
    compiled = scene(moved((1.0, 0.5, 0.0), sphere(0.3)),
                     camera={"position": (0.0, 0.0, 5.0), "target": (0.0, 0.0, 0.0)})
    column = width / 2 + height / 2 * 1.0 / (5.0 * tangent) - 0.5
    row = height / 2 - height / 2 * 0.5 / (5.0 * tangent) - 0.5
    for form, frame in frames(gl, compiled, width, height).items():
        rows, columns = np.nonzero(frame.hit)
        assert rows.size > 20, form
        assert abs(columns.mean() - column) <= 0.5, (form, columns.mean(), column)
        assert abs(rows.mean() - row) <= 0.5, (form, rows.mean(), row)@}

The tests of this chapter are one file.

@o tests/test_truth.py
@{@<Imports of the tests against the truth@>


@<Build a compiled scene from a tree of nodes@>


@<Check both forms against a table of distances@>


@<Tabulate the distances of the primitives@>

@<Tabulate the distances of the twisted box@>


@<Tabulate the values of the operations@>


@<Check the materials that the operations pass on@>


@<Tabulate where the transforms put their shapes@>


@<Test the transforms against their tables@>


@<Tabulate where the folds put their copies@>


@<Render a scene with both renderers@>


@<Check a plane lit only by its ambient light@>


@<Check a sphere lit from the eye@>


@<Check that the highlight is where the mirror direction says@>


@<Check that the camera shows right as right and up as up@>
@}
