"""The worked example of docs/python.md: the paper's Fig. 1 graph built in
NetworkX, its robustness decided, the synchronous example (Section
`sect: simulations`) run on both engines and plotted, and the necessity
attack that `dpmsr.attack` finds on the graph without agent 1's edge to 3
(the graph of examples/paper-sync-not-robust.json) plotted the same way.

Usage: PYTHONPATH=build/release/python /usr/bin/python3 \\
           python/examples/fig1_example.py [OUTPUT_FOLDER]
writes python-sync.png and python-attack.png to OUTPUT_FOLDER (default
docs/figures) and prints what it found.
"""

import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import networkx as nx  # noqa: E402

import dpmsr  # noqa: E402

out = sys.argv[1] if len(sys.argv) > 1 else "docs/figures"
os.makedirs(out, exist_ok=True)

# Fig. 1: arc j -> i when agent i receives agent j.
G = nx.DiGraph()
G.add_edges_from([(1, 2), (1, 4), (1, 5), (2, 1), (2, 3), (2, 4), (2, 5), (4, 1), (4, 2),
                  (4, 3), (4, 5), (5, 3)])

# (2,2)-robust, so Theorem NecSufSynch promises consensus with f = 1.
decision = dpmsr.robustness(G, r=2, s=2)
profile = dpmsr.robustness(G)
print(f"(2,2)-robust: {decision.robust}; profile {profile.profile}, max r {profile.max_r}")
for r, c in profile.certificates.items():
    print(f"  not ({r},{profile.profile[r] + 1})-robust: S1 = {set(c.S1)}, S2 = {set(c.S2)}")

# The synchronous example: T = 0.3, alpha = 3.67, agent 1 malicious at 10.
scenario = dpmsr.Scenario.from_networkx(
    G, T="0.3", alpha="3.67", f=1, x0={1: 10, 2: 4, 3: "2.5", 4: 1, 5: 8},
    v0={1: 0, 2: -6, 3: -5, 4: 1, 5: 4}, malicious={1: {"positions": ["10"]}}, steps=400)
exact = dpmsr.simulate(scenario, engine="exact")
fast = dpmsr.simulate(scenario, engine="fast")
lo, hi = exact.safety_interval
print(f"safety interval S = [{lo}, {hi}]; inside: {exact.stayed_inside}; "
      f"final spread {float(exact.final_spread):.3g} (exact: {exact.final_spread.denominator.bit_length()}-bit "
      f"denominator); agreed: {exact.agreed}")
print(f"largest |fast - exact| over the run: {abs(fast.x - exact.x).max():.3g}")


def plot(result, title, path, band=None):
    fig, ax = plt.subplots(figsize=(6, 3.2))
    for a, label in enumerate(result.agents):
        ax.plot(result.k, result.x[:, a], label=f"agent {label}")
    if band:
        ax.axhspan(float(band[0]), float(band[1]), color="0.9", zorder=0, label="safety interval")
    ax.set_xlabel("k")
    ax.set_ylabel("position x")
    ax.set_title(title)
    ax.legend(fontsize=7, ncol=3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


plot(exact, "Fig. 1 graph, agent 1 malicious at 10 (exact engine)",
     os.path.join(out, "python-sync.png"), exact.safety_interval)

# Without the edge (2,5) the graph is no longer (2,2)-robust
# (examples/paper-sync-not-robust.json): the necessity attack of the proof
# of NecSufSynch, built from a certificate, keeps two groups apart.
H = G.copy()
H.remove_edge(2, 5)
print(f"without (2,5): (2,2)-robust: {dpmsr.robustness(H, r=2, s=2).robust}")
found = dpmsr.attack(H, 1, "necessity", steps=40)
c = found.certificate
print(f"necessity attack: malicious {found.malicious} ({found.chosen_by}); S1 = {set(c.S1)}, "
      f"S2 = {set(c.S2)}; groups frozen: {found.groups_frozen}; agreed: {found.agreed}")
rerun = dpmsr.simulate(found.frozen, engine="fast")
plot(rerun, "Necessity attack, Fig. 1 without (2,5) (frozen, fast engine)",
     os.path.join(out, "python-attack.png"))
print(f"figures written to {out}/python-sync.png and {out}/python-attack.png")
