#!/usr/bin/env bash
# Installs what CI's sanitizer and fuzzing steps need beyond scripts/install-deps.sh (Debian 12):
# Debian's default clang (14; `clang` gives the clang++ the preset `fuzz` names), its compiler-rt
# (the sanitizer and libFuzzer runtimes that -fsanitize=fuzzer links), llvm-symbolizer (from
# `llvm`) for stack traces with file and line, and libfuzzer-14-dev, the standalone libFuzzer.a
# of the same version (libfuzzer-15-dev would not match clang 14). Needs root or sudo.
set -euo pipefail
packages=(clang llvm libclang-rt-14-dev libfuzzer-14-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-ci-tools: all ${#packages[@]} Debian packages are installed"
  exit 0
fi
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
echo "install-ci-tools: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
