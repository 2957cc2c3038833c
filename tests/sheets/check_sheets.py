#!/usr/bin/env python3
"""Checks the exercise sheets in exercises/en and exercises/de against the repository.

    python3 tests/sheets/check_sheets.py [--repo DIR] [--run NAME=PROGRAM ...]

What it checks (every failure names the sheet and the line):
  - every sheet NN-*.md exists in both languages, with the same exercise numbers
    ("## Exercise N" / "## Aufgabe N"); each exercise 1-N appears exactly once
    per language, where N is the highest exercise number of the code exercises
    in the stubs and of the sheets of every language (so the numbers come from
    the sheets and stubs: 1-20 with sheet 11); each sheet with exercises has a
    solutions file in both languages with the same numbers; student sheets do
    not link to solutions;
  - every link and image (Markdown and <img>) resolves to a file, and every
    #anchor to a heading of that file;
  - every file path, function and render/grader command named in inline code
    or shell blocks exists: paths in the repository, functions in its C++
    sources (or defined in a code block of the same sheet), scenes in
    exercises/scenes/, grader exercise numbers in the code exercises of the
    student stubs (any other number of the course is a pen-and-paper
    exercise, and the grader refuses it), and the grader itself (grader/, and its CMake target when
    grader/CMakeLists.txt exists);
  - each code exercise's section names the stub's file, function and exact
    signature (read from the "Exercise N" comments in student/*.cpp), the
    command `grader N`, and embeds a reference image from grader/references/;
  - code blocks marked <!-- same as: PATH --> equal that file, and blocks marked
    <!-- output of: PATH --> equal what the program built from PATH prints
    (given with --run PATH=PROGRAM; without it that check is reported as skipped);
  - the German sheets use "ss", never "ß", and address the reader with "du":
    no formal "Sie"/"Ihr" inside a sentence, no capitalised "Du"/"Dein" there.

A sheet may list names that deliberately do not exist in the repository (files
the student creates, external headers, Python names) in a comment
<!-- not in the repo: a, b, c -->.
"""

import argparse
import os
import re
import subprocess
import sys
import unicodedata
from pathlib import Path

LANGS = {"en": "Exercise", "de": "Aufgabe"}
SOLUTION_SUFFIX = {"en": "-solutions.md", "de": "-loesungen.md"}
PROGRAMS = {"render", "render-reference", "grader"}
RENDER_OPTIONS_WITH_VALUE = {"-o", "--output", "--width", "--height", "--threads", "--spp", "--scale",
                             "--offset", "--count", "--seed"}
RENDER_FLAGS = {"--list", "-h", "--help", "--version", "--brute-force", "--open", "--compare", "--grid"}
GRADER_OPTIONS_WITH_VALUE = {"--lang", "--json", "--junit", "--timeout", "--seed", "-o", "--output"}
GRADER_FLAGS = {"--list", "-h", "--help", "--version", "--robustness", "-v", "--verbose", "--open"}
# The German sheets say "du", as the grader's German messages do: the formal
# "Sie" and its forms are allowed only at the start of a sentence (where they
# may mean "she", "it" or "they"), and the forms of "du" are capitalised only there.
FORMAL = {"Sie", "Ihnen", "Ihr", "Ihre", "Ihren", "Ihrem", "Ihrer", "Ihres"}
INFORMAL_CAPITALISED = {"Du", "Dich", "Dir", "Dein", "Deine", "Deinen", "Deinem", "Deiner", "Deines"}
KEYWORDS = {"if", "for", "while", "switch", "return", "sizeof", "catch", "else", "int", "double",
            "main", "decltype", "static_cast"}
BUILD_PATHS = {"build", "build/bin", "build/bin/Release", "build/main.png"}
# What the programs write when they run (the grader's folder of pictures and its page).
OUTPUT_PATHS = {"grader-output", "grader-output/index.html"}
# "## Exercise N" or "## Aufgabe N" (also ###), in either language.
EXERCISE_HEADING = re.compile(r"#{2,3}\s+(%s)\s+(\d+)\b" % "|".join(LANGS.values()))
CPP_DIRS = ("core", "student", "reference", "tools", "exercises/scenes", "grader")


