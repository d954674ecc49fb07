#!/usr/bin/env python3
"""validate_json.py [--jsonl] SCHEMA FILE...: checks files (or each line of JSON Lines files)
against a JSON Schema (draft 2020-12). Prints one line per problem; exit 1 if any."""
import glob
import json
import os
import sys

import jsonschema
from referencing import Registry, Resource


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
    resources = []
    for other in glob.glob(os.path.join(os.path.dirname(os.path.abspath(args[0])), "*.schema.json")):
        with open(other) as f:
            contents = json.load(f)
        if "$id" in contents:
            resources.append((contents["$id"], Resource.from_contents(contents)))
    validator = jsonschema.Draft202012Validator(schema, registry=Registry().with_resources(resources))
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
