#!/usr/bin/env python3
"""The README as a front door that cannot drift from the code.

  test_readme.py links --source DIR
      Every relative link and image of README.md and docs/*.md names a file (or folder) of the
      repository, and every #anchor a heading of the page it points to (GitHub's heading
      slugs); every docs/*.md page is linked from the README; the README is at most 200 lines.

  test_readme.py quick-starts --source DIR --build DIR --data DIR [--python-exe EXE]
                              [--examples ON|OFF]
      Every ```sh block under a README heading that begins "Quick start" runs as written, in a
      scratch folder laid out like the repository's root (`build` a link to the build folder,
      `../shared/data` the shared data), each with `bash -e`; each quick start must leave the
      files it promises and print its known answers. The C++ block of the PCL quick start must
      be examples/pcl_drop_in.cpp's lines, word for word, so the snippet is compiled code.
      Exits 77 (skipped, saying why) without the shared data; CFEAR_DATA_DIR points elsewhere.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

SKIPPED = 77
MAX_README_LINES = 200

FENCE = re.compile(r"^\s*(```+|~~~+)\s*([\w+-]*)")
HEADING = re.compile(r"^(#{1,6})\s+(.*?)\s*#*\s*$")
LINK = re.compile(r"!?\[(?:[^\[\]]|\[[^\]]*\])*\]\(\s*<?([^)\s>]*)>?(?:\s+\"[^\"]*\")?\s*\)")
REFERENCE = re.compile(r"^\s{0,3}\[[^\]]+\]:\s*<?(\S+?)>?(?:\s+\"[^\"]*\")?\s*$")
INLINE_CODE = re.compile(r"(`+)(.+?)\1")
SCHEME = re.compile(r"^[A-Za-z][A-Za-z0-9+.-]*:")


def markdown_lines(text):
    """(line number, line, state, fence info) for every line; state is "text", "open" (a
    fence that opens a block), "code" (inside one) or "close"."""
    fence = None
    info = ""
    for number, line in enumerate(text.split("\n"), 1):
        match = FENCE.match(line)
        if fence is None and match:
            fence, info = match.group(1), match.group(2)
            yield number, line, "open", info
        elif fence is not None and line.strip().startswith(fence) and \
                not line.strip().strip(fence[0]):
            fence = None
            yield number, line, "close", info
        else:
            yield number, line, "text" if fence is None else "code", info


def slug(heading):
    """GitHub's anchor for a heading: its text lower-cased, punctuation but - and _ dropped,
    spaces as hyphens (code spans keep their text, links their text, emphasis goes)."""
    parts = []
    last = 0
    for code in INLINE_CODE.finditer(heading):
        parts.append(rendered(heading[last:code.start()]))
        parts.append(code.group(2))
        last = code.end()
    parts.append(rendered(heading[last:]))
    text = re.sub(r"[^\w\- ]", "", "".join(parts).strip().lower())
    return text.replace(" ", "-")


def rendered(markdown):
    """The text of a heading's words outside code: links as their text, no emphasis marks."""
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", markdown)
    text = re.sub(r"\*{1,3}([^*]+)\*{1,3}", r"\1", text)
    return re.sub(r"(?<!\w)_{1,3}(\S[^_]*?)_{1,3}(?!\w)", r"\1", text)


def anchors(path):
    seen = {}
    result = set()
    for _, line, state, _ in markdown_lines(path.read_text(encoding="utf-8")):
        match = HEADING.match(line) if state == "text" else None
        if match:
            base = slug(match.group(2))
            count = seen.get(base, 0)
            seen[base] = count + 1
            result.add(base if count == 0 else f"{base}-{count}")
    return result


def links(path):
    """(line number, target) of every link and image outside code."""
    for number, line, state, _ in markdown_lines(path.read_text(encoding="utf-8")):
        if state != "text":
            continue
        line = INLINE_CODE.sub("", line)
        for match in LINK.finditer(line):
            yield number, match.group(1)
        match = REFERENCE.match(line)
        if match:
            yield number, match.group(1)