class Checker:
    def __init__(self, repo, programs):
        self.repo = repo
        self.programs = programs  # source path -> built program, for <!-- output of -->
        self.errors = []
        self.notes = []
        self.sources = self._read_sources()
        self.file_names = self._file_names()
        self.scenes = set(re.findall(r"RT_SCENE\(\s*(\w+)\s*,", self.sources))
        self.stubs = self._read_stubs()
        self.code_exercises = set(self.stubs)
        self.course = range(1, 1)  # the exercise numbers 1-N, set by set_course() before the sheets are read

    def set_course(self, sheets):
        """The exercises of the course are 1-N: N is the highest number of a code
        exercise in the stubs or of a heading that the sheets of every language
        have. A number in the sheets of one language only (a typo) does not widen
        the course; it is reported as an exercise the course does not have."""
        found = []
        for by_number in sheets.values():
            numbers = set()
            for paths in by_number.values():
                for path in paths:
                    numbers |= set(heading_numbers(path.read_text(encoding="utf-8").splitlines()))
            found.append(numbers)
        shared = set.intersection(*found) if found else set()
        top = max(set(self.code_exercises) | shared, default=0)
        self.course = range(1, top + 1)

    def course_text(self):
        return f"{self.course.start}-{self.course.stop - 1}" if self.course else "none"

    def check_option_lists(self):
        """The options this checker accepts must still be options of the programs."""
        for program, source, options in (
                ("render", "tools/render/render_args.cpp", RENDER_FLAGS | RENDER_OPTIONS_WITH_VALUE),
                ("grader", "grader/options.cpp", GRADER_FLAGS | GRADER_OPTIONS_WITH_VALUE)):
            path = self.repo / source
            if not path.exists():
                self.error(source, f"missing: the checker reads the options of {program} from it")
                continue
            text = path.read_text(encoding="utf-8")
            for option in sorted(options):
                if f'"{option}"' not in text:
                    self.error(source, f"{program} has no option '{option}' any more: update the sheets and "
                                       f"the option lists of tests/sheets/check_sheets.py")

    # ---- helpers ----
    def error(self, where, message):
        self.errors.append(f"{where}: {message}")

    def rel(self, path):
        return path.relative_to(self.repo).as_posix()

    def _file_names(self):
        """The names of all files of the repository, for bare names like `sphere.cpp`."""
        names = set()
        for folder, subfolders, files in os.walk(self.repo):
            subfolders[:] = [d for d in subfolders if not d.startswith((".git", "build"))]
            names.update(files)
        return names

    def _read_sources(self):
        texts = []
        for folder in CPP_DIRS:
            for path in sorted((self.repo / folder).rglob("*")):
                if path.suffix in (".h", ".cpp") and path.is_file():
                    texts.append(path.read_text(encoding="utf-8"))
        return "\n".join(texts)

    def _read_stubs(self):
        """Exercise number -> (file, qualified function name, signature) from the stubs.

        Read from the pristine copy tests/grader/stubs/ (which .ci/run keeps
        equal to student/), so that the check says the same after a student
        has filled in student/. Reported as student/NAME, as the sheets say."""
        stubs = {}
        for path in sorted((self.repo / "tests" / "grader" / "stubs").glob("*.cpp")):
            lines = path.read_text(encoding="utf-8").splitlines()
            for k, line in enumerate(lines):
                m = re.match(r"//\s*Exercise (\d+) \(Aufgabe \1\)", line)
                if not m:
                    continue
                for follow in lines[k + 1:]:
                    if follow.startswith("//") or not follow.strip():
                        continue
                    sig = follow.rstrip().rstrip("{").rstrip()
                    name = re.search(r"([A-Za-z_]\w*(?:::[A-Za-z_]\w*)?)\s*\(", sig).group(1)
                    stubs[int(m.group(1))] = ("student/" + path.name, name, sig)
                    break
        if not stubs:
            self.error("student/", "no 'Exercise N (Aufgabe N)' comments found in tests/grader/stubs/*.cpp")
        return stubs

    # ---- one sheet ----
    def check_sheet(self, path, lang, is_solution):
        text = path.read_text(encoding="utf-8")
        name = self.rel(path)
        lines = text.splitlines()
        exempt = set()
        for m in re.finditer(r"<!--\s*not in the repo:(.*?)-->", text, re.S):
            exempt |= {x.strip() for x in m.group(1).split(",") if x.strip()}
        defined = self._functions_defined_in_blocks(text)
        if lang == "de" and "ß" in text:
            line = next(i for i, l in enumerate(lines, 1) if "ß" in l)
            self.error(f"{name}:{line}", "German sheets use 'ss', never 'ß' (Swiss spelling)")
        if lang == "de":
            self._check_address(name, lines)
        self._check_links(path, name, lines, is_solution)
        self._check_marked_blocks(name, lines)
        in_block, block_lang = False, ""
        for number, line in enumerate(lines, 1):
            where = f"{name}:{number}"
            fence = re.match(r"\s*```(\w*)", line)
            if fence:
                in_block, block_lang = (not in_block), fence.group(1)
                continue
            if in_block:
                if block_lang in ("sh", ""):
                    self._check_command(where, line.strip(), exempt)
                continue
            for span in re.findall(r"`([^`]+)`", line):
                self._check_span(where, span.strip(), exempt, defined)
        return self._exercise_numbers(name, lines, lang)

    def _functions_defined_in_blocks(self, text):
        names = set()
        for block in re.findall(r"```cpp\n(.*?)```", text, re.S):
            names |= set(re.findall(r"^\s*(?:struct|class)\s+(\w+)", block, re.M))
            names |= set(re.findall(r"^\s*[\w:<>&\s]+?\b(\w+)\s*\([^;]*\)\s*(?:const\s*)?\{", block, re.M))
        return names

    def _exercise_numbers(self, name, lines, lang):
        word = LANGS[lang]
        numbers = []
        for number, line in enumerate(lines, 1):
            m = EXERCISE_HEADING.match(line)
            if m:
                if m.group(1) != word:
                    self.error(f"{name}:{number}", f"heading '{m.group(1)}' in a sheet that should say '{word}'")
                numbers.append(int(m.group(2)))
        return numbers

    # ---- German: one form of address ----
    def _check_address(self, name, lines):
        """Flags a formal "Sie"/"Ihr..." or a capitalised "Du"/"Dein..." that is not at
        the start of a sentence (prose only: code blocks, inline code, formulas,
        comments and link targets are left out)."""
        start = True  # the next word starts a sentence
        in_block = False
        for number, line in enumerate(lines, 1):
            if re.match(r"\s*```", line):
                in_block = not in_block
                start = True
                continue
            if in_block:
                continue
            text = re.sub(r"<!--.*?-->|`[^`]*`|\$[^$]*\$|\]\([^)]*\)", " ", line)
            if not text.strip() or re.match(r"\s*(#|[-*+]\s|\d+\.\s|\|)", text):
                start = True  # a paragraph, heading, list item or table row begins
            for token in re.finditer(r"[^\W\d_]+|[.!?:;(«|]|\S", text):
                word = token.group(0)
                if word in ".!?:;(«|":
                    start = True
                    continue
                if not word[0].isalpha():
                    continue  # emphasis, quotes, dashes, digits: the state stays
                if not start and word in FORMAL:
                    self.error(f"{name}:{number}", f"'{word}' inside a sentence: the German sheets say "
                                                   "'du' (dich, dir, dein), as the grader does")
                elif not start and word in INFORMAL_CAPITALISED:
                    self.error(f"{name}:{number}", f"'{word}' inside a sentence: write it in lower case")
                start = False

    # ---- links ----
    def _check_links(self, path, name, lines, is_solution):
        for number, line in enumerate(lines, 1):
            targets = re.findall(r"!?\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)", line)
            targets += re.findall(r"<img[^>]*\bsrc=\"([^\"]+)\"", line)
            for m in re.finditer(r"!\[([^\]]*)\]\(", line):
                if not m.group(1).strip():
                    self.error(f"{name}:{number}", "an image without alt text")
            for target in targets:
                self._check_target(path, f"{name}:{number}", target, is_solution)

    def _check_target(self, path, where, target, is_solution):
        if re.match(r"[a-z]+:", target):  # http:, https:, mailto: are not fetched
            return
        file_part, _, anchor = target.partition("#")
        resolved = (path.parent / file_part).resolve() if file_part else path
        if not resolved.exists():
            self.error(where, f"link target '{target}' does not exist")
            return
        try:
            resolved.relative_to(self.repo)
        except ValueError:
            self.error(where, f"link target '{target}' lies outside the repository")
            return
        if not is_solution and "/solutions/" in resolved.as_posix() + "/":
            self.error(where, f"a student sheet links to the solutions: '{target}'")
        if anchor:
            if resolved.suffix != ".md":
                self.error(where, f"anchor '#{anchor}' on a file that is not Markdown")
            elif anchor not in self._anchors(resolved):
                self.error(where, f"'{resolved.name}' has no heading for the anchor '#{anchor}'")

    @staticmethod
    def _anchors(path):
        """GitHub's heading ids: lower case, punctuation dropped, spaces to hyphens."""
        anchors, seen = set(), {}
        for line in path.read_text(encoding="utf-8").splitlines():
            m = re.match(r"#{1,6}\s+(.*)", line)
            if not m:
                continue
            title = re.sub(r"[`*_]", "", m.group(1)).strip().lower()
            slug = "".join(c for c in title if c.isalnum() or c in " -" or
                           unicodedata.category(c).startswith("L")).replace(" ", "-")
            if slug in seen:
                seen[slug] += 1
                slug = f"{slug}-{seen[slug]}"
            else:
                seen[slug] = 0
            anchors.add(slug)
        return anchors

    # ---- <!-- same as --> and <!-- output of --> ----
    def _check_marked_blocks(self, name, lines):
        for number, line in enumerate(lines, 1):
            m = re.match(r"\s*<!--\s*(same as|output of):\s*(\S+)\s*-->", line)
            if not m:
                continue
            kind, target = m.groups()
            where = f"{name}:{number}"
            block = self._block_after(lines, number)
            if block is None:
                self.error(where, f"'{kind}: {target}' is not followed by a code block")
                continue
            source = self.repo / target
            if not source.is_file():
                self.error(where, f"'{target}' does not exist")
                continue
            if kind == "same as":
                expected = source.read_text(encoding="utf-8")
            elif target in self.programs:
                run = subprocess.run([self.programs[target]], capture_output=True, text=True, timeout=30)
                if run.returncode != 0:
                    self.error(where, f"the program built from {target} exited with {run.returncode}")
                    continue
                expected = run.stdout
            else:
                self.notes.append(f"{where}: skipped the output check of {target} (no --run given)")
                continue
            if block != expected:
                self.error(where, f"the code block differs from {'the file' if kind == 'same as' else 'the output of'} "
                                  f"{target}:\n{first_difference(block, expected)}")

    @staticmethod
    def _block_after(lines, number):
        k = number  # index of the line after the comment
        while k < len(lines) and not lines[k].strip():
            k += 1
        if k >= len(lines) or not lines[k].lstrip().startswith("```"):
            return None
        indent = len(lines[k]) - len(lines[k].lstrip())
        body = []
        for line in lines[k + 1:]:
            if line.strip().startswith("```"):
                return "".join(l[indent:] + "\n" if l.strip() else "\n" for l in body)
            body.append(line)
        return None

    # ---- inline code ----
    def _check_span(self, where, span, exempt, defined):
        if self._check_command(where, span, exempt):
            return
        if " " not in span and self._looks_like_path(span):
            self._check_path(where, span, exempt)
            return
        for qualified in re.findall(r"(?<![\w.>:])((?:rt::)?[A-Za-z_]\w*(?:::[A-Za-z_]\w*)?)\s*(?=\()", span):
            self._check_function(where, qualified, exempt, defined)
        bare = re.fullmatch(r"(?:rt::)?([A-Z]\w*)::([a-z_]\w*)", span)
        if bare:
            self._check_function(where, span, exempt, defined)

    @staticmethod
    def _looks_like_path(span):
        if "://" in span or re.match(r"[~/$%]|[A-Za-z]:[\\/]", span) or span.startswith("-"):
            return False
        if re.fullmatch(r"\.\w+", span):  # a file extension such as `.cpp`
            return False
        return ("/" in span or "\\" in span or
                re.search(r"\.(cpp|h|md|png|svg|sh|py|txt|cmake|exe)$", span) is not None)

    def _check_path(self, where, span, exempt):
        if span in exempt:
            return
        path = span.replace("\\", "/")
        path = re.sub(r"^\./", "", path).rstrip("/")
        if path in exempt:
            return
        if path.split("/")[0] == "build":
            program = re.fullmatch(r"build/bin/(?:Release/)?([\w-]+?)(?:\.exe)?", path)
            if path in BUILD_PATHS:
                return
            if program and program.group(1) in PROGRAMS:
                self._check_program(where, program.group(1))
                return
            self.error(where, f"'{span}' is not a file the build makes")
            return
        if (self.repo / path).exists() or path in OUTPUT_PATHS:
            return
        if "/" not in path and path in self.file_names:
            return
        self.error(where, f"the file '{span}' does not exist")

    def _check_function(self, where, qualified, exempt, defined):
        name = qualified[4:] if qualified.startswith("rt::") else qualified
        if name.startswith("std::") or name in exempt:
            return
        parts = name.split("::")
        if parts[-1] in KEYWORDS or parts[-1] in exempt:
            return
        if len(parts) == 2:
            owner, member = parts
            if not re.search(rf"\b(?:struct|class)\s+{owner}\b", self.sources) and owner not in defined:
                self.error(where, f"'{qualified}': there is no struct or class '{owner}'")
            elif not re.search(rf"\b{member}\s*\(", self.sources):
                self.error(where, f"'{qualified}': no function '{member}' in the sources")
            return
        if name in defined:
            return
        if not re.search(rf"\b{name}\s*\(", self.sources):
            self.error(where, f"'{qualified}' is not a function or macro of the project")

    # ---- commands ----
    def _check_command(self, where, line, exempt):
        """Returns True if the line is a render or grader command (and checks it)."""
        words = line.split()
        if not words:
            return False
        m = re.fullmatch(r"(?:\.[\\/])?(?:build[\\/]bin[\\/](?:Release[\\/])?)?([\w-]+?)(?:\.exe)?", words[0])
        if not m or m.group(1) not in PROGRAMS:
            return False
        if not words[0].startswith(("build", "./", ".\\")) and m.group(1) == words[0] and len(words) == 1 \
                and m.group(1) == "render":
            return False  # the bare word `render` in a sentence, not a command
        program = m.group(1)
        self._check_program(where, program)
        args = words[1:]
        if program == "grader":
            self._check_grader_args(where, line, args)
        else:
            self._check_render_args(where, line, args, exempt)
        return True

    def _check_program(self, where, program):
        if program == "grader":
            if not (self.repo / "grader").is_dir():
                self.error(where, "the sheet names the grader, but there is no grader/ folder")
            elif (self.repo / "grader" / "CMakeLists.txt").exists():
                cmake = (self.repo / "grader" / "CMakeLists.txt").read_text(encoding="utf-8")
                # add_executable(grader ...), or a helper function called with the name grader
                if not re.search(r"\(\s*grader(?![\w-])|OUTPUT_NAME\s+grader(?![\w-])", cmake):
                    self.error(where, "grader/CMakeLists.txt declares no program 'grader'")
            return
        top = (self.repo / "CMakeLists.txt").read_text(encoding="utf-8")
        if not re.search(rf"rt_add_render\(\s*{re.escape(program)}\s|add_executable\(\s*{re.escape(program)}\s", top):
            self.error(where, f"the top-level CMakeLists.txt declares no program '{program}'")

    def _check_grader_args(self, where, line, args):
        k = 0
        while k < len(args):
            a = args[k]
            if a in GRADER_FLAGS:
                pass
            elif a in GRADER_OPTIONS_WITH_VALUE:
                k += 1
                if k >= len(args):
                    self.error(where, f"'{line}': {a} needs a value")
                elif a == "--lang" and args[k] not in ("en", "de"):
                    self.error(where, f"'{line}': --lang is en or de")
            elif re.fullmatch(r"(?:ex)?0*(\d+)", a):
                n = int(re.fullmatch(r"(?:ex)?0*(\d+)", a).group(1))
                if n not in self.course:
                    self.error(where, f"'{line}': there is no exercise {n} (the exercises are {self.course_text()})")
                elif n not in self.code_exercises:
                    self.error(where, f"'{line}': exercise {n} is a pen-and-paper exercise; the grader "
                                      f"checks {sorted(self.code_exercises)}")
            elif a.startswith("-") or not re.fullmatch(r"[\w.]+", a):
                self.error(where, f"'{line}': unknown grader argument '{a}'")
            else:
                self.error(where, f"'{line}': '{a}' is not an exercise number")
            k += 1

    def _check_render_args(self, where, line, args, exempt):
        k, scene_given = 0, False
        while k < len(args):
            a = args[k]
            if a in RENDER_FLAGS:
                pass
            elif a in RENDER_OPTIONS_WITH_VALUE:
                k += 1
                if k >= len(args):
                    self.error(where, f"'{line}': {a} needs a value")
            elif a.startswith("-"):
                self.error(where, f"'{line}': unknown option '{a}' (see tools/render/render.cpp)")
            elif a == "SCENE" or a in exempt:
                scene_given = True
            elif a not in self.scenes:
                self.error(where, f"'{line}': there is no scene '{a}' in exercises/scenes/")
            else:
                scene_given = True
            k += 1
        del scene_given  # `render` alone in a sentence is fine too

    # ---- code exercises: stub file, function, signature, grader command, picture ----
    def check_exercise_sections(self, path, lang):
        name = self.rel(path)
        lines = path.read_text(encoding="utf-8").splitlines()
        word = LANGS[lang]
        starts = [(k, int(m.group(1))) for k, l in enumerate(lines)
                  if (m := re.match(rf"##\s+{word}\s+(\d+)\b", l))]
        for index, (start, n) in enumerate(starts):
            end = next((k for k in range(start + 1, len(lines)) if re.match(r"##\s", lines[k])), len(lines))
            if index + 1 < len(starts):
                end = min(end, starts[index + 1][0])
            section = "\n".join(lines[start:end])
            where = f"{name}:{start + 1}"
            if n not in self.stubs:
                if re.search(rf"grader\s+(?:ex)?0*{n}\b", section):
                    self.error(where, f"{word} {n} has no code, but the section names 'grader {n}'")
                continue
            file, function, signature = self.stubs[n]
            for needed, what in ((f"`{file}`", "the file"), (f"`{function}`", "the function"),
                                 (signature, "the exact signature"), (f"grader {n}", "the grader command")):
                if needed not in section:
                    self.error(where, f"{word} {n}: the section does not name {what} {needed}")
            if "grader/references/" not in section:
                self.error(where, f"{word} {n}: the section shows no reference picture from grader/references/")


