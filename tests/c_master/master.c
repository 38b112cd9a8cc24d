/* A minimal FMI 2.0 Co-Simulation master in portable C, for running invsim's FMU binaries on
 * other platforms (Windows under Wine, Linux aarch64 under qemu) and comparing their results
 * with linux64's bit for bit. Compiled by the tests with gcc, x86_64-w64-mingw32-gcc and
 * aarch64-linux-gnu-gcc.
 *
 *   master run LIB GUID RESOURCE_URI STOP STEP VR[,VR...]
 *       instantiate, initialise, step from 0 to STOP by STEP; print the Reals VR after
 *       initialisation and after every step, one line per time, as hex floats (%a: exact bits).
 *   master cycles N LIB GUID RESOURCE_URI
 *       N times: load the library, instantiate, initialise, 10 steps of 0.1 s, free, unload;
 *       print the process's memory (kB) after the first and after the last cycle.
 * Exit code 0 on success, 1 on any FMI error (with the FMU's log on stderr). */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
#include <windows.h>
#include <psapi.h>
typedef HMODULE Lib;
static Lib lib_open(const char *p) { return LoadLibraryA(p); }
static void *lib_sym(Lib l, const char *n) { return (void *)GetProcAddress(l, n); }
static void lib_close(Lib l) { FreeLibrary(l); }
static long memory_kb(void) {
    PROCESS_MEMORY_COUNTERS c;
    if (!K32GetProcessMemoryInfo(GetCurrentProcess(), &c, sizeof c)) return -1;
    return (long)(c.PagefileUsage / 1024);
}
#else
#include <dlfcn.h>
typedef void *Lib;
static Lib lib_open(const char *p) { return dlopen(p, RTLD_NOW | RTLD_LOCAL); }
static void *lib_sym(Lib l, const char *n) { return dlsym(l, n); }
static void lib_close(Lib l) { dlclose(l); }
static long memory_kb(void) {
    FILE *f = fopen("/proc/self/statm", "r");
    long pages = -1, rss = -1;
    if (f) { if (fscanf(f, "%ld %ld", &pages, &rss) != 2) rss = -1; fclose(f); }
    return rss < 0 ? -1 : rss * 4;
}
#endif

typedef void *Comp;
typedef int Status;
typedef void (*Logger)(void *, const char *, Status, const char *, const char *, ...);
typedef struct {
    Logger logger;
    void *(*alloc)(size_t, size_t);
    void (*free)(void *);
    void (*step_finished)(void *, Status);
    void *env;
} Callbacks;

static void logger(void *env, const char *name, Status s, const char *cat, const char *msg, ...) {
    (void)env;
    if (s > 1) fprintf(stderr, "[%s %d %s] %s\n", name, s, cat, msg);
}

typedef struct {
    Lib lib;
    Comp (*instantiate)(const char *, int, const char *, const char *, const Callbacks *, int, int);
    void (*free_instance)(Comp);
    Status (*setup)(Comp, int, double, double, int, double);
    Status (*enter_init)(Comp);
    Status (*exit_init)(Comp);
    Status (*get_real)(Comp, const unsigned *, size_t, double *);
    Status (*do_step)(Comp, double, double, int);
    Status (*terminate)(Comp);
} Api;

static int load(Api *a, const char *path) {
    a->lib = lib_open(path);
    if (!a->lib) { fprintf(stderr, "cannot load %s\n", path); return 0; }
#define SYM(f, n) if (!(*(void **)&a->f = lib_sym(a->lib, n))) { fprintf(stderr, "no %s\n", n); return 0; }
    SYM(instantiate, "fmi2Instantiate") SYM(free_instance, "fmi2FreeInstance")
    SYM(setup, "fmi2SetupExperiment") SYM(enter_init, "fmi2EnterInitializationMode")
    SYM(exit_init, "fmi2ExitInitializationMode") SYM(get_real, "fmi2GetReal")
    SYM(do_step, "fmi2DoStep") SYM(terminate, "fmi2Terminate")
    return 1;
}

static const Callbacks CB = {logger, calloc, free, NULL, NULL};

static Comp start(Api *a, const char *guid, const char *uri) {
    Comp c = a->instantiate("master", 1, guid, uri, &CB, 0, 0);
    if (!c) { fprintf(stderr, "fmi2Instantiate failed\n"); return NULL; }
    if (a->setup(c, 0, 0.0, 0.0, 0, 0.0) > 1 || a->enter_init(c) > 1 || a->exit_init(c) > 1) {
        fprintf(stderr, "initialisation failed\n");
        a->free_instance(c);
        return NULL;
    }
    return c;
}

int main(int argc, char **argv) {
    if (argc == 8 && strcmp(argv[1], "run") == 0) {
        Api a;
        if (!load(&a, argv[2])) return 1;
        double stop = atof(argv[5]), step = atof(argv[6]);
        unsigned vrs[512];
        size_t n = 0;
        for (char *t = strtok(argv[7], ","); t && n < 512; t = strtok(NULL, ",")) vrs[n++] = (unsigned)strtoul(t, NULL, 10);
        double *v = calloc(n, sizeof *v);
        Comp c = start(&a, argv[3], argv[4]);
        if (!c || !v) return 1;
        long k = 0, steps = (long)(stop / step + 0.5);
        for (;;) {
            double t = k * step;
            if (a.get_real(c, vrs, n, v) > 1) { fprintf(stderr, "fmi2GetReal failed at %g\n", t); return 1; }
            printf("%a", t);
            for (size_t i = 0; i < n; i++) printf(",%a", v[i]);
            printf("\n");
            if (k == steps) break;
            if (a.do_step(c, t, step, 1) > 1) { fprintf(stderr, "fmi2DoStep failed at %g\n", t); return 1; }
            k++;
        }
        a.terminate(c);
        a.free_instance(c);
        free(v);
        lib_close(a.lib);
        return 0;
    }
    if (argc == 6 && strcmp(argv[1], "cycles") == 0) {
        int cycles = atoi(argv[2]);
        long first = -1;
        for (int i = 0; i < cycles; i++) {
            Api a;
            if (!load(&a, argv[3])) return 1;
            Comp c = start(&a, argv[4], argv[5]);
            if (!c) return 1;
            for (int k = 0; k < 10; k++) {
                if (a.do_step(c, k * 0.1, 0.1, 1) > 1) { fprintf(stderr, "fmi2DoStep failed\n"); return 1; }
            }
            a.terminate(c);
            a.free_instance(c);
            lib_close(a.lib);
            if (i == 0) first = memory_kb();
        }
        printf("%ld %ld\n", first, memory_kb());
        return 0;
    }
    fprintf(stderr, "usage: master run LIB GUID RESOURCE_URI STOP STEP VR[,VR...]\n"
                    "       master cycles N LIB GUID RESOURCE_URI\n");
    return 2;
}
