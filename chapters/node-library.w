\chapter{The node library}
\label{chap:node-library}

This chapter is QDE's built-in library: every node type that a new project
can use, each with the mathematics it implements and its definition file.
The files are tangled into \texttt{qde/nodes/}, from which the library of
chapter~\ref{chap:node-definitions} loads them.

Most of the distance functions are those collected by Quilez
\cite{quilez-sdf}, whose notes mark each one as \emph{exact} or a
\emph{bound}.  We use the same words with a precise meaning.  A function
$f\colon\mathbb{R}^3\to\mathbb{R}$ describes the solid $\{f\le0\}$.  It is
\emph{exact} when $|f(\mathbf p)|$ is the Euclidean distance from
$\mathbf p$ to the surface $\{f=0\}$.  It is a \emph{bound} when
$|f(\mathbf p)|$ never exceeds that distance, which holds whenever $f$ is
\emph{1-Lipschitz}:
\begin{equation}
\label{eq:lipschitz}
|f(\mathbf a) - f(\mathbf b)| \le \lVert\mathbf a - \mathbf b\rVert
\quad\text{for all } \mathbf a, \mathbf b.
\end{equation}
A bound is all that sphere tracing needs \cite{hart-sphere-tracing}: a ray may
advance by $f(\mathbf p)$ without passing through the surface.  An exact
function is better, because its steps are as long as they can be.  The tests
of this chapter (\texttt{tests/test\_library.py}) hold every node to its word:
for each node marked exact or bound they sample
inequality~(\ref{eq:lipschitz}) on pairs of random points and require
$|f(\mathbf a) - f(\mathbf b)| / \lVert\mathbf a-\mathbf b\rVert \le 1 +
10^{-4}$, and for each node marked exact they check that the gradient has
length~1 almost everywhere, as the gradient of a distance does.

Every node returns a pair: the distance and the index of a material.  The
primitives return material 0, the default; operations pass on the material
of the surface that is nearest, or the one that bounds the result.

\section{Primitives}

All primitives stand at the origin, in their natural orientation; a
translation or rotation node puts them elsewhere.

\subsection{Sphere}

The distance to a sphere of radius $r$ is the distance to its centre less
the radius, exact:
\[ f(\mathbf p) = \lVert\mathbf p\rVert - r. \]

@o qde/nodes/sphere.json
@{{
  "id": "sphere",
  "name": "Sphere",
  "category": "primitive",
  "description": "A sphere of the given radius around the origin.",
  "inputs": [
    {"name": "radius", "type": "float", "default": 1.0, "min": 0.0}
  ],
  "output": "sdf",
  "distance": "exact",
  "bounds": ["-vec3(radius)", "vec3(radius)"],
  "glsl": ["return vec2(length(p) - radius, 0.0);"],
  "numpy": ["return vec2(length(p) - radius, 0.0)"]
}
@}

\subsection{Box}

A box with half-extents $\mathbf b$ is best measured in the first octant,
where by symmetry every point can be moved: $\mathbf q = |\mathbf p| -
\mathbf b$ gives, per axis, how far the point lies beyond the face.  Outside,
the distance is the length of the positive part of $\mathbf q$; inside, all
components are negative and the distance is that to the nearest face, the
largest component.  Exact \cite{quilez-sdf}:
\[ f(\mathbf p) = \lVert\max(\mathbf q, \mathbf 0)\rVert
   + \min\bigl(\max(q_x, q_y, q_z), 0\bigr). \]

@o qde/nodes/box.json
@{{
  "id": "box",
  "name": "Box",
  "category": "primitive",
  "description": "A box around the origin; half_size is half its width, height, depth.",
  "inputs": [
    {"name": "half_size", "type": "vec3", "default": [0.5, 0.5, 0.5], "min": 0.0}
  ],
  "output": "sdf",
  "distance": "exact",
  "bounds": ["-half_size", "half_size"],
  "glsl": [
    "vec3 q = abs(p) - half_size;",
    "return vec2(length(max(q, 0.0)) + min(max(q.x, max(q.y, q.z)), 0.0), 0.0);"
  ],
  "numpy": [
    "q = abs(p) - half_size",
    "return vec2(length(max(q, 0.0)) + min(max(q.x, max(q.y, q.z)), 0.0), 0.0)"
  ]
}
@}

\subsection{Rounded box}

Rounding a solid by $r$ is subtracting $r$ from its distance: the surface
moves outwards by $r$ and its edges become round.  To keep the outer size
$\mathbf b$, the box inside is shrunk by $r$ first.  That is only exact while
$r$ does not exceed the smallest half-extent (a larger $r$ would shrink the
inner box below nothing), so the node caps the radius there, and the distance
is exact for every value a user can set:
\[ r = \min(r_{\text{input}}, b_x, b_y, b_z), \qquad
   \mathbf q = |\mathbf p| - \mathbf b + r, \qquad
   f(\mathbf p) = \lVert\max(\mathbf q, \mathbf 0)\rVert
   + \min\bigl(\max(q_x, q_y, q_z), 0\bigr) - r. \]

@o qde/nodes/rounded_box.json
@{{
  "id": "rounded_box",
  "name": "Rounded box",
  "category": "primitive",
  "description": "A box with edges and corners rounded by at most its smallest half-size.",
  "inputs": [
    {"name": "half_size", "type": "vec3", "default": [0.5, 0.5, 0.5], "min": 0.0},
    {"name": "radius", "type": "float", "default": 0.1, "min": 0.0}
  ],
  "output": "sdf",
  "distance": "exact",
  "bounds": ["-half_size", "half_size"],
  "glsl": [
    "float r = min(radius, min(half_size.x, min(half_size.y, half_size.z)));",
    "vec3 q = abs(p) - half_size + r;",
    "float d = length(max(q, 0.0)) + min(max(q.x, max(q.y, q.z)), 0.0);",
    "return vec2(d - r, 0.0);"
  ],
  "numpy": [
    "r = min(radius, min(half_size.x, min(half_size.y, half_size.z)))",
    "q = abs(p) - half_size + r",
    "d = length(max(q, 0.0)) + min(max(q.x, max(q.y, q.z)), 0.0)",
    "return vec2(d - r, 0.0)"
  ]
}
@}

\subsection{Torus}

A torus in the $xz$ plane is a circle of radius $R$ swept with a disc of
radius $r$.  Measured in the half-plane through the point and the $y$ axis,
the torus is a disc around $(R, 0)$, so its distance is that of a circle,
exact:
\[ \mathbf q = \bigl(\lVert\mathbf p_{xz}\rVert - R,\; p_y\bigr), \qquad
   f(\mathbf p) = \lVert\mathbf q\rVert - r. \]

@o qde/nodes/torus.json
@{{
  "id": "torus",
  "name": "Torus",
  "category": "primitive",
  "description": "A ring in the xz plane; major_radius reaches the tube's centre.",
  "inputs": [
    {"name": "major_radius", "type": "float", "default": 1.0, "min": 0.0},
    {"name": "minor_radius", "type": "float", "default": 0.25, "min": 0.0}
  ],
  "output": "sdf",
  "distance": "exact",
  "bounds": [
    "-vec3(major_radius + minor_radius, minor_radius, major_radius + minor_radius)",
    "vec3(major_radius + minor_radius, minor_radius, major_radius + minor_radius)"
  ],
  "glsl": [
    "vec2 q = vec2(length(p.xz) - major_radius, p.y);",
    "return vec2(length(q) - minor_radius, 0.0);"
  ],
  "numpy": [
    "q = vec2(length(p.xz) - major_radius, p.y)",
    "return vec2(length(q) - minor_radius, 0.0)"
  ]
}
@}

\subsection{Cylinder}

A capped cylinder along $y$ is, in the same half-plane, a rectangle of
half-extents $(r, h)$, and its distance is that of a two-dimensional box,
exact:
\[ \mathbf d = \bigl|(\lVert\mathbf p_{xz}\rVert,\, p_y)\bigr| - (r, h), \qquad
   f(\mathbf p) = \min\bigl(\max(d_x, d_y), 0\bigr) + \lVert\max(\mathbf d, \mathbf 0)\rVert. \]

@o qde/nodes/cylinder.json
@{{
  "id": "cylinder",
  "name": "Cylinder",
  "category": "primitive",
  "description": "A capped cylinder along the y axis.",
  "inputs": [
    {"name": "radius", "type": "float", "default": 0.5, "min": 0.0},
    {"name": "half_height", "type": "float", "default": 1.0, "min": 0.0}
  ],
  "output": "sdf",
  "distance": "exact",
  "bounds": [
    "-vec3(radius, half_height, radius)",
    "vec3(radius, half_height, radius)"
  ],
  "glsl": [
    "vec2 d = abs(vec2(length(p.xz), p.y)) - vec2(radius, half_height);",
    "return vec2(min(max(d.x, d.y), 0.0) + length(max(d, 0.0)), 0.0);"
  ],
  "numpy": [
    "d = abs(vec2(length(p.xz), p.y)) - vec2(radius, half_height)",
    "return vec2(min(max(d.x, d.y), 0.0) + length(max(d, 0.0)), 0.0)"
  ]
}
@}

\subsection{Capsule}

A capsule is the set of points within $r$ of a segment, here the segment
from $(0,-h,0)$ to $(0,h,0)$.  The nearest point of the segment has the
point's height, clamped to the segment; exact:
\[ f(\mathbf p) = \bigl\lVert \mathbf p - (0, \operatorname{clamp}(p_y, -h, h), 0)\bigr\rVert - r. \]

@o qde/nodes/capsule.json
@{{
  "id": "capsule",
  "name": "Capsule",
  "category": "primitive",
  "description": "A cylinder with round ends along y, its axis 2 half_height long.",
  "inputs": [
    {"name": "half_height", "type": "float", "default": 0.5, "min": 0.0},
    {"name": "radius", "type": "float", "default": 0.25, "min": 0.0}
  ],
  "output": "sdf",
  "distance": "exact",
  "bounds": [
    "-vec3(radius, half_height + radius, radius)",
    "vec3(radius, half_height + radius, radius)"
  ],
  "glsl": [
    "vec3 q = vec3(p.x, p.y - clamp(p.y, -half_height, half_height), p.z);",
    "return vec2(length(q) - radius, 0.0);"
  ],
  "numpy": [
    "q = vec3(p.x, p.y - clamp(p.y, -half_height, half_height), p.z)",
    "return vec2(length(q) - radius, 0.0)"
  ]
}
@}

