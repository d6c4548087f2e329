"""A world run's streams -> export's labels -> one dataset file in export's schema, and its manifest entry.

The labels are badgr_learning.labels' `label_streams` on the streams the run recorded (the same function
export applies to a bag's); the file is written by export's `write_file`, with the run in place of a bag:
`source_bag` is the run's name, `source_sha256` the sha256 of its spec (plan entry and overrides),
`generate` the spec itself (JSON), `detectors` the thresholds its detectors ran with (JSON,
{section of badgr_drivers' config/detectors.yaml: values}; also in the manifest entry).
"""
import json
import os

import numpy as np

from badgr_learning import schema
from badgr_learning.export import write_file
from badgr_learning.fileio import sha256_file
from badgr_learning.labels import label_streams


class MissingFrame(RuntimeError):
    """A kept label step whose frame was not rendered (a bug of the run's rendering rule)."""


def label_run(streams, frames, settings):
    """(images uint8 [N, h, w, 3], per-step arrays, stats) of the kept steps."""
    arrays, stats = label_streams(streams, settings)
    stats['header_offset_s'] = 0.0    # one clock: every stamp is sim time
    h, w = settings.image_height, settings.image_width
    if arrays is None:
        arrays = dict(schema.empty_arrays(), image_index=np.zeros(0, np.int64))
    index = arrays.pop('image_index')
    images = np.empty((len(index), h, w, 3), np.uint8)
    for j, i in enumerate(index):
        if frames[i] is None:
            raise MissingFrame('label step at %.3f s kept, but its frame (%.3f s) was not rendered'
                               % (arrays['stamp'][j], streams.image_t[i]))
        images[j] = frames[i]
    return images, arrays, stats


def write_run(out_path, run, plan, streams, frames, settings, detectors=None):
    """Label and write one run's file; returns its manifest entry (export's keys, plus sha256, run and the
    detectors' thresholds where given)."""
    images, arrays, stats = label_run(streams, frames, settings)
    spec = run.spec(plan)
    attrs = {'source_bag': run.name, 'source_sha256': run.digest(plan),
             'source_duration_s': float(streams.duration_s), 'source_messages': int(streams.message_count),
             'source_topics': json.dumps(streams.topics, sort_keys=True), 'image_encoding_in': 'rgb8',
             'generate': json.dumps(spec, sort_keys=True)}
    if detectors is not None:
        attrs['detectors'] = json.dumps(detectors, sort_keys=True)
    write_file(out_path, images, arrays, settings, stats, attrs)
    entry = {'file': os.path.basename(out_path), 'source_bag': run.name, 'source_sha256': run.digest(plan),
             'settings_sha256': settings.digest(), 'stats': stats, 'steps': int(len(arrays['stamp'])),
             'sha256': sha256_file(out_path), 'run': spec['run']}
    if detectors is not None:
        entry['detectors'] = detectors
    return entry
