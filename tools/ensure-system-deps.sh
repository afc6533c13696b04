#!/usr/bin/env bash
# Installs what the build needs from the system and is missing: libclang with clang's builtin
# headers (bindgen, through fmi-sys, parses the FMI 2.0 headers with it), python3 venv support,
# binutils (nm, for the export test) and valgrind (make memcheck); and for the other platforms the
# FMUs carry: the MinGW-w64 GCC (win64) and the AArch64 GNU cross GCC with its libc (aarch64-linux),
# Wine and qemu-user, which run the replay tests of those binaries, and the two rust targets
# (rustup). Debian/Ubuntu packages; runs apt-get only when something is missing. Without apt-get
# the cross tools are reported and skipped (`make fmus` then builds the host's binary only; the
# platform tests fail and say why); the host's build dependencies are required.
set -euo pipefail

need=()
have_libclang() {
    # libclang itself (not libclang-cpp) and clang's builtin headers, which bindgen needs too.
    compgen -G '/usr/lib/llvm-*/lib/libclang.so*' >/dev/null &&
        compgen -G '/usr/lib/llvm-*/lib/clang/*/include/stddef.h' >/dev/null
}
have_libclang || need+=(libclang-dev)
command -v nm >/dev/null 2>&1 || need+=(binutils)
command -v valgrind >/dev/null 2>&1 || need+=(valgrind)
python3 -c 'import venv, ensurepip' >/dev/null 2>&1 || need+=(python3-venv)

cross=()
command -v x86_64-w64-mingw32-gcc >/dev/null 2>&1 || cross+=(gcc-mingw-w64-x86-64)
command -v wine >/dev/null 2>&1 || cross+=(wine64)
command -v qemu-aarch64 >/dev/null 2>&1 || cross+=(qemu-user)
command -v aarch64-linux-gnu-gcc >/dev/null 2>&1 || cross+=(gcc-aarch64-linux-gnu)
[ -e /usr/aarch64-linux-gnu/lib/libc.so ] || cross+=(libc6-dev-arm64-cross)

add_rust_targets() {
    command -v rustup >/dev/null 2>&1 || { echo "setup: no rustup; the win64 and aarch64-linux binaries are skipped" >&2; return 0; }
    local installed
    installed=$(rustup target list --installed)
    for t in x86_64-pc-windows-gnu aarch64-unknown-linux-gnu; do
        grep -qx "$t" <<<"$installed" || { echo "setup: rustup target add $t"; rustup target add "$t" >/dev/null; }
    done
}
add_rust_targets

if ! command -v apt-get >/dev/null 2>&1 && [ ${#cross[@]} -gt 0 ]; then
    echo "setup: no apt-get here; skipping the cross tools ${cross[*]} (make fmus builds the host's binary only)" >&2
    cross=()
fi
need+=("${cross[@]}")

if [ ${#need[@]} -eq 0 ]; then
    exit 0
fi
echo "setup: installing system packages: ${need[*]}"
if [ "$(id -u)" -ne 0 ]; then
    SUDO=sudo
else
    SUDO=
fi
if ! command -v apt-get >/dev/null 2>&1; then
    echo "setup: no apt-get here; install ${need[*]} (libclang for bindgen) by hand" >&2
    exit 1
fi
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${need[@]}" >/dev/null
have_libclang || { echo "setup: libclang still not found after installing libclang-dev" >&2; exit 1; }