def check_licence_and_citation(source):
    """LICENSE is PCL's BSD 3-Clause; CITATION.cff names the CFEAR papers by their DOIs."""
    problems = []
    licence = (source / "LICENSE").read_text(encoding="utf-8")
    for clause in ("BSD 3-Clause License", "Neither the name of the copyright holder"):
        if clause not in licence:
            problems.append(f"LICENSE: no '{clause}' (the BSD 3-Clause text, as PCL's)")
    citation = (source / "CITATION.cff").read_text(encoding="utf-8")
    # cff-version, the licence and the three papers' DOIs (the 2024 evaluation paper the seed
    # is, the IROS 2021 paper and the T-RO 2023 paper it cites as [1] and [2]).
    for needed in ("cff-version: 1.2.0", "license: BSD-3-Clause", "10.48550/arXiv.2404.01781",
                   "10.1109/IROS51168.2021.9636253", "10.1109/TRO.2022.3221302"):
        if needed not in citation:
            problems.append(f"CITATION.cff: no '{needed}'")
    return problems


def check_links(source):
    readme = source / "README.md"
    pages = [readme] + sorted((source / "docs").glob("*.md"))
    problems = []
    anchor_cache = {}
    linked_from_readme = set()
    for page in pages:
        for number, target in links(page):
            where = f"{page.relative_to(source)}:{number}: '{target}'"
            if not target or SCHEME.match(target):
                continue  # a web address: not this test's to fetch
            if target.startswith("/"):
                problems.append(f"{where}: an absolute path, which resolves nowhere but here")
                continue
            file_part, _, anchor = target.partition("#")
            resolved = (page.parent / file_part).resolve() if file_part else page.resolve()
            try:
                resolved.relative_to(source.resolve())
            except ValueError:
                problems.append(f"{where}: points outside the repository")
                continue
            if not resolved.exists():
                problems.append(f"{where}: no such file {resolved.relative_to(source.resolve())}")
                continue
            if page == readme:
                linked_from_readme.add(resolved)
            if anchor:
                if resolved.suffix != ".md" or not resolved.is_file():
                    problems.append(f"{where}: an anchor into a file that has no headings")
                    continue
                if resolved not in anchor_cache:
                    anchor_cache[resolved] = anchors(resolved)
                if anchor not in anchor_cache[resolved]:
                    problems.append(f"{where}: no heading '#{anchor}' in "
                                    f"{resolved.relative_to(source.resolve())}")
    for page in pages[1:]:
        if page.resolve() not in linked_from_readme:
            problems.append(f"{page.relative_to(source)}: not linked from README.md")
    lines = readme.read_text(encoding="utf-8").count("\n")
    if lines > MAX_README_LINES:
        problems.append(f"README.md: {lines} lines, more than {MAX_README_LINES} (move the "
                        "detail into docs/)")
    problems += check_licence_and_citation(source)
    checked = sum(1 for page in pages for _ in links(page))
    for problem in problems:
        print(problem)
    print(f"readme_links: {checked} links in {len(pages)} pages, {len(problems)} problems")
    return 1 if problems else 0


def quick_starts(readme):
    """{heading: {"sh": [blocks], "cpp": [blocks], "text": prose}} for the "Quick start"
    sections (a section ends at the next heading of its level or above)."""
    sections = {}
    current = None
    level = 0
    block = []
    for _, line, state, info in markdown_lines(readme.read_text(encoding="utf-8")):
        match = HEADING.match(line) if state == "text" else None
        if match:
            if current is not None and len(match.group(1)) <= level:
                current = None
            if match.group(2).startswith("Quick start"):
                current = match.group(2)
                level = len(match.group(1))
                sections[current] = {"sh": [], "cpp": [], "text": ""}
        elif current is None:
            pass
        elif state == "open":
            block = []
        elif state == "code":
            block.append(line)
        elif state == "close":
            kind = "sh" if info in ("sh", "bash", "shell") else info
            sections[current].setdefault(kind, []).append("\n".join(block) + "\n")
        else:
            sections[current]["text"] += line + "\n"
    return sections


