#!/usr/bin/env python3
"""Report C++ functions longer than a limit (default 100 lines, the project's rule).

Usage: function_lengths.py [--limit N] [--list] PATH...

Each PATH is a source file or a folder searched for .cpp/.hpp/.h files. A function's length is
the number of lines from its opening brace to its closing brace. Lambdas and local classes count
towards the function that holds them. Exit 1 when a function is over the limit (each one printed
as file:line: name: N lines), 0 otherwise; --list prints every function with its length.

The scan is lexical, not a C++ parser: comments, string and character literals and preprocessor
lines are blanked first, then braces are matched. A brace opens a function body when it is at
namespace or class scope and the text since the previous declaration holds a parameter list and
is not an initialiser (`= {`, `({`).
"""
import argparse
import os
import re
import sys

SOURCE_SUFFIXES = (".cpp", ".hpp", ".h", ".cc")
SCOPE_KEYWORDS = re.compile(r"\b(namespace|class|struct|union|enum)\b|\bextern\s*$")
NAME = re.compile(r"([~\w:<>]+(?:\s*operator\s*\S+)?)\s*\($")


def blank_literals(text):
    """Comments, literals and preprocessor lines replaced by spaces; newlines kept."""
    out = []
    i, n = 0, len(text)
    at_line_start = True
    while i < n:
        c = text[i]
        if at_line_start and c == "#":
            end = i
            while end < n and (text[end] != "\n" or text[end - 1] == "\\"):
                end += 1
            out.append(re.sub(r"[^\n]", " ", text[i:end]))
            i = end
            continue
        if c == "\n":
            at_line_start = True
            out.append(c)
            i += 1
            continue
        if not c.isspace():
            at_line_start = False
        if text.startswith("//", i):
            end = text.find("\n", i)
            end = n if end < 0 else end
            out.append(" " * (end - i))
            i = end
        elif text.startswith("/*", i):
            end = text.find("*/", i + 2)
            end = n if end < 0 else end + 2
            out.append(re.sub(r"[^\n]", " ", text[i:end]))
            i = end
        elif c == "R" and text.startswith('R"', i) and not (i > 0 and (text[i - 1].isalnum() or text[i - 1] == "_")):
            open_paren = text.find("(", i + 2)
            delimiter = text[i + 2:open_paren]
            end = text.find(")" + delimiter + '"', open_paren)
            end = n if end < 0 else end + len(delimiter) + 2
            out.append(re.sub(r"[^\n]", " ", text[i:end]))
            i = end
        elif c in "\"'" and not (c == "'" and i > 0 and text[i - 1].isalnum()):
            end = i + 1
            while end < n and text[end] != c and text[end] != "\n":
                end += 2 if text[end] == "\\" else 1
            end = min(end + 1, n)
            out.append(" " * (end - i))
            i = end
        else:
            out.append(c)
            i += 1
    return "".join(out)


def classify(head):
    """'scope', 'function' or 'other' for a brace whose preceding declaration text is head."""
    stripped = head.strip()
    if SCOPE_KEYWORDS.search(stripped.split("(")[0]):
        return "scope"
    if "(" not in stripped or stripped.endswith(("=", "(", ",", "return")):
        return "other"
    return "function"


def function_name(head):
    paren = head.find("(")
    match = NAME.search(head[: paren + 1].rstrip())
    return match.group(1) if match else head.strip().split("\n")[0][:60]


def functions(text):
    """(line, name, length) of every function body in the blanked text."""
    stack = []  # (kind, line, name)
    found = []
    head_start = 0
    line = 1
    for i, c in enumerate(text):
        if c == "\n":
            line += 1
        elif c == "{":
            in_function = any(kind != "scope" for kind, _, _ in stack)
            head = text[head_start:i]
            kind = "other" if in_function else classify(head)
            stack.append((kind, line, function_name(head) if kind == "function" else ""))
            head_start = i + 1
        elif c == "}":
            if stack:
                kind, start, name = stack.pop()
                if kind == "function":
                    found.append((start, name, line - start + 1))
            head_start = i + 1
        elif c == ";":
            head_start = i + 1
    return found


def source_files(paths):
    for path in paths:
        if os.path.isfile(path):
            yield path
            continue
        for folder, _, names in sorted(os.walk(path)):
            for name in sorted(names):
                if name.endswith(SOURCE_SUFFIXES):
                    yield os.path.join(folder, name)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--limit", type=int, default=100)
    parser.add_argument("--list", action="store_true")
    parser.add_argument("paths", nargs="+")
    args = parser.parse_args()
    over = 0
    for path in source_files(args.paths):
        with open(path, encoding="utf-8") as source:
            text = blank_literals(source.read())
        for line, name, length in functions(text):
            if args.list or length > args.limit:
                print(f"{path}:{line}: {name}: {length} lines")
            over += length > args.limit
    if over:
        print(f"{over} function(s) over {args.limit} lines", file=sys.stderr)
    return 1 if over else 0


if __name__ == "__main__":
    sys.exit(main())
