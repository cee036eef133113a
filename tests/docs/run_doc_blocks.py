#!/usr/bin/env python3
"""Checks the documentation (README.md and docs/**/*.md) against the code it describes.

  run_doc_blocks.py SOURCE BUILD [--only FILE[:LINE]] [--timeout S] [--list] [--verbose]
      Runs every fenced block whose info string is `sh runnable`, each with
      `bash -euo pipefail` in an empty temporary folder (its working directory), with
      PATH=BUILD/bin:$PATH and TANDEM_SOURCE=SOURCE, without a display. Fails naming the
      file and line of each block that exits non-zero or times out, with its output.

  run_doc_blocks.py --quoted-files SOURCE
      Checks that every fenced block preceded by a marker line `<!-- file: PATH -->` equals
      the file SOURCE/PATH byte for byte, and that docs/plugins.md quotes every source file
      of plugins/example (its walk-through is taken from those files).

  run_doc_blocks.py --links SOURCE
      Checks every relative link and image of those pages: the file (or folder) it points at
      must exist and, for a link into a Markdown page with #anchor, the page must have a
      heading of that anchor (GitHub's rule: lower case, punctuation dropped, spaces to -).

Python 3 standard library only. Exit code 0 when everything holds, 1 otherwise, 2 on bad usage.
"""

import argparse
import collections
import os
import pathlib
import re
import signal
import subprocess
import sys
import tempfile
import time