def contained_in_order(snippet, code):
    """Each paragraph of the snippet (split at blank lines) is a run of consecutive lines of
    the code, each line equal but for its indentation, the paragraphs in order. Returns the
    first paragraph that is not, or None."""
    code_lines = [line.strip() for line in code.split("\n")]
    paragraphs = [p for p in re.split(r"\n\s*\n", snippet.strip("\n")) if p.strip()]
    start = 0
    for paragraph in paragraphs:
        wanted = [line.strip() for line in paragraph.split("\n")]
        for i in range(start, len(code_lines) - len(wanted) + 1):
            if code_lines[i:i + len(wanted)] == wanted:
                start = i + len(wanted)
                break
        else:
            return paragraph
    return None


def number(text, pattern):
    match = re.search(pattern, text)
    return float(match.group(1)) if match else None


# What each quick start must leave behind and print: (files relative to the scratch root,
# checks on the combined output). The answers are the real data's: 11 Oxford scans, and for
# the PCL pair Oxford's ground truth (radar_odometry.csv, the row from 1547131046606586 to
# 1547131046353776: x 2.402550 m, y -0.022744 m, yaw -0.011546 rad).
RESULTS = "results/oxford_tiny/"
EXPECTED = {
    "Quick start (a)": {
        "files": [RESULTS + name for name in (
            "trajectory_kitti.txt", "trajectory.tum", "oxford_tiny.txt", "scans.csv",
            "config.txt", "status.txt", "keyframe_map.pcd", "ground_truth_kitti.txt",
            "trajectory.png", "timing.png", "keyframe_map.png", "scan_1547131047604949.jpg")],
        "lines": {RESULTS + "trajectory_kitti.txt": 11, RESULTS + "oxford_tiny.txt": 11},
        "contains": {RESULTS + "status.txt": "status complete"},
        "output": [r"\| oxford_tiny \| 11 \| 19\.4 \| 0 \| n/a \| n/a \| 0\.220 \| 0\.0818 \| 0\.1029 \|"],
    },
    "Quick start (b)": {
        "files": ["pcd/1547131046353776.pcd", "pcd/1547131046606586.pcd"],
        "lines": {},
        "contains": {},
        "output": [r"converged: x \S+ m, y \S+ m, yaw \S+ deg"],
        "near": [(r"converged: x (\S+) m", 2.4026, 0.2), (r"y (\S+) m, yaw", -0.0227, 0.1),
                 (r"yaw (\S+) deg", -0.6615, 0.2)],
        "quoted": r"(converged: x \S+ m, y \S+ m, yaw \S+ deg)",
    },
    "Quick start (c)": {
        "files": ["oxford_tiny.txt"],
        "lines": {"oxford_tiny.txt": 11},
        "contains": {},
        "output": [r"ATE 0\.2\d+ m, RPE 0\.08\d+ m 0\.10\d+ deg"],
        "quoted": r"(ATE \S+ m, RPE \S+ m \S+ deg)",
    },
}


def check_result(name, expected, section, output, root):
    problems = []
    for file in expected["files"]:
        if not (root / file).is_file() or (root / file).stat().st_size == 0:
            problems.append(f"{name}: {file} was not written")
    for file, count in expected["lines"].items():
        path = root / file
        if path.is_file():
            got = len(path.read_text().splitlines())
            if got != count:
                problems.append(f"{name}: {file} has {got} lines, not {count}")
    for file, text in expected["contains"].items():
        path = root / file
        if path.is_file() and text not in path.read_text():
            problems.append(f"{name}: {file} does not say '{text}'")
    for pattern in expected["output"]:
        if not re.search(pattern, output):
            problems.append(f"{name}: the output has no line matching {pattern}")
    for pattern, value, tolerance in expected.get("near", []):
        got = number(output, pattern)
        if got is None or abs(got - value) > tolerance:
            problems.append(f"{name}: {pattern} gave {got}, not {value} +- {tolerance}")
    if "quoted" in expected:
        printed = re.search(expected["quoted"], output)
        if printed and printed.group(1) not in section["text"] + "".join(section["sh"]):
            problems.append(f"{name}: it printed '{printed.group(1)}', which the README does "
                            "not quote")
    return problems


