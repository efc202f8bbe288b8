#!/usr/bin/env python3
"""Lists the functions of src/ and render/ longer than a limit (default 100 lines), longest first.

A brace-counting pass over each .cpp/.hpp with comments, strings and character literals blanked:
a function body is a `{` at namespace or class depth whose preceding text ends like a
signature (`)`, `) const`, `noexcept`, `override`, a trailing return type, or a constructor's
member-initialiser list). Lambdas and blocks inside a body count toward that body. A function
preceded within 3 lines by a comment containing "one piece" is marked as explained.

  python3 tests/bench/function_lengths.py [--limit N] [ROOT]
"""
import argparse
import pathlib
import re
import sys

SIGNATURE_END = re.compile(
    r"(\)\s*(const|noexcept|override|final|mutable|\s)*(->\s*[\w:<>,\s*&]+)?\s*$)"
    r"|(\)\s*:\s*[\s\S]*\)\s*$)|(\}\s*$)")
CONTROL = re.compile(r"\b(if|for|while|switch|catch|do|else|return|sizeof|decltype)\s*\($")


def blank(text):
    """Comments, strings and char literals replaced by spaces (newlines kept)."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = text.find(")" + m.group(1) + '"', i) if m else -1
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c in "\"'" and not (c == "'" and i > 0 and text[i - 1].isalnum()):
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(" " * (j + 1 - i))
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def functions(path):
    raw = path.read_text(encoding="utf-8", errors="replace")
    text = blank(raw)
    raw_lines = raw.split("\n")
    found = []
    stack = []  # (kind, start offset, name) per open brace
    last_stmt_end = 0
    for i, c in enumerate(text):
        if c in ";":
            last_stmt_end = i + 1
        elif c == "{":
            head = "\n".join(l for l in text[last_stmt_end:i].split("\n")
                             if not l.strip().startswith("#"))  # preprocessor lines
            in_body = any(k == "fn" for k, _, _ in stack)
            kind = "block"
            name = ""
            if not in_body:
                h = head.strip()
                h_last = h.split("\n")[-1].strip() if h else ""
                if (re.search(r"\b(namespace|class|struct|union|enum)\b[^()]*$", h)
                        or h.endswith("=") or h.endswith("extern \"C\"")):
                    kind = "scope"
                elif SIGNATURE_END.search(h) and not CONTROL.search(h_last) and "(" in h:
                    kind = "fn"
                    m = re.search(r"([~\w:]+(?:<[^<>]*>)?|operator\s*[^\s(]+)\s*\([^()]*(\([^()]*\)[^()]*)*\)",
                                  h)
                    name = m.group(1) if m else h.split("(")[0].split()[-1]
                else:
                    kind = "scope"
            stack.append((kind, i, name))
            last_stmt_end = i + 1
        elif c == "}":
            if stack:
                kind, start, name = stack.pop()
                if kind == "fn" and not any(k == "fn" for k, _, _ in stack):
                    first = text.count("\n", 0, start) + 1
                    last = text.count("\n", 0, i) + 1
                    comment = "\n".join(raw_lines[max(0, first - 5):first])
                    found.append((last - first + 1, first, name, "one piece" in comment))
            last_stmt_end = i + 1
    return found


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--limit", type=int, default=100)
    ap.add_argument("root", nargs="?", default=str(pathlib.Path(__file__).resolve().parents[2]))
    a = ap.parse_args()
    root = pathlib.Path(a.root)
    rows = []
    for sub in ("src", "render"):
        for p in sorted((root / sub).rglob("*")):
            if p.suffix in (".cpp", ".hpp") and p.is_file():
                for n, line, name, explained in functions(p):
                    if n > a.limit:
                        rows.append((n, f"{p.relative_to(root)}:{line}", name, explained))
    rows.sort(key=lambda r: (-r[0], r[1]))
    for n, where, name, explained in rows:
        print(f"{n:5d}  {where}  {name}{'  (commented: one piece)' if explained else ''}")
    print(f"{len(rows)} functions over {a.limit} lines "
          f"({sum(1 for r in rows if not r[3])} without a one-piece comment)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
