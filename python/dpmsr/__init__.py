"""dpmsr: exact and fast DP-MSR runs, exact (r,s)-robustness, omniscient
adversaries and the theorems checked over graph families, from Python.

The work is done by the C++ libraries of the dpmsr suite (the extension
dpmsr._dpmsr); this package converts NetworkX graphs (any hashable node
labels), NumPy arrays and fractions.Fraction values. docs/python.md has a
worked example.

Errors: bad input raises dpmsr.InputError, a ValueError whose text is the
CLI's "FIELD: what is wrong". Long calls release the GIL and stop on
Ctrl-C (SIGINT) within a second, raising KeyboardInterrupt.
"""

from __future__ import annotations

import dataclasses
import json
import os
import warnings
from fractions import Fraction
from typing import Any, Dict, Hashable, Iterable, Iterator, List, Optional, Sequence, Tuple

import numpy as np

from . import _dpmsr
from ._dpmsr import InputError

__all__ = [
    "InputError",
    "Scenario",
    "SimulationResult",
    "RobustnessResult",
    "AttackResult",
    "VerifyResult",
    "simulate",
    "robustness",
    "attack",
    "verify",
    "examples",
]


def _fraction(text: str) -> Fraction:
    return Fraction(text)


def _number_text(value: Any) -> Any:
    """A scenario number as the JSON reader takes it exactly: a Fraction as
    "p/q", a float by its exact value (every double is a dyadic rational),
    an int or a string as it is."""
    if isinstance(value, bool):
        raise InputError(f"expected a number, got {value!r}")
    if isinstance(value, Fraction):
        return str(value)
    if isinstance(value, float):
        return str(Fraction(value))
    if isinstance(value, (int, str)):
        return value if isinstance(value, str) else str(value)
    if isinstance(value, np.integer):
        return str(int(value))
    if isinstance(value, np.floating):
        return str(Fraction(float(value)))
    return value


class _Graph:
    """A graph as the C++ side takes it: n agents and 0-based arcs (j, i),
    agent i receiving agent j, with the node labels of agents 0..n-1."""

    def __init__(self, labels: List[Hashable], edges: List[Tuple[int, int]]):
        self.labels = labels
        self.edges = edges
        self.index = {label: a for a, label in enumerate(labels)}

    @property
    def n(self) -> int:
        return len(self.labels)

    def label_set(self, agents: Iterable[int]) -> frozenset:
        return frozenset(self.labels[a] for a in agents)

    def label_list(self, agents: Iterable[int]) -> list:
        return [self.labels[a] for a in agents]

    def agent(self, label: Hashable, field: str) -> int:
        try:
            return self.index[label]
        except (KeyError, TypeError):
            raise InputError(f"{field}: {label!r} is not a node of the graph") from None


def _from_networkx(graph) -> _Graph:
    labels = list(graph.nodes)
    index = {label: a for a, label in enumerate(labels)}
    edges = []
    for u, v in graph.edges():
        if u == v:
            raise InputError(f"graph: self-loop at node {u!r}")
        edges.append((index[u], index[v]))
        if not graph.is_directed():
            edges.append((index[v], index[u]))
    return _Graph(labels, edges)


