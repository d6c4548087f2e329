"""`export --check`: what export would find in each bag, without writing (`check_bag`, `format_check`).

Reads the bag through bagio's BagReader and judges its stamps by the labels' clock rules, so a bag the
check passes is one export reads the same way."""

import os

import numpy as np

from badgr_learning import bagio
from badgr_learning.labels import clock_rules


def check_bag(bag_path, settings, profile=None):
    """What export would find in one bag, without writing: {'bag', 'duration_s', 'streams', 'problems',
    'notes'}.

    streams: {stream: {'topic', 'type', 'count', 'rate_hz', 'start', 'end', 'header_offset_s'}} (offset
    None for header-less messages). problems: every reason the bag would fail or label badly, all at once.
    """
    out = {'bag': bag_path, 'duration_s': 0.0, 'streams': {}, 'problems': [], 'notes': []}
    try:
        bag = bagio.BagReader(bag_path)
    except bagio.BagError as e:
        out['problems'].append(str(e))
        return out
    with bag:
        topic_info = bag.topic_info
        out['duration_s'] = bag.t_end - bag.t_start
        resolved, problems = bagio.resolve_topics_all(topic_info, settings.topics, settings.required,
                                                      bag.counts)
        out['problems'] += problems
        for stream in settings.topics:
            if stream not in resolved and stream not in settings.required:
                out['notes'].append('optional %s (%s) not in the bag' % (stream, settings.topics[stream]))
        by_topic = {t: k for k, t in resolved.items()}
        rec = {k: [] for k in resolved}
        hdr = {k: [] for k in resolved}
        first_image = None
        try:
            for topic, data, pytype, tb in bag.messages(list(by_topic)):
                k = by_topic[topic]
                rec[k].append(tb)
                if getattr(pytype, '_has_header', False) and len(data) >= 12:
                    hdr[k].append(bagio.header_stamp(data))
                if k == 'image' and first_image is None:
                    first_image = (pytype, data)
        except Exception as e:
            out['problems'].append('corrupt or truncated bag: %s: %s' % (type(e).__name__, e))
    offsets, headerless = {}, set()
    for k, t in resolved.items():
        r = np.sort(np.asarray(rec[k]))
        info = {'topic': t, 'type': topic_info[t], 'count': len(r), 'rate_hz': None, 'start': None,
                'end': None, 'header_offset_s': None}
        if len(r):
            info['start'], info['end'] = float(r[0] - bag.t_start), float(r[-1] - bag.t_start)
            if len(r) > 1 and r[-1] > r[0]:
                info['rate_hz'] = (len(r) - 1) / float(r[-1] - r[0])
        if len(hdr[k]) == len(rec[k]) and len(hdr[k]):
            info['header_offset_s'] = float(np.median(np.asarray(hdr[k]) - np.asarray(rec[k])))
            offsets[k] = info['header_offset_s']
        elif len(rec[k]):
            headerless.add(k)
        nominal = (profile or {}).get('rates_hz', {}).get(k)
        if nominal and info['rate_hz'] is not None and info['rate_hz'] < 0.5 * nominal:
            out['problems'].append('%s (%s) runs at %.1f Hz, below half the profile\'s %.1f Hz'
                                   % (k, t, info['rate_hz'], nominal))
        out['streams'][k] = info
    if first_image is not None:
        why = bagio.image_encoding_problem(*first_image)
        if why:
            out['problems'].append('%s: %s' % (resolved['image'], why))
    img_rec, img_hdr = rec.get('image', []), hdr.get('image', [])
    if len(img_hdr) != len(img_rec):   # a message too short for a header: no stamps to judge
        img_rec = img_hdr = []
    offset, problems, shifted = clock_rules(offsets, headerless, img_rec, img_hdr, settings)
    out['problems'] += problems
    out['notes'] += ['%s has no header stamps: shifted by the measured offset %+.2f s' % (k, offset)
                     for k in shifted]
    return out


def format_check(res):
    """Human-readable report of check_bag()."""
    name = os.path.basename(res['bag'])
    lines = ['%s: %.1f s of record time' % (name, res['duration_s'])]
    for k, i in sorted(res['streams'].items()):
        rate = '%7.1f Hz' % i['rate_hz'] if i['rate_hz'] is not None else '      - Hz'
        span = ('%8.2f .. %8.2f s' % (i['start'], i['end'])) if i['start'] is not None else '   no messages'
        off = 'no header'
        if i['header_offset_s'] is not None:
            off = 'header-record %+.3f s' % i['header_offset_s']
        lines.append('  %-9s %-32s %-28s %7d msgs %s  %s  %s'
                     % (k, i['topic'], i['type'], i['count'], rate, span, off))
    for n in res['notes']:
        lines.append('  note: %s' % n)
    if res['problems']:
        lines.append('  %d problem%s:' % (len(res['problems']), 's' if len(res['problems']) > 1 else ''))
        lines += ['    - %s' % p for p in res['problems']]
    else:
        lines.append('  ok')
    return '\n'.join(lines)
