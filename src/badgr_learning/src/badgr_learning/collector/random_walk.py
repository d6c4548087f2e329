"""Time-correlated random-walk policy for autonomous data collection (BADGR, Sec. III-A, Fig. 3).

A uniform random policy mostly drives straight: independent angular commands average out within a
fraction of a second. BADGR instead drives a *time-correlated* random walk. Here each action dimension
(linear velocity v, angular velocity w) is a latent Ornstein-Uhlenbeck (OU) process

    dx = -(x - mu) / tau dt + s * sqrt(2 / tau) dW,

with mean ``mu`` at mid-range, stationary standard deviation ``s`` and correlation time ``tau``. It is
discretised *exactly* for the hold period ``dt`` (no Euler error, any dt):

    x[k+1] = mu + rho * (x[k] - mu) + s * sqrt(1 - rho**2) * n[k],   rho = exp(-dt / tau),  n ~ N(0, 1)

so x is stationary N(mu, s**2) with autocorrelation corr(x[k], x[k+j]) = exp(-j dt / tau). The first
sample is drawn from the stationary distribution, so there is no burn-in. The command is the latent
value clipped into the limits [lo, hi]: ``u = clip(x, lo, hi)``. The latent process is never clipped,
so it stays an exact OU process; the command is a censored Gaussian whose moments are closed-form
(:func:`stationary_stats`). The command is held for ``dt`` seconds (default 0.25 s, the dataset and
planner step), so every 4 Hz dataset step carries exactly one action.

This module is ROS-free (numpy; the default limits are the default robot profile's, read by
badgr_learning.profile).
"""
import math
from dataclasses import dataclass, field

import numpy as np

from badgr_learning.profile import default_action_limits


@dataclass
class AxisConfig:
    """One action dimension of the random walk. Units are those of the command (m/s or rad/s)."""

    lo: float                 # lower command limit
    hi: float                 # upper command limit
    std: float                # stationary std of the latent OU process (0 = constant mid-range)
    tau_s: float              # correlation time of the latent OU process [s]
    mean: float = None        # stationary mean; None = mid-range (lo + hi) / 2

    def validated(self, name):
        """Return a copy with the mean filled in; raise ValueError on an impossible configuration."""
        for f in ("lo", "hi", "std", "tau_s"):
            v = getattr(self, f)
            if not isinstance(v, (int, float)) or not math.isfinite(v):
                raise ValueError("random walk %s.%s must be a finite number, got %r" % (name, f, v))
        if not self.lo <= self.hi:
            raise ValueError("random walk %s: lo (%g) must be <= hi (%g)" % (name, self.lo, self.hi))
        if self.std < 0.0:
            raise ValueError("random walk %s: std must be >= 0, got %g" % (name, self.std))
        if self.tau_s <= 0.0:
            raise ValueError("random walk %s: tau_s must be > 0, got %g" % (name, self.tau_s))
        mean = 0.5 * (self.lo + self.hi) if self.mean is None else float(self.mean)
        if not self.lo <= mean <= self.hi:
            raise ValueError("random walk %s: mean %g outside [%g, %g]" % (name, mean, self.lo, self.hi))
        return AxisConfig(float(self.lo), float(self.hi), float(self.std), float(self.tau_s), mean)


def _default_linear():
    # The limits of the default robot's profile (BADGR's 0.75..1.25 m/s); std 0.125 m/s, half that
    # half-range: ~4.6 % of the time at a limit.
    (lo, _), (hi, _) = default_action_limits()
    return AxisConfig(lo=lo, hi=hi, std=0.125, tau_s=2.0)


def _default_angular():
    # The limits of the default robot's profile (BADGR's -1..1 rad/s); std 0.5 rad/s, tau 1 s: turns of a
    # few seconds, both ways.
    (_, lo), (_, hi) = default_action_limits()
    return AxisConfig(lo=lo, hi=hi, std=0.5, tau_s=1.0)


# Flat parameter names (ROS parameters, YAML) -> (axis, field).
_PARAM_KEYS = {
    "linear_min_mps": ("linear", "lo"), "linear_max_mps": ("linear", "hi"),
    "linear_std_mps": ("linear", "std"), "linear_tau_s": ("linear", "tau_s"),
    "angular_min_radps": ("angular", "lo"), "angular_max_radps": ("angular", "hi"),
    "angular_std_radps": ("angular", "std"), "angular_tau_s": ("angular", "tau_s"),
}


