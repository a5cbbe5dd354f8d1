#!/usr/bin/env python3
"""Lines of the checker's trusted base at a git revision: src/verify/ and every crate module it
imports, transitively (file granularity: a `crate::a::b` path counts the file of module a::b, or
a's mod.rs plus the submodule its `pub use` names for the item). Lines are split into code
(neither blank, nor comment, nor inside a `#[cfg(test)]` module), comments and tests.

    python3 scripts/trusted-base.py [REV]     # default: the work tree
"""
import re, subprocess, sys

args = [a for a in sys.argv[1:] if a != "-v"]
rev = args[0] if args else None

def files():
    if rev:
        out = subprocess.check_output(["git", "ls-tree", "-r", "--name-only", rev, "src"]).decode()
    else:
        out = subprocess.check_output(["git", "ls-files", "src"]).decode()
    return [f for f in out.split() if f.endswith(".rs")]

ALL = set(files())

def text(f):
    if rev:
        return subprocess.check_output(["git", "show", f"{rev}:{f}"]).decode()
    return open(f).read()

def module_file(parts):
    """The file of module path `parts` (without `crate`), or None."""
    base = "src/" + "/".join(parts)
    for cand in (base + ".rs", base + "/mod.rs"):
        if cand in ALL:
            return cand
    return None

def resolve(parts):
    """Files that a path crate::parts... refers to (module, or item of a module)."""
    out = set()
    for k in range(len(parts), 0, -1):
        f = module_file(parts[:k])
        if f:
            out.add(f)
            if k < len(parts):  # an item: follow `pub use sub::...item` re-exports
                item = parts[k]
                for m in re.finditer(r"pub use (\w+)::([^;]*);", text(f)):
                    if re.search(r"\b%s\b" % re.escape(item), m.group(2)):
                        g = module_file(parts[:k] + [m.group(1)])
                        if g:
                            out.add(g)
            return out
    return out

def refs(f):
    # comments name modules without importing them
    s = "\n".join(l.split("//")[0] if "//" in l and '"' not in l.split("//")[0] else l for l in text(f).split("\n"))
    s = "\n".join(l for l in s.split("\n") if not l.strip().startswith("//"))
    mod = f[4:-3].split("/")
    if mod[-1] == "mod":
        mod = mod[:-1]
    parent = mod[:-1] if not f.endswith("mod.rs") else mod[:-1]
    found = set()
    # crate:: paths, including `use crate::a::{b, c::d}` groups (first level)
    for m in re.finditer(r"crate::((?:\w+::)*\w+)(::\{([^}]*)\})?", s):
        parts = m.group(1).split("::")
        found |= resolve(parts)
        if m.group(3):
            for item in m.group(3).split(","):
                item = item.strip().split(" as ")[0].split("::")
                if item and item[0] and item[0] != "self":
                    found |= resolve(parts + item)
    here = mod if f.endswith("mod.rs") else mod[:-1]
    for m in re.finditer(r"\bsuper::((?:\w+::)*\w+)", s):
        found |= resolve(here[:-1] + m.group(1).split("::") if f.endswith("mod.rs") else mod[:-1][:len(mod) - 1] + m.group(1).split("::"))
    # (a `mod x;` declaration alone is not a use: what is used is reached by its path)
    return found

def split_lines(s):
    code = comment = tests = 0
    lines = s.split("\n")
    i = 0
    in_test = False
    depth = 0
    while i < len(lines):
        l = lines[i].strip()
        if not in_test and l.startswith("#[cfg(test)]") and i + 1 < len(lines) and re.match(r"\s*(pub )?mod \w+ \{", lines[i + 1]):
            in_test = True
            depth = 0
        if in_test:
            tests += 1
            depth += lines[i].count("{") - lines[i].count("}")
            if depth <= 0 and "}" in lines[i] and not l.startswith("#[cfg(test)]"):
                in_test = False
        elif not l:
            pass
        elif l.startswith("//"):
            comment += 1
        else:
            code += 1
        i += 1
    return code, comment, tests

seen = set()
todo = [f for f in ALL if f.startswith("src/verify/")]
while todo:
    f = todo.pop()
    if f in seen:
        continue
    seen.add(f)
    todo.extend(g for g in refs(f) if g not in seen)

# impl blocks elsewhere (std::ops, methods in other files) are used without a path: a file that
# implements anything for a type defined in the base joins it (to a fixed point)
def types_of(f):
    return set(re.findall(r"^\s*pub(?:\(crate\))? (?:struct|enum|trait|type) (\w+)", text(f), re.M))
changed = True
while changed:
    changed = False
    names = set().union(*(types_of(f) for f in seen))
    for g in ALL - seen:
        if g.startswith(("src/cli/", "src/solve/", "src/elim/", "src/cad/", "src/workspace/", "src/batch/", "src/report/")):
            continue  # producer code: the checker never links it (no path, and its impls are on producer types)
        for m in re.finditer(r"^\s*impl(?:<[^>]*>)?\s+([^{]*)\{", text(g), re.M):
            if any(re.search(r"\b%s\b" % n, m.group(1)) for n in names):
                seen.add(g)
                todo = [g]
                while todo:
                    h = todo.pop()
                    for k in refs(h):
                        if k not in seen:
                            seen.add(k)
                            todo.append(k)
                changed = True
                break

rows = {}
for f in sorted(seen):
    top = "verify" if f.startswith("src/verify/") else f.split("/")[1]
    c = split_lines(text(f))
    r = rows.setdefault(top, [0, 0, 0, 0])
    r[0] += 1
    for k in range(3):
        r[k + 1] += c[k]
tot = [sum(r[k] for r in rows.values()) for k in range(4)]
print(f"revision {rev or 'work tree'}: {tot[0]} files")
print("| part | files | code | comments | tests |")
print("|---|---|---|---|---|")
for k in sorted(rows, key=lambda k: (k != "verify", k)):
    r = rows[k]
    print(f"| {k} | {r[0]} | {r[1]} | {r[2]} | {r[3]} |")
print(f"| all | {tot[0]} | {tot[1]} | {tot[2]} | {tot[3]} |")
if "-v" in sys.argv:
    for f in sorted(seen):
        print(f)
