"""sinew from Python: the musculoskeletal shoulder and arm model, NumPy-native.

A client of sinew's engine like the ``sinew`` command line, with the same numbers::

    import sinew
    model = sinew.default_model()                  # or sinew.load_model("arm.yaml" / "arm26.osim")
    ev = model.evaluate({"GH.z": 30, "UH": 90})    # degrees, as ``sinew pose --set``
    ev.lengths, ev.moment_arms, ev.max_torques     # NumPy arrays
    sol = model.solve({"GH.z": 30}, hand_load=(0, -50, 0))
    sol.activations, sol.status, sol.ranges, sol.joint_reactions
    table = sinew.run(model, "motion.mot", hand_load="hand.sto")   # as ``sinew run``

Angles are degrees wherever the command line shows degrees (postures, limits, glenoid
angles); ``run`` returns the columns of ``sinew run``'s table, whose angles are radians.
The work runs in C++ without the GIL, on several threads where the command line uses them.
"""

from __future__ import annotations

import dataclasses
import os
import warnings
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _sinew
from ._tables import TableLike, hand_load_spec, table_spec
from .errors import Error, InputError, ModelError, PostureError, SolveError

__all__ = [
    "Coordinate", "Line", "Model", "Evaluation", "Solution", "RunTable",
    "load_model", "default_model", "run",
    "Error", "InputError", "ModelError", "SolveError", "PostureError",
]

#: A posture: {coordinate name: value} for some user coordinates (the others keep their
#: defaults, as ``sinew pose --set``), or one value per user coordinate in
#: ``Model.user_coordinates`` order. Degrees (metres for a translation) unless degrees=False.
Posture = Union[Mapping[str, float], Sequence[float], np.ndarray]


@dataclasses.dataclass(frozen=True)
class Coordinate:
    """A generalised coordinate of the model. Limits and default in degrees (metres for a
    translation), as on the command line; ``driver`` is user, scapulothoracic, coupled or locked."""

    name: str
    joint: str
    lower: float
    upper: float
    default: float
    unit: str
    driver: str
    clamped: bool


@dataclasses.dataclass(frozen=True)
class Line:
    """A muscle's action line: its name, its muscle, and its maximum force F_max (N)."""

    name: str
    muscle: str
    max_force: float


@dataclasses.dataclass(frozen=True)
class Evaluation:
    """One evaluated posture (``sinew pose --json``'s kinematics and lines).

    Attributes:
        q: [n_coordinates] every coordinate after evaluation (clamped, coupled, AC solved);
            degrees (m for a translation).
        requested: [n_coordinates] the coordinates as asked, before clamping.
        limit: [n_coordinates] "within", "clamped_low" or "clamped_high".
        scapulothoracic: status, iterations, residual (m), outside_limits, guide_points [2 x 3] m.
        lengths: [n_lines] m.
        line_status: [n_lines] the wrap status of each line.
        moment_arms: [n_coordinates x n_lines] m, -dL/dq (per radian for an angle).
        max_torques: [n_coordinates x n_lines] N·m, F_max × moment arm.
        path_points: n_lines arrays [k x 3], m, world (thorax) frame: the wrapped path.
        body_origins: [n_bodies x 3] m, world; body_rotations: [n_bodies x 3 x 3] world_R_body.
    """

    q: np.ndarray
    requested: np.ndarray
    limit: List[str]
    scapulothoracic: Dict[str, Any]
    lengths: np.ndarray
    line_status: List[str]
    moment_arms: np.ndarray
    max_torques: np.ndarray
    path_points: List[np.ndarray]
    body_origins: np.ndarray
    body_rotations: np.ndarray


