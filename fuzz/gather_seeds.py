#!/usr/bin/env python3
"""(Re)writes the seed corpora of the fuzz targets, fuzz/corpus/<target>/seed-*, from examples/
and small hand-written inputs (compact JSON: the fuzzers mutate fewer bytes). Files named
regression-* (inputs that once found a bug) are left alone. Usage: gather_seeds.py [ROOT]"""
import glob
import json
import os
import subprocess
import sys

root = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
corpus = os.path.join(root, 'fuzz', 'corpus')


def write(target, name, data):
    d = os.path.join(corpus, target)
    os.makedirs(d, exist_ok=True)
    if isinstance(data, str):
        data = data.encode()
    with open(os.path.join(d, 'seed-' + name), 'wb') as f:
        f.write(data)


def compact(doc):
    return json.dumps(doc, separators=(',', ':'), ensure_ascii=False)


def load(path):
    with open(path) as f:
        return json.load(f)


for target in ('job_spec', 'experiment', 'calibration_request', 'url_router', 'http', 'utf8', 'checkpoint'):
    for old in glob.glob(os.path.join(corpus, target, 'seed-*')):
        os.remove(old)

# Job specs: every example, and a few broken ones.
specs = {}
for path in sorted(glob.glob(os.path.join(root, 'examples', '*', '*.json'))):
    if '/experiments/' in path:
        continue
    name = os.path.relpath(path, os.path.join(root, 'examples')).replace('/', '-')
    specs[name] = load(path)
    write('job_spec', name, compact(specs[name]))
quick = specs['quick-phi_0.json']
for name, text in {'empty-object': '{}', 'not-json': '{"name":', 'array': '[1,2]', 'null': 'null',
                   'unknown-field': compact(dict(quick, colour='red')),
                   'bad-species': compact(dict(quick, species=[dict(quick['species'][0], diameter_min_m=-1)])),
                   'escaped-keys': compact(dict(quick, **{'a/b~c': 1}))}.items():
    write('job_spec', name, text)

# Experiment documents: the examples, both as an array (the report's form), broken ones.
experiments = {}
for path in sorted(glob.glob(os.path.join(root, 'examples', 'experiments', '*.json'))):
    experiments[os.path.basename(path)] = load(path)
    write('experiment', os.path.basename(path), compact(experiments[os.path.basename(path)]))
first = next(iter(experiments.values()))
write('experiment', 'array', compact(list(experiments.values())))
small = {'name': 'small', 'lab': 'fuzz', 'date': '2026-12-17', 'flume': quick['flume'], 'species': quick['species'],
         'deposit': {'x_m': [0.1, 0.2, 0.3], 'cumulative_percent': {'all': [10, 60, 100], 'small': [10, 60, None]}},
         'runout_m': 0.3, 'repeats': [{'x_m': [0.1, 0.2, 0.3], 'cumulative_percent': {'all': [5, 50, 100]}}]}
write('experiment', 'small', compact(small))
write('experiment', 'decreasing', compact(dict(small, deposit={'x_m': [0.3, 0.2], 'cumulative_percent': {'all': [90, 10]}})))
write('experiment', 'odd-curve-names', compact(dict(small, deposit={'x_m': [0.1, 0.2], 'cumulative_percent': {'a/b': [1, 2], '~': [1, 2]}})))
write('experiment', 'numbers-for-strings', compact(dict(small, name=7, date=20261217)))
write('experiment', 'empty-object', '{}')

# Calibration requests: experiment 1 is the one stored experiment of the harness.
request = {'experiment_id': 1, 'base': quick, 'candidates': ['rolling_resistance'], 'seeds': 2,
           'probe_multiples': [3.0], 'design_levels': 2, 'existing_levels': 1,
           'default_noise': {'quantile_m': 0.01, 'runout_m': 0.02}}
write('calibration_request', 'small', compact(request))
write('calibration_request', 'minimal', compact({'experiment_id': 1, 'base': quick}))
write('calibration_request', 'holdout', compact(dict(request, holdouts=[{'experiment_id': 1, 'base': quick}])))
write('calibration_request', 'unknown-experiment', compact(dict(request, experiment_id=2)))
write('calibration_request', 'bad-types', compact({'experiment_id': '1', 'base': [], 'seeds': 1.5, 'candidates': 'x'}))
write('calibration_request', 'empty-object', '{}')

