"""Node definitions: the built-in library loads, user folders add to it, bad files are refused by file and
field, and the numpy forms are a formula language that never reaches Python's exec or eval."""

import ast
import json
from pathlib import Path

import numpy as np
import pytest

from qde.model import DefinitionError, Formula, FormulaError, NodeLibrary, load_definition
from qde.model.definitions import BUILTIN_FOLDER

BUILTIN_IDS = {
    "sphere", "box", "rounded_box", "torus", "cylinder", "capsule", "cone", "plane",
    "union", "intersection", "difference", "smooth_union", "smooth_intersection", "smooth_difference",
    "translate", "rotate", "scale", "non_uniform_scale", "twisted_box",
    "infinite_repetition", "limited_repetition", "polar_repetition", "mirror",
    "material", "camera", "point_light", "directional_light", "output",
}


def sphere_document():
    return json.loads((BUILTIN_FOLDER / "sphere.json").read_text())


def write(folder, name, document):
    path = Path(folder) / f"{name}.json"
    path.write_text(document if isinstance(document, str) else json.dumps(document))
    return path


def test_the_built_in_library_holds_every_node_of_the_chapter():
    library = NodeLibrary.load()
    assert {definition.id for definition in library} == BUILTIN_IDS
    for definition in library:
        if definition.output == "sdf":
            assert definition.distance in ("exact", "bound") and definition.glsl and definition.numpy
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
    with pytest.raises(DefinitionError, match=r"sphere\.json: id: 'sphere' is already defined by .*nodes/sphere\.json"):
        NodeLibrary.load(tmp_path)


def test_a_missing_folder_is_named(tmp_path):
    with pytest.raises(DefinitionError, match="nowhere: not a folder"):
        NodeLibrary.load(tmp_path / "nowhere")


def change(path, value):
    """A function that changes the sphere's document at path (a list of keys) to value (None: delete)."""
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
    return apply


BAD_FILES = [
    (change(["name"], None), "ball.json: missing field 'name'"),
    (change(["colour"], "red"), "ball.json: unknown field 'colour'"),
    (change(["id"], "Ball"), "ball.json: id: expected a lower-case identifier"),
    (change(["id"], "sphere2"), "ball.json: id: 'sphere2' differs from the file name"),
    (change(["output"], "mesh"), "ball.json: output: expected one of null, 'sdf', 'camera', 'light', got 'mesh'"),
    (change(["inputs", 0, "type"], "flaot"), "ball.json: inputs[0].type: expected one of 'float'"),
    (change(["inputs", 0, "defualt"], 1.0), "ball.json: inputs[0]: unknown field 'defualt'"),
    (change(["inputs", 0, "default"], "big"), "ball.json: inputs[0].default: expected a number, got 'big'"),
    (change(["inputs", 0, "default"], -1.0), "ball.json: inputs[0].default: -1.0 is below the minimum 0.0"),
    (change(["inputs", 0, "default"], None), "ball.json: inputs[0]: missing field 'default'"),
    (change(["inputs", 0, "name"], "length"), "ball.json: inputs[0].name: 'length' is reserved"),
    (change(["inputs", 0, "name"], "qde_radius"), "ball.json: inputs[0].name: names starting with 'qde_'"),
    (change(["inputs", 0, "options"], ["a"]), "ball.json: inputs[0].options: only an enum has options"),
    (change(["inputs", 0, "many"], True), "ball.json: inputs[0].many: only a port takes connections"),
    (change(["distance"], "approximate"), "ball.json: distance: expected one of 'exact', 'bound'"),
    (change(["distance"], None), "ball.json: missing field 'distance'"),
    (change(["record"], {"type": "camera"}), "ball.json: record.type: a node whose output is sdf cannot make a camera"),
    (change(["glsl"], ["return vec2(length(p) - qde_params[0], 0.0);"]), "ball.json: glsl: names starting with 'qde_'"),
    (change(["numpy"], ["import os", "return p"]), "ball.json: numpy: line 1: Import statements are not part"),
    (change(["numpy"], ["return exec('1')"]), "ball.json: numpy: line 1: unknown function 'exec'"),
    (change(["numpy"], ["return eval(p)"]), "ball.json: numpy: line 1: unknown function 'eval'"),
    (change(["numpy"], ["return p.__class__"]), "ball.json: numpy: line 1: '.__class__' is not a swizzle"),
    (change(["numpy"], ["q = p", "return vec2(length(q) - radus, 0.0)"]), "ball.json: numpy: line 2: unknown name 'radus'"),
    (change(["numpy"], ["radius = 2.0", "return p"]), "ball.json: numpy: line 1: cannot assign to the input 'radius'"),
    (change(["numpy"], ["return vec2(length(p) - radius,"]), "ball.json: numpy: line 1: "),
    (change(["lipschitz"], "length(p)"), "ball.json: lipschitz: line 1: unknown name 'p'"),
    (change(["bounds"], ["-vec3(radius)"]), "ball.json: bounds: expected two formulas"),
    (change(["bounds"], ["-vec3(radius)", "p"]), "ball.json: bounds[1]: line 1: unknown name 'p'"),
    (change(["derived"], [{"name": "radius", "type": "float", "formula": "1.0"}]),
     "ball.json: derived[0].name: 'radius' already names an input or a value"),
    (change(["derived"], [{"name": "size", "type": "vec2", "formula": "1.0"}]),
     "ball.json: derived[0].type: expected one of 'float', 'vec3'"),
    (change(["warnings"], [{"when": "radius > 1.0"}]), "ball.json: warnings[0]: missing field 'text'"),
]


