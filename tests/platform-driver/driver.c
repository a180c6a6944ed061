/* Closed loop of a plant FMU and a controller FMU through the plain fmi2 (or fmi3) C API, one source for
 * every platform the tests can run: built with gcc (linux64), aarch64-linux-gnu-gcc (run under
 * qemu-user) and x86_64-w64-mingw32-gcc (run under Wine). It knows nothing about the models: the
 * test passes the libraries, GUIDs, value references and start values on the command line, so the
 * same loop runs everywhere and the outputs can be compared line by line.
 *
 * driver [--fmi3] PLANT_LIB PLANT_GUID CTRL_LIB CTRL_GUID STEPS H [ITEM...]
 *   --fmi3   through the fmi3 functions of the same libraries (the GUIDs are the instantiation
 *            tokens; the value references are the same)
 *   p:r:VR=VALUE  p:i:VR=VALUE  c:r:VR=VALUE  c:i:VR=VALUE   start values (plant / controller)
 *   x:VR_PLANT=VR_CTRL   a plant output fed to a controller input (before each controller step)
 *   u:VR_CTRL=VR_PLANT   a controller output fed to a plant input (before each plant step)
 * Prints "t,x1,x2,..." per step (every x: plant value, %.17g), like the masters do. */
#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
#include <windows.h>
typedef HMODULE lib_t;
static lib_t lib_open(const char *path) { return LoadLibraryA(path); }
static void *lib_sym(lib_t l, const char *name) { return (void *)GetProcAddress(l, name); }
#else
#include <dlfcn.h>
typedef void *lib_t;
static lib_t lib_open(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *lib_sym(lib_t l, const char *name) { return dlsym(l, name); }
#endif

/* The fmi2 types this driver needs (FMI 2.0.4, fmi2TypesPlatform.h and fmi2FunctionTypes.h). */
typedef void *fmi2Component;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef int fmi2Status;
typedef struct {
    void (*logger)(void *, const char *, fmi2Status, const char *, const char *, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, fmi2Status);
    void *componentEnvironment;
} fmi2CallbackFunctions;

typedef fmi2Component (*instantiate_t)(const char *, int, const char *, const char *,
                                        const fmi2CallbackFunctions *, fmi2Boolean, fmi2Boolean);
typedef fmi2Status (*setup_t)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real);
typedef fmi2Status (*simple_t)(fmi2Component);
typedef fmi2Status (*real_t)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Real *);
typedef fmi2Status (*integer_t)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Integer *);
typedef fmi2Status (*step_t)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
typedef void (*free_t)(fmi2Component);
/* The fmi3 functions (FMI 3.0, fmi3FunctionTypes.h) the loop calls; fmi3Boolean is C's bool. */
typedef void (*log3_t)(void *, fmi2Status, const char *, const char *);
typedef fmi2Component (*instantiate3_t)(const char *, const char *, const char *, bool, bool, bool,
                                         bool, const fmi2ValueReference *, size_t, void *, log3_t,
                                         void *);
typedef fmi2Status (*enter_init3_t)(fmi2Component, bool, double, double, bool, double);
typedef fmi2Status (*float64_t)(fmi2Component, const fmi2ValueReference *, size_t, double *, size_t);
typedef fmi2Status (*int32_t3)(fmi2Component, const fmi2ValueReference *, size_t, int *, size_t);
typedef fmi2Status (*step3_t)(fmi2Component, double, double, bool, bool *, bool *, bool *, double *);

typedef struct {
    const char *path;
    instantiate_t instantiate;
    setup_t setup;
    simple_t enter_init, exit_init, terminate;
    real_t set_real, get_real;
    integer_t set_integer;
    step_t do_step;
    free_t free_instance;
    int v3;
    instantiate3_t instantiate3;
    enter_init3_t enter_init3;
    float64_t set_f64, get_f64;
    int32_t3 set_i32;
    step3_t do_step3;
    fmi2Component c;
} fmu_t;

#define MAX_ITEMS 64

static void logger(void *env, const char *name, fmi2Status status, const char *category,
                   const char *message, ...) {
    va_list args;
    (void)env;
    fprintf(stderr, "[%s] status %d %s: ", name, status, category);
    va_start(args, message);
    vfprintf(stderr, message, args);
    va_end(args);
    fputc('\n', stderr);
}

