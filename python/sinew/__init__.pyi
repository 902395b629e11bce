# Type stub of the sinew package (the public API of sinew/__init__.py).
import os
from typing import Any, Dict, List, Mapping, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

from .errors import Error as Error, InputError as InputError, ModelError as ModelError
from .errors import PostureError as PostureError, SolveError as SolveError

Posture = Union[Mapping[str, float], Sequence[float], npt.NDArray[np.float64], None]
TableLike = Union[str, os.PathLike[str], Mapping[str, Any], Any]

class Coordinate:
    name: str
    joint: str
    lower: float
    upper: float
    default: float
    unit: str
    driver: str
    clamped: bool

class Line:
    name: str
    muscle: str
    max_force: float

class Evaluation:
    q: npt.NDArray[np.float64]
    requested: npt.NDArray[np.float64]
    limit: List[str]
    scapulothoracic: Dict[str, Any]
    lengths: npt.NDArray[np.float64]
    line_status: List[str]
    moment_arms: npt.NDArray[np.float64]
    max_torques: npt.NDArray[np.float64]
    path_points: List[npt.NDArray[np.float64]]
    body_origins: npt.NDArray[np.float64]
    body_rotations: npt.NDArray[np.float64]

class Solution:
    evaluation: Evaluation
    cost: str
    exponent: float
    status: str
    reason: str
    stability: bool
    girdle: bool
    cause: str
    objective: float
    iterations: int
    axes: List[str]
    requested: npt.NDArray[np.float64]
    residual: npt.NDArray[np.float64]
    nearest: Optional[npt.NDArray[np.float64]]
    ranges: npt.NDArray[np.float64]
    range_status: List[str]
    failing_axes: List[str]
    activations: npt.NDArray[np.float64]
    forces: npt.NDArray[np.float64]
    joint_reactions: Optional[Dict[str, Dict[str, npt.NDArray[np.float64]]]]
    glenoid: Optional[Dict[str, Any]]
    thorax_contact: Optional[List[Dict[str, npt.NDArray[np.float64]]]]
    conoid: Optional[Dict[str, Any]]
    @property
    def optimal(self) -> bool: ...

class RunTable(Dict[str, npt.NDArray[np.float64]]):
    summary: Dict[str, Any]

class Model:
    @property
    def name(self) -> str: ...
    @property
    def source_file(self) -> str: ...
    @property
    def coordinates(self) -> List[Coordinate]: ...
    @property
    def user_coordinates(self) -> List[str]: ...
    @property
    def rhythm(self) -> bool: ...
    @property
    def lines(self) -> List[Line]: ...
    @property
    def axes(self) -> List[str]: ...
    @property
    def bodies(self) -> List[str]: ...
    @property
    def joints(self) -> List[str]: ...
    @property
    def has_hand(self) -> bool: ...
    @property
    def has_glenoid(self) -> bool: ...
    def posture(self, q: Posture = ..., degrees: bool = ...) -> npt.NDArray[np.float64]: ...
    def evaluate(self, q: Posture = ..., *, degrees: bool = ..., strict: bool = ...) -> Evaluation: ...
    def evaluate_many(self, q: npt.ArrayLike, *, degrees: bool = ..., threads: int = ...,
                      out: Optional[Dict[str, npt.NDArray[Any]]] = ...) -> Dict[str, npt.NDArray[Any]]: ...
    def solve(self, q: Posture = ..., *, torques: Optional[Mapping[str, float]] = ...,
              hand_load: Optional[Sequence[float]] = ..., hand_moment: Optional[Sequence[float]] = ...,
              weights: Optional[bool] = ..., stability: bool = ..., cost: str = ...,
              exponent: Optional[float] = ..., axes: Optional[Sequence[str]] = ..., seven_axes: bool = ...,
              conoid: bool = ..., balance_sc_y: bool = ..., degrees: bool = ...,
              strict: bool = ..., check: bool = ...) -> Solution: ...

def load_model(path: Union[str, os.PathLike[str]], *, rhythm: bool = ...) -> Model: ...
def default_model(*, rhythm: bool = ...) -> Model: ...
def run(model: Model, motion: TableLike, *, torques: Optional[TableLike] = ..., hand_load: Optional[TableLike] = ...,
        cost: str = ..., exponent: Optional[float] = ..., axes: Optional[Sequence[str]] = ..., lengths: bool = ...,
        moment_arms: bool = ..., reactions: bool = ..., angles: str = ..., threads: int = ...,
        stability: bool = ..., seven_axes: bool = ..., conoid: bool = ..., balance_sc_y: bool = ...,
        as_frame: bool = ...) -> Union[RunTable, Any]: ...
