"""`cmake --install` puts the reader where the one Python finds it (python/README.md)."""

import os
import pathlib
import subprocess

import pytest

from conftest import SOURCE, environment, run

pytestmark = pytest.mark.install


def python():
    """The one Python, as scripts/python.sh chooses it."""
    return run(["bash", SOURCE / "scripts" / "python.sh", "-c",
                "import sys; print(sys.executable)"]).stdout.strip()


def python_path(executable):
    """sys.path of `executable` without PYTHONPATH: where it finds packages by itself."""
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    out = run([executable, "-c", "import sys; print('\\n'.join(sys.path))"], env=env).stdout
    return [p for p in out.splitlines() if p]


def install(tmp_path, prefix, destdir=None):
    env = dict(os.environ)
    if destdir is not None:
        env["DESTDIR"] = str(destdir)
    run(["cmake", "--install", environment("EODBENCH_BUILD_DIR"), "--prefix", prefix], env=env)
    root = pathlib.Path(str(destdir) + str(prefix)) if destdir is not None else pathlib.Path(prefix)
    found = sorted(root.glob("lib/python3*/*-packages/eodbench/__init__.py"))
    assert len(found) == 1, found
    package = found[0].parent
    assert sorted(p.name for p in package.iterdir()) == sorted(
        p.name for p in (SOURCE / "python" / "eodbench").glob("*.py"))
    return package.parent, package.parent.relative_to(root)


def reads_from(directory, executable, cwd):
    """The reader imported from `directory` alone reads the committed tables."""
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(directory)
    out = run([executable, "-c",
               "import eodbench, sys; t = eodbench.read_tables(sys.argv[1]); "
               "print(eodbench.__file__); print(len(t))",
               SOURCE / "reports" / "tables.json"], env=env, cwd=cwd).stdout.split()
    assert out[0] == str(directory / "eodbench" / "__init__.py")
    assert int(out[1]) > 0


@pytest.mark.parametrize("prefix", ["/usr/local", "/usr"])
def test_under_usr_and_usr_local_debians_python_finds_it(tmp_path, prefix):
    executable = python()
    directory, relative = install(tmp_path, prefix, destdir=tmp_path / "destdir")
    # Installed for real (no DESTDIR), this folder is on the Python's own path.
    assert str(pathlib.Path(prefix) / relative) in python_path(executable), relative
    reads_from(directory, executable, cwd=tmp_path)


def test_another_prefix_documents_its_pythonpath(tmp_path):
    executable = python()
    directory, relative = install(tmp_path, tmp_path / "prefix")
    version = subprocess.run([executable, "-c", "import sys; print('%d.%d' % sys.version_info[:2])"],
                             capture_output=True, text=True, check=True).stdout.strip()
    assert str(relative) == f"lib/python{version}/site-packages"
    reads_from(directory, executable, cwd=tmp_path)
