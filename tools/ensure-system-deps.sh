#!/usr/bin/env bash
# Installs what the build needs from the system and is missing: libclang with clang's builtin
# headers (bindgen, through fmi-sys, parses the FMI 2.0 headers with it), python3 venv support,
# binutils (nm, for the export test) and valgrind (make memcheck). Debian/Ubuntu packages; runs apt-get only when
# something is missing.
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
