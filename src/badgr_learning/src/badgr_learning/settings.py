"""Export settings: everything the labels depend on, their validation, and loading them from the robot
profile and a settings YAML (`ExportSettings`, `load_settings`)."""

import dataclasses
import hashlib
import json


@dataclasses.dataclass
class ExportSettings:
    """Everything the labels depend on (stored in every file's attrs and hashed for the skip check)."""
    rate_hz: float = 4.0                       # label rate; dt = 1 / rate_hz [Hz]
    image_height: int = 96                     # stored image height [px]; the model's by default (train)
    image_width: int = 128                     # stored image width [px]; the model's by default (train)
    time_source: str = 'bag'                   # 'bag' (record time) or 'header' (header stamps) [-]
    image_gap_s: float = 0.5                   # newest image older than this: step dropped [s]
    odometry_gap_s: float = 0.5                # newest odometry older than this: step dropped [s]
    cmd_gap_s: float = 1.0                     # newest cmd_vel older than this: step dropped [s]
    gps_max_age_s: float = 2.0                 # older GPS fix / heading: stored as NaN [s]
    min_linear_mps: float = 0.01               # cmd_vel linear below: not driving (reverse, stop, turn) [m/s]
    bumpy_threshold_radps: float = -1.0        # < 0: the detector's bumpy flag; else figure > this [rad/s]
    # IMU "stuck" events (Collision.kind STUCK) labelled this much earlier, where the stall began: the
    # detector declares a stall only after stall_time_s (0.7 s) below the commanded speed, so 0.7 puts the
    # label where the robot stopped. 0: at the event [s]
    stuck_onset_s: float = 0.0
    topics: dict = dataclasses.field(default_factory=lambda: {
        'image': 'camera/image_raw', 'cmd_vel': 'cmd_vel', 'odometry': 'odometry/filtered',
        'gps': 'navsat/fix', 'heading': 'compass/heading', 'collision': 'events/collision',
        'bumpiness': 'events/bumpiness', 'status': 'collector/status'})
    required: list = dataclasses.field(default_factory=lambda: [
        'image', 'cmd_vel', 'odometry', 'collision', 'bumpiness'])
    compression: str = 'lzf'                   # HDF5 filter for images: lzf, gzip or none [-]
    # time_source header: streams without a header (Twist cmd_vel) are on record time; 'shift' moves them
    # by the measured header - record offset of the other streams, 'refuse' fails the bag if it is > 0.05 s
    headerless: str = 'shift'

    def validate(self):
        if not (self.rate_hz > 0):
            raise ValueError('rate_hz must be > 0, got %r' % self.rate_hz)
        if self.image_height <= 0 or self.image_width <= 0:
            raise ValueError('image size must be positive, got %dx%d' % (self.image_width, self.image_height))
        if self.time_source not in ('bag', 'header'):
            raise ValueError("time_source must be 'bag' or 'header', got %r" % self.time_source)
        for k in ('image_gap_s', 'odometry_gap_s', 'cmd_gap_s', 'gps_max_age_s'):
            if not getattr(self, k) > 0:
                raise ValueError('%s must be > 0, got %r' % (k, getattr(self, k)))
        if not 0.0 <= self.stuck_onset_s <= 10.0:
            raise ValueError('stuck_onset_s must be in [0, 10] s, got %r' % self.stuck_onset_s)
        unknown = set(self.required) - set(self.topics)
        if unknown:
            raise ValueError('required streams without a topic: %s' % sorted(unknown))
        for s in ('image', 'cmd_vel', 'odometry'):
            if s not in self.required:
                raise ValueError('stream %r cannot be optional' % s)
        if self.compression not in ('lzf', 'gzip', 'none'):
            raise ValueError('compression must be lzf, gzip or none, got %r' % self.compression)
        if self.headerless not in ('shift', 'refuse'):
            raise ValueError("headerless must be 'shift' or 'refuse', got %r" % self.headerless)
        return self

    def to_dict(self):
        return dataclasses.asdict(self)

    def digest(self):
        d = self.to_dict()
        # Settings added later are left out at their defaults, so datasets exported before they existed
        # still match (and are skipped) when nothing changed.
        for k, v in LATER_DEFAULTS.items():
            if d.get(k) == v:
                d.pop(k)
        return hashlib.sha256(json.dumps(d, sort_keys=True).encode()).hexdigest()

    @classmethod
    def from_dict(cls, d, source='settings'):
        """Settings from a (partial) mapping over the defaults; `topics:` is merged over the default topics.
        Any problem is one ValueError line naming the key."""
        from badgr_learning.bagio import STREAM_TYPES  # here: training reads the defaults without cv2
        if not isinstance(d, dict):
            raise ValueError('%s: expected a mapping of settings, got %s' % (source, type(d).__name__))
        fields = {f.name: f for f in dataclasses.fields(cls)}
        bad = sorted(set(d) - set(fields))
        if bad:
            raise ValueError('%s: unknown key%s %s (known: %s)' % (
                source, 's' if len(bad) > 1 else '', ', '.join(bad), ', '.join(sorted(fields))))
        merged = cls().to_dict()
        for k, v in d.items():
            default = merged[k]
            if k == 'topics':
                if not isinstance(v, dict):
                    raise ValueError('%s: topics must be a mapping stream: topic, got %r' % (source, v))
                for stream, topic in v.items():
                    if stream not in STREAM_TYPES:
                        raise ValueError('%s: topics: unknown stream %r (known: %s)'
                                         % (source, stream, ', '.join(sorted(STREAM_TYPES))))
                    if not isinstance(topic, str) or not topic.strip('/'):
                        raise ValueError('%s: topics/%s must be a topic name, got %r'
                                         % (source, stream, topic))
                merged['topics'] = dict(default, **v)
            elif k == 'required':
                if not isinstance(v, list) or not all(isinstance(x, str) for x in v):
                    raise ValueError('%s: required must be a list of stream names, got %r' % (source, v))
                merged[k] = v
            elif isinstance(default, bool) or isinstance(default, str):
                if type(v) is not type(default):
                    raise ValueError('%s: %s must be a %s, got %r' % (source, k, type(default).__name__, v))
                merged[k] = v
            elif isinstance(default, int) and not isinstance(default, bool):
                if isinstance(v, bool) or not isinstance(v, int):
                    raise ValueError('%s: %s must be an integer, got %r' % (source, k, v))
                merged[k] = v
            else:  # float
                if isinstance(v, bool) or not isinstance(v, (int, float)):
                    raise ValueError('%s: %s must be a number, got %r' % (source, k, v))
                merged[k] = float(v)
        try:
            return cls(**merged).validate()
        except ValueError as e:
            raise ValueError('%s: %s' % (source, e))


