import os
import sys

from hypothesis import HealthCheck, settings

sys.path.insert(0, os.path.dirname(__file__))

# Deterministic property tests: derandomize so that every run (and CI) checks the same
# examples; no example database, no deadline (shared machines are noisy).
settings.register_profile(
    "mcwarp",
    derandomize=True,
    database=None,
    deadline=None,
    max_examples=300,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.load_profile("mcwarp")
