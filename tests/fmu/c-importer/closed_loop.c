/* A small FMI importer in C, built for each platform the FMUs carry a binary for (Linux x86-64 with
 * gcc, Windows x86-64 with MinGW-w64 and run under Wine, Linux aarch64 run under qemu-user): the
 * closed loop of EcoWalkerController and EcoWalkerPlant, as tests/fmu/fmpy_loop.py runs it, over the
 * FMI 2.0 or 3.0 C API and nothing else.
 *
 * usage: closed_loop 2|3 PLANT_LIB CONTROLLER_LIB WIRING DURATION_S STEP_S constant|grid OUT.csv
 *
 * PLANT_LIB / CONTROLLER_LIB: the shared libraries unpacked from the FMUs (the resource location
 * is not used by these FMUs). WIRING: a text file, one entry per line (tests/fmu/wiring.py writes it
 * from the modelDescription.xml files):
 *   token p|c TOKEN             the instantiation token (FMI 2.0 guid) of plant / controller
 *   int p|c VR VALUE            an integer parameter set before initialisation
 *   link p2c|c2p VR_FROM VR_TO  a connection, in transfer order
 *   record p|c VR NAME          a recorded output (a column of OUT.csv)
 * Each communication step: links in file order (the plant's angles to the controller, then the
 * controller's currents to the plant), the recorded row, then doStep of the controller and the plant.
 * Values are written with 17 significant digits, so they read back to the same bits.
 * Exits 1 with a message on the first call that does not return OK.
 */
/* MinGW: its own C99 printf, whose %.17g is exact (the old msvcrt one is not guaranteed to be). */
#define __USE_MINGW_ANSI_STDIO 1
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2FunctionTypes.h"
#include "fmi3FunctionTypes.h"

#ifdef _WIN32
#include <windows.h>
typedef HMODULE Library;
static Library open_library(const char *path) { return LoadLibraryA(path); }
static void *symbol(Library lib, const char *name) { return (void *)GetProcAddress(lib, name); }
#else
#include <dlfcn.h>
typedef void *Library;
static Library open_library(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *symbol(Library lib, const char *name) { return dlsym(lib, name); }
#endif

#define MAX_ENTRIES 256
#define MAX_TEXT 256

static void die(const char *fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "closed_loop: ");
    vfprintf(stderr, fmt, ap);
    fprintf(stderr, "\n");
    va_end(ap);
    exit(1);
}

static void *need(Library lib, const char *name) {
    void *f = symbol(lib, name);
    if (!f) die("the library exports no %s", name);
    return f;
}

/* ---- the wiring ---- */
typedef struct { int from_plant; unsigned vr; } Ref;
typedef struct { int to_controller; unsigned from, to; } Link;
typedef struct { int plant; unsigned vr; int value; } IntParam;

static char tokens[2][MAX_TEXT];
static Link links[MAX_ENTRIES];
static Ref records[MAX_ENTRIES];
static char names[MAX_ENTRIES][MAX_TEXT];
static IntParam ints[MAX_ENTRIES];
static int n_links, n_records, n_ints;

static int side(const char *s) {
    if (!strcmp(s, "p")) return 1;
    if (!strcmp(s, "c")) return 0;
    die("wiring: side must be p or c, got %s", s);
    return 0;
}

static void read_wiring(const char *path) {
    FILE *f = fopen(path, "r");
    if (!f) die("cannot open %s", path);
    char kind[32], a[MAX_TEXT], b[MAX_TEXT];
    unsigned x, y;
    while (fscanf(f, "%31s", kind) == 1) {
        if (!strcmp(kind, "token")) {
            if (fscanf(f, "%255s %255s", a, b) != 2) die("wiring: bad token line");
            strcpy(tokens[side(a)], b);
        } else if (!strcmp(kind, "int")) {
            int v;
            if (fscanf(f, "%255s %u %d", a, &x, &v) != 3 || n_ints == MAX_ENTRIES) die("wiring: bad int line");
            ints[n_ints++] = (IntParam){side(a), x, v};
        } else if (!strcmp(kind, "link")) {
            if (fscanf(f, "%255s %u %u", a, &x, &y) != 3 || n_links == MAX_ENTRIES) die("wiring: bad link line");
            if (strcmp(a, "p2c") && strcmp(a, "c2p")) die("wiring: link must be p2c or c2p, got %s", a);
            links[n_links++] = (Link){!strcmp(a, "p2c"), x, y};
        } else if (!strcmp(kind, "record")) {
            if (fscanf(f, "%255s %u %255s", a, &x, b) != 3 || n_records == MAX_ENTRIES) die("wiring: bad record line");
            records[n_records] = (Ref){side(a), x};
            strcpy(names[n_records++], b);
        } else {
            die("wiring: unknown entry %s", kind);
        }
    }
    fclose(f);
    if (!tokens[0][0] || !tokens[1][0]) die("wiring: a token is missing");
}

