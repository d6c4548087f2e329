"""The Python reference planner: hand arithmetic, and the same action as the C++ core from the same noise."""
import json
import math
import os
import subprocess
import tempfile

import numpy as np
import pytest
import torch

from badgr_planner.reference import ReferencePlanner, unicycle_model
from badgr_planner.tools import find_tool, load_ops


def _const_model(coll=0.0, bump=0.0):
    """Positions from unicycle kinematics; constant event probabilities."""
    return unicycle_model(coll, bump)


def test_filter_hand_arithmetic():
    p = ReferencePlanner(_const_model(), num_samples=1, horizon=3)
    p.mean = torch.tensor([[0.8, 0.0], [0.8, 0.5], [0.8, -0.5]])
    eps = torch.zeros(1, 3, 2)
    eps[0, :, 1] = torch.tensor([0.1, -0.2, 0.3])
    a = p.sample(eps)
    # 0.6 (0.5 + 0.1) = 0.36; 0.6 (-0.7) + 0.4 * 0.36 = -0.276; 0.6 (-0.2) + 0.4 (-0.276) = -0.2304
    assert a[0, :, 1].tolist() == pytest.approx([0.36, -0.276, -0.2304], abs=1e-6)
    assert a[0, :, 0].tolist() == pytest.approx([0.8] * 3)


def test_mean_reduction_averages_over_the_horizon():
    # H = 2, alpha 0: costs (0.2 + 0.4) and (0 + 1); summed -0.6, -1.0; averaged -0.3, -0.5.
    coll = torch.tensor([[0.2, 0.4], [0.0, 1.0]])
    pos = torch.ones(2, 2, 2)
    args = (coll, torch.zeros(2, 2), pos, torch.zeros(2, 2, 2), (5.0, 0.0))
    p = ReferencePlanner(_const_model(), num_samples=2, horizon=2, alpha_pos=0.0, alpha_bumpy=0.0)
    assert p.horizon_reduction == 'mean'
    assert p.reward(*args).tolist() == pytest.approx([-0.3, -0.5])
    p = ReferencePlanner(_const_model(), num_samples=2, horizon=2, alpha_pos=0.0, alpha_bumpy=0.0,
                         horizon_reduction='sum')
    assert p.reward(*args).tolist() == pytest.approx([-0.6, -1.0])
    # ESS of weights 3 : 1 (gamma 1, rewards ln 3 and 0): 1 / (0.75^2 + 0.25^2) = 1.6
    p = ReferencePlanner(_const_model(), num_samples=2, horizon=1, gamma=1.0)
    p.update(torch.tensor([[[0.8, 1.0]], [[0.8, -1.0]]]), torch.tensor([math.log(3.0), 0.0]))
    assert p.ess == pytest.approx(1.6)


def test_standing_still_scores_half_the_position_term():
    # position exactly (0, 0): angle undefined, scored 0.5; alpha_pos 1, nothing else: R = -0.5 (H = 1)
    p = ReferencePlanner(_const_model(), num_samples=3, horizon=1, alpha_pos=1.0, alpha_bumpy=0.0)
    pos = torch.tensor([[[0.0, 0.0]], [[0.2, 0.0]], [[-0.2, 0.0]]])
    r = p.reward(torch.zeros(3, 1), torch.zeros(3, 1), pos, torch.zeros(3, 1, 2), (5.0, 0.0))
    assert r.tolist() == pytest.approx([-0.5, 0.0, -1.0])


def _one_step_rewards(degrees, coll=0.0, **shape):
    """R of one step 2 m out at each angle off a goal straight ahead (alpha_pos 1, alpha_bum 0, H = 1)."""
    p = ReferencePlanner(_const_model(), num_samples=len(degrees), horizon=1, alpha_pos=1.0, alpha_bumpy=0.0,
                         **shape)
    rad = torch.tensor(degrees, dtype=torch.float64) * math.pi / 180.0
    pos = (2.0 * torch.stack([torch.cos(rad), torch.sin(rad)], -1)).float()[:, None, :]
    n = len(degrees)
    return p.reward(torch.full((n, 1), coll), torch.zeros(n, 1), pos, torch.zeros(n, 1, 2), (10.0, 0.0))


