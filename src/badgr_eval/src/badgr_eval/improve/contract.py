"""The improve loop's starting model and dataset against its training config: a model that `train --init`
can fine-tune with that config, a dataset (an export output directory) of the same image size and dt.
Each check raises LoopError naming the loop key (``key``: model, data)."""
import os

from badgr_eval.improve.errors import LoopError
from badgr_eval.schema import fail
from badgr_learning.fileio import read_json

#: model.json keys that must agree with the training config (the planner's contract, badgr_learning README)
CONTRACT = ("image_height", "image_width", "horizon", "dt", "action_low", "action_high")


def _agrees(got, want):
    """A model.json value equals the config's (numbers, or lists of numbers, within 1e-9)."""
    if isinstance(want, (list, tuple)):
        return isinstance(got, list) and len(got) == len(want) and \
            all(abs(float(a) - float(b)) < 1e-9 for a, b in zip(got, want))
    return got is not None and abs(float(got) - float(want)) < 1e-9


def check_model_file(model, tcfg, key):
    """model.pt, model_state.pt beside it (what `train --init` reads) and a model.json that agrees with the
    training config ``tcfg`` on the CONTRACT keys."""
    if not model.endswith(".pt"):
        fail(key, "expected a model.pt, got %s" % model, LoopError)
    d = os.path.dirname(model)
    if not os.path.isfile(os.path.join(d, "model_state.pt")):
        fail(key, "no model_state.pt beside %s (train --init needs the weights)" % model, LoopError)
    meta = read_json(os.path.join(d, "model.json"))
    if meta is None:
        fail(key, "no readable model.json beside %s" % model, LoopError)
    for k in CONTRACT:
        if not _agrees(meta.get(k), tcfg[k]):
            fail(key, "model.json %s is %r, the training config has %r (the model cannot be fine-tuned with "
                 "it)" % (k, meta.get(k), tcfg[k]), LoopError)


def check_dataset(data, tcfg, key):
    """An export output directory: manifest.json with steps, dataset files matching the config's dt and
    image size."""
    man = read_json(os.path.join(data, "manifest.json"))
    if man is None or man.get("format") != "badgr-dataset-manifest":
        fail(key, "%s has no dataset manifest.json (not an export output directory)" % data, LoopError)
    if not man.get("total_steps"):
        fail(key, "the dataset %s is empty (0 steps)" % data, LoopError)
    import h5py
    for entry in man.get("files", []):
        p = os.path.join(data, entry["file"])
        if not os.path.isfile(p):
            fail(key, "%s is listed in %s/manifest.json but missing" % (entry["file"], data), LoopError)
        if entry.get("steps"):
            with h5py.File(p, "r") as f:
                dt = float(f.attrs["dt"])
                shape = tuple(f["image"].shape[1:3])
            if abs(dt - tcfg["dt"]) > 1e-9 or shape != (tcfg["image_height"], tcfg["image_width"]):
                fail(key, "%s: dt %g s, images %s; the training config has dt %g s, %dx%d"
                     % (entry["file"], dt, shape, tcfg["dt"], tcfg["image_height"], tcfg["image_width"]),
                     LoopError)
