#!/usr/bin/env bash
# Installs the Debian packages nspg builds with. Run as root (or with sudo).
# Eigen, Boost, urdfdom, Pinocchio and Coal are NOT taken from Debian: they come
# from the pinned PyPI wheels in requirements.txt (one copy of each library).
set -euo pipefail

PACKAGES=(
  g++ make cmake ninja-build pkg-config python3-venv
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libbenchmark-dev clang-format
  libcpp-httplib-dev libmeshoptimizer-dev libompl-dev
  chromium
)
# The viewer (viewer/, docs/viewer.md) builds and tests with Node.js and npm. A Node.js
# from elsewhere (e.g. NodeSource's, which bundles npm and conflicts with Debian's npm
# package) is kept; Debian's nodejs and npm come in only for what is missing.
command -v node >/dev/null 2>&1 || PACKAGES+=(nodejs)
command -v npm >/dev/null 2>&1 || PACKAGES+=(npm)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "nspg: missing Debian packages: ${missing[*]}" >&2
  echo "nspg: run 'sudo scripts/install-system-deps.sh' (or install them with apt-get) and retry." >&2
  exit 1
fi
echo "nspg: installing Debian packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
