/* The variadic FMI 2.0 logger callback an importer must provide (stable Rust cannot define a
   C-variadic function): formats the message with vsnprintf and hands the finished text to the
   Rust sink stored in the component environment. */
#include <stdarg.h>
#include <stdio.h>

typedef void (*exosim_log_sink)(void *context, const char *instance, int status,
                                const char *category, const char *message);

typedef struct {
    exosim_log_sink sink;
    void *context;
} exosim_log_environment;

void exosim_fmi2_logger(void *environment, const char *instance, int status,
                        const char *category, const char *format, ...) {
    char text[8192];
    va_list args;
    const exosim_log_environment *env = (const exosim_log_environment *)environment;
    if (env == NULL || env->sink == NULL || format == NULL) {
        return;
    }
    va_start(args, format);
    vsnprintf(text, sizeof text, format, args);
    va_end(args);
    env->sink(env->context, instance ? instance : "", status, category ? category : "", text);
}
