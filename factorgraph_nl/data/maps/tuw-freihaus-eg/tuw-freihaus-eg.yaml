# TU Wien Freihaus ground floor (tuw-robotics/tuw_multi_robot, BSD-3-Clause; see NOTICE).
# Converted losslessly from map.pgm to an 8-bit grayscale PNG.
image: tuw-freihaus-eg.png
resolution: 0.0889
origin: [-87.000000, -33.000000, 0.000000]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196

