#!/usr/bin/env bash
# Collects photographs of cut-out objects (PNGs with transparency: fruit, tools, toys, animals,
# instruments, vehicles) into one directory (symbolic links), for `laser dataset --objects`, from
# the Debian 12 package tuxpaint-stamps-default (Tux Paint's photographic stamps; its drawn
# "cartoon" stamps and the letters and symbols are left out).
# Usage: scripts/collect_objects.sh OUT_DIR [--install] [--root DIR]
#   --install   apt-get install tuxpaint-stamps-default first (as root or through sudo)
#   --root DIR  look under DIR instead of / (the package unpacked with `dpkg -x`)
# Then: marionette laser dataset --out D --count N --backgrounds PHOTOS --photos 0.5 --objects OUT_DIR
set -euo pipefail
. "$(dirname "$0")/collect_common.sh"
collect_parse collect_objects.sh tuxpaint-stamps-default -- "$@"
stamps="$root/usr/share/tuxpaint/stamps"
[ -d "$stamps" ] || { echo "collect_objects.sh: $stamps not found (install tuxpaint-stamps-default, or --install)" >&2; exit 1; }
mkdir -p "$out"
count=0
while IFS= read -r f; do
  rel="${f#"$stamps"/}"
  case "/$rel" in */cartoon/*|/symbols/*) continue ;; esac
  name="$(echo "${rel%.png}" | tr '/' '_').png"
  [ -e "$out/$name" ] || { ln -s "$(readlink -f "$f")" "$out/$name"; count=$((count + 1)); }
done < <(find "$stamps" -name '*.png' -type f | sort)
echo "collect_objects.sh: $count object pictures linked into $out"
