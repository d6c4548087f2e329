"""Keep or reject a round's model: its success on the target experiment against the current model's."""


def success_of(ev, methods, metric):
    """(successes, episodes, errors) over the evaluated methods of an evaluate stage's outputs."""
    s = n = err = 0
    for m in methods:
        row = ev["methods"].get(m) or {}
        s += int(row.get(metric, 0))
        n += int(row.get("n", 0))
        err += int(row.get("error", 0))
    return s, n, err


def decide(current, candidate, methods, metric):
    """(kept, reason): keep the candidate if its success is not worse than the current model's on the same
    episodes and no more of its episodes ended in error."""
    cs, cn, ce = success_of(current["eval"], methods, metric)
    ns, nn, ne = success_of(candidate["eval"], methods, metric)
    what = "%s %d/%d (candidate) vs %d/%d (current: %s)" % (metric, ns, nn, cs, cn, current["label"])
    if nn == 0:
        return False, "rejected: the candidate's evaluation has no episodes"
    if ne > ce:
        return False, "rejected: %d episodes of the candidate ended in error (current: %d); %s" \
            % (ne, ce, what)
    rate_new, rate_cur = ns / nn, (cs / cn if cn else 0.0)
    if rate_new >= rate_cur - 1e-12:
        return True, "kept: not worse, %s" % what
    return False, "rejected: worse, %s" % what
