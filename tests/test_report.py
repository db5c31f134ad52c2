"""The report's first version: its estimates are right and the zero-variance case is."""
import math

import numpy as np
import pytest

from mcwarp import report

ROWS = report.run(log2_max=14, seed=0)


def test_every_scene_and_estimator_ran_at_every_n():
    for scene in report.SCENES:
        for est in scene.estimators:
            ns = [r.n for r in ROWS if r.scene == scene.name and r.estimator == est.name]
            assert ns == [2**k for k in range(4, 15)]


@pytest.mark.parametrize("row", [r for r in ROWS if r.n >= 1024], ids=lambda r: f"{r.estimator}-{r.n}")
def test_estimates_within_4_standard_errors(row):
    # 4 sigma: a two-sided normal tail of 6e-5 per estimate, ~1e-3 over these 15 rows
    assert np.isfinite(row.estimate) and np.isfinite(row.std_error)
    assert row.seconds > 0
    assert row.error <= 4 * row.std_error + 1e-12


def test_cosine_sampling_of_a_uniform_sky_has_zero_variance():
    for r in ROWS:
        if r.estimator == "cosine":
            assert r.error < 1e-12 and r.std_error < 1e-12


def test_uniform_sampling_error_falls_like_one_over_sqrt_n():
    se = {r.n: r.std_error for r in ROWS if r.estimator == "uniform hemisphere"}
    slope = np.polyfit(np.log(list(se)), np.log(list(se.values())), 1)[0]
    assert -0.6 < slope < -0.4


def test_command_line_prints_the_table(capsys):
    assert report.main(["--quick", "--seed", "3"]) == 0
    out = capsys.readouterr().out
    assert "hit-or-miss" in out and "cosine" in out and "std error" in out
    assert str(2**12) in out
