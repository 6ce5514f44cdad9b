"""Fixtures: the mapsim binary the package was built beside, and a ci dataset made once per session."""
import os
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def mapsim_binary():
    """MAPSIM_BINARY, or the binary of ${MAPSIM_BUILD_DIR:-build}."""
    binary = Path(os.environ.get("MAPSIM_BINARY") or REPO / os.environ.get("MAPSIM_BUILD_DIR", "build") /
                  "apps/mapsim/mapsim")
    if not binary.is_file():
        pytest.fail(f"{binary}: no mapsim binary (build it, or set MAPSIM_BINARY)")
    return binary


def run_mapsim(binary, *args, cwd=None):
    return subprocess.run([str(binary), *map(str, args)], cwd=cwd, capture_output=True, text=True)


@pytest.fixture(scope="session")
def ci_dataset(mapsim_binary, tmp_path_factory):
    """`mapsim generate --preset ci --case mrms`: 6 agents, a few frames in every split."""
    out = tmp_path_factory.mktemp("ci") / "mrms"
    result = run_mapsim(mapsim_binary, "generate", "--preset", "ci", "--case", "mrms", "--quiet", "--out", out)
    assert result.returncode == 0, result.stderr
    return out
