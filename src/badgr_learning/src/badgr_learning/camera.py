"""The camera a dataset was recorded with and a model was trained on: ``{"model": "pinhole" | "fisheye",
"fov_deg": horizontal field of view across the image width [deg]}`` (fov_deg only where it is known).

Per dataset file, from its manifest entry: `camera` (export: the bag's first sensor_msgs/CameraInfo,
distortion_model `equidistant` = the simulator's fisheye, `plumb_bob` / `rational_polynomial` = pinhole),
else `run.camera` (generate; its field of view from the plan's `sim:` overrides over badgr_sim's
SimConfig defaults, read from the file's `generate` attribute), else pinhole (every dataset made before the
camera was recorded). Training refuses a dataset that mixes cameras and writes the camera into model.json;
badgr_planner refuses a camera whose CameraInfo disagrees with it, badgr_eval runs the sim with it.
"""
import math
import os

from badgr_learning.schema import generate_record

CAMERAS = ('pinhole', 'fisheye')
#: sensor_msgs/CameraInfo distortion_model -> camera model (the others say nothing about the lens)
DISTORTION_MODELS = {'plumb_bob': 'pinhole', 'rational_polynomial': 'pinhole', 'equidistant': 'fisheye'}
#: two known fields of view of one camera model closer than this are the same camera [deg]
FOV_TOLERANCE_DEG = 1.0


def camera(model, fov_deg=None):
    """A camera description; ValueError for an unknown model or a field of view outside (0, 360)."""
    if model not in CAMERAS:
        raise ValueError('camera model must be one of %s, got %r' % (', '.join(CAMERAS), model))
    out = {'model': model}
    if fov_deg is not None:
        fov = float(fov_deg)
        if not 0.0 < fov < 360.0:
            raise ValueError('camera fov_deg must be in (0, 360), got %r' % (fov_deg,))
        out['fov_deg'] = round(fov, 2)
    return out


def normalise(d, where='camera'):
    """A camera from a stored mapping (a manifest entry's or model.json's); ValueError naming where."""
    if not isinstance(d, dict) or 'model' not in d:
        raise ValueError('%s: expected {model: pinhole | fisheye, fov_deg}, got %r' % (where, d))
    try:
        return camera(d['model'], d.get('fov_deg'))
    except ValueError as e:
        raise ValueError('%s: %s' % (where, e))


PINHOLE = camera('pinhole')


def from_camera_info(distortion_model, width, fx):
    """The camera of a CameraInfo (its distortion_model, width [px] and K[0] = fx [px]); None when the
    distortion model says nothing about the lens (empty or unknown). fov_deg across the width: pinhole
    2 atan(w / 2 fx), equidistant (r = f theta) w / fx radians; None without a focal length."""
    model = DISTORTION_MODELS.get(distortion_model)
    if model is None:
        return None
    fov = None
    if fx > 0 and width > 0:
        fov = math.degrees(2.0 * math.atan(0.5 * width / fx) if model == 'pinhole' else width / fx)
    return camera(model, fov)


def from_generate_spec(spec):
    """The camera of a generated file (its `generate` attribute: {'run': {..., 'camera'}, 'sim': overrides}):
    the run's camera; its field of view from the sim overrides over badgr_sim's SimConfig defaults (None if
    badgr_sim cannot be imported)."""
    model = (spec.get('run') or {}).get('camera', 'pinhole')
    try:
        from badgr_sim.simulator import SimConfig
    except ImportError:
        return camera(model)
    sim = dict(vars(SimConfig()), **(spec.get('sim') or {}))
    if model == 'fisheye':
        return camera(model, sim['camera_fisheye_fov_deg'])
    half_h = math.radians(float(sim['camera_fovy_deg'])) / 2.0
    aspect = float(sim['camera_width']) / float(sim['camera_height'])
    return camera(model, math.degrees(2.0 * math.atan(math.tan(half_h) * aspect)))


def of_entry(entry, data_dir=None):
    """The camera of one manifest entry (see the module docstring); a generated entry's field of view is
    read from its file in data_dir (when given and the file has its `generate` attribute)."""
    if entry.get('camera') is not None:
        return normalise(entry['camera'], '%s: camera' % entry.get('file'))
    run = entry.get('run')
    if isinstance(run, dict) and run.get('camera') is not None:
        spec = {'run': run}
        path = os.path.join(data_dir, entry['file']) if data_dir else None
        if path and os.path.isfile(path):
            import h5py
            with h5py.File(path, 'r') as f:
                spec = generate_record(f) or spec
        try:
            return from_generate_spec(spec)
        except ValueError as e:
            raise ValueError('%s: run.camera: %s' % (entry.get('file'), e))
    return dict(PINHOLE)


def describe(cam):
    """'fisheye 170 deg', 'pinhole'."""
    return cam['model'] + (' %g deg' % cam['fov_deg'] if cam.get('fov_deg') is not None else '')


def same(a, b):
    """Whether two cameras are one: the same model, and fields of view within FOV_TOLERANCE_DEG where both
    are known."""
    if a['model'] != b['model']:
        return False
    fa, fb = a.get('fov_deg'), b.get('fov_deg')
    return fa is None or fb is None or abs(fa - fb) <= FOV_TOLERANCE_DEG


def dataset_camera(data_dir, files):
    """The one camera of the dataset files (paths) of data_dir, from its manifest.json (a file without an
    entry, or a folder without a manifest, counts as pinhole). ValueError, one line, naming each camera with
    its file count and an example file, when they are not one camera."""
    from badgr_learning.fileio import read_json
    manifest = read_json(os.path.join(data_dir, 'manifest.json'))
    entries = {e['file']: e for e in manifest.get('files', [])} if isinstance(manifest, dict) else {}
    groups = []   # [camera, [file names]]: one per distinct camera, in file order
    for path in files:
        name = os.path.basename(path)
        cam = of_entry(entries[name], data_dir) if name in entries else dict(PINHOLE)
        for g in groups:
            if same(g[0], cam):
                g[1].append(name)
                if g[0].get('fov_deg') is None and cam.get('fov_deg') is not None:
                    g[0] = cam
                break
        else:
            groups.append([cam, [name]])
    if not groups:
        return dict(PINHOLE)
    if len(groups) > 1:
        raise ValueError('dataset %s mixes cameras: %s; a model is trained on one camera (train on the files '
                         'of one camera, or merge datasets of the same camera)'
                         % (data_dir, ', '.join('%s (%d file%s, e.g. %s)' % (describe(c), len(n),
                                                                             '' if len(n) == 1 else 's', n[0])
                                                for c, n in groups)))
    return groups[0][0]
