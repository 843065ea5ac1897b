#!/usr/bin/env bash
# Installs what the FMUs' platforms need (idempotent; apt-get needs root, as on CI):
#   bash ci/toolchains.sh build   the Rust target x86_64-pc-windows-gnu and mingw-w64 (win64 binaries)
#   bash ci/toolchains.sh test    the same, plus gcc and valgrind (C host, leak checks) and wine
#                                 (runs the Windows binaries under the mingw-built C host)
# Without them, `exosim pack --platforms linux64` still packs Linux-only FMUs.
set -euo pipefail
what="${1:-build}"
packages=()
command -v x86_64-w64-mingw32-gcc >/dev/null || packages+=(gcc-mingw-w64-x86-64)
if [ "$what" = test ]; then
  command -v gcc >/dev/null || packages+=(gcc)
  command -v valgrind >/dev/null || packages+=(valgrind)
  command -v wine >/dev/null || packages+=(wine64 wine)
fi
if [ ${#packages[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "ci/toolchains.sh: missing ${packages[*]}; install them as root: apt-get install ${packages[*]}" >&2
    exit 1
  fi
  echo "installing ${packages[*]}" >&2
  (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${packages[@]}") >&2
fi
target=x86_64-pc-windows-gnu
libdir="$(rustc --print target-libdir --target "$target" 2>/dev/null || true)"
if ! ls "$libdir"/libstd-* >/dev/null 2>&1; then
  if ! command -v rustup >/dev/null; then
    echo "ci/toolchains.sh: the Rust standard library for $target is missing and there is no rustup" \
      "to install it (a distribution's Rust: install its package for $target, e.g. Debian's" \
      "libstd-rust-dev-windows)" >&2
    exit 1
  fi
  echo "installing the Rust target $target" >&2
  rustup target add "$target" >&2
fi
