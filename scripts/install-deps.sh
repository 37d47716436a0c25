#!/usr/bin/env bash
# Installs the Debian 12 packages ompl_cdr needs. Idempotent and quiet when all is present.
#   scripts/install-deps.sh           what the build and the tests need (CI)
#   scripts/install-deps.sh --fuzz    also clang and its libFuzzer runtime, for scripts/fuzz.sh only
set -euo pipefail
packages=(
  build-essential cmake ccache pkg-config
  libompl-dev ompl-demos libfcl-dev libeigen3-dev
  libboost-dev libboost-graph-dev libboost-program-options-dev libboost-serialization-dev
  libboost-filesystem-dev libboost-system-dev
  libcgal-dev liburdfdom-dev libgtest-dev libyaml-cpp-dev libpng-dev nlohmann-json3-dev
  python3 python3-matplotlib sqlite3
  chromium
)
if [ "${1:-}" = "--fuzz" ]; then
  packages+=(clang libclang-rt-14-dev)
elif [ -n "${1:-}" ]; then
  echo "install-deps: unknown option '$1' (--fuzz adds clang for scripts/fuzz.sh)" >&2
  exit 2
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
