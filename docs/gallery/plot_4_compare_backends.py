"""
Comparing inference backends
============================

Every inference backend searches the same factor graph and returns the same kind of plan.
``fgnl compare`` plans the first step of a command with several of them; a lower cost is
a better plan. ``beam`` grows its own, longer paths from the roadmap, so it can find a plan
of lower cost than ``enumerate``, which scores a fixed set of candidate paths exactly.
"""

# %%
import matplotlib.pyplot as plt

from factorgraph_nl._cli.compare import compare_rows
from factorgraph_nl.cli import main
from factorgraph_nl.inference.registry import Budget
from factorgraph_nl.sim.first_step import first_step_graph

main(["compare", "Go to the kitchen.", "--backends", "enumerate,beam,max_product"])

# %%
# The same numbers from Python, as a bar chart of each backend's cost:
rows = compare_rows(first_step_graph("Go to the kitchen."), ["enumerate", "beam"], Budget())
fig, ax = plt.subplots(figsize=(6, 3))
ax.barh([r["backend"] for r in rows], [r["cost"] for r in rows], color=["#31688e", "#35b779"])
ax.set_xlabel("plan cost (nats; lower is better)")
ax.set_title("Go to the kitchen.")
fig.tight_layout()
