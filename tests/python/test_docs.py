"""Examples in docstrings run as tests."""

from __future__ import annotations

import doctest

import pytest

import mapless.api
import mapless.errors
import mapless.scene


@pytest.mark.parametrize("module", [mapless.api, mapless.scene, mapless.errors, mapless])
def test_docstring_examples(module):
    failures, _ = doctest.testmod(module, optionflags=doctest.ELLIPSIS, verbose=False)
    assert failures == 0
