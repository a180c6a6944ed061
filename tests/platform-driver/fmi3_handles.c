/* The FMI 3.0 face's handles under valgrind (tests/test_fmi3.py runs it with --error-exitcode):
 * instances and FMU states of one library, used right, then freed, forged and foreign pointers,
 * NULL arrays and out-parameters. Every refusal must be fmi3Error without touching the memory
 * behind the pointer; everything handed out must be freed.
 *
 * fmi3_handles PLANT_LIB TOKEN BETA_VR
 * Exit 0 when every call answered as expected; 1 names the first that did not. */
#include <dlfcn.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef void *inst_t;
typedef int status_t;
typedef void (*log_t)(void *, status_t, const char *, const char *);
typedef inst_t (*instantiate_t)(const char *, const char *, const char *, bool, bool, bool, bool,
                                const unsigned *, size_t, void *, log_t, void *);
typedef status_t (*enter_init_t)(inst_t, bool, double, double, bool, double);
typedef status_t (*simple_t)(inst_t);
typedef status_t (*float64_t)(inst_t, const unsigned *, size_t, double *, size_t);
typedef status_t (*step_t)(inst_t, double, double, bool, bool *, bool *, bool *, double *);
typedef status_t (*get_state_t)(inst_t, void **);
typedef status_t (*set_state_t)(inst_t, void *);
typedef status_t (*size_t_t)(inst_t, void *, size_t *);
typedef status_t (*serialize_t)(inst_t, void *, unsigned char *, size_t);
typedef status_t (*deserialize_t)(inst_t, const unsigned char *, size_t, void **);
typedef void (*free_t)(inst_t);

static int messages = 0;
static void logger(void *env, status_t status, const char *category, const char *message) {
    (void)env, (void)status, (void)category, (void)message;
    messages++;
}

static void *need(void *lib, const char *name) {
    void *f = dlsym(lib, name);
    if (!f) {
        fprintf(stderr, "missing %s\n", name);
        exit(2);
    }
    return f;
}

static int failures = 0;
static void expect(status_t got, status_t want, const char *what) {
    if (got != want) {
        fprintf(stderr, "%s: status %d, expected %d\n", what, got, want);
        failures++;
    }
}

int main(int argc, char **argv) {
    if (argc != 4) return 2;
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) return 2;
    instantiate_t inst = (instantiate_t)need(lib, "fmi3InstantiateCoSimulation");
    enter_init_t enter = (enter_init_t)need(lib, "fmi3EnterInitializationMode");
    simple_t exit_init = (simple_t)need(lib, "fmi3ExitInitializationMode");
    simple_t terminate = (simple_t)need(lib, "fmi3Terminate");
    float64_t set = (float64_t)need(lib, "fmi3SetFloat64");
    float64_t get = (float64_t)need(lib, "fmi3GetFloat64");
    step_t step = (step_t)need(lib, "fmi3DoStep");
    get_state_t get_state = (get_state_t)need(lib, "fmi3GetFMUState");
    set_state_t set_state = (set_state_t)need(lib, "fmi3SetFMUState");
    get_state_t free_state = (get_state_t)need(lib, "fmi3FreeFMUState");
    size_t_t state_size = (size_t_t)need(lib, "fmi3SerializedFMUStateSize");
    serialize_t serialize = (serialize_t)need(lib, "fmi3SerializeFMUState");
    deserialize_t deserialize = (deserialize_t)need(lib, "fmi3DeserializeFMUState");
    free_t free_instance = (free_t)need(lib, "fmi3FreeInstance");
    unsigned beta = (unsigned)strtoul(argv[3], NULL, 10);
    bool event, term, early;
    double last, value = 0.2, out;

    inst_t a = inst("a", argv[2], "file:///", false, true, false, true, NULL, 0, NULL, logger, NULL);
    inst_t b = inst("b", argv[2], "file:///", false, true, false, false, NULL, 0, NULL, logger, NULL);
    if (!a || !b) return 1;
    expect(inst("c", "not-the-token", "file:///", false, true, false, false, NULL, 0, NULL, logger,
                NULL) == NULL ? 0 : 1, 0, "a wrong token gives NULL");
    expect(set(a, &beta, 1, &value, 1), 0, "fmi3SetFloat64 beta");
    expect(enter(a, false, 0, 0, true, 1.0), 0, "fmi3EnterInitializationMode");
    expect(exit_init(a), 0, "fmi3ExitInitializationMode");
    expect(step(a, 0.0, 0.01, true, &event, &term, &early, &last), 0, "fmi3DoStep");
    expect(step(a, 0.01, 0.01, true, NULL, &term, &early, &last), 3, "fmi3DoStep with a NULL out-parameter");
    expect(get(a, NULL, 1, &out, 1), 3, "fmi3GetFloat64 with NULL references");

    /* FMU states: one of a used by b, a made-up one, a freed one; serialization round trip. */
    void *s = NULL, *t = NULL, *forged = (void *)0x1000;
    expect(get_state(a, &s), 0, "fmi3GetFMUState");
    expect(set_state(b, s), 3, "fmi3SetFMUState of another instance's state");
    expect(set_state(a, forged), 3, "fmi3SetFMUState of a made-up pointer");
    size_t n = 0;
    expect(state_size(a, s, &n), 0, "fmi3SerializedFMUStateSize");
    unsigned char *buf = malloc(n);
    expect(serialize(a, s, buf, n), 0, "fmi3SerializeFMUState");
    expect(serialize(a, s, buf, n - 1), 3, "fmi3SerializeFMUState into a short buffer");
    expect(deserialize(a, buf, n, &t), 0, "fmi3DeserializeFMUState");
    buf[n / 2] ^= 0x5a;
    expect(deserialize(a, buf, n, &t), 3, "fmi3DeserializeFMUState of an altered buffer");
    free(buf);
    expect(set_state(a, t), 0, "fmi3SetFMUState of the deserialized state");
    expect(free_state(a, &t), 0, "fmi3FreeFMUState");
    void *stale = s;
    expect(free_state(a, &s), 0, "fmi3FreeFMUState");
    expect(set_state(a, stale), 3, "fmi3SetFMUState of a freed state");

    /* Freed and foreign instances: refused without a message (there is no logger to use). */
    free_instance(b);
    int before = messages;
    expect(terminate(b), 3, "fmi3Terminate of a freed instance");
    expect(terminate((inst_t)0x2000), 3, "fmi3Terminate of a made-up instance");
    expect(messages == before ? 0 : 1, 0, "no message for a freed or made-up instance");
    free_instance(b);
    free_instance(NULL);
    expect(terminate(a), 0, "fmi3Terminate");
    void *kept = NULL;
    expect(get_state(a, &kept), 0, "fmi3GetFMUState kept until fmi3FreeInstance");
    free_instance(a);
    /* No dlclose: the library's statics (its description, built once) stay reachable, as in an
     * importer that keeps the library loaded; unloading would report them as lost. */
    if (failures == 0) printf("all %s calls answered as expected\n", "fmi3");
    return failures == 0 ? 0 : 1;
}
