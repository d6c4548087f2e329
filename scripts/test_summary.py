#!/usr/bin/env python3
"""Count test cases over every JUnit XML file of a test run and print "N passed, N failed".

Each failed case is printed with the last lines of its failure message, so that the tail of a CI log
(often all of it that is kept) says why a test failed, not only which.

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
        yield ("%s (unreadable: %s)" % (path, e), "failed", "")
        return
    for tc in root.iter("testcase"):
        name = "%s.%s" % (tc.get("classname", ""), tc.get("name", ""))
        bad = tc.find("failure") if tc.find("failure") is not None else tc.find("error")
        if bad is not None:
            yield (name, "failed", failure_text(bad))
        elif tc.find("skipped") is not None:
            yield (name, "skipped", "")
        else:
            yield (name, "passed", "")


def failure_text(element, max_lines=6, max_chars=800):
    """The message of a <failure>/<error> element: its message attribute and the last lines of its text
    (where a traceback ends in the assertion), at most max_lines lines and max_chars characters."""
    seen, lines = set(), []
    for ln in ((element.get("message") or "") + "\n" + (element.text or "")).splitlines():
        ln = ln.rstrip()
        if ln and ln not in seen:
            seen.add(ln)
            lines.append(ln)
    text = "\n".join(lines[-max_lines:])
    return text if len(text) <= max_chars else text[:max_chars] + " ..."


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
        for name, st, text in cases(f):
            counts[st] += 1
            if st == "failed":
                failed.append(("%s  [%s]" % (name, os.path.relpath(f)), text))
    for name, text in failed:
        print("FAILED: " + name)
        for ln in text.splitlines():
            print("    " + ln)
    line = "%d passed, %d failed" % (counts["passed"], counts["failed"])
    if counts["skipped"]:
        line += ", %d skipped" % counts["skipped"]
    print(line)
    return 1 if counts["failed"] or not (counts["passed"] + counts["failed"]) else 0


def _rostest_ok(path):
    return all(st != "failed" for _, st, _ in cases(path))


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:] or [".test_results"]))
