#!/usr/bin/env python3
"""Count test cases over every JUnit XML file of a test run and print "N passed, N failed".

rostest writes both a rostest-*.xml (one case per <test> plus the checker's cases) and the checker's
rosunit-*.xml; only the rosunit file is counted when both exist, so no case counts twice.
"""
import glob
import os
import sys
import xml.etree.ElementTree as ET


def cases(path):
    try:
        root = ET.parse(path).getroot()
    except (ET.ParseError, OSError) as e:
        yield ("%s (unreadable: %s)" % (path, e), "failed")
        return
    for tc in root.iter("testcase"):
        name = "%s.%s" % (tc.get("classname", ""), tc.get("name", ""))
        if tc.find("failure") is not None or tc.find("error") is not None:
            yield (name, "failed")
        elif tc.find("skipped") is not None:
            yield (name, "skipped")
        else:
            yield (name, "passed")


def main(dirs):
    files = []
    for d in dirs:
        files += glob.glob(os.path.join(d, "**", "*.xml"), recursive=True)
    # rostest-<name>.xml duplicates the rosunit results of the same test run; prefer rosunit files.
    by_dir = {}
    for f in files:
        by_dir.setdefault(os.path.dirname(f), []).append(os.path.basename(f))
    counted = []
    for d, names in by_dir.items():
        has_rosunit = any(n.startswith("rosunit-") for n in names)
        for n in names:
            # A passing rostest-*.xml only repeats its checker's rosunit file; a failing one (a crashed or
            # timed-out checker that wrote no cases) is counted.
            if has_rosunit and n.startswith("rostest-") and _rostest_ok(os.path.join(d, n)):
                continue
            counted.append(os.path.join(d, n))
    counts = {"passed": 0, "failed": 0, "skipped": 0}
    failed = []
    for f in sorted(counted):
        for name, st in cases(f):
            counts[st] += 1
            if st == "failed":
                failed.append("%s  [%s]" % (name, os.path.relpath(f)))
    for name in failed:
        print("FAILED: " + name)
    line = "%d passed, %d failed" % (counts["passed"], counts["failed"])
    if counts["skipped"]:
        line += ", %d skipped" % counts["skipped"]
    print(line)
    return 1 if counts["failed"] or not (counts["passed"] + counts["failed"]) else 0


def _rostest_ok(path):
    return all(st != "failed" for _, st in cases(path))


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:] or [".test_results"]))
