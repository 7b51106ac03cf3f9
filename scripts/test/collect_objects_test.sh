#!/usr/bin/env bash
# scripts/collect_objects.sh on a made-up package tree (--root): every photographic stamp linked
# under a name made from its path, the "cartoon" stamps and the symbols left out; a tree without
# the package is an error; a missing OUT_DIR or an unknown option is a usage error.
set -euo pipefail
script="$(cd "$(dirname "$0")/.." && pwd)/collect_objects.sh"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
s="$tmp/root/usr/share/tuxpaint/stamps"
blob() { mkdir -p "$(dirname "$1")"; head -c 100 /dev/zero > "$1"; }
blob "$s/food/fruit/apple_red.png"
blob "$s/animals/birds/owl.png"
blob "$s/animals/birds/cartoon/tweety.png"
blob "$s/symbols/math/plus.png"
blob "$s/food/fruit/notes.txt"
"$script" "$tmp/out" --root "$tmp/root" >/dev/null
got="$(cd "$tmp/out" && ls | tr '\n' ' ')"
want="animals_birds_owl.png food_fruit_apple_red.png "
[ "$got" = "$want" ] || { echo "linked: '$got', expected: '$want'" >&2; exit 1; }
[ "$(readlink -f "$tmp/out/food_fruit_apple_red.png")" = "$(readlink -f "$s/food/fruit/apple_red.png")" ] ||
  { echo "food_fruit_apple_red.png does not point at the stamp" >&2; exit 1; }
if "$script" "$tmp/none" --root "$tmp/empty" 2>/dev/null; then echo "expected an error without the package" >&2; exit 1; fi
set +e
"$script" --root "$tmp/root" 2>/dev/null; no_out=$?
"$script" "$tmp/out2" --bogus 2>/dev/null; bogus=$?
set -e
[ "$no_out" = 2 ] && [ "$bogus" = 2 ] || { echo "usage errors: exit $no_out and $bogus, expected 2" >&2; exit 1; }
echo "collect_objects_test: ok"
