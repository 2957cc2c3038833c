#!/usr/bin/env python3
"""Reads a grader's results.json and JUnit XML as Gradescope and CI tools do.

    check_report_files.py results.json junit.xml

Fails unless both parse (Python's json and xml.etree), are valid UTF-8,
the per-test scores add up to the top-level score exactly, and every test has
the fields Gradescope's format documents."""
import json
import sys
import xml.etree.ElementTree as ElementTree


def main(results_path, junit_path):
    raw = open(results_path, "rb").read()
    raw.decode("utf-8")  # strict: raises on invalid UTF-8
    results = json.loads(raw)
    for key in ("score", "tests", "output", "visibility"):
        assert key in results, f"results.json has no '{key}'"
    total = 0.0
    for test in results["tests"]:
        for key in ("name", "score", "max_score", "status", "output", "visibility"):
            assert key in test, f"a test has no '{key}': {test.get('name')}"
        assert test["status"] in ("passed", "failed"), test["status"]
        assert test["visibility"] in ("visible", "hidden", "after_due_date", "after_published"), test["visibility"]
        assert 0 <= test["score"] <= test["max_score"], test
        assert len(test["output"].encode("utf-8")) < 20000, "a test's output is not capped"
        total += test["score"]
    assert total == results["score"], f"the tests add up to {total}, the score is {results['score']}"
    raw = open(junit_path, "rb").read()
    raw.decode("utf-8")
    root = ElementTree.fromstring(raw)
    assert root.tag == "testsuites", root.tag
    print(f"ok: {len(results['tests'])} tests, score {results['score']}; JUnit: {len(root.findall('.//testcase'))} cases")


if __name__ == "__main__":
    main(*sys.argv[1:3])