# Settings added after datasets were first exported, with their defaults (see ExportSettings.digest).
LATER_DEFAULTS = {'headerless': 'shift', 'stuck_onset_s': 0.0}


def load_settings(path, robot=None):
    """ExportSettings from the defaults, the robot profile's topics, then a settings YAML (partial; its
    topics: merged over). Raises ValueError with one line naming the file and key."""
    import yaml
    from badgr_learning.profile import export_topics, load_profile
    base = {}
    profile = None
    if robot:
        profile = load_profile(robot)
        base['topics'] = export_topics(profile)
    d = {}
    if path:
        try:
            with open(path) as f:
                d = yaml.safe_load(f) or {}
        except OSError as e:
            raise ValueError('settings %s: %s' % (path, e.strerror))
        except yaml.YAMLError as e:
            raise ValueError('settings %s: not valid YAML: %s' % (path, ' '.join(str(e).split())))
        if not isinstance(d, dict):
            raise ValueError('settings %s: expected a mapping of settings, got %s' % (path, type(d).__name__))
    merged = dict(base)
    for k, v in d.items():
        if k == 'topics' and isinstance(v, dict) and 'topics' in merged:
            merged['topics'] = dict(merged['topics'], **v)
        else:
            merged[k] = v
    return ExportSettings.from_dict(merged, source='settings %s' % path if path else 'settings'), profile
