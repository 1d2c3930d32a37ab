# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Import before yadeimport in our own batch scripts: YADE's start-up without IPython.

YADE 2023.02a's yade/runtime.py imports IPython only to read its version number (for
the interactive shell, which a coupled batch run never opens); that import is 0.29 s
of YADE's 1.1 s. A module that carries the installed version stands in for it. Not
for users' scripts (scour yade): a script may want the real IPython.
"""
import importlib.metadata
import sys
import types


def stand_in_for_ipython():
    if "IPython" in sys.modules:
        return
    try:
        version = importlib.metadata.version("ipython")
    except importlib.metadata.PackageNotFoundError:
        return                       # YADE's own import will say what is missing
    stub = types.ModuleType("IPython", "stand-in: only the version (quick_import.py)")
    stub.__version__ = version
    sys.modules["IPython"] = stub


stand_in_for_ipython()
