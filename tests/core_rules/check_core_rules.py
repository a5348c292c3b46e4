#!/usr/bin/env python3
"""Checks that C++ sources use no heap and no exception or RTTI constructs.

Usage: check_core_rules.py [--exclude DIR]... ROOT...

Scans every C/C++ source and header under each ROOT (a folder or a file) with comments,
string literals and character literals blanked out (line numbers are kept), and reports
each hit as  file:line: construct  --  source line. Exits 0 when clean, 1 when anything
was found (after printing every hit), 2 on a usage error or when no source file was found.

Flagged: the new and delete keywords (a deleted function, `= delete`, is fine), calls of
malloc / calloc / realloc / free / aligned_alloc / posix_memalign / strdup, throw, try, catch,
dynamic_cast, typeid, `using namespace std`, the allocating standard containers and helpers
(std::vector, std::string, std::function, std::map, ...) and #include of the headers that
bring them (<vector>, <string>, <iostream>, <memory>, <exception>, ...).
"""

from __future__ import annotations

import argparse
import os
import re
import sys

SOURCE_SUFFIXES = (".h", ".hh", ".hpp", ".hxx", ".h++", ".ipp", ".inl", ".tpp", ".c", ".cc", ".cpp", ".cxx", ".c++")

FORBIDDEN_HEADERS = (
    # the brief's list
    "iostream", "vector", "string", "map", "unordered_map", "functional", "memory", "list", "deque",
    "set", "thread", "mutex", "exception", "stdexcept", "fstream", "sstream",
    # and their close relatives
    "unordered_set", "forward_list", "istream", "ostream", "iomanip", "regex", "future",
    "condition_variable", "shared_mutex", "any", "memory_resource", "typeinfo", "strstream",
    "syncstream", "stacktrace",
)

FORBIDDEN_STD_NAMES = (
    "vector", "string", "wstring", "u8string", "u16string", "u32string", "basic_string",
    "function", "map", "multimap", "unordered_map", "unordered_multimap", "set", "multiset",
    "unordered_set", "unordered_multiset", "list", "forward_list", "deque", "queue", "priority_queue",
    "stack", "shared_ptr", "unique_ptr", "weak_ptr", "make_unique", "make_shared", "allocate_shared",
    "allocator", "any", "ostream", "istream", "iostream", "stringstream", "ostringstream",
    "istringstream", "fstream", "ofstream", "ifstream", "cout", "cerr", "clog", "cin", "endl",
    "thread", "jthread", "mutex", "exception", "exception_ptr", "runtime_error", "logic_error",
    "bad_alloc", "to_string",
)

# (label, compiled pattern); every pattern runs on one blanked line.
RULES: list[tuple[str, re.Pattern[str]]] = [
    ("new", re.compile(r"\bnew\b")),
    ("delete", re.compile(r"\bdelete\b")),  # `= delete` is skipped in find_hits
    ("malloc/calloc/realloc/free call",
     re.compile(r"(?<![\w.>])(?:::\s*)?(?:std\s*::\s*)?\b(malloc|calloc|realloc|free|aligned_alloc|posix_memalign|strdup)\s*\(")),
    ("throw", re.compile(r"\bthrow\b")),
    ("try", re.compile(r"\btry\b")),
    ("catch", re.compile(r"\bcatch\b")),
    ("dynamic_cast", re.compile(r"\bdynamic_cast\b")),
    ("typeid", re.compile(r"\btypeid\b")),
    ("using namespace std", re.compile(r"\busing\s+namespace\s+std\b")),
    ("std:: heap or stream name",
     re.compile(r"\bstd\s*::\s*(?:pmr\s*::\s*)?(" + "|".join(FORBIDDEN_STD_NAMES) + r")\b")),
    ("#include of a forbidden header",
     re.compile(r"^\s*#\s*include\s*<\s*(" + "|".join(FORBIDDEN_HEADERS) + r")\s*>")),
]

