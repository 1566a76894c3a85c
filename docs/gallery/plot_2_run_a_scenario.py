"""
Writing a scenario and running it
=================================

A scenario file says which map, where the robot and the people start, how the people
behave and what the command is (every key is on the :doc:`/formats` page). Here we write
one on the small house map, run it in simulation, and draw the run.
"""

# %%
import tempfile
from pathlib import Path

import matplotlib.image as mpimg
import matplotlib.pyplot as plt

from factorgraph_nl.cli import main

work = Path(tempfile.mkdtemp())  # a scratch folder for the files written
(work / "my_follow.yaml").write_text(
    """\
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: "Follow the nurse to the kitchen."
robot: {at: bedroom}
people:
  - name: nurse
    at: living room
    behavior: {kind: walk_to, goal: kitchen, speed: 0.7, delay: 2}
limits: {max_time: 60}
seed: 0
"""
)

# %%
# ``fgnl run`` prints the SDCs, what grounds each landmark, when the planner finished each
# SDC, why the run stopped, and the judge's verdict; its exit status is 0 when obeyed.
status = main(
    [
        "run",
        "--scenario",
        str(work / "my_follow.yaml"),
        "--out",
        str(work / "run.png"),
        "--trace",
        str(work / "run.json"),
    ]
)
print("exit status", status)

# %%
# The picture: the robot's path coloured by time, under the nurse's; diamonds where the
# planner finished an SDC.
fig, ax = plt.subplots(figsize=(9, 7))
ax.imshow(mpimg.imread(work / "run.png"))
ax.set_axis_off()
