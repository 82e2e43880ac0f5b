#!/usr/bin/env python3
"""Lists C++ functions longer than a limit: `tools/function_lengths.py [--over N] PATH...`.

A brace-counting scan, not a parser: comments, string and character literals are blanked
first; then every `{` outside a function body either opens a scope that is descended into
(namespace, class, struct, union, enum, extern "C"), opens a function body (the text before
it ends like a signature: `)`, qualifiers, a trailing return type, a constructor's
initializer list, or a lambda's `]`), or is an initializer (skipped as part of the
statement). A function's length is the lines from the first line of its signature to its
closing brace; lambdas and local classes count towards the function that holds them.
Prints `LINES path:first-last name`, longest first; exits 0.
"""
import argparse
import os
import re
import sys

SCOPE = re.compile(r'^(template\s*<.*>\s*)?(namespace|class|struct|union|enum)\b|^extern\s*"C"', re.S)
SIGNATURE_END = re.compile(
    r'(\)|\]|\bmutable)\s*((const|noexcept(\s*\([^()]*\))?|override|final|mutable|&&?|volatile)\s*)*'
    r'(->\s*[\w:<>,\s*&\[\]]+)?\s*$', re.S)
INIT_LIST = re.compile(r'\)\s*(noexcept\s*)?:\s*[\w:]', re.S)


def blank(src):
    """src with comments and literals replaced by spaces (newlines kept)."""
    out, i, n = [], 0, len(src)
    while i < n:
        c = src[i]
        if src.startswith('//', i):
            j = src.find('\n', i)
            j = n if j < 0 else j
            out.append(' ' * (j - i)); i = j
        elif src.startswith('/*', i):
            j = src.find('*/', i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r'[^\n]', ' ', src[i:j])); i = j
        elif c == 'R' and src.startswith('R"', i) and (i == 0 or not (src[i - 1].isalnum() or src[i - 1] == '_')):
            m = re.match(r'R"([^(\s]*)\(', src[i:])
            if not m:
                out.append(c); i += 1; continue
            end = src.find(')' + m.group(1) + '"', i)
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append(re.sub(r'[^\n]', ' ', src[i:j])); i = j
        elif c in '"\'':
            if c == "'" and i > 0 and src[i - 1].isalnum():  # a digit separator: 1'000
                out.append(' '); i += 1; continue
            j = i + 1
            while j < n and src[j] != c and src[j] != '\n':
                j += 2 if src[j] == '\\' else 1
            j = min(j + 1, n)
            out.append(' ' * (j - i)); i = j
        elif c == '#' and (i == 0 or src[i - 1] == '\n' or src[:i].rstrip(' \t').endswith('\n')):
            j = i  # a preprocessor line (with continuations)
            while True:
                k = src.find('\n', j)
                if k < 0: k = n; break
                if src[k - 1] == '\\': j = k + 1; continue
                break
            out.append(re.sub(r'[^\n]', ' ', src[i:k])); i = k
        else:
            out.append(c); i += 1
    return ''.join(out)


def functions(path):
    text = blank(open(path, encoding='utf-8', errors='replace').read())
    found = []
    stmt_start = 0  # where the statement before the next `{` began
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if c in ';}':
            stmt_start = i + 1
        elif c == '{':
            pre = text[stmt_start:i].strip()
            if SCOPE.match(pre):
                stmt_start = i + 1
            elif pre and (SIGNATURE_END.search(pre) or INIT_LIST.search(pre)) and not pre.endswith('='):
                j = match(text, i)
                first = text.count('\n', 0, stmt_start + (len(text[stmt_start:i]) - len(text[stmt_start:i].lstrip()))) + 1
                last = text.count('\n', 0, j) + 1
                name = re.findall(r'([~\w:]+(?:operator\S*)?)\s*\(', pre)
                found.append((last - first + 1, first, last, name[0] if name else pre[-40:]))
                i = j
                stmt_start = j + 1
            else:
                i = match(text, i)  # an initializer: part of the statement
        i += 1
    return found


def match(text, i):
    depth = 0
    for j in range(i, len(text)):
        if text[j] == '{': depth += 1
        elif text[j] == '}':
            depth -= 1
            if depth == 0: return j
    return len(text) - 1


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--over', type=int, default=120, help='list functions longer than this (lines)')
    ap.add_argument('paths', nargs='+')
    a = ap.parse_args()
    rows = []
    for p in a.paths:
        files = [p] if os.path.isfile(p) else [os.path.join(d, f) for d, _, fs in os.walk(p) for f in fs]
        for f in sorted(files):
            if f.endswith(('.cpp', '.h', '.hpp', '.cc')):
                rows += [(l, f, s, e, nm) for l, s, e, nm in functions(f) if l > a.over]
    for l, f, s, e, nm in sorted(rows, reverse=True):
        print(f'{l:5d} {f}:{s}-{e} {nm}')
    print(f'{len(rows)} functions over {a.over} lines', file=sys.stderr)


if __name__ == '__main__':
    main()
