/* The FMI 2.0 logger callback is C-variadic (printf-style), which stable Rust cannot define.
 * This shim is the callback we hand to every FMU: it formats the message with vsnprintf and
 * forwards the finished string to the Rust sink stored at the start of the
 * componentEnvironment block, so no global state is needed to find the right instance. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

typedef void (*auv_log_sink)(void *env, const char *instance, int status,
                             const char *category, const char *message);

/* Must match `#[repr(C)] struct LoggerEnv` in logger.rs: the sink is the first field. */
typedef struct {
    auv_log_sink sink;
} auv_logger_env_header;

void auv_harness_fmi2_logger(void *env, const char *instance, int status,
                             const char *category, const char *message, ...) {
    char small[1024];
    char *heap = NULL;
    const char *buf = small;
    va_list ap;
    int n;
    if (env == NULL) {
        return;
    }
    if (message == NULL) {
        message = "";
    }
    va_start(ap, message);
    n = vsnprintf(small, sizeof small, message, ap);
    va_end(ap);
    if (n < 0) {
        buf = "(unformattable FMU log message)";
    } else if ((size_t)n >= sizeof small) {
        heap = (char *)malloc((size_t)n + 1);
        if (heap != NULL) {
            va_start(ap, message);
            vsnprintf(heap, (size_t)n + 1, message, ap);
            va_end(ap);
            buf = heap;
        }
    }
    ((auv_logger_env_header *)env)->sink(env, instance, status, category, buf);
    free(heap);
}
