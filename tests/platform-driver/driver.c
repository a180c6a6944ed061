/* Closed loop of a plant FMU and a controller FMU through the plain fmi2 C API, one source for
 * every platform the tests can run: built with gcc (linux64), aarch64-linux-gnu-gcc (run under
 * qemu-user) and x86_64-w64-mingw32-gcc (run under Wine). It knows nothing about the models: the
 * test passes the libraries, GUIDs, value references and start values on the command line, so the
 * same loop runs everywhere and the outputs can be compared line by line.
 *
 * driver PLANT_LIB PLANT_GUID CTRL_LIB CTRL_GUID STEPS H [ITEM...]
 *   p:r:VR=VALUE  p:i:VR=VALUE  c:r:VR=VALUE  c:i:VR=VALUE   start values (plant / controller)
 *   x:VR_PLANT=VR_CTRL   a plant output fed to a controller input (before each controller step)
 *   u:VR_CTRL=VR_PLANT   a controller output fed to a plant input (before each plant step)
 * Prints "t,x1,x2,..." per step (every x: plant value, %.17g), like the masters do. */
#include <stdarg.h>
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

typedef struct {
    const char *path;
    instantiate_t instantiate;
    setup_t setup;
    simple_t enter_init, exit_init, terminate;
    real_t set_real, get_real;
    integer_t set_integer;
    step_t do_step;
    free_t free_instance;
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

static void load(fmu_t *f, const char *path) {
    lib_t l = lib_open(path);
    if (!l) die("cannot load", path);
    f->path = path;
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
    int pass, a;

    if (argc < 7) die("usage:", "PLANT_LIB PLANT_GUID CTRL_LIB CTRL_GUID STEPS H [ITEM...]");
    load(&plant, argv[1]);
    load(&ctrl, argv[3]);
    steps = strtol(argv[5], NULL, 10);
    h = strtod(argv[6], NULL);
    plant.c = plant.instantiate("plant", 1, argv[2], "file:///", &callbacks, 0, 0);
    ctrl.c = ctrl.instantiate("controller", 1, argv[4], "file:///", &callbacks, 0, 0);
    if (!plant.c || !ctrl.c) die("fmi2Instantiate failed", "");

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
                    ok(f->set_real(f->c, &vr, 1, &v), f, "fmi2SetReal");
                } else {
                    fmi2Integer v = (fmi2Integer)strtol(eq + 1, NULL, 10);
                    ok(f->set_integer(f->c, &vr, 1, &v), f, "fmi2SetInteger");
                }
            } else if (pass == 0 && (s[0] == 'x' || s[0] == 'u') && s[1] == ':') {
                if (sscanf(s + 2, "%u=%u", &vr, &vr2) != 2 || nx >= MAX_ITEMS || nu >= MAX_ITEMS)
                    die("bad item", s);
                if (s[0] == 'x') { x_from[nx] = vr; x_to[nx++] = vr2; }
                else { u_from[nu] = vr; u_to[nu++] = vr2; }
            }
        }
        if (pass == 1) {
            ok(plant.get_real(plant.c, x_from, nx, x), &plant, "fmi2GetReal");
            ok(ctrl.set_real(ctrl.c, x_to, nx, x), &ctrl, "fmi2SetReal");
        }
        ok(f->setup(f->c, 0, 0.0, 0.0, 0, 0.0), f, "fmi2SetupExperiment");
        ok(f->enter_init(f->c), f, "fmi2EnterInitializationMode");
        ok(f->exit_init(f->c), f, "fmi2ExitInitializationMode");
    }

    ok(plant.get_real(plant.c, x_from, nx, x), &plant, "fmi2GetReal");
    for (k = 0; k < steps; k++) {
        /* The masters' time grid: t_k = k h, each step t_(k+1) - t_k. */
        double t = (double)k * h, t_next = (double)(k + 1) * h;
        ok(ctrl.set_real(ctrl.c, x_to, nx, x), &ctrl, "fmi2SetReal");
        ok(ctrl.do_step(ctrl.c, t, t_next - t, 1), &ctrl, "fmi2DoStep");
        ok(ctrl.get_real(ctrl.c, u_from, nu, u), &ctrl, "fmi2GetReal");
        ok(plant.set_real(plant.c, u_to, nu, u), &plant, "fmi2SetReal");
        ok(plant.do_step(plant.c, t, t_next - t, 1), &plant, "fmi2DoStep");
        ok(plant.get_real(plant.c, x_from, nx, x), &plant, "fmi2GetReal");
        printf("%.17g", t_next);
        for (i = 0; i < nx; i++) printf(",%.17g", x[i]);
        putchar('\n');
    }
    ok(ctrl.terminate(ctrl.c), &ctrl, "fmi2Terminate");
    ok(plant.terminate(plant.c), &plant, "fmi2Terminate");
    ctrl.free_instance(ctrl.c);
    plant.free_instance(plant.c);
    return 0;
}
