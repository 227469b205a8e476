"""Scenes, the scene graph and project files: an undeletable root, refused changes that change nothing, files
that come back as they were saved, errors that name the place, and writes that are atomic."""

import json
import os

import pytest

from qde.model import (NodeLibrary, Project, ProjectError, SceneChange, SceneError, SceneGraph, load_project,
                       save_project)

LIBRARY = NodeLibrary.load()


def tree(scenes):
    """The scene graph as (name, parent name) pairs in the order of the tree."""
    return [(scene.name, scene.parent.name if scene.parent else None) for scene in scenes]


def test_scenes_are_created_renamed_reordered_and_deleted():
    scenes, changes = SceneGraph("Main"), []
    scenes.changed.connect(changes.append)
    intro, middle = scenes.create("Intro"), scenes.create("Middle")
    detail = scenes.create("Detail", parent=middle)
    scenes.rename(intro, "Opening")
    scenes.move(middle, 0)
    assert tree(scenes) == [("Main", None), ("Middle", "Main"), ("Detail", "Middle"), ("Opening", "Main")]
    scenes.move(detail, 1, parent=scenes.root)
    assert tree(scenes) == [("Main", None), ("Middle", "Main"), ("Detail", "Main"), ("Opening", "Main")]
    scenes.delete(middle)
    assert tree(scenes) == [("Main", None), ("Detail", "Main"), ("Opening", "Main")]
    assert [change.kind for change in changes] == ["created"] * 3 + ["renamed", "moved", "moved", "deleted"]
    assert changes[-1] == SceneChange("deleted", middle)
    assert scenes.find("Detail") is detail


REFUSED = [
    (lambda s: s.delete(s.root), "the root scene cannot be deleted"),
    (lambda s: s.move(s.root, 0), "the root scene cannot be moved"),
    (lambda s: s.create("Intro"), "there is already a scene called 'Intro'"),
    (lambda s: s.rename(s.find("Intro"), " Main "), "there is already a scene called 'Main'"),
    (lambda s: s.create("   "), "a scene's name is a printable text that is not blank"),
    (lambda s: s.move(s.find("Intro"), 0, parent=s.find("Close-up")), "cannot move below itself"),
    (lambda s: s.move(s.find("Intro"), 0, parent=s.find("Intro")), "cannot move below itself"),
    (lambda s: s.move(s.find("Intro"), 5), "index 5 is outside 0..0"),
    (lambda s: s.delete(SceneGraph().root), "is not part of this project"),
    (lambda s: s.find("Outro"), "no scene called 'Outro'"),
]


@pytest.mark.parametrize("action, message", REFUSED)
def test_a_refused_change_of_the_scene_graph_changes_nothing(action, message):
    scenes = SceneGraph("Main")
    intro = scenes.create("Intro")
    scenes.create("Close-up", parent=intro)
    scenes.create("Outro")
    scenes.delete(scenes.find("Outro"))
    before, changes = tree(scenes), []
    scenes.changed.connect(changes.append)
    with pytest.raises(SceneError, match=message):
        action(scenes)
    assert tree(scenes) == before and changes == []


def test_a_deleted_scene_and_the_scenes_below_it_are_no_longer_part_of_the_project():
    scenes = SceneGraph()
    intro = scenes.create("Intro")
    detail = scenes.create("Detail", parent=intro)
    scenes.delete(intro)
    for gone in (intro, detail):
        with pytest.raises(SceneError, match="is not part of this project"):
            scenes.rename(gone, "Again")


def demo_project():
    project = Project(LIBRARY, SceneGraph("Main"))
    graph = project.scenes.root.graph
    output = graph.add_node(LIBRARY["output"], position=(300, 0))
    sphere = graph.add_node(LIBRARY["sphere"], {"radius": 0.75})
    mirror = graph.add_node(LIBRARY["mirror"], {"mirror_z": True})
    polar = graph.add_node(LIBRARY["polar_repetition"], {"count": 7})
    graph.connect(sphere.id, mirror.id, "shape")
    graph.connect(mirror.id, polar.id, "shape")
    graph.connect(polar.id, output.id, "shape")
    for kind in ("directional_light", "point_light"):
        graph.connect(graph.add_node(LIBRARY[kind]).id, output.id, "lights")
    intro = project.scenes.create("Intro")
    project.scenes.create("Close-up", parent=intro)
    intro.graph.add_node(LIBRARY["camera"], {"fov_degrees": 30.0}, position=(5, 6))
    return project


def content(project):
    return [(scene.name, scene.parent.name if scene.parent else None,
             [(n.id, n.definition.id, n.values, n.position) for n in scene.graph.nodes],
             scene.graph.connections) for scene in project.scenes]


def test_a_saved_project_loads_as_it_was(tmp_path):
    project, path = demo_project(), tmp_path / "demo.json"
    save_project(project, path)
    loaded = load_project(path, LIBRARY)
    assert content(loaded) == content(project)
    document = json.loads(path.read_text())
    assert document["scenes"][0]["nodes"][1] == {"id": "n2", "type": "sphere", "position": [0.0, 0.0],
                                                  "inputs": {"radius": 0.75}}
    save_project(loaded, tmp_path / "again.json")
    assert (tmp_path / "again.json").read_text() == path.read_text()