def _graph_of(graph, *, undirected: bool = False, format: Optional[str] = None) -> List[_Graph]:
    """The graphs `graph` names: a NetworkX Graph (both directions) or
    DiGraph (its arcs), an edge array of rows (j, i) (a NumPy array or a
    sequence of pairs: i receives j; undirected: both), a Scenario, or a
    file path (scenario, edge list, graph6 or digraph6; agents 1..n)."""
    if hasattr(graph, "is_directed") and hasattr(graph, "nodes"):
        return [_from_networkx(graph)]
    if isinstance(graph, Scenario):
        info = graph._info
        return [_Graph(list(graph.labels), [tuple(e) for e in info["edges"]])]
    if isinstance(graph, (str, os.PathLike)):
        path = os.fspath(graph)
        text = _dpmsr.read_file(path)
        return [
            _Graph(list(range(1, n + 1)), [tuple(e) for e in edges])
            for n, edges in _dpmsr.read_graphs(text, path, format, undirected)
        ]
    rows = np.asarray(graph)
    if rows.ndim != 2 or rows.shape[1] != 2:
        raise InputError(f"graph: expected a NetworkX graph, a file or an edge array of shape "
                         f"(m, 2), got shape {rows.shape}")
    labels: List[Hashable] = []
    index: Dict[Hashable, int] = {}
    edges = []
    for j, i in rows.tolist():
        for label in (j, i):
            if label not in index:
                index[label] = len(labels)
                labels.append(label)
        edges.append((index[j], index[i]))
        if undirected:
            edges.append((index[i], index[j]))
    return [_Graph(labels, edges)]


def _one_graph(graph, **kw) -> _Graph:
    graphs = _graph_of(graph, **kw)
    if len(graphs) != 1:
        raise InputError(f"graph: holds {len(graphs)} graphs; this call takes one")
    return graphs[0]


class Scenario:
    """A scenario of the JSON format (docs/scenario-format.md), as `dpmsr
    simulate` reads it. `labels` maps agents 1..n (index 0..n-1) to the node
    labels of the NetworkX graph it was built from (1..n otherwise)."""

    def __init__(self, core, labels: Optional[Sequence[Hashable]] = None):
        self._core = core
        self._info = core.info()
        n = self._info["agents"]
        self.labels: Tuple[Hashable, ...] = tuple(labels) if labels is not None else tuple(
            range(1, n + 1))

    @classmethod
    def from_json(cls, text_or_path) -> "Scenario":
        """A scenario from JSON text, or from the file at a path (str or
        os.PathLike; text is told from a path by its first character '{')."""
        if isinstance(text_or_path, os.PathLike) or (
                isinstance(text_or_path, str) and not text_or_path.lstrip().startswith("{")):
            return cls(_dpmsr._Scenario.from_file(os.fspath(text_or_path)))
        if isinstance(text_or_path, bytes):
            text_or_path = text_or_path.decode("utf-8")
        return cls(_dpmsr._Scenario.from_text(text_or_path, "scenario"))

    @classmethod
    def example(cls, name: str) -> "Scenario":
        """An embedded example (examples/NAME.json): see dpmsr.examples()."""
        return cls(_dpmsr._Scenario.example(name))

    @classmethod
    def from_networkx(cls, graph, **parameters) -> "Scenario":
        """A scenario on a NetworkX graph: a Graph is read as both
        directions, a DiGraph as its arcs (u, v): v receives u. The other
        keys of the scenario format are keyword arguments (T, alpha, f, x0,
        v0, malicious, steps, ...); numbers may be int, Fraction, float
        (its exact value) or str ("0.3" is 3/10). Per-agent values (x0, v0,
        delta) are a sequence in node order or a dict keyed by node label;
        `malicious` and `updates` are dicts keyed by node label, and agent
        lists inside them (targets, up, down) hold node labels."""
        g = _from_networkx(graph)
        doc: Dict[str, Any] = {"agents": g.n, "edges": [[j + 1, i + 1] for j, i in g.edges]}
        for key, value in parameters.items():
            doc[key] = _scenario_value(key, value, g)
        return cls(_dpmsr._Scenario.from_text(json.dumps(doc), "scenario"), g.labels)

    def to_json(self) -> str:
        """The scenario in the JSON format (agents numbered 1..n)."""
        return self._core.to_json()

    @property
    def num_agents(self) -> int:
        return self._info["agents"]

    @property
    def edges(self) -> List[Tuple[Hashable, Hashable]]:
        """The arcs (j, i), i receiving j, as node labels."""
        return [(self.labels[j], self.labels[i]) for j, i in self._info["edges"]]

    @property
    def T(self) -> Fraction:
        return _fraction(self._info["T"])

    @property
    def alpha(self) -> Fraction:
        return _fraction(self._info["alpha"])

    @property
    def f(self) -> int:
        return self._info["f"]

    @property
    def steps(self) -> Optional[int]:
        return self._info["steps"]

    @property
    def malicious(self) -> List[Hashable]:
        """The malicious agents, as node labels."""
        return [self.labels[a] for a in self._info["malicious"]]

    def to_networkx(self):
        """The scenario's graph as a NetworkX DiGraph on its node labels."""
        import networkx as nx
        g = nx.DiGraph()
        g.add_nodes_from(self.labels)
        g.add_edges_from(self.edges)
        return g

    def __repr__(self) -> str:
        return (f"Scenario({self.num_agents} agents, {len(self._info['edges'])} edges, "
                f"f = {self.f}, steps = {self.steps})")