@dataclasses.dataclass(frozen=True)
class Solution:
    """A posture's static optimisation (``sinew pose`` with torques or a hand load).

    Attributes:
        evaluation: the evaluated posture.
        cost, exponent: the criterion.
        status: "optimal", "infeasible" or "not_converged"; reason: why not converged.
        stability: whether glenohumeral stability was applied; girdle: whether the girdle
            was balanced on the thorax contact; cause: why an infeasible request fails only
            because of those rows (dislocation, lift-off).
        objective, iterations: the criterion's value and the solver's iterations;
            objective_log10: its log10, finite where the value is beyond a double (inf,
            e.g. the stress cost in Pa^n for n >= 60).
        axes: the constrained axes; requested, residual: [n_axes] N·m; nearest: [n_axes]
            the nearest reachable torques when infeasible (else None).
        ranges: [n_axes x 2] N·m, least and largest torque about each axis with the others
            held; range_status: [n_axes] "ok", "others_infeasible" or "not_converged".
        failing_axes: the axes whose torque cannot be met.
        activations: [n_lines] 0..1; forces: [n_lines] N. Meaningful when optimal (when
            infeasible: those giving the nearest torques).
        joint_reactions: when optimal, {joint: {force, moment, force_proximal,
            moment_proximal}} in N and N·m (world, or the joint's reference frame).
        glenoid: when optimal and the model has a glenoid: the GH force in the glenoid frame
            (N), its angles (deg), ellipse, loaded (a force to judge), compressive, inside.
        thorax_contact: when optimal with the girdle balanced: [TS, AI] each {position,
            normal, force} (m, unit, N; world), the thorax's push on the scapula.
        conoid: when optimal with the girdle balanced on the conoid ligament: {origin,
            insertion, direction, tension} (m, m, unit, N; world): its pull on the scapula is
            tension x direction (from the insertion towards the origin on the clavicle).
    """

    evaluation: Evaluation
    cost: str
    exponent: float
    status: str
    reason: str
    stability: bool
    girdle: bool
    cause: str
    objective: float
    objective_log10: float
    iterations: int
    axes: List[str]
    requested: np.ndarray
    residual: np.ndarray
    nearest: Optional[np.ndarray]
    ranges: np.ndarray
    range_status: List[str]
    failing_axes: List[str]
    activations: np.ndarray
    forces: np.ndarray
    joint_reactions: Optional[Dict[str, Dict[str, np.ndarray]]]
    glenoid: Optional[Dict[str, Any]]
    thorax_contact: Optional[List[Dict[str, np.ndarray]]]
    conoid: Optional[Dict[str, Any]]

    @property
    def optimal(self) -> bool:
        """Whether the activations meet the torques (a checked claim)."""
        return self.status == "optimal"


class RunTable(dict):
    """``sinew run``'s table as {column: [n_frames] array}, columns in the table's order.

    ``summary`` holds the frame counts the command prints (frames, infeasible, not_converged,
    invalid_postures, clamped_frames, the first frame of each, seconds, threads).
    """

    summary: Dict[str, Any]


