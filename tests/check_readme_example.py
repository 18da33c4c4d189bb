#!/usr/bin/env python3
"""ctest Readme.CppExampleIsTheBuiltOne: README.md quotes examples/cpp/run_scenario.cpp, the
program Example.RunScenarioFromTheReadme builds and runs, as it is (from its first #include)."""

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
readme = (ROOT / "README.md").read_text()
example = (ROOT / "examples" / "cpp" / "run_scenario.cpp").read_text()
body = example[example.index("#include"):]
if body not in readme:
    sys.exit("README.md does not quote examples/cpp/run_scenario.cpp as it is (from its first "
             "#include): paste the file into the README's C++ example")
print("README.md quotes examples/cpp/run_scenario.cpp")
