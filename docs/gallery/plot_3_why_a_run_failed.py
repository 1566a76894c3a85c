"""
Why a run failed, and ``when_reached: follow_robot``
====================================================

"Bring the nurse to the bedroom" can only be obeyed if the nurse walks with the robot. In a
scenario a person does that only when their behaviour says so: ``when_reached:
follow_robot`` makes them follow the robot once it has come within 1.5 m. Without it the
nurse stays put, the robot arrives alone, and the judge says "not obeyed". The picture
marks where and when the judge's rule broke, with the rule's words.
"""

# %%
import tempfile
from pathlib import Path

import matplotlib.image as mpimg
import matplotlib.pyplot as plt

from factorgraph_nl.cli import main

work = Path(tempfile.mkdtemp())  # a scratch folder for the files written
scenario = """\
schema: factorgraph_nl/scenario@1
map: aws-small-house
command: "Bring the nurse to the bedroom."
robot: {at: kitchen}
people:
  - name: nurse
    at: dining room
    behavior: {kind: stay%s}
limits: {max_time: 60}
seed: 0
"""
(work / "stays.yaml").write_text(scenario % "")
status = main(["run", "--scenario", str(work / "stays.yaml"), "--out", str(work / "stays.png")])
print("exit status", status)  # 1: the run ended without obeying

fig, ax = plt.subplots(figsize=(9, 7))
ax.imshow(mpimg.imread(work / "stays.png"))
ax.set_axis_off()

# %%
# The same scenario with ``when_reached: follow_robot``: the nurse comes along.
(work / "comes_along.yaml").write_text(scenario % ", when_reached: follow_robot")
status = main(
    ["run", "--scenario", str(work / "comes_along.yaml"), "--out", str(work / "comes_along.png")]
)
print("exit status", status)

fig, ax = plt.subplots(figsize=(9, 7))
ax.imshow(mpimg.imread(work / "comes_along.png"))
ax.set_axis_off()
