#!/usr/bin/env bash
# Installs the Debian packages minav needs, only those that are missing. Safe to run again.
#   scripts/install-deps.sh            build, test and plotting dependencies
#   scripts/install-deps.sh --visp     also ViSP's MI tracker, for the side-by-side benchmark
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libbullet-dev libosmesa6-dev libegl-dev libgl-dev libopencv-dev libeigen3-dev libassimp-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libgtest-dev libbenchmark-dev libpng-dev
  libjpeg-dev
  # Fuzzing (./dev fuzz): clang, libFuzzer, the sanitizer runtimes and llvm-symbolizer.
  clang-14 libfuzzer-14-dev libclang-rt-14-dev llvm-14
  python3 python3-matplotlib python3-numpy time
  # The world generator (tools/worldgen): its photographs and filters.
  python3-skimage python3-scipy python3-pil
  # Sweeps: a private Slurm cluster for the Slurm backend's test, Chromium for the report page's.
  slurmctld slurmd slurm-client munge chromium
)
for arg in "$@"; do
  case "$arg" in
    --visp) packages+=(libvisp-tt-mi-dev) ;;
    -h|--help) sed -n '2,4p' "$0"; exit 0 ;;
    *) echo "install-deps.sh: unknown option '$arg' (expected --visp)" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)
  [ "$status" = "installed" ] || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: not root and no sudo; install: ${missing[*]}" >&2; exit 1; }
  sudo="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
# Only refresh the package lists when they were never fetched or are older than a day.
if [ -z "$(find /var/lib/apt/lists -maxdepth 1 -name '*Packages*' -mmin -1440 2>/dev/null | head -n 1)" ]; then
  $sudo apt-get update -q
fi
$sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