FENCE = re.compile(r"^( {0,3})(`{3,}|~{3,})(.*)$")
MARKER = re.compile(r"^<!--\s*file:\s*(\S+)\s*-->\s*$")
LINK = re.compile(r"!?\[(?:[^\[\]]|\[[^\[\]]*\])*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
INLINE_CODE = re.compile(r"(`+)(?:(?!\1).)+?\1")
HEADING = re.compile(r"^ {0,3}(#{1,6})\s+(.*?)\s*#*\s*$")
SCHEME = re.compile(r"^[a-zA-Z][a-zA-Z0-9+.-]*:")

# The example plugin's files that docs/plugins.md must quote.
PLUGIN_EXAMPLE = "plugins/example"
PLUGIN_DOC = "docs/plugins.md"
PLUGIN_SOURCES = ("*.hpp", "*.cpp", "CMakeLists.txt", "diagrams/*.yaml")

Block = collections.namedtuple("Block", "path line info text marker")


def pages(source):
    """README.md and every Markdown page under docs/, as paths relative to `source`."""
    found = [pathlib.Path("README.md")] if (source / "README.md").exists() else []
    found += sorted(p.relative_to(source) for p in (source / "docs").rglob("*.md"))
    return found


def parse(source, page):
    """The fenced blocks of `page` and its lines outside them (line number, text)."""
    lines = (source / page).read_text(encoding="utf-8").split("\n")
    blocks, prose = [], []
    i = 0
    while i < len(lines):
        match = FENCE.match(lines[i])
        if not match:
            prose.append((i + 1, lines[i]))
            i += 1
            continue
        indent, fence, info = match.group(1), match.group(2), match.group(3).strip()
        previous = next((lines[j] for j in range(i - 1, -1, -1) if lines[j].strip()), "")
        marker = MARKER.match(previous.strip())
        body = []
        j = i + 1
        closing = re.compile(r"^ {0,3}" + re.escape(fence[0]) + "{" + str(len(fence)) + r",}\s*$")
        while j < len(lines) and not closing.match(lines[j]):
            line = lines[j]
            # Up to the fence's own indentation is not part of the content.
            body.append(line[len(indent):] if line.startswith(indent) else line.lstrip(" "))
            j += 1
        if j == len(lines):
            raise SystemExit(f"{page}:{i + 1}: error: a code block that is never closed")
        text = "\n".join(body) + "\n" if body else ""
        blocks.append(Block(page, i + 1, info, text, marker.group(1) if marker else None))
        i = j + 1
    return blocks, prose


def is_runnable(block):
    words = block.info.split()
    return len(words) >= 2 and words[0] in ("sh", "bash") and "runnable" in words[1:]


# --- running the `sh runnable` blocks -------------------------------------------------------

def run_block(block, source, bin_dir, timeout, verbose):
    """Runs one block in a temporary folder; returns (ok, seconds, output)."""
    with tempfile.TemporaryDirectory(prefix="tandem_doc_block_") as scratch:
        scratch = pathlib.Path(scratch)
        script = scratch / "block.sh"
        script.write_text(block.text, encoding="utf-8")
        work = scratch / "work"
        work.mkdir()
        env = dict(os.environ)
        env["PATH"] = f"{bin_dir}{os.pathsep}{env.get('PATH', '')}"
        env["TANDEM_SOURCE"] = str(source)
        env["MPLBACKEND"] = "Agg"
        for name in ("DISPLAY", "WAYLAND_DISPLAY", "TANDEM_PLUGIN_PATH"):
            env.pop(name, None)
        start = time.monotonic()
        process = subprocess.Popen(["bash", "-euo", "pipefail", str(script)], cwd=work, env=env,
                                   stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                   stdin=subprocess.DEVNULL, start_new_session=True)
        try:
            output, _ = process.communicate(timeout=timeout)
            timed_out = False
        except subprocess.TimeoutExpired:
            os.killpg(process.pid, signal.SIGKILL)
            output, _ = process.communicate()
            timed_out = True
        seconds = time.monotonic() - start
        text = output.decode("utf-8", errors="replace")
        if timed_out:
            return False, seconds, text + f"\n(timed out after {timeout:g} s)"
        if process.returncode != 0:
            return False, seconds, text + f"\n(exit code {process.returncode})"
        return True, seconds, text


def run_blocks(args):
    source = pathlib.Path(args.source).resolve()
    bin_dir = pathlib.Path(args.build).resolve() / "bin"
    if not (bin_dir / "tandem").exists():
        print(f"error: {bin_dir / 'tandem'} does not exist; build tandem first", file=sys.stderr)
        return 1
    blocks = [b for page in pages(source) for b in parse(source, page)[0] if is_runnable(b)]
    if args.only:
        where = args.only.split(":")
        blocks = [b for b in blocks if str(b.path) == where[0]
                  and (len(where) == 1 or str(b.line) == where[1])]
    if not blocks:
        print("error: no `sh runnable` block found" + (f" at {args.only}" if args.only else ""),
              file=sys.stderr)
        return 1
    if args.list:
        for block in blocks:
            print(f"{block.path}:{block.line}")
        return 0
    failures = []
    total = time.monotonic()
    for block in blocks:
        ok, seconds, output = run_block(block, source, bin_dir, args.timeout, args.verbose)
        print(f"{'ok  ' if ok else 'FAIL'} {block.path}:{block.line} ({seconds:.1f} s)", flush=True)
        if args.verbose or not ok:
            print("".join("    " + line + "\n" for line in output.rstrip("\n").split("\n")))
        if not ok:
            failures.append((block, output))
    print(f"{len(blocks) - len(failures)} of {len(blocks)} runnable blocks passed "
          f"({time.monotonic() - total:.1f} s)")
    for block, output in failures:
        print(f"\n{block.path}:{block.line}: error: this `sh runnable` block failed:",
              file=sys.stderr)
        sys.stderr.write("".join("  | " + line + "\n" for line in block.text.rstrip("\n").split("\n")))
        print("its output:", file=sys.stderr)
        sys.stderr.write("".join("  > " + line + "\n" for line in output.rstrip("\n").split("\n")))
    return 1 if failures else 0


# --- blocks quoted from files ---------------------------------------------------------------

def check_quoted_files(args):
    source = pathlib.Path(args.source).resolve()
    problems, checked = [], 0
    quoted_by_plugin_doc = set()
    for page in pages(source):
        for block in parse(source, page)[0]:
            if block.marker is None:
                continue
            checked += 1
            target = source / block.marker
            if str(page) == PLUGIN_DOC:
                quoted_by_plugin_doc.add(block.marker)
            if not target.is_file():
                problems.append(f"{page}:{block.line}: error: the block quotes {block.marker}, "
                                "which does not exist")
                continue
            actual = target.read_bytes()
            quoted = block.text.encode("utf-8")
            if actual != quoted:
                problems.append(f"{page}:{block.line}: error: the block differs from "
                                f"{block.marker}; copy the file into the block again\n"
                                + first_difference(quoted, actual, block.marker))
    example = source / PLUGIN_EXAMPLE
    for pattern in PLUGIN_SOURCES:
        for path in sorted(example.glob(pattern)):
            name = str(path.relative_to(source))
            if name not in quoted_by_plugin_doc:
                problems.append(f"{PLUGIN_DOC}: error: the walk-through does not quote {name}; "
                                f"add it as a code block after a line `<!-- file: {name} -->`")
    for problem in problems:
        print(problem, file=sys.stderr)
    print(f"{checked} quoted blocks checked, {len(problems)} problems")
    return 1 if problems else 0


def first_difference(quoted, actual, name):
    quoted_lines = quoted.decode("utf-8", errors="replace").split("\n")
    actual_lines = actual.decode("utf-8", errors="replace").split("\n")
    for n, (a, b) in enumerate(zip(quoted_lines, actual_lines), start=1):
        if a != b:
            return f"  first difference at line {n} of the file:\n  doc:  {a!r}\n  file: {b!r}"
    return (f"  the doc's copy has {len(quoted_lines) - 1} lines, {name} has "
            f"{len(actual_lines) - 1}")


# --- links -----------------------------------------------------------------------------------

def slug(heading):
    """The anchor GitHub gives a heading."""
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", heading)  # a link's text only
    text = re.sub(r"[^\w\- ]", "", text.lower())
    return text.replace(" ", "-")


def anchors(source, page, cache):
    if page not in cache:
        found, seen = set(), collections.Counter()
        for _, line in parse(source, page)[1]:
            match = HEADING.match(line)
            if match:
                base = slug(match.group(2))
                found.add(base if seen[base] == 0 else f"{base}-{seen[base]}")
                seen[base] += 1
        cache[page] = found
    return cache[page]


def check_links(args):
    source = pathlib.Path(args.source).resolve()
    problems, checked, cache = [], 0, {}
    for page in pages(source):
        for number, line in parse(source, page)[1]:
            for match in LINK.finditer(INLINE_CODE.sub("", line)):
                target = match.group(1)
                if SCHEME.match(target) or target.startswith("//"):
                    continue
                checked += 1
                path, _, anchor = target.partition("#")
                resolved = (source / page).parent / path if path else source / page
                where = f"{page}:{number}: error: link to {target}"
                if not resolved.exists():
                    problems.append(f"{where}: {path} does not exist")
                    continue
                if anchor and resolved.suffix == ".md" and resolved.is_file():
                    relative = pathlib.Path(os.path.relpath(resolved.resolve(), source))
                    if anchor not in anchors(source, relative, cache):
                        problems.append(f"{where}: {relative} has no heading #{anchor}")
    for problem in problems:
        print(problem, file=sys.stderr)
    print(f"{checked} relative links checked, {len(problems)} broken")
    return 1 if problems else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter,
                                     epilog=__doc__.split("\n\n", 1)[1])
    mode = parser.add_mutually_exclusive_group()
    mode.add_argument("--quoted-files", action="store_true",
                      help="check the blocks marked <!-- file: PATH --> against the files")
    mode.add_argument("--links", action="store_true", help="check the relative links")
    parser.add_argument("source", help="the source tree (README.md, docs/)")
    parser.add_argument("build", nargs="?", help="the build tree (bin/tandem), to run blocks")
    parser.add_argument("--only", help="run only the blocks of FILE, or the one at FILE:LINE")
    parser.add_argument("--timeout", type=float, default=60.0, help="seconds per block (60)")
    parser.add_argument("--list", action="store_true", help="list the runnable blocks")
    parser.add_argument("--verbose", "-v", action="store_true", help="print every output")
    args = parser.parse_args()
    if args.quoted_files:
        return check_quoted_files(args)
    if args.links:
        return check_links(args)
    if not args.build:
        parser.error("running the blocks needs the build tree: run_doc_blocks.py SOURCE BUILD")
    return run_blocks(args)


if __name__ == "__main__":
    sys.exit(main())
