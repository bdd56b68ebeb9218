"""The Python module dpmsr against the dpmsr binary on the same inputs.

Every expected value comes from the CLI (its CSV, its --json lines, its
stderr summary and error lines) or from NetworkX and hand calculation,
never from the module. Run by ctest (label python) with the environment:
DPMSR_CLI the binary, DPMSR_EXAMPLES the examples folder, PYTHONPATH the
built package.
"""

import json
import os
import re
import signal
import subprocess
import threading
import time
from fractions import Fraction

import networkx as nx
import numpy as np
import pytest

import dpmsr

CLI = os.environ["DPMSR_CLI"]
EXAMPLES = os.environ["DPMSR_EXAMPLES"]
GENG = "nauty-geng"


def run_cli(*args, input=None, check=True):
    r = subprocess.run([CLI, *map(str, args)], input=input, capture_output=True, text=True)
    if check and r.returncode != 0:
        raise AssertionError(f"dpmsr {' '.join(map(str, args))}: exit {r.returncode}: {r.stderr}")
    return r


def cli_error(*args, input=None):
    """The CLI's error line without 'error: ', and its exit status."""
    r = run_cli(*args, input=input, check=False)
    lines = [l for l in r.stderr.splitlines() if l.startswith("error: ")]
    assert lines, f"dpmsr {args}: no error line (exit {r.returncode}): {r.stderr}"
    return lines[-1][len("error: "):], r.returncode


def read_csv(text):
    """{(k, agent): (x text, v text)} of a CLI trajectory."""
    rows = {}
    for line in text.splitlines()[1:]:
        k, agent, x, v = line.split(",")
        rows[int(k), int(agent)] = (x, v)
    return rows


def summary_interval(stderr):
    m = re.search(r"= \[(\S+), (\S+)\]  \(approx", stderr)
    return Fraction(m.group(1)), Fraction(m.group(2))


def fig1_graph(labels=None):
    """The paper's Fig. 1 digraph (examples/paper-sync-dpmsr.json): arcs
    j -> i, i receiving j, agents 1..5."""
    arcs = [(1, 2), (1, 4), (1, 5), (2, 1), (2, 3), (2, 4), (2, 5), (4, 1), (4, 2), (4, 3),
            (4, 5), (5, 3)]
    g = nx.DiGraph()
    g.add_nodes_from(range(1, 6))
    g.add_edges_from(arcs)
    if labels:
        g = nx.relabel_nodes(g, labels)
    return g


# ---- simulate --------------------------------------------------------------

EXAMPLE_STEPS = 40


@pytest.mark.parametrize("name", sorted(n[:-5] for n in os.listdir(EXAMPLES)
                                        if n.endswith(".json")))
@pytest.mark.parametrize("engine", ["exact", "fast"])
def test_simulate_examples_as_the_cli(name, engine):
    cli = run_cli("simulate", "--example", name, "--engine", engine, "--steps", EXAMPLE_STEPS,
                  "--csv", "-", "--every", 3)
    rows = read_csv(cli.stdout)
    result = dpmsr.simulate(dpmsr.Scenario.example(name), engine=engine, steps=EXAMPLE_STEPS,
                            every=3, exact=(engine == "exact"))
    ks = sorted({k for k, _ in rows})
    assert list(result.k) == ks
    n = dpmsr.Scenario.example(name).num_agents
    assert result.x.shape == (len(ks), n) and result.v.shape == (len(ks), n)
    for w, k in enumerate(ks):
        for a in range(n):
            x, v = rows[k, a + 1]
            if engine == "exact":
                assert result.exact_x[w][a] == Fraction(x)
                assert result.exact_v[w][a] == Fraction(v)
                # The nearest double of the exact value.
                assert result.x[w, a] == float(Fraction(x))
            else:
                # The shortest round-trip text reads back the same double.
                assert result.x[w, a] == float(x) and result.v[w, a] == float(v)
    assert result.safety_interval == summary_interval(cli.stderr)
    inside = re.search(r"normal agents inside the safety interval.*?: (yes|NO)", cli.stderr)
    assert result.stayed_inside == (inside.group(1) == "yes")
    assert result.agreed == ("agree to 1/1000" in cli.stderr)
    # The final spread of the normal agents, from the CLI's last row (the
    # examples have no offsets, so x-hat = x).
    scenario = json.loads(dpmsr.Scenario.example(name).to_json())
    malicious = {int(m) for m in scenario.get("malicious", {})}
    exact_value = Fraction if engine == "exact" else (lambda text: Fraction(float(text)))
    last = [exact_value(rows[ks[-1], a][0]) for a in range(1, n + 1) if a not in malicious]
    assert result.final_spread == max(last) - min(last)
    approx = re.search(r"final spread of normal positions at k = \d+: (\S+)", cli.stderr)
    assert float(result.final_spread) == pytest.approx(float(approx.group(1)), rel=1e-9, abs=1e-300)


