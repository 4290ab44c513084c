#!/usr/bin/python3
"""Case files against vibreport's JSON Schema, with a standard validator.

usage: schema-check.py validate SCHEMA FILE...   one line a file: "ok FILE"
                                                 or "invalid FILE: PATH: why"
       schema-check.py keys SCHEMA FILE...       the schema's key paths no
                                                 FILE uses, one a line
                                                 (masses.name for masses[].name)
       schema-check.py results SCHEMA JSON...    results.json files, as validate
       schema-check.py paths SCHEMA              the schema's key paths
       schema-check.py meta SCHEMA               check SCHEMA against the
                                                 draft 2020-12 metaschema

The YAML is read as vibreport reads it (libyaml, YAML 1.2 core scalars):
1e5 is a number, yes and 2026-12-15 are text, only true/false are booleans.
PyYAML's own resolvers are YAML 1.1's, so they are replaced here.
"""
import json
import re
import sys

import jsonschema
import yaml


class CoreLoader(yaml.SafeLoader):
    pass


CoreLoader.yaml_implicit_resolvers = {}
for tag, pattern, first in [
    ("tag:yaml.org,2002:null", r"^(?:~|null|Null|NULL|)$", ["~", "n", "N", ""]),
    ("tag:yaml.org,2002:bool", r"^(?:true|false)$", list("tf")),
    ("tag:yaml.org,2002:int", r"^[-+]?[0-9]+$", list("-+0123456789")),
    ("tag:yaml.org,2002:float", r"^[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?$",
     list("-+.0123456789")),
]:
    CoreLoader.add_implicit_resolver(tag, re.compile(pattern), first)


def float_core(loader, node):
    return float(loader.construct_scalar(node))


CoreLoader.add_constructor("tag:yaml.org,2002:float", float_core)


def load(path):
    with open(path, encoding="utf-8") as f:
        return yaml.load(f, Loader=CoreLoader)


def validate(schema, files):
    v = jsonschema.Draft202012Validator(schema)
    for path in files:
        try:
            doc = load(path)
        except Exception as e:  # noqa: BLE001 (any unreadable file is "invalid")
            print(f"invalid {path}: (document): {str(e).splitlines()[0]}")
            continue
        errors = sorted(v.iter_errors(doc), key=lambda e: list(e.absolute_path))
        if not errors:
            print(f"ok {path}")
        else:
            e = errors[0]
            where = "/".join(str(p) for p in e.absolute_path) or "(top)"
            print(f"invalid {path}: {where}: {e.message[:160]}")


def schema_paths(node, prefix, out):
    """Key paths of the schema: masses.name, excitation.base.springs (a list's
    items and a mapping's alternatives share their parent's path)."""
    if not isinstance(node, dict):
        return
    for key, sub in node.get("properties", {}).items():
        path = f"{prefix}.{key}" if prefix else key
        out.add(path)
        schema_paths(sub, path, out)
    if "items" in node:
        schema_paths(node["items"], prefix, out)
    for alt in node.get("anyOf", []):
        schema_paths(alt, prefix, out)
    if isinstance(node.get("additionalProperties"), dict):
        schema_paths(node["additionalProperties"], prefix + ".MASS", out)


def doc_paths(node, prefix, out, schema_known):
    if isinstance(node, dict):
        for key, sub in node.items():
            path = f"{prefix}.{key}" if prefix else key
            if path not in schema_known and prefix + ".MASS" in schema_known:
                path = prefix + ".MASS"  # a mapping of mass names
            out.add(path)
            doc_paths(sub, path, out, schema_known)
    elif isinstance(node, list):
        for item in node:
            doc_paths(item, prefix, out, schema_known)


def unused_keys(schema, files):
    known = set()
    schema_paths(schema, "", known)
    used = set()
    for path in files:
        doc_paths(load(path), "", used, known)
    for p in sorted(known - used):
        print(p)


def main():
    what, schema_path, files = sys.argv[1], sys.argv[2], sys.argv[3:]
    with open(schema_path, encoding="utf-8") as f:
        schema = json.load(f)
    if what == "meta":
        jsonschema.Draft202012Validator.check_schema(schema)
        print("ok")
    elif what == "validate":
        validate(schema, files)
    elif what == "keys":
        unused_keys(schema, files)
    elif what == "results":
        v = jsonschema.Draft202012Validator(schema)
        for path in files:
            with open(path, encoding="utf-8") as f:
                errors = list(v.iter_errors(json.load(f)))
            if errors:
                e = errors[0]
                where = "/".join(str(p) for p in e.absolute_path) or "(top)"
                print(f"invalid {path}: {where}: {e.message[:160]}")
            else:
                print(f"ok {path}")
    elif what == "paths":
        known = set()
        schema_paths(schema, "", known)
        print("\n".join(sorted(known)))
    else:
        sys.exit(f"schema-check.py: unknown command {what}")


main()
