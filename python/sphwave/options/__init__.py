"""Solver parameters shared by every case (the tank, the dam break, the solitary wave), and
their checks.

Every default and range of a solver setting is the core's: :data:`PARAMETERS` is
``sphwave._core.PARAMETERS`` (the table of ``rust/sphwave-core/src/params/``), and
:func:`check_parameter` checks a value against its entry (:mod:`.checks`).
:class:`SolverOptions` holds the settings of a case (:mod:`.solver`); :mod:`.records` what a
case records of itself: the attributes of its files, its hash, its parameters' documented
units.
"""

from .checks import (
    PARAMETERS,
    SCHEMES,
    check_keys,
    check_output_multiple,
    check_parameter,
    check_positive,
    check_range,
    default,
    interval_text,
    setting_range,
)
from .records import (
    OPTIONAL,
    case_attributes,
    case_hash,
    optional_field,
    parameter_docs,
    parameter_names,
)
from .solver import SolverOptions, replace_checked

__all__ = [
    "OPTIONAL",
    "PARAMETERS",
    "SCHEMES",
    "SolverOptions",
    "case_attributes",
    "case_hash",
    "check_keys",
    "check_output_multiple",
    "check_parameter",
    "check_positive",
    "check_range",
    "default",
    "interval_text",
    "optional_field",
    "parameter_docs",
    "parameter_names",
    "replace_checked",
    "setting_range",
]
