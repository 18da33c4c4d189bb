#!/usr/bin/env python3
"""Fails when a test was skipped that tests/allowed_skips.txt does not allow.

    tests/check_skips.py JUNIT.xml BUILD

JUNIT.xml is ctest's --output-junit file; BUILD is `release` or `sanitize`. Prints every skip
with ctest's reason, then exits 1 if one is not allowed (or the file holds no test at all).
"""
import fnmatch
import os
import sys
import xml.etree.ElementTree as ET


def allowed_patterns(build):
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "allowed_skips.txt")
    out = []
    with open(path) as f:
        for n, line in enumerate(f, 1):
            line = line.split("#", 1)[0].strip()
            if not line:
                continue
            parts = line.split()
            if len(parts) != 2 or parts[0] not in ("release", "sanitize"):
                sys.exit(f"{path}:{n}: expected 'release|sanitize GLOB', got {line!r}")
            if parts[0] == build:
                out.append(parts[1])
    return out


def main():
    if len(sys.argv) != 3 or sys.argv[2] not in ("release", "sanitize"):
        sys.exit(__doc__)
    junit, build = sys.argv[1], sys.argv[2]
    try:
        root = ET.parse(junit).getroot()
    except (OSError, ET.ParseError) as e:
        sys.exit(f"{junit}: cannot read ctest's JUnit output: {e}")
    cases = root.iter("testcase")
    patterns = allowed_patterns(build)
    total, skipped, refused = 0, [], []
    for case in cases:
        total += 1
        skip = case.find("skipped")
        if skip is None and case.get("status") not in ("skipped", "notrun", "disabled"):
            continue
        name = case.get("name", "?")
        why = (skip.get("message") if skip is not None else None) or case.get("status", "")
        skipped.append(name)
        ok = any(fnmatch.fnmatchcase(name, p) for p in patterns)
        print(f"skipped ({'allowed' if ok else 'NOT ALLOWED'}): {name}: {why}")
        if not ok:
            refused.append(name)
    if total == 0:
        sys.exit(f"{junit}: no test case in it")
    print(f"{total} tests, {len(skipped)} skipped, {len(refused)} not allowed "
          f"(tests/allowed_skips.txt, build '{build}')")
    return 1 if refused else 0


if __name__ == "__main__":
    sys.exit(main())
