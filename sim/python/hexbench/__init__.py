"""hexbench: the compliant flexure hexapod testbench, from Python.

    import hexbench
    hexapod = hexbench.Hexapod.load("scenarios/hexapod.yaml")
    lengths = hexapod.ik(hexapod.home_pose + [0, 0, 1e-3, 0, 0, 0])     # m
    ws = hexbench.CompliantModel(hexapod).workspace()
    solution = ws.solve(hexapod.home_pose, elevation_deg=45)            # raises NotConverged
    command = ws.compensate(hexapod.home_pose, elevation_deg=45)
    modes = ws.modes()
    hexbench.run("scenarios/modes.yaml", out="results")
    tables = hexbench.read("results/modes")

Every number is SI (m, rad, N, N/m, kg, Hz); a pose is [x, y, z, alpha, beta, gamma] of the pivot in
the base frame, R = Rz(gamma) Ry(beta) Rx(alpha). A Workspace belongs to the thread that made it.
"""

from ._core import (  # noqa: F401
    CompliantModel,
    Compensation,
    Hexapod,
    Load,
    Modes,
    Solution,
    Workspace,
    __version__,
    revision,
    unit_of,
)
from ._errors import (  # noqa: F401
    ConfigError,
    FeaFailed,
    HexbenchError,
    InvalidGeometry,
    InvalidParameters,
    LimitError,
    NotConverged,
    Problem,
    ScenarioError,
    ThreadError,
    UnstableEquilibrium,
)
from .results import Outcome, Table, read, run  # noqa: F401
