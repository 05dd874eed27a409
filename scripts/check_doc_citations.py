#!/usr/bin/python3
"""Checks that the repository's citations of its documents point at something that exists.

Scans every source and docs file of the repository (*.cpp, *.hpp, *.h, *.py, *.sh, *.md,
CMakeLists.txt, *.cmake, and *.yaml under models/; build*/, .git and this script itself
are skipped) for:

  - a docs/ path (`docs/model.md`, `docs/sensitivity/ishigami-sobol_y.png`, `docs/`): the
    file or directory must exist;
  - a section of the design document: `docs/design.md section N`, `design.md section N`,
    `design.md sections 7 to 9` (every number named), and `docs/design.md, "Title"`: the
    number must be one of docs/design.md's `## N. Title` headings, the title one of its
    headings;
  - a titled part of another document, `docs/<name>.md, "Title"` (or without the comma): a
    heading of that file, or a bold lead-in (`**Title ...**`), must start with the title;
  - a leftover `docs/design.md section N` (or `docs/design.md section N`): the starting specification is
    not in the repository, so every such citation is broken (cite docs/design.md section N,
    which keeps DESIGN's numbering);
  - in docs/*.md and README.md, every markdown link or image `[text](path)` whose target is
    a relative path: the file must exist, relative to the document.

Exit status 0 when every citation resolves (the count checked is printed), 1 otherwise,
with one line per broken citation, `FILE:LINE: ...`. Standard library only; runs in well
under a second.

Usage: scripts/check_doc_citations.py [--root DIR] [--mentions]
  --root DIR   the repository to check (default: the one this script is in)
  --mentions   also list every bare mention of DESIGN without a section number (these are
               counted, not checked: "DESIGN's rule", "(DESIGN)")
"""

import argparse
import os
import re
import sys
from pathlib import Path

SOURCE_SUFFIXES = (".cpp", ".hpp", ".h", ".py", ".sh", ".md", ".cmake")

# Separators that may sit between the words of one citation: spaces, line breaks and the
# comment leaders of a comment continued on the next line (//, ///, #, *).
GAP = r"(?:[ \t]|\n[ \t]*(?://+|#+|\*+)?[ \t]*)+"
# One section number list: "4", "2 and 16", "7 to 9", "8/9", "11, 14", "3-5".
NUMBERS = r"\d+(?:" + GAP + r"?(?:,|and|or|to|/|-)" + GAP + r"?\d+)*"

