import os
import subprocess

import numpy as np
import pytest

import raptor

SOURCE = os.environ.get("RAPTOR_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BUILD = os.environ.get("RAPTOR_BUILD_DIR", os.path.join(SOURCE, "build"))
ROBOTS = os.path.join(SOURCE, "Robots")
GEN3 = os.path.join(ROBOTS, "kinova-gen3", "gen3.urdf")
PANDA_MIMIC = os.path.join(ROBOTS, "franka-panda", "panda_mimic.urdf")


@pytest.fixture(scope="session")
def gen3():
    return raptor.Model.from_urdf(GEN3)


@pytest.fixture(scope="session")
def panda_mimic():
    return raptor.Model.from_urdf(PANDA_MIMIC)


def central_difference(f, x, h=1e-6):
    """Jacobian of f at x by central differences: out[..., k] = (f(x + h e_k) - f(x - h e_k)) / 2h."""
    x = np.asarray(x, dtype=float)
    columns = []
    for k in range(x.size):
        e = np.zeros_like(x)
        e[k] = h
        columns.append((np.asarray(f(x + e)) - np.asarray(f(x - e))) / (2 * h))
    return np.stack(columns, axis=-1)


def relative_error(a, b):
    return np.max(np.abs(a - b)) / max(1.0, np.max(np.abs(b)))


def run(*args, **kwargs):
    return subprocess.run(list(args), capture_output=True, text=True, check=True, **kwargs).stdout
