# Type stubs of smc_depth (the compiled part smc_depth._core and the package around it).
from typing import Any, Literal, Sequence, overload

import numpy as np
import numpy.typing as npt

ArrayLike = npt.ArrayLike
Float64Array = npt.NDArray[np.float64]
ComplexArray = npt.NDArray[np.complex128]
PlaneName = Literal["bow", "stern"]
Mode = Literal["as_printed", "consistent", "linear"]

SOURCE_ROOT: str

class InputError(ValueError):
    file: str | None
    key: str
    line: int | None
    expected: str

class SolverError(RuntimeError): ...

class Model:
    name: str
    source_file: str
    @property
    def u(self) -> float: ...
    @property
    def A(self) -> Float64Array: ...
    @property
    def B(self) -> Float64Array: ...
    @property
    def delta_max(self) -> float: ...
    @property
    def second_order(self) -> dict[str, float | str]: ...
    @property
    def disturbance_inertia(self) -> Float64Array: ...
    @property
    def trim_shift_lever_ft(self) -> float: ...
    def disturbance_from_loads(self, force_lb: float, moment_lb_ft: float) -> tuple[float, float]: ...
    def replace(self, *, A: ArrayLike | None = ..., B: ArrayLike | None = ..., u: float | None = ...) -> Model: ...

class Design:
    @property
    def S(self) -> Float64Array: ...
    @property
    def K(self) -> Float64Array: ...
    @property
    def Ks(self) -> Float64Array: ...
    @property
    def eigenvalues(self) -> ComplexArray: ...
    method: str
    message: str
    used_qr_transform: bool
    invariance_residual: float
    riccati_relative_residual: float
    def law(self, eta: ArrayLike = ..., phi: ArrayLike = ..., planes: Sequence[PlaneName] = ...,
            delta_max: float = ...) -> Law: ...

class Law:
    def __init__(self, K: ArrayLike, *, S: ArrayLike | None = ..., Ks: ArrayLike | None = ...,
                 eta: ArrayLike = ..., phi: ArrayLike = ..., planes: Sequence[PlaneName] = ...,
                 delta_max: float = ...) -> None: ...
    @property
    def S(self) -> Float64Array: ...
    @property
    def K(self) -> Float64Array: ...
    @property
    def Ks(self) -> Float64Array: ...
    @property
    def eta(self) -> Float64Array: ...
    @property
    def phi(self) -> Float64Array: ...
    @property
    def planes(self) -> tuple[PlaneName, ...]: ...
    @property
    def delta_max(self) -> float: ...
    @property
    def family(self) -> Literal["sliding_mode", "state_feedback"]: ...
    @property
    def states(self) -> int: ...
    @property
    def controls(self) -> int: ...
    @property
    def design(self) -> Design | None: ...
    def with_eta(self, eta: ArrayLike) -> Law: ...

class SteadyState:
    mode: Mode
    eta: float
    ok: bool
    status: str
    drifting: bool
    w: float
    q: float
    theta: float
    z: float
    zI: float
    delta: float
    zdot: float
    sigma: float
    sign_sigma: int
    iterations: int
    max_equation_residual: float

class Simulation:
    status: str
    message: str
    @property
    def ok(self) -> bool: ...
    t_stopped: float
    steps: int
    rhs_evaluations: int
    t: Float64Array
    w: Float64Array
    q: Float64Array
    theta: Float64Array
    z: Float64Array
    x_e: Float64Array
    z_cmd: Float64Array
    delta_bow: Float64Array
    delta_stern: Float64Array
    F_d: Float64Array
    M_d: Float64Array
    zI: Float64Array | None
    F_d_filtered: Float64Array | None
    M_d_filtered: Float64Array | None
    sigma: Float64Array
    final_state: Float64Array
    @property
    def states(self) -> Float64Array: ...
    @property
    def planes(self) -> Float64Array: ...
    def __len__(self) -> int: ...

def default_model_path() -> str: ...
def load_model(path: str | Any | None = ...) -> Model: ...
def design_utkin(A: ArrayLike, B: ArrayLike, Q: ArrayLike | None = ..., *, poles: Sequence[complex] | None = ...,
                 force_qr: bool = ...) -> Design: ...
def lqr(A: ArrayLike, B: ArrayLike, Q: ArrayLike, R: ArrayLike) -> Design: ...
def gains_from_surface(A: ArrayLike, B: ArrayLike, S: ArrayLike) -> Design: ...
def build_law(model: Model, planes: Sequence[PlaneName] = ..., *,
              source: Literal["utkin_lqr", "lqr", "printed"] = ..., Q: ArrayLike | None = ...,
              R: ArrayLike | None = ..., S_T: ArrayLike | None = ..., K: ArrayLike | None = ...,
              integral: bool = ..., eta: ArrayLike = ..., phi: ArrayLike = ...,
              delta_max: float | None = ...) -> Law: ...
def steady_state(model: Model, law: Law, F_d: float, M_d: float, eta: float, mode: Mode = ..., *,
                 sign_sigma: int = ...) -> SteadyState: ...
def eta_crit(model: Model, law: Law, F_d: float, M_d: float, mode: Mode = ...) -> float: ...
def simulate(model: Model, law: Law, disturbance: ArrayLike = ..., t_end: float = ..., *,
             z_cmd: float = ..., depth_commands: ArrayLike | None = ..., initial_state: ArrayLike | None = ...,
             initial_integral: float = ..., sigma_offset: ArrayLike | None = ...,
             disturbance_gain: ArrayLike | None = ..., filter_cutoff: float | None = ...,
             sample_dt: float = ..., rtol: float = ..., atol: float = ..., initial_step: float = ...,
             max_step: float = ..., max_steps: int = ...) -> Simulation: ...

Scenario = str | Any  # a scenario file (str or os.PathLike) or its content as a dict

def run_scenario(scenario: Scenario | dict[str, Any], out: str | Any | None = ..., *,
                 base_dir: str | Any | None = ...) -> dict[str, Any]: ...

class EnsembleResult:
    result: dict[str, Any]
    aggregates: dict[str, Any]
    summary: str
    members_jsonl: list[str]
    members: Any  # pandas.DataFrame, or dict[str, numpy.ndarray] without pandas (as_frame=False)
    @property
    def cases(self) -> list[str]: ...
    @property
    def designs(self) -> list[str]: ...
    def statistics(self, metric: str, case: str | None = ..., design: str | None = ...) -> dict[str, Any]: ...
    def __len__(self) -> int: ...

def ensemble(scenario: Scenario | dict[str, Any], members: int | None = ..., threads: int | None = ..., *,
             out: str | Any | None = ..., base_dir: str | Any | None = ...,
             as_frame: bool = ...) -> EnsembleResult: ...
