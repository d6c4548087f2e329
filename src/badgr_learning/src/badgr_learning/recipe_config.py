"""The recipe file (`recipe RECIPE.yaml`): its schema, validated into a list of stages, and the paths in
it resolved (relative to the recipe file, or `$(find PKG)/...` as in roslaunch).

    name: default                       # what the recipe makes (recorded in DIR/recipe.json)
    stages:                             # run in this order; each `name` is unique ([a-z0-9_]+)
      - {name: data, kind: generate, plan: PLAN.yaml, jobs: 2}   # generate's dataset (world by world)
      - {name: data, kind: dataset, path: DATASET_DIR}           # or an existing dataset
      - {name: bags, kind: bags, path: BAG_DIR}                  # or recorded bags ...
      - {name: data, kind: export, bags: bags, settings: {bumpy_threshold_radps: 0.12}}  # ... exported
      - {name: all, kind: merge, data: [urban, offroad]}         # data stages joined into one dataset
      - name: base                      # train: from scratch, or fine-tune with `init`
        kind: train
        data: data                      # a generate / dataset / export stage
        config: [$(find badgr_learning)/config/default_model.yaml]   # train configs, later files win
        overrides: {steps: 20000}       # train keys on top of them
        seeds: [0]                      # several: side by side (train --seeds); default [0]
        init: base                      # optional: an earlier train stage (its first seed) or a model path
      - {name: model, kind: model, train: base}   # the TorchScript model of a train stage, checked
      - {name: ens, kind: ensemble, train: base, caution: 0.0}   # the seeds' models as one (a candidate)
"""
import os
import re

import yaml

KINDS = {
    'generate': {'required': ('plan',), 'optional': ('jobs',)},
    'dataset': {'required': ('path',), 'optional': ()},
    'bags': {'required': ('path',), 'optional': ()},
    'export': {'required': ('bags',), 'optional': ('settings', 'jobs')},
    'merge': {'required': ('data',), 'optional': ()},
    'train': {'required': ('data',), 'optional': ('config', 'overrides', 'seeds', 'init')},
    'model': {'required': ('train',), 'optional': ('seed',)},
    'ensemble': {'required': ('train',), 'optional': ('caution',)},
}
DATA_KINDS = ('generate', 'dataset', 'export', 'merge')
NAME = re.compile(r'^[a-z0-9_]+$')
FIND = re.compile(r'\$\(find ([A-Za-z0-9_]+)\)')


class RecipeError(ValueError):
    """A recipe that cannot be run: one line naming the file, the stage and the key."""


def substitute_find(text, on_missing=None):
    """``text`` with each `$(find PKG)` replaced by the package's folder (rospkg), as roslaunch does; a
    package that is not found calls ``on_missing(pkg)``, which raises (default: RecipeError)."""
    def find(m):
        import rospkg
        try:
            return rospkg.RosPack().get_path(m.group(1))
        except rospkg.ResourceNotFound:
            if on_missing is not None:
                on_missing(m.group(1))
            raise RecipeError('$(find %s): no such package on ROS_PACKAGE_PATH' % m.group(1))
    return FIND.sub(find, str(text))


def resolve(path, base_dir):
    """`$(find PKG)` replaced by the package's folder (rospkg), then relative to base_dir."""
    return os.path.normpath(os.path.join(base_dir, os.path.expanduser(substitute_find(path))))


def load(path):
    """The recipe at `path`: {'name', 'path', 'stages': [stage dicts with their paths resolved]}."""
    with open(path) as f:
        doc = yaml.safe_load(f)
    where = os.path.basename(path)
    if not isinstance(doc, dict) or set(doc) - {'name', 'stages'} or 'stages' not in doc:
        raise RecipeError('%s: a recipe is a mapping of name and stages' % where)
    if not isinstance(doc['stages'], list) or not doc['stages']:
        raise RecipeError('%s: stages: a list of one or more stages' % where)
    base = os.path.dirname(os.path.abspath(path))
    stages, seen = [], {}
    for i, st in enumerate(doc['stages']):
        stages.append(_stage(st, i, seen, base, where))
        seen[stages[-1]['name']] = stages[-1]
    return {'name': str(doc.get('name', os.path.splitext(where)[0])), 'path': os.path.abspath(path),
            'stages': stages}


