"""`rosrun badgr_learning recipe RECIPE.yaml --out DIR`: the stages that make a model, from nothing to its
TorchScript file, each a stage of badgr_learning.stage_engine (DIR/<stage>.stage.json records its inputs'
and outputs' sha256; a rerun skips a finished stage whose inputs are unchanged and whose outputs are
intact, resumes an interrupted one, and starts one over whose inputs changed), then DIR/recipe.json.

Stage kinds (the schema: badgr_learning.recipe_config): generate (`generate PLAN`, world by world),
dataset (an existing dataset), bags + export, merge (data stages joined into one dataset), train (one or
several seeds, from scratch or fine-tuning with init; resumed from each seed's checkpoint), model (the
chosen seed's weights exported again as the TorchScript model.pt + model.json, checked against eager, with
its metrics, in DIR/<stage>/), ensemble (every seed of a train stage as one model.pt, badgr_learning.ensemble:
a candidate beside the model, judged in closed loop like any other)."""
import argparse
import glob
import os
import shutil
import sys

from badgr_learning import recipe_config as RC
from badgr_learning.fileio import read_json, write_json_atomic
from badgr_learning.stage_engine import StageRunner, file_ref

MODEL_FILES = ('model.pt', 'model.json', 'model_state.pt', 'metrics.json', 'learning_curves.png')


class StageFailed(RuntimeError):
    """A stage's tool failed; the message names the stage and where to look."""


def dataset_refs(data_dir):
    """A dataset folder's outputs: its manifest and every .h5 file with their sha256."""
    manifest = os.path.join(data_dir, 'manifest.json')
    if not os.path.isfile(manifest):
        raise StageFailed('%s: no manifest.json (not a dataset folder)' % data_dir)
    files = sorted(glob.glob(os.path.join(data_dir, '*.h5')))
    if not files:
        raise StageFailed('%s: no dataset files (*.h5)' % data_dir)
    return {'dir': os.path.abspath(data_dir), 'manifest': file_ref(manifest),
            'files': [file_ref(p) for p in files]}


