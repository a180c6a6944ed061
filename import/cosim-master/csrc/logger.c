/* Variadic fmi2CallbackLogger for cosim-master.
 *
 * Stable Rust cannot define a C-variadic function, so the logger the FMUs call is this small C
 * function: it expands the printf-style message and hands the finished text, together with the
 * instance name, status and category, to the Rust function cosim_master_log_sink. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

extern void cosim_master_log_sink(void *component_environment, const char *instance_name,
                                  int status, const char *category, const char *message);

void cosim_master_logger(void *component_environment, const char *instance_name, int status,
                         const char *category, const char *message, ...) {
  if (message == NULL) {
    cosim_master_log_sink(component_environment, instance_name, status, category, NULL);
    return;
  }
  char small[1024];
  va_list args;
  va_start(args, message);
  int n = vsnprintf(small, sizeof small, message, args);
  va_end(args);
  if (n < 0) {
    /* Formatting failed: pass the raw format string. */
    cosim_master_log_sink(component_environment, instance_name, status, category, message);
    return;
  }
  if ((size_t)n < sizeof small) {
    cosim_master_log_sink(component_environment, instance_name, status, category, small);
    return;
  }
  char *big = malloc((size_t)n + 1);
  if (big == NULL) {
    cosim_master_log_sink(component_environment, instance_name, status, category, small);
    return;
  }
  va_start(args, message);
  vsnprintf(big, (size_t)n + 1, message, args);
  va_end(args);
  cosim_master_log_sink(component_environment, instance_name, status, category, big);
  free(big);
}
