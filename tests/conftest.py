"""Shared test setup: an isolated engine cache per test session."""

import pytest


@pytest.fixture(autouse=True, scope="session")
def _isolated_cache(tmp_path_factory):
    import os

    path = tmp_path_factory.mktemp("chapman-cache")
    old = os.environ.get("CHAPMAN_CACHE")
    os.environ["CHAPMAN_CACHE"] = str(path)
    yield path
    if old is None:
        os.environ.pop("CHAPMAN_CACHE", None)
    else:
        os.environ["CHAPMAN_CACHE"] = old
