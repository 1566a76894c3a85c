# AWS RoboMaker Small House, TurtleBot3 map (aws-robotics/aws-robomaker-small-house-world, MIT-0; see NOTICE).
# Converted losslessly from map.pgm to an 8-bit grayscale PNG.
image: aws-small-house.png
resolution: 0.050000
origin: [-12.500000, -12.500000, 0.000000]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196