# Each pattern starts with its literal (lookbehinds after it), so that the regex engine can
# search for the literal: a leading lookbehind made every pattern about 30 times slower.
# "design.md" alone or as "docs/design.md", not as a part of another path.
DESIGN_MD = r"design\.md(?:(?<=docs/design\.md)|(?<![\w/.-]design\.md))"
DOCS_PATH = re.compile(r"docs/(?<![\w./-]docs/)[\w./-]*")
DESIGN_SECTION = re.compile(DESIGN_MD + r",?" + GAP + r"sections?" + GAP + "(" + NUMBERS + ")")
DESIGN_TITLE = re.compile(DESIGN_MD + r",?" + GAP + r"\"([^\"\n]+)\"")
DOC_TITLE = re.compile(r"(docs/(?<![\w./-]docs/)[\w./-]+\.md),?" + GAP + r"\"([^\"\n]+)\"")
OLD_DESIGN_SECTION = re.compile(r"DESIGN(?<!\wDESIGN)(?:\.md)?,?" + GAP + r"sections?" + GAP + "(" + NUMBERS + ")")
OLD_DESIGN_MENTION = re.compile(r"DESIGN(?<!\wDESIGN)\b")
MD_LINK = re.compile(r"!?\[[^\]\n]*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
FENCE = re.compile(r"^(```|~~~).*?^\1[^\n]*$", re.M | re.S)
INLINE_CODE = re.compile(r"`[^`\n]*`")
HEADING = re.compile(r"^#{1,6}[ \t]+(.+?)[ \t]*#*[ \t]*$", re.M)
SECTION_HEADING = re.compile(r"^##[ \t]+(\d+)\.[ \t]+(.+?)[ \t]*$", re.M)
BOLD_LEAD = re.compile(r"\*\*([^*\n]+)\*\*")


def scanned(root):
    """The files to scan, as paths relative to root, in a stable order."""
    out = []
    for dirpath, dirnames, filenames in os.walk(root):
        rel_dir = os.path.relpath(dirpath, root)
        dirnames[:] = sorted(d for d in dirnames if d != ".git" and not d.startswith("build"))
        for name in sorted(filenames):
            rel = os.path.normpath(os.path.join(rel_dir, name))
            top = rel.split(os.sep, 1)[0]
            if (name.endswith(SOURCE_SUFFIXES) or name == "CMakeLists.txt"
                    or (top == "models" and name.endswith(".yaml"))):
                out.append(rel)
    return out


def line_of(text, offset, starts):
    """1-based line of a character offset, from the sorted line start offsets."""
    lo, hi = 0, len(starts)
    while lo + 1 < hi:
        mid = (lo + hi) // 2
        if starts[mid] <= offset:
            lo = mid
        else:
            hi = mid
    return lo + 1


def numbers_in(text):
    """The section numbers a number list names; "7 to 9" and "3-5" name every one between."""
    tokens = re.findall(r"\d+|to|-", text)
    out, i = [], 0
    while i < len(tokens):
        if tokens[i].isdigit():
            if i + 2 < len(tokens) and tokens[i + 1] in ("to", "-") and tokens[i + 2].isdigit():
                lo, hi = int(tokens[i]), int(tokens[i + 2])
                out.extend(range(lo, hi + 1) if hi >= lo and hi - lo < 100 else (lo, hi))
                i += 3
                continue
            out.append(int(tokens[i]))
        i += 1
    return out


def normal(title):
    return " ".join(title.replace("`", "").split()).casefold()


class Docs:
    """What the docs/ tree holds: files, and the headings of its markdown files."""

    def __init__(self, root):
        self.root = root
        self._titles = {}

    def exists(self, rel):
        return (self.root / rel).exists()

    def titles(self, rel):
        """(headings, bold lead-ins) of a markdown file, normalised; None if it is missing."""
        if rel not in self._titles:
            path = self.root / rel
            if not path.is_file():
                self._titles[rel] = None
            else:
                text = FENCE.sub("", path.read_text(encoding="utf-8", errors="replace"))
                heads = [normal(h) for h in HEADING.findall(text)]
                bold = [normal(b) for b in BOLD_LEAD.findall(text)]
                self._titles[rel] = (heads, bold)
        return self._titles[rel]

    def design_sections(self):
        path = self.root / "docs" / "design.md"
        if not path.is_file():
            return None
        text = FENCE.sub("", path.read_text(encoding="utf-8", errors="replace"))
        return {int(n): t for n, t in SECTION_HEADING.findall(text)}


def starts_with_words(text, prefix):
    return text.startswith(prefix) and (len(text) == len(prefix) or not text[len(prefix)].isalnum())


def check(root, list_mentions):
    docs = Docs(root)
    sections = docs.design_sections()
    problems, mentions = [], []
    checked = 0

    def report(rel, text, starts, offset, message):
        problems.append((rel, line_of(text, offset, starts), message))

    this = Path(__file__).resolve()
    for rel in scanned(root):
        if root / rel == this:
            continue  # its own text is made of patterns and examples
        try:
            text = (root / rel).read_text(encoding="utf-8", errors="replace")
        except OSError as e:
            problems.append((rel, 0, "cannot read: %s" % e.strerror))
            continue
        starts = [0] + [m.end() for m in re.finditer(r"\n", text)]
        in_docs = rel.split(os.sep, 1)[0] == "docs"

        for m in DOCS_PATH.finditer(text):
            target = m.group(0).rstrip(".-/") if m.group(0) != "docs/" else "docs"
            checked += 1
            if not docs.exists(target):
                report(rel, text, starts, m.start(), "cites %s, which does not exist" % target)

        for m in DESIGN_SECTION.finditer(text):
            for n in numbers_in(m.group(1)):
                checked += 1
                if sections is None:
                    report(rel, text, starts, m.start(), "cites design.md section %d; docs/design.md does not exist" % n)
                elif n not in sections:
                    report(rel, text, starts, m.start(),
                           "cites design.md section %d; docs/design.md has sections %s" % (n, ", ".join(map(str, sorted(sections)))))

        for m in DESIGN_TITLE.finditer(text):
            checked += 1
            titles = docs.titles("docs/design.md")
            wanted = normal(m.group(1))
            known = [] if titles is None else titles[0]
            if not any(h == wanted or re.sub(r"^\d+\.\s*", "", h) == wanted for h in known):
                report(rel, text, starts, m.start(), "cites docs/design.md, \"%s\": no such heading" % m.group(1))

        for m in DOC_TITLE.finditer(text):
            target, title = m.group(1), m.group(2)
            if target == "docs/design.md":
                continue  # checked above, against whole headings
            checked += 1
            titles = docs.titles(target)
            if titles is None:
                continue  # already reported as a missing file
            wanted = normal(title)
            heads, bold = titles
            if not any(starts_with_words(h, wanted) for h in heads + bold):
                report(rel, text, starts, m.start(),
                       "cites %s, \"%s\": no heading or bold lead-in starts so" % (target, title))

        for m in OLD_DESIGN_SECTION.finditer(text):
            for n in numbers_in(m.group(1)):
                checked += 1
                report(rel, text, starts, m.start(),
                       "cites docs/design.md section %d; DESIGN.md is not in the repository (cite docs/design.md section %d)" % (n, n))
        old = {m.start() for m in OLD_DESIGN_SECTION.finditer(text)}
        for m in OLD_DESIGN_MENTION.finditer(text):
            if m.start() not in old:
                mentions.append((rel, line_of(text, m.start(), starts)))

        if in_docs and rel.endswith(".md") or rel == "README.md":
            prose = INLINE_CODE.sub("", FENCE.sub(lambda f: "\n" * f.group(0).count("\n"), text))
            prose_starts = [0] + [x.end() for x in re.finditer(r"\n", prose)]
            for m in MD_LINK.finditer(prose):
                target = m.group(1)
                if re.match(r"^[a-zA-Z][a-zA-Z0-9+.-]*:", target) or target.startswith("#"):
                    continue  # a URL, or an anchor in the same page
                path = target.split("#", 1)[0].split("?", 1)[0]
                if not path or path.startswith("/"):
                    continue
                checked += 1
                resolved = os.path.normpath(os.path.join(os.path.dirname(rel), path))
                if not (root / resolved).exists():
                    problems.append((rel, line_of(prose, m.start(), prose_starts),
                                     "links to %s (%s), which does not exist" % (target, resolved)))

    return checked, problems, mentions


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--root", type=Path, default=Path(__file__).resolve().parent.parent)
    parser.add_argument("--mentions", action="store_true")
    args = parser.parse_args()
    root = args.root.resolve()
    checked, problems, mentions = check(root, args.mentions)
    for rel, line, message in sorted(problems, key=lambda p: (p[0], p[1])):
        print("%s:%d: %s" % (rel, line, message))
    if args.mentions:
        for rel, line in mentions:
            print("%s:%d: mentions DESIGN without a section number (not checked)" % (rel, line))
    note = ""
    if mentions:
        note = "; %d mention%s of DESIGN without a section number not checked (--mentions lists them)" % (
            len(mentions), "" if len(mentions) == 1 else "s")
    if problems:
        print("check_doc_citations: %d of %d citations broken%s" % (len(problems), checked, note))
        return 1
    print("check_doc_citations: %d citations checked, none broken%s" % (checked, note))
    return 0


if __name__ == "__main__":
    sys.exit(main())