/* ---- one FMU instance, either standard, behind the few calls the loop needs ---- */
typedef struct {
    int fmi3;
    const char *what;
    void *instance;
    fmi2GetRealTYPE *get2;
    fmi2SetRealTYPE *set2;
    fmi2DoStepTYPE *step2;
    fmi3GetFloat64TYPE *get3;
    fmi3SetFloat64TYPE *set3;
    fmi3DoStepTYPE *step3;
    fmi2TerminateTYPE *terminate2;
    fmi2FreeInstanceTYPE *free2;
    fmi3TerminateTYPE *terminate3;
    fmi3FreeInstanceTYPE *free3;
} Fmu;

static void logger2(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String category,
                    fmi2String message, ...) {
    (void)env;
    fprintf(stderr, "[%s %d %s] %s\n", name, (int)status, category, message);
}

static void logger3(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category, fmi3String message) {
    fprintf(stderr, "[%s %d %s] %s\n", (const char *)env, (int)status, category, message);
}

static const fmi2CallbackFunctions callbacks2 = {logger2, calloc, free, NULL, NULL};

static void ok(const Fmu *f, int status, const char *call) {
    if (status != 0) die("%s: %s returned status %d", f->what, call, status);
}

static Fmu load(int fmi3, const char *path, const char *what, const char *token, int plant, double stop) {
    Fmu f = {0};
    f.fmi3 = fmi3;
    f.what = what;
    Library lib = open_library(path);
    if (!lib) die("cannot load %s", path);
    if (!fmi3) {
        fmi2InstantiateTYPE *instantiate = need(lib, "fmi2Instantiate");
        f.get2 = need(lib, "fmi2GetReal");
        f.set2 = need(lib, "fmi2SetReal");
        f.step2 = need(lib, "fmi2DoStep");
        f.terminate2 = need(lib, "fmi2Terminate");
        f.free2 = need(lib, "fmi2FreeInstance");
        fmi2SetIntegerTYPE *set_int = need(lib, "fmi2SetInteger");
        fmi2SetupExperimentTYPE *setup = need(lib, "fmi2SetupExperiment");
        fmi2EnterInitializationModeTYPE *enter = need(lib, "fmi2EnterInitializationMode");
        fmi2ExitInitializationModeTYPE *exit_init = need(lib, "fmi2ExitInitializationMode");
        f.instance = instantiate(what, fmi2CoSimulation, token, "file:///", &callbacks2, fmi2False, fmi2False);
        if (!f.instance) die("%s: fmi2Instantiate failed", what);
        for (int i = 0; i < n_ints; i++) {
            if (ints[i].plant != plant) continue;
            fmi2ValueReference vr = ints[i].vr;
            fmi2Integer v = ints[i].value;
            ok(&f, set_int(f.instance, &vr, 1, &v), "fmi2SetInteger");
        }
        ok(&f, setup(f.instance, fmi2False, 0.0, 0.0, fmi2True, stop), "fmi2SetupExperiment");
        ok(&f, enter(f.instance), "fmi2EnterInitializationMode");
        ok(&f, exit_init(f.instance), "fmi2ExitInitializationMode");
    } else {
        fmi3InstantiateCoSimulationTYPE *instantiate = need(lib, "fmi3InstantiateCoSimulation");
        f.get3 = need(lib, "fmi3GetFloat64");
        f.set3 = need(lib, "fmi3SetFloat64");
        f.step3 = need(lib, "fmi3DoStep");
        f.terminate3 = need(lib, "fmi3Terminate");
        f.free3 = need(lib, "fmi3FreeInstance");
        fmi3SetInt32TYPE *set_int = need(lib, "fmi3SetInt32");
        fmi3EnterInitializationModeTYPE *enter = need(lib, "fmi3EnterInitializationMode");
        fmi3ExitInitializationModeTYPE *exit_init = need(lib, "fmi3ExitInitializationMode");
        f.instance = instantiate(what, token, "", fmi3False, fmi3False, fmi3False, fmi3False, NULL, 0,
                                 (fmi3InstanceEnvironment)what, logger3, NULL);
        if (!f.instance) die("%s: fmi3InstantiateCoSimulation failed", what);
        for (int i = 0; i < n_ints; i++) {
            if (ints[i].plant != plant) continue;
            fmi3ValueReference vr = ints[i].vr;
            fmi3Int32 v = ints[i].value;
            ok(&f, set_int(f.instance, &vr, 1, &v, 1), "fmi3SetInt32");
        }
        ok(&f, enter(f.instance, fmi3False, 0.0, 0.0, fmi3True, stop), "fmi3EnterInitializationMode");
        ok(&f, exit_init(f.instance), "fmi3ExitInitializationMode");
    }
    return f;
}

