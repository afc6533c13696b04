/* The observer core on a Cortex-M under QEMU (semihosting): reads the parameters and a recorded
 * run's inputs from the host's files, steps the core through the C API once per sample, writes
 * every sample's rfo_outputs back, and prints what it measured: the storage, the stack's
 * high-water mark (a painted stack) and the instructions of rfo_init and of the steps (QEMU's
 * -icount shift=0 makes its clock count instructions; SysTick counts that clock, and a loop of
 * known length calibrates instructions per tick).
 *
 * The files, in QEMU's working directory:
 *   params.bin   an rfo_params, raw
 *   inputs.bin   a double n, then n rfo_inputs, raw
 *   outputs.bin  written: n rfo_outputs, raw
 * Built with -DRFO_TABLES and a generated rfo_tables.c, the observer uses gain tables computed on
 * the host (rfo_init_tables) instead of designing them (rfo_init); with -DRFO_F32 and an
 * rfo_tables_f32 it is the f32 observer (rfo_init_tables_f32), with -DRFO_F32 -DRFO_F32_DESIGN the
 * f32 paper's observer designed on the target (rfo_init_f32): the inputs are rounded to float
 * before the step, outputs.bin holds rfo_outputs_f32. */
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "rfo.h"

extern uint32_t __stack_bottom, __stack_top;
extern volatile uint32_t systick_wraps;

#define PAINT 0xC5A5C5A5u
#define SYST_CSR (*(volatile uint32_t *)0xE000E010u)
#define SYST_RVR (*(volatile uint32_t *)0xE000E014u)
#define SYST_CVR (*(volatile uint32_t *)0xE000E018u)

/* The instance's static RAM: designed on the target by rfo_init, or (RFO_TABLES) around gain
   tables computed on the host and linked in as a constant (rfo_tables.c, in flash). */
#if defined(RFO_F32)
static rfo_observer_f32 observer;
#ifdef RFO_F32_DESIGN
#define INIT(p, m, n) rfo_init_f32(&observer, (p), (m), (n))
#else
extern const rfo_tables_f32 rfo_tables_data;
#define INIT(p, m, n) rfo_init_tables_f32(&observer, (p), &rfo_tables_data, (m), (n))
#endif
#define STEP(u, y) rfo_step_f32(&observer, (u), (y))
#define SIZE() rfo_observer_f32_size()
typedef rfo_inputs_f32 step_inputs;
typedef rfo_outputs_f32 step_outputs;
#elif defined(RFO_TABLES)
extern const rfo_tables rfo_tables_data;
static rfo_observer_flash observer;
#define INIT(p, m, n) rfo_init_tables(&observer, (p), &rfo_tables_data, (m), (n))
#define STEP(u, y) rfo_step_tables(&observer, (u), (y))
#define SIZE() rfo_observer_flash_size()
#else
static rfo_observer observer;
#define INIT(p, m, n) rfo_init(&observer, (p), (m), (n))
#define STEP(u, y) rfo_step(&observer, (u), (y))
#define SIZE() rfo_observer_size()
#endif
#ifndef RFO_F32
typedef rfo_inputs step_inputs;
typedef rfo_outputs step_outputs;
#endif

/* A record's sample as the step takes it: for the f32 observer rounded to float, the rotor angle
   split into whole turns (phi_ro_base) and the rest (rfo-ecu's replay example splits it alike). */
#ifdef RFO_F32
#include <math.h>
static step_inputs to_step(const rfo_inputs *d) {
    const double turn = 6.283185307179586;
    float base = (float)(turn * floor(d->phi_ro / turn + 0.5));
    step_inputs u = {(float)d->T_em, (float)d->T_sen, (float)(d->phi_ro - (double)base), (float)d->omega_ro,
                     (float)d->v_x, (float)d->a_y, (float)d->omega_z, base};
    return u;
}
#else
static step_inputs to_step(const rfo_inputs *d) { return *d; }
#endif

static uint64_t ticks(void) {
    uint32_t wraps, value;
    do {
        wraps = systick_wraps;
        value = SYST_CVR;
    } while (wraps != systick_wraps);
    return (uint64_t)wraps * 0x1000000u + (0xFFFFFFu - value);
}

/* Paints the free stack below the caller's frame (with a margin for this function's own). */
static void __attribute__((noinline)) paint(void) {
    uint32_t here;
    uint32_t *p = &__stack_bottom;
    uint32_t *limit = (uint32_t *)((uintptr_t)&here - 256);
    while (p < limit) *p++ = PAINT;
}

