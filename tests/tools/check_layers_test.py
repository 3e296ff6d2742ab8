#!/usr/bin/python3
"""tools/check_layers.py passes on the source tree and fails, naming the file
and line, on each kind of violation planted in a copy of a small tree."""
import os
import subprocess
import sys
import tempfile

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
CHECK = os.path.join(ROOT, "tools", "check_layers.py")


def run(root):
    return subprocess.run([sys.executable, CHECK, root], capture_output=True,
                          text=True)


def plant(files):
    root = tempfile.mkdtemp(prefix="check_layers_")
    for path, text in files.items():
        full = os.path.join(root, path)
        os.makedirs(os.path.dirname(full), exist_ok=True)
        with open(full, "w", encoding="utf-8") as f:
            f.write(text)
    return root


def expect(name, files, code, needle):
    result = run(plant(files))
    ok = result.returncode == code and needle in result.stdout
    print(("ok   " if ok else "FAIL ") + name)
    if not ok:
        print(result.stdout + result.stderr)
    return ok


GOOD = {
    "src/railid/core/check.h": "#include <string>\n",
    "src/railid/params/parameters.h": '#include "railid/core/check.h"\n',
    "src/railid/io/params_json.h":
        '#include <nlohmann/json.hpp>\n#include "railid/params/parameters.h"\n',
    "identify/main.cc":
        '#include <CLI/CLI.hpp>\n#include "railid/io/params_json.h"\n'
        'const char* k = "--params";\n',
}


def main():
    results = []
    tree = run(ROOT)
    print(("ok   " if tree.returncode == 0 else "FAIL ") + "the source tree")
    if tree.returncode != 0:
        print(tree.stdout + tree.stderr)
    results.append(tree.returncode == 0)
    results.append(expect("a tree that keeps the rule", GOOD, 0, ""))
    results.append(expect(
        "an upward include (core includes io)",
        dict(GOOD, **{"src/railid/core/format.h":
                      '#include "railid/io/params_json.h"\n'}),
        1, "src/railid/core/format.h:1: core (core) includes "
           "railid/io/params_json.h from io (io), a layer above"))
    results.append(expect(
        "a cycle between two modules (params <-> track)",
        dict(GOOD, **{"src/railid/track/green.h":
                      '#include "railid/params/parameters.h"\n',
                      "src/railid/params/table.h":
                      '#include "railid/track/green.h"\n'}),
        1, "src/railid/params/table.h:1: params (model) includes "
           "railid/track/green.h from track (model), a layer above"))
    results.append(expect(
        "JSON below io",
        dict(GOOD, **{"src/railid/spectrum/spectrum.h":
                      "#include <nlohmann/json.hpp>\n"}),
        1, "src/railid/spectrum/spectrum.h:1: <nlohmann/json.hpp> below io"))
    results.append(expect(
        "NLopt below inference",
        dict(GOOD, **{"src/railid/response/frf.cc": "#include <nlopt.hpp>\n"}),
        1, "src/railid/response/frf.cc:1: <nlopt.hpp> below identification"))
    results.append(expect(
        "a command-line flag in the library",
        dict(GOOD, **{"src/railid/params/parameters.cc":
                      'const char* w = "use --free s";\n'}),
        1, "src/railid/params/parameters.cc:1: the library names the "
           "command-line flag --free"))
    results.append(expect(
        "a module with no rank",
        dict(GOOD, **{"src/railid/gadgets/x.h": "\n"}),
        1, "module 'gadgets' has no rank"))
    passed = sum(results)
    print(f"{passed} passed, {len(results) - passed} failed")
    return 0 if passed == len(results) else 1


if __name__ == "__main__":
    sys.exit(main())