def test_simulate_selects_agents_by_label():
    g = fig1_graph({1: "m", 2: ("b", 2), 3: 3.5, 4: frozenset({4}), 5: ("x", (1, 2))})
    example = json.loads(dpmsr.Scenario.example("paper-sync-dpmsr").to_json())
    scenario = dpmsr.Scenario.from_networkx(
        g, T="0.3", alpha=Fraction(367, 100), f=1, x0=example["x0"], v0=example["v0"],
        malicious={"m": {"positions": ["10"]}}, steps=12)
    assert scenario.malicious == ["m"]
    assert set(scenario.edges) == set(g.edges)
    cli = read_csv(run_cli("simulate", "--example", "paper-sync-dpmsr", "--steps", 12, "--csv",
                           "-", "--agents", "3,5").stdout)
    result = dpmsr.simulate(scenario, agents=[("x", (1, 2)), 3.5], exact=True)
    assert result.agents == [3.5, ("x", (1, 2))]  # ascending agent order, as the CLI writes them
    assert result.exact_x[-1] == [Fraction(cli[12, 3][0]), Fraction(cli[12, 5][0])]


def test_scenario_json_round_trip():
    s = dpmsr.Scenario.example("paper-async-dpmsr")
    again = dpmsr.Scenario.from_json(s.to_json())
    assert again.to_json() == s.to_json()
    path = os.path.join(EXAMPLES, "paper-async-dpmsr.json")
    assert dpmsr.Scenario.from_json(path).to_json() == s.to_json()
    assert s.T == Fraction(3, 10) and s.alpha == Fraction(367, 100)


# ---- robustness ------------------------------------------------------------

def geng(*args):
    return subprocess.run([GENG, "-q", *args], capture_output=True, text=True,
                          check=True).stdout.split()


def cli_profiles(lines, *extra):
    out = run_cli("robustness", "-", "--format", "graph6", "--profile", "--certificate", "--json",
                  *extra, input="\n".join(lines) + "\n").stdout
    return [json.loads(l) for l in out.splitlines()]


def cli_pair(c):
    return {k: frozenset(c[k]) for k in ("S1", "S2", "X1", "X2")}


def module_pair(c, shift=1):
    return {"S1": frozenset(a + shift for a in c.S1), "S2": frozenset(a + shift for a in c.S2),
            "X1": frozenset(a + shift for a in c.X1), "X2": frozenset(a + shift for a in c.X2)}


def test_robustness_profiles_of_nauty_graphs_as_the_cli():
    lines = geng("-c", "6") + geng("-c", "7")[::4]  # 112 + 214 graphs
    expected = cli_profiles(lines, "--algorithm", "bnb")
    assert len(expected) == len(lines) > 300
    for line, cli in zip(lines, expected):
        g = nx.from_graph6_bytes(line.encode())  # nodes 0..n-1: agents 1..n
        got = dpmsr.robustness(g, algorithm="bnb")
        assert got.max_r == cli["max_r"], line
        assert got.profile == {int(r): s for r, s in cli["profile"].items()}, line
        assert {r: module_pair(c) for r, c in got.certificates.items()} == {
            int(r): cli_pair(c) for r, c in cli["certificates"].items()}, line


