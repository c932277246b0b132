#!/usr/bin/env python3
"""Lists the C++ functions and files over the project's size limits.

CONTRIBUTING.md asks for no function over ~80 lines and no source file over ~400. This
finds the offenders in the files git tracks, the way clang-tidy's
readability-function-size (LineThreshold) counts a function: the line of its body's
closing brace minus the line of its opening one. It reads the sources only (no compile
database, no build), so it runs in a second on the whole tree; it does not expand macros
or follow #if branches, and counts a lambda at namespace or class scope as a function.
A lambda inside a function counts towards that function, as clang-tidy counts it.

Exit status: 0 when nothing is over a limit, 1 when something is, 2 on bad usage.
"""
import argparse
import fnmatch
import re
import subprocess
import sys
from pathlib import Path

SUFFIXES = (".cpp", ".cc", ".hpp", ".h")
QUALIFIER = re.compile(
    r"(?:\s*(?:const|noexcept|override|final|mutable|volatile|&&|&|"
    r"noexcept\s*\([^()]*(?:\([^()]*\)[^()]*)*\)|->\s*[^{};]*?))+\s*$"
)


def strip_code(text):
    """The text with comments, string and character literals and preprocessor lines
    blanked out (newlines kept, so line numbers stay)."""
    out = []
    i, n = 0, len(text)
    line_start = True
    while i < n:
        c = text[i]
        if line_start and c in " \t":
            out.append(c)
            i += 1
            continue
        if line_start and c == "#":
            # A preprocessor line, with its continuations.
            while i < n and text[i] != "\n":
                if text[i] == "\\" and i + 1 < n and text[i + 1] == "\n":
                    out.append("\n")
                    i += 2
                    continue
                i += 1
            continue
        line_start = False
        if text.startswith("//", i):
            while i < n and text[i] != "\n":
                i += 1
            continue
        if text.startswith("/*", i):
            end = text.find("*/", i + 2)
            end = n if end < 0 else end + 2
            out.append("\n" * text.count("\n", i, end))
            i = end
            continue
        raw = re.match(r'(?:u8|u|U|L)?R"([^()\\ ]{0,16})\(', text[i:i + 24])
        if raw and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            close = ")" + raw.group(1) + '"'
            end = text.find(close, i + raw.end())
            end = n if end < 0 else end + len(close)
            out.append('""' + "\n" * text.count("\n", i, end))
            i = end
            continue
        if c in "\"'":
            # A digit separator (1'000'000) is not a character literal.
            if c == "'" and i > 0 and text[i - 1].isalnum() and i + 1 < n and text[i + 1].isalnum():
                out.append(" ")
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            out.append(c + c)
            i = j + 1
            continue
        if c == "\n":
            line_start = True
        out.append(c)
        i += 1
    return "".join(out)


ACCESS = re.compile(r"^(?:(?:public|private|protected)\s*:(?!:)\s*)+")


def top_level_colons(head):
    """Positions of the single ':' outside brackets, right to left."""
    depth = 0
    for k in range(len(head) - 1, -1, -1):
        ch = head[k]
        if ch in ")]>}":
            depth += 1
        elif ch in "([<{":
            depth -= 1
        elif ch == ":" and depth == 0 and head[k - 1:k] != ":" and head[k + 1:k + 2] != ":":
            yield k


def without_init_list(head):
    """A constructor's head without its initializer list (`X::X(int a) : a_(a)`)."""
    for k in top_level_colons(head):
        before = QUALIFIER.sub("", head[:k]).rstrip()
        if before.endswith(")"):
            return before
    return head


def function_name(head):
    """The name before a function head's parameter list ("Runner::run_trial", "TEST")."""
    head = ACCESS.sub("", head)
    head = without_init_list(QUALIFIER.sub("", head).rstrip())
    head = QUALIFIER.sub("", head).rstrip()
    if not head.endswith(")"):
        return None
    depth = 0
    for k in range(len(head) - 1, -1, -1):
        if head[k] == ")":
            depth += 1
        elif head[k] == "(":
            depth -= 1
            if depth == 0:
                before = head[:k].rstrip()
                if before.endswith("]") or before == "" or before.endswith("="):
                    return "lambda"
                m = re.search(r"((?:[\w~]+::)*(?:operator\s*\S+|~?\w+))$", before)
                if not m:
                    return None
                name = m.group(1)
                if name in ("if", "for", "while", "switch", "catch", "return", "sizeof",
                            "decltype", "alignof", "static_assert", "requires"):
                    return None
                return name
    return None