\subsection{Cone}

The cone stands on a disc of radius $r$ at $y = -H/2$, with its apex at
$y = H/2$.  In the half-plane through the axis, with $\mathbf q =
(\lVert\mathbf p_{xz}\rVert, p_y)$ and $h = H/2$, it is a triangle, and its
distance is the smaller of the distances to the base segment and to the
slanted side, following Quilez's capped cone \cite{quilez-sdf} with a top
radius of zero:
\[ \mathbf c_a = \bigl(q_x - \min(q_x, r_{q}),\; |q_y| - h\bigr), \qquad
   \mathbf c_b = \mathbf q - \mathbf k_1 + \mathbf k_2
   \operatorname{clamp}\Bigl(\frac{(\mathbf k_1 - \mathbf q)\cdot\mathbf k_2}{\mathbf k_2\cdot\mathbf k_2}, 0, 1\Bigr), \]
with $\mathbf k_1 = (0, h)$, $\mathbf k_2 = (-r, 2h)$ and $r_q = r$ below
the middle ($q_y<0$), $0$ above.  $\mathbf c_a$ is the offset to the nearest
point of the base and the axis line, $\mathbf c_b$ that to the nearest point
of the slanted side.  The point is inside when it lies both below the side
and within the height, so that
\[ f(\mathbf p) = s\,\sqrt{\min(\mathbf c_a\cdot\mathbf c_a,\; \mathbf c_b\cdot\mathbf c_b)},
   \qquad s = \begin{cases}-1 & c_{b,x} < 0 \text{ and } c_{a,y} < 0\\ 1 & \text{otherwise.}\end{cases} \]
Exact.

@o qde/nodes/cone.json
@{{
  "id": "cone",
  "name": "Cone",
  "category": "primitive",
  "description": "A cone along y: its base at y = -height/2, its apex at height/2.",
  "inputs": [
    {"name": "radius", "type": "float", "default": 0.5, "min": 0.001},
    {"name": "height", "type": "float", "default": 1.0, "min": 0.001}
  ],
  "output": "sdf",
  "distance": "exact",
  "bounds": [
    "vec3(-radius, -0.5 * height, -radius)",
    "vec3(radius, 0.5 * height, radius)"
  ],
  "glsl": [
    "float h = 0.5 * height;",
    "vec2 q = vec2(length(p.xz), p.y);",
    "vec2 k1 = vec2(0.0, h);",
    "vec2 k2 = vec2(-radius, 2.0 * h);",
    "vec2 ca = vec2(q.x - min(q.x, q.y < 0.0 ? radius : 0.0), abs(q.y) - h);",
    "vec2 cb = q - k1 + k2 * clamp(dot(k1 - q, k2) / dot(k2, k2), 0.0, 1.0);",
    "float s = (cb.x < 0.0 && ca.y < 0.0) ? -1.0 : 1.0;",
    "return vec2(s * sqrt(min(dot(ca, ca), dot(cb, cb))), 0.0);"
  ],
  "numpy": [
    "h = 0.5 * height",
    "q = vec2(length(p.xz), p.y)",
    "k1 = vec2(0.0, h)",
    "k2 = vec2(-radius, 2.0 * h)",
    "ca = vec2(q.x - min(q.x, radius if q.y < 0.0 else 0.0), abs(q.y) - h)",
    "cb = q - k1 + k2 * clamp(dot(k1 - q, k2) / dot(k2, k2), 0.0, 1.0)",
    "s = -1.0 if cb.x < 0.0 and ca.y < 0.0 else 1.0",
    "return vec2(s * sqrt(min(dot(ca, ca), dot(cb, cb))), 0.0)"
  ]
}
@}

\subsection{Plane}

A plane with unit normal $\hat{\mathbf n}$ at distance $h$ from the origin
divides space into the solid side below it and the empty side above.  The
signed distance is the height of the point above the plane, exact:
\[ f(\mathbf p) = \mathbf p\cdot\hat{\mathbf n} - h, \qquad
   \hat{\mathbf n} = \mathbf n / \lVert\mathbf n\rVert. \]
The normal is normalised in the formula, so the user may type any non-zero
vector.

@o qde/nodes/plane.json
@{{
  "id": "plane",
  "name": "Plane",
  "category": "primitive",
  "description": "The half-space below a plane with the given normal and offset.",
  "inputs": [
    {"name": "normal", "type": "vec3", "default": [0.0, 1.0, 0.0], "direction": true},
    {"name": "offset", "type": "float", "default": 0.0}
  ],
  "output": "sdf",
  "distance": "exact",
  "glsl": ["return vec2(dot(p, normalize(normal)) - offset, 0.0);"],
  "numpy": ["return vec2(dot(p, normalize(normal)) - offset, 0.0)"]
}
@}

\section{Operations}

The three Boolean operations of constructive solid geometry combine two
solids $A$ and $B$ with distances $a$ and $b$:
\[ A\cup B: \min(a, b), \qquad A\cap B: \max(a, b), \qquad A\setminus B: \max(a, -b). \]
The minimum and maximum of 1-Lipschitz functions are 1-Lipschitz, so all
three are bounds.  They are not exact: the union is exact outside but
underestimates the distance inside where the solids overlap, the
intersection is exact inside but not outside near its edges, and the
difference inherits both faults \cite{quilez-sdf}.  The material is the one
of the surface that the result follows: the nearer one for a union, the
farther for an intersection, and for a difference always that of $A$, so
that a cut shows the material it cuts into.

@o qde/nodes/union.json
@{{
  "id": "union",
  "name": "Union",
  "category": "operation",
  "description": "Everything that is in a or in b.",
  "inputs": [
    {"name": "a", "type": "sdf"},
    {"name": "b", "type": "sdf"}
  ],
  "output": "sdf",
  "distance": "bound",
  "bounds": ["min(a_low, b_low)", "max(a_high, b_high)"],
  "skip": "0.0",
  "glsl": [
    "vec2 first = a(p);",
    "vec2 second = b(p);",
    "return first.x < second.x ? first : second;"
  ],
  "numpy": [
    "first = a(p)",
    "second = b(p)",
    "return first if first.x < second.x else second"
  ]
}
@}

@o qde/nodes/intersection.json
@{{
  "id": "intersection",
  "name": "Intersection",
  "category": "operation",
  "description": "Everything that is both in a and in b.",
  "inputs": [
    {"name": "a", "type": "sdf"},
    {"name": "b", "type": "sdf"}
  ],
  "output": "sdf",
  "distance": "bound",
  "bounds": ["max(a_low, b_low)", "min(a_high, b_high)"],
  "glsl": [
    "vec2 first = a(p);",
    "vec2 second = b(p);",
    "return first.x > second.x ? first : second;"
  ],
  "numpy": [
    "first = a(p)",
    "second = b(p)",
    "return first if first.x > second.x else second"
  ]
}
@}

@o qde/nodes/difference.json
@{{
  "id": "difference",
  "name": "Difference",
  "category": "operation",
  "description": "Everything in a but not in b; the cut keeps the material of a.",
  "inputs": [
    {"name": "a", "type": "sdf"},
    {"name": "b", "type": "sdf"}
  ],
  "output": "sdf",
  "distance": "bound",
  "bounds": ["a_low", "a_high"],
  "glsl": [
    "vec2 first = a(p);",
    "vec2 second = b(p);",
    "return vec2(max(first.x, -second.x), first.y);"
  ],
  "numpy": [
    "first = a(p)",
    "second = b(p)",
    "return vec2(max(first.x, -second.x), first.y)"
  ]
}
@}

\subsection{Smooth operations}

The minimum has a crease where $a = b$; a smooth union fills the crease with a
fillet of size $k$.  QDE uses Quilez's quadratic smooth minimum
\cite{quilez-smin}:
\[ h = \frac{\max\bigl(k - |a - b|, 0\bigr)}{k}, \qquad
   \operatorname{smin}_k(a, b) = \min(a, b) - \frac{k}{4}\,h^2. \]
Away from the crease, where $|a - b| \ge k$, $h = 0$ and the result is the
minimum.  Within it, say for $a < b$, the partial derivatives are
$\partial_a = 1 - h/2$ and $\partial_b = h/2$: both lie in $[0, 1]$ and they
sum to 1.  The gradient of $\operatorname{smin}_k(a(\mathbf p), b(\mathbf
p))$ is therefore a convex combination of the gradients of $a$ and $b$, and
its length is at most 1: the smooth union is a bound.  Since it lies below
the minimum, it is not exact.  The smooth intersection and difference follow
from it by the identities $\max(a, b) = -\min(-a, -b)$ and $A\setminus B = A
\cap \overline B$:
\[ \operatorname{smax}_k(a, b) = -\operatorname{smin}_k(-a, -b), \qquad
   A\setminus_k B: -\operatorname{smin}_k(-a, b). \]
All three are bounds.  The smooth minimum is a helper function, written once
in each form and emitted once per shader however many smooth nodes use it.

@o qde/nodes/smooth_union.json
@{{
  "id": "smooth_union",
  "name": "Smooth union",
  "category": "operation",
  "description": "The union of a and b, the crease between them filled (size k).",
  "inputs": [
    {"name": "a", "type": "sdf"},
    {"name": "b", "type": "sdf"},
    {"name": "k", "type": "float", "default": 0.25, "min": 0.001}
  ],
  "output": "sdf",
  "distance": "bound",
  "bounds": ["min(a_low, b_low) - 0.25 * k", "max(a_high, b_high) + 0.25 * k"],
  "skip": "k",
  "glsl_helpers": [
    {"name": "smin", "glsl": [
      "float smin(float x, float y, float k) {",
      "    float h = max(k - abs(x - y), 0.0) / k;",
      "    return min(x, y) - h * h * k * 0.25;",
      "}"
    ]}
  ],
  "glsl": [
    "vec2 first = a(p);",
    "vec2 second = b(p);",
    "float surface = first.x < second.x ? first.y : second.y;",
    "return vec2(smin(first.x, second.x, k), surface);"
  ],
  "numpy": [
    "def smin(x, y, k):",
    "    h = max(k - abs(x - y), 0.0) / k",
    "    return min(x, y) - h * h * k * 0.25",
    "first = a(p)",
    "second = b(p)",
    "surface = first.y if first.x < second.x else second.y",
    "return vec2(smin(first.x, second.x, k), surface)"
  ]
}
@}

