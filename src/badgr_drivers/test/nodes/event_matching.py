"""Event matching for the bag tests: episodes, tolerance windows, precision and recall (no rospy).

Definitions (doc/measurements.md, "Detectors on replayed bags vs ground truth"):
- An episode is a maximal run of true samples; runs closer than merge_gap_s are merged.
- A detector episode [a, b] matches a ground-truth episode [c, d] if they overlap once the ground-truth
  episode is widened to [c - before_s, d + after_s].
- precision = matched detector episodes / detector episodes; recall = matched ground-truth episodes /
  ground-truth episodes (1.0 when there is nothing to find / nothing reported).
"""


def episodes(samples, merge_gap_s=0.0, min_len_s=0.0):
    """samples: time-sorted (t, flag). Returns [(start, end)] of runs of True, merged and length-filtered."""
    runs = []
    start = last = None
    for t, flag in samples:
        if flag:
            if start is None:
                start = t
            last = t
        elif start is not None:
            runs.append([start, last])
            start = None
    if start is not None:
        runs.append([start, last])
    merged = []
    for r in runs:
        if merged and r[0] - merged[-1][1] <= merge_gap_s:
            merged[-1][1] = r[1]
        else:
            merged.append(r)
    return [(a, b) for a, b in merged if b - a >= min_len_s]


def match(detected, truth, before_s, after_s):
    """Returns (precision, recall, matched_detected, matched_truth)."""
    def overlaps(d, g):
        return d[0] <= g[1] + after_s and d[1] >= g[0] - before_s
    md = sum(1 for d in detected if any(overlaps(d, g) for g in truth))
    mt = sum(1 for g in truth if any(overlaps(d, g) for d in detected))
    precision = md / len(detected) if detected else 1.0
    recall = mt / len(truth) if truth else 1.0
    return precision, recall, md, mt


def value_at(series, t):
    """series: time-sorted (t, value); the newest value at or before t (None before the first)."""
    lo, hi = 0, len(series)
    while lo < hi:
        mid = (lo + hi) // 2
        if series[mid][0] <= t:
            lo = mid + 1
        else:
            hi = mid
    return series[lo - 1][1] if lo > 0 else None
