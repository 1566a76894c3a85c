"""
From a sentence to its factor graph
===================================

A command splits into spatial description clauses (SDCs): figure, verb, spatial relation
and landmark, any of which may be missing. ``fgnl parse`` prints them, numbered from 1,
and ``fgnl graph`` draws the factor graph the planner searches at the first planning step.
"""

# %%
# The same commands as on the command line, run from Python through ``fgnl``'s ``main``
# (it returns the exit status instead of exiting). Files go to a scratch folder.
import tempfile
from pathlib import Path

import matplotlib.image as mpimg
import matplotlib.pyplot as plt

from factorgraph_nl.cli import main

work = Path(tempfile.mkdtemp())  # a scratch folder for the files written
main(["parse", "Follow the person to the kitchen, then go to the restroom."])

# %%
# ``--json`` prints the machine-readable form (a missing field is ``null``; ``figure`` is
# ``"you"`` when the command does not name one):
main(["parse", "Go through the lobby to the elevators.", "--json"])

# %%
# The factor graph: one box per factor (figure, verb, relation, landmark for each SDC,
# plus the priors), one circle per variable. Without graphviz installed, matplotlib lays
# the graph out (``fgnl doctor`` says which one you have).
main(
    [
        "graph",
        "Follow the person to the kitchen, then go to the restroom.",
        "--out",
        str(work / "g.png"),
    ]
)
fig, ax = plt.subplots(figsize=(9, 6))
ax.imshow(mpimg.imread(work / "g.png"))
ax.set_axis_off()