class Model:
    """A loaded model: immutable, shared by every result computed from it.

    Made by :func:`load_model` or :func:`default_model`. Safe to use from several threads;
    pickled as the file it came from (the default model as itself), so it can be sent to
    Dask workers.
    """

    def __init__(self, handle: "_sinew.Model", path: Optional[str], rhythm: bool = False):
        self._handle = handle
        self._path = path
        self._rhythm = rhythm
        self._user = [c["name"] for c in handle.coordinates if c["driver"] == "user"]
        user = [c for c in handle.coordinates if c["driver"] == "user"]
        self._defaults = np.array([c["default"] for c in user], dtype=np.float64)
        self._scale = np.array([np.degrees(1.0) if c["unit"] == "deg" else 1.0 for c in user])  # display per SI

    def __reduce__(self):
        return (_load_for_pickle, (self._path, self._rhythm))

    @property
    def rhythm(self) -> bool:
        """Whether the scapulohumeral rhythm drives the clavicle and scapula (``rhythm=True``)."""
        return self._rhythm

    def __repr__(self) -> str:
        return (f"<sinew.Model {self.name!r}: {len(self._handle.coordinates)} coordinates, "
                f"{len(self._handle.lines)} lines>")

    @property
    def name(self) -> str:
        """The model's name."""
        return self._handle.name

    @property
    def source_file(self) -> str:
        """The file the model was loaded from."""
        return self._handle.source_file

    @property
    def coordinates(self) -> List[Coordinate]:
        """Every coordinate, in the model's order (names, limits and units as on the CLI)."""
        return [Coordinate(**c) for c in self._handle.coordinates]

    @property
    def user_coordinates(self) -> List[str]:
        """The coordinates a posture sets: the columns of ``evaluate_many``'s array."""
        return list(self._user)

    @property
    def lines(self) -> List[Line]:
        """Every action line, in the model's order."""
        return [Line(**l) for l in self._handle.lines]

    @property
    def axes(self) -> List[str]:
        """The constrained axes a solve uses by default (as ``--axes`` left out)."""
        return list(self._handle.axes)

    @property
    def bodies(self) -> List[str]:
        """Body names, in the model's order (``Evaluation.body_origins`` rows)."""
        return list(self._handle.bodies)

    @property
    def joints(self) -> List[str]:
        """Joint names, in the model's order."""
        return list(self._handle.joints)

    @property
    def has_hand(self) -> bool:
        """Whether the model has a hand for a hand load to act on."""
        return self._handle.has_hand

    @property
    def has_glenoid(self) -> bool:
        """Whether the model has a glenoid (glenohumeral stability applies)."""
        return self._handle.has_glenoid

    def posture(self, q: Posture = None, degrees: bool = True) -> np.ndarray:
        """``q`` as one value per user coordinate: a mapping fills in the defaults."""
        if q is None:
            q = {}
        if isinstance(q, Mapping):
            out = self._defaults.copy() if degrees else self._defaults / self._scale
            for name, value in q.items():
                if name not in self._user:
                    names = [c["name"] for c in self._handle.coordinates]
                    why = ("is not set by a posture (it is " + next(c["driver"] for c in self._handle.coordinates
                                                                     if c["name"] == name) + ")"
                           if name in names else "is not a coordinate of the model")
                    error = InputError(f"field 'q[{name}]': '{name}' {why}; user coordinates: "
                                       + ", ".join(self._user))
                    error.field = f"q[{name}]"
                    raise error
                out[self._user.index(name)] = float(value)
            return out
        return np.ascontiguousarray(q, dtype=np.float64)

    def evaluate(self, q: Posture = None, *, degrees: bool = True, strict: bool = False) -> Evaluation:
        """Evaluate one posture: kinematics, wrapped lines, moment arms, max torques.

        Args:
            q: the posture (see :data:`Posture`); None for the defaults.
            degrees: q in degrees (metres for translations); False for radians.
            strict: refuse values beyond the limits instead of clamping them (``--strict``).

        Raises:
            InputError: a malformed posture. PostureError: no scapulothoracic contact pose.
        """
        return Evaluation(**self._handle.evaluate(self.posture(q, degrees), degrees, strict))

    def evaluate_many(self, q: np.ndarray, *, degrees: bool = True, threads: int = 0,
                      out: Optional[Dict[str, np.ndarray]] = None) -> Dict[str, np.ndarray]:
        """Evaluate many postures on ``threads`` threads (0: every core), GIL released.

        Args:
            q: [n x len(user_coordinates)] one posture per row.

        Returns:
            {"q": [n x n_coordinates], "valid": [n] bool (False: no scapulothoracic pose,
            that row's values NaN), "lengths": [n x n_lines] m, "moment_arms" and
            "max_torques": [n x n_coordinates x n_lines] m and N·m}. The results do not depend
            on ``threads`` (the frames are cold-started in fixed blocks, as ``sinew run``).

        Args:
            out: a previous result of the same shapes, written over instead of new arrays
                (10 000 postures of the default model are 61 MB: new arrays cost their first
                touch each call).
        """
        return self._handle.evaluate_many(np.ascontiguousarray(q, dtype=np.float64), degrees, threads, out)

    def solve(self, q: Posture = None, *, torques: Optional[Mapping[str, float]] = None,
              hand_load: Optional[Sequence[float]] = None, hand_moment: Optional[Sequence[float]] = None,
              weights: Optional[bool] = None, stability: bool = True, cost: str = "sum_squares",
              exponent: Optional[float] = None, axes: Optional[Sequence[str]] = None,
              seven_axes: bool = False, conoid: bool = True, balance_sc_y: bool = False,
              degrees: bool = True, strict: bool = False, check: bool = False) -> Solution:
        """Static optimisation at one posture, as ``sinew pose --torque/--hand-load``.

        Args:
            q: the posture (see :data:`Posture`).
            torques: {axis: N·m} requested torques (``--torque``), added to those of the loads.
            hand_load: (fx, fy, fz) N at the hand, world frame (``--hand-load``).
            hand_moment: (mx, my, mz) N·m on the hand (``--hand-moment``).
            weights: with a hand load, add the segment weights (default True; False is
                ``--no-weights``).
            stability: glenohumeral stability where the model has a glenoid and the cost
                allows it (sum_squares, force_ratio_squared, sum_power/stress with p <= 3);
                False is ``--no-stability``.
            cost: sum_squares, sum_power, stress, force_ratio_squared or min_max (``--cost``).
            exponent: p of sum_power (required), n of stress (default 3) (``--exponent``).
            axes: the constrained axes (``--axes``). By default, on a model with the
                scapulothoracic contact, the whole girdle is balanced (SC and AC about every axis,
                the thorax pressing on the scapula at TS and AI), as ``sinew pose``; otherwise
                :attr:`axes`.
            seven_axes: the seed's problem, torques about :attr:`axes` only (``--seven-axes``).
            conoid: with the girdle balanced, hold the conoid ligament where the model has it
                (the default; False is ``--no-conoid``): its tension, >= 0, balances SC and AC
                about every axis with the contact.
            balance_sc_y: with the girdle balanced but no ligament (``conoid=False``), balance
                SC.y (the clavicle's protraction) as well (``--balance-sc-y``); otherwise SC
                carries it.
            check: raise SolveError unless optimal.

        Raises:
            InputError, PostureError, SolveError (with check=True, or where the girdle's
            contact forces are not determined at the posture).
        """
        d = self._handle.solve(self.posture(q, degrees), degrees, strict, dict(torques or {}),
                               None if hand_load is None else np.asarray(hand_load, dtype=np.float64),
                               None if hand_moment is None else np.asarray(hand_moment, dtype=np.float64),
                               weights, stability, cost, exponent, None if axes is None else list(axes),
                               seven_axes, balance_sc_y, conoid, check)
        d["evaluation"] = Evaluation(**d["evaluation"])
        return Solution(**d)


