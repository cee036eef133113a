#!/usr/bin/env python3
"""Fails when docs/blocks.md is not what `tandem blocks --markdown` prints, that is, when a
built-in block type was added or changed without regenerating the block reference.

Usage: check_blocks_doc.py TANDEM SOURCE_DIR
"""

import difflib
import pathlib
import subprocess
import sys

REGENERATE = "build/bin/tandem blocks --markdown > docs/blocks.md"


def main() -> int:
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    tandem, source = sys.argv[1], pathlib.Path(sys.argv[2])
    generated = subprocess.run([tandem, "blocks", "--markdown"], check=True,
                               capture_output=True, text=True).stdout
    path = source / "docs" / "blocks.md"
    if not path.exists():
        print(f"{path} is missing; generate it with:\n  {REGENERATE}", file=sys.stderr)
        return 1
    committed = path.read_text(encoding="utf-8")
    if committed == generated:
        print(f"{path} is up to date")
        return 0
    diff = list(difflib.unified_diff(committed.splitlines(keepends=True),
                                     generated.splitlines(keepends=True),
                                     "docs/blocks.md", "tandem blocks --markdown"))
    sys.stderr.writelines(diff[:80])
    if len(diff) > 80:
        print(f"... ({len(diff) - 80} more diff lines)", file=sys.stderr)
    print(f"\ndocs/blocks.md is out of date with the block registry; regenerate it with:\n"
          f"  {REGENERATE}", file=sys.stderr)
    return 1


if __name__ == "__main__":
    sys.exit(main())
