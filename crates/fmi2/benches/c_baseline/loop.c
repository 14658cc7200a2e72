/* Baseline for the importer's per-step overhead: the same communication step as
 * benches/import_overhead.rs (set all n inputs, fmi2DoStep, get all n outputs), called through raw dlopen'd
 * function pointers with nothing around them. Prints the mean ns per step.
 *
 * usage: loop <binary.so> <guid> <resource-uri> <first input vr> <first output vr> <n> <steps>
 * (the inputs and outputs have consecutive value references, as in the `wide` test FMU). */

#define _POSIX_C_SOURCE 199309L
#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

typedef void *fmi2Component;
typedef unsigned int fmi2ValueReference;
typedef struct {
    void (*logger)(void *, const char *, int, const char *, const char *, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, int);
    void *componentEnvironment;
} fmi2CallbackFunctions;

typedef fmi2Component (*instantiate_t)(const char *, int, const char *, const char *, const fmi2CallbackFunctions *,
                                       int, int);
typedef int (*setup_t)(fmi2Component, int, double, double, int, double);
typedef int (*component_t)(fmi2Component);
typedef void (*free_t)(fmi2Component);
typedef int (*real_get_t)(fmi2Component, const fmi2ValueReference *, size_t, double *);
typedef int (*real_set_t)(fmi2Component, const fmi2ValueReference *, size_t, const double *);
typedef int (*do_step_t)(fmi2Component, double, double, int);

static void logger(void *env, const char *name, int status, const char *category, const char *message, ...) {
    va_list args;
    (void)env;
    va_start(args, message);
    fprintf(stderr, "[%d] %s (%s): ", status, name ? name : "?", category ? category : "-");
    if (message) vfprintf(stderr, message, args);
    fputc('\n', stderr);
    va_end(args);
}

static void *sym(void *lib, const char *name) {
    void *p = dlsym(lib, name);
    if (!p) {
        fprintf(stderr, "missing %s\n", name);
        exit(2);
    }
    return p;
}

static double now_ns(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

int main(int argc, char **argv) {
    if (argc != 8) {
        fprintf(stderr, "usage: %s binary.so guid resource-uri u0 y0 n steps\n", argv[0]);
        return 2;
    }
    unsigned u0 = (unsigned)atoi(argv[4]), y0 = (unsigned)atoi(argv[5]);
    size_t n = (size_t)atoi(argv[6]);
    long steps = atol(argv[7]);
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "%s\n", dlerror());
        return 2;
    }
    instantiate_t instantiate = (instantiate_t)sym(lib, "fmi2Instantiate");
    setup_t setup = (setup_t)sym(lib, "fmi2SetupExperiment");
    component_t enter = (component_t)sym(lib, "fmi2EnterInitializationMode");
    component_t exit_init = (component_t)sym(lib, "fmi2ExitInitializationMode");
    component_t terminate = (component_t)sym(lib, "fmi2Terminate");
    free_t free_instance = (free_t)sym(lib, "fmi2FreeInstance");
    real_get_t get_real = (real_get_t)sym(lib, "fmi2GetReal");
    real_set_t set_real = (real_set_t)sym(lib, "fmi2SetReal");
    do_step_t do_step = (do_step_t)sym(lib, "fmi2DoStep");

    fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};
    fmi2Component c = instantiate("bench", 1, argv[2], argv[3], &cb, 0, 0);
    if (!c) return 3;
    if (setup(c, 0, 0.0, 0.0, 0, 0.0) > 1 || enter(c) > 1 || exit_init(c) > 1) return 4;

    fmi2ValueReference *uvr = malloc(n * sizeof *uvr), *yvr = malloc(n * sizeof *yvr);
    double *u = malloc(n * sizeof *u), *y = malloc(n * sizeof *y);
    for (size_t i = 0; i < n; i++) {
        uvr[i] = u0 + (unsigned)i;
        yvr[i] = y0 + (unsigned)i;
        u[i] = (double)i;
    }
    const double h = 1e-3;
    double checksum = 0.0;
    /* Warm-up, then the timed run; time counts as t0 + k*h like the importer's bench. */
    long k = 0;
    for (int pass = 0; pass < 2; pass++) {
        long count = pass == 0 ? steps / 10 : steps;
        double start = now_ns();
        for (long s = 0; s < count; s++, k++) {
            u[0] = (double)k;
            if (set_real(c, uvr, n, u) > 1) return 5;
            if (do_step(c, (double)k * h, h, 1) > 1) return 6;
            if (get_real(c, yvr, n, y) > 1) return 7;
            checksum += y[0];
        }
        double elapsed = now_ns() - start;
        if (pass == 1) printf("%.1f ns/step (%ld steps, n = %zu, checksum %g)\n", elapsed / (double)count, count, n, checksum);
    }
    terminate(c);
    free_instance(c);
    free(uvr), free(yvr), free(u), free(y);
    return 0;
}
