#!/usr/bin/env python3
"""Test of the layering check (check_layers.py): runs it on the fixture trees under fixtures/ and on a copy of
src/ with one deliberately added upward include, and asserts that it passes or fails each for the right reason
(the failing points and the file:line it names), so a broken checker cannot pass silently. TAP output."""
import os
import re
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
CHECKER = os.path.join(HERE, 'check_layers.py')
FIXTURES = os.path.join(HERE, 'fixtures')
SRC = os.path.normpath(os.path.join(HERE, '..', '..', 'src'))
RULES = os.path.join(HERE, 'layers.txt')

sys.path.insert(0, HERE)
import check_layers  # noqa: E402

# fixture, source tree, rules file, TAP points that must fail, texts the output must contain
CASES = [
    ('clean tree passes (transitive dependency, private header, commented includes)',
     'clean/src', 'clean/layers.txt', set(),
     ['(8 includes in 8 files)', 'no cycle between modules (4 modules)']),
    ('upward include fails point 4 and names the line',
     'upward/src', 'upward/layers.txt', {4},
     ['src/core/status.c:2: #include "app/version.h": layer core may not include layer app']),
    ('module cycle fails point 5 and prints the path',
     'cycle/src', 'cycle/layers.txt', {5},
     ['cycle: ocp/refine -> ocp/schedule -> ocp/solve -> ocp/refine',
      'ocp/solve -> ocp/refine  (src/ocp/solve.c:2: #include "ocp/refine.h")']),
    ('folder missing from the rules fails point 2',
     'unknown_folder/src', 'unknown_folder/layers.txt', {2},
     ['folder src/extra/ is not a layer']),
    ('include of no file fails point 3 (a string holding "/*" hides nothing)',
     'unresolved/src', 'unresolved/layers.txt', {3},
     ['src/core/status.c:3: #include "core/status.h" names no file under src/']),
    ('rules with a cycle and an unknown layer fail point 1',
     'clean/src', 'bad_rules/layers.txt', {1},
     ['layer ocp depends on nlp, which is not a layer of the file',
      'the layer arrows form a cycle: core -> app -> ocp -> model -> core']),
]


def run_checker(src, rules):
    """(exit status, output, {point: (ok, [diagnostics])}, plan)."""
    proc = subprocess.run([sys.executable, CHECKER, '--src', src, '--rules', rules],
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
    points, current, plan = {}, None, None
    for line in proc.stdout.splitlines():
        m = re.match(r'^(not ok|ok) (\d+) ', line)
        if m:
            current = int(m.group(2))
            points[current] = (m.group(1) == 'ok', [])
        elif line.startswith('1..'):
            plan = line
        elif line.startswith('# ') and current is not None:
            points[current][1].append(line[2:])
    return proc.returncode, proc.stdout, points, plan


class Tap:
    def __init__(self, total):
        self.n, self.bad = 0, 0
        print('1..%d' % total)

    def point(self, ok, text, output=''):
        self.n += 1
        print('%s %d - %s' % ('ok' if ok else 'not ok', self.n, text))
        if not ok:
            self.bad += 1
            for line in output.splitlines():
                print('#   ' + line)


def fixture_case(tap, text, src, rules, must_fail, texts):
    rc, out, points, plan = run_checker(os.path.join(FIXTURES, src), os.path.join(FIXTURES, rules))
    failing = {k for k, (ok, _) in points.items() if not ok}
    problems = []
    if plan != '1..5' or sorted(points) != [1, 2, 3, 4, 5]:
        problems.append('checker output is not five TAP points')
    if failing != must_fail:
        problems.append('failing points %s, expected %s' % (sorted(failing), sorted(must_fail)))
    if rc != (1 if must_fail else 0):
        problems.append('exit status %d' % rc)
    problems += ['output lacks: %s' % t for t in texts if t not in out]
    tap.point(not problems, text, '\n'.join(problems + ['checker output:', out]))


def copy_sources(dst):
    """src/'s folders and .c/.h files (nothing else is read by the checker)."""
    for root, dirs, names in os.walk(SRC):
        rel = os.path.relpath(root, SRC)
        os.makedirs(os.path.join(dst, rel), exist_ok=True)
        for name in names:
            if name.endswith(('.c', '.h')):
                shutil.copy(os.path.join(root, name), os.path.join(dst, rel, name))


def injected_case(tap):
    """One upward include added to a copy of the real tree under the real rules is reported, at its line."""
    deps, errors = check_layers.parse_rules(RULES)
    files = check_layers.source_files(SRC)
    allowed = check_layers.closure(deps) if not errors else {}
    by_layer = {}
    for f in files:
        by_layer.setdefault(check_layers.layer_of(f), []).append(f)
    order = list(deps)
    pair = None
    for low in order:                                     # lowest layer with a .c file ...
        lows = [f for f in by_layer.get(low, []) if f.endswith('.c')]
        for high in reversed(order):                      # ... and the highest header it may not include
            highs = [f for f in by_layer.get(high, []) if f.endswith('.h')]
            if lows and highs and high not in allowed.get(low, {low}):
                pair = (lows[0], highs[0])
                break
        if pair:
            break
    if errors or not pair:
        tap.point(False, 'upward include into a copy of src/ is reported',
                  'rules unusable or no layer pair to test: %s' % errors)
        return
    victim, header = pair
    with tempfile.TemporaryDirectory() as tmp:
        copy = os.path.join(tmp, 'src')
        copy_sources(copy)
        _, _, before, _ = run_checker(copy, RULES)
        with open(os.path.join(copy, victim), encoding='utf-8') as fh:
            n_lines = fh.read().count('\n')
        with open(os.path.join(copy, victim), 'a', encoding='utf-8') as fh:
            fh.write('#include "%s"\n' % header)
        _, out, after, _ = run_checker(copy, RULES)
    new = set(after.get(4, (True, []))[1]) - set(before.get(4, (True, []))[1])
    want = 'src/%s:%d: #include "%s"' % (victim, n_lines + 1, header)
    ok = not after.get(4, (True, []))[0] and len(new) == 1 and next(iter(new)).startswith(want)
    tap.point(ok, 'upward include %s -> %s added to a copy of src/ is reported at its line' % (victim, header),
              'expected one new point-4 diagnostic starting with: %s\nnew: %s\n%s' % (want, sorted(new), out))


def main():
    tap = Tap(len(CASES) + 1)
    for case in CASES:
        fixture_case(tap, *case)
    injected_case(tap)
    return 1 if tap.bad else 0


if __name__ == '__main__':
    sys.exit(main())
