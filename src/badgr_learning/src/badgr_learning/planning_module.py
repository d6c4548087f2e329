"""What model.pt runs: ShippedModel's function (sigmoid probabilities, positions in metres) restructured
for the planner's step, one image and N action sequences, on a CPU.

The same weights and the same arithmetic up to rounding (export_torchscript checks it against the eager
ShippedModel within 1e-5). forward: the CNN encodes the one image (ATen), then one operator,
badgr::action_lstm of badgr_planner's libbadgr_planner_ops.so (load_ops), runs everything per sequence:
the action MLP, the LSTM and the heads, all H steps of a few sequences at a time with their state in the
L1 cache (register-blocked products over packed weights, the gates' sigmoids with a vectorised exp, on all
intra-op threads). The action normalisation is folded into the first action layer.

forward_aten, the pure-ATen form of the same forward (the reference the operator is tested against, and
what model.pt ran before the operator), arranged so the step costs little more than its matrix products:
- time-major buffers: step t reads one contiguous row block [h_(t-1) | x_t | 1 | 0] of N x 88 floats and
  multiplies it by the stacked [W_hh; W_ih; bias] in one GEMM (K 88), writing the gates into one buffer
  reused by every step (the hidden states land in the next step's block, where the heads read them);
- the first step's recurrent term h0 W_hh is the same for every sequence (one image): computed once on
  [1, units] and folded into the bias row, so step 0 multiplies only the actions;
- one sigmoid over all four gates: the gate order i, f, g, o becomes i, f, o, g, and g's rows are doubled
  so that tanh(x) = 2 sigmoid(2x) - 1 comes out of the same call; the cell state is kept doubled (c2 = 2c)
  and the hidden state halved (h~ = h / 2, W_hh and head1 doubled), so tanh(c) costs one sigmoid and one
  subtraction; every factor is a power of two, exact in binary;
- the heads run once over all N x H hidden states ([N*H, units], a view of the buffer, no copy);
- oneDNN's LSTM is not used: at N 4096 its whole-sequence gate workspace (N*H*4*units floats, 50 MB at
  H 12) does not fit the cache.
Still ~6 passes per step over [N, 4U] and [N, U] buffers out of the cache and ~170 small parallel ops per
forward: 2.6-3x the step's FLOP bound at N 4096, H 12, where the operator gives <= 2x
(src/badgr_planner/README.md).
"""

import torch
import torch.nn as nn
import torch.nn.functional as F

# badgr_planner owns the operator library and its loader (one finder); re-exported for this package's callers
from badgr_planner.tools import OPS_LIBRARY, OPS_LIBRARY_ENV, load_ops, ops_library_path  # noqa: F401


def _gate_rows(units):
    """Row order i, f, o, g of PyTorch's i, f, g, o gate stacking."""
    return torch.cat([torch.arange(0, 2 * units), torch.arange(3 * units, 4 * units),
                      torch.arange(2 * units, 3 * units)])