def test_robustness_portfolio_as_the_cli():
    lines = geng("-c", "6")
    for line, cli in zip(lines, cli_profiles(lines)):
        got = dpmsr.robustness(nx.from_graph6_bytes(line.encode()))
        assert got.profile == {int(r): s for r, s in cli["profile"].items()}, line
        assert [(p.condition, p.r) for p in got.proofs] == [(p["condition"], p["r"])
                                                            for p in cli["proofs"]], line


def test_robustness_decision_and_certificate_of_fig1():
    # The paper's Fig. 1 graph is (2,2)-robust but not 3-robust (5 agents).
    g = fig1_graph()
    path = os.path.join(EXAMPLES, "paper-sync-dpmsr.json")
    for r, s in [(2, 2), (2, 3), (3, 1), (1, 5)]:
        line = json.loads(run_cli("robustness", path, "--r", r, "--s", s, "--json",
                                  "--certificate", "--algorithm", "bnb").stdout)
        got = dpmsr.robustness(g, r=r, s=s, algorithm="bnb")
        assert got.robust == line["robust"]
        if "certificate" in line:
            assert module_pair(got.certificate, 0) == cli_pair(line["certificate"])
        else:
            assert got.certificate is None
    assert dpmsr.robustness(g, r=2, s=2).robust is True
    assert dpmsr.robustness(g, r=3).robust is False


def test_robustness_with_hashable_labels_maps_back():
    labels = {1: "one", 2: (2, "two"), 3: frozenset({3}), 4: 4.25, 5: ("x", (1, 2))}
    plain = dpmsr.robustness(fig1_graph(), algorithm="bnb")
    named = dpmsr.robustness(fig1_graph(labels), algorithm="bnb")
    assert named.profile == plain.profile and named.max_r == plain.max_r
    for r, c in plain.certificates.items():
        n = named.certificates[r]
        for key in ("S1", "S2", "X1", "X2"):
            assert getattr(n, key) == frozenset(labels[a] for a in getattr(c, key))


def test_undirected_graph_is_both_directions():
    rng = np.random.default_rng(20261223)
    for trial in range(20):
        g = nx.gnp_random_graph(7, 0.5, seed=int(rng.integers(1 << 30)))
        g = nx.relabel_nodes(g, {v: f"n{v}" for v in g})
        undirected = dpmsr.robustness(g, algorithm="bnb")
        directed = dpmsr.robustness(g.to_directed(), algorithm="bnb")
        assert undirected.profile == directed.profile
        # The CLI on the same edges, written once each with --undirected.
        index = {v: a + 1 for a, v in enumerate(g.nodes)}
        text = f"agents {len(index)}\n" + "".join(f"{index[u]} {index[v]}\n"
                                                  for u, v in g.edges)
        cli = json.loads(run_cli("robustness", "-", "--format", "edgelist", "--undirected",
                                 "--json", "--algorithm", "bnb", input=text).stdout)
        assert undirected.profile == {int(r): s for r, s in cli["profile"].items()}


def test_edge_arrays_are_arcs():
    arcs = np.array(list(fig1_graph().edges))
    assert dpmsr.robustness(arcs).profile == dpmsr.robustness(fig1_graph()).profile
    ring = np.array([(a, (a + 1) % 6) for a in range(6)])
    assert dpmsr.robustness(ring, undirected=True).profile == dpmsr.robustness(
        nx.cycle_graph(6)).profile


