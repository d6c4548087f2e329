"""Statistics of the random-walk collection policy against its configuration (no ROS).

Tolerances come from the sampling distribution of each estimator for a stationary AR(1) sequence with
lag-1 correlation rho (the exact discretisation of the OU process), N samples:
  Var(mean)     = s^2 / N * (1 + rho) / (1 - rho)
  Var(variance) = 2 s^4 / N * (1 + rho^2) / (1 - rho^2)
  Var(r_k)      = [(1 + rho^2)(1 - rho^(2k)) / (1 - rho^2) - 2 k rho^(2k)] / N      (Bartlett)
Every check allows 5 standard deviations (a false failure has probability < 1e-6 per check).
The clipped command is a monotone function of the Gaussian latent: by its Hermite expansion its lag-k
autocorrelation is a weighted mean of rho^(k n), n >= 1, so never above rho^k, and the AR(1) values
bound its estimator spread.
"""
import math

import numpy as np
import pytest

from badgr_learning.collector.random_walk import (
    AxisConfig, RandomWalk, RandomWalkConfig, axis_stats, stationary_stats)

N = 400_000
SIG = 5.0


def sd_mean(s, rho, n=N):
    return s / math.sqrt(n) * math.sqrt((1 + rho) / (1 - rho))


def sd_var(s, rho, n=N):
    return math.sqrt(2 * s ** 4 / n * (1 + rho ** 2) / (1 - rho ** 2))


def sd_acf(rho, k, n=N):
    return math.sqrt(((1 + rho ** 2) * (1 - rho ** (2 * k)) / (1 - rho ** 2) - 2 * k * rho ** (2 * k)) / n)


def acf(u, k):
    d = u - u.mean()
    return float(np.dot(d[:-k], d[k:]) / np.dot(d, d))


@pytest.fixture(scope="module")
def default_samples():
    walk = RandomWalk(RandomWalkConfig(), rng=12345)
    return walk.config, walk.sample(N)


def test_default_limits_are_the_papers():
    c = RandomWalkConfig().validated()
    assert (c.linear.lo, c.linear.hi, c.angular.lo, c.angular.hi) == (0.75, 1.25, -1.0, 1.0)
    assert c.linear.mean == 1.0 and c.angular.mean == 0.0       # mid-range
    assert c.dt_s == 0.25                                        # the dataset / planner step


@pytest.mark.parametrize("axis", [0, 1], ids=["linear", "angular"])
def test_command_statistics_match_the_configuration(default_samples, axis):
    cfg, x = default_samples
    name = ("linear", "angular")[axis]
    a = getattr(cfg, name)
    st = stationary_stats(cfg)[name]
    u = x[:, axis]
    assert u.min() >= a.lo and u.max() <= a.hi
    rho = math.exp(-cfg.dt_s / a.tau_s)
    # linear: rho = exp(-0.25/2) = 0.8825; angular: exp(-0.25/1) = 0.7788.
    assert st.rho == pytest.approx(rho)
    s = a.std
    assert abs(u.mean() - a.mean) < SIG * sd_mean(s, rho)
    # std of the clipped command: for c = (hi - mu)/s = 2 the censored-normal variance is
    # s^2 [(2 Phi(2) - 1) - 4 phi(2)] + 2 (2 s)^2 (1 - Phi(2)) = s^2 (0.9545 - 0.2160 + 0.1820) = 0.9205 s^2
    # -> std 0.9594 s (0.1199 m/s, 0.4797 rad/s).
    assert st.std == pytest.approx(0.95943 * s, rel=1e-4)
    assert abs(u.var() - st.std ** 2) < SIG * sd_var(s, rho)
    # 2 * (1 - Phi(2)) = 4.55 % of the time at a limit.
    assert st.p_at_limit == pytest.approx(0.0455, abs=1e-4)
    at_lim = np.mean((u == a.lo) | (u == a.hi))
    # A fraction of a correlated binary sequence: spread at most that of the AR(1) mean with s = 1/2.
    assert abs(at_lim - st.p_at_limit) < SIG * sd_mean(0.5, rho)
    for k in (1, 2, 4, 8):
        assert abs(acf(u, k) - st.autocorr[k]) < SIG * sd_acf(rho, k), k
        # The clipped command decorrelates slightly faster than the latent exp(-k dt / tau).
        assert st.autocorr[k] <= rho ** k + 1e-9
        assert st.autocorr[k] == pytest.approx(rho ** k, abs=0.02)


