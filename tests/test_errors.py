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


@pytest.mark.parametrize(
    ("module", "hidden", "extra"),
    [("sphwave.plot", "matplotlib", "plot"), ("sphwave.plot.animation", "matplotlib", "plot")],
)
def test_a_feature_without_its_extra_names_the_extra(monkeypatch, module, hidden, extra):
    """sphwave.plot without matplotlib (the core install, ``pip install .``) raises an
    ImportError that says which extra brings it, not matplotlib's bare ModuleNotFoundError."""
    import importlib
    import sys

    for name in [m for m in sys.modules if m == "sphwave.plot" or m.startswith("sphwave.plot.")]:
        monkeypatch.delitem(sys.modules, name)
    monkeypatch.setitem(sys.modules, hidden, None)  # import matplotlib -> ImportError
    with pytest.raises(sphwave.MissingExtraError, match=rf"pip install 'sphwave\[{extra}\]'"):
        importlib.import_module(module)


def test_a_sweep_on_a_scheduler_without_dask_names_the_extra(monkeypatch, tmp_path):
    import sys

    monkeypatch.setitem(sys.modules, "distributed", None)
    case = sphwave.Case(dp=0.03, duration=0.1, flat_length=1.0, gauges=[0.5])
    with pytest.raises(sphwave.MissingExtraError, match=r"pip install 'sphwave\[dask\]'"):
        sphwave.sweep(case, output_dir=tmp_path, scheduler="tcp://127.0.0.1:1", H_over_d=[0.2])
