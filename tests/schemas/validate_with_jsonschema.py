#!/usr/bin/env python3
"""Independent check of the schemas (python3-jsonschema, not our valijson path): both schemas are
valid draft-7 schemas, every studies/*.json validates against schemas/study.schema.json, every
committed reports/**/report.json against schemas/report.schema.json, and every property of the
study schema carries a description (the schema documents every key). Prints each problem with
its file and JSON pointer; exit 1 if any."""
import glob
import json
import os
import sys

import jsonschema

root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "..")
problems = []


def load(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def pointer(path):
    return "/" + "/".join(str(p) for p in path)


def check(document_paths, schema_path):
    schema = load(schema_path)
    jsonschema.Draft7Validator.check_schema(schema)
    validator = jsonschema.Draft7Validator(schema)
    count = 0
    for path in document_paths:
        count += 1
        for error in validator.iter_errors(load(path)):
            problems.append(f"{os.path.relpath(path, root)}: {pointer(error.absolute_path)}: {error.message[:300]}")
    return count


def undocumented(schema):
    """Properties (at any depth, in definitions too) without a description, on the property or
    on the definition it refers to."""
    missing = []

    def described(node):
        if not isinstance(node, dict):
            return True
        if "description" in node or "const" in node:
            return True
        ref = node.get("$ref")
        if ref and ref.startswith("#/definitions/"):
            return "description" in schema["definitions"].get(ref.split("/")[-1], {})
        return False

    def walk(node, where):
        if isinstance(node, dict):
            for name, sub in node.get("properties", {}).items():
                if not described(sub) and name not in ("$schema",):
                    missing.append(f"{where}/properties/{name}")
            for key, sub in node.items():
                walk(sub, f"{where}/{key}")
        elif isinstance(node, list):
            for i, sub in enumerate(node):
                walk(sub, f"{where}/{i}")

    walk(schema, "#")
    return missing


studies = sorted(glob.glob(os.path.join(root, "studies", "*.json")))
reports = sorted(glob.glob(os.path.join(root, "reports", "**", "report.json"), recursive=True))
n_studies = check(studies, os.path.join(root, "schemas", "study.schema.json"))
n_reports = check(reports, os.path.join(root, "schemas", "report.schema.json"))
for p in undocumented(load(os.path.join(root, "schemas", "study.schema.json"))):
    problems.append(f"schemas/study.schema.json: {p}: no description")
for p in problems:
    print(p)
print(f"jsonschema {jsonschema.__version__ if hasattr(jsonschema, '__version__') else ''}: "
      f"{n_studies} studies, {n_reports} reports, {len(problems)} problems")
sys.exit(1 if problems else 0)
