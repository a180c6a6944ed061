/* Variadic fmi2CallbackLogger for fmu-loader.
 *
 * Stable Rust cannot define a C-variadic function, so the logger the FMUs call is this C function.
 * It hands the raw format string to Rust (which checks that it is "%s", the only format this
 * project's FMUs use) together with the expanded text: for "%s" the argument itself (NULL stays
 * NULL, so Rust can flag it), for any other format the vsnprintf expansion. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

extern void fmu_host_log_sink(void *component_environment, const char *instance_name, int status,
                              const char *category, const char *format, const char *text);

void fmu_host_logger(void *component_environment, const char *instance_name, int status,
                     const char *category, const char *format, ...) {
  va_list args;
  if (format == NULL) {
    fmu_host_log_sink(component_environment, instance_name, status, category, NULL, NULL);
    return;
  }
  if (strcmp(format, "%s") == 0) {
    va_start(args, format);
    const char *text = va_arg(args, const char *);
    va_end(args);
    fmu_host_log_sink(component_environment, instance_name, status, category, format, text);
    return;
  }
  char small[1024];
  va_start(args, format);
  int n = vsnprintf(small, sizeof small, format, args);
  va_end(args);
  if (n < 0) {
    fmu_host_log_sink(component_environment, instance_name, status, category, format, format);
    return;
  }
  if ((size_t)n < sizeof small) {
    fmu_host_log_sink(component_environment, instance_name, status, category, format, small);
    return;
  }
  char *big = malloc((size_t)n + 1);
  if (big == NULL) {
    fmu_host_log_sink(component_environment, instance_name, status, category, format, small);
    return;
  }
  va_start(args, format);
  vsnprintf(big, (size_t)n + 1, format, args);
  va_end(args);
  fmu_host_log_sink(component_environment, instance_name, status, category, format, big);
  free(big);
}
