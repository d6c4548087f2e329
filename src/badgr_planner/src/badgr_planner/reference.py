"""Python reference of the C++ MPPI planner: the same math in torch eager (no rospy).

Used by the tests (C++ and Python choose the same action from the same noise) and by bench/planner.py.
The optimizer is BADGR's (Kahn et al.), after Nagabandi et al. 2019:

    m_h = a^(h + s), s = elapsed / dt, a^(.) linear between steps and held at a^_{H-1} beyond the end
    (warm start: shifted by the time since the last step; s = 1: m_h = a^_{h+1}, m_{H-1} = a^_{H-1})
    a~_h = beta (m_h + eps_h) + (1 - beta) a~_{h-1},  a~_{-1} = 0 (normalised) or a^_0
    eps_h ~ N(0, (sigma * half range)^2), then a~ clipped to the limits
    R = -sum_t [R_coll + alpha_pos R_pos + alpha_bum R_bum (+ optional terms)]  (horizon_reduction sum)
    R = -(1/H) sum_t [...]                                      (horizon_reduction mean, the released code)
    R_pos = (1 - p_coll) f(angle / pi) + p_coll per step, with f(a) = a (goal_angle_form linear, the paper)
            or f(a) = sigmoid(scale (a - center)) (goal_angle_form sigmoid, the released code)
    a^ = sum_n exp(gamma (R_n - max R)) a~_n / sum_n exp(gamma (R_n - max R))
"""

import math

import torch

from badgr_planner import tools

MAX_GAMMA = 1e6  # as the C++ core's kMaxGamma
GOAL_SIGMOID_SCALE_RANGE = (1.0, 1000.0)  # as GoalAngleShape's kMinScale, kMaxScale

# The reference runs model.pt, which calls this package's operator badgr::action_lstm: registered here when
# the workspace has it built, so that a torch.jit.load after this import finds it (tools.load_ops insists).
tools.load_ops(required=False)


def goal_angle_errors(form, center, scale):
    """The goal term's bad values, named as the C++ reward settings name them ('' if none)."""
    err = ''
    if form not in ('linear', 'sigmoid'):
        err += "goal_angle_form must be 'linear' or 'sigmoid' (got '%s'); " % (form,)
    if not 0.0 <= center <= 1.0:  # NaN fails too
        err += 'goal_sigmoid_center must be in [0, 1] (angle / pi; got %g); ' % center
    lo, hi = GOAL_SIGMOID_SCALE_RANGE
    if not lo <= scale <= hi:
        err += 'goal_sigmoid_scale must be in [%g, %g] (got %g); ' % (lo, hi, scale)
    return err


def unicycle_model(coll=0.0, bump=0.0, dt=0.25):
    """A stand-in model for tests and checks: positions from unicycle kinematics (midpoint heading per step),
    constant event probabilities.

    model(image, actions [N, H, 2]) -> (coll [N, H], bump [N, H], pos [N, H, 2])"""
    def model(image, actions):
        n, h, _ = actions.shape
        yaw = torch.cumsum(actions[..., 1] * dt, dim=1)
        mid = yaw - 0.5 * actions[..., 1] * dt
        x = torch.cumsum(actions[..., 0] * dt * torch.cos(mid), dim=1)
        y = torch.cumsum(actions[..., 0] * dt * torch.sin(mid), dim=1)
        return torch.full((n, h), float(coll)), torch.full((n, h), float(bump)), torch.stack([x, y], -1)
    return model