@o qde/nodes/smooth_intersection.json
@{{
  "id": "smooth_intersection",
  "name": "Smooth intersection",
  "category": "operation",
  "description": "The intersection of a and b, its edge rounded by a fillet of size k.",
  "inputs": [
    {"name": "a", "type": "sdf"},
    {"name": "b", "type": "sdf"},
    {"name": "k", "type": "float", "default": 0.25, "min": 0.001}
  ],
  "output": "sdf",
  "distance": "bound",
  "bounds": ["max(a_low, b_low)", "min(a_high, b_high)"],
  "glsl_helpers": [
    {"name": "smin", "glsl": [
      "float smin(float x, float y, float k) {",
      "    float h = max(k - abs(x - y), 0.0) / k;",
      "    return min(x, y) - h * h * k * 0.25;",
      "}"
    ]}
  ],
  "glsl": [
    "vec2 first = a(p);",
    "vec2 second = b(p);",
    "float surface = first.x > second.x ? first.y : second.y;",
    "return vec2(-smin(-first.x, -second.x, k), surface);"
  ],
  "numpy": [
    "def smin(x, y, k):",
    "    h = max(k - abs(x - y), 0.0) / k",
    "    return min(x, y) - h * h * k * 0.25",
    "first = a(p)",
    "second = b(p)",
    "surface = first.y if first.x > second.x else second.y",
    "return vec2(-smin(-first.x, -second.x, k), surface)"
  ]
}
@}

@o qde/nodes/smooth_difference.json
@{{
  "id": "smooth_difference",
  "name": "Smooth difference",
  "category": "operation",
  "description": "a with b cut away, the edge of the cut rounded (size k).",
  "inputs": [
    {"name": "a", "type": "sdf"},
    {"name": "b", "type": "sdf"},
    {"name": "k", "type": "float", "default": 0.25, "min": 0.001}
  ],
  "output": "sdf",
  "distance": "bound",
  "bounds": ["a_low", "a_high"],
  "glsl_helpers": [
    {"name": "smin", "glsl": [
      "float smin(float x, float y, float k) {",
      "    float h = max(k - abs(x - y), 0.0) / k;",
      "    return min(x, y) - h * h * k * 0.25;",
      "}"
    ]}
  ],
  "glsl": [
    "vec2 first = a(p);",
    "vec2 second = b(p);",
    "return vec2(-smin(-first.x, second.x, k), first.y);"
  ],
  "numpy": [
    "def smin(x, y, k):",
    "    h = max(k - abs(x - y), 0.0) / k",
    "    return min(x, y) - h * h * k * 0.25",
    "first = a(p)",
    "second = b(p)",
    "return vec2(-smin(-first.x, second.x, k), first.y)"
  ]
}
@}

\section{Transforms}

A transform does not move the solid; it moves the point at which the solid
is asked.  To see a shape moved by $\mathbf t$, evaluate it at $\mathbf p -
\mathbf t$; to see it turned by a rotation $R$, evaluate it at $R^{-1}\mathbf
p$.  Both maps are isometries, they preserve distances, so both transforms
keep an exact distance exact.

@o qde/nodes/translate.json
@{{
  "id": "translate",
  "name": "Translate",
  "category": "transform",
  "description": "The shape moved by offset.",
  "inputs": [
    {"name": "shape", "type": "sdf"},
    {"name": "offset", "type": "vec3", "default": [0.0, 0.0, 0.0]}
  ],
  "output": "sdf",
  "distance": "exact",
  "bounds": ["shape_low + offset", "shape_high + offset"],
  "glsl": ["return shape(p - offset);"],
  "numpy": ["return shape(p - offset)"]
}
@}

A rotation by the angle $\theta$ about the unit axis $\hat{\mathbf k}$ is
given by Rodrigues' formula \cite{rodrigues-rotation}; its inverse is the
rotation by $-\theta$:
\[ R^{-1}\mathbf p = \mathbf p\cos\theta - (\hat{\mathbf k}\times\mathbf p)\sin\theta
   + \hat{\mathbf k}\,(\hat{\mathbf k}\cdot\mathbf p)(1 - \cos\theta). \]
The angle is given in degrees, which is what people type.

@o qde/nodes/rotate.json
@{{
  "id": "rotate",
  "name": "Rotate",
  "category": "transform",
  "description": "The shape turned about an axis through the origin, in degrees.",
  "inputs": [
    {"name": "shape", "type": "sdf"},
    {"name": "axis", "type": "vec3", "default": [0.0, 1.0, 0.0], "direction": true},
    {"name": "angle", "type": "float", "default": 0.0}
  ],
  "output": "sdf",
  "distance": "exact",
  "bounds": [
    "-vec3(length(max(abs(shape_low), abs(shape_high))))",
    "vec3(length(max(abs(shape_low), abs(shape_high))))"
  ],
  "glsl": [
    "vec3 k = normalize(axis);",
    "float c = cos(radians(angle));",
    "float s = sin(radians(angle));",
    "return shape(p * c - cross(k, p) * s + k * dot(k, p) * (1.0 - c));"
  ],
  "numpy": [
    "k = normalize(axis)",
    "c = cos(radians(angle))",
    "s = sin(radians(angle))",
    "return shape(p * c - cross(k, p) * s + k * dot(k, p) * (1.0 - c))"
  ]
}
@}

Scaling is not an isometry.  A shape scaled by $s$ is evaluated at $\mathbf
p/s$, where distances are $s$ times too short, so the result is multiplied
by $s$; for a uniform scale this is exact:
\[ f_s(\mathbf p) = s\,f(\mathbf p/s). \]

@o qde/nodes/scale.json
@{{
  "id": "scale",
  "name": "Scale",
  "category": "transform",
  "description": "The shape made larger (factor above 1) or smaller, about the origin.",
  "inputs": [
    {"name": "shape", "type": "sdf"},
    {"name": "factor", "type": "float", "default": 1.0, "min": 0.001}
  ],
  "output": "sdf",
  "distance": "exact",
  "bounds": ["shape_low * factor", "shape_high * factor"],
  "glsl": [
    "vec2 h = shape(p / factor);",
    "return vec2(h.x * factor, h.y);"
  ],
  "numpy": [
    "h = shape(p / factor)",
    "return vec2(h.x * factor, h.y)"
  ]
}
@}

A scale by different factors $\mathbf s = (s_x, s_y, s_z)$ along the axes
has no single factor to correct the distance with: space is stretched more in
one direction than in another.  The gradient of $f(\mathbf p / \mathbf s)$
is $\nabla f$ with its components divided by $s_x$, $s_y$, $s_z$, so its
length lies between $1/\max_i s_i$ and $1/\min_i s_i$.  Multiplying by the
\emph{smallest} factor brings the largest possible length down to 1:
\[ f_{\mathbf s}(\mathbf p) = \min(s_x, s_y, s_z)\; f(\mathbf p / \mathbf s). \]
This is a bound, not exact: along the axes of the larger factors the steps
are shorter than they could be.  The tempting alternative, the largest factor,
lets the length of the gradient rise to $\max_i s_i / \min_i s_i$ and the
tracer step through thin parts of the surface; the Lipschitz test of this
chapter demonstrates it by catching exactly that change.

@o qde/nodes/non_uniform_scale.json
@{{
  "id": "non_uniform_scale",
  "name": "Non-uniform scale",
  "category": "transform",
  "description": "The shape stretched by a different factor along each axis.",
  "inputs": [
    {"name": "shape", "type": "sdf"},
    {"name": "factors", "type": "vec3", "default": [1.0, 1.0, 1.0], "min": 0.001}
  ],
  "output": "sdf",
  "distance": "bound",
  "bounds": ["shape_low * factors", "shape_high * factors"],
  "glsl": [
    "vec2 h = shape(p / factors);",
    "return vec2(h.x * min(factors.x, min(factors.y, factors.z)), h.y);"
  ],
  "numpy": [
    "h = shape(p / factors)",
    "return vec2(h.x * min(factors.x, min(factors.y, factors.z)), h.y)"
  ]
}
@}

\subsection{The twisted box and its Lipschitz factor}
\label{sec:twisted-box}

Some deformations are not 1-Lipschitz at all.  A twist turns each horizontal
slice of a solid by an angle proportional to its height; a twisted box is a
box evaluated at the point turned by $\theta = \kappa\,p_y$ about the $y$
axis:
\[ T(\mathbf p) = \bigl(p_x\cos\theta - p_z\sin\theta,\; p_y,\;
   p_x\sin\theta + p_z\cos\theta\bigr), \qquad g(\mathbf p) = \beta\bigl(T(\mathbf p)\bigr), \]
where $\beta$ is the exact distance of the box.  A small step in $y$ both
raises the point and turns it, so $g$ changes faster than the point moves
and the tracer, trusting $g$, would overshoot.  Hart \cite{hart-sphere-tracing}
shows the remedy: if $g$ is $L$-Lipschitz, $g/L$ is 1-Lipschitz and can be
traced safely.  The definition gives $L$ in its field \texttt{lipschitz}, and
the compiler evaluates it from the parameters and hands it to both forms,
which divide by it.

For the twisted box with half-extents $\mathbf b$, $L$ can be found
exactly.  By the chain rule $\nabla g = J_T^{\mathsf T}\,\mathbf u$ with
$\mathbf u = \nabla\beta(\mathbf q)$, $\mathbf q = T(\mathbf p)$, a unit
vector.  The Jacobian $J_T$ rotates the horizontal components and adds, for
a step in $y$, the term $\kappa\,J\mathbf q_{xz}$ (where $J$ turns a plane
vector by $90^\circ$), so
\[ \lVert\nabla g\rVert^2 = \lVert\mathbf u_{xz}\rVert^2
   + \bigl(\kappa\,(J\mathbf q_{xz})\cdot\mathbf u_{xz} + u_y\bigr)^2. \]
