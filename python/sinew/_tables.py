"""Tables handed to the engine: a path, read as ``sinew run`` reads it, or columns in memory."""

from __future__ import annotations

import os
from typing import Any, Mapping, Optional, Tuple, Union

import numpy as np

from .errors import InputError

#: A table argument: a path to a .mot/.sto/.csv file, a mapping of column name to values with a
#: ``time`` column (a dict of arrays, or a pandas DataFrame), or an ``(n, 3)``/``(n, 6)`` array
#: for a hand load (force, then moment) at the motion's times.
TableLike = Union[str, "os.PathLike[str]", Mapping[str, Any], Any]


def table_spec(field: str, table: TableLike, in_degrees: Optional[bool] = None) -> Union[str, Tuple]:
    """The engine's form of ``table``: a path string, or (name, columns, time, values, in_degrees)."""
    if isinstance(table, (str, os.PathLike)):
        return os.fspath(table)
    columns = getattr(table, "columns", None)
    if columns is not None and not isinstance(table, Mapping):  # a pandas DataFrame
        table = {str(c): table[c].to_numpy() for c in columns}
    if not isinstance(table, Mapping):
        raise InputError(f"{field}: a path, or a mapping of column names to values with a 'time' column")
    names = [str(k) for k in table.keys()]
    if "time" not in names:
        error = InputError(f"{field}: field 'time': the table needs a 'time' column (s)")
        error.field = "time"
        raise error
    time = np.ascontiguousarray(np.asarray(table["time"], dtype=np.float64).reshape(-1))
    others = [n for n in names if n != "time"]
    values = np.empty((time.size, len(others)), dtype=np.float64)
    for k, name in enumerate(others):
        column = np.asarray(table[name], dtype=np.float64).reshape(-1)
        if column.size != time.size:
            error = InputError(f"{field}: field '{name}': {column.size} values for {time.size} times")
            error.field = name
            raise error
        values[:, k] = column
    return (field, others, time, values, in_degrees)


def hand_load_spec(hand_load: TableLike, time: np.ndarray) -> Union[str, Tuple]:
    """A hand load table; an (n, 3) or (n, 6) array is taken at the motion's times."""
    if isinstance(hand_load, np.ndarray):
        a = np.asarray(hand_load, dtype=np.float64)
        if a.ndim != 2 or a.shape[1] not in (3, 6) or a.shape[0] != time.size:
            raise InputError(f"hand_load: an array of hand loads needs shape ({time.size}, 3) or ({time.size}, 6)")
        names = ["force.x", "force.y", "force.z", "moment.x", "moment.y", "moment.z"][: a.shape[1]]
        table = {"time": time, **{n: a[:, k] for k, n in enumerate(names)}}
        return table_spec("hand_load", table)
    return table_spec("hand_load", hand_load)
