"""The world the robot acts in: occupancy map, roadmap, places, visibility."""
