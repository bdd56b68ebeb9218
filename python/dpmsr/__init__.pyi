# Type stubs of the package dpmsr (python/dpmsr/__init__.py has the
# docstrings; docs/python.md the worked example).
import os
from fractions import Fraction
from typing import Any, Dict, Hashable, Iterable, Iterator, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

class InputError(ValueError): ...

GraphLike = Any  # a NetworkX Graph or DiGraph, an (m, 2) edge array, a Scenario, a path
PathLike = Union[str, os.PathLike]

class Scenario:
    labels: Tuple[Hashable, ...]
    @classmethod
    def from_json(cls, text_or_path: Union[str, bytes, os.PathLike]) -> Scenario: ...
    @classmethod
    def example(cls, name: str) -> Scenario: ...
    @classmethod
    def from_networkx(cls, graph: Any, **parameters: Any) -> Scenario: ...
    def to_json(self) -> str: ...
    def to_networkx(self) -> Any: ...
    @property
    def num_agents(self) -> int: ...
    @property
    def edges(self) -> List[Tuple[Hashable, Hashable]]: ...
    @property
    def T(self) -> Fraction: ...
    @property
    def alpha(self) -> Fraction: ...
    @property
    def f(self) -> int: ...
    @property
    def steps(self) -> Optional[int]: ...
    @property
    def malicious(self) -> List[Hashable]: ...

def examples() -> List[str]: ...

class SimulationResult:
    engine: str
    x: npt.NDArray[np.float64]
    v: npt.NDArray[np.float64]
    k: npt.NDArray[np.int64]
    agents: List[Hashable]
    safety_interval: Tuple[Fraction, Fraction]
    stayed_inside: bool
    first_exit: Optional[Tuple[int, Hashable]]
    final_spread: Fraction
    initial_spread: Fraction
    final_range: Tuple[Fraction, Fraction]
    max_speed: Fraction
    agreed: bool
    asynchronous: bool
    frozen: bool
    loop_seconds: float
    exact_x: Optional[List[List[Fraction]]]
    exact_v: Optional[List[List[Fraction]]]

def simulate(
    scenario: Scenario,
    engine: str = "exact",
    steps: Optional[int] = None,
    every: int = 1,
    agents: Optional[Iterable[Hashable]] = None,
    exact: bool = False,
) -> SimulationResult: ...

class Certificate:
    r: int
    S1: frozenset
    S2: frozenset
    X1: frozenset
    X2: frozenset

class Proof:
    condition: str
    r: int
    seed: Optional[List[Hashable]]

class RobustnessResult:
    agents: int
    edges: int
    seconds: float
    r: Optional[int]
    s: Optional[int]
    robust: Optional[bool]
    certificate: Optional[Certificate]
    proofs: List[Proof]
    profile: Optional[Dict[int, int]]
    max_r: Optional[int]
    certificates: Dict[int, Certificate]
    profile_bounds: Optional[Dict[int, Tuple[int, int]]]
    max_r_bounds: Optional[Tuple[int, int]]
    decided: bool

def robustness(
    graph: GraphLike,
    r: Optional[int] = None,
    s: Optional[int] = None,
    profile: bool = False,
    time_limit: Optional[float] = None,
    algorithm: str = "portfolio",
    *,
    undirected: bool = False,
    format: Optional[str] = None,
) -> RobustnessResult: ...

class AttackResult:
    frozen: Scenario
    malicious: List[Hashable]
    chosen_by: str
    steps: int
    initial_spread: Fraction
    final_spread: Fraction
    max_speed: Fraction
    stayed_inside: bool
    agreed: bool
    certificate: Optional[Certificate]
    groups_frozen: Optional[bool]
    groups_at: Optional[Tuple[Fraction, Fraction]]

def attack(
    graph: GraphLike,
    f: int,
    strategy: str,
    *,
    model: str = "f-total",
    malicious: Optional[Iterable[Hashable]] = None,
    tau: Optional[int] = None,
    objective: str = "spread",
    horizon: int = 1,
    timing: str = "scenario",
    side: str = "up",
    steps: Optional[int] = None,
    seed: int = 1,
    undirected: bool = False,
    format: Optional[str] = None,
) -> AttackResult: ...

class VerifyResult:
    graph: Any
    line: Optional[int]
    agents: int
    graph_class: str
    checked: List[str]
    runs: int
    runs_in_doubles: int
    runs_in_long_double: int
    runs_in_192_bits: int
    runs_exact: int
    holds: bool
    violation: Optional[str]
    counterexample: Optional[Scenario]
    gap: Optional[Dict[str, Any]]
    seconds: float

def verify(
    graphs: Union[Iterable[Any], PathLike],
    theorem: str,
    f: int,
    *,
    steps: int = 3000,
    freeze_steps: int = 400,
    tau_max: int = 3,
    arithmetic: str = "certified",
    initial_states: str = "uniform,clusters,one-apart,velocities,random",
    random_states: int = 2,
    look_ahead: int = 2,
    steps_per_tau: int = 1000,
) -> Iterator[VerifyResult]: ...