def test_sigmoid_goal_form_hand_arithmetic():
    # The released code's R_pos = sigmoid(100 (angle / pi - 0.4)), as test_critics.cpp's
    # SigmoidFormHandArithmetic: 0 deg 1 / (1 + e^40) = 4.25e-18; 45 deg 1 / (1 + e^15) = 3.059e-7;
    # 60 deg 1 / (1 + e^6.667) = 1.271e-3; 72 deg 0.5; 90 deg 1 / (1 + e^-10) = 0.9999546; 180 deg 1.
    r = _one_step_rewards([0.0, 45.0, 60.0, 72.0, 90.0, 180.0], goal_angle_form='sigmoid')
    assert r.tolist() == pytest.approx([0.0, -3.059e-7, -1.271e-3, -0.5, -0.9999546, -1.0], abs=1e-5)
    assert float(r[1]) == pytest.approx(-3.059e-7, rel=1e-3)
    assert float(r[2]) == pytest.approx(-1.271e-3, rel=1e-3)
    # Linear (the default): angle / 180 deg: 0, 0.25, 1/3, 0.4, 0.5, 1.
    r = _one_step_rewards([0.0, 45.0, 60.0, 72.0, 90.0, 180.0])
    assert r.tolist() == pytest.approx([0.0, -0.25, -1 / 3, -0.4, -0.5, -1.0], abs=1e-6)
    # Gated by the collision: p_coll 0.5 at 90 deg, R = -(0.5 + 0.5 * 0.9999546 + 0.5) = -1.4999773.
    r = _one_step_rewards([90.0], coll=0.5, goal_angle_form='sigmoid')
    assert float(r[0]) == pytest.approx(-1.4999773, abs=1e-6)
    # Centre 0.6 (108 deg, the released code's default): 90 deg 1 / (1 + e^10) = 4.540e-5; scale 10 at
    # centre 0.4: 90 deg 1 / (1 + e^-1) = 0.7310586.
    r = _one_step_rewards([90.0, 108.0], goal_angle_form='sigmoid', goal_sigmoid_center=0.6)
    assert r.tolist() == pytest.approx([-4.540e-5, -0.5], abs=1e-5)
    r = _one_step_rewards([90.0], goal_angle_form='sigmoid', goal_sigmoid_scale=10.0)
    assert float(r[0]) == pytest.approx(-0.7310586, abs=1e-6)
    # Standing still (position (0, 0)) is scored as 90 deg: 0.9999546.
    p = ReferencePlanner(_const_model(), num_samples=1, horizon=1, alpha_bumpy=0.0, goal_angle_form='sigmoid')
    r = p.reward(torch.zeros(1, 1), torch.zeros(1, 1), torch.zeros(1, 1, 2), torch.zeros(1, 1, 2), (5.0, 0.0))
    assert float(r[0]) == pytest.approx(-0.9999546, abs=1e-6)
    # The ends of the accepted range saturate, never NaN: centre 1, scale 1000 at 0 deg; centre 0 at 180 deg.
    steep = dict(goal_angle_form='sigmoid', goal_sigmoid_scale=1000.0)
    r = _one_step_rewards([0.0], goal_sigmoid_center=1.0, **steep)
    assert float(r[0]) == 0.0
    r = _one_step_rewards([180.0], goal_sigmoid_center=0.0, **steep)
    assert float(r[0]) == -1.0


def test_goal_form_is_validated():
    cases = [
        (dict(goal_angle_form='step'), "goal_angle_form must be 'linear' or 'sigmoid' (got 'step')"),
        (dict(goal_sigmoid_center=1.5), 'goal_sigmoid_center must be in [0, 1] (angle / pi; got 1.5)'),
        (dict(goal_sigmoid_center=float('nan')), 'goal_sigmoid_center must be in [0, 1]'),
        (dict(goal_angle_form='sigmoid', goal_sigmoid_scale=0.0),
         'goal_sigmoid_scale must be in [1, 1000] (got 0)'),
        (dict(goal_sigmoid_scale=2000.0), 'goal_sigmoid_scale must be in [1, 1000] (got 2000)'),
    ]
    for kwargs, message in cases:
        with pytest.raises(ValueError) as e:
            ReferencePlanner(_const_model(), **kwargs)
        assert message in str(e.value)
    # the ends of the ranges are accepted
    for center, scale in ((0.0, 1.0), (1.0, 1000.0)):
        p = ReferencePlanner(_const_model(), goal_angle_form='sigmoid', goal_sigmoid_center=center,
                             goal_sigmoid_scale=scale)
        assert (p.goal_sigmoid_center, p.goal_sigmoid_scale) == (center, scale)


def test_gamma_is_validated_and_weights_never_nan():
    for g in (0.0, -1.0, float('inf'), float('nan'), 1e39):
        with pytest.raises(ValueError):
            ReferencePlanner(_const_model(), gamma=g)
    p = ReferencePlanner(_const_model(), num_samples=3, horizon=1, gamma=1e6)
    a = torch.tensor([[[0.8, 0.3]], [[0.8, -1.0]], [[0.8, 1.0]]])
    assert p.update(a, torch.tensor([-2.0, -2.0001, -2.5])) == 0
    assert not p.fell_back and float(p.mean[0, 1]) == pytest.approx(0.3)
    p.gamma = float('inf')  # bypassing validation: every weight NaN -> the best sample
    assert p.update(a, torch.tensor([-1.0, -0.5, -3.0])) == 1
    assert p.fell_back and float(p.mean[0, 1]) == pytest.approx(-1.0)


