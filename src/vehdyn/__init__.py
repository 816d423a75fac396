"""vehdyn: road-vehicle dynamics in Python.

Tires, handling, ride comfort and a 14-dof full vehicle with active front steering, from
closed-form textbook analyses (ME 513 Vehicle Dynamics) to compiled time integration.
Subpackages are imported on first use so that ``import vehdyn`` stays fast.
"""

from __future__ import annotations

import importlib
from typing import Any

from . import conventions, units
from .errors import ParameterError, PlausibilityWarning, SimulationError

__version__ = "0.2.0"

_SUBMODULES = {
    "tires",
    "handling",
    "articulated",
    "io",
    "roll",
    "ride",
    "road",
    "comfort",
    "suspension",
    "full_vehicle",
    "control",
    "maneuvers",
    "sim",
    "params",
    "performance",
    "plots",
    "report",
    "scenarios",
    "study",
    "sweep",
}

_LAZY_ATTRS = {
    "load_vehicle": ("params", "load_vehicle"),
    "list_presets": ("params", "list_presets"),
    "Vehicle": ("params", "Vehicle"),
    "SimResult": ("sim", "SimResult"),
    "load_scenario": ("scenarios", "load_scenario"),
    "list_scenarios": ("scenarios", "list_scenarios"),
}

__all__ = [
    "ParameterError",
    "PlausibilityWarning",
    "SimulationError",
    "conventions",
    "units",
    "__version__",
    *sorted(_SUBMODULES),
    *sorted(_LAZY_ATTRS),
]


def __getattr__(name: str) -> Any:
    if name in _SUBMODULES:
        return importlib.import_module(f".{name}", __name__)
    if name in _LAZY_ATTRS:
        mod, attr = _LAZY_ATTRS[name]
        return getattr(importlib.import_module(f".{mod}", __name__), attr)
    raise AttributeError(f"module 'vehdyn' has no attribute {name!r}")
