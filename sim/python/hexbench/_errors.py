"""hexbench's exceptions. The C++ side raises them with their data (sim/python/errors.cc)."""

from typing import NamedTuple


class HexbenchError(Exception):
    """Base of every error hexbench raises on purpose."""


class Problem(NamedTuple):
    """One problem of a configuration at one place (file and line are 0/'' when it has none)."""

    file: str
    line: int
    column: int
    key: str
    value: str
    message: str


class ConfigError(HexbenchError, ValueError):
    """A configuration (a hexapod or scenario file, a value given to a function) is wrong.

    ``str(error)`` is what the command line prints, one problem per line. ``problems`` holds every
    problem as a :class:`Problem`; ``file``, ``line``, ``key`` and ``message`` are the first's.
    """

    def __init__(self, text, problems=()):
        super().__init__(text)
        self.problems = list(problems)
        first = self.problems[0] if self.problems else Problem("", 0, 0, "", "", text)
        self.file, self.line, self.column = first.file, first.line, first.column
        self.key, self.value, self.message = first.key, first.value, first.message


class InvalidGeometry(HexbenchError, ValueError):
    """Parameters that describe no hexapod; ``problems`` lists each as a sentence."""

    def __init__(self, text, problems=()):
        super().__init__(text)
        self.problems = list(problems)


class InvalidParameters(HexbenchError, ValueError):
    """Parameters a model cannot take (a hinge, a material); ``problems`` lists each."""

    def __init__(self, text, problems=()):
        super().__init__(text)
        self.problems = list(problems)


class LimitError(HexbenchError, ValueError):
    """A commanded pose beyond the hexapod's strokes or hinge stops (the rigid kinematics'
    check, as the command line refuses such a pose). ``violations`` lists each as a sentence;
    ``check_limits=False`` solves it anyway."""

    def __init__(self, text, violations=()):
        super().__init__(text)
        self.violations = list(violations)


class NotConverged(HexbenchError, RuntimeError):
    """A solve that did not converge. It gives no result, only why and its counts.

    Attributes: ``status`` ("max iterations", "singular", "non-finite", ...), ``iterations``,
    ``residual`` (the largest generalized residual, N or N·m, for a static solve; the largest leg
    length error, m, for forward kinematics; the translation error, m, for a compensation, whose
    message gives the rotation's too), ``last_step`` (m or rad) and ``jacobian_builds``.
    """

    def __init__(self, text, status="", iterations=0, residual=float("nan"), last_step=float("nan"),
                 jacobian_builds=0):
        super().__init__(text)
        self.status, self.iterations, self.residual = status, iterations, residual
        self.last_step, self.jacobian_builds = last_step, jacobian_builds


class UnstableEquilibrium(HexbenchError, RuntimeError):
    """The equilibrium is unstable (its tangent stiffness is not positive definite): no modes."""


class ThreadError(HexbenchError, RuntimeError):
    """A Workspace used from a thread other than the one that made it."""


class FeaFailed(HexbenchError, RuntimeError):
    """A hinge given by its geometry could not be solved by the FEA (gmsh, CalculiX)."""


class ScenarioError(HexbenchError):
    """A scenario run that did not succeed, as the command line's non-zero exit.

    ``outcomes`` holds every scenario's :class:`hexbench.Outcome`; ``exit_code`` is the code
    ``hexbench run`` would have exited with (2 bad input, 4 failed solves or a failed FEA, 1 internal error).
    """

    def __init__(self, text, outcomes=(), exit_code=1):
        super().__init__(text)
        self.outcomes = list(outcomes)
        self.exit_code = exit_code
