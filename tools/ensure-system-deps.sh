#!/usr/bin/env bash
# Installs what the build needs from the system and is missing: libclang with clang's builtin
# headers (bindgen, through fmi-sys, parses the FMI 2.0 headers with it), python3 venv support,
# binutils (nm, for the export test) and valgrind (make memcheck); and for the other platforms the
# FMUs carry: the MinGW-w64 GCC (win64) and the AArch64 GNU cross GCC with its libc (aarch64-linux),
# Wine and qemu-user, which run the replay tests of those binaries, and the two rust targets
# (rustup); for the ECU core: gcc-arm-none-eabi with newlib, qemu-system-arm and the rust target
# thumbv7em-none-eabihf. Debian/Ubuntu packages; runs apt-get only when something is missing. Without apt-get
# the cross tools are reported and skipped (`make fmus` then builds the host's binary only; the
# platform tests fail and say why); the host's build dependencies are required.
set -euo pipefail

# Another apt-get or dpkg (an unattended upgrade, a second make) may hold the package manager's
# locks. Wait for them, up to APT_LOCK_TIMEOUT seconds (default 600), with a message, instead of
# failing at once; apt-get is also told to wait that long for the dpkg lock itself.
APT_LOCK_TIMEOUT=${APT_LOCK_TIMEOUT:-600}
APT_LOCK_FILES=${APT_LOCK_FILES:-/var/lib/dpkg/lock-frontend /var/lib/dpkg/lock /var/lib/apt/lists/lock /var/cache/apt/archives/lock}

# The first lock file that another process holds (apt and dpkg take fcntl locks, which Python's
# lockf tests without blocking), or nothing.
held_package_lock() {
    python3 - $APT_LOCK_FILES <<'PY'
import fcntl, os, sys
for path in sys.argv[1:]:
    try:
        fd = os.open(path, os.O_RDWR)
    except OSError:
        continue  # absent, or not ours to lock: apt-get reports that itself
    try:
        fcntl.lockf(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        fcntl.lockf(fd, fcntl.LOCK_UN)
    except OSError:
        print(path)
        break
    finally:
        os.close(fd)
PY
}

wait_for_package_lock() {
    local waited=0 held
    while held=$(held_package_lock) && [ -n "$held" ]; do
        if [ "$waited" -ge "$APT_LOCK_TIMEOUT" ]; then
            echo "setup: $held is still held by another package manager after ${APT_LOCK_TIMEOUT} s;" \
                "let it finish (or raise APT_LOCK_TIMEOUT) and run make again" >&2
            exit 1
        fi
        [ "$waited" -eq 0 ] && echo "setup: waiting for another apt-get or dpkg to release $held (up to ${APT_LOCK_TIMEOUT} s)"
        sleep 2
        waited=$((waited + 2))
    done
    [ "$waited" -eq 0 ] || echo "setup: the package manager's lock is free after ${waited} s"
}

if [ "${1:-}" = "--wait-for-lock-only" ]; then
    wait_for_package_lock
    exit 0
fi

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
# The observer core on the ECU targets (make ecu, and its short form in make test): the bare-metal
# Arm GCC with newlib (semihosting) links ecu/run.c, qemu-system-arm runs it on the MPS2 boards.
command -v qemu-system-arm >/dev/null 2>&1 || cross+=(qemu-system-arm)
command -v arm-none-eabi-gcc >/dev/null 2>&1 || cross+=(gcc-arm-none-eabi)
compgen -G '/usr/lib/arm-none-eabi/newlib/thumb/v7e-m+dp/hard/librdimon_nano.a' >/dev/null ||
    cross+=(libnewlib-arm-none-eabi)

add_rust_targets() {
    command -v rustup >/dev/null 2>&1 || { echo "setup: no rustup; the win64 and aarch64-linux binaries are skipped" >&2; return 0; }
    local installed
    installed=$(rustup target list --installed)
    for t in x86_64-pc-windows-gnu aarch64-unknown-linux-gnu thumbv7em-none-eabihf; do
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
wait_for_package_lock
$SUDO apt-get -o DPkg::Lock::Timeout="$APT_LOCK_TIMEOUT" update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get -o DPkg::Lock::Timeout="$APT_LOCK_TIMEOUT" install -y -qq "${need[@]}" >/dev/null
have_libclang || { echo "setup: libclang still not found after installing libclang-dev" >&2; exit 1; }
