"""seqasub from Python: compile hierarchy files, run them against the simulator or a Python
backend, replay logs. The engine is the same Rust code as the `seqasub` command line."""

from ._seqasub import CompileError, Tree, compile, experiment, load, replay, run

__all__ = ["CompileError", "Tree", "compile", "experiment", "load", "replay", "run"]
