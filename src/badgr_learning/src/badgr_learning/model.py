"""The BADGR predictive model, its losses, and TorchScript export (model.pt + model.json).

f(image_t, a_t..t+H-1) -> per step h: collision logit, bumpy logit, position (x forward, y left) of the
state after actions 0..h, in metres in the robot frame at time t.

CNN (conv 32@5x5/2, 64@3x3/2, 64@3x3/2, ReLU, valid; flatten; FC 256 ReLU; FC 128), then FC 128 ReLU,
FC 128 split into the LSTM(64) initial (c, h). Actions (normalised to [-1, 1] with the action limits)
through FC 16 ReLU, FC 16 into the LSTM step by step; per-step head FC 32 ReLU, FC 4.
One multi-head network: collision is balanced by the 50/50 window sampler, bumpy by pos_weight.
The image size, H and action limits come in a ModelConfig, from a training config or a model.json.
"""

import dataclasses
import datetime
import json
import os
import warnings
import zipfile

import torch
import torch.nn as nn
import torch.nn.functional as F

from badgr_learning import camera as cameras
from badgr_learning import planning_module

# model.pt calls badgr_planner's operator badgr::action_lstm: registered here when the workspace has it
# built, so that any torch.jit.load after this import finds it (load_for_inference insists, with the reason)
planning_module.load_ops(required=False)

MODEL_FORMAT = 'badgr-model'
MODEL_VERSION = 1


def _conv_out(n, k, s):
    return (n - k) // s + 1


@dataclasses.dataclass(frozen=True)
class ModelConfig:
    """The model's input size, horizon and action limits: the keys a training config (train.load_config)
    and a model.json share, so a model is built from either (there is no default here: a training config
    takes its image size from export's settings and its limits from the robot profile)."""
    image_height: int             # input image height [px]
    image_width: int              # input image width [px]
    horizon: int                  # H: actions per sequence, predicted steps
    action_low: tuple             # lower limits (linear [m/s], angular [rad/s]): normalised to -1
    action_high: tuple            # upper limits (linear [m/s], angular [rad/s]): normalised to +1
    lstm_units: int = 64          # the architecture's LSTM width (not in model.json)

    @classmethod
    def from_dict(cls, d):
        """From a training config or a model.json (a dict); ValueError naming a missing key."""
        missing = [k for k in MODEL_KEYS if d.get(k) is None]
        if missing:
            raise ValueError('model config: no %s (a training config or a model.json gives them)'
                             % ', '.join(missing))
        return cls(int(d['image_height']), int(d['image_width']), int(d['horizon']),
                   tuple(float(v) for v in d['action_low']), tuple(float(v) for v in d['action_high']))


# The keys ModelConfig.from_dict reads (a training config's and model.json's).
MODEL_KEYS = ('image_height', 'image_width', 'horizon', 'action_low', 'action_high')


class BadgrModel(nn.Module):
    def __init__(self, config=None):
        if not isinstance(config, ModelConfig):
            raise TypeError('BadgrModel needs a ModelConfig (or BadgrModel.from_config(a training config or '
                            'model.json)), got %r' % (config,))
        super().__init__()
        self.config = config
        image_height, image_width, lstm_units = config.image_height, config.image_width, config.lstm_units
        self.image_height, self.image_width, self.horizon = image_height, image_width, config.horizon
        self.conv1 = nn.Conv2d(3, 32, 5, stride=2)
        self.conv2 = nn.Conv2d(32, 64, 3, stride=2)
        self.conv3 = nn.Conv2d(64, 64, 3, stride=2)
        h = _conv_out(_conv_out(_conv_out(image_height, 5, 2), 3, 2), 3, 2)
        w = _conv_out(_conv_out(_conv_out(image_width, 5, 2), 3, 2), 3, 2)
        if h <= 0 or w <= 0:
            raise ValueError('image %dx%d too small for the CNN' % (image_width, image_height))
        self.fc1 = nn.Linear(64 * h * w, 256)
        self.fc2 = nn.Linear(256, 128)
        self.fc3 = nn.Linear(128, 128)
        self.fc4 = nn.Linear(128, 2 * lstm_units)
        self.act1 = nn.Linear(2, 16)
        self.act2 = nn.Linear(16, 16)
        self.lstm = nn.LSTM(16, lstm_units, batch_first=True)
        self.head1 = nn.Linear(lstm_units, 32)
        self.head2 = nn.Linear(32, 4)
        self.lstm_units = lstm_units
        low = torch.tensor(config.action_low, dtype=torch.float32)
        high = torch.tensor(config.action_high, dtype=torch.float32)
        if (high <= low).any():
            raise ValueError('action_high must exceed action_low')
        self.register_buffer('action_mid', (high + low) / 2)
        self.register_buffer('action_half', (high - low) / 2)

    @classmethod
    def from_config(cls, d):
        """The model of a training config (train.load_config) or a model.json (a dict)."""
        return cls(ModelConfig.from_dict(d))

    def encode(self, image):
        """uint8 [B, H, W, 3] RGB -> LSTM initial (h0, c0), each [B, units]."""
        x = image.permute(0, 3, 1, 2).float() * (2.0 / 255.0) - 1.0
        x = F.relu(self.conv1(x))
        x = F.relu(self.conv2(x))
        x = F.relu(self.conv3(x))
        x = torch.flatten(x, 1)
        x = F.relu(self.fc1(x))
        x = self.fc2(x)
        x = F.relu(self.fc3(x))
        x = self.fc4(x)
        c0, h0 = torch.split(x, self.lstm_units, dim=1)
        return h0, c0

    def forward(self, image, actions):
        """image uint8 [B, H, W, 3] with B == 1 or B == N; actions [N, H, 2] physical units.

        Returns logits (collision [N, H], bumpy [N, H]) and position [N, H, 2].
        """
        h0, c0 = self.encode(image)
        n = actions.shape[0]
        h0 = h0.expand(n, -1).unsqueeze(0).contiguous()
        c0 = c0.expand(n, -1).unsqueeze(0).contiguous()
        a = (actions - self.action_mid) / self.action_half
        a = self.act2(F.relu(self.act1(a)))
        out, _ = self.lstm(a, (h0, c0))
        y = self.head2(F.relu(self.head1(out)))
        return y[..., 0], y[..., 1], y[..., 2:4]


