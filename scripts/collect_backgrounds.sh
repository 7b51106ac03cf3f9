#!/usr/bin/env bash
# Collects the photographs SpotNet's shipped weights were trained on as backgrounds into one
# directory (symbolic links), from Debian 12 packages: the OpenCV examples' photos (opencv-doc),
# the KDE, MATE, UKUI and Lomiri wallpapers (photos of nature, rooms and things, and some graphics).
# Usage: scripts/collect_backgrounds.sh OUT_DIR [--install] [--root DIR]
#   --install   apt-get install the five packages first (as root or through sudo)
#   --root DIR  look under DIR instead of / (packages unpacked with `dpkg -x`; lomiri-wallpapers
#               holds one picture, its photos are in lomiri-wallpapers-16.04 and -20.04, which
#               it depends on: unpack those too)
# Then: marionette laser dataset --out D --count N --backgrounds OUT_DIR --photos 0.5 --procedural 0.2
set -euo pipefail
PACKAGES=(opencv-doc plasma-workspace-wallpapers mate-backgrounds ukui-wallpapers lomiri-wallpapers)
. "$(dirname "$0")/collect_common.sh"
collect_parse collect_backgrounds.sh "${PACKAGES[@]}" -- "$@"
mkdir -p "$out"
count=0
link() {  # link FILE NAME: only real photos of some size (not the 13-byte links of wallpaper sizes)
  local src
  src="$(readlink -f "$1")"
  [ -f "$src" ] || return 0
  [ "$(stat -c %s "$src")" -ge 20000 ] || return 0
  [ -e "$out/$2" ] || { ln -s "$src" "$out/$2"; count=$((count + 1)); }
}
is_image() { case "${1,,}" in *.jpg|*.jpeg|*.png) return 0 ;; *) return 1 ;; esac; }

# KDE: the largest picture of each wallpaper.
for d in "$root"/usr/share/wallpapers/*/contents; do
  [ -d "$d" ] || continue
  best="" best_size=0
  while IFS= read -r f; do
    is_image "$f" || continue
    r="$(readlink -f "$f")"; [ -f "$r" ] || continue
    s="$(stat -c %s "$r")"
    if [ "$s" -gt "$best_size" ]; then best="$r" best_size="$s"; fi
  done < <(find "$d" -path "$d/images*" -type f -o -path "$d/images*" -type l)
  [ -n "$best" ] && link "$best" "kde_$(basename "$(dirname "$d")").${best##*.}"
done
# MATE, UKUI and Lomiri backgrounds.
while IFS= read -r f; do is_image "$f" && link "$f" "bg_$(basename "$f")"; done < <(find "$root"/usr/share/backgrounds -type f 2>/dev/null | sort)
# OpenCV's example photos, without its synthetic test images (charts, text, digits, logos).
skip=" chessboard digits gradient opencv-logo ml pca_test1 detect_blob ellipses imageTextN imageTextR text_defocus aloeGT
  left01 right01 notes graf1 graf3 HappyFish lena LinuxLogo WindowsLogo sudoku pic1 pic2 pic3 pic4 pic5 pic6 stuff box
  box_in_scene intersections blox licenseplate_motion alphabet shape_sample markers data01"
skip=" $(echo $skip) "  # one space between names
while IFS= read -r f; do
  is_image "$f" || continue
  case "$f" in */html/*) continue ;; esac
  b="$(basename "$f")"; stem="${b%.*}"
  case "$skip" in *" $stem "*) continue ;; esac
  case "$stem" in left*|right*|Blender*|mask*|trimap*) continue ;; esac
  link "$f" "cv_$b"
done < <(find "$root"/usr/share/doc/opencv-doc/examples -type f 2>/dev/null | sort)
echo "collect_backgrounds.sh: $count photographs linked in $out" >&2
[ "$count" -gt 0 ] || { echo "collect_backgrounds.sh: none found (install with --install: ${PACKAGES[*]})" >&2; exit 1; }