def test_unclipped_latent_is_an_exact_ou_process():
    # Limits far outside the spread: the command equals the latent OU process. dt = tau: an Euler step
    # would give correlation 1 - dt/tau = 0; the exact discretisation gives exp(-1) = 0.3679.
    cfg = RandomWalkConfig(linear=AxisConfig(-100, 100, 2.0, 0.5), angular=AxisConfig(-100, 100, 0.3, 10.0),
                           dt_s=0.5)
    x = RandomWalk(cfg, rng=1).sample(N)
    for i, (s, tau) in enumerate([(2.0, 0.5), (0.3, 10.0)]):
        rho = math.exp(-0.5 / tau)                      # 0.3679 and 0.9512
        u = x[:, i]
        assert abs(u.mean()) < SIG * sd_mean(s, rho)
        assert abs(u.var() - s * s) < SIG * sd_var(s, rho)
        assert abs(acf(u, 1) - rho) < SIG * sd_acf(rho, 1)
        st = axis_stats(getattr(cfg, ("linear", "angular")[i]), cfg.dt_s)
        assert st.std == pytest.approx(s, rel=1e-9)
        assert st.autocorr[3] == pytest.approx(rho ** 3, rel=1e-6)


def test_stationary_from_the_first_sample():
    # Many walks, first command each: already N(mid, s^2) (no burn-in from a fixed start).
    first = np.array([RandomWalk(RandomWalkConfig(), rng=seed).latent for seed in range(4000)])
    # Independent draws: sd of the mean s / sqrt(4000) (0.125 -> 0.00198; 0.5 -> 0.0079).
    assert abs(first[:, 0].mean() - 1.0) < SIG * 0.125 / math.sqrt(4000)
    assert abs(first[:, 1].mean() - 0.0) < SIG * 0.5 / math.sqrt(4000)
    # sd of the sample variance of independent normals: s^2 sqrt(2 / n).
    assert abs(first[:, 1].var() - 0.25) < SIG * 0.25 * math.sqrt(2 / 4000)


def test_turns_more_than_uniform_noise(default_samples):
    # Heading change over 2 s (8 held commands of 0.25 s). i.i.d. uniform U[-1, 1]: std
    # 0.25 * sqrt(8) / sqrt(3) = 0.408 rad. The OU walk: 0.25 * std * sqrt(8 + 2 sum_k (8 - k) r_k)
    # = 0.25 * 0.4797 * sqrt(8 + 2 * 14.7) ~ 0.73 rad: it really turns instead of mostly driving straight.
    cfg, x = default_samples
    w = x[:, 1]
    k = 8
    heading = np.convolve(w, np.ones(k), mode="valid")[::k] * cfg.dt_s
    uniform_sd = cfg.dt_s * math.sqrt(k) / math.sqrt(3)
    st = stationary_stats(cfg)["angular"]
    expected = cfg.dt_s * st.std * math.sqrt(k + 2 * sum((k - j) * st.autocorr[j] for j in range(1, k)))
    assert heading.std() == pytest.approx(expected, rel=0.03)
    assert heading.std() > 1.6 * uniform_sd