class ShippedModel(nn.Module):
    """What model.pt contains: probabilities after sigmoid, positions in metres."""

    def __init__(self, model):
        super().__init__()
        self.model = model

    def forward(self, image, actions):
        coll, bump, pos = self.model(image, actions)
        return torch.sigmoid(coll), torch.sigmoid(bump), pos


def masked_mean(x, mask):
    return (x * mask).sum() / mask.sum().clamp(min=1.0)


def losses(model_out, batch, weights, bumpy_pos_weight):
    """Total loss and its parts. weights: {'collision', 'bumpy', 'position'}."""
    coll, bump, pos = model_out
    pw = torch.tensor(bumpy_pos_weight, dtype=bump.dtype, device=bump.device)
    lc = masked_mean(F.binary_cross_entropy_with_logits(coll, batch['collision'], reduction='none'),
                     batch['collision_mask'])
    lb = masked_mean(F.binary_cross_entropy_with_logits(bump, batch['bumpy'], pos_weight=pw,
                                                        reduction='none'), batch['bumpy_mask'])
    lp = masked_mean(0.5 * ((pos - batch['position']) ** 2).sum(-1), batch['position_mask'])
    total = weights['collision'] * lc + weights['bumpy'] * lb + weights['position'] * lp
    return total, {'collision': lc.detach(), 'bumpy': lb.detach(), 'position': lp.detach()}


def l2_kernels(model):
    """0.5 * sum of squared weights of conv / linear / LSTM kernels (no biases), TF l2_regularizer style."""
    s = 0.0
    for name, p in model.named_parameters():
        if 'bias' not in name:
            s = s + 0.5 * (p ** 2).sum()
    return s


def model_metadata(model, config=None, manifest_sha256=None, dt=0.25, camera=None):
    """model.json's fields; camera: the training dataset's (badgr_learning.camera; None: pinhole)."""
    return {
        'format': MODEL_FORMAT, 'version': MODEL_VERSION,
        'image_height': model.image_height, 'image_width': model.image_width, 'image_channels': 3,
        'image_encoding': 'rgb8', 'horizon': model.horizon, 'dt': dt,
        'camera': cameras.normalise(camera) if camera is not None else dict(cameras.PINHOLE),
        'action_names': ['linear', 'angular'],
        'action_low': [float(v) for v in (model.action_mid - model.action_half).tolist()],
        'action_high': [float(v) for v in (model.action_mid + model.action_half).tolist()],
        'outputs': ['collision_prob', 'bumpy_prob', 'position'],
        'dataset_manifest_sha256': manifest_sha256,
        'torch_version': torch.__version__,
        'created': datetime.datetime.now(datetime.timezone.utc).isoformat(timespec='seconds'),
        'config': config or {},
    }


def load_for_inference(path):
    """model.pt -> the module to run: loaded, then torch.jit.optimize_for_inference.

    model.pt is saved frozen but not optimised: optimize_for_inference folds weights into MKLDNN constants
    that torch.jit.save writes but torch.jit.load cannot read back ("required keyword attribute 'value' is
    undefined", torch 2.13), so every consumer optimises after loading (C++:
    torch::jit::optimize_for_inference(module), torch/csrc/jit/api/module.h).
    The planning module calls badgr_planner's operator badgr::action_lstm: its library is loaded first
    (planning_module.load_ops; FileNotFoundError naming the library and what to do when it is not built).
    """
    planning_module.load_ops()
    with warnings.catch_warnings():
        warnings.filterwarnings('ignore', category=DeprecationWarning, module=r'torch\.jit.*')
        return torch.jit.optimize_for_inference(torch.jit.load(path, map_location='cpu'))