@dataclass
class RandomWalkConfig:
    """Configuration of the two-dimensional (linear, angular) random walk."""

    linear: AxisConfig = field(default_factory=_default_linear)    # [m/s]
    angular: AxisConfig = field(default_factory=_default_angular)  # [rad/s]
    dt_s: float = 0.25        # hold period of one command, the dataset / planner step [s]

    def validated(self):
        if not isinstance(self.dt_s, (int, float)) or not math.isfinite(self.dt_s) or self.dt_s <= 0:
            raise ValueError("random walk dt_s must be > 0, got %r" % (self.dt_s,))
        return RandomWalkConfig(self.linear.validated("linear"), self.angular.validated("angular"),
                                float(self.dt_s))

    @staticmethod
    def param_names():
        """The flat parameter names :meth:`from_dict` accepts."""
        return sorted(list(_PARAM_KEYS) + ["dt_s"])

    def to_dict(self):
        """The flat parameters of this configuration (inverse of :meth:`from_dict`)."""
        out = {k: getattr(getattr(self, axis), attr) for k, (axis, attr) in _PARAM_KEYS.items()}
        out["dt_s"] = self.dt_s
        return out

    @classmethod
    def from_dict(cls, d):
        """Build from a flat dict (ROS parameters), e.g. {'linear_min_mps': 0.5, 'angular_tau_s': 1.0}.

        Keys: linear_min_mps, linear_max_mps, linear_std_mps, linear_tau_s, angular_min_radps,
        angular_max_radps, angular_std_radps, angular_tau_s, dt_s. Missing keys keep the defaults;
        an unknown key is an error (a typo must not silently fall back to a default).
        """
        d = dict(d)
        base = cls()
        keys = _PARAM_KEYS
        unknown = sorted(set(d) - set(keys) - {"dt_s"})
        if unknown:
            raise ValueError("unknown random walk parameter(s): %s (known: %s)"
                             % (", ".join(unknown), ", ".join(sorted(list(keys) + ["dt_s"]))))
        for k, (axis, attr) in keys.items():
            if k in d:
                setattr(getattr(base, axis), attr, d[k])
        if "dt_s" in d:
            base.dt_s = d["dt_s"]
        return base.validated()


def _phi(z):
    return math.exp(-0.5 * z * z) / math.sqrt(2.0 * math.pi)


def _Phi(z):
    return 0.5 * (1.0 + math.erf(z / math.sqrt(2.0)))


def _clipped_mean(m, sd, lo, hi):
    """E[clip(W, lo, hi)] for W ~ N(m, sd^2) (closed form of a censored Gaussian)."""
    if sd == 0.0:
        return min(max(m, lo), hi)
    a, b = (lo - m) / sd, (hi - m) / sd
    return (lo * _Phi(a) + hi * (1.0 - _Phi(b))
            + m * (_Phi(b) - _Phi(a)) + sd * (_phi(a) - _phi(b)))


def _clipped_second_moment(m, sd, lo, hi):
    """E[clip(W, lo, hi)^2] for W ~ N(m, sd^2)."""
    if sd == 0.0:
        return min(max(m, lo), hi) ** 2
    a, b = (lo - m) / sd, (hi - m) / sd
    # Integral of w^2 over [lo, hi] of the N(m, sd^2) density, by w = m + sd z.
    inner = ((m * m + sd * sd) * (_Phi(b) - _Phi(a))
             + 2.0 * m * sd * (_phi(a) - _phi(b))
             + sd * sd * (a * _phi(a) - b * _phi(b)))
    return lo * lo * _Phi(a) + hi * hi * (1.0 - _Phi(b)) + inner


@dataclass
class AxisStats:
    """Stationary statistics of one commanded dimension."""

    mean: float               # E[u]
    std: float                # sqrt(Var[u])
    latent_std: float         # std of the (unclipped) latent OU process
    rho: float                # latent lag-1 autocorrelation exp(-dt/tau)
    p_at_limit: float         # fraction of time the command sits at lo or hi
    autocorr: list            # corr(u[k], u[k+j]) for j = 0..max_lag


