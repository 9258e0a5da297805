"""examples/python/calibration_limit.py's statistics against numbers worked out by hand: the
largest magnitude whose trials hold a limit at p95, the rank correlation, the variance share."""

import importlib.util
import os

import numpy as np

from conftest import SOURCE


def example():
    file = os.path.join(SOURCE, "examples", "python", "calibration_limit.py")
    spec = importlib.util.spec_from_file_location("calibration_limit", file)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_limit_holds_up_to_the_last_trial_of_the_last_prefix_within_it():
    lim = example()
    m = np.arange(1.0, 101.0)  # magnitudes 1..100, drawn in any order
    y = 0.1 * m
    shuffled = np.random.default_rng(1).permutation(100)
    # p95 of 0.1 * (1..k), numpy's linear rule: 0.1 * (1 + 0.95 (k - 1)): 0.29 at k = 3,
    # 0.385 at k = 4, so the prefix of 3 holds and m* is its last trial's magnitude, 3
    assert lim.limit_magnitude(m[shuffled], y[shuffled], 0.3, 2) == 3.0
    # a limit no prefix exceeds: the whole range; one the first prefix exceeds: none
    assert np.isinf(lim.limit_magnitude(m, y, 20.0, 2))
    assert np.isnan(lim.limit_magnitude(m, y, 0.1, 5))
    # a trial that did not complete (inf) ends the prefixes that hold it: the p95 of 0.1, ...,
    # 0.9 and it exceeds any limit, so the limit holds up to magnitude 9
    y_failed = y.copy()
    y_failed[9] = np.inf  # magnitude 10
    assert lim.limit_magnitude(m, y_failed, 2.0, 5) == 9.0


def test_rank_correlation_and_variance_share():
    lim = example()
    rng = np.random.default_rng(2)
    x = rng.uniform(0, 3, 600)
    noise = rng.uniform(0, 3, 600)
    assert abs(lim.spearman(x, x ** 3) - 1.0) < 1e-12
    assert abs(lim.spearman(x, -x) + 1.0) < 1e-12
    assert abs(lim.spearman(x, noise)) < 0.1
    # y = x + an independent noise of the same variance: each explains half of var(y); the
    # binned estimate loses the within-bin part (var of a uniform over a sixth of the range)
    y = x + noise
    share = lim.variance_share(x, y)
    assert 0.5 * (1 - 1 / 36) - 0.06 < share < 0.5 + 0.06
    assert lim.variance_share(noise, x) < 0.03
