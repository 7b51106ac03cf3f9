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
out="" root="" install=0
while [ $# -gt 0 ]; do
  case "$1" in
    --install) install=1 ;;
    --root) root="${2:?--root needs a directory}"; shift ;;
    -*) echo "collect_objects.sh: unknown option $1" >&2; exit 2 ;;
    *) out="$1" ;;
  esac
  shift
done
[ -n "$out" ] || { echo "usage: scripts/collect_objects.sh OUT_DIR [--install] [--root DIR]" >&2; exit 2; }
if [ "$install" = 1 ]; then
  sudo_cmd=""; [ "$(id -u)" = 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get install -y --no-install-recommends tuxpaint-stamps-default
fi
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