def test_digraph_arcs_as_the_cli():
    rng = np.random.default_rng(7)
    for trial in range(30):
        g = nx.gnp_random_graph(6, 0.6, seed=int(rng.integers(1 << 30)), directed=True)
        text = "agents 6\n" + "".join(f"{u + 1} {v + 1}\n" for u, v in g.edges)
        cli = json.loads(run_cli("robustness", "-", "--format", "edgelist", "--json",
                                 "--certificate", "--algorithm", "bnb", input=text).stdout)
        got = dpmsr.robustness(g, algorithm="bnb")
        assert got.profile == {int(r): s for r, s in cli["profile"].items()}
        assert {r: module_pair(c) for r, c in got.certificates.items()} == {
            int(r): cli_pair(c) for r, c in cli["certificates"].items()}


def test_robustness_reads_files(tmp_path):
    lines = geng("-c", "5")
    path = tmp_path / "graphs.g6"
    path.write_text(lines[0] + "\n")
    cli = cli_profiles(lines[:1])[0]
    assert dpmsr.robustness(path).profile == {int(r): s for r, s in cli["profile"].items()}


# ---- attack ----------------------------------------------------------------

@pytest.mark.parametrize("strategy,extra", [("necessity", {}), ("constant", {}),
                                            ("inside-trim", {"malicious": [1]})])
def test_attack_as_the_cli(tmp_path, strategy, extra):
    path = os.path.join(EXAMPLES, "paper-sync-not-robust.json")
    out = tmp_path / "frozen.json"
    args = ["attack", path, "--f", 1, "--strategy", strategy, "--steps", 30, "--json", "--out",
            out]
    if "malicious" in extra:
        args += ["--malicious", ",".join(str(a) for a in extra["malicious"])]
    cli = json.loads(run_cli(*args).stdout)
    scenario = dpmsr.Scenario.from_json(path)
    got = dpmsr.attack(scenario, 1, strategy, steps=30, **extra)
    assert [a for a in got.malicious] == cli["malicious"]
    assert got.chosen_by == cli["chosen_by"]
    assert float(got.final_spread) == cli["final_spread"]
    assert float(got.initial_spread) == cli["initial_spread"]
    assert got.agreed == cli["agreed"]
    assert got.stayed_inside == cli["inside_safety_interval"]
    assert got.frozen.to_json() + "\n" == out.read_text()
    if strategy == "necessity":
        c = cli["certificate"]
        assert module_pair(got.certificate, 0) == {"S1": frozenset(c["s1"]),
                                                   "S2": frozenset(c["s2"]),
                                                   "X1": frozenset(c["x1"]),
                                                   "X2": frozenset(c["x2"])}
        assert got.groups_frozen == cli["groups_frozen_exactly"]
    # The frozen attack reruns on both engines as the CLI reruns its file.
    for engine in ("exact", "fast"):
        rerun = run_cli("simulate", out, "--engine", engine, "--csv", "-")
        rows = read_csv(rerun.stdout)
        result = dpmsr.simulate(got.frozen, engine=engine)
        assert result.x[-1, 0] == float(Fraction(rows[30, 1][0]))


def test_attack_on_networkx_graph_names_labels():
    labels = {1: "a", 2: "b", 3: "c", 4: "d", 5: "e"}
    got = dpmsr.attack(fig1_graph(labels), 1, "constant", malicious=["a"], steps=10)
    assert got.malicious == ["a"] and got.chosen_by == "given"
    assert got.frozen.malicious == ["a"]


# ---- verify ----------------------------------------------------------------