def strip_debug_info(path):
    """Rewrite a saved TorchScript file without its `*.debug_pkl` records: the source ranges of the trace,
    which name the exporting machine's file paths (they would ship inside model.pt and show in TorchScript
    error tracebacks). torch.jit.load reads them only if present; code, constants and weights are kept."""
    tmp = path + '.strip'
    try:
        with zipfile.ZipFile(path) as zi, zipfile.ZipFile(tmp, 'w', zipfile.ZIP_STORED) as zo:
            for info in zi.infolist():
                if not info.filename.endswith('.debug_pkl'):
                    zo.writestr(info, zi.read(info.filename))
    except BaseException:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise
    os.replace(tmp, path)


def export_torchscript(model, out_dir, config=None, manifest_sha256=None, dt=0.25, trace_n=64,
                       check_tol=1e-5, camera=None):
    """Write out_dir/model.pt (planning_module.PlanningModule traced with N = trace_n, frozen) and
    out_dir/model.json (camera: the training dataset's, badgr_learning.camera; None: pinhole).

    The saved file is loaded back both plain and optimised for inference and checked against the eager
    ShippedModel for N = 1, 7 and trace_n; returns the max abs difference of any output.
    """
    model = model.cpu().eval()
    shipped = ShippedModel(model).eval()
    g = torch.Generator().manual_seed(0)
    img = torch.randint(0, 256, (1, model.image_height, model.image_width, 3), dtype=torch.uint8, generator=g)

    def acts(n):
        r = torch.rand(n, model.horizon, 2, generator=g)
        return model.action_mid - model.action_half + 2 * model.action_half * r
    os.makedirs(out_dir, exist_ok=True)
    tmp_pt = os.path.join(out_dir, '.model.pt.tmp')
    with torch.no_grad(), warnings.catch_warnings():
        # the LSTM's Python-side shape checks and torch.jit's deprecation notices are expected here; the
        # traced module is checked against eager below instead
        warnings.filterwarnings('ignore', category=torch.jit.TracerWarning)
        warnings.filterwarnings('ignore', category=DeprecationWarning, module=r'torch\.jit.*')
        traced = torch.jit.trace(planning_module.PlanningModule(model).eval(), (img, acts(trace_n)),
                                 check_trace=False)
        frozen = torch.jit.freeze(traced.eval())
        torch.jit.save(frozen, tmp_pt)
        strip_debug_info(tmp_pt)
        worst = 0.0
        for loaded in (torch.jit.load(tmp_pt), load_for_inference(tmp_pt)):
            for n in (1, 7, trace_n):
                a = acts(n)
                for _ in range(2):  # the profiling executor specialises on the first runs
                    got = loaded(img, a)
                ref = shipped(img, a)
                for x, y in zip(got, ref):
                    if x.shape != y.shape:
                        raise RuntimeError('traced model output shape %s != eager %s for N=%d'
                                           % (tuple(x.shape), tuple(y.shape), n))
                    worst = max(worst, float((x - y).abs().max()))
    if worst > check_tol:
        os.remove(tmp_pt)
        raise RuntimeError('traced model differs from eager by %.3g > %.1g' % (worst, check_tol))
    os.replace(tmp_pt, os.path.join(out_dir, 'model.pt'))
    meta = model_metadata(model, config, manifest_sha256, dt, camera)
    with open(os.path.join(out_dir, 'model.json'), 'w') as f:
        json.dump(meta, f, indent=1, sort_keys=True)
        f.write('\n')
    return worst


def model_horizon(model_path):
    """H of a model.pt, from the model.json beside it (the contract the planner reads too)."""
    path = os.path.join(os.path.dirname(os.path.abspath(model_path)), 'model.json')
    return int(load_metadata_checked(path, {})['horizon'])


def model_camera(meta):
    """The camera a model was trained on (badgr_learning.camera) from its model.json (a dict): its
    `camera`, pinhole without one (every model made before it was recorded, models/default included)."""
    return cameras.normalise(meta['camera'], 'model.json camera') if meta.get('camera') is not None \
        else dict(cameras.PINHOLE)


def load_metadata_checked(path, expect):
    """Read model.json and check the keys in `expect` ({key: value}); raises ValueError naming a mismatch."""
    with open(path) as f:
        meta = json.load(f)
    if meta.get('format') != MODEL_FORMAT:
        raise ValueError('%s: not a badgr model (format %r)' % (path, meta.get('format')))
    for k, v in expect.items():
        if meta.get(k) != v:
            raise ValueError('%s: %s is %r, expected %r' % (path, k, meta.get(k), v))
    return meta
