"""The exceptions sinew raises.

Every message is the one the command line prints for the same mistake, naming the file, line
and field (for a keyword argument, the call and the keyword: ``solve(): field 'cost': ...``).

    Error                  everything sinew raises
    ├── InputError         a bad argument, table or file (also a ValueError)
    │   └── ModelError     a model file that cannot be loaded
    └── SolveError         a computation without an answer
        └── PostureError   a posture the model cannot take (no scapulothoracic contact)
"""

from __future__ import annotations

from typing import Optional


class Error(Exception):
    """Base class of every exception sinew raises."""


class InputError(Error, ValueError):
    """A mistake in what was given to sinew: an argument, a motion or load table, a file.

    Attributes:
        file: the file (or the call, e.g. ``"solve()"``) the mistake is in; None for none.
        line: the 1-based line of the file (row + 2 for an in-memory table); None for none.
        field: the field, column or keyword; None for none.
    """

    file: Optional[str] = None
    line: Optional[int] = None
    field: Optional[str] = None


class ModelError(InputError):
    """A model file (YAML or OpenSim .osim) that cannot be read or does not validate."""


class SolveError(Error):
    """A computation that has no answer: ``Model.solve(check=True)`` that is not optimal."""


class PostureError(SolveError):
    """A posture the model cannot take: no scapulothoracic contact pose exists for it."""
