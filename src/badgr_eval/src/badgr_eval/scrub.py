"""Machine paths out of a results folder before it is committed: every string of its JSON files and the
text of its Markdown files has each given absolute prefix replaced by a placeholder (the run directory by
``RUN``, the checkout by ``REPO``, the home directory by ``~``, and any others the caller maps, e.g. a
candidate model's data directory by ``DATA``). Records keep their meaning: `compare` matches episodes by
world digest, pair, run and seed, never by path.

    python3 -m badgr_eval.scrub DIR --map /abs/prefix=NAME [--map ...]
"""
import argparse
import glob
import json
import os
import sys

from badgr_learning.fileio import write_json_atomic


def scrub_text(text, mapping):
    """``text`` with every prefix of ``mapping`` ({absolute prefix: placeholder}) replaced, longest first,
    so a run directory inside the checkout becomes RUN, not REPO/..."""
    for prefix in sorted(mapping, key=len, reverse=True):
        text = text.replace(prefix.rstrip("/"), mapping[prefix])
    return text


def scrub_obj(obj, mapping):
    if isinstance(obj, dict):
        return {k: scrub_obj(v, mapping) for k, v in obj.items()}
    if isinstance(obj, list):
        return [scrub_obj(v, mapping) for v in obj]
    if isinstance(obj, str):
        return scrub_text(obj, mapping)
    return obj


def scrub_dir(folder, mapping):
    """Rewrites folder's *.json (recursively; each string) and *.md files in place, atomically per file;
    returns the number of files changed."""
    for prefix in mapping:
        if not os.path.isabs(prefix) or prefix.rstrip("/") in ("", "/"):
            raise ValueError("scrub: a prefix must be an absolute path other than /, got %r" % prefix)
    changed = 0
    files = glob.glob(os.path.join(folder, "**", "*.json"), recursive=True) + \
        glob.glob(os.path.join(folder, "**", "*.md"), recursive=True)
    for path in sorted(files):
        with open(path) as f:
            text = f.read()
        if path.endswith(".json"):
            old = json.loads(text)
            new = scrub_obj(old, mapping)
            if new == old:
                continue
            write_json_atomic(path, new)   # the records' own format (indent 1, key order kept)
        else:
            new = scrub_text(text, mapping)
            if new == text:
                continue
            tmp = path + ".scrub"
            with open(tmp, "w") as f:
                f.write(new)
            os.replace(tmp, path)
        changed += 1
    return changed


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m badgr_eval.scrub", description=__doc__.split("\n\n")[0])
    ap.add_argument("folder")
    ap.add_argument("--map", action="append", default=[], metavar="PREFIX=NAME",
                    help="replace the absolute path PREFIX by NAME (repeatable)")
    args = ap.parse_args(argv)
    mapping = {}
    for m in args.map:
        prefix, sep, name = m.partition("=")
        if not sep:
            ap.error("--map wants PREFIX=NAME, got %r" % m)
        mapping[prefix] = name
    try:
        n = scrub_dir(args.folder, mapping)
    except ValueError as e:
        print(e, file=sys.stderr)
        return 2
    print("scrub: %d files of %s rewritten" % (n, args.folder))
    return 0


if __name__ == "__main__":
    sys.exit(main())
