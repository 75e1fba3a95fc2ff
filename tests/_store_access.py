"""How the language tests reach a built store: the store helper's session fixtures.

``wordnet_store`` / ``conceptnet_store`` (tests/conftest.py) are used when they
exist; ``HTASK_TEST_WORDNET_STORE`` / ``HTASK_TEST_CONCEPTNET_STORE`` name an
already built store directory instead (handy while developing).  Otherwise the
test is skipped, never failed.
"""

from __future__ import annotations

import os

import pytest


def store_location(request: pytest.FixtureRequest, kind: str) -> str:
    env = os.environ.get(f"HTASK_TEST_{kind.upper()}_STORE")
    if env:
        return env
    try:
        value = request.getfixturevalue(f"{kind}_store")
    except pytest.FixtureLookupError:
        pytest.skip(f"no {kind}_store fixture and HTASK_TEST_{kind.upper()}_STORE unset")
    for attr in ("location", "path", "store_dir"):
        if hasattr(value, attr):
            return str(getattr(value, attr))
    return str(value)