def _load_for_pickle(path: Optional[str], rhythm: bool = False) -> Model:
    return default_model(rhythm=rhythm) if path is None else load_model(path, rhythm=rhythm)


def load_model(path: Union[str, "os.PathLike[str]"], *, rhythm: bool = False) -> Model:
    """Load a model file: sinew's YAML, or an OpenSim model when it ends in .osim (as ``--model``).

    ``rhythm=True`` drives the clavicle and scapula by de Groot & Brand's scapulohumeral rhythm
    (SC and AC solved, as ``--rhythm``): the SC coordinates are then not set by a posture.

    Raises:
        ModelError: the file cannot be read or does not validate (file, line and field named).
        InputError: ``rhythm=True`` on a model the rhythm cannot drive (the reason named).
    """
    path = os.fspath(path)
    return Model(_sinew.load_model(path, rhythm), os.path.abspath(path), rhythm)


def default_model(*, rhythm: bool = False) -> Model:
    """The default model (models/default_arm.yaml, built into the engine); ``rhythm`` as in
    :func:`load_model`."""
    return Model(_sinew.default_model(rhythm), None, rhythm)


def run(model: Model, motion: TableLike, *, torques: Optional[TableLike] = None,
        hand_load: Optional[TableLike] = None, cost: str = "sum_squares", exponent: Optional[float] = None,
        axes: Optional[Sequence[str]] = None, lengths: bool = False, moment_arms: bool = False,
        reactions: bool = False, angles: str = "deg", threads: int = 0,
        stability: bool = True, seven_axes: bool = False, conoid: bool = True, balance_sc_y: bool = False,
        as_frame: bool = False) -> Union[RunTable, Any]:
    """A whole motion through the engine, as ``sinew run``: the same columns and numbers.

    Args:
        model: the model.
        motion: coordinates over time: a .mot/.sto/.csv path, or {column: values} with a
            ``time`` column (a dict or a pandas DataFrame). Column names as docs/batch.md.
        torques: joint torques over time (N·m), a path or mapping like ``motion``.
        hand_load: hand force (and moment) over time: a path, a mapping (force.x ... moment.z),
            or an [n x 3] / [n x 6] array at an in-memory motion's times. Not with torques.
        cost, exponent, axes: the criterion, as :meth:`Model.solve`.
        lengths, moment_arms, reactions: also the lines' lengths, moment arms, joint reactions.
        angles: unit of motion tables that do not declare one: "deg" (default) or "rad".
        threads: threads (0: every core); the results do not depend on it.
        stability, seven_axes, conoid, balance_sc_y: as :meth:`Model.solve`
            (``--no-stability``, ``--seven-axes``, ``--no-conoid``, ``--balance-sc-y``); with a hand
            load the girdle is balanced on the
            thorax contact unless ``seven_axes`` or ``axes`` is given.
        as_frame: return a pandas DataFrame (``attrs["summary"]`` the summary).

    Returns:
        :class:`RunTable` {column: [n_frames] array} with ``summary``; angles in the table
        are radians, as in ``sinew run``'s output.

    Raises:
        InputError: a bad argument or table (messages as ``sinew run``'s).
    """
    if as_frame:
        try:
            import pandas
        except ImportError as e:  # pragma: no cover - pandas is in scripts/setup.sh
            raise InputError("as_frame: pandas is not installed (Debian python3-pandas)") from e
    if not isinstance(model, Model):
        raise InputError("model: a sinew.Model (sinew.load_model or sinew.default_model)")
    motion_spec = table_spec("motion", motion)
    hand_spec = None
    if hand_load is not None:
        if isinstance(hand_load, np.ndarray):
            if isinstance(motion_spec, str):
                raise InputError("hand_load: an array of hand loads needs an in-memory motion (its times)")
            hand_spec = hand_load_spec(hand_load, motion_spec[2])
        else:
            hand_spec = table_spec("hand_load", hand_load)
    torques_spec = None if torques is None else table_spec("torques", torques)
    columns, values, summary = _sinew.run(model._handle, motion_spec, torques_spec, hand_spec, angles, cost,
                                          exponent, None if axes is None else list(axes), lengths, moment_arms,
                                          reactions, threads, stability, seven_axes, balance_sc_y, conoid)
    for c in summary.pop("ignored_torque_columns"):
        warnings.warn(f"torques: column '{c}' is not a constrained axis; ignored", stacklevel=2)
    if as_frame:
        frame = pandas.DataFrame(values, columns=columns)
        frame.attrs["summary"] = summary
        return frame
    table = RunTable((c, values[:, k]) for k, c in enumerate(columns))
    table.summary = summary
    return table
