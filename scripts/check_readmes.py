#!/usr/bin/env python3
"""Checks that the folder READMEs describe the tree: in a git checkout, the files git tracks or
would add (ignored ones, such as node_modules/, are not part of it).

  check_readmes.py ROOT          every folder has a README.md naming each of its files and subfolders,
                                 every file or folder a README table names exists, and the top-level
                                 README's folder map names every folder; exit 1 listing what is wrong
  check_readmes.py --self-test   runs the check on a small broken tree and fails unless it reports
                                 each of the planted faults

A folder its parent's README calls "(data, no README)" is exempt (the fuzz corpus). CMakeLists.txt
is build glue and need not be listed.
"""
import pathlib
import re
import subprocess
import sys
import tempfile

TOP = ['analysis', 'bench', 'cmake', 'controllers', 'core', 'estimators', 'plants', 'proofs_check',
       'scenarios', 'scripts', 'tests']
NOT_LISTED = {'README.md', 'CMakeLists.txt', '__pycache__'}
NAME = re.compile(r'`([A-Za-z0-9_.\-/]+)`')


def named(readme_text):
    """File and folder names a README mentions in backticks; `a.hpp/.cpp` names a.hpp and a.cpp."""
    names = set()
    for token in NAME.findall(readme_text):
        token = token.split('/')[-1] if not token.endswith('/') else token
        if token.endswith('/'):
            names.add(token.rstrip('/').split('/')[-1] + '/')
            continue
        names.add(token)
    for stem, ext1, ext2 in re.findall(r'`([A-Za-z0-9_]+)(\.[a-z]+)/(\.[a-z]+)`', readme_text):
        names.update({stem + ext1, stem + ext2})
    return names


def table_entries(readme_text):
    """The first-column names of the README's tables (the rows that say what a file holds)."""
    out = []
    for line in readme_text.splitlines():
        m = re.match(r'\|\s*\[?`([^`]+)`', line)
        if m:
            out.append(m.group(1))
    return out


def tree_files(root):
    """The files of the tree: git's (tracked, or new and not ignored) in a checkout, else every file."""
    if (root / '.git').exists():
        out = subprocess.run(['git', '-C', str(root), 'ls-files', '--cached', '--others', '--exclude-standard', '-z'],
                             check=True, capture_output=True).stdout.decode()
        return [root / f for f in out.split('\0') if f and (root / f).is_file()]
    return [p for p in root.rglob('*') if p.is_file()]


def check(root):
    root = pathlib.Path(root)
    faults = []
    listed_files = tree_files(root)
    folders = []
    for top in TOP:
        if not (root / top).is_dir():
            faults.append(f'{top}/: top-level folder missing')
            continue
        folders.extend(sorted({root / top, *(f.parent for f in listed_files if f.is_relative_to(root / top))}))
    exempt = set()
    for folder in folders:
        if folder in exempt or folder.name == '__pycache__':
            continue
        rel = folder.relative_to(root)
        readme = folder / 'README.md'
        if not readme.is_file():
            faults.append(f'{rel}/: no README.md')
            continue
        text = readme.read_text(encoding='utf-8')
        names = named(text)
        for line in text.splitlines():
            m = re.search(r'`([A-Za-z0-9_]+)/`[^|]*\|[^|]*\(data, no README\)', line)
            if m:
                exempt.update(p for p in [folder / m.group(1), *(folder / m.group(1)).rglob('*')] if p.is_dir())
        children = {f if f.parent == folder else folder / f.relative_to(folder).parts[0]
                    for f in listed_files if f.is_relative_to(folder) and f != folder}
        for child in sorted(children):
            if child.name in NOT_LISTED:
                continue
            key = child.name + '/' if child.is_dir() else child.name
            if key not in names:
                faults.append(f'{rel}/README.md: does not name {key}')
        for entry in table_entries(text):
            m = re.fullmatch(r'([A-Za-z0-9_./\-]+?)(\.[a-z]+)/(\.[a-z]+)', entry)
            paths = [m.group(1) + m.group(2), m.group(1) + m.group(3)] if m else [entry]
            for p in paths:
                looks_like_file = p.endswith('/') or re.search(r'\.[A-Za-z]+$', p)
                if looks_like_file and not (folder / p.rstrip('/')).exists():
                    faults.append(f'{rel}/README.md: names {p}, which does not exist')
    top_readme = root / 'README.md'
    if top_readme.is_file():
        text = top_readme.read_text(encoding='utf-8')
        m = re.search(r'## Folder map\n(.*?)\n```\n(.*?)```', text, re.S)
        if not m:
            faults.append('README.md: no "## Folder map" block')
        else:
            block = m.group(2)
            listed = set()
            parent = ''
            for line in block.splitlines():
                for token in re.findall(r'(?:^|[\s(,])([a-z_]+(?:/[a-z_]+)*/)', line):
                    if not line.startswith(' '):
                        parent = token if token.count('/') > 1 else parent
                    listed.add(token)
                    if line.startswith('  ') and parent:
                        listed.add(parent + token)
            for folder in folders:
                rel = str(folder.relative_to(root)) + '/'
                if folder in exempt or folder.name == '__pycache__' or rel.count('/') == 1:
                    continue
                if rel not in listed and rel.split('/', 1)[1] not in listed:
                    faults.append(f'README.md folder map: does not name {rel}')
    return faults


def self_test():
    with tempfile.TemporaryDirectory() as tmp:
        root = pathlib.Path(tmp)
        for top in TOP:
            (root / top).mkdir()
            (root / top / 'README.md').write_text(f'# {top}/\n')
        (root / 'core' / 'math.hpp').write_text('')
        (root / 'core' / 'README.md').write_text('| `math.hpp` | sgn |\n| `gone.hpp/.cpp` | removed |\n')
        (root / 'plants' / 'unlisted.hpp').write_text('')
        (root / 'controllers' / 'newfolder').mkdir()
        (root / 'controllers' / 'newfolder' / 'law.hpp').write_text('')
        (root / 'controllers' / 'README.md').write_text('| [`newfolder/`](newfolder/README.md) | x |\n')
        (root / 'tests' / 'corpus').mkdir()
        (root / 'tests' / 'corpus' / '0a1b').write_text('')
        (root / 'tests' / 'README.md').write_text('| `corpus/` | inputs (data, no README) |\n')
        (root / 'README.md').write_text('## Folder map\n\n```\ncore/ x\n```\n')
        faults = check(root)
        expected = ['core/README.md: names gone.hpp, which does not exist',
                    'core/README.md: names gone.cpp, which does not exist',
                    'plants/README.md: does not name unlisted.hpp',
                    'controllers/newfolder/: no README.md',
                    'README.md folder map: does not name controllers/newfolder/']
        missing = [e for e in expected if e not in faults]
        unexpected = [f for f in faults if f not in expected]
        if missing or unexpected:
            print('self-test failed: missing', missing, 'unexpected', unexpected)
            return 1
        print(f'self-test: the {len(expected)} planted faults were reported, nothing else')
        return 0


def main(argv):
    if argv[1:] == ['--self-test']:
        return self_test()
    if len(argv) != 2:
        print(__doc__)
        return 2
    faults = check(argv[1])
    for f in faults:
        print(f)
    if faults:
        print(f'{len(faults)} README faults')
        return 1
    print('every folder README names its files and the folder map names every folder')
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