def spoiled(path, change):
    """Save the demo project to path, change its document with change, and write it back."""
    save_project(demo_project(), path)
    document = json.loads(path.read_text())
    change(document)
    path.write_text(json.dumps(document))
    return path


BAD_PROJECTS = [
    (lambda d: d["scenes"][0]["nodes"][1]["inputs"].update(radius="big"),
     "scenes[0].nodes[1].inputs.radius: expected a number, got 'big'"),
    (lambda d: d["scenes"][0]["nodes"][3]["inputs"].update(count=2.5),
     "scenes[0].nodes[3].inputs.count: expected a whole number within ±16777216, got 2.5"),
    (lambda d: d["scenes"][0]["nodes"][1]["inputs"].update(radus=1),
     "scenes[0].nodes[1].inputs.radus: node type 'sphere' has no parameter 'radus'"),
    (lambda d: d["scenes"][0]["nodes"][1].update(type="blob"),
     "scenes[0].nodes[1].type: unknown node type 'blob'"),
    (lambda d: d["scenes"][0]["nodes"][2].update(id="n1"),
     "scenes[0].nodes[2]: there is already a node n1"),
    (lambda d: d["scenes"][0]["nodes"][2].update(position=[1, "left"]),
     "scenes[0].nodes[2].position[1]: expected a number, got 'left'"),
    (lambda d: d["scenes"][0]["connections"].append({"from": "n3", "to": "n2", "input": "radius"}),
     "scenes[0].connections[5]: n3 gives sdf, but n2.radius takes float"),
    (lambda d: d["scenes"][0]["connections"].append({"from": "n1", "to": "n2", "input": "radius"}),
     "scenes[0].connections[5]: n1 is an output node and has no output to connect"),
    (lambda d: d["scenes"][0]["connections"].append({"from": "n4", "to": "n2", "input": "shape"}),
     "scenes[0].connections[5]: n2: node type 'sphere' has no input 'shape'"),
    (lambda d: d["scenes"][0]["connections"][0].update(to="n4"),
     "scenes[0].connections[1]: n4.shape takes one connection and already has one"),
    (lambda d: d["scenes"][2].update(parent="Outro"), "scenes[2]: no scene called 'Outro'"),
    (lambda d: d["scenes"][1].update(name="Main"), "scenes[1]: there is already a scene called 'Main'"),
    (lambda d: d["scenes"][0].update(parent="Intro"),
     "scenes[0].parent: the first scene is the root and has no parent"),
    (lambda d: d.update(version=3), "version: expected one of 1, 2, got 3"),
    (lambda d: d.update(scenes=[]), "scenes: a project has at least one scene, its root"),
    (lambda d: d.update(author="me"), "unknown field 'author'"),
]


@pytest.mark.parametrize("change, message", BAD_PROJECTS)
def test_a_bad_project_file_is_refused_naming_file_and_place(tmp_path, change, message):
    path = spoiled(tmp_path / "demo.json", change)
    with pytest.raises(ProjectError) as refusal:
        load_project(path, LIBRARY)
    assert str(refusal.value) == f"{path}: {message}"


def test_a_file_that_is_missing_or_not_json_is_named(tmp_path):
    with pytest.raises(ProjectError, match=r"missing\.json: cannot be read: No such file"):
        load_project(tmp_path / "missing.json", LIBRARY)
    (tmp_path / "broken.json").write_text('{"version": 1,\n"scenes": [}')
    with pytest.raises(ProjectError, match=r"broken\.json: line 2, column 12: "):
        load_project(tmp_path / "broken.json", LIBRARY)


def test_a_failed_save_leaves_the_old_file_intact_and_no_temporary_file(tmp_path, monkeypatch):
    path = tmp_path / "demo.json"
    save_project(demo_project(), path)
    os.chmod(path, 0o640)
    old = path.read_bytes()
    changed = demo_project()
    changed.scenes.rename(changed.scenes.find("Intro"), "Prologue")

    def power_failure(source, target):
        raise OSError(28, "No space left on device")
    monkeypatch.setattr(os, "replace", power_failure)
    with pytest.raises(ProjectError, match=r"demo\.json: cannot be written: No space left on device"):
        save_project(changed, path)
    monkeypatch.undo()
    assert path.read_bytes() == old and sorted(p.name for p in tmp_path.iterdir()) == ["demo.json"]
    save_project(changed, path)
    assert "Prologue" in path.read_text() and os.stat(path).st_mode & 0o777 == 0o640
    assert sorted(p.name for p in tmp_path.iterdir()) == ["demo.json"]


def test_a_value_that_is_not_json_writes_nothing(tmp_path):
    from qde.storage import write_document
    with pytest.raises(TypeError):
        write_document(tmp_path / "odd.json", {"value": object()})
    assert list(tmp_path.iterdir()) == []
