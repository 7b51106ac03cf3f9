# Shared by the collect_*.sh scripts (sourced, not run): their command line and --install step.
# collect_parse NAME PACKAGE... -- ARGS...: reads OUT_DIR [--install] [--root DIR] from ARGS into
# `out`, `root`, and installs PACKAGE... first (as root or through sudo) when --install is given.
collect_parse() {
  local name="$1"; shift
  local packages=()
  while [ $# -gt 0 ] && [ "$1" != "--" ]; do packages+=("$1"); shift; done
  [ $# -gt 0 ] && shift
  out="" root=""
  local install=0
  while [ $# -gt 0 ]; do
    case "$1" in
      --install) install=1 ;;
      --root) root="${2:?--root needs a directory}"; shift ;;
      -*) echo "$name: unknown option $1" >&2; exit 2 ;;
      *) out="$1" ;;
    esac
    shift
  done
  [ -n "$out" ] || { echo "usage: scripts/$name OUT_DIR [--install] [--root DIR]" >&2; exit 2; }
  if [ "$install" = 1 ]; then
    local sudo_cmd=""; [ "$(id -u)" = 0 ] || sudo_cmd="sudo"
    $sudo_cmd apt-get install -y --no-install-recommends "${packages[@]}"
  fi
}
