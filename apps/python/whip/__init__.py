"""whip: multibody simulation of a human arm holding a whip (C++17, O(n) dynamics).

The C++ extension is whip._whip; everything public is here. docs/python.md
lists the calls; `help(whip.Simulator)` and the others give their arguments.
"""
from . import _whip
from ._whip import *  # noqa: F401,F403
from ._whip import __version__  # noqa: F401

for _name in dir(_whip):
    _value = getattr(_whip, _name)
    if not _name.startswith("_") and getattr(_value, "__module__", None) == "whip._whip":
        try:
            _value.__module__ = "whip"  # whip.Model, not whip._whip.Model, in reprs and help
        except (AttributeError, TypeError):
            pass
del _name, _value
