#!/usr/bin/env python3
"""Run a lint command and record it as one JUnit test case, so every tier is counted alike."""
import argparse
import subprocess
import sys
import time
from xml.sax.saxutils import escape


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--name", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("cmd", nargs=argparse.REMAINDER)
    a = ap.parse_args()
    cmd = a.cmd[1:] if a.cmd and a.cmd[0] == "--" else a.cmd
    t0 = time.time()
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    dt = time.time() - t0
    out = p.stdout.strip()
    if out:
        print(out)
    failed = p.returncode != 0
    body = ""
    if failed:
        body = '<failure message="%s exited %d">%s</failure>' % (a.name, p.returncode, escape(out))
    with open(a.out, "w") as f:
        f.write('<?xml version="1.0" encoding="utf-8"?>\n'
                '<testsuite name="%s" tests="1" failures="%d" errors="0" time="%.2f">'
                '<testcase classname="lint" name="%s" time="%.2f">%s</testcase></testsuite>\n'
                % (a.name, int(failed), dt, a.name, dt, body))
    print("%s: %s" % (a.name, "FAILED" if failed else "ok"))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
