# The Willow Garage office (ros-simulation/stage_ros world/willow-full.pgm, BSD; see NOTICE).
# Upstream ships only the bitmap; the Stage .world files declare it as 54.0 x 58.7 m for
# 540 x 587 px, so 0.1 m/px. Pixels: 255 free, 0 occupied, 206 unknown. free_thresh is
# 0.1 (not the ROS default 0.196), which would read the 206 "unknown" pixels as free.
image: willow-full.pgm
resolution: 0.1
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.1
