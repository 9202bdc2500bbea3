#!/usr/bin/env python3
"""Layering check: the house rule "one-way arrows between layers, no include cycles" as a TAP test.

    python3 tests/arch/check_layers.py [--src DIR] [--rules FILE]     (defaults: src/, tests/arch/layers.txt)

Reads every #include in the .c and .h files under DIR (recursively) and reports, as five TAP points:
  1. the rules file parses: `layer: dep1 dep2 ...` per line, '#' starts a comment, every dependency is a layer
     of the file, no layer is listed twice and the arrows form no cycle;
  2. every folder directly under DIR is a layer of the rules file, and no source file sits outside a folder;
  3. every include of a project header resolves to a file under DIR (quoted includes are looked up next to the
     including file, then under DIR, as the compiler does with -I src; an <...> include that exists under DIR
     counts too, so angle brackets cannot hide an edge);
  4. no include goes against the layer order: a file of layer L may include files of L and of the layers L
     depends on, directly or through their dependencies (the dependencies are transitive);
  5. no cycle between modules. A module is a .c file together with the .h of the same stem in the same folder;
     a private header `stem_internal.h` belongs to module `stem` when stem.c or stem.h exists beside it (it is
     the module's own declarations, so stem.c -> stem_internal.h -> stem.h is no cycle). Every other file is a
     module of its own. Each cycle is reported as a path with the include that makes every arrow.
Exit status 0 when all five hold, 1 otherwise. Standard library only.
"""
import argparse
import collections
import os
import re
import sys

INCLUDE_RE = re.compile(r'^[ \t]*#[ \t]*include[ \t]*([<"])([^">]+)[">]', re.M)
LAYER_LINE_RE = re.compile(r'^([A-Za-z0-9_.-]+)[ \t]*:(.*)$')
INTERNAL_SUFFIX = '_internal'


# ---------------------------------------------------------------- rules file
def parse_rules(path):
    """Returns (deps: {layer: [direct deps]} in file order, errors: [str])."""
    deps, errors, where = collections.OrderedDict(), [], {}
    try:
        with open(path, encoding='utf-8') as fh:
            lines = fh.read().splitlines()
    except OSError as exc:
        return deps, ['%s: cannot read: %s' % (path, exc.strerror)]
    for no, raw in enumerate(lines, 1):
        line = raw.split('#', 1)[0].strip()
        if not line:
            continue
        m = LAYER_LINE_RE.match(line)
        if not m:
            errors.append('%s:%d: expected "layer: dep1 dep2 ...", got "%s"' % (path, no, line))
            continue
        layer, rest = m.group(1), m.group(2).split()
        if layer in deps:
            errors.append('%s:%d: layer %s listed twice (first on line %d)' % (path, no, layer, where[layer]))
            continue
        deps[layer], where[layer] = rest, no
    for layer, ds in deps.items():
        for d in ds:
            if d not in deps:
                errors.append('%s:%d: layer %s depends on %s, which is not a layer of the file'
                              % (path, where[layer], layer, d))
            elif d == layer:
                errors.append('%s:%d: layer %s lists itself' % (path, where[layer], layer))
    cycle = find_rules_cycle(deps)
    if cycle:
        errors.append('%s: the layer arrows form a cycle: %s' % (path, ' -> '.join(cycle)))
    return deps, errors


def find_rules_cycle(deps):
    state = {}  # 1 = on the DFS stack, 2 = done

    def visit(layer, stack):
        state[layer] = 1
        stack.append(layer)
        for d in deps.get(layer, ()):
            if d not in deps or d == layer:
                continue
            if state.get(d) == 1:
                return stack[stack.index(d):] + [d]
            if d not in state:
                found = visit(d, stack)
                if found:
                    return found
        stack.pop()
        state[layer] = 2
        return None

    for layer in deps:
        if layer not in state:
            found = visit(layer, [])
            if found:
                return found
    return None


def closure(deps):
    """Layer -> the set of layers it may include (itself and its dependencies, transitively)."""
    out = {}
    for layer in deps:
        seen, todo = {layer}, list(deps[layer])
        while todo:
            d = todo.pop()
            if d in seen or d not in deps:
                continue
            seen.add(d)
            todo.extend(deps[d])
        out[layer] = seen
    return out


