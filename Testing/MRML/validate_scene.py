#!/usr/bin/env python3
# SPDX-License-Identifier: AGPL-3.0-or-later
"""Checks scene folders written by medialabc the way 3D Slicer 5 reads them: Scene.mrml parses as XML,
node IDs are unique, every reference names a node of the scene, every file a storage node names exists,
models carry the SPACE tag and the active scalars their display node colours by, tables match their
schema, the colour table has its numcolors entries, the MedialABC parameter node is there, and every
.mrk.json validates against Slicer's markups-schema-v1.0.3.json (kept beside this script, with Slicer's
licence). Usage: validate_scene.py SCENE_DIR [SCENE_DIR ...]; exit status 0 only if all pass."""
import json
import os
import sys
import urllib.parse
import xml.etree.ElementTree as ET

import jsonschema
import jsonschema.exceptions
import vtk

HERE = os.path.dirname(os.path.abspath(__file__))
SCHEMA = os.path.join(HERE, "markups-schema-v1.0.3.json")


def references(element):
    """role -> [ids] of Slicer's generic `references` attribute ("role:id1 id2;role2:id3;")."""
    refs = {}
    for item in element.get("references", "").split(";"):
        if ":" in item:
            role, ids = item.split(":", 1)
            refs.setdefault(role, []).extend(ids.split())
    return refs


def check(scene_dir, validator):
    problems, counts = [], {"mrk.json": 0, "files": 0, "models": 0}
    mrml = os.path.join(scene_dir, "Scene.mrml")
    root = ET.parse(mrml).getroot()
    if root.tag != "MRML":
        return [f"{mrml}: root element is {root.tag}, not MRML"], counts
    nodes = {}
    for e in root:
        node_id = e.get("id")
        if not node_id:
            problems.append(f"{mrml}: a {e.tag} element has no id")
        elif node_id in nodes:
            problems.append(f"{mrml}: id {node_id} is used twice")
        nodes[node_id] = e

    def path_of(storage, attribute="fileName"):
        name = urllib.parse.unquote(storage.get(attribute, ""))
        return name if os.path.isabs(name) else os.path.join(scene_dir, name)

    for node_id, e in nodes.items():
        for role, ids in references(e).items():
            for ref in ids:
                if ref not in nodes:
                    problems.append(f"{node_id}: {role} reference names no node ({ref})")
        for attribute in ("displayNodeRef", "storageNodeRef", "colorNodeID"):
            if e.get(attribute) and e.get(attribute) not in nodes:
                problems.append(f"{node_id}: {attribute} names no node ({e.get(attribute)})")
        for attribute, value in e.attrib.items():
            if attribute == "fileName" or attribute.startswith("fileListMember"):
                counts["files"] += 1
                if not os.path.isfile(path_of(e, attribute)):
                    problems.append(f"{node_id}: {attribute} {value} does not exist")

    def linked(e, role, attribute):
        ref = (references(e).get(role) or [e.get(attribute)])[0]
        return nodes.get(ref)

    for node_id, e in nodes.items():
        storage = linked(e, "storage", "storageNodeRef")
        if e.tag == "Model":
            counts["models"] += 1
            display = linked(e, "display", "displayNodeRef")
            if storage is None or display is None or storage.tag != "ModelStorage" or display.tag != "ModelDisplay":
                problems.append(f"{node_id}: a Model needs a ModelStorage and a ModelDisplay node")
                continue
            if not os.path.isfile(path_of(storage)):
                continue  # reported above
            reader = vtk.vtkXMLPolyDataReader()
            reader.SetFileName(path_of(storage))
            reader.Update()
            poly = reader.GetOutput()
            space = poly.GetFieldData().GetAbstractArray("SPACE")
            if space is None or space.GetValue(0) != storage.get("coordinateSystem"):
                problems.append(f"{node_id}: SPACE field data missing or not the storage node's coordinateSystem")
            if display.get("scalarVisibility") == "true":
                name, where = display.get("activeScalarName"), display.get("activeAttributeLocation")
                data = poly.GetCellData() if where == "cell" else poly.GetPointData()
                active = data.GetScalars()
                if data.GetArray(name) is None:
                    problems.append(f"{node_id}: coloured by {name}, which the file lacks")
                if active is None or active.GetName() != name:
                    problems.append(f"{node_id}: the file's active {where} scalars are not {name}")
                if display.get("colorNodeID") not in nodes or nodes[display.get("colorNodeID")].tag != "ColorTable":
                    problems.append(f"{node_id}: colorNodeID names no ColorTable")
        elif e.tag == "MarkupsFiducial":
            if storage is None or storage.tag != "MarkupsJsonStorage":
                problems.append(f"{node_id}: a MarkupsFiducial needs a MarkupsJsonStorage node")
                continue
            data = json.load(open(path_of(storage)))
            if data["markups"][0]["coordinateSystem"] != storage.get("coordinateSystem"):
                problems.append(f"{node_id}: the file's coordinateSystem is not the storage node's")
        elif e.tag == "Table":
            if storage is None or storage.tag != "TableStorage":
                problems.append(f"{node_id}: a Table needs a TableStorage node")
                continue
            header = open(path_of(storage)).readline().rstrip("\n").split("\t")
            schema = [line.rstrip("\n").split("\t") for line in open(path_of(storage, "fileListMember0")) if line.strip()]
            if schema[0][:2] != ["columnName", "type"] or [row[0] for row in schema[1:]] != header:
                problems.append(f"{node_id}: schema columns {[row[0] for row in schema[1:]]} are not the table's {header}")
        elif e.tag == "ColorTable":
            lines = [l.split() for l in open(path_of(storage)) if l.strip() and not l.startswith("#")]
            if any(len(l) != 6 for l in lines) or int(lines[-1][0]) + 1 != int(e.get("numcolors")):
                problems.append(f"{node_id}: colour table lines are not 'index name r g b a' up to numcolors - 1")
    if not [e for e in nodes.values() if e.tag == "ScriptedModule" and e.get("ModuleName") == "MedialABC"]:
        problems.append(f"{mrml}: no MedialABC parameter node")

    for folder, _, files in os.walk(scene_dir):
        for name in sorted(files):
            if name.endswith(".mrk.json"):
                path = os.path.join(folder, name)
                counts["mrk.json"] += 1
                error = jsonschema.exceptions.best_match(validator.iter_errors(json.load(open(path))))
                if error is not None:
                    problems.append(f"{path}: {error.message[:300]} at {list(error.absolute_path)}")
    return problems, counts


def main():
    if len(sys.argv) < 2:
        print(__doc__)
        return 2
    schema = json.load(open(SCHEMA))
    validator = jsonschema.Draft7Validator(schema)
    failed = False
    for scene_dir in sys.argv[1:]:
        problems, counts = check(scene_dir, validator)
        for p in problems:
            print("FAIL:", p)
        failed = failed or bool(problems)
        print(f"{scene_dir}: {counts['models']} models, {counts['files']} referenced files, "
              f"{counts['mrk.json']} .mrk.json checked against {os.path.basename(SCHEMA)}: "
              f"{'FAILED' if problems else 'ok'}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
