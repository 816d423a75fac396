"""Placement of the tests on pytest-xdist's worker processes (``-n 2 --dist loadgroup``, set in
``pyproject.toml``).

Most of the suite's time is numba compiling the step loops, one core per process, and each
worker process compiles what its own tests need (the on-disk cache only helps a worker that
comes later). So every test file runs whole on one worker, and files that compile the same
loops share a group: the articulated files all compile the plain train loop once per number
of units (three units, four, ...) and the generic one; run on two workers they compiled each
of them twice at the same time.
"""

from __future__ import annotations

from pathlib import Path

import pytest

#: test-file name prefixes whose files run on one worker together
_SHARED = ("test_articulated_",)


def _group(path: Path) -> str:
    for prefix in _SHARED:
        if path.name.startswith(prefix):
            return prefix.rstrip("_")
    return path.relative_to(Path(__file__).parent).as_posix()


@pytest.hookimpl(tryfirst=True)  # before xdist's own hook reads the groups
def pytest_collection_modifyitems(config, items):
    for item in items:
        if item.get_closest_marker("xdist_group") is None:
            item.add_marker(pytest.mark.xdist_group(_group(Path(item.path))))
