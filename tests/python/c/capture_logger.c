/* A variadic FMI 2.0 logger for ctypes tests: formats each message with vsnprintf (as a real host must)
   and keeps the messages so the tests can check what the FMU said. */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#define MAX_MESSAGES 256
#define MAX_LEN 1024

static char messages[MAX_MESSAGES][MAX_LEN];
static char categories[MAX_MESSAGES][64];
static int statuses[MAX_MESSAGES];
static int count;

void capture_logger(void *env, const char *instance, int status, const char *category, const char *fmt, ...) {
    (void)env;
    (void)instance;
    int i = count % MAX_MESSAGES;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(messages[i], MAX_LEN, fmt ? fmt : "(null)", ap);
    va_end(ap);
    snprintf(categories[i], sizeof categories[i], "%s", category ? category : "");
    statuses[i] = status;
    count++;
}

int capture_count(void) { return count; }
void capture_clear(void) { count = 0; }
const char *capture_message(int i) { return messages[i % MAX_MESSAGES]; }
const char *capture_category(int i) { return categories[i % MAX_MESSAGES]; }
int capture_status(int i) { return statuses[i % MAX_MESSAGES]; }
