/* The importer's FMI 2.0 logger: formats the variadic message with vsnprintf and hands the result to Rust.
 *
 * componentEnvironment points to a `struct fmi2rs_env` owned by the Rust instance (src/import/logger.rs);
 * its first two fields are a magic number and the Rust forwarding function, so this file needs no Rust
 * symbol at link time (an FMU built with this crate then exports nothing of the importer) and can refuse an
 * environment pointer that is not ours (some FMUs pass NULL or their own component). */

#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#define FMI2RS_ENV_MAGIC 0x666d6932727321ULL /* "fmi2rs!" */

typedef void (*fmi2rs_forward_t)(void *env, const char *instanceName, int status, const char *category,
                                 const char *message);

struct fmi2rs_env {
    uint64_t magic;
    fmi2rs_forward_t forward;
};

static void forward(void *env, const char *instanceName, int status, const char *category, const char *message) {
    struct fmi2rs_env *e = (struct fmi2rs_env *)env;
    if (e == NULL || e->magic != FMI2RS_ENV_MAGIC || e->forward == NULL) {
        fprintf(stderr, "[fmi2rs: FMU logged with a foreign componentEnvironment] %s [%s] %s\n",
                instanceName ? instanceName : "?", category ? category : "-", message ? message : "");
        return;
    }
    e->forward(env, instanceName, status, category, message);
}

void fmi2rs_logger(void *env, const char *instanceName, int status, const char *category, const char *message,
                   ...) {
    char buf[1024];
    va_list args;
    int n;
    if (message == NULL) {
        forward(env, instanceName, status, category, NULL);
        return;
    }
    va_start(args, message);
    n = vsnprintf(buf, sizeof buf, message, args);
    va_end(args);
    if (n < 0) {
        /* An encoding error in the format: pass the format string itself on. */
        forward(env, instanceName, status, category, message);
        return;
    }
    if ((size_t)n < sizeof buf) {
        forward(env, instanceName, status, category, buf);
        return;
    }
    /* Longer than the stack buffer: format again into a buffer of the exact size. */
    {
        char *big = (char *)malloc((size_t)n + 1);
        if (big == NULL) {
            forward(env, instanceName, status, category, buf); /* truncated, but not lost */
            return;
        }
        va_start(args, message);
        vsnprintf(big, (size_t)n + 1, message, args);
        va_end(args);
        forward(env, instanceName, status, category, big);
        free(big);
    }
}

/* fmi2CallbackAllocateMemory / fmi2CallbackFreeMemory for FMUs that use the environment's memory manager. */
void *fmi2rs_calloc(size_t nobj, size_t size) { return calloc(nobj, size); }
void fmi2rs_free(void *obj) { free(obj); }
