#!/usr/bin/env python3
"""Keep the verbatim copies of files in documentation pages equal to the files.

A page marks a copy with a line `<!-- verbatim: PATH -->` (PATH relative to the repository) followed by a
fenced code block; this script replaces the block's body with the file's text.
  docs/sync_verbatim.py docs/library.md docs/python.md           rewrite the pages
  docs/sync_verbatim.py --check docs/library.md docs/python.md   exit 1, naming the copy, if one differs
(tests/python/test_docs.py runs the check.)
"""
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]
MARK = re.compile(r"^<!-- verbatim: (\S+) -->\n(```[a-z]*)\n(.*?)^```$", re.S | re.M)


def synced(text):
    def body(m):
        src = (ROOT / m.group(1)).read_text()
        return f"<!-- verbatim: {m.group(1)} -->\n{m.group(2)}\n{src}```"
    return MARK.sub(body, text)


def main(argv):
    check = "--check" in argv
    pages = [a for a in argv if a != "--check"]
    bad = []
    for page in pages:
        p = pathlib.Path(page)
        text = p.read_text()
        if not MARK.search(text):
            bad.append(f"{page}: no verbatim copy")
            continue
        new = synced(text)
        if new != text:
            if check:
                names = [m.group(1) for m, n in zip(MARK.finditer(text), MARK.finditer(new)) if m.group(0) != n.group(0)]
                bad.append(f"{page}: the copy of {', '.join(names)} differs from the file")
            else:
                p.write_text(new)
    for b in bad:
        print(b, file=sys.stderr)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
