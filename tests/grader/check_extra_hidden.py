#!/usr/bin/env python3
"""results.json holds the package's extra check ex02.extra.large_and_far, passed and hidden.

    check_extra_hidden.py results.json
"""
import json
import sys

tests = [t for t in json.load(open(sys.argv[1], encoding="utf-8"))["tests"]
         if t["extra_data"]["check"] == "ex02.extra.large_and_far"]
assert tests, "no extra check in results.json"
assert tests[0]["visibility"] == "hidden", tests[0]["visibility"]
assert tests[0]["status"] == "passed", tests[0]
print("ok: the extra check ran, passed and is hidden")
