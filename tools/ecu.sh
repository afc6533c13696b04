#!/usr/bin/env bash
# Builds the observer core's C API as a static library for a Cortex-M (thumbv7em-none-eabihf)
# and links ecu/run.c against it with Debian's arm-none-eabi-gcc and newlib (semihosting):
#   tools/ecu.sh m7   Cortex-M7, double-precision FPU (QEMU's mps2-an500)
#   tools/ecu.sh m4   Cortex-M4F, single-precision FPU; f64 in software (mps2-an386)
#   tools/ecu.sh m7 TABLES.c   the program with gain tables computed on the host (rfo_init_tables)
#   tools/ecu.sh m4 TABLES_F32.c f32   the f32 observer around float tables (rfo_init_tables_f32)
#   tools/ecu.sh m4 - f32   the f32 paper's observer, designed on the target (rfo_init_f32)
# Writes target/ecu/<cpu>/librfo_ecu.a and target/ecu/<cpu>/run.elf (run-tables.elf with TABLES.c,
# run-f32.elf with f32, run-f32-design.elf with - and f32).
set -euo pipefail
cd "$(dirname "$0")/.."
cpu=${1:?usage: tools/ecu.sh m7|m4 [TABLES.c [f32]]}
tables=${2:-}
precision=${3:-f64}
case "$cpu" in
    m7) rust_cpu=cortex-m7; gcc_cpu=(-mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard) ;;
    m4) rust_cpu=cortex-m4; gcc_cpu=(-mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard) ;;
    *) echo "tools/ecu.sh: unknown cpu $cpu (m7 or m4)" >&2; exit 2 ;;
esac
out=target/ecu/$cpu
mkdir -p "$out"
# Every crate of the graph for the CPU (its FPU), the ecu profile (panic = abort).
RUSTFLAGS="-C target-cpu=$rust_cpu" cargo rustc --quiet -p rfo-ecu --profile ecu --target thumbv7em-none-eabihf \
    --target-dir "$out/cargo" --crate-type staticlib
cp "$out/cargo/thumbv7em-none-eabihf/ecu/librfo_ecu.a" "$out/librfo_ecu.a"
if [ "$tables" = - ] && [ "$precision" = f32 ]; then
    extra=(-DRFO_F32 -DRFO_F32_DESIGN); program=run-f32-design
elif [ -n "$tables" ] && [ "$precision" = f32 ]; then
    extra=(-DRFO_F32 "$tables"); program=run-f32
elif [ -n "$tables" ]; then
    extra=(-DRFO_TABLES "$tables"); program=run-tables
else
    extra=(); program=run
fi
arm-none-eabi-gcc "${gcc_cpu[@]}" -mthumb -O2 -std=c11 -Wall -Wextra -Werror -Irfo-ecu/include \
    -nostartfiles -T ecu/mps2.ld --specs=nano.specs --specs=rdimon.specs -Wl,--gc-sections -Wl,--no-warn-execstack \
    -Wl,-Map="$out/$program.map" -o "$out/$program.elf" ecu/startup.c ecu/run.c "${extra[@]}" "$out/librfo_ecu.a" -lm
