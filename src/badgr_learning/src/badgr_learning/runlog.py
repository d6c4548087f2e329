"""What a training run leaves in its run directory, apart from the model: the run logger (config.yaml,
log.csv, TensorBoard scalars, the tqdm bar, learning_curves.png) and the checkpointer (checkpoints/last.pt
to resume from, checkpoints/best.pt with the lowest holdout loss). Used by rank 0 of train.py only."""
import csv
import math
import os

import numpy as np
import torch

CSV_HEADER = ['step', 'split', 'loss', 'collision', 'bumpy', 'position', 'samples_per_s']


class RunLog:
    """config.yaml, log.csv (appended to on resume), TensorBoard under tensorboard/, an optional tqdm bar."""

    def __init__(self, out_dir, cfg, step=0, resume=False, progress=True):
        import yaml
        from torch.utils.tensorboard import SummaryWriter
        self.out_dir = out_dir
        with open(os.path.join(out_dir, 'config.yaml'), 'w') as f:
            yaml.safe_dump(cfg, f, sort_keys=True)
        self.writer = SummaryWriter(os.path.join(out_dir, 'tensorboard'), purge_step=step if resume else None)
        self.csv_path = os.path.join(out_dir, 'log.csv')
        new = not (resume and os.path.exists(self.csv_path))
        self._csv_f = open(self.csv_path, 'w' if new else 'a', newline='')
        self._csv = csv.writer(self._csv_f)
        if new:
            self._csv.writerow(CSV_HEADER)
        self._bar = None
        if progress:
            from tqdm import tqdm
            self._bar = tqdm(total=cfg['steps'], initial=step, unit='step', desc='train')

    def tick(self):
        """One optimiser step done."""
        if self._bar is not None:
            self._bar.update(1)

    def train(self, step, parts, samples_per_s):
        """parts: mean loss and per-head losses since the last row."""
        self._csv.writerow([step, 'train'] + [parts[k] for k in CSV_HEADER[2:6]] + ['%.1f' % samples_per_s])
        for k, v in parts.items():
            self.writer.add_scalar('train/%s' % k, v, step)
        self.writer.add_scalar('train/samples_per_s', samples_per_s, step)
        self._csv_f.flush()
        if self._bar is not None:
            self._bar.set_postfix(loss='%.4f' % parts['loss'])

    def holdout(self, step, m):
        """m: train.evaluate's metrics."""
        lp = m['loss_parts']
        self._csv.writerow([step, 'holdout', m['loss'], lp['collision'], lp['bumpy'], lp['position'], ''])
        self.writer.add_scalar('holdout/loss', m['loss'], step)
        for k, v in lp.items():
            self.writer.add_scalar('holdout/%s' % k, v, step)
        self.writer.add_scalar('holdout/collision_auc', m['collision']['auc'], step)
        self.writer.add_scalar('holdout/bumpy_auc', m['bumpy']['auc'], step)
        self.writer.add_scalar('holdout/position_error_m', m['position']['mean_error_m'], step)
        self._csv_f.flush()

    def close(self):
        """Closes the bar, TensorBoard and log.csv, and draws learning_curves.png from log.csv."""
        if self._bar is not None:
            self._bar.close()
        self.writer.close()
        self._csv_f.close()
        plot_curves(self.csv_path, os.path.join(self.out_dir, 'learning_curves.png'))


class Checkpoints:
    """checkpoints/last.pt (model, optimiser, step, config, RNG states: --resume) and checkpoints/best.pt
    (weights of the lowest holdout loss so far, tensors and numbers only: loadable with weights_only and by
    --init). Both written atomically."""

    def __init__(self, out_dir):
        self.dir = os.path.join(out_dir, 'checkpoints')
        self.last_path = os.path.join(self.dir, 'last.pt')
        self.best_path = os.path.join(self.dir, 'best.pt')
        self.best_loss, self.best_step = math.inf, None

    def restore(self, model, opt, device):
        """Loads last.pt into model and opt, restores the RNG states and the best so far; returns the step."""
        if not os.path.exists(self.last_path):
            raise FileNotFoundError('--resume: no checkpoint at %s' % self.last_path)
        ck = torch.load(self.last_path, map_location=device, weights_only=False)
        model.load_state_dict(ck['model'])
        opt.load_state_dict(ck['optimizer'])
        torch.set_rng_state(ck['torch_rng'])
        np.random.set_state(ck['numpy_rng'])
        if os.path.exists(self.best_path):
            b = torch.load(self.best_path, map_location='cpu', weights_only=True)
            self.best_loss, self.best_step = float(b['holdout_loss']), int(b['step'])
        return int(ck['step'])

    def save_last(self, model, opt, step, cfg):
        self._save({'model': model.state_dict(), 'optimizer': opt.state_dict(), 'step': step, 'config': cfg,
                    'torch_rng': torch.get_rng_state(), 'numpy_rng': np.random.get_state()}, self.last_path)

    def offer_best(self, model, step, loss):
        """Keeps the weights if the holdout loss is the lowest so far."""
        if loss < self.best_loss:
            self.best_loss, self.best_step = loss, step
            self._save({'model': model.state_dict(), 'step': step, 'holdout_loss': loss}, self.best_path)

    def load_best(self, model, device):
        model.load_state_dict(torch.load(self.best_path, map_location=device, weights_only=True)['model'])

    def _save(self, obj, path):
        os.makedirs(self.dir, exist_ok=True)
        tmp = os.path.join(self.dir, '.%s.tmp' % os.path.basename(path))
        torch.save(obj, tmp)
        os.replace(tmp, path)


def plot_curves(csv_path, png_path):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    rows = list(csv.DictReader(open(csv_path)))
    fig, axes = plt.subplots(1, 4, figsize=(16, 3.5))
    for ax, key in zip(axes, ('loss', 'collision', 'bumpy', 'position')):
        for split in ('train', 'holdout'):
            pts = [(int(r['step']), float(r[key])) for r in rows if r['split'] == split and r[key] != '']
            if pts:
                ax.plot(*zip(*pts), label=split, marker='.' if split == 'holdout' else None)
        ax.set_title(key)
        ax.set_xlabel('step')
        ax.set_yscale('log' if key in ('loss', 'position') else 'linear')
        ax.legend()
    fig.tight_layout()
    fig.savefig(png_path, dpi=80)
    plt.close(fig)
