#!/usr/bin/env python3
"""ctest Layers.IncludesFollowTheLayerOrder: every #include of include/, src/, apps/ and
python/src/ against the layer order written in docs/design.md ("Layer order: a → b → ...").

A file of module M (include/nspg/M/..., src/M/...; apps/ is `apps`, python/src/ is `python`)
may include the public headers of M and of the modules before M in the order, and the private
headers (src/X/...) of M alone; src/util/ is the library's internal toolbox, open to every
module. A violation not in KNOWN fails; so does an entry of KNOWN that no longer happens (the
list only shrinks).
"""

import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SHARED_PRIVATE = {"util"}

# Includes that still run against the order, each with what removes it (the list only
# shrinks; issue 23 emptied it).
KNOWN: set = set()


def layer_order():
    text = (ROOT / "docs" / "design.md").read_text()
    m = re.search(r"^Layer order: (.+)$", text, re.M)
    if not m:
        sys.exit("docs/design.md: no line 'Layer order: a → b → ...'")
    return [x.strip().strip("`") for x in m.group(1).rstrip(".").split("→")]


def module_of(rel: str):
    p = rel.split("/")
    if p[0] == "include" and len(p) > 3:
        return p[2]
    if p[0] == "src" and len(p) > 2:
        return p[1]
    if p[0] == "apps":
        return "apps"
    if p[:2] == ["python", "src"]:
        return "python"
    return None


def main():
    order = layer_order()
    rank = {m: i for i, m in enumerate(order)}
    include = re.compile(r'^\s*#\s*include\s*"([^"]+)"')
    found, errors = set(), []
    files = [f for d in ("include", "src", "apps", "python/src") for f in (ROOT / d).rglob("*")
             if f.suffix in (".hpp", ".cpp", ".hxx", ".h")]
    for f in sorted(files):
        rel = f.relative_to(ROOT).as_posix()
        mod = module_of(rel)
        if mod is None:
            errors.append(f"{rel}: in no module (include/nspg/MODULE/ or src/MODULE/)")
            continue
        if mod not in rank:
            errors.append(f"{rel}: module '{mod}' is not in docs/design.md's layer order")
            continue
        for n, line in enumerate(f.read_text(errors="replace").splitlines(), 1):
            g = include.match(line)
            if not g:
                continue
            target = g.group(1)
            beside = (f.parent / target).resolve()
            if target.startswith("nspg/"):
                tmod, private = module_of("include/" + target), False
            elif (ROOT / "src" / target).is_file():
                tmod, private = module_of("src/" + target), True
            elif beside.is_file() and ROOT in beside.parents:
                where = beside.relative_to(ROOT).as_posix()  # "../robot/x.hpp" and the like
                tmod, private = module_of(where), where.startswith("src/")
                if tmod is None:
                    continue  # generated or data (viewer/dist/*.inc)
            else:
                continue
            if tmod == mod or tmod is None:
                continue
            why = None
            if private and tmod not in SHARED_PRIVATE:
                why = f"the private header of module '{tmod}'"
            elif tmod not in rank:
                why = f"module '{tmod}', which is not in the layer order"
            elif rank[tmod] > rank[mod]:
                why = f"module '{tmod}', which comes after '{mod}' in the layer order"
            if why:
                if (rel, target) in KNOWN:
                    found.add((rel, target))
                else:
                    errors.append(f"{rel}:{n}: includes {target}: {why}")
    for rel, target in sorted(KNOWN - found):
        errors.append(f"{rel} no longer includes {target}: remove it from KNOWN in {__file__}")
    print("layer order:", " → ".join(order))
    print(f"{len(files)} files read, {len(found)} known violations left")
    for e in errors:
        print("error:", e)
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
