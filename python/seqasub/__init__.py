"""seqasub from Python: compile hierarchy files, run them against the simulator or a Python
backend, replay logs. The engine is the same Rust code as the `seqasub` command line.

    >>> import seqasub
    >>> tree = seqasub.load("hierarchies/hand_table.hier")
    >>> run = seqasub.run(tree, truth={"z": "70 cm"})
    >>> run["succeeded"], run.particles.shape
    (True, (1000, 1))
"""

from typing import Any, Callable, Optional, Protocol, Union

import html as _html
import os

import numpy as np

from . import _seqasub
from ._seqasub import CompileError, Tree, compile, load, replay

__all__ = ["Backend", "CompileError", "Run", "Tree", "compile", "experiment", "load", "replay", "run", "view"]


class Backend(Protocol):
    """A contact backend for `seqasub.run(tree, backend=...)`: its dicts are the protocol's
    messages (docs/protocol.md). `execute` gets an `execute` request (the motion, its guards)
    and returns an `observation`; `reach` gets a `goal` request and returns `reached`."""

    def execute(self, request: dict[str, Any]) -> dict[str, Any]: ...

    def reach(self, request: dict[str, Any]) -> dict[str, Any]: ...


class Run(dict):  # type: ignore[type-arg]
    """The outcome of `seqasub.run`: the report `seqasub run --format json` prints, as a dict
    (so `json.dumps(run)` and `run["posterior"]` work as they always did), with the final belief
    and its history as numpy arrays.

    - `particles`: the final belief's particles, an N x P array (P parameters in the order of
      `names`; a discrete parameter as its value's index).
    - `weights`: their normalised weights, N values adding up to 1.
    - `names`: the parameters' names, the columns of `particles`.
    - `history`: a dict of arrays: `step` (0 for the prior, then each primitive action), and
      `mean` and `std` (one row per step, one column per parameter), in SI units.
    """

    particles: np.ndarray
    weights: np.ndarray
    names: list[str]
    history: dict[str, np.ndarray]

    _log: str

    def _repr_html_(self) -> str:
        """The viewer's page of the run (`seqasub.view`), inline in a notebook: in an iframe, so
        that its script and styles stay its own."""
        page = view(self)
        return (
            f'<iframe srcdoc="{_html.escape(page, quote=True)}" '
            'style="width: 100%; height: 820px; border: 0;" title="seqasub run"></iframe>'
        )

    def __repr__(self) -> str:
        state = "localised" if self.get("succeeded") else "NOT localised"
        steps = self.get("primitive_actions", 0)
        return f"<seqasub.Run: {state} after {steps} primitive action{'s' if steps != 1 else ''}, {len(self.weights)} particles>"


def run(
    tree: Tree,
    *,
    backend: Union[str, Backend, None] = None,
    seed: Optional[int] = None,
    truth: Optional[dict[str, Union[float, str]]] = None,
    particles: Optional[int] = None,
    policy: str = "hierarchical",
    log: Optional[str] = None,
    on_event: Optional[Callable[[dict[str, Any]], None]] = None,
) -> Run:
    """Run a compiled tree, as `seqasub run` does, and return a `Run`: the dict that
    `seqasub run --format json` prints for the same inputs, with the final belief as numpy arrays.

    - `backend`: None or "sim" for the built-in simulator (the truth from `truth`, the rest drawn
      from the prior with the seed); else an object with `execute(request)` and `reach(request)`
      taking and returning the protocol's messages as dicts (docs/protocol.md).
    - `seed`: the run's seed; None takes the file's `belief { seed }` (0 if it has none), as the
      command line does.
    - `truth`: parameters by name, each a number in SI units or a text with a unit ("70 cm",
      "15 deg"), or a discrete parameter's value by name ("mug"), as `--truth` takes them.
    - `particles`: the particle count (the file's when None).
    - `policy`: "hierarchical" (SeqASUB), "flat", "pomdp-qmdp", "dual-execution" or "random".
    - `log`: a path to write the run log to (what `seqasub view` and `seqasub replay` read).
    - `on_event`: called with every event of the log, as a dict, while the run goes on.

    Raises ValueError for a bad argument (naming it), RuntimeError when the run stops at a fault
    (a backend's error, an infeasible motion), and whatever `on_event` or the backend raised.
    """
    report, dim, particle_bytes, weight_bytes, steps, means, stds, log_text = _seqasub.run(
        tree,
        backend=backend,
        seed=seed,
        truth=truth,
        particles=particles,
        policy=policy,
        log=log,
        on_event=on_event,
    )
    out = Run(report)
    names = [p["name"] for p in tree.parameters]
    weights = np.frombuffer(weight_bytes, dtype="<f8").copy()
    out.weights = weights
    out.particles = np.frombuffer(particle_bytes, dtype="<f8").copy().reshape(len(weights), dim)
    out.names = names
    out.history = {
        "step": np.asarray(steps, dtype=np.int64),
        "mean": np.frombuffer(means, dtype="<f8").copy().reshape(len(steps), len(names)),
        "std": np.frombuffer(stds, dtype="<f8").copy().reshape(len(steps), len(names)),
    }
    out._log = log_text
    return out