/* Bytes of stack used since the last paint. */
static uint32_t high_water(void) {
    uint32_t *p = &__stack_bottom;
    while (p < &__stack_top && *p == PAINT) p++;
    return (uint32_t)((uintptr_t)&__stack_top - (uintptr_t)p);
}

/* 2 instructions per iteration (subs, bne). */
static void __attribute__((noinline)) known_loop(uint32_t n) {
    __asm volatile("1: subs %0, %0, #1\n\tbne 1b" : "+r"(n) : : "cc");
}

static int read_all(const char *path, void *buf, size_t size) {
    FILE *f = fopen(path, "rb");
    if (!f) {
        fprintf(stderr, "rfo-ecu: cannot open %s\n", path);
        return -1;
    }
    size_t got = fread(buf, 1, size, f);
    fclose(f);
    if (got != size) fprintf(stderr, "rfo-ecu: %s holds %u bytes, expected %u\n", path, (unsigned)got, (unsigned)size);
    return got == size ? 0 : -1;
}

int main(void) {
    SYST_RVR = 0xFFFFFFu;
    SYST_CVR = 0;
    SYST_CSR = 7; /* processor clock, interrupt on wrap, on */
    while (SYST_CVR == 0) {
    } /* counting: the first reload is done */
    const uint32_t loops = 1000000;
    uint64_t t0 = ticks();
    known_loop(loops);
    uint64_t calibration = ticks() - t0;
    if (calibration == 0) {
        fprintf(stderr, "rfo-ecu: SysTick does not count (run QEMU with -icount shift=0)\n");
        return 2;
    }

    /* The file names come from the host's environment of this run (fixed names in the cwd). */
    static rfo_params params;
    if (read_all("params.bin", &params, sizeof params)) {
        fprintf(stderr, "rfo-ecu: cannot read params.bin\n");
        return 2;
    }
    FILE *in = fopen("inputs.bin", "rb");
    FILE *out = fopen("outputs.bin", "wb");
    double count;
    if (!in || !out || fread(&count, sizeof count, 1, in) != 1) {
        fprintf(stderr, "rfo-ecu: cannot open inputs.bin / outputs.bin\n");
        return 2;
    }
    char message[160];
    paint();
    t0 = ticks();
    int32_t rc = INIT(&params, message, sizeof message);
    uint64_t init_ticks = ticks() - t0;
    uint32_t init_stack = high_water();
    if (rc != RFO_OK) {
        fprintf(stderr, "rfo-ecu: init: %d %s\n", (int)rc, message);
        return 2;
    }
    paint();
    uint64_t step_ticks = 0, worst = 0;
    uint32_t n = (uint32_t)count, events = 0;
    for (uint32_t k = 0; k < n; k++) {
        rfo_inputs d;
        step_outputs y;
        if (fread(&d, sizeof d, 1, in) != 1) {
            fprintf(stderr, "rfo-ecu: inputs.bin ends at sample %u of %u\n", (unsigned)k, (unsigned)n);
            return 2;
        }
        step_inputs u = to_step(&d);
        t0 = ticks();
        rc = STEP(&u, &y);
        uint64_t dt = ticks() - t0;
        step_ticks += dt;
        if (dt > worst) worst = dt;
        if (rc < 0) {
            fprintf(stderr, "rfo-ecu: rfo_step at sample %u: %d\n", (unsigned)k, (int)rc);
            return 2;
        }
        events += rc == RFO_EVENT;
        fwrite(&y, sizeof y, 1, out);
    }
    uint32_t step_stack = high_water();
    fclose(in);
    fclose(out);
    /* One line for the host to parse, integers only (the host scales the ticks to instructions:
     * calibration_instructions per calibration_ticks). */
    printf("rfo-ecu: samples %lu events %lu observer_bytes %lu static_bytes %lu stack_init %lu stack_step %lu "
           "calibration_instructions %lu calibration_ticks %lu init_ticks %lu step_ticks %lu step_ticks_max %lu\n",
           (unsigned long)n, (unsigned long)events, (unsigned long)SIZE(),
           (unsigned long)sizeof observer, (unsigned long)init_stack, (unsigned long)step_stack,
           (unsigned long)(2 * loops), (unsigned long)calibration, (unsigned long)init_ticks,
           (unsigned long)step_ticks, (unsigned long)worst);
    return 0;
}
