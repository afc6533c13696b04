/* The little of FMI 2.0 a plain C host needs, written out from the standard's signatures
 * (fmi2TypesPlatform.h, fmi2FunctionTypes.h) so that no FMI header is needed, and the helpers
 * that read a value reference and the GUID from modelDescription.xml and load a function.
 * Used by examples/c/host.c and benches/realtime_host.c. */
#ifndef EPS_FMU_FMI2_HOST_H
#define EPS_FMU_FMI2_HOST_H
#define _GNU_SOURCE
#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* FMI 2.0 types and the signatures of the functions this host calls. */
typedef void *fmi2Component;
typedef void *fmi2ComponentEnvironment;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Boolean;
typedef const char *fmi2String;
typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;
typedef struct {
    void (*logger)(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(fmi2ComponentEnvironment, fmi2Status);
    fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

typedef fmi2Component (*Instantiate)(fmi2String, fmi2Type, fmi2String, fmi2String, const fmi2CallbackFunctions *,
                                     fmi2Boolean, fmi2Boolean);
typedef fmi2Status (*SetupExperiment)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real);
typedef fmi2Status (*ComponentOnly)(fmi2Component);
typedef fmi2Status (*GetReal)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Real *);
typedef fmi2Status (*SetReal)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2Real *);
typedef fmi2Status (*DoStep)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
typedef fmi2Status (*SetInts)(fmi2Component, const fmi2ValueReference *, size_t, const int *);
typedef fmi2Status (*GetInts)(fmi2Component, const fmi2ValueReference *, size_t, int *);
typedef void (*FreeInstance)(fmi2Component);

static inline void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status, fmi2String category,
                   fmi2String message, ...) {
    (void)env;
    va_list args;
    va_start(args, message);
    fprintf(stderr, "[%s] %s (status %d): ", instance, category, (int)status);
    vfprintf(stderr, message, args);
    fputc('\n', stderr);
    va_end(args);
}

static inline char *read_file(const char *path) {
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    rewind(f);
    char *text = malloc((size_t)n + 1);
    if (text && fread(text, 1, (size_t)n, f) != (size_t)n) {
        free(text);
        text = NULL;
    }
    if (text) text[n] = '\0';
    fclose(f);
    return text;
}

/* The value of attribute `name` in the tag that starts at `tag`, copied into `out`. */
static inline int attribute(const char *tag, const char *name, char *out, size_t size) {
    char key[64];
    snprintf(key, sizeof key, " %s=\"", name);
    const char *end = strchr(tag, '>');
    const char *at = strstr(tag, key);
    if (!at || (end && at > end)) return 0;
    at += strlen(key);
    const char *close = strchr(at, '"');
    if (!close || (size_t)(close - at) >= size) return 0;
    memcpy(out, at, (size_t)(close - at));
    out[close - at] = '\0';
    return 1;
}

/* The value reference of the variable `name`, or -1. */
static inline long value_reference(const char *xml, const char *name) {
    char text[256];
    for (const char *tag = strstr(xml, "<ScalarVariable"); tag; tag = strstr(tag + 1, "<ScalarVariable")) {
        if (attribute(tag, "name", text, sizeof text) && strcmp(text, name) == 0 &&
            attribute(tag, "valueReference", text, sizeof text))
            return strtol(text, NULL, 10);
    }
    return -1;
}

static inline void *symbol(void *lib, const char *name) {
    void *f = dlsym(lib, name);
    if (!f) {
        fprintf(stderr, "host: the binary lacks %s\n", name);
        exit(1);
    }
    return f;
}

/* Returns 1 from the calling function when an FMI call is not fmi2OK. */
#define CHECK(call)                                                                                         \
    do {                                                                                                    \
        fmi2Status s_ = (call);                                                                             \
        if (s_ != fmi2OK) {                                                                                 \
            fprintf(stderr, "host: %s returned status %d\n", #call, (int)s_);                              \
            return 1;                                                                                       \
        }                                                                                                   \
    } while (0)

#endif