def view(log_or_run: Union[str, "os.PathLike[str]", Run]) -> str:
    """The page `seqasub view` writes, as a string of HTML: of a run log's path, or of a `Run`
    (whose log `seqasub.run` keeps in memory). The log is run again against its own observations
    to recover the hypotheses of every step, as the command line does; a page that cannot show
    them says why at its top. Raises OSError when the log cannot be read, ValueError when it is
    not a log of this seqasub."""
    if isinstance(log_or_run, Run):
        page, _ = _seqasub.view(log_text=log_or_run._log)
    else:
        page, _ = _seqasub.view(log_path=os.fspath(log_or_run))
    return str(page)


def experiment(
    path: Union[str, "os.PathLike[str]"],
    *,
    policies: Optional[list[str]] = None,
    runs: int = 20,
    seed: int = 1,
    out: Optional[str] = None,
    particles: Optional[int] = None,
    budget: Optional[int] = None,
    tolerance: float = 0.01,
    jobs: Optional[int] = None,
    timing: bool = True,
    executor: Any = None,
    shards: Optional[int] = None,
) -> dict[str, Any]:
    """Many simulated runs of a file under several policies, as `seqasub experiment` makes them.
    Returns a dict: `summary` (summary.md's text), `runs` (runs.csv's rows as dicts),
    `failures` (the runs that stopped at a fault, with their message) and `files` (the names
    written to `out`; none when `out` is None).

    - `policies`: names as `--policies` takes them; None runs every policy the file allows.
    - `runs`, `seed`, `particles`, `budget`, `tolerance` (metres): as on the command line.
    - `jobs`: threads for the runs (None: every core; with an executor: 1 per shard).
    - `timing`: False writes 0 for the planning time, so that outputs repeat byte for byte.
    - `executor`: run the experiment's runs elsewhere: a `concurrent.futures.Executor` (a
      `ProcessPoolExecutor`, say) or a Dask `distributed.Client`, or anything with
      `submit(fn, *args)` returning a future with `.result()`. The runs are split into `shards`
      contiguous shards (as `--shard i/n`; default: the executor's workers, or its threads for a
      Dask client), each run by one task, and merged here as `seqasub experiment merge` merges
      them: the result and the files are byte-identical to one machine's (with `timing=False`).
      The workers must see the file (and its meshes) at `path`: a manifest records the file's
      hash, and shards of differing files are refused at the merge.

    Raises ValueError for a bad argument or a shard that cannot be merged, OSError when the
    file cannot be read or `out` written, CompileError when it does not compile.
    """
    options: dict[str, Any] = {
        "policies": policies,
        "runs": runs,
        "seed": seed,
        "particles": particles,
        "budget": budget,
        "tolerance": tolerance,
        "timing": timing,
    }
    if executor is None:
        if shards is not None:
            raise ValueError("shards needs an executor to run them on")
        return dict(_seqasub.experiment(os.fspath(path), out=out, jobs=jobs, **options))
    if shards is None:
        shards = _workers_of(executor)
    if not isinstance(shards, int) or shards < 1:
        raise ValueError(f"shards must be a positive whole number, not {shards!r}")
    count = min(shards, runs) if isinstance(runs, int) and runs >= 1 else shards
    futures = [
        executor.submit(_experiment_shard, os.fspath(path), options, 1 if jobs is None else jobs, i, count)
        for i in range(1, count + 1)
    ]
    try:
        parts = [f.result() for f in futures]
    except BaseException:
        for f in futures:
            f.cancel()
        raise
    failures = [failure for part in parts for failure in part["failures"]]
    merged = _seqasub.experiment_merge([part["parts"] for part in parts], failures, out=out)
    return dict(merged)


def _experiment_shard(path: str, options: dict[str, Any], jobs: int, i: int, n: int) -> dict[str, Any]:
    """Shard `i` of `n` of an experiment, run where the executor puts it: its failures and its
    data files (`parts`), for `experiment_merge`."""
    result = _seqasub.experiment(path, jobs=jobs, shard=(i, n), **options)
    return {"failures": result["failures"], "parts": result["parts"]}


def _workers_of(executor: Any) -> int:
    """How many tasks `executor` runs at once: a Dask client's threads, a pool's workers."""
    nthreads = getattr(executor, "nthreads", None)
    if callable(nthreads):
        try:
            return max(1, sum(int(n) for n in nthreads().values()))
        except Exception:
            pass
    workers = getattr(executor, "_max_workers", None)
    if isinstance(workers, int) and workers >= 1:
        return workers
    return os.cpu_count() or 1