def heading_numbers(lines):
    """The numbers of the exercise headings ("## Exercise N", "## Aufgabe N") of a sheet."""
    return [int(m.group(2)) for line in lines if (m := EXERCISE_HEADING.match(line))]


def first_difference(a, b):
    al, bl = a.splitlines(), b.splitlines()
    for k in range(max(len(al), len(bl))):
        x = al[k] if k < len(al) else "<end>"
        y = bl[k] if k < len(bl) else "<end>"
        if x != y:
            return f"    line {k + 1} of the block: {x!r}\n    expected:             {y!r}"
    return "    (they differ only in the final newline)"


def sheets_by_number(folder):
    found = {}
    for path in sorted(folder.glob("[0-9][0-9]-*.md")):
        found.setdefault(path.name[:2], []).append(path)
    return found


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repo", default=Path(__file__).resolve().parents[2], type=Path)
    parser.add_argument("--run", action="append", default=[], metavar="SOURCE=PROGRAM",
                        help="the program built from SOURCE, for <!-- output of: SOURCE --> blocks")
    options = parser.parse_args(argv[1:])
    repo = options.repo.resolve()
    programs = dict(item.split("=", 1) for item in options.run)
    c = Checker(repo, programs)
    c.check_option_lists()
    sheets = {lang: sheets_by_number(repo / "exercises" / lang) for lang in LANGS}
    solutions = {lang: sheets_by_number(repo / "exercises" / lang / "solutions") for lang in LANGS}
    c.set_course(sheets)

    for lang in LANGS:
        if not sheets[lang]:
            c.error(f"exercises/{lang}", "no sheets found")
    numbers = {lang: {} for lang in LANGS}
    for lang in LANGS:
        for nn, paths in sheets[lang].items():
            if len(paths) > 1:
                c.error(f"exercises/{lang}", f"two sheets numbered {nn}: {', '.join(p.name for p in paths)}")
            numbers[lang][nn] = c.check_sheet(paths[0], lang, is_solution=False)
            c.check_exercise_sections(paths[0], lang)
    for nn in sorted(set(sheets["en"]) | set(sheets["de"])):
        missing = [lang for lang in LANGS if nn not in sheets[lang]]
        if missing:
            present = next(lang for lang in LANGS if nn in sheets[lang])
            c.error(f"exercises/{present}/{sheets[present][nn][0].name}",
                    f"sheet {nn} is missing in exercises/{'/, exercises/'.join(missing)}/")
            continue
        if numbers["en"][nn] != numbers["de"][nn]:
            c.error(f"exercises/de/{sheets['de'][nn][0].name}",
                    f"exercise numbers {numbers['de'][nn]} differ from the English sheet's {numbers['en'][nn]}")
    for lang in LANGS:
        every = [n for nn in sorted(numbers[lang]) for n in numbers[lang][nn]]
        for n in c.course:
            if every.count(n) != 1:
                c.error(f"exercises/{lang}", f"exercise {n} appears {every.count(n)} times in the sheets (must be once)")
        for n in sorted(set(every) - set(c.course)):
            c.error(f"exercises/{lang}", f"there is no exercise {n} in the course ({c.course_text()})")

    # solutions: one file per sheet with exercises, same numbers, in both languages
    for lang in LANGS:
        for nn, found in numbers[lang].items():
            paths = solutions[lang].get(nn, [])
            if found and not paths:
                c.error(f"exercises/{lang}/{sheets[lang][nn][0].name}",
                        f"no solutions file exercises/{lang}/solutions/{nn}-*{SOLUTION_SUFFIX[lang]}")
            for path in paths:
                if not path.name.endswith(SOLUTION_SUFFIX[lang]):
                    c.error(c.rel(path), f"solutions files end in {SOLUTION_SUFFIX[lang]}")
                got = c.check_sheet(path, lang, is_solution=True)
                if got != found:
                    c.error(c.rel(path), f"exercise numbers {got} differ from the sheet's {found}")
        for nn in solutions[lang]:
            if nn not in numbers[lang]:
                c.error(f"exercises/{lang}/solutions", f"solutions for sheet {nn}, which does not exist")
    readme = repo / "exercises" / "README.md"
    if readme.exists():
        c.check_sheet(readme, "en", is_solution=True)
        text = readme.read_text(encoding="utf-8")
        for lang in LANGS:
            for paths in list(sheets[lang].values()) + list(solutions[lang].values()):
                link = paths[0].relative_to(readme.parent).as_posix()
                if f"({link})" not in text:
                    c.error("exercises/README.md", f"the index does not link to {link}")
    else:
        c.error("exercises/README.md", "the index of the sheets is missing")

    for note in c.notes:
        print(f"note: {note}")
    if c.errors:
        print(f"{len(c.errors)} problem(s) in the sheets:")
        for e in c.errors:
            print(f"  {e}")
        return 1
    count = sum(len(v) for v in sheets.values()) + sum(len(v) for v in solutions.values())
    print(f"sheets ok: {count} files in {len(LANGS)} languages, exercises {c.course_text()}, "
          f"code exercises {sorted(c.code_exercises)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
