#!/usr/bin/python3
"""The include rule of docs/architecture.md, checked on the source tree.

Every module of src/railid has a rank; a file may include only headers of its
own module or of a module of lower rank (so there is no cycle either), and the
libraries that belong to one layer appear in no file below it. identify/ is
the top. Prints each violation as FILE:LINE and exits 1 if there is any.

  tools/check_layers.py [ROOT]      (ROOT: the source tree, default: here)
"""
import os
import re
import sys

# Lowest first: core -> numerics -> model -> engines -> inference -> io ->
# workflows -> identify/.
MODULES = [
    ("core", "core"),
    ("numerics", "numerics"),
    ("params", "model"),
    ("irregularity", "model"),
    ("track", "model"),
    ("vehicle", "model"),
    ("data", "model"),
    ("coupled", "model"),
    ("spectrum", "engines"),
    ("response", "engines"),
    ("fe", "engines"),
    ("identification", "inference"),
    ("design", "inference"),
    ("io", "io"),
    ("distributed", "workflows"),
    ("workflows", "workflows"),
]
RANK = {name: i for i, (name, _) in enumerate(MODULES)}
LAYER = dict(MODULES)
TOP = len(MODULES)  # identify/
# External headers that only some modules may include: pattern -> lowest
# module allowed. ceres/jet.h (header-only derivatives) is allowed anywhere.
RESTRICTED = [
    (re.compile(r"^nlohmann/"), "io"),
    (re.compile(r"^nlopt"), "identification"),
    (re.compile(r"^ceres/(?!jet\.h$)"), "identification"),
    (re.compile(r"^CLI/"), None),  # identify/ only
    (re.compile(r"^mpi\.h$"), "distributed"),
]
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')
STRING = re.compile(r'"(?:[^"\\\n]|\\.)*"')
FLAG = re.compile(r"(?<![\w-])--[a-z][a-z0-9-]*")


def module_of(path):
    parts = path.split("/")
    if parts[0] == "identify":
        return "identify"
    if parts[:2] == ["src", "railid"] and len(parts) > 3:
        return parts[2]
    return None


def rank_of(module):
    return TOP if module == "identify" else RANK.get(module)


def check(root):
    problems = []
    for top in ("src", "identify"):
        for folder, _, files in os.walk(os.path.join(root, top)):
            for name in sorted(files):
                if not name.endswith((".h", ".cc")):
                    continue
                full = os.path.join(folder, name)
                path = os.path.relpath(full, root)
                module = module_of(path)
                if module is None:
                    continue
                own = rank_of(module)
                if own is None:
                    problems.append(f"{path}:1: module '{module}' has no rank "
                                    "in tools/check_layers.py")
                    continue
                with open(full, encoding="utf-8") as f:
                    lines = f.readlines()
                for number, line in enumerate(lines, 1):
                    where = f"{path}:{number}"
                    m = INCLUDE.match(line)
                    if m and m.group(2).startswith("railid/"):
                        target = m.group(2).split("/")
                        if len(target) < 3:
                            continue  # the umbrella header railid/railid.h
                        other = rank_of(target[1])
                        if other is None:
                            problems.append(f"{where}: includes unknown module "
                                            f"'{target[1]}'")
                        elif other > own:
                            problems.append(
                                f"{where}: {module} ({LAYER.get(module, 'identify')}) "
                                f"includes {m.group(2)} from {target[1]} "
                                f"({LAYER.get(target[1], 'identify')}), a layer above")
                    elif m:
                        for pattern, lowest in RESTRICTED:
                            if not pattern.search(m.group(2)):
                                continue
                            allowed = TOP if lowest is None else RANK[lowest]
                            if own < allowed:
                                problems.append(
                                    f"{where}: <{m.group(2)}> below "
                                    f"{lowest or 'identify/'}")
                    if module != "identify" and not line.lstrip().startswith("//"):
                        for literal in STRING.findall(line):
                            flag = FLAG.search(literal)
                            if flag:
                                problems.append(
                                    f"{where}: the library names the "
                                    f"command-line flag {flag.group(0)}")
    return problems


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..")
    problems = check(root)
    for p in problems:
        print(p)
    if problems:
        print(f"check_layers: {len(problems)} violation(s) of the include rule "
              "(docs/architecture.md)", file=sys.stderr)
        return 1
    print("check_layers: every include points down", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
