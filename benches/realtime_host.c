/* The real-time mode's cost per fmi2DoStep, measured as a real-time rig would see it: a plain C
 * host over dlopen (no FMI header), EpsPlant with `realtime` on, the bench torque sweep (0-3 Hz,
 * 0.4 N m, repeated every 30 s) against the bench spring, and the wall time of every fmi2DoStep
 * (clock_gettime, CLOCK_MONOTONIC). Prints the median, p99.9 and maximum over the steps and the
 * integrator steps the FMU counted.
 *
 *     benches/realtime_host <folder of the unzipped EpsPlant.fmu> <step s> <substeps> <steps> [solver]
 *
 * `make bench` builds and runs it (validation/realtime_bench.py). */
#include "../examples/c/fmi2_host.h"
#include <sys/mman.h>
#include <unistd.h>
#include <time.h>

static int by_value(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* What a real-time rig does before it runs: memory locked, so no page fault lands in a step.
 * (No real-time priority: on this 2-core virtual machine a SCHED_FIFO loop starves the kernel's
 * own threads and stalls the machine.) */
static void realtime_process(char *what, size_t size) {
    snprintf(what, size, "%s", mlockall(MCL_CURRENT | MCL_FUTURE) == 0 ? "memory locked" : "memory not locked");
}

/* The machine's own jitter: a fixed chain of dependent multiply-adds (the same work on every
 * call, no memory traffic) timed as fmi2DoStep is. Its p99.9 over its median is what this
 * machine gives any constant work; the FMU's ratio can only be judged against it. */
static double fixed_work(long iterations) {
    volatile double seed = 1.0;
    double x = seed;
    for (long i = 0; i < iterations; i++) x = x * 0.999999 + 1e-7;
    return x;
}

static double elapsed_ns(struct timespec a, struct timespec b) {
    return (double)(b.tv_sec - a.tv_sec) * 1e9 + (double)(b.tv_nsec - a.tv_nsec);
}

int main(int argc, char **argv) {
    if (argc < 5) {
        fprintf(stderr, "usage: %s <folder of the unzipped EpsPlant.fmu> <step s> <substeps> <steps> [solver]\n", argv[0]);
        return 2;
    }
    const double h = atof(argv[2]);
    const int substeps = atoi(argv[3]);
    const long steps = atol(argv[4]);
    const int solver = argc > 5 ? atoi(argv[5]) : 0; /* 0: the FMU's default */
    char path[4096], guid[128];
    snprintf(path, sizeof path, "%s/modelDescription.xml", argv[1]);
    char *xml = read_file(path);
    if (!xml || !attribute(strstr(xml, "<fmiModelDescription"), "guid", guid, sizeof guid)) {
        fprintf(stderr, "realtime_host: cannot read the GUID from %s\n", path);
        return 1;
    }
    const char *names[] = {"T_ha", "T_em_ref", "F_r", "x_r", "v_r", "realtime", "realtime_substeps", "solver_steps", "solver"};
    fmi2ValueReference vr[9];
    for (int i = 0; i < 9; i++) {
        long v = value_reference(xml, names[i]);
        if (v < 0) {
            fprintf(stderr, "realtime_host: %s has no variable %s\n", path, names[i]);
            return 1;
        }
        vr[i] = (fmi2ValueReference)v;
    }
    snprintf(path, sizeof path, "%s/binaries/linux64/EpsPlant.so", argv[1]);
    void *lib = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "realtime_host: %s\n", dlerror());
        return 1;
    }
    Instantiate instantiate = (Instantiate)symbol(lib, "fmi2Instantiate");
    SetupExperiment setup = (SetupExperiment)symbol(lib, "fmi2SetupExperiment");
    ComponentOnly enter = (ComponentOnly)symbol(lib, "fmi2EnterInitializationMode");
    ComponentOnly exit_init = (ComponentOnly)symbol(lib, "fmi2ExitInitializationMode");
    SetReal set_real = (SetReal)symbol(lib, "fmi2SetReal");
    GetReal get_real = (GetReal)symbol(lib, "fmi2GetReal");
    SetInts set_boolean = (SetInts)symbol(lib, "fmi2SetBoolean");
    SetInts set_integer = (SetInts)symbol(lib, "fmi2SetInteger");
    GetInts get_integer = (GetInts)symbol(lib, "fmi2GetInteger");
    DoStep do_step = (DoStep)symbol(lib, "fmi2DoStep");
    FreeInstance free_instance = (FreeInstance)symbol(lib, "fmi2FreeInstance");
    fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};
    fmi2Component c = instantiate("rt", fmi2CoSimulation, guid, NULL, &callbacks, 0, 0);
    if (!c) return 1;
    const int on = 1;
    CHECK(setup(c, 0, 0.0, 0.0, 0, 0.0));
    CHECK(enter(c));
    CHECK(set_boolean(c, &vr[5], 1, &on));
    CHECK(set_integer(c, &vr[6], 1, &substeps));
    if (solver) CHECK(set_integer(c, &vr[8], 1, &solver));
    CHECK(exit_init(c));
    double *cost = malloc(sizeof(double) * (size_t)steps);
    if (!cost) return 1;
    memset(cost, 0, sizeof(double) * (size_t)steps); /* no page fault inside the loop */
    char process[128];
    realtime_process(process, sizeof process);
    fmi2Real y[2];
    const double period = 30.0, sweep = 0.5 * 3.0 / period;
    for (long k = 0; k < steps; k++) {
        const double t = (double)k * h, tau = fmod(t, period);
        CHECK(get_real(c, &vr[3], 2, y));
        fmi2Real u[3] = {0.0, 0.4 * sin(2.0 * M_PI * sweep * tau * tau), 9.0e4 * y[0] + 2.9e3 * y[1]};
        CHECK(set_real(c, vr, 3, u));
        struct timespec a, b;
        clock_gettime(CLOCK_MONOTONIC, &a);
        fmi2Status s = do_step(c, t, h, 1);
        clock_gettime(CLOCK_MONOTONIC, &b);
        if (s != fmi2OK) {
            fprintf(stderr, "realtime_host: fmi2DoStep at t = %g returned %d\n", t, (int)s);
            return 1;
        }
        cost[k] = elapsed_ns(a, b);
    }
    int counted = 0;
    CHECK(get_integer(c, &vr[7], 1, &counted));
    qsort(cost, (size_t)steps, sizeof(double), by_value);
    printf("step %g s, substeps %d, %ld steps: median %.0f ns, p99.9 %.0f ns, max %.0f ns per fmi2DoStep; "
           "%d integrator steps (%.3f per step); %s\n",
           h, substeps, steps, cost[steps / 2], cost[(long)(0.999 * (double)steps)], cost[steps - 1], counted,
           (double)counted / (double)steps, process);
    /* The same count of fixed work of about the FMU's median, timed alike. */
    const double median = cost[steps / 2];
    struct timespec a, b;
    clock_gettime(CLOCK_MONOTONIC, &a);
    double sink = fixed_work(1000000);
    clock_gettime(CLOCK_MONOTONIC, &b);
    long iterations = (long)(1e6 * median / elapsed_ns(a, b)) + 1;
    for (int pass = 0; pass < 2; pass++) { /* rescaled to the median of short calls */
        for (long k = 0; k < 1001; k++) {
            clock_gettime(CLOCK_MONOTONIC, &a);
            sink += fixed_work(iterations);
            clock_gettime(CLOCK_MONOTONIC, &b);
            cost[k] = elapsed_ns(a, b);
        }
        qsort(cost, 1001, sizeof(double), by_value);
        iterations = (long)((double)iterations * median / cost[500]) + 1;
    }
    for (long k = 0; k < steps; k++) {
        clock_gettime(CLOCK_MONOTONIC, &a);
        sink += fixed_work(iterations);
        clock_gettime(CLOCK_MONOTONIC, &b);
        cost[k] = elapsed_ns(a, b);
    }
    qsort(cost, (size_t)steps, sizeof(double), by_value);
    printf("fixed work on this machine: median %.0f ns, p99.9 %.0f ns, max %.0f ns per call (%ld multiply-adds; %g)\n",
           cost[steps / 2], cost[(long)(0.999 * (double)steps)], cost[steps - 1], iterations, sink > 0.0 ? 1.0 : 0.0);
    free(cost);
    free_instance(c);
    dlclose(lib);
    free(xml);
    return 0;
}