def test_censored_moments_against_numeric_integration():
    a = AxisConfig(lo=-0.3, hi=1.1, std=0.6, tau_s=1.0, mean=0.2)
    st = axis_stats(a, 0.25)
    z = np.linspace(-12, 12, 2_000_001)
    pdf = np.exp(-0.5 * z * z) / math.sqrt(2 * math.pi)
    u = np.clip(0.2 + 0.6 * z, -0.3, 1.1)
    m1 = np.trapz(u * pdf, z)
    m2 = np.trapz(u * u * pdf, z)
    assert st.mean == pytest.approx(m1, abs=1e-8)
    assert st.std == pytest.approx(math.sqrt(m2 - m1 * m1), abs=1e-8)


def test_reproducible_with_a_seed():
    a = RandomWalk(rng=42).sample(1000)
    b = RandomWalk(rng=42).sample(1000)
    c = RandomWalk(rng=43).sample(1000)
    assert np.array_equal(a, b) and not np.array_equal(a, c)
    w1, w2 = RandomWalk(rng=5), RandomWalk(rng=5)
    steps = np.array([w1.step() for _ in range(50)])
    assert np.allclose(steps, w2.sample(50), rtol=0, atol=1e-12)   # same numbers, same recursion


def test_zero_std_is_constant_mid_range():
    cfg = RandomWalkConfig(linear=AxisConfig(0.75, 1.25, 0.0, 1.0), angular=AxisConfig(-1, 1, 0.0, 1.0))
    x = RandomWalk(cfg, rng=0).sample(100)
    assert np.all(x[:, 0] == 1.0) and np.all(x[:, 1] == 0.0)


@pytest.mark.parametrize("bad", [
    {"linear_min_mps": 1.5},                 # above linear_max_mps 1.25
    {"angular_tau_s": 0.0}, {"angular_std_radps": -0.1}, {"dt_s": 0.0},
    {"linear_std_mps": float("inf")}, {"angular_tau": 1.0}])
def test_bad_config_is_a_clear_error(bad):
    with pytest.raises(ValueError):
        RandomWalkConfig.from_dict(bad)


def test_from_dict_sets_every_field():
    c = RandomWalkConfig.from_dict({
        "linear_min_mps": 0.5, "linear_max_mps": 1.5, "linear_std_mps": 0.2, "linear_tau_s": 3.0,
        "angular_min_radps": -0.5, "angular_max_radps": 0.5, "angular_std_radps": 0.1,
        "angular_tau_s": 0.5, "dt_s": 0.1})
    assert (c.linear.lo, c.linear.hi, c.linear.std, c.linear.tau_s) == (0.5, 1.5, 0.2, 3.0)
    assert c.linear.mean == 1.0
    assert (c.angular.lo, c.angular.hi, c.angular.std, c.angular.tau_s) == (-0.5, 0.5, 0.1, 0.5)
    assert c.dt_s == 0.1


def _held_share(cfg, n=200000, horizon=12, hold=0.8, seed=0):
    """Share of the walk's H-step windows that command at least `hold` one way at every step."""
    w = np.lib.stride_tricks.sliding_window_view(RandomWalk(cfg, rng=seed).sample(n)[:, 1], horizon)
    return float(((w >= hold).all(axis=1) | (w <= -hold).all(axis=1)).mean())


def test_the_turns_plan_walk_holds_hard_turns_through_a_horizon():
    # config/generate_turns_urban.yaml exists to give the model the hard-turn horizons the planner samples:
    # the default walk (0.5 rad/s, 1 s) holds >= 0.8 rad/s for 12 steps in ~0.02 % of its windows (as the
    # general model's urban data: 28 of 182236), the turns plan's (0.8 rad/s, 3 s) in ~4.4 %.
    import os
    import yaml
    plan = os.path.join(os.path.dirname(__file__), "..", "..", "config", "generate_turns_urban.yaml")
    with open(plan) as f:
        walk = yaml.safe_load(f)["collector"]
    assert _held_share(RandomWalkConfig()) < 0.001
    assert 0.03 < _held_share(RandomWalkConfig.from_dict(walk)) < 0.06