static double get(const Fmu *f, unsigned vr) {
    double v;
    if (f->fmi3) {
        fmi3ValueReference r = vr;
        ok(f, f->get3(f->instance, &r, 1, &v, 1), "fmi3GetFloat64");
    } else {
        fmi2ValueReference r = vr;
        ok(f, f->get2(f->instance, &r, 1, &v), "fmi2GetReal");
    }
    return v;
}

static void set(const Fmu *f, unsigned vr, double v) {
    if (f->fmi3) {
        fmi3ValueReference r = vr;
        ok(f, f->set3(f->instance, &r, 1, &v, 1), "fmi3SetFloat64");
    } else {
        fmi2ValueReference r = vr;
        ok(f, f->set2(f->instance, &r, 1, &v), "fmi2SetReal");
    }
}

static void step(const Fmu *f, double t, double h) {
    if (f->fmi3) {
        fmi3Boolean event = fmi3False, terminate = fmi3False, early = fmi3False;
        fmi3Float64 last = t;
        ok(f, f->step3(f->instance, t, h, fmi3True, &event, &terminate, &early, &last), "fmi3DoStep");
        if (terminate) die("%s asked to terminate at %g s", f->what, t);
    } else {
        ok(f, f->step2(f->instance, t, h, fmi2True), "fmi2DoStep");
    }
}

static void finish(Fmu *f) {
    if (f->fmi3) {
        ok(f, f->terminate3(f->instance), "fmi3Terminate");
        f->free3(f->instance);
    } else {
        ok(f, f->terminate2(f->instance), "fmi2Terminate");
        f->free2(f->instance);
    }
}

int main(int argc, char **argv) {
    if (argc != 9)
        die("usage: closed_loop 2|3 PLANT_LIB CONTROLLER_LIB WIRING DURATION_S STEP_S constant|grid OUT.csv");
    int fmi3 = !strcmp(argv[1], "3");
    if (!fmi3 && strcmp(argv[1], "2")) die("the FMI version must be 2 or 3, got %s", argv[1]);
    read_wiring(argv[4]);
    double duration = atof(argv[5]), h = atof(argv[6]);
    int grid = !strcmp(argv[7], "grid");
    if (!grid && strcmp(argv[7], "constant")) die("stepping must be constant or grid, got %s", argv[7]);
    if (!(duration > 0 && h > 0)) die("duration and step must be positive");
    long steps = (long)(duration / h + 0.5);
    double stop = steps * h;
    Fmu plant = load(fmi3, argv[2], "plant", tokens[1], 1, stop);
    Fmu ctrl = load(fmi3, argv[3], "controller", tokens[0], 0, stop);
    FILE *out = fopen(argv[8], "w");
    if (!out) die("cannot write %s", argv[8]);
    fprintf(out, "time_s");
    for (int i = 0; i < n_records; i++) fprintf(out, ",%s", names[i]);
    fprintf(out, "\n");
    for (long k = 0; k < steps; k++) {
        double t = k * h;
        for (int i = 0; i < n_links; i++) {
            if (links[i].to_controller)
                set(&ctrl, links[i].to, get(&plant, links[i].from));
            else
                set(&plant, links[i].to, get(&ctrl, links[i].from));
        }
        fprintf(out, "%.17g", t);
        for (int i = 0; i < n_records; i++)
            fprintf(out, ",%.17g", get(records[i].from_plant ? &plant : &ctrl, records[i].vr));
        fprintf(out, "\n");
        /* grid: the difference of the master's grid times, as masters that keep time as start + k h do */
        double dt = grid ? (k + 1) * h - t : h;
        step(&ctrl, t, dt);
        step(&plant, t, dt);
    }
    if (fclose(out)) die("cannot write %s", argv[8]);
    finish(&ctrl);
    finish(&plant);
    return 0;
}
