/* The FMI 2.0 logger that invsim's importer gives every FMU (fmi2CallbackLogger). FMUs call it
 * as printf: a format and its arguments. Rust cannot define a C-variadic function, so this one
 * is C: it formats the message (vsnprintf) and passes the text to the Rust sink whose address
 * is the first field of the component environment (the importer's log context). */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

typedef void (*invsim_log_sink)(void *env, const char *instance, int status, const char *category,
                                const char *text);

#if defined(__GNUC__) && !defined(_WIN32)
#define INVSIM_HIDDEN __attribute__((visibility("hidden")))
#else
#define INVSIM_HIDDEN
#endif

INVSIM_HIDDEN void invsim_import_logger(void *env, const char *instance, int status,
                                        const char *category, const char *message, ...) {
    if (!env) return;
    invsim_log_sink sink = *(invsim_log_sink *)env;
    if (!message) {
        sink(env, instance, status, category, NULL);
        return;
    }
    char small[1024];
    va_list ap, again;
    va_start(ap, message);
    va_copy(again, ap);
    int n = vsnprintf(small, sizeof small, message, ap);
    va_end(ap);
    if (n < 0) {
        /* A format vsnprintf refuses: the format itself. */
        sink(env, instance, status, category, message);
    } else if ((size_t)n < sizeof small) {
        sink(env, instance, status, category, small);
    } else {
        char *big = malloc((size_t)n + 1);
        if (big) {
            vsnprintf(big, (size_t)n + 1, message, again);
            sink(env, instance, status, category, big);
            free(big);
        } else {
            sink(env, instance, status, category, small);
        }
    }
    va_end(again);
}