Outside the box, $\mathbf q = \mathbf c + d\,\mathbf u$ with $\mathbf c$ the
nearest point of the box, and since $J\mathbf u_{xz} \perp \mathbf u_{xz}$
the middle term is $\kappa\,(J\mathbf c_{xz})\cdot\mathbf u_{xz}$, at most
$|\kappa|\,\rho\,\lVert\mathbf u_{xz}\rVert$ with $\rho =
\lVert(b_x, b_z)\rVert$, the largest distance of a point of the box from the
axis; inside, $\mathbf u$ is a face normal and the same bound holds.  With
$\lVert\mathbf u_{xz}\rVert = \cos\varphi$, $u_y = \sin\varphi$ and $a =
|\kappa|\rho$, the largest value of $\cos^2\varphi + (a\cos\varphi +
\sin\varphi)^2$ is the square of the largest singular value of
$\bigl(\begin{smallmatrix}1 & 0\\ a & 1\end{smallmatrix}\bigr)$, which gives
\[ L = \frac{a + \sqrt{a^2 + 4}}{2}, \qquad a = |\kappa|\,\sqrt{b_x^2 + b_z^2}. \]
This holds everywhere, not only near the box, so $g/L$ is a bound.  For a
box of half-width $0.5$ and a twist of one radian per unit, $L \approx 1.41$:
the tracer takes steps about 29\,\% shorter.  The Lipschitz test checks the
bound on this node like any other, and a twisted box without the division
fails it.

@o qde/nodes/twisted_box.json
@{{
  "id": "twisted_box",
  "name": "Twisted box",
  "category": "transform",
  "description": "A box twisted about the y axis by twist radians per unit of height.",
  "inputs": [
    {"name": "half_size", "type": "vec3", "default": [0.5, 1.0, 0.5], "min": 0.0},
    {"name": "twist", "type": "float", "default": 1.0}
  ],
  "output": "sdf",
  "distance": "bound",
  "bounds": [
    "-vec3(length(half_size.xz), half_size.y, length(half_size.xz))",
    "vec3(length(half_size.xz), half_size.y, length(half_size.xz))"
  ],
  "lipschitz": [
    "0.5 * (abs(twist) * length(half_size.xz)",
    "       + sqrt((twist * length(half_size.xz)) ** 2 + 4.0))"
  ],
  "glsl": [
    "float c = cos(twist * p.y);",
    "float s = sin(twist * p.y);",
    "vec3 q = vec3(c * p.x - s * p.z, p.y, s * p.x + c * p.z);",
    "vec3 e = abs(q) - half_size;",
    "float d = length(max(e, 0.0)) + min(max(e.x, max(e.y, e.z)), 0.0);",
    "return vec2(d / lipschitz, 0.0);"
  ],
  "numpy": [
    "c = cos(twist * p.y)",
    "s = sin(twist * p.y)",
    "q = vec3(c * p.x - s * p.z, p.y, s * p.x + c * p.z)",
    "e = abs(q) - half_size",
    "d = length(max(e, 0.0)) + min(max(e.x, max(e.y, e.z)), 0.0)",
    "return vec2(d / lipschitz, 0.0)"
  ]
}
@}

\section{Replication}
\label{sec:repetition}

Replication makes many copies of a shape for the price of one, by folding
space: every point is mapped into one cell, and the shape is evaluated there
\cite{quilez-repetition}.  The mirror's fold, $|\mathbf p|$, never moves two
points further apart, so a mirrored bound is a bound.  The folds of the
repetitions do not share that property: the copy in a point's own cell need
not be the nearest one, and a node that evaluates only the own copy then
returns more than the distance to the nearest.  How many copies a
repetition must look at depends on how far its shape reaches, and that is
what the shape's box tells (section~\ref{sec:bounds}).  Each repetition
therefore evaluates the copies in a neighbourhood of the point's cell that
is as wide as the box requires, and adds one more term, a lower bound on
the distance to every copy it did not evaluate.  The result is a bound for
every shape, whatever its box, and, for a shape that stays inside its cell,
the exact distance wherever that is below half a cell: near every surface.  Its cost is eight evaluations of the
shape for a shape that stays inside its cell, and two for a polar
repetition.  For the usual case, a shape whose box is narrower than its
cell, the grids have a cheaper form of one evaluation
(Section~\ref{sec:one-cell}).

\subsection{The neighbourhood of a cell}

Let the shape lie in a box that reaches $e_i$ from the cell's centre along
axis $i$ (for the box $[\mathbf a, \mathbf b]$, $e_i = \max(b_i, -a_i, 0)$),
and let a point $\mathbf p$ lie in the cell with index $\mathbf c$, at
$\mathbf q = \mathbf p - \mathbf s\odot\mathbf c$ from its centre, $|q_i| \le
s_i/2$, on the side $\sigma_i = \operatorname{sign} q_i$ of it.  For a shape
that stays within its cell, $e_i \le s_i/2$, the nearest copy is in the
point's cell or in the neighbour on the side $\sigma_i$, along each axis:
moving a copy from the far side to the near side shortens every component
of the offset from the point to any point of the copy.  That leaves $2^3 = 8$
cells \cite{quilez-repetition}, and their minimum is the exact distance to
the union of all copies.  A shape that reaches further needs a wider
window: $r_i$ more cells on either side, the cells $d_i$ from $-r_i$ to
$r_i + 1$ on the side $\sigma_i = +1$ (mirrored on the other side), $2r_i + 2$
along each axis.  Every copy left out then has, on some axis $i$, $d_i \ge
r_i + 2$ or $d_i \le -r_i - 1$, and lies at least
\[ \delta_i = \min\bigl(s_i(r_i + 2) - q_i,\; s_i(r_i + 1) + q_i\bigr) - e_i \]
away along that axis (for $\sigma_i = +1$); along each other axis $j$ it
lies at least $g_j = \max(|q_j| - e_j, 0)$ away, since no copy is nearer
along $j$ than the point's own column.  So it lies at least
\[ F = \min_i \sqrt{\delta_i^2 + \textstyle\sum_{j\ne i} g_j^2} \]
from the point, and the result
$\min\bigl(\min_{\mathbf d} f(\mathbf q - \mathbf s\odot\mathbf d),\, F\bigr)$
is a bound on the distance to the union of all copies whenever every
$\delta_i$ is positive, which holds for every $|q_i| \le s_i/2$ exactly when
$r_i + 1 > e_i/s_i$.  The window's half-width is thus
\[ r_i = \lfloor e_i/s_i \rfloor, \]
which is $0$, the eight cells, for a shape that stays within its cell; then
$\delta_i \ge s_i - e_i \ge s_i/2$, so $F \ge \min_i s_i/2$, and the result is the
exact distance wherever that is below $F$, near every surface in particular.
The terms of $F$ are the same on both sides of a cell's wall and each
depends on one coordinate with slope at most one, so the result is
continuous and 1-Lipschitz; the $g_j$ keep $F$ growing with the distance
from the grid, so that a ray passing far from the copies is not slowed
down.  The half-width is a derived value: the CPU computes it once per
frame from the spacing and the box of the shape.  Beyond four cells on
either side, $10^3$ evaluations per point, a repetition stops widening its
window, leaves the copies further away out (it drops every $\delta_i$ that
is not positive, so that it never reports a surface where there is none)
and says so in a warning.

