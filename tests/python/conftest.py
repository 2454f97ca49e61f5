"""Shared helpers of the Python tests: the built CLI, its error messages, the bundled data."""

import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

import envlight

CLI = os.environ["ENVLIGHT_CLI"]
SOURCE = pathlib.Path(os.environ["ENVLIGHT_SOURCE_DIR"])
ENVMAPS = SOURCE / "envmaps"


def run_cli(*args, check=True):
    """Runs the envlight CLI; returns the CompletedProcess (text)."""
    r = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True)
    if check and r.returncode != 0:
        raise AssertionError(f"envlight {' '.join(map(str, args))} failed ({r.returncode}):\n{r.stderr}")
    return r


def cli_error(*args):
    """The message the CLI prints for a failing command, without 'envlight: error: '."""
    r = run_cli(*args, check=False)
    assert r.returncode != 0, f"envlight {' '.join(map(str, args))} succeeded"
    line = [l for l in r.stderr.splitlines() if l.startswith("envlight: error: ")][-1]
    return line[len("envlight: error: "):]


def fibonacci_dirs(n):
    """n nearly uniform unit directions (checked in test_sh.py)."""
    return envlight.sh.fibonacci_sphere(n)


def write_dirs(path, dirs):
    path.write_text("".join(f"{x!r} {y!r} {z!r}\n" for x, y, z in dirs))


def read_rgb_lines(text):
    return np.array([[float(v) for v in line.split()] for line in text.splitlines() if line.strip()])


@pytest.fixture(scope="session")
def baked(tmp_path_factory):
    """`envlight bake` of the bundled sky at order 4, no window, no lights: (folder, sh.json)."""
    out = tmp_path_factory.mktemp("bake")
    run_cli("bake", ENVMAPS / "sky.exr", "--order", 4, "--window", "none", "--extract-lights", 0,
            "--normals", 64, "--format", "latlong", "--size", 8, "-q", "-o", out)
    return out, json.loads((out / "sh.json").read_text())