def blank_comments_and_literals(text: str) -> str:
    """Returns `text` with comments and string/character literals replaced by spaces.

    Newlines are kept, so line numbers stay valid. Handles // and /* */ comments (and
    backslash-continued // comments), ordinary and prefixed string and character literals
    with escapes, raw strings R"delim(...)delim", and C++14 digit separators (1'000).
    The quotes of a blanked literal are kept, so `"..."` stays a token.
    """
    out: list[str] = []
    i = 0
    n = len(text)

    def blank(segment: str) -> str:
        return "".join(c if c == "\n" else " " for c in segment)

    while i < n:
        c = text[i]
        nxt = text[i + 1] if i + 1 < n else ""
        if c == "/" and nxt == "/":
            j = i + 2
            while j < n:
                if text[j] == "\n":
                    # a backslash just before the newline continues the comment
                    k = j - 1
                    if k >= 0 and text[k] == "\\":
                        j += 1
                        continue
                    break
                j += 1
            out.append(blank(text[i:j]))
            i = j
        elif c == "/" and nxt == "*":
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(blank(text[i:j]))
            i = j
        elif c.isalpha() or c == "_":
            j = i
            while j < n and (text[j].isalnum() or text[j] == "_"):
                j += 1
            word = text[i:j]
            if j < n and text[j] == '"' and word in ("R", "u8R", "uR", "UR", "LR"):
                m = re.compile(r'"([^()\\\s]{0,16})\(').match(text, j)
                if m:
                    end_marker = ")" + m.group(1) + '"'
                    k = text.find(end_marker, m.end())
                    k = n if k < 0 else k + len(end_marker)
                    out.append(word + '"' + blank(text[j + 1:k - 1]) + '"')
                    i = k
                    continue
            if j < n and text[j] in "\"'" and word in ("u8", "u", "U", "L"):
                out.append(word)
                i = j
                continue
            out.append(word)
            i = j
        elif c.isdigit() or (c == "." and nxt.isdigit()):
            # a pp-number: digits, letters, dots, digit separators, exponent signs
            j = i + 1
            while j < n:
                d = text[j]
                if d.isalnum() or d in "._":
                    j += 1
                elif d == "'" and j + 1 < n and text[j + 1].isalnum():
                    j += 1
                elif d in "+-" and text[j - 1] in "eEpP":
                    j += 1
                else:
                    break
            out.append(text[i:j])
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(c + blank(text[i + 1:j - 1]) + (c if j - 1 > i else ""))
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


INCLUDE_NAME_RE = re.compile(r"^(\s*#\s*include\s*)(<[^>]*>)")


def find_hits(blanked: str) -> list[tuple[int, str]]:
    hits: list[tuple[int, str]] = []
    all_lines = blanked.split("\n")
    for lineno, line in enumerate(all_lines, start=1):
        # The header name of an #include is checked by the include rule only (<new> is no `new`).
        keyword_line = INCLUDE_NAME_RE.sub(lambda m: m.group(1) + " " * len(m.group(2)), line)
        for label, pattern in RULES:
            if not label.startswith("#include"):
                line_for_rule = keyword_line
            else:
                line_for_rule = line
            if label == "delete":
                for m in pattern.finditer(line_for_rule):
                    before = line_for_rule[:m.start()].rstrip()
                    if not before:  # `= delete` split over lines: look at the previous lines
                        prev = "\n".join(all_lines[:lineno - 1]).rstrip()
                        before = prev[-1:] if prev else ""
                    if before.endswith("="):
                        continue  # a deleted function
                    hits.append((lineno, "delete"))
                continue
            m = pattern.search(line_for_rule)
            if m:
                detail = label
                if m.groups() and m.group(1):
                    if label.startswith("std::"):
                        detail = "std::" + m.group(1)
                    elif label.startswith("#include"):
                        detail = "#include <" + m.group(1) + ">"
                    else:
                        detail = m.group(1) + "()"
                hits.append((lineno, detail))
    return hits


def source_files(root: str, excludes: list[str]) -> list[str]:
    if os.path.isfile(root):
        return [root]
    found = []
    for dirpath, dirnames, filenames in os.walk(root):
        dirnames[:] = sorted(d for d in dirnames if os.path.abspath(os.path.join(dirpath, d)) not in excludes)
        for name in sorted(filenames):
            if name.endswith(SOURCE_SUFFIXES):
                found.append(os.path.join(dirpath, name))
    return found


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("roots", nargs="+", help="folders or files to scan")
    parser.add_argument("--exclude", action="append", default=[], help="a folder to skip (repeatable)")
    args = parser.parse_args(argv)
    excludes = [os.path.abspath(e) for e in args.exclude]

    files: list[str] = []
    for root in args.roots:
        if not os.path.exists(root):
            print(f"check_core_rules: {root}: no such file or folder", file=sys.stderr)
            return 2
        files.extend(source_files(root, excludes))
    if not files:
        print("check_core_rules: no C/C++ source found under " + ", ".join(args.roots), file=sys.stderr)
        return 2

    total = 0
    for path in files:
        with open(path, encoding="utf-8", errors="replace") as f:
            text = f.read()
        lines = text.split("\n")
        for lineno, what in find_hits(blank_comments_and_literals(text)):
            total += 1
            print(f"{path}:{lineno}: {what}  --  {lines[lineno - 1].strip()}")
    if total:
        print(f"check_core_rules: {total} forbidden construct(s) in {len(files)} file(s)", file=sys.stderr)
        return 1
    print(f"check_core_rules: {len(files)} file(s) clean")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except BrokenPipeError:  # e.g. piped into head
        sys.exit(1)
