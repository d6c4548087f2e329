"""Which of a round's new dataset files the improve loop holds out: the new place is the holdout."""


def pick_holdout(new_files, fraction):
    """The new place's holdout: the last max(1, round(fraction * n)) of the round's non-empty files in name
    order, leaving at least one to train on when there are two or more."""
    names = sorted(new_files)
    if not names:
        return []
    k = max(1, int(round(fraction * len(names))))
    if len(names) >= 2:
        k = min(k, len(names) - 1)
    return names[-k:]