class PlanningModule(nn.Module):
    """forward(image uint8 [1, H, W, 3], actions [N, H, 2]) -> (collision_prob [N, H], bumpy_prob [N, H],
    position [N, H, 2]), as ShippedModel(model); H is the model's horizon (fixed at export). One image for
    all N sequences: an image batch other than 1 is refused (by the operator, so also in the traced file)."""

    def __init__(self, model):
        super().__init__()
        load_ops()
        self.model = model
        units, lstm = model.lstm_units, model.lstm
        self.units, self.horizon, self.inputs = units, model.horizon, lstm.input_size
        # one row of xh: [h~ (units) | x (inputs) | 1 | 0 padding], a multiple of 8 floats (32 bytes)
        self.width = -(-(units + self.inputs + 1) // 8) * 8
        rows = _gate_rows(units)
        scale = torch.ones(4 * units, 1)
        scale[3 * units:] = 2.0  # g's pre-activation doubled: tanh(x) = 2 sigmoid(2x) - 1
        with torch.no_grad():
            # h = 2 h~ (h~ = o (sigmoid(2c) - 1/2)): W_hh and head1 take the factor 2 (exact in binary)
            w = torch.zeros(4 * units, self.width)
            w[:, :units] = 2.0 * lstm.weight_hh_l0
            w[:, units:units + self.inputs] = lstm.weight_ih_l0
            w[:, units + self.inputs] = lstm.bias_ih_l0 + lstm.bias_hh_l0
            w = w[rows] * scale
            head1 = 2.0 * model.head1.weight
            # the operator's action layer takes the actions as they come: (a - mid) / half folded into act1
            act1_w = model.act1.weight / model.action_half
            act1_b = model.act1.bias - act1_w @ model.action_mid
        self.register_buffer('w_t', w.t().contiguous())  # [width, 4U]
        self.register_buffer('head1_w', head1.contiguous())
        self.register_buffer('act1_w', act1_w.contiguous())
        self.register_buffer('act1_b', act1_b.contiguous())

    def forward(self, image, actions):
        m, lstm = self.model, self.model.lstm
        h0, c0 = m.encode(image)  # [1, U] each: one image for all sequences
        y = torch.ops.badgr.action_lstm(
            actions, self.act1_w, self.act1_b, m.act2.weight, m.act2.bias, h0, c0, lstm.weight_ih_l0,
            lstm.weight_hh_l0, lstm.bias_ih_l0, lstm.bias_hh_l0, m.head1.weight, m.head1.bias, m.head2.weight,
            m.head2.bias)
        return torch.sigmoid(y[..., 0]), torch.sigmoid(y[..., 1]), y[..., 2:4]

    def forward_aten(self, image, actions):
        """The same outputs in ATen ops only (the reference of forward; eager, not what model.pt holds)."""
        if image.shape[0] != 1:
            raise ValueError('PlanningModule encodes one image for all N action sequences: image batch '
                             'must be 1, got %d' % image.shape[0])
        m, units, steps, k, width = self.model, self.units, self.horizon, self.inputs, self.width
        h0, c0 = m.encode(image)  # [1, U] each: one image for all sequences
        n = actions.shape[0]
        # xh[t] = [h~_(t-1) | x_t | 1 | 0]: time-major, so xh[t] is one contiguous [N, width] block
        xh = actions.new_empty((steps + 1, n, width))
        a = ((actions - m.action_mid) / m.action_half).transpose(0, 1)  # [H, N, 2]
        xh[:steps, :, units:units + k] = m.act2(F.relu(m.act1(a)))
        xh[:steps, :, units + k + 1:] = 0.0  # padding (times zero weights: must not be NaN)
        xh[:steps, :, units + k] = 1.0
        gates = actions.new_empty((n, 4 * units))
        # step 0: h0 W_hh is the same for every sequence (one image): folded into the bias row
        w0 = torch.cat([self.w_t[units:units + k],
                        self.w_t[units + k:units + k + 1] + torch.mm(h0, self.w_t[:units]) * 0.5,
                        self.w_t[units + k + 1:]], 0)
        c2 = 2.0 * c0  # c2 = 2c: tanh(c) = 2 sigmoid(c2) - 1
        for t in range(steps):
            if t == 0:
                torch.mm(xh[0, :, units:], w0, out=gates)
            else:
                torch.mm(xh[t], self.w_t, out=gates)
            gates.sigmoid_()
            g4 = gates[:, 3 * units:].mul_(4.0).sub_(2.0)  # 2 tanh(g)
            c2 = torch.addcmul(gates[:, units:2 * units] * c2, gates[:, :units], g4)
            torch.mul(gates[:, 2 * units:3 * units], torch.sigmoid(c2).sub_(0.5), out=xh[t + 1, :, :units])
        hidden = xh[1:, :, :units].reshape(steps * n, units)  # h~, a view: row stride width
        y = m.head2(F.relu(F.linear(hidden, self.head1_w, m.head1.bias))).view(steps, n, 4).transpose(0, 1)
        return torch.sigmoid(y[..., 0]), torch.sigmoid(y[..., 1]), y[..., 2:4]
