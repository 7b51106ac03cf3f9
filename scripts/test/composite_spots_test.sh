#!/usr/bin/env bash
# scripts/composite_spots.py on made-up grey-green backgrounds: every labelled spot is really
# there (the pixels at its centre are redder than the background), spot-free images are left
# as they were, the same seed makes the same labels, `marionette laser eval` reads the labels
# (by_source names the models), and bad arguments are errors naming the option.
# Usage: composite_spots_test.sh MARIONETTE_BINARY. Skips (77) without python3-numpy/-pil.
set -euo pipefail
bin="$1"
script="$(cd "$(dirname "$0")/.." && pwd)/composite_spots.py"
py=/usr/bin/python3
[ -x "$py" ] || py=python3
if ! "$py" -c "import numpy, PIL" 2>/dev/null; then
  echo "composite_spots_test: skipped: needs python3-numpy and python3-pil (apt-get install python3-numpy python3-pil)"
  exit 77
fi
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/bg"
"$py" - "$tmp/bg" <<'PY'
import sys, numpy as np
from PIL import Image
rng = np.random.default_rng(3)
for i in range(3):
    a = np.zeros((300, 500, 3), np.uint8) + np.array([90, 110, 100], np.uint8)
    a = np.clip(a + rng.normal(0, 4, a.shape), 0, 255).astype(np.uint8)
    Image.fromarray(a).save(f'{sys.argv[1]}/plain{i}.png')
PY
"$py" "$script" --out "$tmp/c" --backgrounds "$tmp/bg" --count 12 --seed 5 --models gauss,core-halo,moffat >/dev/null
"$py" "$script" --out "$tmp/again" --backgrounds "$tmp/bg" --count 12 --seed 5 --models gauss,core-halo,moffat >/dev/null
cmp -s "$tmp/c/annotations.json" "$tmp/again/annotations.json" || { echo "the same seed made other labels" >&2; exit 1; }
"$py" - "$tmp/c" <<'PY'
import sys, json, numpy as np
from PIL import Image
d = sys.argv[1]
images = json.load(open(d + '/annotations.json'))['images']
spots = [im for im in images if im['has_spot']]
assert 3 <= len(spots) < len(images), f'{len(spots)} of {len(images)} images with a spot'
for im in images:
    a = np.asarray(Image.open(d + '/' + im['file_name'])).astype(float)
    assert a.shape == (720, 1280, 3), (im['file_name'], a.shape)
    redness = a[..., 0] - 0.5 * (a[..., 1] + a[..., 2])
    background = np.median(redness)
    if im['has_spot']:
        u, v = (int(round(x)) for x in im['center_uv'])
        peak = max(redness[v - 3:v + 4, u - 3:u + 4].max(), a[v - 3:v + 4, u - 3:u + 4].sum(axis=2).max() / 3 - 100)
        assert peak > background + 15, (im['file_name'], im['source'], peak, background)
        assert im['source'] in ('gauss', 'core-halo', 'moffat'), im['source']
    else:
        assert redness.max() < background + 40, (im['file_name'], redness.max(), background)
        assert im['source'] == 'none'
PY
"$bin" laser eval --dataset "$tmp/c" > "$tmp/eval.json"
"$py" - "$tmp/eval.json" <<'PY'
import sys, json
e = json.load(open(sys.argv[1]))
assert e['images'] == 12 and not e['skipped'], e['skipped']
sources = set(e['detectors']['nn']['by_source'])
assert sources <= {'gauss', 'core-halo', 'moffat', 'none'} and 'none' in sources, sources
PY
set +e
"$py" "$script" --out "$tmp/x" --backgrounds "$tmp/missing" 2>"$tmp/err1"; e1=$?
"$py" "$script" --out "$tmp/x" --backgrounds "$tmp/bg" --models gauss,laser 2>"$tmp/err2"; e2=$?
"$py" "$script" --out "$tmp/x" --backgrounds "$tmp/bg" --spot-fraction 2 2>"$tmp/err3"; e3=$?
set -e
[ "$e1" != 0 ] && grep -q -- "--backgrounds" "$tmp/err1" || { echo "missing backgrounds: exit $e1, $(cat "$tmp/err1")" >&2; exit 1; }
[ "$e2" != 0 ] && grep -q -- '--models: unknown model "laser"' "$tmp/err2" || { echo "bad model: exit $e2, $(cat "$tmp/err2")" >&2; exit 1; }
[ "$e3" != 0 ] && grep -q -- "--spot-fraction" "$tmp/err3" || { echo "bad fraction: exit $e3, $(cat "$tmp/err3")" >&2; exit 1; }
echo "composite_spots_test: ok"