_PER_AGENT = ("x0", "v0", "delta")


def _scenario_value(key: str, value: Any, g: _Graph) -> Any:
    if key in _PER_AGENT and isinstance(value, dict):
        missing = [label for label in g.labels if label not in value]
        if missing:
            raise InputError(f"{key}: no value for node {missing[0]!r}")
        value = [value[label] for label in g.labels]
    if key in _PER_AGENT and isinstance(value, (list, tuple, np.ndarray)):
        return [_number_text(x) for x in list(value)]
    if key in ("malicious", "updates") and isinstance(value, dict):
        out = {}
        for label, spec in value.items():
            agent = g.agent(label, key)
            spec = dict(spec)
            for field in ("targets", "up", "down"):
                if field in spec:
                    spec[field] = [g.agent(x, f"{key}.{field}") + 1 for x in spec[field]]
            for field in ("positions",):
                if field in spec:
                    spec[field] = [_number_text(x) for x in spec[field]]
            for field in ("value", "lo", "hi"):
                if field in spec:
                    spec[field] = _number_text(spec[field])
            out[str(agent + 1)] = spec
        return out
    if key in ("T", "alpha"):
        return _number_text(value)
    return value


def examples() -> List[str]:
    """The names of the embedded examples (Scenario.example)."""
    return list(_dpmsr.example_names())


@dataclasses.dataclass
class SimulationResult:
    """A run of simulate(). x and v: float64 arrays (written steps x
    selected agents) of the positions x_i[k] and velocities v_i[k] (the exact
    engine's rounded to nearest); k: the written steps; agents: their node
    labels. The safety interval (S, or S_tau for asynchronous or delayed
    runs), the spreads and speeds are exact Fractions (the fast engine's
    doubles read exactly). loop_seconds: the run loop's wall time, as
    `dpmsr simulate --timing` measures it. exact_x, exact_v: the exact
    engine's values as Fractions (lists of rows), with exact=True."""
    engine: str
    x: np.ndarray
    v: np.ndarray
    k: np.ndarray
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
    exact_x: Optional[List[List[Fraction]]] = None
    exact_v: Optional[List[List[Fraction]]] = None