class Recipe:
    """A loaded recipe run into out_dir: each stage's inputs, then the stage through the stage engine."""

    def __init__(self, recipe, out_dir, jobs=None, log=None):
        self.recipe, self.out_dir, self.jobs = recipe, os.path.abspath(out_dir), jobs
        self.runner = StageRunner(self.out_dir, log, prog='recipe')
        self.outputs = {}

    def run(self):
        """Runs every stage in order; writes and returns recipe.json's content."""
        for st in self.recipe['stages']:
            kind = st['kind']
            inputs = dict(getattr(self, '_inputs_' + kind)(st), kind=kind)
            fn = getattr(self, '_run_' + kind)
            self.outputs[st['name']] = self.runner.run(st['name'], inputs, lambda ctx, st=st: fn(st, ctx),
                                                       wipe_on_change=self._wipe_on_change(st, inputs),
                                                       label='%s (%s)' % (st['name'], kind))
        return self._summary()

    def _wipe_on_change(self, st, inputs):
        """Whether a stage whose inputs changed starts from an empty folder: always, except a generate stage
        whose plan is the one recorded (only its detectors' thresholds changed). Its files are then the same
        runs, and generate itself regenerates the ones labelled with other thresholds and keeps the rest."""
        if st['kind'] != 'generate':
            return True
        recorded = (self.runner.manifest(st['name']) or {}).get('inputs') or {}
        return recorded.get('plan_content') != inputs['plan_content']

    # ---- data
    def _inputs_generate(self, st):
        """The plan (file and content) and the thresholds its detectors label with: a threshold changed in
        badgr_drivers' detectors.yaml restarts the stage (generate then regenerates the files it labels
        differently and skips the rest)."""
        import yaml
        from badgr_learning.generate.detectors import detector_thresholds
        from badgr_learning.generate.plan import load_plan
        with open(st['plan']) as f:
            content = yaml.safe_load(f)
        thresholds = {}
        for detector in sorted({r.detector for r in load_plan(st['plan']).runs}):
            thresholds.update(detector_thresholds(detector))
        return {'plan': file_ref(st['plan']), 'plan_content': content, 'detectors': thresholds}

    def _run_generate(self, st, ctx):
        from badgr_learning.generate.cli import main as generate_main
        jobs = st.get('jobs') or self.jobs or os.cpu_count() or 1
        args = [st['plan'], '--out', ctx.work_dir, '--jobs', str(jobs)]
        rc = generate_main(args + ['--no-progress'])
        if rc != 0:
            raise StageFailed('stage %s: generate %s exited %d' % (st['name'], ' '.join(args), rc))
        return dataset_refs(ctx.work_dir)

    def _inputs_dataset(self, st):
        return {'path': st['path'], 'manifest': file_ref(os.path.join(st['path'], 'manifest.json'))}

    def _run_dataset(self, st, ctx):
        return dataset_refs(st['path'])

    def _inputs_bags(self, st):
        from badgr_learning.export import find_bags
        return {'path': st['path'], 'bags': [file_ref(b) for b in find_bags([st['path']])]}

    def _run_bags(self, st, ctx):
        return {'bags': ctx.inputs['bags']}

    def _inputs_export(self, st):
        from badgr_learning.settings import ExportSettings
        settings = ExportSettings.from_dict(st.get('settings') or {},
                                            source='stage %s: settings' % st['name'])
        return {'bags': self.outputs[st['bags']]['bags'], 'settings': settings.to_dict()}

    def _run_export(self, st, ctx):
        from badgr_learning.export import export
        from badgr_learning.settings import ExportSettings
        res = export([b['path'] for b in ctx.inputs['bags']], ctx.work_dir,
                     ExportSettings.from_dict(ctx.inputs['settings']), jobs=st.get('jobs') or self.jobs,
                     progress=False)
        if res['failed']:
            raise StageFailed('stage %s: export failed: %s' % (st['name'], '; '.join(
                r['error'] for r in res['failed'])))
        return dataset_refs(ctx.work_dir)

    def _inputs_merge(self, st):
        return {'data': [self.outputs[d] for d in st['data']]}

    def _run_merge(self, st, ctx):
        from badgr_learning.dataset_merge import merge_datasets
        merge_datasets([d['dir'] for d in ctx.inputs['data']], ctx.work_dir)
        return dataset_refs(ctx.work_dir)

    # ---- training
    def _inputs_train(self, st):
        from badgr_learning.train import load_config
        cfg = load_config(st['config'], st.get('overrides'))
        inputs = {'data': self.outputs[st['data']], 'config': cfg, 'seeds': st['seeds'],
                  'config_files': [file_ref(c) for c in st['config']]}
        if 'init' in st:
            inputs['init'] = file_ref(self._init_path(st))
        return inputs

    def _init_path(self, st):
        """The weights a train stage starts from: a file, or an earlier train stage's first seed's."""
        if st.get('init_path'):
            return st['init']
        prev = self.outputs[st['init']]['seeds']
        return prev[min(prev, key=int)]['model_state']['path']

    def _run_train(self, st, ctx):
        from badgr_learning.seeds import train_seeds
        init = ctx.inputs['init']['path'] if 'init' in ctx.inputs else None
        summary = train_seeds(ctx.inputs['data']['dir'], ctx.work_dir, ctx.inputs['config'], st['seeds'],
                              init=init, jobs=self.jobs, log=ctx.log)
        if summary['failed']:
            raise StageFailed('stage %s: seeds %s failed (their train.log in %s)'
                              % (st['name'], summary['failed'], ctx.work_dir))
        seeds = {}
        for seed in st['seeds']:
            run = os.path.join(ctx.work_dir, 'seed_%d' % seed)
            seeds[str(seed)] = {'model': file_ref(os.path.join(run, 'model.pt')),
                                'model_json': file_ref(os.path.join(run, 'model.json')),
                                'model_state': file_ref(os.path.join(run, 'model_state.pt')),
                                'metrics': file_ref(os.path.join(run, 'metrics.json')),
                                'checkpoint': file_ref(os.path.join(run, 'checkpoints', 'last.pt'))}
        return {'seeds': seeds, 'summary': file_ref(os.path.join(ctx.work_dir, 'seeds.json'))}

    # ---- the shipped files
    def _inputs_model(self, st):
        seeds = self.outputs[st['train']]['seeds']
        seed = str(st.get('seed', min(seeds, key=int)))
        return {'train': st['train'], 'seed': int(seed), 'run': seeds[seed]}

    def _run_model(self, st, ctx):
        return export_model(ctx.inputs['run'], ctx.work_dir)

    def _inputs_ensemble(self, st):
        seeds = self.outputs[st['train']]['seeds']
        return {'train': st['train'], 'caution': st['caution'],
                'members': [{'model': seeds[k]['model'], 'model_json': seeds[k]['model_json']}
                            for k in sorted(seeds, key=int)]}

    def _run_ensemble(self, st, ctx):
        from badgr_learning.ensemble import MEMBER_METRICS, build_ensemble
        worst = build_ensemble([m['model']['path'] for m in ctx.inputs['members']], ctx.work_dir,
                               caution=ctx.inputs['caution'], force=True)
        out = {name.replace('.', '_'): file_ref(os.path.join(ctx.work_dir, name))
               for name in ('model.pt', 'model.json', MEMBER_METRICS)
               if os.path.exists(os.path.join(ctx.work_dir, name))}
        out['traced_vs_members_max_abs'] = worst
        return out

    def _summary(self):
        stages = []
        for st in self.recipe['stages']:
            m = self.runner.manifest(st['name']) or {}
            stages.append({'stage': st['name'], 'kind': st['kind'], 'wall_s': m.get('wall_s'),
                           'inputs_sha256': m.get('inputs_sha256'),
                           'this_run': 'ran' if st['name'] in self.runner.ran else 'skipped'})
        models = [self.outputs[st['name']] for st in self.recipe['stages'] if st['kind'] == 'model']
        ensembles = {st['name']: self.outputs[st['name']] for st in self.recipe['stages']
                     if st['kind'] == 'ensemble'}
        summary = {'recipe': self.recipe['name'], 'recipe_file': file_ref(self.recipe['path']),
                   'stages': stages, 'model': models[-1] if models else None, 'ensembles': ensembles}
        write_json_atomic(os.path.join(self.out_dir, 'recipe.json'), summary, sort_keys=True)
        return summary