# Request targets: the first byte picks the method (GET HEAD POST DELETE PUT PATCH, modulo 6).
targets = ['\x00/v1/jobs?state=queued&limit=10', '\x00/v1/jobs/42/result/deposit', '\x02/v1/jobs/7:cancel',
           '\x02/v1/jobs:validate', '\x00/v1/jobs/1/compare/2', '\x01/healthz', '\x03/v1/calibrations/3',
           '\x00/v1/runout?tag=a%20b&tag=c+d', '\x00/v1/experiments/%31', '\x04/v1/jobs', '\x00/%zz',
           '\x00/v1/jobs/{id}\n/v1/jobs/5', '\x00/a/{x}:go\n/a/b:go', '\x00/v1//jobs?=&&a']
for k, t in enumerate(targets):
    write('url_router', '%02d' % k, t)

# Raw HTTP requests (the fuzzer's dictionary is what it finds; these give it the framing).
spec_body = compact(quick)
experiment_body = compact(small)
http = {
    'get-healthz': 'GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n',
    'get-jobs-query': 'GET /v1/jobs?state=queued&limit=2 HTTP/1.1\r\nHost: x\r\n\r\n',
    'head-openapi': 'HEAD /v1/openapi.json HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n',
    'post-job': 'POST /v1/jobs HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: %d\r\n\r\n%s'
                % (len(spec_body.encode()), spec_body),
    'post-validate': 'POST /v1/jobs:validate HTTP/1.1\r\nHost: x\r\nContent-Length: 2\r\n\r\n{}',
    'post-experiment': 'POST /v1/experiments HTTP/1.1\r\nHost: x\r\nContent-Length: %d\r\n\r\n%s'
                       % (len(experiment_body.encode()), experiment_body),
    'post-calibration': 'POST /v1/calibrations HTTP/1.1\r\nHost: x\r\nContent-Length: %d\r\n\r\n%s'
                        % (len(compact(request).encode()), compact(request)),
    'chunked': 'POST /v1/jobs:validate HTTP/1.1\r\nHost: x\r\nTransfer-Encoding: chunked\r\n\r\n1\r\n{\r\n1\r\n}\r\n0\r\n\r\n',
    'pipelined': 'GET /v1/jobs/1 HTTP/1.1\r\nHost: x\r\n\r\nPOST /v1/jobs/1:cancel HTTP/1.1\r\nHost: x\r\nContent-Length: 0\r\n\r\n'
                 'DELETE /v1/jobs/1 HTTP/1.1\r\nHost: x\r\n\r\nGET /v1/jobs/1/result/series HTTP/1.1\r\nHost: x\r\n\r\n',
    'idempotency': 'POST /v1/jobs HTTP/1.1\r\nHost: x\r\nIdempotency-Key: k1\r\nContent-Length: 2\r\n\r\n{}',
    'compare': 'GET /v1/jobs/1/compare/1?format=csv HTTP/1.1\r\nHost: x\r\n\r\n',
    'runout': 'GET /v1/runout?tag=quick HTTP/1.1\r\nHost: x\r\n\r\n',
    'web-root': 'GET / HTTP/1.1\r\nHost: x\r\n\r\n',
    'bad-target': 'GET /%zz HTTP/1.1\r\nHost: x\r\n\r\n',
    'http10': 'GET /metrics HTTP/1.0\r\n\r\n',
}
for name, text in http.items():
    write('http', name, text)

# UTF-8: text of the kinds the programs meet, and broken sequences.
utf8 = {'ascii': b'phi_L 100 %', 'greek': 'Φ_L μ_r α ≥ 0 °'.encode(), 'astral': '𝜇 😀'.encode(),
        'truncated': b'\xce', 'overlong': b'\xc0\xaf \xe0\x80\xaf \xf0\x80\x80\xaf', 'surrogate': b'\xed\xa0\x80',
        'beyond': b'\xf4\x90\x80\x80', 'continuations': b'\x80\xbf\x80', 'mixed': b'a\xff\xceb\xce\xbc'}
for name, data in utf8.items():
    write('utf8', name, data)

subprocess.run([sys.executable, os.path.join(root, 'fuzz', 'make_checkpoint_seeds.py'),
                os.path.join(corpus, 'checkpoint')], check=True)
