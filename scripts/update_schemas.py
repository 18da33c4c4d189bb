#!/usr/bin/env python3
"""Writes the records' JSON Schemas (`nspg schema RECORD`, from the library's one description
of each record, nspg/io/schema.hpp) into docs/scenario.schema.json and docs/result.schema.json.

  python3 scripts/update_schemas.py build/nspg          # rewrite the shipped files
  python3 scripts/update_schemas.py build/nspg --check  # exit 1 if they are not current

A record's keys, types, limits, documentation and required keys are generated; what a file adds
around them (the rules between keys, such as a surface contact's half_size) is kept. A record
the library describes in part (the planner: its keys of one value each; a posture and a
transition: all but their nested lists) has those keys' properties generated and the rest of the
object kept.
"""
import argparse
import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
GENERATED = ("description", "type", "additionalProperties", "required", "properties")
# file, where the record sits in it, the record
TARGETS = [
    ("docs/scenario.schema.json", ("$defs", "parameters"), "parameters"),
    ("docs/scenario.schema.json", ("$defs", "contact"), "contact"),
    ("docs/result.schema.json", ("properties", "parameters"), "parameters-result"),
    ("docs/result.schema.json", ("$defs", "contact"), "contact-result"),
    ("docs/result.schema.json", ("properties", "stats"), "stats"),
    ("docs/result.schema.json", ("properties", "planner", "properties", "calls"), "stats"),
    ("docs/result.schema.json", ("$defs", "clearance"), "clearance"),
    ("docs/result.schema.json",
     ("properties", "planner", "properties", "runs", "items", "properties", "tree", "items"),
     "plan-tree-state"),
]
PARTIAL = [
    ("docs/result.schema.json", ("properties", "planner", "properties", "runs", "items"), "planner-run"),
    ("docs/scenario.schema.json", ("$defs", "planner"), "planner"),
    ("docs/result.schema.json", ("$defs", "posture"), "posture"),
    ("docs/result.schema.json", ("properties", "transitions", "properties", "segments", "items"), "transition"),
]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("nspg", help="the nspg program")
    ap.add_argument("--check", action="store_true", help="only check that the files are current")
    a = ap.parse_args()
    files, stale = {}, []
    for name, where, record in TARGETS + PARTIAL:
        doc = files.setdefault(name, json.loads((ROOT / name).read_text(encoding="utf-8")))
        node = doc
        for k in where:
            node = node[k]
        out = subprocess.run([a.nspg, "schema", record], capture_output=True, text=True)
        if out.returncode != 0:
            sys.exit(f"{a.nspg} schema {record}: exit {out.returncode}\n{out.stderr}")
        generated = json.loads(out.stdout)
        if (name, where, record) in PARTIAL:
            new = json.loads(json.dumps(node))
            new.setdefault("properties", {}).update(generated["properties"])
        else:
            new = {k: generated[k] for k in GENERATED if k in generated}
            new.update({k: v for k, v in node.items() if k not in GENERATED})
        if new != node:
            stale.append(f"{name}: {'.'.join(where)} is not `nspg schema {record}`")
        node.clear()
        node.update(new)
    if a.check:
        for s in stale:
            print(s)
        if stale:
            print("run: python3 scripts/update_schemas.py build/nspg")
        sys.exit(1 if stale else 0)
    for name, doc in files.items():
        (ROOT / name).write_text(json.dumps(doc, indent=2, ensure_ascii=False) + "\n", encoding="utf-8")
        print(f"wrote {name}")


if __name__ == "__main__":
    main()
