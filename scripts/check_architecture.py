#!/usr/bin/env python3
"""Checks the include rules docs/architecture.md states, from the sources' #include lines.

    scripts/check_architecture.py [SOURCE_DIR]

Reads the page's layer table (between <!-- layers:begin --> and <!-- layers:end -->) and its list
of the headers that expose OpenVDB (between <!-- openvdb:begin --> and <!-- openvdb:end -->), then
checks:
  - every file of lib/lsgrain/ belongs to a stage of the table (the first row whose pattern matches);
  - a stage includes only its own files and those of the stages it may include (the table's last
    column, followed transitively);
  - a header reaches <openvdb/...> (through any chain of lsgrain headers) only if the list names it,
    and every header the list names exactly does reach it;
  - no header includes itself through others;
  - the front ends (apps/, lib/python/) include only installed headers (lib/CMakeLists.txt's
    install(DIRECTORY ...) EXCLUDE patterns name the others).
Each violation is one line "FILE:LINE: RULE" (the offending #include); the exit status is 1 if any.
"""
import fnmatch
import os
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^">]+)[">]')


def between(text, name):
    m = re.search(r"<!-- %s:begin -->(.*?)<!-- %s:end -->" % (name, name), text, re.S)
    if not m:
        sys.exit("docs/architecture.md: no <!-- %s:begin --> ... <!-- %s:end --> section" % (name, name))
    return m.group(1)


def read_layers(page):
    """[(stage, [patterns]), ...] in table order and {stage: {stages it may include}}."""
    rows, may = [], {}
    for line in between(page, "layers").splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        name = re.fullmatch(r"`([a-z_]+)`", cells[0]) if len(cells) >= 3 else None
        if not name:
            continue  # the header row, the rule, prose
        rows.append((name.group(1), re.findall(r"`([^`]+)`", cells[1])))
        may[name.group(1)] = set(re.findall(r"`([^`]+)`", cells[2]))
    for stage, inc in may.items():
        for s in inc:
            if s not in may:
                sys.exit("docs/architecture.md: stage %s may include an unknown stage %s" % (stage, s))
    return rows, may


def closure(may):
    out = {}
    for stage in may:
        seen, todo = set(), [stage]
        while todo:
            for s in may[todo.pop()]:
                if s not in seen:
                    seen.add(s)
                    todo.append(s)
        out[stage] = seen | {stage}
    return out


def stage_of(rel, rows):
    """The stage of lib/lsgrain/REL: the first row with a matching pattern."""
    for stage, patterns in rows:
        for p in patterns:
            if fnmatch.fnmatchcase(rel, p):
                return stage
    return None


def includes_of(path):
    """[(line number, '<' or '"', included name)] of a source file."""
    out = []
    with open(path, encoding="utf-8", errors="replace") as f:
        for n, line in enumerate(f, 1):
            m = INCLUDE.match(line)
            if m:
                out.append((n, m.group(1), m.group(2)))
    return out


def sources(root, sub):
    for d, _, files in os.walk(os.path.join(root, sub)):
        for f in sorted(files):
            if f.endswith((".h", ".hpp", ".cpp", ".h.in")):
                yield os.path.join(d, f)


