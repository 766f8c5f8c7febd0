#!/usr/bin/env python3
"""Validates every shipped scenario against the JSON Schema `smcverify schema KIND` writes, with an
independent validator (python3-jsonschema, draft 2020-12), and checks that the schema is not
permissive: each file with an unknown key, a wrong format version or a required section removed must
fail validation, and so must each file with one number set below its declared minimum.

  validate_scenarios.py SMCVERIFY SCENARIO_DIR     exit 1 listing every file or mutant that is wrong
"""
import json
import pathlib
import re
import subprocess
import sys

import jsonschema
import yaml


class Yaml12Loader(yaml.SafeLoader):
    """YAML 1.2 numbers, as yaml-cpp reads them (1e-4 and 1.0e10 are floats, not text)."""


Yaml12Loader.add_implicit_resolver(
    'tag:yaml.org,2002:float',
    re.compile(r'^[-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?$|^[-+]?\.(inf|Inf|INF)$|^\.(nan|NaN|NAN)$'),
    list('-+0123456789.'))


def errors(validator, document):
    return [f"{'/'.join(map(str, e.absolute_path)) or 'top level'}: {e.message}" for e in validator.iter_errors(document)]


def below_its_minimum(doc, schema):
    """The document with the first number that has a lower limit in the schema set below it, or None."""
    for section, value in doc.items():
        sub = schema.get('properties', {}).get(section, {})
        if not isinstance(value, dict) or 'properties' not in sub:
            continue
        for key, x in value.items():
            rule = sub['properties'].get(key, {})
            low = rule.get('exclusiveMinimum', rule.get('minimum'))
            if isinstance(x, (int, float)) and not isinstance(x, bool) and low is not None:
                return f'{section}.{key} below its minimum', dict(doc, **{section: dict(value, **{key: low - 1})})
    return None


def main(binary, folder):
    kinds = subprocess.run([binary, 'schema', '--kinds'], check=True, capture_output=True, text=True).stdout.split()
    validators = {}
    for kind in kinds:
        schema = json.loads(subprocess.run([binary, 'schema', kind], check=True, capture_output=True, text=True).stdout)
        jsonschema.Draft202012Validator.check_schema(schema)
        validators[kind] = jsonschema.Draft202012Validator(schema)
    faults = []
    files = sorted(pathlib.Path(folder).glob('*.yaml'))
    seen = set()
    for path in files:
        doc = yaml.load(path.read_text(), Loader=Yaml12Loader)
        kind = doc.get('kind')
        if kind not in validators:
            faults.append(f'{path.name}: kind {kind!r} has no schema')
            continue
        seen.add(kind)
        v = validators[kind]
        faults += [f'{path.name}: {e}' for e in errors(v, doc)]
        required = [k for k in v.schema.get('required', []) if k not in ('kind', 'format_version', 'name')]
        mutants = {'an unknown key': dict(doc, not_a_key=1), 'format_version 2': dict(doc, format_version=2)}
        if required:
            mutants[f'no {required[0]}'] = {k: x for k, x in doc.items() if k != required[0]}
        low = below_its_minimum(doc, v.schema)
        if low:
            mutants[low[0]] = low[1]
        for what, mutant in mutants.items():
            if not errors(v, mutant):
                faults.append(f'{path.name} with {what}: the schema accepts it')
    faults += [f'no shipped scenario of kind {k}' for k in kinds if k not in seen]
    for f in faults:
        print(f, file=sys.stderr)
    print(f'{len(files)} scenarios of {len(seen)} kinds validated, {len(faults)} faults')
    return 1 if faults else 0


if __name__ == '__main__':
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2]))
