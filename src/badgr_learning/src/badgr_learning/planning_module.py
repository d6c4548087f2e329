"""What model.pt runs: ShippedModel's function (sigmoid probabilities, positions in metres) restructured
for the planner's step, one image and N action sequences, on a CPU.

The same weights and the same arithmetic up to rounding (export_torchscript checks it against the eager
ShippedModel within 1e-5), arranged so the step costs little more than its matrix products:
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
"""

import torch
import torch.nn as nn
import torch.nn.functional as F


def _gate_rows(units):
    """Row order i, f, o, g of PyTorch's i, f, g, o gate stacking."""
    return torch.cat([torch.arange(0, 2 * units), torch.arange(3 * units, 4 * units),
                      torch.arange(2 * units, 3 * units)])


class PlanningModule(nn.Module):
    """forward(image uint8 [1, H, W, 3], actions [N, H, 2]) -> (collision_prob [N, H], bumpy_prob [N, H],
    position [N, H, 2]), as ShippedModel(model); H is the model's horizon (fixed at export)."""

    def __init__(self, model):
        super().__init__()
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
        self.register_buffer('w_t', w.t().contiguous())  # [width, 4U]
        self.register_buffer('head1_w', head1.contiguous())

    def forward(self, image, actions):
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
