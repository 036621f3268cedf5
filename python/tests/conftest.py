"""Shared paths: the repository's scenes, found from this file."""

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture
def scene():
    """The path of a repository file, as a string."""
    return lambda relative: str(ROOT / relative)