def is_lambda_head(head):
    """A head ending in a lambda introducer: `= [] {`, `[&](int x) {`, `f([this] {`."""
    return re.search(r"\[[^\[\]]*\]\s*(?:\([^()]*\))?\s*(?:mutable\s*)?(?:->[^{]*)?$", head)


def in_init_list(head):
    """The head is a constructor's, inside its initializer list."""
    head = ACCESS.sub("", head)
    return any(QUALIFIER.sub("", head[:k]).rstrip().endswith(")") for k in top_level_colons(head))


def scan(text):
    """Yields (name, first_line, length) for each function body in the text."""
    code = strip_code(text)
    stack = []  # (kind, open_line, name)
    head_start = 0
    line = 1
    for i, c in enumerate(code):
        if c == "\n":
            line += 1
            continue
        in_function = any(k == "function" for k, _, _ in stack)
        if c == ";":
            if not in_function and not (stack and stack[-1][0] == "init"):
                head_start = i + 1
            continue
        if c == "{":
            if in_function:
                stack.append(("block", line, None))
                continue
            if stack and stack[-1][0] == "init":
                stack.append(("init", line, None))
                continue
            head = " ".join(code[head_start:i].split())
            prev = head[-1:]
            if (prev.isalnum() or prev in "_>") and in_init_list(head):
                stack.append(("init", line, None))  # a member's brace initializer
                continue
            name = None
            if re.search(r"\b(namespace|extern)\b", head) and "(" not in head:
                kind = "scope"
            elif re.search(r"\b(class|struct|union|enum)\b[^()]*$", ACCESS.sub("", head)):
                kind = "scope"
            else:
                name = function_name(head)
                if name is None and is_lambda_head(head):
                    name = "lambda"
                kind = "function" if name else "other"
            stack.append((kind, line, name))
            head_start = i + 1
            continue
        if c == "}":
            if not stack:
                continue
            kind, open_line, name = stack.pop()
            if kind == "function":
                yield name, open_line, line - open_line
            if kind != "init" and not any(k == "function" for k, _, _ in stack):
                head_start = i + 1
            continue


def tracked_files(root):
    out = subprocess.run(["git", "-C", str(root), "ls-files"], capture_output=True, text=True,
                         check=True).stdout.split("\n")
    return [root / p for p in out if p.endswith(SUFFIXES)]


def main():
    parser = argparse.ArgumentParser(
        description=__doc__.split("\n\n")[0],
        epilog="Example: scripts/check_sizes.py --exclude 'sim/node/*' services/ runtime/",
        formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("paths", nargs="*",
                        help="files or folders to check (default: every tracked C++ file)")
    parser.add_argument("--max-function", type=int, default=80, metavar="N",
                        help="longest function body allowed, in lines (default 80)")
    parser.add_argument("--max-file", type=int, default=400, metavar="N",
                        help="longest source file allowed, in lines (default 400)")
    parser.add_argument("--exclude", action="append", default=[], metavar="GLOB",
                        help="skip files whose path (from the repository root) matches; repeatable")
    parser.add_argument("--root", default=Path(__file__).resolve().parent.parent, type=Path,
                        help="repository root (default: this script's)")
    args = parser.parse_args()
    root = args.root.resolve()
    files = tracked_files(root)
    if args.paths:
        wanted = [(Path.cwd() / p).resolve() for p in args.paths]
        for w in wanted:
            if not w.exists():
                parser.error(f"no such file or folder: {w}")
        files = [f for f in files if any(f == w or w in f.parents for w in wanted)]
    offenders = 0
    for f in sorted(files):
        rel = f.relative_to(root).as_posix()
        if any(fnmatch.fnmatch(rel, g) for g in args.exclude):
            continue
        try:
            text = f.read_text(encoding="utf-8", errors="replace")
        except OSError as e:
            print(f"{rel}: cannot read: {e}", file=sys.stderr)
            return 2
        lines = text.count("\n")
        if f.suffix in (".cpp", ".cc") and lines > args.max_file:
            print(f"{rel}: file of {lines} lines (> {args.max_file})")
            offenders += 1
        for name, first, length in scan(text):
            if length > args.max_function:
                print(f"{rel}:{first}: {name} is {length} lines (> {args.max_function})")
                offenders += 1
    print(f"check_sizes: {offenders} over the limits", file=sys.stderr)
    return 1 if offenders else 0


if __name__ == "__main__":
    sys.exit(main())
