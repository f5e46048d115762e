"""The control laws as eodbench's catalog describes them: `eodbench --list-laws --json`.

The figure scripts take each law's label, colour and part in the paper from here, so that a
law (a built-in or a plugin's) is described once, in C++, and drawn the same way everywhere.
"""
import json
import os
import shutil
import subprocess


class LawsError(Exception):
    """The laws could not be read: one line naming the file or program and what was wrong."""


def eodbench_binary():
    """$EODBENCH, else the build beside these scripts (build/bench/eodbench), else `eodbench` on
    PATH (an installed package)."""
    if os.environ.get("EODBENCH"):
        return os.environ["EODBENCH"]
    built = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "bench",
                         "eodbench")
    if os.access(built, os.X_OK):
        return os.path.normpath(built)
    found = shutil.which("eodbench")
    if found is None:
        raise LawsError("eodbench not found (set EODBENCH, build it, or pass --laws FILE written "
                        "by `eodbench --list-laws --json`)")
    return found


def read_laws(path=None):
    """The catalog's laws, in report order: a list of {"name", "label", "colour" (None: none),
    "paper" ("baseline", "proposed" or "none"), ...}. From `path` if given, else from running
    eodbench. LawsError if it cannot be read or is not that shape."""
    if path is not None:
        source = path
        try:
            with open(path, encoding="utf-8") as handle:
                text = handle.read()
        except OSError as error:
            raise LawsError(f"{path}: cannot read it: {error.strerror}") from error
    else:
        binary = eodbench_binary()
        source = f"{binary} --list-laws --json"
        try:
            done = subprocess.run([binary, "--list-laws", "--json"], capture_output=True,
                                  text=True, check=False)
        except OSError as error:
            raise LawsError(f"{binary}: cannot run it: {error.strerror}") from error
        if done.returncode != 0:
            raise LawsError(f"{source}: exit {done.returncode}: {done.stderr.strip()}")
        text = done.stdout
    try:
        laws = json.loads(text)["laws"]
    except (ValueError, KeyError, TypeError) as error:
        raise LawsError(f"{source}: expected {{\"laws\": [...]}} as `eodbench --list-laws "
                        f"--json` writes it ({error})") from error
    for k, law in enumerate(laws):
        for key in ("name", "label", "colour", "paper"):
            if not isinstance(law, dict) or key not in law:
                raise LawsError(f"{source}: laws[{k}]: expected a \"{key}\"")
    return laws
