/* A minimal FMI 2.0 Co-Simulation FMU in C with N Real inputs u[1..N] (value references 1..N) and N Real
 * outputs y[1..N] (N+1..2N), y = u after each step. It does no checking beyond value-reference bounds, so a
 * loop over it measures the importer's own per-call cost, not the FMU's (compare the Rust-exported `wide`).
 * Built and packed by run.sh; not one of the project's FMUs. */

#include <stdlib.h>
#include <string.h>

#define N 300
#define EXPORT __attribute__((visibility("default")))

typedef void *fmi2Component;
typedef unsigned int fmi2ValueReference;
typedef struct {
    double u[N], y[N];
    double time;
} Model;

enum { OK = 0, ERROR = 3 };

EXPORT const char *fmi2GetTypesPlatform(void) { return "default"; }
EXPORT const char *fmi2GetVersion(void) { return "2.0"; }
EXPORT int fmi2SetDebugLogging(fmi2Component c, int on, size_t n, const char *const *cats) {
    (void)c, (void)on, (void)n, (void)cats;
    return OK;
}
EXPORT fmi2Component fmi2Instantiate(const char *name, int type, const char *guid, const char *res, const void *cb,
                                     int visible, int logging) {
    (void)name, (void)type, (void)guid, (void)res, (void)cb, (void)visible, (void)logging;
    return calloc(1, sizeof(Model));
}
EXPORT void fmi2FreeInstance(fmi2Component c) { free(c); }
EXPORT int fmi2SetupExperiment(fmi2Component c, int td, double tol, double start, int sd, double stop) {
    (void)td, (void)tol, (void)sd, (void)stop;
    ((Model *)c)->time = start;
    return OK;
}
EXPORT int fmi2EnterInitializationMode(fmi2Component c) { (void)c; return OK; }
EXPORT int fmi2ExitInitializationMode(fmi2Component c) { (void)c; return OK; }
EXPORT int fmi2Terminate(fmi2Component c) { (void)c; return OK; }
EXPORT int fmi2Reset(fmi2Component c) { memset(c, 0, sizeof(Model)); return OK; }

EXPORT int fmi2GetReal(fmi2Component c, const fmi2ValueReference *vr, size_t n, double *v) {
    Model *m = c;
    for (size_t i = 0; i < n; i++) {
        unsigned r = vr[i];
        if (r >= 1 && r <= N) v[i] = m->u[r - 1];
        else if (r > N && r <= 2 * N) v[i] = m->y[r - N - 1];
        else return ERROR;
    }
    return OK;
}
EXPORT int fmi2SetReal(fmi2Component c, const fmi2ValueReference *vr, size_t n, const double *v) {
    Model *m = c;
    for (size_t i = 0; i < n; i++) {
        unsigned r = vr[i];
        if (r >= 1 && r <= N) m->u[r - 1] = v[i];
        else return ERROR;
    }
    return OK;
}
EXPORT int fmi2DoStep(fmi2Component c, double t, double h, int no_prior) {
    Model *m = c;
    (void)no_prior;
    memcpy(m->y, m->u, sizeof m->y);
    m->time = t + h;
    return OK;
}

/* Everything else: present, as the standard requires, and refusing. */
#define REFUSE(name, ...) EXPORT int name(__VA_ARGS__) { return ERROR; }
REFUSE(fmi2GetInteger, fmi2Component c, const fmi2ValueReference *vr, size_t n, int *v)
REFUSE(fmi2GetBoolean, fmi2Component c, const fmi2ValueReference *vr, size_t n, int *v)
REFUSE(fmi2GetString, fmi2Component c, const fmi2ValueReference *vr, size_t n, const char **v)
REFUSE(fmi2SetInteger, fmi2Component c, const fmi2ValueReference *vr, size_t n, const int *v)
REFUSE(fmi2SetBoolean, fmi2Component c, const fmi2ValueReference *vr, size_t n, const int *v)
REFUSE(fmi2SetString, fmi2Component c, const fmi2ValueReference *vr, size_t n, const char *const *v)
REFUSE(fmi2GetFMUstate, fmi2Component c, void **s)
REFUSE(fmi2SetFMUstate, fmi2Component c, void *s)
REFUSE(fmi2FreeFMUstate, fmi2Component c, void **s)
REFUSE(fmi2SerializedFMUstateSize, fmi2Component c, void *s, size_t *n)
REFUSE(fmi2SerializeFMUstate, fmi2Component c, void *s, char *b, size_t n)
REFUSE(fmi2DeSerializeFMUstate, fmi2Component c, const char *b, size_t n, void **s)
REFUSE(fmi2GetDirectionalDerivative, fmi2Component c, const fmi2ValueReference *a, size_t na,
       const fmi2ValueReference *b, size_t nb, const double *dv, double *du)
REFUSE(fmi2SetRealInputDerivatives, fmi2Component c, const fmi2ValueReference *vr, size_t n, const int *o,
       const double *v)
REFUSE(fmi2GetRealOutputDerivatives, fmi2Component c, const fmi2ValueReference *vr, size_t n, const int *o,
       double *v)
REFUSE(fmi2CancelStep, fmi2Component c)
REFUSE(fmi2GetStatus, fmi2Component c, int s, int *v)
REFUSE(fmi2GetRealStatus, fmi2Component c, int s, double *v)
REFUSE(fmi2GetIntegerStatus, fmi2Component c, int s, int *v)
REFUSE(fmi2GetBooleanStatus, fmi2Component c, int s, int *v)
REFUSE(fmi2GetStringStatus, fmi2Component c, int s, const char **v)