class ReferencePlanner:
    """One MPPI iteration per call of step(); model(image, actions) -> (p_coll, p_bum, position)."""

    def __init__(self, model, num_samples=4096, horizon=8, sigma=1.0, beta=0.6, gamma=50.0,
                 action_low=(0.75, -1.0), action_high=(1.25, 1.0), planned=(False, True),
                 fixed_action=(0.8, 0.0), filter_init='zero', alpha_pos=1.0, alpha_bumpy=1.0,
                 action_magnitude_weight=0.0, action_smoothness_weight=0.0, horizon_reduction='mean', dt=0.25,
                 seed=0, constant_samples=0, goal_angle_form='linear', goal_sigmoid_center=0.4,
                 goal_sigmoid_scale=100.0):
        if not 0.0 <= beta <= 1.0:
            raise ValueError('beta must be in [0, 1]')
        if not (math.isfinite(gamma) and 0.0 < gamma <= MAX_GAMMA):
            raise ValueError('gamma must be finite and in (0, %g]' % MAX_GAMMA)
        if filter_init not in ('zero', 'previous'):
            raise ValueError("filter_init must be 'zero' or 'previous'")
        if horizon_reduction not in ('mean', 'sum'):
            raise ValueError("horizon_reduction must be 'mean' or 'sum'")
        err = goal_angle_errors(goal_angle_form, float(goal_sigmoid_center), float(goal_sigmoid_scale))
        if err:
            raise ValueError('invalid reward settings: ' + err)
        if not any(planned):
            raise ValueError('at least one action dimension must be planned')
        if not (math.isfinite(dt) and dt > 0.0):
            raise ValueError('dt must be finite and > 0')
        if not 0 <= int(constant_samples) <= int(num_samples):
            raise ValueError('constant_samples must be in [0, num_samples]')
        self.constant_samples = int(constant_samples)
        self.model = model
        self.dt = float(dt)
        self.shift_steps = 1.0
        self.N, self.H = int(num_samples), int(horizon)
        self.sigma, self.beta, self.gamma = float(sigma), float(beta), float(gamma)
        self.low = torch.tensor(action_low, dtype=torch.float32)
        self.high = torch.tensor(action_high, dtype=torch.float32)
        self.planned = torch.tensor(planned, dtype=torch.bool)
        self.fixed = torch.tensor(fixed_action, dtype=torch.float32)
        self.filter_init = filter_init
        self.horizon_reduction = horizon_reduction
        self.alpha_pos, self.alpha_bumpy = float(alpha_pos), float(alpha_bumpy)
        self.goal_angle_form = goal_angle_form
        self.goal_sigmoid_center = float(goal_sigmoid_center)
        self.goal_sigmoid_scale = float(goal_sigmoid_scale)
        self.w_mag, self.w_smooth = float(action_magnitude_weight), float(action_smoothness_weight)
        self.generator = torch.Generator().manual_seed(int(seed))
        self.reset()

    def reset(self):
        centre = 0.5 * (self.low + self.high)
        self.mean = torch.where(self.planned, centre, self.fixed).expand(self.H, 2).clone()

    def set_elapsed(self, elapsed_s):
        """The next sample() shifts the running estimate by elapsed_s / dt steps (clamped to [0, H])."""
        if not (math.isfinite(elapsed_s) and elapsed_s >= 0.0):
            raise ValueError('elapsed time must be finite and >= 0')
        self.shift_steps = min(elapsed_s / self.dt, float(self.H))

    def shifted_mean(self):
        out = []
        for h in range(self.H):
            t = h + self.shift_steps
            i = int(math.floor(t))
            if i >= self.H - 1:
                out.append(self.mean[-1])
                continue
            f = t - i
            # float32 blend as the C++ core: (1 - f) a_i + f a_{i+1}; whole steps copy exactly
            out.append(self.mean[i] if f == 0.0 else
                       (1.0 - torch.tensor(f, dtype=torch.float32)) * self.mean[i]
                       + torch.tensor(f, dtype=torch.float32) * self.mean[i + 1])
        return torch.stack(out, dim=0)

    def draw_noise(self):
        eps = torch.randn(self.N, self.H, 2, generator=self.generator)
        return eps * self.planned.float()

    def sample(self, eps):
        """eps: standard normal [N, H, 2] -> actions [N, H, 2] (physical units, clipped)."""
        if tuple(eps.shape) != (self.N, self.H, 2):
            raise ValueError('eps must be [%d, %d, 2]' % (self.N, self.H))
        scale = self.sigma * 0.5 * (self.high - self.low)
        m = self.shifted_mean()
        init = 0.5 * (self.low + self.high) if self.filter_init == 'zero' else self.mean[0]
        prev = init.expand(self.N, 2)
        out = []
        for h in range(self.H):
            cur = self.beta * (m[h] + scale * eps[:, h]) + (1.0 - self.beta) * prev
            out.append(cur)
            prev = cur
        a = torch.stack(out, dim=1)
        a = torch.maximum(torch.minimum(a, self.high), self.low)
        a = torch.where(self.planned, a, self.fixed)
        K = self.constant_samples
        if K:
            # the last K: constant over the horizon, the yaw rate (the linear velocity when only it is
            # planned) evenly over its limits, a planned linear velocity beside it at its centre
            swept = 1 if bool(self.planned[1]) else 0
            f = (torch.full((1,), 0.5, dtype=torch.float64) if K == 1
                 else torch.arange(K, dtype=torch.float64) / (K - 1))
            lo, hi = self.low[swept].double(), self.high[swept].double()
            const = (0.5 * (self.low + self.high)).expand(K, 2).clone()
            const[:, swept] = (lo + f * (hi - lo)).float()
            const = torch.where(self.planned, const, self.fixed)
            a = a.clone()
            a[self.N - K:] = const[:, None, :].expand(K, self.H, 2)
        return a

    def reward(self, coll, bump, pos, actions, goal):
        """The paper's reward per sequence [N] (R_pos of goal_angle_form); goal (x, y) in the robot frame."""
        gx, gy = float(goal[0]), float(goal[1])
        px, py = pos[..., 0], pos[..., 1]
        angle = torch.atan2((px * gy - py * gx).abs(), px * gx + py * gy) / math.pi
        # A zero vector (position exactly (0, 0), or the goal at the robot) has no direction: 0.5 (pi / 2).
        undefined = ((px == 0) & (py == 0)) | (gx == 0.0 and gy == 0.0)
        angle = torch.where(undefined, torch.full_like(angle, 0.5), angle)
        if self.goal_angle_form == 'sigmoid':  # per step, as the linear term; float32 as the C++ core
            x = torch.tensor(self.goal_sigmoid_scale, dtype=torch.float32) * (
                angle - torch.tensor(self.goal_sigmoid_center, dtype=torch.float32))
            angle = 1.0 / (1.0 + torch.exp(-x))
        r_coll = coll
        r_pos = (1.0 - coll) * angle + coll
        r_bum = (1.0 - coll) * bump + coll
        cost = r_coll.sum(1) + self.alpha_pos * r_pos.sum(1) + self.alpha_bumpy * r_bum.sum(1)
        if self.w_mag:
            amax = max(abs(float(self.low[1])), abs(float(self.high[1])))
            cost = cost + self.w_mag * ((actions[..., 1] / amax) ** 2).sum(1)
        if self.w_smooth:
            rng = float(self.high[1] - self.low[1])
            cost = cost + self.w_smooth * (((actions[:, 1:, 1] - actions[:, :-1, 1]) / rng) ** 2).sum(1)
        if self.horizon_reduction == 'mean':
            cost = cost / coll.shape[1]
        return -cost

    def update(self, actions, rewards):
        if not torch.isfinite(rewards).all():
            raise ValueError('a reward is not finite')
        best = int(torch.argmax(rewards))
        # In float64, as the C++ core: exp(gamma (R - max R)) is in [0, 1] with 1 at the best sample.
        r = rewards.double()
        w = torch.exp(self.gamma * (r - r.max()))
        total = w.sum()
        usable = bool(torch.isfinite(w).all()) and math.isfinite(float(total)) and float(total) > 0
        self.fell_back = not usable
        if self.fell_back:  # unusable weights: the best sample, never a NaN plan
            w = torch.zeros_like(w)
            w[best] = 1.0
        else:
            w = w / total
        self.mean = (w[:, None, None] * actions.double()).sum(0).float()
        self.weights = w
        self.ess = float(1.0 / (w.double() ** 2).sum())  # (sum w)^2 / sum w^2 with sum w = 1
        return best

    @torch.no_grad()
    def step(self, image, goal, eps=None, elapsed_s=None):
        """image uint8 [1, H, W, 3]; returns the first action (linear, angular) as a tensor [2].
        elapsed_s: time since the last step (default: the last set_elapsed(), initially one dt)."""
        if elapsed_s is not None:
            self.set_elapsed(elapsed_s)
        eps = self.draw_noise() if eps is None else eps
        self.actions = self.sample(eps)
        coll, bump, pos = self.model(image, self.actions)
        self.rewards = self.reward(coll, bump, pos, self.actions, goal)
        self.best = self.update(self.actions, self.rewards)
        return self.mean[0].clone()
