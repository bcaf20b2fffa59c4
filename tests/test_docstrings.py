"""The examples in the public docstrings run (python-control style docstring tests)."""

from __future__ import annotations

import doctest
import importlib

import pytest

MODULES = [
    "uavgent.intent",
    "uavgent.outer.accounting",
    "uavgent.outer.attach",
    "uavgent.outer.base",
    "uavgent.outer.compose",
    "uavgent.outer.corrections",
    "uavgent.outer.normalise",
    "uavgent.outer.spans",
    "uavgent.outer.tokens",
    "uavgent.outer.typos",
    "uavgent.middle.verifier",
]


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name):
    result = doctest.testmod(importlib.import_module(name), optionflags=doctest.ELLIPSIS)
    assert result.failed == 0
