"""Optional test dependencies: skipped where missing, except in CI
(``AEROPOLY_REQUIRE_ALL=1``), where a missing one fails the run instead of
skipping tests silently."""

import importlib
import os

import pytest


def need(module: str):
    """The module, or a skip of the tests that need it (an ImportError in CI)."""
    if os.environ.get("AEROPOLY_REQUIRE_ALL") == "1":
        return importlib.import_module(module)
    return pytest.importorskip(module)
