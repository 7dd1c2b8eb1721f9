"""Shared fixtures of the Python module's tests: the CLI binary, real datasets, sample collections.

ctest sets PYTHONPATH to the build tree's python/ folder, PARTSYNTH_BINARY to the built CLI,
PARTSYNTH_DATASETS to ../shared/datasets and PARTSYNTH_SOURCE_DIR to the source tree.
"""
import json
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("PARTSYNTH_SOURCE_DIR",
                                         pathlib.Path(__file__).resolve().parents[2]))
DATASETS = pathlib.Path(os.environ.get("PARTSYNTH_DATASETS", SOURCE_DIR.parent / "shared" / "datasets"))


def binary():
    b = os.environ.get("PARTSYNTH_BINARY", str(SOURCE_DIR / "build" / "apps" / "partsynth" / "partsynth"))
    if not os.access(b, os.X_OK):
        pytest.fail(f"the partsynth binary {b} is missing: build it (PARTSYNTH_BINARY names it)")
    return b


def cli(*args, check=True, cwd=None):
    """Run the CLI quietly; returns the CompletedProcess (stdout, stderr as text)."""
    p = subprocess.run([binary(), "--quiet", *map(str, args)], capture_output=True, text=True, cwd=cwd)
    if check and p.returncode != 0:
        raise AssertionError(f"partsynth {' '.join(map(str, args))} failed ({p.returncode}):\n{p.stderr}")
    return p


def cli_json(*args, cwd=None):
    return json.loads(cli(*args, "--json", cwd=cwd).stdout)


def cli_error(*args):
    """The message of a failing CLI call: its stderr line 'error: MESSAGE' without the prefix."""
    p = cli(*args, check=False)
    assert p.returncode != 0, f"partsynth {' '.join(map(str, args))} succeeded"
    lines = [l for l in p.stderr.splitlines() if l.startswith("error: ")]
    assert lines, p.stderr
    return lines[-1][len("error: "):]


def coseg_chairs():
    d = DATASETS / "coseg-chairs"
    if not (d / "shapes").is_dir():
        pytest.skip(f"real data absent: {d} not found (the COSEG chairs, ../shared/datasets)")
    return d


@pytest.fixture(scope="session")
def sample_chairs(tmp_path_factory):
    """An analyzed database of 60 sample chairs (seed 1), made with the CLI."""
    d = tmp_path_factory.mktemp("chairs")
    cli("sample", "--family", "chairs", "--count", 60, "--seed", 1, "-o", d / "chairs")
    cli("import", d / "chairs", "-o", d / "chairs.psdb")
    cli("analyze", d / "chairs.psdb")
    return d / "chairs.psdb"