def axis_stats(axis, dt_s, max_lag=8, quad_points=80):
    """Exact stationary statistics of u = clip(x, lo, hi), x the exact-discretised OU process.

    Mean and variance are closed-form censored-Gaussian moments. The lag-j autocovariance
    E[u0 uj] = E_x0[ clip(x0) E[clip(xj) | x0] ] uses the closed form of the inner expectation
    (xj | x0 ~ N(mu + rho^j (x0 - mu), s^2 (1 - rho^(2j)))) and Gauss-Hermite quadrature over x0
    (80 nodes: exact to ~1e-6 for these smooth-but-kinked integrands, checked against 1e6 samples).
    """
    a = axis.validated("axis")
    mu, s, lo, hi = a.mean, a.std, a.lo, a.hi
    rho = math.exp(-dt_s / a.tau_s)
    m1 = _clipped_mean(mu, s, lo, hi)
    m2 = _clipped_second_moment(mu, s, lo, hi)
    var = max(m2 - m1 * m1, 0.0)
    p_lim = 0.0 if s == 0 else _Phi((lo - mu) / s) + 1.0 - _Phi((hi - mu) / s)
    ac = [1.0]
    if var <= 0.0:
        ac += [1.0] * max_lag
    else:
        z, w = np.polynomial.hermite_e.hermegauss(quad_points)
        w = w / w.sum()
        x0 = mu + s * z
        u0 = np.clip(x0, lo, hi)
        for j in range(1, max_lag + 1):
            r = rho ** j
            sd_c = s * math.sqrt(max(1.0 - r * r, 0.0))
            inner = np.array([_clipped_mean(mu + r * (x - mu), sd_c, lo, hi) for x in x0])
            cov = float(np.sum(w * u0 * inner)) - m1 * m1
            ac.append(cov / var)
    return AxisStats(mean=m1, std=math.sqrt(var), latent_std=s, rho=rho, p_at_limit=p_lim, autocorr=ac)


def stationary_stats(config, max_lag=8):
    """{'linear': AxisStats, 'angular': AxisStats} for a RandomWalkConfig."""
    c = config.validated()
    return {"linear": axis_stats(c.linear, c.dt_s, max_lag),
            "angular": axis_stats(c.angular, c.dt_s, max_lag)}


class RandomWalk:
    """The collection policy: call :meth:`step` once per hold period ``dt_s``.

    ``rng`` is a numpy Generator (or a seed); one Generator per walk keeps runs reproducible.
    """

    def __init__(self, config=None, rng=None):
        self.config = (config or RandomWalkConfig()).validated()
        self.rng = rng if isinstance(rng, np.random.Generator) else np.random.default_rng(rng)
        c = self.config
        self._axes = (c.linear, c.angular)
        self._rho = np.array([math.exp(-c.dt_s / a.tau_s) for a in self._axes])
        self._mu = np.array([a.mean for a in self._axes])
        self._s = np.array([a.std for a in self._axes])
        self._lo = np.array([a.lo for a in self._axes])
        self._hi = np.array([a.hi for a in self._axes])
        self._innov = self._s * np.sqrt(1.0 - self._rho ** 2)
        self.reset()

    def reset(self):
        """Draw a fresh latent state from the stationary distribution N(mu, s^2)."""
        self.latent = self._mu + self._s * self.rng.standard_normal(2)
        return self.command()

    def command(self):
        """Current (linear, angular) command, clipped into the limits."""
        u = np.clip(self.latent, self._lo, self._hi)
        return float(u[0]), float(u[1])

    def step(self):
        """Advance the latent OU process by one hold period and return the new (linear, angular)."""
        noise = self.rng.standard_normal(2)
        self.latent = self._mu + self._rho * (self.latent - self._mu) + self._innov * noise
        return self.command()

    def sample(self, n):
        """n successive commands as an (n, 2) array [linear, angular] (advances the walk).

        Same recursion and the same random numbers as n calls of :meth:`step`, vectorised.
        """
        noise = self.rng.standard_normal((n, 2))
        x = np.empty((n, 2))
        prev = self.latent - self._mu
        for i in range(n):
            prev = self._rho * prev + self._innov * noise[i]
            x[i] = prev
        self.latent = self._mu + prev
        return np.clip(x + self._mu, self._lo, self._hi)