def main():
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), ".."))
    os.chdir(root)
    page_path = "docs/architecture.md"
    page = open(page_path, encoding="utf-8").read()
    rows, may = read_layers(page)
    allowed = closure(may)
    vdb_list = re.findall(r"`([^`]+)`", between(page, "openvdb"))
    lib = "lib/lsgrain"
    errors = []

    def resolve(path, quote, name):
        """The repository path an include names, or None (a system or third-party header)."""
        if name.startswith("lsgrain/"):
            cand = os.path.join("lib", name)
            if os.path.exists(cand):
                return cand
            if os.path.exists(cand + ".in"):
                return cand + ".in"  # version.h, made by configure_file
            return None
        if quote == '"':
            cand = os.path.normpath(os.path.join(os.path.dirname(path), name))
            if os.path.exists(cand):
                return cand
        return None

    # Stages: every file of lib/lsgrain/ in one, and includes only where the table allows.
    stage = {}
    for path in sources(root, lib):
        rel = os.path.relpath(path, lib).replace(os.sep, "/")
        if rel.endswith(".h.in"):
            rel = rel[:-3]
        s = stage_of(rel, rows)
        if s is None:
            errors.append("%s:1: belongs to no stage of the layer table in %s" % (os.path.relpath(path), page_path))
        stage[os.path.relpath(path)] = s
    graph = {}  # header or source -> [(line, included repository path)]
    for path in list(stage):
        edges = []
        for n, q, name in includes_of(path):
            target = resolve(path, q, name)
            if target is None:
                if name.startswith("lsgrain/"):
                    errors.append("%s:%d: includes %s, which does not exist" % (path, n, name))
                elif name.startswith("openvdb/"):
                    edges.append((n, "<openvdb>"))
                continue
            edges.append((n, target))
            a, b = stage[path], stage.get(target)
            if a and b and b not in allowed[a]:
                errors.append("%s:%d: includes %s: stage %s may not include stage %s (%s, layer table)"
                              % (path, n, name, a, b, page_path))
        graph[path] = edges

    # OpenVDB in headers: reached transitively only by the headers the page lists.
    memo = {}

    def reaches_openvdb(h, stack=()):
        """None, or the chain [(file, line), ...] from h to an <openvdb/...> include."""
        if h in memo:
            return memo[h]
        memo[h] = None
        for n, t in graph.get(h, []):
            if t == "<openvdb>":
                memo[h] = [(h, n)]
                break
            if t.endswith(".h") and t not in stack:
                chain = reaches_openvdb(t, stack + (h,))
                if chain:
                    memo[h] = [(h, n)] + chain
                    break
        return memo[h]

    def listed(rel):
        return any(fnmatch.fnmatchcase(rel, p) for p in vdb_list)

    for path in sorted(graph):
        if not path.endswith(".h"):
            continue
        rel = os.path.relpath(path, lib)
        chain = reaches_openvdb(path)
        if chain and not listed(rel):
            via = ("through " + " -> ".join("%s:%d" % c for c in chain[1:])) if len(chain) > 1 else "itself"
            errors.append("%s:%d: includes OpenVDB (%s) but %s does not list it among the headers that expose OpenVDB"
                          % (path, chain[0][1], via, page_path))
    for p in vdb_list:
        if any(c in p for c in "*?["):
            continue
        path = os.path.join(lib, p)
        if not os.path.exists(path):
            errors.append("%s:1: lists %s among the headers that expose OpenVDB, but it does not exist" % (page_path, p))
        elif not reaches_openvdb(path):
            errors.append("%s:1: lists %s among the headers that expose OpenVDB, but it does not" % (page_path, p))

    # No header includes itself through others.
    state = {}

    def visit(h, trail):
        state[h] = 1
        for n, t in graph.get(h, []):
            if not t.endswith(".h") or t == "<openvdb>":
                continue
            if state.get(t) == 1:
                cycle = trail[trail.index(t):] + [t]
                errors.append("%s:%d: includes %s, which includes it back (a cycle: %s)"
                              % (h, n, os.path.relpath(t, "lib"), " -> ".join(cycle)))
            elif state.get(t) is None:
                visit(t, trail + [t])
        state[h] = 2

    for h in sorted(graph):
        if h.endswith(".h") and h not in state:
            visit(h, [h])

    # Front ends: installed (public) headers only.
    cmake = open("lib/CMakeLists.txt", encoding="utf-8").read()
    m = re.search(r"install\(DIRECTORY lsgrain.*?\)", cmake, re.S)
    internal = re.findall(r'PATTERN\s+"([^"]+)"\s+EXCLUDE', m.group(0)) if m else []
    for front in ("apps", "lib/python"):
        for path in sources(root, front):
            path = os.path.relpath(path)
            for n, q, name in includes_of(path):
                if name.startswith("lsgrain/") and any(fnmatch.fnmatchcase(os.path.basename(name), p) for p in internal):
                    errors.append("%s:%d: includes %s, an internal header (not installed: lib/CMakeLists.txt); front ends "
                                  "use public headers only" % (path, n, name))

    for e in errors:
        print(e)
    if errors:
        print("check_architecture: %d violation(s) of %s" % (len(errors), page_path))
        return 1
    print("check_architecture: %d files in %d stages follow %s" % (len(stage), len(rows), page_path))
    return 0


if __name__ == "__main__":
    sys.exit(main())
