#!/usr/bin/env python3
"""Validates JSON files against one of pbound's JSON Schemas (docs/schemas, draft 2020-12).

usage: validate_json.py SCHEMA_DIR SCHEMA_FILE JSON_FILE...

Every schema in SCHEMA_DIR is first checked against the draft 2020-12 metaschema; references
between them ("common.schema.json#/$defs/exact") resolve to the files of SCHEMA_DIR. Prints one
line per violation (file, where in the instance, what) and exits 1 if there is any, 2 when the
validator itself cannot run. Works with python3-jsonschema from Debian 12 (4.10) and newer.
"""
import json
import os
import sys


def describe(error):
    """The violation in one line: for a oneOf/anyOf, the alternative that got deepest into the
    instance before failing, and its own violation."""
    if error.context:
        sub = max(error.context, key=lambda e: len(e.absolute_path))
        where = "/".join(str(p) for p in sub.absolute_path) or "(top)"
        return f"no alternative of {error.validator} matches; the nearest fails at {where}: {describe(sub)}"
    return error.message[:300]


def main(argv):
    if len(argv) < 4:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    try:
        import jsonschema
    except ImportError:
        print("validate_json.py: python3-jsonschema is missing (scripts/install-deps.sh installs it)", file=sys.stderr)
        return 2
    schema_dir, schema_name, files = argv[1], argv[2], argv[3:]
    schemas = {}
    for name in sorted(os.listdir(schema_dir)):
        if name.endswith(".schema.json"):
            with open(os.path.join(schema_dir, name)) as f:
                schemas[name] = json.load(f)
    bad = 0
    for name, schema in schemas.items():
        try:
            jsonschema.Draft202012Validator.check_schema(schema)
        except jsonschema.exceptions.SchemaError as e:
            print(f"{name}: not a valid draft 2020-12 schema: {e.message}")
            bad += 1
    if schema_name not in schemas:
        print(f"validate_json.py: no schema {schema_name} in {schema_dir}", file=sys.stderr)
        return 2
    root = schemas[schema_name]
    try:  # jsonschema >= 4.18
        from referencing import Registry, Resource
        registry = Registry().with_resources((n, Resource.from_contents(s)) for n, s in schemas.items())
        validator = jsonschema.Draft202012Validator(root, registry=registry)
    except ImportError:  # Debian 12's 4.10
        resolver = jsonschema.RefResolver(base_uri=schema_name, referrer=root, store=dict(schemas))
        validator = jsonschema.Draft202012Validator(root, resolver=resolver)
    for path in files:
        with open(path) as f:
            try:
                instance = json.load(f)
            except json.JSONDecodeError as e:
                print(f"{path}: not JSON: {e}")
                bad += 1
                continue
        for error in sorted(validator.iter_errors(instance), key=lambda e: list(e.absolute_path)):
            where = "/".join(str(p) for p in error.absolute_path) or "(top)"
            print(f"{path}: {where}: {describe(error)}")
            bad += 1
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
