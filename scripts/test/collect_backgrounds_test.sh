#!/usr/bin/env bash
# scripts/collect_backgrounds.sh on a made-up package tree (--root): the largest picture of each
# KDE wallpaper (through its symbolic links), every MATE/UKUI background, OpenCV's photos but
# not its synthetic test images, nothing under 20 KB; a tree without photos is an error.
set -euo pipefail
script="$(cd "$(dirname "$0")/.." && pwd)/collect_backgrounds.sh"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
r="$tmp/root"
blob() { mkdir -p "$(dirname "$1")"; head -c "$2" /dev/zero > "$1"; }
blob "$r/usr/share/wallpapers/Lake/contents/images/5120x2880.jpg" 40000
blob "$r/usr/share/wallpapers/Lake/contents/images_dark/3840x2160.jpg" 30000
ln -s 5120x2880.jpg "$r/usr/share/wallpapers/Lake/contents/images/1920x1080.jpg"
blob "$r/usr/share/wallpapers/Lake/contents/screenshot.png" 50000   # not under images*
blob "$r/usr/share/backgrounds/mate/Garden.jpg" 25000
blob "$r/usr/share/backgrounds/tiny.png" 1000
blob "$r/usr/share/doc/opencv-doc/examples/data/home.jpg" 30000
blob "$r/usr/share/doc/opencv-doc/examples/data/chessboard.png" 30000
blob "$r/usr/share/doc/opencv-doc/examples/data/left03.jpg" 30000
blob "$r/usr/share/doc/opencv-doc/opencv4/html/figure.png" 30000
"$script" "$tmp/out" --root "$r" 2>/dev/null
got="$(cd "$tmp/out" && ls | tr '\n' ' ')"
want="bg_Garden.jpg cv_home.jpg kde_Lake.jpg "
[ "$got" = "$want" ] || { echo "linked: '$got', expected: '$want'" >&2; exit 1; }
[ "$(readlink -f "$tmp/out/kde_Lake.jpg")" = "$(readlink -f "$r/usr/share/wallpapers/Lake/contents/images/5120x2880.jpg")" ] ||
  { echo "kde_Lake.jpg is not the largest picture" >&2; exit 1; }
if "$script" "$tmp/none" --root "$tmp/empty" 2>/dev/null; then echo "expected an error without photos" >&2; exit 1; fi
echo "collect_backgrounds_test: ok"
