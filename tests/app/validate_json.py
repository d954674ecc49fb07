#!/usr/bin/env python3
"""validate_json.py [--jsonl] SCHEMA FILE...: checks files (or each line of JSON Lines files)
against a JSON Schema (draft 2020-12). Prints one line per problem; exit 1 if any."""
import glob
import json
import os
import sys

import jsonschema


def inline_defs(schema, store):
    """`schema` with every "ID#/$defs/NAME" reference to another schema of `store` turned into
    "#/$defs/NAME", and that schema's $defs copied in."""
    defs = dict(schema.get("$defs", {}))

    def rewrite(node):
        if isinstance(node, dict):
            ref = node.get("$ref")
            if isinstance(ref, str) and "#" in ref and ref.split("#", 1)[0] in store:
                uri, fragment = ref.split("#", 1)
                for name, definition in store[uri].get("$defs", {}).items():
                    if name not in defs:
                        # Copied definitions may refer to a third schema: rewritten too.
                        defs[name] = None
                        defs[name] = rewrite(definition)
                node = dict(node, **{"$ref": "#" + fragment})
            return {key: rewrite(value) for key, value in node.items()}
        if isinstance(node, list):
            return [rewrite(value) for value in node]
        return node

    inlined = rewrite(schema)
    inlined["$defs"] = defs
    return inlined


def main(argv):
    jsonl = "--jsonl" in argv
    args = [a for a in argv if a != "--jsonl"]
    if len(args) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    with open(args[0]) as f:
        schema = json.load(f)
    jsonschema.Draft202012Validator.check_schema(schema)
    # Schemas refer to each other by $id (e.g. anchors → run-report's anchor): register the
    # schemas next to this one.
    store = {}
    for other in glob.glob(os.path.join(os.path.dirname(os.path.abspath(args[0])), "*.schema.json")):
        with open(other) as f:
            contents = json.load(f)
        if "$id" in contents:
            store[contents["$id"]] = contents
    try:  # jsonschema >= 4.18
        from referencing import Registry, Resource
        registry = Registry().with_resources(
            (uri, Resource.from_contents(contents)) for uri, contents in store.items())
        validator = jsonschema.Draft202012Validator(schema, registry=registry)
    except ImportError:  # Debian 12's jsonschema 4.10 cannot resolve "anchorlab:" ids: inline
        validator = jsonschema.Draft202012Validator(inline_defs(schema, store))
    problems = 0
    for path in args[1:]:
        with open(path) as f:
            documents = []
            if jsonl:
                for number, line in enumerate(f, 1):
                    if line.strip() and not line.lstrip().startswith("#"):
                        documents.append(("%s:%d" % (path, number), json.loads(line)))
            else:
                documents.append((path, json.load(f)))
        for where, document in documents:
            for error in validator.iter_errors(document):
                problems += 1
                print("%s: %s: %s" % (where, "/".join(map(str, error.absolute_path)), error.message))
        print("%s: %d document(s) checked" % (path, len(documents)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
