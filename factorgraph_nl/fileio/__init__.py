"""Files in and out: outputs written whole or not at all, YAML numbers, the shared data."""
