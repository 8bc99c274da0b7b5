#!/usr/bin/env python3
"""Count the junit results that catkin's run_tests wrote and print one line
'N passed, N failed' (failed counts failures and errors; skipped follows when any).
Exit status 1 when anything failed or no test ran at all."""

import sys
import xml.etree.ElementTree as ET
from pathlib import Path


def count(results: Path):
    passed = failed = skipped = 0
    per_suite = {}
    for xml in sorted(results.rglob("*.xml")):
        try:
            root = ET.parse(xml).getroot()
        except ET.ParseError:
            failed += 1
            per_suite[xml.name] = "unreadable"
            continue
        suites = [root] if root.tag == "testsuite" else root.findall("testsuite")
        for s in suites:
            n = int(s.get("tests", 0))
            f = int(s.get("failures", 0)) + int(s.get("errors", 0))
            k = int(s.get("skipped", s.get("disabled", 0)) or 0)
            passed += n - f - k
            failed += f
            skipped += k
        per_suite[xml.name] = "ok"
    return passed, failed, skipped, per_suite


def main() -> int:
    results = Path(sys.argv[1] if len(sys.argv) > 1 else ".ws/build/test_results")
    passed, failed, skipped, suites = count(results)
    kinds = {k: sum(1 for s in suites if s.startswith(k)) for k in ("gtest", "pytest", "rostest")}
    print("suites: " + ", ".join(f"{v} {k}" for k, v in kinds.items()))
    line = f"{passed} passed, {failed} failed"
    if skipped:
        line += f", {skipped} skipped"
    print(line)
    return 0 if failed == 0 and passed > 0 else 1


if __name__ == "__main__":
    sys.exit(main())