@pytest.mark.parametrize("mutate, message", BAD_FILES)
def test_a_bad_definition_is_refused_naming_file_and_field(tmp_path, mutate, message):
    path = write(tmp_path, "ball", mutate(dict(sphere_document(), id="ball")))
    with pytest.raises(DefinitionError) as refusal:
        load_definition(path)
    assert str(refusal.value).startswith(str(path.parent) + "/"), refusal.value
    assert message in str(refusal.value)


def test_a_file_that_is_not_json_is_refused_with_line_and_column(tmp_path):
    path = write(tmp_path, "ball", '{"id": "ball",\n  "name" "Ball"}')
    with pytest.raises(DefinitionError, match=r"ball\.json: line 2, column 10: Expecting ':' delimiter"):
        load_definition(path)


def test_ports_and_records_are_refused_where_they_make_no_sense(tmp_path):
    camera = json.loads((BUILTIN_FOLDER / "camera.json").read_text())
    refusals = [
        (dict(camera, distance="exact"), "camera.json: distance: only a node whose output is 'sdf' has a distance"),
        ({key: value for key, value in camera.items() if key != "record"}, "camera.json: record: a node whose output is 'camera' makes a camera record"),
        (dict(camera, inputs=camera["inputs"] + [{"name": "scene", "type": "sdf"}]), "camera.json: inputs[4].type: a node whose output is camera has no sdf input"),
        (dict(camera, record={"type": "camera", "constants": {"zoom": 2}}), "camera.json: record.constants: 'zoom' is not a field of a camera"),
    ]
    light = json.loads((BUILTIN_FOLDER / "point_light.json").read_text())
    refusals.append((dict(light, record={"type": "light", "constants": {"kind": "spot"}}), "point_light.json: record: cannot make a light from the defaults"))
    for document, message in refusals:
        path = write(tmp_path, document["id"], document)
        with pytest.raises(DefinitionError) as refusal:
            load_definition(path)
        assert message in str(refusal.value)


def test_parameters_check_and_normalise_their_values():
    library = NodeLibrary.load()
    factors = library["non_uniform_scale"].input("factors")
    assert factors.check([1, 2, 3]) == (1.0, 2.0, 3.0)
    for wrong, message in [([1, 2], "expected a list of 3 numbers"), ([1, 2, 0], "0.0 is below the minimum 0.001"),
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
    with pytest.raises(ValueError, match="expected a finite number within ±3.4e38, got nan"):
        library["sphere"].input("radius").check(float("nan"))


def test_an_enumeration_is_stored_as_the_index_of_its_option(tmp_path):
    document = dict(sphere_document(), id="ball")
    document["inputs"] = document["inputs"] + [{"name": "axis", "type": "enum", "options": ["x", "y", "z"], "default": "y"}]
    axis = load_definition(write(tmp_path, "ball", document)).input("axis")
    assert axis.default == "y" and axis.encode("z") == (2.0,)
    with pytest.raises(ValueError, match="expected one of 'x', 'y', 'z', got 'w'"):
        axis.check("w")


def test_the_formula_language_computes_as_glsl_does():
    def value(text, **inputs):
        names = {name: np.asarray(v, dtype=float) for name, v in inputs.items()}
        return Formula.parse(text, inputs=names).evaluate(names)
    assert value("return mod(-1.0, 3.0)") == 2.0
    assert value("return fract(-0.25)") == 0.75
    assert value("return vec3(2.0)").tolist() == [2.0, 2.0, 2.0]
    assert value("return vec4(v.xz, 1.0, v.y)", v=[1, 2, 3]).tolist() == [1.0, 3.0, 1.0, 2.0]
    assert value("return length(v)", v=[[3, 4, 0], [0, 0, 2]]).tolist() == [[5.0], [2.0]]
    assert value("return v if v.x > 0.0 else -v", v=[[1, 2], [-1, 2]]).tolist() == [[1, 2], [1, -2]]
    assert value("return clamp(v, 0.0, 1.0)", v=[-1, 0.5, 2]).tolist() == [0.0, 0.5, 1.0]
    assert value("t = 0.0\nfor i in range(4):\n    t = t + i\nreturn t") == 6.0
    assert value("def twice(x):\n    return 2.0 * x\nreturn twice(v)", v=[1.5]).tolist() == [3.0]


def test_a_helper_sees_only_its_arguments():
    with pytest.raises(FormulaError, match="line 2: unknown name 'radius'"):
        Formula.parse("def grow(x):\n    return x + radius\nreturn grow(p)", inputs=["p", "radius"])
    with pytest.raises(FormulaError, match="line 2: unknown function 'shape'"):
        Formula.parse("def look(x):\n    return shape(x)\nreturn look(p)", inputs=["p"], ports=["shape"])


def test_the_formula_language_never_calls_exec_or_eval():
    """The claim of the chapter, read off the tangled module's own syntax tree."""
    source = Path(__file__).resolve().parent.parent / "build" / "qde" / "model" / "formulas.py"
    called = {node.func.id for node in ast.walk(ast.parse(source.read_text()))
              if isinstance(node, ast.Call) and isinstance(node.func, ast.Name)}
    assert not called & {"exec", "eval", "compile", "__import__", "getattr"}


def test_a_loop_whose_count_is_not_one_whole_number_is_reported_when_it_runs():
    formula = Formula.parse("total = 0.0\nfor i in range(n):\n    total = total + 1.0\n"
                            "return total", inputs=["n"])
    assert formula.evaluate({"n": np.array([3.0])}) == 3.0
    with pytest.raises(FormulaError, match="line 2: a loop's count must be one whole number"):
        formula.evaluate({"n": np.array([2.5])})
