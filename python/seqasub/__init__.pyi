from typing import Any, Callable, Optional, Protocol, Union, final

import os

import numpy as np

__all__ = ["Backend", "CompileError", "Run", "Tree", "compile", "experiment", "load", "replay", "run", "view"]

class CompileError(Exception):
    """A file that does not compile. `str()` is the rendered text of `seqasub check`."""
    diagnostics: list[dict[str, Any]]
    """Each diagnostic: `code`, `message`, `line`, `column` (1-based), `help` (or None)."""

@final
class Tree:
    """A compiled hierarchy."""
    @property
    def parameters(self) -> list[dict[str, Any]]:
        """Each parameter: `name`, `prior` (`normal` or `uniform`, `mean`, `std`, `bounds`),
        `unit` (`m`, `rad` or ``), `doc`."""
    @property
    def tasks(self) -> list[dict[str, Any]]:
        """Each task: `name`, `kind` (`higher` or `lower`), `localizes`, `doc`, `root`."""
    def to_json(self) -> str:
        """The compiled tree as `seqasub parse --emit json` prints it."""

class Backend(Protocol):
    """A contact backend: its dicts are the protocol's messages (docs/protocol.md)."""
    def execute(self, request: dict[str, Any]) -> dict[str, Any]: ...
    def reach(self, request: dict[str, Any]) -> dict[str, Any]: ...

def compile(source: str, path: Optional[str] = None) -> Tree:
    """Compile a hierarchy's text; raises CompileError. `path` names it in messages and is
    where its mesh files are read from (below its directory, as the command line reads them)."""

def load(path: str) -> Tree:
    """Read and compile a hierarchy file and the mesh files it refers to, with the command
    line's limits and messages; raises OSError when a file cannot be read, CompileError on
    diagnostics."""

class Run(dict[str, Any]):
    """The outcome of `seqasub.run`: the report `seqasub run --format json` prints, as a dict,
    with the final belief and its history as numpy arrays."""
    particles: np.ndarray
    """The final belief's particles, N x P (the columns in the order of `names`)."""
    weights: np.ndarray
    """Their normalised weights (N, adding up to 1)."""
    names: list[str]
    """The parameters' names: the columns of `particles`."""
    history: dict[str, np.ndarray]
    """`step` (0: the prior), `mean` and `std` (a row per step, a column per parameter)."""
    def _repr_html_(self) -> str:
        """The viewer's page, inline in a notebook."""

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
    """Run the tree: a `Run`, the dict `seqasub run --format json` prints for the same inputs
    with the final belief as numpy arrays.

    `backend` is the built-in simulator when None or "sim", else an object with execute() and
    reach(); `seed` is the file's `belief { seed }` when None (0 if the file has none), as on
    the command line. `truth` gives parameters in SI units or as texts with a unit ("70 cm"),
    as `--truth` does."""

def view(log_or_run: Union[str, os.PathLike[str], Run]) -> str:
    """The page `seqasub view` writes, as HTML: of a run log's path, or of a `Run`."""

def replay(log_path: str) -> dict[str, Any]:
    """Run a log again against its own observations, with the checks of `seqasub replay`;
    raises ValueError (with its message) if the log was altered or diverges, OSError if it
    cannot be read."""

def experiment(
    path: Union[str, os.PathLike[str]],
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
    """Many simulated runs of a file under several policies (`seqasub experiment`): `summary`
    (summary.md's text), `runs` (runs.csv's rows), `failures`, and `files` written to `out`.
    With `executor` (a `concurrent.futures.Executor` or a Dask `distributed.Client`) the runs
    are split into `shards` and merged, byte-identical to one machine's result."""
