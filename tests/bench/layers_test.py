#!/usr/bin/env python3
"""The rooms of bench/ are layered: a file includes its own layer or lower ones only.

    python3 tests/bench/layers_test.py [SOURCE_DIR]

Reads every `#include "bench/..."` in bench/ and controllers/ and fails, naming file:line, for
an include of a higher layer (controllers/ includes nothing of bench/), and for a folder of
bench/ that is in no layer, so that a new room is placed on purpose. Also fails for a process
started anywhere but in SPAWNERS: libraries do not fork, the CLI runs programs through
bench/io/subprocess.h. Exit 0 when clean.
"""

import pathlib
import re
import sys

# Lowest first. A folder is one room; the rooms on one line are one layer, and may include each
# other. bench/version.h (generated from bench/version.h.in) is a constant the lowest layer has.
LAYERS = [
    ["io", "version.h"],
    ["plant", "sensors", "metrics"],
    ["scenario"],
    ["catalog", "plugin"],
    ["runner"],
    ["tuning", "campaign", "identify", "sensitivity", "report", "render"],
    ["cli"],
]

# Known violations, allowed until they are fixed; each is (including file, included file). An
# entry that no longer occurs fails the test too: delete it then.
ALLOWED = set()  # (file, included) pairs let through while a move is under way; none now

# The files that may start a process: the one helper, and the video stream, which feeds ffmpeg
# frames through a pipe while it renders. And two that fork without exec, to contain a control
# law that may crash, exit or hang (other people's code): the runs' isolation, and the
# conformance checks that must survive the law they check.
SPAWNERS = {"bench/io/subprocess.cc", "bench/render/video.cc", "bench/runner/isolation.cc",
            "controllers/conformance/conformance.cc"}

SPAWN = re.compile(r"(?<![\w.])(?:::|std::)?"
                   r"(?:fork|vfork|posix_spawnp?|exec[lv]p?e?|system|popen)\s*\(")
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]((?:bench|controllers)/[^">]+)[">]')
SOURCES = {".h", ".cc", ".hpp", ".cpp", ".in"}


def room(path):
    """The room of a repository path: 'controllers', or the folder (or root file) in bench/."""
    parts = pathlib.PurePosixPath(path).parts
    if parts[0] == "controllers":
        return "controllers"
    return parts[1] if len(parts) > 1 else None


def main():
    source_dir = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".").resolve()
    layer_of = {name: level for level, names in enumerate(LAYERS) for name in names}
    layer_of["controllers"] = -1  # below bench/: includes nothing of it
    errors = []
    seen_allowed = set()

    for entry in sorted((source_dir / "bench").iterdir()):
        name = entry.name
        if entry.is_dir() and name not in layer_of:
            errors.append(f"bench/{name}/: a folder in no layer; add it to LAYERS in {__file__}")

    files = [p for top in ("bench", "controllers") for p in sorted((source_dir / top).rglob("*"))
             if p.is_file() and p.suffix in SOURCES]
    for path in files:
        relative = path.relative_to(source_dir).as_posix()
        including = room(relative)
        if including == "version.h.in":
            including = "version.h"
        if including not in layer_of:
            continue  # a folder in no layer: reported above
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1):
            code = line.split("//", 1)[0]
            if relative not in SPAWNERS and SPAWN.search(code):
                errors.append(f"{relative}:{number}: starts a process; run it through "
                              f"bench/io/subprocess.h, from bench/cli/")
            match = INCLUDE.match(line)
            if not match:
                continue
            target = match.group(1)
            if target.startswith("controllers/"):
                continue  # the lowest library: everyone may include it
            included = room(target)
            if (relative, target) in ALLOWED:
                seen_allowed.add((relative, target))
                continue
            if included not in layer_of:
                errors.append(f"{relative}:{number}: includes {target}, of a folder in no layer")
            elif layer_of[included] > layer_of[including]:
                errors.append(f"{relative}:{number}: includes {target}: bench/{included} is a "
                              f"higher layer than {including_name(including)}")

    for relative, target in sorted(ALLOWED - seen_allowed):
        errors.append(f"{relative}: no longer includes {target}; delete that entry of ALLOWED "
                      f"in {__file__}")

    for error in errors:
        print(error, file=sys.stderr)
    checked = len(files)
    if errors:
        print(f"{len(errors)} layering error(s) in {checked} files", file=sys.stderr)
        return 1
    print(f"{checked} files include only their own layer or lower ones "
          f"({len(seen_allowed)} allowed exception(s))")
    return 0


def including_name(name):
    return "controllers/" if name == "controllers" else f"bench/{name}"


if __name__ == "__main__":
    sys.exit(main())
