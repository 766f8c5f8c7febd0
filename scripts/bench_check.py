#!/usr/bin/env python3
"""`make bench-check`: a fresh Google Benchmark run against bench/baseline.json, noise-aware.

  bench_check.py BASELINE FRESH   print what got slower (and faster); exit 1 if anything got slower
  bench_check.py --self-test      the rule on synthetic results

Both files are Google Benchmark JSON with repetitions and aggregates (median, stddev; `make bench` writes
them). A benchmark got slower when its fresh median exceeds the baseline's by more than its recorded
spread: 3 sqrt(stddev_base^2 + stddev_fresh^2), and never by less than 5 % of the baseline median (the
machine's drift between sessions). Benchmarks in one file only are listed, not judged.
"""
import json
import math
import sys

SIGMAS = 3.0
FLOOR = 0.05


def aggregates(doc):
    out = {}
    for b in doc.get('benchmarks', []):
        if b.get('run_type') != 'aggregate':
            continue
        name, kind = b['run_name'], b['aggregate_name']
        if kind in ('median', 'stddev'):
            out.setdefault(name, {})[kind] = (b['cpu_time'], b.get('time_unit', 'ns'))
    return {k: v for k, v in out.items() if 'median' in v}


def scale(unit):
    return {'ns': 1.0, 'us': 1e3, 'ms': 1e6, 's': 1e9}[unit]


def judge(base, fresh):
    """(slower, faster, only_base, only_fresh): lists of (name, base_ns, fresh_ns, allowed_ns)."""
    slower, faster = [], []
    for name in sorted(set(base) & set(fresh)):
        (mb, ub), (mf, uf) = base[name]['median'], fresh[name]['median']
        mb, mf = mb * scale(ub), mf * scale(uf)
        sb = base[name].get('stddev', (0.0, ub))
        sf = fresh[name].get('stddev', (0.0, uf))
        spread = SIGMAS * math.hypot(sb[0] * scale(sb[1]), sf[0] * scale(sf[1]))
        allowed = max(spread, FLOOR * mb)
        if mf > mb + allowed:
            slower.append((name, mb, mf, allowed))
        elif mf < mb - allowed:
            faster.append((name, mb, mf, allowed))
    return slower, faster, sorted(set(base) - set(fresh)), sorted(set(fresh) - set(base))


def text(ns):
    for unit, f in (('s', 1e9), ('ms', 1e6), ('us', 1e3)):
        if ns >= f:
            return f'{ns / f:.4g} {unit}'
    return f'{ns:.4g} ns'


def report(base, fresh):
    slower, faster, gone, new = judge(base, fresh)
    for title, rows in (('slower', slower), ('faster', faster)):
        for name, mb, mf, allowed in rows:
            print(f'{title}: {name}: median {text(mb)} -> {text(mf)} ({100 * (mf / mb - 1):+.1f} %, beyond the spread {text(allowed)})')
    for name in gone:
        print(f'not run now: {name}')
    for name in new:
        print(f'new (no baseline): {name}')
    same = len(set(base) & set(fresh)) - len(slower) - len(faster)
    print(f'bench-check: {len(slower)} slower, {len(faster)} faster, {same} within their spread')
    return 1 if slower else 0


def self_test():
    def doc(rows):
        out = []
        for name, median, stddev in rows:
            for kind, v in (('median', median), ('stddev', stddev), ('mean', median)):
                out.append({'run_name': name, 'run_type': 'aggregate', 'aggregate_name': kind, 'cpu_time': v, 'time_unit': 'ns'})
        return {'benchmarks': out}
    base = aggregates(doc([('BM_A', 100, 1), ('BM_B', 100, 1), ('BM_Noisy', 100, 10), ('BM_Gone', 5, 0)]))
    fresh = aggregates(doc([('BM_A', 103, 1), ('BM_B', 130, 1), ('BM_Noisy', 125, 10), ('BM_New', 7, 0)]))
    slower, faster, gone, new = judge(base, fresh)
    assert [s[0] for s in slower] == ['BM_B'], slower              # 30 % beyond a 1 ns spread
    assert not faster and gone == ['BM_Gone'] and new == ['BM_New']
    # BM_A: +3 % is within the 5 % floor; BM_Noisy: +25 % is within 3 sqrt(10^2 + 10^2) = 42 ns.
    quick = aggregates(doc([('BM_A', 60, 1)]))
    assert [f[0] for f in judge(base, quick)[1]] == ['BM_A']
    us = aggregates({'benchmarks': [{'run_name': 'BM_A', 'run_type': 'aggregate', 'aggregate_name': 'median',
                                     'cpu_time': 0.1, 'time_unit': 'us'}]})
    assert judge(base, us)[0] == [] and judge(base, us)[1] == []   # 0.1 us = 100 ns: units converted
    print('bench_check self-test: ok')


if __name__ == '__main__':
    if sys.argv[1:] == ['--self-test']:
        self_test()
    elif len(sys.argv) == 3:
        sys.exit(report(aggregates(json.load(open(sys.argv[1]))), aggregates(json.load(open(sys.argv[2])))))
    else:
        sys.exit(__doc__)