# ---------------------------------------------------------------- sources
def strip_comments(text):
    """The text with comments blanked (newlines kept, so line numbers stay right); string literals survive."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if c == '/' and text.startswith('/*', i):
            end = text.find('*/', i + 2)
            end = n if end < 0 else end + 2
            out.append(re.sub(r'[^\n]', ' ', text[i:end]))
            i = end
        elif c == '/' and text.startswith('//', i):
            end = text.find('\n', i)
            end = n if end < 0 else end
            out.append(' ' * (end - i))
            i = end
        elif c in '"\'':
            j = i + 1
            while j < n and text[j] != c and text[j] != '\n':
                j += 2 if text[j] == '\\' else 1
            out.append(text[i:j + 1])
            i = j + 1
        else:
            out.append(c)
            i += 1
    return ''.join(out)


def source_files(src):
    files = []
    for root, dirs, names in os.walk(src):
        dirs[:] = sorted(d for d in dirs if not d.startswith('.'))
        for name in sorted(names):
            if name.endswith(('.c', '.h')):
                files.append(os.path.relpath(os.path.join(root, name), src).replace(os.sep, '/'))
    return files


def includes_of(src, rel):
    """[(line, quote, target as written)] of one file."""
    with open(os.path.join(src, rel), encoding='utf-8', errors='replace') as fh:
        text = strip_comments(fh.read())
    found = []
    for m in INCLUDE_RE.finditer(text):
        found.append((text.count('\n', 0, m.start()) + 1, m.group(1), m.group(2).strip()))
    return found


def resolve(src, rel, quote, target):
    """Path (relative to src) of the file an include names, None if it names no file under src, or 'outside'
    when it leaves src. Quoted includes look next to the including file first, then under src."""
    bases = [os.path.dirname(rel), ''] if quote == '"' else ['']
    for base in bases:
        cand = os.path.normpath(os.path.join(base, target)).replace(os.sep, '/')
        if cand == '..' or cand.startswith('../') or os.path.isabs(cand):
            if os.path.isfile(os.path.join(src, cand)):
                return 'outside'
            continue
        if os.path.isfile(os.path.join(src, cand)):
            return cand
    return None


def layer_of(rel):
    return rel.split('/', 1)[0] if '/' in rel else None


def module_of(rel, existing):
    folder, name = os.path.split(rel)
    stem = os.path.splitext(name)[0]
    if name.endswith('.h') and stem.endswith(INTERNAL_SUFFIX):
        owner = stem[:-len(INTERNAL_SUFFIX)]
        if owner and any(os.path.join(folder, owner + ext).replace(os.sep, '/') in existing for ext in ('.c', '.h')):
            stem = owner
    return (folder + '/' + stem) if folder else stem


# ---------------------------------------------------------------- module cycles
def strongly_connected(graph):
    """Tarjan's algorithm, iterative; components in a deterministic order."""
    index, low, on_stack, stack, comps, counter = {}, {}, set(), [], [], [0]
    for root in sorted(graph):
        if root in index:
            continue
        work = [(root, iter(sorted(graph[root])))]
        index[root] = low[root] = counter[0]
        counter[0] += 1
        stack.append(root)
        on_stack.add(root)
        while work:
            node, it = work[-1]
            advanced = False
            for nxt in it:
                if nxt not in index:
                    index[nxt] = low[nxt] = counter[0]
                    counter[0] += 1
                    stack.append(nxt)
                    on_stack.add(nxt)
                    work.append((nxt, iter(sorted(graph[nxt]))))
                    advanced = True
                    break
                if nxt in on_stack:
                    low[node] = min(low[node], index[nxt])
            if advanced:
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[node])
            if low[node] == index[node]:
                comp = []
                while True:
                    w = stack.pop()
                    on_stack.discard(w)
                    comp.append(w)
                    if w == node:
                        break
                comps.append(sorted(comp))
    return comps


def shortest_cycle_through(start, graph, members):
    """Shortest path start -> ... -> start inside one strongly connected component (BFS)."""
    prev, queue = {start: None}, collections.deque([start])
    while queue:
        node = queue.popleft()
        for nxt in sorted(graph[node]):
            if nxt not in members:
                continue
            if nxt == start:
                path = []
                while node is not None:
                    path.append(node)
                    node = prev[node]
                return path[::-1] + [start]
            if nxt not in prev:
                prev[nxt] = node
                queue.append(nxt)
    return None


def module_cycles(graph):
    """Per include cycle group (strongly connected component): its modules and cycles that together pass
    through every one of them, each a closed path."""
    groups = []
    for comp in strongly_connected(graph):
        if len(comp) < 2:
            continue
        members, covered, cycles = set(comp), set(), []
        for start in comp:
            if start not in covered:
                cyc = shortest_cycle_through(start, graph, members)
                cycles.append(cyc)
                covered.update(cyc)
        groups.append((comp, cycles))
    return groups