static void die(const char *what, const char *detail) {
    fprintf(stderr, "driver: %s %s\n", what, detail);
    exit(2);
}

static void *need(lib_t l, const char *path, const char *name) {
    void *f = lib_sym(l, name);
    if (!f) die(path, name);
    return f;
}

static void log3(void *env, fmi2Status status, const char *category, const char *message) {
    (void)env;
    fprintf(stderr, "status %d %s: %s\n", status, category, message);
}

static void load(fmu_t *f, const char *path, int v3) {
    lib_t l = lib_open(path);
    if (!l) die("cannot load", path);
    f->path = path;
    f->v3 = v3;
    if (v3) {
        f->instantiate3 = (instantiate3_t)need(l, path, "fmi3InstantiateCoSimulation");
        f->enter_init3 = (enter_init3_t)need(l, path, "fmi3EnterInitializationMode");
        f->exit_init = (simple_t)need(l, path, "fmi3ExitInitializationMode");
        f->terminate = (simple_t)need(l, path, "fmi3Terminate");
        f->set_f64 = (float64_t)need(l, path, "fmi3SetFloat64");
        f->get_f64 = (float64_t)need(l, path, "fmi3GetFloat64");
        f->set_i32 = (int32_t3)need(l, path, "fmi3SetInt32");
        f->do_step3 = (step3_t)need(l, path, "fmi3DoStep");
        f->free_instance = (free_t)need(l, path, "fmi3FreeInstance");
        return;
    }
    f->instantiate = (instantiate_t)need(l, path, "fmi2Instantiate");
    f->setup = (setup_t)need(l, path, "fmi2SetupExperiment");
    f->enter_init = (simple_t)need(l, path, "fmi2EnterInitializationMode");
    f->exit_init = (simple_t)need(l, path, "fmi2ExitInitializationMode");
    f->terminate = (simple_t)need(l, path, "fmi2Terminate");
    f->set_real = (real_t)need(l, path, "fmi2SetReal");
    f->get_real = (real_t)need(l, path, "fmi2GetReal");
    f->set_integer = (integer_t)need(l, path, "fmi2SetInteger");
    f->do_step = (step_t)need(l, path, "fmi2DoStep");
    f->free_instance = (free_t)need(l, path, "fmi2FreeInstance");
}

/* The calls of either version. */
static fmi2Status set_real(fmu_t *f, const fmi2ValueReference *vr, size_t n, fmi2Real *v) {
    return f->v3 ? f->set_f64(f->c, vr, n, v, n) : f->set_real(f->c, vr, n, v);
}
static fmi2Status get_real(fmu_t *f, const fmi2ValueReference *vr, size_t n, fmi2Real *v) {
    return f->v3 ? f->get_f64(f->c, vr, n, v, n) : f->get_real(f->c, vr, n, v);
}
static fmi2Status set_integer(fmu_t *f, const fmi2ValueReference *vr, fmi2Integer *v) {
    return f->v3 ? f->set_i32(f->c, vr, 1, v, 1) : f->set_integer(f->c, vr, 1, v);
}
static fmi2Status do_step(fmu_t *f, double t, double h) {
    bool event, terminate, early;
    double last;
    if (!f->v3) return f->do_step(f->c, t, h, 1);
    return f->do_step3(f->c, t, h, true, &event, &terminate, &early, &last);
}
static fmi2Status initialize(fmu_t *f) {
    fmi2Status s = f->v3 ? f->enter_init3(f->c, false, 0.0, 0.0, false, 0.0)
                         : f->setup(f->c, 0, 0.0, 0.0, 0, 0.0);
    if (s == 0 && !f->v3) s = f->enter_init(f->c);
    return s != 0 ? s : f->exit_init(f->c);
}
static fmi2Component instantiate(fmu_t *f, const char *name, const char *guid,
                                 const fmi2CallbackFunctions *callbacks) {
    if (f->v3)
        return f->instantiate3(name, guid, "file:///", false, false, false, false, NULL, 0, NULL,
                               log3, NULL);
    return f->instantiate(name, 1, guid, "file:///", callbacks, 0, 0);
}

