"""The improve loop's exceptions; the command line maps each to its exit status (badgr_eval.cli)."""
from badgr_eval.schema import ExperimentError


class LoopError(ExperimentError):
    """A loop description that cannot be run; str() is one line naming the bad key (exit status 2)."""


class Refused(RuntimeError):
    """The loop refuses to go on (not enough disk space); exit status 3."""


class StageError(RuntimeError):
    """A stage failed (a tool exited non-zero); the message names the stage and its log (exit status 1)."""