\input{figures/cells.tex}
\begin{figure}[t]
\centering
\includegraphics[width=0.8\textwidth]{figures/cells.pdf}
\caption{A limited repetition of a box off its cell's centre, in the plane
$z = 0$, with the walls of its cells dashed.  From the point, the copy in
its own cell lies $\cellsOwn$ away (red): a step of that length would end
inside the copy next door.  The repetition's value there is $\cellsTrue$
(blue), the distance to that nearer copy.  Drawn by \texttt{make pdf}
(\texttt{qde.bench.cells\_figure}) from the node's own map.}
\label{fig:cells}
\end{figure}

Figure~\ref{fig:cells} shows why the own cell is not enough.  The figure
is drawn from the compiled maps of the repetition and of its one copy (a
limit of zero), and it writes the two distances it shows for the caption.

@o qde/bench/cells_figure.py
@{# Tangled from chapters/node-library.w: edit the chapter, not this file.
"""python -m qde.bench.cells_figure [PATH]: a repetition of a box off its cell's centre
and the two distances from one point, as chapter 'The node library' shows them."""

import sys
from pathlib import Path

import numpy as np

import qde
from qde.bench.plots import plt, save_figure
from qde.compiler import compile_scene
from qde.model import NodeLibrary, SceneGraph
from qde.storage.files import write_file

SPACING, LIMIT = (2.0, 2.0, 2.0), (2.0, 1.0, 0.0)
HALF_SIZE, OFFSET, POINT = (0.4, 0.3, 0.3), (0.45, 0.3, 0.0), (-0.8, 0.15, 0.0)


def repeated(limit):
    library = NodeLibrary.load()
    scene = SceneGraph().root
    graph = scene.graph
    box = graph.add_node(library["box"], {"half_size": HALF_SIZE}).id
    moved = graph.add_node(library["translate"], {"offset": OFFSET}).id
    copies = graph.add_node(library["limited_repetition"],
                            {"spacing": SPACING, "limit": limit}).id
    graph.connect(box, moved, "shape")
    graph.connect(moved, copies, "shape")
    graph.connect(copies, graph.add_node(library["output"]).id, "shape")
    return compile_scene(scene)


@<Draw the cells, the copies and the two distances@>


def main(arguments=None):
    arguments = sys.argv[1:] if arguments is None else arguments
    path = Path(arguments[0] if arguments else Path(qde.__file__).parent.parent
                / "figures" / "cells.pdf")
    path.parent.mkdir(parents=True, exist_ok=True)
    own, true = draw_cells(path)
    write_file(path.with_suffix(".tex"), f"\\newcommand{{\\cellsOwn}}{{{own:.2f}}}\n"
                                         f"\\newcommand{{\\cellsTrue}}{{{true:.2f}}}\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
@}

@d Draw the cells, the copies and the two distances
@{def draw_cells(path):
    """Draw the figure into path; the distances to the own copy and to the nearest."""
    grid, alone = repeated(LIMIT), repeated((0.0, 0.0, 0.0))
    point = np.array([POINT])
    own, true = alone.evaluate(point)[0, 0], grid.evaluate(point)[0, 0]
    figure, axes = plt.subplots(figsize=(5.0, 2.6))
    x, y = np.meshgrid(np.linspace(-5.0, 5.0, 500), np.linspace(-2.4, 2.4, 240))
    plane = np.stack([x.ravel(), y.ravel(), np.zeros(x.size)], axis=1)
    inside = grid.evaluate(plane)[:, 0].reshape(x.shape) < 0.0
    axes.contourf(x, y, inside, levels=[0.5, 1.5], colors=["0.7"])
    for wall in (-5.0, -3.0, -1.0, 1.0, 3.0, 5.0):
        axes.axvline(wall, color="0.6", lw=0.5, ls="--")
        axes.axhline(wall, color="0.6", lw=0.5, ls="--")
    for radius, colour, style in ((own, "tab:red", "--"), (true, "tab:blue", "-")):
        axes.add_patch(plt.Circle(POINT[:2], radius, fill=False, color=colour,
                                  ls=style, lw=0.8))
    axes.plot(*POINT[:2], ".", color="k", ms=4)
    axes.set_aspect("equal")
    axes.set(xlim=(-5.0, 5.0), ylim=(-2.4, 2.4), xticks=[], yticks=[])
    save_figure(figure, path)
    return own, true@}

\subsection{One cell}
\label{sec:one-cell}

Eight evaluations are what the window needs when nothing but the extent
$e_i$ is known.  A human author of a repetition evaluates one: the nearest
cell.  That is correct, and can be made a bound, when the shape's box
$[\mathbf a, \mathbf b]$ is narrower than its cell on every repeated axis,
with its half-width $h_i = (b_i - a_i)/2 < s_i/2$.  The trick is to centre
the cells on the copies' boxes rather than on the copies' places: with
$\mathbf m = (\mathbf a + \mathbf b)/2$ the point's cell is
$\mathbf c = \operatorname{round}((\mathbf p - \mathbf m)/\mathbf s)$
(clamped to the limit), $\mathbf u = \mathbf p - \mathbf m - \mathbf
s\odot\mathbf c$ is the point's offset from the centre of the box of its
copy, and that box is $[-\mathbf h, \mathbf h]$ around it.  A copy in
another cell differs from the own one in some index, say by $k_i \ne 0$
along axis $i$; along that axis it lies at least $s_i - h_i - u_i$ away
if it lies on the positive side, and $s_i - h_i + u_i$ on the negative
side.  So it lies at least
\[ \delta_i = \min(s_i - h_i - u_i,\; s_i - h_i + u_i) = s_i - h_i - |u_i| \]
away along $i$, where a limited grid counts only the sides that hold a
neighbour (at its edge and outside it there is one side or none, and an
axis without neighbours drops out).  Along every other axis $j$
it lies at least $g_j = \max(|u_j| - h_j, 0)$ away, since no copy is
nearer along $j$ than the point's own column.  So every other copy lies at
least
\[ G = \min_i \sqrt{\delta_i^2 + \textstyle\sum_{j\ne i} g_j^2} \]
from the point, and the one-cell form is
\[ f_1(\mathbf p) = \min\bigl(\max(f(\mathbf p - \mathbf s\odot\mathbf c),
   \lVert\mathbf g\rVert),\; G\bigr), \]
the maximum with the distance $\lVert\mathbf g\rVert$ to the own box taken
only where $f$ is positive.  It is a bound: $\lVert\mathbf g\rVert$ never
exceeds the distance to the own copy, and $G$ never exceeds the distance
to any other.  Where $f$ is exact and below $G$, $f_1$ is exact; since
$|u_i| \le s_i/2$ inside the grid, $G \ge \min_i (s_i/2 - h_i)$, the gap
between the boxes and their cells' walls, so it is exact near every
surface.  For a box the form is exact everywhere: the copies then make a
grid of equal boxes, whose distance is $\lVert\mathbf g\rVert$ from the own
box or $G$ from the nearest other, which is why the hard case of an
off-centre box (Section~\ref{sec:hard-repetition}) draws the same picture
as its nine boxes placed by hand.

The form is continuous and 1-Lipschitz.  At a wall between two cells,
$|u_i| = s_i/2$ from both sides, and $\delta_i = s_i/2 - h_i = g_i$ on
both, so that the term of $G$ along $i$ equals $\lVert\mathbf g\rVert$,
which the own term never undercuts: both sides give
$\min(\lVert\mathbf g\rVert, \text{the other terms})$, and the other terms
do not change across the wall.  Without the maximum with
$\lVert\mathbf g\rVert$ a shape that is only a bound, smaller than its
distance, would give different values on the two sides.  Inside a cell
$\delta_i$ is a minimum of terms linear in $u_i$, also where a side is
missing, so it has no jump; a form that took only the point's side would
jump in the middle of an edge cell.  Every term depends on $\mathbf p$
with slope at most one.
The choice between the two forms is a derived value, \texttt{single}, one
when every repeated axis fits (and, for the limited grid, every limit is a
whole number, or zero on an axis that does not repeat): the CPU decides it
once per frame, a program with constant parameters holds it as a constant,
and the driver drops the other form.  The numpy form evaluates the same
formulas; since its language has no branches, it runs the window's loops
zero times and the own cell's loop once when \texttt{single} is one, and
the reverse when it is zero.  In the demo the row of seven beads takes the
one-cell form.

\subsection{Infinite repetition}

Cells of size $\mathbf s$ repeat without end; a point's cell is
$\mathbf c = \operatorname{round}(\mathbf p/\mathbf s)$.  A shape without a
box, such as a plane, reaches everywhere; it gets the widest neighbourhood
and the warning.

@o qde/nodes/infinite_repetition.json
@{{
  "id": "infinite_repetition",
  "name": "Infinite repetition",
  "category": "replication",
  "description": "Copies of the shape in every cell of a grid, without end.",
  "inputs": [
    {"name": "shape", "type": "sdf"},
    {"name": "spacing", "type": "vec3", "default": [2.0, 2.0, 2.0], "min": 0.001}
  ],
  "output": "sdf",
  "distance": "bound",
  "derived": [
    {"name": "extent", "type": "vec3",
     "formula": "max(max(shape_high, -shape_low), 0.0)"},
    {"name": "reach", "type": "vec3",
     "formula": "floor(extent / spacing)"},
    {"name": "box_centre", "type": "vec3",
     "formula": "0.5 * (shape_low + shape_high)"},
    {"name": "box_half", "type": "vec3",
     "formula": "0.5 * (shape_high - shape_low)"},
    {"name": "fits", "type": "vec3",
     "formula": "1.0 - step(0.5 * spacing, box_half)"},
    {"name": "single", "type": "float",
     "formula": "min(fits.x, min(fits.y, fits.z))"}
  ],
  "warnings": [
    {"when": "step(4.5, reach)",
     "text": "its shape reaches beyond four cells; copies further away are left out"}
  ],
  @<Repeat a shape without end in GLSL@>,
  @<Repeat a shape without end in numpy@>
}
@}

The GLSL form visits the window of cells around the point's own, then adds
the bound on the copies left out:

@d Repeat a shape without end in GLSL
@{"glsl": [
  "if (single > 0.5) {",
  "    vec3 home = round((p - box_centre) / spacing);",
  "    vec3 shifted = p - box_centre - spacing * home;",
  "    vec3 gap = max(abs(shifted) - box_half, 0.0);",
  "    vec3 apart = spacing - box_half - abs(shifted);",
  "    vec2 own = shape(p - spacing * home);",
  "    apart = apart * apart + dot(gap, gap) - gap * gap;",
  "    float others = sqrt(min(apart.x, min(apart.y, apart.z)));",
  "    float inner = own.x < 0.0 ? own.x : max(own.x, length(gap));",
  "    return vec2(min(inner, others), own.y);",
  "}",
  "vec3 cell = round(p / spacing);",
  "vec3 q = p - spacing * cell;",
  "vec3 side = step(0.0, q);",
  "vec3 r = min(reach, 4.0);",
  "vec3 first = side - r - 1.0;",
  "vec2 best = vec2(1e20, 0.0);",
  "for (float i = 0.0; i <= 2.0 * r.x + 1.0; i += 1.0) {",
  "    for (float j = 0.0; j <= 2.0 * r.y + 1.0; j += 1.0) {",
  "        for (float k = 0.0; k <= 2.0 * r.z + 1.0; k += 1.0) {",
  "            vec2 h = shape(q - spacing * (first + vec3(i, j, k)));",
  "            if (h.x < best.x) best = h;",
  "        }",
  "    }",
  "}",
  "vec3 above = spacing * (r + 1.0 + side) - q;",
  "vec3 far = min(above, spacing * (r + 2.0 - side) + q) - extent;",
  "far = mix(far, vec3(1e18), step(far, vec3(0.0)));",
  "vec3 g = max(abs(q) - extent, 0.0);",
  "vec3 f = far * far + dot(g, g) - g * g;",
  "return vec2(min(best.x, sqrt(min(f.x, min(f.y, f.z)))), best.y);"
]@}

The numpy form does the same, in the same steps:

@d Repeat a shape without end in numpy
@{"numpy": [
  "home = round((p - box_centre) / spacing)",
  "shifted = p - box_centre - spacing * home",
  "gap = max(abs(shifted) - box_half, 0.0)",
  "apart = spacing - box_half - abs(shifted)",
  "own = vec2(1e20, 0.0)",
  "for once in range(single):",
  "    own = shape(p - spacing * home)",
  "apart = apart * apart + dot(gap, gap) - gap * gap",
  "others = sqrt(min(apart.x, min(apart.y, apart.z)))",
  "inner = own.x if own.x < 0.0 else max(own.x, length(gap))",
  "one = vec2(min(inner, others), own.y)",
  "cell = round(p / spacing)",
  "q = p - spacing * cell",
  "side = step(0.0, q)",
  "r = min(reach, 4.0)",
  "first = side - r - 1.0",
  "best = vec2(1e20, 0.0)",
  "for i in range((2.0 * r.x + 2.0) * (1.0 - single)):",
  "    for j in range(2.0 * r.y + 2.0):",
  "        for k in range(2.0 * r.z + 2.0):",
  "            h = shape(q - spacing * (first + vec3(i, j, k)))",
  "            best = h if h.x < best.x else best",
  "above = spacing * (r + 1.0 + side) - q",
  "far = min(above, spacing * (r + 2.0 - side) + q) - extent",
  "far = mix(far, vec3(1e18), step(far, 0.0))",
  "g = max(abs(q) - extent, 0.0)",
  "f = far * far + dot(g, g) - g * g",
  "many = vec2(min(best.x, sqrt(min(f.x, min(f.y, f.z)))), best.y)",
  "return one if single > 0.5 else many"
]@}

\subsection{Limited repetition}

A limited repetition makes $2l_i + 1$ copies along each axis $i$, the cell
index being clamped to $[-l_i, l_i]$; a point outside the grid belongs to
the nearest cell at its edge, and $|q_i|$ may then exceed $s_i/2$.  Two
things change in the neighbourhood.  The window is moved into the grid:
it starts where it would, but no earlier than the first cell and no later
than $2r_i + 1$ cells before the last, so that it always holds $2r_i + 2$
cells of the grid, or all of them, and a window that spans the whole grid,
$r_i \ge 2l_i$, needs to be no wider.  At the edge the window is then the
same on both sides of a cell's centre, which keeps the result continuous
there.  And $\delta_i$ counts, on each side, only copies that
exist: the side after the window only if its next cell is at most $l_i$,
the side before it only if its cell before is at least $-l_i$.  On the side
of a point outside the grid there is then no copy left out, and on the
other side $q_i$ only adds to the distance, so $\delta_i$ stays positive.  A test
compares the repetition, for a box far off its cell's centre and for
shapes that reach into the neighbouring cells, with the union of all the
copies made one by one.

@o qde/nodes/limited_repetition.json
@{{
  "id": "limited_repetition",
  "name": "Limited repetition",
  "category": "replication",
  "description": [
    "2 limit + 1 copies of the shape along each axis, spaced by spacing;",
    "the shape may sit anywhere in its cell."
  ],
  "inputs": [
    {"name": "shape", "type": "sdf"},
    {"name": "spacing", "type": "vec3", "default": [1.0, 1.0, 1.0], "min": 0.001},
    {"name": "limit", "type": "vec3", "default": [1.0, 1.0, 1.0], "min": 0.0}
  ],
  "output": "sdf",
  "distance": "bound",
  "bounds": ["shape_low - spacing * limit", "shape_high + spacing * limit"],
  "derived": [
    {"name": "extent", "type": "vec3",
     "formula": "max(max(shape_high, -shape_low), 0.0)"},
    {"name": "reach", "type": "vec3",
     "formula": "min(floor(extent / spacing), 2.0 * limit)"},
    {"name": "box_centre", "type": "vec3",
     "formula": "0.5 * (shape_low + shape_high)"},
    {"name": "box_half", "type": "vec3",
     "formula": "0.5 * (shape_high - shape_low)"},
    {"name": "fits", "type": "vec3",
     "formula": ["max(1.0 - step(1e-9, limit), (1.0 - step(0.5 * spacing, box_half))",
                 "    * (1.0 - step(1e-9, abs(limit - round(limit)))))"]},
    {"name": "single", "type": "float",
     "formula": "min(fits.x, min(fits.y, fits.z))"}
  ],
  "warnings": [
    {"when": "step(4.5, reach)",
     "text": "its shape reaches beyond four cells; copies further away are left out"}
  ],
  @<Repeat a shape in a limited grid in GLSL@>,
  @<Repeat a shape in a limited grid in numpy@>
}
@}

The GLSL form moves the window into the grid, visits it, and bounds the
copies that exist beyond it:

@d Repeat a shape in a limited grid in GLSL
@{"glsl": [
  "if (single > 0.5) {",
  "    vec3 home = clamp(round((p - box_centre) / spacing), -limit, limit);",
  "    vec3 shifted = p - box_centre - spacing * home;",
  "    vec3 gap = max(abs(shifted) - box_half, 0.0);",
  "    vec3 up = spacing - box_half - shifted;",
  "    vec3 down = spacing - box_half + shifted;",
  "    up = mix(up, vec3(1e18), step(limit, home + 0.5));",
  "    down = mix(down, vec3(1e18), step(limit, 0.5 - home));",
  "    vec3 apart = min(up, down);",
  "    vec2 own = shape(p - spacing * home);",
  "    apart = apart * apart + dot(gap, gap) - gap * gap;",
  "    float others = sqrt(min(apart.x, min(apart.y, apart.z)));",
  "    float inner = own.x < 0.0 ? own.x : max(own.x, length(gap));",
  "    return vec2(min(inner, others), own.y);",
  "}",
  "vec3 cell = clamp(round(p / spacing), -limit, limit);",
  "vec3 q = p - spacing * cell;",
  "vec3 side = step(0.0, q);",
  "vec3 r = min(reach, 4.0);",
  "vec3 first = min(max(cell + side - r - 1.0, -limit), limit - 2.0 * r - 1.0);",
  "vec2 best = vec2(1e20, 0.0);",
  "for (float i = 0.0; i <= 2.0 * r.x + 1.0; i += 1.0) {",
  "    for (float j = 0.0; j <= 2.0 * r.y + 1.0; j += 1.0) {",
  "        for (float k = 0.0; k <= 2.0 * r.z + 1.0; k += 1.0) {",
  "            vec3 c = clamp(first + vec3(i, j, k), -limit, limit);",
  "            vec2 h = shape(p - spacing * c);",
  "            if (h.x < best.x) best = h;",
  "        }",
  "    }",
  "}",
  "vec3 after = step(limit + 0.5, first + 2.0 * r + 2.0);",
  "vec3 before = step(limit + 0.5, 1.0 - first);",
  "vec3 above = spacing * (first + 2.0 * r + 2.0 - cell) - q - extent;",
  "vec3 below = spacing * (cell - first + 1.0) + q - extent;",
  "vec3 far = min(mix(above, vec3(1e18), after), mix(below, vec3(1e18), before));",
  "far = mix(far, vec3(1e18), step(far, vec3(0.0)));",
  "vec3 g = max(abs(q) - extent, 0.0);",
  "vec3 f = far * far + dot(g, g) - g * g;",
  "return vec2(min(best.x, sqrt(min(f.x, min(f.y, f.z)))), best.y);"
]@}

The numpy form does the same, in the same steps:

@d Repeat a shape in a limited grid in numpy
@{"numpy": [
  "home = clamp(round((p - box_centre) / spacing), -limit, limit)",
  "shifted = p - box_centre - spacing * home",
  "gap = max(abs(shifted) - box_half, 0.0)",
  "up = spacing - box_half - shifted",
  "down = spacing - box_half + shifted",
  "up = mix(up, vec3(1e18), step(limit, home + 0.5))",
  "down = mix(down, vec3(1e18), step(limit, 0.5 - home))",
  "apart = min(up, down)",
  "own = vec2(1e20, 0.0)",
  "for once in range(single):",
  "    own = shape(p - spacing * home)",
  "apart = apart * apart + dot(gap, gap) - gap * gap",
  "others = sqrt(min(apart.x, min(apart.y, apart.z)))",
  "inner = own.x if own.x < 0.0 else max(own.x, length(gap))",
  "one = vec2(min(inner, others), own.y)",
  "cell = clamp(round(p / spacing), -limit, limit)",
  "q = p - spacing * cell",
  "side = step(0.0, q)",
  "r = min(reach, 4.0)",
  "first = min(max(cell + side - r - 1.0, -limit), limit - 2.0 * r - 1.0)",
  "best = vec2(1e20, 0.0)",
  "for i in range((2.0 * r.x + 2.0) * (1.0 - single)):",
  "    for j in range(2.0 * r.y + 2.0):",
  "        for k in range(2.0 * r.z + 2.0):",
  "            c = clamp(first + vec3(i, j, k), -limit, limit)",
  "            h = shape(p - spacing * c)",
  "            best = h if h.x < best.x else best",
  "after = step(limit + 0.5, first + 2.0 * r + 2.0)",
  "before = step(limit + 0.5, 1.0 - first)",
  "above = spacing * (first + 2.0 * r + 2.0 - cell) - q - extent",
  "below = spacing * (cell - first + 1.0) + q - extent",
  "far = min(mix(above, vec3(1e18), after), mix(below, vec3(1e18), before))",
  "far = mix(far, vec3(1e18), step(far, 0.0))",
  "g = max(abs(q) - extent, 0.0)",
  "f = far * far + dot(g, g) - g * g",
  "many = vec2(min(best.x, sqrt(min(f.x, min(f.y, f.z)))), best.y)",
  "return one if single > 0.5 else many"
]@}

\subsection{Polar repetition}

Polar repetition makes $n$ copies around the $y$ axis, in sectors of angle
$\alpha = 2\pi/n$.  The point's angle is folded into the sector around the
positive $x$ axis, keeping its distance $\rho$ from the axis and its height:
\[ \varphi = \operatorname{mod}\bigl(\operatorname{atan2}(p_z, p_x) + \alpha/2,\; \alpha\bigr) - \alpha/2,
   \qquad f_n(\mathbf p) = f\bigl(\rho\cos\varphi,\; p_y,\; \rho\sin\varphi\bigr). \]
A shape placed on the positive $x$ axis appears $n$ times.  The argument of
the grid carries over to angles.  A shape whose box lies at $x \ge a_x > 0$
spans the angles $|\theta| \le \sigma = \operatorname{atan2}(\max(|a_z|,
|b_z|), a_x)$; a box that reaches the axis spans every angle, $\sigma =
\pi$.  A shape within its sector, $\sigma \le \alpha/2$, is nearest in the
point's own sector or in the neighbour on the side of $\varphi$: of the
equally spaced copies of any of its points, those two bracket the point's
angle, and the distance grows with the angle between.  A shape that spans
more needs $w$ more sectors on either side, $2w + 2$ in all; every copy
left out then lies at least
\[ \gamma = \min\bigl((w + 2)\alpha - |\varphi|,\; (w + 1)\alpha + |\varphi|\bigr) - \sigma \]
away in angle, hence at least $\rho\sin\min(\gamma, \pi/2)$ away across the
axis; every copy also lies at least $a_x$ from the axis, so at least $a_x -
\rho$ from the point, which keeps the bound away from zero near the axis;
and it lies within the heights of the box, which the bound adds as the
grids add the $g_j$.  $\gamma$ is positive for every $|\varphi| \le \alpha/2$
exactly when $w = \lfloor \sigma/\alpha\rfloor$; a shape that reaches the
axis needs all $n$ sectors, which $w = \lceil n/2\rceil - 1$ covers, and
then nothing is left out.  Past 32 sectors on either side the node warns,
as the grids do.

@o qde/nodes/polar_repetition.json
@{{
  "id": "polar_repetition",
  "name": "Polar repetition",
  "category": "replication",
  "description": "count copies of a shape on the positive x axis, around the y axis.",
  "inputs": [
    {"name": "shape", "type": "sdf"},
    {"name": "count", "type": "int", "default": 6, "min": 1}
  ],
  "output": "sdf",
  "distance": "bound",
  "bounds": [
    [
      "vec3(-1.0, 0.0, -1.0) * length(max(abs(shape_low.xz),",
      "    abs(shape_high.xz))) + vec3(0.0, shape_low.y, 0.0)"
    ],
    [
      "vec3(1.0, 0.0, 1.0) * length(max(abs(shape_low.xz),",
      "    abs(shape_high.xz))) + vec3(0.0, shape_high.y, 0.0)"
    ]
  ],
  "derived": [
    {"name": "spread", "type": "float", "formula": [
      "(0.0 if shape_low.x > shape_high.x else",
      "    atan(max(abs(shape_low.z), abs(shape_high.z)), shape_low.x)",
      "    if shape_low.x > 0.0 else pi)"]},
    {"name": "reach", "type": "float", "formula": [
      "min(floor(spread * float(count) / 6.283185307179586),",
      "    ceil(0.5 * float(count)) - 1.0)"]},
    {"name": "inner", "type": "float", "formula": "shape_low.x"},
    {"name": "bottom", "type": "float", "formula": "shape_low.y"},
    {"name": "top", "type": "float", "formula": "shape_high.y"}
  ],
  "warnings": [
    {"when": "step(32.5, reach)",
     "text": "its shape spans more than 32 sectors; further copies are left out"}
  ],
  @<Repeat a shape around the y axis in GLSL@>,
  @<Repeat a shape around the y axis in numpy@>
}
@}

The GLSL form visits the sectors of the window, then adds the bound on the
copies left out, across the axis and in height:

@d Repeat a shape around the y axis in GLSL
@{"glsl": [
  "float sector = 6.283185307179586 / float(count);",
  "float angle = mod(atan(p.z, p.x) + 0.5 * sector, sector) - 0.5 * sector;",
  "float r = length(p.xz);",
  "float side = step(0.0, angle);",
  "float w = min(reach, 32.0);",
  "vec2 best = vec2(1e20, 0.0);",
  "for (float k = side - w - 1.0; k <= side + w; k += 1.0) {",
  "    float a = angle - k * sector;",
  "    vec2 h = shape(vec3(r * cos(a), p.y, r * sin(a)));",
  "    if (h.x < best.x) best = h;",
  "}",
  "float ahead = (w + 1.0 + side) * sector - angle;",
  "float gap = min(ahead, (w + 2.0 - side) * sector + angle) - spread;",
  "float far = max(r * sin(clamp(gap, 0.0, 1.5707963267948966)), inner - r);",
  "far = 2.0 * w + 2.0 < float(count) && far > 0.0 ? far : 1e18;",
  "float above = max(max(bottom - p.y, p.y - top), 0.0);",
  "return vec2(min(best.x, sqrt(far * far + above * above)), best.y);"
]@}

The numpy form does the same, in the same steps:

@d Repeat a shape around the y axis in numpy
@{"numpy": [
  "sector = 6.283185307179586 / float(count)",
  "angle = mod(atan(p.z, p.x) + 0.5 * sector, sector) - 0.5 * sector",
  "r = length(p.xz)",
  "side = step(0.0, angle)",
  "w = min(reach, 32.0)",
  "best = vec2(1e20, 0.0)",
  "for i in range(2.0 * w + 2.0):",
  "    a = angle - (side - w - 1.0 + i) * sector",
  "    h = shape(vec3(r * cos(a), p.y, r * sin(a)))",
  "    best = h if h.x < best.x else best",
  "ahead = (w + 1.0 + side) * sector - angle",
  "gap = min(ahead, (w + 2.0 - side) * sector + angle) - spread",
  "far = max(r * sin(clamp(gap, 0.0, 1.5707963267948966)), inner - r)",
  "far = far if 2.0 * w + 2.0 < float(count) and far > 0.0 else 1e18",
  "above = max(max(bottom - p.y, p.y - top), 0.0)",
  "return vec2(min(best.x, sqrt(far * far + above * above)), best.y)"
]@}

\subsection{How the repetitions are tested}

The tests hold each repetition against the truth: the union of all its
copies, each placed by hand, whose distance is the minimum of exact box
distances.  They use boxes inside their cells and off their centres, boxes
that reach one and two cells into their neighbours, and shapes that leave
their sector or cross the axis; the map must never exceed the union,
must equal it near the surfaces (and within half a cell of a shape that stays
inside its cell), and the GLSL map
must give what the numpy map gives.  A second group holds every node's box
against its solid: no point where a node's map is negative may lie outside
its box.

@o tests/test_replication.py
@{# Tangled from chapters/node-library.w: edit the chapter, not this file.
"""The repetitions against the union of their copies placed by hand; every node's box
against its solid; the warnings of a repetition whose shape reaches too far."""

from qde.render.sampling import sample_map  # first: EGL

import itertools

import numpy as np
import pytest

from qde.compiler import compile_scene
from qde.model import NodeLibrary, SceneGraph

LIBRARY = NodeLibrary.load()


@<Build a scene of one repeated box@>


@<Test the grids against the union of their copies@>


@<Test the polar repetition against the union of its copies@>


@<Test that the one-cell form is continuous and 1-Lipschitz@>


@<Test that every node's box holds its solid@>@}

A scene of one repeated box is a box, moved by a translation, under the
repetition; the truth is the minimum over the copies of the exact distance
to a box.

@d Build a scene of one repeated box
@{def repeated_box(kind, half_size, offset, **values):
    scene = SceneGraph().root
    graph = scene.graph
    box = graph.add_node(LIBRARY["box"], {"half_size": half_size}).id
    moved = graph.add_node(LIBRARY["translate"], {"offset": offset}).id
    copies = graph.add_node(LIBRARY[kind], values).id
    graph.connect(box, moved, "shape")
    graph.connect(moved, copies, "shape")
    graph.connect(copies, graph.add_node(LIBRARY["output"]).id, "shape")
    return compile_scene(scene)


def box_distance(points, centre, half_size):
    q = np.abs(points - centre) - half_size
    return np.linalg.norm(np.maximum(q, 0.0), axis=1) + np.minimum(q.max(axis=1), 0.0)


def assert_bound(compiled, points, truth, exact):
    """The map never exceeds the truth, equals it where the truth is below exact, and
    the GLSL map agrees."""
    got = compiled.evaluate(points)[:, 0]
    assert np.all(got <= truth + 1e-9)
    near = truth < exact
    assert near.sum() > 30 and np.allclose(got[near], truth[near], atol=1e-9)
    assert np.allclose(sample_map(compiled, points)[:, 0], got, atol=2e-5)
    assert compiled.warnings == ()@}

The grids are checked with the copies of a $5\times3\times5$ grid (the
infinite one within the sampled cube, whose points are never nearer to a
copy outside it), for a box off its cell's centre, one reaching into the
next cell, and one across three cells.

@d Test the grids against the union of their copies
@{GRIDS = [  # half size, offset, spacing, where exact: within the gap, or near the surface
    ((0.4, 0.3, 0.5), (0.45, 0.0, -0.3), (2.0, 2.0, 2.0), 0.15),
    ((0.2, 0.3, 0.25), (0.1, -0.1, 0.05), (1.0, 1.0, 1.0), 0.1),
    ((0.3, 0.3, 0.3), (0.9, 0.0, 0.2), (1.0, 1.0, 1.0), 0.05),
    ((1.4, 0.2, 0.2), (0.0, 0.0, 0.0), (1.0, 1.0, 1.0), 0.05),
]


@@pytest.mark.parametrize("half_size, offset, spacing, exact", GRIDS)
@@pytest.mark.parametrize("kind", ["limited_repetition", "infinite_repetition"])
def test_a_grid_is_a_bound_on_the_union_of_its_copies(kind, half_size, offset,
                                                      spacing, exact):
    limit = (2.0, 1.0, 2.0) if kind == "limited_repetition" else (6.0, 6.0, 6.0)
    values = {"spacing": spacing, **({"limit": limit} if limit[0] == 2.0 else {})}
    compiled = repeated_box(kind, half_size, offset, **values)
    extent = 0.5 * np.multiply(spacing, 3.0) if limit[0] > 2.0 else 6.0
    points = np.random.default_rng(7).uniform(-extent, extent, (4000, 3))
    cells = itertools.product(*(range(-int(l), int(l) + 1) for l in limit))
    truth = np.min([box_distance(points, np.add(offset, np.multiply(cell, spacing)),
                                 half_size) for cell in cells], axis=0)
    assert_bound(compiled, points, truth, exact)@}

The polar repetition is checked with an asymmetric box inside its sector, a
box that leaves it, and one that crosses the axis, which needs every copy.

@d Test the polar repetition against the union of its copies
@{POLAR = [  # half size, offset, count, where exact
    ((0.3, 0.3, 0.2), (1.5, 0.0, 0.3), 6, 0.3),
    ((0.3, 0.3, 1.2), (1.5, 0.0, 0.0), 8, 0.05),
    ((0.6, 0.3, 0.2), (0.3, 0.0, 0.0), 5, 1e9),
]


def turned(points, angle):
    """points turned by angle about the y axis, as the copy at angle sees them."""
    c, s = np.cos(angle), np.sin(angle)
    x, y, z = points.T
    return np.stack([c * x + s * z, y, c * z - s * x], axis=1)


@@pytest.mark.parametrize("half_size, offset, count, exact", POLAR)
def test_a_polar_repetition_is_a_bound_on_the_union_of_its_copies(half_size, offset,
                                                                  count, exact):
    compiled = repeated_box("polar_repetition", half_size, offset, count=count)
    points = np.random.default_rng(8).uniform(-3.0, 3.0, (4000, 3))
    truth = np.min([box_distance(turned(points, -2.0 * np.pi * k / count), offset,
                                 half_size) for k in range(count)], axis=0)
    assert_bound(compiled, points, truth, exact)


def test_a_repetition_warns_when_its_shape_reaches_too_far():
    compiled = repeated_box("limited_repetition", (6.0, 0.2, 0.2), (0.0, 0.0, 0.0),
                            spacing=(1.0, 1.0, 1.0), limit=(8.0, 1.0, 1.0))
    (node_id, sentence), = compiled.warnings
    assert node_id == "n3" and sentence.startswith(
        "Limited repetition: its shape reaches beyond four cells")
    points = np.random.default_rng(9).uniform(-9.0, 9.0, (4000, 3))
    assert np.all(compiled.evaluate(points)[:, 0] > -7.0)@}

The one-cell form must be continuous and 1-Lipschitz wherever it is
chosen, also for a child that is only a bound (a stretched sphere, whose
value is smaller than its distance) and at the places where the form
changes its terms: the walls of the cells, the middle of a cell at the edge
of a limited grid, where the neighbour on one side is missing, and outside
the grid. Pairs of points a little apart, at random and across those
places, must differ in value by no more than their distance.

@d Test that the one-cell form is continuous and 1-Lipschitz
@{def repeated_stretched_sphere(kind, **values):
    scene = SceneGraph().root
    graph = scene.graph
    ball = graph.add_node(LIBRARY["sphere"], {"radius": 0.1}).id
    stretched = graph.add_node(LIBRARY["non_uniform_scale"],
                               {"factors": (1.0, 4.0, 3.0)}).id
    moved = graph.add_node(LIBRARY["translate"], {"offset": (0.2, -0.1, 0.1)}).id
    cube = graph.add_node(LIBRARY["box"], {"half_size": (0.08, 0.08, 0.08)}).id
    aside = graph.add_node(LIBRARY["translate"], {"offset": (-0.15, 0.25, 0.0)}).id
    both = graph.add_node(LIBRARY["union"]).id
    copies = graph.add_node(LIBRARY[kind], values).id
    for source, target in ((ball, stretched), (stretched, moved), (cube, aside),
                           (both, copies)):
        graph.connect(source, target, "shape")
    graph.connect(moved, both, "a")
    graph.connect(aside, both, "b")
    graph.connect(copies, graph.add_node(LIBRARY["output"]).id, "shape")
    return compile_scene(scene)


ONE_CELL_GRIDS = [  # the grid, its spacing, the centre of its shape's box
    (lambda kind, **limit: repeated_box(kind, (0.4, 0.3, 0.5), (0.45, 0.0, -0.3),
                                        spacing=(2.0, 2.0, 2.0), **limit),
     2.0, (0.45, 0.0, -0.3)),
    (lambda kind, **limit: repeated_stretched_sphere(kind, spacing=(1.0, 1.0, 1.0),
                                                     **limit),
     1.0, (0.035, -0.085, 0.1)),
]


@@pytest.mark.parametrize("grid", range(len(ONE_CELL_GRIDS)))
@@pytest.mark.parametrize("kind", ["limited_repetition", "infinite_repetition"])
def test_the_one_cell_form_is_continuous_and_1_lipschitz(kind, grid):
    build, spacing, (x, _, z) = ONE_CELL_GRIDS[grid]
    limit = {"limit": (2.0, 0.0, 1.0)} if kind == "limited_repetition" else {}
    compiled = build(kind, **limit)
    rng = np.random.default_rng(11)
    first = rng.uniform(-4.0 * spacing, 4.0 * spacing, (20000, 3))
    across = first[:6000].copy()
    walls = spacing * rng.integers(-3, 4, 2000) + 0.5 * spacing
    across[:2000, 0] = x + walls
    across[2000:4000, 0] = x + 2.0 * spacing * rng.choice([-1.0, 1.0], 2000)
    across[4000:, 2] = z + spacing * rng.choice([-1.0, 1.0], 2000)
    first = np.concatenate([first, across])
    second = first + rng.uniform(-0.02, 0.02, first.shape)
    change = np.abs(compiled.evaluate(first)[:, 0] - compiled.evaluate(second)[:, 0])
    assert np.all(change <= np.linalg.norm(first - second, axis=1) + 1e-9)@}

Each node's box is checked with its shape inputs fed by an off-centre box:
wherever its map is negative, the point must lie in the box that the
compiler measured for the scene, which a compiled scene keeps.

@d Test that every node's box holds its solid
@{SOLIDS = sorted(definition.id for definition in LIBRARY
                if definition.output == "sdf" and definition.bounds is not None)


@@pytest.mark.parametrize("kind", SOLIDS)
def test_the_box_of_every_node_holds_its_solid(kind):
    scene = SceneGraph().root
    graph = scene.graph
    node = graph.add_node(LIBRARY[kind], {}).id
    for port, offset in zip(LIBRARY[kind].ports, [(0.5, -0.2, 0.1), (0.3, -0.1, 0.0)]):
        box = graph.add_node(LIBRARY["box"], {"half_size": (0.3, 0.2, 0.4)}).id
        moved = graph.add_node(LIBRARY["translate"], {"offset": offset}).id
        graph.connect(box, moved, "shape")
        graph.connect(moved, node, port.name)
    graph.connect(node, graph.add_node(LIBRARY["output"]).id, "shape")
    compiled = compile_scene(scene)
    points = np.random.default_rng(10).uniform(-2.0, 2.0, (40000, 3))
    inside = points[compiled.evaluate(points)[:, 0] < 0.0]
    low, high = np.array(compiled.bounds)
    assert len(inside) > 20
    assert np.all((inside >= low - 1e-9) & (inside <= high + 1e-9))@}

\subsection{Mirror}

A mirror folds space across one or more of the planes $x=0$, $y=0$,
$z=0$: each chosen coordinate is replaced by its absolute value,
\[ f_m(\mathbf p) = f\bigl(\operatorname{mix}(\mathbf p, |\mathbf p|, \mathbf m)\bigr),
   \qquad m_i \in \{0, 1\}. \]
What lies on the positive side of a chosen plane appears also on its negative
side.  The fold is 1-Lipschitz, so the result is a bound for any shape, and
for an exact shape that lies on the positive side it is the exact distance to
the shape and its image.

@o qde/nodes/mirror.json
@{{
  "id": "mirror",
  "name": "Mirror",
  "category": "replication",
  "description": "The shape and its images in the chosen planes x = 0, y = 0, z = 0.",
  "inputs": [
    {"name": "shape", "type": "sdf"},
    {"name": "mirror_x", "type": "bool", "default": true},
    {"name": "mirror_y", "type": "bool", "default": false},
    {"name": "mirror_z", "type": "bool", "default": false}
  ],
  "output": "sdf",
  "distance": "bound",
  "bounds": [
    [
      "mix(shape_low, -max(shape_high, -shape_low),",
      "    vec3(mirror_x, mirror_y, mirror_z))"
    ],
    [
      "mix(shape_high, max(shape_high, -shape_low),",
      "    vec3(mirror_x, mirror_y, mirror_z))"
    ]
  ],
  "glsl": ["return shape(mix(p, abs(p), vec3(mirror_x, mirror_y, mirror_z)));"],
  "numpy": ["return shape(mix(p, abs(p), vec3(mirror_x, mirror_y, mirror_z)))"]
}
@}

\section{Materials, camera, lights and the output}
\label{sec:material-node}

A material node gives the shape connected to it a look: a colour and the
specular strength and shininess of the Phong model \cite{phong1975}.  It is a
distance function that changes nothing about the distance, so it keeps an
exact distance exact; it only replaces the material index by its own, the
name \texttt{material}, which the compiler provides.  Its record, a
\texttt{Material}, goes to the renderer.  Where two materials meet in a
union, the nearer surface wins, so every point of the surface has exactly one
material.

@o qde/nodes/material.json
@{{
  "id": "material",
  "name": "Material",
  "category": "material",
  "description": "Gives the shape a colour and a specular highlight.",
  "inputs": [
    {"name": "shape", "type": "sdf"},
    {"name": "colour", "type": "colour", "default": [0.8, 0.8, 0.8],
     "min": 0.0, "max": 1.0},
    {"name": "specular", "type": "float", "default": 0.5, "min": 0.0},
    {"name": "shininess", "type": "float", "default": 32.0, "min": 1.0}
  ],
  "output": "sdf",
  "distance": "exact",
  "bounds": ["shape_low", "shape_high"],
  "record": {"type": "material"},
  "glsl": ["return vec2(shape(p).x, material);"],
  "numpy": ["return vec2(shape(p).x, material)"]
}
@}

The camera and the lights are records only: they have no distance function,
and their parameters are the fields of their record
(chapter~\ref{chap:foundation}).

@o qde/nodes/camera.json
@{{
  "id": "camera",
  "name": "Camera",
  "category": "scene",
  "description": "Looks from position to target; fov_degrees is the vertical view.",
  "inputs": [
    {"name": "position", "type": "vec3", "default": [0.0, 1.5, 6.0]},
    {"name": "target", "type": "vec3", "default": [0.0, 0.0, 0.0]},
    {"name": "up", "type": "vec3", "default": [0.0, 1.0, 0.0], "direction": true},
    {"name": "fov_degrees", "type": "float", "default": 45.0, "min": 1.0, "max": 179.0}
  ],
  "output": "camera",
  "record": {"type": "camera"}
}
@}

@o qde/nodes/point_light.json
@{{
  "id": "point_light",
  "name": "Point light",
  "category": "scene",
  "description": "A light that shines from a position in all directions.",
  "inputs": [
    {"name": "position", "type": "vec3", "default": [4.0, 6.0, 4.0]},
    {"name": "colour", "type": "colour", "default": [1.0, 1.0, 1.0],
     "min": 0.0, "max": 1.0},
    {"name": "intensity", "type": "float", "default": 1.0, "min": 0.0}
  ],
  "output": "light",
  "record": {"type": "light", "constants": {"kind": "point"}}
}
@}

@o qde/nodes/directional_light.json
@{{
  "id": "directional_light",
  "name": "Directional light",
  "category": "scene",
  "description": "A light infinitely far away, like the sun, shining along direction.",
  "inputs": [
    {"name": "direction", "type": "vec3", "default": [-0.4, -1.0, -0.3],
     "direction": true},
    {"name": "colour", "type": "colour", "default": [1.0, 1.0, 1.0],
     "min": 0.0, "max": 1.0},
    {"name": "intensity", "type": "float", "default": 1.0, "min": 0.0}
  ],
  "output": "light",
  "record": {"type": "light", "constants": {"kind": "directional"}}
}
@}

The output node is where a scene's graph ends: it takes the scene's shape,
its camera, any number of lights and a chain of post-processing effects, applied
in the order of their connections (chapter~\ref{chap:post-processing}).  Only
what it reaches is compiled.

@o qde/nodes/output.json
@{{
  "id": "output",
  "name": "Output",
  "category": "scene",
  "description": "The end of the scene's graph: its shape, camera, lights and effects.",
  "inputs": [
    {"name": "shape", "type": "sdf"},
    {"name": "camera", "type": "camera"},
    {"name": "lights", "type": "light", "many": true},
    {"name": "post", "type": "post", "many": true}
  ],
  "output": null
}
@}