static void ok(fmi2Status s, const fmu_t *f, const char *call) {
    if (s != 0) {
        fprintf(stderr, "driver: %s returned %d for %s\n", call, s, f->path);
        exit(3);
    }
}

int main(int argc, char **argv) {
    static const fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};
    fmu_t plant, ctrl;
    fmi2ValueReference x_from[MAX_ITEMS], x_to[MAX_ITEMS], u_from[MAX_ITEMS], u_to[MAX_ITEMS];
    fmi2Real x[MAX_ITEMS], u[MAX_ITEMS];
    size_t nx = 0, nu = 0, i;
    long steps, k;
    double h;
    int pass, a, v3 = argc > 1 && strcmp(argv[1], "--fmi3") == 0;

    if (v3) {
        argv++;
        argc--;
    }
    if (argc < 7) die("usage:", "[--fmi3] PLANT_LIB PLANT_GUID CTRL_LIB CTRL_GUID STEPS H [ITEM...]");
    load(&plant, argv[1], v3);
    load(&ctrl, argv[3], v3);
    steps = strtol(argv[5], NULL, 10);
    h = strtod(argv[6], NULL);
    plant.c = instantiate(&plant, "plant", argv[2], &callbacks);
    ctrl.c = instantiate(&ctrl, "controller", argv[4], &callbacks);
    if (!plant.c || !ctrl.c) die("instantiation failed", "");

    /* Pass 0: start values and connections; the plant is initialized before the controller,
     * whose inputs are the plant's initial outputs. */
    for (pass = 0; pass < 2; pass++) {
        fmu_t *f = pass == 0 ? &plant : &ctrl;
        char who = pass == 0 ? 'p' : 'c';
        for (a = 7; a < argc; a++) {
            const char *s = argv[a];
            unsigned vr, vr2;
            if (s[0] == who && s[1] == ':' && strlen(s) > 4 && s[3] == ':') {
                const char *eq = strchr(s, '=');
                if (!eq) die("bad item", s);
                vr = (unsigned)strtoul(s + 4, NULL, 10);
                if (s[2] == 'r') {
                    fmi2Real v = strtod(eq + 1, NULL);
                    ok(set_real(f, &vr, 1, &v), f, "SetReal");
                } else {
                    fmi2Integer v = (fmi2Integer)strtol(eq + 1, NULL, 10);
                    ok(set_integer(f, &vr, &v), f, "SetInteger");
                }
            } else if (pass == 0 && (s[0] == 'x' || s[0] == 'u') && s[1] == ':') {
                if (sscanf(s + 2, "%u=%u", &vr, &vr2) != 2 || nx >= MAX_ITEMS || nu >= MAX_ITEMS)
                    die("bad item", s);
                if (s[0] == 'x') { x_from[nx] = vr; x_to[nx++] = vr2; }
                else { u_from[nu] = vr; u_to[nu++] = vr2; }
            }
        }
        if (pass == 1) {
            ok(get_real(&plant, x_from, nx, x), &plant, "GetReal");
            ok(set_real(&ctrl, x_to, nx, x), &ctrl, "SetReal");
        }
        ok(initialize(f), f, "initialization");
    }

    ok(get_real(&plant, x_from, nx, x), &plant, "GetReal");
    for (k = 0; k < steps; k++) {
        /* The masters' time grid: t_k = k h, each step t_(k+1) - t_k. */
        double t = (double)k * h, t_next = (double)(k + 1) * h;
        ok(set_real(&ctrl, x_to, nx, x), &ctrl, "SetReal");
        ok(do_step(&ctrl, t, t_next - t), &ctrl, "DoStep");
        ok(get_real(&ctrl, u_from, nu, u), &ctrl, "GetReal");
        ok(set_real(&plant, u_to, nu, u), &plant, "SetReal");
        ok(do_step(&plant, t, t_next - t), &plant, "DoStep");
        ok(get_real(&plant, x_from, nx, x), &plant, "GetReal");
        printf("%.17g", t_next);
        for (i = 0; i < nx; i++) printf(",%.17g", x[i]);
        putchar('\n');
    }
    ok(ctrl.terminate(ctrl.c), &ctrl, "Terminate");
    ok(plant.terminate(plant.c), &plant, "Terminate");
    ctrl.free_instance(ctrl.c);
    plant.free_instance(plant.c);
    return 0;
}