# ---------------------------------------------------------------- main
class Tap:
    def __init__(self, total):
        self.n, self.failed, self.problems = 0, False, []
        print('1..%d' % total)

    def point(self, ok, text, diags=(), skip=None):
        self.n += 1
        if skip:
            print('ok %d - %s # SKIP %s' % (self.n, text, skip))
            return
        print('%s %d - %s' % ('ok' if ok else 'not ok', self.n, text))
        for d in diags:
            print('# ' + d)
        if not ok:
            self.failed = True
            self.problems += ['%s:' % text] + ['  ' + d for d in diags]

    def finish(self):
        """meson shows a TAP test's stderr, not its comments: repeat the problems there unless a person is
        reading stdout already."""
        if self.failed and not sys.stdout.isatty():
            sys.stdout.flush()
            print('\n'.join(['check_layers.py: layer rules broken'] + self.problems), file=sys.stderr)
        return 1 if self.failed else 0


def main(argv=None):
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--src', default=os.path.join(here, '..', '..', 'src'), help='source tree (default: src/)')
    ap.add_argument('--rules', default=os.path.join(here, 'layers.txt'), help='layer rules file')
    args = ap.parse_args(argv)
    src = os.path.normpath(args.src)
    shown = os.path.basename(src)   # diagnostics name files as src/<layer>/<file>

    def at(rel, line=None):
        return '%s/%s' % (shown, rel) + (':%d' % line if line else '')

    tap = Tap(5)
    deps, rule_errors = parse_rules(args.rules)
    rules_ok = not rule_errors
    tap.point(rules_ok, 'rules file %s parses: %d layers, one-way arrows' % (args.rules, len(deps)), rule_errors)

    folders = sorted(d for d in os.listdir(src) if os.path.isdir(os.path.join(src, d)) and not d.startswith('.'))
    files = source_files(src)
    existing = set(files)
    if rules_ok:
        diags = ['folder %s/%s/ is not a layer of %s' % (shown, f, args.rules) for f in folders if f not in deps]
        diags += ['%s is in no layer folder' % at(f) for f in files if layer_of(f) is None]
        tap.point(not diags, 'every folder under %s/ is a layer' % shown, diags)
        absent = [layer for layer in deps if layer not in folders]
        if absent:
            print('# layers without a folder (nothing to check): %s' % ', '.join(absent))
    else:
        tap.point(False, 'every folder under %s/ is a layer' % shown, skip='rules file unusable')

    edges = []          # (file, line, written, resolved)
    unresolved = []
    for rel in files:
        for line, quote, target in includes_of(src, rel):
            hit = resolve(src, rel, quote, target)
            if hit is None:
                if quote == '"':
                    unresolved.append('%s: #include "%s" names no file under %s/' % (at(rel, line), target, shown))
            elif hit == 'outside':
                unresolved.append('%s: #include %s%s%s leaves %s/' % (at(rel, line), quote, target,
                                                                     '"' if quote == '"' else '>', shown))
            else:
                edges.append((rel, line, target, hit))
    tap.point(not unresolved, 'every project include resolves to a file under %s/ (%d includes in %d files)'
              % (shown, len(edges), len(files)), unresolved)

    if rules_ok:
        allowed = closure(deps)
        diags = []
        for rel, line, target, hit in edges:
            a, b = layer_of(rel), layer_of(hit)
            if a is None or b is None or a == b or a not in deps or b not in deps:
                continue  # same layer, or already reported by point 2
            if b not in allowed[a]:
                may = sorted(allowed[a] - {a})
                diags.append('%s: #include "%s": layer %s may not include layer %s (it may include: %s)'
                             % (at(rel, line), target, a, b, ' '.join(may) if may else 'nothing'))
        tap.point(not diags, 'no include goes against the layer order', diags)
    else:
        tap.point(False, 'no include goes against the layer order', skip='rules file unusable')

    graph, why = collections.defaultdict(set), {}
    for rel in files:
        graph[module_of(rel, existing)]
    for rel, line, target, hit in edges:
        a, b = module_of(rel, existing), module_of(hit, existing)
        if a == b:
            continue
        graph[a].add(b)
        graph.setdefault(b, set())
        why.setdefault((a, b), '%s: #include "%s"' % (at(rel, line), target))
    diags, n_cycles = [], 0
    for comp, cycles in module_cycles(graph):
        diags.append('modules in one include cycle: %s' % ', '.join(comp))
        for cyc in cycles:
            n_cycles += 1
            diags.append('  cycle: %s' % ' -> '.join(cyc))
            for a, b in zip(cyc, cyc[1:]):
                diags.append('    %s -> %s  (%s)' % (a, b, why[(a, b)]))
    tap.point(not diags, 'no cycle between modules (%d modules)' % len(graph), diags)
    return tap.finish()


if __name__ == '__main__':
    sys.exit(main())
