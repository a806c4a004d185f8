"""sphwave's exceptions survive pickling: a sweep on a Dask cluster of worker processes sends a
failed case's exception back to the client by pickle, which looks the class up by its module
and name. The core's SimulationError was registered as ``_core.SimulationError``, a module no
one can import, so that pickling it failed with a PicklingError instead of reporting the blow-up.
"""

from __future__ import annotations

import pickle

import pytest

import sphwave
from sphwave import errors


@pytest.mark.parametrize("name", errors.__all__)
def test_each_exception_pickles_to_the_same_class_and_message(name):
    cls = getattr(errors, name)
    err = cls("blew up at t = 1.25 s, step 4000, particle 17 at x = 3.1 m")
    back = pickle.loads(pickle.dumps(err))
    assert type(back) is cls
    assert back.args == err.args


def test_the_cores_error_is_named_where_it_can_be_imported():
    cls = sphwave.SimulationError
    assert cls.__module__ == "sphwave._core"
    assert cls.__qualname__ == "SimulationError"
    assert issubclass(cls, RuntimeError)
