#!/usr/bin/env python3
"""Checks the GitHub Classroom workflow (tools/make-classroom-workflow) and runs it locally.

    check_classroom.py WORKFLOW.yml --judge GRADER --correct WORKER --wrong WORKER:N [--points FILE]

- It is a valid GitHub Actions workflow: YAML with `on`, `permissions`, one
  job whose steps check the code out, grade each exercise with the command
  grader (test-name, command, timeout, max-score) and report with the
  grading reporter, whose runners and RESULTS variables name every step.
- The max-scores are the points of the exercises that count in the points file.
- Each step's command, run here (with --worker for the worker to grade),
  exits 0 for a correct submission; for a submission wrong in exercise N
  exactly the step of N fails.
"""
import argparse
import json
import shlex
import subprocess
import sys
from pathlib import Path

import yaml

GRADER_ACTION = "classroom-resources/autograding-command-grader@v1"
REPORTER_ACTION = "classroom-resources/autograding-grading-reporter@v1"


def grader_steps(workflow):
    # YAML 1.1 reads the key `on` as True; GitHub reads it as "on".
    assert "on" in workflow or True in workflow, "the workflow has no trigger (on:)"
    assert workflow.get("permissions", {}).get("checks") == "write", "the reporter needs checks: write"
    jobs = workflow["jobs"]
    assert len(jobs) == 1, "one job"
    steps = next(iter(jobs.values()))["steps"]
    assert steps[0]["uses"].startswith("actions/checkout@"), "the first step checks the code out"
    graders = [s for s in steps if s.get("uses") == GRADER_ACTION]
    reporter = [s for s in steps if s.get("uses") == REPORTER_ACTION]
    assert graders and len(reporter) == 1 and steps[-1] is reporter[0], "grader steps, then the reporter"
    for s in graders:
        for key in ("test-name", "command", "timeout", "max-score"):
            assert key in s["with"], f"step {s.get('id')} has no {key}"
    runners = reporter[0]["with"]["runners"].split(",")
    assert runners == [s["id"] for s in graders], f"the reporter's runners {runners}"
    for s in graders:
        variable = s["id"].upper() + "_RESULTS"
        assert reporter[0]["env"][variable] == "${{steps.%s.outputs.result}}" % s["id"], variable
    return graders


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("workflow", type=Path)
    parser.add_argument("--judge", required=True)
    parser.add_argument("--correct", required=True)
    parser.add_argument("--wrong", required=True, help="WORKER:N, a worker wrong in exercise N")
    parser.add_argument("--points", type=Path, required=True)
    parser.add_argument("--repo", type=Path, required=True, help="where the commands run (their relative paths)")
    args = parser.parse_args()
    graders = grader_steps(yaml.safe_load(args.workflow.read_text(encoding="utf-8")))
    points = json.loads(args.points.read_text(encoding="utf-8"))["exercises"]
    counted = {n: e.get("points", 10) for n, e in points.items() if e.get("counts", True)}
    numbers = [int(shlex.split(s["with"]["command"])[1]) for s in graders]
    assert sorted(map(str, numbers), key=int) == sorted(counted, key=int), f"steps for {numbers}, counted {list(counted)}"
    for s, n in zip(graders, numbers):
        assert float(s["with"]["max-score"]) == float(counted[str(n)]), f"exercise {n}: max-score {s['with']['max-score']}"

    wrong_worker, wrong_exercise = args.wrong.rsplit(":", 1)
    for worker, failing in ((args.correct, None), (wrong_worker, int(wrong_exercise))):
        for s, n in zip(graders, numbers):
            words = shlex.split(s["with"]["command"])
            assert words[0] == "build/bin/grader", f"a step runs {words[0]}"
            command = [args.judge, "--worker", worker] + words[1:]
            code = subprocess.run(command, cwd=args.repo, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                  timeout=300).returncode
            expected = 1 if n == failing else 0
            assert code == expected, f"{Path(worker).name}: step of exercise {n} exits {code}, not {expected}"
        print(f"ok: {Path(worker).name}: {'every step passes' if failing is None else f'only exercise {failing} fails'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
