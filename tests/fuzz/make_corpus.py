#!/usr/bin/env python3
"""Collects the seed corpus of fuzz_diagram: every file under diagrams/, and the diagram texts
written in the error tests (tests/test_*.cpp: raw string literals R"(...)" and runs of adjacent
"..." literals that read as a diagram). Usage: make_corpus.py SOURCE_DIR OUT_DIR

Writes OUT_DIR/seeds/ (one file per distinct text, named by its SHA-1, so rerunning is
idempotent) and OUT_DIR/work/, a fresh copy of diagrams/ that the fuzzer runs in: the text is
named fuzz.yaml there, so the seeds' `extends:` and subsystem `file:` references resolve.
"""

import hashlib
import pathlib
import re
import shutil
import sys

# The tests whose diagram texts are seeds: the error tests first, then every other test that
# writes diagrams inline (more shapes of valid diagrams to mutate).
ERROR_TESTS = ["test_diagram_errors.cpp", "test_hostile_input.cpp"]

RAW = re.compile(r'R"([^(\s]{0,16})\((.*?)\)\1"', re.S)
# A run of "..." literals separated only by whitespace (C++ concatenates them).
PLAIN = re.compile(r'"((?:[^"\\\n]|\\.)*)"(?:\s*"((?:[^"\\\n]|\\.)*)")*')
PIECE = re.compile(r'"((?:[^"\\\n]|\\.)*)"')
ESCAPES = {"n": "\n", "t": "\t", "r": "\r", '"': '"', "'": "'", "\\": "\\", "0": "\0"}


def unescape(body: str) -> bytes:
    out = bytearray()
    i = 0
    while i < len(body):
        ch = body[i]
        if ch != "\\":
            out += ch.encode()
            i += 1
            continue
        nxt = body[i + 1]
        if nxt == "x":
            digits = re.match(r"[0-9a-fA-F]+", body[i + 2:]).group(0)
            out.append(int(digits, 16) & 0xFF)
            i += 2 + len(digits)
        else:
            out += ESCAPES.get(nxt, nxt).encode()
            i += 2
    return bytes(out)


def looks_like_diagram(text: bytes) -> bool:
    return b":" in text and (b"\n" in text or b"{" in text)


def texts_of(source: str):
    for match in RAW.finditer(source):
        yield match.group(2).encode()
    without_raw = RAW.sub('""', source)
    for match in PLAIN.finditer(without_raw):
        yield b"".join(unescape(piece) for piece in PIECE.findall(match.group(0)))


def main() -> int:
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    source_dir = pathlib.Path(sys.argv[1])
    out_dir = pathlib.Path(sys.argv[2])
    seeds = out_dir / "seeds"
    seeds.mkdir(parents=True, exist_ok=True)

    texts = []
    diagrams = source_dir / "diagrams"
    texts += [path.read_bytes() for path in sorted(diagrams.rglob("*")) if path.is_file()]
    tests = source_dir / "tests"
    names = ERROR_TESTS + sorted(
        p.name for p in tests.glob("test_*.cpp") if p.name not in ERROR_TESTS)
    for name in names:
        for text in texts_of((tests / name).read_text(encoding="utf-8")):
            if looks_like_diagram(text):
                texts.append(text)

    written = 0
    for text in dict.fromkeys(texts):  # distinct, in order
        path = seeds / hashlib.sha1(text).hexdigest()
        if not path.exists():
            path.write_bytes(text)
            written += 1

    work = out_dir / "work"
    if work.exists():
        shutil.rmtree(work)
    shutil.copytree(diagrams, work)
    print(f"fuzz corpus: {len(set(texts))} seeds in {seeds} ({written} new); diagrams in {work}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