def test_warm_start_shifts_by_the_elapsed_time():
    p = ReferencePlanner(_const_model(), num_samples=1, horizon=4)
    p.mean = torch.tensor([[0.8, 0.1], [0.8, 0.2], [0.8, 0.3], [0.8, 0.4]])
    # 4 Hz: one step (a^_1, a^_2, a^_3, a^_3), exactly
    p.set_elapsed(0.25)
    assert p.shifted_mean()[:, 1].tolist() == p.mean[[1, 2, 3, 3], 1].tolist()
    # 10 Hz: 0.4 steps, m_h = 0.6 a^_h + 0.4 a^_{h+1}: 0.14, 0.24, 0.34, then the last held 0.4
    p.set_elapsed(0.1)
    assert p.shifted_mean()[:, 1].tolist() == pytest.approx([0.14, 0.24, 0.34, 0.4], abs=1e-6)
    with pytest.raises(ValueError):
        p.set_elapsed(-1.0)


def test_reward_collision_dominates():
    p = ReferencePlanner(_const_model(), num_samples=2, horizon=1, alpha_pos=2.0, alpha_bumpy=3.0)
    coll = torch.tensor([[1.0], [0.0]])
    bump = torch.tensor([[0.0], [1.0]])
    pos = torch.tensor([[[1.0, 0.0]], [[-1.0, 0.0]]])
    r = p.reward(coll, bump, pos, torch.zeros(2, 1, 2), (5.0, 0.0))
    # collided: -(1 + 2 + 3) = -6; worst free: -(0 + 2 * 1 + 3 * 1) = -5
    assert r.tolist() == pytest.approx([-6.0, -5.0])


def test_turns_towards_the_goal():
    # Goal 90 deg to the left, nothing to avoid: a few steps must command a left turn (> 0.5 rad/s).
    p = ReferencePlanner(_const_model(), num_samples=512, seed=3)
    img = torch.zeros(1, 96, 128, 3, dtype=torch.uint8)
    for _ in range(3):
        a = p.step(img, (0.0, 10.0))
    assert float(a[1]) > 0.5
    assert float(a[0]) == pytest.approx(0.8)


def test_rejects_bad_settings():
    with pytest.raises(ValueError):
        ReferencePlanner(_const_model(), beta=1.5)
    with pytest.raises(ValueError):
        ReferencePlanner(_const_model(), planned=(False, False))
    with pytest.raises(ValueError):
        ReferencePlanner(_const_model(), horizon_reduction='average')


# The shipped default model (trained weights): the planner package's own, so the equivalence check needs
# neither badgr_learning nor a random export.
DEFAULT_MODEL = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'models', 'default',
                             'model.pt')


LINEAR = ('linear', 0.4, 100.0)


