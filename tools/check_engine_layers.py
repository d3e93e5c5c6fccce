#!/usr/bin/env python3
"""Check that the engine's folders include only what docs/design.md ("Reading the engine") allows.

    tools/check_engine_layers.py [SOURCE_DIR]

Every `#include "..."` of native/src/<folder>/ and of the public headers is mapped to a folder:
"measure/aabb_tree.h" to measure/, "spheremesh/X.h" to the folder that holds X.cpp (errors.h and
option_limits.h, which have none, to core/). An include from a folder outside its allowed list
is printed and the exit status is 1.
"""
import pathlib
import re
import sys

ALLOWED = {
    "core": set(),
    "simd": set(),
    "io": {"core", "simplify"},
    "simplify": {"core", "simd"},
    "measure": {"core"},
    "fit": {"core", "simplify", "measure"},
    "rig": {"core", "simplify", "measure", "simd"},
    "baseline": {"core"},
}
HEADER_ONLY = {"errors": "core", "option_limits": "core"}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.MULTILINE)


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parents[1])
    src, public = root / "native" / "src", root / "native" / "include" / "spheremesh"
    folders = {path.name for path in src.iterdir() if path.is_dir()}
    if folders != set(ALLOWED):
        print(f"native/src has folders {sorted(folders)}, the rules know {sorted(ALLOWED)}")
        return 1
    home = dict(HEADER_ONLY)  # public header stem -> folder
    for source in src.glob("*/*.cpp"):
        home.setdefault(source.stem, source.parent.name)
    problems = []

    def check(path, folder):
        for name in INCLUDE.findall(path.read_text()):
            if name.startswith("spheremesh/"):
                stem = pathlib.PurePosixPath(name).stem
                if stem not in home:
                    problems.append(f"{path.relative_to(root)}: {name} has no folder (no {stem}.cpp)")
                    continue
                target = home[stem]
            elif "/" in name and name.split("/")[0] in folders:
                target = name.split("/")[0]
            else:
                continue  # the file's own folder or a test helper
            if target != folder and target not in ALLOWED[folder]:
                problems.append(f"{path.relative_to(root)}: includes {name} ({target}/), "
                                f"but {folder}/ may include only {sorted(ALLOWED[folder]) or 'nothing'}")

    for path in sorted(src.glob("*/*")):
        if path.suffix in (".h", ".cpp", ".inl"):
            check(path, path.parent.name)
    for path in sorted(public.glob("*.h")):
        if path.stem not in home:
            problems.append(f"{path.relative_to(root)}: no folder holds {path.stem}.cpp")
            continue
        check(path, home[path.stem])
    for problem in problems:
        print(problem)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
