"""Many trials over a Dask cluster (docs/distributed.md).

A trial is a motion with its torques or hand load (:class:`MotionTrial`, run as
:func:`sinew.run`), or a set of postures solved under one load (:class:`PostureTrial`, each
posture as :meth:`sinew.Model.solve`). :func:`run_trials` sends one task per trial to the
cluster, writes each trial's result to ``<out_dir>/<name>.npz`` atomically (a temporary file
renamed into place by the task that computed it) and skips the trials whose result is already
there, so a run that was stopped is finished by running it again. A trial that fails is
reported with its message (and its ``<name>.error.txt``) without stopping the others; a
worker that dies takes its tasks with it, and the scheduler runs them again elsewhere.

Results do not depend on where a trial ran: a motion is cold-started at the same fixed frames
on every worker as in a single process (batch/run_motion.hpp), and a posture trial solves each
posture from a fresh solver.
"""

from __future__ import annotations

import dataclasses
import glob
import os
import sys
import tempfile
import time
from typing import Any, Callable, Dict, Iterable, List, Mapping, Optional, Sequence, Union

import numpy as np

import sinew

#: A model for a trial: a path to a model file, or None for the default model. Workers load
#: each model once and keep it.
ModelSource = Optional[str]


@dataclasses.dataclass(frozen=True)
class MotionTrial:
    """A motion through :func:`sinew.run`. ``options`` are run()'s keywords (cost, exponent,
    axes, lengths, moment_arms, reactions, angles); tables as run() takes them."""

    name: str
    motion: Any
    torques: Any = None
    hand_load: Any = None
    model: ModelSource = None
    options: Mapping[str, Any] = dataclasses.field(default_factory=dict)


@dataclasses.dataclass(frozen=True)
class PostureTrial:
    """Postures [n x len(user_coordinates)] (degrees) solved under one load: ``options`` are
    :meth:`sinew.Model.solve`'s keywords (torques, hand_load, hand_moment, weights, stability,
    cost, exponent, axes)."""

    name: str
    postures: np.ndarray
    model: ModelSource = None
    options: Mapping[str, Any] = dataclasses.field(default_factory=dict)


Trial = Union[MotionTrial, PostureTrial]


@dataclasses.dataclass
class Report:
    """What run_trials did: the trials computed now, skipped (already done) and failed
    ({name: message}), and the seconds it took."""

    done: List[str]
    skipped: List[str]
    failed: Dict[str, str]
    seconds: float


_models: Dict[ModelSource, "sinew.Model"] = {}


def _model(source: ModelSource) -> "sinew.Model":
    if source not in _models:
        _models[source] = sinew.default_model() if source is None else sinew.load_model(source)
    return _models[source]


def result_path(out_dir: str, name: str) -> str:
    """Where a trial's result is written."""
    return os.path.join(out_dir, name + ".npz")


def compute(trial: Trial) -> Dict[str, np.ndarray]:
    """A trial's result as arrays (what run_trials writes), computed in this process."""
    model = _model(trial.model)
    if isinstance(trial, MotionTrial):
        table = sinew.run(model, trial.motion, torques=trial.torques, hand_load=trial.hand_load, threads=1,
                          **dict(trial.options))
        return {"columns": np.array(list(table.keys())),
                "values": np.column_stack([table[c] for c in table])}
    postures = np.asarray(trial.postures, dtype=np.float64)
    solutions = []
    for q in postures:
        try:
            solutions.append(model.solve(q, **dict(trial.options)))
        except sinew.PostureError:
            solutions.append(None)  # no scapulothoracic contact pose
    # The axes of the problem (with the girdle balanced, those of make_girdle_equilibrium).
    axes = next((s.axes for s in solutions if s is not None), list(trial.options.get("axes") or model.axes))
    n, lines = postures.shape[0], len(model.lines)
    out = {"postures": postures, "axes": np.array(axes), "lines": np.array([l.name for l in model.lines]),
           "status": np.empty(n, dtype="U15"), "activations": np.full((n, lines), np.nan),
           "forces": np.full((n, lines), np.nan), "ranges": np.full((n, len(axes), 2), np.nan),
           "requested": np.full((n, len(axes)), np.nan)}
    for k, s in enumerate(solutions):
        if s is None or s.axes != axes:
            out["status"][k] = "invalid_posture" if s is None else "other_axes"
            continue
        out["status"][k] = s.status
        out["requested"][k] = s.requested
        out["ranges"][k] = s.ranges
        if s.optimal:
            out["activations"][k] = s.activations
            out["forces"][k] = s.forces
    return out