@pytest.mark.parametrize('goal,filter_init,plan_linear,gamma,reduction,elapsed,constant,goal_form', [
    ((8.0, 3.0), 'zero', 0, 50.0, 'mean', 0.25, 0, LINEAR),
    ((8.0, 3.0), 'zero', 0, 5.0, 'sum', 0.1, 0, LINEAR),  # sum at gamma 50, H 12: all weight on one sample
    ((-2.0, -6.0), 'previous', 1, 5.0, 'mean', 0.1, 0, LINEAR),
    ((-2.0, -6.0), 'zero', 0, 50.0, 'mean', 0.25, 41, LINEAR),
    ((8.0, 3.0), 'previous', 1, 5.0, 'mean', 0.1, 7, LINEAR),
    # the released code's goal term: the goal 108 deg off, the samples on both sides of the 72 deg step
    ((-2.0, -6.0), 'zero', 0, 50.0, 'mean', 0.25, 0, ('sigmoid', 0.4, 100.0)),
    ((-2.0, -6.0), 'previous', 1, 5.0, 'sum', 0.1, 41, ('sigmoid', 0.4, 100.0)),
    # a step at 18 deg, gentler, the goal 20.6 deg off
    ((8.0, 3.0), 'zero', 0, 50.0, 'mean', 0.25, 7, ('sigmoid', 0.1, 30.0)),
])
def test_cpp_and_python_choose_the_same_action(goal, filter_init, plan_linear, gamma, reduction, elapsed,
                                               constant, goal_form):
    tool = find_tool('badgr_planner_replay')
    with open(os.path.join(os.path.dirname(DEFAULT_MODEL), 'model.json')) as f:
        H = json.load(f)['horizon']   # the planner refuses any other H for this model
    N = 1024
    with tempfile.TemporaryDirectory() as d:
        model_path = DEFAULT_MODEL
        rng = np.random.default_rng(5)
        img = rng.integers(0, 256, (96, 128, 3), dtype=np.uint8)
        eps = rng.standard_normal((N, H, 2)).astype(np.float32)
        if not plan_linear:
            eps[..., 0] = 0.0
        mean = np.stack([np.full(H, 0.8 if not plan_linear else 1.1), np.linspace(-0.5, 0.7, H)], 1)
        mean = mean.astype(np.float32)
        img.tofile(os.path.join(d, 'img.u8'))
        eps.tofile(os.path.join(d, 'eps.f32'))
        mean.tofile(os.path.join(d, 'mean.f32'))
        out = os.path.join(d, 'out.f32')
        args = [tool, '--model', model_path, '--image', os.path.join(d, 'img.u8'),
                '--eps', os.path.join(d, 'eps.f32'), '--mean', os.path.join(d, 'mean.f32'), '--out', out,
                '--samples', str(N), '--horizon', str(H), '--goal_x', str(goal[0]), '--goal_y', str(goal[1]),
                '--filter_init', filter_init, '--plan_linear', str(plan_linear), '--gamma', str(gamma),
                '--alpha_pos', '1.5', '--alpha_bumpy', '0.7', '--horizon_reduction', reduction,
                '--elapsed', str(elapsed), '--constant_samples', str(constant),
                '--goal_angle_form', goal_form[0], '--goal_sigmoid_center', repr(goal_form[1]),
                '--goal_sigmoid_scale', repr(goal_form[2])]
        res = subprocess.run(args, capture_output=True, text=True, timeout=120)
        assert res.returncode == 0, res.stderr
        raw = np.fromfile(out, dtype=np.float32)
        cpp_mean = raw[:2 * H].reshape(H, 2)
        cpp_rewards = raw[2 * H:2 * H + N]
        cpp_actions = raw[2 * H + N:].reshape(N, H, 2)

        load_ops()  # model.pt calls badgr::action_lstm
        model = torch.jit.load(model_path)
        model = torch.jit.optimize_for_inference(model)
        p = ReferencePlanner(model, num_samples=N, horizon=H, gamma=gamma, filter_init=filter_init,
                             planned=(bool(plan_linear), True), alpha_pos=1.5, alpha_bumpy=0.7,
                             horizon_reduction=reduction, constant_samples=constant,
                             goal_angle_form=goal_form[0], goal_sigmoid_center=goal_form[1],
                             goal_sigmoid_scale=goal_form[2])
        p.mean = torch.from_numpy(mean.copy())
        a = p.step(torch.from_numpy(img[None].copy()), goal, eps=torch.from_numpy(eps), elapsed_s=elapsed)
        np.testing.assert_allclose(cpp_actions, p.actions.numpy(), atol=1e-6)
        # float32 sums of 12 steps' costs (rewards up to ~30 in magnitude with the summed cost): LibTorch and
        # torch eager may order the reductions differently, measured up to 1.6e-4 apart (5.6e-6 relative)
        np.testing.assert_allclose(cpp_rewards, p.rewards.numpy(), rtol=1e-5, atol=1e-4)
        np.testing.assert_allclose(cpp_mean, p.mean.numpy(), atol=1e-4)
        assert abs(float(a[1]) - cpp_mean[0, 1]) < 1e-4
        # Not a degenerate case: the weights are spread (more than one sample counts) and the update moved
        # the first action away from where the shifted mean put it.
        assert float((p.weights > 1e-3).sum()) >= 2
        assert not math.isclose(float(a[1]), float(mean[1, 1]), abs_tol=1e-3)
        if goal_form[0] != 'linear':
            # The form matters on these inputs: the same predictions under the linear term reward differently,
            # so agreeing with the reference means the C++ side used the sigmoid too.
            with torch.no_grad():
                coll, bump, pos = model(torch.from_numpy(img[None].copy()), p.actions)
                p.goal_angle_form = 'linear'
                linear = p.reward(coll, bump, pos, p.actions, goal).numpy()
            assert np.abs(linear - cpp_rewards).max() > 1e-2
        if constant:   # the constant samples are there, on both sides
            w = cpp_actions[N - constant:, :, 1]
            assert np.all(w == w[:, :1]) and w[0, 0] == -1.0 and w[-1, 0] == 1.0