def run_quick_starts(args):
    source = Path(args.source).resolve()
    build = Path(args.build).resolve()
    data = Path(os.environ.get("CFEAR_DATA_DIR") or args.data)
    if not (data / "oxford_tiny").is_dir():
        print(f"skipped: the quick starts need the shared sample data, not found in {data} "
              "(CFEAR_DATA_DIR=/path/to/data points elsewhere)")
        return SKIPPED
    sections = quick_starts(source / "README.md")
    problems = []
    for name in EXPECTED:
        if not any(heading.startswith(name) for heading in sections):
            problems.append(f"README.md: no heading beginning '{name}'")
    skip = {}
    python_ok = args.python_exe and os.path.realpath(args.python_exe) == \
        os.path.realpath("/usr/bin/python3")
    if not python_ok:
        skip["Quick start (c)"] = (f"the module is built for {args.python_exe or 'no Python'}, "
                                   "the quick start runs /usr/bin/python3")
    if args.examples != "ON":
        skip["Quick start (b)"] = "the PCL examples are not built (CFEAR_BUILD_PCL or " \
                                  "CFEAR_BUILD_EXAMPLES off)"

    # The snippet is compiled code: examples/pcl_drop_in.cpp's lines, word for word.
    example = source / "examples" / "pcl_drop_in.cpp"
    for heading, section in sections.items():
        for snippet in section.get("cpp", []):
            missing = contained_in_order(snippet, example.read_text(encoding="utf-8"))
            if missing is not None:
                problems.append(f"README.md, {heading}: these lines are not, in this order, "
                                f"lines of {example.relative_to(source)}:\n{missing}")
    if not any(section.get("cpp") for heading, section in sections.items()
               if heading.startswith("Quick start (b)")):
        problems.append("README.md: Quick start (b) has no ```cpp block")

    scratch = Path(tempfile.mkdtemp(prefix="readme_quick_starts."))
    root = scratch / "repo"
    (scratch / "shared").mkdir(parents=True)
    root.mkdir()
    (scratch / "shared" / "data").symlink_to(data.resolve())
    (root / "build").symlink_to(build)
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "CFEAR_DATA_DIR")}
    for heading, section in sections.items():
        name = next((n for n in EXPECTED if heading.startswith(n)), None)
        reason = skip.get(name)
        if reason:
            print(f"SKIPPED {heading}: {reason}")
            continue
        if not section["sh"]:
            problems.append(f"README.md, {heading}: no ```sh block to run")
            continue
        output = ""
        failed = False
        for block in section["sh"]:
            print(f"--- {heading}, run in {root}:\n{block}", end="", flush=True)
            try:
                run = subprocess.run(["bash", "-e", "-o", "pipefail", "-c", block], cwd=root,
                                     env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                     text=True, timeout=120)
            except subprocess.TimeoutExpired:
                problems.append(f"{heading}: a block ran over 120 s:\n{block}")
                failed = True
                break
            output += run.stdout
            if run.returncode != 0:
                problems.append(f"{heading}: exit code {run.returncode} from:\n{block}"
                                f"output (last lines):\n" + "\n".join(run.stdout.splitlines()[-15:]))
                failed = True
                break
        if not failed and name is not None:
            problems += check_result(name, EXPECTED[name], section, output, root)
    for problem in problems:
        print("FAILED", problem)
    if problems:
        print(f"readme_quick_starts: {len(problems)} problems; the scratch folder is kept: "
              f"{scratch}")
        return 1
    shutil.rmtree(scratch)
    print(f"readme_quick_starts: {len(sections)} quick starts ran as written")
    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = parser.add_subparsers(dest="mode", required=True)
    links_parser = sub.add_parser("links")
    links_parser.add_argument("--source", required=True)
    runs = sub.add_parser("quick-starts")
    runs.add_argument("--source", required=True)
    runs.add_argument("--build", required=True)
    runs.add_argument("--data", required=True)
    runs.add_argument("--python-exe", default="")
    runs.add_argument("--examples", default="ON")
    args = parser.parse_args()
    if args.mode == "links":
        return check_links(Path(args.source).resolve())
    return run_quick_starts(args)


if __name__ == "__main__":
    sys.exit(main())