def _stage(st, i, seen, base, where):
    """One stage validated: its keys for its kind, its references to earlier stages, its paths resolved."""
    if not isinstance(st, dict) or 'name' not in st or 'kind' not in st:
        raise RecipeError('%s: stages[%d]: a mapping with name and kind' % (where, i))
    name, kind = str(st['name']), st['kind']
    at = '%s: stage %s' % (where, name)
    if not NAME.match(name):
        raise RecipeError('%s: name: letters a-z, digits and _ only' % at)
    if name in seen:
        raise RecipeError('%s: name: a second stage of that name' % at)
    if kind not in KINDS:
        raise RecipeError('%s: kind %r: one of %s' % (at, kind, ', '.join(KINDS)))
    spec = KINDS[kind]
    keys = set(st) - {'name', 'kind'}
    missing = [k for k in spec['required'] if k not in keys]
    unknown = sorted(keys - set(spec['required']) - set(spec['optional']))
    if missing or unknown:
        raise RecipeError('%s: %s' % (at, '; '.join(['missing key %s' % k for k in missing]
                                                    + ['unknown key %s' % k for k in unknown])))
    out = dict(st, name=name)
    for k in ('plan', 'path'):
        if k in out:
            out[k] = resolve(out[k], base)
    if kind == 'export':
        _ref(out, 'bags', ('bags',), seen, at)
    if kind == 'merge':
        out['data'] = [str(d) for d in _list(out['data'], 'data', at)]
        if len(out['data']) < 2 or len(set(out['data'])) != len(out['data']):
            raise RecipeError('%s: data: two or more distinct data stages' % at)
        for d in out['data']:
            _ref(dict(data=d), 'data', DATA_KINDS, seen, at)
    if kind == 'train':
        _ref(out, 'data', DATA_KINDS, seen, at)
        out['config'] = [resolve(c, base) for c in _list(out.get('config', []), 'config', at)]
        out['seeds'] = [int(s) for s in _list(out.get('seeds', [0]), 'seeds', at)]
        if not out['seeds'] or len(set(out['seeds'])) != len(out['seeds']) or min(out['seeds']) < 0:
            raise RecipeError('%s: seeds: distinct non-negative integers' % at)
        if not isinstance(out.get('overrides', {}), dict):
            raise RecipeError('%s: overrides: a mapping of train keys' % at)
        if 'init' in out:
            init = str(out['init'])
            if init in seen:
                _ref(out, 'init', ('train',), seen, at)
            else:
                out['init'] = resolve(init, base)
                out['init_path'] = True
    if kind == 'model':
        _ref(out, 'train', ('train',), seen, at)
        if 'seed' in out and int(out['seed']) not in seen[out['train']]['seeds']:
            raise RecipeError('%s: seed %s: not one of stage %s\'s seeds' % (at, out['seed'], out['train']))
    if kind == 'ensemble':
        _ref(out, 'train', ('train',), seen, at)
        if len(seen[out['train']]['seeds']) < 2:
            raise RecipeError('%s: train %s: an ensemble needs a train stage of two or more seeds'
                              % (at, out['train']))
        c = out.get('caution', 0.0)
        if isinstance(c, bool) or not isinstance(c, (int, float)) or not c >= 0.0 or c == float('inf'):
            raise RecipeError('%s: caution: a number >= 0 (collision = clamp(mean + caution x std))' % at)
        out['caution'] = float(c)
    for k in ('jobs',):
        if k in out and (not isinstance(out[k], int) or out[k] < 1):
            raise RecipeError('%s: %s: an integer >= 1' % (at, k))
    return out


def _ref(st, key, kinds, seen, at):
    ref = str(st[key])
    if ref not in seen or seen[ref]['kind'] not in kinds:
        raise RecipeError('%s: %s %s: not an earlier stage of kind %s' % (at, key, ref, ' or '.join(kinds)))


def _list(v, key, at):
    if isinstance(v, (str, int)):
        return [v]
    if not isinstance(v, list):
        raise RecipeError('%s: %s: a list' % (at, key))
    return v