def test_verify_as_the_cli():
    # The 6 connected graphs on 4 agents: for f = 1, four are neither and
    # two (2,2)-robust only (the CLI's classes).
    lines = geng("-c", "4")
    cli = [json.loads(l) for l in run_cli("verify", "-", "--theorem", "sync", "--f", 1, "--json",
                                          "--format", "graph6",
                                          input="\n".join(lines) + "\n").stdout.splitlines()]
    cli = [l for l in cli if "summary" not in l]
    got = list(dpmsr.verify(lines, "sync", 1))
    assert len(got) == len(cli) == len(lines)
    for g, c in zip(got, cli):
        assert (g.graph, g.line, g.graph_class, g.checked, g.runs, g.runs_in_doubles,
                g.runs_in_long_double, g.runs_in_192_bits, g.runs_exact, g.holds) == (
                    c["graph"], c["line"], c["class"], c["checked"], c["runs"],
                    c["runs_in_doubles"], c["runs_in_long_double"], c["runs_in_192_bits"],
                    c["runs_exact"], c["holds"])
    # NetworkX graphs give the same verdicts.
    nets = [nx.from_graph6_bytes(l.encode()) for l in lines[:5]]
    for g, c in zip(dpmsr.verify(nets, "sync", 1), cli):
        assert (g.graph_class, g.runs, g.holds) == (c["class"], c["runs"], c["holds"])


# ---- errors ----------------------------------------------------------------

BAD_SCENARIOS = [
    '{"agents": 2, "edges": [[1, 2]], "T": "0.3", "alpha": "3.67", "f": 0, "x0": [1, 2], '
    '"v0": [0, 0], "stpes": 3}',
    '{"agents": 2, "edges": [[1, 1]], "T": "0.3", "alpha": "3.67", "f": 0, "x0": [1, 2], '
    '"v0": [0, 0], "steps": 3}',
    '{"agents": 2, "edges": [[1, 2]], "T": "0.3", "alpha": "3", "f": 0, "x0": [1, 2], '
    '"v0": [0, 0], "steps": 3}',
    '{"agents": 2, "edges": [[1, 2]], "T": "0.3", "alpha": "3.67", "f": -1, "x0": [1, 2], '
    '"v0": [0, 0], "steps": 3}',
    '{"agents": 2, "edges": [[1, 2]], "T": "nan", "alpha": "3.67", "f": 0, "x0": [1, 2], '
    '"v0": [0, 0], "steps": 3}',
    '{"agents": 2, "edges": [[1, 2]], "T": "0.3", "alpha": "3.67", "f": 0, "x0": [1], '
    '"v0": [0, 0], "steps": 3}',
    '{"agents": 2, "edges": [[1, 2]], "T": "0.3", "alpha": "3.67", "f": 0, "x0": [1, 2], '
    '"v0": [0, 0], "steps": -3}',
    '{"agents": 2, "edges": [[1, 2]], "T": "0.3", "alpha": "3.67", "f": 0, "x0": [1, 2], '
    '"v0": [0, 0], "steps": 3, "description": 5}',
    '{"agents": 2, "edges": [[1, 2]], "T": "0.3", "alpha": "3.67", "f": 0, "x0": [1, 2], '
    '"v0": [0, 0], "steps": 3, "malicious": {"7": {"positions": ["1"]}}}',
    '{"agents": 2, "edges": [[1, 2]]',
]


@pytest.mark.parametrize("text", BAD_SCENARIOS)
def test_bad_scenarios_give_the_cli_text(tmp_path, text):
    path = tmp_path / "bad.json"
    path.write_text(text)
    expected, status = cli_error("simulate", path)
    assert status == 2
    with pytest.raises(ValueError) as e:
        dpmsr.simulate(dpmsr.Scenario.from_json(path))
    assert str(e.value) == expected
    assert isinstance(e.value, dpmsr.InputError)


BAD_GRAPHS = [
    ("edgelist", "1 2\n2 1\n1 2\n"),
    ("edgelist", "1 1\n"),
    ("edgelist", "1 x\n"),
    ("graph6", "D~~~\n"),
    ("digraph6", "&D??\n"),
    (None, "%%%\n"),
]


@pytest.mark.parametrize("format,text", BAD_GRAPHS)
def test_bad_graphs_give_the_cli_text(tmp_path, format, text):
    path = tmp_path / "bad.graph"
    path.write_text(text)
    args = ["robustness", path] + (["--format", format] if format else [])
    expected, status = cli_error(*args)
    assert status == 2
    with pytest.raises(dpmsr.InputError) as e:
        dpmsr.robustness(path, format=format)
    assert str(e.value) == expected