def _write_atomically(path: str, arrays: Mapping[str, np.ndarray]) -> None:
    directory = os.path.dirname(path) or "."
    fd, partial = tempfile.mkstemp(prefix=os.path.basename(path) + ".", suffix=".partial", dir=directory)
    try:
        with os.fdopen(fd, "wb") as f:
            np.savez(f, **arrays)
            f.flush()
            os.fsync(f.fileno())
        os.replace(partial, path)  # atomic: readers see the old state or the whole result
    except BaseException:
        if os.path.exists(partial):
            os.remove(partial)
        raise


def _task(trial: Trial, out_dir: str) -> Optional[str]:
    """The cluster's unit of work: compute the trial and write it. Returns None, or the
    message of the trial's own error (a sinew.Error: rerunning it would fail the same way)."""
    error = os.path.join(out_dir, trial.name + ".error.txt")
    try:
        arrays = compute(trial)
    except sinew.Error as e:
        message = f"{type(e).__name__}: {e}"
        _write_text_atomically(error, message + "\n")
        return message
    _write_atomically(result_path(out_dir, trial.name), arrays)
    if os.path.exists(error):
        os.remove(error)
    return None


def _write_text_atomically(path: str, text: str) -> None:
    fd, partial = tempfile.mkstemp(prefix=os.path.basename(path) + ".", suffix=".partial", dir=os.path.dirname(path))
    with os.fdopen(fd, "w") as f:
        f.write(text)
    os.replace(partial, path)


def load_result(out_dir: str, name: str) -> Dict[str, np.ndarray]:
    """A written trial's arrays."""
    with np.load(result_path(out_dir, name), allow_pickle=False) as f:
        return {k: f[k] for k in f.files}


def _progress_printer(stream) -> Callable[[int, int, str], None]:
    def show(done: int, total: int, last: str) -> None:
        stream.write(f"\rsinew.distributed: {done}/{total} trials ({last})" + " " * 10)
        stream.flush()
        if done == total:
            stream.write("\n")
    return show


def run_trials(trials: Iterable[Trial], out_dir: str, client=None, *, progress: Union[bool, Callable] = True,
               retries: int = 3) -> Report:
    """Run the trials on a Dask cluster, one task per trial, and write their results.

    Args:
        trials: the trials (names unique; a name is the result's file name).
        out_dir: where ``<name>.npz`` results (and ``<name>.error.txt`` failures) are written.
        client: a ``distributed.Client`` (default: the current one).
        progress: True prints "k/n trials" to stderr; a callable(done, total, name) is called
            instead; False for none.
        retries: times a task is rerun after its worker died or it raised something other
            than a sinew error (a sinew error is the trial's own and is reported at once).

    Returns:
        A :class:`Report`. Trials already written are skipped; failed ones are rerun by the
        next call.
    """
    from distributed import as_completed, get_client

    start = time.monotonic()
    trials = list(trials)
    names = [t.name for t in trials]
    if len(set(names)) != len(names):
        raise sinew.InputError("trials: trial names must be unique (each is a result file)")
    os.makedirs(out_dir, exist_ok=True)
    client = client or get_client()
    pending = [t for t in trials if not os.path.exists(result_path(out_dir, t.name))]
    skipped = [t.name for t in trials if os.path.exists(result_path(out_dir, t.name))]
    show = _progress_printer(sys.stderr) if progress is True else (progress or None)
    futures = {client.submit(_task, t, out_dir, key=f"sinew-trial-{t.name}-{os.path.abspath(out_dir)}",
                             retries=retries, pure=False): t for t in pending}
    done: List[str] = []
    failed: Dict[str, str] = {}
    for future in as_completed(futures):
        trial = futures[future]
        if future.status == "error":  # not the trial's own error: retries exhausted
            error = future.exception()
            failed[trial.name] = f"{type(error).__name__}: {error}"
            _write_text_atomically(os.path.join(out_dir, trial.name + ".error.txt"), failed[trial.name] + "\n")
        elif future.result() is not None:
            failed[trial.name] = future.result()
        else:
            done.append(trial.name)
        if show:
            show(len(done) + len(failed), len(pending), trial.name)
    # Temporary files of tasks whose worker died while writing: their trials were rerun.
    for partial in glob.glob(os.path.join(out_dir, "*.partial")):
        os.remove(partial)
    return Report(done=done, skipped=skipped, failed=failed, seconds=time.monotonic() - start)
