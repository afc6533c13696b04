/* A plain C host for EpsPlant: loads the FMU's linux64 binary with dlopen, runs 1 s of a driver
 * torque sine against a bench spring at 1 ms, and prints the Real outputs every 0.1 s.
 *
 *     make examples
 *     target/examples/host <folder of the unzipped EpsPlant.fmu> [seconds]
 *
 * It needs no FMI header: the few types and function signatures it uses are the FMI 2.0
 * standard's (fmi2TypesPlatform.h, fmi2FunctionTypes.h), written out in fmi2_host.h. The
 * variables' value references are read from the FMU's modelDescription.xml by name, as any
 * importer would. */
#include "fmi2_host.h"

static const char *OUTPUTS[] = {"x_r", "v_r", "T_sen", "phi_sw", "phi_ro", "omega_ro", "T_em", "F_stop"};
#define N_OUTPUTS (sizeof OUTPUTS / sizeof OUTPUTS[0])

int main(int argc, char **argv) {
    if (argc < 2) {
        fprintf(stderr, "usage: %s <folder of the unzipped EpsPlant.fmu> [seconds]\n", argv[0]);
        return 2;
    }
    const double seconds = argc > 2 ? atof(argv[2]) : 1.0, h = 1e-3, k_spring = 9.0e4, d_spring = 2.9e3;
    char path[4096], guid[128], id[128];
    snprintf(path, sizeof path, "%s/modelDescription.xml", argv[1]);
    char *xml = read_file(path);
    if (!xml) {
        fprintf(stderr, "host: cannot read %s\n", path);
        return 1;
    }
    const char *cs = strstr(xml, "<CoSimulation");
    if (!attribute(strstr(xml, "<fmiModelDescription"), "guid", guid, sizeof guid) || !cs ||
        !attribute(cs, "modelIdentifier", id, sizeof id)) {
        fprintf(stderr, "host: %s has no guid or no Co-Simulation model identifier\n", path);
        return 1;
    }
    fmi2ValueReference in[3], out[N_OUTPUTS];
    const char *inputs[] = {"T_ha", "T_em_ref", "F_r"};
    for (size_t i = 0; i < 3 + N_OUTPUTS; i++) {
        const char *name = i < 3 ? inputs[i] : OUTPUTS[i - 3];
        long vr = value_reference(xml, name);
        if (vr < 0) {
            fprintf(stderr, "host: %s has no variable %s (this host drives EpsPlant)\n", path, name);
            return 1;
        }
        if (i < 3) in[i] = (fmi2ValueReference)vr;
        else out[i - 3] = (fmi2ValueReference)vr;
    }
    snprintf(path, sizeof path, "%s/binaries/linux64/%s.so", argv[1], id);
    void *lib = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "host: %s\n", dlerror());
        return 1;
    }
    Instantiate instantiate = (Instantiate)symbol(lib, "fmi2Instantiate");
    SetupExperiment setup = (SetupExperiment)symbol(lib, "fmi2SetupExperiment");
    ComponentOnly enter = (ComponentOnly)symbol(lib, "fmi2EnterInitializationMode");
    ComponentOnly exit_init = (ComponentOnly)symbol(lib, "fmi2ExitInitializationMode");
    ComponentOnly terminate = (ComponentOnly)symbol(lib, "fmi2Terminate");
    SetReal set_real = (SetReal)symbol(lib, "fmi2SetReal");
    GetReal get_real = (GetReal)symbol(lib, "fmi2GetReal");
    DoStep do_step = (DoStep)symbol(lib, "fmi2DoStep");
    FreeInstance free_instance = (FreeInstance)symbol(lib, "fmi2FreeInstance");

    fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};
    fmi2Component c = instantiate("host", fmi2CoSimulation, guid, NULL, &callbacks, 0, 0);
    if (!c) {
        fprintf(stderr, "host: fmi2Instantiate refused (see its message above)\n");
        return 1;
    }
    CHECK(setup(c, 0, 0.0, 0.0, 0, 0.0));
    CHECK(enter(c));
    CHECK(exit_init(c));
    printf("t");
    for (size_t i = 0; i < N_OUTPUTS; i++) printf(" %s", OUTPUTS[i]);
    printf("\n");
    fmi2Real y[N_OUTPUTS];
    const long steps = lround(seconds / h);
    for (long k = 0; k <= steps; k++) {
        const double t = (double)k * h;
        CHECK(get_real(c, out, N_OUTPUTS, y));
        if (k % 100 == 0) {
            printf("%.3f", t);
            for (size_t i = 0; i < N_OUTPUTS; i++) printf(" %.17g", y[i]);
            printf("\n");
        }
        if (k == steps) break;
        /* The driver's torque sine, no assist, the rack against the bench's spring and damper. */
        fmi2Real u[3] = {2.0 * sin(2.0 * M_PI * 1.5 * t), 0.0, k_spring * y[0] + d_spring * y[1]};
        CHECK(set_real(c, in, 3, u));
        CHECK(do_step(c, t, h, 1));
    }
    CHECK(terminate(c));
    free_instance(c);
    dlclose(lib);
    free(xml);
    return 0;
}