def test_bad_options_give_the_cli_words():
    example = dpmsr.Scenario.example("paper-sync-dpmsr")
    expected, _ = cli_error("simulate", "--example", "paper-sync-dpmsr", "--engine", "quick")
    with pytest.raises(ValueError) as e:
        dpmsr.simulate(example, engine="quick")
    assert str(e.value) == expected.replace("--engine", "engine")
    expected, _ = cli_error("simulate", "--example", "nope")
    with pytest.raises(ValueError) as e:
        dpmsr.Scenario.example("nope")
    assert str(e.value) == expected.replace("--example", "example")
    path = os.path.join(EXAMPLES, "paper-sync-not-robust.json")
    for args, kw in [(["--f", 9, "--strategy", "constant"], dict(f=9, strategy="constant")),
                     (["--f", 1, "--strategy", "sideways"], dict(f=1, strategy="sideways")),
                     (["--f", 1, "--strategy", "necessity", "--malicious", "1"],
                      dict(f=1, strategy="necessity", malicious=[1])),
                     (["--f", 1, "--strategy", "constant", "--timing", "adversarial"],
                      dict(f=1, strategy="constant", timing="adversarial"))]:
        expected, status = cli_error("attack", path, *args)
        assert status == 2
        with pytest.raises(dpmsr.InputError) as e:
            dpmsr.attack(dpmsr.Scenario.from_json(path), **kw)
        assert str(e.value) == expected
    expected, _ = cli_error("robustness", path, "--algorithm", "magic")
    with pytest.raises(dpmsr.InputError) as e:
        dpmsr.robustness(path, algorithm="magic")
    assert str(e.value) == expected.replace("--algorithm", "algorithm")
    expected, _ = cli_error("robustness", path, "--time-limit", "0")
    with pytest.raises(dpmsr.InputError) as e:
        dpmsr.robustness(path, time_limit=0)
    assert str(e.value) == expected.replace("--time-limit", "time_limit")


# ---- interrupts ------------------------------------------------------------

def interrupt_after(seconds):
    timer = threading.Timer(seconds, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    return timer


def test_ctrl_c_stops_a_long_robustness_search():
    # The README's k-in graph: its profile takes more than 10 minutes.
    text = run_cli("graph", "--construction", "kin", "--agents", 100, "--k", 8, "--seed", 1,
                   "--to", "edgelist").stdout
    g = nx.DiGraph()
    for line in text.splitlines():
        fields = line.split()
        if len(fields) == 2 and all(f.isdigit() for f in fields):
            g.add_edge(int(fields[0]), int(fields[1]))
    timer = interrupt_after(1.0)
    start = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        dpmsr.robustness(g)
    elapsed = time.monotonic() - start
    timer.join()
    assert elapsed < 3.0, elapsed
    # The handler is the interpreter's again: a later call runs normally.
    assert dpmsr.robustness(fig1_graph(), r=2, s=2).robust is True


def test_ctrl_c_stops_a_long_simulation():
    scenario = dpmsr.Scenario.example("paper-sync-dpmsr")
    timer = interrupt_after(1.0)
    start = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        dpmsr.simulate(scenario, engine="exact", steps=10 ** 6, every=10 ** 6)
    elapsed = time.monotonic() - start
    timer.join()
    assert elapsed < 3.0, elapsed
    assert dpmsr.simulate(scenario, steps=3).k.tolist() == [0, 1, 2, 3]


def test_help_shows_the_signatures():
    assert "engine" in dpmsr.simulate.__doc__
    import inspect
    assert list(inspect.signature(dpmsr.robustness).parameters)[:6] == [
        "graph", "r", "s", "profile", "time_limit", "algorithm"]