def simulate(scenario: Scenario, engine: str = "exact", steps: Optional[int] = None,
             every: int = 1, agents: Optional[Iterable[Hashable]] = None,
             exact: bool = False) -> SimulationResult:
    """Runs `scenario` as `dpmsr simulate` does on the exact (GMP rationals)
    or the fast (double) engine: `steps` overrides the scenario's, `every`
    writes k = 0, N, 2N, ... and the last step, `agents` (node labels) the
    agents written (default all). Adaptive malicious strategies run on the
    exact engine first and are frozen. exact=True (exact engine) also
    returns the values as Fractions. Warnings of the CLI become
    UserWarning."""
    if not isinstance(scenario, Scenario):
        raise TypeError(f"scenario: expected a dpmsr.Scenario, got {type(scenario).__name__}")
    chosen = None
    if agents is not None:
        index = {label: a for a, label in enumerate(scenario.labels)}
        chosen = []
        for label in agents:
            if label not in index:
                raise InputError(f"agents: {label!r} is not an agent of the scenario")
            chosen.append(index[label])
    d = _dpmsr.simulate(scenario._core, engine, steps, every, chosen, exact)
    for w in d["warnings"]:
        warnings.warn(w, UserWarning, stacklevel=2)
    labels = [scenario.labels[a] for a in d["agents"]]
    lo, hi = (_fraction(t) for t in d["final_range"])
    ilo, ihi = (_fraction(t) for t in d["initial_range"])
    width = len(labels)

    def rows(values):
        return [[_fraction(t) for t in values[w * width:(w + 1) * width]]
                for w in range(len(values) // width if width else 0)]

    exit_ = d["first_exit"]
    return SimulationResult(
        engine=engine,
        x=d["x"],
        v=d["v"],
        k=np.asarray(d["k"], dtype=np.int64),
        agents=labels,
        safety_interval=tuple(_fraction(t) for t in d["safety_interval"]),
        stayed_inside=d["inside"],
        first_exit=None if exit_ is None else (exit_[0], scenario.labels[exit_[1]]),
        final_spread=hi - lo,
        initial_spread=ihi - ilo,
        final_range=(lo, hi),
        max_speed=_fraction(d["max_speed"]),
        agreed=d["agreed"],
        asynchronous=d["asynchronous"],
        frozen=d["frozen"],
        loop_seconds=d["loop_seconds"],
        exact_x=rows(d["exact_x"]) if exact else None,
        exact_v=rows(d["exact_v"]) if exact else None,
    )


@dataclasses.dataclass
class Certificate:
    """A pair (S1, S2) of disjoint nonempty node sets with X^r_S1 != S1,
    X^r_S2 != S2 and |X^r_S1| + |X^r_S2| < s: the graph is not
    (r,s)-robust. Node labels; re-checked from scratch by the independent
    checker before it is returned."""
    r: int
    S1: frozenset
    S2: frozenset
    X1: frozenset
    X2: frozenset


@dataclasses.dataclass
class Proof:
    """A sufficient condition that proved robustness without search:
    "minimum in-degree" ((r,s)-robust for every s) or "percolating seed"
    (r-robust; `seed` the node labels). Re-checked before it is
    returned."""
    condition: str
    r: int
    seed: Optional[List[Hashable]] = None


@dataclasses.dataclass
class RobustnessResult:
    """The answer of robustness(). With r: `robust` (None when undecided
    within the time limit or interrupted), `certificate` when not robust,
    `proofs` when a sufficient condition proved it. Without r: `profile`, a
    dict from r to the largest s with (r,s)-robustness (0: not r-robust),
    `max_r`, `certificates` (r -> the pair against (r, profile[r] + 1)) and
    `proofs`; when undecided, `profile_bounds` r -> (lo, hi) and
    `max_r_bounds`."""
    agents: int
    edges: int
    seconds: float
    r: Optional[int] = None
    s: Optional[int] = None
    robust: Optional[bool] = None
    certificate: Optional[Certificate] = None
    proofs: List[Proof] = dataclasses.field(default_factory=list)
    profile: Optional[Dict[int, int]] = None
    max_r: Optional[int] = None
    certificates: Dict[int, Certificate] = dataclasses.field(default_factory=dict)
    profile_bounds: Optional[Dict[int, Tuple[int, int]]] = None
    max_r_bounds: Optional[Tuple[int, int]] = None
    decided: bool = True


def _certificate(d, g: _Graph) -> Certificate:
    return Certificate(d["r"], g.label_set(d["S1"]), g.label_set(d["S2"]), g.label_set(d["X1"]),
                       g.label_set(d["X2"]))


def _proof(d, g: _Graph) -> Proof:
    return Proof(d["condition"], d["r"], g.label_list(d["seed"]) if "seed" in d else None)


def robustness(graph, r: Optional[int] = None, s: Optional[int] = None, profile: bool = False,
               time_limit: Optional[float] = None, algorithm: str = "portfolio", *,
               undirected: bool = False, format: Optional[str] = None) -> RobustnessResult:
    """Exact (r,s)-robustness as `dpmsr robustness` decides it: with r (and
    s, default 1) the decision, else (or with profile=True) the profile.
    `graph`: a NetworkX Graph (both directions) or DiGraph, an edge array
    of rows (j, i) (i receives j; undirected=True: both), a Scenario, or a
    file (one graph; `format` scenario, edgelist, graph6 or digraph6,
    default guessed). `time_limit` seconds: then an undecided answer with
    the bounds proven; `algorithm` portfolio, bnb, sat or exhaustive."""
    if r is not None and profile:
        raise InputError("profile: give either r (and s) or profile")
    g = _one_graph(graph, undirected=undirected, format=format)
    d = _dpmsr.robustness(g.n, g.edges, r, s, algorithm, time_limit)
    proofs = [_proof(p, g) for p in d.get("proofs", [])]
    if r is not None:
        return RobustnessResult(
            agents=d["agents"], edges=d["edges"], seconds=d["seconds"], r=d["r"], s=d["s"],
            robust=d["robust"],
            certificate=_certificate(d["certificate"], g) if "certificate" in d else None,
            proofs=proofs, decided=d["robust"] is not None)
    result = RobustnessResult(
        agents=d["agents"], edges=d["edges"], seconds=d["seconds"], proofs=proofs,
        certificates={rr: _certificate(c, g) for rr, c in d["certificates"].items()},
        decided=d["complete"])
    if d["complete"]:
        result.profile = {i + 1: s_ for i, s_ in enumerate(d["s_upper"])}
        result.max_r = d["max_r_bounds"][1]
    else:
        result.profile_bounds = {
            i + 1: (lo, hi) for i, (lo, hi) in enumerate(zip(d["s_lower"], d["s_upper"]))
        }
        result.max_r_bounds = tuple(d["max_r_bounds"])
    return result


@dataclasses.dataclass
class AttackResult:
    """What attack() showed: the malicious agents (node labels) and how they
    were chosen, the exact spreads of the normal positions, whether they
    stayed inside the safety interval and agreed (final spread at most
    1/1000 of the initial), the necessity attack's certificate and whether
    its groups stayed frozen, and `frozen`: the attack frozen into an
    ordinary scenario that simulate() reruns on either engine."""
    frozen: Scenario
    malicious: List[Hashable]
    chosen_by: str
    steps: int
    initial_spread: Fraction
    final_spread: Fraction
    max_speed: Fraction
    stayed_inside: bool
    agreed: bool
    certificate: Optional[Certificate] = None
    groups_frozen: Optional[bool] = None
    groups_at: Optional[Tuple[Fraction, Fraction]] = None


def attack(graph, f: int, strategy: str, *, model: str = "f-total",
           malicious: Optional[Iterable[Hashable]] = None, tau: Optional[int] = None,
           objective: str = "spread", horizon: int = 1, timing: str = "scenario",
           side: str = "up", steps: Optional[int] = None, seed: int = 1,
           undirected: bool = False, format: Optional[str] = None) -> AttackResult:
    """The omniscient adversary of `dpmsr attack` on a graph (as for
    robustness()) or a Scenario: `strategy` constant, random, necessity,
    inside-trim, two-faced or worst-case; `malicious` node labels (default:
    the necessity certificate's X sets, or the f agents rated worst); `tau`:
    staggered asynchronous updates (--async --tau); `steps` default the
    scenario's, else 100. Errors name the CLI's options (--f, --malicious,
    ...), as `dpmsr attack` does."""
    scenario_core = None
    if isinstance(graph, Scenario):
        g = _Graph(list(graph.labels), [tuple(e) for e in graph._info["edges"]])
        scenario_core = graph._core
    else:
        g = _one_graph(graph, undirected=undirected, format=format)
    listed = ""
    if malicious is not None:
        listed = ",".join(str(g.agent(label, "--malicious") + 1) for label in malicious)
    d = _dpmsr.attack(g.n, g.edges, scenario_core, f, strategy, model, listed, tau, objective,
                      horizon, timing, side, steps, seed)
    return AttackResult(
        frozen=Scenario(d["frozen"], g.labels),
        malicious=g.label_list(d["malicious"]),
        chosen_by=d["chosen_by"],
        steps=d["steps"],
        initial_spread=_fraction(d["initial_spread"]),
        final_spread=_fraction(d["final_spread"]),
        max_speed=_fraction(d["max_speed"]),
        stayed_inside=d["inside"],
        agreed=d["agreed"],
        certificate=_certificate(d["certificate"], g) if "certificate" in d else None,
        groups_frozen=d.get("groups_frozen"),
        groups_at=tuple(_fraction(t) for t in d["groups_at"]) if "groups_at" in d else None,
    )


@dataclasses.dataclass
class VerifyResult:
    """One graph's verdict from verify(), as a line of `dpmsr verify
    --json`: its class, what was checked, the runs (decided in doubles,
    in long double, in 192 bits, exact), whether the theorem's claim held and else the violation with
    its frozen counterexample (a Scenario), and the gap search's outcome
    (async)."""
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


def _verify_inputs(graphs) -> Iterator[Tuple[Any, Optional[int], _Graph]]:
    """(what the graph was given as, its input line, the graph)."""
    if isinstance(graphs, (str, os.PathLike)):
        with open(os.fspath(graphs), encoding="latin-1") as lines:
            yield from _verify_inputs(lines)
        return
    line = 0
    for item in graphs:
        line += 1
        if isinstance(item, bytes):
            item = item.decode("latin-1")
        if isinstance(item, str):
            text = item.rstrip("\r\n ")
            if not text:
                continue
            n, edges = _dpmsr.parse_graph_line(text, f"graphs:{line}")
            yield text, line, _Graph(list(range(1, n + 1)), [tuple(e) for e in edges])
        else:
            yield item, None, _one_graph(item)


def verify(graphs, theorem: str, f: int, *, steps: int = 3000, freeze_steps: int = 400,
           tau_max: int = 3, arithmetic: str = "certified",
           initial_states: str = _dpmsr.DEFAULT_INITIAL_STATES,
           random_states: int = _dpmsr.DEFAULT_RANDOM_STATES,
           look_ahead: int = _dpmsr.DEFAULT_LOOK_AHEAD,
           steps_per_tau: int = _dpmsr.DEFAULT_STEPS_PER_TAU) -> Iterator[VerifyResult]:
    """Checks Theorem NecSufSynch (theorem="sync") or Theorem DelaySuf and
    the search of its gap ("async") on every graph, as `dpmsr verify` with
    the same options and defaults (docs/verification.md): a generator of
    one VerifyResult per graph. `graphs`: an iterable of
    NetworkX graphs (or anything robustness() takes), of graph6 / digraph6
    lines (a nauty stream: a file object, subprocess output, a list), or
    the path of such a file."""
    for given, line, g in _verify_inputs(graphs):
        d = _dpmsr.verify(g.n, g.edges, theorem, f, steps, freeze_steps, tau_max, arithmetic,
                          initial_states, random_states, look_ahead, steps_per_tau)
        counterexample = d["counterexample"]
        yield VerifyResult(
            graph=given, line=line, agents=d["agents"], graph_class=d["class"],
            checked=list(d["checked"]), runs=d["runs"], runs_in_doubles=d["runs_in_doubles"],
            runs_in_long_double=d["runs_in_long_double"], runs_in_192_bits=d["runs_in_192_bits"],
            runs_exact=d["runs_exact"], holds=d["holds"], violation=d["violation"],
            counterexample=None if counterexample is None else Scenario(counterexample, g.labels),
            gap=d.get("gap"), seconds=d["seconds"])