def export_model(run, out_dir):
    """The TorchScript model of a trained seed (run: its file refs) in out_dir: model.pt traced again from
    model_state.pt and model.json's config (export_torchscript checks it against eager), with the run's
    weights, metrics and curves beside it. Returns each file's ref."""
    import torch

    from badgr_learning.model import BadgrModel, export_torchscript
    meta = read_json(run['model_json']['path'])
    model = BadgrModel.from_config(meta['config'])
    model.load_state_dict(torch.load(run['model_state']['path'], map_location='cpu', weights_only=True))
    worst = export_torchscript(model, out_dir, config=meta['config'],
                               manifest_sha256=meta.get('dataset_manifest_sha256'), dt=meta['dt'],
                               camera=meta.get('camera'))
    src = os.path.dirname(run['model_state']['path'])
    for name in MODEL_FILES[2:]:
        if os.path.exists(os.path.join(src, name)):
            shutil.copyfile(os.path.join(src, name), os.path.join(out_dir, name))
    out = {name.replace('.', '_'): file_ref(os.path.join(out_dir, name)) for name in MODEL_FILES
           if os.path.exists(os.path.join(out_dir, name))}
    out['traced_vs_eager_max_abs'] = worst
    return out


def stage_states(recipe, out_dir):
    """(stage, kind, recorded status) per stage, from the manifests only (no hashing, so a stage whose
    inputs changed still shows its recorded status): for --check."""
    runner = StageRunner(out_dir, log=lambda msg: None)
    states = []
    for st in recipe['stages']:
        m = runner.manifest(st['name']) or {}
        status = m.get('status', 'not started')
        recorded_kind = (m.get('inputs') or {}).get('kind', st['kind'])
        if recorded_kind != st['kind']:
            status = 'holds the %s stage of another recipe' % recorded_kind
        states.append((st['name'], st['kind'], status))
    return states


def main(argv=None):
    ap = argparse.ArgumentParser(prog='recipe', description='Make a model by its recipe: data, export, '
                                 'train, fine-tune, the TorchScript model; resumable stage by stage.')
    ap.add_argument('recipe', metavar='RECIPE.yaml', help='the recipe (schema: badgr_learning README)')
    ap.add_argument('--out', required=True, metavar='DIR', help='output folder (a rerun resumes)')
    ap.add_argument('--jobs', type=int, default=0, help='processes per stage (generate worlds, export bags, '
                    'training seeds); default: a stage\'s own jobs, else one per core')
    ap.add_argument('--check', action='store_true', help='validate the recipe, list its stages and their '
                    'recorded state, exit')
    args = ap.parse_args(argv)
    try:
        recipe = RC.load(args.recipe)
    except (OSError, ValueError) as e:
        print('recipe: error: %s' % e, file=sys.stderr)
        return 2
    if args.check:
        for name, kind, status in stage_states(recipe, args.out):
            print('%-16s %-9s %s' % (name, kind, status))
        return 0
    try:
        summary = Recipe(recipe, args.out, jobs=args.jobs or None).run()
    except (ValueError, FileNotFoundError) as e:
        print('recipe: error: %s' % e, file=sys.stderr)
        return 2
    except StageFailed as e:
        print('recipe: FAILED: %s' % e, file=sys.stderr)
        return 1
    model = summary['model']
    print('recipe %s: %d stages (%d ran, %d skipped); model: %s' % (
        recipe['name'], len(summary['stages']), sum(s['this_run'] == 'ran' for s in summary['stages']),
        sum(s['this_run'] == 'skipped' for s in summary['stages']),
        model['model_pt']['path'] if model else 'none (no model stage)'))
    return 0


if __name__ == '__main__':
    sys.exit(main())
