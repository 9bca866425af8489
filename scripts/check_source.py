#!/usr/bin/env python3
"""The repository's source rules (issue 20), on the files git tracks. Exits 1 on any breach.

- No function longer than MAX_LINES (80) lines in core/, api/, server/ or import/, counted from the
  first line of its signature to its closing brace. Lambdas count with the function that
  holds them; a class's inline member functions count on their own.
- No citation of the shared specs outside the repository (../shared/spec: a clone does not
  have them; the repository's own statement is docs/physics.md and docs/service.md). Test data
  under ../shared/data is fine.
- No committed binary: an object file, archive, executable or shared library (by name or by
  magic number), or any other file with a NUL byte in its first 8 KiB.

The files are those git tracks; in a tree without git (an exported checkout), every file
that .gitignore does not exclude.

Usage: scripts/check_source.py [--list N] [--root DIR]
  --list N   also print every function over N lines (default: only the breaches)
Standard library only.
"""
import argparse
import fnmatch
import os
import re
import subprocess
import sys

MAX_LINES = 80
FUNCTION_DIRS = ("core/", "api/", "server/", "import/")
SOURCE_EXT = (".cpp", ".hpp", ".h", ".cc")
SPEC_CITATION = re.compile(r"shared/spec")
BINARY_NAMES = re.compile(r"(^|/)(a\.out|.*\.(o|obj|a|so|so\.\d+|dylib|exe|dll|lib|pyc|class))$")
BINARY_MAGIC = (b"\x7fELF", b"MZ", b"!<arch>", b"\xcf\xfa\xed\xfe", b"\xce\xfa\xed\xfe", b"\xca\xfe\xba\xbe")


def ignored(rel, is_dir, patterns):
    """Whether .gitignore's patterns (the plain forms this repository uses) ignore rel."""
    name = rel.rsplit("/", 1)[-1]
    for p in patterns:
        dir_only = p.endswith("/")
        p = p.rstrip("/")
        if dir_only and not is_dir:
            continue
        if p.startswith("/") or "/" in p:
            if fnmatch.fnmatchcase(rel, p.lstrip("/")):
                return True
        elif fnmatch.fnmatchcase(name, p):
            return True
    return False


def tracked_files(root):
    """The files git tracks; without git (an exported tree), every file .gitignore keeps."""
    try:
        out = subprocess.run(["git", "-C", root, "ls-files", "-z"], check=True, capture_output=True).stdout
        return [p for p in out.decode("utf-8", "replace").split("\0") if p]
    except (OSError, subprocess.CalledProcessError):
        pass
    patterns = [".git/"]
    gitignore = os.path.join(root, ".gitignore")
    if os.path.isfile(gitignore):
        with open(gitignore, encoding="utf-8") as f:
            patterns += [l.strip() for l in f if l.strip() and not l.startswith(("#", "!"))]
    files = []
    for top, dirs, names in os.walk(root):
        rel_top = os.path.relpath(top, root).replace(os.sep, "/")
        rel = (lambda n: n) if rel_top == "." else (lambda n: rel_top + "/" + n)
        dirs[:] = sorted(d for d in dirs if not ignored(rel(d), True, patterns))
        files += [rel(n) for n in sorted(names) if not ignored(rel(n), False, patterns)]
    return files


def strip_code(text):
    """The text with comments, string and character literals blanked (newlines kept)."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        nxt = text[i + 1] if i + 1 < n else ""
        if c == "/" and nxt == "/":
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif c == "/" and nxt == "*":
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c == "R" and nxt == '"' and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            m = re.match(r'R"([^()\\ \t\n]{0,16})\(', text[i:])
            if not m:
                out.append(c)
                i += 1
                continue
            end = text.find(")" + m.group(1) + '"', i + m.end())
            end = n if end < 0 else end + len(m.group(1)) + 2
            out.append('""' + re.sub(r"[^\n]", " ", text[i + 2:end]))
            i = end
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(c + " " * max(0, j - i - 2) + (c if j - i >= 2 else ""))
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


CONTROL = re.compile(r"\b(if|for|while|switch|catch|do|else|try)\s*(\(|$|\{)")
NAME = re.compile(r"([A-Za-z_~][\w:~<>,\s]*?(?:operator\s*[^\s(]+)?)\s*\(")


def functions(text):
    """(name, first_line, last_line) of every function body outside another function."""
    code = strip_code(text)
    stack = []         # kinds of the open blocks: 'scope' (namespace, class, enum), 'function', 'other'
    header_start = 0   # where the text before the next '{' starts (after the last ; { or })
    found = []
    line = 1
    starts = []        # for each open block: (kind, name, first line)
    for i, ch in enumerate(code):
        if ch == "\n":
            line += 1
        elif ch == "{":
            header = code[header_start:i]
            in_function = any(k == "function" for k in stack)
            kind = "other"
            name = ""
            if not in_function:
                h = " ".join(header.split())
                if re.search(r"\b(namespace|class|struct|union|enum)\b", h) and "(" not in h.split("{")[0].split("=")[0]:
                    kind = "scope"
                elif re.search(r'\bextern\s+""', h):
                    kind = "scope"
                elif "(" in h and not CONTROL.search(h) and not h.rstrip().endswith("="):
                    kind = "function"
                    m = NAME.search(h)
                    name = m.group(1).split()[-1] if m else h[:40]
            first = line - header[header.find(header.lstrip()[:1]):].count("\n") if header.strip() else line
            stack.append(kind)
            starts.append((kind, name, first))
            header_start = i + 1
        elif ch == "}":
            if stack:
                kind = stack.pop()
                k, name, first = starts.pop()
                if kind == "function":
                    found.append((name, first, line))
            header_start = i + 1
        elif ch == ";":
            header_start = i + 1
    return found


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--list", type=int, default=None, metavar="N")
    ap.add_argument("--root", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    args = ap.parse_args()
    root = os.path.abspath(args.root)
    failures = []
    for path in tracked_files(root):
        full = os.path.join(root, path)
        if not os.path.isfile(full):
            continue
        with open(full, "rb") as f:
            data = f.read()
        head = data[:8192]
        if BINARY_NAMES.search(path) or any(head.startswith(m) for m in BINARY_MAGIC) or b"\0" in head:
            failures.append(f"{path}: a committed binary")
            continue
        text = data.decode("utf-8", "replace")
        if path != "scripts/check_source.py":
            for n, l in enumerate(text.splitlines(), 1):
                if SPEC_CITATION.search(l):
                    failures.append(f"{path}:{n}: cites ../shared/spec (cite docs/physics.md or docs/service.md)")
        if path.startswith(FUNCTION_DIRS) and path.endswith(SOURCE_EXT):
            for name, first, last in functions(text):
                length = last - first + 1
                if length > MAX_LINES:
                    failures.append(f"{path}:{first}: {name} is {length} lines (limit {MAX_LINES})")
                elif args.list is not None and length > args.list:
                    print(f"{path}:{first}: {name} is {length} lines")
    for f in failures:
        print(f)
    if failures:
        print(f"check_source: {len(failures)} breach(es)", file=sys.stderr)
        return 1
    print("check_source: ok (functions <= %d lines in %s; no ../shared/spec citation; no binary)"
          % (MAX_LINES, ", ".join(FUNCTION_DIRS)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
