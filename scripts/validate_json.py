#!/usr/bin/env python3
"""Validates JSON files (or YAML files: .yaml / .yml) against a JSON Schema (draft 2020-12).

  .venv/bin/python scripts/validate_json.py docs/scenario.schema.json scenarios/*.yaml
  .venv/bin/python scripts/validate_json.py docs/result.schema.json out/result.json

Prints `FILE: ok`, or `FILE: PATH: message` for each error (PATH a JSON path, `$` the root).
Exits 1 if any file is invalid or unreadable, 2 on a bad command line or schema.
"""
import json
import re
import sys

import jsonschema
import yaml


class Loader(yaml.SafeLoader):
    """YAML 1.1 reads 1e-5 (no dot) as a string; nspg's reader (YAML 1.2) as a number."""


Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?$|^[-+]?\.(inf|Inf|INF)$|^\.(nan|NaN|NAN)$"),
    list("-+0123456789."))


def load(path):
    with open(path, encoding="utf-8") as f:
        if path.endswith((".yaml", ".yml")):
            return yaml.load(f, Loader=Loader)
        return json.load(f)


def main(argv):
    if len(argv) < 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    try:
        schema = load(argv[1])
        cls = jsonschema.validators.validator_for(schema, default=jsonschema.Draft202012Validator)
        cls.check_schema(schema)
    except (OSError, ValueError, yaml.YAMLError, jsonschema.SchemaError) as e:
        print(f"{argv[1]}: bad schema: {e}", file=sys.stderr)
        return 2
    validator = cls(schema, format_checker=cls.FORMAT_CHECKER)
    failed = False
    for path in argv[2:]:
        try:
            doc = load(path)
        except (OSError, ValueError, yaml.YAMLError) as e:
            print(f"{path}: cannot read: {e}")
            failed = True
            continue
        errors = sorted(validator.iter_errors(doc), key=lambda e: list(map(str, e.absolute_path)))
        for e in errors:
            while e.context:  # a oneOf / anyOf: the alternative that came closest
                e = jsonschema.exceptions.best_match(e.context)
            why = e.schema.get("description") if e.validator == "not" else None
            print(f"{path}: {e.json_path}: {why or e.message}")
        if not errors:
            print(f"{path}: ok")
        failed = failed or bool(errors)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
